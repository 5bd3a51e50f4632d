"""python-control systems and state-space matrices of a model at a parameter set.

Every number comes from the model's generated code (:mod:`symveh.numeric.loader`)
evaluated at a :class:`~symveh.numeric.parameters.ParameterSet`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from symveh.model import Model
from symveh.numeric.coefficients import tf_coefficients
from symveh.numeric.loader import load_generated
from symveh.numeric.parameters import Overrides, ParameterSet
from symveh.numeric.state_space_kernels import state_space_arrays

if TYPE_CHECKING:  # python-control is imported lazily: it pulls in matplotlib
    import control


def state_space_matrices(
    model: Model, params: Overrides | ParameterSet | None = None, backend: str = "auto"
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(A, B, C, D)`` as numpy arrays at a parameter set (batched over parameter arrays).

    Parameters
    ----------
    model : Model
    params : mapping or ParameterSet, optional
        Overrides; array values give leading batch axes.
    backend : str
        ``"auto"``, ``"numba"``, ``"python"`` or ``"numpy"``: how the generated
        code is run (:mod:`symveh.numeric.state_space_kernels`; the results agree
        to rounding).

    Returns
    -------
    A, B, C, D : numpy.ndarray
        Shapes ``batch + (n, n)``, ``(n, m)``, ``(p, n)``, ``(p, m)``.
    """
    return state_space_arrays(load_generated(model), ParameterSet.of(model, params).si, backend=backend)


def state_space(model: Model, params: Overrides | ParameterSet | None = None) -> control.StateSpace:
    """A :class:`control.StateSpace` with named states, inputs and outputs.

    Examples
    --------
    >>> from symveh import load_model, numeric
    >>> sys = numeric.state_space(load_model("quarter_car"), {"m_s": "500 lb"})
    >>> sys.input_labels
    ['z_r']
    """
    import control

    mod = load_generated(model)
    values = ParameterSet.of(model, params).single("a python-control StateSpace")
    A, B, C, D = state_space_arrays(mod, values)
    return control.ss(A, B, C, D, states=list(mod.STATES), inputs=list(mod.INPUTS),
                      outputs=list(mod.OUTPUTS), name=model.name)


def transfer_function(
    model: Model, input: str, output: str, params: Overrides | ParameterSet | None = None
) -> control.TransferFunction:
    """A :class:`control.TransferFunction` ``output/input`` with named signals."""
    import control

    num, den = tf_coefficients(model, input, output, params)
    return control.tf(num, den, inputs=[input], outputs=[output], name=f"{model.name}:{input}->{output}")
