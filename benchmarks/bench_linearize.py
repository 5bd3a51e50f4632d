"""Linearization of full_car_nl: symveh (symengine Jacobians) against a bare symengine Jacobian and the sympy route.

Measured, all in one run, best of ``--repeat``:

1. **symveh** -- ``symveh.linear.linearize(d)`` with the default route (symengine
   Jacobians, :mod:`symveh.jacobian`): the static equilibrium, M, C, K, B0, B1,
   the output maps and the exactness flag.  Each run starts from a fresh
   ``Derivation`` whose Newton form is already built (not timed) and from a
   cleared sympy cache (``sympy.core.cache.clear_cache()``), so sympy's cache
   carries nothing over from the run before.  Converting the Newton form to
   plain symbols (``Derivation.plain_newton``) is part of the timed call, and
   so is everything after it; symveh's own memos (the plain-symbol
   substitutions of ``symveh.replace``, the placeholders of
   ``symveh.jacobian``) belong to that fresh ``Derivation`` and its call, and
   the sign proofs of ``symveh.signs`` keep nothing between calls.
2. **anchor: symengine Jacobian** -- the Newton form in plain symbols (built
   beforehand, not timed) sent to symengine with ``symengine.sympify`` and
   differentiated with ``Matrix.jacobian`` in every coordinate, rate,
   acceleration, input and input rate at once, then ``subs`` of the origin for
   rates and inputs.  It is only a yardstick: symengine takes the model's
   ``OneSidedPower`` law for a constant, so its matrices are wrong, and it
   neither finds the operating point nor returns sympy.
3. **old sympy route** -- ``linearize(d, use_symengine=False)``, started as in 1.

Before timing, the script checks that routes 1 and 3 give identical matrices.
``--all`` adds, for every built-in model, the time to derive the Newton form
and linearize it by each route (fresh caches each time): the derivation cost
the test suite pays once per model.

Usage
-----
::

    python benchmarks/bench_linearize.py [--repeat 3] [--all]

Ratios are ``anchor / symveh`` (above 1: symveh faster than the anchor) and
``sympy route / symveh``, of wall time and of CPU (process) time: on a shared
machine the CPU figures are the steadier.  No test asserts on them.
"""

from __future__ import annotations

import argparse
import dataclasses
import time

import symengine as se
import sympy as sp

from symveh import load_model
from symveh.derivation import Derivation
from symveh.linear import LinearModel, linearize
from symveh.loader import builtin_names
from symveh.model import Model


def fresh(model: Model) -> Derivation:
    """A new derivation with its Newton form built, on a cleared sympy cache."""
    sp.core.cache.clear_cache()
    d = Derivation(model)
    _ = d.newton, d.first_order
    return d


Times = tuple[float, float]  # wall and CPU (process) seconds


def clocks() -> Times:
    return time.perf_counter(), time.process_time()


def since(start: Times) -> Times:
    return tuple(now - then for now, then in zip(clocks(), start))


def best(runs: list[Times]) -> Times:
    return min(r[0] for r in runs), min(r[1] for r in runs)


def time_linearize(model: Model, use_symengine: bool) -> tuple[Times, LinearModel]:
    d = fresh(model)
    start = clocks()
    lin = linearize(d, use_symengine=use_symengine)
    return since(start), lin


def time_anchor(model: Model) -> Times:
    d = fresh(model)
    residual = d.plain_newton
    sym = d.symbols
    variables = [*sym.q, *sym.qd, *sym.qdd, *sym.u, *sym.ud]
    rest = {se.sympify(s): 0 for s in (*sym.qd, *sym.qdd, *sym.u, *sym.ud)}
    start = clocks()
    J = se.Matrix(list(residual)).jacobian(se.Matrix([se.sympify(v) for v in variables]))
    J.subs(rest)
    return since(start)


def same(a: LinearModel, b: LinearModel) -> bool:
    for f in dataclasses.fields(LinearModel):
        x, y = getattr(a, f.name), getattr(b, f.name)
        if isinstance(x, sp.MatrixBase) and (x.shape != y.shape or any(p != q for p, q in zip(x, y))):
            return False
        if not isinstance(x, sp.MatrixBase) and x != y:
            return False
    return True


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--all", action="store_true", help="also derive and linearize every built-in model")
    args = parser.parse_args()

    model = load_model("full_car_nl")
    _, fast = time_linearize(model, True)
    _, slow = time_linearize(model, False)
    assert same(fast, slow), "the symengine and sympy routes differ"
    symveh_s = best([time_linearize(model, True)[0] for _ in range(args.repeat)])
    anchor_s = best([time_anchor(model) for _ in range(args.repeat)])
    sympy_s = best([time_linearize(model, False)[0] for _ in range(args.repeat)])
    print(f"full_car_nl linearization at its static equilibrium, best of {args.repeat} (wall s, CPU s)")
    print(f"  symveh (symengine Jacobians)   {symveh_s[0]:7.3f} {symveh_s[1]:7.3f}")
    for label, t in (("anchor: symengine Jacobian", anchor_s), ("old sympy route", sympy_s)):
        print(f"  {label:30s} {t[0]:7.3f} {t[1]:7.3f}   ratio {label.split()[0].rstrip(':')}/symveh "
              f"wall {t[0] / symveh_s[0]:5.2f}, CPU {t[1] / symveh_s[1]:5.2f}")

    if args.all:
        print("\nNewton form + linearization of every built-in model (fresh caches each time; CPU s)")
        totals = [0.0, 0.0]
        for name in builtin_names():
            m = load_model(name)
            row = []
            for use in (True, False):
                sp.core.cache.clear_cache()
                start = time.process_time()
                d = Derivation(m)
                linearize(d, use_symengine=use)
                row.append(time.process_time() - start)
            totals = [t + r for t, r in zip(totals, row)]
            print(f"  {name:26s} symengine {row[0]:7.3f} s   sympy {row[1]:7.3f} s")
        print(f"  {'total':26s} symengine {totals[0]:7.3f} s   sympy {totals[1]:7.3f} s   "
              f"ratio sympy/symengine {totals[1] / totals[0]:5.2f}")


if __name__ == "__main__":
    main()
