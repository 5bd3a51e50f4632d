"""Road inputs with geometry: several contact points on one road, each later by its own delay.

A rear wheel meets the road the front wheel met ``l / V`` earlier; on a full car
crossing a feature obliquely the right track follows the left one by
``track tan(angle) / V`` (:func:`contact_delays`).  With one road
profile ``w(t)`` driving inputs ``u_i(t) = w(t - T_i)`` the transfer function
from the road to an output is ``sum_i G_i(s) exp(-s T_i)``:

- exactly, in the frequency domain (:func:`delayed_frequency_response`), and
- as a rational function with each delay replaced by a Pade approximant of a
  chosen order (:func:`delayed_transfer_function`), for state space and
  simulation with python-control.

Every result says which of the two it is.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from symveh import numeric
from symveh.analysis.contacts import lateral_spread, road_delays
from symveh.errors import SymvehError
from symveh.model import Model


@dataclass(frozen=True)
class DelayedTransfer:
    """A road-to-output transfer function over delayed contact points.

    Attributes
    ----------
    tf : control.TransferFunction
        ``sum_i G_i(s) P_i(s)`` with ``P_i`` the Pade approximant of ``exp(-s T_i)``.
    delays : dict
        Input name -> delay [s].
    method : str
        ``"pade order N"``: how the delays were represented.
    """

    tf: object
    delays: dict
    method: str


def wheelbase_delays(model: Model, speed: float, front: str, rear: str,
                     params: Mapping[str, float | str] | None = None) -> dict[str, float]:
    """``{front: 0, rear: l / V}``, ``l`` the distance between the two declared road contacts.

    Parameters
    ----------
    model : Model
        A model that declares the road contacts of ``front`` and ``rear``.
    speed : float
        Forward speed [m/s], > 0.
    front, rear : str
        The two road inputs.
    params : mapping, optional
        Parameter values (for the contacts' positions).

    Returns
    -------
    dict
        Input name -> delay [s].
    """
    if speed <= 0:
        raise SymvehError(f"speed {speed:g} m/s must be positive for a wheelbase delay; give V > 0.")
    return road_delays(model, speed, numeric.parameter_values(model, params), inputs=(front, rear))


def contact_delays(model: Model, speed: float, params: Mapping[str, float | str] | None = None,
                   angle: float = 0.0, corners: tuple[str, ...] | None = None) -> dict[str, float]:
    """Delays of the declared road contacts when crossing a feature, possibly obliquely.

    The feature (a bump's crest, a step's edge) lies across the road at
    ``angle`` [rad] from the lateral axis; for a positive angle the left
    wheels meet it first and the right ones ``track tan(angle) / V`` later (a
    negative angle: the right ones first).  The rear wheels follow their front
    wheels by ``l / V``.  The earliest contact has delay 0.  Positions come
    from the model's road contacts (:func:`symveh.analysis.contacts.road_delays`).

    Parameters
    ----------
    model : Model
        A model that declares its road contacts.
    speed : float
        Forward speed [m/s], > 0.
    params : mapping, optional
        Parameter values.
    angle : float, default 0
        Obliqueness of the feature [rad], |angle| < pi/2.
    corners : tuple of str, optional
        The road inputs to place; default: every declared road contact.

    Returns
    -------
    dict
        Input name -> delay [s].
    """
    if speed <= 0:
        raise SymvehError(f"speed {speed:g} m/s must be positive for road delays; give V > 0.")
    values = numeric.parameter_values(model, params)
    if angle and lateral_spread(model, values, corners) == 0:
        raise SymvehError(f"an oblique crossing needs road contacts on both tracks (the four road inputs of a "
                          f"full car); the contacts of model {model.name!r} lie on one line.")
    return road_delays(model, speed, values, angle, corners)


def _check(model: Model, output: str, delays: Mapping[str, float]) -> None:
    model.output_index(output)
    for name, delay in delays.items():
        model.input_index(name)
        if delay < 0:
            raise SymvehError(f"delay {delay:g} s of input {name!r} is negative; delays are lags, give 0 or more.")


def delayed_frequency_response(model: Model, output: str, delays: Mapping[str, float], omega: np.ndarray,
                               params: Mapping[str, float | str] | None = None) -> np.ndarray:
    """Exact ``sum_i G_i(j w) exp(-j w T_i)`` at the frequencies ``omega`` [rad/s] (complex)."""
    _check(model, output, delays)
    jw = 1j * np.asarray(omega, dtype=float)
    total = np.zeros(jw.shape, dtype=complex)
    for name, delay in delays.items():
        num, den = numeric.tf_coefficients(model, name, output, params)
        total += np.polyval(num, jw) / np.polyval(den, jw) * np.exp(-jw * delay)
    return total


def delayed_transfer_function(model: Model, output: str, delays: Mapping[str, float], order: int = 4,
                              params: Mapping[str, float | str] | None = None) -> DelayedTransfer:
    """Rational road-to-output transfer function with Pade approximants of the delays.

    Parameters
    ----------
    model : Model
    output : str
        Output name.
    delays : mapping
        Input name -> delay [s] (inputs not listed are not driven).
    order : int, default 4
        Order of each Pade approximant (``control.pade``).
    params : mapping, optional
        Parameter values.

    Returns
    -------
    DelayedTransfer
        With the input named ``road``; ``method`` says the approximation.
    """
    import control

    _check(model, output, delays)
    if order < 1:
        raise SymvehError(f"Pade order {order} must be at least 1.")
    total = None
    for name, delay in delays.items():
        part = numeric.transfer_function(model, name, output, params)
        if delay > 0:
            part = part * control.tf(*control.pade(delay, order))
        total = part if total is None else total + part
    total = control.tf(total.num, total.den, inputs=["road"], outputs=[output], name=f"{model.name}:road->{output}")
    return DelayedTransfer(total, dict(delays), f"pade order {order}")
