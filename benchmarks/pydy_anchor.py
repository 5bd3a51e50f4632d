"""PyDy's Cython right-hand side of the nonlinear full car: the anchor of ``bench_nonlinear.py``.

The equations come from ``tests/kane_full_car_nl.py``: an independent
``sympy.physics.mechanics.KanesMethod`` build of ``full_car_nl`` from frames,
points, a rigid body and four particles, with the road rates as inputs of
their own.  ``pydy.codegen.ode_function_generators.generate_ode_function``
(``generator="cython"``, mass matrix and forcing given, the linear system
solved by numpy at each call, constants and inputs passed as arrays) turns
them into a compiled function ``rhs(x, t, r, p)`` of the state ``x = [q, q']``
(Kane's speeds are the rates), the inputs ``r`` (four road heights, four
active forces, four road rates) and the parameters ``p`` (the model's, in
declared order).

PyDy and Cython are optional (they are not symveh's dependencies)::

    pip install cython pydy

and the Cython generator needs a C compiler (gcc or clang) on the machine.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

INSTALL = "pip install cython pydy  (and a C compiler: the Cython generator builds a C extension)"


def missing() -> str | None:
    """Why the anchor cannot be built here (None when pydy and Cython import)."""
    for name in ("pydy", "Cython"):
        try:
            __import__(name)
        except ImportError:
            return f"{name} is not installed; {INSTALL}"
    return None


def build(model, tmp_dir: str | Path):
    """``(rhs, build_seconds)``: PyDy's Cython ``rhs(x, t, r, p)`` of ``model`` (full_car_nl), and its build time.

    The build time covers the Kane equations, PyDy's C code and the Cython/C compilation.
    """
    import sympy as sp
    from pydy.codegen.ode_function_generators import generate_ode_function
    from sympy.physics.mechanics import dynamicsymbols

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
    from kane_full_car_nl import kane_full_car_nl

    start = time.perf_counter()
    kane, inputs, q = kane_full_car_nl(model, road_rates=True)
    speeds = dynamicsymbols(f"u0:{len(q)}")
    rhs = generate_ode_function(
        kane.forcing, q, speeds, constants=[p.symbol for p in model.params], mass_matrix=kane.mass_matrix,
        coordinate_derivatives=sp.Matrix(speeds), specifieds=inputs, generator="cython",
        constants_arg_type="array", specifieds_arg_type="array", tmp_dir=str(tmp_dir))
    return rhs, time.perf_counter() - start


def pydy_inputs(u: np.ndarray, ud: np.ndarray) -> np.ndarray:
    """PyDy's inputs ``r`` from symveh's ``u`` (roads, then active forces) and ``u'``: the road rates last."""
    return np.concatenate([u, ud[:4]])


def parameters(model) -> np.ndarray:
    """The model's default parameter values in declared order (PyDy's ``p``)."""
    return np.array([p.default for p in model.params], dtype=float)
