# symveh-generated: written by `symveh generate` from quarter_car_semiactive.py; do not edit by hand.
# model-sha256: 325cd7ecbe85951ba16a8b186febf3e1703f2e749127c13b2ecb935430ad77df
# sympy-version: 1.14.0
# symveh-version: 0.1.0
# body-sha256: f90451e4a5c2b76b1d8d4d6bcc8fbce66ec469154622133f821fd5befd4e920a
"""Generated numeric code for the model 'quarter_car_semiactive': Quarter car with an MR damper under on/off skyhook control.

Plain numpy, vectorized over parameter arrays: every argument broadcasts,
and every matrix comes back with its axes last, shape (..., rows, cols).
"""

import math

import numpy

MODEL = 'quarter_car_semiactive'
PARAMETERS = ('m_s', 'm_u', 'k_s', 'k_t', 'c_t', 'V_max', 'mr_c0a', 'mr_c0b', 'mr_k0', 'mr_c1a', 'mr_c1b', 'mr_k1', 'mr_x0', 'mr_alpha_a', 'mr_alpha_b', 'mr_gamma', 'mr_beta', 'mr_A', 'mr_eta')
UNITS = {'m_s': 'kg', 'm_u': 'kg', 'k_s': 'N/m', 'k_t': 'N/m', 'c_t': 'N*s/m', 'V_max': 'V', 'mr_c0a': 'N*s/m', 'mr_c0b': 'N*s/(m*V)', 'mr_k0': 'N/m', 'mr_c1a': 'N*s/m', 'mr_c1b': 'N*s/(m*V)', 'mr_k1': 'N/m', 'mr_x0': 'm', 'mr_alpha_a': 'N/m', 'mr_alpha_b': 'N/(m*V)', 'mr_gamma': '1/m**2', 'mr_beta': '1/m**2', 'mr_A': 'dimensionless', 'mr_eta': '1/s'}
DEFAULTS = {'m_s': 227.0, 'm_u': 22.7, 'k_s': 81000.0, 'k_t': 350000.0, 'c_t': 0.0, 'V_max': 2.25, 'mr_c0a': 2100.0, 'mr_c0b': 350.0, 'mr_k0': 4690.0, 'mr_c1a': 28300.0, 'mr_c1b': 295.0, 'mr_k1': 500.0, 'mr_x0': 0.143, 'mr_alpha_a': 14000.0, 'mr_alpha_b': 69500.0, 'mr_gamma': 3630000.0, 'mr_beta': 3630000.0, 'mr_A': 301.0, 'mr_eta': 190.0}
COORDINATES = ('z_s', 'z_u')
INPUTS = ('z_r',)
OUTPUTS = ('z_s', 'z_u', 'travel', 'tyre_deflection', 'body_acceleration', 'damper_force', 'damper_power', 'command')
INTERNAL_STATES = ('mr_y', 'mr_z', 'mr_u')
STATES = ('z_s', 'z_u', 'z_s_dot', 'p_z_u', 'mr_y', 'mr_z', 'mr_u')
NONLINEAR_STATES = ('z_s', 'z_u', 'z_s_dot', 'z_u_dot', 'mr_y', 'mr_z', 'mr_u')
FORMS = 'agree'
FORMS_DETAIL = 'Newton and Lagrange forms agree for every coordinate.'
_Z_PATTERN = ((1, 1, 1, 1, 0), (1, 1, 1, 1, 0), (1, 1, 1, 1, 0), (1, 1, 1, 1, 0), (0, 0, 0, 0, 1))
_R_PATTERN = ((0,), (1,), (0,), (0,), (0,))
_C_PATTERN = ((1, 0, 0, 0, 0), (0, 1, 0, 0, 0), (1, 1, 0, 0, 0), (0, 1, 0, 0, 0), (1, 0, 0, 0, 0), (1, 1, 1, 1, 0), (0, 0, 0, 0, 0), (0, 0, 0, 0, 0))
_D_PATTERN = ((0,), (0,), (0,), (1,), (0,), (0,), (0,), (0,))
_DEN_MASK = (1, 1, 1, 1, 1, 1, 1, 0)
_NUM_MASK = (((0, 0, 1, 1, 1, 1, 1, 0),), ((0, 1, 1, 1, 1, 1, 1, 0),), ((0, 1, 1, 1, 1, 0, 0, 0),), ((1, 1, 1, 1, 1, 0, 0, 0),), ((1, 1, 1, 1, 1, 0, 0, 0),), ((1, 1, 1, 1, 1, 0, 0, 0),), ((0, 0, 0, 0, 0, 0, 0, 0),), ((0, 0, 0, 0, 0, 0, 0, 0),))
NUM_DEGREE = ((5,), (6,), (6,), (7,), (7,), (7,), (0,), (0,))
OPERATING_POINT = 'closed form'



class EquilibriumError(RuntimeError):
    """No static equilibrium the model can rest in, for some parameter set."""

def mass_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Mass matrix M of the linear model.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 2, 2)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _M = numpy.zeros((4,) + shape)
    _M[0] = m_s
    _M[3] = m_u
    _M = numpy.moveaxis(_M.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _M


def damping_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Damping matrix C of the linear model.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 2, 2)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _c0 = mr_c0a + mr_c1a
    _c1 = _c0**(-1.0)
    _c2 = mr_c0a*mr_c1a
    _c3 = _c1*_c2
    _c4 = -_c3
    _C = numpy.zeros((4,) + shape)
    _C[0] = _c3
    _C[1] = _c4
    _C[2] = _c4
    numpy.add(_c3, c_t, out=_C[3:4])
    _C = numpy.moveaxis(_C.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _C


def stiffness_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Stiffness matrix K of the linear model.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    K : numpy.ndarray, shape (..., 2, 2)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _c0 = mr_c0a + mr_c1a
    _c1 = _c0**(-1.0)
    _c6 = mr_c1a*mr_k0
    _c7 = _c1*_c6
    _c8 = _c7 + mr_k1
    _c9 = _c8 + k_s
    _c10 = -_c9
    _K = numpy.zeros((4,) + shape)
    _K[0] = _c9
    _K[1] = _c10
    _K[2] = _c10
    numpy.add(_c9, k_t, out=_K[3:4])
    _K = numpy.moveaxis(_K.reshape((2, 2) + shape), (0, 1), (-2, -1))
    return _K


def input_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Input matrix B0 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 2, 1)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _B0 = numpy.zeros((2,) + shape)
    _B0[1] = k_t
    _B0 = numpy.moveaxis(_B0.reshape((2, 1) + shape), (0, 1), (-2, -1))
    return _B0


def input_rate_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Input-rate matrix B1 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B1 : numpy.ndarray, shape (..., 2, 1)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _B1 = numpy.zeros((2,) + shape)
    _B1[1] = c_t
    _B1 = numpy.moveaxis(_B1.reshape((2, 1) + shape), (0, 1), (-2, -1))
    return _B1


def state_coupling_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Coupling Kw of the internal states into the coordinates' equations.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Kw : numpy.ndarray, shape (..., 2, 3)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _c0 = mr_c0a + mr_c1a
    _c1 = _c0**(-1.0)
    _c6 = mr_c1a*mr_k0
    _c7 = _c1*_c6
    _c13 = _c1*mr_alpha_a
    _c14 = _c13*mr_c1a
    _Kw = numpy.zeros((6,) + shape)
    numpy.negative(_c7, out=_Kw[0:1])
    _Kw[1] = _c14
    _Kw[3] = _c7
    numpy.negative(_c14, out=_Kw[4:5])
    _Kw = numpy.moveaxis(_Kw.reshape((2, 3) + shape), (0, 1), (-2, -1))
    return _Kw


def state_rate_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Rate matrix E of the internal states' first-order equations.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    E : numpy.ndarray, shape (..., 3, 3)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _E = numpy.zeros((9,) + shape)
    numpy.add(mr_c0a, mr_c1a, out=_E[0:1])
    _E[4] = 1
    _E[8] = 1
    _E = numpy.moveaxis(_E.reshape((3, 3) + shape), (0, 1), (-2, -1))
    return _E


def state_coordinate_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Coordinate matrix Gq of the internal states' equations.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gq : numpy.ndarray, shape (..., 3, 2)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _c0 = mr_c0a + mr_c1a
    _c1 = _c0**(-1.0)
    _c17 = _c1*mr_k0
    _c18 = _c17*mr_A
    _Gq = numpy.zeros((6,) + shape)
    _Gq[0] = mr_k0
    numpy.negative(mr_k0, out=_Gq[1:2])
    numpy.negative(_c18, out=_Gq[2:3])
    _Gq[3] = _c18
    _Gq = numpy.moveaxis(_Gq.reshape((3, 2) + shape), (0, 1), (-2, -1))
    return _Gq


def state_velocity_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Velocity matrix Gv of the internal states' equations.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gv : numpy.ndarray, shape (..., 3, 2)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _c0 = mr_c0a + mr_c1a
    _c1 = _c0**(-1.0)
    _c21 = -mr_A
    _c22 = _c1*mr_c0a
    _c23 = _c21 + _c22*mr_A
    _Gv = numpy.zeros((6,) + shape)
    _Gv[0] = mr_c0a
    numpy.negative(mr_c0a, out=_Gv[1:2])
    numpy.negative(_c23, out=_Gv[2:3])
    _Gv[3] = _c23
    _Gv = numpy.moveaxis(_Gv.reshape((3, 2) + shape), (0, 1), (-2, -1))
    return _Gv


def state_self_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Matrix Gw of the internal states in their own equations.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gw : numpy.ndarray, shape (..., 3, 3)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _c0 = mr_c0a + mr_c1a
    _c1 = _c0**(-1.0)
    _c13 = _c1*mr_alpha_a
    _c17 = _c1*mr_k0
    _c25 = _c13*mr_A
    _Gw = numpy.zeros((9,) + shape)
    numpy.negative(mr_k0, out=_Gw[0:1])
    _Gw[1] = mr_alpha_a
    numpy.multiply(_c17, mr_A, out=_Gw[3:4])
    numpy.negative(_c25, out=_Gw[4:5])
    numpy.negative(mr_eta, out=_Gw[8:9])
    _Gw = numpy.moveaxis(_Gw.reshape((3, 3) + shape), (0, 1), (-2, -1))
    return _Gw


def state_equation_input_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Input matrix Hu of the internal states' equations.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Hu : numpy.ndarray, shape (..., 3, 1)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _Hu = numpy.zeros((3,) + shape)
    _Hu = numpy.moveaxis(_Hu.reshape((3, 1) + shape), (0, 1), (-2, -1))
    return _Hu


def state_equation_input_rate_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Input-rate matrix Hd of the internal states' equations.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Hd : numpy.ndarray, shape (..., 3, 1)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _Hd = numpy.zeros((3,) + shape)
    _Hd = numpy.moveaxis(_Hd.reshape((3, 1) + shape), (0, 1), (-2, -1))
    return _Hd


