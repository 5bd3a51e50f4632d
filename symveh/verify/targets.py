"""What a hand-derived expression is compared with: targets, their resolvers and the model-specific ones.

A target string (``eom:z_s``, ``K[0,1]``, ``tf:z_r->travel``, ``wn:0``, ...) is
resolved against a derivation into a :class:`Target`: the derived value, its
kind and the names an expression for it may use.  Model-specific targets
(``ride_rate``, a bicycle's stability derivatives) are one small resolver each,
added with :func:`register_target`.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

import sympy as sp

from symveh.derivation import Derivation
from symveh.errors import SymvehError
from symveh.handling.derivatives import DERIVATIVES, handling_model
from symveh.handling.steady import steady_forms
from symveh.model import Model
from symveh.transfer import s
from symveh.verify.parse import Namespace, _show, namespace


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
        states = [w.name for w in d.model.states]
        also = f"; internal states: {', '.join(states)}" if states else ""
        raise SymvehError(f"eom:{name}: {name!r} is not a coordinate of {d.model.name!r}; coordinates: "
                          f"{', '.join(names)}{also}.")
    return names.index(name)


def _first_order_target(d: Derivation, name: str) -> Target:
    """The first-order equation of internal state ``name``, as written in the model."""
    sym = d.symbols
    eq = next(e for e in d.model.first_order if e.state.func.__name__ == name)
    residual = sp.expand(sym.to_plain(eq.residual))
    return Target(f"eom:{name}", f"first-order equation of {name} ({eq.element or 'internal state'}): "
                  f"{_show(sym.to_plain(eq.lhs))} = {_show(sym.to_plain(eq.rhs))}",
                  residual, "equation", namespace(d.model, signals=True), _signal_symbols(d))


def _eom_target(d: Derivation, m: re.Match) -> Target:
    if m["q"] in {w.name for w in d.model.states}:
        return _first_order_target(d, m["q"])
    i = _coordinate(d, m["q"])
    sym = d.symbols
    residual = sp.expand(sym.to_plain(d.newton.residuals[i]))
    eq = d.model.newton[i]
    return Target(f"eom:{m['q']}", f"equation of motion of {m['q']} ({eq.body}): "
                  f"{_show(sym.to_plain(eq.lhs))} = {_show(sym.to_plain(eq.rhs))}",
                  residual, "equation", namespace(d.model, signals=True), _signal_symbols(d))


def _signal_symbols(d: Derivation) -> tuple:
    sym = d.symbols
    return (*sym.q, *sym.qd, *sym.qdd, *sym.u, *sym.ud, *sym.w, *sym.wd)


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
    """Add a target only the model called ``model_name`` has.

    Targets that follow from declared roles (``ride_rate``, a handling model's
    derivatives and ``K``) need no registration (:func:`model_targets`).  A
    model-specific name takes precedence over the generic patterns, so a
    handling model claims ``K`` for its stability factor.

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
    """The static stiffness at the body over the one suspension unit and tyre, from K."""
    roles = d.model.roles
    unit, tyre = roles.suspensions[0], roles.tyres[0]
    lin, model = d.linear, d.model
    # travel + tyre deflection is the body's height over the road: that row of the output map
    # selects the body point, and 1 / (e^T K^-1 e) is the static stiffness felt there.
    e = lin.Cq.row(model.output_index(unit.travel)) + lin.Cq.row(model.output_index(tyre.deflection))
    rate = sp.cancel(1 / (e * lin.K.inv() * e.T)[0, 0])
    return expression_target(d, "ride_rate", "ride rate: static stiffness of the body over suspension and tyre "
                             "1/(e^T K^-1 e), e the body point (springs in series)", rate)


def _handling_target(name: str) -> Callable[[Derivation], Target]:
    """A stability derivative or the stability factor of a handling model (see :mod:`symveh.handling`)."""

    def resolve(d: Derivation) -> Target:
        if name == "K":
            return expression_target(d, "K", "stability factor K in (1/R)/delta = (1/l)/(1 + K V^2) [s^2/m^2]",
                                     steady_forms(d.model).K)
        return expression_target(d, name, f"{name}: {DERIVATIVES[name][1]}", handling_model(d.model).derivatives[name])

    return resolve


def model_targets(model: Model) -> dict[str, Callable[[Derivation], Target]]:
    """The targets a model's declared roles give it, then those registered for it by name.

    - one suspension unit over one tyre (a quarter car): ``ride_rate``;
    - a handling model (:meth:`symveh.model.ModelSpec.handling`): the six
      stability and control derivatives ``Y_beta`` ... ``N_delta`` and the
      stability factor ``K``.
    """
    roles = model.roles
    found: dict[str, Callable[[Derivation], Target]] = {}
    if len(roles.suspensions) == 1 and len(roles.tyres) == 1:
        found["ride_rate"] = _ride_rate
    if roles.handling is not None:
        for name in (*DERIVATIVES, "K"):
            found[name] = _handling_target(name)
    return {**found, **MODEL_TARGETS.get(model.name, {})}


def target_help(model: Model | None = None) -> str:
    """The target forms, one per line (and the model's own targets when given)."""
    lines = [h for _, _, h in TARGETS]
    own = model_targets(model) if model is not None else {}
    if own:
        lines.append("model-specific: " + ", ".join(own))
    return "; ".join(lines)


def resolve_target(d: Derivation, target: str) -> Target:
    """Turn a target string into a :class:`Target`, or raise naming the forms."""
    text = target.strip()
    own = model_targets(d.model)
    if text in own:
        return own[text](d)
    for pattern, resolver, _ in TARGETS:
        m = pattern.match(text)
        if m:
            return resolver(d, m)
    raise SymvehError(f"unknown target {target!r} for model {d.model.name!r}; targets are {target_help(d.model)}.")
