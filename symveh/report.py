"""The whole derivation of a model, step by step, as LaTeX, Markdown or HTML.

:func:`report` builds one list of blocks (headings, paragraphs, display math,
tables, preformatted text) and renders it in the chosen format:

1. the model: title, description (its free-body sketch), parameters with units
   and descriptions, coordinates, inputs and outputs;
2. free-body forces on each body, as written in the model;
3. the Newton equations, and the first-order equations of internal states;
4. T, V, D and the generalized forces, the Lagrange terms of each coordinate
   and the Lagrange equations; their agreement with the Newton form;
5. the linear model M, C, K, B0, B1 about the static equilibrium;
6. the state space A, B, C, D with its states;
7. transfer functions in compact form over the common denominator (nested
   through a Schur complement beyond 4 degrees of freedom);
8. modes at the default parameters;
9. every check with its result.

Equations are in dotted notation (:func:`sympy.physics.vector.printing.vlatex`).
Multi-letter names are set upright and units as units (:mod:`symveh.typeset`).
LaTeX output is a complete document needing only ``amsmath`` and ``amssymb``;
HTML output is one self-contained page: every formula converted to MathML
(which browsers lay out natively, offline) by ``latex2mathml``, the figures
embedded as PNG data.
"""

from __future__ import annotations

import functools
import html
import re
from dataclasses import dataclass

import sympy as sp

from symveh.derivation import Derivation, derive
from symveh.errors import SymvehError
from symveh.model import Model, t
from symveh.report_breaks import LINE_WIDTH, aligned, equation_rows, matrix_math, poly_rows, width
from symveh.report_breaks import rows as broken
from symveh.transfer_policy import tf_policy
from symveh.typeset import escape_tex, tex, tex_name, tex_unit

#: Formats :func:`report` writes.
FORMATS = ("latex", "markdown", "html")

#: A transfer-function numerator coefficient with more operations than this is
#: printed expanded (``factor`` on half_car_4dof's 16 numerators takes seconds).
FACTOR_MAX_OPS = 40

#: Polynomials with more terms (over all coefficients, expanded) are not typeset:
#: the report names their size and the command that prints them.
PRINT_MAX_TERMS = 150


@dataclass(frozen=True)
class Block:
    """One piece of a report.

    ``kind`` is ``heading`` (``level``, ``text``), ``text`` (``text`` may hold
    inline math ``$...$``), ``math`` (``text`` is one LaTeX display formula),
    ``table`` (``header`` and ``rows``; a cell starting and ending with ``$``
    is math), ``pre`` (verbatim ``text``) or ``figure`` (``text`` its caption,
    ``image`` a base64 PNG; only the HTML renderer draws figures).
    """

    kind: str
    text: str = ""
    level: int = 2
    header: tuple = ()
    rows: tuple = ()
    image: str = ""


def _unit_cell(unit: str) -> str:
    return f"${tex_unit(unit)}$"


def _size(poly: sp.Poly) -> int:
    return sum(len(sp.Add.make_args(c)) for c in poly.coeffs())


def _coefficients(poly: sp.Poly) -> list[tuple[int, sp.Expr]]:
    """``(k, c_k)`` of a polynomial in ``s``, highest power first, each factored when that is cheap."""
    return [(k, _factored(c)) for (k,), c in poly.terms()]


@functools.lru_cache(maxsize=4096)
def _factored(c: sp.Expr) -> sp.Expr:
    """``c`` factored, or its common terms pulled out where factoring is costly.

    Memoized: a numerator is factored once for the one-line attempt and again when it is set out a
    power per line, and models repeat coefficients across pairs (four_wheel's HTML report 6.2 s to 4.7 s).
    """
    return sp.factor(c) if sp.count_ops(c) <= FACTOR_MAX_OPS else sp.factor_terms(c)


def _poly_math(lhs: str, poly: sp.Poly) -> str:
    """``lhs = poly`` in descending powers of ``s``, one power per line when it is too wide for one."""
    return aligned(poly_rows(lhs, _coefficients(poly)))


