"""How a model's transfer functions are formed, decided in one place from its size.

Small models get everything expanded: symbolic polynomials, their symbolic
check against the state space, expanded coefficients in the generated module.
Beyond :data:`EXPANDED_MAX_DOF` degrees of freedom expanded numerators run to
thousands of terms (the 7-DOF full car's denominator alone has 5691), so the
generated module evaluates the determinants numerically and reports typeset
the nested (Schur-complement) form.  At a numerically solved operating point
a large model's symbolic polynomials (in trigonometric and one-sided power
terms of the operating point) are not formed at all.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from symveh.linear import LinearModel

#: Up to this many degrees of freedom transfer-function coefficients are expanded expressions.
EXPANDED_MAX_DOF = 4
#: Up to this many degrees of freedom the Cramer/state-space agreement is proved symbolically.
SYMBOLIC_CHECK_MAX_DOF = 3


@dataclass(frozen=True)
class TFPolicy:
    """The transfer-function treatment of one linear model.

    Attributes
    ----------
    expanded : bool
        The generated module holds expanded coefficient expressions (else it
        evaluates the determinants numerically from its own matrices).
    symbolic : bool
        Symbolic transfer functions are formed (``Derivation.transfer``).
    symbolic_check : bool
        The Cramer route is checked against ``C (sI - A)^-1 B + D``
        symbolically (else numerically at random points).
    nested_report : bool
        Reports typeset the nested form rather than expanded polynomials.
    reason : str
        One sentence saying why, for messages and reports.
    """

    expanded: bool
    symbolic: bool
    symbolic_check: bool
    nested_report: bool
    reason: str


def tf_policy(linear: LinearModel) -> TFPolicy:
    """The transfer-function policy for ``linear`` (its size and operating point decide).

    Parameters
    ----------
    linear : LinearModel

    Returns
    -------
    TFPolicy

    Examples
    --------
    >>> from symveh import derive, load_model
    >>> tf_policy(derive(load_model("full_car")).linear).expanded
    False
    """
    # The impedance's size decides: coordinates plus internal states.
    n = linear.size
    large = n > EXPANDED_MAX_DOF
    symbolic = not (large and linear.numeric_equilibrium)
    if not large:
        reason = f"{n} coordinates and internal states (up to {EXPANDED_MAX_DOF}): expanded polynomials"
    elif symbolic:
        reason = (f"{n} coordinates and internal states (more than {EXPANDED_MAX_DOF}): determinants evaluated numerically, "
                  "nested forms in reports")
    else:
        reason = (f"{n} coordinates and internal states at a numerically solved equilibrium: transfer functions exist only "
                  "in numbers")
    return TFPolicy(expanded=not large, symbolic=symbolic, symbolic_check=n <= SYMBOLIC_CHECK_MAX_DOF,
                    nested_report=large and symbolic, reason=reason)


# ----------------------------------------------------------------------------- size of the expanded form

#: Characters (in sympy syntax) of an expanded transfer function up to which ``tf`` and ``report`` show it
#: by default: about 250 lines of a terminal.  Above it they show the nested or compact form and say so.
EXPANDED_DEFAULT_MAX_CHARS = 20_000

#: Estimated characters beyond which the expanded form is not built even on request (``tf --expanded``):
#: the full car (about 920,000 estimated, 345,000 true) is built; the 12-mass chain (about 43 million
#: estimated) would take hours of CPU and tens of gigabytes.
EXPANDED_BUILD_MAX_CHARS = 1_000_000

#: CPU seconds the expanded form may take when it is built on request above the default size
#: (a backstop behind the estimate), and the address space it may add.
EXPANDED_CPU_SECONDS, EXPANDED_MEMORY = 30.0, 3 * 2**30

#: Column subsets the estimate's expansion may hold in one row before it falls back to a cruder bound.
_MAX_STATES = 200_000


@dataclass(frozen=True)
class SizeEstimate:
    """How large an expanded determinant would be, estimated from its matrix alone.

    Attributes
    ----------
    terms : int
        An upper bound on its terms: the number of products of one term from
        each entry over all nonzero permutations (like terms not merged).
    characters : int
        Estimated characters of the expanded polynomial in sympy syntax (see
        :func:`estimate_determinant`).
    """

    terms: int
    characters: int

    def __add__(self, other: SizeEstimate) -> SizeEstimate:
        return SizeEstimate(self.terms + other.terms, self.characters + other.characters)


#: The fit of the expanded polynomial's characters to the bound's, ``chars = SCALE * bound ** EXPONENT``
#: (see :func:`estimate_determinant`).
CHARS_SCALE, CHARS_EXPONENT = 1.55, 0.7


def estimate_determinant(matrix) -> SizeEstimate:
    """Estimate the size of ``det(matrix)`` expanded, without expanding it.

    Each nonzero entry is reduced to two numbers, its count of terms and the
    characters of those terms; the determinant's Laplace expansion (memoized
    on the used columns, as :func:`symveh.transfer.minor_expansion`) is then
    run on these pairs, multiplying counts where the real expansion would
    multiply polynomials.  The cost is that of one expansion over integers,
    a few milliseconds for the shipped models and for a 20-mass chain.  A
    matrix too dense for that (more than ``_MAX_STATES`` column subsets in a
    row) gets the bound ``prod_i sum_j terms_ij`` instead.

    ``terms`` is an upper bound: like terms then merge (a symmetric impedance
    pairs ``Z_ij Z_ji`` products) and many cancel, increasingly so with size.
    ``characters`` fits the bound's characters ``B`` by
    ``CHARS_SCALE * B ** CHARS_EXPONENT``.  Measured against the true length
    of the expanded polynomial (``len(str(poly.as_expr()))``) on every
    determinant and the first three numerators of the shipped models with a
    closed-form operating point, of tests/user_models/cab_truck.py and of
    chains of 4 to 7 masses with distinct parameters, the true length is
    0.14 to 4.9 times the estimate: within 2x for the denominators of the
    vehicles (cab_truck 434,233 against 497,136; full_car 249,619 against
    763,512), under by 2-5x for the chains (the 7-mass chain 251,324 against
    67,379), over by up to 7x for numerators of differences (suspension
    travel), where terms cancel.  It ranks those sizes correctly, and the
    thresholds :data:`EXPANDED_DEFAULT_MAX_CHARS` and
    :data:`EXPANDED_BUILD_MAX_CHARS` are far enough apart for that accuracy.

    Parameters
    ----------
    matrix : sympy.Matrix
        Square, entries polynomials (expanded or not) in ``s`` and the parameters.

    Returns
    -------
    SizeEstimate

    Examples
    --------
    >>> import sympy as sp
    >>> a, b, c = sp.symbols("a b c")
    >>> estimate_determinant(sp.Matrix([[a + b, c], [c, a]])).terms
    3
    """
    import sympy as sp

    n = matrix.rows
    if n == 0:
        return SizeEstimate(1, 1)
    cells = [[None] * n for _ in range(n)]
    for i in range(n):
        for j in range(n):
            entry = sp.expand(matrix[i, j])
            if entry != 0:
                terms = sp.Add.make_args(entry)
                cells[i][j] = (len(terms), sum(len(str(term)) for term in terms))
    layer = {0: (1, 0)}
    for r in range(n):
        nxt: dict = {}
        for mask, (count, chars) in layer.items():
            for c in range(n):
                cell = cells[r][c]
                if cell is None or mask >> c & 1:
                    continue
                # (count terms of chars in all) x (t terms of l chars): every pair joined by "*".
                t, length = cell
                key = mask | (1 << c)
                old = nxt.get(key, (0, 0))
                nxt[key] = (old[0] + count * t, old[1] + chars * t + length * count + count * t)
        layer = nxt
        if len(layer) > _MAX_STATES:
            return _row_bound(cells)
    count, chars = layer.get((1 << n) - 1, (0, 0))
    return SizeEstimate(count, _fitted(chars + 3 * count))


def _row_bound(cells: list[list]) -> SizeEstimate:
    """``prod_i sum_j terms_ij``: a bound on the permanent of the term counts, for matrices too dense to expand."""
    count, per_term = 1, 0
    for row in cells:
        present = [cell for cell in row if cell is not None]
        count *= sum(t for t, _ in present)
        per_term += max(length / t for t, length in present) + 1
    return SizeEstimate(count, _fitted(count * (per_term + 3)))


def _fitted(bound_chars: int) -> int:
    """Estimated characters of the expanded polynomial from the characters of the term bound."""
    return int(CHARS_SCALE * float(bound_chars) ** CHARS_EXPONENT) if bound_chars else 0


#: The forms ``tf`` and ``report`` show a transfer function in.
FORMS = ("expanded", "nested", "compact")


@dataclass(frozen=True)
class FormChoice:
    """The form one transfer function is shown in, and why.

    Attributes
    ----------
    form : str
        One of :data:`FORMS`.
    estimate : SizeEstimate
        The expanded form's estimated size (numerator and denominator).
    asked : bool
        The user asked for this form (else it was chosen by the estimate).
    """

    form: str
    estimate: SizeEstimate
    asked: bool

    def shown_as(self, form: str) -> FormChoice:
        """The same choice, shown in ``form``."""
        return FormChoice(form, self.estimate, self.asked)

    def note(self) -> str:
        """One sentence: the form shown, the expanded form's size, and how to ask for the other forms."""
        size = f"{self.estimate.characters:,} characters"
        if self.form == "expanded":
            return f"Expanded form shown (about {size}); --compact or --nested print a short exact form."
        why = "" if self.asked else f", more than the {EXPANDED_DEFAULT_MAX_CHARS:,} shown by default"
        if self.estimate.characters > EXPANDED_BUILD_MAX_CHARS:
            other = (f"the expanded form would be about {size}, more than the {EXPANDED_BUILD_MAX_CHARS:,} "
                     "`tf --expanded` builds")
        else:
            other = f"the expanded form would be about {size}{why}; --expanded prints it"
        return f"{self.form.capitalize()} form shown ({other})."


