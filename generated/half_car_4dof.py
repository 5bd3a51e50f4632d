# symveh-generated: written by `symveh generate` from half_car_4dof.py; do not edit by hand.
# model-sha256: d7748275a97024ca6ae4d77831ed596d1a2390f46fab7235e738a17e54b9876d
# sympy-version: 1.14.0
# symveh-version: 0.1.0
# body-sha256: 99a05a1e70d85dc6533c6d5ceacacef8c7f5358b2b38d7c1c75c8b5ee9e7e8f7
"""Generated numeric code for the model 'half_car_4dof': Half car in heave and pitch with unsprung masses and tyres at front and rear axles.

Plain numpy, vectorized over parameter arrays: every argument broadcasts,
and every matrix comes back with its axes last, shape (..., rows, cols).
"""

import numpy

MODEL = 'half_car_4dof'
PARAMETERS = ('m', 'J_y', 'k_f', 'k_r', 'c_f', 'c_r', 'a', 'b', 'm_uf', 'm_ur', 'k_tf', 'k_tr', 'c_tf', 'c_tr')
UNITS = {'m': 'kg', 'J_y': 'kg*m**2', 'k_f': 'N/m', 'k_r': 'N/m', 'c_f': 'N*s/m', 'c_r': 'N*s/m', 'a': 'm', 'b': 'm', 'm_uf': 'kg', 'm_ur': 'kg', 'k_tf': 'N/m', 'k_tr': 'N/m', 'c_tf': 'N*s/m', 'c_tr': 'N*s/m'}
DEFAULTS = {'m': 2000.0, 'J_y': 2500.0, 'k_f': 30000.0, 'k_r': 30000.0, 'c_f': 3000.0, 'c_r': 3000.0, 'a': 1.5, 'b': 1.0, 'm_uf': 80.0, 'm_ur': 80.0, 'k_tf': 380000.0, 'k_tr': 380000.0, 'c_tf': 0.0, 'c_tr': 0.0}
COORDINATES = ('z', 'theta', 'z_uf', 'z_ur')
INPUTS = ('y_f', 'y_r')
OUTPUTS = ('z', 'theta', 'front_travel', 'rear_travel', 'front_tyre_deflection', 'rear_tyre_deflection', 'body_acceleration', 'pitch_acceleration')
STATES = ('z', 'theta', 'z_uf', 'z_ur', 'z_dot', 'theta_dot', 'p_z_uf', 'p_z_ur')
NONLINEAR_STATES = ('z', 'theta', 'z_uf', 'z_ur', 'z_dot', 'theta_dot', 'z_uf_dot', 'z_ur_dot')
NUM_DEGREE = ((6, 6), (6, 6), (7, 6), (6, 7), (8, 5), (5, 8), (8, 8), (8, 8))


def mass_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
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