def _lagrange_steps(d: Derivation) -> list[Block]:
    m = d.model
    T, V, D = m.kinetic, m.potential, m.dissipation
    blocks = []
    for q, Q, residual in zip(m.coordinates, m.generalized_forces, d.lagrange.residuals):
        f = q.function
        dT = sp.diff(T, f.diff(t))
        dq, q_ = tex(f.diff(t)), tex(f)
        steps = [
            (rf"\frac{{\partial T}}{{\partial {dq}}}", dT),
            (rf"\frac{{\mathrm{{d}}}}{{\mathrm{{d}}t}}\frac{{\partial T}}{{\partial {dq}}}", sp.expand(dT.diff(t))),
            (rf"\frac{{\partial T}}{{\partial {q_}}}", sp.expand(sp.diff(T, f))),
            (rf"\frac{{\partial V}}{{\partial {q_}}}", sp.expand(sp.diff(V, f))),
            (rf"\frac{{\partial D}}{{\partial {dq}}}", sp.expand(sp.diff(D, f.diff(t)))),
            (rf"Q_{{{q_}}}", Q),
            ("0", residual),  # the Lagrange equation, its long side on the right so it can break
        ]
        lines = [row for lhs, expr in steps for row in broken(lhs, expr)]
        blocks.append(Block("text", f"Coordinate ${tex(f)}$: "
                            r"$\frac{\mathrm{d}}{\mathrm{d}t}\frac{\partial T}{\partial \dot q} - \frac{\partial T}{\partial q}"
                            r" + \frac{\partial V}{\partial q} + \frac{\partial D}{\partial \dot q} = Q$ gives"))
        blocks.append(Block("math", r"\begin{aligned}" + r" \\ ".join(lines) + r"\end{aligned}"))
    return blocks


def _modes_blocks(model: Model) -> list[Block]:
    from symveh import numeric

    try:
        modes = numeric.modes(model)
    except SymvehError as exc:  # no generated module for a loose model file
        return [Block("text", f"Modes not computed: {exc}")]
    rows = []
    for wn, hz, shape in zip(modes.undamped_wn_rad_s, modes.undamped_wn_hz, modes.mode_shapes):
        rows.append((f"{wn:.6g}", f"{hz:.5g}", ", ".join(f"{v:+.4g}" for v in shape)))
    blocks = [
        Block("text", "Undamped natural frequencies from $\\det(K - \\omega^2 M) = 0$ at the default parameters "
                      f"(mode shapes in the coordinate order {', '.join(modes.coordinates)}, largest component +1):"),
        Block("table", header=("omega_n [rad/s]", "f_n [Hz]", "mode shape"), rows=tuple(rows)),
    ]
    prow = tuple((f"{p.real:+.6g} {p.imag:+.6g}j", f"{wn:.6g}", f"{z:.4g}")
                 for p, wn, z in zip(modes.poles, modes.wn_rad_s, modes.zeta))
    blocks += [Block("text", "Poles (eigenvalues of A) with their natural frequency and damping ratio:"),
               Block("table", header=("pole", "omega [rad/s]", "zeta"), rows=prow)]
    return blocks


