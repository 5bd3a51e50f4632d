"""``symveh export`` at a numerically solved equilibrium, and of a medium model, in numbers.

The exported literals are read back (a small regex for MATLAB, Octave and
Julia; the C compiled with the system compiler and called) and compared with
the public numeric API at the same parameters: python-control's StateSpace
from :func:`symveh.numeric.state_space` and the coefficients of
:func:`symveh.numeric.coefficients`, to 1e-12 relative to each array's
largest entry.  The equilibrium in the header and in the files is also
compared with scipy's root finder on the symbolic equations at rest
(:func:`symveh.equilibrium.solve`), an independent route.
"""

from __future__ import annotations

import ctypes
import re
import shutil
import subprocess

import numpy as np
import pytest
from busy import run_cpu_bounded
from conftest import ROOT

from symveh import load_model, numeric
from symveh.cli.export import render
from symveh.codegen.export_point import EXPORT_MAX_CHARS, formula_size
from symveh.derivation import derive
from symveh.equilibrium import linearize, solve

#: The shared exports cost about 15 s of CPU (full_car_nl's numeric determinants at two designs, in four languages).
pytestmark = pytest.mark.slow

USER = ROOT / "tests" / "user_models"
#: (model, overrides): the user's nonlinear quarter car and the shipped nonlinear full car, at a --set design.
CASES = {
    "nl_quarter": (str(USER / "nl_quarter.py"), {"m_s": "300 kg", "k_s": 24000.0}),
    "full_car_nl": ("full_car_nl", {"m_s": 1600.0, "g": 9.81}),
}
LANGS = ("matlab", "octave", "julia", "c")
RTOL = 1e-12


def close(got, want, rtol=RTOL) -> bool:
    """Equal to ``rtol`` relative to the array's largest entry (exact zeros of one side are rounding of the other)."""
    got, want = np.asarray(got, dtype=float), np.asarray(want, dtype=float)
    if want.ndim == 1:  # MATLAB's vectors are rows or columns
        got = got.reshape(-1)
    scale = max(float(np.max(np.abs(want), initial=0.0)), 1e-300)
    return got.shape == want.shape and bool(np.all(np.abs(got - want) <= rtol * scale))


def same_point(got, want) -> bool:
    """Two operating points equal to 1e-9 (m or rad, relative above 1): the root finder's tolerance is 1e-10."""
    got, want = np.asarray(got, dtype=float).reshape(-1), np.asarray(want, dtype=float)
    return got.shape == want.shape and bool(np.all(np.abs(got - want) <= 1e-9 * (1 + np.abs(want))))


# ----------------------------------------------------------------------------- reading the literals back

def _numbers(text: str, sep: str | None = ",") -> list[float]:
    return [float(x) for x in (text.split(sep) if sep else text.split()) if x.strip()]


def _code(text: str, comment: str) -> str:
    return "\n".join(line for line in text.splitlines() if not line.lstrip().startswith(comment))


def read_matlab(text: str) -> dict[str, np.ndarray]:
    """The literal arrays of a MATLAB/Octave export: ``X = [..; ..];``, ``X = zeros(..);``, ``X(i, j, :) = ...``."""
    code, got = _code(text, "%"), {}
    for name, dims in re.findall(r"^\s*(\w+) = zeros\(([\d, ]+)\);", code, flags=re.M):
        got[name] = np.zeros([int(n) for n in dims.split(",")])
    for name, body in re.findall(r"^\s*(\w+) = \[([^\]]*)\];", code, flags=re.M):
        got[name] = np.array([_numbers(row) for row in body.split(";") if row.strip()])
    for name, i, j, body in re.findall(r"^\s*(\w+)\((\d+), (\d+), :\) = reshape\(\[([^\]]*)\], 1, 1, \[\]\);",
                                       code, flags=re.M):
        got[name][int(i) - 1, int(j) - 1] = _numbers(body)
    return got


