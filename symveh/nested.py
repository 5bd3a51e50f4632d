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

Two leaves that also couple to each other, symmetrically (the two wheels of
an axle joined by an anti-roll bar: equal impedances ``z``, coupling ``q``), are
eliminated together through their common and opposed motions,
``Z_GG^-1 = (v+ v+^T / (z + q) + v- v-^T / (z - q)) / 2`` with ``v+- = (1, +-1)``:
two scalar impedances ``z +- q`` (the wheel pair's heave without the bar, its
roll with it), so a car with bars keeps its short form.

Every quantity is a short rational expression in ``s`` and the parameters,
exactly equal to the expanded Cramer polynomials of :mod:`symveh.transfer`
(the tests check it), and far shorter: for the 7-DOF full car the
characteristic polynomial is a product of four wheel factors and a 3x3
determinant instead of 5691 expanded terms.  :meth:`NestedForm.expand`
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


def leaf_groups(Z: sp.Matrix) -> list[tuple[int, ...]]:
    """Groups of coordinates eliminated together, each coupling only to the core and within itself.

    Chosen greedily from the last coordinate back (vehicle models declare the
    body first, the wheels last): a coordinate coupled to no chosen leaf is a
    leaf of its own, or a pair with a twin, a neighbour with the same impedance
    that couples to exactly the same other coordinates (two wheels joined by an
    anti-roll bar); at least one coordinate stays in the core.
    """
    n = Z.rows
    near = [{k for k in range(n) if k != j and (Z[j, k] != 0 or Z[k, j] != 0)} for j in range(n)]
    groups: list[tuple[int, ...]] = []
    taken: set[int] = set()
    for j in reversed(range(n)):
        if len(taken) >= n - 1:
            break
        if j in taken or near[j] & taken:
            continue
        group: tuple[int, ...] = (j,)
        if len(taken) + 2 <= n - 1:
            for k in sorted(near[j] - taken, reverse=True):
                if near[k] - {j} == near[j] - {k} and not near[k] & taken and _twins(Z, k, j):
                    group = (k, j)
                    break
        groups.append(group)
        taken |= set(group)
    return sorted(groups)


def _twins(Z: sp.Matrix, j: int, k: int) -> bool:
    """Whether coordinates j and k have equal impedances and couple symmetrically."""
    return sp.expand(Z[j, j] - Z[k, k]) == 0 and sp.expand(Z[j, k] - Z[k, j]) == 0


