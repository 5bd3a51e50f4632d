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
import control
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from IPython.display import Math, display

from symveh import derive, load_model, numeric
from symveh.typeset import tex
from symveh.verify import verify

model = load_model("quarter_car")
d = derive(model)

# %% [markdown]
# ## Newton and Lagrange agree

# %%
display(d)  # the Newton equations, typeset, and their agreement with the Lagrange form
assert d.agreement.agree

# %% [markdown]
# ## Matrices and the exact transfer function road -> body

# %%
display(d.linear)  # M, C, K, B0, B1
num, den = d.transfer.get("z_r", "z_s")
display(Math(r"\frac{z_s}{z_r}(s) = " + tex(sp.factor(num.as_expr()) / den.as_expr())))
# Springs in series (REFERENCE R7): the static body rate is k_s k_t / (k_s + k_t).
k_s, k_t = (model.param(n).symbol for n in ("k_s", "k_t"))
assert sp.simplify(1 / d.linear.K.inv()[0, 0] - k_s * k_t / (k_s + k_t)) == 0

# %% [markdown]
# ## Modes at the reference parameters (case R4: 2.704 Hz and 21.97 Hz)

# %%
modes = numeric.modes(model)
display(modes)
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

# %% [markdown]
# ## Springs in series: the ride rate
#
# With the wheel massless, the suspension and tyre springs act in series, so the
# body sits on k_ride = k_s k_t / (k_s + k_t) (REFERENCE R7), and the ride
# frequency sqrt(k_ride / m_s) is a better estimate of the body mode than
# sqrt(k_s / m_s).

# %%
v = verify(model, "ride_rate", "k_s k_t / (k_s + k_t)")
display(v)
assert v.equal
v = verify(model, "ride_rate", "k_s + k_t")  # springs in parallel: the classic slip
display(v)
assert not v.equal

p = model.defaults
k_ride = p["k_s"] * p["k_t"] / (p["k_s"] + p["k_t"])
w_ride, w_body = np.sqrt(k_ride / p["m_s"]), modes.undamped_wn_rad_s[0]
w_susp = np.sqrt(p["k_s"] / p["m_s"])
print(f"ride rate {k_ride:.0f} N/m: sqrt(k_ride/m_s) = {w_ride:.3f} rad/s, sqrt(k_s/m_s) = {w_susp:.3f} rad/s, "
      f"coupled body mode {w_body:.3f} rad/s")
assert np.isclose(w_susp, 18.89, rtol=1e-3)  # R4 uncoupled estimate
assert abs(w_ride - w_body) < 0.2 * abs(w_susp - w_body)  # the series rate is the far better estimate

# %% [markdown]
# ## A ramp input: the road rises 5 cm over 0.5 s, then stays level
#
# While the road rises at a constant rate the masses settle to the same
# vertical speed; nothing then accelerates, so no spring or damper carries a
# force: the suspension travel and tyre deflection return to zero and the body
# follows the road without a lag.  The transients come at the two corners of the
# ramp.

# %%
t = np.linspace(0, 2.0, 4001)
rise, height = 0.5, 0.05
road = np.clip(t / rise, 0, 1) * height
sys = numeric.state_space(model)
resp = control.forced_response(sys, t, road)
out = dict(zip(sys.output_labels, resp.outputs))
during = (t > 0.35) & (t < rise)  # late in the ramp, after the first transient
print("travel late in the ramp: max |travel| =", np.abs(out["travel"][during]).max())
assert np.abs(out["travel"][during]).max() < 0.05 * np.abs(out["travel"]).max()
assert np.isclose(out["z_s"][-1], height, rtol=1e-3) and abs(out["travel"][-1]) < 1e-5
fig, ax = plt.subplots(2, 1, sharex=True)
ax[0].plot(t, 1000 * road, ":", label="road z_r")
ax[0].plot(t, 1000 * out["z_s"], label="body z_s")
ax[0].set_ylabel("[mm]")
ax[0].legend()
ax[1].plot(t, out["body_acceleration"])
ax[1].set_ylabel("body acceleration [m/s^2]")
ax[1].set_xlabel("time [s]")
