"""What a model's own closed-form check receives: the derivation and numbers from it.

A model file imports only the model layer, so its checks cannot reach for the numeric
stack themselves; :func:`symveh.checks.run_checks` hands each one a
:class:`CheckContext` instead, which computes modes, transfer-function
coefficients, the generated module and the handling forms on request, and
decides whether a derived expression equals a closed form (:meth:`CheckContext.equal`).
"""

from __future__ import annotations

from collections.abc import Mapping
from types import ModuleType
from typing import Any

import numpy as np
import sympy as sp

from symveh import numeric
from symveh.derivation import Derivation
from symveh.handling.derivatives import handling_model
from symveh.handling.steady import steady_forms
from symveh.loader import load_model
from symveh.model import Model
from symveh.numeric.loader import load_generated
from symveh.value_agreement import POINTS, compare_values, random_points


class CheckContext:
    """The derivation of one model and the numbers a closed-form check may ask for.

    Parameters
    ----------
    derivation : Derivation
        The model's derivation.

    Attributes
    ----------
    derivation : Derivation
    model : Model
    """

    def __init__(self, derivation: Derivation) -> None:
        self.derivation = derivation
        self.model: Model = derivation.model

    @property
    def defaults(self) -> dict[str, float]:
        """The model's default parameter values in SI (a fresh dict)."""
        return dict(self.model.defaults)

    @property
    def linear(self) -> Any:
        """The symbolic linear model (``M``, ``C``, ``K``, ``B0``, ``B1``, output maps)."""
        return self.derivation.linear

    @property
    def state_space(self) -> Any:
        """The symbolic state space ``A, B, C, D`` with named signals."""
        return self.derivation.state_space

    @property
    def transfer(self) -> Any:
        """The exact transfer functions (``.get(input, output)`` gives sympy Polys)."""
        return self.derivation.transfer

    def equal(self, derived: Any, closed_form: Any, seed: int = 0) -> tuple[bool, str]:
        """Whether two expressions (or matrices of the same shape) are equal, and how that was decided.

        Identical after expansion, or else by value at random points of their symbols
        (parameters around their defaults): exact rational arithmetic where every value is
        rational, 50 digits to a relative 1e-30 otherwise (:mod:`symveh.value_agreement`), so a
        closed form with a square root or a symbolic exponent is not failed for its spelling.

        Returns
        -------
        (bool, str)
            Equal, and ``"identical after expansion"`` or the value comparison's account.
        """
        a, b = sp.Matrix([derived]) if not hasattr(derived, "shape") else derived, closed_form
        b = sp.Matrix([b]) if not hasattr(b, "shape") else b
        if a.shape != b.shape:
            return False, f"shapes differ: {a.shape} against {b.shape}"
        pairs = [(x, y) for x, y in zip(a, b) if sp.expand(x - y) != 0]
        if not pairs:
            return True, "identical after expansion"
        free = set().union(*(x.free_symbols | y.free_symbols for x, y in pairs))
        points = random_points(free, self.model.params, np.random.default_rng(seed), 3 * POINTS)
        decision, _ = compare_values(pairs, points, want=POINTS, real=True)
        return decision.equal, decision.how()

    def modes(self, params: Mapping[str, float | str] | None = None) -> Any:
        """Undamped modes and damped poles at a parameter set (:func:`symveh.numeric.modes`)."""
        return numeric.modes(self.model, params)

    def tf_coefficients(self, input: str, output: str,
                        params: Mapping[str, float | str] | None = None) -> tuple[list[float], list[float]]:
        """Numerator and denominator coefficients of ``output/input`` (highest power first, SI)."""
        return numeric.tf_coefficients(self.model, input, output, params)

    def generated(self, model: str | None = None) -> ModuleType:
        """The generated module of this model, or of the built-in model called ``model``."""
        return load_generated(self.model if model is None else load_model(model))

    def handling(self) -> Any:
        """The (beta, r) handling model (:func:`symveh.handling.derivatives.handling_model`)."""
        return handling_model(self.model)

    def steady_forms(self) -> Any:
        """The symbolic steady-state handling results (:func:`symveh.handling.steady.steady_forms`)."""
        return steady_forms(self.model)
