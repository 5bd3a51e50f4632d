"""A controller attached to a plant by signal names: the closed loop as a model of its own.

:func:`close_loop` replaces the actuated input of the plant by the controller's
law everywhere it appears (the Newton equations, the generalized forces of the
Lagrange form, the internal states' equations, the outputs) and adds the
controller's gains as parameters and its states (integrator, derivative
filter) as internal states with their first-order equations.  The result is a
:class:`~symveh.model.Model`, so everything symveh does to a model works on the
closed loop: the Newton/Lagrange agreement, the exact state space, the exact
transfer functions with the gains as symbols, generated code, modes and
simulation.  The closed loop's characteristic polynomial is the determinant of
its impedance matrix (the common denominator of its transfer functions).

For the CTMS bus, ``Y1 = G1 U + G2 W`` and ``U = -C(s) Y1`` give
``Y1/W = G2 / (1 + C G1)``; the test suite checks the derived transfer function
against that form and the simulated loop against the same loop built by hand in
python-control.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property

import sympy as sp

from symveh.control.controllers import PID, PID_GAINS, Law, SemiActiveSkyhook, Skyhook, StateFeedback
from symveh.control.routh import hurwitz_stable, routh_conditions
from symveh.derivation import Derivation, derive
from symveh.errors import SymvehError
from symveh.linear import inverse
from symveh.model import FirstOrderEquation, Model, NewtonEquation, Output, t
from symveh.roles import Roles
from symveh.transfer import s

Controller = PID | StateFeedback | Skyhook | SemiActiveSkyhook


def _find(names: Sequence[str], name: str, what: str, model: Model) -> None:
    if name not in names:
        raise SymvehError(f"unknown {what} {name!r} for model {model.name!r}; known {what}s: {', '.join(names)}.")


def _has_rate_beyond(expr: sp.Expr, order: int) -> bool:
    return any(d.derivative_count > order for d in sp.sympify(expr).atoms(sp.Derivative))


def _measured(plant: Model, measured: str, actuated: sp.Expr) -> sp.Expr:
    _find([y.name for y in plant.outputs], measured, "output", plant)
    y = next(o.expr for o in plant.outputs if o.name == measured)
    if _has_rate_beyond(y, 1):
        raise SymvehError(f"output {measured!r} uses an acceleration, which a feedback law cannot use in the "
                          "equations of motion; measure a displacement or a velocity.")
    if y.has(actuated):
        raise SymvehError(f"output {measured!r} depends on the actuated input directly (an algebraic loop); "
                          "measure an output free of it.")
    return y


def _state_expressions(plant: Model, derivation: Derivation) -> dict[str, tuple[sp.Expr, str]]:
    """Each state-space state as an expression of the plant's signals, with its unit."""
    from symveh.numeric.loader import load_generated

    # The state names from the generated module: the symbolic state space is not needed for them.
    lin, sym = derivation.linear, derivation.symbols
    states = load_generated(plant).STATES
    back = {v: k for k, v in sym.mapping.items()}
    N = (inverse(lin.M) * lin.B1).applyfunc(sp.cancel)
    Nw = (inverse(lin.E) * lin.Hd).applyfunc(sp.cancel) if lin.n_states else sp.zeros(0, len(plant.inputs))
    inputs = [u.function for u in plant.inputs]
    exprs = [q.function for q in plant.coordinates]
    exprs += [q.function.diff(t) - sum((N[i, j] * u for j, u in enumerate(inputs)), sp.S.Zero)
              for i, q in enumerate(plant.coordinates)]
    exprs += [w.function - sum((Nw[i, j] * u for j, u in enumerate(inputs)), sp.S.Zero)
              for i, w in enumerate(plant.states)]
    units = [q.unit for q in plant.coordinates] + [f"({q.unit})/s" for q in plant.coordinates]
    units += [w.unit for w in plant.states]
    return {name: (sp.sympify(e).xreplace(back), unit) for name, e, unit in zip(states, exprs, units)}


def _stroke_rate(plant: Model, u, actuated: str) -> sp.Expr:
    """The actuator's stroke rate ``x' = sum_i b_i q_i'``: the input does the work ``u x'``."""
    stroke = sum((sp.diff(e.rhs - e.lhs, u.function) * e.coordinate.diff(t) for e in plant.newton), sp.S.Zero)
    if stroke.has(u.function) or any(sp.diff(stroke, x.function.diff(t)).has(t) for x in plant.coordinates):
        raise SymvehError(f"input {actuated!r} does not enter the equations linearly with constant coefficients, "
                          "so its stroke is not defined; a semi-active law needs a force between two bodies.")
    return stroke


