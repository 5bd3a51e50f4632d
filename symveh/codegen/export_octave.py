"""Export a model's state space and transfer functions as MATLAB/Octave function files.

Two files, each one function of the parameters in declared order (see
:mod:`symveh.codegen.export_c` for the shared plan and its single CSE pass)::

    [A, B, C, D] = smd_state_space(m, c, k)
    [den, num] = smd_tf_coefficients(m, c, k)

``den`` is a row vector, highest power of ``s`` first; ``num(i, j, :)`` is the
numerator of output ``i`` over input ``j``, zero-padded to ``den``'s length, so
``tf(squeeze(num(i, j, :))', den)`` is one transfer function.

At one parameter set (:mod:`symveh.codegen.export_point`: a model linearized
at a numerically solved equilibrium, or a large one) the functions take no
arguments and return literal matrices, and a third file gives the operating
point::

    [A, B, C, D] = nl_quarter_state_space()
    [den, num] = nl_quarter_tf_coefficients()
    equilibrium = nl_quarter_equilibrium()
"""

from __future__ import annotations

import numpy as np
from sympy.printing.octave import OctaveCodePrinter

from symveh.codegen.export_c import ExportArray, ExportPlan, one_based_index, plan
from symveh.codegen.export_point import PointExport, literal
from symveh.derivation import derive
from symveh.model import Model


def _zeros(shape: tuple[int, ...]) -> str:
    dims = list(shape) if len(shape) > 1 else [1, shape[0]]
    return f"zeros({', '.join(str(n) for n in dims)})"


def array_lines(array: ExportArray, printer: OctaveCodePrinter) -> list[str]:
    """Octave/MATLAB statements filling ``array``: ``zeros`` and its nonzero entries, 1-based."""
    lines = [f"{array.name} = {_zeros(array.shape)};"]
    for k, e in enumerate(array.entries):
        if e != 0:
            sub = one_based_index(k, array.shape) if len(array.shape) > 1 else f"1, {k + 1}"
            lines.append(f"{array.name}({sub}) = {printer.doprint(e)};")
    return lines


def render_octave_files(model: Model, values: dict[str, float] | None = None) -> dict[str, str]:
    """File name -> source of the ``.m`` function files for ``model`` (``values``: listed in the header).

    Examples
    --------
    >>> from symveh import load_model
    >>> sorted(render_octave_files(load_model("smd")))
    ['smd_state_space.m', 'smd_tf_coefficients.m']
    """
    p: ExportPlan = plan(derive(model))
    printer = OctaveCodePrinter({"inline": True})
    files = {}
    for fn in p.functions:
        name = f"{model.name}_{fn.name}"
        outs = ", ".join(o.name for o in fn.outputs)
        lines = [f"function [{outs}] = {name}({', '.join(p.params)})"]
        lines += [f"  % {fn.summary}."] + [f"  % {line}".rstrip() for line in p.header_lines(values)]
        lines += [f"  {lhs} = {printer.doprint(rhs)};" for lhs, rhs in fn.temporaries]
        for o in fn.outputs:
            lines += [f"  {line}" for line in array_lines(o, printer)]
        lines.append("end")
        files[f"{name}.m"] = "\n".join(lines) + "\n"
    return files


def render_octave(model: Model) -> str:
    """All function files in one text, each preceded by a ``%% file: NAME`` line (for printing)."""
    return "\n".join(f"%% file: {name}\n{text}" for name, text in render_octave_files(model).items())


def matrix_literal(name: str, array: np.ndarray) -> list[str]:
    """Statements assigning ``array`` (1-D: a row; 2-D; 3-D: ``zeros`` and one row per nonzero ``(i, j)``) as literals."""
    a = np.asarray(array, dtype=float)
    if a.ndim == 3:
        lines = [f"{name} = {_zeros(a.shape)};"]
        for i, j in np.ndindex(a.shape[:2]):
            if np.any(a[i, j]):
                lines.append(f"{name}({i + 1}, {j + 1}, :) = reshape([{', '.join(map(literal, a[i, j]))}], 1, 1, []);")
        return lines
    a = a.reshape(1, -1) if a.ndim == 1 else a
    if a.size == 0:
        return [f"{name} = {_zeros(a.shape)};"]
    rows = [", ".join(literal(x) for x in row) for row in a]
    if len(rows) == 1:
        return [f"{name} = [{rows[0]}];"]
    return [f"{name} = [", *(f"  {row};" for row in rows), "];"]


#: The functions of an export at one parameter set: name, summary, returned arrays.
POINT_FUNCTIONS = (
    ("state_space", "State space A, B, C, D of x' = A x + B u, y = C x + D u", ("A", "B", "C", "D")),
    ("tf_coefficients", "Transfer-function denominator and numerators, highest power of s first", ("den", "num")),
    ("equilibrium", "The operating point (a column, SI), where the model is linearized", ("equilibrium",)),
)


def render_octave_point(p: PointExport, command: str) -> dict[str, str]:
    """File name -> source of the argument-free ``.m`` function files of an export at one parameter set.

    Examples
    --------
    >>> from symveh import load_model
    >>> from symveh.codegen.export_point import point_export
    >>> sorted(render_octave_point(point_export(load_model("full_car_nl")), "symveh export full_car_nl"))
    ['full_car_nl_equilibrium.m', 'full_car_nl_state_space.m', 'full_car_nl_tf_coefficients.m']
    """
    arrays = p.arrays()
    arrays["equilibrium"] = arrays["equilibrium"].reshape(-1, 1)
    files = {}
    for fn, summary, outs in POINT_FUNCTIONS:
        name = f"{p.model.name}_{fn}"
        lines = [f"function [{', '.join(outs)}] = {name}()", f"  % {summary}, in numbers."]
        lines += [f"  % {line}".rstrip() for line in p.header_lines(command)]
        for out in outs:
            lines += [f"  {line}" for line in matrix_literal(out, arrays[out])]
        lines.append("end")
        files[f"{name}.m"] = "\n".join(lines) + "\n"
    return files