def pair_estimate(linear: LinearModel, output_index: int, input_index: int) -> SizeEstimate:
    """Estimated size of one expanded transfer function: its bordered determinant and ``det Z``.

    Parameters
    ----------
    linear : LinearModel
    output_index, input_index : int
        Positions of the output and the input in the model's declarations.

    Returns
    -------
    SizeEstimate
    """
    from symveh.transfer import bordered, impedance

    return (estimate_determinant(bordered(linear, output_index, input_index))
            + estimate_determinant(impedance(linear)))


def short_form(linear: LinearModel) -> str:
    """``nested`` when eliminating the leaf coordinates leaves a core of at most 3 (a vehicle), else ``compact``.

    The nested form reads as the vehicle's structure (the wheels' impedances and
    the body's S); with a larger core its ``det S`` is itself long, and the
    compact form's numbered steps stay short for any structure (a chain).
    """
    from symveh.nested import leaf_coordinates
    from symveh.transfer import impedance

    Z = impedance(linear)
    leaves = leaf_coordinates(Z)
    return "nested" if leaves and Z.rows - len(leaves) <= 3 and not linear.numeric_equilibrium else "compact"


def choose_form(linear: LinearModel, output_index: int, input_index: int, asked: str | None = None,
                label: str = "this transfer function") -> FormChoice:
    """The form to show ``output/input`` in: the one asked for, else expanded when its estimate is small.

    Parameters
    ----------
    linear : LinearModel
    output_index, input_index : int
    asked : str, optional
        One of :data:`FORMS`, given by the user (``--expanded``, ``--nested``, ``--compact``).
    label : str
        The pair's name in a refusal (``"x_last/y of chain_20"``).

    Returns
    -------
    FormChoice
        The expanded form when asked for or when its estimate is at most
        :data:`EXPANDED_DEFAULT_MAX_CHARS`; otherwise :func:`short_form`.

    Raises
    ------
    SymvehError
        The expanded form was asked for and its estimate exceeds
        :data:`EXPANDED_BUILD_MAX_CHARS`.
    """
    from symveh.errors import SymvehError

    estimate = pair_estimate(linear, output_index, input_index)
    if asked == "expanded" and estimate.characters > EXPANDED_BUILD_MAX_CHARS:
        raise SymvehError(f"the expanded form of {label} would be about {estimate.characters:,} "
                          f"characters (estimated from its impedance matrix), more than the limit of "
                          f"{EXPANDED_BUILD_MAX_CHARS:,}; use --compact (or --nested) for its exact short form.")
    if asked:
        return FormChoice(asked, estimate, True)
    if estimate.characters <= EXPANDED_DEFAULT_MAX_CHARS:
        return FormChoice("expanded", estimate, False)
    return FormChoice(short_form(linear), estimate, False)
