"""Static equilibrium and the linear model there, straight from the derivation (no generated code).

The generated module of a model with a numerically solved operating point
carries its own vectorized Newton solver (:mod:`symveh.codegen.equilibrium`).
This module is the independent route: scipy's ``root`` on the lambdified
equations at rest, then the symbolic linear model (whose matrices are
functions of the parameters and of the operating point, see
:attr:`symveh.linear.LinearModel.numeric_equilibrium`) evaluated there.  It
serves models that have not been generated yet and checks the generated
solver.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
import scipy.optimize
import sympy as sp

from symveh.codegen import equilibrium as _generated
from symveh.derivation import Derivation
from symveh.errors import SymvehError
from symveh.linear import at_rest, rest_unknowns
from symveh.numeric import parameter_values

#: Residual over stiffness (m or rad) below which a point balances: the generated solver's bound.
RESIDUAL_TOL = _generated.RESIDUAL_TOL


def _balance(r: np.ndarray, J: np.ndarray) -> float:
    """The largest |residual| / largest |entry| of its Jacobian row (inf where a row without stiffness is loaded)."""
    stiffness = np.max(np.abs(J), axis=-1) if J.size else np.zeros(r.shape)
    with np.errstate(invalid="ignore", divide="ignore"):
        scaled = np.where(stiffness > 0, np.abs(r) / np.where(stiffness > 0, stiffness, 1.0),
                          np.where(r == 0, 0.0, np.inf))
    scaled = np.where(np.isfinite(scaled), scaled, np.inf)
    return float(np.max(scaled, initial=0.0))


def solve(d: Derivation, params: Mapping[str, float | str] | None = None,
          guess: Mapping[str, float] | None = None) -> dict[str, float]:
    """The static equilibrium at a parameter set, by ``scipy.optimize.root`` (hybr) with the exact Jacobian.

    Accepted when every equation's residual over the largest entry of its
    Jacobian row (force / stiffness) is at most :data:`RESIDUAL_TOL` (m or
    rad), as the generated solver; otherwise solved again from a few fixed
    starts about the guess.

    Parameters
    ----------
    d : Derivation
    params : mapping, optional
        Parameter overrides (units allowed, as for :func:`symveh.numeric.parameter_values`).
    guess : mapping, optional
        Coordinate (or internal state) name -> starting value; default all zero
        (the model's reference position).

    Returns
    -------
    dict
        Coordinate name -> value (SI), then internal state name -> value.

    Raises
    ------
    SymvehError
        When no start reaches a balanced point (the sentence names the largest residual left and where).
    """
    model, lin = d.model, d.linear
    values = parameter_values(model, params)
    numbers = {p.symbol: values[p.name] for p in model.params}
    if lin.numeric_equilibrium:
        # The linear model already holds both: K at the operating point is the Jacobian
        # of the equations at rest there.
        variables, residual, stiffness = lin.equilibrium_symbols, lin.equilibrium_residual, lin.K
        if lin.n_states:  # K covers the coordinates only; the states' equations at rest join them
            stiffness = residual.jacobian(variables)
    else:
        variables, residual = rest_unknowns(d), at_rest(d)
        stiffness = residual.jacobian(variables)
    f = sp.lambdify([variables], list(residual.xreplace(numbers)), "numpy")
    jac = sp.lambdify([variables], stiffness.xreplace(numbers), "numpy")
    signals = (*model.coordinates, *model.states)
    x0 = np.array([float((guess or {}).get(q.name, 0.0)) for q in signals])

    def residual_of(x):
        return np.asarray(f(x), dtype=float)

    def jacobian_of(x):
        return np.asarray(jac(x), dtype=float)

    best = None
    # The guess first, then the generated solver's fixed starts (a start on a contact's kink stalls).
    for start in (x0, *(x0 + s for s in (-1e-3, 1e-3, -1e-2, 1e-2, -0.1, 0.1))):
        with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
            sol = scipy.optimize.root(residual_of, start, jac=jacobian_of, method="hybr", tol=1e-13)
            r, J = residual_of(sol.x), jacobian_of(sol.x)
        # Beyond FAR the forces fade rather than balance (their residual may underflow to zero).
        left = _balance(r, J) if np.all(np.abs(sol.x) <= _generated.FAR) else np.inf
        if best is None or left < best[0]:
            best = (left, sol.x, r)
        if left <= RESIDUAL_TOL:
            break
    left, x, r = best
    if not left <= RESIDUAL_TOL:
        row = int(np.argmax(np.where(np.isfinite(r), np.abs(r), np.inf)))
        at = ", ".join(f"{q.name} = {v:.4g} {q.unit}" for q, v in zip(signals, x))
        force = _generated.FORCE_UNITS.get(signals[row].unit, "") if row < len(model.coordinates) else ""
        raise SymvehError(f"{model.name}: no static equilibrium found for these parameters (largest residual "
                          f"{abs(r[row]):.4g}{force} in the {signals[row].name} equation, at {at}); "
                          "check the forces at rest or --set other values.")
    return {q.name: float(v) for q, v in zip(signals, x)}


@dataclass(frozen=True)
class NumericLinearModel:
    """``M q'' + C q' + K q + Kw w = B0 u + B1 u'`` in numbers, about the static equilibrium ``point``.

    ``internal`` holds the internal states' blocks ``Kw, E, Gq, Gv, Gw, Hu,
    Hd`` by name (empty for a model without them).
    """

    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    B0: np.ndarray
    B1: np.ndarray
    point: dict[str, float]
    internal: dict[str, np.ndarray] = field(default_factory=dict)

    def state_matrices(self) -> tuple[np.ndarray, np.ndarray]:
        """``A, B`` of the exact realization ``x = [q, q' - M^-1 B1 u, w - E^-1 Hd u]`` (see :mod:`symveh.linear`)."""
        n = self.M.shape[0]
        N = np.linalg.solve(self.M, self.B1)
        if not self.internal:
            A = np.block([[np.zeros((n, n)), np.eye(n)],
                          [-np.linalg.solve(self.M, self.K), -np.linalg.solve(self.M, self.C)]])
            B = np.vstack([N, np.linalg.solve(self.M, self.B0 - self.C @ N)])
            return A, B
        b = self.internal
        m = b["E"].shape[0]
        Nw = np.linalg.solve(b["E"], b["Hd"])
        A = np.block([[np.zeros((n, n)), np.eye(n), np.zeros((n, m))],
                      [np.linalg.solve(self.M, -np.hstack([self.K, self.C, b["Kw"]]))],
                      [np.linalg.solve(b["E"], np.hstack([b["Gq"], b["Gv"], b["Gw"]]))]])
        B = np.vstack([N, np.linalg.solve(self.M, self.B0 - self.C @ N - b["Kw"] @ Nw),
                       np.linalg.solve(b["E"], b["Gv"] @ N + b["Gw"] @ Nw + b["Hu"])])
        return A, B


def linearize(d: Derivation, params: Mapping[str, float | str] | None = None) -> NumericLinearModel:
    """The linear model at the static equilibrium of one parameter set.

    The operating point goes in as early as it is safe to: the symbolic
    Jacobians are taken once with rates and inputs already zero (see
    :func:`symveh.linear.linearize`), and parameters and equilibrium are
    substituted into them as numbers.
    """
    model, lin = d.model, d.linear
    values = parameter_values(model, params)
    numbers = {p.symbol: values[p.name] for p in model.params}
    point = solve(d, values) if lin.numeric_equilibrium else {
        q.name: float(sp.sympify(lin.operating_point[s]).xreplace(numbers)) for q, s in
        zip((*model.coordinates, *model.states), rest_unknowns(d))}
    if lin.numeric_equilibrium:
        numbers.update({e: point[q.name] for q, e in zip((*model.coordinates, *model.states), lin.equilibrium_symbols)})

    def num(matrix: sp.Matrix) -> np.ndarray:
        return np.array(matrix.xreplace(numbers).evalf(), dtype=float).reshape(matrix.shape)

    internal = {name: num(getattr(lin, name)) for name in ("Kw", "E", "Gq", "Gv", "Gw", "Hu", "Hd")} if lin.n_states else {}
    return NumericLinearModel(num(lin.M), num(lin.C), num(lin.K), num(lin.B0), num(lin.B1), point, internal)
