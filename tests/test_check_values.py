"""Checks that compare two derived forms decide by value: users' own nonlinear models pass, real errors fail.

The user models (tests/user_models) carry a progressive spring with a symbolic
exponent, a bump stop and a tyre that leaves the road, a square root of the
body's height, an air spring whose Lagrange side is a potential, and gravity in
every one; at rational parameter values their linearizations hold irrational
powers, which no longer fail the Cramer check for being spelled differently.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import sympy as sp
from conftest import ROOT

from symveh import derive, load_model
from symveh.check_context import CheckContext
from symveh.checks import (
    _run_checks,
    check_cramer_vs_state_space,
    check_generated_code,
    check_linearization,
    check_newton_lagrange,
    run_checks,
)
from symveh.cli.main import main
from symveh.derivation import Derivation
from symveh.value_agreement import TOLERANCE, compare_values, is_exact

USER = ROOT / "tests" / "user_models"
#: The user models that must pass every check, and how each one's Cramer check decides.
CRAMER = {"progressive_exponent": "numerically to 1e-30 at 4 random points", "bump_stop": "numerically to 1e-30",
          "strut_sqrt": "numerically to 1e-30", "air_spring": "numerically to 1e-30", "nl_quarter": "numerically to 1e-30",
          "piecewise_tyre": "exact rational arithmetic"}
PASSING = tuple(CRAMER)


@pytest.fixture(scope="module")
def models():
    """Each user model and its derivation, loaded once."""
    return {name: load_model(str(USER / f"{name}.py")) for name in (*PASSING, "wrong_air_spring")}


@pytest.mark.parametrize("name", PASSING)
def test_every_check_passes_on_a_users_nonlinear_model(models, name):
    outcomes = run_checks(models[name])
    assert [o.name for o in outcomes] == ["newton_lagrange", "cramer_vs_state_space", "generated_vs_symbolic"]
    assert all(o.passed for o in outcomes), [o.detail for o in outcomes if not o.passed]
    cramer = next(o for o in outcomes if o.name == "cramer_vs_state_space")
    # Irrational powers or square roots at the point: decided numerically, and the detail says so.
    assert CRAMER[name] in cramer.detail, cramer.detail


@pytest.mark.parametrize("name", PASSING)
def test_the_value_comparisons_pass_at_other_seeds(models, name):
    d = derive(models[name])
    for seed in (1, 2, 3):
        for check in (check_newton_lagrange, check_cramer_vs_state_space):
            passed, detail = check(d, seed)
            assert passed, (check.__name__, seed, detail)


def test_the_cramer_check_compares_nonzero_values_near_the_equilibrium(models):
    # Far from the solved equilibrium the tyre of nl_quarter is in the air and every transfer
    # function is zero; the points sit at the equilibrium, so none is zero against zero.
    passed, detail = check_cramer_vs_state_space(derive(models["nl_quarter"]))
    assert passed and "zero at every point" not in detail


def test_air_spring_newton_and_lagrange_are_equal_by_value_not_by_expansion(models):
    d = derive(models["air_spring"])
    rn, rl = d.newton.residuals[0], d.lagrange.residuals[0]
    assert sp.expand(rn - rl) != 0  # so the value comparison is what decides
    passed, detail = check_newton_lagrange(d)
    assert passed and f"numerically to {TOLERANCE:.0e}" in detail, detail


def test_a_piecewise_potential_is_compared_on_both_sides_of_contact(models, tmp_path):
    d = derive(models["piecewise_tyre"])
    passed, detail = check_newton_lagrange(d)
    assert passed and "exact rational arithmetic" in detail
    # Half the tyre's potential: wrong only in contact, which the random points must visit.
    source = (USER / "piecewise_tyre.py").read_text()
    wrong = source.replace("k_t * deflection**2 / 2, deflection > 0", "k_t * deflection**2 / 4, deflection > 0")
    assert wrong != source
    (tmp_path / "wrong_tyre.py").write_text(wrong)
    for seed in (0, 1, 2):
        passed, detail = check_newton_lagrange(derive(load_model(str(tmp_path / "wrong_tyre.py"))), seed)
        assert not passed and detail.startswith("equation of z_u"), (seed, detail)


@pytest.mark.filterwarnings("ignore::symveh.numeric.forms.UncheckedFormsWarning")
def test_a_wrong_lagrange_form_fails_newton_lagrange_and_nothing_else(models):
    outcomes = run_checks(models["wrong_air_spring"])
    failed = [o for o in outcomes if not o.passed]
    assert [o.name for o in failed] == ["newton_lagrange"]
    assert "equation of z_s" in failed[0].detail and "numerically to 1e-30" in failed[0].detail


@pytest.mark.filterwarnings("ignore::symveh.numeric.forms.UncheckedFormsWarning")
def test_check_command_exits_1_on_the_wrong_model_and_0_on_the_right_one(capsys):
    assert main(["check", str(USER / "wrong_air_spring.py"), "--seed", "4"]) == 1
    assert "newton_lagrange          FAIL" in capsys.readouterr().out
    assert main(["check", str(USER / "progressive_exponent.py"), "--seed", "4"]) == 0
    assert "0 failed" in capsys.readouterr().out


def test_check_refuses_a_seed_that_is_not_a_nonnegative_integer(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["check", str(USER / "air_spring.py"), "--seed", "-1"])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "--seed takes a nonnegative integer" in err and "Traceback" not in err


class _Skewed:
    """A transfer-function table whose z_s numerators are off by one part in 10^20."""

    def __init__(self, honest):
        self.honest = honest

    def get(self, u, y):
        num, den = self.honest.get(u, y)
        return (num * (1 + sp.Rational(1, 10**20)) if y == "z_s" else num), den


def _with(d: Derivation, **attrs) -> Derivation:
    other = Derivation.__new__(Derivation)
    other.__dict__.update(d.__dict__, **attrs)
    return other


def test_the_numeric_cramer_check_catches_one_part_in_1e20(models):
    d = derive(models["progressive_exponent"])
    passed, detail = check_cramer_vs_state_space(_with(d, transfer=_Skewed(d.transfer)))
    assert not passed and "r -> z_s" in detail and "relative difference 1.0e-20" in detail, detail


def test_a_linear_model_is_still_decided_in_exact_rational_arithmetic():
    d = derive(load_model("quarter_car"))
    passed, detail = check_cramer_vs_state_space(d)
    assert passed and "exact rational arithmetic" in detail
    passed, detail = check_cramer_vs_state_space(_with(d, transfer=_Skewed(d.transfer)))
    assert not passed and "exact rational arithmetic" in detail


def test_a_wrong_linearization_fails_by_value_and_names_the_equation():
    d = derive(load_model("quarter_car"))
    lin = d.linear
    K = lin.K.copy()
    K[0, 0] = K[0, 0] * sp.sqrt(1 + sp.Rational(1, 10**12))  # irrational: decided numerically
    passed, detail = check_linearization(_with(d, linear=dataclasses.replace(lin, K=K, exact=False)))
    assert not passed and "numerically to 1e-30" in detail
    assert detail.startswith(f"linearization differs from the linear equations of {d.model.coordinates[0].name}")
    honest = check_linearization(_with(d, linear=dataclasses.replace(lin, exact=False)))
    assert honest == (True, "linear model reproduced exactly (exact rational arithmetic at 4 random points)")


class _WrongStiffness:
    """The generated module with its stiffness matrix off by one part in 10^9."""

    def __init__(self, module):
        self.module = module

    def __getattr__(self, name):
        return getattr(self.module, name)

    def stiffness_matrix(self, **params):
        return np.asarray(self.module.stiffness_matrix(**params)) * (1 + 1e-9)


def test_a_wrong_generated_code_path_fails_generated_vs_symbolic(models, monkeypatch):
    import symveh.checks as checks

    model = models["bump_stop"]
    honest = checks.load_generated
    monkeypatch.setattr(checks, "load_generated", lambda m: _WrongStiffness(honest(m)))
    outcomes = _run_checks(model, derive(model))
    assert [o.name for o in outcomes if not o.passed] == ["generated_vs_symbolic"]
    passed, detail = check_generated_code(derive(model))
    assert not passed and "largest relative error 1.0e-09 (tolerance 1e-12" in detail, detail


def test_compare_values_exact_numeric_and_the_norm_floor():
    x, n = sp.Symbol("x", positive=True), sp.Symbol("n", positive=True)
    pts = [{x: sp.Rational(131, 250), n: sp.Rational(459, 500)}, {x: sp.Rational(7, 3), n: sp.Rational(3, 2)}]
    # Equal powers spelled apart: irrational at the points, equal numerically.
    decision, _ = compare_values([((x**2 / 4) ** n, x ** (2 * n) / 2 ** (2 * n))], pts)
    assert not decision.exact and decision.equal
    # Off by one part in 1e25: found.
    decision, _ = compare_values([((x**2 / 4) ** n, (1 + sp.Rational(1, 10**25)) * x ** (2 * n) / 4**n)], pts)
    assert not decision.equal and 5e-26 < decision.worst < 2e-25
    # Rational values: exact, and an exact zero against sqrt(2)^2 - 2 (numerically a residue) is no difference.
    decision, worst = compare_values([(x**2 - 1, (x - 1) * (x + 1)), (sp.S(0), x * (sp.sqrt(2) ** 2 - 2))], pts)
    assert decision.equal and worst == [0.0, 0.0]
    assert is_exact(sp.Rational(1, 3) + 2 * sp.I) and not is_exact(sp.sqrt(2) + 1)


def test_a_models_own_check_compares_a_closed_form_by_value():
    context = CheckContext(derive(load_model("quarter_car")))
    k_s, k_t = (p.symbol for p in context.model.params if p.name in ("k_s", "k_t"))
    # sqrt of a square does not expand to its root; at rational points it is rational, so exact.
    root = sp.sqrt(k_s**2 + 2 * k_s * k_t + k_t**2)
    assert sp.expand(root - (k_s + k_t)) != 0
    assert context.equal(root, k_s + k_t) == (True, "exact rational arithmetic at 4 random points")
    assert context.equal(sp.Matrix([[k_s, 0], [0, k_t]]), sp.diag(k_s, k_t)) == (True, "identical after expansion")
    ok, how = context.equal(sp.sqrt(k_s + k_t), sp.sqrt(k_s + k_t) * (1 + sp.Rational(1, 10**20)) + 0 * k_s)
    assert not ok and "numerically" in how


def test_points_outside_a_real_forms_domain_are_skipped_not_failed():
    x, n = sp.Symbol("x", real=True), sp.Symbol("n", positive=True)
    # Equal for x > 0; for x < 0 the right side is complex (another branch), the left real.
    pts = [{x: sp.Rational(sign * k, 7), n: sp.Rational(5, 3)} for k, sign in ((3, -1), (4, -1), (5, 1), (9, 1))]
    pair = [((x**2) ** n, x ** (2 * n))]
    assert not compare_values(pair, pts)[0].equal
    decision, _ = compare_values(pair, pts, want=2, real=True)
    assert decision.equal and (decision.points, decision.tried) == (2, 4)
    undecided, _ = compare_values(pair, pts[:2], want=2, real=True)
    assert not undecided.equal and undecided.how().startswith("undecided: none of 2 random points")
