"""Interconnected suspensions: the elements, the roll-stiffness definition, the models with bars and
interconnections, and the design API, against closed forms written out here."""

from __future__ import annotations

import importlib.util
import json
import shutil
import subprocess

import numpy as np
import pytest
import scipy.linalg
import sympy as sp
from conftest import ROOT

from symveh import derive, load_model, numeric, t
from symveh.analysis.interconnection_design import (
    bar_rates_for_front_share,
    body_modes,
    interconnection_for_frequency_ratio,
    ride_comparison,
)
from symveh.analysis.metrics import frequency_domain, parse_metric
from symveh.analysis.roads import parse_road
from symveh.elements.interconnect import anti_roll_bar, bar_rate_at_wheels, front_rear_interconnection
from symveh.elements.roll_stiffness import axle_roll_stiffness, front_roll_share, roll_stiffness_share
from symveh.errors import SymvehError
from symveh.numeric.loader import load_generated

#: The last commit before the bars: full_car as it was.
BEFORE_BARS = "69de2d2"
RNG_SEED = 17


def _random_sets(count: int, ranges: dict[str, tuple[float, float]]) -> list[dict[str, float]]:
    rng = np.random.default_rng(RNG_SEED)
    return [{k: float(rng.uniform(lo, hi)) for k, (lo, hi) in ranges.items()} for _ in range(count)]


def _body_closed_form(p: dict[str, float]) -> np.ndarray:
    """Stiffness of the body [z, theta] on front/rear springs and the interconnection, from its energy.

    V = k_f x_f^2/2 + k_r x_r^2/2 + k_s (x_f + x_r)^2/4 + k_d (x_f - x_r)^2/4 with x_f = z + a th,
    x_r = z - b th, expanded by hand.
    """
    a, b, kf, kr = p["a"], p["b"], p["k_f"], p["k_r"]
    ks, kd = p.get("k_ic_sum", 0.0), p.get("k_ic_diff", 0.0)
    kzz = kf + kr + ks * 4 / 2
    kzt = kf * a - kr * b + ks * 2 * (a - b) / 2
    ktt = kf * a * a + kr * b * b + ks * (a - b) ** 2 / 2 + kd * (a + b) ** 2 / 2
    return np.array([[kzz, kzt], [kzt, ktt]])


def _quadratic_roots(p: dict[str, float], inertia: str) -> np.ndarray:
    """det(K - w^2 M) = 0 as m I w^4 - (K_zz I + K_tt m) w^2 + det K = 0, roots w (ascending)."""
    K = _body_closed_form(p)
    m, J = p["m"], p[inertia]
    w2 = np.roots([m * J, -(K[0, 0] * J + K[1, 1] * m), K[0, 0] * K[1, 1] - K[0, 1] ** 2]).real
    return np.sqrt(np.sort(w2))


def _heave_like(p: dict[str, float], inertia: str) -> float:
    """The independent car's heave-like frequency: pure heave, or the mode whose node lies farther out."""
    K = _body_closed_form(p)
    if K[0, 1] == 0:
        return float(np.sqrt(K[0, 0] / p["m"]))
    w = _quadratic_roots(p, inertia)
    nodes = K[0, 1] / (K[0, 0] - w**2 * p["m"])
    return float(w[int(np.argmax(np.abs(nodes)))])


# -- elements ----------------------------------------------------------------------------------

x1f, x2f = sp.Function("x1")(t), sp.Function("x2")(t)
ks_, kd_, cs_, cd_ = sp.symbols("k_s k_d c_s c_d", positive=True)


def test_interconnection_forces_are_minus_the_gradients_of_v_and_d():
    link = front_rear_interconnection(x1f, x2f, ks_, kd_, cs_, cd_)
    v1, v2 = x1f.diff(t), x2f.diff(t)
    for x, v, force in ((x1f, v1, link.forces[0]), (x2f, v2, link.forces[1])):
        want = -sp.diff(link.potential, x) - sp.diff(link.dissipation, v)
        assert sp.expand(force - want) == 0
    # Common motion: both units carry k_s x; opposed: k_d x each (rates at the wheels).
    X = sp.Symbol("X")
    common = [sp.expand(f.subs({x1f: X, x2f: X}).doit()) for f in link.forces]
    assert common == [-ks_ * X, -ks_ * X]
    opposed = [sp.expand(f.subs({x1f: X, x2f: -X}).doit()) for f in link.forces]
    assert opposed == [-kd_ * X, kd_ * X]


