"""The .tir reader: sections, comments, quoted strings, [UNITS], unknown keys, malformed lines; the sample file."""

from __future__ import annotations

import math
import tomllib

import pytest
from conftest import ROOT

from symveh.elements.tyres import FialaTyre
from symveh.errors import SymvehError
from symveh.tir import SAMPLE_TIR, parse_tir, read_tir

SAMPLE = """$ header comment
[MDI_HEADER]
FILE_TYPE = 'tir'
[UNITS]
LENGTH = 'meter'   $ not the default mm
ANGLE  = 'radians'
FORCE  = 'kilonewton'
[MODEL]
PROPERTY_FILE_FORMAT = 'FIALA'
[DIMENSION]
WIDTH = 0.2
[PARAMETER]
CALPHA = 50.0      $ kN/rad
VERTICAL_STIFFNESS = 300.0   $ kN/m
NOTE = 'a $ inside quotes'
MYSTERY = 7.5
"""


def test_the_sample_file_holds_reference_r10_in_si():
    tir = read_tir(SAMPLE_TIR)
    assert tir.file_format == "FIALA"
    assert tir.units["LENGTH"] == "mm" and tir.units["ANGLE"] == "degrees"
    assert tir.value("CALPHA") == pytest.approx(800.0 * 180.0 / math.pi, rel=1e-14)
    assert tir.value("UNLOADED_RADIUS") == pytest.approx(0.326)
    assert tir.value("WIDTH") == pytest.approx(0.245)
    assert tir.value("VERTICAL_STIFFNESS") == pytest.approx(310.0e3)   # N/mm -> N/m
    assert tir.value("VERTICAL_DAMPING") == pytest.approx(3.1e3)
    assert (tir.value("UMIN"), tir.value("UMAX"), tir.value("ASPECT_RATIO")) == (0.9, 1.0, 0.35)
    assert tir.unknown == []
    tyre = FialaTyre.from_tir(tir)
    assert (tyre.calpha, tyre.umax, tyre.umin, tyre.width) == (tir.value("CALPHA"), 1.0, 0.9, pytest.approx(0.245))


def test_units_block_is_honoured_and_unknown_keys_are_kept_and_reported():
    tir = parse_tir(SAMPLE)
    assert tir.value("CALPHA") == pytest.approx(50e3)          # kN/rad -> N/rad
    assert tir.value("VERTICAL_STIFFNESS") == pytest.approx(300e3)
    assert tir.value("WIDTH") == pytest.approx(0.2)
    assert tir.sections["PARAMETER"]["NOTE"] == "a $ inside quotes"
    assert tir.unknown == ["PARAMETER.MYSTERY"] and tir.sections["PARAMETER"]["MYSTERY"] == 7.5


@pytest.mark.parametrize(("text", "line", "what"), [
    ("[UNITS]\nLENGTH = 'mm'\n[PARAMETER]\nCALPHA 800\n", 4, "KEY = value"),
    ("[PARAMETER]\nCALPHA = 'open\n", 2, "not closed"),
    ("[PARAMETER]\nCALPHA = eight\n", 2, "neither a number"),
    ("CALPHA = 800\n", 1, "before any \\[SECTION\\]"),
    ("[PARAMETER\n", 1, "not a section header"),
    ("[PARAMETER]\nUMAX = 1\nUMAX = 2\n", 3, "twice"),
])
def test_a_malformed_file_names_the_line(text, line, what):
    with pytest.raises(SymvehError, match=f"line {line}:.*{what}"):
        parse_tir(text, "bad.tir")


def test_unknown_unit_and_missing_key_are_clear_errors(tmp_path):
    with pytest.raises(SymvehError, match="LENGTH = 'furlong' is not a known unit"):
        parse_tir("[UNITS]\nLENGTH = 'furlong'\n")
    with pytest.raises(SymvehError, match="has no CALPHA"):
        parse_tir("[PARAMETER]\nUMAX = 1\n").value("CALPHA")
    with pytest.raises(SymvehError, match="cannot read"):
        read_tir(tmp_path / "missing.tir")


def test_the_sample_file_is_package_data():
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    assert "data/*.tir" in config["package-data"]["symveh"]
    assert "symveh.elements" in config["packages"]
    assert SAMPLE_TIR.is_file() and SAMPLE_TIR.parent.parent == ROOT / "symveh"
