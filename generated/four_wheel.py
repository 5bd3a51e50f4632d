# symveh-generated: written by `symveh generate` from four_wheel.py; do not edit by hand.
# model-sha256: 0ebc8485ae47802aab995e2b0cd2de3155731688f25f9c43165cf0caf61d96e1
# sympy-version: 1.14.0
# symveh-version: 0.1.0
# body-sha256: 7cc3454ffcc84d4645066469a481ed71ebf414082b3613ef0565a3c90d6eb44b
"""Generated numeric code for the model 'four_wheel': Four-wheel handling model: sideslip, yaw and roll on Fiala tyres with load transfer.

Plain numpy, vectorized over parameter arrays: every argument broadcasts,
and every matrix comes back with its axes last, shape (..., rows, cols).
"""

import math

import numpy

MODEL = 'four_wheel'
PARAMETERS = ('m', 'I_z', 'I_x', 'a', 'b', 'track_f', 'track_r', 'h_rf', 'h_rr', 'h_roll', 'K_phi', 'roll_share_f', 'c_phi', 'eps_f', 'eps_r', 'a_x', 'q_aero', 'CALPHA_f', 'CALPHA_r', 'UMAX_f', 'UMIN_f', 'UMAX_r', 'UMIN_r', 'V')
UNITS = {'m': 'kg', 'I_z': 'kg*m**2', 'I_x': 'kg*m**2', 'a': 'm', 'b': 'm', 'track_f': 'm', 'track_r': 'm', 'h_rf': 'm', 'h_rr': 'm', 'h_roll': 'm', 'K_phi': 'N*m/rad', 'roll_share_f': '1', 'c_phi': 'N*m*s/rad', 'eps_f': '1', 'eps_r': '1', 'a_x': 'm/s**2', 'q_aero': 'N*s**2/m**2', 'CALPHA_f': 'N/rad', 'CALPHA_r': 'N/rad', 'UMAX_f': '1', 'UMIN_f': '1', 'UMAX_r': '1', 'UMIN_r': '1', 'V': 'm/s'}
DEFAULTS = {'m': 1528.68, 'I_z': 6022.36, 'I_x': 600.0, 'a': 1.482, 'b': 1.078, 'track_f': 1.52, 'track_r': 1.52, 'h_rf': 0.05, 'h_rr': 0.1, 'h_roll': 0.4711, 'K_phi': 90000.0, 'roll_share_f': 0.6, 'c_phi': 6000.0, 'eps_f': 0.0, 'eps_r': 0.0, 'a_x': 0.0, 'q_aero': 0.0, 'CALPHA_f': 45836.62361046586, 'CALPHA_r': 45836.62361046586, 'UMAX_f': 1.0, 'UMIN_f': 0.9, 'UMAX_r': 1.0, 'UMIN_r': 0.9, 'V': 20.0}
COORDINATES = ('y', 'psi', 'phi')
INPUTS = ('delta', 'F_y', 'M_z')
OUTPUTS = ('beta', 'r', 'phi_out', 'a_y', 'alpha_f', 'alpha_r', 'F_yf', 'F_yr', 'Fz_fl', 'Fz_fr', 'Fz_rl', 'Fz_rr')
INTERNAL_STATES = ()
STATES = ('y', 'psi', 'phi', 'y_dot', 'psi_dot', 'phi_dot')
NONLINEAR_STATES = ('y', 'psi', 'phi', 'y_dot', 'psi_dot', 'phi_dot')
FORMS = 'agree'
FORMS_DETAIL = 'Newton and Lagrange forms agree for every coordinate.'
NUM_DEGREE = ((5, 5, 4), (5, 4, 5), (3, 2, 3), (6, 6, 5), (6, 5, 5), (5, 5, 5), (6, 5, 5), (5, 5, 5), (5, 4, 5), (5, 4, 5), (5, 4, 5), (5, 4, 5))
OPERATING_POINT = 'closed form'



class EquilibriumError(RuntimeError):
    """No static equilibrium the model can rest in, for some parameter set."""

