"""Benchmark: nonlinear full_car_nl over a bump, against PyDy's Cython right-hand side; a sweep of many designs.

Measured (wall time, ``time.perf_counter``; symveh's numba kernels warm, i.e. compiled and loaded from
numba's disk cache before any timing; the compile from a cold cache timed on its own, in a subprocess
with an empty ``NUMBA_CACHE_DIR``)
------------------------------------------------------------------------------------------------------
1. **one rhs call** -- symveh's compiled kernel (``nonlinear_kernels(mod, "numba").single(p)``), the
   generated numpy ``rhs`` and the anchor, PyDy's Cython ``rhs(x, t, r, p)`` (``benchmarks/pydy_anchor.py``:
   ``generate_ode_function(..., generator="cython")`` on the independent KanesMethod build of
   ``tests/kane_full_car_nl.py``), all at the same state (best of 3 x 5,000 calls).
2. **one design, 2 s bump, Radau** -- the same ``scipy.integrate.solve_ivp`` calls for every right-hand
   side: :func:`radau` repeats ``simulate_nonlinear``'s loop (one call per stretch between the bump's
   breakpoints, ``max_step`` bound where the road varies, ``rtol=1e-6``, ``atol=1e-9``, the same samples).
   Rows: PyDy's Cython rhs (the anchor; PyDy makes no Jacobian, so Radau differences the rhs); symveh's
   compiled rhs in the same setting; symveh's compiled rhs with its generated Jacobian (what
   ``simulate_nonlinear`` does); and the public ``simulate_nonlinear(..., backend="numba")`` and
   ``backend="numpy"`` calls (those include the parameter checks and the outputs).  ``--repeat`` rounds
   of every row in turn, the best wall and the best CPU (process) time of each row kept (numpy: one
   run); on a shared machine the CPU figures are the steadier.
3. **a sweep** -- ``simulate_nonlinear_batch`` of ``--designs`` designs (c_s and k_sf varied) in one call
   (trapezoidal rule, dt = 1 ms, four outputs kept) against looping ``simulate_nonlinear`` per design:
   ``--loop`` designs looped and scaled to ``--designs``, with the compiled kernels and with numpy.

Checks before any ratio is printed: the compiled rhs, Jacobian and outputs equal numpy's (rtol 1e-12);
PyDy's rhs equals symveh's at 20 random states (rates of both signs, wheels off the ground; within
1e-10 of the largest entry of each state derivative); the PyDy and symveh trajectories agree (every
moving state within 1e-4 of its largest excursion; roll, at rest on a bump under both tracks, within
1e-9); the batch's first design matches the Radau run (2e-3 of each output's peak).

PyDy and Cython are optional: without them the PyDy rows are skipped with the install command
(``pip install cython pydy``; the Cython generator also needs a C compiler).

Usage::

    python benchmarks/bench_nonlinear.py                          # everything: 1,000 designs, 20 looped
    python benchmarks/bench_nonlinear.py --no-sweep --repeat 3    # rhs and one design only
    python benchmarks/bench_nonlinear.py --designs 200 --loop 4 --no-cold
"""

from __future__ import annotations

import argparse
import functools
import gc
import os
import subprocess
import sys
import tempfile
import time
import timeit

import numpy as np
import pydy_anchor
from scipy.integrate import solve_ivp

from symveh.analysis.batch_nonlinear import simulate_nonlinear_batch
from symveh.analysis.roads import Bump, apply_excitation
from symveh.analysis.simulate import default_max_step, simulate_nonlinear, time_grid
from symveh.loader import load_model
from symveh.numeric.compiled import nonlinear_kernels, pack_parameters
from symveh.numeric.loader import load_generated

OUTPUTS = ["body_acceleration", "seat_acceleration", "travel_fl", "tyre_force_rl"]
RTOL, ATOL = 1e-6, 1e-9  # simulate_nonlinear's defaults

COLD = """
import time
t0 = time.perf_counter()
import numpy as np
from symveh.loader import load_model
from symveh.numeric.compiled import nonlinear_kernels, pack_parameters
from symveh.numeric.loader import load_generated
mod = load_generated(load_model("full_car_nl"))
rhs, jac, out = nonlinear_kernels(mod, "numba").single(pack_parameters(mod, mod.DEFAULTS))
x, u = np.zeros(14), np.zeros(8)
rhs(x, u, u), jac(x, u, u), out(x, u, u)
print(time.perf_counter() - t0)
"""


def cold_compile_seconds() -> float:
    """Import, compile and first call of the three kernels in a fresh process with an empty numba cache."""
    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "NUMBA_CACHE_DIR": cache}
        run = subprocess.run([sys.executable, "-c", COLD], env=env, capture_output=True, text=True, check=True)
    return float(run.stdout.split()[-1])


