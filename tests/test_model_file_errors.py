"""A user's model file that fails gets one line naming the file, the line and the fix, exit 2, from every command.

Each case writes a small broken model file (a one-mass oscillator with one
fault, marked ``# HERE`` on the line the message must name) and runs ``show``
and ``modes`` through the in-process command line.
"""

from __future__ import annotations

import json
import textwrap

import numpy as np
import pytest

#: A correct one-mass model; each case replaces one of its lines (or adds one) to break it.
GOOD = textwrap.dedent('''\
    """One mass on a spring and a damper, a force on it (a user's model)."""

    import sympy as sp

    from symveh import ModelSpec, t

    spec = ModelSpec("one_mass", "One mass, spring and damper", __doc__)
    m = spec.param("m", 2.0, "kg", "mass")
    k = spec.param("k", 100.0, "N/m", "spring rate")
    c_p = spec.param("c_p", 300.0, "N*s/m", "damping coefficient")
    x = spec.coordinate("x", "m", "position of the mass, up")
    F = spec.input("F", "N", "force on the mass, up")
    spec.output("x", x, "m", "position of the mass")
    spec.newton(x, m * x.diff(t, 2), F - k * x - c_p * x.diff(t), body="mass")
    spec.mass(m, x.diff(t))
    spec.spring(k, x)
    spec.damper(c_p, x.diff(t))
    spec.generalized_force(x, F)
    MODEL = spec.build()
''')

NEWTON = 'spec.newton(x, m * x.diff(t, 2), F - k * x - c_p * x.diff(t), body="mass")'
FORCE = "spec.generalized_force(x, F)"


def _with(old: str, new: str) -> str:
    assert old in GOOD
    return GOOD.replace(old, new + "  # HERE")


#: name -> (model source with the faulty line marked, words the one-line message must hold)
CASES = {
    "syntax error": (_with("spec.spring(k, x)", "spec.spring(k, x"), ["failed to load", "SyntaxError", "syntax"]),
    "no MODEL": (GOOD.replace("MODEL = spec.build()", "spec.build()  # HERE"),
                 ["defines no MODEL", "MODEL = spec.build()"]),
    "MODEL not built": (_with("MODEL = spec.build()", "MODEL = spec"), ["defines no MODEL", "MODEL = spec.build()"]),
    "no coordinate": (
        'from symveh import ModelSpec\nspec = ModelSpec("empty", "Nothing")\nMODEL = spec.build()  # HERE\n',
        ["declares no coordinate", "spec.coordinate("]),
    "no equation for a coordinate": (
        _with('x = spec.coordinate("x", "m", "position of the mass, up")',
              'x = spec.coordinate("x", "m", "position of the mass, up")\n'
              'y = spec.coordinate("y", "m", "a second position, up")'),
        ["'y' has no Newton equation", "spec.newton(y,"]),
    "a role naming an undeclared output": (_with(FORCE, FORCE + '\nspec.suspension("mass", "travel", k, c_p)'),
                                           ["names output 'travel', which is not declared", "spec.output(...)"]),
    "a third derivative": (_with(NEWTON, NEWTON.replace("F - k * x", "F - k * x - x.diff(t, 3)")),
                           ["order 3 of x", "spec.state"]),
    "an input's second derivative": (_with(NEWTON, NEWTON.replace("F - k * x", "F.diff(t, 2) - k * x")),
                                     ["order 2 of F", "at most the first derivative"]),
    "time outside a signal": (_with(NEWTON, NEWTON.replace("F - k * x", "F - k * x + sp.sin(t)")),
                              ["time t outside a signal", "spec.input"]),
    "sign": (_with(FORCE, "spec.generalized_force(x, F - 5 * sp.sign(x.diff(t)))"),
             ["sign(...)", "Dirac delta", "symveh.laws.asymmetric_damper"]),
    "Heaviside": (_with(FORCE, "spec.generalized_force(x, F - k * x * sp.Heaviside(x))"),
                  ["Heaviside(...)", "symveh.laws.OneSidedPower"]),
    "Max": (_with(NEWTON, NEWTON.replace("F - k * x", "F - sp.Max(k * x, 0)")),
            ["Max(...)", "half of each side's slope", "symveh.laws.never_pulling"]),
    "Min": (_with(NEWTON, NEWTON.replace("F - k * x", "F - sp.Min(k * x, 0)")), ["Min(...)", "sp.Piecewise"]),
    "floor": (_with(FORCE, "spec.generalized_force(x, F - k * sp.floor(x))"), ["floor(...)", "no derivative"]),
    "unknown symbol": (_with(NEWTON, NEWTON.replace("F - k * x", "F - sp.Symbol('k_2') * x")),
                       ["undeclared symbol k_2", "spec.param(NAME, DEFAULT, UNIT, DESCRIPTION)"]),
    "a new Symbol of a declared name": (_with(NEWTON, NEWTON.replace("F - k * x", "F - sp.Symbol('k') * x")),
                                        ["undeclared symbol k", "use the symbol spec.param returned"]),
    "a Python name never defined": (_with(NEWTON, NEWTON.replace("F - k * x", "F - k2 * x")),
                                    ["NameError", "k2", "spec.param(...)"]),
    "parameter without a unit": (_with('k = spec.param("k", 100.0, "N/m", "spring rate")',
                                       'k = spec.param("k", 100.0, "", "spring rate")'),
                                 ["parameter 'k' has no unit", "'1' when it has none"]),
    "unit typo": (_with('c_p = spec.param("c_p", 300.0, "N*s/m", "damping coefficient")',
                        'c_p = spec.param("c_p", 300.0, "Ns/m", "damping coefficient")'),
                  ["'Ns/m' is not a unit; did you mean 'N*s/m'?"]),
    "bare prefix": (_with('m = spec.param("m", 2.0, "kg", "mass")', 'm = spec.param("m", 2.0, "kilo", "mass")'),
                    ["'kilo' is a prefix, not a unit; did you mean 'kilogram'?"]),
    "coordinate unit": (_with('x = spec.coordinate("x", "m", "position of the mass, up")',
                              'x = spec.coordinate("x", "metr", "position of the mass, up")'),
                        ["'metr' is not a unit; did you mean 'metre'?"]),
    "input unit": (_with('F = spec.input("F", "N", "force on the mass, up")',
                         'F = spec.input("F", "Newtons", "force on the mass, up")'),
                   ["'Newtons' is not a unit; did you mean 'newton'?"]),
    "output unit": (_with('spec.output("x", x, "m", "position of the mass")',
                          'spec.output("x", x, "m/s2", "position of the mass")'),
                    ["'m/s2' is not a unit; did you mean 'm/s**2'?"]),
    "internal state unit": (_with(FORCE, FORCE + '\nw = spec.state("w", "m/sec2", "a filter state")'),
                            ["'m/sec2' is not a unit; did you mean 'm/sec**2'?"]),
    "alias unit": (_with(FORCE, FORCE + '\nspec.alias("km", k / m, "Nm/kg", "rate per mass")'),
                   ["'Nm/kg' reads as", "did you mean 'N*m/kg'?"]),
}


