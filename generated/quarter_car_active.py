# symveh-generated: written by `symveh generate` from quarter_car_active.py; do not edit by hand.
# model-sha256: 3dcbb12c81771f097786e8b84d858022245d4dedc3a2ee2347a6133bfa3da856
# sympy-version: 1.14.0
# symveh-version: 0.1.0
# body-sha256: 95d478470bec729cf6e24a132206009b5ee50ef6ccfed3530953d465b1256903
"""Generated numeric code for the model 'quarter_car_active': Quarter car with an active suspension force.

Plain numpy, vectorized over parameter arrays: every argument broadcasts,
and every matrix comes back with its axes last, shape (..., rows, cols).
"""

import math

import numpy

MODEL = 'quarter_car_active'
PARAMETERS = ('m_s', 'm_u', 'k_s', 'c_s', 'k_t', 'c_t')
UNITS = {'m_s': 'kg', 'm_u': 'kg', 'k_s': 'N/m', 'c_s': 'N*s/m', 'k_t': 'N/m', 'c_t': 'N*s/m'}
DEFAULTS = {'m_s': 227.0, 'm_u': 22.7, 'k_s': 81000.0, 'c_s': 7710.0, 'k_t': 350000.0, 'c_t': 0.0}
COORDINATES = ('z_s', 'z_u')
INPUTS = ('z_r', 'U')
OUTPUTS = ('z_s', 'z_u', 'travel', 'tyre_deflection', 'body_acceleration')
INTERNAL_STATES = ()
STATES = ('z_s', 'z_u', 'z_s_dot', 'p_z_u')
NONLINEAR_STATES = ('z_s', 'z_u', 'z_s_dot', 'z_u_dot')
FORMS = 'agree'
FORMS_DETAIL = 'Newton and Lagrange forms agree for every coordinate.'
NUM_DEGREE = ((2, 2), (3, 2), (3, 2), (4, 2), (4, 4))
OPERATING_POINT = 'closed form'



class EquilibriumError(RuntimeError):
    """No static equilibrium the model can rest in, for some parameter set."""

