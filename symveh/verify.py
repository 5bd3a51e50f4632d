"""Check hand algebra against what symveh derives.

:func:`verify` takes a model, a *target* (what to compare with) and an
expression typed the way a student writes it, and returns a :class:`Verdict`:

- **equal**: the difference simplifies to zero (a symbolic proof), or, when
  simplification is inconclusive, it vanishes at random physical parameter
  points (a numeric check, and the verdict says so);
- **equal up to a factor**: the ratio simplifies to a number, a sign or a
  parameter-only expression, which is named;
- **not equal**: the simplified difference, a concrete parameter point where
  the two differ and by how much, and the missing, extra or differing terms.

Targets
-------
``eom:Q``
    The equation of motion of coordinate ``Q`` (Newton form, which symveh proves
    equal to the Lagrange form).  Type an equation ``lhs = rhs`` or an
    expression meaning ``expression = 0``.  An equation multiplied through by a
    nonzero factor (a sign, a mass) is the same equation.
``T``, ``V``, ``D``
    Kinetic energy, potential energy, Rayleigh dissipation function.
``M[i,j]``, ``C[i,j]``, ``K[i,j]``, ``B0[i,j]``, ``B1[i,j]``
    Entries of ``M q'' + C q' + K q = B0 u + B1 u'``; indices count from 0 or
    name the coordinate (row, and column of M, C, K) and the input (column of
    B0, B1): ``K[z_s,z_u]``.
``A[i,j]``, ``B[i,j]``, ``C_ss[i,j]``, ``D_ss[i,j]``
    Entries of the state space ``x' = A x + B u``, ``y = C x + D u`` (indices
    may name states, inputs and outputs).
``tf:IN->OUT``
    The transfer function ``OUT/IN`` as a ratio of polynomials in ``s``.
``dc:IN->OUT``
    Its static (DC) gain, the transfer function at ``s = 0``.
``charpoly``
    The characteristic polynomial ``det(M s^2 + C s + K)``, up to a nonzero
    factor (type it as a polynomial in ``s`` or as ``... = 0``).
``wn``, ``wn:i``
    An undamped natural frequency [rad/s], or the ``i``-th in ascending order
    (from 0).
``zeta``, ``wd``
    Damping ratio and damped natural frequency of a one-degree-of-freedom model.

Model-specific targets (for instance a bicycle model's stability derivative
``N_r``) are added with :func:`register_target`; ``quarter_car`` carries
``ride_rate`` this way.

Expressions
-----------
Use the model's own symbol names, ``s`` for the Laplace variable, ``^`` or
``**`` for powers, and implicit multiplication (``2 k_s (z_u - z_s)``).  A
time derivative is written with primes right after a signal's name:
``z_s'`` is the velocity and ``z_s''`` the acceleration of ``z_s``; an input
may carry one prime (``z_r'``).  Functions: ``sqrt``, ``exp``, ``log``,
``sin``, ``cos``, ``tan``, ``atan``, ``abs``; constants ``pi`` and ``E``
(unless the model names a parameter so).  Decimal numbers are taken as exact
fractions.  Juxtaposition binds like ``*``: ``1/2 m`` is ``m/2``.

The text is never evaluated as Python: it is split into tokens against a
whitelist (numbers, the names above, ``+ - * / ^ ( ) , =`` and primes), and
only then handed to :func:`sympy.parsing.sympy_parser.parse_expr` with a
namespace holding nothing but those names and no builtins.

Examples
--------
>>> from symveh import load_model
>>> from symveh.verify import verify
>>> verify(load_model("quarter_car"), "K[0,1]", "-k_s").status
'equal'
>>> v = verify(load_model("quarter_car"), "K[0,1]", "k_s")
>>> v.status, str(v.factor)
('factor', '-1')
"""

from __future__ import annotations

import re
import tokenize
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import sympy as sp
from sympy.parsing.sympy_parser import (
    auto_number,
    convert_xor,
    implicit_multiplication_application,
    parse_expr,
    rationalize,
)

from symveh.derivation import Derivation, derive
from symveh.errors import SymvehError
from symveh.model import Model
from symveh.transfer import s

#: Longest expression accepted, in characters.
MAX_LENGTH = 2000

#: Functions and constants an expression may use, besides the model's names.
MATH_NAMES: dict[str, sp.Basic] = {
    "sqrt": sp.sqrt, "exp": sp.exp, "log": sp.log, "sin": sp.sin, "cos": sp.cos, "tan": sp.tan,
    "atan": sp.atan, "abs": sp.Abs, "pi": sp.pi, "E": sp.E,
}