def test_an_anti_roll_bar_has_no_heave_rate_and_half_its_rate_on_one_wheel():
    bar = anti_roll_bar(x1f, x2f, kd_)
    X = sp.Symbol("X")
    assert [sp.expand(f.subs({x1f: X, x2f: X})) for f in bar.forces] == [0, 0]
    one = sp.expand(bar.forces[0].subs({x1f: X, x2f: 0}))
    assert one == -kd_ * X / 2


def test_rigid_body_stiffness_is_the_hessian_of_the_potential():
    z, th, p1, p2 = sp.symbols("z theta p1 p2")
    link = front_rear_interconnection(z + p1 * th, z + p2 * th, ks_, kd_)
    hessian = sp.hessian(link.potential, (z, th))
    assert (hessian - link.rigid_body_stiffness(p1, p2)).applyfunc(sp.expand) == sp.zeros(2, 2)
    terms = link.generalized_forces([z, th])
    assert sp.expand(terms[z] + sp.diff(link.potential, z)) == 0


def test_bar_rate_from_torsional_rate_matches_the_bar_energy():
    k_bar, arm, ratio = 1500.0, 0.25, 0.8
    x_l, x_r = 0.01, -0.004
    twist = ratio * (x_l - x_r) / arm
    k_arb = bar_rate_at_wheels(k_bar, arm, ratio)
    assert k_arb * (x_l - x_r) ** 2 / 4 == pytest.approx(k_bar * twist**2 / 2, rel=1e-12)
    with pytest.raises(SymvehError, match="arm 0.0 is not positive"):
        bar_rate_at_wheels(k_bar, 0.0)


# -- roll stiffness ----------------------------------------------------------------------------

def test_roll_stiffness_definition_on_floats_arrays_and_symbols():
    k, track, bar = 35000.0, 1.5, 12000.0
    assert axle_roll_stiffness(k, track) == pytest.approx(k * track**2 / 2)
    assert axle_roll_stiffness(k, track, bar) == pytest.approx(k * track**2 / 2 + bar * track**2 / 2)
    tyres = 200000.0 * track**2 / 2
    series = 1 / (1 / (k * track**2 / 2) + 1 / tyres)
    assert axle_roll_stiffness(k, track, tyre_rate=200000.0) == pytest.approx(series)
    rates = np.array([1e4, 2e4])
    assert np.allclose(axle_roll_stiffness(rates, track), rates * track**2 / 2)
    ksym, tsym = sp.symbols("k t", positive=True)
    assert sp.expand(axle_roll_stiffness(ksym, tsym) - ksym * tsym**2 / 2) == 0
    front, rear = 3.0, 1.0
    assert front_roll_share(front, rear) == pytest.approx(0.75)
    assert roll_stiffness_share(1.0, 1.0, 1.0, 1.0, bar_front=2.0) == pytest.approx(0.75)
    with pytest.raises(SymvehError, match="track -1.5 is not positive"):
        axle_roll_stiffness(k, -1.5)
    with pytest.raises(SymvehError, match="anti-roll bar rate .* is negative"):
        axle_roll_stiffness(k, track, -1.0)


# -- full car with bars ------------------------------------------------------------------------

@pytest.fixture(scope="module")
def full_car():
    return load_model("full_car")


def _git_file(path: str) -> str | None:
    git = shutil.which("git")
    if git is None or not (ROOT / ".git").exists():
        return None
    proc = subprocess.run([git, "show", f"{BEFORE_BARS}:{path}"], cwd=ROOT, capture_output=True, text=True)
    return proc.stdout if proc.returncode == 0 else None


def test_full_car_without_bars_is_the_car_before_them(full_car, tmp_path):
    old_source = _git_file("models/full_car.py")
    if old_source is None:
        pytest.skip("needs the git history of the checkout")
    (tmp_path / "full_car.py").write_text(old_source)
    old = derive(load_model(str(tmp_path / "full_car.py")))
    new = derive(full_car)
    old_syms = {sym.name: sym for sym in old.linear.K.free_symbols | old.linear.M.free_symbols}
    zero = {p.symbol: 0 for p in full_car.params if p.name in ("k_arb_f", "k_arb_r")}

    def same(a, b):
        rename = {sym: old_syms.get(sym.name, sym) for sym in b.free_symbols}
        return (a - b.xreplace(zero).xreplace(rename)).applyfunc(sp.expand) == sp.zeros(*a.shape)

    for name in ("M", "C", "K", "B0", "B1"):
        assert same(getattr(old.linear, name), getattr(new.linear, name)), name
    # The bars do act: with a rear bar the stiffness changes.
    assert not same(old.linear.K, new.linear.K.xreplace({p.symbol: 1 for p in full_car.params if p.name == "k_arb_r"}))


