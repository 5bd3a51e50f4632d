"""Results handed to python-control, pandas, Jupyter and matplotlib; handling and nonlinear systems."""

from __future__ import annotations

import sys

import control
import numpy as np
import pytest

from symveh import SymvehError, load_model, numeric
from symveh.analysis.frequency import frequency_response, frequency_response_data
from symveh.analysis.nonlinear_system import nonlinear_system, rate_inputs, rest_state
from symveh.analysis.results import time_traces
from symveh.analysis.roads import Bump, Sine, Step
from symveh.analysis.simulate import simulate_linear, simulate_nonlinear
from symveh.handling.systems import handling_state_space
from symveh.handling.transient import step_steer
from symveh.numeric.loader import load_generated
from tests.conftest import ROOT

FT, LBF, SLUG, DEG = 0.3048, 4.4482216152605, 14.593902937206, np.pi / 180
G = 9.80665
R5 = {"a": "5 ft", "b": "5 ft", "C_F": "-630 lbf/deg", "C_R": "-630 lbf/deg", "m": "60 slug",
      "I_z": "600 slug*ft**2"}


@pytest.fixture(scope="module")
def quarter_car():
    return load_model("quarter_car", ROOT)


@pytest.fixture(scope="module")
def bicycle():
    return load_model("bicycle", ROOT)


@pytest.fixture(scope="module")
def step_run(quarter_car):
    return simulate_linear(quarter_car, Step(height=0.1), t_end=1.0, dt=5e-3)


@pytest.fixture(scope="module")
def batch_run(quarter_car):
    return simulate_linear(quarter_car, Step(height=0.1), t_end=1.0, dt=5e-3, params={"c_s": [1500.0, 3000.0, 6000.0]})


@pytest.fixture(scope="module")
def steer_runs(bicycle):
    return step_steer(bicycle, [10.0, 20.0], delta=np.radians(1.0), t_end=2.0, dt=1e-2)


# --------------------------------------------------------------------------- time results


def test_linear_result_converts_with_names_and_the_same_numbers(step_run, quarter_car):
    data = step_run.to_control()
    assert isinstance(data, control.TimeResponseData)
    assert data.output_labels == [y.name for y in quarter_car.outputs]
    assert data.input_labels == ["z_r"]
    assert data.ntraces == 0
    assert np.array_equal(data.time, step_run.t)
    assert np.array_equal(data.y, step_run.outputs.T)
    assert np.array_equal(data.u, step_run.inputs.T)
    assert np.array_equal(data.outputs["travel"], step_run.output("travel"))
    assert data.units["body_acceleration"] == "m/s**2" and data.units["z_r"] == "m"
    assert "first-order hold" in data.title


def test_time_response_plot_takes_it_and_shows_units(step_run):
    plot = control.time_response_plot(step_run.to_control(units=True))
    labels = [ax.get_ylabel() for ax in plot.axes.flat]
    assert labels == ["z_s [m]", "z_u [m]", "travel [m]", "tyre_deflection [m]", "body_acceleration [m/s**2]",
                      "z_r [m]"]


def test_batch_is_one_trace_per_design(batch_run):
    data = batch_run.to_control()
    assert data.ntraces == 3 and data.trace_labels == ["design[0]", "design[1]", "design[2]"]
    assert data.y.shape == (5, 3, batch_run.t.size) and data.u.shape == (1, 3, batch_run.t.size)
    for i in range(3):
        assert np.array_equal(data.y[:, i], batch_run.outputs[i].T)
    # More damping, less overshoot: the traces are the designs in order.
    peaks = data.y[0].max(axis=1)
    assert peaks[0] > peaks[1] > peaks[2]
    plot = control.time_response_plot(data, overlay_traces=True)
    drawn = [line.get_label() for line in plot.axes[0, 0].get_lines()]
    assert sum(label.startswith("design[") for label in drawn) == 3


