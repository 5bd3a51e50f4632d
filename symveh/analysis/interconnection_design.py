"""Design questions of interconnected suspensions: bar rates, interconnection rates, ride side by side.

- :func:`bar_rates_for_front_share`: the anti-roll bar rates (at the wheels)
  that give a target front share of the roll stiffness, from the one
  definition in :mod:`symveh.elements.roll_stiffness`.
- :func:`interconnection_for_frequency_ratio`: the front-rear interconnection
  that gives a target ratio of pitch to heave frequency while keeping the heave
  frequency, for the body on its springs (the ``heave_pitch`` model; with
  rigid tyres ``half_car_interconnected``'s body modes).
- :func:`ride_comparison`: ride metrics of several designs of one model on one
  ISO 8608 road, each driven with the wheelbase delay of its declared road
  contacts (:func:`symveh.analysis.metrics.frequency_domain`).

Rates follow :mod:`symveh.elements.interconnect`: rates at the wheels, the bar's
``k_arb`` in roll, the interconnection's ``k_sum`` against the common motion of
the two units (heave) and ``k_diff`` against their opposed motion (pitch).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.optimize

from symveh.analysis.metrics import Metric, frequency_domain, metric_unit, parse_metric, standard_metrics
from symveh.analysis.roads import RandomRoad
from symveh.elements.roll_stiffness import axle_roll_stiffness, front_roll_share
from symveh.errors import SymvehError
from symveh.model import Model


@dataclass(frozen=True)
class BarDesign:
    """Anti-roll bar rates and the roll stiffnesses they give.

    Attributes
    ----------
    k_arb_f, k_arb_r : float
        Bar rates at the wheels in roll [N/m].
    roll_stiffness_f, roll_stiffness_r : float
        The axles' roll stiffnesses, springs and bars [N*m/rad].
    front_share : float
        ``roll_stiffness_f / (roll_stiffness_f + roll_stiffness_r)``.
    """

    k_arb_f: float
    k_arb_r: float
    roll_stiffness_f: float
    roll_stiffness_r: float
    front_share: float

    @property
    def roll_stiffness(self) -> float:
        """The car's roll stiffness, both axles [N*m/rad]."""
        return self.roll_stiffness_f + self.roll_stiffness_r


def bar_rates_for_front_share(front_share: float, spring_front: float, spring_rear: float, track_front: float,
                              track_rear: float, total: float | None = None) -> BarDesign:
    """The anti-roll bar rates that give a target front share of the roll stiffness.

    Parameters
    ----------
    front_share : float
        Target ``K_phi,f / (K_phi,f + K_phi,r)``, strictly between 0 and 1
        (0.75 for "75 % of the roll stiffness at the front").
    spring_front, spring_rear : float
        Suspension wheel rate at each front and each rear wheel [N/m].
    track_front, track_rear : float
        Front and rear track [m].
    total : float, optional
        Target roll stiffness of the car [N*m/rad].  Without it the smallest
        bars: one bar only, on the axle whose share must rise.

    Returns
    -------
    BarDesign

    Raises
    ------
    SymvehError
        A share outside (0, 1), or a total the springs alone already exceed on
        one axle (a bar cannot soften).
    """
    if not 0 < front_share < 1:
        raise SymvehError(f"front share of roll stiffness {front_share!r} is not between 0 and 1; give e.g. 0.75.")
    springs_f = axle_roll_stiffness(spring_front, track_front)
    springs_r = axle_roll_stiffness(spring_rear, track_rear)
    if total is None:
        if front_share >= front_roll_share(springs_f, springs_r):
            want_f, want_r = front_share / (1 - front_share) * springs_r, springs_r
        else:
            want_f, want_r = springs_f, (1 - front_share) / front_share * springs_f
    else:
        want_f, want_r = front_share * total, (1 - front_share) * total
    k_f = 2 * want_f / track_front**2 - spring_front
    k_r = 2 * want_r / track_rear**2 - spring_rear
    if min(k_f, k_r) < -1e-9 * max(spring_front, spring_rear):
        raise SymvehError(f"a roll stiffness of {total:.6g} N*m/rad with {front_share:.0%} at the front needs a bar of "
                          f"{min(k_f, k_r):.6g} N/m, softer than the springs alone; give a total of at least "
                          f"{max(springs_f / front_share, springs_r / (1 - front_share)):.6g} N*m/rad.")
    k_f, k_r = max(k_f, 0.0), max(k_r, 0.0)
    K_f = axle_roll_stiffness(spring_front, track_front, k_f)
    K_r = axle_roll_stiffness(spring_rear, track_rear, k_r)
    return BarDesign(k_f, k_r, K_f, K_r, front_roll_share(K_f, K_r))


