"""Steady cornering of the four-wheel model, batched over operating points and vehicle variants.

In a steady turn at speed ``V`` on radius ``R`` (``r = V/R``, ``a_y = V^2/R``,
``beta' = r' = phi' = 0``) the equations of ``models/four_wheel.py`` become
algebraic.  The lateral and yaw balances fix each axle's force,
``F_yf = m a_y b / l`` and ``F_yr = m a_y a / l``; the roll balance fixes the
roll angle and with it the four wheel loads
(:class:`symveh.elements.load_transfer.FourWheelGeometry`).  What is left is
one nonlinear equation per axle, ``F_y(alpha, F_z,left) + F_y(alpha, F_z,right) = F_y,axle``,
for its slip angle; the axle force is odd and rises to a peak (its friction
limit at these loads) and the root is bracketed below that peak and found by
bisection, every operating point and variant at once (numpy arrays).  Then
``beta = alpha_r + b r / V + eps_r phi`` and
``delta = beta + a r / V - alpha_f - eps_f phi``.

An axle whose required force exceeds its peak has no steady state: the point
is reported ``"friction_limit"`` with that axle (``limit_axle``), its numbers
``None``.  A roll stiffness below ``m g h'`` has no steady roll
(``"roll_divergent"``).  Each solved point also carries ``stable``, from the
2-state (beta, r) linearization with the axles' tangent cornering
stiffnesses at the point, so an oversteering car beyond its critical speed is
reported ``stable: False`` (its constant-radius steady state exists but is
unstable), never as a silent sign flip.  Nothing is ever NaN.

The tyre models are the elements of :mod:`symveh.elements.tyres`, their
sympy expressions compiled once to numpy (``sympy.lambdify``) with their
parameters as arguments, so a variant may scale a tyre parameter.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields, replace
from functools import cache

import numpy as np
import sympy as sp

from symveh.elements.load_transfer import GRAVITY, FourWheelGeometry
from symveh.elements.tyres import FialaTyre, LinearTyre, LoadSensitiveTyre
from symveh.errors import SymvehError
from symveh.units import value_to_si

#: Standard gravity [m/s^2] as a float.
G = float(GRAVITY)

#: Slip angles searched [rad]: up to 45 deg, where the Fiala friction has fallen to UMIN.
SLIP_SEARCH = np.pi / 4

#: Most iterations of the bracketed Newton solve for a slip angle (bisection alone would reach 1e-15 rad).
ITERATIONS = 52

#: Golden-section iterations for an axle's peak: the bracket (at most 45 deg, a Fiala axle's up to its
#: critical angle) shrinks below 1e-8 rad, the peak force's error (quadratic in it) below 1e-12 relative.
PEAK_ITERATIONS = 36

#: The vehicle parameters the solver reads (the four_wheel model's names).
#: Optional vehicle keys: lateral-force compliance steer of the front and the rear axle [rad/N],
#: the wheels steering toward the outside of the turn by D times the axle's lateral force
#: (front: understeer, rear: oversteer). Used by the steady-state solver only (the dynamic
#: four_wheel model has none: with it the tyre force would depend on itself).
COMPLIANCE = ("compliance_steer_f", "compliance_steer_r")

VEHICLE = ("m", "I_z", "a", "b", "h_roll", "track_f", "track_r", "h_rf", "h_rr", "K_phi", "roll_share_f", "eps_f",
           "eps_r", "a_x", "q_aero")

Tyre = FialaTyre | LinearTyre | LoadSensitiveTyre


@cache
def _compiled(kind: type, slope: bool = False) -> tuple:
    """``f(alpha, load, *parameters)`` of a tyre class's lateral force (or its slip slope), numpy-vectorized."""
    names = [f.name for f in fields(kind)]
    params = sp.symbols(names, positive=True)
    alpha, load = sp.symbols("alpha F_z", real=True)
    expr = kind(*params).lateral_force(alpha, load)
    if slope:
        expr = sp.diff(expr, alpha)
    return sp.lambdify((alpha, load, *params), expr, "numpy"), tuple(names)


