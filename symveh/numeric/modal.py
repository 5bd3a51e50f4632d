"""Undamped modes and damped poles of a model at one parameter set."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from symveh.errors import SymvehError
from symveh.model import Model
from symveh.numeric.loader import load_generated
from symveh.numeric.parameters import Overrides, ParameterSet


@dataclass(frozen=True)
class Modes:
    """Undamped modes and damped poles at one parameter set.

    Attributes
    ----------
    coordinates : list of str
    undamped_wn_rad_s, undamped_wn_hz : numpy.ndarray
        Undamped natural frequencies, ascending.
    mode_shapes : numpy.ndarray, shape (modes, coordinates)
        One row per mode, in coordinate order, scaled so that the largest
        component is +1; components below 1e-12 of it (rounding, not motion)
        are exactly 0.
    poles : numpy.ndarray of complex
        Eigenvalues of A, ascending by natural frequency (then imaginary part).
    wn_rad_s, zeta : numpy.ndarray
        Natural frequency ``|p|`` and damping ratio ``-Re(p)/|p|`` of each pole.
    undamped_unstable : numpy.ndarray of bool
        Modes whose ``K v = w^2 M v`` eigenvalue is negative (a negative
        stiffness): they diverge, their frequency is imaginary, and
        ``undamped_wn_rad_s`` is ``nan`` for them.
    undamped_growth_rate : numpy.ndarray
        ``sqrt(-w^2)`` [1/s] of the unstable modes (the rate ``e^{st}`` grows at), 0 for the others.
    """

    coordinates: list[str]
    undamped_wn_rad_s: np.ndarray
    undamped_wn_hz: np.ndarray
    mode_shapes: np.ndarray
    poles: np.ndarray
    wn_rad_s: np.ndarray
    zeta: np.ndarray
    undamped_unstable: np.ndarray | None = None
    undamped_growth_rate: np.ndarray | None = None

    def pole_kinds(self) -> tuple[list[str], list[bool]]:
        """What each pole is, and whether it grows.

        Returns
        -------
        kinds : list of str
            ``"oscillatory"`` (a complex pair), ``"real"`` (non-oscillatory:
            overdamped or first order) or ``"free"`` (zero to rounding: a
            rigid-body or integrating mode that neither decays nor grows).
        unstable : list of bool
            Real part positive beyond rounding (``1e-9`` of the largest ``|p|``).
        """
        scale = float(np.max(np.abs(self.poles))) if len(self.poles) else 0.0
        tol = 1e-9 * scale
        kinds, unstable = [], []
        for p in self.poles:
            if abs(p) <= tol:
                kinds.append("free")
            elif abs(p.imag) <= 1e-9 * abs(p):
                kinds.append("real")
            else:
                kinds.append("oscillatory")
            unstable.append(bool(p.real > tol))
        return kinds, unstable

    def to_json(self) -> dict:
        """The command line's JSON contract for ``symveh modes``."""
        def finite(values):
            return [float(v) if np.isfinite(v) else None for v in values]

        unstable = np.zeros(len(self.undamped_wn_rad_s), bool) if self.undamped_unstable is None \
            else self.undamped_unstable
        growth = np.zeros(len(unstable)) if self.undamped_growth_rate is None else self.undamped_growth_rate
        return {
            "coordinates": self.coordinates,
            "undamped_wn_rad_s": finite(self.undamped_wn_rad_s),
            "undamped_wn_hz": finite(self.undamped_wn_hz),
            "undamped_unstable": [bool(u) for u in unstable],
            "undamped_growth_rate_1_s": [float(g) for g in growth],
            "mode_shapes": self.mode_shapes.tolist(),
            "poles": [[float(p.real), float(p.imag)] for p in self.poles],
            "wn_rad_s": finite(self.wn_rad_s),
            "zeta": finite(self.zeta),
            "pole_kind": self.pole_kinds()[0],
            "pole_unstable": self.pole_kinds()[1],
        }

    def _repr_html_(self) -> str:
        """Jupyter: tables of the undamped modes and the damped poles (:mod:`symveh.rich_display`)."""
        from symveh.rich_display import modes_html

        return modes_html(self)


def modes(model: Model, params: Overrides | ParameterSet | None = None) -> Modes:
    """Undamped modes from ``K v = w^2 M v`` and damped poles from ``eig(A)``."""
    mod = load_generated(model)
    values = ParameterSet.of(model, params).single("modes")
    # The operating point once for the three matrix calls (solved numerically where it has no closed form).
    point = {**values, "equilibrium": mod.static_equilibrium(**values)}
    M, K = mod.mass_matrix(**point), mod.stiffness_matrix(**point)
    A = mod.state_matrix(**point)
    if not (np.all(np.isfinite(M)) and np.all(np.isfinite(K)) and np.all(np.isfinite(A))):
        raise SymvehError(f"the matrices of {model.name} are not finite at these parameters (a value far outside "
                          "the physical range overflows); give values nearer the defaults.")
    lam, vecs = scipy.linalg.eig(K, M)
    if not np.all(np.isfinite(lam)):
        raise SymvehError(f"the undamped modes of {model.name} are not finite at these parameters (the mass matrix "
                          "is singular to working precision: a mass far below the others); give values nearer the "
                          "defaults.")
    lam = lam.real
    order = np.argsort(lam)
    lam = lam[order]
    # Negative K v = w^2 M v eigenvalues (a negative stiffness) are divergent modes, not 0 rad/s; a zero one
    # (to rounding) is a free rigid-body mode at 0 rad/s.
    unstable = lam < -1e-9 * max(float(np.max(np.abs(lam))), 1e-300)
    wn = np.where(unstable, np.nan, np.sqrt(np.clip(lam, 0.0, None)))
    growth = np.where(unstable, np.sqrt(np.clip(-lam, 0.0, None)), 0.0)
    shapes = vecs[:, order].real.T
    for row in shapes:
        big = row[np.argmax(np.abs(row))]
        row /= big
        row[np.abs(row) < 1e-12] = 0.0   # rounding of a component that does not move (1e-18, not motion)
    shapes += 0.0                        # and never -0
    poles = np.linalg.eigvals(A)
    pole_wn = np.abs(poles)
    idx = np.lexsort((poles.imag, pole_wn))
    poles, pole_wn = poles[idx], pole_wn[idx]
    with np.errstate(invalid="ignore", divide="ignore"):
        zeta = np.where(pole_wn > 0, -poles.real / np.where(pole_wn > 0, pole_wn, 1.0), -1.0)
    return Modes(
        coordinates=[q.name for q in model.coordinates],
        undamped_wn_rad_s=wn,
        undamped_wn_hz=wn / (2 * np.pi),
        mode_shapes=shapes,
        undamped_unstable=unstable,
        undamped_growth_rate=growth,
        poles=poles,
        wn_rad_s=pole_wn,
        zeta=zeta,
    )
