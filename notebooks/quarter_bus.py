# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # The active quarter bus and its transfer functions
#
# REFERENCE model 3: a quarter of a bus body M1 on the suspension (K1, B1), the
# axle M2 on the tyre (K2, B2), an active force U between body and axle and the
# road W.  The transfer functions to the suspension deflection Y1 = X1 - X2 are
#
#     G1 = Y1/U = ((M1 + M2) s^2 + B2 s + K2) / Delta
#     G2 = Y1/W = (-M1 B2 s^3 - M1 K2 s^2) / Delta

# %%
import control
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from IPython.display import Math, display

from symveh import derive, load_model, numeric, s
from symveh.typeset import tex
from symveh.verify import verify

model = load_model("quarter_bus")
d = derive(model)
display(d)  # the Newton equations, typeset, and their agreement with the Lagrange form
assert d.agreement.agree

# %% [markdown]
# ## The textbook transfer functions, verified

# %%
delta = "((M1 s^2 + B1 s + K1)(M2 s^2 + (B1+B2) s + K1 + K2) - (B1 s + K1)^2)"
for target, text in [("tf:U->Y1", f"((M1 + M2) s^2 + B2 s + K2) / {delta}"),
                     ("tf:W->Y1", f"(-M1 B2 s^3 - M1 K2 s^2) / {delta}"),
                     ("dc:U->Y1", "1/K1")]:
    v = verify(model, target, text)
    display(v)
    assert v.equal

num, den = d.transfer.get("U", "Y1")
display(Math(r"\Delta(s) = " + tex(sp.collect(den.as_expr(), s))))

# %% [markdown]
# ## At the reference parameters (case R3)

# %%
_, den_c = numeric.tf_coefficients(model, "U", "Y1")
print("Delta =", den_c)
assert den_c == [800000.0, 38537000.0, 1480857000.0, 1376600000.0, 4e10]  # exact, R3
G1 = numeric.transfer_function(model, "U", "Y1")
G2 = numeric.transfer_function(model, "W", "Y1")
assert np.isclose(control.dcgain(G1), 1.25e-5, rtol=1e-12)  # G1(0) = 1/K1

# %% [markdown]
# ## Open loop: a 10 cm road step
#
# The design requirement is a body oscillation within +/- 5 mm, settled in 5 s.
# Without control the suspension deflection peaks near +82 mm at about 0.59 s
# (R3), so the open loop fails.

# %%
t = np.linspace(0, 5, 5001)
y1 = 0.1 * control.step_response(G2, t).outputs
peak, t_peak = y1.max(), t[y1.argmax()]
print(f"peak of X1 - X2: {1000 * peak:.1f} mm at {t_peak:.3f} s")
assert np.isclose(peak, 0.082, rtol=0.02) and np.isclose(t_peak, 0.59, atol=0.02)
assert np.abs(y1).max() > 0.005  # the requirement is not met open loop

sys = numeric.state_space(model)
x1 = control.forced_response(sys[["X1"], ["W"]], t, 0.1 * np.ones_like(t)).outputs
fig, ax = plt.subplots()
ax.plot(t, 1000 * y1, label="X1 - X2 (suspension deflection)")
ax.plot(t, 1000 * (x1 - 0.1), label="X1 - W (body relative to the road)")
ax.axhline(5, ls=":", c="k")
ax.axhline(-5, ls=":", c="k")
ax.set_xlabel("time [s]")
ax.set_ylabel("[mm]")
ax.legend()
ax.set_title("Quarter bus, open loop, 0.1 m road step")
