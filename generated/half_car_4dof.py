# symveh-generated: written by `symveh generate` from half_car_4dof.py; do not edit by hand.
# model-sha256: f10db07c3327620c6b1a2d4ed24e821ec2226a52e61a955fcc5fb0a676b3502d
# sympy-version: 1.14.0
# symveh-version: 0.1.0
# body-sha256: b433455792720a29db51047fd6ce1f9dcd5ba71645afddbd09f3be76521301a7
"""Generated numeric code for the model 'half_car_4dof': Half car in heave and pitch with unsprung masses and tyres at front and rear axles.

Plain numpy, vectorized over parameter arrays: every argument broadcasts,
and every matrix comes back with its axes last, shape (..., rows, cols).
"""

import math

import numpy

MODEL = 'half_car_4dof'
PARAMETERS = ('m', 'J_y', 'k_f', 'k_r', 'c_f', 'c_r', 'a', 'b', 'm_uf', 'm_ur', 'k_tf', 'k_tr', 'c_tf', 'c_tr')
UNITS = {'m': 'kg', 'J_y': 'kg*m**2', 'k_f': 'N/m', 'k_r': 'N/m', 'c_f': 'N*s/m', 'c_r': 'N*s/m', 'a': 'm', 'b': 'm', 'm_uf': 'kg', 'm_ur': 'kg', 'k_tf': 'N/m', 'k_tr': 'N/m', 'c_tf': 'N*s/m', 'c_tr': 'N*s/m'}
DEFAULTS = {'m': 2000.0, 'J_y': 2500.0, 'k_f': 30000.0, 'k_r': 30000.0, 'c_f': 3000.0, 'c_r': 3000.0, 'a': 1.5, 'b': 1.0, 'm_uf': 80.0, 'm_ur': 80.0, 'k_tf': 380000.0, 'k_tr': 380000.0, 'c_tf': 0.0, 'c_tr': 0.0}
COORDINATES = ('z', 'theta', 'z_uf', 'z_ur')
INPUTS = ('y_f', 'y_r')
OUTPUTS = ('z', 'theta', 'front_travel', 'rear_travel', 'front_tyre_deflection', 'rear_tyre_deflection', 'body_acceleration', 'pitch_acceleration')
INTERNAL_STATES = ()
STATES = ('z', 'theta', 'z_uf', 'z_ur', 'z_dot', 'theta_dot', 'p_z_uf', 'p_z_ur')
NONLINEAR_STATES = ('z', 'theta', 'z_uf', 'z_ur', 'z_dot', 'theta_dot', 'z_uf_dot', 'z_ur_dot')
FORMS = 'agree'
FORMS_DETAIL = 'Newton and Lagrange forms agree for every coordinate.'
NUM_DEGREE = ((6, 6), (6, 6), (7, 6), (6, 7), (8, 5), (5, 8), (8, 8), (8, 8))
OPERATING_POINT = 'closed form'



class EquilibriumError(RuntimeError):
    """No static equilibrium the model can rest in, for some parameter set."""

