"""Model description: parameters, coordinates, inputs, outputs and equations.

A model file builds a :class:`ModelSpec`, declares everything through its
methods (each returns the sympy object to write equations with), and ends with
``MODEL = spec.build()``.  The frozen :class:`Model` is plain data; derivation
is a set of pure functions of it.
"""

from __future__ import annotations

import functools
import hashlib
import keyword
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import sympy as sp

from symveh.errors import ModelFileError, SymvehError, model_file_location
from symveh.roles import (
    TRACKS,
    Axle,
    HandlingCoordinates,
    MeasurementPoint,
    RoadContact,
    Roles,
    SuspensionUnit,
    Tyre,
)
from symveh.units import KNOWN_UNIT_NAMES, registry, unit_problem

#: The time symbol shared by every model (equal to sympy.physics.mechanics' ``dynamicsymbols._t``).
t = sp.Symbol("t")


def dynamicsymbols(name: str) -> sp.Expr:
    """``name(t)``, equal to ``sympy.physics.mechanics.dynamicsymbols(name)``.

    Written here so that loading a model (and every numeric command) does not
    import ``sympy.physics.mechanics``, which costs about a second; derivation
    imports it where it needs it.
    """
    return sp.Function(name)(t)

#: Names the generated code and the Laplace/time variables use for themselves: a parameter,
#: coordinate, input or state named like one would clash with the generated functions' own
#: arguments (``equilibrium``, ``tol``, ``max_iter``, ``coordinates``, ``state``, ...), the locals
#: they set before reading the parameters, the module's constants and functions, or the builtins
#: they call (tests/test_model.py checks this list against every generated module).
RESERVED = frozenset({
    "s", "t", "numpy", "MODEL",
    # arguments and early locals of the generated functions
    "state", "inputs", "input_rates", "coordinates", "equilibrium", "tol", "max_iter", "input", "output",
    "params", "shape", "num", "den",
    # module constants
    "PARAMETERS", "UNITS", "DEFAULTS", "COORDINATES", "INPUTS", "OUTPUTS", "INTERNAL_STATES", "STATES",
    "NONLINEAR_STATES", "NUM_DEGREE", "OPERATING_POINT", "FORMS", "FORMS_DETAIL", "EquilibriumError",
    # module functions
    "mass_matrix", "damping_matrix", "stiffness_matrix", "input_matrix", "input_rate_matrix", "state_space",
    "state_matrix", "state_input_matrix", "output_matrix", "feedthrough_matrix", "output_maps", "tf_num", "tf_den",
    "tf_pair", "rhs", "rhs_jacobian", "outputs", "static_equilibrium", "static_residual", "static_jacobian",
    "impedance_matrices", "impedance_input_matrices", "internal_states_at_rest", "state_coupling_matrix",
    "state_rate_matrix", "state_coordinate_matrix", "state_velocity_matrix", "state_self_matrix",
    "state_equation_input_matrix", "state_equation_input_rate_matrix",
    # the scalar kernels (symveh.codegen.scalar_kernels): their names, their output argument, their module
    "rhs_kernel", "rhs_jacobian_kernel", "outputs_kernel", "state_matrix_kernel", "state_input_matrix_kernel",
    "output_matrix_kernel", "feedthrough_matrix_kernel", "out", "fill", "math",
    # builtins the generated code calls
    "dict", "float", "range", "str", "len", "int", "tuple", "list", "min", "max", "abs", "ValueError", "RuntimeError",
    "zip",
})

#: Physical constraints a parameter may carry, with the sympy assumptions
#: they imply and the test a numeric value must pass.
CONSTRAINTS: dict[str, tuple[dict[str, bool], Callable[[float], bool]]] = {
    "positive": ({"positive": True}, lambda v: v > 0),
    "nonnegative": ({"nonnegative": True}, lambda v: v >= 0),
    "negative": ({"negative": True}, lambda v: v < 0),
    "nonzero": ({"nonzero": True, "real": True}, lambda v: v != 0),
    "real": ({"real": True}, lambda v: True),
}


#: Functions of sympy that a model's equations cannot hold, with why and what symveh has instead: found by
#: deriving, linearizing and generating code for a one-mass model with each (sign, Heaviside and DiracDelta
#: leave Dirac deltas the generated code cannot print; floor and ceiling have no derivative sympy takes;
#: Max and Min linearize at their kink with sympy's Heaviside(0) = 1/2, half of each side's slope).
_UNSUPPORTED: tuple[tuple[type, str], ...] = (
    (sp.sign, "differentiates into a Dirac delta that no linearization or generated code can evaluate; "
              "write the law with sp.Piecewise, e.g. symveh.laws.asymmetric_damper(c_compression, c_rebound, rate), "
              "or a smooth tanh(rate / v0) for dry friction"),
    (sp.Heaviside, "differentiates into a Dirac delta that no linearization or generated code can "
                   "evaluate; write a one-sided law with symveh.laws.OneSidedPower(x, n) (x**n for x > 0, else 0), "
                   "symveh.laws.progressive_spring(k, d0, n, compression) or symveh.laws.never_pulling(force, contact)"),
    (sp.DiracDelta, "is an impulse no equation of motion can hold; drive the model through an "
                    "input (a force or a road) instead"),
    (sp.Max, "linearizes at its kink with half of each side's slope (sympy's Heaviside(0) = 1/2); write "
             "sp.Piecewise((a, a > b), (b, True)), or symveh.laws.never_pulling(force, contact) for max(force, 0)"),
    (sp.Min, "linearizes at its kink with half of each side's slope (sympy's Heaviside(0) = 1/2); write "
             "sp.Piecewise((a, a < b), (b, True))"),
    (sp.floor, "has no derivative, so the model cannot be linearized; write a smooth or sp.Piecewise law"),
    (sp.ceiling, "has no derivative, so the model cannot be linearized; write a smooth or sp.Piecewise law"),
)
_UNSUPPORTED_TYPES = tuple(kind for kind, _ in _UNSUPPORTED)


