# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # The full car: 7 degrees of freedom, four roads, four actuators
#
# REFERENCE model 6. Body heave z, pitch theta (nose-up) and roll phi (left side up),
# four unsprung masses; a body point at (x, y) moves z + x theta + y phi.

# %%
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

from symveh import derive, load_model, numeric
from symveh.analysis.roads import Bump
from symveh.analysis.simulate import simulate_linear

car = load_model("full_car")
d = derive(car)
print(d.agreement.describe())
assert d.agreement.agree

# %% [markdown]
# ## Symmetry: roll couples neither to heave nor to pitch

# %%
K = d.linear.K
sp.pprint(K[:3, :3])
assert K[0, 2] == 0 and K[1, 2] == 0

# %% [markdown]
# ## Modes at the reference parameters

# %%
modes = numeric.modes(car)
for wn, shape in zip(modes.undamped_wn_hz, modes.mode_shapes):
    print(f"{wn:7.3f} Hz  " + "  ".join(f"{c}={v:+.3f}" for c, v in zip(modes.coordinates, shape)))
# Three body modes below 5 Hz (roll is high: the reference track of 3 m), four wheel-hop modes near 10 Hz.
assert np.sum(modes.undamped_wn_hz < 5) == 3 and np.sum(modes.undamped_wn_hz > 8) == 4

# %% [markdown]
# ## The characteristic polynomial, fully symbolic, and one road-to-heave transfer function

# %%
den = d.transfer.den
print("degree", den.degree(), "with", len(sp.Add.make_args(sp.expand(den.as_expr()))), "terms when expanded")
num, _ = d.transfer.get("r_fl", "z")
print("z / r_fl numerator: degree", num.degree())
n, dd = numeric.tf_coefficients(car, "r_fl", "z")
p = numeric.parameter_values(car)
# Static gain: a front-left rise is half a front-axle rise (lever rule b/l) plus pure roll.
assert np.isclose(n[-1] / dd[-1], p["b"] / (2 * (p["a"] + p["b"])), rtol=1e-9)

# %% [markdown]
# ## Driving over a bump at 10 m/s: the rear wheels meet it (a + b)/V later

# %%
run = simulate_linear(car, Bump(height=0.05, length=0.5, speed=10.0, start=0.5), t_end=2.0,
                      outputs=["z", "theta", "seat_acceleration"])
fig, axes = plt.subplots(3, 1, sharex=True, figsize=(7, 6))
for ax, name in zip(axes, run.output_names):
    ax.plot(run.t, run.output(name))
    ax.set_ylabel(name)
axes[-1].set_xlabel("t [s]")
theta = run.output("theta")
# Nose up first (front wheels), then nose down when the rear wheels arrive 0.31 s later.
assert theta[run.t < 0.75].max() > 0 and theta[(run.t > 0.8) & (run.t < 1.1)].min() < 0