#: Expressions with more operations than this skip ``simplify`` (it can take minutes);
#: their equality then rests on ``expand``/``cancel`` or on the numeric check.
SIMPLIFY_MAX_OPS = 600

#: Random physical points the numeric check uses.
NUMERIC_POINTS = 6

#: Relative size below which a numeric difference counts as zero (30-digit arithmetic).
NUMERIC_TOL = 1e-12

_TRANSFORMATIONS = (auto_number, rationalize, implicit_multiplication_application, convert_xor)
_TOKEN = re.compile(
    r"(?P<space>\s+)|(?P<number>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)|(?P<name>[A-Za-z_][A-Za-z0-9_]*)"
    r"|(?P<primes>'+)|(?P<power>\*\*)|(?P<op>[-+*/^(),=])"
)


# ----------------------------------------------------------------------------- namespace and parsing


@dataclass(frozen=True)
class Namespace:
    """The names an expression for one target may use.

    Attributes
    ----------
    names : dict
        Typed name -> sympy object (parameters with their assumptions, ``s``,
        plain symbols of signals).
    primes : dict
        Signal name -> tuple of plain symbols for 1, 2, ... primes
        (``z_s`` -> ``(z_s', z_s'')``).
    what : str
        What the target's expression is written in, for error messages.
    """

    names: dict
    primes: dict
    what: str

    def listing(self) -> str:
        """The usable names, for error messages."""
        names = sorted(self.names, key=str.lower)
        primed = [n + "'" * k for n, syms in self.primes.items() for k in range(1, len(syms) + 1)]
        return ", ".join(names + primed)


def namespace(model: Model, *, signals: bool = False, laplace: bool = False) -> Namespace:
    """Build the namespace for a target.

    Parameters
    ----------
    model : Model
    signals : bool
        Include coordinates and inputs (time domain), with prime notation for
        their derivatives.
    laplace : bool
        Include the Laplace variable ``s``.
    """
    d = derive(model)
    names: dict = {p.name: p.symbol for p in model.params}
    primes: dict = {}
    what = "parameters"
    if signals:
        sym = d.symbols
        for i, q in enumerate(model.coordinates):
            names[q.name] = sym.q[i]
            primes[q.name] = (sym.qd[i], sym.qdd[i])
        for j, u in enumerate(model.inputs):
            names[u.name] = sym.u[j]
            primes[u.name] = (sym.ud[j],)
        what = "parameters, coordinates and inputs"
    if laplace:
        names["s"] = s
        what = "parameters and the Laplace variable s"
    return Namespace(names, primes, what)


def _refuse(text: str, problem: str, ns: Namespace) -> SymvehError:
    return SymvehError(f"cannot read {text!r}: {problem}; an expression may use the {ns.what}: {ns.listing()} "
                       f"(and {', '.join(n for n in MATH_NAMES if n not in ns.names)}).")


def _tokens(text: str, ns: Namespace) -> list[tuple[str, str]]:
    """Split ``text`` into whitelisted tokens or raise naming the first bad one."""
    if len(text) > MAX_LENGTH:
        raise SymvehError(f"expression is {len(text)} characters long; the limit is {MAX_LENGTH}.")
    out: list[tuple[str, str]] = []
    pos = 0
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None:
            ch = text[pos]
            if ch == ".":
                problem = "attribute access ('.') is not allowed"
            elif ch in "[]{}":
                problem = f"'{ch}' is not allowed (use parentheses)"
            else:
                problem = f"character {ch!r} at position {pos} is not allowed"
            raise _refuse(text, problem, ns)
        kind = m.lastgroup
        value = m.group()
        pos = m.end()
        if kind == "space":
            continue
        if kind == "name":
            if "__" in value or value.startswith("_"):
                raise _refuse(text, f"name {value!r} is not allowed", ns)
            if value not in ns.names and value not in MATH_NAMES:
                raise _refuse(text, f"unknown name {value!r}", ns)
        if kind == "primes":
            prev = out[-1] if out else ("", "")
            if prev[0] != "name" or prev[1] not in ns.primes:
                where = f"after {prev[1]!r}" if prev[1] else "at the start"
                raise _refuse(text, f"a prime (') {where} must follow a coordinate or input name directly", ns)
            if len(value) > len(ns.primes[prev[1]]):
                raise _refuse(text, f"{prev[1]}{value} is a higher derivative than the model has", ns)
        if kind == "number" and out and out[-1][0] == "number":
            raise _refuse(text, f"two numbers in a row ({out[-1][1]} {value})", ns)
        out.append((kind, value))
    if not out:
        raise _refuse(text, "it is empty", ns)
    return out


