"""Requirements on a semi-active loop: its sampled simulation, and stability from the damper's bounds.

A clipped semi-active law is nonlinear, so the eigenvalue route of
:func:`symveh.control.evaluate.evaluate` does not apply.  The requirements are
measured on :func:`symveh.control.sampled.simulate_sampled`; the loop's
stability is that of its two passive bounds, the plant with a plain damper of
the least and of the greatest rate in the actuator's place: a device that only
dissipates cannot make a passive plant unstable, and both bounds must be
stable for the loop to be called stable.  The poles reported are those of the
least rate (the damper at rest).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from symveh.control.controllers import SemiActiveSkyhook
from symveh.control.evaluate import Evaluation, _final_values, _settle, _stats_traces, _value, default_t_end
from symveh.control.loop import ClosedLoop, _stroke_rate
from symveh.control.requirements import Requirement
from symveh.control.sampled import simulate_sampled
from symveh.errors import SymvehError
from symveh.model import t
from symveh.numeric.loader import load_generated


def bound_poles(loop: ClosedLoop, values: Mapping[str, float]) -> dict[str, np.ndarray]:
    """Poles of the plant with a plain damper of rate ``c_min`` and of ``c_max`` in the actuator's place.

    Returns
    -------
    dict
        ``{"c_min": poles, "c_max": poles}``, each ascending by real part.
    """
    plant = loop.plant
    u = next(x for x in plant.inputs if x.name == loop.actuated)
    stroke = _stroke_rate(plant, u, loop.actuated)
    n = len(plant.coordinates)
    b = np.array([float(stroke.diff(q.function.diff(t))) for q in plant.coordinates])
    plant_values = {p.name: values[p.name] for p in plant.params}
    A, B, _, _ = (np.asarray(m, dtype=float) for m in load_generated(plant).state_space(**plant_values))
    j = plant.input_index(loop.actuated)
    # The stroke rate of the state [q, p, w] (p = q' at zero road rate): b^T p.
    rate_row = np.zeros(A.shape[0])
    rate_row[n:2 * n] = b
    out = {}
    for name in ("c_min", "c_max"):
        lam = np.linalg.eigvals(A - values[name] * np.outer(B[:, j], rate_row))
        out[name] = lam[np.lexsort((lam.imag, lam.real))]
    return out


def evaluate_sampled(loop: ClosedLoop, requirements: Sequence[Requirement], params: Mapping[str, object] | None = None,
                     t_end: float | None = None, dt: float = 1e-3) -> Evaluation:
    """Evaluate ``requirements`` on a semi-active loop (one design), from its sampled simulation.

    Parameters
    ----------
    loop : ClosedLoop
        A plant closed by a :class:`~symveh.control.controllers.SemiActiveSkyhook`.
    requirements : sequence of Requirement
    params : mapping, optional
        Overrides of the loop's parameters.
    t_end, dt : float, optional
        Simulated time (default :func:`~symveh.control.evaluate.default_t_end`) and sample step [s].

    Returns
    -------
    Evaluation
        For one design (arrays of length 1); ``stable`` when both passive bounds are.
    """
    if not isinstance(loop.controller, SemiActiveSkyhook) or "," in loop.actuated:
        raise SymvehError("evaluate_sampled takes a loop closed by one SemiActiveSkyhook; use evaluate for a "
                          "linear controller.")
    names = [y.name for y in loop.model.outputs]
    for req in requirements:
        if req.output not in names:
            raise SymvehError(f"requirement {req.text!r} names unknown output {req.output!r}; known: {', '.join(names)}.")
    values = loop.values(params)
    t_end = default_t_end(requirements) if t_end is None else float(t_end)
    poles = bound_poles(loop, values)
    stable = bool(all(np.all(p.real < 0) for p in poles.values()))
    R = len(requirements)
    vals = np.full((1, R), np.nan)
    peak = peak_time = settling = np.full(1, np.nan)
    if stable:
        runs: dict[str, object] = {}
        for j, req in enumerate(requirements):
            key = req.road.describe()
            if key not in runs:
                runs[key] = simulate_sampled(loop, req.road, t_end, dt, params)
            run = runs[key]
            y = run.output(req.output)[None, :]
            final = np.array([_final_value(loop, req, values)])
            bands = [req.band] if req.band is not None else []
            afters = [(req.band, req.after)] if req.kind == "after" else []
            stats = _stats_traces(run.t, y, final, req.road.start, bands, afters)
            vals[0, j] = _value(req, stats, dt)[0]
            if j == 0:
                peak, peak_time = stats.peak, stats.peak_time
                if req.band is not None:
                    settling = _settle(stats.last_out[req.band], stats, req.road.start, dt)
    met = np.isfinite(vals) & (vals <= np.array([r.bound for r in requirements]))
    bounds = np.array([r.bound for r in requirements])
    with np.errstate(invalid="ignore"):
        rel = np.where(np.isfinite(vals), (bounds - vals) / bounds, -np.inf)
    margin = np.array([rel.min() if stable else -np.inf])
    return Evaluation(np.array([stable]), poles["c_min"][None, :], vals, met, margin, np.atleast_1d(peak),
                      np.atleast_1d(peak_time), np.atleast_1d(settling), t_end, dt)


def _final_value(loop: ClosedLoop, req: Requirement, values: Mapping[str, float]) -> float:
    """The output's steady value under the road's final value: at rest the damper gives no force."""
    plant = loop.plant
    names = [y.name for y in plant.outputs]
    if not req.road.final_value or req.output not in names:
        return 0.0
    plant_values = {p.name: values[p.name] for p in plant.params}
    A, B, C, D = (np.asarray(m, dtype=float)[None] for m in load_generated(plant).state_space(**plant_values))
    batch = {k: np.array([v]) for k, v in plant_values.items()}
    return float(_final_values(A, B, C, D, plant, req, batch, names.index(req.output))[0])
