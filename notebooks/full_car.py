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
from IPython.display import Math, display

from symveh import derive, load_model, numeric
from symveh.analysis.roads import Bump
from symveh.analysis.simulate import simulate_linear
from symveh.typeset import tex

car = load_model("full_car")
d = derive(car)
display(d)  # the seven Newton equations, typeset, and their agreement with the Lagrange form
assert d.agreement.agree

# %% [markdown]
# ## Symmetry: roll couples neither to heave nor to pitch

# %%
K = d.linear.K
display(Math(r"K_{\text{body}} = " + tex(K[:3, :3])))
assert K[0, 2] == 0 and K[1, 2] == 0

# %% [markdown]
# ## Modes at the reference parameters

# %%
modes = numeric.modes(car)
display(modes)
# Three body modes below 5 Hz (roll is high: the reference track of 3 m), four wheel-hop modes near 10 Hz.
assert np.sum(modes.undamped_wn_hz < 5) == 3 and np.sum(modes.undamped_wn_hz > 8) == 4

# %% [markdown]
# ## The characteristic polynomial, fully symbolic, and one road-to-heave transfer function

# %%
den = d.transfer.den
print("degree", den.degree(), "with", len(sp.Add.make_args(sp.expand(den.as_expr()))), "terms when expanded")
n, dd = numeric.tf_coefficients(car, "r_fl", "z")
print("z / r_fl numerator: degree", len(n) - 1)
p = numeric.parameter_values(car)
# Static gain: a front-left rise is half a front-axle rise (lever rule b/l) plus pure roll.
assert np.isclose(n[-1] / dd[-1], p["b"] / (2 * (p["a"] + p["b"])), rtol=1e-9)

# %% [markdown]
# ## The same polynomials, nested: eliminate the wheels
#
# Each wheel couples only to the body, so det Z = z_fl z_fr z_rl z_rr det S with
# S = Z_bb - sum_j Z_bj Z_jb / z_j, the body's 3x3 impedance seen through the wheels.

# %%
from symveh.nested import nested_form  # noqa: E402

nf = nested_form(d.linear, car)
display(Math(r"S_{z z}(s) = " + tex(nf.S[0, 0])))
nested = nf.characteristic()
print(sp.count_ops(nested), "operations nested against", sp.count_ops(den.as_expr()), "expanded")
# Exact: equal at a random rational point, and roll stays decoupled in S.
point = {q: sp.Rational(k + 3, 7) for k, q in enumerate(sorted(den.free_symbols | {sp.Symbol("s")}, key=str))}
assert nested.xreplace(point) == den.as_expr().xreplace(point) and nf.S[0, 2] == 0
G = nf.transfer("r_fl", "z")
print("z / r_fl nested:", sp.count_ops(G), "operations")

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

# %% [markdown]
# ## The same bump crossed at 30 degrees: the right wheels meet it track tan(30 deg) / V later
#
# Square on, the symmetric car does not roll; obliquely it does.

# %%
from symveh.analysis.roads import apply_excitation  # noqa: E402

bump = Bump(height=0.05, length=0.5, speed=10.0, start=0.5)
oblique = apply_excitation(car, bump, p, angle=np.radians(30.0))
print(oblique.describe())
square = simulate_linear(car, bump, t_end=2.0, outputs=["phi"])
skew = simulate_linear(car, oblique, t_end=2.0, outputs=["phi"])
plt.figure(figsize=(7, 2.5))
plt.plot(skew.t, skew.output("phi"), label="30 deg")
plt.plot(square.t, square.output("phi"), label="square on")
plt.ylabel("phi [rad]")
plt.legend()
assert np.max(np.abs(square.output("phi"))) < 1e-12 < 1e-3 < np.max(np.abs(skew.output("phi")))
