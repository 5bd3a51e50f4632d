"""Sign conventions for cornering stiffness, chosen explicitly per parameter set.

``derivative`` (the default) is the derivative notation of Milliken & Milliken,
RCVD ch. 5: C_F and C_R are negative, the tyre force ``C alpha`` opposes the
slip.  ``positive`` is the convention of most other texts (Gillespie, Wong):
cornering stiffnesses are positive numbers.  Internally everything is in the
derivative convention; results carry the convention their inputs used.  The
stability derivatives, responses and K are physical quantities and do not
depend on the convention.
"""

from __future__ import annotations

from collections.abc import Mapping

from symveh.errors import SymvehError
from symveh.model import Model
from symveh.numeric import parameter_values
from symveh.units import to_si

#: The conventions and what they mean, for messages and results.
CONVENTIONS = {
    "derivative": "RCVD derivative notation: cornering stiffnesses C_F, C_R negative (force opposes slip)",
    "positive": "positive cornering stiffnesses C_F, C_R (Gillespie, Wong); converted to RCVD signs inside",
}

def stiffness_names(model: Model) -> tuple[str, ...]:
    """The parameters whose sign depends on the convention: the declared axles' cornering stiffnesses."""
    return tuple(axle.cornering_stiffness.name for axle in model.roles.axles)


def check_convention(convention: str) -> str:
    """Return ``convention`` if known, else raise a clear error."""
    if convention not in CONVENTIONS:
        raise SymvehError(f"convention {convention!r} is unknown; use one of {', '.join(CONVENTIONS)}.")
    return convention


def handling_parameters(
    model: Model, overrides: Mapping[str, float | str] | None = None, convention: str = "derivative"
) -> dict[str, float]:
    """Parameter values in SI and in the derivative convention.

    Parameters
    ----------
    model : Model
        The bicycle model.
    overrides : mapping, optional
        Name -> value (a string may carry a unit, e.g. ``"630 lbf/deg"``).
    convention : {"derivative", "positive"}
        The sign convention the cornering stiffnesses in ``overrides`` are in.
        Under ``"positive"`` they must be positive and are negated here.

    Returns
    -------
    dict
        SI values, stiffnesses negative.
    """
    check_convention(convention)
    converted: dict[str, float | str] = dict(overrides or {})
    if convention == "positive":
        for name in stiffness_names(model):
            if name in converted:
                raw = converted[name]
                value = to_si(raw, model.param(name).unit, name) if isinstance(raw, str) else float(raw)
                if value <= 0:
                    raise SymvehError(
                        f"{name} = {value:g} is not positive, but the 'positive' convention was chosen; "
                        "give positive stiffnesses or use --convention derivative."
                    )
                converted[name] = -value
    else:
        for name in stiffness_names(model):
            raw = converted.get(name)
            value = None
            if isinstance(raw, str):
                value = to_si(raw, model.param(name).unit, name)
            elif raw is not None:
                value = float(raw)
            if value is not None and value > 0:
                raise SymvehError(
                    f"{name} = {value:g} is positive, but the derivative convention (the default) needs negative "
                    "cornering stiffnesses; negate it or choose the 'positive' convention."
                )
    return parameter_values(model, converted)
