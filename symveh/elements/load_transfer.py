"""Quasi-static wheel loads of a four-wheel vehicle: weight, downforce, longitudinal and lateral transfer.

Axes as in REFERENCE: x forward, y left, roll ``phi`` positive when the left
side rises (so a car turning left, ``a_y > 0``, rolls to the right with
``phi > 0`` and loads its right wheels).  The whole mass ``m`` is sprung and
rolls about the roll axis through the front and rear roll centres (heights
``h_rf``, ``h_rr``); the CG lies ``h'`` (``h_roll``, Gillespie's ``h1``) above that
axis, so its height is ``h``::

    h_ra = h_rf + (h_rr - h_rf) a / l          roll-axis height under the CG
    h    = h_ra + h'                           CG height
    phi  = m a_y h' / (K_phi - m g h')          steady roll angle (small angles)

(``h'`` rather than ``h`` is the parameter: the linearized roll equations then
hold polynomials in the parameters, which keeps the exact transfer functions
of a model built on this cheap to form.)

Each axle takes the lateral transfer of its share of the lateral force through
its roll centre (the geometric path, no roll needed) and of its share of the
roll stiffness through the springs (the elastic path)::

    dF_f = (m a_y (b/l) h_rf + s_f K_phi phi) / t_f
    dF_r = (m a_y (a/l) h_rr + (1 - s_f) K_phi phi) / t_r

with ``s_f`` the front share of the total roll stiffness ``K_phi``.  Together
they react the overturning moment ``m a_y h + m g h' phi``.  Longitudinal
transfer ``m a_x h / l`` moves load to the rear under acceleration
(``a_x > 0``) and to the front under braking.  Downforce ``D_f``, ``D_r`` adds
to each axle, split evenly.  The four loads always sum to ``m g + D_f + D_r``.
The diagonal split (statically undetermined, set by the corners' compliances)
is taken as the two axles' transfers above, symmetric left to right.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

#: Standard gravity [m/s^2], 9.80665.
GRAVITY = sp.Rational(980665, 100000)  # exact, so symbolic checks stay exact


@dataclass(frozen=True)
class FourWheelGeometry:
    """What the wheel loads depend on (sympy symbols or numbers, SI).

    Attributes
    ----------
    m, a, b : expr
        Mass, CG to front and to rear axle.
    h_roll : expr
        ``h'``, the CG height above the roll axis (negative below it).
    track_f, track_r : expr
        Track widths.
    h_rf, h_rr : expr
        Front and rear roll-centre heights.
    roll_stiffness, roll_share_f : expr
        Total roll stiffness ``K_phi`` [N m/rad] and its front share ``s_f`` (0..1).
    gravity : expr
        Gravitational acceleration (a plain float keeps numeric use in floats).
    """

    m: sp.Expr
    a: sp.Expr
    b: sp.Expr
    h_roll: sp.Expr
    track_f: sp.Expr
    track_r: sp.Expr
    h_rf: sp.Expr
    h_rr: sp.Expr
    roll_stiffness: sp.Expr
    roll_share_f: sp.Expr
    gravity: sp.Expr = GRAVITY

    @property
    def wheelbase(self) -> sp.Expr:
        """``l = a + b``."""
        return self.a + self.b

    @property
    def roll_arm(self) -> sp.Expr:
        """``h'``: the CG height above the roll axis."""
        return self.h_roll

    @property
    def roll_axis_height(self) -> sp.Expr:
        """``h_ra``: the roll axis's height under the CG."""
        return self.h_rf + (self.h_rr - self.h_rf) * self.a / self.wheelbase

    @property
    def h(self) -> sp.Expr:
        """The CG height, ``h_ra + h'``."""
        return self.roll_axis_height + self.h_roll

    def steady_roll(self, a_y: sp.Expr) -> sp.Expr:
        """Steady roll angle [rad] at lateral acceleration ``a_y``."""
        return self.m * a_y * self.roll_arm / (self.roll_stiffness - self.m * self.gravity * self.roll_arm)

    def lateral_transfer(self, a_y: sp.Expr, phi: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
        """``(dF_f, dF_r)``: load moved from the left to the right wheels of each axle [N]."""
        l = self.wheelbase
        k_f = self.roll_share_f * self.roll_stiffness
        k_r = (1 - self.roll_share_f) * self.roll_stiffness
        front = (self.m * a_y * self.b / l * self.h_rf + k_f * phi) / self.track_f
        rear = (self.m * a_y * self.a / l * self.h_rr + k_r * phi) / self.track_r
        return front, rear

    def wheel_loads(self, a_y: sp.Expr, phi: sp.Expr, a_x: sp.Expr = 0, downforce_f: sp.Expr = 0,
                    downforce_r: sp.Expr = 0) -> dict[str, sp.Expr]:
        """The four wheel loads [N], keys ``fl``, ``fr``, ``rl``, ``rr``.

        Parameters
        ----------
        a_y, a_x : expr
            Lateral (left positive) and longitudinal (forward positive) acceleration.
        phi : expr
            Roll angle (left side up positive); :meth:`steady_roll` in a steady turn.
        downforce_f, downforce_r : expr
            Aerodynamic downforce on each axle [N].
        """
        l = self.wheelbase
        axle_f = self.m * self.gravity * self.b / l - self.m * a_x * self.h / l + downforce_f
        axle_r = self.m * self.gravity * self.a / l + self.m * a_x * self.h / l + downforce_r
        d_f, d_r = self.lateral_transfer(a_y, phi)
        return {"fl": axle_f / 2 - d_f, "fr": axle_f / 2 + d_f, "rl": axle_r / 2 - d_r, "rr": axle_r / 2 + d_r}


__all__ = ["GRAVITY", "FourWheelGeometry"]
