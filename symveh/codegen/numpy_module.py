"""Render one model's plain-numpy module.

Every function takes the model's parameters as named keyword arguments (in
declared order, defaulting to the model's SI defaults) and broadcasts over
arrays of them.  One ``sympy.cse`` pass runs over every expression of the
module; each function then emits just the subexpressions it needs.

Matrices are filled entry by entry into an array allocated once, entry-major
(each entry's batch is contiguous), and returned as a view with the matrix
axes last, ``(..., rows, cols)``.  Zero entries are never written and other
constants broadcast like any entry, which plain ``lambdify`` cannot do: it
builds nested lists and fails with an "inhomogeneous shape" error when a
constant entry meets an array entry.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp
from sympy.printing.numpy import NumPyPrinter

from symveh.codegen import equilibrium, numeric_tf, scalar_kernels, uniform
from symveh.codegen.equilibrium import CLOSED_FORM_DOC, EQUILIBRIUM_DOC
from symveh.derivation import Derivation
from symveh.linear import inverse
from symveh.transfer_policy import tf_policy

_PRINTER = NumPyPrinter({"fully_qualified_modules": True, "allow_unknown_functions": False})


@dataclass
class Function:
    """One generated function: named matrices of expressions, returned in order."""

    name: str
    summary: str
    returns: list[tuple[str, sp.Matrix, tuple[int, ...]]]
    state_args: bool = False
    coordinate_args: bool = False
    extra_doc: str = ""
    takes_point: bool = True  # the ``equilibrium=`` argument every matrix function accepts
    flat: list = field(default_factory=list)


def _param_doc(model) -> list[str]:
    lines = []
    for p in model.params:
        lines.append(f"    {p.name} : float or array_like, default {p.default!r}")
        lines.append(f"        {p.description} [{p.unit}]")
    return lines


def _functions(d: Derivation, expanded: bool) -> list[Function]:
    lin, ss, model, sym = d.linear, d.state_space, d.model, d.symbols
    n = lin.dof
    if expanded:
        tf = d.transfer
        den = tf.den.all_coeffs()
        width = len(den)
        num = sp.zeros(len(model.outputs), len(model.inputs) * width)
        for k, y in enumerate(model.outputs):
            for j, u in enumerate(model.inputs):
                coeffs = tf.num[(y.name, u.name)].all_coeffs()
                coeffs = [0] * (width - len(coeffs)) + coeffs
                for i, c in enumerate(coeffs):
                    num[k, j * width + i] = c

    newton = d.newton
    qdd = (inverse(newton.mass_matrix) * newton.forcing).applyfunc(sym.to_plain)
    first = d.first_order
    wd = (inverse(first.rate_matrix) * first.forcing).applyfunc(sym.to_plain) if sym.w else sp.zeros(0, 1)
    rhs = sp.Matrix([*sym.qd, *qdd, *wd])
    states = sp.Matrix([*sym.q, *sym.qd, *sym.w])
    nu, ny = len(model.inputs), len(model.outputs)

    def one(name, summary, label, matrix, shape=None, **kw):
        return Function(name, summary, [(label, matrix, shape or matrix.shape)], **kw)

    functions = [
        one("mass_matrix", "Mass matrix M of the linear model", "M", lin.M),
        one("damping_matrix", "Damping matrix C of the linear model", "C", lin.C),
        one("stiffness_matrix", "Stiffness matrix K of the linear model", "K", lin.K),
        one("input_matrix", "Input matrix B0 (M q'' + C q' + K q = B0 u + B1 u')", "B0", lin.B0),
        one("input_rate_matrix", "Input-rate matrix B1 (M q'' + C q' + K q = B0 u + B1 u')", "B1", lin.B1),
        one("state_matrix", "State matrix A of x' = A x + B u", "A", ss.A),
        one("state_input_matrix", "Input matrix B of x' = A x + B u", "B", ss.B),
        one("output_matrix", "Output matrix C of y = C x + D u", "C", ss.C),
        one("feedthrough_matrix", "Feedthrough matrix D of y = C x + D u", "D", ss.D),
        Function(
            "state_space",
            "State space A, B, C, D in one call (shared subexpressions computed once)",
            [("A", ss.A, ss.A.shape), ("B", ss.B, ss.B.shape), ("C", ss.C, ss.C.shape), ("D", ss.D, ss.D.shape)],
        ),
        one("rhs", "Nonlinear right-hand side x' = F(x, u, u') with x = [q, q'] (Newton form)" if not sym.w else
            "Nonlinear right-hand side x' = F(x, u, u') with x = [q, q', w] (Newton form and the internal "
            "states' first-order equations)", "xdot", rhs, (2 * n + len(sym.w),), state_args=True),
        one("rhs_jacobian", "Jacobian dF/dx of the nonlinear right-hand side", "jacobian",
            rhs.jacobian(states), state_args=True),
    ]
    # Every module has the same functions (symveh.numeric.GeneratedModule): the internal states'
    # blocks are empty for a model without internal states.
    at = [fn.name for fn in functions].index("input_rate_matrix") + 1
    functions[at:at] = _internal_functions(lin, sym)
    if ny:
        outputs = sp.Matrix([sym.to_plain(y.expr) for y in model.outputs]).xreplace(dict(zip(sym.qdd, qdd)))
        outputs = outputs.xreplace(dict(zip(sym.wd, wd)))
        functions.append(one("outputs", "Outputs y(x, u, u') of the nonlinear model (absolute values, q'' from rhs)",
                             "y", outputs, (ny,), state_args=True))
    if lin.numeric_equilibrium:
        residual = lin.equilibrium_residual
        functions += [
            one("static_residual", "Equations at rest f(q, 0, 0) (zero at the static equilibrium)", "residual",
                residual, (residual.rows,), coordinate_args=True),
            one("static_jacobian", "Jacobian df/dq of the equations at rest", "jacobian",
                residual.jacobian(lin.equilibrium_symbols), coordinate_args=True),
        ]
    else:
        # As the numerically solved one: the coordinates, then the internal states.
        point = sp.Matrix([lin.operating_point.get(v, 0) for v in (*sym.q, *sym.w)])
        functions.append(one("static_equilibrium", "Static equilibrium: the coordinates (then the internal states) "
                             "at rest (closed form)", "coordinates", point, (n + len(sym.w),), takes_point=False))
    if expanded:
        functions += [
            one("tf_den", "Denominator det(M s^2 + C s + K), highest power of s first"
                + (" (Z of the coordinates and internal states, see state_coupling_matrix)" if sym.w else ""), "den",
                sp.Matrix([den]), (width,)),
            one("tf_num", "Numerators of every output/input pair, highest power first, zero-padded to the "
                "denominator's length", "num", num, (ny, nu, width),
                extra_doc="Index as num[..., OUTPUTS.index(y), INPUTS.index(u), :]."),
        ]
    functions += _extended_functions(lin)
    return functions


def _internal_functions(lin, sym) -> list[Function]:
    """The internal states' blocks, one function each, and their values at rest (a model with internal states only)."""
    lead = "M q'' + C q' + K q + Kw w = B0 u + B1 u' and E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'."
    specs = [
        ("state_coupling_matrix", "Coupling Kw of the internal states into the coordinates' equations", "Kw", lin.Kw),
        ("state_rate_matrix", "Rate matrix E of the internal states' first-order equations", "E", lin.E),
        ("state_coordinate_matrix", "Coordinate matrix Gq of the internal states' equations", "Gq", lin.Gq),
        ("state_velocity_matrix", "Velocity matrix Gv of the internal states' equations", "Gv", lin.Gv),
        ("state_self_matrix", "Matrix Gw of the internal states in their own equations", "Gw", lin.Gw),
        ("state_equation_input_matrix", "Input matrix Hu of the internal states' equations", "Hu", lin.Hu),
        ("state_equation_input_rate_matrix", "Input-rate matrix Hd of the internal states' equations", "Hd", lin.Hd),
    ]
    functions = [Function(name, summary, [(label, matrix, matrix.shape)], extra_doc=lead)
                 for name, summary, label, matrix in specs]
    rest = sp.Matrix([lin.operating_point.get(w, 0) for w in sym.w])
    return functions + [Function("internal_states_at_rest", "The internal states at the static equilibrium "
                                 "(the linear model's operating point)", [("w", rest, (len(sym.w),))])]


