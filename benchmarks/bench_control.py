"""Benchmark symveh.control: a batch of PID gain sets against a step requirement, against looping python-control.

Measured (best of ``--repeat`` wall times with ``time.perf_counter``)
--------------------------------------------------------------------
The quarter bus with a PID on ``Y1 = X1 - X2`` acting through ``U``, the road
``W`` a 0.1 m step; requirements ``step:0.1m Y1 band:5mm settle:5s`` and
``step:0.1m Y1 peak:5mm``; 10 s at ``--dt`` (default 1 ms, 10,001 samples).
``--sets`` gain sets (default 10,000), Kp and Ki log-uniform in 1e4..1e7, Kd in
1e3..1e6, Tf = 10 ms.

1. **symveh batch** -- one :func:`symveh.control.evaluate.evaluate` call on the
   closed loop for every set: the closed-loop A..D from the generated code
   (batched), eigenvalues, the exact modal step response of the stable sets,
   the settling time and the peak.  Closing the loop (derivation and code
   built in memory) is timed apart, once: ``close+derive s``.
2. **python-control loop** -- per set: ``C = Kp + Ki/s + Kd s/(Tf s + 1)`` as a
   ``control.tf``, ``L = control.feedback(1, C G1) * G2`` (G1, G2 built once
   beforehand from the plant), its poles (stability), ``control.step_response(0.1 L, T)``
   on the same grid, then the same settling time and peak from its output.
   ``--loop-sets`` of them are timed (default 200: one set takes about 0.1 s) and the
   time per set is scaled to ``--sets``; ``--loop-sets`` equal to ``--sets`` times them all.

Before printing, the looped sets' verdicts (stable or not) and values (settling time
equal on the grid, peak to 1e-6) are checked against the batch's.

Usage
-----
::

    python benchmarks/bench_control.py [--sets 10000] [--loop-sets 200] [--dt 1e-3] [--repeat 3] [--json out.json]

The ratio is the python-control time for all the sets over symveh's: above 1 symveh is faster.
No test asserts on these figures.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import control
import numpy as np

from symveh import load_model, numeric
from symveh.control import PID, close_loop
from symveh.control.evaluate import evaluate
from symveh.control.requirements import parse_requirement

ROOT = Path(__file__).resolve().parent.parent
REQUIREMENTS = ("step:0.1m Y1 band:5mm settle:5s", "step:0.1m Y1 peak:5mm")
T_END, TF = 10.0, 0.01


def gain_sets(n: int, seed: int = 0) -> dict[str, np.ndarray]:
    """``n`` gain sets, log-uniform (fixed seed)."""
    rng = np.random.default_rng(seed)
    return {"Kp": 10 ** rng.uniform(4, 7, n), "Ki": 10 ** rng.uniform(4, 7, n), "Kd": 10 ** rng.uniform(3, 6, n),
            "Tf": np.full(n, TF)}


def python_control_loop(bus, gains: dict[str, np.ndarray], t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Stable, settling time and peak per set, one python-control loop after another."""
    G1 = numeric.transfer_function(bus, "U", "Y1")
    G2 = numeric.transfer_function(bus, "W", "Y1")
    n = len(gains["Kp"])
    stable, settle, peak = np.zeros(n, dtype=bool), np.full(n, np.nan), np.full(n, np.nan)
    dt = t[1] - t[0]
    for i in range(n):
        kp, ki, kd, tf = (gains[k][i] for k in ("Kp", "Ki", "Kd", "Tf"))
        C = control.tf([kp * tf + kd, kp + ki * tf, ki], [tf, 1.0, 0.0])
        L = control.feedback(control.tf(1, 1), C * G1) * G2
        stable[i] = bool(np.all(L.poles().real < 0))
        if not stable[i]:
            continue
        y = np.squeeze(control.step_response(0.1 * L, T=t).outputs)
        outside = np.flatnonzero(np.abs(y) > 0.005)
        settle[i] = 0.0 if outside.size == 0 else np.nan if outside[-1] == t.size - 1 else t[outside[-1]] + dt
        peak[i] = np.max(np.abs(y))
    return stable, settle, peak


def main() -> None:
    """Run the benchmark and print the table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sets", type=int, default=10000)
    parser.add_argument("--loop-sets", type=int, default=200)
    parser.add_argument("--dt", type=float, default=1e-3)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()

    bus = load_model("quarter_bus", ROOT)
    start = time.perf_counter()
    loop = close_loop(bus, PID(Kp=8e5, Ki=6e5, Kd=2e5, Tf=TF), "U", "Y1")
    units = {y.name: y.unit for y in loop.model.outputs}
    reqs = [parse_requirement(text, units) for text in REQUIREMENTS]
    evaluate(loop.model, reqs, t_end=T_END, dt=args.dt)             # derivation and generated code, once
    close_time = time.perf_counter() - start

    gains = gain_sets(args.sets)
    best = np.inf
    for _ in range(args.repeat):
        start = time.perf_counter()
        ev = evaluate(loop.model, reqs, gains, t_end=T_END, dt=args.dt)
        best = min(best, time.perf_counter() - start)

    k = min(args.loop_sets, args.sets)
    subset = {name: v[:k] for name, v in gains.items()}
    t = np.arange(0.0, T_END + args.dt / 2, args.dt)
    start = time.perf_counter()
    stable, settle, peak = python_control_loop(bus, subset, t)
    loop_time = time.perf_counter() - start
    scaled = loop_time / k * args.sets

    assert np.array_equal(stable, ev.stable[:k]), "stability verdicts differ"
    ok = stable
    assert np.allclose(settle[ok], ev.values[:k, 0][ok], rtol=0, atol=1e-9, equal_nan=True), "settling times differ"
    assert np.allclose(peak[ok], ev.values[:k, 1][ok], rtol=1e-6), "peaks differ"

    figures = {"sets": args.sets, "samples": int(t.size), "stable_sets": int(ev.stable.sum()),
               "met_all": int(ev.met.all(axis=1).sum()), "close_derive_s": close_time, "symveh_batch_s": best,
               "loop_sets_timed": k, "python_control_loop_s_per_set": loop_time / k,
               "python_control_loop_s_scaled": scaled, "ratio": scaled / best}
    print(f"{'sets':>6} {'samples':>8} {'stable':>7} {'met':>5} {'close+derive s':>15} {'symveh batch s':>15} "
          f"{'control s/set':>14} {'control all s':>14} {'ratio':>8}")
    print(f"{args.sets:>6} {t.size:>8} {figures['stable_sets']:>7} {figures['met_all']:>5} {close_time:>15.3f} "
          f"{best:>15.3f} {loop_time / k:>14.4f} {scaled:>14.1f} {scaled / best:>8.1f}")
    if k < args.sets:
        print(f"(python-control looped over {k} sets, scaled to {args.sets}; --loop-sets {args.sets} times them all)")
    if args.json:
        args.json.write_text(json.dumps(figures, indent=2))


if __name__ == "__main__":
    main()
