"""Benchmark the ISO 8608 random road: its FFT (Bluestein) synthesis against the direct cosine sum.

Measured (in one run, best of ``--repeat`` wall times with ``time.perf_counter``)
----------------------------------------------------------------------------------
A class C road at 20 m/s (seed 1, the default band 0.011 to 2.83 cycles/m over a
1,000 m profile: 2,819 components), sampled like ``symveh simulate`` samples it:
``--t-end`` seconds at ``--dt``, every sample of one wheel.

1. **cosine sum** -- ``RandomRoad._direct``: every component at every sample
   (the anchor: what the profile cost before).
2. **FFT** -- ``RandomRoad._on_grid``: three FFTs of ``N + M`` points.
3. **full car** -- ``simulate_linear`` of ``full_car`` on that road (four
   wheels, the rear pair delayed), with the road as ``value(t)`` now computes it,
   and with ``--full-car-anchor`` once more with the FFT switched off (the
   cosine sum for every wheel, as before; one run, it takes tens of seconds).

Before timing, the FFT profile and rate are checked against the cosine sum
(largest difference printed, in m and m/s).  The ratio is cosine sum / FFT:
above 1 the FFT is faster.  No test asserts on these figures.

Usage
-----
::

    python benchmarks/bench_iso_road.py [--t-end 20] [--dt 1e-3] [--repeat 3] [--full-car-anchor]
"""

from __future__ import annotations

import argparse
import timeit
from pathlib import Path

import numpy as np

from symveh import load_model
from symveh.analysis import roads
from symveh.analysis.roads import RandomRoad
from symveh.analysis.simulate import simulate_linear

ROOT = Path(__file__).resolve().parent.parent


def best(fn, repeat: int) -> float:
    """Best wall time of ``repeat`` calls (``timeit`` with ``time.perf_counter``)."""
    return min(timeit.repeat(fn, number=1, repeat=repeat))


def main() -> None:
    """Check, time and print the figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--t-end", type=float, default=20.0)
    parser.add_argument("--dt", type=float, default=1e-3)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--full-car-anchor", action="store_true", help="also time the full car on the cosine sum")
    args = parser.parse_args()
    road = RandomRoad(road_class="C", speed=20.0, seed=1)
    t = np.arange(int(round(args.t_end / args.dt)) + 1) * args.dt
    x = road.speed * (t - road.start)
    for derivative, unit in ((False, "m"), (True, "m/s")):
        gap = np.max(np.abs(road._on_grid(x, derivative) - road._direct(x, derivative)))
        print(f"largest |FFT - cosine sum| of the {'rate' if derivative else 'profile'}: {gap:.2e} {unit}")
    direct = best(lambda: road._direct(x, False), args.repeat)
    fft = best(lambda: road._on_grid(x, False), args.repeat)
    model = load_model("full_car", ROOT)
    full = best(lambda: simulate_linear(model, road, args.t_end, args.dt), args.repeat)
    print(f"{road.spatial_frequencies.size} components, {t.size} samples")
    print(f"cosine sum (anchor)  {direct:9.4f} s")
    print(f"FFT                  {fft:9.4f} s   ratio {direct / fft:7.1f}")
    print(f"full_car simulate    {full:9.4f} s   ({args.t_end:g} s on the road, all four wheels)")
    if args.full_car_anchor:
        roads._FFT_MIN_SAMPLES = np.inf  # every evaluation takes the cosine sum, as before the FFT
        anchor = best(lambda: simulate_linear(model, road, args.t_end, args.dt), 1)
        print(f"  on the cosine sum  {anchor:9.4f} s   ratio {anchor / full:7.1f}")


if __name__ == "__main__":
    main()
