# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # The quarter car, from free-body equations to modes
#
# The dual spring-mass-damper of REFERENCE model 2: the sprung mass (a quarter of
# the body) on the suspension, the unsprung mass on the tyre, driven by the road.

# %%
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from sympy.physics.vector.printing import vlatex

from symveh import derive, load_model, numeric

model = load_model("quarter_car")
d = derive(model)

# %% [markdown]
# ## Newton and Lagrange agree

# %%
for eq in model.newton:
    print(f"{eq.body}:  ${vlatex(eq.lhs)} = {vlatex(eq.rhs)}$")
print(d.agreement.describe())
assert d.agreement.agree

# %% [markdown]
# ## Matrices and the exact transfer function road -> body

# %%
print("M =", d.linear.M, "\nC =", d.linear.C, "\nK =", d.linear.K)
num, den = d.transfer.get("z_r", "z_s")
print("z_s/z_r =", sp.factor(num.as_expr()), "/ (", den.as_expr(), ")")
# Springs in series (REFERENCE R7): the static body rate is k_s k_t / (k_s + k_t).
k_s, k_t = (model.param(n).symbol for n in ("k_s", "k_t"))
assert sp.simplify(1 / d.linear.K.inv()[0, 0] - k_s * k_t / (k_s + k_t)) == 0

# %% [markdown]
# ## Modes at the reference parameters (case R4: 2.704 Hz and 21.97 Hz)

# %%
modes = numeric.modes(model)
print("undamped:", np.round(modes.undamped_wn_hz, 3), "Hz")
assert np.allclose(modes.undamped_wn_hz, [2.704, 21.97], rtol=1e-3)

# %% [markdown]
# ## Transmissibility |z_s/z_r| over frequency, from the generated coefficients

# %%
f = np.geomspace(0.05, 60, 400)
num_c, den_c = numeric.tf_coefficients(model, "z_r", "z_s")
gain = np.abs(np.polyval(num_c, 2j * np.pi * f) / np.polyval(den_c, 2j * np.pi * f))
fig, ax = plt.subplots()
ax.loglog(f, gain)
ax.set_xlabel("frequency [Hz]")
ax.set_ylabel("|z_s / z_r|")
ax.set_title("Quarter car transmissibility")
assert np.isclose(gain[0], 1.0, rtol=1e-2)  # the body follows a slow road
print("peak gain", gain.max().round(3), "at", f[gain.argmax()].round(2), "Hz")
