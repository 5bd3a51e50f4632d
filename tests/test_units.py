"""Unit conversion at the edges (pint)."""

from __future__ import annotations

import math

import pytest

from symveh import SymvehError
from symveh.units import split_assignment, to_si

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
    ],
)
def test_bad_values_get_one_clear_error(text, unit, message):
    with pytest.raises(SymvehError, match=message):
        to_si(text, unit, "p")


def test_split_assignment():
    assert split_assignment("k_s=462 lbf/inch") == ("k_s", "462 lbf/inch")
    with pytest.raises(SymvehError, match="NAME=VALUE"):
        split_assignment("k_s")
