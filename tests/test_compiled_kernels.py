"""The generated scalar kernels (nonlinear functions, state space) and their numba compilation against numpy."""

from __future__ import annotations

import numpy as np
import pytest

from symveh.errors import SymvehError
from symveh.loader import load_model
from symveh.numeric import compiled
from symveh.numeric.compiled import nonlinear_kernels, pack_parameters
from symveh.numeric.loader import load_generated
from symveh.numeric.state_space_kernels import choose_state_space_backend, state_space_arrays
from tests.conftest import MODEL_NAMES, ROOT


def _point(mod, seed=3):
    """One state point near rest, small inputs and rates (a single row)."""
    rng = np.random.default_rng(seed)
    nx, nu = len(mod.NONLINEAR_STATES), len(mod.INPUTS)
    x = rng.normal(size=(1, nx)) * 0.01
    x[0, :len(mod.COORDINATES) + 0] += np.asarray(mod.static_equilibrium(), dtype=float)[:len(mod.COORDINATES)]
    return x, rng.normal(size=(1, nu)) * 0.01, rng.normal(size=(1, nu)) * 0.1


def _numpy_reference(mod, x, u, ud):
    out = {"rhs": mod.rhs(x, u, ud), "rhs_jacobian": mod.rhs_jacobian(x, u, ud)}
    if mod.OUTPUTS:
        out["outputs"] = mod.outputs(x, u, ud)
    return out


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_scalar_kernels_equal_the_numpy_functions(name):
    # The kernels run as plain Python here (the very source numba compiles), on every built-in model.
    mod = load_generated(load_model(name, ROOT))
    x, u, ud = _point(mod)
    p = pack_parameters(mod, mod.DEFAULTS)[None]
    for function, expected in _numpy_reference(mod, x, u, ud).items():
        out = np.zeros(expected.shape)
        getattr(mod, f"{function}_kernel")(x, u, ud, p, out)
        np.testing.assert_allclose(out, expected, rtol=1e-12, atol=1e-12 * max(1.0, np.max(np.abs(expected))),
                                   err_msg=f"{name}.{function}")


@pytest.mark.parametrize("name", ["smd"])
def test_numba_kernels_equal_the_numpy_path(name):
    # The smallest model, as compiling is seconds per kernel on a cold cache (a fresh clone); the test above
    # checks the same source on every model, and benchmarks/bench_nonlinear.py checks full_car_nl compiled.
    pytest.importorskip("numba")
    mod = load_generated(load_model(name, ROOT))
    x, u, ud = _point(mod)
    rows = np.concatenate([x, 2 * x])  # two rows, the second with its own parameters
    params = pack_parameters(mod, mod.DEFAULTS)
    params = np.stack([params, params * 1.1])
    fast, ref = nonlinear_kernels(mod, "numba"), nonlinear_kernels(mod, "numpy")
    assert fast.backend == "numba"
    for f in ("rhs", "jacobian", "outputs"):
        np.testing.assert_allclose(getattr(fast, f)(rows, u, ud, params), getattr(ref, f)(rows, u, ud, params),
                                   rtol=1e-12, atol=1e-9, err_msg=f"{name}.{f}")
    rhs, jac, out = fast.single(params[0])
    np.testing.assert_allclose(rhs(x[0], u[0], ud[0]), ref.rhs(x[0], u[0], ud[0], params[0]), rtol=1e-12, atol=1e-12)


def test_backend_choice(monkeypatch):
    mod = load_generated(load_model("smd", ROOT))
    with pytest.raises(SymvehError, match="unknown kernel backend 'cuda'"):
        nonlinear_kernels(mod, "cuda")
    monkeypatch.setattr(compiled, "numba_available", lambda: False)
    with pytest.raises(SymvehError, match="pip install 'symveh\\[fast\\]'"):
        nonlinear_kernels(mod, "numba")
    monkeypatch.setenv(compiled.BACKEND_ENV, "auto")
    assert compiled.choose_backend(mod, "auto") == "python"
    monkeypatch.setenv(compiled.BACKEND_ENV, "numpy")
    assert compiled.choose_backend(mod, "auto") == "numpy"
    assert compiled.choose_backend(mod, "python") == "python"  # an explicit choice beats the variable
    monkeypatch.setenv(compiled.BACKEND_ENV, "auto")
    monkeypatch.setattr(compiled, "numba_available", lambda: True)
    assert compiled.choose_backend(mod, "auto") == "numba"


