# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # The virtual constant-radius cornering test: Fiala tyres, a four-wheel model and the bicycle
#
# The handling assignment of REFERENCE R10 done in symveh: a car with Fiala tyres read
# from an ADAMS property file (CALPHA 800 N/deg, UMAX 1.0, UMIN 0.9) runs a quasi-static
# constant-radius test (radius 50 m, lateral acceleration up to 0.9 g); its curvature
# response from the test data is compared with the 2-DOF bicycle model for 0-80 km/h, K
# is fitted from the data, and the front CALPHA is raised and lowered by 30 %. The
# vehicle is the MDI demo vehicle of REFERENCE R6 (m = 1528.68 kg, a = 1.482 m,
# b = 1.078 m, I_z = 6022.36 kg m^2); its CG height, tracks, roll centres and roll
# stiffness are the four_wheel model's typical defaults (R6 does not give them).

# %%
import matplotlib.pyplot as plt
import numpy as np
from IPython.display import display

from symveh import derive, load_model
from symveh.analysis.interconnection_design import bar_rates_for_front_share
from symveh.elements.tyres import FialaTyre, LinearTyre
from symveh.handling.cornering import G, cornering_tests, lateral_force, roll_from_suspension, scaled, solve_cornering
from symveh.handling.cornering_plots import plot_curvature, plot_loads, plot_steer
from symveh.handling.manoeuvres import steer_ramp, step_steer_nonlinear
from symveh.numeric import parameter_values
from symveh.tir import SAMPLE_TIR, read_tir

# %% [markdown]
# ## Task 1: the tyre property file and the Fiala tyre
#
# The reader honours the file's [UNITS] block: CALPHA = 800 with ANGLE = 'degrees' is
# 45,837 N/rad. Below the critical slip angle the contact patch adheres in part; beyond
# it the whole patch slides and the force is U F_z, with U falling from UMAX to UMIN.

# %%
tir = read_tir(SAMPLE_TIR)
print({k: round(v, 4) for k, v in tir.si.items()}, "unknown keys:", tir.unknown)
tyre = FialaTyre.from_tir(tir)
alpha = np.radians(np.linspace(0, 20, 201))
fig, ax = plt.subplots()
for load in (2000.0, 3700.0, 6000.0):
    ax.plot(np.degrees(alpha), -lateral_force(tyre, -alpha, load), label=f"F_z = {load:.0f} N")
ax.plot(np.degrees(alpha[:40]), tyre.calpha * alpha[:40], "k--", label="CALPHA alpha")
ax.set_xlabel("slip angle [deg]")
ax.set_ylabel("lateral force [N]")
ax.legend()

# %% [markdown]
# ## Task 2: the vehicle and its 2-DOF equivalent
#
# The four-wheel model's linearization at straight running is the bicycle model with
# C_F = -2 CALPHA_f (checked in `symveh check four_wheel`). With the 2.67 factor of the
# exercise the 2-DOF model would instead use 300 N/deg per tyre (REFERENCE R6): the
# factor stands for the real car's compliances in series with the tyre (steering,
# suspension, compliance steer), which this model does not have, so here the 2-DOF
# model is built from the same tyres as the test.

# %%
four_wheel = load_model("four_wheel")
display(derive(four_wheel))  # yaw, sideslip and roll on four tyres, typeset
car = parameter_values(four_wheel, {})
l = car["a"] + car["b"]
print(f"wheelbase {l:.3f} m, static front share {car['b'] / l:.3f}")

# %% [markdown]
# ## Task 3: steer angle against lateral acceleration on 50 m

# %%
test = cornering_tests(car, tyre, tyre, radius=50.0, ay_max=0.9 * G, points=100)[0]
plot_steer([test])
print(f"friction limit {test.ay_limit / G:.3f} g, {test.limit_axle} axle first")

# %% [markdown]
# ## Tasks 4 and 5: curvature response against speed, and K from the data
#
# K is the slope of steer angle against lateral acceleration over 0-0.3 g divided by
# the wheelbase; the bicycle's K comes from the same tyres' CALPHA.

# %%
plot_curvature([test])
print(f"K from the data (0..0.3 g): {test.fit.K:.5f} s^2/m^2; bicycle model: {test.K_bicycle:.5f} s^2/m^2")
linear = cornering_tests({**car, "h_roll": 0.0, "h_rf": 0.0, "h_rr": 0.0}, LinearTyre(tyre.calpha),
                         LinearTyre(tyre.calpha), 50.0, 0.9 * G)[0]
print(f"linear tyres, no load transfer: K = {linear.fit.K:.6f} (the bicycle's {linear.K_bicycle:.6f})")

# %% [markdown]
# ## Task 6: front CALPHA +30 % and -30 %

# %%
factors = np.array([0.7, 1.0, 1.3])
tests = cornering_tests(car, scaled(tyre, {"calpha": factors}), tyre, 50.0, 0.9 * G, variants=3)
labels = [f"CALPHA front x {f:g}" for f in factors]
plot_steer(tests, labels)
plot_curvature(tests, labels)
for label, t in zip(labels, tests):
    print(f"{label}: K data {t.fit.K:+.5f}, bicycle {t.K_bicycle:+.5f}, limit {t.ay_limit / G:.3f} g "
          f"({t.limit_axle})")

