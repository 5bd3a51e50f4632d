"""A model's nonlinear equations as a python-control :class:`control.NonlinearIOSystem`.

The update and output functions are the generated module's ``rhs`` and
``outputs`` (``x' = F(x, u, u')`` and ``y(x, u, u')`` with ``x = [q, q']``),
so ``control.input_output_response``, ``control.linearize``,
``control.find_eqpt`` and ``control.interconnect`` work on the full model.

Input rates.  Where an input acts through a damper (a road under a tyre
damper), the equations need its rate ``u'``.  The linear state space avoids it
with shifted velocity states ``p = q' - M^-1 B1 u``, but that change of
variables has no nonlinear counterpart (a one-sided or asymmetric damper is
not linear in ``u'``).  So the system takes each such rate as an input of its
own, named ``<input>_dot`` (``z_r_dot``), after the model's inputs; inputs
whose rate never enters (forces) get none.  Drive it with the profile and its
derivative (``numpy.gradient(z_r, t)`` for sampled data, or the road's own
``rate``); a zero rate with a moving road drops the damper's road term.

Linearizing.  ``control.linearize`` differences the right-hand side; where a
force law has a kink at the operating point (an asymmetric damper at rest) the
one-sided difference may pick the rebound rate, while the generated linear
model (``numeric.state_space``) takes the compression rate there.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np
import sympy as sp

from symveh.derivation import derive
from symveh.model import Model, t
from symveh.numeric import parameter_values
from symveh.numeric.compiled import nonlinear_kernels, pack_parameters
from symveh.numeric.loader import load_generated

if TYPE_CHECKING:  # python-control is imported lazily: it pulls in matplotlib
    import control


def rate_inputs(model: Model) -> tuple[str, ...]:
    """Names of the inputs whose time derivative enters the equations or the outputs.

    Read from the Newton form, the internal states' first-order equations and
    the output expressions (structurally: a rate multiplied by a parameter that
    happens to be zero still counts).
    """
    d = derive(model)
    exprs = [*d.newton.forcing, *d.newton.mass_matrix, *(y.expr for y in model.outputs),
             *(eq.residual for eq in model.first_order)]
    needed = []
    for u in model.inputs:
        rate = u.function.diff(t)
        if any(sp.sympify(e).has(rate) for e in exprs):
            needed.append(u.name)
    return tuple(needed)


def rest_state(model: Model, params: Mapping[str, float | str] | None = None) -> np.ndarray:
    """The state ``[q, q', w]`` at rest at the static equilibrium (the origin for models measured from it)."""
    mod = load_generated(model)
    values = parameter_values(model, params)
    n = len(model.coordinates)
    rest = np.asarray(mod.static_equilibrium(**values), dtype=float)  # coordinates, then internal states
    return np.concatenate([rest[:n], np.zeros(n), rest[n:]])


def nonlinear_system(model: Model, params: Mapping[str, float | str] | None = None,
                     name: str | None = None, backend: str = "auto") -> control.NonlinearIOSystem:
    """The model's nonlinear equations as a continuous-time ``control.nlsys``.

    Parameters
    ----------
    model : Model
    params : mapping, optional
        Parameter overrides (text may carry units); they become the system's
        ``params`` in SI, which ``input_output_response(..., params={...})``
        can override again (SI numbers there).
    name : str, optional
        System name (default the model's).
    backend : {"auto", "numba", "python", "numpy"}
        Where the update and output functions run (:mod:`symveh.numeric.compiled`;
        ``"auto"``: compiled where numba is installed).

    Returns
    -------
    control.NonlinearIOSystem
        ``dt=0``; states ``[q, q', w]`` (``w`` the internal states, if any) named as the generated module's
        ``NONLINEAR_STATES`` (``z_s``, ``z_u``, ``z_s_dot``, ``z_u_dot``), absolute
        values; inputs the model's followed by ``<input>_dot`` for every input
        whose rate enters (see :func:`rate_inputs` and the module notes);
        outputs the model's, absolute values from the generated ``outputs``
        (the simulations report deviations from rest instead).  Start it at
        :func:`rest_state`.

    Examples
    --------
    >>> from symveh import load_model
    >>> sys = nonlinear_system(load_model("quarter_car"))
    >>> sys.input_labels, sys.nstates
    (['z_r', 'z_r_dot'], 4)
    """
    import control

    mod = load_generated(model)
    values = parameter_values(model, params)
    m = len(model.inputs)
    rated = [model.input_index(u) for u in rate_inputs(model)]

    def split(u):
        u = np.asarray(u, dtype=float)
        rates = np.zeros(m)
        rates[rated] = u[m:]
        return u[:m], rates

    kernels = nonlinear_kernels(mod, backend)
    bound: dict = {}

    def functions(p):
        # The parameters are packed once per parameter set (input_output_response may override them).
        key = tuple(sorted(p.items()))
        if key not in bound:
            bound.clear()
            bound[key] = kernels.single(pack_parameters(mod, p))
        return bound[key]

    def update(time, x, u, p):
        inputs, rates = split(u)
        return functions(p)[0](x, inputs, rates)

    def output(time, x, u, p):
        inputs, rates = split(u)
        return functions(p)[2](x, inputs, rates)

    inputs = [u.name for u in model.inputs] + [f"{model.inputs[j].name}_dot" for j in rated]
    # A model without outputs shows its states, python-control's default.
    outputs = [y.name for y in model.outputs] or list(mod.NONLINEAR_STATES)
    return control.nlsys(update, output if model.outputs else None, states=list(mod.NONLINEAR_STATES),
                         inputs=inputs, outputs=outputs, params=values, dt=0, name=name or model.name)
