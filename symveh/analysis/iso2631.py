"""ISO 2631-1 frequency weightings Wk (vertical) and Wd (horizontal).

Built from the transfer functions of ISO 2631-1:1997, Annex A (Table A.2 for
the parameters), ``s = j 2 pi f``:

- band limiting, high pass ``s^2 / (s^2 + sqrt(2) w1 s + w1^2)`` and low pass
  ``1 / (1 + sqrt(2) s / w2 + (s / w2)^2)``, f1 = 0.4 Hz, f2 = 100 Hz;
- acceleration-velocity transition ``(1 + s / w3) / (1 + s / (Q4 w4) + (s / w4)^2)``;
- upward step ``(1 + s / (Q5 w5) + (s / w5)^2) / (1 + s / (Q6 w6) + (s / w6)^2) (w5 / w6)^2``.

Wk: f3 = f4 = 12.5 Hz, Q4 = 0.63, f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91.
Wd: f3 = f4 = 2.0 Hz, Q4 = 0.63, no upward step.

In time, :func:`weight_signal` applies the same filter, mapped to discrete
time by scipy's bilinear transform, to a sampled signal.
"""

from __future__ import annotations

import numpy as np
import scipy.signal

from symveh.errors import SymvehError

#: Parameters (Hz, dimensionless Q) of ISO 2631-1:1997 Table A.2.
PARAMETERS = {
    "Wk": {"f1": 0.4, "f2": 100.0, "f3": 12.5, "f4": 12.5, "Q4": 0.63, "f5": 2.37, "Q5": 0.91, "f6": 3.35, "Q6": 0.91},
    "Wd": {"f1": 0.4, "f2": 100.0, "f3": 2.0, "f4": 2.0, "Q4": 0.63},
}


def weighting_tf(name: str, band_limited: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Numerator and denominator (highest power of s first) of weighting ``name`` (``"Wk"`` or ``"Wd"``)."""
    if name not in PARAMETERS:
        raise SymvehError(f"unknown ISO 2631-1 weighting {name!r}; use Wk (vertical) or Wd (horizontal).")
    p = PARAMETERS[name]
    w = {k: 2 * np.pi * v for k, v in p.items() if k.startswith("f")}
    num, den = np.array([1 / w["f3"], 1.0]), np.array([1 / w["f4"] ** 2, 1 / (p["Q4"] * w["f4"]), 1.0])
    if "f5" in p:
        num = np.polymul(num, np.array([1 / w["f5"] ** 2, 1 / (p["Q5"] * w["f5"]), 1.0]) * (w["f5"] / w["f6"]) ** 2)
        den = np.polymul(den, [1 / w["f6"] ** 2, 1 / (p["Q6"] * w["f6"]), 1.0])
    if band_limited:
        num = np.polymul(num, [1.0, 0.0, 0.0])
        den = np.polymul(den, [1.0, np.sqrt(2) * w["f1"], w["f1"] ** 2])
        den = np.polymul(den, [1 / w["f2"] ** 2, np.sqrt(2) / w["f2"], 1.0])
    return num, den


def weighting(f: np.ndarray, name: str = "Wk", band_limited: bool = True) -> np.ndarray:
    """Complex weighting ``W(j 2 pi f)`` at frequencies ``f`` [Hz].

    Examples
    --------
    >>> bool(abs(weighting(np.array([0.4]), "Wd", True)[0]) < abs(weighting(np.array([0.4]), "Wd", False)[0]))
    True
    """
    num, den = weighting_tf(name, band_limited)
    s = 2j * np.pi * np.asarray(f, dtype=float)
    return np.polyval(num, s) / np.polyval(den, s)


def weight_signal(signal: np.ndarray, fs: float, name: str = "Wk") -> np.ndarray:
    """Filter a sampled acceleration (last axis in time, sample rate ``fs`` [Hz]) by the weighting.

    The analog filter is mapped by ``scipy.signal.bilinear_zpk`` (no pre-warping:
    at ``fs = 1 kHz`` the 100 Hz band limit moves by about 3 %, immaterial for
    vehicle accelerations) and run with ``sosfilt`` from rest.
    """
    num, den = weighting_tf(name)
    if fs < 2 * PARAMETERS[name]["f2"]:
        raise SymvehError(f"sample rate {fs:g} Hz is below twice the {name} band limit; sample at 1 kHz or more.")
    z, p, k = scipy.signal.tf2zpk(num, den)
    sos = scipy.signal.zpk2sos(*scipy.signal.bilinear_zpk(z, p, k, fs))
    return scipy.signal.sosfilt(sos, np.asarray(signal, dtype=float), axis=-1)
