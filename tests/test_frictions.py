"""Small frictions of the command line: a quick start, pint only when a unit needs it, one-line output errors."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
from conftest import ROOT

from symveh.codegen import files

#: Imported by ``--version`` / ``--help`` they would cost seconds, not tenths.
HEAVY = ("sympy", "scipy", "control", "pint", "matplotlib")

_PROBE = """
import json, sys
from symveh.cli import main
from symveh import units
seen = {}
for args in (["--version"], ["--help"]):
    try:
        main(args)
    except SystemExit:
        pass
    seen[args[0]] = sorted(m for m in %(heavy)r if m in sys.modules)
main(["tf", "smd", "--input", "F", "--output", "x", "--set", "k=500", "--json"])
seen["plain number"] = ["pint" in sys.modules, units.registry.cache_info().currsize]
main(["tf", "smd", "--input", "F", "--output", "x", "--set", "k=0.5 N/mm", "--json"])
seen["unit string"] = ["pint" in sys.modules, units.registry.cache_info().currsize]
print(json.dumps(seen), file=sys.stderr)
"""


def test_version_and_help_need_no_sympy_and_pint_waits_for_a_unit():
    # One fresh interpreter (what a user's `symveh --version` is), in that order.
    proc = subprocess.run([sys.executable, "-c", _PROBE % {"heavy": HEAVY}], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    seen = json.loads(proc.stderr.strip().splitlines()[-1])
    assert seen["--version"] == [] and seen["--help"] == []
    assert seen["plain number"] == [False, 0]
    assert seen["unit string"] == [True, 1]


#: Every command that writes a file, at its cheapest, with the option naming the file.
WRITERS = [
    ("simulate", "smd", "--road", "step:1", "--input", "F", "--t-end", "0.02", "--plot", "{dir}/r.png"),
    ("bode", "smd", "--input", "F", "--output", "x", "--points", "5", "--csv", "{dir}/b.csv"),
    ("sweep", "quarter_car", "--param", "k_s=3e4:6e4:2", "--metric", "rms:z_s", "--road", "iso:A,speed=20",
     "--plot", "{dir}/s.png"),
    ("steady", "bicycle", "--speed", "20", "--step-steer", "{dir}/st.png", "--t-end", "0.5"),
    ("report", "smd", "--no-checks", "--output", "{dir}/smd.md"),
    ("export", "smd", "--lang", "mat", "--output", "{dir}/out"),
]


@pytest.mark.parametrize("args", WRITERS, ids=lambda a: a[0])
def test_an_unwritable_output_is_one_line_exit_2_and_leaves_nothing(cli, tmp_path, monkeypatch, args):
    def denied(path, data):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(files, "write_temp", denied)  # as root, a folder's mode would not stop the write
    status, out, err = cli(*(a.format(dir=tmp_path) for a in args))
    assert status == 2 and err.startswith("symveh: error: cannot write") and err.count("\n") == 1, err
    assert "Permission denied" in err and "Traceback" not in err
    assert list(tmp_path.iterdir()) == []