def test_full_car_generated_code_without_bars_matches_the_code_before_them(full_car, tmp_path):
    old_source = _git_file("generated/full_car.py")
    if old_source is None:
        pytest.skip("needs the git history of the checkout")
    path = tmp_path / "old_full_car.py"
    path.write_text(old_source)
    spec = importlib.util.spec_from_file_location("old_full_car", path)
    old = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(old)
    new = load_generated(full_car)
    # Outputs added since (the body points above the corners) are left out: the old ones by name.
    rows = [new.OUTPUTS.index(name) for name in old.OUTPUTS]
    for params in ({}, *_random_sets(2, {"k_sf": (2e4, 5e4), "track": (1.2, 1.8), "c_s": (500, 3000)})):
        A, B, C, D = new.state_space(**params)
        parts = zip((*old.state_space(**params), old.tf_num(**params), old.tf_den(**params)),
                    (A, B, np.asarray(C)[..., rows, :], np.asarray(D)[..., rows, :],
                     np.asarray(new.tf_num(**params))[rows], new.tf_den(**params)))
        for old_part, new_part in parts:
            old_part, new_part = np.asarray(old_part), np.asarray(new_part)
            assert old_part.shape == new_part.shape
            assert np.allclose(old_part, new_part, rtol=1e-12, atol=1e-12 * np.max(np.abs(old_part)))
    # The public route (numeric.tf_coefficients) gives the old denominator too.
    num, den = numeric.tf_coefficients(full_car, "r_fl", "z")
    assert np.allclose(den, old.tf_den(), rtol=1e-12)


ROLL_RANGES = {"k_sf": (2e4, 5e4), "k_sr": (2e4, 5e4), "k_arb_f": (0, 6e4), "k_arb_r": (0, 3e4), "track": (1.2, 1.9),
               "I_roll": (300, 700), "a": (1.0, 1.6), "b": (1.2, 1.8)}


@pytest.mark.parametrize("extra", [{}, {"k_arb_f": 25000.0, "k_arb_r": 9000.0}, *_random_sets(3, ROLL_RANGES)])
def test_full_car_roll_stiffness_and_frequency(full_car, extra):
    p = {**full_car.defaults, **extra}
    track = p["track"]
    # Each spring pair gives k t^2/2, each bar k_arb t^2/2 (rates at the wheels in roll).
    K_phi = p["k_sf"] * track**2 / 2 + p["k_sr"] * track**2 / 2 + (p["k_arb_f"] + p["k_arb_r"]) * track**2 / 2
    K = numeric.load_generated(full_car).stiffness_matrix(**p)
    assert K[2, 2] == pytest.approx(K_phi, rel=1e-12)
    # The bars add nothing to heave and pitch: the body's heave/pitch block is the springs' alone.
    kf, kr = 2 * p["k_sf"], 2 * p["k_sr"]
    want = [[kf + kr, kf * p["a"] - kr * p["b"]], [kf * p["a"] - kr * p["b"], kf * p["a"] ** 2 + kr * p["b"] ** 2]]
    assert np.allclose(K[:2, :2], want, rtol=1e-12)
    # Roll frequency sqrt(K_phi / I_x) with tyres much stiffer than the suspension.
    modes = numeric.modes(full_car, {**extra, "k_t": p["k_t"] * 1e5})
    roll = int(np.argmax(np.abs(modes.mode_shapes[:, 2])))
    assert modes.undamped_wn_rad_s[roll] == pytest.approx(np.sqrt(K_phi / p["I_roll"]), rel=1e-4)
    # The shared definition gives the same number.
    assert (axle_roll_stiffness(p["k_sf"], track, p["k_arb_f"]) + axle_roll_stiffness(p["k_sr"], track, p["k_arb_r"])
            == pytest.approx(K_phi, rel=1e-12))


def test_full_car_refuses_a_negative_bar(full_car):
    with pytest.raises(SymvehError, match="k_arb_f"):
        numeric.modes(full_car, {"k_arb_f": -1.0})


