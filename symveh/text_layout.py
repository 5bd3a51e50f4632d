"""Formulas as plain text for a terminal: descending powers of ``s``, long sums broken between terms.

sympy's 2-D printer wraps a wide formula at 80 columns with ``>`` marks, which
splits names and numbers; its 1-D printer gives one endless line.  Here an
equation ``lhs = rhs`` is one line when it fits and otherwise one group of
terms per line, each continuation line indented under the first term and
starting with its sign.  A single term too wide for a line is opened at its
widest sum (``a*(x + y`` / ``   + z)``), so no line is cut inside a name.
Polynomials in ``s`` are written in descending powers, one power per line
when they are too wide, each coefficient factored where that is shorter.
Time derivatives print with primes (``z_s''``), as :func:`sympy.physics.vector.printing.vsprint`.
"""

from __future__ import annotations

import os
import sys

import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.physics.vector.printing import vsprint

#: Line width of text written to a file or a pipe (a terminal's own width is used when there is one).
DEFAULT_WIDTH = 100

#: Coefficients with more terms than this are not factored (sympy's factor grows fast with size).
FACTOR_MAX_TERMS = 40
#: Coefficients with more terms than this are not even searched for a common factor (``factor_terms``
#: costs about 1 ms a term; on the 200- to 2,500-term coefficients of a 6-DOF truck it shortened none).
FACTOR_TERMS_MAX_TERMS = 200


def line_width() -> int:
    """The terminal's width when standard output is one, else ``$COLUMNS`` or :data:`DEFAULT_WIDTH`."""
    try:
        if sys.stdout.isatty():
            return max(60, os.get_terminal_size(sys.stdout.fileno()).columns - 1)
    except (OSError, ValueError, AttributeError):
        pass
    try:
        return max(60, int(os.environ.get("COLUMNS", DEFAULT_WIDTH)))
    except ValueError:
        return DEFAULT_WIDTH


def text(expr: sp.Basic) -> str:
    """One line of ``expr`` in sympy syntax, time derivatives as primes."""
    return vsprint(expr)


def _signed(term: sp.Expr) -> tuple[str, sp.Expr]:
    return ("-", -term) if term.could_extract_minus_sign() else ("+", term)


def _mul_parts(expr: sp.Mul) -> tuple[list[sp.Expr], list[sp.Expr]]:
    """Numerator and denominator factors of a product, integers of a rational coefficient included."""
    coeff, rest = expr.as_coeff_Mul()
    num: list[sp.Expr] = []
    den: list[sp.Expr] = []
    if coeff != 1:
        rational = sp.Rational(coeff) if coeff.is_Rational else None
        if rational is not None:
            num += [sp.Integer(rational.p)] if rational.p != 1 else []
            den += [sp.Integer(rational.q)] if rational.q != 1 else []
        else:
            num.append(coeff)
    for factor in rest.as_ordered_factors():
        base, exp = factor.as_base_exp()
        if exp.is_number and exp.is_negative:
            den.append(base if exp == -1 else base ** (-exp))
        else:
            num.append(factor)
    return num, den


def _factor_text(factor: sp.Expr) -> str:
    body = text(factor)
    return f"({body})" if isinstance(factor, sp.Add) else body


def _group(factors: list[sp.Expr]) -> sp.Expr | None:
    if not factors:
        return None
    return factors[0] if len(factors) == 1 else sp.Mul(*factors, evaluate=False)


def _wrap(open_: str, inner: list[str], close: str) -> list[str]:
    """``open_`` + the first inner line, the others indented by the opening's width, ``close`` on the last."""
    pad = " " * len(open_)
    out = [open_ + inner[0], *(pad + line for line in inner[1:])]
    out[-1] += close
    return out


