"""Requirements, the batch evaluation, the tuner and ``symveh control``, against python-control step responses."""

from __future__ import annotations

import json

import control
import numpy as np
import pytest

from symveh import SymvehError, load_model, numeric
from symveh.control import PID, close_loop
from symveh.control.evaluate import evaluate
from symveh.control.requirements import parse_requirement
from symveh.control.tuner import tune
from tests.conftest import ROOT

CTMS = dict(Kp=832100.0, Ki=624075.0, Kd=208025.0, Tf=0.01)
DT, T_END = 2e-3, 8.0


@pytest.fixture(scope="module")
def bus():
    return load_model("quarter_bus", ROOT)


@pytest.fixture(scope="module")
def loop(bus):
    return close_loop(bus, PID(**CTMS), "U", "Y1")


@pytest.fixture(scope="module")
def units(loop):
    return {y.name: y.unit for y in loop.model.outputs}


def _reference(bus, gains, t):
    """Y1 for a 0.1 m road step from the loop built by hand: G2 / (1 + C G1) with control.feedback."""
    G1 = numeric.transfer_function(bus, "U", "Y1")
    G2 = numeric.transfer_function(bus, "W", "Y1")
    sv = control.tf("s")
    C = gains["Kp"] + gains["Ki"] / sv + gains["Kd"] * sv / (gains["Tf"] * sv + 1)
    return np.squeeze(control.step_response(0.1 * control.feedback(control.tf(1, 1), C * G1) * G2, T=t).outputs)


def test_requirement_text_becomes_data(units):
    req = parse_requirement("step:10cm Y1 band:5mm settle:5s", units)
    assert (req.output, req.kind, req.band, req.bound, req.unit, req.road.height) == ("Y1", "settle", 0.005, 5.0, "s", 0.1)
    assert parse_requirement("step:0.1m U peak:2kN", units).bound == 2000.0
    after = parse_requirement("step:0.1m Y1 band:1mm after:2s", units)
    assert (after.kind, after.after, after.bound, after.unit) == ("after", 2.0, 0.001, "m")


@pytest.mark.parametrize("text, message", [
    ("step:0.1m Y1", "incomplete"),
    ("step:0.1m Z9 peak:5mm", "unknown output 'Z9'"),
    ("step:0.1m Y1 peak:5mm rms:1mm", "do not go together"),
    ("step:0.1m Y1 peak:-5mm", "positive"),
    ("step:0.1m Y1 peak:5s", "unit|dimension"),
    ("step:0.1m Y1 settle:5s", "do not go together"),
    ("hop:0.1m Y1 peak:5mm", "unknown kind"),
])
def test_bad_requirements_are_one_sentence(units, text, message):
    with pytest.raises(SymvehError, match=message) as info:
        parse_requirement(text, units)
    assert "\n" not in str(info.value)


def test_batch_evaluation_matches_python_control_set_by_set(bus, loop, units):
    reqs = [parse_requirement(t, units) for t in ("step:0.1m Y1 band:5mm settle:5s", "step:0.1m Y1 peak:5mm",
                                                   "step:0.1m Y1 rms:1mm", "step:0.1m Y1 band:2mm after:1s")]
    sets = [CTMS, dict(Kp=2e5, Ki=1e5, Kd=5e4, Tf=0.005), dict(Kp=-1e6, Ki=1e5, Kd=1e4, Tf=0.01),
            dict(Kp=3e4, Ki=1e3, Kd=1e3, Tf=0.01), dict(Kp=6e4, Ki=1e4, Kd=1.6e4, Tf=0.01)]
    batch = {k: np.array([g[k] for g in sets]) for k in CTMS}
    ev = evaluate(loop.model, reqs, batch, t_end=T_END, dt=DT)
    t = np.arange(0, T_END + DT / 2, DT)
    assert ev.stable.tolist() == [True, True, False, True, True]
    assert np.isnan(ev.values[3, 0]) and np.isfinite(ev.values[[0, 1, 4], 0]).all()   # one never settles in 8 s
    for i, gains in enumerate(sets):
        if not ev.stable[i]:
            assert np.all(np.isnan(ev.values[i])) and not ev.met[i].any() and ev.margin[i] == -np.inf
            continue
        y = _reference(bus, gains, t)
        outside = np.flatnonzero(np.abs(y) > 0.005)          # the step leaves Y1 at 0 (G2(0) = 0)
        settle = 0.0 if outside.size == 0 else np.nan if outside[-1] == t.size - 1 else t[outside[-1]] + DT
        assert ev.values[i, 0] == pytest.approx(settle, abs=1e-9, nan_ok=True)
        assert ev.values[i, 1] == pytest.approx(np.max(np.abs(y)), rel=1e-7)
        assert ev.values[i, 2] == pytest.approx(np.sqrt(np.mean(y**2)), rel=1e-7)
        assert ev.values[i, 3] == pytest.approx(np.max(np.abs(y[t >= 1.0 - 1e-12])), rel=1e-6, abs=1e-12)
        assert ev.peak_time[i] == pytest.approx(t[np.argmax(np.abs(y))])
        assert ev.met[i].tolist() == [v <= r.bound for v, r in zip(ev.values[i], reqs)]