def internal_states_at_rest(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """The internal states at the static equilibrium (the linear model's operating point).

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    w : numpy.ndarray, shape (..., 3)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _w = numpy.zeros((3,) + shape)
    _w = numpy.moveaxis(_w.reshape((3,) + shape), (0,), (-1,))
    return _w


def state_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """State matrix A of x' = A x + B u.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 7, 7)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _c0 = mr_c0a + mr_c1a
    _c1 = _c0**(-1.0)
    _c2 = mr_c0a*mr_c1a
    _c6 = mr_c1a*mr_k0
    _c13 = _c1*mr_alpha_a
    _c17 = _c1*mr_k0
    _c18 = _c17*mr_A
    _c22 = _c1*mr_c0a
    _c25 = _c13*mr_A
    _c28 = m_s*mr_c0a
    _c29 = m_s*mr_c1a
    _c30 = (_c28 + _c29)**(-1.0)
    _c31 = _c6 + mr_c0a*mr_k1 + mr_c1a*mr_k1
    _c32 = _c31 + k_s*mr_c0a + k_s*mr_c1a
    _c33 = _c30*_c32
    _c35 = -_c32
    _c36 = _c30*_c35
    _c38 = _c2*_c30
    _c41 = mr_alpha_a*mr_c1a
    _c43 = (m_u*mr_c0a + m_u*mr_c1a)**(-1.0)
    _c47 = c_t*mr_c0a
    _c48 = c_t*mr_c1a
    _c52 = -_c17
    _c54 = _c1*mr_A*mr_c1a
    _A = numpy.zeros((49,) + shape)
    _A[2] = 1
    _A[10] = 1
    numpy.negative(_c33, out=_A[14:15])
    numpy.negative(_c36, out=_A[15:16])
    numpy.negative(_c38, out=_A[16:17])
    _A[17] = _c38
    numpy.multiply(_c30, _c6, out=_A[18:19])
    numpy.multiply(-_c30, _c41, out=_A[19:20])
    numpy.multiply(-_c35, _c43, out=_A[21:22])
    numpy.multiply(-_c43, _c32 + k_t*mr_c0a + k_t*mr_c1a, out=_A[22:23])
    numpy.multiply(_c2, _c43, out=_A[23:24])
    numpy.multiply(-_c43, _c2 + _c47 + _c48, out=_A[24:25])
    numpy.multiply(-_c43, _c6, out=_A[25:26])
    numpy.multiply(_c41, _c43, out=_A[26:27])
    _A[28] = _c17
    _A[29] = _c52
    _A[30] = _c22
    numpy.negative(_c22, out=_A[31:32])
    _A[32] = _c52
    _A[33] = _c13
    numpy.negative(_c18, out=_A[35:36])
    _A[36] = _c18
    _A[37] = _c54
    numpy.negative(_c54, out=_A[38:39])
    _A[39] = _c18
    numpy.negative(_c25, out=_A[40:41])
    numpy.negative(mr_eta, out=_A[48:49])
    _A = numpy.moveaxis(_A.reshape((7, 7) + shape), (0, 1), (-2, -1))
    return _A


def state_input_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Input matrix B of x' = A x + B u.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B : numpy.ndarray, shape (..., 7, 1)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _c28 = m_s*mr_c0a
    _c29 = m_s*mr_c1a
    _c43 = (m_u*mr_c0a + m_u*mr_c1a)**(-1.0)
    _c47 = c_t*mr_c0a
    _c48 = c_t*mr_c1a
    _c56 = m_u**(-1.0)
    _c58 = _c47*mr_c1a
    _c60 = m_u**2
    _c61 = c_t**2
    _B = numpy.zeros((7,) + shape)
    numpy.multiply(_c56, c_t, out=_B[1:2])
    numpy.multiply(_c58, (_c28*m_u + _c29*m_u)**(-1.0), out=_B[2:3])
    numpy.multiply((_c60*mr_c0a + _c60*mr_c1a)**(-1.0), -_c58 - _c61*mr_c0a - _c61*mr_c1a + k_t*m_u*mr_c0a + k_t*m_u*mr_c1a, out=_B[3:4])
    numpy.multiply(-_c43, _c47, out=_B[4:5])
    numpy.multiply(-_c43*_c48, mr_A, out=_B[5:6])
    _B = numpy.moveaxis(_B.reshape((7, 1) + shape), (0, 1), (-2, -1))
    return _B


def output_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Output matrix C of y = C x + D u.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 8, 7)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _c0 = mr_c0a + mr_c1a
    _c1 = _c0**(-1.0)
    _c2 = mr_c0a*mr_c1a
    _c3 = _c1*_c2
    _c6 = mr_c1a*mr_k0
    _c7 = _c1*_c6
    _c13 = _c1*mr_alpha_a
    _c28 = m_s*mr_c0a
    _c29 = m_s*mr_c1a
    _c30 = (_c28 + _c29)**(-1.0)
    _c31 = _c6 + mr_c0a*mr_k1 + mr_c1a*mr_k1
    _c32 = _c31 + k_s*mr_c0a + k_s*mr_c1a
    _c35 = -_c32
    _c38 = _c2*_c30
    _c41 = mr_alpha_a*mr_c1a
    _C = numpy.zeros((56,) + shape)
    _C[0] = 1
    _C[8] = 1
    _C[14] = 1
    _C[15] = -1
    _C[22] = 1
    numpy.multiply(_c30, _c35, out=_C[28:29])
    numpy.multiply(_c30, _c32, out=_C[29:30])
    numpy.negative(_c38, out=_C[30:31])
    _C[31] = _c38
    numpy.multiply(_c30, _c6, out=_C[32:33])
    numpy.multiply(-_c30, _c41, out=_C[33:34])
    numpy.multiply(_c1, _c31, out=_C[35:36])
    numpy.multiply(-_c1, _c31, out=_C[36:37])
    _C[37] = _c3
    numpy.negative(_c3, out=_C[38:39])
    numpy.negative(_c7, out=_C[39:40])
    numpy.multiply(_c13, mr_c1a, out=_C[40:41])
    _C = numpy.moveaxis(_C.reshape((8, 7) + shape), (0, 1), (-2, -1))
    return _C