def layout(expr: sp.Expr, room: int) -> list[str]:
    """``expr`` as lines of at most ``room`` characters where it can be broken (between terms, inside sums).

    Parameters
    ----------
    expr : sympy.Expr
    room : int
        Characters a line may hold.

    Returns
    -------
    list of str
        The first line, then continuation lines (indented relative to the first).
    """
    whole = text(expr)
    room = max(room, 24)  # deep inside a formula: better a long line than one name per line
    if len(whole) <= room:
        return [whole]
    if isinstance(expr, sp.Add):
        return _sum_lines(list(expr.as_ordered_terms()), room)
    if expr.could_extract_minus_sign():
        return _wrap("-", layout(-expr, room - 1), "")
    if isinstance(expr, sp.Mul):
        num, den = _mul_parts(expr)
        if not den:
            return _product_lines(num, room)
        bottom = _product_lines(den, room - 2)
        simple = len(den) == 1 and not isinstance(den[0], sp.Add)
        if len(bottom) == 1:
            # A product divides left to right: a*(...)/2 needs no parentheses around the numerator.
            tail = "/" + (bottom[0] if simple else f"({bottom[0]})")
            if len(tail) <= room // 3:
                top = _product_lines(num or [sp.S.One], room - len(tail))
                top[-1] += tail
                return top
        top = _product_lines(num or [sp.S.One], room)
        if len(den) == 1 and isinstance(den[0], sp.Add):  # already in parentheses
            return [*top, *_wrap("/", bottom, "")]
        return [*top, *_wrap("/(", bottom, ")")]
    if isinstance(expr, sp.Piecewise):
        return _call_lines("Piecewise", [_Pair(e, c) for e, c in expr.args], room)
    if isinstance(expr, sp.core.relational.Relational):
        right = layout(expr.rhs, room - 4)
        left = layout(expr.lhs, room)
        return [*left[:-1], f"{left[-1]} {expr.rel_op} {right[0]}", *right[1:]] if len(right) == 1 else \
            [*left, f"{expr.rel_op} {right[0]}", *right[1:]]
    if isinstance(expr, sp.Function) and expr.args and not isinstance(expr, AppliedUndef):
        return _call_lines(text(expr.func), list(expr.args), room)
    if isinstance(expr, sp.Pow) and isinstance(expr.base, sp.Add) and expr.exp.is_number and expr.exp > 0:
        close = f")**{text(expr.exp)}"
        return _wrap("(", layout(expr.base, room - 1 - len(close)), close)
    return [whole]


class _Pair:
    """A Piecewise branch ``(expr, condition)``, laid out like a call's arguments."""

    def __init__(self, expr: sp.Expr, cond: sp.Basic) -> None:
        self.expr, self.cond = expr, cond


def _arg_lines(arg, room: int) -> list[str]:
    if isinstance(arg, _Pair):
        return _call_lines("", [arg.expr, arg.cond], room)
    return layout(arg, room) if isinstance(arg, sp.Basic) else [text(arg)]


def _call_lines(name: str, args: list, room: int) -> list[str]:
    """``name(arg, arg, ...)`` with the arguments on lines of their own when they do not fit on one."""
    open_ = name + "("
    lines: list[str] = []
    for k, arg in enumerate(args):
        close = ")" if k == len(args) - 1 else ","
        inner = _arg_lines(arg, room - len(open_) - 1)
        inner[-1] += close
        lines += inner
    return _wrap(open_, lines, "")


def _product_lines(factors: list[sp.Expr], room: int) -> list[str]:
    """A product: its short factors on the first line, the widest sum opened up after them."""
    if len(factors) == 1 and not isinstance(factors[0], sp.Add):
        return layout(factors[0], room)
    line = "*".join(_factor_text(f) for f in factors)
    if len(line) <= room:
        return [line]
    widest = max(range(len(factors)), key=lambda i: len(text(factors[i])))
    big = factors[widest]
    before = "".join(_factor_text(f) + "*" for f in factors[:widest])
    after = "".join("*" + _factor_text(f) for f in factors[widest + 1:])
    if len(before) <= room // 3 and len(after) <= room // 3:
        # The closing text goes on the last line: keep room for it on every line.
        if isinstance(big, sp.Add):
            return _wrap(before + "(", layout(big, room - len(before) - 2 - len(after)), ")" + after)
        return _wrap(before, layout(big, room - len(before) - len(after)), after)
    # Many wide factors: one factor (or a run of short ones) per line, each continuation starting with *.
    lines: list[str] = []
    current = ""
    for k, factor in enumerate(factors):
        star = "*" if k else ""
        piece = star + _factor_text(factor)
        if len(piece) > room:
            if current:
                lines.append(current)
            inner = layout(factor, room - 3)
            lines += _wrap(star + "(", inner, ")") if isinstance(factor, sp.Add) else _wrap(star, inner, "")
            current = ""
        elif current and len(current) + len(piece) > room:
            lines.append(current)
            current = piece
        else:
            current += piece
    if current:
        lines.append(current)
    return lines


