"""A user's own model file, written anywhere on disk, works with every command."""

from __future__ import annotations

import json
import textwrap

import numpy as np
import pytest

MODEL_SOURCE = textwrap.dedent('''
    """Two masses in a row on springs, pulled by a force on the second (a user's model)."""

    from symveh import ModelSpec, t

    spec = ModelSpec("two_mass", "Two masses on springs, force on the second", __doc__)
    m1 = spec.param("m1", 2.0, "kg", "first mass")
    m2 = spec.param("m2", 1.0, "kg", "second mass")
    k1 = spec.param("k1", 100.0, "N/m", "spring from ground to mass 1")
    k2 = spec.param("k2", 50.0, "N/m", "spring between the masses")
    c2 = spec.param("c2", 1.0, "N*s/m", "damper between the masses")
    x1 = spec.coordinate("x1", "m", "position of mass 1")
    x2 = spec.coordinate("x2", "m", "position of mass 2")
    F = spec.input("F", "N", "force on mass 2")
    spec.output("x2", x2, "m", "position of mass 2")
    spec.output("stretch", x2 - x1, "m", "stretch of spring 2")
    spec.newton(x1, m1 * x1.diff(t, 2), -k1 * x1 + k2 * (x2 - x1) + c2 * (x2.diff(t) - x1.diff(t)))
    spec.newton(x2, m2 * x2.diff(t, 2), F - k2 * (x2 - x1) - c2 * (x2.diff(t) - x1.diff(t)))
    spec.mass(m1, x1.diff(t))
    spec.mass(m2, x2.diff(t))
    spec.spring(k1, x1)
    spec.spring(k2, x2 - x1)
    spec.damper(c2, x2.diff(t) - x1.diff(t))
    spec.generalized_force(x2, F)


    @spec.check("static_stretch", "a steady force F stretches spring 2 by F/k2")
    def _static(context):
        num, den = context.tf_coefficients("F", "stretch")
        gain = num[-1] / den[-1]
        return abs(gain - 1 / 50.0) < 1e-12, f"static stretch per newton {gain:g} m/N"


    MODEL = spec.build()
''')


@pytest.fixture
def user_model(tmp_path):
    path = tmp_path / "my_rig.py"
    path.write_text(MODEL_SOURCE)
    return path


def test_every_command_runs_on_a_user_model_file(cli, user_model, tmp_path):
    p = str(user_model)
    status, out, _ = cli("show", p)
    assert status == 0 and "two_mass" in out and "agree" in out
    status, out, _ = cli("tf", p, "--input", "F", "--output", "x2", "--json")
    data = json.loads(out)
    # x2/F = (m1 s^2 + c2 s + k1 + k2) / det: the numerator's constant term is k1 + k2.
    assert status == 0 and np.isclose(data["num"][-1], 150.0) and np.isclose(data["den"][0], 2.0)
    status, out, _ = cli("modes", p, "--json")
    assert status == 0 and len(json.loads(out)["undamped_wn_rad_s"]) == 2
    status, out, _ = cli("check", p)
    assert status == 0 and "static_stretch" in out and "0 failed" in out
    status, out, _ = cli("generate", p)
    assert status == 0 and (tmp_path / "generated" / "two_mass.py").is_file()
    status, out, _ = cli("generate", p, "--check")
    assert status == 0
    status, out, _ = cli("show", p, "--format", "latex")
    assert status == 0 and r"\ddot{x}_{1}" in out


def test_a_project_folder_is_found_by_root(cli, user_model, tmp_path):
    project = tmp_path / "project"
    (project / "models").mkdir(parents=True)
    (project / "models" / "two_mass.py").write_text(MODEL_SOURCE)
    status, out, _ = cli("list", "--root", str(project), "--json")
    assert status == 0 and [r["name"] for r in json.loads(out)] == ["two_mass"]
    status, out, _ = cli("generate", "--check", "--root", str(project))
    assert status == 1 and "MISSING" in out
    status, _, _ = cli("generate", "--root", str(project))
    assert status == 0 and (project / "generated" / "two_mass.py").is_file()
    # From inside the project folder, commands act on its models by name.
    status, out, _ = cli("generate", "--check", cwd=project)
    assert status == 0
    status, out, _ = cli("tf", "two_mass", "--input", "F", "--output", "stretch", "--json", cwd=project)
    assert status == 0


def test_a_failing_user_check_makes_check_exit_1(cli, tmp_path):
    path = tmp_path / "wrong.py"
    path.write_text(MODEL_SOURCE.replace("1 / 50.0", "1 / 49.0"))
    status, out, _ = cli("check", str(path))
    assert status == 1 and "FAIL" in out and "static_stretch" in out


def test_a_broken_user_file_gets_one_clear_error(cli, tmp_path):
    path = tmp_path / "broken.py"
    path.write_text("import sympy\nMODEL = 3\n")
    status, _, err = cli("show", str(path))
    assert status == 2 and "defines no MODEL" in err
    path.write_text("this is not python\n")
    status, _, err = cli("show", str(path))
    assert status == 2 and "failed to load" in err and len(err.strip().splitlines()) == 1
