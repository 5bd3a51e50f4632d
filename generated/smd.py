# symveh-generated: written by `symveh generate` from smd.py; do not edit by hand.
# model-sha256: 6f3ee13d29149238acb82400d7e34e92d3f2f8dda08b126f8361ad7acbca8efd
# sympy-version: 1.14.0
# symveh-version: 0.1.0
# body-sha256: af9b3d717a5d2039dbf6c5fedf65df2d9151fa216f5000b7b62135ff124faa64
"""Generated numeric code for the model 'smd': Single spring-mass-damper driven by a force.

Plain numpy, vectorized over parameter arrays: every argument broadcasts,
and every matrix comes back with its axes last, shape (..., rows, cols).
"""

import math

import numpy

MODEL = 'smd'
PARAMETERS = ('m', 'c', 'k')
UNITS = {'m': 'kg', 'c': 'N*s/m', 'k': 'N/m'}
DEFAULTS = {'m': 1.0, 'c': 4.0, 'k': 400.0}
COORDINATES = ('x',)
INPUTS = ('F',)
OUTPUTS = ('x', 'velocity', 'acceleration')
INTERNAL_STATES = ()
STATES = ('x', 'x_dot')
NONLINEAR_STATES = ('x', 'x_dot')
FORMS = 'agree'
FORMS_DETAIL = 'Newton and Lagrange forms agree for every coordinate.'
NUM_DEGREE = ((0,), (1,), (2,))
OPERATING_POINT = 'closed form'



class EquilibriumError(RuntimeError):
    """No static equilibrium the model can rest in, for some parameter set."""

def mass_matrix(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Mass matrix M of the linear model.

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 1, 1)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _M = numpy.zeros((1,) + shape)
    _M[0] = m
    _M = numpy.moveaxis(_M.reshape((1, 1) + shape), (0, 1), (-2, -1))
    return _M


def damping_matrix(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Damping matrix C of the linear model.

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 1, 1)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _C = numpy.zeros((1,) + shape)
    _C[0] = c
    _C = numpy.moveaxis(_C.reshape((1, 1) + shape), (0, 1), (-2, -1))
    return _C


