"""Units at the edges: parse ``NAME=VALUE [UNIT]`` and convert to SI with pint.

Everything inside symveh is SI (radians for angles).  Values typed by people
may carry any unit pint knows: ``500lb``, ``462 lbf/inch``, ``-630lbf/deg``,
``600 slug*ft**2``, ``60 mph``, ``1deg``.  A bare number is taken as already in
the parameter's SI unit.

A value is read as one number literal followed by a unit, never as
arithmetic: the number is parsed by :func:`float`, and the unit part, checked
first against a small grammar (names, which may start with ``µ`` or ``°``, joined by
``*``, ``/``, spaces and parentheses, each optionally raised to a power of at most two digits with
``**`` or ``^``), goes to pint's unit parser only.  So ``9**9**9 kg`` or
``2*3 kg`` is refused in microseconds instead of being evaluated.  Non-finite
numbers, non-ASCII digits (``²``) and a unit of the wrong dimension are
refused with one sentence.
"""

from __future__ import annotations

import math
import re
from functools import lru_cache
from typing import TYPE_CHECKING

from symveh.errors import SymvehError

if TYPE_CHECKING:  # both are imported when a value needs them
    import numpy as np
    import pint

#: Longest value accepted, in characters.
MAX_VALUE_LENGTH = 100

_VALUE = re.compile(r"^([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*)$")
_UNIT_TOKEN = re.compile(
    r"(?P<space>\s+)|(?P<name>[A-Za-z_\u00b5\u03bc\u00b0][A-Za-z_0-9]*)|(?P<power>(?:\*\*|\^)\s*[-+]?\d{1,2}(?:\.\d+)?(?![\d.]))"
    r"|(?P<op>[*/()])"
)


@lru_cache(maxsize=1)
def registry():
    """The shared pint registry (built on first use: it takes a few tenths of a second)."""
    import pint

    return pint.UnitRegistry()


def _malformed(text: str, name: str, unit: str, why: str = "") -> SymvehError:
    why = f" ({why})" if why else ""
    return SymvehError(f"value {text!r} for {name} is not a number with an optional unit{why}; "
                       f"write e.g. 1.5 {unit}.")


def _check_unit(unit_text: str, text: str, name: str, unit: str) -> None:
    """Refuse a unit part outside the grammar (names, ``* / ( )``, small powers) with one sentence."""
    pos, depth, last = 0, 0, ""
    while pos < len(unit_text):
        m = _UNIT_TOKEN.match(unit_text, pos)
        if m is None:
            ch = unit_text[pos]
            if ch.isdigit() and not ch.isascii():
                why = f"{ch!r} is not a digit here; write the number in 0-9 and a unit power as **2"
            elif ch.isdigit() or ch in "*^+-.":
                why = "the unit part may hold names, '*', '/', parentheses and powers like **2, not arithmetic"
            else:
                why = f"character {ch!r} is not allowed in a unit"
            raise _malformed(text, name, unit, why)
        kind = m.lastgroup
        pos = m.end()
        if kind == "space":
            continue
        if kind == "power" and last not in ("name", ")"):
            raise _malformed(text, name, unit, "the unit part may hold names, '*', '/', parentheses and powers "
                                               "of a unit like **2, not arithmetic on numbers")
        if kind == "power" and re.match(r"\s*(\*\*|\^)", unit_text[pos:]):
            raise _malformed(text, name, unit, "a power of a power is not allowed")
        value = m.group()
        depth += value == "("
        depth -= value == ")"
        if depth < 0 or depth > 5:
            raise _malformed(text, name, unit, "unbalanced or too deeply nested parentheses")
        last = ")" if value == ")" else kind
    if depth:
        raise _malformed(text, name, unit, "a '(' is never closed")


