# symveh-generated: written by `symveh generate` from bicycle.py; do not edit by hand.
# model-sha256: b34a10d1943ac4f8dd842877731402fff737ddf7582c595982b21f6cce417140
# sympy-version: 1.14.0
# symveh-version: 0.1.0
# body-sha256: 68c8cb8cbfa036b32f7f14780b9c7babac825706af79944646ad66befd3b9fd4
"""Generated numeric code for the model 'bicycle': Bicycle (single-track) handling model: sideslip and yaw at constant speed.

Plain numpy, vectorized over parameter arrays: every argument broadcasts,
and every matrix comes back with its axes last, shape (..., rows, cols).
"""

import math

import numpy

MODEL = 'bicycle'
PARAMETERS = ('m', 'I_z', 'a', 'b', 'C_F', 'C_R', 'V')
UNITS = {'m': 'kg', 'I_z': 'kg*m**2', 'a': 'm', 'b': 'm', 'C_F': 'N/rad', 'C_R': 'N/rad', 'V': 'm/s'}
DEFAULTS = {'m': 1528.68, 'I_z': 6022.36, 'a': 1.482, 'b': 1.078, 'C_F': -34377.46770784939, 'C_R': -34377.46770784939, 'V': 20.0}
COORDINATES = ('y', 'psi')
INPUTS = ('delta', 'F_y', 'M_z')
OUTPUTS = ('beta', 'r', 'a_y', 'curvature', 'alpha_f', 'alpha_r', 'F_yf', 'F_yr')
INTERNAL_STATES = ()
STATES = ('y', 'psi', 'y_dot', 'psi_dot')
NONLINEAR_STATES = ('y', 'psi', 'y_dot', 'psi_dot')
FORMS = 'agree'
FORMS_DETAIL = 'Newton and Lagrange forms agree for every coordinate.'
NUM_DEGREE = ((3, 3, 2), (3, 2, 3), (4, 4, 3), (3, 2, 3), (4, 3, 3), (3, 3, 3), (4, 3, 3), (3, 3, 3))
OPERATING_POINT = 'closed form'



class EquilibriumError(RuntimeError):
    """No static equilibrium the model can rest in, for some parameter set."""

