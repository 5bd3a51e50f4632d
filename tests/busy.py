"""The ``busy_cores`` fixture: every core this process may use kept busy by another process.

A budget that counts the clock gives a different verdict on a loaded machine;
one that counts CPU time does not.  Tests that take this fixture run their work
beside one busy-loop process per usable core.  Each loop ends itself after
:data:`LIFETIME_S` seconds, so none can outlive the test run even if the run is
killed before teardown; teardown kills them at once.

Import it into a test module with ``from busy import busy_cores  # noqa: F401``.
"""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Iterator

import pytest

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
