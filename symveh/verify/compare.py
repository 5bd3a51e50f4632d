"""Symbolic and numeric comparison of a hand-derived expression with its target, and the verdict.

:func:`verify` proves equality symbolically when it can, falls back to random
physical parameter points when simplification is inconclusive, and reports a
factor, a differing point and the missing, extra or differing terms.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import sympy as sp

from symveh.derivation import Derivation, derive
from symveh.errors import SymvehError
from symveh.model import Model
from symveh.transfer import s
from symveh.verify.budget import MEMORY_LIMIT, TIME_LIMIT, BudgetExceeded, run_bounded
from symveh.verify.parse import _show, parse_expression
from symveh.verify.targets import LAMBDA, Target, resolve_target

#: Expressions with more operations than this skip ``simplify`` (it can take minutes);
#: their equality then rests on ``expand``/``cancel`` or on the numeric check.
SIMPLIFY_MAX_OPS = 600

#: Random physical points the numeric check compares at: fewer finite ones and it cannot decide.
NUMERIC_POINTS = 6

#: Random points tried, at most, to find NUMERIC_POINTS where both sides are finite.
NUMERIC_TRIES = 4 * NUMERIC_POINTS

_NOT_FINITE = (sp.nan, sp.zoo, sp.oo, -sp.oo)

#: Relative size below which a numeric difference counts as zero (30-digit arithmetic).
NUMERIC_TOL = 1e-12


@dataclass(frozen=True)
class Verdict:
    """The outcome of :func:`verify`.

    Attributes
    ----------
    model, target, description, text : str
        The model's name, the target (normalized), what it is, the expression as typed.
    status : str
        ``equal``, ``factor`` (equal up to :attr:`factor`), ``not_equal`` or
        ``undecided`` (too complex to check within the budget, or too few
        random points where both sides are finite; :attr:`reason` says which).
    proof : str
        ``symbolic``, ``numeric`` (symbolic simplification was inconclusive and
        the numeric check at random physical points decided) or ``none``.
    yours, derived : sympy.Expr
        The parsed expression and the derived one (for an equation, ``lhs - rhs``);
        ``yours`` is None when the check ran out of time or memory.
    factor : sympy.Expr or None
        ``yours / derived`` when it is free of the target's variables.
    difference : sympy.Expr or None
        ``yours - derived`` simplified (when not equal).
    point : dict or None
        Parameter (and signal, ``s``) values where the two differ.
    values : tuple or None
        ``(yours, derived)`` at :attr:`point`.
    terms : tuple of str
        Missing, extra and differing terms.
    notes : tuple of str
        What the check could not do, or how it decided.
    scale_free : bool
        True when the target is unchanged by a nonzero factor (then ``factor``
        still exits 0).
    kind : str
        The target's kind (see :class:`Target`).
    compared : int
        Random points where both sides were finite and compared (0 for a symbolic proof).
    reason : str
        Why the verdict is ``undecided`` (one sentence), else empty.
    """

    model: str
    target: str
    description: str
    text: str
    status: str
    proof: str
    yours: sp.Expr | None
    derived: sp.Expr
    factor: sp.Expr | None = None
    difference: sp.Expr | None = None
    point: dict | None = None
    values: tuple | None = None
    terms: tuple = ()
    notes: tuple = ()
    scale_free: bool = False
    kind: str = "expression"
    compared: int = 0
    reason: str = ""

    @property
    def equal(self) -> bool:
        """True when equal, or equal up to a factor for a scale-free target."""
        return self.status == "equal" or (self.status == "factor" and self.scale_free)

    @property
    def sign_error(self) -> bool:
        """True when yours is the derived value with its sign flipped (and the sign matters)."""
        return self.status == "factor" and not self.scale_free and self.factor == -1

    @property
    def exit_code(self) -> int:
        """0 when :attr:`equal`, 2 when undecided, else 1 (the command line's status)."""
        if self.status == "undecided":
            return 2
        return 0 if self.equal else 1

    def describe(self) -> str:
        """A few lines for people."""
        head = f"{self.model} {self.target}: {self.description}"
        if self.status == "undecided":
            return f"{self.model} {self.target}: UNDECIDED: {self.reason}"
        lines = [head]
        how = "proved symbolically" if self.proof == "symbolic" else \
            f"numerically, at {self.compared or NUMERIC_POINTS} random physical parameter points"
        if self.status == "equal":
            lines.append(f"EQUAL ({how}).")
        elif self.sign_error:
            lines.append(f"NOT EQUAL: A SIGN ERROR ({how}): yours = -(derived).")
            lines.append(f"  derived:              {_short(self.derived)}")
        elif self.status == "factor":
            name = _factor_name(self.factor)
            same = " (the same equation)" if self.scale_free else ""
            lines.append(f"EQUAL UP TO {name}{same} ({how}): yours = ({_show(self.factor)}) x derived.")
        else:
            lines.append("NOT EQUAL.")
            if self.kind != "frequency":
                lines.append(f"  derived:              {_short(self.derived)}")
            lines.append(f"  yours:                {_short(self.yours)}")
            if self.difference is not None:
                lines.append(f"  yours - derived:      {_short(self.difference)}")
            if self.point is not None and self.values is not None:
                pt = ", ".join(f"{k}={_num(v)}" for k, v in self.point.items())
                a, b = self.values
                lines.append(f"  at {pt}: yours {_num(a)}, derived {_num(b)}, difference {_num(a - b)}")
            lines += [f"  {_short(t)}" for t in self.terms]
        lines += [f"note: {n}" for n in self.notes]
        return "\n".join(lines)

    def to_json(self) -> dict:
        """JSON-ready data (expressions in sympy syntax)."""
        return {
            "model": self.model, "target": self.target, "description": self.description, "expression": self.text,
            "status": self.status, "equal": self.equal, "sign_error": self.sign_error, "proof": self.proof,
            "yours": None if self.yours is None else _show(self.yours),
            "derived": None if self.derived is None else _show(self.derived),
            "factor": None if self.factor is None else _show(self.factor),
            "difference": None if self.difference is None else _show(self.difference),
            "point": None if self.point is None else {k: _jsonable(v) for k, v in self.point.items()},
            "values": None if self.values is None else [_jsonable(v) for v in self.values],
            "terms": list(self.terms), "notes": list(self.notes),
            "compared_points": self.compared, "reason": self.reason or None,
        }

    def _repr_markdown_(self) -> str:
        """Jupyter: the verdict in words with both expressions typeset (:mod:`symveh.rich_display`)."""
        from symveh.rich_display import verdict_markdown

        return verdict_markdown(self)


def _short(thing: object, limit: int = 300) -> str:
    text = _show(thing)
    return text if len(text) <= limit else text[:limit] + f" ... ({len(text)} characters)"


def _jsonable(v: complex) -> float | list[float]:
    v = complex(v)
    return v.real if v.imag == 0 else [v.real, v.imag]


def _num(v: complex) -> str:
    v = complex(v)
    if v.imag == 0:
        return f"{v.real:.6g}"
    return f"({v.real:.6g}{v.imag:+.6g}j)"


def _factor_name(factor: sp.Expr) -> str:
    if factor == -1:
        return "A SIGN (factor -1)"
    if factor.is_number:
        return f"A NUMERIC FACTOR {factor}"
    return f"A FACTOR {factor}"


def _is_zero(expr: sp.Expr) -> bool | None:
    """True or False when symbolic algebra decides, None when inconclusive.

    ``cancel`` decides for rational functions of the symbols; beyond them
    (square roots, functions) a ``simplify`` that does not reach zero proves
    nothing, and one that is skipped for size neither.
    """
    e = sp.expand(expr)
    if e == 0:
        return True
    e = sp.cancel(sp.together(e))
    if e == 0:
        return True
    if e.is_rational_function():
        return False
    if sp.count_ops(e) > SIMPLIFY_MAX_OPS:
        return None
    return True if sp.simplify(e) == 0 else None


@dataclass(frozen=True)
class _Frame:
    """The setting a comparison happens in: fixed parameter values and the stiffness sign convention.

    ``flip`` rewrites a derived expression (in the model's derivative
    convention) for positive cornering stiffnesses; ``fixed`` then holds the
    values of ``settings`` in the user's convention.
    """

    fixed: dict
    flip: dict
    positive: frozenset
    notes: tuple[str, ...]
    label: str
    stiffnesses: frozenset = frozenset()
    convention_note: str = ""

    def notes_for(self, tgt: Target) -> list[str]:
        """The notes a verdict on ``tgt`` carries (the convention only where stiffnesses appear)."""
        uses = bool(tgt.expr.free_symbols & self.stiffnesses) or self.flip
        return ([self.convention_note] if self.convention_note and uses else []) + list(self.notes)

    def rewrite(self, expr: sp.Expr) -> sp.Expr:
        """``expr`` (derived) in the user's convention, with the fixed values put in."""
        return expr.xreplace(self.flip).xreplace(self.fixed) if (self.flip or self.fixed) else expr

    def apply(self, tgt: Target) -> Target:
        """The target rewritten in this frame."""
        if not (self.flip or self.fixed):
            return tgt
        expr = self.rewrite(tgt.expr)
        if expr.has(*_NOT_FINITE):
            raise SymvehError(f"{tgt.name} is undefined with {self.label} (a division by zero); set another value.")
        others = tuple((name, self.rewrite(alt)) for name, alt in tgt.alternatives)
        described = tgt.description + (f", with {self.label}" if self.fixed else "")
        return dataclasses.replace(tgt, expr=expr, alternatives=others, description=described)


def _frame(model: Model, settings: Mapping[str, object] | None, convention: str) -> _Frame:
    """The frame of a :func:`verify` call, its inputs checked."""
    from symveh.handling.conventions import CONVENTIONS, check_convention, handling_parameters, stiffness_names
    from symveh.numeric.parameters import parameter_values

    check_convention(convention)
    stiffnesses = stiffness_names(model)
    if convention != "derivative" and not stiffnesses:
        raise SymvehError(f"convention {convention!r} is about cornering stiffnesses, and {model.name!r} declares "
                          "no axle; leave the convention out.")
    flipped = frozenset(model.param(n).symbol for n in stiffnesses) if convention == "positive" else frozenset()
    settings = dict(settings or {})
    fixed = {}
    if settings:
        for name in settings:
            model.param(name)  # an unknown name is one clear sentence
        values = handling_parameters(model, settings, convention) if stiffnesses else parameter_values(model, settings)
        for name in settings:
            symbol = model.param(name).symbol
            value = -values[name] if symbol in flipped else values[name]
            fixed[symbol] = sp.Rational(repr(float(value)))
    label = ", ".join(f"{k.name} = {float(v):.6g} {model.param(k.name).unit}" for k, v in fixed.items())
    note = f"cornering stiffnesses read in the {convention} convention ({CONVENTIONS[convention]})" if stiffnesses else ""
    notes = (f"compared with {label} in both expressions",) if fixed else ()
    return _Frame(fixed, {c: -c for c in flipped}, flipped, notes, label,
                  frozenset(model.param(n).symbol for n in stiffnesses), note)


def _simplified(expr: sp.Expr) -> sp.Expr:
    e = sp.cancel(sp.together(sp.expand(expr)))
    if sp.count_ops(e) <= SIMPLIFY_MAX_OPS:
        e = sp.simplify(e)
    return sp.factor_terms(e)


def _random_values(model: Model, variables: tuple, rng: np.random.Generator,
                   positive: frozenset = frozenset()) -> dict:
    """A physical point: parameters within [0.5, 2] x their default (sign by constraint), 3 digits.

    Parameters in ``positive`` are positive whatever their constraint (the
    cornering stiffnesses read in the positive convention).
    """
    point: dict = {}
    for p in model.params:
        scale = abs(p.default) if p.default != 0 else 1.0
        value = float(f"{scale * rng.uniform(0.5, 2.0):.3g}")
        point[p.symbol] = -value if p.constraint == "negative" and p.symbol not in positive else value
    for v in variables:
        if v == s:
            point[v] = complex(float(f"{rng.uniform(0.2, 2.0):.3g}"), float(f"{rng.uniform(1.0, 20.0):.3g}"))
        elif v != LAMBDA:
            point[v] = float(f"{rng.normal():.3g}")
    return point


def _exact(value: float | complex) -> sp.Expr:
    value = complex(value)
    re_, im_ = sp.Rational(repr(value.real)), sp.Rational(repr(value.imag))
    return re_ + sp.I * im_ if im_ else re_


def _evaluate(expr: sp.Expr, point: dict) -> complex:
    """The value at ``point`` (30 digits), NaN where it overflows a float or is not a number."""
    sub = {k: _exact(v) for k, v in point.items()}
    try:
        value = complex(sp.N(expr.xreplace(sub), 30))
    except (TypeError, ValueError, OverflowError, ZeroDivisionError):
        return complex(math.nan, math.nan)
    return value if np.isfinite(value) else complex(math.nan, math.nan)


def _close(a: complex, b: complex) -> bool:
    return abs(a - b) <= NUMERIC_TOL * max(abs(a), abs(b), 1e-300) or (a == 0 and b == 0)


def _variables(model: Model, *exprs: sp.Expr) -> tuple:
    """The non-parameter symbols of ``exprs`` (signals, ``s``), sorted by name."""
    params = {p.symbol for p in model.params}
    free = set().union(*(e.free_symbols for e in exprs))
    return tuple(sorted(free - params, key=str))


def _numeric_equal(model: Model, yours: sp.Expr, derived: sp.Expr, variables: tuple,
                   seed: int, positive: frozenset = frozenset()) -> tuple[bool, dict | None, tuple | None, int]:
    """Compare at random physical points where both sides are finite.

    Returns (all compared points agree, a differing point or None, its values,
    how many points were compared); up to :data:`NUMERIC_TRIES` points are
    drawn to find :data:`NUMERIC_POINTS` finite ones.
    """
    rng = np.random.default_rng(seed)
    compared = 0
    for _ in range(NUMERIC_TRIES):
        point = _random_values(model, variables, rng, positive)
        a, b = _evaluate(yours, point), _evaluate(derived, point)
        if not np.isfinite(a) or not np.isfinite(b):
            continue
        if not _close(a, b):
            return False, point, (a, b), compared + 1
        compared += 1
        if compared == NUMERIC_POINTS:
            break
    return True, None, None, compared


def _too_few(compared: int) -> str:
    return (f"could not decide: only {compared} of {NUMERIC_TRIES} random physical parameter points gave finite "
            f"values of both sides (overflow or a singularity), and the numeric check needs {NUMERIC_POINTS}; "
            "simplify the expression or compare a part of it")


def _named_point(point: dict) -> dict:
    return {_show(k): v for k, v in point.items()}


def _free_of(expr: sp.Expr, variables: tuple) -> bool:
    return not (expr.free_symbols & set(variables))


def _coefficients(expr: sp.Expr, group_by: tuple) -> dict | None:
    expr = sp.expand(expr)
    gens = [g for g in group_by]
    if not gens:
        return None
    try:
        poly = sp.Poly(expr, *gens)
    except sp.PolynomialError:
        return None
    if not all(c.free_symbols.isdisjoint(gens) for c in poly.coeffs()):
        return None
    return {sp.Mul(*[g**k for g, k in zip(gens, monom)]): sp.expand(c) for monom, c in poly.terms()}


def _term_split(expr: sp.Expr) -> dict:
    out: dict = {}
    for term in sp.Add.make_args(sp.expand(expr)):
        coeff, rest = term.as_coeff_Mul()
        out[rest] = out.get(rest, 0) + coeff
    return {k: v for k, v in out.items() if v != 0}


def _term_report(yours: sp.Expr, derived: sp.Expr, group_by: tuple, label: str = "") -> list[str]:
    """Missing, extra and differing terms, by monomial in ``group_by`` when polynomial in it."""
    prefix = f"{label}: " if label else ""
    cy, cd = _coefficients(yours, group_by), _coefficients(derived, group_by)
    if cy is None or cd is None:
        cy, cd = _term_split(yours), _term_split(derived)
        if len(cy) <= 1 and len(cd) <= 1:
            return []  # one term each: the difference above says it all
        lines = [prefix + line for line in _plain_terms(cy, cd)]
        if len(lines) > 10 or any(len(line) > 300 for line in lines):
            return [f"{prefix}the terms differ too much to list one by one; see the difference"]
        return lines
    lines = []
    for mono in sorted(set(cy) | set(cd), key=lambda x: sp.default_sort_key(x), reverse=True):
        a, b = cy.get(mono, sp.S.Zero), cd.get(mono, sp.S.Zero)
        if sp.expand(a - b) == 0:
            continue
        where = "constant term" if mono == 1 else f"term in {_show(mono)}"
        if a == 0:
            lines.append(f"{prefix}missing {where}: {_show(b * mono)}")
        elif b == 0:
            lines.append(f"{prefix}extra {where}: {_show(a * mono)}")
        elif sp.expand(a + b) == 0:
            lines.append(f"{prefix}{where} has the wrong sign: yours {_show(a * mono)}, derived {_show(b * mono)}")
        else:
            inner = _plain_terms(_term_split(a), _term_split(b))
            lines.append(f"{prefix}{where}: coefficient yours {_show(a)}, derived {_show(b)}"
                         + (f" ({'; '.join(inner)})" if inner and len(inner) <= 4 else ""))
    return lines


def _plain_terms(cy: dict, cd: dict) -> list[str]:
    lines = []
    for rest in sorted(set(cy) | set(cd), key=sp.default_sort_key):
        a, b = cy.get(rest, 0), cd.get(rest, 0)
        if a == b:
            continue
        if a == 0:
            lines.append(f"missing term {_show(b * rest)}")
        elif b == 0:
            lines.append(f"extra term {_show(a * rest)}")
        elif a == -b:
            lines.append(f"term {_show(b * rest)} has the wrong sign")
        else:
            lines.append(f"term {_show(b * rest)}: yours has {_show(a * rest)}")
    return lines


def _align(yours: sp.Expr, derived: sp.Expr, group_by: tuple) -> sp.Expr | None:
    """The factor that makes most of ``yours``' coefficients match (for scale-free targets)."""
    cy, cd = _coefficients(yours, group_by), _coefficients(derived, group_by)
    if not cy or not cd:
        return None
    counts: dict = {}
    for mono in set(cy) & set(cd):
        r = sp.cancel(cy[mono] / cd[mono])
        if _free_of(r, group_by):
            counts[r] = counts.get(r, 0) + 1
    if not counts:
        return None
    best = max(counts.items(), key=lambda kv: (kv[1], -sp.count_ops(kv[0])))[0]
    return None if best == 1 else best


def verify(model: Model, target: str, text: str, *, seed: int = 0, seconds: float = TIME_LIMIT,
           memory: int = MEMORY_LIMIT, settings: Mapping[str, object] | None = None,
           convention: str = "derivative") -> Verdict:
    """Compare a hand-derived expression with what symveh derives.

    Parameters
    ----------
    model : Model
    target : str
        What to compare with (see the module docstring): ``eom:z_s``,
        ``K[0,1]``, ``tf:z_r->travel``, ``charpoly``, ``wn:0``, ...
    text : str
        The expression as a student types it.
    seed : int
        Seed of the random physical points (results are reproducible), 0 or more.
    seconds, memory : float, int
        The budget of the comparison: CPU seconds (user + system; time spent
        waiting for a core on a busy machine does not count) and bytes of
        memory beyond what the process already holds (parsing and comparison
        run in a forked worker, see :mod:`symveh.verify.budget`, with a
        wall-clock backstop of :func:`symveh.cpu_budget.wall_backstop`; the
        target is derived before, outside the budget).  Beyond it the verdict
        is ``undecided``.
    settings : mapping, optional
        Parameter name -> value (a number, or a string with a unit) fixed in
        both sides before comparing: ``{"c_t": 0}`` compares with the
        textbook form without tyre damping.
    convention : {"derivative", "positive"}
        For a model with axles: the sign convention of the cornering
        stiffnesses in ``text`` (and ``settings``).  ``"positive"`` (Gillespie,
        Wong) compares with the target rewritten for positive stiffnesses;
        the verdict notes the convention it used.

    Returns
    -------
    Verdict

    Raises
    ------
    SymvehError
        An unknown target, a malformed, unsafe or oversized expression, a bad
        seed or budget.

    Examples
    --------
    >>> from symveh import load_model
    >>> v = verify(load_model("smd"), "wn", "sqrt(k/m)")
    >>> v.status, v.proof
    ('equal', 'symbolic')
    """
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise SymvehError(f"seed {seed!r} is not a non-negative integer; give --seed 0 or another whole number >= 0.")
    if not (isinstance(seconds, (int, float)) and math.isfinite(seconds) and seconds > 0):
        raise SymvehError(f"time limit {seconds!r} is not a positive number of CPU seconds; give e.g. 5.")
    if not (isinstance(memory, int) and memory > 0):
        raise SymvehError(f"memory limit {memory!r} is not a positive number of bytes; give e.g. {MEMORY_LIMIT}.")
    d = derive(model)
    tgt = resolve_target(d, target)  # the model's own work, outside the budget of the comparison
    frame = _frame(model, settings, convention)
    tgt = frame.apply(tgt)
    try:
        return run_bounded(lambda: _verify(d, tgt, text, int(seed), frame), seconds=seconds, memory=memory)
    except BudgetExceeded as exc:
        reason = _budget_reason(exc, seconds, memory)
        return Verdict(model=model.name, target=tgt.name, description=tgt.description, text=text, status="undecided",
                       proof="none", yours=None, derived=tgt.expr, reason=reason)


def _budget_reason(exc: BudgetExceeded, seconds: float, memory: int) -> str:
    """Why a comparison that ran out of its budget is undecided (one sentence)."""
    if exc.resource == "wall":  # it waited instead of computing (a lock inherited at the fork); not a busy machine
        spent = "" if exc.used is None else f" after only {exc.used:.1f} of its {seconds:g} CPU seconds"
        return (f"the check stopped at its wall-clock backstop of {exc.limit:g} s{spent}: it waited instead of "
                "computing; run it again from a fresh process, or raise the budget (--timeout)")
    limit = f"within {seconds:g} CPU seconds" if exc.resource == "cpu" else f"within {memory / 2**20:.0f} MB of memory"
    return (f"too complex to check {limit}; simplify the expression by hand, compare a part of it "
            "or raise the budget (--timeout)")


def _verify(d: Derivation, tgt: Target, text: str, seed: int, frame: _Frame) -> Verdict:
    """:func:`verify` without its budget, in the frame (settings, convention) of the call."""
    model = d.model
    yours = parse_expression(text, tgt.namespace, equation=tgt.scale_free).xreplace(frame.fixed)
    if tgt.kind == "frequency":
        return _verify_frequency(d, tgt, text, yours, seed, frame)
    derived = tgt.expr
    base = dict(model=model.name, target=tgt.name, description=tgt.description, text=text,
                yours=yours, derived=derived, scale_free=tgt.scale_free, kind=tgt.kind)
    variables = _variables(model, yours, derived)
    notes: list[str] = frame.notes_for(tgt)

    if tgt.kind == "rational":
        ny, dy = sp.fraction(sp.together(yours))
        nd, dd = sp.fraction(sp.together(derived))
        zero = _is_zero(ny * dd - dy * nd)
    else:
        zero = _is_zero(yours - derived)
    if zero:
        return Verdict(status="equal", proof="symbolic", notes=tuple(notes), **base)

    factor = _factor(yours, derived, variables, parameters_allowed=bool(tgt.group_by))
    if factor is not None:
        if tgt.scale_free:
            notes.append("an equation or characteristic polynomial multiplied by a nonzero factor is unchanged")
        elif factor == -1 and not frame.flip and tgt.expr.free_symbols & frame.stiffnesses:
            notes.append("a sign flipped in an expression of cornering stiffnesses is often the other convention: "
                         "with positive C_F, C_R give --convention positive")
        return Verdict(status="factor", proof="symbolic", factor=factor, notes=tuple(notes), **base)

    same, point, values, compared = _numeric_equal(model, yours, derived, variables, seed, frame.positive)
    if same and zero is None and compared < NUMERIC_POINTS:
        return Verdict(status="undecided", proof="none", compared=compared, reason=_too_few(compared), **base)
    if same and zero is None:
        notes.append("symbolic simplification was inconclusive; the two agree at "
                     f"{compared} random physical parameter points to {NUMERIC_TOL:g} relative")
        return Verdict(status="equal", proof="numeric", compared=compared, notes=tuple(notes), **base)
    if zero is None:
        notes.append("symbolic simplification was inconclusive; the numeric check found a point where they differ")
    if same:
        notes.append(f"the difference is nonzero but below {NUMERIC_TOL:g} relative at every random point tried")
        point, values = None, None

    terms: list[str] = []
    if tgt.kind == "rational":
        terms = _rational_terms(yours, derived)
    elif tgt.scale_free:
        k = _align(yours, derived, tgt.group_by)
        if k is not None:
            notes.append(f"terms compared after dividing yours by {k}, which makes most coefficients match")
            terms = _term_report(sp.expand(yours / k), derived, tgt.group_by)
        else:
            terms = _term_report(yours, derived, tgt.group_by)
    else:
        terms = _term_report(yours, derived, tgt.group_by)
    if point is not None:
        mine = values[0]
        terms += [f"yours equals {label} at this point" for label, alt in tgt.alternatives
                  if _close(mine, _evaluate(alt, point))]
    return Verdict(status="not_equal", proof="symbolic" if zero is False else "numeric",
                   difference=_simplified(yours - derived), point=None if point is None else _named_point(point),
                   values=values, compared=compared,
                   terms=tuple(terms), notes=tuple(notes), **base)


def _factor(yours: sp.Expr, derived: sp.Expr, variables: tuple, *, parameters_allowed: bool) -> sp.Expr | None:
    """``yours / derived`` when it is a nonzero number, or parameter-only and ``parameters_allowed``.

    For a target in parameters only (a matrix entry) any two expressions have
    a parameter-only ratio, so only a number counts there as "a factor".
    """
    if derived == 0 or yours == 0:
        return None
    ratio = sp.cancel(sp.together(yours / derived))
    if ratio == 0 or ratio.has(*_NOT_FINITE) or not _free_of(ratio, variables):
        return None
    if ratio.is_number:
        return ratio
    if not parameters_allowed:
        return None
    return sp.factor(ratio) if sp.count_ops(ratio) <= SIMPLIFY_MAX_OPS else ratio


def _rational_terms(yours: sp.Expr, derived: sp.Expr) -> list[str]:
    ny, dy = (sp.expand(x) for x in sp.fraction(sp.together(yours)))
    nd, dd = (sp.expand(x) for x in sp.fraction(sp.together(derived)))
    k = sp.cancel(dy / dd)
    if _free_of(k, (s,)):
        lines = ["denominators agree" + ("" if k == 1 else f" up to the factor {k}; numerators compared after "
                                         "dividing yours by it")]
        return lines + _term_report(sp.expand(ny / k), nd, (s,), "numerator")
    lines = []
    kd = _align(dy, dd, (s,))
    if kd is not None:
        lines.append(f"denominators compared after dividing yours by {kd}")
        dy, ny = sp.expand(dy / kd), sp.expand(ny / kd)
    lines += _term_report(dy, dd, (s,), "denominator")
    lines += _term_report(ny, nd, (s,), "numerator")
    lines.append("(if you cancelled a common factor of numerator and denominator, compare the ratios, not the terms)")
    return lines


def _verify_frequency(d: Derivation, tgt: Target, text: str, yours: sp.Expr, seed: int, frame: _Frame) -> Verdict:
    """A natural frequency: a root of det(K - w^2 M); its rank checked at random points."""
    model = d.model
    base = dict(model=model.name, target=tgt.name, description=tgt.description, text=text,
                yours=yours, derived=tgt.expr, scale_free=False, kind=tgt.kind)
    residual = tgt.expr.xreplace({LAMBDA: yours**2})
    root = _is_zero(residual)
    rng = np.random.default_rng(seed)
    notes = frame.notes_for(tgt)
    params = [p.symbol for p in model.params]
    M = sp.lambdify(params, frame.rewrite(d.linear.M), "numpy")
    K = sp.lambdify(params, frame.rewrite(d.linear.K), "numpy")
    import scipy.linalg

    compared = 0
    for _ in range(NUMERIC_TRIES):
        if compared == NUMERIC_POINTS:
            break
        point = _random_values(model, (), rng, frame.positive)
        args = [point[p] for p in params]
        w = np.sort(np.sqrt(np.clip(scipy.linalg.eigvals(np.asarray(K(*args), float), np.asarray(M(*args), float)).real,
                                    0, None)))
        mine = _evaluate(yours, point)
        if not (np.isfinite(mine) and np.all(np.isfinite(w))):
            continue
        compared += 1
        hits = [i for i, wi in enumerate(w) if abs(mine - wi) <= 1e-9 * max(abs(wi), 1e-300)]
        want = hits and (tgt.index is None or tgt.index in hits)
        if not want:
            i = int(np.argmin(np.abs(w - mine))) if tgt.index is None else tgt.index
            terms = [f"the natural frequencies at this point are {', '.join(f'{x:.6g}' for x in w)} rad/s"]
            if hits:
                terms.append(f"yours is natural frequency number {hits[0]}, not {tgt.index}")
            return Verdict(status="not_equal", proof="numeric", point=_named_point(point), values=(mine, w[i]),
                           compared=compared, terms=tuple(terms), notes=tuple(notes), **base)
    if root and tgt.index is None:
        return Verdict(status="equal", proof="symbolic", notes=tuple(notes), **base)
    if compared < NUMERIC_POINTS:
        return Verdict(status="undecided", proof="none", compared=compared, reason=_too_few(compared), **base)
    if root:
        if tgt.index is not None:
            notes.append(f"proved symbolically to be a root of det(K - w^2 M) = 0; its rank ({tgt.index}) "
                         f"checked at {NUMERIC_POINTS} random physical points")
        return Verdict(status="equal", proof="symbolic", notes=tuple(notes), **base)
    notes.append("symbolic simplification was inconclusive; the value matches at "
                 f"{compared} random physical parameter points")
    return Verdict(status="equal", proof="numeric", compared=compared, notes=tuple(notes), **base)

