"""A 1,000-design batch simulation with BLAS pinned to one thread (symveh's default) against unpinned.

``symveh.analysis.simulate.simulate_linear`` runs its discretization and
recurrence inside ``threadpoolctl.threadpool_limits(limits=1, user_api="blas")``.
The anchor is the same call with that limit replaced by a no-op, so BLAS uses
its default thread count (``--threads`` sets it explicitly, e.g. 2).

Measured, in one run, best of ``--repeat``: full_car (14 states) with
``--designs`` values of ``c_s`` (default 1,000) over a 5 cm bump at 10 m/s, one
output (``z``), ``--t-end`` 1 s at ``dt = 1e-3``, ``hold="zoh"`` (``--hold foh``
for the default hold).  ``--load K`` starts K busy processes (one pure-Python
spin loop each) for the whole measurement, standing in for a busy machine.
Before timing, both variants are checked to give the same outputs
(``numpy.allclose``, ``rtol=1e-12``).

Usage
-----
::

    python benchmarks/bench_blas_threads.py [--designs 1000] [--repeat 3] [--load 2] [--hold zoh]

``ratio = unpinned / pinned``: above 1, pinning is that many times faster.  No
test asserts on it.
"""

from __future__ import annotations

import argparse
import contextlib
import multiprocessing

import numpy as np
from bench_pipeline import best_of
from threadpoolctl import threadpool_info, threadpool_limits

from symveh import load_model
from symveh.analysis import simulate
from symveh.analysis.roads import Bump


def spin(stop) -> None:
    """Burn one core until ``stop`` is set."""
    while not stop.is_set():
        sum(range(10_000))


def run(model, designs: int, t_end: float, hold: str) -> np.ndarray:
    c_s = np.linspace(500.0, 5000.0, designs)
    return simulate.simulate_linear(model, Bump(height=0.05, length=0.5, speed=10.0), t_end=t_end, dt=1e-3,
                                    params={"c_s": c_s}, outputs=["z"], hold=hold).outputs


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--designs", type=int, default=1000)
    parser.add_argument("--t-end", type=float, default=1.0)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--load", type=int, default=0, help="busy background processes during the run")
    parser.add_argument("--threads", type=int, default=None, help="BLAS threads for the unpinned run")
    parser.add_argument("--hold", choices=simulate.HOLDS, default="zoh")
    args = parser.parse_args()

    model = load_model("full_car")
    blas = [(p["internal_api"], p["num_threads"]) for p in threadpool_info() if p["user_api"] == "blas"]
    pinned = lambda: run(model, args.designs, args.t_end, args.hold)  # noqa: E731

    def unpinned():
        limits = (threadpool_limits(limits=args.threads, user_api="blas") if args.threads
                  else contextlib.nullcontext())
        original = simulate.threadpool_limits
        simulate.threadpool_limits = lambda **_: contextlib.nullcontext()
        try:
            with limits:
                return run(model, args.designs, args.t_end, args.hold)
        finally:
            simulate.threadpool_limits = original

    # Two BLAS threads sum in another order: rounding-level differences, relative to the peak where z crosses 0.
    a, b = pinned(), unpinned()
    assert np.allclose(a, b, rtol=1e-12, atol=1e-12 * np.max(np.abs(a))), "pinned and unpinned runs differ"
    stop = multiprocessing.Event()
    load = [multiprocessing.Process(target=spin, args=(stop,), daemon=True) for _ in range(args.load)]
    for p in load:
        p.start()
    try:
        pinned_s = best_of(pinned, args.repeat)
        unpinned_s = best_of(unpinned, args.repeat)
    finally:
        stop.set()
        for p in load:
            p.join()
    print(f"full_car, {args.designs} designs, {args.t_end} s at dt 1 ms, hold {args.hold}, "
          f"{args.load} busy processes, BLAS {blas}, best of {args.repeat}")
    print(f"  pinned to 1 BLAS thread   {pinned_s:8.3f} s")
    print(f"  unpinned ({args.threads or 'default'} threads)     {unpinned_s:8.3f} s   "
          f"ratio unpinned/pinned {unpinned_s / pinned_s:6.2f}")


if __name__ == "__main__":
    main()
