"""``symveh export``: C compiled and called, Octave run (or interpreted), Julia interpreted; all against generated/."""

from __future__ import annotations

import ctypes
import math
import re
import shutil
import subprocess

import numpy as np
import pytest
from busy import run_cpu_bounded
from conftest import ROOT

from symveh import load_model, numeric
from symveh.codegen.export_c import plan, render_c
from symveh.codegen.export_julia import module_name, render_julia
from symveh.codegen.export_matlab import render_matlab
from symveh.codegen.export_octave import render_octave_files
from symveh.derivation import derive
from symveh.numeric.loader import load_generated

MODELS = ["smd", "quarter_car", "quarter_bus", "half_car", "half_car_4dof"]
RTOL = 1e-12


def expected(name):
    """A, B, C, D, den, num from the generated Python module at the defaults."""
    model = load_model(name, ROOT)
    mod = load_generated(model)
    values = model.defaults
    A, B, C, D = mod.state_space(**values)
    return model, {"A": A, "B": B, "C": C, "D": D, "den": mod.tf_den(**values), "num": mod.tf_num(**values)}


def assert_agree(got: dict, want: dict):
    for key, value in want.items():
        assert np.shape(got[key]) == np.shape(value), key
        assert np.allclose(got[key], value, rtol=RTOL, atol=0), (key, got[key], value)


def test_one_cse_pass_is_shared_and_pruned_per_function():
    p = plan(derive(load_model("quarter_car", ROOT)))
    ss, tf = p.functions
    assert (ss.name, tf.name) == ("state_space", "tf_coefficients")
    names_ss = {str(lhs) for lhs, _ in ss.temporaries}
    names_tf = {str(lhs) for lhs, _ in tf.temporaries}
    assert names_ss and names_tf and names_ss != names_tf  # each function keeps only what it needs
    assert names_ss & names_tf  # ...and shares the temporaries they have in common (c_s*c_t here)


# ----------------------------------------------------------------------------- C