def leaf_coordinates(Z: sp.Matrix) -> list[int]:
    """Indices of the eliminated coordinates, every group of :func:`leaf_groups` together."""
    return sorted(j for group in leaf_groups(Z) for j in group)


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
        Leaf name -> its diagonal impedance ``z_j(s)``; for a twin pair
        ``"q1+q2"`` and ``"q1-q2"`` -> the impedances of its common and opposed motions.
    S : sympy.Matrix
        ``Z_bb - sum_j Z_bj Z_jb / z_j``, entries unexpanded.
    channels : tuple
        ``(names, N, label)`` per term of the elimination: the leaf's or twin
        pair's coordinates, the matrix ``N`` and the key of its impedance in
        ``z``, so that ``Z_GG^-1 = sum N / z[label]`` over its channels (empty:
        every leaf alone, ``N = [[1]]``).
    """

    lin: LinearModel
    model: Model
    core: tuple[str, ...]
    leaves: tuple[str, ...]
    z: dict
    S: sp.Matrix
    channels: tuple = ()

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
        Z = impedance(lin)
        x = lin.extended()
        r = x.B0[:, j_in] + x.B1[:, j_in] * s
        c = x.Cq[k_out, :] + x.Cv[k_out, :] * s + x.Ca[k_out, :] * s**2
        d = x.Du[k_out, j_in] + x.Dd[k_out, j_in] * s
        channels = self.channels or tuple(((c,), sp.Matrix([[1]]), c) for c in self.leaves)
        parts = [([names.index(c) for c in g], N, self.z[label]) for g, N, label in channels]

        def through_leaves(left, right) -> sp.Expr:
            # sum over channels of left_G N right_G / z (left_j right_j / z_j for a leaf alone)
            return sum(((sp.Matrix([[left(j) for j in g]]) * N * sp.Matrix([right(j) for j in g]))[0, 0] / zg
                        for g, N, zg in parts), sp.S.Zero)

        r_t = sp.Matrix([r[i] - through_leaves(lambda j, i=i: Z[i, j], lambda j: r[j]) for i in core])
        c_t = sp.Matrix([[c[i] - through_leaves(lambda j: c[j], lambda j, i=i: Z[j, i]) for i in core]])
        direct = d + through_leaves(lambda j: c[j], lambda j: r[j])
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


def _channels(Z: sp.Matrix, group: list[int], names: list[str]) -> list[tuple[list[int], sp.Matrix, str, sp.Expr]]:
    """``(indices, N, label, impedance)`` with ``Z_GG^-1 = sum N / impedance`` over a leaf or a twin pair."""
    if len(group) == 1:
        j = group[0]
        return [(group, sp.Matrix([[1]]), names[j], _collect(Z[j, j]))]
    (j, k), half = group, sp.Rational(1, 2)
    return [(group, half * sp.Matrix([[1, 1], [1, 1]]), f"{names[j]}+{names[k]}", _collect(Z[j, j] + Z[j, k])),
            (group, half * sp.Matrix([[1, -1], [-1, 1]]), f"{names[j]}-{names[k]}", _collect(Z[j, j] - Z[j, k]))]


def nested_form(lin: LinearModel, model: Model) -> NestedForm:
    """Eliminate the leaf coordinates of ``lin`` (see the module docstring).

    Raises
    ------
    SymvehError
        When no coordinate can be eliminated (every coordinate couples to every other).
    """
    Z = impedance(lin)
    names = [q.name for q in (*model.coordinates, *model.states)]
    blocks = [list(g) for g in leaf_groups(Z)]
    leaves = sorted(j for g in blocks for j in g)
    if not leaves:
        raise SymvehError(f"model {model.name!r} has no coordinate that couples only to the others; "
                          "its transfer functions have no nested form beyond the expanded one.")
    core = [i for i in range(Z.rows) if i not in leaves]
    channels = [channel for g in blocks for channel in _channels(Z, g, names)]
    z = {label: impedance_ for _, _, label, impedance_ in channels}

    def entry(a: int, b: int) -> sp.Expr:
        # Channels with equal impedances (the two front wheels) share one fraction; summing their
        # numerators first shows the cancellations of a symmetric car (S[z, phi] = 0).
        shared: dict = {}
        for g, N, _, zg in channels:
            term = (Z.extract([core[a]], g) * N * Z.extract(g, [core[b]]))[0, 0]
            shared[zg] = shared.get(zg, sp.S.Zero) + term
        out = _collect(Z[core[a], core[b]])
        for zg, numerator in shared.items():
            numerator = sp.factor(sp.expand(numerator))
            if numerator != 0:
                out -= numerator / zg
        return out

    S = sp.Matrix(len(core), len(core), entry)
    return NestedForm(lin, model, tuple(names[i] for i in core), tuple(names[j] for j in leaves), z, S,
                      tuple((tuple(names[j] for j in g), N, label) for g, N, label, _ in channels))


def _impedance_label(name: str) -> str:
    """``Z[q,q]`` of one leaf, ``Z[q1+q2]`` and ``Z[q1-q2]`` of a twin pair's motions."""
    return f"Z[{name}]" if "+" in name or "-" in name else f"Z[{name},{name}]"


def describe(nf: NestedForm, input: str, output: str) -> tuple[list[str], dict]:
    """Text lines and a JSON-ready dict of the nested form of ``output/input`` (the ``tf --nested`` view)."""
    from symveh import text_layout as tl

    G = nf.transfer(input, output)
    width = tl.line_width()
    lines = tl.prose(f"{output}/{input} of {nf.model.name}, nested (exact; the coordinates {', '.join(nf.leaves)} "
                     f"eliminated through their own impedances z_j):", width)
    for name, expr in nf.z.items():
        lines += tl.equation(f"{_impedance_label(name)}(s)", tl.poly_lines(sp.Poly(expr, s), width - 20), width=width)
    lines.append(f"  S(s) = Z_bb - sum_j Z_bj Z_jb / z_j over ({', '.join(nf.core)}):")
    for a, row in enumerate(nf.core):
        for b, col in enumerate(nf.core):
            if nf.S[a, b] != 0 and b >= a:
                lines += tl.equation(f"S[{row},{col}]", nf.S[a, b], indent="    ", width=width)
    lines.append(f"  det Z = {' * '.join(_impedance_label(name) for name in nf.z)} * det S")
    lines += tl.equation(f"{output}/{input}", G, width=width)
    lines.append(f"  ({sp.count_ops(G)} operations; the expanded form is given by `symveh tf --expanded`)")
    data = {
        "leaves": list(nf.leaves), "core": list(nf.core),
        "z": {name: str(expr) for name, expr in nf.z.items()},
        "S": [[str(nf.S[a, b]) for b in range(nf.S.cols)] for a in range(nf.S.rows)],
        "det_Z": " * ".join(_impedance_label(name) for name in nf.z) + " * det(S)",
        "transfer_function": str(G),
        "operations": int(sp.count_ops(G)),
    }
    return lines, data
