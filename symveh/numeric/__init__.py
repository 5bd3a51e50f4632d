"""Numbers from a derived model: parameter sets, generated modules, python-control objects, modes.

Every number here comes from the model's generated code (see
:mod:`symveh.codegen`), loaded by :func:`load_generated` (which satisfies
:class:`GeneratedModule`) and evaluated at a :class:`ParameterSet`: the
model's defaults overridden by name, with units, validated once.

The names load on first use (PEP 562), so importing a light submodule (such
as :mod:`symveh.numeric.forms`) does not import sympy, scipy or python-control.
"""

from __future__ import annotations

import sys
import types
from typing import TYPE_CHECKING

from symveh.lazy_exports import lazy_exports

#: Public name -> the submodule that defines it.
_LAZY = {
    "coefficients": "symveh.numeric.coefficients", "tf_coefficients": "symveh.numeric.coefficients",
    "load_generated": "symveh.numeric.loader", "Modes": "symveh.numeric.modal", "modes": "symveh.numeric.modal",
    "ParameterSet": "symveh.numeric.parameters", "parameter_values": "symveh.numeric.parameters",
    "parse_settings": "symveh.numeric.parameters", "GeneratedModule": "symveh.numeric.protocol",
    "state_space": "symveh.numeric.systems", "state_space_matrices": "symveh.numeric.systems",
    "transfer_function": "symveh.numeric.systems",
}

if TYPE_CHECKING:  # pragma: no cover - for type checkers and editors
    from symveh.numeric.coefficients import coefficients, tf_coefficients
    from symveh.numeric.loader import load_generated
    from symveh.numeric.modal import Modes, modes
    from symveh.numeric.parameters import ParameterSet, parameter_values, parse_settings
    from symveh.numeric.protocol import GeneratedModule
    from symveh.numeric.systems import state_space, state_space_matrices, transfer_function


__getattr__, __dir__ = lazy_exports(globals(), _LAZY)


class _Package(types.ModuleType):
    """This package, whose submodule ``coefficients`` never shadows the function of that name.

    Importing a submodule binds it as an attribute of its package; eagerly, the
    function imported afterwards replaced it.  Loaded lazily, the binding is
    skipped instead, so ``numeric.coefficients`` stays the function.
    """

    def __setattr__(self, name: str, value) -> None:
        if name in _LAZY and isinstance(value, types.ModuleType) and value.__name__ == _LAZY[name]:
            return
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package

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
