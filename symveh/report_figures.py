"""The figures of an HTML report, as PNG data to embed: Bode plots, mode shapes, a time response.

Each figure is a :class:`matplotlib.figure.Figure` made outside pyplot (no
display and no change of the global backend), drawn at the default
parameters and returned as base64 PNG text, so the report stays one
self-contained file.  The pairs shown are the model's main ones, read from its
roles: its first road input (else its first input) to every measurement
point's acceleration, the first suspension's travel and the first tyre's
deflection (else its first three outputs).
"""

from __future__ import annotations

import base64
import io
from dataclasses import dataclass

import numpy as np

from symveh.errors import SymvehError
from symveh.model import Model

#: Outputs drawn at most, in the Bode plot and the time response.
MAX_OUTPUTS = 3


@dataclass(frozen=True)
class Figure:
    """One embedded figure: its caption and its PNG image as base64 text."""

    caption: str
    png_base64: str


def main_pair(model: Model) -> tuple[str, list[str]]:
    """The input and outputs a report plots: ``(input, outputs)``.

    Parameters
    ----------
    model : Model

    Returns
    -------
    tuple of (str, list of str)

    Raises
    ------
    SymvehError
        When the model has no input or no output.
    """
    if not model.inputs or not model.outputs:
        raise SymvehError(f"model {model.name!r} has no input or no output to plot; declare them with "
                          "spec.input and spec.output.")
    roles = model.roles
    road = roles.road_inputs
    u = road[0] if road else model.inputs[0].name
    wanted = [p.acceleration for p in roles.points]
    wanted += [roles.suspensions[0].travel] if roles.suspensions else []
    wanted += [roles.tyres[0].deflection] if roles.tyres else []
    names = {y.name for y in model.outputs}
    outputs = [y for y in dict.fromkeys(wanted) if y in names] or [y.name for y in model.outputs]
    return u, outputs[:MAX_OUTPUTS]


def _new(width: float, height: float):
    from matplotlib.figure import Figure as MplFigure

    return MplFigure(figsize=(width, height))


def _png(fig) -> str:
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=90, bbox_inches="tight")
    return base64.b64encode(buffer.getvalue()).decode("ascii")


def _bode(model: Model, u: str, outputs: list[str]) -> Figure:
    from symveh.analysis.frequency import frequency_response

    w = np.logspace(-1, 3, 600)
    fig = _new(7, 5)
    mag, phase = fig.subplots(2, 1, sharex=True)
    for y in outputs:
        r = frequency_response(model, u, y, w=w)
        mag.loglog(r.f_hz, np.abs(r.H), label=f"{y}/{u} [{r.unit.replace('**', '^')}]")
        phase.semilogx(r.f_hz, np.degrees(np.unwrap(np.angle(r.H))), label=y)
    mag.set_ylabel("|H|")
    mag.legend(fontsize=8)
    mag.grid(True, which="both", alpha=0.3)
    phase.set_ylabel("phase [deg]")
    phase.set_xlabel("frequency [Hz]")
    phase.grid(True, which="both", alpha=0.3)
    caption = f"Bode plot of {', '.join(outputs)} over {u} at the default parameters."
    return Figure(caption, _png(fig))


def _mode_shapes(model: Model) -> Figure:
    from symveh import numeric

    modes = numeric.modes(model)
    n = len(modes.undamped_wn_hz)
    fig = _new(min(2.2 * n, 14), 2.8)
    axes = fig.subplots(1, n, sharey=True, squeeze=False)
    for ax, hz, shape in zip(axes[0], modes.undamped_wn_hz, modes.mode_shapes):
        ax.bar(range(len(shape)), shape, color="tab:blue")
        ax.set_xticks(range(len(shape)), modes.coordinates, rotation=60, fontsize=8)
        ax.axhline(0.0, color="black", linewidth=0.6)
        ax.set_title(f"{hz:.3g} Hz", fontsize=9)
    axes[0][0].set_ylabel("mode shape")
    caption = "Undamped mode shapes (largest component +1) with their natural frequencies."
    return Figure(caption, _png(fig))


def _duration(model: Model) -> float:
    """Eight time constants of the slowest decaying pole (integrators left out), 0.5 s to 5 s."""
    from symveh import numeric

    wn = numeric.modes(model).wn_rad_s
    wn = wn[wn > 1e-9]
    return float(np.clip(8.0 / wn.min(), 0.5, 5.0)) if wn.size else 5.0


def _time_response(model: Model, u: str, outputs: list[str]) -> Figure:
    from symveh import numeric
    from symveh.analysis import roads, simulate

    values = numeric.parameter_values(model)
    if roads.road_inputs(model):
        excitation = roads.parse_road("bump:height=0.05,length=0.5,speed=10", "m")
        signals = roads.apply_excitation(model, excitation, values)
        what = "a 5 cm bump, 0.5 m long, crossed at 10 m/s"
    else:
        unit = next(x.unit for x in model.inputs if x.name == u)
        height, size = (np.radians(1.0), "1 deg") if unit == "rad" else (1.0, f"1 {unit}")  # a steer of 1 rad is no test
        signals = roads.apply_excitation(model, roads.Step(height=height), values, u)
        what = f"a step of {u} by {size}"
    run = simulate.simulate_linear(model, signals, _duration(model), 1e-3, values, outputs=outputs)
    fig = _new(7, 1.8 * len(outputs) + 0.6)
    axes = fig.subplots(len(outputs), 1, sharex=True, squeeze=False)
    for ax, name, unit, trace in zip(axes[:, 0], run.output_names, run.output_units, np.moveaxis(run.outputs, -1, 0)):
        ax.plot(run.t, trace)
        ax.set_ylabel(f"{name}\n[{unit.replace('**', '^')}]", fontsize=8)
        ax.grid(True, alpha=0.3)
    axes[-1, 0].set_xlabel("time [s]")
    return Figure(f"Response of {', '.join(outputs)} to {what} (linear model, default parameters).", _png(fig))


def report_figures(model: Model) -> list[Figure]:
    """The Bode plot of the main pair, the mode shapes and a bump or step response.

    Parameters
    ----------
    model : Model
        A model with its generated module (the figures evaluate it numerically).

    Returns
    -------
    list of Figure

    Raises
    ------
    ImportError
        When matplotlib is not installed.
    SymvehError
        When the model has no generated module.
    """
    import matplotlib  # noqa: F401  (ImportError here when matplotlib is missing)

    u, outputs = main_pair(model)
    return [_bode(model, u, outputs), _mode_shapes(model), _time_response(model, u, outputs)]
