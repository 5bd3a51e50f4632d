"""Full car, nonlinear: large body angles, progressive springs, asymmetric dampers, lift-off, gravity.

The seven coordinates of ``full_car`` (body heave z, pitch theta, roll phi and
the four wheel heaves), here measured from the *design position*: the body
level at its design height, every spring at its reference deflection.  Gravity
is kept, so the static equilibrium is wherever the loads put the car; symveh
solves it numerically and linearizes there.

::

    body orientation: pitch -theta about the ground's lateral axis y, then
    roll phi about the body's longitudinal axis x (theta nose-up, phi left up).
    body point (x, y) is at height  z + x sin(theta) + y cos(theta) sin(phi)
    angular velocity in body axes   (phi', -theta' cos(phi), theta' sin(phi))

    corner i, at (x_i, y_i):           suspension force on the body, up
        body ---+--- k_s, n_s  c(v)    F_i = f_s(delta_i) - c(v_i) v_i + u_i
                |                      delta_i = delta_s0 - (z_c,i - z_i)  compression
        wheel --+-- m_u                v_i     = (z_c,i - z_i)'            extension rate
                |   tyre k_t, n_t      N_i = max(0, f_t(delta_t,i) + c_t delta_t,i')
        road ///+///  r_i              delta_t,i = delta_t0 - (z_i - r_i)

Progressive spring law (the "nonlinear coefficient" n).  For a spring of rate
``k`` at its reference deflection ``delta_0`` and compression ``delta`` from
its free length::

    f(delta) = (k delta_0 / n) (delta+ / delta_0)^n,   delta+ = max(delta, 0)
    df/ddelta = k (delta / delta_0)^(n - 1)     (k at delta_0; stiffer beyond it)

n = 1 is the linear spring ``k delta``; n > 1 is progressive.  A spring never
pulls: past its free length it carries nothing.  REFERENCE model 6 gives
n_s = 1.5 (suspension) and n_t = 1.25 (tyre).  The reference deflections
default to the static deflections of the default car, ``delta_0 = n W / k``
for the corner load W, so at the defaults the equilibrium is the design
position and the linearization there is ``full_car`` exactly (with the
compression damping).  Change the load (m_s, m_u, g) and the car settles
elsewhere.

Dampers: ``c(v) = c_s`` in compression (v <= 0) and ``c_s_rebound`` in rebound
(v > 0); at rest the compression rate applies.  Tyre: the contact force
``N`` never pulls; a wheel whose tyre is unloaded is in the air.  Suspension
forces stay vertical (struts guided vertically) and act at the body points.
"""

import numpy as np
import sympy as sp
from sympy.physics.mechanics import ReferenceFrame, dot, inertia

from symveh import ModelSpec, t
from symveh.laws import asymmetric_damper, never_pulling, progressive_spring

spec = ModelSpec("full_car_nl", "Full car 7-DOF, nonlinear: large angles, progressive springs, lift-off", __doc__)

# Reference parameters of REFERENCE model 6, and the loads that fix the reference deflections.
M_S, M_U, K_SF, K_SR, K_T, A, B, G, N_S, N_T = 1500.0, 59.0, 35000.0, 38000.0, 190000.0, 1.4, 1.7, 9.80665, 1.5, 1.25
W_F, W_R = M_S * G * B / (A + B) / 2, M_S * G * A / (A + B) / 2  # sprung load per front, rear corner [N]

m_s = spec.param("m_s", M_S, "kg", "sprung mass (body)")
I_roll = spec.param("I_roll", 460.0, "kg*m**2", "body roll moment of inertia about the CG")
I_pitch = spec.param("I_pitch", 2160.0, "kg*m**2", "body pitch moment of inertia about the CG")
I_yaw = spec.param("I_yaw", 2620.0, "kg*m**2",
                   "body yaw moment of inertia (enters at large angles; default I_roll + I_pitch, a flat body)")
