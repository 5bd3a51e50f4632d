"""The closed loop judged on its minimal realization: hidden modes found, the remaining poles classified.

A mode ``lambda`` of ``(A, B, C)`` is *uncontrollable* when ``[A - lambda I, B]``
loses rank and *unobservable* when ``[A - lambda I; C]`` does (the
Popov-Belevitch-Hautus test).  Such a mode is no pole of any transfer function
of the loop: no input moves it, or no output sees it.  It is removed, and the
loop is judged on the poles that remain, those of its minimal realization
(what ``control.minreal`` keeps).  Modes are tested at once for a whole batch of
designs (numpy's batched SVD), so the tuner's thousands of gain sets cost one
call.

Tolerances, stated:

- :data:`HIDDEN_RTOL`: a mode is a candidate when the smallest singular value of
  its PBH matrix is below ``HIDDEN_RTOL * ||A||`` (2-norm), after a diagonal
  balancing of ``A`` and with each column of ``B`` and row of ``C`` scaled to the
  norm of ``A``.  A near pole-zero cancellation (a high-gain PI's slow pole next
  to its zero) passes that too, so a candidate is removed only when the
  loss of rank is *exact*: the Kalman matrices ``[B, AB, ..., A^(n-1) B]`` and
  ``[C; CA; ...]`` are ranked in rational arithmetic, on the model's symbolic
  state space at the design's parameter values (each float taken as the
  rational it is) when the caller gives it (:func:`exact_point`), else on the
  floating-point entries: a state no gain feeds, a body no input reaches, a
  spring cancelled by an equal and opposite gain.  The modes named are the
  candidates with the smallest singular values, as many as the exact rank is
  short.  In a batch the
  exact check runs for the designs whose verdict it can change (a candidate with
  ``Re >= -tol``) or all of them when the batch is small; other candidates stay.
- :data:`AXIS_RTOL`: a pole whose ``|Re|`` is at most ``AXIS_RTOL`` times the
  largest pole magnitude lies on the imaginary axis.  The loop is *stable* when
  every remaining pole has ``Re < -tol``, *unstable* when one has ``Re > tol``,
  and *marginally stable* otherwise.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

#: A mode is a candidate for uncontrollable / unobservable when its PBH matrix has a singular value below this
#: times ||A|| (confirmed exactly before it is removed).
HIDDEN_RTOL = 1e-10
#: Poles with |Re| at most this times the largest pole magnitude lie on the imaginary axis.
AXIS_RTOL = 1e-8
#: Batches up to this many designs have every candidate checked exactly (the command line's one design among them).
EXACT_ALL = 16

STABLE, MARGINAL, UNSTABLE = "stable", "marginally stable", "unstable"


@dataclass(frozen=True)
class LoopModes:
    """The modes of a batch of closed loops, each design's hidden ones marked.

    Attributes
    ----------
    poles : numpy.ndarray of complex, shape (N, n)
        Every eigenvalue of ``A``, ascending real part (then imaginary part).
    uncontrollable, unobservable : numpy.ndarray of bool, shape (N, n)
        Which of ``poles`` fail the PBH controllability / observability test.
    verdict : numpy.ndarray of str, shape (N,)
        :data:`STABLE`, :data:`MARGINAL` or :data:`UNSTABLE`, from the poles that remain.
    axis_tol : numpy.ndarray, shape (N,)
        The tolerance on ``|Re|`` that was used, ``AXIS_RTOL`` times the largest pole magnitude.
    """

    poles: np.ndarray
    uncontrollable: np.ndarray
    unobservable: np.ndarray
    verdict: np.ndarray
    axis_tol: np.ndarray

    @property
    def hidden(self) -> np.ndarray:
        """Modes removed from the minimal realization (uncontrollable or unobservable), shape (N, n)."""
        return self.uncontrollable | self.unobservable

    @property
    def stable(self) -> np.ndarray:
        """True where every remaining pole has a negative real part."""
        return self.verdict == STABLE

    @property
    def marginal(self) -> np.ndarray:
        """True where no remaining pole is in the right half-plane and one is on the imaginary axis."""
        return self.verdict == MARGINAL

    def remaining(self, k: int = 0) -> np.ndarray:
        """The poles of design ``k``'s minimal realization."""
        return self.poles[k][~self.hidden[k]]

    def removed(self, k: int = 0) -> list[tuple[complex, str]]:
        """Design ``k``'s hidden modes with why: ``"uncontrollable"``, ``"unobservable"`` or both joined by ``" and "``."""
        out = []
        for p, c, o in zip(self.poles[k], self.uncontrollable[k], self.unobservable[k]):
            if c or o:
                out.append((complex(p), " and ".join(w for w, f in (("uncontrollable", c), ("unobservable", o)) if f)))
        return out


