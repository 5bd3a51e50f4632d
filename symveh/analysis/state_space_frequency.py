"""Frequency responses from the state space: one eigendecomposition of A per design.

With ``A = V diag(lam) V^-1`` every pair at every frequency is

    H(jw) = (C V) diag(1 / (jw - lam)) (V^-1 B) + D,

a matrix product of the residues ``(C V)_oi (V^-1 B)_ij`` (all pairs,
shape (pairs, states)) with ``1 / (jw - lam)`` (states x frequencies), done
as one real GEMM by combining each complex-conjugate pair of poles, the basis
functions computed in real arithmetic.  That costs one ``numpy.linalg.eig``
and one GEMM per design, whatever the number of pairs;
``benchmarks/bench_bode.py`` measures it against the same eig +
``numpy.einsum`` written out by hand.  One pair alone needs no basis of
states x frequencies: its residues are multiplied out into the pair's
rational function, which :func:`symveh.analysis.rational.evaluate` evaluates
as it does exact coefficients (measured there against python-control on the
exact transfer function).  The D term and inputs through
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

from symveh.analysis.rational import evaluate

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
    coef = np.concatenate([coef.reshape(lead + (o * j, n)), np.broadcast_to(D, lead + (o, j)).reshape(lead + (o * j, 1))],
                          axis=-1)
    order = _uniform_order(upper, lower)
    if order is None:  # designs of a batch with different patterns of real and complex eigenvalues
        basis = _complex_basis(lam, upper, lower, s)
    else:
        basis, rows = _real_basis(lam, order, s.imag)
        coef = coef[..., rows]
    H = coef @ basis.reshape(basis.shape[:-2] + (-1,))                          # (..., o*j, 2 len(s))
    return H.view(complex).reshape(lead + (o, j, s.size))


def _uniform_order(upper: np.ndarray, lower: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """Indices of the first and second halves of the complex pairs and of the real eigenvalues, the same in
    every design of the batch (each pair's second half right after its first, as LAPACK lists them), or None."""
    u, lo = upper.reshape(-1, upper.shape[-1]), lower.reshape(-1, lower.shape[-1])
    if not ((u == u[0]).all() and (lo == lo[0]).all()):
        return None
    first = np.flatnonzero(u[0])
    if not (first + 1 < u.shape[-1]).all() or not lo[0][first + 1].all():
        return None
    return first, first + 1, np.flatnonzero(~(u[0] | lo[0]))


def _real_basis(lam: np.ndarray, order, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The basis functions in real arithmetic, shape (..., n + 1, len(w), 2) (real and imaginary parts).

    With ``q(jw) = a + j b``, ``a = |lam|^2 - w^2``, ``b = -2 Re(lam) w``:
    ``1/q = (a - j b) / (a^2 + b^2)`` and ``s/q = (w b + j w a) / (a^2 + b^2)``;
    a real eigenvalue's ``1/(jw - lam) = (-lam - j w) / (lam^2 + w^2)``.  Rows:
    the pairs' ``1/q``, their ``s/q``, the real eigenvalues, the constant 1;
    ``rows`` orders the coefficients' columns to match.  A third of the
    arithmetic of the complex basis and no complex temporaries (the full
    car's 14 states at 10,000 frequencies: 0.4 ms against 1.1 ms).
    """
    first, second, real = order
    lead, n, f = lam.shape[:-1], lam.shape[-1], w.size
    k, r = first.size, real.size
    basis = np.empty(lead + (n + 1, f, 2))
    x = w * w
    lp = lam[..., first]
    a = (lp.real ** 2 + lp.imag ** 2)[..., :, None] - x
    b = (-2.0 * lp.real)[..., :, None] * w
    inv = a * a
    inv += b * b
    np.reciprocal(inv, out=inv)
    np.multiply(a, inv, out=basis[..., :k, :, 0])                            # 1/q
    np.multiply(b, inv, out=b)
    np.negative(b, out=basis[..., :k, :, 1])
    np.multiply(b, w, out=basis[..., k:2 * k, :, 0])                         # s/q
    np.multiply(basis[..., :k, :, 0], w, out=basis[..., k:2 * k, :, 1])
    if r:
        lr = lam[..., real].real[..., :, None]
        inv = np.reciprocal(lr * lr + x)
        np.multiply(-lr, inv, out=basis[..., 2 * k:n, :, 0])
        np.multiply(inv, -w, out=basis[..., 2 * k:n, :, 1])
    basis[..., n, :, 0] = 1.0
    basis[..., n, :, 1] = 0.0
    return basis, np.concatenate([first, second, real, [n]])


def _complex_basis(lam: np.ndarray, upper: np.ndarray, lower: np.ndarray, s: np.ndarray) -> np.ndarray:
    """The basis functions in complex arithmetic, any pattern per design, as (..., n + 1, len(s), 2) reals."""
    pole = s - lam[..., :, None]                                                # (..., i, f)
    pair = pole * (s - lam[..., :, None].conj())                                # q(s) of a complex pair
    basis = np.reciprocal(np.where((upper | lower)[..., :, None], pair, pole))
    basis = np.where(lower[..., :, None], basis * s, basis)
    basis = np.concatenate([basis, np.ones(lam.shape[:-1] + (1, s.size), dtype=complex)], axis=-2)
    return basis.view(float).reshape(basis.shape + (2,))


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
    lead = A.shape[:-2]
    if not lead == B.shape[:-2] == C.shape[:-2] == D.shape[:-2]:  # numpy's broadcasting helpers cost 25 us
        lead = np.broadcast_shapes(A.shape[:-2], B.shape[:-2], C.shape[:-2], D.shape[:-2])
        A, B, C, D = (np.broadcast_to(x, lead + x.shape[-2:]) for x in (A, B, C, D))
    w = np.asarray(w, dtype=float).reshape(-1)
    s = 1j * w
    n = A.shape[-1]
    if n == 0:
        return np.broadcast_to(D[..., None], lead + D.shape[-2:] + s.shape).astype(complex)
    lam, V = np.linalg.eig(A)
    with np.errstate(all="ignore"):
        try:
            Vi = np.linalg.inv(V)
            cond = np.abs(V).sum(axis=-2).max(axis=-1) * np.abs(Vi).sum(axis=-2).max(axis=-1)  # 1-norms
        except np.linalg.LinAlgError:  # an exactly singular V somewhere in the batch
            Vi, cond = np.zeros_like(V), np.full(lead, np.inf)
    # A frequency exactly on an eigenvalue (an undamped pole) is left to the solves, which say inf there.
    bad = ~(cond <= condition_limit) | _on_a_pole(lam, w)
    one = C.shape[-2] == B.shape[-1] == 1

    def residues(good):
        if one:  # one pair: its rational form, evaluated like exact coefficients (see _pair_rational)
            R = (C[good] @ V[good])[..., 0, :] * (Vi[good] @ B[good])[..., :, 0]
            num, den = _pair_rational(lam[good], R, D[good][..., 0, 0])
            return evaluate(num, den, w)[..., None, None, :]
        return _residue_response(lam[good], V[good], Vi[good], B[good], C[good], D[good], s)

    if not bad.any():
        return residues(...)
    if bad.all():
        return _solved_response(A, B, C, D, s)
    H = np.empty(lead + (C.shape[-2], B.shape[-1], s.size), dtype=complex)
    good = ~bad
    H[good] = residues(good)
    H[bad] = _solved_response(A[bad], B[bad], C[bad], D[bad], s)
    return H


def _on_a_pole(lam: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Per design: whether some frequency ``jw`` is exactly an eigenvalue (only one on the imaginary axis can be)."""
    axis = lam.real == 0
    if not axis.any():
        return np.zeros(lam.shape[:-1], dtype=bool)
    return np.any(axis[..., :, None] & (lam.imag[..., :, None] == w), axis=(-2, -1))


def _pair_rational(lam: np.ndarray, R: np.ndarray, d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``d + sum_i R_i / (s - lam_i)`` as ``num / den``, real coefficients highest first, batched.

    ``den = prod_i (s - lam_i)`` and ``num = d den + sum_i R_i prod_(k != i) (s - lam_k)``,
    built factor by factor (``N <- N (s - lam_k) + R_k P``, ``P <- P (s - lam_k)``):
    products only, no division by a factor, so no root's size amplifies the
    others' rounding.  Evaluating this rational form costs a fraction of the
    per-pole basis (one pair of the full car at 10,000 frequencies: 0.3 ms
    against 1.5 ms) and agrees with it to rounding: 4e-13 of the peak there,
    and within 1.5e-10 of the exact coefficients' value at every frequency,
    where the per-pole sum is within 1.6e-9.
    """
    if lam.ndim == 1:  # one design: the same products on Python complex numbers, without numpy's per-call cost
        return _pair_rational_one(lam.tolist(), R.tolist(), float(d))
    n = lam.shape[-1]
    S = np.zeros(lam.shape[:-1] + (2, n + 1), dtype=complex)                 # [N; P], highest first
    S[..., 1, n] = 1.0
    T = np.empty_like(S)
    for k in range(n):
        T[..., :n] = S[..., 1:]                                              # times s
        T[..., n] = 0.0
        T -= lam[..., k, None, None] * S
        T[..., 0, :] += R[..., k, None] * S[..., 1, :]
        S, T = T, S
    den = S[..., 1, :].real  # conjugate eigenvalues in pairs: the imaginary parts are rounding
    return S[..., 0, :].real + np.asarray(d)[..., None] * den, den


def _pair_rational_one(lam: list, R: list, d: float) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_pair_rational` of one design (48 us against 76 us in numpy for the full car's 14 poles)."""
    N, P = [0j], [1 + 0j]                                                      # highest first, growing
    for lk, rk in zip(lam, R):
        N2, P2 = [*N, 0j], [*P, 0j]
        for i, v in enumerate(N):
            N2[i + 1] -= lk * v
        for i, v in enumerate(P):
            P2[i + 1] -= lk * v
            N2[i + 1] += rk * v  # N2 has one entry more than P: P's terms sit one place lower
        N, P = N2, P2
    den = np.array(P).real
    num = np.zeros(den.size)
    num[den.size - len(N):] = np.array(N).real
    return num + d * den, den
