"""symveh: vehicle-dynamics models from symbolic free-body equations to fast numeric code.

The main entry points:

- :class:`ModelSpec` to write a model (with its roles, :mod:`symveh.roles`, and
  internal states), :func:`load_model` to load one;
- :func:`derive` for the Newton and Lagrange forms, the linear model, the
  state space and the exact transfer functions;
- :mod:`symveh.numeric` for the generated modules (one protocol), parameter
  sets, python-control objects and modes;
- :mod:`symveh.analysis` for roads, simulation, frequency responses and ride
  metrics, :mod:`symveh.handling` for the handling model;
- :mod:`symveh.nested` for compact exact transfer functions of large models;
- :mod:`symveh.laws` for nonlinear force laws and :mod:`symveh.equilibrium`
  for a numerically solved static equilibrium and the linear model there;
- :func:`symveh.codegen.generate` for plain-numpy modules.
"""

from typing import TYPE_CHECKING

from symveh.lazy_exports import lazy_exports
from symveh.version import __version__

#: Public name -> the module that defines it.  Imported on first use (PEP 562), so
#: ``import symveh`` (and ``symveh --version`` / ``--help``) does not import sympy.
_LAZY = {
    "Derivation": "symveh.derivation", "derive": "symveh.derivation", "SymvehError": "symveh.errors",
    "load_model": "symveh.loader", "FirstOrderEquation": "symveh.model", "Model": "symveh.model",
    "ModelSpec": "symveh.model", "Output": "symveh.model", "Param": "symveh.model", "Signal": "symveh.model",
    "t": "symveh.model", "Roles": "symveh.roles", "s": "symveh.transfer",
}

if TYPE_CHECKING:  # pragma: no cover - for type checkers and editors
    from symveh.derivation import Derivation, derive
    from symveh.errors import SymvehError
    from symveh.loader import load_model
    from symveh.model import FirstOrderEquation, Model, ModelSpec, Output, Param, Signal, t
    from symveh.roles import Roles
    from symveh.transfer import s


__getattr__, __dir__ = lazy_exports(globals(), _LAZY)

__all__ = [
    "Derivation",
    "FirstOrderEquation",
    "Model",
    "ModelSpec",
    "Output",
    "Param",
    "Roles",
    "Signal",
    "SymvehError",
    "derive",
    "load_model",
    "s",
    "t",
    "__version__",
]