def lateral_force(tyre: Tyre, alpha, load, slope: bool = False) -> np.ndarray:
    """The tyre's lateral force [N] at slip angles and loads (arrays broadcast with its parameters).

    With ``slope=True`` its derivative with respect to the slip angle [N/rad].
    """
    func, names = _compiled(type(tyre), slope)
    values = [np.asarray(getattr(tyre, n), float) for n in names]
    with np.errstate(all="ignore"):
        out = func(np.asarray(alpha, float), np.asarray(load, float), *values)
    return np.broadcast_to(out, np.broadcast_shapes(np.shape(alpha), np.shape(load), *(v.shape for v in values))) + 0.0


def scaled(tyre: Tyre, factors: Mapping[str, object]) -> Tyre:
    """A tyre with some parameters multiplied (``{"calpha": 1.3}``); a factor may be an array."""
    unknown = sorted(set(factors) - {f.name for f in fields(type(tyre))})
    if unknown:
        raise SymvehError(f"tyre parameter {unknown[0]!r} is unknown to the {tyre.kind} tyre; use one of "
                          f"{', '.join(f.name for f in fields(type(tyre)))}.")
    return replace(tyre, **{k: np.asarray(getattr(tyre, k), float) * np.asarray(v, float) for k, v in factors.items()})


def _axle_force(tyre: Tyre, x, loads):
    """``g(x) = -(F_y(x, F_z,l) + F_y(x, F_z,r))``: the axle's force magnitude at slip magnitude ``x``."""
    return -(lateral_force(tyre, x, loads[0]) + lateral_force(tyre, x, loads[1]))


def _search_end(tyre: Tyre, loads, shape) -> np.ndarray:
    """Where the search for an axle's peak may stop: a Fiala axle slides fully beyond its wheels' critical angles."""
    if isinstance(tyre, FialaTyre):
        heavier = np.maximum(np.maximum(loads[0], loads[1]), 0.0)
        with np.errstate(all="ignore"):
            end = np.arctan(3 * np.asarray(tyre.umax, float) * heavier / np.asarray(tyre.calpha, float)) * 1.001
        return np.broadcast_to(np.minimum(np.nan_to_num(end, nan=SLIP_SEARCH), SLIP_SEARCH), shape) + 0.0
    return np.full(shape, SLIP_SEARCH)


def _peak(tyre: Tyre, loads, shape):
    """Slip magnitude and force of the axle's peak up to :func:`_search_end` (golden section, unimodal)."""
    stop = _search_end(tyre, loads, shape)
    lo, hi = np.zeros(shape), stop.copy()
    ratio = (np.sqrt(5.0) - 1) / 2
    x1, x2 = hi - ratio * (hi - lo), lo + ratio * (hi - lo)
    g1, g2 = _axle_force(tyre, x1, loads), _axle_force(tyre, x2, loads)
    for _ in range(PEAK_ITERATIONS):
        left = g1 >= g2  # the peak lies in [lo, x2]
        hi, lo = np.where(left, x2, hi), np.where(left, lo, x1)
        x2n, x1n = np.where(left, x1, lo + ratio * (hi - lo)), np.where(left, hi - ratio * (hi - lo), x2)
        g_new = _axle_force(tyre, np.where(left, x1n, x2n), loads)
        g2, g1 = np.where(left, g1, g_new), np.where(left, g_new, g2)
        x1, x2 = x1n, x2n
    x = (lo + hi) / 2
    # A force still rising at the end of the range (a linear tyre) peaks there.
    end = _axle_force(tyre, stop, loads)
    g = _axle_force(tyre, x, loads)
    x, g = np.where(end >= g, stop, x), np.maximum(end, g)
    return x, g


