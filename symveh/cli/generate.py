"""``symveh generate [MODEL] [--check]``: write generated/, or verify it and name each stale file."""

from __future__ import annotations

import time

from symveh.cli.support import Parents


def cmd_generate(args) -> int:
    """Write generated/ (or, with --check, verify it); exit 1 naming each stale file."""
    from symveh.codegen import files
    from symveh.loader import builtin_names, find_root, is_path_like, load_model

    root = find_root(args.root)
    names = [args.model] if args.model else builtin_names(root)
    # Never a model from outside the root: its generated file would land outside it too.
    models = [load_model(n, root, fallback=False) for n in names]
    if args.check:
        results = [files.check_generated(m, root) for m in models]
        if not args.model:
            results += files.orphans(root, names) + files.leftovers(root / "generated")
        else:
            results += files.leftovers(results[0].path.parent, results[0].path.name)
        bad = [r for r in results if not r.ok]
        for r in results:
            print(("ok     " if r.ok else f"{r.status.upper():<7}") + f" {r.reason}")
        return 1 if bad else 0
    in_project = not (args.model and is_path_like(args.model))
    if not args.model:
        for path in files.remove_leftovers(root / "generated"):
            print(f"removed {path} (left by an interrupted write)")
    for model in models:
        start = time.perf_counter()
        path = files.generate(model, root if in_project else None)
        print(f"wrote {path} ({time.perf_counter() - start:.1f} s)", flush=True)
    return 0


def register(sub, parents: Parents) -> None:
    """Add ``generate`` to the command line."""
    p = sub.add_parser("generate", parents=[parents.common], help="write generated/ (or --check it)")
    p.add_argument("model", nargs="?")
    p.add_argument("--check", action="store_true", help="exit 1 naming every stale or hand-edited file")
    p.set_defaults(func=cmd_generate)
