"""Ride models half_car (REFERENCE model 4) and quarter_bus (model 3): cases R1, R2, R3.

Every expected number is typed from /work/shared/REFERENCE.md with its
tolerance; every computed number comes from the model through the public API.
"""

from __future__ import annotations

import control
import numpy as np
import pytest
import sympy as sp

from symveh import derive, load_model, numeric, s
from symveh.checks import run_checks


def _exact_coeffs(model, poly):
    """A derived Poly's coefficients at the defaults, substituted as exact rationals."""
    subs = {p.symbol: sp.Rational(repr(p.default)) for p in model.params}
    return sp.Poly(poly.as_expr().xreplace(subs), s).all_coeffs()


# --- R1: half_car modes ---------------------------------------------------------


def test_R1_half_car_undamped_natural_frequencies():
    # REFERENCE R1: 5.14026 and 6.52516 rad/s, tolerance 1e-5.
    modes = numeric.modes(load_model("half_car"))
    assert modes.coordinates == ["z", "theta"]
    assert np.allclose(modes.undamped_wn_rad_s, [5.14026, 6.52516], rtol=1e-5)


def test_R1_half_car_heave_pitch_amplitude_ratios():
    # REFERENCE R1: Z/Theta = 2.0963 and -0.5963 m/rad in magnitude, opposite signs, tolerance 1e-4.
    # With theta nose-up (front contact point z + a theta) the modes come out ascending in
    # frequency as Z/Theta = -2.0963 (bounce-dominated, 5.14 rad/s) and +0.5963 (pitch-dominated,
    # 6.53 rad/s); the reference's signs belong to Gillespie's pitch convention, so only the
    # magnitudes and the opposite signs are asserted.
    modes = numeric.modes(load_model("half_car"))
    shapes = modes.mode_shapes
    ratios = shapes[:, 0] / shapes[:, 1]
    assert np.allclose(np.abs(ratios), [2.0963, 0.5963], rtol=1e-4)
    assert np.sign(ratios[0]) == -np.sign(ratios[1])
    # Bounce mode: heave is the largest component; pitch mode: pitch is.
    assert shapes[0][0] == 1.0 and shapes[1][1] == 1.0


def test_R1_half_car_damped_poles():
    # REFERENCE R1: -1.3211 +/- 4.9676j and -2.1289 +/- 6.1681j (absolute tolerance 1e-4).
    poles = numeric.modes(load_model("half_car")).poles
    want = np.array([-1.3211 - 4.9676j, -1.3211 + 4.9676j, -2.1289 - 6.1681j, -2.1289 + 6.1681j])
    assert poles.shape == (4,)
    assert np.allclose(poles, want, rtol=0, atol=1e-4)


# --- R2: half_car transfer functions --------------------------------------------

R2_DELTA = [5e6, 3.45e7, 4.0125e8, 1.125e9, 5.625e9]
R2_NUMERATORS = {
    ("y_f", "z"): [7.5e6, 9.75e7, 4.5e8, 2.25e9],
    ("y_f", "theta"): [9e6, 1.125e8, 4.5e8, 2.25e9],
    ("y_r", "z"): [7.5e6, 1.0875e8, 6.75e8, 3.375e9],
    ("y_r", "theta"): [-6e6, -8.25e7, -4.5e8, -2.25e9],
}


@pytest.mark.parametrize(("input_name", "output_name"), list(R2_NUMERATORS))
def test_R2_half_car_numerators_and_delta(input_name, output_name):
    # REFERENCE R2: exact integers with the parameters of R1 (asserted to rtol 1e-12).
    num, den = numeric.tf_coefficients(load_model("half_car"), input_name, output_name)
    assert np.allclose(den, R2_DELTA, rtol=1e-12, atol=0)
    assert np.allclose(num, R2_NUMERATORS[(input_name, output_name)], rtol=1e-12, atol=0)


def test_R2_half_car_exact_polynomials_from_the_derivation():
    # REFERENCE R2: "exact integers"; the symbolic polynomials at the defaults, in rationals.
    model = load_model("half_car")
    tf = derive(model).transfer
    num, den = tf.get("y_f", "z")
    assert _exact_coeffs(model, den) == [5000000, 34500000, 401250000, 1125000000, 5625000000]
    assert _exact_coeffs(model, num) == [7500000, 97500000, 450000000, 2250000000]
    num, _ = tf.get("y_r", "theta")
    assert _exact_coeffs(model, num) == [-6000000, -82500000, -450000000, -2250000000]