def test_interpreted_single_design_is_the_numpy_path_even_where_math_raises():
    # One design through the interpreter's kernels; at a state where math raises (the sine of an infinite
    # roll angle), the call falls back to numpy's nan instead of an exception.
    mod = load_generated(load_model("full_car_nl", ROOT))
    x, u, ud = _point(mod)
    p = pack_parameters(mod, mod.DEFAULTS)
    fast, ref = nonlinear_kernels(mod, "python"), nonlinear_kernels(mod, "numpy")
    for f, single in zip(("rhs", "jacobian", "outputs"), fast.single(p)):
        np.testing.assert_allclose(single(x[0], u[0], ud[0]), getattr(ref, f)(x[0], u[0], ud[0], p),
                                   rtol=1e-12, atol=1e-12, err_msg=f)
    huge = x[0].copy()
    huge[: len(mod.COORDINATES)] = np.inf
    with pytest.raises(ValueError, match="math domain"):  # what the bare kernel does there
        mod.rhs_kernel(huge[None], u, ud, p[None], np.zeros((1, len(huge))))
    with np.errstate(all="ignore"):
        expected = ref.rhs(huge, u[0], ud[0], p)
        np.testing.assert_array_equal(fast.single(p)[0](huge, u[0], ud[0]), expected)
    assert np.isnan(expected).any()


# --------------------------------------------------------------------------- state-space kernels


def _batch(mod):
    """Two designs with every parameter moved by its own factor (a batch of shape (2,))."""
    rng = np.random.default_rng(5)
    return {p: mod.DEFAULTS[p] * rng.uniform(0.8, 1.25, size=2) if mod.DEFAULTS[p] else mod.DEFAULTS[p]
            for p in mod.PARAMETERS}


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_state_space_kernels_equal_the_numpy_functions(name):
    # The kernels run as plain Python (the source numba compiles), for one design and for a batch.
    mod = load_generated(load_model(name, ROOT))
    for values in ({}, _batch(mod)):
        expected = state_space_arrays(mod, values, backend="numpy")
        got = state_space_arrays(mod, values, backend="python")
        for letter, e, g in zip("ABCD", expected, got):
            assert g.shape == e.shape, f"{name}.{letter}"
            np.testing.assert_allclose(g, e, rtol=1e-12, atol=1e-13 * max(1.0, np.max(np.abs(e), initial=0.0)),
                                       err_msg=f"{name}.{letter}")


def test_numba_state_space_kernels_equal_the_numpy_path():
    pytest.importorskip("numba")
    mod = load_generated(load_model("smd", ROOT))
    values = {"k": np.array([[400.0], [800.0]]), "c": np.array([2.0, 4.0, 8.0])}  # a (2, 3) batch
    A, B = state_space_arrays(mod, values, "AB", backend="numba")
    A0, B0 = mod.state_matrix(**values), mod.state_input_matrix(**values)
    assert A.shape == (2, 3, 2, 2) and B.shape == (2, 3, 2, 1)
    np.testing.assert_allclose(A, A0, rtol=1e-14)
    np.testing.assert_allclose(B, B0, rtol=1e-14)


def test_state_space_backend_choice(monkeypatch):
    mod = load_generated(load_model("smd", ROOT))
    with pytest.raises(SymvehError, match="unknown state-space backend 'gpu'"):
        state_space_arrays(mod, {}, backend="gpu")
    monkeypatch.setenv(compiled.BACKEND_ENV, "auto")
    assert choose_state_space_backend(mod, 1) == "python"
    monkeypatch.setattr(compiled, "numba_available", lambda: False)
    assert choose_state_space_backend(mod, 1000) == "numpy"
    monkeypatch.setattr(compiled, "numba_available", lambda: True)
    assert choose_state_space_backend(mod, 1000) == "numba"
    monkeypatch.setenv(compiled.BACKEND_ENV, "numpy")  # the reference path for every batch size
    assert choose_state_space_backend(mod, 1) == choose_state_space_backend(mod, 1000) == "numpy"
    monkeypatch.setenv(compiled.BACKEND_ENV, "python")  # the interpreter for one design only
    assert (choose_state_space_backend(mod, 1), choose_state_space_backend(mod, 1000)) == ("python", "numpy")


def test_numba_cache_entries_are_keyed_by_the_compile_options(monkeypatch, tmp_path):
    # numba's cache ignores compile flags: other options must not load kernels cached under these.
    numba = pytest.importorskip("numba")
    monkeypatch.setattr(numba.config, "CACHE_DIR", str(tmp_path))
    mod = load_generated(load_model("smd", ROOT))
    monkeypatch.setattr(compiled, "_COMPILED", {})
    compiled.compiled_kernel(mod, "outputs_kernel")
    first = {p.name for p in tmp_path.rglob("*.nbi")}
    monkeypatch.setattr(compiled, "_COMPILED", {})
    monkeypatch.setitem(compiled._OPTIONS, "outputs_kernel", {"fastmath": {"nnan", "ninf"}})
    kernel = compiled.compiled_kernel(mod, "outputs_kernel")
    second = {p.name for p in tmp_path.rglob("*.nbi")}
    assert len(first) == 1 and len(second) == 2, (first, second)
    x, u, ud = _point(mod)
    out = np.zeros((1, len(mod.OUTPUTS)))
    kernel(x, u, ud, pack_parameters(mod, mod.DEFAULTS)[None], out)
    np.testing.assert_allclose(out, mod.outputs(x, u, ud), rtol=1e-12)
