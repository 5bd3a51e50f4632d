"""One numeric interface: the GeneratedModule protocol, the loader, ParameterSet, the TF lookup and policy."""

from __future__ import annotations

import ast
import importlib.util
import inspect
import textwrap
from collections.abc import Mapping

import numpy as np
import pytest
from conftest import MODEL_NAMES, ROOT

from symveh import SymvehError, derive, load_model, numeric
from symveh.analysis import metrics
from symveh.analysis.frequency import frequency_response
from symveh.analysis.roads import Step, parse_road
from symveh.analysis.simulate import batch_parameters, simulate_linear
from symveh.cli import main
from symveh.codegen import files
from symveh.numeric import loader, parameters
from symveh.numeric.parameters import ParameterSet
from symveh.numeric.protocol import GeneratedModule, members
from symveh.transfer_policy import tf_policy


def _import_file(name):
    spec = importlib.util.spec_from_file_location(f"interface_{name}", ROOT / "generated" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


# --------------------------------------------------------------------------- the protocol


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_every_generated_file_has_exactly_the_protocol_members(name):
    mod = _import_file(name)
    assert isinstance(mod, GeneratedModule)
    public = {k for k in vars(mod) if not k.startswith("_")} - {"numpy", "math"}  # its imports
    assert public == members()


#: Functions evaluated at the operating point: each takes ``equilibrium=`` in every model.
AT_POINT = ("mass_matrix", "damping_matrix", "stiffness_matrix", "input_matrix", "input_rate_matrix", "state_matrix",
            "state_input_matrix", "output_matrix", "feedthrough_matrix", "state_space", "output_maps", "tf_den",
            "tf_num", "tf_pair")


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_every_model_calls_its_functions_the_same_way(name):
    mod = _import_file(name)
    for fname in AT_POINT:
        params = inspect.signature(getattr(mod, fname)).parameters
        assert "equilibrium" in params and set(mod.PARAMETERS) <= set(params), fname
    for fname in ("rhs", "rhs_jacobian", "outputs"):
        assert list(inspect.signature(getattr(mod, fname)).parameters)[:3] == ["state", "inputs", "input_rates"]


def test_the_protocol_lists_what_the_generator_emits_for_small_and_large_models():
    # The 1-DOF and the 7-DOF model differ in size only, not in interface.
    assert {"tf_pair", "static_equilibrium", "output_maps", "EquilibriumError", "INTERNAL_STATES",
            "state_coupling_matrix", "impedance_matrices"} <= members()
    assert not isinstance(object(), GeneratedModule)


def test_a_function_that_does_not_apply_says_why():
    mod = numeric.load_generated(load_model("smd"))
    with pytest.raises(ValueError, match="closed form, so it has no static_residual"):
        mod.static_residual([0.0])


def test_closed_form_equilibrium_is_the_origin_for_a_model_measured_from_it():
    mod = numeric.load_generated(load_model("full_car"))
    q = mod.static_equilibrium(m_s=np.array([1000.0, 1200.0, 1400.0]))
    assert q.shape == (3, 7) and not q.any()


HANGING = '''
"""A mass hanging on a spring under gravity, measured from the spring's free length."""

from symveh import ModelSpec, t

spec = ModelSpec("hanging", "Mass on a spring under gravity", __doc__)
m = spec.param("m", 2.0, "kg", "mass")
k = spec.param("k", 800.0, "N/m", "spring rate")
c = spec.param("c", 10.0, "N*s/m", "damper", constraint="nonnegative")
g = spec.param("g", 9.81, "m/s**2", "gravity")
x = spec.coordinate("x", "m", "position, up, from the free length")
F = spec.input("F", "N", "force, up")
spec.output("x", x, "m", "position")
spec.newton(x, m * x.diff(t, 2), F - k * x - c * x.diff(t) - m * g, body="mass")
spec.mass(m, x.diff(t))
spec.spring(k, x)
spec.damper(c, x.diff(t))
spec.potential(m * g * x)
spec.generalized_force(x, F)
MODEL = spec.build()
'''


@pytest.fixture(scope="module")
def hanging(tmp_path_factory):
    path = tmp_path_factory.mktemp("hanging") / "hanging.py"
    path.write_text(HANGING)
    return load_model(str(path))


def test_closed_form_equilibrium_off_the_origin_comes_from_the_generated_module(hanging):
    mod = numeric.load_generated(hanging)
    assert isinstance(mod, GeneratedModule) and mod.OPERATING_POINT == "closed form"
    m, k = np.array([1.0, 3.0]), 500.0
    assert np.allclose(mod.static_equilibrium(m=m, k=k, g=9.81)[:, 0], -m * 9.81 / k, rtol=1e-14)
    # tf_pair of a small model: x/F = 1 / (m s^2 + c s + k).
    num, den = mod.tf_pair("x", "F", m=2.0, c=10.0, k=800.0)
    assert np.allclose(den, [2.0, 10.0, 800.0]) and np.allclose(num, [0.0, 0.0, 1.0])


def _generated_module_names(func: ast.AST) -> set[str]:
    """Names bound to a generated module in ``func``: ``x = load_generated(...)`` (also in tuples)."""
    names = set()
    for node in ast.walk(func):
        if isinstance(node, ast.Assign) and isinstance(node.value, ast.Call | ast.Tuple):
            calls = node.value.elts if isinstance(node.value, ast.Tuple) else [node.value]
            targets = node.targets[0].elts if isinstance(node.targets[0], ast.Tuple) else node.targets
            for target, call in zip(targets, calls):
                fn = call.func if isinstance(call, ast.Call) else None
                called = getattr(fn, "id", None) or getattr(fn, "attr", None)
                if called == "load_generated" and isinstance(target, ast.Name):
                    names.add(target.id)
    return names


def _probes(source: str) -> list[int]:
    """Lines where hasattr/getattr is applied to a generated module."""
    found = []
    tree = ast.parse(source)
    for func in [n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)]:
        mods = _generated_module_names(func)
        for node in ast.walk(func):
            if isinstance(node, ast.Call) and getattr(node.func, "id", None) in ("hasattr", "getattr") and node.args:
                first = node.args[0]
                direct = isinstance(first, ast.Call) and "load_generated" in ast.unparse(first.func)
                if direct or (isinstance(first, ast.Name) and first.id in mods):
                    found.append(node.lineno)
    return found


