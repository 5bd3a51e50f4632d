"""Ride-metric sweeps: a grid of designs evaluated in chunks, in this process or on a dask cluster.

The grid is every combination of the swept parameters' values (C order: the
last parameter varies fastest, as :func:`itertools.product`).  A chunk is a
range of design indices; its parameter columns are computed from the indices
(:meth:`SweepGrid.columns`), so nothing but the chunk's own designs is ever
built where it is evaluated.  The same chunks are evaluated in the same way by
both routes, so a sweep on a cluster (:mod:`symveh.analysis.dask_sweep`) gives
the numbers of a local run.

Chunk size rule (:func:`chunk_size`): at most :data:`MAX_CHUNK_DESIGNS`
(frequency domain) or :data:`MAX_TIME_CHUNK_DESIGNS` (time domain) designs,
and no more than fit :data:`symveh.analysis.budget.MEMORY_LIMIT_BYTES` with
the arrays one design needs (16 bytes x 6 complex arrays per frequency, or
8 bytes x 2 per sample and output).  A worker evaluating a chunk therefore
holds at most one budget's worth of arrays per thread.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from symveh.analysis import budget, metrics
from symveh.analysis.metrics import Metric
from symveh.analysis.roads import RandomRoad
from symveh.errors import SymvehError
from symveh.model import Model

#: Designs per chunk in the frequency domain (the PSD integral).
MAX_CHUNK_DESIGNS = 10_000
#: Designs per chunk in the time domain (each simulated over the whole run).
MAX_TIME_CHUNK_DESIGNS = 200


@dataclass(frozen=True)
class SweepGrid:
    """Every combination of the swept parameters' values.

    Attributes
    ----------
    names : tuple of str
        Swept parameters, in the order given.
    values : tuple of numpy.ndarray
        Their SI values, one 1-D array per parameter.
    """

    names: tuple[str, ...]
    values: tuple[np.ndarray, ...]

    @property
    def shape(self) -> tuple[int, ...]:
        """Number of values of each swept parameter."""
        return tuple(len(v) for v in self.values)

    @property
    def size(self) -> int:
        """Number of designs."""
        return int(np.prod(self.shape, dtype=np.int64))

    def columns(self, lo: int = 0, hi: int | None = None) -> dict[str, np.ndarray]:
        """The swept parameters' values of designs ``lo`` to ``hi`` (exclusive), one array per name."""
        index = np.unravel_index(np.arange(lo, self.size if hi is None else hi), self.shape)
        return {name: values[i] for name, values, i in zip(self.names, self.values, index)}


@dataclass(frozen=True)
class SweepTask:
    """What every chunk of one sweep shares: the model, its fixed parameters, the road and the metrics.

    Attributes
    ----------
    model : Model
    grid : SweepGrid
    base : dict
        Parameter values that are not swept (SI).
    road : RandomRoad
    metrics : tuple of Metric
    time : bool
        Simulate (first-order hold) instead of integrating the road PSD.
    t_end : float
        Simulated time with ``time`` [s].
    input : str or None
        The one road input driven, or None for all.
    points : int
        Frequencies of the PSD integral.
    """

    model: Model
    grid: SweepGrid
    base: Mapping[str, object]
    road: RandomRoad
    metrics: tuple[Metric, ...]
    time: bool = False
    t_end: float = 30.0
    input: str | None = None
    points: int = 4000

    def evaluate(self, lo: int, hi: int) -> dict[str, np.ndarray]:
        """The metrics of designs ``lo`` to ``hi`` (exclusive), one array of ``hi - lo`` values per metric."""
        params = dict(self.base) | self.grid.columns(lo, hi)
        if self.time:
            part = metrics.time_domain(self.model, self.road, self.metrics, self.t_end, params=params, input=self.input)
        else:
            part = metrics.frequency_domain(self.model, self.road, self.metrics, params=params, input=self.input,
                                            points=self.points)
        return {key: np.array(np.broadcast_to(val, (hi - lo,)), dtype=float) for key, val in part.items()}


def chunk_size(task: SweepTask) -> int:
    """Designs per chunk: the module's rule (a cap per domain, within the memory budget)."""
    if task.time:
        per_design = 2 * 8 * (task.t_end / 1e-3 + 1) * (len({m.output for m in task.metrics}) + 2)
        cap = MAX_TIME_CHUNK_DESIGNS
    else:
        per_design = 6 * 16 * task.points
        cap = MAX_CHUNK_DESIGNS
    return int(max(1, min(cap, budget.MEMORY_LIMIT_BYTES // per_design)))


def chunks(size: int, step: int) -> list[tuple[int, int]]:
    """``(lo, hi)`` design ranges of at most ``step`` designs covering ``0 .. size``."""
    return [(lo, min(lo + step, size)) for lo in range(0, size, step)]


def run_sweep(task: SweepTask, scheduler: object | None = None,
              progress: Callable[[int, int], None] | None = None) -> dict[str, np.ndarray]:
    """Evaluate every design of ``task.grid``: here, or chunk by chunk on a dask cluster.

    Parameters
    ----------
    task : SweepTask
    scheduler : None, "local", str or distributed.Client
        None evaluates here (no dask needed); ``"local"`` starts a
        ``distributed.LocalCluster`` on this machine; any other string is the
        address of a running scheduler (``tcp://host:8786``); a
        ``distributed.Client`` is used as it is.
    progress : callable, optional
        Called with (designs done, designs in all) after each chunk.

    Returns
    -------
    dict of str to numpy.ndarray
        Each metric's value per design, in grid order.

    Raises
    ------
    SymvehError
        Without a scheduler, a grid over the memory budget of one machine
        (the message says that a scheduler splits it); with one, an
        unreachable scheduler or a missing dask.
    """
    if not task.metrics:
        raise SymvehError(f"no metrics to sweep for model {task.model.name!r}; give --metric KIND:OUTPUT.")
    parts = chunks(task.grid.size, chunk_size(task))
    results = {m.name: np.empty(task.grid.size) for m in task.metrics}

    def store(lo: int, hi: int, part: Mapping[str, np.ndarray]) -> None:
        for key, val in part.items():
            results[key][lo:hi] = val

    if scheduler is None:
        budget.sweep_grid(task.grid.shape)
        done = 0
        for lo, hi in parts:
            store(lo, hi, task.evaluate(lo, hi))
            done += hi - lo
            if progress:
                progress(done, task.grid.size)
        return results
    from symveh.analysis.dask_sweep import evaluate_on_dask

    evaluate_on_dask(task, parts, scheduler, store, progress)
    return results


def grid_from_ranges(names: Sequence[str], values: Sequence[np.ndarray]) -> SweepGrid:
    """A :class:`SweepGrid`, refusing a parameter swept twice."""
    if len(set(names)) != len(names):
        raise SymvehError("a parameter is swept twice; give each --param once.")
    return SweepGrid(tuple(names), tuple(np.asarray(v, dtype=float).reshape(-1) for v in values))