def stiffness_matrix(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Stiffness matrix K of the linear model.

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    K : numpy.ndarray, shape (..., 1, 1)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _K = numpy.zeros((1,) + shape)
    _K[0] = k
    _K = numpy.moveaxis(_K.reshape((1, 1) + shape), (0, 1), (-2, -1))
    return _K


def input_matrix(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Input matrix B0 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 1, 1)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _B0 = numpy.zeros((1,) + shape)
    _B0[0] = 1
    _B0 = numpy.moveaxis(_B0.reshape((1, 1) + shape), (0, 1), (-2, -1))
    return _B0


def input_rate_matrix(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Input-rate matrix B1 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B1 : numpy.ndarray, shape (..., 1, 1)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _B1 = numpy.zeros((1,) + shape)
    _B1 = numpy.moveaxis(_B1.reshape((1, 1) + shape), (0, 1), (-2, -1))
    return _B1


def state_coupling_matrix(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Coupling Kw of the internal states into the coordinates' equations.

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Kw : numpy.ndarray, shape (..., 1, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _Kw = numpy.zeros((0,) + shape)
    _Kw = numpy.moveaxis(_Kw.reshape((1, 0) + shape), (0, 1), (-2, -1))
    return _Kw


def state_rate_matrix(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Rate matrix E of the internal states' first-order equations.

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    E : numpy.ndarray, shape (..., 0, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _E = numpy.zeros((0,) + shape)
    _E = numpy.moveaxis(_E.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _E


def state_coordinate_matrix(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Coordinate matrix Gq of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gq : numpy.ndarray, shape (..., 0, 1)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _Gq = numpy.zeros((0,) + shape)
    _Gq = numpy.moveaxis(_Gq.reshape((0, 1) + shape), (0, 1), (-2, -1))
    return _Gq


def state_velocity_matrix(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Velocity matrix Gv of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gv : numpy.ndarray, shape (..., 0, 1)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _Gv = numpy.zeros((0,) + shape)
    _Gv = numpy.moveaxis(_Gv.reshape((0, 1) + shape), (0, 1), (-2, -1))
    return _Gv


def state_self_matrix(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Matrix Gw of the internal states in their own equations.

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gw : numpy.ndarray, shape (..., 0, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _Gw = numpy.zeros((0,) + shape)
    _Gw = numpy.moveaxis(_Gw.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _Gw


def state_equation_input_matrix(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Input matrix Hu of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Hu : numpy.ndarray, shape (..., 0, 1)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _Hu = numpy.zeros((0,) + shape)
    _Hu = numpy.moveaxis(_Hu.reshape((0, 1) + shape), (0, 1), (-2, -1))
    return _Hu


def state_equation_input_rate_matrix(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Input-rate matrix Hd of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Hd : numpy.ndarray, shape (..., 0, 1)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _Hd = numpy.zeros((0,) + shape)
    _Hd = numpy.moveaxis(_Hd.reshape((0, 1) + shape), (0, 1), (-2, -1))
    return _Hd


def internal_states_at_rest(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """The internal states at the static equilibrium (the linear model's operating point).

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    w : numpy.ndarray, shape (..., 0)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _w = numpy.zeros((0,) + shape)
    _w = numpy.moveaxis(_w.reshape((0,) + shape), (0,), (-1,))
    return _w


def state_matrix(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """State matrix A of x' = A x + B u.

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _c0 = m**(-1.0)
    _A = numpy.zeros((4,) + shape)
    _A[1] = 1
    numpy.multiply(-_c0, k, out=_A[2:3])
    numpy.multiply(-_c0, c, out=_A[3:4])
    _A = numpy.moveaxis(_A.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _A


def state_input_matrix(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Input matrix B of x' = A x + B u.

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B : numpy.ndarray, shape (..., 2, 1)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _c0 = m**(-1.0)
    _B = numpy.zeros((2,) + shape)
    _B[1] = _c0
    _B = numpy.moveaxis(_B.reshape((2, 1) + shape), (0, 1), (-2, -1))
    return _B


def output_matrix(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Output matrix C of y = C x + D u.

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 3, 2)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _c0 = m**(-1.0)
    _C = numpy.zeros((6,) + shape)
    _C[0] = 1
    _C[3] = 1
    numpy.multiply(-_c0, k, out=_C[4:5])
    numpy.multiply(-_c0, c, out=_C[5:6])
    _C = numpy.moveaxis(_C.reshape((3, 2) + shape), (0, 1), (-2, -1))
    return _C


def feedthrough_matrix(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Feedthrough matrix D of y = C x + D u.

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    D : numpy.ndarray, shape (..., 3, 1)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _c0 = m**(-1.0)
    _D = numpy.zeros((3,) + shape)
    _D[2] = _c0
    _D = numpy.moveaxis(_D.reshape((3, 1) + shape), (0, 1), (-2, -1))
    return _D


def state_space(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """State space A, B, C, D in one call (shared subexpressions computed once).

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 2, 2)
    B : numpy.ndarray, shape (..., 2, 1)
    C : numpy.ndarray, shape (..., 3, 2)
    D : numpy.ndarray, shape (..., 3, 1)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _c0 = m**(-1.0)
    _c1 = -_c0*k
    _c2 = -_c0*c
    _A = numpy.zeros((4,) + shape)
    _A[1] = 1
    _A[2] = _c1
    _A[3] = _c2
    _A = numpy.moveaxis(_A.reshape((2, 2) + shape), (0, 1), (-2, -1))
    _B = numpy.zeros((2,) + shape)
    _B[1] = _c0
    _B = numpy.moveaxis(_B.reshape((2, 1) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((6,) + shape)
    _C[0] = 1
    _C[3] = 1
    _C[4] = _c1
    _C[5] = _c2
    _C = numpy.moveaxis(_C.reshape((3, 2) + shape), (0, 1), (-2, -1))
    _D = numpy.zeros((3,) + shape)
    _D[2] = _c0
    _D = numpy.moveaxis(_D.reshape((3, 1) + shape), (0, 1), (-2, -1))
    return _A, _B, _C, _D


def rhs(state, inputs, input_rates, *, m=1.0, c=4.0, k=400.0):
    """Nonlinear right-hand side x' = F(x, u, u') with x = [q, q'] (Newton form).

    Parameters
    ----------
    state : array_like, shape (..., 2)
        [x, x_dot] (SI)
    inputs : array_like, shape (..., 1)
        [F [N]]
    input_rates : array_like, shape (..., 1)
        time derivatives of the inputs, same order
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]

    Returns
    -------
    xdot : numpy.ndarray, shape (..., 2)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    x = state[..., 0]
    x__dot = state[..., 1]
    F = inputs[..., 0]
    F__dot = input_rates[..., 0]
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k), numpy.shape(x), numpy.shape(x__dot), numpy.shape(F), numpy.shape(F__dot))
    _c0 = m**(-1.0)
    _xdot = numpy.zeros((2,) + shape)
    _xdot[0] = x__dot
    numpy.multiply(_c0, F - c*x__dot - k*x, out=_xdot[1:2])
    _xdot = numpy.moveaxis(_xdot.reshape((2,) + shape), (0,), (-1,))
    return _xdot


def rhs_jacobian(state, inputs, input_rates, *, m=1.0, c=4.0, k=400.0):
    """Jacobian dF/dx of the nonlinear right-hand side.

    Parameters
    ----------
    state : array_like, shape (..., 2)
        [x, x_dot] (SI)
    inputs : array_like, shape (..., 1)
        [F [N]]
    input_rates : array_like, shape (..., 1)
        time derivatives of the inputs, same order
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]

    Returns
    -------
    jacobian : numpy.ndarray, shape (..., 2, 2)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    x = state[..., 0]
    x__dot = state[..., 1]
    F = inputs[..., 0]
    F__dot = input_rates[..., 0]
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k), numpy.shape(x), numpy.shape(x__dot), numpy.shape(F), numpy.shape(F__dot))
    _c0 = m**(-1.0)
    _jacobian = numpy.zeros((4,) + shape)
    _jacobian[1] = 1
    numpy.multiply(-_c0, k, out=_jacobian[2:3])
    numpy.multiply(-_c0, c, out=_jacobian[3:4])
    _jacobian = numpy.moveaxis(_jacobian.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _jacobian


def outputs(state, inputs, input_rates, *, m=1.0, c=4.0, k=400.0):
    """Outputs y(x, u, u') of the nonlinear model (absolute values, q'' from rhs).

    Parameters
    ----------
    state : array_like, shape (..., 2)
        [x, x_dot] (SI)
    inputs : array_like, shape (..., 1)
        [F [N]]
    input_rates : array_like, shape (..., 1)
        time derivatives of the inputs, same order
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]

    Returns
    -------
    y : numpy.ndarray, shape (..., 3)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    x = state[..., 0]
    x__dot = state[..., 1]
    F = inputs[..., 0]
    F__dot = input_rates[..., 0]
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k), numpy.shape(x), numpy.shape(x__dot), numpy.shape(F), numpy.shape(F__dot))
    _c0 = m**(-1.0)
    _y = numpy.zeros((3,) + shape)
    _y[0] = x
    _y[1] = x__dot
    numpy.multiply(_c0, F - c*x__dot - k*x, out=_y[2:3])
    _y = numpy.moveaxis(_y.reshape((3,) + shape), (0,), (-1,))
    return _y


def static_equilibrium(*, m=1.0, c=4.0, k=400.0):
    """Static equilibrium: the coordinates (then the internal states) at rest (closed form).

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]

    Returns
    -------
    coordinates : numpy.ndarray, shape (..., 1)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _coordinates = numpy.zeros((1,) + shape)
    _coordinates = numpy.moveaxis(_coordinates.reshape((1,) + shape), (0,), (-1,))
    return _coordinates


def tf_den(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Denominator det(M s^2 + C s + K), highest power of s first.

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    den : numpy.ndarray, shape (..., 3)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _den = numpy.zeros((3,) + shape)
    _den[0] = m
    _den[1] = c
    _den[2] = k
    _den = numpy.moveaxis(_den.reshape((3,) + shape), (0,), (-1,))
    return _den


def tf_num(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Numerators of every output/input pair, highest power first, zero-padded to the denominator's length.

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    num : numpy.ndarray, shape (..., 3, 1, 3)

    Index as num[..., OUTPUTS.index(y), INPUTS.index(u), :].
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _num = numpy.zeros((9,) + shape)
    _num[2] = 1
    _num[4] = 1
    _num[6] = 1
    _num = numpy.moveaxis(_num.reshape((3, 1, 3) + shape), (0, 1, 2), (-3, -2, -1))
    return _num


def impedance_matrices(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Matrices of Z(s) = M s^2 + C s + K of the coordinates and internal states [q; w]: M = diag(M, 0), C = [[C, 0], [-Gv, E]], K = [[K, Kw], [-Gq, -Gw]].

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 1, 1)
    C : numpy.ndarray, shape (..., 1, 1)
    K : numpy.ndarray, shape (..., 1, 1)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _M = numpy.zeros((1,) + shape)
    _M[0] = m
    _M = numpy.moveaxis(_M.reshape((1, 1) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((1,) + shape)
    _C[0] = c
    _C = numpy.moveaxis(_C.reshape((1, 1) + shape), (0, 1), (-2, -1))
    _K = numpy.zeros((1,) + shape)
    _K[0] = k
    _K = numpy.moveaxis(_K.reshape((1, 1) + shape), (0, 1), (-2, -1))
    return _M, _C, _K


def impedance_input_matrices(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Input matrices [B0; Hu] and [B1; Hd] of the coordinates and internal states [q; w].

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 1, 1)
    B1 : numpy.ndarray, shape (..., 1, 1)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _B0 = numpy.zeros((1,) + shape)
    _B0[0] = 1
    _B0 = numpy.moveaxis(_B0.reshape((1, 1) + shape), (0, 1), (-2, -1))
    _B1 = numpy.zeros((1,) + shape)
    _B1 = numpy.moveaxis(_B1.reshape((1, 1) + shape), (0, 1), (-2, -1))
    return _B0, _B1


def output_maps(*, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Output maps of y = Cq x + Cv x' + Ca x'' + Du u + Dd u' over x = [q; w] (used for the transfer functions).

    Parameters
    ----------
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Cq : numpy.ndarray, shape (..., 3, 1)
    Cv : numpy.ndarray, shape (..., 3, 1)
    Ca : numpy.ndarray, shape (..., 3, 1)
    Du : numpy.ndarray, shape (..., 3, 1)
    Dd : numpy.ndarray, shape (..., 3, 1)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _Cq = numpy.zeros((3,) + shape)
    _Cq[0] = 1
    _Cq = numpy.moveaxis(_Cq.reshape((3, 1) + shape), (0, 1), (-2, -1))
    _Cv = numpy.zeros((3,) + shape)
    _Cv[1] = 1
    _Cv = numpy.moveaxis(_Cv.reshape((3, 1) + shape), (0, 1), (-2, -1))
    _Ca = numpy.zeros((3,) + shape)
    _Ca[2] = 1
    _Ca = numpy.moveaxis(_Ca.reshape((3, 1) + shape), (0, 1), (-2, -1))
    _Du = numpy.zeros((3,) + shape)
    _Du = numpy.moveaxis(_Du.reshape((3, 1) + shape), (0, 1), (-2, -1))
    _Dd = numpy.zeros((3,) + shape)
    _Dd = numpy.moveaxis(_Dd.reshape((3, 1) + shape), (0, 1), (-2, -1))
    return _Cq, _Cv, _Ca, _Du, _Dd



def static_residual(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'smd' has its static equilibrium in closed form, so it has no static_residual; call static_equilibrium() for the operating point.")


def static_jacobian(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'smd' has its static equilibrium in closed form, so it has no static_jacobian; call static_equilibrium() for the operating point.")


def rhs_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m = params[_i, 0]
        c = params[_i, 1]
        k = params[_i, 2]
        x = state[_i, 0]
        x__dot = state[_i, 1]
        F = inputs[_i, 0]
        _c0 = 1/m
        _c3 = _c0*(F - c*x__dot - k*x)
        out[_i, 0] = x__dot
        out[_i, 1] = _c3


def rhs_jacobian_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs_jacobian of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m = params[_i, 0]
        c = params[_i, 1]
        k = params[_i, 2]
        _c0 = 1/m
        _c1 = -_c0*k
        _c2 = -_c0*c
        out[_i, 0, 1] = 1
        out[_i, 1, 0] = _c1
        out[_i, 1, 1] = _c2


def outputs_kernel(state, inputs, input_rates, params, out):
    """Row by row, outputs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m = params[_i, 0]
        c = params[_i, 1]
        k = params[_i, 2]
        x = state[_i, 0]
        x__dot = state[_i, 1]
        F = inputs[_i, 0]
        _c0 = 1/m
        _c3 = _c0*(F - c*x__dot - k*x)
        out[_i, 0] = x
        out[_i, 1] = x__dot
        out[_i, 2] = _c3


def state_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, state_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m = params[0, _i]
        c = params[1, _i]
        k = params[2, _i]
        _c0 = 1/m
        _c1 = -_c0*k
        _c2 = -_c0*c
        out[_i, 0, 1] = 1
        out[_i, 1, 0] = _c1
        out[_i, 1, 1] = _c2
        if fill:
            out[_i, 0, 0] = 0.0


def state_input_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, state_input_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m = params[0, _i]
        _c0 = 1/m
        out[_i, 1, 0] = _c0
        if fill:
            out[_i, 0, 0] = 0.0


def output_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, output_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m = params[0, _i]
        c = params[1, _i]
        k = params[2, _i]
        _c0 = 1/m
        _c1 = -_c0*k
        _c2 = -_c0*c
        out[_i, 0, 0] = 1
        out[_i, 1, 1] = 1
        out[_i, 2, 0] = _c1
        out[_i, 2, 1] = _c2
        if fill:
            out[_i, 0, 1] = 0.0
            out[_i, 1, 0] = 0.0


def feedthrough_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, feedthrough_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m = params[0, _i]
        _c0 = 1/m
        out[_i, 2, 0] = _c0
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 1, 0] = 0.0


def tf_pair(output, input, *, m=1.0, c=4.0, k=400.0, equilibrium=None):
    """Numerator and denominator of one output/input pair (names as in OUTPUTS, INPUTS).

    Parameters
    ----------
    output, input : str
        Names as in OUTPUTS and INPUTS.
    m : float or array_like, default 1.0
        mass [kg]
    c : float or array_like, default 4.0
        viscous damping coefficient [N*s/m]
    k : float or array_like, default 400.0
        spring rate [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    (num, den) : tuple of numpy.ndarray
        Highest power of s first; num zero-padded to the denominator's length.
    """
    _k, _j = OUTPUTS.index(output), INPUTS.index(input)  # names no parameter can take
    num = tf_num(m=m, c=c, k=k, equilibrium=equilibrium)[..., _k, _j, :]
    return num, tf_den(m=m, c=c, k=k, equilibrium=equilibrium)