def _transfer_blocks(d: Derivation) -> list[Block]:
    m = d.model
    out = [Block("heading", "Transfer functions")]
    policy = tf_policy(d.linear)
    if not policy.symbolic:
        return out + [Block("text", "The linear model sits at a static equilibrium solved numerically for each "
                                    "parameter set, so its transfer functions are given in numbers: print one with "
                                    f"`symveh tf {m.name} --input IN --output OUT --set NAME=VALUE`.")]
    from symveh.transfer import impedance
    from symveh.transfer_policy import EXPANDED_DEFAULT_MAX_CHARS, estimate_determinant, pair_estimate, short_form

    den_size = estimate_determinant(impedance(d.linear)).characters
    if den_size > EXPANDED_DEFAULT_MAX_CHARS:
        # Chosen before anything is expanded: the denominator alone would not fit (symveh.transfer_policy).
        form = short_form(d.linear)
        out.append(Block("text", f"Shown in {form} form: expanded, the denominator alone would be about "
                                 f"{den_size:,} characters (estimated from the impedance matrix), more than the "
                                 f"{EXPANDED_DEFAULT_MAX_CHARS:,} set out in full; `symveh tf {m.name} --input IN "
                                 "--output OUT --expanded` prints one pair expanded."))
        return out + (_nested_blocks(d) if form == "nested" else _compact_blocks(d))
    tf = d.transfer
    if d.linear.n_states:
        out.append(Block("text", r"Exact, by Cramer's rule from the impedance matrix of the coordinates and internal "
                                 r"states $Z(s) = \begin{bmatrix} M s^2 + C s + K & K_w \\ -(G_q + G_v s) & E s - G_w "
                                 r"\end{bmatrix}$, over the common denominator"))
    else:
        out.append(Block("text", r"Exact, from the impedance matrix $Z(s) = M s^2 + C s + K$ by Cramer's rule, over "
                                 r"the common denominator"))
    if _size(tf.den) <= PRINT_MAX_TERMS:
        out.append(Block("math", _poly_math(r"\Delta(s) = \det Z(s)", tf.den)))
    else:
        out.append(Block("text", f"$\\Delta(s) = \\det Z(s)$, of degree {tf.den.degree()} in $s$ with "
                                 f"{_size(tf.den)} terms in its coefficients (too long to typeset)."))
    skipped = []
    for j, u in enumerate(m.inputs):
        for k, y in enumerate(m.outputs):
            size = pair_estimate(d.linear, k, j).characters
            if size > EXPANDED_DEFAULT_MAX_CHARS:  # estimated before the numerator is built
                skipped.append(f"{y.name}/{u.name} (about {size:,} characters)")
                continue
            num = tf.num[(y.name, u.name)]
            if _size(num) > PRINT_MAX_TERMS:
                skipped.append(f"{y.name}/{u.name} ({_size(num)} terms)")
                continue
            out += [Block("math", f) for f in _tf_math(rf"\frac{{{tex_name(y.name)}}}{{{tex_name(u.name)}}}(s)", num)]
    if skipped:
        out.append(Block("text", f"Numerators too long to typeset (more than {PRINT_MAX_TERMS} terms, or an expanded "
                                 f"form estimated beyond {EXPANDED_DEFAULT_MAX_CHARS:,} characters): "
                                 f"{', '.join(skipped)}; print one with `symveh tf {m.name} --input IN --output OUT` "
                                 "(its short form) or with `--expanded`."))
    return out


def _tf_math(lhs: str, num: sp.Poly) -> list[str]:
    """``lhs = N(s) / Delta(s)``; a numerator too wide for one line is set out below, a power per line.

    The numerator is a formula of its own, so its rows align on ``N(s) =``, not on the wider ``lhs``.
    """
    if num.is_zero:
        return [f"{lhs} = 0"]
    numerator = poly_rows("N(s)", _coefficients(num), room=10**6)[0].split("&= ", 1)[1]
    if width(lhs) + width(numerator) + 4 <= LINE_WIDTH:
        return [rf"{lhs} = \frac{{{numerator}}}{{\Delta(s)}}"]
    return [rf"{lhs} = \frac{{N(s)}}{{\Delta(s)}}, \quad \text{{with}}", aligned(poly_rows("N(s)", _coefficients(num)))]


def _nested_blocks(d: Derivation) -> list[Block]:
    """A large model's transfer functions in the nested form of :mod:`symveh.nested` (exact, short)."""
    from symveh.nested import nested_form

    m = d.model
    nf = nested_form(d.linear, m)
    def names(qs):
        return ", ".join(f"${tex(sp.Symbol(q))}$" for q in qs)

    out = [Block("text", rf"Exact, from $Z(s) = M s^2 + C s + K$, in nested form: the coordinates "
                         rf"{names(nf.leaves)} couple only to {names(nf.core)}, so eliminating them gives "
                         r"$\det Z = \prod_j Z_{j j}\, \det S$ with $S = Z_{b b} - \sum_j Z_{b j} Z_{j b} / Z_{j j}$.")]
    def sub(q):
        return tex(sp.Symbol(q))

    def label(name):
        # A leaf ("z_fl") or a twin pair's common or opposed motion ("z_fl+z_fr").
        return "".join(part if part in "+-" else sub(part) for part in re.split(r"([+-])", name))

    out += [Block("math", aligned(broken(rf"Z_{{{label(name)}}}(s)", z))) for name, z in nf.z.items()]
    for a, row in enumerate(nf.core):
        for b, col in enumerate(nf.core):
            if b >= a and nf.S[a, b] != 0:
                out.append(Block("math", aligned(broken(rf"S_{{{sub(row)}\,{sub(col)}}}(s)", nf.S[a, b]))))
    shown = [(u, q) for u in m.roles.road_inputs for q in nf.core if q in {y.name for y in m.outputs}]
    for u, y in shown[:len(nf.core)]:
        out += _named_transfer(nf, u, y, sub)
    out.append(Block("text", f"Any other pair, nested: `symveh tf {m.name} --input IN --output OUT --nested`; "
                             "expanded: the same without `--nested`."))
    return out