def feedthrough_matrix(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Feedthrough matrix D of y = C x + D u.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    D : numpy.ndarray, shape (..., 8, 1)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _c28 = m_s*mr_c0a
    _c29 = m_s*mr_c1a
    _c43 = (m_u*mr_c0a + m_u*mr_c1a)**(-1.0)
    _c47 = c_t*mr_c0a
    _c58 = _c47*mr_c1a
    _D = numpy.zeros((8,) + shape)
    _D[3] = -1
    numpy.multiply(_c58, (_c28*m_u + _c29*m_u)**(-1.0), out=_D[4:5])
    numpy.multiply(-_c43, _c58, out=_D[5:6])
    _D = numpy.moveaxis(_D.reshape((8, 1) + shape), (0, 1), (-2, -1))
    return _D


def state_space(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """State space A, B, C, D in one call (shared subexpressions computed once).

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 7, 7)
    B : numpy.ndarray, shape (..., 7, 1)
    C : numpy.ndarray, shape (..., 8, 7)
    D : numpy.ndarray, shape (..., 8, 1)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _c0 = mr_c0a + mr_c1a
    _c1 = _c0**(-1.0)
    _c2 = mr_c0a*mr_c1a
    _c3 = _c1*_c2
    _c6 = mr_c1a*mr_k0
    _c7 = _c1*_c6
    _c13 = _c1*mr_alpha_a
    _c17 = _c1*mr_k0
    _c18 = _c17*mr_A
    _c22 = _c1*mr_c0a
    _c25 = _c13*mr_A
    _c28 = m_s*mr_c0a
    _c29 = m_s*mr_c1a
    _c30 = (_c28 + _c29)**(-1.0)
    _c31 = _c6 + mr_c0a*mr_k1 + mr_c1a*mr_k1
    _c32 = _c31 + k_s*mr_c0a + k_s*mr_c1a
    _c33 = _c30*_c32
    _c35 = -_c32
    _c36 = _c30*_c35
    _c38 = _c2*_c30
    _c39 = -_c38
    _c40 = _c30*_c6
    _c41 = mr_alpha_a*mr_c1a
    _c42 = -_c30*_c41
    _c43 = (m_u*mr_c0a + m_u*mr_c1a)**(-1.0)
    _c47 = c_t*mr_c0a
    _c48 = c_t*mr_c1a
    _c52 = -_c17
    _c54 = _c1*mr_A*mr_c1a
    _c56 = m_u**(-1.0)
    _c58 = _c47*mr_c1a
    _c59 = _c58/(_c28*m_u + _c29*m_u)
    _c60 = m_u**2
    _c61 = c_t**2
    _A = numpy.zeros((49,) + shape)
    _A[2] = 1
    _A[10] = 1
    numpy.negative(_c33, out=_A[14:15])
    numpy.negative(_c36, out=_A[15:16])
    _A[16] = _c39
    _A[17] = _c38
    _A[18] = _c40
    _A[19] = _c42
    numpy.multiply(-_c35, _c43, out=_A[21:22])
    numpy.multiply(-_c43, _c32 + k_t*mr_c0a + k_t*mr_c1a, out=_A[22:23])
    numpy.multiply(_c2, _c43, out=_A[23:24])
    numpy.multiply(-_c43, _c2 + _c47 + _c48, out=_A[24:25])
    numpy.multiply(-_c43, _c6, out=_A[25:26])
    numpy.multiply(_c41, _c43, out=_A[26:27])
    _A[28] = _c17
    _A[29] = _c52
    _A[30] = _c22
    numpy.negative(_c22, out=_A[31:32])
    _A[32] = _c52
    _A[33] = _c13
    numpy.negative(_c18, out=_A[35:36])
    _A[36] = _c18
    _A[37] = _c54
    numpy.negative(_c54, out=_A[38:39])
    _A[39] = _c18
    numpy.negative(_c25, out=_A[40:41])
    numpy.negative(mr_eta, out=_A[48:49])
    _A = numpy.moveaxis(_A.reshape((7, 7) + shape), (0, 1), (-2, -1))
    _B = numpy.zeros((7,) + shape)
    numpy.multiply(_c56, c_t, out=_B[1:2])
    _B[2] = _c59
    numpy.multiply((_c60*mr_c0a + _c60*mr_c1a)**(-1.0), -_c58 - _c61*mr_c0a - _c61*mr_c1a + k_t*m_u*mr_c0a + k_t*m_u*mr_c1a, out=_B[3:4])
    numpy.multiply(-_c43, _c47, out=_B[4:5])
    numpy.multiply(-_c43*_c48, mr_A, out=_B[5:6])
    _B = numpy.moveaxis(_B.reshape((7, 1) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((56,) + shape)
    _C[0] = 1
    _C[8] = 1
    _C[14] = 1
    _C[15] = -1
    _C[22] = 1
    _C[28] = _c36
    _C[29] = _c33
    _C[30] = _c39
    _C[31] = _c38
    _C[32] = _c40
    _C[33] = _c42
    numpy.multiply(_c1, _c31, out=_C[35:36])
    numpy.multiply(-_c1, _c31, out=_C[36:37])
    _C[37] = _c3
    numpy.negative(_c3, out=_C[38:39])
    numpy.negative(_c7, out=_C[39:40])
    numpy.multiply(_c13, mr_c1a, out=_C[40:41])
    _C = numpy.moveaxis(_C.reshape((8, 7) + shape), (0, 1), (-2, -1))
    _D = numpy.zeros((8,) + shape)
    _D[3] = -1
    _D[4] = _c59
    numpy.multiply(-_c43, _c58, out=_D[5:6])
    _D = numpy.moveaxis(_D.reshape((8, 1) + shape), (0, 1), (-2, -1))
    return _A, _B, _C, _D


def rhs(state, inputs, input_rates, *, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0):
    """Nonlinear right-hand side x' = F(x, u, u') with x = [q, q', w] (Newton form and the internal states' first-order equations).

    Parameters
    ----------
    state : array_like, shape (..., 7)
        [z_s, z_u, z_s_dot, z_u_dot, mr_y, mr_z, mr_u] (SI)
    inputs : array_like, shape (..., 1)
        [z_r [m]]
    input_rates : array_like, shape (..., 1)
        time derivatives of the inputs, same order
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]

    Returns
    -------
    xdot : numpy.ndarray, shape (..., 7)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    z_s = state[..., 0]
    z_u = state[..., 1]
    z_s__dot = state[..., 2]
    z_u__dot = state[..., 3]
    mr_y = state[..., 4]
    mr_z = state[..., 5]
    mr_u = state[..., 6]
    z_r = inputs[..., 0]
    z_r__dot = input_rates[..., 0]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta), numpy.shape(z_s), numpy.shape(z_u), numpy.shape(z_s__dot), numpy.shape(z_u__dot), numpy.shape(z_r), numpy.shape(z_r__dot), numpy.shape(mr_y), numpy.shape(mr_z), numpy.shape(mr_u))
    _c0 = mr_c0a + mr_c1a
    _c2 = mr_c0a*mr_c1a
    _c6 = mr_c1a*mr_k0
    _c56 = m_u**(-1.0)
    _c68 = m_s**(-1.0)
    _c69 = mr_c0b*mr_u
    _c70 = mr_c1b*mr_u
    _c71 = _c0 + _c69 + _c70
    _c72 = _c71**(-1.0)
    _c73 = mr_alpha_a*mr_z
    _c74 = _c72*_c73
    _c75 = _c2*_c72
    _c76 = _c6*_c72
    _c77 = mr_alpha_b*mr_u
    _c78 = _c77*mr_z
    _c79 = _c72*_c78
    _c80 = mr_c0a*z_s__dot
    _c81 = _c72*_c80
    _c82 = _c69*z_s__dot
    _c83 = _c72*_c82
    _c84 = mr_k0*z_s
    _c85 = _c72*_c84
    _c86 = mr_c0a*z_u__dot
    _c87 = _c72*_c86
    _c88 = _c69*z_u__dot
    _c89 = _c72*_c88
    _c90 = mr_k0*mr_y
    _c91 = _c72*_c90
    _c92 = mr_k0*z_u
    _c93 = _c72*_c92
    _c94 = mr_alpha_b*mr_z
    _c95 = _c72*_c94
    _c96 = mr_u**2
    _c97 = _c96*mr_c1b
    _c98 = mr_c0b*z_s__dot
    _c99 = _c72*_c98
    _c100 = mr_c0b*z_u__dot
    _c101 = _c100*_c72
    _c102 = -_c101*_c97 + _c70*_c74 + _c70*_c81 + _c70*_c85 - _c70*_c87 - _c70*_c91 - _c70*_c93 + _c74*mr_c1a + _c75*z_s__dot - _c75*z_u__dot - _c76*mr_y + _c76*z_s - _c76*z_u + _c79*mr_c1a + _c83*mr_c1a - _c89*mr_c1a + _c95*_c97 + _c97*_c99 + k_s*z_s - k_s*z_u + mr_k1*z_s - mr_k1*z_u
    _c104 = _c73 + _c78 + _c80 + _c82 + _c84 - _c86 - _c88 - _c90 - _c92
    _c105 = mr_z**2
    _c106 = _c105*mr_beta
    _c107 = mr_A*z_s__dot
    _c108 = _c69*_c72
    _c109 = mr_z**3
    _c110 = abs(mr_z)
    _c111 = _c74 + _c79 + _c81 + _c83 + _c85 - _c87 - _c89 - _c91 - _c93 - z_s__dot + z_u__dot
    _c112 = mr_gamma*abs(_c111)
    _c113 = _c110*_c112
    _xdot = numpy.zeros((7,) + shape)
    _xdot[0] = z_s__dot
    _xdot[1] = z_u__dot
    numpy.multiply(-_c102, _c68, out=_xdot[2:3])
    numpy.multiply(_c56, _c102 + c_t*z_r__dot - c_t*z_u__dot + k_t*z_r - k_t*z_u, out=_xdot[3:4])
    numpy.multiply(_c104, _c72, out=_xdot[4:5])
    numpy.add(_c105*_c72*mr_beta*mr_c0a*z_s__dot + _c105*_c72*mr_beta*mr_k0*z_s + _c105*mr_beta*z_u__dot - _c106*_c87 - _c106*_c89 - _c106*_c91 - _c106*_c93 - _c106*z_s__dot - _c107*_c108 + _c109*_c72*mr_alpha_a*mr_beta + _c109*_c72*mr_alpha_b*mr_beta*mr_u - _c113*mr_z + _c72*mr_A*mr_c0a*z_u__dot + _c72*mr_A*mr_c0b*mr_u*z_u__dot + _c72*mr_A*mr_k0*mr_y + _c72*mr_A*mr_k0*z_u - _c74*mr_A - _c79*mr_A - _c81*mr_A - _c85*mr_A + mr_A*z_s__dot - mr_A*z_u__dot, _c105*_c72*mr_beta*mr_c0b*mr_u*z_s__dot, out=_xdot[5:6])
    numpy.add(-mr_eta*mr_u, V_max*mr_eta*numpy.select([numpy.greater(z_s__dot**2 - z_s__dot*z_u__dot, 0),True], [1,0], default=numpy.nan), out=_xdot[6:7])
    _xdot = numpy.moveaxis(_xdot.reshape((7,) + shape), (0,), (-1,))
    return _xdot


