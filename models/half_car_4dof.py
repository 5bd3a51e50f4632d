"""Half car in heave and pitch with an unsprung mass and a tyre at each axle (4 DOF).

::

              a              b
      |<------------>|<---------->|
      +-------------[CG]----------+   z (heave, up), theta (pitch, nose-up)
      |      m, J_y                |
      +----------------------------+
        |     |             |     |
       k_f   c_f           k_r   c_r      suspension
        |     |             |     |
      +---------+         +---------+
      |  m_uf   | z_uf    |  m_ur   | z_ur
      +---------+         +---------+
        |     |             |     |
      k_tf  c_tf          k_tr  c_tr      tyres
        |     |             |     |
    ~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~
       y_f (front road)    y_r (rear road)

    body over the front axle: z + a theta     body over the rear axle: z - b theta

    suspension forces on the body, up:
    F_f = -k_f (z + a theta - z_uf) - c_f (z' + a theta' - z_uf')
    F_r = -k_r (z - b theta - z_ur) - c_r (z' - b theta' - z_ur')
    tyre forces on the unsprung masses, up:
    P_f = -k_tf (z_uf - y_f) - c_tf (z_uf' - y_f')
    P_r = -k_tr (z_ur - y_r) - c_tr (z_ur' - y_r')

    m z''         = F_f + F_r
    J_y theta''   = a F_f - b F_r
    m_uf z_uf''   = P_f - F_f
    m_ur z_ur''   = P_r - F_r

Every parameter is per axle (both wheels of an axle lumped): k_f, c_f, k_r, c_r
are the suspension between the body and the axle, as in half_car; m_uf, m_ur the
unsprung masses (default 2 x 40 kg = 80 kg per axle); k_tf, k_tr the tyre rates
(default 2 x 190000 N/m = 380000 N/m per axle); c_tf, c_tr the tyre damping
(default 0).  The road inputs y_f, y_r are independent (on a straight road
y_r(t) = y_f(t - l/V), l = a + b, which is not rational in s).

With rigid tyres (k_tf, k_tr -> oo) the body modes become half_car's bounce and
pitch, the roots of det(K_body - w^2 M_body) = 0.  Statically the body sits on the
suspension and tyre in series, k_f k_tf/(k_f + k_tf) front and k_r k_tr/(k_r + k_tr)
rear: the Schur complement of K over the unsprung coordinates.  The wheel-hop
modes lie near sqrt((k_f + k_tf)/m_uf) and sqrt((k_r + k_tr)/m_ur) (body held still).
"""

import numpy as np
import sympy as sp

from symveh import ModelSpec, t

spec = ModelSpec(
    "half_car_4dof",
    "Half car in heave and pitch with unsprung masses and tyres at front and rear axles",
    __doc__,
)

m = spec.param("m", 2000.0, "kg", "body (sprung) mass")
J_y = spec.param("J_y", 2500.0, "kg*m**2", "body pitch moment of inertia about the CG")
k_f = spec.param("k_f", 30000.0, "N/m", "front suspension spring rate (both front wheels, body to front axle)")
k_r = spec.param("k_r", 30000.0, "N/m", "rear suspension spring rate (both rear wheels, body to rear axle)")
c_f = spec.param("c_f", 3000.0, "N*s/m", "front suspension damping coefficient (body to front axle)",
                 constraint="nonnegative")
c_r = spec.param("c_r", 3000.0, "N*s/m", "rear suspension damping coefficient (body to rear axle)",
                 constraint="nonnegative")
a = spec.param("a", 1.5, "m", "CG to front axle")
b = spec.param("b", 1.0, "m", "CG to rear axle")
spec.alias("l", a + b, "m", "wheelbase a + b")
m_uf = spec.param("m_uf", 80.0, "kg", "front unsprung mass (both front wheels, 2 x 40 kg)")
m_ur = spec.param("m_ur", 80.0, "kg", "rear unsprung mass (both rear wheels, 2 x 40 kg)")
k_tf = spec.param("k_tf", 380000.0, "N/m", "front tyre vertical stiffness (both front tyres, 2 x 190000 N/m)")
k_tr = spec.param("k_tr", 380000.0, "N/m", "rear tyre vertical stiffness (both rear tyres, 2 x 190000 N/m)")
c_tf = spec.param("c_tf", 0.0, "N*s/m", "front tyre damping coefficient (both front tyres)", constraint="nonnegative")
c_tr = spec.param("c_tr", 0.0, "N*s/m", "rear tyre damping coefficient (both rear tyres)", constraint="nonnegative")

z = spec.coordinate("z", "m", "body heave at the CG, up from static equilibrium")
theta = spec.coordinate("theta", "rad", "body pitch, positive nose-up")
z_uf = spec.coordinate("z_uf", "m", "front unsprung-mass heave, up from static equilibrium")
z_ur = spec.coordinate("z_ur", "m", "rear unsprung-mass heave, up from static equilibrium")
y_f = spec.input("y_f", "m", "road height under the front tyres, up")
y_r = spec.input("y_r", "m", "road height under the rear tyres, up (y_f delayed by l/V on a straight road)")

