"""Nonlinear force laws: the one-sided power, progressive springs, asymmetric dampers, contact."""

import warnings

import numpy as np
import pytest
import sympy as sp
from sympy.printing.c import ccode
from sympy.printing.numpy import NumPyPrinter

from symveh.laws import OneSidedPower, asymmetric_damper, never_pulling, progressive_spring

x, n, k, d0 = sp.symbols("x n k d0", positive=True)
r = sp.Symbol("r", real=True)


def test_one_sided_power_evaluates_and_differentiates():
    assert OneSidedPower(4, sp.Rational(3, 2)) == 8 and OneSidedPower(-2, 3) == 0 and OneSidedPower(0, 2) == 0
    assert OneSidedPower(r, n).diff(r) == n * OneSidedPower(r, n - 1)
    assert OneSidedPower(x, n) == x**n  # known positive: the plain power
    assert OneSidedPower(r, n).func is OneSidedPower  # sign unknown: the guarded form stays


def test_numpy_printing_is_guarded_and_warning_free():
    source = NumPyPrinter().doprint(OneSidedPower(r, sp.Rational(5, 4)))
    f = eval("lambda r: " + source, {"numpy": np})
    values = np.array([-1.0, 0.0, 0.5, 2.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no nan from the unused branch
        got = f(values)
    assert np.allclose(got, [0.0, 0.0, 0.5**1.25, 2.0**1.25])
    assert "pow(r, 5.0/4.0)" in ccode(OneSidedPower(r, sp.Rational(5, 4)))


def test_progressive_spring_has_rate_k_at_its_reference_deflection():
    f = progressive_spring(k, d0, n, r)
    rate = f.diff(r)
    assert sp.simplify(rate.subs(r, d0) - k) == 0
    assert f.subs(r, -d0) == 0  # never pulls
    linear = progressive_spring(k, d0, 1, r)
    assert sp.simplify(linear.subs(r, 2 * d0) - 2 * k * d0) == 0


def test_asymmetric_damper_and_contact():
    c_c, c_r = sp.symbols("c_c c_r", positive=True)
    F = asymmetric_damper(c_c, c_r, r)
    assert F.subs(r, -2) == -2 * c_c and F.subs(r, 3) == 3 * c_r and F.diff(r).subs(r, 0) == c_c
    N = never_pulling(r - 1, r)
    assert N.subs(r, 3) == 2 and N.subs(r, sp.Rational(1, 2)) == 0 and N.subs(r, -1) == 0


def test_export_refuses_a_numerically_solved_operating_point(cli):
    # Formulas are refused there; the default export holds the numbers at the equilibrium.
    status, out, err = cli("export", "full_car_nl", "--lang", "c", "--form", "symbolic")
    assert status == 2 and "numerically solved equilibrium" in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("law", [OneSidedPower(r, 2)])
def test_latex(law):
    assert r"\left\langle r \right\rangle_{+}^{2}" == sp.latex(law)
