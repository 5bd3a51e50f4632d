"""Whether two derived forms are equal, decided by their values at random points.

Two forms of one quantity (Newton's and Lagrange's equations, Cramer's transfer
function and ``C (sI - A)^-1 B + D``, a linear model and its linearization) are
compared by value, not by expression: ``(a/b)^(143/250)`` and ``a^(143/250) /
b^(143/250)`` are equal numbers that sympy does not rewrite into one another.

- When every value at a point is rational (or in Q(i)), the comparison is exact
  rational arithmetic: cheap and decisive, and two rational functions that differ
  agree at a random point with probability near zero (Schwartz-Zippel).
- Otherwise (a symbolic exponent, a square root, a trigonometric term) each side
  is evaluated with :data:`DIGITS` significant digits at :data:`POINTS` random
  points and the two must agree to the relative :data:`TOLERANCE`.

A piecewise law is settled at each point by its branch there, so the points are
drawn with both signs and on several scales to visit more than one branch.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import mpmath
import numpy as np
import sympy as sp

#: Significant digits of the numeric decision.
DIGITS = 50
#: Relative tolerance of the numeric decision (20 digits of margin for cancellation).
TOLERANCE = 1e-30
#: Random points of the numeric decision.
POINTS = 4
#: Magnitudes of the signals (coordinates, rates, inputs) at successive points.
SIGNAL_SCALES = (1, sp.Rational(1, 10), sp.Rational(1, 100), sp.Rational(1, 1000))


def is_exact(value: sp.Basic) -> bool:
    """True when ``value`` is a number built from rationals and ``I`` by +, * and integer powers.

    Examples
    --------
    >>> from sympy import I, Rational, sqrt
    >>> is_exact(Rational(3, 7) + 2 * I), is_exact(sqrt(2)), is_exact(Rational(1, 3) ** -2)
    (True, False, True)
    """
    if value.is_Rational or value is sp.I:
        return True
    if value.is_Add or value.is_Mul:
        return all(is_exact(a) for a in value.args)
    if value.is_Pow:
        return bool(value.exp.is_Integer) and is_exact(value.base)
    return False


def to_mp(value: sp.Basic, digits: int = DIGITS) -> mpmath.mpc:
    """``value`` (a sympy number) as an mpmath complex with ``digits`` significant digits."""
    re, im = sp.N(value, digits).as_real_imag()
    with mpmath.workdps(digits + 10):
        return mpmath.mpc(mpmath.mpf(re), mpmath.mpf(im))


def relative_difference(a: mpmath.mpc, b: mpmath.mpc, floor: mpmath.mpf | float = 0) -> float:
    """``|a - b| / max(|a|, |b|, floor)``; 0 when all three are 0, inf when a value is not finite."""
    with mpmath.workdps(DIGITS + 10):
        if not (mpmath.isfinite(a) and mpmath.isfinite(b)):
            return float("inf")
        scale = max(abs(a), abs(b), mpmath.mpf(floor))
        return 0.0 if scale == 0 else float(abs(a - b) / scale)


def as_floats(point: Mapping[sp.Symbol, sp.Rational], digits: int = DIGITS + 10) -> dict[sp.Symbol, sp.Float]:
    """The same point in ``digits``-digit floats: substituted, every operation is a float operation.

    Rationals substituted into a symbolic power keep it symbolic (``(131/250)^(459/500)``)
    and sympy combines such atoms slowly; floats give each node a number at once.
    """
    return {k: sp.Float(v, digits) for k, v in point.items()}


def random_rational(rng: np.random.Generator, scale: sp.Rational | float = 1, sign: int = 1) -> sp.Rational:
    """A random rational in ``sign * scale * [1/2, 2]`` (three significant digits)."""
    return sign * sp.Rational(int(rng.integers(500, 2000)), 1000) * sp.nsimplify(scale, rational=True)


@dataclass(frozen=True)
class Decision:
    """How a comparison was decided: exactly or numerically, at how many points, the largest difference.

    Attributes
    ----------
    exact : bool
        Decided in exact rational arithmetic (else numerically to :data:`TOLERANCE`).
    points : int
        The random points compared.
    worst : float
        Largest relative difference found (0 when exact and equal).
    tried : int
        The random points drawn (more than ``points`` where some lay outside the forms' domain).
    """

    exact: bool
    points: int
    worst: float = 0.0
    tried: int = 0

    @property
    def equal(self) -> bool:
        """True when the two sides agree at every point (exactly, or to the tolerance), and some point was compared."""
        return self.points > 0 and (self.worst == 0 if self.exact else self.worst <= TOLERANCE)

    def how(self) -> str:
        """``"exact rational arithmetic at 2 random points"`` or ``"numerically to 1e-30 at 4 random points ..."``."""
        if not self.points:
            return (f"undecided: none of {self.tried} random points gave real, finite values on both sides "
                    "(check the model's domain: a negative base of a power, a square root of a negative number)")
        if self.exact:
            return f"exact rational arithmetic at {self.points} random points"
        return (f"numerically to {TOLERANCE:.0e} at {self.points} random points ({DIGITS} digits; "
                f"largest relative difference {self.worst:.1e})")


def compare_values(pairs: Sequence[tuple[sp.Expr, sp.Expr]], points: Iterable[Mapping[sp.Symbol, sp.Rational]],
                   want: int | None = None, real: bool = False) -> tuple[Decision, list[float]]:
    """Compare each pair ``(a, b)`` at ``want`` of the points; exact when every value is rational.

    Parameters
    ----------
    pairs : sequence of (sympy.Expr, sympy.Expr)
        The two sides of each comparison.
    points : iterable of dict
        Symbol -> rational value; every free symbol of the pairs should have one.
    want : int, optional
        Points to compare (default: all of them); with ``real`` the later points stand in
        for the ones skipped.
    real : bool, default False
        The forms are real functions (a model's equations): a point where a value is not
        real and finite lies outside their domain (a power of a negative gas column, a
        square root of a negative number), where equal real forms may take different
        complex branches, and is skipped.

    Returns
    -------
    (Decision, list of float)
        The decision over all pairs, and each pair's largest relative difference.

    Examples
    --------
    >>> from sympy import Rational, Symbol
    >>> a, n = Symbol("a", positive=True), Symbol("n", positive=True)
    >>> pts = [{a: Rational(131, 250), n: Rational(459, 500)}, {a: Rational(3, 2), n: Rational(7, 5)}]
    >>> decision, _ = compare_values([((a**2 / 4) ** n, a ** (2 * n) / 2 ** (2 * n))], pts)
    >>> decision.exact, decision.equal
    (False, True)
    """
    points = list(points)
    want = len(points) if want is None else min(want, len(points))
    exact = []
    for point in points[:want]:
        values = [(a.xreplace(point), b.xreplace(point)) for a, b in pairs]
        if not all(is_exact(v) for pair in values for v in pair):
            break
        exact.append(values)
    else:
        worst = [0.0 if all(sp.expand(va - vb) == 0 for va, vb in (vals[i] for vals in exact)) else float("inf")
                 for i in range(len(pairs))]
        return Decision(True, want, max(worst, default=0.0), tried=want), worst
    worst = [0.0] * len(pairs)
    used = tried = 0
    for point in points:
        if used == want:
            break
        tried += 1
        floats = as_floats(point)
        values = [(to_mp(a.xreplace(floats)), to_mp(b.xreplace(floats))) for a, b in pairs]
        if real and not all(_real_and_finite(v) for pair in values for v in pair):
            continue
        used += 1
        floor = norm_floor(values)
        for i, (va, vb) in enumerate(values):
            worst[i] = max(worst[i], relative_difference(va, vb, floor))
    return Decision(False, used, max(worst, default=0.0), tried=tried), worst


def _real_and_finite(value: mpmath.mpc) -> bool:
    """Finite, with an imaginary part below the tolerance of its magnitude."""
    with mpmath.workdps(DIGITS + 10):
        return bool(mpmath.isfinite(value)) and abs(value.imag) <= TOLERANCE * abs(value)


def norm_floor(values: Iterable[tuple[mpmath.mpc, mpmath.mpc]]) -> mpmath.mpf:
    """The largest finite magnitude among the values: differences are relative to it at least.

    Norm-wise, so a side that is zero (a structurally zero transfer function) against its
    other side's rounding residue (1e-60 beside 1) is no difference.
    """
    with mpmath.workdps(DIGITS + 10):
        return max((abs(v) for pair in values for v in pair if mpmath.isfinite(v)), default=mpmath.mpf(0))


def random_points(symbols: Iterable[sp.Symbol], params: Iterable, rng: np.random.Generator,
                  count: int = POINTS) -> list[dict[sp.Symbol, sp.Rational]]:
    """``count`` random rational points for ``symbols``.

    A parameter (an entry of ``params``, with ``symbol``, ``default`` and
    ``constraint``) is drawn around its default's magnitude, with its sign; every
    other symbol (a coordinate, a rate, an input) with a random sign on the scale of
    :data:`SIGNAL_SCALES` at the point, so a one-sided law is met on both of its sides.
    """
    by_symbol = {p.symbol: p for p in params}
    ordered = sorted(set(symbols), key=str)
    points = []
    for i in range(count):
        point = {}
        for sym in ordered:
            p = by_symbol.get(sym)
            if p is not None:
                scale = abs(p.default) if p.default != 0 else 1.0
                point[sym] = random_rational(rng, scale, -1 if p.constraint == "negative" else 1)
            elif sym.is_positive or sym.is_nonnegative:
                point[sym] = random_rational(rng, SIGNAL_SCALES[i % len(SIGNAL_SCALES)])
            else:
                point[sym] = random_rational(rng, SIGNAL_SCALES[i % len(SIGNAL_SCALES)], int(rng.choice((-1, 1))))
        points.append(point)
    return points