# -- heave and pitch ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def heave_pitch():
    return load_model("heave_pitch")


HP_RANGES = {"m": (800, 2500), "I_y": (800, 3500), "a": (0.9, 1.6), "b": (0.9, 1.8), "k_f": (1.5e4, 4e4),
             "k_r": (1.5e4, 4e4), "k_ic_sum": (0, 2e4), "k_ic_diff": (0, 2e4)}


@pytest.mark.parametrize("extra", [{}, {"k_ic_sum": 8000.0}, {"k_ic_diff": 12000.0}, *_random_sets(4, HP_RANGES)])
def test_heave_pitch_stiffness_and_frequencies(heave_pitch, extra):
    p = {**heave_pitch.defaults, **extra}
    K = numeric.load_generated(heave_pitch).stiffness_matrix(**p)
    assert np.allclose(K, _body_closed_form(p), rtol=1e-12)
    got = numeric.modes(heave_pitch, extra).undamped_wn_rad_s
    assert np.allclose(got, _quadratic_roots(p, "I_y"), rtol=1e-10)


def test_interconnection_sets_heave_and_pitch_apart_with_a_central_cg(heave_pitch):
    p = heave_pitch.defaults
    assert p["a"] == p["b"] and p["k_f"] == p["k_r"]
    l_ = p["a"] + p["b"]
    base = numeric.modes(heave_pitch).undamped_wn_rad_s
    # Without the interconnection: pure heave sqrt((k_f + k_r)/m) and pure pitch sqrt((k_f a^2 + k_r b^2)/I_y).
    heave0 = np.sqrt((p["k_f"] + p["k_r"]) / p["m"])
    pitch0 = np.sqrt((p["k_f"] * p["a"] ** 2 + p["k_r"] * p["b"] ** 2) / p["I_y"])
    assert np.allclose(base, np.sort([heave0, pitch0]), rtol=1e-12)
    # The sum rate acts in heave alone (2 k_sum), the difference rate in pitch alone (k_diff l^2 / 2).
    with_sum = numeric.modes(heave_pitch, {"k_ic_sum": 5000.0}).undamped_wn_rad_s
    assert np.allclose(with_sum, np.sort([np.sqrt((p["k_f"] + p["k_r"] + 10000.0) / p["m"]), pitch0]), rtol=1e-12)
    with_diff = numeric.modes(heave_pitch, {"k_ic_diff": 5000.0}).undamped_wn_rad_s
    pitch1 = np.sqrt((p["k_f"] * p["a"] ** 2 + p["k_r"] * p["b"] ** 2 + 5000.0 * l_**2 / 2) / p["I_y"])
    assert np.allclose(with_diff, np.sort([heave0, pitch1]), rtol=1e-12)


@pytest.mark.parametrize("extra", [{}, {"a": 1.5, "b": 1.0, "k_f": 20000.0, "k_r": 30000.0},
                                   {"a": 1.1, "b": 1.6, "k_f": 32000.0, "k_r": 22000.0}])
def test_uncoupled_when_k_f_a_equals_k_r_b(heave_pitch, extra):
    p = {**heave_pitch.defaults, **extra}
    assert p["k_f"] * p["a"] == pytest.approx(p["k_r"] * p["b"])
    shapes = numeric.modes(heave_pitch, extra).mode_shapes
    assert np.allclose(np.sort(np.abs(shapes), axis=1), [[0, 1], [0, 1]], atol=1e-12)


@pytest.mark.parametrize("extra", [{"k_r": 36000.0}, {"a": 1.0, "b": 1.5},
                                   *_random_sets(3, {k: HP_RANGES[k] for k in ("a", "b", "k_f", "k_r", "I_y")})])
def test_pitchy_heave_and_heavy_pitch_otherwise(heave_pitch, extra):
    p = {**heave_pitch.defaults, **extra}
    K = _body_closed_form(p)
    assert abs(K[0, 1]) > 1.0
    w = _quadratic_roots(p, "I_y")
    # Node of each mode from the first row of (K - w^2 M) v = 0: x = -Z/Theta = K_zt / (K_zz - w^2 m).
    nodes_want = K[0, 1] / (K[0, 0] - w**2 * p["m"])
    shapes = numeric.modes(heave_pitch, extra).mode_shapes
    nodes = -shapes[:, 0] / shapes[:, 1]
    assert np.allclose(nodes, nodes_want, rtol=1e-8)
    r_y = np.sqrt(p["I_y"] / p["m"])
    assert nodes[0] * nodes[1] == pytest.approx(-r_y**2, rel=1e-8)
    assert sorted(abs(nodes) > r_y) == [False, True]  # one pitchy heave, one heavy pitch
    modes = body_modes(p["m"], p["I_y"], p["a"], p["b"], p["k_f"], p["k_r"])
    assert abs(modes.heave_node) > r_y > abs(modes.pitch_node)