def mass_matrix(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Mass matrix M of the linear model.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 3, 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _M = numpy.zeros((9,) + shape)
    _M[0] = m
    _M[4] = I_z
    _M[8] = I_x
    _M = numpy.moveaxis(_M.reshape((3, 3) + shape), (0, 1), (-2, -1))
    return _M


def damping_matrix(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Damping matrix C of the linear model.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 3, 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _c0 = V**(-1.0)
    _c1 = 2*CALPHA_f
    _c2 = _c0*_c1
    _c3 = 2*CALPHA_r
    _c4 = _c0*_c3
    _c6 = _c0*a
    _c7 = _c1*_c6
    _c8 = _c0*b
    _c9 = _c3*_c8
    _c10 = _c7 - _c9
    _c11 = a**2
    _c12 = b**2
    _c14 = h_roll*m
    _c15 = V*_c14
    _C = numpy.zeros((9,) + shape)
    numpy.add(_c2, _c4, out=_C[0:1])
    _C[1] = _c10
    _C[3] = _c10
    numpy.add(_c11*_c2, _c12*_c4, out=_C[4:5])
    numpy.negative(_c15, out=_C[7:8])
    _C[8] = c_phi
    _C = numpy.moveaxis(_C.reshape((3, 3) + shape), (0, 1), (-2, -1))
    return _C


def stiffness_matrix(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Stiffness matrix K of the linear model.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    K : numpy.ndarray, shape (..., 3, 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _c1 = 2*CALPHA_f
    _c3 = 2*CALPHA_r
    _c14 = h_roll*m
    _c17 = _c1 + _c3
    _c19 = _c1*eps_f
    _c20 = _c3*eps_r
    _c21 = _c19 + _c20
    _c23 = _c1*a
    _c24 = -2*CALPHA_r*b + _c23
    _K = numpy.zeros((9,) + shape)
    numpy.negative(_c17, out=_K[1:2])
    numpy.negative(_c21, out=_K[2:3])
    numpy.negative(_c24, out=_K[4:5])
    numpy.add(-_c19*a, 2*CALPHA_r*b*eps_r, out=_K[5:6])
    numpy.add(K_phi, -196133/20000*_c14, out=_K[8:9])
    _K = numpy.moveaxis(_K.reshape((3, 3) + shape), (0, 1), (-2, -1))
    return _K


def input_matrix(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Input matrix B0 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 3, 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _c1 = 2*CALPHA_f
    _B0 = numpy.zeros((9,) + shape)
    _B0[0] = _c1
    _B0[1] = 1
    numpy.multiply(_c1, a, out=_B0[3:4])
    _B0[5] = 1
    _B0 = numpy.moveaxis(_B0.reshape((3, 3) + shape), (0, 1), (-2, -1))
    return _B0


def input_rate_matrix(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Input-rate matrix B1 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B1 : numpy.ndarray, shape (..., 3, 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _B1 = numpy.zeros((9,) + shape)
    _B1 = numpy.moveaxis(_B1.reshape((3, 3) + shape), (0, 1), (-2, -1))
    return _B1


def state_coupling_matrix(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Coupling Kw of the internal states into the coordinates' equations.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Kw : numpy.ndarray, shape (..., 3, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _Kw = numpy.zeros((0,) + shape)
    _Kw = numpy.moveaxis(_Kw.reshape((3, 0) + shape), (0, 1), (-2, -1))
    return _Kw


def state_rate_matrix(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Rate matrix E of the internal states' first-order equations.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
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
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _E = numpy.zeros((0,) + shape)
    _E = numpy.moveaxis(_E.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _E


def state_coordinate_matrix(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Coordinate matrix Gq of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gq : numpy.ndarray, shape (..., 0, 3)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _Gq = numpy.zeros((0,) + shape)
    _Gq = numpy.moveaxis(_Gq.reshape((0, 3) + shape), (0, 1), (-2, -1))
    return _Gq


def state_velocity_matrix(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Velocity matrix Gv of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gv : numpy.ndarray, shape (..., 0, 3)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _Gv = numpy.zeros((0,) + shape)
    _Gv = numpy.moveaxis(_Gv.reshape((0, 3) + shape), (0, 1), (-2, -1))
    return _Gv


def state_self_matrix(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Matrix Gw of the internal states in their own equations.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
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
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _Gw = numpy.zeros((0,) + shape)
    _Gw = numpy.moveaxis(_Gw.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _Gw


def state_equation_input_matrix(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Input matrix Hu of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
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
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _Hu = numpy.zeros((0,) + shape)
    _Hu = numpy.moveaxis(_Hu.reshape((0, 3) + shape), (0, 1), (-2, -1))
    return _Hu


def state_equation_input_rate_matrix(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Input-rate matrix Hd of the internal states' equations.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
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
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _Hd = numpy.zeros((0,) + shape)
    _Hd = numpy.moveaxis(_Hd.reshape((0, 3) + shape), (0, 1), (-2, -1))
    return _Hd


def internal_states_at_rest(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """The internal states at the static equilibrium (the linear model's operating point).

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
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
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _w = numpy.zeros((0,) + shape)
    _w = numpy.moveaxis(_w.reshape((0,) + shape), (0,), (-1,))
    return _w


def state_matrix(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """State matrix A of x' = A x + B u.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 6, 6)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _c0 = V**(-1.0)
    _c1 = 2*CALPHA_f
    _c3 = 2*CALPHA_r
    _c11 = a**2
    _c12 = b**2
    _c14 = h_roll*m
    _c15 = V*_c14
    _c17 = _c1 + _c3
    _c18 = -_c17
    _c19 = _c1*eps_f
    _c20 = _c3*eps_r
    _c21 = _c19 + _c20
    _c22 = -_c21
    _c23 = _c1*a
    _c24 = -2*CALPHA_r*b + _c23
    _c25 = -_c24
    _c26 = 2*CALPHA_r*b*eps_r - _c19*a
    _c28 = m**(-1.0)
    _c29 = _c18*_c28
    _c32 = _c17*_c28
    _c34 = _c0*_c24
    _c36 = I_z**(-1.0)
    _c40 = _c1*_c11
    _c41 = _c12*_c3
    _c43 = I_x**(-1.0)
    _c44 = 20000*K_phi
    _c45 = 196133*_c14
    _A = numpy.zeros((36,) + shape)
    _A[3] = 1
    _A[10] = 1
    _A[17] = 1
    numpy.negative(_c29, out=_A[19:20])
    numpy.multiply(-_c22, _c28, out=_A[20:21])
    numpy.multiply(-_c0, _c32, out=_A[21:22])
    numpy.multiply(-_c28, _c34, out=_A[22:23])
    numpy.multiply(-_c25, _c36, out=_A[25:26])
    numpy.multiply(-_c26, _c36, out=_A[26:27])
    numpy.multiply(-_c34, _c36, out=_A[27:28])
    numpy.multiply(-_c0*_c36, _c40 + _c41, out=_A[28:29])
    numpy.multiply(-1/20000*_c43, _c44 - _c45, out=_A[32:33])
    numpy.multiply(_c15, _c43, out=_A[34:35])
    numpy.multiply(-_c43, c_phi, out=_A[35:36])
    _A = numpy.moveaxis(_A.reshape((6, 6) + shape), (0, 1), (-2, -1))
    return _A


def state_input_matrix(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Input matrix B of x' = A x + B u.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B : numpy.ndarray, shape (..., 6, 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _c1 = 2*CALPHA_f
    _c23 = _c1*a
    _c28 = m**(-1.0)
    _c36 = I_z**(-1.0)
    _B = numpy.zeros((18,) + shape)
    numpy.multiply(_c1, _c28, out=_B[9:10])
    _B[10] = _c28
    numpy.multiply(_c23, _c36, out=_B[12:13])
    _B[14] = _c36
    _B = numpy.moveaxis(_B.reshape((6, 3) + shape), (0, 1), (-2, -1))
    return _B


def output_matrix(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Output matrix C of y = C x + D u.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 12, 6)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _c0 = V**(-1.0)
    _c1 = 2*CALPHA_f
    _c2 = _c0*_c1
    _c3 = 2*CALPHA_r
    _c4 = _c0*_c3
    _c6 = _c0*a
    _c7 = _c1*_c6
    _c8 = _c0*b
    _c17 = _c1 + _c3
    _c18 = -_c17
    _c19 = _c1*eps_f
    _c20 = _c3*eps_r
    _c21 = _c19 + _c20
    _c23 = _c1*a
    _c24 = -2*CALPHA_r*b + _c23
    _c25 = -_c24
    _c28 = m**(-1.0)
    _c29 = _c18*_c28
    _c60 = track_f**(-1.0)
    _c61 = K_phi*roll_share_f
    _c62 = _c60*_c61
    _c64 = a*track_f
    _c65 = b*track_f
    _c66 = (_c64 + _c65)**(-1.0)
    _c67 = h_rf*m
    _c68 = V*b
    _c69 = _c67*_c68
    _c70 = _c66*_c69
    _c72 = track_r**(-1.0)
    _c73 = -K_phi + _c61
    _c75 = a*m
    _c76 = _c75*h_rr
    _c77 = a*track_r
    _c78 = b*track_r
    _c79 = (_c77 + _c78)**(-1.0)
    _c80 = V*_c79
    _c81 = _c76*_c80
    _C = numpy.zeros((72,) + shape)
    _C[1] = -1
    _C[3] = _c0
    _C[10] = 1
    _C[14] = 1
    numpy.multiply(_c17, _c28, out=_C[19:20])
    numpy.multiply(_c21, _c28, out=_C[20:21])
    numpy.multiply(_c0, _c29, out=_C[21:22])
    numpy.multiply(_c0*_c25, _c28, out=_C[22:23])
    _C[25] = -1
    numpy.negative(eps_f, out=_C[26:27])
    _C[27] = _c0
    _C[28] = _c6
    _C[31] = -1
    numpy.negative(eps_r, out=_C[32:33])
    _C[33] = _c0
    numpy.negative(_c8, out=_C[34:35])
    _C[37] = _c1
    _C[38] = _c19
    numpy.negative(_c2, out=_C[39:40])
    numpy.negative(_c7, out=_C[40:41])
    _C[43] = _c3
    _C[44] = _c20
    numpy.negative(_c4, out=_C[45:46])
    numpy.multiply(_c3, _c8, out=_C[46:47])
    numpy.negative(_c62, out=_C[50:51])
    numpy.negative(_c70, out=_C[52:53])
    _C[56] = _c62
    _C[58] = _c70
    numpy.multiply(_c72, _c73, out=_C[62:63])
    numpy.negative(_c81, out=_C[64:65])
    numpy.multiply(-_c72, _c73, out=_C[68:69])
    _C[70] = _c81
    _C = numpy.moveaxis(_C.reshape((12, 6) + shape), (0, 1), (-2, -1))
    return _C


def feedthrough_matrix(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Feedthrough matrix D of y = C x + D u.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    D : numpy.ndarray, shape (..., 12, 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _c1 = 2*CALPHA_f
    _c28 = m**(-1.0)
    _D = numpy.zeros((36,) + shape)
    numpy.multiply(_c1, _c28, out=_D[9:10])
    _D[10] = _c28
    _D[12] = -1
    _D[18] = _c1
    _D = numpy.moveaxis(_D.reshape((12, 3) + shape), (0, 1), (-2, -1))
    return _D


def state_space(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """State space A, B, C, D in one call (shared subexpressions computed once).

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 6, 6)
    B : numpy.ndarray, shape (..., 6, 3)
    C : numpy.ndarray, shape (..., 12, 6)
    D : numpy.ndarray, shape (..., 12, 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _c0 = V**(-1.0)
    _c1 = 2*CALPHA_f
    _c2 = _c0*_c1
    _c3 = 2*CALPHA_r
    _c4 = _c0*_c3
    _c6 = _c0*a
    _c7 = _c1*_c6
    _c8 = _c0*b
    _c11 = a**2
    _c12 = b**2
    _c14 = h_roll*m
    _c15 = V*_c14
    _c17 = _c1 + _c3
    _c18 = -_c17
    _c19 = _c1*eps_f
    _c20 = _c3*eps_r
    _c21 = _c19 + _c20
    _c22 = -_c21
    _c23 = _c1*a
    _c24 = -2*CALPHA_r*b + _c23
    _c25 = -_c24
    _c26 = 2*CALPHA_r*b*eps_r - _c19*a
    _c28 = m**(-1.0)
    _c29 = _c18*_c28
    _c32 = _c17*_c28
    _c34 = _c0*_c24
    _c36 = I_z**(-1.0)
    _c40 = _c1*_c11
    _c41 = _c12*_c3
    _c43 = I_x**(-1.0)
    _c44 = 20000*K_phi
    _c45 = 196133*_c14
    _c49 = _c1*_c28
    _c60 = track_f**(-1.0)
    _c61 = K_phi*roll_share_f
    _c62 = _c60*_c61
    _c64 = a*track_f
    _c65 = b*track_f
    _c66 = (_c64 + _c65)**(-1.0)
    _c67 = h_rf*m
    _c68 = V*b
    _c69 = _c67*_c68
    _c70 = _c66*_c69
    _c72 = track_r**(-1.0)
    _c73 = -K_phi + _c61
    _c75 = a*m
    _c76 = _c75*h_rr
    _c77 = a*track_r
    _c78 = b*track_r
    _c79 = (_c77 + _c78)**(-1.0)
    _c80 = V*_c79
    _c81 = _c76*_c80
    _A = numpy.zeros((36,) + shape)
    _A[3] = 1
    _A[10] = 1
    _A[17] = 1
    numpy.negative(_c29, out=_A[19:20])
    numpy.multiply(-_c22, _c28, out=_A[20:21])
    numpy.multiply(-_c0, _c32, out=_A[21:22])
    numpy.multiply(-_c28, _c34, out=_A[22:23])
    numpy.multiply(-_c25, _c36, out=_A[25:26])
    numpy.multiply(-_c26, _c36, out=_A[26:27])
    numpy.multiply(-_c34, _c36, out=_A[27:28])
    numpy.multiply(-_c0*_c36, _c40 + _c41, out=_A[28:29])
    numpy.multiply(-1/20000*_c43, _c44 - _c45, out=_A[32:33])
    numpy.multiply(_c15, _c43, out=_A[34:35])
    numpy.multiply(-_c43, c_phi, out=_A[35:36])
    _A = numpy.moveaxis(_A.reshape((6, 6) + shape), (0, 1), (-2, -1))
    _B = numpy.zeros((18,) + shape)
    _B[9] = _c49
    _B[10] = _c28
    numpy.multiply(_c23, _c36, out=_B[12:13])
    _B[14] = _c36
    _B = numpy.moveaxis(_B.reshape((6, 3) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((72,) + shape)
    _C[1] = -1
    _C[3] = _c0
    _C[10] = 1
    _C[14] = 1
    _C[19] = _c32
    numpy.multiply(_c21, _c28, out=_C[20:21])
    numpy.multiply(_c0, _c29, out=_C[21:22])
    numpy.multiply(_c0*_c25, _c28, out=_C[22:23])
    _C[25] = -1
    numpy.negative(eps_f, out=_C[26:27])
    _C[27] = _c0
    _C[28] = _c6
    _C[31] = -1
    numpy.negative(eps_r, out=_C[32:33])
    _C[33] = _c0
    numpy.negative(_c8, out=_C[34:35])
    _C[37] = _c1
    _C[38] = _c19
    numpy.negative(_c2, out=_C[39:40])
    numpy.negative(_c7, out=_C[40:41])
    _C[43] = _c3
    _C[44] = _c20
    numpy.negative(_c4, out=_C[45:46])
    numpy.multiply(_c3, _c8, out=_C[46:47])
    numpy.negative(_c62, out=_C[50:51])
    numpy.negative(_c70, out=_C[52:53])
    _C[56] = _c62
    _C[58] = _c70
    numpy.multiply(_c72, _c73, out=_C[62:63])
    numpy.negative(_c81, out=_C[64:65])
    numpy.multiply(-_c72, _c73, out=_C[68:69])
    _C[70] = _c81
    _C = numpy.moveaxis(_C.reshape((12, 6) + shape), (0, 1), (-2, -1))
    _D = numpy.zeros((36,) + shape)
    _D[9] = _c49
    _D[10] = _c28
    _D[12] = -1
    _D[18] = _c1
    _D = numpy.moveaxis(_D.reshape((12, 3) + shape), (0, 1), (-2, -1))
    return _A, _B, _C, _D


def rhs(state, inputs, input_rates, *, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0):
    """Nonlinear right-hand side x' = F(x, u, u') with x = [q, q'] (Newton form).

    Parameters
    ----------
    state : array_like, shape (..., 6)
        [y, psi, phi, y_dot, psi_dot, phi_dot] (SI)
    inputs : array_like, shape (..., 3)
        [delta [rad], F_y [N], M_z [N*m]]
    input_rates : array_like, shape (..., 3)
        time derivatives of the inputs, same order
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]

    Returns
    -------
    xdot : numpy.ndarray, shape (..., 6)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    y = state[..., 0]
    psi = state[..., 1]
    phi = state[..., 2]
    y__dot = state[..., 3]
    psi__dot = state[..., 4]
    phi__dot = state[..., 5]
    delta = inputs[..., 0]
    F_y = inputs[..., 1]
    M_z = inputs[..., 2]
    delta__dot = input_rates[..., 0]
    F_y__dot = input_rates[..., 1]
    M_z__dot = input_rates[..., 2]
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V), numpy.shape(y), numpy.shape(psi), numpy.shape(phi), numpy.shape(y__dot), numpy.shape(psi__dot), numpy.shape(phi__dot), numpy.shape(delta), numpy.shape(F_y), numpy.shape(M_z), numpy.shape(delta__dot), numpy.shape(F_y__dot), numpy.shape(M_z__dot))
    _c0 = V**(-1.0)
    _c8 = _c0*b
    _c11 = a**2
    _c12 = b**2
    _c14 = h_roll*m
    _c28 = m**(-1.0)
    _c36 = I_z**(-1.0)
    _c43 = I_x**(-1.0)
    _c60 = track_f**(-1.0)
    _c61 = K_phi*roll_share_f
    _c62 = _c60*_c61
    _c64 = a*track_f
    _c65 = b*track_f
    _c66 = (_c64 + _c65)**(-1.0)
    _c67 = h_rf*m
    _c68 = V*b
    _c69 = _c67*_c68
    _c70 = _c66*_c69
    _c72 = track_r**(-1.0)
    _c75 = a*m
    _c76 = _c75*h_rr
    _c77 = a*track_r
    _c78 = b*track_r
    _c79 = (_c77 + _c78)**(-1.0)
    _c80 = V*_c79
    _c81 = _c76*_c80
    _c84 = -_c0*y__dot + psi
    _c85 = _c0*a*psi__dot - _c84 - delta - eps_f*phi
    _c86 = 40000*a
    _c87 = 40000*b
    _c88 = (_c86 + _c87)**(-1.0)
    _c89 = 196133*_c88
    _c90 = b*m
    _c91 = (2*a + 2*b)**(-1.0)
    _c92 = V**2
    _c93 = _c92*q_aero
    _c94 = _c91*_c93
    _c95 = _c91*a_x
    _c96 = _c67*_c95
    _c97 = _c14*_c95
    _c98 = 4*a
    _c99 = _c98*b
    _c100 = a_x/(2*_c11 + 2*_c12 + _c99)
    _c101 = _c75*h_rf
    _c102 = _c100*_c101
    _c103 = _c100*_c76
    _c104 = _c62*phi + _c70*psi__dot
    _c105 = _c102 - _c103 + _c104 + _c89*_c90 + _c94*b - _c96 - _c97
    _c106 = (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7)*(numpy.sign(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3))
    _c107 = -_c102 + _c103 + _c96 + _c97
    _c108 = -_c104 - _c107 + 196133*_c88*b*m + _c91*_c92*b*q_aero
    _c109 = (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7)*(numpy.sign(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3))
    _c110 = -_c8*psi__dot - _c84 - eps_r*phi
    _c111 = K_phi*phi
    _c112 = _c111*_c72
    _c113 = _c61*_c72
    _c114 = _c113*phi
    _c115 = _c81*psi__dot
    _c116 = _c107 + _c75*_c89 + _c94*a
    _c117 = _c112 - _c114 + _c115 + _c116
    _c118 = (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7)*(numpy.sign(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3))
    _c119 = -_c112 + _c114 - _c115 + _c116
    _c120 = (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7)*(numpy.sign(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3))
    _xdot = numpy.zeros((6,) + shape)
    _xdot[0] = y__dot
    _xdot[1] = psi__dot
    _xdot[2] = phi__dot
    numpy.multiply(_c28, F_y + _c106 + _c109 + _c118 + _c120, out=_xdot[3:4])
    numpy.multiply(_c36, M_z + _c106*a + _c109*a - _c118*b - _c120*b, out=_xdot[4:5])
    numpy.multiply(_c43, V*h_roll*m*psi__dot - _c111 - c_phi*phi__dot + (196133/20000)*h_roll*m*phi, out=_xdot[5:6])
    _xdot = numpy.moveaxis(_xdot.reshape((6,) + shape), (0,), (-1,))
    return _xdot


def rhs_jacobian(state, inputs, input_rates, *, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0):
    """Jacobian dF/dx of the nonlinear right-hand side.

    Parameters
    ----------
    state : array_like, shape (..., 6)
        [y, psi, phi, y_dot, psi_dot, phi_dot] (SI)
    inputs : array_like, shape (..., 3)
        [delta [rad], F_y [N], M_z [N*m]]
    input_rates : array_like, shape (..., 3)
        time derivatives of the inputs, same order
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]

    Returns
    -------
    jacobian : numpy.ndarray, shape (..., 6, 6)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    y = state[..., 0]
    psi = state[..., 1]
    phi = state[..., 2]
    y__dot = state[..., 3]
    psi__dot = state[..., 4]
    phi__dot = state[..., 5]
    delta = inputs[..., 0]
    F_y = inputs[..., 1]
    M_z = inputs[..., 2]
    delta__dot = input_rates[..., 0]
    F_y__dot = input_rates[..., 1]
    M_z__dot = input_rates[..., 2]
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V), numpy.shape(y), numpy.shape(psi), numpy.shape(phi), numpy.shape(y__dot), numpy.shape(psi__dot), numpy.shape(phi__dot), numpy.shape(delta), numpy.shape(F_y), numpy.shape(M_z), numpy.shape(delta__dot), numpy.shape(F_y__dot), numpy.shape(M_z__dot))
    _c0 = V**(-1.0)
    _c6 = _c0*a
    _c8 = _c0*b
    _c11 = a**2
    _c12 = b**2
    _c14 = h_roll*m
    _c15 = V*_c14
    _c27 = K_phi - 196133/20000*_c14
    _c28 = m**(-1.0)
    _c36 = I_z**(-1.0)
    _c43 = I_x**(-1.0)
    _c60 = track_f**(-1.0)
    _c61 = K_phi*roll_share_f
    _c62 = _c60*_c61
    _c64 = a*track_f
    _c65 = b*track_f
    _c66 = (_c64 + _c65)**(-1.0)
    _c67 = h_rf*m
    _c68 = V*b
    _c69 = _c67*_c68
    _c70 = _c66*_c69
    _c72 = track_r**(-1.0)
    _c75 = a*m
    _c76 = _c75*h_rr
    _c77 = a*track_r
    _c78 = b*track_r
    _c79 = (_c77 + _c78)**(-1.0)
    _c80 = V*_c79
    _c81 = _c76*_c80
    _c84 = -_c0*y__dot + psi
    _c85 = _c0*a*psi__dot - _c84 - delta - eps_f*phi
    _c86 = 40000*a
    _c87 = 40000*b
    _c88 = (_c86 + _c87)**(-1.0)
    _c89 = 196133*_c88
    _c90 = b*m
    _c91 = (2*a + 2*b)**(-1.0)
    _c92 = V**2
    _c93 = _c92*q_aero
    _c94 = _c91*_c93
    _c95 = _c91*a_x
    _c96 = _c67*_c95
    _c97 = _c14*_c95
    _c98 = 4*a
    _c99 = _c98*b
    _c100 = a_x/(2*_c11 + 2*_c12 + _c99)
    _c101 = _c75*h_rf
    _c102 = _c100*_c101
    _c103 = _c100*_c76
    _c104 = _c62*phi + _c70*psi__dot
    _c105 = _c102 - _c103 + _c104 + _c89*_c90 + _c94*b - _c96 - _c97
    _c107 = -_c102 + _c103 + _c96 + _c97
    _c108 = -_c104 - _c107 + 196133*_c88*b*m + _c91*_c92*b*q_aero
    _c110 = -_c8*psi__dot - _c84 - eps_r*phi
    _c111 = K_phi*phi
    _c112 = _c111*_c72
    _c113 = _c61*_c72
    _c114 = _c113*phi
    _c115 = _c81*psi__dot
    _c116 = _c107 + _c75*_c89 + _c94*a
    _c117 = _c112 - _c114 + _c115 + _c116
    _c119 = -_c112 + _c114 - _c115 + _c116
    _c122 = (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*(3*CALPHA_f*(UMAX_f - UMIN_f)*(-1/2*(numpy.tan(_c85)**2 + 1)*numpy.sign(abs(numpy.tan(_c85)) - 1)*numpy.sign(numpy.tan(_c85)) + (1/2)*(numpy.tan(_c85)**2 + 1)*numpy.sign(numpy.tan(_c85)))*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))**2*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7)) + CALPHA_f*(numpy.tan(_c85)**2 + 1)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7)))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7)*(3.0 * (1.0 - numpy.minimum(numpy.abs(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))), 1.0)) ** 2) + (UMAX_f - UMIN_f)*(-1/2*(numpy.tan(_c85)**2 + 1)*numpy.sign(abs(numpy.tan(_c85)) - 1)*numpy.sign(numpy.tan(_c85)) + (1/2)*(numpy.tan(_c85)**2 + 1)*numpy.sign(numpy.tan(_c85)))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7)*(numpy.sign(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3))
    _c123 = (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*(3*CALPHA_f*(UMAX_f - UMIN_f)*(-1/2*(numpy.tan(_c85)**2 + 1)*numpy.sign(abs(numpy.tan(_c85)) - 1)*numpy.sign(numpy.tan(_c85)) + (1/2)*(numpy.tan(_c85)**2 + 1)*numpy.sign(numpy.tan(_c85)))*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))**2*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7)) + CALPHA_f*(numpy.tan(_c85)**2 + 1)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7)))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7)*(3.0 * (1.0 - numpy.minimum(numpy.abs(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))), 1.0)) ** 2) + (UMAX_f - UMIN_f)*(-1/2*(numpy.tan(_c85)**2 + 1)*numpy.sign(abs(numpy.tan(_c85)) - 1)*numpy.sign(numpy.tan(_c85)) + (1/2)*(numpy.tan(_c85)**2 + 1)*numpy.sign(numpy.tan(_c85)))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7)*(numpy.sign(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3))
    _c124 = (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*(3*CALPHA_r*(UMAX_r - UMIN_r)*(-1/2*(numpy.tan(_c110)**2 + 1)*numpy.sign(abs(numpy.tan(_c110)) - 1)*numpy.sign(numpy.tan(_c110)) + (1/2)*(numpy.tan(_c110)**2 + 1)*numpy.sign(numpy.tan(_c110)))*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))**2*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7)) + CALPHA_r*(numpy.tan(_c110)**2 + 1)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7)))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7)*(3.0 * (1.0 - numpy.minimum(numpy.abs(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))), 1.0)) ** 2) + (UMAX_r - UMIN_r)*(-1/2*(numpy.tan(_c110)**2 + 1)*numpy.sign(abs(numpy.tan(_c110)) - 1)*numpy.sign(numpy.tan(_c110)) + (1/2)*(numpy.tan(_c110)**2 + 1)*numpy.sign(numpy.tan(_c110)))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7)*(numpy.sign(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3))
    _c125 = (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*(3*CALPHA_r*(UMAX_r - UMIN_r)*(-1/2*(numpy.tan(_c110)**2 + 1)*numpy.sign(abs(numpy.tan(_c110)) - 1)*numpy.sign(numpy.tan(_c110)) + (1/2)*(numpy.tan(_c110)**2 + 1)*numpy.sign(numpy.tan(_c110)))*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))**2*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7)) + CALPHA_r*(numpy.tan(_c110)**2 + 1)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7)))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7)*(3.0 * (1.0 - numpy.minimum(numpy.abs(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))), 1.0)) ** 2) + (UMAX_r - UMIN_r)*(-1/2*(numpy.tan(_c110)**2 + 1)*numpy.sign(abs(numpy.tan(_c110)) - 1)*numpy.sign(numpy.tan(_c110)) + (1/2)*(numpy.tan(_c110)**2 + 1)*numpy.sign(numpy.tan(_c110)))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7)*(numpy.sign(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3))
    _c126 = _c122*eps_f
    _c127 = (-CALPHA_f*(-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*numpy.tan(_c85)*(3.0 * (1.0 - numpy.minimum(numpy.abs(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))), 1.0)) ** 2)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7)) + (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*(numpy.sign(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3)))*((1/2)*numpy.sign(_c105 - 1.0e-6) + 1/2)
    _c128 = (-CALPHA_f*(-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*numpy.tan(_c85)*(3.0 * (1.0 - numpy.minimum(numpy.abs(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))), 1.0)) ** 2)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7)) + (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*(numpy.sign(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3)))*((1/2)*numpy.sign(_c108 - 1.0e-6) + 1/2)
    _c129 = _c123*eps_f + _c128*_c62
    _c130 = -K_phi*_c72 + _c113
    _c131 = -_c130
    _c132 = (-CALPHA_r*(-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*numpy.tan(_c110)*(3.0 * (1.0 - numpy.minimum(numpy.abs(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))), 1.0)) ** 2)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7)) + (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*(numpy.sign(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3)))*((1/2)*numpy.sign(_c117 - 1.0e-6) + 1/2)
    _c133 = _c124*eps_r - _c131*_c132
    _c134 = (-CALPHA_r*(-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*numpy.tan(_c110)*(3.0 * (1.0 - numpy.minimum(numpy.abs(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))), 1.0)) ** 2)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7)) + (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*(numpy.sign(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3)))*((1/2)*numpy.sign(_c119 - 1.0e-6) + 1/2)
    _c135 = _c125*eps_r - _c130*_c134
    _c136 = _c128*_c70
    _c137 = _c134*_c81
    _c138 = _c122*_c6
    _c139 = _c127*_c70 + _c138
    _c140 = -_c124*_c8
    _c141 = _c132*_c81 + _c140
    _c142 = _c125*_c8
    _c143 = _c123*_c6 - _c142
    _jacobian = numpy.zeros((36,) + shape)
    _jacobian[3] = 1
    _jacobian[10] = 1
    _jacobian[17] = 1
    numpy.multiply(_c28, -_c122 - _c123 - _c124 - _c125, out=_jacobian[19:20])
    numpy.multiply(_c28, K_phi*_c127*_c60*roll_share_f - _c126 - _c129 - _c133 - _c135, out=_jacobian[20:21])
    numpy.multiply(_c28, _c0*_c122 + _c0*_c123 + _c0*_c124 + _c0*_c125, out=_jacobian[21:22])
    numpy.multiply(_c28, -_c136 - _c137 + _c139 + _c141 + _c143, out=_jacobian[22:23])
    numpy.multiply(_c36, -_c122*a - _c123*a + _c124*b + _c125*b, out=_jacobian[25:26])
    numpy.multiply(_c36, -_c129*a + _c133*b + _c135*b + a*(-_c126 + _c127*_c62), out=_jacobian[26:27])
    numpy.multiply(_c36, _c138 + _c140 + _c143, out=_jacobian[27:28])
    numpy.multiply(_c36, _c139*a - _c141*b + a*(_c0*_c123*a - _c136) - b*(-_c137 - _c142), out=_jacobian[28:29])
    numpy.multiply(-_c27, _c43, out=_jacobian[32:33])
    numpy.multiply(_c15, _c43, out=_jacobian[34:35])
    numpy.multiply(-_c43, c_phi, out=_jacobian[35:36])
    _jacobian = numpy.moveaxis(_jacobian.reshape((6, 6) + shape), (0, 1), (-2, -1))
    return _jacobian


def outputs(state, inputs, input_rates, *, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0):
    """Outputs y(x, u, u') of the nonlinear model (absolute values, q'' from rhs).

    Parameters
    ----------
    state : array_like, shape (..., 6)
        [y, psi, phi, y_dot, psi_dot, phi_dot] (SI)
    inputs : array_like, shape (..., 3)
        [delta [rad], F_y [N], M_z [N*m]]
    input_rates : array_like, shape (..., 3)
        time derivatives of the inputs, same order
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]

    Returns
    -------
    y : numpy.ndarray, shape (..., 12)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    y = state[..., 0]
    psi = state[..., 1]
    phi = state[..., 2]
    y__dot = state[..., 3]
    psi__dot = state[..., 4]
    phi__dot = state[..., 5]
    delta = inputs[..., 0]
    F_y = inputs[..., 1]
    M_z = inputs[..., 2]
    delta__dot = input_rates[..., 0]
    F_y__dot = input_rates[..., 1]
    M_z__dot = input_rates[..., 2]
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V), numpy.shape(y), numpy.shape(psi), numpy.shape(phi), numpy.shape(y__dot), numpy.shape(psi__dot), numpy.shape(phi__dot), numpy.shape(delta), numpy.shape(F_y), numpy.shape(M_z), numpy.shape(delta__dot), numpy.shape(F_y__dot), numpy.shape(M_z__dot))
    _c0 = V**(-1.0)
    _c8 = _c0*b
    _c11 = a**2
    _c12 = b**2
    _c14 = h_roll*m
    _c28 = m**(-1.0)
    _c60 = track_f**(-1.0)
    _c61 = K_phi*roll_share_f
    _c62 = _c60*_c61
    _c64 = a*track_f
    _c65 = b*track_f
    _c66 = (_c64 + _c65)**(-1.0)
    _c67 = h_rf*m
    _c68 = V*b
    _c69 = _c67*_c68
    _c70 = _c66*_c69
    _c72 = track_r**(-1.0)
    _c75 = a*m
    _c76 = _c75*h_rr
    _c77 = a*track_r
    _c78 = b*track_r
    _c79 = (_c77 + _c78)**(-1.0)
    _c80 = V*_c79
    _c81 = _c76*_c80
    _c84 = -_c0*y__dot + psi
    _c85 = _c0*a*psi__dot - _c84 - delta - eps_f*phi
    _c86 = 40000*a
    _c87 = 40000*b
    _c88 = (_c86 + _c87)**(-1.0)
    _c89 = 196133*_c88
    _c90 = b*m
    _c91 = (2*a + 2*b)**(-1.0)
    _c92 = V**2
    _c93 = _c92*q_aero
    _c94 = _c91*_c93
    _c95 = _c91*a_x
    _c96 = _c67*_c95
    _c97 = _c14*_c95
    _c98 = 4*a
    _c99 = _c98*b
    _c100 = a_x/(2*_c11 + 2*_c12 + _c99)
    _c101 = _c75*h_rf
    _c102 = _c100*_c101
    _c103 = _c100*_c76
    _c104 = _c62*phi + _c70*psi__dot
    _c105 = _c102 - _c103 + _c104 + _c89*_c90 + _c94*b - _c96 - _c97
    _c106 = (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7)*(numpy.sign(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3))
    _c107 = -_c102 + _c103 + _c96 + _c97
    _c108 = -_c104 - _c107 + 196133*_c88*b*m + _c91*_c92*b*q_aero
    _c109 = (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7)*(numpy.sign(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3))
    _c110 = -_c8*psi__dot - _c84 - eps_r*phi
    _c111 = K_phi*phi
    _c112 = _c111*_c72
    _c113 = _c61*_c72
    _c114 = _c113*phi
    _c115 = _c81*psi__dot
    _c116 = _c107 + _c75*_c89 + _c94*a
    _c117 = _c112 - _c114 + _c115 + _c116
    _c118 = (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7)*(numpy.sign(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3))
    _c119 = -_c112 + _c114 - _c115 + _c116
    _c120 = (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7)*(numpy.sign(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3))
    _c144 = (a + b)**(-1.0)
    _c145 = _c60*(_c144*_c69*psi__dot + _c61*phi)
    _c146 = (1/2)*_c144
    _c147 = _c144*a
    _c148 = _c146*a_x*m*(_c147*(-h_rf + h_rr) + h_rf + h_roll)
    _c149 = (196133/40000)*_c144*_c90 + _c146*_c93*b - _c148
    _c150 = _c145 + _c149
    _c151 = -_c145 + _c149
    _c152 = _c147*m
    _c153 = V*h_rr
    _c154 = _c72*(_c111*(1 - roll_share_f) + _c152*_c153*psi__dot)
    _c155 = (1/2)*_c147*_c93 + _c148 + (196133/40000)*_c152
    _c156 = _c154 + _c155
    _c157 = -_c154 + _c155
    _y = numpy.zeros((12,) + shape)
    numpy.negative(_c84, out=_y[0:1])
    _y[1] = psi__dot
    _y[2] = phi
    numpy.multiply(_c28, F_y + _c106 + _c109 + _c118 + _c120, out=_y[3:4])
    _y[4] = _c85
    _y[5] = _c110
    numpy.add((-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c150 + (1/2)*abs(_c150 - 1.0e-6) + 5.0e-7)*(numpy.sign(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c150 + (1/2)*abs(_c150 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c150 + (1/2)*abs(_c150 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3)), (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c151 + (1/2)*abs(_c151 - 1.0e-6) + 5.0e-7)*(numpy.sign(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c151 + (1/2)*abs(_c151 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_f*numpy.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(numpy.tan(_c85)) - 1) + (1/2)*abs(numpy.tan(_c85)) + 1/2))*((1/2)*_c151 + (1/2)*abs(_c151 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3)), out=_y[6:7])
    numpy.add((-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c156 + (1/2)*abs(_c156 - 1.0e-6) + 5.0e-7)*(numpy.sign(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c156 + (1/2)*abs(_c156 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c156 + (1/2)*abs(_c156 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3)), (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c157 + (1/2)*abs(_c157 - 1.0e-6) + 5.0e-7)*(numpy.sign(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c157 + (1/2)*abs(_c157 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - numpy.minimum(numpy.abs(CALPHA_r*numpy.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(numpy.tan(_c110)) - 1) + (1/2)*abs(numpy.tan(_c110)) + 1/2))*((1/2)*_c157 + (1/2)*abs(_c157 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3)), out=_y[7:8])
    _y[8] = _c151
    _y[9] = _c150
    _y[10] = _c157
    _y[11] = _c156
    _y = numpy.moveaxis(_y.reshape((12,) + shape), (0,), (-1,))
    return _y


def static_equilibrium(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0):
    """Static equilibrium: the coordinates (then the internal states) at rest (closed form).

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]

    Returns
    -------
    coordinates : numpy.ndarray, shape (..., 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _coordinates = numpy.zeros((3,) + shape)
    _coordinates = numpy.moveaxis(_coordinates.reshape((3,) + shape), (0,), (-1,))
    return _coordinates


def tf_den(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Denominator det(M s^2 + C s + K), highest power of s first.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    den : numpy.ndarray, shape (..., 7)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _c0 = V**(-1.0)
    _c1 = 2*CALPHA_f
    _c3 = 2*CALPHA_r
    _c11 = a**2
    _c12 = b**2
    _c14 = h_roll*m
    _c15 = V*_c14
    _c40 = _c1*_c11
    _c41 = _c12*_c3
    _c44 = 20000*K_phi
    _c86 = 40000*a
    _c87 = 40000*b
    _c92 = V**2
    _c158 = I_x*m
    _c160 = I_x*I_z
    _c161 = _c1*_c160
    _c162 = _c158*_c40
    _c163 = V*c_phi
    _c164 = I_z*_c163
    _c165 = _c164*m
    _c166 = _c158*_c41
    _c167 = _c160*_c3 + _c165 + _c166
    _c168 = 40000*_c164
    _c169 = CALPHA_f*CALPHA_r
    _c170 = _c169*b
    _c171 = _c170*a
    _c172 = _c11*_c169
    _c173 = 80000*I_x
    _c174 = _c12*_c169
    _c175 = _c92*m
    _c176 = _c175*_c44
    _c177 = _c158*_c92
    _c178 = CALPHA_f*_c86
    _c179 = _c163*m
    _c180 = 40000*_c179
    _c181 = CALPHA_f*_c11
    _c182 = CALPHA_r*_c87
    _c183 = CALPHA_r*_c12
    _c184 = m**2
    _c185 = _c184*h_roll
    _c186 = 196133*_c185
    _c187 = _c186*_c92
    _c188 = _c92**(-1.0)
    _c189 = (1/20000)*_c188
    _c190 = _c175*c_phi
    _c191 = 20000*_c190
    _c192 = CALPHA_f*a
    _c193 = -_c191*_c192
    _c194 = V*_c185
    _c195 = 196133*_c194
    _c196 = CALPHA_r*b
    _c197 = CALPHA_f*_c44
    _c198 = _c11*_c197
    _c199 = CALPHA_r*_c44
    _c200 = _c12*_c199
    _c201 = _c200*m
    _c202 = 20000*eps_f
    _c203 = V**3
    _c204 = _c185*_c203
    _c205 = _c202*_c204
    _c206 = 20000*eps_r
    _c207 = _c204*_c206
    _c208 = I_z*_c197
    _c209 = V*_c208
    _c210 = 40000*c_phi
    _c211 = CALPHA_f*_c210
    _c212 = _c183*_c211
    _c213 = 196133*I_z*_c15
    _c214 = -CALPHA_f*_c213 + _c209 + _c212
    _c215 = I_z*_c199
    _c216 = _c11*_c211
    _c217 = CALPHA_r*_c216
    _c218 = -CALPHA_r*_c213 + V*_c215 + _c217
    _c219 = (1/10000)*_c188
    _c220 = 40000*K_phi
    _c221 = 392266*_c14
    _c222 = _c199*b
    _c223 = K_phi*_c170
    _c224 = _c169*_c86
    _c225 = _c14*_c92
    _c226 = _c225*eps_f
    _c227 = CALPHA_f*_c182
    _c228 = _c197*a
    _c229 = _c225*eps_r
    _c230 = _c174*_c220 - _c174*_c221 - _c175*_c228 + _c187*_c192 + _c224*_c229 + _c227*_c229
    _den = numpy.zeros((7,) + shape)
    numpy.multiply(_c158, I_z, out=_den[0:1])
    numpy.multiply(_c0, _c161 + _c162 + _c167, out=_den[1:2])
    numpy.multiply(_c189, CALPHA_f*_c168 + CALPHA_r*_c168 + 160000*I_x*_c171 + I_z*_c176 - I_z*_c187 + _c172*_c173 + _c173*_c174 - _c177*_c178 + _c177*_c182 + _c180*_c181 + _c180*_c183, out=_den[2:3])
    numpy.multiply(_c219, V*_c198*m + V*_c201 + 80000*_c171*c_phi - _c181*_c195 - _c183*_c195 + _c191*_c196 - _c192*_c205 + _c193 + _c196*_c207 + _c214 + _c218, out=_den[3:4])
    numpy.multiply(_c219, -784532*_c14*_c171 + _c172*_c220 - _c172*_c221 + _c175*_c222 - _c187*_c196 + 80000*_c223*a - _c224*_c226 - _c226*_c227 + _c230, out=_den[4:5])
    _den = numpy.moveaxis(_den.reshape((7,) + shape), (0,), (-1,))
    return _den


def tf_num(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Numerators of every output/input pair, highest power first, zero-padded to the denominator's length.

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    num : numpy.ndarray, shape (..., 12, 3, 7)

    Index as num[..., OUTPUTS.index(y), INPUTS.index(u), :].
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _c0 = V**(-1.0)
    _c1 = 2*CALPHA_f
    _c2 = _c0*_c1
    _c3 = 2*CALPHA_r
    _c4 = _c0*_c3
    _c6 = _c0*a
    _c7 = _c1*_c6
    _c8 = _c0*b
    _c9 = _c3*_c8
    _c11 = a**2
    _c12 = b**2
    _c14 = h_roll*m
    _c15 = V*_c14
    _c23 = _c1*a
    _c40 = _c1*_c11
    _c41 = _c12*_c3
    _c44 = 20000*K_phi
    _c45 = 196133*_c14
    _c60 = track_f**(-1.0)
    _c64 = a*track_f
    _c65 = b*track_f
    _c66 = (_c64 + _c65)**(-1.0)
    _c67 = h_rf*m
    _c68 = V*b
    _c72 = track_r**(-1.0)
    _c75 = a*m
    _c76 = _c75*h_rr
    _c77 = a*track_r
    _c78 = b*track_r
    _c79 = (_c77 + _c78)**(-1.0)
    _c80 = V*_c79
    _c86 = 40000*a
    _c87 = 40000*b
    _c90 = b*m
    _c92 = V**2
    _c98 = 4*a
    _c99 = _c98*b
    _c101 = _c75*h_rf
    _c153 = V*h_rr
    _c158 = I_x*m
    _c159 = I_z*_c158
    _c160 = I_x*I_z
    _c161 = _c1*_c160
    _c162 = _c158*_c40
    _c163 = V*c_phi
    _c164 = I_z*_c163
    _c165 = _c164*m
    _c166 = _c158*_c41
    _c167 = _c160*_c3 + _c165 + _c166
    _c169 = CALPHA_f*CALPHA_r
    _c170 = _c169*b
    _c171 = _c170*a
    _c172 = _c11*_c169
    _c174 = _c12*_c169
    _c175 = _c92*m
    _c176 = _c175*_c44
    _c177 = _c158*_c92
    _c178 = CALPHA_f*_c86
    _c179 = _c163*m
    _c181 = CALPHA_f*_c11
    _c182 = CALPHA_r*_c87
    _c183 = CALPHA_r*_c12
    _c184 = m**2
    _c185 = _c184*h_roll
    _c186 = 196133*_c185
    _c187 = _c186*_c92
    _c188 = _c92**(-1.0)
    _c189 = (1/20000)*_c188
    _c190 = _c175*c_phi
    _c191 = 20000*_c190
    _c192 = CALPHA_f*a
    _c193 = -_c191*_c192
    _c194 = V*_c185
    _c195 = 196133*_c194
    _c196 = CALPHA_r*b
    _c197 = CALPHA_f*_c44
    _c198 = _c11*_c197
    _c199 = CALPHA_r*_c44
    _c200 = _c12*_c199
    _c201 = _c200*m
    _c202 = 20000*eps_f
    _c203 = V**3
    _c204 = _c185*_c203
    _c205 = _c202*_c204
    _c206 = 20000*eps_r
    _c207 = _c204*_c206
    _c208 = I_z*_c197
    _c209 = V*_c208
    _c210 = 40000*c_phi
    _c211 = CALPHA_f*_c210
    _c212 = _c183*_c211
    _c213 = 196133*I_z*_c15
    _c214 = -CALPHA_f*_c213 + _c209 + _c212
    _c215 = I_z*_c199
    _c216 = _c11*_c211
    _c217 = CALPHA_r*_c216
    _c218 = -CALPHA_r*_c213 + V*_c215 + _c217
    _c219 = (1/10000)*_c188
    _c220 = 40000*K_phi
    _c221 = 392266*_c14
    _c222 = _c199*b
    _c223 = K_phi*_c170
    _c224 = _c169*_c86
    _c225 = _c14*_c92
    _c227 = CALPHA_f*_c182
    _c228 = _c197*a
    _c229 = _c225*eps_r
    _c230 = _c174*_c220 - _c174*_c221 - _c175*_c228 + _c187*_c192 + _c224*_c229 + _c227*_c229
    _c231 = _c160*_c2
    _c232 = _c169*_c99
    _c233 = I_x*_c232
    _c234 = 4*I_x
    _c235 = _c1*_c164 + _c174*_c234 + _c233
    _c236 = _c86*c_phi
    _c237 = CALPHA_r*_c236
    _c238 = CALPHA_f*_c237
    _c239 = _c238*b
    _c240 = _c214 + _c239
    _c241 = K_phi*_c86
    _c242 = CALPHA_f*_c241
    _c243 = _c221*a
    _c244 = _c0*_c160
    _c245 = I_x*_c40
    _c246 = I_x*_c41 + _c164
    _c247 = _c245 + _c246
    _c248 = V*_c44
    _c249 = I_z*_c248
    _c250 = CALPHA_r*_c210
    _c251 = _c12*_c250
    _c252 = -_c213
    _c253 = _c249 + _c251 + _c252
    _c254 = _c216 + _c253
    _c255 = CALPHA_r*_c45
    _c256 = _c206*_c225
    _c257 = -_c12*_c255 + _c196*_c256 + _c200
    _c258 = CALPHA_f*_c45
    _c259 = _c202*_c225
    _c260 = -_c11*_c258 - _c192*_c259 + _c198
    _c261 = _c257 + _c260
    _c262 = I_x*_c23
    _c263 = -2*CALPHA_r*I_x*b + _c262
    _c264 = _c23*c_phi
    _c265 = -2*CALPHA_r*b*c_phi + _c264
    _c266 = 40000*_c225
    _c267 = _c266*eps_f
    _c268 = K_phi*_c182
    _c269 = _c266*eps_r
    _c270 = CALPHA_r*_c269 - _c176 + _c187 - _c196*_c221 + _c268
    _c271 = _c158*_c23
    _c272 = _c169*_c98
    _c273 = I_x*_c272 + _c170*_c234
    _c274 = _c179*_c23 + _c273
    _c275 = _c195*a
    _c276 = _c197*_c75
    _c277 = _c182*c_phi
    _c278 = CALPHA_f*_c277 + _c238
    _c279 = -CALPHA_f*_c275 + V*_c276 + _c278
    _c280 = (1/10000)*_c0
    _c281 = CALPHA_r*_c228
    _c282 = _c196*_c197
    _c283 = _c258*a
    _c284 = (1/5000)*_c0
    _c285 = -_c0*_c263
    _c286 = _c255*b
    _c287 = I_x*_c1
    _c288 = I_x*_c3
    _c289 = (1/20000)*_c0
    _c290 = _c14*_c170
    _c291 = I_x*V
    _c292 = _c182*_c291
    _c293 = _c169*_c256*a
    _c294 = 20000*_c163
    _c295 = CALPHA_f*_c294
    _c296 = _c295*a
    _c297 = _c183*_c197
    _c298 = _c196*_c228 - _c196*_c283
    _c299 = _c170*_c256 - _c183*_c258 + _c297 + _c298
    _c300 = K_phi*_c272
    _c301 = _c14*a
    _c302 = (196133/5000)*_c169
    _c303 = CALPHA_r*_c294
    _c304 = K_phi*_c23
    _c305 = (196133/10000)*_c14
    _c306 = CALPHA_r*_c305
    _c307 = _c3*b
    _c308 = _c307*c_phi
    _c309 = V*_c158
    _c310 = _c182*_c309
    _c311 = _c179*b
    _c312 = 20000*_c311
    _c313 = _c206*_c92
    _c314 = _c185*_c313
    _c315 = I_x*_c307
    _c316 = _c222*a
    _c317 = _c179*a
    _c318 = I_z*_c258
    _c319 = 20000*_c317
    _c320 = CALPHA_f*_c236
    _c321 = _c228*b
    _c322 = CALPHA_f*_c87
    _c323 = _c322*c_phi
    _c324 = 4*_c169
    _c325 = _c160*_c324
    _c326 = 4*_c158
    _c327 = _c174*_c326
    _c328 = CALPHA_r*_c208
    _c329 = CALPHA_r*_c318
    _c330 = _c170*_c185
    _c331 = (1/5000)*_c188
    _c332 = CALPHA_f*_c268 + CALPHA_r*_c242 - _c169*_c243 - _c169*_c267 + _c169*_c269 - _c170*_c221
    _c333 = _c185*a
    _c334 = _c68*h_rf
    _c335 = _c334*_c66
    _c336 = _c184*_c262*_c335
    _c337 = _c158*_c232
    _c338 = _c163*_c184
    _c339 = b*h_rf
    _c340 = _c338*_c339
    _c341 = _c23*_c340 + _c327*h_rf + _c337*h_rf
    _c342 = (10000*_c64 + 10000*_c65)**(-1.0)
    _c343 = m**3
    _c344 = _c194*_c321
    _c345 = _c344*roll_share_f
    _c346 = _c194*_c198
    _c347 = _c346*roll_share_f
    _c348 = -196133*CALPHA_f*V*_c343*a*b*h_rf*h_roll + _c184*_c228*_c334 + _c212*_c67 + _c239*_c67 + _c345 + _c347
    _c349 = _c14*_c281
    _c350 = _c14*_c282
    _c351 = _c349*roll_share_f + _c350*roll_share_f
    _c352 = -196133*CALPHA_f*CALPHA_r*_c184*b*h_rf*h_roll + _c282*_c67 + _c351
    _c353 = (1/5000)*_c60
    _c354 = -_c166*h_rf + _c271*_c339
    _c355 = _c264*_c67*b - _c41*_c67*c_phi
    _c356 = _c186*_c192
    _c357 = _c197*b
    _c358 = _c14*_c200
    _c359 = _c14*_c316
    _c360 = _c14*_c198*roll_share_f + _c14*_c321*roll_share_f - _c358*roll_share_f - _c359*roll_share_f
    _c361 = _c101*_c357 + _c183*_c186*h_rf - _c200*_c67 - _c339*_c356 + _c360
    _c362 = I_x*_c184
    _c363 = _c335*_c362
    _c364 = _c158*_c307
    _c365 = _c1*_c158*_c339 + _c340 + _c364*h_rf
    _c366 = (20000*_c64 + 20000*_c65)**(-1.0)
    _c367 = _c184*_c248
    _c368 = _c194*_c44
    _c369 = _c368*a
    _c370 = _c369*roll_share_f
    _c371 = _c368*b
    _c372 = _c371*roll_share_f
    _c373 = -196133*V*_c343*b*h_rf*h_roll + _c277*_c67 + _c323*_c67 + _c339*_c367 + _c370 + _c372
    _c374 = _c14*_c228
    _c375 = _c14*_c357
    _c376 = _c199*_c301
    _c377 = _c14*_c222
    _c378 = _c374*roll_share_f + _c375*roll_share_f + _c376*roll_share_f + _c377*roll_share_f
    _c379 = -196133*CALPHA_f*_c184*b*h_rf*h_roll - 196133*CALPHA_r*_c184*b*h_rf*h_roll + _c222*_c67 + _c357*_c67 + _c378
    _c380 = _c184*_c245*_c80*h_rr
    _c381 = _c172*_c326*h_rr + _c337*h_rr + _c338*_c40*h_rr
    _c382 = (10000*_c77 + 10000*_c78)**(-1.0)
    _c383 = h_rr*m
    _c384 = -196133*CALPHA_f*V*_c11*_c343*h_roll*h_rr + _c153*_c184*_c198 + _c217*_c383 + _c238*_c90*h_rr + _c344 - _c345 + _c346 - _c347
    _c385 = _c197*_c76
    _c386 = a*h_rr
    _c387 = _c186*_c386
    _c388 = -CALPHA_r*_c385 + _c169*_c387 - _c349 - _c350 + _c351
    _c389 = (1/5000)*_c72
    _c390 = _c162*h_rr - _c364*_c386
    _c391 = -_c308*_c76 + _c383*_c40*c_phi
    _c392 = -20000*CALPHA_f*K_phi*_c11*h_roll*m - 20000*CALPHA_f*K_phi*_c11*h_rr*m - 20000*CALPHA_f*K_phi*a*b*h_roll*m - 196133*CALPHA_r*_c184*a*b*h_roll*h_rr + _c181*_c186*h_rr + _c222*_c76 + _c358 + _c359 + _c360
    _c393 = _c362*_c386*_c80
    _c394 = _c158*_c3*_c386 + _c271*h_rr + _c338*_c386
    _c395 = (20000*_c77 + 20000*_c78)**(-1.0)
    _c396 = -196133*V*_c343*a*h_roll*h_rr + _c237*_c383 + _c320*_c383 + _c367*_c386 + _c369 - _c370 + _c371 - _c372
    _c397 = CALPHA_r*_c387 - _c199*_c76 + _c356*h_rr - _c374 - _c375 - _c376 - _c377 + _c378 - _c385
    _num = numpy.zeros((252,) + shape)
    _num[1] = _c231
    numpy.multiply(_c188, -_c177*_c23 + _c235, out=_num[2:3])
    numpy.multiply(_c219, _c193 + _c240, out=_num[3:4])
    numpy.multiply(_c219, -_c170*_c243 + _c196*_c242 + _c230, out=_num[4:5])
    _num[8] = _c244
    numpy.multiply(_c188, _c247, out=_num[9:10])
    numpy.multiply(_c189, _c254, out=_num[10:11])
    numpy.multiply(_c219, _c261, out=_num[11:12])
    numpy.multiply(_c188, -_c177 - _c263, out=_num[16:17])
    numpy.multiply(_c188, -_c190 - _c265, out=_num[17:18])
    numpy.multiply(_c189, CALPHA_f*_c243 + CALPHA_f*_c267 - _c242 + _c270, out=_num[18:19])
    _num[22] = _c271
    numpy.multiply(_c0, _c274, out=_num[23:24])
    numpy.multiply(_c279, _c280, out=_num[24:25])
    numpy.multiply(_c284, -CALPHA_r*_c283 - _c196*_c258 + _c281 + _c282, out=_num[25:26])
    _num[30] = _c285
    numpy.multiply(-_c0, _c265, out=_num[31:32])
    numpy.multiply(_c280, 196133*CALPHA_f*a*h_roll*m + 20000*CALPHA_r*K_phi*b - _c228 - _c286, out=_num[32:33])
    _num[36] = _c158
    numpy.multiply(_c0, _c179 + _c287 + _c288, out=_num[37:38])
    numpy.multiply(_c289, -_c195 + _c211 + _c248*m + _c250, out=_num[38:39])
    numpy.multiply(_c280, _c197 + _c199 - _c255 - _c258, out=_num[39:40])
    numpy.multiply(_c194, _c23, out=_num[45:46])
    numpy.add(4*_c290, _c14*_c272, out=_num[46:47])
    numpy.add(-_c14*_c23, 2*CALPHA_r*b*h_roll*m, out=_num[53:54])
    _num[59] = _c194
    numpy.add(_c1*_c14, _c14*_c3, out=_num[60:61])
    _num[63] = _c161
    numpy.multiply(_c0, _c235, out=_num[64:65])
    numpy.multiply(_c280, CALPHA_f*_c292 + _c224*_c291 + _c240, out=_num[65:66])
    numpy.multiply(_c284, CALPHA_r*_c296 + _c196*_c295 + _c293 + _c299, out=_num[66:67])
    numpy.add(4*_c223 - 196133/5000*_c290 + _c300, -_c301*_c302, out=_num[67:68])
    _num[70] = _c160
    numpy.multiply(_c0, _c247, out=_num[71:72])
    numpy.multiply(_c289, -_c178*_c291 + _c254 + _c292, out=_num[72:73])
    numpy.multiply(_c280, _c261 - _c296 + _c303*b, out=_num[73:74])
    numpy.add(2*CALPHA_r*K_phi*b - _c304 - _c306*b, (196133/10000)*CALPHA_f*a*h_roll*m, out=_num[74:75])
    _num[78] = _c285
    numpy.multiply(_c0, V*_c287 + V*_c288 - _c264 + _c308, out=_num[79:80])
    numpy.multiply(_c280, CALPHA_f*_c259 + CALPHA_r*_c256 + _c222 - _c228 + _c283 - _c286 + _c295 + _c303, out=_num[80:81])
    numpy.add(K_phi*_c1 + K_phi*_c3 - _c306, -CALPHA_f*_c305, out=_num[81:82])
    numpy.negative(_c159, out=_num[84:85])
    numpy.multiply(-_c0, _c167, out=_num[85:86])
    numpy.multiply(_c289, 196133*I_z*V*_c184*h_roll - I_z*_c250 - _c249*m - _c251*m - _c310, out=_num[86:87])
    numpy.multiply(_c280, 196133*CALPHA_r*I_z*h_roll*m + 196133*CALPHA_r*_c12*_c184*h_roll - CALPHA_r*_c312 - _c196*_c314 - _c201 - _c215, out=_num[87:88])
    numpy.add(-K_phi*_c307*m, (196133/10000)*CALPHA_r*_c184*b*h_roll, out=_num[88:89])
    _num[92] = _c244
    numpy.multiply(_c188, _c246 + _c315*a, out=_num[93:94])
    numpy.multiply(_c189, _c237*b + _c253, out=_num[94:95])
    numpy.multiply(_c219, -_c196*_c259 + _c257 - _c286*a + _c316, out=_num[95:96])
    numpy.multiply(_c158, _c6, out=_num[99:100])
    numpy.multiply(_c188, -_c177 + _c288*a + _c315 + _c317, out=_num[100:101])
    numpy.multiply(_c189, -_c191 - _c205 + _c237 + _c248*_c75 - _c275 + _c277, out=_num[101:102])
    numpy.multiply(_c189, CALPHA_r*_c241 - CALPHA_r*_c243 - CALPHA_r*_c267 + _c270, out=_num[102:103])
    numpy.multiply(_c0, _c161 - _c271*b, out=_num[106:107])
    numpy.multiply(_c0, 2*CALPHA_f*I_z*c_phi - V*_c271 - _c264*_c90, out=_num[107:108])
    numpy.multiply(_c280, 20000*CALPHA_f*I_z*K_phi + 196133*CALPHA_f*_c184*a*b*h_roll - CALPHA_f*_c319 - _c192*_c314 - _c276*b - _c318, out=_num[108:109])
    numpy.add(-_c304*m, (196133/10000)*CALPHA_f*_c184*a*h_roll, out=_num[109:110])
    _num[113] = _c244
    numpy.multiply(_c188, _c164 + _c245 + _c262*b, out=_num[114:115])
    numpy.multiply(_c189, _c216 + _c249 + _c252 + _c320*b, out=_num[115:116])
    numpy.multiply(_c219, _c192*_c256 + _c260 - _c283*b + _c321, out=_num[116:117])
    numpy.multiply(-_c158, _c8, out=_num[120:121])
    numpy.multiply(_c188, -_c177 - _c262 - _c287*b - _c311, out=_num[121:122])
    numpy.multiply(_c189, 196133*V*_c184*b*h_roll - _c191 - _c207 - _c248*_c90 - _c320 - _c323, out=_num[122:123])
    numpy.multiply(_c189, -CALPHA_f*_c269 + 40000*CALPHA_f*_c92*eps_f*h_roll*m + 392266*CALPHA_f*a*h_roll*m + 392266*CALPHA_f*b*h_roll*m - K_phi*_c322 - _c176 + 196133*_c184*_c92*h_roll - _c242, out=_num[123:124])
    numpy.multiply(_c1, _c159, out=_num[126:127])
    numpy.multiply(_c0, _c1*_c165 + _c325 + _c327, out=_num[127:128])
    numpy.multiply(_c280, -CALPHA_f*I_z*_c195 + CALPHA_f*_c310 + CALPHA_r*I_z*_c211 + _c209*m + _c212*m, out=_num[128:129])
    numpy.multiply(_c284, _c169*_c312 - _c174*_c186 + _c297*m + _c313*_c330 + _c328 - _c329, out=_num[129:130])
    numpy.add(-196133/5000*_c330, K_phi*_c324*_c90, out=_num[130:131])
    numpy.negative(_c231, out=_num[134:135])
    numpy.multiply(-_c188, _c235, out=_num[135:136])
    numpy.multiply(-_c219, _c240, out=_num[136:137])
    numpy.multiply(_c331, 20000*CALPHA_f*CALPHA_r*_c92*b*eps_f*h_roll*m - _c299, out=_num[137:138])
    numpy.multiply(-_c158, _c7, out=_num[141:142])
    numpy.multiply(_c188, 2*CALPHA_f*I_x*_c92*m - _c274, out=_num[142:143])
    numpy.multiply(_c219, 20000*CALPHA_f*_c184*_c203*eps_f*h_roll + 20000*CALPHA_f*_c92*c_phi*m - _c279, out=_num[143:144])
    numpy.multiply(_c219, 20000*CALPHA_f*K_phi*_c92*m - CALPHA_f*_c187 - _c332, out=_num[144:145])
    numpy.multiply(_c0, 4*CALPHA_f*CALPHA_r*I_x*a*b*m - _c325, out=_num[148:149])
    numpy.multiply(_c0, -I_z*_c324*c_phi + _c232*c_phi*m + _c272*_c309, out=_num[149:150])
    numpy.multiply(_c284, _c169*_c313*_c333 + _c169*_c319 - _c171*_c186 + _c282*_c75 - _c328 + _c329, out=_num[150:151])
    numpy.add(_c300*m, -_c302*_c333, out=_num[151:152])
    numpy.multiply(-_c160, _c4, out=_num[155:156])
    numpy.multiply(_c188, -_c164*_c3 - _c172*_c234 - _c233, out=_num[156:157])
    numpy.multiply(_c219, -_c218 - _c239, out=_num[157:158])
    numpy.multiply(_c331, 196133*CALPHA_f*CALPHA_r*_c11*h_roll*m + 20000*CALPHA_f*CALPHA_r*_c92*a*eps_f*h_roll*m - CALPHA_r*_c198 - _c293 - _c298, out=_num[158:159])
    numpy.multiply(_c158, _c9, out=_num[162:163])
    numpy.multiply(_c188, _c177*_c3 + _c179*_c307 + _c273, out=_num[163:164])
    numpy.multiply(_c219, CALPHA_r*_c191 + CALPHA_r*_c207 + V*_c199*_c90 - _c195*_c196 + _c278, out=_num[164:165])
    numpy.multiply(_c219, -CALPHA_r*_c187 + _c175*_c199 + _c332, out=_num[165:166])
    numpy.negative(_c336, out=_num[169:170])
    numpy.multiply(-_c341, _c66, out=_num[170:171])
    numpy.multiply(-_c342, _c348, out=_num[171:172])
    numpy.multiply(-_c352, _c353, out=_num[172:173])
    numpy.multiply(_c354, _c66, out=_num[177:178])
    numpy.multiply(_c355, _c66, out=_num[178:179])
    numpy.multiply(_c342, _c361, out=_num[179:180])
    numpy.negative(_c363, out=_num[183:184])
    numpy.multiply(-_c365, _c66, out=_num[184:185])
    numpy.multiply(-_c366, _c373, out=_num[185:186])
    numpy.multiply(-_c342, _c379, out=_num[186:187])
    _num[190] = _c336
    numpy.multiply(_c341, _c66, out=_num[191:192])
    numpy.multiply(_c342, _c348, out=_num[192:193])
    numpy.multiply(_c352, _c353, out=_num[193:194])
    numpy.multiply(-_c354, _c66, out=_num[198:199])
    numpy.multiply(-_c355, _c66, out=_num[199:200])
    numpy.multiply(-_c342, _c361, out=_num[200:201])
    _num[204] = _c363
    numpy.multiply(_c365, _c66, out=_num[205:206])
    numpy.multiply(_c366, _c373, out=_num[206:207])
    numpy.multiply(_c342, _c379, out=_num[207:208])
    numpy.negative(_c380, out=_num[211:212])
    numpy.multiply(-_c381, _c79, out=_num[212:213])
    numpy.multiply(-_c382, _c384, out=_num[213:214])
    numpy.multiply(_c388, _c389, out=_num[214:215])
    numpy.multiply(_c390, _c79, out=_num[219:220])
    numpy.multiply(_c391, _c79, out=_num[220:221])
    numpy.multiply(-_c382, _c392, out=_num[221:222])
    numpy.negative(_c393, out=_num[225:226])
    numpy.multiply(-_c394, _c79, out=_num[226:227])
    numpy.multiply(-_c395, _c396, out=_num[227:228])
    numpy.multiply(_c382, _c397, out=_num[228:229])
    _num[232] = _c380
    numpy.multiply(_c381, _c79, out=_num[233:234])
    numpy.multiply(_c382, _c384, out=_num[234:235])
    numpy.multiply(-_c388, _c389, out=_num[235:236])
    numpy.multiply(-_c390, _c79, out=_num[240:241])
    numpy.multiply(-_c391, _c79, out=_num[241:242])
    numpy.multiply(_c382, _c392, out=_num[242:243])
    _num[246] = _c393
    numpy.multiply(_c394, _c79, out=_num[247:248])
    numpy.multiply(_c395, _c396, out=_num[248:249])
    numpy.multiply(-_c382, _c397, out=_num[249:250])
    _num = numpy.moveaxis(_num.reshape((12, 3, 7) + shape), (0, 1, 2), (-3, -2, -1))
    return _num


def impedance_matrices(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Matrices of Z(s) = M s^2 + C s + K of the coordinates and internal states [q; w]: M = diag(M, 0), C = [[C, 0], [-Gv, E]], K = [[K, Kw], [-Gq, -Gw]].

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 3, 3)
    C : numpy.ndarray, shape (..., 3, 3)
    K : numpy.ndarray, shape (..., 3, 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _c0 = V**(-1.0)
    _c1 = 2*CALPHA_f
    _c2 = _c0*_c1
    _c3 = 2*CALPHA_r
    _c4 = _c0*_c3
    _c6 = _c0*a
    _c7 = _c1*_c6
    _c8 = _c0*b
    _c9 = _c3*_c8
    _c10 = _c7 - _c9
    _c11 = a**2
    _c12 = b**2
    _c14 = h_roll*m
    _c15 = V*_c14
    _c17 = _c1 + _c3
    _c19 = _c1*eps_f
    _c20 = _c3*eps_r
    _c21 = _c19 + _c20
    _c23 = _c1*a
    _c24 = -2*CALPHA_r*b + _c23
    _M = numpy.zeros((9,) + shape)
    _M[0] = m
    _M[4] = I_z
    _M[8] = I_x
    _M = numpy.moveaxis(_M.reshape((3, 3) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((9,) + shape)
    numpy.add(_c2, _c4, out=_C[0:1])
    _C[1] = _c10
    _C[3] = _c10
    numpy.add(_c11*_c2, _c12*_c4, out=_C[4:5])
    numpy.negative(_c15, out=_C[7:8])
    _C[8] = c_phi
    _C = numpy.moveaxis(_C.reshape((3, 3) + shape), (0, 1), (-2, -1))
    _K = numpy.zeros((9,) + shape)
    numpy.negative(_c17, out=_K[1:2])
    numpy.negative(_c21, out=_K[2:3])
    numpy.negative(_c24, out=_K[4:5])
    numpy.add(-_c19*a, 2*CALPHA_r*b*eps_r, out=_K[5:6])
    numpy.add(K_phi, -196133/20000*_c14, out=_K[8:9])
    _K = numpy.moveaxis(_K.reshape((3, 3) + shape), (0, 1), (-2, -1))
    return _M, _C, _K


def impedance_input_matrices(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Input matrices [B0; Hu] and [B1; Hd] of the coordinates and internal states [q; w].

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 3, 3)
    B1 : numpy.ndarray, shape (..., 3, 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _c1 = 2*CALPHA_f
    _B0 = numpy.zeros((9,) + shape)
    _B0[0] = _c1
    _B0[1] = 1
    numpy.multiply(_c1, a, out=_B0[3:4])
    _B0[5] = 1
    _B0 = numpy.moveaxis(_B0.reshape((3, 3) + shape), (0, 1), (-2, -1))
    _B1 = numpy.zeros((9,) + shape)
    _B1 = numpy.moveaxis(_B1.reshape((3, 3) + shape), (0, 1), (-2, -1))
    return _B0, _B1


def output_maps(*, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Output maps of y = Cq x + Cv x' + Ca x'' + Du u + Dd u' over x = [q; w] (used for the transfer functions).

    Parameters
    ----------
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
    V : float or array_like, default 20.0
        forward speed, constant [m/s]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Cq : numpy.ndarray, shape (..., 12, 3)
    Cv : numpy.ndarray, shape (..., 12, 3)
    Ca : numpy.ndarray, shape (..., 12, 3)
    Du : numpy.ndarray, shape (..., 12, 3)
    Dd : numpy.ndarray, shape (..., 12, 3)
    """
    m = numpy.asarray(m, dtype=float)
    I_z = numpy.asarray(I_z, dtype=float)
    I_x = numpy.asarray(I_x, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track_f = numpy.asarray(track_f, dtype=float)
    track_r = numpy.asarray(track_r, dtype=float)
    h_rf = numpy.asarray(h_rf, dtype=float)
    h_rr = numpy.asarray(h_rr, dtype=float)
    h_roll = numpy.asarray(h_roll, dtype=float)
    K_phi = numpy.asarray(K_phi, dtype=float)
    roll_share_f = numpy.asarray(roll_share_f, dtype=float)
    c_phi = numpy.asarray(c_phi, dtype=float)
    eps_f = numpy.asarray(eps_f, dtype=float)
    eps_r = numpy.asarray(eps_r, dtype=float)
    a_x = numpy.asarray(a_x, dtype=float)
    q_aero = numpy.asarray(q_aero, dtype=float)
    CALPHA_f = numpy.asarray(CALPHA_f, dtype=float)
    CALPHA_r = numpy.asarray(CALPHA_r, dtype=float)
    UMAX_f = numpy.asarray(UMAX_f, dtype=float)
    UMIN_f = numpy.asarray(UMIN_f, dtype=float)
    UMAX_r = numpy.asarray(UMAX_r, dtype=float)
    UMIN_r = numpy.asarray(UMIN_r, dtype=float)
    V = numpy.asarray(V, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m), numpy.shape(I_z), numpy.shape(I_x), numpy.shape(a), numpy.shape(b), numpy.shape(track_f), numpy.shape(track_r), numpy.shape(h_rf), numpy.shape(h_rr), numpy.shape(h_roll), numpy.shape(K_phi), numpy.shape(roll_share_f), numpy.shape(c_phi), numpy.shape(eps_f), numpy.shape(eps_r), numpy.shape(a_x), numpy.shape(q_aero), numpy.shape(CALPHA_f), numpy.shape(CALPHA_r), numpy.shape(UMAX_f), numpy.shape(UMIN_f), numpy.shape(UMAX_r), numpy.shape(UMIN_r), numpy.shape(V))
    _c0 = V**(-1.0)
    _c1 = 2*CALPHA_f
    _c2 = _c0*_c1
    _c3 = 2*CALPHA_r
    _c4 = _c0*_c3
    _c6 = _c0*a
    _c7 = _c1*_c6
    _c8 = _c0*b
    _c60 = track_f**(-1.0)
    _c61 = K_phi*roll_share_f
    _c62 = _c60*_c61
    _c64 = a*track_f
    _c65 = b*track_f
    _c66 = (_c64 + _c65)**(-1.0)
    _c67 = h_rf*m
    _c68 = V*b
    _c69 = _c67*_c68
    _c70 = _c66*_c69
    _c72 = track_r**(-1.0)
    _c75 = a*m
    _c76 = _c75*h_rr
    _c77 = a*track_r
    _c78 = b*track_r
    _c79 = (_c77 + _c78)**(-1.0)
    _c80 = V*_c79
    _c81 = _c76*_c80
    _c113 = _c61*_c72
    _c130 = -K_phi*_c72 + _c113
    _Cq = numpy.zeros((36,) + shape)
    _Cq[1] = -1
    _Cq[8] = 1
    _Cq[13] = -1
    numpy.negative(eps_f, out=_Cq[14:15])
    _Cq[16] = -1
    numpy.negative(eps_r, out=_Cq[17:18])
    _Cq[19] = _c1
    numpy.multiply(_c1, eps_f, out=_Cq[20:21])
    _Cq[22] = _c3
    numpy.multiply(_c3, eps_r, out=_Cq[23:24])
    numpy.negative(_c62, out=_Cq[26:27])
    _Cq[29] = _c62
    _Cq[32] = _c130
    numpy.negative(_c130, out=_Cq[35:36])
    _Cq = numpy.moveaxis(_Cq.reshape((12, 3) + shape), (0, 1), (-2, -1))
    _Cv = numpy.zeros((36,) + shape)
    _Cv[0] = _c0
    _Cv[4] = 1
    _Cv[12] = _c0
    _Cv[13] = _c6
    _Cv[15] = _c0
    numpy.negative(_c8, out=_Cv[16:17])
    numpy.negative(_c2, out=_Cv[18:19])
    numpy.negative(_c7, out=_Cv[19:20])
    numpy.negative(_c4, out=_Cv[21:22])
    numpy.multiply(_c3, _c8, out=_Cv[22:23])
    numpy.negative(_c70, out=_Cv[25:26])
    _Cv[28] = _c70
    numpy.negative(_c81, out=_Cv[31:32])
    _Cv[34] = _c81
    _Cv = numpy.moveaxis(_Cv.reshape((12, 3) + shape), (0, 1), (-2, -1))
    _Ca = numpy.zeros((36,) + shape)
    _Ca[9] = 1
    _Ca = numpy.moveaxis(_Ca.reshape((12, 3) + shape), (0, 1), (-2, -1))
    _Du = numpy.zeros((36,) + shape)
    _Du[12] = -1
    _Du[18] = _c1
    _Du = numpy.moveaxis(_Du.reshape((12, 3) + shape), (0, 1), (-2, -1))
    _Dd = numpy.zeros((36,) + shape)
    _Dd = numpy.moveaxis(_Dd.reshape((12, 3) + shape), (0, 1), (-2, -1))
    return _Cq, _Cv, _Ca, _Du, _Dd



def static_residual(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'four_wheel' has its static equilibrium in closed form, so it has no static_residual; call static_equilibrium() for the operating point.")


def static_jacobian(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'four_wheel' has its static equilibrium in closed form, so it has no static_jacobian; call static_equilibrium() for the operating point.")


def rhs_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m = params[_i, 0]
        I_z = params[_i, 1]
        I_x = params[_i, 2]
        a = params[_i, 3]
        b = params[_i, 4]
        track_f = params[_i, 5]
        track_r = params[_i, 6]
        h_rf = params[_i, 7]
        h_rr = params[_i, 8]
        h_roll = params[_i, 9]
        K_phi = params[_i, 10]
        roll_share_f = params[_i, 11]
        c_phi = params[_i, 12]
        eps_f = params[_i, 13]
        eps_r = params[_i, 14]
        a_x = params[_i, 15]
        q_aero = params[_i, 16]
        CALPHA_f = params[_i, 17]
        CALPHA_r = params[_i, 18]
        UMAX_f = params[_i, 19]
        UMIN_f = params[_i, 20]
        UMAX_r = params[_i, 21]
        UMIN_r = params[_i, 22]
        V = params[_i, 23]
        psi = state[_i, 1]
        phi = state[_i, 2]
        y__dot = state[_i, 3]
        psi__dot = state[_i, 4]
        phi__dot = state[_i, 5]
        delta = inputs[_i, 0]
        F_y = inputs[_i, 1]
        M_z = inputs[_i, 2]
        _c0 = 1/V
        _c8 = _c0*b
        _c11 = a**2
        _c12 = b**2
        _c14 = h_roll*m
        _c28 = 1/m
        _c36 = 1/I_z
        _c43 = 1/I_x
        _c60 = 1/track_f
        _c61 = K_phi*roll_share_f
        _c62 = _c60*_c61
        _c64 = a*track_f
        _c65 = b*track_f
        _c66 = 1/(_c64 + _c65)
        _c67 = h_rf*m
        _c68 = V*b
        _c69 = _c67*_c68
        _c70 = _c66*_c69
        _c72 = 1/track_r
        _c75 = a*m
        _c76 = _c75*h_rr
        _c77 = a*track_r
        _c78 = b*track_r
        _c79 = 1/(_c77 + _c78)
        _c80 = V*_c79
        _c81 = _c76*_c80
        _c84 = -_c0*y__dot + psi
        _c85 = _c0*a*psi__dot - _c84 - delta - eps_f*phi
        _c86 = 40000*a
        _c87 = 40000*b
        _c88 = 1/(_c86 + _c87)
        _c89 = 196133*_c88
        _c90 = b*m
        _c91 = 1/(2*a + 2*b)
        _c92 = V**2
        _c93 = _c92*q_aero
        _c94 = _c91*_c93
        _c95 = _c91*a_x
        _c96 = _c67*_c95
        _c97 = _c14*_c95
        _c98 = 4*a
        _c99 = _c98*b
        _c100 = a_x/(2*_c11 + 2*_c12 + _c99)
        _c101 = _c75*h_rf
        _c102 = _c100*_c101
        _c103 = _c100*_c76
        _c104 = _c62*phi + _c70*psi__dot
        _c105 = _c102 - _c103 + _c104 + _c89*_c90 + _c94*b - _c96 - _c97
        _c106 = (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7)*(math.copysign(1.0, CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))) != 0))
        _c107 = -_c102 + _c103 + _c96 + _c97
        _c108 = -_c104 - _c107 + 196133*_c88*b*m + _c91*_c92*b*q_aero
        _c109 = (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7)*(math.copysign(1.0, CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))) != 0))
        _c110 = -_c8*psi__dot - _c84 - eps_r*phi
        _c111 = K_phi*phi
        _c112 = _c111*_c72
        _c113 = _c61*_c72
        _c114 = _c113*phi
        _c115 = _c81*psi__dot
        _c116 = _c107 + _c75*_c89 + _c94*a
        _c117 = _c112 - _c114 + _c115 + _c116
        _c118 = (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7)*(math.copysign(1.0, CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))) != 0))
        _c119 = -_c112 + _c114 - _c115 + _c116
        _c120 = (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7)*(math.copysign(1.0, CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))) != 0))
        _c121 = _c28*(F_y + _c106 + _c109 + _c118 + _c120)
        out[_i, 0] = y__dot
        out[_i, 1] = psi__dot
        out[_i, 2] = phi__dot
        out[_i, 3] = _c121
        out[_i, 4] = _c36*(M_z + _c106*a + _c109*a - _c118*b - _c120*b)
        out[_i, 5] = _c43*(V*h_roll*m*psi__dot - _c111 - c_phi*phi__dot + (196133/20000)*h_roll*m*phi)


def rhs_jacobian_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs_jacobian of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m = params[_i, 0]
        I_z = params[_i, 1]
        I_x = params[_i, 2]
        a = params[_i, 3]
        b = params[_i, 4]
        track_f = params[_i, 5]
        track_r = params[_i, 6]
        h_rf = params[_i, 7]
        h_rr = params[_i, 8]
        h_roll = params[_i, 9]
        K_phi = params[_i, 10]
        roll_share_f = params[_i, 11]
        c_phi = params[_i, 12]
        eps_f = params[_i, 13]
        eps_r = params[_i, 14]
        a_x = params[_i, 15]
        q_aero = params[_i, 16]
        CALPHA_f = params[_i, 17]
        CALPHA_r = params[_i, 18]
        UMAX_f = params[_i, 19]
        UMIN_f = params[_i, 20]
        UMAX_r = params[_i, 21]
        UMIN_r = params[_i, 22]
        V = params[_i, 23]
        psi = state[_i, 1]
        phi = state[_i, 2]
        y__dot = state[_i, 3]
        psi__dot = state[_i, 4]
        delta = inputs[_i, 0]
        _c0 = 1/V
        _c6 = _c0*a
        _c8 = _c0*b
        _c11 = a**2
        _c12 = b**2
        _c14 = h_roll*m
        _c15 = V*_c14
        _c27 = K_phi - 196133/20000*_c14
        _c28 = 1/m
        _c36 = 1/I_z
        _c43 = 1/I_x
        _c47 = _c15*_c43
        _c48 = -_c43*c_phi
        _c60 = 1/track_f
        _c61 = K_phi*roll_share_f
        _c62 = _c60*_c61
        _c64 = a*track_f
        _c65 = b*track_f
        _c66 = 1/(_c64 + _c65)
        _c67 = h_rf*m
        _c68 = V*b
        _c69 = _c67*_c68
        _c70 = _c66*_c69
        _c72 = 1/track_r
        _c75 = a*m
        _c76 = _c75*h_rr
        _c77 = a*track_r
        _c78 = b*track_r
        _c79 = 1/(_c77 + _c78)
        _c80 = V*_c79
        _c81 = _c76*_c80
        _c84 = -_c0*y__dot + psi
        _c85 = _c0*a*psi__dot - _c84 - delta - eps_f*phi
        _c86 = 40000*a
        _c87 = 40000*b
        _c88 = 1/(_c86 + _c87)
        _c89 = 196133*_c88
        _c90 = b*m
        _c91 = 1/(2*a + 2*b)
        _c92 = V**2
        _c93 = _c92*q_aero
        _c94 = _c91*_c93
        _c95 = _c91*a_x
        _c96 = _c67*_c95
        _c97 = _c14*_c95
        _c98 = 4*a
        _c99 = _c98*b
        _c100 = a_x/(2*_c11 + 2*_c12 + _c99)
        _c101 = _c75*h_rf
        _c102 = _c100*_c101
        _c103 = _c100*_c76
        _c104 = _c62*phi + _c70*psi__dot
        _c105 = _c102 - _c103 + _c104 + _c89*_c90 + _c94*b - _c96 - _c97
        _c107 = -_c102 + _c103 + _c96 + _c97
        _c108 = -_c104 - _c107 + 196133*_c88*b*m + _c91*_c92*b*q_aero
        _c110 = -_c8*psi__dot - _c84 - eps_r*phi
        _c111 = K_phi*phi
        _c112 = _c111*_c72
        _c113 = _c61*_c72
        _c114 = _c113*phi
        _c115 = _c81*psi__dot
        _c116 = _c107 + _c75*_c89 + _c94*a
        _c117 = _c112 - _c114 + _c115 + _c116
        _c119 = -_c112 + _c114 - _c115 + _c116
        _c122 = (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*(3*CALPHA_f*(UMAX_f - UMIN_f)*(-1/2*(math.tan(_c85)**2 + 1)*(0.0 if abs(math.tan(_c85)) - 1 == 0 else math.copysign(1, abs(math.tan(_c85)) - 1))*(0.0 if math.tan(_c85) == 0 else math.copysign(1, math.tan(_c85))) + (1/2)*(math.tan(_c85)**2 + 1)*(0.0 if math.tan(_c85) == 0 else math.copysign(1, math.tan(_c85))))*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))**2*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7)) + CALPHA_f*(math.tan(_c85)**2 + 1)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7)))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7)*(3.0 * (1.0 - min(abs(CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))), 1.0)) ** 2) + (UMAX_f - UMIN_f)*(-1/2*(math.tan(_c85)**2 + 1)*(0.0 if abs(math.tan(_c85)) - 1 == 0 else math.copysign(1, abs(math.tan(_c85)) - 1))*(0.0 if math.tan(_c85) == 0 else math.copysign(1, math.tan(_c85))) + (1/2)*(math.tan(_c85)**2 + 1)*(0.0 if math.tan(_c85) == 0 else math.copysign(1, math.tan(_c85))))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7)*(math.copysign(1.0, CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))) != 0))
        _c123 = (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*(3*CALPHA_f*(UMAX_f - UMIN_f)*(-1/2*(math.tan(_c85)**2 + 1)*(0.0 if abs(math.tan(_c85)) - 1 == 0 else math.copysign(1, abs(math.tan(_c85)) - 1))*(0.0 if math.tan(_c85) == 0 else math.copysign(1, math.tan(_c85))) + (1/2)*(math.tan(_c85)**2 + 1)*(0.0 if math.tan(_c85) == 0 else math.copysign(1, math.tan(_c85))))*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))**2*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7)) + CALPHA_f*(math.tan(_c85)**2 + 1)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7)))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7)*(3.0 * (1.0 - min(abs(CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))), 1.0)) ** 2) + (UMAX_f - UMIN_f)*(-1/2*(math.tan(_c85)**2 + 1)*(0.0 if abs(math.tan(_c85)) - 1 == 0 else math.copysign(1, abs(math.tan(_c85)) - 1))*(0.0 if math.tan(_c85) == 0 else math.copysign(1, math.tan(_c85))) + (1/2)*(math.tan(_c85)**2 + 1)*(0.0 if math.tan(_c85) == 0 else math.copysign(1, math.tan(_c85))))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7)*(math.copysign(1.0, CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))) != 0))
        _c124 = (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*(3*CALPHA_r*(UMAX_r - UMIN_r)*(-1/2*(math.tan(_c110)**2 + 1)*(0.0 if abs(math.tan(_c110)) - 1 == 0 else math.copysign(1, abs(math.tan(_c110)) - 1))*(0.0 if math.tan(_c110) == 0 else math.copysign(1, math.tan(_c110))) + (1/2)*(math.tan(_c110)**2 + 1)*(0.0 if math.tan(_c110) == 0 else math.copysign(1, math.tan(_c110))))*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))**2*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7)) + CALPHA_r*(math.tan(_c110)**2 + 1)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7)))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7)*(3.0 * (1.0 - min(abs(CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))), 1.0)) ** 2) + (UMAX_r - UMIN_r)*(-1/2*(math.tan(_c110)**2 + 1)*(0.0 if abs(math.tan(_c110)) - 1 == 0 else math.copysign(1, abs(math.tan(_c110)) - 1))*(0.0 if math.tan(_c110) == 0 else math.copysign(1, math.tan(_c110))) + (1/2)*(math.tan(_c110)**2 + 1)*(0.0 if math.tan(_c110) == 0 else math.copysign(1, math.tan(_c110))))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7)*(math.copysign(1.0, CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))) != 0))
        _c125 = (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*(3*CALPHA_r*(UMAX_r - UMIN_r)*(-1/2*(math.tan(_c110)**2 + 1)*(0.0 if abs(math.tan(_c110)) - 1 == 0 else math.copysign(1, abs(math.tan(_c110)) - 1))*(0.0 if math.tan(_c110) == 0 else math.copysign(1, math.tan(_c110))) + (1/2)*(math.tan(_c110)**2 + 1)*(0.0 if math.tan(_c110) == 0 else math.copysign(1, math.tan(_c110))))*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))**2*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7)) + CALPHA_r*(math.tan(_c110)**2 + 1)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7)))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7)*(3.0 * (1.0 - min(abs(CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))), 1.0)) ** 2) + (UMAX_r - UMIN_r)*(-1/2*(math.tan(_c110)**2 + 1)*(0.0 if abs(math.tan(_c110)) - 1 == 0 else math.copysign(1, abs(math.tan(_c110)) - 1))*(0.0 if math.tan(_c110) == 0 else math.copysign(1, math.tan(_c110))) + (1/2)*(math.tan(_c110)**2 + 1)*(0.0 if math.tan(_c110) == 0 else math.copysign(1, math.tan(_c110))))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7)*(math.copysign(1.0, CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))) != 0))
        _c126 = _c122*eps_f
        _c127 = (-CALPHA_f*(-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*math.tan(_c85)*(3.0 * (1.0 - min(abs(CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))), 1.0)) ** 2)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7)) + (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*(math.copysign(1.0, CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))) != 0)))*((1/2)*(0.0 if _c105 - 1.0e-6 == 0 else math.copysign(1, _c105 - 1.0e-6)) + 1/2)
        _c128 = (-CALPHA_f*(-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*math.tan(_c85)*(3.0 * (1.0 - min(abs(CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))), 1.0)) ** 2)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7)) + (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*(math.copysign(1.0, CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))) != 0)))*((1/2)*(0.0 if _c108 - 1.0e-6 == 0 else math.copysign(1, _c108 - 1.0e-6)) + 1/2)
        _c129 = _c123*eps_f + _c128*_c62
        _c130 = -K_phi*_c72 + _c113
        _c131 = -_c130
        _c132 = (-CALPHA_r*(-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*math.tan(_c110)*(3.0 * (1.0 - min(abs(CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))), 1.0)) ** 2)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7)) + (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*(math.copysign(1.0, CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))) != 0)))*((1/2)*(0.0 if _c117 - 1.0e-6 == 0 else math.copysign(1, _c117 - 1.0e-6)) + 1/2)
        _c133 = _c124*eps_r - _c131*_c132
        _c134 = (-CALPHA_r*(-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*math.tan(_c110)*(3.0 * (1.0 - min(abs(CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))), 1.0)) ** 2)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7)) + (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*(math.copysign(1.0, CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))) != 0)))*((1/2)*(0.0 if _c119 - 1.0e-6 == 0 else math.copysign(1, _c119 - 1.0e-6)) + 1/2)
        _c135 = _c125*eps_r - _c130*_c134
        _c136 = _c128*_c70
        _c137 = _c134*_c81
        _c138 = _c122*_c6
        _c139 = _c127*_c70 + _c138
        _c140 = -_c124*_c8
        _c141 = _c132*_c81 + _c140
        _c142 = _c125*_c8
        _c143 = _c123*_c6 - _c142
        out[_i, 0, 3] = 1
        out[_i, 1, 4] = 1
        out[_i, 2, 5] = 1
        out[_i, 3, 1] = _c28*(-_c122 - _c123 - _c124 - _c125)
        out[_i, 3, 2] = _c28*(K_phi*_c127*_c60*roll_share_f - _c126 - _c129 - _c133 - _c135)
        out[_i, 3, 3] = _c28*(_c0*_c122 + _c0*_c123 + _c0*_c124 + _c0*_c125)
        out[_i, 3, 4] = _c28*(-_c136 - _c137 + _c139 + _c141 + _c143)
        out[_i, 4, 1] = _c36*(-_c122*a - _c123*a + _c124*b + _c125*b)
        out[_i, 4, 2] = _c36*(-_c129*a + _c133*b + _c135*b + a*(-_c126 + _c127*_c62))
        out[_i, 4, 3] = _c36*(_c138 + _c140 + _c143)
        out[_i, 4, 4] = _c36*(_c139*a - _c141*b + a*(_c0*_c123*a - _c136) - b*(-_c137 - _c142))
        out[_i, 5, 2] = -_c27*_c43
        out[_i, 5, 4] = _c47
        out[_i, 5, 5] = _c48


