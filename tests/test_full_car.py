"""The 7-DOF full car: an independent KanesMethod derivation, symmetry, limits and the numeric TF route."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import KanesMethod, Particle, Point, ReferenceFrame, RigidBody, dynamicsymbols, inertia

from symveh import derive, load_model, numeric
from symveh.codegen.numpy_module import render_module
from symveh.model import t
from symveh.numeric.loader import module_from_source


@pytest.fixture(scope="module")
def car():
    return load_model("full_car")


def _kane_matrices(model):
    """M, C, K from sympy.physics.mechanics.KanesMethod, written from the sketch, not from the model's equations."""
    p = {q.name: q.symbol for q in model.params}
    coords = {q.name: q.function for q in model.coordinates}
    speeds = {name: dynamicsymbols(f"w_{name}") for name in coords}
    roads = {u.name: u.function for u in model.inputs}
    N = ReferenceFrame("N")
    O = Point("O")
    O.set_vel(N, 0)
    cg = Point("CG")
    cg.set_vel(N, speeds["z"] * N.z)
    frame = ReferenceFrame("B")
    # Small angles: roll about +x (left side up), pitch nose-up is a rotation about -y.
    frame.set_ang_vel(N, speeds["phi"] * N.x - speeds["theta"] * N.y)
    body = RigidBody("body", cg, frame, p["m_s"], (inertia(N, p["I_roll"], p["I_pitch"], 0), cg))
    bodies, loads = [body], []
    half = p["track"] / 2
    where = {"fl": (p["a"], half, p["k_sf"]), "fr": (p["a"], -half, p["k_sf"]),
             "rl": (-p["b"], half, p["k_sr"]), "rr": (-p["b"], -half, p["k_sr"])}
    # Anti-roll bars: a torsion spring on the difference of the axle's two travels, k_arb (x_l - x_r)^2 / 4.
    stretches = {c: coords["z"] + x * coords["theta"] + y * coords["phi"] - coords[f"z_{c}"]
                 for c, (x, y, _) in where.items()}
    partner = {"fl": ("fr", p["k_arb_f"]), "fr": ("fl", p["k_arb_f"]), "rl": ("rr", p["k_arb_r"]),
               "rr": ("rl", p["k_arb_r"])}
    for c, (x, y, k) in where.items():
        corner = Point(f"P_{c}")
        corner.set_vel(N, (speeds["z"] + x * speeds["theta"] + y * speeds["phi"]) * N.z)
        wheel = Point(f"W_{c}")
        wheel.set_vel(N, speeds[f"z_{c}"] * N.z)
        bodies.append(Particle(f"wheel_{c}", wheel, p["m_u"]))
        stretch = coords["z"] + x * coords["theta"] + y * coords["phi"] - coords[f"z_{c}"]
        rate = speeds["z"] + x * speeds["theta"] + y * speeds["phi"] - speeds[f"z_{c}"]
        other, k_arb = partner[c]
        spring = -k * stretch - p["c_s"] * rate + roads[f"u_{c}"] - k_arb * (stretch - stretches[other]) / 2
        tyre = p["k_t"] * (roads[f"r_{c}"] - coords[f"z_{c}"]) + p["c_t"] * (roads[f"r_{c}"].diff(t) - speeds[f"z_{c}"])
        loads += [(corner, spring * N.z), (wheel, (tyre - spring) * N.z)]
    kane = KanesMethod(N, q_ind=list(coords.values()), u_ind=list(speeds.values()),
                       kd_eqs=[coords[n].diff(t) - speeds[n] for n in coords])
    kane.kanes_equations(bodies, loads)
    forcing = kane.forcing
    q, u = list(coords.values()), list(speeds.values())
    return kane.mass_matrix, -forcing.jacobian(u), -forcing.jacobian(q)


def test_kanes_method_gives_the_same_mass_damping_and_stiffness(car):
    M, C, K = _kane_matrices(car)
    lin = derive(car).linear
    for ours, theirs in ((lin.M, M), (lin.C, C), (lin.K, K)):
        assert (ours - theirs).applyfunc(sp.simplify) == sp.zeros(7, 7)


def test_roll_does_not_couple_to_heave_or_pitch(car):
    lin = derive(car).linear
    for matrix in (lin.M, lin.C, lin.K):
        assert matrix[0, 2] == 0 and matrix[1, 2] == 0 and matrix[2, 0] == 0 and matrix[2, 1] == 0
    # A left/right asymmetric load (driver seat off-centre) still excites roll: the seat output sees phi.
    assert derive(car).state_space.C[car.output_index("seat_acceleration"), :].has(car.param("y_d").symbol)


def test_stiff_tyres_bring_the_body_modes_to_the_half_car(car):
    from symveh.checks import run_checks

    outcomes = {o.name: o for o in run_checks(car)}
    assert all(o.passed for o in outcomes.values()), [o.detail for o in outcomes.values() if not o.passed]
    assert "stiff_tyres_body_modes" in outcomes and "roll_decouples" in outcomes


def test_characteristic_polynomial_is_fully_symbolic_and_of_degree_14(car):
    den = derive(car).transfer.den
    assert den.degree() == 14
    p = {q.name: q.symbol for q in car.params}
    assert sp.expand(den.LC() - p["m_s"] * p["I_roll"] * p["I_pitch"] * p["m_u"] ** 4) == 0
    # Static: det K = product of the series rates' structure; it must vanish with k_t (wheels free).
    assert den.all_coeffs()[-1].subs(p["k_t"], 0) == 0


def test_road_to_heave_static_gain_is_the_lever_rule(car):
    # A front-left rise is half a front-axle rise (heave b/l per unit, the half-car lever rule) plus an
    # antisymmetric part that only rolls: the static heave gain is b / (2 l).
    num, den = numeric.tf_coefficients(car, "r_fl", "z")
    p = numeric.parameter_values(car)
    assert num[-1] / den[-1] == pytest.approx(p["b"] / (2 * (p["a"] + p["b"])), rel=1e-9)


def test_numeric_minor_expansion_matches_the_expanded_route_on_a_small_model():
    model = load_model("quarter_car")
    d = derive(model)
    expanded = module_from_source("qc_expanded", render_module(d, expanded_tf=True), "<expanded>")
    numeric_route = module_from_source("qc_numeric", render_module(d, expanded_tf=False), "<numeric>")
    point = {"c_t": 564.0, "k_s": 60000.0}
    assert np.allclose(numeric_route.tf_den(**point), expanded.tf_den(**point), rtol=1e-13)
    assert np.allclose(numeric_route.tf_num(**point), expanded.tf_num(**point), rtol=1e-13, atol=0)
    assert numeric_route.NUM_DEGREE == expanded.NUM_DEGREE
    # Structural zeros are exact zeros, not rounding residues: travel/z_r has no s^1 or s^0 term.
    travel = numeric_route.tf_pair("travel", "z_r", **point)[0]
    assert travel[-1] == 0.0 and travel[-2] == 0.0