def _located(method: Callable) -> Callable:
    """A ModelSpec method whose refusals name the model file's line that called it (see :class:`ModelFileError`)."""

    @functools.wraps(method)
    def wrapper(self, *args, **kwargs):
        try:
            return method(self, *args, **kwargs)
        except ModelFileError:
            raise
        except SymvehError as exc:
            raise ModelFileError(str(exc), *model_file_location()) from None

    return wrapper


@dataclass(frozen=True)
class Param:
    """A model parameter.

    Attributes
    ----------
    symbol : sympy.Symbol
        The symbol used in the equations (carries the constraint as a sympy
        assumption, e.g. ``positive=True``).
    description : str
        What the parameter is, in words.
    unit : str
        SI unit in pint syntax (``"kg"``, ``"N/m"``, ``"N*s/m"``).
    default : float
        Default value in SI units.
    constraint : str
        One of :data:`CONSTRAINTS`.
    """

    symbol: sp.Symbol
    description: str
    unit: str
    default: float
    constraint: str = "positive"

    @property
    def name(self) -> str:
        """The parameter's name (its symbol's name)."""
        return self.symbol.name

    def admits(self, value: float) -> bool:
        """Return True when ``value`` satisfies the parameter's constraint."""
        return CONSTRAINTS[self.constraint][1](value)


@dataclass(frozen=True)
class Signal:
    """A coordinate, an input or an internal state: a function of time with a unit.

    Attributes
    ----------
    function : sympy.Function
        The dynamic symbol, e.g. ``z_s(t)``.
    description : str
        What the signal is, with its sign convention.
    unit : str
        SI unit in pint syntax.
    """

    function: sp.Expr
    description: str
    unit: str

    @property
    def name(self) -> str:
        """The signal's name (``z_s`` for ``z_s(t)``)."""
        return self.function.func.__name__


@dataclass(frozen=True)
class Output:
    """A named output: any expression of coordinates, their rates, internal states, their rates and inputs."""

    name: str
    expr: sp.Expr
    description: str
    unit: str


@dataclass(frozen=True)
class Alias:
    """A name for an expression in the parameters, as texts write it (``l`` for ``a + b``).

    Aliases are for people: ``verify`` accepts them in a hand-derived
    expression.  They are not parameters: nothing sets them, and the
    derivation and the generated code use the expression.
    """

    name: str
    expr: sp.Expr
    unit: str
    description: str


@dataclass(frozen=True)
class NewtonEquation:
    """One free-body equation, written as by hand: ``lhs = rhs``.

    ``coordinate`` names the generalized coordinate the equation governs, so
    that it can be compared with that coordinate's Lagrange equation.
    """

    coordinate: sp.Expr
    lhs: sp.Expr
    rhs: sp.Expr
    body: str

    @property
    def residual(self) -> sp.Expr:
        """``lhs - rhs``, zero along every motion."""
        return self.lhs - self.rhs


@dataclass(frozen=True)
class FirstOrderEquation:
    """The first-order equation of an internal state, written as by hand: ``lhs = rhs``.

    ``lhs`` is linear in the state's rate (``c * w'``); ``rhs`` is any
    expression of coordinates, their rates, internal states and inputs.
    """

    state: sp.Expr
    lhs: sp.Expr
    rhs: sp.Expr
    element: str

    @property
    def residual(self) -> sp.Expr:
        """``lhs - rhs``, zero along every motion."""
        return self.lhs - self.rhs


@dataclass(frozen=True)
class Check:
    """A closed-form check a model carries.

    ``run`` receives a :class:`symveh.check_context.CheckContext` (the derivation,
    and modes, coefficients and generated code on request) and returns
    ``(passed, detail)``, where ``detail`` is one line saying what was compared.
    """

    name: str
    description: str
    run: Callable[[Any], tuple[bool, str]]


@dataclass(frozen=True)
class Model:
    """A frozen model description; build it with :class:`ModelSpec`."""

    name: str
    title: str
    description: str
    params: tuple[Param, ...]
    coordinates: tuple[Signal, ...]
    inputs: tuple[Signal, ...]
    outputs: tuple[Output, ...]
    newton: tuple[NewtonEquation, ...]
    kinetic: sp.Expr
    potential: sp.Expr
    dissipation: sp.Expr
    generalized_forces: tuple[sp.Expr, ...]
    checks: tuple[Check, ...] = ()
    roles: Roles = Roles()
    states: tuple[Signal, ...] = ()
    first_order: tuple[FirstOrderEquation, ...] = ()
    aliases: tuple[Alias, ...] = ()
    source: str = ""
    path: Path | None = field(default=None, compare=False)

    @property
    def source_hash(self) -> str:
        """SHA-256 of the model file's text (what generated code is keyed on)."""
        return hashlib.sha256(self.source.encode()).hexdigest()

    def param(self, name: str) -> Param:
        """Return the parameter called ``name``, or raise a clear error."""
        for p in self.params:
            if p.name == name:
                return p
        raise SymvehError(
            f"unknown parameter {name!r} for model {self.name!r}; "
            f"known parameters: {', '.join(p.name for p in self.params)}."
        )

    def input_index(self, name: str) -> int:
        """Index of the input called ``name``, or raise a clear error."""
        names = [u.name for u in self.inputs]
        if name not in names:
            raise SymvehError(
                f"unknown input {name!r} for model {self.name!r}; "
                f"known inputs: {', '.join(names)}."
            )
        return names.index(name)

    def output_index(self, name: str) -> int:
        """Index of the output called ``name``, or raise a clear error."""
        names = [y.name for y in self.outputs]
        if name not in names:
            raise SymvehError(
                f"unknown output {name!r} for model {self.name!r}; "
                f"known outputs: {', '.join(names)}."
            )
        return names.index(name)

    @property
    def defaults(self) -> dict[str, float]:
        """Default parameter values in SI, in declared order."""
        return {p.name: p.default for p in self.params}


