"""Internal states governed by first-order equations, through the whole pipeline.

The model files are written here as a user would: a mass with a Maxwell element
(a spring in series with a damper, whose node position is the internal state), a
quarter car whose damper is a Maxwell element, and a Maxwell element driven
through its damper by a moving base (an internal state driven by an input's
rate).  Reference transfer functions are the hand-derived impedance forms: the
Maxwell branch has the impedance ``k c s / (k + c s)``.
"""

from __future__ import annotations

import json
import textwrap

import numpy as np
import pytest
import scipy.signal
import sympy as sp

from symveh import derive, load_model, numeric
from symveh.analysis.roads import Step
from symveh.analysis.simulate import simulate_linear, simulate_nonlinear
from symveh.checks import run_checks
from symveh.codegen.numpy_module import render_module
from symveh.errors import SymvehError
from symveh.numeric.loader import module_from_source
from symveh.transfer import s, state_space_transfer

MAXWELL = '''
    """A mass on a spring to ground, and a Maxwell element (spring k in series with damper c) to ground."""

    from symveh import ModelSpec, t

    spec = ModelSpec("maxwell", "Mass with a Maxwell element", __doc__)
    m = spec.param("m", 10.0, "kg", "mass")
    k1 = spec.param("k1", 1000.0, "N/m", "spring from the mass to ground")
    k = spec.param("k", 4000.0, "N/m", "spring of the Maxwell element")
    c = spec.param("c", 200.0, "N*s/m", "damper of the Maxwell element")
    x = spec.coordinate("x", "m", "position of the mass, up")
    w = spec.state("w", "m", "node between the Maxwell spring and its damper, up")
    F = spec.input("F", "N", "force on the mass, up")
    spec.output("x", x, "m", "position of the mass")
    spec.output("damper_force", c * w.diff(t), "N", "force in the Maxwell damper, compression positive")

    spec.newton(x, m * x.diff(t, 2), F - k1 * x - k * (x - w), body="mass")
    # The node is massless: the spring's force equals the damper's.
    spec.first_order(w, c * w.diff(t), k * (x - w), element="Maxwell node")

    spec.mass(m, x.diff(t))
    spec.spring(k1, x)
    spec.generalized_force(x, F - k * (x - w))

    MODEL = spec.build()
'''

QUARTER_MAXWELL = '''
    """Quarter car whose suspension damper c_s sits in series with a spring k_m (a Maxwell element)."""

    from symveh import ModelSpec, t

    spec = ModelSpec("quarter_maxwell", "Quarter car with a Maxwell damper", __doc__)
    m_s = spec.param("m_s", 250.0, "kg", "sprung mass")
    m_u = spec.param("m_u", 35.0, "kg", "unsprung mass")
    k_s = spec.param("k_s", 16000.0, "N/m", "suspension spring")
    k_m = spec.param("k_m", 50000.0, "N/m", "spring in series with the damper (its mount)")
    c_s = spec.param("c_s", 1500.0, "N*s/m", "suspension damper")
    k_t = spec.param("k_t", 160000.0, "N/m", "tyre")
    z_s = spec.coordinate("z_s", "m", "body, up")
    z_u = spec.coordinate("z_u", "m", "wheel, up")
    w = spec.state("w", "m", "node between the damper (above) and its mount spring (below), up")
    z_r = spec.input("z_r", "m", "road, up")
    spec.output("z_s", z_s, "m", "body")
    spec.output("travel", z_s - z_u, "m", "suspension extension")
    spec.output("mount_force", k_m * (w - z_u), "N", "force in the mount spring, tension positive")

    # The damper between body and node pushes the body with c_s (w' - z_s') = k_m (z_u - w).
    spec.newton(z_s, m_s * z_s.diff(t, 2), -k_s * (z_s - z_u) + k_m * (z_u - w), body="body")
    spec.newton(z_u, m_u * z_u.diff(t, 2), k_s * (z_s - z_u) + k_m * (w - z_u) - k_t * (z_u - z_r), body="wheel")
    spec.first_order(w, c_s * w.diff(t), c_s * z_s.diff(t) + k_m * (z_u - w), element="damper node")

    spec.mass(m_s, z_s.diff(t))
    spec.mass(m_u, z_u.diff(t))
    spec.spring(k_s, z_s - z_u)
    spec.spring(k_t, z_u - z_r)
    spec.spring(k_m, w - z_u)
    spec.generalized_force(z_s, k_m * (z_u - w))

    MODEL = spec.build()
'''

