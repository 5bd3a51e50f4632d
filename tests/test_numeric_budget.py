"""Hostile sizes and numbers: refused before any allocation with one line, or answered correctly."""

from __future__ import annotations

import json

import numpy as np
import pytest

from symveh import SymvehError, load_model, numeric
from symveh.analysis import budget
from symveh.analysis.transient import settled_outputs, transient_measures
from tests.conftest import ROOT

REFUSED = [
    (("bode", "quarter_car", "--input", "z_r", "--output", "z_s", "--points", "1000000000"), "1,000,000,000 frequencies"),
    (("sweep", "quarter_car", "--param", "c_s=1000:9000:100000000"), "100,000,000 designs"),
    (("sweep", "quarter_car", "--param", "c_s=1000:9000:20000", "--param", "k_s=1e4:1e5:20000"), "400,000,000 designs"),
    (("steady", "bicycle", "--speed", "0:1e9:1e-9"), "speed sweep of 1e+18 values"),
    (("simulate", "full_car", "--road", "step:1cm,speed=10", "--t-end", "50000"), "50,000,001 samples"),
    (("steady", "bicycle", "--speed", "20", "--step-steer", "never.png", "--t-end", "1e5"), "100,000,001 samples"),
    (("simulate", "quarter_car", "--road", "sine:amplitude=1cm,wavelength=1e-6,speed=10", "--t-end", "1",
      "--nonlinear"), "steps of 5e-09 s"),
    (("simulate", "quarter_car", "--road", "step:1cm", "--t-end", "1", "--dt", "1e-300"), "1e+300 samples"),
    (("simulate", "quarter_car", "--road", "step:1cm", "--t-end", "nan"), "--t-end"),
    (("simulate", "quarter_car", "--road", "step:1cm", "--t-end", "1", "--nonlinear", "--method", "Bogus"),
     "unknown integration method 'Bogus'"),
    (("sweep", "quarter_car", "--param", "c_s=1000:9000:3", "--metric", "wk:travel"), "acceleration in m/s**2"),
    (("simulate", "quarter_car", "--road", "iso:C,speed=20,profile_length=-5", "--t-end", "1"),
     "profile_length '-5' must be positive"),
    (("simulate", "quarter_car", "--road", "step:0.1,height=0.2", "--t-end", "1"), "gives height twice"),
    (("simulate", "quarter_car", "--road", "iso:C,speed=20,profile_length=1e9", "--t-end", "1"), "sine components"),
    (("modes", "quarter_car", "--set", "m_u=1e-300"), "not finite"),
    (("steady", "bicycle", "--speed", "1e300"), "not a vehicle speed"),
]


@pytest.mark.parametrize(("args", "message"), REFUSED, ids=[" ".join(a[:2]) + f" {i}" for i, (a, _) in enumerate(REFUSED)])
def test_hostile_sizes_and_values_are_one_line_exit_2(cli, args, message):
    status, out, err = cli(*args)
    assert status == 2, (out, err)
    assert len(err.strip().splitlines()) == 1 and message in err, err
    assert len(err) < 400  # no 300-digit numbers


def test_the_budget_says_the_size_the_limit_and_how_to_split():
    with pytest.raises(SymvehError, match=r"would need about .* MB, over the limit of 400 MB; split it"):
        budget.check_memory("a thing", 1e9, "split it")
    assert budget.check_memory("a thing", 1000, "split it") == 8000
    with pytest.raises(SymvehError, match="not a finite size"):
        budget.finite_count(float("inf"), "the count")
    with pytest.raises(SymvehError, match="over the limit of 200000"):
        budget.solver_steps(1.0, 1e-7)
    assert budget.solver_steps(1.0, 1e-3) == 1000
    assert budget.sweep_grid([10, 20]) == 200
    assert budget.range_count(0.0, 10.0, 2.5, "speeds") == 5


def test_bode_json_has_no_non_numbers_and_says_why(cli):
    status, out, _ = cli("bode", "smd", "--input", "F", "--output", "x", "--set", "c=0", "--f-min", "3.183098861837907",
                         "--f-max", "10", "--points", "3", "--json")
    assert status == 0
    data = json.loads(out, parse_constant=lambda c: pytest.fail(f"{c} in JSON"))
    assert data["magnitude"][0] is None and "unbounded" in data["non_finite"]["reason"]   # exactly at the undamped pole
    assert data["resonances"][0]["gain"] is None and data["resonances"][0]["w"] == pytest.approx(20.0)
    # Far beyond the float range |H| underflows to 0: refused with the highest frequency that is still a number.
    status, out, err = cli("bode", "quarter_car", "--input", "z_r", "--output", "z_s", "--f-max", "1e300", "--json")
    assert status == 2 and "give --f-max below" in err and out == ""