def _parse_side(text: str, tokens: list[tuple[str, str]], ns: Namespace) -> sp.Expr:
    local: dict = {}
    pieces: list[str] = []
    math = {n: f for n, f in MATH_NAMES.items() if n not in ns.names}
    depth = 0
    for i, (kind, value) in enumerate(tokens):
        if kind == "primes":
            base = tokens[i - 1][1]
            internal = f"{base}_p{len(value)}"
            local[internal] = ns.primes[base][len(value) - 1]
            pieces[-1] = internal
            continue
        if kind == "name":
            if value in ns.names:
                internal = f"v_{value}"
                local[internal] = ns.names[value]
            else:
                internal = f"f_{value}"
                local[internal] = math[value]
            pieces.append(internal)
            continue
        if value == "(":
            depth += 1
        elif value == ")":
            depth -= 1
            if depth < 0:
                raise _refuse(text, "a ')' has no matching '('", ns)
        elif value == "," and depth == 0:
            raise _refuse(text, "a ',' outside a function's parentheses", ns)
        pieces.append(value)
    if depth:
        raise _refuse(text, "a '(' is never closed", ns)
    code = " ".join(pieces)
    globals_: dict = {"__builtins__": {}, "Integer": sp.Integer, "Float": sp.Float, "Rational": sp.Rational}
    try:
        expr = parse_expr(code, local_dict=local, global_dict=globals_, transformations=_TRANSFORMATIONS)
    except (SyntaxError, TypeError, ValueError, ZeroDivisionError, tokenize.TokenError) as exc:
        raise _refuse(text, f"it is not a well-formed expression ({type(exc).__name__})", ns) from None
    if not isinstance(expr, sp.Expr):
        raise _refuse(text, "it does not give a single expression", ns)
    return expr


def parse_expression(text: str, ns: Namespace, *, equation: bool = False) -> sp.Expr:
    """Parse a student's expression in a restricted namespace.

    Parameters
    ----------
    text : str
        The expression (``"m_s z_s'' = k_s (z_u - z_s)"`` for an equation).
    ns : Namespace
        The names it may use (see :func:`namespace`).
    equation : bool
        Accept one ``=``; the result is then ``lhs - rhs``.

    Returns
    -------
    sympy.Expr

    Raises
    ------
    SymvehError
        A character, name or construction outside the whitelist, naming it and
        listing the names that may be used.
    """
    tokens = _tokens(text, ns)
    splits = [i for i, tok in enumerate(tokens) if tok == ("op", "=")]
    if splits and not equation:
        raise _refuse(text, "'=' is only for equations (targets eom:Q and charpoly); give an expression", ns)
    if len(splits) > 1:
        raise _refuse(text, "an equation has exactly one '='", ns)
    if splits:
        i = splits[0]
        if i == 0 or i == len(tokens) - 1:
            raise _refuse(text, "one side of the '=' is empty", ns)
        return _parse_side(text, tokens[:i], ns) - _parse_side(text, tokens[i + 1:], ns)
    return _parse_side(text, tokens, ns)


# ----------------------------------------------------------------------------- targets


@dataclass(frozen=True)
class Target:
    """What a student's expression is compared with.

    Attributes
    ----------
    name : str
        The target as typed (``K[0,1]``).
    description : str
        What it is, in words.
    expr : sympy.Expr
        The derived value in plain symbols (for ``kind="frequency"``, the
        polynomial ``det(K - lam M)`` in :data:`LAMBDA`).
    kind : str
        ``expression`` (compared as is), ``equation`` and ``polynomial``
        (equal up to a nonzero factor is the same), ``rational`` (a ratio of
        polynomials in ``s``), ``frequency`` (a root of ``expr`` in ``w^2``).
    namespace : Namespace
        The names the student's expression may use.
    group_by : tuple of sympy.Symbol
        Variables whose monomials organize the term-by-term comparison
        (signals for an equation of motion, ``s`` for polynomials).
    index : int or None
        For ``frequency``: which natural frequency, ascending, or None for any.
    alternatives : tuple of (str, sympy.Expr)
        Related targets a wrong answer may have hit instead (the other natural
        frequencies); a "not equal" verdict names the one that matches.
    """

    name: str
    description: str
    expr: sp.Expr
    kind: str
    namespace: Namespace
    group_by: tuple = ()
    index: int | None = None
    alternatives: tuple = ()

    @property
    def scale_free(self) -> bool:
        """True when a nonzero factor does not change the target (an equation, a characteristic polynomial)."""
        return self.kind in ("equation", "polynomial")