BASE_MAXWELL = '''
    """A mass on a spring k1 to a moving base r, and a Maxwell element from the mass to the base (damper at the base)."""

    from symveh import ModelSpec, t

    spec = ModelSpec("base_maxwell", "Mass on a moving base with a Maxwell element", __doc__)
    m = spec.param("m", 10.0, "kg", "mass")
    k1 = spec.param("k1", 1000.0, "N/m", "spring from the mass to the base")
    k = spec.param("k", 4000.0, "N/m", "spring of the Maxwell element")
    c = spec.param("c", 200.0, "N*s/m", "damper of the Maxwell element, at the base")
    x = spec.coordinate("x", "m", "position of the mass, up")
    w = spec.state("w", "m", "node between the Maxwell spring and its damper, up")
    r = spec.input("r", "m", "base, up")
    spec.output("x", x, "m", "position of the mass")
    spec.output("damper_rate", w.diff(t) - r.diff(t), "m/s", "extension rate of the damper")
    {extra}
    spec.newton(x, m * x.diff(t, 2), -k1 * (x - r) - k * (x - w), body="mass")
    spec.first_order(w, c * (w.diff(t) - r.diff(t)), k * (x - w), element="Maxwell node")

    spec.mass(m, x.diff(t))
    spec.spring(k1, x - r)
    spec.generalized_force(x, -k * (x - w))

    MODEL = spec.build()
'''

M, K1, K, C = 10.0, 1000.0, 4000.0, 200.0


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    root = tmp_path_factory.mktemp("internal_states")
    for name, text in (("maxwell", MAXWELL), ("quarter_maxwell", QUARTER_MAXWELL),
                       ("base_maxwell", BASE_MAXWELL.replace("{extra}", ""))):
        (root / f"{name}.py").write_text(textwrap.dedent(text))
    return root


@pytest.fixture(scope="module")
def maxwell(folder):
    return load_model(str(folder / "maxwell.py"))


@pytest.fixture(scope="module")
def quarter(folder):
    return load_model(str(folder / "quarter_maxwell.py"))


@pytest.fixture(scope="module")
def base(folder):
    return load_model(str(folder / "base_maxwell.py"))


def _symbols(model):
    return {p.name: p.symbol for p in model.params}


def _equal(a: sp.Expr, b: sp.Expr) -> bool:
    return sp.cancel(sp.together(a - b)) == 0


# ----------------------------------------------------------------------------- Maxwell element


def test_maxwell_linear_blocks_and_states(maxwell):
    d = derive(maxwell)
    p = _symbols(maxwell)
    lin = d.linear
    assert d.agreement.agree and lin.exact
    assert lin.K == sp.Matrix([[p["k"] + p["k1"]]]) and lin.Kw == sp.Matrix([[-p["k"]]])
    assert lin.E == sp.Matrix([[p["c"]]]) and lin.Gq == sp.Matrix([[p["k"]]]) and lin.Gw == sp.Matrix([[-p["k"]]])
    assert d.state_space.states == ("x", "x_dot", "w")


