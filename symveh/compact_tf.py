"""Exact transfer functions of large models as straight-line programs (sparse elimination, Schur complements).

The expanded Cramer polynomials of :mod:`symveh.transfer` grow exponentially
with the number of coordinates (a chain of n masses with distinct parameters:
16 s at n = 6, past a minute at n = 7).  The same determinants computed by
Gaussian elimination stay small when every intermediate keeps a name of its
own: eliminating coordinate ``i`` (pivot ``p = A[i, i]``) updates only the
entries between its neighbours::

    A[j, k] <- A[j, k] - A[j, i] A[i, k] / p        det A = product of the pivots

For a chain (a tridiagonal impedance matrix) this is the continuant
recursion ``D_k = z_k D_(k-1) - c_(k-1)^2 D_(k-2)`` with each pivot
``D_k / D_(k-1)``: one short step per coordinate.  A branched system fills in
only where its graph joins; the coordinates are eliminated in minimum-degree
order (fewest neighbours first, the Markowitz rule), so the program's size is
polynomial in the number of coordinates.

The numerator of ``y_k / u_j`` is the determinant of the bordered matrix
``[[Z, r_j], [-c_k^T, d_kj]]`` (:func:`symveh.transfer.bordered`), so one
routine gives both.  :class:`CompactTransfer` evaluates the program with numpy
(:meth:`~CompactTransfer.source` is the code), and
:meth:`~CompactTransfer.expand` gives the expanded polynomials only when asked;
``symveh tf --compact`` prints the programs (:func:`describe`).
benchmarks/bench_chain_tf.py times chains of 12 and 20 coordinates.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp
from sympy.printing.numpy import NumPyPrinter

from symveh.errors import SymvehError
from symveh.linear import LinearModel
from symveh.model import Model
from symveh.transfer import bordered, impedance, s

_PRINTER = NumPyPrinter({"fully_qualified_modules": True, "allow_unknown_functions": False})


@dataclass(frozen=True)
class StraightLine:
    """A value computed step by step: ``steps`` assign named temporaries in order, ``result`` combines them.

    Attributes
    ----------
    steps : tuple of (sympy.Symbol, sympy.Expr)
    result : sympy.Expr
    """

    steps: tuple[tuple[sp.Symbol, sp.Expr], ...]
    result: sp.Expr

    @property
    def size(self) -> int:
        """Operation count of the whole program (``sympy.count_ops`` of every step and the result)."""
        return sum(sp.count_ops(e) for _, e in self.steps) + sp.count_ops(self.result)

    def expanded(self) -> sp.Expr:
        """The value as one expression, cancelled to a polynomial where it is one (slow for large programs)."""
        values: dict = {}
        for lhs, rhs in self.steps:
            values[lhs] = sp.cancel(rhs.xreplace(values))
        return sp.cancel(self.result.xreplace(values))


def _symbol(prefix: str, counter: list[int]) -> sp.Symbol:
    counter[0] += 1
    return sp.Symbol(f"_{prefix}{counter[0]}")


def sparse_determinant(A: sp.Matrix, prefix: str = "t") -> StraightLine:
    """``det A`` of a sparse symbolic matrix as a straight-line program (see the module notes).

    Parameters
    ----------
    A : sympy.Matrix
        Square; zero entries are structural zeros.
    prefix : str
        Names of the temporaries (``_t1``, ``_t2``, ...).

    Examples
    --------
    >>> a, b, c = sp.symbols("a b c")
    >>> line = sparse_determinant(sp.Matrix([[a, c], [c, b]]))
    >>> sp.simplify(line.expanded() - (a * b - c**2))
    0
    """
    n = A.rows
    entries = {(i, j): A[i, j] for i in range(n) for j in range(n) if A[i, j] != 0}
    active = set(range(n))
    steps: list[tuple[sp.Symbol, sp.Expr]] = []
    factors: list[sp.Expr] = []
    counter = [0]

    def name(expr: sp.Expr) -> sp.Expr:
        if expr.is_Atom or (expr.is_Mul and len(expr.args) == 2 and expr.args[0] == -1 and expr.args[1].is_Atom):
            return expr
        symbol = _symbol(prefix, counter)
        steps.append((symbol, expr))
        return symbol

    while active:
        rows = {i: [j for j in active if j != i and (j, i) in entries] for i in active}
        cols = {i: [k for k in active if k != i and (i, k) in entries] for i in active}
        candidates = [i for i in active if (i, i) in entries]
        if not candidates:
            # No diagonal pivot left: swap two columns (the determinant changes sign) to bring one there.
            pair = next(((i, k) for (i, k) in sorted(entries) if i in active and k in active), None)
            if pair is None:
                return StraightLine(tuple(steps), sp.S.Zero)
            i, k = pair
            for j in active:
                a, b = entries.pop((j, i), None), entries.pop((j, k), None)
                if a is not None:
                    entries[(j, k)] = a
                if b is not None:
                    entries[(j, i)] = b
            factors.append(sp.S.NegativeOne)
            continue
        i = min(candidates, key=lambda i: (len(rows[i]) * len(cols[i]), len(rows[i]) + len(cols[i]), i))
        pivot = name(entries.pop((i, i)))
        factors.append(pivot)
        for j in rows[i]:
            for k in cols[i]:
                update = entries.get((j, k), sp.S.Zero) - entries[(j, i)] * entries[(i, k)] / pivot
                entries[(j, k)] = name(update)
        for j in rows[i]:
            entries.pop((j, i))
        for k in cols[i]:
            entries.pop((i, k))
        active.remove(i)
    return StraightLine(tuple(steps), sp.Mul(*factors))


@dataclass(frozen=True)
class CompactTransfer:
    """One exact transfer function ``num / den`` as two straight-line programs in ``s`` and the parameters.

    Attributes
    ----------
    num, den : StraightLine
    parameters : tuple of sympy.Symbol
        Every symbol besides ``s``, sorted by name: the keyword arguments of :meth:`evaluate`.
    """

    num: StraightLine
    den: StraightLine
    parameters: tuple[sp.Symbol, ...]

    @property
    def size(self) -> int:
        """Operation count of both programs."""
        return self.num.size + self.den.size

    def source(self, name: str = "transfer") -> str:
        """numpy source of ``name(s, *, <parameters>) -> (num, den)`` evaluating the programs (broadcasting)."""
        args = ", ".join(p.name for p in self.parameters)
        lines = [f"def {name}(s, *, {args}):", '    """Numerator and denominator at s (compact form)."""']
        for line in (self.num, self.den):
            lines += [f"    {lhs.name} = {_PRINTER.doprint(rhs)}" for lhs, rhs in line.steps]
        lines.append(f"    return {_PRINTER.doprint(self.num.result)}, {_PRINTER.doprint(self.den.result)}")
        return "\n".join(lines) + "\n"

    def evaluate(self, s_values, **params) -> np.ndarray:
        """``num(s) / den(s)`` at ``s_values`` (complex) with the parameters given by name (SI numbers)."""
        missing = sorted(p.name for p in self.parameters if p.name not in params)
        if missing:
            raise SymvehError(f"give a value for every parameter of the transfer function; missing: {', '.join(missing)}.")
        namespace: dict = {"numpy": np}
        exec(compile(self.source(), "<compact transfer>", "exec"), namespace)
        num, den = namespace["transfer"](np.asarray(s_values, dtype=complex), **params)
        return num / den

    def expand(self) -> tuple[sp.Poly, sp.Poly]:
        """The expanded numerator and denominator polynomials in ``s`` (on request: exponential in the size)."""
        return sp.Poly(sp.expand(self.num.expanded()), s), sp.Poly(sp.expand(self.den.expanded()), s)


def compact_transfer(Z: sp.Matrix, r: sp.Matrix, c: sp.Matrix, d: sp.Expr = sp.S.Zero) -> CompactTransfer:
    """The exact transfer function ``y/u`` of ``Z(s) q = r(s) u``, ``y = c(s)^T q + d(s) u`` in compact form.

    Parameters
    ----------
    Z : sympy.Matrix, shape (n, n)
        Impedance matrix ``M s^2 + C s + K`` (in :data:`symveh.transfer.s`).
    r : sympy.Matrix, shape (n, 1)
        Input column ``B0 + B1 s``.
    c : sympy.Matrix, shape (n, 1)
        Output row (as a column) ``Cq + Cv s + Ca s^2``.
    d : sympy.Expr
        Feedthrough ``Du + Dd s``.

    Returns
    -------
    CompactTransfer
        ``num = det [[Z, r], [-c^T, d]]``, ``den = det Z``.
    """
    if Z.rows != Z.cols or r.shape != (Z.rows, 1) or c.shape != (Z.rows, 1):
        raise SymvehError(f"the impedance matrix must be square and r and c columns of its size; got Z {Z.shape}, "
                          f"r {r.shape}, c {c.shape}.")
    bordered = Z.row_join(r).col_join((-c.T).row_join(sp.Matrix([[d]])))
    num, den = sparse_determinant(bordered, "n"), sparse_determinant(Z, "d")
    symbols = (bordered.free_symbols | Z.free_symbols) - {s}
    return CompactTransfer(num, den, tuple(sorted(symbols, key=lambda x: x.name)))


def compact_pair(lin: LinearModel, model: Model, output: str, input: str) -> CompactTransfer:
    """The exact transfer function of one output/input pair of a linear model, in compact form.

    Parameters
    ----------
    lin : symveh.linear.LinearModel
        The linearized model (``symveh.derivation.derive(model).linear``); the
        expanded transfer functions are never formed.
    model : Model
        The model (names of its outputs and inputs).
    output, input : str
        Names of the model's output and input.
    """
    B = bordered(lin, model.output_index(output), model.input_index(input))
    n = B.rows - 1
    return compact_transfer(impedance(lin), B[:n, n], -B[n, :n].T, B[n, n])


def readable(tf: CompactTransfer) -> CompactTransfer:
    """``tf`` with its temporaries named ``n1, n2, ...`` and ``d1, d2, ...`` (without the leading underscore).

    The underscore stays where a plain name would be one of the parameters'.
    """
    taken = {p.name for p in tf.parameters} | {s.name}
    renames = {}
    for line in (tf.num, tf.den):
        for lhs, _ in line.steps:
            plain = lhs.name.lstrip("_")
            renames[lhs] = lhs if plain in taken else sp.Symbol(plain)
    if len(set(renames.values())) != len(renames):
        return tf

    def rename(line: StraightLine) -> StraightLine:
        steps = tuple((renames[lhs], rhs.xreplace(renames)) for lhs, rhs in line.steps)
        return StraightLine(steps, line.result.xreplace(renames))

    return CompactTransfer(rename(tf.num), rename(tf.den), tf.parameters)


def describe(tf: CompactTransfer, model: str, input: str, output: str) -> tuple[list[str], dict]:
    """Text lines and a JSON-ready dict of the compact form of ``output/input`` (the ``tf --compact`` view).

    Parameters
    ----------
    tf : CompactTransfer
        The form, temporaries already named for print (:func:`readable`).
    model, input, output : str
        Names for the heading and the JSON.

    Returns
    -------
    lines : list of str
    data : dict
        ``numerator`` and ``denominator`` (each ``steps``, a list of ``[name,
        expression]``, and ``result``), ``parameters`` (every symbol but ``s``)
        and ``operations``; expressions in sympy syntax.
    """
    from symveh import text_layout as tl

    width = tl.line_width()
    size = tf.size
    lines = tl.prose(f"{output}/{input} of {model}, compact (exact; det Z and the bordered determinant by sparse "
                     f"elimination in minimum-degree order, every intermediate a named temporary; {size} operations):",
                     width)
    lines.append(f"  {output}/{input} = N(s)/D(s)")
    for label, line in (("N(s)", tf.num), ("D(s)", tf.den)):
        lines.append(f"  {label}, {len(line.steps)} steps:")
        for lhs, rhs in line.steps:
            lines += tl.equation(lhs.name, rhs, indent="    ", width=width)
        lines += tl.equation(label, line.result, width=width)
    lines.append("  (`symveh tf --expanded` gives the expanded polynomials)")

    def program(line: StraightLine) -> dict:
        return {"steps": [[lhs.name, str(rhs)] for lhs, rhs in line.steps], "result": str(line.result)}

    data = {"numerator": program(tf.num), "denominator": program(tf.den),
            "parameters": [p.name for p in tf.parameters], "operations": int(size)}
    return lines, data
