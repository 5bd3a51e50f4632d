"""Tyre elements: the Fiala force against an independent implementation of the TYR902 formulas, linear and load-sensitive tyres."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from scipy.optimize import brentq

from symveh.elements.tyres import FialaShape, FialaSlope, FialaTyre, LinearTyre, LoadSensitiveTyre
from symveh.handling.cornering import lateral_force

CALPHA = 800.0 * 180.0 / math.pi  # REFERENCE R10, N/deg -> N/rad
UMAX, UMIN, WIDTH = 1.0, 0.9, 0.245
TYRE = FialaTyre(CALPHA, UMAX, UMIN, WIDTH)


def fiala_reference(alpha: float, fz: float, calpha=CALPHA, umax=UMAX, umin=UMIN, width=WIDTH):
    """ADAMS TYR902 Fiala, pure side slip, written branch by branch from the documented formulas."""
    alpha = float(alpha)
    s = math.tan(alpha)
    u = umax - (umax - umin) * min(abs(s), 1.0)
    sign = (alpha > 0) - (alpha < 0)
    if calpha * abs(s) < 3 * u * fz:
        H = 1 - calpha * abs(s) / (3 * u * fz)
        return -u * fz * (1 - H**3) * sign, 2 * u * fz * (width / 2) * (1 - H) * H**3 * sign
    return -u * fz * sign, 0.0


ANGLES = np.radians(np.concatenate([-np.geomspace(1e-4, 40, 40)[::-1], [0.0], np.geomspace(1e-4, 40, 40)]))
LOADS = [500.0, 3700.0, 8000.0]


@pytest.mark.parametrize("fz", LOADS)
def test_fiala_force_matches_independent_formulas(fz):
    got = lateral_force(TYRE, ANGLES, fz)
    want = np.array([fiala_reference(a, fz)[0] for a in ANGLES])
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-9)


@pytest.mark.parametrize("fz", LOADS)
def test_fiala_aligning_moment_matches_independent_formulas(fz):
    alpha, load = sp.symbols("alpha F_z", real=True)
    f = sp.lambdify((alpha, load), TYRE.aligning_moment(alpha, load), "numpy")
    got = np.array([float(f(a, fz)) for a in ANGLES])
    want = np.array([fiala_reference(a, fz)[1] for a in ANGLES])
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-9)


def test_fiala_force_is_odd():
    for fz in LOADS:
        np.testing.assert_array_equal(lateral_force(TYRE, -ANGLES, fz), -lateral_force(TYRE, ANGLES, fz))


def test_fiala_slope_at_zero_is_calpha_at_every_load():
    alpha, load = sp.symbols("alpha F_z", positive=True)
    slope = sp.diff(TYRE.lateral_force(alpha, load), alpha).subs(alpha, 0)
    for fz in LOADS:
        assert float(slope.subs(load, fz)) == pytest.approx(-CALPHA, rel=1e-12)
        h = 1e-9  # the s|s| term bends the force by CALPHA h / (3 U F_z) relative
        numeric = (lateral_force(TYRE, h, fz) - lateral_force(TYRE, -h, fz)) / (2 * h)
        assert float(numeric) == pytest.approx(-CALPHA, rel=1e-5)


@pytest.mark.parametrize("fz", LOADS)
def test_fiala_saturates_at_the_friction_limit_at_the_critical_slip_angle(fz):
    # The critical angle solves CALPHA tan(a) = 3 U(a) F_z, U falling with the slip.
    def edge(a):
        return CALPHA * math.tan(a) - 3 * (UMAX - (UMAX - UMIN) * min(math.tan(a), 1.0)) * fz

    crit = brentq(edge, 1e-9, math.radians(80), xtol=1e-15)
    u = UMAX - (UMAX - UMIN) * math.tan(crit)
    assert float(lateral_force(TYRE, crit, fz)) == pytest.approx(-u * fz, rel=1e-9)
    beyond = np.linspace(crit * 1.01, math.radians(60), 20)
    u_beyond = UMAX - (UMAX - UMIN) * np.minimum(np.tan(beyond), 1)
    np.testing.assert_allclose(lateral_force(TYRE, beyond, fz), -u_beyond * fz, rtol=1e-12)
    # Below it the force stays inside the friction limit at that slip.
    below = np.linspace(crit * 0.01, crit * 0.99, 20)
    u_below = UMAX - (UMAX - UMIN) * np.tan(below)
    assert np.all(np.abs(lateral_force(TYRE, below, fz)) < u_below * fz)


def test_a_lifted_wheel_carries_no_force_and_no_nan():
    got = lateral_force(TYRE, ANGLES, -100.0)
    assert np.all(np.isfinite(got)) and np.max(np.abs(got)) < 1e-5


def test_fiala_shape_and_slope():
    z = sp.Symbol("z", real=True)
    assert FialaShape(z).diff(z) == FialaSlope(z)
    assert FialaShape(sp.Rational(1, 2)) == sp.Rational(7, 8) and FialaShape(3) == 1 and FialaShape(-3) == -1
    f, g = (sp.lambdify(z, e(z), "numpy") for e in (FialaShape, FialaSlope))
    x = np.linspace(-2, 2, 81)
    np.testing.assert_allclose(f(x), np.where(np.abs(x) < 1, 3 * x - 3 * x * np.abs(x) + x**3, np.sign(x)), atol=1e-15)
    np.testing.assert_allclose(g(x), np.where(np.abs(x) < 1, 3 * (1 - np.abs(x)) ** 2, 0.0), atol=1e-15)


def test_linear_and_load_sensitive_tyres():
    alpha = np.radians([-3.0, 0.0, 2.0])
    np.testing.assert_allclose(lateral_force(LinearTyre(50000.0), alpha, 1234.0), -50000.0 * alpha)
    tyre = LoadSensitiveTyre(50000.0, 4000.0, 0.7)
    for fz in (2000.0, 4000.0, 6000.0):
        np.testing.assert_allclose(lateral_force(tyre, alpha, fz), -50000.0 * (fz / 4000.0) ** 0.7 * alpha)
    # With n < 1 moving load across an axle lowers its total stiffness.
    both = lateral_force(tyre, 0.01, 3000.0) + lateral_force(tyre, 0.01, 5000.0)
    assert abs(both) < abs(2 * lateral_force(tyre, 0.01, 4000.0))