def test_maxwell_transfer_function_equals_the_hand_derived_form(maxwell):
    d = derive(maxwell)
    p = _symbols(maxwell)
    m, k1, k, c = p["m"], p["k1"], p["k"], p["c"]
    want = (k + c * s) / ((m * s**2 + k1) * (k + c * s) + k * c * s)
    num, den = d.transfer.get("F", "x")
    assert _equal(num.as_expr() / den.as_expr(), want)
    # The damper's force c w' is the Maxwell branch's force k c s / (k + c s) x.
    num, den = d.transfer.get("F", "damper_force")
    assert _equal(num.as_expr() / den.as_expr(), want * k * c * s / (k + c * s))
    # The state space realizes the same transfer functions.
    ss_num, ss_den = state_space_transfer(d.state_space, 0)
    assert _equal(ss_num[0] / ss_den, want)
    assert _equal(ss_num[1] / ss_den, want * k * c * s / (k + c * s))


def _closed_form_coefficients():
    """x/F of the Maxwell model at the test's numbers, from the hand-derived form (highest power first)."""
    num = np.array([C, K])
    den = np.polyadd(np.polymul(np.polymul([M, 0, K1], [1.0]), [C, K]), [K * C, 0])
    return num, den


def test_maxwell_numbers_modes_and_step_response(maxwell):
    num, den = _closed_form_coefficients()
    got_num, got_den = numeric.tf_coefficients(maxwell, "F", "x")
    scale = got_den[0] / den[0]
    assert np.allclose(np.array(got_den) / scale, den, rtol=1e-12)
    assert np.allclose(np.array(got_num) / scale, num, rtol=1e-12)

    modes = numeric.modes(maxwell)
    assert np.isclose(modes.undamped_wn_rad_s[0], np.sqrt((K1 + K) / M))
    assert np.allclose(np.sort_complex(modes.poles), np.sort_complex(np.roots(den)), rtol=1e-9)

    # Unit step of F: x(t) from the partial fractions of (c s + k) / (s den(s)).
    t_end, dt = 1.5, 1e-3
    residues, poles, direct = scipy.signal.residue(num, np.polymul(den, [1.0, 0.0]))
    assert direct.size == 0 or np.all(direct == 0)
    t = np.arange(int(round(t_end / dt)) + 1) * dt
    want = np.real(sum(r * np.exp(pole * t) for r, pole in zip(residues, poles)))
    assert np.isclose(want[-1], 1 / K1, rtol=0.02)  # settling to the static deflection 1/k1

    linear = simulate_linear(maxwell, Step(height=1.0), t_end, dt, input="F")
    assert np.max(np.abs(linear.output("x") - want)) < 1e-9 * np.max(np.abs(want))  # ZOH is exact for a step
    nonlinear = simulate_nonlinear(maxwell, Step(height=1.0), t_end, dt, input="F", rtol=1e-9, atol=1e-12)
    assert np.max(np.abs(nonlinear.output("x") - want)) < 1e-5 * np.max(np.abs(want))
    # The damper force from the nonlinear outputs (c w', with w' from the first-order equation).
    assert np.max(np.abs(nonlinear.output("damper_force") - linear.output("damper_force"))) < 1e-5


def test_maxwell_generated_code_on_both_transfer_function_routes(maxwell):
    d = derive(maxwell)
    expanded = module_from_source("maxwell_expanded", render_module(d, expanded_tf=True), "<expanded>")
    minors = module_from_source("maxwell_minors", render_module(d, expanded_tf=False), "<minors>")
    assert expanded.NONLINEAR_STATES == ("x", "x_dot", "w") and expanded.INTERNAL_STATES == ("w",)
    params = {"m": np.array([10.0, 20.0]), "k1": 1000.0, "k": np.array([4000.0, 3000.0]), "c": 200.0}
    assert np.allclose(expanded.tf_den(**params), minors.tf_den(**params), rtol=1e-13)
    assert np.allclose(expanded.tf_num(**params), minors.tf_num(**params), rtol=1e-13)
    assert np.allclose(minors.state_coupling_matrix(**params)[:, 0, 0], -params["k"])
    # rhs on [x, x', w] is the linear model here.
    A, B, _, _ = expanded.state_space()
    x = np.array([0.01, -0.2, 0.004])
    assert np.allclose(expanded.rhs(x, [3.0], [0.0]), A @ x + B[:, 0] * 3.0, rtol=1e-13)
    assert np.allclose(expanded.rhs_jacobian(x, [3.0], [0.0]), A, rtol=1e-13)


