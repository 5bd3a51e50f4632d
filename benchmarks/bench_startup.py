"""Start-up of the command line: the read-only commands' CPU against ``python -c "import sympy"``.

Run from the repository root::

    python benchmarks/bench_startup.py              # best of 5 runs of each
    python benchmarks/bench_startup.py --repeat 3

Each case runs ``--repeat`` times in a fresh interpreter (``subprocess.Popen``
reaped with ``os.wait4``).  Two figures are kept, each the best of the runs:
the wall time (``time.perf_counter``) and the CPU time of the child, user plus
system (the ``os.wait4`` resource usage).  Every figure is measured in the
same run as its anchors: ``python -c pass`` (the interpreter alone),
``python -c "import numpy"`` (what the parser needs: command modules use
numpy) and ``python -c "import sympy"`` (what deriving a model needs).  The
last column is the CPU over that of ``import sympy``; the read-only commands
(``--version``, ``list``, ``show`` and ``modes`` of a shipped model) are to
stay within 3 of it.

``show`` and ``modes`` run twice: with the output cache off
(``SYMVEH_CACHE_DIR=``, so they derive the model and load its generated
module) and "stored", from a private cache folder filled by an
untimed run just before each timed one (:mod:`symveh.derivation_cache`; the
key covers every file of the package, so in a checkout being edited an entry
lasts only until the next edit).  Every other case runs with the cache off.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

#: Case name -> (python arguments, whether it reads the output cache).
CASES = {
    "python -c pass": (["-c", "pass"], False),
    "import numpy": (["-c", "import numpy"], False),
    "import sympy": (["-c", "import sympy"], False),
    "symveh --version": (["-m", "symveh", "--version"], False),
    "symveh --help": (["-m", "symveh", "--help"], False),
    "symveh list": (["-m", "symveh", "list"], False),
    "show quarter_car": (["-m", "symveh", "show", "quarter_car"], False),
    "show quarter_car, stored": (["-m", "symveh", "show", "quarter_car"], True),
    "modes quarter_car": (["-m", "symveh", "modes", "quarter_car"], False),
    "modes quarter_car, stored": (["-m", "symveh", "modes", "quarter_car"], True),
    "show full_car": (["-m", "symveh", "show", "full_car"], False),
    "show full_car, stored": (["-m", "symveh", "show", "full_car"], True),
}


def run_once(args: list[str], env: dict[str, str]) -> tuple[float, float]:
    """Wall and CPU (user + system) seconds of one fresh ``python ARGS``."""
    with tempfile.TemporaryFile() as errors:  # a file, not a pipe: a child writing much never blocks
        start = time.perf_counter()
        proc = subprocess.Popen([sys.executable, *args], cwd=ROOT, env=env, stdout=subprocess.DEVNULL, stderr=errors)
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.perf_counter() - start
        proc.returncode = os.waitstatus_to_exitcode(status)  # reaped here: Popen must not wait for it again
        errors.seek(0)
        error = errors.read().decode(errors="replace")
    if proc.returncode != 0:
        raise RuntimeError(f"python {' '.join(args)} exited {proc.returncode}: {error.strip()[-500:]}")
    return wall, usage.ru_utime + usage.ru_stime


def best(args: list[str], repeat: int, env: dict[str, str], fill: bool = False) -> tuple[float, float]:
    """Best wall and best CPU seconds of ``repeat`` fresh runs (each after an untimed one when ``fill``)."""
    runs = []
    for _ in range(repeat):
        if fill:  # the entry is written just before: an edit of the package meanwhile would be a new key
            run_once(args, env)
        runs.append(run_once(args, env))
    return min(w for w, _ in runs), min(c for _, c in runs)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    base = {**os.environ, "PYTHONPATH": str(ROOT)}
    with tempfile.TemporaryDirectory(prefix="symveh-bench-cache-") as cache:
        figures = {}
        for name, (case, stored) in CASES.items():
            env = {**base, "SYMVEH_CACHE_DIR": cache if stored else ""}
            figures[name] = best(case, args.repeat, env, fill=stored)
    numpy_wall, sympy_cpu = figures["import numpy"][0], figures["import sympy"][1]
    print(f"{'case':<26} {'wall s':>8} {'/ import numpy':>15} {'CPU s':>8} {'CPU / import sympy':>19}")
    for name, (wall, cpu) in figures.items():
        print(f"{name:<26} {wall:8.3f} {wall / numpy_wall:15.2f} {cpu:8.3f} {cpu / sympy_cpu:19.2f}")


if __name__ == "__main__":
    main()
