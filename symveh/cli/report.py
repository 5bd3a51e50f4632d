"""``symveh report MODEL --format latex|markdown|html``: the whole derivation, step by step."""

from __future__ import annotations

import argparse
import errno
import os
import sys
from pathlib import Path

from symveh.cli.support import Parents, load_model_arg


def cmd_report(args: argparse.Namespace) -> int:
    """Write the report to stdout or to ``--output``."""
    from symveh.codegen.files import atomic_write
    from symveh.errors import SymvehError
    from symveh.report import report

    text = report(load_model_arg(args), args.format, checks=not args.no_checks, modes=not args.no_modes,
                  transfer=not args.no_transfer)
    if args.output:
        path = Path(args.output)
        try:
            if not path.parent.is_dir():  # a mistyped folder is an error, not a new folder
                raise FileNotFoundError(errno.ENOENT, os.strerror(errno.ENOENT))
            atomic_write(path, text)
        except OSError as exc:
            raise SymvehError(f"cannot write the report to {args.output}: {exc.strerror}; check the path.") from None
        print(f"wrote {args.output}")
    else:
        sys.stdout.write(text)
    return 0


def register(sub: argparse._SubParsersAction, parents: Parents) -> None:
    """Add the ``report`` subcommand."""
    p = sub.add_parser("report", parents=[parents.common],
                       help="the whole derivation step by step as LaTeX, Markdown or HTML")
    p.add_argument("model", help="built-in model name or path to a model file")
    p.add_argument("--format", choices=["latex", "markdown", "html"], default="markdown")
    p.add_argument("--output", "-o", metavar="FILE", help="write to FILE instead of stdout")
    p.add_argument("--no-checks", action="store_true", help="leave out the checks (faster)")
    p.add_argument("--no-modes", action="store_true", help="leave out the modes")
    p.add_argument("--no-transfer", action="store_true",
                   help="leave out the transfer functions")
    p.set_defaults(func=cmd_report)
