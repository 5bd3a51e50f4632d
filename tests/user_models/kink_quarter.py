"""Quarter car whose tyre is exactly at its free radius at the reference position; gravity.

Exercises: a static equilibrium whose Newton start (all coordinates zero) lies on
the kink of ``never_pulling(k_t (r - z_u), r - z_u)``, where the tyre's stiffness
jumps from zero to ``k_t``; the solver must still reach the loaded equilibrium,
where the suspension carries the body's weight and the tyre the whole car's.
"""

import sympy as sp

from symveh import ModelSpec, t
from symveh.laws import never_pulling

spec = ModelSpec("kink_quarter", "Quarter car with its tyre at its free radius at rest", __doc__)
m_s = spec.param("m_s", 250.0, "kg", "sprung mass")
m_u = spec.param("m_u", 35.0, "kg", "unsprung mass")
k_s = spec.param("k_s", 20000.0, "N/m", "suspension rate")
c_s = spec.param("c_s", 1500.0, "N*s/m", "suspension damping")
k_t = spec.param("k_t", 200000.0, "N/m", "tyre rate")
g = spec.param("g", 9.81, "m/s**2", "gravity")
z_s = spec.coordinate("z_s", "m", "body, up from the reference position")
z_u = spec.coordinate("z_u", "m", "wheel, up from the reference position")
r = spec.input("r", "m", "road, up")
travel = z_s - z_u
deflection = r - z_u
spec.output("z_s", z_s, "m", "body")
spec.output("travel", travel, "m", "suspension extension")
spec.newton(z_s, m_s * z_s.diff(t, 2), -k_s * travel - c_s * travel.diff(t) - m_s * g)
spec.newton(z_u, m_u * z_u.diff(t, 2), k_s * travel + c_s * travel.diff(t)
            + never_pulling(k_t * deflection, deflection) - m_u * g)
spec.mass(m_s, z_s.diff(t))
spec.mass(m_u, z_u.diff(t))
spec.spring(k_s, travel)
spec.damper(c_s, travel.diff(t))
spec.potential(sp.Piecewise((k_t * deflection**2 / 2, deflection > 0), (0, True)) + g * (m_s * z_s + m_u * z_u))
MODEL = spec.build()