def test_negative_stiffness_modes_are_imaginary_not_zero():
    """The bicycle's K (the tyres' slip stiffness in y and psi) has a negative eigenvalue against M."""
    model = load_model("bicycle", ROOT)
    mod = numeric.load_generated(model)
    p = numeric.parameter_values(model)
    lam = np.linalg.eigvals(np.linalg.solve(mod.mass_matrix(**p), mod.stiffness_matrix(**p))).real
    result = numeric.modes(model)
    assert np.sum(result.undamped_unstable) == np.sum(lam < -1e-9 * np.max(np.abs(lam))) == 1
    i = int(np.argmax(result.undamped_unstable))
    assert np.isnan(result.undamped_wn_rad_s[i])
    assert result.undamped_growth_rate[i] == pytest.approx(np.sqrt(-lam.min()), rel=1e-9)
    data = result.to_json()
    assert data["undamped_wn_rad_s"][i] is None and data["undamped_unstable"][i] is True


def test_final_values_per_output_of_a_system_with_a_free_mode():
    """x1' = u (an integrator, never settles); x2' = -2 x2 + u (settles at u/2); y3 = x1 - ... sees the drift."""
    A = np.array([[0.0, 0.0], [0.0, -2.0]])
    B = np.array([[1.0], [1.0]])
    C = np.array([[1.0, 0.0], [0.0, 1.0], [1.0, 1.0]])
    D = np.zeros((3, 1))
    final = settled_outputs(A, B, C, D, np.array([3.0]))
    assert np.isnan(final.values[0]) and "never settles" in final.reasons[0]
    assert final.values[1] == pytest.approx(1.5, rel=1e-12) and final.reasons[1] == ""
    assert np.isnan(final.values[2]) and final.reasons[2]


def test_bicycle_step_steer_simulates_with_final_values_of_r_and_beta(cli):
    """The reproduction: r and beta settle at the steady-state gains times the steer."""
    status, out, err = cli("simulate", "bicycle", "--road", "step:1deg", "--input", "delta", "--set", "V=10",
                           "--t-end", "3", "--output", "r", "--output", "beta", "--json")
    assert status == 0, err
    data = json.loads(out)
    from symveh.handling.steady import steady_state

    steady = steady_state(load_model("bicycle", ROOT), [10.0]).results[0]
    delta = np.radians(1.0)
    assert data["outputs"]["r"]["transient"]["final_value"] == pytest.approx(steady.r_per_delta * delta, rel=1e-9)
    assert data["outputs"]["beta"]["transient"]["final_value"] == pytest.approx(steady.beta_per_delta * delta, rel=1e-9)


def test_overshoot_at_the_noise_floor_is_not_a_number(cli):
    """--set k_t=1e12: the travel returns to 0; its 'final value' is rounding, so no overshoot is given."""
    status, out, _ = cli("simulate", "quarter_car", "--road", "step:1cm", "--t-end", "3", "--set", "k_t=1e12",
                         "--output", "travel", "--output", "z_s", "--json")
    assert status == 0
    rows = json.loads(out)["outputs"]
    travel = rows["travel"]["transient"]
    assert travel["overshoot_percent"] is None and "noise floor" in travel["note"]
    assert rows["z_s"]["transient"]["final_value"] == pytest.approx(0.01, rel=1e-9)
    assert 0 < rows["z_s"]["transient"]["overshoot_percent"] < 100


def test_transient_measures_of_an_input_after_the_run():
    t = np.linspace(0.0, 1.0, 11)
    m = transient_measures(t, np.zeros(11), final_value=1.0, t0=1e300)
    assert "after the last sample" in m.note and m.to_json()["peak"] is None


def test_a_big_batch_of_metrics_runs_in_pieces_with_the_same_answer(monkeypatch):
    """The metrics split a batch that would exceed the budget; the pieces give the numbers of one call."""
    from symveh.analysis import metrics
    from symveh.analysis.roads import RandomRoad

    model = load_model("quarter_car", ROOT)
    road = RandomRoad(speed=20.0, road_class="C", seed=1)
    chosen = metrics.standard_metrics(model)
    params = {"c_s": np.linspace(1000.0, 4000.0, 7)}
    whole = metrics.frequency_domain(model, road, chosen, params=params, points=400)
    whole_t = metrics.time_domain(model, road, chosen, 3.0, params=params)
    monkeypatch.setattr(budget, "MEMORY_LIMIT_BYTES", 2 * 6 * 16 * 400 + 1)   # two designs a piece
    pieces = metrics.frequency_domain(model, road, chosen, params=params, points=400)
    monkeypatch.setattr(budget, "MEMORY_LIMIT_BYTES", 3 * 2 * 8 * 3001 * 5 + 1)  # three designs a piece
    pieces_t = metrics.time_domain(model, road, chosen, 3.0, params=params)
    for name in whole:
        assert pieces[name].shape == (7,) and np.allclose(pieces[name], whole[name], rtol=1e-12)
        assert np.allclose(pieces_t[name], whole_t[name], rtol=1e-12)


def test_an_unstable_run_past_the_float_range_is_refused_not_printed(cli):
    """Above its critical speed the bicycle diverges; 2000 s overflows: one line, no NaN printed."""
    status, out, err = cli("simulate", "bicycle", "--road", "step:1deg", "--input", "delta", "--set", "V=60",
                           "--t-end", "2000", "--dt", "0.01", "--output", "r", "--json")
    assert status == 2 and out == "" and "leaves the float range" in err and len(err.strip().splitlines()) == 1
