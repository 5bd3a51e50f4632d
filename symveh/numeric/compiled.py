"""The nonlinear right-hand side, its Jacobian and the outputs as machine code (numba), numpy the fallback.

Every generated module carries, beside the vectorized numpy ``rhs``,
``rhs_jacobian`` and ``outputs``, scalar loop kernels of the same expressions
(:mod:`symveh.codegen.scalar_kernels`).  :func:`nonlinear_kernels` gives one
object with the three functions from either backend:

- ``"numba"``: the kernels compiled by ``numba.njit`` (LLVM, no C compiler on
  the machine; ``pip install 'symveh[fast]'``), cached on disk, so a model
  compiles once per version of its generated file.  numba keeps the cache in
  ``__pycache__`` beside the generated file and, where that folder is not
  writable (an installed package), in the user's cache folder; the
  environment variable ``NUMBA_CACHE_DIR`` sets another.  Measured on the
  nonlinear full car (benchmarks/bench_nonlinear.py): one right-hand side call
  in a few microseconds against about a millisecond for numpy.
- ``"python"``: one design at a time through the same scalar kernels run by
  the interpreter, batches through numpy.  For one state numpy's per-operation
  overhead dominates: one right-hand side call of the nonlinear full car took
  26 us as plain Python against 464 us for numpy (quarter_car_semiactive: 28
  against 307 us), which is what ``solve_ivp`` calls thousands of times.
- ``"numpy"``: the vectorized generated functions, the reference.

``"auto"`` (the default) takes numba where it is installed and the model's
module is a file (a module built in memory would compile again in every
process), ``"python"`` otherwise; the environment variable ``SYMVEH_KERNELS``
(``numba``, ``python`` or ``numpy``) overrides it.  The first use of a model
compiles it: seconds for a small model, about half a minute for the nonlinear
full car.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
import types
import weakref
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from symveh.errors import SymvehError
from symveh.numeric.protocol import GeneratedModule

BACKENDS = ("auto", "numba", "python", "numpy")
#: Environment variable naming the backend ``"auto"`` takes.
BACKEND_ENV = "SYMVEH_KERNELS"

_SIGNATURES = {
    "rhs_kernel": "void(f8[:, ::1], f8[:, ::1], f8[:, ::1], f8[:, ::1], f8[:, ::1])",
    "rhs_jacobian_kernel": "void(f8[:, ::1], f8[:, ::1], f8[:, ::1], f8[:, ::1], f8[:, :, ::1])",
    "outputs_kernel": "void(f8[:, ::1], f8[:, ::1], f8[:, ::1], f8[:, ::1], f8[:, ::1])",
    # The state-space kernels (symveh.numeric.state_space_kernels): params and equilibrium parameter-major.
    **{name: "void(f8[:, ::1], f8[:, ::1], f8[:, :, ::1], b1)" for name in (
        "state_matrix_kernel", "state_input_matrix_kernel", "output_matrix_kernel", "feedthrough_matrix_kernel")},
}
#: Extra numba options by kernel.  The state-space kernels may fuse a multiply and an add into one FMA
#: (fewer roundings, not more): 25 % off the full car's A and B at N = 1,000 (bench_state_space_small_n.py).
_OPTIONS = {name: {"fastmath": {"contract"}} for name in _SIGNATURES if "matrix" in name}
_COMPILED: dict[tuple[int, str], object] = {}
_FILES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # module -> whether it is a file


def numba_available() -> bool:
    """Whether numba can be imported (the ``fast`` extra)."""
    return "numba" in sys.modules or importlib.util.find_spec("numba") is not None


def _on_disk(mod: GeneratedModule) -> bool:
    known = _FILES.get(mod)
    if known is None:  # asked on every call of a kernel route: the file system once per module
        path = getattr(mod, "__file__", None)
        known = _FILES[mod] = bool(path) and Path(path).is_file()
    return known


def choose_backend(mod: GeneratedModule, backend: str = "auto") -> str:
    """The backend ``"numba"``, ``"python"`` or ``"numpy"`` that ``backend`` means for ``mod`` (see the module notes).

    Raises
    ------
    SymvehError
        An unknown backend, or ``"numba"`` without numba installed.
    """
    if backend == "auto":
        backend = os.environ.get(BACKEND_ENV, "auto") or "auto"
    if backend not in BACKENDS:
        raise SymvehError(f"unknown kernel backend {backend!r}; give one of {', '.join(BACKENDS)}.")
    if backend == "auto":
        return "numba" if numba_available() and _on_disk(mod) else "python"
    if backend == "numba" and not numba_available():
        raise SymvehError("the numba backend needs numba; install it with pip install 'symveh[fast]' "
                          "or use backend='python'.")
    return backend


def compiled_kernel(mod: GeneratedModule, name: str) -> Callable[..., None]:
    """The kernel ``name`` of ``mod`` compiled by numba (once per process; loaded from numba's disk cache)."""
    key = (id(mod), name)
    if key not in _COMPILED:
        import numba

        # numba's disk cache re-imports the kernel's module by name when it loads a compiled kernel.
        sys.modules.setdefault(mod.__name__, mod)
        # error_model="numpy": a division by zero gives inf or nan as in the numpy functions, not an exception.
        options = {"error_model": "numpy", "nogil": True, **_OPTIONS.get(name, {})}
        _COMPILED[key] = numba.njit(_SIGNATURES[name], cache=_on_disk(mod), **options)(
            _keyed_by(getattr(mod, name), (_SIGNATURES[name], options)))
    return _COMPILED[key]


def _keyed_by(kernel: Callable[..., None], options: object) -> Callable[..., None]:
    """``kernel`` under a name that carries a digest of its compile options, for numba's disk cache.

    numba keys a cached kernel by its source file's stamp, its bytecode and its signature, not by
    its compile flags: a kernel cached under other options (another symveh's) would keep loading
    as long as the generated file is untouched.  The cache's file names come from the function's
    qualified name, so a digest in it gives each set of options its own entry.
    """
    digest = hashlib.sha256(_canonical(options).encode()).hexdigest()[:10]
    keyed = types.FunctionType(kernel.__code__, kernel.__globals__, kernel.__name__, kernel.__defaults__,
                               kernel.__closure__)
    keyed.__qualname__ = f"{kernel.__qualname__}__{digest}"
    keyed.__module__, keyed.__doc__ = kernel.__module__, kernel.__doc__
    return keyed


def _canonical(value: object) -> str:
    """``repr`` with dict items and set members sorted: the same text in every process (hash seeds aside)."""
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{k!r}: {_canonical(v)}" for k, v in sorted(value.items())) + "}"
    if isinstance(value, set | frozenset):
        return "{" + ", ".join(sorted(map(_canonical, value))) + "}"
    if isinstance(value, tuple | list):
        return "(" + ", ".join(map(_canonical, value)) + ")"
    return repr(value)


