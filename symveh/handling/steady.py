"""Steady-state handling: responses, stability factor K, understeer gradient, speeds.

Steady state is ``A x + B u = 0`` of the two-state model, solved symbolically
once; every number is that closed form evaluated at a parameter set.  The
stability factor is derived from the curvature response
``(1/R)/delta = (1/l) / (1 + K V^2)`` and compared with two textbook forms:

- weights and stiffnesses (Gillespie): ``K = (W_f/C_f - W_r/C_r) / (g l)``
  with positive stiffnesses ``C_f = -C_F``, ``W_f = m g b / l``;
- derivatives (RCVD): ``K = -m N_beta / (l (Y_beta N_delta - N_beta Y_delta))``.

At and beyond a critical speed (``K < 0``, ``1 + K V^2 <= 0``) results say the
vehicle is unstable; at the critical speed itself the steady gains are unbounded
and reported as ``None``, never as a division by zero.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import sympy as sp

from symveh.analysis import budget
from symveh.errors import SymvehError
from symveh.handling.conventions import CONVENTIONS, check_convention, handling_parameters
from symveh.handling.derivatives import DERIVATIVES, HandlingModel, handling_model
from symveh.model import Model
from symveh.units import value_to_si

#: Standard gravity [m/s^2], for the understeer gradient in rad/g.
G = 9.80665

#: No vehicle speed reaches it [m/s].
SPEED_OF_LIGHT = 299_792_458.0

#: |1 + K V^2| below this counts as the critical speed itself.
CRITICAL_TOLERANCE = 1e-9


@dataclass(frozen=True)
class SteadyForms:
    """The symbolic steady-state results of a handling model.

    Attributes
    ----------
    gains : dict
        ``(state_or_quantity, input) -> expression``: ``beta``, ``r``,
        ``curvature`` and ``a_y`` per unit ``delta``, ``F_y`` and ``M_z``.
    K : sympy.Expr
        Stability factor from the curvature response.
    K_weights, K_derivatives : sympy.Expr
        The two textbook forms.
    neutral_steer_point : sympy.Expr
        Distance of the neutral steer point ahead of the CG, ``N_beta / Y_beta``.
    """

    gains: dict
    K: sp.Expr
    K_weights: sp.Expr
    K_derivatives: sp.Expr
    neutral_steer_point: sp.Expr
    wheelbase: sp.Expr


@lru_cache(maxsize=8)
def steady_forms(model: Model) -> SteadyForms:
    """Solve the steady state symbolically and derive K (cached)."""
    h: HandlingModel = handling_model(model)
    # Everything from the declared roles: the speed, the axles' positions and stiffnesses, the steer input.
    front, rear = model.roles.front_and_rear()
    V, m, a, b = model.roles.speed, h.mass, front.x, -rear.x
    C_F, C_R = front.cornering_stiffness, rear.cornering_stiffness
    steer = model.roles.steer
    l = a + b
    x_ss = (-h.A.LUsolve(h.B)).applyfunc(sp.factor)
    gains = {}
    for j, u in enumerate(model.inputs):
        beta, r = x_ss[0, j], x_ss[1, j]
        gains[("beta", u.name)] = beta
        gains[("r", u.name)] = r
        gains[("curvature", u.name)] = sp.factor(r / V)
        gains[("a_y", u.name)] = sp.factor(V * r)
    K = sp.factor(sp.cancel(((V / l) / gains[("r", steer)] - 1) / V**2))
    Cf, Cr = -C_F, -C_R
    W_f, W_r = m * G * b / l, m * G * a / l
    K_weights = (W_f / Cf - W_r / Cr) / (G * l)
    dv = h.derivatives
    K_derivatives = -m * dv["N_beta"] / (l * (dv["Y_beta"] * dv["N_delta"] - dv["N_beta"] * dv["Y_delta"]))
    return SteadyForms(gains, K, K_weights, K_derivatives, sp.factor(dv["N_beta"] / dv["Y_beta"]), l)


def _evaluate(expr: sp.Expr, model: Model, values: Mapping[str, float]) -> float | None:
    """Evaluate at a parameter set; a non-finite result (a pole) comes back as None."""
    subs = {p.symbol: values[p.name] for p in model.params}
    with np.errstate(all="ignore"):
        try:
            value = complex(expr.xreplace(subs).evalf())
        except (ZeroDivisionError, TypeError):
            return None
    if not (math.isfinite(value.real) and abs(value.imag) < 1e-12 * max(1.0, abs(value.real))):
        return None
    return value.real


@dataclass(frozen=True)
class SteadyState:
    """Steady-state handling results at one speed (SI throughout).

    ``stable`` is False from the critical speed on; at the critical speed the
    steady gains are None (unbounded).  ``convention`` is the sign convention
    the inputs were given in.
    """

    V: float
    convention: str
    derivatives: dict
    K: float
    understeer_gradient_rad_per_g: float
    understeer_gradient_deg_per_g: float
    r_per_delta: float | None
    beta_per_delta: float | None
    curvature_per_delta: float | None
    ay_per_delta: float | None
    r_per_side_force: float | None
    beta_per_side_force: float | None
    r_per_yaw_moment: float | None
    beta_per_yaw_moment: float | None
    stable: bool
    eigenvalues: list | None
    note: str

    def to_json(self) -> dict:
        """The command line's JSON contract for one speed."""
        data = dict(self.__dict__)
        data["eigenvalues"] = None if self.eigenvalues is None else [[e.real, e.imag] for e in self.eigenvalues]
        return data


