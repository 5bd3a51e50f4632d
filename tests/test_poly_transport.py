"""Polynomials sent back from a budgeted worker arrive as the same Poly."""

from __future__ import annotations

import pickle

import sympy as sp

from symveh.poly_transport import pack_poly, unpack_poly

s, k, c, m = sp.symbols("s k c m")


def _roundtrip(value):
    return unpack_poly(pickle.loads(pickle.dumps(pack_poly(value))))


def test_a_poly_over_an_integer_ring_comes_back_equal_with_its_domain():
    poly = sp.Poly(m * s**2 + 3 * c * s + k**2 - 7, s, domain=sp.ZZ[k, c, m])
    back = _roundtrip(poly)
    assert back == poly and back.domain == poly.domain and back.gens == poly.gens


def test_a_poly_over_a_rational_ring_keeps_its_fractions():
    poly = sp.Poly(sp.Rational(3, 7) * m * s**3 - sp.Rational(1, 2) * k, s, domain=sp.QQ[k, m])
    back = _roundtrip(poly)
    assert back == poly and back.domain == sp.QQ[k, m]
    assert back.as_expr().coeff(s, 3) == sp.Rational(3, 7) * m


def test_anything_else_passes_unchanged():
    floats = sp.Poly(1.5 * s + k, s)
    assert _roundtrip(floats) == floats
    assert unpack_poly(("not", "a", "poly")) == ("not", "a", "poly")
    assert pack_poly(k + 1) == k + 1
