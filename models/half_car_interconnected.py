"""Half car with unsprung masses and a front-rear (Hydrolastic) interconnection of its suspension units (4 DOF).

::

              a              b
      |<------------>|<---------->|
      +-------------[CG]----------+   z (heave, up), theta (pitch, nose-up)
      |      m, J_y                |
      +----------------------------+
        |   |    \\_______/    |   |    displacers at both units, one fluid volume:
       k_f c_f   k_ic_sum     k_r c_r   k_ic_sum, c_ic_sum against x_f + x_r,
        |   |    k_ic_diff     |   |    k_ic_diff, c_ic_diff against x_f - x_r
      +---------+         +---------+
      |  m_uf   | z_uf    |  m_ur   | z_ur
      +---------+         +---------+
        |     |             |     |
      k_tf  c_tf          k_tr  c_tr      tyres
    ~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~
       y_f (front road)    y_r (rear road)

    travels x_f = z + a theta - z_uf,  x_r = z - b theta - z_ur (extension positive)
    interconnection forces, pushing body and wheel apart (symveh.elements.interconnect):
    I_f = -(k_ic_sum (x_f + x_r) + k_ic_diff (x_f - x_r) + c_ic_sum (x_f' + x_r') + c_ic_diff (x_f' - x_r')) / 2
    I_r = -(k_ic_sum (x_f + x_r) - k_ic_diff (x_f - x_r) + c_ic_sum (x_f' + x_r') - c_ic_diff (x_f' - x_r')) / 2
    F_f = -k_f x_f - c_f x_f' + I_f,   F_r = -k_r x_r - c_r x_r' + I_r       (on the body, up)
    P_f = -k_tf (z_uf - y_f) - c_tf (z_uf' - y_f'),  P_r likewise          (tyres, on the wheels, up)

    m z''       = F_f + F_r             m_uf z_uf'' = P_f - F_f
    J_y theta'' = a F_f - b F_r         m_ur z_ur'' = P_r - F_r

Why four degrees of freedom: the interconnection's displacers sit between the
body and the wheels, so it acts on the suspension travels, and the ride
questions it answers (body acceleration, travel and dynamic tyre load on an
ISO road with the wheelbase delay, independent against interconnected) need
the wheels and tyres; the 2-DOF body on springs is `heave_pitch`, whose
closed-form frequencies this model's body modes approach with rigid tyres.

Every parameter is per axle (both wheels of an axle, and both sides'
interconnections, lumped), as in half_car_4dof.  The defaults are a
Hydrolastic-like design: a third of half_car_4dof's corner rate (30000 N/m per
axle) moved into the fluid's heave rate, so with the wheels held the heave
stiffness is the same (2 x 20000 + 2 x 10000 = 60000 N/m) and the pitch
stiffness lower.  With k_ic_sum = k_ic_diff = c_ic_sum = c_ic_diff = 0 and
k_f = k_r = 30000 N/m the model is half_car_4dof.

With the wheels held the body's stiffness is
K_zz = k_f + k_r + 2 k_ic_sum, K_zt = a k_f - b k_r + k_ic_sum (a - b),
K_tt = a^2 k_f + b^2 k_r + k_ic_sum (a - b)^2 / 2 + k_ic_diff (a + b)^2 / 2.
"""

import numpy as np
import scipy.linalg
import sympy as sp

from symveh import ModelSpec, t
from symveh.elements.interconnect import front_rear_interconnection

spec = ModelSpec("half_car_interconnected",
                 "Half car with unsprung masses and a front-rear (Hydrolastic) interconnection", __doc__)

m = spec.param("m", 2000.0, "kg", "body (sprung) mass")
J_y = spec.param("J_y", 2500.0, "kg*m**2", "body pitch moment of inertia about the CG")
k_f = spec.param("k_f", 20000.0, "N/m", "front corner spring rate (both front wheels, body to front axle)")
k_r = spec.param("k_r", 20000.0, "N/m", "rear corner spring rate (both rear wheels, body to rear axle)")
c_f = spec.param("c_f", 3000.0, "N*s/m", "front suspension damping coefficient", constraint="nonnegative")
c_r = spec.param("c_r", 3000.0, "N*s/m", "rear suspension damping coefficient", constraint="nonnegative")
k_ic_sum = spec.param("k_ic_sum", 10000.0, "N/m", "interconnection rate at the wheels against x_f + x_r (heave)",
                      constraint="nonnegative")
