"""The roll stiffness of an axle (springs and anti-roll bar) and the front share of the car's roll stiffness.

One definition, used by the ride models (``full_car``'s roll checks) and by
cornering load transfer, where the front share splits the roll moment between
the axles.  The functions are plain arithmetic, so they take floats, numpy
arrays and sympy expressions alike.

Convention: an axle of track ``t`` (wheel centre to wheel centre) has a
spring of wheel rate ``k_s`` at each of its two wheels and, optionally, an
anti-roll bar of rate ``k_arb`` at the wheels in roll
(:func:`symveh.elements.interconnect.anti_roll_bar`: in roll each wheel sees
``k_s + k_arb``).  A body roll ``phi`` (small, rad) moves the wheels' body
points by ``+-t phi / 2``, so the roll moment per radian is

.. math::

    K_\\phi = (k_s + k_{arb}) \\frac{t^2}{2} \\quad [\\mathrm{N\\,m/rad}]

With the tyres' compliance (rate ``k_t`` per wheel) in series, the axle's
roll stiffness at the ground is ``1 / (1 / K_phi + 1 / (k_t t^2 / 2))``.
The front share of the roll stiffness is ``K_phi,f / (K_phi,f + K_phi,r)``
(0.75 for "75 % of the roll stiffness at the front").
"""

from __future__ import annotations

from typing import TypeAlias

import numpy as np
import sympy as sp

from symveh.errors import SymvehError

#: What the functions take and give: a float, a numpy array of designs or a sympy expression.
Value: TypeAlias = float | np.ndarray | sp.Expr


def _check(label: str, value: Value, positive: bool) -> None:
    """Refuse a plain number of the wrong sign (symbols carry their own assumptions)."""
    if isinstance(value, sp.Basic):
        return
    try:
        bad = not (value > 0 if positive else value >= 0)
    except (TypeError, ValueError):  # an array: every element must hold
        bad = not bool(((value > 0) if positive else (value >= 0)).all())
    if bad:
        raise SymvehError(f"{label} {value!r} is {'not positive' if positive else 'negative'}; give a "
                          f"{'positive' if positive else 'nonnegative'} value.")


def axle_roll_stiffness(spring_rate: Value, track: Value, bar_rate: Value = 0,
                        tyre_rate: Value | None = None) -> Value:
    """Roll stiffness of one axle, ``K_phi = (k_s + k_arb) t^2 / 2`` [N*m/rad].

    Parameters
    ----------
    spring_rate : float, array or sympy.Expr
        ``k_s``, the suspension wheel rate at each wheel of the axle [N/m].
    track : float, array or sympy.Expr
        ``t``, the axle's track, wheel centre to wheel centre [m].
    bar_rate : float, array or sympy.Expr, default 0
        ``k_arb``, the anti-roll bar's rate at the wheels in roll [N/m].
    tyre_rate : float, array or sympy.Expr, optional
        ``k_t``, each tyre's vertical rate [N/m]; when given, the tyres' roll
        stiffness ``k_t t^2 / 2`` is taken in series.

    Returns
    -------
    float, array or sympy.Expr
        The axle's roll stiffness [N*m/rad], of the type given.

    Raises
    ------
    SymvehError
        A number of the wrong sign (a negative rate, a track that is not positive).

    Examples
    --------
    >>> axle_roll_stiffness(35000.0, 1.5, bar_rate=20000.0)
    61875.0
    """
    _check("spring rate", spring_rate, positive=False)
    _check("track", track, positive=True)
    _check("anti-roll bar rate", bar_rate, positive=False)
    suspension = (spring_rate + bar_rate) * track**2 / 2
    if tyre_rate is None:
        return suspension
    _check("tyre rate", tyre_rate, positive=True)
    tyres = tyre_rate * track**2 / 2
    return suspension * tyres / (suspension + tyres)


def front_roll_share(front: Value, rear: Value) -> Value:
    """The front axle's share of the roll stiffness, ``K_phi,f / (K_phi,f + K_phi,r)``.

    Parameters
    ----------
    front, rear : float, array or sympy.Expr
        The axles' roll stiffnesses [N*m/rad] (:func:`axle_roll_stiffness`).

    Returns
    -------
    float, array or sympy.Expr
        The share, between 0 and 1.

    Raises
    ------
    SymvehError
        A negative stiffness, or both zero (no share to take).
    """
    _check("front roll stiffness", front, positive=False)
    _check("rear roll stiffness", rear, positive=False)
    total = front + rear
    if not isinstance(total, sp.Basic):
        _check("total roll stiffness", total, positive=True)
    return front / total


def roll_stiffness_share(spring_front: Value, spring_rear: Value, track_front: Value, track_rear: Value,
                         bar_front: Value = 0, bar_rear: Value = 0) -> Value:
    """The front share of the roll stiffness of a car from its springs and bars.

    Parameters
    ----------
    spring_front, spring_rear : float, array or sympy.Expr
        Suspension wheel rate at each front and each rear wheel [N/m].
    track_front, track_rear : float, array or sympy.Expr
        Front and rear track [m].
    bar_front, bar_rear : float, array or sympy.Expr, default 0
        Anti-roll bar rates at the wheels [N/m].

    Returns
    -------
    float, array or sympy.Expr
        ``(k_sf + k_arb,f) t_f^2 / ((k_sf + k_arb,f) t_f^2 + (k_sr + k_arb,r) t_r^2)``.
    """
    return front_roll_share(axle_roll_stiffness(spring_front, track_front, bar_front),
                            axle_roll_stiffness(spring_rear, track_rear, bar_rear))
