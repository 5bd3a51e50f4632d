"""Road and excitation signals, their delays and the --road syntax."""

from __future__ import annotations

import numpy as np
import pytest

from symveh import SymvehError, load_model
from symveh.analysis.road_psd import iso8608_psd
from symveh.analysis.roads import (
    Bump,
    Ramp,
    RandomRoad,
    Sine,
    Step,
    apply_excitation,
    parse_road,
)
from tests.conftest import ROOT


def test_bump_shape_and_duration():
    bump = Bump(height=0.05, length=0.5, speed=10.0, start=1.0)
    assert bump.duration == pytest.approx(0.05)
    assert float(bump.value(1.025)) == pytest.approx(0.05)  # the crest, half way over
    assert float(bump.value(0.999)) == 0.0 and float(bump.value(1.051)) == 0.0
    assert bump.breakpoints() == [1.0, pytest.approx(1.05)]


def test_rates_are_the_derivatives():
    t = np.linspace(0.11, 1.9, 500)
    for exc in (Bump(height=0.05, length=5.0, speed=10.0, start=0.1), Sine(amplitude=0.01, wavelength=5, speed=20),
                RandomRoad(road_class="C", speed=20.0, seed=3), Ramp(slope=0.1, height=0.05, start=0.1)):
        h = 1e-6
        numeric = (exc.value(t + h) - exc.value(t - h)) / (2 * h)
        mask = np.ones_like(t, bool)
        for b in exc.breakpoints():
            mask &= np.abs(t - b) > 2 * h
        assert np.allclose(exc.rate(t)[mask], numeric[mask], rtol=1e-5, atol=1e-8 * np.max(np.abs(numeric)))


def test_sine_frequency_follows_speed_over_wavelength():
    assert Sine(amplitude=0.01, wavelength=5.0, speed=20.0).frequency_hz == 4.0


def test_ramp_rises_at_its_rate_and_levels_off():
    ramp = Ramp(slope=0.1, height=0.05, start=1.0)
    assert ramp.value(np.array([0.5, 1.25, 1.5, 3.0])).tolist() == pytest.approx([0.0, 0.025, 0.05, 0.05])


def test_random_road_is_reproducible_and_has_the_iso_variance():
    a, b = RandomRoad(road_class="C", speed=20.0, seed=1), RandomRoad(road_class="C", speed=20.0, seed=1)
    t = np.linspace(0, 5, 101)
    assert np.array_equal(a.value(t), b.value(t))
    assert not np.allclose(a.value(t), RandomRoad(road_class="C", speed=20.0, seed=2).value(t))
    # variance = integral of Gd(n) over the band (class C: Gd(n0) = 256e-6 m^3), midpoint sum
    n = np.linspace(a.n_min, a.n_max, 200001)
    integral = np.trapezoid(iso8608_psd(n, "C"), n)
    assert a.variance == pytest.approx(integral, rel=2e-3)
    # and one long sample of the profile has about that variance
    x = np.linspace(0, 1000, 20001) / a.speed
    assert np.var(a.value(x)) == pytest.approx(a.variance, rel=1e-2)


def test_half_car_rear_input_is_the_front_delayed_by_the_wheelbase():
    model = load_model("half_car", ROOT)
    signals = apply_excitation(model, Bump(height=0.05, length=0.5, speed=10.0), model.defaults)
    assert signals.delays == {"y_f": 0.0, "y_r": pytest.approx(2.5 / 10.0)}
    t = np.linspace(0, 1, 1001)
    u = signals.value(t)
    assert np.allclose(u[250:, 1], u[:-250, 0])


def test_step_on_half_car_needs_a_speed():
    model = load_model("half_car", ROOT)
    with pytest.raises(SymvehError, match="speed"):
        apply_excitation(model, Step(height=0.1), model.defaults)


def test_force_input_is_driven_alone_in_newtons():
    model = load_model("quarter_bus", ROOT)
    exc = parse_road("step:2kN", "N")
    signals = apply_excitation(model, exc, model.defaults, input="U")
    assert signals.delays == {"U": 0.0}
    assert signals.value(np.array([1.0])).tolist() == [[2000.0, 0.0]]


@pytest.mark.parametrize("text, kind, attr, value", [
    ("step:0.1", Step, "height", 0.1),
    ("ramp:rate=10cm/s,height=5cm", Ramp, "slope", 0.1),
    ("bump:height=5cm,length=0.5,speed=36km/h", Bump, "speed", 10.0),
    ("sine:amplitude=0.01,wavelength=5,speed=20", Sine, "wavelength", 5.0),
    ("iso:c,speed=20,seed=7", RandomRoad, "seed", 7),
])
def test_parse_road(text, kind, attr, value):
    exc = parse_road(text)
    assert isinstance(exc, kind)
    assert getattr(exc, attr) == pytest.approx(value)


@pytest.mark.parametrize("text, words", [
    ("hill:1", "unknown kind"),
    ("bump:height=0.05,speed=10", "length"),
    ("iso:Z,speed=20", "ISO 8608 class"),
    ("step:0.1,colour=red", "unknown setting"),
    ("step:5kg", "dimension"),
    ("iso:C,speed=20,seed=x", "whole number"),
])
def test_parse_road_errors_name_the_problem(text, words):
    with pytest.raises(SymvehError, match=words):
        parse_road(text)


def test_full_car_rear_corners_follow_the_front_ones_by_the_wheelbase():
    from symveh.analysis.roads import Bump, apply_excitation

    car = load_model("full_car")
    signals = apply_excitation(car, Bump(height=0.05, length=0.5, speed=10.0, start=1.0), car.defaults)
    t = np.array([1.025, 1.025 + (1.4 + 1.7) / 10.0])
    u = signals.value(t)
    fl, rl = car.input_index("r_fl"), car.input_index("r_rl")
    assert u[0, fl] == pytest.approx(0.05) and u[0, car.input_index("r_fr")] == pytest.approx(0.05)
    assert u[1, rl] == pytest.approx(0.05) and u[0, rl] == 0.0
