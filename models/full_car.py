"""Full car, 7-DOF ride model: body heave, pitch and roll, four unsprung masses.

::

         y (left)
         ^        a                 b
         |  fl o----------+----------o rl       corners at (x, y):
         |     |          | CG       |            fl (a, +track/2)   fr (a, -track/2)
         |  fr o----------+----------o rr         rl (-b, +track/2)  rr (-b, -track/2)
         +------------------------------> x (forward)

    body point at (x, y) moves  z + x theta + y phi   (theta nose-up, phi left side up)

    corner i: suspension k_s,i (k_sf front, k_sr rear) and c_s between body and
    unsprung mass m_u; tyre k_t, c_t between unsprung mass and road r_i; an
    active force u_i between body and unsprung mass, pushing them apart; an
    anti-roll bar on each axle (k_arb_f, k_arb_r, rates at the wheels in roll)
    on the travels x_i = z_c,i - z_i of its left and right corners.

    B_i = -k_arb (x_i - x_j) / 2      (bar force at corner i, j the other corner of the axle)
    F_i = -k_s,i x_i - c_s x_i' + u_i + B_i      (force on the body, up)
    m_s z''        = sum F_i
    I_pitch theta''= sum x_i F_i
    I_roll phi''   = sum y_i F_i
    m_u z_i''      = -F_i + k_t (r_i - z_i) + c_t (r_i' - z_i')

Roll stiffness of an axle (symveh.elements.roll_stiffness): (k_s + k_arb) track^2 / 2.
With k_arb_f = k_arb_r = 0 (the defaults) the model is the car without bars.

Reference parameters of REFERENCE model 6 (the track of 3 m is as given there).
The rear road inputs follow the front ones by the wheelbase delay (a + b)/V and
the right track the left one by its own offset; the model keeps all four road
inputs independent (the delay is not rational in s).
"""

import numpy as np
import scipy.linalg
import sympy as sp

from symveh import ModelSpec, t
from symveh.elements.interconnect import anti_roll_bar
from symveh.elements.roll_stiffness import axle_roll_stiffness

spec = ModelSpec("full_car", "Full car 7-DOF ride model: heave, pitch, roll and four wheels", __doc__)

m_s = spec.param("m_s", 1500.0, "kg", "sprung mass (body)")
I_roll = spec.param("I_roll", 460.0, "kg*m**2", "body roll moment of inertia about the CG")
I_pitch = spec.param("I_pitch", 2160.0, "kg*m**2", "body pitch moment of inertia about the CG")
m_u = spec.param("m_u", 59.0, "kg", "unsprung mass per corner")
k_sf = spec.param("k_sf", 35000.0, "N/m", "front suspension spring rate per corner")
k_sr = spec.param("k_sr", 38000.0, "N/m", "rear suspension spring rate per corner")
c_s = spec.param("c_s", 1000.0, "N*s/m", "suspension damping per corner", constraint="nonnegative")
k_t = spec.param("k_t", 190000.0, "N/m", "tyre vertical stiffness per corner")
c_t = spec.param("c_t", 10.0, "N*s/m", "tyre damping per corner", constraint="nonnegative")
a = spec.param("a", 1.4, "m", "CG to front axle")
b = spec.param("b", 1.7, "m", "CG to rear axle")
spec.alias("l", a + b, "m", "wheelbase a + b")
track = spec.param("track", 3.0, "m", "track width (left to right wheel centre)")
x_d = spec.param("x_d", 0.3, "m", "driver seat position ahead of the CG", constraint="real")
y_d = spec.param("y_d", 0.4, "m", "driver seat position left of the CG", constraint="real")
k_arb_f = spec.param("k_arb_f", 0.0, "N/m", "front anti-roll bar rate at the wheels in roll", constraint="nonnegative")
k_arb_r = spec.param("k_arb_r", 0.0, "N/m", "rear anti-roll bar rate at the wheels in roll", constraint="nonnegative")