def rhs_jacobian(state, inputs, input_rates, *, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0):
    """Jacobian dF/dx of the nonlinear right-hand side.

    Parameters
    ----------
    state : array_like, shape (..., 7)
        [z_s, z_u, z_s_dot, z_u_dot, mr_y, mr_z, mr_u] (SI)
    inputs : array_like, shape (..., 1)
        [z_r [m]]
    input_rates : array_like, shape (..., 1)
        time derivatives of the inputs, same order
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]

    Returns
    -------
    jacobian : numpy.ndarray, shape (..., 7, 7)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    z_s = state[..., 0]
    z_u = state[..., 1]
    z_s__dot = state[..., 2]
    z_u__dot = state[..., 3]
    mr_y = state[..., 4]
    mr_z = state[..., 5]
    mr_u = state[..., 6]
    z_r = inputs[..., 0]
    z_r__dot = input_rates[..., 0]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta), numpy.shape(z_s), numpy.shape(z_u), numpy.shape(z_s__dot), numpy.shape(z_u__dot), numpy.shape(z_r), numpy.shape(z_r__dot), numpy.shape(mr_y), numpy.shape(mr_z), numpy.shape(mr_u))
    _c0 = mr_c0a + mr_c1a
    _c2 = mr_c0a*mr_c1a
    _c6 = mr_c1a*mr_k0
    _c21 = -mr_A
    _c56 = m_u**(-1.0)
    _c68 = m_s**(-1.0)
    _c69 = mr_c0b*mr_u
    _c70 = mr_c1b*mr_u
    _c71 = _c0 + _c69 + _c70
    _c72 = _c71**(-1.0)
    _c73 = mr_alpha_a*mr_z
    _c74 = _c72*_c73
    _c75 = _c2*_c72
    _c76 = _c6*_c72
    _c77 = mr_alpha_b*mr_u
    _c78 = _c77*mr_z
    _c79 = _c72*_c78
    _c80 = mr_c0a*z_s__dot
    _c81 = _c72*_c80
    _c82 = _c69*z_s__dot
    _c83 = _c72*_c82
    _c84 = mr_k0*z_s
    _c85 = _c72*_c84
    _c86 = mr_c0a*z_u__dot
    _c87 = _c72*_c86
    _c88 = _c69*z_u__dot
    _c89 = _c72*_c88
    _c90 = mr_k0*mr_y
    _c91 = _c72*_c90
    _c92 = mr_k0*z_u
    _c93 = _c72*_c92
    _c94 = mr_alpha_b*mr_z
    _c95 = _c72*_c94
    _c96 = mr_u**2
    _c97 = _c96*mr_c1b
    _c98 = mr_c0b*z_s__dot
    _c99 = _c72*_c98
    _c100 = mr_c0b*z_u__dot
    _c101 = _c100*_c72
    _c104 = _c73 + _c78 + _c80 + _c82 + _c84 - _c86 - _c88 - _c90 - _c92
    _c105 = mr_z**2
    _c106 = _c105*mr_beta
    _c107 = mr_A*z_s__dot
    _c108 = _c69*_c72
    _c109 = mr_z**3
    _c110 = abs(mr_z)
    _c111 = _c74 + _c79 + _c81 + _c83 + _c85 - _c87 - _c89 - _c91 - _c93 - z_s__dot + z_u__dot
    _c112 = mr_gamma*abs(_c111)
    _c113 = _c110*_c112
    _c114 = _c72*mr_k0
    _c115 = _c114*_c70 + _c76
    _c116 = _c115 + k_s + mr_k1
    _c117 = _c72*mr_c0a
    _c118 = _c72*mr_c0b
    _c119 = _c108*mr_c1a + _c117*_c70 + _c118*_c97 + _c75
    _c120 = _c72*mr_alpha_a
    _c121 = _c72*_c77
    _c122 = _c120*_c70 + _c120*mr_c1a + _c121*mr_c1a + _c72*_c97*mr_alpha_b
    _c123 = _c71**(-2.0)
    _c124 = -mr_c0b - mr_c1b
    _c125 = _c123*_c124
    _c126 = _c125*_c73
    _c127 = _c125*_c78
    _c128 = _c125*_c80
    _c129 = _c125*_c82
    _c130 = _c125*_c84
    _c131 = _c125*_c97
    _c132 = -_c123*_c124*_c96*mr_c0b*mr_c1b*z_u__dot - _c123*_c124*mr_c0a*mr_c1a*z_u__dot - _c123*_c124*mr_c0a*mr_c1b*mr_u*z_u__dot - _c123*_c124*mr_c0b*mr_c1a*mr_u*z_u__dot - _c123*_c124*mr_c1a*mr_k0*mr_y - _c123*_c124*mr_c1a*mr_k0*z_u - _c123*_c124*mr_c1b*mr_k0*mr_u*mr_y - _c123*_c124*mr_c1b*mr_k0*mr_u*z_u + _c125*_c2*z_s__dot + _c125*_c6*z_s + _c126*_c70 + _c126*mr_c1a + _c127*mr_c1a + _c128*_c70 + _c129*mr_c1a + _c130*_c70 + _c131*_c94 + _c131*_c98 + 2*_c70*_c95 - _c72*mr_c0a*mr_c1b*z_u__dot - _c72*mr_c0b*mr_c1a*z_u__dot - 2*_c72*mr_c0b*mr_c1b*mr_u*z_u__dot - _c72*mr_c1b*mr_k0*mr_y - _c72*mr_c1b*mr_k0*z_u + _c74*mr_c1b + _c81*mr_c1b + 2*_c83*mr_c1b + _c85*mr_c1b + _c95*mr_c1a + _c99*mr_c1a
    _c133 = -_c114
    _c134 = _c69 + mr_c0a
    _c135 = _c77 + mr_alpha_a
    _c136 = _c110*mr_gamma*mr_z*numpy.sign(_c111)
    _c137 = -_c105*_c72*mr_beta*mr_k0 + _c114*_c136 + _c114*mr_A
    _c138 = _c117*mr_A
    _c139 = _c108*mr_A
    _c140 = _c106*_c117
    _c141 = _c106*_c108
    _c142 = _c108 + _c117 - 1
    _c143 = 2*mr_beta*mr_z
    _c144 = _c125*_c86
    _c145 = _c125*_c90
    _c146 = _c125*_c92
    _c147 = _c125*_c88
    _jacobian = numpy.zeros((49,) + shape)
    _jacobian[2] = 1
    _jacobian[10] = 1
    numpy.multiply(-_c116, _c68, out=_jacobian[14:15])
    numpy.multiply(_c116, _c68, out=_jacobian[15:16])
    numpy.multiply(-_c119, _c68, out=_jacobian[16:17])
    numpy.multiply(_c119, _c68, out=_jacobian[17:18])
    numpy.multiply(_c115, _c68, out=_jacobian[18:19])
    numpy.multiply(-_c122, _c68, out=_jacobian[19:20])
    numpy.multiply(-_c132, _c68, out=_jacobian[20:21])
    numpy.multiply(_c116, _c56, out=_jacobian[21:22])
    numpy.multiply(_c56, -_c116 - k_t, out=_jacobian[22:23])
    numpy.multiply(_c119, _c56, out=_jacobian[23:24])
    numpy.multiply(_c56, -_c119 - c_t, out=_jacobian[24:25])
    numpy.multiply(-_c115, _c56, out=_jacobian[25:26])
    numpy.multiply(_c122, _c56, out=_jacobian[26:27])
    numpy.multiply(_c132, _c56, out=_jacobian[27:28])
    _jacobian[28] = _c114
    _jacobian[29] = _c133
    numpy.multiply(_c134, _c72, out=_jacobian[30:31])
    numpy.multiply(-_c134, _c72, out=_jacobian[31:32])
    _jacobian[32] = _c133
    numpy.multiply(_c135, _c72, out=_jacobian[33:34])
    numpy.add(_c104*_c125, _c72*(-_c100 + _c94 + _c98), out=_jacobian[34:35])
    numpy.negative(_c137, out=_jacobian[35:36])
    _jacobian[36] = _c137
    numpy.add(-_c106 - _c138 - _c139 + _c140 + _c141 - _c21, -_c136*_c142, out=_jacobian[37:38])
    numpy.add(_c106 + _c138 + _c139 - _c140 - _c141 - mr_A, _c136*_c142, out=_jacobian[38:39])
    _jacobian[39] = _c137
    numpy.add(3*_c105*_c72*mr_alpha_a*mr_beta + 3*_c105*_c72*mr_alpha_b*mr_beta*mr_u - _c112*mr_z*numpy.sign(mr_z) - _c113 - _c120*mr_A - _c121*mr_A - _c136*(_c120 + _c121) - _c143*_c87 - _c143*_c89 - _c143*_c91 - _c143*_c93 - _c143*z_s__dot + 2*_c72*mr_beta*mr_c0a*mr_z*z_s__dot + 2*_c72*mr_beta*mr_k0*mr_z*z_s + 2*mr_beta*mr_z*z_u__dot, 2*_c72*mr_beta*mr_c0b*mr_u*mr_z*z_s__dot, out=_jacobian[40:41])
    numpy.add(-_c101*_c106 + _c105*_c123*_c124*mr_beta*mr_c0a*z_s__dot + _c105*_c123*_c124*mr_beta*mr_k0*z_s + _c105*_c72*mr_beta*mr_c0b*z_s__dot - _c106*_c144 - _c106*_c145 - _c106*_c146 - _c106*_c147 - _c107*_c118 - _c107*_c125*_c69 + _c109*_c123*_c124*mr_alpha_a*mr_beta + _c109*_c123*_c124*mr_alpha_b*mr_beta*mr_u + _c109*_c72*mr_alpha_b*mr_beta + _c123*_c124*mr_A*mr_c0a*z_u__dot + _c123*_c124*mr_A*mr_c0b*mr_u*z_u__dot + _c123*_c124*mr_A*mr_k0*mr_y + _c123*_c124*mr_A*mr_k0*z_u - _c126*mr_A - _c127*mr_A - _c128*mr_A - _c130*mr_A - _c136*(-_c101 + _c126 + _c127 + _c128 + _c129 + _c130 - _c144 - _c145 - _c146 - _c147 + _c95 + _c99) + _c72*mr_A*mr_c0b*z_u__dot - _c95*mr_A, _c105*_c123*_c124*mr_beta*mr_c0b*mr_u*z_s__dot, out=_jacobian[41:42])
    numpy.negative(mr_eta, out=_jacobian[48:49])
    _jacobian = numpy.moveaxis(_jacobian.reshape((7, 7) + shape), (0, 1), (-2, -1))
    return _jacobian


def outputs(state, inputs, input_rates, *, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0):
    """Outputs y(x, u, u') of the nonlinear model (absolute values, q'' from rhs).

    Parameters
    ----------
    state : array_like, shape (..., 7)
        [z_s, z_u, z_s_dot, z_u_dot, mr_y, mr_z, mr_u] (SI)
    inputs : array_like, shape (..., 1)
        [z_r [m]]
    input_rates : array_like, shape (..., 1)
        time derivatives of the inputs, same order
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]

    Returns
    -------
    y : numpy.ndarray, shape (..., 8)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    z_s = state[..., 0]
    z_u = state[..., 1]
    z_s__dot = state[..., 2]
    z_u__dot = state[..., 3]
    mr_y = state[..., 4]
    mr_z = state[..., 5]
    mr_u = state[..., 6]
    z_r = inputs[..., 0]
    z_r__dot = input_rates[..., 0]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta), numpy.shape(z_s), numpy.shape(z_u), numpy.shape(z_s__dot), numpy.shape(z_u__dot), numpy.shape(z_r), numpy.shape(z_r__dot), numpy.shape(mr_y), numpy.shape(mr_z), numpy.shape(mr_u))
    _c0 = mr_c0a + mr_c1a
    _c2 = mr_c0a*mr_c1a
    _c6 = mr_c1a*mr_k0
    _c68 = m_s**(-1.0)
    _c69 = mr_c0b*mr_u
    _c70 = mr_c1b*mr_u
    _c71 = _c0 + _c69 + _c70
    _c72 = _c71**(-1.0)
    _c73 = mr_alpha_a*mr_z
    _c74 = _c72*_c73
    _c75 = _c2*_c72
    _c76 = _c6*_c72
    _c77 = mr_alpha_b*mr_u
    _c78 = _c77*mr_z
    _c79 = _c72*_c78
    _c80 = mr_c0a*z_s__dot
    _c81 = _c72*_c80
    _c82 = _c69*z_s__dot
    _c83 = _c72*_c82
    _c84 = mr_k0*z_s
    _c85 = _c72*_c84
    _c86 = mr_c0a*z_u__dot
    _c87 = _c72*_c86
    _c88 = _c69*z_u__dot
    _c89 = _c72*_c88
    _c90 = mr_k0*mr_y
    _c91 = _c72*_c90
    _c92 = mr_k0*z_u
    _c93 = _c72*_c92
    _c94 = mr_alpha_b*mr_z
    _c95 = _c72*_c94
    _c96 = mr_u**2
    _c97 = _c96*mr_c1b
    _c98 = mr_c0b*z_s__dot
    _c99 = _c72*_c98
    _c100 = mr_c0b*z_u__dot
    _c101 = _c100*_c72
    _c102 = -_c101*_c97 + _c70*_c74 + _c70*_c81 + _c70*_c85 - _c70*_c87 - _c70*_c91 - _c70*_c93 + _c74*mr_c1a + _c75*z_s__dot - _c75*z_u__dot - _c76*mr_y + _c76*z_s - _c76*z_u + _c79*mr_c1a + _c83*mr_c1a - _c89*mr_c1a + _c95*_c97 + _c97*_c99 + k_s*z_s - k_s*z_u + mr_k1*z_s - mr_k1*z_u
    _c134 = _c69 + mr_c0a
    _c135 = _c77 + mr_alpha_a
    _c148 = -z_u
    _c149 = _c148 + z_s
    _c150 = z_s__dot - z_u__dot
    _c151 = _c149*mr_k1 + _c72*(_c70 + mr_c1a)*(_c134*_c150 + _c135*mr_z + mr_k0*(-mr_y + z_s - z_u))
    _y = numpy.zeros((8,) + shape)
    _y[0] = z_s
    _y[1] = z_u
    _y[2] = _c149
    numpy.add(-_c148, -z_r, out=_y[3:4])
    numpy.multiply(-_c102, _c68, out=_y[4:5])
    _y[5] = _c151
    numpy.multiply(_c150, _c151, out=_y[6:7])
    numpy.multiply(V_max, numpy.select([numpy.greater(_c150*z_s__dot, 0),True], [1,0], default=numpy.nan), out=_y[7:8])
    _y = numpy.moveaxis(_y.reshape((8,) + shape), (0,), (-1,))
    return _y


