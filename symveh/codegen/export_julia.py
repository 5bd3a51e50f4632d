"""Export a model's state space and transfer functions as a Julia module.

One file defining ``module <Model>`` with two functions of the parameters in
declared order (see :mod:`symveh.codegen.export_c` for the shared plan and its
single CSE pass)::

    A, B, C, D = state_space(m, c, k)
    den, num = tf_coefficients(m, c, k)

``den`` is a vector, highest power of ``s`` first; ``num[i, j, :]`` is the
numerator of output ``i`` over input ``j``, zero-padded to ``den``'s length.

At one parameter set (:mod:`symveh.codegen.export_point`: a model linearized
at a numerically solved equilibrium, or a large one) the functions take no
arguments and return literal matrices, and ``EQUILIBRIUM`` holds the
operating point.
"""

from __future__ import annotations

import numpy as np
from sympy.printing.julia import JuliaCodePrinter

from symveh.codegen.export_c import one_based_index, plan
from symveh.codegen.export_point import PointExport, literal
from symveh.derivation import derive
from symveh.model import Model


def module_name(model: Model) -> str:
    """The Julia module's name: the model name in CamelCase (``quarter_car`` -> ``QuarterCar``)."""
    return "".join(part[:1].upper() + part[1:] for part in model.name.split("_"))


def render_julia(model: Model, values: dict[str, float] | None = None) -> str:
    """The Julia source for ``model`` (``values``: see :meth:`~symveh.codegen.export_c.ExportPlan.header_lines`).

    Examples
    --------
    >>> from symveh import load_model
    >>> "function state_space(m, c, k)" in render_julia(load_model("smd"))
    True
    """
    p = plan(derive(model))
    printer = JuliaCodePrinter({"inline": True})
    lines = [f"# {line}".rstrip() for line in p.header_lines(values)]
    lines += ["", f"module {module_name(model)}", "", "export state_space, tf_coefficients", ""]
    for fn in p.functions:
        lines += [f'"""{fn.summary}."""', f"function {fn.name}({', '.join(p.params)})"]
        lines += [f"    {lhs} = {printer.doprint(rhs)}" for lhs, rhs in fn.temporaries]
        for o in fn.outputs:
            lines.append(f"    {o.name} = zeros({', '.join(str(n) for n in o.shape)})")
            for k, e in enumerate(o.entries):
                if e != 0:
                    lines.append(f"    {o.name}[{one_based_index(k, o.shape)}] = {printer.doprint(e)}")
        lines += [f"    return {', '.join(o.name for o in fn.outputs)}", "end", ""]
    lines += ["end # module", ""]
    return "\n".join(lines)


def julia_literal(array: np.ndarray, indent: str = "    ") -> str:
    """A Julia literal of a 1-D (Vector) or 2-D (Matrix, also with one column) array of doubles."""
    a = np.asarray(array, dtype=float)
    if a.ndim == 1:
        return "[" + ", ".join(map(literal, a)) + "]"
    rows, cols = a.shape
    if a.size == 0:
        return f"zeros({rows}, {cols})"
    if cols == 1:  # [a; b] would be a Vector
        return f"reshape([{', '.join(map(literal, a[:, 0]))}], {rows}, 1)"
    return "[" + f";\n{indent} ".join(" ".join(map(literal, row)) for row in a) + "]"


def render_julia_point(p: PointExport, command: str) -> str:
    """The Julia module of an export at one parameter set: argument-free functions returning literals.

    Examples
    --------
    >>> from symveh import load_model
    >>> from symveh.codegen.export_point import point_export
    >>> "function state_space()" in render_julia_point(point_export(load_model("full_car_nl")), "symveh export")
    True
    """
    arrays = p.arrays()
    lines = [f"# {line}".rstrip() for line in p.header_lines(command)]
    lines += ["", f"module {module_name(p.model)}", "", "export EQUILIBRIUM, state_space, tf_coefficients", "",
              '"""The operating point (SI), where the model is linearized; see the header."""',
              f"const EQUILIBRIUM = {julia_literal(arrays['equilibrium'])}", ""]
    for fn, summary, outs in (("state_space", "State space A, B, C, D of x' = A x + B u, y = C x + D u",
                               ("A", "B", "C", "D")),
                              ("tf_coefficients", "Transfer-function denominator and numerators, highest power "
                               "of s first", ("den", "num"))):
        lines += [f'"""{summary}, in numbers."""', f"function {fn}()"]
        for out in outs:
            a = arrays[out]
            if a.ndim == 3:
                lines.append(f"    {out} = zeros({', '.join(str(n) for n in a.shape)})")
                lines += [f"    {out}[{i + 1}, {j + 1}, :] = {julia_literal(a[i, j])}"
                          for i, j in np.ndindex(a.shape[:2]) if np.any(a[i, j])]
            else:
                lines.append(f"    {out} = {julia_literal(a, ' ' * (len(out) + 7))}")
        lines += [f"    return {', '.join(outs)}", "end", ""]
    lines += ["end # module", ""]
    return "\n".join(lines)
