"""The checks symveh runs on every model, and the model's own closed-form checks.

Built in, for every model:

- ``newton_lagrange``: the two forms agree, equation by equation;
- ``linearization_exact``: for a model whose equations are linear, the
  linear model reproduces them exactly;
- ``cramer_vs_state_space``: every transfer function from the impedance
  matrix (extended by the internal states) equals ``C (sI - A)^-1 B + D``
  (symbolically up to 3 coordinates and internal states, at random complex
  ``s`` and parameter points beyond);
- ``generated_vs_symbolic``: the generated module reproduces the symbolic
  matrices and polynomials at two parameter sets.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import sympy as sp

from symveh.check_context import CheckContext
from symveh.derivation import Derivation, derive
from symveh.errors import SymvehError
from symveh.model import Model
from symveh.numeric.loader import load_generated
from symveh.transfer import bordered, determinant_poly, impedance, s
from symveh.transfer_policy import tf_policy


@dataclass(frozen=True)
class CheckOutcome:
    """One check's result: ``passed`` and a one-line ``detail``."""

    model: str
    name: str
    description: str
    passed: bool
    detail: str

    def to_json(self) -> dict:
        """Plain-dict form for ``--json``."""
        return {"model": self.model, "check": self.name, "description": self.description,
                "passed": self.passed, "detail": self.detail}


def _is_linear(d: Derivation) -> bool:
    sym = d.symbols
    variables = [*sym.q, *sym.qd, *sym.qdd, *sym.u, *sym.ud, *sym.w, *sym.wd]
    for e in [*d.newton.residuals, *d.first_order.residuals]:
        expr = sym.to_plain(e)
        if not expr.is_polynomial(*variables) or sp.Poly(expr, *variables).total_degree() > 1:
            return False
    return True


def check_newton_lagrange(d: Derivation) -> tuple[bool, str]:
    """Newton and Lagrange forms agree equation by equation."""
    return d.agreement.agree, d.agreement.describe()


def check_linearization(d: Derivation) -> tuple[bool, str]:
    """A linear model's linearization reproduces its equations exactly."""
    return d.linear.exact, "linear model reproduced exactly" if d.linear.exact else "linearization differs from the linear equations"


def _random_points(model: Model, rng: np.random.Generator, count: int) -> list[dict[str, float]]:
    points = []
    for _ in range(count):
        point = {}
        for p in model.params:
            scale = abs(p.default) if p.default != 0 else 1.0
            value = scale * rng.uniform(0.5, 2.0)
            point[p.name] = -value if p.constraint == "negative" else value
        points.append(point)
    return points


def _rational_points(d: Derivation, rng: np.random.Generator, count: int) -> list[dict[sp.Symbol, sp.Rational]]:
    """Random rational values for every symbol of the state space and the transfer functions but ``s``."""
    ss = d.state_space
    free = set().union(*(m.free_symbols for m in (ss.A, ss.B, ss.C, ss.D))) - {s}
    by_name = {p.symbol: p for p in d.model.params}
    points = []
    for _ in range(count):
        point = {}
        for sym in sorted(free, key=str):
            p = by_name.get(sym)
            scale = abs(p.default) if p is not None and p.default != 0 else 1.0
            value = sp.Rational(int(rng.integers(500, 2000)), 1000) * sp.nsimplify(scale, rational=True)
            point[sym] = -value if p is not None and p.constraint == "negative" else value
        points.append(point)
    return points


