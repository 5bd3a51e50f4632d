"""Many nonlinear designs at once: the trapezoidal rule in lock-step over a batch, Newton on the generated Jacobian.

:func:`simulate_nonlinear` (``solve_ivp``) integrates one design with error
control; a sweep of 1,000 designs looped over it pays the Python overhead of
the integrator 1,000 times.  :func:`integrate_trapezoidal` advances every
design of a batch (parameter sets, input realizations, or both) through the
same fixed time grid::

    x[k+1] = x[k] + h/2 (F(x[k], u[k], u'[k]) + F(x[k+1], u[k+1], u'[k+1]))

The implicit step is solved by a simplified Newton iteration whose matrix
``I - h/2 dF/dx`` is reduced to the size of ``[q', w]`` (the rows ``q' = v``
are eliminated exactly), inverted for all designs by one batched
``numpy.linalg.inv``, and kept over steps while the iteration converges fast;
it is refreshed from the generated Jacobian when it does not.  Every step
converges to the tolerance whatever the matrix's age, so the result is the
trapezoidal rule's.  The rule is A-stable, second order and conserves the
energy of an undamped linear mode (no numerical damping): with ``dt`` a
fortieth of the shortest input feature it follows scipy's Radau to a fraction
of a percent of the peak (tests/test_batch_nonlinear.py states the figure).

The right-hand side runs compiled where numba is installed
(:mod:`symveh.numeric.compiled`); benchmarks/bench_nonlinear.py measures a
1,000-design sweep against looping ``solve_ivp``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from symveh.analysis.roads import Excitation, InputSignals
from symveh.analysis.simulate import (
    TimeResponse,
    _check_finite,
    _input_units,
    _select,
    _signals,
    batch_parameters,
    time_grid,
)
from symveh.errors import SymvehError
from symveh.model import Model
from symveh.numeric.compiled import NonlinearKernels, nonlinear_kernels, pack_parameters
from symveh.numeric.loader import load_generated


class _Step:
    """The kernels of one batch with their buffers (every call writes into arrays allocated once)."""

    def __init__(self, kernels: NonlinearKernels, N: int, nx: int, ny: int) -> None:
        self.rhs, self.jac, self.out = (kernels.into(name) for name in ("rhs", "jacobian", "outputs"))
        self.f, self.J, self.y = np.zeros((N, nx)), np.zeros((N, nx, nx)), np.zeros((N, ny))

    def F(self, x, u, ud, p) -> np.ndarray:
        self.rhs(x, u, ud, p, self.f)
        return self.f.copy()

    def inverse(self, x, u, ud, p, c: float, n: int) -> tuple[np.ndarray, np.ndarray]:
        """Inverse of the reduced Newton matrix ``I - c J_vw - c^2 [J_q, 0]`` (rows, columns of ``[v, w]``), and J_q."""
        self.J[...] = 0.0
        self.jac(x, u, ud, p, self.J)
        J = self.J[:, n:, :]
        S = -c * J[:, :, n:]
        S[:, :, :n] -= c * c * J[:, :, :n]
        S += np.eye(S.shape[-1])
        return np.linalg.inv(S), J[:, :, :n].copy()

    def outputs(self, x, u, ud, p) -> np.ndarray:
        self.out(x, u, ud, p, self.y)
        return self.y


def integrate_trapezoidal(kernels: NonlinearKernels, x0, t, inputs, input_rates, params, *,
                          outputs: Sequence[int] | None = None, rtol: float = 1e-7, atol: float = 1e-9,
                          max_iter: int = 10, refresh_after: int = 5) -> tuple[np.ndarray, np.ndarray]:
    """Advance a batch of designs over the time grid ``t`` by the trapezoidal rule.

    Parameters
    ----------
    kernels : NonlinearKernels
        The model's right-hand side, Jacobian and outputs (:func:`symveh.numeric.compiled.nonlinear_kernels`).
    x0 : array_like, shape (N, nx)
        Initial states ``[q, q', w]`` of the ``N`` designs.
    t : array_like, shape (n_t,)
        Increasing sample times [s] (the steps may differ).
    inputs, input_rates : array_like, shape (n_t, nu) or (N, n_t, nu)
        Inputs and their rates at the samples, shared or per design.
    params : array_like, shape (N, len(PARAMETERS)) or (len(PARAMETERS),)
        Packed parameters (:func:`symveh.numeric.compiled.pack_parameters`).
    outputs : sequence of int, optional
        Indices of the outputs to record (default all).
    rtol, atol : float
        Newton convergence per state: every update below ``atol + rtol |x|``.
    max_iter : int
        Newton iterations per step before the matrix is refreshed (once per step).
    refresh_after : int
        A step that needed more iterations than this refreshes the matrix for the next one.

    Returns
    -------
    y : numpy.ndarray, shape (N, n_t, len(outputs))
        The outputs at the samples (absolute values, as the generated ``outputs``).
    x : numpy.ndarray, shape (N, nx)
        The states at the last sample.

    Raises
    ------
    SymvehError
        Where the Newton iteration does not converge within a step even with a fresh matrix.
    """
    mod = kernels.module
    n, nu = len(mod.COORDINATES), len(mod.INPUTS)
    x = np.array(x0, dtype=float, ndmin=2)
    N, nx = x.shape
    t = np.asarray(t, dtype=float)
    u_all = np.broadcast_to(np.asarray(inputs, dtype=float), (N, t.size, nu))
    ud_all = np.broadcast_to(np.asarray(input_rates, dtype=float), (N, t.size, nu))
    p = np.array(np.broadcast_to(np.asarray(params, dtype=float), (N, len(mod.PARAMETERS))), order="C")
    idx = list(range(len(mod.OUTPUTS))) if outputs is None else list(outputs)
    y = np.empty((N, t.size, len(idx)))
    run = _Step(kernels, N, nx, len(mod.OUTPUTS))

    def at(k):
        return np.array(u_all[:, k], order="C"), np.array(ud_all[:, k], order="C")

    u, ud = at(0)
    f = run.F(x, u, ud, p)
    if idx:
        y[:, 0] = run.outputs(x, u, ud, p)[:, idx]
    inverse = Jq = c_used = f_last = h_last = None
    for k in range(1, t.size):
        h = t[k] - t[k - 1]
        c = h / 2
        u, ud = at(k)
        base = x + c * f
        # Predicted from the last two slopes (second order), so Newton starts close.
        guess = x + h * f if f_last is None else x + h * f + (h * h / (2 * h_last)) * (f - f_last)
        refreshed = False
        if inverse is None or abs(c - c_used) > 1e-6 * c:  # a changed step size (not rounding) needs a new matrix
            inverse, Jq = run.inverse(guess, u, ud, p, c, n)
            c_used, refreshed = c, True
        iterations = 0
        while True:
            G = guess - base - c * run.F(guess, u, ud, p)
            # Eliminate the rows q' = v exactly: dq = -G_q + c dv.
            dy = np.einsum("nij,nj->ni", inverse, -G[:, n:] - c * np.einsum("nij,nj->ni", Jq, G[:, :n]))
            step = np.concatenate([-G[:, :n] + c * dy[:, :n], dy], axis=1)
            guess += step
            iterations += 1
            if np.all(np.abs(step) <= atol + rtol * np.abs(guess)):
                break
            if iterations >= max_iter:
                if refreshed or not np.all(np.isfinite(guess)):
                    late = int(np.sum(np.any(np.abs(step) > atol + rtol * np.abs(guess), axis=1)))
                    raise SymvehError(f"the trapezoidal step at t = {t[k]:g} s did not converge for {late} of {N} "
                                      "designs; give a smaller dt.")
                inverse, Jq = run.inverse(guess, u, ud, p, c, n)
                refreshed, iterations = True, 0
        if iterations > refresh_after:
            inverse = None  # slow convergence: a fresh matrix for the next step
        x, f_last, h_last = guess, f, h
        f = run.F(x, u, ud, p)
        if idx:
            y[:, k] = run.outputs(x, u, ud, p)[:, idx]
    return y, x


def simulate_nonlinear_batch(
    model: Model,
    road: Excitation | InputSignals,
    t_end: float,
    dt: float = 1e-3,
    params: Mapping[str, object] | None = None,
    input: str | None = None,
    outputs: Sequence[str] | None = None,
    backend: str = "auto",
) -> TimeResponse:
    """Nonlinear time responses of a batch of designs in one call (fixed-step trapezoidal rule).

    Parameters
    ----------
    model : Model
    road : Excitation or InputSignals
        The excitation, the same for every design.
    t_end, dt : float
        End time and the fixed step [s]; ``dt`` well below the input's shortest
        feature (a fortieth of a bump's duration follows Radau closely).
    params : mapping, optional
        Parameter overrides; array values make the batch (1,000 designs in one call).
    input : str, optional
        Drive this one input instead of the road input(s).
    outputs : sequence of str, optional
        Outputs to keep (default all).
    backend : {"auto", "numba", "python", "numpy"}
        Where the right-hand side runs (:mod:`symveh.numeric.compiled`).

    Returns
    -------
    TimeResponse
        ``hold == "trapezoidal"``; outputs of shape ``(designs..., n_t, outputs)``
        as deviations from their values at rest (as :func:`simulate_nonlinear`);
        the run starts at rest at each design's static equilibrium.

    Examples
    --------
    >>> import numpy as np
    >>> from symveh import load_model
    >>> from symveh.analysis.roads import Bump
    >>> r = simulate_nonlinear_batch(load_model("quarter_car"), Bump(speed=10.0), 1.0, dt=1e-3,
    ...                              params={"c_s": np.array([1000.0, 2000.0])}, backend="numpy")
    >>> r.outputs.shape[:2]
    (2, 1001)
    """
    values, shape = batch_parameters(model, params)
    signals = _signals(model, road, values, input)
    if signals.jumps():
        raise SymvehError("the batch nonlinear run takes inputs without steps (a bump, a ramp, a road profile); "
                          "simulate a step with simulate_nonlinear, one design at a time.")
    if not model.outputs:
        raise SymvehError(f"model {model.name!r} declares no outputs; add one with spec.output(...).")
    idx = _select(model, outputs)
    designs = int(np.prod(shape)) if shape else 1
    # Held at once: every design's outputs at every sample; the states are kept for one step only.
    t = time_grid(t_end, dt, channels=designs * len(idx) + 3 * len(model.inputs),
                  what="the batch nonlinear run")
    mod = load_generated(model)
    kernels = nonlinear_kernels(mod, backend)
    p = pack_parameters(mod, values).reshape(-1, len(mod.PARAMETERS))
    p = np.ascontiguousarray(np.broadcast_to(p, (designs, p.shape[-1])))
    rest = np.asarray(mod.static_equilibrium(**values), dtype=float).reshape(-1, len(model.coordinates)
                                                                              + len(model.states))
    rest = np.broadcast_to(rest, (designs, rest.shape[-1]))
    nq = len(model.coordinates)
    x0 = np.concatenate([rest[:, :nq], np.zeros((designs, nq)), rest[:, nq:]], axis=1)
    u, ud = signals.value(t), signals.rate(t)
    with np.errstate(over="ignore", invalid="ignore"):  # a diverging run is refused below
        y, _ = integrate_trapezoidal(kernels, x0, t, u, ud, p, outputs=idx)
    zero = np.zeros((designs, len(model.inputs)))
    y = y - kernels.outputs(x0, zero, zero, p)[:, None, idx]
    y = y.reshape(shape + y.shape[1:]) if shape else y[0]
    _check_finite(y, t, model)
    return TimeResponse(model.name, t, u, y, signals.input_names, tuple(model.outputs[i].name for i in idx),
                        tuple(model.outputs[i].unit for i in idx), "trapezoidal", signals.describe(),
                        input_units=_input_units(model, signals))
