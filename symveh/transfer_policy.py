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