@dataclass(frozen=True)
class SteadySweep:
    """Steady-state results over speeds, with the speed that characterizes the vehicle.

    ``characteristic_speed`` (K > 0) or ``critical_speed`` (K < 0), in m/s;
    the other is None; both None for neutral steer (K = 0).
    """

    model: str
    convention: str
    convention_meaning: str
    parameters: dict
    K: float
    K_weights: float
    K_derivatives: float
    understeer_gradient_rad_per_g: float
    understeer_gradient_deg_per_g: float
    neutral_steer_point_m: float
    static_margin: float
    characteristic_speed: float | None
    critical_speed: float | None
    results: list[SteadyState]

    def to_json(self) -> dict:
        """The command line's JSON contract."""
        data = dict(self.__dict__)
        data["results"] = [r.to_json() for r in self.results]
        if self.characteristic_speed is None:
            data.pop("characteristic_speed")
        if self.critical_speed is None:
            data.pop("critical_speed")
        return data


def steady_state(
    model: Model,
    speeds: Sequence[float] | float,
    overrides: Mapping[str, float | str] | None = None,
    convention: str = "derivative",
) -> SteadySweep:
    """Steady-state handling at each speed.

    Parameters
    ----------
    model : Model
        The bicycle model (``load_model("bicycle")``).
    speeds : float, str, pint.Quantity or a sequence of them
        Forward speeds in m/s, or with a unit (``"60 mph"``, ``Q_([0, 50, 100], "km/h")``);
        0 is allowed: the kinematic limit.
    overrides : mapping, optional
        Parameter values (strings may carry units).
    convention : {"derivative", "positive"}
        Sign convention of the cornering stiffnesses in ``overrides``.

    Returns
    -------
    SteadySweep
    """
    check_convention(convention)
    forms = steady_forms(model)
    h = handling_model(model)
    speed = model.roles.speed.name
    steer = model.roles.steer
    base = handling_parameters(model, {k: v for k, v in (overrides or {}).items() if k != speed}, convention)
    K = _evaluate(forms.K, model, base)
    l = _evaluate(forms.wheelbase, model, base)
    nsp = _evaluate(forms.neutral_steer_point, model, base)
    ug = K * l * G
    results = []
    speeds = np.atleast_1d(value_to_si(speeds, "m/s", "speed"))
    # Each speed builds a result object of a few kB: bound their count before the loop.
    budget.check_memory(f"{speeds.size:,} speeds", 512.0 * speeds.size, "give fewer speeds (a larger step), or "
                        "split the range into several runs")
    for V in speeds:
        if not np.isfinite(V):
            raise SymvehError(f"speed {V:g} m/s is not a finite number; give finite speeds of 0 or more.")
        if V < 0:
            raise SymvehError(f"speed {V:g} m/s is negative; give speeds of 0 or more.")
        if V >= SPEED_OF_LIGHT:  # also keeps K V^2 and the derivatives' 1/V inside the float range
            raise SymvehError(f"speed {V:g} m/s is not a vehicle speed (the speed of light is 2.998e8 m/s); "
                              "give a physical speed.")
        values = {**base, speed: float(V)}
        margin = 1 + K * V**2
        critical = abs(margin) < CRITICAL_TOLERANCE
        if V == 0:
            eig, stable, note = None, True, "V = 0: kinematic steering only; derivatives with 1/V are undefined"
        else:
            A = np.array([[_evaluate(e, model, values) for e in row] for row in h.A.tolist()], dtype=float)
            eig = np.linalg.eigvals(A).tolist()
            # At the critical speed one eigenvalue is zero: marginal, so not stable.
            stable = bool(not critical and margin > 0 and all(e.real < 0 for e in eig))
            note = "critical speed: steady-state gains unbounded" if critical else ("" if stable else "unstable: beyond the critical speed")

        def gain(quantity, inp, values=values, critical=critical):
            return None if critical else _evaluate(forms.gains[(quantity, inp)], model, values)

        side, moment = model.roles.handling.side_force, model.roles.handling.yaw_moment
        results.append(SteadyState(
            V=float(V), convention=convention,
            derivatives={k: _evaluate(e, model, values) for k, e in h.derivatives.items()},
            K=K, understeer_gradient_rad_per_g=ug, understeer_gradient_deg_per_g=math.degrees(ug),
            r_per_delta=gain("r", steer), beta_per_delta=gain("beta", steer),
            curvature_per_delta=gain("curvature", steer), ay_per_delta=gain("a_y", steer),
            r_per_side_force=gain("r", side) if side else None,
            beta_per_side_force=gain("beta", side) if side else None,
            r_per_yaw_moment=gain("r", moment) if moment else None,
            beta_per_yaw_moment=gain("beta", moment) if moment else None,
            stable=stable, eigenvalues=eig, note=note,
        ))
    return SteadySweep(
        model=model.name, convention=convention, convention_meaning=CONVENTIONS[convention],
        parameters={k: v for k, v in base.items() if k != speed},
        K=K, K_weights=_evaluate(forms.K_weights, model, base), K_derivatives=_evaluate(forms.K_derivatives, model, base),
        understeer_gradient_rad_per_g=ug, understeer_gradient_deg_per_g=math.degrees(ug),
        neutral_steer_point_m=nsp + 0.0, static_margin=-nsp / l + 0.0,
        characteristic_speed=math.sqrt(1 / K) if K > 0 else None,
        critical_speed=math.sqrt(-1 / K) if K < 0 else None,
        results=results,
    )


__all__ = ["DERIVATIVES", "SteadyForms", "SteadyState", "SteadySweep", "steady_forms", "steady_state"]
