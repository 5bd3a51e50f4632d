"""Interconnected suspension units: anti-roll bars and front-rear (Hydrolastic) interconnections.

An interconnection joins two suspension units.  Each unit has a travel ``x``
(its extension: body end minus wheel end, positive when the unit lengthens),
written by the model in its coordinates.  The element resists the sum and the
difference of the two travels:

.. math::

    V = \\frac{k_\\Sigma}{4} (x_1 + x_2)^2 + \\frac{k_\\Delta}{4} (x_1 - x_2)^2, \\qquad
    D = \\frac{c_\\Sigma}{4} (\\dot x_1 + \\dot x_2)^2 + \\frac{c_\\Delta}{4} (\\dot x_1 - \\dot x_2)^2

so the rates are **rates at the wheels**: when both units move together by
``x`` each carries the force ``k_sum x``; when they move by ``+x`` and ``-x``
each carries ``k_diff x``.  With one unit held and the other moved by ``x``
the moved one carries ``(k_sum + k_diff) x / 2``.

- An **anti-roll bar** joins the left and right units of one axle with
  ``k_sum = 0`` and ``k_diff = k_arb``: no heave stiffness, and in roll each
  wheel of the axle sees ``k_arb`` on top of its spring, so the axle's roll
  stiffness is ``(k_s + k_arb) t^2 / 2`` (:mod:`symveh.elements.roll_stiffness`).
- A **front-rear interconnection** joins the front and rear units of one side
  (a displacer at each end of a shared fluid volume): ``k_sum``, ``c_sum``
  act in heave, ``k_diff``, ``c_diff`` in pitch.

Each element gives both forms a model needs: the free-body forces
(:attr:`Interconnection.forces`, added by the model file to its Newton
right-hand sides) and the potential and dissipation
(:meth:`Interconnection.add_lagrange`).  Nothing here evaluates numbers.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from symveh.errors import SymvehError
from symveh.model import ModelSpec, t


@dataclass(frozen=True)
class Interconnection:
    """Two suspension units joined by a stiffness and a damping on their travel sum and difference.

    Parameters
    ----------
    name : str
        What the element is, for messages (``"front anti-roll bar"``).
    first, second : sympy.Expr
        The travels of the two units, extension positive [m], in the model's
        coordinates (and inputs): for a unit between a body point and a wheel,
        ``body_point - wheel``.
    k_sum, k_diff : sympy.Expr
        Rates at the wheels against the common and the opposed motion of the
        two units [N/m].
    c_sum, c_diff : sympy.Expr
        Damping at the wheels against the common and the opposed motion [N*s/m].

    Notes
    -----
    Sign convention: the force :attr:`forces` of a unit is positive when it
    pushes the unit's ends apart, so it acts **up on the body** and **down on
    the wheel** for a unit whose travel is ``body - wheel``.

    Equivalent stiffnesses on a rigid body with the wheels held, for units at
    positions ``p1``, ``p2`` along one body axis (a body point at ``p`` moves
    ``z + p theta``): heave ``2 k_sum``, heave-rotation coupling
    ``k_sum (p1 + p2)``, rotation ``k_sum (p1 + p2)^2 / 2 + k_diff (p1 - p2)^2 / 2``
    (:meth:`rigid_body_stiffness`).  So

    - an anti-roll bar at ``y = +-t/2`` adds the roll stiffness ``k_arb t^2 / 2``
      [N*m/rad] and nothing in heave;
    - a front-rear interconnection at ``x = a`` and ``x = -b`` (wheelbase
      ``l = a + b``) adds ``2 k_sum`` in heave, ``k_sum (a - b)`` in the
      heave-pitch coupling and ``k_sum (a - b)^2 / 2 + k_diff l^2 / 2`` in pitch;
      with a central CG (``a = b``) the sum rate acts in heave alone and the
      difference rate in pitch alone.
    """

    name: str
    first: sp.Expr
    second: sp.Expr
    k_sum: sp.Expr = sp.S.Zero
    k_diff: sp.Expr = sp.S.Zero
    c_sum: sp.Expr = sp.S.Zero
    c_diff: sp.Expr = sp.S.Zero

    @property
    def potential(self) -> sp.Expr:
        """``V = k_sum (x1 + x2)^2 / 4 + k_diff (x1 - x2)^2 / 4`` [J]."""
        x1, x2 = self.first, self.second
        return self.k_sum * (x1 + x2) ** 2 / 4 + self.k_diff * (x1 - x2) ** 2 / 4

    @property
    def dissipation(self) -> sp.Expr:
        """Rayleigh ``D = c_sum (x1' + x2')^2 / 4 + c_diff (x1' - x2')^2 / 4`` [W / 2]."""
        v1, v2 = self.first.diff(t), self.second.diff(t)
        return self.c_sum * (v1 + v2) ** 2 / 4 + self.c_diff * (v1 - v2) ** 2 / 4

    @property
    def forces(self) -> tuple[sp.Expr, sp.Expr]:
        """The forces of the two units, positive pushing each unit's ends apart [N].

        ``F1 = -(k_sum (x1 + x2) + k_diff (x1 - x2)) / 2 - (c_sum (x1' + x2') + c_diff (x1' - x2')) / 2``
        and ``F2`` with the signs of the difference terms flipped: minus the
        derivatives of V and D by each travel and its rate.
        """
        x1, x2 = self.first, self.second
        v1, v2 = x1.diff(t), x2.diff(t)
        common = -(self.k_sum * (x1 + x2) + self.c_sum * (v1 + v2)) / 2
        opposed = -(self.k_diff * (x1 - x2) + self.c_diff * (v1 - v2)) / 2
        return common + opposed, common - opposed

    def add_lagrange(self, spec: ModelSpec) -> None:
        """Add the element's potential and dissipation to a model's Lagrange form.

        Parameters
        ----------
        spec : ModelSpec
            The model being built.
        """
        spec.potential(self.potential)
        spec.dissipation(self.dissipation)

    def generalized_forces(self, coordinates: list[sp.Expr]) -> dict[sp.Expr, sp.Expr]:
        """The element's term in each coordinate's equation, ``F1 dx1/dq + F2 dx2/dq``.

        For a model whose Newton equations are written per coordinate (a heave
        force, a pitch moment about the CG, a wheel force) these are the terms
        the free-body forces of the two units contribute.

        Parameters
        ----------
        coordinates : list of sympy.Expr
            The model's coordinates.

        Returns
        -------
        dict
            Coordinate -> its term (zero where the element does not act).
        """
        f1, f2 = self.forces
        return {q: f1 * sp.diff(self.first, q) + f2 * sp.diff(self.second, q) for q in coordinates}

    def rigid_body_stiffness(self, p1: sp.Expr, p2: sp.Expr) -> sp.Matrix:
        """Stiffness the element adds to a rigid body in translation and rotation, the wheels held.

        Parameters
        ----------
        p1, p2 : sympy.Expr
            Positions of the two units along the body axis [m] (``a`` and
            ``-b`` for pitch, ``t/2`` and ``-t/2`` for roll).

        Returns
        -------
        sympy.Matrix
            ``[[2 k_sum, k_sum (p1 + p2)], [k_sum (p1 + p2), k_sum (p1 + p2)^2 / 2 + k_diff (p1 - p2)^2 / 2]]``
            in [N/m, N; N, N*m/rad] for the coordinates ``[z, angle]``.
        """
        ks, kd = self.k_sum, self.k_diff
        return sp.Matrix([[2 * ks, ks * (p1 + p2)], [ks * (p1 + p2), ks * (p1 + p2) ** 2 / 2 + kd * (p1 - p2) ** 2 / 2]])


def anti_roll_bar(left: sp.Expr, right: sp.Expr, rate: sp.Expr, name: str = "anti-roll bar") -> Interconnection:
    """An anti-roll bar between the left and right units of one axle.

    Parameters
    ----------
    left, right : sympy.Expr
        Travels of the left and right units, extension positive [m].
    rate : sympy.Expr
        ``k_arb``, the bar's rate at the wheels in roll [N/m]: with the wheels
        moving ``+x`` and ``-x`` each carries ``k_arb x`` from the bar (one
        wheel moved with the other held: ``k_arb x / 2``).  From a bar's
        torsional rate use :func:`bar_rate_at_wheels`.
    name : str, optional
        What the bar is, for messages.

    Returns
    -------
    Interconnection
        ``k_sum = 0``, ``k_diff = k_arb``: ``V = k_arb (x_l - x_r)^2 / 4``; the
        axle's roll stiffness gains ``k_arb t^2 / 2`` [N*m/rad].
    """
    return Interconnection(name, sp.sympify(left), sp.sympify(right), k_diff=sp.sympify(rate))


def front_rear_interconnection(front: sp.Expr, rear: sp.Expr, k_sum: sp.Expr, k_diff: sp.Expr = 0,
                               c_sum: sp.Expr = 0, c_diff: sp.Expr = 0,
                               name: str = "front-rear interconnection") -> Interconnection:
    """A front-rear interconnection of one side: a displacer at each unit sharing a fluid volume.

    Parameters
    ----------
    front, rear : sympy.Expr
        Travels of the front and rear units of the side, extension positive [m].
    k_sum, c_sum : sympy.Expr
        Rate and damping at the wheels when both units move together (heave)
        [N/m, N*s/m]: the fluid is compressed.
    k_diff, c_diff : sympy.Expr, optional
        Rate and damping at the wheels when they move oppositely (pitch): the
        fluid flows from one displacer to the other, through the damping.
    name : str, optional
        What the element is, for messages.

    Returns
    -------
    Interconnection
        With CG-to-axle distances ``a``, ``b`` the body gains ``2 k_sum`` in
        heave, ``k_sum (a - b)`` in heave-pitch coupling and
        ``k_sum (a - b)^2 / 2 + k_diff (a + b)^2 / 2`` in pitch (wheels held).
    """
    return Interconnection(name, sp.sympify(front), sp.sympify(rear), sp.sympify(k_sum), sp.sympify(k_diff),
                           sp.sympify(c_sum), sp.sympify(c_diff))


def bar_rate_at_wheels(torsional_rate: float | sp.Expr, arm: float | sp.Expr,
                       motion_ratio: float | sp.Expr = 1) -> float | sp.Expr:
    """An anti-roll bar's rate at the wheels, ``k_arb = 2 k_bar MR^2 / arm^2``, from its torsional rate.

    The bar's arms of length ``arm`` end at links that move ``MR`` times the
    wheel travel, so the bar twists ``MR (x_l - x_r) / arm`` and stores
    ``k_bar (MR (x_l - x_r) / arm)^2 / 2``, equal to
    ``k_arb (x_l - x_r)^2 / 4`` of :func:`anti_roll_bar`.

    Parameters
    ----------
    torsional_rate : float or sympy.Expr
        ``k_bar``, the bar's torsional rate between its two arms [N*m/rad].
    arm : float or sympy.Expr
        Length of each arm, from the bar's axis to the link [m].
    motion_ratio : float or sympy.Expr, default 1
        Link travel per wheel travel (dimensionless).

    Returns
    -------
    float or sympy.Expr
        ``k_arb`` [N/m], of the type given.

    Raises
    ------
    SymvehError
        A number that is not positive (a negative rate or a zero arm).
    """
    for label, value in (("torsional rate", torsional_rate), ("arm", arm), ("motion ratio", motion_ratio)):
        if not isinstance(value, sp.Basic) and not value > 0:
            raise SymvehError(f"anti-roll bar {label} {value!r} is not positive; give a positive number.")
    return 2 * torsional_rate * motion_ratio**2 / arm**2
