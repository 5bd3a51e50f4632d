"""Transient measures against control.step_info and closed forms."""

from __future__ import annotations

import control
import numpy as np
import pytest

from symveh import load_model
from symveh.analysis.roads import Ramp, Step
from symveh.analysis.simulate import simulate_linear
from symveh.analysis.transient import transient_measures
from tests.conftest import ROOT


@pytest.mark.parametrize("c", [4.0, 12.0, 40.0, 120.0])  # zeta 0.1, 0.3, 1, 3 (REFERENCE smd sweep, k = 400, m = 1)
def test_measures_agree_with_step_info(c):
    model = load_model("smd", ROOT)
    dt = 1e-4
    r = simulate_linear(model, Step(height=1.0), t_end=8.0, dt=dt, params={"c": c}, outputs=["x"])
    y = r.output("x")
    mine = transient_measures(r.t, y, final_value=1 / 400)
    info = control.step_info(y, r.t, yfinal=1 / 400)
    assert mine.rise_time == pytest.approx(info["RiseTime"], abs=2 * dt)
    assert mine.peak_time == pytest.approx(info["PeakTime"], abs=2 * dt)
    assert mine.peak == pytest.approx(info["Peak"], rel=1e-6)
    assert mine.overshoot_percent == pytest.approx(info["Overshoot"], abs=1e-6)
    assert mine.settling_time_2 == pytest.approx(info["SettlingTime"], abs=2 * dt)
    info5 = control.step_info(y, r.t, yfinal=1 / 400, SettlingTimeThreshold=0.05)
    assert mine.settling_time_5 == pytest.approx(info5["SettlingTime"], abs=2 * dt)


def test_underdamped_closed_forms():
    """Peak time pi / wd and overshoot exp(-pi zeta / sqrt(1 - zeta^2)) of a second-order system."""
    model = load_model("smd", ROOT)
    r = simulate_linear(model, Step(height=1.0), t_end=5.0, dt=1e-4, outputs=["x"])
    m = transient_measures(r.t, r.output("x"), final_value=1 / 400)
    zeta, wn = 4 / (2 * 20), 20.0
    assert m.peak_time == pytest.approx(np.pi / (wn * np.sqrt(1 - zeta**2)), abs=2e-4)
    assert m.overshoot_percent == pytest.approx(100 * np.exp(-np.pi * zeta / np.sqrt(1 - zeta**2)), rel=1e-4)


def test_first_order_response_time_delay_time_and_rise_time():
    t = np.linspace(0, 10, 100001)
    m = transient_measures(t, 2 * (1 - np.exp(-t / 0.5)), final_value=2.0)
    assert m.response_time == pytest.approx(0.5, rel=1e-5)         # 1/e: one time constant
    assert m.delay_time == pytest.approx(0.5 * np.log(2), rel=1e-5)
    assert m.rise_time == pytest.approx(0.5 * np.log(9), rel=1e-5)
    assert m.settling_time_2 == pytest.approx(0.5 * np.log(50), rel=1e-4)
    assert m.overshoot_percent == 0.0


def test_ramp_to_a_level_is_measured_from_its_start():
    model = load_model("quarter_car", ROOT)
    ramp = Ramp(slope=0.1, height=0.05, start=1.0)
    r = simulate_linear(model, ramp, t_end=4.0, dt=1e-3, outputs=["z_s"])
    m = transient_measures(r.t, r.output("z_s"), final_value=0.05, t0=1.0)
    assert 0.2 < m.delay_time < 0.6   # the road reaches 50 % 0.25 s after the start; the damper path leads it a little
    assert m.peak_time > 0.5


def test_zero_final_value_gives_peak_measures_only():
    model = load_model("quarter_bus", ROOT)
    r = simulate_linear(model, Step(height=0.1), t_end=30.0, outputs=["Y1"])
    y = r.output("Y1")
    m = transient_measures(r.t, y, final_value=0.0)
    assert np.isnan(m.rise_time) and np.isnan(m.overshoot_percent)
    assert m.peak == pytest.approx(np.min(y))
    # open loop the body is barely damped (REFERENCE R3 fails its 5 s requirement): no 2 % settling in 30 s;
    # the 5 % band is 5 % of |peak|: outside it just before the settling time, inside ever after
    assert np.isnan(m.settling_time_2)
    band = 0.05 * abs(m.peak)
    assert np.all(np.abs(y[r.t > m.settling_time_5 + 1e-3]) <= band)
    assert np.any(np.abs(y[(r.t < m.settling_time_5) & (r.t > m.settling_time_5 - 0.5)]) > band)
