"""``symveh steady``: steady-state handling of a handling model (bicycle): curvature, stability factor, speeds."""

from __future__ import annotations

import argparse
import re

import numpy as np

from symveh.analysis.budget import range_count
from symveh.cli.support import Parents, emit, load_model_arg
from symveh.errors import SymvehError
from symveh.units import split_assignment, to_si

_SWEEP = re.compile(r"^\s*([-+.\deE]+)\s*:\s*([-+.\deE]+)\s*:\s*([-+.\deE]+)\s*(.*)$")


def parse_speeds(text: str) -> list[float]:
    """``"88 ft/s"`` -> [26.82]; ``"0:80:5km/h"`` -> 0, 5, ..., 80 km/h in m/s (stop included)."""
    match = _SWEEP.match(text)
    if not match or ":" in match.group(4):
        if ":" in text:
            raise SymvehError(f"--speed {text!r} is neither one speed (88ft/s) nor a sweep START:STOP:STEP[UNIT] "
                              "(0:80:5km/h); give one of those.")
        return [to_si(text, "m/s", "--speed")]
    unit = match.group(4).strip()
    start, stop, step = (to_si(f"{v} {unit}".strip(), "m/s", "--speed") for v in match.group(1, 2, 3))
    if step <= 0 or stop < start:
        raise SymvehError(f"speed sweep {text!r} needs start <= stop and a positive step, e.g. 0:80:5km/h.")
    range_count(start, stop, step, "the speed sweep")  # before np.arange allocates it
    return [float(v) for v in np.arange(start, stop + step / 2, step)]


def _parse_vary(text: str) -> tuple[str, list[float]]:
    name, values = split_assignment(text)
    try:
        factors = [float(v) for v in values.split(",") if v.strip()]
    except ValueError:
        raise SymvehError(f"--vary {text!r} needs NAME=factor,factor,..., e.g. C_F=0.7,1,1.3.") from None
    if not factors:
        raise SymvehError(f"--vary {text!r} lists no factors; write e.g. C_F=0.7,1,1.3.")
    return name, factors


def _fmt(value) -> str:
    return "   unbounded" if value is None else f"{value:12.5g}"


def _text(sweep) -> str:
    lines = [f"{sweep.model}: steady-state handling ({sweep.convention} convention: {sweep.convention_meaning})",
             f"  stability factor K = {sweep.K:.6g} s^2/m^2 (weights form {sweep.K_weights:.6g}, "
             f"derivatives form {sweep.K_derivatives:.6g})",
             f"  understeer gradient {sweep.understeer_gradient_rad_per_g:.5g} rad/g = "
             f"{sweep.understeer_gradient_deg_per_g:.5g} deg/g",
             f"  neutral steer point {sweep.neutral_steer_point_m:+.4g} m ahead of the CG, static margin "
             f"{sweep.static_margin:+.4g}"]
    if sweep.characteristic_speed is not None:
        lines.append(f"  understeer: characteristic speed {sweep.characteristic_speed:.4g} m/s "
                     f"({sweep.characteristic_speed * 3.6:.4g} km/h)")
    elif sweep.critical_speed is not None:
        lines.append(f"  OVERSTEER: critical speed {sweep.critical_speed:.4g} m/s ({sweep.critical_speed * 3.6:.4g} km/h); "
                     "unstable at and above it")
    else:
        lines.append("  neutral steer (K = 0)")
    lines.append(f"  {'V m/s':>8} {'km/h':>7} {'r/delta':>12} {'beta/delta':>12} {'curv/delta':>12} {'ay/delta':>12}  stable")
    for r in sweep.results:
        lines.append(f"  {r.V:8.3f} {r.V * 3.6:7.2f} {_fmt(r.r_per_delta)} {_fmt(r.beta_per_delta)} "
                     f"{_fmt(r.curvature_per_delta)} {_fmt(r.ay_per_delta)}  {'yes' if r.stable else 'NO'} {r.note}")
    return "\n".join(lines)