def static_equilibrium(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0):
    """Static equilibrium: the coordinates (then the internal states) at rest (closed form).

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]

    Returns
    -------
    coordinates : numpy.ndarray, shape (..., 5)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _coordinates = numpy.zeros((5,) + shape)
    _coordinates = numpy.moveaxis(_coordinates.reshape((5,) + shape), (0,), (-1,))
    return _coordinates


def impedance_matrices(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Matrices of Z(s) = M s^2 + C s + K of the coordinates and internal states [q; w]: M = diag(M, 0), C = [[C, 0], [-Gv, E]], K = [[K, Kw], [-Gq, -Gw]].

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 5, 5)
    C : numpy.ndarray, shape (..., 5, 5)
    K : numpy.ndarray, shape (..., 5, 5)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _c0 = mr_c0a + mr_c1a
    _c1 = _c0**(-1.0)
    _c2 = mr_c0a*mr_c1a
    _c3 = _c1*_c2
    _c4 = -_c3
    _c6 = mr_c1a*mr_k0
    _c7 = _c1*_c6
    _c8 = _c7 + mr_k1
    _c9 = _c8 + k_s
    _c10 = -_c9
    _c13 = _c1*mr_alpha_a
    _c14 = _c13*mr_c1a
    _c17 = _c1*mr_k0
    _c18 = _c17*mr_A
    _c19 = -_c18
    _c21 = -mr_A
    _c22 = _c1*mr_c0a
    _c23 = _c21 + _c22*mr_A
    _M = numpy.zeros((25,) + shape)
    _M[0] = m_s
    _M[6] = m_u
    _M = numpy.moveaxis(_M.reshape((5, 5) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((25,) + shape)
    _C[0] = _c3
    _C[1] = _c4
    _C[5] = _c4
    numpy.add(_c3, c_t, out=_C[6:7])
    numpy.negative(mr_c0a, out=_C[10:11])
    _C[11] = mr_c0a
    _C[12] = _c0
    _C[15] = _c23
    numpy.negative(_c23, out=_C[16:17])
    _C[18] = 1
    _C[24] = 1
    _C = numpy.moveaxis(_C.reshape((5, 5) + shape), (0, 1), (-2, -1))
    _K = numpy.zeros((25,) + shape)
    _K[0] = _c9
    _K[1] = _c10
    numpy.negative(_c7, out=_K[2:3])
    _K[3] = _c14
    _K[5] = _c10
    numpy.add(_c9, k_t, out=_K[6:7])
    _K[7] = _c7
    numpy.negative(_c14, out=_K[8:9])
    numpy.negative(mr_k0, out=_K[10:11])
    _K[11] = mr_k0
    _K[12] = mr_k0
    numpy.negative(mr_alpha_a, out=_K[13:14])
    _K[15] = _c18
    _K[16] = _c19
    _K[17] = _c19
    numpy.multiply(_c13, mr_A, out=_K[18:19])
    _K[24] = mr_eta
    _K = numpy.moveaxis(_K.reshape((5, 5) + shape), (0, 1), (-2, -1))
    return _M, _C, _K


def impedance_input_matrices(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Input matrices [B0; Hu] and [B1; Hd] of the coordinates and internal states [q; w].

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 5, 1)
    B1 : numpy.ndarray, shape (..., 5, 1)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _B0 = numpy.zeros((5,) + shape)
    _B0[1] = k_t
    _B0 = numpy.moveaxis(_B0.reshape((5, 1) + shape), (0, 1), (-2, -1))
    _B1 = numpy.zeros((5,) + shape)
    _B1[1] = c_t
    _B1 = numpy.moveaxis(_B1.reshape((5, 1) + shape), (0, 1), (-2, -1))
    return _B0, _B1


def output_maps(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Output maps of y = Cq x + Cv x' + Ca x'' + Du u + Dd u' over x = [q; w] (used for the transfer functions).

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Cq : numpy.ndarray, shape (..., 8, 5)
    Cv : numpy.ndarray, shape (..., 8, 5)
    Ca : numpy.ndarray, shape (..., 8, 5)
    Du : numpy.ndarray, shape (..., 8, 1)
    Dd : numpy.ndarray, shape (..., 8, 1)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_s = numpy.asarray(k_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    V_max = numpy.asarray(V_max, dtype=float)
    mr_c0a = numpy.asarray(mr_c0a, dtype=float)
    mr_c0b = numpy.asarray(mr_c0b, dtype=float)
    mr_k0 = numpy.asarray(mr_k0, dtype=float)
    mr_c1a = numpy.asarray(mr_c1a, dtype=float)
    mr_c1b = numpy.asarray(mr_c1b, dtype=float)
    mr_k1 = numpy.asarray(mr_k1, dtype=float)
    mr_x0 = numpy.asarray(mr_x0, dtype=float)
    mr_alpha_a = numpy.asarray(mr_alpha_a, dtype=float)
    mr_alpha_b = numpy.asarray(mr_alpha_b, dtype=float)
    mr_gamma = numpy.asarray(mr_gamma, dtype=float)
    mr_beta = numpy.asarray(mr_beta, dtype=float)
    mr_A = numpy.asarray(mr_A, dtype=float)
    mr_eta = numpy.asarray(mr_eta, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(m_u), numpy.shape(k_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(V_max), numpy.shape(mr_c0a), numpy.shape(mr_c0b), numpy.shape(mr_k0), numpy.shape(mr_c1a), numpy.shape(mr_c1b), numpy.shape(mr_k1), numpy.shape(mr_x0), numpy.shape(mr_alpha_a), numpy.shape(mr_alpha_b), numpy.shape(mr_gamma), numpy.shape(mr_beta), numpy.shape(mr_A), numpy.shape(mr_eta))
    _c0 = mr_c0a + mr_c1a
    _c1 = _c0**(-1.0)
    _c2 = mr_c0a*mr_c1a
    _c3 = _c1*_c2
    _c6 = mr_c1a*mr_k0
    _c7 = _c1*_c6
    _c8 = _c7 + mr_k1
    _c13 = _c1*mr_alpha_a
    _Cq = numpy.zeros((40,) + shape)
    _Cq[0] = 1
    _Cq[6] = 1
    _Cq[10] = 1
    _Cq[11] = -1
    _Cq[16] = 1
    _Cq[25] = _c8
    numpy.negative(_c8, out=_Cq[26:27])
    numpy.negative(_c7, out=_Cq[27:28])
    numpy.multiply(_c13, mr_c1a, out=_Cq[28:29])
    _Cq = numpy.moveaxis(_Cq.reshape((8, 5) + shape), (0, 1), (-2, -1))
    _Cv = numpy.zeros((40,) + shape)
    _Cv[25] = _c3
    numpy.negative(_c3, out=_Cv[26:27])
    _Cv = numpy.moveaxis(_Cv.reshape((8, 5) + shape), (0, 1), (-2, -1))
    _Ca = numpy.zeros((40,) + shape)
    _Ca[20] = 1
    _Ca = numpy.moveaxis(_Ca.reshape((8, 5) + shape), (0, 1), (-2, -1))
    _Du = numpy.zeros((8,) + shape)
    _Du[3] = -1
    _Du = numpy.moveaxis(_Du.reshape((8, 1) + shape), (0, 1), (-2, -1))
    _Dd = numpy.zeros((8,) + shape)
    _Dd = numpy.moveaxis(_Dd.reshape((8, 1) + shape), (0, 1), (-2, -1))
    return _Cq, _Cv, _Ca, _Du, _Dd



def static_residual(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'quarter_car_semiactive' has its static equilibrium in closed form, so it has no static_residual; call static_equilibrium() for the operating point.")


def static_jacobian(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'quarter_car_semiactive' has its static equilibrium in closed form, so it has no static_jacobian; call static_equilibrium() for the operating point.")


def rhs_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m_s = params[_i, 0]
        m_u = params[_i, 1]
        k_s = params[_i, 2]
        k_t = params[_i, 3]
        c_t = params[_i, 4]
        V_max = params[_i, 5]
        mr_c0a = params[_i, 6]
        mr_c0b = params[_i, 7]
        mr_k0 = params[_i, 8]
        mr_c1a = params[_i, 9]
        mr_c1b = params[_i, 10]
        mr_k1 = params[_i, 11]
        mr_alpha_a = params[_i, 13]
        mr_alpha_b = params[_i, 14]
        mr_gamma = params[_i, 15]
        mr_beta = params[_i, 16]
        mr_A = params[_i, 17]
        mr_eta = params[_i, 18]
        z_s = state[_i, 0]
        z_u = state[_i, 1]
        z_s__dot = state[_i, 2]
        z_u__dot = state[_i, 3]
        mr_y = state[_i, 4]
        mr_z = state[_i, 5]
        mr_u = state[_i, 6]
        z_r = inputs[_i, 0]
        z_r__dot = input_rates[_i, 0]
        _c0 = mr_c0a + mr_c1a
        _c2 = mr_c0a*mr_c1a
        _c6 = mr_c1a*mr_k0
        _c56 = 1/m_u
        _c68 = 1/m_s
        _c69 = mr_c0b*mr_u
        _c70 = mr_c1b*mr_u
        _c71 = _c0 + _c69 + _c70
        _c72 = 1/_c71
        _c73 = mr_alpha_a*mr_z
        _c74 = _c72*_c73
        _c75 = _c2*_c72
        _c76 = _c6*_c72
        _c77 = mr_alpha_b*mr_u
        _c78 = _c77*mr_z
        _c79 = _c72*_c78
        _c80 = mr_c0a*z_s__dot
        _c81 = _c72*_c80
        _c82 = _c69*z_s__dot
        _c83 = _c72*_c82
        _c84 = mr_k0*z_s
        _c85 = _c72*_c84
        _c86 = mr_c0a*z_u__dot
        _c87 = _c72*_c86
        _c88 = _c69*z_u__dot
        _c89 = _c72*_c88
        _c90 = mr_k0*mr_y
        _c91 = _c72*_c90
        _c92 = mr_k0*z_u
        _c93 = _c72*_c92
        _c94 = mr_alpha_b*mr_z
        _c95 = _c72*_c94
        _c96 = mr_u**2
        _c97 = _c96*mr_c1b
        _c98 = mr_c0b*z_s__dot
        _c99 = _c72*_c98
        _c100 = mr_c0b*z_u__dot
        _c101 = _c100*_c72
        _c102 = -_c101*_c97 + _c70*_c74 + _c70*_c81 + _c70*_c85 - _c70*_c87 - _c70*_c91 - _c70*_c93 + _c74*mr_c1a + _c75*z_s__dot - _c75*z_u__dot - _c76*mr_y + _c76*z_s - _c76*z_u + _c79*mr_c1a + _c83*mr_c1a - _c89*mr_c1a + _c95*_c97 + _c97*_c99 + k_s*z_s - k_s*z_u + mr_k1*z_s - mr_k1*z_u
        _c103 = -_c102*_c68
        _c104 = _c73 + _c78 + _c80 + _c82 + _c84 - _c86 - _c88 - _c90 - _c92
        _c105 = mr_z**2
        _c106 = _c105*mr_beta
        _c107 = mr_A*z_s__dot
        _c108 = _c69*_c72
        _c109 = mr_z**3
        _c110 = abs(mr_z)
        _c111 = _c74 + _c79 + _c81 + _c83 + _c85 - _c87 - _c89 - _c91 - _c93 - z_s__dot + z_u__dot
        _c112 = mr_gamma*abs(_c111)
        _c113 = _c110*_c112
        out[_i, 0] = z_s__dot
        out[_i, 1] = z_u__dot
        out[_i, 2] = _c103
        out[_i, 3] = _c56*(_c102 + c_t*z_r__dot - c_t*z_u__dot + k_t*z_r - k_t*z_u)
        out[_i, 4] = _c104*_c72
        out[_i, 5] = _c105*_c72*mr_beta*mr_c0a*z_s__dot + _c105*_c72*mr_beta*mr_c0b*mr_u*z_s__dot + _c105*_c72*mr_beta*mr_k0*z_s + _c105*mr_beta*z_u__dot - _c106*_c87 - _c106*_c89 - _c106*_c91 - _c106*_c93 - _c106*z_s__dot - _c107*_c108 + _c109*_c72*mr_alpha_a*mr_beta + _c109*_c72*mr_alpha_b*mr_beta*mr_u - _c113*mr_z + _c72*mr_A*mr_c0a*z_u__dot + _c72*mr_A*mr_c0b*mr_u*z_u__dot + _c72*mr_A*mr_k0*mr_y + _c72*mr_A*mr_k0*z_u - _c74*mr_A - _c79*mr_A - _c81*mr_A - _c85*mr_A + mr_A*z_s__dot - mr_A*z_u__dot
        out[_i, 6] = V_max*mr_eta*((1) if (z_s__dot**2 - z_s__dot*z_u__dot > 0) else (0)) - mr_eta*mr_u


def rhs_jacobian_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs_jacobian of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m_s = params[_i, 0]
        m_u = params[_i, 1]
        k_s = params[_i, 2]
        k_t = params[_i, 3]
        c_t = params[_i, 4]
        mr_c0a = params[_i, 6]
        mr_c0b = params[_i, 7]
        mr_k0 = params[_i, 8]
        mr_c1a = params[_i, 9]
        mr_c1b = params[_i, 10]
        mr_k1 = params[_i, 11]
        mr_alpha_a = params[_i, 13]
        mr_alpha_b = params[_i, 14]
        mr_gamma = params[_i, 15]
        mr_beta = params[_i, 16]
        mr_A = params[_i, 17]
        mr_eta = params[_i, 18]
        z_s = state[_i, 0]
        z_u = state[_i, 1]
        z_s__dot = state[_i, 2]
        z_u__dot = state[_i, 3]
        mr_y = state[_i, 4]
        mr_z = state[_i, 5]
        mr_u = state[_i, 6]
        _c0 = mr_c0a + mr_c1a
        _c2 = mr_c0a*mr_c1a
        _c6 = mr_c1a*mr_k0
        _c21 = -mr_A
        _c27 = -mr_eta
        _c56 = 1/m_u
        _c68 = 1/m_s
        _c69 = mr_c0b*mr_u
        _c70 = mr_c1b*mr_u
        _c71 = _c0 + _c69 + _c70
        _c72 = 1/_c71
        _c73 = mr_alpha_a*mr_z
        _c74 = _c72*_c73
        _c75 = _c2*_c72
        _c76 = _c6*_c72
        _c77 = mr_alpha_b*mr_u
        _c78 = _c77*mr_z
        _c79 = _c72*_c78
        _c80 = mr_c0a*z_s__dot
        _c81 = _c72*_c80
        _c82 = _c69*z_s__dot
        _c83 = _c72*_c82
        _c84 = mr_k0*z_s
        _c85 = _c72*_c84
        _c86 = mr_c0a*z_u__dot
        _c87 = _c72*_c86
        _c88 = _c69*z_u__dot
        _c89 = _c72*_c88
        _c90 = mr_k0*mr_y
        _c91 = _c72*_c90
        _c92 = mr_k0*z_u
        _c93 = _c72*_c92
        _c94 = mr_alpha_b*mr_z
        _c95 = _c72*_c94
        _c96 = mr_u**2
        _c97 = _c96*mr_c1b
        _c98 = mr_c0b*z_s__dot
        _c99 = _c72*_c98
        _c100 = mr_c0b*z_u__dot
        _c101 = _c100*_c72
        _c104 = _c73 + _c78 + _c80 + _c82 + _c84 - _c86 - _c88 - _c90 - _c92
        _c105 = mr_z**2
        _c106 = _c105*mr_beta
        _c107 = mr_A*z_s__dot
        _c108 = _c69*_c72
        _c109 = mr_z**3
        _c110 = abs(mr_z)
        _c111 = _c74 + _c79 + _c81 + _c83 + _c85 - _c87 - _c89 - _c91 - _c93 - z_s__dot + z_u__dot
        _c112 = mr_gamma*abs(_c111)
        _c113 = _c110*_c112
        _c114 = _c72*mr_k0
        _c115 = _c114*_c70 + _c76
        _c116 = _c115 + k_s + mr_k1
        _c117 = _c72*mr_c0a
        _c118 = _c72*mr_c0b
        _c119 = _c108*mr_c1a + _c117*_c70 + _c118*_c97 + _c75
        _c120 = _c72*mr_alpha_a
        _c121 = _c72*_c77
        _c122 = _c120*_c70 + _c120*mr_c1a + _c121*mr_c1a + _c72*_c97*mr_alpha_b
        _c123 = _c71**(-2)
        _c124 = -mr_c0b - mr_c1b
        _c125 = _c123*_c124
        _c126 = _c125*_c73
        _c127 = _c125*_c78
        _c128 = _c125*_c80
        _c129 = _c125*_c82
        _c130 = _c125*_c84
        _c131 = _c125*_c97
        _c132 = -_c123*_c124*_c96*mr_c0b*mr_c1b*z_u__dot - _c123*_c124*mr_c0a*mr_c1a*z_u__dot - _c123*_c124*mr_c0a*mr_c1b*mr_u*z_u__dot - _c123*_c124*mr_c0b*mr_c1a*mr_u*z_u__dot - _c123*_c124*mr_c1a*mr_k0*mr_y - _c123*_c124*mr_c1a*mr_k0*z_u - _c123*_c124*mr_c1b*mr_k0*mr_u*mr_y - _c123*_c124*mr_c1b*mr_k0*mr_u*z_u + _c125*_c2*z_s__dot + _c125*_c6*z_s + _c126*_c70 + _c126*mr_c1a + _c127*mr_c1a + _c128*_c70 + _c129*mr_c1a + _c130*_c70 + _c131*_c94 + _c131*_c98 + 2*_c70*_c95 - _c72*mr_c0a*mr_c1b*z_u__dot - _c72*mr_c0b*mr_c1a*z_u__dot - 2*_c72*mr_c0b*mr_c1b*mr_u*z_u__dot - _c72*mr_c1b*mr_k0*mr_y - _c72*mr_c1b*mr_k0*z_u + _c74*mr_c1b + _c81*mr_c1b + 2*_c83*mr_c1b + _c85*mr_c1b + _c95*mr_c1a + _c99*mr_c1a
        _c133 = -_c114
        _c134 = _c69 + mr_c0a
        _c135 = _c77 + mr_alpha_a
        _c136 = _c110*mr_gamma*mr_z*(0.0 if _c111 == 0 else math.copysign(1, _c111))
        _c137 = -_c105*_c72*mr_beta*mr_k0 + _c114*_c136 + _c114*mr_A
        _c138 = _c117*mr_A
        _c139 = _c108*mr_A
        _c140 = _c106*_c117
        _c141 = _c106*_c108
        _c142 = _c108 + _c117 - 1
        _c143 = 2*mr_beta*mr_z
        _c144 = _c125*_c86
        _c145 = _c125*_c90
        _c146 = _c125*_c92
        _c147 = _c125*_c88
        out[_i, 0, 2] = 1
        out[_i, 1, 3] = 1
        out[_i, 2, 0] = -_c116*_c68
        out[_i, 2, 1] = _c116*_c68
        out[_i, 2, 2] = -_c119*_c68
        out[_i, 2, 3] = _c119*_c68
        out[_i, 2, 4] = _c115*_c68
        out[_i, 2, 5] = -_c122*_c68
        out[_i, 2, 6] = -_c132*_c68
        out[_i, 3, 0] = _c116*_c56
        out[_i, 3, 1] = _c56*(-_c116 - k_t)
        out[_i, 3, 2] = _c119*_c56
        out[_i, 3, 3] = _c56*(-_c119 - c_t)
        out[_i, 3, 4] = -_c115*_c56
        out[_i, 3, 5] = _c122*_c56
        out[_i, 3, 6] = _c132*_c56
        out[_i, 4, 0] = _c114
        out[_i, 4, 1] = _c133
        out[_i, 4, 2] = _c134*_c72
        out[_i, 4, 3] = -_c134*_c72
        out[_i, 4, 4] = _c133
        out[_i, 4, 5] = _c135*_c72
        out[_i, 4, 6] = _c104*_c125 + _c72*(-_c100 + _c94 + _c98)
        out[_i, 5, 0] = -_c137
        out[_i, 5, 1] = _c137
        out[_i, 5, 2] = -_c106 - _c136*_c142 - _c138 - _c139 + _c140 + _c141 - _c21
        out[_i, 5, 3] = _c106 + _c136*_c142 + _c138 + _c139 - _c140 - _c141 - mr_A
        out[_i, 5, 4] = _c137
        out[_i, 5, 5] = 3*_c105*_c72*mr_alpha_a*mr_beta + 3*_c105*_c72*mr_alpha_b*mr_beta*mr_u - _c112*mr_z*(0.0 if mr_z == 0 else math.copysign(1, mr_z)) - _c113 - _c120*mr_A - _c121*mr_A - _c136*(_c120 + _c121) - _c143*_c87 - _c143*_c89 - _c143*_c91 - _c143*_c93 - _c143*z_s__dot + 2*_c72*mr_beta*mr_c0a*mr_z*z_s__dot + 2*_c72*mr_beta*mr_c0b*mr_u*mr_z*z_s__dot + 2*_c72*mr_beta*mr_k0*mr_z*z_s + 2*mr_beta*mr_z*z_u__dot
        out[_i, 5, 6] = -_c101*_c106 + _c105*_c123*_c124*mr_beta*mr_c0a*z_s__dot + _c105*_c123*_c124*mr_beta*mr_c0b*mr_u*z_s__dot + _c105*_c123*_c124*mr_beta*mr_k0*z_s + _c105*_c72*mr_beta*mr_c0b*z_s__dot - _c106*_c144 - _c106*_c145 - _c106*_c146 - _c106*_c147 - _c107*_c118 - _c107*_c125*_c69 + _c109*_c123*_c124*mr_alpha_a*mr_beta + _c109*_c123*_c124*mr_alpha_b*mr_beta*mr_u + _c109*_c72*mr_alpha_b*mr_beta + _c123*_c124*mr_A*mr_c0a*z_u__dot + _c123*_c124*mr_A*mr_c0b*mr_u*z_u__dot + _c123*_c124*mr_A*mr_k0*mr_y + _c123*_c124*mr_A*mr_k0*z_u - _c126*mr_A - _c127*mr_A - _c128*mr_A - _c130*mr_A - _c136*(-_c101 + _c126 + _c127 + _c128 + _c129 + _c130 - _c144 - _c145 - _c146 - _c147 + _c95 + _c99) + _c72*mr_A*mr_c0b*z_u__dot - _c95*mr_A
        out[_i, 6, 6] = _c27


def outputs_kernel(state, inputs, input_rates, params, out):
    """Row by row, outputs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m_s = params[_i, 0]
        k_s = params[_i, 2]
        V_max = params[_i, 5]
        mr_c0a = params[_i, 6]
        mr_c0b = params[_i, 7]
        mr_k0 = params[_i, 8]
        mr_c1a = params[_i, 9]
        mr_c1b = params[_i, 10]
        mr_k1 = params[_i, 11]
        mr_alpha_a = params[_i, 13]
        mr_alpha_b = params[_i, 14]
        z_s = state[_i, 0]
        z_u = state[_i, 1]
        z_s__dot = state[_i, 2]
        z_u__dot = state[_i, 3]
        mr_y = state[_i, 4]
        mr_z = state[_i, 5]
        mr_u = state[_i, 6]
        z_r = inputs[_i, 0]
        _c0 = mr_c0a + mr_c1a
        _c2 = mr_c0a*mr_c1a
        _c6 = mr_c1a*mr_k0
        _c68 = 1/m_s
        _c69 = mr_c0b*mr_u
        _c70 = mr_c1b*mr_u
        _c71 = _c0 + _c69 + _c70
        _c72 = 1/_c71
        _c73 = mr_alpha_a*mr_z
        _c74 = _c72*_c73
        _c75 = _c2*_c72
        _c76 = _c6*_c72
        _c77 = mr_alpha_b*mr_u
        _c78 = _c77*mr_z
        _c79 = _c72*_c78
        _c80 = mr_c0a*z_s__dot
        _c81 = _c72*_c80
        _c82 = _c69*z_s__dot
        _c83 = _c72*_c82
        _c84 = mr_k0*z_s
        _c85 = _c72*_c84
        _c86 = mr_c0a*z_u__dot
        _c87 = _c72*_c86
        _c88 = _c69*z_u__dot
        _c89 = _c72*_c88
        _c90 = mr_k0*mr_y
        _c91 = _c72*_c90
        _c92 = mr_k0*z_u
        _c93 = _c72*_c92
        _c94 = mr_alpha_b*mr_z
        _c95 = _c72*_c94
        _c96 = mr_u**2
        _c97 = _c96*mr_c1b
        _c98 = mr_c0b*z_s__dot
        _c99 = _c72*_c98
        _c100 = mr_c0b*z_u__dot
        _c101 = _c100*_c72
        _c102 = -_c101*_c97 + _c70*_c74 + _c70*_c81 + _c70*_c85 - _c70*_c87 - _c70*_c91 - _c70*_c93 + _c74*mr_c1a + _c75*z_s__dot - _c75*z_u__dot - _c76*mr_y + _c76*z_s - _c76*z_u + _c79*mr_c1a + _c83*mr_c1a - _c89*mr_c1a + _c95*_c97 + _c97*_c99 + k_s*z_s - k_s*z_u + mr_k1*z_s - mr_k1*z_u
        _c103 = -_c102*_c68
        _c134 = _c69 + mr_c0a
        _c135 = _c77 + mr_alpha_a
        _c148 = -z_u
        _c149 = _c148 + z_s
        _c150 = z_s__dot - z_u__dot
        _c151 = _c149*mr_k1 + _c72*(_c70 + mr_c1a)*(_c134*_c150 + _c135*mr_z + mr_k0*(-mr_y + z_s - z_u))
        out[_i, 0] = z_s
        out[_i, 1] = z_u
        out[_i, 2] = _c149
        out[_i, 3] = -_c148 - z_r
        out[_i, 4] = _c103
        out[_i, 5] = _c151
        out[_i, 6] = _c150*_c151
        out[_i, 7] = V_max*((1) if (_c150*z_s__dot > 0) else (0))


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
        k_t = params[3, _i]
        c_t = params[4, _i]
        mr_c0a = params[6, _i]
        mr_k0 = params[8, _i]
        mr_c1a = params[9, _i]
        mr_k1 = params[11, _i]
        mr_alpha_a = params[13, _i]
        mr_A = params[17, _i]
        mr_eta = params[18, _i]
        _c0 = mr_c0a + mr_c1a
        _c1 = 1/_c0
        _c2 = mr_c0a*mr_c1a
        _c6 = mr_c1a*mr_k0
        _c13 = _c1*mr_alpha_a
        _c17 = _c1*mr_k0
        _c18 = _c17*mr_A
        _c19 = -_c18
        _c22 = _c1*mr_c0a
        _c25 = _c13*mr_A
        _c26 = -_c25
        _c27 = -mr_eta
        _c28 = m_s*mr_c0a
        _c29 = m_s*mr_c1a
        _c30 = 1/(_c28 + _c29)
        _c31 = _c6 + mr_c0a*mr_k1 + mr_c1a*mr_k1
        _c32 = _c31 + k_s*mr_c0a + k_s*mr_c1a
        _c33 = _c30*_c32
        _c34 = -_c33
        _c35 = -_c32
        _c36 = _c30*_c35
        _c37 = -_c36
        _c38 = _c2*_c30
        _c39 = -_c38
        _c40 = _c30*_c6
        _c41 = mr_alpha_a*mr_c1a
        _c42 = -_c30*_c41
        _c43 = 1/(m_u*mr_c0a + m_u*mr_c1a)
        _c44 = -_c35*_c43
        _c45 = -_c43*(_c32 + k_t*mr_c0a + k_t*mr_c1a)
        _c46 = _c2*_c43
        _c47 = c_t*mr_c0a
        _c48 = c_t*mr_c1a
        _c49 = -_c43*(_c2 + _c47 + _c48)
        _c50 = -_c43*_c6
        _c51 = _c41*_c43
        _c52 = -_c17
        _c53 = -_c22
        _c54 = _c1*mr_A*mr_c1a
        _c55 = -_c54
        out[_i, 0, 2] = 1
        out[_i, 1, 3] = 1
        out[_i, 2, 0] = _c34
        out[_i, 2, 1] = _c37
        out[_i, 2, 2] = _c39
        out[_i, 2, 3] = _c38
        out[_i, 2, 4] = _c40
        out[_i, 2, 5] = _c42
        out[_i, 3, 0] = _c44
        out[_i, 3, 1] = _c45
        out[_i, 3, 2] = _c46
        out[_i, 3, 3] = _c49
        out[_i, 3, 4] = _c50
        out[_i, 3, 5] = _c51
        out[_i, 4, 0] = _c17
        out[_i, 4, 1] = _c52
        out[_i, 4, 2] = _c22
        out[_i, 4, 3] = _c53
        out[_i, 4, 4] = _c52
        out[_i, 4, 5] = _c13
        out[_i, 5, 0] = _c19
        out[_i, 5, 1] = _c18
        out[_i, 5, 2] = _c54
        out[_i, 5, 3] = _c55
        out[_i, 5, 4] = _c18
        out[_i, 5, 5] = _c26
        out[_i, 6, 6] = _c27
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 0, 3] = 0.0
            out[_i, 0, 4] = 0.0
            out[_i, 0, 5] = 0.0
            out[_i, 0, 6] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 1, 2] = 0.0
            out[_i, 1, 4] = 0.0
            out[_i, 1, 5] = 0.0
            out[_i, 1, 6] = 0.0
            out[_i, 2, 6] = 0.0
            out[_i, 3, 6] = 0.0
            out[_i, 4, 6] = 0.0
            out[_i, 5, 6] = 0.0
            out[_i, 6, 0] = 0.0
            out[_i, 6, 1] = 0.0
            out[_i, 6, 2] = 0.0
            out[_i, 6, 3] = 0.0
            out[_i, 6, 4] = 0.0
            out[_i, 6, 5] = 0.0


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
        k_t = params[3, _i]
        c_t = params[4, _i]
        mr_c0a = params[6, _i]
        mr_c1a = params[9, _i]
        mr_A = params[17, _i]
        _c28 = m_s*mr_c0a
        _c29 = m_s*mr_c1a
        _c43 = 1/(m_u*mr_c0a + m_u*mr_c1a)
        _c47 = c_t*mr_c0a
        _c48 = c_t*mr_c1a
        _c56 = 1/m_u
        _c57 = _c56*c_t
        _c58 = _c47*mr_c1a
        _c59 = _c58/(_c28*m_u + _c29*m_u)
        _c60 = m_u**2
        _c61 = c_t**2
        _c62 = (-_c58 - _c61*mr_c0a - _c61*mr_c1a + k_t*m_u*mr_c0a + k_t*m_u*mr_c1a)/(_c60*mr_c0a + _c60*mr_c1a)
        _c63 = -_c43*_c47
        _c64 = -_c43*_c48*mr_A
        out[_i, 1, 0] = _c57
        out[_i, 2, 0] = _c59
        out[_i, 3, 0] = _c62
        out[_i, 4, 0] = _c63
        out[_i, 5, 0] = _c64
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 6, 0] = 0.0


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
        mr_c0a = params[6, _i]
        mr_k0 = params[8, _i]
        mr_c1a = params[9, _i]
        mr_k1 = params[11, _i]
        mr_alpha_a = params[13, _i]
        _c0 = mr_c0a + mr_c1a
        _c1 = 1/_c0
        _c2 = mr_c0a*mr_c1a
        _c3 = _c1*_c2
        _c4 = -_c3
        _c6 = mr_c1a*mr_k0
        _c7 = _c1*_c6
        _c12 = -_c7
        _c13 = _c1*mr_alpha_a
        _c14 = _c13*mr_c1a
        _c28 = m_s*mr_c0a
        _c29 = m_s*mr_c1a
        _c30 = 1/(_c28 + _c29)
        _c31 = _c6 + mr_c0a*mr_k1 + mr_c1a*mr_k1
        _c32 = _c31 + k_s*mr_c0a + k_s*mr_c1a
        _c33 = _c30*_c32
        _c35 = -_c32
        _c36 = _c30*_c35
        _c38 = _c2*_c30
        _c39 = -_c38
        _c40 = _c30*_c6
        _c41 = mr_alpha_a*mr_c1a
        _c42 = -_c30*_c41
        _c65 = _c1*_c31
        _c66 = -_c1*_c31
        out[_i, 0, 0] = 1
        out[_i, 1, 1] = 1
        out[_i, 2, 0] = 1
        out[_i, 2, 1] = -1
        out[_i, 3, 1] = 1
        out[_i, 4, 0] = _c36
        out[_i, 4, 1] = _c33
        out[_i, 4, 2] = _c39
        out[_i, 4, 3] = _c38
        out[_i, 4, 4] = _c40
        out[_i, 4, 5] = _c42
        out[_i, 5, 0] = _c65
        out[_i, 5, 1] = _c66
        out[_i, 5, 2] = _c3
        out[_i, 5, 3] = _c4
        out[_i, 5, 4] = _c12
        out[_i, 5, 5] = _c14
        if fill:
            out[_i, 0, 1] = 0.0
            out[_i, 0, 2] = 0.0
            out[_i, 0, 3] = 0.0
            out[_i, 0, 4] = 0.0
            out[_i, 0, 5] = 0.0
            out[_i, 0, 6] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 2] = 0.0
            out[_i, 1, 3] = 0.0
            out[_i, 1, 4] = 0.0
            out[_i, 1, 5] = 0.0
            out[_i, 1, 6] = 0.0
            out[_i, 2, 2] = 0.0
            out[_i, 2, 3] = 0.0
            out[_i, 2, 4] = 0.0
            out[_i, 2, 5] = 0.0
            out[_i, 2, 6] = 0.0
            out[_i, 3, 0] = 0.0
            out[_i, 3, 2] = 0.0
            out[_i, 3, 3] = 0.0
            out[_i, 3, 4] = 0.0
            out[_i, 3, 5] = 0.0
            out[_i, 3, 6] = 0.0
            out[_i, 4, 6] = 0.0
            out[_i, 5, 6] = 0.0
            out[_i, 6, 0] = 0.0
            out[_i, 6, 1] = 0.0
            out[_i, 6, 2] = 0.0
            out[_i, 6, 3] = 0.0
            out[_i, 6, 4] = 0.0
            out[_i, 6, 5] = 0.0
            out[_i, 6, 6] = 0.0
            out[_i, 7, 0] = 0.0
            out[_i, 7, 1] = 0.0
            out[_i, 7, 2] = 0.0
            out[_i, 7, 3] = 0.0
            out[_i, 7, 4] = 0.0
            out[_i, 7, 5] = 0.0
            out[_i, 7, 6] = 0.0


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
        c_t = params[4, _i]
        mr_c0a = params[6, _i]
        mr_c1a = params[9, _i]
        _c28 = m_s*mr_c0a
        _c29 = m_s*mr_c1a
        _c43 = 1/(m_u*mr_c0a + m_u*mr_c1a)
        _c47 = c_t*mr_c0a
        _c58 = _c47*mr_c1a
        _c59 = _c58/(_c28*m_u + _c29*m_u)
        _c67 = -_c43*_c58
        out[_i, 3, 0] = -1
        out[_i, 4, 0] = _c59
        out[_i, 5, 0] = _c67
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 2, 0] = 0.0
            out[_i, 6, 0] = 0.0
            out[_i, 7, 0] = 0.0


