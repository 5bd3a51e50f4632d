"""``symveh verify``: hand algebra against the derivation, the restricted parser, the command line."""

from __future__ import annotations

import pytest
from conftest import ROOT

from symveh import SymvehError, derive, load_model
from symveh.verify import NUMERIC_POINTS, Target, expression_target, register_target, resolve_target, verify
from symveh.verify import targets as target_registry

QC = load_model("quarter_car", ROOT)
QB = load_model("quarter_bus", ROOT)
SMD = load_model("smd", ROOT)
HC = load_model("half_car", ROOT)

# The quarter bus denominator as REFERENCE model 3 writes it, unexpanded.
DELTA = "((M1 s^2 + B1 s + K1)(M2 s^2 + (B1+B2) s + K1 + K2) - (B1 s + K1)^2)"
GILLESPIE = ("sqrt(((k_f+k_r)/m + (k_f a^2 + k_r b^2)/J_y)/2 {sign} "
             "sqrt(((k_f+k_r)/m - (k_f a^2 + k_r b^2)/J_y)^2/4 + (k_r b - k_f a)^2/(m J_y)))")


@pytest.mark.parametrize(("model", "target", "text"), [
    (QC, "K[0,1]", "-k_s"),
    (QC, "K[z_u,z_u]", "k_s + k_t"),
    (QC, "M[1,1]", "m_u"),
    (QC, "A[p_z_u, z_u]", "-(k_s+k_t)/m_u"),
    (QC, "eom:z_s", "m_s z_s'' = k_s (z_u - z_s) + c_s (z_u' - z_s')"),
    (QC, "eom:z_u", "m_u z_u'' = k_t (z_r - z_u) + c_t (z_r' - z_u') - k_s (z_u - z_s) - c_s (z_u' - z_s')"),
    (QC, "T", "1/2 m_s z_s'^2 + m_u z_u'**2/2"),
    (QC, "ride_rate", "k_s k_t/(k_s+k_t)"),  # REFERENCE R7, springs in series
    (QB, "tf:U->Y1", f"((M1+M2) s^2 + B2 s + K2)/{DELTA}"),  # REFERENCE model 3, G1
    (QB, "tf:W->Y1", f"(-M1 B2 s^3 - M1 K2 s^2)/{DELTA}"),  # G2
    (QB, "dc:U->Y1", "1/K1"),
    (SMD, "wn", "sqrt(k/m)"),
    (SMD, "zeta", "c/(2 sqrt(k m))"),
    (SMD, "tf:F->x", "1/(m s^2 + c s + k)"),
    (SMD, "tf:F->velocity", "s/(m*s**2 + c*s + k)"),
    (SMD, "charpoly", "m s^2 + c s + k = 0"),
    (HC, "wn:0", GILLESPIE.format(sign="-")),
    (HC, "wn:1", GILLESPIE.format(sign="+")),
    (HC, "wn", GILLESPIE.format(sign="+")),
])
def test_equal_is_proved_symbolically(model, target, text):
    v = verify(model, target, text)
    assert (v.status, v.proof, v.exit_code) == ("equal", "symbolic", 0), v.describe()


def test_a_sign_is_named_and_fails_for_a_matrix_entry():
    v = verify(QC, "K[0,1]", "k_s")
    assert (v.status, v.factor, v.exit_code) == ("factor", -1, 1)
    assert "SIGN" in v.describe()


def test_an_equation_with_its_sides_swapped_is_the_same_equation():
    v = verify(QC, "eom:z_s", "k_s (z_u - z_s) + c_s (z_u' - z_s') = m_s z_s''")
    assert (v.status, v.factor, v.exit_code) == ("factor", -1, 0)


def test_a_normalized_characteristic_polynomial_is_equal_up_to_the_named_factor():
    text = ("s^4 + (c_s/m_u + c_s/m_s + c_t/m_u) s^3 + (k_s/m_u + k_s/m_s + k_t/m_u + c_s c_t/(m_s m_u)) s^2"
            " + (c_s k_t + c_t k_s)/(m_s m_u) s + k_s k_t/(m_s m_u)")
    v = verify(QC, "charpoly", text)
    assert v.status == "factor" and v.exit_code == 0
    m_s, m_u = QC.param("m_s").symbol, QC.param("m_u").symbol
    assert v.factor == 1 / (m_s * m_u)


