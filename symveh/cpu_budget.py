"""Budgets of work in CPU seconds, with a wall-clock backstop: one answer on a busy machine and an idle one.

A budget in wall-clock seconds gives a different verdict when other programs
share the cores: the same work gets half the CPU and "runs out of time".  Every
time budget in the package therefore counts the CPU time (user + system) of the
work itself, and keeps a wall-clock limit only as a backstop against work that
waits instead of computing (a lock, a sleep, a stalled pipe):
:func:`wall_backstop` makes it :data:`WALL_FACTOR` times the CPU budget, and at
least :data:`WALL_MARGIN` seconds more than it.  The backstop counts wall-clock
time less the time the work spent waiting in the kernel's run queue for a core
(``/proc/<pid>/schedstat``, where Linux has it), so however loaded the
machine, work that is starved of a core is not taken for work that waits;
without ``schedstat`` it is plain wall-clock time.

Two ways to spend a budget:

- :func:`run_bounded` runs a function in a forked worker process (it inherits
  everything computed so far), caps the worker's address space with
  ``RLIMIT_AS``, reads the worker's CPU time from ``/proc/<pid>/stat`` every
  :data:`POLL_SECONDS` and kills it with ``SIGKILL`` when the budget is spent;
  ``RLIMIT_CPU`` at the budget rounded up plus one second is the kernel's hard
  stop (and the only CPU limit where ``/proc`` is missing).  Use it for work that cannot
  check a clock itself (a sympy ``simplify`` or ``expand``).
- :func:`cpu_budget` is a context manager for work that loops and can check
  between steps (a tuning iteration, a sweep chunk): ``budget.check()`` raises
  :class:`BudgetExceeded` once the process has spent its CPU seconds.

Both raise :class:`BudgetExceeded`, whose ``resource`` says what ran out:
``"cpu"``, ``"wall"`` or ``"memory"``.

Should the caller of :func:`run_bounded` itself be killed, the worker dies with
it (``PR_SET_PDEATHSIG`` on Linux), and ``RLIMIT_CPU`` ends a computing one in any case.
Where ``fork`` is not available the work runs in-process, unbounded.  A known
limit of forking: a worker forked from a process with other threads can block
on a lock one of them held at the fork; it then spends no CPU and the wall
backstop ends it (``resource == "wall"``).  The command line forks from a
single-threaded process.

Examples
--------
>>> from symveh.cpu_budget import run_bounded, cpu_budget
>>> run_bounded(lambda: sum(range(10)), seconds=5)
45
>>> with cpu_budget(5) as budget:
...     for step in range(3):
...         budget.check()  # raises BudgetExceeded once 5 CPU seconds are spent
"""

from __future__ import annotations

import math
import os
import pickle
import select
import signal
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any, TypeVar

from symveh.errors import SymvehError

T = TypeVar("T")

#: CPU seconds a bounded piece of work may take by default.
TIME_LIMIT = 10.0

#: Bytes of address space a worker may add to what it inherits (by default).
MEMORY_LIMIT = 512 * 2**20

#: The wall-clock backstop is this many times the CPU budget ...
WALL_FACTOR = 5.0
#: ... and at least this many seconds more than it (short budgets survive a slow start on a busy machine).
WALL_MARGIN = 30.0

#: Seconds between two readings of a worker's CPU time (the budget's resolution, with the kernel's 10 ms ticks).
POLL_SECONDS = 0.02


class BudgetExceeded(Exception):
    """The work did not finish within its budget.

    Attributes
    ----------
    resource : str
        ``"cpu"`` (CPU seconds of the work), ``"wall"`` (the wall-clock
        backstop, seconds) or ``"memory"`` (bytes).
    limit : float
        The limit that was reached (seconds, or bytes).
    used : float or None
        CPU seconds the work had spent when it was stopped, where known.
    """

    def __init__(self, resource: str, limit: float, used: float | None = None) -> None:
        self.resource = resource
        self.limit = limit
        self.used = used
        unit = {"cpu": " CPU seconds", "wall": " s of wall-clock time", "memory": " bytes"}.get(resource, "")
        super().__init__(f"{resource} limit of {limit:g}{unit} reached")


def wall_backstop(seconds: float) -> float:
    """The wall-clock backstop of a budget of ``seconds`` CPU seconds.

    Parameters
    ----------
    seconds : float
        The CPU budget.

    Returns
    -------
    float
        ``max(WALL_FACTOR * seconds, seconds + WALL_MARGIN)``.
    """
    return max(WALL_FACTOR * seconds, seconds + WALL_MARGIN)


