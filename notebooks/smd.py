# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # The spring-mass-damper and the damping-ratio sweep
#
# REFERENCE model 1: m x'' + c x' + k x = F(t), with omega_n = sqrt(k/m) and
# zeta = c / (2 sqrt(k m)).  We derive it, check the textbook formulas with
# `symveh.verify`, and sweep zeta over 0.1, 0.3, 0.5, 1 and 2.

# %%
import control
import matplotlib.pyplot as plt
import numpy as np
from IPython.display import display

from symveh import derive, load_model, numeric
from symveh.verify import verify

model = load_model("smd")
d = derive(model)
display(d)  # the Newton equations, typeset, and their agreement with the Lagrange form
assert d.agreement.agree

# %% [markdown]
# ## The hand results, verified against the derivation

# %%
for target, text in [("wn", "sqrt(k/m)"), ("zeta", "c/(2 sqrt(k m))"), ("tf:F->x", "1/(m s^2 + c s + k)"),
                     ("charpoly", "s^2 + 2 (c/(2 sqrt(k m))) sqrt(k/m) s + k/m")]:  # s^2 + 2 zeta wn s + wn^2
    v = verify(model, target, text)
    display(v)
    assert v.equal

# %% [markdown]
# ## Step responses for zeta = 0.1, 0.3, 0.5, 1, 2
#
# The force step is scaled by k so that every response settles at 1.  For an
# underdamped system the textbook gives the overshoot exp(-zeta pi / sqrt(1 - zeta^2))
# and the peak time pi / omega_d; a critically damped or overdamped one never
# overshoots.

# %%
p = model.defaults
wn = np.sqrt(p["k"] / p["m"])
t = np.linspace(0, 3.0, 6001)
fig, ax = plt.subplots()
for zeta in (0.1, 0.3, 0.5, 1.0, 2.0):
    c = 2 * zeta * np.sqrt(p["k"] * p["m"])
    G = numeric.transfer_function(model, "F", "x", {"c": c})
    y = p["k"] * control.step_response(G, t).outputs
    ax.plot(t, y, label=f"zeta = {zeta}")
    overshoot = y.max() - 1
    if zeta < 1:
        wd = wn * np.sqrt(1 - zeta**2)
        assert np.isclose(overshoot, np.exp(-zeta * np.pi / np.sqrt(1 - zeta**2)), rtol=1e-3), zeta
        assert np.isclose(t[y.argmax()], np.pi / wd, atol=2 * (t[1] - t[0])), zeta
        print(f"zeta {zeta}: overshoot {overshoot:.4f}, peak time {t[y.argmax()]:.4f} s (pi/wd = {np.pi / wd:.4f})")
    else:
        assert overshoot < 1e-6, zeta
        print(f"zeta {zeta}: no overshoot; value at 3 s {y[-1]:.4f}")
    if zeta < 1:  # the poles carry the damping ratio we set
        assert np.allclose(numeric.modes(model, {"c": c}).zeta, zeta, rtol=1e-9)
ax.set_xlabel("time [s]")
ax.set_ylabel("k x / F")
ax.legend()
ax.set_title("Spring-mass-damper step responses")

# %% [markdown]
# ## Frequency response against the closed form |G| = 1/sqrt((k - m w^2)^2 + (c w)^2)

# %%
w = np.geomspace(0.1, 10, 300) * wn
num, den = numeric.tf_coefficients(model, "F", "x")
g = np.polyval(num, 1j * w) / np.polyval(den, 1j * w)
closed = 1 / np.sqrt((p["k"] - p["m"] * w**2) ** 2 + (p["c"] * w) ** 2)
assert np.allclose(np.abs(g), closed, rtol=1e-12)
fig, ax = plt.subplots()
ax.loglog(w / wn, np.abs(g) * p["k"])
ax.set_xlabel("w / omega_n")
ax.set_ylabel("k |x / F|")
