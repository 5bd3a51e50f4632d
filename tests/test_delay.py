"""Road inputs with wheelbase delays: exact frequency response and Pade approximations."""

from __future__ import annotations

import numpy as np
import pytest

from symveh import SymvehError, load_model
from symveh.delay import delayed_frequency_response, delayed_transfer_function, wheelbase_delays


@pytest.fixture(scope="module")
def half_car():
    return load_model("half_car")


def test_wheelbase_delay_follows_from_the_model(half_car):
    delays = wheelbase_delays(half_car, 20.0, "y_f", "y_r")
    assert delays == {"y_f": 0.0, "y_r": pytest.approx((1.5 + 1.0) / 20.0)}


def test_pade_approaches_the_exact_delay_as_the_order_grows(half_car):
    delays = wheelbase_delays(half_car, 20.0, "y_f", "y_r")
    w = np.linspace(0.5, 30.0, 60)  # up to ~5 Hz, where wT = 3.75 rad
    exact = delayed_frequency_response(half_car, "theta", delays, w)
    errors = []
    for order in (2, 4, 8):
        approx = delayed_transfer_function(half_car, "theta", delays, order)
        assert approx.method == f"pade order {order}" and approx.tf.input_labels == ["road"]
        errors.append(np.max(np.abs(approx.tf(1j * w) - exact)) / np.max(np.abs(exact)))
    assert errors[0] > errors[1] > errors[2] and errors[2] < 1e-3


def test_without_delay_the_response_is_the_sum_of_both_inputs(half_car):
    from symveh import numeric

    w = np.array([1.0, 5.0, 10.0])
    together = delayed_frequency_response(half_car, "z", {"y_f": 0.0, "y_r": 0.0}, w)
    direct = 0
    for u in ("y_f", "y_r"):
        num, den = numeric.tf_coefficients(half_car, u, "z")
        direct = direct + np.polyval(num, 1j * w) / np.polyval(den, 1j * w)
    assert np.allclose(together, direct, rtol=1e-12)
    # Both axles lifted together and slowly: the body rises one for one (b/l + a/l = 1).
    assert delayed_frequency_response(half_car, "z", {"y_f": 0.0, "y_r": 0.0}, np.array([1e-6]))[0] == pytest.approx(1.0)


def test_bad_delays_are_refused(half_car):
    with pytest.raises(SymvehError, match="negative"):
        delayed_transfer_function(half_car, "z", {"y_f": 0.0, "y_r": -0.1})
    with pytest.raises(SymvehError, match="unknown input"):
        delayed_transfer_function(half_car, "z", {"y_x": 0.0})
    with pytest.raises(SymvehError, match="positive"):
        wheelbase_delays(half_car, 0.0, "y_f", "y_r")
