"""``symveh show``: a derived model as text, LaTeX, Markdown or JSON.

Equations print in dotted notation (``z_s''`` in text, ``\\ddot{z}_{s}`` in
LaTeX) through :mod:`sympy.physics.vector.printing`; in LaTeX and Markdown,
multi-letter names are upright and units typeset as units (:mod:`symveh.typeset`).
The text is laid out for a terminal by :mod:`symveh.text_layout`: long
equations broken between terms, polynomials in descending powers of ``s``,
matrices too wide for a line given entry by entry.  Every equation says whether
it is as the model writes it or rearranged by the derivation.
"""

from __future__ import annotations

import sympy as sp
from sympy.physics.vector.printing import vsprint

from symveh import text_layout as tl
from symveh.derivation import Derivation
from symveh.report_breaks import rows as broken
from symveh.typeset import escape_tex, tex, tex_unit


def _matrices(d: Derivation) -> list[tuple[str, str, sp.Matrix]]:
    lin, ss = d.linear, d.state_space
    internal = [
        ("Kw", "internal-state coupling (M q'' + C q' + K q + Kw w = B0 u + B1 u')", lin.Kw),
        ("E", "rate matrix of the internal states (E w' = Gq q + Gv q' + Gw w + Hu u + Hd u')", lin.E),
        ("Gq", "coordinate matrix of the internal states' equations", lin.Gq),
        ("Gv", "velocity matrix of the internal states' equations", lin.Gv),
        ("Gw", "internal states in their own equations", lin.Gw),
        ("Hu", "input matrix of the internal states' equations", lin.Hu),
        ("Hd", "input-rate matrix of the internal states' equations", lin.Hd),
    ] if lin.n_states else []
    return [
        ("M", "mass matrix", lin.M),
        ("C", "damping matrix", lin.C),
        ("K", "stiffness matrix", lin.K),
        ("B0", "input matrix (M q'' + C q' + K q = B0 u + B1 u')", lin.B0),
        ("B1", "input-rate matrix", lin.B1),
        *internal,
        ("A", "state matrix", ss.A),
        ("B", "state input matrix", ss.B),
        ("C_out", "output matrix C of y = C x + D u", ss.C),
        ("D", "feedthrough matrix", ss.D),
    ]


def _labels(d: Derivation) -> dict[str, tuple[list[str], list[str]]]:
    """Row and column names of each matrix of :func:`_matrices` (entries of a wide matrix are named by them)."""
    m, ss = d.model, d.state_space
    q = [c.name for c in m.coordinates]
    w = [x.name for x in m.states]
    u = [x.name for x in m.inputs]
    x, y = list(ss.states), list(ss.outputs)
    return {"M": (q, q), "C": (q, q), "K": (q, q), "B0": (q, u), "B1": (q, u), "Kw": (q, w), "E": (w, w),
            "Gq": (w, q), "Gv": (w, q), "Gw": (w, w), "Hu": (w, u), "Hd": (w, u), "A": (x, x), "B": (x, u),
            "C_out": (y, x), "D": (y, u)}


#: A characteristic polynomial with more terms in its coefficients than this is described, not printed.
CHARPOLY_MAX_TERMS = 120

#: Where the equations shown come from (printed with them).
AS_WRITTEN = "as written in the model; sympy orders the terms"
REARRANGED = "rearranged by the derivation: expanded, every term on one side, highest derivative first"


