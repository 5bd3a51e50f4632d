"""Closed loops: PID, state feedback, LQR and hook laws on the quarter bus, against hand-built loops.

Reference forms are written here from REFERENCE R3/R8, not taken from the code:
``Y1 = G1 U + G2 W`` and ``U = -C(s) Y1`` give ``Y1/W = G2 / (1 + C G1)``, so the
characteristic polynomial is ``s (Tf s + 1) Delta + (Kp s (Tf s + 1) + Ki (Tf s + 1) + Kd s^2) N1``.
"""

from __future__ import annotations

import doctest
import importlib

import control
import numpy as np
import pytest
import sympy as sp

from symveh import SymvehError, load_model, numeric, s
from symveh.analysis.roads import Step
from symveh.analysis.simulate import simulate_linear
from symveh.control import PID, SemiActiveSkyhook, Skyhook, StateFeedback, close_loop, groundhook, lqr
from symveh.control.routh import hurwitz_stable, routh_conditions
from tests.conftest import ROOT

M1, M2, K1, K2, B1, B2 = sp.symbols("M1 M2 K1 K2 B1 B2", positive=True)
Kp, Ki, Kd = sp.symbols("Kp Ki Kd", real=True)
Tf = sp.Symbol("Tf", positive=True)
DELTA = sp.expand((M1 * s**2 + B1 * s + K1) * (M2 * s**2 + (B1 + B2) * s + K1 + K2) - (B1 * s + K1) ** 2)
N1 = (M1 + M2) * s**2 + B2 * s + K2                 # Y1/U numerator
N2 = -M1 * B2 * s**3 - M1 * K2 * s**2               # Y1/W numerator
#: Gain sets: the CTMS-style PID, a softer one, a PD and a PI (each with its own loop structure below).
GAINS = [dict(Kp=832100.0, Ki=624075.0, Kd=208025.0, Tf=0.01), dict(Kp=2e5, Ki=1e5, Kd=5e4, Tf=0.005),
         dict(Kp=5e6, Ki=4e6, Kd=3e5, Tf=0.002)]


@pytest.fixture(scope="module")
def bus():
    return load_model("quarter_bus", ROOT)


@pytest.fixture(scope="module")
def pid_loop(bus):
    return close_loop(bus, PID(**GAINS[0]), "U", "Y1")


def _same(a: sp.Expr, b: sp.Expr) -> bool:
    """Equal as polynomials in symbols matched by name (the model's carry their own assumptions)."""
    plain = {x: sp.Symbol(x.name) for x in (sp.sympify(a).free_symbols | sp.sympify(b).free_symbols)}
    return sp.expand(sp.sympify(a).xreplace(plain) - sp.sympify(b).xreplace(plain)) == 0


def _hand_loop(bus, gains):
    """The same loop built by hand in python-control: Y1/W = G2 / (1 + C G1) with control.feedback."""
    G1 = numeric.transfer_function(bus, "U", "Y1")
    G2 = numeric.transfer_function(bus, "W", "Y1")
    sv = control.tf("s")
    C = 0
    if "Kp" in gains:
        C = C + gains["Kp"]
    if "Ki" in gains:
        C = C + gains["Ki"] / sv
    if "Kd" in gains:
        C = C + (gains["Kd"] * sv / (gains["Tf"] * sv + 1) if gains.get("Tf") else gains["Kd"] * sv)
    return control.feedback(control.tf(1, 1), C * G1) * G2


# --------------------------------------------------------------------------- the PID loop is a model


def test_closed_loop_is_a_model_with_gains_as_parameters(pid_loop):
    m = pid_loop.model
    assert [x.name for x in m.inputs] == ["W"]
    assert [p.name for p in m.params][-4:] == ["Kp", "Ki", "Kd", "Tf"]
    assert [w.name for w in m.states] == ["Y1_int", "Y1_filt"]
    assert "U" in [y.name for y in m.outputs]
    assert pid_loop.derivation.agreement.agree