@pytest.mark.skipif(shutil.which("cc") is None, reason="no C compiler (cc)")
@pytest.mark.parametrize("name", MODELS)
def test_c_export_compiles_and_agrees_with_the_generated_code(name, tmp_path):
    model, want = expected(name)
    src = tmp_path / f"{name}.c"
    src.write_text(render_c(model))
    lib = tmp_path / f"lib{name}.so"
    proc = subprocess.run(["cc", "-std=c99", "-Wall", "-Werror", "-shared", "-fPIC", "-O1", "-o", str(lib), str(src),
                           "-lm"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    so = ctypes.CDLL(str(lib))
    args = [ctypes.c_double(v) for v in model.defaults.values()]
    got = {key: np.zeros(value.shape) for key, value in want.items()}

    def ptr(a):
        return a.ctypes.data_as(ctypes.POINTER(ctypes.c_double))

    getattr(so, f"{name}_state_space")(*args, *(ptr(got[k]) for k in "ABCD"))
    getattr(so, f"{name}_tf_coefficients")(*args, ptr(got["den"]), ptr(got["num"]))
    assert_agree(got, want)


def test_c_export_declares_its_dimensions():
    text = render_c(load_model("quarter_bus", ROOT))
    assert "#define QUARTER_BUS_N_STATES 4" in text and "#define QUARTER_BUS_TF_WIDTH 5" in text
    assert "void quarter_bus_state_space(double M1, double M2, double K1, double K2, double B1, double B2," in text


# ----------------------------------------------------------------------------- a minimal interpreter for the exports

_MATH = {"sqrt": math.sqrt, "exp": math.exp, "log": math.log, "sin": math.sin, "cos": math.cos, "pi": math.pi,
         "__builtins__": {}}


def _balanced(line: str) -> bool:
    depth = {"(": 0, "[": 0}
    for ch in line:
        if ch in "([":
            depth[ch] += 1
        elif ch in ")]":
            key = "(" if ch == ")" else "["
            depth[key] -= 1
            if depth[key] < 0:
                return False
    return not any(depth.values())


def interpret(text: str, lang: str, args: dict) -> dict:
    """Run one exported function's body: assignments, zeros(...) and 1-based indexed stores only.

    Every other statement is refused, so the generated code must stay within
    this honest subset of Octave/Julia.  Octave's element-wise operators map
    to Python's (on scalars they are the plain ones).
    """
    env = dict(args)
    comment = "%" if lang == "octave" else "#"
    lines = [ln.strip() for ln in text.splitlines()]
    body = [ln for ln in lines if ln and not ln.startswith(comment)]
    assert body[0].startswith("function ") and body[-1] == "end"
    returned = re.search(r"\[(.*)\]\s*=", body[0]).group(1) if lang == "octave" else None
    for line in body[1:-1]:
        assert _balanced(line), line
        if lang == "octave":
            assert line.endswith(";"), line
            line = line[:-1]
        if lang == "julia" and line.startswith("return "):
            returned = line[len("return "):]
            continue
        m = re.fullmatch(r"(\w+)\s*=\s*zeros\(([\d, ]+)\)", line)
        if m:
            env[m[1]] = np.zeros([int(n) for n in m[2].split(",")])
            continue
        m = re.fullmatch(r"(\w+)[(\[]([\d, ]+)[)\]]\s*=\s*(.+)", line)
        target, index, expr = (m[1], m[2], m[3]) if m else (None, None, None)
        if m is None:
            m = re.fullmatch(r"(\w+)\s*=\s*(.+)", line)
            assert m, f"statement outside the checked subset: {line}"
            target, expr = m[1], m[2]
        expr = expr.replace(".^", "**").replace(".*", "*").replace("./", "/").replace("^", "**")
        value = eval(expr, _MATH, env)  # noqa: S307 - our own generated code, no builtins
        if index is None:
            env[target] = value
        else:
            env[target][tuple(int(i) - 1 for i in index.split(","))] = value
    return {name.strip(): env[name.strip()] for name in returned.split(",")}


def _julia_functions(text: str) -> list[str]:
    inside = text.split("module ", 1)[1]
    chunks = re.findall(r"^function .*?^end$", inside, flags=re.S | re.M)
    assert inside.rstrip().endswith("end # module")
    return chunks


@pytest.mark.parametrize("name", MODELS)
def test_octave_export_interpreted_agrees_with_the_generated_code(name):
    model, want = expected(name)
    files = render_octave_files(model)
    assert sorted(files) == [f"{name}_state_space.m", f"{name}_tf_coefficients.m"]
    got = {}
    for text in files.values():
        assert sum(ln.strip() == "end" for ln in text.splitlines()) == 1
        got.update(interpret(text, "octave", model.defaults))
    got["den"] = got["den"].reshape(-1)
    assert_agree(got, want)


@pytest.mark.parametrize("name", MODELS)
def test_julia_export_interpreted_agrees_with_the_generated_code(name):
    model, want = expected(name)
    text = render_julia(model)
    assert f"module {module_name(model)}" in text
    chunks = _julia_functions(text)
    assert len(chunks) == 2
    got = {}
    for chunk in chunks:
        got.update(interpret(chunk, "julia", model.defaults))
    assert_agree(got, want)


def test_the_interpreter_refuses_statements_outside_its_subset():
    with pytest.raises(AssertionError):
        interpret("function [A] = f(m)\n  A = zeros(1, 1);\n  for i = 1:3\nend\n", "octave", {"m": 1.0})
    with pytest.raises(AssertionError):
        interpret("function [A] = f(m)\n  A = (m;\nend\n", "octave", {"m": 1.0})


OCTAVE = shutil.which("octave-cli") or shutil.which("octave")


@pytest.mark.skipif(OCTAVE is None, reason="Octave is not installed")
@pytest.mark.parametrize("name", ["quarter_bus", "half_car"])
def test_octave_export_runs_under_octave(name, tmp_path):
    model, want = expected(name)
    for file, text in render_octave_files(model).items():
        (tmp_path / file).write_text(text)
    args = ", ".join(repr(v) for v in model.defaults.values())
    script = (f"[A, B, C, D] = {name}_state_space({args}); [den, num] = {name}_tf_coefficients({args}); "
              "for v = {A, B, C, D, den, num}; x = v{1}; printf('%d ', size(x)); printf('\\n'); "
              "printf('%.17g ', permute(x, ndims(x):-1:1)); printf('\\n'); end")
    proc = run_cpu_bounded([OCTAVE, "--no-gui", "--quiet", "--no-window-system", "--eval", script], cwd=tmp_path,
                           capture_output=True, text=True, cpu_seconds=120)  # CPU, not the clock
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.strip().splitlines()
    got = {}
    for key, size, values in zip(["A", "B", "C", "D", "den", "num"], lines[0::2], lines[1::2]):
        shape = [int(n) for n in size.split()]
        got[key] = np.array([float(v) for v in values.split()]).reshape(shape)
    got["den"] = got["den"].reshape(-1)
    if got["num"].ndim == 2:  # Octave drops a trailing singleton dimension
        got["num"] = got["num"].reshape(want["num"].shape)
    assert_agree(got, want)


def test_cli_prints_and_writes(cli, tmp_path):
    status, out, _ = cli("export", "smd", "--lang", "julia")
    assert status == 0 and "module Smd" in out
    status, out, _ = cli("export", "smd", "--lang", "octave", "--output", str(tmp_path))
    assert status == 0 and (tmp_path / "smd_tf_coefficients.m").is_file()
    status, _, err = cli("export", "smd", "--lang", "fortran")
    assert status == 2 and "invalid choice" in err


# ----------------------------------------------------------------------------- MATLAB script and .mat file


def _cells(column) -> list[str]:
    """A cell array of char as loadmat gives it (an object column of 1-element arrays) as strings."""
    return [str(c[0]) for c in column.reshape(-1)]


def test_mat_export_round_trips_through_loadmat(cli, tmp_path):
    import scipy.io

    model = load_model("quarter_car", ROOT)
    status, _, err = cli("export", "quarter_car", "--lang", "mat", "--output", str(tmp_path))
    assert status == 0, err
    data = scipy.io.loadmat(tmp_path / "quarter_car.mat")
    sys = numeric.state_space(model)  # python-control's StateSpace at the defaults
    assert_agree({k: data[k] for k in "ABCD"}, {"A": sys.A, "B": sys.B, "C": sys.C, "D": sys.D})
    want = expected("quarter_car")[1]
    assert_agree({"den": data["den"].reshape(-1), "num": data["num"]}, {"den": want["den"], "num": want["num"]})
    assert [_cells(data[k]) for k in ("StateName", "InputName", "OutputName")] == \
        [sys.state_labels, sys.input_labels, sys.output_labels]
    assert _cells(data["OutputUnit"]) == [y.unit for y in model.outputs]
    assert _cells(data["StateUnit"]) == ["m", "m", "m/s", "m/s"]
    assert {k: float(data["parameters"][k][0, 0][0, 0]) for k in model.defaults} == model.defaults
    assert str(data["parameter_units"]["k_s"][0, 0][0]) == "N/m"


def test_mat_export_needs_a_folder(cli):
    status, out, err = cli("export", "smd", "--lang", "mat")
    assert status == 2 and out == "" and err.count("\n") == 1 and "--output DIR" in err


def _octave_has_control() -> bool:
    proc = run_cpu_bounded([OCTAVE, "--no-gui", "--quiet", "--no-window-system", "--eval", "pkg load control"],
                           capture_output=True, text=True, cpu_seconds=120)  # CPU, not the clock
    return proc.returncode == 0


@pytest.mark.skipif(OCTAVE is None, reason="Octave (octave-cli) is not installed: apt-get install octave octave-control")
def test_matlab_script_builds_named_ss_and_tf_under_octave(tmp_path):
    if not _octave_has_control():
        pytest.skip("Octave's control package is not installed: apt-get install octave-control")
    name = "half_car_4dof"  # two inputs: the MIMO tf
    model, want = expected(name)
    files = render_matlab(model)
    for file, text in files.items():
        (tmp_path / file).write_text(text)
    w = 7.0
    script = (f"{name}_model; printf('%s\\n', strjoin(sys.stname', ',')); printf('%s\\n', strjoin(sys.inname', ',')); "
              "printf('%s\\n', strjoin(sys.outname', ',')); "
              "printf('%.17g ', A.'); printf('\\n'); "
              f"H = squeeze(freqresp(G, {w})); printf('%.17g ', real(H.')); printf('\\n'); printf('%.17g ', imag(H.'));")
    proc = run_cpu_bounded([OCTAVE, "--no-gui", "--quiet", "--no-window-system", "--eval", script], cwd=tmp_path,
                           capture_output=True, text=True, cpu_seconds=120)  # CPU, not the clock
    assert proc.returncode == 0, proc.stderr
    states, inputs, outputs, a, re_h, im_h = proc.stdout.strip().splitlines()
    sys = numeric.state_space(model)
    assert (states.split(","), inputs.split(","), outputs.split(",")) == \
        (sys.state_labels, sys.input_labels, sys.output_labels)
    assert np.allclose(np.array(a.split(), dtype=float).reshape(want["A"].shape), want["A"], rtol=RTOL, atol=0)
    # G, from the exact Cramer coefficients, against C (sI - A)^-1 B + D at one frequency.
    A, B, C, D = (want[k] for k in "ABCD")
    ref = C @ np.linalg.solve(1j * w * np.eye(len(A)) - A, B) + D
    got = (np.array(re_h.split(), dtype=float) + 1j * np.array(im_h.split(), dtype=float)).reshape(ref.shape)
    assert np.allclose(got, ref, rtol=1e-9, atol=1e-12 * np.abs(ref).max())
