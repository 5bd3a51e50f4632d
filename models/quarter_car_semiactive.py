"""Quarter car with a semi-active MR damper (modified Bouc-Wen) driven by an on/off skyhook law.

::

     +---------+  z_s (up, from static equilibrium)
     |   m_s   |
     +---------+
       |     |
      k_s   MR       spring and magnetorheological damper (Spencer et al. 1997)
       |     |
     +---------+  z_u
     |   m_u   |
     +---------+
       |     |
      k_t   c_t      tyre
       |     |
    ~~~~~~~~~~~~~  z_r (road)

    m_s z_s'' = k_s (z_u - z_s) - F
    m_u z_u'' = k_t (z_r - z_u) + c_t (z_r' - z_u') - k_s (z_u - z_s) + F

F is the damper force (resisting extension of the stroke x = z_s - z_u) of
:func:`symveh.elements.bouc_wen.modified_bouc_wen` with the paper's identified
parameters.  The command voltage follows the on/off skyhook law: the damper can only
resist the stroke, so it can give the skyhook force ``-c_sky z_s'`` on the body only
when ``z_s'`` and the stroke rate ``x'`` have the same sign; then the command is
``V_max``, otherwise 0 V (the damper's passive level).  The quarter-car values are
those of ``quarter_car``.
"""

import sympy as sp

from symveh import ModelSpec, t
from symveh.elements.bouc_wen import modified_bouc_wen

spec = ModelSpec("quarter_car_semiactive", "Quarter car with an MR damper under on/off skyhook control", __doc__)

m_s = spec.param("m_s", 227.0, "kg", "sprung mass (a quarter of the body)")
m_u = spec.param("m_u", 22.7, "kg", "unsprung mass (wheel, tyre, brake, part of the suspension)")
k_s = spec.param("k_s", 81000.0, "N/m", "suspension spring rate")
k_t = spec.param("k_t", 350000.0, "N/m", "tyre vertical stiffness")
c_t = spec.param("c_t", 0.0, "N*s/m", "tyre damping coefficient", constraint="nonnegative")
V_max = spec.param("V_max", 2.25, "V", "command voltage when the skyhook force is feasible (the paper's maximum)",
                   constraint="nonnegative")

z_s = spec.coordinate("z_s", "m", "sprung-mass heave, up from static equilibrium")
z_u = spec.coordinate("z_u", "m", "unsprung-mass heave, up from static equilibrium")
z_r = spec.input("z_r", "m", "road height under the tyre, up")

stroke_rate = z_s.diff(t) - z_u.diff(t)
# On/off skyhook: full voltage only where the damper's force can point the skyhook way.
command = V_max * sp.Piecewise((1, z_s.diff(t) * stroke_rate > 0), (0, True))
mr = modified_bouc_wen(spec, "mr", z_s - z_u, command)

spec.output("z_s", z_s, "m", "sprung-mass heave")
spec.output("z_u", z_u, "m", "unsprung-mass heave")
spec.output("travel", z_s - z_u, "m", "suspension travel, extension positive")
spec.output("tyre_deflection", z_u - z_r, "m", "tyre deflection, extension positive (negative is compression)")
spec.output("body_acceleration", z_s.diff(t, 2), "m/s**2", "sprung-mass acceleration, up")
spec.output("damper_force", mr.force, "N", "MR damper force, resisting extension (tension positive)")
spec.output("damper_power", mr.force * stroke_rate, "W", "power the damper absorbs, F x' (negative: it gives back)")
spec.output("command", command, "V", "command voltage of the skyhook law")

spec.road_contact("wheel", z_r)
spec.tyre("wheel", "tyre_deflection", k_t, c_t)
spec.suspension("wheel", "travel", k_s)
spec.measurement_point("body", "body_acceleration")

spec.newton(z_s, m_s * z_s.diff(t, 2), k_s * (z_u - z_s) - mr.force, body="sprung mass")
spec.newton(
    z_u,
    m_u * z_u.diff(t, 2),
    k_t * (z_r - z_u) + c_t * (z_r.diff(t) - z_u.diff(t)) - k_s * (z_u - z_s) + mr.force,
    body="unsprung mass",
)

spec.mass(m_s, z_s.diff(t))
spec.mass(m_u, z_u.diff(t))
spec.spring(k_s, z_s - z_u)
spec.spring(k_t, z_u - z_r)
spec.damper(c_t, z_u.diff(t) - z_r.diff(t))
# The damper force does virtual work -F d(z_s - z_u).
spec.generalized_force(z_s, -mr.force)
spec.generalized_force(z_u, mr.force)

MODEL = spec.build()