def _sum_lines(terms: list[sp.Expr], room: int) -> list[str]:
    """Signed terms packed into lines; each line after the first starts with its sign."""
    lines: list[str] = []
    current = ""
    for term in terms:
        sign, body = _signed(term)
        piece = f"{sign} {text(body)}"
        if len(piece) > room:  # one term wider than a line: opened up on lines of its own
            if current:
                lines.append(current)
            lines += _wrap(f"{sign} ", layout(body, room - 2), "")
            current = ""
        elif current and len(current) + 1 + len(piece) > room:
            lines.append(current)
            current = piece
        else:
            current = f"{current} {piece}" if current else piece
    if current:
        lines.append(current)
    if lines[0].startswith("+ "):
        lines[0] = lines[0][2:]
    elif lines[0].startswith("- "):
        lines[0] = "-" + lines[0][2:]
    return lines


def prose(line: str, width: int | None = None, indent: str = "  ") -> list[str]:
    """A line of words wrapped at spaces to the width, continuation lines indented."""
    import textwrap

    width = line_width() if width is None else width
    return textwrap.wrap(line, width, subsequent_indent=indent, break_long_words=False,
                         break_on_hyphens=False) or [""]


def equation(lhs: str | sp.Expr, rhs: str | sp.Expr | list[str], indent: str = "  ", width: int | None = None,
             label: str = "") -> list[str]:
    """``label lhs = rhs`` as lines: one when it fits, else continuation lines aligned under the first term.

    Parameters
    ----------
    lhs : str or sympy.Expr
        The left side (text, or an expression that is broken too when it is long).
    rhs : sympy.Expr, str or list of str
        The right side, or lines already laid out (:func:`poly_lines`).
    indent : str
        Put before every line.
    width : int, optional
        The line width; :func:`line_width` when omitted.
    label : str
        Put before the left side (``[mass]``).

    Returns
    -------
    list of str
    """
    width = line_width() if width is None else width
    left = lhs if isinstance(lhs, str) else text(lhs)
    prefix = f"{indent}{label} " if label else indent
    head = f"{prefix}{left} = "
    if len(head) > width // 2 and not isinstance(lhs, str):
        # A long left side is broken too; the right side follows on lines of its own.
        pad = len(indent) + 4
        room = max(20, width - pad - 2)
        left_lines = layout(lhs, room)
        body = rhs if isinstance(rhs, list) else [rhs] if isinstance(rhs, str) else layout(rhs, room)
        out = [prefix.rstrip(), *(" " * pad + line for line in left_lines)]
        return out + [" " * pad + "= " + body[0], *(" " * (pad + 2) + line for line in body[1:])]
    # A long left side would leave no room: continuation lines then start a fixed indent in.
    pad = len(head) if len(head) <= width // 2 else len(indent) + 4
    room = max(20, width - pad)
    if isinstance(rhs, list):
        body = rhs
    elif isinstance(rhs, str):
        body = [rhs]
    else:
        body = layout(rhs, room)
    if len(head) + len(body[0]) > width and pad != len(head) and len(body) > 1:
        return [head.rstrip(), *(" " * pad + line for line in body)]
    return [head + body[0], *(" " * pad + line for line in body[1:])]


def zero_equation(label: str, expr: sp.Expr, indent: str = "  ", width: int | None = None,
                  inputs: tuple = ()) -> list[str]:
    """``label expr = 0`` (a rearranged equation) as lines, ``= 0`` after the last term.

    The terms of a sum come in the order of a textbook equation of motion:
    highest time derivative first (``m*x''``, then ``c*x'``, then ``k*x``),
    the terms in the ``inputs`` (functions of time such as a road or a force) last.
    """
    width = line_width() if width is None else width
    head = f"{indent}{label} " if label else indent
    pad = len(head) if len(head) <= width // 2 else len(indent) + 4
    room = max(20, width - pad - 4)
    if isinstance(expr, sp.Add):
        terms = sorted(expr.as_ordered_terms(), key=lambda term: -_derivative_order(term, inputs))
        body = _sum_lines(terms, room)
    else:
        body = layout(expr, room)
    lines = [head + body[0], *(" " * pad + line for line in body[1:])]
    lines[-1] += " = 0"
    return lines


def _derivative_order(term: sp.Expr, inputs: tuple) -> int:
    """Highest time derivative in a term (0 for a coordinate itself), -1 for a term in an input only."""
    if inputs and term.has(*inputs) and not any(f not in inputs for f in term.atoms(AppliedUndef)):
        return -1
    orders = [sum(n for _, n in d.variable_count) for d in term.atoms(sp.Derivative)]
    return max(orders, default=0)


def coefficients(poly: sp.Poly) -> list[tuple[int, sp.Expr]]:
    """``(k, c_k)`` of a polynomial, highest power first, each coefficient factored where that is shorter."""
    out = []
    for (k,), c in poly.terms():
        terms = len(sp.Add.make_args(c))
        if terms > FACTOR_TERMS_MAX_TERMS:  # factor_terms of a coefficient this long costs seconds, rarely shortens
            out.append((k, c))
            continue
        factored = sp.factor(c) if terms <= FACTOR_MAX_TERMS else sp.factor_terms(c)
        out.append((k, factored if len(text(factored)) < len(text(c)) else c))
    return out


