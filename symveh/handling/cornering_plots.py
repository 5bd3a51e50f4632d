"""Plots of the constant-radius cornering test: steer against lateral acceleration, curvature response, wheel loads."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from symveh.handling.cornering import CorneringTest, G

if TYPE_CHECKING:  # matplotlib is imported when a plot is made
    import matplotlib.figure


def _axes(**kw):
    import matplotlib.pyplot as plt

    return plt.subplots(**kw)


def plot_steer(tests: Sequence[CorneringTest], labels: Sequence[str] | None = None) -> matplotlib.figure.Figure:
    """Road-wheel steer angle [deg] against lateral acceleration [g], one line per test, limits marked."""
    fig, ax = _axes(figsize=(7, 4.5))
    for i, test in enumerate(tests):
        res = test.result
        label = labels[i] if labels else "four-wheel model"
        (line,) = ax.plot(res.a_y / G, np.degrees(res.steer), label=f"{label}, K = {test.fit.K:.3g} s^2/m^2"
                          if test.fit.K is not None else label)
        if np.isfinite(test.ay_limit):
            ax.axvline(test.ay_limit / G, color=line.get_color(), linestyle=":", linewidth=0.8)
    ax.axhline(np.degrees(tests[0].wheelbase / tests[0].radius), color="grey", linewidth=0.8, label="Ackermann l/R")
    ax.set_xlabel("lateral acceleration a_y [g]")
    ax.set_ylabel("road-wheel steer angle [deg]")
    ax.set_title(f"constant radius {tests[0].radius:g} m (dotted: friction limit)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def plot_curvature(tests: Sequence[CorneringTest], labels: Sequence[str] | None = None,
                   v_max: float = 80 / 3.6) -> matplotlib.figure.Figure:
    """Curvature response (1/R)/delta [1/m per rad] against speed [km/h]: the data and the 2-DOF curve of the same tyres."""
    fig, ax = _axes(figsize=(7, 4.5))
    V = np.linspace(0.0, v_max, 200)
    for i, test in enumerate(tests):
        res = test.result
        label = labels[i] if labels else "four-wheel model"
        gain = (1 / res.radius) / res.steer
        (line,) = ax.plot(res.V * 3.6, gain, marker=".", linestyle="none", label=f"{label}: test data")
        margin = 1 + test.K_bicycle * V**2
        curve = np.where(np.abs(margin) > 1e-9, (1 / test.wheelbase) / np.where(margin == 0, 1, margin), np.nan)
        curve = np.where(margin > 0, curve, np.nan)  # beyond a critical speed there is no steady state
        ax.plot(V * 3.6, curve, color=line.get_color(), label=f"{label}: 2-DOF, K = {test.K_bicycle:.3g}")
    ax.set_xlabel("speed [km/h]")
    ax.set_ylabel("(1/R)/delta [1/m per rad]")
    ax.set_title("curvature response: test data and bicycle model")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def plot_loads(test: CorneringTest) -> matplotlib.figure.Figure:
    """Each wheel's load [N] against lateral acceleration [g] (the wheel-load distribution)."""
    fig, ax = _axes(figsize=(7, 4.5))
    res = test.result
    for wheel, load in res.loads.items():
        ax.plot(res.a_y / G, load, label=wheel)
    ax.set_xlabel("lateral acceleration a_y, left turn [g]")
    ax.set_ylabel("wheel load [N]")
    ax.set_title("wheel loads in the constant-radius test")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return fig


def plot_manoeuvre(run, title: str) -> matplotlib.figure.Figure:
    """A manoeuvre on the nonlinear model (:mod:`symveh.handling.manoeuvres`): steer and each kept output over time."""
    outputs = np.asarray(run.outputs)
    names = list(run.output_names)
    fig, axes = _axes(nrows=len(names) + 1, figsize=(7, 1.8 * (len(names) + 1)), sharex=True)
    axes[0].plot(run.t, np.degrees(np.asarray(run.inputs)[:, 0]))
    axes[0].set_ylabel("steer [deg]")
    axes[0].set_title(title)
    for ax, name, unit, column in zip(axes[1:], names, run.output_units, outputs.T):
        ax.plot(run.t, column)
        ax.set_ylabel(f"{name} [{unit or '-'}]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    return fig


__all__ = ["plot_curvature", "plot_loads", "plot_manoeuvre", "plot_steer"]
