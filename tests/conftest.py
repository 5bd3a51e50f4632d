"""Shared fixtures: the project root, built-in models, and a CLI runner."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from busy import busy_machine  # noqa: F401  (SYMVEH_BUSY_CORES=1: the run beside a busy loop per core)

from symveh.cli import main
from symveh.loader import builtin_names, load_model

ROOT = Path(__file__).resolve().parent.parent

# The suite runs the nonlinear functions as the interpreter's scalar kernels (what a machine without
# numba gets): compiling a large model with numba takes tens of seconds on a cold cache.
# tests/test_compiled_kernels.py checks both against the numpy reference; SYMVEH_KERNELS=auto runs
# the whole suite compiled.
os.environ.setdefault("SYMVEH_KERNELS", "python")
# No stored command output (symveh.derivation_cache): every test computes what it checks;
# tests/test_startup.py gives its commands a private cache folder.
os.environ["SYMVEH_CACHE_DIR"] = ""
MODEL_NAMES = builtin_names(ROOT)

#: Most workers ``-n auto`` starts: each derives the models its tests need and holds about 0.6 GB.
MAX_WORKERS = 8


@pytest.hookimpl(optionalhook=True)  # an xdist hook: the suite still runs with -p no:xdist
def pytest_xdist_auto_num_workers(config) -> int:
    """``-n auto``: one worker per core this process may run on, at most :data:`MAX_WORKERS`."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return max(1, min(cores, MAX_WORKERS))


@pytest.fixture(params=MODEL_NAMES)
def model(request):
    """Each built-in model in turn."""
    return load_model(request.param, ROOT)


@pytest.fixture
def cli(capsys, monkeypatch):
    """Run ``symveh ARGS`` in-process from the project root; return (status, stdout, stderr)."""
    monkeypatch.chdir(ROOT)

    def run(*args: str, cwd: Path | None = None):
        if cwd is not None:
            monkeypatch.chdir(cwd)
        try:
            status = main(list(args))
        except SystemExit as exc:  # argparse errors and --help
            status = exc.code
        out, err = capsys.readouterr()
        return status, out, err

    return run


def run_symveh(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    """Run ``python -m symveh ARGS`` in a subprocess."""
    return subprocess.run([sys.executable, "-m", "symveh", *args], cwd=cwd, capture_output=True, text=True)
