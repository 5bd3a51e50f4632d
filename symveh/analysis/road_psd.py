"""ISO 8608 road roughness: displacement power spectral density by class.

``Gd(n) = Gd(n0) (n / n0)^-w`` with the reference spatial frequency
``n0 = 0.1`` cycles/m, waviness ``w = 2``, and ``Gd(n0)`` the geometric mean of
the class: 16e-6 m^3 for class A, four times that for each class after it
(B = 64e-6, ..., H = 16e-6 * 4^7).
"""

from __future__ import annotations

import numpy as np

from symveh.errors import SymvehError

#: Reference spatial frequency of ISO 8608 [cycles/m].
N0 = 0.1

#: Road classes, A (smoothest) to H.
CLASSES = "ABCDEFGH"


def class_gd0(road_class: str) -> float:
    """``Gd(n0)`` of an ISO 8608 class in m^3 (geometric mean of the class).

    Parameters
    ----------
    road_class : str
        One letter, ``"A"`` to ``"H"`` (case-insensitive).
    """
    letter = road_class.strip().upper()
    if len(letter) != 1 or letter not in CLASSES:
        raise SymvehError(f"road class {road_class!r} is not an ISO 8608 class; use one letter from A to H.")
    return 16e-6 * 4.0 ** CLASSES.index(letter)


def iso8608_psd(n: np.ndarray | float, road_class: str, waviness: float = 2.0) -> np.ndarray:
    """Displacement PSD ``Gd(n)`` [m^3] at spatial frequencies ``n`` [cycles/m].

    Parameters
    ----------
    n : array_like
        Spatial frequency in cycles per metre (positive).
    road_class : str
        ISO 8608 class ``"A"`` to ``"H"``.
    waviness : float, default 2
        Exponent ``w`` of the spectrum.

    Returns
    -------
    numpy.ndarray
        One-sided displacement PSD in m^2 / (cycles/m) = m^3.

    Examples
    --------
    >>> float(iso8608_psd(0.1, "A"))
    1.6e-05
    """
    n = np.asarray(n, dtype=float)
    if np.any(n <= 0):
        raise SymvehError("spatial frequencies for the ISO 8608 PSD must be positive; drop n = 0.")
    return class_gd0(road_class) * (n / N0) ** (-waviness)


def temporal_psd(f: np.ndarray | float, speed: float, road_class: str, waviness: float = 2.0) -> np.ndarray:
    """The road PSD seen by a wheel at ``speed`` [m/s], per Hz: ``Gd(f / V) / V`` [m^2/Hz]."""
    if speed <= 0:
        raise SymvehError(f"speed {speed} m/s must be positive for a road PSD in time; give V > 0.")
    f = np.asarray(f, dtype=float)
    return iso8608_psd(f / speed, road_class, waviness) / speed
