"""Transient handling: step-steer corner entry and eigenvalues against speed.

The two-state model is evaluated numerically at each speed and stepped exactly
with a zero-order hold (``scipy.linalg.expm`` of the augmented matrix), which is
exact for a step input.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import sympy as sp

from symveh.errors import SymvehError
from symveh.handling.conventions import handling_parameters
from symveh.handling.derivatives import handling_model
from symveh.model import Model


def _numeric(matrix: sp.Matrix, model: Model, values: Mapping[str, float]) -> np.ndarray:
    subs = {p.symbol: values[p.name] for p in model.params}
    return np.array(matrix.xreplace(subs).evalf(), dtype=float)


def two_state_matrices(
    model: Model, speed: float, overrides: Mapping[str, float | str] | None = None, convention: str = "derivative"
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(A, B, C, D)`` of the (beta, r) model at one speed, SI."""
    if speed <= 0:
        raise SymvehError(f"speed {speed:g} m/s must be positive for the handling dynamics (they have 1/V terms).")
    h = handling_model(model)
    values = {**handling_parameters(model, overrides, convention), model.roles.speed.name: float(speed)}
    return tuple(_numeric(M, model, values) for M in (h.A, h.B, h.C, h.D))


@dataclass(frozen=True)
class StepSteer:
    """Response to a step of road-wheel steer at one speed.

    Attributes
    ----------
    V : float
        Speed [m/s].
    t : numpy.ndarray
        Time [s].
    outputs : dict
        Output name (``beta``, ``r``, ``a_y``, ``F_yf``, ``F_yr``, ...) -> array.
    convention : str
    """

    V: float
    t: np.ndarray
    outputs: dict
    convention: str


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
    The hold is exact for a step (zero-order hold).
    """
    h = handling_model(model)
    j = model.input_index(model.roles.steer)
    t = np.arange(0.0, t_end + dt / 2, dt)
    runs = []
    for V in speeds:
        A, B, C, D = two_state_matrices(model, V, overrides, convention)
        n = A.shape[0]
        aug = np.zeros((n + 1, n + 1))
        aug[:n, :n], aug[:n, n] = A * dt, B[:, j] * dt
        step = scipy.linalg.expm(aug)
        Ad, Bd = step[:n, :n], step[:n, n] * delta
        x = np.zeros((t.size, n))
        for k in range(1, t.size):
            x[k] = Ad @ x[k - 1] + Bd
        y = x @ C.T + D[:, j] * delta
        runs.append(StepSteer(float(V), t, dict(zip(h.outputs, y.T)), convention))
    return runs


def eigenvalues_against_speed(
    model: Model, speeds: Sequence[float], overrides: Mapping[str, float | str] | None = None,
    convention: str = "derivative",
) -> np.ndarray:
    """Eigenvalues of the (beta, r) model at each speed, shape (len(speeds), 2), complex."""
    return np.array([np.linalg.eigvals(two_state_matrices(model, V, overrides, convention)[0]) for V in speeds])
