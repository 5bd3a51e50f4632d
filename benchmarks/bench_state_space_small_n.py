"""A and B of full_car at N = 1e2, 1e3, 1e4 parameter sets: symveh's kernels against symengine's LLVM Lambdify.

Measured, in one run, best of ``--repeat`` (more repeats at small N), the two
timed calls alternating so that a change in the machine's load hits both:

1. **symveh** -- ``packed_state_space(mod, P, "AB")``
   (:mod:`symveh.numeric.state_space_kernels`) on the parameters packed
   beforehand (``P = pack_parameter_rows(mod, p)``, not timed, as the anchor's
   stacked input is not), on the ``--backend`` it takes (default ``auto``:
   numba where it is installed, for a batch): allocating A (N, n, n) and B
   (N, n, m) and the two compiled kernels are timed.  The call from the dict
   of N-long arrays, ``state_space_arrays(mod, p, "AB")`` (packing included),
   is printed too.
2. **anchor: symengine LLVM** -- ``symengine.Lambdify(params, list(A) + list(B),
   backend="llvm", cse=True)`` on the matrices the module was generated from
   (``derive(model).state_space``), called on the (N, n_params) array of the
   same values (stacked beforehand, not timed); its (N, n*n + n*m) result is
   split and reshaped into A (N, n, n) and B (N, n, m) inside the timed call.
   Building the function (LLVM compilation) is not timed.
3. For orientation, the generated numpy functions ``state_matrix(**p)`` and
   ``state_input_matrix(**p)`` (the reference path).

Before timing, the script reports the one-time costs of the compiled route in
this process: importing numba, and the first call (which loads the kernels from
numba's disk cache, or compiles them on a cold cache: run with
``NUMBA_CACHE_DIR`` set to an empty folder to see the cold figure).

Parameters as in ``bench_pipeline.py`` (``default * uniform(0.5, 2)``, fixed
seed).  All three results are checked equal (``numpy.allclose``,
``rtol=1e-12``) before timing.  Without symengine's LLVM backend the script
says so and stops.

Usage
-----
::

    python benchmarks/bench_state_space_small_n.py [--repeat 200] [--model full_car] [--backend auto]

``ratio = LLVM / symveh``: above 1, symveh is faster; the target is at least
1/1.2 = 0.83 for N <= 1e4.  No test asserts on it.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import symengine as se
from bench_pipeline import sample_params
from symengine.lib.symengine_wrapper import have_llvm

from symveh import load_model
from symveh.derivation import derive
from symveh.numeric.loader import load_generated
from symveh.numeric.state_space_kernels import (
    choose_state_space_backend,
    pack_parameter_rows,
    packed_state_space,
    state_space_arrays,
)


def best_pair(f, g, repeat: int) -> tuple[float, float]:
    """Best wall times [s] of ``f`` and of ``g`` over ``repeat`` alternating calls."""
    tf = tg = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        t1 = time.perf_counter()
        g()
        t2 = time.perf_counter()
        tf, tg = min(tf, t1 - t0), min(tg, t2 - t1)
    return tf, tg


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=200, help="runs at N = 100 (fewer at larger N)")
    parser.add_argument("--model", default="full_car")
    parser.add_argument("--backend", default="auto", choices=("auto", "numba", "python", "numpy"))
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
    route = choose_state_space_backend(mod, 100, args.backend)

    def anchor(X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        out = llvm(X)
        return out[:, : n * n].reshape(-1, n, n), out[:, n * n:].reshape(-1, n, m)

    def symveh(p: dict) -> tuple[np.ndarray, np.ndarray]:
        return state_space_arrays(mod, p, "AB", backend=route)

    def packed(P: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return packed_state_space(mod, P, "AB", backend=route)

    def numpy_path(p: dict) -> tuple[np.ndarray, np.ndarray]:
        return mod.state_matrix(**p), mod.state_input_matrix(**p)

    first = sample_params(model, 2)
    t0 = time.perf_counter()
    if route == "numba":
        import numba  # noqa: F401  (timed: the one-time import the compiled route costs)
    t1 = time.perf_counter()
    symveh(first)
    t2 = time.perf_counter()
    print(f"{args.model}: A ({n}x{n}) and B ({n}x{m}); symveh backend {route!r}; ratio = LLVM / symveh")
    print(f"  one-time: import numba {t1 - t0:.2f} s, first call (kernels loaded or compiled) {t2 - t1:.2f} s")
    print("  | N | symveh, packed ms | LLVM ms | ratio | symveh from the dict ms | ratio | numpy functions ms | ratio |")
    print("  | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for N in (100, 1_000, 10_000):
        p = sample_params(model, N)
        X = np.column_stack([p[q.name] for q in model.params])
        P, _ = pack_parameter_rows(mod, p)
        results = symveh(p), packed(P), numpy_path(p)
        A0, B0 = anchor(X)
        for A1, B1 in results:
            assert np.allclose(A1, A0, rtol=1e-12) and np.allclose(B1, B0, rtol=1e-12), "symveh, numpy and LLVM differ"
        repeat = max(5, args.repeat * 100 // N)
        ours, llvm_s = best_pair(lambda P=P: packed(P), lambda X=X: anchor(X), repeat)
        from_dict, llvm2 = best_pair(lambda p=p: symveh(p), lambda X=X: anchor(X), repeat)
        numpy_s, llvm3 = best_pair(lambda p=p: numpy_path(p), lambda X=X: anchor(X), max(3, repeat // 4))
        print(f"  | {N} | {ours * 1e3:.3f} | {llvm_s * 1e3:.3f} | {llvm_s / ours:.2f} | {from_dict * 1e3:.3f} | "
              f"{llvm2 / from_dict:.2f} | {numpy_s * 1e3:.3f} | {llvm3 / numpy_s:.2f} |")


if __name__ == "__main__":
    main()
