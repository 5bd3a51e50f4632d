"""``symveh modes MODEL``: undamped natural frequencies and mode shapes, damped poles.

Each pole says what it is: an oscillatory pair (natural frequency and damping
ratio), a real, non-oscillatory pole (its time constant), or a free one (zero:
a rigid-body or integrating mode); an unstable one says how fast it grows.
"""

from __future__ import annotations

import numpy as np

from symveh import derivation_cache
from symveh.cli.support import Parents, emit, load_model_arg


def _clean(value: float, scale: float) -> float:
    """0 for rounding (below 1e-9 of the scale), never -0."""
    return 0.0 if abs(value) <= 1e-9 * scale else float(value) + 0.0


def pole_text(p: complex, wn: float, zeta: float, kind: str, unstable: bool, scale: float) -> str:
    """One pole as a line: its value and what it is (oscillatory, real, free; unstable when it grows)."""
    re, im = _clean(p.real, scale), _clean(p.imag, scale)
    value = f"{re:+12.6g} {im:+12.6g}j"
    if kind == "free":
        return f"{value}   free: 0 rad/s, neither decays nor grows (a rigid-body or integrating mode)"
    if kind == "real":
        if unstable:
            return f"{value}   real, UNSTABLE: grows as e^({re:.4g} t), doubling every {np.log(2) / re:.4g} s"
        return f"{value}   real: non-oscillatory, decays with time constant {-1 / re:.4g} s"
    line = f"{value}   wn {wn:10.6g} rad/s   zeta {_clean(zeta, 1.0):8.4g}"
    if unstable:
        return line + f"   UNSTABLE: oscillation grows as e^({re:.4g} t)"
    return line + ("   undamped: oscillates without decay" if re == 0 else "")


def _mode_frequency(wn: float, hz: float, grow: float, free: bool) -> str:
    if grow > 0:
        return f"imaginary: negative stiffness, undamped it grows as e^({grow:.4g} t)"
    if free:
        return f"{0.0:12.6g} rad/s {0.0:10.5g} Hz (free: no restoring stiffness, a rigid-body mode)"
    return f"{wn:12.6g} rad/s {hz:10.5g} Hz"


def _free_modes(result) -> np.ndarray:
    """Undamped modes at 0 rad/s to rounding (``w^2`` within 1e-9 of the largest ``|w^2|``)."""
    w2 = np.where(np.isnan(result.undamped_wn_rad_s), -result.undamped_growth_rate**2, result.undamped_wn_rad_s**2)
    return np.abs(w2) <= 1e-9 * max(float(np.max(np.abs(w2))), 1e-300)


def modes_text(name: str, result) -> str:
    """The text of ``symveh modes``."""
    lines = [f"Undamped modes of {name} (K v = w^2 M v; coordinates {', '.join(result.coordinates)}):"]
    free = _free_modes(result)
    for wn, hz, shape, grow, f in zip(result.undamped_wn_rad_s, result.undamped_wn_hz, result.mode_shapes,
                                      result.undamped_growth_rate, free):
        lines.append(f"  {_mode_frequency(wn, hz, grow, f)}   shape [{', '.join(_shape(v) for v in shape)}]")
    lines.append("Poles (damped: eigenvalues of A):")
    kinds, unstable = result.pole_kinds()
    scale = float(np.max(np.abs(result.poles))) if len(result.poles) else 1.0
    for p, wn, z, kind, grows in zip(result.poles, result.wn_rad_s, result.zeta, kinds, unstable):
        lines.append("  " + pole_text(p, wn, z, kind, grows, scale))
    return "\n".join(lines)


def _shape(v: float) -> str:
    return "0" if v == 0 else f"{v:+.5g}"