def _hook_target(plant: Model, controller: Skyhook | SemiActiveSkyhook, u) -> tuple[sp.Expr, sp.Expr, str]:
    """The hooked velocity, the actuator's authority on it and the hook rate's unit.

    A hook names a coordinate (the actuator's coefficient in its equation is the
    authority) or a displacement output, a point of a body such as the body above
    a corner: the actuator must push on that point, so its stroke's part on the
    point's coordinates is the point's velocity (authority +1) or its negative (-1).
    """
    name = controller.coordinate
    coordinates = {q.name: q for q in plant.coordinates}
    if name in coordinates:
        eq = next(e for e in plant.newton if e.coordinate.func.__name__ == name)
        authority = sp.diff(eq.rhs - eq.lhs, u.function)
        if authority == 0 or authority.has(t):
            raise SymvehError(f"input {u.name!r} does not act on coordinate {name!r} with a constant coefficient, "
                              "so a hook law cannot be written on it; choose the coordinate the actuator pushes on.")
        q = coordinates[name]
        return q.function.diff(t), authority, f"({u.unit})*s/({q.unit})"
    output = next((o for o in plant.outputs if o.name == name), None)
    if output is None:
        raise SymvehError(f"unknown coordinate or output {name!r} for a hook law on model {plant.name!r}; known "
                          f"coordinates: {', '.join(coordinates)}; or give a displacement output such as a body point.")
    y = sp.sympify(output.expr)
    used = [q for q in plant.coordinates if y.has(q.function)]
    linear = y.atoms(sp.Derivative) == set() and all(not sp.diff(y, q.function).has(t) for q in used)
    stroke = _stroke_rate(plant, u, u.name)
    ratios = {sp.simplify(sp.diff(stroke, q.function.diff(t)) / sp.diff(y, q.function)) for q in used} if linear else set()
    if not used or len(ratios) != 1 or next(iter(ratios)) not in (1, -1):
        raise SymvehError(f"input {u.name!r} does not push on the point {name!r} (its stroke there is not the "
                          "point's motion); hook the output of the body point above the actuator.")
    return y.diff(t), next(iter(ratios)), f"({u.unit})*s/({output.unit})"


def _law(plant: Model, controller: Controller, actuated: str, measured: str | None) -> Law:
    u = next(x for x in plant.inputs if x.name == actuated)
    if isinstance(controller, PID):
        if measured is None:
            raise SymvehError("a PID controller needs the measured output; give measured=NAME (--measure NAME).")
        y = _measured(plant, measured, u.function)
        if "D" in controller.terms and not controller.filtered and _has_rate_beyond(y, 0):
            raise SymvehError(f"output {measured!r} holds a velocity, whose ideal derivative is an acceleration; "
                              "give the derivative a filter time constant Tf > 0.")
        unit = next(o.unit for o in plant.outputs if o.name == measured)
        return controller.law(measured, y, unit, u.unit)
    if isinstance(controller, StateFeedback):
        return controller.law(_state_expressions(plant, derive(plant)), u.unit)
    if isinstance(controller, (Skyhook, SemiActiveSkyhook)):
        velocity, authority, unit = _hook_target(plant, controller, u)
        if isinstance(controller, Skyhook):
            return controller.law(velocity, authority, unit)
        return controller.law(velocity, authority, _stroke_rate(plant, u, actuated), unit)
    raise SymvehError(f"{type(controller).__name__} is not a controller symveh knows; use PID, StateFeedback, Skyhook "
                      "or SemiActiveSkyhook.")


def _check_names(plant: Model, law: Law) -> None:
    taken = {p.name for p in plant.params} | {x.name for x in (*plant.coordinates, *plant.inputs, *plant.states)}
    for thing in (*law.params, *law.states):
        if thing.name in taken:
            raise SymvehError(f"the controller's {thing.name!r} clashes with a name of model {plant.name!r}; "
                              "rename the plant's parameter or choose another measured signal.")


def _roles_without(roles: Roles, dropped: set[str]) -> Roles:
    contacts = tuple(c for c in roles.contacts if c.input not in dropped)
    names = {c.name for c in contacts}
    tyres = tuple(dataclasses.replace(ty, contact=ty.contact if ty.contact in names else None) for ty in roles.tyres)
    return dataclasses.replace(roles, contacts=contacts, tyres=tyres)


def closed_loop_model(plant: Model, controller: Controller, actuated: str, measured: str | None = None,
                      disturbances: Sequence[str] | None = None) -> tuple[Model, Law]:
    """The plant with ``actuated`` replaced by the controller's law: ``(model, law)``.

    See :func:`close_loop`, which also derives it.
    """
    return _closed_model(plant, [(actuated, controller, measured)], disturbances)


