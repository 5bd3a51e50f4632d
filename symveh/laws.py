"""Nonlinear force laws for models: progressive one-sided springs, asymmetric dampers.

These are sympy expressions a model file builds its forces from.  The one
piece sympy lacks is :class:`OneSidedPower`, ``x^n`` for ``x > 0`` and zero
otherwise: written as ``Piecewise((x**n, x > 0), (0, True))`` it differentiates
into ``|x|^n sign(x) / |x|`` forms and its unused branch evaluates to ``nan``
in vectorized code (numpy computes every branch).  As a function of its own it
differentiates to ``n OneSidedPower(x, n - 1)`` and prints as one guarded
power in numpy, C, Octave and Julia.
"""

from __future__ import annotations

import sympy as sp
from sympy.core.function import ArgumentIndexError

from symveh.signs import takes_both_signs


class OneSidedPower(sp.Function):
    """``x^n`` for ``x > 0``, zero for ``x <= 0`` (``n >= 0``; ``n = 0`` is the unit step).

    Examples
    --------
    >>> from sympy import Rational, Symbol
    >>> x = Symbol("x", real=True)
    >>> OneSidedPower(x, Rational(3, 2)).diff(x)
    3*OneSidedPower(x, 1/2)/2
    >>> OneSidedPower(4, Rational(3, 2)), OneSidedPower(-1, 2)
    (8, 0)
    """

    nargs = 2

    @classmethod
    def eval(cls, x, n):  # noqa: D102 - sympy's evaluation hook
        # Only where the sign of x is known; otherwise the guarded form stays.  Two values of opposite
        # sign settle "unknown" in microseconds, where sympy's assumption queries take milliseconds.
        if not x.is_number and takes_both_signs(x):
            return None
        if x.is_positive:
            return x**n
        if x.is_nonpositive:
            return sp.S.Zero
        return None

    def fdiff(self, argindex: int = 1):  # noqa: D102 - sympy's derivative hook
        x, n = self.args
        if argindex == 1:
            return n * OneSidedPower(x, n - 1)
        raise ArgumentIndexError(self, argindex)

    def _numpycode(self, printer) -> str:
        x, n = (printer._print(a) for a in self.args)
        return f"numpy.where(({x}) > 0, numpy.abs({x}) ** ({n}), 0.0)"

    def _ccode(self, printer) -> str:
        x, n = (printer._print(a) for a in self.args)
        return f"((({x}) > 0) ? pow({x}, {n}) : 0.0)"

    def _octave(self, printer) -> str:
        x, n = (printer._print(a) for a in self.args)
        return f"((({x}) > 0) .* abs({x}) .^ ({n}))"

    def _julia(self, printer) -> str:
        x, n = (printer._print(a) for a in self.args)
        return f"ifelse(({x}) > 0, abs({x}) ^ ({n}), 0.0)"

    def _latex(self, printer) -> str:
        x, n = (printer._print(a) for a in self.args)
        return rf"\left\langle {x} \right\rangle_{{+}}^{{{n}}}"


def progressive_spring(k: sp.Expr, d0: sp.Expr, n: sp.Expr, compression: sp.Expr) -> sp.Expr:
    """Force of a one-sided progressive spring, positive when it pushes.

    ``f(delta) = (k d0 / n) (delta / d0)^n`` for ``delta > 0`` and zero
    otherwise, so ``df/ddelta = k (delta / d0)^(n - 1)``: the rate is ``k`` at
    the reference deflection ``d0`` and grows beyond it when ``n > 1``
    (``n = 1`` is the linear spring ``k delta``).  The spring never pulls.

    Parameters
    ----------
    k : sympy.Expr
        Rate at the reference deflection [N/m].
    d0 : sympy.Expr
        Reference deflection [m], > 0.
    n : sympy.Expr
        Nonlinear coefficient (exponent), >= 1.
    compression : sympy.Expr
        Compression from the free length [m].
    """
    return k * d0 / n * OneSidedPower(compression / d0, n)


def asymmetric_damper(c_compression: sp.Expr, c_rebound: sp.Expr, rate: sp.Expr) -> sp.Expr:
    """Damper force opposing ``rate`` (extension rate): ``c_compression`` for rate <= 0, ``c_rebound`` above.

    At rest (rate 0) the compression branch applies, so a linearization there
    uses ``c_compression``.
    """
    return sp.Piecewise((c_compression * rate, rate <= 0), (c_rebound * rate, True))


def never_pulling(force: sp.Expr, contact: sp.Expr) -> sp.Expr:
    """A contact force that acts only while ``contact > 0`` and never pulls: ``max(force, 0)`` in contact."""
    return sp.Piecewise((force, (contact > 0) & (force > 0)), (0, True))
