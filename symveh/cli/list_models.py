"""``symveh list``: the built-in models of the project in the current folder, or the package's.

The names and titles are read from each file's ``ModelSpec("name", "title", ...)``
call without running the file (building every model costs seconds of sympy);
a file whose call is not written with plain strings is loaded instead.
"""

from __future__ import annotations

import ast
from pathlib import Path

from symveh.cli.support import Parents, emit


def spec_header(path: Path) -> tuple[str, str] | None:
    """The ``(name, title)`` a model file passes to ``ModelSpec``, read without running the file.

    Parameters
    ----------
    path : Path
        A model file.

    Returns
    -------
    tuple of str, or None
        ``None`` when the file cannot be read or parsed, or holds no single
        ``ModelSpec`` call whose name and title are string literals; the
        caller then loads the file (and reports what is wrong with it).
    """
    try:
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    except (OSError, UnicodeDecodeError, SyntaxError, ValueError):
        return None
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and _called_name(node.func) == "ModelSpec":
            found.append(_literal_args(node))
    return found[0] if len(found) == 1 else None


def _called_name(func: ast.expr) -> str | None:
    if isinstance(func, ast.Name):
        return func.id
    if isinstance(func, ast.Attribute):  # symveh.ModelSpec(...)
        return func.attr
    return None


def _literal_args(call: ast.Call) -> tuple[str, str] | None:
    values = dict(zip(("name", "title"), call.args))
    values.update((k.arg, k.value) for k in call.keywords if k.arg in ("name", "title"))
    texts = [values.get(key) for key in ("name", "title")]
    if all(isinstance(v, ast.Constant) and isinstance(v.value, str) for v in texts):
        return texts[0].value, texts[1].value
    return None


def cmd_list(args) -> int:
    """List built-in models (of the project in the current folder, or the package's)."""
    from symveh.loader import builtin_names, find_root, model_path

    root = find_root(args.root)
    rows = []
    for name in builtin_names(root):
        path = model_path(name, root)
        header = spec_header(path)
        if header is None or header[0] != name:
            # Not plain literals, or a name clash: loading says what the model is, or what is wrong.
            from symveh.loader import load_model

            model = load_model(name, root)
            header, path = (model.name, model.title), model.path
        rows.append({"name": name, "title": header[1], "path": str(path)})
    emit(rows, args.json, "\n".join(f"{r['name']:<16} {r['title']}" for r in rows))
    return 0


def register(sub, parents: Parents) -> None:
    """Add ``list`` to the command line."""
    p = sub.add_parser("list", parents=[parents.common, parents.as_json], help="list the built-in models")
    p.set_defaults(func=cmd_list)
