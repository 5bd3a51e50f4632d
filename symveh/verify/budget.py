"""Run one piece of work under a time and memory budget, in a forked worker process.

Symbolic simplification has no useful bound of its own: an innocent-looking
product can expand for minutes and gigabytes.  :func:`run_bounded` forks the
process (the worker inherits the derivations already computed), caps the
worker's address space with ``RLIMIT_AS`` and kills it with ``SIGKILL`` when the
time is up, so no worker outlives the call.  Should the caller itself be
killed, the worker dies with it (``PR_SET_PDEATHSIG`` on Linux) and a CPU-time
limit slightly above the budget ends it in any case.  Where ``fork`` is not
available the work runs in-process, unbounded.

A known limit of forking: a worker forked from a process with other threads can
block on a lock one of them held at the fork; the budget still ends it, but the
verdict then blames the time, not the lock.  The command line forks from a
single-threaded process.
"""

from __future__ import annotations

import math
import os
import pickle
import select
import signal
import sys
import time
from collections.abc import Callable
from typing import Any, TypeVar

from symveh.errors import SymvehError

T = TypeVar("T")

#: Seconds a verify may take by default from Python (the command line's default is shorter:
#: :data:`symveh.cli.verify.CLI_TIME_LIMIT`).
TIME_LIMIT = 10.0

#: Bytes of address space a worker may add to what it inherits (by default).
MEMORY_LIMIT = 512 * 2**20


class BudgetExceeded(Exception):
    """The work did not finish within its budget.

    Attributes
    ----------
    resource : str
        ``time`` or ``memory``.
    limit : float
        The limit that was reached (seconds, or bytes).
    """

    def __init__(self, resource: str, limit: float) -> None:
        self.resource = resource
        self.limit = limit
        super().__init__(f"{resource} limit {limit:g} reached")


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
    cpu = math.ceil(seconds) + 1
    for which, value in ((getattr(resource, "RLIMIT_AS", None), base + memory if base else None),
                         (getattr(resource, "RLIMIT_CPU", None), cpu)):
        if which is None or value is None:
            continue
        try:
            soft, hard = resource.getrlimit(which)
            if hard != resource.RLIM_INFINITY:
                value = min(value, hard)
            resource.setrlimit(which, (value, hard))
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


def run_bounded(fn: Callable[[], T], *, seconds: float = TIME_LIMIT, memory: int = MEMORY_LIMIT) -> T:
    """Run ``fn()`` in a forked worker within ``seconds`` and ``memory`` bytes; return its result.

    Parameters
    ----------
    fn : callable
        Takes no arguments; its result must be picklable.
    seconds : float
        Wall-clock limit.
    memory : int
        Address space the worker may add to what it inherits, in bytes.

    Returns
    -------
    The result of ``fn()``.

    Raises
    ------
    BudgetExceeded
        Time or memory ran out (the worker is killed and reaped).
    SymvehError
        Raised by ``fn`` (the same message).
    """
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
    deadline = time.monotonic() + seconds
    finished = False
    try:
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                break
            ready, _, _ = select.select([read_fd], [], [], left)
            if not ready:
                break
            chunk = os.read(read_fd, 1 << 20)
            if not chunk:
                finished = True
                break
            chunks.append(chunk)
    finally:
        os.close(read_fd)
        if not finished:
            _kill(pid)
        else:
            os.waitpid(pid, 0)
    if not finished:
        raise BudgetExceeded("time", seconds)
    try:
        kind, payload = pickle.loads(b"".join(chunks))
    except Exception:  # the worker died before it could answer (memory)
        raise BudgetExceeded("memory", memory) from None
    if kind == "ok":
        return payload
    if kind == "error":
        raise SymvehError(payload)
    if kind == "memory":
        raise BudgetExceeded("memory", memory)
    raise payload


def _kill(pid: int) -> None:
    """Kill the worker and reap it."""
    try:
        os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    try:
        os.waitpid(pid, 0)
    except ChildProcessError:
        pass
