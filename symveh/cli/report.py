"""``symveh report MODEL --format latex|markdown|html``: the whole derivation, step by step."""

from __future__ import annotations

import argparse
import sys

from symveh.cli.support import Parents, load_model_arg


def cmd_report(args: argparse.Namespace) -> int:
    """Write the report to stdout or to ``--output``."""
    from symveh.cli.outputs import Outputs
    from symveh.report import report

    outs = Outputs()
    path = outs.file("--output", args.output)  # a mistyped folder is an error, not a new folder
    text = report(load_model_arg(args), args.format, checks=not args.no_checks, modes=not args.no_modes,
                  transfer=not args.no_transfer)
    if path:
        outs.put(path, text)
        outs.commit()
        print(f"wrote {path}")
    else:
        sys.stdout.write(text)
    return 0


def register(sub: argparse._SubParsersAction, parents: Parents) -> None:
    """Add the ``report`` subcommand."""
    p = sub.add_parser("report", parents=[parents.common, parents.numeric],
                       help="the whole derivation step by step as LaTeX, Markdown or HTML")
    p.add_argument("model", help="built-in model name or path to a model file")
    p.add_argument("--format", choices=["latex", "markdown", "html"], default="markdown")
    p.add_argument("--output", "-o", metavar="FILE", help="write to FILE instead of stdout")
    p.add_argument("--no-checks", action="store_true", help="leave out the checks (faster)")
    p.add_argument("--no-modes", action="store_true", help="leave out the modes")
    p.add_argument("--no-transfer", action="store_true",
                   help="leave out the transfer functions")
    p.set_defaults(func=cmd_report)