@dataclass(frozen=True)
class BodyModes:
    """The two body modes of a car in heave and pitch on its springs.

    Attributes
    ----------
    heave_rad_s, pitch_rad_s : float
        Frequencies of the heave-like mode (its node beyond the radius of
        gyration ``r_y``: a "pitchy heave") and the pitch-like mode (node
        within ``r_y``: a "heavy pitch") [rad/s].
    heave_node, pitch_node : float
        Where each mode's node lies ahead of the CG [m] (``inf`` for pure
        heave, 0 for pure pitch).
    """

    heave_rad_s: float
    pitch_rad_s: float
    heave_node: float
    pitch_node: float

    @property
    def ratio(self) -> float:
        """Pitch over heave frequency."""
        return self.pitch_rad_s / self.heave_rad_s


def body_modes(m: float, I_y: float, a: float, b: float, k_f: float, k_r: float, k_ic_sum: float = 0.0,
               k_ic_diff: float = 0.0) -> BodyModes:
    """Heave and pitch modes of the body on its springs and a front-rear interconnection (wheels held).

    Parameters
    ----------
    m, I_y : float
        Body mass [kg] and pitch inertia about the CG [kg*m**2].
    a, b : float
        CG to front and rear axle [m].
    k_f, k_r : float
        Spring rates per axle [N/m].
    k_ic_sum, k_ic_diff : float, default 0
        Interconnection rates at the wheels [N/m].

    Returns
    -------
    BodyModes
    """
    K = np.array([[k_f + k_r + 2 * k_ic_sum, a * k_f - b * k_r + k_ic_sum * (a - b)],
                  [a * k_f - b * k_r + k_ic_sum * (a - b),
                   a**2 * k_f + b**2 * k_r + k_ic_sum * (a - b) ** 2 / 2 + k_ic_diff * (a + b) ** 2 / 2]])
    lam, vecs = scipy.linalg.eigh(K, np.diag([m, I_y]))
    if np.min(lam) <= 0:
        raise SymvehError("the body's stiffness in heave and pitch is not positive definite; give positive rates.")
    with np.errstate(divide="ignore"):
        nodes = np.where(vecs[1] == 0, np.inf, -vecs[0] / np.where(vecs[1] == 0, 1.0, vecs[1]))
    heave = int(np.argmax(np.abs(nodes)))
    w = np.sqrt(lam)
    return BodyModes(float(w[heave]), float(w[1 - heave]), float(nodes[heave]), float(nodes[1 - heave]))


@dataclass(frozen=True)
class InterconnectionDesign:
    """Corner springs and interconnection rates for a target pitch/heave frequency ratio.

    Attributes
    ----------
    k_f, k_r : float
        Corner spring rates per axle [N/m] (the independent ones scaled by one factor).
    k_ic_sum, k_ic_diff : float
        Interconnection rates at the wheels [N/m].
    modes : BodyModes
        The body modes of the design.
    """

    k_f: float
    k_r: float
    k_ic_sum: float
    k_ic_diff: float
    modes: BodyModes

    def params(self) -> dict[str, float]:
        """The design as parameters of ``heave_pitch`` and ``half_car_interconnected``."""
        return {"k_f": self.k_f, "k_r": self.k_r, "k_ic_sum": self.k_ic_sum, "k_ic_diff": self.k_ic_diff}