#: The variable of the frequency polynomial ``det(K - LAMBDA M)`` (LAMBDA = w^2).
LAMBDA = sp.Symbol("lambda_w2", positive=True)

Resolver = Callable[[Derivation, re.Match], Target]

_MATRIX = re.compile(r"^(?P<name>M|C|K|B0|B1|A|B|C_ss|D_ss)\[\s*(?P<i>\w+)\s*,\s*(?P<j>\w+)\s*\]$")
_PAIR = r"(?P<input>\w+)\s*->\s*(?P<output>\w+)"


def _index(value: str, names: tuple[str, ...], what: str, target: str) -> int:
    if value.isdigit():
        i = int(value)
        if i >= len(names):
            raise SymvehError(f"index {i} in {target} is out of range; there are {len(names)} {what}: {', '.join(names)}.")
        return i
    if value not in names:
        raise SymvehError(f"{value!r} in {target} does not name one of the {what}: {', '.join(names)}.")
    return names.index(value)


def _matrix_target(d: Derivation, m: re.Match) -> Target:
    model, lin = d.model, d.linear
    coords = tuple(q.name for q in model.coordinates)
    inputs = tuple(u.name for u in model.inputs)
    name = m["name"]
    if name in ("A", "B", "C_ss", "D_ss"):
        ss = d.state_space
        matrix = {"A": ss.A, "B": ss.B, "C_ss": ss.C, "D_ss": ss.D}[name]
        rows = {"A": ss.states, "B": ss.states, "C_ss": ss.outputs, "D_ss": ss.outputs}[name]
        cols = {"A": ss.states, "B": ss.inputs, "C_ss": ss.states, "D_ss": ss.inputs}[name]
        rw, cw = {"A": ("states", "states"), "B": ("states", "inputs"), "C_ss": ("outputs", "states"),
                  "D_ss": ("outputs", "inputs")}[name]
        what = "state-space matrix"
    else:
        matrix = {"M": lin.M, "C": lin.C, "K": lin.K, "B0": lin.B0, "B1": lin.B1}[name]
        rows = coords
        cols = coords if name in ("M", "C", "K") else inputs
        rw, cw = "coordinates", "coordinates" if name in ("M", "C", "K") else "inputs"
        what = {"M": "mass", "C": "damping", "K": "stiffness", "B0": "input", "B1": "input-rate"}[name] + " matrix"
    i = _index(m["i"], rows, f"rows ({rw})", m.group())
    j = _index(m["j"], cols, f"columns ({cw})", m.group())
    return Target(f"{name}[{i},{j}]", f"{what} {name}, row {i} ({rows[i]}), column {j} ({cols[j]})",
                  sp.expand(matrix[i, j]), "expression", namespace(model))


def _coordinate(d: Derivation, name: str) -> int:
    names = [q.name for q in d.model.coordinates]
    if name not in names:
        raise SymvehError(f"eom:{name}: {name!r} is not a coordinate of {d.model.name!r}; coordinates: {', '.join(names)}.")
    return names.index(name)


def _eom_target(d: Derivation, m: re.Match) -> Target:
    i = _coordinate(d, m["q"])
    sym = d.symbols
    residual = sp.expand(sym.to_plain(d.newton.residuals[i]))
    eq = d.model.newton[i]
    return Target(f"eom:{m['q']}", f"equation of motion of {m['q']} ({eq.body}): "
                  f"{_show(sym.to_plain(eq.lhs))} = {_show(sym.to_plain(eq.rhs))}",
                  residual, "equation", namespace(d.model, signals=True), _signal_symbols(d))


def _signal_symbols(d: Derivation) -> tuple:
    sym = d.symbols
    return (*sym.q, *sym.qd, *sym.qdd, *sym.u, *sym.ud)


def _energy_target(d: Derivation, m: re.Match) -> Target:
    model, sym = d.model, d.symbols
    which = m["which"]
    expr, what = {"T": (model.kinetic, "kinetic energy T"), "V": (model.potential, "potential energy V"),
                  "D": (model.dissipation, "Rayleigh dissipation function D")}[which]
    return Target(which, what, sp.expand(sym.to_plain(expr)), "expression", namespace(model, signals=True),
                  _signal_symbols(d))


def _pair(d: Derivation, m: re.Match) -> tuple[str, str]:
    d.model.input_index(m["input"])
    d.model.output_index(m["output"])
    return m["input"], m["output"]


