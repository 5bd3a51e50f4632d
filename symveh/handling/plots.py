"""Handling plots: curvature response against speed."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from symveh.handling.steady import SteadySweep

if TYPE_CHECKING:  # matplotlib is imported when a plot is made
    import matplotlib.figure


def plot_curvature_response(
    sweeps: Sequence[SteadySweep], labels: Sequence[str] | None = None, path: str | None = None
) -> matplotlib.figure.Figure:
    """Curvature response (1/R)/delta [1/m per rad] against speed [km/h], one line per sweep.

    Critical speeds are marked with a dashed vertical line; at the critical speed
    itself the gain is unbounded and the line is broken, not joined across.

    Returns
    -------
    matplotlib.figure.Figure
        Also written to ``path`` as PNG when given.
    """
    import matplotlib

    if path is not None:
        matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    scale = 0.0
    for i, sweep in enumerate(sweeps):
        label = labels[i] if labels else f"K = {sweep.K:.3g} s^2/m^2"
        speeds, gains = [], []
        crit = sweep.critical_speed
        for k, r in enumerate(sweep.results):
            # Break the line across the critical speed instead of joining +inf to -inf.
            if crit is not None and k and sweep.results[k - 1].V < crit <= r.V:
                speeds.append(crit * 3.6)
                gains.append(float("nan"))
            speeds.append(r.V * 3.6)
            gains.append(r.curvature_per_delta if r.curvature_per_delta is not None else float("nan"))
        if sweep.results and sweep.results[0].curvature_per_delta is not None:
            scale = max(scale, abs(sweep.results[0].curvature_per_delta))
        (line,) = ax.plot(speeds, gains, marker=".", label=label + (f", critical {crit * 3.6:.0f} km/h" if crit else ""))
        if crit is not None and crit * 3.6 <= max(speeds):
            ax.axvline(crit * 3.6, color=line.get_color(), linestyle="--", linewidth=0.8)
            ax.axvspan(crit * 3.6, max(speeds), color=line.get_color(), alpha=0.06)
    if scale:
        ax.set_ylim(-4 * scale, 8 * scale)
    ax.set_xlabel("speed V [km/h]")
    ax.set_ylabel("curvature response (1/R)/delta [1/m per rad]")
    ax.set_title(f"Steady-state curvature response ({sweeps[0].convention} convention inputs)")
    ax.axhline(0, color="0.6", linewidth=0.5)
    ax.grid(True, alpha=0.3)
    ax.legend()
    if path is not None:
        from symveh.analysis.plots import save

        save(fig, path, dpi=120, bbox_inches="tight")  # whole or not at all
    return fig


def plot_step_steer(runs: Sequence, path: str | None = None) -> matplotlib.figure.Figure:
    """Corner entry: beta, r, a_y and the front and rear tyre forces over time, one line per speed.

    The title names the steer input and the step (its value in deg and rad).

    ``runs`` are :class:`symveh.handling.transient.StepSteer` results.
    """
    import matplotlib

    if path is not None:
        matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    names = [("beta", "sideslip beta [rad]"), ("r", "yaw rate r [rad/s]"), ("a_y", "lateral acceleration [m/s^2]"),
             ("F_yf", "front axle force [N]"), ("F_yr", "rear axle force [N]")]
    fig, axes = plt.subplots(len(names), 1, sharex=True, figsize=(7, 9))
    for run in runs:
        for ax, (name, label) in zip(axes, names):
            ax.plot(run.t, run.outputs[name], label=f"V = {run.V:g} m/s")
            ax.set_ylabel(label, fontsize=8)
    axes[0].legend(fontsize=8)
    first = runs[0]
    axes[0].set_title(f"Step steer of {first.steer} = {np.degrees(first.delta):.3g} deg ({first.delta:.4g} rad) "
                      f"at t = 0 ({first.convention} convention inputs)")
    axes[-1].set_xlabel("t [s]")
    if path is not None:
        from symveh.analysis.plots import save

        save(fig, path, dpi=110, bbox_inches="tight")  # whole or not at all
    return fig
