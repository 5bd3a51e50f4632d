"""``symveh list``: the built-in models of the project in the current folder, or the package's."""

from __future__ import annotations

from symveh.cli.support import Parents, emit


def cmd_list(args) -> int:
    """List built-in models (of the project in the current folder, or the package's)."""
    from symveh.loader import builtin_names, find_root, load_model

    root = find_root(args.root)
    rows = []
    for name in builtin_names(root):
        model = load_model(name, root)
        rows.append({"name": name, "title": model.title, "path": str(model.path)})
    emit(rows, args.json, "\n".join(f"{r['name']:<16} {r['title']}" for r in rows))
    return 0


def register(sub, parents: Parents) -> None:
    """Add ``list`` to the command line."""
    p = sub.add_parser("list", parents=[parents.common, parents.as_json], help="list the built-in models")
    p.set_defaults(func=cmd_list)