def mass_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Mass matrix M of the linear model.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 4, 4)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _M = numpy.zeros((16,) + shape)
    _M[0] = m
    _M[5] = J_y
    _M[10] = m_uf
    _M[15] = m_ur
    _M = numpy.moveaxis(_M.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _M


def damping_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Damping matrix C of the linear model.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 4, 4)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c1 = a*c_f
    _c2 = b*c_r
    _c3 = _c1 - _c2
    _c4 = -c_f
    _c5 = -c_r
    _c6 = a**2
    _c7 = _c6*c_f
    _c8 = b**2
    _c9 = _c8*c_r
    _c11 = -_c1
    _C = numpy.zeros((16,) + shape)
    numpy.add(c_f, c_r, out=_C[0:1])
    _C[1] = _c3
    _C[2] = _c4
    _C[3] = _c5
    _C[4] = _c3
    numpy.add(_c7, _c9, out=_C[5:6])
    _C[6] = _c11
    _C[7] = _c2
    _C[8] = _c4
    _C[9] = _c11
    numpy.add(c_f, c_tf, out=_C[10:11])
    _C[12] = _c5
    _C[13] = _c2
    numpy.add(c_r, c_tr, out=_C[15:16])
    _C = numpy.moveaxis(_C.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _C


def stiffness_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Stiffness matrix K of the linear model.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    K : numpy.ndarray, shape (..., 4, 4)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c6 = a**2
    _c8 = b**2
    _c15 = a*k_f
    _c16 = b*k_r
    _c17 = _c15 - _c16
    _c18 = -k_f
    _c19 = -k_r
    _c20 = _c6*k_f
    _c21 = _c8*k_r
    _c23 = -_c15
    _K = numpy.zeros((16,) + shape)
    numpy.add(k_f, k_r, out=_K[0:1])
    _K[1] = _c17
    _K[2] = _c18
    _K[3] = _c19
    _K[4] = _c17
    numpy.add(_c20, _c21, out=_K[5:6])
    _K[6] = _c23
    _K[7] = _c16
    _K[8] = _c18
    _K[9] = _c23
    numpy.add(k_f, k_tf, out=_K[10:11])
    _K[12] = _c19
    _K[13] = _c16
    numpy.add(k_r, k_tr, out=_K[15:16])
    _K = numpy.moveaxis(_K.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _K


def input_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Input matrix B0 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 4, 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _B0 = numpy.zeros((8,) + shape)
    _B0[4] = k_tf
    _B0[7] = k_tr
    _B0 = numpy.moveaxis(_B0.reshape((4, 2) + shape), (0, 1), (-2, -1))
    return _B0


def input_rate_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Input-rate matrix B1 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B1 : numpy.ndarray, shape (..., 4, 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _B1 = numpy.zeros((8,) + shape)
    _B1[4] = c_tf
    _B1[7] = c_tr
    _B1 = numpy.moveaxis(_B1.reshape((4, 2) + shape), (0, 1), (-2, -1))
    return _B1


def state_coupling_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Coupling Kw of the internal states into the coordinates' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Kw : numpy.ndarray, shape (..., 4, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _Kw = numpy.zeros((0,) + shape)
    _Kw = numpy.moveaxis(_Kw.reshape((4, 0) + shape), (0, 1), (-2, -1))
    return _Kw


def state_rate_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Rate matrix E of the internal states' first-order equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    E : numpy.ndarray, shape (..., 0, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _E = numpy.zeros((0,) + shape)
    _E = numpy.moveaxis(_E.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _E


def state_coordinate_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Coordinate matrix Gq of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gq : numpy.ndarray, shape (..., 0, 4)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _Gq = numpy.zeros((0,) + shape)
    _Gq = numpy.moveaxis(_Gq.reshape((0, 4) + shape), (0, 1), (-2, -1))
    return _Gq


def state_velocity_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Velocity matrix Gv of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gv : numpy.ndarray, shape (..., 0, 4)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _Gv = numpy.zeros((0,) + shape)
    _Gv = numpy.moveaxis(_Gv.reshape((0, 4) + shape), (0, 1), (-2, -1))
    return _Gv


def state_self_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Matrix Gw of the internal states in their own equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gw : numpy.ndarray, shape (..., 0, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _Gw = numpy.zeros((0,) + shape)
    _Gw = numpy.moveaxis(_Gw.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _Gw


def state_equation_input_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Input matrix Hu of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Hu : numpy.ndarray, shape (..., 0, 2)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _Hu = numpy.zeros((0,) + shape)
    _Hu = numpy.moveaxis(_Hu.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Hu


def state_equation_input_rate_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Input-rate matrix Hd of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Hd : numpy.ndarray, shape (..., 0, 2)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _Hd = numpy.zeros((0,) + shape)
    _Hd = numpy.moveaxis(_Hd.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Hd


def internal_states_at_rest(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """The internal states at the static equilibrium (the linear model's operating point).

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    w : numpy.ndarray, shape (..., 0)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _w = numpy.zeros((0,) + shape)
    _w = numpy.moveaxis(_w.reshape((0,) + shape), (0,), (-1,))
    return _w


def state_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """State matrix A of x' = A x + B u.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 8, 8)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c0 = c_f + c_r
    _c1 = a*c_f
    _c2 = b*c_r
    _c3 = _c1 - _c2
    _c6 = a**2
    _c7 = _c6*c_f
    _c8 = b**2
    _c9 = _c8*c_r
    _c10 = _c7 + _c9
    _c12 = c_f + c_tf
    _c13 = c_r + c_tr
    _c14 = k_f + k_r
    _c15 = a*k_f
    _c16 = b*k_r
    _c17 = _c15 - _c16
    _c20 = _c6*k_f
    _c21 = _c8*k_r
    _c22 = _c20 + _c21
    _c24 = k_f + k_tf
    _c25 = k_r + k_tr
    _c26 = m**(-1.0)
    _c35 = J_y**(-1.0)
    _c43 = _c2*_c35
    _c45 = m_uf**(-1.0)
    _c52 = m_ur**(-1.0)
    _A = numpy.zeros((64,) + shape)
    _A[4] = 1
    _A[13] = 1
    _A[22] = 1
    _A[31] = 1
    numpy.multiply(-_c14, _c26, out=_A[32:33])
    numpy.multiply(-_c17, _c26, out=_A[33:34])
    numpy.multiply(_c26, k_f, out=_A[34:35])
    numpy.multiply(_c26, k_r, out=_A[35:36])
    numpy.multiply(-_c0, _c26, out=_A[36:37])
    numpy.multiply(-_c26, _c3, out=_A[37:38])
    numpy.multiply(_c26, c_f, out=_A[38:39])
    numpy.multiply(_c26, c_r, out=_A[39:40])
    numpy.multiply(-_c17, _c35, out=_A[40:41])
    numpy.multiply(-_c22, _c35, out=_A[41:42])
    numpy.multiply(_c15, _c35, out=_A[42:43])
    numpy.multiply(-_c16, _c35, out=_A[43:44])
    numpy.multiply(-_c3, _c35, out=_A[44:45])
    numpy.multiply(-_c10, _c35, out=_A[45:46])
    numpy.multiply(_c1, _c35, out=_A[46:47])
    numpy.negative(_c43, out=_A[47:48])
    numpy.multiply(_c45, k_f, out=_A[48:49])
    numpy.multiply(_c15, _c45, out=_A[49:50])
    numpy.multiply(-_c24, _c45, out=_A[50:51])
    numpy.multiply(_c45, c_f, out=_A[52:53])
    numpy.multiply(_c1, _c45, out=_A[53:54])
    numpy.multiply(-_c12, _c45, out=_A[54:55])
    numpy.multiply(_c52, k_r, out=_A[56:57])
    numpy.multiply(-_c16, _c52, out=_A[57:58])
    numpy.multiply(-_c25, _c52, out=_A[59:60])
    numpy.multiply(_c52, c_r, out=_A[60:61])
    numpy.multiply(-_c2, _c52, out=_A[61:62])
    numpy.multiply(-_c13, _c52, out=_A[63:64])
    _A = numpy.moveaxis(_A.reshape((8, 8) + shape), (0, 1), (-2, -1))
    return _A


def state_input_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Input matrix B of x' = A x + B u.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B : numpy.ndarray, shape (..., 8, 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c1 = a*c_f
    _c2 = b*c_r
    _c26 = m**(-1.0)
    _c33 = _c26*c_f
    _c34 = _c26*c_r
    _c35 = J_y**(-1.0)
    _c42 = _c1*_c35
    _c43 = _c2*_c35
    _c45 = m_uf**(-1.0)
    _c52 = m_ur**(-1.0)
    _c59 = _c45*c_tf
    _c60 = _c52*c_tr
    _c65 = c_f*c_tf
    _c67 = c_r*c_tr
    _B = numpy.zeros((16,) + shape)
    _B[4] = _c59
    _B[7] = _c60
    numpy.multiply(_c33, _c59, out=_B[8:9])
    numpy.multiply(_c34, _c60, out=_B[9:10])
    numpy.multiply(_c42, _c59, out=_B[10:11])
    numpy.multiply(-_c43, _c60, out=_B[11:12])
    numpy.multiply(m_uf**(-2.0), -_c65 - c_tf**2 + k_tf*m_uf, out=_B[12:13])
    numpy.multiply(m_ur**(-2.0), -_c67 - c_tr**2 + k_tr*m_ur, out=_B[15:16])
    _B = numpy.moveaxis(_B.reshape((8, 2) + shape), (0, 1), (-2, -1))
    return _B


def output_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Output matrix C of y = C x + D u.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 8, 8)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c0 = c_f + c_r
    _c1 = a*c_f
    _c2 = b*c_r
    _c3 = _c1 - _c2
    _c6 = a**2
    _c7 = _c6*c_f
    _c8 = b**2
    _c9 = _c8*c_r
    _c10 = _c7 + _c9
    _c14 = k_f + k_r
    _c15 = a*k_f
    _c16 = b*k_r
    _c17 = _c15 - _c16
    _c20 = _c6*k_f
    _c21 = _c8*k_r
    _c22 = _c20 + _c21
    _c26 = m**(-1.0)
    _c35 = J_y**(-1.0)
    _c43 = _c2*_c35
    _c71 = -_c17
    _c74 = -_c3
    _C = numpy.zeros((64,) + shape)
    _C[0] = 1
    _C[9] = 1
    _C[16] = 1
    _C[17] = a
    _C[18] = -1
    _C[24] = 1
    numpy.negative(b, out=_C[25:26])
    _C[27] = -1
    _C[34] = 1
    _C[43] = 1
    numpy.multiply(-_c14, _c26, out=_C[48:49])
    numpy.multiply(_c26, _c71, out=_C[49:50])
    numpy.multiply(_c26, k_f, out=_C[50:51])
    numpy.multiply(_c26, k_r, out=_C[51:52])
    numpy.multiply(-_c0, _c26, out=_C[52:53])
    numpy.multiply(_c26, _c74, out=_C[53:54])
    numpy.multiply(_c26, c_f, out=_C[54:55])
    numpy.multiply(_c26, c_r, out=_C[55:56])
    numpy.multiply(_c35, _c71, out=_C[56:57])
    numpy.multiply(-_c22, _c35, out=_C[57:58])
    numpy.multiply(_c15, _c35, out=_C[58:59])
    numpy.multiply(-_c16, _c35, out=_C[59:60])
    numpy.multiply(_c35, _c74, out=_C[60:61])
    numpy.multiply(-_c10, _c35, out=_C[61:62])
    numpy.multiply(_c1, _c35, out=_C[62:63])
    numpy.negative(_c43, out=_C[63:64])
    _C = numpy.moveaxis(_C.reshape((8, 8) + shape), (0, 1), (-2, -1))
    return _C


def feedthrough_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Feedthrough matrix D of y = C x + D u.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    D : numpy.ndarray, shape (..., 8, 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c1 = a*c_f
    _c2 = b*c_r
    _c26 = m**(-1.0)
    _c33 = _c26*c_f
    _c34 = _c26*c_r
    _c35 = J_y**(-1.0)
    _c42 = _c1*_c35
    _c43 = _c2*_c35
    _c45 = m_uf**(-1.0)
    _c52 = m_ur**(-1.0)
    _c59 = _c45*c_tf
    _c60 = _c52*c_tr
    _D = numpy.zeros((16,) + shape)
    _D[8] = -1
    _D[11] = -1
    numpy.multiply(_c33, _c59, out=_D[12:13])
    numpy.multiply(_c34, _c60, out=_D[13:14])
    numpy.multiply(_c42, _c59, out=_D[14:15])
    numpy.multiply(-_c43, _c60, out=_D[15:16])
    _D = numpy.moveaxis(_D.reshape((8, 2) + shape), (0, 1), (-2, -1))
    return _D


def state_space(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """State space A, B, C, D in one call (shared subexpressions computed once).

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 8, 8)
    B : numpy.ndarray, shape (..., 8, 2)
    C : numpy.ndarray, shape (..., 8, 8)
    D : numpy.ndarray, shape (..., 8, 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c0 = c_f + c_r
    _c1 = a*c_f
    _c2 = b*c_r
    _c3 = _c1 - _c2
    _c6 = a**2
    _c7 = _c6*c_f
    _c8 = b**2
    _c9 = _c8*c_r
    _c10 = _c7 + _c9
    _c12 = c_f + c_tf
    _c13 = c_r + c_tr
    _c14 = k_f + k_r
    _c15 = a*k_f
    _c16 = b*k_r
    _c17 = _c15 - _c16
    _c20 = _c6*k_f
    _c21 = _c8*k_r
    _c22 = _c20 + _c21
    _c24 = k_f + k_tf
    _c25 = k_r + k_tr
    _c26 = m**(-1.0)
    _c29 = _c26*k_f
    _c30 = _c26*k_r
    _c33 = _c26*c_f
    _c34 = _c26*c_r
    _c35 = J_y**(-1.0)
    _c38 = _c15*_c35
    _c39 = -_c16*_c35
    _c42 = _c1*_c35
    _c43 = _c2*_c35
    _c44 = -_c43
    _c45 = m_uf**(-1.0)
    _c52 = m_ur**(-1.0)
    _c59 = _c45*c_tf
    _c60 = _c52*c_tr
    _c61 = _c33*_c59
    _c62 = _c34*_c60
    _c63 = _c42*_c59
    _c64 = -_c43*_c60
    _c65 = c_f*c_tf
    _c67 = c_r*c_tr
    _c71 = -_c17
    _c74 = -_c3
    _A = numpy.zeros((64,) + shape)
    _A[4] = 1
    _A[13] = 1
    _A[22] = 1
    _A[31] = 1
    numpy.multiply(-_c14, _c26, out=_A[32:33])
    numpy.multiply(-_c17, _c26, out=_A[33:34])
    _A[34] = _c29
    _A[35] = _c30
    numpy.multiply(-_c0, _c26, out=_A[36:37])
    numpy.multiply(-_c26, _c3, out=_A[37:38])
    _A[38] = _c33
    _A[39] = _c34
    numpy.multiply(-_c17, _c35, out=_A[40:41])
    numpy.multiply(-_c22, _c35, out=_A[41:42])
    _A[42] = _c38
    _A[43] = _c39
    numpy.multiply(-_c3, _c35, out=_A[44:45])
    numpy.multiply(-_c10, _c35, out=_A[45:46])
    _A[46] = _c42
    _A[47] = _c44
    numpy.multiply(_c45, k_f, out=_A[48:49])
    numpy.multiply(_c15, _c45, out=_A[49:50])
    numpy.multiply(-_c24, _c45, out=_A[50:51])
    numpy.multiply(_c45, c_f, out=_A[52:53])
    numpy.multiply(_c1, _c45, out=_A[53:54])
    numpy.multiply(-_c12, _c45, out=_A[54:55])
    numpy.multiply(_c52, k_r, out=_A[56:57])
    numpy.multiply(-_c16, _c52, out=_A[57:58])
    numpy.multiply(-_c25, _c52, out=_A[59:60])
    numpy.multiply(_c52, c_r, out=_A[60:61])
    numpy.multiply(-_c2, _c52, out=_A[61:62])
    numpy.multiply(-_c13, _c52, out=_A[63:64])
    _A = numpy.moveaxis(_A.reshape((8, 8) + shape), (0, 1), (-2, -1))
    _B = numpy.zeros((16,) + shape)
    _B[4] = _c59
    _B[7] = _c60
    _B[8] = _c61
    _B[9] = _c62
    _B[10] = _c63
    _B[11] = _c64
    numpy.multiply(m_uf**(-2.0), -_c65 - c_tf**2 + k_tf*m_uf, out=_B[12:13])
    numpy.multiply(m_ur**(-2.0), -_c67 - c_tr**2 + k_tr*m_ur, out=_B[15:16])
    _B = numpy.moveaxis(_B.reshape((8, 2) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((64,) + shape)
    _C[0] = 1
    _C[9] = 1
    _C[16] = 1
    _C[17] = a
    _C[18] = -1
    _C[24] = 1
    numpy.negative(b, out=_C[25:26])
    _C[27] = -1
    _C[34] = 1
    _C[43] = 1
    numpy.multiply(-_c14, _c26, out=_C[48:49])
    numpy.multiply(_c26, _c71, out=_C[49:50])
    _C[50] = _c29
    _C[51] = _c30
    numpy.multiply(-_c0, _c26, out=_C[52:53])
    numpy.multiply(_c26, _c74, out=_C[53:54])
    _C[54] = _c33
    _C[55] = _c34
    numpy.multiply(_c35, _c71, out=_C[56:57])
    numpy.multiply(-_c22, _c35, out=_C[57:58])
    _C[58] = _c38
    _C[59] = _c39
    numpy.multiply(_c35, _c74, out=_C[60:61])
    numpy.multiply(-_c10, _c35, out=_C[61:62])
    _C[62] = _c42
    _C[63] = _c44
    _C = numpy.moveaxis(_C.reshape((8, 8) + shape), (0, 1), (-2, -1))
    _D = numpy.zeros((16,) + shape)
    _D[8] = -1
    _D[11] = -1
    _D[12] = _c61
    _D[13] = _c62
    _D[14] = _c63
    _D[15] = _c64
    _D = numpy.moveaxis(_D.reshape((8, 2) + shape), (0, 1), (-2, -1))
    return _A, _B, _C, _D


def rhs(state, inputs, input_rates, *, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
    """Nonlinear right-hand side x' = F(x, u, u') with x = [q, q'] (Newton form).

    Parameters
    ----------
    state : array_like, shape (..., 8)
        [z, theta, z_uf, z_ur, z_dot, theta_dot, z_uf_dot, z_ur_dot] (SI)
    inputs : array_like, shape (..., 2)
        [y_f [m], y_r [m]]
    input_rates : array_like, shape (..., 2)
        time derivatives of the inputs, same order
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]

    Returns
    -------
    xdot : numpy.ndarray, shape (..., 8)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    z = state[..., 0]
    theta = state[..., 1]
    z_uf = state[..., 2]
    z_ur = state[..., 3]
    z__dot = state[..., 4]
    theta__dot = state[..., 5]
    z_uf__dot = state[..., 6]
    z_ur__dot = state[..., 7]
    y_f = inputs[..., 0]
    y_r = inputs[..., 1]
    y_f__dot = input_rates[..., 0]
    y_r__dot = input_rates[..., 1]
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr), numpy.shape(z), numpy.shape(theta), numpy.shape(z_uf), numpy.shape(z_ur), numpy.shape(z__dot), numpy.shape(theta__dot), numpy.shape(z_uf__dot), numpy.shape(z_ur__dot), numpy.shape(y_f), numpy.shape(y_r), numpy.shape(y_f__dot), numpy.shape(y_r__dot))
    _c1 = a*c_f
    _c2 = b*c_r
    _c6 = a**2
    _c7 = _c6*c_f
    _c8 = b**2
    _c9 = _c8*c_r
    _c15 = a*k_f
    _c16 = b*k_r
    _c20 = _c6*k_f
    _c21 = _c8*k_r
    _c26 = m**(-1.0)
    _c35 = J_y**(-1.0)
    _c45 = m_uf**(-1.0)
    _c52 = m_ur**(-1.0)
    _c80 = k_r*z
    _c81 = c_r*z__dot
    _c82 = k_r*z_ur
    _c83 = c_r*z_ur__dot
    _c84 = _c16*theta
    _c85 = _c2*theta__dot
    _c86 = _c1*theta__dot + _c15*theta + c_f*z__dot - c_f*z_uf__dot + k_f*z - k_f*z_uf
    _xdot = numpy.zeros((8,) + shape)
    _xdot[0] = z__dot
    _xdot[1] = theta__dot
    _xdot[2] = z_uf__dot
    _xdot[3] = z_ur__dot
    numpy.multiply(_c26, -_c80 - _c81 + _c82 + _c83 + _c84 + _c85 - _c86, out=_xdot[4:5])
    numpy.multiply(_c35, -_c1*z__dot - _c15*z - _c16*z_ur - _c2*z_ur__dot - _c20*theta - _c21*theta - _c7*theta__dot - _c9*theta__dot + a*c_f*z_uf__dot + a*k_f*z_uf + b*c_r*z__dot + b*k_r*z, out=_xdot[5:6])
    numpy.multiply(_c45, _c86 + c_tf*y_f__dot - c_tf*z_uf__dot + k_tf*y_f - k_tf*z_uf, out=_xdot[6:7])
    numpy.multiply(_c52, _c80 + _c81 - _c82 - _c83 - _c84 - _c85 + c_tr*y_r__dot - c_tr*z_ur__dot + k_tr*y_r - k_tr*z_ur, out=_xdot[7:8])
    _xdot = numpy.moveaxis(_xdot.reshape((8,) + shape), (0,), (-1,))
    return _xdot


def rhs_jacobian(state, inputs, input_rates, *, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
    """Jacobian dF/dx of the nonlinear right-hand side.

    Parameters
    ----------
    state : array_like, shape (..., 8)
        [z, theta, z_uf, z_ur, z_dot, theta_dot, z_uf_dot, z_ur_dot] (SI)
    inputs : array_like, shape (..., 2)
        [y_f [m], y_r [m]]
    input_rates : array_like, shape (..., 2)
        time derivatives of the inputs, same order
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]

    Returns
    -------
    jacobian : numpy.ndarray, shape (..., 8, 8)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    z = state[..., 0]
    theta = state[..., 1]
    z_uf = state[..., 2]
    z_ur = state[..., 3]
    z__dot = state[..., 4]
    theta__dot = state[..., 5]
    z_uf__dot = state[..., 6]
    z_ur__dot = state[..., 7]
    y_f = inputs[..., 0]
    y_r = inputs[..., 1]
    y_f__dot = input_rates[..., 0]
    y_r__dot = input_rates[..., 1]
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr), numpy.shape(z), numpy.shape(theta), numpy.shape(z_uf), numpy.shape(z_ur), numpy.shape(z__dot), numpy.shape(theta__dot), numpy.shape(z_uf__dot), numpy.shape(z_ur__dot), numpy.shape(y_f), numpy.shape(y_r), numpy.shape(y_f__dot), numpy.shape(y_r__dot))
    _c0 = c_f + c_r
    _c1 = a*c_f
    _c2 = b*c_r
    _c3 = _c1 - _c2
    _c6 = a**2
    _c7 = _c6*c_f
    _c8 = b**2
    _c9 = _c8*c_r
    _c10 = _c7 + _c9
    _c12 = c_f + c_tf
    _c13 = c_r + c_tr
    _c14 = k_f + k_r
    _c15 = a*k_f
    _c16 = b*k_r
    _c17 = _c15 - _c16
    _c20 = _c6*k_f
    _c21 = _c8*k_r
    _c22 = _c20 + _c21
    _c24 = k_f + k_tf
    _c25 = k_r + k_tr
    _c26 = m**(-1.0)
    _c35 = J_y**(-1.0)
    _c43 = _c2*_c35
    _c45 = m_uf**(-1.0)
    _c52 = m_ur**(-1.0)
    _c71 = -_c17
    _c74 = -_c3
    _jacobian = numpy.zeros((64,) + shape)
    _jacobian[4] = 1
    _jacobian[13] = 1
    _jacobian[22] = 1
    _jacobian[31] = 1
    numpy.multiply(-_c14, _c26, out=_jacobian[32:33])
    numpy.multiply(_c26, _c71, out=_jacobian[33:34])
    numpy.multiply(_c26, k_f, out=_jacobian[34:35])
    numpy.multiply(_c26, k_r, out=_jacobian[35:36])
    numpy.multiply(-_c0, _c26, out=_jacobian[36:37])
    numpy.multiply(_c26, _c74, out=_jacobian[37:38])
    numpy.multiply(_c26, c_f, out=_jacobian[38:39])
    numpy.multiply(_c26, c_r, out=_jacobian[39:40])
    numpy.multiply(_c35, _c71, out=_jacobian[40:41])
    numpy.multiply(-_c22, _c35, out=_jacobian[41:42])
    numpy.multiply(_c15, _c35, out=_jacobian[42:43])
    numpy.multiply(-_c16, _c35, out=_jacobian[43:44])
    numpy.multiply(_c35, _c74, out=_jacobian[44:45])
    numpy.multiply(-_c10, _c35, out=_jacobian[45:46])
    numpy.multiply(_c1, _c35, out=_jacobian[46:47])
    numpy.negative(_c43, out=_jacobian[47:48])
    numpy.multiply(_c45, k_f, out=_jacobian[48:49])
    numpy.multiply(_c15, _c45, out=_jacobian[49:50])
    numpy.multiply(-_c24, _c45, out=_jacobian[50:51])
    numpy.multiply(_c45, c_f, out=_jacobian[52:53])
    numpy.multiply(_c1, _c45, out=_jacobian[53:54])
    numpy.multiply(-_c12, _c45, out=_jacobian[54:55])
    numpy.multiply(_c52, k_r, out=_jacobian[56:57])
    numpy.multiply(-_c16, _c52, out=_jacobian[57:58])
    numpy.multiply(-_c25, _c52, out=_jacobian[59:60])
    numpy.multiply(_c52, c_r, out=_jacobian[60:61])
    numpy.multiply(-_c2, _c52, out=_jacobian[61:62])
    numpy.multiply(-_c13, _c52, out=_jacobian[63:64])
    _jacobian = numpy.moveaxis(_jacobian.reshape((8, 8) + shape), (0, 1), (-2, -1))
    return _jacobian


def outputs(state, inputs, input_rates, *, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
    """Outputs y(x, u, u') of the nonlinear model (absolute values, q'' from rhs).

    Parameters
    ----------
    state : array_like, shape (..., 8)
        [z, theta, z_uf, z_ur, z_dot, theta_dot, z_uf_dot, z_ur_dot] (SI)
    inputs : array_like, shape (..., 2)
        [y_f [m], y_r [m]]
    input_rates : array_like, shape (..., 2)
        time derivatives of the inputs, same order
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]

    Returns
    -------
    y : numpy.ndarray, shape (..., 8)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    z = state[..., 0]
    theta = state[..., 1]
    z_uf = state[..., 2]
    z_ur = state[..., 3]
    z__dot = state[..., 4]
    theta__dot = state[..., 5]
    z_uf__dot = state[..., 6]
    z_ur__dot = state[..., 7]
    y_f = inputs[..., 0]
    y_r = inputs[..., 1]
    y_f__dot = input_rates[..., 0]
    y_r__dot = input_rates[..., 1]
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr), numpy.shape(z), numpy.shape(theta), numpy.shape(z_uf), numpy.shape(z_ur), numpy.shape(z__dot), numpy.shape(theta__dot), numpy.shape(z_uf__dot), numpy.shape(z_ur__dot), numpy.shape(y_f), numpy.shape(y_r), numpy.shape(y_f__dot), numpy.shape(y_r__dot))
    _c1 = a*c_f
    _c2 = b*c_r
    _c6 = a**2
    _c7 = _c6*c_f
    _c8 = b**2
    _c9 = _c8*c_r
    _c15 = a*k_f
    _c16 = b*k_r
    _c20 = _c6*k_f
    _c21 = _c8*k_r
    _c26 = m**(-1.0)
    _c35 = J_y**(-1.0)
    _c80 = k_r*z
    _c81 = c_r*z__dot
    _c82 = k_r*z_ur
    _c83 = c_r*z_ur__dot
    _c84 = _c16*theta
    _c85 = _c2*theta__dot
    _c86 = _c1*theta__dot + _c15*theta + c_f*z__dot - c_f*z_uf__dot + k_f*z - k_f*z_uf
    _c89 = -z_uf
    _y = numpy.zeros((8,) + shape)
    _y[0] = z
    _y[1] = theta
    numpy.add(_c89 + z, a*theta, out=_y[2:3])
    numpy.add(z - z_ur, -b*theta, out=_y[3:4])
    numpy.add(-_c89, -y_f, out=_y[4:5])
    numpy.add(z_ur, -y_r, out=_y[5:6])
    numpy.multiply(_c26, -_c80 - _c81 + _c82 + _c83 + _c84 + _c85 - _c86, out=_y[6:7])
    numpy.multiply(_c35, -_c1*z__dot - _c15*z - _c16*z_ur - _c2*z_ur__dot - _c20*theta - _c21*theta - _c7*theta__dot - _c9*theta__dot + a*c_f*z_uf__dot + a*k_f*z_uf + b*c_r*z__dot + b*k_r*z, out=_y[7:8])
    _y = numpy.moveaxis(_y.reshape((8,) + shape), (0,), (-1,))
    return _y


def static_equilibrium(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
    """Static equilibrium: the coordinates (then the internal states) at rest (closed form).

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]

    Returns
    -------
    coordinates : numpy.ndarray, shape (..., 4)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _coordinates = numpy.zeros((4,) + shape)
    _coordinates = numpy.moveaxis(_coordinates.reshape((4,) + shape), (0,), (-1,))
    return _coordinates


def tf_den(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Denominator det(M s^2 + C s + K), highest power of s first.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    den : numpy.ndarray, shape (..., 9)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c1 = a*c_f
    _c2 = b*c_r
    _c6 = a**2
    _c7 = _c6*c_f
    _c8 = b**2
    _c9 = _c8*c_r
    _c15 = a*k_f
    _c16 = b*k_r
    _c20 = _c6*k_f
    _c21 = _c8*k_r
    _c65 = c_f*c_tf
    _c67 = c_r*c_tr
    _c90 = J_y*m
    _c91 = m_uf*m_ur
    _c93 = _c90*m_ur
    _c94 = _c93*c_tf
    _c95 = _c90*m_uf
    _c96 = _c95*c_tr
    _c97 = J_y*_c91
    _c98 = _c91*m
    _c99 = _c7*_c98 + _c9*_c98 + _c93*c_f + _c95*c_r + _c97*c_f + _c97*c_r
    _c100 = _c96 + _c99
    _c101 = _c90*c_tf
    _c102 = _c101*c_tr
    _c103 = c_r*c_tf
    _c104 = J_y*m_ur
    _c105 = m*m_ur
    _c106 = _c105*c_tf
    _c107 = _c103*_c104 + _c103*_c90 + _c106*_c9 + _c93*k_tf
    _c108 = _c102 + _c107
    _c109 = J_y*m_uf
    _c110 = _c109*_c67
    _c111 = m*m_uf
    _c112 = _c111*c_tr
    _c113 = c_f*c_tr
    _c114 = _c109*_c113 + _c112*_c7 + _c113*_c90 + _c95*k_tr
    _c115 = c_f*c_r
    _c116 = J_y*_c115
    _c117 = _c7*c_r
    _c118 = _c9*c_f
    _c119 = _c1*_c2
    _c120 = 2*_c91
    _c121 = _c105*_c118 + _c111*_c117 + _c115*_c90 + _c116*m_uf + _c116*m_ur + _c117*_c91 + _c118*_c91 + _c119*_c120 + _c20*_c98 + _c21*_c98 + _c93*k_f + _c95*k_r + _c97*k_f + _c97*k_r
    _c122 = _c110 + _c112*_c9 + _c114 + _c121
    _c123 = _c104*_c65
    _c124 = _c106*_c7 + _c123
    _c125 = J_y*_c65
    _c126 = _c125*c_tr
    _c127 = _c104*k_tf
    _c128 = _c127*c_f
    _c129 = _c104*c_tf
    _c130 = _c129*k_f
    _c131 = _c126 + _c128 + _c130
    _c132 = _c125*c_r
    _c133 = _c65*_c9
    _c134 = _c132 + _c133*m_ur
    _c135 = _c131 + _c134
    _c136 = J_y*_c67
    _c137 = _c136*c_tf
    _c138 = _c109*k_tr
    _c139 = _c138*c_r
    _c140 = c_tr*k_r
    _c141 = _c109*_c140
    _c142 = _c137 + _c139 + _c141
    _c143 = _c136*c_f
    _c144 = _c67*_c7
    _c145 = _c143 + _c144*m_uf
    _c146 = _c142 + _c145
    _c147 = c_tr*m
    _c148 = _c9*c_tf
    _c149 = _c90*k_tf
    _c150 = _c101*k_tr + _c149*c_tr
    _c151 = _c105*k_tf
    _c152 = _c101*k_r + _c106*_c21 + _c127*c_r + _c129*k_r + _c149*c_r + _c151*_c9
    _c153 = _c147*_c148 + _c150 + _c152
    _c154 = _c7*c_tf
    _c155 = c_f*k_tr
    _c156 = c_tr*k_f
    _c157 = _c111*k_tr
    _c158 = _c109*_c155 + _c109*_c156 + _c112*_c20 + _c155*_c90 + _c156*_c90 + _c157*_c7
    _c159 = _c147*_c154 + _c158
    _c160 = _c113*_c9
    _c161 = _c1*m_uf
    _c162 = _c161*c_tr
    _c163 = _c162*_c2
    _c164 = c_f*k_r
    _c165 = c_r*k_f
    _c166 = _c7*k_r
    _c167 = _c21*c_f
    _c168 = _c20*c_r
    _c169 = _c9*k_f
    _c170 = _c1*_c16
    _c171 = _c15*_c2
    _c172 = _c104*_c164 + _c104*_c165 + _c105*_c167 + _c105*_c169 + _c109*_c164 + _c109*_c165 + _c111*_c166 + _c111*_c168 + _c120*_c170 + _c120*_c171 + _c164*_c90 + _c165*_c90 + _c166*_c91 + _c167*_c91 + _c168*_c91 + _c169*_c91
    _c173 = _c112*_c21 + _c157*_c9 + _c160*m + _c160*m_uf + 2*_c163 + _c172
    _c174 = _c103*_c7
    _c175 = _c1*c_tf
    _c176 = _c175*_c2
    _c177 = _c176*m_ur
    _c178 = _c106*_c20 + _c151*_c7 + _c174*m + _c174*m_ur + 2*_c177
    _c179 = _c176*c_tr
    _c180 = _c149*k_tr
    _c181 = k_tr*m
    _c182 = _c147*k_tf
    _c183 = _c147*c_tf
    _c184 = _c127*k_r + _c149*k_r + _c151*_c21
    _c185 = _c148*_c181 + _c180 + _c182*_c9 + _c183*_c21 + _c184
    _c186 = k_f*k_tr
    _c187 = _c138*k_f + _c157*_c20 + _c186*_c90
    _c188 = _c154*_c181 + _c182*_c7 + _c183*_c20 + _c187
    _c189 = _c127*k_f
    _c190 = J_y*_c113
    _c191 = J_y*c_tf
    _c192 = _c125*k_tr + _c156*_c191 + _c190*k_tf
    _c193 = _c189 + _c192
    _c194 = k_tf*m_ur
    _c195 = _c21*_c65
    _c196 = k_f*m_ur
    _c197 = J_y*_c103
    _c198 = _c116*k_tf + _c125*k_r + _c197*k_f
    _c199 = _c118*_c194 + _c148*_c196 + _c195*m_ur + _c198
    _c200 = _c133*c_tr + _c193 + _c199
    _c201 = _c138*k_r
    _c202 = _c136*k_tf + _c140*_c191 + _c197*k_tr
    _c203 = _c201 + _c202
    _c204 = k_tr*m_uf
    _c205 = _c7*m_uf
    _c206 = _c20*_c67
    _c207 = _c116*k_tr + _c136*k_f + _c190*k_r
    _c208 = _c117*_c204 + _c140*_c205 + _c206*m_uf + _c207
    _c209 = _c144*c_tf + _c203 + _c208
    _c210 = _c155*_c9
    _c211 = _c113*_c21
    _c212 = _c156*_c9
    _c213 = _c1*_c204
    _c214 = _c2*_c213
    _c215 = _c16*_c162
    _c216 = _c15*m_uf
    _c217 = _c216*c_tr
    _c218 = _c2*_c217
    _c219 = k_f*k_r
    _c220 = _c20*k_r
    _c221 = _c21*k_f
    _c222 = _c15*_c16
    _c223 = _c104*_c219 + _c105*_c221 + _c109*_c219 + _c111*_c220 + _c120*_c222 + _c219*_c90 + _c220*_c91 + _c221*_c91
    _c224 = _c157*_c21 + _c210*m + _c210*m_uf + _c211*m + _c211*m_uf + _c212*m + _c212*m_uf + 2*_c214 + 2*_c215 + 2*_c218 + _c223
    _c225 = _c117*k_tf
    _c226 = _c154*k_r
    _c227 = _c103*_c20
    _c228 = _c1*_c194
    _c229 = _c2*_c228
    _c230 = _c16*_c175
    _c231 = _c230*m_ur
    _c232 = _c2*c_tf
    _c233 = _c15*_c232
    _c234 = _c233*m_ur
    _c235 = _c151*_c20 + _c225*m + _c225*m_ur + _c226*m + _c226*m_ur + _c227*m + _c227*m_ur + 2*_c229 + 2*_c231 + 2*_c234
    _c236 = _c176*k_tr
    _c237 = _c1*k_tf
    _c238 = _c237*c_tr
    _c239 = _c2*_c238
    _c240 = _c230*c_tr
    _c241 = _c233*c_tr
    _c242 = _c181*k_tf
    _c243 = _c21*c_tf
    _c244 = J_y*k_tf
    _c245 = _c244*k_tr
    _c246 = k_r*k_tr
    _c247 = _c140*_c244 + _c191*_c246 + _c245*c_r
    _c248 = _c181*_c243 + _c182*_c21 + _c242*_c9 + _c247
    _c249 = _c20*c_tf
    _c250 = _c155*_c244 + _c156*_c244 + _c186*_c191
    _c251 = _c181*_c249 + _c182*_c20 + _c242*_c7 + _c250
    _c252 = _c155*_c21
    _c253 = _c186*_c9
    _c254 = _c156*_c21
    _c255 = _c16*_c213
    _c256 = _c15*_c204
    _c257 = _c2*_c256
    _c258 = _c16*_c217
    _c259 = _c20*m_uf
    _c260 = J_y*_c164
    _c261 = J_y*k_tr
    _c262 = J_y*_c156*k_r + _c165*_c261 + _c260*k_tr
    _c263 = _c140*_c259 + _c168*_c204 + _c205*_c246 + _c262
    _c264 = _c252*m + _c252*m_uf + _c253*m + _c253*m_uf + _c254*m + _c254*m_uf + 2*_c255 + 2*_c257 + 2*_c258 + _c263
    _c265 = k_tf*m
    _c266 = _c220*c_tf
    _c267 = _c16*_c228
    _c268 = _c15*_c194
    _c269 = _c2*_c268
    _c270 = _c15*c_tf
    _c271 = _c16*_c270
    _c272 = _c271*m_ur
    _c273 = _c165*_c244 + _c191*_c219 + _c260*k_tf
    _c274 = _c167*_c194 + _c169*_c194 + _c196*_c243 + _c273
    _c275 = _c166*_c194 + _c166*_c265 + _c168*_c194 + _c168*_c265 + _c266*m + _c266*m_ur + 2*_c267 + 2*_c269 + 2*_c272 + _c274
    _c276 = _c133*k_tr + _c148*_c156 + _c160*k_tf + _c195*c_tr
    _c277 = _c140*_c154 + _c144*k_tf + _c174*k_tr + _c206*c_tf
    _c278 = k_tf*k_tr
    _c279 = _c1*_c278
    _c280 = _c2*_c279
    _c281 = _c230*k_tr
    _c282 = _c16*_c238
    _c283 = _c233*k_tr
    _c284 = _c2*k_tf
    _c285 = _c15*c_tr
    _c286 = _c284*_c285
    _c287 = _c271*c_tr
    _c288 = _c245*k_r
    _c289 = _c21*_c242 + _c288
    _c290 = _c186*_c244
    _c291 = _c20*_c242 + _c290
    _c292 = _c186*_c21
    _c293 = _c16*_c256
    _c294 = _c219*_c261
    _c295 = _c246*_c259 + _c294
    _c296 = _c292*m + _c292*m_uf + 2*_c293 + _c295
    _c297 = _c16*_c268
    _c298 = _c219*_c244
    _c299 = _c194*_c221 + _c298
    _c300 = _c194*_c220 + _c220*_c265 + 2*_c297 + _c299
    _c301 = _c148*_c186 + _c156*_c243 + _c195*k_tr + _c210*k_tf + _c211*k_tf + _c212*k_tf
    _c302 = _c7*k_tf
    _c303 = _c140*_c249 + _c140*_c302 + _c154*_c246 + _c206*k_tf + _c225*k_tr + _c227*k_tr
    _c304 = _c16*_c279
    _c305 = _c15*_c278
    _c306 = _c2*_c305
    _c307 = _c271*k_tr
    _c308 = _c16*k_tf
    _c309 = _c285*_c308
    _c310 = _c186*_c243 + _c252*k_tf + _c253*k_tf + _c254*k_tf
    _c311 = _c20*k_tf
    _c312 = _c140*_c311 + _c168*_c278 + _c246*_c249 + _c246*_c302
    _c313 = _c246*_c311
    _c314 = _c292*k_tf
    _c315 = _c16*_c305
    _den = numpy.zeros((9,) + shape)
    numpy.multiply(_c90, _c91, out=_den[0:1])
    numpy.add(_c100, _c94, out=_den[1:2])
    numpy.add(_c108 + _c122, _c124, out=_den[2:3])
    numpy.add(_c135 + _c146 + _c153 + _c159 + _c173, _c178, out=_den[3:4])
    numpy.add(_c185 + _c188 + _c200 + _c209 + _c224 + _c235, 2*_c179, out=_den[4:5])
    numpy.add(2*_c236 + 2*_c239 + 2*_c240 + _c248 + _c251 + _c264 + _c275 + _c276 + _c277, 2*_c241, out=_den[5:6])
    numpy.add(2*_c280 + 2*_c281 + 2*_c282 + 2*_c283 + 2*_c286 + _c289 + _c291 + _c296 + _c300 + _c301 + _c303, 2*_c287, out=_den[6:7])
    numpy.add(2*_c304 + 2*_c306 + 2*_c307 + _c310 + _c312, 2*_c309, out=_den[7:8])
    numpy.add(_c313 + _c314, 2*_c315, out=_den[8:9])
    _den = numpy.moveaxis(_den.reshape((9,) + shape), (0,), (-1,))
    return _den


def tf_num(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Numerators of every output/input pair, highest power first, zero-padded to the denominator's length.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    num : numpy.ndarray, shape (..., 8, 2, 9)

    Index as num[..., OUTPUTS.index(y), INPUTS.index(u), :].
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c1 = a*c_f
    _c2 = b*c_r
    _c6 = a**2
    _c7 = _c6*c_f
    _c8 = b**2
    _c9 = _c8*c_r
    _c15 = a*k_f
    _c16 = b*k_r
    _c20 = _c6*k_f
    _c21 = _c8*k_r
    _c65 = c_f*c_tf
    _c67 = c_r*c_tr
    _c90 = J_y*m
    _c91 = m_uf*m_ur
    _c92 = _c90*_c91
    _c93 = _c90*m_ur
    _c94 = _c93*c_tf
    _c95 = _c90*m_uf
    _c96 = _c95*c_tr
    _c97 = J_y*_c91
    _c98 = _c91*m
    _c99 = _c7*_c98 + _c9*_c98 + _c93*c_f + _c95*c_r + _c97*c_f + _c97*c_r
    _c100 = _c96 + _c99
    _c101 = _c90*c_tf
    _c102 = _c101*c_tr
    _c103 = c_r*c_tf
    _c104 = J_y*m_ur
    _c105 = m*m_ur
    _c106 = _c105*c_tf
    _c107 = _c103*_c104 + _c103*_c90 + _c106*_c9 + _c93*k_tf
    _c108 = _c102 + _c107
    _c109 = J_y*m_uf
    _c110 = _c109*_c67
    _c111 = m*m_uf
    _c112 = _c111*c_tr
    _c113 = c_f*c_tr
    _c114 = _c109*_c113 + _c112*_c7 + _c113*_c90 + _c95*k_tr
    _c115 = c_f*c_r
    _c116 = J_y*_c115
    _c117 = _c7*c_r
    _c118 = _c9*c_f
    _c119 = _c1*_c2
    _c120 = 2*_c91
    _c121 = _c105*_c118 + _c111*_c117 + _c115*_c90 + _c116*m_uf + _c116*m_ur + _c117*_c91 + _c118*_c91 + _c119*_c120 + _c20*_c98 + _c21*_c98 + _c93*k_f + _c95*k_r + _c97*k_f + _c97*k_r
    _c122 = _c110 + _c112*_c9 + _c114 + _c121
    _c123 = _c104*_c65
    _c124 = _c106*_c7 + _c123
    _c125 = J_y*_c65
    _c126 = _c125*c_tr
    _c127 = _c104*k_tf
    _c128 = _c127*c_f
    _c129 = _c104*c_tf
    _c130 = _c129*k_f
    _c131 = _c126 + _c128 + _c130
    _c132 = _c125*c_r
    _c133 = _c65*_c9
    _c134 = _c132 + _c133*m_ur
    _c135 = _c131 + _c134
    _c136 = J_y*_c67
    _c137 = _c136*c_tf
    _c138 = _c109*k_tr
    _c139 = _c138*c_r
    _c140 = c_tr*k_r
    _c141 = _c109*_c140
    _c142 = _c137 + _c139 + _c141
    _c143 = _c136*c_f
    _c144 = _c67*_c7
    _c145 = _c143 + _c144*m_uf
    _c146 = _c142 + _c145
    _c147 = c_tr*m
    _c148 = _c9*c_tf
    _c149 = _c90*k_tf
    _c150 = _c101*k_tr + _c149*c_tr
    _c151 = _c105*k_tf
    _c152 = _c101*k_r + _c106*_c21 + _c127*c_r + _c129*k_r + _c149*c_r + _c151*_c9
    _c153 = _c147*_c148 + _c150 + _c152
    _c154 = _c7*c_tf
    _c155 = c_f*k_tr
    _c156 = c_tr*k_f
    _c157 = _c111*k_tr
    _c158 = _c109*_c155 + _c109*_c156 + _c112*_c20 + _c155*_c90 + _c156*_c90 + _c157*_c7
    _c159 = _c147*_c154 + _c158
    _c160 = _c113*_c9
    _c161 = _c1*m_uf
    _c162 = _c161*c_tr
    _c163 = _c162*_c2
    _c164 = c_f*k_r
    _c165 = c_r*k_f
    _c166 = _c7*k_r
    _c167 = _c21*c_f
    _c168 = _c20*c_r
    _c169 = _c9*k_f
    _c170 = _c1*_c16
    _c171 = _c15*_c2
    _c172 = _c104*_c164 + _c104*_c165 + _c105*_c167 + _c105*_c169 + _c109*_c164 + _c109*_c165 + _c111*_c166 + _c111*_c168 + _c120*_c170 + _c120*_c171 + _c164*_c90 + _c165*_c90 + _c166*_c91 + _c167*_c91 + _c168*_c91 + _c169*_c91
    _c173 = _c112*_c21 + _c157*_c9 + _c160*m + _c160*m_uf + 2*_c163 + _c172
    _c174 = _c103*_c7
    _c175 = _c1*c_tf
    _c176 = _c175*_c2
    _c177 = _c176*m_ur
    _c178 = _c106*_c20 + _c151*_c7 + _c174*m + _c174*m_ur + 2*_c177
    _c179 = _c176*c_tr
    _c180 = _c149*k_tr
    _c181 = k_tr*m
    _c182 = _c147*k_tf
    _c183 = _c147*c_tf
    _c184 = _c127*k_r + _c149*k_r + _c151*_c21
    _c185 = _c148*_c181 + _c180 + _c182*_c9 + _c183*_c21 + _c184
    _c186 = k_f*k_tr
    _c187 = _c138*k_f + _c157*_c20 + _c186*_c90
    _c188 = _c154*_c181 + _c182*_c7 + _c183*_c20 + _c187
    _c189 = _c127*k_f
    _c190 = J_y*_c113
    _c191 = J_y*c_tf
    _c192 = _c125*k_tr + _c156*_c191 + _c190*k_tf
    _c193 = _c189 + _c192
    _c194 = k_tf*m_ur
    _c195 = _c21*_c65
    _c196 = k_f*m_ur
    _c197 = J_y*_c103
    _c198 = _c116*k_tf + _c125*k_r + _c197*k_f
    _c199 = _c118*_c194 + _c148*_c196 + _c195*m_ur + _c198
    _c200 = _c133*c_tr + _c193 + _c199
    _c201 = _c138*k_r
    _c202 = _c136*k_tf + _c140*_c191 + _c197*k_tr
    _c203 = _c201 + _c202
    _c204 = k_tr*m_uf
    _c205 = _c7*m_uf
    _c206 = _c20*_c67
    _c207 = _c116*k_tr + _c136*k_f + _c190*k_r
    _c208 = _c117*_c204 + _c140*_c205 + _c206*m_uf + _c207
    _c209 = _c144*c_tf + _c203 + _c208
    _c210 = _c155*_c9
    _c211 = _c113*_c21
    _c212 = _c156*_c9
    _c213 = _c1*_c204
    _c214 = _c2*_c213
    _c215 = _c16*_c162
    _c216 = _c15*m_uf
    _c217 = _c216*c_tr
    _c218 = _c2*_c217
    _c219 = k_f*k_r
    _c220 = _c20*k_r
    _c221 = _c21*k_f
    _c222 = _c15*_c16
    _c223 = _c104*_c219 + _c105*_c221 + _c109*_c219 + _c111*_c220 + _c120*_c222 + _c219*_c90 + _c220*_c91 + _c221*_c91
    _c224 = _c157*_c21 + _c210*m + _c210*m_uf + _c211*m + _c211*m_uf + _c212*m + _c212*m_uf + 2*_c214 + 2*_c215 + 2*_c218 + _c223
    _c225 = _c117*k_tf
    _c226 = _c154*k_r
    _c227 = _c103*_c20
    _c228 = _c1*_c194
    _c229 = _c2*_c228
    _c230 = _c16*_c175
    _c231 = _c230*m_ur
    _c232 = _c2*c_tf
    _c233 = _c15*_c232
    _c234 = _c233*m_ur
    _c235 = _c151*_c20 + _c225*m + _c225*m_ur + _c226*m + _c226*m_ur + _c227*m + _c227*m_ur + 2*_c229 + 2*_c231 + 2*_c234
    _c236 = _c176*k_tr
    _c237 = _c1*k_tf
    _c238 = _c237*c_tr
    _c239 = _c2*_c238
    _c240 = _c230*c_tr
    _c241 = _c233*c_tr
    _c242 = _c181*k_tf
    _c243 = _c21*c_tf
    _c244 = J_y*k_tf
    _c245 = _c244*k_tr
    _c246 = k_r*k_tr
    _c247 = _c140*_c244 + _c191*_c246 + _c245*c_r
    _c248 = _c181*_c243 + _c182*_c21 + _c242*_c9 + _c247
    _c249 = _c20*c_tf
    _c250 = _c155*_c244 + _c156*_c244 + _c186*_c191
    _c251 = _c181*_c249 + _c182*_c20 + _c242*_c7 + _c250
    _c252 = _c155*_c21
    _c253 = _c186*_c9
    _c254 = _c156*_c21
    _c255 = _c16*_c213
    _c256 = _c15*_c204
    _c257 = _c2*_c256
    _c258 = _c16*_c217
    _c259 = _c20*m_uf
    _c260 = J_y*_c164
    _c261 = J_y*k_tr
    _c262 = J_y*_c156*k_r + _c165*_c261 + _c260*k_tr
    _c263 = _c140*_c259 + _c168*_c204 + _c205*_c246 + _c262
    _c264 = _c252*m + _c252*m_uf + _c253*m + _c253*m_uf + _c254*m + _c254*m_uf + 2*_c255 + 2*_c257 + 2*_c258 + _c263
    _c265 = k_tf*m
    _c266 = _c220*c_tf
    _c267 = _c16*_c228
    _c268 = _c15*_c194
    _c269 = _c2*_c268
    _c270 = _c15*c_tf
    _c271 = _c16*_c270
    _c272 = _c271*m_ur
    _c273 = _c165*_c244 + _c191*_c219 + _c260*k_tf
    _c274 = _c167*_c194 + _c169*_c194 + _c196*_c243 + _c273
    _c275 = _c166*_c194 + _c166*_c265 + _c168*_c194 + _c168*_c265 + _c266*m + _c266*m_ur + 2*_c267 + 2*_c269 + 2*_c272 + _c274
    _c276 = _c133*k_tr + _c148*_c156 + _c160*k_tf + _c195*c_tr
    _c277 = _c140*_c154 + _c144*k_tf + _c174*k_tr + _c206*c_tf
    _c278 = k_tf*k_tr
    _c279 = _c1*_c278
    _c280 = _c2*_c279
    _c281 = _c230*k_tr
    _c282 = _c16*_c238
    _c283 = _c233*k_tr
    _c284 = _c2*k_tf
    _c285 = _c15*c_tr
    _c286 = _c284*_c285
    _c287 = _c271*c_tr
    _c288 = _c245*k_r
    _c289 = _c21*_c242 + _c288
    _c290 = _c186*_c244
    _c291 = _c20*_c242 + _c290
    _c292 = _c186*_c21
    _c293 = _c16*_c256
    _c294 = _c219*_c261
    _c295 = _c246*_c259 + _c294
    _c296 = _c292*m + _c292*m_uf + 2*_c293 + _c295
    _c297 = _c16*_c268
    _c298 = _c219*_c244
    _c299 = _c194*_c221 + _c298
    _c300 = _c194*_c220 + _c220*_c265 + 2*_c297 + _c299
    _c301 = _c148*_c186 + _c156*_c243 + _c195*k_tr + _c210*k_tf + _c211*k_tf + _c212*k_tf
    _c302 = _c7*k_tf
    _c303 = _c140*_c249 + _c140*_c302 + _c154*_c246 + _c206*k_tf + _c225*k_tr + _c227*k_tr
    _c304 = _c16*_c279
    _c305 = _c15*_c278
    _c306 = _c2*_c305
    _c307 = _c271*k_tr
    _c308 = _c16*k_tf
    _c309 = _c285*_c308
    _c310 = _c186*_c243 + _c252*k_tf + _c253*k_tf + _c254*k_tf
    _c311 = _c20*k_tf
    _c312 = _c140*_c311 + _c168*_c278 + _c246*_c249 + _c246*_c302
    _c313 = _c246*_c311
    _c314 = _c292*k_tf
    _c315 = _c16*_c305
    _c316 = _c135 + _c177
    _c317 = _c179 + _c200 + _c229 + _c231 + _c234
    _c318 = _c236 + _c239 + _c240 + _c241
    _c319 = _c250 + _c267 + _c269 + _c272 + _c274 + _c276 + _c318
    _c320 = _c280 + _c281 + _c282 + _c283 + _c286 + _c287
    _c321 = _c290 + _c297 + _c299 + _c301 + _c320
    _c322 = _c304 + _c306 + _c307 + _c309
    _c323 = _c310 + _c322
    _c324 = _c314 + _c315
    _c325 = _c146 + _c163
    _c326 = _c179 + _c209 + _c214 + _c215 + _c218
    _c327 = _c247 + _c255 + _c257 + _c258 + _c263 + _c277 + _c318
    _c328 = _c288 + _c293 + _c295 + _c303 + _c320
    _c329 = _c312 + _c322
    _c330 = _c313 + _c315
    _c331 = _c1*_c106
    _c332 = _c1*_c103
    _c333 = _c1*_c183
    _c334 = _c1*_c151
    _c335 = _c106*_c15
    _c336 = _c2*_c65
    _c337 = _c332*m + _c332*m_ur + _c333 + _c334 + _c335 + _c336*m_ur
    _c338 = _c1*c_r
    _c339 = _c194*c_f
    _c340 = _c175*k_r
    _c341 = _c175*_c181
    _c342 = _c16*_c65
    _c343 = _c1*_c182
    _c344 = _c103*_c15
    _c345 = _c15*_c183
    _c346 = _c15*_c151
    _c347 = _c175*_c67 + _c336*c_tr
    _c348 = _c194*_c338 + _c196*_c232 + _c2*_c339 + _c265*_c338 + _c340*m + _c340*m_ur + _c341 + _c342*m_ur + _c343 + _c344*m + _c344*m_ur + _c345 + _c346 + _c347
    _c349 = _c1*k_r
    _c350 = _c1*_c242
    _c351 = _c15*c_r
    _c352 = _c194*k_f
    _c353 = _c270*k_r
    _c354 = _c181*_c270
    _c355 = _c16*c_tf
    _c356 = _c15*_c182
    _c357 = _c113*_c284 + _c140*_c175 + _c156*_c232 + _c237*_c67 + _c270*_c67 + _c332*k_tr + _c336*k_tr + _c342*c_tr
    _c358 = _c16*_c339 + _c194*_c349 + _c194*_c351 + _c196*_c355 + _c2*_c352 + _c265*_c349 + _c265*_c351 + _c350 + _c353*m + _c353*m_ur + _c354 + _c356 + _c357
    _c359 = _c15*k_r
    _c360 = _c15*_c242
    _c361 = _c15*k_tf
    _c362 = _c113*_c308 + _c140*_c237 + _c140*_c270 + _c155*_c284 + _c156*_c284 + _c156*_c355 + _c175*_c246 + _c186*_c232 + _c278*_c338 + _c342*k_tr + _c344*k_tr + _c361*_c67
    _c363 = _c16*_c352 + _c194*_c359 + _c265*_c359 + _c360 + _c362
    _c364 = _c140*_c361 + _c155*_c308 + _c156*_c308 + _c186*_c284 + _c186*_c355 + _c237*_c246 + _c246*_c270 + _c278*_c351
    _c365 = _c186*_c308 + _c246*_c361
    _c366 = _c112*_c2
    _c367 = -_c366
    _c368 = _c113*_c2
    _c369 = _c183*_c2
    _c370 = _c157*_c2
    _c371 = _c112*_c16
    _c372 = -_c161*_c67 - _c368*m - _c368*m_uf - _c369 - _c370 - _c371
    _c373 = _c155*_c2
    _c374 = _c113*_c16
    _c375 = _c181*_c232
    _c376 = _c156*_c2
    _c377 = _c182*_c2
    _c378 = _c16*_c183
    _c379 = _c157*_c16
    _c380 = -_c140*_c161 - _c204*_c338 - _c216*_c67 - _c347 - _c373*m - _c373*m_uf - _c374*m - _c374*m_uf - _c375 - _c376*m - _c376*m_uf - _c377 - _c378 - _c379
    _c381 = _c155*_c16
    _c382 = _c186*_c2
    _c383 = _c2*_c242
    _c384 = _c181*_c355
    _c385 = _c156*_c16
    _c386 = _c16*_c182
    _c387 = -_c140*_c216 - _c161*_c246 - _c204*_c351 - _c357 - _c381*m - _c381*m_uf - _c382*m - _c382*m_uf - _c383 - _c384 - _c385*m - _c385*m_uf - _c386
    _c388 = _c16*_c186
    _c389 = _c16*_c242
    _c390 = -_c216*_c246 - _c362 - _c388*m - _c388*m_uf - _c389
    _c391 = -_c364
    _c392 = -_c365
    _c393 = -_c92
    _num = numpy.zeros((144,) + shape)
    _num[2] = _c123
    _num[3] = _c316
    _num[4] = _c317
    _num[5] = _c319
    _num[6] = _c321
    _num[7] = _c323
    _num[8] = _c324
    _num[11] = _c110
    _num[12] = _c325
    _num[13] = _c326
    _num[14] = _c327
    _num[15] = _c328
    _num[16] = _c329
    _num[17] = _c330
    _num[20] = _c331
    _num[21] = _c337
    _num[22] = _c348
    _num[23] = _c358
    _num[24] = _c363
    _num[25] = _c364
    _num[26] = _c365
    _num[29] = _c367
    _num[30] = _c372
    _num[31] = _c380
    _num[32] = _c387
    _num[33] = _c390
    _num[34] = _c391
    _num[35] = _c392
    numpy.negative(_c94, out=_num[37:38])
    numpy.negative(_c108, out=_num[38:39])
    numpy.add(-_c137, -_c153, out=_num[39:40])
    numpy.add(-_c185, -_c202, out=_num[40:41])
    numpy.negative(_c248, out=_num[41:42])
    numpy.negative(_c289, out=_num[42:43])
    numpy.add(_c110, -_c366*a, out=_num[47:48])
    numpy.add(_c142 - _c369*a - _c370*a, -_c371*a, out=_num[48:49])
    numpy.add(_c203 - _c375*a - _c377*a - _c378*a, -_c379*a, out=_num[49:50])
    numpy.add(_c247 - _c383*a - _c384*a, -_c386*a, out=_num[50:51])
    numpy.add(_c288, -_c389*a, out=_num[51:52])
    numpy.add(_c123, -_c331*b, out=_num[56:57])
    numpy.add(_c131 - _c333*b - _c334*b, -_c335*b, out=_num[57:58])
    numpy.add(_c193 - _c341*b - _c343*b - _c345*b, -_c346*b, out=_num[58:59])
    numpy.add(_c250 - _c350*b - _c354*b, -_c356*b, out=_num[59:60])
    numpy.add(_c290, -_c360*b, out=_num[60:61])
    numpy.negative(_c96, out=_num[64:65])
    numpy.add(-_c102, -_c114, out=_num[65:66])
    numpy.add(-_c126 - _c150, -_c159, out=_num[66:67])
    numpy.add(-_c180 - _c188, -_c192, out=_num[67:68])
    numpy.negative(_c251, out=_num[68:69])
    numpy.negative(_c291, out=_num[69:70])
    _num[72] = _c393
    numpy.negative(_c100, out=_num[73:74])
    numpy.negative(_c122, out=_num[74:75])
    numpy.add(-_c139 - _c141 - _c145 - _c158, -_c173, out=_num[75:76])
    numpy.add(-_c187 - _c201 - _c208, -_c224, out=_num[76:77])
    numpy.negative(_c264, out=_num[77:78])
    numpy.negative(_c296, out=_num[78:79])
    numpy.add(_c143, -_c119*_c147, out=_num[84:85])
    numpy.add(-_c119*_c181 - _c147*_c170 + _c207, -_c147*_c171, out=_num[85:86])
    numpy.add(-_c147*_c222 - _c170*_c181 + _c262, -_c171*_c181, out=_num[86:87])
    numpy.add(_c294, -_c181*_c222, out=_num[87:88])
    numpy.add(_c132, -_c176*m, out=_num[93:94])
    numpy.add(-_c119*_c265 + _c198 - _c230*m, -_c233*m, out=_num[94:95])
    numpy.add(-_c170*_c265 - _c171*_c265 + _c273, -_c271*m, out=_num[95:96])
    numpy.add(_c298, -_c222*_c265, out=_num[96:97])
    _num[99] = _c393
    numpy.add(-_c94, -_c99, out=_num[100:101])
    numpy.add(-_c107 - _c121, -_c124, out=_num[101:102])
    numpy.add(-_c128 - _c130 - _c134 - _c152 - _c172, -_c178, out=_num[102:103])
    numpy.add(-_c184 - _c189 - _c199 - _c223, -_c235, out=_num[103:104])
    numpy.negative(_c275, out=_num[104:105])
    numpy.negative(_c300, out=_num[105:106])
    _num[108] = _c123
    _num[109] = _c316
    _num[110] = _c317
    _num[111] = _c319
    _num[112] = _c321
    _num[113] = _c323
    _num[114] = _c324
    _num[117] = _c110
    _num[118] = _c325
    _num[119] = _c326
    _num[120] = _c327
    _num[121] = _c328
    _num[122] = _c329
    _num[123] = _c330
    _num[126] = _c331
    _num[127] = _c337
    _num[128] = _c348
    _num[129] = _c358
    _num[130] = _c363
    _num[131] = _c364
    _num[132] = _c365
    _num[135] = _c367
    _num[136] = _c372
    _num[137] = _c380
    _num[138] = _c387
    _num[139] = _c390
    _num[140] = _c391
    _num[141] = _c392
    _num = numpy.moveaxis(_num.reshape((8, 2, 9) + shape), (0, 1, 2), (-3, -2, -1))
    return _num


def impedance_matrices(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Matrices of Z(s) = M s^2 + C s + K of the coordinates and internal states [q; w]: M = diag(M, 0), C = [[C, 0], [-Gv, E]], K = [[K, Kw], [-Gq, -Gw]].

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 4, 4)
    C : numpy.ndarray, shape (..., 4, 4)
    K : numpy.ndarray, shape (..., 4, 4)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c1 = a*c_f
    _c2 = b*c_r
    _c3 = _c1 - _c2
    _c4 = -c_f
    _c5 = -c_r
    _c6 = a**2
    _c7 = _c6*c_f
    _c8 = b**2
    _c9 = _c8*c_r
    _c11 = -_c1
    _c15 = a*k_f
    _c16 = b*k_r
    _c17 = _c15 - _c16
    _c18 = -k_f
    _c19 = -k_r
    _c20 = _c6*k_f
    _c21 = _c8*k_r
    _c23 = -_c15
    _M = numpy.zeros((16,) + shape)
    _M[0] = m
    _M[5] = J_y
    _M[10] = m_uf
    _M[15] = m_ur
    _M = numpy.moveaxis(_M.reshape((4, 4) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((16,) + shape)
    numpy.add(c_f, c_r, out=_C[0:1])
    _C[1] = _c3
    _C[2] = _c4
    _C[3] = _c5
    _C[4] = _c3
    numpy.add(_c7, _c9, out=_C[5:6])
    _C[6] = _c11
    _C[7] = _c2
    _C[8] = _c4
    _C[9] = _c11
    numpy.add(c_f, c_tf, out=_C[10:11])
    _C[12] = _c5
    _C[13] = _c2
    numpy.add(c_r, c_tr, out=_C[15:16])
    _C = numpy.moveaxis(_C.reshape((4, 4) + shape), (0, 1), (-2, -1))
    _K = numpy.zeros((16,) + shape)
    numpy.add(k_f, k_r, out=_K[0:1])
    _K[1] = _c17
    _K[2] = _c18
    _K[3] = _c19
    _K[4] = _c17
    numpy.add(_c20, _c21, out=_K[5:6])
    _K[6] = _c23
    _K[7] = _c16
    _K[8] = _c18
    _K[9] = _c23
    numpy.add(k_f, k_tf, out=_K[10:11])
    _K[12] = _c19
    _K[13] = _c16
    numpy.add(k_r, k_tr, out=_K[15:16])
    _K = numpy.moveaxis(_K.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _M, _C, _K


def impedance_input_matrices(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Input matrices [B0; Hu] and [B1; Hd] of the coordinates and internal states [q; w].

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 4, 2)
    B1 : numpy.ndarray, shape (..., 4, 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _B0 = numpy.zeros((8,) + shape)
    _B0[4] = k_tf
    _B0[7] = k_tr
    _B0 = numpy.moveaxis(_B0.reshape((4, 2) + shape), (0, 1), (-2, -1))
    _B1 = numpy.zeros((8,) + shape)
    _B1[4] = c_tf
    _B1[7] = c_tr
    _B1 = numpy.moveaxis(_B1.reshape((4, 2) + shape), (0, 1), (-2, -1))
    return _B0, _B1


def output_maps(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Output maps of y = Cq x + Cv x' + Ca x'' + Du u + Dd u' over x = [q; w] (used for the transfer functions).

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Cq : numpy.ndarray, shape (..., 8, 4)
    Cv : numpy.ndarray, shape (..., 8, 4)
    Ca : numpy.ndarray, shape (..., 8, 4)
    Du : numpy.ndarray, shape (..., 8, 2)
    Dd : numpy.ndarray, shape (..., 8, 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _Cq = numpy.zeros((32,) + shape)
    _Cq[0] = 1
    _Cq[5] = 1
    _Cq[8] = 1
    _Cq[9] = a
    _Cq[10] = -1
    _Cq[12] = 1
    numpy.negative(b, out=_Cq[13:14])
    _Cq[15] = -1
    _Cq[18] = 1
    _Cq[23] = 1
    _Cq = numpy.moveaxis(_Cq.reshape((8, 4) + shape), (0, 1), (-2, -1))
    _Cv = numpy.zeros((32,) + shape)
    _Cv = numpy.moveaxis(_Cv.reshape((8, 4) + shape), (0, 1), (-2, -1))
    _Ca = numpy.zeros((32,) + shape)
    _Ca[24] = 1
    _Ca[29] = 1
    _Ca = numpy.moveaxis(_Ca.reshape((8, 4) + shape), (0, 1), (-2, -1))
    _Du = numpy.zeros((16,) + shape)
    _Du[8] = -1
    _Du[11] = -1
    _Du = numpy.moveaxis(_Du.reshape((8, 2) + shape), (0, 1), (-2, -1))
    _Dd = numpy.zeros((16,) + shape)
    _Dd = numpy.moveaxis(_Dd.reshape((8, 2) + shape), (0, 1), (-2, -1))
    return _Cq, _Cv, _Ca, _Du, _Dd



def static_residual(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'half_car_4dof' has its static equilibrium in closed form, so it has no static_residual; call static_equilibrium() for the operating point.")


def static_jacobian(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'half_car_4dof' has its static equilibrium in closed form, so it has no static_jacobian; call static_equilibrium() for the operating point.")


def rhs_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m = params[_i, 0]
        J_y = params[_i, 1]
        k_f = params[_i, 2]
        k_r = params[_i, 3]
        c_f = params[_i, 4]
        c_r = params[_i, 5]
        a = params[_i, 6]
        b = params[_i, 7]
        m_uf = params[_i, 8]
        m_ur = params[_i, 9]
        k_tf = params[_i, 10]
        k_tr = params[_i, 11]
        c_tf = params[_i, 12]
        c_tr = params[_i, 13]
        z = state[_i, 0]
        theta = state[_i, 1]
        z_uf = state[_i, 2]
        z_ur = state[_i, 3]
        z__dot = state[_i, 4]
        theta__dot = state[_i, 5]
        z_uf__dot = state[_i, 6]
        z_ur__dot = state[_i, 7]
        y_f = inputs[_i, 0]
        y_r = inputs[_i, 1]
        y_f__dot = input_rates[_i, 0]
        y_r__dot = input_rates[_i, 1]
        _c1 = a*c_f
        _c2 = b*c_r
        _c6 = a**2
        _c7 = _c6*c_f
        _c8 = b**2
        _c9 = _c8*c_r
        _c15 = a*k_f
        _c16 = b*k_r
        _c20 = _c6*k_f
        _c21 = _c8*k_r
        _c26 = 1/m
        _c35 = 1/J_y
        _c45 = 1/m_uf
        _c52 = 1/m_ur
        _c80 = k_r*z
        _c81 = c_r*z__dot
        _c82 = k_r*z_ur
        _c83 = c_r*z_ur__dot
        _c84 = _c16*theta
        _c85 = _c2*theta__dot
        _c86 = _c1*theta__dot + _c15*theta + c_f*z__dot - c_f*z_uf__dot + k_f*z - k_f*z_uf
        _c87 = _c26*(-_c80 - _c81 + _c82 + _c83 + _c84 + _c85 - _c86)
        _c88 = _c35*(-_c1*z__dot - _c15*z - _c16*z_ur - _c2*z_ur__dot - _c20*theta - _c21*theta - _c7*theta__dot - _c9*theta__dot + a*c_f*z_uf__dot + a*k_f*z_uf + b*c_r*z__dot + b*k_r*z)
        out[_i, 0] = z__dot
        out[_i, 1] = theta__dot
        out[_i, 2] = z_uf__dot
        out[_i, 3] = z_ur__dot
        out[_i, 4] = _c87
        out[_i, 5] = _c88
        out[_i, 6] = _c45*(_c86 + c_tf*y_f__dot - c_tf*z_uf__dot + k_tf*y_f - k_tf*z_uf)
        out[_i, 7] = _c52*(_c80 + _c81 - _c82 - _c83 - _c84 - _c85 + c_tr*y_r__dot - c_tr*z_ur__dot + k_tr*y_r - k_tr*z_ur)


def rhs_jacobian_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs_jacobian of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m = params[_i, 0]
        J_y = params[_i, 1]
        k_f = params[_i, 2]
        k_r = params[_i, 3]
        c_f = params[_i, 4]
        c_r = params[_i, 5]
        a = params[_i, 6]
        b = params[_i, 7]
        m_uf = params[_i, 8]
        m_ur = params[_i, 9]
        k_tf = params[_i, 10]
        k_tr = params[_i, 11]
        c_tf = params[_i, 12]
        c_tr = params[_i, 13]
        _c0 = c_f + c_r
        _c1 = a*c_f
        _c2 = b*c_r
        _c3 = _c1 - _c2
        _c6 = a**2
        _c7 = _c6*c_f
        _c8 = b**2
        _c9 = _c8*c_r
        _c10 = _c7 + _c9
        _c12 = c_f + c_tf
        _c13 = c_r + c_tr
        _c14 = k_f + k_r
        _c15 = a*k_f
        _c16 = b*k_r
        _c17 = _c15 - _c16
        _c20 = _c6*k_f
        _c21 = _c8*k_r
        _c22 = _c20 + _c21
        _c24 = k_f + k_tf
        _c25 = k_r + k_tr
        _c26 = 1/m
        _c29 = _c26*k_f
        _c30 = _c26*k_r
        _c33 = _c26*c_f
        _c34 = _c26*c_r
        _c35 = 1/J_y
        _c38 = _c15*_c35
        _c39 = -_c16*_c35
        _c42 = _c1*_c35
        _c43 = _c2*_c35
        _c44 = -_c43
        _c45 = 1/m_uf
        _c46 = _c45*k_f
        _c47 = _c15*_c45
        _c49 = _c45*c_f
        _c50 = _c1*_c45
        _c52 = 1/m_ur
        _c53 = _c52*k_r
        _c54 = -_c16*_c52
        _c56 = _c52*c_r
        _c57 = -_c2*_c52
        _c70 = -_c14*_c26
        _c71 = -_c17
        _c72 = _c26*_c71
        _c73 = -_c0*_c26
        _c74 = -_c3
        _c75 = _c26*_c74
        _c76 = _c35*_c71
        _c77 = -_c22*_c35
        _c78 = _c35*_c74
        _c79 = -_c10*_c35
        out[_i, 0, 4] = 1
        out[_i, 1, 5] = 1
        out[_i, 2, 6] = 1
        out[_i, 3, 7] = 1
        out[_i, 4, 0] = _c70
        out[_i, 4, 1] = _c72
        out[_i, 4, 2] = _c29
        out[_i, 4, 3] = _c30
        out[_i, 4, 4] = _c73
        out[_i, 4, 5] = _c75
        out[_i, 4, 6] = _c33
        out[_i, 4, 7] = _c34
        out[_i, 5, 0] = _c76
        out[_i, 5, 1] = _c77
        out[_i, 5, 2] = _c38
        out[_i, 5, 3] = _c39
        out[_i, 5, 4] = _c78
        out[_i, 5, 5] = _c79
        out[_i, 5, 6] = _c42
        out[_i, 5, 7] = _c44
        out[_i, 6, 0] = _c46
        out[_i, 6, 1] = _c47
        out[_i, 6, 2] = -_c24*_c45
        out[_i, 6, 4] = _c49
        out[_i, 6, 5] = _c50
        out[_i, 6, 6] = -_c12*_c45
        out[_i, 7, 0] = _c53
        out[_i, 7, 1] = _c54
        out[_i, 7, 3] = -_c25*_c52
        out[_i, 7, 4] = _c56
        out[_i, 7, 5] = _c57
        out[_i, 7, 7] = -_c13*_c52


def outputs_kernel(state, inputs, input_rates, params, out):
    """Row by row, outputs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m = params[_i, 0]
        J_y = params[_i, 1]
        k_f = params[_i, 2]
        k_r = params[_i, 3]
        c_f = params[_i, 4]
        c_r = params[_i, 5]
        a = params[_i, 6]
        b = params[_i, 7]
        z = state[_i, 0]
        theta = state[_i, 1]
        z_uf = state[_i, 2]
        z_ur = state[_i, 3]
        z__dot = state[_i, 4]
        theta__dot = state[_i, 5]
        z_uf__dot = state[_i, 6]
        z_ur__dot = state[_i, 7]
        y_f = inputs[_i, 0]
        y_r = inputs[_i, 1]
        _c1 = a*c_f
        _c2 = b*c_r
        _c6 = a**2
        _c7 = _c6*c_f
        _c8 = b**2
        _c9 = _c8*c_r
        _c15 = a*k_f
        _c16 = b*k_r
        _c20 = _c6*k_f
        _c21 = _c8*k_r
        _c26 = 1/m
        _c35 = 1/J_y
        _c80 = k_r*z
        _c81 = c_r*z__dot
        _c82 = k_r*z_ur
        _c83 = c_r*z_ur__dot
        _c84 = _c16*theta
        _c85 = _c2*theta__dot
        _c86 = _c1*theta__dot + _c15*theta + c_f*z__dot - c_f*z_uf__dot + k_f*z - k_f*z_uf
        _c87 = _c26*(-_c80 - _c81 + _c82 + _c83 + _c84 + _c85 - _c86)
        _c88 = _c35*(-_c1*z__dot - _c15*z - _c16*z_ur - _c2*z_ur__dot - _c20*theta - _c21*theta - _c7*theta__dot - _c9*theta__dot + a*c_f*z_uf__dot + a*k_f*z_uf + b*c_r*z__dot + b*k_r*z)
        _c89 = -z_uf
        out[_i, 0] = z
        out[_i, 1] = theta
        out[_i, 2] = _c89 + a*theta + z
        out[_i, 3] = -b*theta + z - z_ur
        out[_i, 4] = -_c89 - y_f
        out[_i, 5] = -y_r + z_ur
        out[_i, 6] = _c87
        out[_i, 7] = _c88


def state_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, state_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m = params[0, _i]
        J_y = params[1, _i]
        k_f = params[2, _i]
        k_r = params[3, _i]
        c_f = params[4, _i]
        c_r = params[5, _i]
        a = params[6, _i]
        b = params[7, _i]
        m_uf = params[8, _i]
        m_ur = params[9, _i]
        k_tf = params[10, _i]
        k_tr = params[11, _i]
        c_tf = params[12, _i]
        c_tr = params[13, _i]
        _c0 = c_f + c_r
        _c1 = a*c_f
        _c2 = b*c_r
        _c3 = _c1 - _c2
        _c6 = a**2
        _c7 = _c6*c_f
        _c8 = b**2
        _c9 = _c8*c_r
        _c10 = _c7 + _c9
        _c12 = c_f + c_tf
        _c13 = c_r + c_tr
        _c14 = k_f + k_r
        _c15 = a*k_f
        _c16 = b*k_r
        _c17 = _c15 - _c16
        _c20 = _c6*k_f
        _c21 = _c8*k_r
        _c22 = _c20 + _c21
        _c24 = k_f + k_tf
        _c25 = k_r + k_tr
        _c26 = 1/m
        _c27 = -_c14*_c26
        _c28 = -_c17*_c26
        _c29 = _c26*k_f
        _c30 = _c26*k_r
        _c31 = -_c0*_c26
        _c32 = -_c26*_c3
        _c33 = _c26*c_f
        _c34 = _c26*c_r
        _c35 = 1/J_y
        _c36 = -_c17*_c35
        _c37 = -_c22*_c35
        _c38 = _c15*_c35
        _c39 = -_c16*_c35
        _c40 = -_c3*_c35
        _c41 = -_c10*_c35
        _c42 = _c1*_c35
        _c43 = _c2*_c35
        _c44 = -_c43
        _c45 = 1/m_uf
        _c46 = _c45*k_f
        _c47 = _c15*_c45
        _c48 = -_c24*_c45
        _c49 = _c45*c_f
        _c50 = _c1*_c45
        _c51 = -_c12*_c45
        _c52 = 1/m_ur
        _c53 = _c52*k_r
        _c54 = -_c16*_c52
        _c55 = -_c25*_c52
        _c56 = _c52*c_r
        _c57 = -_c2*_c52
        _c58 = -_c13*_c52
        out[_i, 0, 4] = 1
        out[_i, 1, 5] = 1
        out[_i, 2, 6] = 1
        out[_i, 3, 7] = 1
        out[_i, 4, 0] = _c27
        out[_i, 4, 1] = _c28
        out[_i, 4, 2] = _c29
        out[_i, 4, 3] = _c30
        out[_i, 4, 4] = _c31
        out[_i, 4, 5] = _c32
        out[_i, 4, 6] = _c33
        out[_i, 4, 7] = _c34
        out[_i, 5, 0] = _c36
        out[_i, 5, 1] = _c37
        out[_i, 5, 2] = _c38
        out[_i, 5, 3] = _c39
        out[_i, 5, 4] = _c40
        out[_i, 5, 5] = _c41
        out[_i, 5, 6] = _c42
        out[_i, 5, 7] = _c44
        out[_i, 6, 0] = _c46
        out[_i, 6, 1] = _c47
        out[_i, 6, 2] = _c48
        out[_i, 6, 4] = _c49
        out[_i, 6, 5] = _c50
        out[_i, 6, 6] = _c51
        out[_i, 7, 0] = _c53
        out[_i, 7, 1] = _c54
        out[_i, 7, 3] = _c55
        out[_i, 7, 4] = _c56
        out[_i, 7, 5] = _c57
        out[_i, 7, 7] = _c58
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 0, 2] = 0.0
            out[_i, 0, 3] = 0.0
            out[_i, 0, 5] = 0.0
            out[_i, 0, 6] = 0.0
            out[_i, 0, 7] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 1, 2] = 0.0
            out[_i, 1, 3] = 0.0
            out[_i, 1, 4] = 0.0
            out[_i, 1, 6] = 0.0
            out[_i, 1, 7] = 0.0
            out[_i, 2, 0] = 0.0
            out[_i, 2, 1] = 0.0
            out[_i, 2, 2] = 0.0
            out[_i, 2, 3] = 0.0
            out[_i, 2, 4] = 0.0
            out[_i, 2, 5] = 0.0
            out[_i, 2, 7] = 0.0
            out[_i, 3, 0] = 0.0
            out[_i, 3, 1] = 0.0
            out[_i, 3, 2] = 0.0
            out[_i, 3, 3] = 0.0
            out[_i, 3, 4] = 0.0
            out[_i, 3, 5] = 0.0
            out[_i, 3, 6] = 0.0
            out[_i, 6, 3] = 0.0
            out[_i, 6, 7] = 0.0
            out[_i, 7, 2] = 0.0
            out[_i, 7, 6] = 0.0


def state_input_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, state_input_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m = params[0, _i]
        J_y = params[1, _i]
        c_f = params[4, _i]
        c_r = params[5, _i]
        a = params[6, _i]
        b = params[7, _i]
        m_uf = params[8, _i]
        m_ur = params[9, _i]
        k_tf = params[10, _i]
        k_tr = params[11, _i]
        c_tf = params[12, _i]
        c_tr = params[13, _i]
        _c1 = a*c_f
        _c2 = b*c_r
        _c26 = 1/m
        _c33 = _c26*c_f
        _c34 = _c26*c_r
        _c35 = 1/J_y
        _c42 = _c1*_c35
        _c43 = _c2*_c35
        _c45 = 1/m_uf
        _c52 = 1/m_ur
        _c59 = _c45*c_tf
        _c60 = _c52*c_tr
        _c61 = _c33*_c59
        _c62 = _c34*_c60
        _c63 = _c42*_c59
        _c64 = -_c43*_c60
        _c65 = c_f*c_tf
        _c66 = (-_c65 - c_tf**2 + k_tf*m_uf)/m_uf**2
        _c67 = c_r*c_tr
        _c68 = (-_c67 - c_tr**2 + k_tr*m_ur)/m_ur**2
        out[_i, 2, 0] = _c59
        out[_i, 3, 1] = _c60
        out[_i, 4, 0] = _c61
        out[_i, 4, 1] = _c62
        out[_i, 5, 0] = _c63
        out[_i, 5, 1] = _c64
        out[_i, 6, 0] = _c66
        out[_i, 7, 1] = _c68
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 2, 1] = 0.0
            out[_i, 3, 0] = 0.0
            out[_i, 6, 1] = 0.0
            out[_i, 7, 0] = 0.0


def output_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, output_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m = params[0, _i]
        J_y = params[1, _i]
        k_f = params[2, _i]
        k_r = params[3, _i]
        c_f = params[4, _i]
        c_r = params[5, _i]
        a = params[6, _i]
        b = params[7, _i]
        _c0 = c_f + c_r
        _c1 = a*c_f
        _c2 = b*c_r
        _c3 = _c1 - _c2
        _c6 = a**2
        _c7 = _c6*c_f
        _c8 = b**2
        _c9 = _c8*c_r
        _c10 = _c7 + _c9
        _c14 = k_f + k_r
        _c15 = a*k_f
        _c16 = b*k_r
        _c17 = _c15 - _c16
        _c20 = _c6*k_f
        _c21 = _c8*k_r
        _c22 = _c20 + _c21
        _c26 = 1/m
        _c29 = _c26*k_f
        _c30 = _c26*k_r
        _c33 = _c26*c_f
        _c34 = _c26*c_r
        _c35 = 1/J_y
        _c38 = _c15*_c35
        _c39 = -_c16*_c35
        _c42 = _c1*_c35
        _c43 = _c2*_c35
        _c44 = -_c43
        _c69 = -b
        _c70 = -_c14*_c26
        _c71 = -_c17
        _c72 = _c26*_c71
        _c73 = -_c0*_c26
        _c74 = -_c3
        _c75 = _c26*_c74
        _c76 = _c35*_c71
        _c77 = -_c22*_c35
        _c78 = _c35*_c74
        _c79 = -_c10*_c35
        out[_i, 0, 0] = 1
        out[_i, 1, 1] = 1
        out[_i, 2, 0] = 1
        out[_i, 2, 1] = a
        out[_i, 2, 2] = -1
        out[_i, 3, 0] = 1
        out[_i, 3, 1] = _c69
        out[_i, 3, 3] = -1
        out[_i, 4, 2] = 1
        out[_i, 5, 3] = 1
        out[_i, 6, 0] = _c70
        out[_i, 6, 1] = _c72
        out[_i, 6, 2] = _c29
        out[_i, 6, 3] = _c30
        out[_i, 6, 4] = _c73
        out[_i, 6, 5] = _c75
        out[_i, 6, 6] = _c33
        out[_i, 6, 7] = _c34
        out[_i, 7, 0] = _c76
        out[_i, 7, 1] = _c77
        out[_i, 7, 2] = _c38
        out[_i, 7, 3] = _c39
        out[_i, 7, 4] = _c78
        out[_i, 7, 5] = _c79
        out[_i, 7, 6] = _c42
        out[_i, 7, 7] = _c44
        if fill:
            out[_i, 0, 1] = 0.0
            out[_i, 0, 2] = 0.0
            out[_i, 0, 3] = 0.0
            out[_i, 0, 4] = 0.0
            out[_i, 0, 5] = 0.0
            out[_i, 0, 6] = 0.0
            out[_i, 0, 7] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 2] = 0.0
            out[_i, 1, 3] = 0.0
            out[_i, 1, 4] = 0.0
            out[_i, 1, 5] = 0.0
            out[_i, 1, 6] = 0.0
            out[_i, 1, 7] = 0.0
            out[_i, 2, 3] = 0.0
            out[_i, 2, 4] = 0.0
            out[_i, 2, 5] = 0.0
            out[_i, 2, 6] = 0.0
            out[_i, 2, 7] = 0.0
            out[_i, 3, 2] = 0.0
            out[_i, 3, 4] = 0.0
            out[_i, 3, 5] = 0.0
            out[_i, 3, 6] = 0.0
            out[_i, 3, 7] = 0.0
            out[_i, 4, 0] = 0.0
            out[_i, 4, 1] = 0.0
            out[_i, 4, 3] = 0.0
            out[_i, 4, 4] = 0.0
            out[_i, 4, 5] = 0.0
            out[_i, 4, 6] = 0.0
            out[_i, 4, 7] = 0.0
            out[_i, 5, 0] = 0.0
            out[_i, 5, 1] = 0.0
            out[_i, 5, 2] = 0.0
            out[_i, 5, 4] = 0.0
            out[_i, 5, 5] = 0.0
            out[_i, 5, 6] = 0.0
            out[_i, 5, 7] = 0.0


def feedthrough_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, feedthrough_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m = params[0, _i]
        J_y = params[1, _i]
        c_f = params[4, _i]
        c_r = params[5, _i]
        a = params[6, _i]
        b = params[7, _i]
        m_uf = params[8, _i]
        m_ur = params[9, _i]
        c_tf = params[12, _i]
        c_tr = params[13, _i]
        _c1 = a*c_f
        _c2 = b*c_r
        _c26 = 1/m
        _c33 = _c26*c_f
        _c34 = _c26*c_r
        _c35 = 1/J_y
        _c42 = _c1*_c35
        _c43 = _c2*_c35
        _c45 = 1/m_uf
        _c52 = 1/m_ur
        _c59 = _c45*c_tf
        _c60 = _c52*c_tr
        _c61 = _c33*_c59
        _c62 = _c34*_c60
        _c63 = _c42*_c59
        _c64 = -_c43*_c60
        out[_i, 4, 0] = -1
        out[_i, 5, 1] = -1
        out[_i, 6, 0] = _c61
        out[_i, 6, 1] = _c62
        out[_i, 7, 0] = _c63
        out[_i, 7, 1] = _c64
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 2, 0] = 0.0
            out[_i, 2, 1] = 0.0
            out[_i, 3, 0] = 0.0
            out[_i, 3, 1] = 0.0
            out[_i, 4, 1] = 0.0
            out[_i, 5, 0] = 0.0


def tf_pair(output, input, *, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Numerator and denominator of one output/input pair (names as in OUTPUTS, INPUTS).

    Parameters
    ----------
    output, input : str
        Names as in OUTPUTS and INPUTS.
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front suspension spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 30000.0
        rear suspension spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient (body to front axle) [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient (body to rear axle) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels, 2 x 40 kg) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels, 2 x 40 kg) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres, 2 x 190000 N/m) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m) [N/m]
    c_tf : float or array_like, default 0.0
        front tyre damping coefficient (both front tyres) [N*s/m]
    c_tr : float or array_like, default 0.0
        rear tyre damping coefficient (both rear tyres) [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    (num, den) : tuple of numpy.ndarray
        Highest power of s first; num zero-padded to the denominator's length.
    """
    _k, _j = OUTPUTS.index(output), INPUTS.index(input)  # names no parameter can take
    num = tf_num(m=m, J_y=J_y, k_f=k_f, k_r=k_r, c_f=c_f, c_r=c_r, a=a, b=b, m_uf=m_uf, m_ur=m_ur, k_tf=k_tf, k_tr=k_tr, c_tf=c_tf, c_tr=c_tr, equilibrium=equilibrium)[..., _k, _j, :]
    return num, tf_den(m=m, J_y=J_y, k_f=k_f, k_r=k_r, c_f=c_f, c_r=c_r, a=a, b=b, m_uf=m_uf, m_ur=m_ur, k_tf=k_tf, k_tr=k_tr, c_tf=c_tf, c_tr=c_tr, equilibrium=equilibrium)