def test_the_probe_finder_finds_a_probe():
    sample = textwrap.dedent("""
        def f(model):
            mod = load_generated(model)
            return hasattr(mod, "tf_pair"), getattr(loader.load_generated(model), "x"), getattr(model, "y")
    """)
    assert _probes(sample) == [4, 4]


@pytest.mark.parametrize("path", sorted((ROOT / "symveh").rglob("*.py")), ids=lambda p: str(p.relative_to(ROOT)))
def test_no_caller_probes_a_generated_module(path):
    assert _probes(path.read_text()) == []


# --------------------------------------------------------------------------- the loader


@pytest.fixture
def project(tmp_path):
    """A project folder with the smd model and its generated file."""
    (tmp_path / "models").mkdir()
    (tmp_path / "generated").mkdir()
    for folder in ("models", "generated"):
        (tmp_path / folder / "smd.py").write_text((ROOT / folder / "smd.py").read_text())
    return tmp_path


def _snapshot(folder):
    return {p.name: (p.read_bytes(), p.stat().st_mtime_ns) for p in folder.iterdir()}


def test_a_stale_file_is_named_once_with_its_command_and_nothing_is_written(project, capsys, monkeypatch):
    source = project / "models" / "smd.py"
    source.write_text(source.read_text().replace("400.0", "900.0"))
    before = _snapshot(project / "generated")
    model = load_model(str(source))
    mod = loader.load_generated(model, project)
    assert mod.DEFAULTS["k"] == 900.0  # built in memory from the model as it is now
    err = capsys.readouterr().err
    assert err.count("out of date") == 1 and "smd.py changed since it was generated" in err
    assert f"symveh generate smd --root {project}" in err
    # Once per process: a fresh load of the same file (the cache cleared) says nothing more.
    monkeypatch.setattr(loader, "_CACHE", {})
    assert loader.load_generated(load_model(str(source)), project).DEFAULTS["k"] == 900.0
    assert capsys.readouterr().err == ""
    assert _snapshot(project / "generated") == before


def test_the_command_has_no_root_when_run_from_the_project(project, monkeypatch):
    monkeypatch.chdir(project)
    model = load_model(str(project / "models" / "smd.py"))
    assert loader.fix_command(model, project / "generated" / "smd.py") == "symveh generate smd"


def test_a_file_lacking_protocol_members_is_not_used(project, capsys):
    gen = project / "generated" / "smd.py"
    text = gen.read_text()
    body = "".join(text.splitlines(keepends=True)[5:]).replace("def tf_pair(", "def _old_tf_pair(")
    header = text.splitlines(keepends=True)[:4] + [f"# body-sha256: {files._sha(body)}\n"]
    gen.write_text("".join(header) + body)
    mod = loader.load_generated(load_model(str(project / "models" / "smd.py")), project)
    assert isinstance(mod, GeneratedModule)
    assert "lacks tf_pair" in capsys.readouterr().err