def test_characteristic_polynomial_is_exact_in_the_gains(pid_loop):
    expected = sp.expand(s * (Tf * s + 1) * DELTA + (Kp * s * (Tf * s + 1) + Ki * (Tf * s + 1) + Kd * s**2) * N1)
    got = pid_loop.characteristic_polynomial.as_expr()
    assert _same(got, expected)


def test_road_transfer_function_is_g2_over_one_plus_c_g1(pid_loop):
    num, den = pid_loop.transfer("W", "Y1")
    C = Kp + Ki / s + Kd * s / (Tf * s + 1)
    G1, G2 = N1 / DELTA, N2 / DELTA
    ref = sp.cancel(sp.together(G2 / (1 + C * G1)))
    assert _same(sp.numer(ref) * den.as_expr(), sp.denom(ref) * num.as_expr())


@pytest.mark.parametrize("gains", GAINS)
def test_step_response_matches_the_loop_built_by_hand_in_python_control(bus, pid_loop, gains):
    run = simulate_linear(pid_loop.model, Step(height=0.1), t_end=3.0, dt=2e-3, params=gains, outputs=["Y1"])
    hand = control.step_response(0.1 * _hand_loop(bus, gains), T=run.t)
    y = run.output("Y1")
    assert np.max(np.abs(y - np.squeeze(hand.outputs))) < 1e-7 * np.max(np.abs(y))


@pytest.mark.parametrize("gains", [dict(Kp=8e5, Kd=2e5, Tf=0.01), dict(Kp=8e5, Ki=6e5), dict(Kp=8e5, Kd=2e5)])
def test_pd_pi_and_ideal_derivative_loops_match_python_control(bus, gains):
    loop = close_loop(bus, PID(**gains), "U", "Y1")
    assert len(loop.model.states) == ("Ki" in gains) + bool(gains.get("Tf"))
    run = simulate_linear(loop.model, Step(height=0.1), t_end=2.0, dt=2e-3, outputs=["Y1"])
    hand = control.step_response(0.1 * _hand_loop(bus, gains), T=run.t)
    assert np.max(np.abs(run.output("Y1") - np.squeeze(hand.outputs))) < 1e-7 * np.max(np.abs(run.output("Y1")))


def _expected_roots(gains):
    values = {M1: 2500, M2: 320, K1: 80000, K2: 500000, B1: 350, B2: 15020}
    values.update({sym: sp.Rational(float(gains[sym.name])) for sym in (Kp, Ki, Kd, Tf)})
    poly = sp.expand(s * (Tf * s + 1) * DELTA + (Kp * s * (Tf * s + 1) + Ki * (Tf * s + 1) + Kd * s**2) * N1)
    return np.roots([float(c) for c in sp.Poly(poly.xreplace(values), s).all_coeffs()])


def test_poles_are_the_roots_of_the_hand_characteristic_polynomial(pid_loop):
    for gains in GAINS:
        got = np.array([complex(*p) for p in pid_loop.stability(gains)["closed_loop_poles"]])
        assert np.allclose(np.sort_complex(got), np.sort_complex(_expected_roots(gains)), rtol=1e-8)


# --------------------------------------------------------------------------- Routh-Hurwitz


def test_routh_conditions_of_a_cubic_are_the_textbook_ones():
    k = sp.Symbol("k", real=True)
    a0, a1, a2 = 2, 3, 5
    got = routh_conditions(sp.Poly(a0 * s**3 + a1 * s**2 + a2 * s + k, s))
    assert got[:3] == [2, 3, 5] and got[3] == k
    assert sp.expand(got[4] - (a1 * a2 - a0 * k)) == 0          # a1 a2 > a0 a3


def test_routh_verdict_agrees_with_the_roots_of_random_polynomials():
    rng = np.random.default_rng(3)
    for _ in range(200):
        roots = rng.normal(size=5) * 3 + 1j * rng.normal(size=5) * 3
        roots = np.concatenate([roots[:2], roots[:2].conj(), roots[4:].real])
        coeffs = np.real(np.poly(roots))
        assert hurwitz_stable(sp.Poly([float(c) for c in coeffs], s)) == bool(np.all(roots.real < 0))


