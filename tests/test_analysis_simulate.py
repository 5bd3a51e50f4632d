"""ZOH batch simulation and solve_ivp: exactness, batching, and short bumps never stepped over."""

from __future__ import annotations

import control
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from symveh import SymvehError, load_model, numeric
from symveh.analysis.roads import Bump, RandomRoad, Sine, Step, apply_excitation
from symveh.analysis.simulate import default_max_step, simulate_linear, simulate_nonlinear, zoh_discretize
from symveh.numeric.loader import load_generated
from tests.conftest import ROOT

BUMP = Bump(height=0.05, length=0.5, speed=10.0, start=0.3)  # 50 ms


@pytest.fixture(scope="module")
def quarter_car():
    return load_model("quarter_car", ROOT)


@pytest.mark.parametrize("params", [{}, {"c_t": 564.0}])
def test_zoh_matches_python_control_discrete_zoh(quarter_car, params):
    """Same hold, same answer: control.sample_system(..., 'zoh') then forced_response."""
    r = simulate_linear(quarter_car, BUMP, t_end=2.0, dt=1e-3, params=params, hold="zoh")
    sysd = control.sample_system(numeric.state_space(quarter_car, params), 1e-3, "zoh")
    ref = control.forced_response(sysd, T=r.t, U=r.inputs[:, 0]).outputs.T
    assert np.max(np.abs(r.outputs - ref)) <= 1e-9 * np.max(np.abs(ref))


def test_zoh_against_first_order_hold_differs_about_one_percent_on_a_bump(quarter_car):
    """DESIGN.md: forced_response's first-order hold and ZOH differ by about 1 % of the peak on a bump."""
    r = simulate_linear(quarter_car, BUMP, t_end=1.0, dt=1e-3, outputs=["z_u"], hold="zoh")
    foh = control.forced_response(numeric.state_space(quarter_car), T=r.t, U=r.inputs[:, 0]).outputs[1]
    diff = np.max(np.abs(r.output("z_u") - foh)) / np.max(np.abs(foh))
    assert 1e-3 < diff < 5e-2


@pytest.mark.parametrize("params", [{}, {"c_t": 564.0}])
def test_foh_default_matches_python_control_forced_response(quarter_car, params):
    """forced_response on the continuous system interpolates the input linearly: the same hold, the same answer."""
    r = simulate_linear(quarter_car, BUMP, t_end=1.0, dt=1e-3, params=params)
    assert r.hold == "foh"
    ref = control.forced_response(numeric.state_space(quarter_car, params), T=r.t, U=r.inputs[:, 0]).outputs.T
    assert np.max(np.abs(r.outputs - ref)) <= 1e-9 * np.max(np.abs(ref))


def test_foh_keeps_a_step_exact(quarter_car):
    """A step is piecewise constant: the default hold gives the ZOH answer, which is exact for it."""
    step = Step(height=0.1, start=0.2)
    foh, zoh = (simulate_linear(quarter_car, step, t_end=1.0, hold=h) for h in ("foh", "zoh"))
    assert np.max(np.abs(foh.outputs - zoh.outputs)) <= 1e-9 * np.max(np.abs(zoh.outputs))
    with pytest.raises(SymvehError, match="hold"):
        simulate_linear(quarter_car, step, t_end=1.0, hold="cubic")


def test_linear_and_nonlinear_routes_agree_on_a_small_bump(quarter_car):
    """A 50 ms bump at the default 1 ms: the linear FOH run and solve_ivp agree within 0.3 % of each peak."""
    small = Bump(height=0.005, length=0.5, speed=10.0, start=0.3)
    lin = simulate_linear(quarter_car, small, t_end=1.0)
    nl = simulate_nonlinear(quarter_car, small, t_end=1.0, rtol=1e-9, atol=1e-12)
    err = np.max(np.abs(lin.outputs - nl.outputs), axis=0) / np.max(np.abs(nl.outputs), axis=0)
    assert np.all(err < 3e-3)


def test_batch_equals_one_design_at_a_time(quarter_car):
    ks = np.linspace(60e3, 100e3, 7)
    batch = simulate_linear(quarter_car, BUMP, t_end=1.0, params={"k_s": ks, "m_s": 250.0})
    assert batch.outputs.shape == (7, 1001, 5)
    for i in (0, 3, 6):
        one = simulate_linear(quarter_car, BUMP, t_end=1.0, params={"k_s": ks[i], "m_s": 250.0})
        assert np.allclose(batch.outputs[i], one.outputs, rtol=1e-10, atol=1e-14)


def test_zoh_block_length_does_not_change_the_result(quarter_car):
    from symveh.analysis.simulate import zoh_recurrence

    A, B, C, D = numeric.state_space_matrices(quarter_car)
    Ad, Bd = zoh_discretize(A, B, 1e-3)
    u = BUMP.value(np.arange(777) * 1e-3)[:, None]
    ys = [zoh_recurrence(Ad, Bd, C, D, u, block=L) for L in (1, 5, 64, 1000)]
    for y in ys[1:]:
        assert np.allclose(y, ys[0], rtol=1e-10, atol=1e-15)