def _slip(tyre: Tyre, loads, need, x_peak):
    """Slip magnitude where the axle force equals ``need`` (``0 <= need <= peak``).

    Newton's method kept inside a bracket that every step shrinks (a step that
    would leave it bisects instead), so it converges on the rising branch
    below the peak; it stops when every step is below 1e-14 of the slip (or 1e-17 rad).
    """
    lo, hi = np.zeros(np.shape(need)), np.broadcast_to(np.array(x_peak, float), np.shape(need)) + 0.0
    x = (lo + hi) / 2
    for _ in range(ITERATIONS):
        g = _axle_force(tyre, x, loads) - need
        lo, hi = np.where(g < 0, x, lo), np.where(g < 0, hi, x)
        slope = _slope(tyre, x, loads)
        with np.errstate(all="ignore"):
            newton = x - g / slope
        inside = (slope > 0) & (newton >= lo) & (newton <= hi)
        new = np.where(inside, newton, (lo + hi) / 2)
        done = np.all(np.abs(new - x) <= 1e-14 * np.maximum(x, 1e-3))
        x = new
        if done:
            break
    return x


def _slope(tyre: Tyre, x, loads):
    """``dg/dx``: the axle's tangent cornering stiffness at slip magnitude ``x`` [N/rad] (positive below the peak)."""
    return -(lateral_force(tyre, x, loads[0], slope=True) + lateral_force(tyre, x, loads[1], slope=True))


@dataclass(frozen=True)
class Cornering:
    """Steady cornering results, arrays of the batch shape (variants, points), SI.

    ``status`` is ``"ok"``, ``"friction_limit"`` or ``"roll_divergent"``; where it is
    not ``"ok"`` the solved quantities are NaN here and ``None`` in :meth:`point`.
    ``limit_axle`` is ``"front"``/``"rear"`` where an axle cannot carry its share.
    A wheel load at or below zero means that wheel has lifted: the rigid-body
    transfer is reported as computed (negative), its tyre carries no force, and
    :meth:`point` lists it in ``lifted_wheels``.
    """

    V: np.ndarray
    radius: np.ndarray
    a_y: np.ndarray
    steer: np.ndarray
    beta: np.ndarray
    roll: np.ndarray
    slip_f: np.ndarray
    slip_r: np.ndarray
    loads: dict
    status: np.ndarray
    limit_axle: np.ndarray
    stable: np.ndarray
    capacity_f: np.ndarray
    capacity_r: np.ndarray

    @property
    def ok(self) -> np.ndarray:
        """Where a steady state was found."""
        return self.status == "ok"

    def point(self, index) -> dict:
        """One operating point in the command line's JSON form (angles in degrees, None where unsolved)."""
        ok = bool(self.ok[index])

        def num(value, scale=1.0):
            return float(value[index]) * scale if ok else None

        deg = 180 / np.pi
        return {
            "V": float(self.V[index]), "ay_g": float(self.a_y[index] / G), "status": str(self.status[index]),
            "limit_axle": None if self.limit_axle[index] == "" else str(self.limit_axle[index]),
            "stable": bool(self.stable[index]) if ok else None,
            "steer_deg": num(self.steer, deg), "beta_deg": num(self.beta, deg), "roll_deg": num(self.roll, deg),
            "slip_deg": {"front": num(self.slip_f, deg), "rear": num(self.slip_r, deg)},
            "loads_N": {w: float(v[index]) for w, v in self.loads.items()},
            "lifted_wheels": [w for w, v in self.loads.items() if v[index] <= 0],
        }


def roll_from_suspension(vehicle: Mapping[str, object], spring_front: float, spring_rear: float,
                         bar_front: float = 0.0, bar_rear: float = 0.0) -> dict[str, object]:
    """``vehicle`` with ``K_phi`` and ``roll_share_f`` from its springs and anti-roll bars.

    The one definition of an axle's roll stiffness and the front share
    (:mod:`symveh.elements.roll_stiffness`: ``(k_s + k_arb) t^2 / 2`` per axle, the
    rates at the wheels), so the cornering load transfer and the ride models'
    anti-roll bars agree.

    Parameters
    ----------
    vehicle : mapping
        The four_wheel parameters (its tracks ``track_f``, ``track_r`` are used).
    spring_front, spring_rear : float
        Suspension wheel rate at each front and each rear wheel [N/m].
    bar_front, bar_rear : float
        Anti-roll bar rate at the wheels [N/m] (0: no bar).
    """
    from symveh.elements.roll_stiffness import axle_roll_stiffness, front_roll_share

    front = axle_roll_stiffness(spring_front, vehicle["track_f"], bar_front)
    rear = axle_roll_stiffness(spring_rear, vehicle["track_r"], bar_rear)
    return {**vehicle, "K_phi": front + rear, "roll_share_f": front_roll_share(front, rear)}


