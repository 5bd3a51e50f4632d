"""The Python API takes pint quantities and texts with units wherever it takes a parameter, speed or time.

Reference factors are the units' definitions: 1 lb = 0.45359237 kg, 1 mile = 1609.344 m,
1 inch = 0.0254 m, 1 lbf = 0.45359237 kg * 9.80665 m/s^2.
"""

from __future__ import annotations

import numpy as np
import pint
import pytest

from symveh.analysis.export import time_response_csv
from symveh.analysis.roads import Bump, Step
from symveh.analysis.simulate import simulate_linear
from symveh.errors import SymvehError
from symveh.handling.steady import steady_state
from symveh.handling.transient import step_steer
from symveh.loader import load_model
from symveh.units import value_to_si
from tests.conftest import ROOT

Q_ = pint.UnitRegistry().Quantity  # a registry of the user's own, not symveh's
LB, MPH, LBF_PER_INCH = 0.45359237, 1609.344 / 3600, 0.45359237 * 9.80665 / 0.0254


def test_one_conversion_takes_numbers_texts_quantities_and_sequences():
    assert value_to_si(Q_(500, "lb"), "kg", "m_s") == pytest.approx(500 * LB, rel=1e-15)
    assert value_to_si("60 mph", "m/s", "speed") == pytest.approx(60 * MPH, rel=1e-15)
    assert value_to_si("462 lbf/inch", "N/m", "k_s") == pytest.approx(462 * LBF_PER_INCH, rel=1e-15)
    assert np.allclose(value_to_si(["60 mph", Q_(10, "m/s"), 5], "m/s", "speed"), [60 * MPH, 10, 5])
    assert np.allclose(value_to_si(Q_(np.array([36.0, 72.0]), "km/h"), "m/s", "speed"), [10, 20])
    for wrong in (Q_(1, "s"), "1 s"):
        with pytest.raises(SymvehError, match=r"speed.*dimension"):
            value_to_si(wrong, "m/s", "speed")


def test_simulate_takes_units_for_parameters_road_and_times_and_gives_si_or_quantities():
    model = load_model("quarter_car", ROOT)
    si = simulate_linear(model, Bump(height=0.05, length=0.5, speed=10.0), 0.5, 1e-3,
                         params={"m_s": 500 * LB, "k_s": 462 * LBF_PER_INCH})
    road = Bump(height="5 cm", length=Q_(50, "cm"), speed="36 km/h")
    typed = simulate_linear(model, road, "500 ms", Q_(1, "ms"), params={"m_s": Q_(500, "lb"), "k_s": "462 lbf/inch"})
    assert np.allclose(typed.outputs, si.outputs, rtol=1e-12, atol=1e-12 * np.abs(si.outputs).max())
    z = typed.output("z_s", as_quantity=True)
    assert str(z.units) == "meter" and np.allclose(z.magnitude, si.output("z_s"))
    assert typed.output("body_acceleration", as_quantity=True).to("g0").magnitude.max() == pytest.approx(
        si.output("body_acceleration").max() / 9.80665)


def test_handling_takes_speeds_and_steer_with_units():
    model = load_model("bicycle", ROOT)
    sweep = steady_state(model, ["30 km/h", Q_(60, "mph")])
    assert [r.V for r in sweep.results] == pytest.approx([30 / 3.6, 60 * MPH], rel=1e-15)
    (run,) = step_steer(model, Q_(60, "mph"), delta="1 deg", t_end="0.5 s")
    assert run.V == pytest.approx(60 * MPH) and run.delta == pytest.approx(np.pi / 180)
    yaw = run.output("r", as_quantity=True)
    assert np.allclose(yaw.to("deg/s").magnitude, np.degrees(run.outputs["r"]))
    with pytest.raises(SymvehError, match="speed"):
        steady_state(model, Q_(3, "s"))


def test_csv_headers_carry_units():
    model = load_model("quarter_car", ROOT)
    header = time_response_csv(simulate_linear(model, Step(height=0.01), 0.01)).splitlines()[0].split(",")
    assert header[:2] == ["t [s]", "z_r [m]"] and "body_acceleration [m/s^2]" in header
    # Every header's unit is one pint reads back.
    ureg = pint.UnitRegistry()
    assert all(ureg.parse_units(h.split("[")[1].rstrip("]")) is not None for h in header)
