"""A ratio of real polynomials at ``s = jw``: ``num(jw) / den(jw)`` for many frequencies, batched over designs.

A real polynomial at ``s = jt`` splits into its even and odd parts,
``p(jt) = E(t^2) + j t O(t^2)``, two real polynomials of half the degree in
``x = t^2``.  The four of a ratio (even and odd of numerator and
denominator) are evaluated together as one real matrix product of their
coefficients with the powers ``x^0 .. x^M`` (``numpy.matmul``), and the
ratio is one complex division.  Where a power of the highest frequency times
the largest coefficient could overflow, both polynomials are evaluated in
``1/s`` above ``|w| = 1`` instead (coefficients reversed, ``t = -1/w``), so no
power of a frequency exceeds 1 however high the frequency or the degree (the
rounding bound, ``eps * sum |a_k| w^k`` relative to the value, is the same in
both forms).

Written here because it is the inner loop of every Bode plot: measured on a
degree-14 pair of the full car at 10,000 frequencies, 0.25 ms against 0.70 ms
for Horner's rule on the complex values and 0.65 ms for
``control.frequency_response`` on the same ``control.tf``
(``benchmarks/bench_bode.py`` prints the route it belongs to).
"""

from __future__ import annotations

import numpy as np

#: Largest base-10 exponent of a coefficient times a power of the highest frequency evaluated in one pass.
_SAFE_EXPONENT = 250.0


def evaluate(num: np.ndarray, den: np.ndarray, w: np.ndarray) -> np.ndarray:
    """``num(jw) / den(jw)``, batched over the leading axes of the coefficients.

    Parameters
    ----------
    num, den : array_like
        Real coefficients, highest power of s first, shapes ``(..., N + 1)``
        and ``(..., D + 1)`` (the leading axes broadcast).
    w : array_like
        Frequencies [rad/s].

    Returns
    -------
    numpy.ndarray of complex, shape (..., len(w))
        ``inf`` where ``den(jw)`` is exactly zero (an undamped pole).

    Examples
    --------
    >>> evaluate([1.0], [1.0, 4.0, 400.0], [0.0, 20.0]).round(6).tolist()
    [(0.0025+0j), -0.0125j]
    """
    num, den = np.asarray(num, dtype=float), np.asarray(den, dtype=float)
    w = np.asarray(w, dtype=float)
    if w.ndim != 1:
        flat = evaluate(num, den, w.reshape(-1))
        return flat.reshape(flat.shape[:-1] + w.shape)
    width = max(num.shape[-1], den.shape[-1])
    lead = np.broadcast_shapes(num.shape[:-1], den.shape[:-1])
    pair = np.zeros(lead + (2, width))                  # highest first, padded to one length
    pair[..., 0, width - num.shape[-1]:] = num
    pair[..., 1, width - den.shape[-1]:] = den
    out = np.empty(lead + w.shape, dtype=complex)
    top = max(float(w.max()), -float(w.min())) if w.size else 0.0
    scale = float(np.abs(pair).max(initial=0.0))
    if top <= 1.0 or (scale > 0 and (width - 1) * np.log10(top) + np.log10(scale) < _SAFE_EXPONENT):
        # No power of the grid's highest frequency can overflow: one pass (the same rounding bound either way).
        _ratio_into(out, _even_odd(pair[..., ::-1]), w)
        return out
    high = np.abs(w) > 1.0
    n_high = int(np.count_nonzero(high))
    # p(s) / q(s) = P(1/s) / Q(1/s) with P, Q the reversed coefficients, and 1/(jw) = j (-1/w).
    if n_high in (0, w.size) or not high[: w.size - n_high].any():  # one part, or low then high (a sorted grid)
        split = w.size - n_high
        if split:
            _ratio_into(out[..., :split], _even_odd(pair[..., ::-1]), w[:split])
        if n_high:
            _ratio_into(out[..., split:], _even_odd(pair), -1.0 / w[split:])
        return out
    for part, hi in ((~high, False), (high, True)):
        values = np.empty(lead + (int(np.count_nonzero(part)),), dtype=complex)
        _ratio_into(values, _even_odd(pair if hi else pair[..., ::-1]), -1.0 / w[part] if hi else w[part])
        out[..., part] = values
    return out


def _even_odd(polys: np.ndarray) -> np.ndarray:
    """Rows ``E_num, O_num, E_den, O_den`` (..., 4, M) of ``polys`` (..., 2, K), coefficients ascending.

    ``p(jt) = sum_k a_k j^k t^k = E(t^2) + j t O(t^2)`` with ``E_m = (-1)^m a_2m``
    and ``O_m = (-1)^m a_(2m+1)``.
    """
    k = polys.shape[-1]
    m = (k + 1) // 2
    out = np.zeros(polys.shape[:-2] + (2, 2, m))                              # (..., [num, den], [E, O], M)
    out[..., 0, :] = polys[..., 0::2]
    out[..., 1, : k // 2] = polys[..., 1::2]
    out[..., 1::2] *= -1.0                                                    # (-1)^m
    return out.reshape(polys.shape[:-2] + (4, m))


def _ratio_into(out: np.ndarray, coef: np.ndarray, t: np.ndarray) -> None:
    """``out <- num(jt) / den(jt)`` from the even and odd parts ``coef`` (..., 4, M), for ``|t| <= 1``."""
    m = coef.shape[-1]
    x = t * t
    powers = np.empty((m, t.size))
    powers[0] = 1.0
    for i in range(1, m):
        np.multiply(powers[i - 1], x, out=powers[i])
    v = coef @ powers                                                        # (..., 4, f)
    p = np.empty(v.shape[:-2] + t.shape, dtype=complex)
    q = np.empty_like(p)
    p.real = v[..., 0, :]
    np.multiply(v[..., 1, :], t, out=p.imag)
    q.real = v[..., 2, :]
    np.multiply(v[..., 3, :], t, out=q.imag)
    with np.errstate(all="ignore"):
        np.divide(p, q, out=out)
    real_zero = v[..., 2, :] == 0  # a real part exactly zero is rare: only then look at the whole of q
    if real_zero.any():
        pole = real_zero & (q.imag == 0)
        out[pole] = np.inf  # exactly on an undamped pole the gain is unbounded: say so (inf), not 0/0
