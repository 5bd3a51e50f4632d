"""Truck in heave and pitch: a frame on two axles, and a cab on a front and a rear mount (6 DOF).

Written as a user would write it, from the README alone.  It exercises a
medium-sized linear model: the expanded transfer functions run to hundreds of
thousands of characters, so ``tf`` and ``report`` choose a short exact form
(tests/test_tf_forms.py).

::

                     x_c
               |<---------->|
                 a_c   b_c
               |<-->|<->|
              +----[cab]----+             z_c (cab heave, up), theta_c (cab pitch, nose-up)
              |   m_c, J_c  |
              +-------------+
               |  |    |  |
             k_cf c_cf k_cr c_cr          cab mounts, on the frame at x_c + a_c and x_c - b_c
               |  |    |  |
      +-------------------[CG]---------------------+   z (frame heave, up), theta (frame pitch, nose-up)
      |                  m, J_y                     |
      +---------------------------------------------+
           |     |                        |     |
          k_f   c_f                      k_r   c_r      suspension
           |     |                        |     |
       +---------+                    +---------+
       |  m_uf   | z_uf               |  m_ur   | z_ur
       +---------+                    +---------+
           |     |                        |     |
         k_tf  c_tf                     k_tr  c_tr      tyres
    ~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~
         y_f (front road)              y_r (rear road)

    x is measured forward from the frame's CG: the front axle at x = a, the rear
    axle at x = -b, the cab's CG at x = x_c.  A frame point at x moves z + x theta;
    a cab point at x' ahead of the cab's CG moves z_c + x' theta_c.

    suspension travel (extension positive):  s_f = z + a theta - z_uf,   s_r = z - b theta - z_ur
    mount stretch (extension positive):      e_f = z_c + a_c theta_c - z - (x_c + a_c) theta
                                             e_r = z_c - b_c theta_c - z - (x_c - b_c) theta
    forces: F_f = -k_f s_f - c_f s_f',  F_r likewise;  G_f = -k_cf e_f - c_cf e_f',  G_r likewise
            P_f = -k_tf (z_uf - y_f) - c_tf (z_uf' - y_f'),  P_r likewise

    m z''          = F_f + F_r - G_f - G_r
    J_y theta''    = a F_f - b F_r - (x_c + a_c) G_f - (x_c - b_c) G_r
    m_uf z_uf''    = P_f - F_f
    m_ur z_ur''    = P_r - F_r
    m_c z_c''      = G_f + G_r
    J_c theta_c''  = a_c G_f - b_c G_r
"""

from symveh import ModelSpec, t

spec = ModelSpec("cab_truck", "Truck frame on two axles with a cab on two mounts, heave and pitch", __doc__)

m = spec.param("m", 7000.0, "kg", "frame (sprung) mass without the cab")
J_y = spec.param("J_y", 30000.0, "kg*m**2", "frame pitch moment of inertia about its CG")
a = spec.param("a", 2.2, "m", "frame CG to front axle")
b = spec.param("b", 2.8, "m", "frame CG to rear axle")
k_f = spec.param("k_f", 300000.0, "N/m", "front suspension rate (axle)")
k_r = spec.param("k_r", 500000.0, "N/m", "rear suspension rate (axle)")
c_f = spec.param("c_f", 15000.0, "N*s/m", "front suspension damping (axle)", constraint="nonnegative")
c_r = spec.param("c_r", 20000.0, "N*s/m", "rear suspension damping (axle)", constraint="nonnegative")
m_uf = spec.param("m_uf", 600.0, "kg", "front axle (unsprung) mass")
m_ur = spec.param("m_ur", 1000.0, "kg", "rear axle (unsprung) mass")
k_tf = spec.param("k_tf", 1600000.0, "N/m", "front tyre rate (both tyres)")
k_tr = spec.param("k_tr", 3200000.0, "N/m", "rear tyre rate (all rear tyres)")
c_tf = spec.param("c_tf", 800.0, "N*s/m", "front tyre damping", constraint="nonnegative")
c_tr = spec.param("c_tr", 1600.0, "N*s/m", "rear tyre damping", constraint="nonnegative")
m_c = spec.param("m_c", 1200.0, "kg", "cab mass")
J_c = spec.param("J_c", 1500.0, "kg*m**2", "cab pitch moment of inertia about its CG")
x_c = spec.param("x_c", 2.4, "m", "frame CG to cab CG, forward", constraint="real")
a_c = spec.param("a_c", 0.8, "m", "cab CG to front cab mount")
b_c = spec.param("b_c", 0.9, "m", "cab CG to rear cab mount")
k_cf = spec.param("k_cf", 60000.0, "N/m", "front cab mount rate")
k_cr = spec.param("k_cr", 40000.0, "N/m", "rear cab mount rate")
c_cf = spec.param("c_cf", 4000.0, "N*s/m", "front cab mount damping", constraint="nonnegative")
c_cr = spec.param("c_cr", 3000.0, "N*s/m", "rear cab mount damping", constraint="nonnegative")

