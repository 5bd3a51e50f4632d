"""Quarter car: a quarter of the body on its suspension, the wheel on its tyre.

::

     +---------+  z_s (up, from static equilibrium)
     |   m_s   |
     +---------+
       |     |
      k_s   c_s      suspension
       |     |
     +---------+  z_u
     |   m_u   |
     +---------+
       |     |
      k_t   c_t      tyre
       |     |
    ~~~~~~~~~~~~~  z_r (road)

    m_s z_s'' = k_s (z_u - z_s) + c_s (z_u' - z_s')
    m_u z_u'' = k_t (z_r - z_u) + c_t (z_r' - z_u') - k_s (z_u - z_s) - c_s (z_u' - z_s')
"""

import numpy as np
import sympy as sp

from symveh import ModelSpec, t

spec = ModelSpec("quarter_car", "Quarter car (dual spring-mass-damper) on a road input", __doc__)

m_s = spec.param("m_s", 227.0, "kg", "sprung mass (a quarter of the body)")
m_u = spec.param("m_u", 22.7, "kg", "unsprung mass (wheel, tyre, brake, part of the suspension)")
k_s = spec.param("k_s", 81000.0, "N/m", "suspension spring rate")
c_s = spec.param("c_s", 7710.0, "N*s/m", "suspension damping coefficient", constraint="nonnegative")
k_t = spec.param("k_t", 350000.0, "N/m", "tyre vertical stiffness")
c_t = spec.param("c_t", 0.0, "N*s/m", "tyre damping coefficient", constraint="nonnegative")

z_s = spec.coordinate("z_s", "m", "sprung-mass heave, up from static equilibrium")
z_u = spec.coordinate("z_u", "m", "unsprung-mass heave, up from static equilibrium")
z_r = spec.input("z_r", "m", "road height under the tyre, up")

spec.output("z_s", z_s, "m", "sprung-mass heave")
spec.output("z_u", z_u, "m", "unsprung-mass heave")
spec.output("travel", z_s - z_u, "m", "suspension travel, extension positive")
spec.output("tyre_deflection", z_u - z_r, "m", "tyre deflection, extension positive (negative is compression)")
spec.output("body_acceleration", z_s.diff(t, 2), "m/s**2", "sprung-mass acceleration, up")

# Roles: what the parts are (metrics and road inputs read these, not the names).
spec.road_contact("wheel", z_r)
spec.tyre("wheel", "tyre_deflection", k_t, c_t)
spec.suspension("wheel", "travel", k_s, c_s)
spec.measurement_point("body", "body_acceleration")

spec.newton(z_s, m_s * z_s.diff(t, 2), k_s * (z_u - z_s) + c_s * (z_u.diff(t) - z_s.diff(t)), body="sprung mass")
spec.newton(
    z_u,
    m_u * z_u.diff(t, 2),
    k_t * (z_r - z_u) + c_t * (z_r.diff(t) - z_u.diff(t)) - k_s * (z_u - z_s) - c_s * (z_u.diff(t) - z_s.diff(t)),
    body="unsprung mass",
)

spec.mass(m_s, z_s.diff(t))
spec.mass(m_u, z_u.diff(t))
spec.spring(k_s, z_s - z_u)
spec.spring(k_t, z_u - z_r)
spec.damper(c_s, z_s.diff(t) - z_u.diff(t))
spec.damper(c_t, z_u.diff(t) - z_r.diff(t))


@spec.check("coupled_modes", "undamped modes against the closed-form roots of det(K - w^2 M) = 0")
def _coupled_modes(context):
    p = context.defaults
    a = p["m_s"] * p["m_u"]
    b = p["k_s"] * p["m_u"] + (p["k_s"] + p["k_t"]) * p["m_s"]
    c = p["k_s"] * p["k_t"]
    w2 = np.array([(b - np.sqrt(b * b - 4 * a * c)) / (2 * a), (b + np.sqrt(b * b - 4 * a * c)) / (2 * a)])
    got = context.modes().undamped_wn_rad_s
    ok = np.allclose(got, np.sqrt(w2), rtol=1e-9)
    return bool(ok), f"closed form {np.sqrt(w2).round(4).tolist()} rad/s vs derived {np.round(got, 4).tolist()}"


@spec.check("ride_rate", "static body rate 1/(K^-1)[z_s, z_s] equals the series rate k_s k_t/(k_s + k_t)")
def _ride_rate(context):
    K = context.linear.K
    rate = sp.simplify(1 / K.inv()[0, 0])
    ok = sp.simplify(rate - k_s * k_t / (k_s + k_t)) == 0
    return bool(ok), f"derived ride rate {rate}"


MODEL = spec.build()
