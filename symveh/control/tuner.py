"""Gains that meet a set of requirements: a batch of candidates, then scipy's differential evolution.

The search runs in ``log10`` of the gains' magnitudes within bounds (default:
three decades either side of the gains the loop was closed with).  Stage one
evaluates ``candidates`` log-uniform gain sets in one batch
(:func:`symveh.control.evaluate.evaluate`); stage two seeds
``scipy.optimize.differential_evolution`` (``vectorized=True``: each generation
is one batch) with the best of them and maximizes the margin
``min_r (bound_r - value_r) / bound_r``.  The winner is evaluated again on the
fine time grid, and that margin is the one reported: positive when every
requirement is met, otherwise no gain set was found and the result says so.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import differential_evolution

from symveh.control.evaluate import Evaluation, evaluate
from symveh.control.loop import ClosedLoop
from symveh.control.requirements import Requirement
from symveh.errors import SymvehError


@dataclass(frozen=True)
class TuneResult:
    """What the tuner found.

    Attributes
    ----------
    found : bool
        True when the best gain set meets every requirement (``margin > 0``).
    gains : dict of str to float
        The best gain set (SI), with the fixed ones (a filter time constant).
    margin : float
        Its margin on the fine grid (``-inf`` when unstable or never settling).
    evaluation : Evaluation
        Its evaluation on the fine grid (one design).
    evaluated : int
        Gain sets evaluated in all.
    message : str
        One line: found, or why not.
    """

    found: bool
    gains: dict[str, float]
    margin: float
    evaluation: Evaluation
    evaluated: int
    message: str


def _cost(ev: Evaluation) -> np.ndarray:
    """What the search minimizes: ``-m / (1 + |m|)`` of the margin ``m`` (below 1), then 2 for a set that
    never settles, 3 and more for an unstable one (more the faster it grows)."""
    m = ev.margin
    with np.errstate(invalid="ignore"):
        cost = np.where(np.isfinite(m), -m / (1 + np.abs(m)), 2.0)
    # Only the poles the outputs see: a removed (hidden) mode is no measure of how unstable a set is.
    growth = np.nan_to_num(np.max(np.where(ev.hidden, -np.inf, ev.poles.real), axis=1), nan=1e6, posinf=1e6)
    return np.where(ev.stable, cost, 3.0 + np.clip(growth, 0, 1e6) / 1e6)


def tune(loop: ClosedLoop, requirements: Sequence[Requirement], bounds: Mapping[str, tuple[float, float]] | None = None,
         params: Mapping[str, float] | None = None, candidates: int = 4000, generations: int = 30,
         coarse_dt: float = 5e-3, dt: float = 1e-3, t_end: float | None = None, seed: int = 0) -> TuneResult:
    """Search gains of ``loop`` that meet ``requirements``.

    Parameters
    ----------
    loop : ClosedLoop
    requirements : sequence of Requirement
    bounds : mapping of str to (float, float), optional
        Gain name -> (low, high), SI, same sign at both ends; gains not named are
        kept at the loop's values.  Default: every gain but ``Tf``, from 1e-3 to
        1e3 times the loop's value.
    params : mapping, optional
        Plant parameter values (SI) to tune at.
    candidates : int, default 4000
        Gain sets of the first batch.
    generations : int, default 30
        Differential-evolution generations (0: the first batch only).
    coarse_dt, dt : float
        Sample steps of the search and of the final check [s].
    t_end : float, optional
        Simulated time [s] (default from the requirements).
    seed : int, default 0

    Returns
    -------
    TuneResult
    """
    gains = loop.gains
    if bounds is None:
        bounds = {k: tuple(sorted((v * 1e-3, v * 1e3))) for k, v in gains.items() if k != "Tf" and v != 0}
    if not bounds:
        raise SymvehError("nothing to tune: give bounds for at least one nonzero gain (e.g. Kp=(1e4, 1e7)).")
    names, lo, hi, sign = [], [], [], []
    for name, (a, b) in bounds.items():
        if name not in gains:
            zero = getattr(loop.controller, name, None) == 0
            raise SymvehError(f"cannot tune {name!r}: " + (f"it was given as 0, so the controller has no such term; "
                              f"close the loop with a nonzero {name} to tune it." if zero else
                              f"the controller's gains are {', '.join(gains) or 'none'}."))
        if not (np.isfinite(a) and np.isfinite(b) and a * b > 0 and a != b):
            raise SymvehError(f"bounds of {name} ({a}, {b}) must be two finite numbers of the same sign, "
                              "not zero; give e.g. Kp=1e4:1e7.")
        names.append(name)
        sign.append(np.sign(a))
        lo.append(np.log10(min(abs(a), abs(b))))
        hi.append(np.log10(max(abs(a), abs(b))))
    lo, hi, sign = np.array(lo), np.array(hi), np.array(sign)
    base = {**dict(params or {})}
    count = 0

    def batch(x: np.ndarray, step: float) -> Evaluation:
        nonlocal count
        count += x.shape[0]
        values = {**base, **{n: sign[i] * 10.0 ** x[:, i] for i, n in enumerate(names)}}
        return evaluate(loop.model, requirements, values, t_end=t_end, dt=step)

    rng = np.random.default_rng(seed)
    x0 = lo + (hi - lo) * rng.random((max(1, int(candidates)), len(names)))
    first = batch(x0, coarse_dt)
    cost0 = _cost(first)
    best = x0[int(np.argmin(cost0))]
    if generations > 0:
        popsize = max(5, min(64, x0.shape[0]))
        init = x0[np.argsort(cost0)[:popsize]]
        if init.shape[0] < 5:
            init = np.vstack([init, lo + (hi - lo) * rng.random((5 - init.shape[0], len(names)))])
        result = differential_evolution(lambda x: _cost(batch(x.T, coarse_dt)), list(zip(lo, hi)), init=init,
                                        maxiter=int(generations), vectorized=True, updating="deferred", polish=False,
                                        seed=seed, tol=1e-6)
        if result.fun <= float(np.min(cost0)):
            best = result.x
    final = batch(best[None, :], dt)
    chosen = {**gains, **{n: float(sign[i] * 10.0 ** best[i]) for i, n in enumerate(names)}}
    margin = float(final.margin[0])
    found = bool(final.stable[0] and margin > 0)
    if found:
        message = f"found gains meeting every requirement with margin {margin:.3g}"
    elif not final.stable[0]:
        message = "no stable gain set found within the bounds; widen them"
    else:
        failed = [r.text for r, ok in zip(requirements, final.met[0]) if not ok]
        message = f"no gain set within the bounds meets every requirement (best misses: {'; '.join(failed)})"
    return TuneResult(found, chosen, margin, final, count, message)