def radau(fun, jac, signals, x0: np.ndarray, t: np.ndarray, step: float) -> np.ndarray:
    """The states at ``t``: ``simulate_nonlinear``'s solve_ivp calls (Radau), with ``jac`` or without (None)."""
    edges = [0.0] + sorted({b for b in signals.breakpoints() if 0 < b < t[-1]}) + [float(t[-1])]
    states, x = np.zeros((t.size, x0.size)), x0
    kwargs = {} if jac is None else {"jac": jac}
    for lo, hi in zip(edges[:-1], edges[1:]):
        mask = (t >= lo) & ((t <= hi) if hi == edges[-1] else (t < hi))
        times = t[mask]
        extra = times.size == 0 or times[-1] < hi
        t_eval = np.append(times, hi) if extra else times
        bound = step if signals.varies(lo, hi) else np.inf
        sol = solve_ivp(fun, (lo, hi), x, method="Radau", t_eval=t_eval, max_step=bound, rtol=RTOL, atol=ATOL,
                        **kwargs)
        assert sol.status == 0, sol.message
        states[mask] = (sol.y[:, :-1] if extra else sol.y).T
        x = sol.y[:, -1]
    return states


def timed(run) -> tuple[np.ndarray, object]:
    """``([wall, CPU] seconds, result)`` of one call of ``run()``."""
    gc.collect()  # the garbage of the run before is not charged to this one
    wall, cpu = time.perf_counter(), time.process_time()
    out = run()
    return np.array([time.perf_counter() - wall, time.process_time() - cpu]), out


