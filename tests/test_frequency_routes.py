"""The two frequency-response routes agree: exact TF coefficients and the state space's eigendecomposition."""

from __future__ import annotations

import json

import numpy as np
import pytest

from symveh.analysis.frequency import choose_method, frequency_response, frequency_response_data
from symveh.analysis.state_space_frequency import state_space_response
from symveh.errors import SymvehError
from symveh.numeric.systems import state_space_matrices

W = np.geomspace(0.3, 600.0, 9)


def test_state_space_route_equals_coefficient_route(model):
    """Every built-in model: each pair's state-space H equals its exact-coefficient H.

    Large models (more than 40 pairs) are checked on every output of their first
    input, which exercises the numerically evaluated determinants; bicycle and
    four_wheel have defective A (the heading's Jordan block) and take the solves.
    """
    inputs = [model.inputs[0].name] if len(model.inputs) * len(model.outputs) > 40 else None
    G = frequency_response_data(model, inputs=inputs, w=W, method="coefficients")
    exact = G.frdata
    fast = frequency_response_data(model, inputs=inputs, w=W, method="state-space").frdata
    assert np.all(np.isfinite(fast))
    np.testing.assert_allclose(fast, exact, rtol=1e-7, atol=1e-12 * np.max(np.abs(exact)))
    # One pair alone takes the pair's rational form (its residues recombined), not the per-pole basis.
    for k, y in enumerate(G.output_labels):
        one = frequency_response(model, G.input_labels[0], y, W, method="state-space")
        assert one.method == "state-space" and one.num is None
        np.testing.assert_allclose(one.H, exact[k, 0], rtol=1e-7, atol=1e-12 * np.max(np.abs(exact)), err_msg=y)


def test_batch_of_designs_state_space_equals_coefficients(cli):
    """A batch of quarter cars (array parameters) gives the same H by both routes, design by design."""
    from symveh import load_model

    qc = load_model("quarter_car")
    # c_s = 40,000 N s/m overdamps the body: real eigenvalues where the other designs have complex pairs.
    params = {"k_s": np.array([1.0e4, 2.0e4, 4.0e4]), "c_s": np.array([[500.0], [3000.0], [40000.0]])}
    exact = frequency_response(qc, "z_r", "body_acceleration", W, params, method="coefficients")
    fast = frequency_response(qc, "z_r", "body_acceleration", W, params, method="state-space")
    assert fast.H.shape == exact.H.shape == (3, 3, W.size) and fast.num is None
    np.testing.assert_allclose(fast.H, exact.H, rtol=1e-9)
    # Several pairs at once (the per-pole basis, here with patterns of eigenvalues that differ across designs).
    A, B, C, D = state_space_matrices(qc, params)
    many = state_space_response(A, B, C, D, W)
    k = qc.output_index("body_acceleration")
    np.testing.assert_allclose(many[..., k, 0, :], exact.H, rtol=1e-9)


def test_frequency_response_data_holds_the_computed_array():
    """The FRD is built around the response itself (python-control's constructor would copy it)."""
    from symveh import load_model

    G = frequency_response_data(load_model("quarter_car"), w=W)
    assert G.frdata.shape == (len(G.output_labels), 1, W.size) and np.array_equal(G.omega, W)
    reference = frequency_response_data(load_model("quarter_car"), w=W, method="coefficients")
    np.testing.assert_allclose(G.frdata, reference.frdata, rtol=1e-9)
    r = frequency_response(load_model("quarter_car"), "z_r", "z_s", W)
    assert not np.shares_memory(r.to_control().frdata, r.H)  # a result's own array stays its own


def test_critically_damped_smd_takes_the_solves_and_equals_the_closed_form():
    """c = 2 sqrt(k m): A has a double eigenvalue with one eigenvector, so V is singular to rounding.

    The reference is the closed form 1 / (m s^2 + c s + k) and its derivatives
    (velocity s X, acceleration s^2 X); the residue route alone would lose about
    half the digits here.
    """
    m, k = 2.0, 800.0
    c = 2.0 * np.sqrt(k * m)
    A = np.array([[0.0, 1.0], [-k / m, -c / m]])
    B = np.array([[0.0], [1.0 / m]])
    C = np.array([[1.0, 0.0], [0.0, 1.0], [-k / m, -c / m]])
    D = np.array([[0.0], [0.0], [1.0 / m]])
    s = 1j * W
    x = 1.0 / (m * s**2 + c * s + k)
    H = state_space_response(A, B, C, D, W)
    np.testing.assert_allclose(H[:, 0, :], [x, s * x, s**2 * x], rtol=1e-12)
    assert np.linalg.cond(np.linalg.eig(A)[1]) > 1e6


def test_frequency_on_an_undamped_pole_is_unbounded():
    """smd with c = 0 at w = sqrt(k/m): inf, as the coefficient route says."""
    A = np.array([[0.0, 1.0], [-400.0, 0.0]])
    H = state_space_response(A, np.array([[0.0], [1.0]]), np.array([[1.0, 0.0]]), np.zeros((1, 1)), [10.0, 20.0])
    assert np.isinf(H[0, 0, 1]) and np.isclose(H[0, 0, 0], 1.0 / (400.0 - 100.0))


def test_route_rule_and_forced_routes():
    """auto: coefficients for one pair of a small model, the state space for a large one or for many pairs."""
    from symveh import load_model

    smd, car = load_model("smd"), load_model("full_car")
    assert choose_method(smd) == "coefficients" and choose_method(smd, pairs=3) == "state-space"
    assert choose_method(car) == "state-space" and choose_method(car, 1, "coefficients") == "coefficients"
    assert frequency_response(car, "r_fl", "z", W).method == "state-space"
    with pytest.raises(SymvehError, match="unknown frequency-response method 'fast'"):
        frequency_response(smd, "F", "x", W, method="fast")
    with pytest.raises(SymvehError, match="method='coefficients'"):
        frequency_response(car, "r_fl", "z", W).resonances()


def test_bode_method_option(cli):
    """``symveh bode --method state-space`` gives the coefficient route's gains and the same exact resonances."""
    args = ("bode", "quarter_car", "--input", "z_r", "--output", "z_s", "--points", "40", "--json")
    status, out, _ = cli(*args, "--method", "state-space")
    fast = json.loads(out)
    status2, out2, _ = cli(*args, "--method", "coefficients")
    exact = json.loads(out2)
    assert status == status2 == 0 and (fast["method"], exact["method"]) == ("state-space", "coefficients")
    np.testing.assert_allclose(fast["magnitude"], exact["magnitude"], rtol=1e-9)
    np.testing.assert_allclose(fast["phase_deg"], exact["phase_deg"], rtol=1e-9, atol=1e-9)
    assert fast["resonances"] == exact["resonances"] and fast["num"] == exact["num"]
