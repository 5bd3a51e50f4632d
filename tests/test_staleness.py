"""A generated file is in sync by its content, not by the sympy version in its header.

The other half, a real older sympy, runs in tests/test_wheel.py: the wheel's fresh
environment has the oldest supported sympy and checks the shipped files there.
"""

from __future__ import annotations

import hashlib

import pytest
import sympy
from conftest import ROOT

from symveh import load_model
from symveh.codegen import files
from symveh.numeric import loader


@pytest.fixture
def project(tmp_path, monkeypatch):
    """A project folder with the smd model and its generated file; the loader's cache and notes cleared."""
    for folder in ("models", "generated"):
        (tmp_path / folder).mkdir()
        (tmp_path / folder / "smd.py").write_text((ROOT / folder / "smd.py").read_text())
    monkeypatch.setattr(loader, "_CACHE", {})
    monkeypatch.setattr(loader, "_NOTED", set())
    monkeypatch.setattr(loader, "_VERSIONS_NOTED", [])
    return tmp_path


def _as_written_by(path, sympy_version, body_edit=None):
    """Rewrite ``path``'s header as another sympy would have written it (and its body with ``body_edit``)."""
    lines = path.read_text().splitlines(keepends=True)
    body = "".join(lines[5:])
    if body_edit is not None:
        body = body_edit(body)
    header = [f"# sympy-version: {sympy_version}\n" if line.startswith("# sympy-version:") else line for line in lines[:4]]
    header.append(f"# body-sha256: {hashlib.sha256(body.encode()).hexdigest()}\n")
    path.write_text("".join(header) + body)


def test_another_sympy_writing_the_same_bytes_is_in_sync_and_used(project, capsys):
    target = project / "generated" / "smd.py"
    _as_written_by(target, "1.12")
    before = target.read_bytes()
    model = load_model("smd", project, fallback=False)
    result = files.check_generated(model, project)
    assert result.ok, result.reason
    assert "sympy 1.12" in result.reason and f"sympy {sympy.__version__}" in result.reason
    # generate leaves a file in sync alone: its header keeps the versions that wrote it.
    files.generate(model, project)
    assert target.read_bytes() == before
    mod = loader.load_generated(model, project)
    assert mod.__file__ == str(target)  # imported, not built in memory
    err = capsys.readouterr().err
    assert err.count("symveh: note:") == 1 and "written with sympy 1.12" in err and "out of date" not in err


def test_other_bytes_from_another_sympy_are_stale_by_their_difference_but_used(project, capsys):
    target = project / "generated" / "smd.py"
    _as_written_by(target, "1.12", lambda body: body + "OLDER_SYMPY_WROTE_THIS = 1\n")
    model = load_model("smd", project, fallback=False)
    result = files.check_generated(model, project)
    lines = target.read_text().count("\n")
    assert result.status == "stale"
    assert f"1 line differ, the first at line {lines}" in result.reason and "sympy 1.12" in result.reason
    # Numbers come from the shipped file (its model hash matches), with one note naming the versions.
    mod = loader.load_generated(model, project)
    assert mod.OLDER_SYMPY_WROTE_THIS == 1
    loader._CACHE.clear()
    loader.load_generated(model, project)
    assert capsys.readouterr().err.count("written with sympy 1.12") == 1
    # generate rewrites it with this sympy's code.
    files.generate(model, project)
    assert files.check_generated(model, project).reason.endswith("is up to date.")