def _designs(n: int, seed: int = 1) -> dict:
    rng = np.random.default_rng(seed)
    return {"c_s": rng.uniform(600.0, 2000.0, n), "k_sf": rng.uniform(25e3, 45e3, n)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--designs", type=int, default=1000)
    ap.add_argument("--loop", type=int, default=20)
    ap.add_argument("--t-end", type=float, default=2.0)
    ap.add_argument("--repeat", type=int, default=3, help="runs of each one-design row (best taken)")
    ap.add_argument("--no-cold", action="store_true", help="skip the compile from a cold numba cache")
    ap.add_argument("--no-sweep", action="store_true", help="skip the many-design sweep")
    args = ap.parse_args()
    model = load_model("full_car_nl")
    mod = load_generated(model)
    bump = Bump(height=0.05, speed=10.0)

    if not args.no_cold:
        print(f"symveh kernels compiled from a cold cache (fresh process, import included): "
              f"{cold_compile_seconds():.1f} s")
    t0 = time.perf_counter()
    fast, ref = nonlinear_kernels(mod, "numba"), nonlinear_kernels(mod, "numpy")
    p = pack_parameters(mod, mod.DEFAULTS)
    rhs, jacobian, _ = fast.single(p)
    rest = np.concatenate([mod.static_equilibrium(), np.zeros(7)])
    x, u, ud = rest + 1e-3, np.full(8, 1e-3), np.full(8, 1e-2)
    rhs(x, u, ud)
    print(f"symveh kernels warm (loaded from numba's disk cache): {time.perf_counter() - t0:.2f} s")
    for f in ("rhs", "jacobian", "outputs"):
        np.testing.assert_allclose(getattr(fast, f)(x, u, ud, p), getattr(ref, f)(x, u, ud, p), rtol=1e-12, atol=1e-9)

    absent = pydy_anchor.missing()
    pydy_rhs = None
    if absent:
        print(f"PyDy anchor skipped: {absent}")
    else:
        with tempfile.TemporaryDirectory() as build_dir:
            pydy_rhs, built = pydy_anchor.build(model, build_dir)
        print(f"PyDy anchor built (KanesMethod, PyDy's C code, Cython and the C compiler): {built:.1f} s")
        pp = pydy_anchor.parameters(model)
        rng = np.random.default_rng(0)
        for i in range(20):  # the last ten lift wheels off the ground
            xs = rest + rng.normal(size=14) * np.r_[np.full(7, 0.02 if i < 10 else 0.1), np.full(7, 0.5)]
            us, uds = np.r_[rng.normal(size=4) * 0.02, rng.normal(size=4) * 100], rng.normal(size=8) * 0.5
            ours, theirs = rhs(xs, us, uds), pydy_rhs(xs, 0.0, pydy_anchor.pydy_inputs(us, uds), pp)
            np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-10 * np.max(np.abs(theirs)))
        print("PyDy's rhs equals symveh's at 20 random states (within 1e-10 of the largest entry)")

    n = 5000
    times = {"symveh numba": min(timeit.repeat(lambda: rhs(x, u, ud), number=n, repeat=3)) / n,
             "symveh numpy": min(timeit.repeat(lambda: mod.rhs(x, u, ud), number=n // 20, repeat=3)) / (n // 20)}
    if pydy_rhs is not None:
        r = pydy_anchor.pydy_inputs(u, ud)
        times["PyDy Cython"] = min(timeit.repeat(lambda: pydy_rhs(x, 0.0, r, pp), number=n, repeat=3)) / n
    print("\none rhs call (us):  " + ", ".join(f"{k} {v * 1e6:.1f}" for k, v in times.items()))
    if pydy_rhs is not None:
        print(f"  ratio PyDy / symveh numba {times['PyDy Cython'] / times['symveh numba']:.2f}, "
              f"PyDy / symveh numpy {times['PyDy Cython'] / times['symveh numpy']:.3f}")

    signals = apply_excitation(model, bump, dict(mod.DEFAULTS))
    assert not signals.jumps()  # a half-sine bump: no input steps, so no velocity jumps to apply
    t = time_grid(args.t_end, 1e-3)
    step = default_max_step(signals, args.t_end)
    drive = functools.lru_cache(maxsize=16)(lambda s: (signals.value(s), signals.rate(s)))
    runs = {"symveh numba rhs + Jacobian": (lambda s, y: rhs(y, *drive(s)), lambda s, y: jacobian(y, *drive(s))),
            "symveh numba rhs, differenced": (lambda s, y: rhs(y, *drive(s)), None)}
    if pydy_rhs is not None:
        # Radau's differenced Jacobian hands over strided columns, which PyDy's Cython refuses, and PyDy returns
        # one buffer it overwrites at every call, which solve_ivp keeps: a contiguous state in, a copy out.
        runs["PyDy Cython rhs, differenced"] = (
            lambda s, y: pydy_rhs(np.ascontiguousarray(y), s, pydy_anchor.pydy_inputs(*drive(s)), pp).copy(), None)
    print(f"\none design, {args.t_end:g} s bump, Radau (same solve_ivp calls), best of {args.repeat} (wall and CPU s):")
    # Rounds of every row in turn, the best of each row kept: a drifting load on the machine touches all alike.
    radau_s, states = {}, {}
    for _ in range(args.repeat):
        for label, (fun, jac) in runs.items():
            drive.cache_clear()
            seconds, states[label] = timed(lambda f=fun, j=jac: radau(f, j, signals, rest, t, step))
            radau_s[label] = np.minimum(seconds, radau_s.get(label, np.inf))
        label = "simulate_nonlinear(numba)"
        seconds, _ = timed(lambda: simulate_nonlinear(model, bump, args.t_end, outputs=OUTPUTS, backend="numba"))
        radau_s[label] = np.minimum(seconds, radau_s.get(label, np.inf))
    radau_s["simulate_nonlinear(numpy), once"], _ = timed(
        lambda: simulate_nonlinear(model, bump, args.t_end, outputs=OUTPUTS, backend="numpy"))
    ours = states["symveh numba rhs + Jacobian"]
    if pydy_rhs is not None:
        # Roll stays at rest on a bump under both tracks: its excursion is round-off, compared in absolute terms.
        excursion = np.max(np.abs(ours - rest), axis=0)
        moving = excursion > 1e-9
        diff = np.max(np.abs(states["PyDy Cython rhs, differenced"] - ours), axis=0)
        gap = diff[moving] / excursion[moving]
        assert np.all(gap < 1e-4) and np.all(diff[~moving] < 1e-9), (gap, diff)
        print(f"  PyDy and symveh trajectories agree: largest gap {np.max(gap):.1e} of a state's excursion "
              f"({np.sum(~moving)} states at rest in both, within {np.max(diff[~moving], initial=0):.0e})")
    anchor = radau_s.get("PyDy Cython rhs, differenced")
    print(f"  {'':32s} {'wall':>6s} {'CPU':>6s}" + ("   ratio PyDy / this: wall, CPU" if anchor is not None else ""))
    for label, (wall, cpu) in radau_s.items():
        ratio = f"   {anchor[0] / wall:5.2f} {anchor[1] / cpu:5.2f}" if anchor is not None else ""
        print(f"  {label:32s} {wall:6.3f} {cpu:6.3f}{ratio}")

    if args.no_sweep:
        return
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
    print(f"\n{args.designs} designs: batch {t_batch:.1f} s (largest error {np.max(error):.1e} of the peak); "
          f"looped solve_ivp, {args.loop} looped and scaled: numba {loops['numba']:.0f} s, numpy {loops['numpy']:.0f} s")
    print(f"ratio against the compiled loop {loops['numba'] / t_batch:.1f}, against the numpy loop "
          f"{loops['numpy'] / t_batch:.1f}")


if __name__ == "__main__":
    main()