z = spec.coordinate("z", "m", "body heave at the CG, up from static equilibrium")
theta = spec.coordinate("theta", "rad", "body pitch, positive nose-up")
phi = spec.coordinate("phi", "rad", "body roll, positive when the left side rises")
CORNERS = {"fl": (a, track / 2, k_sf), "fr": (a, -track / 2, k_sf), "rl": (-b, track / 2, k_sr), "rr": (-b, -track / 2, k_sr)}
wheel = {c: spec.coordinate(f"z_{c}", "m", f"unsprung-mass heave at corner {c}, up") for c in CORNERS}
road = {c: spec.input(f"r_{c}", "m", f"road height under corner {c}, up") for c in CORNERS}
force = {c: spec.input(f"u_{c}", "N", f"active force at corner {c} between body and wheel, pushing apart") for c in CORNERS}


def D(expr):
    """Time derivative."""
    return expr.diff(t)


spec.output("z", z, "m", "body heave at the CG")
spec.output("theta", theta, "rad", "body pitch")
spec.output("phi", phi, "rad", "body roll")
#: Suspension travel at each corner, extension positive: the body point minus the wheel.
TRAVEL = {c: z + x * theta + y * phi - wheel[c] for c, (x, y, _) in CORNERS.items()}
BARS = (anti_roll_bar(TRAVEL["fl"], TRAVEL["fr"], k_arb_f, "front anti-roll bar"),
        anti_roll_bar(TRAVEL["rl"], TRAVEL["rr"], k_arb_r, "rear anti-roll bar"))
#: Force of the bars at each corner, pushing body and wheel apart (up on the body).
bar_force = dict(zip(("fl", "fr", "rl", "rr"), BARS[0].forces + BARS[1].forces))
heave, pitch_moment, roll_moment = sp.S.Zero, sp.S.Zero, sp.S.Zero
for c, (x, y, k) in CORNERS.items():
    corner = z + x * theta + y * phi
    F = -k * (corner - wheel[c]) - c_s * (D(corner) - D(wheel[c])) + force[c] + bar_force[c]
    heave, pitch_moment, roll_moment = heave + F, pitch_moment + x * F, roll_moment + y * F
    spec.newton(wheel[c], m_u * D(D(wheel[c])), -F + k_t * (road[c] - wheel[c]) + c_t * (D(road[c]) - D(wheel[c])),
                body=f"wheel {c}")
    spec.output(f"body_{c}", corner, "m", f"body height above corner {c} (where its suspension acts)")
    spec.output(f"travel_{c}", corner - wheel[c], "m", f"suspension travel at corner {c}, extension positive")
    spec.output(f"tyre_{c}", wheel[c] - road[c], "m", f"tyre deflection at corner {c}, extension positive")
    spec.road_contact(c, road[c], x, y, track="left" if c.endswith("l") else "right")
    spec.tyre(c, f"tyre_{c}", k_t, c_t)
    spec.suspension(c, f"travel_{c}", k, c_s)
    # Lagrange: elements, and the virtual work of the active force on both of its ends.
    spec.mass(m_u, D(wheel[c]))
    spec.spring(k, corner - wheel[c])
    spec.spring(k_t, wheel[c] - road[c])
    spec.damper(c_s, D(corner) - D(wheel[c]))
    spec.damper(c_t, D(wheel[c]) - D(road[c]))
    for q in (z, theta, phi, wheel[c]):
        spec.generalized_force(q, force[c] * sp.diff(corner - wheel[c], q))
for bar in BARS:
    bar.add_lagrange(spec)
spec.newton(z, m_s * D(D(z)), heave, body="body, heave")
spec.newton(theta, I_pitch * D(D(theta)), pitch_moment, body="body, pitch about the CG")
spec.newton(phi, I_roll * D(D(phi)), roll_moment, body="body, roll about the CG")
spec.mass(m_s, D(z))
spec.kinetic(I_pitch * D(theta) ** 2 / 2 + I_roll * D(phi) ** 2 / 2)
spec.output("body_acceleration", D(D(z)), "m/s**2", "body heave acceleration at the CG")
spec.output("seat_acceleration", D(D(z + x_d * theta + y_d * phi)), "m/s**2",
            "vertical acceleration at the driver seat (x_d, y_d)")
