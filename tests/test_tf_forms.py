"""tf and report choose the expanded, nested or compact form from a size estimate made before expanding."""

from __future__ import annotations

import json
from fractions import Fraction

import pytest
import sympy as sp
from conftest import ROOT

from symveh.derivation import derive
from symveh.loader import load_model
from symveh.transfer import impedance
from symveh.transfer_policy import EXPANDED_DEFAULT_MAX_CHARS, estimate_determinant

CAB = str(ROOT / "tests" / "user_models" / "cab_truck.py")

#: A rational point: s and every parameter of the cab truck (SI, near its defaults).
POINT = {"s": sp.Rational(7, 3), "m": 7000, "J_y": 30000, "a": sp.Rational(11, 5), "b": sp.Rational(14, 5),
         "k_f": 300000, "k_r": 500000, "c_f": 15000, "c_r": 20000, "m_uf": 600, "m_ur": 1000, "k_tf": 1600000,
         "k_tr": 3200000, "c_tf": 800, "c_tr": 1600, "m_c": 1200, "J_c": 1500, "x_c": sp.Rational(12, 5),
         "a_c": sp.Rational(4, 5), "b_c": sp.Rational(9, 10), "k_cf": 60000, "k_cr": 40000, "c_cf": 4000,
         "c_cr": 3000}


def _chain_file(folder, n: int):
    """A user's chain of n masses on springs and dampers, on a moving base y (its own model file)."""
    lines = ['"""A chain of masses on springs and dampers, the first on a moving base y."""',
             "from symveh import ModelSpec, t", f'spec = ModelSpec("tf_chain_{n}", "Chain of {n} masses", __doc__)']
    for i in range(1, n + 1):
        lines += [f'm{i} = spec.param("m{i}", {10 + i}.0, "kg", "mass {i}")',
                  f'k{i} = spec.param("k{i}", {20000 + 100 * i}.0, "N/m", "spring below mass {i}")',
                  f'x{i} = spec.coordinate("x{i}", "m", "mass {i}, up")']
        if i > 1:
            lines.append(f'c{i} = spec.param("c{i}", {400 + i}.0, "N*s/m", "damper below mass {i}")')
    lines += ['y = spec.input("y", "m", "base, up")', f'spec.output("x_last", x{n}, "m", "last mass")']
    for i in range(1, n + 1):
        below = "y" if i == 1 else f"x{i - 1}"
        force = f"k{i} * ({below} - x{i})" + ("" if i == 1 else f" + c{i} * ({below} - x{i}).diff(t)")
        if i < n:
            force += f" - k{i + 1} * (x{i} - x{i + 1}) - c{i + 1} * (x{i} - x{i + 1}).diff(t)"
        lines += [f"spec.newton(x{i}, m{i} * x{i}.diff(t, 2), {force})", f"spec.mass(m{i}, x{i}.diff(t))",
                  f"spec.spring(k{i}, {below} - x{i})"]
        if i > 1:
            lines.append(f"spec.damper(c{i}, ({below} - x{i}).diff(t))")
    lines.append("MODEL = spec.build()")
    path = folder / f"tf_chain_{n}.py"
    path.write_text("\n".join(lines) + "\n")
    return path


def _reference(lin, model, output: str, input: str):
    """output/input at POINT by solving (M s^2 + C s + K) q = (B0 + B1 s) u exactly (no determinant, no Cramer)."""
    values = {sp.Symbol(k): v for k, v in POINT.items() if k != "s"}
    at = {x: values[sp.Symbol(x.name)] for x in lin.M.free_symbols | lin.C.free_symbols | lin.K.free_symbols
          | lin.B0.free_symbols | lin.B1.free_symbols}
    s0 = POINT["s"]
    Z = (lin.M * s0**2 + lin.C * s0 + lin.K).xreplace(at)
    j = model.input_index(input)
    q = Z.LUsolve((lin.B0[:, j] + lin.B1[:, j] * s0).xreplace(at))
    expr = next(y.expr for y in model.outputs if y.name == output)
    # cab_heave is the coordinate z_c itself
    return q[next(i for i, c in enumerate(model.coordinates) if c.function == expr)]


def _program_value(program: dict, point: dict):
    """The value of a compact program (steps as sympy strings) at a rational point."""
    env = {sp.Symbol(k): v for k, v in point.items()}
    for name, text in program["steps"]:
        env[sp.Symbol(name)] = sp.sympify(text).xreplace(env)
    return sp.sympify(program["result"]).xreplace(env)


@pytest.fixture(scope="module")
def cab_default(request):
    import contextlib
    import io

    from symveh.cli.main import main

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        status = main(["tf", CAB, "--input", "y_f", "--output", "cab_heave", "--json"])
    return status, json.loads(buf.getvalue())


