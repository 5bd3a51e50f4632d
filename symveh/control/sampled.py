"""A controller sampled at a fixed rate on a linear plant: how a semi-active damper's ECU runs.

A clipped (semi-active) law switches where the stroke rate changes sign, so an
adaptive integrator on the closed loop's nonlinear right-hand side crawls
through every switch: on the full car with four clipped skyhook dampers,
generating that right-hand side took 57 s and Radau 32 s for a 2 s bump.  A
real semi-active controller is digital: it reads the sensors at each sample,
sets the damper and holds it until the next.  :func:`simulate_sampled` does
exactly that on the plant's exact discretization (the road by the first-order
hold of :func:`symveh.analysis.simulate.simulate_linear`, the control held
over each step), so the full car runs in a fraction of a second.

The law is evaluated at the samples from the plant's state: ``q`` and
``q' = p + M^-1 B1 u`` (the state space's shifted velocity).  With a linear law
(an ideal skyhook) the result approaches the continuous closed loop as
``dt -> 0`` (one sample's delay in the control: O(dt)); the tests check it
against :func:`~symveh.analysis.simulate.simulate_linear` of the closed-loop model.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import sympy as sp

from symveh.analysis.roads import Excitation, apply_excitation
from symveh.analysis.simulate import TimeResponse, _step_part, foh_discretize, time_grid
from symveh.control.loop import ClosedLoop
from symveh.errors import SymvehError
from symveh.model import t
from symveh.numeric.loader import load_generated


def _law_function(loop: ClosedLoop):
    """The control signals as one numpy function of (q, q', road inputs, road rates, gains)."""
    plant = loop.plant
    actuated = [a.strip() for a in loop.actuated.split(",")]
    controls = list(loop.law.control) if isinstance(loop.law.control, sp.Tuple) else [loop.law.control]
    others = [u for u in plant.inputs if u.name not in actuated]
    n = len(plant.coordinates)
    q, qd = sp.symbols(f"q0:{n}"), sp.symbols(f"qd0:{n}")
    r, rd = sp.symbols(f"r0:{len(others)}"), sp.symbols(f"rd0:{len(others)}")
    swap = {}
    for i, x in enumerate(plant.coordinates):
        swap[x.function.diff(t)] = qd[i]
    for j, u in enumerate(others):
        swap[u.function.diff(t)] = rd[j]
    exprs = [sp.sympify(c).xreplace(swap) for c in controls]
    swap = {x.function: q[i] for i, x in enumerate(plant.coordinates)}
    swap.update({u.function: r[j] for j, u in enumerate(others)})
    exprs = [e.xreplace(swap) for e in exprs]
    if any(e.has(t) for e in exprs):
        raise SymvehError("the control law uses signals other than the plant's coordinates, their rates and its "
                          "inputs (a controller state or an internal state), which a sampled law cannot read; "
                          "simulate that loop with simulate_linear or simulate_nonlinear.")
    params = [p.symbol for p in loop.model.params]
    return sp.lambdify([q, qd, r, rd, params], exprs, modules="numpy"), actuated, others


def simulate_sampled(loop: ClosedLoop, road: Excitation, t_end: float, dt: float = 1e-3,
                     params: Mapping[str, object] | None = None, outputs: Sequence[str] | None = None) -> TimeResponse:
    """Simulate a static control law sampled every ``dt`` on the loop's linear plant.

    Parameters
    ----------
    loop : ClosedLoop
        A plant with an exact linear model, closed by laws without states of their
        own (skyhook, groundhook, clipped semi-active skyhook, state feedback);
        :func:`~symveh.control.loop.close_loops` for one per corner.
    road : Excitation
        Drives the plant's road contacts (delayed axle by axle as in ``simulate_linear``).
    t_end, dt : float
        End time and the controller's sample step [s].
    params : mapping, optional
        Overrides of the closed loop's parameters (the plant's and the gains), one design.
    outputs : sequence of str, optional
        Outputs of the closed-loop model to keep (default all): the plant's and one
        control signal per actuated input.

    Returns
    -------
    TimeResponse
        ``hold`` is ``"sampled"``; ``states`` holds the plant's state-space states.

    Raises
    ------
    SymvehError
        A plant that is not exactly linear, a law with states, a response that
        leaves the float range.
    """
    from symveh.derivation import derive

    plant, model = loop.plant, loop.model
    if loop.law.states:
        raise SymvehError(f"the controller of {model.name!r} has states of its own ("
                          f"{', '.join(w.name for w in loop.law.states)}); simulate it as a model with simulate_linear.")
    if not derive(plant).linear.exact:
        raise SymvehError(f"plant {plant.name!r} is not linear, so its exact discretization does not hold; "
                          "simulate the loop with simulate_nonlinear.")
    values = loop.values(params)
    plant_values = {p.name: values[p.name] for p in plant.params}
    law, actuated, others = _law_function(loop)
    signals = apply_excitation(plant, road, plant_values)
    index = {u.name: j for j, u in enumerate(plant.inputs)}
    ia, ir = [index[a] for a in actuated], [index[u.name] for u in others]
    n = len(plant.coordinates)
    size = 2 * n + len(plant.states)
    grid = time_grid(t_end, dt, channels=3 * len(plant.inputs) + 2 * size + len(model.outputs))
    gen = load_generated(plant)
    A, B, C, D = (np.asarray(m, dtype=float) for m in gen.state_space(**plant_values))
    N = np.linalg.solve(np.asarray(gen.mass_matrix(**plant_values), dtype=float),
                        np.asarray(gen.input_rate_matrix(**plant_values), dtype=float))
    Ad, B0, B1 = foh_discretize(A, B, dt)
    u_all = signals.value(grid)
    steps = _step_part(signals, grid)
    rest = u_all - steps
    ahead = np.vstack([rest[1:], signals.value(grid[-1:] + dt) - _step_part(signals, grid[-1:] + dt)])
    rates = signals.rate(grid)
    gains = [values[p.name] for p in model.params]
    # Road: FOH on its continuous part, ZOH on its steps; control: held over the step (ZOH = B0 + B1).
    Br0, Br1, Bu = B0[:, ir], B1[:, ir], (B0 + B1)[:, ia]
    x = np.zeros(size)
    states = np.empty((grid.size, size))
    controls = np.empty((grid.size, len(ia)))
    for k in range(grid.size):
        road_k = u_all[k, ir]
        qd = x[n:2 * n] + N[:, ir] @ road_k
        u_k = np.asarray(law(x[:n], qd, road_k, rates[k, ir], gains), dtype=float)
        states[k], controls[k] = x, u_k
        x = Ad @ x + Br0 @ (rest[k, ir] + steps[k, ir]) + Br1 @ ahead[k, ir] + Bu @ u_k
        if not np.all(np.isfinite(x)):
            raise SymvehError(f"the response of {model.name} leaves the float range at t = {grid[k]:g} s; give "
                              "gains or a sample step where the loop is stable.")
    inputs = u_all.copy()
    inputs[:, ia] = controls
    plant_y = states @ C.T + inputs @ D.T
    names = [o.name for o in model.outputs]
    keep = list(outputs) if outputs else names
    for name in keep:
        if name not in names:
            raise SymvehError(f"unknown output {name!r} of {model.name!r}; known: {', '.join(names)}.")
    plant_names = [o.name for o in plant.outputs]
    control_names = names[len(plant_names):]
    columns = [plant_y[:, plant_names.index(name)] if name in plant_names else controls[:, control_names.index(name)]
               for name in keep]
    units = {o.name: o.unit for o in model.outputs}
    return TimeResponse(model.name, grid, u_all[:, ir], np.column_stack(columns), tuple(u.name for u in others),
                        tuple(keep), tuple(units[name] for name in keep), "sampled",
                        f"{signals.describe()}; control sampled every {dt:g} s and held",
                        input_units=tuple(u.unit for u in others), states=states,
                        state_names=tuple(gen.STATES),
                        state_units=tuple([q.unit for q in plant.coordinates] + [f"({q.unit})/s" for q in plant.coordinates]
                                          + [w.unit for w in plant.states]))
