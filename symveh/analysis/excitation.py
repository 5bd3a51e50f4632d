"""The excitation base class: a scalar signal of time with its rate, breakpoints, jumps and time scale.

Every road shape (:mod:`symveh.analysis.roads`) and measured profile
(:mod:`symveh.analysis.road_table`) is one; settings given as texts with a
unit or pint quantities are converted to SI when one is built.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from symveh.model import Model
from symveh.units import value_to_base_si, value_to_si


@dataclass(frozen=True)
class Excitation:
    """Base class: a scalar signal of time, zero before ``start``.

    Attributes
    ----------
    start : float
        Time the excitation begins [s].
    speed : float or None
        Vehicle speed [m/s] where the shape is defined on the road (bump, sine,
        random road, or a step/ramp given a speed); needed for wheelbase delays.
    """

    start: float = 0.0
    speed: float | None = None

    def __post_init__(self):
        self._to_si()

    def _to_si(self) -> None:
        """Settings given as text with a unit (``"36 km/h"``) or pint quantities, as SI floats.

        Times, speeds, lengths and spatial frequencies convert to s, m/s, m
        and 1/m; an amplitude (a height, a sine's amplitude, a ramp's rate) is
        in the driven input's unit, so it converts to SI base units
        (``"5 cm"`` -> 0.05, ``"2 deg"`` -> 0.0349).
        """
        for f in dataclasses.fields(self):
            raw = getattr(self, f.name)
            if not f.init or raw is None or isinstance(raw, float | int) or f.name in _NOT_QUANTITIES:
                continue
            unit = _FIELD_UNITS.get(f.name)
            value = value_to_base_si(raw, f.name) if unit is None else value_to_si(raw, unit, f.name)
            object.__setattr__(self, f.name, value)

    def value(self, t: np.ndarray) -> np.ndarray:
        """Signal at times ``t`` [s]."""
        raise NotImplementedError

    def rate(self, t: np.ndarray) -> np.ndarray:
        """Time derivative at ``t`` (one-sided at kinks; a step's impulse is in :meth:`jumps`)."""
        raise NotImplementedError

    def breakpoints(self) -> list[float]:
        """Times where the signal or its rate is discontinuous."""
        return [self.start]

    def jumps(self) -> list[tuple[float, float]]:
        """``(time, jump in value)`` of every discontinuity of the signal itself."""
        return []

    def active(self) -> tuple[float, float]:
        """The interval where the signal varies (its rate may be nonzero)."""
        return self.start, np.inf

    @property
    def time_scale(self) -> float:
        """Duration of the shortest feature [s] (``inf`` for a step)."""
        return np.inf

    @property
    def final_value(self) -> float | None:
        """The value the signal settles at, or None when it does not settle."""
        return None

    def describe(self) -> str:
        """One line saying what the excitation is."""
        return type(self).__name__

    def right_track(self) -> Excitation | None:
        """The excitation of the right track when it has one of its own (else None: one profile for both)."""
        return None

    def track_label(self) -> str:
        """How :meth:`InputSignals.describe` names this excitation where it drives some inputs only."""
        return "right track"

    def inputs_of(self, model: Model, targets: list[str], right: list[str]) -> dict[str, Excitation] | None:
        """Input -> its own excitation when each driven input gets one (a table of tracks), else None."""
        return None


#: SI units of the excitations' settings that have a fixed unit (the rest are amplitudes in the input's unit).
_FIELD_UNITS = {"start": "s", "speed": "m/s", "length": "m", "wavelength": "m", "profile_length": "m",
                "n_min": "1/m", "n_max": "1/m"}

#: Settings that are not physical quantities.
_NOT_QUANTITIES = frozenset({"road_class", "seed", "right_seed"})


def as_time_array(t: object) -> np.ndarray:
    """``t`` as a float array (a scalar time gives a 0-d one)."""
    return np.asarray(t, dtype=float)
