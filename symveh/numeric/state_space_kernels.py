"""The state-space matrices A, B, C, D from the generated scalar kernels, numpy the reference.

Every generated module carries, beside its vectorized numpy ``state_matrix``,
``state_input_matrix``, ``output_matrix`` and ``feedthrough_matrix``, scalar
kernels of the same expressions that loop over designs
(:mod:`symveh.codegen.scalar_kernels`).  :func:`state_space_arrays` evaluates
the matrices by one of three backends:

- ``"numba"``: the kernels compiled by numba (``pip install 'symveh[fast]'``),
  cached on disk like the nonlinear ones (:mod:`symveh.numeric.compiled`).
  Measured on the full car's A and B (``benchmarks/bench_state_space_small_n.py``):
  on parameters packed once (:func:`pack_parameter_rows`, then
  :func:`packed_state_space`) within 1.2x of symengine's LLVM ``Lambdify``
  from N = 100 to 10,000 designs; from a dict of arrays, packing included,
  1.3 to 1.8x; the numpy functions 2.3 to 11x (each of their ~250 array
  operations has a fixed cost).  The first use in a process
  imports numba and loads the cached kernels (about 0.5 s); a cold cache
  compiles the four kernels of the full car in about 6 s.
- ``"python"``: the same kernels run by the interpreter, on memoryviews (plain
  Python floats).  For one design this beats numpy on 0-d arrays: the full
  car's A, B, C and D in about 50 us against 170 us, with nothing to import or
  compile.
- ``"numpy"``: the vectorized generated functions, the reference.

``"auto"`` (the default) takes ``"python"`` for one design and, for a batch,
numba where :func:`symveh.numeric.compiled.choose_backend` would (installed,
the module a file), numpy otherwise.  The environment variable
``SYMVEH_KERNELS`` overrides ``"auto"``: ``numba`` or ``numpy`` for every
batch size (``numpy`` keeps the reference path everywhere), ``python`` the
interpreter for one design and numpy for a batch (the test suite's setting).
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping

import numpy as np

from symveh.errors import SymvehError
from symveh.numeric import compiled
from symveh.numeric.protocol import GeneratedModule

BACKENDS = ("auto", "numba", "python", "numpy")
#: Matrix letter -> (numpy function, kernel) of the generated module.
FUNCTIONS = {
    "A": ("state_matrix", "state_matrix_kernel"),
    "B": ("state_input_matrix", "state_input_matrix_kernel"),
    "C": ("output_matrix", "output_matrix_kernel"),
    "D": ("feedthrough_matrix", "feedthrough_matrix_kernel"),
}


def choose_state_space_backend(mod: GeneratedModule, designs: int, backend: str = "auto") -> str:
    """The backend (``"numba"``, ``"python"`` or ``"numpy"``) that ``backend`` means for ``designs`` designs.

    See the module notes for the rule of ``"auto"``: the one place it lives.

    Raises
    ------
    SymvehError
        An unknown backend, or ``"numba"`` without numba installed.

    Examples
    --------
    >>> from symveh import load_model
    >>> from symveh.numeric.loader import load_generated
    >>> choose_state_space_backend(load_generated(load_model("smd")), 1, "python")
    'python'
    """
    if backend not in BACKENDS:
        raise SymvehError(f"unknown state-space backend {backend!r}; give one of {', '.join(BACKENDS)}.")
    if backend == "python":
        return backend
    if backend == "auto":
        backend = os.environ.get(compiled.BACKEND_ENV, "auto") or "auto"
        if backend in ("auto", "python") and designs <= 1:
            return "python"
        if backend == "python":  # as for the nonlinear kernels: a batch through numpy, not the interpreter's loop
            return "numpy"
    chosen = compiled.choose_backend(mod, backend)
    return "numpy" if chosen == "python" else chosen  # no numba: numpy's vectorized functions for a batch


def state_space_arrays(mod: GeneratedModule, values: Mapping[str, object], which: str = "ABCD",
                       backend: str = "auto", equilibrium: np.ndarray | None = None) -> tuple[np.ndarray, ...]:
    """The matrices ``which`` (letters of ``"ABCD"``, in that order) of ``mod`` at parameter values ``values``.

    Parameters
    ----------
    mod : GeneratedModule
    values : mapping
        Parameter name -> SI value (a float, or an array: a batch of designs);
        missing names take the module's defaults.
    which : str
        The matrices wanted, e.g. ``"AB"``.
    backend : str
        ``"auto"``, ``"numba"``, ``"python"`` or ``"numpy"`` (see the module notes).
    equilibrium : array_like, optional
        The operating point where it is solved numerically (as the generated
        functions' ``equilibrium=``); solved when omitted.

    Returns
    -------
    tuple of numpy.ndarray
        Each of shape ``batch + (rows, cols)``.

    Examples
    --------
    >>> from symveh import load_model
    >>> from symveh.numeric.loader import load_generated
    >>> A, = state_space_arrays(load_generated(load_model("smd")), {"k": 800.0}, "A", backend="python")
    >>> A.tolist()
    [[0.0, 1.0], [-800.0, -4.0]]
    """
    names = mod.PARAMETERS
    arrays = [values[p] if p in values else mod.DEFAULTS[p] for p in names]
    shape = _batch_shape(arrays)
    designs = math.prod(shape)
    route = choose_state_space_backend(mod, designs, backend)
    if route == "numpy":
        kw = dict(zip(names, arrays))
        if equilibrium is not None:
            kw["equilibrium"] = equilibrium
        if which == "ABCD":
            return tuple(mod.state_space(**kw))
        return tuple(getattr(mod, FUNCTIONS[key][0])(**kw) for key in which)
    point = _point(mod, values, equilibrium, shape, designs)
    out = packed_state_space(mod, _pack(arrays, shape), which, route, point)
    return out if len(shape) == 1 else tuple(a.reshape(shape + a.shape[1:]) for a in out)


def pack_parameter_rows(mod: GeneratedModule, values: Mapping[str, object]) -> tuple[np.ndarray, tuple[int, ...]]:
    """Parameter values (name -> SI float or array; defaults for the missing) as the kernels read them.

    One row per parameter (the state-space kernels loop over designs along the
    rows); :func:`symveh.numeric.compiled.pack_parameters` packs the other way
    round, one row per design, for the nonlinear kernels.

    Returns
    -------
    params : numpy.ndarray, shape (len(PARAMETERS), N)
        One row per parameter in ``PARAMETERS`` order, one column per design.
    shape : tuple of int
        The batch shape the N designs came from.
    """
    arrays = [values[p] if p in values else mod.DEFAULTS[p] for p in mod.PARAMETERS]
    shape = _batch_shape(arrays)
    return _pack(arrays, shape), shape


def _pack(arrays: list, shape: tuple[int, ...]) -> np.ndarray:
    designs = math.prod(shape)
    if shape and all(isinstance(a, np.ndarray) and a.shape == shape for a in arrays):  # stacked in C
        return np.array(arrays, dtype=float).reshape(len(arrays), designs)
    params = np.empty((len(arrays), designs))
    rows = params.reshape((len(arrays),) + shape)
    for k, a in enumerate(arrays):
        rows[k] = a
    return params


def packed_state_space(mod: GeneratedModule, params: np.ndarray, which: str = "ABCD", backend: str = "auto",
                       point: np.ndarray | None = None) -> tuple[np.ndarray, ...]:
    """The matrices ``which`` at packed parameters (:func:`pack_parameter_rows`), each of shape ``(N, rows, cols)``.

    The call :func:`state_space_arrays` makes after packing, for callers that
    evaluate many times at the same packed designs.

    ``backend`` is ``"numba"`` or ``"python"`` (or ``"auto"`` to choose between
    them by :func:`choose_state_space_backend`, numpy then meaning ``"python"``);
    ``point`` is the operating point, ``(n_eq, N)``, where it is solved
    numerically (none is needed where it is in closed form).
    """
    designs = params.shape[1]
    if backend not in ("numba", "python"):
        backend = choose_state_space_backend(mod, designs, backend)
        backend = "python" if backend == "numpy" else backend
    if point is None:
        if mod.OPERATING_POINT != "closed form":
            raise SymvehError(f"model {mod.MODEL!r} is linearized at a numerically solved equilibrium; give "
                              "point= (its coordinates at rest, one row each), or call state_space_arrays, which "
                              "solves it.")
        point = np.empty((0, designs))
    n, m, p = len(mod.STATES), len(mod.INPUTS), len(mod.OUTPUTS)
    sizes = {"A": (n, n), "B": (n, m), "C": (p, n), "D": (p, m)}
    out = []
    for key in which:
        kernel = FUNCTIONS[key][1]
        if backend == "numba":  # every entry written: no zero-filling pass over the memory first
            result = np.empty((designs,) + sizes[key])
            compiled.compiled_kernel(mod, kernel)(params, point, result, True)
        else:  # memoryviews index to plain Python floats, several times faster than numpy scalars
            result = np.zeros((designs,) + sizes[key])
            getattr(mod, kernel)(memoryview(params), memoryview(point), memoryview(result), False)
        out.append(result)
    return tuple(out)


def _batch_shape(arrays: list) -> tuple[int, ...]:
    """The broadcast shape of the parameter values (the common case, equal shapes, without numpy's helper)."""
    shapes, other = set(), False
    for a in arrays:
        if isinstance(a, np.ndarray):
            shapes.add(a.shape)
        elif not isinstance(a, (float, int)):
            other = True
    if not other and len(shapes) <= 1:
        return shapes.pop() if shapes else ()
    return np.broadcast_shapes(*map(np.shape, arrays))


def _point(mod: GeneratedModule, values: dict, equilibrium, shape: tuple, designs: int) -> np.ndarray:
    """The operating point as the kernels read it: one row per coordinate solved at rest, ``(n_eq, designs)``."""
    if mod.OPERATING_POINT == "closed form":
        return np.empty((0, designs))
    q = np.asarray(mod.static_equilibrium(**values) if equilibrium is None else equilibrium, dtype=float)
    q = np.broadcast_to(q, shape + q.shape[-1:]).reshape(designs, q.shape[-1])
    return np.ascontiguousarray(q.T)