def _tf_target(d: Derivation, m: re.Match) -> Target:
    u, y = _pair(d, m)
    num, den = d.transfer.get(u, y)
    return Target(f"tf:{u}->{y}", f"transfer function {y}/{u}", num.as_expr() / den.as_expr(), "rational",
                  namespace(d.model, laplace=True), (s,))


def _dc_target(d: Derivation, m: re.Match) -> Target:
    u, y = _pair(d, m)
    num, den = d.transfer.get(u, y)
    den0 = den.as_expr().subs(s, 0)
    if den0 == 0:
        raise SymvehError(f"dc:{u}->{y}: the denominator vanishes at s = 0 (a free rigid-body mode); there is no static gain.")
    return Target(f"dc:{u}->{y}", f"static gain {y}/{u} at s = 0", sp.cancel(num.as_expr().subs(s, 0) / den0),
                  "expression", namespace(d.model))


def _charpoly_target(d: Derivation, m: re.Match) -> Target:
    return Target("charpoly", "characteristic polynomial det(M s^2 + C s + K), up to a nonzero factor",
                  d.transfer.den.as_expr(), "polynomial", namespace(d.model, laplace=True), (s,))


def _frequency_polynomial(d: Derivation) -> sp.Expr:
    from symveh.transfer import determinant

    return determinant((d.linear.K - LAMBDA * d.linear.M).applyfunc(sp.expand))


def _closed_form_frequencies(d: Derivation) -> list[sp.Expr] | None:
    """Undamped natural frequencies in closed form, ascending, for up to 2 DOF."""
    poly = sp.Poly(_frequency_polynomial(d), LAMBDA)
    coeffs = poly.all_coeffs()
    if poly.degree() == 1:
        a, b = coeffs
        return [sp.sqrt(sp.cancel(-b / a))]
    if poly.degree() == 2:
        # a = det(M) > 0 for a positive-definite mass matrix, so the minus root is the smaller.
        a, b, c = coeffs
        root = sp.sqrt(sp.expand(b**2 - 4 * a * c))
        return [sp.sqrt((-b - root) / (2 * a)), sp.sqrt((-b + root) / (2 * a))]
    return None


def _wn_target(d: Derivation, m: re.Match) -> Target:
    n = d.linear.dof
    index = None if m["i"] is None else int(m["i"])
    if index is not None and index >= n:
        raise SymvehError(f"wn:{index}: {d.model.name!r} has {n} natural frequencies, wn:0 to wn:{n - 1}.")
    if n == 1:
        index = 0
    closed = _closed_form_frequencies(d) if index is not None else None
    label = "wn" if index is None else f"wn:{index}"
    if closed is not None:
        others = tuple((f"wn:{i}", w) for i, w in enumerate(closed) if i != index)
        return Target(label, f"undamped natural frequency number {index} (ascending) [rad/s]", closed[index],
                      "expression", namespace(d.model), alternatives=others)
    what = "an undamped natural frequency [rad/s]" if index is None else \
        f"undamped natural frequency number {index} (ascending) [rad/s]"
    return Target(label, f"{what}: a root w of det(K - w^2 M) = 0", _frequency_polynomial(d), "frequency",
                  namespace(d.model), index=index)


def _one_dof(d: Derivation, what: str) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    if d.linear.dof != 1:
        raise SymvehError(f"{what} is defined here for one-degree-of-freedom models only; {d.model.name!r} has "
                          f"{d.linear.dof} (use wn:i, or the modes command for modal damping).")
    return d.linear.M[0, 0], d.linear.C[0, 0], d.linear.K[0, 0]


def _zeta_target(d: Derivation, m: re.Match) -> Target:
    M, C, K = _one_dof(d, "zeta")
    return Target("zeta", "damping ratio c / (2 sqrt(k m))", C / (2 * sp.sqrt(K * M)), "expression", namespace(d.model))


def _wd_target(d: Derivation, m: re.Match) -> Target:
    M, C, K = _one_dof(d, "wd")
    return Target("wd", "damped natural frequency wn sqrt(1 - zeta^2) [rad/s]",
                  sp.sqrt(K / M) * sp.sqrt(1 - C**2 / (4 * K * M)), "expression", namespace(d.model))


