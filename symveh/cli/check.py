"""``symveh check [MODEL]``: every check on one model or on all; exit 1 if any fails."""

from __future__ import annotations

from symveh.cli.support import Parents, emit


def cmd_check(args) -> int:
    """Run every check on one model or on all; exit 1 if any fails."""
    from symveh.checks import run_checks
    from symveh.loader import builtin_names, find_root, load_model

    root = find_root(args.root)
    names = [args.model] if args.model else builtin_names(root)
    outcomes = []
    for name in names:
        outcomes += run_checks(load_model(name, root))
    lines = [f"{'model':<14} {'check':<24} {'result':<6} detail"]
    lines += [f"{o.model:<14} {o.name:<24} {'PASS' if o.passed else 'FAIL':<6} {o.detail}" for o in outcomes]
    failed = sum(not o.passed for o in outcomes)
    lines.append(f"{len(outcomes) - failed} passed, {failed} failed")
    emit([o.to_json() for o in outcomes], args.json, "\n".join(lines))
    return 1 if failed else 0


def register(sub, parents: Parents) -> None:
    """Add ``check`` to the command line."""
    p = sub.add_parser("check", parents=[parents.common, parents.as_json], help="run every check; exit 1 if any fails")
    p.add_argument("model", nargs="?")
    p.set_defaults(func=cmd_check)