def _power(k: int, var: str) -> str:
    return "" if k == 0 else var if k == 1 else f"{var}**{k}"


def poly_lines(poly: sp.Poly | sp.Expr, room: int, var: sp.Symbol | None = None) -> list[str]:
    """A polynomial in descending powers: one line when it fits, else one power per line (``+ (...)*s**3``).

    Parameters
    ----------
    poly : sympy.Poly or sympy.Expr
        A polynomial in ``var`` (an expression is converted).
    room : int
        Characters a line may hold.
    var : sympy.Symbol, optional
        The variable; the Poly's generator, or ``s``.

    Returns
    -------
    list of str
    """
    if not isinstance(poly, sp.Poly):
        poly = sp.Poly(poly, var if var is not None else sp.Symbol("s"))
    if poly.is_zero:
        return ["0"]
    name = str(poly.gens[0])
    pieces = []
    for k, c in coefficients(poly):
        sign, body = _signed(c)
        power = _power(k, name)
        if body == 1 and power:
            lines = [power]
        elif not power:
            lines = layout(body, room - 2)
        else:
            inner = layout(body, room - 6 - len(power))   # sign, parentheses, *s**k
            lines = _wrap("(", inner, f")*{power}") if isinstance(body, sp.Add) else \
                [*inner[:-1], f"{inner[-1]}*{power}"]
        pieces.append(_wrap(f"{sign} ", lines, ""))
    one = " ".join(p[0] for p in pieces if len(p) == 1)
    if all(len(p) == 1 for p in pieces) and len(one) <= room:
        return [_unsigned(one)]
    out = [line for p in pieces for line in p]
    out[0] = _unsigned(out[0])
    return out


def _unsigned(line: str) -> str:
    if line.startswith("+ "):
        return line[2:]
    return "-" + line[2:] if line.startswith("- ") else line


def number_poly_lines(coeffs: list[float], room: int, var: str = "s") -> list[str]:
    """Numeric coefficients, highest power first, as ``1*s**2 + 4*s + 400`` (12 digits), broken between terms."""
    degree = len(coeffs) - 1
    terms = []
    for i, c in enumerate(coeffs):
        power = degree - i
        if c == 0 and len(coeffs) > 1:
            continue
        value = f"{abs(c) + 0.0:.12g}"
        sign = "-" if c < 0 else "+"
        terms.append(f"{sign} {value}" + ("" if power == 0 else f"*{_power(power, var)}"))
    if not terms:
        return ["0"]
    lines, current = [], ""
    for term in terms:
        if current and len(current) + 1 + len(term) > room:
            lines.append(current)
            current = term
        else:
            current = f"{current} {term}" if current else term
    lines.append(current)
    lines[0] = _unsigned(lines[0])
    return lines


def matrix_lines(name: str, matrix: sp.Matrix, rows: list[str] | None = None, cols: list[str] | None = None,
                 width: int | None = None) -> list[str]:
    """A matrix as sympy's 2-D picture when it fits the width, else its nonzero entries one per line.

    Parameters
    ----------
    name : str
        The matrix's name (``K``), used for the entries (``K[z, theta] = ...``).
    matrix : sympy.Matrix
    rows, cols : list of str, optional
        Names of the rows and columns (coordinates, states, ...); indices when omitted or of the wrong length.
    width : int, optional
        The line width; :func:`line_width` when omitted.

    Returns
    -------
    list of str
    """
    width = line_width() if width is None else width
    picture = sp.pretty(matrix, use_unicode=False, wrap_line=False)
    if max((len(line) for line in picture.splitlines()), default=0) <= width:
        return picture.splitlines()
    rows = rows if rows is not None and len(rows) == matrix.rows else [str(i) for i in range(matrix.rows)]
    cols = cols if cols is not None and len(cols) == matrix.cols else [str(j) for j in range(matrix.cols)]
    out = [f"  {matrix.rows} x {matrix.cols}, too wide for a line: its nonzero entries, by row and column"]
    zero = True
    for i in range(matrix.rows):
        for j in range(matrix.cols):
            if matrix[i, j] != 0:
                zero = False
                out += equation(f"{name}[{rows[i]}, {cols[j]}]", matrix[i, j], indent="  ", width=width)
    return out + (["  (every entry is 0)"] if zero else [])
