"""A controller at every corner of the full car, run as a sampled (digital) controller.

The sampled route is checked against the continuous closed loop where the law is
linear (an ideal skyhook), and the clipped semi-active dampers of the full car
against the physics they must obey: they never deliver power, left and right
act alike on a bump that reaches both tracks, and the law really clips.
"""

from __future__ import annotations

import numpy as np
import pytest

from symveh import load_model
from symveh.analysis.roads import Bump
from symveh.analysis.simulate import simulate_linear
from symveh.cli.suspension_types import FULL_CAR_DAMPER, variants
from symveh.control import SemiActiveSkyhook, Skyhook, close_loop, close_loops, simulate_sampled
from symveh.control.compare import compare
from symveh.errors import SymvehError
from tests.conftest import ROOT

BUMP = Bump(height=0.05, length=0.5, speed=10.0)
CORNERS = ("fl", "fr", "rl", "rr")


@pytest.fixture(scope="module")
def car():
    return load_model("full_car", ROOT)


@pytest.fixture(scope="module")
def full_car_variants():
    return variants("full_car", ROOT)


def test_sampled_skyhook_converges_to_the_continuous_loop_at_first_order():
    loop = close_loop(load_model("quarter_car_active", ROOT), Skyhook("z_s", 2000.0), "U")
    errors = []
    for dt in (1e-3, 2.5e-4):
        exact = simulate_linear(loop.model, BUMP, 0.6, dt, outputs=["body_acceleration", "U"])
        sampled = simulate_sampled(loop, BUMP, 0.6, dt, outputs=["body_acceleration", "U"])
        errors.append(max(np.max(np.abs(sampled.output(y) - exact.output(y))) / np.max(np.abs(exact.output(y)))
                          for y in ("body_acceleration", "U")))
    # One sample's delay in the force: the error is O(dt), and small at 1 kHz.
    assert errors[0] < 0.02
    assert 2.5 < errors[0] / errors[1] < 6.0


def test_semi_active_dampers_never_deliver_power_act_alike_left_and_right_and_clip(car, full_car_variants):
    loop = full_car_variants["clipped skyhook dampers"].loop
    run = simulate_sampled(loop, BUMP, 1.0, 1e-3)
    p = {q.name: q.default for q in car.params}
    n = len(car.coordinates)
    names = [q.name for q in car.coordinates]
    v = run.states[:, n:2 * n].copy()
    # The shifted velocity p = q' - M^-1 B1 r: each wheel's rate gains c_t r / m_u (the tyre damper).
    for c in CORNERS:
        v[:, names.index(f"z_{c}")] += p["c_t"] / p["m_u"] * run.input(f"r_{c}")
    x_pos = {"fl": p["a"], "fr": p["a"], "rl": -p["b"], "rr": -p["b"]}
    y_pos = {"fl": p["track"] / 2, "fr": -p["track"] / 2, "rl": p["track"] / 2, "rr": -p["track"] / 2}
    at_max = at_min = between = 0
    for c in CORNERS:
        stroke_rate = (v[:, names.index("z")] + x_pos[c] * v[:, names.index("theta")]
                       + y_pos[c] * v[:, names.index("phi")] - v[:, names.index(f"z_{c}")])
        u = run.output(f"u_{c}")
        power = u * stroke_rate
        assert np.all(power <= 1e-9 * np.max(np.abs(power))), c
        moving = np.abs(stroke_rate) > 1e-6
        rate = -u[moving] / stroke_rate[moving]
        at_max += np.sum(np.isclose(rate, FULL_CAR_DAMPER["c_max"]))
        at_min += np.sum(np.isclose(rate, FULL_CAR_DAMPER["c_min"]))
        between += np.sum((rate > FULL_CAR_DAMPER["c_min"] * 1.001) & (rate < FULL_CAR_DAMPER["c_max"] * 0.999))
        assert np.all(rate >= FULL_CAR_DAMPER["c_min"] * (1 - 1e-9))
        assert np.all(rate <= FULL_CAR_DAMPER["c_max"] * (1 + 1e-9))
    assert min(at_max, at_min, between) > 20
    for left, right in (("fl", "fr"), ("rl", "rr")):
        assert np.allclose(run.output(f"u_{left}"), run.output(f"u_{right}"), atol=1e-9 * np.max(np.abs(u)))


def test_full_car_comparison_rows(full_car_variants):
    rows = compare(full_car_variants, BUMP, 1.0)
    passive, semi, active, optimal = rows
    assert [r["kind"] for r in rows] == ["passive", "semi-active", "active", "active"]
    # The LQR weights comfort: it cuts the weighted body acceleration by a third and needs power for it.
    assert optimal["body_acc_wk_rms_m_s2"] < 0.7 * passive["body_acc_wk_rms_m_s2"]
    assert optimal["actuator_mean_power_W"] < 0
    assert passive["actuator_force_rms_N"] is None
    # The dampers absorb power; on this bump both controlled variants cut the suspension travel.
    assert semi["actuator_mean_power_W"] > 0
    assert semi["travel_rms_m"] < passive["travel_rms_m"] and active["travel_rms_m"] < passive["travel_rms_m"]
    assert active["body_acc_wk_rms_m_s2"] < passive["body_acc_wk_rms_m_s2"]
    assert semi["actuator_force_peak_N"] >= semi["actuator_force_rms_N"] > 0


def test_close_loops_refuses_clashing_gains_and_a_hook_the_actuator_does_not_push(car):
    with pytest.raises(SymvehError, match="different values"):
        close_loops(car, {"u_fl": Skyhook("body_fl", 2000.0), "u_fr": Skyhook("body_fr", 3000.0)})
    with pytest.raises(SymvehError, match="does not push on the point 'body_fr'"):
        close_loops(car, {"u_fl": SemiActiveSkyhook("body_fr", 2000.0, 300.0, 3000.0)})
    with pytest.raises(SymvehError, match="unknown coordinate or output 'nose'"):
        close_loops(car, {"u_fl": Skyhook("nose", 2000.0)})
    with pytest.raises(SymvehError, match="has states of its own"):
        from symveh.control import PID

        simulate_sampled(close_loop(load_model("quarter_bus", ROOT), PID(Kp=1e5, Ki=1e4), "U", "Y1"), BUMP, 0.1)


def test_four_input_lqr_is_left_right_symmetric(full_car_variants):
    gains = full_car_variants["LQR actuators"].loop.gains
    # Mirror images: the same gain on heave and pitch, the opposite on roll and the other side's wheel swapped.
    for front, (left, right) in (("front", ("fl", "fr")), ("rear", ("rl", "rr"))):
        for state in ("z", "theta", "z_dot", "theta_dot"):
            assert gains[f"K_u_{left}_{state}"] == pytest.approx(gains[f"K_u_{right}_{state}"], rel=1e-6), (front, state)
        for state in ("phi", "phi_dot"):
            assert gains[f"K_u_{left}_{state}"] == pytest.approx(-gains[f"K_u_{right}_{state}"], rel=1e-6), state
        assert gains[f"K_u_{left}_z_{left}"] == pytest.approx(gains[f"K_u_{right}_z_{right}"], rel=1e-6)
