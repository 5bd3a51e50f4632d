"""Quarter car on one progressive suspension spring whose exponent is a parameter, ``n_p``, with gravity.

Exercises: a symbolic exponent in the linearization at a numerically solved
equilibrium (rational parameter values give irrational powers, so the Cramer
check decides numerically), the generalized-force route for a one-sided law,
gravity in the potential.
"""

from symveh import ModelSpec, t
from symveh.laws import progressive_spring

spec = ModelSpec("progressive_exponent", "Quarter car on a progressive spring", __doc__)
m_s = spec.param("m_s", 250.0, "kg", "sprung mass")
m_u = spec.param("m_u", 35.0, "kg", "unsprung mass")
k_p = spec.param("k_p", 20000.0, "N/m", "suspension rate at its reference deflection")
d_p = spec.param("d_p", 0.1, "m", "suspension reference deflection")
n_p = spec.param("n_p", 1.5, "dimensionless", "suspension exponent")
c_s = spec.param("c_s", 1500.0, "N*s/m", "damping")
k_t = spec.param("k_t", 200000.0, "N/m", "tyre rate")
g = spec.param("g", 9.81, "m/s**2", "gravity")
z_s = spec.coordinate("z_s", "m", "body")
z_u = spec.coordinate("z_u", "m", "wheel")
r = spec.input("r", "m", "road")
travel = z_s - z_u
F = progressive_spring(k_p, d_p, n_p, d_p - travel) - c_s * travel.diff(t)
spec.output("z_s", z_s, "m", "body")
spec.output("travel", travel, "m", "travel")
spec.newton(z_s, m_s * z_s.diff(t, 2), F - m_s * g)
spec.newton(z_u, m_u * z_u.diff(t, 2), -F - k_t * (z_u - r) - m_u * g)
spec.mass(m_s, z_s.diff(t))
spec.mass(m_u, z_u.diff(t))
spec.spring(k_t, z_u - r)
spec.potential(g * (m_s * z_s + m_u * z_u))
for q in (z_s, z_u):
    spec.generalized_force(q, F * travel.diff(q))
MODEL = spec.build()