def check_cramer_vs_state_space(d: Derivation) -> tuple[bool, str]:
    """Impedance-matrix transfer functions equal ``C (sI - A)^-1 B + D``.

    Up to the size of ``tf_policy(...).symbolic_check``: every pair in exact rational
    arithmetic at random rational parameter points and values of ``s`` (two rational
    functions that differ agree at a random point with probability near zero, the
    Schwartz-Zippel lemma); the symbolic cross-multiplication it replaces took 26 s
    on four_wheel, this takes a fraction of a second.  Larger models: see below.
    """
    model, ss = d.model, d.state_space
    if tf_policy(d.linear).symbolic_check:
        tf = d.transfer
        rng = np.random.default_rng(0)
        pairs = [(j, u, k, y) for j, u in enumerate(model.inputs) for k, y in enumerate(model.outputs)]
        polys = {(j, k): tf.get(u.name, y.name) for j, u, k, y in pairs}
        points = _rational_points(d, rng, 2)
        for point in points:
            A, B, C, D = (m.xreplace(point) for m in (ss.A, ss.B, ss.C, ss.D))
            for sval in (sp.Rational(int(rng.integers(1, 1000)), 97), sp.Rational(-int(rng.integers(1, 1000)), 89)):
                H = C * (sval * sp.eye(A.shape[0]) - A).LUsolve(B) + D
                for j, u, k, y in pairs:
                    num, den = polys[j, k]
                    value = sp.Poly(num.as_expr().xreplace(point), s).eval(sval)
                    if H[k, j] * sp.Poly(den.as_expr().xreplace(point), s).eval(sval) != value:
                        return False, (f"{u.name} -> {y.name}: the impedance-matrix and state-space transfer "
                                       f"functions differ at s = {sval}, {point}")
        return True, (f"{len(pairs)} transfer functions equal in exact rational arithmetic at {len(points)} random "
                      "parameter points x 2 values of s")
    # Larger models: the generated Cramer coefficients against the generated state space,
    # all pairs at once, batched over three random parameter points.
    mod = load_generated(model)
    points = _random_points(model, np.random.default_rng(0), 3)
    batch = {name: np.array([pt[name] for pt in points]) for name in points[0]}
    A, B, C, D = mod.state_space(**batch)
    num, den = mod.tf_num(**batch), mod.tf_den(**batch)
    worst = 0.0
    rng = np.random.default_rng(1)
    for sval in rng.normal(size=3) + 1j * rng.normal(size=3) * 10:
        eye = np.eye(A.shape[-1])
        H = C @ np.linalg.solve(sval * eye - A, B.astype(complex)) + D
        powers = sval ** np.arange(den.shape[-1] - 1, -1, -1)
        G = (num @ powers) / (den @ powers)[:, None, None]
        worst = max(worst, float(np.max(np.abs(G - H) / np.maximum(np.abs(H), 1e-300))))
    return worst < 1e-8, f"largest relative difference over all pairs at 3 parameter points x 3 values of s: {worst:.1e}"


