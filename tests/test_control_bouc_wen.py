"""The modified Bouc-Wen MR damper (Spencer et al. 1997) and the semi-active quarter car.

The reference is an independent integration of the paper's equations, written
here in the paper's own units (cm, N) with its Table 1 values, not in the
element's SI form.
"""

from __future__ import annotations

import textwrap

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from symveh import SymvehError, derive, load_model
from symveh.analysis.roads import Bump, Sine
from symveh.analysis.simulate import simulate_nonlinear
from symveh.elements.bouc_wen import modified_bouc_wen
from symveh.model import ModelSpec
from tests.conftest import ROOT

RIG = '''
    """A mass on a spring and an MR damper to the ground, a force on the mass, V volts while it moves."""

    import sympy as sp

    from symveh import ModelSpec, t
    from symveh.elements.bouc_wen import modified_bouc_wen

    spec = ModelSpec("mr_rig", "Mass on a spring and an MR damper", __doc__)
    m = spec.param("m", 10.0, "kg", "mass")
    k = spec.param("k", 10000.0, "N/m", "spring to the ground")
    V = spec.param("V", 1.0, "V", "command voltage while the mass moves", constraint="nonnegative")
    x = spec.coordinate("x", "m", "position of the mass, up (the damper's extension)")
    F = spec.input("F", "N", "force on the mass, up")
    # V while the piston moves, so the rig rests at 0 V (its linear model is the passive damper's).
    mr = modified_bouc_wen(spec, "mr", x, V * sp.Piecewise((1, x.diff(t) ** 2 > 0), (0, True)))
    spec.output("x", x, "m", "damper extension")
    spec.output("force", mr.force, "N", "damper force, resisting extension")
    spec.newton(x, m * x.diff(t, 2), F - k * x - mr.force, body="mass")
    spec.mass(m, x.diff(t))
    spec.spring(k, x)
    spec.generalized_force(x, F - mr.force)
    MODEL = spec.build()
'''

#: Spencer et al. (1997), Table 1, in the paper's units (N, cm, s, V).
PAPER = dict(c0a=21.0, c0b=3.50, k0=46.9, c1a=283.0, c1b=2.95, k1=5.00, alpha_a=140.0, alpha_b=695.0, gamma=363.0,
             beta=363.0, A=301.0, n=2, eta=190.0)


def _paper_rig(force, t_end, m=10.0, k=10000.0, V=1.0):
    """Integrate the rig from the paper's equations (9)-(15) in cm; returns t, x [m] and the damper force [N]."""
    P = PAPER

    def rates(time, s):
        x, v, y, z, u = s                                     # cm, cm/s, cm, cm, V
        alpha, c0, c1 = P["alpha_a"] + P["alpha_b"] * u, P["c0a"] + P["c0b"] * u, P["c1a"] + P["c1b"] * u
        yd = (alpha * z + c0 * v + P["k0"] * (x - y)) / (c0 + c1)
        zd = (-P["gamma"] * abs(v - yd) * z * abs(z) ** (P["n"] - 1) - P["beta"] * (v - yd) * abs(z) ** P["n"]
              + P["A"] * (v - yd))
        f = c1 * yd + P["k1"] * x                             # N (no preload: x measured from rest)
        acc = (float(force.value(time)) - k * x / 100 - f) / m * 100
        return [v, acc, yd, zd, -P["eta"] * (u - V)]         # V whenever the piston moves: at every t > 0

    t = np.arange(0, t_end + 5e-4, 1e-3)
    sol = solve_ivp(rates, (0, t_end), np.zeros(5), method="LSODA", t_eval=t, rtol=1e-8, atol=1e-11)
    x, v, y, z, u = sol.y
    alpha, c0, c1 = P["alpha_a"] + P["alpha_b"] * u, P["c0a"] + P["c0b"] * u, P["c1a"] + P["c1b"] * u
    f = c1 * (alpha * z + c0 * v + P["k0"] * (x - y)) / (c0 + c1) + P["k1"] * x
    return t, x / 100, f


