"""``symveh check [MODEL]``: every check on one model or on all; exit 1 if any fails."""

from __future__ import annotations

import argparse

from symveh.cli.support import Parents, emit


def cmd_check(args) -> int:
    """Run every check on one model or on all; exit 1 if any fails."""
    from symveh.checks import run_checks
    from symveh.loader import builtin_names, find_root, load_model

    root = find_root(args.root)
    names = [args.model] if args.model else builtin_names(root)
    outcomes = []
    for name in names:
        outcomes += run_checks(load_model(name, root), seed=args.seed)
    lines = [f"{'model':<14} {'check':<24} {'result':<6} detail"]
    lines += [f"{o.model:<14} {o.name:<24} {'PASS' if o.passed else 'FAIL':<6} {o.detail}" for o in outcomes]
    failed = sum(not o.passed for o in outcomes)
    lines.append(f"{len(outcomes) - failed} passed, {failed} failed")
    emit([o.to_json() for o in outcomes], args.json, "\n".join(lines))
    return 1 if failed else 0


def _seed(text: str) -> int:
    """A nonnegative integer seed; anything else is refused by argparse with this sentence."""
    if not text.isdigit():
        raise argparse.ArgumentTypeError(f"--seed takes a nonnegative integer, not {text!r}")
    return int(text)


def register(sub, parents: Parents) -> None:
    """Add ``check`` to the command line."""
    p = sub.add_parser("check", parents=[parents.common, parents.as_json], help="run every check; exit 1 if any fails")
    p.add_argument("model", nargs="?")
    p.add_argument("--seed", type=_seed, default=0,
                   help="seed of the random points the value comparisons use (a nonnegative integer; default 0)")
    p.set_defaults(func=cmd_check)
