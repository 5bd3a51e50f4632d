"""``symveh tf MODEL --input IN --output OUT``: one exact transfer function, symbolic and at a parameter set.

The form (expanded, nested or compact) is the one asked for, or else chosen from an estimate of the
expanded form's size made before it is built (:func:`symveh.transfer_policy.choose_form`); the output
says which form it shows and how to ask for the others.
"""

from __future__ import annotations

import re

from symveh.cli.support import Parents, emit, load_model_arg

#: What the symbolic polynomials are, printed with them.
ORIGIN = ("exact, from det(M s^2 + C s + K) by Cramer's rule; descending powers of s, coefficients factored "
          "where shorter")

#: Visible characters of a LaTeX row: the report's line, less a margin for wide letters (subscripted names).
TEX_ROOM = 50


def cmd_tf(args) -> int:
    """Print one transfer function, symbolic and at a parameter set, in the form chosen or asked for."""
    from symveh import numeric
    from symveh.derivation import derive
    from symveh.errors import SymvehError
    from symveh.transfer_policy import choose_form, tf_policy

    asked = [form for form in ("expanded", "nested", "compact") if getattr(args, form)]
    if len(asked) > 1:
        raise SymvehError(f"--{' and --'.join(asked)} are forms of the same transfer function; give one of them.")
    model = load_model_arg(args)
    model.input_index(args.input)
    model.output_index(args.output)
    values = numeric.parse_settings(model, args.set)
    d = derive(model)
    if args.compact and d.linear.numeric_equilibrium:
        raise SymvehError(f"model {model.name!r} is linearized at a numerically solved equilibrium, whose point the "
                          "compact form would hold only as unknown symbols; drop --compact for the transfer function "
                          "at the parameter set.")
    symbolic_policy = tf_policy(d.linear).symbolic
    choice = None
    if symbolic_policy or asked:
        choice = choose_form(d.linear, model.output_index(args.output), model.input_index(args.input),
                             asked[0] if asked else None, f"{args.output}/{args.input} of {model.name}")
    num, den = numeric.tf_coefficients(model, args.input, args.output, values)
    data = {"model": model.name, "input": args.input, "output": args.output, "parameters": values,
            "num": num, "den": den}
    symbolic = nested = compact = None
    form = choice.form if choice else "numeric"
    if form == "expanded" and not symbolic_policy:
        raise SymvehError(f"model {model.name!r} is large and linearized at a numerically solved equilibrium, so its "
                          "transfer functions have no symbolic form; drop --expanded for the coefficients at the "
                          "parameter set.")
    if form in ("nested", "compact"):
        shorts = _short_forms(d, model, args, [form] if choice.asked or form == "compact" else ["nested", "compact"])
        # Chosen by the estimate: the shorter of the two exact short forms (the nested one reads as a
        # vehicle's structure, the compact one stays short for any structure).
        form = min(shorts, key=lambda f: len("\n".join(shorts[f][1])))
        value, head, data[form] = shorts[form]
        nested, compact = (value, None) if form == "nested" else (None, value)
        choice = choice.shown_as(form)
    elif form == "numeric":
        # Symbolic polynomials at a numerically solved equilibrium are not expanded (see Derivation.transfer).
        data.update(num_symbolic=None, den_symbolic=None, operating_point="static equilibrium, solved numerically")
        from symveh import text_layout as tl

        head = tl.prose(f"{args.output}/{args.input} of {model.name} at its static equilibrium (solved numerically; "
                        "coefficients from det(M s^2 + C s + K) evaluated there, no symbolic form):", tl.line_width())
    else:
        symbolic = _expanded(d, args.input, args.output, choice)
        data.update(num_symbolic=str(symbolic[0].as_expr()), den_symbolic=str(symbolic[1].as_expr()))
        head = _symbolic_text(args, model.name, *symbolic)
    data["form"] = form
    if choice is not None:
        data["expanded_estimate"] = {"characters": choice.estimate.characters, "terms_bound": choice.estimate.terms}
        data["form_note"] = choice.note()
    if args.json:
        emit(data, True, "")
        return 0
    if args.format == "text":
        emit(data, False, _text(head, values, num, den, choice.note() if choice else None))
    else:
        emit(data, False, _typeset(args, model.name, values, num, den, symbolic, nested, compact,
                                   choice.note() if choice else None))
    return 0


