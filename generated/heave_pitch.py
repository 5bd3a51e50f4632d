# symveh-generated: written by `symveh generate` from heave_pitch.py; do not edit by hand.
# model-sha256: 50f9e6979a381962e0ca7840b1ab40a450a9d34c0f97d9d104986ecb8f0f24cd
# sympy-version: 1.14.0
# symveh-version: 0.1.0
# body-sha256: 4324a5bf7f616db4789c6bd831ebed6dfa8266e79fff8da7f3dd0580e02c75c3
"""Generated numeric code for the model 'heave_pitch': Heave and pitch of the bicycle model, with a front-rear interconnection.

Plain numpy, vectorized over parameter arrays: every argument broadcasts,
and every matrix comes back with its axes last, shape (..., rows, cols).
"""

import math

import numpy

MODEL = 'heave_pitch'
PARAMETERS = ('m', 'I_y', 'a', 'b', 'k_f', 'k_r', 'c_f', 'c_r', 'k_ic_sum', 'k_ic_diff')
UNITS = {'m': 'kg', 'I_y': 'kg*m**2', 'a': 'm', 'b': 'm', 'k_f': 'N/m', 'k_r': 'N/m', 'c_f': 'N*s/m', 'c_r': 'N*s/m', 'k_ic_sum': 'N/m', 'k_ic_diff': 'N/m'}
DEFAULTS = {'m': 2000.0, 'I_y': 2500.0, 'a': 1.25, 'b': 1.25, 'k_f': 30000.0, 'k_r': 30000.0, 'c_f': 2000.0, 'c_r': 2000.0, 'k_ic_sum': 0.0, 'k_ic_diff': 0.0}
COORDINATES = ('z', 'theta')
INPUTS = ('y_f', 'y_r')
OUTPUTS = ('z', 'theta', 'front_deflection', 'rear_deflection')
INTERNAL_STATES = ()
STATES = ('z', 'theta', 'p_z', 'p_theta')
NONLINEAR_STATES = ('z', 'theta', 'z_dot', 'theta_dot')
FORMS = 'agree'
FORMS_DETAIL = 'Newton and Lagrange forms agree for every coordinate.'
NUM_DEGREE = ((3, 3), (3, 3), (4, 3), (3, 4))
OPERATING_POINT = 'closed form'



class EquilibriumError(RuntimeError):
    """No static equilibrium the model can rest in, for some parameter set."""

