"""Quarter car with a linear spring, a bump stop, an asymmetric damper and a tyre that can leave the road.

Exercises: one-sided laws (a ``never_pulling`` tyre, a progressive bump stop
with a symbolic exponent that engages only beyond its clearance, a ``Piecewise``
damper), gravity, and a numerically solved equilibrium where the body's weight
has closed the clearance, so the bump stop's power law is in the linear model.
"""

from symveh import ModelSpec, t
from symveh.laws import asymmetric_damper, never_pulling, progressive_spring

spec = ModelSpec("bump_stop", "Quarter car with a bump stop", __doc__)
m_s = spec.param("m_s", 300.0, "kg", "sprung mass")
m_u = spec.param("m_u", 40.0, "kg", "unsprung mass")
k_s = spec.param("k_s", 25000.0, "N/m", "suspension spring rate")
k_b = spec.param("k_b", 80000.0, "N/m", "bump-stop rate at its reference deflection")
e_b = spec.param("e_b", 0.02, "m", "bump-stop reference deflection")
n_b = spec.param("n_b", 2.5, "dimensionless", "bump-stop exponent")
gap = spec.param("gap", 0.06, "m", "bump-stop clearance")
c_c = spec.param("c_c", 1200.0, "N*s/m", "compression damping")
c_r = spec.param("c_r", 2400.0, "N*s/m", "rebound damping")
k_t = spec.param("k_t", 180000.0, "N/m", "tyre rate")
d_t = spec.param("d_t", 0.02, "m", "tyre deflection at the reference position")
g = spec.param("g", 9.81, "m/s**2", "gravity")
z_s = spec.coordinate("z_s", "m", "body, up from the spring's free length")
z_u = spec.coordinate("z_u", "m", "wheel, up from the reference position")
r = spec.input("r", "m", "road, up")
travel = z_s - z_u
stop = progressive_spring(k_b, e_b, n_b, -travel - gap)
F = -k_s * travel + stop - asymmetric_damper(c_c, c_r, travel.diff(t))
N = never_pulling(k_t * (d_t + r - z_u), d_t + r - z_u)
spec.output("z_s", z_s, "m", "body")
spec.output("travel", travel, "m", "suspension extension")
spec.newton(z_s, m_s * z_s.diff(t, 2), F - m_s * g)
spec.newton(z_u, m_u * z_u.diff(t, 2), -F + N - m_u * g)
spec.mass(m_s, z_s.diff(t))
spec.mass(m_u, z_u.diff(t))
spec.potential(g * (m_s * z_s + m_u * z_u))
for q in (z_s, z_u):
    spec.generalized_force(q, F * travel.diff(q) + N * z_u.diff(q))
MODEL = spec.build()
