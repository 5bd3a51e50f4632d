"""Hostile input through the real command line: exit 2 with one line, or a correct result, and nothing left behind.

Each case runs ``python -m symveh`` in a subprocess under a limit of CPU
seconds (not of the clock, which a busy machine runs out of) and a memory cap
(the cases run a few at a time, all in one module-scoped fixture).  A case asserts its exit status, exactly one line on stderr for an error, no
traceback, strict JSON where ``--json`` was given, and that the folder it
ran in holds exactly the files it should afterwards.  Cases that need no
process of their own (bad paths refused before any work) run in-process
through :func:`symveh.cli.main`.
"""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import pytest
from busy import communicate_bounded, cpu_cap, run_cpu_bounded
from conftest import ROOT

pytestmark = pytest.mark.xdist_group("fuzz_cli")  # one worker runs every case once (the module fixture)

#: CPU seconds a case may spend (RLIMIT_CPU): a hang guard that a busy machine cannot run out of.
CPU_LIMIT_S = 60
MEMORY_BYTES = 1 << 30  # 1 GB of address space: symveh's imports need about 0.6 GB


def _cap() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_BYTES, MEMORY_BYTES))


@dataclass
class Case:
    """One command line and what must hold after it."""

    id: str
    args: list[str]
    status: int
    stderr: str = ""  # a phrase the one error line must contain
    files: set[str] = field(default_factory=set)  # exactly the files in the folder afterwards (beyond the setup's)
    closed_stdout: bool = False  # the reader of stdout is gone before the command writes (| head -1)
    file_limit: int | None = None  # RLIMIT_FSIZE in bytes
    setup: str = ""  # name of a setup function below


def _project(folder: Path, models: dict[str, str]) -> None:
    (folder / "models").mkdir(parents=True)
    (folder / "generated").mkdir()
    for name, text in models.items():
        (folder / "models" / f"{name}.py").write_text(text)


SMD = (ROOT / "models" / "smd.py").read_text()
QC = (ROOT / "models" / "quarter_car.py").read_text()
SIM = ["simulate", "smd", "--road", "step:1", "--input", "F", "--t-end", "0.2"]


def setup_exit(folder: Path) -> None:
    (folder / "ender.py").write_text("import sys\nsys.exit(0)\n")


def setup_clash(folder: Path) -> None:
    _project(folder / "proj", {"zz_qc": QC})


def setup_empty(folder: Path) -> None:
    _project(folder / "proj", {})


def setup_leftover(folder: Path) -> None:
    _project(folder / "proj", {"smd": SMD})
    (folder / "proj" / "generated" / ".smd.py.4194304.abcdef.tmp").write_text("half")  # a pid above pid_max


def setup_corrupt(folder: Path) -> None:
    _project(folder / "proj", {"smd": SMD})
    (folder / "proj" / "generated" / "smd.py").write_bytes(b"\xff\xfe\x00\x01")


def setup_folder(folder: Path) -> None:
    _project(folder / "proj", {"smd": SMD})
    (folder / "proj" / "generated" / "smd.py").mkdir()


CASES = [
    # exit status
    Case("check-broken-pipe", ["check", "smd"], 0, closed_stdout=True),
    Case("verify-broken-pipe-not-equal", ["verify", "quarter_car", "K[0,1]", "k_s"], 1, closed_stdout=True),
    Case("model-calls-sys-exit", ["check", "ender.py"], 2, "tried to end the process", setup="setup_exit"),
    Case("model-name-300-chars", ["show", "q" * 300], 2, "is not a model name"),
    # the file system
    Case("declared-name-clash", ["generate", "--root", "proj"], 2, "declares the model 'quarter_car'",
         setup="setup_clash"),
    Case("root-without-the-model", ["generate", "smd", "--root", "proj"], 2, "unknown model 'smd' in",
         setup="setup_empty"),
    Case("leftover-temp-reported", ["generate", "--check", "--root", "proj"], 1, setup="setup_leftover"),
    Case("generated-not-utf8", ["modes", "smd", "--root", "proj", "--json"], 2, "not UTF-8", setup="setup_corrupt"),
    Case("generated-is-a-folder", ["generate", "--root", "proj"], 2, "it is a folder", setup="setup_folder"),
    # outputs
    Case("plot-into-missing-folder", [*SIM, "--csv", "a.csv", "--plot", "nodir/x.png"], 2, "does not exist"),
    Case("csv-cut-by-a-file-size-limit", [*SIM[:-1], "2", "--csv", "big.csv"], 2, "File too large",
         file_limit=16_000),
    Case("csv-and-plot-written", [*SIM, "--csv", "a.csv", "--plot", "a.svg", "--json"], 0, files={"a.csv", "a.svg"}),
    # JSON
    Case("bode-undamped-pole-json", ["bode", "smd", "--input", "F", "--output", "x", "--set", "c=0", "--json"], 0),
    Case("bode-overflow-json", ["bode", "smd", "--input", "F", "--output", "x", "--f-max", "1e300", "--json"], 2,
         "overflows"),
]