def cmd_steady(args: argparse.Namespace) -> int:
    """Steady-state responses, K, understeer gradient and characteristic/critical speed over speeds."""
    from symveh.cli.outputs import Outputs
    from symveh.handling.steady import steady_state

    outs = Outputs()
    plot, step_plot = outs.file("--plot", args.plot, "plot"), outs.file("--step-steer", args.step_steer, "plot")
    model = load_model_arg(args)
    speeds = parse_speeds(args.speed)
    overrides = dict(split_assignment(s) for s in args.set)
    if args.vary:
        name, factors = _parse_vary(args.vary)
        from symveh.handling.conventions import handling_parameters, stiffness_names

        base = handling_parameters(model, overrides, args.convention)[model.param(name).name]
        value = abs(base) if args.convention == "positive" and name in stiffness_names(model) else base
        sweeps = [steady_state(model, speeds, {**overrides, name: value * f}, args.convention) for f in factors]
        labels = [f"{name} x {f:g}" for f in factors]
        data = {"model": model.name, "convention": args.convention, "vary": name,
                "variants": [{"factor": f, **s.to_json()} for f, s in zip(factors, sweeps)]}
        text = "\n\n".join(f"[{label}]\n{_text(s)}" for label, s in zip(labels, sweeps))
    else:
        sweeps = [steady_state(model, speeds, overrides, args.convention)]
        labels = None
        data, text = sweeps[0].to_json(), _text(sweeps[0])
    if plot or step_plot:
        import matplotlib

        matplotlib.use("Agg", force=False)  # figures are rendered to files only
    if plot:
        from symveh.handling.plots import plot_curvature_response

        outs.put_figure(plot, plot_curvature_response(sweeps, labels), dpi=120, bbox_inches="tight")
        text += f"\nwrote {plot}"
    if step_plot:
        from symveh.handling.plots import plot_step_steer
        from symveh.handling.transient import step_steer

        moving = [v for v in speeds if v > 0]
        if not moving:
            raise SymvehError("--step-steer needs a speed above 0; give --speed 10 or a sweep.")
        runs = step_steer(model, moving, delta=to_si(args.delta, "rad", "--delta"), t_end=args.t_end,
                          overrides=overrides, convention=args.convention)
        outs.put_figure(step_plot, plot_step_steer(runs), dpi=110, bbox_inches="tight")
        text += f"\nwrote {step_plot}"
        data = {**data, "step_steer": [{"V": r.V, "final": {k: float(v[-1]) for k, v in r.outputs.items()}}
                                       for r in runs]}
    outs.commit()
    emit(data, args.json, text)
    return 0


def register(sub, parents: Parents) -> None:
    """Add ``steady`` to the command line."""
    p = sub.add_parser("steady", parents=[parents.common, parents.numeric, parents.settable, parents.as_json],
                       help="steady-state handling, stability factor, characteristic/critical speed")
    p.add_argument("model", help="a handling model, e.g. bicycle")
    p.add_argument("--speed", required=True, help="a speed with unit (88ft/s) or a sweep start:stop:step[unit] (0:80:5km/h)")
    p.add_argument("--convention", choices=["derivative", "positive"], default="derivative",
                   help="sign of the cornering stiffnesses given with --set (default: derivative, negative)")
    p.add_argument("--vary", metavar="NAME=F1,F2,...", help="repeat for the parameter scaled by each factor")
    p.add_argument("--plot", metavar="PNG", help="write the curvature response against speed")
    p.add_argument("--step-steer", metavar="PNG", help="write the step-steer (corner entry) response at each speed")
    p.add_argument("--delta", default="1 deg", help="steer step for --step-steer (default 1 deg)")
    p.add_argument("--t-end", type=float, default=3.0, help="duration of the step-steer run [s] (default 3)")
    p.set_defaults(func=cmd_steady)
