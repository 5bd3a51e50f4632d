"""Generated code: equals the symbolic expressions, broadcasts, is deterministic and in sync."""

from __future__ import annotations

import ast
import inspect
import os
import shutil
import stat
import subprocess
import sys

import numpy as np
import pytest
import sympy as sp
from conftest import MODEL_NAMES, ROOT, run_symveh
from hypothesis import given, settings
from hypothesis import strategies as st
from sympy.polys.matrices import DomainMatrix

from symveh import derive, load_model, s
from symveh.codegen import files
from symveh.codegen.files import check_generated
from symveh.numeric.loader import load_generated
from symveh.transfer_policy import tf_policy


def _symbolic(d):
    lin, ss = d.linear, d.state_space
    return {"mass_matrix": lin.M, "damping_matrix": lin.C, "stiffness_matrix": lin.K,
            "input_matrix": lin.B0, "input_rate_matrix": lin.B1, "state_matrix": ss.A,
            "state_input_matrix": ss.B, "output_matrix": ss.C, "feedthrough_matrix": ss.D}


def _close(got, want, rtol=1e-11):
    """Equal up to rounding relative to the largest coefficient (cancellations make small ones noisier)."""
    want = np.asarray(want, dtype=float)
    return np.all(np.abs(np.asarray(got) - want) <= rtol * max(float(np.max(np.abs(want), initial=0.0)), 1e-300))


# Models linearized at a numerically solved equilibrium have no expanded symbolic TFs to compare
# with; `symveh check` (generated_vs_symbolic) and tests/test_full_car_nl.py cover them.
CLOSED_FORM = [n for n in MODEL_NAMES if load_generated(load_model(n)).OPERATING_POINT == "closed form"]
LARGE = [n for n in CLOSED_FORM if not tf_policy(derive(load_model(n)).linear).expanded]
SMALL = [n for n in CLOSED_FORM if n not in LARGE]


@pytest.mark.parametrize("name", SMALL)
@settings(max_examples=4, deadline=None)
@given(scale=st.lists(st.floats(0.3, 3.0), min_size=24, max_size=24))
def test_generated_code_equals_the_symbolic_expressions(name, scale):
    _compare_generated_with_symbolic(name, scale)


@pytest.mark.parametrize("name", LARGE)
@settings(max_examples=2, deadline=None)
@given(scale=st.lists(st.floats(0.3, 3.0), min_size=24, max_size=24))
def test_generated_code_of_large_models_equals_the_symbolic_expressions(name, scale):
    """Large models evaluate TF coefficients by numeric minor expansion; two points, three numerators."""
    _compare_generated_with_symbolic(name, scale)


def _det_poly(matrix: sp.Matrix) -> sp.Poly:
    """The determinant of a matrix of polynomials in s with rational coefficients, by sympy's DomainMatrix."""
    dm = DomainMatrix.from_Matrix(matrix)
    return sp.Poly(dm.domain.to_sympy(dm.det()), s)


def _compare_tf_with_state_space(mod, point):
    """Internal states extend the impedance: check the generated coefficients against the generated
    state space instead, N(s)/D(s) = C (sI - A)^-1 B + D at a few s (the matrices are checked above)."""
    A, B, C, D = (np.asarray(getattr(mod, f)(**point), float) for f in
                  ("state_matrix", "state_input_matrix", "output_matrix", "feedthrough_matrix"))
    num, den = np.asarray(mod.tf_num(**point), float), np.asarray(mod.tf_den(**point), float)
    for sv in (0.7 + 3.1j, 2.0 + 17.0j, 0.3 + 60.0j):
        H = C @ np.linalg.solve(sv * np.eye(A.shape[0]) - A, B.astype(complex)) + D
        G = np.polyval(np.moveaxis(num, -1, 0), sv) / np.polyval(den, sv)
        assert np.allclose(G, H, rtol=1e-8, atol=1e-12 * np.max(np.abs(H)))


