"""Quarter car with gravity, progressive springs and a tyre that can leave the road."""

from symveh import ModelSpec, t
from symveh.laws import asymmetric_damper, never_pulling, progressive_spring

spec = ModelSpec("nl_quarter", "Nonlinear quarter car", __doc__)
m_s = spec.param("m_s", 250.0, "kg", "sprung mass")
m_u = spec.param("m_u", 35.0, "kg", "unsprung mass")
k_s = spec.param("k_s", 20000.0, "N/m", "suspension rate at its reference deflection")
d_s = spec.param("d_s", 0.1, "m", "suspension reference deflection")
n_s = spec.param("n_s", 1.5, "dimensionless", "suspension nonlinear coefficient")
c_c = spec.param("c_c", 1500.0, "N*s/m", "compression damping")
c_r = spec.param("c_r", 1000.0, "N*s/m", "rebound damping")
k_t = spec.param("k_t", 200000.0, "N/m", "tyre rate at its reference deflection")
d_t = spec.param("d_t", 0.02, "m", "tyre reference deflection")
n_t = spec.param("n_t", 1.25, "dimensionless", "tyre nonlinear coefficient")
g = spec.param("g", 9.81, "m/s**2", "gravity")
z_s = spec.coordinate("z_s", "m", "body, up from the reference position")
z_u = spec.coordinate("z_u", "m", "wheel, up from the reference position")
r = spec.input("r", "m", "road, up")
travel = z_s - z_u
F = progressive_spring(k_s, d_s, n_s, d_s - travel) - asymmetric_damper(c_c, c_r, travel.diff(t))
N = never_pulling(progressive_spring(k_t, d_t, n_t, d_t - (z_u - r)), d_t - (z_u - r))
spec.output("z_s", z_s, "m", "body")
spec.output("travel", travel, "m", "suspension extension")
spec.newton(z_s, m_s * z_s.diff(t, 2), F - m_s * g)
spec.newton(z_u, m_u * z_u.diff(t, 2), -F + N - m_u * g)
spec.mass(m_s, z_s.diff(t))
spec.mass(m_u, z_u.diff(t))
spec.potential(g * (m_s * z_s + m_u * z_u))
for q in (z_s, z_u):
    spec.generalized_force(q, F * travel.diff(q) + N * (z_u - r).diff(q))
MODEL = spec.build()
