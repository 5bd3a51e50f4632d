"""Benchmark the frequency-response routes of symveh.analysis.frequency on the full car.

Measured (all in one run, best of ``--repeat`` wall times with ``time.perf_counter``; symveh and
its anchor called alternately, so that a change in the machine's load hits both; the one pair
four times as often, being short)
----------------------------------------------------------------------------------------------
1. **all pairs** -- every one of full_car's 13 x 8 = 104 output/input pairs at
   ``--points`` (default 10,000) log-spaced frequencies from 0.1 to 1000 rad/s:
   ``frequency_response_data(model, w=w)`` (the automatic route: the state
   space, A..D evaluated from the generated code, one eigendecomposition, the
   result wrapped as a ``control.FrequencyResponseData``) against the anchor
   *one numpy eig of A + einsum*: ``numpy.linalg.eig(A)``, ``inv(V)`` and
   ``numpy.einsum("oi,if,ij->ojf", C V, 1/(jw - lam), V^-1 B, optimize=True) + D``
   on A..D given beforehand.
2. **one pair** -- ``seat_acceleration / r_fl`` at the same frequencies:
   ``frequency_response(model, "r_fl", "seat_acceleration", w)`` (automatic
   route: the state space, A..D by the generated kernels run by the
   interpreter for one design, one eigendecomposition, the pair's residues
   recombined into its rational function, evaluated in ``w^2``) against
   ``control.frequency_response`` of ``control.tf(num, den)`` built beforehand
   from the coefficients (so the anchor is given them).

For orientation the script also times the coefficient route (``method="coefficients"``)
of both and the generated coefficients alone (``tf_pair``): that is where the
coefficient route loses, the 7-DOF car's coefficients being minor expansions
of the impedance matrix evaluated on every call.  Every route's result is checked
against the anchor (``rtol=1e-8`` of each pair's peak) before anything is timed.

Usage
-----
::

    python benchmarks/bench_bode.py [--points 10000] [--repeat 5]

A ratio is anchor time / symveh time: at or above 1 symveh is no slower.  No test
asserts on these figures.
"""

from __future__ import annotations

import argparse
import time

import control
import numpy as np

from symveh import load_model
from symveh.analysis.frequency import frequency_response, frequency_response_data
from symveh.numeric.coefficients import coefficients
from symveh.numeric.loader import load_generated

PAIR = ("r_fl", "seat_acceleration")


def best(fn, repeat: int) -> float:
    """Best wall time of ``repeat`` calls [s]."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def best_pair(f, g, repeat: int) -> tuple[float, float]:
    """Best wall times [s] of ``f`` and ``g`` over ``repeat`` alternating calls (a load change hits both)."""
    tf = tg = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        t1 = time.perf_counter()
        g()
        t2 = time.perf_counter()
        tf, tg = min(tf, t1 - t0), min(tg, t2 - t1)
    return tf, tg


def eig_einsum(A, B, C, D, w):
    """The anchor: one eigendecomposition and one einsum, every pair."""
    lam, V = np.linalg.eig(A)
    poles = np.reciprocal(1j * w[None, :] - lam[:, None])  # np.reciprocal: 16x faster than 1.0 / z here
    return np.einsum("oi,if,ij->ojf", C @ V, poles, np.linalg.solve(V, B), optimize=True) + D[..., None]


def close(a, b) -> bool:
    """``a`` equal to ``b`` within 1e-8 of each pair's peak."""
    peak = np.max(np.abs(b), axis=-1, keepdims=True)
    return bool(np.all(np.abs(a - b) <= 1e-8 * peak))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=10_000)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    model = load_model("full_car")
    w = np.geomspace(0.1, 1000.0, args.points)
    A, B, C, D = load_generated(model).state_space()
    anchor = eig_einsum(A, B, C, D, w)
    j, k = model.input_index(PAIR[0]), model.output_index(PAIR[1])
    num, den = coefficients(model, *PAIR)
    tf = control.tf(num, den)

    assert close(frequency_response_data(model, w=w).complex, anchor), "state-space route disagrees"
    assert close(frequency_response_data(model, w=w, method="coefficients").complex, anchor), "coefficients disagree"
    for method in ("auto", "coefficients"):
        assert close(frequency_response(model, *PAIR, w, method=method).H, anchor[k, j]), f"{method} pair disagrees"
    assert close(np.squeeze(control.frequency_response(tf, w).complex), anchor[k, j]), "control disagrees"

    t = {}
    t["all_auto"], t["all_anchor"] = best_pair(lambda: frequency_response_data(model, w=w),
                                               lambda: eig_einsum(A, B, C, D, w), args.repeat)
    t["pair_auto"], t["pair_anchor"] = best_pair(lambda: frequency_response(model, *PAIR, w),
                                                 lambda: control.frequency_response(tf, w), 4 * args.repeat)
    t["all_coefficients"] = best(lambda: frequency_response_data(model, w=w, method="coefficients"), 1)
    t["pair_coefficients"] = best(lambda: frequency_response(model, *PAIR, w, method="coefficients"), args.repeat)
    t["pair_tf_pair"] = best(lambda: coefficients(model, *PAIR), args.repeat)
    print(f"full_car, {args.points} frequencies, best of {args.repeat}")
    print("| case | symveh (auto) ms | anchor ms | ratio | coefficient route ms |")
    print("| --- | ---: | ---: | ---: | ---: |")
    print(f"| all 104 pairs vs one eig + einsum | {1e3 * t['all_auto']:.2f} | {1e3 * t['all_anchor']:.2f} | "
          f"{t['all_anchor'] / t['all_auto']:.2f} | {1e3 * t['all_coefficients']:.1f} |")
    print(f"| one pair vs control on the TF | {1e3 * t['pair_auto']:.2f} | {1e3 * t['pair_anchor']:.2f} | "
          f"{t['pair_anchor'] / t['pair_auto']:.2f} | {1e3 * t['pair_coefficients']:.2f} |")
    print(f"one pair's generated coefficients alone (tf_pair): {1e3 * t['pair_tf_pair']:.2f} ms")


if __name__ == "__main__":
    main()
