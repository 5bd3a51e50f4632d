"""Four-wheel handling model: sideslip, yaw and roll on four Fiala tyres with load transfer.

::

        track_f          a                 b          track_r
     [FL]----[FR]<-------------->(CG)<------------>[RL]----[RR]
       delta                    m, I_z, I_x, h_roll

The body (mass ``m``, all of it sprung) moves at the constant forward speed
``V``; its coordinates are the lateral displacement ``y`` of the roll axis,
the heading ``psi`` (as in the bicycle model, ``beta = y'/V - psi``,
``r = psi'``) and the roll angle ``phi`` about the roll axis through the
front and rear roll centres (left side up positive; small angles).  The CG
lies ``h' = h_roll`` above the roll axis (:mod:`symveh.elements.load_transfer`;
the CG height is ``h = h_rf + (h_rr - h_rf) a / l + h'``).  Roll is driven
quasi-statically by the centripetal inertia force ``m V r`` acting ``h'`` above
the axis (the lateral and roll inertias are not coupled: the lateral
acceleration is that of the roll axis)::

    m V (beta' + r) = F_yf + F_yr + F_y
    I_z r'          = a F_yf - b F_yr + M_z
    I_x phi''       = m h' V r - (K_phi - m g h') phi - c_phi phi'

with ``I_x`` the roll inertia about the roll axis.

The tyres are Fiala tyres (:class:`symveh.elements.tyres.FialaTyre`, the
TYR902 formulas with ``R2`` unused: aligning moments are not applied to the
body) at the four corners; both wheels of an axle share its slip angle
(small angles, the track's effect on the wheel speeds neglected)::

    alpha_f = beta + a r / V - delta - eps_f phi,   alpha_r = beta - b r / V - eps_r phi

with roll steer ``eps_f``, ``eps_r`` (road-wheel steer per roll angle, left
positive).  Each wheel's load (:class:`~symveh.elements.load_transfer.FourWheelGeometry`)
takes the lateral transfer through the roll centres from the centripetal
acceleration ``a_y = V r`` and through the springs from the roll angle ``phi``,
the front share ``roll_share_f`` of the total roll stiffness ``K_phi``, the
longitudinal transfer of a steady longitudinal acceleration ``a_x`` and the
downforce ``q_aero V^2`` at the CG (shared by the axles like the weight).  At straight running all slips vanish, a
Fiala tyre's slope there is ``-CALPHA`` at any load, so the linearization is
that of linear tyres: the bicycle model with ``C_F = -2 CALPHA_f`` and
``C_R = -2 CALPHA_r`` in sideslip and yaw (a check below), with the roll mode
beside it.

Defaults: REFERENCE R6 (the MDI demo vehicle: m, I_z, a, b) and the tyres of
the sample property file ``symveh/data/fiala_r10.tir`` (R10: CALPHA 800 N/deg,
UMAX 1.0, UMIN 0.9).  CG height, tracks, roll centres, roll stiffness and its
share, roll inertia and damping are not given by R6; the defaults are typical
values for a car of that size (CG height 0.55 m: ``h_roll`` 0.4711 m over the
roll axis at 0.0789 m).
"""

import math

import sympy as sp

from symveh import ModelSpec, t
from symveh.elements.load_transfer import GRAVITY, FourWheelGeometry
from symveh.elements.tyres import FialaTyre

#: The sample property file's CALPHA (800 N/deg) in N/rad.
CALPHA_R10 = 800.0 * 180.0 / math.pi

spec = ModelSpec("four_wheel", "Four-wheel handling model: sideslip, yaw and roll on Fiala tyres with load transfer",
                 __doc__)

