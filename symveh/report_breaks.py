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

#: Visible characters of a formula on one line of the LaTeX report (10 pt article on A4 with 2 cm
#: margins, 483 pt), with room for the spacing around operators that :func:`width` does not count.
LINE_WIDTH = 70


#: Commands that print nothing of their own (sizing, fonts, fraction and accent wrappers).
_SILENT = frozenset({"left", "right", "mathrm", "text", "bigl", "bigr", "frac", "dot", "ddot", "tilde", "hat",
                     "begin", "end", "operatorname", "mathbf", "bmatrix", "matrix", "cases", "aligned"})


_GREEK = frozenset("alpha beta gamma delta epsilon varepsilon zeta eta theta vartheta iota kappa lambda mu nu xi "
                   "omicron pi rho sigma tau upsilon phi varphi chi psi omega".split())


def _command_width(match: re.Match) -> str:
    name = match.group(1)
    if name in _SILENT:
        return ""
    if name in ("quad", "qquad"):
        return "xx" if name == "quad" else "xxxx"
    if name.lower() in _GREEK:
        return "x"  # one glyph
    return "x" * min(len(name), 3)  # a function name or a symbol like langle: about three letters


def width(latex: str) -> int:
    """Visible characters of a LaTeX formula, roughly: braces, ``^``, ``_`` and spaces left out.

    Function names count three letters, a Greek letter one; sizing and font commands count
    nothing, and a fraction its wider part.
    """
    latex = _fractions_as_widest_part(latex)
    plain = re.sub(r"\\([A-Za-z]+)", _command_width, latex)
    return len(re.sub(r"[{}^_\s&]|\\[,;:!]", "", plain))


def _group(text: str, start: int) -> int:
    """Index just past the brace group opening at ``text[start]`` (or past one character)."""
    if start >= len(text) or text[start] != "{":
        return start + 1
    depth = 0
    for i in range(start, len(text)):
        depth += {"{": 1, "}": -1}.get(text[i], 0)
        if depth == 0:
            return i + 1
    return len(text)