def queue_wait_seconds(pid: int | None = None) -> float:
    """Seconds a process (its main thread) has waited in the run queue for a core; 0 where unknown.

    Parameters
    ----------
    pid : int, optional
        The process; this one when omitted.

    Returns
    -------
    float
        The second field of ``/proc/<pid>/schedstat`` (nanoseconds) in seconds.
    """
    try:
        with open(f"/proc/{'self' if pid is None else pid}/schedstat") as fh:
            return int(fh.read().split()[1]) / 1e9
    except (OSError, ValueError, IndexError):
        return 0.0


def process_cpu_seconds(pid: int | None = None) -> float | None:
    """CPU seconds (user + system, with those of reaped children) a process has spent.

    Parameters
    ----------
    pid : int, optional
        The process; this one when omitted.

    Returns
    -------
    float or None
        None when the platform cannot tell (another process without ``/proc``).
    """
    if pid is None or pid == os.getpid():
        t = os.times()
        return t.user + t.system + t.children_user + t.children_system
    try:
        with open(f"/proc/{pid}/stat") as fh:
            fields = fh.read().rsplit(")", 1)[1].split()  # the command name may hold spaces and parentheses
        # utime, stime, cutime, cstime are fields 14-17 of proc(5); fields[0] is field 3.
        return sum(int(v) for v in fields[11:15]) / os.sysconf("SC_CLK_TCK")
    except (OSError, ValueError, IndexError):
        return None


class CpuBudget:
    """CPU seconds this process may spend from now on, checked by the work itself (see :func:`cpu_budget`).

    The CPU time of workers this process has reaped meanwhile (those of
    :func:`run_bounded`) counts too: the budget is that of the whole work.

    Parameters
    ----------
    seconds : float
        CPU seconds (user + system, all threads of the process and its reaped children).
    wall : float, optional
        Wall-clock backstop in seconds, less the time spent waiting for a core
        (default :func:`wall_backstop`).
    """

    def __init__(self, seconds: float, wall: float | None = None) -> None:
        _check_seconds(seconds)
        self.seconds = float(seconds)
        self.wall = wall_backstop(seconds) if wall is None else float(wall)
        self._cpu0 = process_cpu_seconds()
        self._wall0 = time.monotonic() - queue_wait_seconds()

    def used(self) -> float:
        """CPU seconds spent since the budget started."""
        return process_cpu_seconds() - self._cpu0

    def left(self) -> float:
        """CPU seconds left (negative once overspent)."""
        return self.seconds - self.used()

    def check(self) -> None:
        """Raise :class:`BudgetExceeded` when the CPU budget or the wall backstop is spent."""
        used = self.used()
        if used > self.seconds:
            raise BudgetExceeded("cpu", self.seconds, used)
        if time.monotonic() - queue_wait_seconds() - self._wall0 > self.wall:
            raise BudgetExceeded("wall", self.wall, used)


@contextmanager
def cpu_budget(seconds: float, wall: float | None = None) -> Iterator[CpuBudget]:
    """A :class:`CpuBudget` for the work in the ``with`` block, which calls ``check()`` between its steps.

    Parameters
    ----------
    seconds : float
        CPU seconds the block may spend.
    wall : float, optional
        Wall-clock backstop in seconds, less the time spent waiting for a core
        (default :func:`wall_backstop`).

    Yields
    ------
    CpuBudget
    """
    yield CpuBudget(seconds, wall)


def _check_seconds(seconds: float) -> None:
    if isinstance(seconds, bool) or not isinstance(seconds, (int, float)) or not (0 < seconds < math.inf):
        raise SymvehError(f"CPU budget {seconds!r} is not a positive number of seconds; give e.g. 5.")


