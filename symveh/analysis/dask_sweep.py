"""Sweeps on a dask cluster: chunks of designs evaluated by the generated kernels on the workers.

The :class:`~symveh.analysis.sweep.SweepTask` (model, fixed parameters, road,
metrics, grid axes: kilobytes) is scattered to every worker once; each chunk
is then one task, ``task.evaluate(lo, hi)``, which builds its own designs'
parameters from the indices and returns one float per design and metric.
Workers hold only the chunks they are evaluating (one per thread, bounded by
:func:`symveh.analysis.sweep.chunk_size`); the client receives the small
results as they complete and writes them into the sweep's arrays, releasing
each one.  Workers need symveh (and the model file, for a model that is not
built in) installed where they run: they load its generated module themselves.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from contextlib import ExitStack
from typing import Protocol

import numpy as np

from symveh.errors import SymvehError


class ChunkTask(Protocol):
    """What a worker evaluates: :class:`symveh.analysis.sweep.SweepTask` (named here without importing it)."""

    def evaluate(self, lo: int, hi: int) -> dict[str, np.ndarray]:
        """The metrics of designs ``lo`` to ``hi``."""

#: Seconds to wait for a scheduler given by address.
CONNECT_TIMEOUT_S = 10


def _evaluate(task: ChunkTask, lo: int, hi: int) -> dict[str, np.ndarray]:
    """One chunk on a worker (a module-level function, so it pickles by reference)."""
    return task.evaluate(lo, hi)


def _client(scheduler: object, stack: ExitStack):
    """A ``distributed.Client`` for ``scheduler``, closed with ``stack`` where it is opened here."""
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError as exc:
        raise SymvehError("--scheduler needs dask.distributed, which is not installed; install it with "
                          "pip install 'symveh[dask]' (or pip install 'dask[distributed]').") from exc
    if isinstance(scheduler, Client):
        return scheduler
    if scheduler == "local":
        cluster = stack.enter_context(LocalCluster(processes=True, threads_per_worker=1, dashboard_address=None))
        return stack.enter_context(Client(cluster))
    if not isinstance(scheduler, str) or not scheduler.strip():
        raise SymvehError(f"--scheduler {scheduler!r} is neither 'local' nor a scheduler address; give "
                          "--scheduler local or --scheduler tcp://HOST:8786.")
    try:
        return stack.enter_context(Client(scheduler, timeout=CONNECT_TIMEOUT_S))
    except (OSError, TimeoutError, ValueError) as exc:
        raise SymvehError(f"no dask scheduler answered at {scheduler!r} within {CONNECT_TIMEOUT_S} s ({exc}); start "
                          "one (dask scheduler; dask worker ADDRESS) or give --scheduler local.") from exc


def evaluate_on_dask(task: ChunkTask, parts: Sequence[tuple[int, int]], scheduler: object,
                     store: Callable[[int, int, Mapping[str, np.ndarray]], None],
                     progress: Callable[[int, int], None] | None = None) -> None:
    """Evaluate the chunks ``parts`` of ``task`` on the cluster, passing each result to ``store`` as it arrives.

    Parameters
    ----------
    task : ChunkTask
        A :class:`symveh.analysis.sweep.SweepTask`.
    parts : sequence of (int, int)
        Design ranges ``(lo, hi)``.
    scheduler : "local", str or distributed.Client
        See :func:`symveh.analysis.sweep.run_sweep`.
    store : callable
        ``store(lo, hi, {metric: values})``.
    progress : callable, optional
        Called with (designs done, designs in all).
    """
    from dask.distributed import as_completed

    with ExitStack() as stack:
        client = _client(scheduler, stack)
        shared = client.scatter(task, broadcast=True, hash=False)
        futures = {client.submit(_evaluate, shared, lo, hi, pure=False): (lo, hi) for lo, hi in parts}
        done, total = 0, sum(hi - lo for lo, hi in parts)
        for future, part in as_completed(futures, with_results=True):
            lo, hi = futures.pop(future)
            store(lo, hi, part)
            future.release()
            done += hi - lo
            if progress:
                progress(done, total)
