# symveh-generated: written by `symveh generate` from half_car.py; do not edit by hand.
# model-sha256: 8e5f7319251c26572645977b67161f38e63f946fb953e52056c1e90292cd895f
# sympy-version: 1.14.0
# symveh-version: 0.1.0
# body-sha256: 0c0bf59fbb2eeafa2ae3584160894429bc39f24cb6142ff1bcebeefddeffb77a
"""Generated numeric code for the model 'half_car': Half car in heave and pitch on front and rear road inputs.

Plain numpy, vectorized over parameter arrays: every argument broadcasts,
and every matrix comes back with its axes last, shape (..., rows, cols).
"""

import math

import numpy

MODEL = 'half_car'
PARAMETERS = ('m', 'J_y', 'k_f', 'k_r', 'c_f', 'c_r', 'a', 'b')
UNITS = {'m': 'kg', 'J_y': 'kg*m**2', 'k_f': 'N/m', 'k_r': 'N/m', 'c_f': 'N*s/m', 'c_r': 'N*s/m', 'a': 'm', 'b': 'm'}
DEFAULTS = {'m': 2000.0, 'J_y': 2500.0, 'k_f': 30000.0, 'k_r': 30000.0, 'c_f': 3000.0, 'c_r': 3000.0, 'a': 1.5, 'b': 1.0}
COORDINATES = ('z', 'theta')
INPUTS = ('y_f', 'y_r')
OUTPUTS = ('z', 'theta', 'front_deflection', 'rear_deflection', 'z_front', 'z_rear')
INTERNAL_STATES = ()
STATES = ('z', 'theta', 'p_z', 'p_theta')
NONLINEAR_STATES = ('z', 'theta', 'z_dot', 'theta_dot')
FORMS = 'agree'
FORMS_DETAIL = 'Newton and Lagrange forms agree for every coordinate.'
NUM_DEGREE = ((3, 3), (3, 3), (4, 3), (3, 4), (3, 3), (3, 3))
OPERATING_POINT = 'closed form'



class EquilibriumError(RuntimeError):
    """No static equilibrium the model can rest in, for some parameter set."""

