"""Equations of motion from the Newton form and the Lagrange form, and their agreement.

Both give ``M(q) q'' = f(q, q', u, u')``.  The Newton form is the model's
free-body equations as written; the Lagrange form comes from T, V, the Rayleigh
function D and the generalized forces through
:class:`sympy.physics.mechanics.LagrangesMethod`.

Internal states ``w`` (a Maxwell damper's displacement, an actuator lag) enter
both forms as functions of time in the forces, ``f(q, q', w, u, u')``; their
first-order equations ``E(.) w' = g(q, q', w, u, u')`` are common to both forms
(:func:`first_order_equations`).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property, lru_cache
from typing import TYPE_CHECKING

import numpy as np
import sympy as sp

from symveh.errors import SymvehError
from symveh.model import Model, t
from symveh.replace import xreplace
from symveh.symbols import PlainSymbols
from symveh.transfer_policy import tf_policy
from symveh.value_agreement import POINTS, Decision, compare_values, random_points

if TYPE_CHECKING:
    from sympy.physics.mechanics import LagrangesMethod


@dataclass(frozen=True)
class EquationsOfMotion:
    """``M(q) q'' = f(q, q', u, u')`` in dynamic-symbol form.

    Attributes
    ----------
    method : str
        ``"Newton"`` or ``"Lagrange"``.
    residuals : sympy.Matrix
        One expression per coordinate, zero along every motion (``M q'' - f``).
    mass_matrix : sympy.Matrix
        ``M(q)``.
    forcing : sympy.Matrix
        ``f(q, q', u, u')``.
    """

    method: str
    residuals: sp.Matrix
    mass_matrix: sp.Matrix
    forcing: sp.Matrix


def _split(method: str, residuals: sp.Matrix, model: Model) -> EquationsOfMotion:
    qdd = [q.function.diff(t, 2) for q in model.coordinates]
    mass = residuals.jacobian(qdd)
    forcing = (mass * sp.Matrix(qdd) - residuals).applyfunc(sp.expand)
    return EquationsOfMotion(method, residuals, mass, forcing)


@dataclass(frozen=True)
class FirstOrderEquations:
    """``E w' = g(q, q', w, u, u')``: the internal states' equations, in dynamic-symbol form.

    Attributes
    ----------
    residuals : sympy.Matrix
        One expression per state, zero along every motion (``E w' - g``).
    rate_matrix : sympy.Matrix
        ``E``, the Jacobian of the residuals in the states' rates.
    forcing : sympy.Matrix
        ``g``.
    """

    residuals: sp.Matrix
    rate_matrix: sp.Matrix
    forcing: sp.Matrix


def first_order_equations(model: Model) -> FirstOrderEquations:
    """The model's first-order equations, one per internal state, in declared order (empty without states)."""
    residuals = sp.Matrix([sp.expand(eq.residual) for eq in model.first_order]) if model.first_order else sp.zeros(0, 1)
    wd = [w.function.diff(t) for w in model.states]
    rate = residuals.jacobian(wd) if wd else sp.zeros(0, 0)
    forcing = (rate * sp.Matrix(wd) - residuals).applyfunc(sp.expand) if wd else sp.zeros(0, 1)
    return FirstOrderEquations(residuals, rate, forcing)


def newton_equations(model: Model) -> EquationsOfMotion:
    """The model's free-body equations, one per coordinate, in declared order."""
    residuals = sp.Matrix([sp.expand(eq.residual) for eq in model.newton])
    return _split("Newton", residuals, model)


def lagrange_equations(model: Model) -> EquationsOfMotion:
    """Lagrange's equations from T, V, D and the generalized forces.

    Rayleigh dissipation and generalized forces enter
    :class:`~sympy.physics.mechanics.LagrangesMethod` as forces on one
    auxiliary point per coordinate whose velocity is that coordinate's rate, so
    the force's partial-velocity projection is exactly ``Q_i - dD/dq_i'``.
    """
    method = lagranges_method(model)
    residuals = method.form_lagranges_equations().applyfunc(sp.expand)
    return _split("Lagrange", residuals, model)


def lagranges_method(model: Model, replace: dict | None = None) -> LagrangesMethod:
    """The model's :class:`~sympy.physics.mechanics.LagrangesMethod` (see :func:`lagrange_equations`).

    ``replace`` is applied to each force first (e.g. input rates written as
    dynamic symbols of their own, which sympy's linearizer needs).
    """
    # Imported here, the one place derivation needs it: numeric work never pays its import (about a second).
    from sympy.physics.mechanics import LagrangesMethod, Point, ReferenceFrame

    frame = ReferenceFrame("N")
    coords = [q.function for q in model.coordinates]
    forces = []
    for q, generalized in zip(coords, model.generalized_forces):
        point = Point(f"P_{q.func.__name__}")
        point.set_vel(frame, q.diff(t) * frame.x)
        force = (generalized - sp.diff(model.dissipation, q.diff(t))).xreplace(replace or {})
        if force != 0:
            forces.append((point, force * frame.x))
    return LagrangesMethod(model.kinetic - model.potential, coords, forcelist=forces or None, frame=frame)


@dataclass(frozen=True)
class Disagreement:
    """Where one coordinate's Newton and Lagrange equations differ."""

    coordinate: str
    difference: sp.Expr

    def describe(self) -> str:
        """One line naming the equation and the differing terms."""
        terms = sp.Add.make_args(self.difference)
        shown = " ; ".join(str(term) for term in terms[:6])
        more = f" (and {len(terms) - 6} more)" if len(terms) > 6 else ""
        return (
            f"equation of {self.coordinate}: Newton minus Lagrange leaves {len(terms)} term(s): "
            f"{shown}{more}"
        )


#: What :attr:`Agreement.status` can be.
AGREE, DISAGREE, NEWTON_ONLY = "agree", "disagree", "newton only"


@dataclass(frozen=True)
class Agreement:
    """Result of comparing the Newton and Lagrange forms coordinate by coordinate.

    Attributes
    ----------
    disagreements : tuple of Disagreement
        One per coordinate whose two equations differ.
    lagrange_declared : bool
        False for a model that declares only its Newton equations (no T, V, D
        or generalized force), which leaves nothing to compare.
    how : str
        How it was decided: ``"identical after expansion"``, or the value comparison's
        account (:meth:`symveh.value_agreement.Decision.how`) for the equations whose
        expanded difference is not zero.
    """

    disagreements: tuple[Disagreement, ...]
    lagrange_declared: bool = True
    how: str = "identical after expansion"

    @property
    def agree(self) -> bool:
        """True when a Lagrange form is declared and every coordinate's two equations are identical."""
        return self.lagrange_declared and not self.disagreements

    @property
    def status(self) -> str:
        """``"agree"``, ``"disagree"`` or ``"newton only"``."""
        if not self.lagrange_declared:
            return NEWTON_ONLY
        return DISAGREE if self.disagreements else AGREE

    def describe(self) -> str:
        """A short report: agreement, each differing equation and its terms, or the missing Lagrange side."""
        if not self.lagrange_declared:
            return ("it declares only its Newton equations, so nothing cross-checks them (declare the Lagrange "
                    "side with spec.mass, spec.spring, spec.damper and spec.generalized_force, or "
                    "spec.kinetic, spec.potential and spec.dissipation)")
        if self.agree:
            return "Newton and Lagrange forms agree for every coordinate."
        return "; ".join(d.describe() for d in self.disagreements)


def declares_lagrange(model: Model) -> bool:
    """True when the model declares any part of its Lagrange form (T, V, D or a generalized force)."""
    parts = (model.kinetic, model.potential, model.dissipation, *model.generalized_forces)
    return any(sp.S(part) != 0 for part in parts)


def compare(model: Model, newton: EquationsOfMotion, lagrange: EquationsOfMotion,
            symbols: PlainSymbols | None = None, seed: int = 0) -> Agreement:
    """Compare the two forms coordinate by coordinate: first by expansion, then by value.

    An equation whose expanded difference is zero agrees.  The others are compared by
    their values at random points of the coordinates, rates, inputs and parameters
    (:func:`symveh.value_agreement.compare_values`: exact rational arithmetic where
    every value is rational, else 50 digits to a relative 1e-30), since equal forms
    need not expand to one expression (``(x/d)^n`` against ``x^n / d^n``, a square
    root, a piecewise law).  A difference is reported by its expanded terms.
    """
    symbols = symbols or PlainSymbols.of(model)
    pending = []
    for q, rn, rl in zip(model.coordinates, newton.residuals, lagrange.residuals):
        diff = sp.expand(rn - rl)
        if diff != 0:
            pending.append((q, symbols.to_plain(rn), symbols.to_plain(rl), diff))
    if not pending:
        return Agreement(())
    pairs = [(rn, rl) for _, rn, rl, _ in pending]
    free = set().union(*(rn.free_symbols | rl.free_symbols for rn, rl in pairs))
    points = random_points(free, model.params, np.random.default_rng(seed), 3 * POINTS)
    decision, worst = compare_values(pairs, points, want=POINTS, real=True)
    found = tuple(Disagreement(q.name, diff) for (q, _, _, diff), w in zip(pending, worst)
                  if not Decision(decision.exact, decision.points, w).equal)
    return Agreement(found, how=decision.how())


class Derivation:
    """Everything symveh derives from one model, computed on first use.

    Parameters
    ----------
    model : Model
        The model to derive.

    Attributes
    ----------
    model : Model
    symbols : PlainSymbols
    """

    def __init__(self, model: Model) -> None:
        self.model = model
        self.symbols = PlainSymbols.of(model)

    def _repr_latex_(self) -> str:
        """Jupyter: the Newton equations and their agreement (:mod:`symveh.rich_display`)."""
        from symveh.rich_display import derivation_latex

        return derivation_latex(self)

    @cached_property
    def newton(self) -> EquationsOfMotion:
        """The Newton (free-body) form."""
        return newton_equations(self.model)

    @cached_property
    def first_order(self) -> FirstOrderEquations:
        """The internal states' first-order equations (common to both forms)."""
        return first_order_equations(self.model)

    @cached_property
    def plain_newton(self) -> sp.Matrix:
        """The Newton residuals in plain symbols (:meth:`PlainSymbols.to_plain`), shared by linearization's steps."""
        return self.newton.residuals.applyfunc(self.symbols.to_plain)

    @cached_property
    def plain_first_order(self) -> sp.Matrix:
        """The internal states' residuals in plain symbols."""
        return self.first_order.residuals.applyfunc(self.symbols.to_plain)

    @cached_property
    def plain_at_rest(self) -> sp.Matrix:
        """The plain residuals with every rate, acceleration and input zero (:func:`symveh.linear.at_rest`)."""
        sym = self.symbols
        residual = self.plain_newton.col_join(self.plain_first_order) if sym.w else self.plain_newton
        rest = {s: 0 for s in (*sym.qd, *sym.qdd, *sym.u, *sym.ud, *sym.udd, *sym.wd)}
        memo = {}  # a law or damper met in several equations is put at rest once
        return residual.applyfunc(lambda e: xreplace(e, rest, memo))

    @cached_property
    def lagrange(self) -> EquationsOfMotion:
        """The Lagrange form."""
        return lagrange_equations(self.model)

    @cached_property
    def agreement(self) -> Agreement:
        """Newton against Lagrange (nothing to compare for a Newton-only model)."""
        if not declares_lagrange(self.model):
            return Agreement((), lagrange_declared=False)
        return compare(self.model, self.newton, self.lagrange, self.symbols)

    @cached_property
    def linear(self):
        """The linearization about the static equilibrium (see :mod:`symveh.linear`)."""
        from symveh.linear import linearize

        return linearize(self)

    @cached_property
    def state_space(self):
        """The symbolic state space (see :mod:`symveh.linear`)."""
        from symveh.linear import state_space

        return state_space(self.linear, self.model)

    @cached_property
    def transfer(self):
        """Exact transfer functions from the impedance matrix (see :mod:`symveh.transfer`).

        Raises
        ------
        SymvehError
            For a large model linearized at a numerically solved operating
            point, whose symbolic polynomials (in trigonometric and one-sided
            power terms of the operating point) are not worth expanding; its
            generated code evaluates the same determinants numerically.
        """
        from symveh.transfer import transfer_functions

        if not tf_policy(self.linear).symbolic:
            raise SymvehError(
                f"model {self.model.name!r} is linearized at a numerically solved equilibrium, so its "
                f"{self.linear.dof}-DOF transfer functions exist only in numbers; use symveh.numeric.transfer_function "
                "(or `symveh tf` for the coefficients at a parameter set)."
            )
        return transfer_functions(self.linear, self.model)


@lru_cache(maxsize=32)
def derive(model: Model) -> Derivation:
    """Return the (cached) :class:`Derivation` of ``model``."""
    return Derivation(model)