def _compact_blocks(d: Derivation) -> list[Block]:
    """One pair in the compact form of :mod:`symveh.compact_tf` (numbered steps), for a model with no short nested form."""
    from symveh.compact_tf import compact_pair, readable

    m = d.model
    u = (m.roles.road_inputs or [m.inputs[0].name])[0]
    y = m.outputs[-1].name
    tf = readable(compact_pair(d.linear, m, y, u))
    out = [Block("text", f"Exact, ${tex_name(y)}/{tex_name(u)}$ as two straight-line programs: the determinants of "
                         "$Z(s)$ and of the bordered matrix by sparse elimination in minimum-degree order, every "
                         f"intermediate a named temporary ({tf.size} operations):")]
    for label, line in (("N(s)", tf.num), (r"\Delta(s)", tf.den)):
        rows = [row for name, expr in line.steps for row in broken(sp.latex(name), expr)]
        out.append(Block("math", aligned([*rows, *broken(label, line.result)])))
    out.append(Block("text", f"Any other pair: `symveh tf {m.name} --input IN --output OUT --compact`."))
    return out


def _named_transfer(nf, u: str, y: str, sub) -> list[Block]:
    """``y/u`` in the named entries of ``S`` and the reduced input ``r~``: every term kept, each line short.

    Written out in the model's parameters the nested form of a 7-DOF car runs to a thousand
    characters in one fraction; in the names ``S_ab`` (listed above) and ``r~_i`` (listed
    here) it is a few lines, and exactly the same function.
    """
    c_t, r_t, direct = nf.parts(u, y)
    n = len(nf.core)

    def s_name(a: int, b: int) -> sp.Expr:
        a, b = min(a, b), max(a, b)  # S is symmetric; the entries above list b >= a
        return sp.Symbol(rf"S_{{{sub(nf.core[a])}\,{sub(nf.core[b])}}}") if nf.S[a, b] != 0 else sp.S.Zero

    S = sp.Matrix(n, n, s_name)
    r = sp.Matrix([sp.Symbol(rf"\tilde r_{{{sub(q)}}}") if r_t[i] != 0 else 0 for i, q in enumerate(nf.core)])
    c = sp.Matrix([[ci if ci.is_number else sp.Symbol(rf"\tilde c_{{{sub(q)}}}") for ci, q in zip(c_t, nf.core)]])
    numerator = sp.expand((c * S.adjugate() * r)[0, 0])
    lhs = rf"\frac{{{tex_name(y)}}}{{{tex_name(u)}}}(s)"
    direct_tex = "" if direct == 0 else r" + d(s)"
    out = [Block("math", rf"{lhs} = \frac{{N(s)}}{{\det S(s)}}{direct_tex}, \quad \text{{with}}"),
           Block("math", aligned(broken("N(s)", numerator))),
           Block("math", aligned(broken(r"\det S(s)", sp.expand(S.det()))))]
    out += [Block("math", aligned(broken(rf"\tilde r_{{{sub(q)}}}(s)", r_t[i]))) for i, q in enumerate(nf.core)
            if r_t[i] != 0]
    out += [Block("math", aligned(broken(rf"\tilde c_{{{sub(q)}}}(s)", ci))) for ci, q in zip(c_t, nf.core)
            if not ci.is_number]
    if direct != 0:
        out.append(Block("math", aligned(broken("d(s)", direct))))
    return out


def _figure_blocks(model: Model) -> list[Block]:
    from symveh.report_figures import report_figures

    try:
        figures = report_figures(model)
    except ImportError:
        return [Block("text", "Figures were left out: matplotlib is not installed (`pip install symveh[plots]`).")]
    except SymvehError as exc:  # no generated module for a loose model file
        return [Block("text", f"Figures were left out: {exc}")]
    return [Block("figure", f.caption, image=f.png_base64) for f in figures]


