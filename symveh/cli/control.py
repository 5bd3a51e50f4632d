"""``symveh control MODEL``: close a loop by signal names, check its stability and its requirements, tune it."""

from __future__ import annotations

import argparse

import numpy as np

from symveh.cli.support import LazyHelp, Parents, emit, load_model_arg
from symveh.errors import SymvehError

CONTROLLERS = ("pid", "state_feedback", "lqr", "skyhook", "groundhook", "semi_active")


def register(sub, parents: Parents) -> None:
    """Add ``control`` to the command line."""
    SYNTAX = LazyHelp("symveh.control.requirements", "SYNTAX")  # imported only when the help is shown

    p = sub.add_parser("control", parents=[parents.common, parents.numeric, parents.settable, parents.as_json],
                       help="close a loop (PID, state feedback, LQR, skyhook), check stability and requirements, tune",
                       description="Attach a controller to a model by signal names; report the closed-loop poles, "
                                   "the Routh-Hurwitz verdict and each requirement met or not; --tune searches "
                                   "gains that meet them.")
    p.add_argument("model")
    group = p.add_mutually_exclusive_group(required=True)
    group.add_argument("--pid", metavar="Kp=..,Ki=..,Kd=..[,Tf=..]",
                       help="parallel PID u = -(Kp + Ki/s + Kd s/(Tf s + 1)) y; give only the terms it has")
    group.add_argument("--state-feedback", metavar="STATE=K,...", help="u = -K x on the plant's named states")
    group.add_argument("--lqr", metavar="NAME=WEIGHT,...,r=R",
                       help="LQR: weights on outputs (or states) and r on the input (python-control's lqr)")
    group.add_argument("--skyhook", metavar="COORDINATE=C", help="ideal skyhook: force -C v on that coordinate")
    group.add_argument("--groundhook", metavar="COORDINATE=C", help="ideal groundhook on a wheel coordinate")
    group.add_argument("--semi-active", metavar="COORDINATE=C_SKY,c_min=C,c_max=C",
                       help="skyhook through a semi-active damper of rate c_min..c_max (it only dissipates), run as "
                            "a digital controller sampled every --dt")
    p.add_argument("--actuate", metavar="INPUT", help="the input the controller drives (default: the model's only "
                                                      "input that is not a road contact)")
    p.add_argument("--measure", metavar="OUTPUT", help="the output a PID measures (default: the first suspension's "
                                                       "travel)")
    p.add_argument("--requirement", action="append", default=[], metavar="TEXT", help=SYNTAX)
    p.add_argument("--t-end", help="simulated time (default: twice the latest time a requirement names, >= 10 s)")
    p.add_argument("--dt", default="1ms", help="sample step (default 1ms)")
    p.add_argument("--tune", action="store_true", help="search gains that meet every requirement")
    p.add_argument("--bounds", action="append", default=[], metavar="GAIN=LO:HI",
                   help="search range of one gain for --tune (default 1e-3..1e3 times the given gain)")
    p.add_argument("--candidates", type=int, default=4000, help="gain sets of the tuner's first batch (default 4000)")
    p.add_argument("--generations", type=int, default=30, help="differential-evolution generations (default 30)")
    p.add_argument("--seed", type=int, default=0, help="seed of the tuner's random candidates")
    p.set_defaults(func=cmd_control)


def _pairs(text: str, option: str) -> dict[str, str]:
    out: dict[str, str] = {}
    for item in (i.strip() for i in text.split(",") if i.strip()):
        name, sep, value = item.partition("=")
        if not sep or not name.strip() or not value.strip():
            raise SymvehError(f"{option} item {item!r} is not NAME=VALUE; write e.g. {option} Kp=8e5,Kd=2e5.")
        if name.strip() in out:
            raise SymvehError(f"{option} gives {name.strip()} twice; give each once.")
        out[name.strip()] = value.strip()
    if not out:
        raise SymvehError(f"{option} is empty; give NAME=VALUE pairs.")
    return out