def check_generated_code(d: Derivation) -> tuple[bool, str]:
    """Generated code reproduces the symbolic expressions (exact substitution, 17 digits).

    Errors are norm-wise: the largest difference over a matrix's largest entry.
    """
    model, lin, ss = d.model, d.linear, d.state_space
    mod = load_generated(model)
    functions = {
        "mass_matrix": (lin.M, mod.mass_matrix), "damping_matrix": (lin.C, mod.damping_matrix),
        "stiffness_matrix": (lin.K, mod.stiffness_matrix), "input_matrix": (lin.B0, mod.input_matrix),
        "input_rate_matrix": (lin.B1, mod.input_rate_matrix), "state_matrix": (ss.A, mod.state_matrix),
        "state_input_matrix": (ss.B, mod.state_input_matrix), "output_matrix": (ss.C, mod.output_matrix),
        "feedthrough_matrix": (ss.D, mod.feedthrough_matrix),
    }
    if lin.n_states:
        functions.update({
            "state_coupling_matrix": (lin.Kw, mod.state_coupling_matrix),
            "state_rate_matrix": (lin.E, mod.state_rate_matrix),
            "state_coordinate_matrix": (lin.Gq, mod.state_coordinate_matrix),
            "state_velocity_matrix": (lin.Gv, mod.state_velocity_matrix),
            "state_self_matrix": (lin.Gw, mod.state_self_matrix),
            "state_equation_input_matrix": (lin.Hu, mod.state_equation_input_matrix),
            "state_equation_input_rate_matrix": (lin.Hd, mod.state_equation_input_rate_matrix),
            "internal_states_at_rest": (sp.Matrix([lin.operating_point.get(w, 0) for w in d.symbols.w]),
                                        mod.internal_states_at_rest),
        })
    # Numerators: every pair for small models, the first input's first outputs beyond; none at a
    # numerically solved operating point, whose symbolic polynomials are not worth expanding
    # (its generated coefficients are checked against its generated state space instead).
    pairs = [(k, j) for k in range(len(model.outputs)) for j in range(len(model.inputs))]
    if not tf_policy(d.linear).symbolic_check:
        pairs = [(k, 0) for k in range(min(3, len(model.outputs)))]
    # A large model's generated code evaluates its determinants numerically: compare it with the
    # exact determinants at each point (the impedance matrix with the numbers put in), which is
    # the same check without expanding polynomials of thousands of terms symbolically.
    pointwise = not tf_policy(d.linear).expanded
    if lin.numeric_equilibrium:
        pairs = []
    elif not pointwise:
        tf = d.transfer
        functions["tf_den"] = (sp.Matrix([tf.den.all_coeffs()]), mod.tf_den)
    points = [model.defaults, *_random_points(model, np.random.default_rng(1), 1)]
    # Exact substitution at each point (the symbolic side needs no code generation of its own);
    # the operating point, where it is solved numerically, comes from the generated solver,
    # whose residual is checked here against the symbolic equations at rest.
    exact = [{p.symbol: sp.Float(point[p.name], 17) for p in model.params} for point in points]
    residual_worst = 0.0
    if lin.numeric_equilibrium:
        for point, subs in zip(points, exact):
            q_eq = mod.static_equilibrium(**point)
            subs.update({e: sp.Float(float(v), 17) for e, v in zip(lin.equilibrium_symbols, q_eq)})
            rest = np.array(lin.equilibrium_residual.xreplace(subs).evalf(17), dtype=float).ravel()
            scale = max(float(np.max(np.abs(np.array(lin.K.xreplace(subs).evalf(17), dtype=float)))), 1.0)
            residual_worst = max(residual_worst, float(np.max(np.abs(rest))) / scale)
    worst = 0.0
    for point, subs in zip(points, exact):
        for matrix, generated in functions.values():
            want = np.array(matrix.xreplace(subs).evalf(17), dtype=float).reshape(matrix.shape)
            got = np.asarray(generated(**point)).reshape(matrix.shape)
            # Norm-wise: relative to the matrix's largest entry, so a structural zero computed
            # as a cancellation residue (1e-11 N m/rad beside 1e5) does not count as an error.
            scale = max(float(np.max(np.abs(want), initial=0.0)), 1e-300)
            worst = max(worst, float(np.max(np.abs(got - want), initial=0.0)) / scale)
        num = mod.tf_num(**point) if pairs else None
        rational = {sym: sp.Rational(repr(float(v))) for sym, v in subs.items()}
        if pointwise and not lin.numeric_equilibrium:
            want = np.array([float(c) for c in determinant_poly(impedance(lin).xreplace(rational)).all_coeffs()])
            got = np.asarray(mod.tf_den(**point)).ravel()
            worst = max(worst, float(np.max(np.abs(got[got.size - want.size:] - want))) / float(np.max(np.abs(want))))
        for k, j in pairs:
            if pointwise:
                poly = determinant_poly(bordered(lin, k, j).xreplace(rational))
                want = np.array([float(c) for c in poly.all_coeffs()])
            else:
                poly = tf.num[(model.outputs[k].name, model.inputs[j].name)]
                want = np.array([float(c.xreplace(subs).evalf(17)) for c in poly.all_coeffs()])
            got = num[k, j, num.shape[-1] - len(want):]
            scale = max(float(np.max(np.abs(want))), 1e-300)
            worst = max(worst, float(np.max(np.abs(got - want))) / scale)
    detail = (f"{len(functions)} functions and {len(pairs)} numerators at {len(points)} parameter sets, "
              f"largest relative error {worst:.1e}")
    if lin.numeric_equilibrium:
        detail += f"; symbolic equations at the generated equilibrium leave {residual_worst:.1e} m (residual / stiffness)"
    return worst < 1e-12 and residual_worst < 1e-10, detail


BUILTIN: tuple[tuple[str, str, Callable[[Derivation], tuple[bool, str]]], ...] = (
    ("newton_lagrange", "Newton and Lagrange forms agree", check_newton_lagrange),
    ("cramer_vs_state_space", "impedance-matrix TFs equal C (sI - A)^-1 B + D", check_cramer_vs_state_space),
    ("generated_vs_symbolic", "generated code equals the symbolic expressions", check_generated_code),
)


#: Outcomes per derivation: the checks are pure functions of it, and derivations are cached per model.
_OUTCOMES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def run_checks(model: Model) -> list[CheckOutcome]:
    """Run every built-in check and the model's own; a crashing check fails with its error.

    The outcomes are kept with the model's (cached) derivation, so asking twice costs nothing.
    """
    d = derive(model)
    if d not in _OUTCOMES:
        _OUTCOMES[d] = _run_checks(model, d)
    return list(_OUTCOMES[d])


def _run_checks(model: Model, d: Derivation) -> list[CheckOutcome]:
    checks = list(BUILTIN)
    if _is_linear(d):
        checks.insert(1, ("linearization_exact", "linearization of the linear model is exact", check_linearization))
    context = CheckContext(d)
    # The model's own checks get a context that hands them numbers (they import only the model layer).
    checks += [(c.name, c.description, lambda _d, run=c.run: run(context)) for c in model.checks]
    outcomes = []
    for name, description, run in checks:
        try:
            passed, detail = run(d)
        except SymvehError as exc:
            passed, detail = False, str(exc)
        outcomes.append(CheckOutcome(model.name, name, description, bool(passed), detail))
    return outcomes
