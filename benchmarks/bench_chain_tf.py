"""Benchmark: the exact transfer function of one pair of an n-mass chain with distinct parameters.

A chain of ``n`` masses (m_i), the first on a moving base through k_0, c_0, neighbours joined by
k_i, c_i; the pair is the last mass's displacement over the base.  Measured (wall time,
``time.perf_counter``): :func:`symveh.compact_tf.compact_transfer` building the straight-line form,
then the check against numpy's state space at 8 random points (relative error printed).  Anchor: the
expanded Cramer determinant by sympy (``Matrix.det(method="berkowitz")`` of the impedance matrix)
for the small n where it finishes within ``--anchor-limit`` seconds' worth of sizes (default n <= 5),
so the ratio is printed there; the issue's targets are 10 s at n = 12 and 60 s at n = 20.

Usage::

    python benchmarks/bench_chain_tf.py                  # n = 4, 5, 12, 20
    python benchmarks/bench_chain_tf.py --sizes 12 20 40
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import sympy as sp

from symveh.compact_tf import compact_transfer
from symveh.transfer import s


def chain(n: int):
    """Z, r, c of the n-mass chain (distinct symbols)."""
    m = sp.symbols(f"m1:{n + 1}", positive=True)
    k = sp.symbols(f"k0:{n}", positive=True)
    c = sp.symbols(f"c0:{n}", positive=True)
    Z = sp.zeros(n, n)
    for i in range(n):
        nxt = (c[i + 1] * s + k[i + 1]) if i + 1 < n else 0
        Z[i, i] = m[i] * s**2 + c[i] * s + k[i] + nxt
        if i + 1 < n:
            Z[i, i + 1] = Z[i + 1, i] = -nxt
    r, out = sp.zeros(n, 1), sp.zeros(n, 1)
    r[0], out[n - 1] = c[0] * s + k[0], 1
    return Z, r, out


def state_space_check(tf, Z, r, out, seed: int = 0) -> float:
    """Largest relative error of the compact form against C (sI - A)^-1 B from numpy at random points."""
    rng = np.random.default_rng(seed)
    scale = {"m": (1.0, 50.0), "k": (1e3, 1e5), "c": (10.0, 1e3)}
    values = {x: rng.uniform(*scale[x.name[0]]) for x in tf.parameters}
    names = list(values)

    def numeric(e):
        return np.array(sp.lambdify(names, e, "numpy")(*values.values()), dtype=float)

    n = Z.rows
    M, C, K = numeric(Z.diff(s, 2) / 2), numeric(Z.diff(s).subs(s, 0)), numeric(Z.subs(s, 0))
    B0, B1 = numeric(r.subs(s, 0)), numeric(r.diff(s))
    Mi = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Mi @ K, -Mi @ C]])
    B = np.vstack([Mi @ B1, Mi @ (B0 - C @ Mi @ B1)])
    Cy = np.hstack([numeric(out.T), np.zeros((1, n))])
    points = 1j * rng.uniform(0.5, 30.0, 8)  # where the response is not below rounding (it falls as w^-2n)
    ref = np.array([(Cy @ np.linalg.solve(p * np.eye(2 * n) - A, B))[0, 0] for p in points])
    got = tf.evaluate(points, **{x.name: v for x, v in values.items()})
    return float(np.max(np.abs(got - ref) / np.abs(ref)))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[4, 5, 12, 20])
    ap.add_argument("--anchor-max", type=int, default=5, help="largest n for the expanded sympy anchor")
    args = ap.parse_args()
    for n in args.sizes:
        Z, r, out = chain(n)
        t0 = time.perf_counter()
        tf = compact_transfer(Z, r, out)
        built = time.perf_counter() - t0
        error = state_space_check(tf, Z, r, out)
        line = (f"n = {n:2d}: compact {built:.3f} s, {len(tf.num.steps) + len(tf.den.steps)} steps, "
                f"{tf.size} operations, relative error {error:.1e}")
        if n <= args.anchor_max:
            t0 = time.perf_counter()
            den = sp.expand(Z.det(method="berkowitz"))
            anchor = time.perf_counter() - t0
            line += (f"; anchor sympy det (denominator only) {anchor:.2f} s, {len(sp.Add.make_args(den))} terms, "
                     f"ratio {anchor / built:.0f}")
        print(line, flush=True)


if __name__ == "__main__":
    main()
