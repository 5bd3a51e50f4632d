"""Unit conversion at the edges (pint)."""

from __future__ import annotations

import math

import pytest

from symveh import SymvehError
from symveh.units import split_assignment, to_si
from symveh.verify.budget import run_bounded

# Exact definitions (NIST SP 811): pound, pound-force, inch, foot; slug = lbf s^2 / ft.
LB, LBF, INCH, FT = 0.45359237, 4.4482216152605, 0.0254, 0.3048
SLUG = LBF / FT


@pytest.mark.parametrize(
    ("text", "unit", "expected"),
    [
        ("500lb", "kg", 500 * LB),
        ("462 lbf/inch", "N/m", 462 * LBF / INCH),
        ("-630lbf/deg", "N/rad", -630 * LBF / math.radians(1)),
        ("88 ft/s", "m/s", 88 * FT),
        ("600 slug*ft**2", "kg*m**2", 600 * SLUG * FT**2),
        ("60 slug", "kg", 60 * SLUG),
        ("80 km/h", "m/s", 80 / 3.6),
        ("3 deg", "rad", math.radians(3)),
        ("1.5e3", "N/m", 1500.0),
        ("1.5", "kg", 1.5),
        ("-2e3", "N", -2000.0),
        ("500 lb", "kg", 500 * LB),
        ("60 mph", "m/s", 60 * 5280 * FT / 3600),
        ("1deg", "rad", math.pi / 180),
        ("5cm", "m", 0.05),
        ("2 (m/s)^2", "m**2/s**2", 2.0),
        ("+.5 kg m/s^2", "N", 0.5),
        ("20 \u00b5m", "m", 20e-6),
        ("3\u00b0", "rad", math.radians(3)),
    ],
)
def test_values_convert_to_si(text, unit, expected):
    assert math.isclose(to_si(text, unit, "p"), expected, rel_tol=1e-9)


@pytest.mark.parametrize(
    ("text", "unit", "message"),
    [
        ("", "kg", "empty"),
        ("5 furlongs_per_fortnight", "m/s", "does not know"),
        ("5 kg", "N/m", "dimension"),
        ("1e999", "kg", "not finite"),
        ("-630 lb/deg", "N/rad", "write lbf for pound-force"),
        ("kg", "kg", "not a number"),
        ("9**9**9 kg", "kg", "not arithmetic"),
        ("9**9**8 kg", "kg", "not arithmetic"),
        ("3 kg*2", "kg", "not arithmetic"),
        ("2*3", "kg", "not arithmetic"),
        ("3 m**2**3", "m**6", "power of a power"),
        ("5\u00b2", "kg", "not a digit here"),
        ("\u00b2", "kg", "not a digit here"),
        ("5 m\u00b2", "m**2", "not a digit here"),
        ("1e999999999", "kg", "not finite"),
        ("inf", "kg", "not a number"),
        ("nan kg", "kg", "not a number"),
        ("1e308 km", "m", "not finite in m"),
        ("3 lb*lbf", "kg", "dimension"),
        ("1 :4", "m/s", "':'"),
        ("3 (kg", "kg", "never closed"),
        ("1" * 101, "kg", "limit is 100"),
    ],
)
def test_bad_values_get_one_clear_error(text, unit, message):
    with pytest.raises(SymvehError, match=message) as err:
        run_bounded(lambda: to_si(text, unit, "p"), seconds=5)  # a regression fails here, it does not hang
    assert "\n" not in str(err.value)


@pytest.mark.parametrize("value", ["9**9**9 kg", "3 lb*lbf", "5\u00b2kg", "1e999999999 kg"])
def test_cli_set_refuses_hostile_values_with_one_line(cli, value):
    status, out, err = cli("modes", "quarter_car", "--set", f"m_s={value}")
    assert status == 2 and out == "" and err.count("\n") == 1 and "m_s" in err, (status, out, err)


def test_cli_road_values_are_number_and_unit_not_arithmetic(cli):
    status, out, err = cli("simulate", "quarter_car", "--road", "step:9**9**9 cm", "--t-end", "1")
    assert status == 2 and out == "" and err.count("\n") == 1 and "not arithmetic" in err, (status, out, err)


def test_split_assignment():
    assert split_assignment("k_s=462 lbf/inch") == ("k_s", "462 lbf/inch")
    with pytest.raises(SymvehError, match="NAME=VALUE"):
        split_assignment("k_s")
