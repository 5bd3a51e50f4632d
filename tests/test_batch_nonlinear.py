"""The lock-step trapezoidal integrator of many nonlinear designs against scipy's Radau."""

from __future__ import annotations

import numpy as np
import pytest

from symveh.analysis.batch_nonlinear import simulate_nonlinear_batch
from symveh.analysis.roads import Bump, Step
from symveh.analysis.simulate import simulate_nonlinear
from symveh.errors import SymvehError
from symveh.loader import load_model
from tests.conftest import ROOT

OUTPUTS = ["z", "theta", "travel_fl", "tyre_force_rl", "body_acceleration"]


def test_full_car_nl_over_a_bump_follows_radau_within_a_tenth_of_a_percent_of_the_peak():
    # A 0.1 m bump crossed at 10 m/s (0.05 s on it) with dt = 1 ms (measured: 3e-4 to 7e-4 of the peaks).
    # The second design, a softer damper, runs in the same lock-step batch and must come out different.
    model = load_model("full_car_nl", ROOT)
    bump = Bump(height=0.1, speed=10.0)
    batch = simulate_nonlinear_batch(model, bump, 0.15, dt=1e-3, params={"c_s": np.array([1000.0, 500.0])},
                                     outputs=OUTPUTS)
    assert batch.outputs.shape == (2, 151, len(OUTPUTS))
    radau = simulate_nonlinear(model, bump, 0.15, dt=1e-3, outputs=OUTPUTS)
    peak = np.max(np.abs(radau.outputs), axis=0)
    error = np.max(np.abs(batch.outputs[0] - radau.outputs), axis=0)
    assert np.all(error <= 1e-3 * peak), dict(zip(OUTPUTS, error / peak))
    assert np.max(np.abs(batch.outputs[1] - batch.outputs[0]), axis=0)[2] > 0.05 * peak[2]


def test_inputs_with_steps_are_refused():
    with pytest.raises(SymvehError, match="without steps"):
        simulate_nonlinear_batch(load_model("quarter_car", ROOT), Step(height=0.01), 0.1)
