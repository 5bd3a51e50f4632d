"""How symveh's objects show themselves in Jupyter: LaTeX for equations and matrices, HTML for tables.

Jupyter calls ``_repr_latex_``, ``_repr_html_`` or ``_repr_markdown_`` on the
last value of a cell; the classes of the derivation, the linear model, the
transfer functions, the modes and the verify verdicts delegate to the
functions here.  Equations carry dotted time derivatives and upright names
(:mod:`symveh.typeset`) and are broken to fit a notebook's width
(:mod:`symveh.report_breaks`), so a long one scrolls nowhere.  Nothing here
imports the classes it renders: it reads their attributes.
"""

from __future__ import annotations

import html
from typing import Any

import numpy as np
import sympy as sp

from symveh.report_breaks import aligned, equation_rows, matrix_math, poly_rows
from symveh.typeset import escape_tex, tex, tex_name

#: Visible characters of a formula on one line of a notebook cell's output.
NOTEBOOK_WIDTH = 90

#: Transfer functions typeset at most by :func:`transfer_latex` (the rest are named).
SHOWN_PAIRS = 4


def _display(formulas: list[str]) -> str:
    """Display math for Jupyter's LaTeX renderer: one ``$$ ... $$`` per formula."""
    return "\n".join(f"$${f}$$" for f in formulas)


def derivation_latex(d: Any) -> str:
    """The Newton equations, one aligned block per body, and the agreement with the Lagrange form."""
    model = d.model
    formulas = [aligned(equation_rows(eq.lhs, eq.rhs, NOTEBOOK_WIDTH)) for eq in model.newton]
    formulas += [aligned(equation_rows(eq.lhs, eq.rhs, NOTEBOOK_WIDTH)) for eq in model.first_order]
    verdict = {"agree": "Newton and Lagrange forms agree", "disagree": "Newton and Lagrange forms DISAGREE",
               "newton only": "Newton form only: not cross-checked"}[d.agreement.status]
    head = rf"\text{{{escape_tex(model.name)}: {escape_tex(model.title)}. {verdict}.}}"
    return _display([head, *formulas])


def linear_latex(lin: Any) -> str:
    """``M q'' + C q' + K q = B_0 u + B_1 u'`` with its matrices."""
    formulas = [r"M \ddot q + C \dot q + K q = B_0 u + B_1 \dot u"]
    for name, matrix in (("M", lin.M), ("C", lin.C), ("K", lin.K), ("B_0", lin.B0), ("B_1", lin.B1)):
        formulas += matrix_math(name, matrix, NOTEBOOK_WIDTH)
    return _display(formulas)


def state_space_latex(ss: Any) -> str:
    """``x' = A x + B u``, ``y = C x + D u`` with its matrices and the state names."""
    states = ", ".join(tex_name(n) for n in ss.states)
    formulas = [rf"\dot x = A x + B u, \quad y = C x + D u, \quad x = ({states})"]
    for name, matrix in (("A", ss.A), ("B", ss.B), ("C", ss.C), ("D", ss.D)):
        formulas += matrix_math(name, matrix, NOTEBOOK_WIDTH)
    return _display(formulas)


def _coefficients(poly: sp.Poly) -> list[tuple[int, sp.Expr]]:
    return [(k, c) for (k,), c in sorted(poly.terms(), reverse=True)]


def transfer_latex(tf: Any) -> str:
    """``Delta(s)`` and the first :data:`SHOWN_PAIRS` transfer functions, each over ``Delta``."""
    formulas = [aligned(poly_rows(r"\Delta(s)", _coefficients(tf.den), NOTEBOOK_WIDTH))]
    pairs = [(u, y) for u in tf.inputs for y in tf.outputs]
    for u, y in pairs[:SHOWN_PAIRS]:
        num = tf.num[(y, u)]
        lhs = rf"\frac{{{tex_name(y)}}}{{{tex_name(u)}}}(s)"
        if num.is_zero:
            formulas.append(f"{lhs} = 0")
            continue
        formulas.append(rf"{lhs} = \frac{{N(s)}}{{\Delta(s)}}, \quad \text{{with}}")
        formulas.append(aligned(poly_rows("N(s)", _coefficients(num), NOTEBOOK_WIDTH)))
    if len(pairs) > SHOWN_PAIRS:
        formulas.append(rf"\text{{and {len(pairs) - SHOWN_PAIRS} more pairs: tf.get(input, output)}}")
    return _display(formulas)


def _noise_free(value: float, scale: float) -> float:
    """``value`` with rounding noise (below 1e-12 of ``scale``) and a negative zero shown as 0."""
    if not np.isfinite(value):
        return float(value)
    return 0.0 if abs(value) <= 1e-12 * max(scale, 1e-300) else float(value)


def _cell(value: float, digits: int = 5) -> str:
    return "&ndash;" if not np.isfinite(value) else f"{value:.{digits}g}"


def modes_html(m: Any) -> str:
    """Two tables: the undamped modes with their shapes, and the damped poles."""
    head = "".join(f"<th>{html.escape(q)}</th>" for q in m.coordinates)
    rows = []
    growth = m.undamped_growth_rate if m.undamped_growth_rate is not None else np.zeros(len(m.undamped_wn_rad_s))
    for i, (wn, hz, shape, grow) in enumerate(zip(m.undamped_wn_rad_s, m.undamped_wn_hz, m.mode_shapes, growth)):
        freq = (f"<td>{_cell(wn)}</td><td>{_cell(hz)}</td>" if grow == 0 else
                f'<td colspan="2">imaginary: grows as e<sup>{grow:.4g} t</sup></td>')
        # Components below 1e-12 of the largest (+1) are rounding noise.
        cells = "".join(f"<td>{_noise_free(v, 1.0):+.4g}</td>" for v in shape)
        rows.append(f"<tr><td>{i}</td>{freq}{cells}</tr>")
    poles = []
    for p, wn, z in zip(m.poles, m.wn_rad_s, m.zeta):
        re_, im_, z = (_noise_free(x, abs(p)) for x in (p.real, p.imag, z))
        kind = "unstable" if re_ > 0 else ("non-oscillatory" if im_ == 0 else
                                           "oscillatory, undamped" if re_ == 0 else "oscillatory")
        poles.append(f"<tr><td>{re_:+.5g} {im_:+.5g}j</td><td>{_cell(wn)}</td><td>{_cell(z, 4)}</td>"
                     f"<td>{kind}</td></tr>")
    return (f"<table><caption>Undamped modes (shapes scaled to +1)</caption><tr><th>mode</th><th>rad/s</th>"
            f"<th>Hz</th>{head}</tr>{''.join(rows)}</table>"
            "<table><caption>Damped poles</caption><tr><th>pole</th><th>wn [rad/s]</th><th>zeta</th>"
            f"<th></th></tr>{''.join(poles)}</table>")


def verdict_markdown(v: Any) -> str:
    """A verify verdict in words, with yours and the derived expression typeset."""
    lines = v.describe().splitlines()
    out = [f"**{html.escape(lines[0])}**", "", html.escape(lines[1]) if len(lines) > 1 else ""]
    if v.yours is not None:
        out += ["", f"yours: $${tex(v.yours)}$$"]
    if v.derived is not None and v.kind != "frequency":
        out += [f"derived: $${tex(v.derived)}$$"]
    out += ["", *(f"- {html.escape(line.strip())}" for line in lines[2:])]
    return "\n".join(out)