def mass_matrix(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Mass matrix M of the linear model.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _M = numpy.zeros((4,) + shape)
    _M[0] = m
    _M[3] = I_z
    _M = numpy.moveaxis(_M.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _M


def damping_matrix(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Damping matrix C of the linear model.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _c0 = V**(-1.0)
    _c1 = C_F*_c0
    _c2 = C_R*_c0
    _c3 = _c1 + _c2
    _c5 = _c1*a
    _c6 = _c2*b
    _c7 = -_c6
    _c8 = _c5 + _c7
    _c9 = -_c8
    _c10 = a**2
    _c11 = _c1*_c10
    _c12 = b**2
    _c13 = _c12*_c2
    _c14 = _c11 + _c13
    _C = numpy.zeros((4,) + shape)
    numpy.negative(_c3, out=_C[0:1])
    _C[1] = _c9
    _C[2] = _c9
    numpy.negative(_c14, out=_C[3:4])
    _C = numpy.moveaxis(_C.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _C


def stiffness_matrix(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Stiffness matrix K of the linear model.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    K : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _c17 = C_F*a
    _c18 = C_R*b
    _K = numpy.zeros((4,) + shape)
    numpy.add(C_F, C_R, out=_K[1:2])
    numpy.add(_c17, -_c18, out=_K[3:4])
    _K = numpy.moveaxis(_K.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _K


def input_matrix(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Input matrix B0 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 2, 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _c17 = C_F*a
    _B0 = numpy.zeros((6,) + shape)
    numpy.negative(C_F, out=_B0[0:1])
    _B0[1] = 1
    numpy.negative(_c17, out=_B0[3:4])
    _B0[5] = 1
    _B0 = numpy.moveaxis(_B0.reshape((2, 3) + shape), (0, 1), (-2, -1))
    return _B0


def input_rate_matrix(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Input-rate matrix B1 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B1 : numpy.ndarray, shape (..., 2, 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _B1 = numpy.zeros((6,) + shape)
    _B1 = numpy.moveaxis(_B1.reshape((2, 3) + shape), (0, 1), (-2, -1))
    return _B1


def state_coupling_matrix(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Coupling Kw of the internal states into the coordinates' equations.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Kw : numpy.ndarray, shape (..., 2, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _Kw = numpy.zeros((0,) + shape)
    _Kw = numpy.moveaxis(_Kw.reshape((2, 0) + shape), (0, 1), (-2, -1))
    return _Kw


def state_rate_matrix(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Rate matrix E of the internal states' first-order equations.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    E : numpy.ndarray, shape (..., 0, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _E = numpy.zeros((0,) + shape)
    _E = numpy.moveaxis(_E.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _E


def state_coordinate_matrix(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Coordinate matrix Gq of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gq : numpy.ndarray, shape (..., 0, 2)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _Gq = numpy.zeros((0,) + shape)
    _Gq = numpy.moveaxis(_Gq.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Gq


def state_velocity_matrix(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Velocity matrix Gv of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gv : numpy.ndarray, shape (..., 0, 2)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _Gv = numpy.zeros((0,) + shape)
    _Gv = numpy.moveaxis(_Gv.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Gv


def state_self_matrix(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Matrix Gw of the internal states in their own equations.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gw : numpy.ndarray, shape (..., 0, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _Gw = numpy.zeros((0,) + shape)
    _Gw = numpy.moveaxis(_Gw.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _Gw


def state_equation_input_matrix(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Input matrix Hu of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Hu : numpy.ndarray, shape (..., 0, 3)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _Hu = numpy.zeros((0,) + shape)
    _Hu = numpy.moveaxis(_Hu.reshape((0, 3) + shape), (0, 1), (-2, -1))
    return _Hu


def state_equation_input_rate_matrix(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Input-rate matrix Hd of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Hd : numpy.ndarray, shape (..., 0, 3)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _Hd = numpy.zeros((0,) + shape)
    _Hd = numpy.moveaxis(_Hd.reshape((0, 3) + shape), (0, 1), (-2, -1))
    return _Hd


def internal_states_at_rest(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """The internal states at the static equilibrium (the linear model's operating point).

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    w : numpy.ndarray, shape (..., 0)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _w = numpy.zeros((0,) + shape)
    _w = numpy.moveaxis(_w.reshape((0,) + shape), (0,), (-1,))
    return _w


def state_matrix(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """State matrix A of x' = A x + B u.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 4, 4)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _c0 = V**(-1.0)
    _c10 = a**2
    _c12 = b**2
    _c16 = C_F + C_R
    _c17 = C_F*a
    _c18 = C_R*b
    _c19 = _c17 - _c18
    _c22 = m**(-1.0)
    _c23 = _c16*_c22
    _c25 = -_c16
    _c26 = _c22*_c25
    _c28 = -_c19
    _c30 = I_z**(-1.0)
    _c32 = _c28*_c30
    _c34 = C_F*_c10
    _c35 = C_R*_c12
    _c36 = -_c34 - _c35
    _c37 = _c0*_c36
    _A = numpy.zeros((16,) + shape)
    _A[2] = 1
    _A[7] = 1
    numpy.negative(_c23, out=_A[9:10])
    numpy.multiply(-_c0, _c26, out=_A[10:11])
    numpy.multiply(-_c0*_c22, _c28, out=_A[11:12])
    numpy.multiply(-_c19, _c30, out=_A[13:14])
    numpy.multiply(-_c0, _c32, out=_A[14:15])
    numpy.multiply(-_c30, _c37, out=_A[15:16])
    _A = numpy.moveaxis(_A.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _A


def state_input_matrix(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Input matrix B of x' = A x + B u.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B : numpy.ndarray, shape (..., 4, 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _c17 = C_F*a
    _c22 = m**(-1.0)
    _c30 = I_z**(-1.0)
    _B = numpy.zeros((12,) + shape)
    numpy.multiply(-_c22, C_F, out=_B[6:7])
    _B[7] = _c22
    numpy.multiply(-_c17, _c30, out=_B[9:10])
    _B[11] = _c30
    _B = numpy.moveaxis(_B.reshape((4, 3) + shape), (0, 1), (-2, -1))
    return _B


def output_matrix(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Output matrix C of y = C x + D u.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 8, 4)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _c0 = V**(-1.0)
    _c1 = C_F*_c0
    _c2 = C_R*_c0
    _c6 = _c2*b
    _c16 = C_F + C_R
    _c17 = C_F*a
    _c18 = C_R*b
    _c19 = _c17 - _c18
    _c22 = m**(-1.0)
    _c23 = _c16*_c22
    _c25 = -_c16
    _c42 = _c0*_c19
    _c45 = _c0*b
    _C = numpy.zeros((32,) + shape)
    _C[1] = -1
    _C[2] = _c0
    _C[7] = 1
    numpy.multiply(_c22, _c25, out=_C[9:10])
    numpy.multiply(_c0, _c23, out=_C[10:11])
    numpy.multiply(_c22, _c42, out=_C[11:12])
    _C[15] = _c0
    _C[17] = -1
    _C[18] = _c0
    numpy.multiply(_c0, a, out=_C[19:20])
    _C[21] = -1
    _C[22] = _c0
    numpy.negative(_c45, out=_C[23:24])
    numpy.negative(C_F, out=_C[25:26])
    _C[26] = _c1
    numpy.multiply(_c1, a, out=_C[27:28])
    numpy.negative(C_R, out=_C[29:30])
    _C[30] = _c2
    numpy.negative(_c6, out=_C[31:32])
    _C = numpy.moveaxis(_C.reshape((8, 4) + shape), (0, 1), (-2, -1))
    return _C


def feedthrough_matrix(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Feedthrough matrix D of y = C x + D u.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    D : numpy.ndarray, shape (..., 8, 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _c22 = m**(-1.0)
    _D = numpy.zeros((24,) + shape)
    numpy.multiply(-_c22, C_F, out=_D[6:7])
    _D[7] = _c22
    _D[12] = -1
    numpy.negative(C_F, out=_D[18:19])
    _D = numpy.moveaxis(_D.reshape((8, 3) + shape), (0, 1), (-2, -1))
    return _D


def state_space(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """State space A, B, C, D in one call (shared subexpressions computed once).

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 4, 4)
    B : numpy.ndarray, shape (..., 4, 3)
    C : numpy.ndarray, shape (..., 8, 4)
    D : numpy.ndarray, shape (..., 8, 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _c0 = V**(-1.0)
    _c1 = C_F*_c0
    _c2 = C_R*_c0
    _c6 = _c2*b
    _c10 = a**2
    _c12 = b**2
    _c16 = C_F + C_R
    _c17 = C_F*a
    _c18 = C_R*b
    _c19 = _c17 - _c18
    _c20 = -C_F
    _c22 = m**(-1.0)
    _c23 = _c16*_c22
    _c25 = -_c16
    _c26 = _c22*_c25
    _c28 = -_c19
    _c30 = I_z**(-1.0)
    _c32 = _c28*_c30
    _c34 = C_F*_c10
    _c35 = C_R*_c12
    _c36 = -_c34 - _c35
    _c37 = _c0*_c36
    _c39 = -C_F*_c22
    _c42 = _c0*_c19
    _c45 = _c0*b
    _A = numpy.zeros((16,) + shape)
    _A[2] = 1
    _A[7] = 1
    numpy.negative(_c23, out=_A[9:10])
    numpy.multiply(-_c0, _c26, out=_A[10:11])
    numpy.multiply(-_c0*_c22, _c28, out=_A[11:12])
    numpy.multiply(-_c19, _c30, out=_A[13:14])
    numpy.multiply(-_c0, _c32, out=_A[14:15])
    numpy.multiply(-_c30, _c37, out=_A[15:16])
    _A = numpy.moveaxis(_A.reshape((4, 4) + shape), (0, 1), (-2, -1))
    _B = numpy.zeros((12,) + shape)
    _B[6] = _c39
    _B[7] = _c22
    numpy.multiply(-_c17, _c30, out=_B[9:10])
    _B[11] = _c30
    _B = numpy.moveaxis(_B.reshape((4, 3) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((32,) + shape)
    _C[1] = -1
    _C[2] = _c0
    _C[7] = 1
    _C[9] = _c26
    numpy.multiply(_c0, _c23, out=_C[10:11])
    numpy.multiply(_c22, _c42, out=_C[11:12])
    _C[15] = _c0
    _C[17] = -1
    _C[18] = _c0
    numpy.multiply(_c0, a, out=_C[19:20])
    _C[21] = -1
    _C[22] = _c0
    numpy.negative(_c45, out=_C[23:24])
    _C[25] = _c20
    _C[26] = _c1
    numpy.multiply(_c1, a, out=_C[27:28])
    numpy.negative(C_R, out=_C[29:30])
    _C[30] = _c2
    numpy.negative(_c6, out=_C[31:32])
    _C = numpy.moveaxis(_C.reshape((8, 4) + shape), (0, 1), (-2, -1))
    _D = numpy.zeros((24,) + shape)
    _D[6] = _c39
    _D[7] = _c22
    _D[12] = -1
    _D[18] = _c20
    _D = numpy.moveaxis(_D.reshape((8, 3) + shape), (0, 1), (-2, -1))
    return _A, _B, _C, _D


def rhs(state, inputs, input_rates, *, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0):
    """Nonlinear right-hand side x' = F(x, u, u') with x = [q, q'] (Newton form).

    Parameters
    ----------
    state : array_like, shape (..., 4)
        [y, psi, y_dot, psi_dot] (SI)
    inputs : array_like, shape (..., 3)
        [delta [rad], F_y [N], M_z [N*m]]
    input_rates : array_like, shape (..., 3)
        time derivatives of the inputs, same order
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]

    Returns
    -------
    xdot : numpy.ndarray, shape (..., 4)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    y = state[..., 0]
    psi = state[..., 1]
    y__dot = state[..., 2]
    psi__dot = state[..., 3]
    delta = inputs[..., 0]
    F_y = inputs[..., 1]
    M_z = inputs[..., 2]
    delta__dot = input_rates[..., 0]
    F_y__dot = input_rates[..., 1]
    M_z__dot = input_rates[..., 2]
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V), numpy.shape(y), numpy.shape(psi), numpy.shape(y__dot), numpy.shape(psi__dot), numpy.shape(delta), numpy.shape(F_y), numpy.shape(M_z), numpy.shape(delta__dot), numpy.shape(F_y__dot), numpy.shape(M_z__dot))
    _c0 = V**(-1.0)
    _c1 = C_F*_c0
    _c2 = C_R*_c0
    _c5 = _c1*a
    _c6 = _c2*b
    _c10 = a**2
    _c11 = _c1*_c10
    _c12 = b**2
    _c13 = _c12*_c2
    _c17 = C_F*a
    _c18 = C_R*b
    _c22 = m**(-1.0)
    _c30 = I_z**(-1.0)
    _xdot = numpy.zeros((4,) + shape)
    _xdot[0] = y__dot
    _xdot[1] = psi__dot
    numpy.multiply(_c22, C_F*_c0*a*psi__dot + C_F*_c0*y__dot - C_F*delta - C_F*psi + C_R*_c0*y__dot - C_R*psi + F_y - _c6*psi__dot, out=_xdot[2:3])
    numpy.multiply(_c30, M_z + _c11*psi__dot + _c13*psi__dot - _c17*delta - _c17*psi + _c18*psi + _c5*y__dot - _c6*y__dot, out=_xdot[3:4])
    _xdot = numpy.moveaxis(_xdot.reshape((4,) + shape), (0,), (-1,))
    return _xdot


def rhs_jacobian(state, inputs, input_rates, *, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0):
    """Jacobian dF/dx of the nonlinear right-hand side.

    Parameters
    ----------
    state : array_like, shape (..., 4)
        [y, psi, y_dot, psi_dot] (SI)
    inputs : array_like, shape (..., 3)
        [delta [rad], F_y [N], M_z [N*m]]
    input_rates : array_like, shape (..., 3)
        time derivatives of the inputs, same order
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]

    Returns
    -------
    jacobian : numpy.ndarray, shape (..., 4, 4)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    y = state[..., 0]
    psi = state[..., 1]
    y__dot = state[..., 2]
    psi__dot = state[..., 3]
    delta = inputs[..., 0]
    F_y = inputs[..., 1]
    M_z = inputs[..., 2]
    delta__dot = input_rates[..., 0]
    F_y__dot = input_rates[..., 1]
    M_z__dot = input_rates[..., 2]
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V), numpy.shape(y), numpy.shape(psi), numpy.shape(y__dot), numpy.shape(psi__dot), numpy.shape(delta), numpy.shape(F_y), numpy.shape(M_z), numpy.shape(delta__dot), numpy.shape(F_y__dot), numpy.shape(M_z__dot))
    _c0 = V**(-1.0)
    _c1 = C_F*_c0
    _c2 = C_R*_c0
    _c3 = _c1 + _c2
    _c5 = _c1*a
    _c6 = _c2*b
    _c7 = -_c6
    _c8 = _c5 + _c7
    _c10 = a**2
    _c11 = _c1*_c10
    _c12 = b**2
    _c13 = _c12*_c2
    _c14 = _c11 + _c13
    _c16 = C_F + C_R
    _c17 = C_F*a
    _c18 = C_R*b
    _c19 = _c17 - _c18
    _c22 = m**(-1.0)
    _c25 = -_c16
    _c28 = -_c19
    _c30 = I_z**(-1.0)
    _jacobian = numpy.zeros((16,) + shape)
    _jacobian[2] = 1
    _jacobian[7] = 1
    numpy.multiply(_c22, _c25, out=_jacobian[9:10])
    numpy.multiply(_c22, _c3, out=_jacobian[10:11])
    numpy.multiply(_c22, _c8, out=_jacobian[11:12])
    numpy.multiply(_c28, _c30, out=_jacobian[13:14])
    numpy.multiply(_c30, _c8, out=_jacobian[14:15])
    numpy.multiply(_c14, _c30, out=_jacobian[15:16])
    _jacobian = numpy.moveaxis(_jacobian.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _jacobian


def outputs(state, inputs, input_rates, *, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0):
    """Outputs y(x, u, u') of the nonlinear model (absolute values, q'' from rhs).

    Parameters
    ----------
    state : array_like, shape (..., 4)
        [y, psi, y_dot, psi_dot] (SI)
    inputs : array_like, shape (..., 3)
        [delta [rad], F_y [N], M_z [N*m]]
    input_rates : array_like, shape (..., 3)
        time derivatives of the inputs, same order
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]

    Returns
    -------
    y : numpy.ndarray, shape (..., 8)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    y = state[..., 0]
    psi = state[..., 1]
    y__dot = state[..., 2]
    psi__dot = state[..., 3]
    delta = inputs[..., 0]
    F_y = inputs[..., 1]
    M_z = inputs[..., 2]
    delta__dot = input_rates[..., 0]
    F_y__dot = input_rates[..., 1]
    M_z__dot = input_rates[..., 2]
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V), numpy.shape(y), numpy.shape(psi), numpy.shape(y__dot), numpy.shape(psi__dot), numpy.shape(delta), numpy.shape(F_y), numpy.shape(M_z), numpy.shape(delta__dot), numpy.shape(F_y__dot), numpy.shape(M_z__dot))
    _c0 = V**(-1.0)
    _c2 = C_R*_c0
    _c6 = _c2*b
    _c22 = m**(-1.0)
    _c45 = _c0*b
    _c49 = -_c0*y__dot + psi
    _c50 = _c0*a*psi__dot - _c49 - delta
    _c51 = -_c45*psi__dot - _c49
    _y = numpy.zeros((8,) + shape)
    numpy.negative(_c49, out=_y[0:1])
    _y[1] = psi__dot
    numpy.multiply(_c22, C_F*_c0*a*psi__dot + C_F*_c0*y__dot - C_F*delta - C_F*psi + C_R*_c0*y__dot - C_R*psi + F_y - _c6*psi__dot, out=_y[2:3])
    numpy.multiply(_c0, psi__dot, out=_y[3:4])
    _y[4] = _c50
    _y[5] = _c51
    numpy.multiply(_c50, C_F, out=_y[6:7])
    numpy.multiply(_c51, C_R, out=_y[7:8])
    _y = numpy.moveaxis(_y.reshape((8,) + shape), (0,), (-1,))
    return _y


def static_equilibrium(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0):
    """Static equilibrium: the coordinates (then the internal states) at rest (closed form).

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]

    Returns
    -------
    coordinates : numpy.ndarray, shape (..., 2)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _coordinates = numpy.zeros((2,) + shape)
    _coordinates = numpy.moveaxis(_coordinates.reshape((2,) + shape), (0,), (-1,))
    return _coordinates


def tf_den(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Denominator det(M s^2 + C s + K), highest power of s first.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    den : numpy.ndarray, shape (..., 5)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _c0 = V**(-1.0)
    _c10 = a**2
    _c12 = b**2
    _c17 = C_F*a
    _c18 = C_R*b
    _c34 = C_F*_c10
    _c35 = C_R*_c12
    _c53 = C_F*I_z
    _c54 = _c35*m
    _c55 = C_R*I_z + _c54
    _c56 = V**2
    _c57 = _c56**(-1.0)
    _c58 = C_R*_c34
    _c59 = C_F*_c35
    _c60 = _c17*_c18
    _c61 = _c56*m
    _c62 = _c17*_c61
    _den = numpy.zeros((5,) + shape)
    numpy.multiply(I_z, m, out=_den[0:1])
    numpy.multiply(_c0, -_c34*m - _c53 - _c55, out=_den[1:2])
    numpy.multiply(_c57, -_c18*_c61 + _c58 + _c59 + 2*_c60 + _c62, out=_den[2:3])
    _den = numpy.moveaxis(_den.reshape((5,) + shape), (0,), (-1,))
    return _den


def tf_num(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Numerators of every output/input pair, highest power first, zero-padded to the denominator's length.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    num : numpy.ndarray, shape (..., 8, 3, 5)

    Index as num[..., OUTPUTS.index(y), INPUTS.index(u), :].
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _c0 = V**(-1.0)
    _c1 = C_F*_c0
    _c2 = C_R*_c0
    _c5 = _c1*a
    _c6 = _c2*b
    _c10 = a**2
    _c12 = b**2
    _c16 = C_F + C_R
    _c17 = C_F*a
    _c18 = C_R*b
    _c19 = _c17 - _c18
    _c21 = -_c17
    _c25 = -_c16
    _c34 = C_F*_c10
    _c35 = C_R*_c12
    _c36 = -_c34 - _c35
    _c42 = _c0*_c19
    _c44 = _c0*a
    _c45 = _c0*b
    _c52 = I_z*m
    _c53 = C_F*I_z
    _c54 = _c35*m
    _c55 = C_R*I_z + _c54
    _c56 = V**2
    _c57 = _c56**(-1.0)
    _c58 = C_R*_c34
    _c59 = C_F*_c35
    _c60 = _c17*_c18
    _c61 = _c56*m
    _c62 = _c17*_c61
    _c63 = I_z*_c1
    _c64 = _c59 + _c60
    _c65 = I_z*_c0
    _c66 = _c18 + _c61
    _c67 = _c17*m
    _c68 = C_F*_c18
    _c69 = C_R*_c17 + _c68
    _c70 = _c5*m
    _c71 = C_R*_c53
    _num = numpy.zeros((120,) + shape)
    numpy.negative(_c63, out=_num[1:2])
    numpy.multiply(_c57, _c62 + _c64, out=_num[2:3])
    _num[6] = _c65
    numpy.multiply(_c36, _c57, out=_num[7:8])
    numpy.multiply(_c57, -_c21 - _c66, out=_num[12:13])
    numpy.negative(_c67, out=_num[16:17])
    numpy.multiply(_c0, _c69, out=_num[17:18])
    _num[22] = _c42
    _num[26] = m
    numpy.multiply(_c0, _c25, out=_num[27:28])
    numpy.negative(_c53, out=_num[30:31])
    numpy.multiply(_c0, _c64, out=_num[31:32])
    _num[32] = _c69
    _num[35] = I_z
    numpy.multiply(_c0, _c36, out=_num[36:37])
    _num[37] = _c19
    _num[41] = _c42
    _num[42] = _c25
    numpy.negative(_c70, out=_num[46:47])
    numpy.multiply(_c57, _c69, out=_num[47:48])
    numpy.multiply(_c19, _c57, out=_num[52:53])
    numpy.multiply(_c0, m, out=_num[56:57])
    numpy.multiply(_c25, _c57, out=_num[57:58])
    numpy.negative(_c52, out=_num[60:61])
    numpy.multiply(_c0, _c55, out=_num[61:62])
    numpy.multiply(_c18, m, out=_num[62:63])
    _num[66] = _c65
    numpy.multiply(_c57, -_c18*a - _c35, out=_num[67:68])
    numpy.multiply(_c44, m, out=_num[71:72])
    numpy.multiply(_c57, -C_R*a - _c66, out=_num[72:73])
    numpy.multiply(_c0, C_F*a*b*m - _c53, out=_num[76:77])
    _num[77] = _c67
    _num[81] = _c65
    numpy.multiply(_c57, -_c17*b - _c34, out=_num[82:83])
    numpy.multiply(-_c45, m, out=_num[86:87])
    numpy.multiply(_c57, C_F*b + _c17 - _c61, out=_num[87:88])
    numpy.multiply(-_c52, C_F, out=_num[90:91])
    numpy.multiply(_c0, C_F*_c54 + _c71, out=_num[91:92])
    numpy.multiply(_c68, m, out=_num[92:93])
    _num[96] = _c63
    numpy.multiply(-_c57, _c64, out=_num[97:98])
    _num[101] = _c70
    numpy.multiply(_c57, -C_F*_c61 - _c69, out=_num[102:103])
    numpy.multiply(_c0, C_F*C_R*a*b*m - _c71, out=_num[106:107])
    numpy.multiply(_c67, C_R, out=_num[107:108])
    numpy.multiply(_c2, I_z, out=_num[111:112])
    numpy.multiply(_c57, -_c58 - _c60, out=_num[112:113])
    numpy.multiply(-_c6, m, out=_num[116:117])
    numpy.multiply(_c57, -C_R*_c61 + _c69, out=_num[117:118])
    _num = numpy.moveaxis(_num.reshape((8, 3, 5) + shape), (0, 1, 2), (-3, -2, -1))
    return _num


def impedance_matrices(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Matrices of Z(s) = M s^2 + C s + K of the coordinates and internal states [q; w]: M = diag(M, 0), C = [[C, 0], [-Gv, E]], K = [[K, Kw], [-Gq, -Gw]].

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 2, 2)
    C : numpy.ndarray, shape (..., 2, 2)
    K : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _c0 = V**(-1.0)
    _c1 = C_F*_c0
    _c2 = C_R*_c0
    _c3 = _c1 + _c2
    _c5 = _c1*a
    _c6 = _c2*b
    _c7 = -_c6
    _c8 = _c5 + _c7
    _c9 = -_c8
    _c10 = a**2
    _c11 = _c1*_c10
    _c12 = b**2
    _c13 = _c12*_c2
    _c14 = _c11 + _c13
    _c17 = C_F*a
    _c18 = C_R*b
    _M = numpy.zeros((4,) + shape)
    _M[0] = m
    _M[3] = I_z
    _M = numpy.moveaxis(_M.reshape((2, 2) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((4,) + shape)
    numpy.negative(_c3, out=_C[0:1])
    _C[1] = _c9
    _C[2] = _c9
    numpy.negative(_c14, out=_C[3:4])
    _C = numpy.moveaxis(_C.reshape((2, 2) + shape), (0, 1), (-2, -1))
    _K = numpy.zeros((4,) + shape)
    numpy.add(C_F, C_R, out=_K[1:2])
    numpy.add(_c17, -_c18, out=_K[3:4])
    _K = numpy.moveaxis(_K.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _M, _C, _K


def impedance_input_matrices(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Input matrices [B0; Hu] and [B1; Hd] of the coordinates and internal states [q; w].

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 2, 3)
    B1 : numpy.ndarray, shape (..., 2, 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _c17 = C_F*a
    _B0 = numpy.zeros((6,) + shape)
    numpy.negative(C_F, out=_B0[0:1])
    _B0[1] = 1
    numpy.negative(_c17, out=_B0[3:4])
    _B0[5] = 1
    _B0 = numpy.moveaxis(_B0.reshape((2, 3) + shape), (0, 1), (-2, -1))
    _B1 = numpy.zeros((6,) + shape)
    _B1 = numpy.moveaxis(_B1.reshape((2, 3) + shape), (0, 1), (-2, -1))
    return _B0, _B1


def output_maps(*, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Output maps of y = Cq x + Cv x' + Ca x'' + Du u + Dd u' over x = [q; w] (used for the transfer functions).

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Cq : numpy.ndarray, shape (..., 8, 2)
    Cv : numpy.ndarray, shape (..., 8, 2)
    Ca : numpy.ndarray, shape (..., 8, 2)
    Du : numpy.ndarray, shape (..., 8, 3)
    Dd : numpy.ndarray, shape (..., 8, 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    C_F = numpy.asarray(C_F, dtype=float)
    C_R = numpy.asarray(C_R, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(a), numpy.shape(b), numpy.shape(C_F), numpy.shape(C_R), numpy.shape(V))
    _c0 = V**(-1.0)
    _c1 = C_F*_c0
    _c2 = C_R*_c0
    _c6 = _c2*b
    _c20 = -C_F
    _c45 = _c0*b
    _Cq = numpy.zeros((16,) + shape)
    _Cq[1] = -1
    _Cq[9] = -1
    _Cq[11] = -1
    _Cq[13] = _c20
    numpy.negative(C_R, out=_Cq[15:16])
    _Cq = numpy.moveaxis(_Cq.reshape((8, 2) + shape), (0, 1), (-2, -1))
    _Cv = numpy.zeros((16,) + shape)
    _Cv[0] = _c0
    _Cv[3] = 1
    _Cv[7] = _c0
    _Cv[8] = _c0
    numpy.multiply(_c0, a, out=_Cv[9:10])
    _Cv[10] = _c0
    numpy.negative(_c45, out=_Cv[11:12])
    _Cv[12] = _c1
    numpy.multiply(_c1, a, out=_Cv[13:14])
    _Cv[14] = _c2
    numpy.negative(_c6, out=_Cv[15:16])
    _Cv = numpy.moveaxis(_Cv.reshape((8, 2) + shape), (0, 1), (-2, -1))
    _Ca = numpy.zeros((16,) + shape)
    _Ca[4] = 1
    _Ca = numpy.moveaxis(_Ca.reshape((8, 2) + shape), (0, 1), (-2, -1))
    _Du = numpy.zeros((24,) + shape)
    _Du[12] = -1
    _Du[18] = _c20
    _Du = numpy.moveaxis(_Du.reshape((8, 3) + shape), (0, 1), (-2, -1))
    _Dd = numpy.zeros((24,) + shape)
    _Dd = numpy.moveaxis(_Dd.reshape((8, 3) + shape), (0, 1), (-2, -1))
    return _Cq, _Cv, _Ca, _Du, _Dd



def static_residual(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'bicycle' has its static equilibrium in closed form, so it has no static_residual; call static_equilibrium() for the operating point.")


def static_jacobian(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'bicycle' has its static equilibrium in closed form, so it has no static_jacobian; call static_equilibrium() for the operating point.")


def rhs_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m = params[_i, 0]
        I_z = params[_i, 1]
        a = params[_i, 2]
        b = params[_i, 3]
        C_F = params[_i, 4]
        C_R = params[_i, 5]
        V = params[_i, 6]
        psi = state[_i, 1]
        y__dot = state[_i, 2]
        psi__dot = state[_i, 3]
        delta = inputs[_i, 0]
        F_y = inputs[_i, 1]
        M_z = inputs[_i, 2]
        _c0 = 1/V
        _c1 = C_F*_c0
        _c2 = C_R*_c0
        _c5 = _c1*a
        _c6 = _c2*b
        _c10 = a**2
        _c11 = _c1*_c10
        _c12 = b**2
        _c13 = _c12*_c2
        _c17 = C_F*a
        _c18 = C_R*b
        _c22 = 1/m
        _c30 = 1/I_z
        _c48 = _c22*(C_F*_c0*a*psi__dot + C_F*_c0*y__dot - C_F*delta - C_F*psi + C_R*_c0*y__dot - C_R*psi + F_y - _c6*psi__dot)
        out[_i, 0] = y__dot
        out[_i, 1] = psi__dot
        out[_i, 2] = _c48
        out[_i, 3] = _c30*(M_z + _c11*psi__dot + _c13*psi__dot - _c17*delta - _c17*psi + _c18*psi + _c5*y__dot - _c6*y__dot)


def rhs_jacobian_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs_jacobian of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m = params[_i, 0]
        I_z = params[_i, 1]
        a = params[_i, 2]
        b = params[_i, 3]
        C_F = params[_i, 4]
        C_R = params[_i, 5]
        V = params[_i, 6]
        _c0 = 1/V
        _c1 = C_F*_c0
        _c2 = C_R*_c0
        _c3 = _c1 + _c2
        _c5 = _c1*a
        _c6 = _c2*b
        _c7 = -_c6
        _c8 = _c5 + _c7
        _c10 = a**2
        _c11 = _c1*_c10
        _c12 = b**2
        _c13 = _c12*_c2
        _c14 = _c11 + _c13
        _c16 = C_F + C_R
        _c17 = C_F*a
        _c18 = C_R*b
        _c19 = _c17 - _c18
        _c22 = 1/m
        _c25 = -_c16
        _c26 = _c22*_c25
        _c28 = -_c19
        _c30 = 1/I_z
        _c32 = _c28*_c30
        out[_i, 0, 2] = 1
        out[_i, 1, 3] = 1
        out[_i, 2, 1] = _c26
        out[_i, 2, 2] = _c22*_c3
        out[_i, 2, 3] = _c22*_c8
        out[_i, 3, 1] = _c32
        out[_i, 3, 2] = _c30*_c8
        out[_i, 3, 3] = _c14*_c30


def outputs_kernel(state, inputs, input_rates, params, out):
    """Row by row, outputs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m = params[_i, 0]
        a = params[_i, 2]
        b = params[_i, 3]
        C_F = params[_i, 4]
        C_R = params[_i, 5]
        V = params[_i, 6]
        psi = state[_i, 1]
        y__dot = state[_i, 2]
        psi__dot = state[_i, 3]
        delta = inputs[_i, 0]
        F_y = inputs[_i, 1]
        _c0 = 1/V
        _c2 = C_R*_c0
        _c6 = _c2*b
        _c22 = 1/m
        _c45 = _c0*b
        _c48 = _c22*(C_F*_c0*a*psi__dot + C_F*_c0*y__dot - C_F*delta - C_F*psi + C_R*_c0*y__dot - C_R*psi + F_y - _c6*psi__dot)
        _c49 = -_c0*y__dot + psi
        _c50 = _c0*a*psi__dot - _c49 - delta
        _c51 = -_c45*psi__dot - _c49
        out[_i, 0] = -_c49
        out[_i, 1] = psi__dot
        out[_i, 2] = _c48
        out[_i, 3] = _c0*psi__dot
        out[_i, 4] = _c50
        out[_i, 5] = _c51
        out[_i, 6] = C_F*_c50
        out[_i, 7] = C_R*_c51


def state_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, state_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m = params[0, _i]
        I_z = params[1, _i]
        a = params[2, _i]
        b = params[3, _i]
        C_F = params[4, _i]
        C_R = params[5, _i]
        V = params[6, _i]
        _c0 = 1/V
        _c10 = a**2
        _c12 = b**2
        _c16 = C_F + C_R
        _c17 = C_F*a
        _c18 = C_R*b
        _c19 = _c17 - _c18
        _c22 = 1/m
        _c23 = _c16*_c22
        _c24 = -_c23
        _c25 = -_c16
        _c26 = _c22*_c25
        _c27 = -_c0*_c26
        _c28 = -_c19
        _c29 = -_c0*_c22*_c28
        _c30 = 1/I_z
        _c31 = -_c19*_c30
        _c32 = _c28*_c30
        _c33 = -_c0*_c32
        _c34 = C_F*_c10
        _c35 = C_R*_c12
        _c36 = -_c34 - _c35
        _c37 = _c0*_c36
        _c38 = -_c30*_c37
        out[_i, 0, 2] = 1
        out[_i, 1, 3] = 1
        out[_i, 2, 1] = _c24
        out[_i, 2, 2] = _c27
        out[_i, 2, 3] = _c29
        out[_i, 3, 1] = _c31
        out[_i, 3, 2] = _c33
        out[_i, 3, 3] = _c38
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 0, 3] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 1, 2] = 0.0
            out[_i, 2, 0] = 0.0
            out[_i, 3, 0] = 0.0


def state_input_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, state_input_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m = params[0, _i]
        I_z = params[1, _i]
        a = params[2, _i]
        C_F = params[4, _i]
        _c17 = C_F*a
        _c22 = 1/m
        _c30 = 1/I_z
        _c39 = -C_F*_c22
        _c40 = -_c17*_c30
        out[_i, 2, 0] = _c39
        out[_i, 2, 1] = _c22
        out[_i, 3, 0] = _c40
        out[_i, 3, 2] = _c30
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 0, 2] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 1, 2] = 0.0
            out[_i, 2, 2] = 0.0
            out[_i, 3, 1] = 0.0


def output_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, output_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m = params[0, _i]
        a = params[2, _i]
        b = params[3, _i]
        C_F = params[4, _i]
        C_R = params[5, _i]
        V = params[6, _i]
        _c0 = 1/V
        _c1 = C_F*_c0
        _c2 = C_R*_c0
        _c5 = _c1*a
        _c6 = _c2*b
        _c7 = -_c6
        _c16 = C_F + C_R
        _c17 = C_F*a
        _c18 = C_R*b
        _c19 = _c17 - _c18
        _c20 = -C_F
        _c22 = 1/m
        _c23 = _c16*_c22
        _c25 = -_c16
        _c26 = _c22*_c25
        _c41 = _c0*_c23
        _c42 = _c0*_c19
        _c43 = _c22*_c42
        _c44 = _c0*a
        _c45 = _c0*b
        _c46 = -_c45
        _c47 = -C_R
        out[_i, 0, 1] = -1
        out[_i, 0, 2] = _c0
        out[_i, 1, 3] = 1
        out[_i, 2, 1] = _c26
        out[_i, 2, 2] = _c41
        out[_i, 2, 3] = _c43
        out[_i, 3, 3] = _c0
        out[_i, 4, 1] = -1
        out[_i, 4, 2] = _c0
        out[_i, 4, 3] = _c44
        out[_i, 5, 1] = -1
        out[_i, 5, 2] = _c0
        out[_i, 5, 3] = _c46
        out[_i, 6, 1] = _c20
        out[_i, 6, 2] = _c1
        out[_i, 6, 3] = _c5
        out[_i, 7, 1] = _c47
        out[_i, 7, 2] = _c2
        out[_i, 7, 3] = _c7
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 3] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 1, 2] = 0.0
            out[_i, 2, 0] = 0.0
            out[_i, 3, 0] = 0.0
            out[_i, 3, 1] = 0.0
            out[_i, 3, 2] = 0.0
            out[_i, 4, 0] = 0.0
            out[_i, 5, 0] = 0.0
            out[_i, 6, 0] = 0.0
            out[_i, 7, 0] = 0.0


def feedthrough_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, feedthrough_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m = params[0, _i]
        C_F = params[4, _i]
        _c20 = -C_F
        _c22 = 1/m
        _c39 = -C_F*_c22
        out[_i, 2, 0] = _c39
        out[_i, 2, 1] = _c22
        out[_i, 4, 0] = -1
        out[_i, 6, 0] = _c20
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 0, 2] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 1, 2] = 0.0
            out[_i, 2, 2] = 0.0
            out[_i, 3, 0] = 0.0
            out[_i, 3, 1] = 0.0
            out[_i, 3, 2] = 0.0
            out[_i, 4, 1] = 0.0
            out[_i, 4, 2] = 0.0
            out[_i, 5, 0] = 0.0
            out[_i, 5, 1] = 0.0
            out[_i, 5, 2] = 0.0
            out[_i, 6, 1] = 0.0
            out[_i, 6, 2] = 0.0
            out[_i, 7, 0] = 0.0
            out[_i, 7, 1] = 0.0
            out[_i, 7, 2] = 0.0


def tf_pair(output, input, *, m=1528.68, I_z=6022.36, a=1.482, b=1.078, C_F=-34377.46770784939, C_R=-34377.46770784939, V=20.0, equilibrium=None):
    """Numerator and denominator of one output/input pair (names as in OUTPUTS, INPUTS).

    Parameters
    ----------
    output, input : str
        Names as in OUTPUTS and INPUTS.
    m : float or array_like, default 1528.68
        vehicle mass [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    C_F : float or array_like, default -34377.46770784939
        front axle cornering stiffness, negative (RCVD) [N/rad]
    C_R : float or array_like, default -34377.46770784939
        rear axle cornering stiffness, negative (RCVD) [N/rad]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    (num, den) : tuple of numpy.ndarray
        Highest power of s first; num zero-padded to the denominator's length.
    """
    _k, _j = OUTPUTS.index(output), INPUTS.index(input)  # names no parameter can take
    num = tf_num(m=m, I_z=I_z, a=a, b=b, C_F=C_F, C_R=C_R, V=V, equilibrium=equilibrium)[..., _k, _j, :]
    return num, tf_den(m=m, I_z=I_z, a=a, b=b, C_F=C_F, C_R=C_R, V=V, equilibrium=equilibrium)
