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
    mass: sp.Expr = sp.S.Zero
    inertia: sp.Expr = sp.S.Zero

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


def _coordinates(model: Model) -> tuple[int, int]:
    """Indices of the declared lateral and yaw coordinates (the handling role)."""
    roles = model.roles
    if roles.handling is None or roles.speed is None or roles.steer is None:
        raise SymvehError(
            f"model {model.name!r} is not a handling model; declare spec.handling(lateral=y, yaw=psi), "
            "spec.speed(V) and its axles with spec.axle(..., steer=delta) (see models/bicycle.py)."
        )
    names = [q.name for q in model.coordinates]
    return names.index(roles.handling.lateral), names.index(roles.handling.yaw)


@lru_cache(maxsize=8)
def handling_model(model: Model) -> HandlingModel:
    """Reduce ``model`` to the two-state handling model (cached).

    The lateral and yaw coordinates, the speed and the steer input are the
    model's declared roles (:meth:`symveh.model.ModelSpec.handling`,
    :meth:`~symveh.model.ModelSpec.speed`, :meth:`~symveh.model.ModelSpec.axle`).
    """
    i_y, i_psi = _coordinates(model)
    if len(model.coordinates) != 2:
        raise SymvehError(f"model {model.name!r} has {len(model.coordinates)} coordinates; the (beta, r) reduction "
                          "needs exactly the lateral and the yaw coordinate.")
    d = derive(model)
    sym = d.symbols
    V = model.roles.speed
    beta, r = sp.symbols("beta r", real=True)
    y, psi = sym.q[i_y], sym.q[i_psi]
    rates = {sym.qd[i_y]: V * (beta + psi), sym.qd[i_psi]: r}
    M = d.newton.mass_matrix
    if not M.is_diagonal() or M.has(*[q.function for q in model.coordinates]):
        raise SymvehError(f"model {model.name!r} needs a constant diagonal mass matrix for the handling reduction.")
    forcing = [sp.expand(sym.to_plain(f).xreplace(rates)) for f in d.newton.forcing]
    if any(f.has(y) or f.has(psi) for f in forcing):
        raise SymvehError(
            f"the forces of model {model.name!r} depend on y or psi beyond beta = y'/V - psi; "
            "a handling model's forces may depend on sideslip and yaw rate only."
        )
    Y, N = forcing[i_y], forcing[i_psi]
    mass, inertia = M[i_y, i_y], M[i_psi, i_psi]
    delta = sym.u[model.input_index(model.roles.steer)]
    derivatives = {
        "Y_beta": sp.diff(Y, beta), "Y_r": sp.diff(Y, r), "Y_delta": sp.diff(Y, delta),
        "N_beta": sp.diff(N, beta), "N_r": sp.diff(N, r), "N_delta": sp.diff(N, delta),
    }
    derivatives = {k: sp.factor(v) for k, v in derivatives.items()}
    x = [beta, r]
    rhs = sp.Matrix([Y / (mass * V) - r, N / inertia])
    A = rhs.jacobian(x).applyfunc(sp.cancel)
    B = rhs.jacobian(list(sym.u)).applyfunc(sp.cancel)
    accel = {sym.qdd[i_y]: Y / mass, sym.qdd[i_psi]: N / inertia}
    outs = sp.Matrix([sp.expand(sym.to_plain(o.expr).xreplace(accel).xreplace(rates)) for o in model.outputs])
    if outs.has(y) or outs.has(psi):
        raise SymvehError(f"an output of model {model.name!r} depends on y or psi; give outputs in beta and r terms.")
    return HandlingModel(
        model=model, beta=beta, r=r, derivatives=derivatives, lateral_force=Y, yaw_moment=N,
        A=A, B=B, C=outs.jacobian(x).applyfunc(sp.cancel), D=outs.jacobian(list(sym.u)).applyfunc(sp.cancel),
        outputs=tuple(o.name for o in model.outputs), mass=mass, inertia=inertia,
    )
