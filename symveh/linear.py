"""Linearization into M, C, K and input matrices, and the exact state space.

The linear model is ``M q'' + C q' + K q = B0 u + B1 u'``.  Inputs that act
through a damper (``B1 != 0``) are realized exactly without ``u'`` using the
states ``x = [q; p]`` with ``p = q' - M^-1 B1 u``::

    A = [[0, I], [-M^-1 K, -M^-1 C]]
    B = [[M^-1 B1], [M^-1 (B0 - C M^-1 B1)]]

sympy's own linearizer refuses derivatives of specified inputs, so the
Jacobians are taken here directly, with ``u'`` as a variable of its own.

Internal states ``w`` add ``Kw w`` to the left and their own first-order
equations ``E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'``.  The state vector is
then ``x = [q; p; r]`` with ``r = w - E^-1 Hd u`` (``r = w`` unless an internal
state is driven by an input's rate; then the state is named ``<w>_shifted``),
and with ``N = M^-1 B1``, ``Nw = E^-1 Hd``::

    A = [[0, I, 0], [-M^-1 K, -M^-1 C, -M^-1 Kw], [E^-1 Gq, E^-1 Gv, E^-1 Gw]]
    B = [[N], [M^-1 (B0 - C N - Kw Nw)], [E^-1 (Gv N + Gw Nw + Hu)]]

The operating point is the static equilibrium: the origin, a closed-form
solution, or (for equations at rest that are not linear in ``q``) the symbols
``<coordinate>__eq`` standing for a point the generated code solves
numerically (:mod:`symveh.codegen.equilibrium`).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from symveh.errors import SymvehError
from symveh.jacobian import JacobiansAt
from symveh.model import Model
from symveh.replace import xreplace


@dataclass(frozen=True)
class LinearModel:
    """``M q'' + C q' + K q + Kw w = B0 u + B1 u'``, the internal states' equations and the output map.

    The internal states obey ``E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'``
    (every block with zero rows or columns for a model without them).
    Outputs are ``y = Cq q + Cv q' + Ca q'' + Cw w + Cwd w' + Du u + Dd u'``
    (deviations from the operating point).  All matrices are in plain
    parameter symbols.
    """

    M: sp.Matrix
    C: sp.Matrix
    K: sp.Matrix
    B0: sp.Matrix
    B1: sp.Matrix
    Cq: sp.Matrix
    Cv: sp.Matrix
    Ca: sp.Matrix
    Du: sp.Matrix
    Dd: sp.Matrix
    Kw: sp.Matrix
    E: sp.Matrix
    Gq: sp.Matrix
    Gv: sp.Matrix
    Gw: sp.Matrix
    Hu: sp.Matrix
    Hd: sp.Matrix
    Cw: sp.Matrix
    Cwd: sp.Matrix
    operating_point: dict
    exact: bool
    equilibrium_residual: sp.Matrix | None = None

    @property
    def dof(self) -> int:
        """Number of generalized coordinates."""
        return self.M.shape[0]

    @property
    def n_states(self) -> int:
        """Number of internal states."""
        return self.E.shape[0]

    @property
    def size(self) -> int:
        """Coordinates plus internal states: the size of the impedance matrix."""
        return self.dof + self.n_states

    def extended(self) -> ExtendedModel:
        """The coordinates and internal states as one second-order system (see :class:`ExtendedModel`)."""
        if not self.n_states:
            return ExtendedModel(self.M, self.C, self.K, self.B0, self.B1, self.Cq, self.Cv, self.Ca, self.Du, self.Dd)
        n, m = self.dof, self.n_states
        return ExtendedModel(
            M=sp.diag(self.M, sp.zeros(m, m)),
            C=sp.Matrix(sp.BlockMatrix([[self.C, sp.zeros(n, m)], [-self.Gv, self.E]])),
            K=sp.Matrix(sp.BlockMatrix([[self.K, self.Kw], [-self.Gq, -self.Gw]])),
            B0=self.B0.col_join(self.Hu), B1=self.B1.col_join(self.Hd),
            Cq=self.Cq.row_join(self.Cw), Cv=self.Cv.row_join(self.Cwd), Ca=self.Ca.row_join(sp.zeros(self.Ca.rows, m)),
            Du=self.Du, Dd=self.Dd,
        )

    @property
    def numeric_equilibrium(self) -> bool:
        """True when the operating point is a static equilibrium solved numerically.

        The matrices are then functions of the parameters *and* of the
        operating-point symbols ``<coordinate>__eq`` (and ``<state>__eq``);
        ``equilibrium_residual`` (the equations at rest, in those symbols, the
        internal states' after the coordinates') vanishes at the equilibrium.
        """
        return self.equilibrium_residual is not None

    @property
    def equilibrium_symbols(self) -> tuple[sp.Symbol, ...]:
        """The operating-point symbols, coordinates then internal states (empty for a closed-form point)."""
        return tuple(self.operating_point.values()) if self.numeric_equilibrium else ()

    def _repr_latex_(self) -> str:
        """Jupyter: the linear equations and their matrices (:mod:`symveh.rich_display`)."""
        from symveh.rich_display import linear_latex

        return linear_latex(self)


@dataclass(frozen=True)
class ExtendedModel:
    """Coordinates and internal states ``[q; w]`` as one system ``M s^2 + C s + K``.

    ``M = diag(M, 0)``, ``C = [[C, 0], [-Gv, E]]``, ``K = [[K, Kw], [-Gq, -Gw]]``,
    input columns ``[B0; Hu] + [B1; Hd] s`` and output maps ``[Cq, Cw]``,
    ``[Cv, Cwd]``, ``[Ca, 0]``: its impedance is again a polynomial matrix, so
    Cramer's rule and the bordered determinants apply unchanged.  Without
    internal states it is the linear model's own matrices.
    """

    M: sp.Matrix
    C: sp.Matrix
    K: sp.Matrix
    B0: sp.Matrix
    B1: sp.Matrix
    Cq: sp.Matrix
    Cv: sp.Matrix
    Ca: sp.Matrix
    Du: sp.Matrix
    Dd: sp.Matrix


def equilibrium_symbol(q: sp.Symbol) -> sp.Symbol:
    """The symbol for coordinate ``q`` at a numerically solved operating point (``z__eq``)."""
    return sp.Symbol(f"{q.name}__eq", real=True)


def at_rest(derivation) -> sp.Matrix:
    """The equations with every rate, acceleration and input zero: ``f(q, 0, 0)``, in plain symbols.

    With internal states, their first-order equations at rest follow the
    coordinates' (unknowns ``q`` and ``w``, see :func:`rest_unknowns`).
    """
    return derivation.plain_at_rest


def rest_unknowns(derivation) -> tuple[sp.Symbol, ...]:
    """The unknowns of :func:`at_rest`: the coordinates, then the internal states."""
    return (*derivation.symbols.q, *derivation.symbols.w)


def static_equilibrium(derivation) -> dict:
    """The operating point with all rates and inputs zero: ``f(q, 0, 0) = 0``.

    Returns a mapping of plain coordinate symbols (and internal-state symbols,
    see :func:`rest_unknowns`) to values: all zero when the origin is an
    equilibrium (every model measured from static equilibrium), the
    closed-form solution when the equations at rest are linear in ``q``, and
    otherwise the operating-point symbols of :func:`equilibrium_symbol`, whose
    values the generated code solves for numerically at each parameter set.
    """
    at_rest_eqs = at_rest(derivation)
    unknowns = rest_unknowns(derivation)
    origin = {q: 0 for q in unknowns}
    if all(_vanishes(e.xreplace(origin)) for e in at_rest_eqs):
        return origin
    if not all(e.is_polynomial(*unknowns) and sp.Poly(e, *unknowns).total_degree() <= 1 for e in at_rest_eqs):
        return {q: equilibrium_symbol(q) for q in unknowns}
    solutions = sp.solve(list(at_rest_eqs), list(unknowns), dict=True)
    if not solutions:
        raise SymvehError(
            f"model {derivation.model.name!r} has no static equilibrium symveh can solve for; "
            "measure its coordinates from equilibrium or give an operating point."
        )
    return solutions[0]


def _vanishes(expr: sp.Expr) -> bool:
    """True when ``expr`` is identically zero: ``simplify`` decides, unless one value already shows it is not.

    The value is taken at distinct positive rationals (valid for real, positive
    and nonnegative symbols) to 50 digits; a nonzero there proves the
    expression nonzero and saves simplify (0.1 s on the nonlinear full car).
    """
    if expr == 0:
        return True
    free = sorted(expr.free_symbols, key=str)
    generic = all(s.is_negative is not True and s.is_nonpositive is not True and s.is_integer is None
                  and s.is_zero is not True for s in free)
    if generic:
        value = expr.xreplace({s: sp.Rational(7 + 3 * k, 5 + k) for k, s in enumerate(free)}).evalf(50)
        if value.is_Number and value.is_finite and abs(value) > 1e-20:
            return False
    return sp.simplify(expr) == 0


def _column(entries) -> sp.Matrix:
    return sp.Matrix(len(entries), 1, list(entries))


def _is_numeric_point(point: dict) -> bool:
    return bool(point) and all(v == equilibrium_symbol(q) for q, v in point.items())


def linearize(derivation, operating_point: dict | None = None, use_symengine: bool | None = None) -> LinearModel:
    """Linearize the Newton form about an operating point.

    Parameters
    ----------
    derivation : symveh.derivation.Derivation
        The derived model.
    operating_point : dict, optional
        Plain coordinate symbol -> value; default: the static equilibrium.
    use_symengine : bool, optional
        Take the Jacobians with symengine (default :data:`symveh.jacobian.USE_SYMENGINE`);
        False for the sympy route.  Both give the same matrices.

    Returns
    -------
    LinearModel
        Exact (``exact=True``) when the model is linear.
    """
    model: Model = derivation.model
    sym = derivation.symbols
    residual = derivation.plain_newton
    if residual.free_symbols & set(sym.udd):
        raise SymvehError(
            f"model {model.name!r} uses the second derivative of an input; "
            "only inputs and their first derivatives can be realized."
        )
    point = dict(static_equilibrium(derivation) if operating_point is None else operating_point)
    # Solutions leave out unknowns they do not fix; a state the equations at rest do not pin is taken at zero.
    point.update({w: 0 for w in sym.w if w not in point})
    rest = {s: 0 for s in (*sym.qd, *sym.qdd, *sym.u, *sym.ud, *sym.wd)}
    op = {**point, **rest}
    numeric_point = _is_numeric_point(point)

    # A Jacobian in some variables at the operating point needs only those variables
    # free: every other variable is independent of them, so its value can go in first
    # (symveh.jacobian; symengine differentiates where it is installed).
    jacobian = JacobiansAt(residual, op, early=rest, use_symengine=use_symengine)
    M = jacobian(sym.qdd)
    C = jacobian(sym.qd)
    K = jacobian(sym.q)
    B0 = -jacobian(sym.u)
    B1 = -jacobian(sym.ud)

    dq = _column([q - point.get(q, 0) for q in sym.q])
    dw = _column([w - point.get(w, 0) for w in sym.w])
    blocks = _first_order_blocks(derivation, fo_jacobian := JacobiansAt(
        derivation.plain_first_order, op, early=rest, use_symengine=use_symengine), jacobian)
    # Exact when each equation is its linearization: the equations less their value at the point and
    # the linear terms expand to zero (never at a numerically solved point).
    exact = not numeric_point and jacobian.is_affine(
        M * _column(sym.qdd) + C * _column(sym.qd) + K * dq + blocks["Kw"] * dw
        - B0 * _column(sym.u) - B1 * _column(sym.ud))
    if sym.w:
        exact = exact and fo_jacobian.is_affine(
            blocks["E"] * _column(sym.wd) - blocks["Gq"] * dq - blocks["Gv"] * _column(sym.qd)
            - blocks["Gw"] * dw - blocks["Hu"] * _column(sym.u) - blocks["Hd"] * _column(sym.ud))
        if blocks["E"].det() == 0:
            raise SymvehError(
                f"the first-order equations of model {model.name!r} do not determine the states' rates "
                "(their rate matrix E is singular); give each state's rate a nonzero coefficient."
            )

    outputs = sp.Matrix([sym.to_plain(y.expr) for y in model.outputs]) if model.outputs else sp.zeros(0, 1)
    if outputs.free_symbols & set(sym.udd):
        raise SymvehError(f"an output of model {model.name!r} uses the second derivative of an input; remove it.")
    jac = JacobiansAt(outputs, op, early=rest, use_symengine=use_symengine)
    memo = {}
    return LinearModel(
        M=M, C=C, K=K, B0=B0, B1=B1,
        Cq=jac(sym.q), Cv=jac(sym.qd), Ca=jac(sym.qdd), Du=jac(sym.u), Dd=jac(sym.ud),
        Cw=jac(sym.w), Cwd=jac(sym.wd), **blocks,
        operating_point=point, exact=exact,
        equilibrium_residual=at_rest(derivation).applyfunc(lambda e: xreplace(e, point, memo)) if numeric_point else None,
    )


def _first_order_blocks(derivation, fo_jacobian: JacobiansAt, jacobian: JacobiansAt) -> dict[str, sp.Matrix]:
    """``Kw`` of the coordinates' equations and ``E, Gq, Gv, Gw, Hu, Hd`` of the states' (empty without states)."""
    sym = derivation.symbols
    n, m, nu = len(sym.q), len(sym.w), len(sym.u)
    if not m:
        return {"Kw": sp.zeros(n, 0), "E": sp.zeros(0, 0), "Gq": sp.zeros(0, n), "Gv": sp.zeros(0, n),
                "Gw": sp.zeros(0, 0), "Hu": sp.zeros(0, nu), "Hd": sp.zeros(0, nu)}
    fo = derivation.plain_first_order
    if fo.free_symbols & set(sym.udd):
        raise SymvehError(f"a first-order equation of model {derivation.model.name!r} uses the second derivative "
                          "of an input; only inputs and their first derivatives can be realized.")
    return {
        "Kw": jacobian(sym.w),
        "E": fo_jacobian(sym.wd),
        "Gq": -fo_jacobian(sym.q),
        "Gv": -fo_jacobian(sym.qd),
        "Gw": -fo_jacobian(sym.w),
        "Hu": -fo_jacobian(sym.u),
        "Hd": -fo_jacobian(sym.ud),
    }


def inverse(M: sp.Matrix) -> sp.Matrix:
    """Symbolic inverse, exact and cheap for the diagonal mass matrices of most models."""
    if M.is_diagonal():
        return sp.diag(*[1 / d for d in M.diagonal()])
    return M.inv(method="LU").applyfunc(sp.cancel)


@dataclass(frozen=True)
class StateSpaceModel:
    """Symbolic ``x' = A x + B u``, ``y = C x + D u`` with named signals.

    Attributes
    ----------
    states, inputs, outputs : tuple of str
        Signal names in declared order.
    state_descriptions : tuple of str
        What each state is (a shifted velocity state names its shift).
    """

    A: sp.Matrix
    B: sp.Matrix
    C: sp.Matrix
    D: sp.Matrix
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    state_descriptions: tuple[str, ...]

    def _repr_latex_(self) -> str:
        """Jupyter: the state equations and their matrices (:mod:`symveh.rich_display`)."""
        from symveh.rich_display import state_space_latex

        return state_space_latex(self)


def _with_internal_states(lin: LinearModel, Minv, N, MiK, MiC, tidy):
    """``A, B, C, D``, the improper part of the outputs and ``Nw`` for ``x = [q; p; w - Nw u]`` (module docstring)."""
    n, m = lin.dof, lin.n_states
    Einv = inverse(lin.E)
    Nw = (Einv * lin.Hd).applyfunc(tidy)
    MiKw = (Minv * lin.Kw).applyfunc(tidy)
    acc = (-MiK).row_join(-MiC).row_join(-MiKw)                  # rows of p'
    rate = (Einv * lin.Gq).row_join(Einv * lin.Gv).row_join(Einv * lin.Gw).applyfunc(tidy)   # rows of w'
    A = sp.zeros(n, n).row_join(sp.eye(n)).row_join(sp.zeros(n, m)).col_join(acc).col_join(rate)
    B_acc = (Minv * (lin.B0 - lin.C * N - lin.Kw * Nw)).applyfunc(tidy)
    B_rate = (Einv * (lin.Gv * N + lin.Gw * Nw + lin.Hu)).applyfunc(tidy)
    B = N.col_join(B_acc).col_join(B_rate)
    # y = Cq q + Cv q' + Ca q'' + Cw w + Cwd w' + Du u + Dd u' with q' = p + N u, w = r + Nw u,
    # q'' = p' + N u' and w' = r' + Nw u'.
    Cx = lin.Cq.row_join(lin.Cv).row_join(lin.Cw) + lin.Ca * acc + lin.Cwd * rate
    D = lin.Cv * N + lin.Ca * B_acc + lin.Cw * Nw + lin.Cwd * B_rate + lin.Du
    improper = (lin.Dd + lin.Ca * N + lin.Cwd * Nw).applyfunc(sp.cancel)
    return A, B, Cx, D, improper, Nw


def _require_masses(M: sp.Matrix, model: Model) -> None:
    """Refuse a singular mass matrix, naming the massless coordinate and the fix."""
    if M.is_diagonal():
        massless = [q.name for q, m in zip(model.coordinates, M.diagonal()) if m == 0]
    else:
        massless = [] if M.rows > 4 or sp.simplify(M.det()) != 0 else ["(a combination of coordinates)"]
    if massless:
        raise SymvehError(
            f"the mass matrix of model {model.name!r} is singular: {', '.join(massless)} has no mass (a massless "
            "node); give it a mass, or declare it as an internal state with a first-order equation "
            "(spec.state and spec.first_order)."
        )


def state_space(lin: LinearModel, model: Model) -> StateSpaceModel:
    """Exact realization of the linear model (see the module docstring).

    Raises
    ------
    SymvehError
        When the mass matrix is singular (a massless coordinate), or an output
        needs the derivative of an input (an improper output).
    """
    n = lin.dof
    _require_masses(lin.M, model)
    # At a numerically solved operating point the entries hold trig functions and
    # one-sided powers that cancel() cannot shorten (it cost 5 s on the nonlinear full car).
    tidy = sp.expand if lin.numeric_equilibrium else sp.cancel
    Minv = inverse(lin.M)
    N = (Minv * lin.B1).applyfunc(tidy)
    MiK = (Minv * lin.K).applyfunc(tidy)
    MiC = (Minv * lin.C).applyfunc(tidy)
    A = sp.zeros(n, n).row_join(sp.eye(n)).col_join((-MiK).row_join(-MiC))
    B = N.col_join((Minv * (lin.B0 - lin.C * N)).applyfunc(tidy))

    if lin.n_states:
        A, B, Cx, D, improper, Nw = _with_internal_states(lin, Minv, N, MiK, MiC, tidy)
    else:
        Nw = sp.zeros(0, len(model.inputs))
        Cx = (lin.Cq - lin.Ca * MiK).row_join(lin.Cv - lin.Ca * MiC)
        D = lin.Cv * N + lin.Ca * Minv * (lin.B0 - lin.C * N) + lin.Du
        improper = (lin.Dd + lin.Ca * N).applyfunc(sp.cancel)
    for k, j in ((k, j) for k in range(improper.rows) for j in range(improper.cols)):
        if improper[k, j] != 0:
            raise SymvehError(
                f"output {model.outputs[k].name!r} of model {model.name!r} needs the derivative of input "
                f"{model.inputs[j].name!r} (it is improper); drop that output or the damper on that input"
                + (" (or the input's rate in the internal states' equations)." if lin.n_states else ".")
            )

    names, descriptions = [], []
    for q in model.coordinates:
        names.append(q.name)
        descriptions.append(q.description)
    for i, q in enumerate(model.coordinates):
        shift = sum((N[i, j] * sp.Symbol(u.name) for j, u in enumerate(model.inputs)), sp.S.Zero)
        if shift == 0:
            names.append(f"{q.name}_dot")
            descriptions.append(f"rate of {q.name}")
        else:
            names.append(f"p_{q.name}")
            descriptions.append(f"{q.name}' - ({shift}): velocity state free of the input's derivative")
    for i, w in enumerate(model.states):
        shift = sum((Nw[i, j] * sp.Symbol(u.name) for j, u in enumerate(model.inputs)), sp.S.Zero)
        if shift == 0:
            names.append(w.name)
            descriptions.append(w.description)
        else:
            names.append(f"{w.name}_shifted")
            descriptions.append(f"{w.name} - ({shift}): internal state free of the input's derivative")
    return StateSpaceModel(
        A=A, B=B,
        C=Cx.applyfunc(tidy), D=D.applyfunc(tidy),
        states=tuple(names),
        inputs=tuple(u.name for u in model.inputs),
        outputs=tuple(y.name for y in model.outputs),
        state_descriptions=tuple(descriptions),
    )
