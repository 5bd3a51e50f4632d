# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # The nonlinear full car: where does it rest, and what does it do there?
#
# `full_car_nl` keeps gravity, large body angles, progressive one-sided springs
# f(delta) = (k d0 / n) (delta / d0)^n, dampers of 1000 N s/m in compression and 720 in
# rebound, and tyres that leave the road rather than pull it. Its static equilibrium has no
# closed form: symveh solves it numerically and linearizes there.

# %%
import matplotlib.pyplot as plt
import numpy as np
from IPython.display import Math, display

from symveh import derive, equilibrium, load_model, numeric
from symveh.analysis.roads import Bump
from symveh.analysis.simulate import simulate_linear, simulate_nonlinear
from symveh.numeric.loader import load_generated
from symveh.typeset import tex

car = load_model("full_car_nl")
d = derive(car)
display(Math(r"\text{" + d.agreement.describe() + "}"))  # Newton-Euler against Lagrange, large angles and all
display(Math(r"M(q)_{\text{body}} = " + tex(d.newton.mass_matrix[:3, :3])))

# %% [markdown]
# ## The equilibrium at the design load and with 300 kg more

# %%
gen = load_generated(car)
masses = np.array([1500.0, 1650.0, 1800.0])
q = gen.static_equilibrium(m_s=masses)  # vectorized Newton in the generated code
for m, row in zip(masses, q):
    print(f"m_s = {m:6.0f} kg: z = {row[0] * 1e3:7.2f} mm, theta = {np.degrees(row[1]):6.3f} deg")
# At the defaults the car rests at its design position; scipy's root finder agrees elsewhere.
assert np.max(np.abs(q[0])) < 1e-12
direct = equilibrium.solve(d, {"m_s": 1800.0})
assert np.allclose(q[2], list(direct.values()), atol=1e-10)

# %% [markdown]
# ## Progressive springs stiffen the car as it is loaded

# %%
for m in masses:
    modes = numeric.modes(car, {"m_s": m})
    print(f"m_s = {m:6.0f} kg: body modes {np.round(modes.undamped_wn_hz[:3], 3)} Hz")
heave = np.array([numeric.modes(car, {"m_s": m}).undamped_wn_hz[0] for m in masses])
linear = np.array([numeric.modes(car, {"m_s": m, "n_s": 1.0, "n_t": 1.0}).undamped_wn_hz[0] for m in masses])
print("heave [Hz], progressive:", np.round(heave, 4), " linear springs (n = 1):", np.round(linear, 4))
# Both lose frequency with mass, the progressive car less: its springs stiffen as they compress.
assert np.all(np.diff(heave) < 0) and np.all(heave[1:] > linear[1:])

# %% [markdown]
# ## A small bump: nonlinear and linear agree; a big one lifts the front wheels

# %%
fig, axes = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
for ax, height in zip(axes, (0.005, 0.12)):
    bump = Bump(height=height, length=0.4, speed=20.0, start=0.1)
    kw = dict(t_end=1.0, dt=5e-4, outputs=["tyre_force_fl"])
    lin, nl = simulate_linear(car, bump, **kw), simulate_nonlinear(car, bump, **kw)
    ax.plot(lin.t, lin.output("tyre_force_fl"), label="linear")
    ax.plot(nl.t, nl.output("tyre_force_fl"), label="nonlinear")
    ax.set_ylabel(f"tyre force change [N]\n{height * 1e3:.0f} mm bump")
    ax.legend()
axes[-1].set_xlabel("t [s]")
static = gen.outputs(np.concatenate([q[0], np.zeros(7)]), np.zeros(8), np.zeros(8))[list(gen.OUTPUTS).index("tyre_force_fl")]
# The linear tyre pulls the wheel down; the real one cannot: its force never drops below -static.
assert lin.output("tyre_force_fl").min() < -static < nl.output("tyre_force_fl").min() + 1e-6
