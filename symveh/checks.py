"""The checks symveh runs on every model, and the model's own closed-form checks.

Built in, for every model:

- ``newton_lagrange``: the two forms agree, equation by equation;
- ``linearization_exact``: for a model whose equations are linear, the
  linear model reproduces them exactly;
- ``cramer_vs_state_space``: every transfer function from the impedance
  matrix (extended by the internal states) equals ``C (sI - A)^-1 B + D``
  (by value at random ``s`` and parameter points: up to 3 coordinates and
  internal states from the symbolic forms, beyond from the generated code);
- ``generated_vs_symbolic``: the generated module reproduces the symbolic
  matrices and polynomials at two parameter sets.

Every comparison of two forms is decided by value where expansion does not make
them identical (:mod:`symveh.value_agreement`): in exact rational arithmetic
where every value at the random point is rational, otherwise with 50 digits to a
relative 1e-30, so a symbolic exponent, a square root or a piecewise law never
fails a correct model; each detail line says which way it was decided.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable
from dataclasses import dataclass

import mpmath
import numpy as np
import sympy as sp

from symveh.check_context import CheckContext
from symveh.derivation import Derivation, compare, derive
from symveh.errors import SymvehError
from symveh.model import Model
from symveh.numeric.loader import load_generated
from symveh.transfer import bordered, determinant_poly, impedance, s
from symveh.transfer_policy import tf_policy
from symveh.value_agreement import (
    DIGITS,
    POINTS,
    Decision,
    as_floats,
    compare_values,
    is_exact,
    norm_floor,
    random_points,
    relative_difference,
    to_mp,
)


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


def check_newton_lagrange(d: Derivation, seed: int = 0) -> tuple[bool, str]:
    """Newton and Lagrange forms agree equation by equation (:func:`symveh.derivation.compare`).

    ``seed`` draws the random points of the value comparison; 0 is the derivation's own.
    """
    agreement = d.agreement
    if seed and agreement.lagrange_declared:
        agreement = compare(d.model, d.newton, d.lagrange, d.symbols, seed=seed)
    if not agreement.lagrange_declared:
        return False, agreement.describe()
    return agreement.agree, f"{agreement.describe().rstrip('.')} ({agreement.how})"


def check_linearization(d: Derivation, seed: int = 0) -> tuple[bool, str]:
    """A linear model's linearization reproduces its equations: by expansion, else by value.

    The linear form is the equations' value at the operating point plus the matrices
    times the deviations from it; where expansion leaves a difference (equal forms that
    do not expand alike) the two are compared at random points
    (:func:`symveh.value_agreement.compare_values`).
    """
    if d.linear.exact:
        return True, "linear model reproduced exactly (identical after expansion)"
    pairs = _linearization_pairs(d)
    free = set().union(*(a.free_symbols | b.free_symbols for a, b in pairs))
    points = random_points(free, d.model.params, np.random.default_rng(seed), 3 * POINTS)
    decision, worst = compare_values(pairs, points, want=POINTS, real=True)
    if decision.equal:
        return True, f"linear model reproduced exactly ({decision.how()})"
    names = [*(q.name for q in d.model.coordinates), *(w.name for w in d.model.states)]
    bad = [n for n, w in zip(names, worst) if not Decision(decision.exact, decision.points, w).equal]
    return False, f"linearization differs from the linear equations of {', '.join(bad)} ({decision.how()})"


def _linearization_pairs(d: Derivation) -> list[tuple[sp.Expr, sp.Expr]]:
    """Each plain equation against its linearization: value at the point plus matrices times deviations."""
    lin, sym = d.linear, d.symbols
    point = lin.operating_point
    col = sp.Matrix
    dq = col([q - point.get(q, 0) for q in sym.q])
    dw = col([w - point.get(w, 0) for w in sym.w])
    rest = {v: 0 for v in (*sym.qd, *sym.qdd, *sym.u, *sym.ud, *sym.wd)}
    op = {**point, **rest}
    linear = lin.M * col(sym.qdd) + lin.C * col(sym.qd) + lin.K * dq - lin.B0 * col(sym.u) - lin.B1 * col(sym.ud)
    if sym.w:
        linear += lin.Kw * dw
    pairs = [(e, e.xreplace(op) + y) for e, y in zip(d.plain_newton, linear)]
    if sym.w:
        first = (lin.E * col(sym.wd) - lin.Gq * dq - lin.Gv * col(sym.qd) - lin.Gw * dw
                 - lin.Hu * col(sym.u) - lin.Hd * col(sym.ud))
        pairs += [(e, e.xreplace(op) + y) for e, y in zip(d.plain_first_order, first)]
    return pairs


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
    """Random rational values for every symbol of the state space and the transfer functions but ``s``.

    At a numerically solved operating point its symbols are put at the equilibrium the
    generated solver finds for the point's parameters (rounded to a rational): any value
    would test the identity, but far from it a one-sided law is off (a wheel in the air)
    and its terms would be compared as zero against zero.
    """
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
    if d.linear.numeric_equilibrium:
        for point in points:
            point.update(_solved_equilibrium(d, point))
    return points


def _solved_equilibrium(d: Derivation, point: dict[sp.Symbol, sp.Rational]) -> dict[sp.Symbol, sp.Rational]:
    """The generated solver's equilibrium at the point's parameters, as rationals (none where it finds none)."""
    model, lin = d.model, d.linear
    params = {p.name: float(point.get(p.symbol, p.default)) for p in model.params}
    try:
        # A trial Newton step may take a power of a negative base (nan), which the solver then halves.
        with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
            q_eq = np.asarray(load_generated(model).static_equilibrium(**params), dtype=float).ravel()
    except RuntimeError:  # the module's EquilibriumError: keep the random values
        return {}
    if not np.all(np.isfinite(q_eq)):
        return {}
    return {e: sp.Rational(round(float(v) * 10**12), 10**12) for e, v in zip(lin.equilibrium_symbols, q_eq)}


def _cramer_exact(d: Derivation, pairs: list, polys: dict, seed: int = 0) -> tuple[bool, str] | None:
    """The Cramer check in exact rational arithmetic, or None when a value at a point is not rational."""
    ss = d.state_space
    rng = np.random.default_rng(seed)
    points = _rational_points(d, rng, 2)
    for point in points:
        A, B, C, D = (m.xreplace(point) for m in (ss.A, ss.B, ss.C, ss.D))
        if not all(is_exact(v) for m in (A, B, C, D) for v in m):
            return None
        for sval in (sp.Rational(int(rng.integers(1, 1000)), 97), sp.Rational(-int(rng.integers(1, 1000)), 89)):
            H = C * (sval * sp.eye(A.shape[0]) - A).LUsolve(B) + D
            for j, u, k, y in pairs:
                num, den = polys[j, k]
                value = sp.Poly(num.as_expr().xreplace(point), s).eval(sval)
                den_value = sp.Poly(den.as_expr().xreplace(point), s).eval(sval)
                if not (is_exact(value) and is_exact(den_value)):
                    return None
                if sp.expand(H[k, j] * den_value - value) != 0:
                    return False, (f"{u.name} -> {y.name}: the impedance-matrix and state-space transfer "
                                   f"functions differ at s = {sval}, {point} (exact rational arithmetic)")
    return True, (f"{len(pairs)} transfer functions equal in exact rational arithmetic at {len(points)} random "
                  "parameter points x 2 values of s")


def _cramer_numeric(d: Derivation, pairs: list, polys: dict, seed: int = 0) -> tuple[bool, str]:
    """The Cramer check to ``TOLERANCE`` with ``DIGITS`` digits at ``POINTS`` points, one complex ``s`` each."""
    ss = d.state_space
    rng = np.random.default_rng(seed)
    points = _rational_points(d, rng, POINTS)
    worst, where = 0.0, None
    seen = set()  # pairs with a nonzero value at some point (the others are compared as zero against zero)
    with mpmath.workdps(DIGITS + 10):
        for point in points:
            floats = as_floats(point)
            A, B, C, D = (mpmath.matrix([[to_mp(v) for v in m.xreplace(floats).tolist()[i]] for i in range(m.rows)])
                          if m.rows and m.cols else None for m in (ss.A, ss.B, ss.C, ss.D))
            sval = sp.Rational(int(rng.integers(1, 1000)), 97) + sp.I * sp.Rational(int(rng.integers(1, 1000)), 89)
            smp = to_mp(sval)
            H = C * mpmath.inverse(smp * mpmath.eye(A.rows) - A) * B + D
            at = {**floats, s: sp.Float(sp.re(sval), DIGITS + 10) + sp.I * sp.Float(sp.im(sval), DIGITS + 10)}
            values = []
            for j, _u, k, _y in pairs:
                num, den = polys[j, k]
                values.append((to_mp(num.as_expr().xreplace(at)) / to_mp(den.as_expr().xreplace(at)), H[k, j]))
            floor = norm_floor(values)
            for (j, u, k, y), (g, h) in zip(pairs, values):
                if g != 0 or h != 0:
                    seen.add((j, k))
                diff = relative_difference(g, h, floor)
                if diff > worst:
                    worst, where = diff, (u.name, y.name, sval, point)
    decision = Decision(False, len(points), worst)
    if not decision.equal:
        u, y, sval, point = where
        return False, (f"{u} -> {y}: the impedance-matrix and state-space transfer functions differ at s = {sval}, "
                       f"{point}: relative difference {worst:.1e} ({decision.how()})")
    zero = len(pairs) - len(seen)
    return True, (f"{len(pairs)} transfer functions equal {decision.how()}, one complex s each"
                  + (f"; {zero} of them zero at every point" if zero else ""))


def check_cramer_vs_state_space(d: Derivation, seed: int = 0) -> tuple[bool, str]:
    """Impedance-matrix transfer functions equal ``C (sI - A)^-1 B + D``.

    Up to the size of ``tf_policy(...).symbolic_check``: every pair compared by value
    at random parameter points and values of ``s`` (two rational functions that differ
    agree at a random point with probability near zero, the Schwartz-Zippel lemma);
    the symbolic cross-multiplication it replaces took 26 s on four_wheel, this takes a
    fraction of a second.  In exact rational arithmetic where every value at the point
    is rational; otherwise (a symbolic exponent or a square root at the point) to
    :data:`~symveh.value_agreement.TOLERANCE` with
    :data:`~symveh.value_agreement.DIGITS` digits (:mod:`symveh.value_agreement`).
    Larger models: see below.
    """
    model = d.model
    if tf_policy(d.linear).symbolic_check:
        tf = d.transfer
        pairs = [(j, u, k, y) for j, u in enumerate(model.inputs) for k, y in enumerate(model.outputs)]
        polys = {(j, k): tf.get(u.name, y.name) for j, u, k, y in pairs}
        exact = _cramer_exact(d, pairs, polys, seed)
        if exact is not None:
            return exact
        return _cramer_numeric(d, pairs, polys, seed)
    # Larger models: the generated Cramer coefficients against the generated state space,
    # all pairs at once, batched over three random parameter points.
    mod = load_generated(model)
    points = _random_points(model, np.random.default_rng(seed), 3)
    batch = {name: np.array([pt[name] for pt in points]) for name in points[0]}
    A, B, C, D = mod.state_space(**batch)
    num, den = mod.tf_num(**batch), mod.tf_den(**batch)
    worst = 0.0
    rng = np.random.default_rng(seed + 1)
    for sval in rng.normal(size=3) + 1j * rng.normal(size=3) * 10:
        eye = np.eye(A.shape[-1])
        H = C @ np.linalg.solve(sval * eye - A, B.astype(complex)) + D
        powers = sval ** np.arange(den.shape[-1] - 1, -1, -1)
        G = (num @ powers) / (den @ powers)[:, None, None]
        worst = max(worst, float(np.max(np.abs(G - H) / np.maximum(np.abs(H), 1e-300))))
    return worst < 1e-8, (f"{num.shape[1] * num.shape[2]} transfer functions (generated code) equal numerically in "
                          f"float64 to 1e-08 at 3 parameter points x 3 values of s; largest relative difference {worst:.1e}")


#: Norm-wise relative tolerance of the generated code (float64) against the symbolic forms.
GENERATED_TOLERANCE = 1e-12
#: Digits the symbolic side of the generated-code check is evaluated with.
SYMBOLIC_DIGITS = 30


def check_generated_code(d: Derivation, seed: int = 0) -> tuple[bool, str]:
    """Generated code reproduces the symbolic expressions (exact substitution, ``SYMBOLIC_DIGITS`` digits).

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
    points = [model.defaults, *_random_points(model, np.random.default_rng(seed + 1), 1)]
    # Exact substitution at each point (the symbolic side needs no code generation of its own);
    # the operating point, where it is solved numerically, comes from the generated solver,
    # whose residual is checked here against the symbolic equations at rest.
    # The symbolic side at the very float64 values the generated code gets (a float converts to a
    # Float exactly), evaluated with SYMBOLIC_DIGITS digits: its own rounding is far below the tolerance.
    exact = [{p.symbol: sp.Float(point[p.name], SYMBOLIC_DIGITS) for p in model.params} for point in points]
    residual_worst = 0.0
    if lin.numeric_equilibrium:
        for point, subs in zip(points, exact):
            q_eq = mod.static_equilibrium(**point)
            subs.update({e: sp.Float(float(v), SYMBOLIC_DIGITS) for e, v in zip(lin.equilibrium_symbols, q_eq)})
            rest = np.array(lin.equilibrium_residual.xreplace(subs).evalf(SYMBOLIC_DIGITS), dtype=float).ravel()
            scale = max(float(np.max(np.abs(np.array(lin.K.xreplace(subs).evalf(SYMBOLIC_DIGITS), dtype=float)))), 1.0)
            residual_worst = max(residual_worst, float(np.max(np.abs(rest))) / scale)
    # The transfer functions once for all points (the generated functions are vectorised over parameter
    # arrays, index [..., k, j, :]): a large model's tf_num expands 137 determinants however many points
    # it gets, so one batched call costs what a single point does.
    batch = {p.name: np.array([point[p.name] for point in points], dtype=float) for p in model.params}
    nums = np.asarray(mod.tf_num(**batch)) if pairs else None
    dens = np.asarray(mod.tf_den(**batch)).reshape(len(points), -1) if pointwise and not lin.numeric_equilibrium else None
    worst = 0.0
    for at, (point, subs) in enumerate(zip(points, exact)):
        for matrix, generated in functions.values():
            want = np.array(matrix.xreplace(subs).evalf(SYMBOLIC_DIGITS), dtype=float).reshape(matrix.shape)
            got = np.asarray(generated(**point)).reshape(matrix.shape)
            # Norm-wise: relative to the matrix's largest entry, so a structural zero computed
            # as a cancellation residue (1e-11 N m/rad beside 1e5) does not count as an error.
            scale = max(float(np.max(np.abs(want), initial=0.0)), 1e-300)
            worst = max(worst, float(np.max(np.abs(got - want), initial=0.0)) / scale)
        num = nums[at] if pairs else None
        rational = {sym: sp.Rational(repr(float(v))) for sym, v in subs.items()}
        if pointwise and not lin.numeric_equilibrium:
            want = np.array([float(c) for c in determinant_poly(impedance(lin).xreplace(rational)).all_coeffs()])
            got = dens[at]
            worst = max(worst, float(np.max(np.abs(got[got.size - want.size:] - want))) / float(np.max(np.abs(want))))
        for k, j in pairs:
            if pointwise:
                poly = determinant_poly(bordered(lin, k, j).xreplace(rational))
                want = np.array([float(c) for c in poly.all_coeffs()])
            else:
                poly = tf.num[(model.outputs[k].name, model.inputs[j].name)]
                want = np.array([float(c.xreplace(subs).evalf(SYMBOLIC_DIGITS)) for c in poly.all_coeffs()])
            got = num[k, j, num.shape[-1] - len(want):]
            scale = max(float(np.max(np.abs(want))), 1e-300)
            worst = max(worst, float(np.max(np.abs(got - want))) / scale)
    detail = (f"{len(functions)} functions and {len(pairs)} numerators at {len(points)} parameter sets, "
              f"largest relative error {worst:.1e} (tolerance {GENERATED_TOLERANCE:.0e}: float64 against the "
              f"symbolic forms to {SYMBOLIC_DIGITS} digits)")
    if lin.numeric_equilibrium:
        detail += f"; symbolic equations at the generated equilibrium leave {residual_worst:.1e} m (residual / stiffness)"
    return worst < GENERATED_TOLERANCE and residual_worst < 1e-10, detail