def _extended_functions(lin) -> list[Function]:
    """The impedance of coordinates and internal states [q; w] as one system, for the numeric transfer functions."""
    x = lin.extended()
    return [
        Function("impedance_matrices", "Matrices of Z(s) = M s^2 + C s + K of the coordinates and internal states "
                 "[q; w]: M = diag(M, 0), C = [[C, 0], [-Gv, E]], K = [[K, Kw], [-Gq, -Gw]]",
                 [("M", x.M, x.M.shape), ("C", x.C, x.C.shape), ("K", x.K, x.K.shape)]),
        Function("impedance_input_matrices", "Input matrices [B0; Hu] and [B1; Hd] of the coordinates and internal "
                 "states [q; w]", [("B0", x.B0, x.B0.shape), ("B1", x.B1, x.B1.shape)]),
        Function("output_maps", "Output maps of y = Cq x + Cv x' + Ca x'' + Du u + Dd u' over x = [q; w] "
                 "(used for the transfer functions)",
                 [("Cq", x.Cq, x.Cq.shape), ("Cv", x.Cv, x.Cv.shape), ("Ca", x.Ca, x.Ca.shape),
                  ("Du", x.Du, x.Du.shape), ("Dd", x.Dd, x.Dd.shape)]),
    ]


def render_module(d: Derivation, expanded_tf: bool | None = None) -> str:
    """Return the source of the generated module for ``d`` (without the file header).

    Parameters
    ----------
    d : Derivation
    expanded_tf : bool, optional
        Generate transfer-function coefficients as expanded expressions (True)
        or by numeric minor expansion (False, see :mod:`symveh.codegen.numeric_tf`).
        Default: as :func:`symveh.transfer_policy.tf_policy` decides (coordinates and internal states count).
    """
    model, sym = d.model, d.symbols
    expanded = tf_policy(d.linear).expanded if expanded_tf is None else expanded_tf
    functions = _functions(d, expanded)
    shapes = {}
    exprs: list[sp.Expr] = []
    for fn in functions:
        for name, matrix, shape in fn.returns:
            shapes[(fn.name, name)] = tuple(shape)
            fn.flat.append((name, len(exprs), len(matrix)))
            exprs.extend(list(matrix))
    replacements, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("_c"), order="canonical")
    replacement_names = [r[0] for r in replacements]
    depends = {lhs: rhs.free_symbols & set(replacement_names) for lhs, rhs in replacements}

    params = [p.name for p in model.params]
    lines = [
        f'"""Generated numeric code for the model {model.name!r}: {model.title}.',
        "",
        "Plain numpy, vectorized over parameter arrays: every argument broadcasts,",
        "and every matrix comes back with its axes last, shape (..., rows, cols).",
        '"""',
        "",
        "import math",
        "",
        "import numpy",
        "",
        f"MODEL = {model.name!r}",
        f"PARAMETERS = {tuple(params)!r}",
        f"UNITS = {dict((p.name, p.unit) for p in model.params)!r}",
        f"DEFAULTS = {dict((p.name, p.default) for p in model.params)!r}",
        f"COORDINATES = {tuple(q.name for q in model.coordinates)!r}",
        f"INPUTS = {tuple(u.name for u in model.inputs)!r}",
        f"OUTPUTS = {tuple(y.name for y in model.outputs)!r}",
        f"INTERNAL_STATES = {tuple(w.name for w in model.states)!r}",
        f"STATES = {d.state_space.states!r}",
        f"NONLINEAR_STATES = {_nonlinear_states(model)!r}",
        # Numeric commands refuse a model whose two forms were not shown to agree (see symveh.numeric.forms).
        f"FORMS = {d.agreement.status!r}",
        f"FORMS_DETAIL = {d.agreement.describe()!r}",
    ]
    if expanded:
        # An identically zero numerator (an input with no effect on an output) has degree -1, not sympy's -oo.
        nums = d.transfer.num
        degree = tuple(tuple(-1 if nums[(y.name, u.name)].is_zero else nums[(y.name, u.name)].degree()
                             for u in model.inputs) for y in model.outputs)
    else:
        consts, num_mask = numeric_tf.constants(d.linear, [p.symbol for p in model.params], len(model.outputs),
                                                len(model.inputs), 2 * d.linear.dof + d.linear.n_states + 1)
        lines += consts
        degree = numeric_tf.degrees(num_mask)
    point = "static equilibrium, solved numerically" if d.linear.numeric_equilibrium else "closed form"
    lines += [f"NUM_DEGREE = {degree!r}", f"OPERATING_POINT = {point!r}", ""]
    signature = ", ".join(f"{p.name}={p.default!r}" for p in model.params)
    eq_symbols = d.linear.equilibrium_symbols
    lines += equilibrium.ERROR_CLASS.splitlines()
    for fn in functions:
        lines += _render_function(fn, model, sym, signature, reduced, replacements, depends, shapes, eq_symbols)
    # Every module has the same functions: those that do not apply to this model say so when called.
    if eq_symbols:
        lines += equilibrium.solver(model, signature, _param_doc(model))
    else:
        lines += uniform.closed_form_stubs(model)
    if not model.outputs:
        lines += uniform.no_outputs_stub(model)
    for fn in functions:
        if fn.name in scalar_kernels.KERNELS:
            needed, used = _needed(fn, reduced, replacements, depends)
            lines += scalar_kernels.render_kernel(fn, sym, params, reduced, replacements, needed, used)
    if not model.outputs:
        lines += scalar_kernels.no_outputs_kernel()
    for fn in functions:
        if fn.name in scalar_kernels.LINEAR_KERNELS:
            needed, used = _needed(fn, reduced, replacements, depends)
            lines += scalar_kernels.render_linear_kernel(fn, params, list(eq_symbols), reduced, replacements, needed,
                                                         used)
    if not expanded:
        lines += numeric_tf.template(bool(model.states)).splitlines()
        lines += numeric_tf.wrappers(model, signature, _param_doc(model), bool(eq_symbols))
    else:
        lines += uniform.expanded_tf_pair(model, signature, _param_doc(model), bool(eq_symbols))
    return "\n".join(lines).rstrip() + "\n"


