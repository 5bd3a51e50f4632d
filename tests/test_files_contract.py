"""The file system as a contract: model names and files, --root, leftovers, unreadable files, outputs all or none."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT

from symveh.cli.outputs import Outputs
from symveh.codegen import files
from symveh.errors import SymvehError
from symveh.finite import finite_json
from symveh.loader import load_model

SMD = (ROOT / "models" / "smd.py").read_text()


def _project(folder: Path, **models: str) -> Path:
    """A project folder with ``models/NAME.py`` for each given source (and an empty generated/)."""
    (folder / "models").mkdir(parents=True)
    (folder / "generated").mkdir()
    for name, source in models.items():
        (folder / "models" / f"{name}.py").write_text(source)
    return folder


def _one_line(err: str) -> bool:
    return len(err.strip().splitlines()) == 1 and "Traceback" not in err


def _dead_pid() -> int:
    proc = subprocess.Popen([sys.executable, "-c", "pass"])
    proc.wait()
    return proc.pid


# -- model names and --root ------------------------------------------------------------------------------------------

def test_a_model_file_declaring_another_name_is_refused_and_nothing_is_written(cli, tmp_path):
    project = _project(tmp_path / "p", zz_qc=(ROOT / "models" / "quarter_car.py").read_text())
    with pytest.raises(SymvehError, match="declares the model 'quarter_car', not 'zz_qc'"):
        load_model(str(project / "models" / "zz_qc.py"))
    status, _, err = cli("generate", "--root", str(project))
    assert status == 2 and "name the file quarter_car.py" in err and _one_line(err)
    assert list((project / "generated").iterdir()) == []


def test_a_loose_model_file_may_have_any_name_but_that_of_a_project_model_beside_it(cli, tmp_path):
    project = _project(tmp_path / "p", smd=SMD)
    (project / "rig.py").write_text(SMD)  # declares "smd", the name of models/smd.py beside it
    status, _, err = cli("generate", "./rig.py", cwd=project)
    assert status == 2 and "whose generated file it would overwrite" in err and _one_line(err)
    assert list((project / "generated").iterdir()) == []
    elsewhere = tmp_path / "loose"
    elsewhere.mkdir()
    (elsewhere / "rig.py").write_text(SMD)
    status, out, _ = cli("generate", "./rig.py", cwd=elsewhere)
    assert status == 0 and (elsewhere / "generated" / "smd.py").is_file()


def test_root_is_never_left_for_the_package_models(cli, tmp_path):
    project = _project(tmp_path / "p")
    package_file = ROOT / "generated" / "smd.py"
    before = package_file.stat().st_mtime_ns
    for args in (("generate", "smd"), ("show", "smd"), ("modes", "smd")):
        status, _, err = cli(*args, "--root", str(project))
        assert status == 2 and "unknown model 'smd' in" in err and _one_line(err), args
    assert package_file.stat().st_mtime_ns == before
    assert list((project / "generated").iterdir()) == []


def test_generate_in_a_project_lacking_the_model_does_not_fall_back(cli, tmp_path):
    project = _project(tmp_path / "p")
    status, _, err = cli("generate", "smd", cwd=project)
    assert status == 2 and "unknown model 'smd'" in err
    status, out, _ = cli("show", "smd", cwd=project)  # reading the package's own model is still fine
    assert status == 0 and "smd" in out


@pytest.mark.parametrize(("name", "message"), [("a" * 300, "is not a model name"),
                                               ("./" + "a" * 300 + ".py", "File name too long"),
                                               ("bad name", "is not a model name")])
def test_odd_model_names_are_one_line(cli, name, message):
    status, _, err = cli("show", name)
    assert status == 2 and message in err and _one_line(err) and len(err) < 300


@pytest.mark.parametrize("body", ["import sys\nsys.exit(0)\n", "raise KeyboardInterrupt\n", "raise SystemExit(3)\n",
                                  "raise GeneratorExit\n"])
def test_a_model_file_cannot_end_the_process(cli, tmp_path, body):
    path = tmp_path / "ender.py"
    path.write_text(body)
    status, _, err = cli("check", str(path))
    assert status == 2 and "tried to end the process" in err and _one_line(err)


def test_a_model_file_that_is_not_utf8_is_one_line(cli, tmp_path):
    path = tmp_path / "latin.py"
    path.write_bytes(b"# \xff\xfe\n")
    status, _, err = cli("show", str(path))
    assert status == 2 and "not UTF-8" in err and _one_line(err)


# -- leftovers, unreadable and unwritable generated files ------------------------------------------------------------

def test_leftover_temp_files_are_reported_by_check_and_removed_by_generate(cli, tmp_path):
    project = _project(tmp_path / "p", smd=SMD)
    gen = project / "generated"
    assert cli("generate", "--root", str(project))[0] == 0
    dead = gen / f".smd.py.{_dead_pid()}.k1ll3d.tmp"
    old = gen / ".smd.py.x7q2ab.tmp"  # written before temp files named their process
    live = gen / f".smd.py.{os.getpid()}.inwork.tmp"  # a concurrent writer's file in progress
    for path in (dead, old, live):
        path.write_text("half a modu")
    status, out, _ = cli("generate", "--check", "--root", str(project))
    assert status == 1
    assert out.count("LEFTOVER") == 2 and dead.name in out and old.name in out and live.name not in out
    status, out, _ = cli("generate", "smd", "--check", "--root", str(project))
    assert status == 1 and out.count("LEFTOVER") == 2
    status, out, _ = cli("generate", "--root", str(project))
    assert status == 0 and out.count("removed") == 2
    assert not dead.exists() and not old.exists() and live.exists()
    live.unlink()
    assert cli("generate", "--check", "--root", str(project))[0] == 0


def test_a_write_killed_by_sigkill_leaves_a_leftover_that_check_names_and_generate_removes(cli, tmp_path):
    project = _project(tmp_path / "p", smd=SMD)
    gen = project / "generated"
    assert cli("generate", "--root", str(project))[0] == 0
    killed = subprocess.run([sys.executable, "-c",
                             "import os, signal, sys; from pathlib import Path; from symveh.codegen.files import "
                             "write_temp; write_temp(Path(sys.argv[1]), 'half a mod'); os.kill(os.getpid(), "
                             "signal.SIGKILL)", str(gen / "smd.py")],
                            env={**os.environ, "PYTHONPATH": str(ROOT)}, capture_output=True)
    assert killed.returncode == -9
    [left] = [r.path for r in files.leftovers(gen)]
    assert left.name.startswith(".smd.py.") and left.read_text() == "half a mod"
    status, out, _ = cli("generate", "--check", "--root", str(project))
    assert status == 1 and "LEFTOVER" in out and left.name in out
    assert cli("generate", "smd", "--root", str(project))[0] == 0 and not left.exists()
    assert cli("generate", "--check", "--root", str(project))[0] == 0


def test_an_interrupted_write_that_the_process_survives_leaves_nothing(tmp_path, monkeypatch):
    target = tmp_path / "out.txt"

    def interrupted(fd):
        assert list(tmp_path.glob(f".out.txt.{os.getpid()}.*.tmp"))  # the temp file names its writer
        raise KeyboardInterrupt

    monkeypatch.setattr(os, "fsync", interrupted)
    with pytest.raises(KeyboardInterrupt):
        files.atomic_write(target, "text")
    assert list(tmp_path.iterdir()) == []


def _copy_of_smd(tmp_path: Path) -> Path:
    # A source of its own: the numeric loader caches modules per model source.
    return _project(tmp_path / "p", smd=SMD + f"\n# copy in {tmp_path.name}\n")


@pytest.mark.parametrize("kind", ["not utf-8", "folder"])
def test_an_unreadable_generated_file_is_one_line_for_every_command(cli, tmp_path, kind):
    project = _copy_of_smd(tmp_path)
    target = project / "generated" / "smd.py"
    if kind == "folder":
        target.mkdir()
    else:
        target.write_bytes(b"\xff\xfe\x00 not a module")
    for args in (("modes", "smd"), ("tf", "smd", "--input", "F", "--output", "x"), ("generate", "--check")):
        status, _, err = cli(*args, "--root", str(project))
        assert status == 2 and "cannot be read" in err and _one_line(err), args
    status, _, err = cli("generate", "--root", str(project))
    if kind == "folder":
        assert status == 2 and "it is a folder" in err and _one_line(err)
    else:  # generate replaces a corrupt file: that is what it is for
        assert status == 0 and files.check_generated(load_model("smd", project), project).ok


def test_an_unwritable_generated_folder_is_one_line(cli, tmp_path, monkeypatch):
    project = _copy_of_smd(tmp_path)

    def denied(path, data):
        raise PermissionError(13, "Permission denied", str(path))

    monkeypatch.setattr(files, "write_temp", denied)
    status, _, err = cli("generate", "--root", str(project))
    assert status == 2 and "Permission denied" in err and _one_line(err)
    assert list((project / "generated").iterdir()) == []


# -- output files ----------------------------------------------------------------------------------------------------

@pytest.mark.parametrize(("options", "message"), [
    (("--csv", ""), "--csv is empty"),
    (("--plot", "x.xyz"), "has format .xyz"),
    (("--plot", "noformat"), "has no format suffix"),
    (("--plot", "."), "is a folder"),
    (("--csv", "same.png", "--plot", "same.png"), "both name same.png"),
    (("--csv", "same.csv", "--plot", "./same.csv"), "both name ./same.csv"),
    (("--csv", "a.csv", "--plot", "nodir/x.png"), "the folder nodir does not exist"),
])
def test_bad_output_paths_are_refused_before_any_work(cli, tmp_path, options, message):
    status, out, err = cli("simulate", "smd", "--road", "step:1", "--input", "F", "--t-end", "0.05", *options,
                           cwd=tmp_path)
    assert status == 2 and message in err and _one_line(err) and out == ""
    assert list(tmp_path.iterdir()) == []


def test_outputs_are_written_all_or_none(tmp_path, monkeypatch):
    outs = Outputs()
    a, b = outs.file("--csv", tmp_path / "a.csv"), outs.file("--plot", tmp_path / "b.png", "plot")
    (tmp_path / "b.png").write_bytes(b"old plot")
    outs.put(a, "t\n0\n")
    outs.put(b, b"new plot")
    real, calls = files.write_temp, []

    def second_fails(path, data):
        calls.append(path)
        if len(calls) == 2:
            raise OSError(27, "File too large")
        return real(path, data)

    monkeypatch.setattr(files, "write_temp", second_fails)
    with pytest.raises(SymvehError, match="File too large"):
        outs.commit()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["b.png"]  # no a.csv, no temp file
    assert (tmp_path / "b.png").read_bytes() == b"old plot"  # replaced only as a whole
    monkeypatch.setattr(files, "write_temp", real)
    assert outs.commit() == [a.resolve(), b.resolve()]
    assert a.read_text() == "t\n0\n" and b.read_bytes() == b"new plot"


def test_a_failed_export_leaves_no_folder_it_created(tmp_path, monkeypatch):
    def full(path, data):
        raise OSError(28, "No space left on device")

    outs = Outputs()
    outs.put(outs.file("--output", tmp_path / "new" / "deeper" / "f.m", folder_ok=True), "x")
    monkeypatch.setattr(files, "write_temp", full)
    with pytest.raises(SymvehError, match="No space left on device"):
        outs.commit()
    assert list(tmp_path.iterdir()) == []


def test_plots_keep_exactly_the_given_name(tmp_path):
    from symveh.analysis import plots

    fig = plots.sweep(np.arange(3.0), {"rms:x": np.arange(3.0)}, "k")
    assert plots.save(fig, tmp_path / "s.svg").read_bytes().lstrip().startswith(b"<?xml")
    with pytest.raises(SymvehError, match="not a plot format"):
        plots.save(fig, tmp_path / "s")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.svg"]


def test_export_writes_every_file_or_none(cli, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    status, _, err = cli("export", "smd", "--lang", "octave", "--output", str(blocker))
    assert status == 2 and "is a file, not a folder" in err and _one_line(err)
    status, out, _ = cli("export", "smd", "--lang", "octave", "--output", str(tmp_path / "new" / "dir"))
    written = sorted(p.name for p in (tmp_path / "new" / "dir").iterdir())
    assert status == 0 and written and all(not n.startswith(".") for n in written)
    assert out.count("wrote") == len(written)


# -- JSON ------------------------------------------------------------------------------------------------------------

def test_finite_json_replaces_nan_and_inf_by_null_with_a_reason():
    data = finite_json({"a": [1.0, float("nan")], "b": {"c": float("-inf")}, "d": 2, "e": np.float64("inf")})
    text = json.dumps(data, allow_nan=False)
    back = json.loads(text)
    assert back["a"] == [1.0, None] and back["b"] == {"c": None} and back["d"] == 2 and back["e"] is None
    assert back["non_finite"]["count"] == 3 and back["non_finite"]["at"] == ["/a/1", "/b/c", "/e"]
    assert "non_finite" not in finite_json({"a": [1.0, 0.0]})


def test_a_top_level_list_gets_nulls_and_a_note_on_stderr(capsys):
    from symveh.cli.support import emit

    emit([{"value": 1.0}, {"value": float("inf")}], True, "")
    out, err = capsys.readouterr()
    assert json.loads(out) == [{"value": 1.0}, {"value": None}]
    assert err.startswith("symveh: note: 1 value(s) are not finite") and "/1/value" in err
    emit([{"value": 1.0}], True, "")
    assert capsys.readouterr().err == ""


def _strict(text: str):
    def refuse(token):
        raise ValueError(f"{token} is not JSON")

    return json.loads(text, parse_constant=refuse)


def test_bode_at_an_undamped_pole_is_valid_json_with_null_and_a_reason(cli):
    status, out, err = cli("bode", "smd", "--input", "F", "--output", "x", "--set", "c=0", "--json")
    data = _strict(out)
    assert status == 0 and err == ""
    # wn = sqrt(k/m) = sqrt(400/1) = 20 rad/s: the gain there is infinite, shown as null.
    peak = data["resonances"][0]
    assert peak["w"] == pytest.approx(20.0) and peak["gain"] is None
    assert "/resonances/0/gain" in data["non_finite"]["at"]


def test_bode_whose_polynomials_overflow_is_refused(cli):
    status, out, err = cli("bode", "smd", "--input", "F", "--output", "x", "--f-max", "1e300", "--json")
    assert status == 2 and out == "" and "overflows floating point" in err and _one_line(err)


def test_generate_with_a_root_refuses_a_model_from_outside_it(tmp_path):
    project = _project(tmp_path / "p")
    loose = tmp_path / "elsewhere" / "smd.py"
    loose.parent.mkdir()
    loose.write_text(SMD)
    with pytest.raises(SymvehError, match="is not in"):
        files.generate(load_model(str(loose)), project)
    assert list((project / "generated").iterdir()) == [] and not (loose.parent / "generated").exists()


@pytest.mark.parametrize(("target", "kind"), [("models/smd.py", "model file"), ("generated/smd.py", "generated module")])
def test_an_output_never_replaces_a_file_commands_read(cli, target, kind):
    before = (ROOT / target).read_bytes()
    status, out, err = cli("report", "smd", "--output", target)
    assert status == 2 and f"is a {kind}" in err and _one_line(err) and out == ""
    assert (ROOT / target).read_bytes() == before


def test_handling_plots_from_python_are_written_whole(tmp_path):
    from symveh.handling.plots import plot_curvature_response
    from symveh.handling.steady import steady_state

    sweep = steady_state(load_model("bicycle", ROOT), [10.0, 20.0])
    plot_curvature_response([sweep], path=tmp_path / "curvature.svg")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["curvature.svg"]  # no temp file beside it
    with pytest.raises(SymvehError, match="not a plot format"):
        plot_curvature_response([sweep], path=tmp_path / "curvature")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["curvature.svg"]