m = spec.param("m", 1528.68, "kg", "vehicle mass (all sprung)")
I_z = spec.param("I_z", 6022.36, "kg*m**2", "yaw moment of inertia about the CG")
I_x = spec.param("I_x", 600.0, "kg*m**2", "roll moment of inertia about the CG")
a = spec.param("a", 1.482, "m", "CG to front axle")
b = spec.param("b", 1.078, "m", "CG to rear axle")
spec.alias("l", a + b, "m", "wheelbase a + b")
track_f = spec.param("track_f", 1.52, "m", "front track width")
track_r = spec.param("track_r", 1.52, "m", "rear track width")
h_rf = spec.param("h_rf", 0.05, "m", "front roll-centre height", constraint="real")
h_rr = spec.param("h_rr", 0.10, "m", "rear roll-centre height", constraint="real")
h_roll = spec.param("h_roll", 0.4711, "m", "CG height above the roll axis h' (CG height h_ra + h')",
                    constraint="real")
K_phi = spec.param("K_phi", 90000.0, "N*m/rad", "total roll stiffness (springs and anti-roll bars)")
roll_share_f = spec.param("roll_share_f", 0.6, "1", "front share of the roll stiffness, 0..1", constraint="nonnegative")
c_phi = spec.param("c_phi", 6000.0, "N*m*s/rad", "roll damping", constraint="nonnegative")
eps_f = spec.param("eps_f", 0.0, "1", "front roll steer, road-wheel steer per roll angle, left positive",
                   constraint="real")
eps_r = spec.param("eps_r", 0.0, "1", "rear roll steer, road-wheel steer per roll angle, left positive",
                   constraint="real")
a_x = spec.param("a_x", 0.0, "m/s**2", "steady longitudinal acceleration (braking negative)", constraint="real")
q_aero = spec.param("q_aero", 0.0, "N*s**2/m**2", "downforce per speed squared, acting at the CG",
                    constraint="nonnegative")
CALPHA_f = spec.param("CALPHA_f", CALPHA_R10, "N/rad", "front Fiala lateral stiffness per tyre (CALPHA), positive")
CALPHA_r = spec.param("CALPHA_r", CALPHA_R10, "N/rad", "rear Fiala lateral stiffness per tyre (CALPHA), positive")
UMAX_f = spec.param("UMAX_f", 1.0, "1", "front friction coefficient at zero slip")
UMIN_f = spec.param("UMIN_f", 0.9, "1", "front friction coefficient at full slip")
UMAX_r = spec.param("UMAX_r", 1.0, "1", "rear friction coefficient at zero slip")
UMIN_r = spec.param("UMIN_r", 0.9, "1", "rear friction coefficient at full slip")
V = spec.param("V", 20.0, "m/s", "forward speed, constant")

y = spec.coordinate("y", "m", "lateral displacement of the roll axis under the CG, left positive")
psi = spec.coordinate("psi", "rad", "heading from the reference line, left positive")
phi = spec.coordinate("phi", "rad", "roll angle about the roll axis, left side up positive")
delta = spec.input("delta", "rad", "road-wheel steer angle of the front wheels, left positive")
F_y = spec.input("F_y", "N", "external side force at the CG, left positive")
M_z = spec.input("M_z", "N*m", "external yaw moment about the CG, left positive")

geometry = FourWheelGeometry(m, a, b, h_roll, track_f, track_r, h_rf, h_rr, K_phi, roll_share_f)
h_arm = geometry.roll_arm
beta = y.diff(t) / V - psi
r = psi.diff(t)
alpha_f = beta + a * r / V - delta - eps_f * phi
alpha_r = beta - b * r / V - eps_r * phi
loads = geometry.wheel_loads(V * r, phi, a_x, q_aero * V**2 * b / (a + b), q_aero * V**2 * a / (a + b))
front_tyre, rear_tyre = FialaTyre(CALPHA_f, UMAX_f, UMIN_f), FialaTyre(CALPHA_r, UMAX_r, UMIN_r)
forces = {w: (front_tyre if w[0] == "f" else rear_tyre).lateral_force(alpha_f if w[0] == "f" else alpha_r, loads[w])
          for w in loads}