def modes_typeset(name: str, result, fmt: str) -> str:
    """The modes as a LaTeX (``tabular``) or Markdown table."""
    import sympy as sp

    from symveh.typeset import escape_tex, tex

    coords = [tex(sp.Symbol(q)) for q in result.coordinates]
    free = _free_modes(result)
    kinds, unstable = result.pole_kinds()
    scale = float(np.max(np.abs(result.poles))) if len(result.poles) else 1.0
    mode_rows = []
    wide = len(coords) > 4   # a column per coordinate would run off a printed page
    for wn, hz, shape, grow, f in zip(result.undamped_wn_rad_s, result.undamped_wn_hz, result.mode_shapes,
                                      result.undamped_growth_rate, free):
        if grow > 0:
            rate = f"$e^{{{grow:.4g} t}}$" if fmt == "latex" else f"e^({grow:.4g} t)"
            freq, note = ("imaginary", "-"), f"negative stiffness: grows as {rate}"
        else:
            freq, note = (f"{0.0 if f else wn:.6g}", f"{0.0 if f else hz:.5g}"), "free (rigid-body)" if f else ""
        if wide:  # one cell per mode: "z +1, theta +0.19, ..." wraps inside the page
            cells = [", ".join(f"${c}$ {_shape(v)}" for c, v in zip(coords, shape))]
        else:
            cells = [_shape(v) for v in shape]
        mode_rows.append([*freq, *cells, note])
    pole_rows = []
    for p, wn, z, kind, grows in zip(result.poles, result.wn_rad_s, result.zeta, kinds, unstable):
        re, im = _clean(p.real, scale), _clean(p.imag, scale)
        what = {"free": "free (0)", "real": "real, non-oscillatory", "oscillatory": "oscillatory"}[kind]
        what += ", unstable" if grows else ""
        osc = kind == "oscillatory"
        pole_rows.append([f"{re:+.6g} {im:+.6g}j", f"{wn:.6g}" if osc else "-", f"{_clean(z, 1.0):.4g}" if osc else "-",
                          what])
    mode_head = ["omega_n [rad/s]", "f_n [Hz]", *(["shape"] if wide else result.coordinates), "note"]
    pole_head = ["pole", "omega_n [rad/s]", "zeta", "kind"]
    if fmt == "markdown":
        def table(head, rows):
            return ["| " + " | ".join(head) + " |", "|" + "---|" * len(head), *("| " + " | ".join(r) + " |" for r in rows)]

        if not wide:
            mode_head[2:2 + len(coords)] = [f"${c}$" for c in coords]
        return "\n".join([f"**Undamped modes of {name}** ($K v = \\omega^2 M v$; shapes with the largest component +1)",
                          "", *table(mode_head, mode_rows), "", "**Poles** (eigenvalues of $A$)", "",
                          *table(pole_head, pole_rows)])

    def tabular(head, rows, paragraphs):
        # The last columns (a shape list, a note) are paragraphs, so long ones wrap inside the page.
        spec = "l" * (len(head) - len(paragraphs)) + "".join(rf"p{{{w}\linewidth}}" for w in paragraphs)
        return [r"\begin{tabular}{" + spec + "}", " & ".join(head) + r" \\ \hline",
                *(" & ".join(_tex_note(c, escape_tex) for c in r) + r" \\" for r in rows), r"\end{tabular}"]

    mode_head = [r"$\omega_n$ [rad/s]", r"$f_n$ [Hz]", *(["shape"] if wide else (f"${c}$" for c in coords)), "note"]
    pole_head = ["pole", r"$\omega_n$ [rad/s]", r"$\zeta$", "kind"]
    return "\n".join([f"% undamped modes and poles of {name}",
                      r"Undamped modes ($K v = \omega^2 M v$; shapes with the largest component $+1$):", "",
                      *tabular(mode_head, mode_rows, (0.43, 0.15) if wide else (0.25,)), "",
                      r"Poles (eigenvalues of $A$):", "", *tabular(pole_head, pole_rows, (0.3,))])


def _tex_note(note: str, escape) -> str:
    """A note with inline math (``$e^{...}$``) kept as math, the rest escaped."""
    parts = note.split("$")
    return "".join(f"${part}$" if k % 2 else escape(part) for k, part in enumerate(parts))


def cmd_modes(args) -> int:
    """Undamped natural frequencies and mode shapes, damped poles (kept by content)."""
    from symveh.loader import find_root, model_path

    path = model_path(args.model, find_root(args.root), fallback=args.root is None)
    options = ("json" if args.json else args.format, f"unchecked={args.unchecked_forms}", *args.set)
    return derivation_cache.cached_run("modes", path, options, lambda: _modes(args),
                                       libraries=("sympy", "numpy", "scipy"))


def _modes(args) -> int:
    from symveh import numeric

    model = load_model_arg(args)
    result = numeric.modes(model, numeric.parse_settings(model, args.set))
    if args.json or args.format == "text":
        emit(result.to_json(), args.json, modes_text(model.name, result))
    else:
        emit(None, False, modes_typeset(model.name, result, args.format))
    return 0


def register(sub, parents: Parents) -> None:
    """Add ``modes`` to the command line."""
    p = sub.add_parser("modes", parents=[parents.common, parents.numeric, parents.settable, parents.as_json],
                       help="natural frequencies, mode shapes, poles", epilog=derivation_cache.HELP)
    p.add_argument("model")
    p.add_argument("--format", choices=["text", "latex", "markdown"], default="text",
                   help="plain text for a terminal (default), LaTeX or Markdown")
    p.set_defaults(func=cmd_modes)
