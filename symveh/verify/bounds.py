"""Limits on user-typed expressions, checked before sympy builds anything.

A short text can ask sympy for unbounded work: ``9**9**9`` is an integer of
370 million digits, ``(k_s+m_s+c_s+k_t)**200`` expands to millions of terms,
``exp(exp(exp(100)))`` has no floating-point value, 200 nested parentheses
exhaust Python's parser.  Hand derivations of vehicle models never come near
these limits:

- a number literal has at most :data:`MAX_DIGITS` significant digits and a
  magnitude below ``1e{MAX_MAGNITUDE}`` (zero, or at least
  ``1e-{MAX_MAGNITUDE}``);
- parentheses nest at most :data:`MAX_DEPTH` deep;
- an exponent is a number (``^2``, ``^(1/2)``, ``^-1``), never an expression
  in symbols nor a power itself (no towers); its size is at most
  :data:`MAX_POWER_OF_SUM` on a sum, product or function and
  :data:`MAX_POWER` on a single name or number;
- the polynomial degree of the whole expression (counting every name as
  degree one, a function call as degree one) is at most :data:`MAX_DEGREE`;
- ``exp`` never takes an argument that holds another ``exp`` or a power of
  ``E`` (no exponential towers);
- every function takes exactly one argument (``sqrt(1, 2)`` is refused, not
  read as ``sqrt(1)``).

Factorials, ``!`` and every other construction are outside the token
whitelist of :mod:`symveh.verify.parse` already.
"""

from __future__ import annotations

import ast
import math
from decimal import Decimal
from fractions import Fraction

#: Most significant digits of a number literal.
MAX_DIGITS = 30

#: A literal's magnitude is below 10**MAX_MAGNITUDE (and, unless zero, at least 10**-MAX_MAGNITUDE).
MAX_MAGNITUDE = 15

#: Deepest nesting of parentheses.
MAX_DEPTH = 30

#: Largest |exponent| on a sum, product or function call.
MAX_POWER_OF_SUM = 12

#: Largest |exponent| on a single name or number (a characteristic polynomial of 7 DOF has s^14).
MAX_POWER = 30

#: Largest polynomial degree of the whole expression.
MAX_DEGREE = 60

_LITERALS = ("Integer", "Rational", "Float")


def literal_problem(text: str) -> str | None:
    """Why the number literal ``text`` is out of bounds, or None."""
    value = Decimal(text)
    digits = value.as_tuple().digits
    significant = len("".join(map(str, digits)).strip("0")) or 1
    if significant > MAX_DIGITS:
        return f"the number {text[:40]} has {significant} significant digits; the limit is {MAX_DIGITS}"
    if value != 0 and not -MAX_MAGNITUDE <= value.adjusted() < MAX_MAGNITUDE:
        return (f"the number {text[:40]} is outside 1e-{MAX_MAGNITUDE} .. 1e{MAX_MAGNITUDE} in magnitude; "
                "write it in other units or as a product of names")
    return None


def depth_problem(tokens: list[tuple[str, str]]) -> str | None:
    """Why the parentheses of ``tokens`` nest too deep, or None."""
    depth = 0
    for _, value in tokens:
        depth += value == "("
        depth -= value == ")"
        if depth > MAX_DEPTH:
            return f"parentheses nest more than {MAX_DEPTH} deep"
    return None