#: Targets every model has: (pattern, resolver, one-line help).
TARGETS: list[tuple[re.Pattern, Resolver, str]] = [
    (re.compile(r"^eom:(?P<q>\w+)$"), _eom_target, "eom:Q (equation of motion of coordinate Q)"),
    (re.compile(r"^(?P<which>[TVD])$"), _energy_target, "T, V, D (energies, dissipation function)"),
    (_MATRIX, _matrix_target, "M|C|K|B0|B1|A|B|C_ss|D_ss[i,j] (matrix entry; indices from 0 or names)"),
    (re.compile(rf"^tf:{_PAIR}$"), _tf_target, "tf:IN->OUT (transfer function in s)"),
    (re.compile(rf"^dc:{_PAIR}$"), _dc_target, "dc:IN->OUT (static gain)"),
    (re.compile(r"^(?:charpoly|den)$"), _charpoly_target, "charpoly (det(M s^2 + C s + K))"),
    (re.compile(r"^wn(?::(?P<i>\d+))?$"), _wn_target, "wn, wn:i (undamped natural frequency)"),
    (re.compile(r"^zeta$"), _zeta_target, "zeta (damping ratio, 1 DOF)"),
    (re.compile(r"^wd$"), _wd_target, "wd (damped natural frequency, 1 DOF)"),
]

#: Model-specific targets: model name -> target name -> resolver ``f(derivation) -> Target``.
MODEL_TARGETS: dict[str, dict[str, Callable[[Derivation], Target]]] = {}


def register_target(model_name: str, target_name: str, resolver: Callable[[Derivation], Target]) -> None:
    """Add a target only one model has (a bicycle's ``N_r``, a stability factor ``K``).

    A model-specific name takes precedence over the generic patterns, so a
    bicycle model can claim ``K`` for its stability factor.

    Parameters
    ----------
    model_name : str
        The model's name (``Model.name``).
    target_name : str
        The target as the user types it.
    resolver : callable
        ``resolver(derivation) -> Target``.
    """
    MODEL_TARGETS.setdefault(model_name, {})[target_name] = resolver


def expression_target(d: Derivation, name: str, description: str, expr: sp.Expr, kind: str = "expression") -> Target:
    """A :class:`Target` for a parameter-only expression (helper for :func:`register_target`)."""
    return Target(name, description, sp.sympify(expr), kind, namespace(d.model))


def _ride_rate(d: Derivation) -> Target:
    i = [q.name for q in d.model.coordinates].index("z_s")
    rate = sp.cancel(1 / d.linear.K.inv()[i, i])
    return expression_target(d, "ride_rate", "ride rate: static body stiffness 1/(K^-1)[z_s, z_s] (springs in series)",
                             rate)


register_target("quarter_car", "ride_rate", _ride_rate)


def _handling_target(name: str) -> Callable[[Derivation], Target]:
    """A stability derivative or the stability factor of a handling model (see :mod:`symveh.handling`)."""

    def resolve(d: Derivation) -> Target:
        from symveh.handling.derivatives import DERIVATIVES, handling_model
        from symveh.handling.steady import steady_forms

        if name == "K":
            return expression_target(d, "K", "stability factor K in (1/R)/delta = (1/l)/(1 + K V^2) [s^2/m^2]",
                                     steady_forms(d.model).K)
        return expression_target(d, name, f"{name}: {DERIVATIVES[name][1]}", handling_model(d.model).derivatives[name])

    return resolve


for _name in ("Y_beta", "Y_r", "Y_delta", "N_beta", "N_r", "N_delta", "K"):
    register_target("bicycle", _name, _handling_target(_name))


def target_help(model: Model | None = None) -> str:
    """The target forms, one per line (and the model's own targets when given)."""
    lines = [h for _, _, h in TARGETS]
    if model is not None and model.name in MODEL_TARGETS:
        lines.append("model-specific: " + ", ".join(MODEL_TARGETS[model.name]))
    return "; ".join(lines)


def resolve_target(d: Derivation, target: str) -> Target:
    """Turn a target string into a :class:`Target`, or raise naming the forms."""
    text = target.strip()
    own = MODEL_TARGETS.get(d.model.name, {})
    if text in own:
        return own[text](d)
    for pattern, resolver, _ in TARGETS:
        m = pattern.match(text)
        if m:
            return resolver(d, m)
    raise SymvehError(f"unknown target {target!r} for model {d.model.name!r}; targets are {target_help(d.model)}.")


# ----------------------------------------------------------------------------- comparison


