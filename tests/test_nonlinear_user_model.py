"""A user's small nonlinear model: a quarter car on progressive one-sided springs, with gravity.

Two degrees of freedom take the expanded transfer-function route, so this covers
the symbolic transfer functions and generated expanded coefficients at a
numerically solved operating point (the 7-DOF full_car_nl takes the numeric one).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from symveh import load_model, numeric
from symveh.numeric.loader import load_generated

SOURCE = (Path(__file__).parent / "user_models" / "nl_quarter.py").read_text()


@pytest.fixture(scope="module")
def project(tmp_path_factory):
    root = tmp_path_factory.mktemp("nl_project")
    (root / "models").mkdir()
    (root / "models" / "nl_quarter.py").write_text(SOURCE)
    from symveh.codegen.files import generate

    generate(load_model(str(root / "models" / "nl_quarter.py")), root)
    return root


def _model(project):
    return load_model(str(project / "models" / "nl_quarter.py"))


def test_equilibrium_matches_the_closed_form_statics(project):
    model = _model(project)
    p = model.defaults
    q = load_generated(model).static_equilibrium()
    # Each spring carries the weight above it: (k d0 / n) (delta / d0)^n = W.
    def deflection(k, d0, n, weight):
        return d0 * (n * weight / (k * d0)) ** (1 / n)
    tyre = deflection(p["k_t"], p["d_t"], p["n_t"], (p["m_s"] + p["m_u"]) * p["g"])
    spring = deflection(p["k_s"], p["d_s"], p["n_s"], p["m_s"] * p["g"])
    z_u = p["d_t"] - tyre
    z_s = z_u + p["d_s"] - spring
    assert q == pytest.approx([z_s, z_u], abs=1e-12)


def test_linear_model_there_has_the_tangent_rates(project):
    model = _model(project)
    p = model.defaults
    mod = load_generated(model)
    q = mod.static_equilibrium()
    spring = p["d_s"] - (q[0] - q[1])
    tyre = p["d_t"] - q[1]
    k_tan = p["k_s"] * (spring / p["d_s"]) ** (p["n_s"] - 1)
    kt_tan = p["k_t"] * (tyre / p["d_t"]) ** (p["n_t"] - 1)
    K = mod.stiffness_matrix()
    assert K == pytest.approx(np.array([[k_tan, -k_tan], [-k_tan, k_tan + kt_tan]]), rel=1e-12)
    assert mod.damping_matrix()[0, 0] == pytest.approx(p["c_c"])  # compression rate at rest
    # Symbolic (expanded) TF coefficients at the equilibrium: static gain body/road is 1.
    num, den = numeric.tf_coefficients(model, "r", "z_s")
    assert num[-1] / den[-1] == pytest.approx(1.0, rel=1e-12)


def test_every_command_and_check(cli, project):
    path = str(project / "models" / "nl_quarter.py")
    status, out, err = cli("check", path, "--root", str(project))
    assert status == 0, out + err
    status, out, err = cli("tf", path, "--root", str(project), "--input", "r", "--output", "travel", "--json")
    assert status == 0, err
    data = json.loads(out)
    assert data["den_symbolic"] and "OneSidedPower" in data["den_symbolic"]
    status, out, err = cli("modes", path, "--root", str(project), "--set", "m_s=300", "--json")
    assert status == 0, err
    status, out, err = cli("generate", path, "--root", str(project), "--check")
    assert status == 0, out


def test_a_wrong_contact_sign_is_caught_by_the_agreement_check(cli, tmp_path):
    path = tmp_path / "nl_wrong.py"
    path.write_text(SOURCE.replace("N * (z_u - r).diff(q))", "-N * (z_u - r).diff(q))"))
    status, out, _ = cli("check", str(path))
    assert status == 1 and "newton_lagrange" in out and "equation of z_u" in out
