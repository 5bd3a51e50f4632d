"""The ``symveh`` command line, every command in one place.

:mod:`symveh.cli.main` builds the parser and dispatches; :mod:`symveh.cli.support`
holds what commands share (common options, model loading, output).  Every other
module here is one command (``list_models`` is ``symveh list``) and defines
``register(sub, parents)``, which adds its subcommand to the parser; ``COMMANDS``
in :mod:`symveh.cli.main` lists them in help order (add a new one there).  A
command's function takes the parsed arguments and returns the exit status; it
raises :class:`symveh.SymvehError` for bad input.
"""

from symveh.cli.main import build_parser, main

__all__ = ["build_parser", "main"]
