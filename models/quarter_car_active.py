"""Quarter car with an active force U in parallel with its suspension (for state feedback and LQR).

::

     +---------+  z_s (up, from static equilibrium)
     |   m_s   |
     +---------+
       |     |
      k_s   c_s  U   suspension and the active force U (positive pushing body and wheel apart)
       |     |
     +---------+  z_u
     |   m_u   |
     +---------+
       |     |
      k_t   c_t      tyre
       |     |
    ~~~~~~~~~~~~~  z_r (road)

    m_s z_s'' = k_s (z_u - z_s) + c_s (z_u' - z_s') + U
    m_u z_u'' = k_t (z_r - z_u) + c_t (z_r' - z_u') - k_s (z_u - z_s) - c_s (z_u' - z_s') - U

The values are those of ``quarter_car``; with ``U = 0`` it is that model.
"""

from symveh import ModelSpec, t

spec = ModelSpec("quarter_car_active", "Quarter car with an active suspension force", __doc__)

m_s = spec.param("m_s", 227.0, "kg", "sprung mass (a quarter of the body)")
m_u = spec.param("m_u", 22.7, "kg", "unsprung mass (wheel, tyre, brake, part of the suspension)")
k_s = spec.param("k_s", 81000.0, "N/m", "suspension spring rate")
c_s = spec.param("c_s", 7710.0, "N*s/m", "suspension damping coefficient", constraint="nonnegative")
k_t = spec.param("k_t", 350000.0, "N/m", "tyre vertical stiffness")
c_t = spec.param("c_t", 0.0, "N*s/m", "tyre damping coefficient", constraint="nonnegative")

z_s = spec.coordinate("z_s", "m", "sprung-mass heave, up from static equilibrium")
z_u = spec.coordinate("z_u", "m", "unsprung-mass heave, up from static equilibrium")
z_r = spec.input("z_r", "m", "road height under the tyre, up")
U = spec.input("U", "N", "active force between body and wheel, positive pushing them apart")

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

spec.newton(z_s, m_s * z_s.diff(t, 2), k_s * (z_u - z_s) + c_s * (z_u.diff(t) - z_s.diff(t)) + U, body="sprung mass")
spec.newton(
    z_u,
    m_u * z_u.diff(t, 2),
    k_t * (z_r - z_u) + c_t * (z_r.diff(t) - z_u.diff(t)) - k_s * (z_u - z_s) - c_s * (z_u.diff(t) - z_s.diff(t)) - U,
    body="unsprung mass",
)

spec.mass(m_s, z_s.diff(t))
spec.mass(m_u, z_u.diff(t))
spec.spring(k_s, z_s - z_u)
spec.spring(k_t, z_u - z_r)
spec.damper(c_s, z_s.diff(t) - z_u.diff(t))
spec.damper(c_t, z_u.diff(t) - z_r.diff(t))
# U does virtual work U d(z_s - z_u).
spec.generalized_force(z_s, U)
spec.generalized_force(z_u, -U)


MODEL = spec.build()
