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
(``RLIMIT_CPU``, :func:`cpu_cap`) with the package's wall-clock backstop less
the time the command and its children waited for a core
(:func:`communicate_bounded`), instead of a ``timeout=`` that a loaded machine
can run out.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path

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


def cpu_cap(cpu_seconds: float, then: Callable[[], None] | None = None) -> Callable[[], None]:
    """A ``preexec_fn`` that caps the child at ``cpu_seconds`` of CPU (``RLIMIT_CPU``), then calls ``then``.

    The soft limit sends ``SIGXCPU`` at the seconds rounded up plus one, the hard limit ``SIGKILL`` a second
    later (should the command catch ``SIGXCPU``).  Every process the command starts inherits the cap.
    """
    limit = int(cpu_seconds) + 1

    def cap() -> None:
        import resource

        hard = resource.getrlimit(resource.RLIMIT_CPU)[1]
        if hard == resource.RLIM_INFINITY:
            resource.setrlimit(resource.RLIMIT_CPU, (limit, limit + 1))
        else:  # an unprivileged process cannot raise its hard limit: stay within it
            resource.setrlimit(resource.RLIMIT_CPU, (min(limit, hard), hard))
        if then is not None:
            then()

    return cap


def _tree(pid: int) -> list[int]:
    """``pid`` and its live descendants (``/proc/<pid>/task/<tid>/children``; ``pid`` alone without it)."""
    found, todo = [], [pid]
    while todo:
        current = todo.pop()
        found.append(current)
        for task in Path(f"/proc/{current}/task").glob("*/children"):
            try:
                todo.extend(int(child) for child in task.read_text().split())
            except (OSError, ValueError):
                continue
    return found


def tree_queue_wait(pid: int, seen: dict[int, float]) -> float:
    """Seconds the threads of ``pid`` and its descendants have waited in the run queue for a core.

    ``seen`` keeps the last reading of every thread (by id) from one call to the next, so a process that
    has ended still counts; threads that waited side by side each count (a wall backstop less this sum
    is lenient on a busy machine, never strict).  0 where ``/proc/<pid>/task/<tid>/schedstat`` is missing.
    """
    for proc in _tree(pid):
        for stat in Path(f"/proc/{proc}/task").glob("*/schedstat"):
            try:
                seen[int(stat.parent.name)] = int(stat.read_text().split()[1]) / 1e9
            except (OSError, ValueError, IndexError):
                continue
    return sum(seen.values())


def communicate_bounded(proc: subprocess.Popen, cpu_seconds: float, input: str | bytes | None = None,
                        wall: float | None = None) -> tuple:
    """``proc.communicate(input)`` with a wall-clock backstop that leaves out the time spent waiting for a core.

    The backstop (default :func:`symveh.cpu_budget.wall_backstop` of ``cpu_seconds``) counts wall-clock
    seconds less :func:`tree_queue_wait` of the process and its children, so a command that is starved of
    the cores on a busy machine is not taken for one that hangs; the command's CPU seconds are the
    kernel's to count (:func:`cpu_cap`).  On the backstop the process is killed and
    :class:`subprocess.TimeoutExpired` raised, as ``subprocess.run(timeout=...)`` does.

    Returns
    -------
    tuple
        ``(stdout, stderr)`` as ``communicate`` gives them.
    """
    wall = wall_backstop(cpu_seconds) if wall is None else wall
    start, seen = time.monotonic(), {}
    while True:
        left = wall - (time.monotonic() - start - tree_queue_wait(proc.pid, seen))
        if left <= 0:
            proc.kill()
            out, err = proc.communicate()
            raise subprocess.TimeoutExpired(proc.args, wall, out, err)
        try:
            # Retrying communicate after TimeoutExpired loses no output (subprocess's documented contract).
            return proc.communicate(input, timeout=min(left, 0.5))
        except subprocess.TimeoutExpired:
            input = None  # being sent already: a retry must not pass it again


def run_cpu_bounded(command: list[str], cpu_seconds: float, *, input: str | bytes | None = None,
                    preexec_fn: Callable[[], None] | None = None, capture_output: bool = False,
                    wall: float | None = None, **kwargs) -> subprocess.CompletedProcess:
    """``subprocess.run(command, **kwargs)`` stopped by the kernel after ``cpu_seconds`` of CPU.

    The wall-clock limit is only the backstop of :func:`communicate_bounded` (by default
    :func:`symveh.cpu_budget.wall_backstop`, less the time the command waited for a core), for a command
    that waits instead of computing; a command over its CPU seconds dies of ``SIGXCPU`` (a negative
    return code).  ``preexec_fn`` runs in the child after the CPU cap is set.
    """
    if capture_output:
        kwargs["stdout"] = kwargs["stderr"] = subprocess.PIPE
    if input is not None:
        kwargs["stdin"] = subprocess.PIPE
    with subprocess.Popen(command, preexec_fn=cpu_cap(cpu_seconds, preexec_fn), **kwargs) as proc:
        try:
            out, err = communicate_bounded(proc, cpu_seconds, input, wall)
        except BaseException:  # KeyboardInterrupt as well: no command outlives the test
            proc.kill()
            raise
    return subprocess.CompletedProcess(command, proc.returncode, out, err)
