"""Single spring-mass-damper driven by a force.

::

        F(t)
         |
     +---v---+   x (up, from static equilibrium)
     |   m   |
     +-------+
      |     |
      k     c
      |     |
    /////////////

    m x'' + c x' + k x = F(t)
"""

import numpy as np
import sympy as sp

from symveh import ModelSpec, t

spec = ModelSpec("smd", "Single spring-mass-damper driven by a force", __doc__)

m = spec.param("m", 1.0, "kg", "mass")
c = spec.param("c", 4.0, "N*s/m", "viscous damping coefficient", constraint="nonnegative")
k = spec.param("k", 400.0, "N/m", "spring rate")

x = spec.coordinate("x", "m", "displacement of the mass, up from static equilibrium")
F = spec.input("F", "N", "force applied to the mass, positive up")

spec.output("x", x, "m", "displacement of the mass, up from static equilibrium")
spec.output("velocity", x.diff(t), "m/s", "velocity of the mass, positive up")
spec.output("acceleration", x.diff(t, 2), "m/s**2", "acceleration of the mass, positive up")

spec.newton(x, m * x.diff(t, 2), F - k * x - c * x.diff(t), body="mass")

spec.mass(m, x.diff(t))
spec.spring(k, x)
spec.damper(c, x.diff(t))
spec.generalized_force(x, F)


@spec.check("omega_n_zeta", "natural frequency sqrt(k/m) and damping ratio c/(2 sqrt(k m)) against the modes")
def _omega_n_zeta(context):
    p = context.defaults
    wn = np.sqrt(p["k"] / p["m"])
    zeta = p["c"] / (2 * np.sqrt(p["k"] * p["m"]))
    modes = context.modes()
    ok = np.isclose(modes.undamped_wn_rad_s[0], wn, rtol=1e-9) and np.allclose(modes.zeta, zeta, rtol=1e-9)
    return bool(ok), f"omega_n {wn:.6g} rad/s vs {modes.undamped_wn_rad_s[0]:.6g}; zeta {zeta:.6g} vs {modes.zeta[0]:.6g}"


@spec.check("frequency_response", "|G| = 1/sqrt((k - m w^2)^2 + (c w)^2) and phase -atan2(c w, k - m w^2) of x/F")
def _frequency_response(context):
    p = context.defaults
    w = np.geomspace(0.1, 10.0, 25) * np.sqrt(p["k"] / p["m"])
    num, den = context.tf_coefficients("F", "x")
    g = np.polyval(num, 1j * w) / np.polyval(den, 1j * w)
    gain = 1 / np.sqrt((p["k"] - p["m"] * w**2) ** 2 + (p["c"] * w) ** 2)
    phase = -np.arctan2(p["c"] * w, p["k"] - p["m"] * w**2)
    err = max(np.max(np.abs(np.abs(g) / gain - 1)), np.max(np.abs(np.angle(g) - phase)))
    return bool(err < 1e-9), f"largest gain/phase error over 25 frequencies: {err:.2e}"


@spec.check("critical_damping", "the characteristic polynomial has a double root at c = 2 sqrt(k m)")
def _critical_damping(context):
    den = context.transfer.den.as_expr()
    disc = sp.discriminant(den, sp.Symbol("s"))
    ok = sp.simplify(disc.subs(c, 2 * sp.sqrt(k * m))) == 0
    return bool(ok), f"discriminant {sp.factor(disc)} vanishes at c_crit = 2 sqrt(k m)"


MODEL = spec.build()
