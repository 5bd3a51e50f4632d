"""Numbers from a derived model: parameter sets, generated modules, python-control objects, modes.

Every number here comes from the model's generated code (see
:mod:`symveh.codegen`), loaded by :func:`load_generated` (which satisfies
:class:`GeneratedModule`) and evaluated at a :class:`ParameterSet`: the
model's defaults overridden by name, with units, validated once.
"""

from symveh.numeric.coefficients import coefficients, tf_coefficients
from symveh.numeric.loader import load_generated
from symveh.numeric.modal import Modes, modes
from symveh.numeric.parameters import ParameterSet, parameter_values, parse_settings
from symveh.numeric.protocol import GeneratedModule
from symveh.numeric.systems import state_space, state_space_matrices, transfer_function

__all__ = [
    "GeneratedModule",
    "Modes",
    "ParameterSet",
    "coefficients",
    "load_generated",
    "modes",
    "parameter_values",
    "parse_settings",
    "state_space",
    "state_space_matrices",
    "tf_coefficients",
    "transfer_function",
]