def _compare_generated_with_symbolic(name, scale):
    model = load_model(name)
    d = derive(model)
    mod = load_generated(model)
    point = {p.name: (p.default or 1.0) * f for p, f in zip(model.params, scale)}
    subs = {p.symbol: sp.Float(point[p.name], 20) for p in model.params}
    for fname, matrix in _symbolic(d).items():
        want = np.array(matrix.xreplace(subs).evalf(20), dtype=float)
        assert np.allclose(getattr(mod, fname)(**point), want, rtol=1e-12, atol=0), fname
    small = tf_policy(d.linear).expanded
    if d.linear.n_states and not small:
        _compare_tf_with_state_space(mod, point)
        return
    if small:
        den = [float(c.xreplace(subs).evalf(20)) for c in d.transfer.den.all_coeffs()]
    else:
        # Large models: sympy's own determinant of M s^2 + C s + K with the numbers put in (exact),
        # not the thousands-of-terms symbolic polynomial.
        rational = {k: sp.Rational(repr(float(v))) for k, v in subs.items()}
        lin = d.linear
        Z = (lin.M * s**2 + lin.C * s + lin.K).xreplace(rational)
        den = [float(c) for c in _det_poly(Z).all_coeffs()]
    assert _close(mod.tf_den(**point), den)
    num = mod.tf_num(**point)
    # Large models: the numerators of the first input's first outputs, at the point (Cramer's rule).
    inputs = model.inputs if small else model.inputs[:1]
    outputs = model.outputs if small else model.outputs[:3]
    for k, y in enumerate(outputs):
        for j, u in enumerate(inputs):
            if small:
                coeffs = [float(c.xreplace(subs).evalf(20)) for c in d.transfer.num[(y.name, u.name)].all_coeffs()]
            else:
                # y = c q with c = Cq (these outputs are positions); q solves Z q = r.
                r = (lin.B0[:, j] + lin.B1[:, j] * s).xreplace(rational)
                assert lin.Cv[k, :].is_zero_matrix and lin.Ca[k, :].is_zero_matrix
                bordered = Z.row_join(r).col_join((-lin.Cq[k, :].xreplace(rational)).row_join(
                    sp.Matrix([[lin.Du[k, j].xreplace(rational)]])))
                coeffs = [float(c) for c in _det_poly(bordered).all_coeffs()]
            assert _close(num[k, j, len(den) - len(coeffs):], coeffs), (y.name, u.name)
            assert not np.any(num[k, j, : len(den) - len(coeffs)])


def test_a_batch_of_100000_parameter_sets_in_one_call():
    model = load_model("quarter_car")
    mod = load_generated(model)
    rng = np.random.default_rng(3)
    k_s = 81000.0 * rng.uniform(0.5, 2.0, 100_000)
    A = mod.state_matrix(k_s=k_s)
    assert A.shape == (100_000, 4, 4)
    # Constant entries broadcast to the batch like every other entry.
    assert np.all(A[:, 0, 2] == 1.0) and np.all(A[:, 0, 0] == 0.0)
    for i in (0, 4321, 99_999):
        assert np.allclose(A[i], mod.state_matrix(k_s=k_s[i]))


def test_parameter_arrays_broadcast_against_each_other():
    mod = load_generated(load_model("quarter_car"))
    K = mod.stiffness_matrix(k_s=np.linspace(5e4, 9e4, 3)[:, None], k_t=np.linspace(2e5, 4e5, 4))
    assert K.shape == (3, 4, 2, 2)
    assert np.isclose(K[2, 3, 1, 1], 9e4 + 4e5)
    A, B, C, D = mod.state_space(m_s=np.array([200.0, 250.0]))
    assert A.shape == (2, 4, 4) and B.shape == (2, 4, 1) and C.shape == (2, 5, 4) and D.shape == (2, 5, 1)


def test_arguments_follow_the_declared_order_not_the_alphabet():
    model = load_model("quarter_car")
    mod = load_generated(model)
    declared = [p.name for p in model.params]
    assert declared != sorted(declared)
    assert list(mod.PARAMETERS) == declared
    for fname in ("stiffness_matrix", "state_space", "tf_num"):
        # Then the operating point, which every matrix function takes (unused in closed form).
        assert list(inspect.signature(getattr(mod, fname)).parameters) == [*declared, "equilibrium"]
    assert list(inspect.signature(mod.rhs).parameters)[:3] == ["state", "inputs", "input_rates"]
    assert list(mod.COORDINATES) == ["z_s", "z_u"] and list(mod.OUTPUTS)[:3] == ["z_s", "z_u", "travel"]


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_generated_module_imports_only_numpy_and_math_and_documents_units(name):
    source = (ROOT / "generated" / f"{name}.py").read_text()
    imports = [node for node in ast.walk(ast.parse(source)) if isinstance(node, (ast.Import, ast.ImportFrom))]
    # math: the scalar kernels' functions (symveh.codegen.scalar_kernels), from the standard library.
    assert [alias.name for node in imports for alias in node.names] == ["math", "numpy"]
    model = load_model(name)
    doc = load_generated(model).stiffness_matrix.__doc__
    for p in model.params:
        assert f"{p.description} [{p.unit}]" in doc


def test_rhs_jacobian_matches_finite_differences():
    model = load_model("quarter_car")
    mod = load_generated(model)
    x = np.array([0.01, -0.02, 0.3, -0.1])
    J = mod.rhs_jacobian(x, [0.005], [0.1], c_t=564.0)
    eps = 1e-7
    fd = np.column_stack([(mod.rhs(x + eps * e, [0.005], [0.1], c_t=564.0) - mod.rhs(x - eps * e, [0.005], [0.1], c_t=564.0))
                          / (2 * eps) for e in np.eye(4)])
    assert np.allclose(J, fd, rtol=1e-6, atol=1e-3)