class ModelSpec:
    """Builder for a :class:`Model`; each method declares one thing.

    Parameters
    ----------
    name : str
        The model's name, a Python identifier (``quarter_car``).
    title : str
        One line saying what the model is.
    description : str, optional
        Longer text, typically a free-body sketch.

    Examples
    --------
    >>> from symveh import ModelSpec, t
    >>> spec = ModelSpec("smd", "Spring-mass-damper")
    >>> m = spec.param("m", 1.0, "kg", "mass")
    >>> k = spec.param("k", 100.0, "N/m", "spring rate")
    >>> x = spec.coordinate("x", "m", "displacement, positive up")
    >>> F = spec.input("F", "N", "applied force, positive up")
    >>> _ = spec.newton(x, m * x.diff(t, 2), F - k * x, body="mass")
    >>> spec.kinetic(m * x.diff(t) ** 2 / 2)
    >>> spec.potential(k * x**2 / 2)
    >>> spec.generalized_force(x, F)
    >>> model = spec.build()
    >>> [p.name for p in model.params]
    ['m', 'k']
    """

    @_located
    def __init__(self, name: str, title: str, description: str = "") -> None:
        #: Where each declaration was made (file, line), by the id of what it declared: build's refusals point there.
        self._where: dict[int, tuple[str | None, int | None]] = {}
        #: The Lagrange parts (T, V, D and generalized forces) as declared, each with its place.
        self._lagrange_parts: list[tuple[sp.Expr, tuple[str | None, int | None]]] = []
        if not name.isidentifier() or keyword.iskeyword(name):
            raise SymvehError(f"model name {name!r} is not a Python identifier; use letters, digits and _.")
        self.name = name
        self.title = title
        self.description = description
        self._params: list[Param] = []
        self._coords: list[Signal] = []
        self._inputs: list[Signal] = []
        self._outputs: list[Output] = []
        self._newton: list[NewtonEquation] = []
        self._T = sp.S.Zero
        self._V = sp.S.Zero
        self._D = sp.S.Zero
        self._forces: dict[sp.Expr, sp.Expr] = {}
        self._checks: list[Check] = []
        self._names: set[str] = set()
        self._contacts: list[RoadContact] = []
        self._tyres: list[Tyre] = []
        self._suspensions: list[SuspensionUnit] = []
        self._speed: sp.Symbol | None = None
        self._points: list[MeasurementPoint] = []
        self._axles: list[Axle] = []
        self._handling: HandlingCoordinates | None = None
        self._states: list[Signal] = []
        self._first_order: list[FirstOrderEquation] = []
        self._aliases: list[Alias] = []

    def _here(self, thing: object) -> object:
        """Remember where the model file declared ``thing``; return it."""
        self._where[id(thing)] = model_file_location()
        return thing

    def _refuse(self, thing: object, message: str) -> ModelFileError:
        """An error naming the line that declared ``thing`` (the caller's line when it is not known)."""
        return ModelFileError(message, *self._where.get(id(thing), model_file_location()))

    def _check_declared(self, name: str, unit: str, description: str, kind: str) -> None:
        """A declaration's unit parses (pint syntax) and it has a description: checked as it is made."""
        if not isinstance(description, str) or not description.strip():
            raise SymvehError(f"{kind} {name!r} has no description; say in words what it is (its sign convention too).")
        if isinstance(unit, str) and not unit.strip():
            raise SymvehError(f"{kind} {name!r} has no unit; give its SI unit in pint syntax, e.g. 'N*s/m' "
                              "(or '1' when it has none).")
        problem = unit_problem(unit)
        if problem is not None:
            raise SymvehError(problem)

    def _check_functions(self, expr: sp.Expr, what: str) -> None:
        """Refuse a function the derivation, linearization or generated code cannot take, naming what to write."""
        found = expr.atoms(*_UNSUPPORTED_TYPES) if isinstance(expr, sp.Basic) else ()
        for kind, why in _UNSUPPORTED:
            if any(isinstance(f, kind) for f in found):
                raise SymvehError(f"{what} uses {kind.__name__}(...), which {why}.")

    def _claim(self, name: str) -> None:
        if not name.isidentifier() or keyword.iskeyword(name) or "__" in name or name.startswith("_"):
            raise SymvehError(
                f"name {name!r} in model {self.name!r} is not usable; use a Python identifier "
                "that does not start with '_' or contain '__'."
            )
        if name in RESERVED:
            raise SymvehError(f"name {name!r} in model {self.name!r} is reserved: the generated code uses it for "
                              f"itself (an argument, constant or function of its own); rename it, e.g. {name}_1.")
        if name in self._names:
            raise SymvehError(f"name {name!r} is declared twice in model {self.name!r}; rename one.")
        self._names.add(name)

    @_located
    def param(
        self, name: str, default: float, unit: str, description: str, constraint: str = "positive"
    ) -> sp.Symbol:
        """Declare a parameter and return its symbol.

        Parameters
        ----------
        name : str
            Symbol name, e.g. ``"k_s"``.
        default : float
            Default value in SI units.
        unit : str
            SI unit in pint syntax.
        description : str
            What the parameter is.
        constraint : str, default "positive"
            Physical constraint, one of ``positive``, ``nonnegative``,
            ``negative``, ``nonzero``, ``real``.
        """
        if constraint not in CONSTRAINTS:
            raise SymvehError(
                f"constraint {constraint!r} of parameter {name!r} is unknown; use one of {', '.join(CONSTRAINTS)}."
            )
        self._claim(name)
        self._check_declared(name, unit, description, "parameter")
        try:
            value = float(default)
        except (TypeError, ValueError):
            raise SymvehError(f"default {default!r} of parameter {name!r} is not a number; give its SI value.") from None
        if not math.isfinite(value):
            raise SymvehError(f"default {default!r} of parameter {name!r} is not a finite number; give its SI value.")
        symbol = sp.Symbol(name, **CONSTRAINTS[constraint][0])
        param = Param(symbol, description, unit, value, constraint)
        if not param.admits(param.default):
            raise SymvehError(f"default {default} of parameter {name!r} breaks its constraint ({constraint}); fix the default.")
        self._params.append(self._here(param))
        return symbol

    @_located
    def coordinate(self, name: str, unit: str, description: str) -> sp.Expr:
        """Declare a generalized coordinate and return it as ``name(t)``."""
        self._claim(name)
        self._check_declared(name, unit, description, "coordinate")
        q = dynamicsymbols(name)
        self._coords.append(self._here(Signal(q, description, unit)))
        return q

    @_located
    def input(self, name: str, unit: str, description: str) -> sp.Expr:
        """Declare an input (road displacement, force, steer) as ``name(t)``."""
        self._claim(name)
        self._check_declared(name, unit, description, "input")
        u = dynamicsymbols(name)
        self._inputs.append(self._here(Signal(u, description, unit)))
        return u

    # ----------------------------------------------------------------- internal states

    @_located
    def state(self, name: str, unit: str, description: str) -> sp.Expr:
        """Declare an internal state governed by a first-order equation and return it as ``name(t)``.

        The evolutionary variable of a hysteretic damper, an actuator lag, a
        filter or an integrator: give its equation with :meth:`first_order`.
        The coordinates' Newton equations, the generalized forces and the
        outputs may use the state (the outputs also its rate).
        """
        self._claim(name)
        self._check_declared(name, unit, description, "internal state")
        w = dynamicsymbols(name)
        self._states.append(self._here(Signal(w, description, unit)))
        return w

    @_located
    def first_order(self, state: sp.Expr, lhs: sp.Expr, rhs: sp.Expr, element: str = "") -> FirstOrderEquation:
        """Declare the equation ``lhs = rhs`` of an internal state.

        ``lhs`` is linear in the state's rate (``c * w.diff(t)``); ``rhs`` is
        any expression of coordinates, their rates, internal states and
        inputs (no accelerations).  ``element`` names what the equation
        describes (``"Maxwell damper"``).
        """
        eq = FirstOrderEquation(state, sp.sympify(lhs), sp.sympify(rhs), element or str(getattr(state, "func", state)))
        self._check_functions(eq.residual, f"the first-order equation of {state}")
        self._first_order.append(self._here(eq))
        return eq

    def _check_states(self) -> None:
        """One first-order equation per state, with that state's rate in it, and no rate where none belongs."""
        states = [w.function for w in self._states]
        for eq in self._first_order:
            if eq.state not in states:
                raise SymvehError(
                    f"first-order equation for {eq.state} in model {self.name!r}: it is not a declared state; "
                    "declare it with spec.state(...)."
                )
        governed = [eq.state for eq in self._first_order]
        for w in self._states:
            if governed.count(w.function) != 1:
                raise self._refuse(w,
                    f"model {self.name!r} needs exactly one first-order equation for state {w.name!r}; "
                    f"found {governed.count(w.function)} (add spec.first_order({w.name}, ...))."
                )
        rates = {w.function.diff(t) for w in self._states}
        for eq in self._first_order:
            w = eq.state
            residual = sp.expand(eq.residual)
            if not residual.has(w.diff(t)):
                raise SymvehError(
                    f"the first-order equation of state {w.func.__name__!r} in model {self.name!r} does not contain "
                    f"its rate {w.func.__name__}'; write it as lhs = rhs with lhs linear in {w}.diff(t)."
                )
            if any(sp.diff(residual, r).has(*rates) for r in rates if residual.has(r)):
                raise SymvehError(
                    f"the first-order equation of state {w.func.__name__!r} in model {self.name!r} is not linear "
                    "in the states' rates; write it as lhs = rhs with lhs linear in the rates."
                )
            if any(x.derivative_count > 1 for x in residual.atoms(sp.Derivative)):
                raise SymvehError(
                    f"the first-order equation of state {w.func.__name__!r} in model {self.name!r} uses a second "
                    "derivative; only coordinates, their rates, states, inputs and their rates may appear."
                )
        for eq in self._newton:
            if any(eq.residual.has(r) for r in rates):
                raise SymvehError(
                    f"the Newton equation of {eq.coordinate} in model {self.name!r} uses the rate of an internal "
                    "state; write the state's force with the state itself (its rate follows from its equation)."
                )
        for y in self._outputs:
            if any(y.expr.has(r.diff(t)) for r in rates):
                raise SymvehError(
                    f"output {y.name!r} of model {self.name!r} uses the second derivative of an internal state; "
                    "use the state or its rate."
                )
        lagrange = [self._T, self._V, self._D, *self._forces.values()]
        if any(part.has(r) for part in lagrange for r in rates):
            raise SymvehError(
                f"the Lagrange form of model {self.name!r} uses the rate of an internal state; "
                "write the state's force as a generalized force in the state itself."
            )

    # ----------------------------------------------------------------- outputs

    @_located
    def output(self, name: str, expr: sp.Expr, unit: str, description: str) -> None:
        """Declare a named output, any expression of coordinates, rates and inputs.

        Outputs have a namespace of their own, so an output may share its
        coordinate's name (``z_s``); they may not share a parameter's.
        """
        if not name.isidentifier() or keyword.iskeyword(name) or "__" in name or name.startswith("_"):
            raise SymvehError(f"output name {name!r} in model {self.name!r} is not a Python identifier without '__'.")
        if name in {y.name for y in self._outputs} or name in {p.name for p in self._params}:
            raise SymvehError(f"output name {name!r} in model {self.name!r} is already used; rename it.")
        self._check_declared(name, unit, description, "output")
        expr = sp.sympify(expr)
        self._check_functions(expr, f"output {name!r}")
        self._outputs.append(self._here(Output(name, expr, description, unit)))

    @_located
    def alias(self, name: str, expr: sp.Expr, unit: str, description: str) -> sp.Expr:
        """Name an expression in the parameters (``spec.alias("l", a + b, "m", "wheelbase")``); return it.

        Hand-derived expressions given to ``verify`` may use the name; it
        stands for ``expr`` everywhere.  Use the returned expression (not a
        new symbol) in the model's equations.
        """
        self._claim(name)
        expr = sp.sympify(expr)
        params = {q.symbol for q in self._params}
        stray = sorted(str(x) for x in expr.free_symbols - params)  # a signal brings t
        if stray:
            raise SymvehError(f"alias {name!r} in model {self.name!r} uses {', '.join(stray)}; an alias is an "
                              "expression in the declared parameters only.")
        self._check_declared(name, unit, description, "alias")
        self._check_functions(expr, f"alias {name!r}")
        self._aliases.append(self._here(Alias(name, expr, _unit(unit), description)))
        return expr

    @_located
    def newton(self, coordinate: sp.Expr, lhs: sp.Expr, rhs: sp.Expr, body: str = "") -> NewtonEquation:
        """Declare the free-body equation that governs ``coordinate``.

        Write it as by hand: ``lhs`` is mass times acceleration (or inertia
        times angular acceleration), ``rhs`` the sum of forces (moments).
        """
        eq = NewtonEquation(coordinate, sp.sympify(lhs), sp.sympify(rhs), body or str(getattr(coordinate, "func", coordinate)))
        self._check_functions(eq.residual, f"the Newton equation of {coordinate}")
        self._newton.append(self._here(eq))
        return eq

    def _lagrange_part(self, expr: sp.Expr, what: str) -> sp.Expr:
        """``expr`` checked and remembered with its place, for build's check of its symbols."""
        expr = sp.sympify(expr)
        self._check_functions(expr, what)
        self._lagrange_parts.append((expr, model_file_location()))
        return expr

    @_located
    def kinetic(self, expr: sp.Expr) -> None:
        """Add to the kinetic energy T."""
        self._T += self._lagrange_part(expr, "the kinetic energy")

    @_located
    def potential(self, expr: sp.Expr) -> None:
        """Add to the potential energy V."""
        self._V += self._lagrange_part(expr, "the potential energy")

    @_located
    def dissipation(self, expr: sp.Expr) -> None:
        """Add to the Rayleigh dissipation function D."""
        self._D += self._lagrange_part(expr, "the dissipation function")

    @_located
    def generalized_force(self, coordinate: sp.Expr, expr: sp.Expr) -> None:
        """Add a non-conservative generalized force acting on ``coordinate``."""
        expr = self._lagrange_part(expr, f"the generalized force on {coordinate}")
        if coordinate not in self._forces:
            self._where[id(coordinate)] = model_file_location()
        self._forces[coordinate] = self._forces.get(coordinate, sp.S.Zero) + expr

    @_located
    def mass(self, m: sp.Expr, velocity: sp.Expr) -> None:
        """Element: a mass moving at ``velocity`` adds ``m v^2 / 2`` to T."""
        self.kinetic(m * velocity**2 / 2)

    @_located
    def spring(self, k: sp.Expr, stretch: sp.Expr) -> None:
        """Element: a linear spring of rate ``k`` adds ``k stretch^2 / 2`` to V."""
        self.potential(k * stretch**2 / 2)

    @_located
    def damper(self, c: sp.Expr, rate: sp.Expr) -> None:
        """Element: a linear damper adds ``c rate^2 / 2`` to D."""
        self.dissipation(c * rate**2 / 2)

    # -- Roles: what the parts of the model are (see symveh.roles) ---------------------------

    @_located
    def road_contact(self, name: str, input: sp.Expr, x: sp.Expr = 0, y: sp.Expr = 0, track: str = "centre") -> None:
        """Role: ``input`` is the road height under the contact point ``name``.

        Parameters
        ----------
        name : str
            The corner or axle (``"fl"``, ``"front"``); tyres and delays refer to it.
        input : sympy.Expr
            The road input, as returned by :meth:`input` (unit m).
        x, y : sympy.Expr, default 0
            Position of the contact ahead of and left of the CG, in parameters.
            Delays between contacts follow from ``x`` (and from ``y`` on an
            oblique crossing) and the speed.
        track : str, default "centre"
            ``"left"``, ``"right"`` or ``"centre"``.
        """
        if track not in TRACKS:
            raise SymvehError(f"track {track!r} of road contact {name!r} is unknown; use one of {', '.join(TRACKS)}.")
        if name in {c.name for c in self._contacts}:
            raise SymvehError(f"road contact {name!r} is declared twice in model {self.name!r}; rename one.")
        self._contacts.append(self._here(RoadContact(name, _signal_name(input), sp.sympify(x), sp.sympify(y), track)))

    @_located
    def tyre(self, name: str, deflection: str, stiffness: sp.Symbol, damping: sp.Symbol | None = None,
             contact: str | None = None) -> None:
        """Role: a tyre whose deflection output, stiffness and damping give the dynamic tyre load.

        Parameters
        ----------
        name : str
            The corner or axle (``"fl"``, ``"front"``).
        deflection : str
            Name of the output measuring the tyre deflection, extension positive [m].
        stiffness : sympy.Symbol
            The tyre's vertical stiffness parameter.
        damping : sympy.Symbol, optional
            The tyre's vertical damping parameter.
        contact : str, optional
            The road contact under the tyre (default: the contact called ``name``, if any).
        """
        self._tyres.append(self._here(Tyre(name, deflection, stiffness, damping, contact)))

    @_located
    def suspension(self, name: str, travel: str, spring: sp.Expr, damper: sp.Expr | None = None) -> None:
        """Role: a suspension unit with its travel output, spring and damper.

        Parameters
        ----------
        name : str
            The corner or axle (``"fl"``, ``"front"``).
        travel : str
            Name of the output measuring the suspension travel, extension positive [m].
        spring, damper : sympy.Expr
            The unit's spring rate and damping coefficient parameters.
        """
        self._suspensions.append(self._here(SuspensionUnit(name, travel, sp.sympify(spring),
                                                           None if damper is None else sp.sympify(damper))))

    @_located
    def speed(self, parameter: sp.Symbol) -> None:
        """Role: ``parameter`` is the forward speed [m/s] (a handling model's ``V``)."""
        if self._speed is not None:
            raise SymvehError(f"model {self.name!r} declares its speed twice; keep one spec.speed(...).")
        self._speed = parameter

    @_located
    def measurement_point(self, name: str, acceleration: str, weighting: str = "Wk") -> None:
        """Role: an output that is the vertical (``Wk``) or horizontal (``Wd``) acceleration at a point.

        Ride comfort metrics (RMS and ISO 2631-1 weighted acceleration) are computed at every
        measurement point.

        Parameters
        ----------
        name : str
            ``"body"``, ``"seat"``, ...
        acceleration : str
            Name of the acceleration output [m/s^2].
        weighting : str, default "Wk"
            ISO 2631-1 frequency weighting: ``"Wk"`` or ``"Wd"``.
        """
        if weighting not in ("Wk", "Wd"):
            raise SymvehError(f"weighting {weighting!r} of measurement point {name!r} is unknown; use Wk or Wd.")
        self._points.append(self._here(MeasurementPoint(name, acceleration, weighting)))

    @_located
    def handling(self, lateral: sp.Expr, yaw: sp.Expr, side_force: sp.Expr | None = None,
                 yaw_moment: sp.Expr | None = None) -> None:
        """Role: the model is a handling model in the coordinates ``lateral`` (y, m) and ``yaw`` (psi, rad).

        The (beta, r) reduction uses ``beta = y'/V - psi`` and ``r = psi'`` with
        the speed of :meth:`speed`; declare the axles with :meth:`axle`.

        Parameters
        ----------
        lateral, yaw : sympy.Expr
            The coordinates, as returned by :meth:`coordinate`.
        side_force, yaw_moment : sympy.Expr, optional
            Inputs of an external side force at the CG and a yaw moment: the
            steady-state responses to them are reported too.
        """
        self._handling = self._here(HandlingCoordinates(_signal_name(lateral), _signal_name(yaw),
                                                        None if side_force is None else _signal_name(side_force),
                                                        None if yaw_moment is None else _signal_name(yaw_moment)))

    @_located
    def axle(self, name: str, x: sp.Expr, cornering_stiffness: sp.Symbol, slip_angle: str | None = None,
             lateral_force: str | None = None, steer: sp.Expr | None = None, tyres: int = 2) -> None:
        """Role: an axle of a handling model (declare the front axle first).

        Parameters
        ----------
        name : str
            ``"front"``, ``"rear"``.
        x : sympy.Expr
            Position ahead of the CG (``a`` for the front axle, ``-b`` for the rear).
        cornering_stiffness : sympy.Symbol
            The axle's cornering stiffness parameter.
        slip_angle, lateral_force : str, optional
            Names of the outputs of the axle's slip angle and lateral force.
        steer : sympy.Expr, optional
            The steer input acting on the axle.
        tyres : int, default 2
            Tyres the axle lumps.
        """
        self._axles.append(self._here(Axle(name, sp.sympify(x), cornering_stiffness, slip_angle, lateral_force,
                                           None if steer is None else _signal_name(steer), int(tyres))))

    @_located
    def check(self, name: str, description: str) -> Callable:
        """Decorator registering a closed-form check ``f(context) -> (ok, detail)``.

        ``context`` is a :class:`symveh.check_context.CheckContext`: ``context.linear``,
        ``context.transfer``, ``context.defaults``, ``context.modes(params)``,
        ``context.tf_coefficients(input, output)``, ``context.generated()``, ...
        """

        def register(func: Callable[[Any], tuple[bool, str]]) -> Callable:
            self._checks.append(Check(name, description, func))
            return func

        return register

    @_located
    def build(self) -> Model:
        """Validate the declarations and return the frozen :class:`Model`."""
        if not self._coords:
            raise SymvehError(f"model {self.name!r} declares no coordinate; add one with "
                              "spec.coordinate(NAME, UNIT, DESCRIPTION) and its equation with spec.newton(...).")
        coords = [q.function for q in self._coords]
        for eq in self._newton:
            if eq.coordinate not in coords:
                raise self._refuse(eq, f"the Newton equation of {eq.coordinate} governs no declared coordinate; pass "
                                       "what spec.coordinate(...) returned as its first argument.")
        governed = [eq.coordinate for eq in self._newton]
        for q in self._coords:
            if governed.count(q.function) == 0:
                raise self._refuse(q, f"coordinate {q.name!r} has no Newton equation; add "
                                      f"spec.newton({q.name}, MASS * {q.name}.diff(t, 2), SUM_OF_FORCES).")
            if governed.count(q.function) > 1:
                second = [eq for eq in self._newton if eq.coordinate == q.function][1]
                raise self._refuse(second, f"coordinate {q.name!r} has a second Newton equation; keep one "
                                           "spec.newton(...) per coordinate.")
        extra = [q for q in self._forces if q not in coords]
        if extra:
            raise self._refuse(extra[0], f"the generalized force on {extra[0]} acts on no declared coordinate; pass "
                                         "what spec.coordinate(...) returned.")
        self._check_states()
        self._check_symbols(coords)
        order = {q: i for i, q in enumerate(coords)}
        newton = tuple(sorted(self._newton, key=lambda eq: order[eq.coordinate]))
        return Model(
            name=self.name,
            title=self.title,
            description=self.description,
            params=tuple(self._params),
            coordinates=tuple(self._coords),
            inputs=tuple(self._inputs),
            outputs=tuple(self._outputs),
            newton=newton,
            kinetic=self._T,
            potential=self._V,
            dissipation=self._D,
            generalized_forces=tuple(self._forces.get(q, sp.S.Zero) for q in coords),
            checks=tuple(self._checks),
            roles=self._located_roles(),
            states=tuple(self._states),
            aliases=tuple(self._aliases),
            first_order=tuple(sorted(self._first_order, key=lambda eq: [w.function for w in self._states].index(eq.state))),
        )

    def _located_roles(self) -> Roles:
        """:meth:`_roles`, whose refusals name the line that declared the role at fault."""
        self._blamed = None
        try:
            return self._roles()
        except ModelFileError:
            raise
        except SymvehError as exc:
            raise self._refuse(self._blamed, str(exc)) from None

    def _roles(self) -> Roles:
        """Validate the declared roles against the declarations and freeze them."""
        inputs = {u.name: u for u in self._inputs}
        coords = {q.name: q for q in self._coords}
        outputs = {y.name: y for y in self._outputs}
        params = {p.symbol for p in self._params}

        def where(role: str) -> str:
            return f"{role} in model {self.name!r}"

        def need_output(name: str, unit: str, role: str) -> None:
            if name not in outputs:
                raise SymvehError(f"{where(role)} names output {name!r}, which is not declared; "
                                  f"declare it with spec.output(...) (outputs: {', '.join(outputs) or 'none'}).")
            if unit and not _same_unit(outputs[name].unit, unit):
                raise SymvehError(f"{where(role)} needs output {name!r} in {unit}; it is in {outputs[name].unit}.")

        def need_params(expr: sp.Expr, role: str) -> None:
            stray = sp.sympify(expr).free_symbols - params
            if stray:
                raise SymvehError(f"{where(role)} uses {', '.join(sorted(map(str, stray)))}, which is not a declared "
                                  "parameter; write it in the model's parameters.")

        for c in self._contacts:
            self._blamed = c  # a refusal below names the line that declared it
            if c.input not in inputs:
                raise SymvehError(f"{where(f'road contact {c.name!r}')} names input {c.input!r}, which is not declared.")
            if not _same_unit(inputs[c.input].unit, "m"):
                raise SymvehError(f"{where(f'road contact {c.name!r}')} needs a road height in m; "
                                  f"input {c.input!r} is in {inputs[c.input].unit}.")
            need_params(c.x, f"road contact {c.name!r}")
            need_params(c.y, f"road contact {c.name!r}")
        if len({c.input for c in self._contacts}) != len(self._contacts):
            raise SymvehError(f"model {self.name!r} declares one input as two road contacts; give each its own input.")
        contact_names = {c.name for c in self._contacts}
        tyres = []
        for ty in self._tyres:
            self._blamed = ty  # a refusal below names the line that declared it
            role = f"tyre {ty.name!r}"
            need_output(ty.deflection, "m", role)
            for value in (ty.stiffness, ty.damping):
                if value is not None and value not in params:
                    raise SymvehError(f"{where(role)} needs its stiffness and damping as parameters; "
                                      f"{value} is not one (declare it with spec.param(...)).")
            contact = ty.contact if ty.contact is not None else (ty.name if ty.name in contact_names else None)
            if contact is not None and contact not in contact_names:
                raise SymvehError(f"{where(role)} stands on road contact {contact!r}, which is not declared.")
            tyres.append(Tyre(ty.name, ty.deflection, ty.stiffness, ty.damping, contact))
        for su in self._suspensions:
            self._blamed = su  # a refusal below names the line that declared it
            need_output(su.travel, "m", f"suspension {su.name!r}")
            need_params(su.spring, f"suspension {su.name!r}")
            if su.damper is not None:
                need_params(su.damper, f"suspension {su.name!r}")
        if self._speed is not None:
            need_params(self._speed, "the speed")
            unit = next(p.unit for p in self._params if p.symbol == self._speed)
            if not _same_unit(unit, "m/s"):
                raise SymvehError(f"{where('the speed')} needs a parameter in m/s; {self._speed} is in {unit}.")
        for pt in self._points:
            self._blamed = pt  # a refusal below names the line that declared it
            need_output(pt.acceleration, "m/s**2", f"measurement point {pt.name!r}")
        for ax in self._axles:
            self._blamed = ax  # a refusal below names the line that declared it
            role = f"axle {ax.name!r}"
            need_params(ax.x, role)
            need_params(ax.cornering_stiffness, role)
            for out in (ax.slip_angle, ax.lateral_force):
                if out is not None:
                    need_output(out, "", role)
            if ax.steer is not None and ax.steer not in inputs:
                raise SymvehError(f"{where(role)} is steered by {ax.steer!r}, which is not a declared input.")
        if self._handling is not None:
            self._blamed = self._handling  # a refusal below names the line that declared it
            for name in (self._handling.lateral, self._handling.yaw):
                if name not in coords:
                    raise SymvehError(f"{where('the handling role')} names coordinate {name!r}, which is not declared.")
            for name in (self._handling.side_force, self._handling.yaw_moment):
                if name is not None and name not in inputs:
                    raise SymvehError(f"{where('the handling role')} names input {name!r}, which is not declared.")
            if self._speed is None:
                raise SymvehError(f"handling model {self.name!r} needs its forward speed; declare spec.speed(V).")
        self._blamed = None
        for group, label in ((self._tyres, "tyre"), (self._suspensions, "suspension"), (self._points, "measurement point"),
                             (self._axles, "axle")):
            names = [g.name for g in group]
            if len(set(names)) != len(names):
                raise SymvehError(f"model {self.name!r} declares a {label} name twice; give each its own name.")
        return Roles(tuple(self._contacts), tuple(tyres), tuple(self._suspensions), self._speed,
                     tuple(self._points), tuple(self._axles), self._handling)

    def _check_symbols(self, coords: list[sp.Expr]) -> None:
        """Refuse expressions that use symbols the model never declared, at the line that wrote them."""
        known_syms = {p.symbol for p in self._params} | {t}
        declared = {p.name for p in self._params}
        known_funcs = {q.func for q in coords} | {u.function.func for u in self._inputs}
        known_funcs |= {w.function.func for w in self._states}
        exprs = [(eq.residual, self._where.get(id(eq))) for eq in (*self._newton, *self._first_order)]
        exprs += [(y.expr, self._where.get(id(y))) for y in self._outputs]
        exprs += self._lagrange_parts
        for expr, place in exprs:
            place = place or model_file_location()
            stray = expr.free_symbols - known_syms
            if stray:
                names = ", ".join(sorted(str(s) for s in stray))
                twins = sorted(str(s) for s in stray if str(s) in declared)
                fix = (f"use the symbol spec.param returned for {', '.join(twins)} (a new sp.Symbol of the same name "
                       "is another symbol)" if twins else
                       "declare it with spec.param(NAME, DEFAULT, UNIT, DESCRIPTION) and use the symbol it returns")
                raise ModelFileError(f"model {self.name!r} uses undeclared symbol {names}; {fix}.", *place)
            signals = expr.atoms(sp.core.function.AppliedUndef)
            funcs = {f.func for f in signals} - known_funcs
            if funcs:
                names = ", ".join(sorted(str(f) for f in funcs))
                raise ModelFileError(f"model {self.name!r} uses undeclared signal {names}; declare it with "
                                     "spec.coordinate, spec.input or spec.state and use what it returns.", *place)
            self._check_derivatives(expr, signals, place)

    def _check_derivatives(self, expr: sp.Expr, signals: set, place: tuple[str | None, int | None]) -> None:
        """Refuse what no plain symbol stands for: a third derivative, an input's second one, time outside a signal."""
        inputs = {u.function.func for u in self._inputs}
        rates, bare_time = _rates_and_time(expr)
        for d in rates:
            name = getattr(d.expr, "func", d.expr)
            if any(v != t for v in d.variables) or not isinstance(d.expr, sp.core.function.AppliedUndef):
                raise ModelFileError(f"model {self.name!r} uses the derivative {d}; only signals are differentiated, "
                                     "and only by t (x.diff(t)).", *place)
            if d.derivative_count > 2 or (name in inputs and d.derivative_count > 1):
                most = "first" if name in inputs else "second"
                raise ModelFileError(f"model {self.name!r} uses {d}, a derivative of order {d.derivative_count} of "
                                     f"{name}; the equations take at most the {most} derivative of it (declare an "
                                     "internal state with spec.state for a higher order).", *place)
        if bare_time:
            raise ModelFileError(f"model {self.name!r} uses the time t outside a signal; the equations are "
                                 "autonomous: bring a force that varies in time in through an input "
                                 "(spec.input) and give its history to simulate.", *place)