def _balance(A: np.ndarray, sweeps: int = 12) -> np.ndarray:
    """Diagonal scalings ``d`` (powers of 2) with ``D^-1 A D`` balanced (Osborne's iteration, batched)."""
    N, n = A.shape[0], A.shape[-1]
    d = np.ones((N, n))
    off = ~np.eye(n, dtype=bool)
    for _ in range(sweeps):
        Ab = A * d[:, None, :] / d[:, :, None]
        col = np.sqrt(np.sum(np.where(off, Ab, 0.0) ** 2, axis=1))
        row = np.sqrt(np.sum(np.where(off, Ab, 0.0) ** 2, axis=2))
        ok = (col > 0) & (row > 0)
        f = np.where(ok, 2.0 ** np.round(0.5 * np.log2(np.where(ok, row / np.where(ok, col, 1), 1))), 1.0)
        if np.all(f == 1):
            break
        d = d * f
    return d


def _unit_lines(X: np.ndarray, axis: int, norm: np.ndarray) -> np.ndarray:
    """``X`` with each column (axis=1) or row (axis=2) scaled to ``norm``; zero lines stay zero."""
    size = np.linalg.norm(X, axis=axis, keepdims=True)
    return X * np.where(size > 0, norm[:, None, None] / np.where(size > 0, size, 1), 0.0)


def _smallest_singular(M: np.ndarray) -> np.ndarray:
    return np.linalg.svd(M, compute_uv=False)[..., -1] if M.size else np.zeros(M.shape[:-2])


def _exact_rank(rows: list[list[Fraction]]) -> int:
    """Rank by Gaussian elimination in rational arithmetic."""
    rows = [r[:] for r in rows if any(r)]
    rank, width = 0, len(rows[0]) if rows else 0
    for col in range(width):
        pivot = next((i for i in range(rank, len(rows)) if rows[i][col] != 0), None)
        if pivot is None:
            continue
        rows[rank], rows[pivot] = rows[pivot], rows[rank]
        top = rows[rank]
        for i in range(rank + 1, len(rows)):
            if rows[i][col] != 0:
                f = rows[i][col] / top[col]
                rows[i] = [a - f * b for a, b in zip(rows[i], top)]
        rank += 1
    return rank


def _fractions(M) -> list[list[Fraction]]:
    return [[x if isinstance(x, Fraction) else Fraction(float(x)) for x in row] for row in M]


def _krylov_shortfall(a: list[list[Fraction]], b: list[list[Fraction]]) -> int:
    """``n - rank [B, AB, ..., A^(n-1) B]`` in rational arithmetic (``a`` and ``b`` as rows)."""
    n = len(a)
    cols = [[b[i][j] for i in range(n)] for j in range(len(b[0]) if b else 0)]
    basis: list[list[Fraction]] = []
    for _ in range(n):
        basis += cols
        if _exact_rank(basis) == n:
            return 0
        cols = [[sum((a[i][k] * c[k] for k in range(n) if c[k]), Fraction(0)) for i in range(n)] for c in cols]
    return n - _exact_rank(basis)


def _confirm(shortfall: int, sigma: np.ndarray, candidate: np.ndarray) -> np.ndarray:
    """The ``shortfall`` modes with the smallest singular values among the candidates (all when short of them)."""
    out = np.zeros_like(candidate)
    order = [i for i in np.argsort(sigma, kind="stable") if candidate[i]] or list(np.argsort(sigma, kind="stable"))
    out[order[:shortfall]] = True
    return out


def exact_point(model, values: dict[str, np.ndarray]) -> Callable[[int], tuple[list, list, list] | None]:
    """Design ``k``'s ``(A, B, C)`` as rows of Fractions from ``model``'s symbolic state space (None: not exact).

    Parameters
    ----------
    model : Model
        The closed loop (its symbolic state space is derived once and cached).
    values : mapping of str to array
        Every parameter's value, SI, an array over the batch or one number.  Each
        float is taken as the rational it is, so a cancellation the symbols hold
        (``K1 + Kp = 0``) holds exactly.

    Returns
    -------
    callable
        ``at(k)``: design ``k``'s rows, or None when an entry is not a number there.
    """
    import sympy as sp

    from symveh.derivation import derive

    ss = derive(model).state_space
    params = [(p.symbol, np.ravel(np.asarray(values[p.name], dtype=float))) for p in model.params]

    def entry(x) -> Fraction:
        # A symbolic constant (a float literal of the model, a root) is taken at its float value.
        return Fraction(int(x.p), int(x.q)) if x.is_Rational else Fraction(float(x))

    def at(k: int) -> tuple[list, list, list] | None:
        point = {sym: sp.Rational(float(v[k if v.size > 1 else 0])) for sym, v in params}
        try:
            return tuple([[entry(sp.sympify(x).xreplace(point)) for x in M.row(i)] for i in range(M.rows)]
                         for M in (ss.A, ss.B, ss.C))
        except (TypeError, ValueError, ZeroDivisionError):     # a symbol left over: use the float entries
            return None

    return at


