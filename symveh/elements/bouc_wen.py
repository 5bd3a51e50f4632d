"""The modified Bouc-Wen model of a magnetorheological (MR) damper (Spencer et al. 1997).

B. F. Spencer Jr., S. J. Dyke, M. K. Sain and J. D. Carlson, "Phenomenological model
for magnetorheological dampers", Journal of Engineering Mechanics 123(3), 230-238
(1997), eqs. (9)-(15) and Table 1.  The damper (stroke ``x``, extension positive) is
a Bouc-Wen element in parallel with a dashpot ``c0`` and a spring ``k0``, all in
series with a dashpot ``c1``; ``k1`` is the accumulator's spring::

    F  = c1 y' + k1 (x - x0)                                    damper force, resisting extension
    z' = -gamma |x' - y'| z |z|^(n-1) - beta (x' - y') |z|^n + A (x' - y')
    y' = (alpha z + c0 x' + k0 (x - y)) / (c0 + c1)
    alpha = alpha_a + alpha_b u,  c1 = c1a + c1b u,  c0 = c0a + c0b u
    u' = -eta (u - v)                                           the current driver's lag on the command v

``y`` (the internal displacement), ``z`` (the evolutionary variable) and ``u``
(the filtered voltage) are first-order internal states (``spec.state``,
``spec.first_order``); ``y'`` is eliminated from the ``z`` equation and the force
with its own explicit expression, so every equation is linear in the states' rates.

Identified parameters of the paper's prototype damper (Table 1, command 0 to 2.25 V),
here in SI (the paper gives them per cm):

=========  ======================  ==================
name       paper                   SI default
=========  ======================  ==================
c0a        21.0 N s/cm             2100 N s/m
c0b        3.50 N s/(cm V)         350 N s/(m V)
k0         46.9 N/cm               4690 N/m
c1a        283 N s/cm              28300 N s/m
c1b        2.95 N s/(cm V)         295 N s/(m V)
k1         5.00 N/cm               500 N/m
x0         14.3 cm                 0.143 m
alpha_a    140 N/cm                14000 N/m
alpha_b    695 N/(cm V)            69500 N/(m V)
gamma      363 cm^-2               3.63e6 m^-2
beta       363 cm^-2               3.63e6 m^-2
A          301                     301
n          2                       2 (an integer, not a parameter)
eta        190 s^-1                190 1/s
=========  ======================  ==================

In a vehicle model measured from its static equilibrium the accumulator's preload
``-k1 x0`` is carried by the static position and left out (``preload=False``, the
default); ``preload=True`` keeps it, and the model then rests at a numerically
solved equilibrium.  Like the rest of the model layer this builds sympy
expressions only.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import sympy as sp

from symveh.errors import SymvehError
from symveh.model import ModelSpec, t

#: Spencer et al. (1997), Table 1, in SI: name -> (default, unit, description).
SPENCER_1997: dict[str, tuple[float, str, str]] = {
    "c0a": (2100.0, "N*s/m", "viscous damping of the Bouc-Wen branch at 0 V (c0a)"),
    "c0b": (350.0, "N*s/(m*V)", "its increase per volt (c0b)"),
    "k0": (4690.0, "N/m", "stiffness of the Bouc-Wen branch (k0)"),
    "c1a": (28300.0, "N*s/m", "series dashpot for the roll-off at low velocity, at 0 V (c1a)"),
    "c1b": (295.0, "N*s/(m*V)", "its increase per volt (c1b)"),
    "k1": (500.0, "N/m", "accumulator stiffness (k1)"),
    "x0": (0.143, "m", "initial displacement of the accumulator spring (x0)"),
    "alpha_a": (14000.0, "N/m", "Bouc-Wen force scale at 0 V (alpha_a)"),
    "alpha_b": (69500.0, "N/(m*V)", "its increase per volt (alpha_b)"),
    "gamma": (3.63e6, "1/m**2", "Bouc-Wen shape parameter gamma"),
    "beta": (3.63e6, "1/m**2", "Bouc-Wen shape parameter beta"),
    "A": (301.0, "dimensionless", "Bouc-Wen scale A"),
    "eta": (190.0, "1/s", "rate of the first-order lag of the current driver (eta)"),
}


@dataclass(frozen=True)
class MRDamper:
    """What :func:`modified_bouc_wen` declared.

    Attributes
    ----------
    force : sympy.Expr
        The damper force, positive when it resists extension (tension): it acts
        with ``-force`` on the end that extension moves away and ``+force`` on the other.
    stroke : sympy.Expr
        The stroke ``x`` (extension positive), as given.
    y, z, u : sympy.Expr
        The internal states: internal displacement, evolutionary variable, filtered voltage.
    y_rate : sympy.Expr
        ``y'`` as an expression of the coordinates, their rates and the states.
    params : dict of str to sympy.Symbol
        The parameters, keyed by the names of :data:`SPENCER_1997`.
    """

    force: sp.Expr
    stroke: sp.Expr
    y: sp.Expr
    z: sp.Expr
    u: sp.Expr
    y_rate: sp.Expr
    params: dict[str, sp.Symbol]


def modified_bouc_wen(spec: ModelSpec, name: str, stroke: sp.Expr, command: sp.Expr, n: int = 2,
                      parameters: Mapping[str, float] | None = None, preload: bool = False) -> MRDamper:
    """Declare an MR damper (modified Bouc-Wen, Spencer et al. 1997) on ``spec``.

    Parameters
    ----------
    spec : ModelSpec
    name : str
        Prefix of its parameters and states (``mr`` gives ``mr_c0a``, ``mr_z``, ...).
    stroke : sympy.Expr
        The damper's extension ``x`` in the model's coordinates or inputs [m].
    command : sympy.Expr
        The command voltage ``v`` [V]: an input, or a control law in the model's signals.
    n : int, default 2
        The Bouc-Wen exponent (an integer >= 1; the paper's is 2).
    parameters : mapping of str to float, optional
        Defaults (SI) overriding :data:`SPENCER_1997`, by its keys.
    preload : bool, default False
        Keep the accumulator's preload ``-k1 x0`` in the force.

    Returns
    -------
    MRDamper
        The force to put into the Newton equations and generalized forces, and the states.

    Examples
    --------
    >>> from symveh import ModelSpec, t
    >>> spec = ModelSpec("rig", "MR damper rig")
    >>> x = spec.coordinate("x", "m", "piston position")
    >>> v = spec.input("v", "V", "command voltage")
    >>> mr = modified_bouc_wen(spec, "mr", x, v)
    >>> sorted(mr.params)[:3], mr.z
    (['A', 'alpha_a', 'alpha_b'], mr_z(t))
    """
    if not isinstance(n, int) or isinstance(n, bool) or n < 1:
        raise SymvehError(f"the Bouc-Wen exponent n = {n!r} of damper {name!r} must be an integer >= 1; the paper's is 2.")
    values = dict(parameters or {})
    unknown = sorted(set(values) - set(SPENCER_1997))
    if unknown:
        raise SymvehError(f"damper {name!r} has no parameter {unknown[0]!r}; its parameters: {', '.join(SPENCER_1997)}.")
    p = {key: spec.param(f"{name}_{key}", values.get(key, default), unit, f"MR damper {name}: {text}")
         for key, (default, unit, text) in SPENCER_1997.items()}
    y = spec.state(f"{name}_y", "m", f"MR damper {name}: internal displacement (between c1 and the Bouc-Wen branch)")
    z = spec.state(f"{name}_z", "m", f"MR damper {name}: Bouc-Wen evolutionary variable")
    u = spec.state(f"{name}_u", "V", f"MR damper {name}: voltage after the current driver's lag")
    x = sp.sympify(stroke)
    xd = x.diff(t)
    alpha = p["alpha_a"] + p["alpha_b"] * u
    c0 = p["c0a"] + p["c0b"] * u
    c1 = p["c1a"] + p["c1b"] * u
    drive = alpha * z + c0 * xd + p["k0"] * (x - y)
    y_rate = drive / (c0 + c1)
    rel = xd - y_rate
    spec.first_order(y, (c0 + c1) * y.diff(t), drive, element=f"MR damper {name}: internal displacement")
    spec.first_order(z, z.diff(t), -p["gamma"] * sp.Abs(rel) * z * sp.Abs(z) ** (n - 1)
                     - p["beta"] * rel * sp.Abs(z) ** n + p["A"] * rel, element=f"MR damper {name}: Bouc-Wen")
    spec.first_order(u, u.diff(t), -p["eta"] * (u - command), element=f"MR damper {name}: current driver")
    force = c1 * y_rate + p["k1"] * (x - p["x0"] if preload else x)
    return MRDamper(force, x, y, z, u, y_rate, p)
