"""Pieces every ``symveh`` command shares: common options, model loading, output."""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from symveh.finite import finite_json, non_finite_note

if TYPE_CHECKING:  # the model layer imports sympy: not needed to build the parser (--help, --version)
    from symveh.model import Model


@dataclass(frozen=True)
class Parents:
    """Parent parsers holding the options several commands share.

    Attributes
    ----------
    common : argparse.ArgumentParser
        ``--root DIR``.
    settable : argparse.ArgumentParser
        ``--set NAME=VALUE`` (repeatable).
    as_json : argparse.ArgumentParser
        ``--json``.
    numeric : argparse.ArgumentParser
        ``--unchecked-forms``: a command computing numbers from the model, which
        refuses a model whose Newton and Lagrange forms do not agree unless given.
    """

    common: argparse.ArgumentParser
    settable: argparse.ArgumentParser
    as_json: argparse.ArgumentParser
    numeric: argparse.ArgumentParser


class LazyHelp:
    """An option's help text read from a module when argparse shows it, not when the parser is built.

    ``symveh --help`` and ``--version`` build every subcommand's parser; a help
    text that lives in a module importing sympy (the road syntax, the
    requirement syntax) would make them pay for sympy.  argparse formats a
    help text with ``%``, which is where this one is looked up.
    """

    def __init__(self, module: str, name: str) -> None:
        self.module, self.name = module, name

    def __str__(self) -> str:
        import importlib

        return getattr(importlib.import_module(self.module), self.name)

    def __mod__(self, params: dict) -> str:
        return str(self) % params

    def __contains__(self, text: str) -> bool:
        return text in str(self)

    def __bool__(self) -> bool:
        return bool(str(self))

    def __getattr__(self, attribute: str) -> Any:
        # argparse treats a help text as a str (``help.strip()``, ``help.splitlines()``, ...):
        # every other str method is the loaded text's own.
        if attribute.startswith("__") or attribute in ("module", "name"):
            raise AttributeError(attribute)
        return getattr(str(self), attribute)


def make_parents() -> Parents:
    """Build the shared parent parsers."""
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--root", metavar="DIR", help="project folder holding models/ and generated/")
    settable = argparse.ArgumentParser(add_help=False)
    settable.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                          help="override a parameter, optionally with a unit (m_s=500lb)")
    as_json = argparse.ArgumentParser(add_help=False)
    as_json.add_argument("--json", action="store_true", help="print JSON")
    numeric = argparse.ArgumentParser(add_help=False)
    numeric.add_argument("--unchecked-forms", action="store_true",
                         help="use the model even though its Newton and Lagrange forms disagree "
                              "(or only the Newton form is declared)")
    return Parents(common, settable, as_json, numeric)


def load_model_arg(args: argparse.Namespace) -> Model:
    """The model named by ``args.model`` (a built-in name or a path), under ``args.root``.

    A name is looked up in ``--root DIR`` only when it is given; without it a
    name missing from the current project comes from the installed package.
    A command with the ``numeric`` options refuses, with exit status 1, a model
    whose Newton and Lagrange forms were not shown to agree, unless
    ``--unchecked-forms`` is given (:mod:`symveh.numeric.forms`).
    """
    from symveh.loader import find_root, load_model

    model = load_model(args.model, find_root(args.root), fallback=args.root is None)
    if hasattr(args, "unchecked_forms"):
        from symveh.numeric.forms import require_cross_checked
        from symveh.numeric.loader import load_generated

        require_cross_checked(load_generated(model), allow=args.unchecked_forms)
    return model


def emit(data: Any, as_json: bool, text: str) -> None:
    """Print ``data`` as strict JSON when asked, else the human-readable ``text``.

    Non-finite numbers become null with a reason (:func:`finite_json`); the
    JSON is never written with NaN or Infinity tokens.  A top-level list has no
    place for the reason, so it goes to stderr as a note.
    """
    if as_json and isinstance(data, (list, tuple)) and (note := non_finite_note(data)):
        print(f"symveh: note: {note}", file=sys.stderr)
    print(json.dumps(finite_json(data), indent=2, allow_nan=False) if as_json else text)