z = spec.coordinate("z", "m", "frame heave at its CG, up from static equilibrium")
theta = spec.coordinate("theta", "rad", "frame pitch, nose-up")
z_uf = spec.coordinate("z_uf", "m", "front axle heave, up from static equilibrium")
z_ur = spec.coordinate("z_ur", "m", "rear axle heave, up from static equilibrium")
z_c = spec.coordinate("z_c", "m", "cab heave at its CG, up from static equilibrium")
theta_c = spec.coordinate("theta_c", "rad", "cab pitch, nose-up")
y_f = spec.input("y_f", "m", "road height under the front tyres, up")
y_r = spec.input("y_r", "m", "road height under the rear tyres, up")

s_f = z + a * theta - z_uf
s_r = z - b * theta - z_ur
e_f = z_c + a_c * theta_c - z - (x_c + a_c) * theta
e_r = z_c - b_c * theta_c - z - (x_c - b_c) * theta

spec.output("cab_heave", z_c, "m", "cab heave at its CG, up")
spec.output("cab_pitch", theta_c, "rad", "cab pitch, nose-up")
spec.output("cab_acceleration", z_c.diff(t, 2), "m/s**2", "cab heave acceleration at its CG, up")
spec.output("frame_heave", z, "m", "frame heave at its CG, up")
spec.output("front_mount_stretch", e_f, "m", "front cab mount stretch, extension positive")
spec.output("front_travel", s_f, "m", "front suspension travel, extension positive")
spec.output("rear_travel", s_r, "m", "rear suspension travel, extension positive")
spec.output("front_tyre_deflection", z_uf - y_f, "m", "front tyre deflection, extension positive")
spec.output("rear_tyre_deflection", z_ur - y_r, "m", "rear tyre deflection, extension positive")

spec.road_contact("front", y_f, x=a)
spec.road_contact("rear", y_r, x=-b)
spec.tyre("front", "front_tyre_deflection", k_tf, c_tf)
spec.tyre("rear", "rear_tyre_deflection", k_tr, c_tr)
spec.suspension("front", "front_travel", k_f, c_f)
spec.suspension("rear", "rear_travel", k_r, c_r)
spec.measurement_point("cab", "cab_acceleration")

# Newton: suspension forces F on the frame (up), mount forces G on the cab (up), tyre forces P on the axles.
F_f = -k_f * s_f - c_f * s_f.diff(t)
F_r = -k_r * s_r - c_r * s_r.diff(t)
G_f = -k_cf * e_f - c_cf * e_f.diff(t)
G_r = -k_cr * e_r - c_cr * e_r.diff(t)
P_f = -k_tf * (z_uf - y_f) - c_tf * (z_uf.diff(t) - y_f.diff(t))
P_r = -k_tr * (z_ur - y_r) - c_tr * (z_ur.diff(t) - y_r.diff(t))
spec.newton(z, m * z.diff(t, 2), F_f + F_r - G_f - G_r, body="frame, heave")
spec.newton(theta, J_y * theta.diff(t, 2), a * F_f - b * F_r - (x_c + a_c) * G_f - (x_c - b_c) * G_r,
            body="frame, pitch about its CG")
spec.newton(z_uf, m_uf * z_uf.diff(t, 2), P_f - F_f, body="front axle")
spec.newton(z_ur, m_ur * z_ur.diff(t, 2), P_r - F_r, body="rear axle")
spec.newton(z_c, m_c * z_c.diff(t, 2), G_f + G_r, body="cab, heave")
spec.newton(theta_c, J_c * theta_c.diff(t, 2), a_c * G_f - b_c * G_r, body="cab, pitch about its CG")

# Lagrange: the same system from its elements.
for inertia, q in ((m, z), (J_y, theta), (m_uf, z_uf), (m_ur, z_ur), (m_c, z_c), (J_c, theta_c)):
    spec.mass(inertia, q.diff(t))
for k, c, stretch in ((k_f, c_f, s_f), (k_r, c_r, s_r), (k_cf, c_cf, e_f), (k_cr, c_cr, e_r),
                      (k_tf, c_tf, z_uf - y_f), (k_tr, c_tr, z_ur - y_r)):
    spec.spring(k, stretch)
    spec.damper(c, stretch.diff(t))

MODEL = spec.build()
