"""Check hand algebra against what symveh derives.

:func:`verify` takes a model, a *target* (what to compare with) and an
expression typed the way a student writes it, and returns a :class:`Verdict`:

- **equal**: the difference simplifies to zero (a symbolic proof), or, when
  simplification is inconclusive, it vanishes at random physical parameter
  points (a numeric check, and the verdict says so);
- **equal up to a factor**: the ratio simplifies to a number, a sign or a
  parameter-only expression, which is named;
- **not equal**: the simplified difference, a concrete parameter point where
  the two differ and by how much, and the missing, extra or differing terms;
- **undecided**: the comparison did not finish within its time and memory
  budget (:mod:`symveh.verify.budget`), or too few random points gave finite
  values of both sides for a numeric check; :attr:`Verdict.reason` says which.

Expressions are held to bounds before sympy builds them
(:mod:`symveh.verify.bounds`): no exponent towers or symbolic exponents, small
exponents, literals, nesting and degree, one argument per function.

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

from symveh.verify.budget import MEMORY_LIMIT, TIME_LIMIT, BudgetExceeded, run_bounded
from symveh.verify.compare import NUMERIC_POINTS, NUMERIC_TOL, NUMERIC_TRIES, SIMPLIFY_MAX_OPS, Verdict, verify
from symveh.verify.parse import MATH_NAMES, MAX_LENGTH, Namespace, namespace, parse_expression
from symveh.verify.targets import (
    LAMBDA,
    MODEL_TARGETS,
    TARGETS,
    Target,
    expression_target,
    model_targets,
    register_target,
    resolve_target,
    target_help,
)

__all__ = [
    "BudgetExceeded", "LAMBDA", "MATH_NAMES", "MAX_LENGTH", "MEMORY_LIMIT", "MODEL_TARGETS", "NUMERIC_TRIES",
    "TIME_LIMIT", "run_bounded", "model_targets", "NUMERIC_POINTS", "NUMERIC_TOL", "Namespace",
    "SIMPLIFY_MAX_OPS", "TARGETS", "Target", "Verdict", "expression_target", "namespace", "parse_expression",
    "register_target", "resolve_target", "target_help", "verify",
]
