"""Result objects handed to python-control, pandas, Jupyter and matplotlib.

The time results (:class:`~symveh.analysis.simulate.TimeResponse`,
:class:`~symveh.handling.transient.StepSteer`) share :class:`TimeResultMixin`:
they describe their signals once (:class:`TimeSignals`) and get

- ``to_control()``: a :class:`control.TimeResponseData` with the signal names
  as labels (``units=True`` writes ``"z_s [m]"`` labels instead, for plots);
  the units also ride along as the attribute ``units`` (signal -> unit);
- ``to_pandas()``: a DataFrame with a ``time [s]`` column and one column per
  signal, its unit in the name (``z_s [m]``);
- ``_repr_html_()``: min, max and rms of every output, for Jupyter;
- ``plot()``: a matplotlib figure, one panel per output, units on every axis.

A batch of designs becomes one ``TimeResponseData`` with a trace axis (one
trace per design, in C order of the batch axes), python-control's own form for
several responses on one time grid; the DataFrame of a batch is long, with a
``trace`` column, as python-control's ``to_pandas`` writes it.
:func:`time_traces` stacks separate results (step steer at several speeds) the
same way.  Frequency results convert to :class:`control.FrequencyResponseData`
(:func:`frequency_response_data` builds a MIMO one for many pairs at once).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from html import escape
from typing import TYPE_CHECKING

import numpy as np

from symveh.errors import SymvehError

if TYPE_CHECKING:
    import control
    import pandas
    from matplotlib.figure import Figure



@dataclass(frozen=True)
class TimeSignals:
    """Every signal of a time result, in the layout python-control wants.

    Attributes
    ----------
    t : numpy.ndarray, shape (n_t,)
        Time [s].
    outputs : numpy.ndarray, shape (..., n_t, p)
        Leading axes are the design batch (none for one design).
    output_names, output_units : tuple of str
    inputs : numpy.ndarray, shape (n_t, m) or (..., n_t, m)
    input_names, input_units : tuple of str
    states : numpy.ndarray or None, shape (..., n_t, n)
    state_names, state_units : tuple of str
    title, sysname : str
    trace_labels : tuple of str, optional
        One per design; default ``design[i]``.
    """

    t: np.ndarray
    outputs: np.ndarray
    output_names: tuple[str, ...]
    output_units: tuple[str, ...]
    inputs: np.ndarray
    input_names: tuple[str, ...]
    input_units: tuple[str, ...]
    states: np.ndarray | None = None
    state_names: tuple[str, ...] = ()
    state_units: tuple[str, ...] = ()
    title: str = ""
    sysname: str = ""
    trace_labels: tuple[str, ...] | None = None

    @property
    def batch(self) -> tuple[int, ...]:
        """Shape of the design batch (``()`` for one design)."""
        return self.outputs.shape[:-2]

    @property
    def units(self) -> dict[str, str]:
        """Signal name -> unit, for every input, output and state, and ``time``."""
        states = self.state_names if self.states is not None else ()
        units = dict(zip(states, _pad(self.state_units, states)))
        units.update(zip(self.input_names, _pad(self.input_units, self.input_names)))
        units.update(zip(self.output_names, self.output_units))
        return {"time": "s", **units}

    def labels(self) -> tuple[str, ...]:
        """Trace labels, one per design."""
        n = int(np.prod(self.batch, dtype=int))
        if self.trace_labels is not None:
            if len(self.trace_labels) != n:
                raise SymvehError(f"{len(self.trace_labels)} trace labels for {n} designs; give one per design.")
            return tuple(self.trace_labels)
        return tuple(f"design[{','.join(map(str, i))}]" for i in np.ndindex(*self.batch))


def _pad(units: Sequence[str], names: Sequence[str]) -> tuple[str, ...]:
    # A result that does not know a signal's unit leaves it blank rather than guessing.
    return tuple(units) if len(units) == len(names) else ("",) * len(names)


def with_unit(name: str, unit: str) -> str:
    """``"z_s [m]"``; a name alone when the unit is empty."""
    return f"{name} [{unit}]" if unit else name


def _traces(x: np.ndarray, batch: tuple[int, ...]) -> np.ndarray:
    """(..., n_t, k) -> (k, n_t) for one design, (k, traces, n_t) for a batch."""
    if not batch:
        return np.moveaxis(x, -1, 0)
    x = np.broadcast_to(x, batch + x.shape[-2:]).reshape(-1, *x.shape[-2:])
    return np.transpose(x, (2, 0, 1))


def to_time_response_data(signals: TimeSignals, units: bool = False) -> control.TimeResponseData:
    """A :class:`control.TimeResponseData` of ``signals`` (see :class:`TimeResultMixin`)."""
    import control

    unit = signals.units

    def label(names):
        return [with_unit(n, unit[n]) if units else n for n in names]

    batch = signals.batch
    states = signals.states
    kwargs = {}
    if batch:
        n = int(np.prod(batch, dtype=int))
        # python-control 0.10 reads trace_types by signal index when plotting: give every trace one.
        kwargs = {"multi_trace": True, "trace_labels": list(signals.labels()), "trace_types": ["forced"] * n}
    data = control.TimeResponseData(
        signals.t, _traces(signals.outputs, batch),
        states=None if states is None else _traces(states, batch),
        inputs=_traces(signals.inputs, batch),
        output_labels=label(signals.output_names), input_labels=label(signals.input_names),
        state_labels=None if states is None else label(signals.state_names),
        title=signals.title or None, sysname=signals.sysname or None, **kwargs,
    )
    data.units = unit  # python-control has no unit field; keep them with the data
    return data


def _pandas():
    try:
        import pandas
    except ImportError:
        raise SymvehError("to_pandas needs pandas, which is not installed; install it with pip install pandas.") from None
    return pandas


def to_dataframe(signals: TimeSignals) -> pandas.DataFrame:
    """A :class:`pandas.DataFrame`: ``time [s]``, inputs, outputs, states, units in the column names.

    One design gives one row per sample; a batch gives one row per sample and
    design with a ``trace`` column first (long format).
    """
    pd = _pandas()
    unit = signals.units
    batch = signals.batch
    n = int(np.prod(batch, dtype=int)) if batch else 1
    data = {}
    if batch:
        data["trace"] = np.repeat(signals.labels(), signals.t.size)
    data["time [s]"] = np.tile(signals.t, n)
    groups = [(signals.input_names, signals.inputs), (signals.output_names, signals.outputs)]
    if signals.states is not None:
        groups.append((signals.state_names, signals.states))
    for names, values in groups:
        values = np.broadcast_to(values, batch + values.shape[-2:]).reshape(-1, values.shape[-1])
        for i, name in enumerate(names):
            column = with_unit(name, unit[name])
            if column in data:  # an output named like an input: keep both
                column = with_unit(f"{name} (output)", unit[name])
            data[column] = values[:, i]
    return pd.DataFrame(data)


def _rms(x: np.ndarray) -> np.ndarray:
    return np.sqrt(np.mean(np.square(x), axis=-2))


def summary_html(signals: TimeSignals) -> str:
    """An HTML table of min, max and rms of every output (over time, and over designs for a batch)."""
    y = signals.outputs
    lo, hi = y.min(axis=-2), y.max(axis=-2)                 # (..., p)
    rms = _rms(y)
    batch = signals.batch
    lo, hi = (lo.reshape(-1, lo.shape[-1]).min(0), hi.reshape(-1, hi.shape[-1]).max(0)) if batch else (lo, hi)
    n = int(np.prod(batch, dtype=int)) if batch else 1
    heading = escape(signals.title or signals.sysname or "time response")
    span = f"{signals.t[0]:g} to {signals.t[-1]:g} s, {signals.t.size} samples"
    span += f", {n} designs (extremes over all of them, rms as a range)" if batch else ""
    rows = []
    for i, (name, unit) in enumerate(zip(signals.output_names, signals.output_units)):
        if batch:
            r = rms.reshape(-1, rms.shape[-1])[:, i]
            rms_text = f"{r.min():.4g} to {r.max():.4g}"
        else:
            rms_text = f"{rms[i]:.4g}"
        rows.append(f"<tr><td>{escape(name)}</td><td>{escape(unit)}</td><td>{lo[i]:.4g}</td>"
                    f"<td>{hi[i]:.4g}</td><td>{rms_text}</td></tr>")
    return (f"<div><strong>{heading}</strong> ({escape(span)})<table>"
            "<thead><tr><th>output</th><th>unit</th><th>min</th><th>max</th><th>rms</th></tr></thead>"
            f"<tbody>{''.join(rows)}</tbody></table></div>")


def plot_signals(signals: TimeSignals, outputs: Sequence[str] | None = None, inputs: bool = False) -> Figure:
    """One panel per output against time, every design overlaid, ``name [unit]`` on each axis."""
    from symveh.analysis.plots import _figure

    names = list(outputs or signals.output_names)
    for name in names:
        if name not in signals.output_names:
            raise SymvehError(f"output {name!r} is not in this result; known: {', '.join(signals.output_names)}.")
    unit = signals.units
    fig, axes = _figure(len(names) + (1 if inputs else 0))
    batch = signals.batch
    y = signals.outputs.reshape(-1, *signals.outputs.shape[-2:]) if batch else signals.outputs[None]
    labels = signals.labels() if batch else (signals.sysname,)
    for ax, name in zip(axes, names):
        k = signals.output_names.index(name)
        for trace, label in zip(y, labels):
            ax.plot(signals.t, trace[:, k], label=label)
        ax.set_ylabel(with_unit(name, unit[name]))
        ax.grid(True, alpha=0.3)
    if inputs:
        ax = axes[-1]
        u = signals.inputs.reshape(-1, *signals.inputs.shape[-2:])[0]
        in_units = {unit[n] for n in signals.input_names}
        for i, name in enumerate(signals.input_names):
            ax.plot(signals.t, u[:, i], label=name)
        ax.set_ylabel(with_unit("input", in_units.pop() if len(in_units) == 1 else "mixed units"))
        ax.legend(loc="best", fontsize="small")
        ax.grid(True, alpha=0.3)
    if batch and 1 < len(labels) <= 10:
        axes[0].legend(loc="best", fontsize="small")
    axes[-1].set_xlabel("time [s]")
    if signals.title:
        fig.suptitle(signals.title, fontsize="medium")
    return fig


class TimeResultMixin:
    """python-control, pandas, Jupyter and matplotlib views of a time result.

    A class using it defines ``signals()`` returning its :class:`TimeSignals`.
    """

    def signals(self) -> TimeSignals:  # pragma: no cover - defined by each result
        """The result's time, signals, names and units (each result class defines it)."""
        raise NotImplementedError

    def to_control(self, units: bool = False) -> control.TimeResponseData:
        """This result as a :class:`control.TimeResponseData`.

        Parameters
        ----------
        units : bool
            Write ``"name [unit]"`` as the signal labels (``ct.time_response_plot``
            then shows units on every axis) instead of the bare names (which
            index ``data.outputs["z_s"]`` and match the model's systems).

        Returns
        -------
        control.TimeResponseData
            Outputs, inputs and states (where the result holds them) with their
            names; a batch of designs is one trace per design.  The attribute
            ``units`` maps each signal name to its unit.
        """
        return to_time_response_data(self.signals(), units)

    def to_pandas(self) -> pandas.DataFrame:
        """A :class:`pandas.DataFrame` with ``time [s]`` and ``name [unit]`` columns (see :func:`to_dataframe`).

        Raises
        ------
        SymvehError
            When pandas is not installed (``pip install pandas``).
        """
        return to_dataframe(self.signals())

    def _repr_html_(self) -> str:
        return summary_html(self.signals())

    def plot(self, outputs: Sequence[str] | None = None, inputs: bool = False) -> Figure:
        """A matplotlib figure: one panel per output (and one for the inputs), designs overlaid.

        Parameters
        ----------
        outputs : sequence of str, optional
            Default: every output of the result.
        inputs : bool
            Add a last panel with the inputs.
        """
        return plot_signals(self.signals(), outputs, inputs)


