"""Jacobians of sympy matrices at an operating point, taken by symengine where it is installed.

Linearization differentiates the equations of motion (thousands of
operations for the nonlinear full car) in up to a dozen sets of variables and
substitutes the operating point.  sympy spends most of that time in the
product rule and in assumption queries; symengine, a compiled CAS, takes the
same derivatives in a fraction of it (measured in
``benchmarks/bench_linearize.py``).  The result is returned in sympy and is
the sympy route's result exactly:

* only sums, products, powers and the elementary functions of
  :data:`NATIVE` go to symengine, whose derivatives of them are sympy's;
* everything else (``Piecewise``, model laws such as
  :class:`symveh.laws.OneSidedPower`, ``Abs``, floats, ``pi``) stays sympy: it
  enters symengine as a placeholder symbol ``o``, and the chain rule adds
  ``dE/do * do/dv`` with ``do/dv`` by sympy's own rule for that node
  (``Piecewise`` branch by branch, a function by ``fdiff`` and the chain rule,
  their branches and arguments again in symengine; any other node by sympy's
  ``diff``);
* the point is substituted, placeholders are given back their sympy values,
  and every entry is expanded in sympy, as the sympy route does.

symengine's own handling of unknown sympy functions is not used: it treats
them as constants when differentiating.  One difference remains by design:
at a point where an expression is singular (``log(0)`` times a vanishing
factor) sympy's route gives ``nan`` where symengine's may give 0.

Set :data:`USE_SYMENGINE` to False (or pass ``use_symengine=False``) for the
sympy route, which is also the fallback when symengine is not importable.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import sympy as sp

from symveh.replace import xreplace

#: Take Jacobians with symengine where it is importable; False selects the sympy route everywhere.
USE_SYMENGINE: bool = True

se = None  # the symengine module, imported on first use: numeric work never pays its import (half a second)


def symengine_available() -> bool:
    """True when symengine is importable (it is then imported)."""
    global se
    if se is None:
        try:
            import symengine
        except ImportError:  # pragma: no cover - symengine is a dependency; the sympy route remains
            return False
        se = symengine
    return True


#: sympy functions sent to symengine, whose derivatives of them equal sympy's after ``expand``.
NATIVE = ("sin", "cos", "tan", "exp", "log", "sinh", "cosh", "tanh", "asin", "acos", "atan")


def _expand_at(matrix: sp.Matrix, point: Mapping) -> sp.Matrix:
    return matrix.xreplace(point).applyfunc(sp.expand) if point else matrix.applyfunc(sp.expand)


class JacobiansAt:
    """Jacobians of one matrix of expressions at one operating point, in several sets of variables.

    Parameters
    ----------
    exprs : sympy.Matrix
        A column of expressions in plain symbols.
    point : mapping
        Symbol -> value: the operating point (coordinates, rates, inputs).
    early : mapping, optional
        Symbol -> value of variables (rates, inputs) that may be put in before
        differentiating in the others: each Jacobian substitutes those it
        does not differentiate in first, which keeps sympy's expressions small
        (piecewise laws collapse to one branch at rest).
    use_symengine : bool, optional
        Default :data:`USE_SYMENGINE`.

    Notes
    -----
    ``JacobiansAt(e, p)(v)`` is ``expand(jacobian(e, v).xreplace(p))``
    entry by entry, by either route.
    """

    def __init__(self, exprs: sp.Matrix, point: Mapping, early: Mapping | None = None,
                 use_symengine: bool | None = None) -> None:
        self.exprs = exprs
        self.point = dict(point)
        self.early = dict(early or {})
        self.fast = (USE_SYMENGINE if use_symengine is None else use_symengine) and symengine_available()
        if self.fast:
            self._se = _Converted(exprs, self.point)

    def __call__(self, variables: Sequence[sp.Symbol]) -> sp.Matrix:
        """The Jacobian in ``variables`` at the point, expanded (``len(exprs)`` x ``len(variables)``)."""
        variables = list(variables)
        if not variables or not self.exprs.rows:
            return sp.zeros(self.exprs.rows, len(variables))
        early = {v: x for v, x in self.early.items() if v not in set(variables)}
        if not self.fast:
            return _expand_at(self.exprs.xreplace(early).jacobian(variables), self.point)
        return self._se.jacobian(variables, early)


    def is_affine(self, linear: sp.Matrix) -> bool:
        """True when every expression is its value at the point plus ``linear`` (``expand`` of the rest is zero).

        ``linear`` holds the Jacobians times the deviations from the point.
        """
        if self.fast:
            return all(self._se.row_is_affine(i, self.exprs[i], linear[i]) for i in range(self.exprs.rows))
        base = self.exprs.xreplace(self.point)
        return all(sp.expand(e - y - b) == 0 for e, y, b in zip(self.exprs, linear, base))


#: Marks, in a conversion's memo, that the result may not be in sympy's expanded form yet.
_UNEXPANDED = object()


class _Converted:
    """The expressions in symengine, with the point and the placeholders of the nodes that stay sympy.

    A node that holds a variable of the point has its value there (expanded, in symengine) in
    ``self.at``; what remains after that substitution are nodes free of the variables, each standing
    for its expanded self.
    """

    def __init__(self, exprs: sp.Matrix, point: dict) -> None:
        self.point = point
        self.variables = frozenset(point)
        self.native = {getattr(sp, name): getattr(se, name) for name in NATIVE}
        self.back_native = {name: getattr(sp, name) for name in NATIVE}
        self.memo: dict[sp.Expr, object] = {}
        self.values: dict[se.Symbol, sp.Expr] = {}   # symbol or placeholder -> the sympy it stands for
        self.dummies: dict[se.Symbol, sp.Dummy] = {}  # placeholder of an atom-like node -> a sympy stand-in
        self.held: dict[se.Symbol, tuple[sp.Expr, frozenset]] = {}  # placeholder -> node, its free symbols
        self.at = se.DictBasic()  # subs with a DictBasic: 6 us a call, with a dict of 80 entries 90 us
        self.inside: dict[object, tuple] = {}         # symengine expression -> the placeholders in it
        self.gradients: dict[tuple[object, se.Symbol], object] = {}
        self.rates: dict[tuple, object] = {}
        self._conditions: dict[sp.Expr, list] = {}     # a Piecewise node -> its branches kept at the point
        self._at_nodes: dict[sp.Expr, sp.Expr] = {}    # a node -> the node at the point
        self._point_memo: dict = {}                    # xreplace's memo for the point
        self.rows = [self.convert(e) for e in exprs]
        self.at.update({self.convert(s): self.convert(sp.sympify(v)) for s, v in point.items()})

    def convert(self, expr: sp.Expr):
        """``expr`` in symengine; what symengine should not differentiate becomes a placeholder."""
        done = self.memo.get(expr)
        if done is not None:
            return done
        if expr.is_Symbol:
            out = se.Symbol(f"_v{len(self.values)}")
            self.values[out] = expr
        elif expr.is_Integer:
            out = se.Integer(int(expr))
        elif expr.is_Rational:
            out = se.Rational(int(expr.p), int(expr.q))
        elif expr.is_Add:
            out = se.Add(*(self.convert(a) for a in expr.args))
        elif expr.is_Mul:
            out = se.Mul(*(self.convert(a) for a in expr.args))
        elif expr.is_Pow:
            out = se.Pow(self.convert(expr.base), self.convert(expr.exp))
        elif type(expr) in self.native and len(expr.args) == 1:
            out = self.native[type(expr)](self.convert(expr.args[0]))
        else:
            out = self._placeholder(expr)
        self.memo[expr] = out
        return out

    def _placeholder(self, node: sp.Expr):
        out = se.Symbol(f"_v{len(self.values)}")
        free = frozenset(node.free_symbols)
        self.held[out] = (node, free)
        if free & self.variables:
            self.values[out] = node
            # Its own nodes are expanded when they get their placeholders; symengine expands the rest.
            self.at[out] = self.convert(self._node_at_point(node))
        else:
            value = self.values[out] = sp.expand(node)
            if isinstance(value, (sp.Function, sp.NumberSymbol)):  # an atom to sympy's expand: a stand-in will do
                self.dummies[out] = sp.Dummy()
        return out

    def jacobian(self, variables: list[sp.Symbol], early: dict) -> sp.Matrix:
        columns = [[self._back(self.derivative(row, v, early)) for row in self.rows] for v in variables]
        # One Matrix from a list: setting entries one by one costs sympy a check per entry.
        return sp.Matrix(len(self.rows), len(variables), [c[i] for i in range(len(self.rows)) for c in columns])

    def derivative(self, expr, v: sp.Symbol, early: dict):
        """``d expr / dv`` in symengine, still to be taken to the point (``self.at``).

        The chain rule passes through each placeholder ``o`` whose node holds ``v``:
        ``d expr / do`` times the node's own rate at the point.
        """
        out = expr.diff(self.convert(v))  # v may sit only inside nodes that stay sympy
        for o in self._placeholders(expr):
            node, free = self.held[o]
            if v not in free:
                continue
            rate = self._node_rate(node, v, early)
            if rate is not None:
                key = (expr, o)
                if key not in self.gradients:
                    self.gradients[key] = expr.diff(o)
                out += self.gradients[key] * rate
        return out

    def _placeholders(self, expr) -> tuple:
        found = self.inside.get(expr)
        if found is None:
            found = self.inside[expr] = tuple(s for s in expr.free_symbols if s in self.held)
        return found

    def _node_rate(self, node: sp.Expr, v: sp.Symbol, early: dict):
        """``d node / dv`` at the point, in symengine (None when it is zero), taken as sympy would.

        ``Piecewise`` differentiates branch by branch and a function of
        sympy's generic kind by ``fdiff`` and the chain rule, both with the
        branches and arguments in symengine; any other node is differentiated
        by sympy itself.
        """
        key = (node, v, tuple(early))
        if key in self.rates:
            return self.rates[key]
        if isinstance(node, sp.Piecewise):
            branches = self._branches_at_point(node)
            rates = [(self._at_point(self.derivative(self.convert(node.args[k].expr), v, early)), c)
                     for k, c in branches]
            # Piecewise returns the expression of a lone branch whose condition is true, as is.
            rate = rates[0][0] if len(rates) == 1 and rates[0][1] is sp.true else sp.Piecewise(*rates)
        elif isinstance(node, sp.Function) and type(node)._eval_derivative is sp.Function._eval_derivative:
            at = self._node_at_point(node)
            terms = []
            for i, arg in enumerate(node.args, 1):
                da = self._at_point(self.derivative(self.convert(arg), v, early))
                if da != 0:
                    # fdiff at the point: of the node there when it is still the same function (cheaper)
                    slope = at.fdiff(i) if type(at) is type(node) else xreplace(node.fdiff(i), self.point, self._point_memo)
                    terms.append(slope * da)
            rate = sp.Add(*terms)
        else:
            rate = xreplace(xreplace(node, early).diff(v), self.point, self._point_memo)
        out = self.rates[key] = None if rate == 0 else self.convert(rate)
        return out

    def _branches_at_point(self, node: sp.Piecewise) -> list[tuple[int, sp.Basic]]:
        """The branches of ``node`` that Piecewise keeps at the point: index and condition there.

        As ``Piecewise`` itself does, a branch whose condition is false there is dropped, and so is
        every branch after the first whose condition is true.
        """
        kept = self._conditions.get(node)
        if kept is None:
            kept = []
            for k, (_, condition) in enumerate(node.args):
                condition = xreplace(condition, self.point, self._point_memo)
                if condition is sp.false:
                    continue
                kept.append((k, condition))
                if condition is sp.true:
                    break
            self._conditions[node] = kept
        return kept

    def _node_at_point(self, node: sp.Expr) -> sp.Expr:
        at = self._at_nodes.get(node)
        if at is None:
            branches = self._branches_at_point(node) if isinstance(node, sp.Piecewise) else ()
            if len(branches) == 1 and branches[0][1] is sp.true:
                # What Piecewise returns when one branch holds there: that branch's expression at the point
                # (without building the others).
                at = xreplace(node.args[branches[0][0]].expr, self.point, self._point_memo)
            else:
                at = xreplace(node, self.point, self._point_memo)
            self._at_nodes[node] = at
        return at

    def row_is_affine(self, row: int, plain: sp.Expr, linear: sp.Expr) -> bool:
        """Whether ``plain`` (row ``row`` in sympy) less its value at the point and ``linear`` expands to zero.

        symengine decides when the row's nodes do not vary; otherwise (and to add up floats, which stay
        placeholders) sympy expands, as its own route does.
        """
        expr = self.rows[row]
        if any(self.held[o][1] & self.variables for o in self._placeholders(expr)):
            return sp.expand(plain - linear - plain.xreplace(self.point)) == 0
        rest = se.expand(expr - expr.subs(self.at) - self.convert(linear))
        if rest == 0:
            return True
        if not any(s in self.held for s in rest.free_symbols):
            return False
        return sp.expand(self._to_sympy(rest, {}, stand_ins=False)) == 0

    def _at_point(self, expr) -> sp.Expr:
        expr = expr.subs(self.at)
        return sp.S.Zero if expr == 0 else self._to_sympy(expr, {}, stand_ins=False)

    def _back(self, expr) -> sp.Expr:
        """A symengine result at the point, in sympy and expanded as sympy's ``expand`` would.

        symengine expands first (fast); sympy's expand then finishes (the
        power_exp hint, function arguments) on stand-ins for the nodes, which
        are atoms to it and already expanded inside, and only when the result
        holds something it would change: a sum of products of symbols,
        stand-ins, positive integer powers and functions of symbols is
        already expanded.  Then the nodes go in directly, which builds what
        putting them in for their stand-ins would (the same constructors on
        the same arguments), without the second pass.
        """
        expr = se.expand(expr.subs(self.at))
        if expr == 0:
            return sp.S.Zero
        memo = {}
        plain = self._to_sympy(expr, memo, stand_ins=False)
        if not memo.pop(_UNEXPANDED, False):
            return plain
        plain = sp.expand(self._to_sympy(expr, {}, stand_ins=True))
        back = {d: self.values[o] for o, d in self.dummies.items()}
        return plain.xreplace(back) if plain.free_symbols & set(back) else plain

    def _to_sympy(self, expr, memo: dict, stand_ins: bool) -> sp.Expr:
        done = memo.get(expr)
        if done is not None:
            return done
        if expr.is_Symbol:
            out = self.dummies[expr] if stand_ins and expr in self.dummies else self.values[expr]
        elif expr.is_Integer:
            out = sp.Integer(int(expr))
        elif expr.is_Rational:
            p, q = expr.get_num_den()
            out = sp.Rational(int(p), int(q))
        elif expr.is_Add:
            out = sp.Add(*(self._to_sympy(a, memo, stand_ins) for a in expr.args))
        elif expr.is_Mul:
            out = sp.Mul(*(self._to_sympy(a, memo, stand_ins) for a in expr.args))
        elif expr.is_Pow:
            base, exp = expr.args
            if not (exp.is_Integer and (int(exp) > 0 or base.is_Symbol)):
                memo[_UNEXPANDED] = True  # sympy's expand has work here (power_exp, a denominator's expansion)
            out = sp.Pow(self._to_sympy(base, memo, stand_ins), self._to_sympy(exp, memo, stand_ins))
        elif not expr.free_symbols:  # a constant symengine made (E from exp(1), say): its own conversion
            out = sp.sympify(expr)
        else:  # one of NATIVE: nothing else is ever sent to symengine
            arg = expr.args[0]
            if not arg.is_Symbol:
                memo[_UNEXPANDED] = True  # sympy's deep expand goes into the argument (and log's)
            out = self.back_native[type(expr).__name__](self._to_sympy(arg, memo, stand_ins))
        memo[expr] = out
        return out
