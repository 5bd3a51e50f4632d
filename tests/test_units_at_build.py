"""Unit strings are checked when a model is declared: pint syntax, the nearest valid spelling, pint only when needed."""

from __future__ import annotations

import subprocess
import sys

import pint
import pytest
import sympy as sp
from conftest import ROOT

from symveh import ModelSpec, t
from symveh.errors import ModelFileError
from symveh.loader import builtin_names, load_model
from symveh.units import KNOWN_UNIT_NAMES, unit_problem

UREG = pint.UnitRegistry()

#: What each name read without pint means, written from the SI definitions (not from symveh).
MEANING = {
    "kg": "kilogram", "g": "gram", "m": "meter", "mm": "millimeter", "cm": "centimeter", "km": "kilometer",
    "s": "second", "ms": "millisecond", "N": "newton", "kN": "kilonewton", "J": "joule", "W": "watt",
    "kW": "kilowatt", "Pa": "pascal", "kPa": "kilopascal", "MPa": "megapascal", "rad": "radian", "deg": "degree",
    "V": "volt", "A": "ampere", "Hz": "hertz", "dimensionless": "dimensionless",
}


def test_every_name_read_without_pint_is_the_pint_unit_it_looks_like():
    assert set(KNOWN_UNIT_NAMES) == set(MEANING)
    for name in KNOWN_UNIT_NAMES:
        assert str(UREG.parse_units(name)) == MEANING[name], name


def test_every_unit_of_every_shipped_model_parses_in_pint_and_passes():
    seen = set()
    for name in builtin_names():
        model = load_model(name)
        for group in (model.params, model.coordinates, model.inputs, model.states, model.outputs, model.aliases):
            seen.update(x.unit for x in group)
    assert len(seen) > 10
    for unit in seen:
        UREG.parse_units(unit)  # raises when pint cannot read it
        assert unit_problem(unit) is None, unit


#: typo -> the spelling offered, and the unit pint reads it as (the intended one, written here by hand)
TYPOS = {
    "Ns/m": ("N*s/m", "newton * second / meter"),
    "Nm/rad": ("N*m/rad", "meter * newton / radian"),
    "kgm^2": ("kg*m^2", "kilogram * meter ** 2"),
    "rad/s2": ("rad/s**2", "radian / second ** 2"),
    "hz": ("Hz", "hertz"),
    "Kg": ("kg", "kilogram"),
    "Newtons": ("newton", "newton"),
    "N.s/m": ("N*s/m", "newton * second / meter"),
    "kilo": ("kilogram", "kilogram"),
}


@pytest.mark.parametrize("typo", TYPOS)
def test_a_typo_gets_the_nearest_valid_spelling(typo):
    offered, meaning = TYPOS[typo]
    problem = unit_problem(typo)
    assert problem is not None and problem.endswith(f"did you mean {offered!r}?"), problem
    assert str(UREG.parse_units(offered)) == meaning


@pytest.mark.parametrize("unit", ["", "  ", "N/(m", "**2", "xyzzyq", 3.0])
def test_what_is_no_unit_at_all_is_refused_without_a_guess(unit):
    problem = unit_problem(unit)
    assert problem is not None and "did you mean" not in problem


def test_the_api_names_the_line_of_the_declaration():
    spec = ModelSpec("api", "A model built in Python")
    m = spec.param("m", 1.0, "kg", "mass")
    x = spec.coordinate("x", "m", "position")
    with pytest.raises(ModelFileError) as info:
        spec.param("c", 1.0, "Ns/m", "damper")
    line = sys._getframe().f_lineno - 1  # the spec.param line above
    assert info.value.file == __file__ and info.value.line == line
    assert str(info.value).endswith(f"line {line}: 'Ns/m' is not a unit; did you mean 'N*s/m'?")
    # through an element method (spec.damper adds to D): the caller's line, not symveh's
    with pytest.raises(ModelFileError) as info:
        spec.damper(m * sp.sign(x.diff(t)), x.diff(t))
    assert info.value.line == sys._getframe().f_lineno - 1 and "sign(...)" in str(info.value)


_PROBE = """
import sys
from symveh.loader import load_model
for name in ("smd", "quarter_car", "full_car"):
    load_model(name)
print("pint" in sys.modules)
from symveh import ModelSpec
ModelSpec("us", "US units").param("k", 1.0, "lbf/inch", "a rate in US units")
print("pint" in sys.modules)
"""


def test_shipped_models_are_checked_without_pint_and_other_units_with_it():
    proc = subprocess.run([sys.executable, "-c", _PROBE], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["False", "True"]