@dataclass(frozen=True)
class Verdict:
    """The outcome of :func:`verify`.

    Attributes
    ----------
    model, target, description, text : str
        The model's name, the target (normalized), what it is, the expression as typed.
    status : str
        ``equal``, ``factor`` (equal up to :attr:`factor`) or ``not_equal``.
    proof : str
        ``symbolic`` or ``numeric`` (symbolic simplification was inconclusive and
        the numeric check at random physical points decided).
    yours, derived : sympy.Expr
        The parsed expression and the derived one (for an equation, ``lhs - rhs``).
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
    """

    model: str
    target: str
    description: str
    text: str
    status: str
    proof: str
    yours: sp.Expr
    derived: sp.Expr
    factor: sp.Expr | None = None
    difference: sp.Expr | None = None
    point: dict | None = None
    values: tuple | None = None
    terms: tuple = ()
    notes: tuple = ()
    scale_free: bool = False
    kind: str = "expression"

    @property
    def equal(self) -> bool:
        """True when equal, or equal up to a factor for a scale-free target."""
        return self.status == "equal" or (self.status == "factor" and self.scale_free)

    @property
    def exit_code(self) -> int:
        """0 when :attr:`equal`, else 1 (the command line's status)."""
        return 0 if self.equal else 1

    def describe(self) -> str:
        """A few lines for people."""
        head = f"{self.model} {self.target}: {self.description}"
        lines = [head]
        how = "proved symbolically" if self.proof == "symbolic" else \
            f"numerically, at {NUMERIC_POINTS} random physical parameter points"
        if self.status == "equal":
            lines.append(f"EQUAL ({how}).")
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
            "status": self.status, "equal": self.equal, "proof": self.proof,
            "yours": _show(self.yours), "derived": _show(self.derived),
            "factor": None if self.factor is None else _show(self.factor),
            "difference": None if self.difference is None else _show(self.difference),
            "point": None if self.point is None else {k: _jsonable(v) for k, v in self.point.items()},
            "values": None if self.values is None else [_jsonable(v) for v in self.values],
            "terms": list(self.terms), "notes": list(self.notes),
        }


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


def _simplified(expr: sp.Expr) -> sp.Expr:
    e = sp.cancel(sp.together(sp.expand(expr)))
    if sp.count_ops(e) <= SIMPLIFY_MAX_OPS:
        e = sp.simplify(e)
    return sp.factor_terms(e)


def _random_values(model: Model, variables: tuple, rng: np.random.Generator) -> dict:
    """A physical point: parameters within [0.5, 2] x their default (sign by constraint), 3 digits."""
    point: dict = {}
    for p in model.params:
        scale = abs(p.default) if p.default != 0 else 1.0
        value = float(f"{scale * rng.uniform(0.5, 2.0):.3g}")
        point[p.symbol] = -value if p.constraint == "negative" else value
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
    sub = {k: _exact(v) for k, v in point.items()}
    return complex(sp.N(expr.xreplace(sub), 30))


def _close(a: complex, b: complex) -> bool:
    return abs(a - b) <= NUMERIC_TOL * max(abs(a), abs(b), 1e-300) or (a == 0 and b == 0)


def _variables(model: Model, *exprs: sp.Expr) -> tuple:
    """The non-parameter symbols of ``exprs`` (signals, ``s``), sorted by name."""
    params = {p.symbol for p in model.params}
    free = set().union(*(e.free_symbols for e in exprs))
    return tuple(sorted(free - params, key=str))


def _numeric_equal(model: Model, yours: sp.Expr, derived: sp.Expr, variables: tuple, seed: int) -> tuple[bool, dict, tuple]:
    """Compare at random physical points; return (all equal, a differing point, its values)."""
    rng = np.random.default_rng(seed)
    first = None
    for _ in range(NUMERIC_POINTS):
        point = _random_values(model, variables, rng)
        a, b = _evaluate(yours, point), _evaluate(derived, point)
        if not np.isfinite(a) or not np.isfinite(b):
            continue
        if not _close(a, b):
            return False, point, (a, b)
        first = first or (point, (a, b))
    return True, first[0] if first else {}, first[1] if first else ()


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


def _show(thing: object) -> str:
    """``str`` with plain derivative symbols back in prime notation (``z_s__dot`` -> ``z_s'``)."""
    text = str(thing)
    return re.sub(r"(\w+)__ddot", r"\1''", re.sub(r"(\w+)__dot", r"\1'", text))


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


