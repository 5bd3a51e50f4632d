"""``symveh compare``: ride metrics of named designs of one model side by side on one ISO road."""

from __future__ import annotations

from symveh.cli.support import emit, load_model_arg
from symveh.errors import SymvehError


def register(sub, parents) -> None:
    """Add ``compare`` to the command line."""
    p = sub.add_parser("compare", parents=[parents.common, parents.numeric, parents.settable, parents.as_json],
                       help="ride metrics of named designs side by side (independent vs interconnected)")
    p.add_argument("model")
    p.add_argument("--design", action="append", required=True, metavar="NAME:P=V[,P=V...]",
                   help="a named design: parameter values on top of --set (NAME: alone is the base design)")
    p.add_argument("--metric", action="append", default=[], metavar="KIND:OUTPUT",
                   help="rms, wk, wd or tyre_load of an output (default: the model's standard ride metrics)")
    p.add_argument("--road", default="iso:C,speed=20,seed=1", help="an ISO 8608 road (default iso:C,speed=20,seed=1)")
    p.set_defaults(func=cmd_compare)


def parse_design(text: str) -> tuple[str, list[str]]:
    """``NAME:P=V,P=V`` -> (NAME, ["P=V", ...])."""
    name, sep, rest = text.partition(":")
    if not sep or not name.strip():
        raise SymvehError(f"--design {text!r} is not NAME:P=V[,P=V...]; write e.g. independent:k_ic_sum=0,k_f=30000.")
    return name.strip(), [item.strip() for item in rest.split(",") if item.strip()]


def cmd_compare(args) -> int:
    """Evaluate the metrics of each design; print a table, or the JSON contract."""
    from symveh import numeric
    from symveh.analysis import roads
    from symveh.analysis.interconnection_design import ride_comparison

    model = load_model_arg(args)
    designs: dict[str, dict[str, float]] = {}
    overrides: dict[str, dict[str, float]] = {}
    for text in args.design:
        name, items = parse_design(text)
        if name in designs:
            raise SymvehError(f"design {name!r} is given twice; give each --design a name of its own.")
        designs[name] = numeric.parse_settings(model, [*args.set, *items])
        mine = numeric.parse_settings(model, items)
        overrides[name] = {k: mine[k] for k in (item.partition("=")[0].strip() for item in items)}
    road = roads.parse_road(args.road)
    table = ride_comparison(model, designs, road, args.metric or None)
    data = {"model": model.name, "road": table.road, "metrics": table.metrics,
            "units": dict(zip(table.metrics, table.units)),
            "designs": {n: {"parameters": overrides[n], "metrics": table.values[n]} for n in designs}}
    emit(data, args.json, table.describe())
    return 0