def to_si(text: str, unit: str, name: str) -> float:
    """Convert a typed value to the SI unit ``unit`` of parameter ``name``.

    Parameters
    ----------
    text : str
        ``"500lb"``, ``"462 lbf/inch"``, ``"-2e3"``: one number literal and an
        optional unit (never arithmetic).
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
        For a malformed or non-finite value, an unknown unit or a unit of the
        wrong dimension.
    """
    text = text.strip()
    if not text:
        raise SymvehError(f"value for {name} is empty; write {name}=NUMBER[UNIT], e.g. {name}=1.5 {unit}.")
    if len(text) > MAX_VALUE_LENGTH:
        raise SymvehError(f"value for {name} is {len(text)} characters long; the limit is {MAX_VALUE_LENGTH}.")
    m = _VALUE.match(text)
    if m is None:
        bad = next((ch for ch in text if ch.isdigit() and not ch.isascii()), None)
        raise _malformed(text, name, unit, f"{bad!r} is not a digit here; write it with 0-9" if bad else "")
    number, unit_text = m.group(1), m.group(2).strip()
    value = float(number)
    if not math.isfinite(value):
        raise SymvehError(f"value {text!r} for {name} is not finite; give a finite number.")
    if not unit_text:
        return value
    _check_unit(unit_text, text, name, unit)
    import pint

    ureg = registry()
    try:
        parsed = ureg.parse_units(unit_text)
    except pint.errors.UndefinedUnitError as exc:
        raise SymvehError(f"value {text!r} for {name} has a unit pint does not know ({exc}); use e.g. {unit}.") from None
    except Exception:
        raise _malformed(text, name, unit) from None
    target = ureg.Quantity(1.0, unit)
    quantity = ureg.Quantity(value, parsed)
    if quantity.dimensionality != target.dimensionality:
        raise SymvehError(
            f"unit of {text!r} for {name} has dimension {quantity.dimensionality}, "
            f"but {name} is in {unit} ({target.dimensionality}){_pound_hint(ureg, unit_text, target)}; "
            "give a value in a unit of that dimension."
        )
    try:
        value = float(quantity.to(unit).magnitude)
    except (OverflowError, pint.errors.PintError):
        value = math.inf
    if not math.isfinite(value):
        raise SymvehError(f"value {text!r} for {name} is not finite in {unit}; give a smaller number.")
    return value


def _pound_hint(ureg, unit_text: str, target) -> str:
    """A hint when ``lb`` (pound-mass) was meant as pound-force."""
    if not re.search(r"\blbs?\b", unit_text):
        return ""
    try:
        force = ureg.parse_units(re.sub(r"\blbs?\b", "lbf", unit_text))
    except Exception:
        return ""
    if ureg.Quantity(1.0, force).dimensionality == target.dimensionality:
        return " (lb is pound-mass; write lbf for pound-force)"
    return ""


def split_assignment(text: str) -> tuple[str, str]:
    """Split ``"NAME=VALUE"`` into its two sides, or raise a clear error."""
    name, sep, value = text.partition("=")
    if not sep or not name.strip():
        raise SymvehError(f"--set {text!r} is malformed; write NAME=VALUE, e.g. m_s=500lb.")
    return name.strip(), value


# --------------------------------------------------------------------------- values of any kind, for the API


def is_quantity(value: object) -> bool:
    """Whether ``value`` is a pint Quantity (of any registry); pint is imported only when it may be one."""
    if not type(value).__module__.startswith("pint"):
        return False
    import pint

    return isinstance(value, pint.Quantity)


def value_to_si(value: object, unit: str, name: str) -> float | np.ndarray:
    """A value given in any of the API's kinds, as SI in ``unit``: the one conversion every entry point uses.

    Parameters
    ----------
    value : float, int, str, pint.Quantity, array-like
        A number (taken as already in ``unit``), a text with a unit as the
        command line takes it (``"60 mph"``, ``"462 lbf/inch"``), a pint
        Quantity of any registry (``Q_(500, "lb")``), or a sequence or array
        of any of these (a batch, a list of speeds).
    unit : str
        The SI unit wanted, in pint syntax (``"m/s"``, ``"N/m"``, ``"rad"``).
    name : str
        What the value is, for the message (``"speed"``, ``"k_s"``).

    Returns
    -------
    float or numpy.ndarray
        A float for one value, a float array (same shape) for several.

    Raises
    ------
    SymvehError
        A value that is not a number, a malformed text, or a unit of another
        dimension than ``unit`` (one sentence naming ``name`` and the unit).

    Examples
    --------
    >>> round(value_to_si("60 mph", "m/s", "speed"), 4)
    26.8224
    >>> value_to_si(2.5, "m", "a")
    2.5
    """
    import numpy as np

    if isinstance(value, int | float | np.number):  # the common case, first
        return float(value)
    if isinstance(value, str):
        return to_si(value, unit, name)
    if is_quantity(value):
        import pint

        try:
            magnitude = value.to(unit).magnitude
        except pint.errors.DimensionalityError:
            raise SymvehError(f"the quantity {value} for {name} has dimension {value.dimensionality}, but {name} is "
                              f"in {unit}; give a value in a unit of that dimension.") from None
        except pint.errors.UndefinedUnitError:  # a unit the quantity's own registry does not know
            raise SymvehError(f"the quantity {value} for {name} cannot be converted to {unit} in its registry; "
                              f"give a number in {unit} or a text with a unit.") from None
        return value_to_si(np.asarray(magnitude, dtype=float) if np.ndim(magnitude) else float(magnitude), unit, name)
    if isinstance(value, list | tuple) and any(isinstance(v, str) or is_quantity(v) for v in value):
        return np.array([value_to_si(v, unit, name) for v in value], dtype=float)
    try:
        array = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise SymvehError(f"{name} {value!r} is not a number, an array of numbers, a text with a unit or a pint "
                          f"quantity; give e.g. 1.5 (in {unit}) or '1.5 {unit}'.") from None
    return float(array) if array.ndim == 0 else array


