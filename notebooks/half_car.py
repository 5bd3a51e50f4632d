# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # Half car in heave and pitch, and the coordinate change to two quarter cars
#
# REFERENCE model 4: body mass m and pitch inertia J_y on front and rear springs
# and dampers straight to the road, a and b from the CG to the axles.

# %%
import control
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from IPython.display import display

from symveh import derive, load_model, numeric
from symveh.verify import verify

model = load_model("half_car")
d = derive(model)
display(d)  # the Newton equations, typeset, and their agreement with the Lagrange form
assert d.agreement.agree
display(d.linear)  # M, C, K, B0, B1

# %% [markdown]
# ## Bounce and pitch frequencies (Gillespie), verified symbolically
#
# alpha = (k_f + k_r)/m, beta = (k_r b - k_f a)/m, gamma = (k_f a^2 + k_r b^2)/J_y and
# w^2 = (alpha + gamma)/2 -/+ sqrt((alpha - gamma)^2/4 + beta^2 m/J_y).

# %%
alpha, beta, gamma = "(k_f + k_r)/m", "(k_r b - k_f a)/m", "(k_f a^2 + k_r b^2)/J_y"
root = f"sqrt((({alpha}) - ({gamma}))^2/4 + ({beta})^2 m/J_y)"
for i, sign in enumerate("-+"):
    v = verify(model, f"wn:{i}", f"sqrt((({alpha}) + ({gamma}))/2 {sign} {root})")
    display(v)
    assert v.equal

# %% [markdown]
# ## Case R1: modes at the reference parameters

# %%
modes = numeric.modes(model)
display(modes)  # undamped modes with their shapes, and the damped poles
assert np.allclose(modes.undamped_wn_rad_s, [5.14026, 6.52516], rtol=1e-5)
ratios = modes.mode_shapes[:, 0] / modes.mode_shapes[:, 1]  # Z/Theta, m/rad
assert np.allclose(np.abs(ratios), [2.0963, 0.5963], rtol=1e-4) and ratios[0] * ratios[1] < 0
assert np.allclose(sorted(modes.poles, key=lambda p: (abs(p), p.imag)),
                   [-1.3211 - 4.9676j, -1.3211 + 4.9676j, -2.1289 - 6.1681j, -2.1289 + 6.1681j], atol=1e-4)

# %% [markdown]
# ## Case R2: exact transfer functions

# %%
num, den = numeric.tf_coefficients(model, "y_f", "z")
assert den == [5e6, 3.45e7, 4.0125e8, 1.125e9, 5.625e9]
assert num == [7.5e6, 9.75e7, 4.5e8, 2.25e9]
num, _ = numeric.tf_coefficients(model, "y_r", "theta")
assert num == [-6e6, -8.25e7, -4.5e8, -2.25e9]
print("Delta(s) =", den)

# %% [markdown]
# ## Two coupled quarter cars: contact coordinates
#
# z_f = z + a theta, z_r = z - b theta, so [z, theta] = T [z_f, z_r] with
# T = [[b, a], [1, -1]] / l.  In these coordinates M' = T^T M T and K' = T^T K T:
# the springs become diagonal, and the masses decouple exactly when J_y = m a b
# (the dynamic index J_y / (m a b) equals 1).

# %%
m, J_y, a, b, k_f, k_r = (model.param(n).symbol for n in ("m", "J_y", "a", "b", "k_f", "k_r"))
l_ = a + b
T = sp.Matrix([[b, a], [1, -1]]) / l_
Mc = (T.T * d.linear.M * T).applyfunc(sp.factor)
Kc = (T.T * d.linear.K * T).applyfunc(sp.factor)
print("M' =", Mc, "\nK' =", Kc)
assert Kc == sp.diag(k_f, k_r)
assert sp.factor(Mc[0, 1]) == sp.factor((m * a * b - J_y) / l_**2)
assert Mc.subs(J_y, m * a * b).applyfunc(sp.simplify).is_diagonal()
# Each end then is a quarter car of mass m b / l (front) or m a / l (rear) on its own spring.
assert sp.simplify(Mc.subs(J_y, m * a * b)[0, 0] - m * b / l_) == 0
p = model.defaults
print("dynamic index J_y/(m a b) =", p["J_y"] / (p["m"] * p["a"] * p["b"]))

# %% [markdown]
# ## A 5 cm bump at 20 m/s: the rear wheel meets it l/V later

# %%
V, bump_len = 20.0, 0.5
t = np.linspace(0, 3, 3001)
delay = (p["a"] + p["b"]) / V


def bump(time):
    x = V * time
    return np.where((x > 0) & (x < bump_len), 0.05 * (1 - np.cos(2 * np.pi * x / bump_len)) / 2, 0.0)


u = np.vstack([bump(t), bump(t - delay)])
sys = numeric.state_space(model)
resp = control.forced_response(sys, t, u)
z, theta = resp.outputs[0], resp.outputs[1]
fig, ax = plt.subplots(2, 1, sharex=True)
ax[0].plot(t, 1000 * u[0], ":", label="road, front")
ax[0].plot(t, 1000 * z, label="heave z")
ax[0].set_ylabel("[mm]")
ax[0].legend()
ax[1].plot(t, np.degrees(theta))
ax[1].set_ylabel("pitch [deg]")
ax[1].set_xlabel("time [s]")
assert abs(z[-1]) < 1e-3 and abs(theta[-1]) < 1e-3  # the body settles after the bump
assert theta[t < delay].max() > 0  # the front rises first: nose-up pitch
