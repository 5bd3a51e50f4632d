# symveh-generated: written by `symveh generate` from full_car_nl.py; do not edit by hand.
# model-sha256: a9d2613d420cf92abc53d1d4877589e9c3e3fd94c1ff03a54088e858c75e4ea9
# sympy-version: 1.14.0
# symveh-version: 0.1.0
# body-sha256: c1a46c36ee38b6b1cf461e0a699d77b1e7fe42fd600f886ac553bb38b5b93ab1
"""Generated numeric code for the model 'full_car_nl': Full car 7-DOF, nonlinear: large angles, progressive springs, lift-off.

Plain numpy, vectorized over parameter arrays: every argument broadcasts,
and every matrix comes back with its axes last, shape (..., rows, cols).
"""

import numpy

MODEL = 'full_car_nl'
PARAMETERS = ('m_s', 'I_roll', 'I_pitch', 'I_yaw', 'm_u', 'k_sf', 'k_sr', 'n_s', 'd_sf', 'd_sr', 'c_s', 'c_s_rebound', 'k_t', 'n_t', 'd_tf', 'd_tr', 'c_t', 'a', 'b', 'track', 'g', 'x_d', 'y_d')
UNITS = {'m_s': 'kg', 'I_roll': 'kg*m**2', 'I_pitch': 'kg*m**2', 'I_yaw': 'kg*m**2', 'm_u': 'kg', 'k_sf': 'N/m', 'k_sr': 'N/m', 'n_s': 'dimensionless', 'd_sf': 'm', 'd_sr': 'm', 'c_s': 'N*s/m', 'c_s_rebound': 'N*s/m', 'k_t': 'N/m', 'n_t': 'dimensionless', 'd_tf': 'm', 'd_tr': 'm', 'c_t': 'N*s/m', 'a': 'm', 'b': 'm', 'track': 'm', 'g': 'm/s**2', 'x_d': 'm', 'y_d': 'm'}
DEFAULTS = {'m_s': 1500.0, 'I_roll': 460.0, 'I_pitch': 2160.0, 'I_yaw': 2620.0, 'm_u': 59.0, 'k_sf': 35000.0, 'k_sr': 38000.0, 'n_s': 1.5, 'd_sf': 0.17285915322580644, 'd_sr': 0.1311160759762309, 'c_s': 1000.0, 'c_s_rebound': 720.0, 'k_t': 190000.0, 'n_t': 1.25, 'd_tf': 0.030341924946943974, 'd_tr': 0.025659207947792865, 'c_t': 10.0, 'a': 1.4, 'b': 1.7, 'track': 3.0, 'g': 9.80665, 'x_d': 0.3, 'y_d': 0.4}
COORDINATES = ('z', 'theta', 'phi', 'z_fl', 'z_fr', 'z_rl', 'z_rr')
INPUTS = ('r_fl', 'r_fr', 'r_rl', 'r_rr', 'u_fl', 'u_fr', 'u_rl', 'u_rr')
OUTPUTS = ('z', 'theta', 'phi', 'travel_fl', 'tyre_fl', 'tyre_force_fl', 'travel_fr', 'tyre_fr', 'tyre_force_fr', 'travel_rl', 'tyre_rl', 'tyre_force_rl', 'travel_rr', 'tyre_rr', 'tyre_force_rr', 'body_acceleration', 'seat_acceleration')
STATES = ('z', 'theta', 'phi', 'z_fl', 'z_fr', 'z_rl', 'z_rr', 'z_dot', 'theta_dot', 'phi_dot', 'p_z_fl', 'p_z_fr', 'p_z_rl', 'p_z_rr')
NONLINEAR_STATES = ('z', 'theta', 'phi', 'z_fl', 'z_fr', 'z_rl', 'z_rr', 'z_dot', 'theta_dot', 'phi_dot', 'z_fl_dot', 'z_fr_dot', 'z_rl_dot', 'z_rr_dot')
_Z_PATTERN = ((1, 1, 1, 1, 1, 1, 1), (1, 1, 1, 1, 1, 1, 1), (1, 1, 1, 1, 1, 1, 1), (1, 1, 1, 1, 0, 0, 0), (1, 1, 1, 0, 1, 0, 0), (1, 1, 1, 0, 0, 1, 0), (1, 1, 1, 0, 0, 0, 1))
_R_PATTERN = ((0, 0, 0, 0, 1, 1, 1, 1), (0, 0, 0, 0, 1, 1, 1, 1), (0, 0, 0, 0, 1, 1, 1, 1), (1, 0, 0, 0, 1, 0, 0, 0), (0, 1, 0, 0, 0, 1, 0, 0), (0, 0, 1, 0, 0, 0, 1, 0), (0, 0, 0, 1, 0, 0, 0, 1))
_C_PATTERN = ((1, 0, 0, 0, 0, 0, 0), (0, 1, 0, 0, 0, 0, 0), (0, 0, 1, 0, 0, 0, 0), (1, 1, 1, 1, 0, 0, 0), (0, 0, 0, 1, 0, 0, 0), (0, 0, 0, 1, 0, 0, 0), (1, 1, 1, 0, 1, 0, 0), (0, 0, 0, 0, 1, 0, 0), (0, 0, 0, 0, 1, 0, 0), (1, 1, 1, 0, 0, 1, 0), (0, 0, 0, 0, 0, 1, 0), (0, 0, 0, 0, 0, 1, 0), (1, 1, 1, 0, 0, 0, 1), (0, 0, 0, 0, 0, 0, 1), (0, 0, 0, 0, 0, 0, 1), (1, 0, 0, 0, 0, 0, 0), (1, 1, 1, 0, 0, 0, 0))
_D_PATTERN = ((0, 0, 0, 0, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0), (1, 0, 0, 0, 0, 0, 0, 0), (1, 0, 0, 0, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0), (0, 1, 0, 0, 0, 0, 0, 0), (0, 1, 0, 0, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0), (0, 0, 1, 0, 0, 0, 0, 0), (0, 0, 1, 0, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0), (0, 0, 0, 1, 0, 0, 0, 0), (0, 0, 0, 1, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0))
_DEN_MASK = (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)
_NUM_MASK = (((0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0)), ((1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0)))
NUM_DEGREE = ((12, 12, 12, 12, 12, 12, 12, 12), (12, 12, 12, 12, 12, 12, 12, 12), (12, 12, 12, 12, 12, 12, 12, 12), (13, 12, 12, 12, 12, 12, 12, 12), (14, 11, 11, 11, 12, 11, 11, 11), (14, 11, 11, 11, 12, 11, 11, 11), (12, 13, 12, 12, 12, 12, 12, 12), (11, 14, 11, 11, 11, 12, 11, 11), (11, 14, 11, 11, 11, 12, 11, 11), (12, 12, 13, 12, 12, 12, 12, 12), (11, 11, 14, 11, 11, 11, 12, 11), (11, 11, 14, 11, 11, 11, 12, 11), (12, 12, 12, 13, 12, 12, 12, 12), (11, 11, 11, 14, 11, 11, 11, 12), (11, 11, 11, 14, 11, 11, 11, 12), (14, 14, 14, 14, 14, 14, 14, 14), (14, 14, 14, 14, 14, 14, 14, 14))
OPERATING_POINT = 'static equilibrium, solved numerically'



class EquilibriumError(RuntimeError):
    """No static equilibrium the model can rest in, for some parameter set."""