def _merge(plant: Model, laws: Sequence[tuple[str, Law]]) -> Law:
    """One law of several: gains of the same name, unit and value are shared (one damper type at every corner)."""
    params: dict[str, object] = {}
    states: dict[str, object] = {}
    for actuated, law in laws:
        for p in law.params:
            same = params.get(p.name)
            if same is not None and (same.default, same.unit) != (p.default, p.unit):
                raise SymvehError(f"the controllers on {laws[0][0]!r} and {actuated!r} both have a gain {p.name!r} "
                                  f"but with different values ({same.default:g} and {p.default:g}); give them the "
                                  "same value or different names.")
            params.setdefault(p.name, p)
        for w in law.states:
            if w.name in states:
                raise SymvehError(f"two controllers add the state {w.name!r}; measure different outputs.")
            states[w.name] = w
    if len(laws) == 1:
        return laws[0][1]
    equations = tuple(e for _, law in laws for e in law.equations)
    text = "; ".join(f"{a}: {law.description}" for a, law in laws)
    return Law(tuple(params.values()), tuple(states.values()), equations,
               sp.Tuple(*(law.control for _, law in laws)), text)


def _closed_model(plant: Model, items: Sequence[tuple[str, Controller, str | None]],
                  disturbances: Sequence[str] | None) -> tuple[Model, Law]:
    """The plant with each actuated input of ``items`` replaced by its controller's law."""
    inputs = [x.name for x in plant.inputs]
    actuated = [a for a, _, _ in items]
    for name in actuated:
        _find(inputs, name, "input", plant)
    if len(set(actuated)) != len(actuated):
        raise SymvehError("an input is actuated by two controllers; give each actuated input one controller.")
    others = [n for n in inputs if n not in actuated]
    for name in disturbances if disturbances is not None else ():
        _find(others, name, "disturbance input", plant)
    keep = list(others if disturbances is None else disturbances)
    dropped = {n for n in others if n not in keep}
    parts = [*(e.residual for e in plant.newton), *plant.generalized_forces, *(y.expr for y in plant.outputs),
             *(e.residual for e in plant.first_order)]
    functions = {a: next(x for x in plant.inputs if x.name == a).function for a in actuated}
    for name, u in functions.items():
        if any(p.has(u.diff(t)) for p in parts):
            raise SymvehError(f"input {name!r} acts through its rate (a damper on it), which a feedback law "
                              "cannot drive; actuate a force input.")
    laws = [(a, _law(plant, controller, a, measured)) for a, controller, measured in items]
    for a, law in laws:
        if any(law.control.has(u) for u in functions.values()):
            raise SymvehError(f"the law on {a!r} depends on an actuated input (an algebraic loop); "
                              "measure outputs free of the actuated inputs.")
    law = _merge(plant, laws)
    _check_names(plant, law)
    controls = {functions[a]: one.control for a, one in laws}
    # A dropped input goes to zero with its rates (replaced whole, before the input inside them).
    for x in plant.inputs:
        if x.name in dropped:
            controls.update({x.function.diff(t, 2): sp.S.Zero, x.function.diff(t): sp.S.Zero, x.function: sp.S.Zero})

    def sub(expr: sp.Expr) -> sp.Expr:
        # No law holds an actuated input (checked above), so one structural replacement is exact.
        return sp.sympify(expr).xreplace(controls)

    newton = tuple(NewtonEquation(e.coordinate, sub(e.lhs), sub(e.rhs), e.body) for e in plant.newton)
    first_order = tuple(FirstOrderEquation(e.state, sub(e.lhs), sub(e.rhs), e.element) for e in plant.first_order)
    first_order += tuple(dataclasses.replace(e, rhs=sub(e.rhs)) for e in law.equations)
    outputs = tuple(Output(y.name, sub(y.expr), y.description, y.unit) for y in plant.outputs)
    names = {y.name for y in plant.outputs}
    for a, one in laws:
        unit = next(x.unit for x in plant.inputs if x.name == a)
        outputs += (Output(a if a not in names else f"{a}_control", sub(one.control),
                           f"control signal {a} of the {one.description}", unit),)
    measured = ", ".join(str(m) for _, _, m in items)
    source = f"{plant.source}\n# closed loop: {law.description}; actuated {', '.join(actuated)}; measured " \
             f"{measured}; inputs {', '.join(keep)}; gains {', '.join(p.name for p in law.params)}\n"
    kinds = sorted({controller.kind for _, controller, _ in items})
    model = dataclasses.replace(
        plant,
        name=f"{plant.name}_{'_'.join(kinds)}",
        title=f"{plant.title}, closed by {law.description}",
        params=plant.params + law.params,
        inputs=tuple(x for x in plant.inputs if x.name in keep),
        outputs=outputs,
        newton=newton,
        generalized_forces=tuple(sub(f) for f in plant.generalized_forces),
        checks=(),
        roles=_roles_without(plant.roles, dropped),
        states=plant.states + law.states,
        first_order=first_order,
        source=source,
        path=None,
    )
    return model, law


