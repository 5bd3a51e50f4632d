"""Bicycle (single-track) model: lateral and yaw motion at constant speed V.

::

            a                 b
     |<-------------->|<------------>|
     [F]=============(CG)===========[R]      x forward, y left, yaw r left-positive
      delta           m, I_z
     F_yf = C_F alpha_f               F_yr = C_R alpha_r

Conventions (Milliken & Milliken, RCVD ch. 5, SAE-like signs): the cornering
stiffnesses C_F, C_R (per axle) are NEGATIVE, the tyre force opposes the slip:
``F_y = C alpha`` with ``alpha_f = beta + a r / V - delta`` and
``alpha_r = beta - b r / V``.  Small angles throughout.

Coordinates are the lateral displacement ``y`` of the CG from a straight
reference line and the heading ``psi``; the handling states follow from them:
``beta = y'/V - psi`` (sideslip) and ``r = psi'`` (yaw rate), so that
``m y'' = m V (beta' + r)`` is the lateral equation of RCVD::

    m V (beta' + r) = F_yf + F_yr + F_y
    I_z r'          = a F_yf - b F_yr + M_z

The Lagrange form gets the same tyre forces through virtual work at the contact
points ``y + a psi`` and ``y - b psi``.  The handling quantities (stability
derivatives, steady state, stability factor) are in :mod:`symveh.handling`.
"""

import math

import sympy as sp

from symveh import ModelSpec, t

#: Reference defaults: REFERENCE case R6 (MDI demo vehicle), 300 N/deg per tyre, two tyres per axle.
AXLE_STIFFNESS = -2 * 300.0 * 180.0 / math.pi

spec = ModelSpec("bicycle", "Bicycle (single-track) handling model: sideslip and yaw at constant speed", __doc__)

m = spec.param("m", 1528.68, "kg", "vehicle mass")
I_z = spec.param("I_z", 6022.36, "kg*m**2", "yaw moment of inertia about the CG")
a = spec.param("a", 1.482, "m", "CG to front axle")
b = spec.param("b", 1.078, "m", "CG to rear axle")
spec.alias("l", a + b, "m", "wheelbase a + b")
C_F = spec.param("C_F", AXLE_STIFFNESS, "N/rad", "front axle cornering stiffness, negative (RCVD)", constraint="negative")
C_R = spec.param("C_R", AXLE_STIFFNESS, "N/rad", "rear axle cornering stiffness, negative (RCVD)", constraint="negative")
V = spec.param("V", 20.0, "m/s", "forward speed, constant")

y = spec.coordinate("y", "m", "lateral displacement of the CG from the straight reference line, left positive")
psi = spec.coordinate("psi", "rad", "heading (yaw angle) from the reference line, left positive")
delta = spec.input("delta", "rad", "road-wheel steer angle, left positive")
F_y = spec.input("F_y", "N", "external side force at the CG, left positive (wind, bank)")
M_z = spec.input("M_z", "N*m", "external yaw moment about the CG, left positive")

beta = y.diff(t) / V - psi
r = psi.diff(t)
alpha_f = beta + a * r / V - delta
alpha_r = beta - b * r / V
F_yf = C_F * alpha_f
F_yr = C_R * alpha_r

spec.output("beta", beta, "rad", "sideslip angle at the CG, left positive")
spec.output("r", r, "rad/s", "yaw rate, left positive")
spec.output("a_y", y.diff(t, 2), "m/s**2", "lateral acceleration at the CG, V (beta' + r)")
spec.output("curvature", r / V, "1/m", "path curvature 1/R = r / V (steady state)")
spec.output("alpha_f", alpha_f, "rad", "front slip angle")
spec.output("alpha_r", alpha_r, "rad", "rear slip angle")
spec.output("F_yf", F_yf, "N", "front axle lateral force")
spec.output("F_yr", F_yr, "N", "rear axle lateral force")

# Roles: a handling model in y and psi at the speed V, two axles, the front one steered.
spec.speed(V)
spec.handling(lateral=y, yaw=psi, side_force=F_y, yaw_moment=M_z)
spec.axle("front", a, C_F, slip_angle="alpha_f", lateral_force="F_yf", steer=delta)
spec.axle("rear", -b, C_R, slip_angle="alpha_r", lateral_force="F_yr")

spec.newton(y, m * y.diff(t, 2), F_yf + F_yr + F_y, body="vehicle, lateral: m V (beta' + r)")
spec.newton(psi, I_z * psi.diff(t, 2), a * F_yf - b * F_yr + M_z, body="vehicle, yaw about the CG")

spec.mass(m, y.diff(t))
spec.kinetic(I_z * psi.diff(t) ** 2 / 2)
# Virtual work: each force times the variation of its point of application.
front, rear = y + a * psi, y - b * psi
for q in (y, psi):
    spec.generalized_force(q, F_yf * sp.diff(front, q) + F_yr * sp.diff(rear, q) + F_y * sp.diff(y, q) + M_z * sp.diff(psi, q))



@spec.check("derivatives_rcvd", "the six derived derivatives equal RCVD's closed forms (REFERENCE conventions)")
def _derivatives(context):
    want = {"Y_beta": C_F + C_R, "Y_r": (a * C_F - b * C_R) / V, "Y_delta": -C_F,
            "N_beta": a * C_F - b * C_R, "N_r": (a**2 * C_F + b**2 * C_R) / V, "N_delta": -a * C_F}
    got = context.handling().derivatives
    bad = [k for k in want if sp.simplify(got[k] - want[k]) != 0]
    return not bad, "all six equal" if not bad else f"differ: {', '.join(bad)}"


@spec.check("stability_factor_forms", "K from (1/R)/delta = (1/l)/(1 + K V^2) equals the weights and derivative forms")
def _stability_factor(context):
    f = context.steady_forms()
    ok = sp.simplify(f.K - f.K_weights) == 0 and sp.simplify(f.K - f.K_derivatives) == 0
    return ok, f"K = {f.K}"


@spec.check("neutral_steer", "with N_beta = 0: r/delta = V/l, beta/delta = b/l + m a V^2/(l^2 C_R), r/F_y = 0")
def _neutral_steer(context):
    g = context.steady_forms().gains
    neutral = {C_R: a * C_F / b}
    l = a + b
    checks = [
        g[("r", "delta")] - V / l,
        g[("beta", "delta")] - (b / l + m * a * V**2 / (l**2 * C_R)),
        g[("r", "F_y")],
    ]
    ok = all(sp.simplify(c.xreplace(neutral)) == 0 for c in checks)
    return ok, "neutral-steer closed forms hold" if ok else "a neutral-steer closed form fails"


@spec.check("steady_vs_transfer_function", "steady r/delta of the (beta, r) reduction equals the DC gain of the pipeline's r/delta")
def _steady_vs_tf(context):
    num, den = context.transfer.get("delta", "r")
    dc = sp.limit(sp.cancel(num.as_expr() / den.as_expr()), sp.Symbol("s"), 0)
    ok = sp.simplify(dc - context.steady_forms().gains[("r", "delta")]) == 0
    return ok, f"DC gain {sp.factor(dc)}"


MODEL = spec.build()
