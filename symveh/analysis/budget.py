"""Work budgets: every size a user picks is checked before anything is allocated.

A frequency grid, a time grid, a batch of designs, a sweep grid, a list of
speeds or an integration's step count comes from a few characters of input;
each is estimated here first and refused with one sentence that names the
size, the limit and how to split the work, instead of a MemoryError or an
endless run.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from symveh.errors import SymvehError

#: Bytes one array (with its temporaries) may take.
MEMORY_LIMIT_BYTES = 400 * 2**20
#: Steps an adaptive integration may take.
MAX_SOLVER_STEPS = 200_000
#: solve_ivp's method names.
SOLVE_IVP_METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")


def _megabytes(n_bytes: float) -> str:
    return f"{n_bytes / 2**20:,.0f} MB" if n_bytes < 2**60 else f"{n_bytes:.3g} bytes"


def _count(n: float) -> str:
    """A size for a message: digits while short, else three significant figures."""
    return f"{int(n):,}" if abs(n) < 1e15 else f"{n:.3g}"


def finite_count(count: float, what: str) -> int:
    """``count`` as an int, refused when it is not a finite number of 0 or more.

    Parameters
    ----------
    count : float
        A size computed from input (``(stop - start) / step``).
    what : str
        What is counted, for the message.
    """
    if not math.isfinite(count) or count < 0:
        raise SymvehError(f"{what} is not a finite size ({count!r}); give finite values.")
    return int(count)


def check_memory(what: str, elements: float, how: str, bytes_per_element: int = 8,
                 limit: int = MEMORY_LIMIT_BYTES) -> int:
    """Refuse work whose arrays would exceed ``limit`` bytes, before allocating them.

    Parameters
    ----------
    what : str
        The size as the user sees it ("1000000000 frequencies").
    elements : float
        Number of array elements the work holds at once.
    how : str
        How to do the work in pieces instead ("split the range into several calls").
    bytes_per_element : int
        Size of one element (8 for float64, 16 for complex).
    limit : int
        Memory limit in bytes.

    Returns
    -------
    int
        The estimated number of bytes.
    """
    size = float(elements) * bytes_per_element
    if not math.isfinite(size) or size > limit:
        raise SymvehError(f"{what} would need about {_megabytes(size)}, over the limit of {_megabytes(limit)}; "
                          f"{how}.")
    return int(size)


def frequency_points(points: float, batch: int = 1, degree: int = 8) -> int:
    """Check a frequency grid of ``points`` for ``batch`` designs (complex values and the evaluation's temporaries)."""
    finite_count(points, "the number of frequencies")
    check_memory(f"{_count(points)} frequencies x {_count(batch)} designs", 4.0 * points * max(batch, 1),
                 "use fewer points (500 resolve every resonance) or evaluate the range in several pieces",
                 bytes_per_element=16)
    return int(points)


def time_samples(samples: float, channels: float, what: str = "the simulation") -> int:
    """Check ``samples`` time samples of ``channels`` float signals held at once.

    Parameters
    ----------
    samples : float
        Number of time samples.
    channels : float
        Signals per sample (inputs + outputs x designs + states).
    what : str
        The run, for the message.
    """
    samples = float(samples)
    finite_count(samples, "the number of time samples")
    check_memory(f"{what}: {_count(samples)} samples x {_count(channels)} signals", 2.0 * samples * max(channels, 1),
                 "give a larger --dt, a shorter --t-end, fewer --output or fewer designs, or simulate in "
                 "consecutive pieces")
    return int(samples)


def solver_steps(duration: float, max_step: float, what: str = "the integration") -> int:
    """Check the steps an integrator bounded by ``max_step`` needs over ``duration`` seconds.

    Parameters
    ----------
    duration : float
        Time over which the step is bounded [s].
    max_step : float
        Largest step [s].
    what : str
        The run, for the message.
    """
    if not (max_step > 0):
        raise SymvehError(f"{what}: the step bound {max_step!r} s is not positive; give a longer input feature.")
    steps = duration / max_step
    if not math.isfinite(steps) or steps > MAX_SOLVER_STEPS:
        raise SymvehError(f"{what} needs at least {steps:.3g} steps of {max_step:.3g} s over {duration:.6g} s, over "
                          f"the limit of {MAX_SOLVER_STEPS}; give a shorter --t-end or a longer input feature "
                          "(wavelength, length), or simulate in consecutive pieces.")
    return int(steps)


def sweep_grid(counts: Iterable[float], channels: int = 16) -> int:
    """Check a sweep grid, the product of the swept parameters' counts; return its size.

    Parameters
    ----------
    counts : iterable of float
        Number of values of each swept parameter.
    channels : int
        Values held per design (the grid's columns, metrics and temporaries).
    """
    total = 1.0
    for c in counts:
        total *= float(finite_count(c, "a sweep's number of values"))
    check_memory(f"a sweep grid of {_count(total)} designs", total * channels,
                 "sweep fewer values, run several sweeps over parts of the range, or give --scheduler local (or "
                 "the address of a dask scheduler) to evaluate it in chunks on a cluster")
    return int(total)


def range_count(start: float, stop: float, step: float, what: str) -> int:
    """Number of values of ``start:stop:step`` (stop included), checked against the memory limit."""
    if not all(math.isfinite(v) for v in (start, stop, step)):
        raise SymvehError(f"{what} {start!r}:{stop!r}:{step!r} is not finite; give finite values.")
    if step <= 0:
        raise SymvehError(f"{what} needs a positive step, not {step!r}.")
    count = (stop - start) / step + 1
    check_memory(f"{what} of {_count(count)} values", 64.0 * count,
                 "give a larger step or a shorter range, or split it into several runs")
    return finite_count(count, what)


def solve_ivp_method(method: str) -> str:
    """``method`` when it is one of solve_ivp's method names, else one sentence listing them."""
    if method not in SOLVE_IVP_METHODS:
        raise SymvehError(f"unknown integration method {method!r}; give one of {', '.join(SOLVE_IVP_METHODS)}.")
    return method
