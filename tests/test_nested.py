"""Nested (Schur complement) transfer functions: exact, and much shorter than the expanded ones."""

import json
import random

import pytest
import sympy as sp

from symveh import load_model
from symveh.derivation import derive
from symveh.errors import SymvehError
from symveh.nested import nested_form
from symveh.transfer import bordered, impedance, s


def _random_points(model, count, seed=3):
    """Exact rational points: equal values there prove nothing alone, several of them do with
    overwhelming probability (Schwartz-Zippel) for expressions this size."""
    rng = random.Random(seed)
    for _ in range(count):
        point = {p.symbol: sp.Rational(rng.randint(1, 10**4), rng.randint(1, 97)) for p in model.params}
        point[s] = sp.Rational(rng.randint(-10**3, 10**3), rng.randint(1, 97))
        yield point


@pytest.fixture(scope="module")
def full_car():
    model = load_model("full_car")
    d = derive(model)
    return model, d, nested_form(d.linear, model)


def test_full_car_eliminates_the_four_wheels(full_car):
    model, d, nf = full_car
    assert nf.leaves == ("z_fl", "z_fr", "z_rl", "z_rr") and nf.core == ("z", "theta", "phi")
    # Left/right symmetry shows in S itself: roll couples neither to heave nor to pitch.
    assert nf.S[0, 2] == 0 and nf.S[1, 2] == 0 and nf.S[2, 0] == 0


def test_full_car_characteristic_polynomial_is_exact_and_short(full_car):
    model, d, nf = full_car
    nested, expanded = nf.characteristic(), d.transfer.den.as_expr()
    for point in _random_points(model, 4):
        assert nested.xreplace(point) == expanded.xreplace(point)
    assert sp.count_ops(nested) * 20 < sp.count_ops(expanded)


@pytest.mark.parametrize(("name", "input", "output", "shorter"),
                         [("full_car", "r_fl", "z", 20), ("half_car_4dof", "y_f", "theta", 5)])
def test_nested_transfer_functions_equal_cramers_rule_at_exact_points(name, input, output, shorter):
    """Schur complement against Cramer's rule (a bordered determinant), both at exact rational points."""
    model = load_model(name)
    d = derive(model)
    nf = nested_form(d.linear, model)
    nested = nf.transfer(input, output)
    k, j = model.output_index(output), model.input_index(input)
    for point in _random_points(model, 4):
        cramer = bordered(d.linear, k, j).xreplace(point).det() / impedance(d.linear).xreplace(point).det()
        assert nested.xreplace(point) == cramer
    # Short: far fewer operations than the (shared) expanded denominator alone.
    assert sp.count_ops(nested) * shorter < sp.count_ops(d.transfer.den.as_expr())


@pytest.mark.parametrize(("name", "input", "output"), [
    ("quarter_car", "z_r", "body_acceleration"),
    ("quarter_bus", "U", "Y1"),
])
def test_nested_expands_to_the_cramer_polynomials(name, input, output):
    model = load_model(name)
    d = derive(model)
    nf = nested_form(d.linear, model)
    num, den = d.transfer.get(input, output)
    got_num, got_den = nf.expand(nf.transfer(input, output))
    # Equal as rational functions: cross-multiplied difference is identically zero.
    assert sp.expand(got_num.as_expr() * den.as_expr() - num.as_expr() * got_den.as_expr()) == 0
    char_num, char_den = nf.expand(nf.characteristic())
    assert char_den.as_expr() == 1 and sp.expand(char_num.as_expr() - den.as_expr()) == 0


def test_a_single_coordinate_has_no_nested_form():
    model = load_model("smd")
    with pytest.raises(SymvehError, match="no coordinate that couples only"):
        nested_form(derive(model).linear, model)


def test_cli_nested_json(cli):
    status, out, err = cli("tf", "full_car", "--input", "r_fl", "--output", "z", "--nested", "--json")
    assert status == 0, err
    data = json.loads(out)["nested"]
    assert data["leaves"] == ["z_fl", "z_fr", "z_rl", "z_rr"]
    assert data["operations"] < 1000
    expr = sp.sympify(data["transfer_function"])
    assert expr.free_symbols >= {sp.Symbol("k_t"), sp.Symbol("s")}
