# symveh-generated: written by `symveh generate` from half_car_interconnected.py; do not edit by hand.
# model-sha256: 6f57590520267952a6e59a99ce6ac9fd9da6f29d916b442f3d951915ad4b59f1
# sympy-version: 1.14.0
# symveh-version: 0.1.0
# body-sha256: 5df542079eb9a6367477314d83096ec137c9bc4322060e4eb4e1e5de1bba7066
"""Generated numeric code for the model 'half_car_interconnected': Half car with unsprung masses and a front-rear (Hydrolastic) interconnection.

Plain numpy, vectorized over parameter arrays: every argument broadcasts,
and every matrix comes back with its axes last, shape (..., rows, cols).
"""

import math

import numpy

MODEL = 'half_car_interconnected'
PARAMETERS = ('m', 'J_y', 'k_f', 'k_r', 'c_f', 'c_r', 'k_ic_sum', 'k_ic_diff', 'c_ic_sum', 'c_ic_diff', 'a', 'b', 'm_uf', 'm_ur', 'k_tf', 'k_tr', 'c_tf', 'c_tr')
UNITS = {'m': 'kg', 'J_y': 'kg*m**2', 'k_f': 'N/m', 'k_r': 'N/m', 'c_f': 'N*s/m', 'c_r': 'N*s/m', 'k_ic_sum': 'N/m', 'k_ic_diff': 'N/m', 'c_ic_sum': 'N*s/m', 'c_ic_diff': 'N*s/m', 'a': 'm', 'b': 'm', 'm_uf': 'kg', 'm_ur': 'kg', 'k_tf': 'N/m', 'k_tr': 'N/m', 'c_tf': 'N*s/m', 'c_tr': 'N*s/m'}
DEFAULTS = {'m': 2000.0, 'J_y': 2500.0, 'k_f': 20000.0, 'k_r': 20000.0, 'c_f': 3000.0, 'c_r': 3000.0, 'k_ic_sum': 10000.0, 'k_ic_diff': 0.0, 'c_ic_sum': 0.0, 'c_ic_diff': 0.0, 'a': 1.5, 'b': 1.0, 'm_uf': 80.0, 'm_ur': 80.0, 'k_tf': 380000.0, 'k_tr': 380000.0, 'c_tf': 0.0, 'c_tr': 0.0}
COORDINATES = ('z', 'theta', 'z_uf', 'z_ur')
INPUTS = ('y_f', 'y_r')
OUTPUTS = ('z', 'theta', 'front_travel', 'rear_travel', 'front_tyre_deflection', 'rear_tyre_deflection', 'body_acceleration', 'pitch_acceleration')
INTERNAL_STATES = ()
STATES = ('z', 'theta', 'z_uf', 'z_ur', 'z_dot', 'theta_dot', 'p_z_uf', 'p_z_ur')
NONLINEAR_STATES = ('z', 'theta', 'z_uf', 'z_ur', 'z_dot', 'theta_dot', 'z_uf_dot', 'z_ur_dot')
FORMS = 'agree'
FORMS_DETAIL = 'Newton and Lagrange forms agree for every coordinate.'
NUM_DEGREE = ((6, 6), (6, 6), (7, 6), (6, 7), (8, 6), (6, 8), (8, 8), (8, 8))
OPERATING_POINT = 'closed form'



class EquilibriumError(RuntimeError):
    """No static equilibrium the model can rest in, for some parameter set."""

