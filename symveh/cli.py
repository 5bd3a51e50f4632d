"""The ``symveh`` command line.

Commands and their JSON keys are a contract scripts rely on; see README.md.
Bad input prints one line naming the problem and exits with status 2.
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys
import time
from collections.abc import Sequence

from symveh import commands
from symveh.cli_support import emit, load_model_arg, make_parents
from symveh.errors import SymvehError


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line and exit status 2."""

    def error(self, message: str):  # noqa: D102 - argparse hook
        self.exit(2, f"symveh: error: {message} (see {self.prog} --help)\n")


def cmd_list(args) -> int:
    """List built-in models (of the project in the current folder, or the package's)."""
    from symveh.loader import builtin_names, find_root, load_model

    root = find_root(args.root)
    rows = []
    for name in builtin_names(root):
        model = load_model(name, root)
        rows.append({"name": name, "title": model.title, "path": str(model.path)})
    emit(rows, args.json, "\n".join(f"{r['name']:<16} {r['title']}" for r in rows))
    return 0


def cmd_show(args) -> int:
    """Show parameters, both forms of the equations, their agreement and the matrices."""
    from symveh import display
    from symveh.derivation import derive

    d = derive(load_model_arg(args))
    if args.json:
        emit(display.show_json(d), True, "")
    else:
        render = {"text": display.show_text, "latex": display.show_latex, "markdown": display.show_markdown}
        sys.stdout.write(render[args.format](d))
    return 0


def cmd_tf(args) -> int:
    """Print one transfer function, symbolic and at a parameter set."""
    import sympy as sp

    from symveh import numeric
    from symveh.derivation import derive
    from symveh.transfer_policy import tf_policy

    model = load_model_arg(args)
    model.input_index(args.input)
    model.output_index(args.output)
    values = numeric.parse_settings(model, args.set)
    d = derive(model)
    num, den = numeric.tf_coefficients(model, args.input, args.output, values)
    data = {"model": model.name, "input": args.input, "output": args.output, "parameters": values,
            "num": num, "den": den}
    if args.nested:
        from symveh.nested import describe, nested_form

        head, data["nested"] = describe(nested_form(d.linear, model), args.input, args.output)
    elif not tf_policy(d.linear).symbolic:
        # Symbolic polynomials at a numerically solved equilibrium are not expanded (see Derivation.transfer).
        data.update(num_symbolic=None, den_symbolic=None, operating_point="static equilibrium, solved numerically")
        head = [f"{args.output}/{args.input} of {model.name} at its static equilibrium (solved numerically; "
                "coefficients from det(M s^2 + C s + K) evaluated there, no symbolic form):"]
    else:
        num_sym, den_sym = d.transfer.get(args.input, args.output)
        data.update(num_symbolic=str(num_sym.as_expr()), den_symbolic=str(den_sym.as_expr()))
        head = [f"{args.output}/{args.input} of {model.name} (exact, from det(M s^2 + C s + K)):",
                sp.pretty(num_sym.as_expr() / den_sym.as_expr(), use_unicode=False)]
    text = "\n".join([
        *head,
        "",
        "at the parameters " + ", ".join(f"{k}={v:g}" for k, v in values.items()) + ":",
        f"  num = {_poly_text(num)}",
        f"  den = {_poly_text(den)}",
    ])
    emit(data, args.json, text)
    return 0


def _poly_text(coeffs: list[float]) -> str:
    """``[1.0, 4.0, 400.0]`` -> ``1*s**2 + 4*s + 400`` (exact digits, highest power first)."""
    degree = len(coeffs) - 1
    terms = []
    for i, c in enumerate(coeffs):
        power = degree - i
        if c == 0 and len(coeffs) > 1:
            continue
        base = f"{c:.12g}"
        terms.append(base if power == 0 else f"{base}*s" if power == 1 else f"{base}*s**{power}")
    return " + ".join(terms).replace("+ -", "- ") or "0"


def cmd_modes(args) -> int:
    """Undamped natural frequencies and mode shapes, damped poles."""
    from symveh import numeric

    model = load_model_arg(args)
    result = numeric.modes(model, numeric.parse_settings(model, args.set))
    lines = [f"Undamped modes of {model.name} (coordinates {', '.join(result.coordinates)}):"]
    for wn, hz, shape in zip(result.undamped_wn_rad_s, result.undamped_wn_hz, result.mode_shapes):
        lines.append(f"  {wn:12.6g} rad/s {hz:10.5g} Hz   shape [{', '.join(f'{v:+.5g}' for v in shape)}]")
    lines.append("Poles (damped):")
    for p, wn, z in zip(result.poles, result.wn_rad_s, result.zeta):
        lines.append(f"  {p.real:+12.6g} {p.imag:+12.6g}j   wn {wn:10.6g} rad/s   zeta {z:8.4g}")
    emit(result.to_json(), args.json, "\n".join(lines))
    return 0