F_yf = forces["fl"] + forces["fr"]
F_yr = forces["rl"] + forces["rr"]

spec.output("beta", beta, "rad", "sideslip angle at the CG, left positive")
spec.output("r", r, "rad/s", "yaw rate, left positive")
spec.output("phi_out", phi, "rad", "roll angle, left side up positive")
spec.output("a_y", y.diff(t, 2), "m/s**2", "lateral acceleration, V (beta' + r)")
spec.output("alpha_f", alpha_f, "rad", "front slip angle")
spec.output("alpha_r", alpha_r, "rad", "rear slip angle")
spec.output("F_yf", F_yf, "N", "front axle lateral force")
spec.output("F_yr", F_yr, "N", "rear axle lateral force")
for wheel, load in loads.items():
    spec.output(f"Fz_{wheel}", load, "N", f"wheel load {wheel} (quasi-static)")

spec.speed(V)
spec.handling(lateral=y, yaw=psi, side_force=F_y, yaw_moment=M_z)
spec.axle("front", a, CALPHA_f, slip_angle="alpha_f", lateral_force="F_yf", steer=delta)
spec.axle("rear", -b, CALPHA_r, slip_angle="alpha_r", lateral_force="F_yr")

roll_rate_stiffness = K_phi - m * GRAVITY * h_arm  # the springs less the CG's gravity moment in roll
roll_moment = m * h_arm * V * r  # the centripetal inertia force m V r acting h' above the roll axis
spec.newton(y, m * y.diff(t, 2), F_yf + F_yr + F_y, body="vehicle, lateral: m V (beta' + r)")
spec.newton(psi, I_z * psi.diff(t, 2), a * F_yf - b * F_yr + M_z, body="vehicle, yaw about the CG")
spec.newton(phi, I_x * phi.diff(t, 2), roll_moment - roll_rate_stiffness * phi - c_phi * phi.diff(t),
            body="body, roll about the roll axis")

spec.mass(m, y.diff(t))
spec.kinetic(I_z * psi.diff(t) ** 2 / 2 + I_x * phi.diff(t) ** 2 / 2)
spec.potential(roll_rate_stiffness * phi**2 / 2)
spec.dissipation(c_phi * phi.diff(t) ** 2 / 2)
# Virtual work: the tyres act at the contact points y + x psi (they do not roll with the body); the roll
# moment of the centripetal force acts on phi.
front, rear = y + a * psi, y - b * psi
for q in (y, psi, phi):
    spec.generalized_force(q, F_yf * sp.diff(front, q) + F_yr * sp.diff(rear, q) + roll_moment * sp.diff(phi, q)
                           + F_y * sp.diff(y, q) + M_z * sp.diff(psi, q))


@spec.check("bicycle_derivatives", "the linearization at straight running has the bicycle model's six derivatives "
            "with C_F = -2 CALPHA_f, C_R = -2 CALPHA_r (RCVD closed forms)")
def _bicycle(context):
    lin = context.linear
    C_F, C_R = -2 * CALPHA_f, -2 * CALPHA_r
    # The forcing of row i is -C q' - K q + B0 u, and beta = y'/V - psi: read the derivatives off it.
    got = {"Y_beta": lin.K[0, 1], "Y_r": -lin.C[0, 1], "Y_delta": lin.B0[0, 0],
           "N_beta": lin.K[1, 1], "N_r": -lin.C[1, 1], "N_delta": lin.B0[1, 0]}
    want = {"Y_beta": C_F + C_R, "Y_r": (a * C_F - b * C_R) / V, "Y_delta": -C_F,
            "N_beta": a * C_F - b * C_R, "N_r": (a**2 * C_F + b**2 * C_R) / V, "N_delta": -a * C_F}
    bad = [k for k in want if sp.simplify(got[k] - want[k]) != 0]
    return not bad, "all six equal the bicycle's" if not bad else f"differ: {', '.join(bad)}"


MODEL = spec.build()
