"""``symveh tf MODEL --input IN --output OUT``: one exact transfer function, symbolic and at a parameter set."""

from __future__ import annotations

from symveh.cli.support import Parents, emit, load_model_arg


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


def register(sub, parents: Parents) -> None:
    """Add ``tf`` to the command line."""
    p = sub.add_parser("tf", parents=[parents.common, parents.numeric, parents.settable, parents.as_json],
                       help="one exact transfer function")
    p.add_argument("model")
    p.add_argument("--input", required=True, help="input name")
    p.add_argument("--output", required=True, help="output name")
    p.add_argument("--nested", action="store_true",
                   help="the compact exact form: wheels eliminated through a Schur complement (see symveh.nested)")
    p.set_defaults(func=cmd_tf)
