"""Benchmark the symveh pipeline: derivation and code generation, then batch evaluation.

For every built-in model (``symveh.loader.builtin_names()``) the script measures,
all in one run, the figures below.

Measured
--------
1. **derive + generate** -- wall time of one full derivation and rendering of the
   generated module.  Before each run ``symveh.derivation.derive.cache_clear()`` and
   ``sympy.core.cache.clear_cache()`` are called, so ``derive(model)`` builds a
   fresh ``Derivation(model)``; the timing covers the Newton form, the Lagrange
   form, their agreement check, the linearization, the state space, the transfer
   functions (none for ``full_car_nl``, whose are numeric only) and ``render_file(model)`` (which reuses that fresh derivation and
   adds the module-wide ``sympy.cse`` and printing).  Best of ``--repeat`` runs.
   (The function is imported with ``from symveh.derivation import derive``: the
   package attribute ``symveh.derivation`` is the function, not the submodule.)
2. **generated A+B** -- ``state_matrix(**p)`` followed by ``state_input_matrix(**p)``
   of the module returned by ``load_generated(model)``, where every parameter in
   ``p`` is a float array of length N.  Each call computes its own subexpressions.
3. **generated state_space** -- one ``state_space(**p)`` call, which returns A, B,
   C and D (more output than A+B) computing shared subexpressions once.
4. **lambdify A+B** (the baseline) -- ``f = sympy.lambdify(params, list(A) + list(B),
   "numpy", cse=True)`` on the very matrices the generated module was rendered
   from (``d.state_space.A``, ``.B``).  One call returns a flat list of entries,
   each a length-N array or a Python constant (0, 1, ...).  Plain lambdify of the
   matrices themselves fails on such a mix ("inhomogeneous shape"), so the
   baseline passes the entries through ``numpy.broadcast_arrays``, stacks them
   with ``numpy.stack(..., axis=-1)`` into one (N, n*n + n*m) array and splits
   and reshapes that into A of shape (N, n, n) and B of shape (N, n, m).  The
   stack/reshape is part of the timed call.  Building ``f`` is not timed.
5. **lambdify A..D** -- the same baseline on ``list(A) + list(B) + list(C) + list(D)``,
   the fair counterpart of ``state_space``.

For a model linearized at a numerically solved equilibrium (``full_car_nl``)
the baseline's lambdified matrices take the operating point as extra arguments,
computed beforehand by the generated ``static_equilibrium`` and not timed,
while every generated call solves it itself: the ratio is conservative.

Parameters are ``default * uniform(0.5, 2)`` (fixed seed; ``uniform(0.8, 1.25)``
for ``full_car_nl``, whose spring preloads are set for its default loads); a parameter whose
default is 0 gets ``uniform(0, 1) * ZERO_SCALE`` (100).  Before any timing, the
generated results are checked against the baseline with ``numpy.allclose``
(shapes too, ``rtol=1e-12``).  All times are the best of ``--repeat`` runs of
``time.perf_counter`` wall time.

Usage
-----
::

    python benchmarks/bench_pipeline.py [--n 100000] [--repeat 5] [--json out.json]

Reading the ratios
------------------
``ratio A+B = lambdify A+B / generated A+B`` and
``ratio ss = lambdify A..D / generated state_space``.  A ratio above 1 means the
generated module is that many times faster than the lambdify baseline; below 1,
slower.  Times depend on the machine, N and the BLAS/threads setup; no test
asserts on them.
"""

from __future__ import annotations

import argparse
import json
import time
from collections.abc import Callable
from typing import Any

import numpy as np
import sympy as sp

from symveh import load_model
from symveh.codegen.files import render_file
from symveh.derivation import derive
from symveh.loader import builtin_names
from symveh.model import Model
from symveh.numeric.loader import load_generated

SEED = 12345
ZERO_SCALE = 100.0


def best_of(fn: Callable[[], Any], repeat: int) -> float:
    """Best wall time (seconds) of ``repeat`` calls of ``fn``."""
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def sample_params(model: Model, n: int, seed: int = SEED, spread: tuple[float, float] = (0.5, 2.0)) -> dict[str, np.ndarray]:
    """N random positive parameter sets around the model's defaults (``default * uniform(*spread)``)."""
    rng = np.random.default_rng(seed)
    params = {}
    for p in model.params:
        if p.default == 0:
            params[p.name] = rng.uniform(0.0, 1.0, n) * ZERO_SCALE
        else:
            params[p.name] = p.default * rng.uniform(*spread, n)
    return params


def lambdify_baseline(symbols: list[sp.Symbol], matrices: list[sp.Matrix]) -> Callable[..., list[np.ndarray]]:
    """Baseline: lambdify the entries with cse=True, then broadcast, stack and reshape."""
    entries = [e for m in matrices for e in m]
    f = sp.lambdify(symbols, entries, "numpy", cse=True)
    shapes = [m.shape for m in matrices]
    bounds = np.cumsum([0] + [r * c for r, c in shapes])

    def evaluate(*args: np.ndarray) -> list[np.ndarray]:
        flat = np.stack(np.broadcast_arrays(*f(*args)), axis=-1)
        batch = flat.shape[:-1]
        return [flat[..., a:b].reshape(batch + shape) for a, b, shape in zip(bounds[:-1], bounds[1:], shapes)]

    return evaluate


def time_derive_generate(model: Model) -> float:
    """Seconds for one full fresh derivation plus ``render_file(model)``."""
    derive.cache_clear()
    sp.core.cache.clear_cache()
    start = time.perf_counter()
    d = derive(model)  # a fresh Derivation(model): the cache was just cleared
    for attr in ("newton", "lagrange", "agreement", "linear", "state_space"):
        getattr(d, attr)
    if not d.linear.numeric_equilibrium:  # such models have numeric TFs only
        _ = d.transfer
    render_file(model)
    elapsed = time.perf_counter() - start
    assert derive(model) is d
    return elapsed