def _short_forms(d, model, args, forms: list[str]) -> dict:
    """``form -> (value, text lines, JSON dict)`` of the nested and/or compact form of one pair."""
    from symveh.errors import SymvehError

    out = {}
    if "compact" in forms:
        from symveh.compact_tf import compact_pair, describe, readable

        compact = readable(compact_pair(d.linear, model, args.output, args.input))
        out["compact"] = (compact, *describe(compact, model.name, args.input, args.output))
    if "nested" in forms:
        from symveh.nested import describe, nested_form

        try:
            nested = nested_form(d.linear, model)
        except SymvehError:
            if forms == ["nested"]:
                raise
        else:
            out["nested"] = (nested, *describe(nested, args.input, args.output))
    return out


def _expanded(d, input: str, output: str, choice) -> tuple:
    """The expanded ``(num, den)``; one larger than the default size is built under a CPU and memory budget."""
    from symveh.errors import SymvehError
    from symveh.transfer_policy import EXPANDED_CPU_SECONDS, EXPANDED_DEFAULT_MAX_CHARS, EXPANDED_MEMORY

    if choice.estimate.characters <= EXPANDED_DEFAULT_MAX_CHARS:
        return d.transfer.get(input, output)
    from symveh.cpu_budget import BudgetExceeded, run_bounded
    from symveh.poly_transport import pack_poly, unpack_poly

    try:
        packed = run_bounded(lambda: tuple(pack_poly(p) for p in d.transfer.get(input, output)),
                             seconds=EXPANDED_CPU_SECONDS, memory=EXPANDED_MEMORY)
        return tuple(unpack_poly(p) for p in packed)
    except BudgetExceeded as exc:
        raise SymvehError(f"the expanded form of {output}/{input} ran out of its {exc.resource} budget (estimated "
                          f"{choice.estimate.characters:,} characters); use --compact (or --nested) for its exact "
                          "short form.") from None


def _symbolic_text(args, model: str, num, den) -> list[str]:
    from symveh import text_layout as tl

    width = tl.line_width()
    room = width - 9
    return [*tl.prose(f"{args.output}/{args.input} of {model} ({ORIGIN}):", width),
            f"  {args.output}/{args.input} = N(s)/D(s)",
            *tl.equation("N(s)", tl.poly_lines(num, room), width=width),
            *tl.equation("D(s)", tl.poly_lines(den, room), width=width)]


def _text(head: list[str], values: dict, num: list[float], den: list[float], note: str | None = None) -> str:
    from symveh import text_layout as tl

    width = tl.line_width()
    settings = ", ".join(f"{k}={v:g}" for k, v in values.items())
    return "\n".join([
        *head,
        *(tl.prose(note, width) if note else []),
        "",
        *tl.prose(f"at the parameters {settings}:", width),
        *tl.equation("num", tl.number_poly_lines(num, width - 8), width=width),
        *tl.equation("den", tl.number_poly_lines(den, width - 8), width=width),
    ])


def _tex_number(value: float) -> str:
    """``2698500000.0`` -> ``2.6985 \\times 10^{9}`` (12 significant digits)."""
    body = f"{value + 0.0:.12g}"
    match = re.fullmatch(r"(-?[0-9.]+)e([+-])0*([0-9]+)", body)
    if match:
        mantissa, sign, exponent = match.groups()
        body = rf"{mantissa} \times 10^{{{'-' if sign == '-' else ''}{exponent}}}"
    return body


def _tex_numbers(lhs: str, coeffs: list[float]) -> list[str]:
    """``lhs &= ...`` rows of numeric coefficients, highest power first, as many terms to a row as fit a line."""
    from symveh.report_breaks import width

    degree = len(coeffs) - 1
    terms = []
    for i, c in enumerate(coeffs):
        power = degree - i
        if c == 0 and len(coeffs) > 1:
            continue
        s = "" if power == 0 else "s" if power == 1 else f"s^{{{power}}}"
        terms.append(("-" if c < 0 else "+") + " " + _tex_number(abs(c)) + (rf"\, {s}" if s else ""))
    if not terms:
        return [f"{lhs} &= 0"]
    terms[0] = terms[0][2:] if terms[0].startswith("+") else "-" + terms[0][2:]
    rows = [terms[0]]
    for term in terms[1:]:
        if width(rows[-1] + term) + 2 * (rows[-1] + term).count(r"\times") > TEX_ROOM:  # a times sign is wide
            rows.append(term)
        else:
            rows[-1] += " " + term
    return [f"{lhs} &= {rows[0]}", *(rf"&\quad {row}" for row in rows[1:])]


