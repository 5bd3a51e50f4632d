"""Passive, semi-active and active variants of one vehicle on the same road, side by side.

Each variant is a model (a closed loop from :func:`symveh.control.loop.close_loop`
counts) with its roles declared: the measurement point gives the body
acceleration (RMS, peak, and ISO 2631-1 weighted RMS through
:func:`symveh.analysis.iso2631.weight_signal`), the suspension unit the travel,
the tyre the dynamic tyre load ``k d + c d'``; an ``actuator`` output (the
control force of a closed loop, the damper force of a semi-active model) gives
the actuator force and the mean power it takes, ``mean(F x')`` with ``x'`` the
travel rate (positive: it dissipates, negative: it must be supplied).  A model
whose linearization is not exact (the MR damper) is integrated with
:func:`~symveh.analysis.simulate.simulate_nonlinear`, the others are simulated
exactly with :func:`~symveh.analysis.simulate.simulate_linear`.  A variant that
carries its closed loop (``Variant.loop``: the semi-active and active full car)
runs its controller as a digital one, sampled every ``dt`` and held, on the exact
linear plant (:func:`symveh.control.sampled.simulate_sampled`); for a linear law
that is within O(dt) of the continuous loop (0.3 % of the peak at 1 ms on the full
car with a skyhook at each corner).
A variant with several actuators (one per corner) reports the RMS force over all
of them, the largest peak and the sum of their mean powers; the body
acceleration, travel and tyre load are those of the model's first declared
measurement point, suspension and tyre (the front-left corner of the full car).
"""

from __future__ import annotations

import csv
import io
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from symveh.analysis.iso2631 import weight_signal
from symveh.analysis.roads import Excitation
from symveh.analysis.simulate import simulate_linear, simulate_nonlinear
from symveh.control.loop import ClosedLoop
from symveh.control.sampled import simulate_sampled
from symveh.derivation import derive
from symveh.errors import SymvehError
from symveh.model import Model
from symveh.units import value_to_si

if TYPE_CHECKING:  # matplotlib is imported only to draw
    from matplotlib.figure import Figure

#: Columns of the comparison table, in order (SI units in the names).
COLUMNS = ("variant", "kind", "body_acc_rms_m_s2", "body_acc_wk_rms_m_s2", "body_acc_peak_m_s2", "travel_rms_m",
           "travel_peak_m", "tyre_load_rms_N", "tyre_load_peak_N", "actuator_force_rms_N", "actuator_force_peak_N",
           "actuator_mean_power_W")


@dataclass(frozen=True)
class Variant:
    """One suspension variant: the model, what kind it is and which output is its actuator's force.

    Attributes
    ----------
    model : Model
    kind : str
        ``passive``, ``semi-active`` or ``active``.
    actuator : str or None
        Output holding the actuator's force, positive pushing body and wheel apart for an
        active force, resisting extension for a damper (``damper_force``); None for none.
    actuator_resists : bool
        True when ``actuator`` is a damper force (resisting extension), False for an active force.
    strokes : tuple of str, optional
        The travel output of each actuator, in the order of ``actuator`` (default: the
        first suspension's travel, for a single actuator).
    loop : ClosedLoop, optional
        The closed loop the model comes from; when given, its controller runs
        sampled at the comparison's ``dt`` (see the module's docstring).
    """

    model: Model
    kind: str
    actuator: str | tuple[str, ...] | None = None
    actuator_resists: bool = False
    strokes: tuple[str, ...] | None = None
    loop: ClosedLoop | None = None

    @property
    def actuators(self) -> tuple[tuple[str, str | None], ...]:
        """Pairs (actuator force output, its travel output); None travel: the first suspension's."""
        if self.actuator is None:
            return ()
        forces = (self.actuator,) if isinstance(self.actuator, str) else tuple(self.actuator)
        strokes = self.strokes if self.strokes is not None else (None,) * len(forces)
        if len(strokes) != len(forces):
            raise SymvehError(f"variant {self.model.name!r} pairs {len(forces)} actuators with {len(strokes)} "
                              "travels; give one travel output per actuator.")
        return tuple(zip(forces, strokes))


def _roles(model: Model) -> tuple[str, str, str, float, float]:
    roles = model.roles
    if not (roles.points and roles.suspensions and roles.tyres):
        raise SymvehError(f"model {model.name!r} needs a measurement point, a suspension and a tyre declared to be "
                          "compared; declare them with spec.measurement_point, spec.suspension and spec.tyre.")
    tyre = roles.tyres[0]
    k = next(p.default for p in model.params if p.symbol == tyre.stiffness)
    c = next((p.default for p in model.params if tyre.damping is not None and p.symbol == tyre.damping), 0.0)
    return roles.points[0].acceleration, roles.suspensions[0].travel, tyre.deflection, k, c