def _number(text: str, name: str, option: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise SymvehError(f"{option}: {name}={text!r} is not a number; give an SI number.") from None
    if not np.isfinite(value):
        raise SymvehError(f"{option}: {name}={text!r} is not a finite number; give a finite SI number.")
    return value


def _default_actuated(model) -> str:
    roads = {c.input for c in model.roles.contacts}
    free = [u.name for u in model.inputs if u.name not in roads]
    if len(free) != 1:
        raise SymvehError(f"model {model.name!r} has {len(free)} inputs besides its road inputs "
                          f"({', '.join(free) or 'none'}); name the actuated one with --actuate.")
    return free[0]


def _default_measured(model) -> str | None:
    return model.roles.suspensions[0].travel if model.roles.suspensions else None


def controller_from_args(args: argparse.Namespace, plant, actuated: str, measured: str | None) -> object:
    """The controller the arguments name (gains in SI, units accepted)."""
    from symveh.control import PID, SemiActiveSkyhook, Skyhook, StateFeedback, groundhook, lqr
    from symveh.numeric import parse_settings
    from symveh.units import to_si

    u_unit = next(u.unit for u in plant.inputs if u.name == actuated)
    if args.pid is not None:
        if measured is None:
            raise SymvehError(f"model {plant.name!r} declares no suspension travel to measure; name the output "
                              "with --measure.")
        y_unit = plant.outputs[plant.output_index(measured)].unit
        units = {"Kp": f"({u_unit})/({y_unit})", "Ki": f"({u_unit})/(({y_unit})*s)", "Kd": f"({u_unit})*s/({y_unit})",
                 "Tf": "s"}
        given = _pairs(args.pid, "--pid")
        for name in given:
            if name not in units:
                raise SymvehError(f"unknown PID gain {name!r}; a PID takes Kp, Ki, Kd and Tf.")
        return PID(**{k: to_si(v, units[k], k) for k, v in given.items()})
    if args.state_feedback is not None:
        return StateFeedback({k: _number(v, k, "--state-feedback")
                              for k, v in _pairs(args.state_feedback, "--state-feedback").items()})
    if args.lqr is not None:
        given = _pairs(args.lqr, "--lqr")
        r = _number(given.pop("r", "1"), "r", "--lqr")
        outputs = {k: _number(v, k, "--lqr") for k, v in given.items() if k in {y.name for y in plant.outputs}}
        states = {k: _number(v, k, "--lqr") for k, v in given.items() if k not in outputs}
        return lqr(plant, actuated, states=states, outputs=outputs, r=r, params=parse_settings(plant, args.set))
    if args.semi_active is not None:
        given = _pairs(args.semi_active, "--semi-active")
        rates = {k: to_si(given.pop(k), "N*s/m", k) for k in ("c_min", "c_max") if k in given}
        if len(given) != 1 or len(rates) != 2:
            raise SymvehError("--semi-active takes COORDINATE=C_SKY,c_min=C,c_max=C; give e.g. "
                              "--semi-active X1=4e4,c_min=1e3,c_max=6e4.")
        (coordinate, value), = given.items()
        return SemiActiveSkyhook(coordinate, to_si(value, "N*s/m", "--semi-active"), rates["c_min"], rates["c_max"])
    text, make = (args.skyhook, Skyhook) if args.skyhook is not None else (args.groundhook, groundhook)
    option = "--skyhook" if args.skyhook is not None else "--groundhook"
    given = _pairs(text, option)
    if len(given) != 1:
        raise SymvehError(f"{option} takes one COORDINATE=C; give e.g. {option} X1=5000.")
    (coordinate, value), = given.items()
    return make(coordinate, to_si(value, "N*s/m", option))


def _bounds(items: list[str], loop) -> dict[str, tuple[float, float]] | None:
    from symveh.units import to_si

    if not items:
        return None
    units = {p.name: p.unit for p in loop.law.params}
    out = {}
    for item in items:
        name, sep, rng = item.partition("=")
        lo, colon, hi = rng.partition(":")
        if not sep or not colon:
            raise SymvehError(f"--bounds {item!r} is not GAIN=LO:HI; write e.g. --bounds Kp=1e4:1e7.")
        if name not in units and getattr(loop.controller, name, None) == 0:
            raise SymvehError(f"--bounds names {name!r}, which was given as 0, so the controller has no such term; "
                              f"give {name} a nonzero starting value in the controller to tune it.")
        if name not in units:
            raise SymvehError(f"--bounds names {name!r}, which is not a gain of this controller ({', '.join(units)}).")
        out[name] = (to_si(lo, units[name], name), to_si(hi, units[name], name))
    return out


def run(args: argparse.Namespace) -> tuple[dict, int]:
    """Close the loop, evaluate (and tune); return the JSON contract and the exit status."""
    from symveh.analysis.simulate import parse_time
    from symveh.control import close_loop
    from symveh.control.evaluate import evaluate
    from symveh.control.evaluate_sampled import bound_poles, evaluate_sampled
    from symveh.control.requirements import parse_requirement
    from symveh.control.tuner import tune
    from symveh.numeric import parse_settings

    plant = load_model_arg(args)
    actuated = args.actuate or _default_actuated(plant)
    plant.input_index(actuated)
    measured = args.measure or (_default_measured(plant) if args.pid is not None else None)
    controller = controller_from_args(args, plant, actuated, measured)
    loop = close_loop(plant, controller, actuated, measured if args.pid is not None else None)
    values = parse_settings(loop.model, args.set)
    units = {y.name: y.unit for y in loop.model.outputs}
    texts = args.requirement or [f"step:0.1m {measured or _default_measured(plant) or loop.model.outputs[0].name} "
                                 "band:5mm settle:5s"]
    requirements = [parse_requirement(text, units) for text in texts]
    dt = parse_time(args.dt, "--dt")
    t_end = parse_time(args.t_end, "--t-end") if args.t_end else None
    gains = loop.gains
    tuning = None
    if args.tune:
        result = tune(loop, requirements, _bounds(args.bounds, loop), params=values, candidates=args.candidates,
                      generations=args.generations, dt=dt, t_end=t_end, seed=args.seed)
        gains = result.gains
        tuning = {"found": result.found, "margin": result.margin, "evaluated": result.evaluated,
                  "message": result.message}
    elif args.bounds:
        raise SymvehError("--bounds is for --tune; add --tune or drop --bounds.")
    point = {**values, **gains}
    semi_active = args.semi_active is not None
    if semi_active:
        if args.tune:
            raise SymvehError("--tune searches linear loops; a semi-active loop is nonlinear: give its rates with "
                              "--semi-active and compare settings by hand.")
        ev = evaluate_sampled(loop, requirements, point, t_end=t_end, dt=dt)
    else:
        ev = evaluate(loop.model, requirements, point, t_end=t_end, dt=dt)
    stable = bool(ev.stable[0])
    verdict = str(ev.verdict[0])
    marginal = verdict == "marginally stable"
    bounded = bool(ev.bounded[0])
    hidden = ev.hidden[0]
    data = {
        "model": plant.name, "closed_loop": loop.model.name, "controller": loop.law.description,
        "actuated": actuated, "measured": loop.measured, "disturbances": [u.name for u in loop.model.inputs],
        "gains": gains, "zero_gains": _zero_gains(loop.controller), "stable": stable, "stability": verdict,
        "routh_stable": None if semi_active else loop.stability(point)["routh_stable"],
        "closed_loop_poles": [[float(p.real), float(p.imag)] for p in ev.poles[0][~hidden]],
        "removed_poles": [{"pole": [float(p.real), float(p.imag)],
                           "why": " and ".join(w for w, f in (("uncontrollable", c), ("unobservable", o)) if f)}
                          for p, c, o in zip(ev.poles[0], ev.uncontrollable[0], ev.unobservable[0]) if c or o],
        "tolerances": _tolerances(ev),
        "characteristic_polynomial": None if semi_active else str(loop.characteristic_polynomial.as_expr()),
        # "met" is the evaluation's: a marginal loop whose response grows meets nothing, whatever it measured.
        "requirements": [{**req.to_json(None if not np.isfinite(v) else float(v)), "met": bool(m)}
                         for req, v, m in zip(requirements, ev.values[0], ev.met[0])],
        "output": requirements[0].output,
        "peak": None, "peak_time": None, "settling_time": None,
        "t_end": ev.t_end, "dt": ev.dt, "parameters": values,
    }
    if semi_active:
        bounds = bound_poles(loop, loop.values(point))
        data["bound_poles"] = {k: [[float(p.real), float(p.imag)] for p in v] for k, v in bounds.items()}
        data["semi_active"] = ("nonlinear loop: the requirements come from its simulation with the controller "
                               f"sampled every {dt:g} s; stable when the damper's passive bounds c_min and c_max "
                               "both are (the poles given are those at c_min)")
    if marginal:
        data["bounded"] = bounded
    if stable or marginal:
        data["peak"], data["peak_time"] = float(ev.peak[0]), float(ev.peak_time[0])
        settle = float(ev.settling_time[0])
        data["settling_time"] = (settle if np.isfinite(settle) else None) if semi_active else \
            _settling(loop.model, requirements[0], point, ev)
    if marginal:
        data["note"] = ("a pole lies on the imaginary axis; the loop was simulated and its response stays bounded "
                        f"over the {ev.t_end:g} s simulated" if bounded else
                        "a pole lies on the imaginary axis; the loop was simulated and its response grows over the "
                        f"{ev.t_end:g} s simulated (a pole at 0 or a repeated one), so no requirement counts as met")
    elif stable:
        pass
    elif semi_active:
        data["note"] = "a passive bound of the semi-active damper is unstable; the loop was not simulated"
    else:
        data["note"] = "the closed loop is unstable (a pole in the right half-plane); it was not simulated"
    if data["removed_poles"] and not semi_active:
        data["removed_note"] = ("the removed poles belong to modes no disturbance input reaches or no output sees; "
                                "they are no pole of any transfer function of the loop, and the verdict is that of "
                                "the poles that remain (the minimal realization); Routh-Hurwitz is of the full "
                                "characteristic polynomial, removed modes included")
        if any(r["pole"][0] > data["tolerances"]["axis"] for r in data["removed_poles"]):
            data["removed_note"] += ("; a removed mode is unstable: the disturbances do not excite it or the "
                                     "outputs do not show it, but it grows inside the loop from any other start")
    if tuning is not None:
        data["tuning"] = tuning
    ok = stable and all(r["met"] for r in data["requirements"])
    return data, 0 if ok else 1


def _zero_gains(controller) -> list[str]:
    """The PID gains given as 0: terms the controller does not have (no state, no parameter)."""
    from symveh.control.controllers import PID_GAINS

    return [PID_GAINS[k] for k in getattr(controller, "zero_terms", ())]


def _tolerances(ev) -> dict:
    """The stated tolerances of the verdict: relative ones and the absolute axis tolerance used."""
    from symveh.control.minimal import AXIS_RTOL, HIDDEN_RTOL

    poles = ev.poles[0]
    scale = float(np.max(np.abs(poles), initial=0.0)) if np.all(np.isfinite(poles)) else float("nan")
    return {"hidden_rtol": HIDDEN_RTOL, "axis_rtol": AXIS_RTOL, "axis": AXIS_RTOL * scale}


def _settling(model, first, point: dict, ev) -> float | None:
    """Settling time into the first requirement's band, else into 2 % of the largest deviation from the final value."""
    from symveh.control.evaluate import evaluate
    from symveh.control.requirements import Requirement

    if first.band is not None:
        value = float(ev.settling_time[0])
    else:
        probe = Requirement(first.text, first.road, first.output, "band", np.inf, first.unit, band=np.inf)
        deviation = float(evaluate(model, [probe], point, t_end=ev.t_end, dt=ev.dt).values[0, 0])
        band = max(0.02 * deviation, 1e-300)
        settle = Requirement(first.text, first.road, first.output, "settle", np.inf, "s", band=band)
        value = float(evaluate(model, [settle], point, t_end=ev.t_end, dt=ev.dt).values[0, 0])
    return value if np.isfinite(value) else None


def _text(data: dict) -> str:
    lines = [f"{data['closed_loop']}: {data['controller']}, actuating {data['actuated']}",
             "gains: " + ", ".join(f"{k}={v:.6g}" for k, v in data["gains"].items())]
    poles = ", ".join(_pole(re, im) for re, im in data["closed_loop_poles"]) or "none"
    lines.append(f"closed-loop poles: {poles}")
    if data["removed_poles"]:
        removed = ", ".join(f"{_pole(*r['pole'])} ({r['why']})" for r in data["removed_poles"])
        lines.append(f"removed (minimal realization): {removed}")
        lines.append("  " + data.get("removed_note", ""))
    if data["stability"] == "marginally stable":
        lines.append(f"MARGINALLY STABLE (|Re| <= {data['tolerances']['axis']:.3g}): " + data["note"])
    elif not data["stable"]:
        lines.append("UNSTABLE: " + data["note"])
    else:
        lines.append("stable (" + ("semi-active: both passive bounds are stable" if data["routh_stable"] is None
                                   else "Routh-Hurwitz: every condition holds" if data["routh_stable"] else
                                   "Routh-Hurwitz of the full polynomial: a condition fails, through the removed "
                                   "modes" if data["removed_poles"] else
                                   "Routh-Hurwitz: a condition fails at this precision") + ")")
    lines.append(f"{'requirement':<40} {'value':>12} {'bound':>10} {'unit':<5} met")
    for r in data["requirements"]:
        value = "n/a" if r["value"] is None else f"{r['value']:.5g}"
        lines.append(f"{r['text']:<40} {value:>12} {r['bound']:>10.4g} {r['unit']:<5} {'yes' if r['met'] else 'NO'}")
    if data["peak"] is not None:
        settle = "never settles in the simulated time" if data["settling_time"] is None else \
            f"settles in {data['settling_time']:.4g} s"
        lines.append(f"peak |{data['output']}| {data['peak']:.5g} at {data['peak_time']:.4g} s; {settle}")
    if "tuning" in data:
        lines.append(f"tuning: {data['tuning']['message']} ({data['tuning']['evaluated']} gain sets evaluated)")
    return "\n".join(lines)


def _pole(re: float, im: float) -> str:
    return f"{re:.4g}{im:+.4g}j" if im else f"{re:.4g}"


def cmd_control(args: argparse.Namespace) -> int:
    """Print the closed loop's verdict; exit 0 when stable with every requirement met, else 1."""
    data, status = run(args)
    emit(data, args.json, _text(data))
    return status
