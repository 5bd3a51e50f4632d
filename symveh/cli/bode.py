"""``symveh bode``: gain and phase of one input/output pair (exact transfer function or state space)."""

from __future__ import annotations

import dataclasses
import warnings

import numpy as np

from symveh.cli.support import emit, load_model_arg
from symveh.errors import SymvehError

_ROUTES = {"coefficients": "exact transfer function", "state-space": "state space, eigendecomposition of A"}


def register(sub, parents) -> None:
    """Add ``bode`` to the command line."""
    p = sub.add_parser("bode", parents=[parents.common, parents.numeric, parents.settable, parents.as_json],
                       help="frequency response of one input/output pair, with its resonance peaks")
    p.add_argument("model")
    p.add_argument("--input", required=True, help="input name")
    p.add_argument("--output", required=True, help="output name")
    p.add_argument("--f-min", default="0.1", help="lowest frequency, Hz if bare (default 0.1; or e.g. 1rad/s)")
    p.add_argument("--f-max", default="100", help="highest frequency, Hz if bare (default 100; or e.g. 600rad/s)")
    p.add_argument("--points", type=int, default=500, help="log-spaced frequencies (default 500)")
    p.add_argument("--rad", action="store_true", help="plot and print against rad/s instead of Hz")
    p.add_argument("--plot", metavar="FILE", help="write the Bode plot (.png, .pdf, .svg, ...: the suffix names the format)")
    p.add_argument("--csv", metavar="FILE", help="write f, w, gain, gain in dB and phase as CSV")
    p.add_argument("--method", choices=("auto", "coefficients", "state-space"), default="auto",
                   help="evaluate the gains from the exact TF coefficients or from the state space (default auto: "
                        "the state space for models with more than 4 coordinates); resonances are always exact")
    p.set_defaults(func=cmd_bode)


def angular_frequency(text: str, name: str) -> float:
    """``text`` in Hz (bare or with a frequency unit) or in rad/s (a unit with ``rad``), as rad/s.

    pint treats the radian as dimensionless, so ``1 Hz`` would convert to ``1 rad/s``;
    the two are told apart by the text instead.
    """
    from symveh.units import to_si

    if "rad" in text:
        return to_si(text, "rad/s", name)
    return 2 * np.pi * to_si(text, "Hz", name)


def _refuse_overflow(response) -> None:
    """Refuse a frequency range where the polynomials over- or underflow floating point.

    Such a gain (0, or NaN from inf/inf) is an artefact, not a result.  An
    infinite gain is kept: it is the exact answer at an undamped pole (the
    JSON shows it as null with a reason).
    """
    mag = np.asarray(response.magnitude, dtype=float)
    phase = np.asarray(response.phase_deg, dtype=float)
    # The phase at an undamped pole (an infinite gain) is undefined, not an overflow.
    bad = np.isnan(mag) | (np.isnan(phase) & np.isfinite(mag)) | (mag == 0) & np.any(mag != 0)
    if bad.any():
        first = int(np.argmax(bad))
        top = response.f_hz[first - 1] if first > 0 else None
        advice = f"give --f-max below {top:.4g} Hz" if top is not None else "give a lower --f-min and --f-max"
        raise SymvehError(f"the gain overflows floating point from {response.f_hz[first]:.4g} Hz on "
                          f"(the polynomials exceed 1e308 there); {advice}.")


def cmd_bode(args) -> int:
    """Print the resonances (or the JSON contract) and write the plot and CSV asked for."""
    with np.errstate(all="ignore"), warnings.catch_warnings():
        # An infinite gain (an undamped pole on the grid) or an overflow is reported, not warned of.
        warnings.simplefilter("ignore", RuntimeWarning)
        return _bode(args)


def _bode(args) -> int:
    from symveh import numeric
    from symveh.analysis import export, frequency
    from symveh.cli.outputs import Outputs

    outs = Outputs()
    csv, plot = outs.file("--csv", args.csv), outs.file("--plot", args.plot, "plot")
    model = load_model_arg(args)
    values = numeric.parse_settings(model, args.set)
    lo, hi = angular_frequency(args.f_min, "--f-min"), angular_frequency(args.f_max, "--f-max")
    if not 0 < lo < hi:
        raise SymvehError(f"frequency range {args.f_min} to {args.f_max} is empty; give 0 < --f-min < --f-max.")
    if args.points < 2:
        raise SymvehError("--points must be at least 2; give e.g. --points 500.")
    grid = frequency.frequency_grid(lo, hi, args.points)
    response = frequency.frequency_response(model, args.input, args.output, grid, values, method=args.method)
    if response.num is None:  # the JSON's coefficients and the resonances come from the exact polynomials
        num, den = numeric.coefficients(model, args.input, args.output, values)
        response = dataclasses.replace(response, num=num, den=den)
    _refuse_overflow(response)
    data = response.to_json()
    data["parameters"] = values
    lines = [f"{args.output}/{args.input} of {model.name} [{response.unit}], {args.points} points "
             f"from {lo / (2 * np.pi):.4g} to {hi / (2 * np.pi):.4g} Hz ({_ROUTES[response.method]})",
             f"  gain at {response.f_hz[0]:.4g} Hz: {response.magnitude[0]:.6g} ({response.magnitude_db[0]:.4g} dB)"]
    peaks = response.resonances()
    lines += [f"  resonance {r.f_hz:.5g} Hz ({r.w:.5g} rad/s): gain {r.gain:.6g} ({r.gain_db:.4g} dB)" for r in peaks]
    if not peaks:
        lines.append("  no resonance peak")
    if csv:
        cols = {"f": response.f_hz, "w": response.w, "gain": response.magnitude, "gain_db": response.magnitude_db,
                "phase": response.phase_deg}
        outs.put(csv, export.render_csv(cols, {"f": "Hz", "w": "rad/s", "gain": response.unit, "gain_db": "dB",
                                              "phase": "deg"}))
        data["csv"] = str(csv)
        lines.append(f"wrote {csv}")
    if plot:
        from symveh.analysis import plots

        outs.put_figure(plot, plots.bode(response, hz=not args.rad), dpi=120)
        data["plot"] = str(plot)
        lines.append(f"wrote {plot}")
    outs.commit()
    emit(data, args.json, "\n".join(lines))
    return 0
