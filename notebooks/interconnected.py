# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # Interconnected suspensions: anti-roll bars and a front-rear (Hydrolastic) interconnection
#
# An anti-roll bar joins the left and right units of an axle; a front-rear
# interconnection joins the front and rear units of a side (a displacer at each,
# one fluid volume).  Both are `symveh.elements.interconnect.Interconnection`s:
# a rate against the sum of the two travels and one against their difference,
# rates at the wheels, `V = k_sum (x1 + x2)^2 / 4 + k_diff (x1 - x2)^2 / 4`.
# A bar is `k_sum = 0`, `k_diff = k_arb`.

# %%
import matplotlib.pyplot as plt
import numpy as np
from IPython.display import display

from symveh import derive, load_model, numeric
from symveh.analysis.interconnection_design import (
    bar_rates_for_front_share,
    body_modes,
    interconnection_for_frequency_ratio,
    ride_comparison,
)
from symveh.analysis.roads import parse_road
from symveh.elements.roll_stiffness import axle_roll_stiffness, front_roll_share

# %% [markdown]
# ## Roll stiffness with bars: 75 % at the front
#
# An axle's roll stiffness is `(k_s + k_arb) t^2 / 2` [N m/rad]
# (`symveh.elements.roll_stiffness`, the one definition the cornering load
# transfer uses too).  The full car's springs alone put a share of
# k_sf / (k_sf + k_sr) at the front; the smallest bar that makes it 75 % goes
# on the front axle only.

# %%
car = load_model("full_car")
p = car.defaults
share0 = front_roll_share(axle_roll_stiffness(p["k_sf"], p["track"]), axle_roll_stiffness(p["k_sr"], p["track"]))
design = bar_rates_for_front_share(0.75, p["k_sf"], p["k_sr"], p["track"], p["track"])
print(f"springs alone: {share0:.1%} at the front; bars k_arb_f = {design.k_arb_f:.0f} N/m, "
      f"k_arb_r = {design.k_arb_r:.0f} N/m give {design.front_share:.1%}")
assert abs(design.front_share - 0.75) < 1e-12 and design.k_arb_r == 0

bars = {"k_arb_f": design.k_arb_f, "k_arb_r": design.k_arb_r}
without, with_bars = numeric.modes(car), numeric.modes(car, bars)
roll = int(np.argmax(np.abs(with_bars.mode_shapes[:, 2])))
print(f"roll mode {without.undamped_wn_hz[roll]:.3f} Hz without bars, {with_bars.undamped_wn_hz[roll]:.3f} Hz with")
# With rigid tyres the roll frequency is sqrt(K_phi / I_roll).
stiff = numeric.modes(car, {**bars, "k_t": 1e5 * p["k_t"]})
closed = np.sqrt(design.roll_stiffness / p["I_roll"])
assert abs(stiff.undamped_wn_rad_s[roll] / closed - 1) < 1e-4
# The bars leave heave and pitch alone.
assert np.allclose(without.undamped_wn_rad_s[:2], with_bars.undamped_wn_rad_s[:2], rtol=1e-9)

# %% [markdown]
# ## Heave and pitch of the bicycle model
#
# `heave_pitch`: the body on one spring per axle.  With equal rates about a
# central CG (its defaults) the modes are pure heave and pure pitch; move the
# CG and they become a "pitchy heave" (node beyond the radius of gyration) and a
# "heavy pitch" (node within it).

# %%
hp = load_model("heave_pitch")
display(derive(hp))  # heave and pitch of the body on its two springs, typeset
display(derive(hp).linear)
assert derive(hp).agreement.agree
for label, extra in (("ideal", {}), ("CG forward", {"a": 1.0, "b": 1.5})):
    q = {**hp.defaults, **extra}
    modes = body_modes(q["m"], q["I_y"], q["a"], q["b"], q["k_f"], q["k_r"])
    print(f"{label:>10}: heave-like {modes.heave_rad_s / (2 * np.pi):.3f} Hz (node {modes.heave_node:+.2f} m), "
          f"pitch-like {modes.pitch_rad_s / (2 * np.pi):.3f} Hz (node {modes.pitch_node:+.2f} m), "
          f"r_y = {np.sqrt(q['I_y'] / q['m']):.2f} m")
    got = numeric.modes(hp, extra).undamped_wn_rad_s
    assert np.allclose(got, np.sort([modes.heave_rad_s, modes.pitch_rad_s]), rtol=1e-10)

# %% [markdown]
# ## An interconnection for a pitch/heave frequency ratio, keeping the heave frequency
#
# Added stiffness never lowers a frequency, so the design scales the corner
# springs and lets the interconnection carry the rest: a softer pitch takes a
# sum rate (the Hydrolastic way: the fluid gives back the heave stiffness the
# softer corners lose), a stiffer pitch a difference rate.

# %%
q = hp.defaults
ratios = [0.7, 0.85, 1.0, 1.2, 1.4]
designs = [interconnection_for_frequency_ratio(r, q["m"], q["I_y"], q["a"], q["b"], q["k_f"], q["k_r"]) for r in ratios]
for r, d in zip(ratios, designs):
    print(f"ratio {r:4.2f}: k_f = k_r = {d.k_f:7.0f}, k_ic_sum = {d.k_ic_sum:7.0f}, k_ic_diff = {d.k_ic_diff:7.0f} N/m; "
          f"heave {d.modes.heave_rad_s:.4f} rad/s, pitch {d.modes.pitch_rad_s:.4f} rad/s")
    assert abs(d.modes.ratio / r - 1) < 1e-8
fig, ax = plt.subplots(figsize=(6, 3))
ax.plot(ratios, [d.k_ic_sum for d in designs], "o-", label="k_ic_sum (heave)")
ax.plot(ratios, [d.k_ic_diff for d in designs], "s-", label="k_ic_diff (pitch)")
ax.plot(ratios, [d.k_f for d in designs], "^-", label="corner springs k_f = k_r")
ax.set_xlabel("pitch / heave frequency")
ax.set_ylabel("rate at the wheels [N/m]")
ax.legend()

# %% [markdown]
# ## Ride on an ISO road: independent against interconnected
#
# `half_car_interconnected` (4 DOF, wheels and tyres) on an ISO 8608 class C road
# at 20 m/s, the rear axle driven (a + b)/V after the front one.  Its defaults
# move a third of the corner rate into the fluid's heave rate: the same heave
# stiffness as the independent car (`half_car_4dof`), a softer pitch.

# %%
half = load_model("half_car_interconnected")
road = parse_road("iso:C,speed=20")
independent = {"k_f": 30000.0, "k_r": 30000.0, "k_ic_sum": 0.0}
table = ride_comparison(half, {"independent": independent, "interconnected": {}}, road,
                        ["rms:body_acceleration", "wk:body_acceleration", "rms:pitch_acceleration",
                         "rms:front_travel", "rms:rear_travel", "tyre_load:front_tyre_deflection"], points=2000)
print(table.describe())
assert table.values["interconnected"]["rms:pitch_acceleration"] < table.values["independent"]["rms:pitch_acceleration"]
