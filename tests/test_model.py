"""Model description: declarations, order, metadata and refusals of bad models."""

from __future__ import annotations

import pytest
import sympy as sp

from symveh import ModelSpec, SymvehError, t


def test_every_declared_thing_has_a_description_and_a_unit(model):
    for thing in (*model.params, *model.coordinates, *model.inputs, *model.outputs):
        assert thing.description.strip(), thing.name
        assert thing.unit.strip(), thing.name


def test_every_parameter_default_obeys_its_constraint(model):
    for p in model.params:
        assert p.admits(p.default), p.name


def test_quarter_car_declares_the_reference_names_in_order():
    from symveh import load_model

    qc = load_model("quarter_car")
    assert [p.name for p in qc.params] == ["m_s", "m_u", "k_s", "c_s", "k_t", "c_t"]
    assert [q.name for q in qc.coordinates] == ["z_s", "z_u"]
    assert [u.name for u in qc.inputs] == ["z_r"]
    assert {"z_s", "z_u", "travel", "tyre_deflection", "body_acceleration"} <= {y.name for y in qc.outputs}


def _spec():
    spec = ModelSpec("tiny", "A tiny model")
    m = spec.param("m", 1.0, "kg", "mass")
    x = spec.coordinate("x", "m", "position")
    return spec, m, x


def test_undeclared_symbol_is_refused_with_its_name():
    spec, m, x = _spec()
    k = sp.Symbol("k")
    spec.newton(x, m * x.diff(t, 2), -k * x)
    with pytest.raises(SymvehError, match="undeclared symbol.*k"):
        spec.build()


def test_missing_newton_equation_is_refused():
    spec, m, x = _spec()
    with pytest.raises(SymvehError, match="exactly one Newton equation for coordinate 'x'"):
        spec.build()


@pytest.mark.parametrize("name", ["m", "s", "t", "state", "_hidden", "a__b", "class"])
def test_duplicate_reserved_and_bad_names_are_refused(name):
    spec, m, x = _spec()
    with pytest.raises(SymvehError):
        spec.param(name, 1.0, "kg", "something")


def test_default_breaking_constraint_is_refused():
    spec, _, _ = _spec()
    with pytest.raises(SymvehError, match="breaks its constraint"):
        spec.param("k", -1.0, "N/m", "spring rate")


def test_constraint_becomes_a_sympy_assumption():
    spec, m, _ = _spec()
    c = spec.param("C_F", -1.0, "N/rad", "cornering stiffness", constraint="negative")
    assert m.is_positive and c.is_negative