def compare(variants: Mapping[str, Variant], road: Excitation, t_end: float, dt: float = 1e-3) -> list[dict]:
    """Simulate every variant on ``road`` and return one row of :data:`COLUMNS` per variant.

    Parameters
    ----------
    variants : mapping of str to Variant
        Name -> variant, in the order of the table.
    road : Excitation
        The road every variant drives over (its road contacts).
    t_end, dt : float, str or pint.Quantity
        Simulated time and sample step: s, or with a unit (``"2 s"``, ``"1 ms"``).

    Returns
    -------
    list of dict
        The rows; the actuator columns are None for a variant without an actuator.
    """
    t_end, dt = value_to_si(t_end, "s", "t_end"), value_to_si(dt, "s", "dt")
    rows = []
    for name, v in variants.items():
        acc, travel, deflection, k_t, c_t = _roles(v.model)
        pairs = [(force, stroke or travel) for force, stroke in v.actuators]
        outputs = list(dict.fromkeys([acc, travel, deflection] + [name for pair in pairs for name in pair]))
        if v.loop is not None:
            run = simulate_sampled(v.loop, road, t_end, dt, outputs=outputs)
        elif derive(v.model).linear.exact:
            run = simulate_linear(v.model, road, t_end, dt, outputs=outputs)
        else:
            run = simulate_nonlinear(v.model, road, t_end, dt, outputs=outputs)
        a, x, d = run.output(acc), run.output(travel), run.output(deflection)
        load = k_t * d + c_t * np.gradient(d, run.t)
        row = {"variant": name, "kind": v.kind,
               "body_acc_rms_m_s2": float(np.sqrt(np.mean(a**2))),
               "body_acc_wk_rms_m_s2": float(np.sqrt(np.mean(weight_signal(a, 1.0 / dt, "Wk") ** 2))),
               "body_acc_peak_m_s2": float(np.max(np.abs(a))),
               "travel_rms_m": float(np.sqrt(np.mean(x**2))), "travel_peak_m": float(np.max(np.abs(x))),
               "tyre_load_rms_N": float(np.sqrt(np.mean(load**2))), "tyre_load_peak_N": float(np.max(np.abs(load))),
               "actuator_force_rms_N": None, "actuator_force_peak_N": None, "actuator_mean_power_W": None}
        if pairs:
            forces = np.array([run.output(force) for force, _ in pairs])
            rates = np.array([np.gradient(run.output(stroke), run.t) for _, stroke in pairs])
            # Power the devices take from the motion: F x' for a damper force, -U x' for an active force.
            power = np.sum((forces if v.actuator_resists else -forces) * rates, axis=0)
            row.update(actuator_force_rms_N=float(np.sqrt(np.mean(forces**2))),
                       actuator_force_peak_N=float(np.max(np.abs(forces))),
                       actuator_mean_power_W=float(np.mean(power)))
        rows.append(row)
    return rows


def table_csv(rows: list[dict]) -> str:
    """The comparison as CSV text (empty cells for missing actuator values)."""
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=COLUMNS, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: "" if row[k] is None else row[k] for k in COLUMNS})
    return out.getvalue()


def figure(rows: list[dict]) -> Figure:
    """One figure: the body acceleration (Wk), travel and tyre load of each variant, relative to the first."""
    import matplotlib.pyplot as plt

    keys = [("body_acc_wk_rms_m_s2", "body acc. Wk RMS"), ("travel_rms_m", "travel RMS"),
            ("tyre_load_rms_N", "dyn. tyre load RMS")]
    fig, ax = plt.subplots(figsize=(7, 3.5))
    width = 0.8 / max(1, len(rows))
    for i, row in enumerate(rows):
        values = [row[k] / rows[0][k] if rows[0][k] else np.nan for k, _ in keys]
        ax.bar(np.arange(len(keys)) + i * width, values, width, label=row["variant"] if row["kind"] in row["variant"] else f"{row['variant']} ({row['kind']})")
    ax.set_xticks(np.arange(len(keys)) + width * (len(rows) - 1) / 2, [label for _, label in keys])
    ax.set_ylabel(f"RMS relative to {rows[0]['variant']} [-]")
    ax.axhline(1.0, color="k", lw=0.5)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig
