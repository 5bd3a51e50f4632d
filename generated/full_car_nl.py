# symveh-generated: written by `symveh generate` from full_car_nl.py; do not edit by hand.
# model-sha256: f7d8909a701ea26db0230cd2b5bd8b241e3ffc68ae1c50273567070cbba8048c
# sympy-version: 1.14.0
# symveh-version: 0.1.0
# body-sha256: 3f9f9aaf43219ae506f89d8ea907c7ba6f428ae291a9deb3895a5dd46520f662
"""Generated numeric code for the model 'full_car_nl': Full car 7-DOF, nonlinear: large angles, progressive springs, lift-off.

Plain numpy, vectorized over parameter arrays: every argument broadcasts,
and every matrix comes back with its axes last, shape (..., rows, cols).
"""

import math

import numpy

MODEL = 'full_car_nl'
PARAMETERS = ('m_s', 'I_roll', 'I_pitch', 'I_yaw', 'm_u', 'k_sf', 'k_sr', 'n_s', 'd_sf', 'd_sr', 'c_s', 'c_s_rebound', 'k_t', 'n_t', 'd_tf', 'd_tr', 'c_t', 'a', 'b', 'track', 'g', 'x_d', 'y_d')
UNITS = {'m_s': 'kg', 'I_roll': 'kg*m**2', 'I_pitch': 'kg*m**2', 'I_yaw': 'kg*m**2', 'm_u': 'kg', 'k_sf': 'N/m', 'k_sr': 'N/m', 'n_s': 'dimensionless', 'd_sf': 'm', 'd_sr': 'm', 'c_s': 'N*s/m', 'c_s_rebound': 'N*s/m', 'k_t': 'N/m', 'n_t': 'dimensionless', 'd_tf': 'm', 'd_tr': 'm', 'c_t': 'N*s/m', 'a': 'm', 'b': 'm', 'track': 'm', 'g': 'm/s**2', 'x_d': 'm', 'y_d': 'm'}
DEFAULTS = {'m_s': 1500.0, 'I_roll': 460.0, 'I_pitch': 2160.0, 'I_yaw': 2620.0, 'm_u': 59.0, 'k_sf': 35000.0, 'k_sr': 38000.0, 'n_s': 1.5, 'd_sf': 0.17285915322580644, 'd_sr': 0.1311160759762309, 'c_s': 1000.0, 'c_s_rebound': 720.0, 'k_t': 190000.0, 'n_t': 1.25, 'd_tf': 0.030341924946943974, 'd_tr': 0.025659207947792865, 'c_t': 10.0, 'a': 1.4, 'b': 1.7, 'track': 3.0, 'g': 9.80665, 'x_d': 0.3, 'y_d': 0.4}
COORDINATES = ('z', 'theta', 'phi', 'z_fl', 'z_fr', 'z_rl', 'z_rr')
INPUTS = ('r_fl', 'r_fr', 'r_rl', 'r_rr', 'u_fl', 'u_fr', 'u_rl', 'u_rr')
OUTPUTS = ('z', 'theta', 'phi', 'travel_fl', 'tyre_fl', 'tyre_force_fl', 'travel_fr', 'tyre_fr', 'tyre_force_fr', 'travel_rl', 'tyre_rl', 'tyre_force_rl', 'travel_rr', 'tyre_rr', 'tyre_force_rr', 'body_acceleration', 'seat_acceleration')
INTERNAL_STATES = ()
STATES = ('z', 'theta', 'phi', 'z_fl', 'z_fr', 'z_rl', 'z_rr', 'z_dot', 'theta_dot', 'phi_dot', 'p_z_fl', 'p_z_fr', 'p_z_rl', 'p_z_rr')
NONLINEAR_STATES = ('z', 'theta', 'phi', 'z_fl', 'z_fr', 'z_rl', 'z_rr', 'z_dot', 'theta_dot', 'phi_dot', 'z_fl_dot', 'z_fr_dot', 'z_rl_dot', 'z_rr_dot')
FORMS = 'agree'
FORMS_DETAIL = 'Newton and Lagrange forms agree for every coordinate.'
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
    _c31 = _c24*_c3
    _c32 = _c0*_c8
    _c33 = _c31*_c32
    _c34 = _c28*_c33
    _c35 = -_c34
    _c36 = (1/2)*track
    _c37 = _c31*_c36
    _c38 = _c37*c_s
    _c39 = -_c38
    _c40 = -_c10 - _c39
    _c41 = -_c10 - _c38
    _c42 = _c13 + _c38
    _c43 = _c13 + _c39
    _c44 = _c1*_c27
    _c46 = _c32*_c36
    _c47 = _c46*c_s
    _c48 = -_c47
    _c49 = -c_t
    _c50 = d_tf**(-1.0)
    _c51 = -_c50*z_fl__eq + 1
    _c52 = k_t/n_t
    _c53 = _c52*d_tf
    _c54 = _c53*numpy.where((_c51) > 0, numpy.abs(_c51) ** (n_t), 0.0)
    _c55 = numpy.logical_and.reduce((numpy.greater(_c54, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c56 = numpy.select([_c55,True], [_c49,0], default=numpy.nan)
    _c58 = -_c50*z_fr__eq + 1
    _c59 = _c53*numpy.where((_c58) > 0, numpy.abs(_c58) ** (n_t), 0.0)
    _c60 = numpy.logical_and.reduce((numpy.greater(_c59, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c61 = numpy.select([_c60,True], [_c49,0], default=numpy.nan)
    _c63 = d_tr**(-1.0)
    _c64 = -_c63*z_rl__eq + 1
    _c65 = _c52*d_tr
    _c66 = _c65*numpy.where((_c64) > 0, numpy.abs(_c64) ** (n_t), 0.0)
    _c67 = numpy.logical_and.reduce((numpy.greater(_c66, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c68 = numpy.select([_c67,True], [_c49,0], default=numpy.nan)
    _c70 = -_c63*z_rr__eq + 1
    _c71 = _c65*numpy.where((_c70) > 0, numpy.abs(_c70) ** (n_t), 0.0)
    _c72 = numpy.logical_and.reduce((numpy.greater(_c71, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c73 = numpy.select([_c72,True], [_c49,0], default=numpy.nan)
    _C = numpy.zeros((49,) + shape)
    numpy.multiply(4, c_s, out=_C[0:1])
    _C[1] = _c15
    _C[3] = _c16
    _C[4] = _c16
    _C[5] = _c16
    _C[6] = _c16
    _C[7] = _c15
    numpy.add(_c21 + _c23, _c29, out=_C[8:9])
    _C[9] = _c35
    _C[10] = _c40
    _C[11] = _c41
    _C[12] = _c42
    _C[13] = _c43
    _C[15] = _c35
    numpy.multiply(_c19, _c44, out=_C[16:17])
    _C[17] = _c48
    _C[18] = _c47
    _C[19] = _c48
    _C[20] = _c47
    _C[21] = _c16
    _C[22] = _c40
    _C[23] = _c48
    numpy.add(c_s, -_c56, out=_C[24:25])
    _C[28] = _c16
    _C[29] = _c41
    _C[30] = _c47
    numpy.add(c_s, -_c61, out=_C[32:33])
    _C[35] = _c16
    _C[36] = _c42
    _C[37] = _c48
    numpy.add(c_s, -_c68, out=_C[40:41])
    _C[42] = _c16
    _C[43] = _c43
    _C[44] = _c47
    numpy.add(c_s, -_c73, out=_C[48:49])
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
    _c31 = _c24*_c3
    _c32 = _c0*_c8
    _c33 = _c31*_c32
    _c36 = (1/2)*track
    _c37 = _c31*_c36
    _c44 = _c1*_c27
    _c46 = _c32*_c36
    _c50 = d_tf**(-1.0)
    _c51 = -_c50*z_fl__eq + 1
    _c52 = k_t/n_t
    _c53 = _c52*d_tf
    _c54 = _c53*numpy.where((_c51) > 0, numpy.abs(_c51) ** (n_t), 0.0)
    _c55 = numpy.logical_and.reduce((numpy.greater(_c54, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c58 = -_c50*z_fr__eq + 1
    _c59 = _c53*numpy.where((_c58) > 0, numpy.abs(_c58) ** (n_t), 0.0)
    _c60 = numpy.logical_and.reduce((numpy.greater(_c59, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c63 = d_tr**(-1.0)
    _c64 = -_c63*z_rl__eq + 1
    _c65 = _c52*d_tr
    _c66 = _c65*numpy.where((_c64) > 0, numpy.abs(_c64) ** (n_t), 0.0)
    _c67 = numpy.logical_and.reduce((numpy.greater(_c66, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c70 = -_c63*z_rr__eq + 1
    _c71 = _c65*numpy.where((_c70) > 0, numpy.abs(_c70) ** (n_t), 0.0)
    _c72 = numpy.logical_and.reduce((numpy.greater(_c71, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c75 = d_sr**(-1.0)
    _c76 = _c3*_c8
    _c77 = _c36*_c75
    _c78 = _c76*_c77
    _c79 = _c75*b
    _c80 = _c24*_c79 - _c75*z__eq + 1
    _c81 = _c75*z_rl__eq - _c78 + _c80
    _c82 = n_s - 1
    _c83 = numpy.where((_c81) > 0, numpy.abs(_c81) ** (_c82), 0.0)
    _c84 = _c83*k_sr
    _c85 = _c75*z_rr__eq + _c78 + _c80
    _c86 = numpy.where((_c85) > 0, numpy.abs(_c85) ** (_c82), 0.0)
    _c87 = _c86*k_sr
    _c88 = d_sf**(-1.0)
    _c89 = _c88*z__eq
    _c90 = _c88*a
    _c91 = _c24*_c90
    _c92 = _c36*_c88
    _c93 = _c76*_c92
    _c94 = _c88*z_fl__eq - _c89 - _c91 - _c93 + 1
    _c95 = numpy.where((_c94) > 0, numpy.abs(_c94) ** (_c82), 0.0)
    _c96 = _c95*k_sf
    _c97 = _c88*z_fr__eq - _c89 - _c91 + _c93 + 1
    _c98 = numpy.where((_c97) > 0, numpy.abs(_c97) ** (_c82), 0.0)
    _c99 = _c98*k_sf
    _c101 = _c12*_c84
    _c102 = _c12*_c87
    _c103 = _c37*_c87
    _c104 = _c37*_c84
    _c105 = _c9*_c96
    _c106 = _c105 - _c37*_c96
    _c107 = _c9*_c99
    _c108 = _c107 + _c37*_c99
    _c109 = -_c101 - _c102 + _c103 - _c104 + _c106 + _c108
    _c110 = _c46*_c84
    _c111 = _c46*_c87
    _c112 = _c46*_c96
    _c113 = _c46*_c99
    _c114 = _c110 - _c111 + _c112 - _c113
    _c115 = -_c96
    _c116 = -_c99
    _c117 = -_c84
    _c118 = -_c87
    _c119 = _c17*_c18
    _c120 = _c119*_c96
    _c121 = _c119*_c99
    _c122 = _c18*_c22
    _c123 = _c122*_c84
    _c124 = _c122*_c87
    _c125 = (1/4)*_c96
    _c126 = _c26*_c27
    _c127 = (1/4)*_c126
    _c128 = numpy.where((_c94) > 0, numpy.abs(_c94) ** (n_s), 0.0)
    _c129 = n_s**(-1.0)
    _c130 = d_sf*k_sf
    _c131 = _c129*_c130
    _c132 = _c128*_c131
    _c133 = _c24*a
    _c134 = numpy.where((_c97) > 0, numpy.abs(_c97) ** (n_s), 0.0)
    _c135 = _c131*_c134
    _c136 = numpy.where((_c81) > 0, numpy.abs(_c81) ** (n_s), 0.0)
    _c137 = d_sr*k_sr
    _c138 = _c129*_c137
    _c139 = _c136*_c138
    _c140 = _c24*b
    _c141 = _c139*_c140
    _c142 = numpy.where((_c85) > 0, numpy.abs(_c85) ** (n_s), 0.0)
    _c143 = _c138*_c142
    _c144 = _c140*_c143
    _c145 = _c31*track
    _c146 = _c36*_c76
    _c147 = _c135*_c146
    _c148 = _c143*_c146
    _c149 = _c132*_c146 + _c139*_c146 - _c147 - _c148
    _c151 = _c0*_c24
    _c152 = _c151*_c36
    _c153 = _c143*_c152
    _c154 = _c18*_c36
    _c155 = _c0*b
    _c156 = _c135*_c152
    _c157 = _c18*a
    _c158 = _c0*_c157
    _c159 = _c158*_c99
    _c160 = _c159*_c36
    _c161 = (1/4)*_c27
    _c162 = _c161*_c33
    _c163 = _c162*_c84
    _c164 = _c162*_c87
    _c165 = _c125*_c27
    _c166 = _c165*_c33
    _c167 = _c162*_c99
    _c168 = (1/2)*_c0*_c128*_c129*_c24*d_sf*k_sf*track + (1/2)*_c0*_c129*_c136*_c24*d_sr*k_sr*track + (1/2)*_c0*_c18*_c86*b*k_sr*track + (1/2)*_c0*_c18*_c95*a*k_sf*track - _c153 - _c154*_c155*_c84 - _c156 - _c160 - _c163 - _c164 - _c166 - _c167
    _c169 = -_c106
    _c170 = -_c108
    _c171 = _c101 + _c104
    _c172 = _c102 - _c103
    _c173 = _c18*_c44
    _c174 = _c125*_c173
    _c175 = (1/4)*_c173
    _c176 = _c175*_c99
    _c177 = _c175*_c84
    _c178 = _c175*_c87
    _c180 = -_c112
    _c181 = -_c110
    _c182 = n_t - 1
    _c183 = k_t*numpy.where((_c51) > 0, numpy.abs(_c51) ** (_c182), 0.0)
    _c184 = -_c183
    _c185 = numpy.select([_c55,True], [_c184,0], default=numpy.nan)
    _c187 = k_t*numpy.where((_c58) > 0, numpy.abs(_c58) ** (_c182), 0.0)
    _c188 = -_c187
    _c189 = numpy.select([_c60,True], [_c188,0], default=numpy.nan)
    _c191 = k_t*numpy.where((_c64) > 0, numpy.abs(_c64) ** (_c182), 0.0)
    _c192 = -_c191
    _c193 = numpy.select([_c67,True], [_c192,0], default=numpy.nan)
    _c195 = k_t*numpy.where((_c70) > 0, numpy.abs(_c70) ** (_c182), 0.0)
    _c196 = -_c195
    _c197 = numpy.select([_c72,True], [_c196,0], default=numpy.nan)
    _K = numpy.zeros((49,) + shape)
    numpy.add(_c84 + _c87 + _c96, _c99, out=_K[0:1])
    _K[1] = _c109
    _K[2] = _c114
    _K[3] = _c115
    _K[4] = _c116
    _K[5] = _c117
    _K[6] = _c118
    _K[7] = _c109
    numpy.add(_c101*_c145 - _c102*_c145 + _c107*_c145 + _c120 + _c121 + _c123 + _c124 + _c125*_c126 + _c127*_c84 + _c127*_c87 + _c127*_c99 + _c132*_c133 + _c133*_c135 - _c141 - _c144 + _c149, -_c105*_c145, out=_K[8:9])
    _K[9] = _c168
    _K[10] = _c169
    _K[11] = _c170
    _K[12] = _c171
    _K[13] = _c172
    _K[14] = _c114
    _K[15] = _c168
    numpy.add(_c149 + _c174 + _c176 + _c177, _c178, out=_K[16:17])
    _K[17] = _c180
    _K[18] = _c113
    _K[19] = _c181
    _K[20] = _c111
    _K[21] = _c115
    _K[22] = _c169
    _K[23] = _c180
    numpy.add(_c96, -_c185, out=_K[24:25])
    _K[28] = _c116
    _K[29] = _c170
    _K[30] = _c113
    numpy.add(_c99, -_c189, out=_K[32:33])
    _K[35] = _c117
    _K[36] = _c171
    _K[37] = _c181
    numpy.add(_c84, -_c193, out=_K[40:41])
    _K[42] = _c118
    _K[43] = _c172
    _K[44] = _c111
    numpy.add(_c87, -_c197, out=_K[48:49])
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
    _c31 = _c24*_c3
    _c32 = _c0*_c8
    _c36 = (1/2)*track
    _c37 = _c31*_c36
    _c46 = _c32*_c36
    _c50 = d_tf**(-1.0)
    _c51 = -_c50*z_fl__eq + 1
    _c52 = k_t/n_t
    _c53 = _c52*d_tf
    _c54 = _c53*numpy.where((_c51) > 0, numpy.abs(_c51) ** (n_t), 0.0)
    _c55 = numpy.logical_and.reduce((numpy.greater(_c54, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c58 = -_c50*z_fr__eq + 1
    _c59 = _c53*numpy.where((_c58) > 0, numpy.abs(_c58) ** (n_t), 0.0)
    _c60 = numpy.logical_and.reduce((numpy.greater(_c59, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c63 = d_tr**(-1.0)
    _c64 = -_c63*z_rl__eq + 1
    _c65 = _c52*d_tr
    _c66 = _c65*numpy.where((_c64) > 0, numpy.abs(_c64) ** (n_t), 0.0)
    _c67 = numpy.logical_and.reduce((numpy.greater(_c66, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c70 = -_c63*z_rr__eq + 1
    _c71 = _c65*numpy.where((_c70) > 0, numpy.abs(_c70) ** (n_t), 0.0)
    _c72 = numpy.logical_and.reduce((numpy.greater(_c71, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c182 = n_t - 1
    _c183 = k_t*numpy.where((_c51) > 0, numpy.abs(_c51) ** (_c182), 0.0)
    _c187 = k_t*numpy.where((_c58) > 0, numpy.abs(_c58) ** (_c182), 0.0)
    _c191 = k_t*numpy.where((_c64) > 0, numpy.abs(_c64) ** (_c182), 0.0)
    _c195 = k_t*numpy.where((_c70) > 0, numpy.abs(_c70) ** (_c182), 0.0)
    _c199 = -_c37
    _c204 = -_c46
    _c205 = numpy.select([_c55,True], [_c183,0], default=numpy.nan)
    _c206 = numpy.select([_c60,True], [_c187,0], default=numpy.nan)
    _c207 = numpy.select([_c67,True], [_c191,0], default=numpy.nan)
    _c208 = numpy.select([_c72,True], [_c195,0], default=numpy.nan)
    _B0 = numpy.zeros((56,) + shape)
    _B0[4] = 1
    _B0[5] = 1
    _B0[6] = 1
    _B0[7] = 1
    numpy.add(_c199, _c9, out=_B0[12:13])
    numpy.add(_c37, _c9, out=_B0[13:14])
    numpy.add(-_c12, -_c37, out=_B0[14:15])
    numpy.add(-_c12, -_c199, out=_B0[15:16])
    _B0[20] = _c46
    _B0[21] = _c204
    _B0[22] = _c46
    _B0[23] = _c204
    _B0[24] = _c205
    _B0[28] = -1
    _B0[33] = _c206
    _B0[37] = -1
    _B0[42] = _c207
    _B0[46] = -1
    _B0[51] = _c208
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
    _c50 = d_tf**(-1.0)
    _c51 = -_c50*z_fl__eq + 1
    _c52 = k_t/n_t
    _c53 = _c52*d_tf
    _c54 = _c53*numpy.where((_c51) > 0, numpy.abs(_c51) ** (n_t), 0.0)
    _c55 = numpy.logical_and.reduce((numpy.greater(_c54, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c58 = -_c50*z_fr__eq + 1
    _c59 = _c53*numpy.where((_c58) > 0, numpy.abs(_c58) ** (n_t), 0.0)
    _c60 = numpy.logical_and.reduce((numpy.greater(_c59, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c63 = d_tr**(-1.0)
    _c64 = -_c63*z_rl__eq + 1
    _c65 = _c52*d_tr
    _c66 = _c65*numpy.where((_c64) > 0, numpy.abs(_c64) ** (n_t), 0.0)
    _c67 = numpy.logical_and.reduce((numpy.greater(_c66, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c70 = -_c63*z_rr__eq + 1
    _c71 = _c65*numpy.where((_c70) > 0, numpy.abs(_c70) ** (n_t), 0.0)
    _c72 = numpy.logical_and.reduce((numpy.greater(_c71, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c209 = numpy.select([_c55,True], [c_t,0], default=numpy.nan)
    _c210 = numpy.select([_c60,True], [c_t,0], default=numpy.nan)
    _c211 = numpy.select([_c67,True], [c_t,0], default=numpy.nan)
    _c212 = numpy.select([_c72,True], [c_t,0], default=numpy.nan)
    _B1 = numpy.zeros((56,) + shape)
    _B1[24] = _c209
    _B1[33] = _c210
    _B1[42] = _c211
    _B1[51] = _c212
    _B1 = numpy.moveaxis(_B1.reshape((7, 8) + shape), (0, 1), (-2, -1))
    return _B1


def state_coupling_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Coupling Kw of the internal states into the coordinates' equations.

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
    Kw : numpy.ndarray, shape (..., 7, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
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
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d))
    _Kw = numpy.zeros((0,) + shape)
    _Kw = numpy.moveaxis(_Kw.reshape((7, 0) + shape), (0, 1), (-2, -1))
    return _Kw


def state_rate_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Rate matrix E of the internal states' first-order equations.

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
    E : numpy.ndarray, shape (..., 0, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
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
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d))
    _E = numpy.zeros((0,) + shape)
    _E = numpy.moveaxis(_E.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _E


def state_coordinate_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Coordinate matrix Gq of the internal states' equations.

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
    Gq : numpy.ndarray, shape (..., 0, 7)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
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
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d))
    _Gq = numpy.zeros((0,) + shape)
    _Gq = numpy.moveaxis(_Gq.reshape((0, 7) + shape), (0, 1), (-2, -1))
    return _Gq


def state_velocity_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Velocity matrix Gv of the internal states' equations.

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
    Gv : numpy.ndarray, shape (..., 0, 7)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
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
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d))
    _Gv = numpy.zeros((0,) + shape)
    _Gv = numpy.moveaxis(_Gv.reshape((0, 7) + shape), (0, 1), (-2, -1))
    return _Gv


def state_self_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Matrix Gw of the internal states in their own equations.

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
    Gw : numpy.ndarray, shape (..., 0, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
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
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d))
    _Gw = numpy.zeros((0,) + shape)
    _Gw = numpy.moveaxis(_Gw.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _Gw


def state_equation_input_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Input matrix Hu of the internal states' equations.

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
    Hu : numpy.ndarray, shape (..., 0, 8)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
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
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d))
    _Hu = numpy.zeros((0,) + shape)
    _Hu = numpy.moveaxis(_Hu.reshape((0, 8) + shape), (0, 1), (-2, -1))
    return _Hu


def state_equation_input_rate_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Input-rate matrix Hd of the internal states' equations.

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
    Hd : numpy.ndarray, shape (..., 0, 8)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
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
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d))
    _Hd = numpy.zeros((0,) + shape)
    _Hd = numpy.moveaxis(_Hd.reshape((0, 8) + shape), (0, 1), (-2, -1))
    return _Hd


def internal_states_at_rest(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """The internal states at the static equilibrium (the linear model's operating point).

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
    w : numpy.ndarray, shape (..., 0)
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
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(I_yaw), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(n_s), numpy.shape(d_sf), numpy.shape(d_sr), numpy.shape(c_s), numpy.shape(c_s_rebound), numpy.shape(k_t), numpy.shape(n_t), numpy.shape(d_tf), numpy.shape(d_tr), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(g), numpy.shape(x_d), numpy.shape(y_d))
    _w = numpy.zeros((0,) + shape)
    _w = numpy.moveaxis(_w.reshape((0,) + shape), (0,), (-1,))
    return _w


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
    _c31 = _c24*_c3
    _c32 = _c0*_c8
    _c33 = _c31*_c32
    _c34 = _c28*_c33
    _c36 = (1/2)*track
    _c37 = _c31*_c36
    _c44 = _c1*_c27
    _c45 = _c19*_c44
    _c46 = _c32*_c36
    _c47 = _c46*c_s
    _c49 = -c_t
    _c50 = d_tf**(-1.0)
    _c51 = -_c50*z_fl__eq + 1
    _c52 = k_t/n_t
    _c53 = _c52*d_tf
    _c54 = _c53*numpy.where((_c51) > 0, numpy.abs(_c51) ** (n_t), 0.0)
    _c55 = numpy.logical_and.reduce((numpy.greater(_c54, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c56 = numpy.select([_c55,True], [_c49,0], default=numpy.nan)
    _c58 = -_c50*z_fr__eq + 1
    _c59 = _c53*numpy.where((_c58) > 0, numpy.abs(_c58) ** (n_t), 0.0)
    _c60 = numpy.logical_and.reduce((numpy.greater(_c59, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c61 = numpy.select([_c60,True], [_c49,0], default=numpy.nan)
    _c63 = d_tr**(-1.0)
    _c64 = -_c63*z_rl__eq + 1
    _c65 = _c52*d_tr
    _c66 = _c65*numpy.where((_c64) > 0, numpy.abs(_c64) ** (n_t), 0.0)
    _c67 = numpy.logical_and.reduce((numpy.greater(_c66, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c68 = numpy.select([_c67,True], [_c49,0], default=numpy.nan)
    _c70 = -_c63*z_rr__eq + 1
    _c71 = _c65*numpy.where((_c70) > 0, numpy.abs(_c70) ** (n_t), 0.0)
    _c72 = numpy.logical_and.reduce((numpy.greater(_c71, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c73 = numpy.select([_c72,True], [_c49,0], default=numpy.nan)
    _c75 = d_sr**(-1.0)
    _c76 = _c3*_c8
    _c77 = _c36*_c75
    _c78 = _c76*_c77
    _c79 = _c75*b
    _c80 = _c24*_c79 - _c75*z__eq + 1
    _c81 = _c75*z_rl__eq - _c78 + _c80
    _c82 = n_s - 1
    _c83 = numpy.where((_c81) > 0, numpy.abs(_c81) ** (_c82), 0.0)
    _c84 = _c83*k_sr
    _c85 = _c75*z_rr__eq + _c78 + _c80
    _c86 = numpy.where((_c85) > 0, numpy.abs(_c85) ** (_c82), 0.0)
    _c87 = _c86*k_sr
    _c88 = d_sf**(-1.0)
    _c89 = _c88*z__eq
    _c90 = _c88*a
    _c91 = _c24*_c90
    _c92 = _c36*_c88
    _c93 = _c76*_c92
    _c94 = _c88*z_fl__eq - _c89 - _c91 - _c93 + 1
    _c95 = numpy.where((_c94) > 0, numpy.abs(_c94) ** (_c82), 0.0)
    _c96 = _c95*k_sf
    _c97 = _c88*z_fr__eq - _c89 - _c91 + _c93 + 1
    _c98 = numpy.where((_c97) > 0, numpy.abs(_c97) ** (_c82), 0.0)
    _c99 = _c98*k_sf
    _c119 = _c17*_c18
    _c120 = _c119*_c96
    _c121 = _c119*_c99
    _c122 = _c18*_c22
    _c123 = _c122*_c84
    _c124 = _c122*_c87
    _c125 = (1/4)*_c96
    _c126 = _c26*_c27
    _c128 = numpy.where((_c94) > 0, numpy.abs(_c94) ** (n_s), 0.0)
    _c129 = n_s**(-1.0)
    _c130 = d_sf*k_sf
    _c131 = _c129*_c130
    _c132 = _c128*_c131
    _c133 = _c24*a
    _c134 = numpy.where((_c97) > 0, numpy.abs(_c97) ** (n_s), 0.0)
    _c135 = _c131*_c134
    _c136 = numpy.where((_c81) > 0, numpy.abs(_c81) ** (n_s), 0.0)
    _c137 = d_sr*k_sr
    _c138 = _c129*_c137
    _c139 = _c136*_c138
    _c142 = numpy.where((_c85) > 0, numpy.abs(_c85) ** (n_s), 0.0)
    _c143 = _c138*_c142
    _c145 = _c31*track
    _c151 = _c0*_c24
    _c154 = _c18*_c36
    _c155 = _c0*b
    _c157 = _c18*a
    _c158 = _c0*_c157
    _c159 = _c158*_c99
    _c160 = _c159*_c36
    _c161 = (1/4)*_c27
    _c162 = _c161*_c33
    _c163 = _c162*_c84
    _c164 = _c162*_c87
    _c165 = _c125*_c27
    _c166 = _c165*_c33
    _c167 = _c162*_c99
    _c173 = _c18*_c44
    _c174 = _c125*_c173
    _c175 = (1/4)*_c173
    _c176 = _c175*_c99
    _c177 = _c175*_c84
    _c178 = _c175*_c87
    _c182 = n_t - 1
    _c183 = k_t*numpy.where((_c51) > 0, numpy.abs(_c51) ** (_c182), 0.0)
    _c184 = -_c183
    _c185 = numpy.select([_c55,True], [_c184,0], default=numpy.nan)
    _c187 = k_t*numpy.where((_c58) > 0, numpy.abs(_c58) ** (_c182), 0.0)
    _c188 = -_c187
    _c189 = numpy.select([_c60,True], [_c188,0], default=numpy.nan)
    _c191 = k_t*numpy.where((_c64) > 0, numpy.abs(_c64) ** (_c182), 0.0)
    _c192 = -_c191
    _c193 = numpy.select([_c67,True], [_c192,0], default=numpy.nan)
    _c195 = k_t*numpy.where((_c70) > 0, numpy.abs(_c70) ** (_c182), 0.0)
    _c196 = -_c195
    _c197 = numpy.select([_c72,True], [_c196,0], default=numpy.nan)
    _c213 = m_s**(-1.0)
    _c214 = _c213*_c84
    _c215 = _c213*_c87
    _c216 = _c213*_c96
    _c217 = _c213*_c99
    _c218 = _c214 + _c215 + _c216 + _c217
    _c220 = _c216*_c9
    _c221 = _c217*_c9
    _c222 = _c215*_c37
    _c223 = _c217*_c37
    _c225 = -1/2*_c0*_c213*_c8*_c86*k_sr*track - 1/2*_c0*_c213*_c8*_c98*k_sf*track + _c214*_c46 + _c216*_c46
    _c227 = _c213*_c7
    _c229 = _c213*c_s
    _c230 = 2*_c229
    _c231 = _c230*_c9
    _c233 = _c6**(-1.0)
    _c234 = _c12*_c233
    _c235 = _c234*_c84
    _c236 = _c234*_c87
    _c237 = 2*_c2
    _c238 = 2*_c5
    _c239 = (_c237 + _c238)**(-1.0)
    _c240 = _c239*track
    _c241 = _c240*_c31
    _c242 = _c241*_c87
    _c243 = _c241*_c84
    _c244 = _c233*_c9
    _c245 = _c244*_c96
    _c246 = _c241*_c96
    _c247 = _c245 - _c246
    _c248 = _c244*_c99
    _c249 = _c241*_c99
    _c250 = _c248 + _c249
    _c252 = _c128*_c130
    _c253 = (_c2*n_s + _c5*n_s)**(-1.0)
    _c254 = _c133*_c253
    _c255 = _c130*_c134
    _c256 = _c123*_c233
    _c257 = _c124*_c233
    _c258 = _c120*_c233
    _c259 = _c121*_c233
    _c260 = _c136*_c137
    _c261 = (_c237*n_s + _c238*n_s)**(-1.0)
    _c262 = _c261*track
    _c263 = _c262*_c76
    _c264 = (4*_c2 + 4*_c5)**(-1.0)
    _c265 = _c126*_c264
    _c266 = _c265*_c84
    _c267 = _c265*_c87
    _c268 = _c265*_c96
    _c269 = _c265*_c99
    _c271 = _c137*_c142
    _c272 = _c151*_c262
    _c273 = _c255*_c262
    _c274 = _c260*_c272
    _c275 = _c155*_c84
    _c276 = _c18*_c240
    _c277 = _c275*_c276
    _c278 = _c252*_c272
    _c279 = _c159*_c240
    _c280 = _c155*_c87
    _c281 = _c240*_c96
    _c282 = _c264*_c27
    _c283 = _c282*_c33
    _c284 = _c282*_c96
    _c289 = _c21*_c233
    _c290 = _c23*_c233
    _c291 = _c233*_c29
    _c294 = _c10*_c233
    _c295 = _c241*c_s
    _c296 = -_c295
    _c299 = _c13*_c233
    _c302 = I_roll**(-1.0)
    _c303 = _c302*_c46
    _c304 = _c303*_c84
    _c305 = -_c303*_c87
    _c306 = _c303*_c96
    _c307 = -_c303*_c99
    _c309 = _c302*_c36
    _c310 = _c151*_c309
    _c311 = _c154*_c302
    _c312 = _c36*_c96
    _c314 = _c309*_c76
    _c315 = _c177*_c302
    _c316 = _c178*_c302
    _c317 = _c174*_c302
    _c318 = _c176*_c302
    _c321 = _c302*_c45
    _c323 = _c302*_c47
    _c324 = -_c323
    _c325 = m_u**(-1.0)
    _c326 = _c325*_c96
    _c330 = _c325*c_s
    _c331 = _c330*_c9
    _c332 = _c330*_c37
    _c333 = -_c332
    _c335 = _c330*_c46
    _c337 = _c325*_c99
    _c342 = -_c335
    _c344 = _c325*_c84
    _c348 = _c12*_c330
    _c351 = _c325*_c87
    _A = numpy.zeros((196,) + shape)
    _A[7] = 1
    _A[22] = 1
    _A[37] = 1
    _A[52] = 1
    _A[67] = 1
    _A[82] = 1
    _A[97] = 1
    numpy.negative(_c218, out=_A[98:99])
    numpy.add((1/2)*_c213*_c24*_c3*_c83*k_sr*track + _c213*_c8*_c83*b*k_sr + _c213*_c8*_c86*b*k_sr - _c220 - _c221 - _c222 - _c223, (1/2)*_c213*_c24*_c3*_c95*k_sf*track, out=_A[99:100])
    numpy.negative(_c225, out=_A[100:101])
    _A[101] = _c216
    _A[102] = _c217
    _A[103] = _c214
    _A[104] = _c215
    numpy.negative(_c227, out=_A[105:106])
    numpy.add(-_c231, 2*_c213*_c8*b*c_s, out=_A[106:107])
    _A[108] = _c229
    _A[109] = _c229
    _A[110] = _c229
    _A[111] = _c229
    numpy.add(_c235 + _c236 - _c242 + _c243 - _c247, -_c250, out=_A[112:113])
    numpy.add(_c134*_c261*_c3*_c8*d_sf*k_sf*track + _c136*_c24*_c253*b*d_sr*k_sr + _c142*_c24*_c253*b*d_sr*k_sr + _c142*_c261*_c3*_c8*d_sr*k_sr*track - _c145*_c235 - _c145*_c248 + _c233*_c24*_c3*_c8*_c86*b*k_sr*track - _c252*_c254 - _c252*_c263 - _c254*_c255 - _c256 - _c257 - _c258 - _c259 - _c260*_c263 - _c266 - _c267 - _c268 - _c269, _c233*_c24*_c3*_c8*_c95*a*k_sf*track, out=_A[113:114])
    numpy.add(_c151*_c273 - _c158*_c281 + _c271*_c272 - _c274 + _c277 - _c278 + _c279 + _c283*_c84 + _c283*_c87 + _c283*_c99 + _c284*_c33, -_c276*_c280, out=_A[114:115])
    _A[115] = _c247
    _A[116] = _c250
    numpy.add(-_c235, -_c243, out=_A[117:118])
    numpy.add(_c242, -_c236, out=_A[118:119])
    numpy.add(-_c11*_c233, 2*_c233*_c8*b*c_s, out=_A[119:120])
    numpy.add(-_c289 - _c290, -_c291, out=_A[120:121])
    numpy.multiply(_c233, _c34, out=_A[121:122])
    numpy.add(_c294, _c296, out=_A[122:123])
    numpy.add(_c294, _c295, out=_A[123:124])
    numpy.add(-_c295, -_c299, out=_A[124:125])
    numpy.add(-_c296, -_c299, out=_A[125:126])
    numpy.add(-_c304 - _c305 - _c306, -_c307, out=_A[126:127])
    numpy.add(-_c132*_c310 + _c135*_c310 - _c139*_c310 + _c143*_c310 + _c160*_c302 + _c163*_c302 + _c164*_c302 + _c166*_c302 + _c167*_c302 + _c275*_c311 - _c280*_c311, -_c158*_c302*_c312, out=_A[127:128])
    numpy.add((1/2)*_c129*_c134*_c3*_c302*_c8*d_sf*k_sf*track - _c132*_c314 - _c139*_c314 - _c315 - _c316 - _c317 - _c318, (1/2)*_c129*_c142*_c3*_c302*_c8*d_sr*k_sr*track, out=_A[128:129])
    _A[129] = _c306
    _A[130] = _c307
    _A[131] = _c304
    _A[132] = _c305
    numpy.multiply(_c302, _c34, out=_A[134:135])
    numpy.negative(_c321, out=_A[135:136])
    _A[136] = _c323
    _A[137] = _c324
    _A[138] = _c323
    _A[139] = _c324
    _A[140] = _c326
    numpy.add(_c326*_c9, -_c326*_c37, out=_A[141:142])
    numpy.multiply(_c326, _c46, out=_A[142:143])
    numpy.add(-_c326, _c185*_c325, out=_A[143:144])
    _A[147] = _c330
    numpy.add(_c331, _c333, out=_A[148:149])
    _A[149] = _c335
    numpy.add(-_c330, _c325*_c56, out=_A[150:151])
    _A[154] = _c337
    numpy.add(_c337*_c37, _c337*_c9, out=_A[155:156])
    numpy.multiply(-_c337, _c46, out=_A[156:157])
    numpy.add(-_c337, _c189*_c325, out=_A[158:159])
    _A[161] = _c330
    numpy.add(_c331, _c332, out=_A[162:163])
    _A[163] = _c342
    numpy.add(-_c330, _c325*_c61, out=_A[165:166])
    _A[168] = _c344
    numpy.add(-_c12*_c344, -_c344*_c37, out=_A[169:170])
    numpy.multiply(_c344, _c46, out=_A[170:171])
    numpy.add(-_c344, _c193*_c325, out=_A[173:174])
    _A[175] = _c330
    numpy.add(-_c332, -_c348, out=_A[176:177])
    _A[177] = _c335
    numpy.add(-_c330, _c325*_c68, out=_A[180:181])
    _A[182] = _c351
    numpy.add(-_c12*_c351, (1/2)*_c24*_c3*_c325*_c86*k_sr*track, out=_A[183:184])
    numpy.multiply(-_c351, _c46, out=_A[184:185])
    numpy.add(-_c351, _c197*_c325, out=_A[188:189])
    _A[189] = _c330
    numpy.add(-_c333, -_c348, out=_A[190:191])
    _A[191] = _c342
    numpy.add(-_c330, _c325*_c73, out=_A[195:196])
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
    _c31 = _c24*_c3
    _c32 = _c0*_c8
    _c36 = (1/2)*track
    _c46 = _c32*_c36
    _c49 = -c_t
    _c50 = d_tf**(-1.0)
    _c51 = -_c50*z_fl__eq + 1
    _c52 = k_t/n_t
    _c53 = _c52*d_tf
    _c54 = _c53*numpy.where((_c51) > 0, numpy.abs(_c51) ** (n_t), 0.0)
    _c55 = numpy.logical_and.reduce((numpy.greater(_c54, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c56 = numpy.select([_c55,True], [_c49,0], default=numpy.nan)
    _c58 = -_c50*z_fr__eq + 1
    _c59 = _c53*numpy.where((_c58) > 0, numpy.abs(_c58) ** (n_t), 0.0)
    _c60 = numpy.logical_and.reduce((numpy.greater(_c59, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c61 = numpy.select([_c60,True], [_c49,0], default=numpy.nan)
    _c63 = d_tr**(-1.0)
    _c64 = -_c63*z_rl__eq + 1
    _c65 = _c52*d_tr
    _c66 = _c65*numpy.where((_c64) > 0, numpy.abs(_c64) ** (n_t), 0.0)
    _c67 = numpy.logical_and.reduce((numpy.greater(_c66, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c68 = numpy.select([_c67,True], [_c49,0], default=numpy.nan)
    _c70 = -_c63*z_rr__eq + 1
    _c71 = _c65*numpy.where((_c70) > 0, numpy.abs(_c70) ** (n_t), 0.0)
    _c72 = numpy.logical_and.reduce((numpy.greater(_c71, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c73 = numpy.select([_c72,True], [_c49,0], default=numpy.nan)
    _c145 = _c31*track
    _c182 = n_t - 1
    _c183 = k_t*numpy.where((_c51) > 0, numpy.abs(_c51) ** (_c182), 0.0)
    _c187 = k_t*numpy.where((_c58) > 0, numpy.abs(_c58) ** (_c182), 0.0)
    _c191 = k_t*numpy.where((_c64) > 0, numpy.abs(_c64) ** (_c182), 0.0)
    _c195 = k_t*numpy.where((_c70) > 0, numpy.abs(_c70) ** (_c182), 0.0)
    _c205 = numpy.select([_c55,True], [_c183,0], default=numpy.nan)
    _c206 = numpy.select([_c60,True], [_c187,0], default=numpy.nan)
    _c207 = numpy.select([_c67,True], [_c191,0], default=numpy.nan)
    _c208 = numpy.select([_c72,True], [_c195,0], default=numpy.nan)
    _c209 = numpy.select([_c55,True], [c_t,0], default=numpy.nan)
    _c210 = numpy.select([_c60,True], [c_t,0], default=numpy.nan)
    _c211 = numpy.select([_c67,True], [c_t,0], default=numpy.nan)
    _c212 = numpy.select([_c72,True], [c_t,0], default=numpy.nan)
    _c213 = m_s**(-1.0)
    _c229 = _c213*c_s
    _c233 = _c6**(-1.0)
    _c234 = _c12*_c233
    _c237 = 2*_c2
    _c238 = 2*_c5
    _c239 = (_c237 + _c238)**(-1.0)
    _c240 = _c239*track
    _c241 = _c240*_c31
    _c244 = _c233*_c9
    _c302 = I_roll**(-1.0)
    _c303 = _c302*_c46
    _c325 = m_u**(-1.0)
    _c330 = _c325*c_s
    _c357 = _c209*_c325
    _c358 = _c210*_c325
    _c359 = _c211*_c325
    _c360 = _c212*_c325
    _c365 = (_c2*m_u + _c5*m_u)**(-1.0)
    _c366 = _c10*_c365
    _c367 = _c209*_c366
    _c368 = (_c237*m_u + _c238*m_u)**(-1.0)
    _c369 = _c368*c_s
    _c370 = _c145*_c369
    _c371 = _c209*_c370
    _c373 = _c210*_c366
    _c374 = _c210*_c370
    _c376 = _c13*_c365
    _c377 = _c211*_c376
    _c378 = _c211*_c370
    _c381 = -_c241
    _c386 = _c303*_c330
    _c391 = -_c303
    _c392 = m_u**(-2.0)
    _c393 = _c209*_c392
    _c395 = -_c325
    _c396 = _c210*_c392
    _c398 = _c211*_c392
    _c400 = _c212*_c392
    _B = numpy.zeros((112,) + shape)
    _B[24] = _c357
    _B[33] = _c358
    _B[42] = _c359
    _B[51] = _c360
    numpy.multiply(_c229, _c357, out=_B[56:57])
    numpy.multiply(_c229, _c358, out=_B[57:58])
    numpy.multiply(_c229, _c359, out=_B[58:59])
    numpy.multiply(_c229, _c360, out=_B[59:60])
    _B[60] = _c213
    _B[61] = _c213
    _B[62] = _c213
    _B[63] = _c213
    numpy.add(_c367, -_c371, out=_B[64:65])
    numpy.add(_c373, _c374, out=_B[65:66])
    numpy.add(-_c377, -_c378, out=_B[66:67])
    numpy.add(-_c212*_c376, _c212*_c24*_c3*_c368*c_s*track, out=_B[67:68])
    numpy.add(_c244, _c381, out=_B[68:69])
    numpy.add(_c241, _c244, out=_B[69:70])
    numpy.add(-_c234, -_c241, out=_B[70:71])
    numpy.add(-_c234, -_c381, out=_B[71:72])
    numpy.multiply(_c209, _c386, out=_B[72:73])
    numpy.multiply(-_c210, _c386, out=_B[73:74])
    numpy.multiply(_c211, _c386, out=_B[74:75])
    numpy.multiply(-_c212, _c386, out=_B[75:76])
    _B[76] = _c303
    _B[77] = _c391
    _B[78] = _c303
    _B[79] = _c391
    numpy.add(_c205*_c325 + _c393*_c56, -_c393*c_s, out=_B[80:81])
    _B[84] = _c395
    numpy.add(_c206*_c325 + _c396*_c61, -_c396*c_s, out=_B[89:90])
    _B[93] = _c395
    numpy.add(_c207*_c325 + _c398*_c68, -_c398*c_s, out=_B[98:99])
    _B[102] = _c395
    numpy.add(_c208*_c325 + _c400*_c73, -_c400*c_s, out=_B[107:108])
    _B[111] = _c395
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
    _c31 = _c24*_c3
    _c32 = _c0*_c8
    _c36 = (1/2)*track
    _c37 = _c31*_c36
    _c44 = _c1*_c27
    _c45 = _c19*_c44
    _c46 = _c32*_c36
    _c50 = d_tf**(-1.0)
    _c51 = -_c50*z_fl__eq + 1
    _c58 = -_c50*z_fr__eq + 1
    _c63 = d_tr**(-1.0)
    _c64 = -_c63*z_rl__eq + 1
    _c70 = -_c63*z_rr__eq + 1
    _c75 = d_sr**(-1.0)
    _c76 = _c3*_c8
    _c77 = _c36*_c75
    _c78 = _c76*_c77
    _c79 = _c75*b
    _c80 = _c24*_c79 - _c75*z__eq + 1
    _c81 = _c75*z_rl__eq - _c78 + _c80
    _c82 = n_s - 1
    _c83 = numpy.where((_c81) > 0, numpy.abs(_c81) ** (_c82), 0.0)
    _c84 = _c83*k_sr
    _c85 = _c75*z_rr__eq + _c78 + _c80
    _c86 = numpy.where((_c85) > 0, numpy.abs(_c85) ** (_c82), 0.0)
    _c87 = _c86*k_sr
    _c88 = d_sf**(-1.0)
    _c89 = _c88*z__eq
    _c90 = _c88*a
    _c91 = _c24*_c90
    _c92 = _c36*_c88
    _c93 = _c76*_c92
    _c94 = _c88*z_fl__eq - _c89 - _c91 - _c93 + 1
    _c95 = numpy.where((_c94) > 0, numpy.abs(_c94) ** (_c82), 0.0)
    _c96 = _c95*k_sf
    _c97 = _c88*z_fr__eq - _c89 - _c91 + _c93 + 1
    _c98 = numpy.where((_c97) > 0, numpy.abs(_c97) ** (_c82), 0.0)
    _c99 = _c98*k_sf
    _c119 = _c17*_c18
    _c120 = _c119*_c96
    _c121 = _c119*_c99
    _c122 = _c18*_c22
    _c123 = _c122*_c84
    _c124 = _c122*_c87
    _c125 = (1/4)*_c96
    _c126 = _c26*_c27
    _c128 = numpy.where((_c94) > 0, numpy.abs(_c94) ** (n_s), 0.0)
    _c129 = n_s**(-1.0)
    _c130 = d_sf*k_sf
    _c131 = _c129*_c130
    _c132 = _c128*_c131
    _c134 = numpy.where((_c97) > 0, numpy.abs(_c97) ** (n_s), 0.0)
    _c135 = _c131*_c134
    _c136 = numpy.where((_c81) > 0, numpy.abs(_c81) ** (n_s), 0.0)
    _c137 = d_sr*k_sr
    _c138 = _c129*_c137
    _c139 = _c136*_c138
    _c142 = numpy.where((_c85) > 0, numpy.abs(_c85) ** (n_s), 0.0)
    _c143 = _c138*_c142
    _c145 = _c31*track
    _c151 = _c0*_c24
    _c154 = _c18*_c36
    _c155 = _c0*b
    _c157 = _c18*a
    _c158 = _c0*_c157
    _c159 = _c158*_c99
    _c161 = (1/4)*_c27
    _c165 = _c125*_c27
    _c173 = _c18*_c44
    _c174 = _c125*_c173
    _c175 = (1/4)*_c173
    _c176 = _c175*_c99
    _c177 = _c175*_c84
    _c178 = _c175*_c87
    _c182 = n_t - 1
    _c183 = k_t*numpy.where((_c51) > 0, numpy.abs(_c51) ** (_c182), 0.0)
    _c187 = k_t*numpy.where((_c58) > 0, numpy.abs(_c58) ** (_c182), 0.0)
    _c191 = k_t*numpy.where((_c64) > 0, numpy.abs(_c64) ** (_c182), 0.0)
    _c195 = k_t*numpy.where((_c70) > 0, numpy.abs(_c70) ** (_c182), 0.0)
    _c199 = -_c37
    _c204 = -_c46
    _c213 = m_s**(-1.0)
    _c214 = _c213*_c84
    _c215 = _c213*_c87
    _c216 = _c213*_c96
    _c217 = _c213*_c99
    _c218 = _c214 + _c215 + _c216 + _c217
    _c220 = _c216*_c9
    _c221 = _c217*_c9
    _c222 = _c215*_c37
    _c223 = _c217*_c37
    _c225 = -1/2*_c0*_c213*_c8*_c86*k_sr*track - 1/2*_c0*_c213*_c8*_c98*k_sf*track + _c214*_c46 + _c216*_c46
    _c227 = _c213*_c7
    _c229 = _c213*c_s
    _c230 = 2*_c229
    _c231 = _c230*_c9
    _c233 = _c6**(-1.0)
    _c234 = _c12*_c233
    _c235 = _c234*_c84
    _c236 = _c234*_c87
    _c237 = 2*_c2
    _c238 = 2*_c5
    _c239 = (_c237 + _c238)**(-1.0)
    _c240 = _c239*track
    _c241 = _c240*_c31
    _c242 = _c241*_c87
    _c243 = _c241*_c84
    _c244 = _c233*_c9
    _c245 = _c244*_c96
    _c246 = _c241*_c96
    _c248 = _c244*_c99
    _c249 = _c241*_c99
    _c252 = _c128*_c130
    _c253 = (_c2*n_s + _c5*n_s)**(-1.0)
    _c255 = _c130*_c134
    _c256 = _c123*_c233
    _c257 = _c124*_c233
    _c258 = _c120*_c233
    _c259 = _c121*_c233
    _c260 = _c136*_c137
    _c261 = (_c237*n_s + _c238*n_s)**(-1.0)
    _c262 = _c261*track
    _c264 = (4*_c2 + 4*_c5)**(-1.0)
    _c265 = _c126*_c264
    _c266 = _c265*_c84
    _c267 = _c265*_c87
    _c268 = _c265*_c96
    _c269 = _c265*_c99
    _c271 = _c137*_c142
    _c272 = _c151*_c262
    _c273 = _c255*_c262
    _c274 = _c260*_c272
    _c275 = _c155*_c84
    _c276 = _c18*_c240
    _c277 = _c275*_c276
    _c278 = _c252*_c272
    _c279 = _c159*_c240
    _c281 = _c240*_c96
    _c282 = _c264*_c27
    _c284 = _c282*_c96
    _c289 = _c21*_c233
    _c290 = _c23*_c233
    _c291 = _c233*_c29
    _c294 = _c10*_c233
    _c295 = _c241*c_s
    _c299 = _c13*_c233
    _c302 = I_roll**(-1.0)
    _c309 = _c302*_c36
    _c311 = _c154*_c302
    _c312 = _c36*_c96
    _c315 = _c177*_c302
    _c316 = _c178*_c302
    _c317 = _c174*_c302
    _c318 = _c176*_c302
    _c321 = _c302*_c45
    _c402 = _c233*x_d
    _c403 = _c402*b
    _c404 = _c18*_c403
    _c405 = _c404*_c87
    _c406 = _c26*y_d
    _c407 = _c240*_c406
    _c408 = _c407*_c87
    _c409 = _c1*y_d
    _c410 = _c311*_c409
    _c411 = _c410*_c87
    _c412 = _c8*x_d
    _c413 = _c242*_c412
    _c414 = _c31*y_d
    _c415 = _c236*_c414
    _c416 = _c157*_c402
    _c417 = _c416*_c96
    _c418 = -_c245*_c414 - _c246*_c412 + _c407*_c96 + _c410*_c96 + _c417
    _c419 = _c416*_c99
    _c420 = -_c248*_c414 + _c249*_c412 - _c407*_c99 - _c410*_c99 + _c419
    _c421 = _c404*_c84
    _c422 = _c235*_c414 - _c243*_c412 + _c407*_c84 + _c410*_c84 - _c421
    _c424 = _c8**3
    _c425 = _c302*_c424
    _c426 = _c36*_c409*_c425
    _c427 = _c426*b
    _c428 = _c309*_c409
    _c429 = _c24*_c8
    _c430 = _c428*_c429
    _c431 = _c260*x_d
    _c432 = _c24*_c253
    _c433 = _c12*_c432
    _c434 = _c271*x_d
    _c435 = _c402*_c424
    _c436 = _c22*_c435
    _c437 = _c432*_c9*x_d
    _c438 = _c17*_c435
    _c439 = _c252*y_d
    _c440 = _c25*_c3
    _c441 = _c253*_c440
    _c442 = _c441*a
    _c443 = _c260*y_d
    _c444 = _c441*b
    _c445 = _c271*y_d
    _c446 = _c18*_c3
    _c447 = _c262*_c446
    _c448 = _c446*x_d
    _c449 = _c406*track
    _c450 = _c4*_c429
    _c451 = _c262*_c450
    _c452 = _c24**3*_c3**3
    _c453 = _c452*y_d
    _c454 = _c282*_c453
    _c455 = _c273*y_d
    _c457 = _c0**3*_c425
    _c458 = _c457*y_d
    _c459 = _c161*_c458
    _c460 = a*x_d
    _c461 = b*x_d
    _c462 = _c0*_c440
    _c463 = _c32*y_d
    _c464 = _c0*_c3*_c311*y_d
    _c470 = _c402*a
    _c472 = 2*c_s
    _c473 = _c28*y_d
    _c476 = _c19*_c470 + _c229 - _c294*_c414
    _c477 = _c407*c_s
    _c478 = _c19*_c428
    _c479 = _c295*_c412
    _c480 = _c477 + _c478 - _c479
    _c483 = _c19*_c403
    _C = numpy.zeros((238,) + shape)
    _C[0] = 1
    _C[15] = 1
    _C[30] = 1
    _C[42] = 1
    numpy.add(_c199, _c9, out=_C[43:44])
    _C[44] = _c46
    _C[45] = -1
    _C[59] = 1
    numpy.negative(_c183, out=_C[73:74])
    _C[84] = 1
    numpy.add(_c37, _c9, out=_C[85:86])
    _C[86] = _c204
    _C[88] = -1
    _C[102] = 1
    numpy.negative(_c187, out=_C[116:117])
    _C[126] = 1
    numpy.add(-_c12, -_c37, out=_C[127:128])
    _C[128] = _c46
    _C[131] = -1
    _C[145] = 1
    numpy.negative(_c191, out=_C[159:160])
    _C[168] = 1
    numpy.add(-_c12, -_c199, out=_C[169:170])
    _C[170] = _c204
    _C[174] = -1
    _C[188] = 1
    numpy.negative(_c195, out=_C[202:203])
    numpy.negative(_c218, out=_C[210:211])
    numpy.add((1/2)*_c213*_c24*_c3*_c83*k_sr*track + _c213*_c8*_c83*b*k_sr + _c213*_c8*_c86*b*k_sr - _c220 - _c221 - _c222 - _c223, (1/2)*_c213*_c24*_c3*_c95*k_sf*track, out=_C[211:212])
    numpy.negative(_c225, out=_C[212:213])
    _C[213] = _c216
    _C[214] = _c217
    _C[215] = _c214
    _C[216] = _c215
    numpy.negative(_c227, out=_C[217:218])
    numpy.add(-_c231, 2*_c213*_c8*b*c_s, out=_C[218:219])
    _C[220] = _c229
    _C[221] = _c229
    _C[222] = _c229
    _C[223] = _c229
    numpy.add(-_c218 + _c405 + _c408 + _c411 - _c413 - _c415 - _c418 - _c420, -_c422, out=_C[224:225])
    numpy.add(_c12*_c214 + _c12*_c215 - _c132*_c430 + _c135*_c430 - _c139*_c430 + _c143*_c430 + _c145*_c405 + _c145*_c417 - _c145*_c419 - _c145*_c421 + _c214*_c37 + _c216*_c37 - _c220 - _c221 - _c222 - _c223 + _c235*_c449 - _c236*_c449 - _c245*_c449 + _c248*_c449 - _c252*_c262*_c448 - _c252*_c437 - _c255*_c437 + _c255*_c442*y_d + _c256*_c414 + _c257*_c414 + _c258*_c414 + _c259*_c414 + _c262*_c439*_c450 - _c266*_c412 - _c267*_c412 - _c268*_c412 - _c269*_c412 + _c273*_c448 + _c284*_c453 + _c315*_c414 + _c316*_c414 + _c317*_c414 + _c318*_c414 + _c426*_c99*a + _c427*_c84 - _c427*_c87 + _c431*_c433 - _c431*_c447 + _c433*_c434 + _c434*_c447 - _c436*_c84 - _c436*_c87 - _c438*_c96 - _c438*_c99 + _c439*_c442 - _c443*_c444 + _c443*_c451 - _c444*_c445 - _c445*_c451 - _c450*_c455 + _c454*_c84 + _c454*_c87 + _c454*_c99, -_c312*_c409*_c425*a, out=_C[225:226])
    numpy.add(_c0*_c128*_c25*_c261*_c3*d_sf*k_sf*track*y_d + (1/2)*_c0*_c129*_c134*_c18*_c3*_c302*d_sf*k_sf*track*y_d + _c0*_c134*_c24*_c261*_c8*d_sf*k_sf*track*x_d + _c0*_c136*_c25*_c261*_c3*d_sr*k_sr*track*y_d + _c0*_c142*_c24*_c261*_c8*d_sr*k_sr*track*x_d + _c0*_c18*_c239*_c24*_c3*_c86*b*k_sr*track*y_d + _c0*_c18*_c239*_c24*_c3*_c95*a*k_sf*track*y_d + _c0*_c18*_c24*_c264*_c27*_c3*_c83*k_sr*x_d + _c0*_c18*_c24*_c264*_c27*_c3*_c86*k_sr*x_d + _c0*_c18*_c24*_c264*_c27*_c3*_c95*k_sf*x_d + _c0*_c18*_c24*_c264*_c27*_c3*_c98*k_sf*x_d + _c0*_c239*_c424*_c83*b*k_sr*track*x_d + _c0*_c239*_c424*_c98*a*k_sf*track*x_d - _c0*_c240*_c424*_c461*_c87 - _c0*_c281*_c424*_c460 - _c132*_c464 - _c139*_c464 - _c165*_c458 - _c225 - _c262*_c445*_c462 - _c266*_c463 - _c267*_c463 - _c268*_c463 - _c269*_c463 - _c274*_c412 - _c277*_c414 - _c278*_c412 - _c279*_c414 - _c455*_c462 - _c459*_c84 - _c459*_c87 - _c459*_c99, (1/2)*_c0*_c129*_c142*_c18*_c3*_c302*d_sr*k_sr*track*y_d, out=_C[226:227])
    numpy.add(_c216, _c418, out=_C[227:228])
    numpy.add(_c217, _c420, out=_C[228:229])
    numpy.add(_c214, _c422, out=_C[229:230])
    numpy.add(_c215 - _c405 - _c408 + _c413 + _c415, -_c411, out=_C[230:231])
    numpy.add(-_c14*_c233*_c414 + 2*_c18*_c233*b*c_s*x_d - _c20*_c470 - _c227, 2*_c233*_c24*_c3*_c8*a*c_s*y_d, out=_C[231:232])
    numpy.add(_c12*_c230 - _c231 + _c289*_c414 + _c290*_c414 - _c291*_c412 + _c321*_c414 - _c436*_c472 - _c438*_c472, _c233*_c452*_c473, out=_C[232:233])
    numpy.add(-_c291*_c463 - _c457*_c473, _c0*_c18*_c233*_c24*_c27*_c3*c_s*x_d, out=_C[233:234])
    numpy.add(_c476, _c480, out=_C[234:235])
    numpy.add(_c476 - _c477 + _c479, -_c478, out=_C[235:236])
    numpy.add(_c229 + _c480 - _c483, _c299*_c414, out=_C[236:237])
    numpy.add(_c213*c_s - _c480 - _c483, _c233*_c24*_c3*_c8*b*c_s*y_d, out=_C[237:238])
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
    _c31 = _c24*_c3
    _c36 = (1/2)*track
    _c50 = d_tf**(-1.0)
    _c51 = -_c50*z_fl__eq + 1
    _c52 = k_t/n_t
    _c53 = _c52*d_tf
    _c54 = _c53*numpy.where((_c51) > 0, numpy.abs(_c51) ** (n_t), 0.0)
    _c55 = numpy.logical_and.reduce((numpy.greater(_c54, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c58 = -_c50*z_fr__eq + 1
    _c59 = _c53*numpy.where((_c58) > 0, numpy.abs(_c58) ** (n_t), 0.0)
    _c60 = numpy.logical_and.reduce((numpy.greater(_c59, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c63 = d_tr**(-1.0)
    _c64 = -_c63*z_rl__eq + 1
    _c65 = _c52*d_tr
    _c66 = _c65*numpy.where((_c64) > 0, numpy.abs(_c64) ** (n_t), 0.0)
    _c67 = numpy.logical_and.reduce((numpy.greater(_c66, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c70 = -_c63*z_rr__eq + 1
    _c71 = _c65*numpy.where((_c70) > 0, numpy.abs(_c70) ** (n_t), 0.0)
    _c72 = numpy.logical_and.reduce((numpy.greater(_c71, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c145 = _c31*track
    _c154 = _c18*_c36
    _c157 = _c18*a
    _c182 = n_t - 1
    _c209 = numpy.select([_c55,True], [c_t,0], default=numpy.nan)
    _c210 = numpy.select([_c60,True], [c_t,0], default=numpy.nan)
    _c211 = numpy.select([_c67,True], [c_t,0], default=numpy.nan)
    _c212 = numpy.select([_c72,True], [c_t,0], default=numpy.nan)
    _c213 = m_s**(-1.0)
    _c229 = _c213*c_s
    _c233 = _c6**(-1.0)
    _c234 = _c12*_c233
    _c237 = 2*_c2
    _c238 = 2*_c5
    _c239 = (_c237 + _c238)**(-1.0)
    _c240 = _c239*track
    _c241 = _c240*_c31
    _c244 = _c233*_c9
    _c302 = I_roll**(-1.0)
    _c311 = _c154*_c302
    _c325 = m_u**(-1.0)
    _c330 = _c325*c_s
    _c357 = _c209*_c325
    _c358 = _c210*_c325
    _c359 = _c211*_c325
    _c360 = _c212*_c325
    _c361 = _c229*_c357
    _c362 = _c229*_c358
    _c363 = _c229*_c359
    _c365 = (_c2*m_u + _c5*m_u)**(-1.0)
    _c366 = _c10*_c365
    _c367 = _c209*_c366
    _c368 = (_c237*m_u + _c238*m_u)**(-1.0)
    _c369 = _c368*c_s
    _c370 = _c145*_c369
    _c371 = _c209*_c370
    _c373 = _c210*_c366
    _c374 = _c210*_c370
    _c376 = _c13*_c365
    _c377 = _c211*_c376
    _c378 = _c211*_c370
    _c402 = _c233*x_d
    _c403 = _c402*b
    _c404 = _c18*_c403
    _c406 = _c26*y_d
    _c407 = _c240*_c406
    _c409 = _c1*y_d
    _c410 = _c311*_c409
    _c412 = _c8*x_d
    _c414 = _c31*y_d
    _c416 = _c157*_c402
    _c449 = _c406*track
    _c460 = a*x_d
    _c461 = b*x_d
    _c486 = _c330*_c410
    _c487 = _c19*_c365
    _c488 = _c460*_c487
    _c489 = _c369*_c449
    _c492 = _c461*_c487
    _c495 = _c213 - _c244*_c414 + _c416
    _c496 = _c241*_c412
    _c497 = _c407 + _c410 - _c496
    _D = numpy.zeros((136,) + shape)
    _D[32] = -1
    numpy.multiply(k_t, numpy.where((_c51) > 0, numpy.abs(_c51) ** (_c182), 0.0), out=_D[40:41])
    _D[57] = -1
    numpy.multiply(k_t, numpy.where((_c58) > 0, numpy.abs(_c58) ** (_c182), 0.0), out=_D[65:66])
    _D[82] = -1
    numpy.multiply(k_t, numpy.where((_c64) > 0, numpy.abs(_c64) ** (_c182), 0.0), out=_D[90:91])
    _D[107] = -1
    numpy.multiply(k_t, numpy.where((_c70) > 0, numpy.abs(_c70) ** (_c182), 0.0), out=_D[115:116])
    _D[120] = _c361
    _D[121] = _c362
    _D[122] = _c363
    numpy.multiply(_c229, _c360, out=_D[123:124])
    _D[124] = _c213
    _D[125] = _c213
    _D[126] = _c213
    _D[127] = _c213
    numpy.add(_c209*_c486 + _c209*_c488 + _c209*_c489 + _c361 - _c367*_c414, -_c371*_c412, out=_D[128:129])
    numpy.add(-_c210*_c486 + _c210*_c488 - _c210*_c489 + _c362 + _c374*_c412, -_c373*_c414, out=_D[129:130])
    numpy.add(_c211*_c486 + _c211*_c489 - _c211*_c492 + _c363 + _c377*_c414, -_c378*_c412, out=_D[130:131])
    numpy.add(_c212*_c213*_c325*c_s + _c212*_c24*_c3*_c365*_c8*b*c_s*y_d - _c212*_c486 - _c212*_c489 - _c212*_c492, _c212*_c24*_c3*_c368*_c8*c_s*track*x_d, out=_D[131:132])
    numpy.add(_c495, _c497, out=_D[132:133])
    numpy.add(-_c407 + _c495 + _c496, -_c410, out=_D[133:134])
    numpy.add(_c213 - _c404 + _c497, _c234*_c414, out=_D[134:135])
    numpy.add(_c213 - _c404 - _c497, _c233*_c24*_c3*_c8*b*y_d, out=_D[135:136])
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
    _c31 = _c24*_c3
    _c32 = _c0*_c8
    _c33 = _c31*_c32
    _c34 = _c28*_c33
    _c36 = (1/2)*track
    _c37 = _c31*_c36
    _c44 = _c1*_c27
    _c45 = _c19*_c44
    _c46 = _c32*_c36
    _c47 = _c46*c_s
    _c49 = -c_t
    _c50 = d_tf**(-1.0)
    _c51 = -_c50*z_fl__eq + 1
    _c52 = k_t/n_t
    _c53 = _c52*d_tf
    _c54 = _c53*numpy.where((_c51) > 0, numpy.abs(_c51) ** (n_t), 0.0)
    _c55 = numpy.logical_and.reduce((numpy.greater(_c54, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c56 = numpy.select([_c55,True], [_c49,0], default=numpy.nan)
    _c58 = -_c50*z_fr__eq + 1
    _c59 = _c53*numpy.where((_c58) > 0, numpy.abs(_c58) ** (n_t), 0.0)
    _c60 = numpy.logical_and.reduce((numpy.greater(_c59, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c61 = numpy.select([_c60,True], [_c49,0], default=numpy.nan)
    _c63 = d_tr**(-1.0)
    _c64 = -_c63*z_rl__eq + 1
    _c65 = _c52*d_tr
    _c66 = _c65*numpy.where((_c64) > 0, numpy.abs(_c64) ** (n_t), 0.0)
    _c67 = numpy.logical_and.reduce((numpy.greater(_c66, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c68 = numpy.select([_c67,True], [_c49,0], default=numpy.nan)
    _c70 = -_c63*z_rr__eq + 1
    _c71 = _c65*numpy.where((_c70) > 0, numpy.abs(_c70) ** (n_t), 0.0)
    _c72 = numpy.logical_and.reduce((numpy.greater(_c71, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c73 = numpy.select([_c72,True], [_c49,0], default=numpy.nan)
    _c75 = d_sr**(-1.0)
    _c76 = _c3*_c8
    _c77 = _c36*_c75
    _c78 = _c76*_c77
    _c79 = _c75*b
    _c80 = _c24*_c79 - _c75*z__eq + 1
    _c81 = _c75*z_rl__eq - _c78 + _c80
    _c82 = n_s - 1
    _c83 = numpy.where((_c81) > 0, numpy.abs(_c81) ** (_c82), 0.0)
    _c84 = _c83*k_sr
    _c85 = _c75*z_rr__eq + _c78 + _c80
    _c86 = numpy.where((_c85) > 0, numpy.abs(_c85) ** (_c82), 0.0)
    _c87 = _c86*k_sr
    _c88 = d_sf**(-1.0)
    _c89 = _c88*z__eq
    _c90 = _c88*a
    _c91 = _c24*_c90
    _c92 = _c36*_c88
    _c93 = _c76*_c92
    _c94 = _c88*z_fl__eq - _c89 - _c91 - _c93 + 1
    _c95 = numpy.where((_c94) > 0, numpy.abs(_c94) ** (_c82), 0.0)
    _c96 = _c95*k_sf
    _c97 = _c88*z_fr__eq - _c89 - _c91 + _c93 + 1
    _c98 = numpy.where((_c97) > 0, numpy.abs(_c97) ** (_c82), 0.0)
    _c99 = _c98*k_sf
    _c119 = _c17*_c18
    _c120 = _c119*_c96
    _c121 = _c119*_c99
    _c122 = _c18*_c22
    _c123 = _c122*_c84
    _c124 = _c122*_c87
    _c125 = (1/4)*_c96
    _c126 = _c26*_c27
    _c128 = numpy.where((_c94) > 0, numpy.abs(_c94) ** (n_s), 0.0)
    _c129 = n_s**(-1.0)
    _c130 = d_sf*k_sf
    _c131 = _c129*_c130
    _c132 = _c128*_c131
    _c133 = _c24*a
    _c134 = numpy.where((_c97) > 0, numpy.abs(_c97) ** (n_s), 0.0)
    _c135 = _c131*_c134
    _c136 = numpy.where((_c81) > 0, numpy.abs(_c81) ** (n_s), 0.0)
    _c137 = d_sr*k_sr
    _c138 = _c129*_c137
    _c139 = _c136*_c138
    _c142 = numpy.where((_c85) > 0, numpy.abs(_c85) ** (n_s), 0.0)
    _c143 = _c138*_c142
    _c145 = _c31*track
    _c151 = _c0*_c24
    _c154 = _c18*_c36
    _c155 = _c0*b
    _c157 = _c18*a
    _c158 = _c0*_c157
    _c159 = _c158*_c99
    _c160 = _c159*_c36
    _c161 = (1/4)*_c27
    _c162 = _c161*_c33
    _c163 = _c162*_c84
    _c164 = _c162*_c87
    _c165 = _c125*_c27
    _c166 = _c165*_c33
    _c167 = _c162*_c99
    _c173 = _c18*_c44
    _c174 = _c125*_c173
    _c175 = (1/4)*_c173
    _c176 = _c175*_c99
    _c177 = _c175*_c84
    _c178 = _c175*_c87
    _c182 = n_t - 1
    _c183 = k_t*numpy.where((_c51) > 0, numpy.abs(_c51) ** (_c182), 0.0)
    _c184 = -_c183
    _c185 = numpy.select([_c55,True], [_c184,0], default=numpy.nan)
    _c187 = k_t*numpy.where((_c58) > 0, numpy.abs(_c58) ** (_c182), 0.0)
    _c188 = -_c187
    _c189 = numpy.select([_c60,True], [_c188,0], default=numpy.nan)
    _c191 = k_t*numpy.where((_c64) > 0, numpy.abs(_c64) ** (_c182), 0.0)
    _c192 = -_c191
    _c193 = numpy.select([_c67,True], [_c192,0], default=numpy.nan)
    _c195 = k_t*numpy.where((_c70) > 0, numpy.abs(_c70) ** (_c182), 0.0)
    _c196 = -_c195
    _c197 = numpy.select([_c72,True], [_c196,0], default=numpy.nan)
    _c199 = -_c37
    _c204 = -_c46
    _c205 = numpy.select([_c55,True], [_c183,0], default=numpy.nan)
    _c206 = numpy.select([_c60,True], [_c187,0], default=numpy.nan)
    _c207 = numpy.select([_c67,True], [_c191,0], default=numpy.nan)
    _c208 = numpy.select([_c72,True], [_c195,0], default=numpy.nan)
    _c209 = numpy.select([_c55,True], [c_t,0], default=numpy.nan)
    _c210 = numpy.select([_c60,True], [c_t,0], default=numpy.nan)
    _c211 = numpy.select([_c67,True], [c_t,0], default=numpy.nan)
    _c212 = numpy.select([_c72,True], [c_t,0], default=numpy.nan)
    _c213 = m_s**(-1.0)
    _c214 = _c213*_c84
    _c215 = _c213*_c87
    _c216 = _c213*_c96
    _c217 = _c213*_c99
    _c218 = _c214 + _c215 + _c216 + _c217
    _c219 = -_c218
    _c220 = _c216*_c9
    _c221 = _c217*_c9
    _c222 = _c215*_c37
    _c223 = _c217*_c37
    _c224 = (1/2)*_c213*_c24*_c3*_c83*k_sr*track + (1/2)*_c213*_c24*_c3*_c95*k_sf*track + _c213*_c8*_c83*b*k_sr + _c213*_c8*_c86*b*k_sr - _c220 - _c221 - _c222 - _c223
    _c225 = -1/2*_c0*_c213*_c8*_c86*k_sr*track - 1/2*_c0*_c213*_c8*_c98*k_sf*track + _c214*_c46 + _c216*_c46
    _c226 = -_c225
    _c227 = _c213*_c7
    _c228 = -_c227
    _c229 = _c213*c_s
    _c230 = 2*_c229
    _c231 = _c230*_c9
    _c232 = 2*_c213*_c8*b*c_s - _c231
    _c233 = _c6**(-1.0)
    _c234 = _c12*_c233
    _c235 = _c234*_c84
    _c236 = _c234*_c87
    _c237 = 2*_c2
    _c238 = 2*_c5
    _c239 = (_c237 + _c238)**(-1.0)
    _c240 = _c239*track
    _c241 = _c240*_c31
    _c242 = _c241*_c87
    _c243 = _c241*_c84
    _c244 = _c233*_c9
    _c245 = _c244*_c96
    _c246 = _c241*_c96
    _c247 = _c245 - _c246
    _c248 = _c244*_c99
    _c249 = _c241*_c99
    _c250 = _c248 + _c249
    _c252 = _c128*_c130
    _c253 = (_c2*n_s + _c5*n_s)**(-1.0)
    _c254 = _c133*_c253
    _c255 = _c130*_c134
    _c256 = _c123*_c233
    _c257 = _c124*_c233
    _c258 = _c120*_c233
    _c259 = _c121*_c233
    _c260 = _c136*_c137
    _c261 = (_c237*n_s + _c238*n_s)**(-1.0)
    _c262 = _c261*track
    _c263 = _c262*_c76
    _c264 = (4*_c2 + 4*_c5)**(-1.0)
    _c265 = _c126*_c264
    _c266 = _c265*_c84
    _c267 = _c265*_c87
    _c268 = _c265*_c96
    _c269 = _c265*_c99
    _c271 = _c137*_c142
    _c272 = _c151*_c262
    _c273 = _c255*_c262
    _c274 = _c260*_c272
    _c275 = _c155*_c84
    _c276 = _c18*_c240
    _c277 = _c275*_c276
    _c278 = _c252*_c272
    _c279 = _c159*_c240
    _c280 = _c155*_c87
    _c281 = _c240*_c96
    _c282 = _c264*_c27
    _c283 = _c282*_c33
    _c284 = _c282*_c96
    _c289 = _c21*_c233
    _c290 = _c23*_c233
    _c291 = _c233*_c29
    _c294 = _c10*_c233
    _c295 = _c241*c_s
    _c296 = -_c295
    _c299 = _c13*_c233
    _c302 = I_roll**(-1.0)
    _c303 = _c302*_c46
    _c304 = _c303*_c84
    _c305 = -_c303*_c87
    _c306 = _c303*_c96
    _c307 = -_c303*_c99
    _c309 = _c302*_c36
    _c310 = _c151*_c309
    _c311 = _c154*_c302
    _c312 = _c36*_c96
    _c314 = _c309*_c76
    _c315 = _c177*_c302
    _c316 = _c178*_c302
    _c317 = _c174*_c302
    _c318 = _c176*_c302
    _c321 = _c302*_c45
    _c323 = _c302*_c47
    _c324 = -_c323
    _c325 = m_u**(-1.0)
    _c326 = _c325*_c96
    _c330 = _c325*c_s
    _c331 = _c330*_c9
    _c332 = _c330*_c37
    _c333 = -_c332
    _c335 = _c330*_c46
    _c337 = _c325*_c99
    _c342 = -_c335
    _c344 = _c325*_c84
    _c348 = _c12*_c330
    _c351 = _c325*_c87
    _c357 = _c209*_c325
    _c358 = _c210*_c325
    _c359 = _c211*_c325
    _c360 = _c212*_c325
    _c361 = _c229*_c357
    _c362 = _c229*_c358
    _c363 = _c229*_c359
    _c364 = _c229*_c360
    _c365 = (_c2*m_u + _c5*m_u)**(-1.0)
    _c366 = _c10*_c365
    _c367 = _c209*_c366
    _c368 = (_c237*m_u + _c238*m_u)**(-1.0)
    _c369 = _c368*c_s
    _c370 = _c145*_c369
    _c371 = _c209*_c370
    _c373 = _c210*_c366
    _c374 = _c210*_c370
    _c376 = _c13*_c365
    _c377 = _c211*_c376
    _c378 = _c211*_c370
    _c381 = -_c241
    _c386 = _c303*_c330
    _c391 = -_c303
    _c392 = m_u**(-2.0)
    _c393 = _c209*_c392
    _c395 = -_c325
    _c396 = _c210*_c392
    _c398 = _c211*_c392
    _c400 = _c212*_c392
    _c402 = _c233*x_d
    _c403 = _c402*b
    _c404 = _c18*_c403
    _c405 = _c404*_c87
    _c406 = _c26*y_d
    _c407 = _c240*_c406
    _c408 = _c407*_c87
    _c409 = _c1*y_d
    _c410 = _c311*_c409
    _c411 = _c410*_c87
    _c412 = _c8*x_d
    _c413 = _c242*_c412
    _c414 = _c31*y_d
    _c415 = _c236*_c414
    _c416 = _c157*_c402
    _c417 = _c416*_c96
    _c418 = -_c245*_c414 - _c246*_c412 + _c407*_c96 + _c410*_c96 + _c417
    _c419 = _c416*_c99
    _c420 = -_c248*_c414 + _c249*_c412 - _c407*_c99 - _c410*_c99 + _c419
    _c421 = _c404*_c84
    _c422 = _c235*_c414 - _c243*_c412 + _c407*_c84 + _c410*_c84 - _c421
    _c424 = _c8**3
    _c425 = _c302*_c424
    _c426 = _c36*_c409*_c425
    _c427 = _c426*b
    _c428 = _c309*_c409
    _c429 = _c24*_c8
    _c430 = _c428*_c429
    _c431 = _c260*x_d
    _c432 = _c24*_c253
    _c433 = _c12*_c432
    _c434 = _c271*x_d
    _c435 = _c402*_c424
    _c436 = _c22*_c435
    _c437 = _c432*_c9*x_d
    _c438 = _c17*_c435
    _c439 = _c252*y_d
    _c440 = _c25*_c3
    _c441 = _c253*_c440
    _c442 = _c441*a
    _c443 = _c260*y_d
    _c444 = _c441*b
    _c445 = _c271*y_d
    _c446 = _c18*_c3
    _c447 = _c262*_c446
    _c448 = _c446*x_d
    _c449 = _c406*track
    _c450 = _c4*_c429
    _c451 = _c262*_c450
    _c452 = _c24**3*_c3**3
    _c453 = _c452*y_d
    _c454 = _c282*_c453
    _c455 = _c273*y_d
    _c457 = _c0**3*_c425
    _c458 = _c457*y_d
    _c459 = _c161*_c458
    _c460 = a*x_d
    _c461 = b*x_d
    _c462 = _c0*_c440
    _c463 = _c32*y_d
    _c464 = _c0*_c3*_c311*y_d
    _c470 = _c402*a
    _c472 = 2*c_s
    _c473 = _c28*y_d
    _c476 = _c19*_c470 + _c229 - _c294*_c414
    _c477 = _c407*c_s
    _c478 = _c19*_c428
    _c479 = _c295*_c412
    _c480 = _c477 + _c478 - _c479
    _c483 = _c19*_c403
    _c486 = _c330*_c410
    _c487 = _c19*_c365
    _c488 = _c460*_c487
    _c489 = _c369*_c449
    _c492 = _c461*_c487
    _c495 = _c213 - _c244*_c414 + _c416
    _c496 = _c241*_c412
    _c497 = _c407 + _c410 - _c496
    _A = numpy.zeros((196,) + shape)
    _A[7] = 1
    _A[22] = 1
    _A[37] = 1
    _A[52] = 1
    _A[67] = 1
    _A[82] = 1
    _A[97] = 1
    _A[98] = _c219
    _A[99] = _c224
    _A[100] = _c226
    _A[101] = _c216
    _A[102] = _c217
    _A[103] = _c214
    _A[104] = _c215
    _A[105] = _c228
    _A[106] = _c232
    _A[108] = _c229
    _A[109] = _c229
    _A[110] = _c229
    _A[111] = _c229
    numpy.add(_c235 + _c236 - _c242 + _c243 - _c247, -_c250, out=_A[112:113])
    numpy.add(_c134*_c261*_c3*_c8*d_sf*k_sf*track + _c136*_c24*_c253*b*d_sr*k_sr + _c142*_c24*_c253*b*d_sr*k_sr + _c142*_c261*_c3*_c8*d_sr*k_sr*track - _c145*_c235 - _c145*_c248 + _c233*_c24*_c3*_c8*_c86*b*k_sr*track - _c252*_c254 - _c252*_c263 - _c254*_c255 - _c256 - _c257 - _c258 - _c259 - _c260*_c263 - _c266 - _c267 - _c268 - _c269, _c233*_c24*_c3*_c8*_c95*a*k_sf*track, out=_A[113:114])
    numpy.add(_c151*_c273 - _c158*_c281 + _c271*_c272 - _c274 + _c277 - _c278 + _c279 + _c283*_c84 + _c283*_c87 + _c283*_c99 + _c284*_c33, -_c276*_c280, out=_A[114:115])
    _A[115] = _c247
    _A[116] = _c250
    numpy.add(-_c235, -_c243, out=_A[117:118])
    numpy.add(_c242, -_c236, out=_A[118:119])
    numpy.add(-_c11*_c233, 2*_c233*_c8*b*c_s, out=_A[119:120])
    numpy.add(-_c289 - _c290, -_c291, out=_A[120:121])
    numpy.multiply(_c233, _c34, out=_A[121:122])
    numpy.add(_c294, _c296, out=_A[122:123])
    numpy.add(_c294, _c295, out=_A[123:124])
    numpy.add(-_c295, -_c299, out=_A[124:125])
    numpy.add(-_c296, -_c299, out=_A[125:126])
    numpy.add(-_c304 - _c305 - _c306, -_c307, out=_A[126:127])
    numpy.add(-_c132*_c310 + _c135*_c310 - _c139*_c310 + _c143*_c310 + _c160*_c302 + _c163*_c302 + _c164*_c302 + _c166*_c302 + _c167*_c302 + _c275*_c311 - _c280*_c311, -_c158*_c302*_c312, out=_A[127:128])
    numpy.add((1/2)*_c129*_c134*_c3*_c302*_c8*d_sf*k_sf*track - _c132*_c314 - _c139*_c314 - _c315 - _c316 - _c317 - _c318, (1/2)*_c129*_c142*_c3*_c302*_c8*d_sr*k_sr*track, out=_A[128:129])
    _A[129] = _c306
    _A[130] = _c307
    _A[131] = _c304
    _A[132] = _c305
    numpy.multiply(_c302, _c34, out=_A[134:135])
    numpy.negative(_c321, out=_A[135:136])
    _A[136] = _c323
    _A[137] = _c324
    _A[138] = _c323
    _A[139] = _c324
    _A[140] = _c326
    numpy.add(_c326*_c9, -_c326*_c37, out=_A[141:142])
    numpy.multiply(_c326, _c46, out=_A[142:143])
    numpy.add(-_c326, _c185*_c325, out=_A[143:144])
    _A[147] = _c330
    numpy.add(_c331, _c333, out=_A[148:149])
    _A[149] = _c335
    numpy.add(-_c330, _c325*_c56, out=_A[150:151])
    _A[154] = _c337
    numpy.add(_c337*_c37, _c337*_c9, out=_A[155:156])
    numpy.multiply(-_c337, _c46, out=_A[156:157])
    numpy.add(-_c337, _c189*_c325, out=_A[158:159])
    _A[161] = _c330
    numpy.add(_c331, _c332, out=_A[162:163])
    _A[163] = _c342
    numpy.add(-_c330, _c325*_c61, out=_A[165:166])
    _A[168] = _c344
    numpy.add(-_c12*_c344, -_c344*_c37, out=_A[169:170])
    numpy.multiply(_c344, _c46, out=_A[170:171])
    numpy.add(-_c344, _c193*_c325, out=_A[173:174])
    _A[175] = _c330
    numpy.add(-_c332, -_c348, out=_A[176:177])
    _A[177] = _c335
    numpy.add(-_c330, _c325*_c68, out=_A[180:181])
    _A[182] = _c351
    numpy.add(-_c12*_c351, (1/2)*_c24*_c3*_c325*_c86*k_sr*track, out=_A[183:184])
    numpy.multiply(-_c351, _c46, out=_A[184:185])
    numpy.add(-_c351, _c197*_c325, out=_A[188:189])
    _A[189] = _c330
    numpy.add(-_c333, -_c348, out=_A[190:191])
    _A[191] = _c342
    numpy.add(-_c330, _c325*_c73, out=_A[195:196])
    _A = numpy.moveaxis(_A.reshape((14, 14) + shape), (0, 1), (-2, -1))
    _B = numpy.zeros((112,) + shape)
    _B[24] = _c357
    _B[33] = _c358
    _B[42] = _c359
    _B[51] = _c360
    _B[56] = _c361
    _B[57] = _c362
    _B[58] = _c363
    _B[59] = _c364
    _B[60] = _c213
    _B[61] = _c213
    _B[62] = _c213
    _B[63] = _c213
    numpy.add(_c367, -_c371, out=_B[64:65])
    numpy.add(_c373, _c374, out=_B[65:66])
    numpy.add(-_c377, -_c378, out=_B[66:67])
    numpy.add(-_c212*_c376, _c212*_c24*_c3*_c368*c_s*track, out=_B[67:68])
    numpy.add(_c244, _c381, out=_B[68:69])
    numpy.add(_c241, _c244, out=_B[69:70])
    numpy.add(-_c234, -_c241, out=_B[70:71])
    numpy.add(-_c234, -_c381, out=_B[71:72])
    numpy.multiply(_c209, _c386, out=_B[72:73])
    numpy.multiply(-_c210, _c386, out=_B[73:74])
    numpy.multiply(_c211, _c386, out=_B[74:75])
    numpy.multiply(-_c212, _c386, out=_B[75:76])
    _B[76] = _c303
    _B[77] = _c391
    _B[78] = _c303
    _B[79] = _c391
    numpy.add(_c205*_c325 + _c393*_c56, -_c393*c_s, out=_B[80:81])
    _B[84] = _c395
    numpy.add(_c206*_c325 + _c396*_c61, -_c396*c_s, out=_B[89:90])
    _B[93] = _c395
    numpy.add(_c207*_c325 + _c398*_c68, -_c398*c_s, out=_B[98:99])
    _B[102] = _c395
    numpy.add(_c208*_c325 + _c400*_c73, -_c400*c_s, out=_B[107:108])
    _B[111] = _c395
    _B = numpy.moveaxis(_B.reshape((14, 8) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((238,) + shape)
    _C[0] = 1
    _C[15] = 1
    _C[30] = 1
    _C[42] = 1
    numpy.add(_c199, _c9, out=_C[43:44])
    _C[44] = _c46
    _C[45] = -1
    _C[59] = 1
    _C[73] = _c184
    _C[84] = 1
    numpy.add(_c37, _c9, out=_C[85:86])
    _C[86] = _c204
    _C[88] = -1
    _C[102] = 1
    _C[116] = _c188
    _C[126] = 1
    numpy.add(-_c12, -_c37, out=_C[127:128])
    _C[128] = _c46
    _C[131] = -1
    _C[145] = 1
    _C[159] = _c192
    _C[168] = 1
    numpy.add(-_c12, -_c199, out=_C[169:170])
    _C[170] = _c204
    _C[174] = -1
    _C[188] = 1
    _C[202] = _c196
    _C[210] = _c219
    _C[211] = _c224
    _C[212] = _c226
    _C[213] = _c216
    _C[214] = _c217
    _C[215] = _c214
    _C[216] = _c215
    _C[217] = _c228
    _C[218] = _c232
    _C[220] = _c229
    _C[221] = _c229
    _C[222] = _c229
    _C[223] = _c229
    numpy.add(-_c218 + _c405 + _c408 + _c411 - _c413 - _c415 - _c418 - _c420, -_c422, out=_C[224:225])
    numpy.add(_c12*_c214 + _c12*_c215 - _c132*_c430 + _c135*_c430 - _c139*_c430 + _c143*_c430 + _c145*_c405 + _c145*_c417 - _c145*_c419 - _c145*_c421 + _c214*_c37 + _c216*_c37 - _c220 - _c221 - _c222 - _c223 + _c235*_c449 - _c236*_c449 - _c245*_c449 + _c248*_c449 - _c252*_c262*_c448 - _c252*_c437 - _c255*_c437 + _c255*_c442*y_d + _c256*_c414 + _c257*_c414 + _c258*_c414 + _c259*_c414 + _c262*_c439*_c450 - _c266*_c412 - _c267*_c412 - _c268*_c412 - _c269*_c412 + _c273*_c448 + _c284*_c453 + _c315*_c414 + _c316*_c414 + _c317*_c414 + _c318*_c414 + _c426*_c99*a + _c427*_c84 - _c427*_c87 + _c431*_c433 - _c431*_c447 + _c433*_c434 + _c434*_c447 - _c436*_c84 - _c436*_c87 - _c438*_c96 - _c438*_c99 + _c439*_c442 - _c443*_c444 + _c443*_c451 - _c444*_c445 - _c445*_c451 - _c450*_c455 + _c454*_c84 + _c454*_c87 + _c454*_c99, -_c312*_c409*_c425*a, out=_C[225:226])
    numpy.add(_c0*_c128*_c25*_c261*_c3*d_sf*k_sf*track*y_d + (1/2)*_c0*_c129*_c134*_c18*_c3*_c302*d_sf*k_sf*track*y_d + _c0*_c134*_c24*_c261*_c8*d_sf*k_sf*track*x_d + _c0*_c136*_c25*_c261*_c3*d_sr*k_sr*track*y_d + _c0*_c142*_c24*_c261*_c8*d_sr*k_sr*track*x_d + _c0*_c18*_c239*_c24*_c3*_c86*b*k_sr*track*y_d + _c0*_c18*_c239*_c24*_c3*_c95*a*k_sf*track*y_d + _c0*_c18*_c24*_c264*_c27*_c3*_c83*k_sr*x_d + _c0*_c18*_c24*_c264*_c27*_c3*_c86*k_sr*x_d + _c0*_c18*_c24*_c264*_c27*_c3*_c95*k_sf*x_d + _c0*_c18*_c24*_c264*_c27*_c3*_c98*k_sf*x_d + _c0*_c239*_c424*_c83*b*k_sr*track*x_d + _c0*_c239*_c424*_c98*a*k_sf*track*x_d - _c0*_c240*_c424*_c461*_c87 - _c0*_c281*_c424*_c460 - _c132*_c464 - _c139*_c464 - _c165*_c458 - _c225 - _c262*_c445*_c462 - _c266*_c463 - _c267*_c463 - _c268*_c463 - _c269*_c463 - _c274*_c412 - _c277*_c414 - _c278*_c412 - _c279*_c414 - _c455*_c462 - _c459*_c84 - _c459*_c87 - _c459*_c99, (1/2)*_c0*_c129*_c142*_c18*_c3*_c302*d_sr*k_sr*track*y_d, out=_C[226:227])
    numpy.add(_c216, _c418, out=_C[227:228])
    numpy.add(_c217, _c420, out=_C[228:229])
    numpy.add(_c214, _c422, out=_C[229:230])
    numpy.add(_c215 - _c405 - _c408 + _c413 + _c415, -_c411, out=_C[230:231])
    numpy.add(-_c14*_c233*_c414 + 2*_c18*_c233*b*c_s*x_d - _c20*_c470 - _c227, 2*_c233*_c24*_c3*_c8*a*c_s*y_d, out=_C[231:232])
    numpy.add(_c12*_c230 - _c231 + _c289*_c414 + _c290*_c414 - _c291*_c412 + _c321*_c414 - _c436*_c472 - _c438*_c472, _c233*_c452*_c473, out=_C[232:233])
    numpy.add(-_c291*_c463 - _c457*_c473, _c0*_c18*_c233*_c24*_c27*_c3*c_s*x_d, out=_C[233:234])
    numpy.add(_c476, _c480, out=_C[234:235])
    numpy.add(_c476 - _c477 + _c479, -_c478, out=_C[235:236])
    numpy.add(_c229 + _c480 - _c483, _c299*_c414, out=_C[236:237])
    numpy.add(_c213*c_s - _c480 - _c483, _c233*_c24*_c3*_c8*b*c_s*y_d, out=_C[237:238])
    _C = numpy.moveaxis(_C.reshape((17, 14) + shape), (0, 1), (-2, -1))
    _D = numpy.zeros((136,) + shape)
    _D[32] = -1
    _D[40] = _c183
    _D[57] = -1
    _D[65] = _c187
    _D[82] = -1
    _D[90] = _c191
    _D[107] = -1
    _D[115] = _c195
    _D[120] = _c361
    _D[121] = _c362
    _D[122] = _c363
    _D[123] = _c364
    _D[124] = _c213
    _D[125] = _c213
    _D[126] = _c213
    _D[127] = _c213
    numpy.add(_c209*_c486 + _c209*_c488 + _c209*_c489 + _c361 - _c367*_c414, -_c371*_c412, out=_D[128:129])
    numpy.add(-_c210*_c486 + _c210*_c488 - _c210*_c489 + _c362 + _c374*_c412, -_c373*_c414, out=_D[129:130])
    numpy.add(_c211*_c486 + _c211*_c489 - _c211*_c492 + _c363 + _c377*_c414, -_c378*_c412, out=_D[130:131])
    numpy.add(_c212*_c213*_c325*c_s + _c212*_c24*_c3*_c365*_c8*b*c_s*y_d - _c212*_c486 - _c212*_c489 - _c212*_c492, _c212*_c24*_c3*_c368*_c8*c_s*track*x_d, out=_D[131:132])
    numpy.add(_c495, _c497, out=_D[132:133])
    numpy.add(-_c407 + _c495 + _c496, -_c410, out=_D[133:134])
    numpy.add(_c213 - _c404 + _c497, _c234*_c414, out=_D[134:135])
    numpy.add(_c213 - _c404 - _c497, _c233*_c24*_c3*_c8*b*y_d, out=_D[135:136])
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
    _c36 = (1/2)*track
    _c50 = d_tf**(-1.0)
    _c52 = k_t/n_t
    _c53 = _c52*d_tf
    _c63 = d_tr**(-1.0)
    _c65 = _c52*d_tr
    _c75 = d_sr**(-1.0)
    _c88 = d_sf**(-1.0)
    _c129 = n_s**(-1.0)
    _c130 = d_sf*k_sf
    _c131 = _c129*_c130
    _c137 = d_sr*k_sr
    _c138 = _c129*_c137
    _c213 = m_s**(-1.0)
    _c302 = I_roll**(-1.0)
    _c325 = m_u**(-1.0)
    _c502 = -g*m_s
    _c503 = numpy.cos(theta)
    _c504 = _c503*theta__dot
    _c505 = _c504*a
    _c506 = _c505*c_s + c_s*z__dot
    _c507 = numpy.cos(phi)
    _c508 = _c36*_c507
    _c509 = _c503*_c508
    _c510 = _c509*phi__dot
    _c511 = _c510*c_s
    _c512 = numpy.sin(theta)
    _c513 = numpy.sin(phi)
    _c514 = _c512*_c513
    _c515 = _c36*_c514
    _c516 = _c515*theta__dot
    _c517 = _c516*c_s
    _c518 = _c511 - _c517
    _c519 = _c505 + z__dot
    _c520 = _c510 - _c516
    _c521 = numpy.less_equal(_c519 + _c520 - z_fl__dot, 0)
    _c522 = _c505*c_s_rebound + c_s_rebound*z__dot
    _c523 = _c510*c_s_rebound
    _c524 = _c516*c_s_rebound
    _c525 = _c523 - _c524
    _c526 = numpy.select([_c521,True], [_c506 + _c518 - c_s*z_fl__dot,_c522 + _c525 - c_s_rebound*z_fl__dot], default=numpy.nan)
    _c527 = _c88*z
    _c528 = _c512*a
    _c529 = _c528*_c88
    _c530 = _c503*_c513
    _c531 = _c36*_c530
    _c532 = _c531*_c88
    _c533 = -_c527 - _c529 - _c532 + _c88*z_fl + 1
    _c534 = numpy.where((_c533) > 0, numpy.abs(_c533) ** (n_s), 0.0)
    _c535 = _c131*_c534
    _c536 = -_c526 + _c535 + u_fl
    _c537 = -_c511 + _c517
    _c538 = -_c510 + _c516
    _c539 = numpy.less_equal(_c519 + _c538 - z_fr__dot, 0)
    _c540 = -_c523 + _c524
    _c541 = numpy.select([_c539,True], [_c506 + _c537 - c_s*z_fr__dot,_c522 + _c540 - c_s_rebound*z_fr__dot], default=numpy.nan)
    _c542 = -_c527 - _c529 + _c532 + _c88*z_fr + 1
    _c543 = numpy.where((_c542) > 0, numpy.abs(_c542) ** (n_s), 0.0)
    _c544 = _c131*_c543
    _c545 = -_c541 + _c544 + u_fr
    _c546 = _c504*b
    _c547 = _c546*c_s - c_s*z__dot
    _c548 = _c546 - z__dot
    _c549 = numpy.greater_equal(_c538 + _c548 + z_rl__dot, 0)
    _c550 = _c546*c_s_rebound - c_s_rebound*z__dot
    _c551 = numpy.select([_c549,True], [-_c537 - _c547 - c_s*z_rl__dot,-_c540 - _c550 - c_s_rebound*z_rl__dot], default=numpy.nan)
    _c552 = _c531*_c75
    _c553 = _c512*b
    _c554 = _c553*_c75 - _c75*z + 1
    _c555 = -_c552 + _c554 + _c75*z_rl
    _c556 = numpy.where((_c555) > 0, numpy.abs(_c555) ** (n_s), 0.0)
    _c557 = _c138*_c556
    _c558 = -_c551 + _c557 + u_rl
    _c559 = numpy.greater_equal(_c520 + _c548 + z_rr__dot, 0)
    _c560 = numpy.select([_c559,True], [-_c518 - _c547 - c_s*z_rr__dot,-_c525 - _c550 - c_s_rebound*z_rr__dot], default=numpy.nan)
    _c561 = _c552 + _c554 + _c75*z_rr
    _c562 = numpy.where((_c561) > 0, numpy.abs(_c561) ** (n_s), 0.0)
    _c563 = _c138*_c562
    _c564 = -_c560 + _c563 + u_rr
    _c565 = _c502 + _c536 + _c545 + _c558 + _c564
    _c567 = _c507**2
    _c568 = I_pitch*_c567
    _c569 = _c513**2
    _c570 = I_yaw*_c569
    _c571 = _c568 + _c570
    _c572 = _c571**(-1.0)
    _c573 = _c503*a
    _c574 = _c503*b
    _c575 = _c507*_c513
    _c576 = 2*_c575
    _c577 = I_pitch*_c576
    _c578 = phi__dot*theta__dot
    _c579 = I_yaw*_c576
    _c580 = _c515*_c526 - _c515*_c535 - _c515*_c541 + _c515*_c544 + _c515*_c551 - _c515*_c557 - _c515*_c560 + _c515*_c563 - _c515*u_fl + _c515*u_fr - _c515*u_rl + _c515*u_rr - _c526*_c573 + _c535*_c573 - _c541*_c573 + _c544*_c573 + _c551*_c574 - _c557*_c574 + _c560*_c574 - _c563*_c574 + _c573*u_fl + _c573*u_fr - _c574*u_rl - _c574*u_rr + _c577*_c578 - _c578*_c579
    _c582 = theta__dot**2
    _c583 = -I_pitch*_c575*_c582 + I_yaw*_c507*_c513*_c582 + (1/2)*_c129*_c503*_c507*_c534*d_sf*k_sf*track + (1/2)*_c129*_c503*_c507*_c556*d_sr*k_sr*track + (1/2)*_c503*_c507*_c541*track + (1/2)*_c503*_c507*_c560*track + (1/2)*_c503*_c507*track*u_fl + (1/2)*_c503*_c507*track*u_rl - _c509*_c526 - _c509*_c544 - _c509*_c551 - _c509*_c563 - _c509*u_fr - _c509*u_rr
    _c584 = g*m_u
    _c585 = _c50*r_fl - _c50*z_fl + 1
    _c586 = _c53*numpy.where((_c585) > 0, numpy.abs(_c585) ** (n_t), 0.0) + c_t*r_fl__dot - c_t*z_fl__dot
    _c587 = -z_fl
    _c588 = _c587 + r_fl
    _c589 = _c588 + d_tf
    _c590 = numpy.logical_and.reduce((numpy.greater(_c586, 0),numpy.greater(_c589, 0)))
    _c591 = _c50*r_fr - _c50*z_fr + 1
    _c592 = _c53*numpy.where((_c591) > 0, numpy.abs(_c591) ** (n_t), 0.0) + c_t*r_fr__dot - c_t*z_fr__dot
    _c593 = -z_fr
    _c594 = _c593 + r_fr
    _c595 = _c594 + d_tf
    _c596 = numpy.logical_and.reduce((numpy.greater(_c592, 0),numpy.greater(_c595, 0)))
    _c597 = _c63*r_rl - _c63*z_rl + 1
    _c598 = _c65*numpy.where((_c597) > 0, numpy.abs(_c597) ** (n_t), 0.0) + c_t*r_rl__dot - c_t*z_rl__dot
    _c599 = r_rl - z_rl
    _c600 = _c599 + d_tr
    _c601 = numpy.logical_and.reduce((numpy.greater(_c598, 0),numpy.greater(_c600, 0)))
    _c602 = _c63*r_rr - _c63*z_rr + 1
    _c603 = _c65*numpy.where((_c602) > 0, numpy.abs(_c602) ** (n_t), 0.0) + c_t*r_rr__dot - c_t*z_rr__dot
    _c604 = r_rr - z_rr
    _c605 = _c604 + d_tr
    _c606 = numpy.logical_and.reduce((numpy.greater(_c603, 0),numpy.greater(_c605, 0)))
    _xdot = numpy.zeros((14,) + shape)
    _xdot[0] = z__dot
    _xdot[1] = theta__dot
    _xdot[2] = phi__dot
    _xdot[3] = z_fl__dot
    _xdot[4] = z_fr__dot
    _xdot[5] = z_rl__dot
    _xdot[6] = z_rr__dot
    numpy.multiply(_c213, _c565, out=_xdot[7:8])
    numpy.multiply(_c572, _c580, out=_xdot[8:9])
    numpy.multiply(_c302, _c583, out=_xdot[9:10])
    numpy.multiply(_c325, -_c536 - _c584 + numpy.select([_c590,True], [_c586,0], default=numpy.nan), out=_xdot[10:11])
    numpy.multiply(_c325, -_c545 - _c584 + numpy.select([_c596,True], [_c592,0], default=numpy.nan), out=_xdot[11:12])
    numpy.multiply(_c325, -_c558 - _c584 + numpy.select([_c601,True], [_c598,0], default=numpy.nan), out=_xdot[12:13])
    numpy.multiply(_c325, -_c564 - _c584 + numpy.select([_c606,True], [_c603,0], default=numpy.nan), out=_xdot[13:14])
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
    _c36 = (1/2)*track
    _c49 = -c_t
    _c50 = d_tf**(-1.0)
    _c52 = k_t/n_t
    _c53 = _c52*d_tf
    _c63 = d_tr**(-1.0)
    _c65 = _c52*d_tr
    _c75 = d_sr**(-1.0)
    _c77 = _c36*_c75
    _c79 = _c75*b
    _c82 = n_s - 1
    _c88 = d_sf**(-1.0)
    _c90 = _c88*a
    _c92 = _c36*_c88
    _c129 = n_s**(-1.0)
    _c130 = d_sf*k_sf
    _c131 = _c129*_c130
    _c137 = d_sr*k_sr
    _c138 = _c129*_c137
    _c161 = (1/4)*_c27
    _c182 = n_t - 1
    _c213 = m_s**(-1.0)
    _c302 = I_roll**(-1.0)
    _c325 = m_u**(-1.0)
    _c503 = numpy.cos(theta)
    _c504 = _c503*theta__dot
    _c505 = _c504*a
    _c506 = _c505*c_s + c_s*z__dot
    _c507 = numpy.cos(phi)
    _c508 = _c36*_c507
    _c509 = _c503*_c508
    _c510 = _c509*phi__dot
    _c511 = _c510*c_s
    _c512 = numpy.sin(theta)
    _c513 = numpy.sin(phi)
    _c514 = _c512*_c513
    _c515 = _c36*_c514
    _c516 = _c515*theta__dot
    _c517 = _c516*c_s
    _c518 = _c511 - _c517
    _c519 = _c505 + z__dot
    _c520 = _c510 - _c516
    _c521 = numpy.less_equal(_c519 + _c520 - z_fl__dot, 0)
    _c522 = _c505*c_s_rebound + c_s_rebound*z__dot
    _c523 = _c510*c_s_rebound
    _c524 = _c516*c_s_rebound
    _c525 = _c523 - _c524
    _c526 = numpy.select([_c521,True], [_c506 + _c518 - c_s*z_fl__dot,_c522 + _c525 - c_s_rebound*z_fl__dot], default=numpy.nan)
    _c527 = _c88*z
    _c528 = _c512*a
    _c529 = _c528*_c88
    _c530 = _c503*_c513
    _c531 = _c36*_c530
    _c532 = _c531*_c88
    _c533 = -_c527 - _c529 - _c532 + _c88*z_fl + 1
    _c534 = numpy.where((_c533) > 0, numpy.abs(_c533) ** (n_s), 0.0)
    _c535 = _c131*_c534
    _c537 = -_c511 + _c517
    _c538 = -_c510 + _c516
    _c539 = numpy.less_equal(_c519 + _c538 - z_fr__dot, 0)
    _c540 = -_c523 + _c524
    _c541 = numpy.select([_c539,True], [_c506 + _c537 - c_s*z_fr__dot,_c522 + _c540 - c_s_rebound*z_fr__dot], default=numpy.nan)
    _c542 = -_c527 - _c529 + _c532 + _c88*z_fr + 1
    _c543 = numpy.where((_c542) > 0, numpy.abs(_c542) ** (n_s), 0.0)
    _c544 = _c131*_c543
    _c546 = _c504*b
    _c547 = _c546*c_s - c_s*z__dot
    _c548 = _c546 - z__dot
    _c549 = numpy.greater_equal(_c538 + _c548 + z_rl__dot, 0)
    _c550 = _c546*c_s_rebound - c_s_rebound*z__dot
    _c551 = numpy.select([_c549,True], [-_c537 - _c547 - c_s*z_rl__dot,-_c540 - _c550 - c_s_rebound*z_rl__dot], default=numpy.nan)
    _c552 = _c531*_c75
    _c553 = _c512*b
    _c554 = _c553*_c75 - _c75*z + 1
    _c555 = -_c552 + _c554 + _c75*z_rl
    _c556 = numpy.where((_c555) > 0, numpy.abs(_c555) ** (n_s), 0.0)
    _c557 = _c138*_c556
    _c559 = numpy.greater_equal(_c520 + _c548 + z_rr__dot, 0)
    _c560 = numpy.select([_c559,True], [-_c518 - _c547 - c_s*z_rr__dot,-_c525 - _c550 - c_s_rebound*z_rr__dot], default=numpy.nan)
    _c561 = _c552 + _c554 + _c75*z_rr
    _c562 = numpy.where((_c561) > 0, numpy.abs(_c561) ** (n_s), 0.0)
    _c563 = _c138*_c562
    _c567 = _c507**2
    _c568 = I_pitch*_c567
    _c569 = _c513**2
    _c570 = I_yaw*_c569
    _c571 = _c568 + _c570
    _c572 = _c571**(-1.0)
    _c573 = _c503*a
    _c574 = _c503*b
    _c575 = _c507*_c513
    _c576 = 2*_c575
    _c577 = I_pitch*_c576
    _c578 = phi__dot*theta__dot
    _c579 = I_yaw*_c576
    _c580 = _c515*_c526 - _c515*_c535 - _c515*_c541 + _c515*_c544 + _c515*_c551 - _c515*_c557 - _c515*_c560 + _c515*_c563 - _c515*u_fl + _c515*u_fr - _c515*u_rl + _c515*u_rr - _c526*_c573 + _c535*_c573 - _c541*_c573 + _c544*_c573 + _c551*_c574 - _c557*_c574 + _c560*_c574 - _c563*_c574 + _c573*u_fl + _c573*u_fr - _c574*u_rl - _c574*u_rr + _c577*_c578 - _c578*_c579
    _c582 = theta__dot**2
    _c585 = _c50*r_fl - _c50*z_fl + 1
    _c586 = _c53*numpy.where((_c585) > 0, numpy.abs(_c585) ** (n_t), 0.0) + c_t*r_fl__dot - c_t*z_fl__dot
    _c587 = -z_fl
    _c588 = _c587 + r_fl
    _c589 = _c588 + d_tf
    _c590 = numpy.logical_and.reduce((numpy.greater(_c586, 0),numpy.greater(_c589, 0)))
    _c591 = _c50*r_fr - _c50*z_fr + 1
    _c592 = _c53*numpy.where((_c591) > 0, numpy.abs(_c591) ** (n_t), 0.0) + c_t*r_fr__dot - c_t*z_fr__dot
    _c593 = -z_fr
    _c594 = _c593 + r_fr
    _c595 = _c594 + d_tf
    _c596 = numpy.logical_and.reduce((numpy.greater(_c592, 0),numpy.greater(_c595, 0)))
    _c597 = _c63*r_rl - _c63*z_rl + 1
    _c598 = _c65*numpy.where((_c597) > 0, numpy.abs(_c597) ** (n_t), 0.0) + c_t*r_rl__dot - c_t*z_rl__dot
    _c599 = r_rl - z_rl
    _c600 = _c599 + d_tr
    _c601 = numpy.logical_and.reduce((numpy.greater(_c598, 0),numpy.greater(_c600, 0)))
    _c602 = _c63*r_rr - _c63*z_rr + 1
    _c603 = _c65*numpy.where((_c602) > 0, numpy.abs(_c602) ** (n_t), 0.0) + c_t*r_rr__dot - c_t*z_rr__dot
    _c604 = r_rr - z_rr
    _c605 = _c604 + d_tr
    _c606 = numpy.logical_and.reduce((numpy.greater(_c603, 0),numpy.greater(_c605, 0)))
    _c607 = numpy.where((_c555) > 0, numpy.abs(_c555) ** (_c82), 0.0)
    _c608 = _c607*k_sr
    _c609 = k_sr*numpy.where((_c561) > 0, numpy.abs(_c561) ** (_c82), 0.0)
    _c610 = numpy.where((_c533) > 0, numpy.abs(_c533) ** (_c82), 0.0)
    _c611 = _c610*k_sf
    _c612 = k_sf*numpy.where((_c542) > 0, numpy.abs(_c542) ** (_c82), 0.0)
    _c613 = _c503*_c90
    _c614 = _c514*_c92
    _c615 = -_c613 + _c614
    _c616 = _c611*_c615*d_sf
    _c617 = _c528*theta__dot
    _c618 = _c617*c_s
    _c619 = _c508*_c512
    _c620 = _c619*phi__dot
    _c621 = _c36*_c504*_c513
    _c622 = _c620*c_s + _c621*c_s
    _c623 = _c617*c_s_rebound
    _c624 = _c620*c_s_rebound + _c621*c_s_rebound
    _c625 = numpy.select([_c521,True], [-_c618 - _c622,-_c623 - _c624], default=numpy.nan)
    _c626 = _c616 - _c625
    _c627 = _c612*d_sf*(-_c613 - _c614)
    _c628 = numpy.select([_c539,True], [-_c618 + _c622,-_c623 + _c624], default=numpy.nan)
    _c629 = _c627 - _c628
    _c630 = _c503*_c79
    _c631 = _c514*_c77
    _c632 = _c630 + _c631
    _c633 = _c608*_c632*d_sr
    _c634 = numpy.select([_c549,True], [_c512*b*c_s*theta__dot - _c622,_c512*b*c_s_rebound*theta__dot - _c624], default=numpy.nan)
    _c635 = _c633 - _c634
    _c636 = _c609*d_sr*(_c630 - _c631)
    _c637 = _c553*theta__dot
    _c638 = numpy.select([_c559,True], [_c622 + _c637*c_s,_c624 + _c637*c_s_rebound], default=numpy.nan)
    _c639 = _c636 - _c638
    _c640 = _c531*phi__dot
    _c641 = _c619*theta__dot
    _c642 = _c640*c_s + _c641*c_s
    _c643 = _c640*c_s_rebound + _c641*c_s_rebound
    _c644 = numpy.select([_c559,True], [_c642,_c643], default=numpy.nan)
    _c645 = numpy.select([_c539,True], [_c642,_c643], default=numpy.nan)
    _c646 = _c509*_c611
    _c647 = -_c642
    _c648 = -_c643
    _c649 = numpy.select([_c521,True], [_c647,_c648], default=numpy.nan)
    _c650 = _c646 + _c649
    _c651 = _c509*_c608
    _c652 = numpy.select([_c549,True], [_c647,_c648], default=numpy.nan)
    _c653 = _c651 + _c652
    _c654 = _c509*_c612
    _c655 = _c509*_c609
    _c656 = -_c654 - _c655
    _c657 = numpy.select([_c549,True], [c_s,c_s_rebound], default=numpy.nan)
    _c658 = numpy.select([_c559,True], [c_s,c_s_rebound], default=numpy.nan)
    _c659 = numpy.select([_c539,True], [c_s,c_s_rebound], default=numpy.nan)
    _c660 = numpy.select([_c521,True], [c_s,c_s_rebound], default=numpy.nan)
    _c661 = _c573*c_s
    _c662 = _c515*c_s
    _c663 = -_c662
    _c664 = _c573*c_s_rebound
    _c665 = _c515*c_s_rebound
    _c666 = -_c665
    _c667 = numpy.select([_c521,True], [_c661 + _c663,_c664 + _c666], default=numpy.nan)
    _c668 = numpy.select([_c539,True], [_c661 + _c662,_c664 + _c665], default=numpy.nan)
    _c669 = _c574*c_s
    _c670 = _c574*c_s_rebound
    _c671 = numpy.select([_c549,True], [-_c662 - _c669,-_c665 - _c670], default=numpy.nan)
    _c672 = numpy.select([_c559,True], [-_c663 - _c669,-_c666 - _c670], default=numpy.nan)
    _c673 = _c509*c_s
    _c674 = -_c673
    _c675 = _c509*c_s_rebound
    _c676 = -_c675
    _c677 = numpy.select([_c559,True], [_c674,_c676], default=numpy.nan)
    _c678 = numpy.select([_c539,True], [_c674,_c676], default=numpy.nan)
    _c679 = numpy.select([_c549,True], [_c673,_c675], default=numpy.nan)
    _c680 = numpy.select([_c521,True], [_c673,_c675], default=numpy.nan)
    _c681 = -c_s_rebound
    _c682 = numpy.select([_c521,True], [_c16,_c681], default=numpy.nan)
    _c683 = numpy.select([_c539,True], [_c16,_c681], default=numpy.nan)
    _c684 = numpy.select([_c549,True], [_c16,_c681], default=numpy.nan)
    _c685 = numpy.select([_c559,True], [_c16,_c681], default=numpy.nan)
    _c686 = _c574*_c608
    _c687 = _c574*_c609
    _c688 = _c515*_c609
    _c689 = _c515*_c608
    _c690 = -_c515*_c611 + _c573*_c611
    _c691 = _c515*_c612 + _c573*_c612
    _c692 = _c531*u_fl
    _c693 = _c531*u_rl
    _c694 = _c531*_c557
    _c695 = _c531*_c535
    _c696 = _c531*_c541
    _c697 = _c531*_c560
    _c698 = _c619*u_fl
    _c699 = _c619*u_rl
    _c700 = 2*_c578
    _c701 = _c557*_c619
    _c702 = _c503**2
    _c703 = _c508*_c702
    _c704 = _c703*b
    _c705 = _c535*_c619
    _c706 = _c611*_c702
    _c707 = _c161*_c503*_c512*_c575
    _c708 = _c541*_c619
    _c709 = _c560*_c619
    _c710 = _c577*theta__dot - _c579*theta__dot
    _c711 = _c161*_c567
    _c712 = _c702*_c711
    _c713 = _c302*_c509
    _jacobian = numpy.zeros((196,) + shape)
    _jacobian[7] = 1
    _jacobian[22] = 1
    _jacobian[37] = 1
    _jacobian[52] = 1
    _jacobian[67] = 1
    _jacobian[82] = 1
    _jacobian[97] = 1
    numpy.multiply(_c213, -_c608 - _c609 - _c611 - _c612, out=_jacobian[98:99])
    numpy.multiply(_c213, _c626 + _c629 + _c635 + _c639, out=_jacobian[99:100])
    numpy.multiply(_c213, -_c644 - _c645 - _c650 - _c653 - _c656, out=_jacobian[100:101])
    numpy.multiply(_c213, _c611, out=_jacobian[101:102])
    numpy.multiply(_c213, _c612, out=_jacobian[102:103])
    numpy.multiply(_c213, _c608, out=_jacobian[103:104])
    numpy.multiply(_c213, _c609, out=_jacobian[104:105])
    numpy.multiply(_c213, -_c657 - _c658 - _c659 - _c660, out=_jacobian[105:106])
    numpy.multiply(_c213, -_c667 - _c668 - _c671 - _c672, out=_jacobian[106:107])
    numpy.multiply(_c213, -_c677 - _c678 - _c679 - _c680, out=_jacobian[107:108])
    numpy.multiply(-_c213, _c682, out=_jacobian[108:109])
    numpy.multiply(-_c213, _c683, out=_jacobian[109:110])
    numpy.multiply(-_c213, _c684, out=_jacobian[110:111])
    numpy.multiply(-_c213, _c685, out=_jacobian[111:112])
    numpy.multiply(_c572, _c686 + _c687 - _c688 + _c689 - _c690 - _c691, out=_jacobian[112:113])
    numpy.multiply(_c572, -_c515*_c616 + _c515*_c625 + _c515*_c627 - _c515*_c628 - _c515*_c633 + _c515*_c634 + _c515*_c636 - _c515*_c638 + _c526*_c528 + _c526*_c531 - _c528*_c535 + _c528*_c541 - _c528*_c544 - _c528*u_fl - _c528*u_fr + _c531*_c544 + _c531*_c551 + _c531*_c563 + _c531*u_fr + _c531*u_rr - _c551*_c553 + _c553*_c557 - _c553*_c560 + _c553*_c563 + _c553*u_rl + _c553*u_rr + _c573*_c616 - _c573*_c625 + _c573*_c627 - _c573*_c628 - _c574*_c633 + _c574*_c634 - _c574*_c636 + _c574*_c638 - _c692 - _c693 - _c694 - _c695 - _c696 - _c697, out=_jacobian[113:114])
    numpy.add(_c572*(-I_pitch*_c569*_c700 - I_yaw*_c567*_c700 - _c508*_c706*a - _c515*_c644 - _c515*_c645 + _c515*_c649 + _c515*_c652 + _c526*_c619 + _c544*_c619 + _c551*_c619 + _c563*_c619 + _c568*_c700 + _c570*_c700 - _c573*_c645 - _c573*_c649 + _c574*_c644 + _c574*_c652 + _c608*_c704 + _c608*_c707 - _c609*_c704 + _c609*_c707 + _c611*_c707 + _c612*_c703*a + _c612*_c707 + _c619*u_fr + _c619*u_rr - _c698 - _c699 - _c701 - _c705 - _c708 - _c709), _c580*(_c577 - _c579)/_c571**2, out=_jacobian[114:115])
    numpy.multiply(_c572, _c690, out=_jacobian[115:116])
    numpy.multiply(_c572, _c691, out=_jacobian[116:117])
    numpy.multiply(_c572, -_c686 - _c689, out=_jacobian[117:118])
    numpy.multiply(_c572, -_c687 + _c688, out=_jacobian[118:119])
    numpy.multiply(_c572, _c503*_c657*b + _c503*_c658*b + (1/2)*_c512*_c513*_c657*track + (1/2)*_c512*_c513*_c660*track - _c515*_c658 - _c515*_c659 - _c573*_c659 - _c573*_c660, out=_jacobian[119:120])
    numpy.multiply(_c572, _c515*_c667 - _c515*_c668 + _c515*_c671 - _c515*_c672 - _c573*_c667 - _c573*_c668 + _c574*_c671 + _c574*_c672 + _c577*phi__dot - _c579*phi__dot, out=_jacobian[120:121])
    numpy.multiply(_c572, -_c515*_c677 - _c515*_c678 + _c515*_c679 + _c515*_c680 - _c573*_c678 - _c573*_c680 + _c574*_c677 + _c574*_c679 + _c710, out=_jacobian[121:122])
    numpy.multiply(_c572, (1/2)*_c512*_c513*_c682*track - _c573*_c682, out=_jacobian[122:123])
    numpy.multiply(_c572, -_c515*_c683 - _c573*_c683, out=_jacobian[123:124])
    numpy.multiply(_c572, _c515*_c684 + _c574*_c684, out=_jacobian[124:125])
    numpy.multiply(_c572, -_c515*_c685 + _c574*_c685, out=_jacobian[125:126])
    numpy.multiply(_c302, -_c646 - _c651 - _c656, out=_jacobian[126:127])
    numpy.multiply(_c302, (1/2)*_c129*_c507*_c512*_c543*d_sf*k_sf*track + (1/2)*_c129*_c507*_c512*_c562*d_sr*k_sr*track + (1/2)*_c503*_c507*_c607*_c632*d_sr*k_sr*track + (1/2)*_c503*_c507*_c610*_c615*d_sf*k_sf*track + (1/2)*_c503*_c507*_c628*track + (1/2)*_c503*_c507*_c638*track + (1/2)*_c507*_c512*_c526*track + (1/2)*_c507*_c512*_c551*track + (1/2)*_c507*_c512*track*u_fr + (1/2)*_c507*_c512*track*u_rr - _c509*_c625 - _c509*_c627 - _c509*_c634 - _c509*_c636 - _c698 - _c699 - _c701 - _c705 - _c708 - _c709, out=_jacobian[127:128])
    numpy.multiply(_c302, I_pitch*_c569*_c582 + I_yaw*_c567*_c582 + (1/2)*_c129*_c503*_c513*_c543*d_sf*k_sf*track + (1/2)*_c129*_c503*_c513*_c562*d_sr*k_sr*track + (1/2)*_c503*_c507*_c644*track + (1/2)*_c503*_c507*_c645*track + (1/2)*_c503*_c513*_c526*track + (1/2)*_c503*_c513*_c551*track + (1/2)*_c503*_c513*track*u_fr + (1/2)*_c503*_c513*track*u_rr - _c509*_c649 - _c509*_c652 - _c568*_c582 - _c570*_c582 - _c608*_c712 - _c609*_c712 - _c612*_c712 - _c692 - _c693 - _c694 - _c695 - _c696 - _c697 - _c706*_c711, out=_jacobian[128:129])
    numpy.multiply(_c302, _c646, out=_jacobian[129:130])
    numpy.multiply(-_c302, _c654, out=_jacobian[130:131])
    numpy.multiply(_c302, _c651, out=_jacobian[131:132])
    numpy.multiply(-_c302, _c655, out=_jacobian[132:133])
    numpy.multiply(_c302, (1/2)*_c503*_c507*_c658*track + (1/2)*_c503*_c507*_c659*track - _c509*_c657 - _c509*_c660, out=_jacobian[133:134])
    numpy.multiply(_c302, (1/2)*_c503*_c507*_c668*track + (1/2)*_c503*_c507*_c672*track - _c509*_c667 - _c509*_c671 - _c710, out=_jacobian[134:135])
    numpy.multiply(_c302, _c509*_c677 + _c509*_c678 - _c509*_c679 - _c509*_c680, out=_jacobian[135:136])
    numpy.multiply(-_c682, _c713, out=_jacobian[136:137])
    numpy.multiply(_c683, _c713, out=_jacobian[137:138])
    numpy.multiply(-_c684, _c713, out=_jacobian[138:139])
    numpy.multiply(_c685, _c713, out=_jacobian[139:140])
    numpy.multiply(_c325, _c611, out=_jacobian[140:141])
    numpy.multiply(-_c325, _c626, out=_jacobian[141:142])
    numpy.multiply(_c325, _c650, out=_jacobian[142:143])
    numpy.multiply(_c325, -_c611 + numpy.select([_c590,True], [-k_t*numpy.where((_c585) > 0, numpy.abs(_c585) ** (_c182), 0.0),0], default=numpy.nan), out=_jacobian[143:144])
    numpy.multiply(_c325, _c660, out=_jacobian[147:148])
    numpy.multiply(_c325, _c667, out=_jacobian[148:149])
    numpy.multiply(_c325, _c680, out=_jacobian[149:150])
    numpy.multiply(_c325, _c682 + numpy.select([_c590,True], [_c49,0], default=numpy.nan), out=_jacobian[150:151])
    numpy.multiply(_c325, _c612, out=_jacobian[154:155])
    numpy.multiply(-_c325, _c629, out=_jacobian[155:156])
    numpy.multiply(_c325, _c645 - _c654, out=_jacobian[156:157])
    numpy.multiply(_c325, -_c612 + numpy.select([_c596,True], [-k_t*numpy.where((_c591) > 0, numpy.abs(_c591) ** (_c182), 0.0),0], default=numpy.nan), out=_jacobian[158:159])
    numpy.multiply(_c325, _c659, out=_jacobian[161:162])
    numpy.multiply(_c325, _c668, out=_jacobian[162:163])
    numpy.multiply(_c325, _c678, out=_jacobian[163:164])
    numpy.multiply(_c325, _c683 + numpy.select([_c596,True], [_c49,0], default=numpy.nan), out=_jacobian[165:166])
    numpy.multiply(_c325, _c608, out=_jacobian[168:169])
    numpy.multiply(-_c325, _c635, out=_jacobian[169:170])
    numpy.multiply(_c325, _c653, out=_jacobian[170:171])
    numpy.multiply(_c325, -_c608 + numpy.select([_c601,True], [-k_t*numpy.where((_c597) > 0, numpy.abs(_c597) ** (_c182), 0.0),0], default=numpy.nan), out=_jacobian[173:174])
    numpy.multiply(_c325, _c657, out=_jacobian[175:176])
    numpy.multiply(_c325, _c671, out=_jacobian[176:177])
    numpy.multiply(_c325, _c679, out=_jacobian[177:178])
    numpy.multiply(_c325, _c684 + numpy.select([_c601,True], [_c49,0], default=numpy.nan), out=_jacobian[180:181])
    numpy.multiply(_c325, _c609, out=_jacobian[182:183])
    numpy.multiply(-_c325, _c639, out=_jacobian[183:184])
    numpy.multiply(_c325, _c644 - _c655, out=_jacobian[184:185])
    numpy.multiply(_c325, -_c609 + numpy.select([_c606,True], [-k_t*numpy.where((_c602) > 0, numpy.abs(_c602) ** (_c182), 0.0),0], default=numpy.nan), out=_jacobian[188:189])
    numpy.multiply(_c325, _c658, out=_jacobian[189:190])
    numpy.multiply(_c325, _c672, out=_jacobian[190:191])
    numpy.multiply(_c325, _c677, out=_jacobian[191:192])
    numpy.multiply(_c325, _c685 + numpy.select([_c606,True], [_c49,0], default=numpy.nan), out=_jacobian[195:196])
    _jacobian = numpy.moveaxis(_jacobian.reshape((14, 14) + shape), (0, 1), (-2, -1))
    return _jacobian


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
    _c36 = (1/2)*track
    _c50 = d_tf**(-1.0)
    _c52 = k_t/n_t
    _c53 = _c52*d_tf
    _c63 = d_tr**(-1.0)
    _c65 = _c52*d_tr
    _c75 = d_sr**(-1.0)
    _c88 = d_sf**(-1.0)
    _c129 = n_s**(-1.0)
    _c130 = d_sf*k_sf
    _c131 = _c129*_c130
    _c137 = d_sr*k_sr
    _c138 = _c129*_c137
    _c213 = m_s**(-1.0)
    _c302 = I_roll**(-1.0)
    _c502 = -g*m_s
    _c503 = numpy.cos(theta)
    _c504 = _c503*theta__dot
    _c505 = _c504*a
    _c506 = _c505*c_s + c_s*z__dot
    _c507 = numpy.cos(phi)
    _c508 = _c36*_c507
    _c509 = _c503*_c508
    _c510 = _c509*phi__dot
    _c511 = _c510*c_s
    _c512 = numpy.sin(theta)
    _c513 = numpy.sin(phi)
    _c514 = _c512*_c513
    _c515 = _c36*_c514
    _c516 = _c515*theta__dot
    _c517 = _c516*c_s
    _c518 = _c511 - _c517
    _c519 = _c505 + z__dot
    _c520 = _c510 - _c516
    _c521 = numpy.less_equal(_c519 + _c520 - z_fl__dot, 0)
    _c522 = _c505*c_s_rebound + c_s_rebound*z__dot
    _c523 = _c510*c_s_rebound
    _c524 = _c516*c_s_rebound
    _c525 = _c523 - _c524
    _c526 = numpy.select([_c521,True], [_c506 + _c518 - c_s*z_fl__dot,_c522 + _c525 - c_s_rebound*z_fl__dot], default=numpy.nan)
    _c527 = _c88*z
    _c528 = _c512*a
    _c529 = _c528*_c88
    _c530 = _c503*_c513
    _c531 = _c36*_c530
    _c532 = _c531*_c88
    _c533 = -_c527 - _c529 - _c532 + _c88*z_fl + 1
    _c534 = numpy.where((_c533) > 0, numpy.abs(_c533) ** (n_s), 0.0)
    _c535 = _c131*_c534
    _c536 = -_c526 + _c535 + u_fl
    _c537 = -_c511 + _c517
    _c538 = -_c510 + _c516
    _c539 = numpy.less_equal(_c519 + _c538 - z_fr__dot, 0)
    _c540 = -_c523 + _c524
    _c541 = numpy.select([_c539,True], [_c506 + _c537 - c_s*z_fr__dot,_c522 + _c540 - c_s_rebound*z_fr__dot], default=numpy.nan)
    _c542 = -_c527 - _c529 + _c532 + _c88*z_fr + 1
    _c543 = numpy.where((_c542) > 0, numpy.abs(_c542) ** (n_s), 0.0)
    _c544 = _c131*_c543
    _c545 = -_c541 + _c544 + u_fr
    _c546 = _c504*b
    _c547 = _c546*c_s - c_s*z__dot
    _c548 = _c546 - z__dot
    _c549 = numpy.greater_equal(_c538 + _c548 + z_rl__dot, 0)
    _c550 = _c546*c_s_rebound - c_s_rebound*z__dot
    _c551 = numpy.select([_c549,True], [-_c537 - _c547 - c_s*z_rl__dot,-_c540 - _c550 - c_s_rebound*z_rl__dot], default=numpy.nan)
    _c552 = _c531*_c75
    _c553 = _c512*b
    _c554 = _c553*_c75 - _c75*z + 1
    _c555 = -_c552 + _c554 + _c75*z_rl
    _c556 = numpy.where((_c555) > 0, numpy.abs(_c555) ** (n_s), 0.0)
    _c557 = _c138*_c556
    _c558 = -_c551 + _c557 + u_rl
    _c559 = numpy.greater_equal(_c520 + _c548 + z_rr__dot, 0)
    _c560 = numpy.select([_c559,True], [-_c518 - _c547 - c_s*z_rr__dot,-_c525 - _c550 - c_s_rebound*z_rr__dot], default=numpy.nan)
    _c561 = _c552 + _c554 + _c75*z_rr
    _c562 = numpy.where((_c561) > 0, numpy.abs(_c561) ** (n_s), 0.0)
    _c563 = _c138*_c562
    _c564 = -_c560 + _c563 + u_rr
    _c565 = _c502 + _c536 + _c545 + _c558 + _c564
    _c567 = _c507**2
    _c568 = I_pitch*_c567
    _c569 = _c513**2
    _c570 = I_yaw*_c569
    _c571 = _c568 + _c570
    _c572 = _c571**(-1.0)
    _c573 = _c503*a
    _c574 = _c503*b
    _c575 = _c507*_c513
    _c576 = 2*_c575
    _c577 = I_pitch*_c576
    _c578 = phi__dot*theta__dot
    _c579 = I_yaw*_c576
    _c580 = _c515*_c526 - _c515*_c535 - _c515*_c541 + _c515*_c544 + _c515*_c551 - _c515*_c557 - _c515*_c560 + _c515*_c563 - _c515*u_fl + _c515*u_fr - _c515*u_rl + _c515*u_rr - _c526*_c573 + _c535*_c573 - _c541*_c573 + _c544*_c573 + _c551*_c574 - _c557*_c574 + _c560*_c574 - _c563*_c574 + _c573*u_fl + _c573*u_fr - _c574*u_rl - _c574*u_rr + _c577*_c578 - _c578*_c579
    _c581 = _c572*_c580
    _c582 = theta__dot**2
    _c583 = -I_pitch*_c575*_c582 + I_yaw*_c507*_c513*_c582 + (1/2)*_c129*_c503*_c507*_c534*d_sf*k_sf*track + (1/2)*_c129*_c503*_c507*_c556*d_sr*k_sr*track + (1/2)*_c503*_c507*_c541*track + (1/2)*_c503*_c507*_c560*track + (1/2)*_c503*_c507*track*u_fl + (1/2)*_c503*_c507*track*u_rl - _c509*_c526 - _c509*_c544 - _c509*_c551 - _c509*_c563 - _c509*u_fr - _c509*u_rr
    _c587 = -z_fl
    _c588 = _c587 + r_fl
    _c589 = _c588 + d_tf
    _c593 = -z_fr
    _c594 = _c593 + r_fr
    _c595 = _c594 + d_tf
    _c599 = r_rl - z_rl
    _c600 = _c599 + d_tr
    _c604 = r_rr - z_rr
    _c605 = _c604 + d_tr
    _c700 = 2*_c578
    _c714 = _c528 + z
    _c715 = -_c531
    _c716 = _c553 - z
    _c717 = _c530*y_d
    _y = numpy.zeros((17,) + shape)
    _y[0] = z
    _y[1] = theta
    _y[2] = phi
    numpy.add(_c531 + _c587, _c714, out=_y[3:4])
    numpy.negative(_c588, out=_y[4:5])
    numpy.multiply(_c53, numpy.where((_c50*_c589) > 0, numpy.abs(_c50*_c589) ** (n_t), 0.0), out=_y[5:6])
    numpy.add(_c593 + _c714, _c715, out=_y[6:7])
    numpy.negative(_c594, out=_y[7:8])
    numpy.multiply(_c53, numpy.where((_c50*_c595) > 0, numpy.abs(_c50*_c595) ** (n_t), 0.0), out=_y[8:9])
    numpy.add(-_c715 - _c716, -z_rl, out=_y[9:10])
    numpy.negative(_c599, out=_y[10:11])
    numpy.multiply(_c65, numpy.where((_c600*_c63) > 0, numpy.abs(_c600*_c63) ** (n_t), 0.0), out=_y[11:12])
    numpy.add(-_c531 - _c716, -z_rr, out=_y[12:13])
    numpy.negative(_c604, out=_y[13:14])
    numpy.multiply(_c65, numpy.where((_c605*_c63) > 0, numpy.abs(_c605*_c63) ** (n_t), 0.0), out=_y[14:15])
    numpy.multiply(_c213, _c565, out=_y[15:16])
    numpy.add(_c213*_c565 + _c503*_c572*_c580*x_d - _c507*_c512*_c700*y_d - _c512*_c582*x_d - _c514*_c581*y_d - _c582*_c717 - _c717*phi__dot**2, _c302*_c503*_c507*_c583*y_d, out=_y[16:17])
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
    _c31 = _c24*_c3
    _c32 = _c0*_c8
    _c36 = (1/2)*track
    _c37 = _c31*_c36
    _c46 = _c32*_c36
    _c50 = d_tf**(-1.0)
    _c51 = -_c50*z_fl__eq + 1
    _c52 = k_t/n_t
    _c53 = _c52*d_tf
    _c54 = _c53*numpy.where((_c51) > 0, numpy.abs(_c51) ** (n_t), 0.0)
    _c55 = numpy.logical_and.reduce((numpy.greater(_c54, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c58 = -_c50*z_fr__eq + 1
    _c59 = _c53*numpy.where((_c58) > 0, numpy.abs(_c58) ** (n_t), 0.0)
    _c60 = numpy.logical_and.reduce((numpy.greater(_c59, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c63 = d_tr**(-1.0)
    _c64 = -_c63*z_rl__eq + 1
    _c65 = _c52*d_tr
    _c66 = _c65*numpy.where((_c64) > 0, numpy.abs(_c64) ** (n_t), 0.0)
    _c67 = numpy.logical_and.reduce((numpy.greater(_c66, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c70 = -_c63*z_rr__eq + 1
    _c71 = _c65*numpy.where((_c70) > 0, numpy.abs(_c70) ** (n_t), 0.0)
    _c72 = numpy.logical_and.reduce((numpy.greater(_c71, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c75 = d_sr**(-1.0)
    _c76 = _c3*_c8
    _c77 = _c36*_c75
    _c78 = _c76*_c77
    _c79 = _c75*b
    _c80 = _c24*_c79 - _c75*z__eq + 1
    _c81 = _c75*z_rl__eq - _c78 + _c80
    _c85 = _c75*z_rr__eq + _c78 + _c80
    _c88 = d_sf**(-1.0)
    _c89 = _c88*z__eq
    _c90 = _c88*a
    _c91 = _c24*_c90
    _c92 = _c36*_c88
    _c93 = _c76*_c92
    _c94 = _c88*z_fl__eq - _c89 - _c91 - _c93 + 1
    _c97 = _c88*z_fr__eq - _c89 - _c91 + _c93 + 1
    _c128 = numpy.where((_c94) > 0, numpy.abs(_c94) ** (n_s), 0.0)
    _c129 = n_s**(-1.0)
    _c130 = d_sf*k_sf
    _c131 = _c129*_c130
    _c132 = _c128*_c131
    _c134 = numpy.where((_c97) > 0, numpy.abs(_c97) ** (n_s), 0.0)
    _c135 = _c131*_c134
    _c136 = numpy.where((_c81) > 0, numpy.abs(_c81) ** (n_s), 0.0)
    _c137 = d_sr*k_sr
    _c138 = _c129*_c137
    _c139 = _c136*_c138
    _c142 = numpy.where((_c85) > 0, numpy.abs(_c85) ** (n_s), 0.0)
    _c143 = _c138*_c142
    _c502 = -g*m_s
    _c584 = g*m_u
    _residual = numpy.zeros((7,) + shape)
    numpy.add(-_c132 - _c135 - _c139 - _c143, -_c502, out=_residual[0:1])
    numpy.add((1/2)*_c128*_c129*_c24*_c3*d_sf*k_sf*track + _c129*_c136*_c8*b*d_sr*k_sr + _c129*_c142*_c8*b*d_sr*k_sr - _c132*_c9 - _c135*_c37 - _c135*_c9 - _c143*_c37, (1/2)*_c129*_c136*_c24*_c3*d_sr*k_sr*track, out=_residual[1:2])
    numpy.add((1/2)*_c0*_c129*_c134*_c8*d_sf*k_sf*track - _c132*_c46 - _c139*_c46, (1/2)*_c0*_c129*_c142*_c8*d_sr*k_sr*track, out=_residual[2:3])
    numpy.add(_c132 + _c584, -numpy.select([_c55,True], [_c54,0], default=numpy.nan), out=_residual[3:4])
    numpy.add(_c135 + _c584, -numpy.select([_c60,True], [_c59,0], default=numpy.nan), out=_residual[4:5])
    numpy.add(_c139 + _c584, -numpy.select([_c67,True], [_c66,0], default=numpy.nan), out=_residual[5:6])
    numpy.add(_c143 + _c584, -numpy.select([_c72,True], [_c71,0], default=numpy.nan), out=_residual[6:7])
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
    _c31 = _c24*_c3
    _c32 = _c0*_c8
    _c33 = _c31*_c32
    _c36 = (1/2)*track
    _c37 = _c31*_c36
    _c44 = _c1*_c27
    _c46 = _c32*_c36
    _c50 = d_tf**(-1.0)
    _c51 = -_c50*z_fl__eq + 1
    _c52 = k_t/n_t
    _c53 = _c52*d_tf
    _c54 = _c53*numpy.where((_c51) > 0, numpy.abs(_c51) ** (n_t), 0.0)
    _c55 = numpy.logical_and.reduce((numpy.greater(_c54, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c58 = -_c50*z_fr__eq + 1
    _c59 = _c53*numpy.where((_c58) > 0, numpy.abs(_c58) ** (n_t), 0.0)
    _c60 = numpy.logical_and.reduce((numpy.greater(_c59, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c63 = d_tr**(-1.0)
    _c64 = -_c63*z_rl__eq + 1
    _c65 = _c52*d_tr
    _c66 = _c65*numpy.where((_c64) > 0, numpy.abs(_c64) ** (n_t), 0.0)
    _c67 = numpy.logical_and.reduce((numpy.greater(_c66, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c70 = -_c63*z_rr__eq + 1
    _c71 = _c65*numpy.where((_c70) > 0, numpy.abs(_c70) ** (n_t), 0.0)
    _c72 = numpy.logical_and.reduce((numpy.greater(_c71, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c75 = d_sr**(-1.0)
    _c76 = _c3*_c8
    _c77 = _c36*_c75
    _c78 = _c76*_c77
    _c79 = _c75*b
    _c80 = _c24*_c79 - _c75*z__eq + 1
    _c81 = _c75*z_rl__eq - _c78 + _c80
    _c82 = n_s - 1
    _c83 = numpy.where((_c81) > 0, numpy.abs(_c81) ** (_c82), 0.0)
    _c84 = _c83*k_sr
    _c85 = _c75*z_rr__eq + _c78 + _c80
    _c86 = numpy.where((_c85) > 0, numpy.abs(_c85) ** (_c82), 0.0)
    _c87 = _c86*k_sr
    _c88 = d_sf**(-1.0)
    _c89 = _c88*z__eq
    _c90 = _c88*a
    _c91 = _c24*_c90
    _c92 = _c36*_c88
    _c93 = _c76*_c92
    _c94 = _c88*z_fl__eq - _c89 - _c91 - _c93 + 1
    _c95 = numpy.where((_c94) > 0, numpy.abs(_c94) ** (_c82), 0.0)
    _c96 = _c95*k_sf
    _c97 = _c88*z_fr__eq - _c89 - _c91 + _c93 + 1
    _c98 = numpy.where((_c97) > 0, numpy.abs(_c97) ** (_c82), 0.0)
    _c99 = _c98*k_sf
    _c101 = _c12*_c84
    _c102 = _c12*_c87
    _c103 = _c37*_c87
    _c104 = _c37*_c84
    _c105 = _c9*_c96
    _c106 = _c105 - _c37*_c96
    _c107 = _c9*_c99
    _c108 = _c107 + _c37*_c99
    _c110 = _c46*_c84
    _c111 = _c46*_c87
    _c112 = _c46*_c96
    _c113 = _c46*_c99
    _c114 = _c110 - _c111 + _c112 - _c113
    _c115 = -_c96
    _c116 = -_c99
    _c117 = -_c84
    _c118 = -_c87
    _c125 = (1/4)*_c96
    _c128 = numpy.where((_c94) > 0, numpy.abs(_c94) ** (n_s), 0.0)
    _c129 = n_s**(-1.0)
    _c130 = d_sf*k_sf
    _c131 = _c129*_c130
    _c132 = _c128*_c131
    _c134 = numpy.where((_c97) > 0, numpy.abs(_c97) ** (n_s), 0.0)
    _c135 = _c131*_c134
    _c136 = numpy.where((_c81) > 0, numpy.abs(_c81) ** (n_s), 0.0)
    _c137 = d_sr*k_sr
    _c138 = _c129*_c137
    _c139 = _c136*_c138
    _c140 = _c24*b
    _c141 = _c139*_c140
    _c142 = numpy.where((_c85) > 0, numpy.abs(_c85) ** (n_s), 0.0)
    _c143 = _c138*_c142
    _c144 = _c140*_c143
    _c146 = _c36*_c76
    _c147 = _c135*_c146
    _c148 = _c143*_c146
    _c149 = _c132*_c146 + _c139*_c146 - _c147 - _c148
    _c151 = _c0*_c24
    _c152 = _c151*_c36
    _c153 = _c143*_c152
    _c154 = _c18*_c36
    _c155 = _c0*b
    _c156 = _c135*_c152
    _c157 = _c18*a
    _c158 = _c0*_c157
    _c159 = _c158*_c99
    _c160 = _c159*_c36
    _c161 = (1/4)*_c27
    _c162 = _c161*_c33
    _c163 = _c162*_c84
    _c164 = _c162*_c87
    _c165 = _c125*_c27
    _c166 = _c165*_c33
    _c167 = _c162*_c99
    _c173 = _c18*_c44
    _c174 = _c125*_c173
    _c175 = (1/4)*_c173
    _c176 = _c175*_c99
    _c177 = _c175*_c84
    _c178 = _c175*_c87
    _c180 = -_c112
    _c181 = -_c110
    _c182 = n_t - 1
    _c183 = k_t*numpy.where((_c51) > 0, numpy.abs(_c51) ** (_c182), 0.0)
    _c184 = -_c183
    _c185 = numpy.select([_c55,True], [_c184,0], default=numpy.nan)
    _c187 = k_t*numpy.where((_c58) > 0, numpy.abs(_c58) ** (_c182), 0.0)
    _c188 = -_c187
    _c189 = numpy.select([_c60,True], [_c188,0], default=numpy.nan)
    _c191 = k_t*numpy.where((_c64) > 0, numpy.abs(_c64) ** (_c182), 0.0)
    _c192 = -_c191
    _c193 = numpy.select([_c67,True], [_c192,0], default=numpy.nan)
    _c195 = k_t*numpy.where((_c70) > 0, numpy.abs(_c70) ** (_c182), 0.0)
    _c196 = -_c195
    _c197 = numpy.select([_c72,True], [_c196,0], default=numpy.nan)
    _c718 = _c12*_c75
    _c719 = _c37*_c75
    _c720 = _c718 - _c719
    _c721 = _c720*_c87*d_sr
    _c722 = _c718 + _c719
    _c723 = _c722*_c84*d_sr
    _c724 = _c88*_c9
    _c725 = _c37*_c88
    _c726 = d_sf*(-_c724 - _c725)
    _c727 = _c726*_c99
    _c728 = -_c724 + _c725
    _c729 = _c728*d_sf
    _c730 = _c729*_c96
    _jacobian = numpy.zeros((49,) + shape)
    numpy.add(_c84 + _c87 + _c96, _c99, out=_jacobian[0:1])
    numpy.add(-_c721 - _c723 - _c727, -_c730, out=_jacobian[1:2])
    _jacobian[2] = _c114
    _jacobian[3] = _c115
    _jacobian[4] = _c116
    _jacobian[5] = _c117
    _jacobian[6] = _c118
    numpy.add(-_c101 - _c102 + _c103 + _c106 + _c108, -_c104, out=_jacobian[7:8])
    numpy.add(-_c105*_c729 - _c107*_c726 + _c128*_c129*_c24*a*d_sf*k_sf + (1/2)*_c128*_c129*_c3*_c8*d_sf*k_sf*track + _c129*_c134*_c24*a*d_sf*k_sf + (1/2)*_c129*_c136*_c3*_c8*d_sr*k_sr*track - _c141 - _c144 - _c147 - _c148 + (1/2)*_c24*_c3*_c722*_c83*d_sr*k_sr*track - _c37*_c721 - _c37*_c727 + _c720*_c8*_c86*b*d_sr*k_sr + _c722*_c8*_c83*b*d_sr*k_sr, (1/2)*_c24*_c3*_c728*_c95*d_sf*k_sf*track, out=_jacobian[8:9])
    numpy.add((1/2)*_c0*_c128*_c129*_c24*d_sf*k_sf*track + (1/2)*_c0*_c18*_c86*b*k_sr*track + (1/2)*_c0*_c18*_c95*a*k_sf*track - _c153 - _c154*_c155*_c84 - _c156 - _c160 - _c163 - _c164 - _c166 - _c167, (1/2)*_c0*_c129*_c136*_c24*d_sr*k_sr*track, out=_jacobian[9:10])
    numpy.negative(_c106, out=_jacobian[10:11])
    numpy.negative(_c108, out=_jacobian[11:12])
    numpy.add(_c101, _c104, out=_jacobian[12:13])
    numpy.add(_c102, -_c103, out=_jacobian[13:14])
    _jacobian[14] = _c114
    numpy.add(_c132*_c152 + _c139*_c152 - _c153 - _c156 + _c46*_c721 - _c46*_c723 + _c46*_c727, -_c46*_c730, out=_jacobian[15:16])
    numpy.add(_c149 + _c174 + _c176 + _c177, _c178, out=_jacobian[16:17])
    _jacobian[17] = _c180
    _jacobian[18] = _c113
    _jacobian[19] = _c181
    _jacobian[20] = _c111
    _jacobian[21] = _c115
    _jacobian[22] = _c730
    _jacobian[23] = _c180
    numpy.add(_c96, -_c185, out=_jacobian[24:25])
    _jacobian[28] = _c116
    _jacobian[29] = _c727
    _jacobian[30] = _c113
    numpy.add(_c99, -_c189, out=_jacobian[32:33])
    _jacobian[35] = _c117
    _jacobian[36] = _c723
    _jacobian[37] = _c181
    numpy.add(_c84, -_c193, out=_jacobian[40:41])
    _jacobian[42] = _c118
    _jacobian[43] = _c721
    _jacobian[44] = _c111
    numpy.add(_c87, -_c197, out=_jacobian[48:49])
    _jacobian = numpy.moveaxis(_jacobian.reshape((7, 7) + shape), (0, 1), (-2, -1))
    return _jacobian


def impedance_matrices(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Matrices of Z(s) = M s^2 + C s + K of the coordinates and internal states [q; w]: M = diag(M, 0), C = [[C, 0], [-Gv, E]], K = [[K, Kw], [-Gq, -Gw]].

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
    C : numpy.ndarray, shape (..., 7, 7)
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
    _c2 = I_pitch*_c1
    _c3 = numpy.sin(phi__eq)
    _c4 = _c3**2
    _c5 = I_yaw*_c4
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
    _c31 = _c24*_c3
    _c32 = _c0*_c8
    _c33 = _c31*_c32
    _c34 = _c28*_c33
    _c35 = -_c34
    _c36 = (1/2)*track
    _c37 = _c31*_c36
    _c38 = _c37*c_s
    _c39 = -_c38
    _c40 = -_c10 - _c39
    _c41 = -_c10 - _c38
    _c42 = _c13 + _c38
    _c43 = _c13 + _c39
    _c44 = _c1*_c27
    _c46 = _c32*_c36
    _c47 = _c46*c_s
    _c48 = -_c47
    _c49 = -c_t
    _c50 = d_tf**(-1.0)
    _c51 = -_c50*z_fl__eq + 1
    _c52 = k_t/n_t
    _c53 = _c52*d_tf
    _c54 = _c53*numpy.where((_c51) > 0, numpy.abs(_c51) ** (n_t), 0.0)
    _c55 = numpy.logical_and.reduce((numpy.greater(_c54, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c56 = numpy.select([_c55,True], [_c49,0], default=numpy.nan)
    _c58 = -_c50*z_fr__eq + 1
    _c59 = _c53*numpy.where((_c58) > 0, numpy.abs(_c58) ** (n_t), 0.0)
    _c60 = numpy.logical_and.reduce((numpy.greater(_c59, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c61 = numpy.select([_c60,True], [_c49,0], default=numpy.nan)
    _c63 = d_tr**(-1.0)
    _c64 = -_c63*z_rl__eq + 1
    _c65 = _c52*d_tr
    _c66 = _c65*numpy.where((_c64) > 0, numpy.abs(_c64) ** (n_t), 0.0)
    _c67 = numpy.logical_and.reduce((numpy.greater(_c66, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c68 = numpy.select([_c67,True], [_c49,0], default=numpy.nan)
    _c70 = -_c63*z_rr__eq + 1
    _c71 = _c65*numpy.where((_c70) > 0, numpy.abs(_c70) ** (n_t), 0.0)
    _c72 = numpy.logical_and.reduce((numpy.greater(_c71, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c73 = numpy.select([_c72,True], [_c49,0], default=numpy.nan)
    _c75 = d_sr**(-1.0)
    _c76 = _c3*_c8
    _c77 = _c36*_c75
    _c78 = _c76*_c77
    _c79 = _c75*b
    _c80 = _c24*_c79 - _c75*z__eq + 1
    _c81 = _c75*z_rl__eq - _c78 + _c80
    _c82 = n_s - 1
    _c83 = numpy.where((_c81) > 0, numpy.abs(_c81) ** (_c82), 0.0)
    _c84 = _c83*k_sr
    _c85 = _c75*z_rr__eq + _c78 + _c80
    _c86 = numpy.where((_c85) > 0, numpy.abs(_c85) ** (_c82), 0.0)
    _c87 = _c86*k_sr
    _c88 = d_sf**(-1.0)
    _c89 = _c88*z__eq
    _c90 = _c88*a
    _c91 = _c24*_c90
    _c92 = _c36*_c88
    _c93 = _c76*_c92
    _c94 = _c88*z_fl__eq - _c89 - _c91 - _c93 + 1
    _c95 = numpy.where((_c94) > 0, numpy.abs(_c94) ** (_c82), 0.0)
    _c96 = _c95*k_sf
    _c97 = _c88*z_fr__eq - _c89 - _c91 + _c93 + 1
    _c98 = numpy.where((_c97) > 0, numpy.abs(_c97) ** (_c82), 0.0)
    _c99 = _c98*k_sf
    _c101 = _c12*_c84
    _c102 = _c12*_c87
    _c103 = _c37*_c87
    _c104 = _c37*_c84
    _c105 = _c9*_c96
    _c106 = _c105 - _c37*_c96
    _c107 = _c9*_c99
    _c108 = _c107 + _c37*_c99
    _c109 = -_c101 - _c102 + _c103 - _c104 + _c106 + _c108
    _c110 = _c46*_c84
    _c111 = _c46*_c87
    _c112 = _c46*_c96
    _c113 = _c46*_c99
    _c114 = _c110 - _c111 + _c112 - _c113
    _c115 = -_c96
    _c116 = -_c99
    _c117 = -_c84
    _c118 = -_c87
    _c119 = _c17*_c18
    _c120 = _c119*_c96
    _c121 = _c119*_c99
    _c122 = _c18*_c22
    _c123 = _c122*_c84
    _c124 = _c122*_c87
    _c125 = (1/4)*_c96
    _c126 = _c26*_c27
    _c127 = (1/4)*_c126
    _c128 = numpy.where((_c94) > 0, numpy.abs(_c94) ** (n_s), 0.0)
    _c129 = n_s**(-1.0)
    _c130 = d_sf*k_sf
    _c131 = _c129*_c130
    _c132 = _c128*_c131
    _c133 = _c24*a
    _c134 = numpy.where((_c97) > 0, numpy.abs(_c97) ** (n_s), 0.0)
    _c135 = _c131*_c134
    _c136 = numpy.where((_c81) > 0, numpy.abs(_c81) ** (n_s), 0.0)
    _c137 = d_sr*k_sr
    _c138 = _c129*_c137
    _c139 = _c136*_c138
    _c140 = _c24*b
    _c141 = _c139*_c140
    _c142 = numpy.where((_c85) > 0, numpy.abs(_c85) ** (n_s), 0.0)
    _c143 = _c138*_c142
    _c144 = _c140*_c143
    _c145 = _c31*track
    _c146 = _c36*_c76
    _c147 = _c135*_c146
    _c148 = _c143*_c146
    _c149 = _c132*_c146 + _c139*_c146 - _c147 - _c148
    _c151 = _c0*_c24
    _c152 = _c151*_c36
    _c153 = _c143*_c152
    _c154 = _c18*_c36
    _c155 = _c0*b
    _c156 = _c135*_c152
    _c157 = _c18*a
    _c158 = _c0*_c157
    _c159 = _c158*_c99
    _c160 = _c159*_c36
    _c161 = (1/4)*_c27
    _c162 = _c161*_c33
    _c163 = _c162*_c84
    _c164 = _c162*_c87
    _c165 = _c125*_c27
    _c166 = _c165*_c33
    _c167 = _c162*_c99
    _c168 = (1/2)*_c0*_c128*_c129*_c24*d_sf*k_sf*track + (1/2)*_c0*_c129*_c136*_c24*d_sr*k_sr*track + (1/2)*_c0*_c18*_c86*b*k_sr*track + (1/2)*_c0*_c18*_c95*a*k_sf*track - _c153 - _c154*_c155*_c84 - _c156 - _c160 - _c163 - _c164 - _c166 - _c167
    _c169 = -_c106
    _c170 = -_c108
    _c171 = _c101 + _c104
    _c172 = _c102 - _c103
    _c173 = _c18*_c44
    _c174 = _c125*_c173
    _c175 = (1/4)*_c173
    _c176 = _c175*_c99
    _c177 = _c175*_c84
    _c178 = _c175*_c87
    _c180 = -_c112
    _c181 = -_c110
    _c182 = n_t - 1
    _c183 = k_t*numpy.where((_c51) > 0, numpy.abs(_c51) ** (_c182), 0.0)
    _c184 = -_c183
    _c185 = numpy.select([_c55,True], [_c184,0], default=numpy.nan)
    _c187 = k_t*numpy.where((_c58) > 0, numpy.abs(_c58) ** (_c182), 0.0)
    _c188 = -_c187
    _c189 = numpy.select([_c60,True], [_c188,0], default=numpy.nan)
    _c191 = k_t*numpy.where((_c64) > 0, numpy.abs(_c64) ** (_c182), 0.0)
    _c192 = -_c191
    _c193 = numpy.select([_c67,True], [_c192,0], default=numpy.nan)
    _c195 = k_t*numpy.where((_c70) > 0, numpy.abs(_c70) ** (_c182), 0.0)
    _c196 = -_c195
    _c197 = numpy.select([_c72,True], [_c196,0], default=numpy.nan)
    _M = numpy.zeros((49,) + shape)
    _M[0] = m_s
    numpy.add(_c2, _c5, out=_M[8:9])
    _M[16] = I_roll
    _M[24] = m_u
    _M[32] = m_u
    _M[40] = m_u
    _M[48] = m_u
    _M = numpy.moveaxis(_M.reshape((7, 7) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((49,) + shape)
    numpy.multiply(4, c_s, out=_C[0:1])
    _C[1] = _c15
    _C[3] = _c16
    _C[4] = _c16
    _C[5] = _c16
    _C[6] = _c16
    _C[7] = _c15
    numpy.add(_c21 + _c23, _c29, out=_C[8:9])
    _C[9] = _c35
    _C[10] = _c40
    _C[11] = _c41
    _C[12] = _c42
    _C[13] = _c43
    _C[15] = _c35
    numpy.multiply(_c19, _c44, out=_C[16:17])
    _C[17] = _c48
    _C[18] = _c47
    _C[19] = _c48
    _C[20] = _c47
    _C[21] = _c16
    _C[22] = _c40
    _C[23] = _c48
    numpy.add(c_s, -_c56, out=_C[24:25])
    _C[28] = _c16
    _C[29] = _c41
    _C[30] = _c47
    numpy.add(c_s, -_c61, out=_C[32:33])
    _C[35] = _c16
    _C[36] = _c42
    _C[37] = _c48
    numpy.add(c_s, -_c68, out=_C[40:41])
    _C[42] = _c16
    _C[43] = _c43
    _C[44] = _c47
    numpy.add(c_s, -_c73, out=_C[48:49])
    _C = numpy.moveaxis(_C.reshape((7, 7) + shape), (0, 1), (-2, -1))
    _K = numpy.zeros((49,) + shape)
    numpy.add(_c84 + _c87 + _c96, _c99, out=_K[0:1])
    _K[1] = _c109
    _K[2] = _c114
    _K[3] = _c115
    _K[4] = _c116
    _K[5] = _c117
    _K[6] = _c118
    _K[7] = _c109
    numpy.add(_c101*_c145 - _c102*_c145 + _c107*_c145 + _c120 + _c121 + _c123 + _c124 + _c125*_c126 + _c127*_c84 + _c127*_c87 + _c127*_c99 + _c132*_c133 + _c133*_c135 - _c141 - _c144 + _c149, -_c105*_c145, out=_K[8:9])
    _K[9] = _c168
    _K[10] = _c169
    _K[11] = _c170
    _K[12] = _c171
    _K[13] = _c172
    _K[14] = _c114
    _K[15] = _c168
    numpy.add(_c149 + _c174 + _c176 + _c177, _c178, out=_K[16:17])
    _K[17] = _c180
    _K[18] = _c113
    _K[19] = _c181
    _K[20] = _c111
    _K[21] = _c115
    _K[22] = _c169
    _K[23] = _c180
    numpy.add(_c96, -_c185, out=_K[24:25])
    _K[28] = _c116
    _K[29] = _c170
    _K[30] = _c113
    numpy.add(_c99, -_c189, out=_K[32:33])
    _K[35] = _c117
    _K[36] = _c171
    _K[37] = _c181
    numpy.add(_c84, -_c193, out=_K[40:41])
    _K[42] = _c118
    _K[43] = _c172
    _K[44] = _c111
    numpy.add(_c87, -_c197, out=_K[48:49])
    _K = numpy.moveaxis(_K.reshape((7, 7) + shape), (0, 1), (-2, -1))
    return _M, _C, _K


def impedance_input_matrices(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Input matrices [B0; Hu] and [B1; Hd] of the coordinates and internal states [q; w].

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
    _c0 = numpy.cos(phi__eq)
    _c3 = numpy.sin(phi__eq)
    _c8 = numpy.cos(theta__eq)
    _c9 = _c8*a
    _c12 = _c8*b
    _c24 = numpy.sin(theta__eq)
    _c31 = _c24*_c3
    _c32 = _c0*_c8
    _c36 = (1/2)*track
    _c37 = _c31*_c36
    _c46 = _c32*_c36
    _c50 = d_tf**(-1.0)
    _c51 = -_c50*z_fl__eq + 1
    _c52 = k_t/n_t
    _c53 = _c52*d_tf
    _c54 = _c53*numpy.where((_c51) > 0, numpy.abs(_c51) ** (n_t), 0.0)
    _c55 = numpy.logical_and.reduce((numpy.greater(_c54, 0),numpy.greater(d_tf - z_fl__eq, 0)))
    _c58 = -_c50*z_fr__eq + 1
    _c59 = _c53*numpy.where((_c58) > 0, numpy.abs(_c58) ** (n_t), 0.0)
    _c60 = numpy.logical_and.reduce((numpy.greater(_c59, 0),numpy.greater(d_tf - z_fr__eq, 0)))
    _c63 = d_tr**(-1.0)
    _c64 = -_c63*z_rl__eq + 1
    _c65 = _c52*d_tr
    _c66 = _c65*numpy.where((_c64) > 0, numpy.abs(_c64) ** (n_t), 0.0)
    _c67 = numpy.logical_and.reduce((numpy.greater(_c66, 0),numpy.greater(d_tr - z_rl__eq, 0)))
    _c70 = -_c63*z_rr__eq + 1
    _c71 = _c65*numpy.where((_c70) > 0, numpy.abs(_c70) ** (n_t), 0.0)
    _c72 = numpy.logical_and.reduce((numpy.greater(_c71, 0),numpy.greater(d_tr - z_rr__eq, 0)))
    _c182 = n_t - 1
    _c183 = k_t*numpy.where((_c51) > 0, numpy.abs(_c51) ** (_c182), 0.0)
    _c187 = k_t*numpy.where((_c58) > 0, numpy.abs(_c58) ** (_c182), 0.0)
    _c191 = k_t*numpy.where((_c64) > 0, numpy.abs(_c64) ** (_c182), 0.0)
    _c195 = k_t*numpy.where((_c70) > 0, numpy.abs(_c70) ** (_c182), 0.0)
    _c199 = -_c37
    _c204 = -_c46
    _c205 = numpy.select([_c55,True], [_c183,0], default=numpy.nan)
    _c206 = numpy.select([_c60,True], [_c187,0], default=numpy.nan)
    _c207 = numpy.select([_c67,True], [_c191,0], default=numpy.nan)
    _c208 = numpy.select([_c72,True], [_c195,0], default=numpy.nan)
    _c209 = numpy.select([_c55,True], [c_t,0], default=numpy.nan)
    _c210 = numpy.select([_c60,True], [c_t,0], default=numpy.nan)
    _c211 = numpy.select([_c67,True], [c_t,0], default=numpy.nan)
    _c212 = numpy.select([_c72,True], [c_t,0], default=numpy.nan)
    _B0 = numpy.zeros((56,) + shape)
    _B0[4] = 1
    _B0[5] = 1
    _B0[6] = 1
    _B0[7] = 1
    numpy.add(_c199, _c9, out=_B0[12:13])
    numpy.add(_c37, _c9, out=_B0[13:14])
    numpy.add(-_c12, -_c37, out=_B0[14:15])
    numpy.add(-_c12, -_c199, out=_B0[15:16])
    _B0[20] = _c46
    _B0[21] = _c204
    _B0[22] = _c46
    _B0[23] = _c204
    _B0[24] = _c205
    _B0[28] = -1
    _B0[33] = _c206
    _B0[37] = -1
    _B0[42] = _c207
    _B0[46] = -1
    _B0[51] = _c208
    _B0[55] = -1
    _B0 = numpy.moveaxis(_B0.reshape((7, 8) + shape), (0, 1), (-2, -1))
    _B1 = numpy.zeros((56,) + shape)
    _B1[24] = _c209
    _B1[33] = _c210
    _B1[42] = _c211
    _B1[51] = _c212
    _B1 = numpy.moveaxis(_B1.reshape((7, 8) + shape), (0, 1), (-2, -1))
    return _B0, _B1


def output_maps(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, equilibrium=None):
    """Output maps of y = Cq x + Cv x' + Ca x'' + Du u + Dd u' over x = [q; w] (used for the transfer functions).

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
    _c31 = _c24*_c3
    _c32 = _c0*_c8
    _c36 = (1/2)*track
    _c37 = _c31*_c36
    _c46 = _c32*_c36
    _c50 = d_tf**(-1.0)
    _c51 = -_c50*z_fl__eq + 1
    _c58 = -_c50*z_fr__eq + 1
    _c63 = d_tr**(-1.0)
    _c64 = -_c63*z_rl__eq + 1
    _c70 = -_c63*z_rr__eq + 1
    _c182 = n_t - 1
    _c183 = k_t*numpy.where((_c51) > 0, numpy.abs(_c51) ** (_c182), 0.0)
    _c187 = k_t*numpy.where((_c58) > 0, numpy.abs(_c58) ** (_c182), 0.0)
    _c191 = k_t*numpy.where((_c64) > 0, numpy.abs(_c64) ** (_c182), 0.0)
    _c195 = k_t*numpy.where((_c70) > 0, numpy.abs(_c70) ** (_c182), 0.0)
    _c199 = -_c37
    _c204 = -_c46
    _c412 = _c8*x_d
    _c414 = _c31*y_d
    _Cq = numpy.zeros((119,) + shape)
    _Cq[0] = 1
    _Cq[8] = 1
    _Cq[16] = 1
    _Cq[21] = 1
    numpy.add(_c199, _c9, out=_Cq[22:23])
    _Cq[23] = _c46
    _Cq[24] = -1
    _Cq[31] = 1
    numpy.negative(_c183, out=_Cq[38:39])
    _Cq[42] = 1
    numpy.add(_c37, _c9, out=_Cq[43:44])
    _Cq[44] = _c204
    _Cq[46] = -1
    _Cq[53] = 1
    numpy.negative(_c187, out=_Cq[60:61])
    _Cq[63] = 1
    numpy.add(-_c12, -_c37, out=_Cq[64:65])
    _Cq[65] = _c46
    _Cq[68] = -1
    _Cq[75] = 1
    numpy.negative(_c191, out=_Cq[82:83])
    _Cq[84] = 1
    numpy.add(-_c12, -_c199, out=_Cq[85:86])
    _Cq[86] = _c204
    _Cq[90] = -1
    _Cq[97] = 1
    numpy.negative(_c195, out=_Cq[104:105])
    _Cq = numpy.moveaxis(_Cq.reshape((17, 7) + shape), (0, 1), (-2, -1))
    _Cv = numpy.zeros((119,) + shape)
    _Cv = numpy.moveaxis(_Cv.reshape((17, 7) + shape), (0, 1), (-2, -1))
    _Ca = numpy.zeros((119,) + shape)
    _Ca[105] = 1
    _Ca[112] = 1
    numpy.add(_c412, -_c414, out=_Ca[113:114])
    numpy.multiply(_c32, y_d, out=_Ca[114:115])
    _Ca = numpy.moveaxis(_Ca.reshape((17, 7) + shape), (0, 1), (-2, -1))
    _Du = numpy.zeros((136,) + shape)
    _Du[32] = -1
    _Du[40] = _c183
    _Du[57] = -1
    _Du[65] = _c187
    _Du[82] = -1
    _Du[90] = _c191
    _Du[107] = -1
    _Du[115] = _c195
    _Du = numpy.moveaxis(_Du.reshape((17, 8) + shape), (0, 1), (-2, -1))
    _Dd = numpy.zeros((136,) + shape)
    _Dd = numpy.moveaxis(_Dd.reshape((17, 8) + shape), (0, 1), (-2, -1))
    return _Cq, _Cv, _Ca, _Du, _Dd



def static_equilibrium(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, I_yaw=2620.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, n_s=1.5, d_sf=0.17285915322580644, d_sr=0.1311160759762309, c_s=1000.0, c_s_rebound=720.0, k_t=190000.0, n_t=1.25, d_tf=0.030341924946943974, d_tr=0.025659207947792865, c_t=10.0, a=1.4, b=1.7, track=3.0, g=9.80665, x_d=0.3, y_d=0.4, tol=1e-12, max_iter=60):
    """Static equilibrium: the coordinates where the equations at rest vanish.

    Damped Newton from the reference position (all coordinates zero), then,
    for any parameter set whose point is not balanced, from a few fixed
    other starts; vectorized over parameter arrays.  A point is accepted
    only when every equation's residual divided by the largest entry of its
    row of the Jacobian (force / stiffness, in m or rad) is at most 1e-10.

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
        A start's iteration stops when every Newton step is below tol * (1 + |q|) (SI units).
    max_iter : int, default 60
        Newton steps per start.

    Returns
    -------
    coordinates : numpy.ndarray, shape (..., 7)
        [z, theta, phi, z_fl, z_fr, z_rl, z_rr] at the equilibrium (SI).

    Raises
    ------
    EquilibriumError
        (a RuntimeError) When for some parameter set no start reaches a
        balanced point (the sentence names the largest residual left and
        where), or the equilibrium found has an angle coordinate at 90
        degrees or more (the car does not rest on its springs).
    """
    params = dict(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, I_yaw=I_yaw, m_u=m_u, k_sf=k_sf, k_sr=k_sr, n_s=n_s, d_sf=d_sf, d_sr=d_sr, c_s=c_s, c_s_rebound=c_s_rebound, k_t=k_t, n_t=n_t, d_tf=d_tf, d_tr=d_tr, c_t=c_t, a=a, b=b, track=track, g=g, x_d=x_d, y_d=y_d)
    shape = numpy.broadcast_shapes(*(numpy.shape(v) for v in params.values()))
    # A trial step may take a power of a negative base or overflow (nan, inf): that step is halved.
    with numpy.errstate(invalid="ignore", over="ignore", divide="ignore"):
        q, r, J = _rest_newton(numpy.zeros(shape + (7,)), params, tol, max_iter)
        balanced, scaled = _rest_balanced(q, r, J)
        rng = numpy.random.default_rng(0)  # fixed starts: the same answer on every call
        starts = [s * numpy.ones(7) for s in (-1e-3, 1e-3, -1e-2, 1e-2, -0.1, 0.1)]
        starts += [s * rng.standard_normal(7) for s in (1e-2, 1e-2, 0.1, 0.1)]
        for start in starts:
            if balanced.all():
                break
            q2, r2, J2 = _rest_newton(numpy.broadcast_to(start, shape + (7,)), params, tol, max_iter)
            ok2, scaled2 = _rest_balanced(q2, r2, J2)
            take = ok2 & ~balanced
            better = take | (~balanced & ~ok2 & (scaled2.max(axis=-1) < scaled.max(axis=-1)))
            q = numpy.where(better[..., None], q2, q)
            r = numpy.where(better[..., None], r2, r)
            scaled = numpy.where(better[..., None], scaled2, scaled)
            balanced = balanced | take
    if not balanced.all():
        left = numpy.where(numpy.isnan(r), numpy.inf, numpy.abs(r))
        worst = numpy.unravel_index(numpy.argmax(numpy.where(balanced, -1.0, left.max(axis=-1))), shape)
        names, units, forces = ['z', 'theta', 'phi', 'z_fl', 'z_fr', 'z_rl', 'z_rr'], ['m', 'rad', 'rad', 'm', 'm', 'm', 'm'], [' N', ' N*m', ' N*m', ' N', ' N', ' N', ' N']
        at = ", ".join(f"{name} = {value:.4g} {unit}" for name, value, unit in zip(names, q[worst], units))
        row = int(numpy.argmax(left[worst]))
        raise EquilibriumError(
            f"full_car_nl: no static equilibrium found for these parameters (largest residual "
            f"{left[worst][row]:.4g}{forces[row]} in the {names[row]} equation, at {at}); "
            "check the forces at rest or --set other values."
        )
    tipped = numpy.abs(q[..., [1, 2]]) >= numpy.pi / 2
    if tipped.any():
        raise EquilibriumError(
            "the static equilibrium of model 'full_car_nl' found for some parameter set has an angle "
            "of 90 degrees or more (the body tipped over); check that the springs can carry the loads "
            "(masses, g and the reference deflections)."
        )
    return q


def _rest_newton(q, params, tol, max_iter):
    """Damped Newton on the equations at rest from q; a parameter set that runs off beyond 1000 (m or rad) stops there."""
    shape = q.shape[:-1]
    q = numpy.array(q, dtype=float)
    r = static_residual(q, **params)
    active = numpy.ones(shape, dtype=bool)
    for _ in range(max_iter):
        J = static_jacobian(q, **params)
        try:
            step = numpy.linalg.solve(J, -r[..., None])[..., 0]
        except numpy.linalg.LinAlgError:  # a wheel off the road and its spring slack: least squares
            step = (numpy.linalg.pinv(J) @ -r[..., None])[..., 0]
        step = numpy.where(active[..., None] & numpy.isfinite(step), step, 0.0)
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
        # Far from the reference position no vehicle rests: the forces fade there rather than balance.
        active &= numpy.all(numpy.abs(q) <= 1000.0, axis=-1)
        if numpy.all(numpy.abs(scale[..., None] * step) <= tol * (1 + numpy.abs(q))):
            break
    return q, r, static_jacobian(q, **params)


def _rest_balanced(q, r, J):
    """Whether each point balances: every residual / the largest entry of its Jacobian row at most 1e-10 (m or rad)."""
    stiffness = numpy.max(numpy.abs(J), axis=-1)
    # A row with no stiffness balances only with no force (a free coordinate: nothing acts along it).
    scaled = numpy.where(stiffness > 0, numpy.abs(r) / numpy.where(stiffness > 0, stiffness, 1.0),
                         numpy.where(r == 0, 0.0, numpy.inf))
    scaled = numpy.where(numpy.isfinite(scaled), scaled, numpy.inf)
    ok = numpy.all(scaled <= 1e-10, axis=-1)
    ok &= numpy.all(numpy.isfinite(q), axis=-1) & numpy.all(numpy.abs(q) <= 1000.0, axis=-1)
    return ok, scaled


def rhs_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m_s = params[_i, 0]
        I_roll = params[_i, 1]
        I_pitch = params[_i, 2]
        I_yaw = params[_i, 3]
        m_u = params[_i, 4]
        k_sf = params[_i, 5]
        k_sr = params[_i, 6]
        n_s = params[_i, 7]
        d_sf = params[_i, 8]
        d_sr = params[_i, 9]
        c_s = params[_i, 10]
        c_s_rebound = params[_i, 11]
        k_t = params[_i, 12]
        n_t = params[_i, 13]
        d_tf = params[_i, 14]
        d_tr = params[_i, 15]
        c_t = params[_i, 16]
        a = params[_i, 17]
        b = params[_i, 18]
        track = params[_i, 19]
        g = params[_i, 20]
        z = state[_i, 0]
        theta = state[_i, 1]
        phi = state[_i, 2]
        z_fl = state[_i, 3]
        z_fr = state[_i, 4]
        z_rl = state[_i, 5]
        z_rr = state[_i, 6]
        z__dot = state[_i, 7]
        theta__dot = state[_i, 8]
        phi__dot = state[_i, 9]
        z_fl__dot = state[_i, 10]
        z_fr__dot = state[_i, 11]
        z_rl__dot = state[_i, 12]
        z_rr__dot = state[_i, 13]
        r_fl = inputs[_i, 0]
        r_fr = inputs[_i, 1]
        r_rl = inputs[_i, 2]
        r_rr = inputs[_i, 3]
        u_fl = inputs[_i, 4]
        u_fr = inputs[_i, 5]
        u_rl = inputs[_i, 6]
        u_rr = inputs[_i, 7]
        r_fl__dot = input_rates[_i, 0]
        r_fr__dot = input_rates[_i, 1]
        r_rl__dot = input_rates[_i, 2]
        r_rr__dot = input_rates[_i, 3]
        _c36 = (1/2)*track
        _c50 = 1/d_tf
        _c52 = k_t/n_t
        _c53 = _c52*d_tf
        _c63 = 1/d_tr
        _c65 = _c52*d_tr
        _c75 = 1/d_sr
        _c88 = 1/d_sf
        _c129 = 1/n_s
        _c130 = d_sf*k_sf
        _c131 = _c129*_c130
        _c137 = d_sr*k_sr
        _c138 = _c129*_c137
        _c213 = 1/m_s
        _c302 = 1/I_roll
        _c325 = 1/m_u
        _c502 = -g*m_s
        _c503 = math.cos(theta)
        _c504 = _c503*theta__dot
        _c505 = _c504*a
        _c506 = _c505*c_s + c_s*z__dot
        _c507 = math.cos(phi)
        _c508 = _c36*_c507
        _c509 = _c503*_c508
        _c510 = _c509*phi__dot
        _c511 = _c510*c_s
        _c512 = math.sin(theta)
        _c513 = math.sin(phi)
        _c514 = _c512*_c513
        _c515 = _c36*_c514
        _c516 = _c515*theta__dot
        _c517 = _c516*c_s
        _c518 = _c511 - _c517
        _c519 = _c505 + z__dot
        _c520 = _c510 - _c516
        _c521 = (_c519 + _c520 - z_fl__dot <= 0)
        _c522 = _c505*c_s_rebound + c_s_rebound*z__dot
        _c523 = _c510*c_s_rebound
        _c524 = _c516*c_s_rebound
        _c525 = _c523 - _c524
        _c526 = ((_c506 + _c518 - c_s*z_fl__dot) if _c521 else (_c522 + _c525 - c_s_rebound*z_fl__dot))
        _c527 = _c88*z
        _c528 = _c512*a
        _c529 = _c528*_c88
        _c530 = _c503*_c513
        _c531 = _c36*_c530
        _c532 = _c531*_c88
        _c533 = -_c527 - _c529 - _c532 + _c88*z_fl + 1
        _c534 = ((abs(_c533) ** (n_s)) if (_c533) > 0 else 0.0)
        _c535 = _c131*_c534
        _c536 = -_c526 + _c535 + u_fl
        _c537 = -_c511 + _c517
        _c538 = -_c510 + _c516
        _c539 = (_c519 + _c538 - z_fr__dot <= 0)
        _c540 = -_c523 + _c524
        _c541 = ((_c506 + _c537 - c_s*z_fr__dot) if _c539 else (_c522 + _c540 - c_s_rebound*z_fr__dot))
        _c542 = -_c527 - _c529 + _c532 + _c88*z_fr + 1
        _c543 = ((abs(_c542) ** (n_s)) if (_c542) > 0 else 0.0)
        _c544 = _c131*_c543
        _c545 = -_c541 + _c544 + u_fr
        _c546 = _c504*b
        _c547 = _c546*c_s - c_s*z__dot
        _c548 = _c546 - z__dot
        _c549 = (_c538 + _c548 + z_rl__dot >= 0)
        _c550 = _c546*c_s_rebound - c_s_rebound*z__dot
        _c551 = ((-_c537 - _c547 - c_s*z_rl__dot) if _c549 else (-_c540 - _c550 - c_s_rebound*z_rl__dot))
        _c552 = _c531*_c75
        _c553 = _c512*b
        _c554 = _c553*_c75 - _c75*z + 1
        _c555 = -_c552 + _c554 + _c75*z_rl
        _c556 = ((abs(_c555) ** (n_s)) if (_c555) > 0 else 0.0)
        _c557 = _c138*_c556
        _c558 = -_c551 + _c557 + u_rl
        _c559 = (_c520 + _c548 + z_rr__dot >= 0)
        _c560 = ((-_c518 - _c547 - c_s*z_rr__dot) if _c559 else (-_c525 - _c550 - c_s_rebound*z_rr__dot))
        _c561 = _c552 + _c554 + _c75*z_rr
        _c562 = ((abs(_c561) ** (n_s)) if (_c561) > 0 else 0.0)
        _c563 = _c138*_c562
        _c564 = -_c560 + _c563 + u_rr
        _c565 = _c502 + _c536 + _c545 + _c558 + _c564
        _c566 = _c213*_c565
        _c567 = _c507**2
        _c568 = I_pitch*_c567
        _c569 = _c513**2
        _c570 = I_yaw*_c569
        _c571 = _c568 + _c570
        _c572 = 1/_c571
        _c573 = _c503*a
        _c574 = _c503*b
        _c575 = _c507*_c513
        _c576 = 2*_c575
        _c577 = I_pitch*_c576
        _c578 = phi__dot*theta__dot
        _c579 = I_yaw*_c576
        _c580 = _c515*_c526 - _c515*_c535 - _c515*_c541 + _c515*_c544 + _c515*_c551 - _c515*_c557 - _c515*_c560 + _c515*_c563 - _c515*u_fl + _c515*u_fr - _c515*u_rl + _c515*u_rr - _c526*_c573 + _c535*_c573 - _c541*_c573 + _c544*_c573 + _c551*_c574 - _c557*_c574 + _c560*_c574 - _c563*_c574 + _c573*u_fl + _c573*u_fr - _c574*u_rl - _c574*u_rr + _c577*_c578 - _c578*_c579
        _c581 = _c572*_c580
        _c582 = theta__dot**2
        _c583 = -I_pitch*_c575*_c582 + I_yaw*_c507*_c513*_c582 + (1/2)*_c129*_c503*_c507*_c534*d_sf*k_sf*track + (1/2)*_c129*_c503*_c507*_c556*d_sr*k_sr*track + (1/2)*_c503*_c507*_c541*track + (1/2)*_c503*_c507*_c560*track + (1/2)*_c503*_c507*track*u_fl + (1/2)*_c503*_c507*track*u_rl - _c509*_c526 - _c509*_c544 - _c509*_c551 - _c509*_c563 - _c509*u_fr - _c509*u_rr
        _c584 = g*m_u
        _c585 = _c50*r_fl - _c50*z_fl + 1
        _c586 = _c53*((abs(_c585) ** (n_t)) if (_c585) > 0 else 0.0) + c_t*r_fl__dot - c_t*z_fl__dot
        _c587 = -z_fl
        _c588 = _c587 + r_fl
        _c589 = _c588 + d_tf
        _c590 = (_c586 > 0) and (_c589 > 0)
        _c591 = _c50*r_fr - _c50*z_fr + 1
        _c592 = _c53*((abs(_c591) ** (n_t)) if (_c591) > 0 else 0.0) + c_t*r_fr__dot - c_t*z_fr__dot
        _c593 = -z_fr
        _c594 = _c593 + r_fr
        _c595 = _c594 + d_tf
        _c596 = (_c592 > 0) and (_c595 > 0)
        _c597 = _c63*r_rl - _c63*z_rl + 1
        _c598 = _c65*((abs(_c597) ** (n_t)) if (_c597) > 0 else 0.0) + c_t*r_rl__dot - c_t*z_rl__dot
        _c599 = r_rl - z_rl
        _c600 = _c599 + d_tr
        _c601 = (_c598 > 0) and (_c600 > 0)
        _c602 = _c63*r_rr - _c63*z_rr + 1
        _c603 = _c65*((abs(_c602) ** (n_t)) if (_c602) > 0 else 0.0) + c_t*r_rr__dot - c_t*z_rr__dot
        _c604 = r_rr - z_rr
        _c605 = _c604 + d_tr
        _c606 = (_c603 > 0) and (_c605 > 0)
        out[_i, 0] = z__dot
        out[_i, 1] = theta__dot
        out[_i, 2] = phi__dot
        out[_i, 3] = z_fl__dot
        out[_i, 4] = z_fr__dot
        out[_i, 5] = z_rl__dot
        out[_i, 6] = z_rr__dot
        out[_i, 7] = _c566
        out[_i, 8] = _c581
        out[_i, 9] = _c302*_c583
        out[_i, 10] = _c325*(-_c536 - _c584 + ((_c586) if _c590 else (0)))
        out[_i, 11] = _c325*(-_c545 - _c584 + ((_c592) if _c596 else (0)))
        out[_i, 12] = _c325*(-_c558 - _c584 + ((_c598) if _c601 else (0)))
        out[_i, 13] = _c325*(-_c564 - _c584 + ((_c603) if _c606 else (0)))


def rhs_jacobian_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs_jacobian of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m_s = params[_i, 0]
        I_roll = params[_i, 1]
        I_pitch = params[_i, 2]
        I_yaw = params[_i, 3]
        m_u = params[_i, 4]
        k_sf = params[_i, 5]
        k_sr = params[_i, 6]
        n_s = params[_i, 7]
        d_sf = params[_i, 8]
        d_sr = params[_i, 9]
        c_s = params[_i, 10]
        c_s_rebound = params[_i, 11]
        k_t = params[_i, 12]
        n_t = params[_i, 13]
        d_tf = params[_i, 14]
        d_tr = params[_i, 15]
        c_t = params[_i, 16]
        a = params[_i, 17]
        b = params[_i, 18]
        track = params[_i, 19]
        z = state[_i, 0]
        theta = state[_i, 1]
        phi = state[_i, 2]
        z_fl = state[_i, 3]
        z_fr = state[_i, 4]
        z_rl = state[_i, 5]
        z_rr = state[_i, 6]
        z__dot = state[_i, 7]
        theta__dot = state[_i, 8]
        phi__dot = state[_i, 9]
        z_fl__dot = state[_i, 10]
        z_fr__dot = state[_i, 11]
        z_rl__dot = state[_i, 12]
        z_rr__dot = state[_i, 13]
        r_fl = inputs[_i, 0]
        r_fr = inputs[_i, 1]
        r_rl = inputs[_i, 2]
        r_rr = inputs[_i, 3]
        u_fl = inputs[_i, 4]
        u_fr = inputs[_i, 5]
        u_rl = inputs[_i, 6]
        u_rr = inputs[_i, 7]
        r_fl__dot = input_rates[_i, 0]
        r_fr__dot = input_rates[_i, 1]
        r_rl__dot = input_rates[_i, 2]
        r_rr__dot = input_rates[_i, 3]
        _c16 = -c_s
        _c27 = track**2
        _c36 = (1/2)*track
        _c49 = -c_t
        _c50 = 1/d_tf
        _c52 = k_t/n_t
        _c53 = _c52*d_tf
        _c63 = 1/d_tr
        _c65 = _c52*d_tr
        _c75 = 1/d_sr
        _c77 = _c36*_c75
        _c79 = _c75*b
        _c82 = n_s - 1
        _c88 = 1/d_sf
        _c90 = _c88*a
        _c92 = _c36*_c88
        _c129 = 1/n_s
        _c130 = d_sf*k_sf
        _c131 = _c129*_c130
        _c137 = d_sr*k_sr
        _c138 = _c129*_c137
        _c161 = (1/4)*_c27
        _c182 = n_t - 1
        _c213 = 1/m_s
        _c302 = 1/I_roll
        _c325 = 1/m_u
        _c503 = math.cos(theta)
        _c504 = _c503*theta__dot
        _c505 = _c504*a
        _c506 = _c505*c_s + c_s*z__dot
        _c507 = math.cos(phi)
        _c508 = _c36*_c507
        _c509 = _c503*_c508
        _c510 = _c509*phi__dot
        _c511 = _c510*c_s
        _c512 = math.sin(theta)
        _c513 = math.sin(phi)
        _c514 = _c512*_c513
        _c515 = _c36*_c514
        _c516 = _c515*theta__dot
        _c517 = _c516*c_s
        _c518 = _c511 - _c517
        _c519 = _c505 + z__dot
        _c520 = _c510 - _c516
        _c521 = (_c519 + _c520 - z_fl__dot <= 0)
        _c522 = _c505*c_s_rebound + c_s_rebound*z__dot
        _c523 = _c510*c_s_rebound
        _c524 = _c516*c_s_rebound
        _c525 = _c523 - _c524
        _c526 = ((_c506 + _c518 - c_s*z_fl__dot) if _c521 else (_c522 + _c525 - c_s_rebound*z_fl__dot))
        _c527 = _c88*z
        _c528 = _c512*a
        _c529 = _c528*_c88
        _c530 = _c503*_c513
        _c531 = _c36*_c530
        _c532 = _c531*_c88
        _c533 = -_c527 - _c529 - _c532 + _c88*z_fl + 1
        _c534 = ((abs(_c533) ** (n_s)) if (_c533) > 0 else 0.0)
        _c535 = _c131*_c534
        _c537 = -_c511 + _c517
        _c538 = -_c510 + _c516
        _c539 = (_c519 + _c538 - z_fr__dot <= 0)
        _c540 = -_c523 + _c524
        _c541 = ((_c506 + _c537 - c_s*z_fr__dot) if _c539 else (_c522 + _c540 - c_s_rebound*z_fr__dot))
        _c542 = -_c527 - _c529 + _c532 + _c88*z_fr + 1
        _c543 = ((abs(_c542) ** (n_s)) if (_c542) > 0 else 0.0)
        _c544 = _c131*_c543
        _c546 = _c504*b
        _c547 = _c546*c_s - c_s*z__dot
        _c548 = _c546 - z__dot
        _c549 = (_c538 + _c548 + z_rl__dot >= 0)
        _c550 = _c546*c_s_rebound - c_s_rebound*z__dot
        _c551 = ((-_c537 - _c547 - c_s*z_rl__dot) if _c549 else (-_c540 - _c550 - c_s_rebound*z_rl__dot))
        _c552 = _c531*_c75
        _c553 = _c512*b
        _c554 = _c553*_c75 - _c75*z + 1
        _c555 = -_c552 + _c554 + _c75*z_rl
        _c556 = ((abs(_c555) ** (n_s)) if (_c555) > 0 else 0.0)
        _c557 = _c138*_c556
        _c559 = (_c520 + _c548 + z_rr__dot >= 0)
        _c560 = ((-_c518 - _c547 - c_s*z_rr__dot) if _c559 else (-_c525 - _c550 - c_s_rebound*z_rr__dot))
        _c561 = _c552 + _c554 + _c75*z_rr
        _c562 = ((abs(_c561) ** (n_s)) if (_c561) > 0 else 0.0)
        _c563 = _c138*_c562
        _c567 = _c507**2
        _c568 = I_pitch*_c567
        _c569 = _c513**2
        _c570 = I_yaw*_c569
        _c571 = _c568 + _c570
        _c572 = 1/_c571
        _c573 = _c503*a
        _c574 = _c503*b
        _c575 = _c507*_c513
        _c576 = 2*_c575
        _c577 = I_pitch*_c576
        _c578 = phi__dot*theta__dot
        _c579 = I_yaw*_c576
        _c580 = _c515*_c526 - _c515*_c535 - _c515*_c541 + _c515*_c544 + _c515*_c551 - _c515*_c557 - _c515*_c560 + _c515*_c563 - _c515*u_fl + _c515*u_fr - _c515*u_rl + _c515*u_rr - _c526*_c573 + _c535*_c573 - _c541*_c573 + _c544*_c573 + _c551*_c574 - _c557*_c574 + _c560*_c574 - _c563*_c574 + _c573*u_fl + _c573*u_fr - _c574*u_rl - _c574*u_rr + _c577*_c578 - _c578*_c579
        _c582 = theta__dot**2
        _c585 = _c50*r_fl - _c50*z_fl + 1
        _c586 = _c53*((abs(_c585) ** (n_t)) if (_c585) > 0 else 0.0) + c_t*r_fl__dot - c_t*z_fl__dot
        _c587 = -z_fl
        _c588 = _c587 + r_fl
        _c589 = _c588 + d_tf
        _c590 = (_c586 > 0) and (_c589 > 0)
        _c591 = _c50*r_fr - _c50*z_fr + 1
        _c592 = _c53*((abs(_c591) ** (n_t)) if (_c591) > 0 else 0.0) + c_t*r_fr__dot - c_t*z_fr__dot
        _c593 = -z_fr
        _c594 = _c593 + r_fr
        _c595 = _c594 + d_tf
        _c596 = (_c592 > 0) and (_c595 > 0)
        _c597 = _c63*r_rl - _c63*z_rl + 1
        _c598 = _c65*((abs(_c597) ** (n_t)) if (_c597) > 0 else 0.0) + c_t*r_rl__dot - c_t*z_rl__dot
        _c599 = r_rl - z_rl
        _c600 = _c599 + d_tr
        _c601 = (_c598 > 0) and (_c600 > 0)
        _c602 = _c63*r_rr - _c63*z_rr + 1
        _c603 = _c65*((abs(_c602) ** (n_t)) if (_c602) > 0 else 0.0) + c_t*r_rr__dot - c_t*z_rr__dot
        _c604 = r_rr - z_rr
        _c605 = _c604 + d_tr
        _c606 = (_c603 > 0) and (_c605 > 0)
        _c607 = ((abs(_c555) ** (_c82)) if (_c555) > 0 else 0.0)
        _c608 = _c607*k_sr
        _c609 = k_sr*((abs(_c561) ** (_c82)) if (_c561) > 0 else 0.0)
        _c610 = ((abs(_c533) ** (_c82)) if (_c533) > 0 else 0.0)
        _c611 = _c610*k_sf
        _c612 = k_sf*((abs(_c542) ** (_c82)) if (_c542) > 0 else 0.0)
        _c613 = _c503*_c90
        _c614 = _c514*_c92
        _c615 = -_c613 + _c614
        _c616 = _c611*_c615*d_sf
        _c617 = _c528*theta__dot
        _c618 = _c617*c_s
        _c619 = _c508*_c512
        _c620 = _c619*phi__dot
        _c621 = _c36*_c504*_c513
        _c622 = _c620*c_s + _c621*c_s
        _c623 = _c617*c_s_rebound
        _c624 = _c620*c_s_rebound + _c621*c_s_rebound
        _c625 = ((-_c618 - _c622) if _c521 else (-_c623 - _c624))
        _c626 = _c616 - _c625
        _c627 = _c612*d_sf*(-_c613 - _c614)
        _c628 = ((-_c618 + _c622) if _c539 else (-_c623 + _c624))
        _c629 = _c627 - _c628
        _c630 = _c503*_c79
        _c631 = _c514*_c77
        _c632 = _c630 + _c631
        _c633 = _c608*_c632*d_sr
        _c634 = ((_c512*b*c_s*theta__dot - _c622) if _c549 else (_c512*b*c_s_rebound*theta__dot - _c624))
        _c635 = _c633 - _c634
        _c636 = _c609*d_sr*(_c630 - _c631)
        _c637 = _c553*theta__dot
        _c638 = ((_c622 + _c637*c_s) if _c559 else (_c624 + _c637*c_s_rebound))
        _c639 = _c636 - _c638
        _c640 = _c531*phi__dot
        _c641 = _c619*theta__dot
        _c642 = _c640*c_s + _c641*c_s
        _c643 = _c640*c_s_rebound + _c641*c_s_rebound
        _c644 = ((_c642) if _c559 else (_c643))
        _c645 = ((_c642) if _c539 else (_c643))
        _c646 = _c509*_c611
        _c647 = -_c642
        _c648 = -_c643
        _c649 = ((_c647) if _c521 else (_c648))
        _c650 = _c646 + _c649
        _c651 = _c509*_c608
        _c652 = ((_c647) if _c549 else (_c648))
        _c653 = _c651 + _c652
        _c654 = _c509*_c612
        _c655 = _c509*_c609
        _c656 = -_c654 - _c655
        _c657 = ((c_s) if _c549 else (c_s_rebound))
        _c658 = ((c_s) if _c559 else (c_s_rebound))
        _c659 = ((c_s) if _c539 else (c_s_rebound))
        _c660 = ((c_s) if _c521 else (c_s_rebound))
        _c661 = _c573*c_s
        _c662 = _c515*c_s
        _c663 = -_c662
        _c664 = _c573*c_s_rebound
        _c665 = _c515*c_s_rebound
        _c666 = -_c665
        _c667 = ((_c661 + _c663) if _c521 else (_c664 + _c666))
        _c668 = ((_c661 + _c662) if _c539 else (_c664 + _c665))
        _c669 = _c574*c_s
        _c670 = _c574*c_s_rebound
        _c671 = ((-_c662 - _c669) if _c549 else (-_c665 - _c670))
        _c672 = ((-_c663 - _c669) if _c559 else (-_c666 - _c670))
        _c673 = _c509*c_s
        _c674 = -_c673
        _c675 = _c509*c_s_rebound
        _c676 = -_c675
        _c677 = ((_c674) if _c559 else (_c676))
        _c678 = ((_c674) if _c539 else (_c676))
        _c679 = ((_c673) if _c549 else (_c675))
        _c680 = ((_c673) if _c521 else (_c675))
        _c681 = -c_s_rebound
        _c682 = ((_c16) if _c521 else (_c681))
        _c683 = ((_c16) if _c539 else (_c681))
        _c684 = ((_c16) if _c549 else (_c681))
        _c685 = ((_c16) if _c559 else (_c681))
        _c686 = _c574*_c608
        _c687 = _c574*_c609
        _c688 = _c515*_c609
        _c689 = _c515*_c608
        _c690 = -_c515*_c611 + _c573*_c611
        _c691 = _c515*_c612 + _c573*_c612
        _c692 = _c531*u_fl
        _c693 = _c531*u_rl
        _c694 = _c531*_c557
        _c695 = _c531*_c535
        _c696 = _c531*_c541
        _c697 = _c531*_c560
        _c698 = _c619*u_fl
        _c699 = _c619*u_rl
        _c700 = 2*_c578
        _c701 = _c557*_c619
        _c702 = _c503**2
        _c703 = _c508*_c702
        _c704 = _c703*b
        _c705 = _c535*_c619
        _c706 = _c611*_c702
        _c707 = _c161*_c503*_c512*_c575
        _c708 = _c541*_c619
        _c709 = _c560*_c619
        _c710 = _c577*theta__dot - _c579*theta__dot
        _c711 = _c161*_c567
        _c712 = _c702*_c711
        _c713 = _c302*_c509
        out[_i, 0, 7] = 1
        out[_i, 1, 8] = 1
        out[_i, 2, 9] = 1
        out[_i, 3, 10] = 1
        out[_i, 4, 11] = 1
        out[_i, 5, 12] = 1
        out[_i, 6, 13] = 1
        out[_i, 7, 0] = _c213*(-_c608 - _c609 - _c611 - _c612)
        out[_i, 7, 1] = _c213*(_c626 + _c629 + _c635 + _c639)
        out[_i, 7, 2] = _c213*(-_c644 - _c645 - _c650 - _c653 - _c656)
        out[_i, 7, 3] = _c213*_c611
        out[_i, 7, 4] = _c213*_c612
        out[_i, 7, 5] = _c213*_c608
        out[_i, 7, 6] = _c213*_c609
        out[_i, 7, 7] = _c213*(-_c657 - _c658 - _c659 - _c660)
        out[_i, 7, 8] = _c213*(-_c667 - _c668 - _c671 - _c672)
        out[_i, 7, 9] = _c213*(-_c677 - _c678 - _c679 - _c680)
        out[_i, 7, 10] = -_c213*_c682
        out[_i, 7, 11] = -_c213*_c683
        out[_i, 7, 12] = -_c213*_c684
        out[_i, 7, 13] = -_c213*_c685
        out[_i, 8, 0] = _c572*(_c686 + _c687 - _c688 + _c689 - _c690 - _c691)
        out[_i, 8, 1] = _c572*(-_c515*_c616 + _c515*_c625 + _c515*_c627 - _c515*_c628 - _c515*_c633 + _c515*_c634 + _c515*_c636 - _c515*_c638 + _c526*_c528 + _c526*_c531 - _c528*_c535 + _c528*_c541 - _c528*_c544 - _c528*u_fl - _c528*u_fr + _c531*_c544 + _c531*_c551 + _c531*_c563 + _c531*u_fr + _c531*u_rr - _c551*_c553 + _c553*_c557 - _c553*_c560 + _c553*_c563 + _c553*u_rl + _c553*u_rr + _c573*_c616 - _c573*_c625 + _c573*_c627 - _c573*_c628 - _c574*_c633 + _c574*_c634 - _c574*_c636 + _c574*_c638 - _c692 - _c693 - _c694 - _c695 - _c696 - _c697)
        out[_i, 8, 2] = _c572*(-I_pitch*_c569*_c700 - I_yaw*_c567*_c700 - _c508*_c706*a - _c515*_c644 - _c515*_c645 + _c515*_c649 + _c515*_c652 + _c526*_c619 + _c544*_c619 + _c551*_c619 + _c563*_c619 + _c568*_c700 + _c570*_c700 - _c573*_c645 - _c573*_c649 + _c574*_c644 + _c574*_c652 + _c608*_c704 + _c608*_c707 - _c609*_c704 + _c609*_c707 + _c611*_c707 + _c612*_c703*a + _c612*_c707 + _c619*u_fr + _c619*u_rr - _c698 - _c699 - _c701 - _c705 - _c708 - _c709) + _c580*(_c577 - _c579)/_c571**2
        out[_i, 8, 3] = _c572*_c690
        out[_i, 8, 4] = _c572*_c691
        out[_i, 8, 5] = _c572*(-_c686 - _c689)
        out[_i, 8, 6] = _c572*(-_c687 + _c688)
        out[_i, 8, 7] = _c572*(_c503*_c657*b + _c503*_c658*b + (1/2)*_c512*_c513*_c657*track + (1/2)*_c512*_c513*_c660*track - _c515*_c658 - _c515*_c659 - _c573*_c659 - _c573*_c660)
        out[_i, 8, 8] = _c572*(_c515*_c667 - _c515*_c668 + _c515*_c671 - _c515*_c672 - _c573*_c667 - _c573*_c668 + _c574*_c671 + _c574*_c672 + _c577*phi__dot - _c579*phi__dot)
        out[_i, 8, 9] = _c572*(-_c515*_c677 - _c515*_c678 + _c515*_c679 + _c515*_c680 - _c573*_c678 - _c573*_c680 + _c574*_c677 + _c574*_c679 + _c710)
        out[_i, 8, 10] = _c572*((1/2)*_c512*_c513*_c682*track - _c573*_c682)
        out[_i, 8, 11] = _c572*(-_c515*_c683 - _c573*_c683)
        out[_i, 8, 12] = _c572*(_c515*_c684 + _c574*_c684)
        out[_i, 8, 13] = _c572*(-_c515*_c685 + _c574*_c685)
        out[_i, 9, 0] = _c302*(-_c646 - _c651 - _c656)
        out[_i, 9, 1] = _c302*((1/2)*_c129*_c507*_c512*_c543*d_sf*k_sf*track + (1/2)*_c129*_c507*_c512*_c562*d_sr*k_sr*track + (1/2)*_c503*_c507*_c607*_c632*d_sr*k_sr*track + (1/2)*_c503*_c507*_c610*_c615*d_sf*k_sf*track + (1/2)*_c503*_c507*_c628*track + (1/2)*_c503*_c507*_c638*track + (1/2)*_c507*_c512*_c526*track + (1/2)*_c507*_c512*_c551*track + (1/2)*_c507*_c512*track*u_fr + (1/2)*_c507*_c512*track*u_rr - _c509*_c625 - _c509*_c627 - _c509*_c634 - _c509*_c636 - _c698 - _c699 - _c701 - _c705 - _c708 - _c709)
        out[_i, 9, 2] = _c302*(I_pitch*_c569*_c582 + I_yaw*_c567*_c582 + (1/2)*_c129*_c503*_c513*_c543*d_sf*k_sf*track + (1/2)*_c129*_c503*_c513*_c562*d_sr*k_sr*track + (1/2)*_c503*_c507*_c644*track + (1/2)*_c503*_c507*_c645*track + (1/2)*_c503*_c513*_c526*track + (1/2)*_c503*_c513*_c551*track + (1/2)*_c503*_c513*track*u_fr + (1/2)*_c503*_c513*track*u_rr - _c509*_c649 - _c509*_c652 - _c568*_c582 - _c570*_c582 - _c608*_c712 - _c609*_c712 - _c612*_c712 - _c692 - _c693 - _c694 - _c695 - _c696 - _c697 - _c706*_c711)
        out[_i, 9, 3] = _c302*_c646
        out[_i, 9, 4] = -_c302*_c654
        out[_i, 9, 5] = _c302*_c651
        out[_i, 9, 6] = -_c302*_c655
        out[_i, 9, 7] = _c302*((1/2)*_c503*_c507*_c658*track + (1/2)*_c503*_c507*_c659*track - _c509*_c657 - _c509*_c660)
        out[_i, 9, 8] = _c302*((1/2)*_c503*_c507*_c668*track + (1/2)*_c503*_c507*_c672*track - _c509*_c667 - _c509*_c671 - _c710)
        out[_i, 9, 9] = _c302*(_c509*_c677 + _c509*_c678 - _c509*_c679 - _c509*_c680)
        out[_i, 9, 10] = -_c682*_c713
        out[_i, 9, 11] = _c683*_c713
        out[_i, 9, 12] = -_c684*_c713
        out[_i, 9, 13] = _c685*_c713
        out[_i, 10, 0] = _c325*_c611
        out[_i, 10, 1] = -_c325*_c626
        out[_i, 10, 2] = _c325*_c650
        out[_i, 10, 3] = _c325*(-_c611 + ((-k_t*((abs(_c585) ** (_c182)) if (_c585) > 0 else 0.0)) if _c590 else (0)))
        out[_i, 10, 7] = _c325*_c660
        out[_i, 10, 8] = _c325*_c667
        out[_i, 10, 9] = _c325*_c680
        out[_i, 10, 10] = _c325*(_c682 + ((_c49) if _c590 else (0)))
        out[_i, 11, 0] = _c325*_c612
        out[_i, 11, 1] = -_c325*_c629
        out[_i, 11, 2] = _c325*(_c645 - _c654)
        out[_i, 11, 4] = _c325*(-_c612 + ((-k_t*((abs(_c591) ** (_c182)) if (_c591) > 0 else 0.0)) if _c596 else (0)))
        out[_i, 11, 7] = _c325*_c659
        out[_i, 11, 8] = _c325*_c668
        out[_i, 11, 9] = _c325*_c678
        out[_i, 11, 11] = _c325*(_c683 + ((_c49) if _c596 else (0)))
        out[_i, 12, 0] = _c325*_c608
        out[_i, 12, 1] = -_c325*_c635
        out[_i, 12, 2] = _c325*_c653
        out[_i, 12, 5] = _c325*(-_c608 + ((-k_t*((abs(_c597) ** (_c182)) if (_c597) > 0 else 0.0)) if _c601 else (0)))
        out[_i, 12, 7] = _c325*_c657
        out[_i, 12, 8] = _c325*_c671
        out[_i, 12, 9] = _c325*_c679
        out[_i, 12, 12] = _c325*(_c684 + ((_c49) if _c601 else (0)))
        out[_i, 13, 0] = _c325*_c609
        out[_i, 13, 1] = -_c325*_c639
        out[_i, 13, 2] = _c325*(_c644 - _c655)
        out[_i, 13, 6] = _c325*(-_c609 + ((-k_t*((abs(_c602) ** (_c182)) if (_c602) > 0 else 0.0)) if _c606 else (0)))
        out[_i, 13, 7] = _c325*_c658
        out[_i, 13, 8] = _c325*_c672
        out[_i, 13, 9] = _c325*_c677
        out[_i, 13, 13] = _c325*(_c685 + ((_c49) if _c606 else (0)))


def outputs_kernel(state, inputs, input_rates, params, out):
    """Row by row, outputs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m_s = params[_i, 0]
        I_roll = params[_i, 1]
        I_pitch = params[_i, 2]
        I_yaw = params[_i, 3]
        k_sf = params[_i, 5]
        k_sr = params[_i, 6]
        n_s = params[_i, 7]
        d_sf = params[_i, 8]
        d_sr = params[_i, 9]
        c_s = params[_i, 10]
        c_s_rebound = params[_i, 11]
        k_t = params[_i, 12]
        n_t = params[_i, 13]
        d_tf = params[_i, 14]
        d_tr = params[_i, 15]
        a = params[_i, 17]
        b = params[_i, 18]
        track = params[_i, 19]
        g = params[_i, 20]
        x_d = params[_i, 21]
        y_d = params[_i, 22]
        z = state[_i, 0]
        theta = state[_i, 1]
        phi = state[_i, 2]
        z_fl = state[_i, 3]
        z_fr = state[_i, 4]
        z_rl = state[_i, 5]
        z_rr = state[_i, 6]
        z__dot = state[_i, 7]
        theta__dot = state[_i, 8]
        phi__dot = state[_i, 9]
        z_fl__dot = state[_i, 10]
        z_fr__dot = state[_i, 11]
        z_rl__dot = state[_i, 12]
        z_rr__dot = state[_i, 13]
        r_fl = inputs[_i, 0]
        r_fr = inputs[_i, 1]
        r_rl = inputs[_i, 2]
        r_rr = inputs[_i, 3]
        u_fl = inputs[_i, 4]
        u_fr = inputs[_i, 5]
        u_rl = inputs[_i, 6]
        u_rr = inputs[_i, 7]
        _c36 = (1/2)*track
        _c50 = 1/d_tf
        _c52 = k_t/n_t
        _c53 = _c52*d_tf
        _c63 = 1/d_tr
        _c65 = _c52*d_tr
        _c75 = 1/d_sr
        _c88 = 1/d_sf
        _c129 = 1/n_s
        _c130 = d_sf*k_sf
        _c131 = _c129*_c130
        _c137 = d_sr*k_sr
        _c138 = _c129*_c137
        _c213 = 1/m_s
        _c302 = 1/I_roll
        _c502 = -g*m_s
        _c503 = math.cos(theta)
        _c504 = _c503*theta__dot
        _c505 = _c504*a
        _c506 = _c505*c_s + c_s*z__dot
        _c507 = math.cos(phi)
        _c508 = _c36*_c507
        _c509 = _c503*_c508
        _c510 = _c509*phi__dot
        _c511 = _c510*c_s
        _c512 = math.sin(theta)
        _c513 = math.sin(phi)
        _c514 = _c512*_c513
        _c515 = _c36*_c514
        _c516 = _c515*theta__dot
        _c517 = _c516*c_s
        _c518 = _c511 - _c517
        _c519 = _c505 + z__dot
        _c520 = _c510 - _c516
        _c521 = (_c519 + _c520 - z_fl__dot <= 0)
        _c522 = _c505*c_s_rebound + c_s_rebound*z__dot
        _c523 = _c510*c_s_rebound
        _c524 = _c516*c_s_rebound
        _c525 = _c523 - _c524
        _c526 = ((_c506 + _c518 - c_s*z_fl__dot) if _c521 else (_c522 + _c525 - c_s_rebound*z_fl__dot))
        _c527 = _c88*z
        _c528 = _c512*a
        _c529 = _c528*_c88
        _c530 = _c503*_c513
        _c531 = _c36*_c530
        _c532 = _c531*_c88
        _c533 = -_c527 - _c529 - _c532 + _c88*z_fl + 1
        _c534 = ((abs(_c533) ** (n_s)) if (_c533) > 0 else 0.0)
        _c535 = _c131*_c534
        _c536 = -_c526 + _c535 + u_fl
        _c537 = -_c511 + _c517
        _c538 = -_c510 + _c516
        _c539 = (_c519 + _c538 - z_fr__dot <= 0)
        _c540 = -_c523 + _c524
        _c541 = ((_c506 + _c537 - c_s*z_fr__dot) if _c539 else (_c522 + _c540 - c_s_rebound*z_fr__dot))
        _c542 = -_c527 - _c529 + _c532 + _c88*z_fr + 1
        _c543 = ((abs(_c542) ** (n_s)) if (_c542) > 0 else 0.0)
        _c544 = _c131*_c543
        _c545 = -_c541 + _c544 + u_fr
        _c546 = _c504*b
        _c547 = _c546*c_s - c_s*z__dot
        _c548 = _c546 - z__dot
        _c549 = (_c538 + _c548 + z_rl__dot >= 0)
        _c550 = _c546*c_s_rebound - c_s_rebound*z__dot
        _c551 = ((-_c537 - _c547 - c_s*z_rl__dot) if _c549 else (-_c540 - _c550 - c_s_rebound*z_rl__dot))
        _c552 = _c531*_c75
        _c553 = _c512*b
        _c554 = _c553*_c75 - _c75*z + 1
        _c555 = -_c552 + _c554 + _c75*z_rl
        _c556 = ((abs(_c555) ** (n_s)) if (_c555) > 0 else 0.0)
        _c557 = _c138*_c556
        _c558 = -_c551 + _c557 + u_rl
        _c559 = (_c520 + _c548 + z_rr__dot >= 0)
        _c560 = ((-_c518 - _c547 - c_s*z_rr__dot) if _c559 else (-_c525 - _c550 - c_s_rebound*z_rr__dot))
        _c561 = _c552 + _c554 + _c75*z_rr
        _c562 = ((abs(_c561) ** (n_s)) if (_c561) > 0 else 0.0)
        _c563 = _c138*_c562
        _c564 = -_c560 + _c563 + u_rr
        _c565 = _c502 + _c536 + _c545 + _c558 + _c564
        _c566 = _c213*_c565
        _c567 = _c507**2
        _c568 = I_pitch*_c567
        _c569 = _c513**2
        _c570 = I_yaw*_c569
        _c571 = _c568 + _c570
        _c572 = 1/_c571
        _c573 = _c503*a
        _c574 = _c503*b
        _c575 = _c507*_c513
        _c576 = 2*_c575
        _c577 = I_pitch*_c576
        _c578 = phi__dot*theta__dot
        _c579 = I_yaw*_c576
        _c580 = _c515*_c526 - _c515*_c535 - _c515*_c541 + _c515*_c544 + _c515*_c551 - _c515*_c557 - _c515*_c560 + _c515*_c563 - _c515*u_fl + _c515*u_fr - _c515*u_rl + _c515*u_rr - _c526*_c573 + _c535*_c573 - _c541*_c573 + _c544*_c573 + _c551*_c574 - _c557*_c574 + _c560*_c574 - _c563*_c574 + _c573*u_fl + _c573*u_fr - _c574*u_rl - _c574*u_rr + _c577*_c578 - _c578*_c579
        _c581 = _c572*_c580
        _c582 = theta__dot**2
        _c583 = -I_pitch*_c575*_c582 + I_yaw*_c507*_c513*_c582 + (1/2)*_c129*_c503*_c507*_c534*d_sf*k_sf*track + (1/2)*_c129*_c503*_c507*_c556*d_sr*k_sr*track + (1/2)*_c503*_c507*_c541*track + (1/2)*_c503*_c507*_c560*track + (1/2)*_c503*_c507*track*u_fl + (1/2)*_c503*_c507*track*u_rl - _c509*_c526 - _c509*_c544 - _c509*_c551 - _c509*_c563 - _c509*u_fr - _c509*u_rr
        _c587 = -z_fl
        _c588 = _c587 + r_fl
        _c589 = _c588 + d_tf
        _c593 = -z_fr
        _c594 = _c593 + r_fr
        _c595 = _c594 + d_tf
        _c599 = r_rl - z_rl
        _c600 = _c599 + d_tr
        _c604 = r_rr - z_rr
        _c605 = _c604 + d_tr
        _c700 = 2*_c578
        _c714 = _c528 + z
        _c715 = -_c531
        _c716 = _c553 - z
        _c717 = _c530*y_d
        out[_i, 0] = z
        out[_i, 1] = theta
        out[_i, 2] = phi
        out[_i, 3] = _c531 + _c587 + _c714
        out[_i, 4] = -_c588
        out[_i, 5] = _c53*((abs(_c50*_c589) ** (n_t)) if (_c50*_c589) > 0 else 0.0)
        out[_i, 6] = _c593 + _c714 + _c715
        out[_i, 7] = -_c594
        out[_i, 8] = _c53*((abs(_c50*_c595) ** (n_t)) if (_c50*_c595) > 0 else 0.0)
        out[_i, 9] = -_c715 - _c716 - z_rl
        out[_i, 10] = -_c599
        out[_i, 11] = _c65*((abs(_c600*_c63) ** (n_t)) if (_c600*_c63) > 0 else 0.0)
        out[_i, 12] = -_c531 - _c716 - z_rr
        out[_i, 13] = -_c604
        out[_i, 14] = _c65*((abs(_c605*_c63) ** (n_t)) if (_c605*_c63) > 0 else 0.0)
        out[_i, 15] = _c566
        out[_i, 16] = _c213*_c565 + _c302*_c503*_c507*_c583*y_d + _c503*_c572*_c580*x_d - _c507*_c512*_c700*y_d - _c512*_c582*x_d - _c514*_c581*y_d - _c582*_c717 - _c717*phi__dot**2


def state_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, state_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m_s = params[0, _i]
        I_roll = params[1, _i]
        I_pitch = params[2, _i]
        I_yaw = params[3, _i]
        m_u = params[4, _i]
        k_sf = params[5, _i]
        k_sr = params[6, _i]
        n_s = params[7, _i]
        d_sf = params[8, _i]
        d_sr = params[9, _i]
        c_s = params[10, _i]
        k_t = params[12, _i]
        n_t = params[13, _i]
        d_tf = params[14, _i]
        d_tr = params[15, _i]
        c_t = params[16, _i]
        a = params[17, _i]
        b = params[18, _i]
        track = params[19, _i]
        z__eq = equilibrium[0, _i]
        theta__eq = equilibrium[1, _i]
        phi__eq = equilibrium[2, _i]
        z_fl__eq = equilibrium[3, _i]
        z_fr__eq = equilibrium[4, _i]
        z_rl__eq = equilibrium[5, _i]
        z_rr__eq = equilibrium[6, _i]
        _c0 = math.cos(phi__eq)
        _c1 = _c0**2
        _c2 = I_pitch*_c1
        _c3 = math.sin(phi__eq)
        _c4 = _c3**2
        _c5 = I_yaw*_c4
        _c6 = _c2 + _c5
        _c7 = 4*c_s
        _c8 = math.cos(theta__eq)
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
        _c24 = math.sin(theta__eq)
        _c25 = _c24**2
        _c26 = _c25*_c4
        _c27 = track**2
        _c28 = _c27*c_s
        _c29 = _c26*_c28
        _c31 = _c24*_c3
        _c32 = _c0*_c8
        _c33 = _c31*_c32
        _c34 = _c28*_c33
        _c36 = (1/2)*track
        _c37 = _c31*_c36
        _c44 = _c1*_c27
        _c45 = _c19*_c44
        _c46 = _c32*_c36
        _c47 = _c46*c_s
        _c49 = -c_t
        _c50 = 1/d_tf
        _c51 = -_c50*z_fl__eq + 1
        _c52 = k_t/n_t
        _c53 = _c52*d_tf
        _c54 = _c53*((abs(_c51) ** (n_t)) if (_c51) > 0 else 0.0)
        _c55 = (_c54 > 0) and (d_tf - z_fl__eq > 0)
        _c56 = ((_c49) if _c55 else (0))
        _c58 = -_c50*z_fr__eq + 1
        _c59 = _c53*((abs(_c58) ** (n_t)) if (_c58) > 0 else 0.0)
        _c60 = (_c59 > 0) and (d_tf - z_fr__eq > 0)
        _c61 = ((_c49) if _c60 else (0))
        _c63 = 1/d_tr
        _c64 = -_c63*z_rl__eq + 1
        _c65 = _c52*d_tr
        _c66 = _c65*((abs(_c64) ** (n_t)) if (_c64) > 0 else 0.0)
        _c67 = (_c66 > 0) and (d_tr - z_rl__eq > 0)
        _c68 = ((_c49) if _c67 else (0))
        _c70 = -_c63*z_rr__eq + 1
        _c71 = _c65*((abs(_c70) ** (n_t)) if (_c70) > 0 else 0.0)
        _c72 = (_c71 > 0) and (d_tr - z_rr__eq > 0)
        _c73 = ((_c49) if _c72 else (0))
        _c75 = 1/d_sr
        _c76 = _c3*_c8
        _c77 = _c36*_c75
        _c78 = _c76*_c77
        _c79 = _c75*b
        _c80 = _c24*_c79 - _c75*z__eq + 1
        _c81 = _c75*z_rl__eq - _c78 + _c80
        _c82 = n_s - 1
        _c83 = ((abs(_c81) ** (_c82)) if (_c81) > 0 else 0.0)
        _c84 = _c83*k_sr
        _c85 = _c75*z_rr__eq + _c78 + _c80
        _c86 = ((abs(_c85) ** (_c82)) if (_c85) > 0 else 0.0)
        _c87 = _c86*k_sr
        _c88 = 1/d_sf
        _c89 = _c88*z__eq
        _c90 = _c88*a
        _c91 = _c24*_c90
        _c92 = _c36*_c88
        _c93 = _c76*_c92
        _c94 = _c88*z_fl__eq - _c89 - _c91 - _c93 + 1
        _c95 = ((abs(_c94) ** (_c82)) if (_c94) > 0 else 0.0)
        _c96 = _c95*k_sf
        _c97 = _c88*z_fr__eq - _c89 - _c91 + _c93 + 1
        _c98 = ((abs(_c97) ** (_c82)) if (_c97) > 0 else 0.0)
        _c99 = _c98*k_sf
        _c119 = _c17*_c18
        _c120 = _c119*_c96
        _c121 = _c119*_c99
        _c122 = _c18*_c22
        _c123 = _c122*_c84
        _c124 = _c122*_c87
        _c125 = (1/4)*_c96
        _c126 = _c26*_c27
        _c128 = ((abs(_c94) ** (n_s)) if (_c94) > 0 else 0.0)
        _c129 = 1/n_s
        _c130 = d_sf*k_sf
        _c131 = _c129*_c130
        _c132 = _c128*_c131
        _c133 = _c24*a
        _c134 = ((abs(_c97) ** (n_s)) if (_c97) > 0 else 0.0)
        _c135 = _c131*_c134
        _c136 = ((abs(_c81) ** (n_s)) if (_c81) > 0 else 0.0)
        _c137 = d_sr*k_sr
        _c138 = _c129*_c137
        _c139 = _c136*_c138
        _c142 = ((abs(_c85) ** (n_s)) if (_c85) > 0 else 0.0)
        _c143 = _c138*_c142
        _c145 = _c31*track
        _c151 = _c0*_c24
        _c154 = _c18*_c36
        _c155 = _c0*b
        _c157 = _c18*a
        _c158 = _c0*_c157
        _c159 = _c158*_c99
        _c160 = _c159*_c36
        _c161 = (1/4)*_c27
        _c162 = _c161*_c33
        _c163 = _c162*_c84
        _c164 = _c162*_c87
        _c165 = _c125*_c27
        _c166 = _c165*_c33
        _c167 = _c162*_c99
        _c173 = _c18*_c44
        _c174 = _c125*_c173
        _c175 = (1/4)*_c173
        _c176 = _c175*_c99
        _c177 = _c175*_c84
        _c178 = _c175*_c87
        _c182 = n_t - 1
        _c183 = k_t*((abs(_c51) ** (_c182)) if (_c51) > 0 else 0.0)
        _c184 = -_c183
        _c185 = ((_c184) if _c55 else (0))
        _c187 = k_t*((abs(_c58) ** (_c182)) if (_c58) > 0 else 0.0)
        _c188 = -_c187
        _c189 = ((_c188) if _c60 else (0))
        _c191 = k_t*((abs(_c64) ** (_c182)) if (_c64) > 0 else 0.0)
        _c192 = -_c191
        _c193 = ((_c192) if _c67 else (0))
        _c195 = k_t*((abs(_c70) ** (_c182)) if (_c70) > 0 else 0.0)
        _c196 = -_c195
        _c197 = ((_c196) if _c72 else (0))
        _c213 = 1/m_s
        _c214 = _c213*_c84
        _c215 = _c213*_c87
        _c216 = _c213*_c96
        _c217 = _c213*_c99
        _c218 = _c214 + _c215 + _c216 + _c217
        _c219 = -_c218
        _c220 = _c216*_c9
        _c221 = _c217*_c9
        _c222 = _c215*_c37
        _c223 = _c217*_c37
        _c224 = (1/2)*_c213*_c24*_c3*_c83*k_sr*track + (1/2)*_c213*_c24*_c3*_c95*k_sf*track + _c213*_c8*_c83*b*k_sr + _c213*_c8*_c86*b*k_sr - _c220 - _c221 - _c222 - _c223
        _c225 = -1/2*_c0*_c213*_c8*_c86*k_sr*track - 1/2*_c0*_c213*_c8*_c98*k_sf*track + _c214*_c46 + _c216*_c46
        _c226 = -_c225
        _c227 = _c213*_c7
        _c228 = -_c227
        _c229 = _c213*c_s
        _c230 = 2*_c229
        _c231 = _c230*_c9
        _c232 = 2*_c213*_c8*b*c_s - _c231
        _c233 = 1/_c6
        _c234 = _c12*_c233
        _c235 = _c234*_c84
        _c236 = _c234*_c87
        _c237 = 2*_c2
        _c238 = 2*_c5
        _c239 = 1/(_c237 + _c238)
        _c240 = _c239*track
        _c241 = _c240*_c31
        _c242 = _c241*_c87
        _c243 = _c241*_c84
        _c244 = _c233*_c9
        _c245 = _c244*_c96
        _c246 = _c241*_c96
        _c247 = _c245 - _c246
        _c248 = _c244*_c99
        _c249 = _c241*_c99
        _c250 = _c248 + _c249
        _c251 = _c235 + _c236 - _c242 + _c243 - _c247 - _c250
        _c252 = _c128*_c130
        _c253 = 1/(_c2*n_s + _c5*n_s)
        _c254 = _c133*_c253
        _c255 = _c130*_c134
        _c256 = _c123*_c233
        _c257 = _c124*_c233
        _c258 = _c120*_c233
        _c259 = _c121*_c233
        _c260 = _c136*_c137
        _c261 = 1/(_c237*n_s + _c238*n_s)
        _c262 = _c261*track
        _c263 = _c262*_c76
        _c264 = 1/(4*_c2 + 4*_c5)
        _c265 = _c126*_c264
        _c266 = _c265*_c84
        _c267 = _c265*_c87
        _c268 = _c265*_c96
        _c269 = _c265*_c99
        _c270 = _c134*_c261*_c3*_c8*d_sf*k_sf*track + _c136*_c24*_c253*b*d_sr*k_sr + _c142*_c24*_c253*b*d_sr*k_sr + _c142*_c261*_c3*_c8*d_sr*k_sr*track - _c145*_c235 - _c145*_c248 + _c233*_c24*_c3*_c8*_c86*b*k_sr*track + _c233*_c24*_c3*_c8*_c95*a*k_sf*track - _c252*_c254 - _c252*_c263 - _c254*_c255 - _c256 - _c257 - _c258 - _c259 - _c260*_c263 - _c266 - _c267 - _c268 - _c269
        _c271 = _c137*_c142
        _c272 = _c151*_c262
        _c273 = _c255*_c262
        _c274 = _c260*_c272
        _c275 = _c155*_c84
        _c276 = _c18*_c240
        _c277 = _c275*_c276
        _c278 = _c252*_c272
        _c279 = _c159*_c240
        _c280 = _c155*_c87
        _c281 = _c240*_c96
        _c282 = _c264*_c27
        _c283 = _c282*_c33
        _c284 = _c282*_c96
        _c285 = _c151*_c273 - _c158*_c281 + _c271*_c272 - _c274 - _c276*_c280 + _c277 - _c278 + _c279 + _c283*_c84 + _c283*_c87 + _c283*_c99 + _c284*_c33
        _c286 = -_c235 - _c243
        _c287 = -_c236 + _c242
        _c288 = -_c11*_c233 + 2*_c233*_c8*b*c_s
        _c289 = _c21*_c233
        _c290 = _c23*_c233
        _c291 = _c233*_c29
        _c292 = -_c289 - _c290 - _c291
        _c293 = _c233*_c34
        _c294 = _c10*_c233
        _c295 = _c241*c_s
        _c296 = -_c295
        _c297 = _c294 + _c296
        _c298 = _c294 + _c295
        _c299 = _c13*_c233
        _c300 = -_c295 - _c299
        _c301 = -_c296 - _c299
        _c302 = 1/I_roll
        _c303 = _c302*_c46
        _c304 = _c303*_c84
        _c305 = -_c303*_c87
        _c306 = _c303*_c96
        _c307 = -_c303*_c99
        _c308 = -_c304 - _c305 - _c306 - _c307
        _c309 = _c302*_c36
        _c310 = _c151*_c309
        _c311 = _c154*_c302
        _c312 = _c36*_c96
        _c313 = -_c132*_c310 + _c135*_c310 - _c139*_c310 + _c143*_c310 - _c158*_c302*_c312 + _c160*_c302 + _c163*_c302 + _c164*_c302 + _c166*_c302 + _c167*_c302 + _c275*_c311 - _c280*_c311
        _c314 = _c309*_c76
        _c315 = _c177*_c302
        _c316 = _c178*_c302
        _c317 = _c174*_c302
        _c318 = _c176*_c302
        _c319 = (1/2)*_c129*_c134*_c3*_c302*_c8*d_sf*k_sf*track + (1/2)*_c129*_c142*_c3*_c302*_c8*d_sr*k_sr*track - _c132*_c314 - _c139*_c314 - _c315 - _c316 - _c317 - _c318
        _c320 = _c302*_c34
        _c321 = _c302*_c45
        _c322 = -_c321
        _c323 = _c302*_c47
        _c324 = -_c323
        _c325 = 1/m_u
        _c326 = _c325*_c96
        _c327 = -_c326*_c37 + _c326*_c9
        _c328 = _c326*_c46
        _c329 = _c185*_c325 - _c326
        _c330 = _c325*c_s
        _c331 = _c330*_c9
        _c332 = _c330*_c37
        _c333 = -_c332
        _c334 = _c331 + _c333
        _c335 = _c330*_c46
        _c336 = _c325*_c56 - _c330
        _c337 = _c325*_c99
        _c338 = _c337*_c37 + _c337*_c9
        _c339 = -_c337*_c46
        _c340 = _c189*_c325 - _c337
        _c341 = _c331 + _c332
        _c342 = -_c335
        _c343 = _c325*_c61 - _c330
        _c344 = _c325*_c84
        _c345 = -_c12*_c344 - _c344*_c37
        _c346 = _c344*_c46
        _c347 = _c193*_c325 - _c344
        _c348 = _c12*_c330
        _c349 = -_c332 - _c348
        _c350 = _c325*_c68 - _c330
        _c351 = _c325*_c87
        _c352 = -_c12*_c351 + (1/2)*_c24*_c3*_c325*_c86*k_sr*track
        _c353 = -_c351*_c46
        _c354 = _c197*_c325 - _c351
        _c355 = -_c333 - _c348
        _c356 = _c325*_c73 - _c330
        out[_i, 0, 7] = 1
        out[_i, 1, 8] = 1
        out[_i, 2, 9] = 1
        out[_i, 3, 10] = 1
        out[_i, 4, 11] = 1
        out[_i, 5, 12] = 1
        out[_i, 6, 13] = 1
        out[_i, 7, 0] = _c219
        out[_i, 7, 1] = _c224
        out[_i, 7, 2] = _c226
        out[_i, 7, 3] = _c216
        out[_i, 7, 4] = _c217
        out[_i, 7, 5] = _c214
        out[_i, 7, 6] = _c215
        out[_i, 7, 7] = _c228
        out[_i, 7, 8] = _c232
        out[_i, 7, 10] = _c229
        out[_i, 7, 11] = _c229
        out[_i, 7, 12] = _c229
        out[_i, 7, 13] = _c229
        out[_i, 8, 0] = _c251
        out[_i, 8, 1] = _c270
        out[_i, 8, 2] = _c285
        out[_i, 8, 3] = _c247
        out[_i, 8, 4] = _c250
        out[_i, 8, 5] = _c286
        out[_i, 8, 6] = _c287
        out[_i, 8, 7] = _c288
        out[_i, 8, 8] = _c292
        out[_i, 8, 9] = _c293
        out[_i, 8, 10] = _c297
        out[_i, 8, 11] = _c298
        out[_i, 8, 12] = _c300
        out[_i, 8, 13] = _c301
        out[_i, 9, 0] = _c308
        out[_i, 9, 1] = _c313
        out[_i, 9, 2] = _c319
        out[_i, 9, 3] = _c306
        out[_i, 9, 4] = _c307
        out[_i, 9, 5] = _c304
        out[_i, 9, 6] = _c305
        out[_i, 9, 8] = _c320
        out[_i, 9, 9] = _c322
        out[_i, 9, 10] = _c323
        out[_i, 9, 11] = _c324
        out[_i, 9, 12] = _c323
        out[_i, 9, 13] = _c324
        out[_i, 10, 0] = _c326
        out[_i, 10, 1] = _c327
        out[_i, 10, 2] = _c328
        out[_i, 10, 3] = _c329
        out[_i, 10, 7] = _c330
        out[_i, 10, 8] = _c334
        out[_i, 10, 9] = _c335
        out[_i, 10, 10] = _c336
        out[_i, 11, 0] = _c337
        out[_i, 11, 1] = _c338
        out[_i, 11, 2] = _c339
        out[_i, 11, 4] = _c340
        out[_i, 11, 7] = _c330
        out[_i, 11, 8] = _c341
        out[_i, 11, 9] = _c342
        out[_i, 11, 11] = _c343
        out[_i, 12, 0] = _c344
        out[_i, 12, 1] = _c345
        out[_i, 12, 2] = _c346
        out[_i, 12, 5] = _c347
        out[_i, 12, 7] = _c330
        out[_i, 12, 8] = _c349
        out[_i, 12, 9] = _c335
        out[_i, 12, 12] = _c350
        out[_i, 13, 0] = _c351
        out[_i, 13, 1] = _c352
        out[_i, 13, 2] = _c353
        out[_i, 13, 6] = _c354
        out[_i, 13, 7] = _c330
        out[_i, 13, 8] = _c355
        out[_i, 13, 9] = _c342
        out[_i, 13, 13] = _c356
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 0, 2] = 0.0
            out[_i, 0, 3] = 0.0
            out[_i, 0, 4] = 0.0
            out[_i, 0, 5] = 0.0
            out[_i, 0, 6] = 0.0
            out[_i, 0, 8] = 0.0
            out[_i, 0, 9] = 0.0
            out[_i, 0, 10] = 0.0
            out[_i, 0, 11] = 0.0
            out[_i, 0, 12] = 0.0
            out[_i, 0, 13] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 1, 2] = 0.0
            out[_i, 1, 3] = 0.0
            out[_i, 1, 4] = 0.0
            out[_i, 1, 5] = 0.0
            out[_i, 1, 6] = 0.0
            out[_i, 1, 7] = 0.0
            out[_i, 1, 9] = 0.0
            out[_i, 1, 10] = 0.0
            out[_i, 1, 11] = 0.0
            out[_i, 1, 12] = 0.0
            out[_i, 1, 13] = 0.0
            out[_i, 2, 0] = 0.0
            out[_i, 2, 1] = 0.0
            out[_i, 2, 2] = 0.0
            out[_i, 2, 3] = 0.0
            out[_i, 2, 4] = 0.0
            out[_i, 2, 5] = 0.0
            out[_i, 2, 6] = 0.0
            out[_i, 2, 7] = 0.0
            out[_i, 2, 8] = 0.0
            out[_i, 2, 10] = 0.0
            out[_i, 2, 11] = 0.0
            out[_i, 2, 12] = 0.0
            out[_i, 2, 13] = 0.0
            out[_i, 3, 0] = 0.0
            out[_i, 3, 1] = 0.0
            out[_i, 3, 2] = 0.0
            out[_i, 3, 3] = 0.0
            out[_i, 3, 4] = 0.0
            out[_i, 3, 5] = 0.0
            out[_i, 3, 6] = 0.0
            out[_i, 3, 7] = 0.0
            out[_i, 3, 8] = 0.0
            out[_i, 3, 9] = 0.0
            out[_i, 3, 11] = 0.0
            out[_i, 3, 12] = 0.0
            out[_i, 3, 13] = 0.0
            out[_i, 4, 0] = 0.0
            out[_i, 4, 1] = 0.0
            out[_i, 4, 2] = 0.0
            out[_i, 4, 3] = 0.0
            out[_i, 4, 4] = 0.0
            out[_i, 4, 5] = 0.0
            out[_i, 4, 6] = 0.0
            out[_i, 4, 7] = 0.0
            out[_i, 4, 8] = 0.0
            out[_i, 4, 9] = 0.0
            out[_i, 4, 10] = 0.0
            out[_i, 4, 12] = 0.0
            out[_i, 4, 13] = 0.0
            out[_i, 5, 0] = 0.0
            out[_i, 5, 1] = 0.0
            out[_i, 5, 2] = 0.0
            out[_i, 5, 3] = 0.0
            out[_i, 5, 4] = 0.0
            out[_i, 5, 5] = 0.0
            out[_i, 5, 6] = 0.0
            out[_i, 5, 7] = 0.0
            out[_i, 5, 8] = 0.0
            out[_i, 5, 9] = 0.0
            out[_i, 5, 10] = 0.0
            out[_i, 5, 11] = 0.0
            out[_i, 5, 13] = 0.0
            out[_i, 6, 0] = 0.0
            out[_i, 6, 1] = 0.0
            out[_i, 6, 2] = 0.0
            out[_i, 6, 3] = 0.0
            out[_i, 6, 4] = 0.0
            out[_i, 6, 5] = 0.0
            out[_i, 6, 6] = 0.0
            out[_i, 6, 7] = 0.0
            out[_i, 6, 8] = 0.0
            out[_i, 6, 9] = 0.0
            out[_i, 6, 10] = 0.0
            out[_i, 6, 11] = 0.0
            out[_i, 6, 12] = 0.0
            out[_i, 7, 9] = 0.0
            out[_i, 9, 7] = 0.0
            out[_i, 10, 4] = 0.0
            out[_i, 10, 5] = 0.0
            out[_i, 10, 6] = 0.0
            out[_i, 10, 11] = 0.0
            out[_i, 10, 12] = 0.0
            out[_i, 10, 13] = 0.0
            out[_i, 11, 3] = 0.0
            out[_i, 11, 5] = 0.0
            out[_i, 11, 6] = 0.0
            out[_i, 11, 10] = 0.0
            out[_i, 11, 12] = 0.0
            out[_i, 11, 13] = 0.0
            out[_i, 12, 3] = 0.0
            out[_i, 12, 4] = 0.0
            out[_i, 12, 6] = 0.0
            out[_i, 12, 10] = 0.0
            out[_i, 12, 11] = 0.0
            out[_i, 12, 13] = 0.0
            out[_i, 13, 3] = 0.0
            out[_i, 13, 4] = 0.0
            out[_i, 13, 5] = 0.0
            out[_i, 13, 10] = 0.0
            out[_i, 13, 11] = 0.0
            out[_i, 13, 12] = 0.0


def state_input_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, state_input_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m_s = params[0, _i]
        I_roll = params[1, _i]
        I_pitch = params[2, _i]
        I_yaw = params[3, _i]
        m_u = params[4, _i]
        c_s = params[10, _i]
        k_t = params[12, _i]
        n_t = params[13, _i]
        d_tf = params[14, _i]
        d_tr = params[15, _i]
        c_t = params[16, _i]
        a = params[17, _i]
        b = params[18, _i]
        track = params[19, _i]
        theta__eq = equilibrium[1, _i]
        phi__eq = equilibrium[2, _i]
        z_fl__eq = equilibrium[3, _i]
        z_fr__eq = equilibrium[4, _i]
        z_rl__eq = equilibrium[5, _i]
        z_rr__eq = equilibrium[6, _i]
        _c0 = math.cos(phi__eq)
        _c1 = _c0**2
        _c2 = I_pitch*_c1
        _c3 = math.sin(phi__eq)
        _c4 = _c3**2
        _c5 = I_yaw*_c4
        _c6 = _c2 + _c5
        _c8 = math.cos(theta__eq)
        _c9 = _c8*a
        _c10 = _c9*c_s
        _c12 = _c8*b
        _c13 = _c12*c_s
        _c24 = math.sin(theta__eq)
        _c31 = _c24*_c3
        _c32 = _c0*_c8
        _c36 = (1/2)*track
        _c46 = _c32*_c36
        _c49 = -c_t
        _c50 = 1/d_tf
        _c51 = -_c50*z_fl__eq + 1
        _c52 = k_t/n_t
        _c53 = _c52*d_tf
        _c54 = _c53*((abs(_c51) ** (n_t)) if (_c51) > 0 else 0.0)
        _c55 = (_c54 > 0) and (d_tf - z_fl__eq > 0)
        _c56 = ((_c49) if _c55 else (0))
        _c58 = -_c50*z_fr__eq + 1
        _c59 = _c53*((abs(_c58) ** (n_t)) if (_c58) > 0 else 0.0)
        _c60 = (_c59 > 0) and (d_tf - z_fr__eq > 0)
        _c61 = ((_c49) if _c60 else (0))
        _c63 = 1/d_tr
        _c64 = -_c63*z_rl__eq + 1
        _c65 = _c52*d_tr
        _c66 = _c65*((abs(_c64) ** (n_t)) if (_c64) > 0 else 0.0)
        _c67 = (_c66 > 0) and (d_tr - z_rl__eq > 0)
        _c68 = ((_c49) if _c67 else (0))
        _c70 = -_c63*z_rr__eq + 1
        _c71 = _c65*((abs(_c70) ** (n_t)) if (_c70) > 0 else 0.0)
        _c72 = (_c71 > 0) and (d_tr - z_rr__eq > 0)
        _c73 = ((_c49) if _c72 else (0))
        _c145 = _c31*track
        _c182 = n_t - 1
        _c183 = k_t*((abs(_c51) ** (_c182)) if (_c51) > 0 else 0.0)
        _c187 = k_t*((abs(_c58) ** (_c182)) if (_c58) > 0 else 0.0)
        _c191 = k_t*((abs(_c64) ** (_c182)) if (_c64) > 0 else 0.0)
        _c195 = k_t*((abs(_c70) ** (_c182)) if (_c70) > 0 else 0.0)
        _c205 = ((_c183) if _c55 else (0))
        _c206 = ((_c187) if _c60 else (0))
        _c207 = ((_c191) if _c67 else (0))
        _c208 = ((_c195) if _c72 else (0))
        _c209 = ((c_t) if _c55 else (0))
        _c210 = ((c_t) if _c60 else (0))
        _c211 = ((c_t) if _c67 else (0))
        _c212 = ((c_t) if _c72 else (0))
        _c213 = 1/m_s
        _c229 = _c213*c_s
        _c233 = 1/_c6
        _c234 = _c12*_c233
        _c237 = 2*_c2
        _c238 = 2*_c5
        _c239 = 1/(_c237 + _c238)
        _c240 = _c239*track
        _c241 = _c240*_c31
        _c244 = _c233*_c9
        _c302 = 1/I_roll
        _c303 = _c302*_c46
        _c325 = 1/m_u
        _c330 = _c325*c_s
        _c357 = _c209*_c325
        _c358 = _c210*_c325
        _c359 = _c211*_c325
        _c360 = _c212*_c325
        _c361 = _c229*_c357
        _c362 = _c229*_c358
        _c363 = _c229*_c359
        _c364 = _c229*_c360
        _c365 = 1/(_c2*m_u + _c5*m_u)
        _c366 = _c10*_c365
        _c367 = _c209*_c366
        _c368 = 1/(_c237*m_u + _c238*m_u)
        _c369 = _c368*c_s
        _c370 = _c145*_c369
        _c371 = _c209*_c370
        _c372 = _c367 - _c371
        _c373 = _c210*_c366
        _c374 = _c210*_c370
        _c375 = _c373 + _c374
        _c376 = _c13*_c365
        _c377 = _c211*_c376
        _c378 = _c211*_c370
        _c379 = -_c377 - _c378
        _c380 = _c212*_c24*_c3*_c368*c_s*track - _c212*_c376
        _c381 = -_c241
        _c382 = _c244 + _c381
        _c383 = _c241 + _c244
        _c384 = -_c234 - _c241
        _c385 = -_c234 - _c381
        _c386 = _c303*_c330
        _c387 = _c209*_c386
        _c388 = -_c210*_c386
        _c389 = _c211*_c386
        _c390 = -_c212*_c386
        _c391 = -_c303
        _c392 = m_u**(-2)
        _c393 = _c209*_c392
        _c394 = _c205*_c325 + _c393*_c56 - _c393*c_s
        _c395 = -_c325
        _c396 = _c210*_c392
        _c397 = _c206*_c325 + _c396*_c61 - _c396*c_s
        _c398 = _c211*_c392
        _c399 = _c207*_c325 + _c398*_c68 - _c398*c_s
        _c400 = _c212*_c392
        _c401 = _c208*_c325 + _c400*_c73 - _c400*c_s
        out[_i, 3, 0] = _c357
        out[_i, 4, 1] = _c358
        out[_i, 5, 2] = _c359
        out[_i, 6, 3] = _c360
        out[_i, 7, 0] = _c361
        out[_i, 7, 1] = _c362
        out[_i, 7, 2] = _c363
        out[_i, 7, 3] = _c364
        out[_i, 7, 4] = _c213
        out[_i, 7, 5] = _c213
        out[_i, 7, 6] = _c213
        out[_i, 7, 7] = _c213
        out[_i, 8, 0] = _c372
        out[_i, 8, 1] = _c375
        out[_i, 8, 2] = _c379
        out[_i, 8, 3] = _c380
        out[_i, 8, 4] = _c382
        out[_i, 8, 5] = _c383
        out[_i, 8, 6] = _c384
        out[_i, 8, 7] = _c385
        out[_i, 9, 0] = _c387
        out[_i, 9, 1] = _c388
        out[_i, 9, 2] = _c389
        out[_i, 9, 3] = _c390
        out[_i, 9, 4] = _c303
        out[_i, 9, 5] = _c391
        out[_i, 9, 6] = _c303
        out[_i, 9, 7] = _c391
        out[_i, 10, 0] = _c394
        out[_i, 10, 4] = _c395
        out[_i, 11, 1] = _c397
        out[_i, 11, 5] = _c395
        out[_i, 12, 2] = _c399
        out[_i, 12, 6] = _c395
        out[_i, 13, 3] = _c401
        out[_i, 13, 7] = _c395
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 0, 2] = 0.0
            out[_i, 0, 3] = 0.0
            out[_i, 0, 4] = 0.0
            out[_i, 0, 5] = 0.0
            out[_i, 0, 6] = 0.0
            out[_i, 0, 7] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 1, 2] = 0.0
            out[_i, 1, 3] = 0.0
            out[_i, 1, 4] = 0.0
            out[_i, 1, 5] = 0.0
            out[_i, 1, 6] = 0.0
            out[_i, 1, 7] = 0.0
            out[_i, 2, 0] = 0.0
            out[_i, 2, 1] = 0.0
            out[_i, 2, 2] = 0.0
            out[_i, 2, 3] = 0.0
            out[_i, 2, 4] = 0.0
            out[_i, 2, 5] = 0.0
            out[_i, 2, 6] = 0.0
            out[_i, 2, 7] = 0.0
            out[_i, 3, 1] = 0.0
            out[_i, 3, 2] = 0.0
            out[_i, 3, 3] = 0.0
            out[_i, 3, 4] = 0.0
            out[_i, 3, 5] = 0.0
            out[_i, 3, 6] = 0.0
            out[_i, 3, 7] = 0.0
            out[_i, 4, 0] = 0.0
            out[_i, 4, 2] = 0.0
            out[_i, 4, 3] = 0.0
            out[_i, 4, 4] = 0.0
            out[_i, 4, 5] = 0.0
            out[_i, 4, 6] = 0.0
            out[_i, 4, 7] = 0.0
            out[_i, 5, 0] = 0.0
            out[_i, 5, 1] = 0.0
            out[_i, 5, 3] = 0.0
            out[_i, 5, 4] = 0.0
            out[_i, 5, 5] = 0.0
            out[_i, 5, 6] = 0.0
            out[_i, 5, 7] = 0.0
            out[_i, 6, 0] = 0.0
            out[_i, 6, 1] = 0.0
            out[_i, 6, 2] = 0.0
            out[_i, 6, 4] = 0.0
            out[_i, 6, 5] = 0.0
            out[_i, 6, 6] = 0.0
            out[_i, 6, 7] = 0.0
            out[_i, 10, 1] = 0.0
            out[_i, 10, 2] = 0.0
            out[_i, 10, 3] = 0.0
            out[_i, 10, 5] = 0.0
            out[_i, 10, 6] = 0.0
            out[_i, 10, 7] = 0.0
            out[_i, 11, 0] = 0.0
            out[_i, 11, 2] = 0.0
            out[_i, 11, 3] = 0.0
            out[_i, 11, 4] = 0.0
            out[_i, 11, 6] = 0.0
            out[_i, 11, 7] = 0.0
            out[_i, 12, 0] = 0.0
            out[_i, 12, 1] = 0.0
            out[_i, 12, 3] = 0.0
            out[_i, 12, 4] = 0.0
            out[_i, 12, 5] = 0.0
            out[_i, 12, 7] = 0.0
            out[_i, 13, 0] = 0.0
            out[_i, 13, 1] = 0.0
            out[_i, 13, 2] = 0.0
            out[_i, 13, 4] = 0.0
            out[_i, 13, 5] = 0.0
            out[_i, 13, 6] = 0.0


def output_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, output_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m_s = params[0, _i]
        I_roll = params[1, _i]
        I_pitch = params[2, _i]
        I_yaw = params[3, _i]
        k_sf = params[5, _i]
        k_sr = params[6, _i]
        n_s = params[7, _i]
        d_sf = params[8, _i]
        d_sr = params[9, _i]
        c_s = params[10, _i]
        k_t = params[12, _i]
        n_t = params[13, _i]
        d_tf = params[14, _i]
        d_tr = params[15, _i]
        a = params[17, _i]
        b = params[18, _i]
        track = params[19, _i]
        x_d = params[21, _i]
        y_d = params[22, _i]
        z__eq = equilibrium[0, _i]
        theta__eq = equilibrium[1, _i]
        phi__eq = equilibrium[2, _i]
        z_fl__eq = equilibrium[3, _i]
        z_fr__eq = equilibrium[4, _i]
        z_rl__eq = equilibrium[5, _i]
        z_rr__eq = equilibrium[6, _i]
        _c0 = math.cos(phi__eq)
        _c1 = _c0**2
        _c2 = I_pitch*_c1
        _c3 = math.sin(phi__eq)
        _c4 = _c3**2
        _c5 = I_yaw*_c4
        _c6 = _c2 + _c5
        _c7 = 4*c_s
        _c8 = math.cos(theta__eq)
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
        _c24 = math.sin(theta__eq)
        _c25 = _c24**2
        _c26 = _c25*_c4
        _c27 = track**2
        _c28 = _c27*c_s
        _c29 = _c26*_c28
        _c31 = _c24*_c3
        _c32 = _c0*_c8
        _c36 = (1/2)*track
        _c37 = _c31*_c36
        _c44 = _c1*_c27
        _c45 = _c19*_c44
        _c46 = _c32*_c36
        _c50 = 1/d_tf
        _c51 = -_c50*z_fl__eq + 1
        _c58 = -_c50*z_fr__eq + 1
        _c63 = 1/d_tr
        _c64 = -_c63*z_rl__eq + 1
        _c70 = -_c63*z_rr__eq + 1
        _c75 = 1/d_sr
        _c76 = _c3*_c8
        _c77 = _c36*_c75
        _c78 = _c76*_c77
        _c79 = _c75*b
        _c80 = _c24*_c79 - _c75*z__eq + 1
        _c81 = _c75*z_rl__eq - _c78 + _c80
        _c82 = n_s - 1
        _c83 = ((abs(_c81) ** (_c82)) if (_c81) > 0 else 0.0)
        _c84 = _c83*k_sr
        _c85 = _c75*z_rr__eq + _c78 + _c80
        _c86 = ((abs(_c85) ** (_c82)) if (_c85) > 0 else 0.0)
        _c87 = _c86*k_sr
        _c88 = 1/d_sf
        _c89 = _c88*z__eq
        _c90 = _c88*a
        _c91 = _c24*_c90
        _c92 = _c36*_c88
        _c93 = _c76*_c92
        _c94 = _c88*z_fl__eq - _c89 - _c91 - _c93 + 1
        _c95 = ((abs(_c94) ** (_c82)) if (_c94) > 0 else 0.0)
        _c96 = _c95*k_sf
        _c97 = _c88*z_fr__eq - _c89 - _c91 + _c93 + 1
        _c98 = ((abs(_c97) ** (_c82)) if (_c97) > 0 else 0.0)
        _c99 = _c98*k_sf
        _c119 = _c17*_c18
        _c120 = _c119*_c96
        _c121 = _c119*_c99
        _c122 = _c18*_c22
        _c123 = _c122*_c84
        _c124 = _c122*_c87
        _c125 = (1/4)*_c96
        _c126 = _c26*_c27
        _c128 = ((abs(_c94) ** (n_s)) if (_c94) > 0 else 0.0)
        _c129 = 1/n_s
        _c130 = d_sf*k_sf
        _c131 = _c129*_c130
        _c132 = _c128*_c131
        _c134 = ((abs(_c97) ** (n_s)) if (_c97) > 0 else 0.0)
        _c135 = _c131*_c134
        _c136 = ((abs(_c81) ** (n_s)) if (_c81) > 0 else 0.0)
        _c137 = d_sr*k_sr
        _c138 = _c129*_c137
        _c139 = _c136*_c138
        _c142 = ((abs(_c85) ** (n_s)) if (_c85) > 0 else 0.0)
        _c143 = _c138*_c142
        _c145 = _c31*track
        _c151 = _c0*_c24
        _c154 = _c18*_c36
        _c155 = _c0*b
        _c157 = _c18*a
        _c158 = _c0*_c157
        _c159 = _c158*_c99
        _c161 = (1/4)*_c27
        _c165 = _c125*_c27
        _c173 = _c18*_c44
        _c174 = _c125*_c173
        _c175 = (1/4)*_c173
        _c176 = _c175*_c99
        _c177 = _c175*_c84
        _c178 = _c175*_c87
        _c182 = n_t - 1
        _c183 = k_t*((abs(_c51) ** (_c182)) if (_c51) > 0 else 0.0)
        _c184 = -_c183
        _c187 = k_t*((abs(_c58) ** (_c182)) if (_c58) > 0 else 0.0)
        _c188 = -_c187
        _c191 = k_t*((abs(_c64) ** (_c182)) if (_c64) > 0 else 0.0)
        _c192 = -_c191
        _c195 = k_t*((abs(_c70) ** (_c182)) if (_c70) > 0 else 0.0)
        _c196 = -_c195
        _c199 = -_c37
        _c200 = _c199 + _c9
        _c201 = _c37 + _c9
        _c202 = -_c12 - _c37
        _c203 = -_c12 - _c199
        _c204 = -_c46
        _c213 = 1/m_s
        _c214 = _c213*_c84
        _c215 = _c213*_c87
        _c216 = _c213*_c96
        _c217 = _c213*_c99
        _c218 = _c214 + _c215 + _c216 + _c217
        _c219 = -_c218
        _c220 = _c216*_c9
        _c221 = _c217*_c9
        _c222 = _c215*_c37
        _c223 = _c217*_c37
        _c224 = (1/2)*_c213*_c24*_c3*_c83*k_sr*track + (1/2)*_c213*_c24*_c3*_c95*k_sf*track + _c213*_c8*_c83*b*k_sr + _c213*_c8*_c86*b*k_sr - _c220 - _c221 - _c222 - _c223
        _c225 = -1/2*_c0*_c213*_c8*_c86*k_sr*track - 1/2*_c0*_c213*_c8*_c98*k_sf*track + _c214*_c46 + _c216*_c46
        _c226 = -_c225
        _c227 = _c213*_c7
        _c228 = -_c227
        _c229 = _c213*c_s
        _c230 = 2*_c229
        _c231 = _c230*_c9
        _c232 = 2*_c213*_c8*b*c_s - _c231
        _c233 = 1/_c6
        _c234 = _c12*_c233
        _c235 = _c234*_c84
        _c236 = _c234*_c87
        _c237 = 2*_c2
        _c238 = 2*_c5
        _c239 = 1/(_c237 + _c238)
        _c240 = _c239*track
        _c241 = _c240*_c31
        _c242 = _c241*_c87
        _c243 = _c241*_c84
        _c244 = _c233*_c9
        _c245 = _c244*_c96
        _c246 = _c241*_c96
        _c248 = _c244*_c99
        _c249 = _c241*_c99
        _c252 = _c128*_c130
        _c253 = 1/(_c2*n_s + _c5*n_s)
        _c255 = _c130*_c134
        _c256 = _c123*_c233
        _c257 = _c124*_c233
        _c258 = _c120*_c233
        _c259 = _c121*_c233
        _c260 = _c136*_c137
        _c261 = 1/(_c237*n_s + _c238*n_s)
        _c262 = _c261*track
        _c264 = 1/(4*_c2 + 4*_c5)
        _c265 = _c126*_c264
        _c266 = _c265*_c84
        _c267 = _c265*_c87
        _c268 = _c265*_c96
        _c269 = _c265*_c99
        _c271 = _c137*_c142
        _c272 = _c151*_c262
        _c273 = _c255*_c262
        _c274 = _c260*_c272
        _c275 = _c155*_c84
        _c276 = _c18*_c240
        _c277 = _c275*_c276
        _c278 = _c252*_c272
        _c279 = _c159*_c240
        _c281 = _c240*_c96
        _c282 = _c264*_c27
        _c284 = _c282*_c96
        _c289 = _c21*_c233
        _c290 = _c23*_c233
        _c291 = _c233*_c29
        _c294 = _c10*_c233
        _c295 = _c241*c_s
        _c299 = _c13*_c233
        _c302 = 1/I_roll
        _c309 = _c302*_c36
        _c311 = _c154*_c302
        _c312 = _c36*_c96
        _c315 = _c177*_c302
        _c316 = _c178*_c302
        _c317 = _c174*_c302
        _c318 = _c176*_c302
        _c321 = _c302*_c45
        _c402 = _c233*x_d
        _c403 = _c402*b
        _c404 = _c18*_c403
        _c405 = _c404*_c87
        _c406 = _c26*y_d
        _c407 = _c240*_c406
        _c408 = _c407*_c87
        _c409 = _c1*y_d
        _c410 = _c311*_c409
        _c411 = _c410*_c87
        _c412 = _c8*x_d
        _c413 = _c242*_c412
        _c414 = _c31*y_d
        _c415 = _c236*_c414
        _c416 = _c157*_c402
        _c417 = _c416*_c96
        _c418 = -_c245*_c414 - _c246*_c412 + _c407*_c96 + _c410*_c96 + _c417
        _c419 = _c416*_c99
        _c420 = -_c248*_c414 + _c249*_c412 - _c407*_c99 - _c410*_c99 + _c419
        _c421 = _c404*_c84
        _c422 = _c235*_c414 - _c243*_c412 + _c407*_c84 + _c410*_c84 - _c421
        _c423 = -_c218 + _c405 + _c408 + _c411 - _c413 - _c415 - _c418 - _c420 - _c422
        _c424 = _c8**3
        _c425 = _c302*_c424
        _c426 = _c36*_c409*_c425
        _c427 = _c426*b
        _c428 = _c309*_c409
        _c429 = _c24*_c8
        _c430 = _c428*_c429
        _c431 = _c260*x_d
        _c432 = _c24*_c253
        _c433 = _c12*_c432
        _c434 = _c271*x_d
        _c435 = _c402*_c424
        _c436 = _c22*_c435
        _c437 = _c432*_c9*x_d
        _c438 = _c17*_c435
        _c439 = _c252*y_d
        _c440 = _c25*_c3
        _c441 = _c253*_c440
        _c442 = _c441*a
        _c443 = _c260*y_d
        _c444 = _c441*b
        _c445 = _c271*y_d
        _c446 = _c18*_c3
        _c447 = _c262*_c446
        _c448 = _c446*x_d
        _c449 = _c406*track
        _c450 = _c4*_c429
        _c451 = _c262*_c450
        _c452 = _c24**3*_c3**3
        _c453 = _c452*y_d
        _c454 = _c282*_c453
        _c455 = _c273*y_d
        _c456 = _c12*_c214 + _c12*_c215 - _c132*_c430 + _c135*_c430 - _c139*_c430 + _c143*_c430 + _c145*_c405 + _c145*_c417 - _c145*_c419 - _c145*_c421 + _c214*_c37 + _c216*_c37 - _c220 - _c221 - _c222 - _c223 + _c235*_c449 - _c236*_c449 - _c245*_c449 + _c248*_c449 - _c252*_c262*_c448 - _c252*_c437 - _c255*_c437 + _c255*_c442*y_d + _c256*_c414 + _c257*_c414 + _c258*_c414 + _c259*_c414 + _c262*_c439*_c450 - _c266*_c412 - _c267*_c412 - _c268*_c412 - _c269*_c412 + _c273*_c448 + _c284*_c453 - _c312*_c409*_c425*a + _c315*_c414 + _c316*_c414 + _c317*_c414 + _c318*_c414 + _c426*_c99*a + _c427*_c84 - _c427*_c87 + _c431*_c433 - _c431*_c447 + _c433*_c434 + _c434*_c447 - _c436*_c84 - _c436*_c87 - _c438*_c96 - _c438*_c99 + _c439*_c442 - _c443*_c444 + _c443*_c451 - _c444*_c445 - _c445*_c451 - _c450*_c455 + _c454*_c84 + _c454*_c87 + _c454*_c99
        _c457 = _c0**3*_c425
        _c458 = _c457*y_d
        _c459 = _c161*_c458
        _c460 = a*x_d
        _c461 = b*x_d
        _c462 = _c0*_c440
        _c463 = _c32*y_d
        _c464 = _c0*_c3*_c311*y_d
        _c465 = _c0*_c128*_c25*_c261*_c3*d_sf*k_sf*track*y_d + (1/2)*_c0*_c129*_c134*_c18*_c3*_c302*d_sf*k_sf*track*y_d + (1/2)*_c0*_c129*_c142*_c18*_c3*_c302*d_sr*k_sr*track*y_d + _c0*_c134*_c24*_c261*_c8*d_sf*k_sf*track*x_d + _c0*_c136*_c25*_c261*_c3*d_sr*k_sr*track*y_d + _c0*_c142*_c24*_c261*_c8*d_sr*k_sr*track*x_d + _c0*_c18*_c239*_c24*_c3*_c86*b*k_sr*track*y_d + _c0*_c18*_c239*_c24*_c3*_c95*a*k_sf*track*y_d + _c0*_c18*_c24*_c264*_c27*_c3*_c83*k_sr*x_d + _c0*_c18*_c24*_c264*_c27*_c3*_c86*k_sr*x_d + _c0*_c18*_c24*_c264*_c27*_c3*_c95*k_sf*x_d + _c0*_c18*_c24*_c264*_c27*_c3*_c98*k_sf*x_d + _c0*_c239*_c424*_c83*b*k_sr*track*x_d + _c0*_c239*_c424*_c98*a*k_sf*track*x_d - _c0*_c240*_c424*_c461*_c87 - _c0*_c281*_c424*_c460 - _c132*_c464 - _c139*_c464 - _c165*_c458 - _c225 - _c262*_c445*_c462 - _c266*_c463 - _c267*_c463 - _c268*_c463 - _c269*_c463 - _c274*_c412 - _c277*_c414 - _c278*_c412 - _c279*_c414 - _c455*_c462 - _c459*_c84 - _c459*_c87 - _c459*_c99
        _c466 = _c216 + _c418
        _c467 = _c217 + _c420
        _c468 = _c214 + _c422
        _c469 = _c215 - _c405 - _c408 - _c411 + _c413 + _c415
        _c470 = _c402*a
        _c471 = -_c14*_c233*_c414 + 2*_c18*_c233*b*c_s*x_d - _c20*_c470 - _c227 + 2*_c233*_c24*_c3*_c8*a*c_s*y_d
        _c472 = 2*c_s
        _c473 = _c28*y_d
        _c474 = _c12*_c230 - _c231 + _c233*_c452*_c473 + _c289*_c414 + _c290*_c414 - _c291*_c412 + _c321*_c414 - _c436*_c472 - _c438*_c472
        _c475 = _c0*_c18*_c233*_c24*_c27*_c3*c_s*x_d - _c291*_c463 - _c457*_c473
        _c476 = _c19*_c470 + _c229 - _c294*_c414
        _c477 = _c407*c_s
        _c478 = _c19*_c428
        _c479 = _c295*_c412
        _c480 = _c477 + _c478 - _c479
        _c481 = _c476 + _c480
        _c482 = _c476 - _c477 - _c478 + _c479
        _c483 = _c19*_c403
        _c484 = _c229 + _c299*_c414 + _c480 - _c483
        _c485 = _c213*c_s + _c233*_c24*_c3*_c8*b*c_s*y_d - _c480 - _c483
        out[_i, 0, 0] = 1
        out[_i, 1, 1] = 1
        out[_i, 2, 2] = 1
        out[_i, 3, 0] = 1
        out[_i, 3, 1] = _c200
        out[_i, 3, 2] = _c46
        out[_i, 3, 3] = -1
        out[_i, 4, 3] = 1
        out[_i, 5, 3] = _c184
        out[_i, 6, 0] = 1
        out[_i, 6, 1] = _c201
        out[_i, 6, 2] = _c204
        out[_i, 6, 4] = -1
        out[_i, 7, 4] = 1
        out[_i, 8, 4] = _c188
        out[_i, 9, 0] = 1
        out[_i, 9, 1] = _c202
        out[_i, 9, 2] = _c46
        out[_i, 9, 5] = -1
        out[_i, 10, 5] = 1
        out[_i, 11, 5] = _c192
        out[_i, 12, 0] = 1
        out[_i, 12, 1] = _c203
        out[_i, 12, 2] = _c204
        out[_i, 12, 6] = -1
        out[_i, 13, 6] = 1
        out[_i, 14, 6] = _c196
        out[_i, 15, 0] = _c219
        out[_i, 15, 1] = _c224
        out[_i, 15, 2] = _c226
        out[_i, 15, 3] = _c216
        out[_i, 15, 4] = _c217
        out[_i, 15, 5] = _c214
        out[_i, 15, 6] = _c215
        out[_i, 15, 7] = _c228
        out[_i, 15, 8] = _c232
        out[_i, 15, 10] = _c229
        out[_i, 15, 11] = _c229
        out[_i, 15, 12] = _c229
        out[_i, 15, 13] = _c229
        out[_i, 16, 0] = _c423
        out[_i, 16, 1] = _c456
        out[_i, 16, 2] = _c465
        out[_i, 16, 3] = _c466
        out[_i, 16, 4] = _c467
        out[_i, 16, 5] = _c468
        out[_i, 16, 6] = _c469
        out[_i, 16, 7] = _c471
        out[_i, 16, 8] = _c474
        out[_i, 16, 9] = _c475
        out[_i, 16, 10] = _c481
        out[_i, 16, 11] = _c482
        out[_i, 16, 12] = _c484
        out[_i, 16, 13] = _c485
        if fill:
            out[_i, 0, 1] = 0.0
            out[_i, 0, 2] = 0.0
            out[_i, 0, 3] = 0.0
            out[_i, 0, 4] = 0.0
            out[_i, 0, 5] = 0.0
            out[_i, 0, 6] = 0.0
            out[_i, 0, 7] = 0.0
            out[_i, 0, 8] = 0.0
            out[_i, 0, 9] = 0.0
            out[_i, 0, 10] = 0.0
            out[_i, 0, 11] = 0.0
            out[_i, 0, 12] = 0.0
            out[_i, 0, 13] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 2] = 0.0
            out[_i, 1, 3] = 0.0
            out[_i, 1, 4] = 0.0
            out[_i, 1, 5] = 0.0
            out[_i, 1, 6] = 0.0
            out[_i, 1, 7] = 0.0
            out[_i, 1, 8] = 0.0
            out[_i, 1, 9] = 0.0
            out[_i, 1, 10] = 0.0
            out[_i, 1, 11] = 0.0
            out[_i, 1, 12] = 0.0
            out[_i, 1, 13] = 0.0
            out[_i, 2, 0] = 0.0
            out[_i, 2, 1] = 0.0
            out[_i, 2, 3] = 0.0
            out[_i, 2, 4] = 0.0
            out[_i, 2, 5] = 0.0
            out[_i, 2, 6] = 0.0
            out[_i, 2, 7] = 0.0
            out[_i, 2, 8] = 0.0
            out[_i, 2, 9] = 0.0
            out[_i, 2, 10] = 0.0
            out[_i, 2, 11] = 0.0
            out[_i, 2, 12] = 0.0
            out[_i, 2, 13] = 0.0
            out[_i, 3, 4] = 0.0
            out[_i, 3, 5] = 0.0
            out[_i, 3, 6] = 0.0
            out[_i, 3, 7] = 0.0
            out[_i, 3, 8] = 0.0
            out[_i, 3, 9] = 0.0
            out[_i, 3, 10] = 0.0
            out[_i, 3, 11] = 0.0
            out[_i, 3, 12] = 0.0
            out[_i, 3, 13] = 0.0
            out[_i, 4, 0] = 0.0
            out[_i, 4, 1] = 0.0
            out[_i, 4, 2] = 0.0
            out[_i, 4, 4] = 0.0
            out[_i, 4, 5] = 0.0
            out[_i, 4, 6] = 0.0
            out[_i, 4, 7] = 0.0
            out[_i, 4, 8] = 0.0
            out[_i, 4, 9] = 0.0
            out[_i, 4, 10] = 0.0
            out[_i, 4, 11] = 0.0
            out[_i, 4, 12] = 0.0
            out[_i, 4, 13] = 0.0
            out[_i, 5, 0] = 0.0
            out[_i, 5, 1] = 0.0
            out[_i, 5, 2] = 0.0
            out[_i, 5, 4] = 0.0
            out[_i, 5, 5] = 0.0
            out[_i, 5, 6] = 0.0
            out[_i, 5, 7] = 0.0
            out[_i, 5, 8] = 0.0
            out[_i, 5, 9] = 0.0
            out[_i, 5, 10] = 0.0
            out[_i, 5, 11] = 0.0
            out[_i, 5, 12] = 0.0
            out[_i, 5, 13] = 0.0
            out[_i, 6, 3] = 0.0
            out[_i, 6, 5] = 0.0
            out[_i, 6, 6] = 0.0
            out[_i, 6, 7] = 0.0
            out[_i, 6, 8] = 0.0
            out[_i, 6, 9] = 0.0
            out[_i, 6, 10] = 0.0
            out[_i, 6, 11] = 0.0
            out[_i, 6, 12] = 0.0
            out[_i, 6, 13] = 0.0
            out[_i, 7, 0] = 0.0
            out[_i, 7, 1] = 0.0
            out[_i, 7, 2] = 0.0
            out[_i, 7, 3] = 0.0
            out[_i, 7, 5] = 0.0
            out[_i, 7, 6] = 0.0
            out[_i, 7, 7] = 0.0
            out[_i, 7, 8] = 0.0
            out[_i, 7, 9] = 0.0
            out[_i, 7, 10] = 0.0
            out[_i, 7, 11] = 0.0
            out[_i, 7, 12] = 0.0
            out[_i, 7, 13] = 0.0
            out[_i, 8, 0] = 0.0
            out[_i, 8, 1] = 0.0
            out[_i, 8, 2] = 0.0
            out[_i, 8, 3] = 0.0
            out[_i, 8, 5] = 0.0
            out[_i, 8, 6] = 0.0
            out[_i, 8, 7] = 0.0
            out[_i, 8, 8] = 0.0
            out[_i, 8, 9] = 0.0
            out[_i, 8, 10] = 0.0
            out[_i, 8, 11] = 0.0
            out[_i, 8, 12] = 0.0
            out[_i, 8, 13] = 0.0
            out[_i, 9, 3] = 0.0
            out[_i, 9, 4] = 0.0
            out[_i, 9, 6] = 0.0
            out[_i, 9, 7] = 0.0
            out[_i, 9, 8] = 0.0
            out[_i, 9, 9] = 0.0
            out[_i, 9, 10] = 0.0
            out[_i, 9, 11] = 0.0
            out[_i, 9, 12] = 0.0
            out[_i, 9, 13] = 0.0
            out[_i, 10, 0] = 0.0
            out[_i, 10, 1] = 0.0
            out[_i, 10, 2] = 0.0
            out[_i, 10, 3] = 0.0
            out[_i, 10, 4] = 0.0
            out[_i, 10, 6] = 0.0
            out[_i, 10, 7] = 0.0
            out[_i, 10, 8] = 0.0
            out[_i, 10, 9] = 0.0
            out[_i, 10, 10] = 0.0
            out[_i, 10, 11] = 0.0
            out[_i, 10, 12] = 0.0
            out[_i, 10, 13] = 0.0
            out[_i, 11, 0] = 0.0
            out[_i, 11, 1] = 0.0
            out[_i, 11, 2] = 0.0
            out[_i, 11, 3] = 0.0
            out[_i, 11, 4] = 0.0
            out[_i, 11, 6] = 0.0
            out[_i, 11, 7] = 0.0
            out[_i, 11, 8] = 0.0
            out[_i, 11, 9] = 0.0
            out[_i, 11, 10] = 0.0
            out[_i, 11, 11] = 0.0
            out[_i, 11, 12] = 0.0
            out[_i, 11, 13] = 0.0
            out[_i, 12, 3] = 0.0
            out[_i, 12, 4] = 0.0
            out[_i, 12, 5] = 0.0
            out[_i, 12, 7] = 0.0
            out[_i, 12, 8] = 0.0
            out[_i, 12, 9] = 0.0
            out[_i, 12, 10] = 0.0
            out[_i, 12, 11] = 0.0
            out[_i, 12, 12] = 0.0
            out[_i, 12, 13] = 0.0
            out[_i, 13, 0] = 0.0
            out[_i, 13, 1] = 0.0
            out[_i, 13, 2] = 0.0
            out[_i, 13, 3] = 0.0
            out[_i, 13, 4] = 0.0
            out[_i, 13, 5] = 0.0
            out[_i, 13, 7] = 0.0
            out[_i, 13, 8] = 0.0
            out[_i, 13, 9] = 0.0
            out[_i, 13, 10] = 0.0
            out[_i, 13, 11] = 0.0
            out[_i, 13, 12] = 0.0
            out[_i, 13, 13] = 0.0
            out[_i, 14, 0] = 0.0
            out[_i, 14, 1] = 0.0
            out[_i, 14, 2] = 0.0
            out[_i, 14, 3] = 0.0
            out[_i, 14, 4] = 0.0
            out[_i, 14, 5] = 0.0
            out[_i, 14, 7] = 0.0
            out[_i, 14, 8] = 0.0
            out[_i, 14, 9] = 0.0
            out[_i, 14, 10] = 0.0
            out[_i, 14, 11] = 0.0
            out[_i, 14, 12] = 0.0
            out[_i, 14, 13] = 0.0
            out[_i, 15, 9] = 0.0


def feedthrough_matrix_kernel(params, equilibrium, out, fill):
    """Design by design, feedthrough_matrix of params[:, i] (and equilibrium[:, i]) into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row
    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest
    (none where the operating point is in closed form); with fill every entry of out is
    written, the zeros too, and without it only the others (out is zero-filled).
    """
    for _i in range(params.shape[1]):
        m_s = params[0, _i]
        I_roll = params[1, _i]
        I_pitch = params[2, _i]
        I_yaw = params[3, _i]
        m_u = params[4, _i]
        c_s = params[10, _i]
        k_t = params[12, _i]
        n_t = params[13, _i]
        d_tf = params[14, _i]
        d_tr = params[15, _i]
        c_t = params[16, _i]
        a = params[17, _i]
        b = params[18, _i]
        track = params[19, _i]
        x_d = params[21, _i]
        y_d = params[22, _i]
        theta__eq = equilibrium[1, _i]
        phi__eq = equilibrium[2, _i]
        z_fl__eq = equilibrium[3, _i]
        z_fr__eq = equilibrium[4, _i]
        z_rl__eq = equilibrium[5, _i]
        z_rr__eq = equilibrium[6, _i]
        _c0 = math.cos(phi__eq)
        _c1 = _c0**2
        _c2 = I_pitch*_c1
        _c3 = math.sin(phi__eq)
        _c4 = _c3**2
        _c5 = I_yaw*_c4
        _c6 = _c2 + _c5
        _c8 = math.cos(theta__eq)
        _c9 = _c8*a
        _c10 = _c9*c_s
        _c12 = _c8*b
        _c13 = _c12*c_s
        _c18 = _c8**2
        _c19 = _c18*c_s
        _c24 = math.sin(theta__eq)
        _c25 = _c24**2
        _c26 = _c25*_c4
        _c31 = _c24*_c3
        _c36 = (1/2)*track
        _c50 = 1/d_tf
        _c51 = -_c50*z_fl__eq + 1
        _c52 = k_t/n_t
        _c53 = _c52*d_tf
        _c54 = _c53*((abs(_c51) ** (n_t)) if (_c51) > 0 else 0.0)
        _c55 = (_c54 > 0) and (d_tf - z_fl__eq > 0)
        _c58 = -_c50*z_fr__eq + 1
        _c59 = _c53*((abs(_c58) ** (n_t)) if (_c58) > 0 else 0.0)
        _c60 = (_c59 > 0) and (d_tf - z_fr__eq > 0)
        _c63 = 1/d_tr
        _c64 = -_c63*z_rl__eq + 1
        _c65 = _c52*d_tr
        _c66 = _c65*((abs(_c64) ** (n_t)) if (_c64) > 0 else 0.0)
        _c67 = (_c66 > 0) and (d_tr - z_rl__eq > 0)
        _c70 = -_c63*z_rr__eq + 1
        _c71 = _c65*((abs(_c70) ** (n_t)) if (_c70) > 0 else 0.0)
        _c72 = (_c71 > 0) and (d_tr - z_rr__eq > 0)
        _c145 = _c31*track
        _c154 = _c18*_c36
        _c157 = _c18*a
        _c182 = n_t - 1
        _c183 = k_t*((abs(_c51) ** (_c182)) if (_c51) > 0 else 0.0)
        _c187 = k_t*((abs(_c58) ** (_c182)) if (_c58) > 0 else 0.0)
        _c191 = k_t*((abs(_c64) ** (_c182)) if (_c64) > 0 else 0.0)
        _c195 = k_t*((abs(_c70) ** (_c182)) if (_c70) > 0 else 0.0)
        _c209 = ((c_t) if _c55 else (0))
        _c210 = ((c_t) if _c60 else (0))
        _c211 = ((c_t) if _c67 else (0))
        _c212 = ((c_t) if _c72 else (0))
        _c213 = 1/m_s
        _c229 = _c213*c_s
        _c233 = 1/_c6
        _c234 = _c12*_c233
        _c237 = 2*_c2
        _c238 = 2*_c5
        _c239 = 1/(_c237 + _c238)
        _c240 = _c239*track
        _c241 = _c240*_c31
        _c244 = _c233*_c9
        _c302 = 1/I_roll
        _c311 = _c154*_c302
        _c325 = 1/m_u
        _c330 = _c325*c_s
        _c357 = _c209*_c325
        _c358 = _c210*_c325
        _c359 = _c211*_c325
        _c360 = _c212*_c325
        _c361 = _c229*_c357
        _c362 = _c229*_c358
        _c363 = _c229*_c359
        _c364 = _c229*_c360
        _c365 = 1/(_c2*m_u + _c5*m_u)
        _c366 = _c10*_c365
        _c367 = _c209*_c366
        _c368 = 1/(_c237*m_u + _c238*m_u)
        _c369 = _c368*c_s
        _c370 = _c145*_c369
        _c371 = _c209*_c370
        _c373 = _c210*_c366
        _c374 = _c210*_c370
        _c376 = _c13*_c365
        _c377 = _c211*_c376
        _c378 = _c211*_c370
        _c402 = _c233*x_d
        _c403 = _c402*b
        _c404 = _c18*_c403
        _c406 = _c26*y_d
        _c407 = _c240*_c406
        _c409 = _c1*y_d
        _c410 = _c311*_c409
        _c412 = _c8*x_d
        _c414 = _c31*y_d
        _c416 = _c157*_c402
        _c449 = _c406*track
        _c460 = a*x_d
        _c461 = b*x_d
        _c486 = _c330*_c410
        _c487 = _c19*_c365
        _c488 = _c460*_c487
        _c489 = _c369*_c449
        _c490 = _c209*_c486 + _c209*_c488 + _c209*_c489 + _c361 - _c367*_c414 - _c371*_c412
        _c491 = -_c210*_c486 + _c210*_c488 - _c210*_c489 + _c362 - _c373*_c414 + _c374*_c412
        _c492 = _c461*_c487
        _c493 = _c211*_c486 + _c211*_c489 - _c211*_c492 + _c363 + _c377*_c414 - _c378*_c412
        _c494 = _c212*_c213*_c325*c_s + _c212*_c24*_c3*_c365*_c8*b*c_s*y_d + _c212*_c24*_c3*_c368*_c8*c_s*track*x_d - _c212*_c486 - _c212*_c489 - _c212*_c492
        _c495 = _c213 - _c244*_c414 + _c416
        _c496 = _c241*_c412
        _c497 = _c407 + _c410 - _c496
        _c498 = _c495 + _c497
        _c499 = -_c407 - _c410 + _c495 + _c496
        _c500 = _c213 + _c234*_c414 - _c404 + _c497
        _c501 = _c213 + _c233*_c24*_c3*_c8*b*y_d - _c404 - _c497
        out[_i, 4, 0] = -1
        out[_i, 5, 0] = _c183
        out[_i, 7, 1] = -1
        out[_i, 8, 1] = _c187
        out[_i, 10, 2] = -1
        out[_i, 11, 2] = _c191
        out[_i, 13, 3] = -1
        out[_i, 14, 3] = _c195
        out[_i, 15, 0] = _c361
        out[_i, 15, 1] = _c362
        out[_i, 15, 2] = _c363
        out[_i, 15, 3] = _c364
        out[_i, 15, 4] = _c213
        out[_i, 15, 5] = _c213
        out[_i, 15, 6] = _c213
        out[_i, 15, 7] = _c213
        out[_i, 16, 0] = _c490
        out[_i, 16, 1] = _c491
        out[_i, 16, 2] = _c493
        out[_i, 16, 3] = _c494
        out[_i, 16, 4] = _c498
        out[_i, 16, 5] = _c499
        out[_i, 16, 6] = _c500
        out[_i, 16, 7] = _c501
        if fill:
            out[_i, 0, 0] = 0.0
            out[_i, 0, 1] = 0.0
            out[_i, 0, 2] = 0.0
            out[_i, 0, 3] = 0.0
            out[_i, 0, 4] = 0.0
            out[_i, 0, 5] = 0.0
            out[_i, 0, 6] = 0.0
            out[_i, 0, 7] = 0.0
            out[_i, 1, 0] = 0.0
            out[_i, 1, 1] = 0.0
            out[_i, 1, 2] = 0.0
            out[_i, 1, 3] = 0.0
            out[_i, 1, 4] = 0.0
            out[_i, 1, 5] = 0.0
            out[_i, 1, 6] = 0.0
            out[_i, 1, 7] = 0.0
            out[_i, 2, 0] = 0.0
            out[_i, 2, 1] = 0.0
            out[_i, 2, 2] = 0.0
            out[_i, 2, 3] = 0.0
            out[_i, 2, 4] = 0.0
            out[_i, 2, 5] = 0.0
            out[_i, 2, 6] = 0.0
            out[_i, 2, 7] = 0.0
            out[_i, 3, 0] = 0.0
            out[_i, 3, 1] = 0.0
            out[_i, 3, 2] = 0.0
            out[_i, 3, 3] = 0.0
            out[_i, 3, 4] = 0.0
            out[_i, 3, 5] = 0.0
            out[_i, 3, 6] = 0.0
            out[_i, 3, 7] = 0.0
            out[_i, 4, 1] = 0.0
            out[_i, 4, 2] = 0.0
            out[_i, 4, 3] = 0.0
            out[_i, 4, 4] = 0.0
            out[_i, 4, 5] = 0.0
            out[_i, 4, 6] = 0.0
            out[_i, 4, 7] = 0.0
            out[_i, 5, 1] = 0.0
            out[_i, 5, 2] = 0.0
            out[_i, 5, 3] = 0.0
            out[_i, 5, 4] = 0.0
            out[_i, 5, 5] = 0.0
            out[_i, 5, 6] = 0.0
            out[_i, 5, 7] = 0.0
            out[_i, 6, 0] = 0.0
            out[_i, 6, 1] = 0.0
            out[_i, 6, 2] = 0.0
            out[_i, 6, 3] = 0.0
            out[_i, 6, 4] = 0.0
            out[_i, 6, 5] = 0.0
            out[_i, 6, 6] = 0.0
            out[_i, 6, 7] = 0.0
            out[_i, 7, 0] = 0.0
            out[_i, 7, 2] = 0.0
            out[_i, 7, 3] = 0.0
            out[_i, 7, 4] = 0.0
            out[_i, 7, 5] = 0.0
            out[_i, 7, 6] = 0.0
            out[_i, 7, 7] = 0.0
            out[_i, 8, 0] = 0.0
            out[_i, 8, 2] = 0.0
            out[_i, 8, 3] = 0.0
            out[_i, 8, 4] = 0.0
            out[_i, 8, 5] = 0.0
            out[_i, 8, 6] = 0.0
            out[_i, 8, 7] = 0.0
            out[_i, 9, 0] = 0.0
            out[_i, 9, 1] = 0.0
            out[_i, 9, 2] = 0.0
            out[_i, 9, 3] = 0.0
            out[_i, 9, 4] = 0.0
            out[_i, 9, 5] = 0.0
            out[_i, 9, 6] = 0.0
            out[_i, 9, 7] = 0.0
            out[_i, 10, 0] = 0.0
            out[_i, 10, 1] = 0.0
            out[_i, 10, 3] = 0.0
            out[_i, 10, 4] = 0.0
            out[_i, 10, 5] = 0.0
            out[_i, 10, 6] = 0.0
            out[_i, 10, 7] = 0.0
            out[_i, 11, 0] = 0.0
            out[_i, 11, 1] = 0.0
            out[_i, 11, 3] = 0.0
            out[_i, 11, 4] = 0.0
            out[_i, 11, 5] = 0.0
            out[_i, 11, 6] = 0.0
            out[_i, 11, 7] = 0.0
            out[_i, 12, 0] = 0.0
            out[_i, 12, 1] = 0.0
            out[_i, 12, 2] = 0.0
            out[_i, 12, 3] = 0.0
            out[_i, 12, 4] = 0.0
            out[_i, 12, 5] = 0.0
            out[_i, 12, 6] = 0.0
            out[_i, 12, 7] = 0.0
            out[_i, 13, 0] = 0.0
            out[_i, 13, 1] = 0.0
            out[_i, 13, 2] = 0.0
            out[_i, 13, 4] = 0.0
            out[_i, 13, 5] = 0.0
            out[_i, 13, 6] = 0.0
            out[_i, 13, 7] = 0.0
            out[_i, 14, 0] = 0.0
            out[_i, 14, 1] = 0.0
            out[_i, 14, 2] = 0.0
            out[_i, 14, 4] = 0.0
            out[_i, 14, 5] = 0.0
            out[_i, 14, 6] = 0.0
            out[_i, 14, 7] = 0.0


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