def test_every_check_passes_on_the_maxwell_model(maxwell):
    outcomes = run_checks(maxwell)
    assert [o.name for o in outcomes] == ["newton_lagrange", "linearization_exact", "cramer_vs_state_space",
                                          "generated_vs_symbolic"]
    assert all(o.passed for o in outcomes), [o.detail for o in outcomes]


def test_commands_run_on_the_maxwell_file(cli, folder):
    path = str(folder / "maxwell.py")
    status, out, _ = cli("show", path)
    assert status == 0 and "Internal states" in out and "c*w' = k*(-w + x)" in out and "Kw" in out
    status, out, _ = cli("show", path, "--json")
    data = json.loads(out)
    assert data["internal_states"][0]["name"] == "w" and data["linear"]["E"] == [["c"]]
    status, out, _ = cli("tf", path, "--input", "F", "--output", "x", "--json")
    data = json.loads(out)
    assert status == 0 and sp.sympify(data["den_symbolic"]) is not None
    assert np.allclose(np.array(data["den"]) / data["den"][0], _closed_form_coefficients()[1] / (C * M))
    status, out, _ = cli("modes", path, "--json")
    assert status == 0 and len(json.loads(out)["poles"]) == 3
    status, out, _ = cli("simulate", path, "--input", "F", "--road", "step:1", "--t-end", "1", "--json")
    assert status == 0 and json.loads(out)["outputs"]["x"]["transient"]["final_value"] == pytest.approx(1 / K1)
    status, out, _ = cli("simulate", path, "--input", "F", "--road", "step:1", "--t-end", "0.5", "--nonlinear")
    assert status == 0 and "solve_ivp" in out
    status, out, _ = cli("report", path, "--format", "markdown", "--no-transfer")
    assert status == 0 and "## First-order equations" in out and "4 of 4 checks pass" in out


def test_a_state_at_rest_away_from_the_origin(tmp_path):
    text = (MAXWELL.replace('F = spec.input', 'g = spec.param("g", 9.81, "m/s**2", "gravity")\n    F = spec.input')
            .replace("F - k1 * x - k * (x - w), body", "F - k1 * x - k * (x - w) - m * g, body")
            .replace("spec.spring(k1, x)", "spec.spring(k1, x)\n    spec.potential(m * g * x)"))
    model = _build(tmp_path, "heavy_maxwell", text)
    d = derive(model)
    p = _symbols(model)
    x0 = -p["m"] * p["g"] / p["k1"]  # the spring k1 carries the weight; the Maxwell branch carries nothing
    sym = d.symbols
    assert d.agreement.agree and d.linear.exact
    assert d.linear.operating_point == {sym.q[0]: x0, sym.w[0]: x0}
    assert d.linear.K == sp.Matrix([[p["k"] + p["k1"]]]) and d.linear.Gw == sp.Matrix([[-p["k"]]])
    from symveh.numeric.loader import load_generated

    assert load_generated(model).internal_states_at_rest()[0] == pytest.approx(-10.0 * 9.81 / 1000.0, rel=1e-14)


# ----------------------------------------------------------------------------- quarter car


def test_quarter_car_with_a_maxwell_damper(quarter):
    d = derive(quarter)
    assert d.agreement.agree
    p = _symbols(quarter)
    m_s, m_u, k_s, k_m, c_s, k_t = (p[n] for n in ("m_s", "m_u", "k_s", "k_m", "c_s", "k_t"))
    # Suspension impedance: the spring beside the Maxwell branch.
    z = k_s + k_m * c_s * s / (k_m + c_s * s)
    det = (m_s * s**2 + z) * (m_u * s**2 + z + k_t) - z**2
    num, den = d.transfer.get("z_r", "z_s")
    assert _equal(num.as_expr() / den.as_expr(), z * k_t / det)
    num, den = d.transfer.get("z_r", "travel")
    assert _equal(num.as_expr() / den.as_expr(), -m_s * s**2 * k_t / det)
    assert den.degree() == 5


