"""Controllers as data: which terms they have, their gains and what they add to a model.

A controller knows nothing of a plant until :func:`symveh.control.loop.close_loop`
attaches it by signal names.  It then returns a :class:`Law`: the gains as new
parameters, the internal states it needs (an integrator, a derivative filter),
their first-order equations and the control signal as an expression of the
plant's coordinates, rates, inputs and those states.

Sign convention: every law is negative feedback of what it measures,
``u = -C(s) y`` for the PID, ``u = -K x`` for state feedback, so positive gains
push the measured signal back towards zero when ``u`` increases it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import sympy as sp

from symveh.errors import SymvehError
from symveh.model import FirstOrderEquation, Param, Signal, dynamicsymbols, t

#: PID terms and the name of the gain of each.
PID_GAINS = {"P": "Kp", "I": "Ki", "D": "Kd"}


@dataclass(frozen=True)
class Law:
    """What a controller adds to a plant.

    Attributes
    ----------
    params : tuple of Param
        The gains (and the filter time constant), with the given values as defaults.
    states : tuple of Signal
        Internal states of the controller.
    equations : tuple of FirstOrderEquation
        One first-order equation per state.
    control : sympy.Expr
        The control signal in the plant's signals and the controller's states.
    description : str
        One line, ``"PID u = -(Kp y + Ki int y + Kd s/(Tf s + 1) y) on Y1"`` (``"P u = -(Kp y) on Y1
        (Ki = 0, Kd = 0: no such term)"`` for a P controller given zero Ki and Kd).
    """

    params: tuple[Param, ...]
    states: tuple[Signal, ...]
    equations: tuple[FirstOrderEquation, ...]
    control: sp.Expr
    description: str


def _number(name: str, value: Any) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise SymvehError(f"gain {name} = {value!r} is not a number; give its SI value.") from None
    if not math.isfinite(number):
        raise SymvehError(f"gain {name} = {value!r} is not a finite number; give a finite SI value.")
    return number


def _gain(name: str, value: float, unit: str, description: str, constraint: str = "real") -> tuple[Param, sp.Symbol]:
    assumptions = {"positive": {"positive": True}, "nonnegative": {"nonnegative": True}}.get(constraint, {"real": True})
    symbol = sp.Symbol(name, **assumptions)
    return Param(symbol, description, unit, value, constraint), symbol


@dataclass(frozen=True)
class PID:
    """Parallel PID with a filtered derivative, ``C(s) = Kp + Ki/s + Kd s/(Tf s + 1)``, ``u = -C(s) y``.

    Give only the terms the controller has: ``PID(Kp=..., Kd=...)`` is a PD
    controller (no integrator state).  A gain given as 0 is a term the
    controller does not have: ``PID(Kp=1e5, Ki=0, Kd=0)`` is a P controller, with
    no integrator state and no derivative filter state (a zero-gain integrator
    would only add a pole at 0 that no signal sees).  ``Tf`` is the derivative
    filter's time constant [s]; ``Tf=None`` (the default without a D term) or
    ``0`` takes the ideal derivative ``Kd s``, which feeds back the measured
    signal's rate.

    Parameters
    ----------
    Kp, Ki, Kd : float, optional
        Gains in SI (``Kp`` in units of the control per unit of the measured
        signal, ``Ki`` per unit and second, ``Kd`` per unit per second).
    Tf : float, optional
        Derivative filter time constant [s], positive, or 0 / None for none.

    Examples
    --------
    >>> PID(Kp=832100.0, Ki=624075.0, Kd=208025.0, Tf=1e-3).terms
    ('P', 'I', 'D')
    >>> PID(Kp=1e5, Ki=0, Kd=0).terms, PID(Kp=1e5, Ki=0, Kd=0).zero_terms
    (('P',), ('I', 'D'))
    """

    Kp: float | None = None
    Ki: float | None = None
    Kd: float | None = None
    Tf: float | None = None
    kind: str = field(default="pid", init=False)

    def __post_init__(self) -> None:
        for name in ("Kp", "Ki", "Kd", "Tf"):
            value = getattr(self, name)
            if value is not None:
                object.__setattr__(self, name, _number(name, value))
        if not self.terms and not self.zero_terms:
            raise SymvehError("a PID controller needs at least one of Kp, Ki, Kd; give its gains (Kp=..., ...).")
        if self.Tf is not None and self.Tf < 0:
            raise SymvehError(f"the derivative filter time constant Tf = {self.Tf:g} s is negative; give Tf > 0 "
                              "(or 0 for an ideal derivative).")
        if self.Tf and self.Kd is None:
            raise SymvehError("a derivative filter time constant Tf was given for a controller without a D term; "
                              "give Kd too, or drop Tf.")

    @property
    def terms(self) -> tuple[str, ...]:
        """The terms present (gain given and nonzero), in the order P, I, D."""
        return tuple(term for term, name in PID_GAINS.items() if getattr(self, name))

    @property
    def zero_terms(self) -> tuple[str, ...]:
        """The terms whose gain was given as 0: absent from the law, no state, no parameter."""
        return tuple(term for term, name in PID_GAINS.items() if getattr(self, name) == 0)

    @property
    def shape(self) -> str:
        """The controller's shape from its terms: ``"P"``, ``"PD"``, ``"PI"``, ``"PID"``, ... (``"0"``: no term)."""
        return "".join(self.terms) or "0"

    @property
    def gains(self) -> dict[str, float]:
        """The gains of the terms present (and ``Tf`` when the derivative is filtered), SI."""
        out = {PID_GAINS[term]: getattr(self, PID_GAINS[term]) for term in self.terms}
        if self.filtered:
            out["Tf"] = self.Tf
        return out

    @property
    def filtered(self) -> bool:
        """True when the derivative goes through the first-order filter (``Tf > 0``)."""
        return bool(self.Kd) and bool(self.Tf)

    def law(self, measured: str, y: sp.Expr, y_unit: str, u_unit: str) -> Law:
        """The PID law on the measured signal ``y`` (an expression of the plant's signals)."""
        params, states, equations, terms = [], [], [], []
        if self.Kp:
            p, Kp = _gain("Kp", self.Kp, f"({u_unit})/({y_unit})", "proportional gain")
            params.append(p)
            terms.append(Kp * y)
        if self.Ki:
            p, Ki = _gain("Ki", self.Ki, f"({u_unit})/(({y_unit})*s)", "integral gain")
            params.append(p)
            xi = dynamicsymbols(f"{measured}_int")
            states.append(Signal(xi, f"time integral of {measured}", f"({y_unit})*s"))
            equations.append(FirstOrderEquation(xi, xi.diff(t), y, "PID integrator"))
            terms.append(Ki * xi)
        if self.Kd:
            p, Kd = _gain("Kd", self.Kd, f"({u_unit})*s/({y_unit})", "derivative gain")
            params.append(p)
            if self.filtered:
                pf, Tf = _gain("Tf", self.Tf, "s", "derivative filter time constant", "positive")
                params.append(pf)
                xf = dynamicsymbols(f"{measured}_filt")
                states.append(Signal(xf, f"{measured} through the first-order lag 1/(Tf s + 1)", y_unit))
                equations.append(FirstOrderEquation(xf, Tf * xf.diff(t), y - xf, "PID derivative filter"))
                terms.append(Kd * (y - xf) / Tf)          # Kd s/(Tf s + 1) y
            else:
                terms.append(Kd * y.diff(t))
        text = " + ".join({"P": "Kp y", "I": "Ki int y", "D": "Kd s/(Tf s + 1) y" if self.filtered else "Kd y'"}[k]
                          for k in self.terms) or "0"
        zero = f" ({', '.join(PID_GAINS[k] + ' = 0' for k in self.zero_terms)}: no such term)" if self.zero_terms else ""
        return Law(tuple(params), tuple(states), tuple(equations), -sp.Add(*terms),
                   f"{self.shape} u = -({text}) on {measured}{zero}")


@dataclass(frozen=True)
class StateFeedback:
    """State feedback ``u = -K x`` on the plant's state-space states.

    Parameters
    ----------
    gains : mapping of str to float
        One gain per state of the plant's state space (``symveh.derive(plant).state_space.states``),
        SI; a state left out has gain 0 and no parameter.
    name : str, default "K"
        Prefix of the gain parameters (``K_X1``, ``K_p_X2``, ...).
    """

    gains: dict[str, float]
    name: str = "K"
    kind: str = field(default="state_feedback", init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "gains", {str(k): _number(f"{self.name}[{k}]", v) for k, v in dict(self.gains).items()})
        if not self.gains:
            raise SymvehError("state feedback needs at least one gain; give gains={'state': value, ...}.")

    def law(self, states: dict[str, tuple[sp.Expr, str]], u_unit: str) -> Law:
        """The law ``u = -sum K_i x_i``; ``states`` maps each state name to its expression and unit."""
        unknown = [k for k in self.gains if k not in states]
        if unknown:
            raise SymvehError(f"state feedback names state {unknown[0]!r}, which the plant does not have; "
                              f"its states: {', '.join(states)}.")
        params, terms = [], []
        for name, value in self.gains.items():
            expr, unit = states[name]
            p, K = _gain(f"{self.name}_{name}", value, f"({u_unit})/({unit})", f"state feedback gain on {name}")
            params.append(p)
            terms.append(K * expr)
        return Law(tuple(params), (), (), -sp.Add(*terms), f"state feedback u = -K x on {', '.join(self.gains)}")


@dataclass(frozen=True)
class Skyhook:
    """Ideal skyhook or groundhook: the actuator's force on one coordinate is a damper to the fixed sky.

    The force the actuator puts on ``coordinate`` is ``-c v`` with ``v`` that
    coordinate's absolute velocity; the control signal follows from how the
    actuator enters that coordinate's equation (``U`` pushes the body up and the
    axle down: skyhook on the body is ``U = -c X1'``, groundhook on the axle
    ``U = +c X2'``).  An actuator between two masses puts the reaction on the
    other one.

    Parameters
    ----------
    coordinate : str
        The body (skyhook) or the wheel (groundhook) coordinate.
    c : float
        The hook's damping rate, SI (N s/m for a heave coordinate).
    name : str, default "c_sky"
        Name of the gain parameter (``c_gnd`` for a groundhook).
    """

    coordinate: str
    c: float
    name: str = "c_sky"
    kind: str = field(default="skyhook", init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "c", _number(self.name, self.c))

    def law(self, velocity: sp.Expr, authority: sp.Expr, unit: str) -> Law:
        """The law ``u = -c v / b``, ``b`` the actuator's coefficient in the coordinate's equation."""
        p, c = _gain(self.name, self.c, unit, f"hook damping rate on {self.coordinate}")
        return Law((p,), (), (), -c * velocity / authority, f"hook damper {self.name} on {self.coordinate}'")


@dataclass(frozen=True)
class SemiActiveSkyhook:
    """Skyhook through a semi-active damper: the skyhook force where the damper can give it, clipped.

    The actuator is taken as a damper of variable rate ``c_min <= c <= c_max`` on its own
    stroke (``x' = sum_i b_i q_i'``, ``b_i`` the actuated input's coefficient in each
    coordinate's equation, so that it does the work ``u x'``).  It can only dissipate:
    ``u x' <= 0``.  The desired force is the ideal skyhook's, ``u_d = -c_sky v / b``
    (see :class:`Skyhook`); the law is ``u = u_d`` where ``-c_max x'^2 < u_d x' < -c_min x'^2``,
    ``u = -c_min x'`` where the desired force is not dissipative or too small, and
    ``u = -c_max x'`` where it needs more than ``c_max`` (continuous clipping).  At rest it
    is the passive damper ``c_min``.

    Parameters
    ----------
    coordinate : str
        The body coordinate.
    c_sky : float
        The skyhook rate [N s/m].
    c_min, c_max : float
        The damper's least and greatest rates [N s/m], ``0 <= c_min < c_max``.
    """

    coordinate: str
    c_sky: float
    c_min: float
    c_max: float
    kind: str = field(default="semi_active", init=False)

    def __post_init__(self) -> None:
        for name in ("c_sky", "c_min", "c_max"):
            object.__setattr__(self, name, _number(name, getattr(self, name)))
        if not 0 <= self.c_min < self.c_max:
            raise SymvehError(f"a semi-active damper needs 0 <= c_min < c_max; got c_min = {self.c_min:g}, "
                              f"c_max = {self.c_max:g}.")

    def law(self, velocity: sp.Expr, authority: sp.Expr, stroke_rate: sp.Expr, unit: str) -> Law:
        """The clipped law on the body's ``velocity`` and the actuator's ``stroke_rate``."""
        p_sky, c_sky = _gain("c_sky", self.c_sky, unit, f"skyhook rate on {self.coordinate}")
        p_min, c_min = _gain("c_min", self.c_min, unit, "least damper rate", "nonnegative")
        p_max, c_max = _gain("c_max", self.c_max, unit, "greatest damper rate", "nonnegative")
        desired = -c_sky * velocity / authority
        v = stroke_rate
        u = sp.Piecewise((-c_min * v, desired * v >= -c_min * v**2), (-c_max * v, desired * v <= -c_max * v**2),
                         (desired, True))
        return Law((p_sky, p_min, p_max), (), (), u, f"semi-active skyhook on {self.coordinate}' (clipped)")


def groundhook(coordinate: str, c: float) -> Skyhook:
    """A groundhook on the wheel ``coordinate``: a :class:`Skyhook` whose gain is named ``c_gnd``."""
    return Skyhook(coordinate, c, name="c_gnd")
