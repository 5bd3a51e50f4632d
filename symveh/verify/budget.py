"""The budget of a verify comparison: CPU seconds and memory, spent in a forked worker.

Symbolic simplification has no useful bound of its own: an innocent-looking
product can expand for minutes and gigabytes.  The comparison therefore runs
under :func:`symveh.cpu_budget.run_bounded`, the package's one bounded runner:
a forked worker (it inherits the derivations already computed) whose address
space is capped with ``RLIMIT_AS`` and which is killed when it has spent its
budget of **CPU seconds** (user + system, so a busy machine gives the same
verdict as an idle one), or, as a backstop for work that waits instead of
computing, several times that budget in wall-clock time
(:func:`symveh.cpu_budget.wall_backstop`).  See :mod:`symveh.cpu_budget`.
"""

from __future__ import annotations

from symveh.cpu_budget import (
    MEMORY_LIMIT,
    TIME_LIMIT,
    WALL_FACTOR,
    WALL_MARGIN,
    BudgetExceeded,
    cpu_budget,
    run_bounded,
    wall_backstop,
)

__all__ = ["MEMORY_LIMIT", "TIME_LIMIT", "WALL_FACTOR", "WALL_MARGIN", "BudgetExceeded", "cpu_budget", "run_bounded",
           "wall_backstop"]
