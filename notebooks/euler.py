# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # Explicit Euler against the exact solution: the single and the dual spring-mass-damper
#
# The race-car notes integrate their spring-mass-damper models with explicit
# Euler, as a few lines of MATLAB: the acceleration from the free-body equation,
# then velocity and position stepped forward by `dt`,
#
#     for i = 1:n-1
#         a(i)   = (F - c*v(i) - k*x(i))/m;
#         v(i+1) = v(i) + a(i)*dt;
#         x(i+1) = x(i) + v(i)*dt;
#     end
#
# Here the same loop runs on symveh's models: `smd` (the single
# spring-mass-damper) and `quarter_car` (the dual one, sprung and unsprung mass
# on a road input). In state-space form `x' = A x + B u` one Euler step is
# `x[n+1] = (I + A dt) x[n] + B dt u[n]`. The exact solution for an input that
# is constant over a step comes from the matrix exponential,
# `x[n+1] = e^(A dt) x[n] + A^-1 (e^(A dt) - I) B u`, computed from the augmented
# matrix `[[A, B], [0, 0]] dt`. Euler multiplies each mode by `1 + lambda dt` per
# step where the exact solution multiplies it by `e^(lambda dt)`: it stays bounded
# only while `|1 + lambda dt| <= 1` for every pole `lambda`, that is for
# `dt <= -2 Re(lambda) / |lambda|^2`. The fastest-decaying pole sets the limit.

# %%
import matplotlib.pyplot as plt
import numpy as np
import scipy.linalg
from IPython.display import Math, display

from symveh import derive, load_model, numeric
from symveh.analysis.roads import Step
from symveh.analysis.simulate import simulate_linear


def euler_step_limit(A):
    """Largest dt for which |1 + lambda dt| <= 1 for every eigenvalue of A, and the pole that sets it."""
    lam = np.linalg.eigvals(A)
    lam = lam[np.abs(lam) > 1e-9 * np.max(np.abs(lam))]     # a free mode (lambda = 0) is never the limit
    limits = -2 * lam.real / np.abs(lam) ** 2
    i = int(np.argmin(limits))
    return float(limits[i]), complex(lam[i])


def euler(A, B, u, dt, n):
    """Explicit Euler from rest, the input held at u: x[k+1] = x[k] + dt (A x[k] + B u)."""
    x = np.zeros((n, A.shape[0]))
    for k in range(n - 1):
        x[k + 1] = x[k] + dt * (A @ x[k] + B @ u)
    return x


def exact(A, B, u, dt, n):
    """The exact samples for an input held constant, from expm([[A, B], [0, 0]] dt)."""
    ns, ni = A.shape[0], B.shape[1]
    aug = np.zeros((ns + ni, ns + ni))
    aug[:ns, :ns], aug[:ns, ns:] = A, B
    phi = scipy.linalg.expm(aug * dt)
    Ad, Bd = phi[:ns, :ns], phi[:ns, ns:]
    x = np.zeros((n, ns))
    for k in range(n - 1):
        x[k + 1] = Ad @ x[k] + Bd @ u
    return x


# %% [markdown]
# ## The single spring-mass-damper: m x'' + c x' + k x = F
#
# At the defaults (m = 1 kg, c = 4 N s/m, k = 400 N/m) the poles are
# `-2 +/- 19.9j` rad/s (omega_n = 20 rad/s, zeta = 0.1), so Euler is stable up to
# `dt = 2 zeta / omega_n = 0.01 s`. First the notes' own loop, on a 1 N force step:

# %%
smd = load_model("smd")
display(derive(smd))  # the equation of motion, typeset
display(Math(r"x_{k+1} = x_k + \Delta t\,(A x_k + B u_k), \qquad \text{stable while } |1 + \lambda \Delta t| \le 1 "
             r"\iff \Delta t \le -\frac{2\,\mathrm{Re}\,\lambda}{|\lambda|^2} \text{ for every pole } \lambda"))
p = smd.defaults
m, c, k, F = p["m"], p["c"], p["k"], 1.0
dt, t_end = 1e-3, 2.0
n = int(round(t_end / dt)) + 1
x, v = np.zeros(n), np.zeros(n)
for i in range(n - 1):                      # the MATLAB loop, line by line
    a = (F - c * v[i] - k * x[i]) / m
    v[i + 1] = v[i] + a * dt
    x[i + 1] = x[i] + v[i] * dt

A, B, C, D = numeric.state_space_matrices(smd)
limit, pole = euler_step_limit(A)
wn, zeta = np.sqrt(k / m), c / (2 * np.sqrt(k * m))
print(f"smd poles {np.round(np.linalg.eigvals(A), 4)}; Euler is stable for dt <= {limit:.6g} s "
      f"(set by the pole {pole:.4g}; 2 zeta / omega_n = {2 * zeta / wn:.6g} s)")
assert np.isclose(limit, 2 * zeta / wn, rtol=1e-12)

# The same loop as the state-space step; symveh's own simulation gives the exact samples.
x_ss = euler(A, B, np.array([F]), dt, n)
assert np.allclose(x_ss[:, 0], x, rtol=0, atol=1e-15)
ref = exact(A, B, np.array([F]), dt, n)
run = simulate_linear(smd, Step(height=F), t_end=t_end, dt=dt, outputs=["x"], hold="zoh")
assert np.allclose(run.output("x"), ref[:, 0], rtol=0, atol=1e-12 * np.max(np.abs(ref[:, 0])))
print(f"dt = {dt:g} s: largest Euler error {np.max(np.abs(x - ref[:, 0])):.3e} m on a peak of "
      f"{np.max(ref[:, 0]):.4e} m")

