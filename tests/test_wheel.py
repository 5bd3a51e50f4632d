"""A wheel installed into a fresh virtual environment works from any folder, on the oldest supported stack.

The fresh environment gets the oldest sympy and python-control that pyproject.toml
allows (the suite's own environment has the newest), so the shipped generated code is
checked for sync under the oldest sympy and its numbers compared with the newest's.
Needs the package registry for the build backend and the dependencies; set
SYMVEH_OFFLINE=1 to skip it where there is none (CI always runs it).
"""

from __future__ import annotations

import json
import os
import re
import sys
import sysconfig
import tomllib
import venv
from pathlib import Path

import pytest
from busy import run_cpu_bounded
from conftest import MODEL_NAMES, ROOT

pytestmark = [
    pytest.mark.network,
    pytest.mark.xdist_group("wheel"),  # one worker builds the wheel and its venv (-n auto --dist loadgroup)
    pytest.mark.skipif(os.environ.get("SYMVEH_OFFLINE") == "1", reason="SYMVEH_OFFLINE=1: no package registry"),
]


#: The packages installed at the lowest version pyproject.toml allows.
OLDEST = ("sympy", "control")


def _oldest_pins() -> list[str]:
    deps = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["dependencies"]
    found = {m["name"]: m["low"] for d in deps if (m := re.match(r"(?P<name>[\w-]+)>=(?P<low>[\w.]+)", d))}
    return [f"{name}=={found[name]}" for name in OLDEST]


def _run(cmd, cwd, **kw):
    # Without PYTHONPATH: a checkout on it would shadow the installed wheel (the fresh venv must stand alone).
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    # pip waits on the package registry (a server), so the wall deadline stays, generous at 900 s, and leaves
    # out the time pip and its children wait for a core; the CPU seconds are the kernel's to count.
    return run_cpu_bounded(cmd, 900, wall=900, cwd=cwd, capture_output=True, text=True, env=env, **kw)


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """A fresh venv with the symveh wheel and the oldest allowed sympy and control; returns (bin folder, a foreign work folder)."""
    base = tmp_path_factory.mktemp("wheel")
    dist = base / "dist"
    proc = _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(dist), str(ROOT)], cwd=base)
    assert proc.returncode == 0, proc.stderr
    wheels = list(dist.glob("symveh-*.whl"))
    assert len(wheels) == 1
    env_dir = base / "venv"
    venv.create(env_dir, with_pip=False)  # the suite's own pip installs into it (pip --python)
    bindir = env_dir / ("Scripts" if os.name == "nt" else "bin")
    # The heavy dependencies (numpy, scipy, matplotlib, ...) come from the suite's environment, behind
    # the fresh one's own site-packages, where the wheel and the oldest sympy and control go: the
    # install takes seconds instead of half a minute, and `pip check` still holds the wheel's declared
    # requirements against what it runs with.
    purelib = _run([str(bindir / "python"), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                   cwd=base).stdout.strip()
    (Path(purelib) / "zz_suite_environment.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    pip = [sys.executable, "-m", "pip", "--python", str(bindir / "python")]
    proc = _run([*pip, "install", "-q", "--no-deps", "--force-reinstall", str(wheels[0]),
                 *_oldest_pins(), "mpmath"], cwd=base)
    assert proc.returncode == 0, proc.stderr
    proc = _run([*pip, "check"], cwd=base)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    elsewhere = base / "elsewhere"
    elsewhere.mkdir()
    return bindir, elsewhere


def test_installed_wheel_lists_every_builtin_model(installed):
    bindir, elsewhere = installed
    proc = _run([str(bindir / "symveh"), "list", "--json"], cwd=elsewhere)
    assert proc.returncode == 0, proc.stderr
    rows = json.loads(proc.stdout)
    assert [r["name"] for r in rows] == MODEL_NAMES
    assert all("site-packages" in r["path"] for r in rows)
    proc = _run([str(bindir / "python"), "-c", "import sympy, control; print(sympy.__version__, control.__version__)"],
                cwd=elsewhere)
    assert proc.stdout.split() == [pin.split("==")[1] for pin in _oldest_pins()]


def test_installed_wheel_derives_and_computes_from_its_shipped_code(installed):
    # Deriving works in the fresh environment: `generate --check` below derives a model
    # (and the suite's own `check` runs every model's checks in this checkout).
    bindir, elsewhere = installed
    # Every model's shipped generated module is imported as it is (never rebuilt in memory) and computes.
    script = ("import json, symveh\nfrom symveh import numeric\n"
              f"print(json.dumps({{n: len(numeric.modes(symveh.load_model(n)).poles) for n in {MODEL_NAMES!r}}}))")
    proc = _run([str(bindir / "python"), "-c", script], cwd=elsewhere)
    assert proc.returncode == 0 and "out of date" not in proc.stderr, proc.stderr
    assert sorted(json.loads(proc.stdout)) == sorted(MODEL_NAMES) and all(json.loads(proc.stdout).values())


def test_installed_wheel_generated_copy_is_in_sync_and_python_m_works(installed):
    bindir, elsewhere = installed
    # The installed copy is the checkout's, byte for byte (the checkout's sync is tested in-process) ...
    proc = _run([str(bindir / "python"), "-c", "import symveh.generated as g; print(g.__path__[0])"], cwd=elsewhere)
    shipped = Path(proc.stdout.strip())
    assert {p.name: p.read_bytes() for p in shipped.glob("*.py") if p.name != "__init__.py"} == \
        {p.name: p.read_bytes() for p in (ROOT / "generated").glob("*.py") if p.name != "__init__.py"}
    # ... and the oldest sympy re-derives it to the same bytes: four_wheel, whose tyre-load derivative once
    # printed otherwise before sympy 1.13 (every model was checked so by hand; all take 100 s).
    proc = _run([str(bindir / "python"), "-m", "symveh", "generate", "--check", "four_wheel"], cwd=elsewhere)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert Path(proc.stdout.split()[1]).parts[-3:-1] == ("symveh", "generated")


#: Commands whose JSON must not depend on the stack: exact coefficients, and a numeric equilibrium's modes.
SAME_JSON = [("tf", "quarter_car", "--input", "z_r", "--output", "z_s", "--json"), ("modes", "full_car_nl", "--json")]


def test_oldest_stack_gives_the_same_json_as_the_newest(installed, cli):
    bindir, elsewhere = installed
    # One process for both commands (each start imports sympy and control).
    script = ("import contextlib, io, json\nfrom symveh.cli import main\nouts = []\n"
              f"for args in {SAME_JSON!r}:\n"
              "    with contextlib.redirect_stdout(io.StringIO()) as out:\n        assert main(list(args)) == 0\n"
              "    outs.append(json.loads(out.getvalue()))\nprint(json.dumps(outs))")
    proc = _run([str(bindir / "python"), "-c", script], cwd=elsewhere)
    assert proc.returncode == 0 and "out of date" not in proc.stderr, proc.stderr
    newest = []
    for args in SAME_JSON:
        status, out, err = cli(*args)
        assert status == 0, err
        newest.append(json.loads(out))
    assert json.loads(proc.stdout) == newest


def test_installed_wheel_refuses_to_write_its_generated_copy(installed):
    bindir, elsewhere = installed
    proc = _run([str(bindir / "symveh"), "generate", "smd"], cwd=elsewhere)
    assert proc.returncode == 2 and "installed package" in proc.stderr and "Traceback" not in proc.stderr
    proc = _run([str(bindir / "symveh"), "generate", "--check", "smd"], cwd=elsewhere)
    assert proc.returncode == 0, proc.stdout + proc.stderr
