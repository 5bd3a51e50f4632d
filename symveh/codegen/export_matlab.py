"""Export a model for MATLAB and Simulink users: a script building named ``ss`` and ``tf`` objects, or a .mat file.

``symveh export MODEL --lang matlab`` writes ``MODEL_model.m``, a script (not a
function) that sets every parameter as a variable at the top, SI, with its unit
and description in a comment, computes ``A, B, C, D`` and the exact
transfer-function coefficients from them (the same single CSE pass as every
export, :func:`symveh.codegen.export_c.plan`), and builds::

    sys = ss(A, B, C, D, 'StateName', ..., 'InputName', ..., 'OutputName', ...);
    G = tf(num, den, 'InputName', ..., 'OutputName', ...);   % MIMO, num{i, j}/den

Edit a parameter and run the script again for another design.  It needs the
Control System Toolbox in MATLAB, or the control package in Octave
(``pkg load control``; the script loads it when it runs under Octave).

``--lang mat`` writes ``MODEL.mat`` (``scipy.io.savemat``) with the numbers at
the defaults or the values given (``--set``): ``A, B, C, D``, ``den`` (1 x width)
and ``num`` (outputs x inputs x width), the operating point ``equilibrium``
(a column) and ``EquilibriumName``, the names ``StateName``, ``InputName``,
``OutputName`` (cell arrays of char) and their units (``StateUnit``, ...), and
the parameters as structs ``parameters`` (name -> SI value) and
``parameter_units``, so
``load('quarter_car.mat'); sys = ss(A, B, C, D, 'StateName', StateName, ...)``.
The numbers come from the generated module, so a model linearized at a
numerically solved equilibrium (``full_car_nl``) exports too, at its solved
equilibrium.

For such a model, and for one larger than the expanded-form limit
(:mod:`symveh.codegen.export_point`), the script holds numbers instead of
formulas: ``equilibrium`` (the operating point, a column) and ``A, B, C, D``,
``den``, ``num`` as literals at the parameters given, which its header lists
with the equilibrium; it builds the same ``sys`` and ``G``.
"""

from __future__ import annotations

import io

import numpy as np
from sympy.printing.octave import OctaveCodePrinter

from symveh.codegen.export_c import ExportPlan, plan
from symveh.codegen.export_octave import array_lines, matrix_literal
from symveh.codegen.export_point import PointExport
from symveh.derivation import derive
from symveh.model import Model

#: Names the script assigns besides the parameters and the CSE temporaries ``x0, x1, ...``.
SCRIPT_NAMES = ("A", "B", "C", "D", "den", "num", "sys", "G", "StateName", "InputName", "OutputName")


def script_name(model: Model) -> str:
    """The script's file name, ``MODEL_model.m`` (a script name must not be a function's, like ``MODEL_state_space``)."""
    return f"{model.name}_model.m"


def signal_units(model: Model, states: tuple[str, ...]) -> dict[str, tuple[str, ...]]:
    """Units of the linear model's states (coordinates, their rates, internal states), inputs and outputs."""
    state_units = tuple(q.unit for q in model.coordinates) + tuple(f"{q.unit}/s" for q in model.coordinates) \
        + tuple(w.unit for w in model.states)
    if len(state_units) != len(states):  # a state layout this does not know: no unit rather than a wrong one
        state_units = ("",) * len(states)
    return {"StateUnit": state_units, "InputUnit": tuple(u.unit for u in model.inputs),
            "OutputUnit": tuple(y.unit for y in model.outputs)}


def _cell(names) -> str:
    return "{" + "; ".join("'" + n.replace("'", "''") + "'" for n in names) + "}"


def _clashes(p: ExportPlan) -> list[str]:
    return sorted(set(p.params) & set(SCRIPT_NAMES))


def _system_lines(model: Model, states, inputs, outputs) -> list[str]:
    """The script's tail: the signals' names and units, ``sys = ss(...)`` and ``G = tf(...)``."""
    units = signal_units(model, states)
    lines = []
    for kind, names in (("State", states), ("Input", inputs), ("Output", outputs)):
        listed = ", ".join(f"{n} [{u}]" if u else n for n, u in zip(names, units[f"{kind}Unit"]))
        lines.append(f"% {kind}s: {listed}")
    return lines + [
        f"StateName = {_cell(states)};", f"InputName = {_cell(inputs)};", f"OutputName = {_cell(outputs)};",
        "sys = ss(A, B, C, D, 'StateName', StateName, 'InputName', InputName, 'OutputName', OutputName);",
        "% num(i, j, :) is the numerator of output i over input j, den their common denominator.",
        "G = tf(cellfun(@(c) reshape(c, 1, []), num2cell(num, 3), 'UniformOutput', false), "
        f"repmat({{den}}, {len(outputs)}, {len(inputs)}), 'InputName', InputName, 'OutputName', OutputName);"]


_PREAMBLE = ["if exist('OCTAVE_VERSION', 'builtin')", "  pkg load control", "end", ""]


