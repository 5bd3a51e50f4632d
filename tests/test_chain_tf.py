"""Compact exact transfer functions (symveh.compact_tf) against numpy's state space and sympy's determinant."""

from __future__ import annotations

import json

import numpy as np
import pytest
import sympy as sp

from symveh.compact_tf import compact_pair, compact_transfer, sparse_determinant
from symveh.derivation import derive
from symveh.loader import load_model
from symveh.transfer import s
from tests.conftest import ROOT


def _spring_mass_system(edges: list[tuple[int, int]], n: int):
    """Z, r, c of masses joined by spring-damper pairs along ``edges`` (-1 is the moving base), distinct parameters.

    The base drives through the first edge's spring and damper; the output is the last mass's displacement.
    """
    masses = sp.symbols(f"m0:{n}", positive=True)
    Z, r = sp.zeros(n, n), sp.zeros(n, 1)
    for e, (a, b) in enumerate(edges):
        k, c = sp.symbols(f"k{e} c{e}", positive=True)
        link = k + c * s
        for i in (a, b):
            if i >= 0:
                Z[i, i] += link
        if a >= 0 and b >= 0:
            Z[a, b] -= link
            Z[b, a] -= link
        else:
            r[max(a, b)] += link
    for i, m in enumerate(masses):
        Z[i, i] += m * s**2
    c = sp.zeros(n, 1)
    c[n - 1] = 1
    return Z, r, c


def _state_space_response(Z, r, c, values, points):
    """c^T q / u at ``points`` from the numeric state space x = [q, q' - M^-1 B1 u] (numpy only)."""
    names = list(values)

    def numeric(expr):
        return np.array(sp.lambdify(names, expr, "numpy")(*values.values()), dtype=float)
    n = Z.rows
    M, C, K = (numeric(Z.diff(s, 2) / 2), numeric(Z.diff(s).subs(s, 0)), numeric(Z.subs(s, 0)))
    B0, B1 = numeric(r.subs(s, 0)), numeric(r.diff(s))
    Mi = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Mi @ K, -Mi @ C]])
    B = np.vstack([Mi @ B1, Mi @ (B0 - C @ Mi @ B1)])
    out = np.hstack([numeric(c.T), np.zeros((1, n))])
    return np.array([(out @ np.linalg.solve(p * np.eye(2 * n) - A, B))[0, 0] for p in points])


def _random_values(symbols, rng):
    scale = {"m": (1.0, 50.0), "k": (1e3, 1e5), "c": (10.0, 1e3)}
    return {x: rng.uniform(*scale[x.name[0]]) for x in symbols}


@pytest.mark.parametrize("edges", [
    [(-1, 0)] + [(i, i + 1) for i in range(11)],                                        # a 12-mass chain
    [(-1, 0), (0, 1), (1, 2), (2, 3), (1, 4), (4, 5), (0, 6), (6, 7), (5, 7)],           # 8 masses, branched, a loop
], ids=["chain12", "branched8"])
def test_compact_transfer_equals_the_numeric_state_space_at_random_points(edges):
    n = 1 + max(max(e) for e in edges)
    Z, r, c = _spring_mass_system(edges, n)
    tf = compact_transfer(Z, r, c)
    rng = np.random.default_rng(7)
    values = _random_values(tf.parameters, rng)
    points = np.concatenate([1j * rng.uniform(0.5, 200.0, 4), rng.uniform(-5, 5, 2) + 1j * rng.uniform(1, 50, 2)])
    got = tf.evaluate(points, **{x.name: v for x, v in values.items()})
    np.testing.assert_allclose(got, _state_space_response(Z, r, c, values, points), rtol=1e-8)
    # Size polynomial in the coordinates: a few steps per coordinate, not the exponential expansion.
    assert len(tf.num.steps) + len(tf.den.steps) <= 6 * n


def test_sparse_determinant_expands_to_sympys_determinant():
    Z, _, _ = _spring_mass_system([(-1, 0), (0, 1), (0, 2)], 3)
    line = sparse_determinant(Z)
    assert sp.expand(line.expanded() - Z.det(method="berkowitz")) == 0


def test_sparse_determinant_swaps_columns_when_no_diagonal_pivot_is_left():
    a, b, c = sp.symbols("a b c")
    A = sp.Matrix([[0, a, 0], [b, 0, 0], [0, 0, c]])
    assert sp.expand(sparse_determinant(A).expanded() - A.det()) == 0


def test_compact_pair_of_a_built_in_model_equals_its_expanded_transfer_function():
    model = load_model("quarter_car", ROOT)
    d = derive(model)
    tf = compact_pair(d.linear, model, "z_s", "z_r")
    num, den = tf.expand()
    expected = d.transfer.num[("z_s", "z_r")].as_expr() / d.transfer.den.as_expr()
    assert sp.cancel(num.as_expr() / den.as_expr() - expected) == 0


def _program_value(program: dict, names: dict, point: dict):
    """Value of one printed straight-line program at ``point``, parsed step by step with sympy (exact rationals)."""
    values = dict(point)
    for name, text in program["steps"]:
        values[name] = sp.parse_expr(text, local_dict=names).subs(values)
        names[name] = sp.Symbol(name)
    return sp.parse_expr(program["result"], local_dict=names).subs(values)


@pytest.mark.parametrize(("name", "input", "output"), [
    ("quarter_car", "z_r", "z_s"),
    ("half_car", "y_r", "front_deflection"),
    ("quarter_car_active", "U", "body_acceleration"),                   # an acceleration: feedthrough and s^2 terms
])
def test_cli_compact_form_re_evaluated_equals_the_expanded_transfer_function(cli, name, input, output):
    status, out, err = cli("tf", name, "--input", input, "--output", output, "--compact", "--json")
    assert status == 0, err
    data = json.loads(out)["compact"]
    rng = np.random.default_rng(3)
    point = {p: sp.Rational(int(rng.integers(1, 900)), int(rng.integers(1, 90))) for p in data["parameters"]}
    point["s"] = sp.Rational(int(rng.integers(1, 900)), 7) + sp.I * sp.Rational(int(rng.integers(1, 900)), 11)
    names = {p: sp.Symbol(p) for p in point}
    got = _program_value(data["numerator"], names, point) / _program_value(data["denominator"], names, point)
    num, den = derive(load_model(name, ROOT)).transfer.get(input, output)
    at = {x: point[x.name] for x in num.free_symbols | den.free_symbols}
    assert data["operations"] > 0
    assert sp.simplify(got - num.as_expr().subs(at) / den.as_expr().subs(at)) == 0     # exact rational arithmetic


def test_cli_compact_text_names_the_temporaries_and_the_pair(cli):
    status, out, err = cli("tf", "quarter_car", "--input", "z_r", "--output", "z_s", "--compact")
    assert status == 0, err
    assert "  z_s/z_r = N(s)/D(s)" in out and "    n1 = c_s*s + k_s + m_s*s**2" in out and "  D(s) = d1*d2" in out


@pytest.mark.parametrize(("args", "message"), [
    (("full_car_nl", "--input", "r_fl", "--output", "z", "--compact"), "numerically solved equilibrium"),
    (("quarter_car", "--input", "z_r", "--output", "z_s", "--compact", "--nested"), "give one of them"),
])
def test_cli_compact_refusals_are_one_sentence_and_exit_2(cli, args, message):
    status, out, err = cli("tf", *args)
    assert status == 2 and out == ""
    assert message in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err
