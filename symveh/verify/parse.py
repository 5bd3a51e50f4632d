"""Restricted parsing of user-typed expressions: names whitelisted, never ``eval`` on raw text.

An expression is split into tokens against a whitelist (numbers, the target's
names, ``+ - * / ^ ( ) , =`` and primes) and only then handed to
:func:`sympy.parsing.sympy_parser.parse_expr` with a namespace holding nothing
but those names and no builtins.

Before sympy builds anything the text is held to bounds a hand derivation
never reaches (:mod:`symveh.verify.bounds`): number literals of at most 30
significant digits and magnitude within 1e-15 .. 1e15; parentheses at most 30
deep; exponents that are numbers (no towers, no symbolic exponents), at most
12 on a sum, product or function and 30 on a single name or number; a
polynomial degree of at most 60; no ``exp`` of an ``exp``; exactly one
argument per function.  An expression that is not a finite number anywhere
(``0/0``, ``1/0``) is refused as well.
"""

from __future__ import annotations

import re
import tokenize
from dataclasses import dataclass

import sympy as sp
from sympy.parsing.sympy_parser import (
    auto_number,
    convert_xor,
    eval_expr,
    implicit_multiplication_application,
    rationalize,
    stringify_expr,
)

from symveh.derivation import derive
from symveh.errors import SymvehError
from symveh.model import Model
from symveh.transfer import s
from symveh.verify.bounds import code_problem, depth_problem, literal_problem

#: Longest expression accepted, in characters.
MAX_LENGTH = 2000

#: Functions and constants an expression may use, besides the model's names.
MATH_NAMES: dict[str, sp.Basic] = {
    "sqrt": sp.sqrt, "exp": sp.exp, "log": sp.log, "sin": sp.sin, "cos": sp.cos, "tan": sp.tan,
    "atan": sp.atan, "abs": sp.Abs, "pi": sp.pi, "E": sp.E,
}

_TRANSFORMATIONS = (auto_number, rationalize, implicit_multiplication_application, convert_xor)
_TOKEN = re.compile(
    r"(?P<space>\s+)|(?P<number>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)|(?P<name>[A-Za-z_][A-Za-z0-9_]*)"
    r"|(?P<primes>'+)|(?P<power>\*\*)|(?P<op>[-+*/^(),=])"
)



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
        # An alias (l for a + b) is listed with what it stands for.
        names = sorted((n if isinstance(v, sp.Symbol) else f"{n} (= {_show(v)})" for n, v in self.names.items()),
                       key=str.lower)
        primed = [n + "'" * k for n, syms in self.primes.items() for k in range(1, len(syms) + 1)]
        return ", ".join(names + primed)


def namespace(model: Model, *, signals: bool = False, laplace: bool = False) -> Namespace:
    """Build the namespace for a target.

    Parameters
    ----------
    model : Model
    signals : bool
        Include coordinates, internal states and inputs (time domain), with
        prime notation for their derivatives.
    laplace : bool
        Include the Laplace variable ``s``.
    """
    d = derive(model)
    names: dict = {p.name: p.symbol for p in model.params}
    names.update({a.name: a.expr for a in model.aliases})  # l for a + b: the expression itself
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
        for k, w in enumerate(model.states):
            names[w.name] = sym.w[k]
            primes[w.name] = (sym.wd[k],)
        what = "parameters, coordinates, internal states and inputs" if model.states else "parameters, coordinates and inputs"
    if laplace:
        names["s"] = s
        what = "parameters and the Laplace variable s"
    return Namespace(names, primes, what)


def _refuse(text: str, problem: str, ns: Namespace) -> SymvehError:
    shown = text if len(text) <= 80 else f"{text[:60]}... ({len(text)} characters)"
    return SymvehError(f"cannot read {shown!r}: {problem}; an expression may use the {ns.what}: {ns.listing()} "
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
        if kind == "number" and (problem := literal_problem(value)):
            raise _refuse(text, problem, ns)
        out.append((kind, value))
    if not out:
        raise _refuse(text, "it is empty", ns)
    if problem := depth_problem(out):
        raise _refuse(text, problem, ns)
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
        python = stringify_expr(code, local, globals_, _TRANSFORMATIONS)
    except (SyntaxError, TypeError, ValueError, tokenize.TokenError) as exc:
        raise _refuse(text, f"it is not a well-formed expression ({type(exc).__name__})", ns) from None
    exp_names = {k for k, f in local.items() if f is sp.exp}
    e_names = {k for k, f in local.items() if f is sp.E}
    if problem := code_problem(python, exp_names, e_names):
        raise _refuse(text, problem, ns)
    try:
        expr = eval_expr(python, local, globals_)
    except (SyntaxError, TypeError, ValueError, ZeroDivisionError, tokenize.TokenError) as exc:
        raise _refuse(text, f"it is not a well-formed expression ({type(exc).__name__})", ns) from None
    if not isinstance(expr, sp.Expr):
        raise _refuse(text, "it does not give a single expression", ns)
    if expr.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
        raise _refuse(text, "it is not a finite number anywhere (a division by zero, or 0/0)", ns)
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


def _show(thing: object) -> str:
    """``str`` with plain derivative symbols back in prime notation (``z_s__dot`` -> ``z_s'``)."""
    text = str(thing)
    return re.sub(r"(\w+)__ddot", r"\1''", re.sub(r"(\w+)__dot", r"\1'", text))