# %% [markdown]
# ## Several steps, either side of the limit
#
# Below the limit the error shrinks in proportion to `dt` (Euler is first order);
# just above it the response grows without bound although the system is damped.

# %%
steps = [1e-3, 2.5e-3, 5e-3, 0.0099, 0.0101, 0.0125]
t_end = 3.0
fig, axes = plt.subplots(len(steps), 1, figsize=(7, 2.0 * len(steps)), sharex=True)
growth = {}
for ax, h in zip(axes, steps):
    n = int(round(t_end / h)) + 1
    t = np.arange(n) * h
    xe, xx = euler(A, B, np.array([F]), h, n)[:, 0], exact(A, B, np.array([F]), h, n)[:, 0]
    radius = max(abs(1 + np.linalg.eigvals(A) * h))
    growth[h] = radius
    err = np.max(np.abs(xe - xx))
    print(f"dt = {h:<7g} |1 + lambda dt| = {radius:.5f}  largest error {err:.3e} m  "
          f"{'stable' if radius <= 1 else 'UNSTABLE'}")
    ax.plot(t, xx, "k", lw=1.5, label="exact (expm)")
    ax.plot(t, xe, "r--", lw=1, label="explicit Euler")
    ax.set_ylim(-0.01, 0.015)
    ax.set_ylabel("x [m]")
    ax.set_title(f"dt = {h:g} s ({'stable' if radius <= 1 else 'unstable'}: |1 + lambda dt| = {radius:.4f})",
                 fontsize=9)
axes[0].legend(fontsize=8)
axes[-1].set_xlabel("time [s]")
fig.tight_layout()
assert all((growth[h] <= 1) == (h <= limit) for h in steps)

# First order: halving dt (well below the limit) halves the error, to within a few per cent.
errors = []
for h in (1e-4, 5e-5):
    n = int(round(1.0 / h)) + 1
    errors.append(np.max(np.abs(euler(A, B, np.array([F]), h, n)[:, 0] - exact(A, B, np.array([F]), h, n)[:, 0])))
print(f"error at dt = 1e-4: {errors[0]:.3e}, at 5e-5: {errors[1]:.3e}, ratio {errors[0] / errors[1]:.3f}")
assert 1.9 < errors[0] / errors[1] < 2.1

# %% [markdown]
# ## The dual spring-mass-damper: the quarter car on a road step
#
# The quarter car's fastest pole is the real, heavily damped one of the tyre and
# the suspension damper (about -318 rad/s at the defaults), not the wheel-hop
# pair: it sets the limit, near 6.3 ms, far below what the body's 3 Hz motion
# would suggest. Just beyond it that real mode is amplified by
# |1 + lambda dt| > 1 at every step and swamps the body motion within the second shown.

# %%
qc = load_model("quarter_car")
A, B, C, D = numeric.state_space_matrices(qc)
states = list(numeric.load_generated(qc).STATES)
limit, pole = euler_step_limit(A)
lam = np.linalg.eigvals(A)
print("quarter car poles:", np.round(lam, 3))
print(f"Euler is stable for dt <= {limit:.6g} s, set by the pole {pole:.5g} "
      f"(for a real pole the limit is 2/|lambda| = {2 / abs(pole):.6g} s)")
assert abs(pole.imag) < 1e-9 and np.isclose(limit, 2 / abs(pole), rtol=1e-12)

height = 0.05                                   # a 5 cm road step
zs = states.index("z_s")
t_end = 1.0
fig, ax = plt.subplots(figsize=(7, 3.5))
results = {}
for h in (1e-4, 1e-3, 0.9 * limit, 1.05 * limit):
    n = int(round(t_end / h)) + 1
    t = np.arange(n) * h
    xe = euler(A, B, np.array([height]), h, n)
    xx = exact(A, B, np.array([height]), h, n)
    radius = max(abs(1 + lam * h))
    results[h] = (radius, np.max(np.abs(xe[:, zs] - xx[:, zs])), np.max(np.abs(xe[:, zs])))
    print(f"dt = {h:.4g} s  |1 + lambda dt| = {radius:.4f}  largest z_s error {results[h][1]:.3e} m  "
          f"largest |z_s| {results[h][2]:.3e} m")
    ax.plot(t, xe[:, zs], lw=1, label=f"Euler dt = {h * 1e3:.3g} ms")
    if h == 1e-4:
        ax.plot(t, xx[:, zs], "k", lw=2, alpha=0.5, label="exact (expm)")
ax.set_ylim(-0.02, 0.12)
ax.set_xlabel("time [s]")
ax.set_ylabel("z_s [m]")
ax.set_title(f"Quarter car, 5 cm road step: Euler is unstable beyond dt = {limit * 1e3:.3g} ms")
ax.legend(fontsize=8)
fig.tight_layout()

stable, unstable = results[0.9 * limit], results[1.05 * limit]
assert stable[0] < 1 < unstable[0]
assert stable[2] < 3 * height and unstable[2] > 1e3 * height   # bounded below the limit, diverging above
assert results[1e-4][1] < 0.01 * height                          # and close to exact at a small step
