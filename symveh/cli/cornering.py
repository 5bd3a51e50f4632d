"""``symveh cornering``: the constant-radius cornering test of the four-wheel model, with Fiala tyres from .tir files."""

from __future__ import annotations

import argparse
import re

import numpy as np

from symveh.cli.support import Parents, emit, load_model_arg
from symveh.errors import SymvehError
from symveh.units import split_assignment, to_si

_IN_G = re.compile(r"^\s*([-+.\deE]+)\s*g\s*$")


def parse_acceleration(text: str, option: str) -> float:
    """``"0.9g"`` -> 8.826 m/s^2 (standard gravity); otherwise a number with a unit, SI by default."""
    from symveh.handling.cornering import G

    match = _IN_G.match(text)
    if match:
        try:
            return float(match.group(1)) * G
        except ValueError:
            raise SymvehError(f"{option} {text!r} is not a number of g; write e.g. 0.9g.") from None
    return to_si(text, "m/s**2", option)


def _gravity() -> float:
    """Standard gravity (imported with the solver, not when the command line starts)."""
    from symveh.handling.cornering import G

    return G


def _fit_range(text: str) -> tuple[float, float]:
    try:
        low, high = (float(v) for v in text.split(","))
    except ValueError:
        raise SymvehError(f"--fit-range {text!r} needs LOW,HIGH in g, e.g. 0,0.3.") from None
    if not (0 <= low < high):
        raise SymvehError(f"--fit-range {text!r} needs 0 <= LOW < HIGH, e.g. 0,0.3.")
    return low, high


def _tyres(model, values: dict, args: argparse.Namespace):
    """Front and rear tyres: the .tir files given, else the model's own Fiala parameters."""
    from symveh.elements.tyres import FialaTyre, LinearTyre
    from symveh.tir import read_tir

    unknown = {}
    if args.tir:
        front_tir = read_tir(args.tir)
        rear_tir = read_tir(args.tir_rear) if args.tir_rear else front_tir
        unknown = {"front": front_tir.unknown, "rear": rear_tir.unknown}
        front, rear = FialaTyre.from_tir(front_tir), FialaTyre.from_tir(rear_tir)
    elif args.tir_rear:
        raise SymvehError("--tir-rear needs --tir for the front tyres; give both.")
    else:
        missing = [n for n in ("CALPHA_f", "UMAX_f", "UMIN_f", "CALPHA_r", "UMAX_r", "UMIN_r") if n not in values]
        if missing:
            raise SymvehError(f"model {model.name!r} has no {missing[0]}; give the tyres with --tir FILE.")
        front = FialaTyre(values["CALPHA_f"], values["UMAX_f"], values["UMIN_f"])
        rear = FialaTyre(values["CALPHA_r"], values["UMAX_r"], values["UMIN_r"])
    if args.tyre == "linear":
        front, rear = LinearTyre(front.calpha), LinearTyre(rear.calpha)
    return front, rear, unknown


def _vary(text: str, values: dict, front, rear):
    """``CALPHA_front=0.7,1,1.3`` (a tyre parameter of one axle) or ``NAME=...`` (a vehicle parameter)."""
    from dataclasses import fields

    from symveh.handling.cornering import scaled

    name, raw = split_assignment(text)
    try:
        factors = np.array([float(v) for v in raw.split(",") if v.strip()])
    except ValueError:
        raise SymvehError(f"--vary {text!r} needs NAME=factor,factor,..., e.g. CALPHA_front=0.7,1,1.3.") from None
    if factors.size == 0 or np.any(~np.isfinite(factors)) or np.any(factors <= 0):
        raise SymvehError(f"--vary {text!r} needs positive factors, e.g. CALPHA_front=0.7,1,1.3.")
    match = re.fullmatch(r"([A-Za-z]+)_(front|rear)", name)
    if match:
        field, axle = match.group(1).lower(), match.group(2)
        tyre = front if axle == "front" else rear
        if field not in {f.name for f in fields(type(tyre))}:
            raise SymvehError(f"--vary {name}: the {tyre.kind} tyre has no {match.group(1)}; vary one of "
                              f"{', '.join(f.name.upper() + '_' + axle for f in fields(type(tyre)))}.")
        new = scaled(tyre, {field: factors})
        return name, factors, values, (new, rear) if axle == "front" else (front, new)
    if name not in values:
        raise SymvehError(f"--vary {name}: no such parameter; vary a tyre's (CALPHA_front, UMAX_rear, ...) or a "
                          "vehicle parameter of the model.")
    return name, factors, {**values, name: values[name] * factors}, (front, rear)


