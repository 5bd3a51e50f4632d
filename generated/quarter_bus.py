# symveh-generated: written by `symveh generate` from quarter_bus.py; do not edit by hand.
# model-sha256: 6f60a0d3c9197dbf846c6a9af7c05f4a5feda71ea692bd6d25308c528d89f529
# sympy-version: 1.14.0
# symveh-version: 0.1.0
# body-sha256: d81b4e778ed85edee69c087529135e8afd628c26033c33385831ef527824df51
"""Generated numeric code for the model 'quarter_bus': Quarter bus with an active suspension force between body and axle.

Plain numpy, vectorized over parameter arrays: every argument broadcasts,
and every matrix comes back with its axes last, shape (..., rows, cols).
"""

import math

import numpy

MODEL = 'quarter_bus'
PARAMETERS = ('M1', 'M2', 'K1', 'K2', 'B1', 'B2')
UNITS = {'M1': 'kg', 'M2': 'kg', 'K1': 'N/m', 'K2': 'N/m', 'B1': 'N*s/m', 'B2': 'N*s/m'}
DEFAULTS = {'M1': 2500.0, 'M2': 320.0, 'K1': 80000.0, 'K2': 500000.0, 'B1': 350.0, 'B2': 15020.0}
COORDINATES = ('X1', 'X2')
INPUTS = ('U', 'W')
OUTPUTS = ('X1', 'X2', 'Y1', 'tyre_deflection', 'body_acceleration')
INTERNAL_STATES = ()
STATES = ('X1', 'X2', 'X1_dot', 'p_X2')
NONLINEAR_STATES = ('X1', 'X2', 'X1_dot', 'X2_dot')
FORMS = 'agree'
FORMS_DETAIL = 'Newton and Lagrange forms agree for every coordinate.'
NUM_DEGREE = ((2, 2), (2, 3), (2, 3), (2, 4), (4, 4))
OPERATING_POINT = 'closed form'



class EquilibriumError(RuntimeError):
    """No static equilibrium the model can rest in, for some parameter set."""