def _address_space() -> int:
    """This process's virtual size in bytes (0 when unknown)."""
    try:
        with open("/proc/self/statm") as fh:
            return int(fh.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        return 0


def _die_with_parent(parent: int) -> None:
    """Ask Linux to kill this worker when its parent dies; exit if it is gone already."""
    try:
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass
    if os.getppid() != parent:
        os._exit(5)


def _limit(seconds: float, memory: int) -> None:
    """Cap this worker's address space and CPU time (where the platform has the limits)."""
    try:
        import resource
    except ImportError:
        return
    base = _address_space()
    cpu = math.ceil(seconds) + 1  # SIGXCPU a second after the budget: the parent's poll normally acts first
    limits = ((getattr(resource, "RLIMIT_AS", None), base + memory if base else None, None),
              (getattr(resource, "RLIMIT_CPU", None), cpu, cpu + 1))  # then SIGKILL, should SIGXCPU be caught
    for which, value, hard_value in limits:
        if which is None or value is None:
            continue
        try:
            soft, hard = resource.getrlimit(which)
            if hard != resource.RLIM_INFINITY:
                value = min(value, hard)
                hard_value = None if hard_value is None else min(hard_value, hard)
            resource.setrlimit(which, (value, hard if hard_value is None else hard_value))
        except (ValueError, OSError):
            pass


def _child(fn: Callable[[], Any], write_fd: int, seconds: float, memory: int, parent: int) -> None:
    """The worker: limit itself, run ``fn``, send back ``(kind, payload)``; never returns."""
    code = 0
    try:
        _die_with_parent(parent)
        _limit(seconds, memory)
        try:
            message = ("ok", fn())
        except SymvehError as exc:
            message = ("error", str(exc))
        except (MemoryError, RecursionError):
            message = ("memory", None)
        except SystemError as exc:  # C code that ran out of memory and could not even raise MemoryError
            message = ("memory", None) if "without setting an exception" in str(exc) else ("raise", exc)
        except BaseException as exc:  # sent back and raised in the caller
            message = ("raise", exc)
        try:
            data = pickle.dumps(message, protocol=pickle.HIGHEST_PROTOCOL)
        except Exception as exc:
            data = pickle.dumps(("raise", RuntimeError(f"result could not be sent back: {exc!r}")))
        with os.fdopen(write_fd, "wb") as out:
            out.write(data)
    except MemoryError:
        code = 3
    except BaseException:
        code = 4
    finally:
        os._exit(code)


def run_bounded(fn: Callable[[], T], *, seconds: float = TIME_LIMIT, memory: int = MEMORY_LIMIT,
                wall: float | None = None) -> T:
    """Run ``fn()`` in a forked worker within ``seconds`` of CPU and ``memory`` bytes; return its result.

    Parameters
    ----------
    fn : callable
        Takes no arguments; its result must be picklable.
    seconds : float
        CPU seconds (user + system) the worker may spend; the time it waits
        for a core on a busy machine does not count.
    memory : int
        Address space the worker may add to what it inherits, in bytes.
    wall : float, optional
        Wall-clock backstop in seconds, for work that waits instead of
        computing (default :func:`wall_backstop` of ``seconds``); the time the
        worker waits for a core does not count (:func:`queue_wait_seconds`).

    Returns
    -------
    The result of ``fn()``.

    Raises
    ------
    BudgetExceeded
        CPU time (``resource == "cpu"``), the wall backstop (``"wall"``) or
        memory (``"memory"``) ran out; the worker is killed and reaped.
    SymvehError
        Raised by ``fn`` (the same message), or a budget that is not a
        positive number of seconds.
    """
    _check_seconds(seconds)
    wall = wall_backstop(seconds) if wall is None else wall
    if not hasattr(os, "fork") or sys.platform == "win32":
        return fn()
    parent = os.getpid()
    read_fd, write_fd = os.pipe()
    pid = os.fork()
    if pid == 0:  # pragma: no cover - the worker
        os.close(read_fd)
        _child(fn, write_fd, seconds, memory, parent)
    os.close(write_fd)
    chunks: list[bytes] = []
    start = time.monotonic()
    used: float | None = 0.0
    stopped = ""  # the resource that ran out, or "" once the worker has answered or died
    try:
        while True:
            if (used := process_cpu_seconds(pid)) is not None and used > seconds:
                stopped = "cpu"
                break
            left = wall - (time.monotonic() - start - queue_wait_seconds(pid))  # a starved worker is not waiting
            if left <= 0:
                stopped = "wall"
                break
            ready, _, _ = select.select([read_fd], [], [], min(left, POLL_SECONDS))
            if ready:
                chunk = os.read(read_fd, 1 << 20)
                if not chunk:
                    break
                chunks.append(chunk)
    except BaseException:  # KeyboardInterrupt in the caller: no worker outlives the call
        _kill(pid)
        raise
    finally:
        os.close(read_fd)
    status = _kill(pid) if stopped else _reap(pid)
    if stopped == "cpu":
        raise BudgetExceeded("cpu", seconds, used)
    if stopped == "wall":
        raise BudgetExceeded("wall", wall, used)
    try:
        kind, payload = pickle.loads(b"".join(chunks))
    except Exception:  # the worker died before it could answer: the kernel's CPU limit, else memory
        sig = os.WTERMSIG(status) if os.WIFSIGNALED(status) else 0
        hard_stop = sig == signal.SIGKILL and used is not None and used >= seconds - 2 * POLL_SECONDS
        if sig == signal.SIGXCPU or hard_stop:
            raise BudgetExceeded("cpu", seconds, used) from None
        raise BudgetExceeded("memory", memory, used) from None
    if kind == "ok":
        return payload
    if kind == "error":
        raise SymvehError(payload)
    if kind == "memory":
        raise BudgetExceeded("memory", memory, used)
    raise payload


def _reap(pid: int) -> int:
    """Wait for the worker to end; its wait status (0 when it was reaped elsewhere)."""
    try:
        return os.waitpid(pid, 0)[1]
    except ChildProcessError:
        return 0


def _kill(pid: int) -> int:
    """Kill the worker and reap it; its wait status."""
    try:
        os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    return _reap(pid)