BUILTIN: tuple[tuple[str, str, Callable[[Derivation, int], tuple[bool, str]]], ...] = (
    ("newton_lagrange", "Newton and Lagrange forms agree", check_newton_lagrange),
    ("cramer_vs_state_space", "impedance-matrix TFs equal C (sI - A)^-1 B + D", check_cramer_vs_state_space),
    ("generated_vs_symbolic", "generated code equals the symbolic expressions", check_generated_code),
)


#: Outcomes per derivation and seed: the checks are pure functions of them, and derivations are cached per model.
_OUTCOMES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def run_checks(model: Model, seed: int = 0) -> list[CheckOutcome]:
    """Run every built-in check and the model's own; a crashing check fails with its error.

    ``seed`` draws the random points of the checks that compare values. The outcomes are
    kept with the model's (cached) derivation, so asking twice costs nothing.
    """
    d = derive(model)
    by_seed = _OUTCOMES.setdefault(d, {})
    if seed not in by_seed:
        by_seed[seed] = _run_checks(model, d, seed)
    return list(by_seed[seed])


def _run_checks(model: Model, d: Derivation, seed: int = 0) -> list[CheckOutcome]:
    checks = list(BUILTIN)
    if _is_linear(d):
        checks.insert(1, ("linearization_exact", "linearization of the linear model is exact", check_linearization))
    context = CheckContext(d)
    # The model's own checks get a context that hands them numbers (they import only the model layer).
    checks += [(c.name, c.description, lambda _d, _seed, run=c.run: run(context)) for c in model.checks]
    outcomes = []
    for name, description, run in checks:
        try:
            passed, detail = run(d, seed)
        except SymvehError as exc:
            passed, detail = False, str(exc)
        outcomes.append(CheckOutcome(model.name, name, description, bool(passed), detail))
    return outcomes
