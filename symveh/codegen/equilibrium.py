"""Generated static-equilibrium solver for models whose operating point has no closed form.

The generated module gets ``static_equilibrium(**params)``: a damped Newton
iteration on the generated ``static_residual`` and ``static_jacobian``,
vectorized over parameter arrays (one batched ``numpy.linalg.solve`` per
step), started from the model's reference position (all coordinates zero).
Steps are halved, element by element, until the residual shrinks, which keeps
one-sided springs from being driven past their free length; where a trial
point leaves a Jacobian singular (a wheel in the air on a slack spring) the
step is the least-squares one.

Small steps alone do not make an equilibrium: Newton started on a contact's
kink (a tyre at its free radius) stalls in the air with the weight
unbalanced, and on forces that fade with distance it runs off to where the
residual underflows.  So a point is accepted only when every equation's
residual over the largest entry of its Jacobian row (force / stiffness, m or
rad) is at most :data:`RESIDUAL_TOL`; a parameter set whose point is not is
solved again from a few fixed starts, and when none balances the module's
``EquilibriumError`` names the largest residual left and where.  scipy's root
finders solve one system per call; a loop over 100,000 parameter sets would
dominate the batch evaluation this module exists for.
"""

from __future__ import annotations

from symveh.model import _same_unit

#: Docstring lines of the ``equilibrium`` argument of a module with a numerically solved operating point.
EQUILIBRIUM_DOC = [
    "    equilibrium : array_like, shape (..., coordinates), optional",
    "        The operating point; default: solved by static_equilibrium for these parameters.",
]

#: The same argument where the operating point is in closed form: taken, so every module's
#: functions accept the same arguments, and not needed.
CLOSED_FORM_DOC = [
    "    equilibrium : array_like, optional",
    "        Not used: the operating point is in closed form (see static_equilibrium).",
]

#: Every generated module defines the error, whether or not its equilibrium is solved numerically.
ERROR_CLASS = '''

class EquilibriumError(RuntimeError):
    """No static equilibrium the model can rest in, for some parameter set."""
'''

#: A point is an equilibrium when every equation's residual over the largest entry of its
#: Jacobian row (force / stiffness: m or rad) is at most this (the generated_vs_symbolic check's bound).
RESIDUAL_TOL = 1e-10

#: A Newton iterate beyond this distance from the reference position (m or rad) has run off
#: where the forces fade instead of balancing (a force like k (x + sqrt(x**2 + 1))): it stops there.
FAR = 1e3

#: The residual's unit by the coordinate's unit, for the error sentence.
FORCE_UNITS = {"m": " N", "rad": " N*m"}