def test_nonlinear_result_carries_its_states(quarter_car):
    run = simulate_nonlinear(quarter_car, Bump(height=0.05, length=0.5, speed=10.0, start=0.05), t_end=0.3)
    data = run.to_control()
    assert data.state_labels == ["z_s", "z_u", "z_s_dot", "z_u_dot"]
    assert data.units["z_u_dot"] == "m/s" and data.units["z_s"] == "m"
    # For this linear model measured from rest the travel output is the state difference.
    assert np.allclose(data.outputs["travel"], data.states["z_s"] - data.states["z_u"], atol=1e-15)


def test_step_steer_converts_and_stacks_over_speeds(steer_runs, bicycle):
    one = steer_runs[0].to_control()
    assert one.input_labels == ["delta"] and one.state_labels == ["beta", "r"]
    assert np.all(one.inputs == np.radians(1.0))
    assert np.array_equal(one.states["r"], steer_runs[0].outputs["r"])
    assert one.units["a_y"] == "m/s**2" and one.units["r"] == "rad/s"
    both = time_traces(steer_runs)
    assert both.ntraces == 2 and both.trace_labels == ["V = 10 m/s", "V = 20 m/s"]
    assert np.array_equal(both.outputs["F_yf"][1], steer_runs[1].outputs["F_yf"])
    with pytest.raises(SymvehError, match="differ"):
        time_traces([steer_runs[0], step_steer(bicycle, [10.0], t_end=1.0, dt=1e-2)[0]])


def test_time_traces_refuses_batches(batch_run, step_run):
    with pytest.raises(SymvehError, match="batched"):
        time_traces([step_run, batch_run])


def test_to_pandas_names_columns_with_units(step_run, batch_run):
    pytest.importorskip("pandas")
    df = step_run.to_pandas()
    assert list(df.columns[:3]) == ["time [s]", "z_r [m]", "z_s [m]"]
    assert np.array_equal(df["z_s [m]"].to_numpy(), step_run.output("z_s"))
    long = batch_run.to_pandas()
    assert long.columns[0] == "trace" and len(long) == 3 * batch_run.t.size
    assert np.array_equal(long[long.trace == "design[2]"]["travel [m]"].to_numpy(), batch_run.output("travel")[2])


