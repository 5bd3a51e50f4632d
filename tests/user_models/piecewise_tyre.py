"""Quarter car whose tyre can leave the road, its Lagrange side a piecewise potential; gravity.

Exercises: a piecewise law written two ways, ``never_pulling(k_t d, d)`` in the
Newton form and ``Piecewise((k_t d^2 / 2, d > 0), (0, True))`` as the tyre's
potential (``d`` its deflection), whose derivative is the same force under
another condition, so Newton against Lagrange is decided by value; a linear
suspension spring, so the Cramer check is decided in exact rational arithmetic.
"""

import sympy as sp

from symveh import ModelSpec, t
from symveh.laws import never_pulling

spec = ModelSpec("piecewise_tyre", "Quarter car with a tyre that can lift off", __doc__)
m_s = spec.param("m_s", 250.0, "kg", "sprung mass")
m_u = spec.param("m_u", 35.0, "kg", "unsprung mass")
k_s = spec.param("k_s", 20000.0, "N/m", "suspension rate")
c_s = spec.param("c_s", 1500.0, "N*s/m", "suspension damping")
k_t = spec.param("k_t", 200000.0, "N/m", "tyre rate")
d_t = spec.param("d_t", 0.02, "m", "tyre deflection at the reference position")
g = spec.param("g", 9.81, "m/s**2", "gravity")
z_s = spec.coordinate("z_s", "m", "body, up from the reference position")
z_u = spec.coordinate("z_u", "m", "wheel, up from the reference position")
r = spec.input("r", "m", "road, up")
travel = z_s - z_u
deflection = d_t + r - z_u
spec.output("z_s", z_s, "m", "body")
spec.output("travel", travel, "m", "suspension extension")
spec.newton(z_s, m_s * z_s.diff(t, 2), -k_s * travel - c_s * travel.diff(t) - m_s * g)
spec.newton(z_u, m_u * z_u.diff(t, 2), k_s * travel + c_s * travel.diff(t) + never_pulling(k_t * deflection, deflection)
            - m_u * g)
spec.mass(m_s, z_s.diff(t))
spec.mass(m_u, z_u.diff(t))
spec.spring(k_s, travel)
spec.damper(c_s, travel.diff(t))
spec.potential(sp.Piecewise((k_t * deflection**2 / 2, deflection > 0), (0, True)) + g * (m_s * z_s + m_u * z_u))
MODEL = spec.build()