def _text(test, label: str | None) -> str:
    head = f"[{label}] " if label else ""
    fit = test.fit
    lines = [f"{head}constant radius {test.radius:g} m, {test.result.V.shape[-1]} operating points"]
    if fit.K is None:
        lines.append(f"  K: too few solved points in {fit.fit_range_g[0]:g}..{fit.fit_range_g[1]:g} g to fit")
    else:
        lines.append(f"  K = {fit.K:.6g} s^2/m^2 fitted over {fit.fit_range_g[0]:g}..{fit.fit_range_g[1]:g} g "
                     f"({fit.points} points); understeer gradient {fit.understeer_gradient_rad_per_g:.5g} rad/g "
                     f"= {np.degrees(fit.understeer_gradient_rad_per_g):.4g} deg/g")
    lines.append(f"  2-DOF model from the same tyres: K = {test.K_bicycle:.6g} s^2/m^2")
    if np.isfinite(test.ay_limit):
        lines.append(f"  friction limit at {test.ay_limit / _gravity():.4g} g: the {test.limit_axle} axle saturates first")
    else:
        lines.append("  no friction limit below 3 g")
    lines.append(f"  {'V m/s':>7} {'ay g':>6} {'steer deg':>10} {'beta deg':>9} {'roll deg':>9}  "
                 f"{'fl N':>7} {'fr N':>7} {'rl N':>7} {'rr N':>7}  status")
    res = test.result
    for i in range(res.V.shape[-1]):
        pt = res.point(i)
        if pt["status"] == "ok":
            cols = f"{pt['steer_deg']:10.4f} {pt['beta_deg']:9.4f} {pt['roll_deg']:9.4f}"
            status = "ok" if pt["stable"] else "ok, UNSTABLE (its linearization with the tangent stiffnesses diverges)"
        else:
            cols = f"{'-':>10} {'-':>9} {'-':>9}"
            status = pt["status"].replace("_", " ") + (f" ({pt['limit_axle']} axle)" if pt["limit_axle"] else "")
        loads = " ".join(f"{pt['loads_N'][w]:7.0f}" for w in ("fl", "fr", "rl", "rr"))
        lines.append(f"  {pt['V']:7.3f} {pt['ay_g']:6.3f} {cols}  {loads}  {status}")
    return "\n".join(lines)


def _compliance(text: str | None) -> dict[str, float]:
    """``--compliance-steer FRONT,REAR`` (each with a unit, e.g. 0.001deg/N) as the solver's vehicle keys."""
    from symveh.handling.cornering import COMPLIANCE

    if text is None:
        return {}
    parts = [t.strip() for t in text.split(",")]
    if len(parts) != 2:
        raise SymvehError(f"--compliance-steer {text!r} needs two values, front and rear, e.g. 0.001deg/N,0deg/N.")
    values = [to_si(t, "rad/N", "--compliance-steer") for t in parts]
    if any(not np.isfinite(v) or v < 0 or v > 1e-3 for v in values):
        raise SymvehError(f"--compliance-steer {text!r} is outside 0 to 0.057 deg/N; give a small nonnegative "
                          "steer per newton of axle force.")
    return dict(zip(COMPLIANCE, values))


def cmd_cornering(args: argparse.Namespace) -> int:
    """The constant-radius test: steer against lateral acceleration, K from the data, limit, wheel loads."""
    from symveh.cli.outputs import Outputs
    from symveh.handling.cornering import cornering_tests
    from symveh.numeric import parameter_values

    outs = Outputs()
    plots = {k: outs.file(f"--{k.replace('_', '-')}", getattr(args, k), "plot")
             for k in ("plot", "curvature_plot", "loads_plot", "steer_ramp", "step_steer")}
    model = load_model_arg(args)
    radius = to_si(args.radius, "m", "--radius")
    ay_max = parse_acceleration(args.ay_max, "--ay-max")
    if args.points < 2 or args.points > 100_000:
        raise SymvehError(f"--points {args.points} is out of range; give 2 to 100000 operating points.")
    fit_range = _fit_range(args.fit_range)
    values = parameter_values(model, dict(split_assignment(s) for s in args.set))
    values.update(_compliance(args.compliance_steer))
    front, rear, unknown = _tyres(model, values, args)
    if args.vary:
        name, factors, vehicle, (front, rear) = _vary(args.vary, values, front, rear)
        tests = cornering_tests(vehicle, front, rear, radius, ay_max, args.points, fit_range, variants=factors.size)
        labels = [f"{name} x {f:g}" for f in factors]
        data = {"model": model.name, "vary": name,
                "variants": [{"factor": float(f), **t.to_json()} for f, t in zip(factors, tests)]}
        text = "\n\n".join(_text(t, label) for t, label in zip(tests, labels))
    else:
        tests = cornering_tests(values, front, rear, radius, ay_max, args.points, fit_range)
        labels = None
        data = {"model": model.name, **tests[0].to_json()}
        text = _text(tests[0], None)
    data["tyres"] = {"front": front.kind, "rear": rear.kind, "tir": args.tir, "tir_rear": args.tir_rear or args.tir}
    if unknown and any(unknown.values()):
        data["tir_unknown_keys"] = unknown
        text += "\n  keys of the .tir file(s) not used: " + ", ".join(sorted(set(sum(unknown.values(), []))))
    if any(plots.values()):
        import matplotlib

        matplotlib.use("Agg", force=False)  # figures are rendered to files only
        from symveh.handling import cornering_plots as cp

        figures = {"plot": lambda: cp.plot_steer(tests, labels),
                   "curvature_plot": lambda: cp.plot_curvature(tests, labels),
                   "loads_plot": lambda: cp.plot_loads(tests[0]),
                   "steer_ramp": lambda: _manoeuvre(model, args, "ramp"),
                   "step_steer": lambda: _manoeuvre(model, args, "step")}
        for key, path in plots.items():
            if path:
                outs.put_figure(path, figures[key](), dpi=120, bbox_inches="tight")
                text += f"\nwrote {path}"
    outs.commit()
    emit(data, args.json, text)
    return 0


