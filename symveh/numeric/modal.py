"""Undamped modes and damped poles of a model at one parameter set."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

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
        component is +1.
    poles : numpy.ndarray of complex
        Eigenvalues of A, ascending by natural frequency (then imaginary part).
    wn_rad_s, zeta : numpy.ndarray
        Natural frequency ``|p|`` and damping ratio ``-Re(p)/|p|`` of each pole.
    """

    coordinates: list[str]
    undamped_wn_rad_s: np.ndarray
    undamped_wn_hz: np.ndarray
    mode_shapes: np.ndarray
    poles: np.ndarray
    wn_rad_s: np.ndarray
    zeta: np.ndarray

    def to_json(self) -> dict:
        """The command line's JSON contract for ``symveh modes``."""
        return {
            "coordinates": self.coordinates,
            "undamped_wn_rad_s": self.undamped_wn_rad_s.tolist(),
            "undamped_wn_hz": self.undamped_wn_hz.tolist(),
            "mode_shapes": self.mode_shapes.tolist(),
            "poles": [[float(p.real), float(p.imag)] for p in self.poles],
            "wn_rad_s": self.wn_rad_s.tolist(),
            "zeta": self.zeta.tolist(),
        }


def modes(model: Model, params: Overrides | ParameterSet | None = None) -> Modes:
    """Undamped modes from ``K v = w^2 M v`` and damped poles from ``eig(A)``."""
    mod = load_generated(model)
    values = ParameterSet.of(model, params).single("modes")
    # The operating point once for the three matrix calls (solved numerically where it has no closed form).
    point = {**values, "equilibrium": mod.static_equilibrium(**values)}
    M, K = mod.mass_matrix(**point), mod.stiffness_matrix(**point)
    lam, vecs = scipy.linalg.eig(K, M)
    lam = lam.real
    order = np.argsort(lam)
    wn = np.sqrt(np.clip(lam[order], 0.0, None))
    shapes = vecs[:, order].real.T
    for row in shapes:
        big = row[np.argmax(np.abs(row))]
        row /= big
    A = mod.state_matrix(**point)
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
        poles=poles,
        wn_rad_s=pole_wn,
        zeta=zeta,
    )
