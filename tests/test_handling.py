"""Handling: stability derivatives, steady state, stability factor, conventions (cases R5 and R6)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import sympy as sp

from symveh import load_model
from symveh.handling.derivatives import handling_model
from symveh.handling.steady import steady_forms, steady_state
from symveh.handling.transient import eigenvalues_against_speed, step_steer

FT, LBF, SLUG = 0.3048, 4.4482216152605, 4.4482216152605 / 0.3048
DEG = math.pi / 180
#: REFERENCE R5 (corner entry #1, neutral steer), imperial as typed by a user.
R5 = {"a": "5 ft", "b": "5 ft", "C_F": "-630 lbf/deg", "C_R": "-630 lbf/deg", "m": "60 slug", "I_z": "600 slug*ft**2"}
R5_CLI = [item for k, v in R5.items() for item in ("--set", f"{k}={v}")]


@pytest.fixture(scope="module")
def bicycle():
    return load_model("bicycle")


def test_derivatives_are_derived_not_typed(bicycle):
    h = handling_model(bicycle)
    p = h.symbols
    assert sp.simplify(h.derivatives["N_r"] - (p["a"] ** 2 * p["C_F"] + p["b"] ** 2 * p["C_R"]) / p["V"]) == 0
    assert r"\text{yaw damping" in h.latex() and r"N_{r}" in h.latex()


def test_R5_derivatives_in_imperial_units(bicycle):
    sweep = steady_state(bicycle, [88 * FT], R5)
    d = sweep.results[0].derivatives
    # REFERENCE R5: Y_beta = -1260 lb/deg, N_beta = 0, Y_r = 0, N_r = -357.95 ft lb/(deg/s),
    # Y_delta = 630 lb/deg, N_delta = 3150 ft lb/deg.
    assert math.isclose(d["Y_beta"] * DEG / LBF, -1260, rel_tol=1e-4)
    assert abs(d["N_beta"]) < 1e-9 and abs(d["Y_r"]) < 1e-9
    assert math.isclose(d["N_r"] * DEG / (FT * LBF), -357.95, rel_tol=1e-4)
    assert math.isclose(d["Y_delta"] * DEG / LBF, 630, rel_tol=1e-4)
    assert math.isclose(d["N_delta"] * DEG / (FT * LBF), 3150, rel_tol=1e-4)


@pytest.mark.parametrize(("speed_ft_s", "r_per_delta", "beta_per_delta"), [(88, 8.800, -0.1436), (120, 12.0, -0.697),
                                                                            (50, 5.0, 0.292)])
def test_R5_steady_state_at_three_speeds(bicycle, speed_ft_s, r_per_delta, beta_per_delta):
    result = steady_state(bicycle, [speed_ft_s * FT], R5).results[0]
    # r/delta in (deg/s)/deg = 1/s; the printed table rounds beta/delta to 3-4 digits.
    assert math.isclose(result.r_per_delta, r_per_delta, rel_tol=1e-4)
    assert math.isclose(result.beta_per_delta, beta_per_delta, rel_tol=2e-3)
    assert result.stable


def test_R5_turn_radius_for_one_degree(bicycle):
    result = steady_state(bicycle, [88 * FT], R5).results[0]
    radius_ft = 1 / (result.curvature_per_delta * DEG) / FT
    assert math.isclose(radius_ft, 572.96, rel_tol=1e-4)


def test_R5_through_the_command_line(cli):
    status, out, _ = cli("steady", "bicycle", "--speed", "88ft/s", *R5_CLI, "--json")
    data = json.loads(out)
    assert status == 0
    row = data["results"][0]
    assert set(row) >= {"V", "derivatives", "K", "understeer_gradient_rad_per_g", "r_per_delta", "beta_per_delta",
                        "curvature_per_delta", "ay_per_delta", "stable"}
    assert math.isclose(row["V"], 88 * FT) and math.isclose(row["r_per_delta"], 8.8, rel_tol=1e-4)
    assert abs(data["K"]) < 1e-12
    assert "characteristic_speed" not in data and "critical_speed" not in data  # neutral steer


def test_convention_trap_same_vehicle_both_conventions(cli):
    positive = [arg.replace("-630", "630") for arg in R5_CLI]
    status, out_pos, _ = cli("steady", "bicycle", "--speed", "0:120:10ft/s", *positive, "--convention", "positive", "--json")
    assert status == 0
    _, out_neg, _ = cli("steady", "bicycle", "--speed", "0:120:10ft/s", *R5_CLI, "--json")
    pos, neg = json.loads(out_pos), json.loads(out_neg)
    assert pos["convention"] == "positive" and neg["convention"] == "derivative"
    for a, b in zip(pos["results"], neg["results"]):
        assert a["r_per_delta"] == pytest.approx(b["r_per_delta"]) and a["beta_per_delta"] == pytest.approx(b["beta_per_delta"])
    # Mixing them up is refused, not silently flipped.
    status, _, err = cli("steady", "bicycle", "--speed", "20", *positive)
    assert status == 2 and "derivative convention" in err


def test_R6_sweep_reports_critical_speeds_and_plots(cli, tmp_path):
    png = tmp_path / "r6.png"
    status, out, _ = cli("steady", "bicycle", "--speed", "0:80:5km/h", "--vary", "C_F=0.7,1,1.3", "--plot", str(png),
                         "--json")
    data = json.loads(out)
    assert status == 0 and png.stat().st_size > 10_000
    variants = {v["factor"]: v for v in data["variants"]}
    l, a, b, m = 2.560, 1.482, 1.078, 1528.68
    C = 2 * 300 / DEG  # REFERENCE R6: 300 N/deg per tyre, two tyres per axle
    for factor, v in variants.items():
        K = m / l**2 * (b / (factor * C) - a / C)  # Gillespie's form, positive stiffnesses
        assert v["K"] == pytest.approx(K, rel=1e-9)
        if K < 0:
            vc = math.sqrt(-1 / K)
            assert v["critical_speed"] == pytest.approx(vc, rel=1e-9) and "characteristic_speed" not in v
            above = [r for r in v["results"] if r["V"] > vc]
            below = [r for r in v["results"] if 0 < r["V"] < vc]
            assert above and all(not r["stable"] for r in above) and all(r["stable"] for r in below)
        else:
            assert v["characteristic_speed"] == pytest.approx(math.sqrt(1 / K), rel=1e-9)
            assert all(r["stable"] for r in v["results"])
    assert 0 < variants[1.0]["critical_speed"] * 3.6 < 80  # the baseline is oversteer within the sweep


def test_at_the_critical_speed_gains_are_unbounded_not_divided_by_zero(bicycle):
    vc = steady_state(bicycle, [10.0]).critical_speed
    result = steady_state(bicycle, [vc]).results[0]
    assert result.r_per_delta is None and result.curvature_per_delta is None
    assert not result.stable and "critical" in result.note


def test_understeer_gradient_and_neutral_steer_point(bicycle):
    """The understeer gradient by its definition: the slope of the steer angle against a_y in g.

    Two steady states of the (beta, r) state space (python-control's DC gain, no stability factor
    involved) give the steer per unit curvature, ``delta / kappa = l + K_us V^2 / g``; its slope in
    ``V^2 / g`` is the gradient.
    """
    import control

    from symveh.handling.systems import handling_state_space

    overrides = {"C_F": "-400 N/deg"}
    sweep = steady_state(bicycle, [20.0], overrides)
    g = 9.80665
    speeds = np.array([10.0, 30.0])
    r_per_delta = [control.dcgain(handling_state_space(bicycle, V, overrides)[1, bicycle.input_index("delta")])
                   for V in speeds]
    steer_per_curvature = speeds / np.array(r_per_delta, dtype=float)        # delta / (r / V)
    gradient = np.diff(steer_per_curvature)[0] / np.diff(speeds**2 / g)[0]
    assert sweep.understeer_gradient_rad_per_g == pytest.approx(gradient, rel=1e-9)
    assert steer_per_curvature[0] - gradient * speeds[0] ** 2 / g == pytest.approx(2.560, rel=1e-9)  # the wheelbase
    assert sweep.understeer_gradient_deg_per_g == pytest.approx(math.degrees(sweep.understeer_gradient_rad_per_g))
    assert sweep.K > 0 and sweep.neutral_steer_point_m < 0 and sweep.static_margin > 0  # understeer: NSP behind CG
    assert sweep.K_weights == pytest.approx(sweep.K) and sweep.K_derivatives == pytest.approx(sweep.K)


def test_side_force_and_yaw_moment_responses(bicycle):
    forms = steady_forms(bicycle)
    h = handling_model(bicycle)
    # The steady state solves A x + B u = 0 for every input.
    for inp in ("F_y", "M_z"):
        j = [u.name for u in bicycle.inputs].index(inp)
        x = sp.Matrix([forms.gains[("beta", inp)], forms.gains[("r", inp)]])
        assert (h.A * x + h.B[:, j]).applyfunc(sp.simplify) == sp.zeros(2, 1)


def test_step_steer_settles_to_the_steady_state_and_tyre_forces_balance(bicycle):
    run = step_steer(bicycle, [10.0], delta=DEG, t_end=8.0, overrides={"C_F": "-800 N/deg", "C_R": "-800 N/deg"})[0]
    ss = steady_state(bicycle, [10.0], {"C_F": "-800 N/deg", "C_R": "-800 N/deg"}).results[0]
    assert run.outputs["r"][-1] == pytest.approx(ss.r_per_delta * DEG, rel=1e-4)
    assert run.outputs["a_y"][-1] == pytest.approx(ss.ay_per_delta * DEG, rel=1e-4)
    m = 1528.68
    assert run.outputs["F_yf"][-1] + run.outputs["F_yr"][-1] == pytest.approx(m * run.outputs["a_y"][-1], rel=1e-6)
    assert run.outputs["beta"][0] == 0.0


def test_eigenvalues_cross_into_the_right_half_plane_at_the_critical_speed(bicycle):
    vc = steady_state(bicycle, [10.0]).critical_speed
    eig = eigenvalues_against_speed(bicycle, [0.9 * vc, 1.1 * vc])
    assert np.all(eig[0].real < 0) and np.any(eig[1].real > 0)


@pytest.mark.parametrize(("args", "message"), [
    (("--speed", "-5"), "negative"),
    (("--speed", "10:0:5km/h"), "start <= stop"),
    (("--speed", "1:2:3:4"), "neither one speed"),
    (("--speed", "20 kg"), "dimension"),
    (("--speed", "20", "--vary", "C_F=a,b"), "NAME=factor"),
    (("--speed", "20", "--set", "C_F=-630 lb/deg"), "lbf"),
])
def test_bad_steady_input_is_one_line_exit_2(cli, args, message):
    status, _, err = cli("steady", "bicycle", *args)
    assert status == 2 and message in err and len(err.strip().splitlines()) == 1


def test_steady_refuses_a_model_that_is_not_a_handling_model(cli):
    status, _, err = cli("steady", "quarter_car", "--speed", "20")
    assert status == 2 and "not a handling model" in err


def test_derivatives_command_lists_the_six_with_meanings(cli):
    status, out, _ = cli("derivatives", "bicycle", "--json")
    data = json.loads(out)
    assert status == 0 and set(data) == {"Y_beta", "Y_r", "Y_delta", "N_beta", "N_r", "N_delta"}
    assert sp.sympify(data["N_delta"]["expr"]) == -sp.Symbol("C_F") * sp.Symbol("a")
    assert "control" in data["Y_delta"]["meaning"] and "damping" in data["N_r"]["meaning"]
    status, out, _ = cli("derivatives", "bicycle", "--format", "latex")
    assert status == 0 and r"\dot\beta" in out and r"\delta" in out


def test_verify_knows_the_derivatives_and_the_stability_factor(cli):
    status, out, _ = cli("verify", "bicycle", "N_r", "(a^2 C_F + b^2 C_R)/V")
    assert status == 0 and "EQUAL" in out
    status, out, _ = cli("verify", "bicycle", "K", "m (b C_R - a C_F)/((a+b)^2 C_F C_R)")
    assert status == 1 and "SIGN" in out
    status, out, _ = cli("verify", "bicycle", "Y_r", "(a C_F + b C_R)/V")
    assert status == 1 and "NOT EQUAL" in out


def test_step_steer_from_the_command_line(cli, tmp_path):
    png = tmp_path / "step.png"
    status, out, _ = cli("steady", "bicycle", "--speed", "0:10:5", "--step-steer", str(png), "--t-end", "6",
                         "--set", "C_F=-400 N/deg", "--json")
    data = json.loads(out)
    assert status == 0 and png.stat().st_size > 10_000
    # V = 0 has no dynamics and is left out; the runs settle to the steady yaw rate for a 1 degree step.
    assert [r["V"] for r in data["step_steer"]] == [5.0, 10.0]
    steady = {r["V"]: r["r_per_delta"] for r in data["results"]}
    for run in data["step_steer"]:
        assert run["final"]["r"] == pytest.approx(steady[run["V"]] * DEG, rel=1e-2)
