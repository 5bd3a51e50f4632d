"""Tests on a loaded machine: the ``busy_cores`` fixture, and subprocesses bounded by CPU time, not the clock.

A budget that counts the clock gives a different verdict on a loaded machine;
one that counts CPU time does not.  Tests that take this fixture run their work
beside one busy-loop process per usable core.  Each loop ends itself after
:data:`LIFETIME_S` seconds, so none can outlive the test run even if the run is
killed before teardown; teardown kills them at once.

Import it into a test module with ``from busy import busy_cores  # noqa: F401``.

:func:`run_cpu_bounded` runs a command whose hang guard is CPU seconds
(``RLIMIT_CPU``) with the package's wall-clock backstop, instead of a
``timeout=`` that a loaded machine can run out.
"""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Iterator

import pytest

from symveh.cpu_budget import wall_backstop

#: Seconds after which a busy loop ends by itself.
LIFETIME_S = 120

_LOOP = ("import time\n"
         f"end = time.monotonic() + {LIFETIME_S}\n"
         "while time.monotonic() < end:\n"
         "    pass\n")


def usable_cores() -> int:
    """Cores this process may run on."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


def cpu_seconds_of(pid: int) -> float:
    """CPU seconds (user + system) process ``pid`` has spent (Linux /proc)."""
    with open(f"/proc/{pid}/stat") as fh:
        fields = fh.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


@pytest.fixture
def busy_cores() -> Iterator[list[subprocess.Popen]]:
    """One busy-loop process per usable core for the duration of the test; yields the processes."""
    loops = [subprocess.Popen([sys.executable, "-c", _LOOP], stdin=subprocess.DEVNULL)
             for _ in range(usable_cores())]
    try:
        yield loops
    finally:
        for proc in loops:
            proc.kill()
        for proc in loops:
            proc.wait()


def run_cpu_bounded(command: list[str], cpu_seconds: float, **kwargs) -> subprocess.CompletedProcess:
    """``subprocess.run(command, **kwargs)`` stopped by the kernel after ``cpu_seconds`` of CPU.

    The wall-clock limit is only the backstop of :func:`symveh.cpu_budget.wall_backstop`, for a command
    that waits instead of computing; a command over its CPU seconds dies of ``SIGXCPU`` (a negative
    return code).
    """
    import resource

    limit = int(cpu_seconds) + 1

    def cap() -> None:
        resource.setrlimit(resource.RLIMIT_CPU, (limit, limit + 1))

    return subprocess.run(command, preexec_fn=cap, timeout=wall_backstop(cpu_seconds), **kwargs)
