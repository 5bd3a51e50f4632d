# symveh-generated: written by `symveh generate` from smd.py; do not edit by hand.
# model-sha256: 6f3ee13d29149238acb82400d7e34e92d3f2f8dda08b126f8361ad7acbca8efd
# sympy-version: 1.14.0
# symveh-version: 0.1.0
# body-sha256: 7f01c6f4140faeb63ee1f3ebf57c0a361afab6ece850dc119d17502c0213269c
"""Generated numeric code for the model 'smd': Single spring-mass-damper driven by a force.

Plain numpy, vectorized over parameter arrays: every argument broadcasts,
and every matrix comes back with its axes last, shape (..., rows, cols).
"""

import numpy

MODEL = 'smd'
PARAMETERS = ('m', 'c', 'k')
UNITS = {'m': 'kg', 'c': 'N*s/m', 'k': 'N/m'}
DEFAULTS = {'m': 1.0, 'c': 4.0, 'k': 400.0}
COORDINATES = ('x',)
INPUTS = ('F',)
OUTPUTS = ('x', 'velocity', 'acceleration')
STATES = ('x', 'x_dot')
NONLINEAR_STATES = ('x', 'x_dot')
NUM_DEGREE = ((0,), (1,), (2,))
OPERATING_POINT = 'closed form'


def mass_matrix(*, m=1.0, c=4.0, k=400.0):
    """Mass matrix M of the linear model.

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


def damping_matrix(*, m=1.0, c=4.0, k=400.0):
    """Damping matrix C of the linear model.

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


def stiffness_matrix(*, m=1.0, c=4.0, k=400.0):
    """Stiffness matrix K of the linear model.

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


def input_matrix(*, m=1.0, c=4.0, k=400.0):
    """Input matrix B0 (M q'' + C q' + K q = B0 u + B1 u').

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


def input_rate_matrix(*, m=1.0, c=4.0, k=400.0):
    """Input-rate matrix B1 (M q'' + C q' + K q = B0 u + B1 u').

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
    B1 : numpy.ndarray, shape (..., 1, 1)
    """
    m = numpy.asarray(m, dtype=float)
    c = numpy.asarray(c, dtype=float)
    k = numpy.asarray(k, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(c), numpy.shape(k))
    _B1 = numpy.zeros((1,) + shape)
    _B1 = numpy.moveaxis(_B1.reshape((1, 1) + shape), (0, 1), (-2, -1))
    return _B1


def state_matrix(*, m=1.0, c=4.0, k=400.0):
    """State matrix A of x' = A x + B u.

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


def state_input_matrix(*, m=1.0, c=4.0, k=400.0):
    """Input matrix B of x' = A x + B u.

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


def output_matrix(*, m=1.0, c=4.0, k=400.0):
    """Output matrix C of y = C x + D u.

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


def feedthrough_matrix(*, m=1.0, c=4.0, k=400.0):
    """Feedthrough matrix D of y = C x + D u.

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


def state_space(*, m=1.0, c=4.0, k=400.0):
    """State space A, B, C, D in one call (shared subexpressions computed once).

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


def tf_den(*, m=1.0, c=4.0, k=400.0):
    """Denominator det(M s^2 + C s + K), highest power of s first.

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


def tf_num(*, m=1.0, c=4.0, k=400.0):
    """Numerators of every output/input pair, highest power first, zero-padded to the denominator's length.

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
