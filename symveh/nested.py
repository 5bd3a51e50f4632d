"""Compact exact transfer functions by eliminating the "leaf" coordinates (a Schur complement).

In a vehicle model each unsprung mass couples only to the body.  Order the
impedance matrix as ``Z = [[Z_bb, Z_bu], [Z_ub, diag(z_j)]]`` (body, then
leaves) and eliminate the leaves::

    S(s)    = Z_bb - sum_j Z_bj Z_jb / z_j          (body impedance seen through the wheels)
    det Z   = prod_j z_j * det S

For an output ``y = c^T q + d u`` and an input column ``r``::

    r~ = r_b - sum_j Z_bj r_j / z_j
    c~ = c_b - sum_j c_j Z_jb / z_j
    y/u = c~^T adj(S) r~ / det S + d + sum_j c_j r_j / z_j

Every quantity is a short rational expression in ``s`` and the parameters,
exactly equal to the expanded Cramer polynomials of :mod:`symveh.transfer`
(the tests check it), and far shorter: for the 7-DOF full car the
characteristic polynomial is a product of four wheel factors and a 3x3
determinant instead of 2638 expanded terms.  :meth:`NestedForm.expand`
recovers the expanded polynomial on request.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import sympy as sp

from symveh.errors import SymvehError
from symveh.linear import LinearModel
from symveh.model import Model
from symveh.transfer import impedance, s


def leaf_coordinates(Z: sp.Matrix) -> list[int]:
    """Indices of coordinates that couple to none of each other (each only to the rest).

    Chosen greedily from the last coordinate back (vehicle models declare the
    body first, the wheels last); at least one coordinate stays in the core.
    """
    n = Z.rows
    leaves: list[int] = []
    for j in reversed(range(n)):
        if len(leaves) == n - 1:
            break
        if all(Z[j, k] == 0 and Z[k, j] == 0 for k in leaves):
            leaves.append(j)
    return sorted(leaves)


def _collect(expr: sp.Expr) -> sp.Expr:
    return sp.collect(sp.expand(expr), s)


@dataclass(frozen=True)
class NestedForm:
    """The Schur-complement form of a linear model's transfer functions (see the module docstring).

    Attributes
    ----------
    core, leaves : tuple of str
        Coordinate names kept in ``S`` and eliminated through their own ``z_j``.
    z : dict
        Leaf name -> its diagonal impedance ``z_j(s)``.
    S : sympy.Matrix
        ``Z_bb - sum_j Z_bj Z_jb / z_j``, entries unexpanded.
    """

    lin: LinearModel
    model: Model
    core: tuple[str, ...]
    leaves: tuple[str, ...]
    z: dict
    S: sp.Matrix

    @cached_property
    def det_S(self) -> sp.Expr:
        """``det S`` by cofactors on the unexpanded entries."""
        return self.S.det(method="berkowitz") if self.S.rows > 3 else _small_det(self.S)

    def characteristic(self) -> sp.Expr:
        """``det Z = prod_j z_j * det S``, nested and exact."""
        return sp.Mul(*self.z.values(), self.det_S, evaluate=False)

    def transfer(self, input: str, output: str) -> sp.Expr:
        """``output/input`` as ``c~^T adj(S) r~ / det S + d + sum_j c_j r_j / z_j`` (nested, exact)."""
        c_t, r_t, direct = self.parts(input, output)
        adj = self.S.adjugate(method="berkowitz") if self.S.rows > 3 else _small_adjugate(self.S)
        through = (c_t * adj * r_t)[0, 0]
        return through / self.det_S + direct if through != 0 else direct

    def parts(self, input: str, output: str) -> tuple[sp.Matrix, sp.Matrix, sp.Expr]:
        """``(c~^T, r~, direct)`` of :meth:`transfer`: the output row and input column reduced to the core.

        ``r~_i = r_i - sum_j Z_ij r_j / z_j`` and ``c~_i = c_i - sum_j c_j Z_ji / z_j``
        over the core coordinates; ``direct = d + sum_j c_j r_j / z_j``.
        """
        lin, model = self.lin, self.model
        j_in, k_out = model.input_index(input), model.output_index(output)
        names = [q.name for q in (*model.coordinates, *model.states)]   # internal states extend Z
        core = [names.index(c) for c in self.core]
        leaves = [names.index(c) for c in self.leaves]
        Z = impedance(lin)
        x = lin.extended()
        r = x.B0[:, j_in] + x.B1[:, j_in] * s
        c = x.Cq[k_out, :] + x.Cv[k_out, :] * s + x.Ca[k_out, :] * s**2
        d = x.Du[k_out, j_in] + x.Dd[k_out, j_in] * s
        zs = [self.z[names[j]] for j in leaves]
        r_t = sp.Matrix([r[i] - sum((Z[i, j] * r[j] / zj for j, zj in zip(leaves, zs)), sp.S.Zero) for i in core])
        c_t = sp.Matrix([[c[i] - sum((c[j] * Z[j, i] / zj for j, zj in zip(leaves, zs)), sp.S.Zero) for i in core]])
        direct = d + sum((c[j] * r[j] / zj for j, zj in zip(leaves, zs)), sp.S.Zero)
        return c_t, r_t, direct

    def expand(self, expr: sp.Expr) -> tuple[sp.Poly, sp.Poly]:
        """Numerator and denominator polynomials in ``s`` of a nested expression (slow for large models)."""
        num, den = sp.fraction(sp.cancel(sp.together(expr)))
        return sp.Poly(sp.expand(num), s), sp.Poly(sp.expand(den), s)


def _small_det(S: sp.Matrix) -> sp.Expr:
    if S.rows == 1:
        return S[0, 0]
    if S.rows == 2:
        return S[0, 0] * S[1, 1] - S[0, 1] * S[1, 0]
    return sum((S[0, j] * _cofactor(S, 0, j) for j in range(3) if S[0, j] != 0), sp.S.Zero)


def _cofactor(S: sp.Matrix, i: int, j: int) -> sp.Expr:
    minor = S.minor_submatrix(i, j)
    return (-1) ** (i + j) * _small_det(minor) if minor.rows else sp.S.One


def _small_adjugate(S: sp.Matrix) -> sp.Matrix:
    n = S.rows
    if n == 1:
        return sp.Matrix([[1]])
    return sp.Matrix(n, n, lambda i, j: _cofactor(S, j, i))


def nested_form(lin: LinearModel, model: Model) -> NestedForm:
    """Eliminate the leaf coordinates of ``lin`` (see the module docstring).

    Raises
    ------
    SymvehError
        When no coordinate can be eliminated (every coordinate couples to every other).
    """
    Z = impedance(lin)
    names = [q.name for q in (*model.coordinates, *model.states)]
    leaves = leaf_coordinates(Z)
    if not leaves:
        raise SymvehError(f"model {model.name!r} has no coordinate that couples only to the others; "
                          "its transfer functions have no nested form beyond the expanded one.")
    core = [i for i in range(Z.rows) if i not in leaves]
    z = {names[j]: _collect(Z[j, j]) for j in leaves}

    def entry(a: int, b: int) -> sp.Expr:
        # Leaves with equal impedances (the two front wheels) share one fraction; summing their
        # numerators first shows the cancellations of a symmetric car (S[z, phi] = 0).
        groups: dict = {}
        for j in leaves:
            groups[z[names[j]]] = groups.get(z[names[j]], sp.S.Zero) + Z[core[a], j] * Z[j, core[b]]
        out = _collect(Z[core[a], core[b]])
        for zj, numerator in groups.items():
            numerator = sp.factor(sp.expand(numerator))
            if numerator != 0:
                out -= numerator / zj
        return out

    S = sp.Matrix(len(core), len(core), entry)
    return NestedForm(lin, model, tuple(names[i] for i in core), tuple(names[j] for j in leaves), z, S)


def describe(nf: NestedForm, input: str, output: str) -> tuple[list[str], dict]:
    """Text lines and a JSON-ready dict of the nested form of ``output/input`` (the ``tf --nested`` view)."""
    from symveh import text_layout as tl

    G = nf.transfer(input, output)
    width = tl.line_width()
    lines = tl.prose(f"{output}/{input} of {nf.model.name}, nested (exact; the coordinates {', '.join(nf.leaves)} "
                     f"eliminated through their own impedances z_j):", width)
    for name, expr in nf.z.items():
        lines += tl.equation(f"Z[{name},{name}](s)", tl.poly_lines(sp.Poly(expr, s), width - 20), width=width)
    lines.append(f"  S(s) = Z_bb - sum_j Z_bj Z_jb / z_j over ({', '.join(nf.core)}):")
    for a, row in enumerate(nf.core):
        for b, col in enumerate(nf.core):
            if nf.S[a, b] != 0 and b >= a:
                lines += tl.equation(f"S[{row},{col}]", nf.S[a, b], indent="    ", width=width)
    lines.append(f"  det Z = {' * '.join(f'Z[{name},{name}]' for name in nf.z)} * det S")
    lines += tl.equation(f"{output}/{input}", G, width=width)
    lines.append(f"  ({sp.count_ops(G)} operations; the expanded form is given by `symveh tf` without --nested)")
    data = {
        "leaves": list(nf.leaves), "core": list(nf.core),
        "z": {name: str(expr) for name, expr in nf.z.items()},
        "S": [[str(nf.S[a, b]) for b in range(nf.S.cols)] for a in range(nf.S.rows)],
        "det_Z": " * ".join(f"Z[{name},{name}]" for name in nf.z) + " * det(S)",
        "transfer_function": str(G),
        "operations": int(sp.count_ops(G)),
    }
    return lines, data