def vehicle_geometry(p: Mapping[str, object]) -> FourWheelGeometry:
    """The load-transfer geometry of a parameter mapping (numbers or arrays)."""
    return FourWheelGeometry(p["m"], p["a"], p["b"], p["h_roll"], p["track_f"], p["track_r"], p["h_rf"], p["h_rr"],
                             p["K_phi"], p["roll_share_f"], G)


def _arrays(p: Mapping[str, object]) -> dict[str, np.ndarray]:
    missing = [n for n in VEHICLE if n not in p]
    if missing:
        raise SymvehError(f"the vehicle lacks parameter {missing[0]!r}; cornering needs the four_wheel model's "
                          f"parameters ({', '.join(VEHICLE)}).")
    return {n: np.asarray(p[n], float) for n in VEHICLE}


def _operating(vehicle, front, rear, V, radius):
    """Loads, roll and each axle's required force and peak at the operating points (broadcast)."""
    p = _arrays(vehicle)
    V, radius = np.asarray(V, float), np.asarray(radius, float)
    if np.any(~np.isfinite(V)) or np.any(V <= 0):
        raise SymvehError("cornering needs positive finite speeds; give V > 0.")
    if np.any(~np.isfinite(radius)) or np.any(radius == 0):
        raise SymvehError("cornering needs a finite nonzero radius; give e.g. --radius 50m.")
    shape = np.broadcast_shapes(V.shape, radius.shape, *(v.shape for v in p.values()),
                                *(np.shape(getattr(t, f.name)) for t in (front, rear) for f in fields(type(t))))
    V, radius = np.broadcast_to(V, shape), np.broadcast_to(radius, shape)
    p = {k: np.broadcast_to(v, shape) for k, v in p.items()}
    geo = vehicle_geometry(p)
    a_y = V**2 / radius
    arm = geo.roll_arm
    roll_margin = p["K_phi"] - p["m"] * G * arm
    divergent = roll_margin <= 0
    with np.errstate(all="ignore"):
        phi = np.where(divergent, 0.0, p["m"] * a_y * arm / np.where(divergent, 1.0, roll_margin))
        down = p["q_aero"] * V**2 / (p["a"] + p["b"])  # at the CG: shared like the weight
        w = geo.wheel_loads(a_y, phi, p["a_x"], down * p["b"], down * p["a"])
    loads = {k: np.broadcast_to(np.asarray(v, float), shape) + 0.0 for k, v in w.items()}
    l = p["a"] + p["b"]
    need_f, need_r = np.abs(p["m"] * a_y * p["b"] / l), np.abs(p["m"] * a_y * p["a"] / l)
    peak_f = _peak(front, (loads["fl"], loads["fr"]), shape)
    peak_r = _peak(rear, (loads["rl"], loads["rr"]), shape)
    with np.errstate(all="ignore"):
        ratio_f, ratio_r = need_f / peak_f[1], need_r / peak_r[1]
    over = (ratio_f > 1) | (ratio_r > 1)
    # The axle that is further beyond its capacity is the one that gives up first.
    limit = np.where(over, np.where(ratio_f >= ratio_r, "front", "rear"), "")
    status = np.where(divergent, "roll_divergent", np.where(over, "friction_limit", "ok"))
    return p, V, radius, a_y, phi, loads, (need_f, need_r), (peak_f, peak_r), status, limit


