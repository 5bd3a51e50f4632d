"""Transient measures of a step or ramp response.

All times are measured from the start of the input (``t0``) and found by
linear interpolation between samples.  ``control.step_info`` defines rise
time, settling time, overshoot, peak and peak time the same way but reports
sample times without interpolation, so the two agree to within a sample.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from symveh.errors import SymvehError


@dataclass(frozen=True)
class TransientMeasures:
    """Measures of one response ``y(t)`` to a step (or a ramp that levels off).

    Attributes
    ----------
    final_value : float
        The value ``y`` settles at (given, or the last sample).
    delay_time : float
        First time ``y`` reaches 50 % of the final value [s].
    rise_time : float
        From 10 % to 90 % of the final value (first crossings) [s].
    response_time : float
        First time ``y`` reaches ``1 - 1/e`` (63.2 %) of the final value [s].
    peak_time : float
        Time of the largest ``|y|`` [s].
    peak : float
        ``y`` at the peak time.
    overshoot_percent : float
        ``100 (|peak| - |final|) / |final|`` when the peak passes the final value, else 0.
    settling_time_2, settling_time_5 : float
        Time after which ``y`` stays within 2 % (5 %) of the final value [s]:
        the last exit from the band, interpolated; ``nan`` if it never settles.

    When the final value is zero (a suspension travel after a road step) the
    fractions of the final value are undefined: those measures are ``nan`` and
    the settling band is taken relative to ``|peak|`` instead.
    """

    final_value: float
    delay_time: float
    rise_time: float
    response_time: float
    peak_time: float
    peak: float
    overshoot_percent: float
    settling_time_2: float
    settling_time_5: float

    def to_json(self) -> dict:
        """Plain floats (``nan`` becomes ``None``)."""
        return {k: (None if v is None or not np.isfinite(v) else float(v)) for k, v in asdict(self).items()}


def _first_crossing(t: np.ndarray, y: np.ndarray, level: float, sign: float) -> float:
    """First time ``sign * (y - level)`` reaches 0, interpolated."""
    above = np.nonzero(sign * (y - level) >= 0)[0]
    if above.size == 0:
        return np.nan
    i = above[0]
    if i == 0:
        return float(t[0])
    y0, y1 = y[i - 1], y[i]
    return float(t[i - 1] + (t[i] - t[i - 1]) * (level - y0) / (y1 - y0))


def _settling(t: np.ndarray, y: np.ndarray, target: float, band: float) -> float:
    """Last time ``|y - target|`` leaves ``band``, interpolated; nan if still outside at the end."""
    err = np.abs(y - target) - band
    outside = np.nonzero(err > 0)[0]
    if outside.size == 0:
        return float(t[0])
    i = outside[-1]
    if i == len(y) - 1:
        return np.nan
    e0, e1 = err[i], err[i + 1]
    return float(t[i] + (t[i + 1] - t[i]) * e0 / (e0 - e1))


def transient_measures(t: np.ndarray, y: np.ndarray, final_value: float | None = None, t0: float = 0.0,
                       initial_value: float = 0.0) -> TransientMeasures:
    """Delay, rise, response, peak and settling times and overshoot of a step response.

    Parameters
    ----------
    t, y : array_like
        Samples of one response (1-D, same length).
    final_value : float, optional
        The settled value (for a model, ``dc gain x step height``); the last
        sample when omitted.
    t0 : float
        When the input started [s]; every time is measured from it.
    initial_value : float
        ``y`` before the input (0 about static equilibrium).

    Returns
    -------
    TransientMeasures

    Examples
    --------
    >>> t = np.linspace(0, 10, 10001)
    >>> m = transient_measures(t, 1 - np.exp(-t))
    >>> round(m.response_time, 3)
    1.0
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    if t.ndim != 1 or y.shape != t.shape or t.size < 2:
        raise SymvehError("transient measures need one response: 1-D t and y of the same length (two samples or more).")
    keep = t >= t0
    t, y = t[keep] - t0, y[keep] - initial_value
    final = float(y[-1]) if final_value is None else float(final_value) - initial_value
    ipk = int(np.argmax(np.abs(y)))
    peak, peak_time = float(y[ipk]), float(t[ipk])
    if abs(final) <= 1e-12 * max(abs(peak), 1e-300):
        band = abs(peak)
        return TransientMeasures(initial_value, np.nan, np.nan, np.nan, peak_time, peak + initial_value, np.nan,
                                 _settling(t, y, 0.0, 0.02 * band), _settling(t, y, 0.0, 0.05 * band))
    sign = np.sign(final)
    t10, t90 = _first_crossing(t, y, 0.1 * final, sign), _first_crossing(t, y, 0.9 * final, sign)
    over = abs(peak) - abs(final)
    return TransientMeasures(
        final_value=final + initial_value,
        delay_time=_first_crossing(t, y, 0.5 * final, sign),
        rise_time=t90 - t10,
        response_time=_first_crossing(t, y, (1 - np.exp(-1)) * final, sign),
        peak_time=peak_time,
        peak=peak + initial_value,
        overshoot_percent=100 * over / abs(final) if over > 0 and np.sign(peak) == sign else 0.0,
        settling_time_2=_settling(t, y, final, 0.02 * abs(final)),
        settling_time_5=_settling(t, y, final, 0.05 * abs(final)),
    )


def final_outputs(A: np.ndarray, B: np.ndarray, C: np.ndarray, D: np.ndarray, u_final: np.ndarray) -> np.ndarray:
    """Settled outputs ``(D - C A^-1 B) u_final`` of a stable system for a constant input."""
    try:
        x = -np.linalg.solve(A, B @ u_final)
    except np.linalg.LinAlgError:
        raise SymvehError("the state matrix is singular (a free rigid-body mode), so a step has no settled value; "
                          "give the final value explicitly.") from None
    return C @ x + D @ u_final
