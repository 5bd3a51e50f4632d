"""Every notebook (jupytext percent format) executes cell by cell as Jupyter would run it,
and shows rendered math and figures.

The cells run in one IPython shell with the inline matplotlib backend, in this
process, so the derivations other tests made are shared; each notebook starts
from a fresh namespace.  What a cell displays, and its last value, are
formatted as Jupyter would (text/latex, text/html, image/png, ...).
"""

from __future__ import annotations

import re

import pytest
from conftest import ROOT

jupytext = pytest.importorskip("jupytext", reason="the notebook tests need jupytext (pip install '.[test]')")
interactiveshell = pytest.importorskip("IPython.core.interactiveshell", reason="the notebook tests need IPython")
from IPython.utils.capture import capture_output  # noqa: E402

NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.py"))


class _Shell(interactiveshell.InteractiveShell):
    """A kernel-less shell: the inline backend needs no GUI event loop."""

    def enable_gui(self, gui=None):
        pass


@pytest.fixture(scope="module")
def shell():
    """One IPython shell with the inline backend (figures are displayed as PNG at the end of a cell)."""
    shell = _Shell.instance()
    shell.enable_matplotlib("inline")
    yield shell
    shell.reset(new_session=False)
    _Shell.clear_instance()


def _run(shell, path) -> set[str]:
    """Run every code cell of ``path``; the mime types of everything it showed."""
    shown: set[str] = set()
    for cell in jupytext.read(path).cells:
        if cell.cell_type != "code":
            continue
        with capture_output() as captured:
            result = shell.run_cell(cell.source, store_history=False, silent=False)
            if result.result is not None:  # the value Jupyter shows under the cell
                data, _ = shell.display_formatter.format(result.result)
                shown |= set(data)
        error = result.error_before_exec or result.error_in_exec
        assert error is None, f"{path.name}: {type(error).__name__}: {error}\nin the cell:\n{cell.source[:600]}"
        for output in captured.outputs:
            shown |= {k for k, v in output.data.items() if k != "text/html" or "<math" in v or "<table" in v}
    return shown


def test_there_are_notebooks():
    assert NOTEBOOKS


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_runs_and_shows_typeset_math_and_figures(path, shell, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # anything a notebook writes goes to a scratch folder
    shell.reset(new_session=True)
    shell.enable_matplotlib("inline")  # as a fresh kernel would have it, whatever the last notebook chose
    shown = _run(shell, path)
    assert "text/latex" in shown or "text/markdown" in shown, f"{path.name} shows no typeset math"
    assert "image/png" in shown, f"{path.name} shows no figure"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebooks_refer_only_to_what_ships(path):
    text = path.read_text()
    # No path outside the repository, no absolute path, nothing fetched from the network.
    assert not re.search(r"""["'](?:/|\.\./|~|https?://)""", text), f"{path.name} refers to a file outside the package"