k_ic_diff = spec.param("k_ic_diff", 0.0, "N/m", "interconnection rate at the wheels against x_f - x_r (pitch)",
                       constraint="nonnegative")
c_ic_sum = spec.param("c_ic_sum", 0.0, "N*s/m", "interconnection damping against x_f' + x_r'", constraint="nonnegative")
c_ic_diff = spec.param("c_ic_diff", 0.0, "N*s/m", "interconnection damping against x_f' - x_r' (fluid transfer)",
                       constraint="nonnegative")
a = spec.param("a", 1.5, "m", "CG to front axle")
b = spec.param("b", 1.0, "m", "CG to rear axle")
spec.alias("l", a + b, "m", "wheelbase a + b")
m_uf = spec.param("m_uf", 80.0, "kg", "front unsprung mass (both front wheels)")
m_ur = spec.param("m_ur", 80.0, "kg", "rear unsprung mass (both rear wheels)")
k_tf = spec.param("k_tf", 380000.0, "N/m", "front tyre vertical stiffness (both front tyres)")
k_tr = spec.param("k_tr", 380000.0, "N/m", "rear tyre vertical stiffness (both rear tyres)")
c_tf = spec.param("c_tf", 0.0, "N*s/m", "front tyre damping coefficient (both front tyres)", constraint="nonnegative")
c_tr = spec.param("c_tr", 0.0, "N*s/m", "rear tyre damping coefficient (both rear tyres)", constraint="nonnegative")

z = spec.coordinate("z", "m", "body heave at the CG, up from static equilibrium")
theta = spec.coordinate("theta", "rad", "body pitch, positive nose-up")
z_uf = spec.coordinate("z_uf", "m", "front unsprung-mass heave, up from static equilibrium")
z_ur = spec.coordinate("z_ur", "m", "rear unsprung-mass heave, up from static equilibrium")
y_f = spec.input("y_f", "m", "road height under the front tyres, up")
y_r = spec.input("y_r", "m", "road height under the rear tyres, up (y_f delayed by l/V on a straight road)")

x_f = z + a * theta - z_uf
x_r = z - b * theta - z_ur
spec.output("z", z, "m", "body heave at the CG, up")
spec.output("theta", theta, "rad", "body pitch, nose-up")
spec.output("front_travel", x_f, "m", "front suspension travel z + a theta - z_uf, extension positive")
spec.output("rear_travel", x_r, "m", "rear suspension travel z - b theta - z_ur, extension positive")
spec.output("front_tyre_deflection", z_uf - y_f, "m", "front tyre deflection z_uf - y_f, extension positive")
spec.output("rear_tyre_deflection", z_ur - y_r, "m", "rear tyre deflection z_ur - y_r, extension positive")
spec.output("body_acceleration", z.diff(t, 2), "m/s**2", "body heave acceleration at the CG, up")
spec.output("pitch_acceleration", theta.diff(t, 2), "rad/s**2", "body pitch acceleration, nose-up")

spec.road_contact("front", y_f, x=a)
spec.road_contact("rear", y_r, x=-b)
spec.tyre("front", "front_tyre_deflection", k_tf, c_tf)
spec.tyre("rear", "rear_tyre_deflection", k_tr, c_tr)
spec.suspension("front", "front_travel", k_f, c_f)
spec.suspension("rear", "rear_travel", k_r, c_r)
spec.measurement_point("body", "body_acceleration")

LINK = front_rear_interconnection(x_f, x_r, k_ic_sum, k_ic_diff, c_ic_sum, c_ic_diff, name="Hydrolastic interconnection")
I_f, I_r = LINK.forces

# Newton: the unit forces on the body (up) and on the axles (down), the tyre forces on the axles (up).
F_f = -k_f * x_f - c_f * x_f.diff(t) + I_f
F_r = -k_r * x_r - c_r * x_r.diff(t) + I_r
P_f = -k_tf * (z_uf - y_f) - c_tf * (z_uf.diff(t) - y_f.diff(t))
P_r = -k_tr * (z_ur - y_r) - c_tr * (z_ur.diff(t) - y_r.diff(t))
spec.newton(z, m * z.diff(t, 2), F_f + F_r, body="body, heave")
spec.newton(theta, J_y * theta.diff(t, 2), a * F_f - b * F_r, body="body, pitch about the CG")
spec.newton(z_uf, m_uf * z_uf.diff(t, 2), P_f - F_f, body="front unsprung mass")
spec.newton(z_ur, m_ur * z_ur.diff(t, 2), P_r - F_r, body="rear unsprung mass")