def mass_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Mass matrix M of the linear model.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    equilibrium : array_like, shape (..., coordinates), optional
        The operating point; default: solved by static_equilibrium for these parameters.

    Returns
    -------
    M : numpy.ndarray, shape (..., 7, 7)

    Evaluated at the static equilibrium of the given parameters (see static_equilibrium).
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    I_yaw = numpy.asarray(I_yaw, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    n_s = numpy.asarray(n_s, dtype=float)
    d_sf = numpy.asarray(d_sf, dtype=float)
    d_sr = numpy.asarray(d_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    c_s_rebound = numpy.asarray(c_s_rebound, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    n_t = numpy.asarray(n_t, dtype=float)
    d_tf = numpy.asarray(d_tf, dtype=float)
    d_tr = numpy.asarray(d_tr, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    g = numpy.asarray(g, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    _q = static_equilibrium(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, I_yaw=I_yaw, m_u=m_u, k_sf=k_sf, k_sr=k_sr, n_s=n_s, d_sf=d_sf, d_sr=d_sr, c_s=c_s, c_s_rebound=c_s_rebound, k_t=k_t, n_t=n_t, d_tf=d_tf, d_tr=d_tr, c_t=c_t, a=a, b=b, track=track, g=g, x_d=x_d, y_d=y_d) if equilibrium is None else numpy.asarray(equilibrium, dtype=float)
    z__eq = _q[..., 0]
    theta__eq = _q[..., 1]
    phi__eq = _q[..., 2]
    z_fl__eq = _q[..., 3]
    z_fr__eq = _q[..., 4]
    z_rl__eq = _q[..., 5]
    z_rr__eq = _q[..., 6]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(z__eq), numpy.shape(theta__eq), numpy.shape(phi__eq), numpy.shape(z_fl__eq), numpy.shape(z_fr__eq), numpy.shape(z_rl__eq), numpy.shape(z_rr__eq))
    _c0 = numpy.cos(phi__eq)
    _c1 = _c0**2
    _c2 = I_pitch*_c1
    _c3 = numpy.sin(phi__eq)
    _c4 = _c3**2
    _c5 = I_yaw*_c4
    _M = numpy.zeros((49,) + shape)
    _M[0] = m_s
    numpy.add(_c2, _c5, out=_M[8:9])
    _M[16] = I_roll
    _M[24] = m_u
    _M[32] = m_u
    _M[40] = m_u
    _M[48] = m_u
    _M = numpy.moveaxis(_M.reshape((7, 7) + shape), (0, 1), (-2, -1))
    return _M


def damping_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Damping matrix C of the linear model.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    equilibrium : array_like, shape (..., coordinates), optional
        The operating point; default: solved by static_equilibrium for these parameters.

    Returns
    -------
    C : numpy.ndarray, shape (..., 7, 7)

    Evaluated at the static equilibrium of the given parameters (see static_equilibrium).
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    I_yaw = numpy.asarray(I_yaw, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    n_s = numpy.asarray(n_s, dtype=float)
    d_sf = numpy.asarray(d_sf, dtype=float)
    d_sr = numpy.asarray(d_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    c_s_rebound = numpy.asarray(c_s_rebound, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    n_t = numpy.asarray(n_t, dtype=float)
    d_tf = numpy.asarray(d_tf, dtype=float)
    d_tr = numpy.asarray(d_tr, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    g = numpy.asarray(g, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    _q = static_equilibrium(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, I_yaw=I_yaw, m_u=m_u, k_sf=k_sf, k_sr=k_sr, n_s=n_s, d_sf=d_sf, d_sr=d_sr, c_s=c_s, c_s_rebound=c_s_rebound, k_t=k_t, n_t=n_t, d_tf=d_tf, d_tr=d_tr, c_t=c_t, a=a, b=b, track=track, g=g, x_d=x_d, y_d=y_d) if equilibrium is None else numpy.asarray(equilibrium, dtype=float)
    z__eq = _q[..., 0]
    theta__eq = _q[..., 1]
    phi__eq = _q[..., 2]
    z_fl__eq = _q[..., 3]
    z_fr__eq = _q[..., 4]
    z_rl__eq = _q[..., 5]
    z_rr__eq = _q[..., 6]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(z__eq), numpy.shape(theta__eq), numpy.shape(phi__eq), numpy.shape(z_fl__eq), numpy.shape(z_fr__eq), numpy.shape(z_rl__eq), numpy.shape(z_rr__eq))
    _c0 = numpy.cos(phi__eq)
    _c1 = _c0**2
    _c3 = numpy.sin(phi__eq)
    _c4 = _c3**2
    _c8 = numpy.cos(theta__eq)
    _c9 = _c8*a
    _c10 = _c9*c_s
    _c11 = 2*_c10
    _c12 = _c8*b
    _c13 = _c12*c_s
    _c14 = 2*_c13
    _c15 = _c11 - _c14
    _c16 = -c_s
    _c17 = a**2
    _c18 = _c8**2
    _c19 = _c18*c_s
    _c20 = 2*_c19
    _c21 = _c17*_c20
    _c22 = b**2
    _c23 = _c20*_c22
    _c24 = numpy.sin(theta__eq)
    _c25 = _c24**2
    _c26 = _c25*_c4
    _c27 = track**2
    _c28 = _c27*c_s
    _c29 = _c26*_c28
    _c30 = _c24*_c3
    _c31 = _c0*_c8
    _c32 = _c30*_c31
    _c33 = _c28*_c32
    _c34 = -_c33
    _c35 = (1/2)*track
    _c36 = _c30*_c35
    _c37 = _c36*c_s
    _c38 = -_c37
    _c39 = -_c10 - _c38
    _c40 = -_c10 - _c37
    _c41 = _c13 + _c37
    _c42 = _c13 + _c38
    _c43 = _c1*_c27
    _c45 = _c31*_c35
    _c46 = _c45*c_s
    _c47 = -_c46
    _c48 = -c_t
    _c49 = d_tf**(-1.0)
    _c50 = -_c49*z_fl__eq + 1
    _c51 = k_t/n_t
    _c52 = _c51*d_tf
    _c53 = _c52*numpy.where((_c50) > 0, numpy.abs(_c50) ** (n_t), 0.0)
    _c54 = numpy.logical_and.reduce((numpy.greater(_c53, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c55 = numpy.select([_c54,True], [_c48,0], default=numpy.nan)
    _c56 = -_c49*z_fr__eq + 1
    _c57 = _c52*numpy.where((_c56) > 0, numpy.abs(_c56) ** (n_t), 0.0)
    _c58 = numpy.logical_and.reduce((numpy.greater(_c57, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c59 = numpy.select([_c58,True], [_c48,0], default=numpy.nan)
    _c60 = d_tr**(-1.0)
    _c61 = -_c60*z_rl__eq + 1
    _c62 = _c51*d_tr
    _c63 = _c62*numpy.where((_c61) > 0, numpy.abs(_c61) ** (n_t), 0.0)
    _c64 = numpy.logical_and.reduce((numpy.greater(_c63, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c65 = numpy.select([_c64,True], [_c48,0], default=numpy.nan)
    _c66 = -_c60*z_rr__eq + 1
    _c67 = _c62*numpy.where((_c66) > 0, numpy.abs(_c66) ** (n_t), 0.0)
    _c68 = numpy.logical_and.reduce((numpy.greater(_c67, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c69 = numpy.select([_c68,True], [_c48,0], default=numpy.nan)
    _C = numpy.zeros((49,) + shape)
    numpy.multiply(4, c_s, out=_C[0:1])
    _C[1] = _c15
    _C[3] = _c16
    _C[4] = _c16
    _C[5] = _c16
    _C[6] = _c16
    _C[7] = _c15
    numpy.add(_c21 + _c23, _c29, out=_C[8:9])
    _C[9] = _c34
    _C[10] = _c39
    _C[11] = _c40
    _C[12] = _c41
    _C[13] = _c42
    _C[15] = _c34
    numpy.multiply(_c19, _c43, out=_C[16:17])
    _C[17] = _c47
    _C[18] = _c46
    _C[19] = _c47
    _C[20] = _c46
    _C[21] = _c16
    _C[22] = _c39
    _C[23] = _c47
    numpy.add(c_s, -_c55, out=_C[24:25])
    _C[28] = _c16
    _C[29] = _c40
    _C[30] = _c46
    numpy.add(c_s, -_c59, out=_C[32:33])
    _C[35] = _c16
    _C[36] = _c41
    _C[37] = _c47
    numpy.add(c_s, -_c65, out=_C[40:41])
    _C[42] = _c16
    _C[43] = _c42
    _C[44] = _c46
    numpy.add(c_s, -_c69, out=_C[48:49])
    _C = numpy.moveaxis(_C.reshape((7, 7) + shape), (0, 1), (-2, -1))
    return _C


def stiffness_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Stiffness matrix K of the linear model.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    equilibrium : array_like, shape (..., coordinates), optional
        The operating point; default: solved by static_equilibrium for these parameters.

    Returns
    -------
    K : numpy.ndarray, shape (..., 7, 7)

    Evaluated at the static equilibrium of the given parameters (see static_equilibrium).
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    I_yaw = numpy.asarray(I_yaw, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    n_s = numpy.asarray(n_s, dtype=float)
    d_sf = numpy.asarray(d_sf, dtype=float)
    d_sr = numpy.asarray(d_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    c_s_rebound = numpy.asarray(c_s_rebound, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    n_t = numpy.asarray(n_t, dtype=float)
    d_tf = numpy.asarray(d_tf, dtype=float)
    d_tr = numpy.asarray(d_tr, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    g = numpy.asarray(g, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    _q = static_equilibrium(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, I_yaw=I_yaw, m_u=m_u, k_sf=k_sf, k_sr=k_sr, n_s=n_s, d_sf=d_sf, d_sr=d_sr, c_s=c_s, c_s_rebound=c_s_rebound, k_t=k_t, n_t=n_t, d_tf=d_tf, d_tr=d_tr, c_t=c_t, a=a, b=b, track=track, g=g, x_d=x_d, y_d=y_d) if equilibrium is None else numpy.asarray(equilibrium, dtype=float)
    z__eq = _q[..., 0]
    theta__eq = _q[..., 1]
    phi__eq = _q[..., 2]
    z_fl__eq = _q[..., 3]
    z_fr__eq = _q[..., 4]
    z_rl__eq = _q[..., 5]
    z_rr__eq = _q[..., 6]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(z__eq), numpy.shape(theta__eq), numpy.shape(phi__eq), numpy.shape(z_fl__eq), numpy.shape(z_fr__eq), numpy.shape(z_rl__eq), numpy.shape(z_rr__eq))
    _c0 = numpy.cos(phi__eq)
    _c1 = _c0**2
    _c3 = numpy.sin(phi__eq)
    _c4 = _c3**2
    _c8 = numpy.cos(theta__eq)
    _c9 = _c8*a
    _c12 = _c8*b
    _c17 = a**2
    _c18 = _c8**2
    _c22 = b**2
    _c24 = numpy.sin(theta__eq)
    _c25 = _c24**2
    _c26 = _c25*_c4
    _c27 = track**2
    _c30 = _c24*_c3
    _c31 = _c0*_c8
    _c32 = _c30*_c31
    _c35 = (1/2)*track
    _c36 = _c30*_c35
    _c43 = _c1*_c27
    _c45 = _c31*_c35
    _c49 = d_tf**(-1.0)
    _c50 = -_c49*z_fl__eq + 1
    _c51 = k_t/n_t
    _c52 = _c51*d_tf
    _c53 = _c52*numpy.where((_c50) > 0, numpy.abs(_c50) ** (n_t), 0.0)
    _c54 = numpy.logical_and.reduce((numpy.greater(_c53, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c56 = -_c49*z_fr__eq + 1
    _c57 = _c52*numpy.where((_c56) > 0, numpy.abs(_c56) ** (n_t), 0.0)
    _c58 = numpy.logical_and.reduce((numpy.greater(_c57, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c60 = d_tr**(-1.0)
    _c61 = -_c60*z_rl__eq + 1
    _c62 = _c51*d_tr
    _c63 = _c62*numpy.where((_c61) > 0, numpy.abs(_c61) ** (n_t), 0.0)
    _c64 = numpy.logical_and.reduce((numpy.greater(_c63, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c66 = -_c60*z_rr__eq + 1
    _c67 = _c62*numpy.where((_c66) > 0, numpy.abs(_c66) ** (n_t), 0.0)
    _c68 = numpy.logical_and.reduce((numpy.greater(_c67, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c70 = d_sr**(-1.0)
    _c71 = _c3*_c8
    _c72 = _c35*_c70
    _c73 = _c71*_c72
    _c74 = _c70*b
    _c75 = _c24*_c74 - _c70*z__eq + 1
    _c76 = _c70*z_rl__eq - _c73 + _c75
    _c77 = n_s - 1
    _c78 = numpy.where((_c76) > 0, numpy.abs(_c76) ** (_c77), 0.0)
    _c79 = _c78*k_sr
    _c80 = _c70*z_rr__eq + _c73 + _c75
    _c81 = numpy.where((_c80) > 0, numpy.abs(_c80) ** (_c77), 0.0)
    _c82 = _c81*k_sr
    _c83 = d_sf**(-1.0)
    _c84 = _c83*z__eq
    _c85 = _c83*a
    _c86 = _c24*_c85
    _c87 = _c35*_c83
    _c88 = _c71*_c87
    _c89 = _c83*z_fl__eq - _c84 - _c86 - _c88 + 1
    _c90 = numpy.where((_c89) > 0, numpy.abs(_c89) ** (_c77), 0.0)
    _c91 = _c90*k_sf
    _c92 = _c83*z_fr__eq - _c84 - _c86 + _c88 + 1
    _c93 = numpy.where((_c92) > 0, numpy.abs(_c92) ** (_c77), 0.0)
    _c94 = _c93*k_sf
    _c96 = _c12*_c79
    _c97 = _c12*_c82
    _c98 = _c36*_c82
    _c99 = _c36*_c79
    _c100 = _c9*_c91
    _c101 = _c100 - _c36*_c91
    _c102 = _c9*_c94
    _c103 = _c102 + _c36*_c94
    _c104 = _c101 + _c103 - _c96 - _c97 + _c98 - _c99
    _c105 = _c45*_c79
    _c106 = _c45*_c82
    _c107 = _c45*_c91
    _c108 = _c45*_c94
    _c109 = _c105 - _c106 + _c107 - _c108
    _c110 = -_c91
    _c111 = -_c94
    _c112 = -_c79
    _c113 = -_c82
    _c114 = _c17*_c18
    _c115 = _c114*_c91
    _c116 = _c114*_c94
    _c117 = _c18*_c22
    _c118 = _c117*_c79
    _c119 = _c117*_c82
    _c120 = (1/4)*_c91
    _c121 = _c26*_c27
    _c122 = (1/4)*_c121
    _c123 = numpy.where((_c89) > 0, numpy.abs(_c89) ** (n_s), 0.0)
    _c124 = n_s**(-1.0)
    _c125 = d_sf*k_sf
    _c126 = _c124*_c125
    _c127 = _c123*_c126
    _c128 = _c24*a
    _c129 = numpy.where((_c92) > 0, numpy.abs(_c92) ** (n_s), 0.0)
    _c130 = _c126*_c129
    _c131 = numpy.where((_c76) > 0, numpy.abs(_c76) ** (n_s), 0.0)
    _c132 = d_sr*k_sr
    _c133 = _c124*_c132
    _c134 = _c131*_c133
    _c135 = _c24*b
    _c136 = _c134*_c135
    _c137 = numpy.where((_c80) > 0, numpy.abs(_c80) ** (n_s), 0.0)
    _c138 = _c133*_c137
    _c139 = _c135*_c138
    _c140 = _c30*track
    _c141 = _c35*_c71
    _c142 = _c130*_c141
    _c143 = _c138*_c141
    _c144 = _c127*_c141 + _c134*_c141 - _c142 - _c143
    _c145 = _c0*_c24
    _c146 = _c145*_c35
    _c147 = _c138*_c146
    _c148 = _c18*_c35
    _c149 = _c0*b
    _c150 = _c130*_c146
    _c151 = _c18*a
    _c152 = _c0*_c151
    _c153 = _c152*_c94
    _c154 = _c153*_c35
    _c155 = (1/4)*_c27
    _c156 = _c155*_c32
    _c157 = _c156*_c79
    _c158 = _c156*_c82
    _c159 = _c120*_c27
    _c160 = _c159*_c32
    _c161 = _c156*_c94
    _c162 = (1/2)*_c0*_c123*_c124*_c24*d_sf*k_sf*track + (1/2)*_c0*_c124*_c131*_c24*d_sr*k_sr*track + (1/2)*_c0*_c18*_c81*b*k_sr*track + (1/2)*_c0*_c18*_c90*a*k_sf*track - _c147 - _c148*_c149*_c79 - _c150 - _c154 - _c157 - _c158 - _c160 - _c161
    _c163 = -_c101
    _c164 = -_c103
    _c165 = _c96 + _c99
    _c166 = _c97 - _c98
    _c167 = _c18*_c43
    _c168 = _c120*_c167
    _c169 = (1/4)*_c167
    _c170 = _c169*_c94
    _c171 = _c169*_c79
    _c172 = _c169*_c82
    _c174 = -_c107
    _c175 = -_c105
    _c176 = n_t - 1
    _c177 = k_t*numpy.where((_c50) > 0, numpy.abs(_c50) ** (_c176), 0.0)
    _c178 = -_c177
    _c179 = numpy.select([_c54,True], [_c178,0], default=numpy.nan)
    _c181 = k_t*numpy.where((_c56) > 0, numpy.abs(_c56) ** (_c176), 0.0)
    _c182 = -_c181
    _c183 = numpy.select([_c58,True], [_c182,0], default=numpy.nan)
    _c185 = k_t*numpy.where((_c61) > 0, numpy.abs(_c61) ** (_c176), 0.0)
    _c186 = -_c185
    _c187 = numpy.select([_c64,True], [_c186,0], default=numpy.nan)
    _c189 = k_t*numpy.where((_c66) > 0, numpy.abs(_c66) ** (_c176), 0.0)
    _c190 = -_c189
    _c191 = numpy.select([_c68,True], [_c190,0], default=numpy.nan)
    _K = numpy.zeros((49,) + shape)
    numpy.add(_c79 + _c82 + _c91, _c94, out=_K[0:1])
    _K[1] = _c104
    _K[2] = _c109
    _K[3] = _c110
    _K[4] = _c111
    _K[5] = _c112
    _K[6] = _c113
    _K[7] = _c104
    numpy.add(-_c100*_c140 + _c102*_c140 + _c115 + _c116 + _c118 + _c119 + _c120*_c121 + _c122*_c79 + _c122*_c82 + _c122*_c94 + _c127*_c128 + _c128*_c130 - _c136 - _c139 + _c140*_c96 + _c144, -_c140*_c97, out=_K[8:9])
    _K[9] = _c162
    _K[10] = _c163
    _K[11] = _c164
    _K[12] = _c165
    _K[13] = _c166
    _K[14] = _c109
    _K[15] = _c162
    numpy.add(_c144 + _c168 + _c170 + _c171, _c172, out=_K[16:17])
    _K[17] = _c174
    _K[18] = _c108
    _K[19] = _c175
    _K[20] = _c106
    _K[21] = _c110
    _K[22] = _c163
    _K[23] = _c174
    numpy.add(_c91, -_c179, out=_K[24:25])
    _K[28] = _c111
    _K[29] = _c164
    _K[30] = _c108
    numpy.add(_c94, -_c183, out=_K[32:33])
    _K[35] = _c112
    _K[36] = _c165
    _K[37] = _c175
    numpy.add(_c79, -_c187, out=_K[40:41])
    _K[42] = _c113
    _K[43] = _c166
    _K[44] = _c106
    numpy.add(_c82, -_c191, out=_K[48:49])
    _K = numpy.moveaxis(_K.reshape((7, 7) + shape), (0, 1), (-2, -1))
    return _K


def input_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Input matrix B0 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    equilibrium : array_like, shape (..., coordinates), optional
        The operating point; default: solved by static_equilibrium for these parameters.

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 7, 8)

    Evaluated at the static equilibrium of the given parameters (see static_equilibrium).
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    I_yaw = numpy.asarray(I_yaw, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    n_s = numpy.asarray(n_s, dtype=float)
    d_sf = numpy.asarray(d_sf, dtype=float)
    d_sr = numpy.asarray(d_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    c_s_rebound = numpy.asarray(c_s_rebound, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    n_t = numpy.asarray(n_t, dtype=float)
    d_tf = numpy.asarray(d_tf, dtype=float)
    d_tr = numpy.asarray(d_tr, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    g = numpy.asarray(g, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    _q = static_equilibrium(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, I_yaw=I_yaw, m_u=m_u, k_sf=k_sf, k_sr=k_sr, n_s=n_s, d_sf=d_sf, d_sr=d_sr, c_s=c_s, c_s_rebound=c_s_rebound, k_t=k_t, n_t=n_t, d_tf=d_tf, d_tr=d_tr, c_t=c_t, a=a, b=b, track=track, g=g, x_d=x_d, y_d=y_d) if equilibrium is None else numpy.asarray(equilibrium, dtype=float)
    z__eq = _q[..., 0]
    theta__eq = _q[..., 1]
    phi__eq = _q[..., 2]
    z_fl__eq = _q[..., 3]
    z_fr__eq = _q[..., 4]
    z_rl__eq = _q[..., 5]
    z_rr__eq = _q[..., 6]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(z__eq), numpy.shape(theta__eq), numpy.shape(phi__eq), numpy.shape(z_fl__eq), numpy.shape(z_fr__eq), numpy.shape(z_rl__eq), numpy.shape(z_rr__eq))
    _c0 = numpy.cos(phi__eq)
    _c3 = numpy.sin(phi__eq)
    _c8 = numpy.cos(theta__eq)
    _c9 = _c8*a
    _c12 = _c8*b
    _c24 = numpy.sin(theta__eq)
    _c30 = _c24*_c3
    _c31 = _c0*_c8
    _c35 = (1/2)*track
    _c36 = _c30*_c35
    _c45 = _c31*_c35
    _c49 = d_tf**(-1.0)
    _c50 = -_c49*z_fl__eq + 1
    _c51 = k_t/n_t
    _c52 = _c51*d_tf
    _c53 = _c52*numpy.where((_c50) > 0, numpy.abs(_c50) ** (n_t), 0.0)
    _c54 = numpy.logical_and.reduce((numpy.greater(_c53, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c56 = -_c49*z_fr__eq + 1
    _c57 = _c52*numpy.where((_c56) > 0, numpy.abs(_c56) ** (n_t), 0.0)
    _c58 = numpy.logical_and.reduce((numpy.greater(_c57, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c60 = d_tr**(-1.0)
    _c61 = -_c60*z_rl__eq + 1
    _c62 = _c51*d_tr
    _c63 = _c62*numpy.where((_c61) > 0, numpy.abs(_c61) ** (n_t), 0.0)
    _c64 = numpy.logical_and.reduce((numpy.greater(_c63, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c66 = -_c60*z_rr__eq + 1
    _c67 = _c62*numpy.where((_c66) > 0, numpy.abs(_c66) ** (n_t), 0.0)
    _c68 = numpy.logical_and.reduce((numpy.greater(_c67, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c176 = n_t - 1
    _c177 = k_t*numpy.where((_c50) > 0, numpy.abs(_c50) ** (_c176), 0.0)
    _c181 = k_t*numpy.where((_c56) > 0, numpy.abs(_c56) ** (_c176), 0.0)
    _c185 = k_t*numpy.where((_c61) > 0, numpy.abs(_c61) ** (_c176), 0.0)
    _c189 = k_t*numpy.where((_c66) > 0, numpy.abs(_c66) ** (_c176), 0.0)
    _c193 = -_c36
    _c198 = -_c45
    _c199 = numpy.select([_c54,True], [_c177,0], default=numpy.nan)
    _c200 = numpy.select([_c58,True], [_c181,0], default=numpy.nan)
    _c201 = numpy.select([_c64,True], [_c185,0], default=numpy.nan)
    _c202 = numpy.select([_c68,True], [_c189,0], default=numpy.nan)
    _B0 = numpy.zeros((56,) + shape)
    _B0[4] = 1
    _B0[5] = 1
    _B0[6] = 1
    _B0[7] = 1
    numpy.add(_c193, _c9, out=_B0[12:13])
    numpy.add(_c36, _c9, out=_B0[13:14])
    numpy.add(-_c12, -_c36, out=_B0[14:15])
    numpy.add(-_c12, -_c193, out=_B0[15:16])
    _B0[20] = _c45
    _B0[21] = _c198
    _B0[22] = _c45
    _B0[23] = _c198
    _B0[24] = _c199
    _B0[28] = -1
    _B0[33] = _c200
    _B0[37] = -1
    _B0[42] = _c201
    _B0[46] = -1
    _B0[51] = _c202
    _B0[55] = -1
    _B0 = numpy.moveaxis(_B0.reshape((7, 8) + shape), (0, 1), (-2, -1))
    return _B0


def input_rate_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Input-rate matrix B1 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    equilibrium : array_like, shape (..., coordinates), optional
        The operating point; default: solved by static_equilibrium for these parameters.

    Returns
    -------
    B1 : numpy.ndarray, shape (..., 7, 8)

    Evaluated at the static equilibrium of the given parameters (see static_equilibrium).
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    I_yaw = numpy.asarray(I_yaw, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    n_s = numpy.asarray(n_s, dtype=float)
    d_sf = numpy.asarray(d_sf, dtype=float)
    d_sr = numpy.asarray(d_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    c_s_rebound = numpy.asarray(c_s_rebound, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    n_t = numpy.asarray(n_t, dtype=float)
    d_tf = numpy.asarray(d_tf, dtype=float)
    d_tr = numpy.asarray(d_tr, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    g = numpy.asarray(g, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    _q = static_equilibrium(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, I_yaw=I_yaw, m_u=m_u, k_sf=k_sf, k_sr=k_sr, n_s=n_s, d_sf=d_sf, d_sr=d_sr, c_s=c_s, c_s_rebound=c_s_rebound, k_t=k_t, n_t=n_t, d_tf=d_tf, d_tr=d_tr, c_t=c_t, a=a, b=b, track=track, g=g, x_d=x_d, y_d=y_d) if equilibrium is None else numpy.asarray(equilibrium, dtype=float)
    z__eq = _q[..., 0]
    theta__eq = _q[..., 1]
    phi__eq = _q[..., 2]
    z_fl__eq = _q[..., 3]
    z_fr__eq = _q[..., 4]
    z_rl__eq = _q[..., 5]
    z_rr__eq = _q[..., 6]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(z__eq), numpy.shape(theta__eq), numpy.shape(phi__eq), numpy.shape(z_fl__eq), numpy.shape(z_fr__eq), numpy.shape(z_rl__eq), numpy.shape(z_rr__eq))
    _c49 = d_tf**(-1.0)
    _c50 = -_c49*z_fl__eq + 1
    _c51 = k_t/n_t
    _c52 = _c51*d_tf
    _c53 = _c52*numpy.where((_c50) > 0, numpy.abs(_c50) ** (n_t), 0.0)
    _c54 = numpy.logical_and.reduce((numpy.greater(_c53, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c56 = -_c49*z_fr__eq + 1
    _c57 = _c52*numpy.where((_c56) > 0, numpy.abs(_c56) ** (n_t), 0.0)
    _c58 = numpy.logical_and.reduce((numpy.greater(_c57, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c60 = d_tr**(-1.0)
    _c61 = -_c60*z_rl__eq + 1
    _c62 = _c51*d_tr
    _c63 = _c62*numpy.where((_c61) > 0, numpy.abs(_c61) ** (n_t), 0.0)
    _c64 = numpy.logical_and.reduce((numpy.greater(_c63, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c66 = -_c60*z_rr__eq + 1
    _c67 = _c62*numpy.where((_c66) > 0, numpy.abs(_c66) ** (n_t), 0.0)
    _c68 = numpy.logical_and.reduce((numpy.greater(_c67, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c203 = numpy.select([_c54,True], [c_t,0], default=numpy.nan)
    _c204 = numpy.select([_c58,True], [c_t,0], default=numpy.nan)
    _c205 = numpy.select([_c64,True], [c_t,0], default=numpy.nan)
    _c206 = numpy.select([_c68,True], [c_t,0], default=numpy.nan)
    _B1 = numpy.zeros((56,) + shape)
    _B1[24] = _c203
    _B1[33] = _c204
    _B1[42] = _c205
    _B1[51] = _c206
    _B1 = numpy.moveaxis(_B1.reshape((7, 8) + shape), (0, 1), (-2, -1))
    return _B1


def state_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """State matrix A of x' = A x + B u.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    equilibrium : array_like, shape (..., coordinates), optional
        The operating point; default: solved by static_equilibrium for these parameters.

    Returns
    -------
    A : numpy.ndarray, shape (..., 14, 14)

    Evaluated at the static equilibrium of the given parameters (see static_equilibrium).
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    I_yaw = numpy.asarray(I_yaw, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    n_s = numpy.asarray(n_s, dtype=float)
    d_sf = numpy.asarray(d_sf, dtype=float)
    d_sr = numpy.asarray(d_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    c_s_rebound = numpy.asarray(c_s_rebound, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    n_t = numpy.asarray(n_t, dtype=float)
    d_tf = numpy.asarray(d_tf, dtype=float)
    d_tr = numpy.asarray(d_tr, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    g = numpy.asarray(g, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    _q = static_equilibrium(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, I_yaw=I_yaw, m_u=m_u, k_sf=k_sf, k_sr=k_sr, n_s=n_s, d_sf=d_sf, d_sr=d_sr, c_s=c_s, c_s_rebound=c_s_rebound, k_t=k_t, n_t=n_t, d_tf=d_tf, d_tr=d_tr, c_t=c_t, a=a, b=b, track=track, g=g, x_d=x_d, y_d=y_d) if equilibrium is None else numpy.asarray(equilibrium, dtype=float)
    z__eq = _q[..., 0]
    theta__eq = _q[..., 1]
    phi__eq = _q[..., 2]
    z_fl__eq = _q[..., 3]
    z_fr__eq = _q[..., 4]
    z_rl__eq = _q[..., 5]
    z_rr__eq = _q[..., 6]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(z__eq), numpy.shape(theta__eq), numpy.shape(phi__eq), numpy.shape(z_fl__eq), numpy.shape(z_fr__eq), numpy.shape(z_rl__eq), numpy.shape(z_rr__eq))
    _c0 = numpy.cos(phi__eq)
    _c1 = _c0**2
    _c2 = I_pitch*_c1
    _c3 = numpy.sin(phi__eq)
    _c4 = _c3**2
    _c5 = I_yaw*_c4
    _c6 = _c2 + _c5
    _c7 = 4*c_s
    _c8 = numpy.cos(theta__eq)
    _c9 = _c8*a
    _c10 = _c9*c_s
    _c11 = 2*_c10
    _c12 = _c8*b
    _c13 = _c12*c_s
    _c17 = a**2
    _c18 = _c8**2
    _c19 = _c18*c_s
    _c20 = 2*_c19
    _c21 = _c17*_c20
    _c22 = b**2
    _c23 = _c20*_c22
    _c24 = numpy.sin(theta__eq)
    _c25 = _c24**2
    _c26 = _c25*_c4
    _c27 = track**2
    _c28 = _c27*c_s
    _c29 = _c26*_c28
    _c30 = _c24*_c3
    _c31 = _c0*_c8
    _c32 = _c30*_c31
    _c33 = _c28*_c32
    _c35 = (1/2)*track
    _c36 = _c30*_c35
    _c43 = _c1*_c27
    _c44 = _c19*_c43
    _c45 = _c31*_c35
    _c46 = _c45*c_s
    _c48 = -c_t
    _c49 = d_tf**(-1.0)
    _c50 = -_c49*z_fl__eq + 1
    _c51 = k_t/n_t
    _c52 = _c51*d_tf
    _c53 = _c52*numpy.where((_c50) > 0, numpy.abs(_c50) ** (n_t), 0.0)
    _c54 = numpy.logical_and.reduce((numpy.greater(_c53, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c55 = numpy.select([_c54,True], [_c48,0], default=numpy.nan)
    _c56 = -_c49*z_fr__eq + 1
    _c57 = _c52*numpy.where((_c56) > 0, numpy.abs(_c56) ** (n_t), 0.0)
    _c58 = numpy.logical_and.reduce((numpy.greater(_c57, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c59 = numpy.select([_c58,True], [_c48,0], default=numpy.nan)
    _c60 = d_tr**(-1.0)
    _c61 = -_c60*z_rl__eq + 1
    _c62 = _c51*d_tr
    _c63 = _c62*numpy.where((_c61) > 0, numpy.abs(_c61) ** (n_t), 0.0)
    _c64 = numpy.logical_and.reduce((numpy.greater(_c63, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c65 = numpy.select([_c64,True], [_c48,0], default=numpy.nan)
    _c66 = -_c60*z_rr__eq + 1
    _c67 = _c62*numpy.where((_c66) > 0, numpy.abs(_c66) ** (n_t), 0.0)
    _c68 = numpy.logical_and.reduce((numpy.greater(_c67, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c69 = numpy.select([_c68,True], [_c48,0], default=numpy.nan)
    _c70 = d_sr**(-1.0)
    _c71 = _c3*_c8
    _c72 = _c35*_c70
    _c73 = _c71*_c72
    _c74 = _c70*b
    _c75 = _c24*_c74 - _c70*z__eq + 1
    _c76 = _c70*z_rl__eq - _c73 + _c75
    _c77 = n_s - 1
    _c78 = numpy.where((_c76) > 0, numpy.abs(_c76) ** (_c77), 0.0)
    _c79 = _c78*k_sr
    _c80 = _c70*z_rr__eq + _c73 + _c75
    _c81 = numpy.where((_c80) > 0, numpy.abs(_c80) ** (_c77), 0.0)
    _c82 = _c81*k_sr
    _c83 = d_sf**(-1.0)
    _c84 = _c83*z__eq
    _c85 = _c83*a
    _c86 = _c24*_c85
    _c87 = _c35*_c83
    _c88 = _c71*_c87
    _c89 = _c83*z_fl__eq - _c84 - _c86 - _c88 + 1
    _c90 = numpy.where((_c89) > 0, numpy.abs(_c89) ** (_c77), 0.0)
    _c91 = _c90*k_sf
    _c92 = _c83*z_fr__eq - _c84 - _c86 + _c88 + 1
    _c93 = numpy.where((_c92) > 0, numpy.abs(_c92) ** (_c77), 0.0)
    _c94 = _c93*k_sf
    _c114 = _c17*_c18
    _c115 = _c114*_c91
    _c116 = _c114*_c94
    _c117 = _c18*_c22
    _c118 = _c117*_c79
    _c119 = _c117*_c82
    _c120 = (1/4)*_c91
    _c121 = _c26*_c27
    _c123 = numpy.where((_c89) > 0, numpy.abs(_c89) ** (n_s), 0.0)
    _c124 = n_s**(-1.0)
    _c125 = d_sf*k_sf
    _c126 = _c124*_c125
    _c127 = _c123*_c126
    _c128 = _c24*a
    _c129 = numpy.where((_c92) > 0, numpy.abs(_c92) ** (n_s), 0.0)
    _c130 = _c126*_c129
    _c131 = numpy.where((_c76) > 0, numpy.abs(_c76) ** (n_s), 0.0)
    _c132 = d_sr*k_sr
    _c133 = _c124*_c132
    _c134 = _c131*_c133
    _c137 = numpy.where((_c80) > 0, numpy.abs(_c80) ** (n_s), 0.0)
    _c138 = _c133*_c137
    _c140 = _c30*track
    _c145 = _c0*_c24
    _c148 = _c18*_c35
    _c149 = _c0*b
    _c151 = _c18*a
    _c152 = _c0*_c151
    _c153 = _c152*_c94
    _c154 = _c153*_c35
    _c155 = (1/4)*_c27
    _c156 = _c155*_c32
    _c157 = _c156*_c79
    _c158 = _c156*_c82
    _c159 = _c120*_c27
    _c160 = _c159*_c32
    _c161 = _c156*_c94
    _c167 = _c18*_c43
    _c168 = _c120*_c167
    _c169 = (1/4)*_c167
    _c170 = _c169*_c94
    _c171 = _c169*_c79
    _c172 = _c169*_c82
    _c176 = n_t - 1
    _c177 = k_t*numpy.where((_c50) > 0, numpy.abs(_c50) ** (_c176), 0.0)
    _c178 = -_c177
    _c179 = numpy.select([_c54,True], [_c178,0], default=numpy.nan)
    _c181 = k_t*numpy.where((_c56) > 0, numpy.abs(_c56) ** (_c176), 0.0)
    _c182 = -_c181
    _c183 = numpy.select([_c58,True], [_c182,0], default=numpy.nan)
    _c185 = k_t*numpy.where((_c61) > 0, numpy.abs(_c61) ** (_c176), 0.0)
    _c186 = -_c185
    _c187 = numpy.select([_c64,True], [_c186,0], default=numpy.nan)
    _c189 = k_t*numpy.where((_c66) > 0, numpy.abs(_c66) ** (_c176), 0.0)
    _c190 = -_c189
    _c191 = numpy.select([_c68,True], [_c190,0], default=numpy.nan)
    _c207 = m_s**(-1.0)
    _c208 = _c207*_c79
    _c209 = _c207*_c82
    _c210 = _c207*_c91
    _c211 = _c207*_c94
    _c212 = _c208 + _c209 + _c210 + _c211
    _c214 = _c210*_c9
    _c215 = _c211*_c9
    _c216 = _c209*_c36
    _c217 = _c211*_c36
    _c219 = -1/2*_c0*_c207*_c8*_c81*k_sr*track - 1/2*_c0*_c207*_c8*_c93*k_sf*track + _c208*_c45 + _c210*_c45
    _c221 = _c207*_c7
    _c223 = _c207*c_s
    _c224 = 2*_c223
    _c225 = _c224*_c9
    _c227 = _c6**(-1.0)
    _c228 = _c12*_c227
    _c229 = _c228*_c79
    _c230 = _c228*_c82
    _c231 = 2*_c2
    _c232 = 2*_c5
    _c233 = (_c231 + _c232)**(-1.0)
    _c234 = _c233*track
    _c235 = _c234*_c30
    _c236 = _c235*_c82
    _c237 = _c235*_c79
    _c238 = _c227*_c9
    _c239 = _c238*_c91
    _c240 = _c235*_c91
    _c241 = _c239 - _c240
    _c242 = _c238*_c94
    _c243 = _c235*_c94
    _c244 = _c242 + _c243
    _c246 = _c123*_c125
    _c247 = (_c2*n_s + _c5*n_s)**(-1.0)
    _c248 = _c128*_c247
    _c249 = _c125*_c129
    _c250 = _c118*_c227
    _c251 = _c119*_c227
    _c252 = _c115*_c227
    _c253 = _c116*_c227
    _c254 = _c131*_c132
    _c255 = (_c231*n_s + _c232*n_s)**(-1.0)
    _c256 = _c255*track
    _c257 = _c256*_c71
    _c258 = (4*_c2 + 4*_c5)**(-1.0)
    _c259 = _c121*_c258
    _c260 = _c259*_c79
    _c261 = _c259*_c82
    _c262 = _c259*_c91
    _c263 = _c259*_c94
    _c265 = _c132*_c137
    _c266 = _c145*_c256
    _c267 = _c249*_c256
    _c268 = _c254*_c266
    _c269 = _c149*_c79
    _c270 = _c18*_c234
    _c271 = _c269*_c270
    _c272 = _c246*_c266
    _c273 = _c153*_c234
    _c274 = _c149*_c82
    _c275 = _c234*_c91
    _c276 = _c258*_c27
    _c277 = _c276*_c32
    _c278 = _c276*_c91
    _c283 = _c21*_c227
    _c284 = _c227*_c23
    _c285 = _c227*_c29
    _c288 = _c10*_c227
    _c289 = _c235*c_s
    _c290 = -_c289
    _c293 = _c13*_c227
    _c296 = I_roll**(-1.0)
    _c297 = _c296*_c45
    _c298 = _c297*_c79
    _c299 = -_c297*_c82
    _c300 = _c297*_c91
    _c301 = -_c297*_c94
    _c303 = _c296*_c35
    _c304 = _c145*_c303
    _c305 = _c148*_c296
    _c306 = _c35*_c91
    _c308 = _c303*_c71
    _c309 = _c171*_c296
    _c310 = _c172*_c296
    _c311 = _c168*_c296
    _c312 = _c170*_c296
    _c315 = _c296*_c44
    _c317 = _c296*_c46
    _c318 = -_c317
    _c319 = m_u**(-1.0)
    _c320 = _c319*_c91
    _c324 = _c319*c_s
    _c325 = _c324*_c9
    _c326 = _c324*_c36
    _c327 = -_c326
    _c329 = _c324*_c45
    _c331 = _c319*_c94
    _c336 = -_c329
    _c338 = _c319*_c79
    _c342 = _c12*_c324
    _c345 = _c319*_c82
    _A = numpy.zeros((196,) + shape)
    _A[7] = 1
    _A[22] = 1
    _A[37] = 1
    _A[52] = 1
    _A[67] = 1
    _A[82] = 1
    _A[97] = 1
    numpy.negative(_c212, out=_A[98:99])
    numpy.add((1/2)*_c207*_c24*_c3*_c78*k_sr*track + _c207*_c78*_c8*b*k_sr + _c207*_c8*_c81*b*k_sr - _c214 - _c215 - _c216 - _c217, (1/2)*_c207*_c24*_c3*_c90*k_sf*track, out=_A[99:100])
    numpy.negative(_c219, out=_A[100:101])
    _A[101] = _c210
    _A[102] = _c211
    _A[103] = _c208
    _A[104] = _c209
    numpy.negative(_c221, out=_A[105:106])
    numpy.add(-_c225, 2*_c207*_c8*b*c_s, out=_A[106:107])
    _A[108] = _c223
    _A[109] = _c223
    _A[110] = _c223
    _A[111] = _c223
    numpy.add(_c229 + _c230 - _c236 + _c237 - _c241, -_c244, out=_A[112:113])
    numpy.add(_c129*_c255*_c3*_c8*d_sf*k_sf*track + _c131*_c24*_c247*b*d_sr*k_sr + _c137*_c24*_c247*b*d_sr*k_sr + _c137*_c255*_c3*_c8*d_sr*k_sr*track - _c140*_c229 - _c140*_c242 + _c227*_c24*_c3*_c8*_c81*b*k_sr*track - _c246*_c248 - _c246*_c257 - _c248*_c249 - _c250 - _c251 - _c252 - _c253 - _c254*_c257 - _c260 - _c261 - _c262 - _c263, _c227*_c24*_c3*_c8*_c90*a*k_sf*track, out=_A[113:114])
    numpy.add(_c145*_c267 - _c152*_c275 + _c265*_c266 - _c268 + _c271 - _c272 + _c273 + _c277*_c79 + _c277*_c82 + _c277*_c94 + _c278*_c32, -_c270*_c274, out=_A[114:115])
    _A[115] = _c241
    _A[116] = _c244
    numpy.add(-_c229, -_c237, out=_A[117:118])
    numpy.add(_c236, -_c230, out=_A[118:119])
    numpy.add(-_c11*_c227, 2*_c227*_c8*b*c_s, out=_A[119:120])
    numpy.add(-_c283 - _c284, -_c285, out=_A[120:121])
    numpy.multiply(_c227, _c33, out=_A[121:122])
    numpy.add(_c288, _c290, out=_A[122:123])
    numpy.add(_c288, _c289, out=_A[123:124])
    numpy.add(-_c289, -_c293, out=_A[124:125])
    numpy.add(-_c290, -_c293, out=_A[125:126])
    numpy.add(-_c298 - _c299 - _c300, -_c301, out=_A[126:127])
    numpy.add(-_c127*_c304 + _c130*_c304 - _c134*_c304 + _c138*_c304 + _c154*_c296 + _c157*_c296 + _c158*_c296 + _c160*_c296 + _c161*_c296 + _c269*_c305 - _c274*_c305, -_c152*_c296*_c306, out=_A[127:128])
    numpy.add((1/2)*_c124*_c129*_c296*_c3*_c8*d_sf*k_sf*track - _c127*_c308 - _c134*_c308 - _c309 - _c310 - _c311 - _c312, (1/2)*_c124*_c137*_c296*_c3*_c8*d_sr*k_sr*track, out=_A[128:129])
    _A[129] = _c300
    _A[130] = _c301
    _A[131] = _c298
    _A[132] = _c299
    numpy.multiply(_c296, _c33, out=_A[134:135])
    numpy.negative(_c315, out=_A[135:136])
    _A[136] = _c317
    _A[137] = _c318
    _A[138] = _c317
    _A[139] = _c318
    _A[140] = _c320
    numpy.add(_c320*_c9, -_c320*_c36, out=_A[141:142])
    numpy.multiply(_c320, _c45, out=_A[142:143])
    numpy.add(-_c320, _c179*_c319, out=_A[143:144])
    _A[147] = _c324
    numpy.add(_c325, _c327, out=_A[148:149])
    _A[149] = _c329
    numpy.add(-_c324, _c319*_c55, out=_A[150:151])
    _A[154] = _c331
    numpy.add(_c331*_c36, _c331*_c9, out=_A[155:156])
    numpy.multiply(-_c331, _c45, out=_A[156:157])
    numpy.add(-_c331, _c183*_c319, out=_A[158:159])
    _A[161] = _c324
    numpy.add(_c325, _c326, out=_A[162:163])
    _A[163] = _c336
    numpy.add(-_c324, _c319*_c59, out=_A[165:166])
    _A[168] = _c338
    numpy.add(-_c12*_c338, -_c338*_c36, out=_A[169:170])
    numpy.multiply(_c338, _c45, out=_A[170:171])
    numpy.add(-_c338, _c187*_c319, out=_A[173:174])
    _A[175] = _c324
    numpy.add(-_c326, -_c342, out=_A[176:177])
    _A[177] = _c329
    numpy.add(-_c324, _c319*_c65, out=_A[180:181])
    _A[182] = _c345
    numpy.add(-_c12*_c345, (1/2)*_c24*_c3*_c319*_c81*k_sr*track, out=_A[183:184])
    numpy.multiply(-_c345, _c45, out=_A[184:185])
    numpy.add(-_c345, _c191*_c319, out=_A[188:189])
    _A[189] = _c324
    numpy.add(-_c327, -_c342, out=_A[190:191])
    _A[191] = _c336
    numpy.add(-_c324, _c319*_c69, out=_A[195:196])
    _A = numpy.moveaxis(_A.reshape((14, 14) + shape), (0, 1), (-2, -1))
    return _A


def state_input_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Input matrix B of x' = A x + B u.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    equilibrium : array_like, shape (..., coordinates), optional
        The operating point; default: solved by static_equilibrium for these parameters.

    Returns
    -------
    B : numpy.ndarray, shape (..., 14, 8)

    Evaluated at the static equilibrium of the given parameters (see static_equilibrium).
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    I_yaw = numpy.asarray(I_yaw, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    n_s = numpy.asarray(n_s, dtype=float)
    d_sf = numpy.asarray(d_sf, dtype=float)
    d_sr = numpy.asarray(d_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    c_s_rebound = numpy.asarray(c_s_rebound, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    n_t = numpy.asarray(n_t, dtype=float)
    d_tf = numpy.asarray(d_tf, dtype=float)
    d_tr = numpy.asarray(d_tr, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    g = numpy.asarray(g, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    _q = static_equilibrium(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, I_yaw=I_yaw, m_u=m_u, k_sf=k_sf, k_sr=k_sr, n_s=n_s, d_sf=d_sf, d_sr=d_sr, c_s=c_s, c_s_rebound=c_s_rebound, k_t=k_t, n_t=n_t, d_tf=d_tf, d_tr=d_tr, c_t=c_t, a=a, b=b, track=track, g=g, x_d=x_d, y_d=y_d) if equilibrium is None else numpy.asarray(equilibrium, dtype=float)
    z__eq = _q[..., 0]
    theta__eq = _q[..., 1]
    phi__eq = _q[..., 2]
    z_fl__eq = _q[..., 3]
    z_fr__eq = _q[..., 4]
    z_rl__eq = _q[..., 5]
    z_rr__eq = _q[..., 6]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(z__eq), numpy.shape(theta__eq), numpy.shape(phi__eq), numpy.shape(z_fl__eq), numpy.shape(z_fr__eq), numpy.shape(z_rl__eq), numpy.shape(z_rr__eq))
    _c0 = numpy.cos(phi__eq)
    _c1 = _c0**2
    _c2 = I_pitch*_c1
    _c3 = numpy.sin(phi__eq)
    _c4 = _c3**2
    _c5 = I_yaw*_c4
    _c6 = _c2 + _c5
    _c8 = numpy.cos(theta__eq)
    _c9 = _c8*a
    _c10 = _c9*c_s
    _c12 = _c8*b
    _c13 = _c12*c_s
    _c24 = numpy.sin(theta__eq)
    _c30 = _c24*_c3
    _c31 = _c0*_c8
    _c35 = (1/2)*track
    _c45 = _c31*_c35
    _c48 = -c_t
    _c49 = d_tf**(-1.0)
    _c50 = -_c49*z_fl__eq + 1
    _c51 = k_t/n_t
    _c52 = _c51*d_tf
    _c53 = _c52*numpy.where((_c50) > 0, numpy.abs(_c50) ** (n_t), 0.0)
    _c54 = numpy.logical_and.reduce((numpy.greater(_c53, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c55 = numpy.select([_c54,True], [_c48,0], default=numpy.nan)
    _c56 = -_c49*z_fr__eq + 1
    _c57 = _c52*numpy.where((_c56) > 0, numpy.abs(_c56) ** (n_t), 0.0)
    _c58 = numpy.logical_and.reduce((numpy.greater(_c57, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c59 = numpy.select([_c58,True], [_c48,0], default=numpy.nan)
    _c60 = d_tr**(-1.0)
    _c61 = -_c60*z_rl__eq + 1
    _c62 = _c51*d_tr
    _c63 = _c62*numpy.where((_c61) > 0, numpy.abs(_c61) ** (n_t), 0.0)
    _c64 = numpy.logical_and.reduce((numpy.greater(_c63, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c65 = numpy.select([_c64,True], [_c48,0], default=numpy.nan)
    _c66 = -_c60*z_rr__eq + 1
    _c67 = _c62*numpy.where((_c66) > 0, numpy.abs(_c66) ** (n_t), 0.0)
    _c68 = numpy.logical_and.reduce((numpy.greater(_c67, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c69 = numpy.select([_c68,True], [_c48,0], default=numpy.nan)
    _c140 = _c30*track
    _c176 = n_t - 1
    _c177 = k_t*numpy.where((_c50) > 0, numpy.abs(_c50) ** (_c176), 0.0)
    _c181 = k_t*numpy.where((_c56) > 0, numpy.abs(_c56) ** (_c176), 0.0)
    _c185 = k_t*numpy.where((_c61) > 0, numpy.abs(_c61) ** (_c176), 0.0)
    _c189 = k_t*numpy.where((_c66) > 0, numpy.abs(_c66) ** (_c176), 0.0)
    _c199 = numpy.select([_c54,True], [_c177,0], default=numpy.nan)
    _c200 = numpy.select([_c58,True], [_c181,0], default=numpy.nan)
    _c201 = numpy.select([_c64,True], [_c185,0], default=numpy.nan)
    _c202 = numpy.select([_c68,True], [_c189,0], default=numpy.nan)
    _c203 = numpy.select([_c54,True], [c_t,0], default=numpy.nan)
    _c204 = numpy.select([_c58,True], [c_t,0], default=numpy.nan)
    _c205 = numpy.select([_c64,True], [c_t,0], default=numpy.nan)
    _c206 = numpy.select([_c68,True], [c_t,0], default=numpy.nan)
    _c207 = m_s**(-1.0)
    _c223 = _c207*c_s
    _c227 = _c6**(-1.0)
    _c228 = _c12*_c227
    _c231 = 2*_c2
    _c232 = 2*_c5
    _c233 = (_c231 + _c232)**(-1.0)
    _c234 = _c233*track
    _c235 = _c234*_c30
    _c238 = _c227*_c9
    _c296 = I_roll**(-1.0)
    _c297 = _c296*_c45
    _c319 = m_u**(-1.0)
    _c324 = _c319*c_s
    _c351 = _c203*_c319
    _c352 = _c204*_c319
    _c353 = _c205*_c319
    _c354 = _c206*_c319
    _c359 = (_c2*m_u + _c5*m_u)**(-1.0)
    _c360 = _c10*_c359
    _c361 = _c203*_c360
    _c362 = (_c231*m_u + _c232*m_u)**(-1.0)
    _c363 = _c362*c_s
    _c364 = _c140*_c363
    _c365 = _c203*_c364
    _c367 = _c204*_c360
    _c368 = _c204*_c364
    _c370 = _c13*_c359
    _c371 = _c205*_c370
    _c372 = _c205*_c364
    _c375 = -_c235
    _c380 = _c297*_c324
    _c385 = -_c297
    _c386 = m_u**(-2.0)
    _c387 = _c203*_c386
    _c389 = -_c319
    _c390 = _c204*_c386
    _c392 = _c205*_c386
    _c394 = _c206*_c386
    _B = numpy.zeros((112,) + shape)
    _B[24] = _c351
    _B[33] = _c352
    _B[42] = _c353
    _B[51] = _c354
    numpy.multiply(_c223, _c351, out=_B[56:57])
    numpy.multiply(_c223, _c352, out=_B[57:58])
    numpy.multiply(_c223, _c353, out=_B[58:59])
    numpy.multiply(_c223, _c354, out=_B[59:60])
    _B[60] = _c207
    _B[61] = _c207
    _B[62] = _c207
    _B[63] = _c207
    numpy.add(_c361, -_c365, out=_B[64:65])
    numpy.add(_c367, _c368, out=_B[65:66])
    numpy.add(-_c371, -_c372, out=_B[66:67])
    numpy.add(-_c206*_c370, _c206*_c24*_c3*_c362*c_s*track, out=_B[67:68])
    numpy.add(_c238, _c375, out=_B[68:69])
    numpy.add(_c235, _c238, out=_B[69:70])
    numpy.add(-_c228, -_c235, out=_B[70:71])
    numpy.add(-_c228, -_c375, out=_B[71:72])
    numpy.multiply(_c203, _c380, out=_B[72:73])
    numpy.multiply(-_c204, _c380, out=_B[73:74])
    numpy.multiply(_c205, _c380, out=_B[74:75])
    numpy.multiply(-_c206, _c380, out=_B[75:76])
    _B[76] = _c297
    _B[77] = _c385
    _B[78] = _c297
    _B[79] = _c385
    numpy.add(_c199*_c319 + _c387*_c55, -_c387*c_s, out=_B[80:81])
    _B[84] = _c389
    numpy.add(_c200*_c319 + _c390*_c59, -_c390*c_s, out=_B[89:90])
    _B[93] = _c389
    numpy.add(_c201*_c319 + _c392*_c65, -_c392*c_s, out=_B[98:99])
    _B[102] = _c389
    numpy.add(_c202*_c319 + _c394*_c69, -_c394*c_s, out=_B[107:108])
    _B[111] = _c389
    _B = numpy.moveaxis(_B.reshape((14, 8) + shape), (0, 1), (-2, -1))
    return _B


def output_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Output matrix C of y = C x + D u.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    equilibrium : array_like, shape (..., coordinates), optional
        The operating point; default: solved by static_equilibrium for these parameters.

    Returns
    -------
    C : numpy.ndarray, shape (..., 17, 14)

    Evaluated at the static equilibrium of the given parameters (see static_equilibrium).
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    I_yaw = numpy.asarray(I_yaw, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    n_s = numpy.asarray(n_s, dtype=float)
    d_sf = numpy.asarray(d_sf, dtype=float)
    d_sr = numpy.asarray(d_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    c_s_rebound = numpy.asarray(c_s_rebound, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    n_t = numpy.asarray(n_t, dtype=float)
    d_tf = numpy.asarray(d_tf, dtype=float)
    d_tr = numpy.asarray(d_tr, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    g = numpy.asarray(g, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    _q = static_equilibrium(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, I_yaw=I_yaw, m_u=m_u, k_sf=k_sf, k_sr=k_sr, n_s=n_s, d_sf=d_sf, d_sr=d_sr, c_s=c_s, c_s_rebound=c_s_rebound, k_t=k_t, n_t=n_t, d_tf=d_tf, d_tr=d_tr, c_t=c_t, a=a, b=b, track=track, g=g, x_d=x_d, y_d=y_d) if equilibrium is None else numpy.asarray(equilibrium, dtype=float)
    z__eq = _q[..., 0]
    theta__eq = _q[..., 1]
    phi__eq = _q[..., 2]
    z_fl__eq = _q[..., 3]
    z_fr__eq = _q[..., 4]
    z_rl__eq = _q[..., 5]
    z_rr__eq = _q[..., 6]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(z__eq), numpy.shape(theta__eq), numpy.shape(phi__eq), numpy.shape(z_fl__eq), numpy.shape(z_fr__eq), numpy.shape(z_rl__eq), numpy.shape(z_rr__eq))
    _c0 = numpy.cos(phi__eq)
    _c1 = _c0**2
    _c2 = I_pitch*_c1
    _c3 = numpy.sin(phi__eq)
    _c4 = _c3**2
    _c5 = I_yaw*_c4
    _c6 = _c2 + _c5
    _c7 = 4*c_s
    _c8 = numpy.cos(theta__eq)
    _c9 = _c8*a
    _c10 = _c9*c_s
    _c12 = _c8*b
    _c13 = _c12*c_s
    _c14 = 2*_c13
    _c17 = a**2
    _c18 = _c8**2
    _c19 = _c18*c_s
    _c20 = 2*_c19
    _c21 = _c17*_c20
    _c22 = b**2
    _c23 = _c20*_c22
    _c24 = numpy.sin(theta__eq)
    _c25 = _c24**2
    _c26 = _c25*_c4
    _c27 = track**2
    _c28 = _c27*c_s
    _c29 = _c26*_c28
    _c30 = _c24*_c3
    _c31 = _c0*_c8
    _c35 = (1/2)*track
    _c36 = _c30*_c35
    _c43 = _c1*_c27
    _c44 = _c19*_c43
    _c45 = _c31*_c35
    _c49 = d_tf**(-1.0)
    _c50 = -_c49*z_fl__eq + 1
    _c56 = -_c49*z_fr__eq + 1
    _c60 = d_tr**(-1.0)
    _c61 = -_c60*z_rl__eq + 1
    _c66 = -_c60*z_rr__eq + 1
    _c70 = d_sr**(-1.0)
    _c71 = _c3*_c8
    _c72 = _c35*_c70
    _c73 = _c71*_c72
    _c74 = _c70*b
    _c75 = _c24*_c74 - _c70*z__eq + 1
    _c76 = _c70*z_rl__eq - _c73 + _c75
    _c77 = n_s - 1
    _c78 = numpy.where((_c76) > 0, numpy.abs(_c76) ** (_c77), 0.0)
    _c79 = _c78*k_sr
    _c80 = _c70*z_rr__eq + _c73 + _c75
    _c81 = numpy.where((_c80) > 0, numpy.abs(_c80) ** (_c77), 0.0)
    _c82 = _c81*k_sr
    _c83 = d_sf**(-1.0)
    _c84 = _c83*z__eq
    _c85 = _c83*a
    _c86 = _c24*_c85
    _c87 = _c35*_c83
    _c88 = _c71*_c87
    _c89 = _c83*z_fl__eq - _c84 - _c86 - _c88 + 1
    _c90 = numpy.where((_c89) > 0, numpy.abs(_c89) ** (_c77), 0.0)
    _c91 = _c90*k_sf
    _c92 = _c83*z_fr__eq - _c84 - _c86 + _c88 + 1
    _c93 = numpy.where((_c92) > 0, numpy.abs(_c92) ** (_c77), 0.0)
    _c94 = _c93*k_sf
    _c114 = _c17*_c18
    _c115 = _c114*_c91
    _c116 = _c114*_c94
    _c117 = _c18*_c22
    _c118 = _c117*_c79
    _c119 = _c117*_c82
    _c120 = (1/4)*_c91
    _c121 = _c26*_c27
    _c123 = numpy.where((_c89) > 0, numpy.abs(_c89) ** (n_s), 0.0)
    _c124 = n_s**(-1.0)
    _c125 = d_sf*k_sf
    _c126 = _c124*_c125
    _c127 = _c123*_c126
    _c129 = numpy.where((_c92) > 0, numpy.abs(_c92) ** (n_s), 0.0)
    _c130 = _c126*_c129
    _c131 = numpy.where((_c76) > 0, numpy.abs(_c76) ** (n_s), 0.0)
    _c132 = d_sr*k_sr
    _c133 = _c124*_c132
    _c134 = _c131*_c133
    _c137 = numpy.where((_c80) > 0, numpy.abs(_c80) ** (n_s), 0.0)
    _c138 = _c133*_c137
    _c140 = _c30*track
    _c145 = _c0*_c24
    _c148 = _c18*_c35
    _c149 = _c0*b
    _c151 = _c18*a
    _c152 = _c0*_c151
    _c153 = _c152*_c94
    _c155 = (1/4)*_c27
    _c159 = _c120*_c27
    _c167 = _c18*_c43
    _c168 = _c120*_c167
    _c169 = (1/4)*_c167
    _c170 = _c169*_c94
    _c171 = _c169*_c79
    _c172 = _c169*_c82
    _c176 = n_t - 1
    _c177 = k_t*numpy.where((_c50) > 0, numpy.abs(_c50) ** (_c176), 0.0)
    _c181 = k_t*numpy.where((_c56) > 0, numpy.abs(_c56) ** (_c176), 0.0)
    _c185 = k_t*numpy.where((_c61) > 0, numpy.abs(_c61) ** (_c176), 0.0)
    _c189 = k_t*numpy.where((_c66) > 0, numpy.abs(_c66) ** (_c176), 0.0)
    _c193 = -_c36
    _c198 = -_c45
    _c207 = m_s**(-1.0)
    _c208 = _c207*_c79
    _c209 = _c207*_c82
    _c210 = _c207*_c91
    _c211 = _c207*_c94
    _c212 = _c208 + _c209 + _c210 + _c211
    _c214 = _c210*_c9
    _c215 = _c211*_c9
    _c216 = _c209*_c36
    _c217 = _c211*_c36
    _c219 = -1/2*_c0*_c207*_c8*_c81*k_sr*track - 1/2*_c0*_c207*_c8*_c93*k_sf*track + _c208*_c45 + _c210*_c45
    _c221 = _c207*_c7
    _c223 = _c207*c_s
    _c224 = 2*_c223
    _c225 = _c224*_c9
    _c227 = _c6**(-1.0)
    _c228 = _c12*_c227
    _c229 = _c228*_c79
    _c230 = _c228*_c82
    _c231 = 2*_c2
    _c232 = 2*_c5
    _c233 = (_c231 + _c232)**(-1.0)
    _c234 = _c233*track
    _c235 = _c234*_c30
    _c236 = _c235*_c82
    _c237 = _c235*_c79
    _c238 = _c227*_c9
    _c239 = _c238*_c91
    _c240 = _c235*_c91
    _c242 = _c238*_c94
    _c243 = _c235*_c94
    _c246 = _c123*_c125
    _c247 = (_c2*n_s + _c5*n_s)**(-1.0)
    _c249 = _c125*_c129
    _c250 = _c118*_c227
    _c251 = _c119*_c227
    _c252 = _c115*_c227
    _c253 = _c116*_c227
    _c254 = _c131*_c132
    _c255 = (_c231*n_s + _c232*n_s)**(-1.0)
    _c256 = _c255*track
    _c258 = (4*_c2 + 4*_c5)**(-1.0)
    _c259 = _c121*_c258
    _c260 = _c259*_c79
    _c261 = _c259*_c82
    _c262 = _c259*_c91
    _c263 = _c259*_c94
    _c265 = _c132*_c137
    _c266 = _c145*_c256
    _c267 = _c249*_c256
    _c268 = _c254*_c266
    _c269 = _c149*_c79
    _c270 = _c18*_c234
    _c271 = _c269*_c270
    _c272 = _c246*_c266
    _c273 = _c153*_c234
    _c275 = _c234*_c91
    _c276 = _c258*_c27
    _c278 = _c276*_c91
    _c283 = _c21*_c227
    _c284 = _c227*_c23
    _c285 = _c227*_c29
    _c288 = _c10*_c227
    _c289 = _c235*c_s
    _c293 = _c13*_c227
    _c296 = I_roll**(-1.0)
    _c303 = _c296*_c35
    _c305 = _c148*_c296
    _c306 = _c35*_c91
    _c309 = _c171*_c296
    _c310 = _c172*_c296
    _c311 = _c168*_c296
    _c312 = _c170*_c296
    _c315 = _c296*_c44
    _c396 = _c227*x_d
    _c397 = _c396*b
    _c398 = _c18*_c397
    _c399 = _c398*_c82
    _c400 = _c26*y_d
    _c401 = _c234*_c400
    _c402 = _c401*_c82
    _c403 = _c1*y_d
    _c404 = _c305*_c403
    _c405 = _c404*_c82
    _c406 = _c8*x_d
    _c407 = _c236*_c406
    _c408 = _c30*y_d
    _c409 = _c230*_c408
    _c410 = _c151*_c396
    _c411 = _c410*_c91
    _c412 = -_c239*_c408 - _c240*_c406 + _c401*_c91 + _c404*_c91 + _c411
    _c413 = _c410*_c94
    _c414 = -_c242*_c408 + _c243*_c406 - _c401*_c94 - _c404*_c94 + _c413
    _c415 = _c398*_c79
    _c416 = _c229*_c408 - _c237*_c406 + _c401*_c79 + _c404*_c79 - _c415
    _c418 = _c8**3
    _c419 = _c296*_c418
    _c420 = _c35*_c403*_c419
    _c421 = _c420*b
    _c422 = _c303*_c403
    _c423 = _c24*_c8
    _c424 = _c422*_c423
    _c425 = _c254*x_d
    _c426 = _c24*_c247
    _c427 = _c12*_c426
    _c428 = _c265*x_d
    _c429 = _c396*_c418
    _c430 = _c22*_c429
    _c431 = _c426*_c9*x_d
    _c432 = _c17*_c429
    _c433 = _c246*y_d
    _c434 = _c25*_c3
    _c435 = _c247*_c434
    _c436 = _c435*a
    _c437 = _c254*y_d
    _c438 = _c435*b
    _c439 = _c265*y_d
    _c440 = _c18*_c3
    _c441 = _c256*_c440
    _c442 = _c440*x_d
    _c443 = _c400*track
    _c444 = _c4*_c423
    _c445 = _c256*_c444
    _c446 = _c24**3*_c3**3
    _c447 = _c446*y_d
    _c448 = _c276*_c447
    _c449 = _c267*y_d
    _c451 = _c0**3*_c419
    _c452 = _c451*y_d
    _c453 = _c155*_c452
    _c454 = a*x_d
    _c455 = b*x_d
    _c456 = _c0*_c434
    _c457 = _c31*y_d
    _c458 = _c0*_c3*_c305*y_d
    _c464 = _c396*a
    _c466 = 2*c_s
    _c467 = _c28*y_d
    _c470 = _c19*_c464 + _c223 - _c288*_c408
    _c471 = _c401*c_s
    _c472 = _c19*_c422
    _c473 = _c289*_c406
    _c474 = _c471 + _c472 - _c473
    _c477 = _c19*_c397
    _C = numpy.zeros((238,) + shape)
    _C[0] = 1
    _C[15] = 1
    _C[30] = 1
    _C[42] = 1
    numpy.add(_c193, _c9, out=_C[43:44])
    _C[44] = _c45
    _C[45] = -1
    _C[59] = 1
    numpy.negative(_c177, out=_C[73:74])
    _C[84] = 1
    numpy.add(_c36, _c9, out=_C[85:86])
    _C[86] = _c198
    _C[88] = -1
    _C[102] = 1
    numpy.negative(_c181, out=_C[116:117])
    _C[126] = 1
    numpy.add(-_c12, -_c36, out=_C[127:128])
    _C[128] = _c45
    _C[131] = -1
    _C[145] = 1
    numpy.negative(_c185, out=_C[159:160])
    _C[168] = 1
    numpy.add(-_c12, -_c193, out=_C[169:170])
    _C[170] = _c198
    _C[174] = -1
    _C[188] = 1
    numpy.negative(_c189, out=_C[202:203])
    numpy.negative(_c212, out=_C[210:211])
    numpy.add((1/2)*_c207*_c24*_c3*_c78*k_sr*track + _c207*_c78*_c8*b*k_sr + _c207*_c8*_c81*b*k_sr - _c214 - _c215 - _c216 - _c217, (1/2)*_c207*_c24*_c3*_c90*k_sf*track, out=_C[211:212])
    numpy.negative(_c219, out=_C[212:213])
    _C[213] = _c210
    _C[214] = _c211
    _C[215] = _c208
    _C[216] = _c209
    numpy.negative(_c221, out=_C[217:218])
    numpy.add(-_c225, 2*_c207*_c8*b*c_s, out=_C[218:219])
    _C[220] = _c223
    _C[221] = _c223
    _C[222] = _c223
    _C[223] = _c223
    numpy.add(-_c212 + _c399 + _c402 + _c405 - _c407 - _c409 - _c412 - _c414, -_c416, out=_C[224:225])
    numpy.add(_c12*_c208 + _c12*_c209 - _c127*_c424 + _c130*_c424 - _c134*_c424 + _c138*_c424 + _c140*_c399 + _c140*_c411 - _c140*_c413 - _c140*_c415 + _c208*_c36 + _c210*_c36 - _c214 - _c215 - _c216 - _c217 + _c229*_c443 - _c230*_c443 - _c239*_c443 + _c242*_c443 - _c246*_c256*_c442 - _c246*_c431 - _c249*_c431 + _c249*_c436*y_d + _c250*_c408 + _c251*_c408 + _c252*_c408 + _c253*_c408 + _c256*_c433*_c444 - _c260*_c406 - _c261*_c406 - _c262*_c406 - _c263*_c406 + _c267*_c442 + _c278*_c447 + _c309*_c408 + _c310*_c408 + _c311*_c408 + _c312*_c408 + _c420*_c94*a + _c421*_c79 - _c421*_c82 + _c425*_c427 - _c425*_c441 + _c427*_c428 + _c428*_c441 - _c430*_c79 - _c430*_c82 - _c432*_c91 - _c432*_c94 + _c433*_c436 - _c437*_c438 + _c437*_c445 - _c438*_c439 - _c439*_c445 - _c444*_c449 + _c448*_c79 + _c448*_c82 + _c448*_c94, -_c306*_c403*_c419*a, out=_C[225:226])
    numpy.add(_c0*_c123*_c25*_c255*_c3*d_sf*k_sf*track*y_d + (1/2)*_c0*_c124*_c129*_c18*_c296*_c3*d_sf*k_sf*track*y_d + _c0*_c129*_c24*_c255*_c8*d_sf*k_sf*track*x_d + _c0*_c131*_c25*_c255*_c3*d_sr*k_sr*track*y_d + _c0*_c137*_c24*_c255*_c8*d_sr*k_sr*track*x_d + _c0*_c18*_c233*_c24*_c3*_c81*b*k_sr*track*y_d + _c0*_c18*_c233*_c24*_c3*_c90*a*k_sf*track*y_d + _c0*_c18*_c24*_c258*_c27*_c3*_c78*k_sr*x_d + _c0*_c18*_c24*_c258*_c27*_c3*_c81*k_sr*x_d + _c0*_c18*_c24*_c258*_c27*_c3*_c90*k_sf*x_d + _c0*_c18*_c24*_c258*_c27*_c3*_c93*k_sf*x_d + _c0*_c233*_c418*_c78*b*k_sr*track*x_d + _c0*_c233*_c418*_c93*a*k_sf*track*x_d - _c0*_c234*_c418*_c455*_c82 - _c0*_c275*_c418*_c454 - _c127*_c458 - _c134*_c458 - _c159*_c452 - _c219 - _c256*_c439*_c456 - _c260*_c457 - _c261*_c457 - _c262*_c457 - _c263*_c457 - _c268*_c406 - _c271*_c408 - _c272*_c406 - _c273*_c408 - _c449*_c456 - _c453*_c79 - _c453*_c82 - _c453*_c94, (1/2)*_c0*_c124*_c137*_c18*_c296*_c3*d_sr*k_sr*track*y_d, out=_C[226:227])
    numpy.add(_c210, _c412, out=_C[227:228])
    numpy.add(_c211, _c414, out=_C[228:229])
    numpy.add(_c208, _c416, out=_C[229:230])
    numpy.add(_c209 - _c399 - _c402 + _c407 + _c409, -_c405, out=_C[230:231])
    numpy.add(-_c14*_c227*_c408 + 2*_c18*_c227*b*c_s*x_d - _c20*_c464 - _c221, 2*_c227*_c24*_c3*_c8*a*c_s*y_d, out=_C[231:232])
    numpy.add(_c12*_c224 - _c225 + _c283*_c408 + _c284*_c408 - _c285*_c406 + _c315*_c408 - _c430*_c466 - _c432*_c466, _c227*_c446*_c467, out=_C[232:233])
    numpy.add(-_c285*_c457 - _c451*_c467, _c0*_c18*_c227*_c24*_c27*_c3*c_s*x_d, out=_C[233:234])
    numpy.add(_c470, _c474, out=_C[234:235])
    numpy.add(_c470 - _c471 + _c473, -_c472, out=_C[235:236])
    numpy.add(_c223 + _c474 - _c477, _c293*_c408, out=_C[236:237])
    numpy.add(_c207*c_s - _c474 - _c477, _c227*_c24*_c3*_c8*b*c_s*y_d, out=_C[237:238])
    _C = numpy.moveaxis(_C.reshape((17, 14) + shape), (0, 1), (-2, -1))
    return _C


def feedthrough_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Feedthrough matrix D of y = C x + D u.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    equilibrium : array_like, shape (..., coordinates), optional
        The operating point; default: solved by static_equilibrium for these parameters.

    Returns
    -------
    D : numpy.ndarray, shape (..., 17, 8)

    Evaluated at the static equilibrium of the given parameters (see static_equilibrium).
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    I_yaw = numpy.asarray(I_yaw, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    n_s = numpy.asarray(n_s, dtype=float)
    d_sf = numpy.asarray(d_sf, dtype=float)
    d_sr = numpy.asarray(d_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    c_s_rebound = numpy.asarray(c_s_rebound, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    n_t = numpy.asarray(n_t, dtype=float)
    d_tf = numpy.asarray(d_tf, dtype=float)
    d_tr = numpy.asarray(d_tr, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    g = numpy.asarray(g, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    _q = static_equilibrium(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, I_yaw=I_yaw, m_u=m_u, k_sf=k_sf, k_sr=k_sr, n_s=n_s, d_sf=d_sf, d_sr=d_sr, c_s=c_s, c_s_rebound=c_s_rebound, k_t=k_t, n_t=n_t, d_tf=d_tf, d_tr=d_tr, c_t=c_t, a=a, b=b, track=track, g=g, x_d=x_d, y_d=y_d) if equilibrium is None else numpy.asarray(equilibrium, dtype=float)
    z__eq = _q[..., 0]
    theta__eq = _q[..., 1]
    phi__eq = _q[..., 2]
    z_fl__eq = _q[..., 3]
    z_fr__eq = _q[..., 4]
    z_rl__eq = _q[..., 5]
    z_rr__eq = _q[..., 6]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(z__eq), numpy.shape(theta__eq), numpy.shape(phi__eq), numpy.shape(z_fl__eq), numpy.shape(z_fr__eq), numpy.shape(z_rl__eq), numpy.shape(z_rr__eq))
    _c0 = numpy.cos(phi__eq)
    _c1 = _c0**2
    _c2 = I_pitch*_c1
    _c3 = numpy.sin(phi__eq)
    _c4 = _c3**2
    _c5 = I_yaw*_c4
    _c6 = _c2 + _c5
    _c8 = numpy.cos(theta__eq)
    _c9 = _c8*a
    _c10 = _c9*c_s
    _c12 = _c8*b
    _c13 = _c12*c_s
    _c18 = _c8**2
    _c19 = _c18*c_s
    _c24 = numpy.sin(theta__eq)
    _c25 = _c24**2
    _c26 = _c25*_c4
    _c30 = _c24*_c3
    _c35 = (1/2)*track
    _c49 = d_tf**(-1.0)
    _c50 = -_c49*z_fl__eq + 1
    _c51 = k_t/n_t
    _c52 = _c51*d_tf
    _c53 = _c52*numpy.where((_c50) > 0, numpy.abs(_c50) ** (n_t), 0.0)
    _c54 = numpy.logical_and.reduce((numpy.greater(_c53, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c56 = -_c49*z_fr__eq + 1
    _c57 = _c52*numpy.where((_c56) > 0, numpy.abs(_c56) ** (n_t), 0.0)
    _c58 = numpy.logical_and.reduce((numpy.greater(_c57, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c60 = d_tr**(-1.0)
    _c61 = -_c60*z_rl__eq + 1
    _c62 = _c51*d_tr
    _c63 = _c62*numpy.where((_c61) > 0, numpy.abs(_c61) ** (n_t), 0.0)
    _c64 = numpy.logical_and.reduce((numpy.greater(_c63, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c66 = -_c60*z_rr__eq + 1
    _c67 = _c62*numpy.where((_c66) > 0, numpy.abs(_c66) ** (n_t), 0.0)
    _c68 = numpy.logical_and.reduce((numpy.greater(_c67, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c140 = _c30*track
    _c148 = _c18*_c35
    _c151 = _c18*a
    _c176 = n_t - 1
    _c203 = numpy.select([_c54,True], [c_t,0], default=numpy.nan)
    _c204 = numpy.select([_c58,True], [c_t,0], default=numpy.nan)
    _c205 = numpy.select([_c64,True], [c_t,0], default=numpy.nan)
    _c206 = numpy.select([_c68,True], [c_t,0], default=numpy.nan)
    _c207 = m_s**(-1.0)
    _c223 = _c207*c_s
    _c227 = _c6**(-1.0)
    _c228 = _c12*_c227
    _c231 = 2*_c2
    _c232 = 2*_c5
    _c233 = (_c231 + _c232)**(-1.0)
    _c234 = _c233*track
    _c235 = _c234*_c30
    _c238 = _c227*_c9
    _c296 = I_roll**(-1.0)
    _c305 = _c148*_c296
    _c319 = m_u**(-1.0)
    _c324 = _c319*c_s
    _c351 = _c203*_c319
    _c352 = _c204*_c319
    _c353 = _c205*_c319
    _c354 = _c206*_c319
    _c355 = _c223*_c351
    _c356 = _c223*_c352
    _c357 = _c223*_c353
    _c359 = (_c2*m_u + _c5*m_u)**(-1.0)
    _c360 = _c10*_c359
    _c361 = _c203*_c360
    _c362 = (_c231*m_u + _c232*m_u)**(-1.0)
    _c363 = _c362*c_s
    _c364 = _c140*_c363
    _c365 = _c203*_c364
    _c367 = _c204*_c360
    _c368 = _c204*_c364
    _c370 = _c13*_c359
    _c371 = _c205*_c370
    _c372 = _c205*_c364
    _c396 = _c227*x_d
    _c397 = _c396*b
    _c398 = _c18*_c397
    _c400 = _c26*y_d
    _c401 = _c234*_c400
    _c403 = _c1*y_d
    _c404 = _c305*_c403
    _c406 = _c8*x_d
    _c408 = _c30*y_d
    _c410 = _c151*_c396
    _c443 = _c400*track
    _c454 = a*x_d
    _c455 = b*x_d
    _c480 = _c324*_c404
    _c481 = _c19*_c359
    _c482 = _c454*_c481
    _c483 = _c363*_c443
    _c486 = _c455*_c481
    _c489 = _c207 - _c238*_c408 + _c410
    _c490 = _c235*_c406
    _c491 = _c401 + _c404 - _c490
    _D = numpy.zeros((136,) + shape)
    _D[32] = -1
    numpy.multiply(k_t, numpy.where((_c50) > 0, numpy.abs(_c50) ** (_c176), 0.0), out=_D[40:41])
    _D[57] = -1
    numpy.multiply(k_t, numpy.where((_c56) > 0, numpy.abs(_c56) ** (_c176), 0.0), out=_D[65:66])
    _D[82] = -1
    numpy.multiply(k_t, numpy.where((_c61) > 0, numpy.abs(_c61) ** (_c176), 0.0), out=_D[90:91])
    _D[107] = -1
    numpy.multiply(k_t, numpy.where((_c66) > 0, numpy.abs(_c66) ** (_c176), 0.0), out=_D[115:116])
    _D[120] = _c355
    _D[121] = _c356
    _D[122] = _c357
    numpy.multiply(_c223, _c354, out=_D[123:124])
    _D[124] = _c207
    _D[125] = _c207
    _D[126] = _c207
    _D[127] = _c207
    numpy.add(_c203*_c480 + _c203*_c482 + _c203*_c483 + _c355 - _c361*_c408, -_c365*_c406, out=_D[128:129])
    numpy.add(-_c204*_c480 + _c204*_c482 - _c204*_c483 + _c356 + _c368*_c406, -_c367*_c408, out=_D[129:130])
    numpy.add(_c205*_c480 + _c205*_c483 - _c205*_c486 + _c357 + _c371*_c408, -_c372*_c406, out=_D[130:131])
    numpy.add(_c206*_c207*_c319*c_s + _c206*_c24*_c3*_c359*_c8*b*c_s*y_d - _c206*_c480 - _c206*_c483 - _c206*_c486, _c206*_c24*_c3*_c362*_c8*c_s*track*x_d, out=_D[131:132])
    numpy.add(_c489, _c491, out=_D[132:133])
    numpy.add(-_c401 + _c489 + _c490, -_c404, out=_D[133:134])
    numpy.add(_c207 - _c398 + _c491, _c228*_c408, out=_D[134:135])
    numpy.add(_c207 - _c398 - _c491, _c227*_c24*_c3*_c8*b*y_d, out=_D[135:136])
    _D = numpy.moveaxis(_D.reshape((17, 8) + shape), (0, 1), (-2, -1))
    return _D


def state_space(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """State space A, B, C, D in one call (shared subexpressions computed once).

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    equilibrium : array_like, shape (..., coordinates), optional
        The operating point; default: solved by static_equilibrium for these parameters.

    Returns
    -------
    A : numpy.ndarray, shape (..., 14, 14)
    B : numpy.ndarray, shape (..., 14, 8)
    C : numpy.ndarray, shape (..., 17, 14)
    D : numpy.ndarray, shape (..., 17, 8)

    Evaluated at the static equilibrium of the given parameters (see static_equilibrium).
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    I_yaw = numpy.asarray(I_yaw, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    n_s = numpy.asarray(n_s, dtype=float)
    d_sf = numpy.asarray(d_sf, dtype=float)
    d_sr = numpy.asarray(d_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    c_s_rebound = numpy.asarray(c_s_rebound, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    n_t = numpy.asarray(n_t, dtype=float)
    d_tf = numpy.asarray(d_tf, dtype=float)
    d_tr = numpy.asarray(d_tr, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    g = numpy.asarray(g, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    _q = static_equilibrium(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, I_yaw=I_yaw, m_u=m_u, k_sf=k_sf, k_sr=k_sr, n_s=n_s, d_sf=d_sf, d_sr=d_sr, c_s=c_s, c_s_rebound=c_s_rebound, k_t=k_t, n_t=n_t, d_tf=d_tf, d_tr=d_tr, c_t=c_t, a=a, b=b, track=track, g=g, x_d=x_d, y_d=y_d) if equilibrium is None else numpy.asarray(equilibrium, dtype=float)
    z__eq = _q[..., 0]
    theta__eq = _q[..., 1]
    phi__eq = _q[..., 2]
    z_fl__eq = _q[..., 3]
    z_fr__eq = _q[..., 4]
    z_rl__eq = _q[..., 5]
    z_rr__eq = _q[..., 6]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(z__eq), numpy.shape(theta__eq), numpy.shape(phi__eq), numpy.shape(z_fl__eq), numpy.shape(z_fr__eq), numpy.shape(z_rl__eq), numpy.shape(z_rr__eq))
    _c0 = numpy.cos(phi__eq)
    _c1 = _c0**2
    _c2 = I_pitch*_c1
    _c3 = numpy.sin(phi__eq)
    _c4 = _c3**2
    _c5 = I_yaw*_c4
    _c6 = _c2 + _c5
    _c7 = 4*c_s
    _c8 = numpy.cos(theta__eq)
    _c9 = _c8*a
    _c10 = _c9*c_s
    _c11 = 2*_c10
    _c12 = _c8*b
    _c13 = _c12*c_s
    _c14 = 2*_c13
    _c17 = a**2
    _c18 = _c8**2
    _c19 = _c18*c_s
    _c20 = 2*_c19
    _c21 = _c17*_c20
    _c22 = b**2
    _c23 = _c20*_c22
    _c24 = numpy.sin(theta__eq)
    _c25 = _c24**2
    _c26 = _c25*_c4
    _c27 = track**2
    _c28 = _c27*c_s
    _c29 = _c26*_c28
    _c30 = _c24*_c3
    _c31 = _c0*_c8
    _c32 = _c30*_c31
    _c33 = _c28*_c32
    _c35 = (1/2)*track
    _c36 = _c30*_c35
    _c43 = _c1*_c27
    _c44 = _c19*_c43
    _c45 = _c31*_c35
    _c46 = _c45*c_s
    _c48 = -c_t
    _c49 = d_tf**(-1.0)
    _c50 = -_c49*z_fl__eq + 1
    _c51 = k_t/n_t
    _c52 = _c51*d_tf
    _c53 = _c52*numpy.where((_c50) > 0, numpy.abs(_c50) ** (n_t), 0.0)
    _c54 = numpy.logical_and.reduce((numpy.greater(_c53, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c55 = numpy.select([_c54,True], [_c48,0], default=numpy.nan)
    _c56 = -_c49*z_fr__eq + 1
    _c57 = _c52*numpy.where((_c56) > 0, numpy.abs(_c56) ** (n_t), 0.0)
    _c58 = numpy.logical_and.reduce((numpy.greater(_c57, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c59 = numpy.select([_c58,True], [_c48,0], default=numpy.nan)
    _c60 = d_tr**(-1.0)
    _c61 = -_c60*z_rl__eq + 1
    _c62 = _c51*d_tr
    _c63 = _c62*numpy.where((_c61) > 0, numpy.abs(_c61) ** (n_t), 0.0)
    _c64 = numpy.logical_and.reduce((numpy.greater(_c63, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c65 = numpy.select([_c64,True], [_c48,0], default=numpy.nan)
    _c66 = -_c60*z_rr__eq + 1
    _c67 = _c62*numpy.where((_c66) > 0, numpy.abs(_c66) ** (n_t), 0.0)
    _c68 = numpy.logical_and.reduce((numpy.greater(_c67, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c69 = numpy.select([_c68,True], [_c48,0], default=numpy.nan)
    _c70 = d_sr**(-1.0)
    _c71 = _c3*_c8
    _c72 = _c35*_c70
    _c73 = _c71*_c72
    _c74 = _c70*b
    _c75 = _c24*_c74 - _c70*z__eq + 1
    _c76 = _c70*z_rl__eq - _c73 + _c75
    _c77 = n_s - 1
    _c78 = numpy.where((_c76) > 0, numpy.abs(_c76) ** (_c77), 0.0)
    _c79 = _c78*k_sr
    _c80 = _c70*z_rr__eq + _c73 + _c75
    _c81 = numpy.where((_c80) > 0, numpy.abs(_c80) ** (_c77), 0.0)
    _c82 = _c81*k_sr
    _c83 = d_sf**(-1.0)
    _c84 = _c83*z__eq
    _c85 = _c83*a
    _c86 = _c24*_c85
    _c87 = _c35*_c83
    _c88 = _c71*_c87
    _c89 = _c83*z_fl__eq - _c84 - _c86 - _c88 + 1
    _c90 = numpy.where((_c89) > 0, numpy.abs(_c89) ** (_c77), 0.0)
    _c91 = _c90*k_sf
    _c92 = _c83*z_fr__eq - _c84 - _c86 + _c88 + 1
    _c93 = numpy.where((_c92) > 0, numpy.abs(_c92) ** (_c77), 0.0)
    _c94 = _c93*k_sf
    _c114 = _c17*_c18
    _c115 = _c114*_c91
    _c116 = _c114*_c94
    _c117 = _c18*_c22
    _c118 = _c117*_c79
    _c119 = _c117*_c82
    _c120 = (1/4)*_c91
    _c121 = _c26*_c27
    _c123 = numpy.where((_c89) > 0, numpy.abs(_c89) ** (n_s), 0.0)
    _c124 = n_s**(-1.0)
    _c125 = d_sf*k_sf
    _c126 = _c124*_c125
    _c127 = _c123*_c126
    _c128 = _c24*a
    _c129 = numpy.where((_c92) > 0, numpy.abs(_c92) ** (n_s), 0.0)
    _c130 = _c126*_c129
    _c131 = numpy.where((_c76) > 0, numpy.abs(_c76) ** (n_s), 0.0)
    _c132 = d_sr*k_sr
    _c133 = _c124*_c132
    _c134 = _c131*_c133
    _c137 = numpy.where((_c80) > 0, numpy.abs(_c80) ** (n_s), 0.0)
    _c138 = _c133*_c137
    _c140 = _c30*track
    _c145 = _c0*_c24
    _c148 = _c18*_c35
    _c149 = _c0*b
    _c151 = _c18*a
    _c152 = _c0*_c151
    _c153 = _c152*_c94
    _c154 = _c153*_c35
    _c155 = (1/4)*_c27
    _c156 = _c155*_c32
    _c157 = _c156*_c79
    _c158 = _c156*_c82
    _c159 = _c120*_c27
    _c160 = _c159*_c32
    _c161 = _c156*_c94
    _c167 = _c18*_c43
    _c168 = _c120*_c167
    _c169 = (1/4)*_c167
    _c170 = _c169*_c94
    _c171 = _c169*_c79
    _c172 = _c169*_c82
    _c176 = n_t - 1
    _c177 = k_t*numpy.where((_c50) > 0, numpy.abs(_c50) ** (_c176), 0.0)
    _c178 = -_c177
    _c179 = numpy.select([_c54,True], [_c178,0], default=numpy.nan)
    _c181 = k_t*numpy.where((_c56) > 0, numpy.abs(_c56) ** (_c176), 0.0)
    _c182 = -_c181
    _c183 = numpy.select([_c58,True], [_c182,0], default=numpy.nan)
    _c185 = k_t*numpy.where((_c61) > 0, numpy.abs(_c61) ** (_c176), 0.0)
    _c186 = -_c185
    _c187 = numpy.select([_c64,True], [_c186,0], default=numpy.nan)
    _c189 = k_t*numpy.where((_c66) > 0, numpy.abs(_c66) ** (_c176), 0.0)
    _c190 = -_c189
    _c191 = numpy.select([_c68,True], [_c190,0], default=numpy.nan)
    _c193 = -_c36
    _c198 = -_c45
    _c199 = numpy.select([_c54,True], [_c177,0], default=numpy.nan)
    _c200 = numpy.select([_c58,True], [_c181,0], default=numpy.nan)
    _c201 = numpy.select([_c64,True], [_c185,0], default=numpy.nan)
    _c202 = numpy.select([_c68,True], [_c189,0], default=numpy.nan)
    _c203 = numpy.select([_c54,True], [c_t,0], default=numpy.nan)
    _c204 = numpy.select([_c58,True], [c_t,0], default=numpy.nan)
    _c205 = numpy.select([_c64,True], [c_t,0], default=numpy.nan)
    _c206 = numpy.select([_c68,True], [c_t,0], default=numpy.nan)
    _c207 = m_s**(-1.0)
    _c208 = _c207*_c79
    _c209 = _c207*_c82
    _c210 = _c207*_c91
    _c211 = _c207*_c94
    _c212 = _c208 + _c209 + _c210 + _c211
    _c213 = -_c212
    _c214 = _c210*_c9
    _c215 = _c211*_c9
    _c216 = _c209*_c36
    _c217 = _c211*_c36
    _c218 = (1/2)*_c207*_c24*_c3*_c78*k_sr*track + (1/2)*_c207*_c24*_c3*_c90*k_sf*track + _c207*_c78*_c8*b*k_sr + _c207*_c8*_c81*b*k_sr - _c214 - _c215 - _c216 - _c217
    _c219 = -1/2*_c0*_c207*_c8*_c81*k_sr*track - 1/2*_c0*_c207*_c8*_c93*k_sf*track + _c208*_c45 + _c210*_c45
    _c220 = -_c219
    _c221 = _c207*_c7
    _c222 = -_c221
    _c223 = _c207*c_s
    _c224 = 2*_c223
    _c225 = _c224*_c9
    _c226 = 2*_c207*_c8*b*c_s - _c225
    _c227 = _c6**(-1.0)
    _c228 = _c12*_c227
    _c229 = _c228*_c79
    _c230 = _c228*_c82
    _c231 = 2*_c2
    _c232 = 2*_c5
    _c233 = (_c231 + _c232)**(-1.0)
    _c234 = _c233*track
    _c235 = _c234*_c30
    _c236 = _c235*_c82
    _c237 = _c235*_c79
    _c238 = _c227*_c9
    _c239 = _c238*_c91
    _c240 = _c235*_c91
    _c241 = _c239 - _c240
    _c242 = _c238*_c94
    _c243 = _c235*_c94
    _c244 = _c242 + _c243
    _c246 = _c123*_c125
    _c247 = (_c2*n_s + _c5*n_s)**(-1.0)
    _c248 = _c128*_c247
    _c249 = _c125*_c129
    _c250 = _c118*_c227
    _c251 = _c119*_c227
    _c252 = _c115*_c227
    _c253 = _c116*_c227
    _c254 = _c131*_c132
    _c255 = (_c231*n_s + _c232*n_s)**(-1.0)
    _c256 = _c255*track
    _c257 = _c256*_c71
    _c258 = (4*_c2 + 4*_c5)**(-1.0)
    _c259 = _c121*_c258
    _c260 = _c259*_c79
    _c261 = _c259*_c82
    _c262 = _c259*_c91
    _c263 = _c259*_c94
    _c265 = _c132*_c137
    _c266 = _c145*_c256
    _c267 = _c249*_c256
    _c268 = _c254*_c266
    _c269 = _c149*_c79
    _c270 = _c18*_c234
    _c271 = _c269*_c270
    _c272 = _c246*_c266
    _c273 = _c153*_c234
    _c274 = _c149*_c82
    _c275 = _c234*_c91
    _c276 = _c258*_c27
    _c277 = _c276*_c32
    _c278 = _c276*_c91
    _c283 = _c21*_c227
    _c284 = _c227*_c23
    _c285 = _c227*_c29
    _c288 = _c10*_c227
    _c289 = _c235*c_s
    _c290 = -_c289
    _c293 = _c13*_c227
    _c296 = I_roll**(-1.0)
    _c297 = _c296*_c45
    _c298 = _c297*_c79
    _c299 = -_c297*_c82
    _c300 = _c297*_c91
    _c301 = -_c297*_c94
    _c303 = _c296*_c35
    _c304 = _c145*_c303
    _c305 = _c148*_c296
    _c306 = _c35*_c91
    _c308 = _c303*_c71
    _c309 = _c171*_c296
    _c310 = _c172*_c296
    _c311 = _c168*_c296
    _c312 = _c170*_c296
    _c315 = _c296*_c44
    _c317 = _c296*_c46
    _c318 = -_c317
    _c319 = m_u**(-1.0)
    _c320 = _c319*_c91
    _c324 = _c319*c_s
    _c325 = _c324*_c9
    _c326 = _c324*_c36
    _c327 = -_c326
    _c329 = _c324*_c45
    _c331 = _c319*_c94
    _c336 = -_c329
    _c338 = _c319*_c79
    _c342 = _c12*_c324
    _c345 = _c319*_c82
    _c351 = _c203*_c319
    _c352 = _c204*_c319
    _c353 = _c205*_c319
    _c354 = _c206*_c319
    _c355 = _c223*_c351
    _c356 = _c223*_c352
    _c357 = _c223*_c353
    _c358 = _c223*_c354
    _c359 = (_c2*m_u + _c5*m_u)**(-1.0)
    _c360 = _c10*_c359
    _c361 = _c203*_c360
    _c362 = (_c231*m_u + _c232*m_u)**(-1.0)
    _c363 = _c362*c_s
    _c364 = _c140*_c363
    _c365 = _c203*_c364
    _c367 = _c204*_c360
    _c368 = _c204*_c364
    _c370 = _c13*_c359
    _c371 = _c205*_c370
    _c372 = _c205*_c364
    _c375 = -_c235
    _c380 = _c297*_c324
    _c385 = -_c297
    _c386 = m_u**(-2.0)
    _c387 = _c203*_c386
    _c389 = -_c319
    _c390 = _c204*_c386
    _c392 = _c205*_c386
    _c394 = _c206*_c386
    _c396 = _c227*x_d
    _c397 = _c396*b
    _c398 = _c18*_c397
    _c399 = _c398*_c82
    _c400 = _c26*y_d
    _c401 = _c234*_c400
    _c402 = _c401*_c82
    _c403 = _c1*y_d
    _c404 = _c305*_c403
    _c405 = _c404*_c82
    _c406 = _c8*x_d
    _c407 = _c236*_c406
    _c408 = _c30*y_d
    _c409 = _c230*_c408
    _c410 = _c151*_c396
    _c411 = _c410*_c91
    _c412 = -_c239*_c408 - _c240*_c406 + _c401*_c91 + _c404*_c91 + _c411
    _c413 = _c410*_c94
    _c414 = -_c242*_c408 + _c243*_c406 - _c401*_c94 - _c404*_c94 + _c413
    _c415 = _c398*_c79
    _c416 = _c229*_c408 - _c237*_c406 + _c401*_c79 + _c404*_c79 - _c415
    _c418 = _c8**3
    _c419 = _c296*_c418
    _c420 = _c35*_c403*_c419
    _c421 = _c420*b
    _c422 = _c303*_c403
    _c423 = _c24*_c8
    _c424 = _c422*_c423
    _c425 = _c254*x_d
    _c426 = _c24*_c247
    _c427 = _c12*_c426
    _c428 = _c265*x_d
    _c429 = _c396*_c418
    _c430 = _c22*_c429
    _c431 = _c426*_c9*x_d
    _c432 = _c17*_c429
    _c433 = _c246*y_d
    _c434 = _c25*_c3
    _c435 = _c247*_c434
    _c436 = _c435*a
    _c437 = _c254*y_d
    _c438 = _c435*b
    _c439 = _c265*y_d
    _c440 = _c18*_c3
    _c441 = _c256*_c440
    _c442 = _c440*x_d
    _c443 = _c400*track
    _c444 = _c4*_c423
    _c445 = _c256*_c444
    _c446 = _c24**3*_c3**3
    _c447 = _c446*y_d
    _c448 = _c276*_c447
    _c449 = _c267*y_d
    _c451 = _c0**3*_c419
    _c452 = _c451*y_d
    _c453 = _c155*_c452
    _c454 = a*x_d
    _c455 = b*x_d
    _c456 = _c0*_c434
    _c457 = _c31*y_d
    _c458 = _c0*_c3*_c305*y_d
    _c464 = _c396*a
    _c466 = 2*c_s
    _c467 = _c28*y_d
    _c470 = _c19*_c464 + _c223 - _c288*_c408
    _c471 = _c401*c_s
    _c472 = _c19*_c422
    _c473 = _c289*_c406
    _c474 = _c471 + _c472 - _c473
    _c477 = _c19*_c397
    _c480 = _c324*_c404
    _c481 = _c19*_c359
    _c482 = _c454*_c481
    _c483 = _c363*_c443
    _c486 = _c455*_c481
    _c489 = _c207 - _c238*_c408 + _c410
    _c490 = _c235*_c406
    _c491 = _c401 + _c404 - _c490
    _A = numpy.zeros((196,) + shape)
    _A[7] = 1
    _A[22] = 1
    _A[37] = 1
    _A[52] = 1
    _A[67] = 1
    _A[82] = 1
    _A[97] = 1
    _A[98] = _c213
    _A[99] = _c218
    _A[100] = _c220
    _A[101] = _c210
    _A[102] = _c211
    _A[103] = _c208
    _A[104] = _c209
    _A[105] = _c222
    _A[106] = _c226
    _A[108] = _c223
    _A[109] = _c223
    _A[110] = _c223
    _A[111] = _c223
    numpy.add(_c229 + _c230 - _c236 + _c237 - _c241, -_c244, out=_A[112:113])
    numpy.add(_c129*_c255*_c3*_c8*d_sf*k_sf*track + _c131*_c24*_c247*b*d_sr*k_sr + _c137*_c24*_c247*b*d_sr*k_sr + _c137*_c255*_c3*_c8*d_sr*k_sr*track - _c140*_c229 - _c140*_c242 + _c227*_c24*_c3*_c8*_c81*b*k_sr*track - _c246*_c248 - _c246*_c257 - _c248*_c249 - _c250 - _c251 - _c252 - _c253 - _c254*_c257 - _c260 - _c261 - _c262 - _c263, _c227*_c24*_c3*_c8*_c90*a*k_sf*track, out=_A[113:114])
    numpy.add(_c145*_c267 - _c152*_c275 + _c265*_c266 - _c268 + _c271 - _c272 + _c273 + _c277*_c79 + _c277*_c82 + _c277*_c94 + _c278*_c32, -_c270*_c274, out=_A[114:115])
    _A[115] = _c241
    _A[116] = _c244
    numpy.add(-_c229, -_c237, out=_A[117:118])
    numpy.add(_c236, -_c230, out=_A[118:119])
    numpy.add(-_c11*_c227, 2*_c227*_c8*b*c_s, out=_A[119:120])
    numpy.add(-_c283 - _c284, -_c285, out=_A[120:121])
    numpy.multiply(_c227, _c33, out=_A[121:122])
    numpy.add(_c288, _c290, out=_A[122:123])
    numpy.add(_c288, _c289, out=_A[123:124])
    numpy.add(-_c289, -_c293, out=_A[124:125])
    numpy.add(-_c290, -_c293, out=_A[125:126])
    numpy.add(-_c298 - _c299 - _c300, -_c301, out=_A[126:127])
    numpy.add(-_c127*_c304 + _c130*_c304 - _c134*_c304 + _c138*_c304 + _c154*_c296 + _c157*_c296 + _c158*_c296 + _c160*_c296 + _c161*_c296 + _c269*_c305 - _c274*_c305, -_c152*_c296*_c306, out=_A[127:128])
    numpy.add((1/2)*_c124*_c129*_c296*_c3*_c8*d_sf*k_sf*track - _c127*_c308 - _c134*_c308 - _c309 - _c310 - _c311 - _c312, (1/2)*_c124*_c137*_c296*_c3*_c8*d_sr*k_sr*track, out=_A[128:129])
    _A[129] = _c300
    _A[130] = _c301
    _A[131] = _c298
    _A[132] = _c299
    numpy.multiply(_c296, _c33, out=_A[134:135])
    numpy.negative(_c315, out=_A[135:136])
    _A[136] = _c317
    _A[137] = _c318
    _A[138] = _c317
    _A[139] = _c318
    _A[140] = _c320
    numpy.add(_c320*_c9, -_c320*_c36, out=_A[141:142])
    numpy.multiply(_c320, _c45, out=_A[142:143])
    numpy.add(-_c320, _c179*_c319, out=_A[143:144])
    _A[147] = _c324
    numpy.add(_c325, _c327, out=_A[148:149])
    _A[149] = _c329
    numpy.add(-_c324, _c319*_c55, out=_A[150:151])
    _A[154] = _c331
    numpy.add(_c331*_c36, _c331*_c9, out=_A[155:156])
    numpy.multiply(-_c331, _c45, out=_A[156:157])
    numpy.add(-_c331, _c183*_c319, out=_A[158:159])
    _A[161] = _c324
    numpy.add(_c325, _c326, out=_A[162:163])
    _A[163] = _c336
    numpy.add(-_c324, _c319*_c59, out=_A[165:166])
    _A[168] = _c338
    numpy.add(-_c12*_c338, -_c338*_c36, out=_A[169:170])
    numpy.multiply(_c338, _c45, out=_A[170:171])
    numpy.add(-_c338, _c187*_c319, out=_A[173:174])
    _A[175] = _c324
    numpy.add(-_c326, -_c342, out=_A[176:177])
    _A[177] = _c329
    numpy.add(-_c324, _c319*_c65, out=_A[180:181])
    _A[182] = _c345
    numpy.add(-_c12*_c345, (1/2)*_c24*_c3*_c319*_c81*k_sr*track, out=_A[183:184])
    numpy.multiply(-_c345, _c45, out=_A[184:185])
    numpy.add(-_c345, _c191*_c319, out=_A[188:189])
    _A[189] = _c324
    numpy.add(-_c327, -_c342, out=_A[190:191])
    _A[191] = _c336
    numpy.add(-_c324, _c319*_c69, out=_A[195:196])
    _A = numpy.moveaxis(_A.reshape((14, 14) + shape), (0, 1), (-2, -1))
    _B = numpy.zeros((112,) + shape)
    _B[24] = _c351
    _B[33] = _c352
    _B[42] = _c353
    _B[51] = _c354
    _B[56] = _c355
    _B[57] = _c356
    _B[58] = _c357
    _B[59] = _c358
    _B[60] = _c207
    _B[61] = _c207
    _B[62] = _c207
    _B[63] = _c207
    numpy.add(_c361, -_c365, out=_B[64:65])
    numpy.add(_c367, _c368, out=_B[65:66])
    numpy.add(-_c371, -_c372, out=_B[66:67])
    numpy.add(-_c206*_c370, _c206*_c24*_c3*_c362*c_s*track, out=_B[67:68])
    numpy.add(_c238, _c375, out=_B[68:69])
    numpy.add(_c235, _c238, out=_B[69:70])
    numpy.add(-_c228, -_c235, out=_B[70:71])
    numpy.add(-_c228, -_c375, out=_B[71:72])
    numpy.multiply(_c203, _c380, out=_B[72:73])
    numpy.multiply(-_c204, _c380, out=_B[73:74])
    numpy.multiply(_c205, _c380, out=_B[74:75])
    numpy.multiply(-_c206, _c380, out=_B[75:76])
    _B[76] = _c297
    _B[77] = _c385
    _B[78] = _c297
    _B[79] = _c385
    numpy.add(_c199*_c319 + _c387*_c55, -_c387*c_s, out=_B[80:81])
    _B[84] = _c389
    numpy.add(_c200*_c319 + _c390*_c59, -_c390*c_s, out=_B[89:90])
    _B[93] = _c389
    numpy.add(_c201*_c319 + _c392*_c65, -_c392*c_s, out=_B[98:99])
    _B[102] = _c389
    numpy.add(_c202*_c319 + _c394*_c69, -_c394*c_s, out=_B[107:108])
    _B[111] = _c389
    _B = numpy.moveaxis(_B.reshape((14, 8) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((238,) + shape)
    _C[0] = 1
    _C[15] = 1
    _C[30] = 1
    _C[42] = 1
    numpy.add(_c193, _c9, out=_C[43:44])
    _C[44] = _c45
    _C[45] = -1
    _C[59] = 1
    _C[73] = _c178
    _C[84] = 1
    numpy.add(_c36, _c9, out=_C[85:86])
    _C[86] = _c198
    _C[88] = -1
    _C[102] = 1
    _C[116] = _c182
    _C[126] = 1
    numpy.add(-_c12, -_c36, out=_C[127:128])
    _C[128] = _c45
    _C[131] = -1
    _C[145] = 1
    _C[159] = _c186
    _C[168] = 1
    numpy.add(-_c12, -_c193, out=_C[169:170])
    _C[170] = _c198
    _C[174] = -1
    _C[188] = 1
    _C[202] = _c190
    _C[210] = _c213
    _C[211] = _c218
    _C[212] = _c220
    _C[213] = _c210
    _C[214] = _c211
    _C[215] = _c208
    _C[216] = _c209
    _C[217] = _c222
    _C[218] = _c226
    _C[220] = _c223
    _C[221] = _c223
    _C[222] = _c223
    _C[223] = _c223
    numpy.add(-_c212 + _c399 + _c402 + _c405 - _c407 - _c409 - _c412 - _c414, -_c416, out=_C[224:225])
    numpy.add(_c12*_c208 + _c12*_c209 - _c127*_c424 + _c130*_c424 - _c134*_c424 + _c138*_c424 + _c140*_c399 + _c140*_c411 - _c140*_c413 - _c140*_c415 + _c208*_c36 + _c210*_c36 - _c214 - _c215 - _c216 - _c217 + _c229*_c443 - _c230*_c443 - _c239*_c443 + _c242*_c443 - _c246*_c256*_c442 - _c246*_c431 - _c249*_c431 + _c249*_c436*y_d + _c250*_c408 + _c251*_c408 + _c252*_c408 + _c253*_c408 + _c256*_c433*_c444 - _c260*_c406 - _c261*_c406 - _c262*_c406 - _c263*_c406 + _c267*_c442 + _c278*_c447 + _c309*_c408 + _c310*_c408 + _c311*_c408 + _c312*_c408 + _c420*_c94*a + _c421*_c79 - _c421*_c82 + _c425*_c427 - _c425*_c441 + _c427*_c428 + _c428*_c441 - _c430*_c79 - _c430*_c82 - _c432*_c91 - _c432*_c94 + _c433*_c436 - _c437*_c438 + _c437*_c445 - _c438*_c439 - _c439*_c445 - _c444*_c449 + _c448*_c79 + _c448*_c82 + _c448*_c94, -_c306*_c403*_c419*a, out=_C[225:226])
    numpy.add(_c0*_c123*_c25*_c255*_c3*d_sf*k_sf*track*y_d + (1/2)*_c0*_c124*_c129*_c18*_c296*_c3*d_sf*k_sf*track*y_d + _c0*_c129*_c24*_c255*_c8*d_sf*k_sf*track*x_d + _c0*_c131*_c25*_c255*_c3*d_sr*k_sr*track*y_d + _c0*_c137*_c24*_c255*_c8*d_sr*k_sr*track*x_d + _c0*_c18*_c233*_c24*_c3*_c81*b*k_sr*track*y_d + _c0*_c18*_c233*_c24*_c3*_c90*a*k_sf*track*y_d + _c0*_c18*_c24*_c258*_c27*_c3*_c78*k_sr*x_d + _c0*_c18*_c24*_c258*_c27*_c3*_c81*k_sr*x_d + _c0*_c18*_c24*_c258*_c27*_c3*_c90*k_sf*x_d + _c0*_c18*_c24*_c258*_c27*_c3*_c93*k_sf*x_d + _c0*_c233*_c418*_c78*b*k_sr*track*x_d + _c0*_c233*_c418*_c93*a*k_sf*track*x_d - _c0*_c234*_c418*_c455*_c82 - _c0*_c275*_c418*_c454 - _c127*_c458 - _c134*_c458 - _c159*_c452 - _c219 - _c256*_c439*_c456 - _c260*_c457 - _c261*_c457 - _c262*_c457 - _c263*_c457 - _c268*_c406 - _c271*_c408 - _c272*_c406 - _c273*_c408 - _c449*_c456 - _c453*_c79 - _c453*_c82 - _c453*_c94, (1/2)*_c0*_c124*_c137*_c18*_c296*_c3*d_sr*k_sr*track*y_d, out=_C[226:227])
    numpy.add(_c210, _c412, out=_C[227:228])
    numpy.add(_c211, _c414, out=_C[228:229])
    numpy.add(_c208, _c416, out=_C[229:230])
    numpy.add(_c209 - _c399 - _c402 + _c407 + _c409, -_c405, out=_C[230:231])
    numpy.add(-_c14*_c227*_c408 + 2*_c18*_c227*b*c_s*x_d - _c20*_c464 - _c221, 2*_c227*_c24*_c3*_c8*a*c_s*y_d, out=_C[231:232])
    numpy.add(_c12*_c224 - _c225 + _c283*_c408 + _c284*_c408 - _c285*_c406 + _c315*_c408 - _c430*_c466 - _c432*_c466, _c227*_c446*_c467, out=_C[232:233])
    numpy.add(-_c285*_c457 - _c451*_c467, _c0*_c18*_c227*_c24*_c27*_c3*c_s*x_d, out=_C[233:234])
    numpy.add(_c470, _c474, out=_C[234:235])
    numpy.add(_c470 - _c471 + _c473, -_c472, out=_C[235:236])
    numpy.add(_c223 + _c474 - _c477, _c293*_c408, out=_C[236:237])
    numpy.add(_c207*c_s - _c474 - _c477, _c227*_c24*_c3*_c8*b*c_s*y_d, out=_C[237:238])
    _C = numpy.moveaxis(_C.reshape((17, 14) + shape), (0, 1), (-2, -1))
    _D = numpy.zeros((136,) + shape)
    _D[32] = -1
    _D[40] = _c177
    _D[57] = -1
    _D[65] = _c181
    _D[82] = -1
    _D[90] = _c185
    _D[107] = -1
    _D[115] = _c189
    _D[120] = _c355
    _D[121] = _c356
    _D[122] = _c357
    _D[123] = _c358
    _D[124] = _c207
    _D[125] = _c207
    _D[126] = _c207
    _D[127] = _c207
    numpy.add(_c203*_c480 + _c203*_c482 + _c203*_c483 + _c355 - _c361*_c408, -_c365*_c406, out=_D[128:129])
    numpy.add(-_c204*_c480 + _c204*_c482 - _c204*_c483 + _c356 + _c368*_c406, -_c367*_c408, out=_D[129:130])
    numpy.add(_c205*_c480 + _c205*_c483 - _c205*_c486 + _c357 + _c371*_c408, -_c372*_c406, out=_D[130:131])
    numpy.add(_c206*_c207*_c319*c_s + _c206*_c24*_c3*_c359*_c8*b*c_s*y_d - _c206*_c480 - _c206*_c483 - _c206*_c486, _c206*_c24*_c3*_c362*_c8*c_s*track*x_d, out=_D[131:132])
    numpy.add(_c489, _c491, out=_D[132:133])
    numpy.add(-_c401 + _c489 + _c490, -_c404, out=_D[133:134])
    numpy.add(_c207 - _c398 + _c491, _c228*_c408, out=_D[134:135])
    numpy.add(_c207 - _c398 - _c491, _c227*_c24*_c3*_c8*b*y_d, out=_D[135:136])
    _D = numpy.moveaxis(_D.reshape((17, 8) + shape), (0, 1), (-2, -1))
    return _A, _B, _C, _D


def rhs(state, inputs, input_rates, *, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4):
    """Nonlinear right-hand side x' = F(x, u, u') with x = [q, q'] (Newton form).

    Parameters
    ----------
    state : array_like, shape (..., 14)
        [z, theta, phi, z_fl, z_fr, z_rl, z_rr, z_dot, theta_dot, phi_dot, z_fl_dot, z_fr_dot, z_rl_dot, z_rr_dot] (SI)
    inputs : array_like, shape (..., 8)
        [r_fl [m], r_fr [m], r_rl [m], r_rr [m], u_fl [N], u_fr [N], u_rl [N], u_rr [N]]
    input_rates : array_like, shape (..., 8)
        time derivatives of the inputs, same order
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]

    Returns
    -------
    xdot : numpy.ndarray, shape (..., 14)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    I_yaw = numpy.asarray(I_yaw, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    n_s = numpy.asarray(n_s, dtype=float)
    d_sf = numpy.asarray(d_sf, dtype=float)
    d_sr = numpy.asarray(d_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    c_s_rebound = numpy.asarray(c_s_rebound, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    n_t = numpy.asarray(n_t, dtype=float)
    d_tf = numpy.asarray(d_tf, dtype=float)
    d_tr = numpy.asarray(d_tr, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    g = numpy.asarray(g, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    z = state[..., 0]
    theta = state[..., 1]
    phi = state[..., 2]
    z_fl = state[..., 3]
    z_fr = state[..., 4]
    z_rl = state[..., 5]
    z_rr = state[..., 6]
    z__dot = state[..., 7]
    theta__dot = state[..., 8]
    phi__dot = state[..., 9]
    z_fl__dot = state[..., 10]
    z_fr__dot = state[..., 11]
    z_rl__dot = state[..., 12]
    z_rr__dot = state[..., 13]
    r_fl = inputs[..., 0]
    r_fr = inputs[..., 1]
    r_rl = inputs[..., 2]
    r_rr = inputs[..., 3]
    u_fl = inputs[..., 4]
    u_fr = inputs[..., 5]
    u_rl = inputs[..., 6]
    u_rr = inputs[..., 7]
    r_fl__dot = input_rates[..., 0]
    r_fr__dot = input_rates[..., 1]
    r_rl__dot = input_rates[..., 2]
    r_rr__dot = input_rates[..., 3]
    u_fl__dot = input_rates[..., 4]
    u_fr__dot = input_rates[..., 5]
    u_rl__dot = input_rates[..., 6]
    u_rr__dot = input_rates[..., 7]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(z), numpy.shape(theta), numpy.shape(phi), numpy.shape(z_fl), numpy.shape(z_fr), numpy.shape(z_rl), numpy.shape(z_rr), numpy.shape(z__dot), numpy.shape(theta__dot), numpy.shape(phi__dot), numpy.shape(z_fl__dot), numpy.shape(z_fr__dot), numpy.shape(z_rl__dot), numpy.shape(z_rr__dot), numpy.shape(r_fl), numpy.shape(r_fr), numpy.shape(r_rl), numpy.shape(r_rr), numpy.shape(u_fl), numpy.shape(u_fr), numpy.shape(u_rl), numpy.shape(u_rr), numpy.shape(r_fl__dot), numpy.shape(r_fr__dot), numpy.shape(r_rl__dot), numpy.shape(r_rr__dot), numpy.shape(u_fl__dot), numpy.shape(u_fr__dot), numpy.shape(u_rl__dot), numpy.shape(u_rr__dot))
    _c35 = (1/2)*track
    _c49 = d_tf**(-1.0)
    _c51 = k_t/n_t
    _c52 = _c51*d_tf
    _c60 = d_tr**(-1.0)
    _c62 = _c51*d_tr
    _c70 = d_sr**(-1.0)
    _c83 = d_sf**(-1.0)
    _c124 = n_s**(-1.0)
    _c125 = d_sf*k_sf
    _c126 = _c124*_c125
    _c132 = d_sr*k_sr
    _c133 = _c124*_c132
    _c207 = m_s**(-1.0)
    _c296 = I_roll**(-1.0)
    _c319 = m_u**(-1.0)
    _c496 = -g*m_s
    _c497 = numpy.cos(theta)
    _c498 = _c497*theta__dot
    _c499 = _c498*a
    _c500 = _c499*c_s + c_s*z__dot
    _c501 = numpy.cos(phi)
    _c502 = _c35*_c501
    _c503 = _c497*_c502
    _c504 = _c503*phi__dot
    _c505 = _c504*c_s
    _c506 = numpy.sin(theta)
    _c507 = numpy.sin(phi)
    _c508 = _c506*_c507
    _c509 = _c35*_c508
    _c510 = _c509*theta__dot
    _c511 = _c510*c_s
    _c512 = _c505 - _c511
    _c513 = _c499 + z__dot
    _c514 = _c504 - _c510
    _c515 = numpy.less_equal(_c513 + _c514 - z_fl__dot, 0)
    _c516 = _c499*c_s_rebound + c_s_rebound*z__dot
    _c517 = _c504*c_s_rebound
    _c518 = _c510*c_s_rebound
    _c519 = _c517 - _c518
    _c520 = numpy.select([_c515,True], [_c500 + _c512 - c_s*z_fl__dot,_c516 + _c519 - c_s_rebound*z_fl__dot], default=numpy.nan)
    _c521 = _c83*z
    _c522 = _c506*a
    _c523 = _c522*_c83
    _c524 = _c497*_c507
    _c525 = _c35*_c524
    _c526 = _c525*_c83
    _c527 = -_c521 - _c523 - _c526 + _c83*z_fl + 1
    _c528 = numpy.where((_c527) > 0, numpy.abs(_c527) ** (n_s), 0.0)
    _c529 = _c126*_c528
    _c530 = -_c520 + _c529 + u_fl
    _c531 = -_c505 + _c511
    _c532 = -_c504 + _c510
    _c533 = numpy.less_equal(_c513 + _c532 - z_fr__dot, 0)
    _c534 = -_c517 + _c518
    _c535 = numpy.select([_c533,True], [_c500 + _c531 - c_s*z_fr__dot,_c516 + _c534 - c_s_rebound*z_fr__dot], default=numpy.nan)
    _c536 = -_c521 - _c523 + _c526 + _c83*z_fr + 1
    _c537 = numpy.where((_c536) > 0, numpy.abs(_c536) ** (n_s), 0.0)
    _c538 = _c126*_c537
    _c539 = -_c535 + _c538 + u_fr
    _c540 = _c498*b
    _c541 = _c540*c_s - c_s*z__dot
    _c542 = _c540 - z__dot
    _c543 = numpy.greater_equal(_c532 + _c542 + z_rl__dot, 0)
    _c544 = _c540*c_s_rebound - c_s_rebound*z__dot
    _c545 = numpy.select([_c543,True], [-_c531 - _c541 - c_s*z_rl__dot,-_c534 - _c544 - c_s_rebound*z_rl__dot], default=numpy.nan)
    _c546 = _c525*_c70
    _c547 = _c506*b
    _c548 = _c547*_c70 - _c70*z + 1
    _c549 = -_c546 + _c548 + _c70*z_rl
    _c550 = numpy.where((_c549) > 0, numpy.abs(_c549) ** (n_s), 0.0)
    _c551 = _c133*_c550
    _c552 = -_c545 + _c551 + u_rl
    _c553 = numpy.greater_equal(_c514 + _c542 + z_rr__dot, 0)
    _c554 = numpy.select([_c553,True], [-_c512 - _c541 - c_s*z_rr__dot,-_c519 - _c544 - c_s_rebound*z_rr__dot], default=numpy.nan)
    _c555 = _c546 + _c548 + _c70*z_rr
    _c556 = numpy.where((_c555) > 0, numpy.abs(_c555) ** (n_s), 0.0)
    _c557 = _c133*_c556
    _c558 = -_c554 + _c557 + u_rr
    _c559 = _c496 + _c530 + _c539 + _c552 + _c558
    _c561 = _c501**2
    _c562 = I_pitch*_c561
    _c563 = _c507**2
    _c564 = I_yaw*_c563
    _c565 = _c562 + _c564
    _c566 = _c565**(-1.0)
    _c567 = _c497*a
    _c568 = _c497*b
    _c569 = _c501*_c507
    _c570 = 2*_c569
    _c571 = I_pitch*_c570
    _c572 = phi__dot*theta__dot
    _c573 = I_yaw*_c570
    _c574 = _c509*_c520 - _c509*_c529 - _c509*_c535 + _c509*_c538 + _c509*_c545 - _c509*_c551 - _c509*_c554 + _c509*_c557 - _c509*u_fl + _c509*u_fr - _c509*u_rl + _c509*u_rr - _c520*_c567 + _c529*_c567 - _c535*_c567 + _c538*_c567 + _c545*_c568 - _c551*_c568 + _c554*_c568 - _c557*_c568 + _c567*u_fl + _c567*u_fr - _c568*u_rl - _c568*u_rr + _c571*_c572 - _c572*_c573
    _c576 = theta__dot**2
    _c577 = -I_pitch*_c569*_c576 + I_yaw*_c501*_c507*_c576 + (1/2)*_c124*_c497*_c501*_c528*d_sf*k_sf*track + (1/2)*_c124*_c497*_c501*_c550*d_sr*k_sr*track + (1/2)*_c497*_c501*_c535*track + (1/2)*_c497*_c501*_c554*track + (1/2)*_c497*_c501*track*u_fl + (1/2)*_c497*_c501*track*u_rl - _c503*_c520 - _c503*_c538 - _c503*_c545 - _c503*_c557 - _c503*u_fr - _c503*u_rr
    _c578 = g*m_u
    _c579 = _c49*r_fl - _c49*z_fl + 1
    _c580 = _c52*numpy.where((_c579) > 0, numpy.abs(_c579) ** (n_t), 0.0) + c_t*r_fl__dot - c_t*z_fl__dot
    _c581 = -z_fl
    _c582 = _c581 + r_fl
    _c583 = _c582 + d_tf
    _c584 = numpy.logical_and.reduce((numpy.greater(_c580, 0),numpy.greater(_c583, 0)))
    _c585 = _c49*r_fr - _c49*z_fr + 1
    _c586 = _c52*numpy.where((_c585) > 0, numpy.abs(_c585) ** (n_t), 0.0) + c_t*r_fr__dot - c_t*z_fr__dot
    _c587 = -z_fr
    _c588 = _c587 + r_fr
    _c589 = _c588 + d_tf
    _c590 = numpy.logical_and.reduce((numpy.greater(_c586, 0),numpy.greater(_c589, 0)))
    _c591 = _c60*r_rl - _c60*z_rl + 1
    _c592 = _c62*numpy.where((_c591) > 0, numpy.abs(_c591) ** (n_t), 0.0) + c_t*r_rl__dot - c_t*z_rl__dot
    _c593 = r_rl - z_rl
    _c594 = _c593 + d_tr
    _c595 = numpy.logical_and.reduce((numpy.greater(_c592, 0),numpy.greater(_c594, 0)))
    _c596 = _c60*r_rr - _c60*z_rr + 1
    _c597 = _c62*numpy.where((_c596) > 0, numpy.abs(_c596) ** (n_t), 0.0) + c_t*r_rr__dot - c_t*z_rr__dot
    _c598 = r_rr - z_rr
    _c599 = _c598 + d_tr
    _c600 = numpy.logical_and.reduce((numpy.greater(_c597, 0),numpy.greater(_c599, 0)))
    _xdot = numpy.zeros((14,) + shape)
    _xdot[0] = z__dot
    _xdot[1] = theta__dot
    _xdot[2] = phi__dot
    _xdot[3] = z_fl__dot
    _xdot[4] = z_fr__dot
    _xdot[5] = z_rl__dot
    _xdot[6] = z_rr__dot
    numpy.multiply(_c207, _c559, out=_xdot[7:8])
    numpy.multiply(_c566, _c574, out=_xdot[8:9])
    numpy.multiply(_c296, _c577, out=_xdot[9:10])
    numpy.multiply(_c319, -_c530 - _c578 + numpy.select([_c584,True], [_c580,0], default=numpy.nan), out=_xdot[10:11])
    numpy.multiply(_c319, -_c539 - _c578 + numpy.select([_c590,True], [_c586,0], default=numpy.nan), out=_xdot[11:12])
    numpy.multiply(_c319, -_c552 - _c578 + numpy.select([_c595,True], [_c592,0], default=numpy.nan), out=_xdot[12:13])
    numpy.multiply(_c319, -_c558 - _c578 + numpy.select([_c600,True], [_c597,0], default=numpy.nan), out=_xdot[13:14])
    _xdot = numpy.moveaxis(_xdot.reshape((14,) + shape), (0,), (-1,))
    return _xdot


def rhs_jacobian(state, inputs, input_rates, *, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4):
    """Jacobian dF/dx of the nonlinear right-hand side.

    Parameters
    ----------
    state : array_like, shape (..., 14)
        [z, theta, phi, z_fl, z_fr, z_rl, z_rr, z_dot, theta_dot, phi_dot, z_fl_dot, z_fr_dot, z_rl_dot, z_rr_dot] (SI)
    inputs : array_like, shape (..., 8)
        [r_fl [m], r_fr [m], r_rl [m], r_rr [m], u_fl [N], u_fr [N], u_rl [N], u_rr [N]]
    input_rates : array_like, shape (..., 8)
        time derivatives of the inputs, same order
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]

    Returns
    -------
    jacobian : numpy.ndarray, shape (..., 14, 14)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    I_yaw = numpy.asarray(I_yaw, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    n_s = numpy.asarray(n_s, dtype=float)
    d_sf = numpy.asarray(d_sf, dtype=float)
    d_sr = numpy.asarray(d_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    c_s_rebound = numpy.asarray(c_s_rebound, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    n_t = numpy.asarray(n_t, dtype=float)
    d_tf = numpy.asarray(d_tf, dtype=float)
    d_tr = numpy.asarray(d_tr, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    g = numpy.asarray(g, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    z = state[..., 0]
    theta = state[..., 1]
    phi = state[..., 2]
    z_fl = state[..., 3]
    z_fr = state[..., 4]
    z_rl = state[..., 5]
    z_rr = state[..., 6]
    z__dot = state[..., 7]
    theta__dot = state[..., 8]
    phi__dot = state[..., 9]
    z_fl__dot = state[..., 10]
    z_fr__dot = state[..., 11]
    z_rl__dot = state[..., 12]
    z_rr__dot = state[..., 13]
    r_fl = inputs[..., 0]
    r_fr = inputs[..., 1]
    r_rl = inputs[..., 2]
    r_rr = inputs[..., 3]
    u_fl = inputs[..., 4]
    u_fr = inputs[..., 5]
    u_rl = inputs[..., 6]
    u_rr = inputs[..., 7]
    r_fl__dot = input_rates[..., 0]
    r_fr__dot = input_rates[..., 1]
    r_rl__dot = input_rates[..., 2]
    r_rr__dot = input_rates[..., 3]
    u_fl__dot = input_rates[..., 4]
    u_fr__dot = input_rates[..., 5]
    u_rl__dot = input_rates[..., 6]
    u_rr__dot = input_rates[..., 7]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(z), numpy.shape(theta), numpy.shape(phi), numpy.shape(z_fl), numpy.shape(z_fr), numpy.shape(z_rl), numpy.shape(z_rr), numpy.shape(z__dot), numpy.shape(theta__dot), numpy.shape(phi__dot), numpy.shape(z_fl__dot), numpy.shape(z_fr__dot), numpy.shape(z_rl__dot), numpy.shape(z_rr__dot), numpy.shape(r_fl), numpy.shape(r_fr), numpy.shape(r_rl), numpy.shape(r_rr), numpy.shape(u_fl), numpy.shape(u_fr), numpy.shape(u_rl), numpy.shape(u_rr), numpy.shape(r_fl__dot), numpy.shape(r_fr__dot), numpy.shape(r_rl__dot), numpy.shape(r_rr__dot), numpy.shape(u_fl__dot), numpy.shape(u_fr__dot), numpy.shape(u_rl__dot), numpy.shape(u_rr__dot))
    _c16 = -c_s
    _c27 = track**2
    _c35 = (1/2)*track
    _c48 = -c_t
    _c49 = d_tf**(-1.0)
    _c51 = k_t/n_t
    _c52 = _c51*d_tf
    _c60 = d_tr**(-1.0)
    _c62 = _c51*d_tr
    _c70 = d_sr**(-1.0)
    _c72 = _c35*_c70
    _c74 = _c70*b
    _c77 = n_s - 1
    _c83 = d_sf**(-1.0)
    _c85 = _c83*a
    _c87 = _c35*_c83
    _c124 = n_s**(-1.0)
    _c125 = d_sf*k_sf
    _c126 = _c124*_c125
    _c132 = d_sr*k_sr
    _c133 = _c124*_c132
    _c155 = (1/4)*_c27
    _c176 = n_t - 1
    _c207 = m_s**(-1.0)
    _c296 = I_roll**(-1.0)
    _c319 = m_u**(-1.0)
    _c497 = numpy.cos(theta)
    _c498 = _c497*theta__dot
    _c499 = _c498*a
    _c500 = _c499*c_s + c_s*z__dot
    _c501 = numpy.cos(phi)
    _c502 = _c35*_c501
    _c503 = _c497*_c502
    _c504 = _c503*phi__dot
    _c505 = _c504*c_s
    _c506 = numpy.sin(theta)
    _c507 = numpy.sin(phi)
    _c508 = _c506*_c507
    _c509 = _c35*_c508
    _c510 = _c509*theta__dot
    _c511 = _c510*c_s
    _c512 = _c505 - _c511
    _c513 = _c499 + z__dot
    _c514 = _c504 - _c510
    _c515 = numpy.less_equal(_c513 + _c514 - z_fl__dot, 0)
    _c516 = _c499*c_s_rebound + c_s_rebound*z__dot
    _c517 = _c504*c_s_rebound
    _c518 = _c510*c_s_rebound
    _c519 = _c517 - _c518
    _c520 = numpy.select([_c515,True], [_c500 + _c512 - c_s*z_fl__dot,_c516 + _c519 - c_s_rebound*z_fl__dot], default=numpy.nan)
    _c521 = _c83*z
    _c522 = _c506*a
    _c523 = _c522*_c83
    _c524 = _c497*_c507
    _c525 = _c35*_c524
    _c526 = _c525*_c83
    _c527 = -_c521 - _c523 - _c526 + _c83*z_fl + 1
    _c528 = numpy.where((_c527) > 0, numpy.abs(_c527) ** (n_s), 0.0)
    _c529 = _c126*_c528
    _c531 = -_c505 + _c511
    _c532 = -_c504 + _c510
    _c533 = numpy.less_equal(_c513 + _c532 - z_fr__dot, 0)
    _c534 = -_c517 + _c518
    _c535 = numpy.select([_c533,True], [_c500 + _c531 - c_s*z_fr__dot,_c516 + _c534 - c_s_rebound*z_fr__dot], default=numpy.nan)
    _c536 = -_c521 - _c523 + _c526 + _c83*z_fr + 1
    _c537 = numpy.where((_c536) > 0, numpy.abs(_c536) ** (n_s), 0.0)
    _c538 = _c126*_c537
    _c540 = _c498*b
    _c541 = _c540*c_s - c_s*z__dot
    _c542 = _c540 - z__dot
    _c543 = numpy.greater_equal(_c532 + _c542 + z_rl__dot, 0)
    _c544 = _c540*c_s_rebound - c_s_rebound*z__dot
    _c545 = numpy.select([_c543,True], [-_c531 - _c541 - c_s*z_rl__dot,-_c534 - _c544 - c_s_rebound*z_rl__dot], default=numpy.nan)
    _c546 = _c525*_c70
    _c547 = _c506*b
    _c548 = _c547*_c70 - _c70*z + 1
    _c549 = -_c546 + _c548 + _c70*z_rl
    _c550 = numpy.where((_c549) > 0, numpy.abs(_c549) ** (n_s), 0.0)
    _c551 = _c133*_c550
    _c553 = numpy.greater_equal(_c514 + _c542 + z_rr__dot, 0)
    _c554 = numpy.select([_c553,True], [-_c512 - _c541 - c_s*z_rr__dot,-_c519 - _c544 - c_s_rebound*z_rr__dot], default=numpy.nan)
    _c555 = _c546 + _c548 + _c70*z_rr
    _c556 = numpy.where((_c555) > 0, numpy.abs(_c555) ** (n_s), 0.0)
    _c557 = _c133*_c556
    _c561 = _c501**2
    _c562 = I_pitch*_c561
    _c563 = _c507**2
    _c564 = I_yaw*_c563
    _c565 = _c562 + _c564
    _c566 = _c565**(-1.0)
    _c567 = _c497*a
    _c568 = _c497*b
    _c569 = _c501*_c507
    _c570 = 2*_c569
    _c571 = I_pitch*_c570
    _c572 = phi__dot*theta__dot
    _c573 = I_yaw*_c570
    _c574 = _c509*_c520 - _c509*_c529 - _c509*_c535 + _c509*_c538 + _c509*_c545 - _c509*_c551 - _c509*_c554 + _c509*_c557 - _c509*u_fl + _c509*u_fr - _c509*u_rl + _c509*u_rr - _c520*_c567 + _c529*_c567 - _c535*_c567 + _c538*_c567 + _c545*_c568 - _c551*_c568 + _c554*_c568 - _c557*_c568 + _c567*u_fl + _c567*u_fr - _c568*u_rl - _c568*u_rr + _c571*_c572 - _c572*_c573
    _c576 = theta__dot**2
    _c579 = _c49*r_fl - _c49*z_fl + 1
    _c580 = _c52*numpy.where((_c579) > 0, numpy.abs(_c579) ** (n_t), 0.0) + c_t*r_fl__dot - c_t*z_fl__dot
    _c581 = -z_fl
    _c582 = _c581 + r_fl
    _c583 = _c582 + d_tf
    _c584 = numpy.logical_and.reduce((numpy.greater(_c580, 0),numpy.greater(_c583, 0)))
    _c585 = _c49*r_fr - _c49*z_fr + 1
    _c586 = _c52*numpy.where((_c585) > 0, numpy.abs(_c585) ** (n_t), 0.0) + c_t*r_fr__dot - c_t*z_fr__dot
    _c587 = -z_fr
    _c588 = _c587 + r_fr
    _c589 = _c588 + d_tf
    _c590 = numpy.logical_and.reduce((numpy.greater(_c586, 0),numpy.greater(_c589, 0)))
    _c591 = _c60*r_rl - _c60*z_rl + 1
    _c592 = _c62*numpy.where((_c591) > 0, numpy.abs(_c591) ** (n_t), 0.0) + c_t*r_rl__dot - c_t*z_rl__dot
    _c593 = r_rl - z_rl
    _c594 = _c593 + d_tr
    _c595 = numpy.logical_and.reduce((numpy.greater(_c592, 0),numpy.greater(_c594, 0)))
    _c596 = _c60*r_rr - _c60*z_rr + 1
    _c597 = _c62*numpy.where((_c596) > 0, numpy.abs(_c596) ** (n_t), 0.0) + c_t*r_rr__dot - c_t*z_rr__dot
    _c598 = r_rr - z_rr
    _c599 = _c598 + d_tr
    _c600 = numpy.logical_and.reduce((numpy.greater(_c597, 0),numpy.greater(_c599, 0)))
    _c601 = numpy.where((_c549) > 0, numpy.abs(_c549) ** (_c77), 0.0)
    _c602 = _c601*k_sr
    _c603 = k_sr*numpy.where((_c555) > 0, numpy.abs(_c555) ** (_c77), 0.0)
    _c604 = numpy.where((_c527) > 0, numpy.abs(_c527) ** (_c77), 0.0)
    _c605 = _c604*k_sf
    _c606 = k_sf*numpy.where((_c536) > 0, numpy.abs(_c536) ** (_c77), 0.0)
    _c607 = _c497*_c85
    _c608 = _c508*_c87
    _c609 = -_c607 + _c608
    _c610 = _c605*_c609*d_sf
    _c611 = _c522*theta__dot
    _c612 = _c611*c_s
    _c613 = _c502*_c506
    _c614 = _c613*phi__dot
    _c615 = _c35*_c498*_c507
    _c616 = _c614*c_s + _c615*c_s
    _c617 = _c611*c_s_rebound
    _c618 = _c614*c_s_rebound + _c615*c_s_rebound
    _c619 = numpy.select([_c515,True], [-_c612 - _c616,-_c617 - _c618], default=numpy.nan)
    _c620 = _c610 - _c619
    _c621 = _c606*d_sf*(-_c607 - _c608)
    _c622 = numpy.select([_c533,True], [-_c612 + _c616,-_c617 + _c618], default=numpy.nan)
    _c623 = _c621 - _c622
    _c624 = _c497*_c74
    _c625 = _c508*_c72
    _c626 = _c624 + _c625
    _c627 = _c602*_c626*d_sr
    _c628 = numpy.select([_c543,True], [_c506*b*c_s*theta__dot - _c616,_c506*b*c_s_rebound*theta__dot - _c618], default=numpy.nan)
    _c629 = _c627 - _c628
    _c630 = _c603*d_sr*(_c624 - _c625)
    _c631 = _c547*theta__dot
    _c632 = numpy.select([_c553,True], [_c616 + _c631*c_s,_c618 + _c631*c_s_rebound], default=numpy.nan)
    _c633 = _c630 - _c632
    _c634 = _c525*phi__dot
    _c635 = _c613*theta__dot
    _c636 = _c634*c_s + _c635*c_s
    _c637 = _c634*c_s_rebound + _c635*c_s_rebound
    _c638 = numpy.select([_c553,True], [_c636,_c637], default=numpy.nan)
    _c639 = numpy.select([_c533,True], [_c636,_c637], default=numpy.nan)
    _c640 = _c503*_c605
    _c641 = -_c636
    _c642 = -_c637
    _c643 = numpy.select([_c515,True], [_c641,_c642], default=numpy.nan)
    _c644 = _c640 + _c643
    _c645 = _c503*_c602
    _c646 = numpy.select([_c543,True], [_c641,_c642], default=numpy.nan)
    _c647 = _c645 + _c646
    _c648 = _c503*_c606
    _c649 = _c503*_c603
    _c650 = -_c648 - _c649
    _c651 = numpy.select([_c543,True], [c_s,c_s_rebound], default=numpy.nan)
    _c652 = numpy.select([_c553,True], [c_s,c_s_rebound], default=numpy.nan)
    _c653 = numpy.select([_c533,True], [c_s,c_s_rebound], default=numpy.nan)
    _c654 = numpy.select([_c515,True], [c_s,c_s_rebound], default=numpy.nan)
    _c655 = _c567*c_s
    _c656 = _c509*c_s
    _c657 = -_c656
    _c658 = _c567*c_s_rebound
    _c659 = _c509*c_s_rebound
    _c660 = -_c659
    _c661 = numpy.select([_c515,True], [_c655 + _c657,_c658 + _c660], default=numpy.nan)
    _c662 = numpy.select([_c533,True], [_c655 + _c656,_c658 + _c659], default=numpy.nan)
    _c663 = _c568*c_s
    _c664 = _c568*c_s_rebound
    _c665 = numpy.select([_c543,True], [-_c656 - _c663,-_c659 - _c664], default=numpy.nan)
    _c666 = numpy.select([_c553,True], [-_c657 - _c663,-_c660 - _c664], default=numpy.nan)
    _c667 = _c503*c_s
    _c668 = -_c667
    _c669 = _c503*c_s_rebound
    _c670 = -_c669
    _c671 = numpy.select([_c553,True], [_c668,_c670], default=numpy.nan)
    _c672 = numpy.select([_c533,True], [_c668,_c670], default=numpy.nan)
    _c673 = numpy.select([_c543,True], [_c667,_c669], default=numpy.nan)
    _c674 = numpy.select([_c515,True], [_c667,_c669], default=numpy.nan)
    _c675 = -c_s_rebound
    _c676 = numpy.select([_c515,True], [_c16,_c675], default=numpy.nan)
    _c677 = numpy.select([_c533,True], [_c16,_c675], default=numpy.nan)
    _c678 = numpy.select([_c543,True], [_c16,_c675], default=numpy.nan)
    _c679 = numpy.select([_c553,True], [_c16,_c675], default=numpy.nan)
    _c680 = _c568*_c602
    _c681 = _c568*_c603
    _c682 = _c509*_c603
    _c683 = _c509*_c602
    _c684 = -_c509*_c605 + _c567*_c605
    _c685 = _c509*_c606 + _c567*_c606
    _c686 = _c525*u_fl
    _c687 = _c525*u_rl
    _c688 = _c525*_c551
    _c689 = _c525*_c529
    _c690 = _c525*_c535
    _c691 = _c525*_c554
    _c692 = _c613*u_fl
    _c693 = _c613*u_rl
    _c694 = 2*_c572
    _c695 = _c551*_c613
    _c696 = _c497**2
    _c697 = _c502*_c696
    _c698 = _c697*b
    _c699 = _c529*_c613
    _c700 = _c605*_c696
    _c701 = _c155*_c497*_c506*_c569
    _c702 = _c535*_c613
    _c703 = _c554*_c613
    _c704 = _c571*theta__dot - _c573*theta__dot
    _c705 = _c155*_c561
    _c706 = _c696*_c705
    _c707 = _c296*_c503
    _jacobian = numpy.zeros((196,) + shape)
    _jacobian[7] = 1
    _jacobian[22] = 1
    _jacobian[37] = 1
    _jacobian[52] = 1
    _jacobian[67] = 1
    _jacobian[82] = 1
    _jacobian[97] = 1
    numpy.multiply(_c207, -_c602 - _c603 - _c605 - _c606, out=_jacobian[98:99])
    numpy.multiply(_c207, _c620 + _c623 + _c629 + _c633, out=_jacobian[99:100])
    numpy.multiply(_c207, -_c638 - _c639 - _c644 - _c647 - _c650, out=_jacobian[100:101])
    numpy.multiply(_c207, _c605, out=_jacobian[101:102])
    numpy.multiply(_c207, _c606, out=_jacobian[102:103])
    numpy.multiply(_c207, _c602, out=_jacobian[103:104])
    numpy.multiply(_c207, _c603, out=_jacobian[104:105])
    numpy.multiply(_c207, -_c651 - _c652 - _c653 - _c654, out=_jacobian[105:106])
    numpy.multiply(_c207, -_c661 - _c662 - _c665 - _c666, out=_jacobian[106:107])
    numpy.multiply(_c207, -_c671 - _c672 - _c673 - _c674, out=_jacobian[107:108])
    numpy.multiply(-_c207, _c676, out=_jacobian[108:109])
    numpy.multiply(-_c207, _c677, out=_jacobian[109:110])
    numpy.multiply(-_c207, _c678, out=_jacobian[110:111])
    numpy.multiply(-_c207, _c679, out=_jacobian[111:112])
    numpy.multiply(_c566, _c680 + _c681 - _c682 + _c683 - _c684 - _c685, out=_jacobian[112:113])
    numpy.multiply(_c566, -_c509*_c610 + _c509*_c619 + _c509*_c621 - _c509*_c622 - _c509*_c627 + _c509*_c628 + _c509*_c630 - _c509*_c632 + _c520*_c522 + _c520*_c525 - _c522*_c529 + _c522*_c535 - _c522*_c538 - _c522*u_fl - _c522*u_fr + _c525*_c538 + _c525*_c545 + _c525*_c557 + _c525*u_fr + _c525*u_rr - _c545*_c547 + _c547*_c551 - _c547*_c554 + _c547*_c557 + _c547*u_rl + _c547*u_rr + _c567*_c610 - _c567*_c619 + _c567*_c621 - _c567*_c622 - _c568*_c627 + _c568*_c628 - _c568*_c630 + _c568*_c632 - _c686 - _c687 - _c688 - _c689 - _c690 - _c691, out=_jacobian[113:114])
    numpy.add(_c566*(-I_pitch*_c563*_c694 - I_yaw*_c561*_c694 - _c502*_c700*a - _c509*_c638 - _c509*_c639 + _c509*_c643 + _c509*_c646 + _c520*_c613 + _c538*_c613 + _c545*_c613 + _c557*_c613 + _c562*_c694 + _c564*_c694 - _c567*_c639 - _c567*_c643 + _c568*_c638 + _c568*_c646 + _c602*_c698 + _c602*_c701 - _c603*_c698 + _c603*_c701 + _c605*_c701 + _c606*_c697*a + _c606*_c701 + _c613*u_fr + _c613*u_rr - _c692 - _c693 - _c695 - _c699 - _c702 - _c703), _c574*(_c571 - _c573)/_c565**2, out=_jacobian[114:115])
    numpy.multiply(_c566, _c684, out=_jacobian[115:116])
    numpy.multiply(_c566, _c685, out=_jacobian[116:117])
    numpy.multiply(_c566, -_c680 - _c683, out=_jacobian[117:118])
    numpy.multiply(_c566, -_c681 + _c682, out=_jacobian[118:119])
    numpy.multiply(_c566, _c497*_c651*b + _c497*_c652*b + (1/2)*_c506*_c507*_c651*track + (1/2)*_c506*_c507*_c654*track - _c509*_c652 - _c509*_c653 - _c567*_c653 - _c567*_c654, out=_jacobian[119:120])
    numpy.multiply(_c566, _c509*_c661 - _c509*_c662 + _c509*_c665 - _c509*_c666 - _c567*_c661 - _c567*_c662 + _c568*_c665 + _c568*_c666 + _c571*phi__dot - _c573*phi__dot, out=_jacobian[120:121])
    numpy.multiply(_c566, -_c509*_c671 - _c509*_c672 + _c509*_c673 + _c509*_c674 - _c567*_c672 - _c567*_c674 + _c568*_c671 + _c568*_c673 + _c704, out=_jacobian[121:122])
    numpy.multiply(_c566, (1/2)*_c506*_c507*_c676*track - _c567*_c676, out=_jacobian[122:123])
    numpy.multiply(_c566, -_c509*_c677 - _c567*_c677, out=_jacobian[123:124])
    numpy.multiply(_c566, _c509*_c678 + _c568*_c678, out=_jacobian[124:125])
    numpy.multiply(_c566, -_c509*_c679 + _c568*_c679, out=_jacobian[125:126])
    numpy.multiply(_c296, -_c640 - _c645 - _c650, out=_jacobian[126:127])
    numpy.multiply(_c296, (1/2)*_c124*_c501*_c506*_c537*d_sf*k_sf*track + (1/2)*_c124*_c501*_c506*_c556*d_sr*k_sr*track + (1/2)*_c497*_c501*_c601*_c626*d_sr*k_sr*track + (1/2)*_c497*_c501*_c604*_c609*d_sf*k_sf*track + (1/2)*_c497*_c501*_c622*track + (1/2)*_c497*_c501*_c632*track + (1/2)*_c501*_c506*_c520*track + (1/2)*_c501*_c506*_c545*track + (1/2)*_c501*_c506*track*u_fr + (1/2)*_c501*_c506*track*u_rr - _c503*_c619 - _c503*_c621 - _c503*_c628 - _c503*_c630 - _c692 - _c693 - _c695 - _c699 - _c702 - _c703, out=_jacobian[127:128])
    numpy.multiply(_c296, I_pitch*_c563*_c576 + I_yaw*_c561*_c576 + (1/2)*_c124*_c497*_c507*_c537*d_sf*k_sf*track + (1/2)*_c124*_c497*_c507*_c556*d_sr*k_sr*track + (1/2)*_c497*_c501*_c638*track + (1/2)*_c497*_c501*_c639*track + (1/2)*_c497*_c507*_c520*track + (1/2)*_c497*_c507*_c545*track + (1/2)*_c497*_c507*track*u_fr + (1/2)*_c497*_c507*track*u_rr - _c503*_c643 - _c503*_c646 - _c562*_c576 - _c564*_c576 - _c602*_c706 - _c603*_c706 - _c606*_c706 - _c686 - _c687 - _c688 - _c689 - _c690 - _c691 - _c700*_c705, out=_jacobian[128:129])
    numpy.multiply(_c296, _c640, out=_jacobian[129:130])
    numpy.multiply(-_c296, _c648, out=_jacobian[130:131])
    numpy.multiply(_c296, _c645, out=_jacobian[131:132])
    numpy.multiply(-_c296, _c649, out=_jacobian[132:133])
    numpy.multiply(_c296, (1/2)*_c497*_c501*_c652*track + (1/2)*_c497*_c501*_c653*track - _c503*_c651 - _c503*_c654, out=_jacobian[133:134])
    numpy.multiply(_c296, (1/2)*_c497*_c501*_c662*track + (1/2)*_c497*_c501*_c666*track - _c503*_c661 - _c503*_c665 - _c704, out=_jacobian[134:135])
    numpy.multiply(_c296, _c503*_c671 + _c503*_c672 - _c503*_c673 - _c503*_c674, out=_jacobian[135:136])
    numpy.multiply(-_c676, _c707, out=_jacobian[136:137])
    numpy.multiply(_c677, _c707, out=_jacobian[137:138])
    numpy.multiply(-_c678, _c707, out=_jacobian[138:139])
    numpy.multiply(_c679, _c707, out=_jacobian[139:140])
    numpy.multiply(_c319, _c605, out=_jacobian[140:141])
    numpy.multiply(-_c319, _c620, out=_jacobian[141:142])
    numpy.multiply(_c319, _c644, out=_jacobian[142:143])
    numpy.multiply(_c319, -_c605 + numpy.select([_c584,True], [-k_t*numpy.where((_c579) > 0, numpy.abs(_c579) ** (_c176), 0.0),0], default=numpy.nan), out=_jacobian[143:144])
    numpy.multiply(_c319, _c654, out=_jacobian[147:148])
    numpy.multiply(_c319, _c661, out=_jacobian[148:149])
    numpy.multiply(_c319, _c674, out=_jacobian[149:150])
    numpy.multiply(_c319, _c676 + numpy.select([_c584,True], [_c48,0], default=numpy.nan), out=_jacobian[150:151])
    numpy.multiply(_c319, _c606, out=_jacobian[154:155])
    numpy.multiply(-_c319, _c623, out=_jacobian[155:156])
    numpy.multiply(_c319, _c639 - _c648, out=_jacobian[156:157])
    numpy.multiply(_c319, -_c606 + numpy.select([_c590,True], [-k_t*numpy.where((_c585) > 0, numpy.abs(_c585) ** (_c176), 0.0),0], default=numpy.nan), out=_jacobian[158:159])
    numpy.multiply(_c319, _c653, out=_jacobian[161:162])
    numpy.multiply(_c319, _c662, out=_jacobian[162:163])
    numpy.multiply(_c319, _c672, out=_jacobian[163:164])
    numpy.multiply(_c319, _c677 + numpy.select([_c590,True], [_c48,0], default=numpy.nan), out=_jacobian[165:166])
    numpy.multiply(_c319, _c602, out=_jacobian[168:169])
    numpy.multiply(-_c319, _c629, out=_jacobian[169:170])
    numpy.multiply(_c319, _c647, out=_jacobian[170:171])
    numpy.multiply(_c319, -_c602 + numpy.select([_c595,True], [-k_t*numpy.where((_c591) > 0, numpy.abs(_c591) ** (_c176), 0.0),0], default=numpy.nan), out=_jacobian[173:174])
    numpy.multiply(_c319, _c651, out=_jacobian[175:176])
    numpy.multiply(_c319, _c665, out=_jacobian[176:177])
    numpy.multiply(_c319, _c673, out=_jacobian[177:178])
    numpy.multiply(_c319, _c678 + numpy.select([_c595,True], [_c48,0], default=numpy.nan), out=_jacobian[180:181])
    numpy.multiply(_c319, _c603, out=_jacobian[182:183])
    numpy.multiply(-_c319, _c633, out=_jacobian[183:184])
    numpy.multiply(_c319, _c638 - _c649, out=_jacobian[184:185])
    numpy.multiply(_c319, -_c603 + numpy.select([_c600,True], [-k_t*numpy.where((_c596) > 0, numpy.abs(_c596) ** (_c176), 0.0),0], default=numpy.nan), out=_jacobian[188:189])
    numpy.multiply(_c319, _c652, out=_jacobian[189:190])
    numpy.multiply(_c319, _c666, out=_jacobian[190:191])
    numpy.multiply(_c319, _c671, out=_jacobian[191:192])
    numpy.multiply(_c319, _c679 + numpy.select([_c600,True], [_c48,0], default=numpy.nan), out=_jacobian[195:196])
    _jacobian = numpy.moveaxis(_jacobian.reshape((14, 14) + shape), (0, 1), (-2, -1))
    return _jacobian


def output_maps(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Output maps of y = Cq q + Cv q' + Ca q'' + Du u + Dd u' (used for the transfer functions).

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    equilibrium : array_like, shape (..., coordinates), optional
        The operating point; default: solved by static_equilibrium for these parameters.

    Returns
    -------
    Cq : numpy.ndarray, shape (..., 17, 7)
    Cv : numpy.ndarray, shape (..., 17, 7)
    Ca : numpy.ndarray, shape (..., 17, 7)
    Du : numpy.ndarray, shape (..., 17, 8)
    Dd : numpy.ndarray, shape (..., 17, 8)

    Evaluated at the static equilibrium of the given parameters (see static_equilibrium).
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    I_yaw = numpy.asarray(I_yaw, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    n_s = numpy.asarray(n_s, dtype=float)
    d_sf = numpy.asarray(d_sf, dtype=float)
    d_sr = numpy.asarray(d_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    c_s_rebound = numpy.asarray(c_s_rebound, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    n_t = numpy.asarray(n_t, dtype=float)
    d_tf = numpy.asarray(d_tf, dtype=float)
    d_tr = numpy.asarray(d_tr, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    g = numpy.asarray(g, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    _q = static_equilibrium(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, I_yaw=I_yaw, m_u=m_u, k_sf=k_sf, k_sr=k_sr, n_s=n_s, d_sf=d_sf, d_sr=d_sr, c_s=c_s, c_s_rebound=c_s_rebound, k_t=k_t, n_t=n_t, d_tf=d_tf, d_tr=d_tr, c_t=c_t, a=a, b=b, track=track, g=g, x_d=x_d, y_d=y_d) if equilibrium is None else numpy.asarray(equilibrium, dtype=float)
    z__eq = _q[..., 0]
    theta__eq = _q[..., 1]
    phi__eq = _q[..., 2]
    z_fl__eq = _q[..., 3]
    z_fr__eq = _q[..., 4]
    z_rl__eq = _q[..., 5]
    z_rr__eq = _q[..., 6]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(z__eq), numpy.shape(theta__eq), numpy.shape(phi__eq), numpy.shape(z_fl__eq), numpy.shape(z_fr__eq), numpy.shape(z_rl__eq), numpy.shape(z_rr__eq))
    _c0 = numpy.cos(phi__eq)
    _c3 = numpy.sin(phi__eq)
    _c8 = numpy.cos(theta__eq)
    _c9 = _c8*a
    _c12 = _c8*b
    _c24 = numpy.sin(theta__eq)
    _c30 = _c24*_c3
    _c31 = _c0*_c8
    _c35 = (1/2)*track
    _c36 = _c30*_c35
    _c45 = _c31*_c35
    _c49 = d_tf**(-1.0)
    _c50 = -_c49*z_fl__eq + 1
    _c56 = -_c49*z_fr__eq + 1
    _c60 = d_tr**(-1.0)
    _c61 = -_c60*z_rl__eq + 1
    _c66 = -_c60*z_rr__eq + 1
    _c176 = n_t - 1
    _c177 = k_t*numpy.where((_c50) > 0, numpy.abs(_c50) ** (_c176), 0.0)
    _c181 = k_t*numpy.where((_c56) > 0, numpy.abs(_c56) ** (_c176), 0.0)
    _c185 = k_t*numpy.where((_c61) > 0, numpy.abs(_c61) ** (_c176), 0.0)
    _c189 = k_t*numpy.where((_c66) > 0, numpy.abs(_c66) ** (_c176), 0.0)
    _c193 = -_c36
    _c198 = -_c45
    _c406 = _c8*x_d
    _c408 = _c30*y_d
    _Cq = numpy.zeros((119,) + shape)
    _Cq[0] = 1
    _Cq[8] = 1
    _Cq[16] = 1
    _Cq[21] = 1
    numpy.add(_c193, _c9, out=_Cq[22:23])
    _Cq[23] = _c45
    _Cq[24] = -1
    _Cq[31] = 1
    numpy.negative(_c177, out=_Cq[38:39])
    _Cq[42] = 1
    numpy.add(_c36, _c9, out=_Cq[43:44])
    _Cq[44] = _c198
    _Cq[46] = -1
    _Cq[53] = 1
    numpy.negative(_c181, out=_Cq[60:61])
    _Cq[63] = 1
    numpy.add(-_c12, -_c36, out=_Cq[64:65])
    _Cq[65] = _c45
    _Cq[68] = -1
    _Cq[75] = 1
    numpy.negative(_c185, out=_Cq[82:83])
    _Cq[84] = 1
    numpy.add(-_c12, -_c193, out=_Cq[85:86])
    _Cq[86] = _c198
    _Cq[90] = -1
    _Cq[97] = 1
    numpy.negative(_c189, out=_Cq[104:105])
    _Cq = numpy.moveaxis(_Cq.reshape((17, 7) + shape), (0, 1), (-2, -1))
    _Cv = numpy.zeros((119,) + shape)
    _Cv = numpy.moveaxis(_Cv.reshape((17, 7) + shape), (0, 1), (-2, -1))
    _Ca = numpy.zeros((119,) + shape)
    _Ca[105] = 1
    _Ca[112] = 1
    numpy.add(_c406, -_c408, out=_Ca[113:114])
    numpy.multiply(_c31, y_d, out=_Ca[114:115])
    _Ca = numpy.moveaxis(_Ca.reshape((17, 7) + shape), (0, 1), (-2, -1))
    _Du = numpy.zeros((136,) + shape)
    _Du[32] = -1
    _Du[40] = _c177
    _Du[57] = -1
    _Du[65] = _c181
    _Du[82] = -1
    _Du[90] = _c185
    _Du[107] = -1
    _Du[115] = _c189
    _Du = numpy.moveaxis(_Du.reshape((17, 8) + shape), (0, 1), (-2, -1))
    _Dd = numpy.zeros((136,) + shape)
    _Dd = numpy.moveaxis(_Dd.reshape((17, 8) + shape), (0, 1), (-2, -1))
    return _Cq, _Cv, _Ca, _Du, _Dd


def outputs(state, inputs, input_rates, *, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4):
    """Outputs y(x, u, u') of the nonlinear model (absolute values, q'' from rhs).

    Parameters
    ----------
    state : array_like, shape (..., 14)
        [z, theta, phi, z_fl, z_fr, z_rl, z_rr, z_dot, theta_dot, phi_dot, z_fl_dot, z_fr_dot, z_rl_dot, z_rr_dot] (SI)
    inputs : array_like, shape (..., 8)
        [r_fl [m], r_fr [m], r_rl [m], r_rr [m], u_fl [N], u_fr [N], u_rl [N], u_rr [N]]
    input_rates : array_like, shape (..., 8)
        time derivatives of the inputs, same order
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]

    Returns
    -------
    y : numpy.ndarray, shape (..., 17)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    I_yaw = numpy.asarray(I_yaw, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    n_s = numpy.asarray(n_s, dtype=float)
    d_sf = numpy.asarray(d_sf, dtype=float)
    d_sr = numpy.asarray(d_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    c_s_rebound = numpy.asarray(c_s_rebound, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    n_t = numpy.asarray(n_t, dtype=float)
    d_tf = numpy.asarray(d_tf, dtype=float)
    d_tr = numpy.asarray(d_tr, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    g = numpy.asarray(g, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    state = numpy.asarray(state, dtype=float)
    inputs = numpy.asarray(inputs, dtype=float)
    input_rates = numpy.asarray(input_rates, dtype=float)
    z = state[..., 0]
    theta = state[..., 1]
    phi = state[..., 2]
    z_fl = state[..., 3]
    z_fr = state[..., 4]
    z_rl = state[..., 5]
    z_rr = state[..., 6]
    z__dot = state[..., 7]
    theta__dot = state[..., 8]
    phi__dot = state[..., 9]
    z_fl__dot = state[..., 10]
    z_fr__dot = state[..., 11]
    z_rl__dot = state[..., 12]
    z_rr__dot = state[..., 13]
    r_fl = inputs[..., 0]
    r_fr = inputs[..., 1]
    r_rl = inputs[..., 2]
    r_rr = inputs[..., 3]
    u_fl = inputs[..., 4]
    u_fr = inputs[..., 5]
    u_rl = inputs[..., 6]
    u_rr = inputs[..., 7]
    r_fl__dot = input_rates[..., 0]
    r_fr__dot = input_rates[..., 1]
    r_rl__dot = input_rates[..., 2]
    r_rr__dot = input_rates[..., 3]
    u_fl__dot = input_rates[..., 4]
    u_fr__dot = input_rates[..., 5]
    u_rl__dot = input_rates[..., 6]
    u_rr__dot = input_rates[..., 7]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(z), numpy.shape(theta), numpy.shape(phi), numpy.shape(z_fl), numpy.shape(z_fr), numpy.shape(z_rl), numpy.shape(z_rr), numpy.shape(z__dot), numpy.shape(theta__dot), numpy.shape(phi__dot), numpy.shape(z_fl__dot), numpy.shape(z_fr__dot), numpy.shape(z_rl__dot), numpy.shape(z_rr__dot), numpy.shape(r_fl), numpy.shape(r_fr), numpy.shape(r_rl), numpy.shape(r_rr), numpy.shape(u_fl), numpy.shape(u_fr), numpy.shape(u_rl), numpy.shape(u_rr), numpy.shape(r_fl__dot), numpy.shape(r_fr__dot), numpy.shape(r_rl__dot), numpy.shape(r_rr__dot), numpy.shape(u_fl__dot), numpy.shape(u_fr__dot), numpy.shape(u_rl__dot), numpy.shape(u_rr__dot))
    _c35 = (1/2)*track
    _c49 = d_tf**(-1.0)
    _c51 = k_t/n_t
    _c52 = _c51*d_tf
    _c60 = d_tr**(-1.0)
    _c62 = _c51*d_tr
    _c70 = d_sr**(-1.0)
    _c83 = d_sf**(-1.0)
    _c124 = n_s**(-1.0)
    _c125 = d_sf*k_sf
    _c126 = _c124*_c125
    _c132 = d_sr*k_sr
    _c133 = _c124*_c132
    _c207 = m_s**(-1.0)
    _c296 = I_roll**(-1.0)
    _c496 = -g*m_s
    _c497 = numpy.cos(theta)
    _c498 = _c497*theta__dot
    _c499 = _c498*a
    _c500 = _c499*c_s + c_s*z__dot
    _c501 = numpy.cos(phi)
    _c502 = _c35*_c501
    _c503 = _c497*_c502
    _c504 = _c503*phi__dot
    _c505 = _c504*c_s
    _c506 = numpy.sin(theta)
    _c507 = numpy.sin(phi)
    _c508 = _c506*_c507
    _c509 = _c35*_c508
    _c510 = _c509*theta__dot
    _c511 = _c510*c_s
    _c512 = _c505 - _c511
    _c513 = _c499 + z__dot
    _c514 = _c504 - _c510
    _c515 = numpy.less_equal(_c513 + _c514 - z_fl__dot, 0)
    _c516 = _c499*c_s_rebound + c_s_rebound*z__dot
    _c517 = _c504*c_s_rebound
    _c518 = _c510*c_s_rebound
    _c519 = _c517 - _c518
    _c520 = numpy.select([_c515,True], [_c500 + _c512 - c_s*z_fl__dot,_c516 + _c519 - c_s_rebound*z_fl__dot], default=numpy.nan)
    _c521 = _c83*z
    _c522 = _c506*a
    _c523 = _c522*_c83
    _c524 = _c497*_c507
    _c525 = _c35*_c524
    _c526 = _c525*_c83
    _c527 = -_c521 - _c523 - _c526 + _c83*z_fl + 1
    _c528 = numpy.where((_c527) > 0, numpy.abs(_c527) ** (n_s), 0.0)
    _c529 = _c126*_c528
    _c530 = -_c520 + _c529 + u_fl
    _c531 = -_c505 + _c511
    _c532 = -_c504 + _c510
    _c533 = numpy.less_equal(_c513 + _c532 - z_fr__dot, 0)
    _c534 = -_c517 + _c518
    _c535 = numpy.select([_c533,True], [_c500 + _c531 - c_s*z_fr__dot,_c516 + _c534 - c_s_rebound*z_fr__dot], default=numpy.nan)
    _c536 = -_c521 - _c523 + _c526 + _c83*z_fr + 1
    _c537 = numpy.where((_c536) > 0, numpy.abs(_c536) ** (n_s), 0.0)
    _c538 = _c126*_c537
    _c539 = -_c535 + _c538 + u_fr
    _c540 = _c498*b
    _c541 = _c540*c_s - c_s*z__dot
    _c542 = _c540 - z__dot
    _c543 = numpy.greater_equal(_c532 + _c542 + z_rl__dot, 0)
    _c544 = _c540*c_s_rebound - c_s_rebound*z__dot
    _c545 = numpy.select([_c543,True], [-_c531 - _c541 - c_s*z_rl__dot,-_c534 - _c544 - c_s_rebound*z_rl__dot], default=numpy.nan)
    _c546 = _c525*_c70
    _c547 = _c506*b
    _c548 = _c547*_c70 - _c70*z + 1
    _c549 = -_c546 + _c548 + _c70*z_rl
    _c550 = numpy.where((_c549) > 0, numpy.abs(_c549) ** (n_s), 0.0)
    _c551 = _c133*_c550
    _c552 = -_c545 + _c551 + u_rl
    _c553 = numpy.greater_equal(_c514 + _c542 + z_rr__dot, 0)
    _c554 = numpy.select([_c553,True], [-_c512 - _c541 - c_s*z_rr__dot,-_c519 - _c544 - c_s_rebound*z_rr__dot], default=numpy.nan)
    _c555 = _c546 + _c548 + _c70*z_rr
    _c556 = numpy.where((_c555) > 0, numpy.abs(_c555) ** (n_s), 0.0)
    _c557 = _c133*_c556
    _c558 = -_c554 + _c557 + u_rr
    _c559 = _c496 + _c530 + _c539 + _c552 + _c558
    _c561 = _c501**2
    _c562 = I_pitch*_c561
    _c563 = _c507**2
    _c564 = I_yaw*_c563
    _c565 = _c562 + _c564
    _c566 = _c565**(-1.0)
    _c567 = _c497*a
    _c568 = _c497*b
    _c569 = _c501*_c507
    _c570 = 2*_c569
    _c571 = I_pitch*_c570
    _c572 = phi__dot*theta__dot
    _c573 = I_yaw*_c570
    _c574 = _c509*_c520 - _c509*_c529 - _c509*_c535 + _c509*_c538 + _c509*_c545 - _c509*_c551 - _c509*_c554 + _c509*_c557 - _c509*u_fl + _c509*u_fr - _c509*u_rl + _c509*u_rr - _c520*_c567 + _c529*_c567 - _c535*_c567 + _c538*_c567 + _c545*_c568 - _c551*_c568 + _c554*_c568 - _c557*_c568 + _c567*u_fl + _c567*u_fr - _c568*u_rl - _c568*u_rr + _c571*_c572 - _c572*_c573
    _c575 = _c566*_c574
    _c576 = theta__dot**2
    _c577 = -I_pitch*_c569*_c576 + I_yaw*_c501*_c507*_c576 + (1/2)*_c124*_c497*_c501*_c528*d_sf*k_sf*track + (1/2)*_c124*_c497*_c501*_c550*d_sr*k_sr*track + (1/2)*_c497*_c501*_c535*track + (1/2)*_c497*_c501*_c554*track + (1/2)*_c497*_c501*track*u_fl + (1/2)*_c497*_c501*track*u_rl - _c503*_c520 - _c503*_c538 - _c503*_c545 - _c503*_c557 - _c503*u_fr - _c503*u_rr
    _c581 = -z_fl
    _c582 = _c581 + r_fl
    _c583 = _c582 + d_tf
    _c587 = -z_fr
    _c588 = _c587 + r_fr
    _c589 = _c588 + d_tf
    _c593 = r_rl - z_rl
    _c594 = _c593 + d_tr
    _c598 = r_rr - z_rr
    _c599 = _c598 + d_tr
    _c694 = 2*_c572
    _c708 = _c522 + z
    _c709 = -_c525
    _c710 = _c547 - z
    _c711 = _c524*y_d
    _y = numpy.zeros((17,) + shape)
    _y[0] = z
    _y[1] = theta
    _y[2] = phi
    numpy.add(_c525 + _c581, _c708, out=_y[3:4])
    numpy.negative(_c582, out=_y[4:5])
    numpy.multiply(_c52, numpy.where((_c49*_c583) > 0, numpy.abs(_c49*_c583) ** (n_t), 0.0), out=_y[5:6])
    numpy.add(_c587 + _c708, _c709, out=_y[6:7])
    numpy.negative(_c588, out=_y[7:8])
    numpy.multiply(_c52, numpy.where((_c49*_c589) > 0, numpy.abs(_c49*_c589) ** (n_t), 0.0), out=_y[8:9])
    numpy.add(-_c709 - _c710, -z_rl, out=_y[9:10])
    numpy.negative(_c593, out=_y[10:11])
    numpy.multiply(_c62, numpy.where((_c594*_c60) > 0, numpy.abs(_c594*_c60) ** (n_t), 0.0), out=_y[11:12])
    numpy.add(-_c525 - _c710, -z_rr, out=_y[12:13])
    numpy.negative(_c598, out=_y[13:14])
    numpy.multiply(_c62, numpy.where((_c599*_c60) > 0, numpy.abs(_c599*_c60) ** (n_t), 0.0), out=_y[14:15])
    numpy.multiply(_c207, _c559, out=_y[15:16])
    numpy.add(_c207*_c559 + _c497*_c566*_c574*x_d - _c501*_c506*_c694*y_d - _c506*_c576*x_d - _c508*_c575*y_d - _c576*_c711 - _c711*phi__dot**2, _c296*_c497*_c501*_c577*y_d, out=_y[16:17])
    _y = numpy.moveaxis(_y.reshape((17,) + shape), (0,), (-1,))
    return _y


def static_residual(coordinates, *, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4):
    """Equations at rest f(q, 0, 0) (zero at the static equilibrium).

    Parameters
    ----------
    coordinates : array_like, shape (..., 7)
        [z, theta, phi, z_fl, z_fr, z_rl, z_rr] (SI), every rate and input zero
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]

    Returns
    -------
    residual : numpy.ndarray, shape (..., 7)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    I_yaw = numpy.asarray(I_yaw, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    n_s = numpy.asarray(n_s, dtype=float)
    d_sf = numpy.asarray(d_sf, dtype=float)
    d_sr = numpy.asarray(d_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    c_s_rebound = numpy.asarray(c_s_rebound, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    n_t = numpy.asarray(n_t, dtype=float)
    d_tf = numpy.asarray(d_tf, dtype=float)
    d_tr = numpy.asarray(d_tr, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    g = numpy.asarray(g, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    _q = numpy.asarray(coordinates, dtype=float)
    z__eq = _q[..., 0]
    theta__eq = _q[..., 1]
    phi__eq = _q[..., 2]
    z_fl__eq = _q[..., 3]
    z_fr__eq = _q[..., 4]
    z_rl__eq = _q[..., 5]
    z_rr__eq = _q[..., 6]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(z__eq), numpy.shape(theta__eq), numpy.shape(phi__eq), numpy.shape(z_fl__eq), numpy.shape(z_fr__eq), numpy.shape(z_rl__eq), numpy.shape(z_rr__eq))
    _c0 = numpy.cos(phi__eq)
    _c3 = numpy.sin(phi__eq)
    _c8 = numpy.cos(theta__eq)
    _c9 = _c8*a
    _c24 = numpy.sin(theta__eq)
    _c30 = _c24*_c3
    _c31 = _c0*_c8
    _c35 = (1/2)*track
    _c36 = _c30*_c35
    _c45 = _c31*_c35
    _c49 = d_tf**(-1.0)
    _c50 = -_c49*z_fl__eq + 1
    _c51 = k_t/n_t
    _c52 = _c51*d_tf
    _c53 = _c52*numpy.where((_c50) > 0, numpy.abs(_c50) ** (n_t), 0.0)
    _c54 = numpy.logical_and.reduce((numpy.greater(_c53, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c56 = -_c49*z_fr__eq + 1
    _c57 = _c52*numpy.where((_c56) > 0, numpy.abs(_c56) ** (n_t), 0.0)
    _c58 = numpy.logical_and.reduce((numpy.greater(_c57, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c60 = d_tr**(-1.0)
    _c61 = -_c60*z_rl__eq + 1
    _c62 = _c51*d_tr
    _c63 = _c62*numpy.where((_c61) > 0, numpy.abs(_c61) ** (n_t), 0.0)
    _c64 = numpy.logical_and.reduce((numpy.greater(_c63, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c66 = -_c60*z_rr__eq + 1
    _c67 = _c62*numpy.where((_c66) > 0, numpy.abs(_c66) ** (n_t), 0.0)
    _c68 = numpy.logical_and.reduce((numpy.greater(_c67, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c70 = d_sr**(-1.0)
    _c71 = _c3*_c8
    _c72 = _c35*_c70
    _c73 = _c71*_c72
    _c74 = _c70*b
    _c75 = _c24*_c74 - _c70*z__eq + 1
    _c76 = _c70*z_rl__eq - _c73 + _c75
    _c80 = _c70*z_rr__eq + _c73 + _c75
    _c83 = d_sf**(-1.0)
    _c84 = _c83*z__eq
    _c85 = _c83*a
    _c86 = _c24*_c85
    _c87 = _c35*_c83
    _c88 = _c71*_c87
    _c89 = _c83*z_fl__eq - _c84 - _c86 - _c88 + 1
    _c92 = _c83*z_fr__eq - _c84 - _c86 + _c88 + 1
    _c123 = numpy.where((_c89) > 0, numpy.abs(_c89) ** (n_s), 0.0)
    _c124 = n_s**(-1.0)
    _c125 = d_sf*k_sf
    _c126 = _c124*_c125
    _c127 = _c123*_c126
    _c129 = numpy.where((_c92) > 0, numpy.abs(_c92) ** (n_s), 0.0)
    _c130 = _c126*_c129
    _c131 = numpy.where((_c76) > 0, numpy.abs(_c76) ** (n_s), 0.0)
    _c132 = d_sr*k_sr
    _c133 = _c124*_c132
    _c134 = _c131*_c133
    _c137 = numpy.where((_c80) > 0, numpy.abs(_c80) ** (n_s), 0.0)
    _c138 = _c133*_c137
    _c496 = -g*m_s
    _c578 = g*m_u
    _residual = numpy.zeros((7,) + shape)
    numpy.add(-_c127 - _c130 - _c134 - _c138, -_c496, out=_residual[0:1])
    numpy.add((1/2)*_c123*_c124*_c24*_c3*d_sf*k_sf*track + _c124*_c131*_c8*b*d_sr*k_sr + _c124*_c137*_c8*b*d_sr*k_sr - _c127*_c9 - _c130*_c36 - _c130*_c9 - _c138*_c36, (1/2)*_c124*_c131*_c24*_c3*d_sr*k_sr*track, out=_residual[1:2])
    numpy.add((1/2)*_c0*_c124*_c129*_c8*d_sf*k_sf*track - _c127*_c45 - _c134*_c45, (1/2)*_c0*_c124*_c137*_c8*d_sr*k_sr*track, out=_residual[2:3])
    numpy.add(_c127 + _c578, -numpy.select([_c54,True], [_c53,0], default=numpy.nan), out=_residual[3:4])
    numpy.add(_c130 + _c578, -numpy.select([_c58,True], [_c57,0], default=numpy.nan), out=_residual[4:5])
    numpy.add(_c134 + _c578, -numpy.select([_c64,True], [_c63,0], default=numpy.nan), out=_residual[5:6])
    numpy.add(_c138 + _c578, -numpy.select([_c68,True], [_c67,0], default=numpy.nan), out=_residual[6:7])
    _residual = numpy.moveaxis(_residual.reshape((7,) + shape), (0,), (-1,))
    return _residual


def static_jacobian(coordinates, *, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4):
    """Jacobian df/dq of the equations at rest.

    Parameters
    ----------
    coordinates : array_like, shape (..., 7)
        [z, theta, phi, z_fl, z_fr, z_rl, z_rr] (SI), every rate and input zero
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]

    Returns
    -------
    jacobian : numpy.ndarray, shape (..., 7, 7)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    I_yaw = numpy.asarray(I_yaw, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    n_s = numpy.asarray(n_s, dtype=float)
    d_sf = numpy.asarray(d_sf, dtype=float)
    d_sr = numpy.asarray(d_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    c_s_rebound = numpy.asarray(c_s_rebound, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    n_t = numpy.asarray(n_t, dtype=float)
    d_tf = numpy.asarray(d_tf, dtype=float)
    d_tr = numpy.asarray(d_tr, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    g = numpy.asarray(g, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    _q = numpy.asarray(coordinates, dtype=float)
    z__eq = _q[..., 0]
    theta__eq = _q[..., 1]
    phi__eq = _q[..., 2]
    z_fl__eq = _q[..., 3]
    z_fr__eq = _q[..., 4]
    z_rl__eq = _q[..., 5]
    z_rr__eq = _q[..., 6]
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(z__eq), numpy.shape(theta__eq), numpy.shape(phi__eq), numpy.shape(z_fl__eq), numpy.shape(z_fr__eq), numpy.shape(z_rl__eq), numpy.shape(z_rr__eq))
    _c0 = numpy.cos(phi__eq)
    _c1 = _c0**2
    _c3 = numpy.sin(phi__eq)
    _c8 = numpy.cos(theta__eq)
    _c9 = _c8*a
    _c12 = _c8*b
    _c18 = _c8**2
    _c24 = numpy.sin(theta__eq)
    _c27 = track**2
    _c30 = _c24*_c3
    _c31 = _c0*_c8
    _c32 = _c30*_c31
    _c35 = (1/2)*track
    _c36 = _c30*_c35
    _c43 = _c1*_c27
    _c45 = _c31*_c35
    _c49 = d_tf**(-1.0)
    _c50 = -_c49*z_fl__eq + 1
    _c51 = k_t/n_t
    _c52 = _c51*d_tf
    _c53 = _c52*numpy.where((_c50) > 0, numpy.abs(_c50) ** (n_t), 0.0)
    _c54 = numpy.logical_and.reduce((numpy.greater(_c53, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c56 = -_c49*z_fr__eq + 1
    _c57 = _c52*numpy.where((_c56) > 0, numpy.abs(_c56) ** (n_t), 0.0)
    _c58 = numpy.logical_and.reduce((numpy.greater(_c57, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c60 = d_tr**(-1.0)
    _c61 = -_c60*z_rl__eq + 1
    _c62 = _c51*d_tr
    _c63 = _c62*numpy.where((_c61) > 0, numpy.abs(_c61) ** (n_t), 0.0)
    _c64 = numpy.logical_and.reduce((numpy.greater(_c63, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c66 = -_c60*z_rr__eq + 1
    _c67 = _c62*numpy.where((_c66) > 0, numpy.abs(_c66) ** (n_t), 0.0)
    _c68 = numpy.logical_and.reduce((numpy.greater(_c67, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c70 = d_sr**(-1.0)
    _c71 = _c3*_c8
    _c72 = _c35*_c70
    _c73 = _c71*_c72
    _c74 = _c70*b
    _c75 = _c24*_c74 - _c70*z__eq + 1
    _c76 = _c70*z_rl__eq - _c73 + _c75
    _c77 = n_s - 1
    _c78 = numpy.where((_c76) > 0, numpy.abs(_c76) ** (_c77), 0.0)
    _c79 = _c78*k_sr
    _c80 = _c70*z_rr__eq + _c73 + _c75
    _c81 = numpy.where((_c80) > 0, numpy.abs(_c80) ** (_c77), 0.0)
    _c82 = _c81*k_sr
    _c83 = d_sf**(-1.0)
    _c84 = _c83*z__eq
    _c85 = _c83*a
    _c86 = _c24*_c85
    _c87 = _c35*_c83
    _c88 = _c71*_c87
    _c89 = _c83*z_fl__eq - _c84 - _c86 - _c88 + 1
    _c90 = numpy.where((_c89) > 0, numpy.abs(_c89) ** (_c77), 0.0)
    _c91 = _c90*k_sf
    _c92 = _c83*z_fr__eq - _c84 - _c86 + _c88 + 1
    _c93 = numpy.where((_c92) > 0, numpy.abs(_c92) ** (_c77), 0.0)
    _c94 = _c93*k_sf
    _c96 = _c12*_c79
    _c97 = _c12*_c82
    _c98 = _c36*_c82
    _c99 = _c36*_c79
    _c100 = _c9*_c91
    _c101 = _c100 - _c36*_c91
    _c102 = _c9*_c94
    _c103 = _c102 + _c36*_c94
    _c105 = _c45*_c79
    _c106 = _c45*_c82
    _c107 = _c45*_c91
    _c108 = _c45*_c94
    _c109 = _c105 - _c106 + _c107 - _c108
    _c110 = -_c91
    _c111 = -_c94
    _c112 = -_c79
    _c113 = -_c82
    _c120 = (1/4)*_c91
    _c123 = numpy.where((_c89) > 0, numpy.abs(_c89) ** (n_s), 0.0)
    _c124 = n_s**(-1.0)
    _c125 = d_sf*k_sf
    _c126 = _c124*_c125
    _c127 = _c123*_c126
    _c129 = numpy.where((_c92) > 0, numpy.abs(_c92) ** (n_s), 0.0)
    _c130 = _c126*_c129
    _c131 = numpy.where((_c76) > 0, numpy.abs(_c76) ** (n_s), 0.0)
    _c132 = d_sr*k_sr
    _c133 = _c124*_c132
    _c134 = _c131*_c133
    _c135 = _c24*b
    _c136 = _c134*_c135
    _c137 = numpy.where((_c80) > 0, numpy.abs(_c80) ** (n_s), 0.0)
    _c138 = _c133*_c137
    _c139 = _c135*_c138
    _c141 = _c35*_c71
    _c142 = _c130*_c141
    _c143 = _c138*_c141
    _c144 = _c127*_c141 + _c134*_c141 - _c142 - _c143
    _c145 = _c0*_c24
    _c146 = _c145*_c35
    _c147 = _c138*_c146
    _c148 = _c18*_c35
    _c149 = _c0*b
    _c150 = _c130*_c146
    _c151 = _c18*a
    _c152 = _c0*_c151
    _c153 = _c152*_c94
    _c154 = _c153*_c35
    _c155 = (1/4)*_c27
    _c156 = _c155*_c32
    _c157 = _c156*_c79
    _c158 = _c156*_c82
    _c159 = _c120*_c27
    _c160 = _c159*_c32
    _c161 = _c156*_c94
    _c167 = _c18*_c43
    _c168 = _c120*_c167
    _c169 = (1/4)*_c167
    _c170 = _c169*_c94
    _c171 = _c169*_c79
    _c172 = _c169*_c82
    _c174 = -_c107
    _c175 = -_c105
    _c176 = n_t - 1
    _c177 = k_t*numpy.where((_c50) > 0, numpy.abs(_c50) ** (_c176), 0.0)
    _c178 = -_c177
    _c179 = numpy.select([_c54,True], [_c178,0], default=numpy.nan)
    _c181 = k_t*numpy.where((_c56) > 0, numpy.abs(_c56) ** (_c176), 0.0)
    _c182 = -_c181
    _c183 = numpy.select([_c58,True], [_c182,0], default=numpy.nan)
    _c185 = k_t*numpy.where((_c61) > 0, numpy.abs(_c61) ** (_c176), 0.0)
    _c186 = -_c185
    _c187 = numpy.select([_c64,True], [_c186,0], default=numpy.nan)
    _c189 = k_t*numpy.where((_c66) > 0, numpy.abs(_c66) ** (_c176), 0.0)
    _c190 = -_c189
    _c191 = numpy.select([_c68,True], [_c190,0], default=numpy.nan)
    _c712 = _c12*_c70
    _c713 = _c36*_c70
    _c714 = _c712 - _c713
    _c715 = _c714*_c82*d_sr
    _c716 = _c712 + _c713
    _c717 = _c716*_c79*d_sr
    _c718 = _c83*_c9
    _c719 = _c36*_c83
    _c720 = d_sf*(-_c718 - _c719)
    _c721 = _c720*_c94
    _c722 = -_c718 + _c719
    _c723 = _c722*d_sf
    _c724 = _c723*_c91
    _jacobian = numpy.zeros((49,) + shape)
    numpy.add(_c79 + _c82 + _c91, _c94, out=_jacobian[0:1])
    numpy.add(-_c715 - _c717 - _c721, -_c724, out=_jacobian[1:2])
    _jacobian[2] = _c109
    _jacobian[3] = _c110
    _jacobian[4] = _c111
    _jacobian[5] = _c112
    _jacobian[6] = _c113
    numpy.add(_c101 + _c103 - _c96 - _c97 + _c98, -_c99, out=_jacobian[7:8])
    numpy.add(-_c100*_c723 - _c102*_c720 + _c123*_c124*_c24*a*d_sf*k_sf + (1/2)*_c123*_c124*_c3*_c8*d_sf*k_sf*track + _c124*_c129*_c24*a*d_sf*k_sf + (1/2)*_c124*_c131*_c3*_c8*d_sr*k_sr*track - _c136 - _c139 - _c142 - _c143 + (1/2)*_c24*_c3*_c716*_c78*d_sr*k_sr*track - _c36*_c715 - _c36*_c721 + _c714*_c8*_c81*b*d_sr*k_sr + _c716*_c78*_c8*b*d_sr*k_sr, (1/2)*_c24*_c3*_c722*_c90*d_sf*k_sf*track, out=_jacobian[8:9])
    numpy.add((1/2)*_c0*_c123*_c124*_c24*d_sf*k_sf*track + (1/2)*_c0*_c18*_c81*b*k_sr*track + (1/2)*_c0*_c18*_c90*a*k_sf*track - _c147 - _c148*_c149*_c79 - _c150 - _c154 - _c157 - _c158 - _c160 - _c161, (1/2)*_c0*_c124*_c131*_c24*d_sr*k_sr*track, out=_jacobian[9:10])
    numpy.negative(_c101, out=_jacobian[10:11])
    numpy.negative(_c103, out=_jacobian[11:12])
    numpy.add(_c96, _c99, out=_jacobian[12:13])
    numpy.add(_c97, -_c98, out=_jacobian[13:14])
    _jacobian[14] = _c109
    numpy.add(_c127*_c146 + _c134*_c146 - _c147 - _c150 + _c45*_c715 - _c45*_c717 + _c45*_c721, -_c45*_c724, out=_jacobian[15:16])
    numpy.add(_c144 + _c168 + _c170 + _c171, _c172, out=_jacobian[16:17])
    _jacobian[17] = _c174
    _jacobian[18] = _c108
    _jacobian[19] = _c175
    _jacobian[20] = _c106
    _jacobian[21] = _c110
    _jacobian[22] = _c724
    _jacobian[23] = _c174
    numpy.add(_c91, -_c179, out=_jacobian[24:25])
    _jacobian[28] = _c111
    _jacobian[29] = _c721
    _jacobian[30] = _c108
    numpy.add(_c94, -_c183, out=_jacobian[32:33])
    _jacobian[35] = _c112
    _jacobian[36] = _c717
    _jacobian[37] = _c175
    numpy.add(_c79, -_c187, out=_jacobian[40:41])
    _jacobian[42] = _c113
    _jacobian[43] = _c715
    _jacobian[44] = _c106
    numpy.add(_c82, -_c191, out=_jacobian[48:49])
    _jacobian = numpy.moveaxis(_jacobian.reshape((7, 7) + shape), (0, 1), (-2, -1))
    return _jacobian



def static_equilibrium(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, tol=1e-12, max_iter=60):
    """Static equilibrium: the coordinates where the equations at rest vanish.

    Damped Newton from the reference position (all coordinates zero),
    vectorized over parameter arrays.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    tol : float, default 1e-12
        Converged when every Newton step is below tol * (1 + |q|) (SI units).
    max_iter : int, default 60
        Newton steps before giving up.

    Returns
    -------
    coordinates : numpy.ndarray, shape (..., 7)
        [z, theta, phi, z_fl, z_fr, z_rl, z_rr] at the equilibrium (SI).

    Raises
    ------
    EquilibriumError
        (a RuntimeError) When some parameter set has no equilibrium the iteration can reach,
        or one with an angle coordinate at 90 degrees or more (the car does
        not rest on its springs).
    """
    params = dict(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, I_yaw=I_yaw, m_u=m_u, k_sf=k_sf, k_sr=k_sr, n_s=n_s, d_sf=d_sf, d_sr=d_sr, c_s=c_s, c_s_rebound=c_s_rebound, k_t=k_t, n_t=n_t, d_tf=d_tf, d_tr=d_tr, c_t=c_t, a=a, b=b, track=track, g=g, x_d=x_d, y_d=y_d)
    shape = numpy.broadcast_shapes(*(numpy.shape(v) for v in params.values()))
    q = numpy.zeros(shape + (7,))
    r = static_residual(q, **params)
    for _ in range(max_iter):
        J = static_jacobian(q, **params)
        try:
            step = numpy.linalg.solve(J, -r[..., None])[..., 0]
        except numpy.linalg.LinAlgError:  # a wheel off the road and its spring slack: least squares
            step = (numpy.linalg.pinv(J) @ -r[..., None])[..., 0]
        size = numpy.linalg.norm(r, axis=-1)
        scale = numpy.ones(shape)
        for _ in range(40):
            trial = q + scale[..., None] * step
            r_trial = static_residual(trial, **params)
            worse = ~(numpy.linalg.norm(r_trial, axis=-1) <= size * (1 - 1e-4 * scale))
            worse &= numpy.any(numpy.abs(step) > tol * (1 + numpy.abs(q)), axis=-1)
            if not worse.any():
                break
            scale = numpy.where(worse, scale / 2, scale)
        q, r = trial, r_trial
        if numpy.all(numpy.abs(scale[..., None] * step) <= tol * (1 + numpy.abs(q))):
            tipped = numpy.abs(q[..., [1, 2]]) >= numpy.pi / 2
            if tipped.any():
                raise EquilibriumError(
                    "the static equilibrium of model 'full_car_nl' found for some parameter set has an angle "
                    "of 90 degrees or more (the body tipped over); check that the springs can carry the loads "
                    "(masses, g and the reference deflections)."
                )
            return q
    raise EquilibriumError(
        "static equilibrium of model 'full_car_nl' not found in " + str(max_iter) + " Newton steps; "
        "check that the loads can rest on the springs (masses, g and the reference deflections)."
    )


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
    M, C, K = mass_matrix(**params), damping_matrix(**params), stiffness_matrix(**params)
    return _fit(_determinant(_impedance_rows(M, C, K), M.shape[:-2]), _DEN_MASK)


def _tf_pair(output, input, params):
    k, j = OUTPUTS.index(output), INPUTS.index(input)
    M, C, K = mass_matrix(**params), damping_matrix(**params), stiffness_matrix(**params)
    Zrows = _impedance_rows(M, C, K)
    rows = _bordered_rows(Zrows, input_matrix(**params), input_rate_matrix(**params), output_maps(**params), k, j)
    shape = M.shape[:-2]
    return _fit(_determinant(rows, shape), _NUM_MASK[k][j]), _fit(_determinant(Zrows, shape), _DEN_MASK)


def _tf_num(params):
    M, C, K = mass_matrix(**params), damping_matrix(**params), stiffness_matrix(**params)
    Zrows = _impedance_rows(M, C, K)
    B0, B1, maps = input_matrix(**params), input_rate_matrix(**params), output_maps(**params)
    shape = M.shape[:-2]
    out = numpy.zeros(shape + (len(OUTPUTS), len(INPUTS), len(_DEN_MASK)))
    for k in range(len(OUTPUTS)):
        for j in range(len(INPUTS)):
            out[..., k, j, :] = _fit(_determinant(_bordered_rows(Zrows, B0, B1, maps, k, j), shape), _NUM_MASK[k][j])
    return out


def tf_den(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Denominator det(M s^2 + C s + K), highest power of s first (numeric minor expansion).

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    equilibrium : array_like, shape (..., coordinates), optional
        The operating point; default: solved by static_equilibrium for these parameters.

    Returns
    -------
    den : numpy.ndarray, shape (..., denominator degree + 1)
    """
    params = dict(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, I_yaw=I_yaw, m_u=m_u, k_sf=k_sf, k_sr=k_sr, n_s=n_s, d_sf=d_sf, d_sr=d_sr, c_s=c_s, c_s_rebound=c_s_rebound, k_t=k_t, n_t=n_t, d_tf=d_tf, d_tr=d_tr, c_t=c_t, a=a, b=b, track=track, g=g, x_d=x_d, y_d=y_d)
    params["equilibrium"] = static_equilibrium(**params) if equilibrium is None else equilibrium
    return _tf_den(params)


def tf_num(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Numerators of every output/input pair, highest power first, zero-padded to the denominator's length.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    equilibrium : array_like, shape (..., coordinates), optional
        The operating point; default: solved by static_equilibrium for these parameters.

    Returns
    -------
    num : numpy.ndarray, shape (..., outputs, inputs, denominator degree + 1)
    """
    params = dict(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, I_yaw=I_yaw, m_u=m_u, k_sf=k_sf, k_sr=k_sr, n_s=n_s, d_sf=d_sf, d_sr=d_sr, c_s=c_s, c_s_rebound=c_s_rebound, k_t=k_t, n_t=n_t, d_tf=d_tf, d_tr=d_tr, c_t=c_t, a=a, b=b, track=track, g=g, x_d=x_d, y_d=y_d)
    params["equilibrium"] = static_equilibrium(**params) if equilibrium is None else equilibrium
    return _tf_num(params)


def tf_pair(output, input, *, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Numerator and denominator of one output/input pair (names as in OUTPUTS, INPUTS).

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    I_yaw : float or array_like, default 2620.0
        body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body) [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension rate per corner at its reference deflection [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension rate per corner at its reference deflection [N/m]
    n_s : float or array_like, default 1.5
        suspension spring nonlinear coefficient (1 = linear) [dimensionless]
    d_sf : float or array_like, default 0.17285915322580644
        front suspension reference deflection (static at the defaults) [m]
    d_sr : float or array_like, default 0.1311160759762309
        rear suspension reference deflection (static at the defaults) [m]
    c_s : float or array_like, default 1000.0
        suspension damping in compression [N*s/m]
    c_s_rebound : float or array_like, default 720.0
        suspension damping in rebound [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre rate per corner at its reference deflection [N/m]
    n_t : float or array_like, default 1.25
        tyre spring nonlinear coefficient (1 = linear) [dimensionless]
    d_tf : float or array_like, default 0.030341924946943974
        front tyre reference deflection (static at the defaults) [m]
    d_tr : float or array_like, default 0.025659207947792865
        rear tyre reference deflection (static at the defaults) [m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    g : float or array_like, default 9.80665
        gravitational acceleration [m/s**2]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    equilibrium : array_like, shape (..., coordinates), optional
        The operating point; default: solved by static_equilibrium for these parameters.

    Returns
    -------
    (num, den) : tuple of numpy.ndarray
    """
    params = dict(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, I_yaw=I_yaw, m_u=m_u, k_sf=k_sf, k_sr=k_sr, n_s=n_s, d_sf=d_sf, d_sr=d_sr, c_s=c_s, c_s_rebound=c_s_rebound, k_t=k_t, n_t=n_t, d_tf=d_tf, d_tr=d_tr, c_t=c_t, a=a, b=b, track=track, g=g, x_d=x_d, y_d=y_d)
    params["equilibrium"] = static_equilibrium(**params) if equilibrium is None else equilibrium
    return _tf_pair(output, input, params)
