"""Generated static-equilibrium solver for models whose operating point has no closed form.

The generated module gets ``static_equilibrium(**params)``: a damped Newton
iteration on the generated ``static_residual`` and ``static_jacobian``,
vectorized over parameter arrays (one batched ``numpy.linalg.solve`` per
step), started from the model's reference position (all coordinates zero).
Steps are halved, element by element, until the residual shrinks, which keeps
one-sided springs from being driven past their free length; where a trial
point leaves a Jacobian singular (a wheel in the air on a slack spring) the
step is the least-squares one.  scipy's root
finders solve one system per call; a loop over 100,000 parameter sets would
dominate the batch evaluation this module exists for.
"""

from __future__ import annotations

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

TEMPLATE = '''

def static_equilibrium(*, {signature}, tol=1e-12, max_iter=60):
    """Static equilibrium: the coordinates where the equations at rest vanish.

    Damped Newton from the reference position (all coordinates zero),
    vectorized over parameter arrays.

    Parameters
    ----------
{param_doc}
    tol : float, default 1e-12
        Converged when every Newton step is below tol * (1 + |q|) (SI units).
    max_iter : int, default 60
        Newton steps before giving up.

    Returns
    -------
    coordinates : numpy.ndarray, shape (..., {n})
        [{coordinates}] at the equilibrium (SI).

    Raises
    ------
    EquilibriumError
        (a RuntimeError) When some parameter set has no equilibrium the iteration can reach,
        or one with an angle coordinate at 90 degrees or more (the car does
        not rest on its springs).
    """
    params = dict({names})
    shape = numpy.broadcast_shapes(*(numpy.shape(v) for v in params.values()))
    q = numpy.zeros(shape + ({n},))
    r = static_residual(q, **params)
    for _ in range(max_iter):
        J = static_jacobian(q, **params)
        try:
            step = numpy.linalg.solve(J, -r[..., None])[..., 0]
        except numpy.linalg.LinAlgError:  # a wheel off the road and its spring slack: least squares
            step = (numpy.linalg.pinv(J) @ -r[..., None])[..., 0]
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
        if numpy.all(numpy.abs(scale[..., None] * step) <= tol * (1 + numpy.abs(q))):
            tipped = numpy.abs(q[..., {angles}]) >= numpy.pi / 2
            if tipped.any():
                raise EquilibriumError(
                    "the static equilibrium of model {model!r} found for some parameter set has an angle "
                    "of 90 degrees or more (the body tipped over); check that the springs can carry the loads "
                    "(masses, g and the reference deflections)."
                )
            return q
    raise EquilibriumError(
        "static equilibrium of model {model!r} not found in " + str(max_iter) + " Newton steps; "
        "check that the loads can rest on the springs (masses, g and the reference deflections)."
    )
'''


def solver(model, signature: str, param_doc: list[str]) -> list[str]:
    """Source lines of ``static_equilibrium`` for ``model``."""
    names = ", ".join(f"{p.name}={p.name}" for p in model.params)
    angles = [i for i, q in enumerate(model.coordinates) if q.unit == "rad"]
    unknowns = (*model.coordinates, *model.states)  # internal states rest with the coordinates
    text = TEMPLATE.format(
        signature=signature, param_doc="\n".join(param_doc), n=len(unknowns), angles=angles,
        coordinates=", ".join(q.name for q in unknowns), names=names, model=model.name,
    )
    return text.splitlines()