def _nonlinear_states(model) -> tuple[str, ...]:
    """Names of the nonlinear state [q, q', w]."""
    return (tuple(q.name for q in model.coordinates) + tuple(q.name + "_dot" for q in model.coordinates)
            + tuple(w.name for w in model.states))


def _ufunc_form(expr: sp.Expr) -> tuple[str, list[str]] | None:
    """``(ufunc, operands)`` computing ``expr`` with one numpy ufunc call, or None.

    Writing an entry with ``out=`` saves the temporary and the copy of
    ``entry[k] = a * b`` (measured: 7 % off the full car's A and B at 100,000 sets).
    """
    if isinstance(expr, sp.Mul):
        args = expr.args
        if len(args) == 2 and args[0] == -1:
            return "negative", [_PRINTER.doprint(args[1])]
        return "multiply", [_PRINTER.doprint(sp.Mul(*args[:-1])), _PRINTER.doprint(args[-1])]
    if isinstance(expr, sp.Add):
        return "add", [_PRINTER.doprint(sp.Add(*expr.args[:-1])), _PRINTER.doprint(expr.args[-1])]
    return None


def _render_function(fn, model, sym, signature, reduced, replacements, depends, shapes, eq_symbols=()) -> list[str]:
    """Source lines of one generated function: signature, docstring, arguments, body."""
    needed, used = _needed(fn, reduced, replacements, depends)
    at_equilibrium = not (fn.state_args or fn.coordinate_args) and any(q in used for q in eq_symbols)
    lines = _header(fn, model, signature, eq_symbols, at_equilibrium)
    lines += _arguments(fn, model, sym, eq_symbols, at_equilibrium)
    lines += _body(fn, reduced, replacements, needed, shapes)
    return lines


