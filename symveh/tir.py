"""Reader for ADAMS tyre property files (``.tir``, TYR902 style), values converted to SI.

The format: ``[SECTION]`` headers, ``KEY = value`` lines, ``$`` starting a
comment (anywhere outside a quoted string), values that are numbers or quoted
strings (``'mm'``), and table lines inside ``{...}``-headed blocks, which are
kept as text.  The ``[UNITS]`` block says what the numbers are in (``LENGTH``,
``FORCE``, ``ANGLE``, ``MASS``, ``TIME``); every key whose dimension is known
(:data:`DIMENSIONS`) is converted to SI from those units, so
``CALPHA = 800`` with ``ANGLE = 'degrees'`` becomes 45836.6 N/rad.  Keys not
in :data:`DIMENSIONS` are kept unconverted and listed in
:attr:`TirFile.unknown`.  A malformed line raises :class:`SymvehError` naming
the file and line number.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

from symveh.errors import SymvehError

#: Unit names of the [UNITS] block -> SI factor, per base quantity.
UNIT_FACTORS: dict[str, dict[str, float]] = {
    "LENGTH": {"mm": 1e-3, "millimeter": 1e-3, "cm": 1e-2, "centimeter": 1e-2, "m": 1.0, "meter": 1.0,
               "km": 1e3, "inch": 0.0254, "in": 0.0254, "foot": 0.3048, "ft": 0.3048},
    "FORCE": {"newton": 1.0, "n": 1.0, "kilonewton": 1e3, "kn": 1e3, "pound_force": 4.4482216152605,
              "lbf": 4.4482216152605, "kilogram_force": 9.80665, "kgf": 9.80665},
    "ANGLE": {"degrees": math.pi / 180, "degree": math.pi / 180, "deg": math.pi / 180, "radians": 1.0,
              "radian": 1.0, "rad": 1.0},
    "MASS": {"kg": 1.0, "kilogram": 1.0, "gram": 1e-3, "g": 1e-3, "tonne": 1e3, "pound_mass": 0.45359237,
             "lbm": 0.45359237, "slug": 14.5939029},
    "TIME": {"sec": 1.0, "second": 1.0, "s": 1.0, "millisecond": 1e-3, "ms": 1e-3, "min": 60.0, "minute": 60.0},
}

#: Default units of an ADAMS property file without a [UNITS] block.
DEFAULT_UNITS = {"LENGTH": "mm", "FORCE": "newton", "ANGLE": "degrees", "MASS": "kg", "TIME": "sec"}

#: Known keys -> their dimension as exponents of (LENGTH, FORCE, ANGLE, MASS, TIME).
DIMENSIONS: dict[str, tuple[int, int, int, int, int]] = {
    "UNLOADED_RADIUS": (1, 0, 0, 0, 0),
    "WIDTH": (1, 0, 0, 0, 0),
    "ASPECT_RATIO": (0, 0, 0, 0, 0),
    "VERTICAL_STIFFNESS": (-1, 1, 0, 0, 0),
    "VERTICAL_DAMPING": (-1, 1, 0, 0, 1),
    "ROLLING_RESISTANCE": (0, 0, 0, 0, 0),
    "CSLIP": (0, 1, 0, 0, 0),
    "CALPHA": (0, 1, -1, 0, 0),
    "CGAMMA": (0, 1, -1, 0, 0),
    "UMIN": (0, 0, 0, 0, 0),
    "UMAX": (0, 0, 0, 0, 0),
    "RELAX_LENGTH_X": (1, 0, 0, 0, 0),
    "RELAX_LENGTH_Y": (1, 0, 0, 0, 0),
    "FILE_VERSION": (0, 0, 0, 0, 0),
}

#: Sections whose keys are text or bookkeeping, not tyre parameters (never reported as unknown).
TEXT_SECTIONS = ("MDI_HEADER", "UNITS", "MODEL")

_BASES = ("LENGTH", "FORCE", "ANGLE", "MASS", "TIME")
_SECTION = re.compile(r"^\[\s*([A-Za-z0-9_]+)\s*\]$")
_ASSIGN = re.compile(r"^([A-Za-z][A-Za-z0-9_]*)\s*=\s*(.*)$")


@dataclass
class TirFile:
    """A parsed property file.

    Attributes
    ----------
    path : str
        Where it was read from (``"<text>"`` for a string).
    sections : dict
        Section -> key -> value as written (float, or str for a quoted string).
    units : dict
        The [UNITS] block (base quantity -> unit name), defaults filled in.
    si : dict
        Key -> SI value, for every numeric key of a known dimension.
    unknown : list of str
        ``SECTION.KEY`` of numeric keys whose dimension is unknown, kept unconverted.
    tables : dict
        Section -> the raw table lines of a ``{...}`` block.
    """

    path: str
    sections: dict[str, dict[str, float | str]] = field(default_factory=dict)
    units: dict[str, str] = field(default_factory=dict)
    si: dict[str, float] = field(default_factory=dict)
    unknown: list[str] = field(default_factory=list)
    tables: dict[str, list[str]] = field(default_factory=dict)

    def value(self, key: str, default: float | None = None) -> float:
        """The SI value of ``key``; ``default`` when it is absent (or an error naming the file)."""
        if key in self.si:
            return self.si[key]
        if default is not None:
            return default
        raise SymvehError(f"tyre property file {self.path} has no {key}; add it (e.g. in [PARAMETER]).")

    @property
    def file_format(self) -> str | None:
        """``PROPERTY_FILE_FORMAT`` of [MODEL] (``'FIALA'``), if given."""
        value = self.sections.get("MODEL", {}).get("PROPERTY_FILE_FORMAT")
        return value if isinstance(value, str) else None


def _strip_comment(line: str) -> str:
    """The line without a ``$`` comment (a ``$`` inside quotes is text)."""
    quoted = False
    for i, ch in enumerate(line):
        if ch == "'":
            quoted = not quoted
        elif ch == "$" and not quoted:
            return line[:i]
    return line


def _value(text: str, where: str) -> float | str:
    text = text.strip()
    if len(text) >= 2 and text[0] == text[-1] == "'":
        return text[1:-1]
    if text.startswith("'"):
        raise SymvehError(f"{where}: the quoted string {text} is not closed; end it with a quote (').")
    try:
        value = float(text)
    except ValueError:
        raise SymvehError(f"{where}: value {text!r} is neither a number nor a quoted string; "
                          "write a number or put text in single quotes.") from None
    if not math.isfinite(value):
        raise SymvehError(f"{where}: value {text!r} is not finite; give a finite number.")
    return value


def _factor(dims: tuple[int, ...], units: dict[str, str]) -> float:
    factor = 1.0
    for base, power in zip(_BASES, dims):
        if power:
            factor *= UNIT_FACTORS[base][units[base].lower()] ** power
    return factor


def parse_tir(text: str, path: str = "<text>") -> TirFile:
    """Parse the text of a property file (see the module docstring).

    Parameters
    ----------
    text : str
        The file's contents.
    path : str
        Its name, for messages.

    Returns
    -------
    TirFile

    Raises
    ------
    SymvehError
        On a malformed line (naming its number), an unknown unit, or a key given twice in a section.
    """
    tir = TirFile(path=path)
    section: str | None = None
    in_table = False
    for number, raw in enumerate(text.splitlines(), start=1):
        where = f"{path} line {number}"
        line = _strip_comment(raw).strip()
        if not line:
            continue
        match = _SECTION.match(line)
        if match:
            section, in_table = match.group(1).upper(), False
            tir.sections.setdefault(section, {})
            continue
        if line.startswith("["):
            raise SymvehError(f"{where}: {line!r} is not a section header; write it as [NAME].")
        if section is None:
            raise SymvehError(f"{where}: {line!r} comes before any [SECTION]; start the file with a section header.")
        if line.startswith("{"):
            in_table = True
            tir.tables.setdefault(section, []).append(line)
            continue
        match = _ASSIGN.match(line)
        if match and not in_table:
            key, value = match.group(1).upper(), _value(match.group(2), where)
            if key in tir.sections[section]:
                raise SymvehError(f"{where}: {key} is given twice in [{section}]; keep one.")
            tir.sections[section][key] = value
            continue
        if in_table and re.fullmatch(r"[-+0-9.eE\s]+", line):
            tir.tables[section].append(line)
            continue
        raise SymvehError(f"{where}: {line!r} is not 'KEY = value', a [SECTION] or a $ comment; fix or remove it.")
    units = {**DEFAULT_UNITS, **{k: str(v) for k, v in tir.sections.get("UNITS", {}).items() if k in _BASES}}
    for base, unit in units.items():
        if unit.lower() not in UNIT_FACTORS[base]:
            raise SymvehError(f"{path}: [UNITS] {base} = '{unit}' is not a known unit; use one of "
                              f"{', '.join(sorted(UNIT_FACTORS[base]))}.")
    tir.units = units
    for name, entries in tir.sections.items():
        for key, value in entries.items():
            if not isinstance(value, float):
                continue
            if key in DIMENSIONS:
                tir.si[key] = value * _factor(DIMENSIONS[key], units)
            elif name not in TEXT_SECTIONS:
                tir.unknown.append(f"{name}.{key}")
    return tir


def read_tir(path: str | Path) -> TirFile:
    """Read and parse a property file (:func:`parse_tir`); a missing or unreadable file is a SymvehError."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8", errors="strict")
    except (OSError, UnicodeDecodeError) as exc:
        raise SymvehError(f"cannot read tyre property file {path}: {exc}; give a readable UTF-8 .tir file.") from None
    return parse_tir(text, str(path))


#: The sample Fiala property file shipped with the package (REFERENCE R10's values).
SAMPLE_TIR = Path(__file__).resolve().parent / "data" / "fiala_r10.tir"

__all__ = ["DEFAULT_UNITS", "DIMENSIONS", "SAMPLE_TIR", "UNIT_FACTORS", "TirFile", "parse_tir", "read_tir"]