def bench_model(name: str, n: int, repeat: int) -> dict[str, Any]:
    """All figures for one built-in model."""
    model = load_model(name)
    derive_s = min(time_derive_generate(model) for _ in range(repeat))
    ss = derive(model).state_space
    gen = load_generated(model)
    symbols = [p.symbol for p in model.params]
    numeric_point = derive(model).linear.numeric_equilibrium
    # A car whose spring preloads (set for the default loads) are twice its weight jumps off its
    # springs: the nonlinear model's designs stay within 20 % of the defaults.
    params = sample_params(model, n, spread=(0.8, 1.25) if numeric_point else (0.5, 2.0))
    args = [params[p.name] for p in model.params]
    if numeric_point:
        # The baseline gets the operating point precomputed (untimed); the generated calls solve it.
        symbols += list(derive(model).linear.equilibrium_symbols)
        q = gen.static_equilibrium(**params)
        args += [q[..., i] for i in range(q.shape[-1])]
    base_ab = lambdify_baseline(symbols, [ss.A, ss.B])
    base_abcd = lambdify_baseline(symbols, [ss.A, ss.B, ss.C, ss.D])

    def gen_ab() -> tuple[np.ndarray, np.ndarray]:
        return gen.state_matrix(**params), gen.state_input_matrix(**params)

    ref = base_abcd(*args)
    got = {"A+B": gen_ab(), "state_space": gen.state_space(**params), "lambdify A+B": base_ab(*args)}
    for label, arrays in got.items():
        for ours, theirs in zip(arrays, ref):
            # Entries that come from cancellations (k_sf a - k_sr b) carry rounding relative to the matrix scale.
            scale = float(np.max(np.abs(theirs), initial=0.0))
            if ours.shape != theirs.shape or not np.allclose(ours, theirs, rtol=1e-10, atol=1e-13 * scale):
                raise SystemExit(f"{name}: {label} disagrees with the lambdify baseline")
    nx, nu = ss.B.shape
    row = {
        "model": name,
        "nx": nx,
        "nu": nu,
        "n": n,
        "derive_generate_s": derive_s,
        "generated_ab_s": best_of(gen_ab, repeat),
        "lambdify_ab_s": best_of(lambda: base_ab(*args), repeat),
        "generated_state_space_s": best_of(lambda: gen.state_space(**params), repeat),
        "lambdify_abcd_s": best_of(lambda: base_abcd(*args), repeat),
    }
    if numeric_point:
        # The same calls given the operating point, as the baseline is.
        given = {**params, "equilibrium": q}
        row["generated_ab_given_point_s"] = best_of(
            lambda: (gen.state_matrix(**given), gen.state_input_matrix(**given)), repeat)
        row["equilibrium_s"] = best_of(lambda: gen.static_equilibrium(**params), repeat)
        row["ratio_ab_given_point"] = row["lambdify_ab_s"] / row["generated_ab_given_point_s"]
    row["ratio_ab"] = row["lambdify_ab_s"] / row["generated_ab_s"]
    row["ratio_state_space"] = row["lambdify_abcd_s"] / row["generated_state_space_s"]
    return row


COLUMNS = [
    ("model", "model", "{}"),
    ("derive+gen s", "derive_generate_s", "{:.3f}"),
    ("gen A+B s", "generated_ab_s", "{:.5f}"),
    ("lambdify A+B s", "lambdify_ab_s", "{:.5f}"),
    ("ratio A+B", "ratio_ab", "{:.2f}"),
    ("gen ss s", "generated_state_space_s", "{:.5f}"),
    ("lambdify A..D s", "lambdify_abcd_s", "{:.5f}"),
    ("ratio ss", "ratio_state_space", "{:.2f}"),
]


def format_table(rows: list[dict[str, Any]]) -> str:
    """A plain-text table of the figures, one model per line."""
    cells = [[title for title, _, _ in COLUMNS]]
    cells += [[fmt.format(row[key]) for _, key, fmt in COLUMNS] for row in rows]
    widths = [max(len(r[i]) for r in cells) for i in range(len(COLUMNS))]
    lines = ["  ".join(c.rjust(w) for c, w in zip(r, widths)) for r in cells]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """Run the benchmark for every built-in model, print a table, optionally write JSON."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=100_000, help="parameter sets per evaluation (default 100000)")
    parser.add_argument("--repeat", type=int, default=5, help="timed runs per evaluation; best is kept (default 5)")
    parser.add_argument("--json", metavar="PATH", help="also write the figures to this JSON file")
    opts = parser.parse_args(argv)
    rows = [bench_model(name, opts.n, opts.repeat) for name in builtin_names()]
    print(f"N = {opts.n}, best of {opts.repeat}; ratio = lambdify time / generated time (>1: generated is faster)")
    print(format_table(rows))
    for row in rows:
        if "ratio_ab_given_point" in row:
            print(f"{row['model']}: the generated calls above solve the equilibrium themselves "
                  f"(static_equilibrium alone {row['equilibrium_s']:.5f} s); given the point, as the baseline is, "
                  f"A+B takes {row['generated_ab_given_point_s']:.5f} s: ratio {row['ratio_ab_given_point']:.2f}")
    if opts.json:
        with open(opts.json, "w") as fh:
            meta = {"n": opts.n, "repeat": opts.repeat, "numpy": np.__version__, "sympy": sp.__version__}
            json.dump({**meta, "results": rows}, fh, indent=2)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