# %% [markdown]
# ## Task 7: do the models agree, and why not?
#
# At small lateral acceleration they do: the Fiala tyre's slope at zero slip is CALPHA at
# every load, so the test's K tends to the bicycle's. With growing lateral acceleration
# they part: load moves to the outer wheels, and a Fiala axle's force at a given slip
# falls when its loads are unequal (its friction limit is per wheel), the rear axle more
# than the front here because it carries more of the weight, so this car (CG behind the
# middle, K < 0) becomes more oversteering until its rear axle saturates; near the limit
# the slopes of the tyre curves, not CALPHA, set the balance. Raising the front CALPHA
# makes it more oversteering in both models; lowering it by 30 % makes it understeer
# (K > 0), and then the front axle saturates first. What
# the bicycle cannot show is the friction limit and which axle reaches it first.
#
# The exercise's 2-DOF model uses 300 N/deg per tyre, CALPHA / 2.67. A tyre does not
# lose that stiffness by itself; the car's compliances in series with it do. Lateral-force
# compliance steer D per axle adds 1/C_eff = 1/C + D; D = (1/300 - 1/800)/2 deg/N gives
# exactly the exercise's stiffness:

# %%
d_axle = np.radians(1 / 300 - 1 / 800) / 2  # rad/N per axle (two tyres)
compliant = {**car, "compliance_steer_f": d_axle, "compliance_steer_r": d_axle}
with_compliance = cornering_tests(compliant, tyre, tyre, 50.0, 0.9 * G)[0]
two_dof_300 = cornering_tests({**car, "h_roll": 0.0, "h_rf": 0.0, "h_rr": 0.0},
                              LinearTyre(np.degrees(300.0)), LinearTyre(np.degrees(300.0)), 50.0, 0.3 * G)[0]
print(f"with compliance steer: K data {with_compliance.fit.K:+.5f}, its 2-DOF {with_compliance.K_bicycle:+.5f}; "
      f"the exercise's 2-DOF with 300 N/deg: {two_dof_300.K_bicycle:+.5f} s^2/m^2")
assert abs(with_compliance.K_bicycle / two_dof_300.K_bicycle - 1) < 1e-9

# %% [markdown]
# ## The RCVD wheel-load example: 75 % of the roll stiffness at the front, 88 ft/s
#
# The race-car notes' nominal vehicle is not given numerically; this uses the demo car
# at 88 ft/s on a 100 m radius (0.73 g), aero off, on springs of 30 kN/m at every wheel.
# The front anti-roll bar that makes 75 % of the roll stiffness front comes from the same
# roll-stiffness definition the ride models' bars use (`symveh.elements.roll_stiffness`);
# "without the front bar" is the same car with that bar removed.

# %%
V = 88 * 0.3048
springs = 30000.0
bars = bar_rates_for_front_share(0.75, springs, springs, car["track_f"], car["track_r"])
with_bar = roll_from_suspension(car, springs, springs, bars.k_arb_f, bars.k_arb_r)
without_bar = roll_from_suspension(car, springs, springs, 0.0, bars.k_arb_r)
print(f"front bar {bars.k_arb_f:.0f} N/m at the wheels: front share {with_bar['roll_share_f']:.3f} "
      f"of {with_bar['K_phi']:.0f} N m/rad; without it {without_bar['roll_share_f']:.3f} of {without_bar['K_phi']:.0f}")
assert abs(with_bar["roll_share_f"] - 0.75) < 1e-9
for name, p in (("with the front bar", with_bar), ("without the front bar", without_bar)):
    res = solve_cornering(p, tyre, tyre, V, 100.0)
    loads = {w: float(v) for w, v in res.loads.items()}
    print(f"{name}: roll {np.degrees(float(res.roll)):.2f} deg, steer {np.degrees(float(res.steer)):.2f} deg, "
          "loads " + ", ".join(f"{w} {v:.0f} N" for w, v in loads.items()), res.point(()).get("lifted_wheels"))
plot_loads(cornering_tests(with_bar, tyre, tyre, 100.0, 0.9 * G)[0])

# %% [markdown]
# ## Transients on the nonlinear model: a steer ramp and a step steer
#
# The four-wheel model itself (its generated nonlinear right-hand side) at 15 m/s: a slow
# steer ramp passes through the steady states of the constant-radius solver, and a step
# steer settles on one.

# %%
model = load_model("four_wheel")
ramp = steer_ramp(model, 15.0, np.radians(0.25), 12.0, dt=0.05, outputs=["a_y", "r", "phi_out"])
step = step_steer_nonlinear(model, 15.0, np.radians(1.5), t_end=4.0, outputs=["a_y", "r", "phi_out"])
fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
left.plot(np.degrees(np.asarray(ramp.inputs)[:, 0]), np.asarray(ramp.outputs)[:, 0] / G, label="steer ramp")
ay = np.linspace(0.05, 0.8, 16) * G
steady = solve_cornering(car, tyre, tyre, 15.0, 15.0**2 / ay)
left.plot(np.degrees(steady.steer), ay / G, "o", label="steady states")
left.set_xlabel("steer angle [deg]")
left.set_ylabel("a_y [g]")
left.legend()
right.plot(step.t, np.asarray(step.outputs)[:, 0] / G)
right.set_xlabel("time [s]")
right.set_ylabel("a_y [g] after a 1.5 deg step")