def as_quantity(value: object, unit: str) -> pint.Quantity:
    """``value`` (SI numbers in ``unit``) as a pint Quantity of symveh's registry (:func:`registry`).

    The results' ``as_quantity=True`` option goes through here; ``unit`` is
    the SI unit the number is in (a blank unit gives a dimensionless quantity).
    """
    return registry().Quantity(value, unit or "")


def header_unit(unit: str) -> str:
    """A pint-syntax unit as a CSV header writes it: ``m/s**2`` -> ``m/s^2`` (pint reads both back)."""
    return unit.replace("**", "^")


def split_header(text: str) -> tuple[str, str]:
    """``"z_s [m]"`` -> ``("z_s", "m")``; a header without brackets has an empty unit."""
    m = re.fullmatch(r"\s*([^\[\]]*?)\s*(?:\[([^\[\]]*)\])?\s*", text)
    if m is None:
        raise SymvehError(f"column header {text!r} is not NAME or NAME [UNIT]; write e.g. z [m].")
    return m.group(1), (m.group(2) or "").strip()


def unit_factor(unit_text: str, unit: str, name: str) -> float:
    """The factor taking a value in ``unit_text`` to SI ``unit`` (``"mm"`` -> ``"m"``: 0.001), dimension checked."""
    return to_si(f"1 {unit_text}", unit, name) if unit_text else 1.0


def value_to_base_si(value: object, name: str) -> float | np.ndarray:
    """A number, a text with a unit or a pint Quantity in SI base units, whatever its dimension.

    For values whose unit is the driven signal's (a road's height in m, a
    force's amplitude in N, a steer angle in rad): ``"5 cm"`` -> 0.05,
    ``"2 deg"`` -> 0.0349, ``"1 kN"`` -> 1000.0.  A number is returned as it is.
    The text follows the grammar of :func:`to_si` (a number literal and a unit, never arithmetic).
    """
    if isinstance(value, str):
        m = _VALUE.match(value.strip())
        if m is not None and m.group(2).strip():
            _check_unit(m.group(2).strip(), value, name, "SI units")
            try:
                value = registry().Quantity(float(m.group(1)), registry().parse_units(m.group(2).strip()))
            except Exception:
                raise _malformed(value, name, "SI units") from None
    if is_quantity(value):
        base = value.to_base_units()
        return value_to_si(base.magnitude, "", name) if base.dimensionless else value_to_si(base, str(base.units), name)
    return value_to_si(value, "", name)


def as_quantity_if(value: object, unit: str, wanted: bool) -> object:
    """``value`` as it is (SI numbers), or as a pint Quantity in ``unit`` when ``wanted``: the results' option."""
    return as_quantity(value, unit) if wanted else value


# --------------------------------------------------------------------------- unit strings of a model file

#: Unit names a model file's unit string may use without waking pint (checking a shipped model's
#: units then costs microseconds, not pint's half second); tests/test_units_at_build.py proves pint
#: reads each one as the unit it looks like.  Any other name goes to pint.
KNOWN_UNIT_NAMES = frozenset({
    "kg", "g", "m", "mm", "cm", "km", "s", "ms", "N", "kN", "J", "W", "kW", "Pa", "kPa", "MPa",
    "rad", "deg", "V", "A", "Hz", "dimensionless",
})

#: The SI names a run-together spelling is split into (``Ns`` -> ``N*s``): those the shipped models use, and a few more.
_JOINABLE = ("kg", "N", "m", "s", "rad", "V", "W", "A", "J", "Pa", "Hz")

#: Names pint reads as something other than what they look like in a vehicle model, with what was meant.
_TRAPS = {"Nm": "N*m", "Nms": "N*m*s", "kgm": "kg*m"}

_LEADING_ONE = re.compile(r"^\s*1\s*(?=/|$)")


