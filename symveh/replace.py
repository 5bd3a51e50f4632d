"""sympy's ``xreplace`` with a memo that several expressions share.

Turning the Newton form into plain symbols, or putting it at rest or at the
operating point, substitutes the same rule into every equation, and the same
law (a damper's ``Piecewise``, a spring's ``OneSidedPower``) appears in several
of them.  ``Basic.xreplace`` rebuilds such a node, and asks sympy's assumptions
about its new arguments again, in every equation; with one memo over the
equations each node is rebuilt once (the nonlinear full car's plain Newton form:
55 ms to 46 ms of CPU time, ``benchmarks/bench_linearize.py``).
"""

from __future__ import annotations

import sympy as sp


def xreplace(expr: sp.Basic, rule: dict, memo: dict | None = None) -> sp.Basic:
    """``expr.xreplace(rule)``; ``memo`` (node -> result) may be shared by calls with the same ``rule``.

    Every node is rebuilt as ``xreplace`` rebuilds it, ``node.func(*args)``
    where an argument changed, and a node met again is not rebuilt.

    Examples
    --------
    >>> from sympy import Function, Symbol
    >>> t, x, d = Symbol("t"), Symbol("x", real=True), Symbol("d", positive=True)
    >>> f = Function("f", real=True)(t)
    >>> memo = {}
    >>> xreplace(f - d <= 0, {f: x}, memo), xreplace(f * d, {f: x}, memo)
    (-d + x <= 0, d*x)
    """
    if not rule:
        return expr
    return _replace(expr, rule, {} if memo is None else memo)[0]


def _replace(node: sp.Basic, rule: dict, memo: dict) -> tuple[sp.Basic, bool]:
    """``Basic._xreplace`` with the memo: the node (or its replacement) and whether anything changed."""
    if node in rule:
        return rule[node], True
    done = memo.get(node)
    if done is not None:
        return done
    args, changed = [], False
    for a in node.args:
        if isinstance(a, sp.Basic):
            a, c = _replace(a, rule, memo)
            changed |= c
        args.append(a)
    out = (node.func(*args), True) if changed else (node, False)
    memo[node] = out
    return out
