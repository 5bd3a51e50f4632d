"""Controllers of every shape judged on the minimal closed loop.

The reference poles are python-control's: the plant's StateSpace from the public
API, its two channels ``G1 = y/u`` and ``G2 = y/w`` as transfer functions,
``Y/W = G2 / (1 + C G1)`` through ``control.feedback`` (which carries the plant's
poles twice) and ``control.minreal``, which cancels them.  The step responses
compared are python-control's ``step_response`` of the same loop.
"""

from __future__ import annotations

import json
import textwrap

import control
import numpy as np
import pytest

from symveh import load_model, numeric
from symveh.control import PID, close_loop
from tests.conftest import ROOT

BUS = ("quarter_bus", "U", "Y1", "W")
CAR = ("quarter_car_active", "U", "travel", "z_r")
SHAPES = {
    BUS: {"P": dict(Kp=1e5), "PD": dict(Kp=1e5, Kd=5e4), "PI": dict(Kp=1e5, Ki=5e4),
          "PID": dict(Kp=832100.0, Ki=624075.0, Kd=208025.0, Tf=0.01)},
    CAR: {"P": dict(Kp=2e4), "PD": dict(Kp=2e4, Kd=500.0), "PI": dict(Kp=2e4, Ki=1e4),
          "PID": dict(Kp=2e4, Ki=1e4, Kd=500.0, Tf=5e-3)},
}
STATES = {"P": 0, "PD": 0, "PI": 1, "PID": 2}     # controller states: integrator, derivative filter


@pytest.fixture(scope="module")
def plants():
    return {name: load_model(name, ROOT) for name in (BUS[0], CAR[0])}


def _reference_loop(plant, actuated: str, measured: str, road: str, gains: dict,
                    params: dict | None = None, tol: float | None = None) -> control.TransferFunction:
    """``measured/road`` of the loop ``u = -C(s) y``, built in python-control from the plant's StateSpace.

    ``tol`` is minreal's cancellation tolerance (python-control's default when None).
    """
    P = numeric.state_space(plant, params)
    iy = P.output_labels.index(measured)
    G1 = control.ss2tf(P[iy, P.input_labels.index(actuated)])
    G2 = control.ss2tf(P[iy, P.input_labels.index(road)])
    s = control.tf("s")
    C = 0 * s
    if gains.get("Kp"):
        C = C + gains["Kp"]
    if gains.get("Ki"):
        C = C + gains["Ki"] / s
    if gains.get("Kd"):
        C = C + (gains["Kd"] * s / (gains["Tf"] * s + 1) if gains.get("Tf") else gains["Kd"] * s)
    return control.minreal(control.feedback(control.tf(1, 1), C * G1) * G2, tol=tol, verbose=False)


def _complex(pairs) -> np.ndarray:
    return np.sort_complex(np.array([complex(*p) for p in pairs]))


CASES = [(case, shape) for case in (BUS, CAR) for shape in SHAPES[case]]


@pytest.mark.parametrize("case, shape", CASES, ids=[f"{c[0]}-{s}" for c, s in CASES])
def test_each_shape_has_the_minimal_poles_of_python_controls_feedback(plants, case, shape):
    name, actuated, measured, road = case
    gains = SHAPES[case][shape]
    loop = close_loop(plants[name], PID(**gains), actuated, measured)
    verdict = loop.stability()
    want = np.sort_complex(_reference_loop(plants[name], actuated, measured, road, gains).poles())
    got = _complex(verdict["closed_loop_poles"])
    assert len(loop.law.states) == STATES[shape] and loop.law.description.startswith(f"{shape} u = ")
    assert got.size == want.size == 4 + STATES[shape]
    assert np.allclose(got, want, rtol=1e-7, atol=0)
    assert verdict["verdict"] == "stable" and verdict["stable"] and verdict["removed_poles"] == []


@pytest.mark.parametrize("zeros, shape", [(dict(Ki=0, Kd=0), "P"), (dict(Ki=0), "PD"), (dict(Kd=0, Tf=0.01), "PI")])
def test_a_zero_gain_adds_no_state_and_leaves_the_shape_it_names(plants, zeros, shape):
    gains = {**SHAPES[BUS][shape], **zeros}
    loop = close_loop(plants[BUS[0]], PID(**gains), "U", "Y1")
    assert len(loop.law.states) == STATES[shape]
    assert sorted(loop.gains) == sorted(k for k, v in gains.items() if v and (k != "Tf" or gains.get("Kd")))
    want = np.sort_complex(_reference_loop(plants[BUS[0]], "U", "Y1", "W", gains).poles())
    assert np.allclose(_complex(loop.stability()["closed_loop_poles"]), want, rtol=1e-7, atol=0)


