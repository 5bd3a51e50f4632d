"""The generated static_equilibrium accepts a point only when the forces at rest balance.

Three cases: a quarter car whose tyre is exactly at its free radius at the
reference position (Newton starts on the contact's kink and, judged by its
step size alone, stalled with the wheel in the air and the weight unbalanced);
a mass whose forces at rest never balance (no equilibrium: every command must
say so and exit 2, not print poles); and full_car_nl, whose equilibrium must be
the one scipy's root finder gives (:func:`symveh.equilibrium.solve`).
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from conftest import ROOT

from symveh import ModelSpec, derive, load_model, t
from symveh.cli.main import main
from symveh.equilibrium import solve
from symveh.errors import SymvehError
from symveh.numeric.loader import load_generated

USER = ROOT / "tests" / "user_models"
NO_EQUILIBRIUM = "no_equilibrium: no static equilibrium found for these parameters (largest residual"


@pytest.fixture(scope="module")
def kink():
    model = load_model(USER / "kink_quarter.py")
    return model, load_generated(model)


@pytest.fixture(scope="module")
def full_car_nl():
    model = load_model("full_car_nl")
    return model, load_generated(model), derive(model)


def _loads(values: dict[str, np.ndarray], q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Suspension and tyre forces of the kink quarter car at q (the tyre is free at z_u = 0, the road at 0)."""
    z_s, z_u = q[..., 0], q[..., 1]
    suspension = values["k_s"] * (z_u - z_s)
    tyre = values["k_t"] * np.maximum(-z_u, 0.0)
    return suspension, tyre


def test_kink_start_reaches_the_loaded_equilibrium(kink):
    model, mod = kink
    values = dict(model.defaults)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no RuntimeWarning from trial steps may reach the user
        q = np.asarray(mod.static_equilibrium(), dtype=float)
    suspension, tyre = _loads(values, q)
    # Each spring carries the weight above it: the suspension the body, the tyre the whole car.
    body = values["m_s"] * values["g"]
    car = (values["m_s"] + values["m_u"]) * values["g"]
    assert suspension == pytest.approx(body, rel=1e-9)
    assert tyre == pytest.approx(car, rel=1e-9)
    assert q[1] < 0  # the tyre compressed, not the wheel in the air


def test_kink_start_balances_every_parameter_set_of_a_batch(kink):
    model, mod = kink
    values = {**model.defaults, "m_s": np.array([150.0, 250.0, 600.0]), "k_t": np.array([1.5e5, 2e5, 4e5])}
    q = np.asarray(mod.static_equilibrium(m_s=values["m_s"], k_t=values["k_t"]), dtype=float)
    suspension, tyre = _loads(values, q)
    np.testing.assert_allclose(suspension, values["m_s"] * values["g"], rtol=1e-9)
    np.testing.assert_allclose(tyre, (values["m_s"] + values["m_u"]) * values["g"], rtol=1e-9)


@pytest.mark.parametrize("command", ["modes", "check", "show", "export"])
def test_no_equilibrium_is_one_sentence_and_exit_2(command, capsys, tmp_path):
    target = tmp_path / "no_equilibrium.m"
    extra = ["--lang", "octave", "-o", str(target)] if command == "export" else []
    status = main([command, str(USER / "no_equilibrium.py"), *extra])
    out, err = capsys.readouterr()
    assert status == 2
    assert NO_EQUILIBRIUM in err
    assert "check the forces at rest or --set other values." in err
    assert "Traceback" not in err
    assert "Poles" not in out and "PASS" not in out and "FAIL" not in out
    assert list(tmp_path.iterdir()) == []  # nothing written


def test_no_equilibrium_raises_from_the_module_without_warnings():
    mod = load_generated(load_model(USER / "no_equilibrium.py"))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(mod.EquilibriumError, match="no static equilibrium found"):
            mod.static_equilibrium()


#: A design 0.5x-2x off the defaults where Newton from the reference position alone does not settle.
ODD = dict(m_s=1244.38, I_roll=411.58, I_pitch=2099.2, I_yaw=2854.3, m_u=51.86, k_sf=55185.3, k_sr=60215.3,
           n_s=0.8946, d_sf=0.2831, d_sr=0.1347, k_t=177769.9, n_t=1.1046, d_tf=0.0281, d_tr=0.0288,
           a=2.5021, b=2.3061, track=5.88, g=5.4473)


