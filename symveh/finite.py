"""Results as strict JSON: a number that is not finite becomes null, with a reason beside it.

JSON has no NaN or Infinity, and a number that is not finite is never shown as a
result: :func:`finite_json` replaces each by ``None`` and names the places.
"""

from __future__ import annotations

import math
from typing import Any

#: At most this many non-finite places are named in ``non_finite`` (the count is always exact).
_NAMED = 20


def finite_json(data: Any, reason: str | None = None) -> Any:
    """``data`` with every NaN or infinite float replaced by None and, if any was, a reason.

    A dict at the top level gains ``non_finite``: ``{"count": N, "at": [paths],
    "reason": ...}``, the paths in JSON-pointer style (``/magnitude/17``), so
    a script can tell a missing number from a zero.  JSON has no NaN or
    Infinity; printing them would make the output unreadable to strict parsers.

    Parameters
    ----------
    data : object
        Dicts, lists, tuples and scalars.
    reason : str, optional
        Why values are not finite, in words (default: a general sentence).
        Data cleaned before keeps its ``non_finite`` when nothing new is found.
    """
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

    cleaned = clean(data, "")
    if places and isinstance(cleaned, dict):
        cleaned["non_finite"] = {
            "count": len(places), "at": places[:_NAMED],
            "reason": reason or "these values are not finite numbers (an infinite gain at an undamped pole, or an "
                                "overflow); they are null",
        }
    return cleaned


