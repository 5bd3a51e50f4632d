"""Heave and pitch of the bicycle model: the body on a front and a rear spring, with a front-rear interconnection.

::

              a              b
      |<------------>|<---------->|
      +-------------[CG]----------+   z (heave, up), theta (pitch, nose-up)
      |      m, I_y                |
      +----------------------------+
        |   |    \\_______/    |   |    front-rear interconnection:
       k_f c_f   k_ic_sum     k_r c_r   k_ic_sum against x_f + x_r (heave),
        |   |    k_ic_diff     |   |    k_ic_diff against x_f - x_r (pitch)
    ~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~
       y_f (front road)    y_r (rear road)

    deflections x_f = z + a theta - y_f,  x_r = z - b theta - y_r (extension positive)
    interconnection forces (up on the body, symveh.elements.interconnect):
    I_f = -(k_ic_sum (x_f + x_r) + k_ic_diff (x_f - x_r)) / 2
    I_r = -(k_ic_sum (x_f + x_r) - k_ic_diff (x_f - x_r)) / 2
    F_f = -k_f x_f - c_f x_f' + I_f,   F_r = -k_r x_r - c_r x_r' + I_r
    m z''       = F_f + F_r
    I_y theta'' = a F_f - b F_r

The race-car notes extend the bicycle model to the vertical plane: the body in
heave and pitch on one spring per axle (both wheels of an axle lumped, tyres
rigid).  Its stiffness about the CG is

    K_zz = k_f + k_r + 2 k_ic_sum
    K_zt = a k_f - b k_r + k_ic_sum (a - b)
    K_tt = a^2 k_f + b^2 k_r + k_ic_sum (a - b)^2 / 2 + k_ic_diff l^2 / 2,   l = a + b

and the two frequencies are the roots of det(K - w^2 M) = 0,
w^2 = (w_z^2 + w_t^2)/2 -/+ sqrt((w_z^2 - w_t^2)^2/4 + K_zt^2/(m I_y)) with
w_z^2 = K_zz/m, w_t^2 = K_tt/I_y.  When K_zt = 0 (without the interconnection:
k_f a = k_r b; the notes' ideal case is equal rates about a central CG, the
defaults here) the modes are pure heave at w_z and pure pitch at w_t, "of the
same order but not identical".  Otherwise each mode moves both: its node, the
body point that stays still, lies at x = -Z/Theta ahead of the CG, and the two
nodes satisfy x_1 x_2 = -I_y/m = -r_y^2 (the modes are orthogonal in M).  The
mode with its node beyond the radius of gyration r_y is a "pitchy heave", the
other, its node within r_y, a "heavy pitch".

The interconnection is the original Mini's Hydrolastic idea: a displacer at
each end of a side sharing a fluid volume sets the heave and pitch stiffnesses
apart, as an anti-roll bar sets roll apart from heave.  With a = b the sum rate
acts in heave alone and the difference rate in pitch alone.
"""

import numpy as np
import sympy as sp

from symveh import ModelSpec, t
from symveh.elements.interconnect import front_rear_interconnection

spec = ModelSpec("heave_pitch", "Heave and pitch of the bicycle model, with a front-rear interconnection", __doc__)

m = spec.param("m", 2000.0, "kg", "body mass")
I_y = spec.param("I_y", 2500.0, "kg*m**2", "body pitch moment of inertia about the CG")
a = spec.param("a", 1.25, "m", "CG to front axle")
b = spec.param("b", 1.25, "m", "CG to rear axle")
spec.alias("l", a + b, "m", "wheelbase a + b")
k_f = spec.param("k_f", 30000.0, "N/m", "front spring rate (both front wheels, to the road)")
k_r = spec.param("k_r", 30000.0, "N/m", "rear spring rate (both rear wheels, to the road)")
c_f = spec.param("c_f", 2000.0, "N*s/m", "front damping coefficient", constraint="nonnegative")
c_r = spec.param("c_r", 2000.0, "N*s/m", "rear damping coefficient", constraint="nonnegative")
k_ic_sum = spec.param("k_ic_sum", 0.0, "N/m", "interconnection rate at the wheels against x_f + x_r (heave)",
                      constraint="nonnegative")
k_ic_diff = spec.param("k_ic_diff", 0.0, "N/m", "interconnection rate at the wheels against x_f - x_r (pitch)",
                       constraint="nonnegative")

z = spec.coordinate("z", "m", "body heave at the CG, up from static equilibrium")
theta = spec.coordinate("theta", "rad", "body pitch, positive nose-up")
y_f = spec.input("y_f", "m", "road height under the front axle, up")
y_r = spec.input("y_r", "m", "road height under the rear axle, up (y_f delayed by l/V on a straight road)")

x_f = z + a * theta - y_f
x_r = z - b * theta - y_r
spec.output("z", z, "m", "body heave at the CG, up")
spec.output("theta", theta, "rad", "body pitch, nose-up")
spec.output("front_deflection", x_f, "m", "front deflection z + a theta - y_f, extension positive")
spec.output("rear_deflection", x_r, "m", "rear deflection z - b theta - y_r, extension positive")

spec.road_contact("front", y_f, x=a)
spec.road_contact("rear", y_r, x=-b)
spec.suspension("front", "front_deflection", k_f, c_f)
spec.suspension("rear", "rear_deflection", k_r, c_r)

LINK = front_rear_interconnection(x_f, x_r, k_ic_sum, k_ic_diff, name="front-rear interconnection")
I_f, I_r = LINK.forces

