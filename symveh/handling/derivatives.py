"""Stability and control derivatives and the two-state (beta, r) model, derived from the model.

The bicycle model is written in the coordinates ``y`` and ``psi``.  With
``y' = V (beta + psi)`` and ``psi' = r`` its Newton forcing becomes a function of
``beta``, ``r`` and the inputs alone (the heading drops out: a check of the
model), and ``m y'' = m V (beta' + r)`` gives the lateral equation.  The six
derivatives are the partial derivatives of the lateral force ``Y`` and yaw
moment ``N`` with respect to ``beta``, ``r`` and ``delta``; nothing is typed in.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from symveh.derivation import derive
from symveh.errors import SymvehError
from symveh.model import Model

#: The derivatives, their symbols in LaTeX and what each one means.
DERIVATIVES: dict[str, tuple[str, str]] = {
    "Y_beta": (r"Y_{\beta}", "damping in sideslip: lateral force per radian of sideslip"),
    "Y_r": (r"Y_{r}", "coupling: lateral force per rad/s of yaw rate"),
    "Y_delta": (r"Y_{\delta}", "control force: lateral force per radian of steer"),
    "N_beta": (r"N_{\beta}", "coupling, static directional (weathercock) stability: yaw moment per radian of sideslip"),
    "N_r": (r"N_{r}", "yaw damping: yaw moment per rad/s of yaw rate"),
    "N_delta": (r"N_{\delta}", "control moment: yaw moment per radian of steer"),
}

#: SI units of the derivatives.
DERIVATIVE_UNITS = {"Y_beta": "N/rad", "Y_r": "N*s/rad", "Y_delta": "N/rad",
                    "N_beta": "N*m/rad", "N_r": "N*m*s/rad", "N_delta": "N*m/rad"}


@dataclass(frozen=True)
class HandlingModel:
    """The bicycle model reduced to the states ``beta`` and ``r``.

    Attributes
    ----------
    model : Model
    beta, r : sympy.Symbol
        The state symbols.
    derivatives : dict
        ``"Y_beta"`` ... ``"N_delta"`` -> sympy expression in the parameters.
    lateral_force, yaw_moment : sympy.Expr
        ``Y(beta, r, u)`` and ``N(beta, r, u)``.
    A, B : sympy.Matrix
        ``[beta', r'] = A [beta, r] + B u`` with ``u`` the model's inputs.
    C, D : sympy.Matrix
        Every model output in terms of ``beta``, ``r`` and ``u``.
    outputs : tuple of str
    """

    model: Model
    beta: sp.Symbol
    r: sp.Symbol
    derivatives: dict
    lateral_force: sp.Expr
    yaw_moment: sp.Expr
    A: sp.Matrix
    B: sp.Matrix
    C: sp.Matrix
    D: sp.Matrix
    outputs: tuple[str, ...]

    @property
    def symbols(self) -> dict[str, sp.Symbol]:
        """Parameter name -> symbol."""
        return {p.name: p.symbol for p in self.model.params}

    def latex(self) -> str:
        """The six derivatives as a LaTeX ``align*`` with their meanings."""
        lines = [r"\begin{align*}"]
        for name, (tex, meaning) in DERIVATIVES.items():
            lines.append(rf"{tex} &= {sp.latex(self.derivatives[name])} && \text{{{meaning}}} \\")
        lines.append(r"\end{align*}")
        return "\n".join(lines)


def _require(model: Model) -> None:
    names = [q.name for q in model.coordinates]
    params = {p.name for p in model.params}
    inputs = {u.name for u in model.inputs}
    if names[:2] != ["y", "psi"] or "V" not in params or "delta" not in inputs:
        raise SymvehError(
            f"model {model.name!r} is not a handling model; it needs coordinates y and psi, a speed parameter V "
            "and a steer input delta (see models/bicycle.py)."
        )


@lru_cache(maxsize=8)
def handling_model(model: Model) -> HandlingModel:
    """Reduce ``model`` to the two-state handling model (cached)."""
    _require(model)
    d = derive(model)
    sym = d.symbols
    V = model.param("V").symbol
    beta, r = sp.symbols("beta r", real=True)
    y, psi = sym.q[0], sym.q[1]
    rates = {sym.qd[0]: V * (beta + psi), sym.qd[1]: r}
    M = d.newton.mass_matrix
    if not M.is_diagonal() or M.has(*[q.function for q in model.coordinates]):
        raise SymvehError(f"model {model.name!r} needs a constant diagonal mass matrix for the handling reduction.")
    forcing = [sp.expand(sym.to_plain(f).xreplace(rates)) for f in d.newton.forcing]
    if any(f.has(y) or f.has(psi) for f in forcing):
        raise SymvehError(
            f"the forces of model {model.name!r} depend on y or psi beyond beta = y'/V - psi; "
            "a handling model's forces may depend on sideslip and yaw rate only."
        )
    Y, N = forcing
    mass, inertia = M[0, 0], M[1, 1]
    delta = sym.u[[u.name for u in model.inputs].index("delta")]
    derivatives = {
        "Y_beta": sp.diff(Y, beta), "Y_r": sp.diff(Y, r), "Y_delta": sp.diff(Y, delta),
        "N_beta": sp.diff(N, beta), "N_r": sp.diff(N, r), "N_delta": sp.diff(N, delta),
    }
    derivatives = {k: sp.factor(v) for k, v in derivatives.items()}
    x = [beta, r]
    rhs = sp.Matrix([Y / (mass * V) - r, N / inertia])
    A = rhs.jacobian(x).applyfunc(sp.cancel)
    B = rhs.jacobian(list(sym.u)).applyfunc(sp.cancel)
    accel = {sym.qdd[0]: Y / mass, sym.qdd[1]: N / inertia}
    outs = sp.Matrix([sp.expand(sym.to_plain(o.expr).xreplace(accel).xreplace(rates)) for o in model.outputs])
    if outs.has(y) or outs.has(psi):
        raise SymvehError(f"an output of model {model.name!r} depends on y or psi; give outputs in beta and r terms.")
    return HandlingModel(
        model=model, beta=beta, r=r, derivatives=derivatives, lateral_force=Y, yaw_moment=N,
        A=A, B=B, C=outs.jacobian(x).applyfunc(sp.cancel), D=outs.jacobian(list(sym.u)).applyfunc(sp.cancel),
        outputs=tuple(o.name for o in model.outputs),
    )
