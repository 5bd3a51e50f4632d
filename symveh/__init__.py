"""symveh: vehicle-dynamics models from symbolic free-body equations to fast numeric code.

The main entry points:

- :class:`ModelSpec` to write a model, :func:`load_model` to load one;
- :func:`derive` for the Newton and Lagrange forms, the linear model, the
  state space and the exact transfer functions;
- :mod:`symveh.numeric` for python-control objects and modes;
- :mod:`symveh.nested` for compact exact transfer functions of large models;
- :mod:`symveh.laws` for nonlinear force laws and :mod:`symveh.equilibrium`
  for a numerically solved static equilibrium and the linear model there;
- :func:`symveh.codegen.generate` for plain-numpy modules.
"""

from symveh.derivation import Derivation, derive
from symveh.errors import SymvehError
from symveh.loader import load_model
from symveh.model import Model, ModelSpec, Output, Param, Signal, t
from symveh.transfer import s
from symveh.version import __version__

__all__ = [
    "Derivation",
    "Model",
    "ModelSpec",
    "Output",
    "Param",
    "Signal",
    "SymvehError",
    "derive",
    "load_model",
    "s",
    "t",
    "__version__",
]
