"""Transient handling: step-steer corner entry and eigenvalues against speed.

The two-state model is evaluated numerically at each speed and stepped exactly
with a zero-order hold (``scipy.linalg.expm`` of the augmented matrix), which is
exact for a step input.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg
import sympy as sp

from symveh.analysis import budget
from symveh.analysis.results import TimeResultMixin, TimeSignals
from symveh.analysis.simulate import zoh_recurrence
from symveh.errors import SymvehError
from symveh.handling.conventions import handling_parameters
from symveh.handling.derivatives import handling_model
from symveh.model import Model
from symveh.units import as_quantity_if, value_to_si


def _numeric(matrix: sp.Matrix, model: Model, values: Mapping[str, float]) -> np.ndarray:
    subs = {p.symbol: values[p.name] for p in model.params}
    return np.array(matrix.xreplace(subs).evalf(), dtype=float)


def two_state_matrices(
    model: Model, speed: float, overrides: Mapping[str, float | str] | None = None, convention: str = "derivative"
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(A, B, C, D)`` of the (beta, r) model at one speed (m/s, or with a unit: ``"60 mph"``), SI."""
    speed = value_to_si(speed, "m/s", "speed")
    if speed <= 0:
        raise SymvehError(f"speed {speed:g} m/s must be positive for the handling dynamics (they have 1/V terms).")
    h = handling_model(model)
    values = {**handling_parameters(model, overrides, convention), model.roles.speed.name: float(speed)}
    return tuple(_numeric(M, model, values) for M in (h.A, h.B, h.C, h.D))


@dataclass(frozen=True)
class StepSteer(TimeResultMixin):
    """Response to a step of road-wheel steer at one speed.

    ``to_control()`` gives a :class:`control.TimeResponseData` (input
    ``delta``, every output, states ``beta`` and ``r``), ``to_pandas()`` a
    DataFrame with ``name [unit]`` columns, ``plot()`` a figure;
    :func:`symveh.analysis.results.time_traces` stacks the runs at several
    speeds into one response with a trace per speed.

    Attributes
    ----------
    V : float
        Speed [m/s].
    t : numpy.ndarray
        Time [s].
    outputs : dict
        Output name (``beta``, ``r``, ``a_y``, ``F_yf``, ``F_yr``, ...) -> array.
    convention : str
    units : dict
        Output name -> SI unit.
    delta : float
        Height of the steer step [rad].
    states : numpy.ndarray or None, shape (len(t), 2)
        ``beta`` [rad] and ``r`` [rad/s].
    model : str
    steer : str
        Name of the steer input (the model's declared steer role).
    """

    V: float
    t: np.ndarray
    outputs: dict
    convention: str
    units: dict = field(default_factory=dict)
    delta: float = float("nan")
    states: np.ndarray | None = None
    model: str = ""
    steer: str = "delta"

    def output(self, name: str, as_quantity: bool = False):
        """One output over time: SI floats, or a pint Quantity with ``as_quantity=True``."""
        if name not in self.outputs:
            raise SymvehError(f"step steer has no output {name!r}; known: {', '.join(self.outputs)}.")
        return as_quantity_if(np.asarray(self.outputs[name]), self.units.get(name, ""), as_quantity)

    def signals(self) -> TimeSignals:
        """Every signal with its name and unit (the source of the conversions)."""
        names = tuple(self.outputs)
        y = np.stack([np.asarray(self.outputs[n]) for n in names], axis=-1)
        u = np.full((self.t.size, 1), self.delta)
        label = f"V = {self.V:g} m/s"
        return TimeSignals(
            self.t, y, names, tuple(self.units.get(n, "") for n in names), u, (self.steer,), ("rad",),
            self.states, ("beta", "r"), ("rad", "rad/s"),
            f"{self.model or 'handling'}: step steer {np.degrees(self.delta):g} deg at {label}", self.model,
            (label,),
        )


def step_steer(
    model: Model,
    speeds: Sequence[float],
    delta: float = np.radians(1.0),
    t_end: float = 3.0,
    dt: float = 1e-3,
    overrides: Mapping[str, float | str] | None = None,
    convention: str = "derivative",
) -> list[StepSteer]:
    """Corner entry: a steer step of ``delta`` rad at t = 0, from straight running.

    Returns one :class:`StepSteer` per speed with every model output over time
    (sideslip, yaw rate, lateral acceleration, front and rear tyre forces).
    The hold is exact for a step (zero-order hold).  ``speeds`` (m/s),
    ``delta`` (rad), ``t_end`` and ``dt`` (s) may also be texts with a unit
    or pint quantities (``["30 km/h", "60 mph"]``, ``"1 deg"``); the results are SI.
    """
    speeds = np.atleast_1d(value_to_si(speeds, "m/s", "speed"))
    delta = value_to_si(delta, "rad", "delta")
    t_end, dt = value_to_si(t_end, "s", "t_end"), value_to_si(dt, "s", "dt")
    h = handling_model(model)
    j = model.input_index(model.roles.steer)
    if not (np.isfinite(t_end) and t_end > 0 and np.isfinite(dt) and 0 < dt <= t_end):
        raise SymvehError(f"a step steer needs 0 < dt <= t_end, both finite (got dt {dt!r} s, t_end {t_end!r} s); "
                          "give e.g. --t-end 3.")
    channels = (len(h.outputs) + 4) * max(len(speeds), 1)
    t = np.arange(budget.time_samples(np.floor(t_end / dt + 0.5) + 1, channels, "the step steer")) * dt
    units = {o.name: o.unit for o in model.outputs}
    runs = []
    for V in speeds:
        A, B, C, D = two_state_matrices(model, V, overrides, convention)
        n = A.shape[0]
        aug = np.zeros((n + 1, n + 1))
        aug[:n, :n], aug[:n, n] = A * dt, B[:, j] * dt
        step = scipy.linalg.expm(aug)
        Ad, Bd = step[:n, :n], step[:n, n:] * delta
        # x[k] = Ad x[k-1] + Bd from rest: the blocked recurrence, states as outputs, input 1 from t = 0.
        x = zoh_recurrence(Ad, Bd, np.eye(n), np.zeros((n, 1)), np.ones((t.size, 1)))
        y = x @ C.T + D[:, j] * delta
        runs.append(StepSteer(float(V), t, dict(zip(h.outputs, y.T)), convention, units, float(delta), x, model.name,
                              model.roles.steer))
    return runs


def eigenvalues_against_speed(
    model: Model, speeds: Sequence[float], overrides: Mapping[str, float | str] | None = None,
    convention: str = "derivative",
) -> np.ndarray:
    """Eigenvalues of the (beta, r) model at each speed (m/s, or with units), shape (len(speeds), 2), complex."""
    speeds = np.atleast_1d(value_to_si(speeds, "m/s", "speed"))
    return np.array([np.linalg.eigvals(two_state_matrices(model, V, overrides, convention)[0]) for V in speeds])
