"""``symveh sweep``: ride metrics over a grid of parameter values."""

from __future__ import annotations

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
    p.add_argument("--scheduler", metavar="local|ADDRESS",
                   help="evaluate chunks of designs on dask: 'local' starts a cluster on this machine, ADDRESS "
                        "(tcp://host:8786) uses a running one; default: this process, no dask needed")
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
    from symveh.analysis import export, metrics, roads, simulate, sweep
    from symveh.cli.outputs import Outputs

    outs = Outputs()
    csv, plot = outs.file("--csv", args.csv), outs.file("--plot", args.plot, "plot")
    model = load_model_arg(args)
    base = numeric.parse_settings(model, args.set)
    if args.scheduler is None:
        metrics.sweep_size(args.param)  # every grid size checked before any is allocated
    else:  # the grid is split into chunks on the cluster; each swept range is still allocated here
        for text in args.param:
            metrics.sweep_size([text])
    grid = sweep.grid_from_ranges(*zip(*(parse_range(model, p) for p in args.param)))
    names = list(grid.names)
    if plot and len(names) > 2:
        raise SymvehError("--plot draws metrics against one swept parameter, or as a map over two; "
                          "sweep one or two --param to plot.")
    road = roads.parse_road(args.road)
    if not isinstance(road, roads.RandomRoad):
        raise SymvehError("sweep metrics are RMS values over a random road; give --road iso:CLASS,speed=V.")
    chosen = [metrics.parse_metric(model, m) for m in args.metric] or metrics.standard_metrics(model)
    if not chosen:
        raise SymvehError(f"model {model.name!r} has no standard ride outputs; give --metric KIND:OUTPUT.")
    t_end = simulate.parse_time(args.t_end, "--t-end")
    task = sweep.SweepTask(model, grid, base, road, tuple(chosen), time=args.time, t_end=t_end, input=args.input)
    show = grid.size > (sweep.MAX_TIME_CHUNK_DESIGNS if args.time else 10 * sweep.MAX_CHUNK_DESIGNS)
    results = sweep.run_sweep(task, args.scheduler, _progress if show else None)
    columns = grid.columns()
    combos = np.column_stack([columns[n] for n in names])
    data = {"model": model.name, "road": road.describe(), "domain": "time (foh)" if args.time else "frequency (PSD)",
            "parameters": base, "swept": {n: v.tolist() for n, v in zip(grid.names, grid.values)},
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
            figure = plots.sweep_map(grid.values[0], grid.values[1], results, names, [units[n] for n in names], units)
        else:
            figure = plots.sweep(combos[:, 0], results, names[0], units[names[0]], units)
        outs.put_figure(plot, figure, dpi=120)
        data["plot"] = str(plot)
        lines.append(f"wrote {plot}")
    outs.commit()
    emit(data, args.json, "\n".join(lines))
    return 0
