"""``symveh export MODEL --lang octave|c|julia|matlab|mat``: state space and transfer functions for other tools.

``--form symbolic`` writes formulas of the parameters; ``--form numeric`` the
linear model at one parameter set (defaults, or ``--set``) in numbers, at its
operating point, which the file's header lists with every parameter value.
``--form auto`` (the default) writes numbers for a model linearized at a
numerically solved equilibrium or whose expanded formulas would pass
:data:`symveh.codegen.export_point.EXPORT_MAX_CHARS`, formulas otherwise.
``--form symbolic`` past that size builds them in a forked worker within
:data:`~symveh.codegen.export_point.EXPORT_CPU_SECONDS` of CPU, and refuses, before
building anything, past :data:`~symveh.codegen.export_point.EXPORT_BUILD_MAX_CHARS`.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from symveh.cli.support import Parents, load_model_arg

LANGUAGES = ("octave", "c", "julia", "matlab", "mat")
#: Languages whose export is a binary file, written only with --output.
BINARY = ("mat",)


def render(model, lang: str, form: str = "auto", values: dict[str, float] | None = None,
           source: str | None = None) -> dict[str, str | bytes]:
    """File name -> text (or bytes) of the export of ``model`` in ``lang``.

    Parameters
    ----------
    model : Model
    lang : str
        One of :data:`LANGUAGES`.
    form : {"auto", "symbolic", "numeric"}
        Formulas of the parameters, or the linear model at one parameter set
        in numbers; ``auto`` gives numbers for a model linearized at a
        numerically solved equilibrium or whose expanded formulas would be
        large (:func:`symveh.codegen.export_point.export_form`).  ``mat`` is always numbers.
    values : dict, optional
        Parameter overrides (SI, or text with a unit): where the numbers are
        taken, or the values a symbolic export lists (and the MATLAB script assigns).
    source : str, optional
        How the model was named on the command line, for the header's
        "export again" lines (default: its name).

    Raises
    ------
    SymvehError
        ``form="symbolic"`` for a model linearized at a numerically solved
        equilibrium (no formula for that point), or whose formulas are estimated
        past :data:`~symveh.codegen.export_point.EXPORT_BUILD_MAX_CHARS` or do not
        build within :data:`~symveh.codegen.export_point.EXPORT_CPU_SECONDS`; a bad
        parameter value, or no equilibrium for it.
    """
    from symveh.codegen.export_point import export_choice, point_export
    from symveh.numeric import parameter_values

    values = dict(values or {})
    if lang == "mat":
        from symveh.codegen.export_matlab import render_mat

        return render_mat(model, values)
    choice = export_choice(model, form)
    if choice.form == "numeric":
        point = point_export(model, values, choice.characters)
        command = f"symveh export {source or model.name} --lang {lang}"
        return _render(lang, "numbers", model, point, command)
    si = parameter_values(model, values)  # checked even where the formulas take them as arguments
    if not choice.bounded:
        return render_symbolic(model, lang, si)
    return _bounded_symbolic(model, lang, si, choice.characters)


def render_symbolic(model, lang: str, values: dict[str, float]) -> dict[str, str]:
    """File name -> text of the export of ``model``'s formulas in ``lang`` (one of :data:`LANGUAGES` but mat).

    Parameters
    ----------
    model : Model
    lang : str
    values : dict
        SI parameter values the header lists (and the MATLAB script assigns).
    """
    return _render(lang, "formulas", model, model, values)


#: Language -> its writer module, the function writing the formulas, the one writing the numbers at a point,
#: and the suffix of its one file (None: the function returns file name -> text itself).
_WRITERS = {
    "c": ("symveh.codegen.export_c", "render_c", "render_c_point", ".c"),
    "julia": ("symveh.codegen.export_julia", "render_julia", "render_julia_point", ".jl"),
    "matlab": ("symveh.codegen.export_matlab", "render_matlab", "render_matlab_point", None),
    "octave": ("symveh.codegen.export_octave", "render_octave_files", "render_octave_point", None),
}


def _render(lang: str, kind: str, model, *args) -> dict[str, str]:
    """File name -> text from ``lang``'s writer of ``kind`` (``formulas`` or ``numbers``) called with ``args``."""
    import importlib

    module, formulas, numbers, suffix = _WRITERS[lang]
    text = getattr(importlib.import_module(module), formulas if kind == "formulas" else numbers)(*args)
    return {f"{model.name}{suffix}": text} if suffix else text


def _bounded_symbolic(model, lang: str, values: dict[str, float], characters: int) -> dict[str, str]:
    """:func:`render_symbolic` in a forked worker within the export's CPU and memory budget.

    Formulas past the size ``--form auto`` writes take tens of seconds to minutes to build and
    the estimate may be several times low (a chain): the budget stops one that would run away.
    """
    from symveh.codegen.export_point import EXPORT_CPU_SECONDS, EXPORT_MEMORY
    from symveh.cpu_budget import BudgetExceeded, run_bounded
    from symveh.errors import SymvehError

    try:
        return run_bounded(lambda: render_symbolic(model, lang, values), seconds=EXPORT_CPU_SECONDS,
                           memory=EXPORT_MEMORY)
    except BudgetExceeded as exc:
        limit = (f"{exc.limit:g} CPU seconds" if exc.resource == "cpu" else
                 f"{exc.limit / 2**30:g} GiB of memory" if exc.resource == "memory" else
                 f"{exc.limit:g} s of wall-clock time")
        raise SymvehError(f"the formulas of model {model.name!r} (estimated {characters:,} characters expanded) "
                          f"did not build within the export's limit of {limit}; use --form numeric for the "
                          "linear model at the parameters (--set) in numbers.") from None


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
    from symveh.units import split_assignment

    overrides = dict(split_assignment(item) for item in args.set)
    files = render(load_model_arg(args), args.lang, args.form, overrides, args.model)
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
    p = sub.add_parser("export", parents=[parents.common, parents.settable, parents.numeric],
                       help="state space and transfer functions for Octave/MATLAB, C or Julia; a MATLAB script "
                            "with named ss/tf objects; a .mat file")
    p.add_argument("model", help="built-in model name or path to a model file")
    p.add_argument("--lang", choices=LANGUAGES, required=True)
    p.add_argument("--form", choices=("auto", "symbolic", "numeric"), default="auto",
                   help="formulas of the parameters, or the linear model at the parameters (--set) in numbers; "
                        "auto: numbers for a model linearized at a numerically solved equilibrium or whose "
                        "expanded formulas would pass 400,000 characters, estimated first (default: auto); "
                        "symbolic is refused past 60 million estimated and stopped after 600 CPU seconds")
    p.add_argument("--output", "-o", metavar="DIR", help="folder to write the file(s) into (default: print)")
    p.set_defaults(func=cmd_export)
