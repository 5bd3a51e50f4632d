"""Export a model's state space and transfer functions as C99 (and the plan every export shares).

Every export (C here, :mod:`symveh.codegen.export_octave`,
:mod:`symveh.codegen.export_julia`) writes the same two functions of the
model's parameters, in declared order:

- ``state_space``: the matrices ``A, B, C, D`` of ``x' = A x + B u``,
  ``y = C x + D u``;
- ``tf_coefficients``: the denominator ``det(M s^2 + C s + K)`` (highest power of ``s``
  first) and every output/input numerator zero-padded to its length.

:func:`plan` runs one ``sympy.cse`` over all of their expressions; each
function then emits only the subexpressions it needs, printed with sympy's
own code printer for the language.

The C export is one self-contained file: ``#include <math.h>``, the
dimensions as macros, and two functions writing row-major arrays the caller
allocates::

    void smd_state_space(double m, double c, double k, double *A, double *B, double *C, double *D);
    void smd_tf_coefficients(double m, double c, double k, double *den, double *num);

``num`` is indexed ``num[(output * N_INPUTS + input) * TF_WIDTH + power_index]``.

At one parameter set (:mod:`symveh.codegen.export_point`: a model linearized
at a numerically solved equilibrium, or a large one) the functions take no
parameters and copy literal arrays, and ``MODEL_equilibrium(double *q)``
gives the operating point (``MODEL_N_EQUILIBRIUM`` values).
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import sympy as sp
from sympy.printing.c import C99CodePrinter

from symveh.codegen.export_point import PointExport, literal
from symveh.derivation import Derivation, derive
from symveh.model import Model


@dataclass(frozen=True)
class ExportArray:
    """One array a function fills: its name, shape and entries (row-major)."""

    name: str
    shape: tuple[int, ...]
    entries: tuple[sp.Expr, ...]


@dataclass(frozen=True)
class ExportFunction:
    """One exported function: its short name, summary, outputs and the CSE temporaries it needs (in order)."""

    name: str
    summary: str
    outputs: tuple[ExportArray, ...]
    temporaries: tuple[tuple[sp.Symbol, sp.Expr], ...]


@dataclass(frozen=True)
class ExportPlan:
    """Everything a language printer needs: the model's signals, parameters and functions after one CSE.

    Attributes
    ----------
    model : Model
    params : tuple of str
        Parameter names, in the argument order of every function.
    states, inputs, outputs : tuple of str
    width : int
        Length of the denominator's coefficient vector (degree + 1).
    functions : tuple of ExportFunction
    """

    model: Model
    params: tuple[str, ...]
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    width: int
    functions: tuple[ExportFunction, ...]

    def header_lines(self, values: dict[str, float] | None = None) -> list[str]:
        """Comment lines (without the comment marker) describing the exported functions.

        ``values`` (name -> SI value) are listed beside the defaults where they differ (``--set``).
        """
        m = self.model
        lines = [f"{m.name}: {m.title}", "Written by `symveh export` from the symbolic derivation; do not edit by hand.",
                 "", "Arguments of every function, in order (SI units):"]
        for p in m.params:
            value = (values or {}).get(p.name, p.default)
            given = f"; value given {float(value)!r}" if float(value) != float(p.default) else ""
            lines.append(f"  {p.name} [{p.unit}]: {p.description} (default {p.default!r}{given})")
        lines += ["", f"states  ({len(self.states)}): {', '.join(self.states)}",
                  f"inputs  ({len(self.inputs)}): {', '.join(self.inputs)}",
                  f"outputs ({len(self.outputs)}): {', '.join(self.outputs)}",
                  f"transfer functions: denominator and numerators of length {self.width}, highest power of s first"]
        return lines


def _needed(exprs, replacements) -> list[tuple[sp.Symbol, sp.Expr]]:
    names = {lhs for lhs, _ in replacements}
    depends = {lhs: rhs.free_symbols & names for lhs, rhs in replacements}
    stack = [x for e in exprs for x in e.free_symbols if x in names]
    needed: set = set()
    while stack:
        x = stack.pop()
        if x not in needed:
            needed.add(x)
            stack.extend(depends[x])
    return [(lhs, rhs) for lhs, rhs in replacements if lhs in needed]


def one_based_index(flat: int, shape: tuple[int, ...]) -> str:
    """1-based subscripts (Octave, Julia) of a row-major flat index, e.g. ``"2, 3"``."""
    subs = []
    for size in reversed(shape):
        subs.append(flat % size + 1)
        flat //= size
    return ", ".join(str(i) for i in reversed(subs))


#: Plans per derivation: every language's export of a model shares one (a plan holds no parameter
#: values, which only its header lists), and its CSE is most of an export's cost: half_car_interconnected
#: in all four languages in one process takes 3.3 s of CPU with one plan, 7.2 s with one per language.
_PLANS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def plan(d: Derivation) -> ExportPlan:
    """The export plan of a derived model: one CSE over the state space and all transfer-function coefficients.

    Computed once per derivation (derivations are cached per model) and shared by every language.
    """
    cached = _PLANS.get(d)
    if cached is None:
        cached = _PLANS[d] = _plan(d)
    return cached


def _plan(d: Derivation) -> ExportPlan:
    model, ss, tf = d.model, d.state_space, d.transfer
    den = tf.den.all_coeffs()
    width = len(den)
    num = []
    for y in model.outputs:
        for u in model.inputs:
            coeffs = tf.num[(y.name, u.name)].all_coeffs()
            num += [sp.S.Zero] * (width - len(coeffs)) + coeffs
    groups = [
        ("state_space", "State space A, B, C, D of x' = A x + B u, y = C x + D u",
         [("A", ss.A.shape, list(ss.A)), ("B", ss.B.shape, list(ss.B)), ("C", ss.C.shape, list(ss.C)),
          ("D", ss.D.shape, list(ss.D))]),
        ("tf_coefficients", "Transfer-function denominator and numerators, highest power of s first",
         [("den", (width,), den), ("num", (len(model.outputs), len(model.inputs), width), num)]),
    ]
    flat = [sp.sympify(e) for _, _, outs in groups for _, _, entries in outs for e in entries]
    replacements, reduced = sp.cse(flat, symbols=sp.numbered_symbols("x"), order="canonical")
    functions, pos = [], 0
    for name, summary, outs in groups:
        outputs = []
        for oname, shape, entries in outs:
            outputs.append(ExportArray(oname, tuple(shape), tuple(reduced[pos:pos + len(entries)])))
            pos += len(entries)
        used = [e for o in outputs for e in o.entries]
        functions.append(ExportFunction(name, summary, tuple(outputs), tuple(_needed(used, replacements))))
    return ExportPlan(model, tuple(p.name for p in model.params), ss.states, ss.inputs, ss.outputs, width,
                      tuple(functions))


def render_c(model: Model, values: dict[str, float] | None = None) -> str:
    """The C99 source of ``model``'s state-space and transfer-function functions (``values``: see ``header_lines``).

    Examples
    --------
    >>> from symveh import load_model
    >>> "void smd_state_space(double m, double c, double k" in render_c(load_model("smd"))
    True
    """
    p = plan(derive(model))
    printer = C99CodePrinter()
    prefix = model.name
    lines = ["/*"] + [f" * {line}".rstrip() for line in p.header_lines(values)] + [" */", "",
             "#include <math.h>", ""]
    macro = prefix.upper()
    lines += [f"#define {macro}_N_STATES {len(p.states)}", f"#define {macro}_N_INPUTS {len(p.inputs)}",
              f"#define {macro}_N_OUTPUTS {len(p.outputs)}", f"#define {macro}_TF_WIDTH {p.width}", ""]
    args = ", ".join(f"double {name}" for name in p.params)
    for fn in p.functions:
        outs = ", ".join(f"double *{o.name}" for o in fn.outputs)
        shapes = "; ".join(f"{o.name}[{' * '.join(map(str, o.shape))}]" for o in fn.outputs)
        lines += [f"/* {fn.summary}; row-major arrays {shapes}. */", f"void {prefix}_{fn.name}({args}, {outs})", "{"]
        lines += [f"    const double {lhs} = {printer.doprint(rhs)};" for lhs, rhs in fn.temporaries]
        for o in fn.outputs:
            for k, e in enumerate(o.entries):
                lines.append(f"    {o.name}[{k}] = {printer.doprint(e)};")
        lines += ["}", ""]
    return "\n".join(lines)


def _c_array(name: str, array) -> list[str]:
    """``static const double NAME[n] = {...};``, row-major, four numbers a line (nothing for an empty array)."""
    flat = [literal(x) for x in array.reshape(-1)]
    if not flat:
        return []
    rows = [", ".join(flat[k:k + 4]) for k in range(0, len(flat), 4)]
    return [f"static const double {name}[{len(flat)}] = {{", *(f"    {r}," for r in rows), "};"]


def render_c_point(p: PointExport, command: str) -> str:
    """The C99 source of an export at one parameter set: literal arrays and argument-free functions copying them.

    Examples
    --------
    >>> from symveh import load_model
    >>> from symveh.codegen.export_point import point_export
    >>> "void full_car_nl_state_space(double *A" in render_c_point(point_export(load_model("full_car_nl")), "")
    True
    """
    prefix, arrays = p.model.name, p.arrays()
    macro = prefix.upper()
    lines = ["/*"] + [f" * {line}".rstrip() for line in p.header_lines(command)] + [" */", "",
             "#include <string.h>", ""]
    lines += [f"#define {macro}_N_STATES {len(p.states)}", f"#define {macro}_N_INPUTS {len(p.inputs)}",
              f"#define {macro}_N_OUTPUTS {len(p.outputs)}", f"#define {macro}_TF_WIDTH {p.width}",
              f"#define {macro}_N_EQUILIBRIUM {len(p.point)}", ""]
    for name, array in arrays.items():
        lines += _c_array(f"{prefix}_{name}_values", array)
    lines.append("")
    for fn, summary, outs in (("equilibrium", "The operating point (SI), where the model is linearized", ("q",)),
                              ("state_space", "State space A, B, C, D of x' = A x + B u, y = C x + D u",
                               ("A", "B", "C", "D")),
                              ("tf_coefficients", "Transfer-function denominator and numerators, highest power "
                               "of s first", ("den", "num"))):
        sources = ("equilibrium",) if fn == "equilibrium" else outs
        shapes = "; ".join(f"{o}[{arrays[s].size}]" for o, s in zip(outs, sources))
        lines += [f"/* {summary}; row-major arrays {shapes}. */",
                  f"void {prefix}_{fn}({', '.join(f'double *{o}' for o in outs)})", "{"]
        lines += [f"    memcpy({o}, {prefix}_{s}_values, sizeof {prefix}_{s}_values);"
                  for o, s in zip(outs, sources) if arrays[s].size]
        lines += ["}", ""]
    return "\n".join(lines)
