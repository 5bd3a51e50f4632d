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
    with pytest.raises(SymvehError, match="coordinate 'x' has no Newton equation"):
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


@pytest.mark.parametrize("name", ["equilibrium", "tol", "max_iter", "coordinates", "input", "output", "params",
                                  "num", "static_equilibrium", "OUTPUTS", "dict"])
def test_names_the_generated_code_uses_are_refused_with_a_sentence(name):
    spec, _, _ = _spec()
    with pytest.raises(SymvehError, match=f"{name!r} in model .* is reserved: the generated code uses it"):
        spec.param(name, 1.0, "kg", "something")


def test_reserved_covers_every_name_of_the_generated_modules():
    """Every argument, module-level name and builtin a generated function that takes the parameters uses."""
    import ast
    import builtins

    from symveh import load_model
    from symveh.model import RESERVED
    from tests.conftest import ROOT

    needed = set()
    for path in sorted((ROOT / "generated").glob("*.py")):
        model = load_model(path.stem, ROOT)
        own = {p.name for p in model.params}
        tree = ast.parse(path.read_text(encoding="utf-8"))
        needed |= {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
        needed |= {t.id for n in tree.body if isinstance(n, ast.Assign) for t in n.targets if isinstance(t, ast.Name)}
        for fn in tree.body:
            if isinstance(fn, ast.FunctionDef) and own & {a.arg for a in fn.args.kwonlyargs}:
                needed |= {a.arg for a in fn.args.args + fn.args.kwonlyargs} - own
                needed |= {n.id for n in ast.walk(fn) if isinstance(n, ast.Name) and hasattr(builtins, n.id)}
    needed = {n for n in needed if not n.startswith("_") and "__" not in n}
    assert needed, "no generated names were found"
    assert needed <= RESERVED, sorted(needed - RESERVED)


@pytest.mark.parametrize("default", [float("nan"), float("inf"), 0.0, "heavy"])
def test_non_finite_zero_or_non_numeric_default_of_a_positive_parameter_is_refused(default):
    spec, _, _ = _spec()
    with pytest.raises(SymvehError, match="default .* of parameter 'k'"):
        spec.param("k", default, "N/m", "spring rate")
