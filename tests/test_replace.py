"""The memoized replacement is sympy's xreplace, on laws and on every built-in model's equations."""

from __future__ import annotations

import sympy as sp

from symveh.derivation import derive
from symveh.replace import xreplace

z = sp.Symbol("z", real=True)
d = sp.Symbol("d", positive=True)


def test_inequalities_and_piecewise_laws_are_rebuilt_as_sympy_builds_them():
    f = sp.Function("f", real=True)(sp.Symbol("t"))
    law = sp.Piecewise((f * d, f - 1 >= 0), (f ** 2, f < -1), (0, True))
    for rule in ({f: z}, {f: 2}, {f: -3}, {f: sp.Rational(1, 2)}, {f: 0}):
        memo = {}
        for expr in (f - d <= 0, f * d > 0, 0 < 1 + d * f ** 2, law, 3 * law + sp.sin(law),
                     (f > 0) & (d + f ** 2 > 0)):
            assert xreplace(expr, rule, memo) == expr.xreplace(rule)


def test_plain_newton_form_and_its_rest_are_sympy_xreplace(model):
    """Each built-in model's equations in plain symbols, and at rest, equal sympy's own substitution."""
    dv = derive(model)
    sym = dv.symbols
    assert dv.plain_newton == dv.newton.residuals.xreplace(sym.mapping)
    rest = {s: 0 for s in (*sym.qd, *sym.qdd, *sym.u, *sym.ud, *sym.udd, *sym.wd)}
    residual = dv.plain_newton.col_join(dv.plain_first_order) if sym.w else dv.plain_newton
    assert dv.plain_at_rest == residual.xreplace(rest)
