# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # Suspension control: PID on the bus, LQR on the quarter car, skyhook semi-active, the three-way comparison
#
# The project's requirement (REFERENCE R3/R8): a 10 cm road step must leave the bus's
# body-to-axle motion Y1 = X1 - X2 within +/- 5 mm and settled within 5 s.  The loop is
# Y1 = G1 U + G2 W with U = -C(s) Y1, so Y1/W = G2 / (1 + C G1); symveh closes it as a
# model of its own, with the gains as symbols.

# %%
import matplotlib.pyplot as plt
import sympy as sp
from IPython.display import Math, display

from symveh import derive, load_model, s
from symveh.analysis.roads import Bump, Step
from symveh.analysis.simulate import simulate_linear, simulate_nonlinear
from symveh.control import PID, SemiActiveSkyhook, Skyhook, close_loop, close_loops, lqr
from symveh.control.compare import Variant, compare, figure, table_csv
from symveh.control.evaluate import evaluate
from symveh.control.requirements import parse_requirement
from symveh.control.tuner import tune
from symveh.typeset import tex

bus = load_model("quarter_bus")
loop = close_loop(bus, PID(Kp=832100, Ki=624075, Kd=208025, Tf=0.01), actuated="U", measured="Y1")
print(loop.law.description)
# The closed-loop characteristic polynomial, exact in the gains and the bus parameters:
display(Math(r"\Delta_{\text{closed}}(s) = " + tex(sp.collect(loop.characteristic_polynomial.as_expr(), s))))
display(derive(loop.model))  # the closed loop is a model: its equations with the PID's internal states
assert loop.derivation.agreement.agree

# %% [markdown]
# ## Stability region
#
# The Routh-Hurwitz (Lienard-Chipart) conditions, with the bus's parameters at their
# values and the gains kept as symbols; every one must be positive.

# %%
conditions = loop.routh_hurwitz()
print(len(conditions), "conditions, e.g.", conditions[5])
print("CTMS-style gains:", loop.stability())
print("negative proportional gain:", loop.stability({"Kp": -1e6})["stable"])

# %% [markdown]
# ## The requirement, measured, and tuned

# %%
units = {y.name: y.unit for y in loop.model.outputs}
reqs = [parse_requirement("step:0.1m Y1 band:5mm settle:5s", units), parse_requirement("step:0.1m U peak:200kN", units)]
ev = evaluate(loop.model, reqs, dt=2e-3)
print("given gains:", [f"{r.text}: {v:.4g} {r.unit}" for r, v in zip(reqs, ev.values[0])], ev.met[0])
result = tune(close_loop(bus, PID(Kp=1e4, Ki=1e4, Kd=1e3, Tf=0.01), "U", "Y1"), reqs,
              {"Kp": (1e4, 1e7), "Ki": (1e4, 1e7), "Kd": (1e3, 1e6)}, candidates=1000, generations=5, dt=2e-3)
print(result.message, {k: f"{v:.4g}" for k, v in result.gains.items()})

run = simulate_linear(loop.model, Step(height=0.1), t_end=6.0, dt=2e-3, params=result.gains, outputs=["Y1"])
open_loop = simulate_linear(bus, Step(height=0.1), t_end=6.0, dt=2e-3, outputs=["Y1"])
fig, ax = plt.subplots(figsize=(7, 3))
ax.plot(open_loop.t, 1e3 * open_loop.output("Y1"), label="open loop")
ax.plot(run.t, 1e3 * run.output("Y1"), label="tuned PID")
ax.axhspan(-5, 5, color="g", alpha=0.1)
ax.set_xlabel("t [s]")
ax.set_ylabel("Y1 [mm]")
ax.legend()

# %% [markdown]
# ## LQR on the quarter car with an active force

# %%
qa = load_model("quarter_car_active")
K = lqr(qa, "U", outputs={"body_acceleration": 1.0, "travel": 1e4, "tyre_deflection": 1e5}, r=1e-8)
active = close_loop(qa, K, "U")
print({k: f"{v:.4g}" for k, v in K.gains.items()})
print("poles:", active.stability()["closed_loop_poles"])

# %% [markdown]
# ## Skyhook semi-active: the MR damper (Spencer et al. 1997) under on/off skyhook

# %%
semi = load_model("quarter_car_semiactive")
bump = Bump(height=0.05, length=0.5, speed=10.0)
sa = simulate_nonlinear(semi, bump, 0.6, 1e-3, outputs=["travel", "damper_force", "command"])
fig, ax = plt.subplots(1, 2, figsize=(9, 3))
ax[0].plot(1e3 * sa.output("travel"), sa.output("damper_force"))
ax[0].set_xlabel("travel [mm]")
ax[0].set_ylabel("damper force [N]")
ax[1].plot(sa.t, sa.output("command"))
ax[1].set_xlabel("t [s]")
ax[1].set_ylabel("command [V]")
fig.tight_layout()

# %% [markdown]
# ## Passive, semi-active, active on the same bump: the quarter car

# %%
rows = compare({"passive": Variant(load_model("quarter_car"), "passive"),
                "MR skyhook": Variant(semi, "semi-active", "damper_force", True),
                "LQR": Variant(active.model, "active", "U")}, bump, 1.0)
print(table_csv(rows))
figure(rows)
order = sorted(rows, key=lambda r: r["body_acc_wk_rms_m_s2"])
print("ranking by weighted body acceleration:", " > ".join(r["kind"] for r in order))
assert [r["kind"] for r in order] == ["active", "semi-active", "passive"]

# %% [markdown]
# ## The full car: a damper or an actuator at every corner
#
# `close_loops` puts one controller on each corner's force `u_fl ... u_rr`, each hooked to
# the body point above its corner (`body_fl = z + a theta + track/2 phi`); the same
# `c_sky`, `c_min`, `c_max` at every corner are one set of parameters.  The controllers run
# as a digital controller does, sampled every millisecond on the exact linear plant.

# %%
car = load_model("full_car")
corners = ("fl", "fr", "rl", "rr")
semi_car = close_loops(car, {f"u_{c}": SemiActiveSkyhook(f"body_{c}", 4000.0, 300.0, 3000.0) for c in corners})
active_car = close_loops(car, {f"u_{c}": Skyhook(f"body_{c}", 4000.0) for c in corners})
display(Math("u_{fl} = " + tex(next(o.expr for o in semi_car.model.outputs if o.name == "u_fl"))))  # the clipped law

# %%
forces, travels = tuple(f"u_{c}" for c in corners), tuple(f"travel_{c}" for c in corners)
car_rows = compare({"passive": Variant(car, "passive"),
                    "clipped skyhook dampers": Variant(semi_car.model, "semi-active", forces, strokes=travels,
                                                       loop=semi_car),
                    "ideal skyhook actuators": Variant(active_car.model, "active", forces, strokes=travels,
                                                       loop=active_car)}, bump, 1.0)
print(table_csv(car_rows))
figure(car_rows)

# %% [markdown]
# On this bump the semi-active dampers take power out of the motion (positive mean power),
# cut the suspension travel and the dynamic tyre load, and leave the weighted body
# acceleration close to passive; the ideal skyhook, which needs an actuator, lowers the body
# acceleration too.  The conclusion "active > semi-active > passive" holds for the raw body
# acceleration on a random road, but not for the Wk-weighted one: see the README.

# %%
passive_row, semi_row, active_row = car_rows
assert semi_row["actuator_mean_power_W"] > 0 and semi_row["travel_rms_m"] < passive_row["travel_rms_m"]
assert active_row["body_acc_wk_rms_m_s2"] < passive_row["body_acc_wk_rms_m_s2"]