def _charpoly_text(d: Derivation, width: int) -> list[str]:
    """The characteristic polynomial det Z(s) in descending powers of s, or why it is not printed."""
    from symveh.transfer_policy import tf_policy

    head = "Characteristic polynomial det(M s^2 + C s + K)" + (" (with the internal states)" if d.linear.n_states else "")
    policy = tf_policy(d.linear)
    if policy.nested_report:  # large: not expanded here (seconds of work, thousands of terms)
        return tl.prose(f"{head}: not expanded for a model this large; `symveh tf {d.model.name} --input IN "
                        "--output OUT --nested` gives it in nested form.", width)
    if not policy.symbolic:
        return tl.prose(f"{head}: not expanded at a numerically solved equilibrium (`symveh tf` gives its coefficients "
                "at a parameter set).", width)
    den = d.transfer.den
    size = sum(len(sp.Add.make_args(c)) for c in den.coeffs())
    if size > CHARPOLY_MAX_TERMS:
        return tl.prose(f"{head}: degree {den.degree()} in s, {size} terms in its coefficients (too long to print; "
                        f"`symveh tf {d.model.name} --input IN --output OUT --nested` gives the nested form).", width)
    lines = tl.equation("det Z(s)", tl.poly_lines(den, width - 13), width=width)
    return [f"{head}, descending powers of s (derived, expanded):", *lines]


def _signals(d: Derivation) -> list[tuple[str, list[tuple[str, str, str]]]]:
    m = d.model
    internal = [("Internal states", [(w.name, w.unit, w.description) for w in m.states])] if m.states else []
    return [
        ("Coordinates", [(q.name, q.unit, q.description) for q in m.coordinates]),
        *internal,
        ("Inputs", [(u.name, u.unit, u.description) for u in m.inputs]),
        ("Outputs", [(y.name, y.unit, f"{y.description}: {vsprint(y.expr)}") for y in m.outputs]),
        ("States", [(n, "", desc) for n, desc in zip(d.state_space.states, d.state_space.state_descriptions)]),
    ]


def _tex_matrix(name: str) -> str:
    """A matrix name in LaTeX: ``Kw`` as ``K_{w}`` (a block of the internal states), ``C_out`` as ``C``."""
    name = name.replace("_out", "")
    return f"{name[0]}_{{{name[1]}}}" if len(name) == 2 and name[1].isalpha() else name


def _lagrange_parts(d: Derivation) -> list[tuple[str, sp.Expr]]:
    m = d.model
    parts = [("T", m.kinetic), ("V", m.potential), ("D", m.dissipation)]
    parts += [(f"Q_{q.name}", f) for q, f in zip(m.coordinates, m.generalized_forces) if f != 0]
    return parts


def _tex_part(name: str) -> str:
    """T, V, D as they are; ``Q_z_s`` as ``Q_{z_{s}}`` (one subscript, the coordinate's own form)."""
    return rf"Q_{{{tex(sp.Symbol(name[2:]))}}}" if name.startswith("Q_") else name