def mass_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Mass matrix M of the linear model.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 2, 2)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _M = numpy.zeros((4,) + shape)
    _M[0] = m_s
    _M[3] = m_u
    _M = numpy.moveaxis(_M.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _M


def damping_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Damping matrix C of the linear model.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 2, 2)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _c0 = -c_s
    _C = numpy.zeros((4,) + shape)
    _C[0] = c_s
    _C[1] = _c0
    _C[2] = _c0
    numpy.add(c_s, c_t, out=_C[3:4])
    _C = numpy.moveaxis(_C.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _C


def stiffness_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Stiffness matrix K of the linear model.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    K : numpy.ndarray, shape (..., 2, 2)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _c2 = -k_s
    _K = numpy.zeros((4,) + shape)
    _K[0] = k_s
    _K[1] = _c2
    _K[2] = _c2
    numpy.add(k_s, k_t, out=_K[3:4])
    _K = numpy.moveaxis(_K.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _K


def input_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Input matrix B0 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 2, 2)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _B0 = numpy.zeros((4,) + shape)
    _B0[1] = 1
    _B0[2] = k_t
    _B0[3] = -1
    _B0 = numpy.moveaxis(_B0.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _B0


def input_rate_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Input-rate matrix B1 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B1 : numpy.ndarray, shape (..., 2, 2)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _B1 = numpy.zeros((4,) + shape)
    _B1[2] = c_t
    _B1 = numpy.moveaxis(_B1.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _B1


def state_coupling_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Coupling Kw of the internal states into the coordinates' equations.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Kw : numpy.ndarray, shape (..., 2, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _Kw = numpy.zeros((0,) + shape)
    _Kw = numpy.moveaxis(_Kw.reshape((2, 0) + shape), (0, 1), (-2, -1))
    return _Kw


def state_rate_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Rate matrix E of the internal states' first-order equations.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    E : numpy.ndarray, shape (..., 0, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _E = numpy.zeros((0,) + shape)
    _E = numpy.moveaxis(_E.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _E


def state_coordinate_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Coordinate matrix Gq of the internal states' equations.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gq : numpy.ndarray, shape (..., 0, 2)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _Gq = numpy.zeros((0,) + shape)
    _Gq = numpy.moveaxis(_Gq.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Gq


def state_velocity_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Velocity matrix Gv of the internal states' equations.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gv : numpy.ndarray, shape (..., 0, 2)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _Gv = numpy.zeros((0,) + shape)
    _Gv = numpy.moveaxis(_Gv.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Gv


def state_self_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Matrix Gw of the internal states in their own equations.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gw : numpy.ndarray, shape (..., 0, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _Gw = numpy.zeros((0,) + shape)
    _Gw = numpy.moveaxis(_Gw.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _Gw


def state_equation_input_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Input matrix Hu of the internal states' equations.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Hu : numpy.ndarray, shape (..., 0, 2)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _Hu = numpy.zeros((0,) + shape)
    _Hu = numpy.moveaxis(_Hu.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Hu


def state_equation_input_rate_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Input-rate matrix Hd of the internal states' equations.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Hd : numpy.ndarray, shape (..., 0, 2)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _Hd = numpy.zeros((0,) + shape)
    _Hd = numpy.moveaxis(_Hd.reshape((0, 2) + shape), (0, 1), (-2, -1))
    return _Hd


def internal_states_at_rest(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """The internal states at the static equilibrium (the linear model's operating point).

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    w : numpy.ndarray, shape (..., 0)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _w = numpy.zeros((0,) + shape)
    _w = numpy.moveaxis(_w.reshape((0,) + shape), (0,), (-1,))
    return _w


def state_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """State matrix A of x' = A x + B u.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 4, 4)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _c1 = c_s + c_t
    _c3 = k_s + k_t
    _c4 = m_s**(-1.0)
    _c5 = _c4*k_s
    _c7 = _c4*c_s
    _c9 = m_u**(-1.0)
    _A = numpy.zeros((16,) + shape)
    _A[2] = 1
    _A[7] = 1
    numpy.negative(_c5, out=_A[8:9])
    _A[9] = _c5
    numpy.negative(_c7, out=_A[10:11])
    _A[11] = _c7
    numpy.multiply(_c9, k_s, out=_A[12:13])
    numpy.multiply(-_c3, _c9, out=_A[13:14])
    numpy.multiply(_c9, c_s, out=_A[14:15])
    numpy.multiply(-_c1, _c9, out=_A[15:16])
    _A = numpy.moveaxis(_A.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _A


def state_input_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Input matrix B of x' = A x + B u.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B : numpy.ndarray, shape (..., 4, 2)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _c4 = m_s**(-1.0)
    _c7 = _c4*c_s
    _c9 = m_u**(-1.0)
    _c14 = _c9*c_t
    _c16 = c_s*c_t
    _B = numpy.zeros((8,) + shape)
    _B[2] = _c14
    numpy.multiply(_c14, _c7, out=_B[4:5])
    _B[5] = _c4
    numpy.multiply(m_u**(-2.0), -_c16 - c_t**2 + k_t*m_u, out=_B[6:7])
    numpy.negative(_c9, out=_B[7:8])
    _B = numpy.moveaxis(_B.reshape((4, 2) + shape), (0, 1), (-2, -1))
    return _B


def output_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Output matrix C of y = C x + D u.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 5, 4)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _c4 = m_s**(-1.0)
    _c5 = _c4*k_s
    _c7 = _c4*c_s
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


def feedthrough_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Feedthrough matrix D of y = C x + D u.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    D : numpy.ndarray, shape (..., 5, 2)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _c4 = m_s**(-1.0)
    _c7 = _c4*c_s
    _c9 = m_u**(-1.0)
    _c14 = _c9*c_t
    _D = numpy.zeros((10,) + shape)
    _D[6] = -1
    numpy.multiply(_c14, _c7, out=_D[8:9])
    _D[9] = _c4
    _D = numpy.moveaxis(_D.reshape((5, 2) + shape), (0, 1), (-2, -1))
    return _D


def state_space(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """State space A, B, C, D in one call (shared subexpressions computed once).

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 4, 4)
    B : numpy.ndarray, shape (..., 4, 2)
    C : numpy.ndarray, shape (..., 5, 4)
    D : numpy.ndarray, shape (..., 5, 2)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _c1 = c_s + c_t
    _c3 = k_s + k_t
    _c4 = m_s**(-1.0)
    _c5 = _c4*k_s
    _c6 = -_c5
    _c7 = _c4*c_s
    _c8 = -_c7
    _c9 = m_u**(-1.0)
    _c14 = _c9*c_t
    _c15 = _c14*_c7
    _c16 = c_s*c_t
    _A = numpy.zeros((16,) + shape)
    _A[2] = 1
    _A[7] = 1
    _A[8] = _c6
    _A[9] = _c5
    _A[10] = _c8
    _A[11] = _c7
    numpy.multiply(_c9, k_s, out=_A[12:13])
    numpy.multiply(-_c3, _c9, out=_A[13:14])
    numpy.multiply(_c9, c_s, out=_A[14:15])
    numpy.multiply(-_c1, _c9, out=_A[15:16])
    _A = numpy.moveaxis(_A.reshape((4, 4) + shape), (0, 1), (-2, -1))
    _B = numpy.zeros((8,) + shape)
    _B[2] = _c14
    _B[4] = _c15
    _B[5] = _c4
    numpy.multiply(m_u**(-2.0), -_c16 - c_t**2 + k_t*m_u, out=_B[6:7])
    numpy.negative(_c9, out=_B[7:8])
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
    _D[6] = -1
    _D[8] = _c15
    _D[9] = _c4
    _D = numpy.moveaxis(_D.reshape((5, 2) + shape), (0, 1), (-2, -1))
    return _A, _B, _C, _D


def rhs(state, inputs, input_rates, *, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0):
    """Nonlinear right-hand side x' = F(x, u, u') with x = [q, q'] (Newton form).

    Parameters
    ----------
    state : array_like, shape (..., 4)
        [z_s, z_u, z_s_dot, z_u_dot] (SI)
    inputs : array_like, shape (..., 2)
        [z_r [m], U [N]]
    input_rates : array_like, shape (..., 2)
        time derivatives of the inputs, same order
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]

    Returns
    -------
    xdot : numpy.ndarray, shape (..., 4)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    z_s = state[..., 0]
    z_u = state[..., 1]
    z_s__dot = state[..., 2]
    z_u__dot = state[..., 3]
    z_r = inputs[..., 0]
    U = inputs[..., 1]
    z_r__dot = input_rates[..., 0]
    U__dot = input_rates[..., 1]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(z_s), numpy.shape(z_u), numpy.shape(z_s__dot), numpy.shape(z_u__dot), numpy.shape(z_r), numpy.shape(U), numpy.shape(z_r__dot), numpy.shape(U__dot))
    _c4 = m_s**(-1.0)
    _c9 = m_u**(-1.0)
    _c19 = U - c_s*z_s__dot + c_s*z_u__dot - k_s*z_s + k_s*z_u
    _xdot = numpy.zeros((4,) + shape)
    _xdot[0] = z_s__dot
    _xdot[1] = z_u__dot
    numpy.multiply(_c19, _c4, out=_xdot[2:3])
    numpy.multiply(_c9, -_c19 + c_t*z_r__dot - c_t*z_u__dot + k_t*z_r - k_t*z_u, out=_xdot[3:4])
    _xdot = numpy.moveaxis(_xdot.reshape((4,) + shape), (0,), (-1,))
    return _xdot


def rhs_jacobian(state, inputs, input_rates, *, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0):
    """Jacobian dF/dx of the nonlinear right-hand side.

    Parameters
    ----------
    state : array_like, shape (..., 4)
        [z_s, z_u, z_s_dot, z_u_dot] (SI)
    inputs : array_like, shape (..., 2)
        [z_r [m], U [N]]
    input_rates : array_like, shape (..., 2)
        time derivatives of the inputs, same order
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]

    Returns
    -------
    jacobian : numpy.ndarray, shape (..., 4, 4)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    z_s = state[..., 0]
    z_u = state[..., 1]
    z_s__dot = state[..., 2]
    z_u__dot = state[..., 3]
    z_r = inputs[..., 0]
    U = inputs[..., 1]
    z_r__dot = input_rates[..., 0]
    U__dot = input_rates[..., 1]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(z_s), numpy.shape(z_u), numpy.shape(z_s__dot), numpy.shape(z_u__dot), numpy.shape(z_r), numpy.shape(U), numpy.shape(z_r__dot), numpy.shape(U__dot))
    _c1 = c_s + c_t
    _c3 = k_s + k_t
    _c4 = m_s**(-1.0)
    _c5 = _c4*k_s
    _c7 = _c4*c_s
    _c9 = m_u**(-1.0)
    _jacobian = numpy.zeros((16,) + shape)
    _jacobian[2] = 1
    _jacobian[7] = 1
    numpy.negative(_c5, out=_jacobian[8:9])
    _jacobian[9] = _c5
    numpy.negative(_c7, out=_jacobian[10:11])
    _jacobian[11] = _c7
    numpy.multiply(_c9, k_s, out=_jacobian[12:13])
    numpy.multiply(-_c3, _c9, out=_jacobian[13:14])
    numpy.multiply(_c9, c_s, out=_jacobian[14:15])
    numpy.multiply(-_c1, _c9, out=_jacobian[15:16])
    _jacobian = numpy.moveaxis(_jacobian.reshape((4, 4) + shape), (0, 1), (-2, -1))
    return _jacobian


def outputs(state, inputs, input_rates, *, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0):
    """Outputs y(x, u, u') of the nonlinear model (absolute values, q'' from rhs).

    Parameters
    ----------
    state : array_like, shape (..., 4)
        [z_s, z_u, z_s_dot, z_u_dot] (SI)
    inputs : array_like, shape (..., 2)
        [z_r [m], U [N]]
    input_rates : array_like, shape (..., 2)
        time derivatives of the inputs, same order
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]

    Returns
    -------
    y : numpy.ndarray, shape (..., 5)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    z_s = state[..., 0]
    z_u = state[..., 1]
    z_s__dot = state[..., 2]
    z_u__dot = state[..., 3]
    z_r = inputs[..., 0]
    U = inputs[..., 1]
    z_r__dot = input_rates[..., 0]
    U__dot = input_rates[..., 1]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(z_s), numpy.shape(z_u), numpy.shape(z_s__dot), numpy.shape(z_u__dot), numpy.shape(z_r), numpy.shape(U), numpy.shape(z_r__dot), numpy.shape(U__dot))
    _c4 = m_s**(-1.0)
    _c19 = U - c_s*z_s__dot + c_s*z_u__dot - k_s*z_s + k_s*z_u
    _c21 = -z_u
    _y = numpy.zeros((5,) + shape)
    _y[0] = z_s
    _y[1] = z_u
    numpy.add(_c21, z_s, out=_y[2:3])
    numpy.add(-_c21, -z_r, out=_y[3:4])
    numpy.multiply(_c19, _c4, out=_y[4:5])
    _y = numpy.moveaxis(_y.reshape((5,) + shape), (0,), (-1,))
    return _y


def static_equilibrium(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0):
    """Static equilibrium: the coordinates (then the internal states) at rest (closed form).

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]

    Returns
    -------
    coordinates : numpy.ndarray, shape (..., 2)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _coordinates = numpy.zeros((2,) + shape)
    _coordinates = numpy.moveaxis(_coordinates.reshape((2,) + shape), (0,), (-1,))
    return _coordinates


def tf_den(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Denominator det(M s^2 + C s + K), highest power of s first.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    den : numpy.ndarray, shape (..., 5)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _c16 = c_s*c_t
    _c23 = c_t*m_s
    _c24 = c_s*m_s + c_s*m_u
    _c25 = k_t*m_s
    _c26 = _c16 + _c25
    _c27 = k_s*m_s + k_s*m_u
    _den = numpy.zeros((5,) + shape)
    numpy.multiply(m_s, m_u, out=_den[0:1])
    numpy.add(_c23, _c24, out=_den[1:2])
    numpy.add(_c26, _c27, out=_den[2:3])
    numpy.add(c_s*k_t, c_t*k_s, out=_den[3:4])
    numpy.multiply(k_s, k_t, out=_den[4:5])
    _den = numpy.moveaxis(_den.reshape((5,) + shape), (0,), (-1,))
    return _den


def tf_num(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Numerators of every output/input pair, highest power first, zero-padded to the denominator's length.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    num : numpy.ndarray, shape (..., 5, 2, 5)

    Index as num[..., OUTPUTS.index(y), INPUTS.index(u), :].
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _c16 = c_s*c_t
    _c22 = m_s*m_u
    _c23 = c_t*m_s
    _c24 = c_s*m_s + c_s*m_u
    _c25 = k_t*m_s
    _c27 = k_s*m_s + k_s*m_u
    _c28 = c_s*k_t + c_t*k_s
    _c29 = k_s*k_t
    _c30 = -m_s
    _num = numpy.zeros((50,) + shape)
    _num[2] = _c16
    _num[3] = _c28
    _num[4] = _c29
    _num[7] = m_u
    _num[8] = c_t
    _num[9] = k_t
    _num[11] = _c23
    numpy.add(_c16, _c25, out=_num[12:13])
    _num[13] = _c28
    _num[14] = _c29
    _num[17] = _c30
    numpy.negative(_c23, out=_num[21:22])
    numpy.negative(_c25, out=_num[22:23])
    numpy.add(m_s, m_u, out=_num[27:28])
    _num[28] = c_t
    _num[29] = k_t
    numpy.negative(_c22, out=_num[30:31])
    numpy.negative(_c24, out=_num[31:32])
    numpy.negative(_c27, out=_num[32:33])
    _num[37] = _c30
    _num[40] = _c16
    _num[41] = _c28
    _num[42] = _c29
    _num[45] = m_u
    _num[46] = c_t
    _num[47] = k_t
    _num = numpy.moveaxis(_num.reshape((5, 2, 5) + shape), (0, 1, 2), (-3, -2, -1))
    return _num


def impedance_matrices(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Matrices of Z(s) = M s^2 + C s + K of the coordinates and internal states [q; w]: M = diag(M, 0), C = [[C, 0], [-Gv, E]], K = [[K, Kw], [-Gq, -Gw]].

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 2, 2)
    C : numpy.ndarray, shape (..., 2, 2)
    K : numpy.ndarray, shape (..., 2, 2)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _c0 = -c_s
    _c2 = -k_s
    _M = numpy.zeros((4,) + shape)
    _M[0] = m_s
    _M[3] = m_u
    _M = numpy.moveaxis(_M.reshape((2, 2) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((4,) + shape)
    _C[0] = c_s
    _C[1] = _c0
    _C[2] = _c0
    numpy.add(c_s, c_t, out=_C[3:4])
    _C = numpy.moveaxis(_C.reshape((2, 2) + shape), (0, 1), (-2, -1))
    _K = numpy.zeros((4,) + shape)
    _K[0] = k_s
    _K[1] = _c2
    _K[2] = _c2
    numpy.add(k_s, k_t, out=_K[3:4])
    _K = numpy.moveaxis(_K.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _M, _C, _K


def impedance_input_matrices(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Input matrices [B0; Hu] and [B1; Hd] of the coordinates and internal states [q; w].

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 2, 2)
    B1 : numpy.ndarray, shape (..., 2, 2)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
    _B0 = numpy.zeros((4,) + shape)
    _B0[1] = 1
    _B0[2] = k_t
    _B0[3] = -1
    _B0 = numpy.moveaxis(_B0.reshape((2, 2) + shape), (0, 1), (-2, -1))
    _B1 = numpy.zeros((4,) + shape)
    _B1[2] = c_t
    _B1 = numpy.moveaxis(_B1.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _B0, _B1


def output_maps(*, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Output maps of y = Cq x + Cv x' + Ca x'' + Du u + Dd u' over x = [q; w] (used for the transfer functions).

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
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
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t))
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
    _Du[6] = -1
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
    raise ValueError("model 'quarter_car_active' has its static equilibrium in closed form, so it has no static_residual; call static_equilibrium() for the operating point.")


def static_jacobian(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'quarter_car_active' has its static equilibrium in closed form, so it has no static_jacobian; call static_equilibrium() for the operating point.")


def rhs_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m_s = params[_i, 0]
        m_u = params[_i, 1]
        k_s = params[_i, 2]
        c_s = params[_i, 3]
        k_t = params[_i, 4]
        c_t = params[_i, 5]
        z_s = state[_i, 0]
        z_u = state[_i, 1]
        z_s__dot = state[_i, 2]
        z_u__dot = state[_i, 3]
        z_r = inputs[_i, 0]
        U = inputs[_i, 1]
        z_r__dot = input_rates[_i, 0]
        _c4 = 1/m_s
        _c9 = 1/m_u
        _c19 = U - c_s*z_s__dot + c_s*z_u__dot - k_s*z_s + k_s*z_u
        _c20 = _c19*_c4
        out[_i, 0] = z_s__dot
        out[_i, 1] = z_u__dot
        out[_i, 2] = _c20
        out[_i, 3] = _c9*(-_c19 + c_t*z_r__dot - c_t*z_u__dot + k_t*z_r - k_t*z_u)


def rhs_jacobian_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs_jacobian of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m_s = params[_i, 0]
        m_u = params[_i, 1]
        k_s = params[_i, 2]
        c_s = params[_i, 3]
        k_t = params[_i, 4]
        c_t = params[_i, 5]
        _c1 = c_s + c_t
        _c3 = k_s + k_t
        _c4 = 1/m_s
        _c5 = _c4*k_s
        _c6 = -_c5
        _c7 = _c4*c_s
        _c8 = -_c7
        _c9 = 1/m_u
        _c10 = _c9*k_s
        _c12 = _c9*c_s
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
        m_s = params[_i, 0]
        k_s = params[_i, 2]
        c_s = params[_i, 3]
        z_s = state[_i, 0]
        z_u = state[_i, 1]
        z_s__dot = state[_i, 2]
        z_u__dot = state[_i, 3]
        z_r = inputs[_i, 0]
        U = inputs[_i, 1]
        _c4 = 1/m_s
        _c19 = U - c_s*z_s__dot + c_s*z_u__dot - k_s*z_s + k_s*z_u
        _c20 = _c19*_c4
        _c21 = -z_u
        out[_i, 0] = z_s
        out[_i, 1] = z_u
        out[_i, 2] = _c21 + z_s
        out[_i, 3] = -_c21 - z_r
        out[_i, 4] = _c20


def state_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, state_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m_s = params[0, _i]
        m_u = params[1, _i]
        k_s = params[2, _i]
        c_s = params[3, _i]
        k_t = params[4, _i]
        c_t = params[5, _i]
        _c1 = c_s + c_t
        _c3 = k_s + k_t
        _c4 = 1/m_s
        _c5 = _c4*k_s
        _c6 = -_c5
        _c7 = _c4*c_s
        _c8 = -_c7
        _c9 = 1/m_u
        _c10 = _c9*k_s
        _c11 = -_c3*_c9
        _c12 = _c9*c_s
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
        m_s = params[0, _i]
        m_u = params[1, _i]
        c_s = params[3, _i]
        k_t = params[4, _i]
        c_t = params[5, _i]
        _c4 = 1/m_s
        _c7 = _c4*c_s
        _c9 = 1/m_u
        _c14 = _c9*c_t
        _c15 = _c14*_c7
        _c16 = c_s*c_t
        _c17 = (-_c16 - c_t**2 + k_t*m_u)/m_u**2
        _c18 = -_c9
        out[_i, 1, 0] = _c14
        out[_i, 2, 0] = _c15
        out[_i, 2, 1] = _c4
        out[_i, 3, 0] = _c17
        out[_i, 3, 1] = _c18
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 1, 1] = 0.0


def output_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, output_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m_s = params[0, _i]
        k_s = params[2, _i]
        c_s = params[3, _i]
        _c4 = 1/m_s
        _c5 = _c4*k_s
        _c6 = -_c5
        _c7 = _c4*c_s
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
        m_s = params[0, _i]
        m_u = params[1, _i]
        c_s = params[3, _i]
        c_t = params[5, _i]
        _c4 = 1/m_s
        _c7 = _c4*c_s
        _c9 = 1/m_u
        _c14 = _c9*c_t
        _c15 = _c14*_c7
        out[_i, 3, 0] = -1
        out[_i, 4, 0] = _c15
        out[_i, 4, 1] = _c4
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 2, 0] = 0.0
            out[_i, 2, 1] = 0.0
            out[_i, 3, 1] = 0.0


def tf_pair(output, input, *, m_s=227.0, m_u=22.7, k_s=81000.0, c_s=7710.0, k_t=350000.0, c_t=0.0, equilibrium=None):
    """Numerator and denominator of one output/input pair (names as in OUTPUTS, INPUTS).

    Parameters
    ----------
    output, input : str
        Names as in OUTPUTS and INPUTS.
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    c_s : float or array_like, default 7710.0
        suspension damping coefficient [N*s/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    (num, den) : tuple of numpy.ndarray
        Highest power of s first; num zero-padded to the denominator's length.
    """
    _k, _j = OUTPUTS.index(output), INPUTS.index(input)  # names no parameter can take
    num = tf_num(m_s=m_s, m_u=m_u, k_s=k_s, c_s=c_s, k_t=k_t, c_t=c_t, equilibrium=equilibrium)[..., _k, _j, :]
    return num, tf_den(m_s=m_s, m_u=m_u, k_s=k_s, c_s=c_s, k_t=k_t, c_t=c_t, equilibrium=equilibrium)