def read_julia(text: str) -> dict[str, np.ndarray]:
    """The literal arrays of a Julia export: matrices, vectors, ``reshape([..], n, 1)``, ``zeros`` and slices."""
    code, got = _code(text, "#"), {}
    for name, dims in re.findall(r"^\s*(\w+) = zeros\(([\d, ]+)\)", code, flags=re.M):
        got[name] = np.zeros([int(n) for n in dims.split(",")])
    for name, body, rows in re.findall(r"^\s*(\w+) = reshape\(\[([^\]]*)\], (\d+), 1\)", code, flags=re.M):
        got[name] = np.array(_numbers(body)).reshape(int(rows), 1)
    for name, body in re.findall(r"^\s*(?:const )?(\w+) = \[([^\]]*)\]", code, flags=re.M):
        if ";" in body or "," not in body:  # a Matrix: rows by ';', entries by spaces
            got[name] = np.array([_numbers(row, None) for row in body.split(";")])
        else:
            got[name] = np.array(_numbers(body))
    for name, i, j, body in re.findall(r"^\s*(\w+)\[(\d+), (\d+), :\] = \[([^\]]*)\]", code, flags=re.M):
        got[name][int(i) - 1, int(j) - 1] = _numbers(body)
    got["equilibrium"] = got.pop("EQUILIBRIUM")
    return got