def verify(model: Model, target: str, text: str, *, seed: int = 0) -> Verdict:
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
        Seed of the random physical points (results are reproducible).

    Returns
    -------
    Verdict

    Raises
    ------
    SymvehError
        An unknown target or a malformed or unsafe expression.

    Examples
    --------
    >>> from symveh import load_model
    >>> v = verify(load_model("smd"), "wn", "sqrt(k/m)")
    >>> v.status, v.proof
    ('equal', 'symbolic')
    """
    d = derive(model)
    tgt = resolve_target(d, target)
    yours = parse_expression(text, tgt.namespace, equation=tgt.scale_free)
    if tgt.kind == "frequency":
        return _verify_frequency(d, tgt, text, yours, seed)
    derived = tgt.expr
    base = dict(model=model.name, target=tgt.name, description=tgt.description, text=text,
                yours=yours, derived=derived, scale_free=tgt.scale_free, kind=tgt.kind)
    variables = _variables(model, yours, derived)
    notes: list[str] = []

    if tgt.kind == "rational":
        ny, dy = sp.fraction(sp.together(yours))
        nd, dd = sp.fraction(sp.together(derived))
        zero = _is_zero(ny * dd - dy * nd)
    else:
        zero = _is_zero(yours - derived)
    if zero:
        return Verdict(status="equal", proof="symbolic", **base)

    factor = _factor(yours, derived, variables, parameters_allowed=bool(tgt.group_by))
    if factor is not None:
        if tgt.scale_free:
            notes.append("an equation or characteristic polynomial multiplied by a nonzero factor is unchanged")
        return Verdict(status="factor", proof="symbolic", factor=factor, notes=tuple(notes), **base)

    same, point, values = _numeric_equal(model, yours, derived, variables, seed)
    if same and zero is None:
        notes.append("symbolic simplification was inconclusive; the two agree at "
                     f"{NUMERIC_POINTS} random physical parameter points to {NUMERIC_TOL:g} relative")
        return Verdict(status="equal", proof="numeric", notes=tuple(notes), **base)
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
                   values=values,
                   terms=tuple(terms), notes=tuple(notes), **base)


def _factor(yours: sp.Expr, derived: sp.Expr, variables: tuple, *, parameters_allowed: bool) -> sp.Expr | None:
    """``yours / derived`` when it is a nonzero number, or parameter-only and ``parameters_allowed``.

    For a target in parameters only (a matrix entry) any two expressions have
    a parameter-only ratio, so only a number counts there as "a factor".
    """
    if derived == 0 or yours == 0:
        return None
    ratio = sp.cancel(sp.together(yours / derived))
    if ratio == 0 or not _free_of(ratio, variables):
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


def _verify_frequency(d: Derivation, tgt: Target, text: str, yours: sp.Expr, seed: int) -> Verdict:
    """A natural frequency: a root of det(K - w^2 M); its rank checked at random points."""
    model = d.model
    base = dict(model=model.name, target=tgt.name, description=tgt.description, text=text,
                yours=yours, derived=tgt.expr, scale_free=False, kind=tgt.kind)
    residual = tgt.expr.xreplace({LAMBDA: yours**2})
    root = _is_zero(residual)
    rng = np.random.default_rng(seed)
    notes = []
    params = [p.symbol for p in model.params]
    M = sp.lambdify(params, d.linear.M, "numpy")
    K = sp.lambdify(params, d.linear.K, "numpy")
    import scipy.linalg

    for _ in range(NUMERIC_POINTS):
        point = _random_values(model, (), rng)
        args = [point[p] for p in params]
        w = np.sort(np.sqrt(np.clip(scipy.linalg.eigvals(np.asarray(K(*args), float), np.asarray(M(*args), float)).real,
                                    0, None)))
        mine = _evaluate(yours, point)
        hits = [i for i, wi in enumerate(w) if abs(mine - wi) <= 1e-9 * max(abs(wi), 1e-300)]
        want = hits and (tgt.index is None or tgt.index in hits)
        if not want:
            i = int(np.argmin(np.abs(w - mine))) if tgt.index is None else tgt.index
            terms = [f"the natural frequencies at this point are {', '.join(f'{x:.6g}' for x in w)} rad/s"]
            if hits:
                terms.append(f"yours is natural frequency number {hits[0]}, not {tgt.index}")
            return Verdict(status="not_equal", proof="numeric", point=_named_point(point), values=(mine, w[i]),
                           terms=tuple(terms), notes=tuple(notes), **base)
    if root:
        if tgt.index is not None:
            notes.append(f"proved symbolically to be a root of det(K - w^2 M) = 0; its rank ({tgt.index}) "
                         f"checked at {NUMERIC_POINTS} random physical points")
        return Verdict(status="equal", proof="symbolic", notes=tuple(notes), **base)
    notes.append("symbolic simplification was inconclusive; the value matches at "
                 f"{NUMERIC_POINTS} random physical parameter points")
    return Verdict(status="equal", proof="numeric", notes=tuple(notes), **base)


__all__ = [
    "LAMBDA", "MATH_NAMES", "MODEL_TARGETS", "Namespace", "TARGETS", "Target", "Verdict",
    "expression_target", "namespace", "parse_expression", "register_target", "resolve_target", "target_help", "verify",
]
