"""Which transfer-function coefficients are structurally zero, found by exact modular evaluation.

A coefficient of ``det Z(s)`` or of a bordered determinant is structurally
zero when it vanishes for every parameter value.  Here the parameters (and
operating-point symbols, and every non-polynomial piece) take random values
in the prime field GF(P), ``det`` is evaluated there at as many values of
``s`` as the polynomial has coefficients (Gaussian elimination), and the
coefficients follow by interpolation.  A nonzero coefficient survives a random
point with probability above 1 - d / P (Schwartz-Zippel; P is near 2^61), and
two points are used.  For the nonlinear full car this takes about 1 s where
the same masks by rational minor expansion took 14 s.
"""

from __future__ import annotations

import dataclasses
import random

import sympy as sp

from symveh.linear import LinearModel
from symveh.transfer import impedance, s

#: The field's prime, 2^61 - 1.
PRIME = 2305843009213693951


def _generic(matrix: sp.Matrix, atoms: dict) -> sp.Matrix:
    """Replace every non-polynomial piece (sin, cos, Piecewise, a fractional power) by a symbol of its own.

    Random values of those symbols treat the pieces as independent: an entry
    that vanishes so is zero whatever relations hold between them
    (sin^2 + cos^2 = 1), so no coefficient is masked wrongly.
    """
    def is_piece(e):
        return isinstance(e, (sp.Function, sp.Piecewise)) or (e.is_Pow and not e.exp.is_Integer)

    def symbol(e):
        return atoms.setdefault(e, sp.Symbol(f"_generic{len(atoms)}"))

    return matrix.replace(is_piece, symbol)


def _coefficients(expr: sp.Expr, point: dict) -> list[int]:
    """Coefficients mod P of a polynomial in s, lowest power first, at a parameter point."""
    expr = sp.expand(expr.xreplace(point))
    if expr == 0:
        return []
    out: dict[int, int] = {}
    for (k,), c in sp.Poly(expr, s).terms():
        c = sp.Rational(c)
        out[k] = int(c.p) % PRIME * pow(int(c.q), -1, PRIME) % PRIME
    return [out.get(k, 0) for k in range(max(out) + 1)]


def _horner(coeffs: list[int], x: int) -> int:
    value = 0
    for c in reversed(coeffs):
        value = (value * x + c) % PRIME
    return value


def _det(rows: list[list[int]]) -> int:
    """Determinant mod P by Gaussian elimination."""
    a = [row[:] for row in rows]
    n, det = len(a), 1
    for col in range(n):
        pivot = next((r for r in range(col, n) if a[r][col]), None)
        if pivot is None:
            return 0
        if pivot != col:
            a[col], a[pivot] = a[pivot], a[col]
            det = -det
        det = det * a[col][col] % PRIME
        inv = pow(a[col][col], -1, PRIME)
        for r in range(col + 1, n):
            factor = a[r][col] * inv % PRIME
            if factor:
                a[r] = [(x - factor * y) % PRIME for x, y in zip(a[r], a[col])]
    return det % PRIME


def _interpolate(xs: list[int], ys: list[int]) -> list[int]:
    """Coefficients (lowest first) of the polynomial through (xs, ys) mod P (Newton's divided differences)."""
    n = len(xs)
    coef = ys[:]
    for j in range(1, n):
        for i in range(n - 1, j - 1, -1):
            coef[i] = (coef[i] - coef[i - 1]) * pow(xs[i] - xs[i - j], -1, PRIME) % PRIME
    poly = [0] * n
    for i in range(n - 1, -1, -1):
        # poly = poly * (x - xs[i]) + coef[i]
        shifted = [0] + poly[:-1]
        poly = [(sh - xs[i] * p) % PRIME for sh, p in zip(shifted, poly)]
        poly[0] = (poly[0] + coef[i]) % PRIME
    return poly


def structural_masks(
    lin: LinearModel, params: list[sp.Symbol], n_out: int, n_in: int, width: int, seed: int = 0
) -> tuple[tuple[int, ...], tuple[tuple[tuple[int, ...], ...], ...]]:
    """Zero masks of ``det Z`` and of every numerator, highest power of s first, ``width`` long.

    Parameters
    ----------
    lin : LinearModel
    params : list of sympy.Symbol
        The model's parameters.
    n_out, n_in : int
        Numbers of outputs and inputs.
    width : int
        Coefficients per polynomial (``2 * dof + internal states + 1``).
    seed : int
        Seed of the random points (the masks are deterministic).
    """
    rng = random.Random(seed)
    atoms: dict = {}
    names = ("M", "C", "K", "B0", "B1", "Cq", "Cv", "Ca", "Du", "Dd", "Kw", "E", "Gq", "Gv", "Gw", "Hu", "Hd", "Cw", "Cwd")
    lin = dataclasses.replace(lin, **{name: _generic(getattr(lin, name), atoms) for name in names})
    symbols = [*params, *lin.equilibrium_symbols, *atoms.values()]
    x = lin.extended()
    blocks = (impedance(lin), x.B0 + x.B1 * s, x.Cq + x.Cv * s + x.Ca * s**2, x.Du + x.Dd * s)
    n = lin.size
    xs = list(range(1, width + 1))
    den = [0] * width
    num = [[[0] * width for _ in range(n_in)] for _ in range(n_out)]

    def merge(target: list[int], values: list[int]) -> None:
        for k, c in enumerate(_interpolate(xs, values)):
            if c:
                target[width - 1 - k] = 1

    for _ in range(2):
        point = {p: rng.randint(1, PRIME - 1) for p in symbols}
        Z, R, C, D = ([[_coefficients(m[i, j], point) for j in range(m.cols)] for i in range(m.rows)] for m in blocks)
        at = [
            [[[_horner(e, x) for e in row] for row in block] for block in (Z, R, C, D)]
            for x in xs
        ]
        merge(den, [_det(z) for z, _, _, _ in at])
        for k in range(n_out):
            for j in range(n_in):
                values = []
                for z, r, c, d in at:
                    rows = [z[i] + [r[i][j]] for i in range(n)] + [[-x % PRIME for x in c[k]] + [d[k][j]]]
                    values.append(_det(rows))
                merge(num[k][j], values)
    return tuple(den), tuple(tuple(tuple(m) for m in row) for row in num)