def mass_matrix(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Mass matrix M of the linear model.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _M = numpy.zeros((16,) + shape)
    _M[0] = m
    _M[5] = J_y
    _M[10] = m_uf
    _M[15] = m_ur
    _M = numpy.moveaxis(_M.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _M


def damping_matrix(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Damping matrix C of the linear model.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c0 = 2*c_ic_sum
    _c2 = a*c_f
    _c3 = b*c_r
    _c4 = a*c_ic_sum
    _c5 = b*c_ic_sum
    _c6 = _c4 - _c5
    _c7 = _c2 - _c3 + _c6
    _c8 = c_f + c_ic_sum
    _c9 = -_c8
    _c10 = c_ic_sum + c_r
    _c11 = -_c10
    _c12 = a*c_ic_diff
    _c13 = _c12*b
    _c14 = a**2
    _c15 = _c14*c_f
    _c16 = b**2
    _c17 = _c16*c_r
    _c18 = _c4*b
    _c19 = (1/2)*c_ic_diff
    _c20 = _c14*_c19
    _c21 = (1/2)*c_ic_sum
    _c22 = _c14*_c21
    _c23 = _c16*_c19
    _c24 = _c16*_c21
    _c26 = (1/2)*_c4
    _c27 = (1/2)*_c5
    _c28 = _c19*a
    _c29 = _c19*b
    _c30 = _c28 + _c29
    _c31 = _c2 + _c26 - _c27 + _c30
    _c32 = -_c31
    _c33 = -_c26 + _c27 + _c3 + _c30
    _c34 = _c19 + _c21
    _c36 = _c19 - _c21
    _c37 = -_c36
    _C = numpy.zeros((16,) + shape)
    numpy.add(_c0 + c_f, c_r, out=_C[0:1])
    _C[1] = _c7
    _C[2] = _c9
    _C[3] = _c11
    _C[4] = _c7
    numpy.add(_c13 + _c15 + _c17 + _c20 + _c22 + _c23 + _c24, -_c18, out=_C[5:6])
    _C[6] = _c32
    _C[7] = _c33
    _C[8] = _c9
    _C[9] = _c32
    numpy.add(_c34 + c_f, c_tf, out=_C[10:11])
    _C[11] = _c37
    _C[12] = _c11
    _C[13] = _c33
    _C[14] = _c37
    numpy.add(_c34 + c_r, c_tr, out=_C[15:16])
    _C = numpy.moveaxis(_C.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _C


def stiffness_matrix(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Stiffness matrix K of the linear model.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c14 = a**2
    _c16 = b**2
    _c39 = 2*k_ic_sum
    _c41 = a*k_f
    _c42 = b*k_r
    _c43 = a*k_ic_sum
    _c44 = b*k_ic_sum
    _c45 = _c43 - _c44
    _c46 = _c41 - _c42 + _c45
    _c47 = k_f + k_ic_sum
    _c48 = -_c47
    _c49 = k_ic_sum + k_r
    _c50 = -_c49
    _c51 = a*k_ic_diff
    _c52 = _c51*b
    _c53 = _c14*k_f
    _c54 = _c16*k_r
    _c55 = _c43*b
    _c56 = (1/2)*k_ic_diff
    _c57 = _c14*_c56
    _c58 = (1/2)*k_ic_sum
    _c59 = _c14*_c58
    _c60 = _c16*_c56
    _c61 = _c16*_c58
    _c63 = (1/2)*_c43
    _c64 = (1/2)*_c44
    _c65 = _c56*a
    _c66 = _c56*b
    _c67 = _c65 + _c66
    _c68 = _c41 + _c63 - _c64 + _c67
    _c69 = -_c68
    _c70 = _c42 - _c63 + _c64 + _c67
    _c71 = _c56 + _c58
    _c73 = _c56 - _c58
    _c74 = -_c73
    _K = numpy.zeros((16,) + shape)
    numpy.add(_c39 + k_f, k_r, out=_K[0:1])
    _K[1] = _c46
    _K[2] = _c48
    _K[3] = _c50
    _K[4] = _c46
    numpy.add(_c52 + _c53 + _c54 + _c57 + _c59 + _c60 + _c61, -_c55, out=_K[5:6])
    _K[6] = _c69
    _K[7] = _c70
    _K[8] = _c48
    _K[9] = _c69
    numpy.add(_c71 + k_f, k_tf, out=_K[10:11])
    _K[11] = _c74
    _K[12] = _c50
    _K[13] = _c70
    _K[14] = _c74
    numpy.add(_c71 + k_r, k_tr, out=_K[15:16])
    _K = numpy.moveaxis(_K.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _K


def input_matrix(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Input matrix B0 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _B0 = numpy.zeros((8,) + shape)
    _B0[4] = k_tf
    _B0[7] = k_tr
    _B0 = numpy.moveaxis(_B0.reshape((4, 2) + shape), (0, 1), (-2, -1))
    return _B0


def input_rate_matrix(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Input-rate matrix B1 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _B1 = numpy.zeros((8,) + shape)
    _B1[4] = c_tf
    _B1[7] = c_tr
    _B1 = numpy.moveaxis(_B1.reshape((4, 2) + shape), (0, 1), (-2, -1))
    return _B1


def state_coupling_matrix(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Coupling Kw of the internal states into the coordinates' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _Kw = numpy.zeros((0,) + shape)
    _Kw = numpy.moveaxis(_Kw.reshape((4, 0) + shape), (0, 1), (-2, -1))
    return _Kw


def state_rate_matrix(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Rate matrix E of the internal states' first-order equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _E = numpy.zeros((0,) + shape)
    _E = numpy.moveaxis(_E.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _E


def state_coordinate_matrix(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Coordinate matrix Gq of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _Gq = numpy.zeros((0,) + shape)
    _Gq = numpy.moveaxis(_Gq.reshape((0, 4) + shape), (0, 1), (-2, -1))
    return _Gq


def state_velocity_matrix(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Velocity matrix Gv of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _Gv = numpy.zeros((0,) + shape)
    _Gv = numpy.moveaxis(_Gv.reshape((0, 4) + shape), (0, 1), (-2, -1))
    return _Gv


def state_self_matrix(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Matrix Gw of the internal states in their own equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _Gw = numpy.zeros((0,) + shape)
    _Gw = numpy.moveaxis(_Gw.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _Gw


def state_equation_input_matrix(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Input matrix Hu of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _Hu = numpy.zeros((0,) + shape)
    _Hu = numpy.moveaxis(_Hu.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Hu


def state_equation_input_rate_matrix(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Input-rate matrix Hd of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _Hd = numpy.zeros((0,) + shape)
    _Hd = numpy.moveaxis(_Hd.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Hd


def internal_states_at_rest(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """The internal states at the static equilibrium (the linear model's operating point).

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _w = numpy.zeros((0,) + shape)
    _w = numpy.moveaxis(_w.reshape((0,) + shape), (0,), (-1,))
    return _w


def state_matrix(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """State matrix A of x' = A x + B u.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c0 = 2*c_ic_sum
    _c1 = _c0 + c_f + c_r
    _c2 = a*c_f
    _c3 = b*c_r
    _c4 = a*c_ic_sum
    _c5 = b*c_ic_sum
    _c6 = _c4 - _c5
    _c7 = _c2 - _c3 + _c6
    _c8 = c_f + c_ic_sum
    _c9 = -_c8
    _c10 = c_ic_sum + c_r
    _c11 = -_c10
    _c12 = a*c_ic_diff
    _c13 = _c12*b
    _c14 = a**2
    _c15 = _c14*c_f
    _c16 = b**2
    _c17 = _c16*c_r
    _c39 = 2*k_ic_sum
    _c40 = _c39 + k_f + k_r
    _c41 = a*k_f
    _c42 = b*k_r
    _c43 = a*k_ic_sum
    _c44 = b*k_ic_sum
    _c45 = _c43 - _c44
    _c46 = _c41 - _c42 + _c45
    _c47 = k_f + k_ic_sum
    _c48 = -_c47
    _c49 = k_ic_sum + k_r
    _c50 = -_c49
    _c51 = a*k_ic_diff
    _c52 = _c51*b
    _c53 = _c14*k_f
    _c54 = _c16*k_r
    _c76 = m**(-1.0)
    _c85 = J_y**(-1.0)
    _c87 = _c14*k_ic_diff
    _c88 = _c14*k_ic_sum
    _c89 = _c16*k_ic_diff
    _c90 = _c16*k_ic_sum
    _c91 = a*b
    _c92 = -_c39*_c91 + 2*_c52 + 2*_c53 + 2*_c54 + _c87 + _c88 + _c89 + _c90
    _c93 = (1/2)*_c85
    _c95 = 2*_c41
    _c96 = b*k_ic_diff
    _c97 = _c51 + _c96
    _c98 = _c45 + _c95 + _c97
    _c99 = -_c98
    _c101 = 2*_c42
    _c102 = _c101 - _c43 + _c44 + _c97
    _c105 = _c14*c_ic_diff
    _c106 = _c16*c_ic_diff
    _c107 = -_c0*_c91 + _c105 + _c106 + 2*_c13 + _c14*c_ic_sum + 2*_c15 + _c16*c_ic_sum + 2*_c17
    _c109 = 2*_c2
    _c110 = b*c_ic_diff
    _c111 = _c110 + _c12
    _c112 = _c109 + _c111 + _c6
    _c113 = -_c112
    _c115 = _c111 + 2*_c3 - _c4 + _c5
    _c117 = m_uf**(-1.0)
    _c119 = (1/2)*_c117
    _c121 = 2*k_tf
    _c122 = k_ic_diff + k_ic_sum
    _c124 = -k_ic_diff + k_ic_sum
    _c128 = 2*c_f
    _c129 = 2*c_tf
    _c130 = c_ic_diff + c_ic_sum
    _c132 = -c_ic_diff + c_ic_sum
    _c134 = m_ur**(-1.0)
    _c136 = (1/2)*_c134
    _c139 = 2*k_tr
    _c144 = 2*c_r
    _c145 = 2*c_tr
    _A = numpy.zeros((64,) + shape)
    _A[4] = 1
    _A[13] = 1
    _A[22] = 1
    _A[31] = 1
    numpy.multiply(-_c40, _c76, out=_A[32:33])
    numpy.multiply(-_c46, _c76, out=_A[33:34])
    numpy.multiply(-_c48, _c76, out=_A[34:35])
    numpy.multiply(-_c50, _c76, out=_A[35:36])
    numpy.multiply(-_c1, _c76, out=_A[36:37])
    numpy.multiply(-_c7, _c76, out=_A[37:38])
    numpy.multiply(-_c76, _c9, out=_A[38:39])
    numpy.multiply(-_c11, _c76, out=_A[39:40])
    numpy.multiply(-_c46, _c85, out=_A[40:41])
    numpy.multiply(-_c92, _c93, out=_A[41:42])
    numpy.multiply(-_c93, _c99, out=_A[42:43])
    numpy.multiply(-_c102, _c93, out=_A[43:44])
    numpy.multiply(-_c7, _c85, out=_A[44:45])
    numpy.multiply(-_c107, _c93, out=_A[45:46])
    numpy.multiply(-_c113, _c93, out=_A[46:47])
    numpy.multiply(-_c115, _c93, out=_A[47:48])
    numpy.multiply(-_c117, _c48, out=_A[48:49])
    numpy.multiply(-_c119, _c99, out=_A[49:50])
    numpy.multiply(-_c119, _c121 + _c122 + 2*k_f, out=_A[50:51])
    numpy.multiply(-_c119, _c124, out=_A[51:52])
    numpy.multiply(-_c117, _c9, out=_A[52:53])
    numpy.multiply(-_c113, _c119, out=_A[53:54])
    numpy.multiply(-_c119, _c128 + _c129 + _c130, out=_A[54:55])
    numpy.multiply(-_c119, _c132, out=_A[55:56])
    numpy.multiply(-_c134, _c50, out=_A[56:57])
    numpy.multiply(-_c102, _c136, out=_A[57:58])
    numpy.multiply(-_c124, _c136, out=_A[58:59])
    numpy.multiply(-_c136, _c122 + _c139 + 2*k_r, out=_A[59:60])
    numpy.multiply(-_c11, _c134, out=_A[60:61])
    numpy.multiply(-_c115, _c136, out=_A[61:62])
    numpy.multiply(-_c132, _c136, out=_A[62:63])
    numpy.multiply(-_c136, _c130 + _c144 + _c145, out=_A[63:64])
    _A = numpy.moveaxis(_A.reshape((8, 8) + shape), (0, 1), (-2, -1))
    return _A


def state_input_matrix(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Input matrix B of x' = A x + B u.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c2 = a*c_f
    _c3 = b*c_r
    _c4 = a*c_ic_sum
    _c5 = b*c_ic_sum
    _c12 = a*c_ic_diff
    _c76 = m**(-1.0)
    _c85 = J_y**(-1.0)
    _c93 = (1/2)*_c85
    _c110 = b*c_ic_diff
    _c117 = m_uf**(-1.0)
    _c119 = (1/2)*_c117
    _c128 = 2*c_f
    _c129 = 2*c_tf
    _c134 = m_ur**(-1.0)
    _c144 = 2*c_r
    _c145 = 2*c_tr
    _c149 = c_f*c_tf
    _c150 = c_ic_sum*c_tf
    _c152 = c_ic_sum*c_tr
    _c153 = c_r*c_tr
    _c155 = _c12*c_tf
    _c156 = _c4*c_tf
    _c157 = _c110*c_tf
    _c158 = _c129*_c2
    _c159 = _c5*c_tf
    _c161 = _c12*c_tr
    _c162 = _c110*c_tr
    _c163 = _c5*c_tr
    _c164 = _c145*_c3
    _c166 = c_ic_diff*c_tf
    _c168 = c_ic_diff*c_tr
    _c169 = _c119*_c134
    _B = numpy.zeros((16,) + shape)
    numpy.multiply(_c117, c_tf, out=_B[4:5])
    numpy.multiply(_c134, c_tr, out=_B[7:8])
    numpy.multiply(_c117*_c76, _c149 + _c150, out=_B[8:9])
    numpy.multiply(_c134*_c76, _c152 + _c153, out=_B[9:10])
    numpy.multiply(_c117*_c93, _c155 + _c156 + _c157 + _c158 - _c159, out=_B[10:11])
    numpy.multiply(_c134*_c93, -_c161 - _c162 - _c163 - _c164 + a*c_ic_sum*c_tr, out=_B[11:12])
    numpy.multiply((1/2)/m_uf**2, -_c128*c_tf - _c150 - _c166 - 2*c_tf**2 + 2*k_tf*m_uf, out=_B[12:13])
    numpy.multiply(_c169, -_c152 + _c168, out=_B[13:14])
    numpy.multiply(_c169, -_c150 + _c166, out=_B[14:15])
    numpy.multiply((1/2)/m_ur**2, -_c144*c_tr - _c152 - _c168 - 2*c_tr**2 + 2*k_tr*m_ur, out=_B[15:16])
    _B = numpy.moveaxis(_B.reshape((8, 2) + shape), (0, 1), (-2, -1))
    return _B


def output_matrix(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Output matrix C of y = C x + D u.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c0 = 2*c_ic_sum
    _c1 = _c0 + c_f + c_r
    _c2 = a*c_f
    _c3 = b*c_r
    _c4 = a*c_ic_sum
    _c5 = b*c_ic_sum
    _c6 = _c4 - _c5
    _c7 = _c2 - _c3 + _c6
    _c8 = c_f + c_ic_sum
    _c10 = c_ic_sum + c_r
    _c12 = a*c_ic_diff
    _c13 = _c12*b
    _c14 = a**2
    _c15 = _c14*c_f
    _c16 = b**2
    _c17 = _c16*c_r
    _c39 = 2*k_ic_sum
    _c40 = _c39 + k_f + k_r
    _c41 = a*k_f
    _c42 = b*k_r
    _c43 = a*k_ic_sum
    _c44 = b*k_ic_sum
    _c45 = _c43 - _c44
    _c46 = _c41 - _c42 + _c45
    _c47 = k_f + k_ic_sum
    _c49 = k_ic_sum + k_r
    _c51 = a*k_ic_diff
    _c52 = _c51*b
    _c53 = _c14*k_f
    _c54 = _c16*k_r
    _c76 = m**(-1.0)
    _c85 = J_y**(-1.0)
    _c87 = _c14*k_ic_diff
    _c88 = _c14*k_ic_sum
    _c89 = _c16*k_ic_diff
    _c90 = _c16*k_ic_sum
    _c91 = a*b
    _c92 = -_c39*_c91 + 2*_c52 + 2*_c53 + 2*_c54 + _c87 + _c88 + _c89 + _c90
    _c93 = (1/2)*_c85
    _c95 = 2*_c41
    _c96 = b*k_ic_diff
    _c97 = _c51 + _c96
    _c98 = _c45 + _c95 + _c97
    _c101 = 2*_c42
    _c102 = _c101 - _c43 + _c44 + _c97
    _c105 = _c14*c_ic_diff
    _c106 = _c16*c_ic_diff
    _c107 = -_c0*_c91 + _c105 + _c106 + 2*_c13 + _c14*c_ic_sum + 2*_c15 + _c16*c_ic_sum + 2*_c17
    _c109 = 2*_c2
    _c110 = b*c_ic_diff
    _c111 = _c110 + _c12
    _c112 = _c109 + _c111 + _c6
    _c115 = _c111 + 2*_c3 - _c4 + _c5
    _c175 = -_c46
    _c180 = -_c7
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
    numpy.multiply(-_c40, _c76, out=_C[48:49])
    numpy.multiply(_c175, _c76, out=_C[49:50])
    numpy.multiply(_c47, _c76, out=_C[50:51])
    numpy.multiply(_c49, _c76, out=_C[51:52])
    numpy.multiply(-_c1, _c76, out=_C[52:53])
    numpy.multiply(_c180, _c76, out=_C[53:54])
    numpy.multiply(_c76, _c8, out=_C[54:55])
    numpy.multiply(_c10, _c76, out=_C[55:56])
    numpy.multiply(_c175, _c85, out=_C[56:57])
    numpy.multiply(-_c92, _c93, out=_C[57:58])
    numpy.multiply(_c93, _c98, out=_C[58:59])
    numpy.multiply(-_c102, _c93, out=_C[59:60])
    numpy.multiply(_c180, _c85, out=_C[60:61])
    numpy.multiply(-_c107, _c93, out=_C[61:62])
    numpy.multiply(_c112, _c93, out=_C[62:63])
    numpy.multiply(-_c115, _c93, out=_C[63:64])
    _C = numpy.moveaxis(_C.reshape((8, 8) + shape), (0, 1), (-2, -1))
    return _C


def feedthrough_matrix(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Feedthrough matrix D of y = C x + D u.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c2 = a*c_f
    _c3 = b*c_r
    _c4 = a*c_ic_sum
    _c5 = b*c_ic_sum
    _c12 = a*c_ic_diff
    _c76 = m**(-1.0)
    _c85 = J_y**(-1.0)
    _c93 = (1/2)*_c85
    _c110 = b*c_ic_diff
    _c117 = m_uf**(-1.0)
    _c129 = 2*c_tf
    _c134 = m_ur**(-1.0)
    _c145 = 2*c_tr
    _c149 = c_f*c_tf
    _c150 = c_ic_sum*c_tf
    _c152 = c_ic_sum*c_tr
    _c153 = c_r*c_tr
    _c155 = _c12*c_tf
    _c156 = _c4*c_tf
    _c157 = _c110*c_tf
    _c158 = _c129*_c2
    _c159 = _c5*c_tf
    _c161 = _c12*c_tr
    _c162 = _c110*c_tr
    _c163 = _c5*c_tr
    _c164 = _c145*_c3
    _D = numpy.zeros((16,) + shape)
    _D[8] = -1
    _D[11] = -1
    numpy.multiply(_c117*_c76, _c149 + _c150, out=_D[12:13])
    numpy.multiply(_c134*_c76, _c152 + _c153, out=_D[13:14])
    numpy.multiply(_c117*_c93, _c155 + _c156 + _c157 + _c158 - _c159, out=_D[14:15])
    numpy.multiply(_c134*_c93, -_c161 - _c162 - _c163 - _c164 + a*c_ic_sum*c_tr, out=_D[15:16])
    _D = numpy.moveaxis(_D.reshape((8, 2) + shape), (0, 1), (-2, -1))
    return _D


def state_space(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """State space A, B, C, D in one call (shared subexpressions computed once).

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c0 = 2*c_ic_sum
    _c1 = _c0 + c_f + c_r
    _c2 = a*c_f
    _c3 = b*c_r
    _c4 = a*c_ic_sum
    _c5 = b*c_ic_sum
    _c6 = _c4 - _c5
    _c7 = _c2 - _c3 + _c6
    _c8 = c_f + c_ic_sum
    _c9 = -_c8
    _c10 = c_ic_sum + c_r
    _c11 = -_c10
    _c12 = a*c_ic_diff
    _c13 = _c12*b
    _c14 = a**2
    _c15 = _c14*c_f
    _c16 = b**2
    _c17 = _c16*c_r
    _c39 = 2*k_ic_sum
    _c40 = _c39 + k_f + k_r
    _c41 = a*k_f
    _c42 = b*k_r
    _c43 = a*k_ic_sum
    _c44 = b*k_ic_sum
    _c45 = _c43 - _c44
    _c46 = _c41 - _c42 + _c45
    _c47 = k_f + k_ic_sum
    _c48 = -_c47
    _c49 = k_ic_sum + k_r
    _c50 = -_c49
    _c51 = a*k_ic_diff
    _c52 = _c51*b
    _c53 = _c14*k_f
    _c54 = _c16*k_r
    _c76 = m**(-1.0)
    _c85 = J_y**(-1.0)
    _c87 = _c14*k_ic_diff
    _c88 = _c14*k_ic_sum
    _c89 = _c16*k_ic_diff
    _c90 = _c16*k_ic_sum
    _c91 = a*b
    _c92 = -_c39*_c91 + 2*_c52 + 2*_c53 + 2*_c54 + _c87 + _c88 + _c89 + _c90
    _c93 = (1/2)*_c85
    _c95 = 2*_c41
    _c96 = b*k_ic_diff
    _c97 = _c51 + _c96
    _c98 = _c45 + _c95 + _c97
    _c99 = -_c98
    _c101 = 2*_c42
    _c102 = _c101 - _c43 + _c44 + _c97
    _c105 = _c14*c_ic_diff
    _c106 = _c16*c_ic_diff
    _c107 = -_c0*_c91 + _c105 + _c106 + 2*_c13 + _c14*c_ic_sum + 2*_c15 + _c16*c_ic_sum + 2*_c17
    _c109 = 2*_c2
    _c110 = b*c_ic_diff
    _c111 = _c110 + _c12
    _c112 = _c109 + _c111 + _c6
    _c113 = -_c112
    _c115 = _c111 + 2*_c3 - _c4 + _c5
    _c117 = m_uf**(-1.0)
    _c119 = (1/2)*_c117
    _c121 = 2*k_tf
    _c122 = k_ic_diff + k_ic_sum
    _c124 = -k_ic_diff + k_ic_sum
    _c128 = 2*c_f
    _c129 = 2*c_tf
    _c130 = c_ic_diff + c_ic_sum
    _c132 = -c_ic_diff + c_ic_sum
    _c134 = m_ur**(-1.0)
    _c136 = (1/2)*_c134
    _c139 = 2*k_tr
    _c144 = 2*c_r
    _c145 = 2*c_tr
    _c149 = c_f*c_tf
    _c150 = c_ic_sum*c_tf
    _c151 = _c117*_c76*(_c149 + _c150)
    _c152 = c_ic_sum*c_tr
    _c153 = c_r*c_tr
    _c154 = _c134*_c76*(_c152 + _c153)
    _c155 = _c12*c_tf
    _c156 = _c4*c_tf
    _c157 = _c110*c_tf
    _c158 = _c129*_c2
    _c159 = _c5*c_tf
    _c160 = _c117*_c93*(_c155 + _c156 + _c157 + _c158 - _c159)
    _c161 = _c12*c_tr
    _c162 = _c110*c_tr
    _c163 = _c5*c_tr
    _c164 = _c145*_c3
    _c165 = _c134*_c93*(-_c161 - _c162 - _c163 - _c164 + a*c_ic_sum*c_tr)
    _c166 = c_ic_diff*c_tf
    _c168 = c_ic_diff*c_tr
    _c169 = _c119*_c134
    _c175 = -_c46
    _c180 = -_c7
    _A = numpy.zeros((64,) + shape)
    _A[4] = 1
    _A[13] = 1
    _A[22] = 1
    _A[31] = 1
    numpy.multiply(-_c40, _c76, out=_A[32:33])
    numpy.multiply(-_c46, _c76, out=_A[33:34])
    numpy.multiply(-_c48, _c76, out=_A[34:35])
    numpy.multiply(-_c50, _c76, out=_A[35:36])
    numpy.multiply(-_c1, _c76, out=_A[36:37])
    numpy.multiply(-_c7, _c76, out=_A[37:38])
    numpy.multiply(-_c76, _c9, out=_A[38:39])
    numpy.multiply(-_c11, _c76, out=_A[39:40])
    numpy.multiply(-_c46, _c85, out=_A[40:41])
    numpy.multiply(-_c92, _c93, out=_A[41:42])
    numpy.multiply(-_c93, _c99, out=_A[42:43])
    numpy.multiply(-_c102, _c93, out=_A[43:44])
    numpy.multiply(-_c7, _c85, out=_A[44:45])
    numpy.multiply(-_c107, _c93, out=_A[45:46])
    numpy.multiply(-_c113, _c93, out=_A[46:47])
    numpy.multiply(-_c115, _c93, out=_A[47:48])
    numpy.multiply(-_c117, _c48, out=_A[48:49])
    numpy.multiply(-_c119, _c99, out=_A[49:50])
    numpy.multiply(-_c119, _c121 + _c122 + 2*k_f, out=_A[50:51])
    numpy.multiply(-_c119, _c124, out=_A[51:52])
    numpy.multiply(-_c117, _c9, out=_A[52:53])
    numpy.multiply(-_c113, _c119, out=_A[53:54])
    numpy.multiply(-_c119, _c128 + _c129 + _c130, out=_A[54:55])
    numpy.multiply(-_c119, _c132, out=_A[55:56])
    numpy.multiply(-_c134, _c50, out=_A[56:57])
    numpy.multiply(-_c102, _c136, out=_A[57:58])
    numpy.multiply(-_c124, _c136, out=_A[58:59])
    numpy.multiply(-_c136, _c122 + _c139 + 2*k_r, out=_A[59:60])
    numpy.multiply(-_c11, _c134, out=_A[60:61])
    numpy.multiply(-_c115, _c136, out=_A[61:62])
    numpy.multiply(-_c132, _c136, out=_A[62:63])
    numpy.multiply(-_c136, _c130 + _c144 + _c145, out=_A[63:64])
    _A = numpy.moveaxis(_A.reshape((8, 8) + shape), (0, 1), (-2, -1))
    _B = numpy.zeros((16,) + shape)
    numpy.multiply(_c117, c_tf, out=_B[4:5])
    numpy.multiply(_c134, c_tr, out=_B[7:8])
    _B[8] = _c151
    _B[9] = _c154
    _B[10] = _c160
    _B[11] = _c165
    numpy.multiply((1/2)/m_uf**2, -_c128*c_tf - _c150 - _c166 - 2*c_tf**2 + 2*k_tf*m_uf, out=_B[12:13])
    numpy.multiply(_c169, -_c152 + _c168, out=_B[13:14])
    numpy.multiply(_c169, -_c150 + _c166, out=_B[14:15])
    numpy.multiply((1/2)/m_ur**2, -_c144*c_tr - _c152 - _c168 - 2*c_tr**2 + 2*k_tr*m_ur, out=_B[15:16])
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
    numpy.multiply(-_c40, _c76, out=_C[48:49])
    numpy.multiply(_c175, _c76, out=_C[49:50])
    numpy.multiply(_c47, _c76, out=_C[50:51])
    numpy.multiply(_c49, _c76, out=_C[51:52])
    numpy.multiply(-_c1, _c76, out=_C[52:53])
    numpy.multiply(_c180, _c76, out=_C[53:54])
    numpy.multiply(_c76, _c8, out=_C[54:55])
    numpy.multiply(_c10, _c76, out=_C[55:56])
    numpy.multiply(_c175, _c85, out=_C[56:57])
    numpy.multiply(-_c92, _c93, out=_C[57:58])
    numpy.multiply(_c93, _c98, out=_C[58:59])
    numpy.multiply(-_c102, _c93, out=_C[59:60])
    numpy.multiply(_c180, _c85, out=_C[60:61])
    numpy.multiply(-_c107, _c93, out=_C[61:62])
    numpy.multiply(_c112, _c93, out=_C[62:63])
    numpy.multiply(-_c115, _c93, out=_C[63:64])
    _C = numpy.moveaxis(_C.reshape((8, 8) + shape), (0, 1), (-2, -1))
    _D = numpy.zeros((16,) + shape)
    _D[8] = -1
    _D[11] = -1
    _D[12] = _c151
    _D[13] = _c154
    _D[14] = _c160
    _D[15] = _c165
    _D = numpy.moveaxis(_D.reshape((8, 2) + shape), (0, 1), (-2, -1))
    return _A, _B, _C, _D


def rhs(state, inputs, input_rates, *, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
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
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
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
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr), numpy.shape(z), numpy.shape(theta), numpy.shape(z_uf), numpy.shape(z_ur), numpy.shape(z__dot), numpy.shape(theta__dot), numpy.shape(z_uf__dot), numpy.shape(z_ur__dot), numpy.shape(y_f), numpy.shape(y_r), numpy.shape(y_f__dot), numpy.shape(y_r__dot))
    _c0 = 2*c_ic_sum
    _c2 = a*c_f
    _c3 = b*c_r
    _c4 = a*c_ic_sum
    _c5 = b*c_ic_sum
    _c12 = a*c_ic_diff
    _c13 = _c12*b
    _c14 = a**2
    _c15 = _c14*c_f
    _c16 = b**2
    _c17 = _c16*c_r
    _c19 = (1/2)*c_ic_diff
    _c20 = _c14*_c19
    _c21 = (1/2)*c_ic_sum
    _c22 = _c14*_c21
    _c23 = _c16*_c19
    _c24 = _c16*_c21
    _c26 = (1/2)*_c4
    _c27 = (1/2)*_c5
    _c28 = _c19*a
    _c29 = _c19*b
    _c39 = 2*k_ic_sum
    _c41 = a*k_f
    _c42 = b*k_r
    _c43 = a*k_ic_sum
    _c44 = b*k_ic_sum
    _c51 = a*k_ic_diff
    _c53 = _c14*k_f
    _c54 = _c16*k_r
    _c56 = (1/2)*k_ic_diff
    _c57 = _c14*_c56
    _c58 = (1/2)*k_ic_sum
    _c59 = _c14*_c58
    _c60 = _c16*_c56
    _c61 = _c16*_c58
    _c63 = (1/2)*_c43
    _c64 = (1/2)*_c44
    _c65 = _c56*a
    _c66 = _c56*b
    _c76 = m**(-1.0)
    _c85 = J_y**(-1.0)
    _c117 = m_uf**(-1.0)
    _c134 = m_ur**(-1.0)
    _c192 = k_f*z_uf
    _c193 = c_f*z_uf__dot
    _c194 = k_f*z
    _c195 = c_f*z__dot
    _c196 = _c41*theta
    _c197 = _c2*theta__dot
    _c198 = _c3*theta__dot + _c42*theta - c_r*z__dot + c_r*z_ur__dot - k_r*z + k_r*z_ur
    _c200 = b*theta
    _c202 = _c58*z_uf
    _c203 = _c21*z_uf__dot
    _c204 = _c58*z_ur
    _c205 = _c21*z_ur__dot
    _c206 = _c64*theta
    _c207 = _c27*theta__dot
    _c208 = a*theta
    _c209 = -_c19*z_uf__dot + _c19*z_ur__dot + _c200*_c56 + _c208*_c56 + _c28*theta__dot + _c29*theta__dot - _c56*z_uf + _c56*z_ur
    _xdot = numpy.zeros((8,) + shape)
    _xdot[0] = z__dot
    _xdot[1] = theta__dot
    _xdot[2] = z_uf__dot
    _xdot[3] = z_ur__dot
    numpy.multiply(_c76, -_c0*z__dot + _c192 + _c193 - _c194 - _c195 - _c196 - _c197 + _c198 - _c39*z - _c4*theta__dot - _c43*theta + _c44*theta + _c5*theta__dot + c_ic_sum*z_uf__dot + c_ic_sum*z_ur__dot + k_ic_sum*z_uf + k_ic_sum*z_ur, out=_xdot[4:5])
    numpy.multiply(_c85, -_c13*theta__dot - _c15*theta__dot - _c17*theta__dot - _c2*z__dot - _c20*theta__dot - _c200*_c51 - _c22*theta__dot - _c23*theta__dot - _c24*theta__dot - _c27*z_uf__dot - _c27*z_ur__dot - _c28*z_ur__dot - _c29*z_ur__dot - _c3*z_ur__dot - _c4*z__dot - _c41*z - _c42*z_ur - _c43*z - _c53*theta - _c54*theta - _c57*theta - _c59*theta - _c60*theta - _c61*theta - _c64*z_uf - _c64*z_ur - _c65*z_ur - _c66*z_ur + a*b*c_ic_sum*theta__dot + a*b*k_ic_sum*theta + a*c_f*z_uf__dot + (1/2)*a*c_ic_diff*z_uf__dot + (1/2)*a*c_ic_sum*z_uf__dot + (1/2)*a*c_ic_sum*z_ur__dot + a*k_f*z_uf + (1/2)*a*k_ic_diff*z_uf + (1/2)*a*k_ic_sum*z_uf + (1/2)*a*k_ic_sum*z_ur + (1/2)*b*c_ic_diff*z_uf__dot + b*c_ic_sum*z__dot + b*c_r*z__dot + (1/2)*b*k_ic_diff*z_uf + b*k_ic_sum*z + b*k_r*z, out=_xdot[5:6])
    numpy.multiply(_c117, -_c192 - _c193 + _c194 + _c195 + _c196 + _c197 - _c202 - _c203 - _c204 - _c205 - _c206 - _c207 + _c209 + _c26*theta__dot + _c63*theta + c_ic_sum*z__dot + c_tf*y_f__dot - c_tf*z_uf__dot + k_ic_sum*z + k_tf*y_f - k_tf*z_uf, out=_xdot[6:7])
    numpy.multiply(_c134, -_c198 - _c202 - _c203 - _c204 - _c205 - _c206 - _c207 - _c209 + (1/2)*a*c_ic_sum*theta__dot + (1/2)*a*k_ic_sum*theta + c_ic_sum*z__dot + c_tr*y_r__dot - c_tr*z_ur__dot + k_ic_sum*z + k_tr*y_r - k_tr*z_ur, out=_xdot[7:8])
    _xdot = numpy.moveaxis(_xdot.reshape((8,) + shape), (0,), (-1,))
    return _xdot


def rhs_jacobian(state, inputs, input_rates, *, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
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
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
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
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr), numpy.shape(z), numpy.shape(theta), numpy.shape(z_uf), numpy.shape(z_ur), numpy.shape(z__dot), numpy.shape(theta__dot), numpy.shape(z_uf__dot), numpy.shape(z_ur__dot), numpy.shape(y_f), numpy.shape(y_r), numpy.shape(y_f__dot), numpy.shape(y_r__dot))
    _c0 = 2*c_ic_sum
    _c1 = _c0 + c_f + c_r
    _c2 = a*c_f
    _c3 = b*c_r
    _c4 = a*c_ic_sum
    _c5 = b*c_ic_sum
    _c6 = _c4 - _c5
    _c7 = _c2 - _c3 + _c6
    _c8 = c_f + c_ic_sum
    _c10 = c_ic_sum + c_r
    _c12 = a*c_ic_diff
    _c13 = _c12*b
    _c14 = a**2
    _c15 = _c14*c_f
    _c16 = b**2
    _c17 = _c16*c_r
    _c18 = _c4*b
    _c19 = (1/2)*c_ic_diff
    _c20 = _c14*_c19
    _c21 = (1/2)*c_ic_sum
    _c22 = _c14*_c21
    _c23 = _c16*_c19
    _c24 = _c16*_c21
    _c25 = _c13 + _c15 + _c17 - _c18 + _c20 + _c22 + _c23 + _c24
    _c26 = (1/2)*_c4
    _c27 = (1/2)*_c5
    _c28 = _c19*a
    _c29 = _c19*b
    _c30 = _c28 + _c29
    _c31 = _c2 + _c26 - _c27 + _c30
    _c33 = -_c26 + _c27 + _c3 + _c30
    _c34 = _c19 + _c21
    _c35 = _c34 + c_f + c_tf
    _c36 = _c19 - _c21
    _c38 = _c34 + c_r + c_tr
    _c39 = 2*k_ic_sum
    _c40 = _c39 + k_f + k_r
    _c41 = a*k_f
    _c42 = b*k_r
    _c43 = a*k_ic_sum
    _c44 = b*k_ic_sum
    _c45 = _c43 - _c44
    _c46 = _c41 - _c42 + _c45
    _c47 = k_f + k_ic_sum
    _c49 = k_ic_sum + k_r
    _c51 = a*k_ic_diff
    _c52 = _c51*b
    _c53 = _c14*k_f
    _c54 = _c16*k_r
    _c55 = _c43*b
    _c56 = (1/2)*k_ic_diff
    _c57 = _c14*_c56
    _c58 = (1/2)*k_ic_sum
    _c59 = _c14*_c58
    _c60 = _c16*_c56
    _c61 = _c16*_c58
    _c62 = _c52 + _c53 + _c54 - _c55 + _c57 + _c59 + _c60 + _c61
    _c63 = (1/2)*_c43
    _c64 = (1/2)*_c44
    _c65 = _c56*a
    _c66 = _c56*b
    _c67 = _c65 + _c66
    _c68 = _c41 + _c63 - _c64 + _c67
    _c70 = _c42 - _c63 + _c64 + _c67
    _c71 = _c56 + _c58
    _c72 = _c71 + k_f + k_tf
    _c73 = _c56 - _c58
    _c75 = _c71 + k_r + k_tr
    _c76 = m**(-1.0)
    _c85 = J_y**(-1.0)
    _c117 = m_uf**(-1.0)
    _c134 = m_ur**(-1.0)
    _c175 = -_c46
    _c180 = -_c7
    _c210 = -_c70
    _c211 = -_c33
    _jacobian = numpy.zeros((64,) + shape)
    _jacobian[4] = 1
    _jacobian[13] = 1
    _jacobian[22] = 1
    _jacobian[31] = 1
    numpy.multiply(-_c40, _c76, out=_jacobian[32:33])
    numpy.multiply(_c175, _c76, out=_jacobian[33:34])
    numpy.multiply(_c47, _c76, out=_jacobian[34:35])
    numpy.multiply(_c49, _c76, out=_jacobian[35:36])
    numpy.multiply(-_c1, _c76, out=_jacobian[36:37])
    numpy.multiply(_c180, _c76, out=_jacobian[37:38])
    numpy.multiply(_c76, _c8, out=_jacobian[38:39])
    numpy.multiply(_c10, _c76, out=_jacobian[39:40])
    numpy.multiply(_c175, _c85, out=_jacobian[40:41])
    numpy.multiply(-_c62, _c85, out=_jacobian[41:42])
    numpy.multiply(_c68, _c85, out=_jacobian[42:43])
    numpy.multiply(_c210, _c85, out=_jacobian[43:44])
    numpy.multiply(_c180, _c85, out=_jacobian[44:45])
    numpy.multiply(-_c25, _c85, out=_jacobian[45:46])
    numpy.multiply(_c31, _c85, out=_jacobian[46:47])
    numpy.multiply(_c211, _c85, out=_jacobian[47:48])
    numpy.multiply(_c117, _c47, out=_jacobian[48:49])
    numpy.multiply(_c117, _c68, out=_jacobian[49:50])
    numpy.multiply(-_c117, _c72, out=_jacobian[50:51])
    numpy.multiply(_c117, _c73, out=_jacobian[51:52])
    numpy.multiply(_c117, _c8, out=_jacobian[52:53])
    numpy.multiply(_c117, _c31, out=_jacobian[53:54])
    numpy.multiply(-_c117, _c35, out=_jacobian[54:55])
    numpy.multiply(_c117, _c36, out=_jacobian[55:56])
    numpy.multiply(_c134, _c49, out=_jacobian[56:57])
    numpy.multiply(_c134, _c210, out=_jacobian[57:58])
    numpy.multiply(_c134, _c73, out=_jacobian[58:59])
    numpy.multiply(-_c134, _c75, out=_jacobian[59:60])
    numpy.multiply(_c10, _c134, out=_jacobian[60:61])
    numpy.multiply(_c134, _c211, out=_jacobian[61:62])
    numpy.multiply(_c134, _c36, out=_jacobian[62:63])
    numpy.multiply(-_c134, _c38, out=_jacobian[63:64])
    _jacobian = numpy.moveaxis(_jacobian.reshape((8, 8) + shape), (0, 1), (-2, -1))
    return _jacobian


def outputs(state, inputs, input_rates, *, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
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
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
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
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr), numpy.shape(z), numpy.shape(theta), numpy.shape(z_uf), numpy.shape(z_ur), numpy.shape(z__dot), numpy.shape(theta__dot), numpy.shape(z_uf__dot), numpy.shape(z_ur__dot), numpy.shape(y_f), numpy.shape(y_r), numpy.shape(y_f__dot), numpy.shape(y_r__dot))
    _c0 = 2*c_ic_sum
    _c2 = a*c_f
    _c3 = b*c_r
    _c4 = a*c_ic_sum
    _c5 = b*c_ic_sum
    _c12 = a*c_ic_diff
    _c13 = _c12*b
    _c14 = a**2
    _c15 = _c14*c_f
    _c16 = b**2
    _c17 = _c16*c_r
    _c19 = (1/2)*c_ic_diff
    _c20 = _c14*_c19
    _c21 = (1/2)*c_ic_sum
    _c22 = _c14*_c21
    _c23 = _c16*_c19
    _c24 = _c16*_c21
    _c27 = (1/2)*_c5
    _c28 = _c19*a
    _c29 = _c19*b
    _c39 = 2*k_ic_sum
    _c41 = a*k_f
    _c42 = b*k_r
    _c43 = a*k_ic_sum
    _c44 = b*k_ic_sum
    _c51 = a*k_ic_diff
    _c53 = _c14*k_f
    _c54 = _c16*k_r
    _c56 = (1/2)*k_ic_diff
    _c57 = _c14*_c56
    _c58 = (1/2)*k_ic_sum
    _c59 = _c14*_c58
    _c60 = _c16*_c56
    _c61 = _c16*_c58
    _c64 = (1/2)*_c44
    _c65 = _c56*a
    _c66 = _c56*b
    _c76 = m**(-1.0)
    _c85 = J_y**(-1.0)
    _c192 = k_f*z_uf
    _c193 = c_f*z_uf__dot
    _c194 = k_f*z
    _c195 = c_f*z__dot
    _c196 = _c41*theta
    _c197 = _c2*theta__dot
    _c198 = _c3*theta__dot + _c42*theta - c_r*z__dot + c_r*z_ur__dot - k_r*z + k_r*z_ur
    _c200 = b*theta
    _c208 = a*theta
    _c212 = -z_uf
    _y = numpy.zeros((8,) + shape)
    _y[0] = z
    _y[1] = theta
    numpy.add(_c208 + _c212, z, out=_y[2:3])
    numpy.add(-_c200 + z, -z_ur, out=_y[3:4])
    numpy.add(-_c212, -y_f, out=_y[4:5])
    numpy.add(z_ur, -y_r, out=_y[5:6])
    numpy.multiply(_c76, -_c0*z__dot + _c192 + _c193 - _c194 - _c195 - _c196 - _c197 + _c198 - _c39*z - _c4*theta__dot - _c43*theta + _c44*theta + _c5*theta__dot + c_ic_sum*z_uf__dot + c_ic_sum*z_ur__dot + k_ic_sum*z_uf + k_ic_sum*z_ur, out=_y[6:7])
    numpy.multiply(_c85, -_c13*theta__dot - _c15*theta__dot - _c17*theta__dot - _c2*z__dot - _c20*theta__dot - _c200*_c51 - _c22*theta__dot - _c23*theta__dot - _c24*theta__dot - _c27*z_uf__dot - _c27*z_ur__dot - _c28*z_ur__dot - _c29*z_ur__dot - _c3*z_ur__dot - _c4*z__dot - _c41*z - _c42*z_ur - _c43*z - _c53*theta - _c54*theta - _c57*theta - _c59*theta - _c60*theta - _c61*theta - _c64*z_uf - _c64*z_ur - _c65*z_ur - _c66*z_ur + a*b*c_ic_sum*theta__dot + a*b*k_ic_sum*theta + a*c_f*z_uf__dot + (1/2)*a*c_ic_diff*z_uf__dot + (1/2)*a*c_ic_sum*z_uf__dot + (1/2)*a*c_ic_sum*z_ur__dot + a*k_f*z_uf + (1/2)*a*k_ic_diff*z_uf + (1/2)*a*k_ic_sum*z_uf + (1/2)*a*k_ic_sum*z_ur + (1/2)*b*c_ic_diff*z_uf__dot + b*c_ic_sum*z__dot + b*c_r*z__dot + (1/2)*b*k_ic_diff*z_uf + b*k_ic_sum*z + b*k_r*z, out=_y[7:8])
    _y = numpy.moveaxis(_y.reshape((8,) + shape), (0,), (-1,))
    return _y


def static_equilibrium(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
    """Static equilibrium: the coordinates (then the internal states) at rest (closed form).

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _coordinates = numpy.zeros((4,) + shape)
    _coordinates = numpy.moveaxis(_coordinates.reshape((4,) + shape), (0,), (-1,))
    return _coordinates


def tf_den(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Denominator det(M s^2 + C s + K), highest power of s first.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c0 = 2*c_ic_sum
    _c2 = a*c_f
    _c3 = b*c_r
    _c4 = a*c_ic_sum
    _c5 = b*c_ic_sum
    _c12 = a*c_ic_diff
    _c13 = _c12*b
    _c14 = a**2
    _c15 = _c14*c_f
    _c16 = b**2
    _c17 = _c16*c_r
    _c18 = _c4*b
    _c19 = (1/2)*c_ic_diff
    _c20 = _c14*_c19
    _c21 = (1/2)*c_ic_sum
    _c22 = _c14*_c21
    _c23 = _c16*_c19
    _c24 = _c16*_c21
    _c39 = 2*k_ic_sum
    _c41 = a*k_f
    _c42 = b*k_r
    _c43 = a*k_ic_sum
    _c44 = b*k_ic_sum
    _c51 = a*k_ic_diff
    _c52 = _c51*b
    _c53 = _c14*k_f
    _c54 = _c16*k_r
    _c55 = _c43*b
    _c56 = (1/2)*k_ic_diff
    _c57 = _c14*_c56
    _c58 = (1/2)*k_ic_sum
    _c59 = _c14*_c58
    _c60 = _c16*_c56
    _c61 = _c16*_c58
    _c87 = _c14*k_ic_diff
    _c88 = _c14*k_ic_sum
    _c89 = _c16*k_ic_diff
    _c90 = _c16*k_ic_sum
    _c95 = 2*_c41
    _c96 = b*k_ic_diff
    _c101 = 2*_c42
    _c105 = _c14*c_ic_diff
    _c106 = _c16*c_ic_diff
    _c109 = 2*_c2
    _c110 = b*c_ic_diff
    _c121 = 2*k_tf
    _c129 = 2*c_tf
    _c139 = 2*k_tr
    _c145 = 2*c_tr
    _c149 = c_f*c_tf
    _c150 = c_ic_sum*c_tf
    _c152 = c_ic_sum*c_tr
    _c153 = c_r*c_tr
    _c155 = _c12*c_tf
    _c156 = _c4*c_tf
    _c157 = _c110*c_tf
    _c158 = _c129*_c2
    _c159 = _c5*c_tf
    _c161 = _c12*c_tr
    _c162 = _c110*c_tr
    _c163 = _c5*c_tr
    _c164 = _c145*_c3
    _c166 = c_ic_diff*c_tf
    _c168 = c_ic_diff*c_tr
    _c213 = J_y*m
    _c214 = m_uf*m_ur
    _c216 = _c213*m_ur
    _c217 = _c216*c_tf
    _c218 = _c213*m_uf
    _c219 = _c218*c_tr
    _c220 = J_y*_c214
    _c221 = _c214*m
    _c222 = _c0*_c220 + _c13*_c221 + _c15*_c221 + _c17*_c221 - _c18*_c221 + _c19*_c216 + _c19*_c218 + _c20*_c221 + _c21*_c216 + _c21*_c218 + _c216*c_f + _c218*c_r + _c22*_c221 + _c220*c_f + _c220*c_r + _c221*_c23 + _c221*_c24
    _c223 = _c219 + _c222
    _c224 = _c213*c_tf
    _c225 = _c224*c_tr
    _c226 = _c19*_c224
    _c227 = c_r*c_tf
    _c228 = J_y*m_ur
    _c229 = _c21*_c224
    _c230 = m*m_ur
    _c231 = _c230*c_tf
    _c232 = _c231*_c24
    _c233 = _c17*_c231 + _c213*_c227 + _c216*k_tf + _c226 + _c227*_c228 + _c229 + _c232
    _c234 = _c225 + _c233
    _c235 = J_y*m_uf
    _c236 = _c153*_c235
    _c237 = m*m_uf
    _c238 = _c237*c_tr
    _c239 = _c20*_c238
    _c240 = _c235*c_tr
    _c241 = _c18*_c238
    _c242 = _c213*c_tr
    _c243 = _c19*_c242
    _c244 = c_f*c_tr
    _c245 = _c21*_c242
    _c246 = _c22*_c238
    _c247 = _c15*_c238 + _c213*_c244 + _c218*k_tr + _c235*_c244 + _c243 + _c245 + _c246
    _c248 = c_f*c_r
    _c249 = J_y*_c248
    _c250 = c_ic_diff*c_ic_sum
    _c251 = _c19*c_f
    _c252 = _c21*c_f
    _c253 = _c19*c_r
    _c254 = _c21*c_r
    _c255 = _c15*c_r
    _c256 = _c17*c_f
    _c257 = _c105*c_ic_sum
    _c258 = _c106*c_ic_sum
    _c259 = _c15*_c19
    _c260 = _c23*c_f
    _c261 = _c15*_c21
    _c262 = _c24*c_f
    _c263 = _c20*c_r
    _c264 = _c17*_c19
    _c265 = _c22*c_r
    _c266 = _c17*_c21
    _c267 = _c2*_c214
    _c268 = _c214*_c3
    _c269 = _c0*_c13
    _c270 = _c109*_c268 + _c110*_c267 + _c12*_c268 + _c213*_c248 + _c213*_c250 + _c213*_c251 + _c213*_c252 + _c213*_c253 + _c213*_c254 + _c214*_c255 + _c214*_c256 + _c214*_c257 + _c214*_c258 + _c214*_c259 + _c214*_c260 + _c214*_c261 + _c214*_c262 + _c214*_c263 + _c214*_c264 + _c214*_c265 + _c214*_c266 + _c214*_c269 + _c216*_c56 + _c216*_c58 + _c216*k_f + _c218*_c56 + _c218*_c58 + _c218*k_r + _c220*_c39 + _c220*k_f + _c220*k_r + _c221*_c52 + _c221*_c53 + _c221*_c54 - _c221*_c55 + _c221*_c57 + _c221*_c59 + _c221*_c60 + _c221*_c61 + _c228*_c250 + _c228*_c251 + _c228*_c252 + _c228*_c253 + _c228*_c254 + _c230*_c256 + _c230*_c258 + _c230*_c260 + _c230*_c262 + _c230*_c264 + _c230*_c266 + _c235*_c250 + _c235*_c251 + _c235*_c252 + _c235*_c253 + _c235*_c254 + _c237*_c255 + _c237*_c257 + _c237*_c259 + _c237*_c261 + _c237*_c263 + _c237*_c265 + _c249*m_uf + _c249*m_ur + _c267*_c5 + _c268*_c4
    _c271 = _c0*_c240 + _c13*_c238 + _c17*_c238 + _c23*_c238 + _c236 + _c238*_c24 + _c239 - _c241 + _c247 + _c270
    _c272 = _c149*_c228
    _c273 = _c23*_c231
    _c274 = _c228*c_tf
    _c275 = _c18*_c231
    _c276 = _c0*_c274 + _c13*_c231 + _c15*_c231 + _c20*_c231 + _c22*_c231 + _c272 + _c273 - _c275
    _c277 = J_y*_c149
    _c278 = _c277*c_tr
    _c279 = J_y*_c153
    _c280 = _c279*c_tf
    _c281 = _c224*k_tr
    _c282 = _c213*k_tf
    _c283 = _c282*c_tr
    _c284 = J_y*c_tf
    _c285 = _c0*_c284
    _c286 = c_tr*m
    _c287 = _c286*c_tf
    _c288 = _c18*_c287
    _c289 = _c237*k_tr
    _c290 = _c20*_c289 + _c238*_c57
    _c291 = _c20*_c287 + _c290
    _c292 = _c230*k_tf
    _c293 = _c23*_c292 + _c231*_c60
    _c294 = _c23*_c287 + _c293
    _c295 = _c17*c_tf
    _c296 = _c24*_c287
    _c297 = _c228*k_tf
    _c298 = _c21*_c282
    _c299 = _c224*_c58
    _c300 = _c24*_c292
    _c301 = _c231*_c61
    _c302 = _c19*_c282 + _c224*_c56
    _c303 = _c17*_c292 + _c224*k_r + _c231*_c54 + _c274*k_r + _c282*c_r + _c297*c_r + _c298 + _c299 + _c300 + _c301 + _c302
    _c304 = _c286*_c295 + _c296 + _c303
    _c305 = _c15*c_tf
    _c306 = _c22*_c287
    _c307 = c_f*k_tr
    _c308 = c_tr*k_f
    _c309 = _c213*k_tr
    _c310 = _c21*_c309
    _c311 = _c242*_c58
    _c312 = _c22*_c289
    _c313 = _c238*_c59
    _c314 = _c19*_c309 + _c242*_c56
    _c315 = _c15*_c289 + _c213*_c307 + _c213*_c308 + _c235*_c307 + _c235*_c308 + _c238*_c53 + _c310 + _c311 + _c312 + _c313 + _c314
    _c316 = _c286*_c305 + _c306 + _c315
    _c317 = _c235*k_tr
    _c318 = _c17*_c244
    _c319 = _c106*_c152
    _c320 = _c23*_c244
    _c321 = _c24*_c244
    _c322 = c_tr*m_uf
    _c323 = _c2*m_uf
    _c324 = _c3*m_uf
    _c325 = _c4*c_tr
    _c326 = _c18*_c289
    _c327 = _c238*_c55
    _c328 = _c317*c_r
    _c329 = c_tr*k_r
    _c330 = _c235*_c329
    _c331 = _c15*_c153
    _c332 = _c152*m_uf
    _c333 = _c153*m_uf
    _c334 = J_y*c_ic_diff
    _c335 = J_y*_c244
    _c336 = _c152*_c334 + _c19*_c279 + _c19*_c335 + _c21*_c279 + _c21*_c335 + _c279*c_f
    _c337 = _c105*_c332 + _c20*_c333 + _c22*_c333 + _c259*_c322 + _c261*_c322 + _c328 + _c330 + _c331*m_uf + _c336
    _c338 = c_f*k_r
    _c339 = c_ic_diff*k_ic_sum
    _c340 = c_ic_sum*k_ic_diff
    _c341 = c_r*k_f
    _c342 = _c56*c_f
    _c343 = _c58*c_f
    _c344 = _c19*k_f
    _c345 = _c19*k_r
    _c346 = _c21*k_f
    _c347 = _c21*k_r
    _c348 = _c56*c_r
    _c349 = _c58*c_r
    _c350 = _c15*k_r
    _c351 = _c54*c_f
    _c352 = _c88*c_ic_diff
    _c353 = _c90*c_ic_diff
    _c354 = _c87*c_ic_sum
    _c355 = _c89*c_ic_sum
    _c356 = _c53*c_r
    _c357 = _c17*k_f
    _c358 = _c15*_c56
    _c359 = _c60*c_f
    _c360 = _c15*_c58
    _c361 = _c61*c_f
    _c362 = _c19*_c53
    _c363 = _c23*k_f
    _c364 = _c20*k_r
    _c365 = _c19*_c54
    _c366 = _c21*_c53
    _c367 = _c24*k_f
    _c368 = _c22*k_r
    _c369 = _c21*_c54
    _c370 = _c57*c_r
    _c371 = _c17*_c56
    _c372 = _c59*c_r
    _c373 = _c17*_c58
    _c374 = _c214*_c41
    _c375 = _c214*_c42
    _c376 = _c214*k_f
    _c377 = _c13*_c39
    _c378 = _c0*_c52
    _c379 = _c101*_c267 + _c110*_c374 + _c12*_c375 + _c18*_c376 + _c213*_c338 + _c213*_c339 + _c213*_c340 + _c213*_c341 + _c213*_c342 + _c213*_c343 + _c213*_c344 + _c213*_c345 + _c213*_c346 + _c213*_c347 + _c213*_c348 + _c213*_c349 + _c214*_c350 + _c214*_c351 + _c214*_c352 + _c214*_c353 + _c214*_c354 + _c214*_c355 + _c214*_c356 + _c214*_c357 + _c214*_c358 + _c214*_c359 + _c214*_c360 + _c214*_c361 + _c214*_c362 + _c214*_c363 + _c214*_c364 + _c214*_c365 + _c214*_c366 + _c214*_c367 + _c214*_c368 + _c214*_c369 + _c214*_c370 + _c214*_c371 + _c214*_c372 + _c214*_c373 + _c214*_c377 + _c214*_c378 + _c228*_c338 + _c228*_c339 + _c228*_c340 + _c228*_c341 + _c228*_c342 + _c228*_c343 + _c228*_c344 + _c228*_c345 + _c228*_c346 + _c228*_c347 + _c228*_c348 + _c228*_c349 + _c230*_c351 + _c230*_c353 + _c230*_c355 + _c230*_c357 + _c230*_c359 + _c230*_c361 + _c230*_c363 + _c230*_c365 + _c230*_c367 + _c230*_c369 + _c230*_c371 + _c230*_c373 + _c235*_c338 + _c235*_c339 + _c235*_c340 + _c235*_c341 + _c235*_c342 + _c235*_c343 + _c235*_c344 + _c235*_c345 + _c235*_c346 + _c235*_c347 + _c235*_c348 + _c235*_c349 + _c237*_c350 + _c237*_c352 + _c237*_c354 + _c237*_c356 + _c237*_c358 + _c237*_c360 + _c237*_c362 + _c237*_c364 + _c237*_c366 + _c237*_c368 + _c237*_c370 + _c237*_c372 + _c267*_c44 + _c267*_c96 + _c268*_c43 + _c268*_c51 + _c268*_c95 + _c375*_c4
    _c380 = _c0*_c317 + _c13*_c289 + _c161*_c324 + _c162*_c323 + _c163*_c323 + _c164*_c323 + _c17*_c289 + _c23*_c289 + _c238*_c52 + _c238*_c54 + _c238*_c60 + _c238*_c61 + _c24*_c289 + _c240*_c39 + _c264*_c286 + _c264*_c322 + _c266*_c286 + _c266*_c322 + _c269*_c322 + _c318*m + _c318*m_uf + _c319*m + _c319*m_uf + _c320*m + _c320*m_uf + _c321*m + _c321*m_uf + _c324*_c325 - _c326 - _c327 + _c337 + _c379
    _c381 = _c15*_c227
    _c382 = _c105*_c150
    _c383 = _c19*_c305
    _c384 = _c21*_c305
    _c385 = _c20*_c227
    _c386 = _c22*_c227
    _c387 = _c2*m_ur
    _c388 = _c3*m_ur
    _c389 = _c18*_c292
    _c390 = _c231*_c55
    _c391 = c_tf*m_ur
    _c392 = _c297*c_f
    _c393 = _c274*k_f
    _c394 = _c149*_c17
    _c395 = _c150*m_ur
    _c396 = _c149*m_ur
    _c397 = _c295*m_ur
    _c398 = J_y*_c227
    _c399 = _c150*_c334 + _c19*_c277 + _c19*_c398 + _c21*_c277 + _c21*_c398 + _c277*c_r
    _c400 = _c106*_c395 + _c19*_c397 + _c21*_c397 + _c23*_c396 + _c24*_c396 + _c392 + _c393 + _c394*m_ur + _c399
    _c401 = _c0*_c297 + _c13*_c292 + _c15*_c292 + _c155*_c388 + _c156*_c388 + _c157*_c387 + _c158*_c388 + _c159*_c387 + _c20*_c292 + _c22*_c292 + _c231*_c52 + _c231*_c53 + _c231*_c57 + _c231*_c59 + _c269*_c391 + _c274*_c39 + _c381*m + _c381*m_ur + _c382*m + _c382*m_ur + _c383*m + _c383*m_ur + _c384*m + _c384*m_ur + _c385*m + _c385*m_ur + _c386*m + _c386*m_ur - _c389 - _c390 + _c400
    _c402 = _c282*k_tr
    _c403 = J_y*k_tf
    _c404 = _c403*c_tr
    _c405 = _c284*_c39
    _c406 = _c2*c_tr
    _c407 = _c3*c_tr
    _c408 = k_tr*m
    _c409 = _c408*c_tf
    _c410 = _c286*k_tf
    _c411 = _c18*_c409
    _c412 = _c18*_c410
    _c413 = _c287*_c55
    _c414 = c_tf*c_tr
    _c415 = _c20*c_tf
    _c416 = _c289*_c57
    _c417 = _c20*_c410 + _c287*_c57 + _c408*_c415 + _c416
    _c418 = _c23*c_tf
    _c419 = _c292*_c60
    _c420 = _c23*_c410 + _c287*_c60 + _c408*_c418 + _c419
    _c421 = _c24*c_tf
    _c422 = _c408*_c421
    _c423 = _c24*_c410
    _c424 = _c287*_c61
    _c425 = _c398*k_tr
    _c426 = _c279*k_tf
    _c427 = _c284*_c329
    _c428 = _c425 + _c426 + _c427
    _c429 = _c282*_c56
    _c430 = _c282*_c58
    _c431 = _c292*_c61
    _c432 = _c282*k_r + _c292*_c54 + _c297*k_r + _c429 + _c430 + _c431
    _c433 = _c17*_c410 + _c287*_c54 + _c295*_c408 + _c422 + _c423 + _c424 + _c428 + _c432
    _c434 = _c22*c_tf
    _c435 = _c408*_c434
    _c436 = _c22*_c410
    _c437 = _c287*_c59
    _c438 = _c277*k_tr
    _c439 = _c335*k_tf
    _c440 = _c284*_c308
    _c441 = _c438 + _c439 + _c440
    _c442 = _c309*_c56
    _c443 = k_f*k_tr
    _c444 = _c309*_c58
    _c445 = _c289*_c59
    _c446 = _c213*_c443 + _c289*_c53 + _c317*k_f + _c442 + _c444 + _c445
    _c447 = _c15*_c410 + _c287*_c53 + _c305*_c408 + _c435 + _c436 + _c437 + _c441 + _c446
    _c448 = _c150*c_tr
    _c449 = _c149*c_tr
    _c450 = _c295*c_tr
    _c451 = _c297*k_f
    _c452 = k_tf*m_ur
    _c453 = _c149*_c54
    _c454 = _c166*_c90
    _c455 = k_f*m_ur
    _c456 = _c452*c_f
    _c457 = J_y*_c250
    _c458 = J_y*k_ic_sum
    _c459 = J_y*k_ic_diff
    _c460 = _c284*k_r
    _c461 = _c150*_c459 + _c166*_c458 + _c19*_c460 + _c21*_c460 + _c249*k_tf + _c251*_c403 + _c252*_c403 + _c253*_c403 + _c254*_c403 + _c277*_c56 + _c277*_c58 + _c277*k_r + _c284*_c344 + _c284*_c346 + _c398*_c56 + _c398*_c58 + _c398*k_f + _c457*k_tf
    _c462 = _c23*_c456 + _c24*_c456 + _c256*_c452 + _c258*_c452 + _c264*_c452 + _c266*_c452 + _c295*_c455 + _c365*_c391 + _c369*_c391 + _c395*_c89 + _c396*_c60 + _c396*_c61 + _c397*_c56 + _c397*_c58 + _c418*_c455 + _c421*_c455 + _c451 + _c453*m_ur + _c454*m_ur + _c461
    _c463 = _c106*_c448 + _c19*_c450 + _c21*_c450 + _c23*_c449 + _c24*_c449 + _c394*c_tr + _c462
    _c464 = _c317*k_r
    _c465 = k_tr*m_uf
    _c466 = _c329*m_uf
    _c467 = _c168*_c88
    _c468 = _c153*_c53
    _c469 = J_y*_c307
    _c470 = J_y*k_tr
    _c471 = J_y*_c308
    _c472 = J_y*_c329
    _c473 = _c152*_c459 + _c168*_c458 + _c19*_c469 + _c19*_c471 + _c19*_c472 + _c21*_c469 + _c21*_c471 + _c21*_c472 + _c249*k_tr + _c253*_c470 + _c254*_c470 + _c279*_c56 + _c279*_c58 + _c279*k_f + _c335*_c56 + _c335*_c58 + _c335*k_r + _c457*k_tr
    _c474 = _c15*_c466 + _c20*_c466 + _c22*_c466 + _c255*_c465 + _c257*_c465 + _c259*_c465 + _c261*_c465 + _c263*_c465 + _c265*_c465 + _c322*_c358 + _c322*_c360 + _c322*_c362 + _c322*_c366 + _c332*_c87 + _c333*_c57 + _c333*_c59 + _c464 + _c467*m_uf + _c468*m_uf + _c473
    _c475 = _c105*_c448 + _c153*_c415 + _c153*_c434 + _c331*c_tf + _c383*c_tr + _c384*c_tr + _c474
    _c476 = _c17*_c307
    _c477 = _c244*_c54
    _c478 = _c168*_c90
    _c479 = _c152*_c89
    _c480 = _c17*_c308
    _c481 = _c23*_c307
    _c482 = _c24*_c307
    _c483 = _c244*_c60
    _c484 = _c244*_c61
    _c485 = _c23*_c308
    _c486 = _c24*_c308
    _c487 = _c110*_c2
    _c488 = _c2*_c5
    _c489 = _c2*_c322
    _c490 = _c12*_c3
    _c491 = _c162*_c41
    _c492 = _c42*m_uf
    _c493 = _c3*_c4
    _c494 = _c308*m_uf
    _c495 = _c18*_c494
    _c496 = _c3*_c322
    _c497 = _c289*_c55
    _c498 = _c139*_c323
    _c499 = k_ic_diff*k_ic_sum
    _c500 = k_f*k_r
    _c501 = _c56*k_f
    _c502 = _c56*k_r
    _c503 = _c58*k_f
    _c504 = _c58*k_r
    _c505 = _c87*k_ic_sum
    _c506 = _c89*k_ic_sum
    _c507 = _c53*k_r
    _c508 = _c54*k_f
    _c509 = _c53*_c56
    _c510 = _c230*k_f
    _c511 = _c57*k_r
    _c512 = _c54*_c56
    _c513 = _c53*_c58
    _c514 = _c59*k_r
    _c515 = _c54*_c58
    _c516 = _c39*_c52
    _c517 = _c213*_c499 + _c213*_c500 + _c213*_c501 + _c213*_c502 + _c213*_c503 + _c213*_c504 + _c214*_c505 + _c214*_c506 + _c214*_c507 + _c214*_c508 + _c214*_c509 + _c214*_c511 + _c214*_c512 + _c214*_c513 + _c214*_c514 + _c214*_c515 + _c214*_c516 + _c228*_c499 + _c228*_c500 + _c228*_c501 + _c228*_c502 + _c228*_c503 + _c228*_c504 + _c230*_c506 + _c230*_c508 + _c230*_c512 + _c230*_c515 + _c235*_c499 + _c235*_c500 + _c235*_c501 + _c235*_c502 + _c235*_c503 + _c235*_c504 + _c237*_c505 + _c237*_c507 + _c237*_c509 + _c237*_c511 + _c237*_c513 + _c237*_c514 + _c374*_c96 + _c375*_c43 + _c375*_c51 + _c375*_c95 + _c376*_c55 + _c376*_c60 + _c376*_c61 + _c510*_c60 + _c510*_c61
    _c518 = _c145*_c323*_c42 + _c161*_c492 + _c164*_c41*m_uf + _c258*_c408 + _c258*_c465 + _c264*_c408 + _c264*_c465 + _c266*_c408 + _c266*_c465 + _c269*_c465 + _c286*_c365 + _c286*_c369 + _c286*_c371 + _c286*_c373 + _c289*_c52 + _c289*_c54 + _c289*_c60 + _c289*_c61 + _c3*_c498 + _c317*_c39 + _c322*_c365 + _c322*_c369 + _c322*_c371 + _c322*_c373 + _c322*_c377 + _c322*_c378 + _c325*_c492 + _c332*_c89 + _c43*_c496 + _c44*_c489 + _c465*_c487 + _c465*_c488 + _c465*_c490 + _c465*_c493 + _c476*m + _c476*m_uf + _c477*m + _c477*m_uf + _c478*m + _c478*m_uf + _c479*m + _c480*m + _c480*m_uf + _c481*m + _c481*m_uf + _c482*m + _c482*m_uf + _c483*m + _c483*m_uf + _c484*m + _c484*m_uf + _c485*m + _c485*m_uf + _c486*m + _c486*m_uf + _c489*_c96 + _c491*m_uf + _c495 + _c496*_c51 - _c497 + _c517
    _c519 = _c255*k_tf
    _c520 = _c305*k_r
    _c521 = k_tf*m
    _c522 = _c166*_c88
    _c523 = _c87*m
    _c524 = _c227*_c53
    _c525 = _c305*_c56
    _c526 = _c305*_c58
    _c527 = _c53*c_tf
    _c528 = _c527*m
    _c529 = k_r*m
    _c530 = _c227*_c57
    _c531 = _c227*_c59
    _c532 = _c2*_c391
    _c533 = _c157*_c41
    _c534 = _c42*m_ur
    _c535 = _c455*c_tf
    _c536 = _c18*_c535
    _c537 = _c3*_c391
    _c538 = _c292*_c55
    _c539 = _c121*_c3
    _c540 = _c129*_c41
    _c541 = _c150*_c523 + _c155*_c534 + _c156*_c534 + _c158*_c534 + _c19*_c528 + _c21*_c528 + _c257*_c452 + _c257*_c521 + _c259*_c452 + _c259*_c521 + _c261*_c452 + _c261*_c521 + _c263*_c452 + _c263*_c521 + _c265*_c452 + _c265*_c521 + _c269*_c452 + _c292*_c52 + _c292*_c53 + _c292*_c57 + _c292*_c59 + _c297*_c39 + _c362*_c391 + _c364*_c391 + _c366*_c391 + _c368*_c391 + _c377*_c391 + _c378*_c391 + _c387*_c539 + _c388*_c540 + _c395*_c87 + _c415*_c529 + _c43*_c537 + _c434*_c529 + _c44*_c532 + _c452*_c487 + _c452*_c488 + _c452*_c490 + _c452*_c493 + _c51*_c537 + _c519*m + _c519*m_ur + _c520*m + _c520*m_ur + _c522*m + _c522*m_ur + _c524*m + _c524*m_ur + _c525*m + _c525*m_ur + _c526*m + _c526*m_ur + _c530*m + _c530*m_ur + _c531*m + _c531*m_ur + _c532*_c96 + _c533*m_ur + _c536 - _c538
    _c542 = _c403*k_tr
    _c543 = _c542*c_r
    _c544 = _c460*k_tr
    _c545 = _c329*_c403
    _c546 = _c408*k_tf
    _c547 = _c23*_c546
    _c548 = _c409*_c60
    _c549 = _c410*_c60
    _c550 = _c307*_c403
    _c551 = _c284*_c443
    _c552 = _c308*_c403
    _c553 = _c2*k_tr
    _c554 = _c2*k_tf
    _c555 = _c2*_c414
    _c556 = _c3*k_tr
    _c557 = _c3*k_tf
    _c558 = _c42*c_tr
    _c559 = _c308*c_tf
    _c560 = _c18*_c559
    _c561 = _c3*_c414
    _c562 = _c18*_c546
    _c563 = _c409*_c55
    _c564 = _c410*_c55
    _c565 = c_tf*k_tr
    _c566 = c_tr*k_tf
    _c567 = _c54*c_tf
    _c568 = _c24*_c546
    _c569 = _c409*_c61
    _c570 = _c410*_c61
    _c571 = _c17*_c546 + _c408*_c567 + _c410*_c54 + _c568 + _c569 + _c570
    _c572 = _c20*_c546 + _c409*_c57 + _c410*_c57
    _c573 = _c22*_c546
    _c574 = _c409*_c59
    _c575 = _c410*_c59
    _c576 = _c15*_c546 + _c408*_c527 + _c410*_c53 + _c573 + _c574 + _c575
    _c577 = _c307*_c54
    _c578 = _c17*_c443
    _c579 = _c308*_c54
    _c580 = _c307*_c60
    _c581 = _c307*_c61
    _c582 = _c23*_c443
    _c583 = _c24*_c443
    _c584 = _c308*m
    _c585 = _c2*_c96
    _c586 = _c2*_c44
    _c587 = _c110*_c41
    _c588 = _c12*_c42
    _c589 = _c443*m_uf
    _c590 = _c18*_c589
    _c591 = _c4*_c42
    _c592 = _c3*_c51
    _c593 = _c3*_c43
    _c594 = _c41*_c96
    _c595 = _c322*_c42
    _c596 = _c494*_c55
    _c597 = _c139*_c41
    _c598 = J_y*_c338
    _c599 = _c334*k_ic_sum
    _c600 = _c458*k_ic_diff
    _c601 = J_y*_c443
    _c602 = _c19*_c601 + _c21*_c601 + _c340*_c470 + _c341*_c470 + _c345*_c470 + _c347*_c470 + _c348*_c470 + _c349*_c470 + _c469*_c56 + _c469*_c58 + _c471*_c56 + _c471*_c58 + _c471*k_r + _c472*_c56 + _c472*_c58 + _c598*k_tr + _c599*k_tr + _c600*c_tr
    _c603 = _c322*_c505 + _c322*_c509 + _c322*_c513 + _c350*_c465 + _c352*_c465 + _c354*_c465 + _c356*_c465 + _c358*_c465 + _c360*_c465 + _c362*_c465 + _c364*_c465 + _c366*_c465 + _c368*_c465 + _c370*_c465 + _c372*_c465 + _c466*_c53 + _c466*_c57 + _c466*_c59 + _c602
    _c604 = _c145*_c41*_c492 + _c286*_c506 + _c286*_c512 + _c286*_c515 + _c322*_c506 + _c322*_c512 + _c322*_c515 + _c322*_c516 + _c322*_c594 + _c324*_c597 + _c353*_c408 + _c353*_c465 + _c355*_c408 + _c355*_c465 + _c365*_c408 + _c365*_c465 + _c369*_c408 + _c369*_c465 + _c371*_c408 + _c371*_c465 + _c373*_c408 + _c373*_c465 + _c377*_c465 + _c378*_c465 + _c42*_c498 + _c43*_c595 + _c465*_c585 + _c465*_c586 + _c465*_c587 + _c465*_c588 + _c465*_c591 + _c465*_c592 + _c465*_c593 + _c494*_c60 + _c494*_c61 + _c51*_c595 + _c577*m + _c577*m_uf + _c578*m + _c578*m_uf + _c579*m + _c579*m_uf + _c580*m + _c580*m_uf + _c581*m + _c581*m_uf + _c582*m + _c582*m_uf + _c583*m + _c583*m_uf + _c584*_c60 + _c584*_c61 + _c590 + _c596 + _c603
    _c605 = _c507*c_tf
    _c606 = _c529*c_tf
    _c607 = _c452*k_f
    _c608 = _c18*_c607
    _c609 = _c391*_c42
    _c610 = _c535*_c55
    _c611 = _c121*_c42
    _c612 = _c121*_c41
    _c613 = _c284*_c500 + _c284*_c501 + _c284*_c503 + _c340*_c403 + _c341*_c403 + _c342*_c403 + _c343*_c403 + _c344*_c403 + _c345*_c403 + _c346*_c403 + _c347*_c403 + _c348*_c403 + _c349*_c403 + _c460*_c56 + _c460*_c58 + _c598*k_tf + _c599*k_tf + _c600*c_tf
    _c614 = _c23*_c607 + _c24*_c607 + _c351*_c452 + _c353*_c452 + _c355*_c452 + _c357*_c452 + _c365*_c452 + _c369*_c452 + _c371*_c452 + _c373*_c452 + _c391*_c506 + _c391*_c512 + _c391*_c515 + _c455*_c567 + _c456*_c60 + _c456*_c61 + _c535*_c60 + _c535*_c61 + _c613
    _c615 = _c350*_c452 + _c350*_c521 + _c352*_c452 + _c352*_c521 + _c354*_c452 + _c354*_c521 + _c356*_c452 + _c356*_c521 + _c358*_c452 + _c358*_c521 + _c360*_c452 + _c360*_c521 + _c362*_c452 + _c362*_c521 + _c364*_c452 + _c364*_c521 + _c366*_c452 + _c366*_c521 + _c368*_c452 + _c368*_c521 + _c370*_c452 + _c370*_c521 + _c372*_c452 + _c372*_c521 + _c377*_c452 + _c378*_c452 + _c387*_c611 + _c388*_c612 + _c391*_c505 + _c391*_c507 + _c391*_c509 + _c391*_c511 + _c391*_c513 + _c391*_c514 + _c391*_c516 + _c391*_c594 + _c43*_c609 + _c452*_c585 + _c452*_c586 + _c452*_c587 + _c452*_c588 + _c452*_c591 + _c452*_c592 + _c452*_c593 + _c51*_c609 + _c523*c_tf*k_ic_sum + _c528*_c56 + _c528*_c58 + _c534*_c540 + _c57*_c606 + _c59*_c606 + _c605*m + _c608 + _c610 + _c614
    _c616 = _c150*k_tr
    _c617 = _c149*k_tr
    _c618 = _c295*k_tr
    _c619 = _c19*c_tr
    _c620 = _c21*c_tr
    _c621 = _c106*_c616 + _c19*_c618 + _c21*_c618 + _c23*_c617 + _c24*_c617 + _c264*_c566 + _c266*_c566 + _c295*_c308 + _c308*_c418 + _c308*_c421 + _c318*k_tf + _c319*k_tf + _c320*k_tf + _c321*k_tf + _c394*k_tr + _c448*_c89 + _c449*_c60 + _c449*_c61 + _c450*_c56 + _c450*_c58 + _c453*c_tr + _c454*c_tr + _c567*_c619 + _c567*_c620
    _c622 = _c152*k_tf
    _c623 = _c153*k_tf
    _c624 = _c153*c_tf
    _c625 = _c105*_c622 + _c20*_c623 + _c22*_c623 + _c259*_c566 + _c261*_c566 + _c305*_c329 + _c329*_c415 + _c329*_c434 + _c331*k_tf + _c381*k_tr + _c382*k_tr + _c383*k_tr + _c384*k_tr + _c385*k_tr + _c386*k_tr + _c448*_c87 + _c468*c_tf + _c522*c_tr + _c525*c_tr + _c526*c_tr + _c527*_c619 + _c527*_c620 + _c57*_c624 + _c59*_c624
    _c626 = _c542*k_r
    _c627 = _c546*_c60
    _c628 = _c546*_c57
    _c629 = _c403*_c443
    _c630 = k_tf*k_tr
    _c631 = _c42*k_tr
    _c632 = _c42*k_tf
    _c633 = _c443*c_tf
    _c634 = _c18*_c633
    _c635 = _c308*k_tf
    _c636 = _c18*_c635
    _c637 = _c414*_c42
    _c638 = _c55*_c559
    _c639 = _c546*_c55
    _c640 = _c546*_c61
    _c641 = _c54*_c546 + _c640
    _c642 = _c546*_c59
    _c643 = _c53*_c546 + _c642
    _c644 = _c443*_c54
    _c645 = _c443*m
    _c646 = _c42*_c51
    _c647 = _c55*_c589
    _c648 = _c42*_c43
    _c649 = _c470*_c500 + _c470*_c502 + _c470*_c504 + _c56*_c601 + _c58*_c601 + _c600*k_tr
    _c650 = _c465*_c505 + _c465*_c507 + _c465*_c509 + _c465*_c511 + _c465*_c513 + _c465*_c514 + _c649
    _c651 = _c408*_c506 + _c408*_c512 + _c408*_c515 + _c465*_c506 + _c465*_c512 + _c465*_c515 + _c465*_c516 + _c465*_c594 + _c465*_c646 + _c465*_c648 + _c492*_c597 + _c589*_c60 + _c589*_c61 + _c60*_c645 + _c61*_c645 + _c644*m + _c644*m_uf + _c647 + _c650
    _c652 = _c55*_c607
    _c653 = _c403*_c500 + _c403*_c501 + _c403*_c502 + _c403*_c503 + _c403*_c504 + _c600*k_tf
    _c654 = _c452*_c506 + _c452*_c508 + _c452*_c512 + _c452*_c515 + _c60*_c607 + _c607*_c61 + _c653
    _c655 = _c452*_c505 + _c452*_c507 + _c452*_c509 + _c452*_c511 + _c452*_c513 + _c452*_c514 + _c452*_c516 + _c452*_c594 + _c452*_c646 + _c452*_c648 + _c505*_c521 + _c507*_c521 + _c509*_c521 + _c511*_c521 + _c513*_c521 + _c514*_c521 + _c534*_c612 + _c652 + _c654
    _c656 = _c19*k_tr
    _c657 = _c21*k_tr
    _c658 = _c56*c_tr
    _c659 = _c58*c_tr
    _c660 = _c258*_c630 + _c264*_c630 + _c266*_c630 + _c295*_c443 + _c308*_c567 + _c365*_c566 + _c369*_c566 + _c371*_c566 + _c373*_c566 + _c414*_c506 + _c418*_c443 + _c421*_c443 + _c453*k_tr + _c454*k_tr + _c476*k_tf + _c477*k_tf + _c478*k_tf + _c479*k_tf + _c480*k_tf + _c481*k_tf + _c482*k_tf + _c483*k_tf + _c484*k_tf + _c485*k_tf + _c486*k_tf + _c559*_c60 + _c559*_c61 + _c56*_c618 + _c567*_c656 + _c567*_c657 + _c567*_c658 + _c567*_c659 + _c58*_c618 + _c60*_c617 + _c61*_c617 + _c616*_c89
    _c661 = _c329*k_tf
    _c662 = _c329*c_tf
    _c663 = _c15*_c661 + _c20*_c661 + _c22*_c661 + _c257*_c630 + _c259*_c630 + _c261*_c630 + _c263*_c630 + _c265*_c630 + _c329*_c527 + _c358*_c566 + _c360*_c566 + _c362*_c566 + _c364*_c565 + _c366*_c566 + _c368*_c565 + _c414*_c505 + _c467*k_tf + _c468*k_tf + _c519*k_tr + _c520*k_tr + _c522*k_tr + _c524*k_tr + _c525*k_tr + _c526*k_tr + _c527*_c656 + _c527*_c657 + _c527*_c658 + _c527*_c659 + _c530*k_tr + _c531*k_tr + _c57*_c623 + _c57*_c662 + _c59*_c623 + _c59*_c662 + _c616*_c87 + _c622*_c87
    _c664 = _c443*k_tf
    _c665 = _c18*_c664
    _c666 = _c55*_c633
    _c667 = _c55*_c635
    _c668 = _c56*k_tr
    _c669 = _c58*k_tr
    _c670 = _c353*_c630 + _c355*_c630 + _c365*_c630 + _c369*_c630 + _c371*_c630 + _c373*_c630 + _c443*_c567 + _c506*_c565 + _c506*_c566 + _c512*_c566 + _c515*_c566 + _c567*_c668 + _c567*_c669 + _c577*k_tf + _c578*k_tf + _c579*k_tf + _c580*k_tf + _c581*k_tf + _c582*k_tf + _c583*k_tf + _c60*_c633 + _c60*_c635 + _c61*_c633 + _c61*_c635
    _c671 = _c350*_c630 + _c352*_c630 + _c354*_c630 + _c356*_c630 + _c358*_c630 + _c360*_c630 + _c362*_c630 + _c364*_c630 + _c366*_c630 + _c368*_c630 + _c370*_c630 + _c372*_c630 + _c505*_c565 + _c505*_c566 + _c509*_c566 + _c511*_c565 + _c513*_c566 + _c514*_c565 + _c527*_c668 + _c527*_c669 + _c53*_c661 + _c57*_c661 + _c59*_c661 + _c605*k_tr
    _c672 = _c55*_c664
    _c673 = _c506*_c630 + _c512*_c630 + _c515*_c630 + _c60*_c664 + _c61*_c664 + _c644*k_tf
    _c674 = _c505*_c630 + _c507*_c630 + _c509*_c630 + _c511*_c630 + _c513*_c630 + _c514*_c630
    _den = numpy.zeros((9,) + shape)
    numpy.multiply(_c213, _c214, out=_den[0:1])
    numpy.add(_c217, _c223, out=_den[1:2])
    numpy.add(_c234 + _c271, _c276, out=_den[2:3])
    numpy.add(_c13*_c287 + _c278 + _c280 + _c281 + _c283 - _c288 + _c291 + _c294 + _c304 + _c316 + _c380 + _c401, _c285*c_tr, out=_den[3:4])
    numpy.add(_c0*_c404 + _c13*_c409 + _c13*_c410 + _c155*_c407 + _c156*_c407 + _c157*_c406 + _c158*_c407 + _c159*_c406 + _c269*_c414 + _c285*k_tr + _c287*_c52 + _c402 - _c411 - _c412 - _c413 + _c417 + _c420 + _c433 + _c447 + _c463 + _c475 + _c518 + _c541, _c405*c_tr, out=_den[4:5])
    numpy.add(_c0*_c542 + _c13*_c546 + _c155*_c556 + _c155*_c558 + _c156*_c556 + _c156*_c558 + _c157*_c553 + _c158*_c556 + _c158*_c558 + _c159*_c553 + _c161*_c557 + _c162*_c554 + _c163*_c554 + _c269*_c565 + _c269*_c566 + _c325*_c557 + _c377*_c414 + _c378*_c414 + _c39*_c404 + _c405*k_tr + _c406*_c539 + _c407*_c540 + _c409*_c52 + _c410*_c52 + _c43*_c561 + _c44*_c555 + _c51*_c561 + _c533*c_tr + _c543 + _c544 + _c545 + _c547 + _c548 + _c549 + _c550 + _c551 + _c552 + _c560 - _c562 - _c563 - _c564 + _c571 + _c572 + _c576 + _c604 + _c615 + _c621 + _c625, _c555*_c96, out=_den[5:6])
    numpy.add(_c155*_c631 + _c156*_c631 + _c158*_c631 + _c161*_c632 + _c269*_c630 + _c325*_c632 + _c377*_c565 + _c377*_c566 + _c378*_c565 + _c378*_c566 + _c39*_c542 + _c406*_c611 + _c407*_c612 + _c414*_c516 + _c414*_c594 + _c43*_c637 + _c487*_c630 + _c488*_c630 + _c490*_c630 + _c491*k_tf + _c493*_c630 + _c51*_c637 + _c52*_c546 + _c533*k_tr + _c539*_c553 + _c540*_c556 + _c540*_c558 + _c565*_c585 + _c565*_c586 + _c565*_c592 + _c565*_c593 + _c566*_c585 + _c566*_c586 + _c566*_c592 + _c626 + _c627 + _c628 + _c629 + _c634 + _c636 + _c638 - _c639 + _c641 + _c643 + _c651 + _c655 + _c660 + _c663, _c566*_c593, out=_den[6:7])
    numpy.add(_c377*_c630 + _c378*_c630 + _c516*_c565 + _c516*_c566 + _c540*_c631 + _c553*_c611 + _c556*_c612 + _c558*_c612 + _c565*_c594 + _c565*_c646 + _c565*_c648 + _c566*_c594 + _c566*_c646 + _c566*_c648 + _c585*_c630 + _c586*_c630 + _c587*_c630 + _c588*_c630 + _c591*_c630 + _c592*_c630 + _c665 + _c666 + _c667 + _c670 + _c671, _c593*_c630, out=_den[7:8])
    numpy.add(_c516*_c630 + _c594*_c630 + _c612*_c631 + _c630*_c646 + _c672 + _c673 + _c674, _c630*_c648, out=_den[8:9])
    _den = numpy.moveaxis(_den.reshape((9,) + shape), (0,), (-1,))
    return _den


def tf_num(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Numerators of every output/input pair, highest power first, zero-padded to the denominator's length.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c0 = 2*c_ic_sum
    _c2 = a*c_f
    _c3 = b*c_r
    _c4 = a*c_ic_sum
    _c5 = b*c_ic_sum
    _c12 = a*c_ic_diff
    _c13 = _c12*b
    _c14 = a**2
    _c15 = _c14*c_f
    _c16 = b**2
    _c17 = _c16*c_r
    _c18 = _c4*b
    _c19 = (1/2)*c_ic_diff
    _c20 = _c14*_c19
    _c21 = (1/2)*c_ic_sum
    _c22 = _c14*_c21
    _c23 = _c16*_c19
    _c24 = _c16*_c21
    _c26 = (1/2)*_c4
    _c27 = (1/2)*_c5
    _c28 = _c19*a
    _c29 = _c19*b
    _c39 = 2*k_ic_sum
    _c41 = a*k_f
    _c42 = b*k_r
    _c43 = a*k_ic_sum
    _c44 = b*k_ic_sum
    _c51 = a*k_ic_diff
    _c52 = _c51*b
    _c53 = _c14*k_f
    _c54 = _c16*k_r
    _c55 = _c43*b
    _c56 = (1/2)*k_ic_diff
    _c57 = _c14*_c56
    _c58 = (1/2)*k_ic_sum
    _c59 = _c14*_c58
    _c60 = _c16*_c56
    _c61 = _c16*_c58
    _c63 = (1/2)*_c43
    _c64 = (1/2)*_c44
    _c65 = _c56*a
    _c66 = _c56*b
    _c87 = _c14*k_ic_diff
    _c88 = _c14*k_ic_sum
    _c89 = _c16*k_ic_diff
    _c90 = _c16*k_ic_sum
    _c95 = 2*_c41
    _c96 = b*k_ic_diff
    _c101 = 2*_c42
    _c105 = _c14*c_ic_diff
    _c106 = _c16*c_ic_diff
    _c109 = 2*_c2
    _c110 = b*c_ic_diff
    _c121 = 2*k_tf
    _c129 = 2*c_tf
    _c139 = 2*k_tr
    _c145 = 2*c_tr
    _c149 = c_f*c_tf
    _c150 = c_ic_sum*c_tf
    _c152 = c_ic_sum*c_tr
    _c153 = c_r*c_tr
    _c155 = _c12*c_tf
    _c156 = _c4*c_tf
    _c157 = _c110*c_tf
    _c158 = _c129*_c2
    _c159 = _c5*c_tf
    _c161 = _c12*c_tr
    _c162 = _c110*c_tr
    _c163 = _c5*c_tr
    _c164 = _c145*_c3
    _c166 = c_ic_diff*c_tf
    _c168 = c_ic_diff*c_tr
    _c213 = J_y*m
    _c214 = m_uf*m_ur
    _c215 = _c213*_c214
    _c216 = _c213*m_ur
    _c217 = _c216*c_tf
    _c218 = _c213*m_uf
    _c219 = _c218*c_tr
    _c220 = J_y*_c214
    _c221 = _c214*m
    _c222 = _c0*_c220 + _c13*_c221 + _c15*_c221 + _c17*_c221 - _c18*_c221 + _c19*_c216 + _c19*_c218 + _c20*_c221 + _c21*_c216 + _c21*_c218 + _c216*c_f + _c218*c_r + _c22*_c221 + _c220*c_f + _c220*c_r + _c221*_c23 + _c221*_c24
    _c223 = _c219 + _c222
    _c224 = _c213*c_tf
    _c225 = _c224*c_tr
    _c226 = _c19*_c224
    _c227 = c_r*c_tf
    _c228 = J_y*m_ur
    _c229 = _c21*_c224
    _c230 = m*m_ur
    _c231 = _c230*c_tf
    _c232 = _c231*_c24
    _c233 = _c17*_c231 + _c213*_c227 + _c216*k_tf + _c226 + _c227*_c228 + _c229 + _c232
    _c234 = _c225 + _c233
    _c235 = J_y*m_uf
    _c236 = _c153*_c235
    _c237 = m*m_uf
    _c238 = _c237*c_tr
    _c239 = _c20*_c238
    _c240 = _c235*c_tr
    _c241 = _c18*_c238
    _c242 = _c213*c_tr
    _c243 = _c19*_c242
    _c244 = c_f*c_tr
    _c245 = _c21*_c242
    _c246 = _c22*_c238
    _c247 = _c15*_c238 + _c213*_c244 + _c218*k_tr + _c235*_c244 + _c243 + _c245 + _c246
    _c248 = c_f*c_r
    _c249 = J_y*_c248
    _c250 = c_ic_diff*c_ic_sum
    _c251 = _c19*c_f
    _c252 = _c21*c_f
    _c253 = _c19*c_r
    _c254 = _c21*c_r
    _c255 = _c15*c_r
    _c256 = _c17*c_f
    _c257 = _c105*c_ic_sum
    _c258 = _c106*c_ic_sum
    _c259 = _c15*_c19
    _c260 = _c23*c_f
    _c261 = _c15*_c21
    _c262 = _c24*c_f
    _c263 = _c20*c_r
    _c264 = _c17*_c19
    _c265 = _c22*c_r
    _c266 = _c17*_c21
    _c267 = _c2*_c214
    _c268 = _c214*_c3
    _c269 = _c0*_c13
    _c270 = _c109*_c268 + _c110*_c267 + _c12*_c268 + _c213*_c248 + _c213*_c250 + _c213*_c251 + _c213*_c252 + _c213*_c253 + _c213*_c254 + _c214*_c255 + _c214*_c256 + _c214*_c257 + _c214*_c258 + _c214*_c259 + _c214*_c260 + _c214*_c261 + _c214*_c262 + _c214*_c263 + _c214*_c264 + _c214*_c265 + _c214*_c266 + _c214*_c269 + _c216*_c56 + _c216*_c58 + _c216*k_f + _c218*_c56 + _c218*_c58 + _c218*k_r + _c220*_c39 + _c220*k_f + _c220*k_r + _c221*_c52 + _c221*_c53 + _c221*_c54 - _c221*_c55 + _c221*_c57 + _c221*_c59 + _c221*_c60 + _c221*_c61 + _c228*_c250 + _c228*_c251 + _c228*_c252 + _c228*_c253 + _c228*_c254 + _c230*_c256 + _c230*_c258 + _c230*_c260 + _c230*_c262 + _c230*_c264 + _c230*_c266 + _c235*_c250 + _c235*_c251 + _c235*_c252 + _c235*_c253 + _c235*_c254 + _c237*_c255 + _c237*_c257 + _c237*_c259 + _c237*_c261 + _c237*_c263 + _c237*_c265 + _c249*m_uf + _c249*m_ur + _c267*_c5 + _c268*_c4
    _c271 = _c0*_c240 + _c13*_c238 + _c17*_c238 + _c23*_c238 + _c236 + _c238*_c24 + _c239 - _c241 + _c247 + _c270
    _c272 = _c149*_c228
    _c273 = _c23*_c231
    _c274 = _c228*c_tf
    _c275 = _c18*_c231
    _c276 = _c0*_c274 + _c13*_c231 + _c15*_c231 + _c20*_c231 + _c22*_c231 + _c272 + _c273 - _c275
    _c277 = J_y*_c149
    _c278 = _c277*c_tr
    _c279 = J_y*_c153
    _c280 = _c279*c_tf
    _c281 = _c224*k_tr
    _c282 = _c213*k_tf
    _c283 = _c282*c_tr
    _c284 = J_y*c_tf
    _c286 = c_tr*m
    _c287 = _c286*c_tf
    _c288 = _c18*_c287
    _c289 = _c237*k_tr
    _c290 = _c20*_c289 + _c238*_c57
    _c291 = _c20*_c287 + _c290
    _c292 = _c230*k_tf
    _c293 = _c23*_c292 + _c231*_c60
    _c294 = _c23*_c287 + _c293
    _c295 = _c17*c_tf
    _c296 = _c24*_c287
    _c297 = _c228*k_tf
    _c298 = _c21*_c282
    _c299 = _c224*_c58
    _c300 = _c24*_c292
    _c301 = _c231*_c61
    _c302 = _c19*_c282 + _c224*_c56
    _c303 = _c17*_c292 + _c224*k_r + _c231*_c54 + _c274*k_r + _c282*c_r + _c297*c_r + _c298 + _c299 + _c300 + _c301 + _c302
    _c304 = _c286*_c295 + _c296 + _c303
    _c305 = _c15*c_tf
    _c306 = _c22*_c287
    _c307 = c_f*k_tr
    _c308 = c_tr*k_f
    _c309 = _c213*k_tr
    _c310 = _c21*_c309
    _c311 = _c242*_c58
    _c312 = _c22*_c289
    _c313 = _c238*_c59
    _c314 = _c19*_c309 + _c242*_c56
    _c315 = _c15*_c289 + _c213*_c307 + _c213*_c308 + _c235*_c307 + _c235*_c308 + _c238*_c53 + _c310 + _c311 + _c312 + _c313 + _c314
    _c316 = _c286*_c305 + _c306 + _c315
    _c317 = _c235*k_tr
    _c318 = _c17*_c244
    _c319 = _c106*_c152
    _c320 = _c23*_c244
    _c321 = _c24*_c244
    _c322 = c_tr*m_uf
    _c323 = _c2*m_uf
    _c324 = _c3*m_uf
    _c325 = _c4*c_tr
    _c326 = _c18*_c289
    _c327 = _c238*_c55
    _c328 = _c317*c_r
    _c329 = c_tr*k_r
    _c330 = _c235*_c329
    _c331 = _c15*_c153
    _c332 = _c152*m_uf
    _c333 = _c153*m_uf
    _c334 = J_y*c_ic_diff
    _c335 = J_y*_c244
    _c336 = _c152*_c334 + _c19*_c279 + _c19*_c335 + _c21*_c279 + _c21*_c335 + _c279*c_f
    _c337 = _c105*_c332 + _c20*_c333 + _c22*_c333 + _c259*_c322 + _c261*_c322 + _c328 + _c330 + _c331*m_uf + _c336
    _c338 = c_f*k_r
    _c339 = c_ic_diff*k_ic_sum
    _c340 = c_ic_sum*k_ic_diff
    _c341 = c_r*k_f
    _c342 = _c56*c_f
    _c343 = _c58*c_f
    _c344 = _c19*k_f
    _c345 = _c19*k_r
    _c346 = _c21*k_f
    _c347 = _c21*k_r
    _c348 = _c56*c_r
    _c349 = _c58*c_r
    _c350 = _c15*k_r
    _c351 = _c54*c_f
    _c352 = _c88*c_ic_diff
    _c353 = _c90*c_ic_diff
    _c354 = _c87*c_ic_sum
    _c355 = _c89*c_ic_sum
    _c356 = _c53*c_r
    _c357 = _c17*k_f
    _c358 = _c15*_c56
    _c359 = _c60*c_f
    _c360 = _c15*_c58
    _c361 = _c61*c_f
    _c362 = _c19*_c53
    _c363 = _c23*k_f
    _c364 = _c20*k_r
    _c365 = _c19*_c54
    _c366 = _c21*_c53
    _c367 = _c24*k_f
    _c368 = _c22*k_r
    _c369 = _c21*_c54
    _c370 = _c57*c_r
    _c371 = _c17*_c56
    _c372 = _c59*c_r
    _c373 = _c17*_c58
    _c374 = _c214*_c41
    _c375 = _c214*_c42
    _c376 = _c214*k_f
    _c377 = _c13*_c39
    _c378 = _c0*_c52
    _c379 = _c101*_c267 + _c110*_c374 + _c12*_c375 + _c18*_c376 + _c213*_c338 + _c213*_c339 + _c213*_c340 + _c213*_c341 + _c213*_c342 + _c213*_c343 + _c213*_c344 + _c213*_c345 + _c213*_c346 + _c213*_c347 + _c213*_c348 + _c213*_c349 + _c214*_c350 + _c214*_c351 + _c214*_c352 + _c214*_c353 + _c214*_c354 + _c214*_c355 + _c214*_c356 + _c214*_c357 + _c214*_c358 + _c214*_c359 + _c214*_c360 + _c214*_c361 + _c214*_c362 + _c214*_c363 + _c214*_c364 + _c214*_c365 + _c214*_c366 + _c214*_c367 + _c214*_c368 + _c214*_c369 + _c214*_c370 + _c214*_c371 + _c214*_c372 + _c214*_c373 + _c214*_c377 + _c214*_c378 + _c228*_c338 + _c228*_c339 + _c228*_c340 + _c228*_c341 + _c228*_c342 + _c228*_c343 + _c228*_c344 + _c228*_c345 + _c228*_c346 + _c228*_c347 + _c228*_c348 + _c228*_c349 + _c230*_c351 + _c230*_c353 + _c230*_c355 + _c230*_c357 + _c230*_c359 + _c230*_c361 + _c230*_c363 + _c230*_c365 + _c230*_c367 + _c230*_c369 + _c230*_c371 + _c230*_c373 + _c235*_c338 + _c235*_c339 + _c235*_c340 + _c235*_c341 + _c235*_c342 + _c235*_c343 + _c235*_c344 + _c235*_c345 + _c235*_c346 + _c235*_c347 + _c235*_c348 + _c235*_c349 + _c237*_c350 + _c237*_c352 + _c237*_c354 + _c237*_c356 + _c237*_c358 + _c237*_c360 + _c237*_c362 + _c237*_c364 + _c237*_c366 + _c237*_c368 + _c237*_c370 + _c237*_c372 + _c267*_c44 + _c267*_c96 + _c268*_c43 + _c268*_c51 + _c268*_c95 + _c375*_c4
    _c380 = _c0*_c317 + _c13*_c289 + _c161*_c324 + _c162*_c323 + _c163*_c323 + _c164*_c323 + _c17*_c289 + _c23*_c289 + _c238*_c52 + _c238*_c54 + _c238*_c60 + _c238*_c61 + _c24*_c289 + _c240*_c39 + _c264*_c286 + _c264*_c322 + _c266*_c286 + _c266*_c322 + _c269*_c322 + _c318*m + _c318*m_uf + _c319*m + _c319*m_uf + _c320*m + _c320*m_uf + _c321*m + _c321*m_uf + _c324*_c325 - _c326 - _c327 + _c337 + _c379
    _c381 = _c15*_c227
    _c382 = _c105*_c150
    _c383 = _c19*_c305
    _c384 = _c21*_c305
    _c385 = _c20*_c227
    _c386 = _c22*_c227
    _c387 = _c2*m_ur
    _c388 = _c3*m_ur
    _c389 = _c18*_c292
    _c390 = _c231*_c55
    _c391 = c_tf*m_ur
    _c392 = _c297*c_f
    _c393 = _c274*k_f
    _c394 = _c149*_c17
    _c395 = _c150*m_ur
    _c396 = _c149*m_ur
    _c397 = _c295*m_ur
    _c398 = J_y*_c227
    _c399 = _c150*_c334 + _c19*_c277 + _c19*_c398 + _c21*_c277 + _c21*_c398 + _c277*c_r
    _c400 = _c106*_c395 + _c19*_c397 + _c21*_c397 + _c23*_c396 + _c24*_c396 + _c392 + _c393 + _c394*m_ur + _c399
    _c401 = _c0*_c297 + _c13*_c292 + _c15*_c292 + _c155*_c388 + _c156*_c388 + _c157*_c387 + _c158*_c388 + _c159*_c387 + _c20*_c292 + _c22*_c292 + _c231*_c52 + _c231*_c53 + _c231*_c57 + _c231*_c59 + _c269*_c391 + _c274*_c39 + _c381*m + _c381*m_ur + _c382*m + _c382*m_ur + _c383*m + _c383*m_ur + _c384*m + _c384*m_ur + _c385*m + _c385*m_ur + _c386*m + _c386*m_ur - _c389 - _c390 + _c400
    _c402 = _c282*k_tr
    _c403 = J_y*k_tf
    _c408 = k_tr*m
    _c409 = _c408*c_tf
    _c410 = _c286*k_tf
    _c411 = _c18*_c409
    _c412 = _c18*_c410
    _c413 = _c287*_c55
    _c414 = c_tf*c_tr
    _c415 = _c20*c_tf
    _c416 = _c289*_c57
    _c417 = _c20*_c410 + _c287*_c57 + _c408*_c415 + _c416
    _c418 = _c23*c_tf
    _c419 = _c292*_c60
    _c420 = _c23*_c410 + _c287*_c60 + _c408*_c418 + _c419
    _c421 = _c24*c_tf
    _c422 = _c408*_c421
    _c423 = _c24*_c410
    _c424 = _c287*_c61
    _c425 = _c398*k_tr
    _c426 = _c279*k_tf
    _c427 = _c284*_c329
    _c428 = _c425 + _c426 + _c427
    _c429 = _c282*_c56
    _c430 = _c282*_c58
    _c431 = _c292*_c61
    _c432 = _c282*k_r + _c292*_c54 + _c297*k_r + _c429 + _c430 + _c431
    _c433 = _c17*_c410 + _c287*_c54 + _c295*_c408 + _c422 + _c423 + _c424 + _c428 + _c432
    _c434 = _c22*c_tf
    _c435 = _c408*_c434
    _c436 = _c22*_c410
    _c437 = _c287*_c59
    _c438 = _c277*k_tr
    _c439 = _c335*k_tf
    _c440 = _c284*_c308
    _c441 = _c438 + _c439 + _c440
    _c442 = _c309*_c56
    _c443 = k_f*k_tr
    _c444 = _c309*_c58
    _c445 = _c289*_c59
    _c446 = _c213*_c443 + _c289*_c53 + _c317*k_f + _c442 + _c444 + _c445
    _c447 = _c15*_c410 + _c287*_c53 + _c305*_c408 + _c435 + _c436 + _c437 + _c441 + _c446
    _c448 = _c150*c_tr
    _c449 = _c149*c_tr
    _c450 = _c295*c_tr
    _c451 = _c297*k_f
    _c452 = k_tf*m_ur
    _c453 = _c149*_c54
    _c454 = _c166*_c90
    _c455 = k_f*m_ur
    _c456 = _c452*c_f
    _c457 = J_y*_c250
    _c458 = J_y*k_ic_sum
    _c459 = J_y*k_ic_diff
    _c460 = _c284*k_r
    _c461 = _c150*_c459 + _c166*_c458 + _c19*_c460 + _c21*_c460 + _c249*k_tf + _c251*_c403 + _c252*_c403 + _c253*_c403 + _c254*_c403 + _c277*_c56 + _c277*_c58 + _c277*k_r + _c284*_c344 + _c284*_c346 + _c398*_c56 + _c398*_c58 + _c398*k_f + _c457*k_tf
    _c462 = _c23*_c456 + _c24*_c456 + _c256*_c452 + _c258*_c452 + _c264*_c452 + _c266*_c452 + _c295*_c455 + _c365*_c391 + _c369*_c391 + _c395*_c89 + _c396*_c60 + _c396*_c61 + _c397*_c56 + _c397*_c58 + _c418*_c455 + _c421*_c455 + _c451 + _c453*m_ur + _c454*m_ur + _c461
    _c463 = _c106*_c448 + _c19*_c450 + _c21*_c450 + _c23*_c449 + _c24*_c449 + _c394*c_tr + _c462
    _c464 = _c317*k_r
    _c465 = k_tr*m_uf
    _c466 = _c329*m_uf
    _c467 = _c168*_c88
    _c468 = _c153*_c53
    _c469 = J_y*_c307
    _c470 = J_y*k_tr
    _c471 = J_y*_c308
    _c472 = J_y*_c329
    _c473 = _c152*_c459 + _c168*_c458 + _c19*_c469 + _c19*_c471 + _c19*_c472 + _c21*_c469 + _c21*_c471 + _c21*_c472 + _c249*k_tr + _c253*_c470 + _c254*_c470 + _c279*_c56 + _c279*_c58 + _c279*k_f + _c335*_c56 + _c335*_c58 + _c335*k_r + _c457*k_tr
    _c474 = _c15*_c466 + _c20*_c466 + _c22*_c466 + _c255*_c465 + _c257*_c465 + _c259*_c465 + _c261*_c465 + _c263*_c465 + _c265*_c465 + _c322*_c358 + _c322*_c360 + _c322*_c362 + _c322*_c366 + _c332*_c87 + _c333*_c57 + _c333*_c59 + _c464 + _c467*m_uf + _c468*m_uf + _c473
    _c475 = _c105*_c448 + _c153*_c415 + _c153*_c434 + _c331*c_tf + _c383*c_tr + _c384*c_tr + _c474
    _c476 = _c17*_c307
    _c477 = _c244*_c54
    _c478 = _c168*_c90
    _c479 = _c152*_c89
    _c480 = _c17*_c308
    _c481 = _c23*_c307
    _c482 = _c24*_c307
    _c483 = _c244*_c60
    _c484 = _c244*_c61
    _c485 = _c23*_c308
    _c486 = _c24*_c308
    _c487 = _c110*_c2
    _c488 = _c2*_c5
    _c489 = _c2*_c322
    _c490 = _c12*_c3
    _c491 = _c162*_c41
    _c492 = _c42*m_uf
    _c493 = _c3*_c4
    _c494 = _c308*m_uf
    _c495 = _c18*_c494
    _c496 = _c3*_c322
    _c497 = _c289*_c55
    _c498 = _c139*_c323
    _c499 = k_ic_diff*k_ic_sum
    _c500 = k_f*k_r
    _c501 = _c56*k_f
    _c502 = _c56*k_r
    _c503 = _c58*k_f
    _c504 = _c58*k_r
    _c505 = _c87*k_ic_sum
    _c506 = _c89*k_ic_sum
    _c507 = _c53*k_r
    _c508 = _c54*k_f
    _c509 = _c53*_c56
    _c510 = _c230*k_f
    _c511 = _c57*k_r
    _c512 = _c54*_c56
    _c513 = _c53*_c58
    _c514 = _c59*k_r
    _c515 = _c54*_c58
    _c516 = _c39*_c52
    _c517 = _c213*_c499 + _c213*_c500 + _c213*_c501 + _c213*_c502 + _c213*_c503 + _c213*_c504 + _c214*_c505 + _c214*_c506 + _c214*_c507 + _c214*_c508 + _c214*_c509 + _c214*_c511 + _c214*_c512 + _c214*_c513 + _c214*_c514 + _c214*_c515 + _c214*_c516 + _c228*_c499 + _c228*_c500 + _c228*_c501 + _c228*_c502 + _c228*_c503 + _c228*_c504 + _c230*_c506 + _c230*_c508 + _c230*_c512 + _c230*_c515 + _c235*_c499 + _c235*_c500 + _c235*_c501 + _c235*_c502 + _c235*_c503 + _c235*_c504 + _c237*_c505 + _c237*_c507 + _c237*_c509 + _c237*_c511 + _c237*_c513 + _c237*_c514 + _c374*_c96 + _c375*_c43 + _c375*_c51 + _c375*_c95 + _c376*_c55 + _c376*_c60 + _c376*_c61 + _c510*_c60 + _c510*_c61
    _c518 = _c145*_c323*_c42 + _c161*_c492 + _c164*_c41*m_uf + _c258*_c408 + _c258*_c465 + _c264*_c408 + _c264*_c465 + _c266*_c408 + _c266*_c465 + _c269*_c465 + _c286*_c365 + _c286*_c369 + _c286*_c371 + _c286*_c373 + _c289*_c52 + _c289*_c54 + _c289*_c60 + _c289*_c61 + _c3*_c498 + _c317*_c39 + _c322*_c365 + _c322*_c369 + _c322*_c371 + _c322*_c373 + _c322*_c377 + _c322*_c378 + _c325*_c492 + _c332*_c89 + _c43*_c496 + _c44*_c489 + _c465*_c487 + _c465*_c488 + _c465*_c490 + _c465*_c493 + _c476*m + _c476*m_uf + _c477*m + _c477*m_uf + _c478*m + _c478*m_uf + _c479*m + _c480*m + _c480*m_uf + _c481*m + _c481*m_uf + _c482*m + _c482*m_uf + _c483*m + _c483*m_uf + _c484*m + _c484*m_uf + _c485*m + _c485*m_uf + _c486*m + _c486*m_uf + _c489*_c96 + _c491*m_uf + _c495 + _c496*_c51 - _c497 + _c517
    _c519 = _c255*k_tf
    _c520 = _c305*k_r
    _c521 = k_tf*m
    _c522 = _c166*_c88
    _c523 = _c87*m
    _c524 = _c227*_c53
    _c525 = _c305*_c56
    _c526 = _c305*_c58
    _c527 = _c53*c_tf
    _c528 = _c527*m
    _c529 = k_r*m
    _c530 = _c227*_c57
    _c531 = _c227*_c59
    _c532 = _c2*_c391
    _c533 = _c157*_c41
    _c534 = _c42*m_ur
    _c535 = _c455*c_tf
    _c536 = _c18*_c535
    _c537 = _c3*_c391
    _c538 = _c292*_c55
    _c539 = _c121*_c3
    _c540 = _c129*_c41
    _c541 = _c150*_c523 + _c155*_c534 + _c156*_c534 + _c158*_c534 + _c19*_c528 + _c21*_c528 + _c257*_c452 + _c257*_c521 + _c259*_c452 + _c259*_c521 + _c261*_c452 + _c261*_c521 + _c263*_c452 + _c263*_c521 + _c265*_c452 + _c265*_c521 + _c269*_c452 + _c292*_c52 + _c292*_c53 + _c292*_c57 + _c292*_c59 + _c297*_c39 + _c362*_c391 + _c364*_c391 + _c366*_c391 + _c368*_c391 + _c377*_c391 + _c378*_c391 + _c387*_c539 + _c388*_c540 + _c395*_c87 + _c415*_c529 + _c43*_c537 + _c434*_c529 + _c44*_c532 + _c452*_c487 + _c452*_c488 + _c452*_c490 + _c452*_c493 + _c51*_c537 + _c519*m + _c519*m_ur + _c520*m + _c520*m_ur + _c522*m + _c522*m_ur + _c524*m + _c524*m_ur + _c525*m + _c525*m_ur + _c526*m + _c526*m_ur + _c530*m + _c530*m_ur + _c531*m + _c531*m_ur + _c532*_c96 + _c533*m_ur + _c536 - _c538
    _c542 = _c403*k_tr
    _c543 = _c542*c_r
    _c544 = _c460*k_tr
    _c545 = _c329*_c403
    _c546 = _c408*k_tf
    _c547 = _c23*_c546
    _c548 = _c409*_c60
    _c549 = _c410*_c60
    _c550 = _c307*_c403
    _c551 = _c284*_c443
    _c552 = _c308*_c403
    _c555 = _c2*_c414
    _c557 = _c3*k_tf
    _c559 = _c308*c_tf
    _c560 = _c18*_c559
    _c561 = _c3*_c414
    _c562 = _c18*_c546
    _c563 = _c409*_c55
    _c564 = _c410*_c55
    _c565 = c_tf*k_tr
    _c566 = c_tr*k_tf
    _c567 = _c54*c_tf
    _c568 = _c24*_c546
    _c569 = _c409*_c61
    _c570 = _c410*_c61
    _c571 = _c17*_c546 + _c408*_c567 + _c410*_c54 + _c568 + _c569 + _c570
    _c572 = _c20*_c546 + _c409*_c57 + _c410*_c57
    _c573 = _c22*_c546
    _c574 = _c409*_c59
    _c575 = _c410*_c59
    _c576 = _c15*_c546 + _c408*_c527 + _c410*_c53 + _c573 + _c574 + _c575
    _c577 = _c307*_c54
    _c578 = _c17*_c443
    _c579 = _c308*_c54
    _c580 = _c307*_c60
    _c581 = _c307*_c61
    _c582 = _c23*_c443
    _c583 = _c24*_c443
    _c584 = _c308*m
    _c585 = _c2*_c96
    _c586 = _c2*_c44
    _c587 = _c110*_c41
    _c588 = _c12*_c42
    _c589 = _c443*m_uf
    _c590 = _c18*_c589
    _c591 = _c4*_c42
    _c592 = _c3*_c51
    _c593 = _c3*_c43
    _c594 = _c41*_c96
    _c595 = _c322*_c42
    _c596 = _c494*_c55
    _c597 = _c139*_c41
    _c598 = J_y*_c338
    _c599 = _c334*k_ic_sum
    _c600 = _c458*k_ic_diff
    _c601 = J_y*_c443
    _c602 = _c19*_c601 + _c21*_c601 + _c340*_c470 + _c341*_c470 + _c345*_c470 + _c347*_c470 + _c348*_c470 + _c349*_c470 + _c469*_c56 + _c469*_c58 + _c471*_c56 + _c471*_c58 + _c471*k_r + _c472*_c56 + _c472*_c58 + _c598*k_tr + _c599*k_tr + _c600*c_tr
    _c603 = _c322*_c505 + _c322*_c509 + _c322*_c513 + _c350*_c465 + _c352*_c465 + _c354*_c465 + _c356*_c465 + _c358*_c465 + _c360*_c465 + _c362*_c465 + _c364*_c465 + _c366*_c465 + _c368*_c465 + _c370*_c465 + _c372*_c465 + _c466*_c53 + _c466*_c57 + _c466*_c59 + _c602
    _c604 = _c145*_c41*_c492 + _c286*_c506 + _c286*_c512 + _c286*_c515 + _c322*_c506 + _c322*_c512 + _c322*_c515 + _c322*_c516 + _c322*_c594 + _c324*_c597 + _c353*_c408 + _c353*_c465 + _c355*_c408 + _c355*_c465 + _c365*_c408 + _c365*_c465 + _c369*_c408 + _c369*_c465 + _c371*_c408 + _c371*_c465 + _c373*_c408 + _c373*_c465 + _c377*_c465 + _c378*_c465 + _c42*_c498 + _c43*_c595 + _c465*_c585 + _c465*_c586 + _c465*_c587 + _c465*_c588 + _c465*_c591 + _c465*_c592 + _c465*_c593 + _c494*_c60 + _c494*_c61 + _c51*_c595 + _c577*m + _c577*m_uf + _c578*m + _c578*m_uf + _c579*m + _c579*m_uf + _c580*m + _c580*m_uf + _c581*m + _c581*m_uf + _c582*m + _c582*m_uf + _c583*m + _c583*m_uf + _c584*_c60 + _c584*_c61 + _c590 + _c596 + _c603
    _c605 = _c507*c_tf
    _c606 = _c529*c_tf
    _c607 = _c452*k_f
    _c608 = _c18*_c607
    _c609 = _c391*_c42
    _c610 = _c535*_c55
    _c611 = _c121*_c42
    _c612 = _c121*_c41
    _c613 = _c284*_c500 + _c284*_c501 + _c284*_c503 + _c340*_c403 + _c341*_c403 + _c342*_c403 + _c343*_c403 + _c344*_c403 + _c345*_c403 + _c346*_c403 + _c347*_c403 + _c348*_c403 + _c349*_c403 + _c460*_c56 + _c460*_c58 + _c598*k_tf + _c599*k_tf + _c600*c_tf
    _c614 = _c23*_c607 + _c24*_c607 + _c351*_c452 + _c353*_c452 + _c355*_c452 + _c357*_c452 + _c365*_c452 + _c369*_c452 + _c371*_c452 + _c373*_c452 + _c391*_c506 + _c391*_c512 + _c391*_c515 + _c455*_c567 + _c456*_c60 + _c456*_c61 + _c535*_c60 + _c535*_c61 + _c613
    _c615 = _c350*_c452 + _c350*_c521 + _c352*_c452 + _c352*_c521 + _c354*_c452 + _c354*_c521 + _c356*_c452 + _c356*_c521 + _c358*_c452 + _c358*_c521 + _c360*_c452 + _c360*_c521 + _c362*_c452 + _c362*_c521 + _c364*_c452 + _c364*_c521 + _c366*_c452 + _c366*_c521 + _c368*_c452 + _c368*_c521 + _c370*_c452 + _c370*_c521 + _c372*_c452 + _c372*_c521 + _c377*_c452 + _c378*_c452 + _c387*_c611 + _c388*_c612 + _c391*_c505 + _c391*_c507 + _c391*_c509 + _c391*_c511 + _c391*_c513 + _c391*_c514 + _c391*_c516 + _c391*_c594 + _c43*_c609 + _c452*_c585 + _c452*_c586 + _c452*_c587 + _c452*_c588 + _c452*_c591 + _c452*_c592 + _c452*_c593 + _c51*_c609 + _c523*c_tf*k_ic_sum + _c528*_c56 + _c528*_c58 + _c534*_c540 + _c57*_c606 + _c59*_c606 + _c605*m + _c608 + _c610 + _c614
    _c616 = _c150*k_tr
    _c617 = _c149*k_tr
    _c618 = _c295*k_tr
    _c619 = _c19*c_tr
    _c620 = _c21*c_tr
    _c621 = _c106*_c616 + _c19*_c618 + _c21*_c618 + _c23*_c617 + _c24*_c617 + _c264*_c566 + _c266*_c566 + _c295*_c308 + _c308*_c418 + _c308*_c421 + _c318*k_tf + _c319*k_tf + _c320*k_tf + _c321*k_tf + _c394*k_tr + _c448*_c89 + _c449*_c60 + _c449*_c61 + _c450*_c56 + _c450*_c58 + _c453*c_tr + _c454*c_tr + _c567*_c619 + _c567*_c620
    _c622 = _c152*k_tf
    _c623 = _c153*k_tf
    _c624 = _c153*c_tf
    _c625 = _c105*_c622 + _c20*_c623 + _c22*_c623 + _c259*_c566 + _c261*_c566 + _c305*_c329 + _c329*_c415 + _c329*_c434 + _c331*k_tf + _c381*k_tr + _c382*k_tr + _c383*k_tr + _c384*k_tr + _c385*k_tr + _c386*k_tr + _c448*_c87 + _c468*c_tf + _c522*c_tr + _c525*c_tr + _c526*c_tr + _c527*_c619 + _c527*_c620 + _c57*_c624 + _c59*_c624
    _c626 = _c542*k_r
    _c627 = _c546*_c60
    _c628 = _c546*_c57
    _c629 = _c403*_c443
    _c630 = k_tf*k_tr
    _c632 = _c42*k_tf
    _c633 = _c443*c_tf
    _c634 = _c18*_c633
    _c635 = _c308*k_tf
    _c636 = _c18*_c635
    _c637 = _c414*_c42
    _c638 = _c55*_c559
    _c639 = _c546*_c55
    _c640 = _c546*_c61
    _c641 = _c54*_c546 + _c640
    _c642 = _c546*_c59
    _c643 = _c53*_c546 + _c642
    _c644 = _c443*_c54
    _c645 = _c443*m
    _c646 = _c42*_c51
    _c647 = _c55*_c589
    _c648 = _c42*_c43
    _c649 = _c470*_c500 + _c470*_c502 + _c470*_c504 + _c56*_c601 + _c58*_c601 + _c600*k_tr
    _c650 = _c465*_c505 + _c465*_c507 + _c465*_c509 + _c465*_c511 + _c465*_c513 + _c465*_c514 + _c649
    _c651 = _c408*_c506 + _c408*_c512 + _c408*_c515 + _c465*_c506 + _c465*_c512 + _c465*_c515 + _c465*_c516 + _c465*_c594 + _c465*_c646 + _c465*_c648 + _c492*_c597 + _c589*_c60 + _c589*_c61 + _c60*_c645 + _c61*_c645 + _c644*m + _c644*m_uf + _c647 + _c650
    _c652 = _c55*_c607
    _c653 = _c403*_c500 + _c403*_c501 + _c403*_c502 + _c403*_c503 + _c403*_c504 + _c600*k_tf
    _c654 = _c452*_c506 + _c452*_c508 + _c452*_c512 + _c452*_c515 + _c60*_c607 + _c607*_c61 + _c653
    _c655 = _c452*_c505 + _c452*_c507 + _c452*_c509 + _c452*_c511 + _c452*_c513 + _c452*_c514 + _c452*_c516 + _c452*_c594 + _c452*_c646 + _c452*_c648 + _c505*_c521 + _c507*_c521 + _c509*_c521 + _c511*_c521 + _c513*_c521 + _c514*_c521 + _c534*_c612 + _c652 + _c654
    _c656 = _c19*k_tr
    _c657 = _c21*k_tr
    _c658 = _c56*c_tr
    _c659 = _c58*c_tr
    _c660 = _c258*_c630 + _c264*_c630 + _c266*_c630 + _c295*_c443 + _c308*_c567 + _c365*_c566 + _c369*_c566 + _c371*_c566 + _c373*_c566 + _c414*_c506 + _c418*_c443 + _c421*_c443 + _c453*k_tr + _c454*k_tr + _c476*k_tf + _c477*k_tf + _c478*k_tf + _c479*k_tf + _c480*k_tf + _c481*k_tf + _c482*k_tf + _c483*k_tf + _c484*k_tf + _c485*k_tf + _c486*k_tf + _c559*_c60 + _c559*_c61 + _c56*_c618 + _c567*_c656 + _c567*_c657 + _c567*_c658 + _c567*_c659 + _c58*_c618 + _c60*_c617 + _c61*_c617 + _c616*_c89
    _c661 = _c329*k_tf
    _c662 = _c329*c_tf
    _c663 = _c15*_c661 + _c20*_c661 + _c22*_c661 + _c257*_c630 + _c259*_c630 + _c261*_c630 + _c263*_c630 + _c265*_c630 + _c329*_c527 + _c358*_c566 + _c360*_c566 + _c362*_c566 + _c364*_c565 + _c366*_c566 + _c368*_c565 + _c414*_c505 + _c467*k_tf + _c468*k_tf + _c519*k_tr + _c520*k_tr + _c522*k_tr + _c524*k_tr + _c525*k_tr + _c526*k_tr + _c527*_c656 + _c527*_c657 + _c527*_c658 + _c527*_c659 + _c530*k_tr + _c531*k_tr + _c57*_c623 + _c57*_c662 + _c59*_c623 + _c59*_c662 + _c616*_c87 + _c622*_c87
    _c664 = _c443*k_tf
    _c665 = _c18*_c664
    _c666 = _c55*_c633
    _c667 = _c55*_c635
    _c668 = _c56*k_tr
    _c669 = _c58*k_tr
    _c670 = _c353*_c630 + _c355*_c630 + _c365*_c630 + _c369*_c630 + _c371*_c630 + _c373*_c630 + _c443*_c567 + _c506*_c565 + _c506*_c566 + _c512*_c566 + _c515*_c566 + _c567*_c668 + _c567*_c669 + _c577*k_tf + _c578*k_tf + _c579*k_tf + _c580*k_tf + _c581*k_tf + _c582*k_tf + _c583*k_tf + _c60*_c633 + _c60*_c635 + _c61*_c633 + _c61*_c635
    _c671 = _c350*_c630 + _c352*_c630 + _c354*_c630 + _c356*_c630 + _c358*_c630 + _c360*_c630 + _c362*_c630 + _c364*_c630 + _c366*_c630 + _c368*_c630 + _c370*_c630 + _c372*_c630 + _c505*_c565 + _c505*_c566 + _c509*_c566 + _c511*_c565 + _c513*_c566 + _c514*_c565 + _c527*_c668 + _c527*_c669 + _c53*_c661 + _c57*_c661 + _c59*_c661 + _c605*k_tr
    _c672 = _c55*_c664
    _c673 = _c506*_c630 + _c512*_c630 + _c515*_c630 + _c60*_c664 + _c61*_c664 + _c644*k_tf
    _c674 = _c505*_c630 + _c507*_c630 + _c509*_c630 + _c511*_c630 + _c513*_c630 + _c514*_c630
    _c675 = _c150*_c228
    _c676 = _c272 + _c675
    _c677 = _c157*m_ur
    _c678 = J_y*_c448
    _c679 = _c278 + _c678
    _c680 = _c297*c_ic_sum
    _c681 = _c274*k_ic_sum
    _c682 = _c680 + _c681
    _c683 = _c26*_c537 + _c27*_c532 + _c28*_c537 + _c29*_c532 + _c3*_c532 + _c4*_c677 + _c400 + _c679 + _c682
    _c684 = _c2*_c3
    _c685 = _c110*_c452
    _c686 = _c156*_c96
    _c687 = _c2*_c29
    _c688 = _c27*_c452
    _c689 = _c3*_c452
    _c690 = _c29*_c41
    _c691 = _c150*_c470
    _c692 = _c152*_c403
    _c693 = _c458*c_tf
    _c694 = _c693*c_tr
    _c695 = _c297*k_ic_sum
    _c696 = _c691 + _c692 + _c694 + _c695
    _c697 = _c157*_c325 + _c26*_c561 + _c27*_c555 + _c28*_c561 + _c29*_c555 + _c3*_c555
    _c698 = _c2*_c688 + _c26*_c609 + _c26*_c689 + _c28*_c609 + _c28*_c689 + _c391*_c690 + _c4*_c685 + _c41*_c537 + _c42*_c532 + _c43*_c677 + _c441 + _c452*_c684 + _c452*_c687 + _c463 + _c532*_c64 + _c532*_c66 + (1/2)*_c536 + _c537*_c63 + _c537*_c65 + _c686*m_ur + _c696 + _c697
    _c699 = _c2*_c42
    _c700 = _c452*_c96
    _c701 = _c3*_c41
    _c702 = _c43*_c96
    _c703 = _c2*_c452
    _c704 = _c42*_c452
    _c705 = _c41*_c66
    _c706 = _c542*c_ic_sum
    _c707 = _c693*k_tr
    _c708 = _c458*k_tf
    _c709 = _c708*c_tr
    _c710 = _c706 + _c707 + _c709
    _c711 = _c550 + _c551 + _c552 + _c710
    _c712 = _c157*k_tr
    _c713 = _c325*k_tf
    _c714 = _c157*_c43
    _c715 = _c2*_c27
    _c716 = _c3*_c565
    _c717 = _c3*_c566
    _c718 = _c110*_c713 + _c26*_c637 + _c26*_c716 + _c26*_c717 + _c28*_c637 + _c28*_c716 + _c28*_c717 + _c4*_c712 + _c41*_c561 + _c414*_c690 + _c42*_c555 + _c555*_c64 + _c555*_c66 + (1/2)*_c560 + _c561*_c63 + _c561*_c65 + _c565*_c684 + _c565*_c687 + _c565*_c715 + _c566*_c684 + _c566*_c687 + _c566*_c715 + _c686*c_tr + _c714*c_tr
    _c719 = _c26*_c704 + _c28*_c704 + _c391*_c702 + _c391*_c705 + _c4*_c700 + _c41*_c609 + _c43*_c685 + _c452*_c690 + _c452*_c699 + _c452*_c701 + (1/2)*_c608 + _c609*_c63 + _c609*_c65 + (1/2)*_c610 + _c614 + _c621 + _c63*_c689 + _c64*_c703 + _c65*_c689 + _c66*_c703 + _c711 + _c718
    _c720 = _c41*_c42
    _c721 = _c708*k_tr
    _c722 = _c629 + _c721
    _c723 = _c110*_c630
    _c724 = _c162*_c43
    _c725 = _c27*_c630
    _c726 = _c2*_c565
    _c727 = _c2*_c566
    _c728 = _c3*_c630
    _c729 = _c28*_c42
    _c730 = _c26*_c42
    _c731 = _c2*_c725 + _c26*_c728 + _c28*_c728 + _c4*_c723 + _c41*_c637 + _c414*_c702 + _c414*_c705 + _c43*_c712 + _c565*_c690 + _c565*_c699 + _c565*_c701 + _c565*_c729 + _c565*_c730 + _c566*_c690 + _c566*_c699 + _c566*_c701 + _c566*_c729 + _c566*_c730 + _c63*_c637 + _c63*_c716 + _c63*_c717 + _c630*_c684 + _c630*_c687 + (1/2)*_c634 + (1/2)*_c636 + _c637*_c65 + (1/2)*_c638 + _c64*_c726 + _c64*_c727 + _c65*_c716 + _c65*_c717 + _c66*_c726 + _c66*_c727 + _c686*k_tr + _c713*_c96 + _c724*k_tf
    _c732 = _c43*_c700 + _c452*_c705 + _c452*_c720 + _c63*_c704 + _c65*_c704 + (1/2)*_c652 + _c654 + _c660 + _c722 + _c731
    _c733 = _c4*_c96
    _c734 = _c2*_c630
    _c735 = _c42*_c565
    _c736 = _c42*_c566
    _c737 = _c43*_c723 + _c565*_c702 + _c565*_c705 + _c565*_c720 + _c566*_c702 + _c566*_c705 + _c566*_c720 + _c63*_c728 + _c63*_c735 + _c63*_c736 + _c630*_c690 + _c630*_c699 + _c630*_c701 + _c630*_c729 + _c630*_c730 + _c630*_c733 + _c64*_c734 + _c65*_c728 + _c65*_c735 + _c65*_c736 + _c66*_c734 + (1/2)*_c665 + (1/2)*_c666 + (1/2)*_c667
    _c738 = _c670 + _c737
    _c739 = _c42*_c630
    _c740 = _c63*_c739 + _c630*_c702 + _c630*_c705 + _c630*_c720 + _c65*_c739 + (1/2)*_c672
    _c741 = _c673 + _c740
    _c742 = _c152*_c235
    _c743 = _c236 + _c742
    _c744 = _c325*m_uf
    _c745 = _c280 + _c678
    _c746 = _c317*c_ic_sum
    _c747 = _c240*k_ic_sum
    _c748 = _c746 + _c747
    _c749 = _c110*_c744 + _c26*_c496 + _c27*_c489 + _c28*_c496 + _c29*_c489 + _c3*_c489 + _c337 + _c745 + _c748
    _c750 = _c110*_c465
    _c751 = _c3*_c465
    _c752 = _c317*k_ic_sum
    _c753 = _c691 + _c692 + _c694 + _c752
    _c754 = _c26*_c595 + _c26*_c751 + _c28*_c595 + _c28*_c751 + _c322*_c690 + _c4*_c750 + _c41*_c496 + _c42*_c489 + _c428 + _c465*_c684 + _c465*_c687 + _c465*_c715 + _c475 + _c489*_c64 + _c489*_c66 + (1/2)*_c495 + _c496*_c63 + _c496*_c65 + _c697 + _c724*m_uf + _c744*_c96 + _c753
    _c755 = _c2*_c465
    _c756 = _c543 + _c544 + _c545 + _c710
    _c757 = _c322*_c702 + _c322*_c705 + _c41*_c595 + _c43*_c750 + _c465*_c690 + _c465*_c699 + _c465*_c701 + _c465*_c729 + _c465*_c730 + _c465*_c733 + (1/2)*_c590 + _c595*_c63 + _c595*_c65 + (1/2)*_c596 + _c603 + _c625 + _c63*_c751 + _c64*_c755 + _c65*_c751 + _c66*_c755 + _c718 + _c756
    _c758 = _c42*_c465
    _c759 = _c626 + _c721
    _c760 = _c465*_c702 + _c465*_c705 + _c465*_c720 + _c63*_c758 + (1/2)*_c647 + _c65*_c758 + _c650 + _c663 + _c731 + _c759
    _c761 = _c671 + _c737
    _c762 = _c674 + _c740
    _c763 = _c2*_c231
    _c764 = _c231*_c28
    _c765 = _c231*_c26 - _c231*_c27 + _c231*_c29 + _c763 + _c764
    _c766 = _c2*_c227
    _c767 = _c149*_c3
    _c768 = _c2*_c287
    _c769 = _c2*_c292
    _c770 = _c166*_c4
    _c771 = _c166*m_ur
    _c772 = _c231*_c41
    _c773 = _c2*c_tf
    _c774 = _c773*m
    _c775 = _c227*_c28
    _c776 = _c28*_c292
    _c777 = _c227*_c26
    _c778 = _c227*m_ur
    _c779 = _c231*_c65
    _c780 = _c27*_c287
    _c781 = _c28*_c287
    _c782 = _c287*_c29 + _c781
    _c783 = _c19*_c532 + _c19*_c537 + _c19*_c774 + _c21*_c532 + _c21*_c774 + _c231*_c63 - _c231*_c64 + _c231*_c66 + _c26*_c287 + _c26*_c292 - _c27*_c292 + _c27*_c396 + _c27*_c778 + _c29*_c292 + _c29*_c396 + _c5*_c771 + _c766*m + _c766*m_ur + _c767*m_ur + _c768 + _c769 + _c770*m + _c770*m_ur + _c772 + _c775*m + _c775*m_ur + _c776 + _c777*m + _c777*m_ur + _c779 - _c780 + _c782
    _c784 = _c2*c_r
    _c785 = _c2*k_r
    _c786 = _c408*_c773
    _c787 = _c149*_c42
    _c788 = _c2*_c410
    _c789 = _c4*c_ic_diff
    _c790 = _c452*c_ic_diff
    _c791 = _c166*_c43
    _c792 = _c156*k_ic_diff
    _c793 = _c159*k_ic_diff
    _c794 = _c227*_c41
    _c795 = _c3*c_tf
    _c796 = _c287*_c41
    _c797 = _c292*_c41
    _c798 = _c19*_c2
    _c799 = _c2*_c21
    _c800 = _c28*c_r
    _c801 = _c19*_c3
    _c802 = _c41*c_tf
    _c803 = _c802*m
    _c804 = _c19*_c41
    _c805 = _c391*k_r
    _c806 = _c26*c_r
    _c807 = c_tf*m
    _c808 = _c26*k_f
    _c809 = _c227*m
    _c810 = _c292*_c65
    _c811 = _c27*_c409
    _c812 = _c27*_c410
    _c813 = _c287*_c64
    _c814 = _c28*_c409
    _c815 = _c28*_c410
    _c816 = _c287*_c65
    _c817 = _c153*_c773 + _c163*_c166 + _c166*_c325 + _c19*_c555 + _c19*_c561 + _c21*_c555 + _c26*_c624 + _c27*_c449 + _c27*_c624 + _c28*_c624 + _c287*_c66 + _c29*_c409 + _c29*_c410 + _c29*_c449 + _c767*c_tr + _c814 + _c815 + _c816
    _c818 = _c19*_c609 + _c19*_c803 + _c26*_c409 + _c26*_c410 + _c26*_c535 + _c26*_c606 + _c26*_c805 + _c27*_c456 + _c27*_c535 + _c27*_c805 + _c28*_c606 + _c28*_c805 + _c287*_c63 + _c29*_c456 + _c29*_c535 + _c292*_c63 - _c292*_c64 + _c292*_c66 + _c3*_c456 + _c391*_c785 + _c391*_c804 + _c396*_c64 + _c396*_c66 + _c43*_c771 + _c44*_c771 + _c452*_c784 + _c452*_c789 + _c452*_c798 + _c452*_c799 + _c452*_c800 + _c452*_c801 + _c452*_c806 + _c455*_c795 + _c5*_c790 + _c521*_c784 + _c521*_c789 + _c521*_c798 + _c521*_c799 + _c521*_c800 + _c521*_c806 + _c529*_c773 + _c532*_c56 + _c532*_c58 + _c537*_c56 + _c537*_c58 + _c56*_c774 + _c58*_c774 + _c63*_c778 + _c63*_c809 + _c65*_c778 + _c65*_c809 + _c688*c_r + _c786 + _c787*m_ur + _c788 + _c791*m + _c792*m + _c792*m_ur + _c793*m_ur + _c794*m + _c794*m_ur + _c796 + _c797 + _c807*_c808 + _c810 - _c811 - _c812 - _c813 + _c817
    _c819 = _c2*_c546
    _c820 = _c43*_c521
    _c821 = _c4*k_ic_diff
    _c822 = _c452*k_ic_diff
    _c823 = _c41*c_r
    _c824 = _c43*k_ic_diff
    _c825 = _c44*k_ic_diff
    _c826 = _c41*k_r
    _c827 = _c408*_c802
    _c828 = _c42*c_tf
    _c829 = _c41*_c410
    _c830 = _c2*_c56
    _c831 = _c2*_c58
    _c832 = _c28*k_r
    _c833 = _c19*_c42
    _c834 = _c26*k_r
    _c835 = _c65*c_r
    _c836 = _c63*c_r
    _c837 = _c41*_c56
    _c838 = _c63*k_f
    _c839 = _c27*_c546
    _c840 = _c409*_c64
    _c841 = _c410*_c64
    _c842 = _c166*k_tr
    _c843 = _c168*k_tf
    _c844 = _c244*k_tf
    _c845 = _c28*_c546
    _c846 = _c227*k_tr
    _c847 = _c409*_c65
    _c848 = _c410*_c65
    _c849 = _c153*_c802 + _c166*_c44*c_tr + _c19*_c637 + _c2*_c623 + _c244*_c557 + _c26*_c559 + _c26*_c623 + _c26*_c662 + _c27*_c559 + _c27*_c617 + _c27*_c623 + _c27*_c662 + _c27*_c844 + _c27*_c846 + _c28*_c623 + _c28*_c662 + _c29*_c546 + _c29*_c559 + _c29*_c617 + _c29*_c844 + _c308*_c795 + _c329*_c773 + _c4*_c843 + _c409*_c66 + _c410*_c66 + _c414*_c804 + _c449*_c64 + _c449*_c66 + _c5*_c842 + _c5*_c843 + _c555*_c56 + _c555*_c58 + _c56*_c561 + _c561*_c58 + _c565*_c798 + _c565*_c799 + _c565*_c801 + _c566*_c798 + _c566*_c799 + _c566*_c801 + _c624*_c63 + _c624*_c65 + _c766*k_tr + _c767*k_tr + _c770*k_tr + _c775*k_tr + _c777*k_tr + _c787*c_tr + _c791*c_tr + _c792*c_tr + _c793*c_tr + _c845 + _c847 + _c848
    _c850 = _c26*_c546 + _c26*_c607 + _c27*_c607 + _c29*_c607 + _c3*_c607 + _c391*_c824 + _c391*_c825 + _c391*_c826 + _c391*_c837 + _c409*_c63 + _c410*_c63 + _c42*_c456 + _c43*_c790 + _c44*_c790 + _c452*_c785 + _c452*_c804 + _c452*_c821 + _c452*_c823 + _c452*_c830 + _c452*_c831 + _c452*_c832 + _c452*_c833 + _c452*_c834 + _c452*_c835 + _c452*_c836 + _c455*_c828 + _c456*_c64 + _c456*_c66 + _c5*_c822 + _c521*_c785 + _c521*_c804 + _c521*_c808 + _c521*_c821 + _c521*_c823 + _c521*_c830 + _c521*_c831 + _c521*_c832 + _c521*_c834 + _c521*_c835 + _c521*_c836 + _c529*_c802 + _c535*_c63 + _c535*_c64 + _c535*_c66 + _c56*_c609 + _c56*_c689 + _c56*_c803 + _c58*_c689 + _c606*_c63 + _c606*_c65 + _c63*_c805 + _c64*_c805 + _c65*_c805 + _c688*k_r + _c807*_c824 + _c807*_c838 + _c819 + _c820*c_ic_diff + _c827 + _c829 - _c839 - _c840 - _c841 + _c849
    _c851 = _c41*_c546
    _c852 = _c65*k_r
    _c853 = _c42*_c56
    _c854 = _c63*k_r
    _c855 = _c64*k_r
    _c856 = _c546*_c64
    _c857 = _c630*c_ic_diff
    _c858 = k_ic_diff*k_tf
    _c859 = _c307*k_tf
    _c860 = _c565*k_r
    _c861 = _c546*_c65
    _c862 = _c163*_c858 + _c2*_c661 + _c244*_c632 + _c26*_c633 + _c26*_c635 + _c26*_c661 + _c27*_c633 + _c27*_c635 + _c27*_c661 + _c27*_c859 + _c27*_c860 + _c28*_c661 + _c29*_c633 + _c29*_c635 + _c29*_c859 + _c307*_c557 + _c308*_c557 + _c308*_c828 + _c325*_c858 + _c329*_c802 + _c41*_c623 + _c414*_c824 + _c414*_c825 + _c414*_c837 + _c43*_c843 + _c44*_c842 + _c44*_c843 + _c443*_c795 + _c5*_c857 + _c546*_c66 + _c559*_c63 + _c559*_c64 + _c559*_c66 + _c56*_c637 + _c56*_c716 + _c56*_c717 + _c565*_c785 + _c565*_c804 + _c565*_c830 + _c565*_c831 + _c565*_c832 + _c565*_c833 + _c565*_c834 + _c566*_c804 + _c566*_c830 + _c566*_c831 + _c566*_c833 + _c58*_c716 + _c58*_c717 + _c617*_c64 + _c617*_c66 + _c623*_c63 + _c623*_c65 + _c63*_c662 + _c63*_c846 + _c630*_c784 + _c630*_c789 + _c630*_c798 + _c630*_c799 + _c630*_c800 + _c630*_c801 + _c630*_c806 + _c64*_c662 + _c64*_c844 + _c65*_c662 + _c65*_c846 + _c66*_c844 + _c725*c_r + _c787*k_tr + _c791*k_tr + _c792*k_tr + _c793*k_tr + _c794*k_tr + _c861
    _c863 = _c42*_c607 + _c43*_c822 + _c44*_c822 + _c452*_c826 + _c452*_c837 + _c452*_c852 + _c452*_c853 + _c452*_c854 + _c452*_c855 + _c521*_c826 + _c521*_c837 + _c521*_c838 + _c521*_c852 + _c521*_c854 + _c546*_c63 + _c607*_c63 + _c607*_c64 + _c607*_c66 + _c820*k_ic_diff + _c851 - _c856 + _c862
    _c864 = _c5*k_ic_diff
    _c865 = _c26*_c664 + _c27*_c664 + _c29*_c664 + _c307*_c632 + _c308*_c632 + _c41*_c661 + _c43*_c857 + _c44*_c857 + _c443*_c557 + _c443*_c828 + _c56*_c728 + _c565*_c824 + _c565*_c825 + _c565*_c826 + _c565*_c837 + _c565*_c853 + _c566*_c824 + _c566*_c825 + _c566*_c837 + _c566*_c853 + _c58*_c728 + _c63*_c633 + _c63*_c635 + _c63*_c661 + _c63*_c860 + _c630*_c785 + _c630*_c804 + _c630*_c821 + _c630*_c823 + _c630*_c830 + _c630*_c831 + _c630*_c832 + _c630*_c833 + _c630*_c834 + _c630*_c835 + _c630*_c836 + _c630*_c864 + _c633*_c64 + _c633*_c66 + _c635*_c64 + _c635*_c66 + _c64*_c661 + _c64*_c859 + _c64*_c860 + _c65*_c661 + _c65*_c860 + _c66*_c859 + _c725*k_r
    _c866 = _c443*_c632 + _c63*_c664 + _c630*_c824 + _c630*_c825 + _c630*_c826 + _c630*_c837 + _c630*_c852 + _c630*_c853 + _c630*_c854 + _c630*_c855 + _c64*_c664 + _c66*_c664
    _c867 = _c238*_c3
    _c868 = _c238*_c28
    _c869 = -_c238*_c27 - _c238*_c29 - _c867 - _c868 + (1/2)*a*c_ic_sum*c_tr*m*m_uf
    _c870 = _c244*_c3
    _c871 = _c168*m_uf
    _c872 = _c168*m
    _c873 = _c287*_c3
    _c874 = _c289*_c3
    _c875 = _c238*_c42
    _c876 = _c244*_c29
    _c877 = _c244*_c27
    _c878 = _c28*_c289
    _c879 = _c27*m
    _c880 = _c238*_c65
    _c881 = -_c153*_c879 - _c19*_c489 - _c19*_c496 - _c2*_c333 - _c21*_c489 - _c238*_c64 - _c238*_c66 - _c26*_c333 - _c27*_c289 - _c27*_c333 - _c28*_c333 - _c286*_c801 - _c289*_c29 - _c4*_c871 - _c5*_c871 - _c5*_c872 - _c780 - _c782 - _c870*m - _c870*m_uf - _c873 - _c874 - _c875 - _c876*m - _c876*m_uf - _c877*m - _c877*m_uf - _c878 - _c880 + (1/2)*a*c_ic_sum*c_tf*c_tr*m + (1/2)*a*c_ic_sum*k_tr*m*m_uf + (1/2)*a*c_tr*k_ic_sum*m*m_uf
    _c882 = _c3*_c307
    _c883 = _c244*_c42
    _c884 = _c5*c_ic_diff
    _c885 = k_ic_diff*m_uf
    _c886 = _c408*_c795
    _c887 = _c3*_c308
    _c888 = _c3*_c410
    _c889 = _c287*_c42
    _c890 = _c289*_c42
    _c891 = _c29*_c307
    _c892 = _c307*m_uf
    _c893 = _c244*_c66
    _c894 = _c244*_c64
    _c895 = _c27*c_r
    _c896 = _c286*_c3
    _c897 = _c289*_c65
    _c898 = -_c163*_c885 - _c163*k_ic_diff*m - _c19*_c595 - _c2*_c466 - _c26*_c466 - _c26*_c494 - _c27*_c466 - _c27*_c494 - _c27*_c584 - _c27*_c892 - _c28*_c466 - _c286*_c833 - _c289*_c64 - _c289*_c66 - _c29*_c494 - _c29*_c584 - _c307*_c879 - _c322*_c804 - _c325*_c885 - _c329*_c879 - _c333*_c41 - _c333*_c63 - _c333*_c65 - _c408*_c801 - _c408*_c884 - _c408*_c895 - _c43*_c871 - _c44*_c871 - _c44*_c872 - _c465*_c784 - _c465*_c789 - _c465*_c798 - _c465*_c799 - _c465*_c800 - _c465*_c801 - _c465*_c806 - _c465*_c884 - _c465*_c895 - _c489*_c56 - _c489*_c58 - _c496*_c56 - _c496*_c58 - _c56*_c896 - _c58*_c896 - _c811 - _c812 - _c813 - _c817 - _c882*m - _c882*m_uf - _c883*m - _c883*m_uf - _c886 - _c887*m - _c887*m_uf - _c888 - _c889 - _c890 - _c891*m - _c891*m_uf - _c893*m - _c893*m_uf - _c894*m - _c894*m_uf - _c897 + (1/2)*a*c_ic_sum*c_tf*k_tr*m + (1/2)*a*c_ic_sum*c_tr*k_tf*m + (1/2)*a*c_tf*c_tr*k_ic_sum*m + (1/2)*a*k_ic_sum*k_tr*m*m_uf
    _c899 = _c307*_c42
    _c900 = _c465*c_ic_diff
    _c901 = _c3*_c443
    _c902 = _c3*_c546
    _c903 = _c408*_c828
    _c904 = _c308*_c42
    _c905 = _c410*_c42
    _c906 = _c307*m
    _c907 = _c27*k_r
    _c908 = _c3*_c56
    _c909 = _c3*_c58
    _c910 = -_c26*_c589 - _c27*_c589 - _c27*_c645 - _c286*_c825 - _c286*_c853 - _c29*_c589 - _c29*_c645 - _c322*_c824 - _c322*_c825 - _c322*_c837 - _c329*_c64*m - _c408*_c44*c_ic_diff - _c408*_c833 - _c408*_c864 - _c408*_c907 - _c408*_c908 - _c408*_c909 - _c41*_c466 - _c43*_c900 - _c44*_c900 - _c465*_c785 - _c465*_c804 - _c465*_c821 - _c465*_c823 - _c465*_c830 - _c465*_c831 - _c465*_c832 - _c465*_c833 - _c465*_c834 - _c465*_c835 - _c465*_c836 - _c465*_c864 - _c465*_c907 - _c465*_c908 - _c465*_c909 - _c466*_c63 - _c466*_c64 - _c466*_c65 - _c494*_c63 - _c494*_c64 - _c494*_c66 - _c56*_c595 - _c584*_c64 - _c584*_c66 - _c64*_c892 - _c64*_c906 - _c66*_c892 - _c66*_c906 - _c839 - _c840 - _c841 - _c849 - _c899*m - _c899*m_uf - _c901*m - _c901*m_uf - _c902 - _c903 - _c904*m - _c904*m_uf - _c905 + (1/2)*a*c_ic_sum*k_tf*k_tr*m + (1/2)*a*c_tf*k_ic_sum*k_tr*m + (1/2)*a*c_tr*k_ic_sum*k_tf*m
    _c911 = _c42*_c443
    _c912 = _c42*_c546
    _c913 = -_c408*_c825 - _c408*_c853 - _c408*_c855 - _c465*_c824 - _c465*_c825 - _c465*_c826 - _c465*_c837 - _c465*_c852 - _c465*_c853 - _c465*_c854 - _c465*_c855 - _c589*_c63 - _c589*_c64 - _c589*_c66 - _c64*_c645 - _c645*_c66 - _c856 - _c862 - _c911*m - _c911*m_uf - _c912 + (1/2)*a*k_ic_sum*k_tf*k_tr*m
    _c914 = -_c865
    _c915 = -_c866
    _c916 = (1/2)*_c275
    _c917 = _c273 + _c764*b
    _c918 = (1/2)*_c389
    _c919 = (1/2)*_c390
    _c920 = _c294 + _c776*b + _c779*b
    _c921 = _c781*b
    _c922 = (1/2)*_c288
    _c923 = _c281 + _c283 + _c921 - _c922
    _c924 = (1/2)*_c538
    _c925 = _c420 + _c810*b
    _c926 = (1/2)*_c411
    _c927 = (1/2)*_c412
    _c928 = (1/2)*_c413
    _c929 = _c814*b + _c815*b + _c816*b
    _c930 = _c402 - _c926 - _c927 - _c928 + _c929
    _c931 = _c845*b + _c847*b + _c848*b
    _c932 = _c547 + _c548 + _c549 + _c931
    _c933 = (1/2)*_c562
    _c934 = (1/2)*_c563
    _c935 = (1/2)*_c564
    _c936 = -_c933 - _c934 - _c935
    _c937 = (1/2)*_c639
    _c938 = -_c937
    _c939 = _c861*b
    _c940 = _c627 + _c939
    _c941 = (1/2)*_c241
    _c942 = _c243 - _c245
    _c943 = _c239 + _c868*b
    _c944 = (1/2)*_c326
    _c945 = (1/2)*_c327
    _c946 = -_c310 - _c311 + _c314
    _c947 = -_c678 + _c921 + _c922
    _c948 = _c291 + _c878*b + _c880*b
    _c949 = (1/2)*_c497
    _c950 = _c442 - _c444
    _c951 = -_c691 - _c692 - _c694 + _c926 + _c927 + _c928 + _c929
    _c952 = _c417 + _c897*b
    _c953 = _c572 + _c931
    _c954 = -_c706 - _c707 - _c709 + _c933 + _c934 + _c935
    _c955 = -_c721 + _c937
    _c956 = _c628 + _c939
    _c957 = _c226 - _c229
    _c958 = -_c298 - _c299 + _c302
    _c959 = _c429 - _c430
    _c960 = -_c215
    _c961 = _c325*m
    _c962 = _c110*_c408
    _c963 = _c2*_c286
    _c964 = _c3*_c408
    _c965 = (1/2)*_c18
    _c966 = _c2*_c408
    _c967 = _c286*_c42
    _c968 = (1/2)*_c55
    _c969 = _c408*_c42
    _c970 = _c795*m
    _c971 = _c3*_c521
    _c972 = _c965*k_f
    _c973 = _c2*_c521
    _c974 = _c42*_c807
    _c975 = _c968*k_f
    _c976 = _c42*_c521
    _num = numpy.zeros((144,) + shape)
    _num[2] = _c676
    _num[3] = _c683
    _num[4] = _c698
    _num[5] = _c719
    _num[6] = _c732
    _num[7] = _c738
    _num[8] = _c741
    _num[11] = _c743
    _num[12] = _c749
    _num[13] = _c754
    _num[14] = _c757
    _num[15] = _c760
    _num[16] = _c761
    _num[17] = _c762
    _num[20] = _c765
    _num[21] = _c783
    _num[22] = _c818
    _num[23] = _c850
    _num[24] = _c863
    _num[25] = _c865
    _num[26] = _c866
    _num[29] = _c869
    _num[30] = _c881
    _num[31] = _c898
    _num[32] = _c910
    _num[33] = _c913
    _num[34] = _c914
    _num[35] = _c915
    numpy.negative(_c217, out=_num[37:38])
    numpy.add(-_c234 - _c675 + _c916, -_c917, out=_num[38:39])
    numpy.add(-_c304 - _c682 - _c745 + _c918 + _c919 - _c920, -_c923, out=_num[39:40])
    numpy.add(-_c433 - _c696 + _c924 - _c925, -_c930, out=_num[40:41])
    numpy.add(-_c571 - _c756 - _c932, -_c936, out=_num[41:42])
    numpy.add(-_c641 - _c759 - _c938, -_c940, out=_num[42:43])
    numpy.add(_c236 + _c246 + _c742 - _c941 - _c942 - _c943, -_c867*a, out=_num[47:48])
    numpy.add(_c280 + _c306 + _c312 + _c313 + _c328 + _c330 + _c746 + _c747 - _c873*a - _c874*a - _c944 - _c945 - _c946 - _c947 - _c948, -_c875*a, out=_num[48:49])
    numpy.add(_c425 + _c426 + _c427 + _c435 + _c436 + _c437 + _c445 + _c464 + _c752 - _c886*a - _c888*a - _c889*a - _c949 - _c950 - _c951 - _c952, -_c890*a, out=_num[49:50])
    numpy.add(_c543 + _c544 + _c545 + _c573 + _c574 + _c575 - _c902*a - _c903*a - _c953 - _c954, -_c905*a, out=_num[50:51])
    numpy.add(_c626 + _c642 - _c955 - _c956, -_c912*a, out=_num[51:52])
    numpy.add(_c232 + _c272 + _c675 - _c916 - _c917 - _c957, -_c763*b, out=_num[56:57])
    numpy.add(_c278 + _c296 + _c300 + _c301 + _c392 + _c393 + _c680 + _c681 - _c768*b - _c769*b - _c918 - _c919 - _c920 - _c947 - _c958, -_c772*b, out=_num[57:58])
    numpy.add(_c422 + _c423 + _c424 + _c431 + _c438 + _c439 + _c440 + _c451 + _c695 - _c786*b - _c788*b - _c796*b - _c924 - _c925 - _c951 - _c959, -_c797*b, out=_num[58:59])
    numpy.add(_c550 + _c551 + _c552 + _c568 + _c569 + _c570 - _c819*b - _c827*b - _c932 - _c954, -_c829*b, out=_num[59:60])
    numpy.add(_c629 + _c640 - _c940 - _c955, -_c851*b, out=_num[60:61])
    numpy.negative(_c219, out=_num[64:65])
    numpy.add(-_c225 - _c247 - _c742 + _c941, -_c943, out=_num[65:66])
    numpy.add(-_c316 - _c679 - _c748 - _c923 + _c944 + _c945, -_c948, out=_num[66:67])
    numpy.add(-_c447 - _c753 - _c930 + _c949, -_c952, out=_num[67:68])
    numpy.add(-_c576 - _c711 - _c936, -_c953, out=_num[68:69])
    numpy.add(-_c643 - _c722 - _c938, -_c956, out=_num[69:70])
    _num[72] = _c960
    numpy.negative(_c223, out=_num[73:74])
    numpy.negative(_c271, out=_num[74:75])
    numpy.add(-_c290 - _c315, -_c380, out=_num[75:76])
    numpy.add(-_c416 - _c446 - _c474, -_c518, out=_num[76:77])
    numpy.negative(_c604, out=_num[77:78])
    numpy.negative(_c651, out=_num[78:79])
    _num[83] = _c942
    numpy.add(-_c110*_c961 - _c26*_c896 - _c28*_c896 - _c286*_c684 - _c286*_c687 + _c336 + _c946, -_c286*_c715, out=_num[84:85])
    numpy.add(-_c26*_c964 - _c28*_c964 - _c286*_c690 - _c286*_c699 - _c286*_c701 - _c286*_c729 - _c286*_c730 - _c4*_c962 - _c408*_c684 - _c408*_c687 - _c408*_c715 + _c473 - _c584*_c965 - _c63*_c896 - _c64*_c963 - _c65*_c896 - _c66*_c963 - _c724*m + _c950, -_c96*_c961, out=_num[85:86])
    numpy.add(-_c286*_c702 - _c286*_c705 - _c286*_c720 - _c408*_c690 - _c408*_c699 - _c408*_c701 - _c408*_c729 - _c408*_c730 - _c408*_c733 - _c43*_c962 - _c584*_c968 + _c602 - _c63*_c964 - _c63*_c967 - _c64*_c966 - _c645*_c965 - _c65*_c964 - _c65*_c967, -_c66*_c966, out=_num[86:87])
    numpy.add(-_c408*_c702 - _c408*_c705 - _c408*_c720 - _c63*_c969 - _c645*_c968 + _c649, -_c65*_c969, out=_num[87:88])
    _num[92] = _c957
    numpy.add(-_c26*_c970 - _c27*_c774 - _c28*_c970 - _c29*_c774 - _c3*_c774 + _c399 + _c958, -_c157*_c4*m, out=_num[93:94])
    numpy.add(-_c26*_c971 - _c28*_c971 - _c29*_c803 - _c41*_c970 - _c42*_c774 + _c461 - _c521*_c684 - _c521*_c687 - _c521*_c715 - _c63*_c970 - _c64*_c774 - _c65*_c970 - _c66*_c774 - _c686*m - _c714*m - _c729*_c807 - _c730*_c807 - _c807*_c972 + _c959, -_c110*_c4*_c521, out=_num[94:95])
    numpy.add(-_c110*_c820 - _c42*_c803 - _c521*_c690 - _c521*_c699 - _c521*_c701 - _c521*_c729 - _c521*_c730 - _c521*_c733 - _c521*_c972 + _c613 - _c63*_c971 - _c63*_c974 - _c64*_c973 - _c65*_c971 - _c65*_c974 - _c66*_c803 - _c66*_c973 - _c702*_c807, -_c807*_c975, out=_num[95:96])
    numpy.add(-_c521*_c705 - _c521*_c720 - _c521*_c975 - _c63*_c976 - _c65*_c976 + _c653, -_c820*_c96, out=_num[96:97])
    _num[99] = _c960
    numpy.add(-_c217, -_c222, out=_num[100:101])
    numpy.add(-_c233 - _c270, -_c276, out=_num[101:102])
    numpy.add(-_c293 - _c303 - _c379, -_c401, out=_num[102:103])
    numpy.add(-_c419 - _c432 - _c462 - _c517, -_c541, out=_num[103:104])
    numpy.negative(_c615, out=_num[104:105])
    numpy.negative(_c655, out=_num[105:106])
    _num[108] = _c676
    _num[109] = _c683
    _num[110] = _c698
    _num[111] = _c719
    _num[112] = _c732
    _num[113] = _c738
    _num[114] = _c741
    _num[117] = _c743
    _num[118] = _c749
    _num[119] = _c754
    _num[120] = _c757
    _num[121] = _c760
    _num[122] = _c761
    _num[123] = _c762
    _num[126] = _c765
    _num[127] = _c783
    _num[128] = _c818
    _num[129] = _c850
    _num[130] = _c863
    _num[131] = _c865
    _num[132] = _c866
    _num[135] = _c869
    _num[136] = _c881
    _num[137] = _c898
    _num[138] = _c910
    _num[139] = _c913
    _num[140] = _c914
    _num[141] = _c915
    _num = numpy.moveaxis(_num.reshape((8, 2, 9) + shape), (0, 1, 2), (-3, -2, -1))
    return _num


def impedance_matrices(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Matrices of Z(s) = M s^2 + C s + K of the coordinates and internal states [q; w]: M = diag(M, 0), C = [[C, 0], [-Gv, E]], K = [[K, Kw], [-Gq, -Gw]].

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _c0 = 2*c_ic_sum
    _c2 = a*c_f
    _c3 = b*c_r
    _c4 = a*c_ic_sum
    _c5 = b*c_ic_sum
    _c6 = _c4 - _c5
    _c7 = _c2 - _c3 + _c6
    _c8 = c_f + c_ic_sum
    _c9 = -_c8
    _c10 = c_ic_sum + c_r
    _c11 = -_c10
    _c12 = a*c_ic_diff
    _c13 = _c12*b
    _c14 = a**2
    _c15 = _c14*c_f
    _c16 = b**2
    _c17 = _c16*c_r
    _c18 = _c4*b
    _c19 = (1/2)*c_ic_diff
    _c20 = _c14*_c19
    _c21 = (1/2)*c_ic_sum
    _c22 = _c14*_c21
    _c23 = _c16*_c19
    _c24 = _c16*_c21
    _c26 = (1/2)*_c4
    _c27 = (1/2)*_c5
    _c28 = _c19*a
    _c29 = _c19*b
    _c30 = _c28 + _c29
    _c31 = _c2 + _c26 - _c27 + _c30
    _c32 = -_c31
    _c33 = -_c26 + _c27 + _c3 + _c30
    _c34 = _c19 + _c21
    _c36 = _c19 - _c21
    _c37 = -_c36
    _c39 = 2*k_ic_sum
    _c41 = a*k_f
    _c42 = b*k_r
    _c43 = a*k_ic_sum
    _c44 = b*k_ic_sum
    _c45 = _c43 - _c44
    _c46 = _c41 - _c42 + _c45
    _c47 = k_f + k_ic_sum
    _c48 = -_c47
    _c49 = k_ic_sum + k_r
    _c50 = -_c49
    _c51 = a*k_ic_diff
    _c52 = _c51*b
    _c53 = _c14*k_f
    _c54 = _c16*k_r
    _c55 = _c43*b
    _c56 = (1/2)*k_ic_diff
    _c57 = _c14*_c56
    _c58 = (1/2)*k_ic_sum
    _c59 = _c14*_c58
    _c60 = _c16*_c56
    _c61 = _c16*_c58
    _c63 = (1/2)*_c43
    _c64 = (1/2)*_c44
    _c65 = _c56*a
    _c66 = _c56*b
    _c67 = _c65 + _c66
    _c68 = _c41 + _c63 - _c64 + _c67
    _c69 = -_c68
    _c70 = _c42 - _c63 + _c64 + _c67
    _c71 = _c56 + _c58
    _c73 = _c56 - _c58
    _c74 = -_c73
    _M = numpy.zeros((16,) + shape)
    _M[0] = m
    _M[5] = J_y
    _M[10] = m_uf
    _M[15] = m_ur
    _M = numpy.moveaxis(_M.reshape((4, 4) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((16,) + shape)
    numpy.add(_c0 + c_f, c_r, out=_C[0:1])
    _C[1] = _c7
    _C[2] = _c9
    _C[3] = _c11
    _C[4] = _c7
    numpy.add(_c13 + _c15 + _c17 + _c20 + _c22 + _c23 + _c24, -_c18, out=_C[5:6])
    _C[6] = _c32
    _C[7] = _c33
    _C[8] = _c9
    _C[9] = _c32
    numpy.add(_c34 + c_f, c_tf, out=_C[10:11])
    _C[11] = _c37
    _C[12] = _c11
    _C[13] = _c33
    _C[14] = _c37
    numpy.add(_c34 + c_r, c_tr, out=_C[15:16])
    _C = numpy.moveaxis(_C.reshape((4, 4) + shape), (0, 1), (-2, -1))
    _K = numpy.zeros((16,) + shape)
    numpy.add(_c39 + k_f, k_r, out=_K[0:1])
    _K[1] = _c46
    _K[2] = _c48
    _K[3] = _c50
    _K[4] = _c46
    numpy.add(_c52 + _c53 + _c54 + _c57 + _c59 + _c60 + _c61, -_c55, out=_K[5:6])
    _K[6] = _c69
    _K[7] = _c70
    _K[8] = _c48
    _K[9] = _c69
    numpy.add(_c71 + k_f, k_tf, out=_K[10:11])
    _K[11] = _c74
    _K[12] = _c50
    _K[13] = _c70
    _K[14] = _c74
    numpy.add(_c71 + k_r, k_tr, out=_K[15:16])
    _K = numpy.moveaxis(_K.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _M, _C, _K


def impedance_input_matrices(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Input matrices [B0; Hu] and [B1; Hd] of the coordinates and internal states [q; w].

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
    _B0 = numpy.zeros((8,) + shape)
    _B0[4] = k_tf
    _B0[7] = k_tr
    _B0 = numpy.moveaxis(_B0.reshape((4, 2) + shape), (0, 1), (-2, -1))
    _B1 = numpy.zeros((8,) + shape)
    _B1[4] = c_tf
    _B1[7] = c_tr
    _B1 = numpy.moveaxis(_B1.reshape((4, 2) + shape), (0, 1), (-2, -1))
    return _B0, _B1


def output_maps(*, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Output maps of y = Cq x + Cv x' + Ca x'' + Du u + Dd u' over x = [q; w] (used for the transfer functions).

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    c_ic_sum = numpy.asarray(c_ic_sum, dtype=float)
    c_ic_diff = numpy.asarray(c_ic_diff, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    m_uf = numpy.asarray(m_uf, dtype=float)
    m_ur = numpy.asarray(m_ur, dtype=float)
    k_tf = numpy.asarray(k_tf, dtype=float)
    k_tr = numpy.asarray(k_tr, dtype=float)
    c_tf = numpy.asarray(c_tf, dtype=float)
    c_tr = numpy.asarray(c_tr, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(c_ic_sum), numpy.shape(c_ic_diff), numpy.shape(a), numpy.shape(b), numpy.shape(m_uf), numpy.shape(m_ur), numpy.shape(k_tf), numpy.shape(k_tr), numpy.shape(c_tf), numpy.shape(c_tr))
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
    raise ValueError("model 'half_car_interconnected' has its static equilibrium in closed form, so it has no static_residual; call static_equilibrium() for the operating point.")


def static_jacobian(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'half_car_interconnected' has its static equilibrium in closed form, so it has no static_jacobian; call static_equilibrium() for the operating point.")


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
        k_ic_sum = params[_i, 6]
        k_ic_diff = params[_i, 7]
        c_ic_sum = params[_i, 8]
        c_ic_diff = params[_i, 9]
        a = params[_i, 10]
        b = params[_i, 11]
        m_uf = params[_i, 12]
        m_ur = params[_i, 13]
        k_tf = params[_i, 14]
        k_tr = params[_i, 15]
        c_tf = params[_i, 16]
        c_tr = params[_i, 17]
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
        _c0 = 2*c_ic_sum
        _c2 = a*c_f
        _c3 = b*c_r
        _c4 = a*c_ic_sum
        _c5 = b*c_ic_sum
        _c12 = a*c_ic_diff
        _c13 = _c12*b
        _c14 = a**2
        _c15 = _c14*c_f
        _c16 = b**2
        _c17 = _c16*c_r
        _c19 = (1/2)*c_ic_diff
        _c20 = _c14*_c19
        _c21 = (1/2)*c_ic_sum
        _c22 = _c14*_c21
        _c23 = _c16*_c19
        _c24 = _c16*_c21
        _c26 = (1/2)*_c4
        _c27 = (1/2)*_c5
        _c28 = _c19*a
        _c29 = _c19*b
        _c39 = 2*k_ic_sum
        _c41 = a*k_f
        _c42 = b*k_r
        _c43 = a*k_ic_sum
        _c44 = b*k_ic_sum
        _c51 = a*k_ic_diff
        _c53 = _c14*k_f
        _c54 = _c16*k_r
        _c56 = (1/2)*k_ic_diff
        _c57 = _c14*_c56
        _c58 = (1/2)*k_ic_sum
        _c59 = _c14*_c58
        _c60 = _c16*_c56
        _c61 = _c16*_c58
        _c63 = (1/2)*_c43
        _c64 = (1/2)*_c44
        _c65 = _c56*a
        _c66 = _c56*b
        _c76 = 1/m
        _c85 = 1/J_y
        _c117 = 1/m_uf
        _c134 = 1/m_ur
        _c192 = k_f*z_uf
        _c193 = c_f*z_uf__dot
        _c194 = k_f*z
        _c195 = c_f*z__dot
        _c196 = _c41*theta
        _c197 = _c2*theta__dot
        _c198 = _c3*theta__dot + _c42*theta - c_r*z__dot + c_r*z_ur__dot - k_r*z + k_r*z_ur
        _c199 = _c76*(-_c0*z__dot + _c192 + _c193 - _c194 - _c195 - _c196 - _c197 + _c198 - _c39*z - _c4*theta__dot - _c43*theta + _c44*theta + _c5*theta__dot + c_ic_sum*z_uf__dot + c_ic_sum*z_ur__dot + k_ic_sum*z_uf + k_ic_sum*z_ur)
        _c200 = b*theta
        _c201 = _c85*(-_c13*theta__dot - _c15*theta__dot - _c17*theta__dot - _c2*z__dot - _c20*theta__dot - _c200*_c51 - _c22*theta__dot - _c23*theta__dot - _c24*theta__dot - _c27*z_uf__dot - _c27*z_ur__dot - _c28*z_ur__dot - _c29*z_ur__dot - _c3*z_ur__dot - _c4*z__dot - _c41*z - _c42*z_ur - _c43*z - _c53*theta - _c54*theta - _c57*theta - _c59*theta - _c60*theta - _c61*theta - _c64*z_uf - _c64*z_ur - _c65*z_ur - _c66*z_ur + a*b*c_ic_sum*theta__dot + a*b*k_ic_sum*theta + a*c_f*z_uf__dot + (1/2)*a*c_ic_diff*z_uf__dot + (1/2)*a*c_ic_sum*z_uf__dot + (1/2)*a*c_ic_sum*z_ur__dot + a*k_f*z_uf + (1/2)*a*k_ic_diff*z_uf + (1/2)*a*k_ic_sum*z_uf + (1/2)*a*k_ic_sum*z_ur + (1/2)*b*c_ic_diff*z_uf__dot + b*c_ic_sum*z__dot + b*c_r*z__dot + (1/2)*b*k_ic_diff*z_uf + b*k_ic_sum*z + b*k_r*z)
        _c202 = _c58*z_uf
        _c203 = _c21*z_uf__dot
        _c204 = _c58*z_ur
        _c205 = _c21*z_ur__dot
        _c206 = _c64*theta
        _c207 = _c27*theta__dot
        _c208 = a*theta
        _c209 = -_c19*z_uf__dot + _c19*z_ur__dot + _c200*_c56 + _c208*_c56 + _c28*theta__dot + _c29*theta__dot - _c56*z_uf + _c56*z_ur
        out[_i, 0] = z__dot
        out[_i, 1] = theta__dot
        out[_i, 2] = z_uf__dot
        out[_i, 3] = z_ur__dot
        out[_i, 4] = _c199
        out[_i, 5] = _c201
        out[_i, 6] = _c117*(-_c192 - _c193 + _c194 + _c195 + _c196 + _c197 - _c202 - _c203 - _c204 - _c205 - _c206 - _c207 + _c209 + _c26*theta__dot + _c63*theta + c_ic_sum*z__dot + c_tf*y_f__dot - c_tf*z_uf__dot + k_ic_sum*z + k_tf*y_f - k_tf*z_uf)
        out[_i, 7] = _c134*(-_c198 - _c202 - _c203 - _c204 - _c205 - _c206 - _c207 - _c209 + (1/2)*a*c_ic_sum*theta__dot + (1/2)*a*k_ic_sum*theta + c_ic_sum*z__dot + c_tr*y_r__dot - c_tr*z_ur__dot + k_ic_sum*z + k_tr*y_r - k_tr*z_ur)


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
        k_ic_sum = params[_i, 6]
        k_ic_diff = params[_i, 7]
        c_ic_sum = params[_i, 8]
        c_ic_diff = params[_i, 9]
        a = params[_i, 10]
        b = params[_i, 11]
        m_uf = params[_i, 12]
        m_ur = params[_i, 13]
        k_tf = params[_i, 14]
        k_tr = params[_i, 15]
        c_tf = params[_i, 16]
        c_tr = params[_i, 17]
        _c0 = 2*c_ic_sum
        _c1 = _c0 + c_f + c_r
        _c2 = a*c_f
        _c3 = b*c_r
        _c4 = a*c_ic_sum
        _c5 = b*c_ic_sum
        _c6 = _c4 - _c5
        _c7 = _c2 - _c3 + _c6
        _c8 = c_f + c_ic_sum
        _c10 = c_ic_sum + c_r
        _c12 = a*c_ic_diff
        _c13 = _c12*b
        _c14 = a**2
        _c15 = _c14*c_f
        _c16 = b**2
        _c17 = _c16*c_r
        _c18 = _c4*b
        _c19 = (1/2)*c_ic_diff
        _c20 = _c14*_c19
        _c21 = (1/2)*c_ic_sum
        _c22 = _c14*_c21
        _c23 = _c16*_c19
        _c24 = _c16*_c21
        _c25 = _c13 + _c15 + _c17 - _c18 + _c20 + _c22 + _c23 + _c24
        _c26 = (1/2)*_c4
        _c27 = (1/2)*_c5
        _c28 = _c19*a
        _c29 = _c19*b
        _c30 = _c28 + _c29
        _c31 = _c2 + _c26 - _c27 + _c30
        _c33 = -_c26 + _c27 + _c3 + _c30
        _c34 = _c19 + _c21
        _c35 = _c34 + c_f + c_tf
        _c36 = _c19 - _c21
        _c38 = _c34 + c_r + c_tr
        _c39 = 2*k_ic_sum
        _c40 = _c39 + k_f + k_r
        _c41 = a*k_f
        _c42 = b*k_r
        _c43 = a*k_ic_sum
        _c44 = b*k_ic_sum
        _c45 = _c43 - _c44
        _c46 = _c41 - _c42 + _c45
        _c47 = k_f + k_ic_sum
        _c49 = k_ic_sum + k_r
        _c51 = a*k_ic_diff
        _c52 = _c51*b
        _c53 = _c14*k_f
        _c54 = _c16*k_r
        _c55 = _c43*b
        _c56 = (1/2)*k_ic_diff
        _c57 = _c14*_c56
        _c58 = (1/2)*k_ic_sum
        _c59 = _c14*_c58
        _c60 = _c16*_c56
        _c61 = _c16*_c58
        _c62 = _c52 + _c53 + _c54 - _c55 + _c57 + _c59 + _c60 + _c61
        _c63 = (1/2)*_c43
        _c64 = (1/2)*_c44
        _c65 = _c56*a
        _c66 = _c56*b
        _c67 = _c65 + _c66
        _c68 = _c41 + _c63 - _c64 + _c67
        _c70 = _c42 - _c63 + _c64 + _c67
        _c71 = _c56 + _c58
        _c72 = _c71 + k_f + k_tf
        _c73 = _c56 - _c58
        _c75 = _c71 + k_r + k_tr
        _c76 = 1/m
        _c85 = 1/J_y
        _c117 = 1/m_uf
        _c134 = 1/m_ur
        _c174 = -_c40*_c76
        _c175 = -_c46
        _c176 = _c175*_c76
        _c177 = _c47*_c76
        _c178 = _c49*_c76
        _c179 = -_c1*_c76
        _c180 = -_c7
        _c181 = _c180*_c76
        _c182 = _c76*_c8
        _c183 = _c10*_c76
        _c184 = _c175*_c85
        _c188 = _c180*_c85
        _c210 = -_c70
        _c211 = -_c33
        out[_i, 0, 4] = 1
        out[_i, 1, 5] = 1
        out[_i, 2, 6] = 1
        out[_i, 3, 7] = 1
        out[_i, 4, 0] = _c174
        out[_i, 4, 1] = _c176
        out[_i, 4, 2] = _c177
        out[_i, 4, 3] = _c178
        out[_i, 4, 4] = _c179
        out[_i, 4, 5] = _c181
        out[_i, 4, 6] = _c182
        out[_i, 4, 7] = _c183
        out[_i, 5, 0] = _c184
        out[_i, 5, 1] = -_c62*_c85
        out[_i, 5, 2] = _c68*_c85
        out[_i, 5, 3] = _c210*_c85
        out[_i, 5, 4] = _c188
        out[_i, 5, 5] = -_c25*_c85
        out[_i, 5, 6] = _c31*_c85
        out[_i, 5, 7] = _c211*_c85
        out[_i, 6, 0] = _c117*_c47
        out[_i, 6, 1] = _c117*_c68
        out[_i, 6, 2] = -_c117*_c72
        out[_i, 6, 3] = _c117*_c73
        out[_i, 6, 4] = _c117*_c8
        out[_i, 6, 5] = _c117*_c31
        out[_i, 6, 6] = -_c117*_c35
        out[_i, 6, 7] = _c117*_c36
        out[_i, 7, 0] = _c134*_c49
        out[_i, 7, 1] = _c134*_c210
        out[_i, 7, 2] = _c134*_c73
        out[_i, 7, 3] = -_c134*_c75
        out[_i, 7, 4] = _c10*_c134
        out[_i, 7, 5] = _c134*_c211
        out[_i, 7, 6] = _c134*_c36
        out[_i, 7, 7] = -_c134*_c38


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
        k_ic_sum = params[_i, 6]
        k_ic_diff = params[_i, 7]
        c_ic_sum = params[_i, 8]
        c_ic_diff = params[_i, 9]
        a = params[_i, 10]
        b = params[_i, 11]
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
        _c0 = 2*c_ic_sum
        _c2 = a*c_f
        _c3 = b*c_r
        _c4 = a*c_ic_sum
        _c5 = b*c_ic_sum
        _c12 = a*c_ic_diff
        _c13 = _c12*b
        _c14 = a**2
        _c15 = _c14*c_f
        _c16 = b**2
        _c17 = _c16*c_r
        _c19 = (1/2)*c_ic_diff
        _c20 = _c14*_c19
        _c21 = (1/2)*c_ic_sum
        _c22 = _c14*_c21
        _c23 = _c16*_c19
        _c24 = _c16*_c21
        _c27 = (1/2)*_c5
        _c28 = _c19*a
        _c29 = _c19*b
        _c39 = 2*k_ic_sum
        _c41 = a*k_f
        _c42 = b*k_r
        _c43 = a*k_ic_sum
        _c44 = b*k_ic_sum
        _c51 = a*k_ic_diff
        _c53 = _c14*k_f
        _c54 = _c16*k_r
        _c56 = (1/2)*k_ic_diff
        _c57 = _c14*_c56
        _c58 = (1/2)*k_ic_sum
        _c59 = _c14*_c58
        _c60 = _c16*_c56
        _c61 = _c16*_c58
        _c64 = (1/2)*_c44
        _c65 = _c56*a
        _c66 = _c56*b
        _c76 = 1/m
        _c85 = 1/J_y
        _c192 = k_f*z_uf
        _c193 = c_f*z_uf__dot
        _c194 = k_f*z
        _c195 = c_f*z__dot
        _c196 = _c41*theta
        _c197 = _c2*theta__dot
        _c198 = _c3*theta__dot + _c42*theta - c_r*z__dot + c_r*z_ur__dot - k_r*z + k_r*z_ur
        _c199 = _c76*(-_c0*z__dot + _c192 + _c193 - _c194 - _c195 - _c196 - _c197 + _c198 - _c39*z - _c4*theta__dot - _c43*theta + _c44*theta + _c5*theta__dot + c_ic_sum*z_uf__dot + c_ic_sum*z_ur__dot + k_ic_sum*z_uf + k_ic_sum*z_ur)
        _c200 = b*theta
        _c201 = _c85*(-_c13*theta__dot - _c15*theta__dot - _c17*theta__dot - _c2*z__dot - _c20*theta__dot - _c200*_c51 - _c22*theta__dot - _c23*theta__dot - _c24*theta__dot - _c27*z_uf__dot - _c27*z_ur__dot - _c28*z_ur__dot - _c29*z_ur__dot - _c3*z_ur__dot - _c4*z__dot - _c41*z - _c42*z_ur - _c43*z - _c53*theta - _c54*theta - _c57*theta - _c59*theta - _c60*theta - _c61*theta - _c64*z_uf - _c64*z_ur - _c65*z_ur - _c66*z_ur + a*b*c_ic_sum*theta__dot + a*b*k_ic_sum*theta + a*c_f*z_uf__dot + (1/2)*a*c_ic_diff*z_uf__dot + (1/2)*a*c_ic_sum*z_uf__dot + (1/2)*a*c_ic_sum*z_ur__dot + a*k_f*z_uf + (1/2)*a*k_ic_diff*z_uf + (1/2)*a*k_ic_sum*z_uf + (1/2)*a*k_ic_sum*z_ur + (1/2)*b*c_ic_diff*z_uf__dot + b*c_ic_sum*z__dot + b*c_r*z__dot + (1/2)*b*k_ic_diff*z_uf + b*k_ic_sum*z + b*k_r*z)
        _c208 = a*theta
        _c212 = -z_uf
        out[_i, 0] = z
        out[_i, 1] = theta
        out[_i, 2] = _c208 + _c212 + z
        out[_i, 3] = -_c200 + z - z_ur
        out[_i, 4] = -_c212 - y_f
        out[_i, 5] = -y_r + z_ur
        out[_i, 6] = _c199
        out[_i, 7] = _c201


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
        k_ic_sum = params[6, _i]
        k_ic_diff = params[7, _i]
        c_ic_sum = params[8, _i]
        c_ic_diff = params[9, _i]
        a = params[10, _i]
        b = params[11, _i]
        m_uf = params[12, _i]
        m_ur = params[13, _i]
        k_tf = params[14, _i]
        k_tr = params[15, _i]
        c_tf = params[16, _i]
        c_tr = params[17, _i]
        _c0 = 2*c_ic_sum
        _c1 = _c0 + c_f + c_r
        _c2 = a*c_f
        _c3 = b*c_r
        _c4 = a*c_ic_sum
        _c5 = b*c_ic_sum
        _c6 = _c4 - _c5
        _c7 = _c2 - _c3 + _c6
        _c8 = c_f + c_ic_sum
        _c9 = -_c8
        _c10 = c_ic_sum + c_r
        _c11 = -_c10
        _c12 = a*c_ic_diff
        _c13 = _c12*b
        _c14 = a**2
        _c15 = _c14*c_f
        _c16 = b**2
        _c17 = _c16*c_r
        _c39 = 2*k_ic_sum
        _c40 = _c39 + k_f + k_r
        _c41 = a*k_f
        _c42 = b*k_r
        _c43 = a*k_ic_sum
        _c44 = b*k_ic_sum
        _c45 = _c43 - _c44
        _c46 = _c41 - _c42 + _c45
        _c47 = k_f + k_ic_sum
        _c48 = -_c47
        _c49 = k_ic_sum + k_r
        _c50 = -_c49
        _c51 = a*k_ic_diff
        _c52 = _c51*b
        _c53 = _c14*k_f
        _c54 = _c16*k_r
        _c76 = 1/m
        _c77 = -_c40*_c76
        _c78 = -_c46*_c76
        _c79 = -_c48*_c76
        _c80 = -_c50*_c76
        _c81 = -_c1*_c76
        _c82 = -_c7*_c76
        _c83 = -_c76*_c9
        _c84 = -_c11*_c76
        _c85 = 1/J_y
        _c86 = -_c46*_c85
        _c87 = _c14*k_ic_diff
        _c88 = _c14*k_ic_sum
        _c89 = _c16*k_ic_diff
        _c90 = _c16*k_ic_sum
        _c91 = a*b
        _c92 = -_c39*_c91 + 2*_c52 + 2*_c53 + 2*_c54 + _c87 + _c88 + _c89 + _c90
        _c93 = (1/2)*_c85
        _c94 = -_c92*_c93
        _c95 = 2*_c41
        _c96 = b*k_ic_diff
        _c97 = _c51 + _c96
        _c98 = _c45 + _c95 + _c97
        _c99 = -_c98
        _c100 = -_c93*_c99
        _c101 = 2*_c42
        _c102 = _c101 - _c43 + _c44 + _c97
        _c103 = -_c102*_c93
        _c104 = -_c7*_c85
        _c105 = _c14*c_ic_diff
        _c106 = _c16*c_ic_diff
        _c107 = -_c0*_c91 + _c105 + _c106 + 2*_c13 + _c14*c_ic_sum + 2*_c15 + _c16*c_ic_sum + 2*_c17
        _c108 = -_c107*_c93
        _c109 = 2*_c2
        _c110 = b*c_ic_diff
        _c111 = _c110 + _c12
        _c112 = _c109 + _c111 + _c6
        _c113 = -_c112
        _c114 = -_c113*_c93
        _c115 = _c111 + 2*_c3 - _c4 + _c5
        _c116 = -_c115*_c93
        _c117 = 1/m_uf
        _c118 = -_c117*_c48
        _c119 = (1/2)*_c117
        _c120 = -_c119*_c99
        _c121 = 2*k_tf
        _c122 = k_ic_diff + k_ic_sum
        _c123 = -_c119*(_c121 + _c122 + 2*k_f)
        _c124 = -k_ic_diff + k_ic_sum
        _c125 = -_c119*_c124
        _c126 = -_c117*_c9
        _c127 = -_c113*_c119
        _c128 = 2*c_f
        _c129 = 2*c_tf
        _c130 = c_ic_diff + c_ic_sum
        _c131 = -_c119*(_c128 + _c129 + _c130)
        _c132 = -c_ic_diff + c_ic_sum
        _c133 = -_c119*_c132
        _c134 = 1/m_ur
        _c135 = -_c134*_c50
        _c136 = (1/2)*_c134
        _c137 = -_c102*_c136
        _c138 = -_c124*_c136
        _c139 = 2*k_tr
        _c140 = -_c136*(_c122 + _c139 + 2*k_r)
        _c141 = -_c11*_c134
        _c142 = -_c115*_c136
        _c143 = -_c132*_c136
        _c144 = 2*c_r
        _c145 = 2*c_tr
        _c146 = -_c136*(_c130 + _c144 + _c145)
        out[_i, 0, 4] = 1
        out[_i, 1, 5] = 1
        out[_i, 2, 6] = 1
        out[_i, 3, 7] = 1
        out[_i, 4, 0] = _c77
        out[_i, 4, 1] = _c78
        out[_i, 4, 2] = _c79
        out[_i, 4, 3] = _c80
        out[_i, 4, 4] = _c81
        out[_i, 4, 5] = _c82
        out[_i, 4, 6] = _c83
        out[_i, 4, 7] = _c84
        out[_i, 5, 0] = _c86
        out[_i, 5, 1] = _c94
        out[_i, 5, 2] = _c100
        out[_i, 5, 3] = _c103
        out[_i, 5, 4] = _c104
        out[_i, 5, 5] = _c108
        out[_i, 5, 6] = _c114
        out[_i, 5, 7] = _c116
        out[_i, 6, 0] = _c118
        out[_i, 6, 1] = _c120
        out[_i, 6, 2] = _c123
        out[_i, 6, 3] = _c125
        out[_i, 6, 4] = _c126
        out[_i, 6, 5] = _c127
        out[_i, 6, 6] = _c131
        out[_i, 6, 7] = _c133
        out[_i, 7, 0] = _c135
        out[_i, 7, 1] = _c137
        out[_i, 7, 2] = _c138
        out[_i, 7, 3] = _c140
        out[_i, 7, 4] = _c141
        out[_i, 7, 5] = _c142
        out[_i, 7, 6] = _c143
        out[_i, 7, 7] = _c146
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
        c_ic_sum = params[8, _i]
        c_ic_diff = params[9, _i]
        a = params[10, _i]
        b = params[11, _i]
        m_uf = params[12, _i]
        m_ur = params[13, _i]
        k_tf = params[14, _i]
        k_tr = params[15, _i]
        c_tf = params[16, _i]
        c_tr = params[17, _i]
        _c2 = a*c_f
        _c3 = b*c_r
        _c4 = a*c_ic_sum
        _c5 = b*c_ic_sum
        _c12 = a*c_ic_diff
        _c76 = 1/m
        _c85 = 1/J_y
        _c93 = (1/2)*_c85
        _c110 = b*c_ic_diff
        _c117 = 1/m_uf
        _c119 = (1/2)*_c117
        _c128 = 2*c_f
        _c129 = 2*c_tf
        _c134 = 1/m_ur
        _c144 = 2*c_r
        _c145 = 2*c_tr
        _c147 = _c117*c_tf
        _c148 = _c134*c_tr
        _c149 = c_f*c_tf
        _c150 = c_ic_sum*c_tf
        _c151 = _c117*_c76*(_c149 + _c150)
        _c152 = c_ic_sum*c_tr
        _c153 = c_r*c_tr
        _c154 = _c134*_c76*(_c152 + _c153)
        _c155 = _c12*c_tf
        _c156 = _c4*c_tf
        _c157 = _c110*c_tf
        _c158 = _c129*_c2
        _c159 = _c5*c_tf
        _c160 = _c117*_c93*(_c155 + _c156 + _c157 + _c158 - _c159)
        _c161 = _c12*c_tr
        _c162 = _c110*c_tr
        _c163 = _c5*c_tr
        _c164 = _c145*_c3
        _c165 = _c134*_c93*(-_c161 - _c162 - _c163 - _c164 + a*c_ic_sum*c_tr)
        _c166 = c_ic_diff*c_tf
        _c167 = (1/2)*(-_c128*c_tf - _c150 - _c166 - 2*c_tf**2 + 2*k_tf*m_uf)/m_uf**2
        _c168 = c_ic_diff*c_tr
        _c169 = _c119*_c134
        _c170 = _c169*(-_c152 + _c168)
        _c171 = _c169*(-_c150 + _c166)
        _c172 = (1/2)*(-_c144*c_tr - _c152 - _c168 - 2*c_tr**2 + 2*k_tr*m_ur)/m_ur**2
        out[_i, 2, 0] = _c147
        out[_i, 3, 1] = _c148
        out[_i, 4, 0] = _c151
        out[_i, 4, 1] = _c154
        out[_i, 5, 0] = _c160
        out[_i, 5, 1] = _c165
        out[_i, 6, 0] = _c167
        out[_i, 6, 1] = _c170
        out[_i, 7, 0] = _c171
        out[_i, 7, 1] = _c172
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 2, 1] = 0.0
            out[_i, 3, 0] = 0.0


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
        k_ic_sum = params[6, _i]
        k_ic_diff = params[7, _i]
        c_ic_sum = params[8, _i]
        c_ic_diff = params[9, _i]
        a = params[10, _i]
        b = params[11, _i]
        _c0 = 2*c_ic_sum
        _c1 = _c0 + c_f + c_r
        _c2 = a*c_f
        _c3 = b*c_r
        _c4 = a*c_ic_sum
        _c5 = b*c_ic_sum
        _c6 = _c4 - _c5
        _c7 = _c2 - _c3 + _c6
        _c8 = c_f + c_ic_sum
        _c10 = c_ic_sum + c_r
        _c12 = a*c_ic_diff
        _c13 = _c12*b
        _c14 = a**2
        _c15 = _c14*c_f
        _c16 = b**2
        _c17 = _c16*c_r
        _c39 = 2*k_ic_sum
        _c40 = _c39 + k_f + k_r
        _c41 = a*k_f
        _c42 = b*k_r
        _c43 = a*k_ic_sum
        _c44 = b*k_ic_sum
        _c45 = _c43 - _c44
        _c46 = _c41 - _c42 + _c45
        _c47 = k_f + k_ic_sum
        _c49 = k_ic_sum + k_r
        _c51 = a*k_ic_diff
        _c52 = _c51*b
        _c53 = _c14*k_f
        _c54 = _c16*k_r
        _c76 = 1/m
        _c85 = 1/J_y
        _c87 = _c14*k_ic_diff
        _c88 = _c14*k_ic_sum
        _c89 = _c16*k_ic_diff
        _c90 = _c16*k_ic_sum
        _c91 = a*b
        _c92 = -_c39*_c91 + 2*_c52 + 2*_c53 + 2*_c54 + _c87 + _c88 + _c89 + _c90
        _c93 = (1/2)*_c85
        _c95 = 2*_c41
        _c96 = b*k_ic_diff
        _c97 = _c51 + _c96
        _c98 = _c45 + _c95 + _c97
        _c101 = 2*_c42
        _c102 = _c101 - _c43 + _c44 + _c97
        _c105 = _c14*c_ic_diff
        _c106 = _c16*c_ic_diff
        _c107 = -_c0*_c91 + _c105 + _c106 + 2*_c13 + _c14*c_ic_sum + 2*_c15 + _c16*c_ic_sum + 2*_c17
        _c109 = 2*_c2
        _c110 = b*c_ic_diff
        _c111 = _c110 + _c12
        _c112 = _c109 + _c111 + _c6
        _c115 = _c111 + 2*_c3 - _c4 + _c5
        _c173 = -b
        _c174 = -_c40*_c76
        _c175 = -_c46
        _c176 = _c175*_c76
        _c177 = _c47*_c76
        _c178 = _c49*_c76
        _c179 = -_c1*_c76
        _c180 = -_c7
        _c181 = _c180*_c76
        _c182 = _c76*_c8
        _c183 = _c10*_c76
        _c184 = _c175*_c85
        _c185 = -_c92*_c93
        _c186 = _c93*_c98
        _c187 = -_c102*_c93
        _c188 = _c180*_c85
        _c189 = -_c107*_c93
        _c190 = _c112*_c93
        _c191 = -_c115*_c93
        out[_i, 0, 0] = 1
        out[_i, 1, 1] = 1
        out[_i, 2, 0] = 1
        out[_i, 2, 1] = a
        out[_i, 2, 2] = -1
        out[_i, 3, 0] = 1
        out[_i, 3, 1] = _c173
        out[_i, 3, 3] = -1
        out[_i, 4, 2] = 1
        out[_i, 5, 3] = 1
        out[_i, 6, 0] = _c174
        out[_i, 6, 1] = _c176
        out[_i, 6, 2] = _c177
        out[_i, 6, 3] = _c178
        out[_i, 6, 4] = _c179
        out[_i, 6, 5] = _c181
        out[_i, 6, 6] = _c182
        out[_i, 6, 7] = _c183
        out[_i, 7, 0] = _c184
        out[_i, 7, 1] = _c185
        out[_i, 7, 2] = _c186
        out[_i, 7, 3] = _c187
        out[_i, 7, 4] = _c188
        out[_i, 7, 5] = _c189
        out[_i, 7, 6] = _c190
        out[_i, 7, 7] = _c191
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
        c_ic_sum = params[8, _i]
        c_ic_diff = params[9, _i]
        a = params[10, _i]
        b = params[11, _i]
        m_uf = params[12, _i]
        m_ur = params[13, _i]
        c_tf = params[16, _i]
        c_tr = params[17, _i]
        _c2 = a*c_f
        _c3 = b*c_r
        _c4 = a*c_ic_sum
        _c5 = b*c_ic_sum
        _c12 = a*c_ic_diff
        _c76 = 1/m
        _c85 = 1/J_y
        _c93 = (1/2)*_c85
        _c110 = b*c_ic_diff
        _c117 = 1/m_uf
        _c129 = 2*c_tf
        _c134 = 1/m_ur
        _c145 = 2*c_tr
        _c149 = c_f*c_tf
        _c150 = c_ic_sum*c_tf
        _c151 = _c117*_c76*(_c149 + _c150)
        _c152 = c_ic_sum*c_tr
        _c153 = c_r*c_tr
        _c154 = _c134*_c76*(_c152 + _c153)
        _c155 = _c12*c_tf
        _c156 = _c4*c_tf
        _c157 = _c110*c_tf
        _c158 = _c129*_c2
        _c159 = _c5*c_tf
        _c160 = _c117*_c93*(_c155 + _c156 + _c157 + _c158 - _c159)
        _c161 = _c12*c_tr
        _c162 = _c110*c_tr
        _c163 = _c5*c_tr
        _c164 = _c145*_c3
        _c165 = _c134*_c93*(-_c161 - _c162 - _c163 - _c164 + a*c_ic_sum*c_tr)
        out[_i, 4, 0] = -1
        out[_i, 5, 1] = -1
        out[_i, 6, 0] = _c151
        out[_i, 6, 1] = _c154
        out[_i, 7, 0] = _c160
        out[_i, 7, 1] = _c165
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


def tf_pair(output, input, *, m=2000.0, J_y=2500.0, k_f=20000.0, k_r=20000.0, c_f=3000.0, c_r=3000.0, k_ic_sum=10000.0, k_ic_diff=0.0, c_ic_sum=0.0, c_ic_diff=0.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0, equilibrium=None):
    """Numerator and denominator of one output/input pair (names as in OUTPUTS, INPUTS).

    Parameters
    ----------
    output, input : str
        Names as in OUTPUTS and INPUTS.
    m : float or array_like, default 2000.0
        body (sprung) mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 20000.0
        front corner spring rate (both front wheels, body to front axle) [N/m]
    k_r : float or array_like, default 20000.0
        rear corner spring rate (both rear wheels, body to rear axle) [N/m]
    c_f : float or array_like, default 3000.0
        front suspension damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear suspension damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 10000.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    c_ic_sum : float or array_like, default 0.0
        interconnection damping against x_f' + x_r' [N*s/m]
    c_ic_diff : float or array_like, default 0.0
        interconnection damping against x_f' - x_r' (fluid transfer) [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    m_uf : float or array_like, default 80.0
        front unsprung mass (both front wheels) [kg]
    m_ur : float or array_like, default 80.0
        rear unsprung mass (both rear wheels) [kg]
    k_tf : float or array_like, default 380000.0
        front tyre vertical stiffness (both front tyres) [N/m]
    k_tr : float or array_like, default 380000.0
        rear tyre vertical stiffness (both rear tyres) [N/m]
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
    num = tf_num(m=m, J_y=J_y, k_f=k_f, k_r=k_r, c_f=c_f, c_r=c_r, k_ic_sum=k_ic_sum, k_ic_diff=k_ic_diff, c_ic_sum=c_ic_sum, c_ic_diff=c_ic_diff, a=a, b=b, m_uf=m_uf, m_ur=m_ur, k_tf=k_tf, k_tr=k_tr, c_tf=c_tf, c_tr=c_tr, equilibrium=equilibrium)[..., _k, _j, :]
    return num, tf_den(m=m, J_y=J_y, k_f=k_f, k_r=k_r, c_f=c_f, c_r=c_r, k_ic_sum=k_ic_sum, k_ic_diff=k_ic_diff, c_ic_sum=c_ic_sum, c_ic_diff=c_ic_diff, a=a, b=b, m_uf=m_uf, m_ur=m_ur, k_tf=k_tf, k_tr=k_tr, c_tf=c_tf, c_tr=c_tr, equilibrium=equilibrium)
