"""Documentation promises: the README's quick start is what CI runs; public API is documented."""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import re

import pytest
from conftest import ROOT

import symveh


def _quick_start_commands() -> list[str]:
    text = (ROOT / "README.md").read_text()
    section = text.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    return [line.strip() for line in section.splitlines() if line.startswith("    ")]


def test_readme_quick_start_is_two_commands_and_ci_runs_the_test_one():
    commands = _quick_start_commands()
    assert len(commands) == 2
    install_run, install_test = commands
    assert "pip install ." in install_run and "symveh show quarter_car" in install_run
    assert "pytest" in install_test
    ci = (ROOT / ".ci" / "run").read_text()
    assert install_test in ci.splitlines()


def _public_modules():
    for info in pkgutil.walk_packages(symveh.__path__, "symveh."):
        if info.name.endswith("__main__"):
            continue
        yield importlib.import_module(info.name)


@pytest.mark.parametrize("module", list(_public_modules()), ids=lambda m: m.__name__)
def test_public_functions_and_classes_have_docstrings_and_type_hints(module):
    assert module.__doc__, module.__name__
    for name, obj in vars(module).items():
        if name.startswith("_") or getattr(obj, "__module__", None) != module.__name__:
            continue
        if inspect.isfunction(obj) or inspect.isclass(obj):
            assert inspect.getdoc(obj), f"{module.__name__}.{name} has no docstring"
        if inspect.isfunction(obj) and not module.__name__.endswith("cli"):
            assert "return" in obj.__annotations__, f"{module.__name__}.{name} has no return annotation"


def test_readme_documents_every_command():
    text = (ROOT / "README.md").read_text()
    from symveh.cli import build_parser

    sub = next(a for a in build_parser()._actions if a.dest == "command")
    for command in sub.choices:
        assert re.search(rf"symveh {command}\b", text), command


def test_every_subpackage_ships_in_the_wheel():
    import tomllib

    listed = set(tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    found = {"symveh"} | {f"symveh.{p.parent.name}" for p in (ROOT / "symveh").glob("*/__init__.py")}
    assert found <= listed, f"add {sorted(found - listed)} to [tool.setuptools] packages in pyproject.toml"
