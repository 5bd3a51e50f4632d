"""Quarter bus: active suspension of a bus, a force U between body and axle.

::

     +-----------+  X1 (body, up, from static equilibrium)
     |    M1     |
     +-----------+
       |   |   ^
      K1  B1   | U     active force, positive pushing body and axle apart
       |   |   v
     +-----------+  X2 (axle, up)
     |    M2     |
     +-----------+
       |     |
      K2    B2       tyre
       |     |
    ~~~~~~~~~~~~~~~  W (road)

    M1 X1'' = -B1 (X1' - X2') - K1 (X1 - X2) + U
    M2 X2'' =  B1 (X1' - X2') + K1 (X1 - X2) + B2 (W' - X2') + K2 (W - X2) - U

    G1 = (X1 - X2)/U = ((M1 + M2) s^2 + B2 s + K2) / Delta
    G2 = (X1 - X2)/W = (-M1 B2 s^3 - M1 K2 s^2) / Delta
    Delta = det[[M1 s^2 + B1 s + K1, -(B1 s + K1)], [-(B1 s + K1), M2 s^2 + (B1 + B2) s + K1 + K2]]
"""

import sympy as sp

from symveh import ModelSpec, s, t

spec = ModelSpec("quarter_bus", "Quarter bus with an active suspension force between body and axle", __doc__)

M1 = spec.param("M1", 2500.0, "kg", "body mass (a quarter of the bus)")
M2 = spec.param("M2", 320.0, "kg", "suspension (axle and wheel) mass")
K1 = spec.param("K1", 80000.0, "N/m", "suspension spring constant")
K2 = spec.param("K2", 500000.0, "N/m", "wheel and tyre spring constant")
B1 = spec.param("B1", 350.0, "N*s/m", "suspension damping constant", constraint="nonnegative")
B2 = spec.param("B2", 15020.0, "N*s/m", "wheel and tyre damping constant", constraint="nonnegative")

X1 = spec.coordinate("X1", "m", "body position, up from static equilibrium")
X2 = spec.coordinate("X2", "m", "axle (suspension mass) position, up from static equilibrium")
U = spec.input("U", "N", "active suspension force between body and axle, positive pushing them apart")
W = spec.input("W", "m", "road height under the tyre, up")

spec.output("X1", X1, "m", "body position, up")
spec.output("X2", X2, "m", "axle position, up")
spec.output("Y1", X1 - X2, "m", "suspension deflection X1 - X2, extension positive")
spec.output("tyre_deflection", X2 - W, "m", "tyre deflection X2 - W, extension positive")
spec.output("body_acceleration", X1.diff(t, 2), "m/s**2", "body acceleration, up")

# Roles: what the parts are (metrics and road inputs read these, not the names).
spec.road_contact("wheel", W)
spec.tyre("wheel", "tyre_deflection", K2, B2)
spec.suspension("wheel", "Y1", K1, B1)
spec.measurement_point("body", "body_acceleration")

spec.newton(X1, M1 * X1.diff(t, 2), -B1 * (X1.diff(t) - X2.diff(t)) - K1 * (X1 - X2) + U, body="body")
spec.newton(
    X2,
    M2 * X2.diff(t, 2),
    B1 * (X1.diff(t) - X2.diff(t)) + K1 * (X1 - X2) + B2 * (W.diff(t) - X2.diff(t)) + K2 * (W - X2) - U,
    body="axle",
)

spec.mass(M1, X1.diff(t))
spec.mass(M2, X2.diff(t))
spec.spring(K1, X1 - X2)
spec.spring(K2, X2 - W)
spec.damper(B1, X1.diff(t) - X2.diff(t))
spec.damper(B2, X2.diff(t) - W.diff(t))
# U does virtual work U (dX1 - dX2): +U on the body, -U on the axle.
spec.generalized_force(X1, U)
spec.generalized_force(X2, -U)

#: REFERENCE model 3: the common denominator and the two numerators.
DELTA = sp.expand((M1 * s**2 + B1 * s + K1) * (M2 * s**2 + (B1 + B2) * s + K1 + K2) - (B1 * s + K1) ** 2)
G1_NUM = (M1 + M2) * s**2 + B2 * s + K2
G2_NUM = -M1 * B2 * s**3 - M1 * K2 * s**2


def _same_ratio(context, input_name, num_ref):
    num, den = context.transfer.get(input_name, "Y1")
    cross = sp.expand(num.as_expr() * DELTA - den.as_expr() * num_ref)
    same_den = sp.expand(den.as_expr() - DELTA) == 0
    same_num = sp.expand(num.as_expr() - num_ref) == 0
    return cross == 0 and same_den, (
        f"num*Delta_ref - den*num_ref = {cross}; derived denominator "
        f"{'equals' if same_den else 'differs from'} the expanded det; numerator "
        f"{'equals' if same_num else 'is a multiple of'} {num_ref}"
    )


@spec.check("G1_force", "Y1/U equals ((M1 + M2) s^2 + B2 s + K2) / Delta, Delta the expanded det")
def _g1(context):
    return _same_ratio(context, "U", G1_NUM)


@spec.check("G2_road", "Y1/W equals (-M1 B2 s^3 - M1 K2 s^2) / Delta, Delta the expanded det")
def _g2(context):
    return _same_ratio(context, "W", G2_NUM)


@spec.check("static_force_gain", "Y1/U at s = 0 is 1/K1: the force only stretches the suspension spring")
def _static_gain(context):
    num, den = context.transfer.get("U", "Y1")
    gain = sp.cancel(num.as_expr().subs(s, 0) / den.as_expr().subs(s, 0))
    return sp.simplify(gain - 1 / K1) == 0, f"Y1/U(0) = {gain}"


MODEL = spec.build()
