"""The nonlinear full car: agreement, numeric static equilibrium, its linearization, the nonlinear laws."""

import numpy as np
import pytest
import sympy as sp

from symveh import equilibrium, load_model, numeric
from symveh.analysis import roads
from symveh.analysis.simulate import simulate_linear, simulate_nonlinear
from symveh.derivation import derive
from symveh.numeric.loader import load_generated

G = 9.80665  # the model's default g
CORNERS = ("fl", "fr", "rl", "rr")


@pytest.fixture(scope="module")
def model():
    return load_model("full_car_nl")


@pytest.fixture(scope="module")
def mod(model):
    return load_generated(model)


def test_newton_euler_and_lagrange_forms_agree(model):
    d = derive(model)
    assert d.agreement.agree, d.agreement.describe()
    # Large angles: the pitch inertia seen by theta'' depends on the roll angle.
    p = {s.name: s for s in d.newton.mass_matrix.free_symbols}
    phi = model.coordinates[2].function
    want = p["I_pitch"] * sp.cos(phi) ** 2 + p["I_yaw"] * sp.sin(phi) ** 2
    assert sp.simplify(d.newton.mass_matrix[1, 1] - want) == 0


def test_operating_point_is_solved_numerically(model, mod):
    lin = derive(model).linear
    assert lin.numeric_equilibrium and not lin.exact
    assert [e.name for e in lin.equilibrium_symbols] == [f"{q.name}__eq" for q in model.coordinates]
    assert mod.OPERATING_POINT == "static equilibrium, solved numerically"


def test_defaults_rest_at_the_design_position_and_linearize_to_full_car(model, mod):
    """REFERENCE model 6: the reference deflections are the static ones, so the linear model is full_car's."""
    q = mod.static_equilibrium()
    assert np.max(np.abs(q)) < 1e-12
    linear = load_generated(load_model("full_car"))
    ref = load_model("full_car").defaults
    shared = {k: v for k, v in model.defaults.items() if k in ref}
    assert shared == {k: ref[k] for k in shared}
    for name in ("mass_matrix", "damping_matrix", "stiffness_matrix", "input_matrix", "input_rate_matrix"):
        got, want = getattr(mod, name)(), getattr(linear, name)()
        assert np.allclose(got, want, rtol=1e-10, atol=1e-8), name
    # At rest the compression rate applies: 4 dampers of c_s = 1000 in heave.
    assert mod.damping_matrix()[0, 0] == pytest.approx(4 * 1000.0)


def test_heavier_body_settles_where_the_forces_balance(model, mod):
    params = {"m_s": 1800.0}
    values = numeric.parameter_values(model, params)
    q = mod.static_equilibrium(**values)
    scipy_q = equilibrium.solve(derive(model), params)
    assert np.allclose(q, [scipy_q[c.name] for c in model.coordinates], atol=1e-10)
    assert q[0] < -0.01  # sinks
    # Statics: the tyres carry the whole weight; the body's springs carry the sprung weight.
    state = np.concatenate([q, np.zeros(7)])
    zero = np.zeros(8)
    y = mod.outputs(state, zero, zero, **values)
    names = list(mod.OUTPUTS)
    tyres = sum(y[names.index(f"tyre_force_{c}")] for c in CORNERS)
    assert tyres == pytest.approx((1800.0 + 4 * 59.0) * G, rel=1e-10)
    # Progressive springs: K_zz = sum of tangent rates k (delta / d0)^(n - 1) at the new deflections.
    p = values
    K = mod.stiffness_matrix(**values)
    rate = 0.0
    for c in CORNERS:
        k, d0 = (p["k_sf"], p["d_sf"]) if c[0] == "f" else (p["k_sr"], p["d_sr"])
        delta = d0 - y[names.index(f"travel_{c}")]
        rate += k * (delta / d0) ** (p["n_s"] - 1)
    assert K[0, 0] == pytest.approx(rate, rel=1e-10)
    assert rate > 2 * (p["k_sf"] + p["k_sr"])  # stiffer than at the design load


def test_generated_linearization_matches_the_direct_route(model, mod):
    params = {"m_s": 1700.0, "x_d": 0.1, "I_yaw": 3000.0}
    lin = equilibrium.linearize(derive(model), params)
    A, B = lin.state_matrices()
    A2, B2, _, _ = mod.state_space(**numeric.parameter_values(model, params))
    assert np.allclose(A, A2, rtol=1e-9, atol=1e-9) and np.allclose(B, B2, rtol=1e-9, atol=1e-9)


def test_equilibrium_is_vectorized(mod):
    q = mod.static_equilibrium(m_s=np.array([1400.0, 1600.0, 1800.0]))
    assert q.shape == (3, 7)
    assert np.all(np.diff(q[:, 0]) < 0)  # heavier sinks further


