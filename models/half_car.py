"""Half car in heave and pitch (2 DOF), front and rear springs straight to the road.

::

              a              b
      |<------------>|<---------->|
      +-------------[CG]----------+   z (heave, up), theta (pitch, nose-up)
      |      m, J_y                |
      +----------------------------+
        |     |             |     |
       k_f   c_f           k_r   c_r
        |     |             |     |
    ~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~
       y_f (front road)    y_r (rear road)

    front contact point: z + a theta      rear contact point: z - b theta

    m z''         = -k_f (z + a theta - y_f) - c_f (z' + a theta' - y_f')
                    - k_r (z - b theta - y_r) - c_r (z' - b theta' - y_r')
    J_y theta''   = -a [k_f (z + a theta - y_f) + c_f (z' + a theta' - y_f')]
                    + b [k_r (z - b theta - y_r) + c_r (z' - b theta' - y_r')]

On a straight road y_r(t) = y_f(t - l/V), l = a + b; the model keeps the two
road inputs independent (the wheelbase delay is not rational in s).

Bounce and pitch (Gillespie): alpha = (k_f + k_r)/m, beta = (k_r b - k_f a)/m,
gamma = (k_f a^2 + k_r b^2)/J_y;  w^2 = (alpha + gamma)/2 -/+ sqrt((alpha - gamma)^2/4 + beta^2 m/J_y),
the roots of det(K - w^2 M) = 0.  Amplitude ratio Z/Theta = -beta/(w^2 - alpha) with
theta nose-up (Gillespie's own sign convention for pitch gives +beta/(w^2 - alpha)).

Front/rear contact coordinates z_f = z + a theta, z_r = z - b theta, i.e.
[z, theta] = T [z_f, z_r] with T = [[b, a], [1, -1]] / l; in them the mass matrix is
T^T M T (coupled unless J_y = m a b) and the stiffness and damping are diagonal: a
pair of coupled quarter cars.
"""

import numpy as np
import scipy.linalg
import sympy as sp

from symveh import ModelSpec, s, t

spec = ModelSpec("half_car", "Half car in heave and pitch on front and rear road inputs", __doc__)

m = spec.param("m", 2000.0, "kg", "body mass")
J_y = spec.param("J_y", 2500.0, "kg*m**2", "body pitch moment of inertia about the CG")
k_f = spec.param("k_f", 30000.0, "N/m", "front spring rate (both front wheels, to the road)")
k_r = spec.param("k_r", 30000.0, "N/m", "rear spring rate (both rear wheels, to the road)")
c_f = spec.param("c_f", 3000.0, "N*s/m", "front damping coefficient", constraint="nonnegative")
c_r = spec.param("c_r", 3000.0, "N*s/m", "rear damping coefficient", constraint="nonnegative")
a = spec.param("a", 1.5, "m", "CG to front axle")
b = spec.param("b", 1.0, "m", "CG to rear axle")
spec.alias("l", a + b, "m", "wheelbase a + b")

z = spec.coordinate("z", "m", "body heave at the CG, up from static equilibrium")
theta = spec.coordinate("theta", "rad", "body pitch, positive nose-up")
y_f = spec.input("y_f", "m", "road height under the front axle, up")
y_r = spec.input("y_r", "m", "road height under the rear axle, up (y_f delayed by l/V on a straight road)")

spec.output("z", z, "m", "body heave at the CG, up")
spec.output("theta", theta, "rad", "body pitch, nose-up")
spec.output("front_deflection", z + a * theta - y_f, "m", "front suspension deflection z + a theta - y_f, extension positive")
spec.output("rear_deflection", z - b * theta - y_r, "m", "rear suspension deflection z - b theta - y_r, extension positive")
spec.output("z_front", z + a * theta, "m", "body height over the front axle, up")
spec.output("z_rear", z - b * theta, "m", "body height over the rear axle, up")

# Roles: the road contacts at the axles (the rear one l/V behind), and the springs to the road
# as suspension units. No body acceleration: with dampers to the road it would need y'.
spec.road_contact("front", y_f, x=a)
spec.road_contact("rear", y_r, x=-b)
spec.suspension("front", "front_deflection", k_f, c_f)
spec.suspension("rear", "rear_deflection", k_r, c_r)

# Newton: the spring and damper forces on the body, up, at each axle.
F_f = -k_f * (z + a * theta - y_f) - c_f * (z.diff(t) + a * theta.diff(t) - y_f.diff(t))
F_r = -k_r * (z - b * theta - y_r) - c_r * (z.diff(t) - b * theta.diff(t) - y_r.diff(t))
spec.newton(z, m * z.diff(t, 2), F_f + F_r, body="body, heave")
spec.newton(theta, J_y * theta.diff(t, 2), a * F_f - b * F_r, body="body, pitch about the CG")

# Lagrange: from the elements.
spec.mass(m, z.diff(t))
spec.mass(J_y, theta.diff(t))  # rotational: J_y theta'^2 / 2
spec.spring(k_f, z + a * theta - y_f)
spec.spring(k_r, z - b * theta - y_r)
spec.damper(c_f, z.diff(t) + a * theta.diff(t) - y_f.diff(t))
spec.damper(c_r, z.diff(t) - b * theta.diff(t) - y_r.diff(t))

#: [z, theta] = T [z_f, z_r]: the inverse of z_f = z + a theta, z_r = z - b theta.
S_CONTACT = sp.Matrix([[1, a], [1, -b]])
T_CONTACT = S_CONTACT.inv().applyfunc(sp.simplify)

lam = sp.Symbol("lam")  # w^2