@pytest.fixture(scope="module")
def rig(tmp_path_factory):
    path = tmp_path_factory.mktemp("rig") / "mr_rig.py"
    path.write_text(textwrap.dedent(RIG))
    return load_model(str(path))


@pytest.fixture(scope="module")
def semiactive():
    return load_model("quarter_car_semiactive", ROOT)


@pytest.fixture(scope="module")
def bump_run(semiactive):
    return simulate_nonlinear(semiactive, Bump(height=0.05, length=0.5, speed=10.0), 0.6, 1e-3)


def test_force_displacement_loop_matches_an_independent_integration(rig):
    drive = Sine(amplitude=800.0, wavelength=1.0, speed=2.0)            # 2 Hz, 800 N on the mass
    run = simulate_nonlinear(rig, drive, 1.5, 1e-3, input="F", rtol=1e-7, atol=1e-10)
    t, x, f = _paper_rig(drive, 1.5)
    assert derive(rig).agreement.agree
    scale = np.max(np.abs(f))
    assert scale > 300                                                 # the damper is loaded well into its yield
    assert np.max(np.abs(run.output("force") - f)) < 1e-4 * scale
    assert np.max(np.abs(run.output("x") - x)) < 1e-4 * np.max(np.abs(x))
    # The loop of the last cycle encloses the energy dissipated per cycle: positive, the same in both.
    last = t >= 1.0
    work = np.trapezoid(run.output("force")[last], run.output("x")[last])
    assert work > 0 and work == pytest.approx(np.trapezoid(f[last], x[last]), rel=1e-3)


def test_linearized_damper_is_the_papers_small_motion_form(rig):
    lin = derive(rig).linear
    # (c0 + c1) y' = c0 x' + k0 (x - y), z' = A (x' - y') and u' = -eta u at rest (z = 0, u = 0).
    p = {q.name: q.symbol for q in rig.params}
    assert list(lin.E.diagonal()) == [p["mr_c0a"] + p["mr_c1a"], 1, 1]
    assert lin.Gv[0, 0] == p["mr_c0a"] and lin.Gq[0, 0] == p["mr_k0"] and lin.Gw[0, 0] == -p["mr_k0"]
    assert lin.Gw[2, 2] == -p["mr_eta"]
    assert sp.simplify(lin.Gv[1, 0] - p["mr_A"] * p["mr_c1a"] / (p["mr_c0a"] + p["mr_c1a"])) == 0


def test_bad_element_input_is_one_sentence():
    spec = ModelSpec("bad", "bad")
    x = spec.coordinate("x", "m", "x")
    with pytest.raises(SymvehError, match="integer >= 1"):
        modified_bouc_wen(spec, "mr", x, 0, n=0)
    with pytest.raises(SymvehError, match="no parameter 'c9'"):
        modified_bouc_wen(spec, "mr", x, 0, parameters={"c9": 1.0})


def test_semiactive_quarter_car_agrees_and_follows_its_on_off_skyhook_law(semiactive, bump_run):
    assert derive(semiactive).agreement.agree
    zs_rate, stroke_rate = bump_run.states[:, 2], bump_run.states[:, 2] - bump_run.states[:, 3]
    command = bump_run.output("command")
    on = zs_rate * stroke_rate > 0
    assert np.array_equal(command == 2.25, on) and np.all(command[~on] == 0) and on.any() and (~on).any()


def test_mr_damper_absorbs_energy_and_gives_back_only_what_its_springs_store(semiactive, bump_run):
    power = bump_run.output("damper_power")
    t = bump_run.t
    absorbed = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(t))])
    assert absorbed[-1] > 0
    # The device stores energy only in k0, k1 and the Bouc-Wen element: what it gives back at any moment
    # is a small fraction of what it has absorbed so far (the hysteresis loop's roll-off).
    assert np.min(power) > -1e-3 * np.max(power)
    assert np.all(absorbed >= -1e-9)