# -- half car with the interconnection ---------------------------------------------------------

@pytest.fixture(scope="module")
def half_ic():
    return load_model("half_car_interconnected")


HC_RANGES = {"k_f": (1.5e4, 3.5e4), "k_r": (1.5e4, 3.5e4), "k_ic_sum": (0, 2e4), "k_ic_diff": (0, 2e4),
             "a": (1.0, 1.6), "b": (1.0, 1.6), "J_y": (1500, 3500)}


@pytest.mark.parametrize("extra", [{}, {"k_ic_sum": 0.0, "k_f": 30000.0, "k_r": 30000.0}, *_random_sets(3, HC_RANGES)])
def test_half_car_interconnected_body_modes_with_rigid_tyres(half_ic, extra):
    p = {**half_ic.defaults, **extra}
    K = numeric.load_generated(half_ic).stiffness_matrix(**p)
    assert np.allclose(K[:2, :2], _body_closed_form(p), rtol=1e-12)
    stiff = {**extra, "k_tf": p["k_tf"] * 1e5, "k_tr": p["k_tr"] * 1e5}
    got = numeric.modes(half_ic, stiff).undamped_wn_rad_s[:2]
    assert np.allclose(got, _quadratic_roots(p, "J_y"), rtol=1e-4)


def test_half_car_interconnected_defaults_keep_the_heave_stiffness_and_soften_pitch(half_ic):
    p = half_ic.defaults
    independent = {**p, "k_f": 30000.0, "k_r": 30000.0, "k_ic_sum": 0.0}
    K_ic, K_ind = _body_closed_form(p), _body_closed_form(independent)
    assert K_ic[0, 0] == K_ind[0, 0] and K_ic[1, 1] < K_ind[1, 1]


def test_zero_interconnection_is_half_car_4dof(half_ic):
    other = load_model("half_car_4dof")
    p = {**half_ic.defaults, "k_f": 30000.0, "k_r": 30000.0, "k_ic_sum": 0.0}
    shared = {k: v for k, v in p.items() if k in other.defaults}
    for u in ("y_f", "y_r"):
        for y in ("z", "theta", "front_tyre_deflection"):
            # The damped interconnection's terms are structurally there: strip the leading zeros they leave.
            mine = [np.trim_zeros(np.asarray(c), "f") for c in numeric.tf_coefficients(half_ic, u, y, p)]
            theirs = [np.trim_zeros(np.asarray(c), "f") for c in numeric.tf_coefficients(other, u, y, shared)]
            assert all(x.shape == y_.shape and np.allclose(x, y_, rtol=1e-12) for x, y_ in zip(mine, theirs))


# -- design API --------------------------------------------------------------------------------

@pytest.mark.parametrize("share, total", [(0.75, None), (0.3, None), (0.6, 3e5), (0.5, None)])
def test_bar_rates_give_the_front_share(share, total):
    k_f, k_r, t_f, t_r = 35000.0, 38000.0, 1.55, 1.5
    design = bar_rates_for_front_share(share, k_f, k_r, t_f, t_r, total=total)
    K_f = (k_f + design.k_arb_f) * t_f**2 / 2
    K_r = (k_r + design.k_arb_r) * t_r**2 / 2
    assert K_f / (K_f + K_r) == pytest.approx(share, rel=1e-12)
    assert min(design.k_arb_f, design.k_arb_r) >= 0
    if total is None:
        assert min(design.k_arb_f, design.k_arb_r) == 0  # the smallest bars: one axle only
    else:
        assert K_f + K_r == pytest.approx(total, rel=1e-12)


def test_bar_design_refuses_what_a_bar_cannot_do():
    with pytest.raises(SymvehError, match="between 0 and 1"):
        bar_rates_for_front_share(1.2, 3e4, 3e4, 1.5, 1.5)
    with pytest.raises(SymvehError, match="softer than the springs"):
        bar_rates_for_front_share(0.5, 3e4, 3e4, 1.5, 1.5, total=1000.0)