def _polymul(a, b):
    # Product of polynomials stored highest power first along the last axis.
    out = numpy.zeros(a.shape[:-1] + (a.shape[-1] + b.shape[-1] - 1,))
    for i in range(b.shape[-1]):
        out[..., i:i + a.shape[-1]] += a * b[..., i:i + 1]
    return out


def _polyadd(a, b):
    if a.shape[-1] < b.shape[-1]:
        a, b = b, a
    out = a.copy()
    out[..., a.shape[-1] - b.shape[-1]:] += b
    return out


def _determinant(rows, shape):
    # Laplace expansion memoized on used columns (symveh.transfer.minor_expansion).
    n = len(rows)
    layer = {0: None}
    for r in range(n):
        nxt = {}
        for mask, value in layer.items():
            for c in range(n):
                entry = rows[r][c]
                if mask >> c & 1 or entry is None:
                    continue
                term = entry if value is None else _polymul(value, entry)
                if bin(mask >> (c + 1)).count("1") % 2:
                    term = -term
                key = mask | 1 << c
                nxt[key] = _polyadd(nxt[key], term) if key in nxt else term
        layer = nxt
    return layer.get((1 << n) - 1, numpy.zeros(shape + (1,)))


def _fit(poly, mask):
    width = len(mask)
    out = numpy.zeros(poly.shape[:-1] + (width,))
    keep = min(width, poly.shape[-1])
    out[..., width - keep:] = poly[..., poly.shape[-1] - keep:]
    return out * numpy.asarray(mask, dtype=float)