def test_nested_form_eliminates_the_internal_state(quarter):
    from symveh.nested import nested_form

    d = derive(quarter)
    nf = nested_form(d.linear, quarter)
    assert nf.leaves == ("w",) and nf.core == ("z_s", "z_u")
    assert _equal(nf.characteristic(), d.transfer.den.as_expr())
    for y in ("z_s", "travel", "mount_force"):
        num, den = d.transfer.get("z_r", y)
        assert _equal(nf.transfer("z_r", y), num.as_expr() / den.as_expr())


def test_symveh_check_passes_on_the_quarter_car_file(cli, folder, quarter):
    status, out, _ = cli("check", str(folder / "quarter_maxwell.py"), "--json")
    results = json.loads(out)
    assert status == 0 and len(results) == 4 and all(r["passed"] for r in results)
    generated = next(r for r in results if r["check"] == "generated_vs_symbolic")
    assert "18 functions and 3 numerators" in generated["detail"]


# ----------------------------------------------------------------------------- driven through the damper


def test_a_state_driven_by_the_input_rate_is_shifted(base):
    d = derive(base)
    p = _symbols(base)
    m, k1, k, c = p["m"], p["k1"], p["k"], p["c"]
    assert d.linear.Hd == sp.Matrix([[c]])
    assert d.state_space.states == ("x", "x_dot", "w_shifted")
    want = (k1 * (k + c * s) + k * c * s) / ((m * s**2 + k1) * (k + c * s) + k * c * s)
    num, den = d.transfer.get("r", "x")
    assert _equal(num.as_expr() / den.as_expr(), want)
    ss_num, ss_den = state_space_transfer(d.state_space, 0)
    assert _equal(ss_num[0] / ss_den, want)
    # w' - r' = k (x - w) / c needs no input rate although w' and r' each do; with w = w_shifted + r:
    assert d.state_space.C[1, :] == sp.Matrix([[k / c, 0, -k / c]]) and d.state_space.D[1, 0] == -k / c
    assert all(o.passed for o in run_checks(base))


def test_a_step_of_the_base_moves_the_node_with_it(base):
    # At the step the damper is rigid: w jumps with r, and both routes agree.
    linear = simulate_linear(base, Step(height=0.01), 1.0, 1e-3, input="r")
    nonlinear = simulate_nonlinear(base, Step(height=0.01), 1.0, 1e-3, input="r", rtol=1e-9, atol=1e-12)
    assert np.max(np.abs(nonlinear.output("x") - linear.output("x"))) < 1e-6 * 0.01
    assert linear.output("x")[-1] == pytest.approx(0.01, rel=0.05)


# ----------------------------------------------------------------------------- bad input


def _build(folder, name, text):
    path = folder / f"{name}.py"
    path.write_text(textwrap.dedent(text))
    return load_model(str(path))


def _broken(edit: tuple[str, str]) -> str:
    old, new = edit
    assert old in MAXWELL
    return MAXWELL.replace(old, new)


@pytest.mark.parametrize(("edit", "message"), [
    (("spec.first_order(w, c * w.diff(t), k * (x - w)", "spec.first_order(w, c * x.diff(t), k * (x - w)"),
     r"first-order equation of state 'w' .* does not contain its rate"),
    (('    spec.first_order(w, c * w.diff(t), k * (x - w), element="Maxwell node")\n', ""),
     r"needs exactly one first-order equation for state 'w'; found 0"),
    (("F - k1 * x - k * (x - w)", "F - k1 * x - c * w.diff(t)"),
     r"Newton equation of x.* uses the rate of an internal state"),
    (("spec.first_order(w, c * w.diff(t), k * (x - w)", "spec.first_order(w, c * w.diff(t) ** 2, k * (x - w)"),
     r"not linear in the states' rates"),
    (("k * (x - w), element", "k * (x - w) + x.diff(t, 2), element"), r"uses a second derivative"),
])
def test_bad_internal_state_declarations_are_refused(tmp_path, edit, message):
    with pytest.raises(SymvehError, match=message):
        _build(tmp_path, "bad_maxwell", _broken(edit))


