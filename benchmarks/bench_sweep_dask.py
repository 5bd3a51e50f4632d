"""Benchmark the memory of a sweep on dask: peak RSS per worker and of the client, against the chunk rule.

Measured (one run)
------------------
A ``distributed.LocalCluster`` of ``--workers`` worker processes with one
thread each evaluates the standard ride metrics of quarter cars on an ISO
class C road (frequency domain, ``--points`` frequencies) over a grid of
stiffness x damping designs, twice: ``--designs / 10`` designs, then
``--designs`` (default 10,000,000).  After each run the script reads every
process's peak resident set size (``VmHWM`` of ``/proc/self/status``, the
high-water mark that a fork would inherit in ``ru_maxrss``: workers through
``client.run``, the client itself) and prints it beside

- the chunk rule, :func:`symveh.analysis.sweep.chunk_size` designs per task,
  and the arrays one chunk needs (the bound a worker's growth stays under);
- the results the client gathers: designs x metrics x 8 bytes (the client
  also builds nothing else of the grid: workers compute their designs'
  parameters from the indices).

A worker's peak after the large run equals its peak after the small one (to
within allocator noise) when memory per worker is bounded by the chunk, not by
the sweep.  The anchor for time is the same sweep in one process
(:func:`symveh.analysis.sweep.run_sweep` without a scheduler) on the small
grid, extrapolated per design.

Usage
-----
::

    python benchmarks/bench_sweep_dask.py [--designs 10000000] [--points 8] [--workers 2]

No test asserts on these figures.
"""

from __future__ import annotations

import argparse
import resource
import time

import numpy as np

from symveh import load_model
from symveh.analysis import metrics, roads
from symveh.analysis.sweep import SweepTask, chunk_size, grid_from_ranges, run_sweep


def peak_rss_mb() -> float:
    """Peak resident set size of this process [MB]: ``VmHWM`` of /proc/self/status (Linux), else ru_maxrss."""
    try:
        with open("/proc/self/status") as status:
            for line in status:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def task_for(designs: int, points: int) -> SweepTask:
    """Quarter cars on a stiffness x damping grid of about ``designs`` designs."""
    qc = load_model("quarter_car")
    n_k = 1000
    n_c = max(1, designs // n_k)
    grid = grid_from_ranges(["k_s", "c_s"], [np.linspace(1e4, 3e4, n_k), np.linspace(500.0, 4000.0, n_c)])
    return SweepTask(qc, grid, {}, roads.parse_road("iso:C,speed=20,seed=1"), tuple(metrics.standard_metrics(qc)),
                     points=points)


def main() -> None:
    from dask.distributed import Client, LocalCluster

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--designs", type=int, default=10_000_000)
    parser.add_argument("--points", type=int, default=8)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    small, large = task_for(args.designs // 10, args.points), task_for(args.designs, args.points)
    step = chunk_size(large)
    print(f"chunk rule: {step} designs per task; a chunk's arrays about "
          f"{6 * 16 * args.points * step / 2**20:.1f} MB (6 complex arrays x {args.points} frequencies x designs)")
    t0 = time.perf_counter()
    run_sweep(small)
    local_per_design = (time.perf_counter() - t0) / small.grid.size
    print(f"one process, {small.grid.size:,} designs: {local_per_design * 1e6:.2f} us per design; "
          f"client peak RSS {peak_rss_mb():.0f} MB")
    with LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        base = client.run(peak_rss_mb)
        print(f"workers started: peak RSS {', '.join(f'{v:.0f}' for v in base.values())} MB")
        for task in (small, large):
            t0 = time.perf_counter()
            out = run_sweep(task, client)
            elapsed = time.perf_counter() - t0
            assert all(np.all(np.isfinite(v)) for v in out.values()), "a metric is not finite"
            held = task.grid.size * len(out) * 8 / 2**20
            workers = client.run(peak_rss_mb)
            print(f"{task.grid.size:>12,} designs in {elapsed:.1f} s ({elapsed / task.grid.size * 1e6:.2f} us per "
                  f"design, ratio to one process {local_per_design * task.grid.size / elapsed:.2f}): worker peak RSS "
                  f"{', '.join(f'{v:.0f}' for v in workers.values())} MB; client peak RSS {peak_rss_mb():.0f} MB "
                  f"(results held {held:.0f} MB)")
            del out


if __name__ == "__main__":
    main()