def test_bar_design_on_the_full_car_gives_its_roll_frequency(full_car):
    p = full_car.defaults
    design = bar_rates_for_front_share(0.75, p["k_sf"], p["k_sr"], p["track"], p["track"])
    params = {"k_arb_f": design.k_arb_f, "k_arb_r": design.k_arb_r, "k_t": p["k_t"] * 1e5}
    modes = numeric.modes(full_car, params)
    roll = int(np.argmax(np.abs(modes.mode_shapes[:, 2])))
    K_phi = (p["k_sf"] + design.k_arb_f + p["k_sr"]) * p["track"] ** 2 / 2
    assert modes.undamped_wn_rad_s[roll] == pytest.approx(np.sqrt(K_phi / p["I_roll"]), rel=1e-4)


@pytest.mark.parametrize("body, ratio", [
    ({"a": 1.25, "b": 1.25}, 0.8), ({"a": 1.25, "b": 1.25}, 1.0), ({"a": 1.25, "b": 1.25}, 1.4),
    ({"a": 1.5, "b": 1.0}, 0.7), ({"a": 1.5, "b": 1.0}, 1.5), ({"a": 1.2, "b": 1.4, "k_r": 26000.0}, 1.6),
])
def test_interconnection_design_reaches_its_ratio_on_the_model(heave_pitch, body, ratio):
    p = {**heave_pitch.defaults, **body}
    design = interconnection_for_frequency_ratio(ratio, p["m"], p["I_y"], p["a"], p["b"], p["k_f"], p["k_r"])
    assert min(design.params().values()) >= 0
    after = numeric.modes(heave_pitch, {**body, **design.params()})
    shapes, wn = after.mode_shapes, after.undamped_wn_rad_s
    # Heave-like: the mode whose node lies beyond the radius of gyration (or pure heave).
    r_y = np.sqrt(p["I_y"] / p["m"])
    heave_like = [abs(s[0]) > r_y * abs(s[1]) for s in shapes]
    assert sorted(heave_like) == [False, True]
    heave, pitch = wn[heave_like.index(True)], wn[heave_like.index(False)]
    assert heave == pytest.approx(_heave_like(p, "I_y"), rel=1e-8)
    assert heave == pytest.approx(design.modes.heave_rad_s, rel=1e-10)
    assert pitch / heave == pytest.approx(ratio, rel=1e-8)


def test_interconnection_design_keeps_the_independent_heave_frequency():
    m, J, a, b, k = 2000.0, 2500.0, 1.5, 1.0, 30000.0
    # The independent car's heave-like frequency from the quadratic, and its node beyond r_y.
    p = {"m": m, "J_y": J, "a": a, "b": b, "k_f": k, "k_r": k}
    heave = _heave_like(p, "J_y")
    for ratio in (0.7, 1.5):
        design = interconnection_for_frequency_ratio(ratio, m, J, a, b, k, k)
        got = _quadratic_roots({**p, **design.params()}, "J_y")
        assert np.any(np.isclose(got, heave, rtol=1e-9)) and np.any(np.isclose(got, ratio * heave, rtol=1e-8))


def test_interconnection_design_says_when_coupling_keeps_the_frequencies_apart():
    with pytest.raises(SymvehError, match="coupling keeps the two frequencies apart"):
        interconnection_for_frequency_ratio(1.0, 2000.0, 2500.0, 1.5, 1.0, 30000.0, 30000.0)


def test_ride_comparison_uses_the_wheelbase_delay_and_each_design(half_ic):
    road = parse_road("iso:C,speed=20")
    independent = {"k_f": 30000.0, "k_r": 30000.0, "k_ic_sum": 0.0}
    table = ride_comparison(half_ic, {"independent": independent, "interconnected": {}}, road,
                            ["rms:body_acceleration", "rms:pitch_acceleration", "rms:front_travel"], points=1500)
    other = load_model("half_car_4dof")
    metrics = [parse_metric(other, "rms:body_acceleration"), parse_metric(other, "rms:front_travel")]
    same = frequency_domain(other, road, metrics, points=1500)
    assert table.values["independent"]["rms:body_acceleration"] == pytest.approx(float(same["rms:body_acceleration"]))
    assert table.values["independent"]["rms:front_travel"] == pytest.approx(float(same["rms:front_travel"]))
    # The Hydrolastic-like defaults soften pitch: less pitch acceleration on the same road.
    assert table.values["interconnected"]["rms:pitch_acceleration"] < table.values["independent"]["rms:pitch_acceleration"]
    text = table.describe()
    assert "interconnected vs independent" in text and "rms:pitch_acceleration" in text
    # Without the delay (both axles in phase) the pitch excitation differs: the delay is applied.
    front_only = frequency_domain(half_ic, road, [parse_metric(half_ic, "rms:pitch_acceleration")], independent,
                                  input="y_f", points=1500)
    assert float(front_only["rms:pitch_acceleration"]) != pytest.approx(
        table.values["independent"]["rms:pitch_acceleration"], rel=1e-3)


