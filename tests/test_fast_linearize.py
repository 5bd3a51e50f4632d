"""Linearization by symengine equals sympy's route; numeric work skips the derivation imports; one BLAS thread."""

from __future__ import annotations

import dataclasses
import subprocess
import sys

import numpy as np
import pytest
import sympy as sp
from conftest import ROOT
from threadpoolctl import threadpool_info, threadpool_limits

from symveh import jacobian
from symveh.analysis import simulate
from symveh.analysis.roads import Step
from symveh.derivation import derive
from symveh.jacobian import JacobiansAt
from symveh.laws import OneSidedPower
from symveh.linear import LinearModel, linearize
from symveh.loader import load_model


def _differing_fields(a: LinearModel, b: LinearModel) -> list[str]:
    """Fields of two linear models that are not identical (matrices entry by entry, structurally)."""
    differ = []
    for f in dataclasses.fields(LinearModel):
        x, y = getattr(a, f.name), getattr(b, f.name)
        if isinstance(x, sp.MatrixBase):
            if x.shape != y.shape or any(p != q for p, q in zip(x, y)):
                differ.append(f.name)
        elif x != y:
            differ.append(f.name)
    return differ


def test_symengine_linearization_is_the_sympy_route_exactly(model):
    """Every matrix (M, C, K, B0, B1, the output maps, the internal states' blocks), the point and exactness.

    The symengine route is the suite's own cached derivation; only the sympy route is taken here.
    """
    d = derive(model)
    assert jacobian.symengine_available()
    fast = d.linear
    assert _differing_fields(fast, linearize(d, use_symengine=False)) == []


x, y, v, n = sp.symbols("x y v n", real=True)
# Each kind of node the symengine route leaves to sympy (a piecewise law whose condition holds v,
# a model law, a function with its own derivative rule, floats, pi), nested, and every NATIVE function.
NODES = sp.Matrix([
    sp.Piecewise((2 * v * x, v <= 0), (3 * v * x ** 2, True)) * sp.sin(x * y) + OneSidedPower(1 + x * y - v, n),
    sp.Abs(x - 2 * y) * sp.Float("0.5") * v + sp.pi * x * OneSidedPower(sp.Piecewise((x, y > 0), (y, True)), 2),
    sum(getattr(sp, f)(x / 3 + v / 5 + sp.Rational(1, 2)) for f in jacobian.NATIVE) * (x + y) ** 2 + (x + v + 1) ** n,
])


@pytest.mark.parametrize("point", [{x: 0, y: 0, v: 0}, {x: sp.Symbol("x0", positive=True), y: 1, v: 0}],
                         ids=["origin", "symbolic"])
def test_every_kind_of_node_differentiates_as_sympy_does(point):
    """Structurally equal Jacobians in each variable, at a numeric and at a symbolic point."""
    for variables in ([x, y], [v]):
        fast = JacobiansAt(NODES, point, early={v: 0}, use_symengine=True)(variables)
        assert fast == JacobiansAt(NODES, point, early={v: 0}, use_symengine=False)(variables)


def test_the_sympy_route_is_taken_without_symengine_or_when_switched_off(monkeypatch):
    assert JacobiansAt(NODES, {x: 0}).fast
    monkeypatch.setattr(jacobian, "USE_SYMENGINE", False)
    assert not JacobiansAt(NODES, {x: 0}).fast
    monkeypatch.setattr(jacobian, "USE_SYMENGINE", True)
    monkeypatch.setattr(jacobian, "symengine_available", lambda: False)
    assert not JacobiansAt(NODES, {x: 0}).fast


def test_a_numeric_command_on_a_generated_model_imports_neither_mechanics_nor_symengine():
    code = ("import sys; from symveh.cli import main; status = main(['modes', 'quarter_car', '--json']); "
            "print(status, 'sympy.physics.mechanics' in sys.modules, 'symengine' in sys.modules, file=sys.stderr)")
    run = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True)
    assert run.stderr.split()[-3:] == ["0", "False", "False"], run.stderr


@pytest.mark.parametrize("hold", simulate.HOLDS)
def test_batch_simulation_runs_on_one_blas_thread(monkeypatch, hold):
    """Inside the recurrence BLAS has one thread, even when the caller allowed two; the caller's limit returns."""
    seen = []
    recurrence = simulate.zoh_recurrence

    def spy(*args, **kwargs):
        seen.extend(p["num_threads"] for p in threadpool_info() if p["user_api"] == "blas")
        return recurrence(*args, **kwargs)

    monkeypatch.setattr(simulate, "zoh_recurrence", spy)
    with threadpool_limits(limits=2, user_api="blas"):
        before = [p["num_threads"] for p in threadpool_info() if p["user_api"] == "blas"]
        simulate.simulate_linear(load_model("quarter_car", ROOT), Step(height=0.01), t_end=0.1, dt=0.01,
                                 params={"c_s": np.array([1000.0, 2000.0, 3000.0])}, hold=hold)
        after = [p["num_threads"] for p in threadpool_info() if p["user_api"] == "blas"]
    assert seen and set(seen) == {1}
    assert after == before and max(before) == 2
