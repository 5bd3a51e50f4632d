# symveh-generated: written by `symveh generate` from full_car.py; do not edit by hand.
# model-sha256: 13800f2ca6cf1da4ac8cc20456941f1a959377e97e45576117f767b02d99a2a6
# sympy-version: 1.14.0
# symveh-version: 0.1.0
# body-sha256: f563fd9210d9542b9fcd6e11ea87455f9f49f9472ec208e75e77ed0f5db3b219
"""Generated numeric code for the model 'full_car': Full car 7-DOF ride model: heave, pitch, roll and four wheels.

Plain numpy, vectorized over parameter arrays: every argument broadcasts,
and every matrix comes back with its axes last, shape (..., rows, cols).
"""

import math

import numpy

MODEL = 'full_car'
PARAMETERS = ('m_s', 'I_roll', 'I_pitch', 'm_u', 'k_sf', 'k_sr', 'c_s', 'k_t', 'c_t', 'a', 'b', 'track', 'x_d', 'y_d', 'k_arb_f', 'k_arb_r')
UNITS = {'m_s': 'kg', 'I_roll': 'kg*m**2', 'I_pitch': 'kg*m**2', 'm_u': 'kg', 'k_sf': 'N/m', 'k_sr': 'N/m', 'c_s': 'N*s/m', 'k_t': 'N/m', 'c_t': 'N*s/m', 'a': 'm', 'b': 'm', 'track': 'm', 'x_d': 'm', 'y_d': 'm', 'k_arb_f': 'N/m', 'k_arb_r': 'N/m'}
DEFAULTS = {'m_s': 1500.0, 'I_roll': 460.0, 'I_pitch': 2160.0, 'm_u': 59.0, 'k_sf': 35000.0, 'k_sr': 38000.0, 'c_s': 1000.0, 'k_t': 190000.0, 'c_t': 10.0, 'a': 1.4, 'b': 1.7, 'track': 3.0, 'x_d': 0.3, 'y_d': 0.4, 'k_arb_f': 0.0, 'k_arb_r': 0.0}
COORDINATES = ('z', 'theta', 'phi', 'z_fl', 'z_fr', 'z_rl', 'z_rr')
INPUTS = ('r_fl', 'r_fr', 'r_rl', 'r_rr', 'u_fl', 'u_fr', 'u_rl', 'u_rr')
OUTPUTS = ('z', 'theta', 'phi', 'body_fl', 'travel_fl', 'tyre_fl', 'body_fr', 'travel_fr', 'tyre_fr', 'body_rl', 'travel_rl', 'tyre_rl', 'body_rr', 'travel_rr', 'tyre_rr', 'body_acceleration', 'seat_acceleration')
INTERNAL_STATES = ()
STATES = ('z', 'theta', 'phi', 'z_fl', 'z_fr', 'z_rl', 'z_rr', 'z_dot', 'theta_dot', 'phi_dot', 'p_z_fl', 'p_z_fr', 'p_z_rl', 'p_z_rr')
NONLINEAR_STATES = ('z', 'theta', 'phi', 'z_fl', 'z_fr', 'z_rl', 'z_rr', 'z_dot', 'theta_dot', 'phi_dot', 'z_fl_dot', 'z_fr_dot', 'z_rl_dot', 'z_rr_dot')
FORMS = 'agree'
FORMS_DETAIL = 'Newton and Lagrange forms agree for every coordinate.'
_Z_PATTERN = ((1, 1, 0, 1, 1, 1, 1), (1, 1, 0, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1), (1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 0, 0, 1, 1), (1, 1, 1, 0, 0, 1, 1))
_R_PATTERN = ((0, 0, 0, 0, 1, 1, 1, 1), (0, 0, 0, 0, 1, 1, 1, 1), (0, 0, 0, 0, 1, 1, 1, 1), (1, 0, 0, 0, 1, 0, 0, 0), (0, 1, 0, 0, 0, 1, 0, 0), (0, 0, 1, 0, 0, 0, 1, 0), (0, 0, 0, 1, 0, 0, 0, 1))
_C_PATTERN = ((1, 0, 0, 0, 0, 0, 0), (0, 1, 0, 0, 0, 0, 0), (0, 0, 1, 0, 0, 0, 0), (1, 1, 1, 0, 0, 0, 0), (1, 1, 1, 1, 0, 0, 0), (0, 0, 0, 1, 0, 0, 0), (1, 1, 1, 0, 0, 0, 0), (1, 1, 1, 0, 1, 0, 0), (0, 0, 0, 0, 1, 0, 0), (1, 1, 1, 0, 0, 0, 0), (1, 1, 1, 0, 0, 1, 0), (0, 0, 0, 0, 0, 1, 0), (1, 1, 1, 0, 0, 0, 0), (1, 1, 1, 0, 0, 0, 1), (0, 0, 0, 0, 0, 0, 1), (1, 0, 0, 0, 0, 0, 0), (1, 1, 1, 0, 0, 0, 0))
_D_PATTERN = ((0, 0, 0, 0, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0), (1, 0, 0, 0, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0), (0, 1, 0, 0, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0), (0, 0, 1, 0, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0), (0, 0, 0, 1, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0), (0, 0, 0, 0, 0, 0, 0, 0))
_DEN_MASK = (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)
_NUM_MASK = (((0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1), (0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1)), ((1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0)), ((1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0), (1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0)))
NUM_DEGREE = ((12, 12, 12, 12, 12, 12, 12, 12), (12, 12, 12, 12, 12, 12, 12, 12), (12, 12, 12, 12, 12, 12, 12, 12), (12, 12, 12, 12, 12, 12, 12, 12), (13, 12, 12, 12, 12, 12, 12, 12), (14, 11, 11, 11, 12, 11, 11, 11), (12, 12, 12, 12, 12, 12, 12, 12), (12, 13, 12, 12, 12, 12, 12, 12), (11, 14, 11, 11, 11, 12, 11, 11), (12, 12, 12, 12, 12, 12, 12, 12), (12, 12, 13, 12, 12, 12, 12, 12), (11, 11, 14, 11, 11, 11, 12, 11), (12, 12, 12, 12, 12, 12, 12, 12), (12, 12, 12, 13, 12, 12, 12, 12), (11, 11, 11, 14, 11, 11, 11, 12), (14, 14, 14, 14, 14, 14, 14, 14), (14, 14, 14, 14, 14, 14, 14, 14))
OPERATING_POINT = 'closed form'



class EquilibriumError(RuntimeError):
    """No static equilibrium the model can rest in, for some parameter set."""

def mass_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Mass matrix M of the linear model.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 7, 7)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _M = numpy.zeros((49,) + shape)
    _M[0] = m_s
    _M[8] = I_pitch
    _M[16] = I_roll
    _M[24] = m_u
    _M[32] = m_u
    _M[40] = m_u
    _M[48] = m_u
    _M = numpy.moveaxis(_M.reshape((7, 7) + shape), (0, 1), (-2, -1))
    return _M


def damping_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Damping matrix C of the linear model.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 7, 7)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _c1 = a*c_s
    _c2 = 2*_c1
    _c3 = b*c_s
    _c4 = 2*_c3
    _c5 = _c2 - _c4
    _c6 = -c_s
    _c7 = a**2
    _c8 = 2*c_s
    _c9 = _c7*_c8
    _c10 = b**2
    _c11 = _c10*_c8
    _c13 = -_c1
    _c14 = track**2
    _c16 = (1/2)*track
    _c17 = _c16*c_s
    _c18 = -_c17
    _c19 = c_s + c_t
    _C = numpy.zeros((49,) + shape)
    numpy.multiply(4, c_s, out=_C[0:1])
    _C[1] = _c5
    _C[3] = _c6
    _C[4] = _c6
    _C[5] = _c6
    _C[6] = _c6
    _C[7] = _c5
    numpy.add(_c11, _c9, out=_C[8:9])
    _C[10] = _c13
    _C[11] = _c13
    _C[12] = _c3
    _C[13] = _c3
    numpy.multiply(_c14, c_s, out=_C[16:17])
    _C[17] = _c18
    _C[18] = _c17
    _C[19] = _c18
    _C[20] = _c17
    _C[21] = _c6
    _C[22] = _c13
    _C[23] = _c18
    _C[24] = _c19
    _C[28] = _c6
    _C[29] = _c13
    _C[30] = _c17
    _C[32] = _c19
    _C[35] = _c6
    _C[36] = _c3
    _C[37] = _c18
    _C[40] = _c19
    _C[42] = _c6
    _C[43] = _c3
    _C[44] = _c17
    _C[48] = _c19
    _C = numpy.moveaxis(_C.reshape((7, 7) + shape), (0, 1), (-2, -1))
    return _C


def stiffness_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Stiffness matrix K of the linear model.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    K : numpy.ndarray, shape (..., 7, 7)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _c7 = a**2
    _c10 = b**2
    _c14 = track**2
    _c16 = (1/2)*track
    _c20 = 2*k_sf
    _c21 = 2*k_sr
    _c23 = _c20*a
    _c24 = _c21*b
    _c25 = _c23 - _c24
    _c26 = -k_sf
    _c27 = -k_sr
    _c28 = _c20*_c7
    _c29 = _c10*_c21
    _c31 = a*k_sf
    _c32 = -_c31
    _c33 = b*k_sr
    _c34 = (1/2)*k_arb_f
    _c35 = _c14*_c34
    _c36 = (1/2)*k_arb_r
    _c37 = _c14*_c36
    _c38 = _c14*k_sf
    _c39 = (1/2)*_c38
    _c40 = _c14*k_sr
    _c41 = (1/2)*_c40
    _c43 = _c34*track
    _c44 = _c16*k_sf
    _c45 = _c43 + _c44
    _c46 = -_c45
    _c47 = _c36*track
    _c48 = _c16*k_sr
    _c49 = _c47 + _c48
    _c50 = -_c49
    _c51 = _c34 + k_sf + k_t
    _c52 = -_c34
    _c53 = _c36 + k_sr + k_t
    _c54 = -_c36
    _K = numpy.zeros((49,) + shape)
    numpy.add(_c20, _c21, out=_K[0:1])
    _K[1] = _c25
    _K[3] = _c26
    _K[4] = _c26
    _K[5] = _c27
    _K[6] = _c27
    _K[7] = _c25
    numpy.add(_c28, _c29, out=_K[8:9])
    _K[10] = _c32
    _K[11] = _c32
    _K[12] = _c33
    _K[13] = _c33
    numpy.add(_c35 + _c37 + _c39, _c41, out=_K[16:17])
    _K[17] = _c46
    _K[18] = _c45
    _K[19] = _c50
    _K[20] = _c49
    _K[21] = _c26
    _K[22] = _c32
    _K[23] = _c46
    _K[24] = _c51
    _K[25] = _c52
    _K[28] = _c26
    _K[29] = _c32
    _K[30] = _c45
    _K[31] = _c52
    _K[32] = _c51
    _K[35] = _c27
    _K[36] = _c33
    _K[37] = _c50
    _K[40] = _c53
    _K[41] = _c54
    _K[42] = _c27
    _K[43] = _c33
    _K[44] = _c49
    _K[47] = _c54
    _K[48] = _c53
    _K = numpy.moveaxis(_K.reshape((7, 7) + shape), (0, 1), (-2, -1))
    return _K


def input_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Input matrix B0 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 7, 8)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _c16 = (1/2)*track
    _c55 = -b
    _c56 = -_c16
    _B0 = numpy.zeros((56,) + shape)
    _B0[4] = 1
    _B0[5] = 1
    _B0[6] = 1
    _B0[7] = 1
    _B0[12] = a
    _B0[13] = a
    _B0[14] = _c55
    _B0[15] = _c55
    _B0[20] = _c16
    _B0[21] = _c56
    _B0[22] = _c16
    _B0[23] = _c56
    _B0[24] = k_t
    _B0[28] = -1
    _B0[33] = k_t
    _B0[37] = -1
    _B0[42] = k_t
    _B0[46] = -1
    _B0[51] = k_t
    _B0[55] = -1
    _B0 = numpy.moveaxis(_B0.reshape((7, 8) + shape), (0, 1), (-2, -1))
    return _B0


def input_rate_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Input-rate matrix B1 (M q'' + C q' + K q = B0 u + B1 u').

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B1 : numpy.ndarray, shape (..., 7, 8)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _B1 = numpy.zeros((56,) + shape)
    _B1[24] = c_t
    _B1[33] = c_t
    _B1[42] = c_t
    _B1[51] = c_t
    _B1 = numpy.moveaxis(_B1.reshape((7, 8) + shape), (0, 1), (-2, -1))
    return _B1


def state_coupling_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Coupling Kw of the internal states into the coordinates' equations.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Kw : numpy.ndarray, shape (..., 7, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _Kw = numpy.zeros((0,) + shape)
    _Kw = numpy.moveaxis(_Kw.reshape((7, 0) + shape), (0, 1), (-2, -1))
    return _Kw


