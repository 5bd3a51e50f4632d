"""Frequency responses from exact TF coefficients, resonances, transmissibility."""

from __future__ import annotations

import control
import numpy as np
import pytest

from symveh import SymvehError, load_model, numeric
from symveh.analysis.frequency import frequency_response, resonances, transmissibility
from tests.conftest import ROOT


def test_smd_gain_and_phase_closed_form():
    """REFERENCE smd: |G| = 1/sqrt((k - m w^2)^2 + (c w)^2), phase = -atan2(c w, k - m w^2)."""
    w = np.logspace(-1, 3, 200)
    r = frequency_response(load_model("smd", ROOT), "F", "x", w)
    m, c, k = 1.0, 4.0, 400.0
    assert np.allclose(r.magnitude, 1 / np.sqrt((k - m * w**2) ** 2 + (c * w) ** 2), rtol=1e-12)
    assert np.allclose(np.radians(r.phase_deg), -np.arctan2(c * w, k - m * w**2), atol=1e-12)
    assert np.allclose(r.magnitude_db, 20 * np.log10(r.magnitude))


def test_smd_resonance_is_the_exact_maximum():
    """d|G|^2/dw^2 = 0 of the REFERENCE formula: w_r = sqrt(k/m - c^2/(2 m^2))."""
    r = frequency_response(load_model("smd", ROOT), "F", "x", [1.0])
    (peak,) = r.resonances()
    assert peak.w == pytest.approx(np.sqrt(400 - 16 / 2), rel=1e-12)
    assert peak.gain == pytest.approx(1 / np.sqrt((400 - peak.w**2) ** 2 + (4 * peak.w) ** 2), rel=1e-12)


def test_no_resonance_when_heavily_damped():
    assert frequency_response(load_model("smd", ROOT), "F", "x", [1.0], {"c": 40.0}).resonances() == []


@pytest.mark.parametrize("name, inp, out", [("quarter_car", "z_r", "body_acceleration"),
                                            ("half_car_4dof", "y_r", "pitch_acceleration"),
                                            ("quarter_bus", "U", "Y1")])
def test_agrees_with_control_frequency_response_on_the_state_space(name, inp, out):
    model = load_model(name, ROOT)
    w = np.logspace(-1, 3, 300)
    sys = numeric.state_space(model)
    ref = control.frequency_response(sys[model.output_index(out), model.input_index(inp)], w).complex
    mine = frequency_response(model, inp, out, w).H
    assert np.allclose(mine, np.squeeze(ref), rtol=1e-8)


@pytest.mark.parametrize("m, c, k", [(1.0, 4.0, 400.0), (250.0, 1500.0, 16000.0), (2.0, 30.0, 1e4)])
def test_smd_resonance_is_the_closed_form_damped_peak(m, c, k):
    """Textbook resonance of a force-driven oscillator: w_r = w_n sqrt(1 - 2 zeta^2), gain 1/(2 k zeta sqrt(1 - zeta^2))."""
    wn, zeta = np.sqrt(k / m), c / (2 * np.sqrt(k * m))
    (peak,) = frequency_response(load_model("smd", ROOT), "F", "x", [1.0], {"m": m, "c": c, "k": k}).resonances()
    assert peak.w == pytest.approx(wn * np.sqrt(1 - 2 * zeta**2), rel=1e-9)
    assert peak.gain == pytest.approx(1 / (2 * k * zeta * np.sqrt(1 - zeta**2)), rel=1e-9)


def test_quarter_car_body_resonance_against_the_state_space_response():
    """REFERENCE R4: the coupled body mode is 16.99 rad/s undamped; with zeta ~ 0.9 the z_s peak moves up.

    The reference is python-control's response of the state space on a fine grid near the peak, a route
    that shares nothing with the polynomial stationary points.
    """
    model = load_model("quarter_car", ROOT)
    (peak, *_) = frequency_response(model, "z_r", "z_s", [1.0]).resonances()
    sys = numeric.state_space(model)[model.output_index("z_s"), model.input_index("z_r")]
    w = np.linspace(5.0, 60.0, 40001)
    gain = np.abs(np.squeeze(control.frequency_response(sys, w).complex))
    assert peak.w > 16.99
    assert peak.w == pytest.approx(w[np.argmax(gain)], abs=2 * (w[1] - w[0]))
    assert peak.gain == pytest.approx(np.max(gain), rel=1e-6)


