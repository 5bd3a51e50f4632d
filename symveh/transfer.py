"""Exact transfer functions from the DOF-sized impedance matrix.

``Z(s) = M s^2 + C s + K`` and the input column ``R(s) = B0 + B1 s``; Cramer's
rule with fraction-free determinants gives each coordinate as a ratio
of polynomials in ``s`` whose coefficients are polynomials in the parameters.
Outputs then follow from ``y = (Cq + Cv s + Ca s^2) q + (Du + Dd s) u``.  The
polynomials are kept exactly as this route gives them: no common factor is
cancelled and nothing is normalized.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp
from sympy.polys.matrices import DomainMatrix

from symveh.linear import LinearModel
from symveh.model import Model

#: The Laplace variable.
s = sp.Symbol("s")


@dataclass(frozen=True)
class TransferFunctions:
    """All input/output transfer functions of a model over one denominator.

    Attributes
    ----------
    den : sympy.Poly
        ``det(M s^2 + C s + K)``.
    num : dict
        ``(output_name, input_name) -> sympy.Poly`` in ``s``.
    coordinate_num : dict
        ``(coordinate_name, input_name) -> sympy.Poly`` (Cramer numerators).
    """

    den: sp.Poly
    num: dict
    coordinate_num: dict
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]

    def get(self, input_name: str, output_name: str) -> tuple[sp.Poly, sp.Poly]:
        """``(num, den)`` for one pair."""
        return self.num[(output_name, input_name)], self.den

    def expr(self, input_name: str, output_name: str) -> sp.Expr:
        """The transfer function as one sympy expression ``num/den``."""
        num, den = self.get(input_name, output_name)
        return num.as_expr() / den.as_expr()

    @property
    def max_num_degree(self) -> int:
        """The highest numerator degree over all pairs."""
        return max((p.degree() for p in self.num.values() if not p.is_zero), default=0)


def determinant(matrix: sp.Matrix) -> sp.Expr:
    """Exact determinant in sympy's polynomial domain (fraction-free elimination).

    ``Matrix.det(method="bareiss")`` works on general expressions and cancels
    at every step; :class:`~sympy.polys.matrices.DomainMatrix` works in the
    ring ``ZZ[s, parameters]`` directly.  Measured on half_car_4dof's 4x4
    impedance matrix: 0.08 s against 27 s.
    """
    if matrix.rows == 0:
        return sp.S.One
    dm = DomainMatrix.from_Matrix(matrix)
    return sp.expand(dm.domain.to_sympy(dm.det()))


def impedance(lin: LinearModel) -> sp.Matrix:
    """``Z(s) = M s^2 + C s + K``."""
    return (lin.M * s**2 + lin.C * s + lin.K).applyfunc(sp.expand)


def _poly(expr: sp.Expr) -> sp.Poly:
    return sp.Poly(sp.expand(expr), s)


def transfer_functions(lin: LinearModel, model: Model) -> TransferFunctions:
    """Every input/output transfer function by Cramer's rule on ``Z(s)``."""
    Z = impedance(lin)
    R = (lin.B0 + lin.B1 * s).applyfunc(sp.expand)
    den = determinant(Z)
    n = lin.dof
    coordinate_num = {}
    q_num = sp.zeros(n, R.cols)
    for j, u in enumerate(model.inputs):
        for i, q in enumerate(model.coordinates):
            Zi = Z.copy()
            Zi[:, i] = R[:, j]
            q_num[i, j] = determinant(Zi)
            coordinate_num[(q.name, u.name)] = _poly(q_num[i, j])
    out_map = (lin.Cq + lin.Cv * s + lin.Ca * s**2)
    feed = lin.Du + lin.Dd * s
    num = {}
    for k, y in enumerate(model.outputs):
        for j, u in enumerate(model.inputs):
            expr = sum((out_map[k, i] * q_num[i, j] for i in range(n)), sp.S.Zero) + feed[k, j] * den
            num[(y.name, u.name)] = _poly(expr)
    return TransferFunctions(
        den=_poly(den),
        num=num,
        coordinate_num=coordinate_num,
        inputs=tuple(u.name for u in model.inputs),
        outputs=tuple(y.name for y in model.outputs),
    )


def state_space_transfer(ss, input_index: int) -> tuple[sp.Matrix, sp.Expr]:
    """``C (sI - A)^-1 B + D`` for one input column, as ``(numerators, det(sI - A))``.

    Uses Cramer's rule with fraction-free determinants on ``sI - A``, which
    is far faster in sympy than ``LUsolve`` followed by ``cancel`` (0.3 s
    against 9.7 s for the quarter car's five outputs, before the switch to
    :func:`determinant`).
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
