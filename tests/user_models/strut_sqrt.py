"""A body carried by two inclined struts, their length a square root of its height, with gravity.

Exercises: a square root in the equations (the strut length
``sqrt(b^2 + (h0 + z_s - r)^2)``), its Lagrange form from the potential
``k (L - L0)^2`` rather than from forces, gravity, and a linearization at a
numerically solved equilibrium that holds square roots of the equilibrium height.
"""

import sympy as sp

from symveh import ModelSpec, t

spec = ModelSpec("strut_sqrt", "Body on inclined struts", __doc__)
m = spec.param("m", 400.0, "kg", "body mass")
k = spec.param("k", 30000.0, "N/m", "rate of each strut along its axis")
c = spec.param("c", 1500.0, "N*s/m", "vertical damping")
b = spec.param("b", 0.3, "m", "lateral offset of each strut's lower end")
h0 = spec.param("h0", 0.4, "m", "height of the body above the lower ends, body at zero")
L0 = spec.param("L0", 0.6, "m", "free length of each strut")
g = spec.param("g", 9.81, "m/s**2", "gravity")
z_s = spec.coordinate("z_s", "m", "body, up")
r = spec.input("r", "m", "base, up")
height = h0 + z_s - r
L = sp.sqrt(b**2 + height**2)
axial = k * (L0 - L)  # pushes the body away from the lower ends when compressed
spec.output("z_s", z_s, "m", "body")
spec.output("length", L, "m", "strut length")
spec.newton(z_s, m * z_s.diff(t, 2), 2 * axial * height / L - c * (z_s.diff(t) - r.diff(t)) - m * g)
spec.mass(m, z_s.diff(t))
spec.potential(k * (L - L0) ** 2 + m * g * z_s)
spec.damper(c, z_s.diff(t) - r.diff(t))
MODEL = spec.build()