def _needed(fn, reduced, replacements, depends) -> tuple[set, set]:
    """The CSE symbols ``fn`` needs, and every symbol its expressions read (through them too)."""
    used = set()
    for _, start, size in fn.flat:
        for e in reduced[start:start + size]:
            used |= e.free_symbols
    needed = set()
    stack = [s for s in used if s in depends]
    while stack:
        s = stack.pop()
        if s not in needed:
            needed.add(s)
            stack.extend(depends[s])
    for lhs, rhs in replacements:
        if lhs in needed:
            used |= rhs.free_symbols
    return needed, used


def _header(fn, model, signature, eq_symbols, at_equilibrium) -> list[str]:
    """The ``def`` line and the numpydoc docstring."""
    if fn.state_args:
        args = "state, inputs, input_rates, *, " + signature
    elif fn.coordinate_args:
        args = "coordinates, *, " + signature
    else:
        # Every matrix function takes the operating point, used where it is solved numerically.
        args = "*, " + signature + (", equilibrium=None" if fn.takes_point else "")
    lines = ["", f"def {fn.name}({args}):", f'    """{fn.summary}.', "", "    Parameters", "    ----------"]
    if fn.state_args:
        names = list(_nonlinear_states(model))
        lines += [
            f"    state : array_like, shape (..., {len(names)})",
            f"        [{', '.join(names)}] (SI)",
            f"    inputs : array_like, shape (..., {len(model.inputs)})",
            f"        [{', '.join(u.name + ' [' + u.unit + ']' for u in model.inputs)}]",
            f"    input_rates : array_like, shape (..., {len(model.inputs)})",
            "        time derivatives of the inputs, same order",
        ]
    if fn.coordinate_args:
        lines += [
            f"    coordinates : array_like, shape (..., {len(model.coordinates) + len(model.states)})",
            f"        [{', '.join(q.name for q in (*model.coordinates, *model.states))}] (SI), every rate and input zero",
        ]
    lines += _param_doc(model)
    if fn.takes_point and not (fn.state_args or fn.coordinate_args):
        lines += EQUILIBRIUM_DOC if eq_symbols else CLOSED_FORM_DOC
    lines += ["", "    Returns", "    -------"]
    for name, _, shape in fn.returns:
        lines += [f"    {name} : numpy.ndarray, shape (..., {', '.join(map(str, shape))})"]
    if fn.extra_doc:
        lines += ["", f"    {fn.extra_doc}"]
    if at_equilibrium:
        lines += ["", "    Evaluated at the static equilibrium of the given parameters (see static_equilibrium)."]
    return lines + ['    """']