def build(d: Derivation, *, checks: bool = True, modes: bool = True, transfer: bool = True,
          figures: bool = False) -> list[Block]:
    """The report's blocks for a derived model.

    Parameters
    ----------
    d : Derivation
    checks : bool
        Run every check (:func:`symveh.checks.run_checks`) and list the results.
    modes : bool
        Compute the modes at the default parameters.
    transfer : bool
        Derive and typeset the transfer functions: expanded up to 4 degrees of
        freedom (numerators over :data:`PRINT_MAX_TERMS` terms are only named),
        nested beyond (:mod:`symveh.nested`: the eliminated impedances, S and
        the road-to-body transfer functions of the first road input).
    figures : bool
        Add the figures of :func:`symveh.report_figures.report_figures` (Bode
        plot of the main pair, mode shapes, a bump or step response) in a
        section of their own; without matplotlib the section says they were
        left out.

    Returns
    -------
    list of Block
    """
    m, lin, ss = d.model, d.linear, d.state_space
    out = [Block("heading", f"{m.name}: {m.title}", level=1)]
    if m.description.strip():
        out.append(Block("pre", m.description.strip("\n")))
    out.append(Block("heading", "Parameters"))
    out.append(Block("table", header=("symbol", "default", "unit", "constraint", "description"),
                     rows=tuple((f"${tex(p.symbol)}$", f"{p.default:g}", _unit_cell(p.unit), p.constraint, p.description)
                                for p in m.params)))
    out.append(Block("heading", "Signals"))
    rows = [(f"${tex(q.function)}$", "coordinate", _unit_cell(q.unit), q.description) for q in m.coordinates]
    rows += [(f"${tex(w.function)}$", "internal state", _unit_cell(w.unit), w.description) for w in m.states]
    rows += [(f"${tex(u.function)}$", "input", _unit_cell(u.unit), u.description) for u in m.inputs]
    # An output too long for a table cell is named there and set out as a formula below the table.
    long_outputs = [y for y in m.outputs if width(tex(y.expr)) > TABLE_MATH_WIDTH]
    rows += [(y.name, "output (below)" if y in long_outputs else f"output ${tex(y.expr)}$", _unit_cell(y.unit),
              y.description) for y in m.outputs]
    out.append(Block("table", header=("name", "kind", "unit", "description"), rows=tuple(rows)))
    out += [Block("math", aligned(broken(tex_name(y.name), y.expr))) for y in long_outputs]

    out.append(Block("heading", "Free-body forces"))
    for eq in m.newton:
        forces = sp.Add.make_args(eq.rhs)
        out.append(Block("text", f"On the {eq.body} (coordinate ${tex(eq.coordinate)}$), "
                                 f"{len(forces)} force term(s), from the model's equation (in sympy's term order):"))
        if max(width(tex(f)) for f in forces) <= TABLE_MATH_WIDTH:
            out.append(Block("table", header=("#", "force"), rows=tuple((str(i + 1), f"${tex(f)}$")
                                                                       for i, f in enumerate(forces))))
        else:  # terms too long for a cell: one broken formula each
            out += [Block("math", aligned(broken(f"F_{{{i + 1}}}", f))) for i, f in enumerate(forces)]
    out.append(Block("heading", "Newton equations"))
    out.append(Block("text", "Mass times acceleration equals the sum of the forces, one equation per body:"))
    out += [Block("math", aligned(equation_rows(eq.lhs, eq.rhs))) for eq in m.newton]
    if m.first_order:
        out.append(Block("heading", "First-order equations"))
        out.append(Block("text", "Each internal state follows its own first-order equation, common to the Newton and "
                                 "the Lagrange form (where its force enters as a generalized force):"))
        for eq in m.first_order:
            out.append(Block("text", f"{eq.element}:" if eq.element else "Internal state:"))
            out.append(Block("math", aligned(equation_rows(eq.lhs, eq.rhs))))

    out.append(Block("heading", "Lagrange equations"))
    parts = [("T", m.kinetic), ("V", m.potential), ("D", m.dissipation)]
    out.append(Block("text", "Kinetic energy T, potential energy V and Rayleigh dissipation function D:"))
    out += [Block("math", aligned(broken(name, expr))) for name, expr in parts]
    out += _lagrange_steps(d)

    out.append(Block("heading", "Agreement"))
    lead = {"agree": "", "disagree": "The forms DISAGREE: ", "newton only": "Not cross-checked: "}
    out.append(Block("text", lead[d.agreement.status] + d.agreement.describe()))

    out.append(Block("heading", "Linear model"))
    point = ", ".join(f"${tex(k)} = {tex(v)}$" for k, v in lin.operating_point.items())
    out.append(Block("text", r"About the static equilibrium (" + point + r"), "
                     r"$M \ddot q + C \dot q + K q = B_0 u + B_1 \dot u$ with "
                     f"$q = ({', '.join(tex(q.function) for q in m.coordinates)})$ and "
                     f"$u = ({', '.join(tex(u.function) for u in m.inputs)})$; "
                     f"the linearization is {'exact' if lin.exact else 'approximate'}:"))
    for name, matrix in (("M", lin.M), ("C", lin.C), ("K", lin.K), ("B_0", lin.B0), ("B_1", lin.B1)):
        out += [Block("math", f) for f in matrix_math(name, matrix)]
    if lin.n_states:
        out.append(Block("text", r"The internal states $w = (" + ", ".join(tex(w.function) for w in m.states)
                         + r")$ add $K_w w$ to the left and follow "
                         r"$E \dot w = G_q q + G_v \dot q + G_w w + H_u u + H_d \dot u$ with"))
        for name, matrix in (("K_w", lin.Kw), ("E", lin.E), ("G_q", lin.Gq), ("G_v", lin.Gv), ("G_w", lin.Gw),
                             ("H_u", lin.Hu), ("H_d", lin.Hd)):
            out += [Block("math", f) for f in matrix_math(name, matrix)]

    out.append(Block("heading", "State space"))
    out.append(Block("text", r"$\dot x = A x + B u$, $y = C x + D u$ with the states:"))
    out.append(Block("table", header=("state", "what it is"),
                     rows=tuple((n, desc) for n, desc in zip(ss.states, ss.state_descriptions))))
    out.append(Block("text", f"and the outputs {', '.join(ss.outputs)}:"))
    for name, matrix in (("A", ss.A), ("B", ss.B), ("C", ss.C), ("D", ss.D)):
        out += [Block("math", f) for f in matrix_math(name, matrix)]

    if transfer:
        out += _transfer_blocks(d)
    if modes:
        out.append(Block("heading", "Modes"))
        out += _modes_blocks(m)

    if figures:
        out.append(Block("heading", "Figures"))
        out += _figure_blocks(m)

    if checks:
        from symveh.checks import run_checks

        outcomes = run_checks(m)
        failed = sum(not o.passed for o in outcomes)
        out.append(Block("heading", "Checks"))
        out.append(Block("text", f"{len(outcomes) - failed} of {len(outcomes)} checks pass."))
        out.append(Block("table", header=("check", "result", "what", "detail"),
                         rows=tuple((o.name, "PASS" if o.passed else "FAIL", o.description, o.detail)
                                    for o in outcomes)))
    return out


