"""``symveh sweep``: ride metrics over a grid of parameter values."""

from __future__ import annotations

import itertools
import sys

import numpy as np

from symveh.cli.support import emit, load_model_arg
from symveh.errors import SymvehError


def register(sub, parents) -> None:
    """Add ``sweep`` to the command line."""
    p = sub.add_parser("sweep", parents=[parents.common, parents.numeric, parents.settable, parents.as_json],
                       help="ride metrics over a grid of parameter values (batched)")
    p.add_argument("model")
    p.add_argument("--param", action="append", required=True, metavar="NAME=START:STOP:NUM",
                   help="swept parameter (repeatable: the grid is every combination); values may carry units")
    p.add_argument("--metric", action="append", default=[], metavar="KIND:OUTPUT",
                   help="rms, wk, wd or tyre_load of an output (default: the model's standard ride metrics)")
    p.add_argument("--road", default="iso:C,speed=20,seed=1", help="an ISO 8608 road (default iso:C,speed=20,seed=1)")
    p.add_argument("--input", help="drive this one road input instead of all")
    p.add_argument("--time", action="store_true", help="simulate (first-order hold) instead of integrating the road PSD")
    p.add_argument("--t-end", default="30", help="simulated time with --time (default 30 s)")
    p.add_argument("--csv", metavar="FILE", help="write the grid and the metrics as CSV")
    p.add_argument("--plot", metavar="FILE", help="write metrics against the swept parameter, or as colour maps over two (.png, .pdf, .svg, ...)")
    p.set_defaults(func=cmd_sweep)


def parse_range(model, text: str) -> tuple[str, np.ndarray]:
    """``NAME=START:STOP:NUM`` -> (name, linearly spaced SI values)."""
    from symveh.units import split_assignment, to_si

    name, value = split_assignment(text)
    param = model.param(name)
    parts = value.split(":")
    if len(parts) != 3 or not parts[2].strip().isdigit() or int(parts[2]) < 1:
        raise SymvehError(f"--param {text!r} is not NAME=START:STOP:NUM; write e.g. {name}=1000:3000:11.")
    return name, np.linspace(to_si(parts[0], param.unit, name), to_si(parts[1], param.unit, name), int(parts[2]))


def _progress(done: int, total: int) -> None:
    width = 30
    filled = int(width * done / total)
    sys.stderr.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total} designs")
    if done == total:
        sys.stderr.write("\n")
    sys.stderr.flush()


def cmd_sweep(args) -> int:
    """Evaluate the metrics on the grid; print a table, or the JSON contract."""
    from symveh import numeric
    from symveh.analysis import export, metrics, roads, simulate
    from symveh.cli.outputs import Outputs

    outs = Outputs()
    csv, plot = outs.file("--csv", args.csv), outs.file("--plot", args.plot, "plot")
    model = load_model_arg(args)
    base = numeric.parse_settings(model, args.set)
    metrics.sweep_size(args.param)  # every grid size checked before any is allocated
    grid = [parse_range(model, p) for p in args.param]
    names = [n for n, _ in grid]
    if len(set(names)) != len(names):
        raise SymvehError("a parameter is swept twice; give each --param once.")
    if plot and len(names) > 2:
        raise SymvehError("--plot draws metrics against one swept parameter, or as a map over two; "
                          "sweep one or two --param to plot.")
    combos = np.array(list(itertools.product(*(v for _, v in grid))), dtype=float)
    road = roads.parse_road(args.road)
    if not isinstance(road, roads.RandomRoad):
        raise SymvehError("sweep metrics are RMS values over a random road; give --road iso:CLASS,speed=V.")
    chosen = [metrics.parse_metric(model, m) for m in args.metric] or metrics.standard_metrics(model)
    if not chosen:
        raise SymvehError(f"model {model.name!r} has no standard ride outputs; give --metric KIND:OUTPUT.")
    results = {m.name: np.empty(len(combos)) for m in chosen}
    chunk = 200 if args.time else 10_000
    show = args.time and len(combos) > chunk or len(combos) > 10 * chunk
    t_end = simulate.parse_time(args.t_end, "--t-end")
    for lo in range(0, len(combos), chunk):
        params = dict(base)
        for k, name in enumerate(names):
            params[name] = combos[lo:lo + chunk, k]
        if args.time:
            part = metrics.time_domain(model, road, chosen, t_end, params=params, input=args.input)
        else:
            part = metrics.frequency_domain(model, road, chosen, params=params, input=args.input)
        for key, val in part.items():
            results[key][lo:lo + chunk] = np.broadcast_to(val, combos[lo:lo + chunk, 0].shape)
        if show:
            _progress(min(lo + chunk, len(combos)), len(combos))
    data = {"model": model.name, "road": road.describe(), "domain": "time (foh)" if args.time else "frequency (PSD)",
            "parameters": base, "swept": {n: v.tolist() for n, v in grid},
            "grid": {n: combos[:, k].tolist() for k, n in enumerate(names)},
            "metrics": {k: v.tolist() for k, v in results.items()},
            "units": {m.name: ("N" if m.stiffness else model.outputs[model.output_index(m.output)].unit)
                      for m in chosen}}
    header = "".join(f"{n:>14}" for n in names) + "".join(f"{m.name:>28}" for m in chosen)
    lines = [f"{model.name}: {data['domain']} over {data['road']}", header]
    for i, row in enumerate(combos):
        lines.append("".join(f"{v:>14.6g}" for v in row) + "".join(f"{results[m.name][i]:>28.6g}" for m in chosen))
    units = {n: model.param(n).unit for n in names} | {m.name: metrics.metric_unit(model, m) for m in chosen}
    if csv:
        cols = {n: combos[:, k] for k, n in enumerate(names)} | results
        outs.put(csv, export.render_csv(cols, units))
        data["csv"] = str(csv)
        lines.append(f"wrote {csv}")
    if plot:
        from symveh.analysis import plots

        if len(names) == 2:
            figure = plots.sweep_map(grid[0][1], grid[1][1], results, names, [units[n] for n in names], units)
        else:
            figure = plots.sweep(combos[:, 0], results, names[0], units[names[0]], units)
        outs.put_figure(plot, figure, dpi=120)
        data["plot"] = str(plot)
        lines.append(f"wrote {plot}")
    outs.commit()
    emit(data, args.json, "\n".join(lines))
    return 0