def pack_parameters(mod: GeneratedModule, values: Mapping[str, object]) -> np.ndarray:
    """Parameter values (name -> float or array, SI) as one array, shape ``batch + (len(PARAMETERS),)``."""
    arrays = [np.asarray(values[p] if p in values else mod.DEFAULTS[p], dtype=float) for p in mod.PARAMETERS]
    shape = np.broadcast_shapes(*(a.shape for a in arrays))
    return np.stack([np.broadcast_to(a, shape) for a in arrays], axis=-1)


@dataclass(frozen=True)
class NonlinearKernels:
    """``rhs``, ``jacobian`` and ``outputs`` of one model from one backend.

    Each takes ``(state, inputs, input_rates, params)`` with ``params`` from
    :func:`pack_parameters`; the leading axes of all four broadcast (one
    design, or a batch of designs, states or both).

    Attributes
    ----------
    module : GeneratedModule
    backend : str
        ``"numba"``, ``"python"`` or ``"numpy"``.

    Examples
    --------
    >>> from symveh import load_model
    >>> from symveh.numeric.loader import load_generated
    >>> k = nonlinear_kernels(load_generated(load_model("smd")), "numpy")
    >>> p = pack_parameters(k.module, k.module.DEFAULTS)
    >>> k.rhs([0.01, 0.0], [0.0], [0.0], p).round(3).tolist()
    [0.0, -4.0]
    """

    module: GeneratedModule
    backend: str
    _sizes: tuple[int, int, int] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        m = self.module
        object.__setattr__(self, "_sizes", (len(m.NONLINEAR_STATES), len(m.INPUTS), len(m.OUTPUTS)))

    def rhs(self, state, inputs, input_rates, params) -> np.ndarray:
        """``x' = F(x, u, u')``, shape ``(..., nx)``."""
        nx = self._sizes[0]
        return self._call("rhs", "rhs_kernel", (nx,), state, inputs, input_rates, params)

    def jacobian(self, state, inputs, input_rates, params) -> np.ndarray:
        """``dF/dx``, shape ``(..., nx, nx)``."""
        nx = self._sizes[0]
        return self._call("rhs_jacobian", "rhs_jacobian_kernel", (nx, nx), state, inputs, input_rates, params)

    def outputs(self, state, inputs, input_rates, params) -> np.ndarray:
        """The nonlinear outputs ``y(x, u, u')`` (absolute values), shape ``(..., ny)``."""
        return self._call("outputs", "outputs_kernel", (self._sizes[2],), state, inputs, input_rates, params)

    def single(self, params) -> tuple:
        """``(rhs, jacobian, outputs)`` of one design as functions of ``(x, u, u')`` (1-D arrays).

        The parameters are packed once; for numba and python each call is one
        kernel call on a one-row array (what ``solve_ivp`` calls thousands of times).
        """
        if self.backend == "numpy":
            return tuple(lambda x, u, ud, f=f: f(x, u, ud, params) for f in (self.rhs, self.jacobian, self.outputs))
        nx, nu, ny = self._sizes
        p = np.ascontiguousarray(np.asarray(params, dtype=float).reshape(1, -1))

        def bind(name, tail, reference):
            kernel = compiled_kernel(self.module, name) if self.backend == "numba" else getattr(self.module, name)

            def call(x, u, ud):
                out = np.zeros((1,) + tail)
                rows = (np.ascontiguousarray(x, dtype=float).reshape(1, nx),
                        np.ascontiguousarray(u, dtype=float).reshape(1, nu),
                        np.ascontiguousarray(ud, dtype=float).reshape(1, nu))
                try:
                    kernel(*rows, p, out)
                except (ArithmeticError, ValueError):
                    # The interpreter's math raises where numpy gives inf or nan (math.exp overflowing, a root of
                    # a negative number): numpy's answer, which the callers check, keeps the backends alike.
                    return reference(x, u, ud, params)
                return out[0]
            return call

        return (bind("rhs_kernel", (nx,), self.rhs), bind("rhs_jacobian_kernel", (nx, nx), self.jacobian),
                bind("outputs_kernel", (ny,), self.outputs))

    def into(self, name: str):
        """``f(state, inputs, input_rates, params, out)`` writing ``rhs``, ``jacobian`` or ``outputs`` into ``out``.

        Every array is 2-D ``(N, ...)``, C-contiguous and writable (``out`` 3-D for the Jacobian, zero-filled
        by the caller); for numba this is the compiled kernel itself, with no per-call checks; python
        writes a batch through numpy.
        """
        numpy_name, kernel_name = {"rhs": ("rhs", "rhs_kernel"), "jacobian": ("rhs_jacobian", "rhs_jacobian_kernel"),
                                   "outputs": ("outputs", "outputs_kernel")}[name]
        if self.backend == "numba":
            return compiled_kernel(self.module, kernel_name)
        function, names = getattr(self.module, numpy_name), self.module.PARAMETERS

        def write(state, inputs, input_rates, params, out):
            out[...] = function(state, inputs, input_rates, **dict(zip(names, params.T)))
        return write

    def _call(self, numpy_name, kernel_name, tail, state, inputs, input_rates, params) -> np.ndarray:
        mod = self.module
        if self.backend != "numba":  # a batch: numpy's vectorized functions beat the interpreter's loop
            p = np.asarray(params, dtype=float)
            return getattr(mod, numpy_name)(state, inputs, input_rates,
                                            **dict(zip(mod.PARAMETERS, np.moveaxis(p, -1, 0))))
        nx, nu, _ = self._sizes
        arrays = [np.asarray(a, dtype=float) for a in (state, inputs, input_rates, params)]
        widths = (nx, nu, nu, len(mod.PARAMETERS))
        batch = np.broadcast_shapes(*(a.shape[:-1] for a in arrays))
        rows = int(np.prod(batch))
        flat = [_rows(a, batch, w, rows) for a, w in zip(arrays, widths)]
        out = np.zeros((rows,) + tail)
        compiled_kernel(mod, kernel_name)(*flat, out)
        return out.reshape(batch + tail)


def _rows(a: np.ndarray, batch: tuple, width: int, rows: int) -> np.ndarray:
    """``a`` broadcast to ``batch`` as a writable C-contiguous ``(rows, width)`` array (the kernels' one signature)."""
    flat = np.ascontiguousarray(np.broadcast_to(a, batch + (width,)).reshape(rows, width))
    return flat if flat.flags.writeable else flat.copy()


def nonlinear_kernels(mod: GeneratedModule, backend: str = "auto") -> NonlinearKernels:
    """The nonlinear functions of ``mod`` from ``backend`` (``"auto"``, ``"numba"``, ``"python"`` or ``"numpy"``).

    See the module notes for what ``"auto"`` picks; compiling happens on the first call.
    """
    return NonlinearKernels(mod, choose_backend(mod, backend))
