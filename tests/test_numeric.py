"""Numeric layer: reference cases R4 and R7, SMD closed forms, python-control objects."""

from __future__ import annotations

import control
import numpy as np
import pytest

from symveh import SymvehError, load_model, numeric


def test_R4_quarter_car_coupled_undamped_modes():
    # REFERENCE R4: 16.99 rad/s (2.704 Hz) and 138.04 rad/s (21.97 Hz), tolerance 1e-3.
    modes = numeric.modes(load_model("quarter_car"))
    assert np.allclose(modes.undamped_wn_rad_s, [16.99, 138.04], rtol=1e-3)
    assert np.allclose(modes.undamped_wn_hz, [2.704, 21.97], rtol=1e-3)


def test_R4_quarter_car_uncoupled_estimates_from_the_defaults():
    # REFERENCE R4: sqrt(k_t/m_u) = 124.17 rad/s, sqrt(k_s/m_s) = 18.89 rad/s, zeta_s = 0.899.
    p = numeric.parameter_values(load_model("quarter_car"))
    assert np.isclose(np.sqrt(p["k_t"] / p["m_u"]), 124.17, rtol=1e-3)
    assert np.isclose(np.sqrt(p["k_s"] / p["m_s"]), 18.89, rtol=1e-3)
    assert np.isclose(p["c_s"] / (2 * np.sqrt(p["k_s"] * p["m_s"])), 0.899, rtol=1e-3)


def test_R7_ride_rate_is_the_series_rate_of_suspension_and_tyre():
    model = load_model("quarter_car")
    p = numeric.parameter_values(model, {"k_s": 30000.0, "k_t": 200000.0})
    from symveh.numeric import load_generated

    K = load_generated(model).stiffness_matrix(**p)
    ride_rate = 1.0 / np.linalg.inv(K)[0, 0]
    assert np.isclose(ride_rate, 30000.0 * 200000.0 / 230000.0, rtol=1e-12)


def test_R4_mode_shapes_are_body_and_wheel_dominated():
    modes = numeric.modes(load_model("quarter_car"))
    # Normalized so the largest component is +1: body mode first, wheel-hop mode second.
    assert modes.mode_shapes[0][0] == 1.0 and abs(modes.mode_shapes[0][1]) < 1
    assert modes.mode_shapes[1][1] == 1.0 and abs(modes.mode_shapes[1][0]) < 1


@pytest.mark.parametrize("zeta", [0.1, 0.3, 0.5])
def test_smd_poles_give_omega_n_and_zeta(zeta):
    m, k = 2.0, 800.0
    c = zeta * 2 * np.sqrt(k * m)
    modes = numeric.modes(load_model("smd"), {"m": m, "k": k, "c": c})
    assert np.allclose(modes.wn_rad_s, np.sqrt(k / m), rtol=1e-10)
    assert np.allclose(modes.zeta, zeta, rtol=1e-10)
    assert np.allclose(np.abs(modes.poles.imag), np.sqrt(k / m) * np.sqrt(1 - zeta**2), rtol=1e-10)


def test_state_space_object_has_named_signals():
    sys = numeric.state_space(load_model("quarter_car"))
    assert isinstance(sys, control.StateSpace)
    assert sys.input_labels == ["z_r"]
    assert sys.state_labels == ["z_s", "z_u", "z_s_dot", "p_z_u"]
    assert sys.output_labels[:3] == ["z_s", "z_u", "travel"]


def test_transfer_function_object_matches_the_state_space():
    model = load_model("quarter_car")
    params = {"c_t": 564.0}
    tf = numeric.transfer_function(model, "z_r", "travel", params)
    assert tf.input_labels == ["z_r"] and tf.output_labels == ["travel"]
    sys = numeric.state_space(model, params)
    w = np.array([1.0, 10.0, 100.0])
    k = sys.output_labels.index("travel")
    assert np.allclose(tf(1j * w), sys(1j * w)[k, 0], rtol=1e-9)


def test_units_override_defaults():
    p = numeric.parameter_values(load_model("quarter_car"), {"m_s": "500 lb", "k_s": "462 lbf/inch"})
    assert np.isclose(p["m_s"], 500 * 0.45359237)
    assert np.isclose(p["k_s"], 462 * 4.4482216152605 / 0.0254)


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        ({"m_x": 1.0}, "unknown parameter 'm_x'"),
        ({"m_s": -5.0}, "breaks its constraint"),
        ({"m_s": "5 m"}, "dimension"),
        ({"m_s": "five"}, "m_s"),
    ],
)
def test_bad_parameter_values_are_refused(overrides, message):
    with pytest.raises(SymvehError, match=message):
        numeric.parameter_values(load_model("quarter_car"), overrides)
