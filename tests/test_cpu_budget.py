"""Budgets in CPU seconds with a wall-clock backstop (symveh.cpu_budget): the resource that ran out is named.

No test here measures the clock: each asserts which resource stopped the work
and how many CPU seconds the work had spent, as the kernel counted them.
"""

from __future__ import annotations

import os
import time

import pytest
from busy import busy_cores, cpu_seconds_of  # noqa: F401

from symveh import SymvehError
from symveh import cpu_budget as cb
from symveh.cpu_budget import BudgetExceeded, cpu_budget, run_bounded, wall_backstop


def _spin() -> None:
    while True:
        pass


def _own_cpu() -> float:
    t = os.times()
    return t.user + t.system


def _fixed_work() -> float:
    """A fixed amount of pure-Python work; returns the CPU seconds the worker spent on it."""
    total = 0
    for i in range(3_000_000):
        total += i * i % 7
    assert total > 0
    return _own_cpu()


def test_a_spinning_worker_is_stopped_at_its_cpu_budget():
    with pytest.raises(BudgetExceeded) as err:
        run_bounded(_spin, seconds=0.3)
    exc = err.value
    assert (exc.resource, exc.limit) == ("cpu", 0.3)
    # Stopped by the parent's poll, well before RLIMIT_CPU (2 CPU seconds for this budget) would end it.
    assert 0.3 <= exc.used < 1.3
    assert "0.3 CPU seconds" in str(exc)


def test_a_sleeping_worker_is_not_stopped_by_its_cpu_budget():
    # It sleeps ten times its CPU budget: only a budget of the clock would stop it.
    def nap() -> str:
        time.sleep(1.0)
        return "slept"

    assert run_bounded(nap, seconds=0.1, wall=30) == "slept"


def test_the_wall_backstop_stops_a_worker_that_only_waits():
    with pytest.raises(BudgetExceeded) as err:
        run_bounded(lambda: time.sleep(60), seconds=5, wall=0.5)
    exc = err.value
    assert (exc.resource, exc.limit) == ("wall", 0.5) and exc.used < 5


@pytest.mark.slow  # RLIMIT_CPU counts whole seconds: 2 CPU seconds spent
def test_without_proc_the_kernels_cpu_limit_stops_the_worker(monkeypatch):
    # Where the parent cannot read the worker's CPU time, RLIMIT_CPU (the budget rounded up, plus 1 s) is the stop.
    monkeypatch.setattr(cb, "process_cpu_seconds", lambda pid=None: None)
    with pytest.raises(BudgetExceeded) as err:
        run_bounded(_spin, seconds=0.2)
    assert err.value.resource == "cpu" and err.value.used is None


@pytest.mark.parametrize(("seconds", "backstop"), [(0.5, 30.5), (5, 35), (7.5, 37.5), (10, 50), (100, 500)])
def test_the_wall_backstop_is_five_times_the_budget_and_at_least_30_s_more(seconds, backstop):
    assert wall_backstop(seconds) == pytest.approx(backstop)


@pytest.mark.parametrize("seconds", [0, -1, float("nan"), float("inf"), True, "3"])
def test_a_budget_must_be_a_positive_number_of_seconds(seconds):
    with pytest.raises(SymvehError, match="not a positive number of seconds"):
        run_bounded(lambda: 1, seconds=seconds)
    with pytest.raises(SymvehError, match="not a positive number of seconds"):
        cpu_budget(seconds).__enter__()


def test_an_in_process_budget_counts_cpu_and_lets_a_sleep_pass():
    with cpu_budget(0.2) as budget:
        time.sleep(0.5)  # no CPU spent: not over budget
        budget.check()
        assert budget.left() > 0.1
        with pytest.raises(BudgetExceeded) as err:
            while True:
                budget.check()
    assert err.value.resource == "cpu" and err.value.used > 0.2


def test_an_in_process_budget_has_a_wall_backstop():
    with cpu_budget(5, wall=0.1) as budget:
        time.sleep(0.2)
        with pytest.raises(BudgetExceeded) as err:
            budget.check()
    assert err.value.resource == "wall" and err.value.used < 5


def test_the_cpu_time_of_another_process_is_read_from_the_kernel():
    import subprocess
    import sys

    proc = subprocess.Popen([sys.executable, "-c", "import os, time\nt = time.process_time()\n"
                             "while time.process_time() - t < 0.3:\n    pass\nos.read(0, 1)\n"],
                            stdin=subprocess.PIPE)
    try:
        while proc.poll() is None and cb.process_cpu_seconds(proc.pid) < 0.3:
            time.sleep(0.02)
        assert cb.process_cpu_seconds(proc.pid) == pytest.approx(cpu_seconds_of(proc.pid), abs=0.05)
    finally:
        proc.communicate(b"x")
    own = os.times()
    assert cb.process_cpu_seconds() >= own.user + own.system


@pytest.fixture(scope="module")
def idle_work_cpu() -> float:
    """CPU seconds of :func:`_fixed_work` in a worker, without the busy loops."""
    return run_bounded(_fixed_work, seconds=60)


@pytest.mark.slow
def test_beside_busy_cores_work_that_fits_its_budget_still_finishes(idle_work_cpu, busy_cores):  # noqa: F811
    # Budget: twice the CPU the work needed idle.  Beside a busy loop on every core the worker gets a share of a
    # core only, so its clock runs faster than its CPU time; the CPU budget is not spent any sooner.
    cpu = run_bounded(_fixed_work, seconds=2 * idle_work_cpu + 0.1)
    assert cpu < 2 * idle_work_cpu + 0.1
    with pytest.raises(BudgetExceeded) as err:
        run_bounded(_spin, seconds=0.3)
    assert err.value.resource == "cpu" and 0.3 <= err.value.used < 1.3  # the same verdict as idle
    # A backstop of 0.7 s: plain wall-clock time would be spent first (a core shared with the busy loops gives at
    # most 2/3 of it, 0.75 s for 0.5 CPU seconds); the time spent waiting for a core does not count.
    with pytest.raises(BudgetExceeded) as err:
        run_bounded(_spin, seconds=0.5, wall=0.7)
    assert err.value.resource == "cpu"
    assert all(p.poll() is None and cpu_seconds_of(p.pid) > 0 for p in busy_cores)
    assert max(cb.queue_wait_seconds(p.pid) for p in busy_cores) > 0  # the loops did compete for the cores


def test_an_in_process_budget_counts_the_cpu_of_its_workers():
    # The caller only waits while its worker spins: the worker's CPU seconds are the work's all the same.
    with cpu_budget(0.3) as budget:
        with pytest.raises(BudgetExceeded):
            run_bounded(_spin, seconds=0.4)
        assert budget.used() >= 0.4
        with pytest.raises(BudgetExceeded) as err:
            budget.check()
    assert err.value.resource == "cpu"


def test_the_budget_module_imports_only_the_foundation():
    # Any layer (transfer functions, control, reports) may use it without an import cycle.
    import ast
    from pathlib import Path

    tree = ast.parse(Path(cb.__file__).read_text())
    imported = {node.module for node in ast.walk(tree) if isinstance(node, ast.ImportFrom) and node.module}
    imported |= {a.name for node in ast.walk(tree) if isinstance(node, ast.Import) for a in node.names}
    assert {m for m in imported if m.split(".")[0] == "symveh"} == {"symveh.errors"}
