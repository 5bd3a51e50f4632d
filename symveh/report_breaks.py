"""Long formulas broken across lines, so a printed report keeps every term on the page.

A sum too wide for one line is set as ``aligned`` rows broken between terms;
a polynomial in ``s`` as one row per power, descending (``s^{4} (m_s m_u)``,
``+ s^{3} (...)``), a coefficient too long for its row continuing on the
next.  Widths are estimated in visible characters of the LaTeX (commands,
braces and scripts' markers not counted); a single term wider than a line
(a product of long factors) is left whole.
"""

from __future__ import annotations

import re

import sympy as sp

from symveh.typeset import tex

#: Visible characters of a formula on one line of the LaTeX report (10 pt article), with room for
#: the spacing around operators that :func:`width` does not count.
LINE_WIDTH = 56


def width(latex: str) -> int:
    """Visible characters of a LaTeX formula, roughly: commands, braces, ``^``, ``_`` and spaces left out."""
    return len(re.sub(r"\\[A-Za-z]+|[{}^_\s]|\\[,;:!]", "", latex))


def _signed(term: sp.Expr) -> tuple[str, str]:
    if term.could_extract_minus_sign():
        return "-", tex(-term)
    return "+", tex(term)


def _pieces(term: sp.Expr, room: int) -> list[str]:
    """One signed term as LaTeX pieces: whole when it fits, else its widest sum ``f (a + b + ...)`` opened up."""
    sign, body = _signed(term)
    core = -term if sign == "-" else term
    if isinstance(core, sp.Add):  # -(a + b + ...)
        adds = [core]
    else:
        adds = [f for f in core.args if isinstance(f, sp.Add)] if isinstance(core, sp.Mul) else []
    if width(body) <= room or not adds:
        return [f"{sign} {body}"]
    widest = max(adds, key=lambda a: width(tex(a)))  # opened up; any other factor stays whole
    rest = core / widest
    head = f"{sign} " + ("" if rest == 1 else tex(rest) + " ") + r"\bigl("
    inner = _chunks(list(widest.as_ordered_terms()), room - 4)
    return [head + inner[0], *inner[1:-1], inner[-1] + r"\bigr)"] if len(inner) > 1 else \
        [head + inner[0] + r"\bigr)"]


def _chunks(terms: list[sp.Expr], room: int) -> list[str]:
    """``terms`` as signed LaTeX, grouped into pieces of at most ``room`` visible characters where they can be."""
    pieces, current = [], ""
    for term in terms:
        parts = _pieces(term, room)
        if len(parts) > 1:
            pieces += [current] if current else []
            pieces += parts[:-1]
            current = parts[-1]
        elif current and width(current + parts[0]) > room:
            pieces.append(current)
            current = parts[0]
        else:
            current = f"{current} {parts[0]}".strip()
    pieces += [current] if current else []
    if pieces[0].startswith("+ "):  # no sign before the first term
        pieces[0] = pieces[0][2:]
    return pieces


def rows(lhs: str, expr: sp.Expr, room: int = LINE_WIDTH) -> list[str]:
    """``lhs = expr`` as rows of an ``aligned`` block (``&=`` on the first), broken between terms.

    Parameters
    ----------
    lhs : str
        LaTeX of the left side.
    expr : sympy.Expr
    room : int
        Visible characters a row may hold.

    Returns
    -------
    list of str
        One row when it fits.
    """
    whole = tex(expr)
    if not isinstance(expr, sp.Add) or width(lhs) + width(whole) <= room:
        return [rf"{lhs} &= {whole}"]
    pieces = _chunks(list(expr.as_ordered_terms()), room - min(width(lhs) + 2, room // 3))
    return [rf"{lhs} &= {pieces[0]}"] + [rf"&\quad {p}" for p in pieces[1:]]


def poly_rows(lhs: str, coefficients: list[tuple[int, sp.Expr]], room: int = LINE_WIDTH) -> list[str]:
    """A polynomial in ``s`` as rows, one power per row, descending; a long coefficient wrapped.

    Parameters
    ----------
    lhs : str
        LaTeX of the left side (``\\Delta(s)``).
    coefficients : list of (int, sympy.Expr)
        ``(k, c_k)`` pairs, highest power first, zero coefficients left out.
    room : int

    Returns
    -------
    list of str
    """
    out = []
    for k, c in coefficients:
        power = "" if k == 0 else ("s" if k == 1 else f"s^{{{k}}}")
        terms = list(c.as_ordered_terms()) if isinstance(c, sp.Add) else [c]
        if len(terms) == 1:
            pieces = _pieces(c, room - 8)
            if len(pieces) == 1:
                sign, body = pieces[0].split(" ", 1)
                out.append(f"{sign} {power}" if body == "1" and power else f"{sign} {body} {power}".rstrip())
            else:
                pieces[-1] = f"{pieces[-1]} {power}".rstrip()
                out += pieces[:1] + [rf"\qquad {p}" for p in pieces[1:]]
            continue
        pieces = _chunks(terms, room - 8) if power else _chunks(terms, room)
        if power:
            pieces[0] = rf"+ {power} \bigl({pieces[0]}"
            pieces[-1] = rf"{pieces[-1]}\bigr)"
        else:
            pieces[0] = pieces[0] if pieces[0].startswith("-") else f"+ {pieces[0]}"
        out += pieces[:1] + [rf"\qquad {p}" for p in pieces[1:]]
    first = out[0][2:] if out[0].startswith("+ ") else out[0]
    line = " ".join([first, *(r.removeprefix(r"\qquad ") for r in out[1:])])
    if width(lhs) + width(line) <= room:  # short: one line, still in descending powers
        return [rf"{lhs} &= {line}"]
    return [rf"{lhs} &= {first}"] + [rf"&\quad {r}" for r in out[1:]]


def aligned(lines: list[str]) -> str:
    """Rows joined into one ``aligned`` block (a single row stays a plain equation)."""
    if len(lines) == 1:
        return lines[0].replace("&=", "=", 1)
    return r"\begin{aligned}" + r" \\ ".join(lines) + r"\end{aligned}"