def outputs_kernel(state, inputs, input_rates, params, out):
    """Row by row, outputs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m = params[_i, 0]
        a = params[_i, 3]
        b = params[_i, 4]
        track_f = params[_i, 5]
        track_r = params[_i, 6]
        h_rf = params[_i, 7]
        h_rr = params[_i, 8]
        h_roll = params[_i, 9]
        K_phi = params[_i, 10]
        roll_share_f = params[_i, 11]
        eps_f = params[_i, 13]
        eps_r = params[_i, 14]
        a_x = params[_i, 15]
        q_aero = params[_i, 16]
        CALPHA_f = params[_i, 17]
        CALPHA_r = params[_i, 18]
        UMAX_f = params[_i, 19]
        UMIN_f = params[_i, 20]
        UMAX_r = params[_i, 21]
        UMIN_r = params[_i, 22]
        V = params[_i, 23]
        psi = state[_i, 1]
        phi = state[_i, 2]
        y__dot = state[_i, 3]
        psi__dot = state[_i, 4]
        delta = inputs[_i, 0]
        F_y = inputs[_i, 1]
        _c0 = 1/V
        _c8 = _c0*b
        _c11 = a**2
        _c12 = b**2
        _c14 = h_roll*m
        _c28 = 1/m
        _c60 = 1/track_f
        _c61 = K_phi*roll_share_f
        _c62 = _c60*_c61
        _c64 = a*track_f
        _c65 = b*track_f
        _c66 = 1/(_c64 + _c65)
        _c67 = h_rf*m
        _c68 = V*b
        _c69 = _c67*_c68
        _c70 = _c66*_c69
        _c72 = 1/track_r
        _c75 = a*m
        _c76 = _c75*h_rr
        _c77 = a*track_r
        _c78 = b*track_r
        _c79 = 1/(_c77 + _c78)
        _c80 = V*_c79
        _c81 = _c76*_c80
        _c84 = -_c0*y__dot + psi
        _c85 = _c0*a*psi__dot - _c84 - delta - eps_f*phi
        _c86 = 40000*a
        _c87 = 40000*b
        _c88 = 1/(_c86 + _c87)
        _c89 = 196133*_c88
        _c90 = b*m
        _c91 = 1/(2*a + 2*b)
        _c92 = V**2
        _c93 = _c92*q_aero
        _c94 = _c91*_c93
        _c95 = _c91*a_x
        _c96 = _c67*_c95
        _c97 = _c14*_c95
        _c98 = 4*a
        _c99 = _c98*b
        _c100 = a_x/(2*_c11 + 2*_c12 + _c99)
        _c101 = _c75*h_rf
        _c102 = _c100*_c101
        _c103 = _c100*_c76
        _c104 = _c62*phi + _c70*psi__dot
        _c105 = _c102 - _c103 + _c104 + _c89*_c90 + _c94*b - _c96 - _c97
        _c106 = (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7)*(math.copysign(1.0, CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c105 + (1/2)*abs(_c105 - 1.0e-6) + 5.0e-7))) != 0))
        _c107 = -_c102 + _c103 + _c96 + _c97
        _c108 = -_c104 - _c107 + 196133*_c88*b*m + _c91*_c92*b*q_aero
        _c109 = (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7)*(math.copysign(1.0, CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c108 + (1/2)*abs(_c108 - 1.0e-6) + 5.0e-7))) != 0))
        _c110 = -_c8*psi__dot - _c84 - eps_r*phi
        _c111 = K_phi*phi
        _c112 = _c111*_c72
        _c113 = _c61*_c72
        _c114 = _c113*phi
        _c115 = _c81*psi__dot
        _c116 = _c107 + _c75*_c89 + _c94*a
        _c117 = _c112 - _c114 + _c115 + _c116
        _c118 = (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7)*(math.copysign(1.0, CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c117 + (1/2)*abs(_c117 - 1.0e-6) + 5.0e-7))) != 0))
        _c119 = -_c112 + _c114 - _c115 + _c116
        _c120 = (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7)*(math.copysign(1.0, CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c119 + (1/2)*abs(_c119 - 1.0e-6) + 5.0e-7))) != 0))
        _c121 = _c28*(F_y + _c106 + _c109 + _c118 + _c120)
        _c144 = 1/(a + b)
        _c145 = _c60*(_c144*_c69*psi__dot + _c61*phi)
        _c146 = (1/2)*_c144
        _c147 = _c144*a
        _c148 = _c146*a_x*m*(_c147*(-h_rf + h_rr) + h_rf + h_roll)
        _c149 = (196133/40000)*_c144*_c90 + _c146*_c93*b - _c148
        _c150 = _c145 + _c149
        _c151 = -_c145 + _c149
        _c152 = _c147*m
        _c153 = V*h_rr
        _c154 = _c72*(_c111*(1 - roll_share_f) + _c152*_c153*psi__dot)
        _c155 = (1/2)*_c147*_c93 + _c148 + (196133/40000)*_c152
        _c156 = _c154 + _c155
        _c157 = -_c154 + _c155
        out[_i, 0] = -_c84
        out[_i, 1] = psi__dot
        out[_i, 2] = phi
        out[_i, 3] = _c121
        out[_i, 4] = _c85
        out[_i, 5] = _c110
        out[_i, 6] = (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c150 + (1/2)*abs(_c150 - 1.0e-6) + 5.0e-7)*(math.copysign(1.0, CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c150 + (1/2)*abs(_c150 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c150 + (1/2)*abs(_c150 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c150 + (1/2)*abs(_c150 - 1.0e-6) + 5.0e-7))) != 0)) + (-UMAX_f + (UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c151 + (1/2)*abs(_c151 - 1.0e-6) + 5.0e-7)*(math.copysign(1.0, CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c151 + (1/2)*abs(_c151 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c151 + (1/2)*abs(_c151 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_f*math.tan(_c85)/((3*UMAX_f - 3*(UMAX_f - UMIN_f)*(-1/2*abs(abs(math.tan(_c85)) - 1) + (1/2)*abs(math.tan(_c85)) + 1/2))*((1/2)*_c151 + (1/2)*abs(_c151 - 1.0e-6) + 5.0e-7))) != 0))
        out[_i, 7] = (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c156 + (1/2)*abs(_c156 - 1.0e-6) + 5.0e-7)*(math.copysign(1.0, CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c156 + (1/2)*abs(_c156 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c156 + (1/2)*abs(_c156 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c156 + (1/2)*abs(_c156 - 1.0e-6) + 5.0e-7))) != 0)) + (-UMAX_r + (UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c157 + (1/2)*abs(_c157 - 1.0e-6) + 5.0e-7)*(math.copysign(1.0, CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c157 + (1/2)*abs(_c157 - 1.0e-6) + 5.0e-7))) * (1.0 - (1.0 - min(abs(CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c157 + (1/2)*abs(_c157 - 1.0e-6) + 5.0e-7))), 1.0)) ** 3) * ((CALPHA_r*math.tan(_c110)/((3*UMAX_r - 3*(UMAX_r - UMIN_r)*(-1/2*abs(abs(math.tan(_c110)) - 1) + (1/2)*abs(math.tan(_c110)) + 1/2))*((1/2)*_c157 + (1/2)*abs(_c157 - 1.0e-6) + 5.0e-7))) != 0))
        out[_i, 8] = _c151
        out[_i, 9] = _c150
        out[_i, 10] = _c157
        out[_i, 11] = _c156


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
        I_x = params[2, _i]
        a = params[3, _i]
        b = params[4, _i]
        h_roll = params[9, _i]
        K_phi = params[10, _i]
        c_phi = params[12, _i]
        eps_f = params[13, _i]
        eps_r = params[14, _i]
        CALPHA_f = params[17, _i]
        CALPHA_r = params[18, _i]
        V = params[23, _i]
        _c0 = 1/V
        _c1 = 2*CALPHA_f
        _c3 = 2*CALPHA_r
        _c11 = a**2
        _c12 = b**2
        _c14 = h_roll*m
        _c15 = V*_c14
        _c17 = _c1 + _c3
        _c18 = -_c17
        _c19 = _c1*eps_f
        _c20 = _c3*eps_r
        _c21 = _c19 + _c20
        _c22 = -_c21
        _c23 = _c1*a
        _c24 = -2*CALPHA_r*b + _c23
        _c25 = -_c24
        _c26 = 2*CALPHA_r*b*eps_r - _c19*a
        _c28 = 1/m
        _c29 = _c18*_c28
        _c30 = -_c29
        _c31 = -_c22*_c28
        _c32 = _c17*_c28
        _c33 = -_c0*_c32
        _c34 = _c0*_c24
        _c35 = -_c28*_c34
        _c36 = 1/I_z
        _c37 = -_c25*_c36
        _c38 = -_c26*_c36
        _c39 = -_c34*_c36
        _c40 = _c1*_c11
        _c41 = _c12*_c3
        _c42 = -_c0*_c36*(_c40 + _c41)
        _c43 = 1/I_x
        _c44 = 20000*K_phi
        _c45 = 196133*_c14
        _c46 = -1/20000*_c43*(_c44 - _c45)
        _c47 = _c15*_c43
        _c48 = -_c43*c_phi
        out[_i, 0, 3] = 1
        out[_i, 1, 4] = 1
        out[_i, 2, 5] = 1
        out[_i, 3, 1] = _c30
        out[_i, 3, 2] = _c31
        out[_i, 3, 3] = _c33
        out[_i, 3, 4] = _c35
        out[_i, 4, 1] = _c37
        out[_i, 4, 2] = _c38
        out[_i, 4, 3] = _c39
        out[_i, 4, 4] = _c42
        out[_i, 5, 2] = _c46
        out[_i, 5, 4] = _c47
        out[_i, 5, 5] = _c48
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 0, 2] = 0.0
            out[_i, 0, 4] = 0.0
            out[_i, 0, 5] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 1, 2] = 0.0
            out[_i, 1, 3] = 0.0
            out[_i, 1, 5] = 0.0
            out[_i, 2, 0] = 0.0
            out[_i, 2, 1] = 0.0
            out[_i, 2, 2] = 0.0
            out[_i, 2, 3] = 0.0
            out[_i, 2, 4] = 0.0
            out[_i, 3, 0] = 0.0
            out[_i, 3, 5] = 0.0
            out[_i, 4, 0] = 0.0
            out[_i, 4, 5] = 0.0
            out[_i, 5, 0] = 0.0
            out[_i, 5, 1] = 0.0
            out[_i, 5, 3] = 0.0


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
        a = params[3, _i]
        CALPHA_f = params[17, _i]
        _c1 = 2*CALPHA_f
        _c23 = _c1*a
        _c28 = 1/m
        _c36 = 1/I_z
        _c49 = _c1*_c28
        _c50 = _c23*_c36
        out[_i, 3, 0] = _c49
        out[_i, 3, 1] = _c28
        out[_i, 4, 0] = _c50
        out[_i, 4, 2] = _c36
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 0, 2] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 1, 2] = 0.0
            out[_i, 2, 0] = 0.0
            out[_i, 2, 1] = 0.0
            out[_i, 2, 2] = 0.0
            out[_i, 3, 2] = 0.0
            out[_i, 4, 1] = 0.0
            out[_i, 5, 0] = 0.0
            out[_i, 5, 1] = 0.0
            out[_i, 5, 2] = 0.0


def output_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, output_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m = params[0, _i]
        a = params[3, _i]
        b = params[4, _i]
        track_f = params[5, _i]
        track_r = params[6, _i]
        h_rf = params[7, _i]
        h_rr = params[8, _i]
        K_phi = params[10, _i]
        roll_share_f = params[11, _i]
        eps_f = params[13, _i]
        eps_r = params[14, _i]
        CALPHA_f = params[17, _i]
        CALPHA_r = params[18, _i]
        V = params[23, _i]
        _c0 = 1/V
        _c1 = 2*CALPHA_f
        _c2 = _c0*_c1
        _c3 = 2*CALPHA_r
        _c4 = _c0*_c3
        _c6 = _c0*a
        _c7 = _c1*_c6
        _c8 = _c0*b
        _c9 = _c3*_c8
        _c17 = _c1 + _c3
        _c18 = -_c17
        _c19 = _c1*eps_f
        _c20 = _c3*eps_r
        _c21 = _c19 + _c20
        _c23 = _c1*a
        _c24 = -2*CALPHA_r*b + _c23
        _c25 = -_c24
        _c28 = 1/m
        _c29 = _c18*_c28
        _c32 = _c17*_c28
        _c51 = _c21*_c28
        _c52 = _c0*_c29
        _c53 = _c0*_c25*_c28
        _c54 = -eps_f
        _c55 = -eps_r
        _c56 = -_c8
        _c57 = -_c2
        _c58 = -_c7
        _c59 = -_c4
        _c60 = 1/track_f
        _c61 = K_phi*roll_share_f
        _c62 = _c60*_c61
        _c63 = -_c62
        _c64 = a*track_f
        _c65 = b*track_f
        _c66 = 1/(_c64 + _c65)
        _c67 = h_rf*m
        _c68 = V*b
        _c69 = _c67*_c68
        _c70 = _c66*_c69
        _c71 = -_c70
        _c72 = 1/track_r
        _c73 = -K_phi + _c61
        _c74 = _c72*_c73
        _c75 = a*m
        _c76 = _c75*h_rr
        _c77 = a*track_r
        _c78 = b*track_r
        _c79 = 1/(_c77 + _c78)
        _c80 = V*_c79
        _c81 = _c76*_c80
        _c82 = -_c81
        _c83 = -_c72*_c73
        out[_i, 0, 1] = -1
        out[_i, 0, 3] = _c0
        out[_i, 1, 4] = 1
        out[_i, 2, 2] = 1
        out[_i, 3, 1] = _c32
        out[_i, 3, 2] = _c51
        out[_i, 3, 3] = _c52
        out[_i, 3, 4] = _c53
        out[_i, 4, 1] = -1
        out[_i, 4, 2] = _c54
        out[_i, 4, 3] = _c0
        out[_i, 4, 4] = _c6
        out[_i, 5, 1] = -1
        out[_i, 5, 2] = _c55
        out[_i, 5, 3] = _c0
        out[_i, 5, 4] = _c56
        out[_i, 6, 1] = _c1
        out[_i, 6, 2] = _c19
        out[_i, 6, 3] = _c57
        out[_i, 6, 4] = _c58
        out[_i, 7, 1] = _c3
        out[_i, 7, 2] = _c20
        out[_i, 7, 3] = _c59
        out[_i, 7, 4] = _c9
        out[_i, 8, 2] = _c63
        out[_i, 8, 4] = _c71
        out[_i, 9, 2] = _c62
        out[_i, 9, 4] = _c70
        out[_i, 10, 2] = _c74
        out[_i, 10, 4] = _c82
        out[_i, 11, 2] = _c83
        out[_i, 11, 4] = _c81
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 2] = 0.0
            out[_i, 0, 4] = 0.0
            out[_i, 0, 5] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 1, 2] = 0.0
            out[_i, 1, 3] = 0.0
            out[_i, 1, 5] = 0.0
            out[_i, 2, 0] = 0.0
            out[_i, 2, 1] = 0.0
            out[_i, 2, 3] = 0.0
            out[_i, 2, 4] = 0.0
            out[_i, 2, 5] = 0.0
            out[_i, 3, 0] = 0.0
            out[_i, 3, 5] = 0.0
            out[_i, 4, 0] = 0.0
            out[_i, 4, 5] = 0.0
            out[_i, 5, 0] = 0.0
            out[_i, 5, 5] = 0.0
            out[_i, 6, 0] = 0.0
            out[_i, 6, 5] = 0.0
            out[_i, 7, 0] = 0.0
            out[_i, 7, 5] = 0.0
            out[_i, 8, 0] = 0.0
            out[_i, 8, 1] = 0.0
            out[_i, 8, 3] = 0.0
            out[_i, 8, 5] = 0.0
            out[_i, 9, 0] = 0.0
            out[_i, 9, 1] = 0.0
            out[_i, 9, 3] = 0.0
            out[_i, 9, 5] = 0.0
            out[_i, 10, 0] = 0.0
            out[_i, 10, 1] = 0.0
            out[_i, 10, 3] = 0.0
            out[_i, 10, 5] = 0.0
            out[_i, 11, 0] = 0.0
            out[_i, 11, 1] = 0.0
            out[_i, 11, 3] = 0.0
            out[_i, 11, 5] = 0.0


def feedthrough_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, feedthrough_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m = params[0, _i]
        CALPHA_f = params[17, _i]
        _c1 = 2*CALPHA_f
        _c28 = 1/m
        _c49 = _c1*_c28
        out[_i, 3, 0] = _c49
        out[_i, 3, 1] = _c28
        out[_i, 4, 0] = -1
        out[_i, 6, 0] = _c1
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 0, 2] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 1, 2] = 0.0
            out[_i, 2, 0] = 0.0
            out[_i, 2, 1] = 0.0
            out[_i, 2, 2] = 0.0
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
            out[_i, 8, 0] = 0.0
            out[_i, 8, 1] = 0.0
            out[_i, 8, 2] = 0.0
            out[_i, 9, 0] = 0.0
            out[_i, 9, 1] = 0.0
            out[_i, 9, 2] = 0.0
            out[_i, 10, 0] = 0.0
            out[_i, 10, 1] = 0.0
            out[_i, 10, 2] = 0.0
            out[_i, 11, 0] = 0.0
            out[_i, 11, 1] = 0.0
            out[_i, 11, 2] = 0.0


def tf_pair(output, input, *, m=1528.68, I_z=6022.36, I_x=600.0, a=1.482, b=1.078, track_f=1.52, track_r=1.52, h_rf=0.05, h_rr=0.1, h_roll=0.4711, K_phi=90000.0, roll_share_f=0.6, c_phi=6000.0, eps_f=0.0, eps_r=0.0, a_x=0.0, q_aero=0.0, CALPHA_f=45836.62361046586, CALPHA_r=45836.62361046586, UMAX_f=1.0, UMIN_f=0.9, UMAX_r=1.0, UMIN_r=0.9, V=20.0, equilibrium=None):
    """Numerator and denominator of one output/input pair (names as in OUTPUTS, INPUTS).

    Parameters
    ----------
    output, input : str
        Names as in OUTPUTS and INPUTS.
    m : float or array_like, default 1528.68
        vehicle mass (all sprung) [kg]
    I_z : float or array_like, default 6022.36
        yaw moment of inertia about the CG [kg*m**2]
    I_x : float or array_like, default 600.0
        roll moment of inertia about the CG [kg*m**2]
    a : float or array_like, default 1.482
        CG to front axle [m]
    b : float or array_like, default 1.078
        CG to rear axle [m]
    track_f : float or array_like, default 1.52
        front track width [m]
    track_r : float or array_like, default 1.52
        rear track width [m]
    h_rf : float or array_like, default 0.05
        front roll-centre height [m]
    h_rr : float or array_like, default 0.1
        rear roll-centre height [m]
    h_roll : float or array_like, default 0.4711
        CG height above the roll axis h' (CG height h_ra + h') [m]
    K_phi : float or array_like, default 90000.0
        total roll stiffness (springs and anti-roll bars) [N*m/rad]
    roll_share_f : float or array_like, default 0.6
        front share of the roll stiffness, 0..1 [1]
    c_phi : float or array_like, default 6000.0
        roll damping [N*m*s/rad]
    eps_f : float or array_like, default 0.0
        front roll steer, road-wheel steer per roll angle, left positive [1]
    eps_r : float or array_like, default 0.0
        rear roll steer, road-wheel steer per roll angle, left positive [1]
    a_x : float or array_like, default 0.0
        steady longitudinal acceleration (braking negative) [m/s**2]
    q_aero : float or array_like, default 0.0
        downforce per speed squared, acting at the CG [N*s**2/m**2]
    CALPHA_f : float or array_like, default 45836.62361046586
        front Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    CALPHA_r : float or array_like, default 45836.62361046586
        rear Fiala lateral stiffness per tyre (CALPHA), positive [N/rad]
    UMAX_f : float or array_like, default 1.0
        front friction coefficient at zero slip [1]
    UMIN_f : float or array_like, default 0.9
        front friction coefficient at full slip [1]
    UMAX_r : float or array_like, default 1.0
        rear friction coefficient at zero slip [1]
    UMIN_r : float or array_like, default 0.9
        rear friction coefficient at full slip [1]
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
    num = tf_num(m=m, I_z=I_z, I_x=I_x, a=a, b=b, track_f=track_f, track_r=track_r, h_rf=h_rf, h_rr=h_rr, h_roll=h_roll, K_phi=K_phi, roll_share_f=roll_share_f, c_phi=c_phi, eps_f=eps_f, eps_r=eps_r, a_x=a_x, q_aero=q_aero, CALPHA_f=CALPHA_f, CALPHA_r=CALPHA_r, UMAX_f=UMAX_f, UMIN_f=UMIN_f, UMAX_r=UMAX_r, UMIN_r=UMIN_r, V=V, equilibrium=equilibrium)[..., _k, _j, :]
    return num, tf_den(m=m, I_z=I_z, I_x=I_x, a=a, b=b, track_f=track_f, track_r=track_r, h_rf=h_rf, h_rr=h_rr, h_roll=h_roll, K_phi=K_phi, roll_share_f=roll_share_f, c_phi=c_phi, eps_f=eps_f, eps_r=eps_r, a_x=a_x, q_aero=q_aero, CALPHA_f=CALPHA_f, CALPHA_r=CALPHA_r, UMAX_f=UMAX_f, UMIN_f=UMIN_f, UMAX_r=UMAX_r, UMIN_r=UMIN_r, V=V, equilibrium=equilibrium)
