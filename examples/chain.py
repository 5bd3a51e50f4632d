"""A chain of n masses on springs and dampers, on a moving base, a force on the last mass.

::

        F (on mass n, up)
         |
     +---v---+  x_n
     |  m_n  |
     +-------+
       |   |
      k_n c_n
       |   |
        ...
       |   |
      k_2 c_2
       |   |
     +-------+  x_1
     |  m_1  |
     +-------+
         |
        k_1
         |
    ~~~~~~~~~~~  y (base or road, up)

    m_1 x_1'' = k_1 (y - x_1) - k_2 (x_1 - x_2) - c_2 (x_1' - x_2')
    m_i x_i'' = k_i (x_(i-1) - x_i) + c_i (x_(i-1)' - x_i') - k_(i+1) (x_i - x_(i+1)) - ...
    m_n x_n'' = k_n (x_(n-1) - x_n) + c_n (x_(n-1)' - x_n') + F

The number of masses n is read from the environment variable ``SYMVEH_CHAIN_N``
(default 12) and is part of the model's name (``chain_12``), so each size has a
generated file of its own.  Every mass, spring and damper has its own value.
The base drives mass 1 through a spring only (as a tyre without damping): a
damper there would put the base's rate y' into the acceleration of mass 1,
which no state space can output.

    symveh modes examples/chain.py
    SYMVEH_CHAIN_N=20 symveh bode examples/chain.py --input y --output x_last
"""

import os

from symveh import ModelSpec, t

SIZE = os.environ.get("SYMVEH_CHAIN_N", "12")
if not SIZE.strip().isdigit() or int(SIZE) < 2:
    raise ValueError(f"SYMVEH_CHAIN_N={SIZE!r} is not a whole number of masses of at least 2; set e.g. SYMVEH_CHAIN_N=12")
N = int(SIZE)

spec = ModelSpec(f"chain_{N}", f"Chain of {N} masses on springs and dampers, on a moving base", __doc__)

# Distinct values, so that no two masses or links are alike (a real chain of parts).
m = [spec.param(f"m{i}", 10.0 + 0.5 * i, "kg", f"mass {i}") for i in range(1, N + 1)]
k = [
    spec.param(f"k{i}", 20000.0 + 1000.0 * i, "N/m", "spring from the base to mass 1" if i == 1
               else f"spring between masses {i - 1} and {i}")
    for i in range(1, N + 1)
]
# c[0] is None: no damper at the base (see the docstring); c[i] joins masses i and i + 1.
c = [None] + [
    spec.param(f"c{i}", 400.0 + 20.0 * i, "N*s/m", f"damper between masses {i - 1} and {i}", constraint="nonnegative")
    for i in range(2, N + 1)
]
x = [spec.coordinate(f"x{i}", "m", f"position of mass {i}, up from static equilibrium") for i in range(1, N + 1)]
y = spec.input("y", "m", "height of the base under the first spring and damper, up")
F = spec.input("F", "N", "force on the last mass, up")

spec.output("x_last", x[-1], "m", f"position of mass {N}, up")
spec.output("a_first", x[0].diff(t, 2), "m/s**2", "acceleration of mass 1, up")
spec.output("stretch_last", x[-1] - x[-2], "m", f"stretch of spring {N} (between masses {N - 1} and {N})")
spec.output("base_stretch", x[0] - y, "m", "stretch of spring 1 (between the base and mass 1)")

# Roles: the base is what a --road drives; mass 1 is where the acceleration is felt.
spec.road_contact("base", y)
spec.measurement_point("first mass", "a_first")


def link(i: int):
    """Force of the spring (and damper) below mass i + 1 on it, up (i = 0 is the link to the base)."""
    if i == 0:
        return k[0] * (y - x[0])
    return k[i] * (x[i - 1] - x[i]) + c[i] * (x[i - 1].diff(t) - x[i].diff(t))


# Newton: one free-body equation per mass, the link below pushes it up, the link above pulls it back.
for i in range(N):
    above = -link(i + 1) if i + 1 < N else F
    spec.newton(x[i], m[i] * x[i].diff(t, 2), link(i) + above, body=f"mass {i + 1}")

# Lagrange: T, V, D from the elements and the generalized force of F.
for i in range(N):
    below = y if i == 0 else x[i - 1]
    spec.mass(m[i], x[i].diff(t))
    spec.spring(k[i], x[i] - below)
    if i > 0:
        spec.damper(c[i], x[i].diff(t) - below.diff(t))
spec.generalized_force(x[-1], F)

MODEL = spec.build()