@dataclass(frozen=True)
class ClosedLoop:
    """A plant closed by a controller; ``model`` is an ordinary symveh model.

    Attributes
    ----------
    plant : Model
    controller : PID, StateFeedback or Skyhook
    model : Model
        The closed loop (name ``<plant>_<kind>``); its inputs are the disturbances,
        its outputs the plant's and the control signal (named like the actuated input).
    law : Law
        What the controller added (gains, states, the control expression).
    actuated, measured : str
    """

    plant: Model
    controller: Controller
    model: Model
    law: Law
    actuated: str
    measured: str | None

    @property
    def derivation(self) -> Derivation:
        """The closed loop's (cached) derivation."""
        return derive(self.model)

    @property
    def gain_symbols(self) -> tuple[sp.Symbol, ...]:
        """The controller's parameters (gains, filter time constant) as symbols."""
        return tuple(p.symbol for p in self.law.params)

    @property
    def gains(self) -> dict[str, float]:
        """The gains the loop was closed with (the defaults of its gain parameters), SI."""
        return {p.name: p.default for p in self.law.params}

    @cached_property
    def characteristic_polynomial(self) -> sp.Poly:
        """The closed loop's characteristic polynomial in ``s``, exact in the gains and the plant's parameters.

        The determinant of the impedance of ``[q; w]``; its roots are the closed-loop poles.
        """
        return self.derivation.transfer.den

    def transfer(self, input: str, output: str) -> tuple[sp.Poly, sp.Poly]:
        """The exact closed-loop transfer function ``output/input`` as ``(num, den)`` Polys in ``s``."""
        return self.derivation.transfer.get(input, output)

    def values(self, params: Mapping[str, object] | None = None) -> dict[str, float]:
        """The loop's parameter values (SI) with ``params`` (numbers or text with units) over the defaults.

        Raises
        ------
        SymvehError
            For a gain of a term the controller lacks (``Ki`` of a PD loop), an unknown
            parameter, a value that is not a finite number or breaks its constraint.
        """
        from symveh.numeric.parameters import ParameterSet

        params = dict(params or {})
        for name in params:
            if name in PID_GAINS.values() and isinstance(self.controller, PID) and name not in self.gains:
                zero = ", given as 0 (no term, no state)" if getattr(self.controller, name) == 0 else ""
                raise SymvehError(f"gain {name} is for a term the controller does not have{zero}; it has "
                                  f"{', '.join(self.gains) or 'none'}: drop {name} or close the loop with a nonzero "
                                  f"{name}.")
            self.model.param(name)
        return ParameterSet.of(self.model, params).single("a stability verdict")

    def routh_hurwitz(self, params: Mapping[str, float] | None = None, keep: Sequence[str] | None = None) -> list[sp.Expr]:
        """Routh-Hurwitz conditions: the loop is stable iff every expression returned is positive.

        Parameters
        ----------
        params : mapping, optional
            Values (SI) for parameters not kept symbolic; default the model's defaults.
        keep : sequence of str, optional
            Parameters left as symbols; default the controller's gains.  ``keep=()``
            with no values substitutes everything; name every parameter to keep
            the conditions fully symbolic (large for the larger loops).
        """
        keep = [p.name for p in self.law.params] if keep is None else list(keep)
        for name in keep:
            self.model.param(name)
        values = self.values(params)
        point = {p.symbol: sp.Rational(float(values[p.name])) for p in self.model.params if p.name not in keep}
        poly = sp.Poly(self.characteristic_polynomial.as_expr().xreplace(point), s)
        return routh_conditions(poly)

    def stability(self, params: Mapping[str, float] | None = None) -> dict:
        """Poles and the Routh-Hurwitz verdict at one parameter set (the gains among them).

        The verdict is that of the minimal realization (:mod:`symveh.control.minimal`):
        a mode no disturbance reaches or no output sees is removed and listed.

        Returns
        -------
        dict
            ``stable`` (bool: every remaining pole has ``Re < 0``), ``verdict``
            (``"stable"``, ``"marginally stable"`` or ``"unstable"``), ``routh_stable``
            (bool, from the Routh conditions of the full characteristic polynomial,
            hidden modes included, evaluated at the point exactly),
            ``closed_loop_poles`` (the remaining poles as pairs ``[re, im]``, ascending
            real part) and ``removed_poles`` (``{"pole": [re, im], "why": ...}``, ``why``
            ``"uncontrollable"``, ``"unobservable"`` or both).
        """
        from symveh.control.minimal import exact_point, loop_modes
        from symveh.numeric.loader import load_generated

        values = self.values(params)
        point = {p.symbol: sp.Rational(float(values[p.name])) for p in self.model.params}
        poly = sp.Poly(self.characteristic_polynomial.as_expr().xreplace(point), s)
        A, B, C, _ = load_generated(self.model).state_space(**values)
        modes = loop_modes(A, B, C, exact=exact_point(self.model, values))
        return {"stable": bool(modes.stable[0]), "verdict": str(modes.verdict[0]), "routh_stable": hurwitz_stable(poly),
                "closed_loop_poles": [[float(p.real), float(p.imag)] for p in modes.remaining(0)],
                "removed_poles": [{"pole": [p.real, p.imag], "why": why} for p, why in modes.removed(0)]}