def loop_modes(A: np.ndarray, B: np.ndarray, C: np.ndarray, hidden_rtol: float = HIDDEN_RTOL,
               axis_rtol: float = AXIS_RTOL,
               exact: Callable[[int], tuple[list, list, list] | None] | None = None) -> LoopModes:
    """Find each design's uncontrollable and unobservable modes and classify the poles that remain.

    Parameters
    ----------
    A, B, C : numpy.ndarray
        Shapes ``(N, n, n)``, ``(N, n, m)``, ``(N, p, n)`` (or without the leading ``N``
        for one design): the closed loop from its disturbance inputs to its outputs.
    hidden_rtol, axis_rtol : float
        The tolerances (module docstring); defaults :data:`HIDDEN_RTOL`, :data:`AXIS_RTOL`.
    exact : callable, optional
        ``exact(k)`` gives design ``k``'s ``(A, B, C)`` exactly, as rows of Fractions
        (:func:`exact_point`); default the Fractions of the floating-point entries.

    Returns
    -------
    LoopModes

    Examples
    --------
    >>> import numpy as np
    >>> m = loop_modes(np.diag([-1.0, 0.0]), np.array([[1.0], [0.0]]), np.array([[1.0, 0.0]]))
    >>> m.removed(0), m.remaining(0).tolist(), str(m.verdict[0])
    ([(0j, 'uncontrollable and unobservable')], [(-1+0j)], 'stable')
    """
    A, B, C = (np.asarray(x, dtype=float) for x in (A, B, C))
    if A.ndim == 2:
        A, B, C = A[None], B[None], C[None]
    N, n = A.shape[0], A.shape[-1]
    lam = (np.linalg.eigvals(A) if n else np.zeros((N, 0))).astype(complex)   # real for a real spectrum
    lam = np.take_along_axis(lam, np.lexsort((lam.imag, lam.real), axis=-1), axis=1)
    d = _balance(A) if n else np.ones((N, 0))
    Ab = A * d[:, None, :] / d[:, :, None]
    norm = np.linalg.norm(Ab, ord=2, axis=(1, 2)) if n else np.zeros(N)
    norm = np.where(norm > 0, norm, 1.0)
    Bb = _unit_lines(B / d[:, :, None], 1, norm)
    Cb = _unit_lines(C * d[:, None, :], 2, norm)
    shifted = Ab[:, None, :, :] - lam[:, :, None, None] * np.eye(n)               # (N, n, n, n)
    ctrb = np.concatenate([shifted, np.broadcast_to(Bb[:, None], (N, n, *Bb.shape[1:])).astype(complex)], axis=3)
    obsv = np.concatenate([shifted, np.broadcast_to(Cb[:, None], (N, n, *Cb.shape[1:])).astype(complex)], axis=2)
    limit = hidden_rtol * norm[:, None]
    sigma_c, sigma_o = _smallest_singular(ctrb), _smallest_singular(obsv)
    scale = np.max(np.abs(lam), axis=1, initial=0.0)
    tol = axis_rtol * scale
    candidate_c, candidate_o = sigma_c <= limit, sigma_o <= limit
    uncontrollable = np.zeros_like(candidate_c)
    unobservable = np.zeros_like(candidate_o)
    candidates = candidate_c | candidate_o
    matters = np.any(candidates & (lam.real >= -tol[:, None]), axis=1)
    for k in np.flatnonzero(candidates.any(axis=1) & (matters | (N <= EXACT_ALL))):
        rows = exact(k) if exact is not None else None
        a, b, c = rows if rows is not None else (_fractions(A[k]), _fractions(B[k]), _fractions(C[k]))
        if candidate_c[k].any():
            uncontrollable[k] = _confirm(_krylov_shortfall(a, b), sigma_c[k], candidate_c[k])
        if candidate_o[k].any():
            at = [list(col) for col in zip(*a)]
            ct = [list(col) for col in zip(*c)] if c else [[] for _ in range(n)]
            unobservable[k] = _confirm(_krylov_shortfall(at, ct), sigma_o[k], candidate_o[k])
    hidden = uncontrollable | unobservable
    re = np.where(hidden, -np.inf, lam.real)
    verdict = np.where(np.any(re > tol[:, None], axis=1), UNSTABLE,
                       np.where(np.any(re >= -tol[:, None], axis=1), MARGINAL, STABLE))
    return LoopModes(lam, uncontrollable, unobservable, verdict, tol)