# ----------------------------------------------------------------------------- renderers


def _split_inline(text: str) -> list[tuple[bool, str]]:
    """``text`` split into (is_math, piece) at ``$`` delimiters."""
    pieces = text.split("$")
    if len(pieces) % 2 == 0:
        raise ValueError(f"unbalanced $ in {text!r}")
    return [(i % 2 == 1, p) for i, p in enumerate(pieces)]


def _tex_text(text: str) -> str:
    return "".join(f"${p}$" if is_math else escape_tex(p) for is_math, p in _split_inline(text))


#: The printed text width (A4, 2 cm margins) in points, and a visible character's width in it (10 pt).
TEXT_WIDTH_PT, CHAR_PT = 483.0, 5.5
#: The narrowest a wrapped table column is made.
MIN_WRAPPED_PT = 80.0
#: Visible characters of the widest formula set inside a table cell (inline math cannot break
#: inside brackets); a longer one is set as a display formula instead.
TABLE_MATH_WIDTH = 40


def _column_spec(header: tuple, rows: tuple) -> str:
    """Column types of a table that fits the text width: short columns ``l``, the widest wrapped in ``p{..}``."""
    cells = [header, *rows]
    natural = [max(width(_tex_text(row[i])) for row in cells) * CHAR_PT for i in range(len(header))]
    room = TEXT_WIDTH_PT - 12.0 * len(header) - 12.0  # \tabcolsep on both sides of every column, and a margin
    wrapped: set[int] = set()
    for i in sorted(range(len(natural)), key=lambda i: -natural[i]):
        # Wrap the widest columns until the rest fit beside them with a useful width each.
        if sum(w for k, w in enumerate(natural) if k not in wrapped) + MIN_WRAPPED_PT * len(wrapped) <= room:
            break
        wrapped.add(i)
    left = room - sum(w for k, w in enumerate(natural) if k not in wrapped)
    share = sum(natural[i] for i in wrapped) or 1.0
    return "".join(f"p{{{max(MIN_WRAPPED_PT, left * natural[i] / share):.0f}pt}}" if i in wrapped else "l"
                   for i in range(len(header)))


