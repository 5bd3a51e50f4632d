"""``symveh modes MODEL``: undamped natural frequencies and mode shapes, damped poles."""

from __future__ import annotations

from symveh.cli.support import Parents, emit, load_model_arg


def cmd_modes(args) -> int:
    """Undamped natural frequencies and mode shapes, damped poles."""
    from symveh import numeric

    model = load_model_arg(args)
    result = numeric.modes(model, numeric.parse_settings(model, args.set))
    lines = [f"Undamped modes of {model.name} (coordinates {', '.join(result.coordinates)}):"]
    for wn, hz, shape, grow in zip(result.undamped_wn_rad_s, result.undamped_wn_hz, result.mode_shapes,
                                   result.undamped_growth_rate):
        freq = f"{wn:12.6g} rad/s {hz:10.5g} Hz" if grow == 0 else f"imaginary: negative stiffness, undamped it grows as e^({grow:.4g} t)"
        lines.append(f"  {freq}   shape [{', '.join(f'{v:+.5g}' for v in shape)}]")
    lines.append("Poles (damped):")
    for p, wn, z in zip(result.poles, result.wn_rad_s, result.zeta):
        lines.append(f"  {p.real:+12.6g} {p.imag:+12.6g}j   wn {wn:10.6g} rad/s   zeta {z:8.4g}")
    emit(result.to_json(), args.json, "\n".join(lines))
    return 0


def register(sub, parents: Parents) -> None:
    """Add ``modes`` to the command line."""
    p = sub.add_parser("modes", parents=[parents.common, parents.numeric, parents.settable, parents.as_json],
                       help="natural frequencies, mode shapes, poles")
    p.add_argument("model")
    p.set_defaults(func=cmd_modes)
