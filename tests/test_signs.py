"""Two values of opposite sign settle sympy's sign queries exactly as sympy would."""

from __future__ import annotations

import random

import pytest
import sympy as sp

from symveh.signs import takes_both_signs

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