@pytest.mark.parametrize("params", [{}, {"m_s": 1800.0, "k_sf": 28000.0}, ODD])
def test_full_car_nl_equilibrium_equals_scipy(full_car_nl, params):
    model, mod, d = full_car_nl
    want = solve(d, params)
    got = np.asarray(mod.static_equilibrium(**params), dtype=float)
    np.testing.assert_allclose(got, [want[q.name] for q in model.coordinates], rtol=0, atol=1e-9)


def test_full_car_nl_refusal_leaks_no_runtime_warning(full_car_nl):
    """Zero tyre reference deflections divide by zero in the tyre law: refused, silently."""
    _, mod, _ = full_car_nl
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(mod.EquilibriumError, match="full_car_nl: no static equilibrium found"):
            mod.static_equilibrium(d_tf=0.0, d_tr=0.0)


def test_scipy_route_balances_the_kink_start_and_refuses_no_equilibrium():
    """symveh.equilibrium.solve, the independent route, applies the same acceptance."""
    model = load_model(USER / "kink_quarter.py")
    point = solve(derive(model))
    values = model.defaults
    np.testing.assert_allclose(values["k_t"] * -point["z_u"], (values["m_s"] + values["m_u"]) * values["g"], rtol=1e-9)
    with pytest.raises(SymvehError, match="no_equilibrium: no static equilibrium found"):
        solve(derive(load_model(USER / "no_equilibrium.py")))


# --------------------------------------------------------------------------- roles compare units by meaning


def _quarter_car_with_roles(length: str, speed: str) -> ModelSpec:
    """A quarter car declaring every unit-checked role with lengths in ``length`` and its speed in ``speed``."""
    spec = ModelSpec("unit_roles", "Quarter car whose roles spell their units", "Roles in other unit spellings.")
    m_s, m_u = spec.param("m_s", 250.0, "kg", "body"), spec.param("m_u", 35.0, "kg", "wheel")
    k_s, k_t = spec.param("k_s", 2e4, "N/m", "spring"), spec.param("k_t", 2e5, "N/m", "tyre")
    c_s = spec.param("c_s", 1500.0, "N*s/m", "damper")
    v = spec.param("v", 20.0, speed, "forward speed")
    z_s, z_u = spec.coordinate("z_s", "m", "body, up"), spec.coordinate("z_u", "m", "wheel, up")
    r = spec.input("r", length, "road, up")
    spec.output("acc", z_s.diff(t, 2), f"{length}/s**2", "body acceleration")
    spec.output("travel", z_s - z_u, length, "suspension extension")
    spec.output("squash", z_u - r, length, "tyre deflection")
    spec.road_contact("wheel", r)
    spec.tyre("wheel", "squash", k_t)
    spec.suspension("wheel", "travel", k_s, c_s)
    spec.speed(v)
    spec.measurement_point("body", "acc")
    force = -k_s * (z_s - z_u) - c_s * (z_s - z_u).diff(t)
    spec.newton(z_s, m_s * z_s.diff(t, 2), force)
    spec.newton(z_u, m_u * z_u.diff(t, 2), -force - k_t * (z_u - r))
    return spec


@pytest.mark.parametrize(("length", "speed"), [("m", "m/s"), ("meter", "meter/second"), ("metre", "m/s")])
def test_roles_accept_any_spelling_of_the_same_unit(length, speed):
    model = _quarter_car_with_roles(length, speed).build()
    roles = model.roles
    assert [c.input for c in roles.contacts] == ["r"]
    assert [s.travel for s in roles.suspensions] == ["travel"]
    assert [ty.deflection for ty in roles.tyres] == ["squash"]
    assert str(roles.speed) == "v"


@pytest.mark.parametrize(("length", "speed", "refused"), [("mm", "m/s", "in mm"), ("m", "km/hour", "in km/hour")])
def test_roles_refuse_a_unit_of_other_numbers(length, speed, refused):
    with pytest.raises(SymvehError, match=refused):
        _quarter_car_with_roles(length, speed).build()