def show_text(d: Derivation, width: int | None = None) -> str:
    """Plain-text report: parameters, both forms and their agreement, matrices, the characteristic polynomial.

    Parameters
    ----------
    d : Derivation
    width : int, optional
        Line width; the terminal's (:func:`symveh.text_layout.line_width`) when omitted.  Long
        equations break between terms, a matrix too wide is given entry by entry; nothing is cut.
    """
    m = d.model
    width = tl.line_width() if width is None else width
    out = [f"{m.name}: {m.title}", "", "Parameters"]
    name_w = max([10, *(len(p.name) for p in m.params)])
    unit_w = max([10, *(len(p.unit) for p in m.params)])
    for p in m.params:
        out.append(f"  {p.name:<{name_w}} = {p.default:<12g} {p.unit:<{unit_w}} {p.constraint:<11} {p.description}")
    for title, rows in _signals(d):
        out += ["", title]
        for n, u, desc in rows:
            out += tl.prose(f"  {n:<18} {u:<8} {desc}", width, indent=" " * 31)
    out += ["", *tl.prose(f"Newton form: the free-body equations ({AS_WRITTEN})", width)]
    for eq in m.newton:
        out += tl.equation(eq.lhs, eq.rhs, width=width, label=f"[{eq.body}]")
    if m.first_order:
        out += ["", *tl.prose(f"First-order equations of the internal states, common to both forms ({AS_WRITTEN})",
                              width)]
        for eq in m.first_order:
            out += tl.equation(eq.lhs, eq.rhs, width=width, label=f"[{eq.element}]")
    out += ["", *tl.prose(f"Lagrange form: T, V, D and the generalized forces Q ({AS_WRITTEN})", width)]
    for name, expr in _lagrange_parts(d):
        out += tl.equation(name, expr, width=width)
    out += ["", *tl.prose(f"Lagrange equations d/dt dT/dq' - dT/dq + dV/dq + dD/dq' - Q = 0 ({REARRANGED})", width)]
    inputs = tuple(u.function for u in m.inputs)
    for q, r in zip(m.coordinates, d.lagrange.residuals):
        out += tl.zero_equation(f"[{q.name}]", r, width=width, inputs=inputs)
    out += ["", *tl.prose(f"Agreement: {d.agreement.describe()}", width), ""]
    point = ", ".join(f"{k} = {v}" for k, v in d.linear.operating_point.items())
    out += tl.prose(f"Linear model about the static equilibrium ({point}); exact: {d.linear.exact}", width)
    if d.linear.numeric_equilibrium:
        from symveh.numeric.loader import load_generated

        rest = load_generated(m).static_equilibrium()
        at = ", ".join(f"{q.name} = {v:.6g}" for q, v in zip((*m.coordinates, *m.states), rest))
        out += tl.prose("  The equilibrium is solved numerically for each parameter set (generated static_equilibrium); "
                        f"at the defaults {at}.", width, indent="  ")
    labels = _labels(d)
    for name, what, matrix in _matrices(d):
        rows, cols = labels.get(name, (None, None))
        out += ["", f"{name} ({what}):", *tl.matrix_lines(name.replace("_out", ""), matrix, rows, cols, width)]
    out += ["", *_charpoly_text(d, width)]
    return "\n".join(out) + "\n"


def show_latex(d: Derivation) -> str:
    """LaTeX fragment (an ``align*`` per section) for a report or a notebook; long equations broken between terms."""
    m = d.model
    out = [f"% {m.name}: {m.title}", r"\begin{tabular}{lllp{0.45\linewidth}}", r"parameter & default & unit & description \\"]
    for p in m.params:
        out.append(rf"${tex(p.symbol)}$ & {p.default:g} & ${tex_unit(p.unit)}$ & {escape_tex(p.description)} \\")
    out += [r"\end{tabular}", "", f"Newton form: the free-body equations ({AS_WRITTEN}):", r"\begin{align*}"]
    out += [rf"{row} \\" for eq in m.newton for row in broken(tex(eq.lhs), eq.rhs)]
    if m.first_order:
        out += [r"\end{align*}", f"First-order equations of the internal states ({AS_WRITTEN}):", r"\begin{align*}"]
        out += [rf"{row} \\" for eq in m.first_order for row in broken(tex(eq.lhs), eq.rhs)]
    out += [r"\end{align*}", f"Lagrange form: T, V, D and the generalized forces ({AS_WRITTEN}):", r"\begin{align*}"]
    out += [rf"{row} \\" for name, expr in _lagrange_parts(d) for row in broken(_tex_part(name), expr)]
    out += [r"\end{align*}", f"Lagrange equations ({REARRANGED}):", r"\begin{align*}"]
    out += [rf"{row} \\" for r in d.lagrange.residuals for row in broken("0", r)]
    out += [r"\end{align*}", f"Agreement: {escape_tex(d.agreement.describe())}", r"\begin{align*}"]
    out += [rf"{_tex_matrix(name)} &= {tex(matrix)} \\" for name, _, matrix in _matrices(d)]
    out.append(r"\end{align*}")
    return "\n".join(out) + "\n"