def damping_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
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
    _c0 = c_f + c_r
    _c1 = a*c_f
    _c2 = b*c_r
    _c3 = _c1 - _c2
    _c4 = -c_f
    _c5 = -c_r
    _c6 = a**2
    _c7 = _c6*c_f
    _c8 = b**2
    _c9 = _c8*c_r
    _c10 = _c7 + _c9
    _c11 = -_c1
    _c12 = c_f + c_tf
    _c13 = c_r + c_tr
    _C = numpy.zeros((16,) + shape)
    _C[0] = _c0
    _C[1] = _c3
    _C[2] = _c4
    _C[3] = _c5
    _C[4] = _c3
    _C[5] = _c10
    _C[6] = _c11
    _C[7] = _c2
    _C[8] = _c4
    _C[9] = _c11
    _C[10] = _c12
    _C[12] = _c5
    _C[13] = _c2
    _C[15] = _c13
    _C = numpy.moveaxis(_C.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _C


def stiffness_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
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
    _c14 = k_f + k_r
    _c15 = a*k_f
    _c16 = b*k_r
    _c17 = _c15 - _c16
    _c18 = -k_f
    _c19 = -k_r
    _c20 = _c6*k_f
    _c21 = _c8*k_r
    _c22 = _c20 + _c21
    _c23 = -_c15
    _c24 = k_f + k_tf
    _c25 = k_r + k_tr
    _K = numpy.zeros((16,) + shape)
    _K[0] = _c14
    _K[1] = _c17
    _K[2] = _c18
    _K[3] = _c19
    _K[4] = _c17
    _K[5] = _c22
    _K[6] = _c23
    _K[7] = _c16
    _K[8] = _c18
    _K[9] = _c23
    _K[10] = _c24
    _K[12] = _c19
    _K[13] = _c16
    _K[15] = _c25
    _K = numpy.moveaxis(_K.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _K


def input_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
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


def input_rate_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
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


def state_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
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
    _c27 = -_c14*_c26
    _c28 = -_c17*_c26
    _c29 = _c26*k_f
    _c30 = _c26*k_r
    _c31 = -_c0*_c26
    _c32 = -_c26*_c3
    _c33 = _c26*c_f
    _c34 = _c26*c_r
    _c35 = J_y**(-1.0)
    _c36 = -_c17*_c35
    _c37 = -_c22*_c35
    _c38 = _c15*_c35
    _c39 = -_c16*_c35
    _c40 = -_c3*_c35
    _c41 = -_c10*_c35
    _c42 = _c1*_c35
    _c43 = _c2*_c35
    _c44 = -_c43
    _c45 = m_uf**(-1.0)
    _c46 = _c45*k_f
    _c47 = _c15*_c45
    _c48 = -_c24*_c45
    _c49 = _c45*c_f
    _c50 = _c1*_c45
    _c51 = -_c12*_c45
    _c52 = m_ur**(-1.0)
    _c53 = _c52*k_r
    _c54 = -_c16*_c52
    _c55 = -_c25*_c52
    _c56 = _c52*c_r
    _c57 = -_c2*_c52
    _c58 = -_c13*_c52
    _A = numpy.zeros((64,) + shape)
    _A[4] = 1
    _A[13] = 1
    _A[22] = 1
    _A[31] = 1
    _A[32] = _c27
    _A[33] = _c28
    _A[34] = _c29
    _A[35] = _c30
    _A[36] = _c31
    _A[37] = _c32
    _A[38] = _c33
    _A[39] = _c34
    _A[40] = _c36
    _A[41] = _c37
    _A[42] = _c38
    _A[43] = _c39
    _A[44] = _c40
    _A[45] = _c41
    _A[46] = _c42
    _A[47] = _c44
    _A[48] = _c46
    _A[49] = _c47
    _A[50] = _c48
    _A[52] = _c49
    _A[53] = _c50
    _A[54] = _c51
    _A[56] = _c53
    _A[57] = _c54
    _A[59] = _c55
    _A[60] = _c56
    _A[61] = _c57
    _A[63] = _c58
    _A = numpy.moveaxis(_A.reshape((8, 8) + shape), (0, 1), (-2, -1))
    return _A


def state_input_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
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
    _c61 = _c33*_c59
    _c62 = _c34*_c60
    _c63 = _c42*_c59
    _c64 = -_c43*_c60
    _c65 = c_f*c_tf
    _c66 = (-_c65 - c_tf**2 + k_tf*m_uf)/m_uf**2
    _c67 = c_r*c_tr
    _c68 = (-_c67 - c_tr**2 + k_tr*m_ur)/m_ur**2
    _B = numpy.zeros((16,) + shape)
    _B[4] = _c59
    _B[7] = _c60
    _B[8] = _c61
    _B[9] = _c62
    _B[10] = _c63
    _B[11] = _c64
    _B[12] = _c66
    _B[15] = _c68
    _B = numpy.moveaxis(_B.reshape((8, 2) + shape), (0, 1), (-2, -1))
    return _B


def output_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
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
    _C = numpy.zeros((64,) + shape)
    _C[0] = 1
    _C[9] = 1
    _C[16] = 1
    _C[17] = a
    _C[18] = -1
    _C[24] = 1
    _C[25] = _c69
    _C[27] = -1
    _C[34] = 1
    _C[43] = 1
    _C[48] = _c70
    _C[49] = _c72
    _C[50] = _c29
    _C[51] = _c30
    _C[52] = _c73
    _C[53] = _c75
    _C[54] = _c33
    _C[55] = _c34
    _C[56] = _c76
    _C[57] = _c77
    _C[58] = _c38
    _C[59] = _c39
    _C[60] = _c78
    _C[61] = _c79
    _C[62] = _c42
    _C[63] = _c44
    _C = numpy.moveaxis(_C.reshape((8, 8) + shape), (0, 1), (-2, -1))
    return _C


def feedthrough_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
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
    _c61 = _c33*_c59
    _c62 = _c34*_c60
    _c63 = _c42*_c59
    _c64 = -_c43*_c60
    _D = numpy.zeros((16,) + shape)
    _D[8] = -1
    _D[11] = -1
    _D[12] = _c61
    _D[13] = _c62
    _D[14] = _c63
    _D[15] = _c64
    _D = numpy.moveaxis(_D.reshape((8, 2) + shape), (0, 1), (-2, -1))
    return _D


def state_space(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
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
    _c27 = -_c14*_c26
    _c28 = -_c17*_c26
    _c29 = _c26*k_f
    _c30 = _c26*k_r
    _c31 = -_c0*_c26
    _c32 = -_c26*_c3
    _c33 = _c26*c_f
    _c34 = _c26*c_r
    _c35 = J_y**(-1.0)
    _c36 = -_c17*_c35
    _c37 = -_c22*_c35
    _c38 = _c15*_c35
    _c39 = -_c16*_c35
    _c40 = -_c3*_c35
    _c41 = -_c10*_c35
    _c42 = _c1*_c35
    _c43 = _c2*_c35
    _c44 = -_c43
    _c45 = m_uf**(-1.0)
    _c46 = _c45*k_f
    _c47 = _c15*_c45
    _c48 = -_c24*_c45
    _c49 = _c45*c_f
    _c50 = _c1*_c45
    _c51 = -_c12*_c45
    _c52 = m_ur**(-1.0)
    _c53 = _c52*k_r
    _c54 = -_c16*_c52
    _c55 = -_c25*_c52
    _c56 = _c52*c_r
    _c57 = -_c2*_c52
    _c58 = -_c13*_c52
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
    _A = numpy.zeros((64,) + shape)
    _A[4] = 1
    _A[13] = 1
    _A[22] = 1
    _A[31] = 1
    _A[32] = _c27
    _A[33] = _c28
    _A[34] = _c29
    _A[35] = _c30
    _A[36] = _c31
    _A[37] = _c32
    _A[38] = _c33
    _A[39] = _c34
    _A[40] = _c36
    _A[41] = _c37
    _A[42] = _c38
    _A[43] = _c39
    _A[44] = _c40
    _A[45] = _c41
    _A[46] = _c42
    _A[47] = _c44
    _A[48] = _c46
    _A[49] = _c47
    _A[50] = _c48
    _A[52] = _c49
    _A[53] = _c50
    _A[54] = _c51
    _A[56] = _c53
    _A[57] = _c54
    _A[59] = _c55
    _A[60] = _c56
    _A[61] = _c57
    _A[63] = _c58
    _A = numpy.moveaxis(_A.reshape((8, 8) + shape), (0, 1), (-2, -1))
    _B = numpy.zeros((16,) + shape)
    _B[4] = _c59
    _B[7] = _c60
    _B[8] = _c61
    _B[9] = _c62
    _B[10] = _c63
    _B[11] = _c64
    _B[12] = _c66
    _B[15] = _c68
    _B = numpy.moveaxis(_B.reshape((8, 2) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((64,) + shape)
    _C[0] = 1
    _C[9] = 1
    _C[16] = 1
    _C[17] = a
    _C[18] = -1
    _C[24] = 1
    _C[25] = _c69
    _C[27] = -1
    _C[34] = 1
    _C[43] = 1
    _C[48] = _c70
    _C[49] = _c72
    _C[50] = _c29
    _C[51] = _c30
    _C[52] = _c73
    _C[53] = _c75
    _C[54] = _c33
    _C[55] = _c34
    _C[56] = _c76
    _C[57] = _c77
    _C[58] = _c38
    _C[59] = _c39
    _C[60] = _c78
    _C[61] = _c79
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
    _xdot[4] = _c26*(-_c80 - _c81 + _c82 + _c83 + _c84 + _c85 - _c86)
    _xdot[5] = _c35*(-_c1*z__dot - _c15*z - _c16*z_ur - _c2*z_ur__dot - _c20*theta - _c21*theta - _c7*theta__dot - _c9*theta__dot + a*c_f*z_uf__dot + a*k_f*z_uf + b*c_r*z__dot + b*k_r*z)
    _xdot[6] = _c45*(_c86 + c_tf*y_f__dot - c_tf*z_uf__dot + k_tf*y_f - k_tf*z_uf)
    _xdot[7] = _c52*(_c80 + _c81 - _c82 - _c83 - _c84 - _c85 + c_tr*y_r__dot - c_tr*z_ur__dot + k_tr*y_r - k_tr*z_ur)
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
    _c46 = _c45*k_f
    _c47 = _c15*_c45
    _c49 = _c45*c_f
    _c50 = _c1*_c45
    _c52 = m_ur**(-1.0)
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
    _jacobian = numpy.zeros((64,) + shape)
    _jacobian[4] = 1
    _jacobian[13] = 1
    _jacobian[22] = 1
    _jacobian[31] = 1
    _jacobian[32] = _c70
    _jacobian[33] = _c72
    _jacobian[34] = _c29
    _jacobian[35] = _c30
    _jacobian[36] = _c73
    _jacobian[37] = _c75
    _jacobian[38] = _c33
    _jacobian[39] = _c34
    _jacobian[40] = _c76
    _jacobian[41] = _c77
    _jacobian[42] = _c38
    _jacobian[43] = _c39
    _jacobian[44] = _c78
    _jacobian[45] = _c79
    _jacobian[46] = _c42
    _jacobian[47] = _c44
    _jacobian[48] = _c46
    _jacobian[49] = _c47
    _jacobian[50] = -_c24*_c45
    _jacobian[52] = _c49
    _jacobian[53] = _c50
    _jacobian[54] = -_c12*_c45
    _jacobian[56] = _c53
    _jacobian[57] = _c54
    _jacobian[59] = -_c25*_c52
    _jacobian[60] = _c56
    _jacobian[61] = _c57
    _jacobian[63] = -_c13*_c52
    _jacobian = numpy.moveaxis(_jacobian.reshape((8, 8) + shape), (0, 1), (-2, -1))
    return _jacobian


def tf_den(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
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
    _c87 = J_y*m
    _c88 = m_uf*m_ur
    _c89 = _c87*_c88
    _c90 = _c87*m_ur
    _c91 = _c90*c_tf
    _c92 = _c87*m_uf
    _c93 = _c92*c_tr
    _c94 = J_y*_c88
    _c95 = _c88*m
    _c96 = _c7*_c95 + _c9*_c95 + _c90*c_f + _c92*c_r + _c94*c_f + _c94*c_r
    _c97 = _c93 + _c96
    _c98 = _c87*c_tf
    _c99 = _c98*c_tr
    _c100 = c_r*c_tf
    _c101 = J_y*m_ur
    _c102 = m*m_ur
    _c103 = _c102*c_tf
    _c104 = _c100*_c101 + _c100*_c87 + _c103*_c9 + _c90*k_tf
    _c105 = _c104 + _c99
    _c106 = J_y*m_uf
    _c107 = _c106*_c67
    _c108 = m*m_uf
    _c109 = _c108*c_tr
    _c110 = c_f*c_tr
    _c111 = _c106*_c110 + _c109*_c7 + _c110*_c87 + _c92*k_tr
    _c112 = c_f*c_r
    _c113 = J_y*_c112
    _c114 = _c7*c_r
    _c115 = _c9*c_f
    _c116 = _c1*_c2
    _c117 = 2*_c88
    _c118 = _c102*_c115 + _c108*_c114 + _c112*_c87 + _c113*m_uf + _c113*m_ur + _c114*_c88 + _c115*_c88 + _c116*_c117 + _c20*_c95 + _c21*_c95 + _c90*k_f + _c92*k_r + _c94*k_f + _c94*k_r
    _c119 = _c107 + _c109*_c9 + _c111 + _c118
    _c120 = _c101*_c65
    _c121 = _c103*_c7 + _c120
    _c122 = J_y*_c65
    _c123 = _c122*c_tr
    _c124 = _c101*k_tf
    _c125 = _c124*c_f
    _c126 = _c101*c_tf
    _c127 = _c126*k_f
    _c128 = _c123 + _c125 + _c127
    _c129 = _c122*c_r
    _c130 = _c65*_c9
    _c131 = _c129 + _c130*m_ur
    _c132 = _c128 + _c131
    _c133 = J_y*_c67
    _c134 = _c133*c_tf
    _c135 = _c106*k_tr
    _c136 = _c135*c_r
    _c137 = c_tr*k_r
    _c138 = _c106*_c137
    _c139 = _c134 + _c136 + _c138
    _c140 = _c133*c_f
    _c141 = _c67*_c7
    _c142 = _c140 + _c141*m_uf
    _c143 = _c139 + _c142
    _c144 = c_tr*m
    _c145 = _c9*c_tf
    _c146 = _c87*k_tf
    _c147 = _c146*c_tr + _c98*k_tr
    _c148 = _c102*k_tf
    _c149 = _c103*_c21 + _c124*c_r + _c126*k_r + _c146*c_r + _c148*_c9 + _c98*k_r
    _c150 = _c144*_c145 + _c147 + _c149
    _c151 = _c7*c_tf
    _c152 = c_f*k_tr
    _c153 = c_tr*k_f
    _c154 = _c108*k_tr
    _c155 = _c106*_c152 + _c106*_c153 + _c109*_c20 + _c152*_c87 + _c153*_c87 + _c154*_c7
    _c156 = _c144*_c151 + _c155
    _c157 = _c110*_c9
    _c158 = _c1*m_uf
    _c159 = _c158*c_tr
    _c160 = _c159*_c2
    _c161 = c_f*k_r
    _c162 = c_r*k_f
    _c163 = _c7*k_r
    _c164 = _c21*c_f
    _c165 = _c20*c_r
    _c166 = _c9*k_f
    _c167 = _c1*_c16
    _c168 = _c15*_c2
    _c169 = _c101*_c161 + _c101*_c162 + _c102*_c164 + _c102*_c166 + _c106*_c161 + _c106*_c162 + _c108*_c163 + _c108*_c165 + _c117*_c167 + _c117*_c168 + _c161*_c87 + _c162*_c87 + _c163*_c88 + _c164*_c88 + _c165*_c88 + _c166*_c88
    _c170 = _c109*_c21 + _c154*_c9 + _c157*m + _c157*m_uf + 2*_c160 + _c169
    _c171 = _c100*_c7
    _c172 = _c1*c_tf
    _c173 = _c172*_c2
    _c174 = _c173*m_ur
    _c175 = _c103*_c20 + _c148*_c7 + _c171*m + _c171*m_ur + 2*_c174
    _c176 = _c173*c_tr
    _c177 = _c146*k_tr
    _c178 = k_tr*m
    _c179 = _c144*k_tf
    _c180 = _c144*c_tf
    _c181 = _c124*k_r + _c146*k_r + _c148*_c21
    _c182 = _c145*_c178 + _c177 + _c179*_c9 + _c180*_c21 + _c181
    _c183 = k_f*k_tr
    _c184 = _c135*k_f + _c154*_c20 + _c183*_c87
    _c185 = _c151*_c178 + _c179*_c7 + _c180*_c20 + _c184
    _c186 = _c124*k_f
    _c187 = J_y*_c110
    _c188 = J_y*c_tf
    _c189 = _c122*k_tr + _c153*_c188 + _c187*k_tf
    _c190 = _c186 + _c189
    _c191 = k_tf*m_ur
    _c192 = _c21*_c65
    _c193 = k_f*m_ur
    _c194 = J_y*_c100
    _c195 = _c113*k_tf + _c122*k_r + _c194*k_f
    _c196 = _c115*_c191 + _c145*_c193 + _c192*m_ur + _c195
    _c197 = _c130*c_tr + _c190 + _c196
    _c198 = _c135*k_r
    _c199 = _c133*k_tf + _c137*_c188 + _c194*k_tr
    _c200 = _c198 + _c199
    _c201 = k_tr*m_uf
    _c202 = _c7*m_uf
    _c203 = _c20*_c67
    _c204 = _c113*k_tr + _c133*k_f + _c187*k_r
    _c205 = _c114*_c201 + _c137*_c202 + _c203*m_uf + _c204
    _c206 = _c141*c_tf + _c200 + _c205
    _c207 = _c152*_c9
    _c208 = _c110*_c21
    _c209 = _c153*_c9
    _c210 = _c1*_c201
    _c211 = _c2*_c210
    _c212 = _c159*_c16
    _c213 = _c15*m_uf
    _c214 = _c213*c_tr
    _c215 = _c2*_c214
    _c216 = k_f*k_r
    _c217 = _c20*k_r
    _c218 = _c21*k_f
    _c219 = _c15*_c16
    _c220 = _c101*_c216 + _c102*_c218 + _c106*_c216 + _c108*_c217 + _c117*_c219 + _c216*_c87 + _c217*_c88 + _c218*_c88
    _c221 = _c154*_c21 + _c207*m + _c207*m_uf + _c208*m + _c208*m_uf + _c209*m + _c209*m_uf + 2*_c211 + 2*_c212 + 2*_c215 + _c220
    _c222 = _c114*k_tf
    _c223 = _c151*k_r
    _c224 = _c100*_c20
    _c225 = _c1*_c191
    _c226 = _c2*_c225
    _c227 = _c16*_c172
    _c228 = _c227*m_ur
    _c229 = _c2*c_tf
    _c230 = _c15*_c229
    _c231 = _c230*m_ur
    _c232 = _c148*_c20 + _c222*m + _c222*m_ur + _c223*m + _c223*m_ur + _c224*m + _c224*m_ur + 2*_c226 + 2*_c228 + 2*_c231
    _c233 = _c173*k_tr
    _c234 = _c1*k_tf
    _c235 = _c234*c_tr
    _c236 = _c2*_c235
    _c237 = _c227*c_tr
    _c238 = _c230*c_tr
    _c239 = _c178*k_tf
    _c240 = _c21*c_tf
    _c241 = J_y*k_tf
    _c242 = _c241*k_tr
    _c243 = k_r*k_tr
    _c244 = _c137*_c241 + _c188*_c243 + _c242*c_r
    _c245 = _c178*_c240 + _c179*_c21 + _c239*_c9 + _c244
    _c246 = _c20*c_tf
    _c247 = _c152*_c241 + _c153*_c241 + _c183*_c188
    _c248 = _c178*_c246 + _c179*_c20 + _c239*_c7 + _c247
    _c249 = _c152*_c21
    _c250 = _c183*_c9
    _c251 = _c153*_c21
    _c252 = _c16*_c210
    _c253 = _c15*_c201
    _c254 = _c2*_c253
    _c255 = _c16*_c214
    _c256 = _c20*m_uf
    _c257 = J_y*_c161
    _c258 = J_y*k_tr
    _c259 = J_y*_c153*k_r + _c162*_c258 + _c257*k_tr
    _c260 = _c137*_c256 + _c165*_c201 + _c202*_c243 + _c259
    _c261 = _c249*m + _c249*m_uf + _c250*m + _c250*m_uf + _c251*m + _c251*m_uf + 2*_c252 + 2*_c254 + 2*_c255 + _c260
    _c262 = k_tf*m
    _c263 = _c217*c_tf
    _c264 = _c16*_c225
    _c265 = _c15*_c191
    _c266 = _c2*_c265
    _c267 = _c15*c_tf
    _c268 = _c16*_c267
    _c269 = _c268*m_ur
    _c270 = _c162*_c241 + _c188*_c216 + _c257*k_tf
    _c271 = _c164*_c191 + _c166*_c191 + _c193*_c240 + _c270
    _c272 = _c163*_c191 + _c163*_c262 + _c165*_c191 + _c165*_c262 + _c263*m + _c263*m_ur + 2*_c264 + 2*_c266 + 2*_c269 + _c271
    _c273 = _c130*k_tr + _c145*_c153 + _c157*k_tf + _c192*c_tr
    _c274 = _c137*_c151 + _c141*k_tf + _c171*k_tr + _c203*c_tf
    _c275 = k_tf*k_tr
    _c276 = _c1*_c275
    _c277 = _c2*_c276
    _c278 = _c227*k_tr
    _c279 = _c16*_c235
    _c280 = _c230*k_tr
    _c281 = _c2*k_tf
    _c282 = _c15*c_tr
    _c283 = _c281*_c282
    _c284 = _c268*c_tr
    _c285 = _c242*k_r
    _c286 = _c21*_c239 + _c285
    _c287 = _c183*_c241
    _c288 = _c20*_c239 + _c287
    _c289 = _c183*_c21
    _c290 = _c16*_c253
    _c291 = _c216*_c258
    _c292 = _c243*_c256 + _c291
    _c293 = _c289*m + _c289*m_uf + 2*_c290 + _c292
    _c294 = _c16*_c265
    _c295 = _c216*_c241
    _c296 = _c191*_c218 + _c295
    _c297 = _c191*_c217 + _c217*_c262 + 2*_c294 + _c296
    _c298 = _c145*_c183 + _c153*_c240 + _c192*k_tr + _c207*k_tf + _c208*k_tf + _c209*k_tf
    _c299 = _c7*k_tf
    _c300 = _c137*_c246 + _c137*_c299 + _c151*_c243 + _c203*k_tf + _c222*k_tr + _c224*k_tr
    _c301 = _c16*_c276
    _c302 = _c15*_c275
    _c303 = _c2*_c302
    _c304 = _c268*k_tr
    _c305 = _c16*k_tf
    _c306 = _c282*_c305
    _c307 = _c183*_c240 + _c249*k_tf + _c250*k_tf + _c251*k_tf
    _c308 = _c20*k_tf
    _c309 = _c137*_c308 + _c165*_c275 + _c243*_c246 + _c243*_c299
    _c310 = _c243*_c308
    _c311 = _c289*k_tf
    _c312 = _c16*_c302
    _den = numpy.zeros((9,) + shape)
    _den[0] = _c89
    _den[1] = _c91 + _c97
    _den[2] = _c105 + _c119 + _c121
    _den[3] = _c132 + _c143 + _c150 + _c156 + _c170 + _c175
    _den[4] = 2*_c176 + _c182 + _c185 + _c197 + _c206 + _c221 + _c232
    _den[5] = 2*_c233 + 2*_c236 + 2*_c237 + 2*_c238 + _c245 + _c248 + _c261 + _c272 + _c273 + _c274
    _den[6] = 2*_c277 + 2*_c278 + 2*_c279 + 2*_c280 + 2*_c283 + 2*_c284 + _c286 + _c288 + _c293 + _c297 + _c298 + _c300
    _den[7] = 2*_c301 + 2*_c303 + 2*_c304 + 2*_c306 + _c307 + _c309
    _den[8] = _c310 + _c311 + 2*_c312
    _den = numpy.moveaxis(_den.reshape((9,) + shape), (0,), (-1,))
    return _den


def tf_num(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, m_uf=80.0, m_ur=80.0, k_tf=380000.0, k_tr=380000.0, c_tf=0.0, c_tr=0.0):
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
    _c87 = J_y*m
    _c88 = m_uf*m_ur
    _c89 = _c87*_c88
    _c90 = _c87*m_ur
    _c91 = _c90*c_tf
    _c92 = _c87*m_uf
    _c93 = _c92*c_tr
    _c94 = J_y*_c88
    _c95 = _c88*m
    _c96 = _c7*_c95 + _c9*_c95 + _c90*c_f + _c92*c_r + _c94*c_f + _c94*c_r
    _c97 = _c93 + _c96
    _c98 = _c87*c_tf
    _c99 = _c98*c_tr
    _c100 = c_r*c_tf
    _c101 = J_y*m_ur
    _c102 = m*m_ur
    _c103 = _c102*c_tf
    _c104 = _c100*_c101 + _c100*_c87 + _c103*_c9 + _c90*k_tf
    _c105 = _c104 + _c99
    _c106 = J_y*m_uf
    _c107 = _c106*_c67
    _c108 = m*m_uf
    _c109 = _c108*c_tr
    _c110 = c_f*c_tr
    _c111 = _c106*_c110 + _c109*_c7 + _c110*_c87 + _c92*k_tr
    _c112 = c_f*c_r
    _c113 = J_y*_c112
    _c114 = _c7*c_r
    _c115 = _c9*c_f
    _c116 = _c1*_c2
    _c117 = 2*_c88
    _c118 = _c102*_c115 + _c108*_c114 + _c112*_c87 + _c113*m_uf + _c113*m_ur + _c114*_c88 + _c115*_c88 + _c116*_c117 + _c20*_c95 + _c21*_c95 + _c90*k_f + _c92*k_r + _c94*k_f + _c94*k_r
    _c119 = _c107 + _c109*_c9 + _c111 + _c118
    _c120 = _c101*_c65
    _c121 = _c103*_c7 + _c120
    _c122 = J_y*_c65
    _c123 = _c122*c_tr
    _c124 = _c101*k_tf
    _c125 = _c124*c_f
    _c126 = _c101*c_tf
    _c127 = _c126*k_f
    _c128 = _c123 + _c125 + _c127
    _c129 = _c122*c_r
    _c130 = _c65*_c9
    _c131 = _c129 + _c130*m_ur
    _c132 = _c128 + _c131
    _c133 = J_y*_c67
    _c134 = _c133*c_tf
    _c135 = _c106*k_tr
    _c136 = _c135*c_r
    _c137 = c_tr*k_r
    _c138 = _c106*_c137
    _c139 = _c134 + _c136 + _c138
    _c140 = _c133*c_f
    _c141 = _c67*_c7
    _c142 = _c140 + _c141*m_uf
    _c143 = _c139 + _c142
    _c144 = c_tr*m
    _c145 = _c9*c_tf
    _c146 = _c87*k_tf
    _c147 = _c146*c_tr + _c98*k_tr
    _c148 = _c102*k_tf
    _c149 = _c103*_c21 + _c124*c_r + _c126*k_r + _c146*c_r + _c148*_c9 + _c98*k_r
    _c150 = _c144*_c145 + _c147 + _c149
    _c151 = _c7*c_tf
    _c152 = c_f*k_tr
    _c153 = c_tr*k_f
    _c154 = _c108*k_tr
    _c155 = _c106*_c152 + _c106*_c153 + _c109*_c20 + _c152*_c87 + _c153*_c87 + _c154*_c7
    _c156 = _c144*_c151 + _c155
    _c157 = _c110*_c9
    _c158 = _c1*m_uf
    _c159 = _c158*c_tr
    _c160 = _c159*_c2
    _c161 = c_f*k_r
    _c162 = c_r*k_f
    _c163 = _c7*k_r
    _c164 = _c21*c_f
    _c165 = _c20*c_r
    _c166 = _c9*k_f
    _c167 = _c1*_c16
    _c168 = _c15*_c2
    _c169 = _c101*_c161 + _c101*_c162 + _c102*_c164 + _c102*_c166 + _c106*_c161 + _c106*_c162 + _c108*_c163 + _c108*_c165 + _c117*_c167 + _c117*_c168 + _c161*_c87 + _c162*_c87 + _c163*_c88 + _c164*_c88 + _c165*_c88 + _c166*_c88
    _c170 = _c109*_c21 + _c154*_c9 + _c157*m + _c157*m_uf + 2*_c160 + _c169
    _c171 = _c100*_c7
    _c172 = _c1*c_tf
    _c173 = _c172*_c2
    _c174 = _c173*m_ur
    _c175 = _c103*_c20 + _c148*_c7 + _c171*m + _c171*m_ur + 2*_c174
    _c176 = _c173*c_tr
    _c177 = _c146*k_tr
    _c178 = k_tr*m
    _c179 = _c144*k_tf
    _c180 = _c144*c_tf
    _c181 = _c124*k_r + _c146*k_r + _c148*_c21
    _c182 = _c145*_c178 + _c177 + _c179*_c9 + _c180*_c21 + _c181
    _c183 = k_f*k_tr
    _c184 = _c135*k_f + _c154*_c20 + _c183*_c87
    _c185 = _c151*_c178 + _c179*_c7 + _c180*_c20 + _c184
    _c186 = _c124*k_f
    _c187 = J_y*_c110
    _c188 = J_y*c_tf
    _c189 = _c122*k_tr + _c153*_c188 + _c187*k_tf
    _c190 = _c186 + _c189
    _c191 = k_tf*m_ur
    _c192 = _c21*_c65
    _c193 = k_f*m_ur
    _c194 = J_y*_c100
    _c195 = _c113*k_tf + _c122*k_r + _c194*k_f
    _c196 = _c115*_c191 + _c145*_c193 + _c192*m_ur + _c195
    _c197 = _c130*c_tr + _c190 + _c196
    _c198 = _c135*k_r
    _c199 = _c133*k_tf + _c137*_c188 + _c194*k_tr
    _c200 = _c198 + _c199
    _c201 = k_tr*m_uf
    _c202 = _c7*m_uf
    _c203 = _c20*_c67
    _c204 = _c113*k_tr + _c133*k_f + _c187*k_r
    _c205 = _c114*_c201 + _c137*_c202 + _c203*m_uf + _c204
    _c206 = _c141*c_tf + _c200 + _c205
    _c207 = _c152*_c9
    _c208 = _c110*_c21
    _c209 = _c153*_c9
    _c210 = _c1*_c201
    _c211 = _c2*_c210
    _c212 = _c159*_c16
    _c213 = _c15*m_uf
    _c214 = _c213*c_tr
    _c215 = _c2*_c214
    _c216 = k_f*k_r
    _c217 = _c20*k_r
    _c218 = _c21*k_f
    _c219 = _c15*_c16
    _c220 = _c101*_c216 + _c102*_c218 + _c106*_c216 + _c108*_c217 + _c117*_c219 + _c216*_c87 + _c217*_c88 + _c218*_c88
    _c221 = _c154*_c21 + _c207*m + _c207*m_uf + _c208*m + _c208*m_uf + _c209*m + _c209*m_uf + 2*_c211 + 2*_c212 + 2*_c215 + _c220
    _c222 = _c114*k_tf
    _c223 = _c151*k_r
    _c224 = _c100*_c20
    _c225 = _c1*_c191
    _c226 = _c2*_c225
    _c227 = _c16*_c172
    _c228 = _c227*m_ur
    _c229 = _c2*c_tf
    _c230 = _c15*_c229
    _c231 = _c230*m_ur
    _c232 = _c148*_c20 + _c222*m + _c222*m_ur + _c223*m + _c223*m_ur + _c224*m + _c224*m_ur + 2*_c226 + 2*_c228 + 2*_c231
    _c233 = _c173*k_tr
    _c234 = _c1*k_tf
    _c235 = _c234*c_tr
    _c236 = _c2*_c235
    _c237 = _c227*c_tr
    _c238 = _c230*c_tr
    _c239 = _c178*k_tf
    _c240 = _c21*c_tf
    _c241 = J_y*k_tf
    _c242 = _c241*k_tr
    _c243 = k_r*k_tr
    _c244 = _c137*_c241 + _c188*_c243 + _c242*c_r
    _c245 = _c178*_c240 + _c179*_c21 + _c239*_c9 + _c244
    _c246 = _c20*c_tf
    _c247 = _c152*_c241 + _c153*_c241 + _c183*_c188
    _c248 = _c178*_c246 + _c179*_c20 + _c239*_c7 + _c247
    _c249 = _c152*_c21
    _c250 = _c183*_c9
    _c251 = _c153*_c21
    _c252 = _c16*_c210
    _c253 = _c15*_c201
    _c254 = _c2*_c253
    _c255 = _c16*_c214
    _c256 = _c20*m_uf
    _c257 = J_y*_c161
    _c258 = J_y*k_tr
    _c259 = J_y*_c153*k_r + _c162*_c258 + _c257*k_tr
    _c260 = _c137*_c256 + _c165*_c201 + _c202*_c243 + _c259
    _c261 = _c249*m + _c249*m_uf + _c250*m + _c250*m_uf + _c251*m + _c251*m_uf + 2*_c252 + 2*_c254 + 2*_c255 + _c260
    _c262 = k_tf*m
    _c263 = _c217*c_tf
    _c264 = _c16*_c225
    _c265 = _c15*_c191
    _c266 = _c2*_c265
    _c267 = _c15*c_tf
    _c268 = _c16*_c267
    _c269 = _c268*m_ur
    _c270 = _c162*_c241 + _c188*_c216 + _c257*k_tf
    _c271 = _c164*_c191 + _c166*_c191 + _c193*_c240 + _c270
    _c272 = _c163*_c191 + _c163*_c262 + _c165*_c191 + _c165*_c262 + _c263*m + _c263*m_ur + 2*_c264 + 2*_c266 + 2*_c269 + _c271
    _c273 = _c130*k_tr + _c145*_c153 + _c157*k_tf + _c192*c_tr
    _c274 = _c137*_c151 + _c141*k_tf + _c171*k_tr + _c203*c_tf
    _c275 = k_tf*k_tr
    _c276 = _c1*_c275
    _c277 = _c2*_c276
    _c278 = _c227*k_tr
    _c279 = _c16*_c235
    _c280 = _c230*k_tr
    _c281 = _c2*k_tf
    _c282 = _c15*c_tr
    _c283 = _c281*_c282
    _c284 = _c268*c_tr
    _c285 = _c242*k_r
    _c286 = _c21*_c239 + _c285
    _c287 = _c183*_c241
    _c288 = _c20*_c239 + _c287
    _c289 = _c183*_c21
    _c290 = _c16*_c253
    _c291 = _c216*_c258
    _c292 = _c243*_c256 + _c291
    _c293 = _c289*m + _c289*m_uf + 2*_c290 + _c292
    _c294 = _c16*_c265
    _c295 = _c216*_c241
    _c296 = _c191*_c218 + _c295
    _c297 = _c191*_c217 + _c217*_c262 + 2*_c294 + _c296
    _c298 = _c145*_c183 + _c153*_c240 + _c192*k_tr + _c207*k_tf + _c208*k_tf + _c209*k_tf
    _c299 = _c7*k_tf
    _c300 = _c137*_c246 + _c137*_c299 + _c151*_c243 + _c203*k_tf + _c222*k_tr + _c224*k_tr
    _c301 = _c16*_c276
    _c302 = _c15*_c275
    _c303 = _c2*_c302
    _c304 = _c268*k_tr
    _c305 = _c16*k_tf
    _c306 = _c282*_c305
    _c307 = _c183*_c240 + _c249*k_tf + _c250*k_tf + _c251*k_tf
    _c308 = _c20*k_tf
    _c309 = _c137*_c308 + _c165*_c275 + _c243*_c246 + _c243*_c299
    _c310 = _c243*_c308
    _c311 = _c289*k_tf
    _c312 = _c16*_c302
    _c313 = _c132 + _c174
    _c314 = _c176 + _c197 + _c226 + _c228 + _c231
    _c315 = _c233 + _c236 + _c237 + _c238
    _c316 = _c247 + _c264 + _c266 + _c269 + _c271 + _c273 + _c315
    _c317 = _c277 + _c278 + _c279 + _c280 + _c283 + _c284
    _c318 = _c287 + _c294 + _c296 + _c298 + _c317
    _c319 = _c301 + _c303 + _c304 + _c306
    _c320 = _c307 + _c319
    _c321 = _c311 + _c312
    _c322 = _c143 + _c160
    _c323 = _c176 + _c206 + _c211 + _c212 + _c215
    _c324 = _c244 + _c252 + _c254 + _c255 + _c260 + _c274 + _c315
    _c325 = _c285 + _c290 + _c292 + _c300 + _c317
    _c326 = _c309 + _c319
    _c327 = _c310 + _c312
    _c328 = _c1*_c103
    _c329 = _c1*_c100
    _c330 = _c1*_c180
    _c331 = _c1*_c148
    _c332 = _c103*_c15
    _c333 = _c2*_c65
    _c334 = _c329*m + _c329*m_ur + _c330 + _c331 + _c332 + _c333*m_ur
    _c335 = _c1*c_r
    _c336 = _c191*c_f
    _c337 = _c172*k_r
    _c338 = _c172*_c178
    _c339 = _c16*_c65
    _c340 = _c1*_c179
    _c341 = _c100*_c15
    _c342 = _c15*_c180
    _c343 = _c148*_c15
    _c344 = _c172*_c67 + _c333*c_tr
    _c345 = _c191*_c335 + _c193*_c229 + _c2*_c336 + _c262*_c335 + _c337*m + _c337*m_ur + _c338 + _c339*m_ur + _c340 + _c341*m + _c341*m_ur + _c342 + _c343 + _c344
    _c346 = _c1*k_r
    _c347 = _c1*_c239
    _c348 = _c15*c_r
    _c349 = _c191*k_f
    _c350 = _c267*k_r
    _c351 = _c178*_c267
    _c352 = _c16*c_tf
    _c353 = _c15*_c179
    _c354 = _c110*_c281 + _c137*_c172 + _c153*_c229 + _c234*_c67 + _c267*_c67 + _c329*k_tr + _c333*k_tr + _c339*c_tr
    _c355 = _c16*_c336 + _c191*_c346 + _c191*_c348 + _c193*_c352 + _c2*_c349 + _c262*_c346 + _c262*_c348 + _c347 + _c350*m + _c350*m_ur + _c351 + _c353 + _c354
    _c356 = _c15*k_r
    _c357 = _c15*_c239
    _c358 = _c15*k_tf
    _c359 = _c110*_c305 + _c137*_c234 + _c137*_c267 + _c152*_c281 + _c153*_c281 + _c153*_c352 + _c172*_c243 + _c183*_c229 + _c275*_c335 + _c339*k_tr + _c341*k_tr + _c358*_c67
    _c360 = _c16*_c349 + _c191*_c356 + _c262*_c356 + _c357 + _c359
    _c361 = _c137*_c358 + _c152*_c305 + _c153*_c305 + _c183*_c281 + _c183*_c352 + _c234*_c243 + _c243*_c267 + _c275*_c348
    _c362 = _c183*_c305 + _c243*_c358
    _c363 = _c109*_c2
    _c364 = -_c363
    _c365 = _c110*_c2
    _c366 = _c180*_c2
    _c367 = _c154*_c2
    _c368 = _c109*_c16
    _c369 = -_c158*_c67 - _c365*m - _c365*m_uf - _c366 - _c367 - _c368
    _c370 = _c152*_c2
    _c371 = _c110*_c16
    _c372 = _c178*_c229
    _c373 = _c153*_c2
    _c374 = _c179*_c2
    _c375 = _c16*_c180
    _c376 = _c154*_c16
    _c377 = -_c137*_c158 - _c201*_c335 - _c213*_c67 - _c344 - _c370*m - _c370*m_uf - _c371*m - _c371*m_uf - _c372 - _c373*m - _c373*m_uf - _c374 - _c375 - _c376
    _c378 = _c152*_c16
    _c379 = _c183*_c2
    _c380 = _c2*_c239
    _c381 = _c178*_c352
    _c382 = _c153*_c16
    _c383 = _c16*_c179
    _c384 = -_c137*_c213 - _c158*_c243 - _c201*_c348 - _c354 - _c378*m - _c378*m_uf - _c379*m - _c379*m_uf - _c380 - _c381 - _c382*m - _c382*m_uf - _c383
    _c385 = _c16*_c183
    _c386 = _c16*_c239
    _c387 = -_c213*_c243 - _c359 - _c385*m - _c385*m_uf - _c386
    _c388 = -_c361
    _c389 = -_c362
    _c390 = -_c89
    _num = numpy.zeros((144,) + shape)
    _num[2] = _c120
    _num[3] = _c313
    _num[4] = _c314
    _num[5] = _c316
    _num[6] = _c318
    _num[7] = _c320
    _num[8] = _c321
    _num[11] = _c107
    _num[12] = _c322
    _num[13] = _c323
    _num[14] = _c324
    _num[15] = _c325
    _num[16] = _c326
    _num[17] = _c327
    _num[20] = _c328
    _num[21] = _c334
    _num[22] = _c345
    _num[23] = _c355
    _num[24] = _c360
    _num[25] = _c361
    _num[26] = _c362
    _num[29] = _c364
    _num[30] = _c369
    _num[31] = _c377
    _num[32] = _c384
    _num[33] = _c387
    _num[34] = _c388
    _num[35] = _c389
    _num[37] = -_c91
    _num[38] = -_c105
    _num[39] = -_c134 - _c150
    _num[40] = -_c182 - _c199
    _num[41] = -_c245
    _num[42] = -_c286
    _num[47] = _c107 - _c363*a
    _num[48] = _c139 - _c366*a - _c367*a - _c368*a
    _num[49] = _c200 - _c372*a - _c374*a - _c375*a - _c376*a
    _num[50] = _c244 - _c380*a - _c381*a - _c383*a
    _num[51] = _c285 - _c386*a
    _num[56] = _c120 - _c328*b
    _num[57] = _c128 - _c330*b - _c331*b - _c332*b
    _num[58] = _c190 - _c338*b - _c340*b - _c342*b - _c343*b
    _num[59] = _c247 - _c347*b - _c351*b - _c353*b
    _num[60] = _c287 - _c357*b
    _num[64] = -_c93
    _num[65] = -_c111 - _c99
    _num[66] = -_c123 - _c147 - _c156
    _num[67] = -_c177 - _c185 - _c189
    _num[68] = -_c248
    _num[69] = -_c288
    _num[72] = _c390
    _num[73] = -_c97
    _num[74] = -_c119
    _num[75] = -_c136 - _c138 - _c142 - _c155 - _c170
    _num[76] = -_c184 - _c198 - _c205 - _c221
    _num[77] = -_c261
    _num[78] = -_c293
    _num[84] = -_c116*_c144 + _c140
    _num[85] = -_c116*_c178 - _c144*_c167 - _c144*_c168 + _c204
    _num[86] = -_c144*_c219 - _c167*_c178 - _c168*_c178 + _c259
    _num[87] = -_c178*_c219 + _c291
    _num[93] = _c129 - _c173*m
    _num[94] = -_c116*_c262 + _c195 - _c227*m - _c230*m
    _num[95] = -_c167*_c262 - _c168*_c262 - _c268*m + _c270
    _num[96] = -_c219*_c262 + _c295
    _num[99] = _c390
    _num[100] = -_c91 - _c96
    _num[101] = -_c104 - _c118 - _c121
    _num[102] = -_c125 - _c127 - _c131 - _c149 - _c169 - _c175
    _num[103] = -_c181 - _c186 - _c196 - _c220 - _c232
    _num[104] = -_c272
    _num[105] = -_c297
    _num[108] = _c120
    _num[109] = _c313
    _num[110] = _c314
    _num[111] = _c316
    _num[112] = _c318
    _num[113] = _c320
    _num[114] = _c321
    _num[117] = _c107
    _num[118] = _c322
    _num[119] = _c323
    _num[120] = _c324
    _num[121] = _c325
    _num[122] = _c326
    _num[123] = _c327
    _num[126] = _c328
    _num[127] = _c334
    _num[128] = _c345
    _num[129] = _c355
    _num[130] = _c360
    _num[131] = _c361
    _num[132] = _c362
    _num[135] = _c364
    _num[136] = _c369
    _num[137] = _c377
    _num[138] = _c384
    _num[139] = _c387
    _num[140] = _c388
    _num[141] = _c389
    _num = numpy.moveaxis(_num.reshape((8, 2, 9) + shape), (0, 1, 2), (-3, -2, -1))
    return _num