#: Models whose rendering is compared with the shipped file under another hash seed (which is
#: also their sync check): a small one, and one with structural masks and internal states (the
#: nonlinear full car, with its numeric equilibrium, costs four times as much in a fresh process).
HASH_SEED_MODELS = {"quarter_car": ("1",), "quarter_car_semiactive": ("12345",)}


@pytest.mark.parametrize(("name", "seeds"), HASH_SEED_MODELS.items())
def test_rendering_is_deterministic_across_hash_seeds(name, seeds):
    code = "from symveh import load_model; from symveh.codegen.files import render_file; " \
           f"import sys; sys.stdout.write(render_file(load_model({name!r})))"
    outputs = set()
    for seed in seeds:
        env = {**os.environ, "PYTHONHASHSEED": seed}
        outputs.add(subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True).stdout)
    assert len(outputs) == 1
    assert outputs.pop() == (ROOT / "generated" / f"{name}.py").read_text()


@pytest.mark.parametrize("name", [n for n in MODEL_NAMES if n not in HASH_SEED_MODELS])
def test_generated_files_are_in_sync_with_models(name):
    result = check_generated(load_model(name, ROOT), ROOT)
    assert result.ok, result.reason


@pytest.fixture
def project_copy(tmp_path):
    """A throwaway copy of the project's models/ and generated/."""
    for folder in ("models", "generated"):
        shutil.copytree(ROOT / folder, tmp_path / folder)
    return tmp_path


def test_check_names_hand_edited_stale_missing_and_orphan_files(project_copy):
    gen = project_copy / "generated"
    # Two models are enough for every status, and each check re-renders every model.
    for path in (project_copy / "models").glob("*.py"):
        if path.stem not in ("smd", "quarter_car"):
            path.unlink()
            (gen / path.name).unlink()
    (gen / "smd.py").write_text((gen / "smd.py").read_text().replace("numpy.zeros", "numpy.ones", 1))
    qc = project_copy / "models" / "quarter_car.py"
    qc.write_text(qc.read_text().replace("227.0", "230.0"))
    (gen / "extra.py").write_text("# nothing\n")
    proc = run_symveh("generate", "--check", "--root", str(project_copy))
    assert proc.returncode == 1
    assert "HAND-EDITED" in proc.stdout and "smd.py" in proc.stdout
    assert "STALE" in proc.stdout and "quarter_car.py changed" in proc.stdout
    assert "ORPHAN" in proc.stdout and "extra.py" in proc.stdout
    (gen / "smd.py").unlink()
    proc = run_symveh("generate", "--check", "--root", str(project_copy))
    assert "MISSING" in proc.stdout
    # generate repairs all of it.
    assert run_symveh("generate", "--root", str(project_copy)).returncode == 0
    (gen / "extra.py").unlink()
    assert run_symveh("generate", "--check", "--root", str(project_copy)).returncode == 0


def test_a_failing_write_leaves_the_old_file_intact(project_copy, monkeypatch):
    target = project_copy / "generated" / "smd.py"
    before = target.read_text()
    model = load_model(str(project_copy / "models" / "smd.py"))

    def boom(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(files.os, "replace", boom)
    with pytest.raises(OSError):
        files.atomic_write(target, "broken")
    assert target.read_text() == before
    assert [p.name for p in target.parent.iterdir() if p.name.endswith(".tmp")] == []
    monkeypatch.undo()
    assert files.generate(model, project_copy) == target


def test_generated_files_get_the_usual_permissions(project_copy):
    target = project_copy / "generated" / "smd.py"
    target.unlink()
    files.generate(load_model(str(project_copy / "models" / "smd.py")), project_copy)
    umask = os.umask(0)
    os.umask(umask)
    assert stat.S_IMODE(target.stat().st_mode) == 0o666 & ~umask


def test_a_model_that_fails_to_derive_writes_nothing(project_copy):
    bad = project_copy / "models" / "smd.py"
    bad.write_text(bad.read_text().replace("spec.newton(x,", "spec.newton(x, sp.Symbol('zeta') +"))
    before = (project_copy / "generated" / "smd.py").read_text()
    proc = run_symveh("generate", "smd", "--root", str(project_copy))
    assert proc.returncode == 2 and "undeclared symbol" in proc.stderr and "Traceback" not in proc.stderr
    assert (project_copy / "generated" / "smd.py").read_text() == before


def test_stale_file_is_not_used_for_numbers(project_copy, capsys):
    qc = project_copy / "models" / "quarter_car.py"
    qc.write_text(qc.read_text().replace("227.0", "230.0"))
    model = load_model(str(qc))
    mod = load_generated(model, project_copy)
    assert mod.DEFAULTS["m_s"] == 230.0
    assert "out of date" in capsys.readouterr().err
