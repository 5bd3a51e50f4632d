"""Benchmark: nonlinear full_car_nl over a bump: one design, and a sweep of many designs in one call.

Measured (wall time, ``time.perf_counter``; every kernel compiled and cached before any timing, the
compile time printed on its own)
-------------------------------------------------------------------------------------------------
1. **one rhs call** -- the compiled kernel (``nonlinear_kernels(mod, "numba").single(p)``) against the
   generated numpy ``rhs`` at the same point (best of 2,000 calls each).
2. **one design** -- ``simulate_nonlinear(model, bump, 2 s)`` (scipy Radau, the generated Jacobian)
   with ``backend="numba"`` against the anchor ``backend="numpy"``: scipy's solve_ivp Radau on the
   plain-numpy right-hand side.  (PyDy's Cython right-hand side is not the anchor here: building it
   needs Cython and a C compiler on the machine, which symveh's users are not assumed to have.)
3. **a sweep** -- ``simulate_nonlinear_batch`` of ``--designs`` designs (c_s and k_sf varied) in one
   call (trapezoidal rule, dt = 1 ms, four outputs kept) against looping ``simulate_nonlinear`` per
   design: ``--loop`` designs looped and scaled to ``--designs``, with the compiled kernels (the
   strongest loop) and with numpy.

Before any ratio is printed the compiled rhs, Jacobian and outputs are checked equal to numpy's
(rtol 1e-12) and the batch's first design against the Radau run (within 2e-3 of each output's peak).

Usage::

    python benchmarks/bench_nonlinear.py                 # 1,000 designs, 20 looped
    python benchmarks/bench_nonlinear.py --designs 200 --loop 4
"""

from __future__ import annotations

import argparse
import time
import timeit

import numpy as np

from symveh.analysis.batch_nonlinear import simulate_nonlinear_batch
from symveh.analysis.roads import Bump
from symveh.analysis.simulate import simulate_nonlinear
from symveh.loader import load_model
from symveh.numeric.compiled import nonlinear_kernels, pack_parameters
from symveh.numeric.loader import load_generated

OUTPUTS = ["body_acceleration", "seat_acceleration", "travel_fl", "tyre_force_rl"]


def _designs(n: int, seed: int = 1) -> dict:
    rng = np.random.default_rng(seed)
    return {"c_s": rng.uniform(600.0, 2000.0, n), "k_sf": rng.uniform(25e3, 45e3, n)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--designs", type=int, default=1000)
    ap.add_argument("--loop", type=int, default=20)
    ap.add_argument("--t-end", type=float, default=2.0)
    args = ap.parse_args()
    model = load_model("full_car_nl")
    mod = load_generated(model)
    bump = Bump(height=0.05, speed=10.0)

    t0 = time.perf_counter()
    fast, ref = nonlinear_kernels(mod, "numba"), nonlinear_kernels(mod, "numpy")
    p = pack_parameters(mod, mod.DEFAULTS)
    rest = np.concatenate([mod.static_equilibrium(), np.zeros(7)])
    x, u, ud = rest + 1e-3, np.full(8, 1e-3), np.full(8, 1e-2)
    for f in ("rhs", "jacobian", "outputs"):
        np.testing.assert_allclose(getattr(fast, f)(x, u, ud, p), getattr(ref, f)(x, u, ud, p), rtol=1e-12, atol=1e-9)
    rhs, _, _ = fast.single(p)
    print(f"compile (or load from the disk cache): {time.perf_counter() - t0:.1f} s")

    n = 2000
    fast_us = min(timeit.repeat(lambda: rhs(x, u, ud), number=n, repeat=3)) / n * 1e6
    numpy_us = min(timeit.repeat(lambda: mod.rhs(x, u, ud), number=n // 10, repeat=3)) / (n // 10) * 1e6
    print(f"one rhs call: numba {fast_us:.1f} us, numpy {numpy_us:.1f} us, ratio {numpy_us / fast_us:.1f}")

    timings = {}
    for backend in ("numba", "numpy"):
        t0 = time.perf_counter()
        one = simulate_nonlinear(model, bump, args.t_end, outputs=OUTPUTS, backend=backend)
        timings[backend] = time.perf_counter() - t0
    print(f"one design, Radau: numba {timings['numba']:.2f} s, anchor numpy {timings['numpy']:.2f} s, "
          f"ratio {timings['numpy'] / timings['numba']:.2f}")

    designs = _designs(args.designs)
    t0 = time.perf_counter()
    batch = simulate_nonlinear_batch(model, bump, args.t_end, dt=1e-3, params=designs, outputs=OUTPUTS,
                                     backend="numba")
    t_batch = time.perf_counter() - t0
    check = simulate_nonlinear(model, bump, args.t_end, params={k: v[0] for k, v in designs.items()},
                               outputs=OUTPUTS, backend="numba")
    peak = np.max(np.abs(check.outputs), axis=0)
    error = np.max(np.abs(batch.outputs[0] - check.outputs), axis=0) / peak
    assert np.all(error < 2e-3), dict(zip(OUTPUTS, error))  # Radau (rtol 1e-6) carries its own error
    loops = {}
    for backend in ("numba", "numpy"):
        t0 = time.perf_counter()
        for i in range(args.loop):
            simulate_nonlinear(model, bump, args.t_end, params={k: v[i] for k, v in designs.items()},
                               outputs=OUTPUTS, backend=backend)
        loops[backend] = (time.perf_counter() - t0) / args.loop * args.designs
    print(f"{args.designs} designs: batch {t_batch:.1f} s (largest error {np.max(error):.1e} of the peak); "
          f"looped solve_ivp, {args.loop} looped and scaled: numba {loops['numba']:.0f} s, numpy {loops['numpy']:.0f} s")
    print(f"ratio against the compiled loop {loops['numba'] / t_batch:.1f}, against the numpy loop "
          f"{loops['numpy'] / t_batch:.1f}")
    del one


if __name__ == "__main__":
    main()
