"""A mass on a spring with a force that never balances at rest: no static equilibrium exists.

Exercises: the equations at rest ``-k (x + sqrt(x**2 + 1)) = 0`` have no real root
(``x + sqrt(x**2 + 1) > 0`` for every x, tending to zero only as x goes to minus
infinity), so every command must say that no equilibrium was found instead of
linearizing at the last Newton iterate.
"""

import sympy as sp

from symveh import ModelSpec, t

spec = ModelSpec("no_equilibrium", "Mass pushed by a force that never balances", __doc__)
m = spec.param("m", 10.0, "kg", "mass")
k = spec.param("k", 1000.0, "N/m", "spring rate")
c = spec.param("c", 50.0, "N*s/m", "damping")
x = spec.coordinate("x", "m", "mass position")
F = spec.input("F", "N", "applied force")
spec.output("x", x, "m", "position")
spec.newton(x, m * x.diff(t, 2), F - k * x - c * x.diff(t) - k * sp.sqrt(x**2 + 1))
spec.mass(m, x.diff(t))
spec.spring(k, x)
spec.damper(c, x.diff(t))
spec.potential(k * (x * sp.sqrt(x**2 + 1) + sp.asinh(x)) / 2)
spec.generalized_force(x, F)
MODEL = spec.build()