TEMPLATE = '''

def static_equilibrium(*, {signature}, tol=1e-12, max_iter=60):
    """Static equilibrium: the coordinates where the equations at rest vanish.

    Damped Newton from the reference position (all coordinates zero), then,
    for any parameter set whose point is not balanced, from a few fixed
    other starts; vectorized over parameter arrays.  A point is accepted
    only when every equation's residual divided by the largest entry of its
    row of the Jacobian (force / stiffness, in m or rad) is at most {residual_tol:g}.

    Parameters
    ----------
{param_doc}
    tol : float, default 1e-12
        A start's iteration stops when every Newton step is below tol * (1 + |q|) (SI units).
    max_iter : int, default 60
        Newton steps per start.

    Returns
    -------
    coordinates : numpy.ndarray, shape (..., {n})
        [{coordinates}] at the equilibrium (SI).

    Raises
    ------
    EquilibriumError
        (a RuntimeError) When for some parameter set no start reaches a
        balanced point (the sentence names the largest residual left and
        where), or the equilibrium found has an angle coordinate at 90
        degrees or more (the car does not rest on its springs).
    """
    params = dict({names})
    shape = numpy.broadcast_shapes(*(numpy.shape(v) for v in params.values()))
    # A trial step may take a power of a negative base or overflow (nan, inf): that step is halved.
    with numpy.errstate(invalid="ignore", over="ignore", divide="ignore"):
        q, r, J = _rest_newton(numpy.zeros(shape + ({n},)), params, tol, max_iter)
        balanced, scaled = _rest_balanced(q, r, J)
        rng = numpy.random.default_rng(0)  # fixed starts: the same answer on every call
        starts = [s * numpy.ones({n}) for s in (-1e-3, 1e-3, -1e-2, 1e-2, -0.1, 0.1)]
        starts += [s * rng.standard_normal({n}) for s in (1e-2, 1e-2, 0.1, 0.1)]
        for start in starts:
            if balanced.all():
                break
            q2, r2, J2 = _rest_newton(numpy.broadcast_to(start, shape + ({n},)), params, tol, max_iter)
            ok2, scaled2 = _rest_balanced(q2, r2, J2)
            take = ok2 & ~balanced
            better = take | (~balanced & ~ok2 & (scaled2.max(axis=-1) < scaled.max(axis=-1)))
            q = numpy.where(better[..., None], q2, q)
            r = numpy.where(better[..., None], r2, r)
            scaled = numpy.where(better[..., None], scaled2, scaled)
            balanced = balanced | take
    if not balanced.all():
        left = numpy.where(numpy.isnan(r), numpy.inf, numpy.abs(r))
        worst = numpy.unravel_index(numpy.argmax(numpy.where(balanced, -1.0, left.max(axis=-1))), shape)
        names, units, forces = {names_list!r}, {units!r}, {residual_units!r}
        at = ", ".join(f"{{name}} = {{value:.4g}} {{unit}}" for name, value, unit in zip(names, q[worst], units))
        row = int(numpy.argmax(left[worst]))
        raise EquilibriumError(
            f"{model}: no static equilibrium found for these parameters (largest residual "
            f"{{left[worst][row]:.4g}}{{forces[row]}} in the {{names[row]}} equation, at {{at}}); "
            "check the forces at rest or --set other values."
        )
    tipped = numpy.abs(q[..., {angles}]) >= numpy.pi / 2
    if tipped.any():
        raise EquilibriumError(
            "the static equilibrium of model {model!r} found for some parameter set has an angle "
            "of 90 degrees or more (the body tipped over); check that the springs can carry the loads "
            "(masses, g and the reference deflections)."
        )
    return q


def _rest_newton(q, params, tol, max_iter):
    """Damped Newton on the equations at rest from q; a parameter set that runs off beyond {far:g} (m or rad) stops there."""
    shape = q.shape[:-1]
    q = numpy.array(q, dtype=float)
    r = static_residual(q, **params)
    active = numpy.ones(shape, dtype=bool)
    for _ in range(max_iter):
        J = static_jacobian(q, **params)
        try:
            step = numpy.linalg.solve(J, -r[..., None])[..., 0]
        except numpy.linalg.LinAlgError:  # a wheel off the road and its spring slack: least squares
            step = (numpy.linalg.pinv(J) @ -r[..., None])[..., 0]
        step = numpy.where(active[..., None] & numpy.isfinite(step), step, 0.0)
        size = numpy.linalg.norm(r, axis=-1)
        scale = numpy.ones(shape)
        for _ in range(40):
            trial = q + scale[..., None] * step
            r_trial = static_residual(trial, **params)
            worse = ~(numpy.linalg.norm(r_trial, axis=-1) <= size * (1 - 1e-4 * scale))
            worse &= numpy.any(numpy.abs(step) > tol * (1 + numpy.abs(q)), axis=-1)
            if not worse.any():
                break
            scale = numpy.where(worse, scale / 2, scale)
        q, r = trial, r_trial
        # Far from the reference position no vehicle rests: the forces fade there rather than balance.
        active &= numpy.all(numpy.abs(q) <= {far!r}, axis=-1)
        if numpy.all(numpy.abs(scale[..., None] * step) <= tol * (1 + numpy.abs(q))):
            break
    return q, r, static_jacobian(q, **params)


def _rest_balanced(q, r, J):
    """Whether each point balances: every residual / the largest entry of its Jacobian row at most {residual_tol:g} (m or rad)."""
    stiffness = numpy.max(numpy.abs(J), axis=-1)
    # A row with no stiffness balances only with no force (a free coordinate: nothing acts along it).
    scaled = numpy.where(stiffness > 0, numpy.abs(r) / numpy.where(stiffness > 0, stiffness, 1.0),
                         numpy.where(r == 0, 0.0, numpy.inf))
    scaled = numpy.where(numpy.isfinite(scaled), scaled, numpy.inf)
    ok = numpy.all(scaled <= {residual_tol!r}, axis=-1)
    ok &= numpy.all(numpy.isfinite(q), axis=-1) & numpy.all(numpy.abs(q) <= {far!r}, axis=-1)
    return ok, scaled
'''


def solver(model, signature: str, param_doc: list[str]) -> list[str]:
    """Source lines of ``static_equilibrium`` for ``model``."""
    names = ", ".join(f"{p.name}={p.name}" for p in model.params)
    # A coordinate in 'radian' is an angle as one in 'rad' is.
    angles = [i for i, q in enumerate(model.coordinates) if _same_unit(q.unit, "rad")]
    unknowns = (*model.coordinates, *model.states)  # internal states rest with the coordinates
    # The generalized force of a length coordinate is in N, of an angle in N m; an internal
    # state's equation has no force unit.
    forces = [next((f for u, f in FORCE_UNITS.items() if _same_unit(q.unit, u)), "") if i < len(model.coordinates)
              else "" for i, q in enumerate(unknowns)]
    text = TEMPLATE.format(
        signature=signature, param_doc="\n".join(param_doc), n=len(unknowns), angles=angles,
        coordinates=", ".join(q.name for q in unknowns), names=names, model=model.name,
        names_list=[q.name for q in unknowns], units=[q.unit for q in unknowns], residual_units=forces,
        residual_tol=RESIDUAL_TOL, far=FAR,
    )
    return text.splitlines()
