"""Scalar loop kernels of the nonlinear functions and the state space, written into every generated module.

``rhs``, ``rhs_jacobian`` and ``outputs`` are vectorized numpy; each also gets
a kernel (``rhs_kernel``, ``rhs_jacobian_kernel``, ``outputs_kernel``) that
loops over rows and computes one row with plain scalar arithmetic from
``math``::

    rhs_kernel(state, inputs, input_rates, params, out)

``state`` is ``(N, nx)``, ``inputs`` and ``input_rates`` ``(N, nu)``,
``params`` ``(N, len(PARAMETERS))`` (SI, declared order) and ``out`` a
zero-filled ``(N, ...)`` array the kernel writes (only the entries that are
not identically zero).  The four state-space matrices get kernels too
(``state_matrix_kernel``, ``state_input_matrix_kernel``,
``output_matrix_kernel``, ``feedthrough_matrix_kernel``), laid out for
batches of designs::

    state_matrix_kernel(params, equilibrium, out, fill)

with ``params`` parameter-major, ``(len(PARAMETERS), N)`` (packing N designs
this way is row copies: 55 us against 340 us design-major at N = 10,000 for
the full car), ``equilibrium`` the ``(n_eq, N)`` coordinates solved at rest
(no rows where the operating point is in closed form) and ``out`` an
``(N, rows, cols)`` array.  With ``fill`` every entry is written, zeros too,
so ``out`` can come from ``numpy.empty`` (a zero-filled 25 MB array costs a
pass over memory of its own: A and B at N = 10,000); without it only the
entries that are not identically zero (into zeros: the interpreter's case,
where every store costs).  Plain Python runs the kernels (slowly, but for one
design faster than numpy on 0-d arrays); numba compiles them to machine code
without a C compiler (:mod:`symveh.numeric.compiled`).
They reuse the module's one CSE, so they cost no extra symbolic work.
"""

from __future__ import annotations

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

#: The nonlinear functions that get a kernel, and the kernels' names.
KERNELS = {"rhs": "rhs_kernel", "rhs_jacobian": "rhs_jacobian_kernel", "outputs": "outputs_kernel"}
#: The state-space matrices that get a kernel, and the kernels' names.
LINEAR_KERNELS = {"state_matrix": "state_matrix_kernel", "state_input_matrix": "state_input_matrix_kernel",
                  "output_matrix": "output_matrix_kernel", "feedthrough_matrix": "feedthrough_matrix_kernel"}


class ScalarPrinter(PythonCodePrinter):
    """Python scalar code with ``math`` functions; Piecewise as conditional expressions.

    The force laws' own functions (which print themselves for numpy, C,
    Octave and Julia) are printed here by name, so the model layer needs no
    method for this printer.
    """

    printmethod = "_scalarcode"

    def __init__(self) -> None:
        super().__init__({"fully_qualified_modules": True, "allow_unknown_functions": False})

    def _print_OneSidedPower(self, expr) -> str:
        x, n = (self._print(a) for a in expr.args)
        return f"((abs({x}) ** ({n})) if ({x}) > 0 else 0.0)"

    def _print_FialaShape(self, expr) -> str:
        z = self._print(expr.args[0])
        return f"(math.copysign(1.0, {z}) * (1.0 - (1.0 - min(abs({z}), 1.0)) ** 3) * (({z}) != 0))"

    def _print_FialaSlope(self, expr) -> str:
        z = self._print(expr.args[0])
        return f"(3.0 * (1.0 - min(abs({z}), 1.0)) ** 2)"

    def _print_Function(self, expr) -> str:
        # Functions sympy keeps whole but code prints written out (the Fiala force and its slope).
        if hasattr(expr, "explicit"):
            return self._print(expr.explicit())
        return super()._print_Function(expr)


_PRINTER = ScalarPrinter()


