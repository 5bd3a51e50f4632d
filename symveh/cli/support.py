"""Pieces every ``symveh`` command shares: common options, model loading, output."""

from __future__ import annotations

import argparse
import json
from dataclasses import dataclass
from typing import Any

from symveh.finite import finite_json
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
    """

    common: argparse.ArgumentParser
    settable: argparse.ArgumentParser
    as_json: argparse.ArgumentParser


def make_parents() -> Parents:
    """Build the shared parent parsers."""
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--root", metavar="DIR", help="project folder holding models/ and generated/")
    settable = argparse.ArgumentParser(add_help=False)
    settable.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                          help="override a parameter, optionally with a unit (m_s=500lb)")
    as_json = argparse.ArgumentParser(add_help=False)
    as_json.add_argument("--json", action="store_true", help="print JSON")
    return Parents(common, settable, as_json)


def load_model_arg(args: argparse.Namespace) -> Model:
    """The model named by ``args.model`` (a built-in name or a path), under ``args.root``.

    A name is looked up in ``--root DIR`` only when it is given; without it a
    name missing from the current project comes from the installed package.
    """
    from symveh.loader import find_root, load_model

    return load_model(args.model, find_root(args.root), fallback=args.root is None)


def emit(data: Any, as_json: bool, text: str) -> None:
    """Print ``data`` as strict JSON when asked, else the human-readable ``text``.

    Non-finite numbers become null with a reason (:func:`finite_json`); the
    JSON is never written with NaN or Infinity tokens.
    """
    print(json.dumps(finite_json(data), indent=2, allow_nan=False) if as_json else text)