def solve_cornering(vehicle: Mapping[str, object], front: Tyre, rear: Tyre, V, radius) -> Cornering:
    """Steady cornering at speeds ``V`` [m/s] on radii ``radius`` [m] (broadcast with the vehicle's arrays).

    Parameters
    ----------
    vehicle : mapping
        SI values of :data:`VEHICLE` (the four_wheel model's parameters); arrays make a batch.
    front, rear : tyre element
        Each axle's tyre (both wheels alike); parameters may be arrays.
    V, radius : array_like
        Speed and turn radius (left turn positive radius; a negative radius turns right).

    Returns
    -------
    Cornering
    """
    p, V, radius, a_y, phi, loads, needs, peaks, status, limit = _operating(vehicle, front, rear, V, radius)
    ok = status == "ok"
    front_loads, rear_loads = (loads["fl"], loads["fr"]), (loads["rl"], loads["rr"])
    xf = _slip(front, front_loads, np.where(ok, needs[0], 0.0), peaks[0][0])
    xr = _slip(rear, rear_loads, np.where(ok, needs[1], 0.0), peaks[1][0])
    r, sign = V / radius, np.sign(a_y)
    alpha_f, alpha_r = -sign * xf, -sign * xr
    # Lateral-force compliance steer (steady state only): each axle's wheels steer toward the
    # outside of the turn by D times the axle's lateral force (signed, left positive).
    d_f, d_r = (np.broadcast_to(np.asarray(vehicle.get(k, 0.0), float), V.shape) for k in COMPLIANCE)
    force_f, force_r = sign * needs[0], sign * needs[1]
    beta = alpha_r + p["b"] * r / V + p["eps_r"] * phi - d_r * force_r
    steer = beta + p["a"] * r / V - alpha_f - p["eps_f"] * phi + d_f * force_f
    c_f, c_r = _slope(front, xf, front_loads), _slope(rear, xr, rear_loads)
    stable = _stable(p, V, c_f / (1 + c_f * d_f), c_r / (1 + c_r * d_r))  # the compliance in series
    nan = np.where(ok, 1.0, np.nan)
    return Cornering(V=V + 0.0, radius=radius + 0.0, a_y=a_y, steer=steer * nan, beta=beta * nan, roll=phi * nan,
                     slip_f=alpha_f * nan, slip_r=alpha_r * nan, loads=loads, status=status, limit_axle=limit,
                     stable=stable & ok, capacity_f=peaks[0][1], capacity_r=peaks[1][1])


def _stable(p, V, c_f, c_r) -> np.ndarray:
    """Stability of the (beta, r) linearization with tangent axle stiffnesses ``c_f``, ``c_r`` (positive)."""
    m, I_z, a, b = p["m"], p["I_z"], p["a"], p["b"]
    C_F, C_R = -c_f, -c_r  # RCVD signs
    A11, A12 = (C_F + C_R) / (m * V), (a * C_F - b * C_R) / (m * V**2) - 1
    A21, A22 = (a * C_F - b * C_R) / I_z, (a**2 * C_F + b**2 * C_R) / (I_z * V)
    return (A11 + A22 < 0) & (A11 * A22 - A12 * A21 > 0)


def constant_radius(vehicle: Mapping[str, object], front: Tyre, rear: Tyre, radius: float, ay_max: float,
                    points: int = 100) -> Cornering:
    """The constant-radius test: ``points`` lateral accelerations from ``ay_max/points`` to ``ay_max`` [m/s^2].

    Shapes: a vehicle (or tyre) parameter array of shape ``(n,)`` gives results ``(n, points)``.
    ``radius`` and ``ay_max`` may carry units (``"50 m"``, ``"0.9 g0"``, pint quantities).
    """
    radius, ay_max = value_to_si(radius, "m", "radius"), value_to_si(ay_max, "m/s**2", "ay_max")
    if not (np.isfinite(radius) and radius > 0):
        raise SymvehError(f"radius {radius:g} m is not positive; give a positive radius, e.g. --radius 50m.")
    if not (np.isfinite(ay_max) and ay_max > 0):
        raise SymvehError(f"--ay-max {ay_max:g} m/s^2 is not positive; give e.g. --ay-max 0.9g.")
    if points < 2:
        raise SymvehError(f"{points} operating points cannot give a slope; give at least 2.")
    a_y = np.linspace(ay_max / points, ay_max, points)
    batch = np.broadcast_shapes(*(np.shape(vehicle[n]) for n in VEHICLE if n in vehicle),
                                *(np.shape(getattr(t, f.name)) for t in (front, rear) for f in fields(type(t))))
    V = np.sqrt(a_y * radius).reshape((1,) * len(batch) + (points,))
    expand = {k: (np.asarray(v, float)[..., None] if np.ndim(v) else v) for k, v in vehicle.items()}
    tyres = [replace(t, **{f.name: np.asarray(getattr(t, f.name), float)[..., None] for f in fields(type(t))
                           if np.ndim(getattr(t, f.name))}) for t in (front, rear)]
    return solve_cornering(expand, tyres[0], tyres[1], V, radius)