def test_a_bump_requirement_goes_through_the_simulation_and_matches_python_control(bus, loop, units):
    from symveh.analysis.roads import Bump

    req = parse_requirement("bump:height=5cm,length=0.5,speed=10 Y1 peak:10mm", units)
    ev = evaluate(loop.model, [req], t_end=3.0, dt=1e-3)
    G1 = numeric.transfer_function(bus, "U", "Y1")
    G2 = numeric.transfer_function(bus, "W", "Y1")
    sv = control.tf("s")
    C = CTMS["Kp"] + CTMS["Ki"] / sv + CTMS["Kd"] * sv / (CTMS["Tf"] * sv + 1)
    t = np.arange(0, 3.0 + 5e-4, 1e-3)
    y = control.forced_response(control.feedback(control.tf(1, 1), C * G1) * G2, T=t,
                                U=Bump(height=0.05, length=0.5, speed=10.0).value(t)).outputs
    assert ev.values[0, 0] == pytest.approx(np.max(np.abs(y)), rel=2e-3) and ev.met[0, 0]


def test_a_nonlinear_loop_is_not_evaluated_on_its_linearization(bus, units):
    from symveh.control import SemiActiveSkyhook

    semi = close_loop(bus, SemiActiveSkyhook("X1", 2e4, 500.0, 3e4), "U")
    with pytest.raises(SymvehError, match="nonlinear"):
        evaluate(semi.model, [parse_requirement("step:0.1m Y1 peak:5mm", units)])


def test_a_response_that_never_settles_in_the_simulated_time_has_no_value(loop, units):
    req = parse_requirement("step:0.1m Y1 band:0.001mm settle:1s", units)
    ev = evaluate(loop.model, [req], dict(Kp=3e4, Ki=1e3, Kd=1e3, Tf=0.01), t_end=2.0, dt=DT)
    assert ev.stable[0] and np.isnan(ev.values[0, 0]) and not ev.met[0, 0] and ev.margin[0] == -np.inf


def test_tuner_finds_gains_from_a_poor_start_and_reports_the_margin(bus, units):
    poor = close_loop(bus, PID(Kp=1e4, Ki=1e3, Kd=1e3, Tf=0.01), "U", "Y1")
    reqs = [parse_requirement(t, units) for t in ("step:0.1m Y1 band:5mm settle:2s", "step:0.1m U peak:200kN")]
    assert not evaluate(poor.model, reqs, t_end=T_END, dt=DT).met.all()
    result = tune(poor, reqs, {"Kp": (1e4, 1e7), "Ki": (1e3, 1e6), "Kd": (1e3, 1e6)}, candidates=400,
                  generations=3, coarse_dt=5e-3, dt=DT, t_end=T_END)
    assert result.found and result.margin > 0
    check = evaluate(poor.model, reqs, result.gains, t_end=T_END, dt=DT)
    assert check.met.all() and check.margin[0] == pytest.approx(result.margin)


def test_tuner_says_when_no_gain_set_meets_the_requirements(loop, units):
    reqs = [parse_requirement("step:0.1m Y1 peak:0.01mm", units)]
    result = tune(loop, reqs, {"Kp": (1e4, 1e6), "Ki": (1e4, 1e6), "Kd": (1e3, 1e5)}, candidates=200, generations=2,
                  t_end=4.0, dt=DT)
    assert not result.found and result.margin < 0 and "no gain set" in result.message


# --------------------------------------------------------------------------- the command line


def test_control_json_contract(cli, bus):
    status, out, _ = cli("control", "quarter_bus", "--pid", "Kp=832100,Ki=624075,Kd=208025,Tf=10ms",
                         "--requirement", "step:0.1m Y1 band:5mm settle:5s", "--requirement", "step:0.1m Y1 peak:5mm",
                         "--dt", "2ms", "--t-end", "8", "--json")
    data = json.loads(out)
    assert status == 1                                          # the peak requirement is not met
    assert data["stable"] is True and data["gains"] == CTMS
    assert all(len(p) == 2 for p in data["closed_loop_poles"]) and len(data["closed_loop_poles"]) == 6
    t = np.arange(0, 8.0 + 1e-3, 2e-3)
    y = _reference(bus, CTMS, t)
    settle, peak = data["requirements"]
    assert set(settle) == {"text", "met", "value", "bound", "unit"}
    assert settle["met"] is True and settle["unit"] == "s" and settle["bound"] == 5.0
    assert settle["value"] == pytest.approx(t[np.flatnonzero(np.abs(y) > 0.005)[-1]] + 2e-3)
    assert peak["met"] is False and peak["value"] == pytest.approx(np.max(np.abs(y)), rel=1e-7)
    assert data["peak"] == pytest.approx(np.max(np.abs(y)), rel=1e-7)
    assert data["peak_time"] == pytest.approx(t[np.argmax(np.abs(y))])
    assert data["settling_time"] == pytest.approx(settle["value"])