def _arguments(fn, model, sym, eq_symbols, at_equilibrium) -> list[str]:
    """Arguments as float arrays, state and operating point unpacked, and the batch shape."""
    pnames = [p.name for p in model.params]
    lines = [f"    {p} = numpy.asarray({p}, dtype=float)" for p in pnames]
    batch = list(pnames)
    if fn.state_args:
        lines += ["    state = numpy.asarray(state, dtype=float)", "    inputs = numpy.asarray(inputs, dtype=float)",
                  "    input_rates = numpy.asarray(input_rates, dtype=float)"]
        for i, q in enumerate(sym.q):
            lines.append(f"    {q.name} = state[..., {i}]")
        for i, q in enumerate(sym.qd):
            lines.append(f"    {q.name} = state[..., {len(sym.q) + i}]")
        for i, w in enumerate(sym.w):
            lines.append(f"    {w.name} = state[..., {2 * len(sym.q) + i}]")
        for i, u in enumerate(sym.u):
            lines.append(f"    {u.name} = inputs[..., {i}]")
        for i, u in enumerate(sym.ud):
            lines.append(f"    {u.name} = input_rates[..., {i}]")
        batch += [q.name for q in sym.q] + [q.name for q in sym.qd] + [u.name for u in sym.u] + [u.name for u in sym.ud]
        batch += [w.name for w in sym.w]
    if fn.coordinate_args or at_equilibrium:
        if fn.coordinate_args:
            lines.append("    _q = numpy.asarray(coordinates, dtype=float)")
        else:
            solve = f"static_equilibrium({', '.join(f'{p}={p}' for p in pnames)})"
            lines.append(f"    _q = {solve} if equilibrium is None else numpy.asarray(equilibrium, dtype=float)")
        for i, q in enumerate(eq_symbols):
            lines.append(f"    {q.name} = _q[..., {i}]")
        batch += [q.name for q in eq_symbols]
    lines.append(f"    shape = numpy.broadcast_shapes({', '.join(f'numpy.shape({b})' for b in batch)})")
    return lines


def _body(fn, reduced, replacements, needed, shapes) -> list[str]:
    """The needed subexpressions, then each result allocated once and filled entry by entry."""
    # A subexpression that only one entry reads is computed straight into that entry.
    uses: dict = {}
    consumers = [rhs for lhs, rhs in replacements if lhs in needed]
    consumers += [e for _, start, size in fn.flat for e in reduced[start:start + size]]
    for expr in consumers:
        for symbol in expr.free_symbols & needed:
            uses[symbol] = uses.get(symbol, 0) + 1
    definitions = dict(replacements)
    fused = {e for _, start, size in fn.flat for e in reduced[start:start + size]
             if e in needed and uses.get(e) == 1 and _ufunc_form(definitions[e]) is not None}
    lines = [f"    {lhs.name} = {_PRINTER.doprint(rhs)}" for lhs, rhs in replacements if lhs in needed and lhs not in fused]

    results = []
    for name, start, size in fn.flat:
        shape = shapes[(fn.name, name)]
        var = f"_{name}"
        lines.append(f"    {var} = numpy.zeros(({size},) + shape)")
        for k, e in enumerate(reduced[start:start + size]):
            if e == 0:
                continue
            form = _ufunc_form(definitions[e] if e in fused else e)
            if form is None:
                lines.append(f"    {var}[{k}] = {_PRINTER.doprint(e)}")
            else:
                ufunc, operands = form
                lines.append(f"    numpy.{ufunc}({', '.join(operands)}, out={var}[{k}:{k + 1}])")
        axes = len(shape)
        lines.append(
            f"    {var} = numpy.moveaxis({var}.reshape({shape!r} + shape), "
            f"{tuple(range(axes))!r}, {tuple(range(-axes, 0))!r})"
        )
        results.append(var)
    lines.append(f"    return {', '.join(results)}")
    lines.append("")
    return lines
