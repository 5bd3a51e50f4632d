"""Ride metrics over a random road, from a time simulation and from the road PSD.

A metric is the RMS of one output, optionally frequency-weighted (ISO 2631-1
Wk or Wd) or turned into a force by a stiffness and damping (a dynamic tyre
load ``k_t d + c_t d'`` from the tyre deflection ``d``).  In the frequency
domain ``sigma^2 = int |W(f)|^2 |H(f)|^2 G(f) df`` over the road's band, with
``H = sum_i H_i(j w) e^{-j w tau_i}`` over the driven inputs and their delays
(``|H|^2`` summed over independent profiles, such as a right track with a seed
of its own) and ``G`` the temporal ISO 8608 PSD (:func:`symveh.analysis.road_psd.temporal_psd`).
In time it is the RMS of the simulation (first-order hold by default) after a settling interval.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from symveh.analysis import budget, iso2631
from symveh.analysis.frequency import frequency_response
from symveh.analysis.road_psd import temporal_psd
from symveh.analysis.roads import InputSignals, RandomRoad, apply_excitation
from symveh.analysis.simulate import batch_parameters, simulate_linear
from symveh.errors import SymvehError
from symveh.model import Model

KINDS = ("rms", "wk", "wd", "tyre_load")


@dataclass(frozen=True)
class Metric:
    """One ride metric.

    Attributes
    ----------
    name : str
    output : str
    weighting : str or None
        ``"Wk"``, ``"Wd"`` or None.
    stiffness, damping : str or None
        Parameter names multiplying the output and its rate (a dynamic tyre load).
    """

    name: str
    output: str
    weighting: str | None = None
    stiffness: str | None = None
    damping: str | None = None


def _tyre_metric(model: Model, text: str, output: str) -> Metric:
    for tyre in model.roles.tyres:
        if tyre.deflection == output:
            return Metric(text, output, stiffness=tyre.stiffness.name,
                          damping=None if tyre.damping is None else tyre.damping.name)
    declared = ", ".join(t.deflection for t in model.roles.tyres) or "none"
    raise SymvehError(f"output {output!r} of model {model.name!r} is not the deflection of a declared tyre, so it has "
                      f"no tyre stiffness; use rms:{output}, or tyre_load: with a tyre deflection ({declared}).")


def parse_metric(model: Model, text: str) -> Metric:
    """``KIND:OUTPUT`` with KIND one of rms, wk, wd, tyre_load (e.g. ``wk:body_acceleration``).

    ``tyre_load`` needs the deflection output of a declared tyre
    (:meth:`symveh.model.ModelSpec.tyre`), whose stiffness and damping turn it
    into the dynamic tyre load.
    """
    kind, sep, output = text.partition(":")
    if not sep or kind not in KINDS:
        raise SymvehError(f"metric {text!r} is not KIND:OUTPUT; KIND is one of {', '.join(KINDS)}, "
                          "e.g. wk:body_acceleration.")
    unit = model.outputs[model.output_index(output)].unit
    if kind == "tyre_load":
        return _tyre_metric(model, text, output)
    if kind in ("wk", "wd") and not _is_acceleration(unit):
        raise SymvehError(f"metric {text!r}: the ISO 2631-1 {kind.capitalize()} weighting applies to an acceleration "
                          f"in m/s**2, and {output!r} is in {unit}; use rms:{output}, or {kind}: of an acceleration "
                          "output.")
    return Metric(text, output, weighting={"wk": "Wk", "wd": "Wd"}.get(kind))


def _is_acceleration(unit: str) -> bool:
    """Whether ``unit`` is a linear acceleration (m/s**2 or any unit of its dimension)."""
    from symveh.units import registry

    ureg = registry()
    try:
        return ureg.parse_units(unit).dimensionality == ureg.parse_units("m/s**2").dimensionality
    except Exception:  # an output unit pint cannot read is no acceleration it knows
        return False


def sweep_size(ranges: Sequence[str]) -> int:
    """The number of designs of a sweep over ``NAME=START:STOP:NUM`` ranges, checked before any is allocated.

    Malformed ranges are left to the range parser (they count as one value here).

    Parameters
    ----------
    ranges : sequence of str
        The ``--param`` texts.

    Returns
    -------
    int
        The grid size, within :data:`symveh.analysis.budget.MEMORY_LIMIT_BYTES`.
    """
    counts = []
    for text in ranges:
        last = text.rpartition(":")[2].strip()
        counts.append(float(last) if last.isdigit() else 1.0)
    return budget.sweep_grid(counts)


def standard_metrics(model: Model) -> list[Metric]:
    """The ride metrics of every declared role, in this order.

    - each measurement point: the RMS acceleration and its ISO 2631-1 weighted
      RMS (``Wk`` vertical, ``Wd`` horizontal, as declared);
    - each suspension unit: the RMS travel (suspension working space);
    - each tyre: the RMS dynamic tyre load.

    Nothing is found by name: a model (built-in or a user's) that declares its
    roles gets all of them.
    """
    roles = model.roles
    out = []
    for point in roles.points:
        out += [Metric(f"rms:{point.acceleration}", point.acceleration),
                Metric(f"{point.weighting.lower()}:{point.acceleration}", point.acceleration, point.weighting)]
    out += [Metric(f"rms:{unit.travel}", unit.travel) for unit in roles.suspensions]
    out += [_tyre_metric(model, f"tyre_load:{tyre.deflection}", tyre.deflection) for tyre in roles.tyres]
    return out


def metric_unit(model: Model, metric: Metric) -> str:
    """SI unit of a metric's value: the output's unit, or N for a dynamic tyre load."""
    return "N" if metric.stiffness else model.outputs[model.output_index(metric.output)].unit


def _signals(model: Model, road: RandomRoad, values: Mapping, input: str | None) -> InputSignals:
    scalar = {k: float(np.mean(v)) for k, v in values.items()}
    return apply_excitation(model, road, scalar, input)


def frequency_domain(model: Model, road: RandomRoad, metrics: Sequence[Metric],
                     params: Mapping[str, object] | None = None, input: str | None = None,
                     points: int = 4000) -> dict[str, np.ndarray]:
    """Metrics from the road PSD and ``|H(jw)|^2``, batched over designs (array parameters).

    The integral runs over the road's band ``(V n_min, V n_max)`` on ``points``
    log-spaced frequencies (trapezoidal rule in ``f``); a batch too big for the
    memory budget (:mod:`symveh.analysis.budget`) is evaluated in pieces.
    """
    values, shape = batch_parameters(model, params)
    designs = int(np.prod(shape, dtype=float)) if shape else 1
    # A few complex arrays of designs x points at once: split a big batch into pieces that fit the budget.
    per_piece = max(1, int(budget.MEMORY_LIMIT_BYTES // (6 * 16 * budget.frequency_points(points))))
    if designs > per_piece:
        flat = {k: (np.broadcast_to(v, shape).reshape(-1) if np.ndim(v) else v) for k, v in values.items()}
        parts = [frequency_domain(model, road, metrics, {k: (v[lo:lo + per_piece] if np.ndim(v) else v)
                                                         for k, v in flat.items()}, input, points)
                 for lo in range(0, designs, per_piece)]
        return {m.name: np.concatenate([np.broadcast_to(p[m.name], (min(per_piece, designs - i * per_piece),))
                                        for i, p in enumerate(parts)]).reshape(shape) for m in metrics}
    signals = _signals(model, road, values, input)
    f = np.geomspace(*road.band_hz, points)
    w = 2 * np.pi * f
    G = temporal_psd(f, road.speed, road.road_class)
    # Inputs on one profile add coherently (with their delays); independent profiles (a right
    # track with its own seed) add in power.
    groups: dict[int, list[str]] = {}
    for name in signals.delays:
        groups.setdefault(id(signals.source(name)), []).append(name)
    out = {}
    responses: dict[tuple[str, str], np.ndarray] = {}  # metrics of one output (rms and wk) share its H
    for metric in metrics:
        power = 0.0
        for names in groups.values():
            H = 0
            for name in names:
                if (name, metric.output) not in responses:
                    responses[name, metric.output] = frequency_response(model, name, metric.output, w, values).H
                H = H + responses[name, metric.output] * np.exp(-1j * w * signals.delays[name])
            if metric.stiffness:
                factor = np.asarray(values[metric.stiffness])[..., None] + 0j
                if metric.damping:
                    factor = factor + 1j * w * np.asarray(values[metric.damping])[..., None]
                H = H * factor
            if metric.weighting:
                H = H * iso2631.weighting(f, metric.weighting)
            power = power + np.abs(H) ** 2
        out[metric.name] = np.sqrt(np.trapezoid(power * G, f, axis=-1))
    return out


def time_domain(model: Model, road: RandomRoad, metrics: Sequence[Metric], t_end: float, dt: float = 1e-3,
                params: Mapping[str, object] | None = None, input: str | None = None,
                settle: float = 2.0, hold: str = "foh") -> dict[str, np.ndarray]:
    """Metrics as RMS of a simulation over ``road`` from ``settle`` to ``t_end`` (batched over designs).

    ``hold`` is that of :func:`symveh.analysis.simulate.simulate_linear`: the
    first-order hold (exact for the piecewise-linear sampled road) by default,
    ``"zoh"`` by choice.  A batch too big for the memory budget
    (:mod:`symveh.analysis.budget`) is simulated in pieces.
    """
    if settle >= t_end:
        raise SymvehError(f"the settling interval {settle:g} s is not shorter than the run {t_end:g} s; "
                          "give a longer --t-end.")
    values, shape = batch_parameters(model, params)
    outputs = sorted({m.output for m in metrics})
    designs = int(np.prod(shape, dtype=float)) if shape else 1
    samples = budget.time_samples(np.round(t_end / dt) + 1, len(model.inputs), "the time-domain metrics")
    # The outputs of every design and their weighted copies at once: a big batch runs in pieces.
    per_piece = max(1, int(budget.MEMORY_LIMIT_BYTES // (2 * 8 * samples * (len(outputs) + 2))))
    if designs > per_piece:
        flat = {k: (np.broadcast_to(v, shape).reshape(-1) if np.ndim(v) else v) for k, v in values.items()}
        parts = [time_domain(model, road, metrics, t_end, dt, {k: (v[lo:lo + per_piece] if np.ndim(v) else v)
                                                               for k, v in flat.items()}, input, settle, hold)
                 for lo in range(0, designs, per_piece)]
        return {m.name: np.concatenate([np.broadcast_to(p[m.name], (min(per_piece, designs - i * per_piece),))
                                        for i, p in enumerate(parts)]).reshape(shape) for m in metrics}
    signals = _signals(model, road, values, input)
    r = simulate_linear(model, signals, t_end, dt, values, outputs=outputs, hold=hold)
    keep = r.t >= settle
    out = {}
    for metric in metrics:
        y = r.output(metric.output)
        if metric.stiffness:
            force = np.asarray(values[metric.stiffness])[..., None] * y
            if metric.damping:
                force = force + np.asarray(values[metric.damping])[..., None] * np.gradient(y, dt, axis=-1)
            y = force
        if metric.weighting:
            y = iso2631.weight_signal(y, 1.0 / dt, metric.weighting)
        out[metric.name] = np.sqrt(np.mean(y[..., keep] ** 2, axis=-1))
    return out