def test_unstable_gains_are_reported_unstable_and_not_simulated(cli):
    status, out, _ = cli("control", "quarter_bus", "--pid", "Kp=-1e6,Ki=1e5", "--json")
    data = json.loads(out)
    assert status == 1 and data["stable"] is False and data["routh_stable"] is False
    assert max(p[0] for p in data["closed_loop_poles"]) > 0
    assert data["peak"] is None and data["settling_time"] is None and "unstable" in data["note"]
    assert all(r["met"] is False and r["value"] is None for r in data["requirements"])
    status, out, _ = cli("control", "quarter_bus", "--pid", "Kp=-1e6,Ki=1e5")
    assert "UNSTABLE" in out


def test_lqr_and_skyhook_from_the_command_line(cli):
    status, out, _ = cli("control", "quarter_bus", "--lqr", "Y1=1e8,body_acceleration=1,r=1e-6",
                         "--requirement", "step:0.1m Y1 peak:50mm", "--dt", "2ms", "--json")
    data = json.loads(out)
    assert status == 0 and data["stable"] and data["closed_loop"] == "quarter_bus_state_feedback"
    status, out, _ = cli("control", "quarter_bus", "--skyhook", "X1=5000", "--requirement",
                         "step:0.1m X1 band:5mm settle:5s", "--dt", "2ms", "--json")
    assert json.loads(out)["stable"] and "c_sky" in json.loads(out)["characteristic_polynomial"]


def test_semi_active_from_the_command_line_is_simulated_sampled_with_the_passive_bounds_as_poles(cli, bus):
    status, out, _ = cli("control", "quarter_bus", "--semi-active", "X1=4e4,c_min=1e3,c_max=6e4", "--requirement",
                         "step:0.1m Y1 peak:20cm", "--dt", "2ms", "--t-end", "3", "--json")
    data = json.loads(out)
    assert status == 0 and data["stable"] is True and data["routh_stable"] is None
    assert data["gains"] == {"c_sky": 4e4, "c_min": 1e3, "c_max": 6e4}
    # Each bound is the bus with a plain damper of that rate added to B1, U = 0.
    for name, rate in (("c_min", 1e3), ("c_max", 6e4)):
        A = numeric.state_space(bus, {"B1": 350.0 + rate}).A
        want = np.sort_complex(np.linalg.eigvals(A))
        got = np.sort_complex(np.array([complex(*p) for p in data["bound_poles"][name]]))
        assert np.allclose(got, want, rtol=1e-9)
    # The damper sits between its bounds, so the peak lies between the two passive loops' peaks.
    t = np.arange(0, 3 + 1e-9, 2e-3)
    peaks = []
    for rate in (1e3, 6e4):
        G = numeric.transfer_function(bus, "W", "Y1", {"B1": 350.0 + rate})
        peaks.append(np.max(np.abs(0.1 * np.squeeze(control.step_response(G, T=t).outputs))))
    assert min(peaks) * 0.5 < data["peak"] < max(peaks) * 1.5
    assert data["requirements"][0]["value"] == pytest.approx(data["peak"])


@pytest.mark.parametrize("args, message", [
    (["--pid", "Kx=1"], "unknown PID gain 'Kx'"),
    (["--semi-active", "X1=4e4,c_min=1e3"], "COORDINATE=C_SKY,c_min=C,c_max=C"),
    (["--semi-active", "X1=4e4,c_min=1e3,c_max=6e4", "--tune"], "nonlinear"),
    (["--pid", "Kp=1,Tf=0.01"], "without a D term"),
    (["--pid", "Kp=1,Kd=1,Tf=-1ms"], "negative"),
    (["--pid", "Kp=1", "--measure", "Y9"], "unknown output 'Y9'"),
    (["--pid", "Kp=1", "--actuate", "F"], "unknown input 'F'"),
    (["--pid", "Kp=1", "--actuate", "W"], "through its rate"),
    (["--pid", "Kp=1", "--bounds", "Kp=1:2"], "--tune"),
    (["--pid", "Kp=1", "--tune", "--bounds", "Ki=1:2"], "not a gain"),
    (["--state-feedback", "X9=1"], "state 'X9'"),
    (["--pid", "Kp=1", "--requirement", "step:0.1m Y1 peak:5mm", "--set", "Ki=3"], "unknown parameter 'Ki'"),
])
def test_bad_controller_input_is_exit_2_and_one_line(cli, args, message):
    status, out, err = cli("control", "quarter_bus", *args)
    assert status == 2 and out == ""
    assert message in err and err.count("\n") == 1
