"""``symveh show MODEL``: parameters, both forms of the equations, their agreement and the matrices.

The printed text of a model in a ``models/`` folder is kept by content
(:mod:`symveh.derivation_cache`), so showing it again costs no derivation.
"""

from __future__ import annotations

import sys

from symveh import derivation_cache
from symveh.cli.support import Parents, emit, load_model_arg


def cmd_show(args) -> int:
    """Show parameters, both forms of the equations, their agreement and the matrices."""
    from symveh.loader import find_root, model_path

    path = model_path(args.model, find_root(args.root), fallback=args.root is None)
    options = ("json" if args.json else args.format,)
    return derivation_cache.cached_run("show", path, options, lambda: _show(args))


def _show(args) -> int:
    from symveh import display
    from symveh.derivation import derive

    d = derive(load_model_arg(args))
    if args.json:
        emit(display.show_json(d), True, "")
    else:
        render = {"text": display.show_text, "latex": display.show_latex, "markdown": display.show_markdown}
        sys.stdout.write(render[args.format](d))
    return 0


def register(sub, parents: Parents) -> None:
    """Add ``show`` to the command line."""
    p = sub.add_parser("show", parents=[parents.common, parents.as_json],
                       help="equations, agreement and matrices of a model", epilog=derivation_cache.HELP)
    p.add_argument("model", help="built-in model name or path to a model file")
    p.add_argument("--format", choices=["text", "latex", "markdown"], default="text")
    p.set_defaults(func=cmd_show)
