"""Declared roles: the library reads what a model says its parts are, never their names.

Two user models written in a temporary folder with names no built-in uses (a half car
with unsprung masses, a single-track handling model) get the same road delays, ride
metrics and steady-state handling results as the built-ins they mirror.
"""

from __future__ import annotations

import math
import textwrap

import pytest
import sympy as sp

from symveh import ModelSpec, SymvehError, load_model, t
from symveh.analysis.metrics import frequency_domain, standard_metrics
from symveh.analysis.roads import RandomRoad, apply_excitation, parse_road
from symveh.delay import contact_delays, wheelbase_delays
from symveh.handling.steady import steady_state

USER_HALF_CAR = '''
"""A half car in a user's own names: body heave h and pitch p, axles w_front and w_back."""
from symveh import ModelSpec, t

spec = ModelSpec("my_half_car", "User half car with unsprung masses", __doc__)
mb = spec.param("mb", 2000.0, "kg", "body mass")
Iy = spec.param("Iy", 2500.0, "kg*m**2", "body pitch inertia")
lf = spec.param("lf", 1.5, "m", "CG to the front axle")
lr = spec.param("lr", 1.0, "m", "CG to the back axle")
sf = spec.param("sf", 30000.0, "N/m", "front spring")
sr = spec.param("sr", 30000.0, "N/m", "back spring")
df = spec.param("df", 3000.0, "N*s/m", "front damper", constraint="nonnegative")
dr = spec.param("dr", 3000.0, "N*s/m", "back damper", constraint="nonnegative")
uf = spec.param("uf", 80.0, "kg", "front axle mass")
ur = spec.param("ur", 80.0, "kg", "back axle mass")
tf = spec.param("tf", 380000.0, "N/m", "front tyres")
tr = spec.param("tr", 380000.0, "N/m", "back tyres")
h = spec.coordinate("h", "m", "heave, up")
p = spec.coordinate("p", "rad", "pitch, nose up")
wf = spec.coordinate("w_front", "m", "front axle heave, up")
wb = spec.coordinate("w_back", "m", "back axle heave, up")
gf = spec.input("ground_front", "m", "ground under the front tyres")
gb = spec.input("ground_back", "m", "ground under the back tyres")
spec.output("acc", h.diff(t, 2), "m/s**2", "body acceleration")
spec.output("stroke_front", h + lf * p - wf, "m", "front stroke")
spec.output("stroke_back", h - lr * p - wb, "m", "back stroke")
spec.output("squash_front", wf - gf, "m", "front tyre deflection")
spec.output("squash_back", wb - gb, "m", "back tyre deflection")

spec.road_contact("front", gf, x=lf)
spec.road_contact("back", gb, x=-lr)
spec.tyre("front", "squash_front", tf)
spec.tyre("back", "squash_back", tr)
spec.suspension("front", "stroke_front", sf, df)
spec.suspension("back", "stroke_back", sr, dr)
spec.measurement_point("cg", "acc")

D = lambda e: e.diff(t)  # noqa: E731
Ff = -sf * (h + lf * p - wf) - df * D(h + lf * p - wf)
Fb = -sr * (h - lr * p - wb) - dr * D(h - lr * p - wb)
spec.newton(h, mb * D(D(h)), Ff + Fb)
spec.newton(p, Iy * D(D(p)), lf * Ff - lr * Fb)
spec.newton(wf, uf * D(D(wf)), -Ff - tf * (wf - gf))
spec.newton(wb, ur * D(D(wb)), -Fb - tr * (wb - gb))
for m_, v in ((mb, D(h)), (uf, D(wf)), (ur, D(wb))):
    spec.mass(m_, v)
spec.kinetic(Iy * D(p) ** 2 / 2)
spec.spring(sf, h + lf * p - wf)
spec.spring(sr, h - lr * p - wb)
spec.spring(tf, wf - gf)
spec.spring(tr, wb - gb)
spec.damper(df, D(h + lf * p - wf))
spec.damper(dr, D(h - lr * p - wb))
MODEL = spec.build()
'''