def time_traces(results: Sequence[TimeResultMixin], trace_labels: Sequence[str] | None = None,
                units: bool = False) -> control.TimeResponseData:
    """Several one-design time results on one time grid as one multi-trace ``TimeResponseData``.

    Parameters
    ----------
    results : sequence
        Time results (step steer at several speeds, say) with the same time
        grid and signals.
    trace_labels : sequence of str, optional
        One per result; default each result's own label (``V = 10 m/s`` for a
        step steer, ``design[i]`` otherwise).
    units : bool
        As for :meth:`TimeResultMixin.to_control`.
    """
    if not results:
        raise SymvehError("no results to stack; give at least one.")
    parts = [r.signals() for r in results]
    first = parts[0]
    if any(p.batch for p in parts):
        raise SymvehError("a batched result already has one trace per design; call its to_control() instead.")
    for p in parts[1:]:
        if p.t.shape != first.t.shape or not np.allclose(p.t, first.t) \
                or p.output_names != first.output_names or p.input_names != first.input_names:
            raise SymvehError("the results differ in time grid or signals; "
                              "stack one-design results of the same run settings.")
    labels = tuple(trace_labels) if trace_labels is not None else tuple(p.trace_labels[0] if p.trace_labels
                                                                        else f"design[{i}]"
                                                                        for i, p in enumerate(parts))

    def stack(name):
        return None if getattr(first, name) is None else np.stack([getattr(p, name) for p in parts])

    combined = TimeSignals(
        first.t, stack("outputs"), first.output_names, first.output_units, stack("inputs"), first.input_names,
        first.input_units, stack("states"), first.state_names, first.state_units, first.title, first.sysname, labels,
    )
    return to_time_response_data(combined, units)