def test_an_undeclared_state_is_refused(tmp_path):
    text = MAXWELL.replace('w = spec.state("w", "m", "node between the Maxwell spring and its damper, up")',
                           'from sympy.physics.mechanics import dynamicsymbols\n    w = dynamicsymbols("w")')
    with pytest.raises(SymvehError, match="not a declared state"):
        _build(tmp_path, "bad_maxwell", text)


def test_an_output_needing_the_input_rate_through_a_state_is_refused(tmp_path):
    text = BASE_MAXWELL.replace("{extra}", 'spec.output("node_rate", w.diff(t), "m/s", "rate of the node")')
    model = _build(tmp_path, "bad_base", text)
    with pytest.raises(SymvehError, match=r"output 'node_rate' .* derivative of input 'r' .*improper"):
        _ = derive(model).state_space


# ----------------------------------------------------------------------------- a nonlinear internal state

BOUC_WEN = '''
    """A mass on a Bouc-Wen hysteretic spring: alpha k x + (1 - alpha) k z with z' = A x' - beta |x'| z - gamma x' |z|."""

    import sympy as sp

    from symveh import ModelSpec, t

    spec = ModelSpec("bouc_wen", "Mass on a Bouc-Wen hysteretic spring", __doc__)
    m = spec.param("m", 1.0, "kg", "mass")
    k = spec.param("k", 1000.0, "N/m", "initial stiffness")
    alpha = spec.param("alpha", 0.5, "dimensionless", "share of the linear spring")
    A = spec.param("A", 1.0, "dimensionless", "Bouc-Wen A")
    beta = spec.param("beta", 30.0, "1/m", "Bouc-Wen beta")
    gamma = spec.param("gamma", 20.0, "1/m", "Bouc-Wen gamma")
    x = spec.coordinate("x", "m", "position of the mass")
    z = spec.state("z", "m", "hysteretic displacement")
    F = spec.input("F", "N", "force on the mass")
    spec.output("x", x, "m", "position of the mass")
    spec.output("z", z, "m", "hysteretic displacement")
    v = x.diff(t)
    spec.newton(x, m * x.diff(t, 2), F - alpha * k * x - (1 - alpha) * k * z, body="mass")
    spec.first_order(z, z.diff(t), A * v - beta * sp.Abs(v) * z - gamma * v * sp.Abs(z), element="Bouc-Wen")
    spec.mass(m, v)
    spec.spring(alpha * k, x)
    spec.generalized_force(x, F - (1 - alpha) * k * z)
    MODEL = spec.build()
'''


@pytest.fixture(scope="module")
def bouc_wen(folder):
    (folder / "bouc_wen.py").write_text(textwrap.dedent(BOUC_WEN))
    return load_model(str(folder / "bouc_wen.py"))


def test_bouc_wen_linearizes_to_its_initial_stiffness(bouc_wen):
    d = derive(bouc_wen)
    p = _symbols(bouc_wen)
    assert d.agreement.agree and not d.linear.exact
    assert d.linear.Gv == sp.Matrix([[p["A"]]]) and d.linear.Gw == sp.zeros(1, 1)
    # z = A x at small motion: the two springs add up to alpha k + (1 - alpha) k A.
    num, den = d.transfer.get("F", "x")
    want = 1 / (p["m"] * s**2 + p["alpha"] * p["k"] + (1 - p["alpha"]) * p["k"] * p["A"])
    assert _equal(num.as_expr() / den.as_expr(), want)


