"""``symveh export --form symbolic`` within bounds: refused past the build limit, built under a CPU budget above
the size ``--form auto`` writes as formulas, and the plan every language shares computed once per derivation."""

from __future__ import annotations

import dataclasses
import shutil
from pathlib import Path

import pytest

import symveh.codegen.export_point as export_point
import symveh.cpu_budget as cpu_budget
from symveh import derive, load_model
from symveh.cli.export import render, render_symbolic
from symveh.codegen.export_point import (
    EXPORT_BUILD_MAX_CHARS,
    EXPORT_CPU_SECONDS,
    EXPORT_MAX_CHARS,
    export_choice,
    formula_size,
    point_export,
)
from symveh.errors import SymvehError

ROOT = Path(__file__).resolve().parents[1]


def _chain(tmp_path_factory, monkeypatch_env, n: int):
    """examples/chain.py with ``n`` masses, from a copy of its own (models are cached per file)."""
    folder = tmp_path_factory.mktemp(f"chain{n}")
    path = folder / f"chain{n}.py"
    shutil.copy(ROOT / "examples" / "chain.py", path)
    monkeypatch_env.setenv("SYMVEH_CHAIN_N", str(n))
    model = load_model(str(path))
    monkeypatch_env.undo()
    return model


@pytest.fixture(scope="module")
def chain_12(tmp_path_factory):
    with pytest.MonkeyPatch.context() as mp:
        return _chain(tmp_path_factory, mp, 12)


@pytest.fixture(scope="module")
def chain_8(tmp_path_factory):
    with pytest.MonkeyPatch.context() as mp:
        return _chain(tmp_path_factory, mp, 8)


def _no_build(monkeypatch):
    """Make every formula builder fail the test if it is reached."""
    import symveh.cli.export as cli_export

    def boom(*args, **kwargs):
        raise AssertionError("the formulas were built")

    monkeypatch.setattr(cli_export, "render_symbolic", boom)
    monkeypatch.setattr(cpu_budget, "run_bounded", boom)


def test_a_12_mass_chain_is_refused_before_anything_is_built(chain_12, monkeypatch):
    _no_build(monkeypatch)
    size = formula_size(chain_12)
    assert size > EXPORT_BUILD_MAX_CHARS
    for lang in ("matlab", "octave", "c", "julia"):
        with pytest.raises(SymvehError) as info:
            render(chain_12, lang, "symbolic")
        message = str(info.value)
        # One sentence: the estimate, the limit and the fix.
        assert f"{size:,}" in message and f"{EXPORT_BUILD_MAX_CHARS:,}" in message and "--form numeric" in message
        assert message.count(". ") == 0 and message.endswith(".")
    # The symbolic transfer functions (the costly part of any formula export) were never formed.
    assert "transfer" not in derive(chain_12).__dict__


def test_auto_writes_the_12_mass_chain_in_numbers_without_refusing(chain_12):
    choice = export_choice(chain_12, "auto")
    assert choice.form == "numeric" and choice.characters == formula_size(chain_12) and not choice.bounded


def test_the_cli_refuses_with_exit_2_and_writes_nothing(cli, monkeypatch, tmp_path):
    # The limits lowered below quarter_car's estimate: the same path as the chain's, on a model that loads fast.
    size = formula_size(load_model("quarter_car"))
    monkeypatch.setattr(export_point, "EXPORT_MAX_CHARS", size // 4)
    monkeypatch.setattr(export_point, "EXPORT_BUILD_MAX_CHARS", size // 2)
    _no_build(monkeypatch)
    out = tmp_path / "out"
    status, stdout, err = cli("export", "quarter_car", "--lang", "c", "--form", "symbolic", "-o", str(out))
    assert status == 2 and stdout == "" and "Traceback" not in err
    assert f"{size:,}" in err and f"{size // 2:,}" in err and "--form numeric" in err
    assert not out.exists()


def test_formulas_past_the_auto_size_are_built_in_a_bounded_worker(monkeypatch):
    model = load_model("quarter_car")
    size = formula_size(model)
    monkeypatch.setattr(export_point, "EXPORT_MAX_CHARS", size - 1)
    calls = []
    honest = cpu_budget.run_bounded

    def spy(fn, **kwargs):
        calls.append(kwargs)
        return honest(fn, **kwargs)

    monkeypatch.setattr(cpu_budget, "run_bounded", spy)
    values = {p.name: p.default for p in model.params}
    for lang in ("c", "julia", "matlab", "octave"):
        files = render(model, lang, "symbolic")
        assert files == render_symbolic(model, lang, values)  # the worker's files, sent back whole
    assert [c["seconds"] for c in calls] == [EXPORT_CPU_SECONDS] * 4


def test_formulas_at_or_below_the_auto_size_are_built_in_process(monkeypatch):
    def boom(*args, **kwargs):
        raise AssertionError("forked for a small export")

    monkeypatch.setattr(cpu_budget, "run_bounded", boom)
    model = load_model("quarter_car")
    assert formula_size(model) <= EXPORT_MAX_CHARS
    assert "void quarter_car_state_space(" in render(model, "c", "symbolic")["quarter_car.c"]


def test_a_build_that_overruns_its_budget_stops_with_one_sentence(chain_8, monkeypatch):
    size = formula_size(chain_8)
    assert EXPORT_MAX_CHARS < size <= EXPORT_BUILD_MAX_CHARS  # built on request, under the budget
    monkeypatch.setattr(export_point, "EXPORT_CPU_SECONDS", 0.2)
    with pytest.raises(SymvehError) as info:
        render(chain_8, "c", "symbolic")
    message = str(info.value)
    assert f"{size:,}" in message and "0.2 CPU seconds" in message and "--form numeric" in message
    assert "transfer" not in derive(chain_8).__dict__  # built (and killed) in the worker only


def test_a_numeric_export_past_the_build_limit_does_not_offer_the_formulas():
    point = point_export(load_model("quarter_car"))
    big = dataclasses.replace(point, formula_chars=EXPORT_BUILD_MAX_CHARS + 1)
    command = "symveh export quarter_car --lang c"
    assert f"{command} --form symbolic" in "\n".join(point.header_lines(command))
    text = "\n".join(big.header_lines(command))
    assert "--form symbolic" not in text and f"{EXPORT_BUILD_MAX_CHARS:,}" in text


def test_the_help_states_the_limits(cli):
    status, out, _ = cli("export", "--help")
    flat = " ".join(out.split())
    assert status == 0
    assert f"{EXPORT_BUILD_MAX_CHARS // 10**6} million" in flat and f"{EXPORT_CPU_SECONDS:g} CPU seconds" in flat
    assert f"{EXPORT_MAX_CHARS:,} characters" in flat


def test_every_language_shares_one_plan_per_derivation():
    from symveh.codegen.export_c import plan

    model = load_model("quarter_car")
    assert plan(derive(model)) is plan(derive(model))
    # The plan holds no parameter values: other values change the header only.
    values = {p.name: p.default for p in model.params}
    plain = render_symbolic(model, "c", values)["quarter_car.c"]
    other = render_symbolic(model, "c", {**values, "m_s": 300.0})["quarter_car.c"]
    assert "value given 300.0" in other and "value given" not in plain
    assert plain.split("*/", 1)[1] == other.split("*/", 1)[1]