USER_SINGLE_TRACK = '''
"""A single-track model in a user's own names and in positive cornering stiffnesses."""
from symveh import ModelSpec, t

spec = ModelSpec("my_single_track", "User single-track handling model", __doc__)
mass = spec.param("mass", 1500.0, "kg", "vehicle mass")
yaw_inertia = spec.param("yaw_inertia", 2500.0, "kg*m**2", "yaw inertia")
x_front = spec.param("x_front", 1.2, "m", "CG to front axle")
x_back = spec.param("x_back", 1.4, "m", "CG to rear axle")
K_front = spec.param("K_front", -80000.0, "N/rad", "front axle cornering stiffness", constraint="negative")
K_back = spec.param("K_back", -90000.0, "N/rad", "rear axle cornering stiffness", constraint="negative")
u_x = spec.param("u_x", 20.0, "m/s", "forward speed")
lat = spec.coordinate("lat", "m", "lateral position, left")
heading = spec.coordinate("heading", "rad", "heading, left")
wheel = spec.input("wheel_angle", "rad", "road-wheel steer angle, left")
slip = lat.diff(t) / u_x - heading
yaw_rate = heading.diff(t)
front_force = K_front * (slip + x_front * yaw_rate / u_x - wheel)
back_force = K_back * (slip - x_back * yaw_rate / u_x)
spec.output("slip", slip, "rad", "sideslip")
spec.output("yaw_rate", yaw_rate, "rad/s", "yaw rate")
spec.speed(u_x)
spec.handling(lateral=lat, yaw=heading)
spec.axle("front", x_front, K_front, steer=wheel)
spec.axle("back", -x_back, K_back)
spec.newton(lat, mass * lat.diff(t, 2), front_force + back_force)
spec.newton(heading, yaw_inertia * heading.diff(t, 2), x_front * front_force - x_back * back_force)
spec.mass(mass, lat.diff(t))
spec.kinetic(yaw_inertia * heading.diff(t) ** 2 / 2)
for q in (lat, heading):
    spec.generalized_force(q, front_force * (lat + x_front * heading).diff(q) + back_force * (lat - x_back * heading).diff(q))
MODEL = spec.build()
'''


@pytest.fixture(scope="module")
def user_models(tmp_path_factory):
    folder = tmp_path_factory.mktemp("user_roles")
    (folder / "my_half_car.py").write_text(textwrap.dedent(USER_HALF_CAR))
    (folder / "my_single_track.py").write_text(textwrap.dedent(USER_SINGLE_TRACK))
    return load_model(str(folder / "my_half_car.py")), load_model(str(folder / "my_single_track.py"))


@pytest.mark.parametrize("name, expected", [
    ("quarter_car", ["rms:body_acceleration", "wk:body_acceleration", "rms:travel", "tyre_load:tyre_deflection"]),
    ("half_car", ["rms:front_deflection", "rms:rear_deflection"]),
    ("half_car_4dof", ["rms:body_acceleration", "wk:body_acceleration", "rms:front_travel", "rms:rear_travel",
                       "tyre_load:front_tyre_deflection", "tyre_load:rear_tyre_deflection"]),
    ("full_car", ["rms:body_acceleration", "wk:body_acceleration", "rms:seat_acceleration", "wk:seat_acceleration",
                  *[f"rms:travel_{c}" for c in ("fl", "fr", "rl", "rr")],
                  *[f"tyre_load:tyre_{c}" for c in ("fl", "fr", "rl", "rr")]]),
])
def test_standard_metrics_cover_every_declared_point_unit_and_tyre(name, expected):
    assert [m.name for m in standard_metrics(load_model(name))] == expected


def test_tyre_loads_use_the_declared_stiffness_and_damping():
    by_name = {m.name: m for m in standard_metrics(load_model("full_car"))}
    assert (by_name["tyre_load:tyre_rr"].stiffness, by_name["tyre_load:tyre_rr"].damping) == ("k_t", "c_t")
    qb = {m.name: m for m in standard_metrics(load_model("quarter_bus"))}
    assert (qb["tyre_load:tyre_deflection"].stiffness, qb["tyre_load:tyre_deflection"].damping) == ("K2", "B2")


def test_a_user_half_car_gets_the_delays_of_its_declared_contacts(user_models):
    car = user_models[0]
    values = {**car.defaults, "lf": 1.3, "lr": 1.6}
    delays = wheelbase_delays(car, 12.0, "ground_front", "ground_back", {"lf": 1.3, "lr": 1.6})
    assert delays == pytest.approx({"ground_front": 0.0, "ground_back": (1.3 + 1.6) / 12.0})
    signals = apply_excitation(car, parse_road("bump:height=0.05,length=0.5,speed=12"), values)
    assert signals.delays == pytest.approx(delays)
    with pytest.raises(SymvehError, match="both tracks"):
        contact_delays(car, 12.0, angle=0.2)


def test_a_user_half_car_gets_the_same_ride_metrics_as_the_builtin_one(user_models):
    """Same physics, other names: every role-based metric equals half_car_4dof's."""
    mine, builtin = user_models[0], load_model("half_car_4dof")
    road = RandomRoad(road_class="C", speed=20.0)
    got = frequency_domain(mine, road, standard_metrics(mine))
    want = frequency_domain(builtin, road, standard_metrics(builtin))
    assert len(got) == len(want) == 6
    for (_, g), (_, w) in zip(got.items(), want.items()):
        assert float(g) == pytest.approx(float(w), rel=1e-9)
        assert float(w) > 0


