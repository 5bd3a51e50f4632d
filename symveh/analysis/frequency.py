"""Frequency responses by two routes: the exact transfer-function coefficients, or the state space.

The coefficient route evaluates ``H(jw) = num(jw) / den(jw)`` on the
generated coefficients (:func:`symveh.numeric.coefficients`) by
:func:`symveh.analysis.rational.evaluate` (even and odd parts in ``w^2``, one
matrix product), vectorized over frequencies and over a batch of designs.  The state-space route
(:mod:`symveh.analysis.state_space_frequency`) takes one eigendecomposition
of A per design and gives every pair at once (measured in
``benchmarks/bench_bode.py``).  :func:`choose_method` holds the rule that picks
one.  Resonance peaks are the exact stationary points of ``|H(jw)|^2``, a
ratio of polynomials in ``w^2``: the positive real roots of ``P' Q - P Q'``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from symveh.analysis import budget
from symveh.analysis.rational import evaluate
from symveh.analysis.results import frd
from symveh.analysis.state_space_frequency import state_space_response
from symveh.errors import SymvehError
from symveh.finite import finite_json
from symveh.model import Model
from symveh.numeric.coefficients import coefficients
from symveh.numeric.parameters import ParameterSet
from symveh.numeric.systems import state_space_matrices
from symveh.transfer_policy import EXPANDED_MAX_DOF

if TYPE_CHECKING:  # python-control is imported lazily: it pulls in matplotlib
    import control

#: The routes a frequency response can take (``method=``; ``symveh bode --method``).
METHODS = ("auto", "coefficients", "state-space")


def choose_method(model: Model, pairs: int = 1, method: str = "auto") -> str:
    """The route that evaluates ``pairs`` input/output pairs of ``model``: the one place the rule lives.

    ``"auto"`` takes the state space (one eigendecomposition of A per design,
    every pair in one matrix product) when

    - more than one pair is asked for at once (all pairs cost about what one
      pair costs), or
    - the model's transfer-function coefficients are evaluated numerically
      (more than :data:`symveh.transfer_policy.EXPANDED_MAX_DOF` coordinates
      and internal states: its generated coefficients are a minor expansion of
      the impedance matrix on every call, which costs more than the whole
      state-space evaluation);

    and otherwise the exact coefficients (small models' expanded polynomials,
    evaluated by :func:`symveh.analysis.rational.evaluate`: faster for one
    pair, and exact to the last coefficient, which is what the resonances are
    computed from).  One pair from the state space is evaluated as the
    rational function of its residues (one eigendecomposition, no per-pole
    basis: :func:`symveh.analysis.state_space_frequency.state_space_response`).

    Parameters
    ----------
    model : Model
    pairs : int
        Number of input/output pairs evaluated together.
    method : str
        ``"auto"``, ``"coefficients"`` or ``"state-space"``; the last two are
        returned as given.

    Returns
    -------
    str
        ``"coefficients"`` or ``"state-space"``.

    Examples
    --------
    >>> from symveh import load_model
    >>> choose_method(load_model("quarter_car")), choose_method(load_model("full_car"))
    ('coefficients', 'state-space')
    """
    if method not in METHODS:
        raise SymvehError(f"unknown frequency-response method {method!r}; give one of {', '.join(METHODS)}.")
    if method != "auto":
        return method
    large = len(model.coordinates) + len(model.states) > EXPANDED_MAX_DOF
    return "state-space" if pairs > 1 or large else "coefficients"


@dataclass(frozen=True)
class Resonance:
    """A local maximum of ``|H(jw)|``."""

    w: float
    f_hz: float
    gain: float
    gain_db: float


@dataclass(frozen=True)
class FrequencyResponse:
    """``H(jw)`` of one input/output pair at frequencies ``w``.

    ``to_control()`` gives a :class:`control.FrequencyResponseData` for
    ``ct.bode_plot``; :func:`frequency_response_data`
    builds one for many pairs at once.

    Attributes
    ----------
    model, input, output : str
    unit : str
        Unit of the gain (output unit / input unit).
    w : numpy.ndarray
        Frequencies [rad/s].
    H : numpy.ndarray of complex, shape (..., len(w))
    num, den : numpy.ndarray or None
        Coefficients (highest power of s first), shape (..., degree + 1);
        None when ``H`` came from the state space without them.
    method : str
        The route that evaluated ``H``: ``"coefficients"`` or ``"state-space"``.
    """

    model: str
    input: str
    output: str
    unit: str
    w: np.ndarray
    H: np.ndarray
    num: np.ndarray | None
    den: np.ndarray | None
    method: str = "coefficients"

    @property
    def f_hz(self) -> np.ndarray:
        """Frequencies [Hz]."""
        return self.w / (2 * np.pi)

    @property
    def magnitude(self) -> np.ndarray:
        """``|H|`` in the gain's unit."""
        return np.abs(self.H)

    @property
    def magnitude_db(self) -> np.ndarray:
        """``20 log10 |H|`` [dB]."""
        with np.errstate(divide="ignore"):
            return 20 * np.log10(np.abs(self.H))

    @property
    def phase(self) -> np.ndarray:
        """Phase [rad], unwrapped along frequency; NaN where the gain is unbounded (on an undamped pole)."""
        angle = np.angle(self.H)
        bad = ~np.isfinite(self.H)
        if not bad.any():
            return np.unwrap(angle, axis=-1)
        # Unwrap across the undefined points (each takes its neighbour's value), then mark them.
        idx = np.where(~bad, np.arange(angle.shape[-1]), 0)
        idx = np.maximum.accumulate(idx, axis=-1)
        filled = np.take_along_axis(np.where(bad, 0.0, angle), idx, axis=-1)
        return np.where(bad, np.nan, np.unwrap(filled, axis=-1))

    @property
    def phase_deg(self) -> np.ndarray:
        """Phase [deg], unwrapped along frequency."""
        return np.degrees(self.phase)

    def resonances(self) -> list[Resonance]:
        """Exact resonance peaks (one design): local maxima of ``|H|`` at ``w > 0``."""
        if self.num is None:
            raise SymvehError("resonances are the exact stationary points of the coefficients, and this response was "
                              "evaluated from the state space without them; ask for method='coefficients'.")
        if self.num.ndim != 1:
            raise SymvehError("resonances are for one design; pick one from the batch first.")
        return resonances(self.num, self.den)

    def to_control(self) -> control.FrequencyResponseData | list[control.FrequencyResponseData]:
        """This response as a :class:`control.FrequencyResponseData` (``ct.bode_plot`` takes it).

        Returns
        -------
        control.FrequencyResponseData or list of it
            SISO, input and output named after the model's signals, frequencies
            ``omega`` in rad/s (python-control's unit; ``w`` here is rad/s too).
            A batch of designs gives a list, one per design in C order of the
            batch axes: an FRD has no trace axis.

        Examples
        --------
        >>> from symveh import load_model
        >>> G = frequency_response(load_model("smd"), "F", "x", [1.0, 10.0]).to_control()
        >>> G.input_labels, G.output_labels
        (['F'], ['x'])
        """
        name = f"{self.model}:{self.input}->{self.output}"
        if self.H.ndim == 1:  # copies: the FRD holds what it is given (symveh.analysis.results.frd)
            return frd(self.H[None, None].copy(), self.w.copy(), [self.input], [self.output], name)
        rows = self.H.reshape(-1, self.H.shape[-1])
        return [frd(h[None, None].copy(), self.w.copy(), [self.input], [self.output], f"{name}[{i}]")
                for i, h in enumerate(rows)]

    def to_json(self) -> dict:
        """The JSON contract of ``symveh bode`` (one design).

        A value that is not a finite number (an unbounded gain on an undamped
        pole, a zero gain in dB) is ``None``, and ``non_finite`` says how many
        and why.
        """
        data = {
            "model": self.model, "input": self.input, "output": self.output, "unit": self.unit,
            "w_rad_s": np.ravel(self.w).tolist(), "f_hz": np.ravel(self.f_hz).tolist(),
            "magnitude": np.ravel(self.magnitude).tolist(), "magnitude_db": np.ravel(self.magnitude_db).tolist(),
            "phase_deg": np.ravel(self.phase_deg).tolist(),
            "num": self.num.tolist(), "den": self.den.tolist(), "method": self.method,
            "resonances": [{k: float(v) for k, v in r.__dict__.items()} for r in self.resonances()],
        }
        bad = int(np.sum(~np.isfinite(self.magnitude_db)))
        unbounded = int(np.sum(~np.isfinite(self.magnitude)))
        why = [f"{unbounded} of {self.w.size} gains unbounded (an undamped pole on the imaginary axis)"] if unbounded else []
        why += [f"{bad - unbounded} zero, -inf dB (a zero there, or a gain below the float range)"] if bad > unbounded else []
        why += ["a resonance on an undamped pole has an unbounded gain"] if any(
            not np.isfinite(r.gain) for r in self.resonances()) else []
        return finite_json(data, "not finite numbers, null here: " + "; ".join(why) if why else None)