def _run(case: Case, folder: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT), "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1",
           "MPLBACKEND": "Agg"}
    limit = case.file_limit

    def pre() -> None:
        _cap()
        if limit is not None:
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    command = [sys.executable, "-m", "symveh", *case.args]
    if not case.closed_stdout:
        return run_cpu_bounded(command, CPU_LIMIT_S, cwd=folder, env=env, capture_output=True, text=True,
                               preexec_fn=pre)
    with subprocess.Popen(command, cwd=folder, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          text=True, preexec_fn=cpu_cap(CPU_LIMIT_S, pre)) as proc:
        proc.stdout.close()  # like `| head -1` that has already exited
        _, err = communicate_bounded(proc, CPU_LIMIT_S)
    return subprocess.CompletedProcess(command, proc.returncode, "", err)


def _listing(folder: Path) -> set[str]:
    return {str(p.relative_to(folder)) for p in folder.rglob("*") if "__pycache__" not in p.parts}


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory):
    """Every case run once, three at a time: id -> (case, process, files before, files after, folder)."""
    prepared = []
    for case in CASES:
        folder = tmp_path_factory.mktemp(case.id)
        if case.setup:
            globals()[case.setup](folder)
        prepared.append((case, folder, _listing(folder)))
    with ThreadPoolExecutor(max_workers=3) as pool:
        procs = list(pool.map(lambda item: _run(item[0], item[1]), prepared))
    return {case.id: (case, proc, before, _listing(folder), folder)
            for (case, folder, before), proc in zip(prepared, procs)}


def _strict_json(text: str):
    def refuse(token):
        raise ValueError(f"{token} is not a JSON number")

    return json.loads(text, parse_constant=refuse)


@pytest.mark.parametrize("case_id", [c.id for c in CASES])
def test_hostile_input(outcomes, case_id):
    case, proc, before, after, folder = outcomes[case_id]
    err = proc.stderr
    assert proc.returncode == case.status, err
    assert "Traceback" not in err and "Exception ignored" not in err
    if case.status == 2:
        assert len(err.strip().splitlines()) == 1 and err.startswith("symveh: error: ") and case.stderr in err
        assert proc.stdout == ""
    if "--json" in case.args and case.status == 0:
        _strict_json(proc.stdout)
    assert after - before == case.files
    assert not [p for p in after if p.endswith(".tmp") and p not in before]


def test_the_leftover_is_named_and_generate_removes_it(outcomes):
    _, proc, _, _, folder = outcomes["leftover-temp-reported"]
    assert "LEFTOVER" in proc.stdout and ".smd.py.4194304.abcdef.tmp" in proc.stdout
    done = _run(Case("generate", ["generate", "--root", "proj"], 0), folder)
    assert done.returncode == 0 and "removed" in done.stdout
    assert not list((folder / "proj" / "generated").glob(".*.tmp"))
    assert (folder / "proj" / "generated" / "smd.py").is_file()