def test_routh_conditions_in_the_gains_decide_like_the_poles(pid_loop):
    conditions = pid_loop.routh_hurwitz()
    assert all({x.name for x in c.free_symbols} <= {"Kp", "Ki", "Kd", "Tf"} for c in conditions)
    rng = np.random.default_rng(0)
    verdicts = set()
    for _ in range(16):
        gains = {"Kp": rng.uniform(-2e5, 2e6), "Ki": rng.uniform(-2e5, 2e6), "Kd": rng.uniform(-5e4, 5e5),
                 "Tf": rng.uniform(1e-3, 0.05)}
        point = {sym: sp.Rational(float(gains[sym.name])) for c in conditions for sym in c.free_symbols}
        by_conditions = all(c.xreplace(point) > 0 for c in conditions)
        by_poles = bool(np.all(_expected_roots(gains).real < 0))
        assert by_conditions == by_poles == pid_loop.stability(gains)["stable"]
        verdicts.add(by_poles)
    assert verdicts == {True, False}


def test_an_unstable_gain_set_is_reported_unstable(pid_loop):
    verdict = pid_loop.stability({"Kp": -1e6})
    assert verdict["stable"] is False and verdict["routh_stable"] is False
    assert max(p[0] for p in verdict["closed_loop_poles"]) > 0


# --------------------------------------------------------------------------- state feedback, LQR, hooks


def test_lqr_loop_has_the_poles_of_python_controls_lqr(bus):
    fb = lqr(bus, "U", outputs={"Y1": 1e8, "body_acceleration": 1.0}, r=1e-6)
    loop = close_loop(bus, fb, "U")
    A, B, C, D = numeric.state_space_matrices(bus)
    j = bus.input_index("U")
    rows = [bus.output_index("Y1"), bus.output_index("body_acceleration")]
    W = np.diag([1e8, 1.0])
    Q, N, R = C[rows].T @ W @ C[rows], C[rows].T @ W @ D[rows][:, [j]], 1e-6 + D[rows][:, [j]].T @ W @ D[rows][:, [j]]
    K, _, E = control.lqr(A, B[:, [j]], Q, R, N)
    got = np.array([complex(*p) for p in loop.stability()["closed_loop_poles"]])
    assert np.allclose(np.sort_complex(got), np.sort_complex(E), rtol=1e-6)
    assert np.allclose(list(fb.gains.values()), np.ravel(K))


def test_state_feedback_closed_loop_matrix_is_a_minus_bk(bus):
    gains = {"X1": 1e5, "X2": -2e4, "X1_dot": 3e3, "p_X2": -1e3}
    loop = close_loop(bus, StateFeedback(gains), "U")
    A, B, _, _ = numeric.state_space_matrices(bus)
    Acl = A - np.outer(B[:, bus.input_index("U")], list(gains.values()))
    Am, Bm, _, _ = numeric.state_space_matrices(loop.model)
    assert np.allclose(Am, Acl)
    assert np.allclose(Bm[:, 0], B[:, bus.input_index("W")])


def test_skyhook_and_groundhook_put_a_sky_damper_on_one_mass_and_its_reaction_on_the_other(bus):
    # U acts between body and axle: -c X1' on the body for the skyhook, +c X1' on the axle.
    c = sp.Symbol("c_sky", real=True)
    sky = close_loop(bus, Skyhook("X1", 5000.0), "U").characteristic_polynomial.as_expr()
    hand = sp.Matrix([[M1 * s**2 + (B1 + c) * s + K1, -(B1 * s + K1)],
                      [-(B1 * s + K1) - c * s, M2 * s**2 + (B1 + B2) * s + K1 + K2]])
    assert _same(sky, hand.det())
    g = sp.Symbol("c_gnd", real=True)
    ground = close_loop(bus, groundhook("X2", 5000.0), "U").characteristic_polynomial.as_expr()
    hand = sp.Matrix([[M1 * s**2 + B1 * s + K1, -(B1 * s + K1) - g * s],
                      [-(B1 * s + K1), M2 * s**2 + (B1 + B2 + g) * s + K1 + K2]])
    assert _same(ground, hand.det())