def test_to_pandas_without_pandas_says_how_to_install_it(step_run, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas now raises ImportError
    with pytest.raises(SymvehError, match="pip install pandas"):
        step_run.to_pandas()


def test_html_table_lists_min_max_rms_per_output(step_run, batch_run):
    html = step_run._repr_html_()
    z = step_run.output("z_s")
    rms = np.sqrt(np.sum(z**2) / z.size)
    assert f"<td>z_s</td><td>m</td><td>{0.0:.4g}</td><td>{z.max():.4g}</td><td>{rms:.4g}</td>" in html
    assert html.count("<tr>") == 1 + 5
    assert "3 designs" in batch_run._repr_html_()


def test_plot_has_units_on_every_axis(batch_run):
    fig = batch_run.plot(inputs=True)
    labels = [ax.get_ylabel() for ax in fig.axes]
    assert labels[:2] == ["z_s [m]", "z_u [m]"] and labels[-1] == "input [m]"
    assert all("[" in label for label in labels)
    assert fig.axes[-1].get_xlabel() == "time [s]"
    assert len(fig.axes[0].get_lines()) == 3
    with pytest.raises(SymvehError, match="not in this result"):
        batch_run.plot(outputs=["nope"])


# --------------------------------------------------------------------------- frequency results


def test_frequency_response_converts_to_frd_for_bode(quarter_car):
    w = np.logspace(0, 2, 30)
    r = frequency_response(quarter_car, "z_r", "travel", w)
    frd = r.to_control()
    assert frd.input_labels == ["z_r"] and frd.output_labels == ["travel"]
    assert np.array_equal(frd.omega, w)
    assert np.allclose(frd.frdata[0, 0], r.H, rtol=0, atol=0)
    control.bode_plot(frd)
    batch = frequency_response(quarter_car, "z_r", "travel", w, params={"k_s": [6e4, 9e4]}).to_control()
    assert len(batch) == 2 and not np.allclose(batch[0].frdata, batch[1].frdata)


def test_mimo_frd_equals_the_state_space_frequency_response(quarter_car):
    f_hz = np.array([0.5, 1.2, 4.0, 11.0, 30.0])
    params = {"c_t": 300.0, "m_s": "400 lb"}
    frd = frequency_response_data(quarter_car, w=f_hz, params=params, hz=True)
    assert frd.output_labels == [y.name for y in quarter_car.outputs] and frd.input_labels == ["z_r"]
    assert np.allclose(frd.omega, 2 * np.pi * f_hz)
    ref = control.frequency_response(numeric.state_space(quarter_car, params), 2 * np.pi * f_hz)
    assert np.allclose(frd.frdata, ref.frdata, rtol=1e-9, atol=0)
    some = frequency_response_data(quarter_car, outputs=["travel"], w=[1.0])
    assert some.frdata.shape == (1, 1, 1)


# --------------------------------------------------------------------------- handling state space


def test_handling_state_space_matches_the_pipelines_transfer_function(bicycle):
    sys_h = handling_state_space(bicycle, "88 ft/s", R5)
    assert sys_h.state_labels == ["beta", "r"]
    assert sys_h.input_labels == ["delta", "F_y", "M_z"]
    assert sys_h.output_labels[:3] == ["beta", "r", "a_y"]
    tf = numeric.transfer_function(bicycle, "delta", "r", {**R5, "V": "88 ft/s"})
    for w in (0.3, 2.0, 9.0, 40.0):
        assert np.isclose(sys_h["r", "delta"](1j * w), tf(1j * w), rtol=1e-10)


@pytest.mark.parametrize("c_r_lbf_deg", [-630.0, -800.0])
def test_handling_steady_yaw_gain_equals_the_weights_form(bicycle, c_r_lbf_deg):
    """REFERENCE R5: r/delta = (V/l)/(1 + K V^2), K from the axle loads and stiffnesses (8.800 at C_R = C_F)."""
    a = b = 5 * FT
    l, m, V = a + b, 60 * SLUG, 88 * FT
    c_f, c_r = 630 * LBF / DEG, -c_r_lbf_deg * LBF / DEG       # positive stiffnesses, N/rad
    W_f, W_r = m * G * b / l, m * G * a / l
    K = (W_f / c_f - W_r / c_r) / (G * l)                      # understeer gradient [rad/g] / (g l)
    want = (V / l) / (1 + K * V**2)
    sys_h = handling_state_space(bicycle, V, {**R5, "C_R": f"{c_r_lbf_deg} lbf/deg"})
    got = control.dcgain(sys_h["r", "delta"])
    assert np.isclose(got, want, rtol=1e-10)
    if c_r_lbf_deg == -630.0:
        assert round(float(got), 3) == 8.800
    else:
        assert got < V / l                                      # understeer: less yaw than neutral


def test_handling_state_space_refuses_bad_speed(bicycle):
    with pytest.raises(SymvehError, match="speed"):
        handling_state_space(bicycle, 20.0, {"V": 10.0})
    with pytest.raises(SymvehError, match="positive"):
        handling_state_space(bicycle, 0.0)


# --------------------------------------------------------------------------- nonlinear systems


def test_quarter_car_nlsys_linearizes_to_the_generated_state_space(quarter_car):
    params = {"c_t": 2000.0}
    nl = nonlinear_system(quarter_car, params)
    assert nl.input_labels == ["z_r", "z_r_dot"] and nl.isctime() and nl.dt == 0
    assert nl.state_labels == ["z_s", "z_u", "z_s_dot", "z_u_dot"]
    lin = control.linearize(nl, np.zeros(4), np.zeros(2))
    mod = load_generated(quarter_car)
    values = numeric.parameter_values(quarter_car, params)
    A, B, C, D = mod.state_space(**values)
    # States [q, q'] here, [q, p] with p = q' - M^-1 B1 u there: x_gen = x - E u.
    M, B1 = mod.mass_matrix(**values), mod.input_rate_matrix(**values)
    E = np.vstack([np.zeros_like(B1), np.linalg.solve(M, B1)])
    assert np.allclose(lin.A, A, rtol=1e-12, atol=1e-9)
    assert np.allclose(lin.B[:, 1:], E, rtol=1e-12, atol=1e-15)       # the rate input enters as E u'
    assert np.allclose(A @ E + lin.B[:, :1], B, rtol=1e-12, atol=1e-9)
    assert np.allclose(lin.C, C, rtol=1e-12, atol=1e-9)
    assert np.allclose(lin.D[:, :1] + C @ E, D, rtol=1e-12, atol=1e-9)
    assert np.all(E[3] > 0)                                          # c_t / m_u: the rate really enters


def test_quarter_car_nlsys_follows_the_linear_response_to_a_moving_road(quarter_car):
    """The rate input carries the tyre damper's road term: same motion as the shifted-state realization."""
    params = {"c_t": 2000.0}
    road = Sine(amplitude=0.01, wavelength=5.0, speed=20.0)
    T = np.linspace(0.0, 0.5, 501)
    U = np.vstack([road.value(T), road.rate(T)])
    tight = {"rtol": 1e-8, "atol": 1e-11}
    nl = control.input_output_response(nonlinear_system(quarter_car, params), T, U, np.zeros(4),
                                       solve_ivp_kwargs=tight)
    ref = control.forced_response(numeric.state_space(quarter_car, params), T, U[0])
    scale = np.max(np.abs(ref.outputs), axis=1, keepdims=True)
    assert np.max(np.abs(nl.outputs - ref.outputs) / scale) < 1e-3
    without_rate = control.input_output_response(nonlinear_system(quarter_car, params), T, U * [[1], [0]],
                                                 np.zeros(4), solve_ivp_kwargs=tight)
    assert np.max(np.abs(without_rate.outputs[1] - ref.outputs[1]) / scale[1]) > 1e-2


def test_full_car_nl_nlsys_rests_at_its_equilibrium():
    model = load_model("full_car_nl", ROOT)
    assert rate_inputs(model) == ("r_fl", "r_fr", "r_rl", "r_rr")
    loaded = {"m_s": "1800 kg", "c_s": "1000 N*s/m", "c_s_rebound": "1000 N*s/m"}  # heavier than designed
    nl = nonlinear_system(model, loaded)
    assert nl.ninputs == 12 and nl.input_labels[-1] == "r_rr_dot"
    x0 = rest_state(model, loaded)
    assert x0[0] < -0.01                                           # it sinks off the design position
    T = np.linspace(0.0, 0.2, 21)
    r = control.input_output_response(nl, T, np.zeros((nl.ninputs, T.size)), x0)
    assert np.max(np.abs(r.outputs - r.outputs[:, :1])) < 1e-8
    assert np.max(np.abs(r.states - x0[:, None])) < 1e-8
    # Linearized there it is the generated linear model (states [q, q'] vs [q, p]: same A).  The dampers
    # are made symmetric: an asymmetric one has a kink at rest that a one-sided difference cannot see.
    lin = control.linearize(nl, x0, np.zeros(nl.ninputs))
    A = numeric.state_space_matrices(model, loaded)[0]
    # Forward differences on the progressive springs are good to about 1e-5.
    assert np.allclose(lin.A, A, rtol=1e-4, atol=1e-7 * np.max(np.abs(A)))


def test_force_inputs_get_no_rate_input():
    smd = load_model("smd", ROOT)
    assert rate_inputs(smd) == ()
    assert nonlinear_system(smd).input_labels == ["F"]