spec.output("z", z, "m", "body heave at the CG, up")
spec.output("theta", theta, "rad", "body pitch, nose-up")
spec.output("front_travel", z + a * theta - z_uf, "m", "front suspension travel z + a theta - z_uf, extension positive")
spec.output("rear_travel", z - b * theta - z_ur, "m", "rear suspension travel z - b theta - z_ur, extension positive")
spec.output("front_tyre_deflection", z_uf - y_f, "m",
            "front tyre deflection z_uf - y_f, extension positive (negative is compression)")
spec.output("rear_tyre_deflection", z_ur - y_r, "m",
            "rear tyre deflection z_ur - y_r, extension positive (negative is compression)")
spec.output("body_acceleration", z.diff(t, 2), "m/s**2", "body heave acceleration at the CG, up")
spec.output("pitch_acceleration", theta.diff(t, 2), "rad/s**2", "body pitch acceleration, nose-up")

# Roles: what the parts are (metrics and road delays read these, not the names).
spec.road_contact("front", y_f, x=a)
spec.road_contact("rear", y_r, x=-b)
spec.tyre("front", "front_tyre_deflection", k_tf, c_tf)
spec.tyre("rear", "rear_tyre_deflection", k_tr, c_tr)
spec.suspension("front", "front_travel", k_f, c_f)
spec.suspension("rear", "rear_travel", k_r, c_r)
spec.measurement_point("body", "body_acceleration")

# Newton: the suspension forces on the body (up) and the tyre forces on the axles (up);
# each suspension force acts on its axle with the opposite sign.
F_f = -k_f * (z + a * theta - z_uf) - c_f * (z.diff(t) + a * theta.diff(t) - z_uf.diff(t))
F_r = -k_r * (z - b * theta - z_ur) - c_r * (z.diff(t) - b * theta.diff(t) - z_ur.diff(t))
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
spec.spring(k_f, z + a * theta - z_uf)
spec.spring(k_r, z - b * theta - z_ur)
spec.spring(k_tf, z_uf - y_f)
spec.spring(k_tr, z_ur - y_r)
spec.damper(c_f, z.diff(t) + a * theta.diff(t) - z_uf.diff(t))
spec.damper(c_r, z.diff(t) - b * theta.diff(t) - z_ur.diff(t))
spec.damper(c_tf, z_uf.diff(t) - y_f.diff(t))
spec.damper(c_tr, z_ur.diff(t) - y_r.diff(t))

#: Factor by which the rigid-tyre check stiffens the tyres.
STIFF_TYRE_FACTOR = 1e4


def _half_car_stiffness(kf, kr):
    """Stiffness of half_car's body [z, theta] on front and rear rates kf, kr to the road."""
    return sp.Matrix([[kf + kr, a * kf - b * kr], [a * kf - b * kr, a**2 * kf + b**2 * kr]])


def _body_w2(p):
    """Roots w^2 (ascending) of det(K_body - w^2 M_body) = 0, the body on k_f, k_r alone, at values p."""
    kzz = p["k_f"] + p["k_r"]
    kzt = p["a"] * p["k_f"] - p["b"] * p["k_r"]
    ktt = p["a"] ** 2 * p["k_f"] + p["b"] ** 2 * p["k_r"]
    # m J_y w^4 - (kzz J_y + ktt m) w^2 + (kzz ktt - kzt^2) = 0
    qa = p["m"] * p["J_y"]
    qb = kzz * p["J_y"] + ktt * p["m"]
    qc = kzz * ktt - kzt**2
    root = np.sqrt(qb * qb - 4 * qa * qc)
    return np.array([(qb - root) / (2 * qa), (qb + root) / (2 * qa)])


@spec.check("rigid_tyre_body_modes",
            "with the tyres 1e4 x stiffer the two body frequencies approach half_car's closed-form bounce and pitch")
def _rigid_tyre_body_modes(context):
    p = context.defaults
    stiff = {"k_tf": STIFF_TYRE_FACTOR * p["k_tf"], "k_tr": STIFF_TYRE_FACTOR * p["k_tr"]}
    want = np.sqrt(_body_w2(p))
    got = context.modes(stiff).undamped_wn_rad_s[:2]
    ok = np.allclose(got, want, rtol=1e-3)
    return bool(ok), (
        f"closed form (body on k_f, k_r) {want.round(5).tolist()} rad/s vs derived with k_tf, k_tr x "
        f"{STIFF_TYRE_FACTOR:g}: {np.round(got, 5).tolist()} rad/s"
    )


@spec.check("static_body_stiffness",
            "Schur complement of K over z_uf, z_ur equals half_car's K with the series rates "
            "k_f k_tf/(k_f + k_tf), k_r k_tr/(k_r + k_tr)")
def _static_body_stiffness(context):
    K = context.linear.K
    Kbb, Kbu, Kub, Kuu = K[:2, :2], K[:2, 2:], K[2:, :2], K[2:, 2:]
    schur = (Kbb - Kbu * Kuu.inv() * Kub).applyfunc(sp.simplify)
    want = _half_car_stiffness(k_f * k_tf / (k_f + k_tf), k_r * k_tr / (k_r + k_tr))
    diff = (schur - want).applyfunc(sp.simplify)
    ok = diff == sp.zeros(2, 2)
    return bool(ok), (
        "Schur complement equals the series-rate half-car stiffness" if ok
        else f"Schur complement minus series-rate stiffness: {diff.tolist()}"
    )


MODEL = spec.build()
