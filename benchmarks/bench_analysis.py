"""Benchmark symveh.analysis: linear time responses and Bode evaluation against the libraries.

Measured (all in one run, best of ``--repeat`` wall times with ``time.perf_counter``)
-------------------------------------------------------------------------------------
For quarter_car, half_car_4dof and full_car:

1. **sim 1** -- one design, 10 s at 1 kHz (10,001 samples) of a 50 ms half-sine
   bump (front road input; the half car gets the rear one 0.25 s later):
   ``symveh.analysis.simulate.simulate_linear`` (evaluates A..D from the
   generated code, ZOH discretization with ``scipy.linalg.expm``, blocked
   recurrence; ``hold="zoh"``, the default being the first-order hold) against
   ``control.forced_response(sys, T, U)`` and
   ``scipy.signal.lsim(StateSpace(A, B, C, D), U, T)`` on the very same matrices
   and input samples (the baselines get A..D precomputed; their time excludes
   building the system objects).  The baselines interpolate the input linearly
   (first-order hold), symveh holds it (ZOH); before timing, symveh's result is
   checked against python-control's own ZOH (``sample_system(..., "zoh")`` then
   ``forced_response``) to 1e-9 of the peak.
2. **sim batch** -- ``--batch`` designs (default 1,000; the suspension stiffness
   spread 0.5x to 2x) in one ``simulate_linear`` call against looping each
   baseline over the designs (one system per design, all outputs kept).
3. **bode** -- one input/output pair at 10,000 log-spaced frequencies:
   ``symveh.analysis.frequency.frequency_response`` (the automatic route: the exact
   transfer-function coefficients of a small model, the state space of the full
   car, either evaluated from the generated code in the timed call) against ``control.frequency_response`` of the single-input
   single-output ``StateSpace`` (the system built beforehand).

Usage
-----
::

    python benchmarks/bench_analysis.py [--batch 1000] [--repeat 3] [--json out.json]

A ratio is baseline time / symveh time: above 1 symveh is faster.  No test
asserts on these figures.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import control
import numpy as np
import scipy.signal

from symveh import load_model, numeric
from symveh.analysis.frequency import frequency_response
from symveh.analysis.roads import Bump, apply_excitation
from symveh.analysis.simulate import simulate_linear
from symveh.numeric.loader import load_generated

ROOT = Path(__file__).resolve().parent.parent
CASES = {
    "quarter_car": {"stiffness": "k_s", "bode": ("z_r", "body_acceleration")},
    "half_car_4dof": {"stiffness": "k_f", "bode": ("y_f", "body_acceleration")},
    "full_car": {"stiffness": "k_sf", "bode": ("r_fl", "seat_acceleration")},
}


def best(fn, repeat: int) -> float:
    """Best wall time of ``repeat`` calls."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def run_case(name: str, batch: int, repeat: int) -> dict:
    """All figures for one model."""
    model = load_model(name, ROOT)
    case = CASES[name]
    bump = Bump(height=0.05, length=0.5, speed=10.0, start=1.0)
    dt, t_end = 1e-3, 10.0
    signals = apply_excitation(model, bump, model.defaults)
    t = np.arange(int(round(t_end / dt)) + 1) * dt
    U = signals.value(t)
    A, B, C, D = numeric.state_space_matrices(model)
    sys = control.ss(A, B, C, D)
    lti = scipy.signal.StateSpace(A, B, C, D)

    ours = simulate_linear(model, signals, t_end, dt, hold="zoh")
    zoh = control.forced_response(control.sample_system(sys, dt, "zoh"), T=t, U=U.T).outputs.T
    assert np.max(np.abs(ours.outputs - zoh)) <= 1e-9 * np.max(np.abs(zoh)), "ZOH check failed"

    out = {"model": name}
    out["sim1_symveh_s"] = best(lambda: simulate_linear(model, signals, t_end, dt, hold="zoh"), repeat)
    out["sim1_forced_response_s"] = best(lambda: control.forced_response(sys, T=t, U=U.T), repeat)
    out["sim1_lsim_s"] = best(lambda: scipy.signal.lsim(lti, U, t), repeat)

    k0 = model.defaults[case["stiffness"]]
    ks = k0 * np.linspace(0.5, 2.0, batch)
    params = {case["stiffness"]: ks}
    mats = load_generated(model).state_space(**{**model.defaults, **params})
    out["batch"] = batch
    out["simB_symveh_s"] = best(lambda: simulate_linear(model, signals, t_end, dt, params=params, hold="zoh"), repeat)

    def loop_forced():
        for i in range(batch):
            control.forced_response(control.ss(*(m[i] for m in mats)), T=t, U=U.T)

    def loop_lsim():
        for i in range(batch):
            scipy.signal.lsim(scipy.signal.StateSpace(*(m[i] for m in mats)), U, t)

    out["simB_forced_response_s"] = best(loop_forced, 1)
    out["simB_lsim_s"] = best(loop_lsim, 1)

    inp, outp = case["bode"]
    w = np.logspace(-1, 3, 10_000)
    siso = sys[model.output_index(outp), model.input_index(inp)]
    ref = np.squeeze(control.frequency_response(siso, w).complex)
    assert np.allclose(frequency_response(model, inp, outp, w).H, ref, rtol=1e-8), "Bode check failed"
    out["bode_symveh_s"] = best(lambda: frequency_response(model, inp, outp, w), repeat)
    out["bode_control_s"] = best(lambda: control.frequency_response(siso, w), repeat)

    out["ratio_sim1_forced"] = out["sim1_forced_response_s"] / out["sim1_symveh_s"]
    out["ratio_sim1_lsim"] = out["sim1_lsim_s"] / out["sim1_symveh_s"]
    out["ratio_simB_forced"] = out["simB_forced_response_s"] / out["simB_symveh_s"]
    out["ratio_simB_lsim"] = out["simB_lsim_s"] / out["simB_symveh_s"]
    out["ratio_bode"] = out["bode_control_s"] / out["bode_symveh_s"]
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--batch", type=int, default=1000)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--json", metavar="FILE")
    args = parser.parse_args()
    rows = [run_case(name, args.batch, args.repeat) for name in CASES]
    print(f"| model | sim 1 symveh s | forced_response s | lsim s | ratio fr | ratio lsim | "
          f"sim {args.batch} symveh s | loop fr s | loop lsim s | ratio fr | ratio lsim | "
          f"bode symveh s | bode control s | ratio bode |")
    print("| --- |" + " ---: |" * 14)
    for r in rows:
        print(f"| {r['model']} | {r['sim1_symveh_s']:.4f} | {r['sim1_forced_response_s']:.4f} | {r['sim1_lsim_s']:.4f} | "
              f"{r['ratio_sim1_forced']:.1f} | {r['ratio_sim1_lsim']:.1f} | {r['simB_symveh_s']:.3f} | "
              f"{r['simB_forced_response_s']:.2f} | {r['simB_lsim_s']:.2f} | {r['ratio_simB_forced']:.1f} | "
              f"{r['ratio_simB_lsim']:.1f} | {r['bode_symveh_s']:.5f} | {r['bode_control_s']:.4f} | "
              f"{r['ratio_bode']:.0f} |")
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
