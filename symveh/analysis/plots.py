"""Matplotlib figures: time histories, Bode plots, mode shapes, metrics against a parameter.

Every function returns a :class:`matplotlib.figure.Figure` built without pyplot
(no display needed, nothing global); :func:`save` writes one to PNG.
"""

from __future__ import annotations

import textwrap
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from symveh.errors import SymvehError

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from symveh.model import Model


def _figure(rows: int, cols: int = 1, height: float = 2.2, width: float = 7.0):
    try:
        from matplotlib.figure import Figure
    except ImportError:  # pragma: no cover - matplotlib is an optional extra
        raise SymvehError("plots need matplotlib; install it with pip install 'symveh[plots]'.") from None
    fig = Figure(figsize=(width, max(2.5, height * rows)), layout="constrained")
    axes = fig.subplots(rows, cols, sharex=True, squeeze=False)
    return fig, axes[:, 0] if cols == 1 else axes


def save(fig: Figure, path: str | Path, dpi: int = 120, bbox_inches: str | None = None) -> Path:
    """Write ``fig`` to ``path`` whole, in the format its suffix names (``.png``, ``.pdf``, ``.svg``, ...).

    The figure is rendered in memory and written through a temporary file
    and a rename, so a failure leaves nothing; the file gets exactly the
    name given.

    Raises
    ------
    SymvehError
        For a name without a known format suffix, or a path that cannot be written.
    """
    import io

    from symveh.codegen.files import atomic_write

    path = Path(path)
    fmt = path.suffix.lower().lstrip(".")
    supported = fig.canvas.get_supported_filetypes()
    if fmt not in supported:
        raise SymvehError(f"cannot write a plot to {path}: {'.' + fmt if fmt else 'no suffix'} is not a plot format; "
                          f"end the name in .png, .pdf or .svg.")
    buffer = io.BytesIO()
    fig.savefig(buffer, format=fmt, dpi=dpi, bbox_inches=bbox_inches)
    try:
        atomic_write(path, buffer.getvalue(), make_parents=False)
    except OSError as exc:
        raise SymvehError(f"cannot write {path} ({exc.strerror}); give a writable path.") from None
    return path


def time_history(response, outputs: Sequence[str] | None = None, design: int | None = None,
                 model: Model | None = None) -> Figure:
    """The driven input(s) in the first panel, then the outputs against time, grouped by kind.

    Parameters
    ----------
    response : TimeResponse
    outputs : sequence of str, optional
        Default: every simulated output.
    design : int, optional
        Which design of a batch to show (default the first).
    model : Model, optional
        The model simulated: its roles group the outputs into panels (body
        motions, suspension travels, tyre deflections, accelerations:
        :func:`symveh.analysis.plot_panels.panels`) instead of one axis each.
    """
    from symveh.analysis.plot_panels import panels

    names = list(outputs or response.output_names)
    y = response.outputs
    if y.ndim > 2:
        y = y.reshape(-1, *y.shape[-2:])[design or 0]
    groups = panels(names, [response.output_units[response.output_names.index(n)] for n in names], model)
    fig, axes = _figure(len(groups) + 1)
    driven = [i for i in range(response.inputs.shape[1]) if np.any(response.inputs[:, i])]
    shown = driven or list(range(response.inputs.shape[1]))
    for i in shown:
        axes[0].plot(response.t, response.inputs[:, i], label=response.input_names[i])
    known = len(response.input_units) == len(response.input_names)
    in_units = sorted({response.input_units[i] for i in shown}) if known else []
    axes[0].set_ylabel(f"input\n[{', '.join(_pretty(u) for u in in_units) or '?'}]", fontsize="small")
    axes[0].legend(loc="upper right", fontsize="small", ncol=min(4, len(shown)))
    title = f"{response.model}: {response.description} [{response.hold}]"
    axes[0].set_title(textwrap.fill(title, 90), fontsize="small")
    for ax, panel in zip(axes[1:], groups):
        for name in panel.names:
            ax.plot(response.t, y[:, response.output_names.index(name)], label=name)
        ax.set_ylabel(f"{panel.label}\n[{_pretty(panel.unit)}]", fontsize="small")
        if len(panel.names) > 1 or panel.label != panel.names[0]:
            ax.legend(loc="upper right", fontsize="x-small", ncol=min(4, len(panel.names)))
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("t [s]")
    return fig


def bode(response, hz: bool = True, db: bool = True) -> Figure:
    """Gain and phase of a :class:`~symveh.analysis.frequency.FrequencyResponse` (one design)."""
    fig, (ax_mag, ax_ph) = _figure(2, height=3.0)
    x = response.f_hz if hz else response.w
    mag = response.magnitude_db if db else response.magnitude
    ax_mag.semilogx(x, mag) if db else ax_mag.loglog(x, mag)
    ax_mag.set_ylabel(f"|{response.output}/{response.input}|" + (" [dB]" if db else f" [{_pretty(response.unit) or '-'}]"))
    # A state-space response carries no coefficients, so no exact resonances to mark.
    for peak in response.resonances() if response.num is not None else []:
        xp = peak.f_hz if hz else peak.w
        ax_mag.axvline(xp, color="0.6", lw=0.8, ls="--")
    ax_ph.semilogx(x, response.phase_deg)
    ax_ph.set_ylabel("phase [deg]")
    ax_ph.set_xlabel("f [Hz]" if hz else "w [rad/s]")
    for ax in (ax_mag, ax_ph):
        ax.grid(True, which="both", alpha=0.3)
    ax_mag.set_title(f"{response.model}: {response.output}/{response.input}", fontsize="small")
    return fig