# --------------------------------------------------------------------------- frequency


def frd(H: np.ndarray, w: np.ndarray, inputs: Sequence[str], outputs: Sequence[str],
        name: str) -> control.FrequencyResponseData:
    """``control.frd`` of ``H`` (shape ``(p, m, len(w))``) at ``w`` [rad/s] with named signals, holding ``H`` itself.

    python-control's constructor copies the response (``numpy.array``): 1.5 ms
    for the full car's 104 pairs at 10,000 frequencies, a sixth of computing
    them.  So the system is built on a one-frequency placeholder of the same
    shape, and its attributes ``frdata`` and ``omega`` (the constructor's two
    arguments, stored as given) are then set to ``H`` and ``w``: the caller
    hands them over and does not write to them afterwards.
    """
    import control

    H, w = np.asarray(H, dtype=complex), np.asarray(w, dtype=float)
    if H.ndim != 3 or w.ndim != 1 or H.shape[-1] != w.size or w.size == 0:
        return control.frd(H, w, inputs=list(inputs), outputs=list(outputs), name=name)
    G = control.frd(np.zeros(H.shape[:2] + (1,), dtype=complex), w[:1], inputs=list(inputs), outputs=list(outputs),
                    name=name)
    G.frdata, G.omega = H, w
    return G
