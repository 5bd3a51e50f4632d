"""Requirements evaluated on a closed loop for a whole batch of gain sets at once.

Every gain set's poles come from the eigenvalues of its closed-loop ``A``
(from the loop's generated code, batched over the parameter arrays), and the
set is judged on its minimal realization (:mod:`symveh.control.minimal`): a
mode no input reaches or no output sees is removed and named, the remaining
poles make the verdict.  An unstable set is reported unstable and never
simulated; a marginally stable one (a remaining pole on the imaginary axis) is
simulated, and its requirements count only when its response stays bounded
over the simulated time (one with a remaining pole at 0 has no equilibrium:
its final value, for ``band`` and ``settle``, is the mean of the second half
of its run).  For a road step into a
single road input the stable sets' responses are exact sums of modes,
``y(t) = y_ss + sum_i r_i exp(lambda_i t)`` with ``r = (C V) (Lambda^-1 V^-1 B h)``,
advanced sample by sample as ``z <- z exp(lambda dt)`` for every set together
(nothing of size sets x samples is held).  Sets whose eigenvectors are close to
defective, and every other input (a bump, a random road, several delayed
contacts), go through :func:`symveh.analysis.simulate.simulate_linear` in chunks.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from symveh.analysis.roads import Step, apply_excitation
from symveh.analysis.simulate import simulate_linear
from symveh.control.minimal import MARGINAL, STABLE, UNSTABLE, exact_point, loop_modes
from symveh.control.requirements import Requirement
from symveh.derivation import derive
from symveh.errors import SymvehError
from symveh.model import Model
from symveh.numeric.loader import load_generated
from symveh.numeric.parameters import ParameterSet
from symveh.units import value_to_si

#: Eigenvector matrices worse conditioned than this are simulated instead of summed mode by mode.
_COND = 1e8
#: Designs per simulate_linear call on the fallback route.
_CHUNK = 256
#: A marginal loop's response grows when its largest |y| over the second half of the run exceeds this
#: times that over the first half (a ramp gives 2, a bounded oscillation about 1).
_GROWTH = 1.5


@dataclass(frozen=True)
class Evaluation:
    """Requirements evaluated for a batch of designs.

    Attributes
    ----------
    stable : numpy.ndarray of bool, shape (N,)
        Every pole of the minimal realization has a negative real part.
    poles : numpy.ndarray of complex, shape (N, n)
        Every eigenvalue of the closed-loop ``A``, ascending real part; ``hidden``
        marks those the minimal realization drops.
    values : numpy.ndarray, shape (N, R)
        Each requirement's measured value (NaN when unstable or not measurable:
        a response that never settles in the simulated time).
    met : numpy.ndarray of bool, shape (N, R)
    margin : numpy.ndarray, shape (N,)
        ``min_r (bound_r - value_r) / bound_r``: positive when every requirement
        is met, ``-inf`` for an unstable set or one that never settles.
    peak, peak_time : numpy.ndarray, shape (N,)
        Largest ``|y|`` of the first requirement's output and when (NaN when unstable).
    settling_time : numpy.ndarray, shape (N,)
        Settling time of that output into the first requirement's band; NaN when it
        has no band, never settles in the simulated time or the set is unstable.
    t_end, dt : float
    verdict : numpy.ndarray of str, shape (N,)
        ``"stable"``, ``"marginally stable"`` or ``"unstable"`` (see :mod:`symveh.control.minimal`).
    uncontrollable, unobservable : numpy.ndarray of bool, shape (N, n)
        Which of ``poles`` no input reaches / no output sees (removed from the verdict).
    bounded : numpy.ndarray of bool, shape (N,)
        The simulated response stayed bounded (always true for a stable set, false for an
        unstable one; measured for a marginal one).  A marginal set that grows meets no
        requirement.
    """

    stable: np.ndarray
    poles: np.ndarray
    values: np.ndarray
    met: np.ndarray
    margin: np.ndarray
    peak: np.ndarray
    peak_time: np.ndarray
    settling_time: np.ndarray
    t_end: float
    dt: float
    verdict: np.ndarray | None = None
    uncontrollable: np.ndarray | None = None
    unobservable: np.ndarray | None = None
    bounded: np.ndarray | None = None

    def __post_init__(self) -> None:
        # Callers that judge stability themselves (the sampled loop) give only `stable`.
        if self.verdict is None:
            object.__setattr__(self, "verdict", np.where(self.stable, STABLE, UNSTABLE))
        for name in ("uncontrollable", "unobservable"):
            if getattr(self, name) is None:
                object.__setattr__(self, name, np.zeros(np.shape(self.poles), dtype=bool))
        if self.bounded is None:
            object.__setattr__(self, "bounded", np.asarray(self.stable, dtype=bool).copy())

    @property
    def hidden(self) -> np.ndarray:
        """Poles removed from the minimal realization (uncontrollable or unobservable), shape (N, n)."""
        return self.uncontrollable | self.unobservable

    @property
    def marginal(self) -> np.ndarray:
        """Sets with no remaining pole in the right half-plane and one on the imaginary axis, shape (N,)."""
        return self.verdict == MARGINAL


def default_t_end(requirements: Sequence[Requirement]) -> float:
    """Twice the latest time any requirement names, at least 10 s after the latest start."""
    times = [r.bound for r in requirements if r.kind == "settle"] + [r.after for r in requirements if r.after]
    start = max(r.road.start for r in requirements)
    return float(start + max([10.0, *(2 * x for x in times)]))


@dataclass
class _Stats:
    """Running statistics of one output for a batch (what the requirements need)."""

    peak: np.ndarray
    peak_time: np.ndarray
    sumsq: np.ndarray
    count: int
    last_out: dict          # band -> last sample time outside the band (NaN: never)
    after_max: dict         # (band, after) -> largest |y - final| from start + after on
    band_max: np.ndarray    # largest |y - final| from the start on
    final: np.ndarray
    last_time: float


def _stats_modal(lam, V, B, C, D, u_index: int, y_index: int, height: float, start: float, t_end: float, dt: float,
                 bands: list, afters: list, hidden: np.ndarray | None = None) -> _Stats:
    """Step-response statistics by the modal sum, for designs with well-conditioned eigenvectors.

    ``hidden`` (N, n) marks modes of ``lam`` that no input reaches or no output sees: their
    residues are zero in exact arithmetic and are set so (a hidden mode at 0 would divide by 0).
    """
    N = lam.shape[0]
    b = B[:, :, u_index] * height                                  # (N, n)
    with np.errstate(divide="ignore", invalid="ignore"):
        w = np.linalg.solve(V, b[..., None])[..., 0] / lam         # Lambda^-1 V^-1 B h
        r = np.einsum("ki,kij->kj", C[:, y_index, :].astype(complex), V) * w       # residues of the modes
    if hidden is not None:
        r = np.where(hidden, 0, r)
    final = np.real(D[:, y_index, u_index] * height - r.sum(axis=1))
    # Conjugate pairs: keep the upper mode of each, doubled (y is real); the lower one's residue goes to zero.
    upper = lam.imag > 0
    lower = lam.imag < 0
    r = np.where(upper, 2 * r, np.where(lower, 0, r))
    keep = np.argsort(lower, axis=1, kind="stable")[:, : int(np.max(np.sum(~lower, axis=1)))]
    lam, r = np.take_along_axis(lam, keep, axis=1), np.take_along_axis(r, keep, axis=1)
    steps = int(np.floor((t_end - start) / dt + 1e-9))
    total = int(np.floor(t_end / dt + 1e-9)) + 1
    block = int(np.clip(4e6 // max(1, N * lam.shape[1]), 8, 2048))
    powers = np.exp(lam[:, :, None] * (dt * np.arange(block)))          # mu^j within a block
    jump = np.exp(lam * (dt * block))
    z = r.copy()
    peak = np.zeros(N)
    peak_time = np.full(N, start)
    sumsq = np.zeros(N)
    band_max = np.zeros(N)
    last_out = {band: np.full(N, np.nan) for band in bands}
    after_max = {key: np.zeros(N) for key in afters}
    rows = np.arange(N)
    for k0 in range(0, steps + 1, block):
        L = min(block, steps + 1 - k0)
        times = start + dt * np.arange(k0, k0 + L)
        y = final[:, None] + np.real(np.einsum("ki,kij->kj", z, powers[:, :, :L]))
        ay = np.abs(y)
        i = np.argmax(ay, axis=1)
        better = ay[rows, i] > peak
        peak = np.where(better, ay[rows, i], peak)
        peak_time = np.where(better, times[i], peak_time)
        sumsq += np.sum(y * y, axis=1)
        dev = np.abs(y - final[:, None])
        np.maximum(band_max, dev.max(axis=1), out=band_max)
        for band, last in last_out.items():
            outside = dev > band
            hit = outside.any(axis=1)
            last[hit] = times[L - 1 - np.argmax(outside[hit, ::-1], axis=1)]
        for (_, after), worst in after_max.items():
            late = times >= start + after - 1e-12
            if late.any():
                np.maximum(worst, dev[:, late].max(axis=1), out=worst)
        z = z * jump
    return _Stats(peak, peak_time, sumsq, total, last_out, after_max, band_max, final, start + steps * dt)


def _stats_traces(t: np.ndarray, y: np.ndarray, final: np.ndarray, start: float, bands: list, afters: list) -> _Stats:
    """The same statistics from simulated traces ``y`` of shape (N, n_t)."""
    ay = np.abs(y)
    i = np.argmax(ay, axis=1)
    on = t >= start - 1e-12
    dev = np.abs(y - final[:, None])
    last_out = {}
    for band in bands:
        outside = (dev > band) & on
        idx = np.where(outside.any(axis=1), t.size - 1 - np.argmax(outside[:, ::-1], axis=1), -1)
        last_out[band] = np.where(idx >= 0, t[np.maximum(idx, 0)], np.nan)
    after_max = {(band, after): np.max(np.where(t >= start + after - 1e-12, dev, 0.0), axis=1) for band, after in afters}
    return _Stats(ay[np.arange(len(i)), i], t[i], np.sum(y * y, axis=1), t.size, last_out, after_max,
                  np.max(np.where(on, dev, 0.0), axis=1), final, float(t[-1]))


def _settle(last: np.ndarray, stats: _Stats, start: float, dt: float) -> np.ndarray:
    """Settling time from the last sample outside the band; NaN when the last sample is outside."""
    settle = np.where(np.isnan(last), 0.0, last + dt - start)
    return np.where(last >= stats.last_time - 1e-12, np.nan, settle)


def _value(req: Requirement, stats: _Stats, dt: float) -> np.ndarray:
    if req.kind == "peak":
        return stats.peak
    if req.kind == "rms":
        return np.sqrt(stats.sumsq / stats.count)
    if req.kind == "band":
        return stats.band_max
    if req.kind == "after":
        return stats.after_max[(req.band, req.after)]
    return _settle(stats.last_out[req.band], stats, req.road.start, dt)


def _road_input(model: Model, req: Requirement, values: ParameterSet) -> int | None:
    """The input index a step drives undelayed, or None when the modal route does not apply."""
    if not isinstance(req.road, Step):
        return None
    signals = apply_excitation(model, req.road, values.single("the road's delays") if not values.is_batch else
                               {k: float(np.ravel(v)[0]) for k, v in values.items()})
    if len(signals.delays) != 1:
        return None
    return model.input_index(next(iter(signals.delays)))


def evaluate(model: Model, requirements: Sequence[Requirement], params: Mapping[str, object] | ParameterSet | None = None,
             t_end: float | None = None, dt: float = 1e-3) -> Evaluation:
    """Evaluate ``requirements`` on ``model`` (a closed loop) for every design of the parameter batch.

    Parameters
    ----------
    model : Model
        Usually ``close_loop(...).model``; the gains are its parameters.
    requirements : sequence of Requirement
        Parsed with :func:`symveh.control.requirements.parse_requirement`.
    params : mapping or ParameterSet, optional
        Parameter values, arrays for a batch (``{"Kp": kp, "Ki": ki, "Kd": kd}``, 10,000 sets in one call).
    t_end : float, str or pint.Quantity, optional
        Simulated time, s or with a unit; default :func:`default_t_end`.
    dt : float, str or pint.Quantity, default 1e-3
        Sample step, s or with a unit (``"1 ms"``).

    Returns
    -------
    Evaluation
    """
    if not requirements:
        raise SymvehError("no requirement to evaluate; give at least one (e.g. 'step:0.1m Y1 band:5mm settle:5s').")
    names = [y.name for y in model.outputs]
    for req in requirements:
        if req.output not in names:
            raise SymvehError(f"requirement {req.text!r} names unknown output {req.output!r}; known: {', '.join(names)}.")
    if not derive(model).linear.exact:
        raise SymvehError(f"model {model.name!r} is nonlinear (its linear model is only an approximation), so its "
                          "requirements cannot be evaluated from the linear state space; simulate it with "
                          "simulate_nonlinear instead.")
    if not model.roles.contacts:
        raise SymvehError(f"model {model.name!r} declares no road contact, so a requirement's road has nothing to "
                          "drive; declare one with spec.road_contact(...) in the plant.")
    t_end = default_t_end(requirements) if t_end is None else value_to_si(t_end, "s", "t_end")
    dt = value_to_si(dt, "s", "dt")
    if not (np.isfinite(dt) and dt > 0 and np.isfinite(t_end) and t_end > dt):
        raise SymvehError(f"t_end {t_end!r} and dt {dt!r} must be positive times with t_end > dt.")
    values = ParameterSet.of(model, params)
    shape = values.shape
    flat = {k: np.broadcast_to(np.asarray(v, dtype=float), shape).ravel() if shape else np.atleast_1d(float(v))
            for k, v in values.si.items()}
    N = len(next(iter(flat.values())))
    A, B, C, D = (np.broadcast_to(m, (N, *np.shape(m)[-2:])).copy()
                  for m in load_generated(model).state_space(**flat))
    finite = np.all(np.isfinite(A.reshape(N, -1)), axis=1) & np.all(np.isfinite(B.reshape(N, -1)), axis=1) \
        & np.all(np.isfinite(C.reshape(N, -1)), axis=1)
    clean = [np.where(finite.reshape((N,) + (1,) * (m.ndim - 1)), m, 0.0) for m in (A, B, C)]
    modes = loop_modes(*clean, exact=exact_point(model, flat))
    poles = np.where(finite[:, None], modes.poles, np.nan)
    verdict = np.where(finite, modes.verdict, UNSTABLE)
    stable = verdict == STABLE
    marginal = verdict == MARGINAL
    bounded = stable | marginal           # a marginal set's is measured on its simulation below
    # A remaining pole at 0 leaves the equilibrium undefined: such a set's final value is its late mean.
    at_zero = marginal & np.any(~modes.hidden & (np.abs(modes.poles) <= modes.axis_tol[:, None]), axis=1)
    R = len(requirements)
    vals = np.full((N, R), np.nan)
    first = requirements[0]
    peak, peak_time, settling = np.full(N, np.nan), np.full(N, np.nan), np.full(N, np.nan)
    groups: dict[tuple, list[int]] = {}
    for j, req in enumerate(requirements):
        groups.setdefault((req.road.describe(), req.road.start, req.output), []).append(j)
    ok = np.flatnonzero(stable)
    for (_, start, output), members in groups.items():
        reqs = [requirements[j] for j in members]
        bands = sorted({r.band for r in reqs if r.band is not None})
        afters = sorted({(r.band, r.after) for r in reqs if r.kind == "after"})
        y_index = names.index(output)
        u_index = _road_input(model, reqs[0], values)
        stats_by_design: list[tuple[np.ndarray, _Stats]] = []
        modal = np.zeros(N, dtype=bool)
        if u_index is not None and ok.size:
            lam_ok, V = np.linalg.eig(A[ok])
            cond = np.linalg.cond(V)
            good = ok[cond < _COND]
            if good.size:
                sel = cond < _COND
                st = _stats_modal(lam_ok[sel], V[sel], B[good], C[good], D[good], u_index, y_index,
                                  reqs[0].road.height, start, t_end, dt, bands, afters,
                                  _hidden_of(lam_ok[sel], modes.poles[good], modes.hidden[good]))
                stats_by_design.append((good, st))
                modal[good] = True
        # Marginal sets always go through the simulation: a pole at 0 has no modal step response.
        rest = np.concatenate([ok[~modal[ok]], np.flatnonzero(marginal)])
        for lo in range(0, rest.size, _CHUNK):
            idx = rest[lo:lo + _CHUNK]
            batch = {k: v[idx] for k, v in flat.items()}
            run = simulate_linear(model, reqs[0].road, t_end, dt, params=batch, outputs=[output])
            y = run.output(output).reshape(idx.size, -1)
            final = _late_mean(run.t, y, start)
            solved = ~at_zero[idx]
            if solved.any():
                final[solved] = _final_values(A[idx][solved], B[idx][solved], C[idx][solved], D[idx][solved],
                                              model, reqs[0], batch, y_index)
            stats_by_design.append((idx, _stats_traces(run.t, y, final, start, bands, afters)))
            grows = _grows(run.t, y, start)
            bounded[idx] = np.where(marginal[idx], bounded[idx] & ~grows, bounded[idx])
        for idx, st in stats_by_design:
            for j, req in zip(members, reqs):
                vals[idx, j] = _value(req, st, dt)
            if first in reqs:
                peak[idx], peak_time[idx] = st.peak, st.peak_time
                if first.band is not None:
                    settling[idx] = _settle(st.last_out[first.band], st, start, dt)
    met = np.zeros((N, R), dtype=bool)
    margin = np.full(N, -np.inf)
    for j, req in enumerate(requirements):
        met[:, j] = np.isfinite(vals[:, j]) & (vals[:, j] <= req.bound) & bounded
    with np.errstate(invalid="ignore"):
        rel = (np.array([r.bound for r in requirements]) - vals) / np.array([r.bound for r in requirements])
    rel = np.where(np.isfinite(rel), rel, -np.inf)
    judged = stable | (marginal & bounded)
    margin[judged] = rel[judged].min(axis=1)
    return Evaluation(stable, poles, vals, met, margin, peak, peak_time, settling, t_end, dt, verdict,
                      modes.uncontrollable & finite[:, None], modes.unobservable & finite[:, None], bounded)


def _hidden_of(lam: np.ndarray, poles: np.ndarray, hidden: np.ndarray) -> np.ndarray:
    """Mark which of ``lam`` (eig's order) are hidden, given the hidden ones among ``poles`` (sorted order)."""
    out = np.zeros(lam.shape, dtype=bool)
    for k in np.flatnonzero(hidden.any(axis=1)):
        free = list(range(lam.shape[1]))
        for p in poles[k][hidden[k]]:
            i = min(free, key=lambda j: abs(lam[k, j] - p))
            out[k, i] = True
            free.remove(i)
    return out


def _late_mean(t: np.ndarray, y: np.ndarray, start: float) -> np.ndarray:
    """Per trace: the mean of ``y`` over the second half of the run after ``start``."""
    late = t > start + (t[-1] - start) / 2
    return y[:, late].mean(axis=1) if late.any() else y[:, -1].copy()


def _grows(t: np.ndarray, y: np.ndarray, start: float) -> np.ndarray:
    """Per trace: its largest ``|y|`` over the second half of the run beyond ``_GROWTH`` times the first half's."""
    on = t >= start - 1e-12
    half = start + (t[-1] - start) / 2
    first = np.max(np.where(on & (t <= half), np.abs(y), 0.0), axis=1)
    second = np.max(np.where(t > half, np.abs(y), 0.0), axis=1)
    return ~np.isfinite(second) | (second > _GROWTH * first)


def _final_values(A, B, C, D, model: Model, req: Requirement, batch: dict, y_index: int) -> np.ndarray:
    """Steady output under the input's final value (0 when it has none), for the simulated route."""
    final_value = req.road.final_value or 0.0
    if final_value == 0:
        return np.zeros(A.shape[0])
    signals = apply_excitation(model, req.road, {k: float(v[0]) for k, v in batch.items()})
    u = np.zeros(B.shape[-1])
    for name in signals.delays:
        u[model.input_index(name)] = final_value
    try:
        x = -np.linalg.solve(A, (B @ u)[..., None])[..., 0]
    except np.linalg.LinAlgError:     # a pole at 0 (a marginal loop): the least-squares equilibrium
        x = -(np.linalg.pinv(A) @ (B @ u)[..., None])[..., 0]
    return np.einsum("kj,kj->k", C[:, y_index, :], x) + D[:, y_index, :] @ u
