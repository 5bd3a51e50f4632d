"""Results as strict JSON: a number that is not finite becomes null, with a reason beside it.

JSON has no NaN or Infinity, and a number that is not finite is never shown as a
result: :func:`finite_json` replaces each by ``None`` and names the places.
"""

from __future__ import annotations

import math
from typing import Any

#: At most this many non-finite places are named in ``non_finite`` (the count is always exact).
_NAMED = 20

_REASON = ("these values are not finite numbers (an infinite gain at an undamped pole, or an overflow); "
           "they are null")


def _clean(data: Any) -> tuple[Any, list[str]]:
    """``data`` with non-finite floats replaced by None, and the JSON pointers of those places."""
    places: list[str] = []

    def clean(value: Any, where: str) -> Any:
        if isinstance(value, float) and not math.isfinite(value):
            places.append(where)
            return None
        if isinstance(value, dict):
            return {k: clean(v, f"{where}/{k}") for k, v in value.items()}
        if isinstance(value, (list, tuple)):
            return [clean(v, f"{where}/{i}") for i, v in enumerate(value)]
        return value

    return clean(data, ""), places


def finite_json(data: Any, reason: str | None = None) -> Any:
    """``data`` with every NaN or infinite float replaced by None and, if any was, a reason.

    A dict at the top level gains ``non_finite``: ``{"count": N, "at": [paths],
    "reason": ...}``, the paths in JSON-pointer style (``/magnitude/17``), so
    a script can tell a missing number from a zero.  JSON has no NaN or
    Infinity; printing them would make the output unreadable to strict parsers.
    A list at the top level has no room for the key: :func:`non_finite_note`
    gives the same facts as one line for stderr.

    Parameters
    ----------
    data : object
        Dicts, lists, tuples and scalars.
    reason : str, optional
        Why values are not finite, in words (default: a general sentence).
        Data cleaned before keeps its ``non_finite`` when nothing new is found.
    """
    cleaned, places = _clean(data)
    if places and isinstance(cleaned, dict):
        cleaned["non_finite"] = {"count": len(places), "at": places[:_NAMED], "reason": reason or _REASON}
    return cleaned


def non_finite_note(data: Any) -> str | None:
    """One line naming the non-finite values of ``data`` (count and first places), or None if all are finite."""
    _, places = _clean(data)
    if not places:
        return None
    more = f" and {len(places) - _NAMED} more" if len(places) > _NAMED else ""
    return f"{len(places)} value(s) are not finite and are printed as null: {', '.join(places[:_NAMED])}{more}"
