"""``symveh simulate``: a time response to a road, force or steer input."""

from __future__ import annotations

import argparse

import numpy as np

from symveh.cli.support import LazyHelp, emit, load_model_arg


def register(sub, parents) -> None:
    """Add ``simulate`` to the command line."""
    ROAD_SYNTAX = LazyHelp("symveh.analysis.roads", "ROAD_SYNTAX")  # imported only when the help is shown

    p = sub.add_parser("simulate", parents=[parents.common, parents.numeric, parents.settable, parents.as_json],
                       help="time response to a step, ramp, bump, sine or ISO 8608 road",
                       description="Simulate a model: exact first-order-hold discretization of the linear model, or with "
                                   "--nonlinear the generated right-hand side through scipy's solve_ivp.")
    p.add_argument("model")
    p.add_argument("--road", required=True, metavar="KIND:...", help=ROAD_SYNTAX)
    p.add_argument("--input", help="drive this one input (a force, a steer angle, one road input) instead of "
                                   "the road input(s); amplitudes are then in its unit")
    p.add_argument("--angle", default="0",
                   help="cross the road feature obliquely (full car): angle of its line from the lateral axis "
                        "(10deg, 0.2 rad); the right wheels meet it track*tan(angle)/V after the left")
    p.add_argument("--t-end", required=True, help="end time (10, 10s, 500ms)")
    p.add_argument("--dt", default="1ms", help="sample step (default 1ms)")
    p.add_argument("--output", action="append", default=[], help="output to report (repeatable; default all)")
    p.add_argument("--nonlinear", action="store_true", help="integrate the nonlinear equations with solve_ivp")
    p.add_argument("--method", default="Radau", help="solve_ivp method for --nonlinear (default Radau)")
    p.add_argument("--csv", metavar="FILE", help="write t, the inputs and the outputs as CSV")
    p.add_argument("--plot", metavar="FILE", help="write the time histories (.png, .pdf, .svg, ...: the suffix names the format)")
    p.set_defaults(func=cmd_simulate)


def run(args: argparse.Namespace) -> tuple:
    """The simulation the arguments ask for: ``(model, values, signals, response)``."""
    from symveh import numeric
    from symveh.analysis import roads, simulate
    from symveh.units import to_si

    model = load_model_arg(args)
    values = numeric.parse_settings(model, args.set)
    targets = roads.target_inputs(model, args.input)
    unit = next(u.unit for u in model.inputs if u.name == targets[0])
    excitation = roads.parse_road(args.road, unit)
    angle = to_si(args.angle, "rad", "--angle")
    signals = roads.apply_excitation(model, excitation, values, args.input, angle=angle)
    t_end, dt = simulate.parse_time(args.t_end, "--t-end"), simulate.parse_time(args.dt, "--dt")
    outputs = args.output or None
    if args.nonlinear:
        response = simulate.simulate_nonlinear(model, signals, t_end, dt, values, outputs=outputs, method=args.method,
                                               progress=_progress_line(signals, t_end))
    else:
        response = simulate.simulate_linear(model, signals, t_end, dt, values, outputs=outputs)
    return model, values, signals, response


#: Bounded integration steps from which a nonlinear run draws a progress line on stderr.
PROGRESS_FROM_STEPS = 20_000


def _progress_line(signals, t_end: float):
    """A progress line on stderr for a long nonlinear run (many steps bounded by the input), else None."""
    import sys

    from symveh.analysis.simulate import default_max_step

    if t_end / default_max_step(signals, t_end) < PROGRESS_FROM_STEPS:
        return None
    width = 30

    def show(fraction: float) -> None:
        filled = int(width * fraction)
        sys.stderr.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {100 * fraction:3.0f}% of the nonlinear run")
        if fraction >= 1.0:
            sys.stderr.write("\n")
        sys.stderr.flush()

    return show


def summary(model, values: dict, signals, response) -> dict:
    """The JSON contract of ``symveh simulate``."""
    from symveh.analysis.transient import settled_outputs, transient_measures
    from symveh.numeric import state_space_matrices

    exc = signals.excitation
    t0 = exc.start
    finals = None
    if exc.final_value is not None:
        A, B, C, D = state_space_matrices(model, values)
        idx = [model.output_index(n) for n in response.output_names]
        u_final = np.zeros(B.shape[1])
        for name in signals.delays:  # a road with a profile per input settles at each one's last value
            u_final[model.input_index(name)] = signals.source(name).final_value
        finals = settled_outputs(A, B, C[idx], D[idx], u_final)
    rows = {}
    for k, name in enumerate(response.output_names):
        y = response.outputs[:, k]
        i = int(np.argmax(np.abs(y)))
        row = {"unit": response.output_units[k], "min": float(y.min()), "max": float(y.max()),
               "peak": float(y[i]), "peak_time": float(response.t[i]),
               "rms": float(np.sqrt(np.mean(y**2))), "final": float(y[-1])}
        if finals is not None and exc.final_value != 0 and finals.reasons[k]:
            row["transient"], row["no_final_value"] = None, finals.reasons[k]
        elif finals is not None and exc.final_value != 0:
            row["transient"] = transient_measures(response.t, y, float(finals.values[k]), t0=t0).to_json()
        rows[name] = row
    return {"model": model.name, "road": signals.describe(), "hold": response.hold,
            "inputs": {n: d for n, d in signals.delays.items()}, "t_end": float(response.t[-1]),
            "dt": float(response.t[1] - response.t[0]), "samples": int(response.t.size),
            "parameters": values, "outputs": rows}


def cmd_simulate(args: argparse.Namespace) -> int:
    """Simulate, then print a summary and write the CSV and plot asked for."""
    from symveh.analysis import export
    from symveh.cli.outputs import Outputs

    outs = Outputs()
    csv, plot = outs.file("--csv", args.csv), outs.file("--plot", args.plot, "plot")
    model, values, signals, response = run(args)
    data = summary(model, values, signals, response)
    if csv:
        outs.put(csv, export.time_response_csv(response))
        data["csv"] = str(csv)
    if plot:
        from symveh.analysis import plots

        outs.put_figure(plot, plots.time_history(response, model=model), dpi=120)
        data["plot"] = str(plot)
    outs.commit()
    lines = [f"{model.name}: {data['road']}",
             f"{data['samples']} samples, dt {data['dt']:g} s, {data['hold']}",
             f"{'output':<24} {'unit':<8} {'min':>12} {'max':>12} {'peak at s':>10} {'rms':>12}"]
    for name, row in data["outputs"].items():
        lines.append(f"{name:<24} {row['unit']:<8} {row['min']:>12.5g} {row['max']:>12.5g} "
                     f"{row['peak_time']:>10.4g} {row['rms']:>12.5g}")
    for name, row in data["outputs"].items():
        if row.get("transient"):
            tr = row["transient"]
            text = ", ".join(f"{k} {v:.4g}" for k, v in tr.items() if isinstance(v, float))
            lines.append(f"  {name}: {text}" + (f" ({tr['note']})" if "note" in tr else ""))
        if "no_final_value" in row:
            lines.append(f"  {name}: no final value: {row['no_final_value']}")
    for key in ("csv", "plot"):
        if key in data:
            lines.append(f"wrote {data[key]}")
    emit(data, args.json, "\n".join(lines))
    return 0
