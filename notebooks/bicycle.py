# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # The bicycle model: derivatives, stability factor, corner entry
#
# REFERENCE model 7 in the derivative notation of Milliken & Milliken (cornering
# stiffnesses negative). The six stability and control derivatives are derived
# from the model's free-body equations, not typed in.

# %%
import math

import matplotlib.pyplot as plt
import numpy as np
from IPython.display import Latex, display

from symveh import load_model
from symveh.handling.derivatives import handling_model
from symveh.handling.steady import steady_state
from symveh.handling.transient import step_steer

bike = load_model("bicycle")
h = handling_model(bike)
display(Latex(h.latex()))  # the stability and control derivatives, typeset

# %% [markdown]
# ## Case R5: neutral steer, entered in imperial units

# %%
R5 = {"a": "5 ft", "b": "5 ft", "C_F": "-630 lbf/deg", "C_R": "-630 lbf/deg", "m": "60 slug", "I_z": "600 slug*ft**2"}
for v_ft in (50, 88, 120):
    res = steady_state(bike, [v_ft * 0.3048], R5).results[0]
    print(f"V = {v_ft:3d} ft/s: r/delta = {res.r_per_delta:.4f} 1/s, beta/delta = {res.beta_per_delta:+.4f}")
res = steady_state(bike, [88 * 0.3048], R5).results[0]
assert math.isclose(res.r_per_delta, 8.8, rel_tol=1e-4)  # neutral steer: r/delta = V/l
assert math.isclose(res.beta_per_delta, -0.1436, rel_tol=2e-3)

# %% [markdown]
# ## Case R6: stability factor and the critical speed, front stiffness 70 / 100 / 130 %

# %%
speeds = np.arange(0, 80.1, 2) / 3.6
fig, ax = plt.subplots()
for factor in (0.7, 1.0, 1.3):
    sweep = steady_state(bike, speeds, {"C_F": -600 * factor * 180 / math.pi, "C_R": -600 * 180 / math.pi})
    kind = f"characteristic {sweep.characteristic_speed * 3.6:.0f} km/h" if sweep.characteristic_speed else \
        f"critical {sweep.critical_speed * 3.6:.0f} km/h"
    print(f"C_F x {factor}: K = {sweep.K:+.3e} s^2/m^2, {sweep.understeer_gradient_deg_per_g:+.2f} deg/g, {kind}")
    assert math.isclose(sweep.K, sweep.K_weights) and math.isclose(sweep.K, sweep.K_derivatives)
    gains = [r.curvature_per_delta if r.stable else np.nan for r in sweep.results]
    ax.plot(speeds * 3.6, gains, label=f"C_F x {factor}")
ax.set_xlabel("V [km/h]")
ax.set_ylabel("(1/R)/delta [1/m per rad] (stable part)")
ax.legend()

# %% [markdown]
# ## Corner entry: a 1 degree steer step at three speeds

# %%
runs = step_steer(bike, [8.0, 12.0, 16.0], delta=math.radians(1), t_end=6.0,
                  overrides={"C_F": "-400 N/deg", "C_R": "-600 N/deg"})
fig, axes = plt.subplots(1, 3, figsize=(12, 3.5))
for run in runs:
    for ax, name in zip(axes, ("r", "beta", "a_y")):
        ax.plot(run.t, run.outputs[name], label=f"V = {run.V:g} m/s")
        ax.set_title(name)
axes[0].legend()
final = steady_state(bike, [16.0], {"C_F": "-400 N/deg", "C_R": "-600 N/deg"}).results[0]
# After 6 s the yaw rate has settled to its steady-state value within 1 %.
assert math.isclose(runs[-1].outputs["r"][-1], final.r_per_delta * math.radians(1), rel_tol=1e-2)