spec.measurement_point("body", "body_acceleration")
spec.measurement_point("seat", "seat_acceleration")


@spec.check("roll_decouples", "left/right symmetry: roll couples neither to heave nor to pitch, and the roll mode is pure")
def _roll_decouples(context):
    lin = context.linear
    body = [0, 1]
    structural = all(M[i, 2] == 0 and M[2, i] == 0 for M in (lin.M, lin.C, lin.K) for i in body)
    modes = context.modes()
    roll = int(np.argmax(np.abs(modes.mode_shapes[:, 2])))
    leak = float(np.max(np.abs(modes.mode_shapes[roll, :2])))
    return bool(structural and leak < 1e-12), f"structural zeros {structural}; heave/pitch in the roll mode {leak:.1e}"


@spec.check("stiff_tyres_body_modes", "with tyres x 1e4 the body modes approach the half car (2 k per axle) and the roll rate")
def _stiff_tyres(context):
    p = context.defaults
    kf, kr, l1, l2 = 2 * p["k_sf"], 2 * p["k_sr"], p["a"], p["b"]
    M = np.diag([p["m_s"], p["I_pitch"]])
    K = np.array([[kf + kr, kf * l1 - kr * l2], [kf * l1 - kr * l2, kf * l1**2 + kr * l2**2]])
    half = np.sqrt(np.sort(scipy.linalg.eigvalsh(K, M)))
    K_phi = axle_roll_stiffness(p["k_sf"], p["track"], p["k_arb_f"]) + axle_roll_stiffness(p["k_sr"], p["track"],
                                                                                            p["k_arb_r"])
    roll = np.sqrt(K_phi / p["I_roll"])
    want = np.sort(np.append(half, roll))
    got = context.modes({"k_t": p["k_t"] * 1e4}).undamped_wn_rad_s[:3]
    ok = np.allclose(got, want, rtol=1e-3)
    return bool(ok), f"closed form {np.round(want, 4).tolist()} rad/s vs stiff-tyre full car {np.round(got, 4).tolist()}"


#: Bar rates of the roll checks: a front-heavy share, as with a front bar "in play".
ROLL_CHECK_BARS = {"k_arb_f": 30000.0, "k_arb_r": 8000.0}


@spec.check("roll_stiffness_with_bars",
            "the body's roll stiffness with the wheels held is (k_s + k_arb) track^2 / 2 per axle, and with stiff "
            "tyres the roll frequency is sqrt(K_phi / I_roll), with bars")
def _roll_with_bars(context):
    K = context.linear.K
    want = axle_roll_stiffness(k_sf, track, k_arb_f) + axle_roll_stiffness(k_sr, track, k_arb_r)
    symbolic = sp.simplify(K[2, 2] - want) == 0 and all(K[2, i] == 0 for i in (0, 1))
    p = {**context.defaults, **ROLL_CHECK_BARS}
    K_phi = float(want.xreplace({sym: p[sym.name] for sym in want.free_symbols}))
    closed = np.sqrt(K_phi / p["I_roll"])
    modes = context.modes({**ROLL_CHECK_BARS, "k_t": p["k_t"] * 1e4})
    roll = int(np.argmax(np.abs(modes.mode_shapes[:, 2])))
    got = float(modes.undamped_wn_rad_s[roll])
    ok = symbolic and abs(got / closed - 1) < 1e-3
    return bool(ok), (f"K[phi, phi] = sum of (k_s + k_arb) track^2/2 symbolically: {symbolic}; roll frequency with "
                      f"bars {ROLL_CHECK_BARS} and stiff tyres {got:.4f} rad/s vs sqrt(K_phi/I_roll) {closed:.4f}")


MODEL = spec.build()
