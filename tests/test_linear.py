"""Linearization, M/C/K and the exact state-space realization of damper-driven inputs."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from symveh import ModelSpec, SymvehError, derive, load_model, t


def _syms(model):
    return {p.name: p.symbol for p in model.params}


def test_quarter_car_matrices_equal_the_hand_derivation():
    model = load_model("quarter_car")
    p = _syms(model)
    lin = derive(model).linear
    m_s, m_u, k_s, c_s, k_t, c_t = (p[n] for n in ["m_s", "m_u", "k_s", "c_s", "k_t", "c_t"])
    # From the free-body equations of REFERENCE model 2.
    assert lin.M == sp.Matrix([[m_s, 0], [0, m_u]])
    assert lin.C == sp.Matrix([[c_s, -c_s], [-c_s, c_s + c_t]])
    assert lin.K == sp.Matrix([[k_s, -k_s], [-k_s, k_s + k_t]])
    assert lin.B0 == sp.Matrix([[0], [k_t]])
    assert lin.B1 == sp.Matrix([[0], [c_t]])
    assert lin.exact


def test_damper_driven_input_gets_a_shifted_velocity_state():
    ss = derive(load_model("quarter_car")).state_space
    assert ss.states == ("z_s", "z_u", "z_s_dot", "p_z_u")
    # u' never appears: B has no s, and the shift is visible in B's position rows.
    assert ss.B[1, 0] != 0 and ss.B[0, 0] == 0


def test_state_space_reproduces_the_second_order_response_in_time():
    """Simulate both forms with a smooth road input; the states must give the same z_s, z_u."""
    from scipy.integrate import solve_ivp

    from symveh import numeric

    model = load_model("quarter_car")
    params = {"c_t": 564.0}
    A, B, C, D = numeric.state_space_matrices(model, params)
    gen = numeric.load_generated(model)
    values = numeric.parameter_values(model, params)
    road = lambda tt: 0.01 * np.sin(2 * np.pi * 3 * tt)  # noqa: E731
    road_rate = lambda tt: 0.01 * 2 * np.pi * 3 * np.cos(2 * np.pi * 3 * tt)  # noqa: E731
    ts = np.linspace(0, 1, 201)
    lin = solve_ivp(lambda tt, x: A @ x + B[:, 0] * road(tt), (0, 1), np.zeros(4), t_eval=ts, rtol=1e-10, atol=1e-13)
    full = solve_ivp(lambda tt, x: gen.rhs(x, [road(tt)], [road_rate(tt)], **values), (0, 1),
                     np.zeros(4), t_eval=ts, rtol=1e-10, atol=1e-13)
    y_lin = C @ lin.y + D @ road(ts)[None, :]
    assert np.allclose(y_lin[0], full.y[0], atol=1e-9)
    assert np.allclose(y_lin[1], full.y[1], atol=1e-9)


def test_output_needing_an_input_derivative_is_refused():
    spec = ModelSpec("wheel_on_damper", "Mass on a tyre damper")
    m = spec.param("m", 1.0, "kg", "mass")
    c = spec.param("c", 1.0, "N*s/m", "damper")
    k = spec.param("k", 1.0, "N/m", "spring")
    x = spec.coordinate("x", "m", "position")
    r = spec.input("r", "m", "road")
    spec.output("acceleration", x.diff(t, 2), "m/s**2", "acceleration: needs r' through the damper")
    spec.newton(x, m * x.diff(t, 2), k * (r - x) + c * (r.diff(t) - x.diff(t)))
    spec.mass(m, x.diff(t))
    spec.spring(k, x - r)
    spec.damper(c, x.diff(t) - r.diff(t))
    with pytest.raises(SymvehError, match="'acceleration'.*derivative of input 'r'.*improper"):
        _ = derive(spec.build()).state_space


def _pendulum():
    spec = ModelSpec("pendulum", "Pendulum with a torque input")
    m = spec.param("m", 2.0, "kg", "bob mass")
    ell = spec.param("l", 0.5, "m", "length")
    g = spec.param("g", 9.81, "m/s**2", "gravity")
    th = spec.coordinate("theta", "rad", "angle from hanging straight down")
    tau = spec.input("tau", "N*m", "torque at the pivot")
    spec.output("theta", th, "rad", "angle")
    spec.newton(th, m * ell**2 * th.diff(t, 2), -m * g * ell * sp.sin(th) + tau)
    spec.kinetic(m * ell**2 * th.diff(t) ** 2 / 2)
    spec.potential(-m * g * ell * sp.cos(th))
    spec.generalized_force(th, tau)
    return spec.build()


def test_nonlinear_model_linearizes_about_its_equilibrium():
    model = _pendulum()
    d = derive(model)
    assert d.agreement.agree
    p = _syms(model)
    assert not d.linear.exact
    assert sp.simplify(d.linear.K[0, 0] - p["m"] * p["g"] * p["l"]) == 0
    assert d.linear.operating_point == {d.symbols.q[0]: 0}