def frequency_grid(w_min: float, w_max: float, points: int) -> np.ndarray:
    """``points`` log-spaced frequencies from ``w_min`` to ``w_max`` (rad/s), the size checked first."""
    if not (np.isfinite(w_min) and np.isfinite(w_max) and 0 < w_min < w_max):
        raise SymvehError(f"frequency range {w_min!r} to {w_max!r} rad/s is empty or not finite; give finite "
                          "0 < --f-min < --f-max.")
    if int(points) != points or points < 2:
        raise SymvehError(f"{points!r} frequencies: give a whole number of at least 2, e.g. --points 500.")
    return np.geomspace(w_min, w_max, budget.frequency_points(points))


def _squared_magnitude_poly(c: np.ndarray) -> np.ndarray:
    """Coefficients in ``x = w^2`` (highest first) of ``|c(jw)|^2``, ``c`` highest power of s first."""
    asc = np.asarray(c, dtype=float)[::-1]              # asc[p]: coefficient of s^p
    p = np.arange(asc.size)
    sign = np.where((p // 2) % 2 == 0, 1.0, -1.0)       # j^p = sign * (1 or j)
    re = np.where(p % 2 == 0, sign * asc, 0.0)
    im = np.where(p % 2 == 1, sign * asc, 0.0)
    sq = np.convolve(re, re) + np.convolve(im, im)       # ascending in w; odd powers vanish
    return np.trim_zeros(sq[::2][::-1], "f")


def _frequency_scale(den: np.ndarray) -> float:
    """``w0``, the geometric mean of the magnitudes of the roots of ``den`` (its lowest and highest non-zero terms).

    With ``s = w0 sigma`` the coefficients of a high-degree polynomial come within a few decades of
    each other instead of a few hundred (a 20-mass chain: 1e0 to 1e90), so ``|H|^2`` and its
    derivative stay finite.  Computed in logarithms, so the ratio itself never overflows.
    """
    nz = np.flatnonzero(den)
    if nz.size < 2:
        return 1.0
    hi, lo = nz[0], nz[-1]                              # highest first: position -> power len - 1 - position
    return float(np.exp((np.log(abs(den[lo])) - np.log(abs(den[hi]))) / (lo - hi)))


def _scaled(c: np.ndarray, w0: float) -> tuple[np.ndarray, float]:
    """Coefficients of ``c(w0 sigma)`` divided by their largest magnitude, and the log of that divisor."""
    power = np.arange(c.size - 1, -1, -1, dtype=float)
    with np.errstate(divide="ignore"):
        logs = np.log(np.abs(c)) + power * np.log(w0)
    top = float(np.max(logs[np.isfinite(logs)])) if np.isfinite(logs).any() else 0.0
    return np.sign(c) * np.exp(logs - top), top


def resonances(num: np.ndarray, den: np.ndarray) -> list[Resonance]:
    """Local maxima of ``|num(jw)/den(jw)|`` over ``w > 0``, exact up to polynomial root finding.

    The polynomials are first written in ``sigma = w / w0`` (:func:`_frequency_scale`) and
    normalized, so that long chains (degree 40 and more) neither overflow nor lose the peaks.

    Parameters
    ----------
    num, den : array_like
        Coefficients, highest power of s first.

    Returns
    -------
    list of Resonance
        Ascending in frequency.
    """
    num, den = np.trim_zeros(np.asarray(num, dtype=float), "f"), np.trim_zeros(np.asarray(den, dtype=float), "f")
    if num.size == 0 or den.size == 0:
        return []
    w0 = _frequency_scale(den)
    (n_s, log_n), (d_s, log_d) = _scaled(num, w0), _scaled(den, w0)
    P, Q = _squared_magnitude_poly(n_s), _squared_magnitude_poly(d_s)
    crit = np.polysub(np.polymul(np.polyder(P), Q), np.polymul(P, np.polyder(Q)))
    crit = np.trim_zeros(crit, "f")
    if crit.size < 2:
        return []
    crit = crit / np.max(np.abs(crit))
    roots = np.roots(crit)
    scale = max(1.0, float(np.max(np.abs(roots)))) if roots.size else 1.0
    x = np.sort(roots[(np.abs(roots.imag) <= 1e-7 * scale) & (roots.real > 0)].real)  # x = sigma^2
    peaks = []
    for xi in x:
        with np.errstate(divide="ignore"):  # an undamped pole: an unbounded peak
            f = np.polyval(P, xi) / np.polyval(Q, xi)
        if not f > 0:  # |H|^2 at or below 0: rounding far down a long chain's tail, not a peak
            continue
        lo, hi = xi * (1 - 1e-4), xi * (1 + 1e-4)
        if f >= np.polyval(P, lo) / np.polyval(Q, lo) and f >= np.polyval(P, hi) / np.polyval(Q, hi):
            w = float(w0 * np.sqrt(xi))
            with np.errstate(over="ignore"):
                g = float(np.sqrt(f) * np.exp(log_n - log_d))
            peaks.append(Resonance(w, w / (2 * np.pi), g, float(20 * np.log10(g))))
    return peaks


def frequency_response(
    model: Model,
    input: str,
    output: str,
    w: np.ndarray | None = None,
    params: Mapping[str, object] | ParameterSet | None = None,
    hz: bool = False,
    method: str = "auto",
) -> FrequencyResponse:
    """``output/input`` of ``model`` at frequencies ``w``, from the exact TF coefficients or the state space.

    Parameters
    ----------
    model : Model
    input, output : str
    w : array_like, optional
        Frequencies, rad/s (or Hz with ``hz=True``); default 1000 points
        log-spaced from 0.1 to 1000 rad/s.
    params : mapping or ParameterSet, optional
        Overrides; an array value makes a batch (H gets leading axes).
    hz : bool
        Whether ``w`` is given in Hz.
    method : str
        ``"auto"`` (the rule of :func:`choose_method`), ``"coefficients"`` or
        ``"state-space"`` (then ``num`` and ``den`` are None).

    Returns
    -------
    FrequencyResponse

    Examples
    --------
    >>> from symveh import load_model
    >>> r = frequency_response(load_model("smd"), "F", "x", [0.0])
    >>> float(r.magnitude[0])  # 1/k
    0.0025
    """
    j, k = model.input_index(input), model.output_index(output)
    route = choose_method(model, 1, method)
    w = _frequencies(w, hz)
    unit = f"({model.outputs[k].unit})/({model.inputs[j].unit})"
    if route == "coefficients":
        num, den = coefficients(model, input, output, params)
        budget.frequency_points(w.size, int(np.prod(np.shape(den)[:-1], dtype=float)))
        return FrequencyResponse(model.name, input, output, unit, w, evaluate(num, den, w), num, den)
    H = _state_space_pairs(model, [j], [k], w, params)[..., 0, 0, :]
    return FrequencyResponse(model.name, input, output, unit, w, H, None, None, "state-space")


def _frequencies(w: np.ndarray | None, hz: bool) -> np.ndarray:
    """The frequency grid in rad/s (the default grid, or ``w`` converted and checked)."""
    w = np.logspace(-1, 3, 1000) if w is None else np.asarray(w, dtype=float)
    if hz:
        w = 2 * np.pi * w
    if w.size and not (w.min() >= 0 and np.isfinite(w.max())):  # a nan fails both: two reductions, no temporaries
        raise SymvehError("frequencies must be finite and not negative; give 0 <= w < inf.")
    return w


def _state_space_pairs(model: Model, inputs: Sequence[int], outputs: Sequence[int], w: np.ndarray,
                       params: Mapping[str, object] | ParameterSet | None) -> np.ndarray:
    """``H`` of the chosen input and output indices from the generated state space, (..., p, m, len(w))."""
    pset = ParameterSet.of(model, params)
    designs = math.prod(pset.shape)
    budget.frequency_points(w.size, designs * len(inputs) * len(outputs))
    A, B, C, D = state_space_matrices(model, pset)
    if len(inputs) == len(outputs) == 1:  # one pair: slices, not fancy indexing
        (j,), (k,) = inputs, outputs
        return state_space_response(A, B[..., :, j:j + 1], C[..., k:k + 1, :], D[..., k:k + 1, j:j + 1], np.ravel(w))
    ins, outs = np.asarray(inputs), np.asarray(outputs)
    return state_space_response(A, B[..., :, ins], C[..., outs, :], D[..., outs[:, None], ins], np.ravel(w))


def transmissibility(model: Model, input: str, output: str, w: np.ndarray | None = None,
                     params: Mapping[str, object] | None = None, hz: bool = False) -> np.ndarray:
    """``|output/input|`` for an output in the input's unit (road to body heave, say)."""
    j, k = model.input_index(input), model.output_index(output)
    if model.outputs[k].unit != model.inputs[j].unit:
        raise SymvehError(f"transmissibility needs an output in the input's unit; {output} is in "
                          f"{model.outputs[k].unit} and {input} in {model.inputs[j].unit}; pick an output in "
                          f"{model.inputs[j].unit}.")
    return frequency_response(model, input, output, w, params, hz).magnitude


def frequency_response_data(
    model: Model,
    inputs: Sequence[str] | None = None,
    outputs: Sequence[str] | None = None,
    w: np.ndarray | None = None,
    params: Mapping[str, object] | None = None,
    hz: bool = False,
    method: str = "auto",
) -> control.FrequencyResponseData:
    """A MIMO :class:`control.FrequencyResponseData` of many input/output pairs at once.

    More than one pair is evaluated from the state space by default (one
    eigendecomposition for all of them, :func:`choose_method`); with
    ``method="coefficients"`` every pair comes from its exact
    impedance-matrix coefficients by :func:`frequency_response`.

    Parameters
    ----------
    model : Model
    inputs, outputs : sequence of str, optional
        The pairs' inputs and outputs (default all of the model's).
    w : array_like, optional
        Frequencies in rad/s (in Hz with ``hz=True``); default 1000 points
        log-spaced from 0.1 to 1000 rad/s.
    params : mapping, optional
        Parameter overrides (one design: scalars only).
    hz : bool
        Whether ``w`` is given in Hz.
    method : str
        ``"auto"``, ``"coefficients"`` or ``"state-space"``.

    Returns
    -------
    control.FrequencyResponseData
        Response of shape ``(len(outputs), len(inputs), len(w))``, frequencies
        ``omega`` always in rad/s, signals named after the model's.

    Examples
    --------
    >>> from symveh import load_model
    >>> G = frequency_response_data(load_model("quarter_car"), outputs=["z_s", "travel"], w=[1.0, 10.0])
    >>> G.output_labels, G.input_labels
    (['z_s', 'travel'], ['z_r'])
    """
    ins = list(inputs) if inputs is not None else [u.name for u in model.inputs]
    outs = list(outputs) if outputs is not None else [y.name for y in model.outputs]
    if not ins or not outs:
        raise SymvehError("no input/output pairs were asked for; give at least one input and one output.")
    pset = ParameterSet.of(model, params)
    if pset.shape:
        raise SymvehError("frequency_response_data is for one design; give scalar parameter values.")
    if choose_method(model, len(ins) * len(outs), method) == "state-space":
        omega = _frequencies(w, hz)
        H = _state_space_pairs(model, [model.input_index(u) for u in ins], [model.output_index(y) for y in outs],
                               omega, pset)
        return frd(H, omega, ins, outs, model.name)
    H, omega = None, None
    for k, out in enumerate(outs):
        for j, inp in enumerate(ins):
            r = frequency_response(model, inp, out, w, pset, hz, method="coefficients")
            if H is None:
                omega = r.w
                H = np.empty((len(outs), len(ins), omega.size), dtype=complex)
            H[k, j] = r.H
    return frd(H, omega, ins, outs, model.name)
