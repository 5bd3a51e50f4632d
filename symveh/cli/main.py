"""The ``symveh`` command line: the parser, the dispatch to a command, and errors as exit status 2.

Commands and their JSON keys are a contract scripts rely on; see README.md.
Bad input prints one line naming the problem and exits with status 2.
"""

from __future__ import annotations

import argparse
import os
import sys
import warnings
from collections.abc import Sequence

from symveh.cli import (
    bode,
    check,
    compare,
    control,
    cornering,
    derivatives,
    export,
    generate,
    list_models,
    modes,
    report,
    show,
    simulate,
    steady,
    suspension_types,
    sweep,
    tf,
    verify,
)
from symveh.cli.support import make_parents
from symveh.errors import SymvehError

#: Command modules in the order ``symveh --help`` lists them; each adds its subcommand(s) with ``register``.
COMMANDS = (list_models, show, tf, modes, check, generate, bode, export, report, simulate, steady, derivatives,
            sweep, compare, cornering, control, suspension_types, verify)


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line and exit status 2."""

    def error(self, message: str):  # noqa: D102 - argparse hook
        self.exit(2, f"symveh: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``symveh`` command."""
    parents = make_parents()
    parser = _Parser(prog="symveh", description="Vehicle-dynamics models from free-body equations to numeric code.")
    parser.add_argument("--version", action="version", version=f"symveh {_version()}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for command in COMMANDS:
        command.register(sub, parents)
    return parser


def _version() -> str:
    from symveh.version import __version__

    return __version__


class _PipeSafe:
    """An output stream that keeps working when its reader goes away (``symveh check | head -1``).

    On the first broken pipe the file descriptor is pointed at the null
    device, so the command runs to its end and its exit status is kept.
    """

    def __init__(self, stream):
        self._stream = stream

    def write(self, text: str) -> int:
        try:
            return self._stream.write(text)
        except BrokenPipeError:
            self._detach()
            return len(text)

    def flush(self) -> None:
        try:
            self._stream.flush()
        except BrokenPipeError:
            self._detach()

    def _detach(self) -> None:
        devnull = os.open(os.devnull, os.O_WRONLY)
        try:
            os.dup2(devnull, self._stream.fileno())
        finally:
            os.close(devnull)

    def __getattr__(self, name: str):
        return getattr(self._stream, name)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit status."""
    parser = build_parser()
    args, extra = parser.parse_known_args(argv)
    # `verify MODEL TARGET -k_s`: an expression that starts with '-' looks like an option to argparse.
    if getattr(args, "dash_expression", False) and args.expression is None and len(extra) == 1 \
            and extra[0].startswith("-") and extra[0] not in ("-", "--"):
        args.expression, extra = extra[0], []
    if extra:
        parser.error(f"unrecognized arguments: {' '.join(extra)}")
    # Imported after parsing: --help and --version answer without sympy (symveh.numeric imports it).
    from symveh.numeric.forms import UncheckedFormsWarning

    real = sys.stdout, sys.stderr
    # Only real file descriptors can be redirected (not pytest's capture or a StringIO).
    sys.stdout, sys.stderr = (_PipeSafe(s) if _has_fd(s) else s for s in real)
    try:
        with warnings.catch_warnings():
            # Numeric commands refuse an unchecked model outright (or were told to use it): no warning on top.
            warnings.simplefilter("ignore", UncheckedFormsWarning)
            status = _run(args)
        sys.stdout.flush()
        return status
    finally:
        sys.stdout, sys.stderr = real


def _has_fd(stream) -> bool:
    try:
        stream.fileno()
    except (OSError, ValueError, AttributeError):  # pytest's capture, io.StringIO
        return False
    return True


def _run(args: argparse.Namespace) -> int:
    try:
        return args.func(args)
    except SymvehError as exc:
        print(f"symveh: error: {exc}", file=sys.stderr)
        return getattr(exc, "exit_status", 2)
    except RuntimeError as exc:
        # Generated modules (plain numpy, no symveh import) raise their own EquilibriumError.
        if type(exc).__name__ != "EquilibriumError":
            raise
        print(f"symveh: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