m_u = spec.param("m_u", M_U, "kg", "unsprung mass per corner")
k_sf = spec.param("k_sf", K_SF, "N/m", "front suspension rate per corner at its reference deflection")
k_sr = spec.param("k_sr", K_SR, "N/m", "rear suspension rate per corner at its reference deflection")
n_s = spec.param("n_s", N_S, "dimensionless", "suspension spring nonlinear coefficient (1 = linear)")
d_sf = spec.param("d_sf", N_S * W_F / K_SF, "m", "front suspension reference deflection (static at the defaults)")
d_sr = spec.param("d_sr", N_S * W_R / K_SR, "m", "rear suspension reference deflection (static at the defaults)")
c_s = spec.param("c_s", 1000.0, "N*s/m", "suspension damping in compression", constraint="nonnegative")
c_s_rebound = spec.param("c_s_rebound", 720.0, "N*s/m", "suspension damping in rebound", constraint="nonnegative")
k_t = spec.param("k_t", K_T, "N/m", "tyre rate per corner at its reference deflection")
n_t = spec.param("n_t", N_T, "dimensionless", "tyre spring nonlinear coefficient (1 = linear)")
d_tf = spec.param("d_tf", N_T * (W_F + M_U * G) / K_T, "m", "front tyre reference deflection (static at the defaults)")
d_tr = spec.param("d_tr", N_T * (W_R + M_U * G) / K_T, "m", "rear tyre reference deflection (static at the defaults)")
c_t = spec.param("c_t", 10.0, "N*s/m", "tyre damping per corner", constraint="nonnegative")
a = spec.param("a", A, "m", "CG to front axle")
b = spec.param("b", B, "m", "CG to rear axle")
spec.alias("l", a + b, "m", "wheelbase a + b")
track = spec.param("track", 3.0, "m", "track width (left to right wheel centre)")
g = spec.param("g", G, "m/s**2", "gravitational acceleration", constraint="nonnegative")
x_d = spec.param("x_d", 0.3, "m", "driver seat position ahead of the CG", constraint="real")
y_d = spec.param("y_d", 0.4, "m", "driver seat position left of the CG", constraint="real")

z = spec.coordinate("z", "m", "body heave at the CG, up from the design position")
theta = spec.coordinate("theta", "rad", "body pitch, positive nose-up")
phi = spec.coordinate("phi", "rad", "body roll, positive when the left side rises")
CORNERS = {
    "fl": (a, track / 2, k_sf, d_sf, d_tf), "fr": (a, -track / 2, k_sf, d_sf, d_tf),
    "rl": (-b, track / 2, k_sr, d_sr, d_tr), "rr": (-b, -track / 2, k_sr, d_sr, d_tr),
}
wheel = {c: spec.coordinate(f"z_{c}", "m", f"wheel heave at corner {c}, up from the design position") for c in CORNERS}
road = {c: spec.input(f"r_{c}", "m", f"road height under corner {c}, up") for c in CORNERS}
force = {c: spec.input(f"u_{c}", "N", f"active force at corner {c} between body and wheel, pushing apart") for c in CORNERS}


def D(expr):
    """Time derivative."""
    return expr.diff(t)


def damper_force(v):
    """Suspension damper force opposing the extension rate v."""
    return asymmetric_damper(c_s, c_s_rebound, v)


# Body kinematics with sympy.physics.mechanics: ground N, pitched A, pitched-and-rolled body Bf.
N = ReferenceFrame("N")
A_frame = N.orientnew("A", "Axis", (-theta, N.y))
Bf = A_frame.orientnew("B", "Axis", (phi, A_frame.x))
omega = Bf.ang_vel_in(N)
I_body = inertia(Bf, I_roll, I_pitch, I_yaw)
euler = I_body.dot(Bf.ang_acc_in(N)) + omega.cross(I_body.dot(omega))  # d(H)/dt about the CG


def height(x, y):
    """Height of the body point (x, y) above its design position."""
    return z + dot(x * Bf.x + y * Bf.y, N.z)


