"""Numbers only from a model whose Newton and Lagrange forms were shown to agree.

A generated module records, at generation, whether the model's two forms of
the equations of motion agree (``FORMS``, ``FORMS_DETAIL``).  A disagreement
means at least one of them is wrong, so any number computed from the model may
be too: the command line refuses such a model (exit status 1, the status of a
failed check) unless ``--unchecked-forms`` is given, and the Python API warns
once per model with :class:`UncheckedFormsWarning`.  A model that declares only
its Newton equations has nothing to check them against and is treated alike.
"""

from __future__ import annotations

import warnings

from symveh.errors import SymvehError
from symveh.numeric.protocol import GeneratedModule


class UncheckedFormsError(SymvehError):
    """A numeric command was asked for numbers from a model whose forms do not agree."""

    #: The command line's exit status: that of a failed check, not of bad input.
    exit_status = 1


class UncheckedFormsWarning(UserWarning):
    """Numbers computed from a model whose Newton and Lagrange forms were not shown to agree."""


def _problem(module: GeneratedModule) -> str | None:
    if module.FORMS == "agree":
        return None
    if module.FORMS == "newton only":
        return f"model {module.MODEL!r}: {module.FORMS_DETAIL}"
    return f"model {module.MODEL!r}: its Newton and Lagrange forms disagree ({module.FORMS_DETAIL})"


def warn_if_unchecked(module: GeneratedModule) -> None:
    """Warn (:class:`UncheckedFormsWarning`) when ``module``'s model forms were not shown to agree."""
    problem = _problem(module)
    if problem is not None:
        warnings.warn(f"{problem}; its numbers may be wrong.", UncheckedFormsWarning, stacklevel=3)


def require_cross_checked(module: GeneratedModule, allow: bool = False) -> None:
    """Refuse numbers from ``module`` unless its model's forms agree or ``allow`` is set.

    Parameters
    ----------
    module : GeneratedModule
        The model's generated module.
    allow : bool
        Use the model anyway (``--unchecked-forms``).

    Raises
    ------
    UncheckedFormsError
        The forms disagree or only the Newton form is declared, and ``allow`` is False.
    """
    problem = _problem(module)
    if problem is not None and not allow:
        raise UncheckedFormsError(f"{problem}; fix the model, or pass --unchecked-forms to use it anyway.")