def close_loop(plant: Model, controller: Controller, actuated: str, measured: str | None = None,
               disturbances: Sequence[str] | None = None) -> ClosedLoop:
    """Attach ``controller`` to ``plant`` by signal names and return the closed loop.

    Parameters
    ----------
    plant : Model
        The model to control (``load_model("quarter_bus")``).
    controller : PID, StateFeedback or Skyhook
    actuated : str
        The input the controller drives (a force: it must not act through a damper).
    measured : str, optional
        The output the controller measures (needed by a PID).
    disturbances : sequence of str, optional
        The inputs that stay inputs of the closed loop; default every other input.
        Inputs not listed are held at zero.

    Returns
    -------
    ClosedLoop

    Raises
    ------
    SymvehError
        An unknown signal, an acceleration or the actuated input in the measured
        output, an actuated input acting through a damper, a name clash.

    Examples
    --------
    >>> from symveh import load_model
    >>> loop = close_loop(load_model("quarter_bus"), PID(Kp=8e5, Ki=6e5, Kd=2e5, Tf=1e-3), "U", "Y1")
    >>> loop.model.name, [x.name for x in loop.model.inputs]
    ('quarter_bus_pid', ['W'])
    """
    model, law = closed_loop_model(plant, controller, actuated, measured, disturbances)
    return ClosedLoop(plant, controller, model, law, actuated, measured)


def close_loops(plant: Model, controllers: Mapping[str, Controller], measured: Mapping[str, str] | None = None,
                disturbances: Sequence[str] | None = None) -> ClosedLoop:
    """Attach one controller to each of several inputs at once (a damper or actuator at every corner).

    Parameters
    ----------
    plant : Model
    controllers : mapping of str to controller
        Actuated input -> its controller, e.g. one :class:`SemiActiveSkyhook` per
        corner of the full car, each hooked to the body point above its corner.
        Gains of the same name, unit and value are one shared parameter (the same
        damper at every corner); the same name with different values is refused.
    measured : mapping of str to str, optional
        Actuated input -> the output its PID measures.
    disturbances : sequence of str, optional
        As in :func:`close_loop`.

    Returns
    -------
    ClosedLoop
        ``controller`` is the first controller, ``actuated`` the actuated inputs
        joined by commas, and ``law.control`` a tuple of the control signals in the
        order of ``controllers``; the closed loop has one control output per input.

    Examples
    --------
    >>> from symveh import load_model
    >>> from symveh.control import SemiActiveSkyhook
    >>> car = load_model("full_car")
    >>> loop = close_loops(car, {f"u_{c}": SemiActiveSkyhook(f"body_{c}", 2500, 300, 4000)
    ...                          for c in ("fl", "fr", "rl", "rr")})
    >>> loop.model.name, [p.name for p in loop.law.params]
    ('full_car_semi_active', ['c_sky', 'c_min', 'c_max'])
    """
    if not controllers:
        raise SymvehError("close_loops needs at least one controller; give {input: controller}.")
    measured = dict(measured or {})
    unknown = [a for a in measured if a not in controllers]
    if unknown:
        raise SymvehError(f"a measured output is given for {unknown[0]!r}, which no controller actuates; "
                          f"the actuated inputs: {', '.join(controllers)}.")
    items = [(a, c, measured.get(a)) for a, c in controllers.items()]
    model, law = _closed_model(plant, items, disturbances)
    first = items[0]
    return ClosedLoop(plant, first[1], model, law, ", ".join(controllers), first[2])
