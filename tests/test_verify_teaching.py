"""verify as a teacher uses it: textbook forms with parameters set, aliases, conventions, sign errors.

The reference expressions are the textbook forms, typed here as a student
would; symveh derives the other side.
"""

from __future__ import annotations

import pytest
from busy import busy_cores  # noqa: F401
from conftest import ROOT

from symveh import ModelSpec, SymvehError, load_model
from symveh.verify import verify

#: The quarter car's z_s/z_r without tyre damping, as textbooks print it.
TEXTBOOK_QC = ("k_t (c_s s + k_s) / (m_s m_u s^4 + c_s (m_s + m_u) s^3 + (k_s (m_s + m_u) + k_t m_s) s^2 "
               "+ c_s k_t s + k_s k_t)")
#: The stability factor for positive cornering stiffnesses (Gillespie): K = m (b C_R - a C_F) / (l^2 C_F C_R).
POSITIVE_K = "m (b C_R - a C_F)/(l^2 C_F C_R)"


@pytest.fixture(scope="module")
def models():
    return {name: load_model(name, ROOT) for name in ("quarter_car", "half_car", "bicycle")}


def test_a_textbook_form_without_tyre_damping_is_equal_with_c_t_set_to_zero(models):
    qc = models["quarter_car"]
    assert verify(qc, "tf:z_r->z_s", TEXTBOOK_QC).status == "not_equal"
    v = verify(qc, "tf:z_r->z_s", TEXTBOOK_QC, settings={"c_t": 0})
    assert v.status == "equal" and v.proof == "symbolic"
    assert "c_t = 0" in v.description and any("c_t = 0" in n for n in v.notes)
    # A value with a unit, in both sides: k_s = 20 kN/m makes the textbook form with k_s typed still equal.
    assert verify(qc, "tf:z_r->z_s", TEXTBOOK_QC, settings={"c_t": 0, "k_s": "20 kN/m"}).status == "equal"


def test_the_declared_wheelbase_alias_is_accepted(models):
    # REFERENCE R2: the static gain Z/y_f = b/l.
    assert verify(models["half_car"], "dc:y_f->z", "b/l").status == "equal"
    assert verify(models["half_car"], "dc:y_f->z", "a/l").status == "not_equal"


def test_the_convention_of_the_stiffnesses_is_chosen_and_named(models):
    bike = models["bicycle"]
    positive = verify(bike, "K", POSITIVE_K, convention="positive")
    assert positive.status == "equal" and any("positive convention" in n for n in positive.notes)
    # The same text read in the model's own (negative) convention is a sign error, and the hint names the option.
    derivative = verify(bike, "K", POSITIVE_K)
    assert derivative.sign_error and derivative.exit_code == 1
    assert any("--convention positive" in n for n in derivative.notes)
    # Set values follow the convention: a positive 600 N/deg under "positive".
    assert verify(bike, "K", POSITIVE_K, convention="positive", settings={"C_F": "600 N/deg"}).status == "equal"
    with pytest.raises(SymvehError, match="not positive"):
        verify(bike, "K", POSITIVE_K, convention="positive", settings={"C_F": "-600 N/deg"})
    with pytest.raises(SymvehError, match="declares no axle"):
        verify(models["quarter_car"], "K[0,1]", "-k_s", convention="positive")


def test_a_flipped_sign_is_called_a_sign_error_but_not_for_an_equation(models):
    qc = models["quarter_car"]
    v = verify(qc, "K[0,1]", "k_s")
    assert v.sign_error and not v.equal and "SIGN ERROR" in v.describe() and v.to_json()["sign_error"] is True
    # An equation times -1 is the same equation.
    same = verify(qc, "eom:z_s", "-(m_s z_s'' + k_s (z_s - z_u) + c_s (z_s' - z_u'))")
    assert same.equal and not same.sign_error


def test_a_set_value_is_held_to_the_parameter_constraint():
    smd = load_model("smd", ROOT)
    with pytest.raises(SymvehError, match="positive"):
        verify(smd, "zeta", "c/(2 sqrt(k m))", settings={"k": 0})
    # c may be zero: then the damping ratio is zero, and "0" is the textbook answer.
    assert verify(smd, "zeta", "0", settings={"c": 0}).status == "equal"


