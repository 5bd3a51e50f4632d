"""Road contact geometry: when each declared road contact meets a road feature.

Every delay comes from the model's declared road contacts
(:meth:`symveh.model.ModelSpec.road_contact`: which input, at which ``x`` ahead of
and ``y`` left of the CG), never from parameter names.  A feature lying across
the road at ``angle`` from the lateral axis (positive: the left side is met
first) reaches the contact at ``(x, y)`` at

    t = (x0 - x - y tan(angle)) / V,

so a contact ``l`` behind another follows it by ``l / V`` and the right wheel of
an axle follows the left one by ``track tan(angle) / V``.  The earliest contact
has delay 0.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import sympy as sp

from symveh.errors import SymvehError
from symveh.model import Model
from symveh.roles import RoadContact


def _value(expr: sp.Expr, model: Model, values: Mapping[str, float]) -> float:
    subs = {p.symbol: float(np.mean(values[p.name])) for p in model.params if p.symbol in expr.free_symbols}
    return float(expr.xreplace(subs))


def contacts_for(model: Model, inputs: Sequence[str] | None = None) -> list[RoadContact]:
    """The declared road contacts, all of them or those whose inputs are ``inputs`` (in that order)."""
    declared = model.roles.contacts
    if inputs is None:
        return list(declared)
    by_input = {c.input: c for c in declared}
    missing = [name for name in inputs if name not in by_input]
    if missing:
        model.input_index(missing[0])  # an unknown name gets the usual message
        raise SymvehError(f"input {missing[0]!r} of model {model.name!r} is not a declared road contact; "
                          "declare it with spec.road_contact(...) or give the delays directly.")
    return [by_input[name] for name in inputs]


def position_parameters(model: Model, inputs: Sequence[str] | None = None) -> set[str]:
    """Names of the parameters the contacts' positions depend on (``a``, ``b``, ``track``, ...)."""
    symbols = set().union(*[c.x.free_symbols | c.y.free_symbols for c in contacts_for(model, inputs)])
    return {p.name for p in model.params if p.symbol in symbols}


def road_delays(model: Model, speed: float | None, values: Mapping[str, float], angle: float = 0.0,
                inputs: Sequence[str] | None = None) -> dict[str, float]:
    """Delay of each road contact's input behind the earliest one [s].

    Parameters
    ----------
    model : Model
        A model that declares its road contacts.
    speed : float or None
        Forward speed [m/s]; needed (and > 0) when the contacts do not all meet
        the feature at once.
    values : mapping
        SI parameter values (the contacts' positions are expressions in them).
    angle : float, default 0
        Obliqueness of the feature [rad], ``|angle| < pi/2``.
    inputs : sequence of str, optional
        The road inputs to place (default: every declared contact).

    Returns
    -------
    dict
        Input name -> delay [s], in the order of ``inputs`` (or declaration).
    """
    if not abs(angle) < np.pi / 2:
        raise SymvehError(f"obstacle angle {angle:g} rad must lie strictly between -pi/2 and pi/2 (-90 and 90 deg).")
    contacts = contacts_for(model, inputs)
    if not contacts:
        raise SymvehError(f"model {model.name!r} declares no road contact; declare them with spec.road_contact(...) "
                          "or drive one input with --input.")
    reach = {c.input: _value(c.x, model, values) + _value(c.y, model, values) * np.tan(angle) for c in contacts}
    first = max(reach.values())
    spread = first - min(reach.values())
    if spread > 0 and (speed is None or not speed > 0):
        raise SymvehError(f"the road contacts of model {model.name!r} meet the road {spread:.4g} m apart, so the later "
                          "ones need the speed (a positive V); add speed=V to the road (e.g. step:0.1,speed=10) "
                          "or drive one input with --input.")
    return {name: (first - where) / speed if spread > 0 else 0.0 for name, where in reach.items()}


def right_track_inputs(model: Model, inputs: Sequence[str] | None = None) -> list[str]:
    """The road inputs on the right track (those a right track of its own drives)."""
    return [c.input for c in contacts_for(model, inputs) if c.track == "right"]


def lateral_spread(model: Model, values: Mapping[str, float], inputs: Sequence[str] | None = None) -> float:
    """Largest lateral distance between two contacts [m] (0: all on one line, no oblique crossing)."""
    ys = [_value(c.y, model, values) for c in contacts_for(model, inputs)]
    return max(ys) - min(ys) if ys else 0.0