@dataclass(frozen=True)
class Fit:
    """The stability factor fitted from constant-radius data."""

    K: float | None
    understeer_gradient_rad_per_g: float | None
    fit_range_g: tuple[float, float]
    points: int


def fit_stability_factor(result: Cornering, wheelbase: float, fit_range_g: tuple[float, float]) -> Fit:
    """Least-squares slope of steer angle against lateral acceleration over ``fit_range_g``, for one sweep.

    On a constant radius ``delta = l/R + K l a_y`` for the bicycle model, so the
    slope is ``K l`` (and ``K l g`` the understeer gradient in rad/g).
    """
    ay_g = result.a_y / G
    use = result.ok & (ay_g >= fit_range_g[0]) & (ay_g <= fit_range_g[1])
    if use.sum() < 2:
        return Fit(None, None, fit_range_g, int(use.sum()))
    slope = np.polyfit(result.a_y[use], result.steer[use], 1)[0]
    return Fit(float(slope / wheelbase), float(slope * G), fit_range_g, int(use.sum()))


def bicycle_stability_factor(vehicle: Mapping[str, object], front: Tyre, rear: Tyre) -> float:
    """K [s^2/m^2] of the 2-DOF model with each axle's cornering stiffness at its static wheel loads.

    An axle's compliance steer (:data:`COMPLIANCE`) is in series with its tyres.
    """
    p = {n: float(np.asarray(vehicle[n])) for n in ("m", "a", "b")}
    l = p["a"] + p["b"]
    static_f, static_r = p["m"] * G * p["b"] / (2 * l), p["m"] * G * p["a"] / (2 * l)
    c_f = 2 * float(sp.sympify(front.stiffness(sp.Float(static_f))))
    c_r = 2 * float(sp.sympify(rear.stiffness(sp.Float(static_r))))
    # Compliance steer in series with the tyres: 1/C_eff = 1/C + D (COMPLIANCE).
    d_f, d_r = (float(np.asarray(vehicle.get(k, 0.0))) for k in COMPLIANCE)
    c_f, c_r = c_f / (1 + c_f * d_f), c_r / (1 + c_r * d_r)
    # Gillespie: K = (W_f / C_f - W_r / C_r) / (g l), positive axle stiffnesses.
    return (p["m"] * G * p["b"] / l / c_f - p["m"] * G * p["a"] / l / c_r) / (G * l)


def friction_limit(vehicle: Mapping[str, object], front: Tyre, rear: Tyre, radius: float, ay_high: float = 3 * G,
                   iterations: int = 50) -> tuple[np.ndarray, np.ndarray]:
    """The lateral acceleration [m/s^2] at which the first axle saturates on ``radius``, and which axle.

    Bisection on ``a_y`` in ``(0, ay_high]``; a vehicle still in grip at
    ``ay_high`` gets ``inf`` and axle ``""``.
    """
    lo = np.zeros(np.broadcast_shapes(*(np.shape(vehicle[n]) for n in VEHICLE)))
    hi = np.full(lo.shape, float(ay_high))

    def state(ay):
        status, limit = _operating(vehicle, front, rear, np.sqrt(ay * radius), radius)[-2:]
        return status == "ok", limit

    never = state(hi)[0]
    for _ in range(iterations):
        mid = (lo + hi) / 2
        ok = state(mid)[0]
        lo, hi = np.where(ok, mid, lo), np.where(ok, hi, mid)
    return np.where(never, np.inf, hi), np.where(never, "", state(hi)[1])