spec.output("z", z, "m", "body heave at the CG")
spec.output("theta", theta, "rad", "body pitch")
spec.output("phi", phi, "rad", "body roll")
heave, moments = sp.S.Zero, {theta: sp.S.Zero, phi: sp.S.Zero}
for c, (x, y, k, d_s0, d_t0) in CORNERS.items():
    z_c = height(x, y)
    travel = z_c - wheel[c]
    v = D(travel)
    F = progressive_spring(k, d_s0, n_s, d_s0 - travel) - damper_force(v) + force[c]
    tyre = d_t0 - (wheel[c] - road[c])
    elastic = progressive_spring(k_t, d_t0, n_t, tyre)
    N_t = never_pulling(elastic + c_t * D(tyre), tyre)
    heave += F
    # Newton-Euler: the moment of the vertical force F at the corner, on the partial angular velocities.
    lever = (x * Bf.x + y * Bf.y).cross(F * N.z)
    for q in (theta, phi):
        moments[q] += dot(lever, omega.diff(D(q), N))
    spec.newton(wheel[c], m_u * D(D(wheel[c])), -F + N_t - m_u * g, body=f"wheel {c}")
    spec.output(f"travel_{c}", travel, "m", f"suspension extension at corner {c} from the design position")
    spec.output(f"tyre_{c}", wheel[c] - road[c], "m",
                f"tyre extension at corner {c} from the design position (contact lost past d_t)")
    spec.output(f"tyre_force_{c}", elastic, "N",
                f"elastic tyre force at corner {c} (the contact force less its damping part; zero in the air)")
    spec.road_contact(c, road[c], x, y, track="left" if c.endswith("l") else "right")
    spec.tyre(c, f"tyre_{c}", k_t, c_t)
    spec.suspension(c, f"travel_{c}", k, c_s)
    # Lagrange: the one-sided and piecewise laws enter by virtual work, F d(travel)/dq and N d(tyre)/dq.
    spec.mass(m_u, D(wheel[c]))
    spec.potential(m_u * g * wheel[c])
    for q in (z, theta, phi, wheel[c]):
        spec.generalized_force(q, F * sp.diff(travel, q) - N_t * sp.diff(tyre, q))

spec.newton(z, m_s * D(D(z)), heave - m_s * g, body="body, heave")
for q, label in ((theta, "pitch"), (phi, "roll")):
    spec.newton(q, dot(euler, omega.diff(D(q), N)), moments[q], body=f"body, {label} (Euler's equations)")
spec.kinetic(m_s * D(z) ** 2 / 2 + dot(omega, I_body.dot(omega)) / 2)
spec.potential(m_s * g * z)
spec.output("body_acceleration", D(D(z)), "m/s**2", "body heave acceleration at the CG")
spec.output("seat_acceleration", D(D(height(x_d, y_d))), "m/s**2",
            "vertical acceleration at the driver seat (x_d, y_d)")
spec.measurement_point("body", "body_acceleration")
spec.measurement_point("seat", "seat_acceleration")


@spec.check("design_position_linearizes_to_full_car",
            "at the defaults the car rests at its design position and linearizes to full_car (compression damping)")
def _design_position(context):
    mod, linear = context.generated(), context.generated("full_car")
    rest = float(np.max(np.abs(mod.static_equilibrium())))
    gap = max(float(np.max(np.abs(getattr(mod, f)() - getattr(linear, f)())) / np.max(np.abs(getattr(linear, f)())))
              for f in ("mass_matrix", "damping_matrix", "stiffness_matrix", "input_matrix", "input_rate_matrix"))
    return rest < 1e-12 and gap < 1e-10, f"equilibrium {rest:.1e} from the design position; M, C, K, B0, B1 differ by {gap:.1e}"


@spec.check("tyres_carry_the_weight", "with 20 % more body mass the tyre forces at the new equilibrium sum to the weight")
def _weight(context):
    mod, p = context.generated(), context.defaults
    p["m_s"] *= 1.2
    q = mod.static_equilibrium(**p)
    zero = np.zeros(len(road) + len(force))
    y = mod.outputs(np.concatenate([q, np.zeros_like(q)]), zero, zero, **p)
    carried = sum(y[list(mod.OUTPUTS).index(f"tyre_force_{c}")] for c in CORNERS)
    weight = (p["m_s"] + 4 * p["m_u"]) * p["g"]
    return abs(carried - weight) < 1e-9 * weight, f"tyres {carried:.6f} N, weight {weight:.6f} N, heave {q[0] * 1e3:.3f} mm"


MODEL = spec.build()