def render_latex(blocks: list[Block]) -> str:
    """A complete LaTeX document (``article`` on A4 with 2 cm margins, ``amsmath``, ``amssymb``, ``longtable``).

    Everything is set to fit :data:`TEXT_WIDTH_PT`: formulas are broken by
    :mod:`symveh.report_breaks`, tables wrap their widest columns and break
    across pages, and the model's description is set small.
    """
    out = [r"\documentclass[10pt]{article}", r"\usepackage[a4paper,margin=2cm]{geometry}",
           r"\usepackage{amsmath}", r"\usepackage{amssymb}", r"\usepackage{longtable}",
           r"\setlength{\parindent}{0pt}", r"\setlength{\emergencystretch}{3em}", r"\allowdisplaybreaks",
           r"\begin{document}"]
    for b in blocks:
        if b.kind == "heading":
            cmd = {1: "section*", 2: "subsection*"}.get(b.level, "subsubsection*")
            out.append(rf"\{cmd}{{{_tex_text(b.text)}}}")
        elif b.kind == "text":
            out += [_tex_text(b.text), ""]
        elif b.kind == "math" and b.text.startswith(r"\begin{aligned}") and b.text.endswith(r"\end{aligned}"):
            # align* rather than aligned in equation*: with \allowdisplaybreaks a long one breaks across pages.
            out += [r"\begin{align*}", b.text[len(r"\begin{aligned}"):-len(r"\end{aligned}")], r"\end{align*}"]
        elif b.kind == "math":
            out += [r"\begin{equation*}", b.text, r"\end{equation*}"]
        elif b.kind == "pre":
            # Small type: 110 characters of a model's ASCII sketch fit the line.
            out += [r"{\footnotesize", r"\begin{verbatim}", b.text.replace(r"\end{verbatim}", r"\end {verbatim}"),
                    r"\end{verbatim}", "}"]
        elif b.kind == "table":
            out += [r"\begin{longtable}{" + _column_spec(b.header, b.rows) + "}",
                    " & ".join(_tex_text(h) for h in b.header) + r" \\ \hline \endhead"]
            out += [" & ".join(_tex_text(c) for c in row) + r" \\" for row in b.rows]
            out += [r"\end{longtable}", ""]
    out.append(r"\end{document}")
    return "\n".join(out) + "\n"


def _md_cell(text: str) -> str:
    return text.replace("|", r"\|").replace("\n", " ")


def render_markdown(blocks: list[Block]) -> str:
    """Markdown with ``$...$`` inline and ``$$...$$`` display math."""
    out = []
    for b in blocks:
        if b.kind == "heading":
            out += ["#" * b.level + " " + b.text, ""]
        elif b.kind == "text":
            out += [b.text, ""]
        elif b.kind == "math":
            out += ["$$", b.text, "$$", ""]
        elif b.kind == "pre":
            out += ["```", b.text, "```", ""]
        elif b.kind == "table":
            out.append("| " + " | ".join(_md_cell(h) for h in b.header) + " |")
            out.append("|" + "---|" * len(b.header))
            out += ["| " + " | ".join(_md_cell(c) for c in row) + " |" for row in b.rows]
            out.append("")
    return "\n".join(out)


