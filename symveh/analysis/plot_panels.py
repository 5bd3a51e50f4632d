"""Which outputs share a panel of a time plot: by kind, read from the model's declared roles.

A full car has thirteen outputs; thirteen stacked axes are unreadable.  With
the model at hand the outputs are grouped by what they are: suspension
travels, tyre deflections, accelerations of the measurement points, and the
remaining (body) motions, one panel per unit.  Without it, outputs of one unit
share a panel once there are more than :data:`MAX_SINGLE_PANELS` of them.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from symveh.model import Model

#: Up to this many outputs, a plot without a model gives each its own panel.
MAX_SINGLE_PANELS = 6


@dataclass(frozen=True)
class Panel:
    """One axis of a time plot: what it shows, its unit and the outputs drawn on it."""

    label: str
    unit: str
    names: tuple[str, ...]


def _by_unit(label: str, names: Sequence[str], units: dict[str, str]) -> list[Panel]:
    groups: dict[str, list[str]] = {}
    for name in names:
        groups.setdefault(units[name], []).append(name)
    return [Panel(label, unit, tuple(members)) for unit, members in groups.items()]


def panels(names: Sequence[str], units: Sequence[str], model: Model | None = None) -> list[Panel]:
    """The panels of a time plot of ``names`` (with their ``units``), in the order the outputs come.

    Parameters
    ----------
    names, units : sequence of str
        The outputs to draw and their SI units.
    model : Model, optional
        The model, whose roles (suspensions, tyres, measurement points) say
        which output is which kind.

    Returns
    -------
    list of Panel
    """
    unit = dict(zip(names, units))
    if model is None:
        if len(names) <= MAX_SINGLE_PANELS:
            return [Panel(n, unit[n], (n,)) for n in names]
        return _by_unit("outputs", names, unit)
    roles = model.roles
    kinds = {s.travel: "suspension travel" for s in roles.suspensions}
    kinds.update({t.deflection: "tyre deflection" for t in roles.tyres})
    kinds.update({p.acceleration: "acceleration" for p in roles.points})
    result: list[Panel] = []
    rest = [n for n in names if n not in kinds]
    if rest:
        result += [p if len(p.names) > 1 else Panel(p.names[0], p.unit, p.names)
                   for p in _by_unit("body motion", rest, unit)]
    for kind in ("suspension travel", "tyre deflection", "acceleration"):
        members = [n for n in names if kinds.get(n) == kind]
        if members:
            result += _by_unit(kind, members, unit)
    return result