def _gillespie(p):
    """Gillespie's bounce/pitch w^2 (ascending) and Z/Theta ratios (theta nose-up) at values p."""
    alpha = (p["k_f"] + p["k_r"]) / p["m"]
    beta = (p["k_r"] * p["b"] - p["k_f"] * p["a"]) / p["m"]
    gamma = (p["k_f"] * p["a"] ** 2 + p["k_r"] * p["b"] ** 2) / p["J_y"]
    root = np.sqrt((alpha - gamma) ** 2 / 4 + beta**2 * p["m"] / p["J_y"])
    w2 = np.array([(alpha + gamma) / 2 - root, (alpha + gamma) / 2 + root])
    return w2, -beta / (w2 - alpha)


@spec.check("bounce_pitch_frequencies",
            "Gillespie's closed-form roots of det(K - w^2 M) = 0 and Z/Theta ratios against the derived modes")
def _bounce_pitch(context):
    lin = context.linear
    # Symbolic: Gillespie's two w^2 have the sum and product of the roots of det(K - lam M).
    alpha, beta, gamma = (k_f + k_r) / m, (k_r * b - k_f * a) / m, (k_f * a**2 + k_r * b**2) / J_y
    char = sp.Poly((lin.K - lam * lin.M).det(), lam)
    c2, c1, c0 = char.all_coeffs()
    disc = (alpha - gamma) ** 2 / 4 + beta**2 * m / J_y
    ok_sum = sp.simplify(-c1 / c2 - (alpha + gamma)) == 0
    ok_prod = sp.simplify(c0 / c2 - ((alpha + gamma) ** 2 / 4 - disc)) == 0
    # Numeric, at the defaults: frequencies and shapes from numeric.modes.
    p = context.defaults
    w2, ratio = _gillespie(p)
    modes = context.modes()
    got_wn = modes.undamped_wn_rad_s
    got_ratio = modes.mode_shapes[:, 0] / modes.mode_shapes[:, 1]
    ok_wn = np.allclose(got_wn, np.sqrt(w2), rtol=1e-9)
    ok_ratio = np.allclose(got_ratio, ratio, rtol=1e-9)
    ok = ok_sum and ok_prod and ok_wn and ok_ratio
    return bool(ok), (
        f"sum/product of roots symbolic: {ok_sum}/{ok_prod}; closed form {np.sqrt(w2).round(5).tolist()} rad/s "
        f"vs derived {np.round(got_wn, 5).tolist()}; Z/Theta {np.round(ratio, 4).tolist()} vs {np.round(got_ratio, 4).tolist()}"
    )


@spec.check("contact_coordinates",
            "front/rear contact coordinates: T^T M T, T^T K T give the same frequencies and mode shapes T^-1 v")
def _contact_coordinates(context):
    lin = context.linear
    T = T_CONTACT
    Mc = (T.T * lin.M * T).applyfunc(sp.simplify)
    Kc = (T.T * lin.K * T).applyfunc(sp.simplify)
    Cc = (T.T * lin.C * T).applyfunc(sp.simplify)
    # Springs and dampers go straight to the road: diagonal in contact coordinates.
    ok_diag = Kc == sp.diag(k_f, k_r) and Cc == sp.diag(c_f, c_r)
    # det(K' - lam M') = det(T)^2 det(K - lam M) identically in lam: the same frequencies.
    ok_det = sp.simplify((Kc - lam * Mc).det() - T.det() ** 2 * (lin.K - lam * lin.M).det()) == 0
    # Numeric at the defaults.
    p = context.defaults
    subs = {sym: p[sym.name] for sym in (m, J_y, k_f, k_r, c_f, c_r, a, b)}
    Mn, Kn = (np.array(X.xreplace(subs), dtype=float) for X in (Mc, Kc))
    lam_c, vec_c = scipy.linalg.eig(Kn, Mn)
    order = np.argsort(lam_c.real)
    wn_c = np.sqrt(lam_c.real[order])
    modes = context.modes()
    ok_wn = np.allclose(wn_c, modes.undamped_wn_rad_s, rtol=1e-9)
    # Mode shape in contact coordinates = T^-1 (heave/pitch shape), up to scale.
    S = np.array(S_CONTACT.xreplace(subs), dtype=float)
    worst = 0.0
    for shape, vc in zip(modes.mode_shapes, vec_c[:, order].real.T):
        mapped = S @ shape
        mapped /= mapped[np.argmax(np.abs(mapped))]
        vc = vc / vc[np.argmax(np.abs(vc))]
        worst = max(worst, float(np.max(np.abs(mapped - vc))))
    ok_shapes = worst < 1e-9
    ok = ok_diag and ok_det and ok_wn and ok_shapes
    return bool(ok), (
        f"K', C' diagonal: {ok_diag}; det identity: {ok_det}; contact-coordinate frequencies "
        f"{wn_c.round(5).tolist()} rad/s vs {np.round(modes.undamped_wn_rad_s, 5).tolist()}; "
        f"mode shapes T^-1 v vs eig(K', M'): largest difference {worst:.1e}"
    )


@spec.check("static_gains", "heave and pitch per unit road: Z/y_f = b/l, Theta/y_f = 1/l, Z/y_r = a/l, Theta/y_r = -1/l")
def _static_gains(context):
    tf = context.transfer
    l_ = a + b
    want = {("y_f", "z"): b / l_, ("y_f", "theta"): 1 / l_, ("y_r", "z"): a / l_, ("y_r", "theta"): -1 / l_}
    bad = []
    for (u, y), gain in want.items():
        num, den = tf.get(u, y)
        got = sp.cancel(num.as_expr().subs(s, 0) / den.as_expr().subs(s, 0))
        if sp.simplify(got - gain) != 0:
            bad.append(f"{y}/{u}(0) = {got}, expected {gain}")
    return not bad, "; ".join(bad) or "all four static gains equal the lever rule"


MODEL = spec.build()
