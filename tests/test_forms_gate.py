"""Numbers only from models whose Newton and Lagrange forms agree (or when told otherwise).

A model whose two forms disagree, or that declares only the Newton form, is
recorded as such in its generated module; numeric commands refuse it with exit
status 1 and one line naming the problem unless ``--unchecked-forms`` is given,
and the Python API warns.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from conftest import MODEL_NAMES, ROOT

from symveh import derive, load_model
from symveh.numeric import load_generated, modes
from symveh.numeric.forms import UncheckedFormsError, UncheckedFormsWarning, require_cross_checked

HEAD = '''from symveh import ModelSpec, t
spec = ModelSpec("{name}", "One mass on a spring")
m = spec.param("m", 1.0, "kg", "mass")
k = spec.param("k", 100.0, "N/m", "stiffness")
x = spec.coordinate("x", "m", "position")
F = spec.input("F", "N", "force")
spec.output("x", x, "m", "position")
spec.newton(x, m * x.diff(t, 2), -k * x + F, body="mass")
'''
#: The Lagrange side of each case: the spring's rate doubled (a wrong hand derivation), or none at all.
CASES = {
    "wrong_spring": "spec.mass(m, x.diff(t))\nspec.spring(2 * k, x)\nspec.generalized_force(x, F)\n",
    "newton_only": "",
}


@pytest.fixture(scope="module")
def unchecked(tmp_path_factory):
    """Model files, by case name, whose forms disagree or cannot be compared."""
    folder = tmp_path_factory.mktemp("unchecked")
    paths = {}
    for name, lagrange in CASES.items():
        paths[name] = folder / f"{name}.py"
        paths[name].write_text(HEAD.format(name=name) + lagrange + "MODEL = spec.build()\n")
    return paths


def test_the_derivation_names_the_disagreeing_term_and_the_missing_side(unchecked):
    wrong = derive(load_model(str(unchecked["wrong_spring"]))).agreement
    assert wrong.status == "disagree" and not wrong.agree
    # Newton -k x, Lagrange -2 k x: the difference is +k x, residual-wise -k*x(t).
    assert "equation of x" in wrong.describe() and "k*x(t)" in wrong.describe()
    alone = derive(load_model(str(unchecked["newton_only"]))).agreement
    assert alone.status == "newton only" and not alone.agree
    assert "only its Newton equations" in alone.describe()


def test_every_shipped_module_records_agreeing_forms():
    for name in MODEL_NAMES:
        module = load_generated(load_model(name, ROOT))
        assert (module.FORMS, module.FORMS_DETAIL) == ("agree", derive(load_model(name, ROOT)).agreement.describe())


@pytest.mark.parametrize("case", sorted(CASES))
@pytest.mark.parametrize("command", [["modes"], ["tf", "--input", "F", "--output", "x"], ["bode", "--input", "F", "--output", "x", "--json"]])
def test_numeric_commands_refuse_an_unchecked_model(cli, unchecked, case, command):
    status, out, err = cli(command[0], str(unchecked[case]), *command[1:])
    assert status == 1 and out == ""
    assert len(err.strip().splitlines()) == 1 and "--unchecked-forms" in err
    assert ("disagree" in err) == (case == "wrong_spring")


def test_the_flag_uses_the_model_anyway_and_check_still_fails(cli, unchecked):
    status, out, _ = cli("modes", str(unchecked["wrong_spring"]), "--unchecked-forms", "--json")
    assert status == 0 and '"undamped_wn_rad_s"' in out
    status, out, _ = cli("check", str(unchecked["newton_only"]))
    assert status == 1 and "newton_lagrange" in out and "only its Newton equations" in out


def test_the_python_api_warns_and_the_gate_refuses(unchecked):
    model = load_model(str(unchecked["wrong_spring"]))
    with pytest.warns(UncheckedFormsWarning, match="disagree"):
        module = load_generated(model)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UncheckedFormsWarning)
        # The Newton form is what the numbers come from: sqrt(k/m) = 10 rad/s.
        assert np.allclose(modes(model).undamped_wn_rad_s, 10.0)
    with pytest.raises(UncheckedFormsError, match="--unchecked-forms"):
        require_cross_checked(module)
    require_cross_checked(module, allow=True)
