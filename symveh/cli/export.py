"""``symveh export MODEL --lang octave|c|julia|matlab|mat``: state space and transfer functions for other tools."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from symveh.cli.support import Parents, load_model_arg

LANGUAGES = ("octave", "c", "julia", "matlab", "mat")
#: Languages whose export is a binary file, written only with --output.
BINARY = ("mat",)


def render(model, lang: str) -> dict[str, str | bytes]:
    """File name -> text of the export of ``model`` in ``lang``.

    Raises
    ------
    SymvehError
        For a model linearized at a numerically solved equilibrium, in every
        language but ``mat``: its matrices are functions of that point, which
        the exported code would have to solve for (only the generated numpy
        module does; the .mat file holds its numbers at the defaults).
    """
    from symveh.derivation import derive
    from symveh.errors import SymvehError

    if lang == "mat":
        from symveh.codegen.export_matlab import render_mat

        return render_mat(model)
    if derive(model).linear.numeric_equilibrium:
        raise SymvehError(
            f"model {model.name!r} is linearized at a numerically solved equilibrium, which exports do not "
            f"solve; export --lang mat (its numbers at the defaults) or use its generated numpy module "
            "(static_equilibrium, state_space) instead."
        )
    if lang == "c":
        from symveh.codegen.export_c import render_c

        return {f"{model.name}.c": render_c(model)}
    if lang == "julia":
        from symveh.codegen.export_julia import render_julia

        return {f"{model.name}.jl": render_julia(model)}
    if lang == "matlab":
        from symveh.codegen.export_matlab import render_matlab

        return render_matlab(model)
    from symveh.codegen.export_octave import render_octave_files

    return render_octave_files(model)


def cmd_export(args: argparse.Namespace) -> int:
    """Print the export, or write its file(s) into the folder ``--output``."""
    from symveh.cli.outputs import Outputs
    from symveh.errors import SymvehError

    if args.output is not None:
        folder = Path(args.output).expanduser()
        if not str(args.output).strip():
            raise SymvehError("--output is empty; give a folder to write the export into.")
        if folder.exists() and not folder.is_dir():
            raise SymvehError(f"--output {args.output} is a file, not a folder; give a folder to write into.")
    elif args.lang in BINARY:
        raise SymvehError(f"--lang {args.lang} writes a binary file; give --output DIR, the folder to write it into.")
    files = render(load_model_arg(args), args.lang)
    if not args.output:
        for name, text in files.items():
            if len(files) > 1:
                sys.stdout.write(f"%% file: {name}\n")
            sys.stdout.write(text)
        return 0
    outs = Outputs()
    for name, text in files.items():
        outs.put(outs.file("--output", folder / name, folder_ok=True), text)
    outs.commit()  # all files or none
    for name in files:
        print(f"wrote {folder / name}")
    return 0


def register(sub: argparse._SubParsersAction, parents: Parents) -> None:
    """Add the ``export`` subcommand."""
    p = sub.add_parser("export", parents=[parents.common, parents.numeric],
                       help="state space and transfer functions for Octave/MATLAB, C or Julia; a MATLAB script "
                            "with named ss/tf objects; a .mat file")
    p.add_argument("model", help="built-in model name or path to a model file")
    p.add_argument("--lang", choices=LANGUAGES, required=True)
    p.add_argument("--output", "-o", metavar="DIR", help="folder to write the file(s) into (default: print)")
    p.set_defaults(func=cmd_export)
