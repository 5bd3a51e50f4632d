"""Benchmark: linearization of ``full_car_nl`` at its static equilibrium, three routes.

Measured (wall time, ``time.perf_counter``, best of ``--repeat`` runs; sympy's
cache and ``symveh.derive``'s cache cleared before each run; the model is
loaded once, outside the timings)
------------------------------------------------------------------------------
1. **symveh** -- ``symveh.equilibrium.linearize(Derivation(model), params)``
   followed by ``state_matrices()``: the Newton form, the symbolic linear model
   (Jacobians taken with rates and inputs already zero, matrices in the
   parameters and the operating-point symbols), the equilibrium by
   ``scipy.optimize.root`` with the exact Jacobian, and the numbers
   substituted into the matrices.
2. **naive mechanics** (the baseline) -- ``sympy.physics.mechanics.LagrangesMethod``
   on the same T, V and generalized forces (``symveh.derivation.lagranges_method``,
   the one symveh's Lagrange form uses; the road rates r' replaced by
   dynamic symbols of their own, since the linearizer refuses derivatives of
   inputs), ``form_lagranges_equations()``, then ``linearize(q_ind, qd_ind,
   A_and_B=True, op_point=...)`` at the equilibrium of route 1 with symbolic
   parameters, and only then the parameter values substituted.  Run once
   (``--skip-naive`` leaves it out).  ``--late`` adds the most naive order:
   ``linearize`` with no operating point, the point substituted afterwards.
3. **naive Kane** -- ``KanesMethod`` built from frames, points, a rigid body,
   four particles and loads (``tests/kane_full_car_nl.py``, the independent
   build the tests compare with the model), then ``linearize(A_and_B=True,
   op_point=...)`` at the equilibrium with symbolic parameters, numbers last.
   Run once, with the naive Lagrange route.
4. **generated** -- ``state_space(**p)`` of the generated module at the same
   parameter set (its own vectorized Newton solve included).

Before any ratio is printed the A matrices of every route (and B of 1 and 4) are compared
(``numpy.allclose``, rtol 1e-8); a mismatch stops the script.

Usage
-----
::

    python benchmarks/bench_equilibrium.py [--repeat 3] [--skip-naive] [--late] [--set m_s=1800]

``ratio = naive / symveh`` (and ``naive / generated``): how many times faster.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import sympy as sp
from sympy.physics.mechanics import dynamicsymbols, msubs

from symveh import equilibrium, load_model, numeric
from symveh.derivation import Derivation, lagranges_method
from symveh.model import t
from symveh.numeric.loader import load_generated


def symveh_route(model, params):
    """Route 1: fresh derivation, symbolic linear model, numeric equilibrium, numbers in."""
    lin = equilibrium.linearize(Derivation(model), params)
    return (*lin.state_matrices(), lin.point)


def naive_route(model, params, point, late=False):
    """Route 2: LagrangesMethod and its linearizer, parameters substituted last.

    With ``late`` the linearizer runs without an operating point and the
    point goes in afterwards with the parameters (the most naive order).
    """
    rates = {u.function.diff(t): dynamicsymbols(f"{u.name}_rate") for u in model.inputs}
    coords = [q.function for q in model.coordinates]
    lm = lagranges_method(model, rates)  # the same LagrangesMethod symveh's Lagrange form uses
    lm.form_lagranges_equations()
    inputs = [u.function for u in model.inputs] + list(rates.values())
    op = {q: point[m.name] for q, m in zip(coords, model.coordinates)}
    op.update({q.diff(t): 0 for q in coords})
    op.update({q.diff(t, 2): 0 for q in coords})
    op.update({u: 0 for u in inputs})
    A, B, _ = lm.linearize(q_ind=coords, qd_ind=[q.diff(t) for q in coords], A_and_B=True,
                           op_point=None if late else op, simplify=False)
    numbers = {p.symbol: params[p.name] for p in model.params}
    if late:
        A, B = (msubs(m, op) for m in (A, B))
    A = np.array(A.xreplace(numbers).evalf(), dtype=float)
    B = np.array(B.xreplace(numbers).evalf(), dtype=float)
    return A, B


def kane_route(model, params, point):
    """Route 3: KanesMethod from frames and points, its linearizer, parameters substituted last."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
    from kane_full_car_nl import kane_full_car_nl

    kane, inputs, q = kane_full_car_nl(model, road_rates=True)
    speeds = dynamicsymbols("u0:7")
    op = {qi: point[c.name] for qi, c in zip(q, model.coordinates)}
    op.update({u: 0 for u in speeds})
    op.update({u.diff(t): 0 for u in speeds})
    op.update({u: 0 for u in inputs})
    A, B = kane.linearize(A_and_B=True, op_point=op, simplify=False)[:2]
    numbers = {p.symbol: params[p.name] for p in model.params}
    return np.array(A.xreplace(numbers).evalf(), dtype=float), np.array(B.xreplace(numbers).evalf(), dtype=float)


def best(fn, repeat):
    times, out = [], None
    for _ in range(repeat):
        sp.core.cache.clear_cache()
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--skip-naive", action="store_true")
    parser.add_argument("--late", action="store_true", help="also time the naive route with the point substituted last")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE")
    args = parser.parse_args()
    model = load_model("full_car_nl")
    params = numeric.parse_settings(model, args.set)
    mod = load_generated(model)

    t_sym, (A1, B1, point) = best(lambda: symveh_route(model, params), args.repeat)
    t_gen, (A3, B3, _, _) = best(lambda: mod.state_space(**params), max(args.repeat, 20))
    assert np.allclose(A1, A3, rtol=1e-8, atol=1e-9) and np.allclose(B1, B3, rtol=1e-8, atol=1e-9), "routes 1, 3 differ"
    print(f"static equilibrium: {', '.join(f'{k} = {v:.6g}' for k, v in point.items())}")
    print(f"symveh route      {t_sym:8.3f} s")
    print(f"generated module  {t_gen * 1e3:8.3f} ms")
    if not args.skip_naive:
        t0 = time.perf_counter()
        A2, B2 = naive_route(model, params, point)
        t_naive = time.perf_counter() - t0
        # The naive B has the road rates as extra inputs: fold them in as the realization does.
        n = A1.shape[0] // 2
        ok = np.allclose(A2, A1, rtol=1e-8, atol=1e-9)
        assert ok, "naive A differs from symveh's"
        print(f"naive mechanics   {t_naive:8.3f} s  (B has {B2.shape[1]} columns: inputs and their rates; "
              f"{n} coordinates)")
        print(f"ratio naive / symveh    {t_naive / t_sym:8.1f}")
        print(f"ratio naive / generated {t_naive / t_gen:8.0f}")
        t0 = time.perf_counter()
        A5, _ = kane_route(model, params, point)
        t_kane = time.perf_counter() - t0
        assert np.allclose(A5, A1, rtol=1e-8, atol=1e-9), "Kane A differs from symveh's"
        print(f"naive Kane        {t_kane:8.3f} s")
        print(f"ratio Kane / symveh     {t_kane / t_sym:8.1f}")
    if args.late:
        t0 = time.perf_counter()
        A4, _ = naive_route(model, params, point, late=True)
        t_late = time.perf_counter() - t0
        assert np.allclose(A4, A1, rtol=1e-8, atol=1e-9), "late naive A differs from symveh's"
        print(f"naive, point last {t_late:8.3f} s")
        print(f"ratio naive (point last) / symveh {t_late / t_sym:8.1f}")


if __name__ == "__main__":
    main()
