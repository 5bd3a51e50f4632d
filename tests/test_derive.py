"""Newton and Lagrange forms: agreement for every model, and a clear report when they differ."""

from __future__ import annotations

import numpy as np
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from symveh import ModelSpec, derive, load_model, t


def test_newton_and_lagrange_agree_for_every_model(model):
    assert derive(model).agreement.agree, derive(model).agreement.describe()


def test_mass_matrices_of_both_forms_are_equal(model):
    d = derive(model)
    assert (d.newton.mass_matrix - d.lagrange.mass_matrix).applyfunc(sp.simplify) == sp.zeros(*d.newton.mass_matrix.shape)


positive = st.floats(min_value=0.1, max_value=1e3, allow_nan=False)


@settings(max_examples=30, deadline=None)
@given(params=st.lists(positive, min_size=6, max_size=6), state=st.lists(st.floats(-1, 1), min_size=8, max_size=8))
def test_quarter_car_forms_agree_numerically_at_random_points(params, state):
    model = load_model("quarter_car")
    d = derive(model)
    sym = d.symbols
    values = dict(zip([p.symbol for p in model.params], params))
    values.update(zip([*sym.q, *sym.qd, *sym.qdd, *sym.u, *sym.ud], state))
    newton = np.array([float(sym.to_plain(r).xreplace(values)) for r in d.newton.residuals])
    lagrange = np.array([float(sym.to_plain(r).xreplace(values)) for r in d.lagrange.residuals])
    assert np.allclose(newton, lagrange, rtol=1e-12, atol=1e-9)


def _quarter_car_with_a_sign_error():
    spec = ModelSpec("broken", "Quarter car with a damper sign error in the Newton form")
    m_s, m_u = spec.param("m_s", 227.0, "kg", "sprung mass"), spec.param("m_u", 22.7, "kg", "unsprung mass")
    k_s, c_s = spec.param("k_s", 81000.0, "N/m", "spring"), spec.param("c_s", 7710.0, "N*s/m", "damper")
    k_t = spec.param("k_t", 350000.0, "N/m", "tyre")
    z_s, z_u = spec.coordinate("z_s", "m", "body"), spec.coordinate("z_u", "m", "wheel")
    z_r = spec.input("z_r", "m", "road")
    spec.newton(z_s, m_s * z_s.diff(t, 2), k_s * (z_u - z_s) + c_s * (z_u.diff(t) - z_s.diff(t)))
    # The damper force on the wheel has the wrong sign here.
    spec.newton(z_u, m_u * z_u.diff(t, 2), k_t * (z_r - z_u) - k_s * (z_u - z_s) + c_s * (z_u.diff(t) - z_s.diff(t)))
    spec.mass(m_s, z_s.diff(t))
    spec.mass(m_u, z_u.diff(t))
    spec.spring(k_s, z_s - z_u)
    spec.spring(k_t, z_u - z_r)
    spec.damper(c_s, z_s.diff(t) - z_u.diff(t))
    return spec.build()


def test_disagreement_names_the_equation_and_the_differing_terms():
    agreement = derive(_quarter_car_with_a_sign_error()).agreement
    assert not agreement.agree
    assert [d.coordinate for d in agreement.disagreements] == ["z_u"]
    z_s, z_u = sp.Function("z_s")(t), sp.Function("z_u")(t)
    c_s = sp.Symbol("c_s", positive=True)
    expected = sp.expand(-2 * c_s * (z_u.diff(t) - z_s.diff(t)))
    assert sp.expand(agreement.disagreements[0].difference - expected) == 0
    assert "equation of z_u" in agreement.describe() and "c_s" in agreement.describe()