def test_semi_active_skyhook_never_injects_energy_and_is_the_min_damper_at_rest(bus):
    from symveh.analysis.roads import Bump
    from symveh.analysis.simulate import simulate_nonlinear

    loop = close_loop(bus, SemiActiveSkyhook("X1", 2e4, 500.0, 3e4), "U")
    assert loop.derivation.agreement.agree
    c_min = sp.Symbol("c_min", nonnegative=True)
    assert _same(loop.derivation.linear.C[0, 0], B1 + c_min)                 # linearized: the passive c_min
    run = simulate_nonlinear(loop.model, Bump(height=0.05, length=0.5, speed=10.0), 2.0, 1e-3, outputs=["U"])
    stroke_rate = run.states[:, 2] - run.states[:, 3]                         # X1' - X2', the damper's stroke
    force = run.output("U")
    power = force * stroke_rate                                               # > 0 would be energy put in
    assert np.max(power) <= 0 and np.min(power) < -100
    # Where it saturates it is the c_max damper; where the skyhook force is infeasible, the c_min one.
    sky = -2e4 * run.states[:, 2]
    feasible = (sky * stroke_rate < -500.0 * stroke_rate**2) & (sky * stroke_rate > -3e4 * stroke_rate**2)
    assert np.allclose(force[feasible], sky[feasible]) and feasible.any() and (~feasible).any()
    assert np.all(np.abs(force) <= 3e4 * np.abs(stroke_rate) + 1e-9)


# --------------------------------------------------------------------------- bad input


@pytest.mark.parametrize("build, message", [
    (lambda bus: close_loop(bus, PID(Kp=1.0), "F", "Y1"), "unknown input 'F'"),
    (lambda bus: close_loop(bus, PID(Kp=1.0), "U", "Y9"), "unknown output 'Y9'"),
    (lambda bus: close_loop(bus, PID(Kp=1.0), "U", "body_acceleration"), "acceleration"),
    (lambda bus: close_loop(bus, PID(Kp=1.0), "U"), "measured output"),
    (lambda bus: close_loop(bus, PID(Kp=1.0), "W", "Y1"), "through its rate"),
    (lambda bus: close_loop(bus, PID(Kp=1.0), "U", "Y1", disturbances=["Q"]), "unknown disturbance input"),
    (lambda bus: close_loop(bus, StateFeedback({"X9": 1.0}), "U"), "state 'X9'"),
    (lambda bus: close_loop(bus, Skyhook("X7", 1.0), "U"), "unknown coordinate"),
    (lambda bus: SemiActiveSkyhook("X1", 1.0, 5.0, 2.0), "c_min < c_max"),
    (lambda bus: PID(Kp=1.0, Tf=-0.01), "negative"),
    (lambda bus: PID(Kp=1.0, Tf=0.01), "without a D term"),
    (lambda bus: PID(), "at least one"),
    (lambda bus: PID(Kp=float("nan")), "not a finite number"),
    (lambda bus: close_loop(bus, PID(Kp=1.0), "U", "Y1").stability({"Ki": 1.0}), "Ki"),
    (lambda bus: lqr(bus, "U", states={"X1": -1.0}), "non-negative"),
])
def test_bad_controller_input_is_one_clear_sentence(bus, build, message):
    with pytest.raises(SymvehError, match=message) as info:
        build(bus)
    assert "\n" not in str(info.value)


def test_examples_in_the_control_docstrings_run():
    for name in ("symveh.control.loop", "symveh.control.controllers", "symveh.control.routh"):
        result = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
        assert result.failed == 0 and result.attempted > 0, name