def test_dampers_are_softer_in_rebound(model, mod):
    values = model.defaults
    zero = np.zeros(8)
    accel = []
    for v in (0.1, -0.1):  # body rising (extension, rebound) and falling (compression)
        state = np.zeros(14)
        state[7] = v
        accel.append(mod.rhs(state, zero, zero, **values)[7])
    assert accel[0] == pytest.approx(-4 * 720.0 * 0.1 / 1500.0, rel=1e-10)
    assert accel[1] == pytest.approx(4 * 1000.0 * 0.1 / 1500.0, rel=1e-10)


def test_a_tyre_never_pulls(model, mod):
    values = model.defaults
    names = list(mod.OUTPUTS)
    zero = np.zeros(8)
    state = np.zeros(14)
    state[3] = values["d_tf"] + 0.01  # wheel fl lifted 1 cm above its free tyre radius
    state[10] = -0.5  # and falling towards the road
    y = mod.outputs(state, zero, zero, **values)
    assert y[names.index("tyre_force_fl")] == 0.0
    spring = values["k_sf"] * values["d_sf"] / values["n_s"] * ((values["d_sf"] + state[3]) / values["d_sf"]) ** values["n_s"]
    damper = values["c_s_rebound"] * 0.5  # the suspension extends at 0.5 m/s: rebound damping holds the wheel up
    want = (-spring + damper - values["m_u"] * G) / values["m_u"]
    assert mod.rhs(state, zero, zero, **values)[10] == pytest.approx(want, rel=1e-10)


def test_small_bump_nonlinear_matches_linear(model):
    """With equal damping both ways the remaining nonlinearity fades with the amplitude.

    (A piecewise-linear damper is nonlinear at every amplitude, so it is made symmetric here.)
    """
    kw = dict(t_end=1.5, dt=1e-3, outputs=["z", "theta", "tyre_force_fl"], params={"c_s_rebound": 1000.0})
    gaps = []
    for height in (0.002, 0.02):
        road = roads.parse_road(f"bump:height={height},length=0.5,speed=10")
        lin, nl = simulate_linear(model, road, **kw), simulate_nonlinear(model, road, **kw)
        peak = np.max(np.abs(lin.outputs), axis=0)
        gaps.append(np.max(np.abs(nl.outputs - lin.outputs), axis=0) / peak)
    assert np.all(gaps[0] < 0.03)  # ZOH against a continuous input accounts for about 1 % of it
    assert gaps[1][0] > 5 * gaps[0][0]  # heave: the relative gap grows with the amplitude


def test_big_bump_lifts_a_wheel_that_the_linear_model_pulls_down(model):
    road = roads.parse_road("bump:height=0.12,length=0.4,speed=20")
    kw = dict(t_end=1.0, dt=5e-4, outputs=["tyre_force_fl"])
    static = (1500.0 * G * 1.7 / 3.1 / 2 + 59.0 * G)
    lin = simulate_linear(model, road, **kw)
    nl = simulate_nonlinear(model, road, **kw)
    assert lin.outputs[:, 0].min() < -static * 1.05  # the linear tyre would pull
    assert nl.outputs[:, 0].min() == pytest.approx(-static, rel=1e-9)  # the nonlinear one leaves the road
    assert np.sum(np.isclose(nl.outputs[:, 0], -static, rtol=1e-9)) > 10


def test_every_check_passes(model):
    from symveh.checks import run_checks

    outcomes = {o.name: o for o in run_checks(model)}
    assert set(outcomes) >= {"newton_lagrange", "cramer_vs_state_space", "generated_vs_symbolic",
                             "design_position_linearizes_to_full_car", "tyres_carry_the_weight"}
    failed = [f"{o.name}: {o.detail}" for o in outcomes.values() if not o.passed]
    assert not failed, failed


def test_symbolic_transfer_functions_are_refused_with_a_pointer(model):
    from symveh.errors import SymvehError

    with pytest.raises(SymvehError, match="numerically solved equilibrium"):
        _ = derive(model).transfer


def test_report_points_to_the_numeric_transfer_functions(model):
    from symveh.report import report

    text = report(model, "markdown", checks=False, modes=False, transfer=True)
    assert "solved numerically for each parameter set" in text and "symveh tf full_car_nl" in text