def _mathml(latex: str, display: str) -> str:
    """One formula as a ``<math>`` element (``display`` is ``inline`` or ``block``)."""
    from latex2mathml.converter import convert

    # latex2mathml lays out align* (not aligned) as a table of aligned columns.
    latex = latex.replace(r"\begin{aligned}", r"\begin{align*}").replace(r"\end{aligned}", r"\end{align*}")
    # It drops the upright style of a one-letter \mathrm{m}, and keeps {\rm m}'s.
    latex = _ONE_LETTER_RM.sub(r"{\\rm \1}", latex)
    # An upright word as one identifier (<mi>track</mi>, upright by default), not one per letter.
    return _UPRIGHT_RUN.sub(lambda m: "<mi>" + "".join(_UPRIGHT_LETTER.findall(m.group(0))) + "</mi>",
                            convert(latex, display=display))


_ONE_LETTER_RM = re.compile(r"\\mathrm\{([A-Za-z])\}")
_UPRIGHT_LETTER = re.compile(r'<mi mathvariant="normal">([^<]+)</mi>')
_UPRIGHT_RUN = re.compile(r'(?:<mi mathvariant="normal">[^<]+</mi>){2,}')


def _html_text(text: str) -> str:
    return "".join(_mathml(p, "inline") if is_math else html.escape(p) for is_math, p in _split_inline(text))


_CSS = ("body{font-family:sans-serif;max-width:70em;margin:auto;padding:1em;line-height:1.4}"
        "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:0.2em 0.5em;text-align:left}"
        ".math{overflow-x:auto;overflow-y:hidden;padding:0.1em 0;margin:0.5em 0}math[display=block]{font-size:110%}"
        "figure{margin:1em 0}figure img{max-width:100%}figcaption{font-size:90%;color:#333}"
        # MathML Core (Chromium) ignores columnalign: aligned rows need it as CSS.
        'mtd[columnalign="left"]{text-align:left}mtd[columnalign="right"]{text-align:right}')


def render_html(blocks: list[Block], title: str = "symveh report") -> str:
    """A standalone HTML page: math as MathML, figures as embedded PNG data, nothing loaded from outside."""
    out = ["<!DOCTYPE html>", '<html lang="en">', "<head>", '<meta charset="utf-8">',
           f"<title>{html.escape(title)}</title>", f"<style>{_CSS}</style>", "</head>", "<body>"]
    for b in blocks:
        if b.kind == "heading":
            out.append(f"<h{b.level}>{html.escape(b.text)}</h{b.level}>")
        elif b.kind == "text":
            out.append(f"<p>{_html_text(b.text)}</p>")
        elif b.kind == "math":
            out.append(f'<div class="math">{_mathml(b.text, "block")}</div>')
        elif b.kind == "pre":
            out.append(f"<pre>{html.escape(b.text)}</pre>")
        elif b.kind == "figure":
            out.append(f'<figure><img alt="{html.escape(b.text)}" src="data:image/png;base64,{b.image}">'
                       f"<figcaption>{_html_text(b.text)}</figcaption></figure>")
        elif b.kind == "table":
            out.append("<table>")
            out.append("<tr>" + "".join(f"<th>{_html_text(h)}</th>" for h in b.header) + "</tr>")
            out += ["<tr>" + "".join(f"<td>{_html_text(c)}</td>" for c in row) + "</tr>" for row in b.rows]
            out.append("</table>")
    out += ["</body>", "</html>"]
    return "\n".join(out) + "\n"


def report(model: Model, fmt: str = "markdown", *, checks: bool = True, modes: bool = True,
           transfer: bool = True) -> str:
    """The whole derivation of ``model`` as one document.

    Parameters
    ----------
    model : Model
    fmt : str
        ``latex``, ``markdown`` or ``html``.
    checks, modes, transfer : bool
        Include the checks' results, the modes (both need the generated
        module) and the transfer functions.  An HTML report also embeds the
        figures (:func:`build` with ``figures=True``).

    Returns
    -------
    str

    Examples
    --------
    >>> from symveh import load_model
    >>> text = report(load_model("smd"), "markdown", checks=False, modes=False)
    >>> "## Newton equations" in text
    True
    """
    if fmt not in FORMATS:
        raise SymvehError(f"report format {fmt!r} is unknown; use one of {', '.join(FORMATS)}.")
    blocks = build(derive(model), checks=checks, modes=modes, transfer=transfer, figures=fmt == "html")
    if fmt == "latex":
        return render_latex(blocks)
    if fmt == "html":
        return render_html(blocks, f"{model.name}: {model.title}")
    return render_markdown(blocks)