def run_c(text: str, name: str, folder) -> dict[str, np.ndarray]:
    """Compile the C export into a shared library and call its three functions."""
    src, lib = folder / f"{name}.c", folder / f"lib{name}.so"
    src.write_text(text)
    proc = subprocess.run(["cc", "-std=c99", "-Wall", "-Werror", "-shared", "-fPIC", "-o", str(lib), str(src)],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    so = ctypes.CDLL(str(lib))
    size = {k: int(re.search(rf"#define {name.upper()}_{k} (\d+)", text)[1])
            for k in ("N_STATES", "N_INPUTS", "N_OUTPUTS", "TF_WIDTH", "N_EQUILIBRIUM")}
    n, m, p, w = size["N_STATES"], size["N_INPUTS"], size["N_OUTPUTS"], size["TF_WIDTH"]
    got = {"equilibrium": np.zeros(size["N_EQUILIBRIUM"]), "A": np.zeros((n, n)), "B": np.zeros((n, m)),
           "C": np.zeros((p, n)), "D": np.zeros((p, m)), "den": np.zeros(w), "num": np.zeros((p, m, w))}

    def ptr(a):
        return a.ctypes.data_as(ctypes.POINTER(ctypes.c_double))

    getattr(so, f"{name}_equilibrium")(ptr(got["equilibrium"]))
    getattr(so, f"{name}_state_space")(*(ptr(got[k]) for k in "ABCD"))
    getattr(so, f"{name}_tf_coefficients")(ptr(got["den"]), ptr(got["num"]))
    return got


def read_back(lang: str, files: dict[str, str], name: str, folder) -> dict[str, np.ndarray]:
    """Every array of an export, by name, as numbers."""
    if lang == "c":
        return run_c(files[f"{name}.c"], name, folder)
    if lang == "julia":
        return read_julia(files[f"{name}.jl"])
    got = {}
    for text in files.values():
        got.update(read_matlab(text))
    return got


# ----------------------------------------------------------------------------- references from the numeric API

def reference(model, overrides) -> dict[str, np.ndarray]:
    """A, B, C, D from python-control, den and num (zero-padded) from numeric.coefficients, at ``overrides``."""
    sys = numeric.state_space(model, overrides)
    want = {"A": sys.A, "B": sys.B, "C": sys.C, "D": sys.D}
    num = []
    for y in model.outputs:
        row = []
        for u in model.inputs:
            n, den = numeric.coefficients(model, u.name, y.name, overrides)
            row.append(np.concatenate([np.zeros(len(den) - len(n)), n]))
        num.append(row)
    want["den"], want["num"] = den, np.array(num)
    return want


@pytest.fixture(scope="module", params=sorted(CASES))
def case(request):
    """One model at defaults and at a --set design: its exports in every language and the references."""
    source, overrides = CASES[request.param]
    model = load_model(source, ROOT)
    out = {"model": model, "source": source, "overrides": overrides, "designs": {}}
    for label, values in (("defaults", {}), ("set", overrides)):
        out["designs"][label] = {
            "files": {lang: render(model, lang, "auto", values, source) for lang in LANGS},
            "want": reference(model, values),
            "point": solve(derive(model), values),  # scipy's root on the symbolic equations at rest
        }
    return out


@pytest.mark.parametrize("lang", LANGS)
@pytest.mark.parametrize("design", ["defaults", "set"])
def test_exported_numbers_equal_the_numeric_api(case, lang, design, tmp_path):
    d = case["designs"][design]
    got = read_back(lang, d["files"][lang], case["model"].name, tmp_path)
    for key, value in d["want"].items():
        assert close(got[key], value), (lang, key)
    # The operating point: the independent root finder agrees to its tolerance (1e-10 m or rad).
    assert same_point(got["equilibrium"], list(d["point"].values()))


def test_the_linear_model_agrees_with_the_independent_linearization(case):
    # symveh.equilibrium: scipy's root, then the symbolic M, C, K, B0, B1 evaluated there with sympy.
    d = case["designs"]["set"]
    lin = linearize(derive(case["model"]), case["overrides"])
    A, B = lin.state_matrices()
    got = read_matlab(d["files"]["matlab"][f"{case['model'].name}_model.m"])
    assert close(got["A"], A, rtol=1e-8) and close(got["B"], B, rtol=1e-8)


def _header_values(text: str) -> dict[str, tuple[float, str, str]]:
    """``name = value unit: description (...)`` lines of a header: name -> (value, unit, rest)."""
    found = {}
    for name, value, unit, rest in re.findall(r"^% {3}(\w+) = (\S+) (\S+): (.*)$", text, flags=re.M):
        found[name] = (float(value), unit, rest)
    return found


def test_the_header_names_the_equilibrium_and_every_parameter(case):
    model = case["model"]
    d = case["designs"]["set"]
    text = d["files"]["matlab"][f"{model.name}_model.m"]
    header = text.split("\nif exist")[0]
    assert "static equilibrium solved numerically" in header
    listed = _header_values(header)
    for q in model.coordinates:
        value, unit, _ = listed[q.name]
        assert unit == q.unit and abs(value - d["point"][q.name]) <= 1e-9 * (1 + abs(value))
    values = numeric.parameter_values(model, case["overrides"])
    for p in model.params:
        value, unit, rest = listed[p.name]
        assert (value, unit) == (values[p.name], p.unit)  # every digit: repr reads back to the same double
        assert rest.endswith("(set; default " + repr(p.default) + ")") == (p.name in case["overrides"])
    # The other languages carry the same header.
    for lang, marker in (("julia", "#"), ("c", " *")):
        body = next(iter(d["files"][lang].values()))
        assert f"{marker}   {model.params[0].name} = {values[model.params[0].name]!r} " in body


def test_set_changes_the_numbers_and_the_equilibrium(case):
    model = case["model"]
    a, b = (read_matlab(case["designs"][k]["files"]["matlab"][f"{model.name}_model.m"]) for k in ("defaults", "set"))
    assert not close(a["A"], b["A"], rtol=1e-6)
    assert not close(a["equilibrium"], b["equilibrium"], rtol=1e-6)
    assert not close(a["den"], b["den"], rtol=1e-6)


def test_octave_function_files_are_argument_free_and_give_the_equilibrium(case):
    name = case["model"].name
    files = case["designs"]["set"]["files"]["octave"]
    assert sorted(files) == [f"{name}_equilibrium.m", f"{name}_state_space.m", f"{name}_tf_coefficients.m"]
    assert files[f"{name}_state_space.m"].startswith(f"function [A, B, C, D] = {name}_state_space()\n")


OCTAVE = shutil.which("octave-cli") or shutil.which("octave")


@pytest.mark.skipif(OCTAVE is None, reason="Octave is not installed: the literals are read back by regex instead")
def test_octave_runs_the_exported_functions(case, tmp_path):
    name = case["model"].name
    d = case["designs"]["set"]
    for file, text in d["files"]["octave"].items():
        (tmp_path / file).write_text(text)
    script = (f"[A, B, C, D] = {name}_state_space(); printf('%.17g ', A.'); printf('\\n'); "
              f"q = {name}_equilibrium(); printf('%.17g ', q);")
    proc = run_cpu_bounded([OCTAVE, "--no-gui", "--quiet", "--no-window-system", "--eval", script], cwd=tmp_path,
                           capture_output=True, text=True, cpu_seconds=120)  # CPU, not the clock
    assert proc.returncode == 0, proc.stderr
    a, q = proc.stdout.strip().splitlines()
    assert close(np.array(a.split(), dtype=float).reshape(d["want"]["A"].shape), d["want"]["A"])
    assert same_point(np.array(q.split(), dtype=float), list(d["point"].values()))


# ----------------------------------------------------------------------------- the command line

NL = str(USER / "nl_quarter.py")


def test_cli_writes_every_language_at_the_set_values(cli, tmp_path):
    for lang in LANGS:
        status, out, err = cli("export", NL, "--lang", lang, "--set", "m_s=300 kg", "-o", str(tmp_path / lang))
        assert status == 0, err
    text = (tmp_path / "matlab" / "nl_quarter_model.m").read_text()
    want = reference(load_model(NL, ROOT), {"m_s": 300.0})
    assert close(read_matlab(text)["A"], want["A"]) and "m_s = 300.0 kg: sprung mass (set; default 250.0)" in text
    assert close(run_c((tmp_path / "c" / "nl_quarter.c").read_text(), "nl_quarter", tmp_path)["den"], want["den"])


def test_cli_refuses_formulas_at_a_solved_equilibrium(cli, tmp_path):
    status, out, err = cli("export", NL, "--lang", "c", "--form", "symbolic", "-o", str(tmp_path / "x"))
    assert status == 2 and out == "" and err.count("\n") == 1 and "--form numeric" in err
    assert not (tmp_path / "x").exists()
    status, out, err = cli("export", NL, "--lang", "c", "--set", "m_s=-3")
    assert status == 2 and err.count("\n") == 1 and "m_s" in err


def test_cli_refuses_a_design_without_an_equilibrium(cli, tmp_path):
    # 10^6 t on the full car's springs: the solver's equilibrium tips the body over, so there is none to export.
    status, out, err = cli("export", "full_car_nl", "--lang", "julia", "--set", "m_s=1e9", "-o", str(tmp_path / "x"))
    assert status == 2 and out == "" and err.count("\n") == 1 and "static equilibrium" in err
    assert not (tmp_path / "x").exists()


def test_the_mat_file_holds_the_set_design_and_its_equilibrium(cli, tmp_path):
    import scipy.io

    status, _, err = cli("export", NL, "--lang", "mat", "--set", "m_s=300", "-o", str(tmp_path))
    assert status == 0, err
    data = scipy.io.loadmat(tmp_path / "nl_quarter.mat")
    model = load_model(NL, ROOT)
    assert close(data["A"], reference(model, {"m_s": 300.0})["A"])
    point = solve(derive(model), {"m_s": 300.0})
    assert same_point(data["equilibrium"], list(point.values()))
    assert [str(c[0]) for c in data["EquilibriumName"].reshape(-1)] == list(point)


def test_a_small_model_with_a_closed_form_operating_point_keeps_its_formulas():
    text = render(load_model("quarter_car", ROOT), "julia", "auto", {"m_s": 300.0})["quarter_car.jl"]
    assert "function state_space(m_s, m_u, k_s, c_s, k_t, c_t)" in text
    assert "(default 227.0; value given 300.0)" in text
    script = render(load_model("quarter_car", ROOT), "matlab", "auto", {"m_s": "300 kg"})["quarter_car_model.m"]
    assert "\nm_s = 300.0;" in script and "\nm_u = 22.7;" in script  # the formulas' variables take the set values
    numbers = render(load_model("quarter_car", ROOT), "julia", "numeric", {"m_s": 300.0})["quarter_car.jl"]
    assert "function state_space()" in numbers and "Operating point (closed form)" in numbers
    assert "numbers asked for with --form numeric" in numbers
    assert close(read_julia(numbers)["A"], numeric.state_space(load_model("quarter_car", ROOT), {"m_s": 300.0}).A)


# ----------------------------------------------------------------------------- a medium (6-DOF) model

@pytest.fixture(scope="module")
def medium():
    """The user's 6-DOF truck: a frame on two axles, a cab on two mounts (tests/user_models/cab_truck.py)."""
    path = str(USER / "cab_truck.py")
    return load_model(path, ROOT), path


def test_a_medium_model_exports_numbers_with_the_way_to_the_formulas(medium, tmp_path):
    model, source = medium
    assert derive(model).linear.size == 6
    want = reference(model, {})
    for lang in LANGS:
        files = render(model, lang, "auto", {}, source)
        size = sum(len(text.encode()) for text in files.values())
        assert size < 40_000, (lang, size)  # the formulas run to hundreds of kilobytes
        text = next(iter(files.values()))
        assert f"symveh export {source} --lang {lang} --form symbolic" in text
        chars = int(re.search(r"would be about ([\d,]+) characters of formulas", text)[1].replace(",", ""))
        assert chars > EXPORT_MAX_CHARS and chars == formula_size(model)
        got = read_back(lang, files, model.name, tmp_path)
        for key in ("A", "B", "C", "D", "den", "num"):
            assert close(got[key], want[key]), (lang, key)