def interconnection_for_frequency_ratio(ratio: float, m: float, I_y: float, a: float, b: float, k_f: float,
                                        k_r: float, heave_rad_s: float | None = None) -> InterconnectionDesign:
    """The front-rear interconnection that gives a pitch/heave frequency ratio, keeping the heave frequency.

    Added stiffness never lowers a frequency, so the corner springs are scaled
    by one factor (below 1 where the heave would rise) and the interconnection
    carries the difference: a stiffer pitch (``ratio`` above the springs' own)
    takes a difference rate ``k_ic_diff`` (``k_ic_sum = 0``), a softer pitch
    (the Hydrolastic case) a sum rate ``k_ic_sum`` that gives the heave back
    (``k_ic_diff = 0``).  The two frequencies are the body's coupled modes
    (:func:`body_modes`), solved with :func:`scipy.optimize.least_squares`
    within nonnegative rates.  With ``a != b`` the heave-pitch coupling keeps
    the two frequencies apart, so ratios near 1 are out of reach.

    Parameters
    ----------
    ratio : float
        Target pitch frequency over heave frequency (positive).
    m, I_y, a, b, k_f, k_r : float
        The body and its independent springs (per axle), as in :func:`body_modes`.
    heave_rad_s : float, optional
        The heave frequency to hold [rad/s]; default the independent car's.

    Returns
    -------
    InterconnectionDesign

    Raises
    ------
    SymvehError
        A ratio that is not positive, or one no nonnegative rates reach.
    """
    if not ratio > 0:
        raise SymvehError(f"frequency ratio {ratio!r} is not positive; give pitch over heave, e.g. 1.2.")
    base = body_modes(m, I_y, a, b, k_f, k_r)
    heave = base.heave_rad_s if heave_rad_s is None else float(heave_rad_s)
    target = np.array([heave, ratio * heave])
    k_ref = (k_f + k_r) / 2
    stiffen = ratio >= base.ratio

    def design(x: np.ndarray) -> tuple[float, float, float, float]:
        # x = (factor on the corner springs, interconnection rate / k_ref)
        rate = x[1] * k_ref
        return x[0] * k_f, x[0] * k_r, 0.0 if stiffen else rate, rate if stiffen else 0.0

    def residual(x: np.ndarray) -> np.ndarray:
        modes = body_modes(m, I_y, a, b, *design(x))
        return np.array([modes.heave_rad_s, modes.pitch_rad_s]) / target - 1

    fit = scipy.optimize.least_squares(residual, [1.0, 0.0], bounds=([1e-6, 0.0], [np.inf, np.inf]),
                                       xtol=1e-15, ftol=1e-15, gtol=1e-15)
    if np.max(np.abs(fit.fun)) > 1e-8:
        raise SymvehError(f"no nonnegative interconnection gives a pitch/heave ratio of {ratio:g} at a heave "
                          f"frequency of {heave:.4g} rad/s for this body (the heave-pitch coupling keeps the two frequencies apart; closest: ratio "
                          f"{(1 + fit.fun[1]) * ratio / (1 + fit.fun[0]):.4g}); give a ratio nearer {base.ratio:.3g}.")
    chosen = design(fit.x)
    return InterconnectionDesign(*(float(v) for v in chosen), body_modes(m, I_y, a, b, *chosen))


@dataclass(frozen=True)
class RideComparison:
    """Ride metrics of several designs of one model on one road.

    Attributes
    ----------
    model : str
    road : str
        The road's description.
    metrics : list of str
    units : list of str
        SI unit of each metric.
    values : dict
        Design name -> metric name -> RMS value (SI).
    """

    model: str
    road: str
    metrics: list[str]
    units: list[str]
    values: dict[str, dict[str, float]]

    def describe(self) -> str:
        """A table, one row per metric, one column per design, the change against the first design."""
        names = list(self.values)
        width = max(len(m) for m in self.metrics) + 2
        lines = [f"{self.model} on {self.road}",
                 f"{'metric':<{width}}{'unit':<10}" + "".join(f"{n:>16}" for n in names)
                 + "".join(f"{n + ' vs ' + names[0]:>{max(16, len(n + names[0]) + 6)}}" for n in names[1:])]
        for metric, unit in zip(self.metrics, self.units):
            row = [self.values[n][metric] for n in names]
            change = "".join(f"{(v / row[0] - 1) * 100:>+{w - 1}.1f}%" if row[0] else f"{'-':>{w}}"
                             for v, w in zip(row[1:], (max(16, len(n + names[0]) + 6) for n in names[1:])))
            lines.append(f"{metric:<{width}}{unit:<10}" + "".join(f"{v:>16.5g}" for v in row) + change)
        return "\n".join(lines)


def ride_comparison(model: Model, designs: Mapping[str, Mapping[str, object]], road: RandomRoad,
                    metrics: Sequence[str | Metric] | None = None, points: int = 4000) -> RideComparison:
    """Ride metrics of several designs side by side, from the road PSD with the wheelbase delay.

    Parameters
    ----------
    model : Model
        A model with declared road contacts (the rear driven ``l / V`` after
        the front) and roles for its metrics.
    designs : mapping
        Design name -> parameter overrides (``{"independent": {...}, "interconnected": {}}``).
    road : RandomRoad
        The ISO 8608 road and speed (``parse_road("iso:C,speed=20")``).
    metrics : sequence of str or Metric, optional
        ``KIND:OUTPUT`` texts; default the model's standard metrics
        (:func:`symveh.analysis.metrics.standard_metrics`).
    points : int, default 4000
        Frequencies of the PSD integral.

    Returns
    -------
    RideComparison
    """
    if not designs:
        raise SymvehError("ride comparison needs at least one design; give e.g. {'independent': {}}.")
    if not isinstance(road, RandomRoad):
        raise SymvehError("ride metrics need a random road; give an ISO 8608 road such as iso:C,speed=20 "
                          "(parse_road('iso:C,speed=20') in Python).")
    chosen = standard_metrics(model) if metrics is None else [
        m if isinstance(m, Metric) else parse_metric(model, m) for m in metrics]
    values = {}
    for name, params in designs.items():
        result = frequency_domain(model, road, chosen, params, points=points)
        values[name] = {m.name: float(result[m.name]) for m in chosen}
    return RideComparison(model.name, road.describe(), [m.name for m in chosen],
                          [metric_unit(model, m) for m in chosen], values)