def _fractions_as_widest_part(latex: str) -> str:
    """Each ``\\frac{a}{b}`` replaced by as many placeholder letters as its wider part is wide."""
    while (i := latex.find(r"\frac")) >= 0:
        a0 = i + len(r"\frac")
        a1 = _group(latex, a0)
        b1 = _group(latex, a1)
        wide = max(width(latex[a0 + 1:a1 - 1]), width(latex[a1 + 1:b1 - 1]))
        latex = latex[:i] + "x" * wide + latex[b1:]
    return latex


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
    inner = _chunks(list(widest.as_ordered_terms()), max(room - 4 - width(head), room // 2))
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
    out = _term_rows(lhs, expr, room)
    if all(width(r) <= room for r in out):
        return out
    # A term too wide to break: a piecewise law becomes a name with its cases set out
    # below, and repeated parts of what is left are named xi_0, xi_1, ... (common
    # subexpressions).  Signals become plain symbols first, so no name is put inside a
    # derivative.
    plain = _plain_signals(expr)
    pieces = sorted(plain.atoms(sp.Piecewise), key=sp.default_sort_key)
    cases = {pw: sp.Symbol(rf"P_{{{k + 1}}}") for k, pw in enumerate(pieces)}
    reduced = plain.xreplace(cases)
    replacements: list = []
    if any(width(r) > room for r in _term_rows(lhs, reduced, room)):
        replacements, (reduced,) = sp.cse(reduced, symbols=sp.numbered_symbols("xi_"), order="none")
    # A function too wide to write on a line (a tyre law of long arguments): its arguments named.
    calls = [f for f in sorted(reduced.atoms(sp.Function), key=sp.default_sort_key)
             if not isinstance(f, _ELEMENTARY) and width(tex(f)) > room // 2]
    arguments = sp.numbered_symbols(r"\mathrm{arg}_")
    for call in calls:
        named = {arg: next(arguments) for arg in call.args if width(tex(arg)) > 8}
        reduced = reduced.xreplace({call: call.xreplace(named)})
        replacements += [(symbol, arg) for arg, symbol in named.items()]
    # Still too wide (one long fraction): name its widest sums, eta_0, eta_1, ..., a few at most.
    parts = sp.numbered_symbols("eta_")
    for _ in range(6):
        if all(width(r) <= room for r in _term_rows(lhs, reduced, room)):
            break
        sums = [a for a in sp.preorder_traversal(reduced) if isinstance(a, sp.Add) and a != reduced]
        if not sums:
            break
        widest = max(sums, key=lambda a: width(tex(a)))
        symbol = next(parts)
        reduced = reduced.xreplace({widest: symbol})
        replacements.append((symbol, widest))
    out = _term_rows(lhs, reduced, room)
    if cases or replacements:
        out.append(r"&\quad \text{with}")
    for pw, name in cases.items():
        for k, (value, condition) in enumerate(pw.args):
            out += _term_rows(tex(name) if k == 0 else "", value, room)
            out.append(r"&\qquad \text{otherwise}" if condition == sp.true else
                       rf"&\qquad \text{{if }} {tex(condition)}")
    for symbol, value in replacements:
        out += _term_rows(tex(symbol), value, room)
    return out


#: Functions printed in their own compact form, never opened up by argument.
_ELEMENTARY = (sp.functions.elementary.trigonometric.TrigonometricFunction, sp.exp, sp.log, sp.Abs, sp.sign,
               sp.Piecewise, sp.core.function.AppliedUndef)


def _plain_signals(expr: sp.Expr) -> sp.Expr:
    """``expr`` with every time derivative and signal ``q(t)`` replaced by a symbol printing the same."""
    derivatives = sorted(expr.atoms(sp.Derivative), key=lambda d: -d.derivative_count)
    out = expr.xreplace({d: sp.Symbol("{" + tex(d) + "}") for d in derivatives})
    signals = [f for f in out.atoms(sp.Function) if isinstance(f, sp.core.function.AppliedUndef)]
    return out.xreplace({f: sp.Symbol("{" + tex(f) + "}") for f in signals})


def _term_rows(lhs: str, expr: sp.Expr, room: int) -> list[str]:
    """``lhs = expr`` broken between terms (a long product opened at its widest sum)."""
    whole = tex(expr)
    if width(lhs) + width(whole) <= room:
        return [rf"{lhs} &= {whole}"]
    if not isinstance(expr, sp.Add):
        pieces = _pieces(expr, room - min(width(lhs) + 2, room // 3))
        pieces[0] = pieces[0].removeprefix("+ ")
    else:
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
    full = room
    room -= min(width(lhs) + 2, room // 3)  # every row sits right of the left side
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
        pieces = _chunks(terms, room - 8)  # room for the indent of continuation rows
        if power:
            pieces[0] = rf"+ {power} \bigl({pieces[0]}"
            pieces[-1] = rf"{pieces[-1]}\bigr)"
        else:
            pieces[0] = pieces[0] if pieces[0].startswith("-") else f"+ {pieces[0]}"
        out += pieces[:1] + [rf"\qquad {p}" for p in pieces[1:]]
    first = out[0][2:] if out[0].startswith("+ ") else out[0]
    line = " ".join([first, *(r.removeprefix(r"\qquad ") for r in out[1:])])
    if width(lhs) + width(line) <= full:  # short: one line, still in descending powers
        return [rf"{lhs} &= {line}"]
    return [rf"{lhs} &= {first}"] + [rf"&\quad {r}" for r in out[1:]]


def aligned(lines: list[str]) -> str:
    """Rows joined into one ``aligned`` block (a single row stays a plain equation)."""
    if len(lines) == 1:
        return lines[0].replace("&=", "=", 1)
    return r"\begin{aligned}" + r" \\ ".join(lines) + r"\end{aligned}"


def _matrix_width(matrix: sp.Matrix, cols: range) -> int:
    """Visible width of the widest row of ``matrix`` restricted to ``cols``, with room between columns."""
    return max((sum(width(tex(matrix[i, j])) + 3 for j in cols) for i in range(matrix.rows)), default=0) + 4


def _column_blocks(matrix: sp.Matrix, room: int) -> list[range] | None:
    """Consecutive column ranges whose sub-matrices each fit ``room``; None when one column alone is too wide."""
    blocks, start = [], 0
    for j in range(matrix.cols):
        if _matrix_width(matrix, range(j, j + 1)) > room:
            return None
        if j > start and _matrix_width(matrix, range(start, j + 1)) > room:
            blocks.append(range(start, j))
            start = j
    blocks.append(range(start, matrix.cols))
    return blocks


def matrix_math(name: str, matrix: sp.Matrix, room: int = LINE_WIDTH) -> list[str]:
    """``name = matrix`` as display formulas that fit the page, every entry kept.

    A matrix that fits is one formula.  A wider one is set in column blocks
    ("columns 0 to 3 of K = ...", "columns 4 to 6 of K = ..."), each a
    sub-matrix with its column numbers; when a single column is too wide, its nonzero entries are listed
    one per row (``K_{0,1} = ...``, broken between terms), zero entries said.

    Parameters
    ----------
    name : str
        LaTeX of the matrix's name (``B_0``).
    matrix : sympy.Matrix
    room : int
        Visible characters a line may hold.

    Returns
    -------
    list of str
        One or more formulas (LaTeX, each a display equation or an ``aligned`` block).
    """
    if matrix.cols == 0 or matrix.rows == 0 or width(name) + _matrix_width(matrix, range(matrix.cols)) <= room:
        return [f"{name} = {tex(matrix)}"]
    blocks = _column_blocks(matrix, room - width(name) - 20)
    if blocks is not None:
        return [(rf"\text{{columns {c.start} to {c.stop - 1} of }} {name} = " if len(c) > 1 else
                 rf"\text{{column {c.start} of }} {name} = ") + tex(matrix[:, c.start:c.stop]) for c in blocks]
    entries = [rows(f"{{{name}}}_{{{i},{j}}}", matrix[i, j], room) for i in range(matrix.rows)
               for j in range(matrix.cols) if matrix[i, j] != 0]
    zeros = matrix.rows * matrix.cols - len(entries)
    lines = [r for entry in entries for r in entry]
    note = [rf"&\text{{(the other {zeros} entries are zero)}}"] if zeros else []
    return [aligned(lines + note) if len(lines + note) > 1 else aligned(lines)]


def equation_rows(lhs: sp.Expr, rhs: sp.Expr, room: int = LINE_WIDTH) -> list[str]:
    """``lhs = rhs`` as aligned rows; a left side too long to stand before ``=`` gets rows of its own first."""
    if width(tex(lhs)) <= room // 3:
        return rows(tex(lhs), rhs, room)
    left = rows("", lhs, room)
    return [r.replace("&=", "&", 1) for r in left] + rows("", rhs, room)

