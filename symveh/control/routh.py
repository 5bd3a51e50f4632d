"""Routh-Hurwitz stability conditions of a characteristic polynomial, symbolic or exact at a point.

For ``p(s) = a0 s^n + a1 s^(n-1) + ... + an`` with ``a0 > 0`` every root has a
negative real part iff every coefficient is positive and the Hurwitz
determinants ``D_(n-1), D_(n-3), ...`` are positive (the Lienard-Chipart form
of the Routh-Hurwitz criterion; the Routh array's first column is
``D_1, D_2/D_1, D_3/D_2, ...``, so the two say the same, but the determinants
are polynomials in the gains, free of the array's divisions).  The Hurwitz
matrix has ``H[i, j] = a_(2j - i)`` (1-based, ``a_k = 0`` outside ``0..n``).
"""

from __future__ import annotations

import sympy as sp

from symveh.transfer import determinant, s


def hurwitz_matrix(coeffs: list) -> sp.Matrix:
    """The ``n x n`` Hurwitz matrix of the coefficients ``[a0, a1, ..., an]`` (highest power first)."""
    n = len(coeffs) - 1

    def a(k: int):
        return coeffs[k] if 0 <= k <= n else sp.S.Zero

    return sp.Matrix(n, n, lambda i, j: a(2 * (j + 1) - (i + 1)))


def hurwitz_determinants(coeffs: list) -> list[sp.Expr]:
    """The leading principal minors ``D_1 ... D_n`` of the Hurwitz matrix, expanded."""
    H = hurwitz_matrix(coeffs)
    return [determinant(H[:k, :k]) for k in range(1, H.rows + 1)]


def routh_conditions(poly: sp.Poly) -> list[sp.Expr]:
    """Expressions that must all be positive for every root of ``poly`` to lie in the left half-plane.

    The leading coefficient first (the conditions hold for a polynomial scaled
    to make it positive: multiply by -1 where it is negative), then the other
    coefficients, then the Hurwitz determinants ``D_(n-1), D_(n-3), ...``.
    Conditions that are constants are kept (a positive number is always met,
    a zero or negative one never).

    Parameters
    ----------
    poly : sympy.Poly
        A polynomial in ``s`` whose coefficients may hold symbols.

    Examples
    --------
    >>> import sympy as sp
    >>> k = sp.Symbol("k", real=True)
    >>> routh_conditions(sp.Poly(s**3 + 2*s**2 + 3*s + k, s))
    [1, 2, 3, k, 6 - k]
    """
    coeffs = [sp.expand(c) for c in sp.Poly(poly, s).all_coeffs()]
    n = len(coeffs) - 1
    conditions = list(coeffs)
    H = hurwitz_matrix(coeffs)
    conditions += [determinant(H[:k, :k]) for k in range(n - 1, 1, -2)]   # D_1 = a1 is listed already
    return [_primitive(c) for c in conditions]


def _primitive(expr: sp.Expr) -> sp.Expr:
    """``expr`` divided by its positive numeric content (the sign of a condition is what counts)."""
    expr = sp.expand(expr)
    if expr.is_number or not expr.free_symbols:
        return expr
    content, rest = sp.primitive(expr)
    return rest if content.is_positive else expr


def hurwitz_stable(poly: sp.Poly) -> bool:
    """Exact Routh-Hurwitz verdict for a polynomial with numeric coefficients (rationals or floats).

    A polynomial with a negative leading coefficient is judged as ``-poly``; a zero
    polynomial or a degree-0 one has no roots and is called stable.
    """
    coeffs = [c if c.is_Rational else sp.Rational(float(c)) for c in sp.Poly(poly, s).all_coeffs()]
    if not coeffs or coeffs[0] == 0:
        return False
    if coeffs[0] < 0:
        coeffs = [-c for c in coeffs]
    if len(coeffs) == 1:
        return True
    return all(sp.sympify(c) > 0 for c in routh_conditions(sp.Poly(coeffs, s)))
