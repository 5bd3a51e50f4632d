"""``symveh derivatives MODEL``: the six stability and control derivatives of a handling model."""

from __future__ import annotations

import argparse

from symveh.cli.support import Parents, emit, load_model_arg


def cmd_derivatives(args: argparse.Namespace) -> int:
    """The six stability and control derivatives, derived from the model, with their meanings."""
    import sympy as sp

    from symveh.handling.derivatives import DERIVATIVE_UNITS, DERIVATIVES, handling_model

    h = handling_model(load_model_arg(args))
    if args.json:
        emit({name: {"expr": str(h.derivatives[name]), "latex": sp.latex(h.derivatives[name]), "unit": DERIVATIVE_UNITS[name],
                     "meaning": DERIVATIVES[name][1]} for name in DERIVATIVES}, True, "")
    elif args.format == "latex":
        inputs = ", ".join(sp.latex(sp.Symbol(u.name)) for u in h.model.inputs)
        emit(None, False, h.latex() + "\n" + rf"\begin{{equation*}}\begin{{bmatrix}}\dot\beta \\ \dot r\end{{bmatrix}} = "
             rf"{sp.latex(h.A)} \begin{{bmatrix}}\beta \\ r\end{{bmatrix}} + {sp.latex(h.B)}\,[{inputs}]^T\end{{equation*}}")
    else:
        lines = [f"{name:<8} = {str(h.derivatives[name]):<28} [{DERIVATIVE_UNITS[name]}]  {DERIVATIVES[name][1]}"
                 for name in DERIVATIVES]
        lines += ["", f"[beta', r'] = A [beta, r] + B [{', '.join(u.name for u in h.model.inputs)}]",
                  "A =", sp.pretty(h.A, use_unicode=False), "B =", sp.pretty(h.B, use_unicode=False)]
        emit(None, False, "\n".join(lines))
    return 0


def register(sub, parents: Parents) -> None:
    """Add ``derivatives`` to the command line."""
    p = sub.add_parser("derivatives", parents=[parents.common, parents.numeric, parents.as_json],
                       help="the six stability and control derivatives of a handling model")
    p.add_argument("model")
    p.add_argument("--format", choices=["text", "latex"], default="text")
    p.set_defaults(func=cmd_derivatives)
