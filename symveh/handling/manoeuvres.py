"""Open-loop manoeuvres simulated on a nonlinear handling model: a constant-speed steer ramp and a step steer.

Both integrate the generated nonlinear right-hand side of the model
(:func:`symveh.analysis.simulate.simulate_nonlinear`) from straight running,
with the steer input driven and the speed held by its parameter, so the
tyres saturate and the loads transfer as in the model (``four_wheel``).
A slow steer ramp passes through the steady states of the constant-radius
solver (:mod:`symveh.handling.cornering`) at that speed, which the tests check.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from symveh.analysis.roads import Ramp, Step
from symveh.analysis.simulate import TimeResponse, simulate_nonlinear
from symveh.errors import SymvehError
from symveh.model import Model
from symveh.units import value_to_si


def _run(model: Model, signal, speed: float, t_end: float, dt: float, overrides, outputs) -> TimeResponse:
    if model.roles.speed is None or model.roles.steer is None:
        raise SymvehError(f"model {model.name!r} declares no speed or steer input; a manoeuvre needs a handling "
                          "model (spec.speed, spec.axle(..., steer=delta)).")
    speed = value_to_si(speed, "m/s", "speed")
    if not (np.isfinite(speed) and speed > 0):
        raise SymvehError(f"speed {speed:g} m/s must be positive for a manoeuvre.")
    params = {**(overrides or {}), model.roles.speed.name: float(speed)}
    return simulate_nonlinear(model, signal, t_end, dt=dt, params=params, input=model.roles.steer,
                              outputs=outputs)


def steer_ramp(model: Model, speed: float, rate: float, t_end: float, dt: float = 0.01,
               overrides: Mapping[str, float | str] | None = None,
               outputs: Sequence[str] | None = None) -> TimeResponse:
    """Constant-speed steer ramp: the steer angle rises at ``rate`` [rad/s] from zero.

    Parameters
    ----------
    model : Model
        A nonlinear handling model (``four_wheel``).
    speed : float, str or pint.Quantity
        Forward speed, held: m/s, or with a unit (``"60 mph"``).
    rate : float, str or pint.Quantity
        Steer rate (road-wheel angle): rad/s, or with a unit (``"0.5 deg/s"``).
    t_end, dt : float, str or pint.Quantity
        Duration and output interval: s, or with a unit.
    overrides : mapping, optional
        Parameter values.
    outputs : sequence of str, optional
        Outputs to keep (default all).

    Returns
    -------
    TimeResponse
    """
    return _run(model, Ramp(slope=value_to_si(rate, "rad/s", "rate")), speed, t_end, dt, overrides, outputs)


def step_steer_nonlinear(model: Model, speed: float, delta: float, t_end: float = 3.0, dt: float = 0.005,
                         overrides: Mapping[str, float | str] | None = None,
                         outputs: Sequence[str] | None = None) -> TimeResponse:
    """Step steer of ``delta`` [rad] at t = 0 on the nonlinear model at ``speed`` [m/s] (see :func:`steer_ramp`).

    ``speed``, ``delta``, ``t_end`` and ``dt`` may carry units (``"60 mph"``, ``"1 deg"``).
    """
    return _run(model, Step(height=value_to_si(delta, "rad", "delta")), speed, t_end, dt, overrides, outputs)


__all__ = ["step_steer_nonlinear", "steer_ramp"]