# Newton: spring, damper and interconnection forces on the body, up, at each axle.
F_f = -k_f * x_f - c_f * x_f.diff(t) + I_f
F_r = -k_r * x_r - c_r * x_r.diff(t) + I_r
spec.newton(z, m * z.diff(t, 2), F_f + F_r, body="body, heave")
spec.newton(theta, I_y * theta.diff(t, 2), a * F_f - b * F_r, body="body, pitch about the CG")

# Lagrange: from the elements.
spec.mass(m, z.diff(t))
spec.mass(I_y, theta.diff(t))  # rotational: I_y theta'^2 / 2
spec.spring(k_f, x_f)
spec.spring(k_r, x_r)
spec.damper(c_f, x_f.diff(t))
spec.damper(c_r, x_r.diff(t))
LINK.add_lagrange(spec)

l_ = a + b
#: The body's stiffness about the CG in [z, theta], from the notes' lever arms.
K_BODY = sp.Matrix([
    [k_f + k_r + 2 * k_ic_sum, a * k_f - b * k_r + k_ic_sum * (a - b)],
    [a * k_f - b * k_r + k_ic_sum * (a - b), a**2 * k_f + b**2 * k_r + k_ic_sum * (a - b) ** 2 / 2 + k_ic_diff * l_**2 / 2],
])

#: Parameter sets of the checks beyond the defaults: a coupled car, the interconnection on it, and a
#: car with k_f a = k_r b (uncoupled although front and rear differ).
CHECK_SETS = (
    {"a": 1.1, "b": 1.5, "k_f": 28000.0, "k_r": 34000.0},
    {"a": 1.1, "b": 1.5, "k_f": 28000.0, "k_r": 34000.0, "k_ic_sum": 9000.0, "k_ic_diff": 6000.0},
    {"a": 1.5, "b": 1.0, "k_f": 20000.0, "k_r": 30000.0},
)


def _closed_form(p):
    """Heave/pitch frequencies w (ascending), node positions and uncoupled w_z, w_t at values p."""
    subs = {sym: p[sym.name] for sym in K_BODY.free_symbols}
    K = np.array(K_BODY.xreplace(subs), dtype=float)
    wz2, wt2, kzt2 = K[0, 0] / p["m"], K[1, 1] / p["I_y"], K[0, 1] ** 2 / (p["m"] * p["I_y"])
    root = np.sqrt((wz2 - wt2) ** 2 / 4 + kzt2)
    w2 = np.array([(wz2 + wt2) / 2 - root, (wz2 + wt2) / 2 + root])
    # (K - w^2 M) [Z, Theta] = 0, first row: (K_zz - w^2 m) Z + K_zt Theta = 0, node x = -Z/Theta.
    nodes = K[0, 1] / (K[0, 0] - w2 * p["m"]) if K[0, 1] != 0 else np.array([np.inf, 0.0])
    return np.sqrt(w2), nodes, np.sqrt([wz2, wt2])


@spec.check("heave_pitch_stiffness", "K equals the notes' heave, coupling and pitch stiffnesses with the interconnection")
def _stiffness(context):
    diff = (context.linear.K - K_BODY).applyfunc(sp.simplify)
    ok = diff == sp.zeros(2, 2)
    return bool(ok), "K_zz, K_zt, K_tt as closed forms" if ok else f"K minus the closed form: {diff.tolist()}"


@spec.check("heave_pitch_frequencies",
            "the roots of det(K - w^2 M) = 0 against the derived modes, with and without the interconnection")
def _frequencies(context):
    worst, parts = 0.0, []
    for extra in ({}, *CHECK_SETS):
        p = {**context.defaults, **extra}
        want = _closed_form(p)[0]
        got = context.modes(extra).undamped_wn_rad_s
        worst = max(worst, float(np.max(np.abs(got / want - 1))))
        parts.append(f"{np.round(want, 4).tolist()}")
    return worst < 1e-9, f"closed forms {'; '.join(parts)} rad/s; largest relative difference {worst:.1e}"


@spec.check("pure_or_pitchy_heave",
            "K_zt = 0 gives pure heave and pure pitch; otherwise a pitchy heave (node beyond r_y) and a heavy pitch "
            "(node within r_y), nodes x_1 x_2 = -I_y/m")
def _shapes(context):
    notes = []
    ok = True
    for extra in ({}, *CHECK_SETS):
        p = {**context.defaults, **extra}
        _, want_nodes, _ = _closed_form(p)
        shapes = context.modes(extra).mode_shapes  # rows: modes (ascending), columns [z, theta]
        r_y = np.sqrt(p["I_y"] / p["m"])
        coupling = float(K_BODY[0, 1].xreplace({sym: p[sym.name] for sym in K_BODY[0, 1].free_symbols}))
        if abs(coupling) < 1e-9 * p["k_f"]:
            pure = {int(np.argmax(np.abs(v))) for v in shapes} == {0, 1} and np.min(np.abs(shapes)) < 1e-9
            ok &= bool(pure)
            notes.append(f"K_zt = 0: pure heave and pure pitch {pure}")
            continue
        nodes = -shapes[:, 0] / shapes[:, 1]
        kinds = ["pitchy heave" if abs(x) > r_y else "heavy pitch" for x in nodes]
        ok &= bool(np.allclose(nodes, want_nodes, rtol=1e-8) and sorted(kinds) == ["heavy pitch", "pitchy heave"]
                   and np.isclose(nodes[0] * nodes[1], -r_y**2, rtol=1e-8))
        notes.append(f"nodes {np.round(nodes, 3).tolist()} m ({', '.join(kinds)}), r_y {r_y:.3f} m")
    return ok, "; ".join(notes)


MODEL = spec.build()
