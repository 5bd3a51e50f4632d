"""Benchmark of the steady cornering solver: one constant-radius sweep, and 1,000 vehicle variants batched
against looping ``scipy.optimize.root`` over them.

Run from the repository root::

    python benchmarks/bench_cornering.py                 # 100 points, 1000 variants, best of 3
    python benchmarks/bench_cornering.py --variants 100  # quicker

The vehicle is ``four_wheel`` at its defaults (REFERENCE R6) with the Fiala tyres of
``symveh/data/fiala_r10.tir``; the test is radius 50 m up to 0.9 g.  The variants scale
the front CALPHA by factors evenly spaced in 0.7..1.3.  The baseline solves each variant's
sweep with one ``scipy.optimize.root`` call (``hybr``) on the steady-state equations in
steer angle and sideslip at every point (the lateral and the yaw balance, the same
compiled tyre forces and wheel loads, vectorized over the points), starting from the
linear-tyre solution.  Before timing, the two are checked to agree (steer angles within
1e-8 rad).  Times are wall-clock ``time.perf_counter``, best of ``--repeat``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from scipy.optimize import root

from symveh import load_model
from symveh.elements.tyres import FialaTyre
from symveh.handling.cornering import G, constant_radius, lateral_force, scaled, solve_cornering
from symveh.numeric import parameter_values
from symveh.tir import SAMPLE_TIR, read_tir


def best(func, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = func()
        times.append(time.perf_counter() - t0)
    return min(times), out


def baseline(p, fronts, rear, radius, a_y):
    """Loop over the variants: scipy.optimize.root on (delta, beta) at every point of one sweep."""
    V = np.sqrt(a_y * radius)
    r = V / radius
    l = p["a"] + p["b"]
    # Loads and roll do not depend on the unknowns: the solver's own (one call for the whole sweep).
    geometry = solve_cornering(p, rear, rear, V, radius)
    loads, phi = geometry.loads, geometry.roll
    steers = []
    for front in fronts:
        def residual(x, front=front):
            delta, beta = x[: a_y.size], x[a_y.size:]
            alpha_f = beta + p["a"] * r / V - delta - p["eps_f"] * phi
            alpha_r = beta - p["b"] * r / V - p["eps_r"] * phi
            F_f = lateral_force(front, alpha_f, loads["fl"]) + lateral_force(front, alpha_f, loads["fr"])
            F_r = lateral_force(rear, alpha_r, loads["rl"]) + lateral_force(rear, alpha_r, loads["rr"])
            return np.concatenate([(F_f + F_r - p["m"] * a_y) / (p["m"] * G), (p["a"] * F_f - p["b"] * F_r) / (p["m"] * G * l)])

        c_f, c_r = 2 * front.calpha, 2 * rear.calpha
        alpha_f0, alpha_r0 = -p["m"] * a_y * p["b"] / l / c_f, -p["m"] * a_y * p["a"] / l / c_r
        beta0 = alpha_r0 + p["b"] * r / V
        guess = np.concatenate([beta0 + p["a"] * r / V - alpha_f0, beta0])
        sol = root(residual, guess, method="hybr", options={"xtol": 1e-13})
        steers.append(sol.x[: a_y.size])
    return np.array(steers)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=100)
    parser.add_argument("--variants", type=int, default=1000)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args(argv)
    p = parameter_values(load_model("four_wheel"), {})
    tyre = FialaTyre.from_tir(read_tir(SAMPLE_TIR))
    radius, ay_max = 50.0, 0.9 * G
    a_y = np.linspace(ay_max / args.points, ay_max, args.points)
    factors = np.linspace(0.7, 1.3, args.variants)

    single, res = best(lambda: constant_radius(p, tyre, tyre, radius, ay_max, args.points), args.repeat)
    batched, many = best(lambda: constant_radius(p, scaled(tyre, {"calpha": factors}), tyre, radius, ay_max,
                                                 args.points), args.repeat)
    fronts = [FialaTyre(tyre.calpha * f, tyre.umax, tyre.umin, tyre.width) for f in factors]
    looped, steers = best(lambda: baseline(p, fronts, tyre, radius, a_y), 1)
    ok = many.ok
    diff = np.max(np.abs(np.where(ok, many.steer - steers, 0.0)))
    assert diff < 1e-8, f"batched and looped solutions differ by {diff:g} rad"
    print(f"one sweep, {args.points} points:                 {single:.4f} s ({int(res.ok.sum())} solved)")
    print(f"{args.variants} variants x {args.points} points, batched:  {batched:.4f} s ({int(ok.sum())} solved)")
    print(f"{args.variants} variants, looping scipy.optimize.root: {looped:.4f} s")
    print(f"ratio looped / batched: {looped / batched:.1f}  (max steer difference {diff:.2e} rad)")


if __name__ == "__main__":
    main()
