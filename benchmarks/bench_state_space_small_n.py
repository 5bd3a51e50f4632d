"""A and B of full_car at N = 1e2, 1e3, 1e4 parameter sets: the generated module against symengine's LLVM Lambdify.

Measured, in one run, best of ``--repeat`` (more repeats at small N):

1. **generated** -- ``state_matrix(**p)`` then ``state_input_matrix(**p)`` of the
   generated full_car module, every parameter a float array of length N.
2. **anchor: symengine LLVM** -- ``symengine.Lambdify(params, list(A) + list(B),
   backend="llvm", cse=True)`` on the matrices the module was generated from
   (``derive(model).state_space``), called on the (N, n_params) array of the
   same values (stacked beforehand, not timed); its (N, n*n + n*m) result is
   split and reshaped into A (N, n, n) and B (N, n, m) inside the timed call.
   Building the function (LLVM compilation) is not timed.

Parameters as in ``bench_pipeline.py`` (``default * uniform(0.5, 2)``, fixed
seed).  Both results are checked equal (``numpy.allclose``, ``rtol=1e-12``)
before timing.  Without symengine's LLVM backend the script says so and stops.

Usage
-----
::

    python benchmarks/bench_state_space_small_n.py [--repeat 200] [--model full_car]

``ratio = LLVM / generated``: above 1, the generated module is faster; the
target is at least 1/1.2 = 0.83 for N <= 1e4.  No test asserts on it.
"""

from __future__ import annotations

import argparse

import numpy as np
import symengine as se
from bench_pipeline import best_of, sample_params
from symengine.lib.symengine_wrapper import have_llvm

from symveh import load_model
from symveh.derivation import derive
from symveh.numeric.loader import load_generated


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=200, help="runs at N = 100 (fewer at larger N)")
    parser.add_argument("--model", default="full_car")
    args = parser.parse_args()
    if not have_llvm:
        print("symengine was built without LLVM: no anchor to measure against.")
        return

    model = load_model(args.model)
    ss = derive(model).state_space
    mod = load_generated(model)
    symbols = [p.symbol for p in model.params]
    llvm = se.Lambdify(symbols, [*ss.A, *ss.B], backend="llvm", cse=True)
    n, m = ss.B.shape

    def anchor(X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        out = llvm(X)
        return out[:, : n * n].reshape(-1, n, n), out[:, n * n:].reshape(-1, n, m)

    def generated(p: dict) -> tuple[np.ndarray, np.ndarray]:
        return mod.state_matrix(**p), mod.state_input_matrix(**p)

    print(f"{args.model}: A ({n}x{n}) and B ({n}x{m}), best of runs; ratio = LLVM / generated")
    for N in (100, 1_000, 10_000):
        p = sample_params(model, N)
        X = np.column_stack([p[q.name] for q in model.params])
        (A1, B1), (A2, B2) = generated(p), anchor(X)
        assert np.allclose(A1, A2, rtol=1e-12) and np.allclose(B1, B2, rtol=1e-12), "generated and LLVM differ"
        repeat = max(5, args.repeat * 100 // N)
        gen_s = best_of(lambda p=p: generated(p), repeat)
        llvm_s = best_of(lambda X=X: anchor(X), repeat)
        print(f"  N = {N:6d}   generated {gen_s * 1e3:8.3f} ms   LLVM {llvm_s * 1e3:8.3f} ms   "
              f"ratio {llvm_s / gen_s:5.2f}")


if __name__ == "__main__":
    main()
