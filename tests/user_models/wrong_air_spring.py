"""The air spring of ``air_spring.py`` with a deliberate slip in its Lagrange side.

Exercises: a real disagreement under a symbolic exponent.  The potential is
written ``(h0 / (h0 - x))^n_p`` where ``n_p - 1`` belongs, so its derivative is
not the Newton force and ``check`` fails ``newton_lagrange`` (decided
numerically, the values being irrational powers).
"""

from symveh import ModelSpec, t

spec = ModelSpec("wrong_air_spring", "Body on an air spring, wrong potential", __doc__)
m = spec.param("m", 500.0, "kg", "body mass")
p0 = spec.param("p0", 3.0e5, "Pa", "absolute pressure at the design height")
A = spec.param("A", 0.02, "m**2", "effective area")
h0 = spec.param("h0", 0.25, "m", "gas column height at the design height")
n_p = spec.param("n_p", 1.3, "dimensionless", "polytropic exponent")
c = spec.param("c", 1800.0, "N*s/m", "damping")
g = spec.param("g", 9.81, "m/s**2", "gravity")
z_s = spec.coordinate("z_s", "m", "body, up from the design height")
r = spec.input("r", "m", "base, up")
x = r - z_s  # compression of the gas column
F = p0 * A * (h0 / (h0 - x)) ** n_p
spec.output("z_s", z_s, "m", "body")
spec.output("compression", x, "m", "air-spring compression")
spec.newton(z_s, m * z_s.diff(t, 2), F - c * (z_s.diff(t) - r.diff(t)) - m * g)
spec.mass(m, z_s.diff(t))
spec.potential(p0 * A * h0 / (n_p - 1) * (h0 / (h0 - x)) ** n_p + m * g * z_s)
spec.damper(c, z_s.diff(t) - r.diff(t))
MODEL = spec.build()