def test_R2_half_car_dc_gains():
    # REFERENCE R2: Z/y_f = b/l = 0.4, Theta/y_f = 1/l = 0.4 rad/m.
    model = load_model("half_car")
    gains = {}
    for output_name in ("z", "theta"):
        num, den = numeric.tf_coefficients(model, "y_f", output_name)
        gains[output_name] = num[-1] / den[-1]
    p = numeric.parameter_values(model)
    l_ = p["a"] + p["b"]
    assert np.isclose(gains["z"], 0.4, rtol=1e-12) and np.isclose(gains["z"], p["b"] / l_, rtol=1e-12)
    assert np.isclose(gains["theta"], 0.4, rtol=1e-12) and np.isclose(gains["theta"], 1 / l_, rtol=1e-12)


def test_half_car_suspension_deflections_follow_the_contact_points():
    # Deflection outputs are z + a theta - y_f and z - b theta - y_r (REFERENCE conventions).
    model = load_model("half_car")
    sys = numeric.state_space(model)
    w = np.array([0.5, 5.0, 50.0])
    H = sys(1j * w)
    y = sys.output_labels
    p = numeric.parameter_values(model)
    front = H[y.index("z")] + p["a"] * H[y.index("theta")]
    rear = H[y.index("z")] - p["b"] * H[y.index("theta")]
    assert np.allclose(H[y.index("front_deflection")], front - np.array([[1.0], [0.0]]), rtol=1e-10, atol=1e-12)
    assert np.allclose(H[y.index("rear_deflection")], rear - np.array([[0.0], [1.0]]), rtol=1e-10, atol=1e-12)


# --- R3: quarter_bus --------------------------------------------------------------


def test_R3_quarter_bus_delta():
    # REFERENCE R3: Delta = 800000 s^4 + 38537000 s^3 + 1480857000 s^2 + 1376600000 s + 4e10 (exact).
    model = load_model("quarter_bus")
    want = [800000, 38537000, 1480857000, 1376600000, 40000000000]
    for input_name in ("U", "W"):
        _, den = numeric.tf_coefficients(model, input_name, "Y1")
        assert np.allclose(den, want, rtol=1e-12, atol=0)
    _, den = derive(model).transfer.get("U", "Y1")
    assert _exact_coeffs(model, den) == want


def test_R3_quarter_bus_static_force_gain():
    # REFERENCE R3: G1(0) = 1.25e-5 m/N.
    num, den = numeric.tf_coefficients(load_model("quarter_bus"), "U", "Y1")
    assert np.isclose(num[-1] / den[-1], 1.25e-5, rtol=1e-12)


def test_R3_quarter_bus_road_step_suspension_deflection_peak():
    # REFERENCE R3: for a 0.1 m road step X1 - X2 peaks near +82 mm at about 0.59 s, and the
    # open loop fails the +/- 5 mm requirement. "Near"/"about": tolerance 2 mm on the peak and
    # 0.03 s on its time (the simulation grid is 1 ms).
    model = load_model("quarter_bus")
    sys = numeric.state_space(model)
    T = np.linspace(0.0, 5.0, 5001)
    response = control.step_response(sys, T, input=sys.input_labels.index("W"), output=sys.output_labels.index("Y1"))
    y1 = 0.1 * np.squeeze(response.outputs)
    k = int(np.argmax(y1))
    assert abs(y1[k] - 0.082) < 2e-3
    assert abs(T[k] - 0.59) < 0.03
    assert np.max(np.abs(y1)) > 5e-3


# --- symveh check ----------------------------------------------------------------


@pytest.mark.parametrize("name", ["quarter_bus", "half_car"])
def test_symveh_check_passes(name):
    outcomes = run_checks(load_model(name))
    failed = [f"{o.name}: {o.detail}" for o in outcomes if not o.passed]
    assert not failed, failed
    names = {o.name for o in outcomes}
    own = {"quarter_bus": {"G1_force", "G2_road"}, "half_car": {"bounce_pitch_frequencies", "contact_coordinates"}}
    assert own[name] <= names
