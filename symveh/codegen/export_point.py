"""The numbers every export writes when it is made at one parameter set: the linear model at its operating point.

An export holds formulas of the parameters (:func:`symveh.codegen.export_c.plan`)
only where they can be written and stay small.  Two kinds of model get
numbers instead (``symveh export --form numeric``, chosen by ``--form auto``):

- a model linearized at a numerically solved static equilibrium (gravity on a
  nonlinear spring): its matrices are functions of that point, which a
  formula export would have to solve for;
- a model whose expanded transfer-function coefficients would pass
  :data:`EXPORT_MAX_CHARS`, estimated before anything is expanded
  (:func:`formula_size`): as formulas they run to hundreds of kilobytes and
  take tens of seconds to minutes (as a MATLAB script: the 6-DOF truck with a
  cab of ``tests/user_models/cab_truck.py`` 453 KB and 38 s of CPU, the 7-DOF
  ``full_car`` 1.96 MB and 286 s; in numbers 12 KB and 57 KB in 2.5 s).

Formulas are built only on request beyond :data:`EXPORT_MAX_CHARS`, within
:data:`EXPORT_CPU_SECONDS` of CPU (a forked worker, :func:`symveh.cpu_budget.run_bounded`),
and refused in one sentence, before anything is built, beyond
:data:`EXPORT_BUILD_MAX_CHARS` (:func:`export_choice`).

:func:`point_export` evaluates the model's generated module once at the
parameters: ``static_equilibrium``, then ``state_space``, ``tf_den`` and
``tf_num`` at that point, the numbers :mod:`symveh.numeric` gives.  Each
language writes them as literals with every digit a double holds
(:func:`literal`), and :meth:`PointExport.header_lines` says where they hold:
the equilibrium (each coordinate with its unit) and every parameter value.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from symveh.derivation import derive
from symveh.errors import SymvehError
from symveh.model import Model
from symveh.transfer_policy import estimate_determinant

#: The forms ``symveh export --form`` takes.
FORMS = ("auto", "symbolic", "numeric")

#: Estimated characters of the expanded coefficients (the denominator and every numerator, before the
#: export's CSE) above which ``--form auto`` writes numbers.  Measured as MATLAB scripts (estimate ->
#: file, CPU): half_car_interconnected 323,000 -> 51 KB, 4.8 s and a 6-mass chain 35,000 -> 48 KB, 3.7 s
#: stay formulas; a 6-DOF truck with a cab on two mounts 523,000 -> 180 KB, 10 s, cab_truck 3.5 million
#: -> 453 KB, 38 s and full_car 52 million -> 1.96 MB, 286 s are written in numbers.
EXPORT_MAX_CHARS = 400_000

#: Estimated characters beyond which ``--form symbolic`` refuses to build the formulas at all: the full car
#: (52 million estimated, 286 s of CPU as a MATLAB script) is built; a 12-mass chain (131 million estimated;
#: the estimate is 2-5x under for chains) would take hours of CPU.  See :func:`export_choice`.
EXPORT_BUILD_MAX_CHARS = 60_000_000

#: CPU seconds, and bytes of address space, that formulas larger than :data:`EXPORT_MAX_CHARS` may take to
#: build (:func:`symveh.cpu_budget.run_bounded`): twice the full car's 286 s (its worker peaks at 0.8 GB of
#: address space, 0.45 GB resident), so a model whose estimate is low (a chain) is stopped instead of running away.
EXPORT_CPU_SECONDS, EXPORT_MEMORY = 600.0, 4 * 2**30


def formula_size(model: Model) -> int:
    """Estimated characters of ``model``'s expanded transfer-function coefficients, without expanding them.

    The sum of :func:`symveh.transfer_policy.estimate_determinant` over
    ``det Z`` and every output/input bordered determinant (milliseconds a
    pair; half a second for the full car's 136).

    Examples
    --------
    >>> from symveh import load_model
    >>> formula_size(load_model("quarter_car")) < 1000 < formula_size(load_model("full_car"))
    True
    """
    from symveh.transfer import bordered, impedance

    lin = derive(model).linear
    return estimate_determinant(impedance(lin)).characters + sum(
        estimate_determinant(bordered(lin, i, j)).characters
        for i in range(len(model.outputs)) for j in range(len(model.inputs)))


@dataclass(frozen=True)
class ExportChoice:
    """The form an export is written in, and the estimate it was chosen from.

    Attributes
    ----------
    form : str
        ``"symbolic"`` or ``"numeric"``.
    characters : int or None
        :func:`formula_size` where it was estimated (``auto`` at a closed-form
        operating point, and ``symbolic``); None otherwise.
    """

    form: str
    characters: int | None = None

    @property
    def bounded(self) -> bool:
        """The formulas are built under :data:`EXPORT_CPU_SECONDS` (their estimate passes :data:`EXPORT_MAX_CHARS`)."""
        return self.form == "symbolic" and (self.characters or 0) > EXPORT_MAX_CHARS


def export_choice(model: Model, form: str = "auto") -> ExportChoice:
    """The form an export of ``model`` is written in, with the size estimate behind it.

    Parameters
    ----------
    model : Model
    form : {"auto", "symbolic", "numeric"}
        ``auto`` gives numbers for a model linearized at a numerically solved
        equilibrium or whose formulas would pass :data:`EXPORT_MAX_CHARS`
        (:func:`formula_size`), formulas otherwise.

    Returns
    -------
    ExportChoice

    Raises
    ------
    SymvehError
        ``symbolic`` for a model linearized at a numerically solved equilibrium
        (a formula export would need that point as a formula, which it has not),
        or one whose formulas are estimated beyond :data:`EXPORT_BUILD_MAX_CHARS`
        (refused before anything is built).

    Examples
    --------
    >>> from symveh import load_model
    >>> export_choice(load_model("quarter_car"), "symbolic")
    ExportChoice(form='symbolic', characters=349)
    """
    if form not in FORMS:
        raise SymvehError(f"unknown export form {form!r}; use one of {', '.join(FORMS)}.")
    lin = derive(model).linear
    if form == "symbolic" and lin.numeric_equilibrium:
        raise SymvehError(f"model {model.name!r} is linearized at a numerically solved equilibrium, which has no "
                          "formula to export; use --form numeric (the default) for the linear model at the "
                          "equilibrium of the parameters given with --set.")
    if form == "numeric" or lin.numeric_equilibrium:
        return ExportChoice("numeric")
    size = formula_size(model)
    if form == "symbolic" and size > EXPORT_BUILD_MAX_CHARS:
        raise SymvehError(f"the formulas of model {model.name!r} would be about {size:,} characters expanded "
                          f"(estimated before building them), more than the limit of {EXPORT_BUILD_MAX_CHARS:,} "
                          "an export builds; use --form numeric for the linear model at the parameters (--set) "
                          "in numbers.")
    if form == "symbolic" or size <= EXPORT_MAX_CHARS:
        return ExportChoice("symbolic", size)
    return ExportChoice("numeric", size)


def export_form(model: Model, form: str = "auto") -> str:
    """``"symbolic"`` or ``"numeric"``: the form an export of ``model`` is written in (:func:`export_choice`).

    Examples
    --------
    >>> from symveh import load_model
    >>> export_form(load_model("quarter_car")), export_form(load_model("full_car_nl"))
    ('symbolic', 'numeric')
    """
    return export_choice(model, form).form


def literal(x: float) -> str:
    """A double as the shortest text that reads back to the same double (Python's repr, 17 digits at most)."""
    return repr(float(x))


@dataclass(frozen=True)
class PointExport:
    """The linear model of one parameter set at its operating point, in numbers.

    Attributes
    ----------
    model : Model
    values : dict
        Every parameter's SI value, in declared order.
    given : tuple of str
        The parameters set by the caller (``--set``); the others are defaults.
    point : dict
        Coordinate (then internal state) name -> value at the operating point (SI).
    numeric_equilibrium : bool
        The operating point was solved numerically (else it is in closed form).
    states, inputs, outputs : tuple of str
    A, B, C, D : numpy.ndarray
    den : numpy.ndarray, shape (width,)
        ``det(M s^2 + C s + K)`` at the point, highest power of s first.
    num : numpy.ndarray, shape (outputs, inputs, width)
        Each numerator, zero-padded to ``den``'s length.
    formula_chars : int or None
        :func:`formula_size` where the operating point is in closed form (else None: no formulas).
    """

    model: Model
    values: dict[str, float]
    given: tuple[str, ...]
    point: dict[str, float]
    numeric_equilibrium: bool
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    den: np.ndarray
    num: np.ndarray
    formula_chars: int | None = None

    @property
    def width(self) -> int:
        """Length of the coefficient vectors (denominator degree + 1)."""
        return len(self.den)

    def arrays(self) -> dict[str, np.ndarray]:
        """Name -> array of everything the export holds, in the order the files write them."""
        return {"equilibrium": np.array(list(self.point.values())), "A": self.A, "B": self.B, "C": self.C,
                "D": self.D, "den": self.den, "num": self.num}

    def header_lines(self, command: str) -> list[str]:
        """Comment lines (without the comment marker): what the numbers are, where they hold, how to get others.

        Parameters
        ----------
        command : str
            The export command, e.g. ``"symveh export nl_quarter --lang c"``, for the lines on how
            to write the file for other parameters or in formulas.
        """
        m = self.model
        lines = [f"{m.name}: {m.title}", "Written by `symveh export` from the generated model; do not edit by hand.", ""]
        if self.numeric_equilibrium:
            lines += ["The linear model at the static equilibrium solved numerically (the generated",
                      "static_equilibrium, damped Newton to 1e-12) for the parameters below: every matrix is",
                      "numbers, not formulas, since the equilibrium itself has no formula.",
                      f"For another design: {command} --set NAME=VALUE ..."]
        else:
            size = self.formula_chars or 0
            why = (f"more than the {EXPORT_MAX_CHARS:,} an export writes" if size > EXPORT_MAX_CHARS
                   else "numbers asked for with --form numeric")
            lines += ["The linear model at the parameters below, in numbers: expanded, its transfer-function",
                      f"coefficients would be about {size:,} characters of formulas (estimated before building them;",
                      f"{why}).",
                      (f"The formulas (slow and large beyond that size): {command} --form symbolic"
                       if size <= EXPORT_BUILD_MAX_CHARS else
                       f"No formulas: more than the {EXPORT_BUILD_MAX_CHARS:,} characters an export builds."),
                      f"For another design: {command} --set NAME=VALUE ..."]
        where = "Static equilibrium" if self.numeric_equilibrium else "Operating point (closed form)"
        lines += ["", f"{where}, SI (the exported equilibrium, in this order):"]
        signals = {s.name: s for s in (*m.coordinates, *m.states)}
        lines += [f"  {name} = {literal(v)} {signals[name].unit}: {signals[name].description}"
                  for name, v in self.point.items()]
        lines += ["", "Parameters used, SI:"]
        for p in m.params:
            source = f"set; default {literal(p.default)}" if p.name in self.given else "default"
            lines.append(f"  {p.name} = {literal(self.values[p.name])} {p.unit}: {p.description} ({source})")
        lines += ["", f"states  ({len(self.states)}): {', '.join(self.states)}",
                  f"inputs  ({len(self.inputs)}): {', '.join(self.inputs)}",
                  f"outputs ({len(self.outputs)}): {', '.join(self.outputs)}",
                  f"transfer functions: denominator and numerators of length {self.width}, highest power of s first"]
        return lines


def point_export(model: Model, overrides: Mapping[str, object] | None = None,
                 formula_chars: int | None = None) -> PointExport:
    """The linear model of ``model`` at its operating point for one parameter set, in numbers.

    Parameters
    ----------
    model : Model
    overrides : mapping, optional
        Parameter name -> value (SI number, or text with a unit), as for
        :meth:`symveh.numeric.ParameterSet.of`.
    formula_chars : int, optional
        :func:`formula_size` where the caller has it already (:attr:`ExportChoice.characters`);
        estimated here otherwise (a second for the full car).

    Returns
    -------
    PointExport

    Raises
    ------
    SymvehError
        A bad parameter value, no static equilibrium for it, or a matrix entry
        that is not finite (which no export can write as a number).

    Examples
    --------
    >>> from symveh import load_model
    >>> p = point_export(load_model("full_car_nl"), {"m_s": 1600.0})
    >>> p.A.shape, p.numeric_equilibrium, sorted(p.point)[:2]
    ((14, 14), True, ['phi', 'theta'])
    """
    from symveh.numeric import ParameterSet, load_generated

    pset = ParameterSet.of(model, overrides)
    values = pset.single(f"an export of model {model.name!r}")
    mod = load_generated(model)
    numeric_eq = derive(model).linear.numeric_equilibrium
    try:
        q = np.asarray(mod.static_equilibrium(**values), dtype=float)
    except RuntimeError as exc:  # the generated module's EquilibriumError (it does not import symveh)
        if type(exc).__name__ != "EquilibriumError":
            raise
        raise SymvehError(str(exc)) from None
    at = {"equilibrium": q} if numeric_eq else {}
    A, B, C, D = (np.asarray(x, dtype=float) for x in mod.state_space(**values, **at))
    den = np.asarray(mod.tf_den(**values, **at), dtype=float).reshape(-1)
    num = np.asarray(mod.tf_num(**values, **at), dtype=float).reshape(len(mod.OUTPUTS), len(mod.INPUTS), len(den))
    names = (*mod.COORDINATES, *mod.INTERNAL_STATES)
    export = PointExport(model, values, tuple(n for n in (overrides or {}) if n in values),
                         {n: float(v) for n, v in zip(names, q.reshape(-1))}, numeric_eq, tuple(mod.STATES),
                         tuple(mod.INPUTS), tuple(mod.OUTPUTS), A, B, C, D, den, num,
                         None if numeric_eq else formula_chars or formula_size(model))
    for name, array in export.arrays().items():
        bad = np.argwhere(~np.isfinite(array))
        if len(bad):
            raise SymvehError(f"the linear model of {model.name!r} at these parameters has {name}"
                              f"{list(bad[0])} = {array[tuple(bad[0])]}, which no export can write as a number; "
                              "check the parameter values (a zero mass or rate, a wheel off the road).")
    return export