def render_matlab_point(p: PointExport, command: str) -> dict[str, str]:
    """File name -> text of the MATLAB/Octave script holding the linear model at one parameter set, in numbers.

    Examples
    --------
    >>> from symveh import load_model
    >>> from symveh.codegen.export_point import point_export
    >>> text = render_matlab_point(point_export(load_model("full_car_nl")), "symveh export full_car_nl")
    >>> "A = [" in text["full_car_nl_model.m"] and "sys = ss(A, B, C, D" in text["full_car_nl_model.m"]
    True
    """
    model = p.model
    lines = [f"% {line}".rstrip() for line in p.header_lines(command)]
    lines += ["% A script; it needs MATLAB's Control System Toolbox or Octave's control package.", "", *_PREAMBLE]
    arrays = p.arrays()
    arrays["equilibrium"] = arrays["equilibrium"].reshape(-1, 1)
    for name, array in arrays.items():
        lines += matrix_literal(name, array)
    lines.append("")
    lines += _system_lines(model, p.states, p.inputs, p.outputs)
    return {script_name(model): "\n".join(lines) + "\n"}


def render_matlab(model: Model, values: dict[str, float] | None = None) -> dict[str, str]:
    """File name -> text of the MATLAB/Octave script for ``model`` (see the module docstring).

    ``values`` (parameter name -> SI value, default the model's defaults) are the
    values the script assigns to its parameter variables.

    Raises
    ------
    SymvehError
        When a parameter is named like a variable the script assigns (``A``,
        ``sys``, ...), which would overwrite it.

    Examples
    --------
    >>> from symveh import load_model
    >>> text = render_matlab(load_model("smd"))["smd_model.m"]
    >>> print(text.splitlines()[9])
    m = 1.0;    % mass [kg]
    """
    from symveh.errors import SymvehError

    p = plan(derive(model))
    if _clashes(p):
        raise SymvehError(f"model {model.name!r} has parameters named {', '.join(_clashes(p))}, which the MATLAB "
                          "script also assigns; rename them in the model file to export it.")
    printer = OctaveCodePrinter({"inline": True})
    values = {q.name: q.default for q in model.params} | dict(values or {})
    lines = [f"% {model.name}: {model.title}",
             f"% Written by `symveh export {model.name} --lang matlab` from the symbolic derivation.",
             "% A script: edit the parameters below and run it again for another design. It needs MATLAB's",
             "% Control System Toolbox or Octave's control package.", *_PREAMBLE, "% Parameters (SI units)"]
    assigned = {q.name: f"{q.name} = {float(values[q.name])!r};" for q in model.params}
    width = max(len(text) for text in assigned.values())
    lines += [assigned[q.name].ljust(width) + f"  % {q.description} [{q.unit}]" for q in model.params]
    seen: set = set()
    for fn in p.functions:
        lines += ["", f"% {fn.summary}"]
        for lhs, rhs in fn.temporaries:
            if lhs not in seen:  # one CSE pass: a temporary both functions use is computed once
                seen.add(lhs)
                lines.append(f"{lhs} = {printer.doprint(rhs)};")
        for o in fn.outputs:
            lines += array_lines(o, printer)
    lines.append("")
    lines += _system_lines(model, p.states, p.inputs, p.outputs)
    return {script_name(model): "\n".join(lines) + "\n"}


def mat_contents(model: Model, values: dict[str, object] | None = None) -> dict[str, object]:
    """The variables of ``MODEL.mat``: the state space and transfer functions at a parameter set, names, parameters.

    ``values`` overrides the defaults (as for :func:`symveh.codegen.export_point.point_export`);
    ``equilibrium`` holds the operating point the matrices are taken at.
    """
    from symveh.codegen.export_point import point_export

    p = point_export(model, values)
    contents: dict[str, object] = {
        "model": model.name, "A": p.A, "B": p.B, "C": p.C, "D": p.D,
        "den": np.atleast_2d(p.den), "num": p.num,
        "equilibrium": np.array(list(p.point.values())).reshape(-1, 1),
        "EquilibriumName": _cell_array(tuple(p.point)),
        "StateName": _cell_array(p.states), "InputName": _cell_array(p.inputs), "OutputName": _cell_array(p.outputs),
        "parameters": dict(p.values),
        "parameter_units": {q.name: q.unit for q in model.params},
    }
    contents.update({k: _cell_array(v) for k, v in signal_units(model, p.states).items()})
    return contents


def _cell_array(names) -> np.ndarray:
    # An object array of str is what savemat writes as a cell array of char (a column, as MATLAB lists names).
    cells = np.empty((len(names), 1), dtype=object)
    for i, name in enumerate(names):
        cells[i, 0] = name
    return cells


def render_mat(model: Model, values: dict[str, object] | None = None) -> dict[str, bytes]:
    """File name -> bytes of ``MODEL.mat`` (MATLAB 5 format, which MATLAB, Octave and scipy read) at ``values``.

    Examples
    --------
    >>> import io, scipy.io
    >>> from symveh import load_model
    >>> data = scipy.io.loadmat(io.BytesIO(render_mat(load_model("smd"))["smd.mat"]))
    >>> data["A"].shape, str(data["StateName"][0, 0][0])
    ((2, 2), 'x')
    """
    import scipy.io

    buffer = io.BytesIO()
    scipy.io.savemat(buffer, mat_contents(model, values), do_compression=True, oned_as="row")
    return {f"{model.name}.mat": buffer.getvalue()}