def show_markdown(d: Derivation) -> str:
    """Markdown with ``$$`` math, for notebooks and issue trackers."""
    m = d.model
    out = [f"# {m.name}: {m.title}", "", "| parameter | default | unit | description |", "|---|---|---|---|"]
    out += [f"| ${tex(p.symbol)}$ | {p.default:g} | ${tex_unit(p.unit)}$ | {p.description} |" for p in m.params]
    for title, rows in _signals(d):
        out += ["", f"**{title}**: " + ", ".join(f"`{n}` ({desc})" for n, _, desc in rows)]
    out += ["", "## Newton form", "", f"The free-body equations ({AS_WRITTEN}).", ""]
    out += [f"$${tex(eq.lhs)} = {tex(eq.rhs)}$$" for eq in m.newton]
    if m.first_order:
        out += ["", "## First-order equations of the internal states", "", f"({AS_WRITTEN})", ""]
        out += [f"$${tex(eq.lhs)} = {tex(eq.rhs)}$$" for eq in m.first_order]
    out += ["", "## Lagrange form", "", f"T, V, D and the generalized forces ({AS_WRITTEN}):", ""]
    out += [f"$${_tex_part(name)} = {tex(expr)}$$" for name, expr in _lagrange_parts(d)]
    out += ["", f"The Lagrange equations ({REARRANGED}):", ""]
    out += [f"$${tex(r)} = 0$$" for r in d.lagrange.residuals]
    out += ["", f"**Agreement**: {d.agreement.describe()}", "", "## Matrices", ""]
    out += [f"$${_tex_matrix(name)} = {tex(matrix)}$$" for name, _, matrix in _matrices(d)]
    return "\n".join(out) + "\n"


def _matrix_json(matrix: sp.Matrix) -> list[list[str]]:
    return [[str(matrix[i, j]) for j in range(matrix.cols)] for i in range(matrix.rows)]


def show_json(d: Derivation) -> dict:
    """Everything ``show`` prints, as JSON-ready data (expressions in sympy syntax)."""
    m, lin, ss = d.model, d.linear, d.state_space
    data = {
        "model": m.name,
        "title": m.title,
        "parameters": [
            {"name": p.name, "default": p.default, "unit": p.unit, "constraint": p.constraint,
             "description": p.description} for p in m.params
        ],
        "coordinates": [{"name": q.name, "unit": q.unit, "description": q.description} for q in m.coordinates],
        "inputs": [{"name": u.name, "unit": u.unit, "description": u.description} for u in m.inputs],
        "outputs": [{"name": y.name, "unit": y.unit, "description": y.description, "expr": str(y.expr)}
                    for y in m.outputs],
        "newton": [{"coordinate": str(eq.coordinate.func), "body": eq.body, "lhs": str(eq.lhs), "rhs": str(eq.rhs)}
                   for eq in m.newton],
        "lagrange": {
            "T": str(m.kinetic), "V": str(m.potential), "D": str(m.dissipation),
            "generalized_forces": [str(f) for f in m.generalized_forces],
            "equations": [str(r) for r in d.lagrange.residuals],
        },
        "agreement": {"agree": d.agreement.agree, "status": d.agreement.status, "detail": d.agreement.describe()},
        "linear": {
            "exact": lin.exact,
            "operating_point": {str(k): str(v) for k, v in lin.operating_point.items()},
            "M": _matrix_json(lin.M), "C": _matrix_json(lin.C), "K": _matrix_json(lin.K),
            "B0": _matrix_json(lin.B0), "B1": _matrix_json(lin.B1),
        },
        "state_space": {
            "states": list(ss.states), "inputs": list(ss.inputs), "outputs": list(ss.outputs),
            "A": _matrix_json(ss.A), "B": _matrix_json(ss.B), "C": _matrix_json(ss.C), "D": _matrix_json(ss.D),
        },
    }
    if m.states:  # keys of their own, so models without internal states keep their JSON unchanged
        data["internal_states"] = [{"name": w.name, "unit": w.unit, "description": w.description} for w in m.states]
        data["first_order"] = [{"state": str(eq.state.func), "element": eq.element, "lhs": str(eq.lhs),
                                "rhs": str(eq.rhs)} for eq in m.first_order]
        data["linear"].update({name: _matrix_json(getattr(lin, name)) for name in ("Kw", "E", "Gq", "Gv", "Gw", "Hu", "Hd")})
    return data