def test_without_damping_energy_is_conserved_at_large_angles(model, mod):
    """An independent check of the large-angle equations: T + V stays constant along a free motion.

    T = 1/2 m_s z'^2 + 1/2 w.I.w + 1/2 m_u sum z_i'^2 with w = (phi', -theta' cos phi, theta' sin phi),
    V = gravity + the spring potentials (k d0^2 / (n (n + 1))) (delta / d0)^(n + 1); springs go slack and
    wheels may leave the road on the way, and the one-sided potentials still conserve energy.
    """
    from scipy.integrate import solve_ivp

    p = dict(model.defaults, c_s=0.0, c_s_rebound=0.0, c_t=0.0)
    zero, names = np.zeros(8), list(mod.OUTPUTS)
    x0 = np.concatenate([mod.static_equilibrium(**p), np.zeros(7)])
    x0[:3] += (0.03, 0.12, 0.25)  # lifted 3 cm, pitched 7 deg, rolled 14 deg

    def energy(x):
        phi, rates = x[2], x[7:10]
        w = (rates[2], -rates[1] * np.cos(phi), rates[1] * np.sin(phi))
        T = 0.5 * (p["m_s"] * rates[0] ** 2 + p["I_roll"] * w[0] ** 2 + p["I_pitch"] * w[1] ** 2
                   + p["I_yaw"] * w[2] ** 2 + p["m_u"] * np.sum(x[10:] ** 2))
        V = p["g"] * (p["m_s"] * x[0] + p["m_u"] * np.sum(x[3:7]))
        y = mod.outputs(x, zero, zero, **p)
        for c in CORNERS:
            axle = "f" if c[0] == "f" else "r"
            for k, d0, n, delta in ((p[f"k_s{axle}"], p[f"d_s{axle}"], p["n_s"], p[f"d_s{axle}"] - y[names.index(f"travel_{c}")]),
                                    (p["k_t"], p[f"d_t{axle}"], p["n_t"], p[f"d_t{axle}"] - y[names.index(f"tyre_{c}")])):
                V += k * d0**2 / (n * (n + 1)) * (max(delta, 0.0) / d0) ** (n + 1)
        return T + V, T

    from symveh.numeric.compiled import nonlinear_kernels, pack_parameters

    # The kernels of the suite's backend (tests/test_compiled_kernels.py holds them to numpy's rhs).
    rhs = nonlinear_kernels(mod).single(pack_parameters(mod, p))[0]
    sol = solve_ivp(lambda t, x: rhs(x, zero, zero), (0.0, 1.0), x0, method="DOP853",
                    rtol=1e-10, atol=1e-11, dense_output=True)
    assert sol.status == 0
    E, T = np.array([energy(sol.sol(t)) for t in np.linspace(0.0, 1.0, 150)]).T
    assert np.max(np.abs(sol.y[1])) > 0.2 and np.max(np.abs(sol.y[2])) > 0.3  # large angles indeed
    assert (E.max() - E.min()) < 1e-6 * T.max()


def test_an_independent_kanes_method_build_gives_the_same_equations(model):
    """Frames, points, a rigid body, particles and loads (tests/kane_full_car_nl.py) against the model."""
    from kane_full_car_nl import kane_full_car_nl, substitute_speeds

    d = derive(model)
    kane, _, q = kane_full_car_nl(model)
    plain = d.symbols.to_plain
    M_k = substitute_speeds(kane.mass_matrix, q).applyfunc(plain)
    f_k = substitute_speeds(kane.forcing, q).applyfunc(plain)
    M, f = d.newton.mass_matrix.applyfunc(plain), d.newton.forcing.applyfunc(plain)
    variables = [*d.symbols.q, *d.symbols.qd, *d.symbols.u, *d.symbols.ud]
    rng = np.random.default_rng(5)
    for _ in range(5):
        point = {p.symbol: p.default * rng.uniform(0.9, 1.1) for p in model.params}
        point.update({v: rng.normal(scale=0.05) for v in variables})
        point.update({v: rng.normal(scale=500.0) for v in d.symbols.u[4:]})  # active forces [N]
        got = np.array(f_k.xreplace(point).evalf(), dtype=float).ravel()
        want = np.array(f.xreplace(point).evalf(), dtype=float).ravel()
        assert np.allclose(got, want, rtol=1e-10, atol=1e-8 * np.max(np.abs(want)))
        assert np.allclose(np.array(M_k.xreplace(point).evalf(), dtype=float),
                           np.array(M.xreplace(point).evalf(), dtype=float), rtol=1e-12)


def test_lighter_gravity_lifts_the_car_and_an_odd_design_still_rests(model, mod):
    p = dict(model.defaults, g=4.0)
    q = mod.static_equilibrium(**p)
    assert q[0] > 0.01  # the preloads, set for 9.81 m/s^2, lift the body
    # A design 0.5x-2x off the defaults (found by the benchmark's sampler): spring preloads far from the
    # loads and a 5.9 m track. Newton from the reference position does not settle, yet the car rests there
    # (scipy's root finds the same point: tests/test_equilibrium_residual.py).
    odd = dict(m_s=1244.38, I_roll=411.58, I_pitch=2099.2, I_yaw=2854.3, m_u=51.86, k_sf=55185.3, k_sr=60215.3,
               n_s=0.8946, d_sf=0.2831, d_sr=0.1347, k_t=177769.9, n_t=1.1046, d_tf=0.0281, d_tr=0.0288,
               a=2.5021, b=2.3061, track=5.88, g=5.4473)
    q = mod.static_equilibrium(**odd)
    assert abs(q[1]) < np.pi / 2 and np.max(np.abs(mod.static_residual(q, **odd))) < 1e-6  # N, beside 1e4 N loads


def test_the_command_line_says_so_in_one_line(cli):
    # full_car_nl rests for every valid parameter set tried; a user's model without an equilibrium does not.
    status, out, err = cli("modes", "tests/user_models/no_equilibrium.py")
    assert status == 2 and "static equilibrium" in err and len(err.strip().splitlines()) == 1
