"""Exact transfer functions from the impedance matrix, against closed forms and the state space."""

from __future__ import annotations

import numpy as np
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from symveh import derive, load_model, numeric, s


def _syms(model):
    return {p.name: p.symbol for p in model.params}


def test_smd_transfer_function_is_one_over_the_impedance():
    model = load_model("smd")
    p = _syms(model)
    num, den = derive(model).transfer.get("F", "x")
    assert num.as_expr() == 1
    assert sp.expand(den.as_expr() - (p["m"] * s**2 + p["c"] * s + p["k"])) == 0


def test_quarter_car_road_to_body_is_the_textbook_ratio():
    model = load_model("quarter_car")
    p = _syms(model)
    m_s, m_u, k_s, c_s, k_t, c_t = (p[n] for n in ["m_s", "m_u", "k_s", "c_s", "k_t", "c_t"])
    num, den = derive(model).transfer.get("z_r", "z_s")
    # (k_s + c_s s)(k_t + c_t s) over det(M s^2 + C s + K), written out by hand.
    assert sp.expand(num.as_expr() - (k_s + c_s * s) * (k_t + c_t * s)) == 0
    hand_det = (m_s * s**2 + c_s * s + k_s) * (m_u * s**2 + (c_s + c_t) * s + k_s + k_t) - (c_s * s + k_s) ** 2
    assert sp.expand(den.as_expr() - hand_det) == 0
    # The polynomials are as the route gives them: leading coefficient m_s m_u, not normalized.
    assert den.LC() == m_s * m_u


def test_static_gain_of_road_to_body_is_one():
    model = load_model("quarter_car")
    num, den = numeric.tf_coefficients(model, "z_r", "z_s")
    assert np.isclose(num[-1] / den[-1], 1.0, rtol=1e-12)


positive = st.floats(min_value=0.2, max_value=5.0)


@settings(max_examples=25, deadline=None)
@given(scale=st.lists(positive, min_size=6, max_size=6), w=st.floats(0.1, 500.0))
def test_cramer_transfer_functions_equal_the_state_space_at_random_points(scale, w):
    model = load_model("quarter_car")
    params = {p.name: (p.default or 500.0) * f for p, f in zip(model.params, scale)}
    A, B, C, D = numeric.state_space_matrices(model, params)
    H = C @ np.linalg.solve(1j * w * np.eye(4) - A, B) + D
    for k, y in enumerate(model.outputs):
        num, den = numeric.tf_coefficients(model, "z_r", y.name, params)
        g = np.polyval(num, 1j * w) / np.polyval(den, 1j * w)
        assert np.isclose(g, H[k, 0], rtol=1e-7, atol=1e-12 * abs(H[k, 0]) + 1e-300), y.name


def test_cramer_check_catches_a_transfer_function_off_by_one_part_in_a_million():
    from symveh.checks import check_cramer_vs_state_space
    from symveh.derivation import Derivation

    d = derive(load_model("quarter_car"))
    honest = d.transfer

    class Skewed:
        def get(self, u, y):
            num, den = honest.get(u, y)
            return (num * sp.Rational(1000001, 1000000) if y == "z_s" else num), den

    assert check_cramer_vs_state_space(d)[0]
    skewed = Derivation.__new__(Derivation)
    skewed.__dict__.update(d.__dict__, transfer=Skewed())
    passed, detail = check_cramer_vs_state_space(skewed)
    assert not passed and "z_r -> z_s" in detail
