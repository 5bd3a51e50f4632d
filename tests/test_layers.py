"""The package's import graph has no cycle, and model files import only the model layer.

Every ``import symveh.X`` and ``from symveh.X import ...`` counts, at module
level or inside a function.  Importing ``symveh.a.b`` runs the package
``symveh.a`` first, so that is an edge too, except from a module inside
``symveh.a`` (its package is already running; the root package ``symveh`` is
left out for the same reason).  ``from symveh import name`` is an edge
to the submodule ``symveh.name`` when there is one, else to the root package.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest
from conftest import ROOT

PACKAGE = ROOT / "symveh"

#: What a model file may import: the model layer only (and any element module under symveh.elements).
MODEL_LAYER = {"symveh.model", "symveh.elements", "symveh.laws", "symveh.errors", "symveh.units", "symveh.symbols"}
#: What a model file may take from the package root: the builder, time, the Laplace variable, the error.
MODEL_NAMES_FROM_ROOT = {"ModelSpec", "t", "s", "SymvehError"}


def _module_name(path: Path) -> str:
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _imports(path: Path) -> list[tuple[str, list[str]]]:
    """``(module, names)`` of every symveh import in ``path``, at any depth (names only for ``from``)."""
    found = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found += [(a.name, []) for a in node.names if a.name.split(".")[0] == "symveh"]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and (node.module or "").split(".")[0] == "symveh":
            found.append((node.module, [a.name for a in node.names]))
    return found


def _targets(importer: str, module: str, names: list[str]) -> set[str]:
    """The modules an import statement in ``importer`` runs (parent packages not already running included)."""
    targets = set()
    if module == "symveh":
        targets |= {f"symveh.{n}" if f"symveh.{n}" in MODULES else "symveh" for n in names}
    else:
        submodules = {f"{module}.{n}" for n in names if f"{module}.{n}" in MODULES}
        # ``from symveh.a import b`` of a submodule b runs the package a only as b's parent.
        targets |= submodules if names and len(submodules) == len(names) else submodules | {module}
    running = {".".join(importer.split(".")[:i]) for i in range(1, importer.count(".") + 2)}
    for target in list(targets):
        parts = target.split(".")
        targets |= {".".join(parts[:i]) for i in range(2, len(parts))} - running
    return targets


def import_graph() -> dict[str, set[str]]:
    """symveh module -> the symveh modules it imports (anywhere in its file)."""
    graph = {}
    for name, path in MODULES.items():
        graph[name] = set()
        for module, names in _imports(path):
            graph[name] |= {t for t in _targets(name, module, names) if t != name}
    return graph


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One import cycle as a list of modules (first == last), or None."""
    state: dict[str, int] = {}  # 1 on the stack, 2 done
    stack: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        stack.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return stack[stack.index(nxt):] + [nxt]
            if nxt not in state and (cycle := visit(nxt)):
                return cycle
        stack.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state and (cycle := visit(node)):
            return cycle
    return None


def test_the_cycle_finder_finds_a_cycle_and_the_graph_is_read():
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b"}, "b": set()}) is None
    graph = import_graph()
    # Known edges, one at module level and one through a subpackage's __init__.
    assert "symveh.model" in graph["symveh.linear"]
    assert {"symveh.codegen", "symveh.codegen.files"} <= graph["symveh.numeric.loader"]


def test_the_package_has_no_import_cycle():
    cycle = find_cycle(import_graph())
    assert cycle is None, "import cycle: " + " -> ".join(cycle)


def test_the_leaf_modules_import_nothing_above_them():
    graph = import_graph()
    assert graph["symveh.version"] == set()
    # The policy estimates a determinant's size from the impedance matrix: the symbolic layer only.
    assert graph["symveh.transfer_policy"] <= {"symveh.linear", "symveh.transfer", "symveh.nested", "symveh.errors"}
    assert graph["symveh.numeric.protocol"] == set()


def _model_file_violations(path: Path) -> list[str]:
    bad = []
    for module, names in _imports(path):
        if module == "symveh":
            bad += [f"from symveh import {n}" for n in names if n not in MODEL_NAMES_FROM_ROOT]
        elif module not in MODEL_LAYER and not module.startswith("symveh.elements."):
            bad.append(module)
    return bad


def test_the_model_file_rule_catches_an_upward_import(tmp_path):
    sample = tmp_path / "m.py"
    sample.write_text("from symveh import ModelSpec, t\nfrom symveh.laws import power\n"
                      "def f():\n    from symveh.numeric.loader import load_generated\n")
    assert _model_file_violations(sample) == ["symveh.numeric.loader"]


@pytest.mark.parametrize("path", sorted((ROOT / "models").glob("*.py")), ids=lambda p: p.stem)
def test_model_files_import_only_the_model_layer(path):
    assert _model_file_violations(path) == []
