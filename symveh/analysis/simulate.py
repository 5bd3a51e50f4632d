"""Time responses: exact first- and zero-order-hold simulation, batched over designs, and solve_ivp.

:func:`simulate_linear` discretizes ``x' = A x + B u`` exactly with
``scipy.linalg.expm`` of an augmented matrix, for every design of a batch at
once, then runs the recurrence in blocks (see :func:`zoh_recurrence`).  The
default first-order hold (:func:`foh_discretize`) takes the input linear
between samples, apart from its steps, which are held: exact for piecewise-linear
inputs, the same interpolation as python-control's ``forced_response`` and
scipy's ``lsim``.  The zero-order hold (:func:`zoh_discretize`, ``hold="zoh"``)
holds each sample over its step: exact for piecewise-constant inputs; on a
50 ms bump at 1 ms it is 1.5 to 4 % of the peak off the continuous answer.

:func:`simulate_nonlinear` integrates the model's generated right-hand side
``x' = F(x, u, u')`` (states ``[q, q', w]``, ``w`` the internal states) with ``scipy.integrate.solve_ivp``
and the generated Jacobian.  Its maximum step is tied to the input's time
scale and it integrates piecewise between the input's breakpoints, so it can
never step over a bump.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.linalg
from scipy.integrate import solve_ivp
from threadpoolctl import threadpool_limits

from symveh.analysis import budget
from symveh.analysis.contacts import position_parameters
from symveh.analysis.results import TimeResultMixin, TimeSignals
from symveh.analysis.roads import Excitation, InputSignals, apply_excitation
from symveh.errors import SymvehError
from symveh.model import Model
from symveh.numeric.compiled import nonlinear_kernels, pack_parameters
from symveh.numeric.loader import load_generated
from symveh.numeric.parameters import ParameterSet
from symveh.units import as_quantity_if, to_si, value_to_si


@dataclass(frozen=True)
class TimeResponse(TimeResultMixin):
    """Outputs of a simulation on a uniform time grid.

    ``to_control()`` gives a :class:`control.TimeResponseData` (one trace per
    design of a batch), ``to_pandas()`` a DataFrame with ``name [unit]``
    columns, ``plot()`` a figure; in Jupyter it shows min, max and rms of each
    output (see :mod:`symveh.analysis.results`).

    Attributes
    ----------
    model : str
    t : numpy.ndarray, shape (n_t,)
        Sample times [s].
    inputs : numpy.ndarray, shape (n_t, inputs)
        The input samples (the same for every design).
    outputs : numpy.ndarray, shape (..., n_t, len(output_names))
        Outputs; leading axes are the design batch (none for one design).
    input_names, output_names : tuple of str
    output_units : tuple of str
    hold : str
        ``"foh"`` (steps held, the rest linear between samples), ``"zoh"``
        (every sample held over its step) or ``"solve_ivp:METHOD"`` (the
        continuous input).
    description : str
        What drove the model.
    input_units : tuple of str
        SI units of the inputs (empty when not recorded).
    states : numpy.ndarray or None, shape (n_t, len(state_names))
        The states, where the simulation keeps them (the nonlinear one: absolute
        ``[q, q']``, not deviations).
    state_names, state_units : tuple of str
    """

    model: str
    t: np.ndarray
    inputs: np.ndarray
    outputs: np.ndarray
    input_names: tuple[str, ...]
    output_names: tuple[str, ...]
    output_units: tuple[str, ...]
    hold: str
    description: str = ""
    input_units: tuple[str, ...] = ()
    states: np.ndarray | None = None
    state_names: tuple[str, ...] = ()
    state_units: tuple[str, ...] = ()

    def signals(self) -> TimeSignals:
        """Every signal with its name and unit (the source of the conversions)."""
        hold = {"zoh": "zero-order hold", "foh": "first-order hold"}.get(self.hold, self.hold)
        title = f"{self.model}: {self.description} ({hold})" if self.description else f"{self.model} ({hold})"
        return TimeSignals(self.t, self.outputs, self.output_names, self.output_units, self.inputs,
                           self.input_names, self.input_units, self.states, self.state_names, self.state_units,
                           title, self.model)

    def output(self, name: str, as_quantity: bool = False):
        """One output's samples, shape ``(..., n_t)``: SI floats, or a pint Quantity with ``as_quantity=True``."""
        if name not in self.output_names:
            raise SymvehError(f"output {name!r} was not simulated; known: {', '.join(self.output_names)}.")
        k = self.output_names.index(name)
        return as_quantity_if(self.outputs[..., k], self.output_units[k], as_quantity)

    def input(self, name: str, as_quantity: bool = False):
        """One input's samples, shape ``(n_t,)``: SI floats, or a pint Quantity with ``as_quantity=True``."""
        if name not in self.input_names:
            raise SymvehError(f"unknown input {name!r}; known: {', '.join(self.input_names)}.")
        k = self.input_names.index(name)
        unit = self.input_units[k] if len(self.input_units) == len(self.input_names) else ""
        return as_quantity_if(self.inputs[:, k], unit, as_quantity)


def _input_units(model: Model, signals: InputSignals) -> tuple[str, ...]:
    units = {u.name: u.unit for u in model.inputs}
    return tuple(units.get(name, "") for name in signals.input_names)


def _state_units(model: Model) -> tuple[str, ...]:
    """Units of the nonlinear states ``[q, q']``."""
    return tuple(q.unit for q in model.coordinates) + tuple(f"{q.unit}/s" for q in model.coordinates)


# --------------------------------------------------------------------------- parameters


def batch_parameters(
    model: Model, params: Mapping[str, object] | ParameterSet | None = None
) -> tuple[ParameterSet, tuple]:
    """Parameter values where any may be an array: the batch of designs.

    Parameters
    ----------
    model : Model
    params : mapping or ParameterSet, optional
        Name -> number, text with a unit, or array of SI numbers; a
        ParameterSet of the model is used as it is.

    Returns
    -------
    values : ParameterSet
        Name -> float or array (SI), in declared order; it reads like a dict
        and passes to every numeric function without a second check.
    shape : tuple
        Broadcast shape of the batch (``()`` for one design).
    """
    values = ParameterSet.of(model, params)
    return values, values.shape


# --------------------------------------------------------------------------- ZOH


def zoh_discretize(A: np.ndarray, B: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Exact ZOH discretization ``Ad = e^{A dt}``, ``Bd = int_0^dt e^{A s} ds B``, batched.

    Uses ``scipy.linalg.expm`` on the stacked augmented matrices
    ``[[A, B], [0, 0]] dt`` (shape ``(..., n + m, n + m)``).
    """
    n, m = A.shape[-1], B.shape[-1]
    batch = np.broadcast_shapes(A.shape[:-2], B.shape[:-2])
    aug = np.zeros(batch + (n + m, n + m))
    aug[..., :n, :n] = A
    aug[..., :n, n:] = B
    E = scipy.linalg.expm(aug * dt)
    return E[..., :n, :n], E[..., :n, n:]


def _block_size(n_steps: int, designs: int) -> int:
    # Measured in benchmarks/bench_analysis.py: long blocks pay off for one design
    # (few Python iterations), short ones for big batches (the block Toeplitz work
    # grows with the block length while the per-iteration overhead is shared).
    length = 64 if designs <= 4 else 32 if designs <= 64 else 16
    return int(min(length, max(1, n_steps)))


def zoh_recurrence(Ad: np.ndarray, Bd: np.ndarray, C: np.ndarray, D: np.ndarray, u: np.ndarray,
                   block: int | None = None) -> np.ndarray:
    """Outputs ``y[k] = C x[k] + D u[k]`` of ``x[k+1] = Ad x[k] + Bd u[k]``, ``x[0] = 0``.

    Written here for speed (measured in ``benchmarks/bench_analysis.py``): the
    samples are cut into blocks of ``L``; inside a block the response to the
    block's inputs is one matrix product with the block-Toeplitz matrix of
    Markov parameters ``C Ad^r Bd``, and only the block-boundary states run
    through a Python loop (``n_t / L`` steps of ``Ad^L``), batched over designs.

    Parameters
    ----------
    Ad, Bd, C, D : numpy.ndarray
        Shapes ``(..., n, n)``, ``(..., n, m)``, ``(..., p, n)``, ``(..., p, m)``.
    u : numpy.ndarray, shape (n_t, m)
        Input samples, shared by every design.
    block : int, optional
        Block length ``L`` (chosen from the batch size when omitted).

    Returns
    -------
    numpy.ndarray, shape (..., n_t, p)
    """
    batch = np.broadcast_shapes(Ad.shape[:-2], Bd.shape[:-2], C.shape[:-2], D.shape[:-2])
    n, m, p = Ad.shape[-1], Bd.shape[-1], C.shape[-2]
    designs = int(np.prod(batch, dtype=int))
    Ad = np.broadcast_to(Ad, batch + (n, n)).reshape(designs, n, n)
    Bd = np.broadcast_to(Bd, batch + (n, m)).reshape(designs, n, m)
    C = np.broadcast_to(C, batch + (p, n)).reshape(designs, p, n)
    D = np.broadcast_to(D, batch + (p, m)).reshape(designs, p, m)
    n_t = u.shape[0]
    L = block or _block_size(n_t, designs)
    chunks = -(-n_t // L)
    U = np.zeros((chunks * L, m))
    U[:n_t] = u
    U = U.reshape(chunks, L * m)                      # one row per block
    # Powers Ad^j, j = 0..L, and Markov parameters.
    P = np.empty((designs, L + 1, n, n))
    P[:, 0] = np.eye(n)
    for j in range(1, L + 1):
        P[:, j] = P[:, j - 1] @ Ad
    G = P[:, :L] @ Bd[:, None]                        # (designs, L, n, m): Ad^r Bd
    CP = C[:, None] @ P[:, :L]                        # (designs, L, p, n): C Ad^j
    CG = C[:, None] @ G                               # (designs, L, p, m): C Ad^r Bd
    # Block Toeplitz of the Markov parameters: y_forced[j] = D u[j] + sum_{i<j} C Ad^{j-1-i} Bd u[i]
    # (j, i within a block).
    T = np.zeros((designs, L * m, L, p))
    Dt = np.swapaxes(D, 1, 2)
    for j in range(L):
        T[:, j * m:(j + 1) * m, j, :] = Dt
        if j:  # rows i = 0..j-1 of column block j hold C Ad^{j-1-i} Bd
            T[:, : j * m, j, :] = np.swapaxes(CG[:, j - 1::-1], 2, 3).reshape(designs, j * m, p)
    T = T.reshape(designs, L * m, L * p)
    # States at block ends from zero state: sum_i Ad^{L-1-i} Bd u[i].
    Tend = np.swapaxes(G[:, ::-1], 2, 3).reshape(designs, L * m, n)
    AL = np.swapaxes(P[:, L], 1, 2)
    ends = U @ Tend                                   # (designs, chunks, n)
    S = np.empty((designs, chunks, n))
    s = np.zeros((designs, 1, n))
    for c in range(chunks):
        S[:, c:c + 1] = s
        s = s @ AL + ends[:, c:c + 1]
    free = CP.transpose(0, 3, 1, 2).reshape(designs, n, L * p)
    y = np.empty((designs, chunks, L * p))
    step = max(1, 2_000_000 // (chunks * L * p))      # a few designs at a time keeps temporaries small
    for d in range(0, designs, step):
        np.matmul(U, T[d:d + step], out=y[d:d + step])
        y[d:d + step] += S[d:d + step] @ free[d:d + step]
    y = y.reshape(designs, chunks * L, p)[:, :n_t]    # a view: no copy for a one-axis batch
    return y.reshape(batch + (n_t, p))


def time_grid(t_end: float, dt: float, channels: float = 1, what: str = "the simulation") -> np.ndarray:
    """``0, dt, ..., t_end`` (t_end rounded to a whole number of samples), its size checked first.

    Parameters
    ----------
    t_end, dt : float
        End time and sample step [s].
    channels : float
        Signals held per sample (for the memory estimate of :func:`symveh.analysis.budget.time_samples`).
    what : str
        The run, for the message.
    """
    if not (np.isfinite(t_end) and t_end > 0):
        raise SymvehError(f"end time {t_end!r} s is not a positive number; give --t-end > 0.")
    if not (np.isfinite(dt) and 0 < dt <= t_end):
        raise SymvehError(f"time step {dt!r} s must be positive and at most the end time; give e.g. --dt 1ms.")
    steps = budget.time_samples(np.round(t_end / dt) + 1, channels, what) - 1
    return np.arange(steps + 1) * dt


def _signals(model: Model, road: Excitation | InputSignals, values: Mapping, input: str | None) -> InputSignals:
    if isinstance(road, InputSignals):
        return road
    scalar = {k: float(np.mean(v)) for k, v in values.items()}
    if input is None and len(model.roles.contacts) > 1:
        for name in sorted(position_parameters(model)):
            if np.ndim(values[name]) > 0 and np.ptp(values[name]) > 0:
                raise SymvehError(f"{name} varies across the batch, so the delays between the road contacts would "
                                  f"too; simulate the designs one by one or fix {name}.")
    return apply_excitation(model, road, scalar, input)


def _select(model: Model, outputs: Sequence[str] | None) -> list[int]:
    return [model.output_index(o) for o in outputs] if outputs else list(range(len(model.outputs)))


def foh_discretize(A: np.ndarray, B: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Exact first-order-hold discretization, batched: ``x[k+1] = Ad x[k] + B0 u[k] + B1 u[k+1]``.

    Exact for inputs linear between samples: ``expm`` of the augmented matrix
    ``[[A dt, B dt, 0], [0, 0, I], [0, 0, 0]]`` holds ``e^{A dt}``, ``G1 = int_0^dt
    e^{A s} ds B`` and ``G2 = int_0^dt e^{A (dt - s)} B s/dt ds``; ``B0 = G1 - G2``, ``B1 = G2``.

    Returns
    -------
    Ad, B0, B1 : numpy.ndarray
        Shapes ``(..., n, n)``, ``(..., n, m)``, ``(..., n, m)``.
    """
    n, m = A.shape[-1], B.shape[-1]
    batch = np.broadcast_shapes(A.shape[:-2], B.shape[:-2])
    aug = np.zeros(batch + (n + 2 * m, n + 2 * m))
    aug[..., :n, :n] = A * dt
    aug[..., :n, n:n + m] = B * dt
    aug[..., n:n + m, n + m:] = np.eye(m)
    E = scipy.linalg.expm(aug)
    G1, G2 = E[..., :n, n:n + m], E[..., :n, n + m:]
    return E[..., :n, :n], G1 - G2, G2


def _step_part(signals: InputSignals, t: np.ndarray) -> np.ndarray:
    """The inputs' steps alone, sampled like :meth:`InputSignals.value` (a step counts from its instant on)."""
    u = np.zeros((t.size, len(signals.input_names)))
    for when, jump in signals.jumps():
        u[t >= when] += jump
    return u


HOLDS = ("foh", "zoh")


def simulate_linear(
    model: Model,
    road: Excitation | InputSignals,
    t_end: float,
    dt: float = 1e-3,
    params: Mapping[str, object] | None = None,
    input: str | None = None,
    outputs: Sequence[str] | None = None,
    hold: str = "foh",
) -> TimeResponse:
    """Linear time response by exact discretization, vectorized over a batch of designs.

    Parameters
    ----------
    model : Model
    road : Excitation or InputSignals
        The excitation (applied with :func:`symveh.analysis.roads.apply_excitation`)
        or already-applied input signals.
    t_end, dt : float, str or pint.Quantity
        End time and sample step: numbers in s, or with a unit (``"500 ms"``).
    params : mapping, optional
        Parameter overrides: SI numbers, texts with a unit (``"462 lbf/inch"``)
        or pint quantities; an array value makes a batch (1,000 designs in one call).
    input : str, optional
        Drive this one input instead of the road input(s).
    outputs : sequence of str, optional
        Outputs to keep (default all).
    hold : {"foh", "zoh"}
        ``"foh"`` (default): the input's steps (:meth:`InputSignals.jumps`) are
        held constant between samples and the rest of the input is taken linear
        between samples, so the result is exact at the samples for inputs that
        are piecewise linear apart from steps at sample instants, and O(dt^2)
        for smooth ones.  ``"zoh"``: every sample held constant over its step,
        exact for piecewise-constant inputs (a smooth input lags by dt/2).

    Returns
    -------
    TimeResponse
        ``hold`` says which; the states start at static equilibrium (zero).
        Its arrays are SI floats; ``output(name, as_quantity=True)`` gives a
        pint Quantity.

    Examples
    --------
    >>> from symveh import load_model
    >>> from symveh.analysis.roads import Step
    >>> r = simulate_linear(load_model("quarter_car"), Step(height=0.1), t_end=2.0)
    >>> round(float(r.output("z_s")[-1]), 4)
    0.1
    """
    if hold not in HOLDS:
        raise SymvehError(f"unknown hold {hold!r}; give hold='foh' or hold='zoh'.")
    t_end, dt = value_to_si(t_end, "s", "t_end"), value_to_si(dt, "s", "dt")
    values, shape = batch_parameters(model, params)
    signals = _signals(model, road, values, input)
    idx = _select(model, outputs)
    designs = float(np.prod(shape)) if shape else 1.0
    m, n = len(model.inputs), 2 * len(model.coordinates) + len(model.states)
    # Held at once: the stacked input, the outputs of every design and the block-boundary states.
    t = time_grid(t_end, dt, channels=3 * m + designs * (len(idx) + 1) + n)
    u = signals.value(t)
    A, B, C, D = load_generated(model).state_space(**values)
    C, D = C[..., idx, :], D[..., idx, :]
    # Thousands of small expm and matrix products: extra BLAS threads only contend for them, and
    # on a busy machine they made a 1,000-design batch 10x slower (benchmarks/bench_blas_threads.py).
    with threadpool_limits(limits=1, user_api="blas"):
        y = _discretize_and_run(signals, t, u, A, B, C, D, dt, hold)
    _check_finite(y, t, model)
    return TimeResponse(model.name, t, u, y, signals.input_names, tuple(model.outputs[i].name for i in idx),
                        tuple(model.outputs[i].unit for i in idx), hold, signals.describe(),
                        input_units=_input_units(model, signals))


def _discretize_and_run(signals: InputSignals, t: np.ndarray, u: np.ndarray, A: np.ndarray, B: np.ndarray,
                        C: np.ndarray, D: np.ndarray, dt: float, hold: str) -> np.ndarray:
    """The outputs of :func:`simulate_linear` for the hold ``hold``, every design at once."""
    if hold == "zoh":
        Ad, Bd = zoh_discretize(A, B, dt)
        with np.errstate(over="ignore", invalid="ignore"):  # an unstable run is refused by the caller
            y = zoh_recurrence(Ad, Bd, C, D, u)
    else:
        # Steps by ZOH (exact for them), the continuous rest by FOH: one recurrence on
        # the stacked input [rest[k], rest[k+1], steps[k]].
        Ad, B0, B1 = foh_discretize(A, B, dt)
        steps = _step_part(signals, t)
        rest = u - steps
        ahead = np.vstack([rest[1:], signals.value(t[-1:] + dt) - _step_part(signals, t[-1:] + dt)])
        Bd = np.concatenate([B0, B1, B0 + B1], axis=-1)
        Dd = np.concatenate([D, np.zeros_like(D), D], axis=-1)
        with np.errstate(over="ignore", invalid="ignore"):
            y = zoh_recurrence(Ad, Bd, C, Dd, np.hstack([rest, ahead, steps]))
    return y


def _check_finite(y: np.ndarray, t: np.ndarray, model: Model) -> None:
    """Refuse a response that left the float range (an unstable mode run for too long)."""
    bad = ~np.isfinite(y)
    if np.any(bad):
        first = float(t[np.argmax(np.any(bad.reshape(-1, t.size, y.shape[-1]), axis=(0, 2)))])
        raise SymvehError(f"the response of {model.name} leaves the float range at t = {first:g} s (an unstable "
                          "mode grows without bound); give a shorter --t-end or parameters where it is stable.")


# --------------------------------------------------------------------------- nonlinear


def default_max_step(signals: InputSignals, t_end: float, per_feature: int = 20) -> float:
    """Largest integrator step: the input's shortest feature over ``per_feature``.

    An input without a time scale (a step) gives ``t_end / 200``.
    """
    scale = signals.time_scale
    return float(scale / per_feature) if np.isfinite(scale) and scale > 0 else t_end / 200


def simulate_nonlinear(
    model: Model,
    road: Excitation | InputSignals,
    t_end: float,
    dt: float = 1e-3,
    params: Mapping[str, float | str] | None = None,
    input: str | None = None,
    outputs: Sequence[str] | None = None,
    method: str = "Radau",
    max_step: float | None = None,
    rtol: float = 1e-6,
    atol: float = 1e-9,
    progress: Callable[[float], None] | None = None,
    backend: str = "auto",
) -> TimeResponse:
    """Integrate the generated nonlinear right-hand side with ``scipy.integrate.solve_ivp``.

    The integration runs piecewise between the input's breakpoints (the start
    and end of a bump, the corner of a ramp) with ``max_step`` tied to the
    input's time scale (:func:`default_max_step`) wherever an input varies, so
    no input is stepped over; where every input is constant (before and after
    a bump) the step is left to the error control.
    A step in an input that acts through a damper (``B1 != 0``) makes the
    velocities jump by ``M^-1 B1 du`` (from the linear model's ``M`` and
    ``B1``), and internal states driven by the input's rate by ``E^-1 Hd du``;
    both are applied at the step.  Implicit methods (``"Radau"``,
    ``"BDF"``, ``"LSODA"``) get the generated Jacobian; the default Radau suits
    the stiff wheel-hop mode.

    Parameters
    ----------
    model, road, t_end, dt, params, input, outputs
        As for :func:`simulate_linear` (one design only).
    method : str
        A ``solve_ivp`` method.
    max_step : float, optional
        Override the step bound [s].
    rtol, atol : float
        Tolerances of ``solve_ivp``.
    progress : callable, optional
        Called with the fraction of ``t_end`` integrated, about every 2 % and
        at the end (the command line draws a progress line with it).
    backend : {"auto", "numba", "python", "numpy"}
        Where the right-hand side, its Jacobian and the outputs run
        (:mod:`symveh.numeric.compiled`; ``"auto"``: compiled where numba is installed).

    Returns
    -------
    TimeResponse
        ``hold == "solve_ivp:METHOD"``: the continuous input.  The run starts
        at rest at the static equilibrium (internal states at
        ``internal_states_at_rest``); outputs come from the generated
        nonlinear ``outputs`` function and are reported as deviations from
        their values at rest, like the linear responses.
    """
    budget.solve_ivp_method(method)
    t_end, dt = value_to_si(t_end, "s", "t_end"), value_to_si(dt, "s", "dt")
    max_step = None if max_step is None else value_to_si(max_step, "s", "max_step")
    values = ParameterSet.of(model, params).single("a nonlinear simulation")
    signals = _signals(model, road, values, input)
    nx = 2 * len(model.coordinates) + len(model.states)
    t = time_grid(t_end, dt, channels=2 * nx + 3 * len(model.inputs) + len(model.outputs), what="the nonlinear run")
    mod = load_generated(model)
    step = default_max_step(signals, t_end) if max_step is None else max_step
    cuts = [b for b in signals.breakpoints() if 0 < b < t[-1]]
    edges = [0.0] + sorted(set(cuts)) + [float(t[-1])]
    # Steps forced by the bound where an input varies, counted before integrating.
    bounded = sum(hi - lo for lo, hi in zip(edges[:-1], edges[1:]) if signals.varies(lo, hi))
    if bounded > 0:
        budget.solver_steps(bounded, step, what=f"the nonlinear run of {model.name}")
    M, B1 = mod.mass_matrix(**values), mod.input_rate_matrix(**values)
    MinvB1 = np.linalg.solve(M, B1)
    nq = M.shape[0]
    nw = len(mod.INTERNAL_STATES)
    # Internal states driven by an input's rate jump with it, like the velocities.
    EinvHd = (np.linalg.solve(mod.state_rate_matrix(**values), mod.state_equation_input_rate_matrix(**values))
              if nw else np.zeros((0, len(model.inputs))))

    kernels = nonlinear_kernels(mod, backend)
    packed = pack_parameters(mod, values)
    rhs, jacobian, _ = kernels.single(packed)
    reached = [0.0]

    @functools.lru_cache(maxsize=16)
    def drive(time):
        # Radau evaluates its stages at the same times over its Newton iterations: each input once per time.
        return signals.value(time), signals.rate(time)

    def fun(time, x):
        if progress is not None and time >= reached[0] + 0.02 * t[-1]:
            reached[0] = time
            progress(min(0.99, time / t[-1]))  # 1.0 is said once, at the end
        return rhs(x, *drive(time))

    def jac(time, x):
        return jacobian(x, *drive(time))

    kwargs = {"jac": jac} if method in ("Radau", "BDF", "LSODA") else {}
    jumps = dict(signals.jumps())
    # Start at rest at the static equilibrium (the origin for models measured from it).
    rest = mod.static_equilibrium(**values)  # the coordinates, then the internal states
    x = np.concatenate([rest[:nq], np.zeros(nq), rest[nq:]])
    x0 = x.copy()
    states = np.zeros((t.size, 2 * nq + nw))
    for lo, hi in zip(edges[:-1], edges[1:]):
        if lo in jumps:
            x = x.copy()
            x[nq:2 * nq] += MinvB1 @ jumps[lo]
            x[2 * nq:] += EinvHd @ jumps[lo]
        if hi <= lo:
            continue
        mask = (t >= lo) & ((t <= hi) if hi == edges[-1] else (t < hi))
        times = t[mask]
        extra = times.size == 0 or times[-1] < hi
        t_eval = np.append(times, hi) if extra else times
        bound = step if signals.varies(lo, hi) else np.inf
        sol = solve_ivp(fun, (lo, hi), x, method=method, t_eval=t_eval, max_step=bound, rtol=rtol, atol=atol,
                        **kwargs)
        if sol.status < 0:
            raise SymvehError(f"solve_ivp ({method}) failed between {lo:g} and {hi:g} s: {sol.message}; "
                              "try method=Radau or a smaller max_step.")
        states[mask] = (sol.y[:, :-1] if extra else sol.y).T
        x = sol.y[:, -1]
    if progress is not None:
        progress(1.0)
    u = signals.value(t)
    idx = _select(model, outputs)
    # Outputs from the nonlinear output functions, as deviations from their values at rest
    # (the linear responses' convention), so the two compare directly.
    zero = np.zeros(len(model.inputs))
    y = (kernels.outputs(states, u, signals.rate(t), packed) - kernels.outputs(x0, zero, zero, packed))[:, idx]
    _check_finite(y, t, model)
    return TimeResponse(model.name, t, u, y, signals.input_names, tuple(model.outputs[i].name for i in idx),
                        tuple(model.outputs[i].unit for i in idx), f"solve_ivp:{method}", signals.describe(),
                        input_units=_input_units(model, signals), states=states,
                        state_names=tuple(mod.NONLINEAR_STATES), state_units=_state_units(model))


def parse_time(text: str, name: str) -> float:
    """A time from the command line (``10``, ``10 s``, ``50ms``) in seconds."""
    return to_si(text, "s", name)