def render_kernel(fn, sym, params: list[str], reduced, replacements, needed: set, used: set) -> list[str]:
    """Source lines of the kernel of one nonlinear function ``fn`` (see the module notes).

    Parameters
    ----------
    fn : symveh.codegen.numpy_module.Function
        ``rhs``, ``rhs_jacobian`` or ``outputs``, with its place in the module's CSE (``fn.flat``).
    sym : symveh.derivation symbols
        The plain symbols of the coordinates, rates, internal states and inputs.
    params : list of str
        Parameter names in declared order.
    reduced, replacements
        The module's CSE.
    needed, used : set
        The CSE symbols the function needs, and every symbol it reads.
    """
    (label, start, size), = fn.flat
    name = KERNELS[fn.name]
    lines = ["", "", f"def {name}(state, inputs, input_rates, params, out):",
             f'    """Row by row, {fn.name} of state[i], inputs[i], input_rates[i] and params[i] into out[i].',
             "",
             "    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds the",
             "    parameters in PARAMETERS order, out is zero-filled and only its nonzero entries are written.",
             '    """',
             "    for _i in range(state.shape[0]):"]
    names = {s.name for s in used}
    lines += [f"        {p} = params[_i, {k}]" for k, p in enumerate(params) if p in names]
    rows = [("state", [*sym.q, *sym.qd, *sym.w]), ("inputs", list(sym.u)), ("input_rates", list(sym.ud))]
    for array, symbols in rows:
        lines += [f"        {s.name} = {array}[_i, {k}]" for k, s in enumerate(symbols) if s in used]
    lines += [f"        {lhs.name} = {_PRINTER.doprint(rhs)}" for lhs, rhs in replacements if lhs in needed]
    shape = fn.returns[0][2]
    return lines + _writes(reduced[start:start + size], shape)


def render_linear_kernel(fn, params: list[str], point: list, reduced, replacements, needed: set,
                         used: set) -> list[str]:
    """Source lines of the kernel of one state-space matrix function (see the module notes).

    Parameters
    ----------
    fn : symveh.codegen.numpy_module.Function
        ``state_matrix``, ``state_input_matrix``, ``output_matrix`` or ``feedthrough_matrix``.
    params : list of str
        Parameter names in declared order.
    point : list of sympy.Symbol
        The coordinates solved at rest (the rows of ``equilibrium``); empty where the operating point
        is in closed form.
    reduced, replacements, needed, used
        As for :func:`render_kernel`.
    """
    (label, start, size), = fn.flat
    lines = ["", "", f"def {LINEAR_KERNELS[fn.name]}(params, equilibrium, out, fill):",
             f'    """Design by design, {fn.name} of params[:, i] (and equilibrium[:, i]) into out[i].',
             "",
             "    Plain scalar code (numba compiles it: symveh.numeric.compiled); params holds one row",
             "    per parameter in PARAMETERS order, equilibrium one row per coordinate solved at rest",
             "    (none where the operating point is in closed form); with fill every entry of out is",
             "    written, the zeros too, and without it only the others (out is zero-filled).",
             '    """',
             "    for _i in range(params.shape[1]):"]
    names = {s.name for s in used}
    lines += [f"        {p} = params[{k}, _i]" for k, p in enumerate(params) if p in names]
    lines += [f"        {q.name} = equilibrium[{k}, _i]" for k, q in enumerate(point) if q in used]
    lines += [f"        {lhs.name} = {_PRINTER.doprint(rhs)}" for lhs, rhs in replacements if lhs in needed]
    entries, shape = reduced[start:start + size], fn.returns[0][2]
    zeros = [f"        out[_i, {', '.join(map(str, _unravel(k, shape)))}] = 0.0" for k, e in enumerate(entries) if e == 0]
    body = [line for line in _writes(entries, shape) if line.strip() != "pass"]
    body += ["        if fill:", *("    " + z for z in zeros)] if zeros else []
    return lines + (body or ["        pass"])


def _writes(entries, shape: tuple[int, ...]) -> list[str]:
    """The loop body's writes of the entries that are not identically zero (``pass`` when all are)."""
    lines = []
    for k, e in enumerate(entries):
        if e == 0:
            continue
        index = ", ".join(str(i) for i in _unravel(k, shape))
        lines.append(f"        out[_i, {index}] = {_PRINTER.doprint(sp.sympify(e))}")
    return lines or ["        pass"]


def _unravel(flat: int, shape: tuple[int, ...]) -> tuple[int, ...]:
    out = []
    for n in reversed(shape):
        out.append(flat % n)
        flat //= n
    return tuple(reversed(out))


def no_outputs_kernel() -> list[str]:
    """``outputs_kernel`` of a model that declares no outputs: nothing to write."""
    return ["", "", "def outputs_kernel(state, inputs, input_rates, params, out):",
            '    """The model declares no outputs: out (shape (N, 0)) is left as it is."""', "    return None"]
