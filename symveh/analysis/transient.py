"""Transient measures of a step or ramp response.

All times are measured from the start of the input (``t0``) and found by
linear interpolation between samples.  ``control.step_info`` defines rise
time, settling time, overshoot, peak and peak time the same way but reports
sample times without interpolation, so the two agree to within a sample.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import scipy.linalg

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
    rise_time_0_100 : float
        From the start of the input to the first time ``y`` reaches the final
        value (0 to 100 %, the rise time of underdamped responses) [s]; ``nan``
        when ``y`` never passes it (an overdamped or critically damped
        response only approaches it), and ``note`` says so.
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

    When the final value is zero (a suspension travel after a road step), or
    within ``1e-9 |peak|`` of it (the noise floor of a simulation), the
    fractions of the final value are undefined: those measures are ``nan``,
    the settling band is taken relative to ``|peak|`` instead, and ``note``
    says so.
    note : str
        Why measures are ``nan`` (empty when none is).
    """

    final_value: float
    delay_time: float
    rise_time: float
    rise_time_0_100: float
    response_time: float
    peak_time: float
    peak: float
    overshoot_percent: float
    settling_time_2: float
    settling_time_5: float
    note: str = ""

    def to_json(self) -> dict:
        """Plain floats (``nan`` becomes ``None``); ``note`` says why measures are missing, when they are."""
        data = {k: (None if v is None or not np.isfinite(v) else float(v))
                for k, v in asdict(self).items() if k != "note"}
        return data | ({"note": self.note} if self.note else {})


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
    """Delay, rise (10-90 % and 0-100 %), response, peak and settling times and overshoot of a step response.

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
    if not (np.all(np.isfinite(y)) and np.isfinite(t0) and (final_value is None or np.isfinite(final_value))):
        nan = np.nan
        return TransientMeasures(nan, nan, nan, nan, nan, nan, nan, nan, nan, nan,
                                 note="the response or its final value is not finite: no measures")
    keep = t >= t0
    if np.count_nonzero(keep) < 2:
        nan = np.nan
        return TransientMeasures(nan, nan, nan, nan, nan, nan, nan, nan, nan, nan,
                                 note=f"the input starts at {t0:g} s, after the last sample: nothing to measure")
    t, y = t[keep] - t0, y[keep] - initial_value
    final = float(y[-1]) if final_value is None else float(final_value) - initial_value
    ipk = int(np.argmax(np.abs(y)))
    peak, peak_time = float(y[ipk]), float(t[ipk])
    # A simulation's rounding reaches about 1e-12 of its peak; a final change below 1e-9 of it is noise.
    if abs(final) <= 1e-9 * abs(peak) or peak == 0:
        band = abs(peak)
        return TransientMeasures(initial_value, np.nan, np.nan, np.nan, np.nan, peak_time, peak + initial_value, np.nan,
                                 _settling(t, y, 0.0, 0.02 * band), _settling(t, y, 0.0, 0.05 * band),
                                 note="the step leaves this output where it started (final value 0 to within "
                                      "the noise floor of the computation): delay, rise, response time and "
                                      "overshoot are undefined; settling is within 2 % / 5 % of the peak")
    sign = np.sign(final)
    t10, t90 = _first_crossing(t, y, 0.1 * final, sign), _first_crossing(t, y, 0.9 * final, sign)
    over = abs(peak) - abs(final)
    # Reaching the final value takes passing it: a monotone approach touches it only at rounding level.
    passes = np.sign(peak) == sign and over > 1e-9 * abs(final)
    t100 = _first_crossing(t, y, final, sign) if passes else np.nan
    note = "" if passes else ("the response approaches its final value without passing it (no overshoot): "
                              "the 0-100 % rise time is undefined")
    return TransientMeasures(
        final_value=final + initial_value,
        delay_time=_first_crossing(t, y, 0.5 * final, sign),
        rise_time=t90 - t10,
        rise_time_0_100=t100,
        response_time=_first_crossing(t, y, (1 - np.exp(-1)) * final, sign),
        peak_time=peak_time,
        peak=peak + initial_value,
        overshoot_percent=100 * over / abs(final) if over > 0 and np.sign(peak) == sign else 0.0,
        settling_time_2=_settling(t, y, final, 0.02 * abs(final)),
        settling_time_5=_settling(t, y, final, 0.05 * abs(final)),
        note=note,
    )


@dataclass(frozen=True)
class FinalValues:
    """Settled outputs of a linear system for a constant input, output by output.

    Attributes
    ----------
    values : numpy.ndarray
        The settled value of each output; ``nan`` where it has none.
    reasons : tuple of str
        Why an output has no final value (``""`` where it has one).
    at_noise_floor : numpy.ndarray of bool
        Outputs whose settled change is below the computation's noise floor:
        their value is set to exactly 0, and measures relative to it are undefined.
    """

    values: np.ndarray
    reasons: tuple[str, ...]
    at_noise_floor: np.ndarray


def _stable(eigenvalues: np.ndarray, scale: float) -> np.ndarray:
    # Clearly in the left half plane: beyond the rounding of a zero eigenvalue (eps |A|) and of the others.
    eps = np.finfo(float).eps
    return eigenvalues.real < -np.maximum(1e-9 * np.abs(eigenvalues), 1e3 * eps * scale)


def settled_outputs(A: np.ndarray, B: np.ndarray, C: np.ndarray, D: np.ndarray, u_final: np.ndarray) -> FinalValues:
    """Final values ``y(inf)`` of ``x' = A x + B u`` from rest under a constant ``u_final``, per output.

    The state space is split into its stable modes and the rest (free rigid-body
    modes, integrators, unstable modes) by an ordered Schur form and a Sylvester
    equation that decouples the two blocks.  An output settles when the rest
    neither receives the input nor shows in it (its Markov parameters through
    the non-stable block vanish): the lateral position and heading of a
    single-track model drift, its yaw rate and sideslip settle.  Its value is then
    ``(D - C1 T11^-1 B1) u`` on the stable block alone.

    Parameters
    ----------
    A, B, C, D : numpy.ndarray
        One design's state space.
    u_final : numpy.ndarray
        The constant input.

    Returns
    -------
    FinalValues
    """
    A, B, C, D = (np.asarray(m, dtype=float) for m in (A, B, C, D))
    b, d = B @ u_final, D @ u_final
    n, p = A.shape[0], C.shape[0]
    if not (np.all(np.isfinite(A)) and np.all(np.isfinite(b)) and np.all(np.isfinite(C))):
        return FinalValues(np.full(p, np.nan), ("the state space is not finite at these parameters",) * p,
                           np.zeros(p, bool))
    scale = max(float(np.linalg.norm(A, 1)), 1e-300)
    T, U, k = scipy.linalg.schur(A, output="complex", sort=lambda lam: _stable(np.asarray(lam), scale))
    T11, T12, T22 = T[:k, :k], T[:k, k:], T[k:, k:]
    # Decouple: [[T11, T12], [0, T22]] = S diag(T11, T22) S^-1 with S = [[I, X], [0, I]], T11 X - X T22 = -T12.
    X = scipy.linalg.solve_sylvester(T11, -T22, -T12) if 0 < k < n else np.zeros((k, n - k))
    bt, ct = U.conj().T @ b, C @ U
    b1, b2 = bt[:k] - X @ bt[k:], bt[k:]                # S^-1 U^H b
    c1, c2 = ct[:, :k], ct[:, :k] @ X + ct[:, k:]       # C U S
    values, reasons, noise = np.empty(p), [], np.zeros(p, bool)
    x1 = -np.linalg.solve(T11, b1) if k else np.zeros(0)
    if k == n:  # every mode stable: the plain real solve is the most accurate (a stiff tyre loses digits in Schur)
        T11, c1, x1 = A, C, -np.linalg.solve(A, b)
    # The noise floor of the settled value: rounding amplified by the stable block's conditioning.
    cond = np.linalg.cond(T11) if k else 1.0
    eps = np.finfo(float).eps
    lam = np.diag(T22)
    # Rounding scale of the non-stable block's Markov parameters: the output's and the input's size,
    # amplified by the decoupling and by powers of the block.
    grow = max(1.0, float(np.linalg.norm(T22))) if n > k else 1.0
    unit = (1.0 + float(np.linalg.norm(X))) * float(np.linalg.norm(b))
    for i in range(p):
        tol = 1e-8 * float(np.linalg.norm(C[i])) * unit
        seen, term = False, b2
        for j in range(n - k):
            seen = seen or abs(c2[i] @ term) > tol * grow**j
            term = T22 @ term
        if seen:
            kind = "an unstable mode" if np.any(lam.real > 1e-9 * scale) else "a free (rigid-body or integrating) mode"
            values[i] = np.nan
            reasons.append(f"it follows {kind} that a constant input moves without bound, so it never settles")
            continue
        value = complex(c1[i] @ x1 + d[i]).real
        floor = 10 * eps * cond * (float(np.linalg.norm(C[i]) * np.linalg.norm(x1)) + float(np.abs(D[i]) @ np.abs(u_final)))
        if abs(value) <= floor:
            value, noise[i] = 0.0, True
        values[i] = value
        reasons.append("")
    return FinalValues(values, tuple(reasons), noise)


def final_outputs(A: np.ndarray, B: np.ndarray, C: np.ndarray, D: np.ndarray, u_final: np.ndarray) -> np.ndarray:
    """Settled outputs ``(D - C A^-1 B) u_final`` for a constant input, every output required to settle.

    See :func:`settled_outputs` for outputs that may not settle (it says why per output).
    """
    final = settled_outputs(A, B, C, D, u_final)
    for reason in final.reasons:
        if reason:
            raise SymvehError(f"an output has no settled value: {reason}; ask only for outputs that settle.")
    return final.values
