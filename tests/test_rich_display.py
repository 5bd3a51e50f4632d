"""symveh's objects as Jupyter shows them: typeset equations with dotted derivatives, tables, verdicts."""

from __future__ import annotations

import re

import pytest
from conftest import ROOT

from symveh import derive, load_model, numeric
from symveh.verify import verify


@pytest.fixture(scope="module")
def qc():
    return load_model("quarter_car", ROOT)


def _formulas(latex: str) -> list[str]:
    parts = latex.split("$$")
    assert len(parts) % 2 == 1, "unbalanced $$"
    return parts[1::2]


def test_a_derivation_shows_its_newton_equations_typeset_and_the_agreement(qc):
    latex = derive(qc)._repr_latex_()
    formulas = _formulas(latex)
    assert "forms agree" in formulas[0]
    # One formula per body, with dotted derivatives, never sympy's Derivative(...) or d/dt.
    assert sum(r"\ddot{z}_{s}" in f or r"\ddot{z}_{u}" in f for f in formulas) == 2
    assert "Derivative" not in latex and r"\frac{d}{d t}" not in latex


def test_matrices_and_transfer_functions_display_as_latex(qc):
    d = derive(qc)
    linear = _formulas(d.linear._repr_latex_())
    assert [f.split("=")[0].strip() for f in linear[1:]] == ["M", "C", "K", "B_0", "B_1"]
    tf = _formulas(d.transfer._repr_latex_())
    assert tf[0].startswith(r"\Delta(s) = m_{s} m_{u} s^{4}")  # descending powers
    assert any(f.startswith(r"\frac{z_{s}}{z_{r}}(s)") for f in tf)
    state = _formulas(d.state_space._repr_latex_())
    assert state[0].startswith(r"\dot x = A x + B u") and len(state) == 5


def test_modes_show_a_table_marking_each_kind_of_pole(qc):
    page = numeric.modes(qc)._repr_html_()
    assert page.count("<table>") == 2 and page.count("oscillatory") == 4  # two damped pairs
    free = numeric.modes(load_model("smd", ROOT), {"c": 0.0})._repr_html_()
    assert "oscillatory" in free and "unstable" not in free
    assert "-0" not in re.sub(r"[-+]0\.\d", "", free)  # no negative zero printed


def test_a_verdict_shows_both_expressions_typeset(qc):
    text = verify(qc, "K[0,1]", "k_s")._repr_markdown_()
    assert "SIGN ERROR" in text and "yours: $$k_{s}$$" in text and "derived: $$- k_{s}$$" in text