# Lagrange: from the elements.
spec.mass(m, z.diff(t))
spec.mass(J_y, theta.diff(t))  # rotational: J_y theta'^2 / 2
spec.mass(m_uf, z_uf.diff(t))
spec.mass(m_ur, z_ur.diff(t))
spec.spring(k_f, x_f)
spec.spring(k_r, x_r)
spec.spring(k_tf, z_uf - y_f)
spec.spring(k_tr, z_ur - y_r)
spec.damper(c_f, x_f.diff(t))
spec.damper(c_r, x_r.diff(t))
spec.damper(c_tf, z_uf.diff(t) - y_f.diff(t))
spec.damper(c_tr, z_ur.diff(t) - y_r.diff(t))
LINK.add_lagrange(spec)

l_ = a + b
#: The body's stiffness about the CG in [z, theta] with the wheels held.
K_BODY = sp.Matrix([
    [k_f + k_r + 2 * k_ic_sum, a * k_f - b * k_r + k_ic_sum * (a - b)],
    [a * k_f - b * k_r + k_ic_sum * (a - b), a**2 * k_f + b**2 * k_r + k_ic_sum * (a - b) ** 2 / 2 + k_ic_diff * l_**2 / 2],
])
#: Factor by which the rigid-tyre check stiffens the tyres.
STIFF_TYRE_FACTOR = 1e4
#: The independent car of half_car_4dof (its defaults), as parameters of this model.
INDEPENDENT = {"k_f": 30000.0, "k_r": 30000.0, "k_ic_sum": 0.0, "k_ic_diff": 0.0, "c_ic_sum": 0.0, "c_ic_diff": 0.0}


@spec.check("body_stiffness_wheels_held",
            "K's body block equals the heave, coupling and pitch stiffness of springs plus interconnection")
def _body_stiffness(context):
    diff = (context.linear.K[:2, :2] - K_BODY).applyfunc(sp.simplify)
    ok = diff == sp.zeros(2, 2)
    return bool(ok), "K_zz, K_zt, K_tt as closed forms" if ok else f"K body block minus the closed form: {diff.tolist()}"


@spec.check("rigid_tyre_body_modes",
            "with the tyres 1e4 x stiffer the body modes approach the closed-form heave/pitch roots, with and "
            "without the interconnection")
def _rigid_tyre_modes(context):
    worst, parts = 0.0, []
    for extra in ({}, INDEPENDENT, {"k_ic_diff": 15000.0, "c_ic_diff": 500.0}):
        p = {**context.defaults, **extra}
        K = np.array(K_BODY.xreplace({sym: p[sym.name] for sym in K_BODY.free_symbols}), dtype=float)
        want = np.sqrt(scipy.linalg.eigvalsh(K, np.diag([p["m"], p["J_y"]])))
        stiff = {**extra, "k_tf": STIFF_TYRE_FACTOR * p["k_tf"], "k_tr": STIFF_TYRE_FACTOR * p["k_tr"]}
        got = context.modes(stiff).undamped_wn_rad_s[:2]
        worst = max(worst, float(np.max(np.abs(got / want - 1))))
        parts.append(str(np.round(want, 4).tolist()))
    return worst < 1e-3, f"closed forms {'; '.join(parts)} rad/s; largest relative difference {worst:.1e}"


@spec.check("independent_is_half_car_4dof",
            "without the interconnection and with 30000 N/m corners the state space is half_car_4dof's")
def _independent(context):
    own = context.generated().state_space(**{**context.defaults, **INDEPENDENT})
    other_module = context.generated("half_car_4dof")
    shared = {k: v for k, v in context.defaults.items() if k in other_module.PARAMETERS}
    other = other_module.state_space(**{**shared, "k_f": 30000.0, "k_r": 30000.0})
    worst = max(float(np.max(np.abs(np.asarray(x) - np.asarray(y)))) for x, y in zip(own, other))
    return worst < 1e-9, f"largest difference of A, B, C, D {worst:.1e}"


MODEL = spec.build()
