"""Steady cornering of the four-wheel model: bicycle limit, load transfer closed forms, limits reported, never NaN."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from symveh import load_model
from symveh.elements.tyres import FialaTyre, LinearTyre
from symveh.handling.cornering import (
    bicycle_stability_factor,
    constant_radius,
    fit_stability_factor,
    friction_limit,
    solve_cornering,
)
from symveh.numeric import parameter_values
from symveh.tir import SAMPLE_TIR, read_tir

g = 9.80665


@pytest.fixture(scope="module")
def vehicle():
    return parameter_values(load_model("four_wheel"), {})


@pytest.fixture(scope="module")
def fiala():
    return FialaTyre.from_tir(read_tir(SAMPLE_TIR))


def bicycle_K(p, c_front, c_rear):
    """RCVD: K = -m N_beta / (l (Y_beta N_delta - N_beta Y_delta)) with the axle stiffnesses (negative)."""
    C_F, C_R = -2 * c_front, -2 * c_rear
    a, b, m = p["a"], p["b"], p["m"]
    Y_beta, N_beta, Y_delta, N_delta = C_F + C_R, a * C_F - b * C_R, -C_F, -a * C_F
    return -m * N_beta / ((a + b) * (Y_beta * N_delta - N_beta * Y_delta))


@pytest.mark.parametrize(("c_front", "c_rear"), [(30000.0, 45000.0), (52000.0, 38000.0)])
def test_linear_tyres_without_load_transfer_give_the_bicycle_slope(vehicle, c_front, c_rear):
    p = {**vehicle, "h_roll": 0.0, "h_rf": 0.0, "h_rr": 0.0}
    res = constant_radius(p, LinearTyre(c_front), LinearTyre(c_rear), 50.0, 0.9 * g, 50)
    l = p["a"] + p["b"]
    slope = np.polyfit(res.a_y, res.steer, 1)[0]
    assert slope == pytest.approx(l * bicycle_K(p, c_front, c_rear), rel=1e-6)
    fit = fit_stability_factor(res, l, (0.0, 0.9))
    assert fit.K == pytest.approx(bicycle_K(p, c_front, c_rear), rel=1e-6)
    assert bicycle_stability_factor(p, LinearTyre(c_front), LinearTyre(c_rear)) == pytest.approx(fit.K, rel=1e-9)
    # Kinematic steer at vanishing lateral acceleration: l / R.
    assert np.polyfit(res.a_y, res.steer, 1)[1] == pytest.approx(l / 50.0, rel=1e-6)


def test_fiala_tyres_approach_the_linearized_value_at_small_lateral_acceleration(vehicle, fiala):
    res = constant_radius(vehicle, fiala, fiala, 50.0, 0.9 * g, 200)
    l = vehicle["a"] + vehicle["b"]
    K_lin = bicycle_K(vehicle, fiala.calpha, fiala.calpha)
    small = fit_stability_factor(res, l, (0.0, 0.02)).K
    larger = fit_stability_factor(res, l, (0.0, 0.3)).K
    assert small == pytest.approx(K_lin, rel=0.01)
    assert abs(larger - K_lin) > abs(small - K_lin)


def test_wheel_loads_sum_to_weight_plus_downforce_and_split_by_the_closed_forms(vehicle, fiala):
    rng = np.random.default_rng(1)
    n = 50
    p = {**vehicle, "h_roll": rng.uniform(0.2, 0.6, n), "h_rf": rng.uniform(0, 0.15, n), "h_rr": rng.uniform(0, 0.2, n),
         "roll_share_f": rng.uniform(0.3, 0.8, n), "K_phi": rng.uniform(5e4, 1.5e5, n), "a_x": rng.uniform(-3, 3, n),
         "q_aero": rng.uniform(0, 0.8, n), "track_f": rng.uniform(1.4, 1.7, n)}
    V, R = rng.uniform(5, 20, n), rng.uniform(40, 200, n)
    res = solve_cornering(p, fiala, fiala, V, R)
    m, a, b, l = p["m"], p["a"], p["b"], p["a"] + p["b"]
    total = sum(res.loads.values())
    np.testing.assert_allclose(total, m * g + p["q_aero"] * V**2, rtol=1e-12)
    ay = V**2 / R
    # Roll about the axis through the roll centres: the CG h' above it, gravity's moment m g h' phi against the springs.
    arm = p["h_roll"]
    h = (p["h_rf"] * b + p["h_rr"] * a) / l + arm   # the CG height
    phi = m * ay * arm / (p["K_phi"] - m * g * arm)
    dF_f = (m * ay * (b / l) * p["h_rf"] + p["roll_share_f"] * p["K_phi"] * phi) / p["track_f"]
    dF_r = (m * ay * (a / l) * p["h_rr"] + (1 - p["roll_share_f"]) * p["K_phi"] * phi) / p["track_r"]
    np.testing.assert_allclose((res.loads["fr"] - res.loads["fl"]) / 2, dF_f, rtol=1e-10)
    np.testing.assert_allclose((res.loads["rr"] - res.loads["rl"]) / 2, dF_r, rtol=1e-10)
    # Together they react the overturning moment: m a_y h plus gravity's moment of the rolled body.
    moment = (res.loads["fr"] - res.loads["fl"]) / 2 * p["track_f"] + (res.loads["rr"] - res.loads["rl"]) / 2 * p["track_r"]
    np.testing.assert_allclose(moment, m * ay * h + m * g * arm * phi, rtol=1e-10)
    # Longitudinal transfer: m a_x h / l from the front to the rear axle.
    front = res.loads["fl"] + res.loads["fr"]
    np.testing.assert_allclose(front, m * g * b / l - m * p["a_x"] * h / l + p["q_aero"] * V**2 * b / l, rtol=1e-12)
    np.testing.assert_allclose(res.roll, phi, rtol=1e-12)


def test_the_whole_front_share_puts_the_elastic_transfer_on_the_front(vehicle, fiala):
    p = {**vehicle, "roll_share_f": 1.0, "h_rr": 0.0}
    res = solve_cornering(p, fiala, fiala, 15.0, 50.0)
    assert res.loads["rr"] == pytest.approx(res.loads["rl"], rel=1e-12)
    assert res.loads["fr"] > res.loads["fl"]


def test_beyond_the_friction_limit_is_reported_with_the_axle_and_never_nan(vehicle):
    # No load transfer and constant friction: each axle saturates at mu g exactly, the weaker one first.
    p = {**vehicle, "h_roll": 0.0, "h_rf": 0.0, "h_rr": 0.0}
    front, rear = FialaTyre(40000.0, 0.8, 0.8), FialaTyre(40000.0, 1.0, 1.0)
    limit, axle = friction_limit(p, front, rear, 50.0)
    assert float(limit) == pytest.approx(0.8 * g, rel=1e-9) and str(axle) == "front"
    limit, axle = friction_limit(p, rear, front, 50.0)
    assert float(limit) == pytest.approx(0.8 * g, rel=1e-9) and str(axle) == "rear"
    res = constant_radius(p, front, rear, 50.0, 1.0 * g, 20)
    beyond = res.a_y > 0.8 * g * (1 + 1e-9)
    assert np.all(res.status[beyond] == "friction_limit") and np.all(res.limit_axle[beyond] == "front")
    assert np.all(res.status[~beyond] == "ok")
    points = [res.point(i) for i in range(20)]
    text = json.dumps(points, allow_nan=False)  # strict JSON: no NaN anywhere
    assert all(pt["steer_deg"] is None for pt, b in zip(points, beyond) if b)
    assert "null" in text


def test_an_oversteering_car_beyond_its_critical_speed_is_reported_unstable(vehicle):
    p = {**vehicle, "h_roll": 0.0, "h_rf": 0.0, "h_rr": 0.0}
    c_f, c_r = 50000.0, 25000.0
    K = bicycle_K(p, c_f, c_r)
    assert K < 0
    v_crit = math.sqrt(-1 / K)
    V = np.array([0.5, 0.9, 1.1, 2.0]) * v_crit
    res = solve_cornering(p, LinearTyre(c_f), LinearTyre(c_r), V, 2000.0)
    assert res.stable.tolist() == [True, True, False, False]
    assert np.all(res.ok)
    # Its steer angle still follows delta = l/R + K l a_y: negative beyond the critical speed (counter-steer).
    l = p["a"] + p["b"]
    np.testing.assert_allclose(res.steer, l / 2000.0 + K * l * V**2 / 2000.0, rtol=1e-9)
    assert res.steer[-1] < 0


def test_variants_batch_like_single_runs(vehicle, fiala):
    from symveh.handling.cornering import scaled

    factors = np.array([0.7, 1.0, 1.3])
    batch = constant_radius(vehicle, scaled(fiala, {"calpha": factors}), fiala, 50.0, 0.9 * g, 30)
    assert batch.steer.shape == (3, 30)
    for i, f in enumerate(factors):
        one = constant_radius(vehicle, scaled(fiala, {"calpha": f}), fiala, 50.0, 0.9 * g, 30)
        np.testing.assert_allclose(np.nan_to_num(batch.steer[i]), np.nan_to_num(one.steer), rtol=1e-12)


def test_the_steady_state_is_a_rest_point_of_the_generated_nonlinear_model(vehicle, fiala):
    from symveh.numeric import load_generated

    model = load_model("four_wheel")
    gen = load_generated(model)
    V, R = 16.0, 50.0
    res = solve_cornering(vehicle, fiala, fiala, V, R)
    beta, phi, delta, r = float(res.beta), float(res.roll), float(res.steer), V / R
    state = np.array([0.0, 0.0, phi, V * beta, r, 0.0])   # psi = 0, so y' = V beta
    params = {k: v for k, v in vehicle.items() if k != "V"}
    rates = gen.rhs(state, np.array([delta, 0.0, 0.0]), np.zeros(3), V=V, **params)
    np.testing.assert_allclose(np.asarray(rates)[3:], [V * r, 0.0, 0.0], atol=1e-8 * V * r)


def test_the_linearization_has_the_bicycle_derivatives(vehicle):
    from symveh.numeric import load_generated

    gen = load_generated(load_model("four_wheel"))
    p = {**vehicle, "CALPHA_f": 41000.0, "CALPHA_r": 47000.0}
    C, K, B0 = (np.asarray(f(**p)) for f in (gen.damping_matrix, gen.stiffness_matrix, gen.input_matrix))
    C_F, C_R, a, b, V = -2 * 41000.0, -2 * 47000.0, p["a"], p["b"], p["V"]
    np.testing.assert_allclose([K[0, 1], -C[0, 1], B0[0, 0], K[1, 1], -C[1, 1], B0[1, 0]],
                               [C_F + C_R, (a * C_F - b * C_R) / V, -C_F, a * C_F - b * C_R,
                                (a**2 * C_F + b**2 * C_R) / V, -a * C_F], rtol=1e-12)


def test_cornering_command_json_contract(cli, tmp_path):
    status, out, err = cli("cornering", "four_wheel", "--radius", "50m", "--ay-max", "1.1g", "--points", "30",
                           "--json", "--plot", str(tmp_path / "steer.png"), "--loads-plot", str(tmp_path / "loads.png"))
    assert status == 0, err
    data = json.loads(out)
    for key in ("K", "understeer_gradient_rad_per_g", "fit_range_g", "ay_limit_g", "limit_axle", "K_bicycle", "radius"):
        assert key in data
    assert data["radius"] == 50.0 and data["fit_range_g"] == [0.0, 0.3] and data["limit_axle"] in ("front", "rear")
    assert data["understeer_gradient_rad_per_g"] == pytest.approx(data["K"] * 2.56 * g, rel=1e-9)
    points = data["points"]
    assert len(points) == 30 and set(points[0]["loads_N"]) == {"fl", "fr", "rl", "rr"}
    assert points[0]["V"] == pytest.approx(math.sqrt(1.1 * g / 30 * 50.0))
    assert {"V", "ay_g", "steer_deg", "beta_deg", "roll_deg", "slip_deg", "loads_N"} <= set(points[0])
    beyond = [p for p in points if p["ay_g"] > data["ay_limit_g"]]
    assert beyond and all(p["status"] == "friction_limit" and p["steer_deg"] is None for p in beyond)
    assert (tmp_path / "steer.png").stat().st_size > 0 and (tmp_path / "loads.png").stat().st_size > 0


def test_cornering_command_vary_and_tir(cli, tmp_path):
    soft = tmp_path / "soft.tir"
    soft.write_text(SAMPLE_TIR.read_text().replace("CALPHA                   = 800.0", "CALPHA = 400.0")
                    + "[EXTRA]\nFOO = 1.0\n")
    status, out, err = cli("cornering", "four_wheel", "--radius", "50m", "--ay-max", "0.5g", "--points", "10",
                           "--tir", str(SAMPLE_TIR), "--tir-rear", str(soft), "--vary", "CALPHA_front=0.7,1,1.3",
                           "--json")
    assert status == 0, err
    data = json.loads(out)
    assert [v["factor"] for v in data["variants"]] == [0.7, 1.0, 1.3]
    assert data["tir_unknown_keys"]["rear"] == ["EXTRA.FOO"]
    # A softer rear makes the car oversteer more; a stiffer front as well.
    K = [v["K_bicycle"] for v in data["variants"]]
    assert K[0] > K[1] > K[2]
    p = parameter_values(load_model("four_wheel"), {})
    assert K[1] == pytest.approx(bicycle_K(p, 800 * 180 / math.pi, 400 * 180 / math.pi), rel=1e-9)


def test_cornering_command_plots_the_manoeuvres(cli, tmp_path):
    ramp, step = tmp_path / "ramp.png", tmp_path / "step.png"
    status, out, err = cli("cornering", "four_wheel", "--radius", "50m", "--ay-max", "0.5g", "--points", "5",
                           "--steer-ramp", str(ramp), "--step-steer", str(step), "--speed", "54km/h", "--t-end", "4")
    assert status == 0, err
    assert ramp.stat().st_size > 0 and step.stat().st_size > 0 and f"wrote {ramp}" in out


@pytest.mark.parametrize(("args", "message"), [
    (["--radius=-5m", "--ay-max", "0.9g"], "not positive"),
    (["--radius", "50m", "--ay-max", "0.9g", "--vary", "CALPHA_middle=1,2"], "no such parameter"),
    (["--radius", "50m", "--ay-max", "0.9g", "--vary", "WIBBLE_front=1,2"], "has no WIBBLE"),
    (["--radius", "50m", "--ay-max", "0.9g", "--tir-rear", "x.tir"], "needs --tir"),
    (["--radius", "50m", "--ay-max", "0.9g", "--fit-range", "0.3,0.1"], "LOW < HIGH"),
])
def test_cornering_command_bad_input_is_one_line_and_exit_2(cli, args, message):
    status, out, err = cli("cornering", "four_wheel", *args)
    assert status == 2 and message in err and len(err.strip().splitlines()) == 1


def test_a_slow_steer_ramp_on_the_nonlinear_model_passes_through_the_steady_states(vehicle, fiala):
    from symveh.handling.manoeuvres import steer_ramp

    V, model = 15.0, load_model("four_wheel")

    def mismatch(rate_deg):
        """Steer angle of the ramp over the steady steer angle at the same lateral acceleration, at 1 and 2 deg."""
        t_end = 2.0 / rate_deg
        run = steer_ramp(model, V, math.radians(rate_deg), t_end, dt=t_end / 200, outputs=["r", "phi_out"])
        out, delta = np.asarray(run.outputs), np.asarray(run.inputs)[:, 0]
        errors = []
        for i in (100, 200):
            steady = solve_cornering(vehicle, fiala, fiala, V, V / out[i, 0])   # the radius of the yaw rate
            errors.append([delta[i] / float(steady.steer) - 1, out[i, 1] / float(steady.roll) - 1])
        return np.array(errors)

    fast, slow = mismatch(0.2), mismatch(0.05)
    # The ramp leads the steady state by its lag times the rate: a quarter of the rate, a quarter of the mismatch.
    assert np.all(np.abs(slow) < 0.03)
    np.testing.assert_allclose(slow[:, 0] / fast[:, 0], 0.25, atol=0.05)


def test_a_step_steer_settles_on_the_steady_state(vehicle, fiala):
    from symveh.handling.manoeuvres import step_steer_nonlinear

    V, delta = 15.0, math.radians(1.5)
    run = step_steer_nonlinear(load_model("four_wheel"), V, delta, t_end=6.0, outputs=["a_y"])
    a_y = float(np.asarray(run.outputs)[-1, 0])
    steady = solve_cornering(vehicle, fiala, fiala, V, V**2 / a_y)
    assert float(steady.steer) == pytest.approx(delta, rel=1e-3)


def test_roll_stiffness_comes_from_the_springs_and_bars_by_the_one_definition(vehicle):
    from symveh.handling.cornering import roll_from_suspension

    k_f, k_r, bar_f = 30000.0, 26000.0, 41000.0
    car = roll_from_suspension(vehicle, k_f, k_r, bar_f)
    # Each wheel pair at +-t/2: a spring pair gives k t^2 / 2, the bar (rate at the wheels) adds k_arb t^2 / 2.
    front = (k_f + bar_f) * vehicle["track_f"] ** 2 / 2
    rear = k_r * vehicle["track_r"] ** 2 / 2
    assert math.isclose(car["K_phi"], front + rear, rel_tol=1e-12)
    assert math.isclose(car["roll_share_f"], front / (front + rear), rel_tol=1e-12)
    # The share moves the lateral load transfer to the front: the front pair's load difference grows.
    soft = solve_cornering(roll_from_suspension(vehicle, k_f, k_r), LinearTyre(60000.0), LinearTyre(60000.0), 20.0, 60.0)
    stiff = solve_cornering(car, LinearTyre(60000.0), LinearTyre(60000.0), 20.0, 60.0)
    assert abs(stiff.loads["fl"] - stiff.loads["fr"]) > abs(soft.loads["fl"] - soft.loads["fr"])


def test_compliance_steer_lowers_the_effective_cornering_stiffness(vehicle):
    # Lateral-force compliance steer D in series with an axle of stiffness C: 1/C_eff = 1/C + D.
    # The exercise's factor 2.67 between the Fiala CALPHA (800 N/deg) and the 2-DOF 300 N/deg per
    # tyre is such a compliance: D = (1/300 - 1/800) deg/N per tyre, half of it per axle (two tyres).
    c = 800.0 * 180 / math.pi  # N/rad per tyre
    d_axle = (1 / 300.0 - 1 / 800.0) * math.pi / 180 / 2
    p = {**vehicle, "h_roll": 0.0, "h_rf": 0.0, "h_rr": 0.0, "compliance_steer_f": d_axle, "compliance_steer_r": d_axle}
    res = constant_radius(p, LinearTyre(c), LinearTyre(c), 50.0, 0.5 * g, 30)
    l = p["a"] + p["b"]
    c_eff = 300.0 * 180 / math.pi  # per tyre
    assert np.polyfit(res.a_y, res.steer, 1)[0] == pytest.approx(l * bicycle_K(p, c_eff, c_eff), rel=1e-6)
    assert bicycle_stability_factor(p, LinearTyre(c), LinearTyre(c)) == pytest.approx(bicycle_K(p, c_eff, c_eff), rel=1e-9)
