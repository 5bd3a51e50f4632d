"""Frequency responses from the state space: one eigendecomposition of A per design.

With ``A = V diag(lam) V^-1`` every pair at every frequency is

    H(jw) = (C V) diag(1 / (jw - lam)) (V^-1 B) + D,

a matrix product of the residues ``(C V)_oi (V^-1 B)_ij`` (all pairs,
shape (pairs, states)) with ``1 / (jw - lam)`` (states x frequencies), done
as one real GEMM by combining each complex-conjugate pair of poles.  That
costs one ``numpy.linalg.eig`` and one GEMM per design, whatever the number
of pairs; ``benchmarks/bench_bode.py`` measures it against the same
eig + ``numpy.einsum`` written out by hand.  The D term and inputs through
dampers need nothing extra: the generated state space already realizes
``B1 u'`` without ``u'`` (states ``p = q' - M^-1 B1 u``, an output of ``q'``
gets its D term).

Where V is ill-conditioned (a defective or nearly defective A: a rigid-body
mode's Jordan block, a critically damped mode) the residues lose every digit,
so those designs are evaluated by LU solves of ``(jw I - A) X = B`` instead,
batched over frequencies (LAPACK through ``numpy.linalg.solve``; a Hessenberg
reduction would save a factor of n per frequency but has no batched solver
in numpy or scipy, and the batched LU is faster from Python at these sizes).
"""

from __future__ import annotations

import numpy as np

#: 1-norm condition number of the eigenvector matrix above which a design is solved instead.
#: The residue route loses about ``log10(cond)`` digits: 1e6 keeps 10 of 16.
EIGENVECTOR_CONDITION_LIMIT = 1e6
#: Complex values a block of frequency solves may hold at once (the fallback's memory bound).
_SOLVE_BLOCK = 2**21


def _residue_response(lam: np.ndarray, V: np.ndarray, Vi: np.ndarray, B: np.ndarray, C: np.ndarray,
                      D: np.ndarray, s: np.ndarray) -> np.ndarray:
    """``(C V) diag(1/(s - lam)) (V^-1 B) + D``, shape (..., outputs, inputs, len(s)), by one real GEMM.

    A real A has its complex eigenvalues in conjugate pairs (LAPACK lists the
    one with the positive imaginary part first, and their eigenvectors are
    exact conjugates), so a pair's two terms add up to ``(alpha + beta s) / q(s)``
    with real ``alpha = -2 Re(R conj(lam))``, ``beta = 2 Re(R)`` and
    ``q(s) = (s - lam)(s - conj(lam))``.  Each eigenvalue gets one real
    coefficient per pair and one complex basis function: ``1/(s - lam)`` (a
    real eigenvalue), ``1/q`` (the first of a pair), ``s/q`` (the second), and
    the response is a real matrix times the basis read as real numbers: half the
    arithmetic of the complex product (``benchmarks/bench_bode.py``).  D rides
    along as the coefficient of a constant basis function.
    """
    CV, VB = C @ V, Vi @ B
    R = CV[..., :, None, :] * np.swapaxes(VB, -1, -2)[..., None, :, :]        # (..., o, j, i)
    lead = R.shape[:-3]
    o, j, n = R.shape[-3:]
    lam = np.asarray(lam, dtype=complex)
    upper, lower = lam.imag > 0, lam.imag < 0
    L = lam[..., None, None, :]
    coef = np.where(upper[..., None, None, :], -2 * (R * L.conj()).real,
                    np.where(lower[..., None, None, :], 2 * R.real, R.real))
    pole = s - lam[..., :, None]                                                # (..., i, f)
    pair = pole * (s - lam[..., :, None].conj())                                # q(s) of a complex pair
    basis = np.reciprocal(np.where((upper | lower)[..., :, None], pair, pole))
    basis = np.where(lower[..., :, None], basis * s, basis)
    basis = np.concatenate([basis, np.ones(lead + (1, s.size), dtype=complex)], axis=-2)
    coef = np.concatenate([coef.reshape(lead + (o * j, n)), np.broadcast_to(D, lead + (o, j)).reshape(lead + (o * j, 1))],
                          axis=-1)
    H = coef @ basis.view(float)                                                # (..., o*j, 2 len(s))
    return H.view(complex).reshape(lead + (o, j, s.size))


