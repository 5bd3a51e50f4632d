"""``symveh suspension-types VEHICLE``: passive, semi-active and active variants of one vehicle on the same road."""

from __future__ import annotations

import argparse

from symveh.cli.support import LazyHelp, Parents, emit
from symveh.errors import SymvehError

#: The vehicles with a built-in set of variants.
VEHICLES = ("quarter_car", "quarter_bus", "full_car")

#: The full car's controlled dampers: skyhook rate, least and greatest rate [N s/m] at each corner,
#: in parallel with the passive damper c_s.
FULL_CAR_DAMPER = {"c_sky": 4000.0, "c_min": 300.0, "c_max": 3000.0}


def register(sub, parents: Parents) -> None:
    """Add ``compare`` to the command line."""
    ROAD_SYNTAX = LazyHelp("symveh.analysis.roads", "ROAD_SYNTAX")  # imported only when the help is shown

    p = sub.add_parser("suspension-types", parents=[parents.common, parents.numeric, parents.as_json],
                       help="passive vs semi-active vs active suspension on the same road",
                       description="Simulate the passive, semi-active and active variants of a vehicle on one road "
                                   "and tabulate body acceleration (RMS, ISO 2631 Wk), travel, dynamic tyre load "
                                   "and actuator force and power.")
    p.add_argument("vehicle", choices=VEHICLES)
    p.add_argument("--road", default="bump:height=5cm,length=0.5,speed=10", metavar="KIND:...", help=ROAD_SYNTAX)
    p.add_argument("--t-end", help="simulated time (default 1 s for quarter_car, 5 s for quarter_bus, 2 s for full_car)")
    p.add_argument("--dt", default="1ms", help="sample step (default 1ms)")
    p.add_argument("--csv", metavar="FILE", help="write the table as CSV")
    p.add_argument("--plot", metavar="FILE", help="write the comparison figure (.png, .pdf, .svg, ...)")
    p.set_defaults(func=cmd_compare)


def variants(vehicle: str, root) -> dict:
    """The variants of a built-in vehicle: name -> :class:`symveh.control.compare.Variant`."""
    from symveh.control import SemiActiveSkyhook, Skyhook, close_loop, close_loops, lqr
    from symveh.control.compare import Variant
    from symveh.loader import load_model

    if vehicle == "quarter_car":
        qa = load_model("quarter_car_active", root)
        active = close_loop(qa, lqr(qa, "U", outputs={"body_acceleration": 1.0, "travel": 1e4, "tyre_deflection": 1e5},
                                    r=1e-8), "U")
        return {"passive": Variant(load_model("quarter_car", root), "passive"),
                "MR damper, on/off skyhook": Variant(load_model("quarter_car_semiactive", root), "semi-active",
                                                     "damper_force", True),
                "LQR": Variant(active.model, "active", "U")}
    if vehicle == "quarter_bus":
        bus = load_model("quarter_bus", root)
        semi = close_loop(bus, SemiActiveSkyhook("X1", 4e4, 1e3, 6e4), "U")
        active = close_loop(bus, lqr(bus, "U", outputs={"body_acceleration": 1.0, "Y1": 1e2, "tyre_deflection": 1e2},
                                     r=1e-8), "U")
        return {"passive (U = 0)": Variant(bus, "passive"),
                "clipped skyhook damper": Variant(semi.model, "semi-active", "U"),
                "LQR": Variant(active.model, "active", "U")}
    if vehicle == "full_car":
        car = load_model("full_car", root)
        corners = ("fl", "fr", "rl", "rr")
        forces, travels = tuple(f"u_{c}" for c in corners), tuple(f"travel_{c}" for c in corners)
        d = FULL_CAR_DAMPER
        semi = close_loops(car, {f"u_{c}": SemiActiveSkyhook(f"body_{c}", d["c_sky"], d["c_min"], d["c_max"])
                                 for c in corners})
        active = close_loops(car, {f"u_{c}": Skyhook(f"body_{c}", d["c_sky"]) for c in corners})
        weights = {"body_acceleration": 1.0, **{t: 1e2 for t in travels},
                   **{f"tyre_{c}": 1e3 for c in corners}}
        optimal = close_loops(car, lqr(car, forces, outputs=weights, r=1e-7))
        return {"passive (u = 0)": Variant(car, "passive"),
                "clipped skyhook dampers": Variant(semi.model, "semi-active", forces, strokes=travels, loop=semi),
                "ideal skyhook actuators": Variant(active.model, "active", forces, strokes=travels, loop=active),
                "LQR actuators": Variant(optimal.model, "active", forces, strokes=travels, loop=optimal)}
    raise SymvehError(f"no built-in variants for {vehicle!r}; choose one of {', '.join(VEHICLES)}.")


def cmd_compare(args: argparse.Namespace) -> int:
    """Print the comparison table and write the CSV and figure asked for."""
    from symveh.analysis.roads import parse_road
    from symveh.analysis.simulate import parse_time
    from symveh.cli.outputs import Outputs
    from symveh.control.compare import COLUMNS, compare, figure, table_csv
    from symveh.loader import find_root

    outs = Outputs()
    csv, plot = outs.file("--csv", args.csv), outs.file("--plot", args.plot, "plot")
    road = parse_road(args.road, "m")
    t_end = parse_time(args.t_end, "--t-end") if args.t_end else {"quarter_car": 1.0, "quarter_bus": 5.0, "full_car": 2.0}[args.vehicle]
    dt = parse_time(args.dt, "--dt")
    rows = compare(variants(args.vehicle, find_root(args.root)), road, t_end, dt)
    data = {"vehicle": args.vehicle, "road": road.describe(), "t_end": t_end, "dt": dt, "columns": list(COLUMNS),
            "rows": rows}
    if csv:
        outs.put(csv, table_csv(rows))
        data["csv"] = str(csv)
    if plot:
        outs.put_figure(plot, figure(rows), dpi=120)
        data["plot"] = str(plot)
    outs.commit()
    lines = [f"{args.vehicle}: {data['road']}, {t_end:g} s",
             f"{'variant':<28} {'kind':<12} {'acc rms':>8} {'acc Wk':>8} {'travel':>8} {'tyre load':>10} "
             f"{'F rms':>8} {'power W':>9}"]
    for r in rows:
        force = "-" if r["actuator_force_rms_N"] is None else f"{r['actuator_force_rms_N']:.4g}"
        power = "-" if r["actuator_mean_power_W"] is None else f"{r['actuator_mean_power_W']:.4g}"
        lines.append(f"{r['variant']:<28} {r['kind']:<12} {r['body_acc_rms_m_s2']:>8.4g} {r['body_acc_wk_rms_m_s2']:>8.4g} "
                     f"{r['travel_rms_m']:>8.3g} {r['tyre_load_rms_N']:>10.4g} {force:>8} {power:>9}")
    lines.append("(RMS values, SI: m/s^2, m, N, W; power > 0 is dissipated by the device, < 0 supplied to it)")
    for key in ("csv", "plot"):
        if key in data:
            lines.append(f"wrote {data[key]}")
    emit(data, args.json, "\n".join(lines))
    return 0