def _step(T: control.TransferFunction, t_end: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
    t = np.arange(0.0, t_end + dt / 2, dt)
    return t, np.asarray(np.squeeze(control.step_response(0.1 * T, T=t).outputs))


def test_kp_only_on_the_bus_is_stable_and_simulated(cli, plants):
    args = ("control", "quarter_bus", "--pid", "Kp=1e5,Ki=0,Kd=0", "--requirement", "step:0.1m Y1 band:5mm settle:5s")
    status, out, _ = cli(*args)
    assert "UNSTABLE" not in out and "right half-plane" not in out and "\nstable (" in out
    status, out, _ = cli(*args, "--json")
    data = json.loads(out)
    assert data["stability"] == "stable" and data["stable"] is True and data["removed_poles"] == []
    assert data["gains"] == {"Kp": 1e5} and data["zero_gains"] == ["Ki", "Kd"]
    T = _reference_loop(plants[BUS[0]], "U", "Y1", "W", {"Kp": 1e5})
    assert np.allclose(_complex(data["closed_loop_poles"]), np.sort_complex(T.poles()), rtol=1e-7, atol=0)
    t, y = _step(T, data["t_end"], data["dt"])
    assert data["peak"] == pytest.approx(np.max(np.abs(y)), rel=1e-6)
    last_out = np.flatnonzero(np.abs(y) > 0.005)[-1]            # the final value is 0: G2 has a zero at s = 0
    settle = data["requirements"][0]
    if last_out == t.size - 1:                                  # still outside the band when the run ends
        assert settle["value"] is None and settle["met"] is False and status == 1
    else:
        assert settle["value"] == pytest.approx(t[last_out] + data["dt"])


@pytest.mark.filterwarnings("ignore::scipy.signal.BadCoefficients")  # ss2tf of the undamped channel
def test_an_undamped_loop_is_marginally_stable_and_still_simulated(cli, plants):
    params = {"B1": 0.0, "B2": 0.0}
    status, out, _ = cli("control", "quarter_bus", "--pid", "Kp=1e5", "--set", "B1=0", "--set", "B2=0",
                         "--requirement", "step:0.1m Y1 peak:20cm", "--t-end", "4", "--dt", "2ms", "--json")
    data = json.loads(out)
    T = _reference_loop(plants[BUS[0]], "U", "Y1", "W", {"Kp": 1e5}, params)
    want = np.sort_complex(T.poles())
    assert np.all(np.abs(want.real) <= 1e-9 * np.max(np.abs(want)))          # python-control: on the axis
    assert np.allclose(_complex(data["closed_loop_poles"]), want, rtol=1e-7, atol=1e-9 * np.max(np.abs(want)))
    assert data["stability"] == "marginally stable" and data["stable"] is False and data["bounded"] is True
    assert "bounded" in data["note"] and status == 1               # only a stable loop passes
    t, y = _step(T, 4.0, 2e-3)
    assert data["peak"] == pytest.approx(np.max(np.abs(y)), rel=1e-6)
    assert data["requirements"][0]["met"] is bool(np.max(np.abs(y)) <= 0.2)
    status, out, _ = cli("control", "quarter_bus", "--pid", "Kp=1e5", "--set", "B1=0", "--set", "B2=0",
                         "--requirement", "step:0.1m Y1 peak:20cm", "--t-end", "4", "--dt", "2ms")
    assert "MARGINALLY STABLE" in out and "UNSTABLE" not in out


ABSORBER = '''
"""Quarter bus beside a damped mass on a spring to the ground that neither the road nor the actuator reaches."""

from symveh import ModelSpec, t

spec = ModelSpec("bus_absorber", "Quarter bus and a detached damped mass", __doc__)
M1 = spec.param("M1", 2500.0, "kg", "body mass")
M2 = spec.param("M2", 320.0, "kg", "axle mass")
M3 = spec.param("M3", 10.0, "kg", "detached mass")
K1 = spec.param("K1", 80000.0, "N/m", "suspension spring")
K2 = spec.param("K2", 500000.0, "N/m", "tyre spring")
K3 = spec.param("K3", 4000.0, "N/m", "spring of the detached mass")
B1 = spec.param("B1", 350.0, "N*s/m", "suspension damper", constraint="nonnegative")
B2 = spec.param("B2", 15020.0, "N*s/m", "tyre damper", constraint="nonnegative")
B3 = spec.param("B3", 40.0, "N*s/m", "damper of the detached mass", constraint="nonnegative")
A3 = spec.param("A3", 0.0, "N/m", "negative stiffness on the detached mass (unstable above K3)", constraint="real")
X1 = spec.coordinate("X1", "m", "body position")
X2 = spec.coordinate("X2", "m", "axle position")
X3 = spec.coordinate("X3", "m", "detached mass position")
U = spec.input("U", "N", "active force between body and axle")
W = spec.input("W", "m", "road height")
spec.output("Y1", X1 - X2, "m", "suspension deflection")
spec.output("X3", X3, "m", "detached mass position")
spec.output("tyre_deflection", X2 - W, "m", "tyre deflection")
spec.road_contact("wheel", W)
spec.tyre("wheel", "tyre_deflection", K2, B2)
spec.suspension("wheel", "Y1", K1, B1)
spec.newton(X1, M1 * X1.diff(t, 2), -B1 * (X1.diff(t) - X2.diff(t)) - K1 * (X1 - X2) + U, body="body")
spec.newton(X2, M2 * X2.diff(t, 2),
            B1 * (X1.diff(t) - X2.diff(t)) + K1 * (X1 - X2) + B2 * (W.diff(t) - X2.diff(t)) + K2 * (W - X2) - U,
            body="axle")
spec.newton(X3, M3 * X3.diff(t, 2), -B3 * X3.diff(t) - K3 * X3 + A3 * X3, body="detached")
spec.mass(M1, X1.diff(t))
spec.mass(M2, X2.diff(t))
spec.mass(M3, X3.diff(t))
spec.spring(K1, X1 - X2)
spec.spring(K2, X2 - W)
spec.spring(K3, X3)
spec.damper(B1, X1.diff(t) - X2.diff(t))
spec.damper(B2, X2.diff(t) - W.diff(t))
spec.damper(B3, X3.diff(t))
spec.generalized_force(X1, U)
spec.generalized_force(X2, -U)
spec.generalized_force(X3, A3 * X3)
MODEL = spec.build()
'''


@pytest.fixture(scope="module")
def absorber(tmp_path_factory):
    path = tmp_path_factory.mktemp("user_model") / "bus_absorber.py"
    path.write_text(textwrap.dedent(ABSORBER).lstrip())
    return path


@pytest.mark.parametrize("A3", [0.0, 8000.0], ids=["damped", "growing"])
def test_an_uncontrollable_mode_is_named_and_not_a_right_half_plane_pole(cli, plants, absorber, A3):
    status, out, _ = cli("control", str(absorber), "--pid", "Kp=1e5", "--set", f"A3={A3}",
                         "--requirement", "step:0.1m Y1 peak:0.2m", "--t-end", "3", "--dt", "2ms", "--json")
    data = json.loads(out)
    hidden = np.sort_complex(np.roots([10.0, 40.0, 4000.0 - A3]))   # M3 s^2 + B3 s + K3 - A3: nothing reaches it
    removed = data["removed_poles"]
    assert [r["why"] for r in removed] == ["uncontrollable"] * 2
    assert np.allclose(_complex([r["pole"] for r in removed]), hidden, rtol=1e-9)
    bus = _reference_loop(plants[BUS[0]], "U", "Y1", "W", {"Kp": 1e5})
    assert np.allclose(_complex(data["closed_loop_poles"]), np.sort_complex(bus.poles()), rtol=1e-7, atol=0)
    assert data["stability"] == "stable" and status == 0 and "minimal realization" in data["removed_note"]
    assert ("grows inside the loop" in data["removed_note"]) is (A3 > 4000.0)
    status, out, _ = cli("control", str(absorber), "--pid", "Kp=1e5", "--set", f"A3={A3}",
                         "--requirement", "step:0.1m Y1 peak:0.2m", "--t-end", "3", "--dt", "2ms")
    assert "(uncontrollable)" in out and "UNSTABLE" not in out and "right half-plane" not in out


def _state_feedback_poles(plant, K: dict[str, float]) -> np.ndarray:
    """Eigenvalues of ``A - B_U K`` from the plant's StateSpace: the loop ``U = -K x`` built by hand."""
    P = numeric.state_space(plant)
    k = np.array([K.get(name, 0.0) for name in P.state_labels])
    b = np.asarray(P.B)[:, P.input_labels.index("U")]
    return np.sort_complex(np.linalg.eigvals(np.asarray(P.A) - np.outer(b, k)))


@pytest.mark.parametrize("option, value, gains", [
    ("--skyhook", "X1=5000", lambda data: {"X1_dot": 5000.0}),                   # U = -c X1'
    ("--lqr", "Y1=1e8,body_acceleration=1,r=1e-6", lambda data: {k[2:]: v for k, v in data["gains"].items()}),
    ("--state-feedback", "X1=2e4,X1_dot=3000", lambda data: {"X1": 2e4, "X1_dot": 3000.0}),
])
def test_skyhook_lqr_and_state_feedback_have_the_poles_of_a_minus_bk(cli, plants, option, value, gains):
    status, out, _ = cli("control", "quarter_bus", option, value, "--requirement", "step:0.1m X1 peak:1m",
                         "--t-end", "3", "--dt", "2ms", "--json")
    data = json.loads(out)
    want = _state_feedback_poles(plants[BUS[0]], gains(data))
    assert np.allclose(_complex(data["closed_loop_poles"]), want, rtol=1e-7, atol=0)
    assert data["stability"] == "stable" and data["removed_poles"] == [] and status == 0


def test_a_marginal_loop_whose_response_grows_is_said_to_grow_and_meets_nothing(cli, plants):
    # U = +K1 X1 takes the body's spring away: a pole at 0 that the road step drives, so X1 ramps.
    status, out, _ = cli("control", "quarter_bus", "--state-feedback", "X1=-80000", "--requirement",
                         "step:0.1m X1 peak:1000m", "--t-end", "4", "--dt", "2ms", "--json")
    data = json.loads(out)
    want = _state_feedback_poles(plants[BUS[0]], {"X1": -80000.0})
    assert np.min(np.abs(want)) <= 1e-9 * np.max(np.abs(want))             # numpy: a pole at 0
    assert np.allclose(_complex(data["closed_loop_poles"]), want, rtol=1e-7, atol=1e-9 * np.max(np.abs(want)))
    assert data["stability"] == "marginally stable" and data["bounded"] is False and "grows" in data["note"]
    assert data["requirements"][0]["met"] is False and status == 1          # measured, but not met: it grows
    assert data["requirements"][0]["value"] < 1000.0


def test_a_gain_that_cancels_the_spring_leaves_an_uncontrollable_mode_at_zero_not_a_marginal_loop(cli, plants):
    # Kp = -K1: no spring between body and axle, so M1 X1' + B1 (X1 - X2) is conserved whatever the road does.
    status, out, _ = cli("control", "quarter_bus", "--pid", "Kp=-80000", "--requirement", "step:0.1m Y1 peak:0.2m",
                         "--t-end", "3", "--dt", "2ms", "--json")
    data = json.loads(out)
    assert [(r["pole"], r["why"]) for r in data["removed_poles"]] == [([0.0, 0.0], "uncontrollable")]
    # The pole at 0 meets G2's double zero there; its roots are found to ~1e-8, hence minreal's wider tol.
    minimal = _reference_loop(plants[BUS[0]], "U", "Y1", "W", {"Kp": -80000.0}, tol=1e-6).poles()
    assert minimal.size == 3 and np.min(np.abs(minimal)) > 0.1               # python-control: 0 cancels
    P = numeric.state_space(plants[BUS[0]])
    loop = control.feedback(P[P.output_labels.index("Y1"), P.input_labels.index("U")], -80000.0)   # u = -Kp y
    every = np.sort_complex(np.linalg.eigvals(np.asarray(loop.A)))
    got = np.sort_complex(np.concatenate([_complex(data["closed_loop_poles"]), [0.0]]))
    assert np.allclose(got, every, rtol=1e-7, atol=1e-9 * np.max(np.abs(every)))
    assert data["stability"] == "stable" and status == 0
