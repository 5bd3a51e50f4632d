"""Start-up of the command line: ``symveh --version`` and ``--help`` against bare Python and ``import numpy``.

Run from the repository root::

    python benchmarks/bench_startup.py              # best of 7 runs of each
    python benchmarks/bench_startup.py --repeat 3

Each figure is the best wall time of ``--repeat`` fresh interpreters
(``subprocess.run``, ``time.perf_counter``), measured in the same run as its
anchors: ``python -c pass`` (the interpreter alone) and ``python -c "import
numpy"`` (the one heavy import the parser still needs: command modules use
numpy).  ``symveh --help`` builds every subcommand's parser without importing
sympy, scipy, python-control or pint; the ratios say how much it costs on top
of numpy, and ``modes smd`` (which imports all of them) is the scale of what
was saved.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

CASES = {
    "python -c pass": ["-c", "pass"],
    "import numpy": ["-c", "import numpy"],
    "symveh --version": ["-m", "symveh", "--version"],
    "symveh --help": ["-m", "symveh", "--help"],
    "symveh modes smd": ["-m", "symveh", "modes", "smd", "--json"],
}


def best(args: list[str], repeat: int) -> float:
    """Best wall time in seconds of ``repeat`` fresh ``python ARGS`` runs."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        subprocess.run([sys.executable, *args], cwd=ROOT, env=env, capture_output=True, check=True)
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()
    figures = {name: best(case, args.repeat) for name, case in CASES.items()}
    anchor = figures["import numpy"]
    print(f"{'case':<20} {'best s':>8} {'/ import numpy':>15}")
    for name, seconds in figures.items():
        print(f"{name:<20} {seconds:8.3f} {seconds / anchor:15.2f}")


if __name__ == "__main__":
    main()