def mode_shapes(modes) -> Figure:
    """Bar chart of each undamped mode shape (a :class:`symveh.numeric.Modes`)."""
    count = len(modes.undamped_wn_hz)
    fig, axes = _figure(count, height=1.8)
    x = np.arange(len(modes.coordinates))
    for ax, hz, shape in zip(axes, modes.undamped_wn_hz, modes.mode_shapes):
        ax.bar(x, shape)
        ax.axhline(0, color="k", lw=0.5)
        ax.set_ylabel(f"shape at {hz:.3g} Hz [-]", fontsize="small")
    axes[-1].set_xticks(x, modes.coordinates)
    axes[-1].set_xlabel("coordinate (each in its own unit, the shape normalised)")
    return fig


def sweep(values: np.ndarray, metrics: dict[str, np.ndarray], param: str, unit: str = "",
          units: dict[str, str] | None = None) -> Figure:
    """Metrics against the swept parameter: one panel per kind and unit, one line per metric.

    Parameters
    ----------
    values : numpy.ndarray
        The swept parameter's values.
    metrics : dict
        Metric name (``KIND:OUTPUT``) -> values at each point.
    param, unit : str
        The swept parameter's name and unit (the x axis).
    units : dict, optional
        Metric name -> unit of its value; metrics of one kind and unit share a panel.
    """
    units = units or {}
    panels: dict[tuple[str, str], list[str]] = {}
    for name in metrics:
        panels.setdefault((name.partition(":")[0], units.get(name, "")), []).append(name)
    fig, axes = _figure(len(panels), height=2.6)
    for ax, ((kind, u), names) in zip(axes, panels.items()):
        for name in names:
            ax.plot(values, metrics[name], marker=".", label=name.partition(":")[2] or name)
        label = {"wk": "Wk-weighted RMS", "wd": "Wd-weighted RMS", "tyre_load": "RMS dynamic tyre load"}.get(kind, "RMS")
        ax.set_ylabel(_axis(label, u), fontsize="small")
        if len(names) > 1 or ":" in names[0]:
            ax.legend(fontsize="x-small", ncol=2)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel(_axis(param, unit))
    return fig


def sweep_map(x: np.ndarray, y: np.ndarray, metrics: dict[str, np.ndarray], params: Sequence[str],
              param_units: Sequence[str], units: dict[str, str] | None = None) -> Figure:
    """Metrics over two swept parameters: one colour map (``pcolormesh``) per metric, each with its colour bar.

    Parameters
    ----------
    x, y : numpy.ndarray
        The first and second parameter's values (the grid is every combination,
        the second varying fastest, as ``symveh sweep`` lays it out).
    metrics : dict
        Metric name -> values at the ``len(x) * len(y)`` points.
    params, param_units : sequence of str
        The two parameters' names and units (the axes).
    units : dict, optional
        Metric name -> unit (the colour bar's label).
    """
    units = units or {}
    names = list(metrics)
    fig, axes = _figure(len(names), height=3.2, width=6.0)
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    for ax, name in zip(axes, names):
        values = np.asarray(metrics[name], dtype=float).reshape(x.size, y.size)
        mesh = ax.pcolormesh(x, y, values.T, shading="nearest")
        bar = fig.colorbar(mesh, ax=ax)
        bar.set_label(_metric_label(name, units.get(name, "")), fontsize="small")
        ax.set_ylabel(_axis(params[1], param_units[1]))
    axes[-1].set_xlabel(_axis(params[0], param_units[0]))
    return fig


def _metric_label(name: str, unit: str) -> str:
    """``"Wk-weighted RMS of body_acceleration [m/s²]"`` for ``wk:body_acceleration``."""
    kind, _, output = name.partition(":")
    what = {"wk": "Wk-weighted RMS", "wd": "Wd-weighted RMS", "tyre_load": "RMS dynamic tyre load",
            "rms": "RMS"}.get(kind, kind)
    return _axis(f"{what} of {output}" if output else name, unit)


def _axis(name: str, unit: str) -> str:
    """``name [unit]`` with the unit as an axis prints it (a dimensionless one as ``[-]``)."""
    return f"{name} [{_pretty(unit) if unit else '-'}]"


def _pretty(unit: str) -> str:
    """A pint-syntax unit as it is printed on an axis (``m/s**2`` -> ``m/s²``, ``N*s/m`` -> ``N·s/m``)."""
    return unit.replace("**2", "²").replace("**3", "³").replace("*", "·")