def _marked_line(source: str) -> int:
    return next(i for i, line in enumerate(source.splitlines(), 1) if line.rstrip().endswith("# HERE"))


@pytest.mark.parametrize("case", CASES, ids=list(CASES))
def test_a_broken_model_file_is_one_line_naming_file_line_and_fix(cli, tmp_path, case):
    source, words = CASES[case]
    path = tmp_path / "my_car.py"
    path.write_text(source)
    line = _marked_line(source)
    for command in ("show", "modes"):
        status, out, err = cli(command, str(path))
        assert status == 2, (command, status, out, err)
        assert "Traceback" not in err and err.count("\n") == 1, err
        assert err.startswith(f"symveh: error: {path}, line {line}: "), err
        for word in words:
            assert word in err, (word, err)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["my_car.py"]  # nothing written


def test_a_file_below_the_current_folder_is_named_relative_to_it(cli, tmp_path):
    source, _ = CASES["unit typo"]
    (tmp_path / "my_car.py").write_text(source)
    status, _, err = cli("show", "./my_car.py", cwd=tmp_path)
    assert status == 2
    assert err == f"symveh: error: my_car.py, line {_marked_line(source)}: 'Ns/m' is not a unit; did you mean 'N*s/m'?\n"


def test_a_unit_typed_to_set_works_on_a_good_model(cli, tmp_path):
    path = tmp_path / "my_car.py"
    path.write_text(GOOD)
    status, out, err = cli("modes", str(path), "--set", "c_p=300 N*s/m", "--json")
    assert status == 0, err
    poles = sorted(complex(re, im).real for re, im in json.loads(out)["poles"])
    # m x'' + c x' + k x = 0 with m = 2, c = 300, k = 100, solved by numpy
    assert np.allclose(poles, sorted(np.roots([2.0, 300.0, 100.0]).real), rtol=1e-12)
    status, out, err = cli("modes", str(path), "--set", "c_p=0.15 kN*s/m", "--json")
    assert status == 0, err
    poles = sorted(complex(re, im).real for re, im in json.loads(out)["poles"])
    assert np.allclose(poles, sorted(np.roots([2.0, 150.0, 100.0]).real), rtol=1e-12)
