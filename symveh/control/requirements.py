"""Requirements as data: an input, an output and a bound, parsed from one line of text.

Grammar: ``ROAD OUTPUT BOUND...`` with ``ROAD`` any ``--road`` text
(``step:0.1m``, ``bump:height=5cm,length=0.5,speed=10``, ``iso:C,speed=20``) and
the bounds

- ``peak:5mm``: the largest ``|y|`` at most 5 mm;
- ``band:5mm``: ``|y - y_final|`` within 5 mm over the whole response;
- ``band:5mm settle:5s``: ``y`` enters the band around its final value and stays
  in it from 5 s after the input starts at the latest (the value reported is the
  settling time);
- ``band:5mm after:2s``: ``|y - y_final|`` within 5 mm from 2 s after the start on;
- ``rms:1mm``: the root mean square of ``y`` over the simulated time.

``y_final`` is the output's steady value under the input's final value (zero for
a bump, a sine or a random road).  Values carry units (pint); a bare number is
in the output's SI unit (seconds for ``settle`` and ``after``).

Examples
--------
>>> req = parse_requirement("step:0.1m Y1 band:5mm settle:5s", {"Y1": "m"})
>>> req.kind, req.bound, req.band, req.unit
('settle', 5.0, 0.005, 's')
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from symveh.analysis.roads import Excitation, parse_road
from symveh.errors import SymvehError
from symveh.units import to_si

SYNTAX = ("ROAD OUTPUT BOUND, BOUND one of peak:5mm | band:5mm | band:5mm settle:5s | band:5mm after:2s | rms:1mm "
          "(ROAD as for --road: step:0.1m, bump:height=5cm,length=0.5,speed=10, ...)")


@dataclass(frozen=True)
class Requirement:
    """One requirement on one output under one input.

    Attributes
    ----------
    text : str
        The requirement as written.
    road : Excitation
        The input (a road step, bump, random road).
    output : str
        The output it bounds.
    kind : str
        ``peak``, ``band``, ``settle``, ``after`` or ``rms``.
    bound : float
        The limit on the value, SI (m for peak/band/after/rms, s for settle).
    unit : str
        The value's unit.
    band : float or None
        The band half-width for ``band``, ``settle`` and ``after``, SI.
    after : float or None
        The time after the input's start from which ``after`` holds, s.
    """

    text: str
    road: Excitation
    output: str
    kind: str
    bound: float
    unit: str
    band: float | None = None
    after: float | None = None

    def met(self, value: float | None) -> bool:
        """True when ``value`` (None: not measurable, e.g. never settled) meets the bound."""
        return value is not None and bool(np.isfinite(value)) and value <= self.bound

    def to_json(self, value: float | None) -> dict:
        """The contract's object: ``text``, ``met``, ``value``, ``bound``, ``unit``."""
        return {"text": self.text, "met": self.met(value), "value": None if value is None else float(value),
                "bound": self.bound, "unit": self.unit}


def _positive(text: str, value: str, unit: str, name: str) -> float:
    number = to_si(value, unit, name)
    if not (np.isfinite(number) and number > 0):
        raise SymvehError(f"requirement {text!r}: {name} {value!r} must be a positive number; give e.g. {name}:5mm.")
    return number


def parse_requirement(text: str, output_units: Mapping[str, str]) -> Requirement:
    """Parse ``ROAD OUTPUT BOUND...`` (see the module docstring).

    Parameters
    ----------
    text : str
        ``"step:0.1m Y1 band:5mm settle:5s"``.
    output_units : mapping of str to str
        The model's outputs and their SI units.

    Raises
    ------
    SymvehError
        For an unknown output, bound or malformed value, in one sentence.
    """
    parts = text.split()
    if len(parts) < 3:
        raise SymvehError(f"requirement {text!r} is incomplete; write {SYNTAX}.")
    road = parse_road(parts[0], "m")
    output = parts[1]
    if output not in output_units:
        raise SymvehError(f"requirement {text!r} names unknown output {output!r}; known outputs: "
                          f"{', '.join(output_units)}.")
    unit = output_units[output]
    bounds: dict[str, str] = {}
    for item in parts[2:]:
        key, sep, value = item.partition(":")
        if not sep or key not in ("peak", "band", "settle", "after", "rms") or key in bounds or not value:
            raise SymvehError(f"requirement {text!r}: {item!r} is not a bound (or is given twice); write {SYNTAX}.")
        bounds[key] = value
    keys = set(bounds)
    if keys in ({"peak"}, {"rms"}):
        key = next(iter(keys))
        return Requirement(text, road, output, key, _positive(text, bounds[key], unit, key), unit)
    if "band" in keys and keys <= {"band", "settle", "after"} and len(keys) <= 2:
        band = _positive(text, bounds["band"], unit, "band")
        if "settle" in keys:
            return Requirement(text, road, output, "settle", _positive(text, bounds["settle"], "s", "settle"), "s",
                               band=band)
        if "after" in keys:
            after = to_si(bounds["after"], "s", "after")
            if not (np.isfinite(after) and after >= 0):
                raise SymvehError(f"requirement {text!r}: after {bounds['after']!r} must be a time >= 0.")
            return Requirement(text, road, output, "after", band, unit, band=band, after=after)
        return Requirement(text, road, output, "band", band, unit, band=band)
    raise SymvehError(f"requirement {text!r} combines bounds {', '.join(sorted(keys))}, which do not go together; "
                      f"write {SYNTAX}.")