def test_a_user_handling_model_gets_steady_state_results_from_its_roles(user_models):
    """K and r/delta of a user's single-track model equal the closed form (1/l)/(1 + K V^2) with K from the weights."""
    model = user_models[1]
    p = model.defaults
    l = p["x_front"] + p["x_back"]
    W_f, W_r = p["mass"] * 9.80665 * p["x_back"] / l, p["mass"] * 9.80665 * p["x_front"] / l
    K = (W_f / -p["K_front"] - W_r / -p["K_back"]) / (9.80665 * l)
    sweep = steady_state(model, [15.0, 25.0])
    assert sweep.K == pytest.approx(K, rel=1e-9)
    for result in sweep.results:
        assert result.r_per_delta == pytest.approx((result.V / l) / (1 + K * result.V**2), rel=1e-9)
    positive = steady_state(model, [15.0], {"K_front": 80000.0, "K_back": 90000.0}, convention="positive")
    assert positive.K == pytest.approx(K, rel=1e-9)


def test_R5_through_a_user_model_with_other_names(user_models):
    """REFERENCE R5 (imperial, neutral steer): r/delta = 8.800 and beta/delta = -0.1436 at 88 ft/s."""
    ft = 0.3048
    r5 = {"x_front": "5 ft", "x_back": "5 ft", "K_front": "-630 lbf/deg", "K_back": "-630 lbf/deg",
          "mass": "60 slug", "yaw_inertia": "600 slug*ft**2"}
    result = steady_state(user_models[1], [88 * ft], r5).results[0]
    assert result.r_per_delta == pytest.approx(8.800, rel=1e-4)
    assert result.beta_per_delta == pytest.approx(-0.1436, rel=1e-3)
    assert math.isclose(result.K, 0.0, abs_tol=1e-12)


def _spec() -> tuple[ModelSpec, object, object, object]:
    spec = ModelSpec("bad_roles", "a model with a wrong role")
    m = spec.param("m", 1.0, "kg", "mass")
    k = spec.param("k", 100.0, "N/m", "spring")
    x = spec.coordinate("x", "m", "height")
    r = spec.input("r", "m", "road")
    F = spec.input("F", "N", "force")
    spec.output("x", x, "m", "height")
    spec.newton(x, m * x.diff(t, 2), -k * (x - r) + F)
    spec.mass(m, x.diff(t))
    spec.spring(k, x - r)
    spec.generalized_force(x, F)
    return spec, k, r, F


@pytest.mark.parametrize("declare, words", [
    (lambda spec, k, r, F: spec.road_contact("wheel", F), "road height in m"),
    (lambda spec, k, r, F: spec.road_contact("wheel", r, track="middle"), "track 'middle'"),
    (lambda spec, k, r, F: spec.tyre("wheel", "squash", k), "output 'squash'"),
    (lambda spec, k, r, F: spec.tyre("wheel", "x", 2 * k), "as parameters"),
    (lambda spec, k, r, F: spec.measurement_point("body", "x"), "needs output 'x' in m/s\\*\\*2"),
    (lambda spec, k, r, F: spec.speed(k), "parameter in m/s"),
    (lambda spec, k, r, F: spec.road_contact("wheel", r, x=2 * sp.Symbol("L")), "not a declared parameter"),
])
def test_a_wrong_role_is_refused_with_the_fix(declare, words):
    spec, k, r, F = _spec()
    with pytest.raises(SymvehError, match=words):
        declare(spec, k, r, F)
        spec.build()


def test_a_model_without_handling_roles_is_not_a_handling_model():
    with pytest.raises(SymvehError, match="spec.handling"):
        steady_state(load_model("quarter_car"), [10.0])


def test_verify_targets_follow_from_roles(user_models):
    """ride_rate for any model with one suspension unit over one tyre; derivatives and K for any handling model."""
    from symveh.verify import model_targets, verify

    assert verify(load_model("quarter_bus"), "ride_rate", "K1 K2/(K1 + K2)").status == "equal"
    assert verify(load_model("quarter_bus"), "ride_rate", "K1").status == "not_equal"
    track = user_models[1]
    assert verify(track, "N_r", "(x_front^2 K_front + x_back^2 K_back)/u_x").status == "equal"
    assert verify(track, "Y_delta", "K_front").status == "factor"  # RCVD: Y_delta = -C_F
    assert "ride_rate" not in model_targets(user_models[0])  # two units: no single ride rate
    assert "K" not in model_targets(load_model("half_car"))