def test_high_frequencies_do_not_overflow():
    """|z_s/z_r| of the quarter car falls as c_s k_t / (m_s m_u w^3) far above its modes; no inf or nan at 1e300."""
    model = load_model("quarter_car", ROOT)
    p = numeric.parameter_values(model)
    w = np.array([1e6, 1e50, 1e100])
    r = frequency_response(model, "z_r", "z_s", w)
    asymptote = p["c_s"] * p["k_t"] / (p["m_s"] * p["m_u"] * w**3)
    assert np.allclose(r.magnitude, asymptote, rtol=1e-3)
    assert np.all(np.isfinite(frequency_response(model, "z_r", "z_s", [1e300]).H))


def test_hz_and_batch():
    model = load_model("smd", ROOT)
    r = frequency_response(model, "F", "x", [1.0, 2.0], {"k": np.array([100.0, 400.0, 900.0])}, hz=True)
    assert r.H.shape == (3, 2)
    assert r.w.tolist() == pytest.approx([2 * np.pi, 4 * np.pi])
    one = frequency_response(model, "F", "x", [1.0, 2.0], {"k": 900.0}, hz=True)
    assert np.allclose(r.H[2], one.H)


def test_transmissibility_is_unity_at_low_frequency_and_needs_matching_units():
    model = load_model("quarter_car", ROOT)
    assert transmissibility(model, "z_r", "z_s", [1e-3])[0] == pytest.approx(1.0, rel=1e-6)
    with pytest.raises(SymvehError, match="unit"):
        transmissibility(model, "z_r", "body_acceleration", [1.0])


def test_resonances_of_a_pure_denominator():
    # 1 / (s^2 + 2 zeta s + 1) with zeta = 0.1: peak at sqrt(1 - 2 zeta^2), gain 1 / (2 zeta sqrt(1 - zeta^2))
    (p,) = resonances([1.0], [1.0, 0.2, 1.0])
    assert p.w == pytest.approx(np.sqrt(0.98))
    assert p.gain == pytest.approx(1 / (0.2 * np.sqrt(0.99)))


def test_rational_evaluation_equals_powers_of_jw():
    """``evaluate`` (even and odd parts in w^2, one matrix product) against the plain sum of c_k (jw)^k.

    Random real coefficients, a batch of numerators over one of denominators, degrees 0 to 14, at zero,
    negative and high frequencies; and the split into 1/s above 1 rad/s where a power could overflow.
    """
    from symveh.analysis.rational import evaluate

    rng = np.random.default_rng(7)
    w = np.concatenate([[0.0, -3.0], np.geomspace(1e-3, 1e4, 60)])
    s = 1j * w
    for n_num, n_den in ((1, 3), (3, 3), (13, 15), (2, 1)):
        num, den = rng.normal(size=(2, 3, n_num)), rng.normal(size=(3, n_den)) + 3.0
        expected = (sum(num[..., i, None] * s ** (n_num - 1 - i) for i in range(n_num))
                    / sum(den[..., i, None] * s ** (n_den - 1 - i) for i in range(n_den)))
        np.testing.assert_allclose(evaluate(num, den, w), expected, rtol=1e-12)
    high = np.array([0.5, 2.0, 1e60])  # 1e60 ** 14 overflows: the 1/s form
    assert np.allclose(evaluate([1.0, 0.0], [1.0, 2.0, 400.0], high), 1j * high / (400.0 - high**2 + 2j * high),
                       rtol=1e-12)
    assert np.isinf(evaluate([1.0], [1.0, 0.0, 400.0], [20.0])[0])  # exactly on an undamped pole

