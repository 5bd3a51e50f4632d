"""Tests on a loaded machine: the ``busy_cores`` fixture, and subprocesses bounded by CPU time, not the clock.

A budget that counts the clock gives a different verdict on a loaded machine;
one that counts CPU time does not.  Tests that take the ``busy_cores`` fixture
run their work beside one busy-loop process per usable core.  Each loop ends
itself after :data:`LIFETIME_S` seconds, or at once when the test process is
gone, so none can outlive the test run even if the run is killed before
teardown; teardown kills them at once.  Import the fixture into a test module
with ``from busy import busy_cores  # noqa: F401``.

``tests/conftest.py`` imports ``busy_machine`` too: with ``SYMVEH_BUSY_CORES=1``
in the environment, the whole run (any selection of tests) runs beside the
busy loops.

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

#: Seconds a busy loop of the whole run (``SYMVEH_BUSY_CORES=1``) lasts at most.
SUITE_LIFETIME_S = 4 * 3600


def _loop(lifetime: float) -> list[str]:
    """The command of one busy loop: it ends after ``lifetime`` seconds, or as soon as its parent has gone."""
    code = ("import os, time\n"
            f"end = time.monotonic() + {lifetime}\n"
            f"while time.monotonic() < end and os.getppid() == {os.getpid()}:\n"
            "    pass\n")
    return [sys.executable, "-c", code]


def _start(lifetime: float) -> list[subprocess.Popen]:
    return [subprocess.Popen(_loop(lifetime), stdin=subprocess.DEVNULL) for _ in range(usable_cores())]


def _stop(loops: list[subprocess.Popen]) -> None:
    for proc in loops:
        proc.kill()
    for proc in loops:
        proc.wait()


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
    loops = _start(LIFETIME_S)
    try:
        yield loops
    finally:
        _stop(loops)


@pytest.fixture(scope="session", autouse=True)
def busy_machine() -> Iterator[None]:
    """With ``SYMVEH_BUSY_CORES=1``: the whole run beside a busy loop per usable core (once, not per xdist worker).

    ``SYMVEH_BUSY_CORES=1 python -m pytest tests/test_verify_teaching.py ...`` shows that those tests give the
    same results on a saturated machine.  Without the variable this does nothing.
    """
    first = os.environ.get("PYTEST_XDIST_WORKER", "gw0") == "gw0"
    loops = _start(SUITE_LIFETIME_S) if os.environ.get("SYMVEH_BUSY_CORES") == "1" and first else []
    try:
        yield
    finally:
        _stop(loops)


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
