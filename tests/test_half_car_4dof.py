"""half_car_4dof (REFERENCE model 5): half_car's body with an unsprung mass and a tyre at each axle.

Every computed number comes from the model through the public API; the expected
values are closed forms of the model's own default parameters.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from symveh import derive, load_model, numeric
from symveh.checks import run_checks

NAME = "half_car_4dof"


def _model():
    return load_model(NAME)


def test_symveh_check_passes():
    outcomes = run_checks(_model())
    failed = [f"{o.name}: {o.detail}" for o in outcomes if not o.passed]
    assert not failed, failed
    assert {"newton_lagrange", "rigid_tyre_body_modes", "static_body_stiffness"} <= {o.name for o in outcomes}


def test_newton_and_lagrange_agree():
    agreement = derive(_model()).agreement
    assert agreement.agree, agreement.describe()


def test_coordinates_inputs_and_outputs():
    model = _model()
    assert [q.name for q in model.coordinates] == ["z", "theta", "z_uf", "z_ur"]
    assert [u.name for u in model.inputs] == ["y_f", "y_r"]
    assert [y.name for y in model.outputs] == [
        "z", "theta", "front_travel", "rear_travel", "front_tyre_deflection", "rear_tyre_deflection",
        "body_acceleration", "pitch_acceleration",
    ]


def test_mass_matrix_is_diagonal_in_the_body_and_unsprung_masses():
    model = _model()
    sym = {p.name: p.symbol for p in model.params}
    M = derive(model).linear.M
    assert (M - sp.diag(sym["m"], sym["J_y"], sym["m_uf"], sym["m_ur"])).applyfunc(sp.simplify) == sp.zeros(4, 4)


def test_road_to_body_static_gains_follow_the_lever_rule():
    # Statically the tyres only add series compliance: raising one axle's road tilts the
    # body rigidly about the other axle, Z/y_f = b/l, Theta/y_f = 1/l (as half_car, REFERENCE R2),
    # and Z/y_r = a/l, Theta/y_r = -1/l.
    model = _model()
    p = numeric.parameter_values(model)
    l_ = p["a"] + p["b"]
    want = {("y_f", "z"): p["b"] / l_, ("y_f", "theta"): 1 / l_, ("y_r", "z"): p["a"] / l_, ("y_r", "theta"): -1 / l_}
    for (input_name, output_name), gain in want.items():
        num, den = numeric.tf_coefficients(model, input_name, output_name)
        assert np.isclose(num[-1] / den[-1], gain, rtol=1e-12), (input_name, output_name)


def test_wheel_hop_modes_near_the_unsprung_mass_on_suspension_and_tyre():
    # sqrt((k_f + k_tf)/m_uf) holds the body still; it is only an estimate of the coupled
    # wheel-hop frequency, hence the loose tolerance 5e-2.
    model = _model()
    p = numeric.parameter_values(model)
    modes = numeric.modes(model)
    estimate = np.sort([np.sqrt((p["k_f"] + p["k_tf"]) / p["m_uf"]), np.sqrt((p["k_r"] + p["k_tr"]) / p["m_ur"])])
    assert np.allclose(modes.undamped_wn_rad_s[2:], estimate, rtol=5e-2)
    # The two highest modes move the unsprung masses, not the body.
    for shape in modes.mode_shapes[2:]:
        assert np.max(np.abs(shape[2:])) == 1.0 and np.max(np.abs(shape[:2])) < 0.1
