"""LQR state feedback through python-control's ``lqr``, with weights on states, outputs and the input.

The cost is ``J = int(x^T Q x + 2 x^T N u + u^T R u) dt`` with
``Q = diag(state weights) + C_o^T W C_o``, ``N = C_o^T W D_o`` and
``R = r + D_o^T W D_o``, where ``C_o, D_o`` are the rows of the weighted
outputs (an output such as the body acceleration depends on ``u`` directly).
The gains are computed at one parameter set from the plant's generated state
space; :func:`lqr` returns them as a :class:`StateFeedback` on the plant's
named states, to close with :func:`symveh.control.loop.close_loop`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from symveh.control.controllers import StateFeedback
from symveh.errors import SymvehError
from symveh.model import Model
from symveh.numeric.parameters import Overrides, ParameterSet


def lqr(plant: Model, actuated: str | Sequence[str], states: Mapping[str, float] | None = None,
        outputs: Mapping[str, float] | None = None, r: float = 1.0,
        params: Overrides | ParameterSet | None = None) -> StateFeedback | dict[str, StateFeedback]:
    """LQR gains for ``plant`` driven through ``actuated``.

    Parameters
    ----------
    plant : Model
    actuated : str or sequence of str
        The control input, or several (the full car's four corner forces): one
        design with ``R = r I`` plus the outputs' feedthrough, returned as one
        :class:`StateFeedback` per input (gains ``K_<input>_<state>``) to close with
        :func:`symveh.control.loop.close_loops`.
    states : mapping of str to float, optional
        Weights on the state-space states (``symveh.derive(plant).state_space.states``).
    outputs : mapping of str to float, optional
        Weights on the plant's outputs (``{"body_acceleration": 1.0, "Y1": 1e4}``).
    r : float, default 1
        Weight on the control input (positive).
    params : mapping or ParameterSet, optional
        The plant's parameters (one set).

    Returns
    -------
    StateFeedback or dict of str to StateFeedback
        The gain on every state (one per actuated input for a sequence).
    """
    import control

    from symveh.numeric.loader import load_generated
    from symveh.numeric.systems import state_space_matrices

    values = ParameterSet.of(plant, params).single("an LQR design")
    A, B, C, D = (np.asarray(m, dtype=float) for m in state_space_matrices(plant, values))
    names = list(load_generated(plant).STATES)
    inputs = [actuated] if isinstance(actuated, str) else list(actuated)
    if not inputs or len(set(inputs)) != len(inputs):
        raise SymvehError("LQR needs one or more distinct actuated inputs; name each once.")
    j = [plant.input_index(name) for name in inputs]
    if not (np.isfinite(r) and r > 0):
        raise SymvehError(f"the input weight r = {r!r} must be a positive number; give r > 0.")
    q = np.zeros(len(names))
    for name, weight in (states or {}).items():
        if name not in names:
            raise SymvehError(f"LQR weight on unknown state {name!r}; the states of {plant.name!r}: {', '.join(names)}.")
        q[names.index(name)] = _weight(name, weight)
    rows = [plant.output_index(name) for name in (outputs or {})]
    W = np.diag([_weight(name, w) for name, w in (outputs or {}).items()]) if rows else np.zeros((0, 0))
    Co, Do = C[rows], D[rows][:, j]
    Q = np.diag(q) + Co.T @ W @ Co
    N = Co.T @ W @ Do
    R = r * np.eye(len(j)) + Do.T @ W @ Do
    # Symmetric to the last bit, which python-control's check asks for.
    Q, R = (Q + Q.T) / 2, (R + R.T) / 2
    try:
        K, _, _ = control.lqr(A, B[:, j], Q, R, N)
    except (ValueError, np.linalg.LinAlgError, control.ControlArgument) as exc:  # weights that admit no solution
        raise SymvehError(f"LQR has no solution for these weights ({exc}); weight the states and outputs so that "
                          "every unstable mode is seen, and keep the weights non-negative.") from None
    K = np.atleast_2d(np.asarray(K))
    if isinstance(actuated, str):
        return StateFeedback({name: float(k) for name, k in zip(names, K[0])})
    return {u: StateFeedback({name: float(k) for name, k in zip(names, row)}, name=f"K_{u}") for u, row in zip(inputs, K)}


def _weight(name: str, value: float) -> float:
    weight = float(value)
    if not (np.isfinite(weight) and weight >= 0):
        raise SymvehError(f"LQR weight {value!r} on {name!r} must be a non-negative number; give it >= 0.")
    return weight
