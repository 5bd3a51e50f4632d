"""Plain symbols standing for coordinates, their rates and inputs.

Derivation works on ``z_s(t)`` and its derivatives so that equations print in
dotted notation; differentiation, linearization and code generation need
ordinary symbols instead.  :class:`PlainSymbols` holds that mapping.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from symveh.model import Model, t
from symveh.replace import xreplace


@dataclass(frozen=True)
class PlainSymbols:
    """Ordinary symbols for ``q``, ``q'``, ``q''``, ``u``, ``u'`` and the internal states ``w``, ``w'`` of a model.

    Names are the signal names with ``__dot`` / ``__ddot`` appended; model
    names cannot contain ``__``, so these never collide with a parameter.
    """

    q: tuple[sp.Symbol, ...]
    qd: tuple[sp.Symbol, ...]
    qdd: tuple[sp.Symbol, ...]
    u: tuple[sp.Symbol, ...]
    ud: tuple[sp.Symbol, ...]
    udd: tuple[sp.Symbol, ...]
    mapping: dict
    w: tuple[sp.Symbol, ...] = ()
    wd: tuple[sp.Symbol, ...] = ()
    #: Nodes already turned plain: the same law or damper appears in several equations and outputs.
    _plain: dict = field(default_factory=dict, compare=False, repr=False)

    @classmethod
    def of(cls, model: Model) -> PlainSymbols:
        """Build the symbols for ``model`` in its declared order."""
        mapping = {}

        def make(signals, suffixes):
            groups = [[] for _ in suffixes]
            for sig in signals:
                for order, suffix in enumerate(suffixes):
                    sym = sp.Symbol(sig.name + suffix, real=True)
                    groups[order].append(sym)
                    key = sig.function if order == 0 else sig.function.diff(t, order)
                    mapping[key] = sym
            return [tuple(g) for g in groups]

        q, qd, qdd = make(model.coordinates, ("", "__dot", "__ddot"))
        u, ud, udd = make(model.inputs, ("", "__dot", "__ddot"))
        w, wd = make(model.states, ("", "__dot"))
        return cls(q, qd, qdd, u, ud, udd, mapping, w, wd)

    def to_plain(self, expr: sp.Expr) -> sp.Expr:
        """Replace signals and their derivatives by plain symbols.

        Raises
        ------
        ValueError
            When a derivative beyond those mapped remains (e.g. ``q'''``).
        """
        # xreplace matches whole Derivative nodes before their arguments; the memo rebuilds a law met again once.
        out = xreplace(sp.sympify(expr), self.mapping, self._plain)
        if out.has(sp.Derivative) or out.has(t):
            raise ValueError(f"expression {expr} has a derivative or time dependence symveh cannot map")
        return out