class _Bounds(ast.NodeVisitor):
    """Walk the Python form of a parsed expression; raise ValueError naming the first excess."""

    def __init__(self, exp_names: set[str], e_names: set[str]) -> None:
        self.exp_names = exp_names  # internal names of exp
        self.e_names = e_names  # internal names of the constant E

    def degree(self, node: ast.AST) -> int:
        """An upper bound of the polynomial degree of ``node`` (checking every power on the way)."""
        if isinstance(node, ast.Expression):
            return self.degree(node.body)
        if isinstance(node, ast.Name):
            return 1
        if isinstance(node, ast.Constant):
            return 0
        if isinstance(node, ast.UnaryOp):
            return self.degree(node.operand)
        if isinstance(node, ast.Tuple):
            raise ValueError("a ',' outside a function's parentheses")
        if isinstance(node, ast.Call):
            return self._call(node)
        if isinstance(node, ast.BinOp):
            if isinstance(node.op, ast.Pow):
                return self._power(node)
            left, right = self.degree(node.left), self.degree(node.right)
            return max(left, right) if isinstance(node.op, (ast.Add, ast.Sub)) else left + right
        raise ValueError("it holds a construction that is not arithmetic")

    def _call(self, node: ast.Call) -> int:
        name = node.func.id if isinstance(node.func, ast.Name) else ""
        if name in _LITERALS:
            return 0
        if node.keywords or len(node.args) != 1:
            shown = name[2:] if name.startswith("f_") else name
            raise ValueError(f"{shown}() takes exactly one argument, not {len(node.args) + len(node.keywords)}")
        self.degree(node.args[0])
        if name in self.exp_names and self._has_exp(node.args[0]):
            raise ValueError("an exponential of an exponential (an exp tower) is not allowed")
        return 1

    def _has_exp(self, node: ast.AST) -> bool:
        for sub in ast.walk(node):
            if isinstance(sub, ast.Call) and isinstance(sub.func, ast.Name) and sub.func.id in self.exp_names:
                return True
            if isinstance(sub, ast.BinOp) and isinstance(sub.op, ast.Pow) and isinstance(sub.left, ast.Name) \
                    and sub.left.id in self.e_names:
                return True
        return False

    def _power(self, node: ast.BinOp) -> int:
        exponent = _constant(node.right)
        if exponent is None:
            raise ValueError("an exponent must be a number (such as 2, -1 or 1/2), not an expression in symbols "
                             "or another power (write exp(x) for E^x)")
        simple = isinstance(node.left, ast.Name) or (isinstance(node.left, ast.Call) and _constant(node.left) is not None)
        limit = MAX_POWER if simple else MAX_POWER_OF_SUM
        if abs(exponent) > limit:
            what = "a single name or number" if simple else "a sum, product or function"
            raise ValueError(f"the exponent {exponent} is too large; the limit on {what} is {limit}")
        return self.degree(node.left) * math.ceil(abs(exponent))


def _constant(node: ast.AST) -> Fraction | None:
    """The value of a constant of literals joined by + - * /, or None when it is anything else."""
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in _LITERALS:
        if len(node.args) == 1 and isinstance(node.args[0], ast.Constant) and not node.keywords:
            return Fraction(str(node.args[0].value))
        return None
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        inner = _constant(node.operand)
        return None if inner is None else (-inner if isinstance(node.op, ast.USub) else inner)
    if isinstance(node, ast.BinOp) and isinstance(node.op, (ast.Add, ast.Sub, ast.Mult, ast.Div)):
        a, b = _constant(node.left), _constant(node.right)
        if a is None or b is None:
            return None
        if isinstance(node.op, ast.Add):
            return a + b
        if isinstance(node.op, ast.Sub):
            return a - b
        if isinstance(node.op, ast.Mult):
            return a * b
        return None if b == 0 else a / b
    return None


def code_problem(code: str, exp_names: set[str], e_names: set[str]) -> str | None:
    """Why the Python form ``code`` of an expression exceeds the limits, or None."""
    try:
        tree = ast.parse(code, mode="eval")
    except (SyntaxError, RecursionError, MemoryError, ValueError):
        return "it is not a well-formed expression"
    try:
        degree = _Bounds(exp_names, e_names).degree(tree)
    except ValueError as exc:
        return str(exc)
    except RecursionError:
        return "it chains or nests more operations than can be checked (a few hundred); split it into parts"
    if degree > MAX_DEGREE:
        return f"its polynomial degree reaches {degree}; the limit is {MAX_DEGREE} (expand fewer factors)"
    return None