def _impedance_rows(M, C, K):
    Z = numpy.stack([M, C, K], axis=-1)
    return [[Z[..., i, j, :] if _Z_PATTERN[i][j] else None for j in range(len(_Z_PATTERN))]
            for i in range(len(_Z_PATTERN))]


def _bordered_rows(Zrows, B0, B1, maps, k, j):
    Cq, Cv, Ca, Du, Dd = maps
    n = len(Zrows)
    r = numpy.stack([B1[..., :, j], B0[..., :, j]], axis=-1)
    c = -numpy.stack([Ca[..., k, :], Cv[..., k, :], Cq[..., k, :]], axis=-1)
    d = numpy.stack([Dd[..., k, j], Du[..., k, j]], axis=-1)
    rows = [list(Zrows[i]) + [r[..., i, :] if _R_PATTERN[i][j] else None] for i in range(n)]
    rows.append([c[..., i, :] if _C_PATTERN[k][i] else None for i in range(n)] + [d if _D_PATTERN[k][j] else None])
    return rows


def _tf_den(params):
    M, C, K = impedance_matrices(**params)
    return _fit(_determinant(_impedance_rows(M, C, K), M.shape[:-2]), _DEN_MASK)


def _tf_pair(output, input, params):
    k, j = OUTPUTS.index(output), INPUTS.index(input)
    M, C, K = impedance_matrices(**params)
    Zrows = _impedance_rows(M, C, K)
    rows = _bordered_rows(Zrows, *impedance_input_matrices(**params), output_maps(**params), k, j)
    shape = M.shape[:-2]
    return _fit(_determinant(rows, shape), _NUM_MASK[k][j]), _fit(_determinant(Zrows, shape), _DEN_MASK)


