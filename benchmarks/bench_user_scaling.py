"""Benchmark: a user's n-mass chain (``examples/chain.py``) through every command, CPU seconds and peak RSS.

Run from the repository root::

    python benchmarks/bench_user_scaling.py                     # n = 4, 8, 12, 20, 40
    python benchmarks/bench_user_scaling.py --sizes 12 20 --commands tf report

Each command is a fresh ``python -m symveh ...`` subprocess on the model file
``examples/chain.py`` with ``SYMVEH_CHAIN_N=n`` (``generate`` on a copy in a
scratch project's ``models/``, with ``--root``).  Its cost is read from the
kernel's accounting of that one child (``os.wait4``): CPU = user + system
seconds, peak RSS = ``ru_maxrss``.  A child is stopped beyond ``--cpu`` seconds of
CPU (``RLIMIT_CPU``: the same on a busy machine as on an idle one; exit
``cpu-limit``), ``--memory`` GB of address space (``RLIMIT_AS``: exit
``memory``, its MemoryError) or, as a backstop, ``--timeout`` seconds of wall
clock, so a run that would not fit stays bounded; the table says so.
The goal of issue 23: n = 20 through every command in under 30 s of CPU and
under 1 GB each.  The exit column is the command's status (0 done, 2 refused by
an estimate, with its one sentence shown under the table).
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CHAIN = ROOT / "examples" / "chain.py"


def commands(n: int, scratch: Path) -> dict[str, list[str]]:
    """The ``symveh`` argument lists of every command, for the chain of ``n`` masses."""
    model = str(CHAIN)
    last = f"x{n}"
    eom = f"m{n} {last}'' = k{n} (x{n - 1} - {last}) + c{n} (x{n - 1}' - {last}') + F"
    return {
        "show": ["show", model],
        "modes": ["modes", model, "--json"],
        "tf": ["tf", model, "--input", "y", "--output", "x_last"],
        "bode": ["bode", model, "--input", "y", "--output", "x_last", "--points", "400"],
        "simulate": ["simulate", model, "--road", "step:0.01", "--t-end", "2", "--output", "x_last"],
        "check": ["check", model],
        "generate": ["generate", f"chain_{n}", "--root", str(scratch)],
        "report": ["report", model, "--format", "markdown", "--output", str(scratch / "report.md")],
        "verify": ["verify", model, f"eom:{last}", eom],
        "export": ["export", model, "--lang", "octave", "--output", str(scratch / "octave")],
    }


def run(args: list[str], n: int, timeout: float, memory_gb: float, cpu_s: float) -> dict:
    """Run ``python -m symveh ARGS`` once; its exit status, CPU s, peak RSS (MB), wall s and last stderr line."""
    # No stored output (SYMVEH_CACHE_DIR empty): each figure is the work itself, not a cache hit.
    env = {**os.environ, "SYMVEH_CHAIN_N": str(n), "PYTHONHASHSEED": "0", "SYMVEH_CACHE_DIR": ""}
    limit = int(memory_gb * 2**30)

    def cap() -> None:  # in the child: a runaway allocation fails there instead of swapping the machine
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
        resource.setrlimit(resource.RLIMIT_CPU, (int(cpu_s), int(cpu_s) + 5))

    start = time.perf_counter()
    with tempfile.TemporaryFile() as err:
        child = subprocess.Popen([sys.executable, "-m", "symveh", *args], cwd=ROOT, env=env,
                                 stdout=subprocess.DEVNULL, stderr=err, preexec_fn=cap)
        deadline, status, usage = start + timeout, None, None
        while status is None:
            pid, raw, usage = os.wait4(child.pid, os.WNOHANG)
            if pid:
                status = os.waitstatus_to_exitcode(raw)
            elif time.perf_counter() > deadline:
                child.kill()
                _, raw, usage = os.wait4(child.pid, 0)
                status = "timeout"
            else:
                time.sleep(0.05)
        child.returncode = 0  # reaped by wait4 above
        err.seek(0)
        lines = err.read().decode(errors="replace").strip().splitlines()
    if status == 1 and lines and lines[-1].startswith("MemoryError"):
        status = "memory"
    elif status == -signal.SIGXCPU:
        status = "cpu-limit"
    return {
        "exit": status,
        "cpu": usage.ru_utime + usage.ru_stime,
        "rss_mb": usage.ru_maxrss / 1024,  # kilobytes on Linux
        "wall": time.perf_counter() - start,
        "message": lines[-1] if lines else "",
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[4, 8, 12, 20, 40])
    parser.add_argument("--commands", nargs="+", default=None, help="a subset of the commands (default all)")
    parser.add_argument("--cpu", type=float, default=120.0, help="CPU seconds before a child is stopped")
    parser.add_argument("--timeout", type=float, default=3600.0, help="wall seconds before a child is stopped")
    parser.add_argument("--memory", type=float, default=2.0, help="address-space limit of a child, GB")
    args = parser.parse_args()
    rows, notes = [], []
    # The anchor: an interpreter that only imports sympy, the floor of every command that derives.
    child = subprocess.Popen([sys.executable, "-c", "import sympy"])
    _, _, usage = os.wait4(child.pid, 0)
    child.returncode = 0  # reaped by wait4
    anchor = {"cpu": usage.ru_utime + usage.ru_stime, "rss_mb": usage.ru_maxrss / 1024}
    print(f"   - import sympy CPU {anchor['cpu']:8.2f} s  peak RSS {anchor['rss_mb']:7.0f} MB (python -c \"import sympy\")")
    for n in args.sizes:
        scratch = Path(tempfile.mkdtemp(prefix=f"symveh_chain_{n}_"))
        try:
            (scratch / "models").mkdir()
            shutil.copyfile(CHAIN, scratch / "models" / f"chain_{n}.py")
            for name, cmd in commands(n, scratch).items():
                if args.commands and name not in args.commands:
                    continue
                figure = run(cmd, n, args.timeout, args.memory, args.cpu)
                rows.append((n, name, figure))
                if figure["exit"] != 0:
                    notes.append(f"n={n} {name} (exit {figure['exit']}): {figure['message']}")
                print(f"{n:>4} {name:<9} exit {figure['exit']!s:<7} CPU {figure['cpu']:8.2f} s  "
                      f"peak RSS {figure['rss_mb']:7.0f} MB  wall {figure['wall']:7.1f} s", flush=True)
        finally:
            shutil.rmtree(scratch, ignore_errors=True)
    print()
    print("| n | command | exit | CPU s | peak RSS MB |")
    print("| ---: | --- | --- | ---: | ---: |")
    print(f"| - | `python -c \"import sympy\"` | 0 | {anchor['cpu']:.2f} | {anchor['rss_mb']:.0f} |")
    for n, name, f in rows:
        print(f"| {n} | {name} | {f['exit']} | {f['cpu']:.2f} | {f['rss_mb']:.0f} |")
    for note in notes:
        print(note)


if __name__ == "__main__":
    main()