def test_the_command_line_takes_a_leading_minus_set_and_convention(cli):
    status, out, _ = cli("verify", "quarter_car", "K[0,1]", "-k_s")
    assert status == 0 and "EQUAL" in out
    status, out, _ = cli("verify", "quarter_car", "tf:z_r->z_s", TEXTBOOK_QC, "--set", "c_t=0")
    assert status == 0 and "EQUAL (proved symbolically)" in out
    status, out, _ = cli("verify", "bicycle", "K", POSITIVE_K, "--convention", "positive", "--json")
    assert status == 0 and '"equal": true' in out
    for args, message in [(("quarter_car", "K[0,1]"), "needs an expression"),
                          (("quarter_car", "K[0,1]", "-k_s", "--bogus"), "unrecognized arguments"),
                          (("quarter_car", "K[0,1]", "-k_s", "--set", "m_q=3"), "unknown parameter 'm_q'")]:
        status, out, err = cli("verify", *args)
        assert status == 2 and message in err and len(err.strip().splitlines()) == 1


def test_an_alias_is_an_expression_in_parameters_only():
    spec = ModelSpec("alias_check", "alias rules")
    a = spec.param("a", 1.0, "m", "front")
    x = spec.coordinate("x", "m", "position")
    assert spec.alias("twice", 2 * a, "m", "twice a") == 2 * a
    with pytest.raises(SymvehError, match="parameters only"):
        spec.alias("moving", a + x, "m", "a plus a signal")
    with pytest.raises(SymvehError, match="declared twice"):
        spec.alias("a", a, "m", "clashes with the parameter")


#: The teaching checks above, as (model, target, text, settings, convention): the verdict must not depend on load.
TEACHING_CASES = [
    ("quarter_car", "tf:z_r->z_s", TEXTBOOK_QC, {}, "derivative"),  # the slowest: about 1 CPU second, not equal
    ("quarter_car", "tf:z_r->z_s", TEXTBOOK_QC, {"c_t": 0}, "derivative"),
    ("quarter_car", "tf:z_r->z_s", TEXTBOOK_QC, {"c_t": 0, "k_s": "20 kN/m"}, "derivative"),
    ("half_car", "dc:y_f->z", "b/l", {}, "derivative"),
    ("half_car", "dc:y_f->z", "a/l", {}, "derivative"),
    ("bicycle", "K", POSITIVE_K, {}, "positive"),
    ("bicycle", "K", POSITIVE_K, {}, "derivative"),
    ("quarter_car", "K[0,1]", "k_s", {}, "derivative"),
    ("quarter_car", "eom:z_s", "-(m_s z_s'' + k_s (z_s - z_u) + c_s (z_s' - z_u'))", {}, "derivative"),
]


def _verdicts(models) -> list[tuple]:
    from symveh.cli.verify import CLI_TIME_LIMIT

    found = []
    for name, target, text, settings, convention in TEACHING_CASES:
        v = verify(models[name], target, text, settings=settings, convention=convention, seconds=CLI_TIME_LIMIT)
        found.append((name, target, v.status, v.proof, str(v.factor)))
    return found


@pytest.fixture(scope="module")
def idle_verdicts(models):
    """The teaching verdicts within the command line's default budget, without busy loops."""
    return _verdicts(models)


def test_the_teaching_checks_are_decided_within_the_default_budget(idle_verdicts):
    assert [v[2] for v in idle_verdicts] == ["not_equal", "equal", "equal", "equal", "not_equal", "equal", "factor",
                                            "factor", "factor"]


@pytest.mark.slow
def test_beside_busy_cores_the_teaching_verdicts_are_the_same(models, idle_verdicts, busy_cores, cli):  # noqa: F811
    assert _verdicts(models) == idle_verdicts
    # The command line with its default budget: the slowest check is still decided (exit 1: not equal), not refused.
    status, out, err = cli("verify", "quarter_car", "tf:z_r->z_s", TEXTBOOK_QC)
    assert (status, err) == (1, "") and "NOT EQUAL" in out
    assert all(p.poll() is None for p in busy_cores)  # the loops ran throughout