def test_bouc_wen_generated_jacobian_and_hysteresis(bouc_wen):
    from symveh.analysis.roads import Sine
    from symveh.numeric.loader import load_generated

    mod = load_generated(bouc_wen)
    x0 = np.array([0.01, -0.3, 0.004])
    jac = mod.rhs_jacobian(x0, [2.0], [0.0])
    h = 1e-7
    numeric_jac = np.column_stack([(mod.rhs(x0 + h * e, [2.0], [0.0]) - mod.rhs(x0 - h * e, [2.0], [0.0])) / (2 * h)
                                   for e in np.eye(3)])
    assert np.allclose(jac, numeric_jac, rtol=1e-6, atol=1e-6)
    # Driven hard at 1 Hz, z saturates at A / (beta + gamma) and never passes it (n = 1).
    z_max = 1.0 / (30.0 + 20.0)
    big = simulate_nonlinear(bouc_wen, Sine(amplitude=100.0, wavelength=1.0, speed=1.0), 3.0, 1e-3, input="F",
                             outputs=["z"])
    assert 0.9 * z_max < np.max(np.abs(big.output("z"))) <= z_max * (1 + 1e-6)
    # Driven gently, it is the linear model.
    gentle = Sine(amplitude=1e-3, wavelength=1.0, speed=1.0)
    small = simulate_nonlinear(bouc_wen, gentle, 1.0, 1e-3, input="F", outputs=["x"], rtol=1e-10, atol=1e-14)
    linear = simulate_linear(bouc_wen, gentle, 1.0, 1e-3, input="F", outputs=["x"])
    assert np.max(np.abs(small.output("x") - linear.output("x"))) < 1e-2 * np.max(np.abs(linear.output("x")))


def test_a_wrong_generalized_force_of_a_state_is_named(tmp_path):
    model = _build(tmp_path, "wrong_maxwell", MAXWELL.replace("spec.generalized_force(x, F - k * (x - w))",
                                                             "spec.generalized_force(x, F + k * (x - w))"))
    agreement = derive(model).agreement
    assert not agreement.agree
    assert [d.coordinate for d in agreement.disagreements] == ["x"]
    x, w = (q.function for q in (*model.coordinates, *model.states))
    # Newton has -k (x - w) on the right, the wrong Lagrange form +k (x - w): they differ by 2 k (x - w).
    assert sp.expand(agreement.disagreements[0].difference - 2 * _symbols(model)["k"] * (x - w)) == 0


# ----------------------------------------------------------------------------- a numerically solved equilibrium

HEAVY_PROGRESSIVE = '''
    """A mass with gravity on a progressive spring, and a Maxwell element to ground: the rest point has no closed form."""

    from symveh import ModelSpec, t
    from symveh.laws import progressive_spring

    spec = ModelSpec("heavy_progressive", "Mass on a progressive spring with a Maxwell element", __doc__)
    m = spec.param("m", 10.0, "kg", "mass")
    k1 = spec.param("k1", 2000.0, "N/m", "spring rate at its reference deflection")
    d0 = spec.param("d0", 0.02, "m", "reference deflection")
    n = spec.param("n", 1.5, "dimensionless", "nonlinear coefficient")
    k = spec.param("k", 4000.0, "N/m", "spring of the Maxwell element")
    c = spec.param("c", 200.0, "N*s/m", "damper of the Maxwell element")
    g = spec.param("g", 9.81, "m/s**2", "gravity")
    x = spec.coordinate("x", "m", "position of the mass, up from the spring's free length less d0")
    w = spec.state("w", "m", "node between the Maxwell spring and its damper, up")
    F = spec.input("F", "N", "force on the mass, up")
    spec.output("x", x, "m", "position of the mass")
    spring = progressive_spring(k1, d0, n, d0 - x)
    spec.newton(x, m * x.diff(t, 2), F + spring - k * (x - w) - m * g, body="mass")
    spec.first_order(w, c * w.diff(t), k * (x - w), element="Maxwell node")
    spec.mass(m, x.diff(t))
    spec.potential(m * g * x)
    spec.generalized_force(x, F + spring - k * (x - w))
    MODEL = spec.build()
'''


