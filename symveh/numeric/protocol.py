"""What every generated module offers: the same constants and functions for every model.

:mod:`symveh.codegen.numpy_module` writes one plain-numpy module per model.
Whatever the model's size (a 1-DOF spring-mass-damper, a 7-DOF car) and its
operating point (closed form or solved numerically), the module has every
member of :class:`GeneratedModule`, so callers use them directly and never
probe.  A function that does not apply to a model (the equations at rest of a
model whose equilibrium is in closed form) raises ``ValueError`` with one
sentence saying why.

Conventions shared by the functions: parameters are keyword arguments named
as in ``PARAMETERS`` (SI, defaulting to ``DEFAULTS``) that broadcast over
arrays; matrices come back with their axes last, shape ``(..., rows, cols)``;
matrix and transfer-function functions take ``equilibrium=`` (the operating
point, solved by ``static_equilibrium`` when omitted where it is numerical,
unused where it is in closed form).
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np

Array = np.ndarray


@runtime_checkable
class GeneratedModule(Protocol):
    """The interface of a generated module (``generated/<model>.py``).

    Attributes
    ----------
    MODEL : str
        The model's name.
    PARAMETERS : tuple of str
        Parameter names, in declared order (the keyword arguments).
    UNITS, DEFAULTS : dict
        Parameter name -> SI unit, and -> default value.
    COORDINATES, INPUTS, OUTPUTS : tuple of str
        Generalized coordinates, inputs and outputs, in declared order.
    STATES : tuple of str
        States of the linear state space ``x' = A x + B u``.
    NONLINEAR_STATES : tuple of str
        States ``[q, q', w]`` of the nonlinear right-hand side.
    INTERNAL_STATES : tuple of str
        Internal states ``w`` with first-order equations (empty for most models).
    NUM_DEGREE : tuple of tuple of int
        ``NUM_DEGREE[k][j]``: degree in s of the numerator of output k over input j
        (-1 where it is identically zero).
    OPERATING_POINT : str
        ``"closed form"`` or ``"static equilibrium, solved numerically"``.
    FORMS : str
        ``"agree"`` when the Newton and Lagrange forms were shown to agree at
        generation, ``"disagree"``, or ``"newton only"`` (no Lagrange side).
    FORMS_DETAIL : str
        One line: the agreement, or the disagreeing equations and terms.
    EquilibriumError : type
        A ``RuntimeError`` raised by ``static_equilibrium`` where no
        equilibrium is found.
    """

    MODEL: str
    PARAMETERS: tuple[str, ...]
    UNITS: dict[str, str]
    DEFAULTS: dict[str, float]
    COORDINATES: tuple[str, ...]
    INPUTS: tuple[str, ...]
    OUTPUTS: tuple[str, ...]
    STATES: tuple[str, ...]
    NONLINEAR_STATES: tuple[str, ...]
    INTERNAL_STATES: tuple[str, ...]
    NUM_DEGREE: tuple[tuple[int, ...], ...]
    OPERATING_POINT: str
    FORMS: str
    FORMS_DETAIL: str
    EquilibriumError: type[RuntimeError]

    def mass_matrix(self, **params) -> Array:
        """Mass matrix M of the linear model, shape (..., n, n)."""

    def damping_matrix(self, **params) -> Array:
        """Damping matrix C of the linear model, shape (..., n, n)."""

    def stiffness_matrix(self, **params) -> Array:
        """Stiffness matrix K of the linear model, shape (..., n, n)."""

    def input_matrix(self, **params) -> Array:
        """B0 of ``M q'' + C q' + K q = B0 u + B1 u'``, shape (..., n, inputs)."""

    def input_rate_matrix(self, **params) -> Array:
        """B1 of ``M q'' + C q' + K q = B0 u + B1 u'``, shape (..., n, inputs)."""

    def state_coupling_matrix(self, **params) -> Array:
        """Kw of ``M q'' + C q' + K q + Kw w = B0 u + B1 u'`` (width 0 without internal states)."""

    def state_rate_matrix(self, **params) -> Array:
        """E of ``E w' = Gq q + Gv q' + Gw w + Hu u + Hd u'``."""

    def state_coordinate_matrix(self, **params) -> Array:
        """Gq of the internal states' equations."""

    def state_velocity_matrix(self, **params) -> Array:
        """Gv of the internal states' equations."""

    def state_self_matrix(self, **params) -> Array:
        """Gw of the internal states' equations."""

    def state_equation_input_matrix(self, **params) -> Array:
        """Hu of the internal states' equations."""

    def state_equation_input_rate_matrix(self, **params) -> Array:
        """Hd of the internal states' equations."""

    def internal_states_at_rest(self, **params) -> Array:
        """The internal states at the linear model's operating point."""

    def impedance_matrices(self, **params) -> tuple[Array, Array, Array]:
        """M, C, K of the impedance of coordinates and internal states ``[q; w]``."""

    def impedance_input_matrices(self, **params) -> tuple[Array, Array]:
        """The input matrices ``[B0; Hu]`` and ``[B1; Hd]`` of ``[q; w]``."""

    def state_matrix(self, **params) -> Array:
        """A of ``x' = A x + B u``."""

    def state_input_matrix(self, **params) -> Array:
        """B of ``x' = A x + B u``."""

    def output_matrix(self, **params) -> Array:
        """C of ``y = C x + D u``."""

    def feedthrough_matrix(self, **params) -> Array:
        """D of ``y = C x + D u``."""

    def state_space(self, **params) -> tuple[Array, Array, Array, Array]:
        """``(A, B, C, D)`` in one call."""

    def output_maps(self, **params) -> tuple[Array, Array, Array, Array, Array]:
        """``(Cq, Cv, Ca, Du, Dd)`` of ``y = Cq q + Cv q' + Ca q'' + Du u + Dd u'``."""

    def rhs(self, state, inputs, input_rates, **params) -> Array:
        """Nonlinear right-hand side ``x' = F(x, u, u')``, ``x = [q, q']``."""

    def rhs_jacobian(self, state, inputs, input_rates, **params) -> Array:
        """``dF/dx`` of the nonlinear right-hand side."""

    def outputs(self, state, inputs, input_rates, **params) -> Array:
        """Nonlinear outputs ``y(x, u, u')`` (absolute values)."""

    def rhs_kernel(self, state, inputs, input_rates, params, out) -> None:
        """``rhs`` row by row in scalar code, into ``out`` (compiled by :mod:`symveh.numeric.compiled`)."""

    def rhs_jacobian_kernel(self, state, inputs, input_rates, params, out) -> None:
        """``rhs_jacobian`` row by row in scalar code, into ``out``."""

    def outputs_kernel(self, state, inputs, input_rates, params, out) -> None:
        """``outputs`` row by row in scalar code, into ``out``."""

    def state_matrix_kernel(self, params, equilibrium, out, fill) -> None:
        """``state_matrix`` design by design in scalar code, into ``out`` (:mod:`symveh.numeric.state_space_kernels`)."""

    def state_input_matrix_kernel(self, params, equilibrium, out, fill) -> None:
        """``state_input_matrix`` design by design in scalar code, into ``out``."""

    def output_matrix_kernel(self, params, equilibrium, out, fill) -> None:
        """``output_matrix`` design by design in scalar code, into ``out``."""

    def feedthrough_matrix_kernel(self, params, equilibrium, out, fill) -> None:
        """``feedthrough_matrix`` design by design in scalar code, into ``out``."""

    def static_equilibrium(self, **params) -> Array:
        """The coordinates at rest, shape (..., n): solved numerically, or the closed form."""

    def static_residual(self, coordinates, **params) -> Array:
        """The equations at rest ``f(q, 0, 0)`` (where the equilibrium is solved numerically)."""

    def static_jacobian(self, coordinates, **params) -> Array:
        """``df/dq`` of the equations at rest (where the equilibrium is solved numerically)."""

    def tf_den(self, **params) -> Array:
        """Denominator ``det(M s^2 + C s + K)``, highest power of s first."""

    def tf_num(self, **params) -> Array:
        """Every numerator, shape (..., outputs, inputs, len(den)), zero-padded to the denominator's length."""

    def tf_pair(self, output: str, input: str, **params) -> tuple[Array, Array]:
        """``(num, den)`` of one output/input pair, num zero-padded to the denominator's length."""


def members() -> frozenset[str]:
    """Every public name of :class:`GeneratedModule`: exactly the public names of a generated module."""
    names = set(GeneratedModule.__annotations__)
    names |= {k for k, v in vars(GeneratedModule).items() if callable(v) and not k.startswith("_")}
    return frozenset(names)