def test_generate_refuses_to_write_into_an_installed_package(project, monkeypatch, capsys):
    monkeypatch.setattr(files, "PACKAGE_DIR", project.resolve())
    model = load_model(str(project / "models" / "smd.py"))
    before = _snapshot(project / "generated")
    with pytest.raises(SymvehError, match="installed package, which symveh never writes into"):
        files.generate(model, project)
    assert main(["generate", "smd", "--root", str(project)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "installed package" in err
    assert _snapshot(project / "generated") == before
    assert files.installed(project / "lib" / "python3.11" / "site-packages" / "x" / "generated")


# --------------------------------------------------------------------------- ParameterSet


@pytest.fixture(scope="module")
def qc():
    return load_model("quarter_car")


def test_a_parameter_set_converts_units_quantities_and_arrays_once(qc):
    from symveh.units import registry

    p = ParameterSet.of(qc, {"m_s": "500 lb", "k_s": registry().Quantity(462.0, "lbf/inch"),
                             "c_s": [1000.0, 2000.0, 3000.0], "k_t": np.array([[2e5], [3e5]])})
    assert p.scalar("m_s") == pytest.approx(500 * 0.45359237, rel=1e-12)
    assert p.scalar("k_s") == pytest.approx(462 * 4.4482216152605 / 0.0254, rel=1e-12)
    assert p.shape == (2, 3) and p.is_batch and p.model is qc
    assert list(p.si) == list(p) == [q.name for q in qc.params]  # every parameter, declared order
    assert dict(**p) == dict(p.si) and p["c_t"] == qc.defaults["c_t"]
    assert isinstance(p, Mapping) and len(list(p.values())) == len(qc.params)
    with pytest.raises(ValueError):
        p.si["c_s"][0] = 1.0  # frozen: arrays are read-only copies
    with pytest.raises(SymvehError, match="c_s has 3 values here"):
        p.scalar("c_s")
    with pytest.raises(SymvehError, match="modes needs one parameter set, but c_s, k_t are arrays"):
        numeric.modes(qc, p)


@pytest.mark.parametrize(("overrides", "message"), [
    ({"c_s": [1.0, 2.0], "k_s": [1.0, 2.0, 3.0]}, "do not broadcast together"),
    ({"m_s": [200.0, -1.0]}, "some values of m_s break its constraint"),
    ({"m_s": [200.0, np.inf]}, "not all finite"),
    ({"m_s": "3 m"}, "dimension"),
    ({"m_s": object()}, "not a number"),
    ({"nope": 1.0}, "unknown parameter"),
])
def test_bad_parameter_sets_are_refused_in_one_sentence(qc, overrides, message):
    with pytest.raises(SymvehError, match=message):
        ParameterSet.of(qc, overrides)


def test_a_quantity_of_the_wrong_dimension_is_refused(qc):
    from symveh.units import registry

    with pytest.raises(SymvehError, match="m_s is in kg"):
        ParameterSet.of(qc, {"m_s": registry().Quantity(1.0, "m")})


def test_a_parameter_set_is_validated_once_and_passes_through(qc, monkeypatch):
    p = ParameterSet.of(qc, {"c_s": np.linspace(1000.0, 4000.0, 4)})
    assert ParameterSet.of(qc, p) is p and batch_parameters(qc, p) == (p, (4,))

    def boom(*args):
        raise AssertionError("validated twice")

    monkeypatch.setattr(parameters, "_check", boom)
    numeric.parameter_values(qc, p)
    numeric.state_space_matrices(qc, p)
    frequency_response(qc, "z_r", "z_s", [1.0, 10.0], p)
    num, den = numeric.coefficients(qc, "z_r", "z_s", p)
    assert num.shape[0] == den.shape[0] == 4
    ride = metrics.frequency_domain(qc, parse_road("iso:C,speed=20"), [metrics.parse_metric(qc, "rms:z_s")], p,
                                    points=50)
    assert ride["rms:z_s"].shape == (4,)
    assert simulate_linear(qc, Step(0.01), 0.1, 1e-2, p).outputs.shape[0] == 4


# --------------------------------------------------------------------------- TF lookup and policy


def test_batched_coefficients_equal_the_closed_form_of_the_smd():
    smd = load_model("smd")
    m = np.array([1.0, 2.0, 5.0])
    num, den = numeric.coefficients(smd, "F", "x", {"m": m, "k": 300.0})
    assert np.allclose(den, np.stack([m, np.full(3, 4.0), np.full(3, 300.0)], axis=-1))
    assert np.allclose(num, 1.0) and num.shape == (3, 1)
    assert numeric.tf_coefficients(smd, "F", "x", {"m": 2.0}) == ([1.0], [2.0, 4.0, 400.0])


def test_frequency_response_has_no_lookup_of_its_own():
    source = (ROOT / "symveh" / "analysis" / "frequency.py").read_text()
    assert not any(name in source for name in ("tf_pair", "tf_num", "tf_den", "NUM_DEGREE", "load_generated"))


@pytest.mark.parametrize(("name", "expanded", "symbolic", "symbolic_check", "nested"), [
    ("smd", True, True, True, False),
    ("half_car_4dof", True, True, False, False),
    ("full_car", False, True, False, True),
    ("full_car_nl", False, False, False, False),
])
def test_the_size_policy(name, expanded, symbolic, symbolic_check, nested):
    policy = tf_policy(derive(load_model(name)).linear)
    assert (policy.expanded, policy.symbolic, policy.symbolic_check, policy.nested_report) == (
        expanded, symbolic, symbolic_check, nested)
    # The generated module follows it: numeric determinants carry their structural masks.
    assert hasattr(_import_file(name), "_DEN_MASK") is (not expanded)