def _rates_and_time(expr: sp.Expr) -> tuple[list[sp.Derivative], bool]:
    """The derivatives in ``expr`` and whether ``t`` appears outside a signal, in one walk.

    Each shared subtree (a law met in several terms) is visited once; the walk
    stops at signals and their derivatives, so it costs a fraction of the
    ``xreplace`` that would take them out.
    """
    rates, bare_time, seen, stack = [], False, set(), [expr]
    while stack:
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if isinstance(node, sp.Derivative):
            rates.append(node)
        elif node is t or (isinstance(node, sp.Symbol) and node == t):
            bare_time = True
        elif not isinstance(node, sp.core.function.AppliedUndef):
            stack.extend(node.args)
    return rates, bare_time


def _signal_name(signal: sp.Expr | str) -> str:
    """The name of a signal given as ``z_r(t)`` or as ``"z_r"``."""
    if isinstance(signal, str):
        return signal
    if isinstance(signal, sp.core.function.AppliedUndef):
        return signal.func.__name__
    raise SymvehError(f"{signal} is not a declared signal; pass what spec.input(...) or spec.coordinate(...) returned.")


def _unit(text: str) -> str:
    """A unit string in one canonical spelling (``m/s^2`` and ``m/s**2`` alike, no spaces)."""
    return text.replace(" ", "").replace("^", "**")


def _same_unit(a: str, b: str) -> bool:
    """Whether two unit strings name the same unit (``m`` and ``meter``; not ``mm``, whose numbers differ).

    The same text, or two different common names, is decided without pint;
    anything else by pint: the same dimensionality and a conversion factor of 1.
    """
    a, b = _unit(a), _unit(b)
    if a == b:
        return True
    if a in KNOWN_UNIT_NAMES and b in KNOWN_UNIT_NAMES:
        return False  # distinct common names are distinct units (tests/test_units_at_build.py)
    ureg = registry()
    try:
        one, other = ureg.Quantity(1.0, a), ureg.Quantity(1.0, b)
        return one.dimensionality == other.dimensionality and math.isclose(one.to(b).magnitude, 1.0, rel_tol=1e-12)
    except Exception:  # a unit pint cannot read was refused where it was declared; here it is just not equal
        return False
