"""Transfer-function coefficients of one input/output pair: the only place that looks them up.

The numbers are the exact polynomials of the impedance-matrix route
(``det(M s^2 + C s + K)`` and the bordered determinants) evaluated by the
model's generated ``tf_pair``: not normalized, highest power of s first, the
numerator trimmed to its symbolic degree (``NUM_DEGREE``).
"""

from __future__ import annotations

import numpy as np

from symveh.model import Model
from symveh.numeric.loader import load_generated
from symveh.numeric.parameters import Overrides, ParameterSet


def coefficients(
    model: Model, input: str, output: str, params: Overrides | ParameterSet | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Numerator and denominator coefficients of ``output/input``, batched over parameter arrays.

    Parameters
    ----------
    model : Model
    input, output : str
        An input and an output of the model.
    params : mapping or ParameterSet, optional
        Overrides; array values give leading batch axes.

    Returns
    -------
    num : numpy.ndarray, shape (..., numerator degree + 1)
    den : numpy.ndarray, shape (..., denominator degree + 1)

    Raises
    ------
    SymvehError
        An unknown input, output or parameter, or a bad value.

    Examples
    --------
    >>> from symveh import load_model
    >>> num, den = coefficients(load_model("smd"), "F", "x")
    >>> num.tolist(), den.tolist()
    ([1.0], [1.0, 4.0, 400.0])
    """
    j, k = model.input_index(input), model.output_index(output)
    pset = ParameterSet.of(model, params)
    mod = load_generated(model)
    num, den = mod.tf_pair(output, input, **pset.si)
    num, den = np.asarray(num, dtype=float), np.asarray(den, dtype=float)
    degree = max(mod.NUM_DEGREE[k][j], 0)  # an identically zero numerator is [0.0]
    return num[..., num.shape[-1] - degree - 1:], den


def tf_coefficients(
    model: Model, input: str, output: str, params: Overrides | ParameterSet | None = None
) -> tuple[list[float], list[float]]:
    """Numerator and denominator coefficients of one design as lists (highest power of s first, SI).

    See :func:`coefficients`; the parameters must be single values.
    """
    pset = ParameterSet.of(model, params)
    pset.single(f"the transfer function {output}/{input} as a list")
    num, den = coefficients(model, input, output, pset)
    return [float(x) for x in num], [float(x) for x in den]