def test_a_wrong_gain_is_equal_up_to_a_factor_but_fails():
    v = verify(QB, "tf:U->Y1", f"2((M1+M2) s^2 + B2 s + K2)/{DELTA}")
    assert (v.status, v.factor, v.exit_code) == ("factor", 2, 1)


def test_a_missing_damper_term_is_named_with_a_point_where_they_differ():
    v = verify(QC, "eom:z_u", "m_u z_u'' = k_t (z_r - z_u) - k_s (z_u - z_s) - c_s (z_u' - z_s')")
    assert v.status == "not_equal" and v.exit_code == 1
    c_t = QC.param("c_t").symbol
    assert v.difference is not None and v.difference.free_symbols >= {c_t}
    assert any("missing term in z_r'" in line for line in v.terms), v.terms
    assert any("z_u'" in line and "missing term c_t" in line for line in v.terms), v.terms
    yours, derived = v.values
    assert abs(yours - derived) > 0
    assert v.point["c_t"] > 0 and v.point["m_u"] > 0  # a physical point


def test_a_wrong_sign_is_named_term_by_term():
    v = verify(QC, "K[z_u,z_u]", "k_s - k_t")
    assert v.status == "not_equal"
    assert v.terms == ("term k_t has the wrong sign",)
    assert str(v.difference) == "-2*k_t"


def test_a_missing_numerator_term_of_a_transfer_function():
    v = verify(QB, "tf:W->Y1", f"(-M1 B2 s^3)/{DELTA}")
    assert v.status == "not_equal"
    assert "denominators agree" in v.terms
    assert any(line.startswith("numerator: missing term in s**2") and "K2*M1" in line for line in v.terms), v.terms


def test_a_missing_term_of_the_characteristic_polynomial():
    text = "m_s m_u s^4 + (c_s m_s + c_s m_u + c_t m_s) s^3 + (k_s m_s + k_s m_u + k_t m_s) s^2 + (c_s k_t + c_t k_s) s + k_s k_t"
    v = verify(QC, "charpoly", text)
    assert v.status == "not_equal" and v.exit_code == 1
    assert any("s**2" in line and "missing term c_s*c_t" in line for line in v.terms), v.terms


def test_the_other_natural_frequency_is_recognized():
    v = verify(HC, "wn:0", GILLESPIE.format(sign="+"))
    assert v.status == "not_equal"
    assert "yours equals wn:1 at this point" in v.terms


def test_wrong_frequency_of_a_4dof_model_is_refuted_numerically():
    model = load_model("half_car_4dof", ROOT)
    v = verify(model, "wn:0", "sqrt(k_f/m)")
    assert (v.status, v.proof) == ("not_equal", "numeric")
    assert "natural frequencies at this point" in v.terms[0]


def test_inconclusive_simplification_falls_back_to_numbers_and_says_so():
    # atan(x) + atan(1/x) = pi/2 for x > 0, which sympy's simplify does not prove.
    v = verify(QC, "K[0,0]", "2 k_s (atan(k_s) + atan(1/k_s))/pi")
    assert (v.status, v.proof, v.exit_code) == ("equal", "numeric", 0)
    assert "inconclusive" in v.notes[0]
    assert v.compared == NUMERIC_POINTS  # every required point was finite and compared
    assert f"at {NUMERIC_POINTS} random" in v.describe()
    # The same route refutes a near miss: atan(2/x) instead of atan(1/x).
    wrong = verify(QC, "K[0,0]", "2 k_s (atan(k_s) + atan(2/k_s))/pi")
    assert (wrong.status, wrong.proof, wrong.exit_code) == ("not_equal", "numeric", 1)
    assert wrong.point is not None and abs(wrong.values[0] - wrong.values[1]) > 1e-6 * abs(wrong.values[1])


def test_decimals_are_exact_and_implicit_multiplication_works():
    assert verify(QC, "T", "0.5 m_s z_s'^2 + 0.5m_u z_u'^2").status == "equal"
    assert verify(SMD, "tf:F->x", "1/(m s^2 + c s + k)").status == "equal"


