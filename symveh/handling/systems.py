"""The two-state (beta, r) handling model as a named :class:`control.StateSpace`.

:func:`symveh.handling.derivatives.handling_model` reduces the bicycle model to
``[beta', r'] = A [beta, r] + B u`` and every output ``y = C [beta, r] + D u``
symbolically; here those matrices are evaluated at a parameter set and a speed
and handed to python-control with the states ``beta`` and ``r`` and the
model's inputs and outputs by name.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

from symveh.errors import SymvehError
from symveh.handling.derivatives import handling_model
from symveh.handling.transient import two_state_matrices
from symveh.model import Model
from symveh.units import value_to_si

if TYPE_CHECKING:  # python-control is imported lazily: it pulls in matplotlib
    import control


def handling_state_space(
    model: Model,
    speed: float | str,
    params: Mapping[str, float | str] | None = None,
    convention: str = "derivative",
) -> control.StateSpace:
    """The (beta, r) model at one speed as a :class:`control.StateSpace`.

    Parameters
    ----------
    model : Model
        A handling model (coordinates ``y`` and ``psi``, speed parameter ``V``,
        steer input ``delta``; see ``models/bicycle.py``).
    speed : float, str or pint.Quantity
        Forward speed, m/s or with a unit (``"88 ft/s"``, ``Q_(60, "mph")``); must be positive.
    params : mapping, optional
        Parameter overrides (text may carry units, ``"-630 lbf/deg"``); the
        speed is given as ``speed``, not here.
    convention : {"derivative", "positive"}
        Sign convention of the cornering stiffnesses in ``params`` (see
        :mod:`symveh.handling.conventions`).

    Returns
    -------
    control.StateSpace
        States ``beta`` [rad] and ``r`` [rad/s]; inputs and outputs named as the
        model's (``delta``, ``F_y``, ``M_z``; ``beta``, ``r``, ``a_y``, ...), all
        SI; named ``"<model>_handling"`` (python-control allows no dot in a name).

    Examples
    --------
    >>> from symveh import load_model
    >>> sys = handling_state_space(load_model("bicycle"), 20.0)
    >>> sys.state_labels, sys.input_labels[0]
    (['beta', 'r'], 'delta')
    """
    import control

    speed_name = model.roles.speed.name if model.roles.speed is not None else None
    if params and speed_name in params:
        raise SymvehError(f"the speed is the argument speed; remove {speed_name} from params.")
    V = value_to_si(speed, "m/s", "speed")
    h = handling_model(model)
    A, B, C, D = two_state_matrices(model, V, params, convention)
    return control.ss(A, B, C, D, states=["beta", "r"], inputs=[u.name for u in model.inputs],
                      outputs=list(h.outputs), name=f"{model.name}_handling")