def _tf_num(params):
    M, C, K = impedance_matrices(**params)
    Zrows = _impedance_rows(M, C, K)
    B0, B1, maps = *impedance_input_matrices(**params), output_maps(**params)
    shape = M.shape[:-2]
    out = numpy.zeros(shape + (len(OUTPUTS), len(INPUTS), len(_DEN_MASK)))
    for k in range(len(OUTPUTS)):
        for j in range(len(INPUTS)):
            out[..., k, j, :] = _fit(_determinant(_bordered_rows(Zrows, B0, B1, maps, k, j), shape), _NUM_MASK[k][j])
    return out


def tf_den(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Denominator det(M s^2 + C s + K), highest power of s first (numeric minor expansion).

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    den : numpy.ndarray, shape (..., denominator degree + 1)
    """
    params = dict(m_s=m_s, m_u=m_u, k_s=k_s, k_t=k_t, c_t=c_t, V_max=V_max, mr_c0a=mr_c0a, mr_c0b=mr_c0b, mr_k0=mr_k0, mr_c1a=mr_c1a, mr_c1b=mr_c1b, mr_k1=mr_k1, mr_x0=mr_x0, mr_alpha_a=mr_alpha_a, mr_alpha_b=mr_alpha_b, mr_gamma=mr_gamma, mr_beta=mr_beta, mr_A=mr_A, mr_eta=mr_eta)
    return _tf_den(params)


def tf_num(*, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Numerators of every output/input pair, highest power first, zero-padded to the denominator's length.

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    num : numpy.ndarray, shape (..., outputs, inputs, denominator degree + 1)
    """
    params = dict(m_s=m_s, m_u=m_u, k_s=k_s, k_t=k_t, c_t=c_t, V_max=V_max, mr_c0a=mr_c0a, mr_c0b=mr_c0b, mr_k0=mr_k0, mr_c1a=mr_c1a, mr_c1b=mr_c1b, mr_k1=mr_k1, mr_x0=mr_x0, mr_alpha_a=mr_alpha_a, mr_alpha_b=mr_alpha_b, mr_gamma=mr_gamma, mr_beta=mr_beta, mr_A=mr_A, mr_eta=mr_eta)
    return _tf_num(params)


def tf_pair(output, input, *, m_s=227.0, m_u=22.7, k_s=81000.0, k_t=350000.0, c_t=0.0, V_max=2.25, mr_c0a=2100.0, mr_c0b=350.0, mr_k0=4690.0, mr_c1a=28300.0, mr_c1b=295.0, mr_k1=500.0, mr_x0=0.143, mr_alpha_a=14000.0, mr_alpha_b=69500.0, mr_gamma=3630000.0, mr_beta=3630000.0, mr_A=301.0, mr_eta=190.0, equilibrium=None):
    """Numerator and denominator of one output/input pair (names as in OUTPUTS, INPUTS).

    Parameters
    ----------
    m_s : float or array_like, default 227.0
        sprung mass (a quarter of the body) [kg]
    m_u : float or array_like, default 22.7
        unsprung mass (wheel, tyre, brake, part of the suspension) [kg]
    k_s : float or array_like, default 81000.0
        suspension spring rate [N/m]
    k_t : float or array_like, default 350000.0
        tyre vertical stiffness [N/m]
    c_t : float or array_like, default 0.0
        tyre damping coefficient [N*s/m]
    V_max : float or array_like, default 2.25
        command voltage when the skyhook force is feasible (the paper's maximum) [V]
    mr_c0a : float or array_like, default 2100.0
        MR damper mr: viscous damping of the Bouc-Wen branch at 0 V (c0a) [N*s/m]
    mr_c0b : float or array_like, default 350.0
        MR damper mr: its increase per volt (c0b) [N*s/(m*V)]
    mr_k0 : float or array_like, default 4690.0
        MR damper mr: stiffness of the Bouc-Wen branch (k0) [N/m]
    mr_c1a : float or array_like, default 28300.0
        MR damper mr: series dashpot for the roll-off at low velocity, at 0 V (c1a) [N*s/m]
    mr_c1b : float or array_like, default 295.0
        MR damper mr: its increase per volt (c1b) [N*s/(m*V)]
    mr_k1 : float or array_like, default 500.0
        MR damper mr: accumulator stiffness (k1) [N/m]
    mr_x0 : float or array_like, default 0.143
        MR damper mr: initial displacement of the accumulator spring (x0) [m]
    mr_alpha_a : float or array_like, default 14000.0
        MR damper mr: Bouc-Wen force scale at 0 V (alpha_a) [N/m]
    mr_alpha_b : float or array_like, default 69500.0
        MR damper mr: its increase per volt (alpha_b) [N/(m*V)]
    mr_gamma : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter gamma [1/m**2]
    mr_beta : float or array_like, default 3630000.0
        MR damper mr: Bouc-Wen shape parameter beta [1/m**2]
    mr_A : float or array_like, default 301.0
        MR damper mr: Bouc-Wen scale A [dimensionless]
    mr_eta : float or array_like, default 190.0
        MR damper mr: rate of the first-order lag of the current driver (eta) [1/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    (num, den) : tuple of numpy.ndarray
    """
    params = dict(m_s=m_s, m_u=m_u, k_s=k_s, k_t=k_t, c_t=c_t, V_max=V_max, mr_c0a=mr_c0a, mr_c0b=mr_c0b, mr_k0=mr_k0, mr_c1a=mr_c1a, mr_c1b=mr_c1b, mr_k1=mr_k1, mr_x0=mr_x0, mr_alpha_a=mr_alpha_a, mr_alpha_b=mr_alpha_b, mr_gamma=mr_gamma, mr_beta=mr_beta, mr_A=mr_A, mr_eta=mr_eta)
    return _tf_pair(output, input, params)