def state_rate_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Rate matrix E of the internal states' first-order equations.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    E : numpy.ndarray, shape (..., 0, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _E = numpy.zeros((0,) + shape)
    _E = numpy.moveaxis(_E.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _E


def state_coordinate_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Coordinate matrix Gq of the internal states' equations.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gq : numpy.ndarray, shape (..., 0, 7)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _Gq = numpy.zeros((0,) + shape)
    _Gq = numpy.moveaxis(_Gq.reshape((0, 7) + shape), (0, 1), (-2, -1))
    return _Gq


def state_velocity_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Velocity matrix Gv of the internal states' equations.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gv : numpy.ndarray, shape (..., 0, 7)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _Gv = numpy.zeros((0,) + shape)
    _Gv = numpy.moveaxis(_Gv.reshape((0, 7) + shape), (0, 1), (-2, -1))
    return _Gv


def state_self_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Matrix Gw of the internal states in their own equations.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Gw : numpy.ndarray, shape (..., 0, 0)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _Gw = numpy.zeros((0,) + shape)
    _Gw = numpy.moveaxis(_Gw.reshape((0, 0) + shape), (0, 1), (-2, -1))
    return _Gw


def state_equation_input_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Input matrix Hu of the internal states' equations.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Hu : numpy.ndarray, shape (..., 0, 8)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _Hu = numpy.zeros((0,) + shape)
    _Hu = numpy.moveaxis(_Hu.reshape((0, 8) + shape), (0, 1), (-2, -1))
    return _Hu


def state_equation_input_rate_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Input-rate matrix Hd of the internal states' equations.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Hd : numpy.ndarray, shape (..., 0, 8)

    M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'.
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _Hd = numpy.zeros((0,) + shape)
    _Hd = numpy.moveaxis(_Hd.reshape((0, 8) + shape), (0, 1), (-2, -1))
    return _Hd


def internal_states_at_rest(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """The internal states at the static equilibrium (the linear model's operating point).

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    w : numpy.ndarray, shape (..., 0)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _w = numpy.zeros((0,) + shape)
    _w = numpy.moveaxis(_w.reshape((0,) + shape), (0,), (-1,))
    return _w


def state_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """State matrix A of x' = A x + B u.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 14, 14)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _c0 = 4*c_s
    _c1 = a*c_s
    _c2 = 2*_c1
    _c3 = b*c_s
    _c4 = 2*_c3
    _c5 = _c2 - _c4
    _c7 = a**2
    _c8 = 2*c_s
    _c9 = _c7*_c8
    _c10 = b**2
    _c11 = _c10*_c8
    _c12 = _c11 + _c9
    _c14 = track**2
    _c15 = _c14*c_s
    _c16 = (1/2)*track
    _c17 = _c16*c_s
    _c19 = c_s + c_t
    _c20 = 2*k_sf
    _c21 = 2*k_sr
    _c22 = _c20 + _c21
    _c23 = _c20*a
    _c24 = _c21*b
    _c25 = _c23 - _c24
    _c28 = _c20*_c7
    _c29 = _c10*_c21
    _c30 = _c28 + _c29
    _c31 = a*k_sf
    _c33 = b*k_sr
    _c34 = (1/2)*k_arb_f
    _c36 = (1/2)*k_arb_r
    _c38 = _c14*k_sf
    _c40 = _c14*k_sr
    _c57 = m_s**(-1.0)
    _c60 = _c57*k_sf
    _c61 = _c57*k_sr
    _c64 = _c57*c_s
    _c65 = I_pitch**(-1.0)
    _c68 = _c31*_c65
    _c69 = -_c33*_c65
    _c72 = _c1*_c65
    _c73 = _c3*_c65
    _c74 = -_c73
    _c75 = _c14*k_arb_f
    _c76 = _c14*k_arb_r
    _c77 = I_roll**(-1.0)
    _c78 = (1/2)*_c77
    _c80 = k_arb_f*track
    _c81 = k_sf*track
    _c82 = _c80 + _c81
    _c83 = -_c82
    _c86 = k_arb_r*track
    _c87 = k_sr*track
    _c88 = _c86 + _c87
    _c89 = -_c88
    _c92 = _c15*_c77
    _c94 = _c17*_c77
    _c95 = -_c94
    _c96 = m_u**(-1.0)
    _c97 = _c96*k_sf
    _c98 = _c31*_c96
    _c99 = (1/2)*_c96
    _c101 = 2*k_t
    _c102 = -_c99*(_c101 + _c20 + k_arb_f)
    _c103 = _c34*_c96
    _c104 = _c96*c_s
    _c105 = _c1*_c96
    _c106 = _c104*_c16
    _c107 = -_c19*_c96
    _c109 = -_c106
    _c110 = _c96*k_sr
    _c111 = -_c33*_c96
    _c113 = -_c99*(_c101 + _c21 + k_arb_r)
    _c114 = _c36*_c96
    _c115 = -_c3*_c96
    _A = numpy.zeros((196,) + shape)
    _A[7] = 1
    _A[22] = 1
    _A[37] = 1
    _A[52] = 1
    _A[67] = 1
    _A[82] = 1
    _A[97] = 1
    numpy.multiply(-_c22, _c57, out=_A[98:99])
    numpy.multiply(-_c25, _c57, out=_A[99:100])
    _A[101] = _c60
    _A[102] = _c60
    _A[103] = _c61
    _A[104] = _c61
    numpy.multiply(-_c0, _c57, out=_A[105:106])
    numpy.multiply(-_c5, _c57, out=_A[106:107])
    _A[108] = _c64
    _A[109] = _c64
    _A[110] = _c64
    _A[111] = _c64
    numpy.multiply(-_c25, _c65, out=_A[112:113])
    numpy.multiply(-_c30, _c65, out=_A[113:114])
    _A[115] = _c68
    _A[116] = _c68
    _A[117] = _c69
    _A[118] = _c69
    numpy.multiply(-_c5, _c65, out=_A[119:120])
    numpy.multiply(-_c12, _c65, out=_A[120:121])
    _A[122] = _c72
    _A[123] = _c72
    _A[124] = _c74
    _A[125] = _c74
    numpy.multiply(-_c78, _c38 + _c40 + _c75 + _c76, out=_A[128:129])
    numpy.multiply(-_c78, _c83, out=_A[129:130])
    numpy.multiply(-_c78, _c82, out=_A[130:131])
    numpy.multiply(-_c78, _c89, out=_A[131:132])
    numpy.multiply(-_c78, _c88, out=_A[132:133])
    numpy.negative(_c92, out=_A[135:136])
    _A[136] = _c94
    _A[137] = _c95
    _A[138] = _c94
    _A[139] = _c95
    _A[140] = _c97
    _A[141] = _c98
    numpy.multiply(-_c83, _c99, out=_A[142:143])
    _A[143] = _c102
    _A[144] = _c103
    _A[147] = _c104
    _A[148] = _c105
    _A[149] = _c106
    _A[150] = _c107
    _A[154] = _c97
    _A[155] = _c98
    numpy.multiply(-_c82, _c99, out=_A[156:157])
    _A[157] = _c103
    _A[158] = _c102
    _A[161] = _c104
    _A[162] = _c105
    _A[163] = _c109
    _A[165] = _c107
    _A[168] = _c110
    _A[169] = _c111
    numpy.multiply(-_c89, _c99, out=_A[170:171])
    _A[173] = _c113
    _A[174] = _c114
    _A[175] = _c104
    _A[176] = _c115
    _A[177] = _c106
    _A[180] = _c107
    _A[182] = _c110
    _A[183] = _c111
    numpy.multiply(-_c88, _c99, out=_A[184:185])
    _A[187] = _c114
    _A[188] = _c113
    _A[189] = _c104
    _A[190] = _c115
    _A[191] = _c109
    _A[195] = _c107
    _A = numpy.moveaxis(_A.reshape((14, 14) + shape), (0, 1), (-2, -1))
    return _A


def state_input_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Input matrix B of x' = A x + B u.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B : numpy.ndarray, shape (..., 14, 8)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _c1 = a*c_s
    _c3 = b*c_s
    _c16 = (1/2)*track
    _c57 = m_s**(-1.0)
    _c64 = _c57*c_s
    _c65 = I_pitch**(-1.0)
    _c72 = _c1*_c65
    _c73 = _c3*_c65
    _c77 = I_roll**(-1.0)
    _c96 = m_u**(-1.0)
    _c104 = _c96*c_s
    _c117 = _c96*c_t
    _c118 = _c117*_c64
    _c119 = _c117*_c72
    _c120 = -_c117*_c73
    _c121 = _c65*a
    _c122 = -_c65*b
    _c123 = _c16*_c77
    _c124 = _c104*_c123*c_t
    _c125 = -_c124
    _c126 = -_c123
    _c127 = c_s*c_t
    _c128 = (-_c127 - c_t**2 + k_t*m_u)/m_u**2
    _c129 = -_c96
    _B = numpy.zeros((112,) + shape)
    _B[24] = _c117
    _B[33] = _c117
    _B[42] = _c117
    _B[51] = _c117
    _B[56] = _c118
    _B[57] = _c118
    _B[58] = _c118
    _B[59] = _c118
    _B[60] = _c57
    _B[61] = _c57
    _B[62] = _c57
    _B[63] = _c57
    _B[64] = _c119
    _B[65] = _c119
    _B[66] = _c120
    _B[67] = _c120
    _B[68] = _c121
    _B[69] = _c121
    _B[70] = _c122
    _B[71] = _c122
    _B[72] = _c124
    _B[73] = _c125
    _B[74] = _c124
    _B[75] = _c125
    _B[76] = _c123
    _B[77] = _c126
    _B[78] = _c123
    _B[79] = _c126
    _B[80] = _c128
    _B[84] = _c129
    _B[89] = _c128
    _B[93] = _c129
    _B[98] = _c128
    _B[102] = _c129
    _B[107] = _c128
    _B[111] = _c129
    _B = numpy.moveaxis(_B.reshape((14, 8) + shape), (0, 1), (-2, -1))
    return _B


def output_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Output matrix C of y = C x + D u.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    C : numpy.ndarray, shape (..., 17, 14)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _c0 = 4*c_s
    _c1 = a*c_s
    _c2 = 2*_c1
    _c3 = b*c_s
    _c4 = 2*_c3
    _c5 = _c2 - _c4
    _c7 = a**2
    _c8 = 2*c_s
    _c9 = _c7*_c8
    _c10 = b**2
    _c11 = _c10*_c8
    _c14 = track**2
    _c15 = _c14*c_s
    _c16 = (1/2)*track
    _c20 = 2*k_sf
    _c21 = 2*k_sr
    _c22 = _c20 + _c21
    _c23 = _c20*a
    _c24 = _c21*b
    _c25 = _c23 - _c24
    _c28 = _c20*_c7
    _c29 = _c10*_c21
    _c38 = _c14*k_sf
    _c40 = _c14*k_sr
    _c55 = -b
    _c56 = -_c16
    _c57 = m_s**(-1.0)
    _c60 = _c57*k_sf
    _c61 = _c57*k_sr
    _c64 = _c57*c_s
    _c65 = I_pitch**(-1.0)
    _c75 = _c14*k_arb_f
    _c76 = _c14*k_arb_r
    _c77 = I_roll**(-1.0)
    _c78 = (1/2)*_c77
    _c80 = k_arb_f*track
    _c81 = k_sf*track
    _c86 = k_arb_r*track
    _c87 = k_sr*track
    _c92 = _c15*_c77
    _c131 = -_c25
    _c133 = -_c5
    _c135 = I_pitch*_c20
    _c136 = I_pitch*_c21
    _c137 = m_s*x_d
    _c138 = _c137*_c23
    _c139 = _c57*_c65
    _c143 = I_pitch*m_s*y_d
    _c144 = _c143*_c80
    _c145 = _c143*_c81
    _c146 = I_roll*_c135 + I_roll*_c138
    _c147 = _c139*_c78
    _c150 = I_roll*_c137*_c24
    _c151 = _c143*_c86 + _c143*_c87
    _c154 = _c137*_c2
    _c158 = _c143*track
    _c159 = _c158*c_s
    _c160 = I_pitch*I_roll
    _c161 = _c160*_c8
    _c162 = I_roll*_c154
    _c163 = _c161 + _c162
    _c166 = I_roll*_c137*_c4
    _C = numpy.zeros((238,) + shape)
    _C[0] = 1
    _C[15] = 1
    _C[30] = 1
    _C[42] = 1
    _C[43] = a
    _C[44] = _c16
    _C[56] = 1
    _C[57] = a
    _C[58] = _c16
    _C[59] = -1
    _C[73] = 1
    _C[84] = 1
    _C[85] = a
    _C[86] = _c56
    _C[98] = 1
    _C[99] = a
    _C[100] = _c56
    _C[102] = -1
    _C[116] = 1
    _C[126] = 1
    _C[127] = _c55
    _C[128] = _c16
    _C[140] = 1
    _C[141] = _c55
    _C[142] = _c16
    _C[145] = -1
    _C[159] = 1
    _C[168] = 1
    _C[169] = _c55
    _C[170] = _c56
    _C[182] = 1
    _C[183] = _c55
    _C[184] = _c56
    _C[188] = -1
    _C[202] = 1
    numpy.multiply(-_c22, _c57, out=_C[210:211])
    numpy.multiply(_c131, _c57, out=_C[211:212])
    _C[213] = _c60
    _C[214] = _c60
    _C[215] = _c61
    _C[216] = _c61
    numpy.multiply(-_c0, _c57, out=_C[217:218])
    numpy.multiply(_c133, _c57, out=_C[218:219])
    _C[220] = _c64
    _C[221] = _c64
    _C[222] = _c64
    _C[223] = _c64
    numpy.multiply(_c139, -_c135 - _c136 - _c138 + 2*b*k_sr*m_s*x_d, out=_C[224:225])
    numpy.multiply(_c139, -I_pitch*_c23 + 2*I_pitch*b*k_sr - _c137*_c28 - _c137*_c29, out=_C[225:226])
    numpy.multiply(_c78, -_c38*y_d - _c40*y_d - _c75*y_d - _c76*y_d, out=_C[226:227])
    numpy.multiply(_c147, _c144 + _c145 + _c146, out=_C[227:228])
    numpy.multiply(_c147, -_c144 - _c145 + _c146, out=_C[228:229])
    numpy.multiply(_c147, I_roll*_c136 - _c150 + _c151, out=_C[229:230])
    numpy.multiply(_c147, 2*I_pitch*I_roll*k_sr - _c150 - _c151, out=_C[230:231])
    numpy.multiply(_c139, -I_pitch*_c0 - _c154 + 2*b*c_s*m_s*x_d, out=_C[231:232])
    numpy.multiply(_c139, -I_pitch*_c2 + 2*I_pitch*b*c_s - _c11*_c137 - _c137*_c9, out=_C[232:233])
    numpy.multiply(-_c92, y_d, out=_C[233:234])
    numpy.multiply(_c147, _c159 + _c163, out=_C[234:235])
    numpy.multiply(_c147, -_c159 + _c163, out=_C[235:236])
    numpy.multiply(_c147, _c159 + _c161 - _c166, out=_C[236:237])
    numpy.multiply(_c147, 2*I_pitch*I_roll*c_s - _c159 - _c166, out=_C[237:238])
    _C = numpy.moveaxis(_C.reshape((17, 14) + shape), (0, 1), (-2, -1))
    return _C


def feedthrough_matrix(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Feedthrough matrix D of y = C x + D u.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    D : numpy.ndarray, shape (..., 17, 8)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _c1 = a*c_s
    _c2 = 2*_c1
    _c3 = b*c_s
    _c4 = 2*_c3
    _c57 = m_s**(-1.0)
    _c64 = _c57*c_s
    _c65 = I_pitch**(-1.0)
    _c77 = I_roll**(-1.0)
    _c78 = (1/2)*_c77
    _c96 = m_u**(-1.0)
    _c117 = _c96*c_t
    _c118 = _c117*_c64
    _c127 = c_s*c_t
    _c137 = m_s*x_d
    _c139 = _c57*_c65
    _c143 = I_pitch*m_s*y_d
    _c147 = _c139*_c78
    _c154 = _c137*_c2
    _c158 = _c143*track
    _c160 = I_pitch*I_roll
    _c162 = I_roll*_c154
    _c166 = I_roll*_c137*_c4
    _c169 = _c127*_c158
    _c170 = 2*_c160
    _c171 = _c127*_c170
    _c172 = _c162*c_t + _c171
    _c173 = _c147*_c96
    _c176 = _c166*c_t
    _c179 = 2*I_roll*_c137
    _c180 = _c170 + _c179*a
    _c183 = _c179*b
    _D = numpy.zeros((136,) + shape)
    _D[40] = -1
    _D[65] = -1
    _D[90] = -1
    _D[115] = -1
    _D[120] = _c118
    _D[121] = _c118
    _D[122] = _c118
    _D[123] = _c118
    _D[124] = _c57
    _D[125] = _c57
    _D[126] = _c57
    _D[127] = _c57
    numpy.multiply(_c173, _c169 + _c172, out=_D[128:129])
    numpy.multiply(_c173, -_c169 + _c172, out=_D[129:130])
    numpy.multiply(_c173, _c169 + _c171 - _c176, out=_D[130:131])
    numpy.multiply(_c173, 2*I_pitch*I_roll*c_s*c_t - _c169 - _c176, out=_D[131:132])
    numpy.multiply(_c147, _c158 + _c180, out=_D[132:133])
    numpy.multiply(_c147, -_c158 + _c180, out=_D[133:134])
    numpy.multiply(_c147, _c158 + _c170 - _c183, out=_D[134:135])
    numpy.multiply(_c147, 2*I_pitch*I_roll - _c158 - _c183, out=_D[135:136])
    _D = numpy.moveaxis(_D.reshape((17, 8) + shape), (0, 1), (-2, -1))
    return _D


def state_space(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """State space A, B, C, D in one call (shared subexpressions computed once).

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    A : numpy.ndarray, shape (..., 14, 14)
    B : numpy.ndarray, shape (..., 14, 8)
    C : numpy.ndarray, shape (..., 17, 14)
    D : numpy.ndarray, shape (..., 17, 8)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _c0 = 4*c_s
    _c1 = a*c_s
    _c2 = 2*_c1
    _c3 = b*c_s
    _c4 = 2*_c3
    _c5 = _c2 - _c4
    _c7 = a**2
    _c8 = 2*c_s
    _c9 = _c7*_c8
    _c10 = b**2
    _c11 = _c10*_c8
    _c12 = _c11 + _c9
    _c14 = track**2
    _c15 = _c14*c_s
    _c16 = (1/2)*track
    _c17 = _c16*c_s
    _c19 = c_s + c_t
    _c20 = 2*k_sf
    _c21 = 2*k_sr
    _c22 = _c20 + _c21
    _c23 = _c20*a
    _c24 = _c21*b
    _c25 = _c23 - _c24
    _c28 = _c20*_c7
    _c29 = _c10*_c21
    _c30 = _c28 + _c29
    _c31 = a*k_sf
    _c33 = b*k_sr
    _c34 = (1/2)*k_arb_f
    _c36 = (1/2)*k_arb_r
    _c38 = _c14*k_sf
    _c40 = _c14*k_sr
    _c55 = -b
    _c56 = -_c16
    _c57 = m_s**(-1.0)
    _c60 = _c57*k_sf
    _c61 = _c57*k_sr
    _c62 = -_c0*_c57
    _c64 = _c57*c_s
    _c65 = I_pitch**(-1.0)
    _c68 = _c31*_c65
    _c69 = -_c33*_c65
    _c72 = _c1*_c65
    _c73 = _c3*_c65
    _c74 = -_c73
    _c75 = _c14*k_arb_f
    _c76 = _c14*k_arb_r
    _c77 = I_roll**(-1.0)
    _c78 = (1/2)*_c77
    _c80 = k_arb_f*track
    _c81 = k_sf*track
    _c82 = _c80 + _c81
    _c83 = -_c82
    _c86 = k_arb_r*track
    _c87 = k_sr*track
    _c88 = _c86 + _c87
    _c89 = -_c88
    _c92 = _c15*_c77
    _c94 = _c17*_c77
    _c95 = -_c94
    _c96 = m_u**(-1.0)
    _c97 = _c96*k_sf
    _c98 = _c31*_c96
    _c99 = (1/2)*_c96
    _c101 = 2*k_t
    _c102 = -_c99*(_c101 + _c20 + k_arb_f)
    _c103 = _c34*_c96
    _c104 = _c96*c_s
    _c105 = _c1*_c96
    _c106 = _c104*_c16
    _c107 = -_c19*_c96
    _c109 = -_c106
    _c110 = _c96*k_sr
    _c111 = -_c33*_c96
    _c113 = -_c99*(_c101 + _c21 + k_arb_r)
    _c114 = _c36*_c96
    _c115 = -_c3*_c96
    _c117 = _c96*c_t
    _c118 = _c117*_c64
    _c119 = _c117*_c72
    _c120 = -_c117*_c73
    _c121 = _c65*a
    _c122 = -_c65*b
    _c123 = _c16*_c77
    _c124 = _c104*_c123*c_t
    _c125 = -_c124
    _c126 = -_c123
    _c127 = c_s*c_t
    _c128 = (-_c127 - c_t**2 + k_t*m_u)/m_u**2
    _c129 = -_c96
    _c131 = -_c25
    _c133 = -_c5
    _c135 = I_pitch*_c20
    _c136 = I_pitch*_c21
    _c137 = m_s*x_d
    _c138 = _c137*_c23
    _c139 = _c57*_c65
    _c143 = I_pitch*m_s*y_d
    _c144 = _c143*_c80
    _c145 = _c143*_c81
    _c146 = I_roll*_c135 + I_roll*_c138
    _c147 = _c139*_c78
    _c150 = I_roll*_c137*_c24
    _c151 = _c143*_c86 + _c143*_c87
    _c154 = _c137*_c2
    _c158 = _c143*track
    _c159 = _c158*c_s
    _c160 = I_pitch*I_roll
    _c161 = _c160*_c8
    _c162 = I_roll*_c154
    _c163 = _c161 + _c162
    _c166 = I_roll*_c137*_c4
    _c169 = _c127*_c158
    _c170 = 2*_c160
    _c171 = _c127*_c170
    _c172 = _c162*c_t + _c171
    _c173 = _c147*_c96
    _c176 = _c166*c_t
    _c179 = 2*I_roll*_c137
    _c180 = _c170 + _c179*a
    _c183 = _c179*b
    _A = numpy.zeros((196,) + shape)
    _A[7] = 1
    _A[22] = 1
    _A[37] = 1
    _A[52] = 1
    _A[67] = 1
    _A[82] = 1
    _A[97] = 1
    numpy.multiply(-_c22, _c57, out=_A[98:99])
    numpy.multiply(-_c25, _c57, out=_A[99:100])
    _A[101] = _c60
    _A[102] = _c60
    _A[103] = _c61
    _A[104] = _c61
    _A[105] = _c62
    numpy.multiply(-_c5, _c57, out=_A[106:107])
    _A[108] = _c64
    _A[109] = _c64
    _A[110] = _c64
    _A[111] = _c64
    numpy.multiply(-_c25, _c65, out=_A[112:113])
    numpy.multiply(-_c30, _c65, out=_A[113:114])
    _A[115] = _c68
    _A[116] = _c68
    _A[117] = _c69
    _A[118] = _c69
    numpy.multiply(-_c5, _c65, out=_A[119:120])
    numpy.multiply(-_c12, _c65, out=_A[120:121])
    _A[122] = _c72
    _A[123] = _c72
    _A[124] = _c74
    _A[125] = _c74
    numpy.multiply(-_c78, _c38 + _c40 + _c75 + _c76, out=_A[128:129])
    numpy.multiply(-_c78, _c83, out=_A[129:130])
    numpy.multiply(-_c78, _c82, out=_A[130:131])
    numpy.multiply(-_c78, _c89, out=_A[131:132])
    numpy.multiply(-_c78, _c88, out=_A[132:133])
    numpy.negative(_c92, out=_A[135:136])
    _A[136] = _c94
    _A[137] = _c95
    _A[138] = _c94
    _A[139] = _c95
    _A[140] = _c97
    _A[141] = _c98
    numpy.multiply(-_c83, _c99, out=_A[142:143])
    _A[143] = _c102
    _A[144] = _c103
    _A[147] = _c104
    _A[148] = _c105
    _A[149] = _c106
    _A[150] = _c107
    _A[154] = _c97
    _A[155] = _c98
    numpy.multiply(-_c82, _c99, out=_A[156:157])
    _A[157] = _c103
    _A[158] = _c102
    _A[161] = _c104
    _A[162] = _c105
    _A[163] = _c109
    _A[165] = _c107
    _A[168] = _c110
    _A[169] = _c111
    numpy.multiply(-_c89, _c99, out=_A[170:171])
    _A[173] = _c113
    _A[174] = _c114
    _A[175] = _c104
    _A[176] = _c115
    _A[177] = _c106
    _A[180] = _c107
    _A[182] = _c110
    _A[183] = _c111
    numpy.multiply(-_c88, _c99, out=_A[184:185])
    _A[187] = _c114
    _A[188] = _c113
    _A[189] = _c104
    _A[190] = _c115
    _A[191] = _c109
    _A[195] = _c107
    _A = numpy.moveaxis(_A.reshape((14, 14) + shape), (0, 1), (-2, -1))
    _B = numpy.zeros((112,) + shape)
    _B[24] = _c117
    _B[33] = _c117
    _B[42] = _c117
    _B[51] = _c117
    _B[56] = _c118
    _B[57] = _c118
    _B[58] = _c118
    _B[59] = _c118
    _B[60] = _c57
    _B[61] = _c57
    _B[62] = _c57
    _B[63] = _c57
    _B[64] = _c119
    _B[65] = _c119
    _B[66] = _c120
    _B[67] = _c120
    _B[68] = _c121
    _B[69] = _c121
    _B[70] = _c122
    _B[71] = _c122
    _B[72] = _c124
    _B[73] = _c125
    _B[74] = _c124
    _B[75] = _c125
    _B[76] = _c123
    _B[77] = _c126
    _B[78] = _c123
    _B[79] = _c126
    _B[80] = _c128
    _B[84] = _c129
    _B[89] = _c128
    _B[93] = _c129
    _B[98] = _c128
    _B[102] = _c129
    _B[107] = _c128
    _B[111] = _c129
    _B = numpy.moveaxis(_B.reshape((14, 8) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((238,) + shape)
    _C[0] = 1
    _C[15] = 1
    _C[30] = 1
    _C[42] = 1
    _C[43] = a
    _C[44] = _c16
    _C[56] = 1
    _C[57] = a
    _C[58] = _c16
    _C[59] = -1
    _C[73] = 1
    _C[84] = 1
    _C[85] = a
    _C[86] = _c56
    _C[98] = 1
    _C[99] = a
    _C[100] = _c56
    _C[102] = -1
    _C[116] = 1
    _C[126] = 1
    _C[127] = _c55
    _C[128] = _c16
    _C[140] = 1
    _C[141] = _c55
    _C[142] = _c16
    _C[145] = -1
    _C[159] = 1
    _C[168] = 1
    _C[169] = _c55
    _C[170] = _c56
    _C[182] = 1
    _C[183] = _c55
    _C[184] = _c56
    _C[188] = -1
    _C[202] = 1
    numpy.multiply(-_c22, _c57, out=_C[210:211])
    numpy.multiply(_c131, _c57, out=_C[211:212])
    _C[213] = _c60
    _C[214] = _c60
    _C[215] = _c61
    _C[216] = _c61
    _C[217] = _c62
    numpy.multiply(_c133, _c57, out=_C[218:219])
    _C[220] = _c64
    _C[221] = _c64
    _C[222] = _c64
    _C[223] = _c64
    numpy.multiply(_c139, -_c135 - _c136 - _c138 + 2*b*k_sr*m_s*x_d, out=_C[224:225])
    numpy.multiply(_c139, -I_pitch*_c23 + 2*I_pitch*b*k_sr - _c137*_c28 - _c137*_c29, out=_C[225:226])
    numpy.multiply(_c78, -_c38*y_d - _c40*y_d - _c75*y_d - _c76*y_d, out=_C[226:227])
    numpy.multiply(_c147, _c144 + _c145 + _c146, out=_C[227:228])
    numpy.multiply(_c147, -_c144 - _c145 + _c146, out=_C[228:229])
    numpy.multiply(_c147, I_roll*_c136 - _c150 + _c151, out=_C[229:230])
    numpy.multiply(_c147, 2*I_pitch*I_roll*k_sr - _c150 - _c151, out=_C[230:231])
    numpy.multiply(_c139, -I_pitch*_c0 - _c154 + 2*b*c_s*m_s*x_d, out=_C[231:232])
    numpy.multiply(_c139, -I_pitch*_c2 + 2*I_pitch*b*c_s - _c11*_c137 - _c137*_c9, out=_C[232:233])
    numpy.multiply(-_c92, y_d, out=_C[233:234])
    numpy.multiply(_c147, _c159 + _c163, out=_C[234:235])
    numpy.multiply(_c147, -_c159 + _c163, out=_C[235:236])
    numpy.multiply(_c147, _c159 + _c161 - _c166, out=_C[236:237])
    numpy.multiply(_c147, 2*I_pitch*I_roll*c_s - _c159 - _c166, out=_C[237:238])
    _C = numpy.moveaxis(_C.reshape((17, 14) + shape), (0, 1), (-2, -1))
    _D = numpy.zeros((136,) + shape)
    _D[40] = -1
    _D[65] = -1
    _D[90] = -1
    _D[115] = -1
    _D[120] = _c118
    _D[121] = _c118
    _D[122] = _c118
    _D[123] = _c118
    _D[124] = _c57
    _D[125] = _c57
    _D[126] = _c57
    _D[127] = _c57
    numpy.multiply(_c173, _c169 + _c172, out=_D[128:129])
    numpy.multiply(_c173, -_c169 + _c172, out=_D[129:130])
    numpy.multiply(_c173, _c169 + _c171 - _c176, out=_D[130:131])
    numpy.multiply(_c173, 2*I_pitch*I_roll*c_s*c_t - _c169 - _c176, out=_D[131:132])
    numpy.multiply(_c147, _c158 + _c180, out=_D[132:133])
    numpy.multiply(_c147, -_c158 + _c180, out=_D[133:134])
    numpy.multiply(_c147, _c158 + _c170 - _c183, out=_D[134:135])
    numpy.multiply(_c147, 2*I_pitch*I_roll - _c158 - _c183, out=_D[135:136])
    _D = numpy.moveaxis(_D.reshape((17, 8) + shape), (0, 1), (-2, -1))
    return _A, _B, _C, _D


def rhs(state, inputs, input_rates, *, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0):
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
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]

    Returns
    -------
    xdot : numpy.ndarray, shape (..., 14)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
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
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r), numpy.shape(z), numpy.shape(theta), numpy.shape(phi), numpy.shape(z_fl), numpy.shape(z_fr), numpy.shape(z_rl), numpy.shape(z_rr), numpy.shape(z__dot), numpy.shape(theta__dot), numpy.shape(phi__dot), numpy.shape(z_fl__dot), numpy.shape(z_fr__dot), numpy.shape(z_rl__dot), numpy.shape(z_rr__dot), numpy.shape(r_fl), numpy.shape(r_fr), numpy.shape(r_rl), numpy.shape(r_rr), numpy.shape(u_fl), numpy.shape(u_fr), numpy.shape(u_rl), numpy.shape(u_rr), numpy.shape(r_fl__dot), numpy.shape(r_fr__dot), numpy.shape(r_rl__dot), numpy.shape(r_rr__dot), numpy.shape(u_fl__dot), numpy.shape(u_fr__dot), numpy.shape(u_rl__dot), numpy.shape(u_rr__dot))
    _c0 = 4*c_s
    _c1 = a*c_s
    _c2 = 2*_c1
    _c3 = b*c_s
    _c4 = 2*_c3
    _c7 = a**2
    _c8 = 2*c_s
    _c9 = _c7*_c8
    _c10 = b**2
    _c11 = _c10*_c8
    _c14 = track**2
    _c15 = _c14*c_s
    _c16 = (1/2)*track
    _c17 = _c16*c_s
    _c20 = 2*k_sf
    _c21 = 2*k_sr
    _c23 = _c20*a
    _c28 = _c20*_c7
    _c29 = _c10*_c21
    _c31 = a*k_sf
    _c33 = b*k_sr
    _c34 = (1/2)*k_arb_f
    _c35 = _c14*_c34
    _c36 = (1/2)*k_arb_r
    _c37 = _c14*_c36
    _c38 = _c14*k_sf
    _c39 = (1/2)*_c38
    _c40 = _c14*k_sr
    _c41 = (1/2)*_c40
    _c43 = _c34*track
    _c44 = _c16*k_sf
    _c47 = _c36*track
    _c48 = _c16*k_sr
    _c57 = m_s**(-1.0)
    _c65 = I_pitch**(-1.0)
    _c77 = I_roll**(-1.0)
    _c96 = m_u**(-1.0)
    _c186 = k_sf*z_fl
    _c187 = c_s*z_fl__dot
    _c188 = a*theta
    _c189 = b*theta
    _c190 = k_sf*z_fr
    _c191 = c_s*z_fr__dot
    _c192 = _c190 + _c191 + u_fr
    _c193 = c_s*z_rl__dot + k_sr*z_rl + u_rl
    _c194 = k_sr*z_rr
    _c195 = c_s*z_rr__dot
    _c196 = _c194 + _c195 + u_rr
    _c200 = _c17*phi__dot
    _c201 = _c200 - _c34*z_fl + _c34*z_fr + _c43*phi + _c44*phi
    _c202 = -c_s*z__dot
    _c203 = _c36*z_rl
    _c204 = _c36*z_rr
    _c205 = _c47*phi
    _c206 = _c48*phi
    _c207 = _c202 + _c3*theta__dot + _c33*theta - k_sr*z
    _xdot = numpy.zeros((14,) + shape)
    _xdot[0] = z__dot
    _xdot[1] = theta__dot
    _xdot[2] = phi__dot
    _xdot[3] = z_fl__dot
    _xdot[4] = z_fr__dot
    _xdot[5] = z_rl__dot
    _xdot[6] = z_rr__dot
    numpy.multiply(_c57, -_c0*z__dot + _c186 + _c187 - _c188*_c20 + _c189*_c21 + _c192 + _c193 + _c196 - _c2*theta__dot - _c20*z - _c21*z + _c4*theta__dot + u_fl, out=_xdot[7:8])
    numpy.multiply(_c65, -_c11*theta__dot - _c2*z__dot - _c23*z - _c28*theta - _c29*theta - _c3*z_rl__dot - _c3*z_rr__dot - _c33*z_rl - _c33*z_rr - _c9*theta__dot + a*c_s*z_fl__dot + a*c_s*z_fr__dot + a*k_sf*z_fl + a*k_sf*z_fr + a*u_fl + a*u_fr + 2*b*c_s*z__dot + 2*b*k_sr*z - b*u_rl - b*u_rr, out=_xdot[8:9])
    numpy.multiply(_c77, -_c15*phi__dot - _c16*_c190 - _c16*_c191 - _c16*_c194 - _c16*_c195 - _c16*u_fr - _c16*u_rr - _c35*phi - _c37*phi - _c39*phi - _c41*phi - _c43*z_fr - _c47*z_rr + (1/2)*c_s*track*z_fl__dot + (1/2)*c_s*track*z_rl__dot + (1/2)*k_arb_f*track*z_fl + (1/2)*k_arb_r*track*z_rl + (1/2)*k_sf*track*z_fl + (1/2)*k_sr*track*z_rl + (1/2)*track*u_fl + (1/2)*track*u_rl, out=_xdot[9:10])
    numpy.multiply(_c96, _c1*theta__dot - _c186 - _c187 + _c201 + _c31*theta + c_s*z__dot + c_t*r_fl__dot - c_t*z_fl__dot + k_sf*z + k_t*r_fl - k_t*z_fl - u_fl, out=_xdot[10:11])
    numpy.multiply(_c96, -_c192 - _c201 - _c202 + a*c_s*theta__dot + a*k_sf*theta + c_t*r_fr__dot - c_t*z_fr__dot + k_sf*z + k_t*r_fr - k_t*z_fr, out=_xdot[11:12])
    numpy.multiply(_c96, -_c193 + _c200 - _c203 + _c204 + _c205 + _c206 - _c207 + c_t*r_rl__dot - c_t*z_rl__dot + k_t*r_rl - k_t*z_rl, out=_xdot[12:13])
    numpy.multiply(_c96, -_c196 - _c200 + _c203 - _c204 - _c205 - _c206 - _c207 + c_t*r_rr__dot - c_t*z_rr__dot + k_t*r_rr - k_t*z_rr, out=_xdot[13:14])
    _xdot = numpy.moveaxis(_xdot.reshape((14,) + shape), (0,), (-1,))
    return _xdot


def rhs_jacobian(state, inputs, input_rates, *, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0):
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
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]

    Returns
    -------
    jacobian : numpy.ndarray, shape (..., 14, 14)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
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
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r), numpy.shape(z), numpy.shape(theta), numpy.shape(phi), numpy.shape(z_fl), numpy.shape(z_fr), numpy.shape(z_rl), numpy.shape(z_rr), numpy.shape(z__dot), numpy.shape(theta__dot), numpy.shape(phi__dot), numpy.shape(z_fl__dot), numpy.shape(z_fr__dot), numpy.shape(z_rl__dot), numpy.shape(z_rr__dot), numpy.shape(r_fl), numpy.shape(r_fr), numpy.shape(r_rl), numpy.shape(r_rr), numpy.shape(u_fl), numpy.shape(u_fr), numpy.shape(u_rl), numpy.shape(u_rr), numpy.shape(r_fl__dot), numpy.shape(r_fr__dot), numpy.shape(r_rl__dot), numpy.shape(r_rr__dot), numpy.shape(u_fl__dot), numpy.shape(u_fr__dot), numpy.shape(u_rl__dot), numpy.shape(u_rr__dot))
    _c0 = 4*c_s
    _c1 = a*c_s
    _c2 = 2*_c1
    _c3 = b*c_s
    _c4 = 2*_c3
    _c5 = _c2 - _c4
    _c7 = a**2
    _c8 = 2*c_s
    _c9 = _c7*_c8
    _c10 = b**2
    _c11 = _c10*_c8
    _c12 = _c11 + _c9
    _c14 = track**2
    _c15 = _c14*c_s
    _c16 = (1/2)*track
    _c17 = _c16*c_s
    _c19 = c_s + c_t
    _c20 = 2*k_sf
    _c21 = 2*k_sr
    _c22 = _c20 + _c21
    _c23 = _c20*a
    _c24 = _c21*b
    _c25 = _c23 - _c24
    _c28 = _c20*_c7
    _c29 = _c10*_c21
    _c30 = _c28 + _c29
    _c31 = a*k_sf
    _c33 = b*k_sr
    _c34 = (1/2)*k_arb_f
    _c35 = _c14*_c34
    _c36 = (1/2)*k_arb_r
    _c37 = _c14*_c36
    _c38 = _c14*k_sf
    _c39 = (1/2)*_c38
    _c40 = _c14*k_sr
    _c41 = (1/2)*_c40
    _c42 = _c35 + _c37 + _c39 + _c41
    _c43 = _c34*track
    _c44 = _c16*k_sf
    _c45 = _c43 + _c44
    _c46 = -_c45
    _c47 = _c36*track
    _c48 = _c16*k_sr
    _c49 = _c47 + _c48
    _c50 = -_c49
    _c51 = _c34 + k_sf + k_t
    _c53 = _c36 + k_sr + k_t
    _c57 = m_s**(-1.0)
    _c60 = _c57*k_sf
    _c61 = _c57*k_sr
    _c64 = _c57*c_s
    _c65 = I_pitch**(-1.0)
    _c68 = _c31*_c65
    _c69 = -_c33*_c65
    _c72 = _c1*_c65
    _c73 = _c3*_c65
    _c74 = -_c73
    _c77 = I_roll**(-1.0)
    _c92 = _c15*_c77
    _c94 = _c17*_c77
    _c95 = -_c94
    _c96 = m_u**(-1.0)
    _c97 = _c96*k_sf
    _c98 = _c31*_c96
    _c103 = _c34*_c96
    _c104 = _c96*c_s
    _c105 = _c1*_c96
    _c106 = _c104*_c16
    _c109 = -_c106
    _c110 = _c96*k_sr
    _c111 = -_c33*_c96
    _c114 = _c36*_c96
    _c115 = -_c3*_c96
    _c131 = -_c25
    _c133 = -_c5
    _c208 = -_c51*_c96
    _c209 = -_c19*_c96
    _c210 = -_c53*_c96
    _jacobian = numpy.zeros((196,) + shape)
    _jacobian[7] = 1
    _jacobian[22] = 1
    _jacobian[37] = 1
    _jacobian[52] = 1
    _jacobian[67] = 1
    _jacobian[82] = 1
    _jacobian[97] = 1
    numpy.multiply(-_c22, _c57, out=_jacobian[98:99])
    numpy.multiply(_c131, _c57, out=_jacobian[99:100])
    _jacobian[101] = _c60
    _jacobian[102] = _c60
    _jacobian[103] = _c61
    _jacobian[104] = _c61
    numpy.multiply(-_c0, _c57, out=_jacobian[105:106])
    numpy.multiply(_c133, _c57, out=_jacobian[106:107])
    _jacobian[108] = _c64
    _jacobian[109] = _c64
    _jacobian[110] = _c64
    _jacobian[111] = _c64
    numpy.multiply(_c131, _c65, out=_jacobian[112:113])
    numpy.multiply(-_c30, _c65, out=_jacobian[113:114])
    _jacobian[115] = _c68
    _jacobian[116] = _c68
    _jacobian[117] = _c69
    _jacobian[118] = _c69
    numpy.multiply(_c133, _c65, out=_jacobian[119:120])
    numpy.multiply(-_c12, _c65, out=_jacobian[120:121])
    _jacobian[122] = _c72
    _jacobian[123] = _c72
    _jacobian[124] = _c74
    _jacobian[125] = _c74
    numpy.multiply(-_c42, _c77, out=_jacobian[128:129])
    numpy.multiply(_c45, _c77, out=_jacobian[129:130])
    numpy.multiply(_c46, _c77, out=_jacobian[130:131])
    numpy.multiply(_c49, _c77, out=_jacobian[131:132])
    numpy.multiply(_c50, _c77, out=_jacobian[132:133])
    numpy.negative(_c92, out=_jacobian[135:136])
    _jacobian[136] = _c94
    _jacobian[137] = _c95
    _jacobian[138] = _c94
    _jacobian[139] = _c95
    _jacobian[140] = _c97
    _jacobian[141] = _c98
    numpy.multiply(_c45, _c96, out=_jacobian[142:143])
    _jacobian[143] = _c208
    _jacobian[144] = _c103
    _jacobian[147] = _c104
    _jacobian[148] = _c105
    _jacobian[149] = _c106
    _jacobian[150] = _c209
    _jacobian[154] = _c97
    _jacobian[155] = _c98
    numpy.multiply(_c46, _c96, out=_jacobian[156:157])
    _jacobian[157] = _c103
    _jacobian[158] = _c208
    _jacobian[161] = _c104
    _jacobian[162] = _c105
    _jacobian[163] = _c109
    _jacobian[165] = _c209
    _jacobian[168] = _c110
    _jacobian[169] = _c111
    numpy.multiply(_c49, _c96, out=_jacobian[170:171])
    _jacobian[173] = _c210
    _jacobian[174] = _c114
    _jacobian[175] = _c104
    _jacobian[176] = _c115
    _jacobian[177] = _c106
    _jacobian[180] = _c209
    _jacobian[182] = _c110
    _jacobian[183] = _c111
    numpy.multiply(_c50, _c96, out=_jacobian[184:185])
    _jacobian[187] = _c114
    _jacobian[188] = _c210
    _jacobian[189] = _c104
    _jacobian[190] = _c115
    _jacobian[191] = _c109
    _jacobian[195] = _c209
    _jacobian = numpy.moveaxis(_jacobian.reshape((14, 14) + shape), (0, 1), (-2, -1))
    return _jacobian


def outputs(state, inputs, input_rates, *, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0):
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
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]

    Returns
    -------
    y : numpy.ndarray, shape (..., 17)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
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
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r), numpy.shape(z), numpy.shape(theta), numpy.shape(phi), numpy.shape(z_fl), numpy.shape(z_fr), numpy.shape(z_rl), numpy.shape(z_rr), numpy.shape(z__dot), numpy.shape(theta__dot), numpy.shape(phi__dot), numpy.shape(z_fl__dot), numpy.shape(z_fr__dot), numpy.shape(z_rl__dot), numpy.shape(z_rr__dot), numpy.shape(r_fl), numpy.shape(r_fr), numpy.shape(r_rl), numpy.shape(r_rr), numpy.shape(u_fl), numpy.shape(u_fr), numpy.shape(u_rl), numpy.shape(u_rr), numpy.shape(r_fl__dot), numpy.shape(r_fr__dot), numpy.shape(r_rl__dot), numpy.shape(r_rr__dot), numpy.shape(u_fl__dot), numpy.shape(u_fr__dot), numpy.shape(u_rl__dot), numpy.shape(u_rr__dot))
    _c0 = 4*c_s
    _c1 = a*c_s
    _c2 = 2*_c1
    _c3 = b*c_s
    _c4 = 2*_c3
    _c7 = a**2
    _c8 = 2*c_s
    _c9 = _c7*_c8
    _c10 = b**2
    _c11 = _c10*_c8
    _c14 = track**2
    _c15 = _c14*c_s
    _c16 = (1/2)*track
    _c20 = 2*k_sf
    _c21 = 2*k_sr
    _c23 = _c20*a
    _c28 = _c20*_c7
    _c29 = _c10*_c21
    _c33 = b*k_sr
    _c34 = (1/2)*k_arb_f
    _c35 = _c14*_c34
    _c36 = (1/2)*k_arb_r
    _c37 = _c14*_c36
    _c38 = _c14*k_sf
    _c39 = (1/2)*_c38
    _c40 = _c14*k_sr
    _c41 = (1/2)*_c40
    _c43 = _c34*track
    _c47 = _c36*track
    _c57 = m_s**(-1.0)
    _c65 = I_pitch**(-1.0)
    _c77 = I_roll**(-1.0)
    _c186 = k_sf*z_fl
    _c187 = c_s*z_fl__dot
    _c188 = a*theta
    _c189 = b*theta
    _c190 = k_sf*z_fr
    _c191 = c_s*z_fr__dot
    _c192 = _c190 + _c191 + u_fr
    _c193 = c_s*z_rl__dot + k_sr*z_rl + u_rl
    _c194 = k_sr*z_rr
    _c195 = c_s*z_rr__dot
    _c196 = _c194 + _c195 + u_rr
    _c197 = _c57*(-_c0*z__dot + _c186 + _c187 - _c188*_c20 + _c189*_c21 + _c192 + _c193 + _c196 - _c2*theta__dot - _c20*z - _c21*z + _c4*theta__dot + u_fl)
    _c198 = _c65*(-_c11*theta__dot - _c2*z__dot - _c23*z - _c28*theta - _c29*theta - _c3*z_rl__dot - _c3*z_rr__dot - _c33*z_rl - _c33*z_rr - _c9*theta__dot + a*c_s*z_fl__dot + a*c_s*z_fr__dot + a*k_sf*z_fl + a*k_sf*z_fr + a*u_fl + a*u_fr + 2*b*c_s*z__dot + 2*b*k_sr*z - b*u_rl - b*u_rr)
    _c199 = _c77*(-_c15*phi__dot - _c16*_c190 - _c16*_c191 - _c16*_c194 - _c16*_c195 - _c16*u_fr - _c16*u_rr - _c35*phi - _c37*phi - _c39*phi - _c41*phi - _c43*z_fr - _c47*z_rr + (1/2)*c_s*track*z_fl__dot + (1/2)*c_s*track*z_rl__dot + (1/2)*k_arb_f*track*z_fl + (1/2)*k_arb_r*track*z_rl + (1/2)*k_sf*track*z_fl + (1/2)*k_sr*track*z_rl + (1/2)*track*u_fl + (1/2)*track*u_rl)
    _c211 = _c16*phi
    _c212 = _c188 + z
    _c213 = _c211 + _c212
    _c214 = -z_fl
    _c215 = -_c211
    _c216 = _c212 + _c215
    _c217 = -z_fr
    _c218 = _c189 - z
    _c219 = _c211 + _c218
    _y = numpy.zeros((17,) + shape)
    _y[0] = z
    _y[1] = theta
    _y[2] = phi
    _y[3] = _c213
    numpy.add(_c213, _c214, out=_y[4:5])
    numpy.add(-_c214, -r_fl, out=_y[5:6])
    _y[6] = _c216
    numpy.add(_c216, _c217, out=_y[7:8])
    numpy.add(-_c217, -r_fr, out=_y[8:9])
    numpy.add(_c211 + z, -_c189, out=_y[9:10])
    numpy.add(-_c215 - _c218, -z_rl, out=_y[10:11])
    numpy.add(z_rl, -r_rl, out=_y[11:12])
    numpy.negative(_c219, out=_y[12:13])
    numpy.add(-_c219, -z_rr, out=_y[13:14])
    numpy.add(z_rr, -r_rr, out=_y[14:15])
    _y[15] = _c197
    numpy.add(_c197 + _c198*x_d, _c199*y_d, out=_y[16:17])
    _y = numpy.moveaxis(_y.reshape((17,) + shape), (0,), (-1,))
    return _y


def static_equilibrium(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0):
    """Static equilibrium: the coordinates (then the internal states) at rest (closed form).

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]

    Returns
    -------
    coordinates : numpy.ndarray, shape (..., 7)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _coordinates = numpy.zeros((7,) + shape)
    _coordinates = numpy.moveaxis(_coordinates.reshape((7,) + shape), (0,), (-1,))
    return _coordinates


def impedance_matrices(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Matrices of Z(s) = M s^2 + C s + K of the coordinates and internal states [q; w]: M = diag(M, 0), C = [[C, 0], [-Gv, E]], K = [[K, Kw], [-Gq, -Gw]].

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    M : numpy.ndarray, shape (..., 7, 7)
    C : numpy.ndarray, shape (..., 7, 7)
    K : numpy.ndarray, shape (..., 7, 7)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _c1 = a*c_s
    _c2 = 2*_c1
    _c3 = b*c_s
    _c4 = 2*_c3
    _c5 = _c2 - _c4
    _c6 = -c_s
    _c7 = a**2
    _c8 = 2*c_s
    _c9 = _c7*_c8
    _c10 = b**2
    _c11 = _c10*_c8
    _c13 = -_c1
    _c14 = track**2
    _c16 = (1/2)*track
    _c17 = _c16*c_s
    _c18 = -_c17
    _c19 = c_s + c_t
    _c20 = 2*k_sf
    _c21 = 2*k_sr
    _c23 = _c20*a
    _c24 = _c21*b
    _c25 = _c23 - _c24
    _c26 = -k_sf
    _c27 = -k_sr
    _c28 = _c20*_c7
    _c29 = _c10*_c21
    _c31 = a*k_sf
    _c32 = -_c31
    _c33 = b*k_sr
    _c34 = (1/2)*k_arb_f
    _c35 = _c14*_c34
    _c36 = (1/2)*k_arb_r
    _c37 = _c14*_c36
    _c38 = _c14*k_sf
    _c39 = (1/2)*_c38
    _c40 = _c14*k_sr
    _c41 = (1/2)*_c40
    _c43 = _c34*track
    _c44 = _c16*k_sf
    _c45 = _c43 + _c44
    _c46 = -_c45
    _c47 = _c36*track
    _c48 = _c16*k_sr
    _c49 = _c47 + _c48
    _c50 = -_c49
    _c51 = _c34 + k_sf + k_t
    _c52 = -_c34
    _c53 = _c36 + k_sr + k_t
    _c54 = -_c36
    _M = numpy.zeros((49,) + shape)
    _M[0] = m_s
    _M[8] = I_pitch
    _M[16] = I_roll
    _M[24] = m_u
    _M[32] = m_u
    _M[40] = m_u
    _M[48] = m_u
    _M = numpy.moveaxis(_M.reshape((7, 7) + shape), (0, 1), (-2, -1))
    _C = numpy.zeros((49,) + shape)
    numpy.multiply(4, c_s, out=_C[0:1])
    _C[1] = _c5
    _C[3] = _c6
    _C[4] = _c6
    _C[5] = _c6
    _C[6] = _c6
    _C[7] = _c5
    numpy.add(_c11, _c9, out=_C[8:9])
    _C[10] = _c13
    _C[11] = _c13
    _C[12] = _c3
    _C[13] = _c3
    numpy.multiply(_c14, c_s, out=_C[16:17])
    _C[17] = _c18
    _C[18] = _c17
    _C[19] = _c18
    _C[20] = _c17
    _C[21] = _c6
    _C[22] = _c13
    _C[23] = _c18
    _C[24] = _c19
    _C[28] = _c6
    _C[29] = _c13
    _C[30] = _c17
    _C[32] = _c19
    _C[35] = _c6
    _C[36] = _c3
    _C[37] = _c18
    _C[40] = _c19
    _C[42] = _c6
    _C[43] = _c3
    _C[44] = _c17
    _C[48] = _c19
    _C = numpy.moveaxis(_C.reshape((7, 7) + shape), (0, 1), (-2, -1))
    _K = numpy.zeros((49,) + shape)
    numpy.add(_c20, _c21, out=_K[0:1])
    _K[1] = _c25
    _K[3] = _c26
    _K[4] = _c26
    _K[5] = _c27
    _K[6] = _c27
    _K[7] = _c25
    numpy.add(_c28, _c29, out=_K[8:9])
    _K[10] = _c32
    _K[11] = _c32
    _K[12] = _c33
    _K[13] = _c33
    numpy.add(_c35 + _c37 + _c39, _c41, out=_K[16:17])
    _K[17] = _c46
    _K[18] = _c45
    _K[19] = _c50
    _K[20] = _c49
    _K[21] = _c26
    _K[22] = _c32
    _K[23] = _c46
    _K[24] = _c51
    _K[25] = _c52
    _K[28] = _c26
    _K[29] = _c32
    _K[30] = _c45
    _K[31] = _c52
    _K[32] = _c51
    _K[35] = _c27
    _K[36] = _c33
    _K[37] = _c50
    _K[40] = _c53
    _K[41] = _c54
    _K[42] = _c27
    _K[43] = _c33
    _K[44] = _c49
    _K[47] = _c54
    _K[48] = _c53
    _K = numpy.moveaxis(_K.reshape((7, 7) + shape), (0, 1), (-2, -1))
    return _M, _C, _K


def impedance_input_matrices(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Input matrices [B0; Hu] and [B1; Hd] of the coordinates and internal states [q; w].

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    B0 : numpy.ndarray, shape (..., 7, 8)
    B1 : numpy.ndarray, shape (..., 7, 8)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _c16 = (1/2)*track
    _c55 = -b
    _c56 = -_c16
    _B0 = numpy.zeros((56,) + shape)
    _B0[4] = 1
    _B0[5] = 1
    _B0[6] = 1
    _B0[7] = 1
    _B0[12] = a
    _B0[13] = a
    _B0[14] = _c55
    _B0[15] = _c55
    _B0[20] = _c16
    _B0[21] = _c56
    _B0[22] = _c16
    _B0[23] = _c56
    _B0[24] = k_t
    _B0[28] = -1
    _B0[33] = k_t
    _B0[37] = -1
    _B0[42] = k_t
    _B0[46] = -1
    _B0[51] = k_t
    _B0[55] = -1
    _B0 = numpy.moveaxis(_B0.reshape((7, 8) + shape), (0, 1), (-2, -1))
    _B1 = numpy.zeros((56,) + shape)
    _B1[24] = c_t
    _B1[33] = c_t
    _B1[42] = c_t
    _B1[51] = c_t
    _B1 = numpy.moveaxis(_B1.reshape((7, 8) + shape), (0, 1), (-2, -1))
    return _B0, _B1


def output_maps(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Output maps of y = Cq x + Cv x' + Ca x'' + Du u + Dd u' over x = [q; w] (used for the transfer functions).

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    Cq : numpy.ndarray, shape (..., 17, 7)
    Cv : numpy.ndarray, shape (..., 17, 7)
    Ca : numpy.ndarray, shape (..., 17, 7)
    Du : numpy.ndarray, shape (..., 17, 8)
    Dd : numpy.ndarray, shape (..., 17, 8)
    """
    m_s = numpy.asarray(m_s, dtype=float)
    I_roll = numpy.asarray(I_roll, dtype=float)
    I_pitch = numpy.asarray(I_pitch, dtype=float)
    m_u = numpy.asarray(m_u, dtype=float)
    k_sf = numpy.asarray(k_sf, dtype=float)
    k_sr = numpy.asarray(k_sr, dtype=float)
    c_s = numpy.asarray(c_s, dtype=float)
    k_t = numpy.asarray(k_t, dtype=float)
    c_t = numpy.asarray(c_t, dtype=float)
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    track = numpy.asarray(track, dtype=float)
    x_d = numpy.asarray(x_d, dtype=float)
    y_d = numpy.asarray(y_d, dtype=float)
    k_arb_f = numpy.asarray(k_arb_f, dtype=float)
    k_arb_r = numpy.asarray(k_arb_r, dtype=float)
    shape = numpy.broadcast_shapes(numpy.shape(m_s), numpy.shape(I_roll), numpy.shape(I_pitch), numpy.shape(m_u), numpy.shape(k_sf), numpy.shape(k_sr), numpy.shape(c_s), numpy.shape(k_t), numpy.shape(c_t), numpy.shape(a), numpy.shape(b), numpy.shape(track), numpy.shape(x_d), numpy.shape(y_d), numpy.shape(k_arb_f), numpy.shape(k_arb_r))
    _c16 = (1/2)*track
    _c55 = -b
    _c56 = -_c16
    _Cq = numpy.zeros((119,) + shape)
    _Cq[0] = 1
    _Cq[8] = 1
    _Cq[16] = 1
    _Cq[21] = 1
    _Cq[22] = a
    _Cq[23] = _c16
    _Cq[28] = 1
    _Cq[29] = a
    _Cq[30] = _c16
    _Cq[31] = -1
    _Cq[38] = 1
    _Cq[42] = 1
    _Cq[43] = a
    _Cq[44] = _c56
    _Cq[49] = 1
    _Cq[50] = a
    _Cq[51] = _c56
    _Cq[53] = -1
    _Cq[60] = 1
    _Cq[63] = 1
    _Cq[64] = _c55
    _Cq[65] = _c16
    _Cq[70] = 1
    _Cq[71] = _c55
    _Cq[72] = _c16
    _Cq[75] = -1
    _Cq[82] = 1
    _Cq[84] = 1
    _Cq[85] = _c55
    _Cq[86] = _c56
    _Cq[91] = 1
    _Cq[92] = _c55
    _Cq[93] = _c56
    _Cq[97] = -1
    _Cq[104] = 1
    _Cq = numpy.moveaxis(_Cq.reshape((17, 7) + shape), (0, 1), (-2, -1))
    _Cv = numpy.zeros((119,) + shape)
    _Cv = numpy.moveaxis(_Cv.reshape((17, 7) + shape), (0, 1), (-2, -1))
    _Ca = numpy.zeros((119,) + shape)
    _Ca[105] = 1
    _Ca[112] = 1
    _Ca[113] = x_d
    _Ca[114] = y_d
    _Ca = numpy.moveaxis(_Ca.reshape((17, 7) + shape), (0, 1), (-2, -1))
    _Du = numpy.zeros((136,) + shape)
    _Du[40] = -1
    _Du[65] = -1
    _Du[90] = -1
    _Du[115] = -1
    _Du = numpy.moveaxis(_Du.reshape((17, 8) + shape), (0, 1), (-2, -1))
    _Dd = numpy.zeros((136,) + shape)
    _Dd = numpy.moveaxis(_Dd.reshape((17, 8) + shape), (0, 1), (-2, -1))
    return _Cq, _Cv, _Ca, _Du, _Dd



def static_residual(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'full_car' has its static equilibrium in closed form, so it has no static_residual; call static_equilibrium() for the operating point.")


def static_jacobian(coordinates, **params):
    """Not generated: the static equilibrium of this model is in closed form.

    Raises
    ------
    ValueError
        Always, saying why.
    """
    raise ValueError("model 'full_car' has its static equilibrium in closed form, so it has no static_jacobian; call static_equilibrium() for the operating point.")


def rhs_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m_s = params[_i, 0]
        I_roll = params[_i, 1]
        I_pitch = params[_i, 2]
        m_u = params[_i, 3]
        k_sf = params[_i, 4]
        k_sr = params[_i, 5]
        c_s = params[_i, 6]
        k_t = params[_i, 7]
        c_t = params[_i, 8]
        a = params[_i, 9]
        b = params[_i, 10]
        track = params[_i, 11]
        k_arb_f = params[_i, 14]
        k_arb_r = params[_i, 15]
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
        _c0 = 4*c_s
        _c1 = a*c_s
        _c2 = 2*_c1
        _c3 = b*c_s
        _c4 = 2*_c3
        _c7 = a**2
        _c8 = 2*c_s
        _c9 = _c7*_c8
        _c10 = b**2
        _c11 = _c10*_c8
        _c14 = track**2
        _c15 = _c14*c_s
        _c16 = (1/2)*track
        _c17 = _c16*c_s
        _c20 = 2*k_sf
        _c21 = 2*k_sr
        _c23 = _c20*a
        _c28 = _c20*_c7
        _c29 = _c10*_c21
        _c31 = a*k_sf
        _c33 = b*k_sr
        _c34 = (1/2)*k_arb_f
        _c35 = _c14*_c34
        _c36 = (1/2)*k_arb_r
        _c37 = _c14*_c36
        _c38 = _c14*k_sf
        _c39 = (1/2)*_c38
        _c40 = _c14*k_sr
        _c41 = (1/2)*_c40
        _c43 = _c34*track
        _c44 = _c16*k_sf
        _c47 = _c36*track
        _c48 = _c16*k_sr
        _c57 = 1/m_s
        _c65 = 1/I_pitch
        _c77 = 1/I_roll
        _c96 = 1/m_u
        _c186 = k_sf*z_fl
        _c187 = c_s*z_fl__dot
        _c188 = a*theta
        _c189 = b*theta
        _c190 = k_sf*z_fr
        _c191 = c_s*z_fr__dot
        _c192 = _c190 + _c191 + u_fr
        _c193 = c_s*z_rl__dot + k_sr*z_rl + u_rl
        _c194 = k_sr*z_rr
        _c195 = c_s*z_rr__dot
        _c196 = _c194 + _c195 + u_rr
        _c197 = _c57*(-_c0*z__dot + _c186 + _c187 - _c188*_c20 + _c189*_c21 + _c192 + _c193 + _c196 - _c2*theta__dot - _c20*z - _c21*z + _c4*theta__dot + u_fl)
        _c198 = _c65*(-_c11*theta__dot - _c2*z__dot - _c23*z - _c28*theta - _c29*theta - _c3*z_rl__dot - _c3*z_rr__dot - _c33*z_rl - _c33*z_rr - _c9*theta__dot + a*c_s*z_fl__dot + a*c_s*z_fr__dot + a*k_sf*z_fl + a*k_sf*z_fr + a*u_fl + a*u_fr + 2*b*c_s*z__dot + 2*b*k_sr*z - b*u_rl - b*u_rr)
        _c199 = _c77*(-_c15*phi__dot - _c16*_c190 - _c16*_c191 - _c16*_c194 - _c16*_c195 - _c16*u_fr - _c16*u_rr - _c35*phi - _c37*phi - _c39*phi - _c41*phi - _c43*z_fr - _c47*z_rr + (1/2)*c_s*track*z_fl__dot + (1/2)*c_s*track*z_rl__dot + (1/2)*k_arb_f*track*z_fl + (1/2)*k_arb_r*track*z_rl + (1/2)*k_sf*track*z_fl + (1/2)*k_sr*track*z_rl + (1/2)*track*u_fl + (1/2)*track*u_rl)
        _c200 = _c17*phi__dot
        _c201 = _c200 - _c34*z_fl + _c34*z_fr + _c43*phi + _c44*phi
        _c202 = -c_s*z__dot
        _c203 = _c36*z_rl
        _c204 = _c36*z_rr
        _c205 = _c47*phi
        _c206 = _c48*phi
        _c207 = _c202 + _c3*theta__dot + _c33*theta - k_sr*z
        out[_i, 0] = z__dot
        out[_i, 1] = theta__dot
        out[_i, 2] = phi__dot
        out[_i, 3] = z_fl__dot
        out[_i, 4] = z_fr__dot
        out[_i, 5] = z_rl__dot
        out[_i, 6] = z_rr__dot
        out[_i, 7] = _c197
        out[_i, 8] = _c198
        out[_i, 9] = _c199
        out[_i, 10] = _c96*(_c1*theta__dot - _c186 - _c187 + _c201 + _c31*theta + c_s*z__dot + c_t*r_fl__dot - c_t*z_fl__dot + k_sf*z + k_t*r_fl - k_t*z_fl - u_fl)
        out[_i, 11] = _c96*(-_c192 - _c201 - _c202 + a*c_s*theta__dot + a*k_sf*theta + c_t*r_fr__dot - c_t*z_fr__dot + k_sf*z + k_t*r_fr - k_t*z_fr)
        out[_i, 12] = _c96*(-_c193 + _c200 - _c203 + _c204 + _c205 + _c206 - _c207 + c_t*r_rl__dot - c_t*z_rl__dot + k_t*r_rl - k_t*z_rl)
        out[_i, 13] = _c96*(-_c196 - _c200 + _c203 - _c204 - _c205 - _c206 - _c207 + c_t*r_rr__dot - c_t*z_rr__dot + k_t*r_rr - k_t*z_rr)


def rhs_jacobian_kernel(state, inputs, input_rates, params, out):
    """Row by row, rhs_jacobian of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m_s = params[_i, 0]
        I_roll = params[_i, 1]
        I_pitch = params[_i, 2]
        m_u = params[_i, 3]
        k_sf = params[_i, 4]
        k_sr = params[_i, 5]
        c_s = params[_i, 6]
        k_t = params[_i, 7]
        c_t = params[_i, 8]
        a = params[_i, 9]
        b = params[_i, 10]
        track = params[_i, 11]
        k_arb_f = params[_i, 14]
        k_arb_r = params[_i, 15]
        _c0 = 4*c_s
        _c1 = a*c_s
        _c2 = 2*_c1
        _c3 = b*c_s
        _c4 = 2*_c3
        _c5 = _c2 - _c4
        _c7 = a**2
        _c8 = 2*c_s
        _c9 = _c7*_c8
        _c10 = b**2
        _c11 = _c10*_c8
        _c12 = _c11 + _c9
        _c14 = track**2
        _c15 = _c14*c_s
        _c16 = (1/2)*track
        _c17 = _c16*c_s
        _c19 = c_s + c_t
        _c20 = 2*k_sf
        _c21 = 2*k_sr
        _c22 = _c20 + _c21
        _c23 = _c20*a
        _c24 = _c21*b
        _c25 = _c23 - _c24
        _c28 = _c20*_c7
        _c29 = _c10*_c21
        _c30 = _c28 + _c29
        _c31 = a*k_sf
        _c33 = b*k_sr
        _c34 = (1/2)*k_arb_f
        _c35 = _c14*_c34
        _c36 = (1/2)*k_arb_r
        _c37 = _c14*_c36
        _c38 = _c14*k_sf
        _c39 = (1/2)*_c38
        _c40 = _c14*k_sr
        _c41 = (1/2)*_c40
        _c42 = _c35 + _c37 + _c39 + _c41
        _c43 = _c34*track
        _c44 = _c16*k_sf
        _c45 = _c43 + _c44
        _c46 = -_c45
        _c47 = _c36*track
        _c48 = _c16*k_sr
        _c49 = _c47 + _c48
        _c50 = -_c49
        _c51 = _c34 + k_sf + k_t
        _c53 = _c36 + k_sr + k_t
        _c57 = 1/m_s
        _c60 = _c57*k_sf
        _c61 = _c57*k_sr
        _c62 = -_c0*_c57
        _c64 = _c57*c_s
        _c65 = 1/I_pitch
        _c68 = _c31*_c65
        _c69 = -_c33*_c65
        _c72 = _c1*_c65
        _c73 = _c3*_c65
        _c74 = -_c73
        _c77 = 1/I_roll
        _c92 = _c15*_c77
        _c93 = -_c92
        _c94 = _c17*_c77
        _c95 = -_c94
        _c96 = 1/m_u
        _c97 = _c96*k_sf
        _c98 = _c31*_c96
        _c103 = _c34*_c96
        _c104 = _c96*c_s
        _c105 = _c1*_c96
        _c106 = _c104*_c16
        _c109 = -_c106
        _c110 = _c96*k_sr
        _c111 = -_c33*_c96
        _c114 = _c36*_c96
        _c115 = -_c3*_c96
        _c130 = -_c22*_c57
        _c131 = -_c25
        _c132 = _c131*_c57
        _c133 = -_c5
        _c134 = _c133*_c57
        _c208 = -_c51*_c96
        _c209 = -_c19*_c96
        _c210 = -_c53*_c96
        out[_i, 0, 7] = 1
        out[_i, 1, 8] = 1
        out[_i, 2, 9] = 1
        out[_i, 3, 10] = 1
        out[_i, 4, 11] = 1
        out[_i, 5, 12] = 1
        out[_i, 6, 13] = 1
        out[_i, 7, 0] = _c130
        out[_i, 7, 1] = _c132
        out[_i, 7, 3] = _c60
        out[_i, 7, 4] = _c60
        out[_i, 7, 5] = _c61
        out[_i, 7, 6] = _c61
        out[_i, 7, 7] = _c62
        out[_i, 7, 8] = _c134
        out[_i, 7, 10] = _c64
        out[_i, 7, 11] = _c64
        out[_i, 7, 12] = _c64
        out[_i, 7, 13] = _c64
        out[_i, 8, 0] = _c131*_c65
        out[_i, 8, 1] = -_c30*_c65
        out[_i, 8, 3] = _c68
        out[_i, 8, 4] = _c68
        out[_i, 8, 5] = _c69
        out[_i, 8, 6] = _c69
        out[_i, 8, 7] = _c133*_c65
        out[_i, 8, 8] = -_c12*_c65
        out[_i, 8, 10] = _c72
        out[_i, 8, 11] = _c72
        out[_i, 8, 12] = _c74
        out[_i, 8, 13] = _c74
        out[_i, 9, 2] = -_c42*_c77
        out[_i, 9, 3] = _c45*_c77
        out[_i, 9, 4] = _c46*_c77
        out[_i, 9, 5] = _c49*_c77
        out[_i, 9, 6] = _c50*_c77
        out[_i, 9, 9] = _c93
        out[_i, 9, 10] = _c94
        out[_i, 9, 11] = _c95
        out[_i, 9, 12] = _c94
        out[_i, 9, 13] = _c95
        out[_i, 10, 0] = _c97
        out[_i, 10, 1] = _c98
        out[_i, 10, 2] = _c45*_c96
        out[_i, 10, 3] = _c208
        out[_i, 10, 4] = _c103
        out[_i, 10, 7] = _c104
        out[_i, 10, 8] = _c105
        out[_i, 10, 9] = _c106
        out[_i, 10, 10] = _c209
        out[_i, 11, 0] = _c97
        out[_i, 11, 1] = _c98
        out[_i, 11, 2] = _c46*_c96
        out[_i, 11, 3] = _c103
        out[_i, 11, 4] = _c208
        out[_i, 11, 7] = _c104
        out[_i, 11, 8] = _c105
        out[_i, 11, 9] = _c109
        out[_i, 11, 11] = _c209
        out[_i, 12, 0] = _c110
        out[_i, 12, 1] = _c111
        out[_i, 12, 2] = _c49*_c96
        out[_i, 12, 5] = _c210
        out[_i, 12, 6] = _c114
        out[_i, 12, 7] = _c104
        out[_i, 12, 8] = _c115
        out[_i, 12, 9] = _c106
        out[_i, 12, 12] = _c209
        out[_i, 13, 0] = _c110
        out[_i, 13, 1] = _c111
        out[_i, 13, 2] = _c50*_c96
        out[_i, 13, 5] = _c114
        out[_i, 13, 6] = _c210
        out[_i, 13, 7] = _c104
        out[_i, 13, 8] = _c115
        out[_i, 13, 9] = _c109
        out[_i, 13, 13] = _c209


def outputs_kernel(state, inputs, input_rates, params, out):
    """Row by row, outputs of state[i], inputs[i], input_rates[i] and params[i] into out[i].

    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the
    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.
    """
    for _i in range(state.shape[0]):
        m_s = params[_i, 0]
        I_roll = params[_i, 1]
        I_pitch = params[_i, 2]
        k_sf = params[_i, 4]
        k_sr = params[_i, 5]
        c_s = params[_i, 6]
        a = params[_i, 9]
        b = params[_i, 10]
        track = params[_i, 11]
        x_d = params[_i, 12]
        y_d = params[_i, 13]
        k_arb_f = params[_i, 14]
        k_arb_r = params[_i, 15]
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
        _c0 = 4*c_s
        _c1 = a*c_s
        _c2 = 2*_c1
        _c3 = b*c_s
        _c4 = 2*_c3
        _c7 = a**2
        _c8 = 2*c_s
        _c9 = _c7*_c8
        _c10 = b**2
        _c11 = _c10*_c8
        _c14 = track**2
        _c15 = _c14*c_s
        _c16 = (1/2)*track
        _c20 = 2*k_sf
        _c21 = 2*k_sr
        _c23 = _c20*a
        _c28 = _c20*_c7
        _c29 = _c10*_c21
        _c33 = b*k_sr
        _c34 = (1/2)*k_arb_f
        _c35 = _c14*_c34
        _c36 = (1/2)*k_arb_r
        _c37 = _c14*_c36
        _c38 = _c14*k_sf
        _c39 = (1/2)*_c38
        _c40 = _c14*k_sr
        _c41 = (1/2)*_c40
        _c43 = _c34*track
        _c47 = _c36*track
        _c57 = 1/m_s
        _c65 = 1/I_pitch
        _c77 = 1/I_roll
        _c186 = k_sf*z_fl
        _c187 = c_s*z_fl__dot
        _c188 = a*theta
        _c189 = b*theta
        _c190 = k_sf*z_fr
        _c191 = c_s*z_fr__dot
        _c192 = _c190 + _c191 + u_fr
        _c193 = c_s*z_rl__dot + k_sr*z_rl + u_rl
        _c194 = k_sr*z_rr
        _c195 = c_s*z_rr__dot
        _c196 = _c194 + _c195 + u_rr
        _c197 = _c57*(-_c0*z__dot + _c186 + _c187 - _c188*_c20 + _c189*_c21 + _c192 + _c193 + _c196 - _c2*theta__dot - _c20*z - _c21*z + _c4*theta__dot + u_fl)
        _c198 = _c65*(-_c11*theta__dot - _c2*z__dot - _c23*z - _c28*theta - _c29*theta - _c3*z_rl__dot - _c3*z_rr__dot - _c33*z_rl - _c33*z_rr - _c9*theta__dot + a*c_s*z_fl__dot + a*c_s*z_fr__dot + a*k_sf*z_fl + a*k_sf*z_fr + a*u_fl + a*u_fr + 2*b*c_s*z__dot + 2*b*k_sr*z - b*u_rl - b*u_rr)
        _c199 = _c77*(-_c15*phi__dot - _c16*_c190 - _c16*_c191 - _c16*_c194 - _c16*_c195 - _c16*u_fr - _c16*u_rr - _c35*phi - _c37*phi - _c39*phi - _c41*phi - _c43*z_fr - _c47*z_rr + (1/2)*c_s*track*z_fl__dot + (1/2)*c_s*track*z_rl__dot + (1/2)*k_arb_f*track*z_fl + (1/2)*k_arb_r*track*z_rl + (1/2)*k_sf*track*z_fl + (1/2)*k_sr*track*z_rl + (1/2)*track*u_fl + (1/2)*track*u_rl)
        _c211 = _c16*phi
        _c212 = _c188 + z
        _c213 = _c211 + _c212
        _c214 = -z_fl
        _c215 = -_c211
        _c216 = _c212 + _c215
        _c217 = -z_fr
        _c218 = _c189 - z
        _c219 = _c211 + _c218
        out[_i, 0] = z
        out[_i, 1] = theta
        out[_i, 2] = phi
        out[_i, 3] = _c213
        out[_i, 4] = _c213 + _c214
        out[_i, 5] = -_c214 - r_fl
        out[_i, 6] = _c216
        out[_i, 7] = _c216 + _c217
        out[_i, 8] = -_c217 - r_fr
        out[_i, 9] = -_c189 + _c211 + z
        out[_i, 10] = -_c215 - _c218 - z_rl
        out[_i, 11] = -r_rl + z_rl
        out[_i, 12] = -_c219
        out[_i, 13] = -_c219 - z_rr
        out[_i, 14] = -r_rr + z_rr
        out[_i, 15] = _c197
        out[_i, 16] = _c197 + _c198*x_d + _c199*y_d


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
        m_u = params[3, _i]
        k_sf = params[4, _i]
        k_sr = params[5, _i]
        c_s = params[6, _i]
        k_t = params[7, _i]
        c_t = params[8, _i]
        a = params[9, _i]
        b = params[10, _i]
        track = params[11, _i]
        k_arb_f = params[14, _i]
        k_arb_r = params[15, _i]
        _c0 = 4*c_s
        _c1 = a*c_s
        _c2 = 2*_c1
        _c3 = b*c_s
        _c4 = 2*_c3
        _c5 = _c2 - _c4
        _c7 = a**2
        _c8 = 2*c_s
        _c9 = _c7*_c8
        _c10 = b**2
        _c11 = _c10*_c8
        _c12 = _c11 + _c9
        _c14 = track**2
        _c15 = _c14*c_s
        _c16 = (1/2)*track
        _c17 = _c16*c_s
        _c19 = c_s + c_t
        _c20 = 2*k_sf
        _c21 = 2*k_sr
        _c22 = _c20 + _c21
        _c23 = _c20*a
        _c24 = _c21*b
        _c25 = _c23 - _c24
        _c28 = _c20*_c7
        _c29 = _c10*_c21
        _c30 = _c28 + _c29
        _c31 = a*k_sf
        _c33 = b*k_sr
        _c34 = (1/2)*k_arb_f
        _c36 = (1/2)*k_arb_r
        _c38 = _c14*k_sf
        _c40 = _c14*k_sr
        _c57 = 1/m_s
        _c58 = -_c22*_c57
        _c59 = -_c25*_c57
        _c60 = _c57*k_sf
        _c61 = _c57*k_sr
        _c62 = -_c0*_c57
        _c63 = -_c5*_c57
        _c64 = _c57*c_s
        _c65 = 1/I_pitch
        _c66 = -_c25*_c65
        _c67 = -_c30*_c65
        _c68 = _c31*_c65
        _c69 = -_c33*_c65
        _c70 = -_c5*_c65
        _c71 = -_c12*_c65
        _c72 = _c1*_c65
        _c73 = _c3*_c65
        _c74 = -_c73
        _c75 = _c14*k_arb_f
        _c76 = _c14*k_arb_r
        _c77 = 1/I_roll
        _c78 = (1/2)*_c77
        _c79 = -_c78*(_c38 + _c40 + _c75 + _c76)
        _c80 = k_arb_f*track
        _c81 = k_sf*track
        _c82 = _c80 + _c81
        _c83 = -_c82
        _c84 = -_c78*_c83
        _c85 = -_c78*_c82
        _c86 = k_arb_r*track
        _c87 = k_sr*track
        _c88 = _c86 + _c87
        _c89 = -_c88
        _c90 = -_c78*_c89
        _c91 = -_c78*_c88
        _c92 = _c15*_c77
        _c93 = -_c92
        _c94 = _c17*_c77
        _c95 = -_c94
        _c96 = 1/m_u
        _c97 = _c96*k_sf
        _c98 = _c31*_c96
        _c99 = (1/2)*_c96
        _c100 = -_c83*_c99
        _c101 = 2*k_t
        _c102 = -_c99*(_c101 + _c20 + k_arb_f)
        _c103 = _c34*_c96
        _c104 = _c96*c_s
        _c105 = _c1*_c96
        _c106 = _c104*_c16
        _c107 = -_c19*_c96
        _c108 = -_c82*_c99
        _c109 = -_c106
        _c110 = _c96*k_sr
        _c111 = -_c33*_c96
        _c112 = -_c89*_c99
        _c113 = -_c99*(_c101 + _c21 + k_arb_r)
        _c114 = _c36*_c96
        _c115 = -_c3*_c96
        _c116 = -_c88*_c99
        out[_i, 0, 7] = 1
        out[_i, 1, 8] = 1
        out[_i, 2, 9] = 1
        out[_i, 3, 10] = 1
        out[_i, 4, 11] = 1
        out[_i, 5, 12] = 1
        out[_i, 6, 13] = 1
        out[_i, 7, 0] = _c58
        out[_i, 7, 1] = _c59
        out[_i, 7, 3] = _c60
        out[_i, 7, 4] = _c60
        out[_i, 7, 5] = _c61
        out[_i, 7, 6] = _c61
        out[_i, 7, 7] = _c62
        out[_i, 7, 8] = _c63
        out[_i, 7, 10] = _c64
        out[_i, 7, 11] = _c64
        out[_i, 7, 12] = _c64
        out[_i, 7, 13] = _c64
        out[_i, 8, 0] = _c66
        out[_i, 8, 1] = _c67
        out[_i, 8, 3] = _c68
        out[_i, 8, 4] = _c68
        out[_i, 8, 5] = _c69
        out[_i, 8, 6] = _c69
        out[_i, 8, 7] = _c70
        out[_i, 8, 8] = _c71
        out[_i, 8, 10] = _c72
        out[_i, 8, 11] = _c72
        out[_i, 8, 12] = _c74
        out[_i, 8, 13] = _c74
        out[_i, 9, 2] = _c79
        out[_i, 9, 3] = _c84
        out[_i, 9, 4] = _c85
        out[_i, 9, 5] = _c90
        out[_i, 9, 6] = _c91
        out[_i, 9, 9] = _c93
        out[_i, 9, 10] = _c94
        out[_i, 9, 11] = _c95
        out[_i, 9, 12] = _c94
        out[_i, 9, 13] = _c95
        out[_i, 10, 0] = _c97
        out[_i, 10, 1] = _c98
        out[_i, 10, 2] = _c100
        out[_i, 10, 3] = _c102
        out[_i, 10, 4] = _c103
        out[_i, 10, 7] = _c104
        out[_i, 10, 8] = _c105
        out[_i, 10, 9] = _c106
        out[_i, 10, 10] = _c107
        out[_i, 11, 0] = _c97
        out[_i, 11, 1] = _c98
        out[_i, 11, 2] = _c108
        out[_i, 11, 3] = _c103
        out[_i, 11, 4] = _c102
        out[_i, 11, 7] = _c104
        out[_i, 11, 8] = _c105
        out[_i, 11, 9] = _c109
        out[_i, 11, 11] = _c107
        out[_i, 12, 0] = _c110
        out[_i, 12, 1] = _c111
        out[_i, 12, 2] = _c112
        out[_i, 12, 5] = _c113
        out[_i, 12, 6] = _c114
        out[_i, 12, 7] = _c104
        out[_i, 12, 8] = _c115
        out[_i, 12, 9] = _c106
        out[_i, 12, 12] = _c107
        out[_i, 13, 0] = _c110
        out[_i, 13, 1] = _c111
        out[_i, 13, 2] = _c116
        out[_i, 13, 5] = _c114
        out[_i, 13, 6] = _c113
        out[_i, 13, 7] = _c104
        out[_i, 13, 8] = _c115
        out[_i, 13, 9] = _c109
        out[_i, 13, 13] = _c107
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
            out[_i, 7, 2] = 0.0
            out[_i, 7, 9] = 0.0
            out[_i, 8, 2] = 0.0
            out[_i, 8, 9] = 0.0
            out[_i, 9, 0] = 0.0
            out[_i, 9, 1] = 0.0
            out[_i, 9, 7] = 0.0
            out[_i, 9, 8] = 0.0
            out[_i, 10, 5] = 0.0
            out[_i, 10, 6] = 0.0
            out[_i, 10, 11] = 0.0
            out[_i, 10, 12] = 0.0
            out[_i, 10, 13] = 0.0
            out[_i, 11, 5] = 0.0
            out[_i, 11, 6] = 0.0
            out[_i, 11, 10] = 0.0
            out[_i, 11, 12] = 0.0
            out[_i, 11, 13] = 0.0
            out[_i, 12, 3] = 0.0
            out[_i, 12, 4] = 0.0
            out[_i, 12, 10] = 0.0
            out[_i, 12, 11] = 0.0
            out[_i, 12, 13] = 0.0
            out[_i, 13, 3] = 0.0
            out[_i, 13, 4] = 0.0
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
        m_u = params[3, _i]
        c_s = params[6, _i]
        k_t = params[7, _i]
        c_t = params[8, _i]
        a = params[9, _i]
        b = params[10, _i]
        track = params[11, _i]
        _c1 = a*c_s
        _c3 = b*c_s
        _c16 = (1/2)*track
        _c57 = 1/m_s
        _c64 = _c57*c_s
        _c65 = 1/I_pitch
        _c72 = _c1*_c65
        _c73 = _c3*_c65
        _c77 = 1/I_roll
        _c96 = 1/m_u
        _c104 = _c96*c_s
        _c117 = _c96*c_t
        _c118 = _c117*_c64
        _c119 = _c117*_c72
        _c120 = -_c117*_c73
        _c121 = _c65*a
        _c122 = -_c65*b
        _c123 = _c16*_c77
        _c124 = _c104*_c123*c_t
        _c125 = -_c124
        _c126 = -_c123
        _c127 = c_s*c_t
        _c128 = (-_c127 - c_t**2 + k_t*m_u)/m_u**2
        _c129 = -_c96
        out[_i, 3, 0] = _c117
        out[_i, 4, 1] = _c117
        out[_i, 5, 2] = _c117
        out[_i, 6, 3] = _c117
        out[_i, 7, 0] = _c118
        out[_i, 7, 1] = _c118
        out[_i, 7, 2] = _c118
        out[_i, 7, 3] = _c118
        out[_i, 7, 4] = _c57
        out[_i, 7, 5] = _c57
        out[_i, 7, 6] = _c57
        out[_i, 7, 7] = _c57
        out[_i, 8, 0] = _c119
        out[_i, 8, 1] = _c119
        out[_i, 8, 2] = _c120
        out[_i, 8, 3] = _c120
        out[_i, 8, 4] = _c121
        out[_i, 8, 5] = _c121
        out[_i, 8, 6] = _c122
        out[_i, 8, 7] = _c122
        out[_i, 9, 0] = _c124
        out[_i, 9, 1] = _c125
        out[_i, 9, 2] = _c124
        out[_i, 9, 3] = _c125
        out[_i, 9, 4] = _c123
        out[_i, 9, 5] = _c126
        out[_i, 9, 6] = _c123
        out[_i, 9, 7] = _c126
        out[_i, 10, 0] = _c128
        out[_i, 10, 4] = _c129
        out[_i, 11, 1] = _c128
        out[_i, 11, 5] = _c129
        out[_i, 12, 2] = _c128
        out[_i, 12, 6] = _c129
        out[_i, 13, 3] = _c128
        out[_i, 13, 7] = _c129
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
        k_sf = params[4, _i]
        k_sr = params[5, _i]
        c_s = params[6, _i]
        a = params[9, _i]
        b = params[10, _i]
        track = params[11, _i]
        x_d = params[12, _i]
        y_d = params[13, _i]
        k_arb_f = params[14, _i]
        k_arb_r = params[15, _i]
        _c0 = 4*c_s
        _c1 = a*c_s
        _c2 = 2*_c1
        _c3 = b*c_s
        _c4 = 2*_c3
        _c5 = _c2 - _c4
        _c7 = a**2
        _c8 = 2*c_s
        _c9 = _c7*_c8
        _c10 = b**2
        _c11 = _c10*_c8
        _c14 = track**2
        _c15 = _c14*c_s
        _c16 = (1/2)*track
        _c20 = 2*k_sf
        _c21 = 2*k_sr
        _c22 = _c20 + _c21
        _c23 = _c20*a
        _c24 = _c21*b
        _c25 = _c23 - _c24
        _c28 = _c20*_c7
        _c29 = _c10*_c21
        _c38 = _c14*k_sf
        _c40 = _c14*k_sr
        _c55 = -b
        _c56 = -_c16
        _c57 = 1/m_s
        _c60 = _c57*k_sf
        _c61 = _c57*k_sr
        _c62 = -_c0*_c57
        _c64 = _c57*c_s
        _c65 = 1/I_pitch
        _c75 = _c14*k_arb_f
        _c76 = _c14*k_arb_r
        _c77 = 1/I_roll
        _c78 = (1/2)*_c77
        _c80 = k_arb_f*track
        _c81 = k_sf*track
        _c86 = k_arb_r*track
        _c87 = k_sr*track
        _c92 = _c15*_c77
        _c130 = -_c22*_c57
        _c131 = -_c25
        _c132 = _c131*_c57
        _c133 = -_c5
        _c134 = _c133*_c57
        _c135 = I_pitch*_c20
        _c136 = I_pitch*_c21
        _c137 = m_s*x_d
        _c138 = _c137*_c23
        _c139 = _c57*_c65
        _c140 = _c139*(-_c135 - _c136 - _c138 + 2*b*k_sr*m_s*x_d)
        _c141 = _c139*(-I_pitch*_c23 + 2*I_pitch*b*k_sr - _c137*_c28 - _c137*_c29)
        _c142 = _c78*(-_c38*y_d - _c40*y_d - _c75*y_d - _c76*y_d)
        _c143 = I_pitch*m_s*y_d
        _c144 = _c143*_c80
        _c145 = _c143*_c81
        _c146 = I_roll*_c135 + I_roll*_c138
        _c147 = _c139*_c78
        _c148 = _c147*(_c144 + _c145 + _c146)
        _c149 = _c147*(-_c144 - _c145 + _c146)
        _c150 = I_roll*_c137*_c24
        _c151 = _c143*_c86 + _c143*_c87
        _c152 = _c147*(I_roll*_c136 - _c150 + _c151)
        _c153 = _c147*(2*I_pitch*I_roll*k_sr - _c150 - _c151)
        _c154 = _c137*_c2
        _c155 = _c139*(-I_pitch*_c0 - _c154 + 2*b*c_s*m_s*x_d)
        _c156 = _c139*(-I_pitch*_c2 + 2*I_pitch*b*c_s - _c11*_c137 - _c137*_c9)
        _c157 = -_c92*y_d
        _c158 = _c143*track
        _c159 = _c158*c_s
        _c160 = I_pitch*I_roll
        _c161 = _c160*_c8
        _c162 = I_roll*_c154
        _c163 = _c161 + _c162
        _c164 = _c147*(_c159 + _c163)
        _c165 = _c147*(-_c159 + _c163)
        _c166 = I_roll*_c137*_c4
        _c167 = _c147*(_c159 + _c161 - _c166)
        _c168 = _c147*(2*I_pitch*I_roll*c_s - _c159 - _c166)
        out[_i, 0, 0] = 1
        out[_i, 1, 1] = 1
        out[_i, 2, 2] = 1
        out[_i, 3, 0] = 1
        out[_i, 3, 1] = a
        out[_i, 3, 2] = _c16
        out[_i, 4, 0] = 1
        out[_i, 4, 1] = a
        out[_i, 4, 2] = _c16
        out[_i, 4, 3] = -1
        out[_i, 5, 3] = 1
        out[_i, 6, 0] = 1
        out[_i, 6, 1] = a
        out[_i, 6, 2] = _c56
        out[_i, 7, 0] = 1
        out[_i, 7, 1] = a
        out[_i, 7, 2] = _c56
        out[_i, 7, 4] = -1
        out[_i, 8, 4] = 1
        out[_i, 9, 0] = 1
        out[_i, 9, 1] = _c55
        out[_i, 9, 2] = _c16
        out[_i, 10, 0] = 1
        out[_i, 10, 1] = _c55
        out[_i, 10, 2] = _c16
        out[_i, 10, 5] = -1
        out[_i, 11, 5] = 1
        out[_i, 12, 0] = 1
        out[_i, 12, 1] = _c55
        out[_i, 12, 2] = _c56
        out[_i, 13, 0] = 1
        out[_i, 13, 1] = _c55
        out[_i, 13, 2] = _c56
        out[_i, 13, 6] = -1
        out[_i, 14, 6] = 1
        out[_i, 15, 0] = _c130
        out[_i, 15, 1] = _c132
        out[_i, 15, 3] = _c60
        out[_i, 15, 4] = _c60
        out[_i, 15, 5] = _c61
        out[_i, 15, 6] = _c61
        out[_i, 15, 7] = _c62
        out[_i, 15, 8] = _c134
        out[_i, 15, 10] = _c64
        out[_i, 15, 11] = _c64
        out[_i, 15, 12] = _c64
        out[_i, 15, 13] = _c64
        out[_i, 16, 0] = _c140
        out[_i, 16, 1] = _c141
        out[_i, 16, 2] = _c142
        out[_i, 16, 3] = _c148
        out[_i, 16, 4] = _c149
        out[_i, 16, 5] = _c152
        out[_i, 16, 6] = _c153
        out[_i, 16, 7] = _c155
        out[_i, 16, 8] = _c156
        out[_i, 16, 9] = _c157
        out[_i, 16, 10] = _c164
        out[_i, 16, 11] = _c165
        out[_i, 16, 12] = _c167
        out[_i, 16, 13] = _c168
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
            out[_i, 3, 3] = 0.0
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
            out[_i, 6, 4] = 0.0
            out[_i, 6, 5] = 0.0
            out[_i, 6, 6] = 0.0
            out[_i, 6, 7] = 0.0
            out[_i, 6, 8] = 0.0
            out[_i, 6, 9] = 0.0
            out[_i, 6, 10] = 0.0
            out[_i, 6, 11] = 0.0
            out[_i, 6, 12] = 0.0
            out[_i, 6, 13] = 0.0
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
            out[_i, 9, 5] = 0.0
            out[_i, 9, 6] = 0.0
            out[_i, 9, 7] = 0.0
            out[_i, 9, 8] = 0.0
            out[_i, 9, 9] = 0.0
            out[_i, 9, 10] = 0.0
            out[_i, 9, 11] = 0.0
            out[_i, 9, 12] = 0.0
            out[_i, 9, 13] = 0.0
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
            out[_i, 12, 6] = 0.0
            out[_i, 12, 7] = 0.0
            out[_i, 12, 8] = 0.0
            out[_i, 12, 9] = 0.0
            out[_i, 12, 10] = 0.0
            out[_i, 12, 11] = 0.0
            out[_i, 12, 12] = 0.0
            out[_i, 12, 13] = 0.0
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
            out[_i, 15, 2] = 0.0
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
        m_u = params[3, _i]
        c_s = params[6, _i]
        c_t = params[8, _i]
        a = params[9, _i]
        b = params[10, _i]
        track = params[11, _i]
        x_d = params[12, _i]
        y_d = params[13, _i]
        _c1 = a*c_s
        _c2 = 2*_c1
        _c3 = b*c_s
        _c4 = 2*_c3
        _c57 = 1/m_s
        _c64 = _c57*c_s
        _c65 = 1/I_pitch
        _c77 = 1/I_roll
        _c78 = (1/2)*_c77
        _c96 = 1/m_u
        _c117 = _c96*c_t
        _c118 = _c117*_c64
        _c127 = c_s*c_t
        _c137 = m_s*x_d
        _c139 = _c57*_c65
        _c143 = I_pitch*m_s*y_d
        _c147 = _c139*_c78
        _c154 = _c137*_c2
        _c158 = _c143*track
        _c160 = I_pitch*I_roll
        _c162 = I_roll*_c154
        _c166 = I_roll*_c137*_c4
        _c169 = _c127*_c158
        _c170 = 2*_c160
        _c171 = _c127*_c170
        _c172 = _c162*c_t + _c171
        _c173 = _c147*_c96
        _c174 = _c173*(_c169 + _c172)
        _c175 = _c173*(-_c169 + _c172)
        _c176 = _c166*c_t
        _c177 = _c173*(_c169 + _c171 - _c176)
        _c178 = _c173*(2*I_pitch*I_roll*c_s*c_t - _c169 - _c176)
        _c179 = 2*I_roll*_c137
        _c180 = _c170 + _c179*a
        _c181 = _c147*(_c158 + _c180)
        _c182 = _c147*(-_c158 + _c180)
        _c183 = _c179*b
        _c184 = _c147*(_c158 + _c170 - _c183)
        _c185 = _c147*(2*I_pitch*I_roll - _c158 - _c183)
        out[_i, 5, 0] = -1
        out[_i, 8, 1] = -1
        out[_i, 11, 2] = -1
        out[_i, 14, 3] = -1
        out[_i, 15, 0] = _c118
        out[_i, 15, 1] = _c118
        out[_i, 15, 2] = _c118
        out[_i, 15, 3] = _c118
        out[_i, 15, 4] = _c57
        out[_i, 15, 5] = _c57
        out[_i, 15, 6] = _c57
        out[_i, 15, 7] = _c57
        out[_i, 16, 0] = _c174
        out[_i, 16, 1] = _c175
        out[_i, 16, 2] = _c177
        out[_i, 16, 3] = _c178
        out[_i, 16, 4] = _c181
        out[_i, 16, 5] = _c182
        out[_i, 16, 6] = _c184
        out[_i, 16, 7] = _c185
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
            out[_i, 4, 0] = 0.0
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
            out[_i, 7, 1] = 0.0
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
            out[_i, 10, 2] = 0.0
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
            out[_i, 13, 3] = 0.0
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


def tf_den(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Denominator det(M s^2 + C s + K), highest power of s first (numeric minor expansion).

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    den : numpy.ndarray, shape (..., denominator degree + 1)
    """
    params = dict(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, m_u=m_u, k_sf=k_sf, k_sr=k_sr, c_s=c_s, k_t=k_t, c_t=c_t, a=a, b=b, track=track, x_d=x_d, y_d=y_d, k_arb_f=k_arb_f, k_arb_r=k_arb_r)
    return _tf_den(params)


def tf_num(*, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Numerators of every output/input pair, highest power first, zero-padded to the denominator's length.

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    num : numpy.ndarray, shape (..., outputs, inputs, denominator degree + 1)
    """
    params = dict(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, m_u=m_u, k_sf=k_sf, k_sr=k_sr, c_s=c_s, k_t=k_t, c_t=c_t, a=a, b=b, track=track, x_d=x_d, y_d=y_d, k_arb_f=k_arb_f, k_arb_r=k_arb_r)
    return _tf_num(params)


def tf_pair(output, input, *, m_s=1500.0, I_roll=460.0, I_pitch=2160.0, m_u=59.0, k_sf=35000.0, k_sr=38000.0, c_s=1000.0, k_t=190000.0, c_t=10.0, a=1.4, b=1.7, track=3.0, x_d=0.3, y_d=0.4, k_arb_f=0.0, k_arb_r=0.0, equilibrium=None):
    """Numerator and denominator of one output/input pair (names as in OUTPUTS, INPUTS).

    Parameters
    ----------
    m_s : float or array_like, default 1500.0
        sprung mass (body) [kg]
    I_roll : float or array_like, default 460.0
        body roll moment of inertia about the CG [kg*m**2]
    I_pitch : float or array_like, default 2160.0
        body pitch moment of inertia about the CG [kg*m**2]
    m_u : float or array_like, default 59.0
        unsprung mass per corner [kg]
    k_sf : float or array_like, default 35000.0
        front suspension spring rate per corner [N/m]
    k_sr : float or array_like, default 38000.0
        rear suspension spring rate per corner [N/m]
    c_s : float or array_like, default 1000.0
        suspension damping per corner [N*s/m]
    k_t : float or array_like, default 190000.0
        tyre vertical stiffness per corner [N/m]
    c_t : float or array_like, default 10.0
        tyre damping per corner [N*s/m]
    a : float or array_like, default 1.4
        CG to front axle [m]
    b : float or array_like, default 1.7
        CG to rear axle [m]
    track : float or array_like, default 3.0
        track width (left to right wheel centre) [m]
    x_d : float or array_like, default 0.3
        driver seat position ahead of the CG [m]
    y_d : float or array_like, default 0.4
        driver seat position left of the CG [m]
    k_arb_f : float or array_like, default 0.0
        front anti-roll bar rate at the wheels in roll [N/m]
    k_arb_r : float or array_like, default 0.0
        rear anti-roll bar rate at the wheels in roll [N/m]
    equilibrium : array_like, optional
        Not used: the operating point is in closed form (see static_equilibrium).

    Returns
    -------
    (num, den) : tuple of numpy.ndarray
    """
    params = dict(m_s=m_s, I_roll=I_roll, I_pitch=I_pitch, m_u=m_u, k_sf=k_sf, k_sr=k_sr, c_s=c_s, k_t=k_t, c_t=c_t, a=a, b=b, track=track, x_d=x_d, y_d=y_d, k_arb_f=k_arb_f, k_arb_r=k_arb_r)
    return _tf_pair(output, input, params)