def test_the_csv_is_whole_and_the_json_names_it(outcomes):
    _, proc, _, _, folder = outcomes["csv-and-plot-written"]
    data = _strict_json(proc.stdout)
    rows = (folder / "a.csv").read_text().splitlines()
    # t from 0 to 0.2 s at the default 1 ms: 201 rows after the header, each with t, F and the three outputs.
    assert rows[0].startswith("t [s],F") and len(rows) == 202 and all(r.count(",") == 4 for r in rows)
    assert data["csv"] == "a.csv" and data["plot"] == "a.svg"


def test_the_undamped_pole_is_null_with_a_reason(outcomes):
    _, proc, _, _, _ = outcomes["bode-undamped-pole-json"]
    data = _strict_json(proc.stdout)
    assert data["resonances"][0]["gain"] is None and data["non_finite"]["count"] >= 1
    assert proc.stderr == ""


def test_the_package_generated_files_are_untouched_by_a_foreign_root(outcomes):
    for case_id in ("root-without-the-model", "declared-name-clash"):
        _, _, _, after, _ = outcomes[case_id]
        assert not [p for p in after if p.startswith("proj/generated/") and p.endswith(".py")]


def test_an_unexpected_error_is_not_turned_into_success(monkeypatch):
    # The broken-pipe guard around stdout must not swallow a real error (Python then exits 1 with its traceback).
    from symveh.cli import main, show

    def boom(args):
        raise ZeroDivisionError("a bug")

    monkeypatch.setattr(show, "cmd_show", boom)
    with pytest.raises(ZeroDivisionError):
        main(["show", "smd"])


SWEEP = ["sweep", "quarter_car", "--param", "c_s=1000:2000:2", "--metric", "rms:z_s"]
STEADY = ["steady", "bicycle", "--speed", "10"]
BODE = ["bode", "smd", "--input", "F", "--output", "x", "--points", "20"]
REPORT = ["report", "smd", "--no-checks", "--no-modes", "--no-transfer"]

OUTPUT_CASES = [
    ([*BODE, "--csv", "b.png", "--plot", "b.png"], "both name b.png"),
    ([*BODE, "--plot", "b.xyz"], "has format .xyz"),
    ([*SWEEP, "--csv", ""], "--csv is empty"),
    ([*SWEEP, "--csv", "s.csv", "--plot", "nodir/s.png"], "the folder nodir does not exist"),
    ([*STEADY, "--plot", "p.png", "--step-steer", "./p.png"], "both name ./p.png"),
    ([*STEADY, "--plot", "."], "is a folder"),
    ([*REPORT, "--output", ""], "--output is empty"),
    ([*REPORT, "--output", "."], "is a folder"),
    (["export", "smd", "--lang", "c", "--output", ""], "--output is empty"),
]


@pytest.mark.parametrize(("args", "message"), OUTPUT_CASES, ids=[" ".join(a[-4:]) for a, _ in OUTPUT_CASES])
def test_bad_output_paths_of_every_command(cli, tmp_path, args, message):
    status, out, err = cli(*args, cwd=tmp_path)
    assert status == 2 and message in err and out == ""
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert list(tmp_path.iterdir()) == []


EXTREME_JSON = [
    ["modes", "smd", "--set", "m=1e-300", "--json"],
    ["modes", "quarter_car", "--set", "k_t=1e12", "--json"],
    ["tf", "smd", "--input", "F", "--output", "x", "--set", "k=1e300", "--json"],
    ["bode", "smd", "--input", "F", "--output", "x", "--set", "c=0", "--f-min", "3", "--f-max", "3.5", "--points",
     "3", "--json"],
    ["steady", "bicycle", "--speed", "0:60:20", "--json"],
    ["simulate", "smd", "--road", "step:1", "--input", "F", "--t-end", "0.01", "--set", "k=1e12", "--json"],
]


@pytest.mark.parametrize("args", EXTREME_JSON, ids=[" ".join(a[:2] + a[-3:-1]) for a in EXTREME_JSON])
def test_extreme_values_give_strict_json_or_one_line(cli, args):
    status, out, err = cli(*args)
    assert "Traceback" not in err
    if status == 0:
        data = _strict_json(out)
        assert isinstance(data, dict) and data
    else:
        assert status == 2 and len(err.strip().splitlines()) == 1 and out == ""
