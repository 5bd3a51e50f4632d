"""Every plot the command line makes carries a unit on each axis (one run of each plotting command)."""

from __future__ import annotations

import re

import pytest

from symveh.cli.outputs import Outputs

#: ``[m]``, ``[m/s²]``, ``[-]``: a unit in brackets at the end of a label (a line break may precede it).
UNIT = re.compile(r"\[[^\[\]]+\]\s*$")

#: One run of every plotting command on a small model; each option names the figure it writes.
COMMANDS = [
    ("simulate", "quarter_car", "--road", "bump:height=5cm,length=0.5m,speed=10", "--t-end", "0.3", "--plot", "a.png"),
    ("simulate", "full_car", "--road", "step:0.01,speed=10", "--t-end", "0.1", "--dt", "5ms", "--plot", "a.png"),
    ("bode", "quarter_car", "--input", "z_r", "--output", "z_s", "--points", "50", "--plot", "a.png"),
    ("sweep", "quarter_car", "--param", "c_s=1000:3000:3", "--plot", "a.png"),
    ("sweep", "quarter_car", "--param", "c_s=1000:3000:3", "--param", "k_s=15000:25000:2", "--plot", "a.png"),
    ("steady", "bicycle", "--speed", "10:30:10 m/s", "--t-end", "0.5", "--plot", "a.png", "--step-steer", "b.png"),
    ("cornering", "four_wheel", "--radius", "50m", "--ay-max", "0.4g", "--points", "8", "--plot", "a.png",
     "--curvature-plot", "b.png", "--loads-plot", "c.png"),
]


@pytest.fixture
def figures(monkeypatch):
    """The figures the command line renders, caught at :meth:`Outputs.put_figure` (rendering is skipped)."""
    caught = []

    def keep(self, path, fig, **savefig):
        if path is not None:
            caught.append((path.name, fig))
            self.put(path, b"")

    monkeypatch.setattr(Outputs, "put_figure", keep)
    return caught


def _labels(fig):
    """``(axis, label)`` of every labelled axis of a figure, colour bars included."""
    for ax in fig.axes:
        yield ax, ax.get_ylabel()
        if ax.get_xlabel():
            yield ax, ax.get_xlabel()


def test_every_axis_of_every_cli_plot_carries_a_unit(cli, figures, tmp_path):
    for args in COMMANDS:
        figures.clear()
        status, _, err = cli(*[str(tmp_path / a) if a.endswith(".png") else a for a in args])
        assert status == 0, (args, err)
        wanted = sum(a.endswith(".png") for a in args)
        assert len(figures) == wanted, args
        for name, fig in figures:
            axes = [ax for ax in fig.axes if ax.has_data() or ax.get_ylabel()]
            assert axes, (args, name)
            for ax, label in _labels(fig):
                if ax in axes or label:
                    assert UNIT.search(label), f"{args[0]} {args[1]} {name}: axis label {label!r} has no unit"
            # The bottom axis of every figure says what is along it, with its unit (a bar chart names its bars).
            bottom = [ax.get_xlabel() for ax in fig.axes if ax.get_xlabel()]
            categorical = any(t.get_text() and not _numeric(t.get_text()) for ax in fig.axes
                              for t in ax.get_xticklabels())
            assert bottom or categorical, f"{args[0]} {name}: no x label"
        if args[0] == "simulate" and args[1] == "full_car":
            # Thirteen outputs grouped by kind: body motions, travels, tyre deflections, accelerations.
            (_, fig), = figures
            labels = [ax.get_ylabel().split("\n")[0] for ax in fig.axes]
            assert len(fig.axes) <= 7 and {"suspension travel", "tyre deflection", "acceleration"} <= set(labels)
        if args[0] == "steady":
            step = dict(figures)["b.png"]
            assert re.search(r"delta = 1 deg", step.axes[0].get_title())


def _numeric(text: str) -> bool:
    try:
        float(text.replace("\u2212", "-"))
    except ValueError:
        return False
    return True


def test_the_suspension_comparison_figure_labels_its_ratio():
    # The figure `symveh suspension-types --plot` writes, from rows of the table (the simulations are
    # tested in test_control_compare.py).
    from symveh.control.compare import COLUMNS, figure

    rows = [{k: 1.0 for k in COLUMNS} | {"variant": name, "kind": name} for name in ("passive", "active")]
    (ax,) = figure(rows).axes
    assert UNIT.search(ax.get_ylabel()) and [t.get_text() for t in ax.get_xticklabels()][0]
