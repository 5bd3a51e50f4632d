"""Numeric proof that an expression takes both signs, before sympy is asked for its sign.

A one-sided law asks sympy whether its argument is positive or nonpositive.
For the argument of a suspension spring (a sum of a coordinate, trigonometric
terms of two angles and a constant, over a parameter) each question costs
sympy's assumption system one to three milliseconds on fresh expressions, and
the answer is always "unknown": the argument is positive for some values of
its symbols and negative for others.  Two such values prove that answer
directly: at a point where the expression is positive it cannot be
nonpositive, and at one where it is negative it cannot be positive, so neither
assumption query can return True or False.  Finding the two points by
evaluating the expression in floating point takes tens of microseconds.

:func:`takes_both_signs` evaluates only sums, products, powers, numbers,
``pi``, ``E`` and ``sin``, ``cos``, ``exp``, ``log`` of symbols whose
assumptions are one of the plain kinds (real, positive, nonnegative, negative,
nonpositive, nonzero real); anything else, and any value whose sign is not
certain, returns False, and the caller asks sympy as before.  A sign is taken
as certain when a first-order bound on the rounding error of the whole
evaluation is below a millionth of the value.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import sympy as sp

_EPS = 2.0**-53  # unit roundoff of a double
#: A sign is certain when the relative rounding-error bound (in units of ``_EPS``) is below this.
_CERTAIN = 1e-6 / _EPS

#: The symbol kinds whose values are sampled, by their full set of assumptions: kind -> (assumptions, sampler).
_KINDS: list[tuple[dict, Callable[[float], float]]] = []


def _kinds() -> list[tuple[dict, Callable[[float], float]]]:
    if not _KINDS:
        for assumptions, sample in (
            ({"real": True}, lambda v: v),
            ({"real": True, "nonzero": True}, lambda v: v),
            ({"positive": True}, abs),
            ({"nonnegative": True}, abs),
            ({"negative": True}, lambda v: -abs(v)),
            ({"nonpositive": True}, lambda v: -abs(v)),
        ):
            _KINDS.append((sp.Dummy(**assumptions).assumptions0, sample))
    return _KINDS


def _sampler(symbol: sp.Symbol) -> Callable[[float], float] | None:
    """How to turn a real number into an admissible value of ``symbol`` (None for a kind not handled)."""
    assumptions = symbol.assumptions0
    for known, sample in _kinds():
        if assumptions == known:
            return sample
    return None


class _Unknown(Exception):
    """The expression holds something the evaluator does not handle, or a value is not finite."""


_FUNCTIONS = {sp.sin: math.sin, sp.cos: math.cos, sp.exp: math.exp, sp.log: math.log}


def _value(expr: sp.Expr, point: dict, memo: dict) -> tuple[float, float]:
    """``expr`` at ``point`` in floating point, and a bound on its relative rounding error in units of ``_EPS``.

    The bound is the usual first-order one: one rounding per operation, relative errors adding
    through products and weighted by the terms' sizes through sums.
    """
    done = memo.get(expr)
    if done is not None:
        return done
    if expr.is_Symbol:
        out = (point[expr], 0.0)
    elif expr.is_Integer:
        out = (float(expr), 0.0 if abs(int(expr)) < 2**53 else 1.0)
    elif expr.is_Rational:
        out = (expr.p / expr.q, 1.0)
    elif expr.is_Float or expr.is_NumberSymbol:
        out = (float(expr), 1.0)
    elif expr.is_Add:
        terms = [_value(a, point, memo) for a in expr.args]
        total = math.fsum(v for v, _ in terms)
        if total == 0:
            raise _Unknown
        out = (total, sum(abs(v) * r for v, r in terms) / abs(total) + 1.0)
    elif expr.is_Mul:
        value, error = 1.0, float(len(expr.args) - 1)
        for a in expr.args:
            v, r = _value(a, point, memo)
            value *= v
            error += r
        out = (value, error)
    elif expr.is_Pow:
        (b, rb), (e, re) = _value(expr.base, point, memo), _value(expr.exp, point, memo)
        if b == 0 or (b < 0 and not expr.exp.is_Integer):
            raise _Unknown
        value = b**e
        out = (value, abs(e) * (rb + 1.0) + abs(math.log(abs(b)) * e) * re + 1.0)
    elif type(expr) in _FUNCTIONS and len(expr.args) == 1:
        a, ra = _value(expr.args[0], point, memo)
        if type(expr) is sp.log and a <= 0:
            raise _Unknown
        value = _FUNCTIONS[type(expr)](a)
        if value == 0:
            raise _Unknown
        # The argument's absolute error times the function's slope there, relative to the value.
        slope = {sp.sin: math.cos(a), sp.cos: math.sin(a), sp.exp: value, sp.log: 1.0 / a}[type(expr)]
        out = (value, abs(slope * a) * ra / abs(value) + 2.0)
    else:
        raise _Unknown
    if not math.isfinite(out[0]) or not math.isfinite(out[1]):
        raise _Unknown
    memo[expr] = out
    return out


def _sign(expr: sp.Expr, point: dict) -> int:
    """+1 or -1 where the sign at ``point`` is certain, 0 where it is not."""
    try:
        value, error = _value(expr, point, {})
    except (_Unknown, OverflowError, ValueError, ZeroDivisionError):
        return 0
    return (1 if value > 0 else -1) if error < _CERTAIN else 0


#: Generic values for the base point, one per symbol in name order (cycled).
_BASE = (0.7, -1.3, 0.45, 2.1, -0.55, 1.7, -0.9, 0.35, 1.15, -2.3)
#: Values tried, one symbol at a time, for the other sign.
_PROBES = (1e3, -1e3, 1e-3, -1e-3)


def takes_both_signs(expr: sp.Expr) -> bool:
    """True when ``expr`` is shown to be positive at one admissible point and negative at another.

    Then neither ``expr.is_positive`` nor ``expr.is_nonpositive`` can be True
    or False.  False means only that no such pair was found.

    Examples
    --------
    >>> from sympy import Symbol, sin
    >>> z, d = Symbol("z", real=True), Symbol("d", positive=True)
    >>> takes_both_signs(1 - z / d + sin(z) / 2), takes_both_signs(1 + d**2)
    (True, False)
    """
    symbols = sorted(expr.free_symbols, key=lambda s: s.name)
    samplers = [_sampler(s) for s in symbols]
    if not symbols or None in samplers:
        return False
    base = {s: f(_BASE[k % len(_BASE)]) for k, (s, f) in enumerate(zip(symbols, samplers))}
    first = _sign(expr, base)
    if first == 0:
        return False
    for s, f in zip(symbols, samplers):
        for probe in _PROBES:
            value = f(probe)
            if value == base[s]:
                continue
            if _sign(expr, {**base, s: value}) == -first:
                return True
    return False

