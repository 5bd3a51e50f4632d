"""The command line's contract: commands, JSON keys, exit codes, one-line errors."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import MODEL_NAMES, run_symveh


def test_list_names_every_builtin_model(cli):
    status, out, _ = cli("list", "--json")
    assert status == 0
    assert [row["name"] for row in json.loads(out)] == MODEL_NAMES
    status, out, _ = cli("list")
    assert "quarter_car" in out and "smd" in out


@pytest.mark.parametrize("fmt", ["text", "latex", "markdown"])
def test_show_prints_parameters_both_forms_agreement_and_matrices(cli, fmt):
    status, out, _ = cli("show", "quarter_car", "--format", fmt)
    assert status == 0
    assert "agree" in out
    assert "k_s" in out.replace("k_{s}", "k_s")
    if fmt == "latex":
        assert r"\ddot{z}_{s}" in out and r"\begin{align*}" in out
    if fmt == "text":
        assert "Newton form" in out and "Lagrange form" in out and "p_z_u" in out


def test_show_json_has_the_documented_keys(cli):
    status, out, _ = cli("show", "quarter_car", "--json")
    data = json.loads(out)
    assert status == 0
    assert {"parameters", "newton", "lagrange", "agreement", "linear", "state_space"} <= set(data)
    assert set(data["linear"]) >= {"M", "C", "K", "B0", "B1"}
    assert set(data["state_space"]) >= {"A", "B", "C", "D", "states", "inputs", "outputs"}
    assert data["agreement"]["agree"] is True
    assert data["parameters"][0] == {"name": "m_s", "default": 227.0, "unit": "kg", "constraint": "positive",
                                     "description": data["parameters"][0]["description"]}


def test_tf_json_contract(cli):
    status, out, _ = cli("tf", "quarter_car", "--input", "z_r", "--output", "travel", "--json")
    data = json.loads(out)
    assert status == 0
    assert {"num", "den", "num_symbolic", "den_symbolic"} <= set(data)
    p = data["parameters"]
    # Not normalized: the leading coefficient of the denominator is m_s m_u.
    assert np.isclose(data["den"][0], p["m_s"] * p["m_u"])
    assert np.isclose(data["den"][-1], p["k_s"] * p["k_t"])
    # travel/z_r = -(c_t m_s s^3 + k_t m_s s^2)/den: four coefficients, highest power first.
    assert np.allclose(data["num"], [-p["c_t"] * p["m_s"], -p["k_t"] * p["m_s"], 0.0, 0.0])
    import sympy as sp

    assert sp.sympify(data["den_symbolic"]).has(sp.Symbol("m_s"))


def test_tf_set_takes_units(cli):
    status, out, _ = cli("tf", "quarter_car", "--input", "z_r", "--output", "z_s", "--set", "m_s=500lb",
                         "--set", "k_s=462 lbf/inch", "--json")
    data = json.loads(out)
    assert status == 0
    assert np.isclose(data["parameters"]["m_s"], 500 * 0.45359237)
    assert np.isclose(data["den"][0], 500 * 0.45359237 * data["parameters"]["m_u"])


def test_modes_json_contract(cli):
    status, out, _ = cli("modes", "quarter_car", "--json")
    data = json.loads(out)
    assert status == 0
    assert data["coordinates"] == ["z_s", "z_u"]
    assert data["undamped_wn_rad_s"] == sorted(data["undamped_wn_rad_s"])
    assert np.allclose(data["undamped_wn_rad_s"], [16.99, 138.04], rtol=1e-3)  # REFERENCE R4
    assert len(data["mode_shapes"]) == 2 and all(len(s) == 2 for s in data["mode_shapes"])
    assert all(len(p) == 2 for p in data["poles"])
    assert data["wn_rad_s"] == sorted(data["wn_rad_s"]) and len(data["zeta"]) == len(data["poles"])


def test_check_passes_for_every_builtin_model(cli):
    status, out, _ = cli("check", "--json")
    rows = json.loads(out)
    assert status == 0
    assert {r["model"] for r in rows} == set(MODEL_NAMES)
    assert all(r["passed"] for r in rows)
    names = {r["check"] for r in rows}
    assert {"newton_lagrange", "cramer_vs_state_space", "generated_vs_symbolic", "coupled_modes", "ride_rate",
            "omega_n_zeta", "frequency_response"} <= names
    status, out, _ = cli("check", "smd")
    assert status == 0 and "passed, 0 failed" in out


BAD_INPUT = [
    (("show", "no_such_model"), "unknown model 'no_such_model'"),
    (("show", "./missing.py"), "does not exist"),
    (("tf", "quarter_car", "--input", "z_x", "--output", "z_s"), "unknown input 'z_x'"),
    (("tf", "quarter_car", "--input", "z_r", "--output", "nope"), "unknown output 'nope'"),
    (("tf", "quarter_car", "--input", "z_r", "--output", "z_s", "--set", "m_q=3"), "unknown parameter 'm_q'"),
    (("tf", "quarter_car", "--input", "z_r", "--output", "z_s", "--set", "m_s=heavy"), "not a number"),
    (("tf", "quarter_car", "--input", "z_r", "--output", "z_s", "--set", "m_s"), "NAME=VALUE"),
    (("tf", "quarter_car", "--input", "z_r", "--output", "z_s", "--set", "m_s=3 m/s"), "dimension"),
    (("modes", "quarter_car", "--set", "m_s=-500lb"), "breaks its constraint"),
    (("modes", "quarter_car", "--set", "k_s=5 blorbs"), "does not know"),
    (("tf", "quarter_car", "--input", "z_r"), "required"),
    (("show", "quarter_car", "--format", "pdf"), "invalid choice"),
    (("frobnicate",), "invalid choice"),
    (("report", "smd", "--no-checks", "--no-modes", "--no-transfer", "--output", "no_such_folder/smd.md"),
     "the folder no_such_folder does not exist"),
]


@pytest.mark.parametrize(("args", "message"), BAD_INPUT, ids=[" ".join(a) for a, _ in BAD_INPUT])
def test_bad_input_prints_one_line_and_exits_2(cli, args, message):
    status, out, err = cli(*args)
    assert status == 2
    assert message in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_python_dash_m_runs_and_errors_have_no_traceback():
    proc = run_symveh("tf", "quarter_car", "--input", "z_r", "--output", "z_s", "--set", "m_s=-1")
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1
    proc = run_symveh("tf", "smd", "--input", "F", "--output", "x")
    assert proc.returncode == 0
    assert "den = 1*s**2 + 4*s + 400" in proc.stdout and "num = 1\n" in proc.stdout