def _manoeuvre(model, args: argparse.Namespace, kind: str):
    """The steer ramp or step steer on the nonlinear model at ``--speed``, as a figure."""
    from symveh.handling import manoeuvres
    from symveh.handling.cornering_plots import plot_manoeuvre

    speed = to_si(args.speed, "m/s", "--speed")
    overrides = dict(split_assignment(s) for s in args.set)
    keep = [name for name in ("a_y", "r", "beta", "phi_out") if name in [o.name for o in model.outputs]]
    if kind == "ramp":
        rate = to_si(args.steer_rate, "rad/s", "--steer-rate")
        run = manoeuvres.steer_ramp(model, speed, rate, args.t_end, overrides=overrides, outputs=keep)
        return plot_manoeuvre(run, f"steer ramp at {speed:g} m/s, {np.degrees(rate):g} deg/s")
    delta = to_si(args.delta, "rad", "--delta")
    run = manoeuvres.step_steer_nonlinear(model, speed, delta, min(args.t_end, 5.0), overrides=overrides,
                                          outputs=keep)
    return plot_manoeuvre(run, f"step steer of {np.degrees(delta):g} deg at {speed:g} m/s")


def register(sub, parents: Parents) -> None:
    """Add ``cornering`` to the command line."""
    p = sub.add_parser("cornering", parents=[parents.common, parents.numeric, parents.settable, parents.as_json],
                       help="constant-radius cornering test of the four-wheel model (Fiala tyres, load transfer)")
    p.add_argument("model", help="the four-wheel model, four_wheel")
    p.add_argument("--radius", required=True, help="turn radius with a unit, e.g. 50m")
    p.add_argument("--ay-max", required=True, help="highest lateral acceleration, e.g. 0.9g or 8 m/s**2")
    p.add_argument("--points", type=int, default=100, help="operating points, evenly spaced in a_y (default 100)")
    p.add_argument("--tir", metavar="FILE", help="Fiala tyre property file for the front (and rear) tyres")
    p.add_argument("--tir-rear", metavar="FILE", help="Fiala tyre property file for the rear tyres")
    p.add_argument("--tyre", choices=["fiala", "linear"], default="fiala",
                   help="tyre model (linear: CALPHA as a load-independent cornering stiffness)")
    p.add_argument("--vary", metavar="NAME=F1,F2,...",
                   help="repeat with a parameter scaled: CALPHA_front=0.7,1,1.3, UMAX_rear=..., or a model parameter")
    p.add_argument("--fit-range", default="0,0.3", metavar="LOW,HIGH",
                   help="lateral accelerations [g] the stability factor is fitted over (default 0,0.3)")
    p.add_argument("--compliance-steer", metavar="FRONT,REAR",
                   help="lateral-force compliance steer of each axle, steering toward the outside of the turn "
                        "per newton of axle force (steady state), e.g. 0.001deg/N,0deg/N")
    p.add_argument("--plot", metavar="PNG", help="write steer angle against lateral acceleration")
    p.add_argument("--curvature-plot", metavar="PNG",
                   help="write the curvature response against speed, data and 2-DOF model")
    p.add_argument("--loads-plot", metavar="PNG", help="write each wheel's load against lateral acceleration")
    p.add_argument("--steer-ramp", metavar="PNG", help="write a constant-speed steer ramp on the nonlinear model")
    p.add_argument("--step-steer", metavar="PNG", help="write a step steer on the nonlinear model")
    p.add_argument("--speed", default="15 m/s", help="speed of --steer-ramp and --step-steer (default 15 m/s)")
    p.add_argument("--steer-rate", default="0.5 deg/s", help="steer rate of --steer-ramp (default 0.5 deg/s)")
    p.add_argument("--delta", default="1 deg", help="steer step of --step-steer (default 1 deg)")
    p.add_argument("--t-end", type=float, default=10.0,
                   help="duration of --steer-ramp [s] (default 10; --step-steer runs at most 5)")
    p.set_defaults(func=cmd_cornering)
