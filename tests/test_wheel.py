"""A wheel installed into a fresh virtual environment works from any folder.

Needs the package registry for the build backend and the dependencies; set
SYMVEH_OFFLINE=1 to skip it where there is none (CI always runs it).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import venv
from pathlib import Path

import pytest
from conftest import MODEL_NAMES, ROOT

pytestmark = [
    pytest.mark.network,
    pytest.mark.skipif(os.environ.get("SYMVEH_OFFLINE") == "1", reason="SYMVEH_OFFLINE=1: no package registry"),
]


def _run(cmd, cwd, **kw):
    # Without PYTHONPATH: a checkout on it would shadow the installed wheel (the fresh venv must stand alone).
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=900, env=env, **kw)


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """A fresh venv with the symveh wheel installed; returns (bin folder, a foreign work folder)."""
    base = tmp_path_factory.mktemp("wheel")
    dist = base / "dist"
    proc = _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(dist), str(ROOT)], cwd=base)
    assert proc.returncode == 0, proc.stderr
    wheels = list(dist.glob("symveh-*.whl"))
    assert len(wheels) == 1
    env_dir = base / "venv"
    venv.create(env_dir, with_pip=True)
    bindir = env_dir / ("Scripts" if os.name == "nt" else "bin")
    proc = _run([str(bindir / "python"), "-m", "pip", "install", "-q", str(wheels[0])], cwd=base)
    assert proc.returncode == 0, proc.stderr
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


def test_installed_wheel_derives_and_computes_from_its_shipped_code(installed):
    # Deriving works in the fresh environment; `generate --check` below derives every model
    # (and the suite's own `check` runs every model's checks in this checkout).
    bindir, elsewhere = installed
    proc = _run([str(bindir / "symveh"), "show", "quarter_car"], cwd=elsewhere)
    assert proc.returncode == 0 and "agree" in proc.stdout, proc.stderr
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
    # ... and the installed package re-derives it to the same bytes.
    proc = _run([str(bindir / "python"), "-m", "symveh", "generate", "--check", "quarter_car"], cwd=elsewhere)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert Path(proc.stdout.split()[1]).parts[-3:-1] == ("symveh", "generated")


def test_installed_wheel_refuses_to_write_its_generated_copy(installed):
    bindir, elsewhere = installed
    proc = _run([str(bindir / "symveh"), "generate", "smd"], cwd=elsewhere)
    assert proc.returncode == 2 and "installed package" in proc.stderr and "Traceback" not in proc.stderr
    proc = _run([str(bindir / "symveh"), "generate", "--check", "smd"], cwd=elsewhere)
    assert proc.returncode == 0, proc.stdout + proc.stderr