def mass_matrix(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Mass matrix M of the linear model.

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 2, 2)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _M = numpy.zeros((4,) + shape)
    _M[0] = M1
    _M[3] = M2
    _M = numpy.moveaxis(_M.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _M


def damping_matrix(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Damping matrix C of the linear model.

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 2, 2)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _c0 = -B1
    _C = numpy.zeros((4,) + shape)
    _C[0] = B1
    _C[1] = _c0
    _C[2] = _c0
    numpy.add(B1, B2, out=_C[3:4])
    _C = numpy.moveaxis(_C.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _C


def stiffness_matrix(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Stiffness matrix K of the linear model.

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    K : numpy.ndarray, shape (..., 2, 2)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _c2 = -K1
    _K = numpy.zeros((4,) + shape)
    _K[0] = K1
    _K[1] = _c2
    _K[2] = _c2
    numpy.add(K1, K2, out=_K[3:4])
    _K = numpy.moveaxis(_K.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _K


def input_matrix(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Input matrix B0 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 2, 2)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _B0 = numpy.zeros((4,) + shape)
    _B0[0] = 1
    _B0[2] = -1
    _B0[3] = K2
    _B0 = numpy.moveaxis(_B0.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _B0


def input_rate_matrix(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Input-rate matrix B1 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B1 : numpy.ndarray, shape (..., 2, 2)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _B1 = numpy.zeros((4,) + shape)
    _B1[3] = B2
    _B1 = numpy.moveaxis(_B1.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _B1


def state_coupling_matrix(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Coupling Kw of the internal states into the coordinates' equations.

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Kw : numpy.ndarray, shape (..., 2, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _Kw = numpy.zeros((0,) + shape)
    _Kw = numpy.moveaxis(_Kw.reshape((2, 0) + shape), (0, 1), (-2, -1))
    return _Kw


def state_rate_matrix(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Rate matrix E of the internal states' first-order equations.

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    E : numpy.ndarray, shape (..., 0, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _E = numpy.zeros((0,) + shape)
    _E = numpy.moveaxis(_E.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _E


def state_coordinate_matrix(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Coordinate matrix Gq of the internal states' equations.

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gq : numpy.ndarray, shape (..., 0, 2)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _Gq = numpy.zeros((0,) + shape)
    _Gq = numpy.moveaxis(_Gq.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Gq


def state_velocity_matrix(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Velocity matrix Gv of the internal states' equations.

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gv : numpy.ndarray, shape (..., 0, 2)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _Gv = numpy.zeros((0,) + shape)
    _Gv = numpy.moveaxis(_Gv.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Gv


def state_self_matrix(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Matrix Gw of the internal states in their own equations.

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gw : numpy.ndarray, shape (..., 0, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _Gw = numpy.zeros((0,) + shape)
    _Gw = numpy.moveaxis(_Gw.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _Gw


def state_equation_input_matrix(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Input matrix Hu of the internal states' equations.

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Hu : numpy.ndarray, shape (..., 0, 2)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _Hu = numpy.zeros((0,) + shape)
    _Hu = numpy.moveaxis(_Hu.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Hu


def state_equation_input_rate_matrix(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Input-rate matrix Hd of the internal states' equations.

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Hd : numpy.ndarray, shape (..., 0, 2)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _Hd = numpy.zeros((0,) + shape)
    _Hd = numpy.moveaxis(_Hd.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Hd


def internal_states_at_rest(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """The internal states at the static equilibrium (the linear model's operating point).

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    w : numpy.ndarray, shape (..., 0)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _w = numpy.zeros((0,) + shape)
    _w = numpy.moveaxis(_w.reshape((0,) + shape), (0,), (-1,))
    return _w


def state_matrix(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """State matrix A of x' = A x + B u.

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 4, 4)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _c1 = B1 + B2
    _c3 = K1 + K2
    _c4 = M1**(-1.0)
    _c5 = K1*_c4
    _c7 = B1*_c4
    _c9 = M2**(-1.0)
    _A = numpy.zeros((16,) + shape)
    _A[2] = 1
    _A[7] = 1
    numpy.negative(_c5, out=_A[8:9])
    _A[9] = _c5
    numpy.negative(_c7, out=_A[10:11])
    _A[11] = _c7
    numpy.multiply(_c9, K1, out=_A[12:13])
    numpy.multiply(-_c3, _c9, out=_A[13:14])
    numpy.multiply(_c9, B1, out=_A[14:15])
    numpy.multiply(-_c1, _c9, out=_A[15:16])
    _A = numpy.moveaxis(_A.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _A


def state_input_matrix(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Input matrix B of x' = A x + B u.

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B : numpy.ndarray, shape (..., 4, 2)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _c4 = M1**(-1.0)
    _c7 = B1*_c4
    _c9 = M2**(-1.0)
    _c14 = B2*_c9
    _c17 = B1*B2
    _B = numpy.zeros((8,) + shape)
    _B[3] = _c14
    _B[4] = _c4
    numpy.multiply(_c14, _c7, out=_B[5:6])
    numpy.negative(_c9, out=_B[6:7])
    numpy.multiply(M2**(-2.0), -B2**2 + K2*M2 - _c17, out=_B[7:8])
    _B = numpy.moveaxis(_B.reshape((4, 2) + shape), (0, 1), (-2, -1))
    return _B


def output_matrix(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Output matrix C of y = C x + D u.

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 5, 4)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _c4 = M1**(-1.0)
    _c5 = K1*_c4
    _c7 = B1*_c4
    _C = numpy.zeros((20,) + shape)
    _C[0] = 1
    _C[5] = 1
    _C[8] = 1
    _C[9] = -1
    _C[13] = 1
    numpy.negative(_c5, out=_C[16:17])
    _C[17] = _c5
    numpy.negative(_c7, out=_C[18:19])
    _C[19] = _c7
    _C = numpy.moveaxis(_C.reshape((5, 4) + shape), (0, 1), (-2, -1))
    return _C


def feedthrough_matrix(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Feedthrough matrix D of y = C x + D u.

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    D : numpy.ndarray, shape (..., 5, 2)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _c4 = M1**(-1.0)
    _c7 = B1*_c4
    _c9 = M2**(-1.0)
    _c14 = B2*_c9
    _D = numpy.zeros((10,) + shape)
    _D[7] = -1
    _D[8] = _c4
    numpy.multiply(_c14, _c7, out=_D[9:10])
    _D = numpy.moveaxis(_D.reshape((5, 2) + shape), (0, 1), (-2, -1))
    return _D


def state_space(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """State space A, B, C, D in one call (shared subexpressions computed once).

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 4, 4)
    B : numpy.ndarray, shape (..., 4, 2)
    C : numpy.ndarray, shape (..., 5, 4)
    D : numpy.ndarray, shape (..., 5, 2)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _c1 = B1 + B2
    _c3 = K1 + K2
    _c4 = M1**(-1.0)
    _c5 = K1*_c4
    _c6 = -_c5
    _c7 = B1*_c4
    _c8 = -_c7
    _c9 = M2**(-1.0)
    _c14 = B2*_c9
    _c15 = _c14*_c7
    _c17 = B1*B2
    _A = numpy.zeros((16,) + shape)
    _A[2] = 1
    _A[7] = 1
    _A[8] = _c6
    _A[9] = _c5
    _A[10] = _c8
    _A[11] = _c7
    numpy.multiply(_c9, K1, out=_A[12:13])
    numpy.multiply(-_c3, _c9, out=_A[13:14])
    numpy.multiply(_c9, B1, out=_A[14:15])
    numpy.multiply(-_c1, _c9, out=_A[15:16])
    _A = numpy.moveaxis(_A.reshape((4, 4) + shape), (0, 1), (-2, -1))
    _B = numpy.zeros((8,) + shape)
    _B[3] = _c14
    _B[4] = _c4
    _B[5] = _c15
    numpy.negative(_c9, out=_B[6:7])
    numpy.multiply(M2**(-2.0), -B2**2 + K2*M2 - _c17, out=_B[7:8])
    _B = numpy.moveaxis(_B.reshape((4, 2) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((20,) + shape)
    _C[0] = 1
    _C[5] = 1
    _C[8] = 1
    _C[9] = -1
    _C[13] = 1
    _C[16] = _c6
    _C[17] = _c5
    _C[18] = _c8
    _C[19] = _c7
    _C = numpy.moveaxis(_C.reshape((5, 4) + shape), (0, 1), (-2, -1))
    _D = numpy.zeros((10,) + shape)
    _D[7] = -1
    _D[8] = _c4
    _D[9] = _c15
    _D = numpy.moveaxis(_D.reshape((5, 2) + shape), (0, 1), (-2, -1))
    return _A, _B, _C, _D


def rhs(state, inputs, input_rates, *, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0):
    """Nonlinear right-hand side x' = F(x, u, u') with x = [q, q'] (Newton form).

    Parameters
    ----------
    state : array_like, shape (..., 4)
        [X1, X2, X1_dot, X2_dot] (SI)
    inputs : array_like, shape (..., 2)
        [U [N], W [m]]
    input_rates : array_like, shape (..., 2)
        time derivatives of the inputs, same order
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]

    Returns
    -------
    xdot : numpy.ndarray, shape (..., 4)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    X1 = state[..., 0]
    X2 = state[..., 1]
    X1__dot = state[..., 2]
    X2__dot = state[..., 3]
    U = inputs[..., 0]
    W = inputs[..., 1]
    U__dot = input_rates[..., 0]
    W__dot = input_rates[..., 1]
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2), numpy.shape(X1), numpy.shape(X2), numpy.shape(X1__dot), numpy.shape(X2__dot), numpy.shape(U), numpy.shape(W), numpy.shape(U__dot), numpy.shape(W__dot))
    _c4 = M1**(-1.0)
    _c9 = M2**(-1.0)
    _c19 = -B1*X1__dot + B1*X2__dot - K1*X1 + K1*X2 + U
    _xdot = numpy.zeros((4,) + shape)
    _xdot[0] = X1__dot
    _xdot[1] = X2__dot
    numpy.multiply(_c19, _c4, out=_xdot[2:3])
    numpy.multiply(_c9, B2*W__dot - B2*X2__dot + K2*W - K2*X2 - _c19, out=_xdot[3:4])
    _xdot = numpy.moveaxis(_xdot.reshape((4,) + shape), (0,), (-1,))
    return _xdot


def rhs_jacobian(state, inputs, input_rates, *, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0):
    """Jacobian dF/dx of the nonlinear right-hand side.

    Parameters
    ----------
    state : array_like, shape (..., 4)
        [X1, X2, X1_dot, X2_dot] (SI)
    inputs : array_like, shape (..., 2)
        [U [N], W [m]]
    input_rates : array_like, shape (..., 2)
        time derivatives of the inputs, same order
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]

    Returns
    -------
    jacobian : numpy.ndarray, shape (..., 4, 4)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    X1 = state[..., 0]
    X2 = state[..., 1]
    X1__dot = state[..., 2]
    X2__dot = state[..., 3]
    U = inputs[..., 0]
    W = inputs[..., 1]
    U__dot = input_rates[..., 0]
    W__dot = input_rates[..., 1]
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2), numpy.shape(X1), numpy.shape(X2), numpy.shape(X1__dot), numpy.shape(X2__dot), numpy.shape(U), numpy.shape(W), numpy.shape(U__dot), numpy.shape(W__dot))
    _c1 = B1 + B2
    _c3 = K1 + K2
    _c4 = M1**(-1.0)
    _c5 = K1*_c4
    _c7 = B1*_c4
    _c9 = M2**(-1.0)
    _jacobian = numpy.zeros((16,) + shape)
    _jacobian[2] = 1
    _jacobian[7] = 1
    numpy.negative(_c5, out=_jacobian[8:9])
    _jacobian[9] = _c5
    numpy.negative(_c7, out=_jacobian[10:11])
    _jacobian[11] = _c7
    numpy.multiply(_c9, K1, out=_jacobian[12:13])
    numpy.multiply(-_c3, _c9, out=_jacobian[13:14])
    numpy.multiply(_c9, B1, out=_jacobian[14:15])
    numpy.multiply(-_c1, _c9, out=_jacobian[15:16])
    _jacobian = numpy.moveaxis(_jacobian.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _jacobian


def outputs(state, inputs, input_rates, *, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0):
    """Outputs y(x, u, u') of the nonlinear model (absolute values, q'' from rhs).

    Parameters
    ----------
    state : array_like, shape (..., 4)
        [X1, X2, X1_dot, X2_dot] (SI)
    inputs : array_like, shape (..., 2)
        [U [N], W [m]]
    input_rates : array_like, shape (..., 2)
        time derivatives of the inputs, same order
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]

    Returns
    -------
    y : numpy.ndarray, shape (..., 5)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    X1 = state[..., 0]
    X2 = state[..., 1]
    X1__dot = state[..., 2]
    X2__dot = state[..., 3]
    U = inputs[..., 0]
    W = inputs[..., 1]
    U__dot = input_rates[..., 0]
    W__dot = input_rates[..., 1]
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2), numpy.shape(X1), numpy.shape(X2), numpy.shape(X1__dot), numpy.shape(X2__dot), numpy.shape(U), numpy.shape(W), numpy.shape(U__dot), numpy.shape(W__dot))
    _c4 = M1**(-1.0)
    _c19 = -B1*X1__dot + B1*X2__dot - K1*X1 + K1*X2 + U
    _c21 = -X2
    _y = numpy.zeros((5,) + shape)
    _y[0] = X1
    _y[1] = X2
    numpy.add(_c21, X1, out=_y[2:3])
    numpy.add(-_c21, -W, out=_y[3:4])
    numpy.multiply(_c19, _c4, out=_y[4:5])
    _y = numpy.moveaxis(_y.reshape((5,) + shape), (0,), (-1,))
    return _y


def static_equilibrium(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0):
    """Static equilibrium: the coordinates (then the internal states) at rest (closed form).

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]

    Returns
    -------
    coordinates : numpy.ndarray, shape (..., 2)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _coordinates = numpy.zeros((2,) + shape)
    _coordinates = numpy.moveaxis(_coordinates.reshape((2,) + shape), (0,), (-1,))
    return _coordinates


def tf_den(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Denominator det(M s^2 + C s + K), highest power of s first.

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    den : numpy.ndarray, shape (..., 5)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _c17 = B1*B2
    _c23 = B2*M1
    _c24 = B1*M1 + B1*M2
    _c25 = K2*M1
    _c26 = _c17 + _c25
    _c27 = K1*M1 + K1*M2
    _den = numpy.zeros((5,) + shape)
    numpy.multiply(M1, M2, out=_den[0:1])
    numpy.add(_c23, _c24, out=_den[1:2])
    numpy.add(_c26, _c27, out=_den[2:3])
    numpy.add(B1*K2, B2*K1, out=_den[3:4])
    numpy.multiply(K1, K2, out=_den[4:5])
    _den = numpy.moveaxis(_den.reshape((5,) + shape), (0,), (-1,))
    return _den


def tf_num(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Numerators of every output/input pair, highest power first, zero-padded to the denominator's length.

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    num : numpy.ndarray, shape (..., 5, 2, 5)

    Index as num[..., OUTPUTS.index(y), INPUTS.index(u), :].
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _c17 = B1*B2
    _c22 = M1*M2
    _c23 = B2*M1
    _c24 = B1*M1 + B1*M2
    _c25 = K2*M1
    _c27 = K1*M1 + K1*M2
    _c28 = B1*K2 + B2*K1
    _c29 = K1*K2
    _c30 = -M1
    _num = numpy.zeros((50,) + shape)
    _num[2] = M2
    _num[3] = B2
    _num[4] = K2
    _num[7] = _c17
    _num[8] = _c28
    _num[9] = _c29
    _num[12] = _c30
    _num[16] = _c23
    numpy.add(_c17, _c25, out=_num[17:18])
    _num[18] = _c28
    _num[19] = _c29
    numpy.add(M1, M2, out=_num[22:23])
    _num[23] = B2
    _num[24] = K2
    numpy.negative(_c23, out=_num[26:27])
    numpy.negative(_c25, out=_num[27:28])
    _num[32] = _c30
    numpy.negative(_c22, out=_num[35:36])
    numpy.negative(_c24, out=_num[36:37])
    numpy.negative(_c27, out=_num[37:38])
    _num[40] = M2
    _num[41] = B2
    _num[42] = K2
    _num[45] = _c17
    _num[46] = _c28
    _num[47] = _c29
    _num = numpy.moveaxis(_num.reshape((5, 2, 5) + shape), (0, 1, 2), (-3, -2, -1))
    return _num


def impedance_matrices(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Matrices of Z(s) = M s^2 + C s + K of the coordinates and internal states [q; w]: M = diag(M, 0), C = [[C, 0], [-Gv, E]], K = [[K, Kw], [-Gq, -Gw]].

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 2, 2)
    C : numpy.ndarray, shape (..., 2, 2)
    K : numpy.ndarray, shape (..., 2, 2)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _c0 = -B1
    _c2 = -K1
    _M = numpy.zeros((4,) + shape)
    _M[0] = M1
    _M[3] = M2
    _M = numpy.moveaxis(_M.reshape((2, 2) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((4,) + shape)
    _C[0] = B1
    _C[1] = _c0
    _C[2] = _c0
    numpy.add(B1, B2, out=_C[3:4])
    _C = numpy.moveaxis(_C.reshape((2, 2) + shape), (0, 1), (-2, -1))
    _K = numpy.zeros((4,) + shape)
    _K[0] = K1
    _K[1] = _c2
    _K[2] = _c2
    numpy.add(K1, K2, out=_K[3:4])
    _K = numpy.moveaxis(_K.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _M, _C, _K


def impedance_input_matrices(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Input matrices [B0; Hu] and [B1; Hd] of the coordinates and internal states [q; w].

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 2, 2)
    B1 : numpy.ndarray, shape (..., 2, 2)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _B0 = numpy.zeros((4,) + shape)
    _B0[0] = 1
    _B0[2] = -1
    _B0[3] = K2
    _B0 = numpy.moveaxis(_B0.reshape((2, 2) + shape), (0, 1), (-2, -1))
    _B1 = numpy.zeros((4,) + shape)
    _B1[3] = B2
    _B1 = numpy.moveaxis(_B1.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _B0, _B1


def output_maps(*, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Output maps of y = Cq x + Cv x' + Ca x'' + Du u + Dd u' over x = [q; w] (used for the transfer functions).

    Parameters
    ----------
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Cq : numpy.ndarray, shape (..., 5, 2)
    Cv : numpy.ndarray, shape (..., 5, 2)
    Ca : numpy.ndarray, shape (..., 5, 2)
    Du : numpy.ndarray, shape (..., 5, 2)
    Dd : numpy.ndarray, shape (..., 5, 2)
    """
    M1 = numpy.asarray(M1, dtype=float)
    M2 = numpy.asarray(M2, dtype=float)
    K1 = numpy.asarray(K1, dtype=float)
    K2 = numpy.asarray(K2, dtype=float)
    B1 = numpy.asarray(B1, dtype=float)
    B2 = numpy.asarray(B2, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(M1), numpy.shape(M2), numpy.shape(K1), numpy.shape(K2), numpy.shape(B1), numpy.shape(B2))
    _Cq = numpy.zeros((10,) + shape)
    _Cq[0] = 1
    _Cq[3] = 1
    _Cq[4] = 1
    _Cq[5] = -1
    _Cq[7] = 1
    _Cq = numpy.moveaxis(_Cq.reshape((5, 2) + shape), (0, 1), (-2, -1))
    _Cv = numpy.zeros((10,) + shape)
    _Cv = numpy.moveaxis(_Cv.reshape((5, 2) + shape), (0, 1), (-2, -1))
    _Ca = numpy.zeros((10,) + shape)
    _Ca[8] = 1
    _Ca = numpy.moveaxis(_Ca.reshape((5, 2) + shape), (0, 1), (-2, -1))
    _Du = numpy.zeros((10,) + shape)
    _Du[7] = -1
    _Du = numpy.moveaxis(_Du.reshape((5, 2) + shape), (0, 1), (-2, -1))
    _Dd = numpy.zeros((10,) + shape)
    _Dd = numpy.moveaxis(_Dd.reshape((5, 2) + shape), (0, 1), (-2, -1))
    return _Cq, _Cv, _Ca, _Du, _Dd



def static_residual(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'quarter_bus' has its static equilibrium in closed form, so it has no static_residual; call static_equilibrium() for the operating point.")


def static_jacobian(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'quarter_bus' has its static equilibrium in closed form, so it has no static_jacobian; call static_equilibrium() for the operating point.")


def rhs_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        M1 = params[_i, 0]
        M2 = params[_i, 1]
        K1 = params[_i, 2]
        K2 = params[_i, 3]
        B1 = params[_i, 4]
        B2 = params[_i, 5]
        X1 = state[_i, 0]
        X2 = state[_i, 1]
        X1__dot = state[_i, 2]
        X2__dot = state[_i, 3]
        U = inputs[_i, 0]
        W = inputs[_i, 1]
        W__dot = input_rates[_i, 1]
        _c4 = 1/M1
        _c9 = 1/M2
        _c19 = -B1*X1__dot + B1*X2__dot - K1*X1 + K1*X2 + U
        _c20 = _c19*_c4
        out[_i, 0] = X1__dot
        out[_i, 1] = X2__dot
        out[_i, 2] = _c20
        out[_i, 3] = _c9*(B2*W__dot - B2*X2__dot + K2*W - K2*X2 - _c19)


def rhs_jacobian_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs_jacobian of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        M1 = params[_i, 0]
        M2 = params[_i, 1]
        K1 = params[_i, 2]
        K2 = params[_i, 3]
        B1 = params[_i, 4]
        B2 = params[_i, 5]
        _c1 = B1 + B2
        _c3 = K1 + K2
        _c4 = 1/M1
        _c5 = K1*_c4
        _c6 = -_c5
        _c7 = B1*_c4
        _c8 = -_c7
        _c9 = 1/M2
        _c10 = K1*_c9
        _c12 = B1*_c9
        out[_i, 0, 2] = 1
        out[_i, 1, 3] = 1
        out[_i, 2, 0] = _c6
        out[_i, 2, 1] = _c5
        out[_i, 2, 2] = _c8
        out[_i, 2, 3] = _c7
        out[_i, 3, 0] = _c10
        out[_i, 3, 1] = -_c3*_c9
        out[_i, 3, 2] = _c12
        out[_i, 3, 3] = -_c1*_c9


def outputs_kernel(state, inputs, input_rates, params, out):
    """Row by row, outputs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        M1 = params[_i, 0]
        K1 = params[_i, 2]
        B1 = params[_i, 4]
        X1 = state[_i, 0]
        X2 = state[_i, 1]
        X1__dot = state[_i, 2]
        X2__dot = state[_i, 3]
        U = inputs[_i, 0]
        W = inputs[_i, 1]
        _c4 = 1/M1
        _c19 = -B1*X1__dot + B1*X2__dot - K1*X1 + K1*X2 + U
        _c20 = _c19*_c4
        _c21 = -X2
        out[_i, 0] = X1
        out[_i, 1] = X2
        out[_i, 2] = X1 + _c21
        out[_i, 3] = -W - _c21
        out[_i, 4] = _c20


def state_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, state_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        M1 = params[0, _i]
        M2 = params[1, _i]
        K1 = params[2, _i]
        K2 = params[3, _i]
        B1 = params[4, _i]
        B2 = params[5, _i]
        _c1 = B1 + B2
        _c3 = K1 + K2
        _c4 = 1/M1
        _c5 = K1*_c4
        _c6 = -_c5
        _c7 = B1*_c4
        _c8 = -_c7
        _c9 = 1/M2
        _c10 = K1*_c9
        _c11 = -_c3*_c9
        _c12 = B1*_c9
        _c13 = -_c1*_c9
        out[_i, 0, 2] = 1
        out[_i, 1, 3] = 1
        out[_i, 2, 0] = _c6
        out[_i, 2, 1] = _c5
        out[_i, 2, 2] = _c8
        out[_i, 2, 3] = _c7
        out[_i, 3, 0] = _c10
        out[_i, 3, 1] = _c11
        out[_i, 3, 2] = _c12
        out[_i, 3, 3] = _c13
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
        M1 = params[0, _i]
        M2 = params[1, _i]
        K2 = params[3, _i]
        B1 = params[4, _i]
        B2 = params[5, _i]
        _c4 = 1/M1
        _c7 = B1*_c4
        _c9 = 1/M2
        _c14 = B2*_c9
        _c15 = _c14*_c7
        _c16 = -_c9
        _c17 = B1*B2
        _c18 = (-B2**2 + K2*M2 - _c17)/M2**2
        out[_i, 1, 1] = _c14
        out[_i, 2, 0] = _c4
        out[_i, 2, 1] = _c15
        out[_i, 3, 0] = _c16
        out[_i, 3, 1] = _c18
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 1, 0] = 0.0


def output_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, output_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        M1 = params[0, _i]
        K1 = params[2, _i]
        B1 = params[4, _i]
        _c4 = 1/M1
        _c5 = K1*_c4
        _c6 = -_c5
        _c7 = B1*_c4
        _c8 = -_c7
        out[_i, 0, 0] = 1
        out[_i, 1, 1] = 1
        out[_i, 2, 0] = 1
        out[_i, 2, 1] = -1
        out[_i, 3, 1] = 1
        out[_i, 4, 0] = _c6
        out[_i, 4, 1] = _c5
        out[_i, 4, 2] = _c8
        out[_i, 4, 3] = _c7
        if fill:
            out[_i, 0, 1] = 0.0
            out[_i, 0, 2] = 0.0
            out[_i, 0, 3] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 2] = 0.0
            out[_i, 1, 3] = 0.0
            out[_i, 2, 2] = 0.0
            out[_i, 2, 3] = 0.0
            out[_i, 3, 0] = 0.0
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
        M1 = params[0, _i]
        M2 = params[1, _i]
        B1 = params[4, _i]
        B2 = params[5, _i]
        _c4 = 1/M1
        _c7 = B1*_c4
        _c9 = 1/M2
        _c14 = B2*_c9
        _c15 = _c14*_c7
        out[_i, 3, 1] = -1
        out[_i, 4, 0] = _c4
        out[_i, 4, 1] = _c15
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 2, 0] = 0.0
            out[_i, 2, 1] = 0.0
            out[_i, 3, 0] = 0.0


def tf_pair(output, input, *, M1=2500.0, M2=320.0, K1=80000.0, K2=500000.0, B1=350.0, B2=15020.0, equilibrium=None):
    """Numerator and denominator of one output/input pair (names as in OUTPUTS, INPUTS).

    Parameters
    ----------
    output, input : str
        Names as in OUTPUTS and INPUTS.
    M1 : float or array_like, default 2500.0
        body mass (a quarter of the bus) [kg]
    M2 : float or array_like, default 320.0
        suspension (axle and wheel) mass [kg]
    K1 : float or array_like, default 80000.0
        suspension spring constant [N/m]
    K2 : float or array_like, default 500000.0
        wheel and tyre spring constant [N/m]
    B1 : float or array_like, default 350.0
        suspension damping constant [N*s/m]
    B2 : float or array_like, default 15020.0
        wheel and tyre damping constant [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    (num, den) : tuple of numpy.ndarray
        Highest power of s first; num zero-padded to the denominator's length.
    """
    _k, _j = OUTPUTS.index(output), INPUTS.index(input)  # names no parameter can take
    num = tf_num(M1=M1, M2=M2, K1=K1, K2=K2, B1=B1, B2=B2, equilibrium=equilibrium)[..., _k, _j, :]
    return num, tf_den(M1=M1, M2=M2, K1=K1, K2=K2, B1=B1, B2=B2, equilibrium=equilibrium)
