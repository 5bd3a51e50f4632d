"""Exact transfer functions from the DOF-sized impedance matrix.

``Z(s) = M s^2 + C s + K`` and the input column ``r(s) = B0 + B1 s``.  The
denominator is ``det Z``; the numerator of output ``y_k`` over input ``u_j``,
with ``y = c_k(s)^T q + d_kj(s) u`` (``c_k = Cq + Cv s + Ca s^2``,
``d = Du + Dd s``), is the bordered determinant::

    det [[Z, r_j], [-c_k^T, d_kj]] = det Z * (d_kj + c_k^T Z^-1 r_j)

so every transfer function is a ratio of two determinants: Cramer's rule for
any output, not just a coordinate.  Internal states extend ``Z`` to the
polynomial matrix ``[[M s^2 + C s + K, Kw], [-(Gq + Gv s), E s - Gw]]`` of
``[q; w]``, with input column ``[B0 + B1 s; Hu + Hd s]``
(:meth:`symveh.linear.LinearModel.extended`); everything else is unchanged.  Coefficients are polynomials in the
parameters, kept exactly as this route gives them: no common factor is
cancelled and nothing is normalized.  Pairs are derived when first asked for.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from functools import cached_property
from typing import Any

import sympy as sp
from sympy.polys.matrices import DomainMatrix

from symveh.linear import LinearModel
from symveh.model import Model

#: The Laplace variable.
s = sp.Symbol("s")


def minor_expansion(rows: list[list], zero: Any, one: Any) -> Any:
    """Determinant by Laplace expansion along rows, memoized on the set of used columns.

    Works in any commutative ring (sympy domain elements, Python ints, numpy
    coefficient arrays with a multiplication supplied by the caller's types).
    There is no division, and structural zeros prune whole branches, which is
    what makes it fast on the sparse impedance matrices of vehicle models: for
    the 7-DOF full car it takes 0.4 s where ``DomainMatrix.det`` (Bareiss)
    takes 41 s and ``Matrix.det(method="bareiss")`` longer still.
    """
    n = len(rows)
    layer = {0: one}
    for r in range(n):
        nxt: dict = {}
        for mask, value in layer.items():
            for c in range(n):
                entry = rows[r][c]
                if mask >> c & 1 or entry == zero:
                    continue
                term = value * entry
                key = mask | (1 << c)
                # Sign of the permutation: parity of used columns to the right of c.
                if bin(mask >> (c + 1)).count("1") % 2:
                    term = -term
                nxt[key] = nxt[key] + term if key in nxt else term
        layer = nxt
    return layer.get((1 << n) - 1, zero)


def _ring_determinant(matrix: sp.Matrix) -> tuple[Any, Any]:
    """The determinant as an element of the matrix's own sympy domain, and that domain."""
    dm = DomainMatrix.from_Matrix(matrix)
    ring = dm.domain
    return minor_expansion(dm.to_list(), ring.zero, ring.one), ring


def determinant(matrix: sp.Matrix) -> sp.Expr:
    """Exact, expanded determinant of a polynomial matrix (see :func:`minor_expansion`)."""
    if matrix.rows == 0:
        return sp.S.One
    value, ring = _ring_determinant(matrix)
    return sp.expand(ring.to_sympy(value))


def determinant_poly(matrix: sp.Matrix) -> sp.Poly:
    """:func:`determinant` as a Poly in ``s``, built term by term from the ring element.

    ``sp.Poly(expr, s)`` re-parses the expanded expression and is the slow step
    for large models (5.5 s of the full car's 6 s denominator).  Over an integer
    or rational polynomial ring the ring element's terms are regrouped by their
    power of ``s`` into coefficients of the ring of the other symbols, the
    domain ``sp.Poly`` itself would choose (only the symbols that occur; ZZ when
    every coefficient is an integer): the full car's denominator in 0.6 s
    against 6.7 s for collecting sympy terms, the same Poly.  Other domains
    (fraction fields) collect sympy terms.
    """
    if matrix.rows == 0:
        return sp.Poly(1, s)
    value, ring = _ring_determinant(matrix)
    gens = getattr(ring, "symbols", ())
    if s not in gens or not hasattr(value, "terms"):
        return sp.Poly(sp.expand(ring.to_sympy(value)), s)
    at = gens.index(s)
    terms = value.terms()
    if ring.domain.is_ZZ or ring.domain.is_QQ:
        return _regrouped(terms, gens, at, ring.domain)
    groups: dict[int, list] = {}
    for monom, coeff in terms:
        term = sp.Mul(ring.domain.to_sympy(coeff), *[g**k for g, k in zip(gens, monom) if k and g != s])
        groups.setdefault(monom[at], []).append(term)
    return sp.Poly.from_dict({(k,): sp.Add(*terms) for k, terms in groups.items()}, s)


def _regrouped(terms: list, gens: tuple, at: int, ground: Any) -> sp.Poly:
    """A Poly in ``s`` over ``ground[used symbols]`` from the terms of an element of ``ground[gens]``."""
    used = [i for i, g in enumerate(gens) if i != at and any(monom[i] for monom, _ in terms)]
    if ground.is_QQ and all(c.denominator == 1 for _, c in terms):
        ground, terms = sp.ZZ, [(monom, sp.ZZ(int(c.numerator))) for monom, c in terms]
    if not used:
        return sp.Poly.from_dict({(monom[at],): c for monom, c in terms}, s, domain=ground)
    domain = ground[tuple(gens[i] for i in used)]
    groups: dict[int, dict] = {}
    for monom, coeff in terms:
        groups.setdefault(monom[at], {})[tuple(monom[i] for i in used)] = coeff
    return sp.Poly.from_dict({(k,): domain.ring.from_dict(d) for k, d in groups.items()}, s, domain=domain)


def impedance(lin: LinearModel) -> sp.Matrix:
    """``Z(s) = M s^2 + C s + K``, of the coordinates and internal states (see the module docstring)."""
    x = lin.extended()
    return (x.M * s**2 + x.C * s + x.K).applyfunc(sp.expand)


def input_column(lin: LinearModel, input_index: int) -> sp.Matrix:
    """``r_j(s) = B0[:, j] + B1[:, j] s`` (with the internal states' rows ``Hu + Hd s``)."""
    x = lin.extended()
    return (x.B0[:, input_index] + x.B1[:, input_index] * s).applyfunc(sp.expand)


def bordered(lin: LinearModel, output_index: int, input_index: int) -> sp.Matrix:
    """``[[Z, r_j], [-c_k^T, d_kj]]``, whose determinant is the numerator of ``y_k / u_j``."""
    Z = impedance(lin)
    x = lin.extended()
    r = input_column(lin, input_index)
    c = (x.Cq[output_index, :] + x.Cv[output_index, :] * s + x.Ca[output_index, :] * s**2)
    d = x.Du[output_index, input_index] + x.Dd[output_index, input_index] * s
    return Z.row_join(r).col_join((-c).row_join(sp.Matrix([[d]])))


class _Pairs(Mapping):
    """``(output_name, input_name) -> numerator Poly``, each derived when first read."""

    def __init__(self, tf: TransferFunctions) -> None:
        self._tf = tf
        self._cache: dict = {}

    def __getitem__(self, key: tuple[str, str]) -> sp.Poly:
        if key not in self._cache:
            output_name, input_name = key
            k, j = self._tf.outputs.index(output_name), self._tf.inputs.index(input_name)
            self._cache[key] = determinant_poly(bordered(self._tf.linear, k, j))
        return self._cache[key]

    def __iter__(self) -> Iterator[tuple[str, str]]:
        return ((y, u) for y in self._tf.outputs for u in self._tf.inputs)

    def __len__(self) -> int:
        return len(self._tf.outputs) * len(self._tf.inputs)


class TransferFunctions:
    """All input/output transfer functions of a model over one denominator.

    Attributes
    ----------
    linear : LinearModel
    inputs, outputs : tuple of str
    num : Mapping
        ``(output_name, input_name) -> sympy.Poly`` in ``s``, derived on first use.
    """

    def __init__(self, lin: LinearModel, model: Model) -> None:
        self.linear = lin
        self.inputs = tuple(u.name for u in model.inputs)
        self.outputs = tuple(y.name for y in model.outputs)
        self.coordinates = tuple(q.name for q in model.coordinates)
        self.num = _Pairs(self)

    @cached_property
    def den(self) -> sp.Poly:
        """``det(M s^2 + C s + K)`` (of the extended impedance with internal states)."""
        return determinant_poly(impedance(self.linear))

    def get(self, input_name: str, output_name: str) -> tuple[sp.Poly, sp.Poly]:
        """``(num, den)`` for one pair."""
        return self.num[(output_name, input_name)], self.den

    def expr(self, input_name: str, output_name: str) -> sp.Expr:
        """The transfer function as one sympy expression ``num/den``."""
        num, den = self.get(input_name, output_name)
        return num.as_expr() / den.as_expr()

    def coordinate_num(self, coordinate: str, input_name: str) -> sp.Poly:
        """Cramer numerator of a coordinate: ``det Z`` with its column replaced by ``r_j``."""
        i, j = self.coordinates.index(coordinate), self.inputs.index(input_name)
        Z = impedance(self.linear)
        Z[:, i] = input_column(self.linear, j)
        return determinant_poly(Z)

    def _repr_latex_(self) -> str:
        """Jupyter: the denominator and the first transfer functions (:mod:`symveh.rich_display`)."""
        from symveh.rich_display import transfer_latex

        return transfer_latex(self)


def transfer_functions(lin: LinearModel, model: Model) -> TransferFunctions:
    """Every input/output transfer function of ``model`` (derived lazily, pair by pair)."""
    return TransferFunctions(lin, model)


def state_space_transfer(ss, input_index: int) -> tuple[sp.Matrix, sp.Expr]:
    """``C (sI - A)^-1 B + D`` for one input column, as ``(numerators, det(sI - A))``.

    Cramer's rule on ``sI - A``, which in sympy is far faster than ``LUsolve``
    followed by ``cancel`` (0.3 s against 9.7 s for the quarter car's outputs).
    """
    n = ss.A.shape[0]
    shifted = s * sp.eye(n) - ss.A
    det = determinant(shifted)
    cols = []
    for i in range(n):
        Mi = shifted.copy()
        Mi[:, i] = ss.B[:, input_index]
        cols.append(determinant(Mi))
    return ss.C * sp.Matrix(cols) + ss.D[:, input_index] * det, det