def test_cab_truck_default_is_a_short_form_that_says_how_to_get_the_expanded_one(cab_default, cli):
    status, data = cab_default
    assert status == 0
    assert data["form"] in ("nested", "compact")
    assert data["expanded_estimate"]["characters"] > EXPANDED_DEFAULT_MAX_CHARS
    assert "--expanded prints it" in data["form_note"]
    status, out, _ = cli("tf", CAB, "--input", "y_f", "--output", "cab_heave")
    assert status == 0
    assert "form shown (the expanded form would be about" in " ".join(out.split())
    assert out.count("\n") < 400          # the expanded form printed 9,360 lines


def test_cab_truck_short_form_equals_an_exact_solve_at_a_rational_point(cab_default):
    _, data = cab_default
    model = load_model(CAB)
    want = _reference(derive(model).linear, model, "cab_heave", "y_f")
    if data["form"] == "compact":
        got = _program_value(data["compact"]["numerator"], POINT) / _program_value(data["compact"]["denominator"],
                                                                                  POINT)
    else:
        got = sp.sympify(data["nested"]["transfer_function"]).xreplace({sp.Symbol(k): v for k, v in POINT.items()})
    assert sp.nsimplify(got) == want and want != 0


@pytest.mark.slow
def test_cab_truck_expanded_on_request_equals_the_exact_solve(cli):
    status, out, err = cli("tf", CAB, "--input", "y_f", "--output", "cab_heave", "--expanded", "--json")
    assert status == 0, err
    data = json.loads(out)
    assert data["form"] == "expanded"
    # Evaluated in exact fractions by Python itself: sympify of a 434,000-character string takes minutes.
    point = {k: Fraction(int(sp.Rational(v).p), int(sp.Rational(v).q)) for k, v in POINT.items()}
    got = eval(data["num_symbolic"], {"__builtins__": {}}, point) / eval(data["den_symbolic"], {"__builtins__": {}},
                                                                         point)
    model = load_model(CAB)
    assert sp.Rational(got.numerator, got.denominator) == _reference(derive(model).linear, model, "cab_heave", "y_f")


def test_small_shipped_models_keep_their_expanded_default(cli):
    status, out, _ = cli("tf", "quarter_car", "--input", "z_r", "--output", "z_s")
    assert status == 0
    assert "N(s) = c_s*c_t*s**2 + (c_s*k_t + c_t*k_s)*s + k_s*k_t" in out
    assert "Expanded form shown" in out and "--compact" in out
    status, out, _ = cli("tf", "quarter_car", "--input", "z_r", "--output", "z_s", "--json")
    assert json.loads(out)["form"] == "expanded"


def test_expanded_of_a_20_mass_chain_is_refused_in_one_sentence(cli, tmp_path):
    path = _chain_file(tmp_path, 20)
    status, out, err = cli("tf", str(path), "--input", "y", "--output", "x_last", "--expanded")
    assert status == 2 and out == ""
    message = err.strip()
    assert message.count("\n") == 0 and "--compact" in message and "characters" in message
    assert "limit" in message


@pytest.mark.parametrize("flags", [("--expanded", "--compact"), ("--expanded", "--nested"), ("--nested", "--compact")])
def test_forms_are_mutually_exclusive(cli, flags):
    status, _, err = cli("tf", "quarter_car", "--input", "z_r", "--output", "z_s", *flags)
    assert status == 2 and "give one of them" in err


def _true_size(Z: sp.Matrix) -> int:
    """Characters of det Z expanded, by sympy's own Berkowitz determinant (independent of symveh's)."""
    return len(str(sp.expand(Z.det(method="berkowitz"))))


def test_the_estimate_ranks_determinants_as_their_true_sizes(tmp_path):
    from tests.test_chain_tf import _spring_mass_system

    matrices = {name: impedance(derive(load_model(name, ROOT)).linear) for name in ("smd", "quarter_car", "half_car")}
    for n in (3, 4):
        matrices[f"chain{n}"] = _spring_mass_system([(-1, 0)] + [(i, i + 1) for i in range(n - 1)], n)[0]
    estimates = {name: estimate_determinant(Z).characters for name, Z in matrices.items()}
    true = {name: _true_size(Z) for name, Z in matrices.items()}
    assert sorted(true, key=true.get) == sorted(estimates, key=estimates.get)
    for name in true:   # within a factor of 5, as the docstring says
        assert estimates[name] / 5 <= true[name] <= 5 * estimates[name], (name, true[name], estimates[name])
    # And beyond what can be expanded: the cab truck below a 12-mass chain, both above the default size.
    cab = estimate_determinant(impedance(derive(load_model(CAB)).linear)).characters
    chain12 = estimate_determinant(_spring_mass_system([(-1, 0)] + [(i, i + 1) for i in range(11)], 12)[0]).characters
    assert max(estimates.values()) < EXPANDED_DEFAULT_MAX_CHARS < cab < chain12


def test_report_of_the_cab_truck_uses_a_short_form_and_says_so():
    from symveh.report import report

    text = report(load_model(CAB), "markdown", checks=False, modes=False)
    assert "Shown in nested form" in text or "Shown in compact form" in text
    assert "--expanded" in text