def cmd_check(args) -> int:
    """Run every check on one model or on all; exit 1 if any fails."""
    from symveh.checks import run_checks
    from symveh.loader import builtin_names, find_root, load_model

    root = find_root(args.root)
    names = [args.model] if args.model else builtin_names(root)
    outcomes = []
    for name in names:
        outcomes += run_checks(load_model(name, root))
    lines = [f"{'model':<14} {'check':<24} {'result':<6} detail"]
    lines += [f"{o.model:<14} {o.name:<24} {'PASS' if o.passed else 'FAIL':<6} {o.detail}" for o in outcomes]
    failed = sum(not o.passed for o in outcomes)
    lines.append(f"{len(outcomes) - failed} passed, {failed} failed")
    emit([o.to_json() for o in outcomes], args.json, "\n".join(lines))
    return 1 if failed else 0


def cmd_generate(args) -> int:
    """Write generated/ (or, with --check, verify it); exit 1 naming each stale file."""
    from symveh.codegen import files
    from symveh.loader import builtin_names, find_root, is_path_like, load_model

    root = find_root(args.root)
    names = [args.model] if args.model else builtin_names(root)
    models = [load_model(n, root) for n in names]
    if args.check:
        results = [files.check_generated(m, root) for m in models]
        if not args.model:
            results += files.orphans(root, names)
        bad = [r for r in results if not r.ok]
        for r in results:
            print(("ok     " if r.ok else f"{r.status.upper():<7}") + f" {r.reason}")
        return 1 if bad else 0
    in_project = not (args.model and is_path_like(args.model))
    for model in models:
        start = time.perf_counter()
        path = files.generate(model, root if in_project else None)
        print(f"wrote {path} ({time.perf_counter() - start:.1f} s)", flush=True)
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``symveh`` command."""
    parents = make_parents()
    common, settable, as_json = parents.common, parents.settable, parents.as_json

    parser = _Parser(prog="symveh", description="Vehicle-dynamics models from free-body equations to numeric code.")
    parser.add_argument("--version", action="version", version=f"symveh {_version()}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    p = sub.add_parser("list", parents=[common, as_json], help="list the built-in models")
    p.set_defaults(func=cmd_list)
    p = sub.add_parser("show", parents=[common, as_json], help="equations, agreement and matrices of a model")
    p.add_argument("model", help="built-in model name or path to a model file")
    p.add_argument("--format", choices=["text", "latex", "markdown"], default="text")
    p.set_defaults(func=cmd_show)
    p = sub.add_parser("tf", parents=[common, settable, as_json], help="one exact transfer function")
    p.add_argument("model")
    p.add_argument("--input", required=True, help="input name")
    p.add_argument("--output", required=True, help="output name")
    p.add_argument("--nested", action="store_true",
                   help="the compact exact form: wheels eliminated through a Schur complement (see symveh.nested)")
    p.set_defaults(func=cmd_tf)
    p = sub.add_parser("modes", parents=[common, settable, as_json], help="natural frequencies, mode shapes, poles")
    p.add_argument("model")
    p.set_defaults(func=cmd_modes)
    p = sub.add_parser("check", parents=[common, as_json], help="run every check; exit 1 if any fails")
    p.add_argument("model", nargs="?")
    p.set_defaults(func=cmd_check)
    p = sub.add_parser("generate", parents=[common], help="write generated/ (or --check it)")
    p.add_argument("model", nargs="?")
    p.add_argument("--check", action="store_true", help="exit 1 naming every stale or hand-edited file")
    p.set_defaults(func=cmd_generate)
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda i: i.name):
        importlib.import_module(f"symveh.commands.{info.name}").register(sub, parents)
    return parser


def _version() -> str:
    from symveh.version import __version__

    return __version__


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit status."""
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except SymvehError as exc:
        print(f"symveh: error: {exc}", file=sys.stderr)
        return 2
    except RuntimeError as exc:
        # Generated modules (plain numpy, no symveh import) raise their own EquilibriumError.
        if type(exc).__name__ != "EquilibriumError":
            raise
        print(f"symveh: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # e.g. piped into head
        return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
