"""Lateral tyre models: linear, load-sensitive and Fiala (ADAMS TYR902), as sympy expressions.

Sign convention (REFERENCE, RCVD derivative notation, SAE-like axes): the slip
angle ``alpha`` is the angle of the wheel's velocity from its heading, positive
when the contact patch moves to the left of the wheel plane, and the lateral
force opposes it, ``F_y = -C alpha`` near zero (the axle stiffness ``C_F`` of
the bicycle model is the negative number ``-sum C``).  Every model below is odd
in ``alpha``; ``F_z`` is the wheel load in newton, positive in compression.

Fiala, as in the ADAMS TYR902 (FIALA) property files, for pure side slip
(the longitudinal slip is zero here), with ``s = tan(alpha)``:

* friction coefficient between ``UMAX`` (no slip) and ``UMIN`` (full slip),
  linear in the comprehensive slip ``S = min(|s|, 1)``:
  ``U = UMAX - (UMAX - UMIN) S``;
* critical slip angle ``alpha* = atan(3 U F_z / CALPHA)``; below it
  (``CALPHA |s| < 3 U F_z``) the contact patch adheres in part, with
  ``H = 1 - CALPHA |s| / (3 U F_z)``:
  ``F_y = -U F_z (1 - H^3) sign(alpha)``,
  ``M_z = 2 U F_z R2 (1 - H) H^3 sign(alpha)``;
* beyond it the whole patch slides: ``F_y = -U F_z sign(alpha)``, ``M_z = 0``.

``R2`` is half the tyre width (``WIDTH / 2``).  Both branches are one function of the
reduced slip ``z = CALPHA s / (3 U F_z)`` (``|z| = 1`` at the critical slip
angle, ``H = 1 - |z|``): ``F_y = -U F_z G(z)`` with
``G(z) = sign(z) (1 - (1 - min(|z|, 1))^3)`` (:class:`FialaShape`), which is
``3z - 3z|z| + z^3`` below the critical slip angle and ``sign(z)`` beyond.  ``G``
is smooth at zero with ``G'(0) = 3``, so the slope of ``F_y`` there is exactly
``-CALPHA`` (the linearization of a model built on it is that of a linear
tyre), whatever the load; and ``M_z = 2 U F_z R2 z (1 - min(|z|, 1))^3``.
Loads below :data:`LOAD_FLOOR` count as that floor (a lifted wheel).  The aligning moment is the restoring moment about the vertical axis,
of the sign of ``alpha`` (it turns the wheel towards its velocity).

The "2.67" of the classic ADAMS/Car exercise (REFERENCE R10): its Fiala CALPHA
of 800 N/deg per tyre goes with 300 N/deg per tyre in the 2-DOF model.  The
tyre alone gives no such factor (its slope at zero is CALPHA, at any load);
the factor lumps what the full vehicle adds in series with the tyre (steering
and suspension compliance, compliance and roll steer, the steering ratio's
elasticity) into an effective axle stiffness.  A four-wheel model reproduces
the part of it that roll steer and compliance steer coefficients describe, and
the load transfer's effect on a load-sensitive or saturating tyre; see
``models/four_wheel.py``.

Load-sensitive tyre: ``C(F_z) = C0 (F_z / F_z0)^n`` with ``0 < n <= 1``; with
``n < 1`` an axle's total stiffness drops as load transfers across it, the
classic reason why load transfer changes the balance even without saturation.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp
from sympy.core.function import ArgumentIndexError

#: Degrees to radians, for stiffnesses given per degree.
PER_DEGREE = 180 / sp.pi


@dataclass(frozen=True)
class LinearTyre:
    """``F_y = -C alpha``: a cornering stiffness ``C`` [N/rad] (positive), independent of load."""

    cornering_stiffness: sp.Expr | float

    kind = "linear"

    def lateral_force(self, alpha: sp.Expr, load: sp.Expr) -> sp.Expr:
        """Lateral force [N] at slip angle ``alpha`` [rad] and load ``load`` [N]."""
        return -sp.sympify(self.cornering_stiffness) * alpha

    def aligning_moment(self, alpha: sp.Expr, load: sp.Expr) -> sp.Expr:
        """Aligning moment [N m]: none."""
        return sp.S.Zero

    def stiffness(self, load: sp.Expr) -> sp.Expr:
        """Cornering stiffness at zero slip [N/rad] (positive)."""
        return sp.sympify(self.cornering_stiffness)


@dataclass(frozen=True)
class LoadSensitiveTyre:
    """``F_y = -C0 (F_z/F_z0)^n alpha``: linear in slip, cornering stiffness a power of the load.

    Attributes
    ----------
    cornering_stiffness : expr
        ``C0`` [N/rad] at the nominal load.
    nominal_load : expr
        ``F_z0`` [N].
    exponent : expr
        ``n``; 1 is proportional to the load, 0 is the linear tyre.
    """

    cornering_stiffness: sp.Expr | float
    nominal_load: sp.Expr | float
    exponent: sp.Expr | float

    kind = "load_sensitive"

    def stiffness(self, load: sp.Expr) -> sp.Expr:
        """Cornering stiffness at the load [N/rad]; zero for a wheel off the ground."""
        ratio = smooth_max(load, 0) / sp.sympify(self.nominal_load)
        return sp.sympify(self.cornering_stiffness) * ratio ** sp.sympify(self.exponent)

    def lateral_force(self, alpha: sp.Expr, load: sp.Expr) -> sp.Expr:
        """Lateral force [N]."""
        return -self.stiffness(load) * alpha

    def aligning_moment(self, alpha: sp.Expr, load: sp.Expr) -> sp.Expr:
        """Aligning moment [N m]: none."""
        return sp.S.Zero


#: Loads below this [N] count as this: a wheel off the ground carries no force, and no 0/0.
LOAD_FLOOR = 1e-6


class FialaShape(sp.Function):
    """``G(z) = sign(z) (1 - (1 - min(|z|, 1))^3)``: the Fiala force per ``U F_z`` at the reduced slip ``z``.

    ``z = CALPHA tan(alpha) / (3 U F_z)``; ``|z| = 1`` is the critical slip angle.
    Below it ``G = 3z - 3z|z| + z^3`` (partial adhesion), beyond it ``G = sign(z)``
    (full sliding).  Odd, smooth at zero with ``G'(0) = 3``; as a function of its
    own it differentiates to :class:`FialaSlope` and prints as one guarded
    expression in numpy, C, Octave and Julia (no branch that evaluates to nan).

    Examples
    --------
    >>> FialaShape(0), FialaShape(1), FialaShape(-2), FialaShape(sp.Rational(1, 2))
    (0, 1, -1, 7/8)
    """

    nargs = 1

    @classmethod
    def eval(cls, z):  # noqa: D102 - sympy's evaluation hook
        if z.is_Number:
            w = min(abs(z), sp.S.One)
            return sp.sign(z) * (1 - (1 - w) ** 3)
        return None

    def fdiff(self, argindex: int = 1):  # noqa: D102 - sympy's derivative hook
        return FialaSlope(self.args[0])

    def _numpycode(self, printer) -> str:
        z = printer._print(self.args[0])
        return f"(numpy.sign({z}) * (1.0 - (1.0 - numpy.minimum(numpy.abs({z}), 1.0)) ** 3))"

    def _ccode(self, printer) -> str:
        z = printer._print(self.args[0])
        return f"(copysign(1.0, {z}) * (1.0 - pow(1.0 - fmin(fabs({z}), 1.0), 3)) * (({z}) != 0))"

    def _octave(self, printer) -> str:
        z = printer._print(self.args[0])
        return f"(sign({z}) .* (1 - (1 - min(abs({z}), 1)) .^ 3))"

    def _julia(self, printer) -> str:
        z = printer._print(self.args[0])
        return f"(sign({z}) * (1 - (1 - min(abs({z}), 1)) ^ 3))"

    def _latex(self, printer) -> str:
        return rf"G_{{\mathrm{{Fiala}}}}\left({printer._print(self.args[0])}\right)"


class FialaSlope(sp.Function):
    """``G'(z) = 3 (1 - min(|z|, 1))^2``: the slope of :class:`FialaShape` (zero in full sliding).

    Examples
    --------
    >>> FialaSlope(0), FialaSlope(2)
    (3, 0)
    """

    nargs = 1

    @classmethod
    def eval(cls, z):  # noqa: D102 - sympy's evaluation hook
        if z.is_Number:
            return 3 * (1 - min(abs(z), sp.S.One)) ** 2
        return None

    def fdiff(self, argindex: int = 1):  # noqa: D102 - sympy's derivative hook
        z = self.args[0]
        return -6 * sp.sign(z) * (1 - smooth_min(sp.Abs(z), 1))

    def _numpycode(self, printer) -> str:
        z = printer._print(self.args[0])
        return f"(3.0 * (1.0 - numpy.minimum(numpy.abs({z}), 1.0)) ** 2)"

    def _ccode(self, printer) -> str:
        z = printer._print(self.args[0])
        return f"(3.0 * pow(1.0 - fmin(fabs({z}), 1.0), 2))"

    def _octave(self, printer) -> str:
        z = printer._print(self.args[0])
        return f"(3 * (1 - min(abs({z}), 1)) .^ 2)"

    def _julia(self, printer) -> str:
        z = printer._print(self.args[0])
        return f"(3 * (1 - min(abs({z}), 1)) ^ 2)"

    def _latex(self, printer) -> str:
        return rf"G'_{{\mathrm{{Fiala}}}}\left({printer._print(self.args[0])}\right)"


def smooth_min(x: sp.Expr, y: sp.Expr) -> sp.Expr:
    """``min(x, y)`` as ``(x + y - |x - y|) / 2``: plain arithmetic and Abs, so every printer and derivative handles it."""
    return (x + y - sp.Abs(x - y)) / 2


def smooth_max(x: sp.Expr, y: sp.Expr) -> sp.Expr:
    """``max(x, y)`` as ``(x + y + |x - y|) / 2``."""
    return (x + y + sp.Abs(x - y)) / 2


def fiala_force_explicit(alpha: sp.Expr, load: sp.Expr, calpha: sp.Expr, umax: sp.Expr, umin: sp.Expr) -> sp.Expr:
    """The Fiala lateral force ``-U F_z G(z)`` written out (see the module docstring)."""
    return _fiala_on_floored_load(alpha, smooth_max(load, LOAD_FLOOR), calpha, umax, umin)


def _fiala_on_floored_load(alpha: sp.Expr, fz: sp.Expr, calpha: sp.Expr, umax: sp.Expr, umin: sp.Expr) -> sp.Expr:
    s = sp.tan(alpha)
    u = umax - (umax - umin) * smooth_min(sp.Abs(s), 1)
    return -u * fz * FialaShape(calpha * s / (3 * u * fz))


class _Explicit(sp.Function):
    """A function sympy keeps whole (cheap to expand and substitute in) and code prints written out."""

    def explicit(self) -> sp.Expr:  # pragma: no cover - each subclass defines it
        raise NotImplementedError

    def _numpycode(self, printer) -> str:
        return printer._print(self.explicit())

    def _ccode(self, printer) -> str:
        return printer._print(self.explicit())

    def _octave(self, printer) -> str:
        return printer._print(self.explicit())

    def _julia(self, printer) -> str:
        return printer._print(self.explicit())


class FialaForce(_Explicit):
    """``FialaForce(alpha, F_z, CALPHA, UMAX, UMIN)``: the Fiala lateral force [N], kept whole.

    Written out it is :func:`fiala_force_explicit`.  Kept as one function, a
    model's equations stay small to differentiate and linearize: at zero slip it
    is 0 and its slope is ``-CALPHA`` (:class:`FialaForceDerivative`), which is all
    a linearization at straight running needs.

    Examples
    --------
    >>> a, fz = sp.symbols("alpha F_z", positive=True)
    >>> FialaForce(a, fz, 45000, 1, 0.9).diff(a).subs(a, 0)
    -45000
    """

    nargs = 5

    @classmethod
    def eval(cls, alpha, load, calpha, umax, umin):  # noqa: D102 - sympy's evaluation hook
        if alpha.is_zero:
            return sp.S.Zero
        if all(x.is_Number for x in (alpha, load, calpha, umax, umin)):
            return fiala_force_explicit(alpha, load, calpha, umax, umin)
        return None

    def fdiff(self, argindex: int = 1):  # noqa: D102 - sympy's derivative hook
        return FialaForceDerivative(argindex, *self.args)

    def explicit(self) -> sp.Expr:
        """The force written out."""
        return fiala_force_explicit(*self.args)

    def _latex(self, printer) -> str:
        return rf"F_{{y,\mathrm{{Fiala}}}}\left({', '.join(printer._print(a) for a in self.args)}\right)"


class FialaForceDerivative(_Explicit):
    """``d FialaForce / d (argument k)`` at the other arguments (``k`` = 1 slip, 2 load, 3..5 parameters)."""

    nargs = 6

    @classmethod
    def eval(cls, k, alpha, load, calpha, umax, umin):  # noqa: D102 - sympy's evaluation hook
        if alpha.is_zero:
            return -calpha if k == 1 else sp.S.Zero  # the force vanishes at zero slip for every load and parameter
        return None

    def explicit(self) -> sp.Expr:
        """The derivative written out."""
        k, *args = self.args
        dummies = sp.symbols("x1:6", real=True)
        floored = sp.Symbol("F_floor", positive=True)
        # Differentiated on the floored load as a plain symbol, so F * F**-2 cancels before the
        # floor is put in: sympy before 1.13 rewrites (x/2 + y/2 + c)**-2 as 4/(x + y + 2c)**2 and
        # would print another (equal) expression, so generated code would depend on sympy's version.
        on_floored = _fiala_on_floored_load(dummies[0], floored, *dummies[2:])
        floor = smooth_max(dummies[1], LOAD_FLOOR)
        if int(k) == 2:
            form = sp.diff(on_floored, floored) * sp.diff(floor, dummies[1])
        else:
            form = sp.diff(on_floored, dummies[int(k) - 1])
        return form.xreplace({floored: floor}).xreplace(dict(zip(dummies, args)))

    def fdiff(self, argindex: int = 1):  # noqa: D102 - sympy's derivative hook
        if argindex == 1:
            raise ArgumentIndexError(self, argindex)
        return sp.diff(self.explicit(), self.args[argindex - 1])

    def _latex(self, printer) -> str:
        k, *args = self.args
        return (rf"\partial_{{{printer._print(k)}}} F_{{y,\mathrm{{Fiala}}}}"
                rf"\left({', '.join(printer._print(a) for a in args)}\right)")


@dataclass(frozen=True)
class FialaTyre:
    """The Fiala tyre of ADAMS TYR902 for pure side slip (see the module docstring for the formulas).

    Attributes
    ----------
    calpha : expr
        ``CALPHA``, lateral stiffness [N/rad] (a .tir file gives N/deg; :meth:`from_tir` converts).
    umax, umin : expr
        Friction coefficients at zero and at full slip.
    width : expr
        Tyre width [m]; ``R2 = width / 2`` sets the aligning moment.
    """

    calpha: sp.Expr | float
    umax: sp.Expr | float
    umin: sp.Expr | float
    width: sp.Expr | float = 0.0

    kind = "fiala"

    @classmethod
    def from_tir(cls, tir) -> FialaTyre:
        """The Fiala tyre of a parsed property file (:class:`symveh.tir.TirFile`, values in SI)."""
        return cls(calpha=tir.value("CALPHA"), umax=tir.value("UMAX"), umin=tir.value("UMIN"),
                   width=tir.value("WIDTH", 0.0))

    def friction(self, alpha: sp.Expr) -> sp.Expr:
        """``U``: ``UMAX`` at zero slip, ``UMIN`` from ``|tan(alpha)| = 1`` on."""
        umax, umin = sp.sympify(self.umax), sp.sympify(self.umin)
        return umax - (umax - umin) * smooth_min(sp.Abs(sp.tan(alpha)), 1)

    def reduced_slip(self, alpha: sp.Expr, load: sp.Expr) -> sp.Expr:
        """``z = CALPHA tan(alpha) / (3 U F_z)``; ``|z| = 1`` at the critical slip angle."""
        fz = smooth_max(load, LOAD_FLOOR)
        return sp.sympify(self.calpha) * sp.tan(alpha) / (3 * self.friction(alpha) * fz)

    def critical_slip_angle(self, alpha: sp.Expr, load: sp.Expr) -> sp.Expr:
        """``alpha* = atan(3 U F_z / CALPHA)``, with ``U`` at the slip ``alpha``."""
        return sp.atan(3 * self.friction(alpha) * load / sp.sympify(self.calpha))

    def lateral_force(self, alpha: sp.Expr, load: sp.Expr) -> sp.Expr:
        """Lateral force [N]: ``-U F_z G(z)``, partial adhesion below the critical slip angle, sliding beyond.

        A :class:`FialaForce` (written out by every code printer, kept whole by sympy).
        """
        return FialaForce(alpha, load, *(sp.sympify(x) for x in (self.calpha, self.umax, self.umin)))

    def aligning_moment(self, alpha: sp.Expr, load: sp.Expr) -> sp.Expr:
        """Aligning moment [N m], ``2 U F_z R2 z (1 - |z|)^3`` below the critical slip angle, zero beyond."""
        fz = smooth_max(load, LOAD_FLOOR)
        z = self.reduced_slip(alpha, load)
        return 2 * self.friction(alpha) * fz * sp.sympify(self.width) / 2 * z * (1 - smooth_min(sp.Abs(z), 1)) ** 3

    def stiffness(self, load: sp.Expr) -> sp.Expr:
        """Cornering stiffness at zero slip [N/rad]: ``CALPHA`` at every load."""
        return sp.sympify(self.calpha)


#: The tyre models by name.
TYRE_MODELS = {"linear": LinearTyre, "load_sensitive": LoadSensitiveTyre, "fiala": FialaTyre}

__all__ = ["LOAD_FLOOR", "PER_DEGREE", "TYRE_MODELS", "FialaForce", "FialaForceDerivative", "FialaShape", "FialaSlope",
           "FialaTyre", "fiala_force_explicit", "smooth_max", "smooth_min", "LinearTyre",
           "LoadSensitiveTyre"]