def _typeset(args, model: str, values: dict, num: list[float], den: list[float], symbolic, nested,
             compact=None, note: str | None = None) -> str:
    """The transfer function as LaTeX (``align*``) or Markdown (``$$`` blocks)."""
    import sympy as sp

    from symveh import text_layout as tl
    from symveh.report_breaks import aligned, poly_rows
    from symveh.report_breaks import rows as broken
    from symveh.typeset import escape_tex, tex_name

    lhs = rf"\frac{{{tex_name(args.output)}}}{{{tex_name(args.input)}}}(s)"
    blocks: list[list[str]] = []
    if symbolic is not None:
        intro = f"{args.output}/{args.input} of {model} ({ORIGIN})"
        blocks.append([rf"{lhs} &= \frac{{N(s)}}{{\Delta(s)}}"])
        blocks.append(poly_rows("N(s)", tl.coefficients(symbolic[0]), room=TEX_ROOM))
        blocks.append(poly_rows(r"\Delta(s)", tl.coefficients(symbolic[1]), room=TEX_ROOM))
    elif nested is not None:
        intro = (f"{args.output}/{args.input} of {model}, nested (exact; the coordinates "
                 f"{', '.join(nested.leaves)} eliminated through their own impedances)")
        blocks.append(broken(lhs, nested.transfer(args.input, args.output)))
    elif compact is not None:
        intro = (f"{args.output}/{args.input} of {model}, compact (exact; det Z and the bordered determinant by sparse "
                 f"elimination, every intermediate a named temporary; {compact.size} operations)")
        blocks.append([rf"{lhs} &= \frac{{N(s)}}{{\Delta(s)}}"])
        for label, line in (("N(s)", compact.num), (r"\Delta(s)", compact.den)):
            for name, expr in line.steps:
                blocks.append(broken(sp.latex(name), expr))
            blocks.append(broken(label, line.result))
    else:
        intro = f"{args.output}/{args.input} of {model} at its static equilibrium (solved numerically; no symbolic form)"
    if note:
        intro = f"{intro}; {note}"
    settings = ", ".join(f"{k} = {v:g}" for k, v in values.items())
    numbers = [*_tex_numbers("N(s)", num), *_tex_numbers(r"\Delta(s)", den)]
    if args.format == "latex":
        out = [f"% {intro}", r"\begin{align*}", " \\\\\n".join(row for block in blocks for row in block),
               r"\end{align*}", f"At the parameters {escape_tex(settings)}:", r"\begin{align*}",
               " \\\\\n".join(numbers), r"\end{align*}"]
        if not blocks:
            out = out[:1] + out[4:]
        return "\n".join(out)
    out = [f"**{intro}**", ""]
    out += [f"$${aligned(block)}$$" for block in blocks]
    out += ["", f"At the parameters {settings}:", "", f"$${aligned(numbers)}$$"]
    return "\n".join(out)


def register(sub, parents: Parents) -> None:
    """Add ``tf`` to the command line."""
    p = sub.add_parser("tf", parents=[parents.common, parents.numeric, parents.settable, parents.as_json],
                       help="one exact transfer function")
    p.add_argument("model")
    p.add_argument("--input", required=True, help="input name")
    p.add_argument("--output", required=True, help="output name")
    p.add_argument("--expanded", action="store_true",
                   help="the expanded polynomials (the default while they are short; refused when too large to build)")
    p.add_argument("--nested", action="store_true",
                   help="the nested exact form: wheels eliminated through a Schur complement (see symveh.nested)")
    p.add_argument("--compact", action="store_true",
                   help="the exact form of any model as numbered steps: sparse elimination (see symveh.compact_tf)")
    p.add_argument("--format", choices=["text", "latex", "markdown"], default="text",
                   help="plain text for a terminal (default), LaTeX or Markdown")
    p.set_defaults(func=cmd_tf)