@pytest.fixture(scope="module")
def heavy(folder):
    (folder / "heavy_progressive.py").write_text(textwrap.dedent(HEAVY_PROGRESSIVE))
    return load_model(str(folder / "heavy_progressive.py"))


def test_internal_states_at_a_numerically_solved_equilibrium(heavy):
    from symveh import equilibrium
    from symveh.numeric.loader import load_generated

    d = derive(heavy)
    assert d.linear.numeric_equilibrium and len(d.linear.equilibrium_symbols) == 2
    # At rest the Maxwell branch carries nothing (w = x) and the spring the weight:
    # (k1 d0 / n) (delta / d0)^n = m g.
    m, k1, d0, n, k = 10.0, 2000.0, 0.02, 1.5, 4000.0
    delta = d0 * (n * m * 9.81 / (k1 * d0)) ** (1 / n)
    mod = load_generated(heavy)
    assert np.allclose(mod.static_equilibrium(), [d0 - delta, d0 - delta], rtol=1e-12)
    assert equilibrium.solve(d) == pytest.approx({"x": d0 - delta, "w": d0 - delta}, rel=1e-9)
    # The spring's rate there is k1 (delta / d0)^(n - 1); the Maxwell spring adds k.
    rate = k1 * (delta / d0) ** (n - 1)
    assert mod.stiffness_matrix()[0, 0] == pytest.approx(rate + k, rel=1e-12)
    A_numeric, _ = equilibrium.linearize(d).state_matrices()
    assert np.allclose(mod.state_matrix(), A_numeric, rtol=1e-12)
    assert np.isclose(numeric.modes(heavy).undamped_wn_rad_s[0], np.sqrt((rate + k) / m))
    assert all(o.passed for o in run_checks(heavy)), [o.detail for o in run_checks(heavy)]
    # Left alone, the nonlinear run stays at rest; a small force gives the linear response.
    still = simulate_nonlinear(heavy, Step(height=0.0), 0.5, 1e-3, input="F", rtol=1e-10, atol=1e-13)
    assert np.max(np.abs(still.output("x"))) < 1e-12
    step = Step(height=0.1)
    nonlinear = simulate_nonlinear(heavy, step, 1.0, 1e-3, input="F", rtol=1e-10, atol=1e-13)
    linear = simulate_linear(heavy, step, 1.0, 1e-3, input="F")
    assert np.max(np.abs(nonlinear.output("x") - linear.output("x"))) < 1e-2 * np.max(np.abs(linear.output("x")))


def test_verify_reads_internal_states_and_their_first_order_equations(maxwell):
    """Hand algebra may name an internal state: in a coordinate's equation and in its own first-order equation."""
    from symveh.verify import verify

    assert verify(maxwell, "eom:x", "m x'' = F - k1 x - k (x - w)").status == "equal"
    assert verify(maxwell, "eom:w", "c w' = k (x - w)").status == "equal"
    assert verify(maxwell, "eom:w", "c w' = k (w - x)").status == "not_equal"


def test_a_massless_coordinate_is_named_and_pointed_to_internal_states(tmp_path):
    """A node with no mass makes M singular: the message names the node and the fix, not an 'improper output'."""
    text = textwrap.dedent(MAXWELL).replace('w = spec.state("w", "m", "node between the Maxwell spring and its damper, up")',
                                           'w = spec.coordinate("w", "m", "node between the spring and the damper, up")')
    text = text.replace('spec.first_order(w, c * w.diff(t), k * (x - w), element="Maxwell node")',
                        'spec.newton(w, 0, k * (x - w) - c * w.diff(t), body="node")\n'
                        'spec.spring(k, x - w)\nspec.damper(c, w.diff(t))')
    text = text.replace("spec.generalized_force(x, F - k * (x - w))", "spec.generalized_force(x, F)")
    path = tmp_path / "massless.py"
    path.write_text(text)
    with pytest.raises(SymvehError, match="singular: w has no mass.*spec.state and spec.first_order"):
        _ = derive(load_model(str(path))).state_space
