"""Export a model's state space and transfer functions as MATLAB/Octave function files.

Two files, each one function of the parameters in declared order (see
:mod:`symveh.codegen.export_c` for the shared plan and its single CSE pass)::

    [A, B, C, D] = smd_state_space(m, c, k)
    [den, num] = smd_tf_coefficients(m, c, k)

``den`` is a row vector, highest power of ``s`` first; ``num(i, j, :)`` is the
numerator of output ``i`` over input ``j``, zero-padded to ``den``'s length, so
``tf(squeeze(num(i, j, :))', den)`` is one transfer function.
"""

from __future__ import annotations

from sympy.printing.octave import OctaveCodePrinter

from symveh.codegen.export_c import ExportArray, ExportPlan, one_based_index, plan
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


def render_octave_files(model: Model) -> dict[str, str]:
    """File name -> source of the ``.m`` function files for ``model``.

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
        lines += [f"  % {fn.summary}."] + [f"  % {line}".rstrip() for line in p.header_lines()]
        lines += [f"  {lhs} = {printer.doprint(rhs)};" for lhs, rhs in fn.temporaries]
        for o in fn.outputs:
            lines += [f"  {line}" for line in array_lines(o, printer)]
        lines.append("end")
        files[f"{name}.m"] = "\n".join(lines) + "\n"
    return files


def render_octave(model: Model) -> str:
    """All function files in one text, each preceded by a ``%% file: NAME`` line (for printing)."""
    return "\n".join(f"%% file: {name}\n{text}" for name, text in render_octave_files(model).items())



