"""Declared roles: what the parts of a model ARE, so the library never guesses from names.

A model declares its roles through :class:`symveh.model.ModelSpec` (``road_contact``,
``tyre``, ``suspension``, ``speed``, ``measurement_point``, ``handling`` and ``axle``);
the frozen :class:`Roles` travels with the :class:`symveh.model.Model`.  Road delays
and oblique crossings (:mod:`symveh.delay`), ride metrics
(:mod:`symveh.analysis.metrics`), the (beta, r) handling reduction
(:mod:`symveh.handling.derivatives`) and verify's model targets read these facts,
for a built-in model and a user's file alike.

Positions are sympy expressions in the model's parameters, in body axes from the
CG: ``x`` forward, ``y`` to the left (the conventions of REFERENCE.md).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from symveh.errors import SymvehError

#: The tracks a road contact may run on.
TRACKS = ("left", "right", "centre")


@dataclass(frozen=True)
class RoadContact:
    """A point where the model meets the road.

    Attributes
    ----------
    name : str
        The corner or axle it belongs to (``"fl"``, ``"front"``).
    input : str
        The input that carries the road height under it [m].
    x, y : sympy.Expr
        Position ahead of and left of the CG [m], in the model's parameters.
    track : str
        ``"left"``, ``"right"`` or ``"centre"`` (a single-track model): a right
        track may run on a road profile of its own.
    """

    name: str
    input: str
    x: sp.Expr
    y: sp.Expr
    track: str


@dataclass(frozen=True)
class Tyre:
    """A tyre's vertical spring and damper, and the output that measures its deflection.

    The dynamic tyre load is ``stiffness * deflection + damping * deflection'``
    (positive in extension, as the deflection).

    Attributes
    ----------
    name : str
        The corner or axle (``"fl"``, ``"front"``).
    deflection : str
        Output name of the tyre deflection [m].
    stiffness : sympy.Symbol
        Parameter of the vertical stiffness [N/m].
    damping : sympy.Symbol or None
        Parameter of the vertical damping [N s/m], if any.
    contact : str or None
        Name of the road contact under it.
    """

    name: str
    deflection: str
    stiffness: sp.Symbol
    damping: sp.Symbol | None
    contact: str | None


@dataclass(frozen=True)
class SuspensionUnit:
    """A suspension unit: its travel output, spring and damper.

    Attributes
    ----------
    name : str
        The corner or axle (``"fl"``, ``"front"``).
    travel : str
        Output name of the suspension travel (extension positive) [m].
    spring : sympy.Expr
        Spring rate parameter (or expression) [N/m].
    damper : sympy.Expr or None
        Damping coefficient parameter (or expression) [N s/m], if any.
    """

    name: str
    travel: str
    spring: sp.Expr
    damper: sp.Expr | None


@dataclass(frozen=True)
class MeasurementPoint:
    """A point whose vertical acceleration a ride metric weighs (the body's CG, a seat).

    Attributes
    ----------
    name : str
        ``"body"``, ``"seat"``, ...
    acceleration : str
        Output name of the vertical acceleration there [m/s^2].
    weighting : str
        ISO 2631-1 weighting for comfort: ``"Wk"`` (vertical) or ``"Wd"`` (horizontal).
    """

    name: str
    acceleration: str
    weighting: str


@dataclass(frozen=True)
class Axle:
    """An axle of a handling model.

    Attributes
    ----------
    name : str
        ``"front"``, ``"rear"``.
    x : sympy.Expr
        Position ahead of the CG [m] (negative behind it).
    cornering_stiffness : sympy.Symbol
        The axle's cornering stiffness parameter [N/rad], in the model's sign convention.
    slip_angle, lateral_force : str or None
        Output names of the axle's slip angle [rad] and lateral force [N].
    steer : str or None
        The steer input acting on the axle's wheels, if any.
    tyres : int
        Tyres on the axle (a single-track axle lumps them).
    """

    name: str
    x: sp.Expr
    cornering_stiffness: sp.Symbol
    slip_angle: str | None
    lateral_force: str | None
    steer: str | None
    tyres: int


@dataclass(frozen=True)
class HandlingCoordinates:
    """A handling model's coordinates (lateral displacement, heading) and its disturbance inputs.

    Attributes
    ----------
    lateral, yaw : str
        Coordinate names.
    side_force, yaw_moment : str or None
        Inputs of an external side force at the CG [N] and yaw moment [N m], if any.
    """

    lateral: str
    yaw: str
    side_force: str | None = None
    yaw_moment: str | None = None


@dataclass(frozen=True)
class Roles:
    """Everything a model declares about what its parts are.

    Attributes
    ----------
    contacts : tuple of RoadContact
    tyres : tuple of Tyre
    suspensions : tuple of SuspensionUnit
    speed : sympy.Symbol or None
        The forward-speed parameter [m/s].
    points : tuple of MeasurementPoint
    axles : tuple of Axle
    handling : HandlingCoordinates or None
    """

    contacts: tuple[RoadContact, ...] = ()
    tyres: tuple[Tyre, ...] = ()
    suspensions: tuple[SuspensionUnit, ...] = ()
    speed: sp.Symbol | None = None
    points: tuple[MeasurementPoint, ...] = ()
    axles: tuple[Axle, ...] = ()
    handling: HandlingCoordinates | None = None

    @property
    def road_inputs(self) -> tuple[str, ...]:
        """The inputs that carry road heights, in declaration order."""
        return tuple(c.input for c in self.contacts)

    @property
    def steer(self) -> str | None:
        """The steer input (the first axle's that has one), or None."""
        return next((a.steer for a in self.axles if a.steer), None)

    def front_and_rear(self) -> tuple[Axle, Axle]:
        """The front and the rear axle of a handling model (declared front first)."""
        if len(self.axles) != 2:
            raise SymvehError(f"a two-axle handling model needs exactly two axles; {len(self.axles)} declared "
                              "(spec.axle(...), front first).")
        return self.axles[0], self.axles[1]