__all__ = ["ITERATIONS", "SLIP_SEARCH", "VEHICLE", "Cornering", "Fit", "bicycle_stability_factor",
           "constant_radius", "fit_stability_factor", "friction_limit", "lateral_force", "scaled",
           "solve_cornering", "vehicle_geometry"]


@dataclass(frozen=True)
class CorneringTest:
    """One vehicle's constant-radius test with its summary (the command line's JSON object)."""

    result: Cornering
    fit: Fit
    K_bicycle: float
    ay_limit: float
    limit_axle: str
    radius: float
    wheelbase: float

    def to_json(self) -> dict:
        """The JSON contract: K, understeer gradient, fit range, limit, bicycle K, radius, points."""
        return {
            "K": self.fit.K, "understeer_gradient_rad_per_g": self.fit.understeer_gradient_rad_per_g,
            "fit_range_g": list(self.fit.fit_range_g), "fit_points": self.fit.points,
            "ay_limit_g": None if not np.isfinite(self.ay_limit) else self.ay_limit / G,
            "limit_axle": self.limit_axle or None, "K_bicycle": self.K_bicycle, "radius": self.radius,
            "points": [self.result.point(i) for i in range(self.result.V.shape[-1])],
        }


def _pick(tree, i: int):
    """Entry ``i`` of the leading (variant) axis of every array that has one."""
    return {k: (np.asarray(v)[i] if np.ndim(v) else v) for k, v in tree.items()}


def cornering_tests(vehicle: Mapping[str, object], front: Tyre, rear: Tyre, radius: float, ay_max: float,
                    points: int = 100, fit_range_g: tuple[float, float] = (0.0, 0.3),
                    variants: int | None = None) -> list[CorneringTest]:
    """The constant-radius test of each vehicle variant, solved as one batch, and its summary.

    Parameters
    ----------
    vehicle, front, rear :
        As :func:`solve_cornering`; arrays of shape ``(variants,)`` make a batch.
    radius, ay_max : float, str or pint.Quantity
        Radius [m] and the highest lateral acceleration [m/s^2], or with units
        (``"50 m"``, ``"0.9 g0"``, ``Q_(0.9, "g0")``).
    points : int
        Operating points, evenly spaced in lateral acceleration.
    fit_range_g : (float, float)
        Lateral accelerations [g] the stability factor is fitted over.
    variants : int, optional
        The batch size (None: one vehicle).

    Returns
    -------
    list of CorneringTest
    """
    radius = value_to_si(radius, "m", "radius")
    res = constant_radius(vehicle, front, rear, radius, ay_max, points)
    limit, axle = friction_limit(vehicle, front, rear, radius)
    tests = []
    for i in range(variants or 1):
        if variants is None:
            one, veh, fr, re, lim, ax = res, vehicle, front, rear, float(limit), str(axle)
        else:
            one = Cornering(**{f.name: (_pick(getattr(res, f.name), i) if f.name == "loads" else
                                        np.broadcast_to(getattr(res, f.name), res.status.shape)[i])
                               for f in fields(Cornering)})
            veh = _pick(vehicle, i)
            fr, re = (replace(t, **{f.name: float(np.broadcast_to(getattr(t, f.name), (variants,))[i])
                                    for f in fields(type(t))}) for t in (front, rear))
            lim, ax = float(np.broadcast_to(limit, (variants,))[i]), str(np.broadcast_to(axle, (variants,))[i])
        wheelbase = float(np.asarray(veh["a"]) + np.asarray(veh["b"]))
        tests.append(CorneringTest(one, fit_stability_factor(one, wheelbase, fit_range_g),
                                   bicycle_stability_factor(veh, fr, re), lim, ax, float(radius), wheelbase))
    return tests


__all__ += ["CorneringTest", "cornering_tests"]