def test_ride_comparison_refuses_a_deterministic_road(half_ic):
    with pytest.raises(SymvehError, match="random road"):
        ride_comparison(half_ic, {"a": {}}, parse_road("step:0.1"))


def test_closed_forms_here_agree_with_scipy():
    p = {"m": 1500.0, "J_y": 2100.0, "a": 1.2, "b": 1.5, "k_f": 25000.0, "k_r": 31000.0, "k_ic_sum": 4000.0}
    w = np.sqrt(scipy.linalg.eigvalsh(_body_closed_form(p), np.diag([p["m"], p["J_y"]])))
    assert np.allclose(w, _quadratic_roots(p, "J_y"), rtol=1e-12)


def test_compare_command_prints_the_designs_side_by_side(cli):
    status, out, _ = cli("compare", "half_car_interconnected", "--design", "independent:k_f=30 kN/m,k_r=30000,k_ic_sum=0",
                         "--design", "interconnected:", "--metric", "rms:pitch_acceleration", "--json")
    assert status == 0
    data = json.loads(out)
    assert set(data) == {"model", "road", "metrics", "units", "designs"}
    assert data["designs"]["independent"]["parameters"] == {"k_f": 30000.0, "k_r": 30000.0, "k_ic_sum": 0.0}
    assert data["designs"]["interconnected"]["parameters"] == {}
    mine = ride_comparison(load_model("half_car_interconnected"),
                           {"a": {"k_f": 30000.0, "k_r": 30000.0, "k_ic_sum": 0.0}}, parse_road("iso:C,speed=20,seed=1"),
                           ["rms:pitch_acceleration"])
    got = data["designs"]["independent"]["metrics"]["rms:pitch_acceleration"]
    assert got == pytest.approx(mine.values["a"]["rms:pitch_acceleration"], rel=1e-12)
    assert data["units"] == {"rms:pitch_acceleration": "rad/s**2"}


@pytest.mark.parametrize("args, message", [
    (["--design", "nameless"], "is not NAME:P=V"),
    (["--design", "a:k_q=1"], "unknown parameter 'k_q'"),
    (["--design", "a:", "--design", "a:k_f=1"], "given twice"),
    (["--design", "a:", "--road", "step:0.1"], "random road"),
    (["--design", "a:k_ic_sum=-1"], "k_ic_sum"),
])
def test_compare_command_refuses_bad_input_in_one_line(cli, args, message):
    status, out, err = cli("compare", "half_car_interconnected", *args)
    assert status == 2 and message in err and len(err.strip().splitlines()) == 1


# -- nested forms with coupled wheels ----------------------------------------------------------

def test_nested_form_splits_a_barred_axle_into_its_heave_and_roll_motions(full_car):
    from symveh.nested import nested_form

    nf = nested_form(derive(full_car).linear, full_car)
    p = {q.name: q.symbol for q in full_car.params}
    assert nf.leaves == ("z_fl", "z_fr", "z_rl", "z_rr")
    # The wheels' common motion does not twist the bar; their opposed motion does, by k_arb.
    common, opposed = nf.z["z_fl+z_fr"], nf.z["z_fl-z_fr"]
    assert p["k_arb_f"] not in common.free_symbols and sp.expand(opposed - common - p["k_arb_f"]) == 0
    assert nf.S[0, 2] == 0 and nf.S[1, 2] == 0


def test_nested_form_pairs_only_twins(half_ic):
    from symveh.nested import nested_form

    # The interconnection couples the two wheels, but front and rear differ: one of them stays in the core.
    nf = nested_form(derive(half_ic).linear, half_ic)
    assert nf.leaves == ("z_ur",) and nf.core == ("z", "theta", "z_uf")