@pytest.mark.parametrize("text", [
    "__import__('os').system('true')",
    "k_s.__class__",
    "k_s.real",
    "lambda x: x",
    "[k_s][0]",
    "k_s; k_t",
    "getattr(k_s, 'x')",
    "eval('1')",
    "k_q",
])
def test_unsafe_or_unknown_text_is_refused_listing_the_symbols(text):
    with pytest.raises(SymvehError) as err:
        verify(QC, "K[0,1]", text)
    message = str(err.value)
    assert message.startswith("cannot read")
    for name in ("c_s", "c_t", "k_s", "k_t", "m_s", "m_u"):
        assert name in message


def test_the_time_domain_namespace_lists_signals_and_primes():
    with pytest.raises(SymvehError, match=r"z_s''.*z_r'") as err:
        verify(QC, "eom:z_s", "m_s z_s''' = 0")
    assert "higher derivative" in str(err.value)
    with pytest.raises(SymvehError, match="prime"):
        verify(QC, "eom:z_s", "(z_s)' = 0")
    with pytest.raises(SymvehError, match="unknown name 's'"):
        verify(QC, "K[0,1]", "s k_s")


@pytest.mark.parametrize(("target", "text", "match"), [
    ("K[0,1]", "k_s = 1", "only for equations"),
    ("eom:z_s", "a = b = c", "unknown name"),
    ("eom:z_s", "z_s = = 0", "one '='"),
    ("K[0,1]", "(k_s", "never closed"),
    ("K[0,1]", "k_s)", "no matching"),
    ("K[0,1]", "k_s, k_t", "','"),
    ("K[0,1]", "", "empty"),
    ("K[0,1]", "k_s +", "well-formed"),
    ("K[0,1]", "k_s" + " + k_s" * 400, "limit"),
])
def test_malformed_expressions_get_one_clear_sentence(target, text, match):
    with pytest.raises(SymvehError, match=match):
        verify(QC, target, text)


@pytest.mark.parametrize(("target", "match"), [
    ("X[0,0]", "unknown target"),
    ("K[2,0]", "out of range"),
    ("K[z_r,0]", "does not name"),
    ("eom:z_r", "not a coordinate"),
    ("tf:z_s->travel", "unknown input"),
    ("wn:5", "natural frequencies"),
    ("zeta", "one-degree-of-freedom"),
])
def test_bad_targets_are_refused(target, match):
    with pytest.raises(SymvehError, match=match):
        verify(QC, target, "1")


def test_model_specific_targets_can_be_registered(monkeypatch):
    def half_k(d):
        return expression_target(d, "half_k", "half the spring rate", d.linear.K[0, 0] / 2)

    # A copy of smd's entry, restored afterwards: the registry is global.
    registry = target_registry.MODEL_TARGETS
    monkeypatch.setitem(registry, "smd", dict(registry.get("smd", {})))
    register_target("smd", "half_k", half_k)
    target = resolve_target(derive(SMD), "half_k")
    assert isinstance(target, Target)
    assert verify(SMD, "half_k", "k/2").status == "equal"
    assert verify(SMD, "half_k", "k").status == "factor"


def test_cli_exit_codes_and_json(cli):
    status, out, _ = cli("verify", "quarter_car", "K[0,1]", "--", "-k_s")  # -- before a leading minus
    assert status == 0 and "EQUAL" in out
    status, out, _ = cli("verify", "quarter_car", "K[1,1]", "k_s - k_t")
    assert status == 1 and "NOT EQUAL" in out and "wrong sign" in out
    status, out, err = cli("verify", "quarter_car", "K[0,1]", "__import__('os')")
    assert status == 2 and out == "" and err.count("\n") == 1 and "k_s" in err
    status, out, _ = cli("verify", "quarter_bus", "tf:U->Y1", f"((M1+M2) s^2 + B2 s + K2)/{DELTA}", "--json")
    import json

    data = json.loads(out)
    assert status == 0 and data["status"] == "equal" and data["equal"] is True and data["proof"] == "symbolic"
