"""Two values of opposite sign settle sympy's sign queries; the replacement built on them is sympy's xreplace."""

from __future__ import annotations

import random

import pytest
import sympy as sp

from symveh.derivation import derive
from symveh.signs import takes_both_signs, xreplace

z, theta = sp.symbols("z theta", real=True)
d, a = sp.symbols("d a", positive=True)
c = sp.Symbol("c", nonnegative=True)
k = sp.Symbol("k", integer=True)


@pytest.mark.parametrize("expr", [
    1 - z / d + a * sp.sin(theta) / d,           # a suspension spring's argument
    c * z - 1,                                    # zero at c = 0, both signs elsewhere
    sp.Rational(1, 3) - sp.exp(theta) + sp.log(d) * sp.cos(z),
    (1 - z) ** 3 * d + sp.pi * sp.Float("0.25"),
])
def test_an_expression_shown_to_take_both_signs_leaves_sympy_undecided(expr):
    assert takes_both_signs(expr)
    assert expr.is_positive is None and expr.is_nonpositive is None


@pytest.mark.parametrize("expr", [
    1 + d ** 2,                  # positive: sympy decides it
    -a * d,                      # negative
    z ** 2 + 1,                  # positive for every real z, though z has no sign
    k - 1,                       # an integer symbol: its values are not sampled
    sp.Function("f")(z) - 1,     # an unknown function: not evaluated
    sp.Integer(2),               # no symbols
])
def test_no_proof_is_claimed_where_there_is_none(expr):
    assert not takes_both_signs(expr)


def test_random_sums_agree_with_sympy_whenever_a_proof_is_found():
    """Every expression proved to take both signs is one sympy's assumptions cannot decide either way."""
    rng = random.Random(4)
    atoms = [z, theta, d, a, c, sp.sin(theta), sp.cos(z), d ** 2, 1 / d, sp.exp(z)]
    proved = 0
    for _ in range(40):
        expr = sum(sp.Rational(rng.randint(-3, 3), rng.randint(1, 3)) * rng.choice(atoms) * rng.choice(atoms)
                   for _ in range(rng.randint(1, 4))) + rng.randint(-2, 2)
        if takes_both_signs(expr):
            proved += 1
            assert expr.is_positive is None and expr.is_nonpositive is None, expr
    assert proved > 12


def test_inequalities_and_piecewise_laws_are_rebuilt_as_sympy_builds_them():
    f = sp.Function("f", real=True)(sp.Symbol("t"))
    law = sp.Piecewise((f * d, f - 1 >= 0), (f ** 2, f < -1), (0, True))
    for rule in ({f: z}, {f: 2}, {f: -3}, {f: sp.Rational(1, 2)}, {f: 0}):
        for expr in (f - d <= 0, f * d > 0, 0 < 1 + d * f ** 2, law, 3 * law + sp.sin(law),
                     (f > 0) & (d + f ** 2 > 0)):
            assert xreplace(expr, rule) == expr.xreplace(rule)


def test_plain_newton_form_and_its_rest_are_sympy_xreplace(model):
    """Each built-in model's equations in plain symbols, and at rest, equal sympy's own substitution."""
    dv = derive(model)
    sym = dv.symbols
    assert dv.plain_newton == dv.newton.residuals.xreplace(sym.mapping)
    rest = {s: 0 for s in (*sym.qd, *sym.qdd, *sym.u, *sym.ud, *sym.udd, *sym.wd)}
    residual = dv.plain_newton.col_join(dv.plain_first_order) if sym.w else dv.plain_newton
    assert dv.plain_at_rest == residual.xreplace(rest)