def mass_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Mass matrix M of the linear model.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _M = numpy.zeros((4,) + shape)
    _M[0] = m
    _M[3] = J_y
    _M = numpy.moveaxis(_M.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _M


def damping_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Damping matrix C of the linear model.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _c1 = a*c_f
    _c2 = b*c_r
    _c3 = -_c2
    _c4 = _c1 + _c3
    _c5 = a**2
    _c6 = _c5*c_f
    _c7 = b**2
    _c8 = _c7*c_r
    _C = numpy.zeros((4,) + shape)
    numpy.add(c_f, c_r, out=_C[0:1])
    _C[1] = _c4
    _C[2] = _c4
    numpy.add(_c6, _c8, out=_C[3:4])
    _C = numpy.moveaxis(_C.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _C


def stiffness_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Stiffness matrix K of the linear model.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    K : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _c5 = a**2
    _c7 = b**2
    _c11 = a*k_f
    _c12 = b*k_r
    _c13 = -_c12
    _c14 = _c11 + _c13
    _c15 = _c5*k_f
    _c16 = _c7*k_r
    _K = numpy.zeros((4,) + shape)
    numpy.add(k_f, k_r, out=_K[0:1])
    _K[1] = _c14
    _K[2] = _c14
    numpy.add(_c15, _c16, out=_K[3:4])
    _K = numpy.moveaxis(_K.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _K


def input_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Input matrix B0 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _c12 = b*k_r
    _B0 = numpy.zeros((4,) + shape)
    _B0[0] = k_f
    _B0[1] = k_r
    numpy.multiply(a, k_f, out=_B0[2:3])
    numpy.negative(_c12, out=_B0[3:4])
    _B0 = numpy.moveaxis(_B0.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _B0


def input_rate_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Input-rate matrix B1 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B1 : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _c2 = b*c_r
    _B1 = numpy.zeros((4,) + shape)
    _B1[0] = c_f
    _B1[1] = c_r
    numpy.multiply(c_f, a, out=_B1[2:3])
    numpy.negative(_c2, out=_B1[3:4])
    _B1 = numpy.moveaxis(_B1.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _B1


def state_coupling_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Coupling Kw of the internal states into the coordinates' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Kw : numpy.ndarray, shape (..., 2, 0)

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
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _Kw = numpy.zeros((0,) + shape)
    _Kw = numpy.moveaxis(_Kw.reshape((2, 0) + shape), (0, 1), (-2, -1))
    return _Kw


def state_rate_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Rate matrix E of the internal states' first-order equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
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
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _E = numpy.zeros((0,) + shape)
    _E = numpy.moveaxis(_E.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _E


def state_coordinate_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Coordinate matrix Gq of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gq : numpy.ndarray, shape (..., 0, 2)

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
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _Gq = numpy.zeros((0,) + shape)
    _Gq = numpy.moveaxis(_Gq.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Gq


def state_velocity_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Velocity matrix Gv of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gv : numpy.ndarray, shape (..., 0, 2)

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
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _Gv = numpy.zeros((0,) + shape)
    _Gv = numpy.moveaxis(_Gv.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Gv


def state_self_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Matrix Gw of the internal states in their own equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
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
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _Gw = numpy.zeros((0,) + shape)
    _Gw = numpy.moveaxis(_Gw.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _Gw


def state_equation_input_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Input matrix Hu of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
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
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _Hu = numpy.zeros((0,) + shape)
    _Hu = numpy.moveaxis(_Hu.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Hu


def state_equation_input_rate_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Input-rate matrix Hd of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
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
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _Hd = numpy.zeros((0,) + shape)
    _Hd = numpy.moveaxis(_Hd.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Hd


def internal_states_at_rest(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """The internal states at the static equilibrium (the linear model's operating point).

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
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
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _w = numpy.zeros((0,) + shape)
    _w = numpy.moveaxis(_w.reshape((0,) + shape), (0,), (-1,))
    return _w


def state_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """State matrix A of x' = A x + B u.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 4, 4)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _c0 = c_f + c_r
    _c1 = a*c_f
    _c2 = b*c_r
    _c3 = -_c2
    _c4 = _c1 + _c3
    _c5 = a**2
    _c6 = _c5*c_f
    _c7 = b**2
    _c8 = _c7*c_r
    _c9 = _c6 + _c8
    _c10 = k_f + k_r
    _c11 = a*k_f
    _c12 = b*k_r
    _c13 = -_c12
    _c14 = _c11 + _c13
    _c15 = _c5*k_f
    _c16 = _c7*k_r
    _c17 = _c15 + _c16
    _c18 = m**(-1.0)
    _c23 = J_y**(-1.0)
    _A = numpy.zeros((16,) + shape)
    _A[2] = 1
    _A[7] = 1
    numpy.multiply(-_c10, _c18, out=_A[8:9])
    numpy.multiply(-_c14, _c18, out=_A[9:10])
    numpy.multiply(-_c0, _c18, out=_A[10:11])
    numpy.multiply(-_c18, _c4, out=_A[11:12])
    numpy.multiply(-_c14, _c23, out=_A[12:13])
    numpy.multiply(-_c17, _c23, out=_A[13:14])
    numpy.multiply(-_c23, _c4, out=_A[14:15])
    numpy.multiply(-_c23, _c9, out=_A[15:16])
    _A = numpy.moveaxis(_A.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _A


def state_input_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Input matrix B of x' = A x + B u.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B : numpy.ndarray, shape (..., 4, 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _c1 = a*c_f
    _c2 = b*c_r
    _c5 = a**2
    _c6 = _c5*c_f
    _c7 = b**2
    _c8 = _c7*c_r
    _c12 = b*k_r
    _c18 = m**(-1.0)
    _c23 = J_y**(-1.0)
    _c32 = c_f**2
    _c33 = J_y*_c32
    _c34 = _c32*m
    _c35 = J_y*c_f
    _c36 = _c35*c_r - a*b*c_f*c_r*m
    _c37 = _c23/m**2
    _c39 = c_r**2
    _c40 = J_y*_c39
    _c41 = _c39*m
    _c43 = _c8*m
    _c44 = _c18/J_y**2
    _c46 = J_y*c_r
    _c47 = J_y*m
    _c48 = _c6*m
    _B = numpy.zeros((8,) + shape)
    numpy.multiply(_c18, c_f, out=_B[0:1])
    numpy.multiply(_c18, c_r, out=_B[1:2])
    numpy.multiply(_c1, _c23, out=_B[2:3])
    numpy.multiply(-_c2, _c23, out=_B[3:4])
    numpy.multiply(_c37, J_y*k_f*m - _c33 - _c34*_c5 - _c36, out=_B[4:5])
    numpy.multiply(_c37, J_y*k_r*m - _c36 - _c40 - _c41*_c7, out=_B[5:6])
    numpy.multiply(_c44, J_y*a*k_f*m + J_y*b*c_f*c_r - _c1*_c43 - _c33*a - _c34*a**3, out=_B[6:7])
    numpy.multiply(_c44, -_c1*_c46 - _c12*_c47 + _c2*_c48 + _c40*b + _c41*b**3, out=_B[7:8])
    _B = numpy.moveaxis(_B.reshape((4, 2) + shape), (0, 1), (-2, -1))
    return _B


def output_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Output matrix C of y = C x + D u.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 6, 4)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _c50 = -b
    _C = numpy.zeros((24,) + shape)
    _C[0] = 1
    _C[5] = 1
    _C[8] = 1
    _C[9] = a
    _C[12] = 1
    _C[13] = _c50
    _C[16] = 1
    _C[17] = a
    _C[20] = 1
    _C[21] = _c50
    _C = numpy.moveaxis(_C.reshape((6, 4) + shape), (0, 1), (-2, -1))
    return _C


def feedthrough_matrix(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Feedthrough matrix D of y = C x + D u.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    D : numpy.ndarray, shape (..., 6, 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _D = numpy.zeros((12,) + shape)
    _D[4] = -1
    _D[7] = -1
    _D = numpy.moveaxis(_D.reshape((6, 2) + shape), (0, 1), (-2, -1))
    return _D


def state_space(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """State space A, B, C, D in one call (shared subexpressions computed once).

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 4, 4)
    B : numpy.ndarray, shape (..., 4, 2)
    C : numpy.ndarray, shape (..., 6, 4)
    D : numpy.ndarray, shape (..., 6, 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _c0 = c_f + c_r
    _c1 = a*c_f
    _c2 = b*c_r
    _c3 = -_c2
    _c4 = _c1 + _c3
    _c5 = a**2
    _c6 = _c5*c_f
    _c7 = b**2
    _c8 = _c7*c_r
    _c9 = _c6 + _c8
    _c10 = k_f + k_r
    _c11 = a*k_f
    _c12 = b*k_r
    _c13 = -_c12
    _c14 = _c11 + _c13
    _c15 = _c5*k_f
    _c16 = _c7*k_r
    _c17 = _c15 + _c16
    _c18 = m**(-1.0)
    _c23 = J_y**(-1.0)
    _c32 = c_f**2
    _c33 = J_y*_c32
    _c34 = _c32*m
    _c35 = J_y*c_f
    _c36 = _c35*c_r - a*b*c_f*c_r*m
    _c37 = _c23/m**2
    _c39 = c_r**2
    _c40 = J_y*_c39
    _c41 = _c39*m
    _c43 = _c8*m
    _c44 = _c18/J_y**2
    _c46 = J_y*c_r
    _c47 = J_y*m
    _c48 = _c6*m
    _c50 = -b
    _A = numpy.zeros((16,) + shape)
    _A[2] = 1
    _A[7] = 1
    numpy.multiply(-_c10, _c18, out=_A[8:9])
    numpy.multiply(-_c14, _c18, out=_A[9:10])
    numpy.multiply(-_c0, _c18, out=_A[10:11])
    numpy.multiply(-_c18, _c4, out=_A[11:12])
    numpy.multiply(-_c14, _c23, out=_A[12:13])
    numpy.multiply(-_c17, _c23, out=_A[13:14])
    numpy.multiply(-_c23, _c4, out=_A[14:15])
    numpy.multiply(-_c23, _c9, out=_A[15:16])
    _A = numpy.moveaxis(_A.reshape((4, 4) + shape), (0, 1), (-2, -1))
    _B = numpy.zeros((8,) + shape)
    numpy.multiply(_c18, c_f, out=_B[0:1])
    numpy.multiply(_c18, c_r, out=_B[1:2])
    numpy.multiply(_c1, _c23, out=_B[2:3])
    numpy.multiply(-_c2, _c23, out=_B[3:4])
    numpy.multiply(_c37, J_y*k_f*m - _c33 - _c34*_c5 - _c36, out=_B[4:5])
    numpy.multiply(_c37, J_y*k_r*m - _c36 - _c40 - _c41*_c7, out=_B[5:6])
    numpy.multiply(_c44, J_y*a*k_f*m + J_y*b*c_f*c_r - _c1*_c43 - _c33*a - _c34*a**3, out=_B[6:7])
    numpy.multiply(_c44, -_c1*_c46 - _c12*_c47 + _c2*_c48 + _c40*b + _c41*b**3, out=_B[7:8])
    _B = numpy.moveaxis(_B.reshape((4, 2) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((24,) + shape)
    _C[0] = 1
    _C[5] = 1
    _C[8] = 1
    _C[9] = a
    _C[12] = 1
    _C[13] = _c50
    _C[16] = 1
    _C[17] = a
    _C[20] = 1
    _C[21] = _c50
    _C = numpy.moveaxis(_C.reshape((6, 4) + shape), (0, 1), (-2, -1))
    _D = numpy.zeros((12,) + shape)
    _D[4] = -1
    _D[7] = -1
    _D = numpy.moveaxis(_D.reshape((6, 2) + shape), (0, 1), (-2, -1))
    return _A, _B, _C, _D


def rhs(state, inputs, input_rates, *, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0):
    """Nonlinear right-hand side x' = F(x, u, u') with x = [q, q'] (Newton form).

    Parameters
    ----------
    state : array_like, shape (..., 4)
        [z, theta, z_dot, theta_dot] (SI)
    inputs : array_like, shape (..., 2)
        [y_f [m], y_r [m]]
    input_rates : array_like, shape (..., 2)
        time derivatives of the inputs, same order
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]

    Returns
    -------
    xdot : numpy.ndarray, shape (..., 4)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    z = state[..., 0]
    theta = state[..., 1]
    z__dot = state[..., 2]
    theta__dot = state[..., 3]
    y_f = inputs[..., 0]
    y_r = inputs[..., 1]
    y_f__dot = input_rates[..., 0]
    y_r__dot = input_rates[..., 1]
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(z), numpy.shape(theta), numpy.shape(z__dot), numpy.shape(theta__dot), numpy.shape(y_f), numpy.shape(y_r), numpy.shape(y_f__dot), numpy.shape(y_r__dot))
    _c1 = a*c_f
    _c2 = b*c_r
    _c5 = a**2
    _c6 = _c5*c_f
    _c7 = b**2
    _c8 = _c7*c_r
    _c11 = a*k_f
    _c12 = b*k_r
    _c15 = _c5*k_f
    _c16 = _c7*k_r
    _c18 = m**(-1.0)
    _c23 = J_y**(-1.0)
    _xdot = numpy.zeros((4,) + shape)
    _xdot[0] = z__dot
    _xdot[1] = theta__dot
    numpy.multiply(_c18, -_c1*theta__dot - _c11*theta + b*c_r*theta__dot + b*k_r*theta + c_f*y_f__dot - c_f*z__dot + c_r*y_r__dot - c_r*z__dot + k_f*y_f - k_f*z + k_r*y_r - k_r*z, out=_xdot[2:3])
    numpy.multiply(_c23, -_c1*z__dot - _c11*z - _c12*y_r - _c15*theta - _c16*theta - _c2*y_r__dot - _c6*theta__dot - _c8*theta__dot + a*c_f*y_f__dot + a*k_f*y_f + b*c_r*z__dot + b*k_r*z, out=_xdot[3:4])
    _xdot = numpy.moveaxis(_xdot.reshape((4,) + shape), (0,), (-1,))
    return _xdot


def rhs_jacobian(state, inputs, input_rates, *, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0):
    """Jacobian dF/dx of the nonlinear right-hand side.

    Parameters
    ----------
    state : array_like, shape (..., 4)
        [z, theta, z_dot, theta_dot] (SI)
    inputs : array_like, shape (..., 2)
        [y_f [m], y_r [m]]
    input_rates : array_like, shape (..., 2)
        time derivatives of the inputs, same order
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]

    Returns
    -------
    jacobian : numpy.ndarray, shape (..., 4, 4)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    z = state[..., 0]
    theta = state[..., 1]
    z__dot = state[..., 2]
    theta__dot = state[..., 3]
    y_f = inputs[..., 0]
    y_r = inputs[..., 1]
    y_f__dot = input_rates[..., 0]
    y_r__dot = input_rates[..., 1]
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(z), numpy.shape(theta), numpy.shape(z__dot), numpy.shape(theta__dot), numpy.shape(y_f), numpy.shape(y_r), numpy.shape(y_f__dot), numpy.shape(y_r__dot))
    _c0 = c_f + c_r
    _c1 = a*c_f
    _c2 = b*c_r
    _c3 = -_c2
    _c4 = _c1 + _c3
    _c5 = a**2
    _c6 = _c5*c_f
    _c7 = b**2
    _c8 = _c7*c_r
    _c9 = _c6 + _c8
    _c10 = k_f + k_r
    _c11 = a*k_f
    _c12 = b*k_r
    _c13 = -_c12
    _c14 = _c11 + _c13
    _c15 = _c5*k_f
    _c16 = _c7*k_r
    _c17 = _c15 + _c16
    _c18 = m**(-1.0)
    _c23 = J_y**(-1.0)
    _c51 = -_c14
    _c52 = -_c4
    _jacobian = numpy.zeros((16,) + shape)
    _jacobian[2] = 1
    _jacobian[7] = 1
    numpy.multiply(-_c10, _c18, out=_jacobian[8:9])
    numpy.multiply(_c18, _c51, out=_jacobian[9:10])
    numpy.multiply(-_c0, _c18, out=_jacobian[10:11])
    numpy.multiply(_c18, _c52, out=_jacobian[11:12])
    numpy.multiply(_c23, _c51, out=_jacobian[12:13])
    numpy.multiply(-_c17, _c23, out=_jacobian[13:14])
    numpy.multiply(_c23, _c52, out=_jacobian[14:15])
    numpy.multiply(-_c23, _c9, out=_jacobian[15:16])
    _jacobian = numpy.moveaxis(_jacobian.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _jacobian


def outputs(state, inputs, input_rates, *, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0):
    """Outputs y(x, u, u') of the nonlinear model (absolute values, q'' from rhs).

    Parameters
    ----------
    state : array_like, shape (..., 4)
        [z, theta, z_dot, theta_dot] (SI)
    inputs : array_like, shape (..., 2)
        [y_f [m], y_r [m]]
    input_rates : array_like, shape (..., 2)
        time derivatives of the inputs, same order
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]

    Returns
    -------
    y : numpy.ndarray, shape (..., 6)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    z = state[..., 0]
    theta = state[..., 1]
    z__dot = state[..., 2]
    theta__dot = state[..., 3]
    y_f = inputs[..., 0]
    y_r = inputs[..., 1]
    y_f__dot = input_rates[..., 0]
    y_r__dot = input_rates[..., 1]
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b), numpy.shape(z), numpy.shape(theta), numpy.shape(z__dot), numpy.shape(theta__dot), numpy.shape(y_f), numpy.shape(y_r), numpy.shape(y_f__dot), numpy.shape(y_r__dot))
    _c53 = a*theta + z
    _c54 = b*theta - z
    _y = numpy.zeros((6,) + shape)
    _y[0] = z
    _y[1] = theta
    numpy.add(_c53, -y_f, out=_y[2:3])
    numpy.add(-_c54, -y_r, out=_y[3:4])
    _y[4] = _c53
    numpy.negative(_c54, out=_y[5:6])
    _y = numpy.moveaxis(_y.reshape((6,) + shape), (0,), (-1,))
    return _y


def static_equilibrium(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0):
    """Static equilibrium: the coordinates (then the internal states) at rest (closed form).

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]

    Returns
    -------
    coordinates : numpy.ndarray, shape (..., 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _coordinates = numpy.zeros((2,) + shape)
    _coordinates = numpy.moveaxis(_coordinates.reshape((2,) + shape), (0,), (-1,))
    return _coordinates


def tf_den(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Denominator det(M s^2 + C s + K), highest power of s first.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    den : numpy.ndarray, shape (..., 5)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _c1 = a*c_f
    _c2 = b*c_r
    _c5 = a**2
    _c6 = _c5*c_f
    _c7 = b**2
    _c8 = _c7*c_r
    _c11 = a*k_f
    _c12 = b*k_r
    _c15 = _c5*k_f
    _c16 = _c7*k_r
    _c35 = J_y*c_f
    _c43 = _c8*m
    _c46 = J_y*c_r
    _c48 = _c6*m
    _c55 = _c43 + _c46
    _c56 = _c35 + _c48
    _c57 = J_y*k_r
    _c58 = _c16*m + _c57
    _c59 = J_y*k_f
    _c60 = _c15*m + _c59
    _c61 = _c8*c_f
    _c62 = _c6*c_r
    _c63 = _c1*_c2
    _c64 = _c61 + _c62 + 2*_c63
    _c65 = _c60 + _c64
    _c66 = _c1*_c12
    _c67 = _c11*_c2
    _c68 = _c16*c_f + _c8*k_f
    _c69 = _c15*c_r + _c6*k_r
    _c71 = _c15*k_r
    _c72 = _c16*k_f
    _c73 = _c11*_c12
    _den = numpy.zeros((5,) + shape)
    numpy.multiply(J_y, m, out=_den[0:1])
    numpy.add(_c55, _c56, out=_den[1:2])
    numpy.add(_c58, _c65, out=_den[2:3])
    numpy.add(2*_c66 + _c68 + _c69, 2*_c67, out=_den[3:4])
    numpy.add(_c71 + _c72, 2*_c73, out=_den[4:5])
    _den = numpy.moveaxis(_den.reshape((5,) + shape), (0,), (-1,))
    return _den


def tf_num(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Numerators of every output/input pair, highest power first, zero-padded to the denominator's length.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    num : numpy.ndarray, shape (..., 6, 2, 5)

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
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _c1 = a*c_f
    _c2 = b*c_r
    _c5 = a**2
    _c6 = _c5*c_f
    _c7 = b**2
    _c8 = _c7*c_r
    _c11 = a*k_f
    _c12 = b*k_r
    _c15 = _c5*k_f
    _c16 = _c7*k_r
    _c35 = J_y*c_f
    _c43 = _c8*m
    _c46 = J_y*c_r
    _c47 = J_y*m
    _c48 = _c6*m
    _c55 = _c43 + _c46
    _c56 = _c35 + _c48
    _c57 = J_y*k_r
    _c58 = _c16*m + _c57
    _c59 = J_y*k_f
    _c60 = _c15*m + _c59
    _c61 = _c8*c_f
    _c62 = _c6*c_r
    _c63 = _c1*_c2
    _c64 = _c61 + _c62 + 2*_c63
    _c66 = _c1*_c12
    _c67 = _c11*_c2
    _c68 = _c16*c_f + _c8*k_f
    _c69 = _c15*c_r + _c6*k_r
    _c70 = 2*_c66 + 2*_c67 + _c68 + _c69
    _c71 = _c15*k_r
    _c72 = _c16*k_f
    _c73 = _c11*_c12
    _c74 = _c71 + _c72 + 2*_c73
    _c75 = _c66 + _c67
    _c76 = _c1*m
    _c77 = _c11*m
    _c78 = _c1*c_r + _c2*c_f
    _c79 = _c1*k_r + _c11*c_r + _c12*c_f + _c2*k_f
    _c80 = _c11*k_r + _c12*k_f
    _c81 = _c2*m
    _c82 = _c12*m
    _c83 = -_c47
    _c84 = _c46 - _c81*a
    _c85 = _c57 - _c82*a
    _c86 = _c35 - _c76*b
    _c87 = _c59 - _c77*b
    _num = numpy.zeros((60,) + shape)
    _num[1] = _c35
    numpy.add(_c59 + _c61, _c63, out=_num[2:3])
    numpy.add(_c68, _c75, out=_num[3:4])
    numpy.add(_c72, _c73, out=_num[4:5])
    _num[6] = _c46
    numpy.add(_c57 + _c62, _c63, out=_num[7:8])
    numpy.add(_c69, _c75, out=_num[8:9])
    numpy.add(_c71, _c73, out=_num[9:10])
    _num[11] = _c76
    numpy.add(_c77, _c78, out=_num[12:13])
    _num[13] = _c79
    _num[14] = _c80
    numpy.negative(_c81, out=_num[16:17])
    numpy.add(-_c78, -_c82, out=_num[17:18])
    numpy.negative(_c79, out=_num[18:19])
    numpy.negative(_c80, out=_num[19:20])
    _num[20] = _c83
    numpy.negative(_c55, out=_num[21:22])
    numpy.negative(_c58, out=_num[22:23])
    _num[26] = _c84
    _num[27] = _c85
    _num[31] = _c86
    _num[32] = _c87
    _num[35] = _c83
    numpy.negative(_c56, out=_num[36:37])
    numpy.negative(_c60, out=_num[37:38])
    _num[41] = _c56
    numpy.add(_c60, _c64, out=_num[42:43])
    _num[43] = _c70
    _num[44] = _c74
    _num[46] = _c84
    _num[47] = _c85
    _num[51] = _c86
    _num[52] = _c87
    _num[56] = _c55
    numpy.add(_c58, _c64, out=_num[57:58])
    _num[58] = _c70
    _num[59] = _c74
    _num = numpy.moveaxis(_num.reshape((6, 2, 5) + shape), (0, 1, 2), (-3, -2, -1))
    return _num


def impedance_matrices(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Matrices of Z(s) = M s^2 + C s + K of the coordinates and internal states [q; w]: M = diag(M, 0), C = [[C, 0], [-Gv, E]], K = [[K, Kw], [-Gq, -Gw]].

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 2, 2)
    C : numpy.ndarray, shape (..., 2, 2)
    K : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _c1 = a*c_f
    _c2 = b*c_r
    _c3 = -_c2
    _c4 = _c1 + _c3
    _c5 = a**2
    _c6 = _c5*c_f
    _c7 = b**2
    _c8 = _c7*c_r
    _c11 = a*k_f
    _c12 = b*k_r
    _c13 = -_c12
    _c14 = _c11 + _c13
    _c15 = _c5*k_f
    _c16 = _c7*k_r
    _M = numpy.zeros((4,) + shape)
    _M[0] = m
    _M[3] = J_y
    _M = numpy.moveaxis(_M.reshape((2, 2) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((4,) + shape)
    numpy.add(c_f, c_r, out=_C[0:1])
    _C[1] = _c4
    _C[2] = _c4
    numpy.add(_c6, _c8, out=_C[3:4])
    _C = numpy.moveaxis(_C.reshape((2, 2) + shape), (0, 1), (-2, -1))
    _K = numpy.zeros((4,) + shape)
    numpy.add(k_f, k_r, out=_K[0:1])
    _K[1] = _c14
    _K[2] = _c14
    numpy.add(_c15, _c16, out=_K[3:4])
    _K = numpy.moveaxis(_K.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _M, _C, _K


def impedance_input_matrices(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Input matrices [B0; Hu] and [B1; Hd] of the coordinates and internal states [q; w].

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 2, 2)
    B1 : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _c2 = b*c_r
    _c12 = b*k_r
    _B0 = numpy.zeros((4,) + shape)
    _B0[0] = k_f
    _B0[1] = k_r
    numpy.multiply(a, k_f, out=_B0[2:3])
    numpy.negative(_c12, out=_B0[3:4])
    _B0 = numpy.moveaxis(_B0.reshape((2, 2) + shape), (0, 1), (-2, -1))
    _B1 = numpy.zeros((4,) + shape)
    _B1[0] = c_f
    _B1[1] = c_r
    numpy.multiply(c_f, a, out=_B1[2:3])
    numpy.negative(_c2, out=_B1[3:4])
    _B1 = numpy.moveaxis(_B1.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _B0, _B1


def output_maps(*, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Output maps of y = Cq x + Cv x' + Ca x'' + Du u + Dd u' over x = [q; w] (used for the transfer functions).

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Cq : numpy.ndarray, shape (..., 6, 2)
    Cv : numpy.ndarray, shape (..., 6, 2)
    Ca : numpy.ndarray, shape (..., 6, 2)
    Du : numpy.ndarray, shape (..., 6, 2)
    Dd : numpy.ndarray, shape (..., 6, 2)
    """
    m = numpy.asarray(m, dtype=float)
    J_y = numpy.asarray(J_y, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(J_y), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(a), numpy.shape(b))
    _c50 = -b
    _Cq = numpy.zeros((12,) + shape)
    _Cq[0] = 1
    _Cq[3] = 1
    _Cq[4] = 1
    _Cq[5] = a
    _Cq[6] = 1
    _Cq[7] = _c50
    _Cq[8] = 1
    _Cq[9] = a
    _Cq[10] = 1
    _Cq[11] = _c50
    _Cq = numpy.moveaxis(_Cq.reshape((6, 2) + shape), (0, 1), (-2, -1))
    _Cv = numpy.zeros((12,) + shape)
    _Cv = numpy.moveaxis(_Cv.reshape((6, 2) + shape), (0, 1), (-2, -1))
    _Ca = numpy.zeros((12,) + shape)
    _Ca = numpy.moveaxis(_Ca.reshape((6, 2) + shape), (0, 1), (-2, -1))
    _Du = numpy.zeros((12,) + shape)
    _Du[4] = -1
    _Du[7] = -1
    _Du = numpy.moveaxis(_Du.reshape((6, 2) + shape), (0, 1), (-2, -1))
    _Dd = numpy.zeros((12,) + shape)
    _Dd = numpy.moveaxis(_Dd.reshape((6, 2) + shape), (0, 1), (-2, -1))
    return _Cq, _Cv, _Ca, _Du, _Dd



def static_residual(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'half_car' has its static equilibrium in closed form, so it has no static_residual; call static_equilibrium() for the operating point.")


def static_jacobian(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'half_car' has its static equilibrium in closed form, so it has no static_jacobian; call static_equilibrium() for the operating point.")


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
        z = state[_i, 0]
        theta = state[_i, 1]
        z__dot = state[_i, 2]
        theta__dot = state[_i, 3]
        y_f = inputs[_i, 0]
        y_r = inputs[_i, 1]
        y_f__dot = input_rates[_i, 0]
        y_r__dot = input_rates[_i, 1]
        _c1 = a*c_f
        _c2 = b*c_r
        _c5 = a**2
        _c6 = _c5*c_f
        _c7 = b**2
        _c8 = _c7*c_r
        _c11 = a*k_f
        _c12 = b*k_r
        _c15 = _c5*k_f
        _c16 = _c7*k_r
        _c18 = 1/m
        _c23 = 1/J_y
        out[_i, 0] = z__dot
        out[_i, 1] = theta__dot
        out[_i, 2] = _c18*(-_c1*theta__dot - _c11*theta + b*c_r*theta__dot + b*k_r*theta + c_f*y_f__dot - c_f*z__dot + c_r*y_r__dot - c_r*z__dot + k_f*y_f - k_f*z + k_r*y_r - k_r*z)
        out[_i, 3] = _c23*(-_c1*z__dot - _c11*z - _c12*y_r - _c15*theta - _c16*theta - _c2*y_r__dot - _c6*theta__dot - _c8*theta__dot + a*c_f*y_f__dot + a*k_f*y_f + b*c_r*z__dot + b*k_r*z)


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
        _c0 = c_f + c_r
        _c1 = a*c_f
        _c2 = b*c_r
        _c3 = -_c2
        _c4 = _c1 + _c3
        _c5 = a**2
        _c6 = _c5*c_f
        _c7 = b**2
        _c8 = _c7*c_r
        _c9 = _c6 + _c8
        _c10 = k_f + k_r
        _c11 = a*k_f
        _c12 = b*k_r
        _c13 = -_c12
        _c14 = _c11 + _c13
        _c15 = _c5*k_f
        _c16 = _c7*k_r
        _c17 = _c15 + _c16
        _c18 = 1/m
        _c23 = 1/J_y
        _c51 = -_c14
        _c52 = -_c4
        out[_i, 0, 2] = 1
        out[_i, 1, 3] = 1
        out[_i, 2, 0] = -_c10*_c18
        out[_i, 2, 1] = _c18*_c51
        out[_i, 2, 2] = -_c0*_c18
        out[_i, 2, 3] = _c18*_c52
        out[_i, 3, 0] = _c23*_c51
        out[_i, 3, 1] = -_c17*_c23
        out[_i, 3, 2] = _c23*_c52
        out[_i, 3, 3] = -_c23*_c9


def outputs_kernel(state, inputs, input_rates, params, out):
    """Row by row, outputs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        a = params[_i, 6]
        b = params[_i, 7]
        z = state[_i, 0]
        theta = state[_i, 1]
        y_f = inputs[_i, 0]
        y_r = inputs[_i, 1]
        _c53 = a*theta + z
        _c54 = b*theta - z
        out[_i, 0] = z
        out[_i, 1] = theta
        out[_i, 2] = _c53 - y_f
        out[_i, 3] = -_c54 - y_r
        out[_i, 4] = _c53
        out[_i, 5] = -_c54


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
        _c0 = c_f + c_r
        _c1 = a*c_f
        _c2 = b*c_r
        _c3 = -_c2
        _c4 = _c1 + _c3
        _c5 = a**2
        _c6 = _c5*c_f
        _c7 = b**2
        _c8 = _c7*c_r
        _c9 = _c6 + _c8
        _c10 = k_f + k_r
        _c11 = a*k_f
        _c12 = b*k_r
        _c13 = -_c12
        _c14 = _c11 + _c13
        _c15 = _c5*k_f
        _c16 = _c7*k_r
        _c17 = _c15 + _c16
        _c18 = 1/m
        _c19 = -_c10*_c18
        _c20 = -_c14*_c18
        _c21 = -_c0*_c18
        _c22 = -_c18*_c4
        _c23 = 1/J_y
        _c24 = -_c14*_c23
        _c25 = -_c17*_c23
        _c26 = -_c23*_c4
        _c27 = -_c23*_c9
        out[_i, 0, 2] = 1
        out[_i, 1, 3] = 1
        out[_i, 2, 0] = _c19
        out[_i, 2, 1] = _c20
        out[_i, 2, 2] = _c21
        out[_i, 2, 3] = _c22
        out[_i, 3, 0] = _c24
        out[_i, 3, 1] = _c25
        out[_i, 3, 2] = _c26
        out[_i, 3, 3] = _c27
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 0, 3] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 1, 2] = 0.0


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
        k_f = params[2, _i]
        k_r = params[3, _i]
        c_f = params[4, _i]
        c_r = params[5, _i]
        a = params[6, _i]
        b = params[7, _i]
        _c1 = a*c_f
        _c2 = b*c_r
        _c5 = a**2
        _c6 = _c5*c_f
        _c7 = b**2
        _c8 = _c7*c_r
        _c12 = b*k_r
        _c18 = 1/m
        _c23 = 1/J_y
        _c28 = _c18*c_f
        _c29 = _c18*c_r
        _c30 = _c1*_c23
        _c31 = -_c2*_c23
        _c32 = c_f**2
        _c33 = J_y*_c32
        _c34 = _c32*m
        _c35 = J_y*c_f
        _c36 = _c35*c_r - a*b*c_f*c_r*m
        _c37 = _c23/m**2
        _c38 = _c37*(J_y*k_f*m - _c33 - _c34*_c5 - _c36)
        _c39 = c_r**2
        _c40 = J_y*_c39
        _c41 = _c39*m
        _c42 = _c37*(J_y*k_r*m - _c36 - _c40 - _c41*_c7)
        _c43 = _c8*m
        _c44 = _c18/J_y**2
        _c45 = _c44*(J_y*a*k_f*m + J_y*b*c_f*c_r - _c1*_c43 - _c33*a - _c34*a**3)
        _c46 = J_y*c_r
        _c47 = J_y*m
        _c48 = _c6*m
        _c49 = _c44*(-_c1*_c46 - _c12*_c47 + _c2*_c48 + _c40*b + _c41*b**3)
        out[_i, 0, 0] = _c28
        out[_i, 0, 1] = _c29
        out[_i, 1, 0] = _c30
        out[_i, 1, 1] = _c31
        out[_i, 2, 0] = _c38
        out[_i, 2, 1] = _c42
        out[_i, 3, 0] = _c45
        out[_i, 3, 1] = _c49


def output_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, output_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        a = params[6, _i]
        b = params[7, _i]
        _c50 = -b
        out[_i, 0, 0] = 1
        out[_i, 1, 1] = 1
        out[_i, 2, 0] = 1
        out[_i, 2, 1] = a
        out[_i, 3, 0] = 1
        out[_i, 3, 1] = _c50
        out[_i, 4, 0] = 1
        out[_i, 4, 1] = a
        out[_i, 5, 0] = 1
        out[_i, 5, 1] = _c50
        if fill:
            out[_i, 0, 1] = 0.0
            out[_i, 0, 2] = 0.0
            out[_i, 0, 3] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 2] = 0.0
            out[_i, 1, 3] = 0.0
            out[_i, 2, 2] = 0.0
            out[_i, 2, 3] = 0.0
            out[_i, 3, 2] = 0.0
            out[_i, 3, 3] = 0.0
            out[_i, 4, 2] = 0.0
            out[_i, 4, 3] = 0.0
            out[_i, 5, 2] = 0.0
            out[_i, 5, 3] = 0.0


def feedthrough_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, feedthrough_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        out[_i, 2, 0] = -1
        out[_i, 3, 1] = -1
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 2, 1] = 0.0
            out[_i, 3, 0] = 0.0
            out[_i, 4, 0] = 0.0
            out[_i, 4, 1] = 0.0
            out[_i, 5, 0] = 0.0
            out[_i, 5, 1] = 0.0


def tf_pair(output, input, *, m=2000.0, J_y=2500.0, k_f=30000.0, k_r=30000.0, c_f=3000.0, c_r=3000.0, a=1.5, b=1.0, equilibrium=None):
    """Numerator and denominator of one output/input pair (names as in OUTPUTS, INPUTS).

    Parameters
    ----------
    output, input : str
        Names as in OUTPUTS and INPUTS.
    m : float or array_like, default 2000.0
        body mass [kg]
    J_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 3000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 3000.0
        rear damping coefficient [N*s/m]
    a : float or array_like, default 1.5
        CG to front axle [m]
    b : float or array_like, default 1.0
        CG to rear axle [m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    (num, den) : tuple of numpy.ndarray
        Highest power of s first; num zero-padded to the denominator's length.
    """
    _k, _j = OUTPUTS.index(output), INPUTS.index(input)  # names no parameter can take
    num = tf_num(m=m, J_y=J_y, k_f=k_f, k_r=k_r, c_f=c_f, c_r=c_r, a=a, b=b, equilibrium=equilibrium)[..., _k, _j, :]
    return num, tf_den(m=m, J_y=J_y, k_f=k_f, k_r=k_r, c_f=c_f, c_r=c_r, a=a, b=b, equilibrium=equilibrium)