def mass_matrix(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Mass matrix M of the linear model.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _M = numpy.zeros((4,) + shape)
    _M[0] = m
    _M[3] = I_y
    _M = numpy.moveaxis(_M.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _M


def damping_matrix(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Damping matrix C of the linear model.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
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


def stiffness_matrix(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Stiffness matrix K of the linear model.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    K : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _c5 = a**2
    _c7 = b**2
    _c10 = 2*k_ic_sum
    _c12 = a*k_f
    _c13 = a*k_ic_sum
    _c14 = b*k_ic_sum
    _c15 = b*k_r
    _c16 = _c12 + _c13 - _c14 - _c15
    _c17 = a*k_ic_diff
    _c18 = _c17*b
    _c19 = _c5*k_f
    _c20 = _c7*k_r
    _c21 = _c13*b
    _c22 = _c5*k_ic_diff
    _c23 = (1/2)*_c22
    _c24 = _c5*k_ic_sum
    _c25 = (1/2)*_c24
    _c26 = _c7*k_ic_diff
    _c27 = (1/2)*_c26
    _c28 = _c7*k_ic_sum
    _c29 = (1/2)*_c28
    _K = numpy.zeros((4,) + shape)
    numpy.add(_c10 + k_f, k_r, out=_K[0:1])
    _K[1] = _c16
    _K[2] = _c16
    numpy.add(_c18 + _c19 + _c20 + _c23 + _c25 + _c27 + _c29, -_c21, out=_K[3:4])
    _K = numpy.moveaxis(_K.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _K


def input_matrix(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Input matrix B0 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _c12 = a*k_f
    _c13 = a*k_ic_sum
    _c14 = b*k_ic_sum
    _c15 = b*k_r
    _c17 = a*k_ic_diff
    _c33 = (1/2)*_c13
    _c34 = (1/2)*_c14
    _c35 = (1/2)*_c17
    _c36 = b*k_ic_diff
    _c37 = (1/2)*_c36
    _c38 = _c35 + _c37
    _B0 = numpy.zeros((4,) + shape)
    numpy.add(k_ic_sum, k_f, out=_B0[0:1])
    numpy.add(k_ic_sum, k_r, out=_B0[1:2])
    numpy.add(_c12 + _c33 + _c38, -_c34, out=_B0[2:3])
    numpy.add(-_c15 - _c34 - _c38, (1/2)*a*k_ic_sum, out=_B0[3:4])
    _B0 = numpy.moveaxis(_B0.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _B0


def input_rate_matrix(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Input-rate matrix B1 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B1 : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _c2 = b*c_r
    _B1 = numpy.zeros((4,) + shape)
    _B1[0] = c_f
    _B1[1] = c_r
    numpy.multiply(c_f, a, out=_B1[2:3])
    numpy.negative(_c2, out=_B1[3:4])
    _B1 = numpy.moveaxis(_B1.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _B1


def state_coupling_matrix(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Coupling Kw of the internal states into the coordinates' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Kw : numpy.ndarray, shape (..., 2, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _Kw = numpy.zeros((0,) + shape)
    _Kw = numpy.moveaxis(_Kw.reshape((2, 0) + shape), (0, 1), (-2, -1))
    return _Kw


def state_rate_matrix(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Rate matrix E of the internal states' first-order equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    E : numpy.ndarray, shape (..., 0, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _E = numpy.zeros((0,) + shape)
    _E = numpy.moveaxis(_E.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _E


def state_coordinate_matrix(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Coordinate matrix Gq of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gq : numpy.ndarray, shape (..., 0, 2)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _Gq = numpy.zeros((0,) + shape)
    _Gq = numpy.moveaxis(_Gq.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Gq


def state_velocity_matrix(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Velocity matrix Gv of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gv : numpy.ndarray, shape (..., 0, 2)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _Gv = numpy.zeros((0,) + shape)
    _Gv = numpy.moveaxis(_Gv.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Gv


def state_self_matrix(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Matrix Gw of the internal states in their own equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gw : numpy.ndarray, shape (..., 0, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _Gw = numpy.zeros((0,) + shape)
    _Gw = numpy.moveaxis(_Gw.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _Gw


def state_equation_input_matrix(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Input matrix Hu of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Hu : numpy.ndarray, shape (..., 0, 2)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _Hu = numpy.zeros((0,) + shape)
    _Hu = numpy.moveaxis(_Hu.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Hu


def state_equation_input_rate_matrix(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Input-rate matrix Hd of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Hd : numpy.ndarray, shape (..., 0, 2)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _Hd = numpy.zeros((0,) + shape)
    _Hd = numpy.moveaxis(_Hd.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Hd


def internal_states_at_rest(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """The internal states at the static equilibrium (the linear model's operating point).

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    w : numpy.ndarray, shape (..., 0)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _w = numpy.zeros((0,) + shape)
    _w = numpy.moveaxis(_w.reshape((0,) + shape), (0,), (-1,))
    return _w


def state_matrix(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """State matrix A of x' = A x + B u.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 4, 4)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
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
    _c10 = 2*k_ic_sum
    _c11 = _c10 + k_f + k_r
    _c12 = a*k_f
    _c13 = a*k_ic_sum
    _c14 = b*k_ic_sum
    _c15 = b*k_r
    _c16 = _c12 + _c13 - _c14 - _c15
    _c17 = a*k_ic_diff
    _c18 = _c17*b
    _c19 = _c5*k_f
    _c20 = _c7*k_r
    _c22 = _c5*k_ic_diff
    _c24 = _c5*k_ic_sum
    _c26 = _c7*k_ic_diff
    _c28 = _c7*k_ic_sum
    _c41 = m**(-1.0)
    _c46 = I_y**(-1.0)
    _A = numpy.zeros((16,) + shape)
    _A[2] = 1
    _A[7] = 1
    numpy.multiply(-_c11, _c41, out=_A[8:9])
    numpy.multiply(-_c16, _c41, out=_A[9:10])
    numpy.multiply(-_c0, _c41, out=_A[10:11])
    numpy.multiply(-_c4, _c41, out=_A[11:12])
    numpy.multiply(-_c16, _c46, out=_A[12:13])
    numpy.multiply(-1/2*_c46, -_c10*a*b + 2*_c18 + 2*_c19 + 2*_c20 + _c22 + _c24 + _c26 + _c28, out=_A[13:14])
    numpy.multiply(-_c4, _c46, out=_A[14:15])
    numpy.multiply(-_c46, _c9, out=_A[15:16])
    _A = numpy.moveaxis(_A.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _A


def state_input_matrix(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Input matrix B of x' = A x + B u.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B : numpy.ndarray, shape (..., 4, 2)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _c1 = a*c_f
    _c2 = b*c_r
    _c5 = a**2
    _c7 = b**2
    _c8 = _c7*c_r
    _c12 = a*k_f
    _c13 = a*k_ic_sum
    _c14 = b*k_ic_sum
    _c15 = b*k_r
    _c17 = a*k_ic_diff
    _c36 = b*k_ic_diff
    _c41 = m**(-1.0)
    _c46 = I_y**(-1.0)
    _c55 = c_f**2
    _c56 = I_y*_c55
    _c57 = _c55*m
    _c58 = I_y*c_f
    _c59 = -I_y*k_ic_sum*m + _c58*c_r - a*b*c_f*c_r*m
    _c60 = _c46/m**2
    _c62 = c_r**2
    _c64 = I_y*m
    _c65 = _c14*_c64
    _c66 = 2*_c64
    _c67 = _c8*m
    _c68 = 2*_c1
    _c69 = _c17*_c64 + _c36*_c64
    _c70 = (1/2)*_c41/I_y**2
    _c72 = I_y*c_r
    _B = numpy.zeros((8,) + shape)
    numpy.multiply(_c41, c_f, out=_B[0:1])
    numpy.multiply(_c41, c_r, out=_B[1:2])
    numpy.multiply(_c1, _c46, out=_B[2:3])
    numpy.multiply(-_c2, _c46, out=_B[3:4])
    numpy.multiply(_c60, I_y*k_f*m - _c5*_c57 - _c56 - _c59, out=_B[4:5])
    numpy.multiply(_c60, -I_y*_c62 + I_y*k_r*m - _c59 - _c62*_c7*m, out=_B[5:6])
    numpy.multiply(_c70, _c12*_c66 + _c13*_c64 + 2*_c2*_c58 - 2*_c56*a - 2*_c57*a**3 - _c65 - _c67*_c68 + _c69, out=_B[6:7])
    numpy.multiply(_c70, 2*I_y*_c62*b + I_y*a*k_ic_sum*m - _c15*_c66 + 2*_c5*b*c_f*c_r*m + 2*_c62*b**3*m - _c65 - _c68*_c72 - _c69, out=_B[7:8])
    _B = numpy.moveaxis(_B.reshape((4, 2) + shape), (0, 1), (-2, -1))
    return _B


def output_matrix(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Output matrix C of y = C x + D u.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 4, 4)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _C = numpy.zeros((16,) + shape)
    _C[0] = 1
    _C[5] = 1
    _C[8] = 1
    _C[9] = a
    _C[12] = 1
    numpy.negative(b, out=_C[13:14])
    _C = numpy.moveaxis(_C.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _C


def feedthrough_matrix(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Feedthrough matrix D of y = C x + D u.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    D : numpy.ndarray, shape (..., 4, 2)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _D = numpy.zeros((8,) + shape)
    _D[4] = -1
    _D[7] = -1
    _D = numpy.moveaxis(_D.reshape((4, 2) + shape), (0, 1), (-2, -1))
    return _D


def state_space(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """State space A, B, C, D in one call (shared subexpressions computed once).

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 4, 4)
    B : numpy.ndarray, shape (..., 4, 2)
    C : numpy.ndarray, shape (..., 4, 4)
    D : numpy.ndarray, shape (..., 4, 2)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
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
    _c10 = 2*k_ic_sum
    _c11 = _c10 + k_f + k_r
    _c12 = a*k_f
    _c13 = a*k_ic_sum
    _c14 = b*k_ic_sum
    _c15 = b*k_r
    _c16 = _c12 + _c13 - _c14 - _c15
    _c17 = a*k_ic_diff
    _c18 = _c17*b
    _c19 = _c5*k_f
    _c20 = _c7*k_r
    _c22 = _c5*k_ic_diff
    _c24 = _c5*k_ic_sum
    _c26 = _c7*k_ic_diff
    _c28 = _c7*k_ic_sum
    _c36 = b*k_ic_diff
    _c41 = m**(-1.0)
    _c46 = I_y**(-1.0)
    _c55 = c_f**2
    _c56 = I_y*_c55
    _c57 = _c55*m
    _c58 = I_y*c_f
    _c59 = -I_y*k_ic_sum*m + _c58*c_r - a*b*c_f*c_r*m
    _c60 = _c46/m**2
    _c62 = c_r**2
    _c64 = I_y*m
    _c65 = _c14*_c64
    _c66 = 2*_c64
    _c67 = _c8*m
    _c68 = 2*_c1
    _c69 = _c17*_c64 + _c36*_c64
    _c70 = (1/2)*_c41/I_y**2
    _c72 = I_y*c_r
    _A = numpy.zeros((16,) + shape)
    _A[2] = 1
    _A[7] = 1
    numpy.multiply(-_c11, _c41, out=_A[8:9])
    numpy.multiply(-_c16, _c41, out=_A[9:10])
    numpy.multiply(-_c0, _c41, out=_A[10:11])
    numpy.multiply(-_c4, _c41, out=_A[11:12])
    numpy.multiply(-_c16, _c46, out=_A[12:13])
    numpy.multiply(-1/2*_c46, -_c10*a*b + 2*_c18 + 2*_c19 + 2*_c20 + _c22 + _c24 + _c26 + _c28, out=_A[13:14])
    numpy.multiply(-_c4, _c46, out=_A[14:15])
    numpy.multiply(-_c46, _c9, out=_A[15:16])
    _A = numpy.moveaxis(_A.reshape((4, 4) + shape), (0, 1), (-2, -1))
    _B = numpy.zeros((8,) + shape)
    numpy.multiply(_c41, c_f, out=_B[0:1])
    numpy.multiply(_c41, c_r, out=_B[1:2])
    numpy.multiply(_c1, _c46, out=_B[2:3])
    numpy.multiply(-_c2, _c46, out=_B[3:4])
    numpy.multiply(_c60, I_y*k_f*m - _c5*_c57 - _c56 - _c59, out=_B[4:5])
    numpy.multiply(_c60, -I_y*_c62 + I_y*k_r*m - _c59 - _c62*_c7*m, out=_B[5:6])
    numpy.multiply(_c70, _c12*_c66 + _c13*_c64 + 2*_c2*_c58 - 2*_c56*a - 2*_c57*a**3 - _c65 - _c67*_c68 + _c69, out=_B[6:7])
    numpy.multiply(_c70, 2*I_y*_c62*b + I_y*a*k_ic_sum*m - _c15*_c66 + 2*_c5*b*c_f*c_r*m + 2*_c62*b**3*m - _c65 - _c68*_c72 - _c69, out=_B[7:8])
    _B = numpy.moveaxis(_B.reshape((4, 2) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((16,) + shape)
    _C[0] = 1
    _C[5] = 1
    _C[8] = 1
    _C[9] = a
    _C[12] = 1
    numpy.negative(b, out=_C[13:14])
    _C = numpy.moveaxis(_C.reshape((4, 4) + shape), (0, 1), (-2, -1))
    _D = numpy.zeros((8,) + shape)
    _D[4] = -1
    _D[7] = -1
    _D = numpy.moveaxis(_D.reshape((4, 2) + shape), (0, 1), (-2, -1))
    return _A, _B, _C, _D


def rhs(state, inputs, input_rates, *, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0):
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
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]

    Returns
    -------
    xdot : numpy.ndarray, shape (..., 4)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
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
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(z), numpy.shape(theta), numpy.shape(z__dot), numpy.shape(theta__dot), numpy.shape(y_f), numpy.shape(y_r), numpy.shape(y_f__dot), numpy.shape(y_r__dot))
    _c1 = a*c_f
    _c2 = b*c_r
    _c5 = a**2
    _c6 = _c5*c_f
    _c7 = b**2
    _c8 = _c7*c_r
    _c10 = 2*k_ic_sum
    _c12 = a*k_f
    _c13 = a*k_ic_sum
    _c14 = b*k_ic_sum
    _c15 = b*k_r
    _c17 = a*k_ic_diff
    _c19 = _c5*k_f
    _c20 = _c7*k_r
    _c22 = _c5*k_ic_diff
    _c23 = (1/2)*_c22
    _c24 = _c5*k_ic_sum
    _c25 = (1/2)*_c24
    _c26 = _c7*k_ic_diff
    _c27 = (1/2)*_c26
    _c28 = _c7*k_ic_sum
    _c29 = (1/2)*_c28
    _c34 = (1/2)*_c14
    _c35 = (1/2)*_c17
    _c36 = b*k_ic_diff
    _c37 = (1/2)*_c36
    _c41 = m**(-1.0)
    _c46 = I_y**(-1.0)
    _c75 = a*theta
    _xdot = numpy.zeros((4,) + shape)
    _xdot[0] = z__dot
    _xdot[1] = theta__dot
    numpy.multiply(_c41, -_c1*theta__dot - _c10*z - _c12*theta - _c13*theta + _c14*theta + _c15*theta + _c2*theta__dot + c_f*y_f__dot - c_f*z__dot + c_r*y_r__dot - c_r*z__dot + k_f*y_f - k_f*z + k_ic_sum*y_f + k_ic_sum*y_r + k_r*y_r - k_r*z, out=_xdot[2:3])
    numpy.multiply(_c46, -_c1*z__dot - _c12*z - _c13*z - _c15*y_r - _c19*theta - _c2*y_r__dot - _c20*theta - _c23*theta - _c25*theta - _c27*theta - _c29*theta - _c34*y_f - _c34*y_r - _c35*y_r - _c36*_c75 - _c37*y_r - _c6*theta__dot - _c8*theta__dot + a*b*k_ic_sum*theta + a*c_f*y_f__dot + a*k_f*y_f + (1/2)*a*k_ic_diff*y_f + (1/2)*a*k_ic_sum*y_f + (1/2)*a*k_ic_sum*y_r + b*c_r*z__dot + (1/2)*b*k_ic_diff*y_f + b*k_ic_sum*z + b*k_r*z, out=_xdot[3:4])
    _xdot = numpy.moveaxis(_xdot.reshape((4,) + shape), (0,), (-1,))
    return _xdot


def rhs_jacobian(state, inputs, input_rates, *, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0):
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
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]

    Returns
    -------
    jacobian : numpy.ndarray, shape (..., 4, 4)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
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
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(z), numpy.shape(theta), numpy.shape(z__dot), numpy.shape(theta__dot), numpy.shape(y_f), numpy.shape(y_r), numpy.shape(y_f__dot), numpy.shape(y_r__dot))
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
    _c10 = 2*k_ic_sum
    _c11 = _c10 + k_f + k_r
    _c12 = a*k_f
    _c13 = a*k_ic_sum
    _c14 = b*k_ic_sum
    _c15 = b*k_r
    _c16 = _c12 + _c13 - _c14 - _c15
    _c17 = a*k_ic_diff
    _c18 = _c17*b
    _c19 = _c5*k_f
    _c20 = _c7*k_r
    _c21 = _c13*b
    _c22 = _c5*k_ic_diff
    _c23 = (1/2)*_c22
    _c24 = _c5*k_ic_sum
    _c25 = (1/2)*_c24
    _c26 = _c7*k_ic_diff
    _c27 = (1/2)*_c26
    _c28 = _c7*k_ic_sum
    _c29 = (1/2)*_c28
    _c30 = _c18 + _c19 + _c20 - _c21 + _c23 + _c25 + _c27 + _c29
    _c41 = m**(-1.0)
    _c46 = I_y**(-1.0)
    _c76 = -_c16
    _c77 = -_c4
    _jacobian = numpy.zeros((16,) + shape)
    _jacobian[2] = 1
    _jacobian[7] = 1
    numpy.multiply(-_c11, _c41, out=_jacobian[8:9])
    numpy.multiply(_c41, _c76, out=_jacobian[9:10])
    numpy.multiply(-_c0, _c41, out=_jacobian[10:11])
    numpy.multiply(_c41, _c77, out=_jacobian[11:12])
    numpy.multiply(_c46, _c76, out=_jacobian[12:13])
    numpy.multiply(-_c30, _c46, out=_jacobian[13:14])
    numpy.multiply(_c46, _c77, out=_jacobian[14:15])
    numpy.multiply(-_c46, _c9, out=_jacobian[15:16])
    _jacobian = numpy.moveaxis(_jacobian.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _jacobian


def outputs(state, inputs, input_rates, *, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0):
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
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]

    Returns
    -------
    y : numpy.ndarray, shape (..., 4)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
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
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff), numpy.shape(z), numpy.shape(theta), numpy.shape(z__dot), numpy.shape(theta__dot), numpy.shape(y_f), numpy.shape(y_r), numpy.shape(y_f__dot), numpy.shape(y_r__dot))
    _c75 = a*theta
    _y = numpy.zeros((4,) + shape)
    _y[0] = z
    _y[1] = theta
    numpy.add(_c75 + z, -y_f, out=_y[2:3])
    numpy.add(-y_r + z, -b*theta, out=_y[3:4])
    _y = numpy.moveaxis(_y.reshape((4,) + shape), (0,), (-1,))
    return _y


def static_equilibrium(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0):
    """Static equilibrium: the coordinates (then the internal states) at rest (closed form).

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]

    Returns
    -------
    coordinates : numpy.ndarray, shape (..., 2)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _coordinates = numpy.zeros((2,) + shape)
    _coordinates = numpy.moveaxis(_coordinates.reshape((2,) + shape), (0,), (-1,))
    return _coordinates


def tf_den(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Denominator det(M s^2 + C s + K), highest power of s first.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    den : numpy.ndarray, shape (..., 5)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _c1 = a*c_f
    _c2 = b*c_r
    _c5 = a**2
    _c6 = _c5*c_f
    _c7 = b**2
    _c8 = _c7*c_r
    _c10 = 2*k_ic_sum
    _c12 = a*k_f
    _c13 = a*k_ic_sum
    _c14 = b*k_ic_sum
    _c15 = b*k_r
    _c17 = a*k_ic_diff
    _c18 = _c17*b
    _c19 = _c5*k_f
    _c20 = _c7*k_r
    _c21 = _c13*b
    _c22 = _c5*k_ic_diff
    _c23 = (1/2)*_c22
    _c24 = _c5*k_ic_sum
    _c25 = (1/2)*_c24
    _c26 = _c7*k_ic_diff
    _c27 = (1/2)*_c26
    _c28 = _c7*k_ic_sum
    _c29 = (1/2)*_c28
    _c36 = b*k_ic_diff
    _c58 = I_y*c_f
    _c67 = _c8*m
    _c72 = I_y*c_r
    _c78 = _c67 + _c72
    _c79 = _c58 + _c6*m
    _c80 = _c27*m
    _c81 = _c23*m
    _c82 = _c18*m
    _c83 = _c21*m
    _c84 = _c1*_c2
    _c85 = I_y*k_f
    _c86 = _c8*c_f + _c85
    _c87 = I_y*k_r
    _c88 = _c6*c_r + _c87
    _c89 = _c29*m
    _c90 = _c20*m + _c89
    _c91 = _c25*m
    _c92 = _c19*m + _c91
    _c93 = _c1*_c15
    _c94 = _c12*_c2
    _c95 = (1/2)*_c8
    _c96 = _c20*c_f + _c27*c_f + _c29*c_f + _c8*k_f + _c95*k_ic_diff + _c95*k_ic_sum
    _c97 = (1/2)*_c6
    _c98 = _c19*c_r + _c23*c_r + _c25*c_r + _c6*k_r + _c97*k_ic_diff + _c97*k_ic_sum
    _c99 = _c21*k_f
    _c100 = _c12*_c15
    _c101 = (1/2)*k_ic_diff
    _c102 = (1/2)*k_ic_sum
    _c103 = _c101*_c20 + _c102*_c20 + _c20*k_f + _c26*k_ic_sum + _c27*k_f + _c29*k_f
    _c104 = _c101*_c19 + _c102*_c19 + _c19*k_r + _c22*k_ic_sum + _c23*k_r + _c25*k_r
    _den = numpy.zeros((5,) + shape)
    numpy.multiply(I_y, m, out=_den[0:1])
    numpy.add(_c78, _c79, out=_den[1:2])
    numpy.add(_c80 + _c81 + _c82 - _c83 + 2*_c84 + _c86 + _c88 + _c90 + _c92, I_y*_c10, out=_den[2:3])
    numpy.add(_c1*_c14 + _c1*_c36 + _c13*_c2 + 2*_c93 + 2*_c94 + _c96 + _c98, _c17*_c2, out=_den[3:4])
    numpy.add(_c10*_c18 + 2*_c100 + _c103 + _c104 + _c12*_c36 + _c13*_c15 + _c99, _c15*_c17, out=_den[4:5])
    _den = numpy.moveaxis(_den.reshape((5,) + shape), (0,), (-1,))
    return _den


def tf_num(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Numerators of every output/input pair, highest power first, zero-padded to the denominator's length.

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    num : numpy.ndarray, shape (..., 4, 2, 5)

    Index as num[..., OUTPUTS.index(y), INPUTS.index(u), :].
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _c1 = a*c_f
    _c2 = b*c_r
    _c5 = a**2
    _c6 = _c5*c_f
    _c7 = b**2
    _c8 = _c7*c_r
    _c12 = a*k_f
    _c13 = a*k_ic_sum
    _c14 = b*k_ic_sum
    _c15 = b*k_r
    _c17 = a*k_ic_diff
    _c18 = _c17*b
    _c19 = _c5*k_f
    _c20 = _c7*k_r
    _c21 = _c13*b
    _c22 = _c5*k_ic_diff
    _c23 = (1/2)*_c22
    _c24 = _c5*k_ic_sum
    _c25 = (1/2)*_c24
    _c26 = _c7*k_ic_diff
    _c27 = (1/2)*_c26
    _c28 = _c7*k_ic_sum
    _c29 = (1/2)*_c28
    _c33 = (1/2)*_c13
    _c34 = (1/2)*_c14
    _c35 = (1/2)*_c17
    _c36 = b*k_ic_diff
    _c37 = (1/2)*_c36
    _c58 = I_y*c_f
    _c64 = I_y*m
    _c67 = _c8*m
    _c72 = I_y*c_r
    _c78 = _c67 + _c72
    _c79 = _c58 + _c6*m
    _c80 = _c27*m
    _c81 = _c23*m
    _c82 = _c18*m
    _c83 = _c21*m
    _c84 = _c1*_c2
    _c85 = I_y*k_f
    _c86 = _c8*c_f + _c85
    _c87 = I_y*k_r
    _c88 = _c6*c_r + _c87
    _c89 = _c29*m
    _c90 = _c20*m + _c89
    _c91 = _c25*m
    _c92 = _c19*m + _c91
    _c93 = _c1*_c15
    _c94 = _c12*_c2
    _c95 = (1/2)*_c8
    _c96 = _c20*c_f + _c27*c_f + _c29*c_f + _c8*k_f + _c95*k_ic_diff + _c95*k_ic_sum
    _c97 = (1/2)*_c6
    _c98 = _c19*c_r + _c23*c_r + _c25*c_r + _c6*k_r + _c97*k_ic_diff + _c97*k_ic_sum
    _c99 = _c21*k_f
    _c100 = _c12*_c15
    _c101 = (1/2)*k_ic_diff
    _c102 = (1/2)*k_ic_sum
    _c103 = _c101*_c20 + _c102*_c20 + _c20*k_f + _c26*k_ic_sum + _c27*k_f + _c29*k_f
    _c104 = _c101*_c19 + _c102*_c19 + _c19*k_r + _c22*k_ic_sum + _c23*k_r + _c25*k_r
    _c105 = I_y*k_ic_sum
    _c106 = _c105 + _c84
    _c107 = _c1*_c34 + _c1*_c37 + _c2*_c33 + _c2*_c35 + _c93 + _c94
    _c108 = _c100 + _c12*_c37 + _c15*_c33 + _c15*_c35 + _c21*k_ic_diff + (1/2)*_c99
    _c109 = _c1*m
    _c110 = _c12*m
    _c111 = _c34*m
    _c112 = _c1*c_r + _c2*c_f + _c35*m + _c37*m
    _c113 = _c1*_c101 + _c1*_c102 + _c1*k_r + _c101*_c2 + _c102*_c2 + _c12*c_r + _c15*c_f + _c2*k_f + _c33*c_r + _c34*c_f + _c35*c_r + _c37*c_f
    _c114 = _c101*_c12 + _c101*_c15 + _c12*k_r + _c13*k_ic_diff + _c14*k_ic_diff + _c15*k_f + _c33*k_f + _c33*k_r + _c34*k_f + _c34*k_r + _c35*k_r + _c37*k_f
    _c115 = _c2*m
    _c116 = _c15*m
    _c117 = -_c64
    _c118 = (1/2)*_c82
    _c119 = _c118 + _c80
    _c120 = (1/2)*_c83
    _c121 = _c105 - _c120
    _c122 = -_c105 + _c120
    _c123 = _c118 + _c81
    _num = numpy.zeros((40,) + shape)
    _num[1] = _c58
    numpy.add(_c106, _c86, out=_num[2:3])
    numpy.add(_c107, _c96, out=_num[3:4])
    numpy.add(_c103, _c108, out=_num[4:5])
    _num[6] = _c72
    numpy.add(_c106, _c88, out=_num[7:8])
    numpy.add(_c107, _c98, out=_num[8:9])
    numpy.add(_c104, _c108, out=_num[9:10])
    _num[11] = _c109
    numpy.add(_c110 - _c111 + _c112, _c33*m, out=_num[12:13])
    _num[13] = _c113
    _num[14] = _c114
    numpy.negative(_c115, out=_num[16:17])
    numpy.add(-_c111 - _c112 - _c116, (1/2)*a*k_ic_sum*m, out=_num[17:18])
    numpy.negative(_c113, out=_num[18:19])
    numpy.negative(_c114, out=_num[19:20])
    _num[20] = _c117
    numpy.negative(_c78, out=_num[21:22])
    numpy.add(-_c119 - _c121 - _c87, -_c90, out=_num[22:23])
    numpy.add(_c72, -_c115*a, out=_num[26:27])
    numpy.add(-_c122 - _c123 + _c87 + _c91, -_c116*a, out=_num[27:28])
    numpy.add(_c58, -_c109*b, out=_num[31:32])
    numpy.add(-_c119 - _c122 + _c85 + _c89, -_c110*b, out=_num[32:33])
    _num[35] = _c117
    numpy.negative(_c79, out=_num[36:37])
    numpy.add(-_c121 - _c123 - _c85, -_c92, out=_num[37:38])
    _num = numpy.moveaxis(_num.reshape((4, 2, 5) + shape), (0, 1, 2), (-3, -2, -1))
    return _num


def impedance_matrices(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Matrices of Z(s) = M s^2 + C s + K of the coordinates and internal states [q; w]: M = diag(M, 0), C = [[C, 0], [-Gv, E]], K = [[K, Kw], [-Gq, -Gw]].

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 2, 2)
    C : numpy.ndarray, shape (..., 2, 2)
    K : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _c1 = a*c_f
    _c2 = b*c_r
    _c3 = -_c2
    _c4 = _c1 + _c3
    _c5 = a**2
    _c6 = _c5*c_f
    _c7 = b**2
    _c8 = _c7*c_r
    _c10 = 2*k_ic_sum
    _c12 = a*k_f
    _c13 = a*k_ic_sum
    _c14 = b*k_ic_sum
    _c15 = b*k_r
    _c16 = _c12 + _c13 - _c14 - _c15
    _c17 = a*k_ic_diff
    _c18 = _c17*b
    _c19 = _c5*k_f
    _c20 = _c7*k_r
    _c21 = _c13*b
    _c22 = _c5*k_ic_diff
    _c23 = (1/2)*_c22
    _c24 = _c5*k_ic_sum
    _c25 = (1/2)*_c24
    _c26 = _c7*k_ic_diff
    _c27 = (1/2)*_c26
    _c28 = _c7*k_ic_sum
    _c29 = (1/2)*_c28
    _M = numpy.zeros((4,) + shape)
    _M[0] = m
    _M[3] = I_y
    _M = numpy.moveaxis(_M.reshape((2, 2) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((4,) + shape)
    numpy.add(c_f, c_r, out=_C[0:1])
    _C[1] = _c4
    _C[2] = _c4
    numpy.add(_c6, _c8, out=_C[3:4])
    _C = numpy.moveaxis(_C.reshape((2, 2) + shape), (0, 1), (-2, -1))
    _K = numpy.zeros((4,) + shape)
    numpy.add(_c10 + k_f, k_r, out=_K[0:1])
    _K[1] = _c16
    _K[2] = _c16
    numpy.add(_c18 + _c19 + _c20 + _c23 + _c25 + _c27 + _c29, -_c21, out=_K[3:4])
    _K = numpy.moveaxis(_K.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _M, _C, _K


def impedance_input_matrices(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Input matrices [B0; Hu] and [B1; Hd] of the coordinates and internal states [q; w].

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 2, 2)
    B1 : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _c2 = b*c_r
    _c12 = a*k_f
    _c13 = a*k_ic_sum
    _c14 = b*k_ic_sum
    _c15 = b*k_r
    _c17 = a*k_ic_diff
    _c33 = (1/2)*_c13
    _c34 = (1/2)*_c14
    _c35 = (1/2)*_c17
    _c36 = b*k_ic_diff
    _c37 = (1/2)*_c36
    _c38 = _c35 + _c37
    _B0 = numpy.zeros((4,) + shape)
    numpy.add(k_ic_sum, k_f, out=_B0[0:1])
    numpy.add(k_ic_sum, k_r, out=_B0[1:2])
    numpy.add(_c12 + _c33 + _c38, -_c34, out=_B0[2:3])
    numpy.add(-_c15 - _c34 - _c38, (1/2)*a*k_ic_sum, out=_B0[3:4])
    _B0 = numpy.moveaxis(_B0.reshape((2, 2) + shape), (0, 1), (-2, -1))
    _B1 = numpy.zeros((4,) + shape)
    _B1[0] = c_f
    _B1[1] = c_r
    numpy.multiply(c_f, a, out=_B1[2:3])
    numpy.negative(_c2, out=_B1[3:4])
    _B1 = numpy.moveaxis(_B1.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _B0, _B1


def output_maps(*, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Output maps of y = Cq x + Cv x' + Ca x'' + Du u + Dd u' over x = [q; w] (used for the transfer functions).

    Parameters
    ----------
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Cq : numpy.ndarray, shape (..., 4, 2)
    Cv : numpy.ndarray, shape (..., 4, 2)
    Ca : numpy.ndarray, shape (..., 4, 2)
    Du : numpy.ndarray, shape (..., 4, 2)
    Dd : numpy.ndarray, shape (..., 4, 2)
    """
    m = numpy.asarray(m, dtype=float)
    I_y = numpy.asarray(I_y, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    k_f = numpy.asarray(k_f, dtype=float)
    k_r = numpy.asarray(k_r, dtype=float)
    c_f = numpy.asarray(c_f, dtype=float)
    c_r = numpy.asarray(c_r, dtype=float)
    k_ic_sum = numpy.asarray(k_ic_sum, dtype=float)
    k_ic_diff = numpy.asarray(k_ic_diff, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_y), numpy.shape(a), numpy.shape(b), numpy.shape(k_f), numpy.shape(k_r), numpy.shape(c_f), numpy.shape(c_r), numpy.shape(k_ic_sum), numpy.shape(k_ic_diff))
    _Cq = numpy.zeros((8,) + shape)
    _Cq[0] = 1
    _Cq[3] = 1
    _Cq[4] = 1
    _Cq[5] = a
    _Cq[6] = 1
    numpy.negative(b, out=_Cq[7:8])
    _Cq = numpy.moveaxis(_Cq.reshape((4, 2) + shape), (0, 1), (-2, -1))
    _Cv = numpy.zeros((8,) + shape)
    _Cv = numpy.moveaxis(_Cv.reshape((4, 2) + shape), (0, 1), (-2, -1))
    _Ca = numpy.zeros((8,) + shape)
    _Ca = numpy.moveaxis(_Ca.reshape((4, 2) + shape), (0, 1), (-2, -1))
    _Du = numpy.zeros((8,) + shape)
    _Du[4] = -1
    _Du[7] = -1
    _Du = numpy.moveaxis(_Du.reshape((4, 2) + shape), (0, 1), (-2, -1))
    _Dd = numpy.zeros((8,) + shape)
    _Dd = numpy.moveaxis(_Dd.reshape((4, 2) + shape), (0, 1), (-2, -1))
    return _Cq, _Cv, _Ca, _Du, _Dd



def static_residual(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'heave_pitch' has its static equilibrium in closed form, so it has no static_residual; call static_equilibrium() for the operating point.")


def static_jacobian(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'heave_pitch' has its static equilibrium in closed form, so it has no static_jacobian; call static_equilibrium() for the operating point.")


def rhs_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m = params[_i, 0]
        I_y = params[_i, 1]
        a = params[_i, 2]
        b = params[_i, 3]
        k_f = params[_i, 4]
        k_r = params[_i, 5]
        c_f = params[_i, 6]
        c_r = params[_i, 7]
        k_ic_sum = params[_i, 8]
        k_ic_diff = params[_i, 9]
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
        _c10 = 2*k_ic_sum
        _c12 = a*k_f
        _c13 = a*k_ic_sum
        _c14 = b*k_ic_sum
        _c15 = b*k_r
        _c17 = a*k_ic_diff
        _c19 = _c5*k_f
        _c20 = _c7*k_r
        _c22 = _c5*k_ic_diff
        _c23 = (1/2)*_c22
        _c24 = _c5*k_ic_sum
        _c25 = (1/2)*_c24
        _c26 = _c7*k_ic_diff
        _c27 = (1/2)*_c26
        _c28 = _c7*k_ic_sum
        _c29 = (1/2)*_c28
        _c34 = (1/2)*_c14
        _c35 = (1/2)*_c17
        _c36 = b*k_ic_diff
        _c37 = (1/2)*_c36
        _c41 = 1/m
        _c46 = 1/I_y
        _c75 = a*theta
        out[_i, 0] = z__dot
        out[_i, 1] = theta__dot
        out[_i, 2] = _c41*(-_c1*theta__dot - _c10*z - _c12*theta - _c13*theta + _c14*theta + _c15*theta + _c2*theta__dot + c_f*y_f__dot - c_f*z__dot + c_r*y_r__dot - c_r*z__dot + k_f*y_f - k_f*z + k_ic_sum*y_f + k_ic_sum*y_r + k_r*y_r - k_r*z)
        out[_i, 3] = _c46*(-_c1*z__dot - _c12*z - _c13*z - _c15*y_r - _c19*theta - _c2*y_r__dot - _c20*theta - _c23*theta - _c25*theta - _c27*theta - _c29*theta - _c34*y_f - _c34*y_r - _c35*y_r - _c36*_c75 - _c37*y_r - _c6*theta__dot - _c8*theta__dot + a*b*k_ic_sum*theta + a*c_f*y_f__dot + a*k_f*y_f + (1/2)*a*k_ic_diff*y_f + (1/2)*a*k_ic_sum*y_f + (1/2)*a*k_ic_sum*y_r + b*c_r*z__dot + (1/2)*b*k_ic_diff*y_f + b*k_ic_sum*z + b*k_r*z)


def rhs_jacobian_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs_jacobian of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m = params[_i, 0]
        I_y = params[_i, 1]
        a = params[_i, 2]
        b = params[_i, 3]
        k_f = params[_i, 4]
        k_r = params[_i, 5]
        c_f = params[_i, 6]
        c_r = params[_i, 7]
        k_ic_sum = params[_i, 8]
        k_ic_diff = params[_i, 9]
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
        _c10 = 2*k_ic_sum
        _c11 = _c10 + k_f + k_r
        _c12 = a*k_f
        _c13 = a*k_ic_sum
        _c14 = b*k_ic_sum
        _c15 = b*k_r
        _c16 = _c12 + _c13 - _c14 - _c15
        _c17 = a*k_ic_diff
        _c18 = _c17*b
        _c19 = _c5*k_f
        _c20 = _c7*k_r
        _c21 = _c13*b
        _c22 = _c5*k_ic_diff
        _c23 = (1/2)*_c22
        _c24 = _c5*k_ic_sum
        _c25 = (1/2)*_c24
        _c26 = _c7*k_ic_diff
        _c27 = (1/2)*_c26
        _c28 = _c7*k_ic_sum
        _c29 = (1/2)*_c28
        _c30 = _c18 + _c19 + _c20 - _c21 + _c23 + _c25 + _c27 + _c29
        _c41 = 1/m
        _c46 = 1/I_y
        _c76 = -_c16
        _c77 = -_c4
        out[_i, 0, 2] = 1
        out[_i, 1, 3] = 1
        out[_i, 2, 0] = -_c11*_c41
        out[_i, 2, 1] = _c41*_c76
        out[_i, 2, 2] = -_c0*_c41
        out[_i, 2, 3] = _c41*_c77
        out[_i, 3, 0] = _c46*_c76
        out[_i, 3, 1] = -_c30*_c46
        out[_i, 3, 2] = _c46*_c77
        out[_i, 3, 3] = -_c46*_c9


def outputs_kernel(state, inputs, input_rates, params, out):
    """Row by row, outputs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        a = params[_i, 2]
        b = params[_i, 3]
        z = state[_i, 0]
        theta = state[_i, 1]
        y_f = inputs[_i, 0]
        y_r = inputs[_i, 1]
        _c75 = a*theta
        out[_i, 0] = z
        out[_i, 1] = theta
        out[_i, 2] = _c75 - y_f + z
        out[_i, 3] = -b*theta - y_r + z


def state_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, state_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m = params[0, _i]
        I_y = params[1, _i]
        a = params[2, _i]
        b = params[3, _i]
        k_f = params[4, _i]
        k_r = params[5, _i]
        c_f = params[6, _i]
        c_r = params[7, _i]
        k_ic_sum = params[8, _i]
        k_ic_diff = params[9, _i]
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
        _c10 = 2*k_ic_sum
        _c11 = _c10 + k_f + k_r
        _c12 = a*k_f
        _c13 = a*k_ic_sum
        _c14 = b*k_ic_sum
        _c15 = b*k_r
        _c16 = _c12 + _c13 - _c14 - _c15
        _c17 = a*k_ic_diff
        _c18 = _c17*b
        _c19 = _c5*k_f
        _c20 = _c7*k_r
        _c22 = _c5*k_ic_diff
        _c24 = _c5*k_ic_sum
        _c26 = _c7*k_ic_diff
        _c28 = _c7*k_ic_sum
        _c41 = 1/m
        _c42 = -_c11*_c41
        _c43 = -_c16*_c41
        _c44 = -_c0*_c41
        _c45 = -_c4*_c41
        _c46 = 1/I_y
        _c47 = -_c16*_c46
        _c48 = -1/2*_c46*(-_c10*a*b + 2*_c18 + 2*_c19 + 2*_c20 + _c22 + _c24 + _c26 + _c28)
        _c49 = -_c4*_c46
        _c50 = -_c46*_c9
        out[_i, 0, 2] = 1
        out[_i, 1, 3] = 1
        out[_i, 2, 0] = _c42
        out[_i, 2, 1] = _c43
        out[_i, 2, 2] = _c44
        out[_i, 2, 3] = _c45
        out[_i, 3, 0] = _c47
        out[_i, 3, 1] = _c48
        out[_i, 3, 2] = _c49
        out[_i, 3, 3] = _c50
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
        I_y = params[1, _i]
        a = params[2, _i]
        b = params[3, _i]
        k_f = params[4, _i]
        k_r = params[5, _i]
        c_f = params[6, _i]
        c_r = params[7, _i]
        k_ic_sum = params[8, _i]
        k_ic_diff = params[9, _i]
        _c1 = a*c_f
        _c2 = b*c_r
        _c5 = a**2
        _c7 = b**2
        _c8 = _c7*c_r
        _c12 = a*k_f
        _c13 = a*k_ic_sum
        _c14 = b*k_ic_sum
        _c15 = b*k_r
        _c17 = a*k_ic_diff
        _c36 = b*k_ic_diff
        _c41 = 1/m
        _c46 = 1/I_y
        _c51 = _c41*c_f
        _c52 = _c41*c_r
        _c53 = _c1*_c46
        _c54 = -_c2*_c46
        _c55 = c_f**2
        _c56 = I_y*_c55
        _c57 = _c55*m
        _c58 = I_y*c_f
        _c59 = -I_y*k_ic_sum*m + _c58*c_r - a*b*c_f*c_r*m
        _c60 = _c46/m**2
        _c61 = _c60*(I_y*k_f*m - _c5*_c57 - _c56 - _c59)
        _c62 = c_r**2
        _c63 = _c60*(-I_y*_c62 + I_y*k_r*m - _c59 - _c62*_c7*m)
        _c64 = I_y*m
        _c65 = _c14*_c64
        _c66 = 2*_c64
        _c67 = _c8*m
        _c68 = 2*_c1
        _c69 = _c17*_c64 + _c36*_c64
        _c70 = (1/2)*_c41/I_y**2
        _c71 = _c70*(_c12*_c66 + _c13*_c64 + 2*_c2*_c58 - 2*_c56*a - 2*_c57*a**3 - _c65 - _c67*_c68 + _c69)
        _c72 = I_y*c_r
        _c73 = _c70*(2*I_y*_c62*b + I_y*a*k_ic_sum*m - _c15*_c66 + 2*_c5*b*c_f*c_r*m + 2*_c62*b**3*m - _c65 - _c68*_c72 - _c69)
        out[_i, 0, 0] = _c51
        out[_i, 0, 1] = _c52
        out[_i, 1, 0] = _c53
        out[_i, 1, 1] = _c54
        out[_i, 2, 0] = _c61
        out[_i, 2, 1] = _c63
        out[_i, 3, 0] = _c71
        out[_i, 3, 1] = _c73


def output_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, output_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        a = params[2, _i]
        b = params[3, _i]
        _c74 = -b
        out[_i, 0, 0] = 1
        out[_i, 1, 1] = 1
        out[_i, 2, 0] = 1
        out[_i, 2, 1] = a
        out[_i, 3, 0] = 1
        out[_i, 3, 1] = _c74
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


def tf_pair(output, input, *, m=2000.0, I_y=2500.0, a=1.25, b=1.25, k_f=30000.0, k_r=30000.0, c_f=2000.0, c_r=2000.0, k_ic_sum=0.0, k_ic_diff=0.0, equilibrium=None):
    """Numerator and denominator of one output/input pair (names as in OUTPUTS, INPUTS).

    Parameters
    ----------
    output, input : str
        Names as in OUTPUTS and INPUTS.
    m : float or array_like, default 2000.0
        body mass [kg]
    I_y : float or array_like, default 2500.0
        body pitch moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.25
        CG to front axle [m]
    b : float or array_like, default 1.25
        CG to rear axle [m]
    k_f : float or array_like, default 30000.0
        front spring rate (both front wheels, to the road) [N/m]
    k_r : float or array_like, default 30000.0
        rear spring rate (both rear wheels, to the road) [N/m]
    c_f : float or array_like, default 2000.0
        front damping coefficient [N*s/m]
    c_r : float or array_like, default 2000.0
        rear damping coefficient [N*s/m]
    k_ic_sum : float or array_like, default 0.0
        interconnection rate at the wheels against x_f + x_r (heave) [N/m]
    k_ic_diff : float or array_like, default 0.0
        interconnection rate at the wheels against x_f - x_r (pitch) [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    (num, den) : tuple of numpy.ndarray
        Highest power of s first; num zero-padded to the denominator's length.
    """
    _k, _j = OUTPUTS.index(output), INPUTS.index(input)  # names no parameter can take
    num = tf_num(m=m, I_y=I_y, a=a, b=b, k_f=k_f, k_r=k_r, c_f=c_f, c_r=c_r, k_ic_sum=k_ic_sum, k_ic_diff=k_ic_diff, equilibrium=equilibrium)[..., _k, _j, :]
    return num, tf_den(m=m, I_y=I_y, a=a, b=b, k_f=k_f, k_r=k_r, c_f=c_f, c_r=c_r, k_ic_sum=k_ic_sum, k_ic_diff=k_ic_diff, equilibrium=equilibrium)