def test_batched_expm_matches_one_at_a_time(quarter_car):
    A, B, _, _ = load_generated(quarter_car).state_space(k_s=np.array([6e4, 9e4]))
    Ad, Bd = zoh_discretize(A, B, 1e-3)
    for i in range(2):
        Ad1, Bd1 = zoh_discretize(A[i], B[i], 1e-3)
        assert np.allclose(Ad[i], Ad1) and np.allclose(Bd[i], Bd1)


def test_quarter_bus_R3_road_step():
    """REFERENCE R3: for a 0.1 m road step, X1 - X2 peaks near +82 mm at about 0.59 s."""
    r = simulate_linear(load_model("quarter_bus", ROOT), Step(height=0.1), t_end=5.0, dt=1e-3, outputs=["Y1"])
    y = r.output("Y1")
    i = int(np.argmax(y))
    assert y[i] == pytest.approx(0.082, abs=1e-3)
    assert r.t[i] == pytest.approx(0.59, abs=0.01)


def test_quarter_car_settles_at_the_road_height(quarter_car):
    r = simulate_linear(quarter_car, Step(height=0.1), t_end=3.0)
    assert r.output("z_s")[-1] == pytest.approx(0.1, rel=1e-4)
    assert r.output("travel")[-1] == pytest.approx(0.0, abs=1e-6)


def test_half_car_rear_response_follows_the_wheelbase_delay():
    model = load_model("half_car", ROOT)
    bump = Bump(height=0.05, length=0.5, speed=10.0, start=0.1)
    both = simulate_linear(model, bump, t_end=1.0)
    front = simulate_linear(model, bump, t_end=1.0, input="y_f")
    # before the rear wheel reaches the bump (0.1 + 0.25 s) the two agree; after, they differ
    early, late = both.t < 0.349, both.t > 0.4
    assert np.allclose(both.output("z")[early], front.output("z")[early])
    assert not np.allclose(both.output("z")[late], front.output("z")[late])


@pytest.mark.parametrize("method", ["Radau", "RK45", "LSODA"])
@pytest.mark.parametrize("start", [2.0, 5.37, 9.9])
def test_a_50ms_bump_in_a_10s_run_is_always_seen(quarter_car, method, start):
    bump = Bump(height=0.05, length=0.5, speed=10.0, start=start)
    nl = simulate_nonlinear(quarter_car, bump, t_end=10.0, method=method)
    lin = simulate_linear(quarter_car, bump, t_end=10.0, dt=1e-4)
    peak = np.max(np.abs(lin.output("z_s")))
    assert peak > 0.01
    assert np.max(np.abs(nl.output("z_s"))) == pytest.approx(peak, rel=2e-3)


def test_default_solve_ivp_steps_over_the_bump(quarter_car):
    """The trap the step bound exists for: plain solve_ivp reports no response at all."""
    bump = Bump(height=0.05, length=0.5, speed=10.0, start=2.0)
    mod = load_generated(quarter_car)
    sig = apply_excitation(quarter_car, bump, quarter_car.defaults)
    sol = solve_ivp(lambda t, x: mod.rhs(x, sig.value(t), sig.rate(t)), (0, 10), np.zeros(4),
                    t_eval=np.linspace(0, 10, 10001))
    assert np.max(np.abs(sol.y[0])) < 1e-3 * 0.03


def test_max_step_is_tied_to_the_input_time_scale(quarter_car):
    sig = apply_excitation(quarter_car, Bump(height=0.05, length=0.5, speed=10.0), quarter_car.defaults)
    assert default_max_step(sig, 10.0) == pytest.approx(0.05 / 20)
    sig = apply_excitation(quarter_car, Sine(amplitude=0.01, wavelength=2.0, speed=20.0), quarter_car.defaults)
    assert default_max_step(sig, 10.0) == pytest.approx(0.1 / 20)


def test_nonlinear_step_through_a_tyre_damper_matches_zoh(quarter_car):
    """A step in z_r with c_t > 0 is an impulse in force: the integrator applies the velocity jump."""
    p = {"c_t": 564.0}
    step = Step(height=0.1, start=0.5)
    lin = simulate_linear(quarter_car, step, t_end=1.5, dt=1e-4, params=p)
    nl = simulate_nonlinear(quarter_car, step, t_end=1.5, dt=1e-4, params=p)
    scale = np.max(np.abs(lin.outputs), axis=0)
    assert np.all(np.max(np.abs(lin.outputs - nl.outputs), axis=0) <= 1e-4 * scale)


def test_nonlinear_random_road_matches_zoh_on_a_fine_grid(quarter_car):
    road = RandomRoad(road_class="C", speed=20.0, seed=4, profile_length=200.0)
    lin = simulate_linear(quarter_car, road, t_end=1.0, dt=2e-4, outputs=["z_s"])
    nl = simulate_nonlinear(quarter_car, road, t_end=1.0, dt=2e-4, outputs=["z_s"], method="LSODA")
    assert np.max(np.abs(lin.output("z_s") - nl.output("z_s"))) < 5e-3 * np.max(np.abs(lin.output("z_s")))


def test_bad_batch_values_are_refused(quarter_car):
    with pytest.raises(SymvehError, match="constraint"):
        simulate_linear(quarter_car, BUMP, t_end=1.0, params={"m_s": np.array([200.0, -1.0])})
    with pytest.raises(SymvehError, match="end time"):
        simulate_linear(quarter_car, BUMP, t_end=-1.0)
