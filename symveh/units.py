"""Units at the edges: parse ``NAME=VALUE [UNIT]`` and convert to SI with pint.

Everything inside symveh is SI (radians for angles).  Values typed by people
may carry any unit pint knows: ``500lb``, ``462 lbf/inch``, ``-630lbf/deg``,
``600 slug*ft**2``.  A bare number is taken as already in the parameter's SI
unit.  pint parses with its own tokenizer; nothing here evaluates text as
Python.
"""

from __future__ import annotations

import math
import re
from functools import lru_cache

from symveh.errors import SymvehError

_LEADING_NUMBER = re.compile(r"^\s*[-+]?(\d|\.\d)")
_NUMBER = re.compile(r"^\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\s*$")


@lru_cache(maxsize=1)
def registry():
    """The shared pint registry (built on first use: it takes a few tenths of a second)."""
    import pint

    return pint.UnitRegistry()


def to_si(text: str, unit: str, name: str) -> float:
    """Convert a typed value to the SI unit ``unit`` of parameter ``name``.

    Parameters
    ----------
    text : str
        ``"500lb"``, ``"462 lbf/inch"`` or a bare number.
    unit : str
        The target SI unit in pint syntax.
    name : str
        Parameter name, for error messages.

    Returns
    -------
    float
        The value in ``unit``.

    Raises
    ------
    SymvehError
        For a malformed value, an unknown unit or a unit of the wrong dimension.
    """
    text = text.strip()
    if not text:
        raise SymvehError(f"value for {name} is empty; write {name}=NUMBER[UNIT], e.g. {name}=1.5 {unit}.")
    if not _LEADING_NUMBER.match(text):
        raise SymvehError(f"value {text!r} for {name} is not a number with an optional unit; write e.g. 1.5 {unit}.")
    if _NUMBER.match(text):
        value = float(text)
    else:
        import pint

        ureg = registry()
        try:
            quantity = ureg.Quantity(text)
        except (pint.errors.UndefinedUnitError, pint.errors.DefinitionSyntaxError) as exc:
            raise SymvehError(f"value {text!r} for {name} has a unit pint does not know ({exc}); use e.g. {unit}.") from None
        except Exception:
            raise SymvehError(f"value {text!r} for {name} is not a number with an optional unit; write e.g. 1.5 {unit}.") from None
        if not isinstance(quantity, ureg.Quantity) or not isinstance(quantity.magnitude, (int, float)):
            raise SymvehError(f"value {text!r} for {name} is not a number with an optional unit; write e.g. 1.5 {unit}.")
        target = ureg.Quantity(1.0, unit)
        if quantity.dimensionality != target.dimensionality:
            hint = ""
            if re.search(r"\blbs?\b", text) and ureg.Quantity(text.replace("lb", "lbf")).dimensionality == target.dimensionality:
                hint = " (lb is pound-mass; write lbf for pound-force)"
            raise SymvehError(
                f"unit of {text!r} for {name} has dimension {quantity.dimensionality}, "
                f"but {name} is in {unit} ({target.dimensionality}){hint}; give a value in a unit of that dimension."
            )
        value = float(quantity.to(unit).magnitude)
    if not math.isfinite(value):
        raise SymvehError(f"value {text!r} for {name} is not finite; give a finite number.")
    return value


def split_assignment(text: str) -> tuple[str, str]:
    """Split ``"NAME=VALUE"`` into its two sides, or raise a clear error."""
    name, sep, value = text.partition("=")
    if not sep or not name.strip():
        raise SymvehError(f"--set {text!r} is malformed; write NAME=VALUE, e.g. m_s=500lb.")
    return name.strip(), value