def unit_problem(unit: str) -> str | None:
    """Why ``unit`` is not a unit in pint syntax, as the part of a sentence after the file and line; None when it is one.

    Parameters
    ----------
    unit : str
        A unit string from a model file (``"N*s/m"``, ``"1/m"``, ``"rad/s**2"``).

    Returns
    -------
    str or None
        ``"'Ns/m' is not a unit; did you mean 'N*s/m'?"`` or None.

    Examples
    --------
    >>> unit_problem("N*s/m") is None
    True
    >>> unit_problem("Ns/m")
    "'Ns/m' is not a unit; did you mean 'N*s/m'?"
    """
    if not isinstance(unit, str):
        return f"the unit {unit!r} is not a text; write it in pint syntax, e.g. 'N*s/m'"
    if not unit.strip():
        return "the unit is empty; write the SI unit in pint syntax, e.g. 'N*s/m' (or '1' when it has none)"
    names = _unit_names(unit)
    if names is None:
        dotted = re.sub(r"(?<=[A-Za-z])\s*[.\u00b7\u22c5]\s*(?=[A-Za-z])", "*", unit)  # N.s/m, N·s/m
        if dotted != unit and unit_problem(dotted) is None:
            return f"{unit!r} is not a unit; did you mean {dotted!r}?"
        return f"{unit!r} is not a unit in pint syntax (names joined by '*', '/', parentheses and powers like **2); " \
               "write it e.g. 'N*s/m'"
    if all(name in KNOWN_UNIT_NAMES for name in names):
        return None
    bad = [name for name in names if name in _TRAPS or not _defined(name)]
    if not bad:
        try:
            registry().parse_units(unit)
        except Exception:  # pint's parser refuses what the grammar let through: say so plainly
            return f"{unit!r} is not a unit in pint syntax; write it e.g. 'N*s/m'"
        return None
    fix = _respelled(unit, bad)
    what = f"{bad[0]!r} is a prefix, not a unit" if _is_prefix(bad[0]) and unit.strip() == bad[0] else \
        f"{unit!r} is not a unit"
    if bad[0] in _TRAPS and _defined(bad[0]):
        what = f"{unit!r} reads as {registry().parse_units(bad[0])} in pint"
    return f"{what}; did you mean {fix!r}?" if fix else f"{what}; write it in pint syntax, e.g. 'N*s/m'"


def _unit_names(unit: str) -> list[str] | None:
    """The names in a unit string when it follows the grammar of :func:`to_si`'s unit part, else None."""
    text = _LEADING_ONE.sub("", unit, count=1)
    names, pos, last, depth = [], 0, "", 0
    while pos < len(text):
        m = _UNIT_TOKEN.match(text, pos)
        if m is None or (m.lastgroup == "power" and last not in ("name", ")")):
            return None
        pos = m.end()
        depth += (m.group() == "(") - (m.group() == ")")
        if depth < 0:
            return None
        if m.lastgroup == "name":
            names.append(m.group())
        if m.lastgroup != "space":
            last = ")" if m.group() == ")" else m.lastgroup
    return names if depth == 0 else None


def _defined(name: str) -> bool:
    import pint

    try:
        registry().parse_units(name)
    except pint.errors.UndefinedUnitError:
        return False
    except Exception:
        return False
    return True


def _is_prefix(name: str) -> bool:
    prefixes = getattr(registry(), "_prefixes", {})
    return bool(name) and name in prefixes


def _respelled(unit: str, bad: list[str]) -> str | None:
    """``unit`` with each bad name replaced by its nearest valid spelling, when the result is a unit."""
    fixed = unit
    for name in dict.fromkeys(bad):
        nearest = _nearest_name(name)
        if nearest is None:
            return None
        fixed = re.sub(rf"(?<![A-Za-z_0-9]){re.escape(name)}(?![A-Za-z_0-9])", nearest, fixed)
    try:
        registry().parse_units(fixed)
    except Exception:
        return None
    return fixed


def _nearest_name(name: str) -> str | None:
    """The valid spelling nearest to one unknown unit name: run-together units, a power without ``**``, a near name."""
    import difflib

    if name in _TRAPS:
        return _TRAPS[name]
    split = _split_joined(name)
    if split:
        return "*".join(split)
    m = re.fullmatch(r"([A-Za-z_]+?)(\d{1,2})", name)  # s2 -> s**2
    if m and _defined(m.group(1)):
        return f"{m.group(1)}**{m.group(2)}"
    units = list(registry())
    lower = {u.lower(): u for u in (*units, *_JOINABLE)}
    if name.lower() in lower and lower[name.lower()] != name:
        return lower[name.lower()]
    close = difflib.get_close_matches(name, [*_JOINABLE, *units], n=1, cutoff=0.6)
    return close[0] if close else None


def _split_joined(name: str) -> list[str] | None:
    """``name`` as several SI names written together (``Ns`` -> ``[N, s]``), the fewest pieces first."""
    best: dict[int, list[str]] = {0: []}
    for end in range(1, len(name) + 1):
        options = [best[start] + [name[start:end]] for start in range(end)
                   if start in best and name[start:end] in _JOINABLE]
        if options:
            best[end] = min(options, key=len)
    pieces = best.get(len(name))
    return pieces if pieces and len(pieces) > 1 else None