def _solved_response(A: np.ndarray, B: np.ndarray, C: np.ndarray, D: np.ndarray, s: np.ndarray) -> np.ndarray:
    """``C (s I - A)^-1 B + D`` by LU solves, batched over designs and blocks of frequencies."""
    lead, n, m = A.shape[:-2], A.shape[-1], B.shape[-1]
    p = C.shape[-2]
    out = np.empty(lead + (p, m, s.size), dtype=complex)
    eye = np.eye(n)
    step = max(1, _SOLVE_BLOCK // max(1, int(np.prod(lead, dtype=int)) * n * (n + m)))
    for lo in range(0, s.size, step):
        sk = s[lo:lo + step]
        M = sk[:, None, None] * eye - A[..., None, :, :]                       # (..., f, n, n)
        rhs = np.broadcast_to(B[..., None, :, :], M.shape[:-1] + (m,))
        try:
            X = np.linalg.solve(M, rhs)
        except np.linalg.LinAlgError:  # a frequency exactly on an undamped pole: solve matrix by matrix
            X = _solve_or_inf(M, rhs)
        with np.errstate(invalid="ignore"):  # inf times a zero entry of C: still unbounded
            Y = C[..., None, :, :] @ X
        out[..., lo:lo + step] = np.moveaxis(np.where(np.isnan(Y), np.inf + 0j, Y), -3, -1)
    return out + D[..., None]


def _solve_or_inf(M: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """``M^-1 rhs`` matrix by matrix, ``inf`` where ``M`` is singular (the gain on an undamped pole)."""
    flat_M, flat_rhs = M.reshape((-1,) + M.shape[-2:]), rhs.reshape((-1,) + rhs.shape[-2:])
    out = np.empty(flat_rhs.shape, dtype=complex)
    for i, (Mi, ri) in enumerate(zip(flat_M, flat_rhs)):
        try:
            out[i] = np.linalg.solve(Mi, ri)
        except np.linalg.LinAlgError:
            out[i] = np.inf
    return out.reshape(rhs.shape)


def state_space_response(A: np.ndarray, B: np.ndarray, C: np.ndarray, D: np.ndarray, w: np.ndarray,
                         condition_limit: float = EIGENVECTOR_CONDITION_LIMIT) -> np.ndarray:
    """``C (jw I - A)^-1 B + D`` for every output/input pair, batched over designs.

    Parameters
    ----------
    A, B, C, D : numpy.ndarray
        State-space matrices, shapes ``(..., n, n)``, ``(..., n, m)``,
        ``(..., p, n)``, ``(..., p, m)`` (the leading axes are designs and
        broadcast).
    w : array_like
        Frequencies [rad/s], 1-D.
    condition_limit : float
        Designs whose eigenvector matrix has a 1-norm condition number above
        this are solved (``(jw I - A) X = B``) instead of decomposed.

    Returns
    -------
    numpy.ndarray of complex, shape (..., p, m, len(w))
        ``inf`` where a frequency lies exactly on an undamped pole.

    Examples
    --------
    >>> import numpy as np
    >>> A = np.array([[0.0, 1.0], [-400.0, -4.0]]); B = np.array([[0.0], [1.0]])
    >>> H = state_space_response(A, B, np.array([[1.0, 0.0]]), np.zeros((1, 1)), [0.0])
    >>> round(float(H[0, 0, 0].real), 6)  # 1/k
    0.0025
    """
    A, B, C, D = (np.asarray(x, dtype=float) for x in (A, B, C, D))
    lead = np.broadcast_shapes(A.shape[:-2], B.shape[:-2], C.shape[:-2], D.shape[:-2])
    A, B, C = (np.broadcast_to(x, lead + x.shape[-2:]) for x in (A, B, C))
    s = 1j * np.asarray(w, dtype=float).reshape(-1)
    n = A.shape[-1]
    D = np.broadcast_to(D, lead + D.shape[-2:])
    if n == 0:
        return np.broadcast_to(D[..., None], lead + D.shape[-2:] + s.shape).astype(complex)
    lam, V = np.linalg.eig(A)
    with np.errstate(all="ignore"):
        try:
            Vi = np.linalg.inv(V)
            cond = np.linalg.norm(V, 1, axis=(-2, -1)) * np.linalg.norm(Vi, 1, axis=(-2, -1))
        except np.linalg.LinAlgError:  # an exactly singular V somewhere in the batch
            Vi, cond = np.zeros_like(V), np.full(lead, np.inf)
    # A frequency exactly on an eigenvalue (an undamped pole) is left to the solves, which say inf there.
    bad = ~(cond <= condition_limit) | np.any(lam[..., :, None] == s, axis=(-2, -1))
    if not bad.any():
        return _residue_response(lam, V, Vi, B, C, D, s)
    if bad.all():
        return _solved_response(A, B, C, D, s)
    H = np.empty(lead + (C.shape[-2], B.shape[-1], s.size), dtype=complex)
    good = ~bad
    H[good] = _residue_response(lam[good], V[good], Vi[good], B[good], C[good], D[good], s)
    H[bad] = _solved_response(A[bad], B[bad], C[bad], D[bad], s)
    return H
