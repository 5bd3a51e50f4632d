"""Read-only commands import only what they use, and ``show`` reuses its stored output by content.

Each command runs in a fresh interpreter that records ``sys.modules`` when the
command is done, so the assertions are about imports, never about time
(benchmarks/bench_startup.py measures the CPU).
"""

from __future__ import annotations

import json
import os
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest
from busy import run_cpu_bounded

ROOT = Path(__file__).resolve().parent.parent

#: Runs ``symveh ARGS`` as the console script does, then writes its status and every imported module to a file.
SCRIPT = """
import json, sys
from symveh.cli import main
try:
    status = main(sys.argv[2:])
except SystemExit as exc:
    status = exc.code
sys.stdout.flush()
with open(sys.argv[1], "w") as fh:
    json.dump({"status": status, "modules": sorted(sys.modules)}, fh)
"""

#: Imported only by the commands that draw, simulate, build LTI objects or read units.
HEAVY = ("control", "scipy.signal", "matplotlib", "pint")


def run(tmp_path: Path, *args: str, cache: Path | None = None, cwd: Path | None = None) -> tuple[int, str, set]:
    """``symveh ARGS`` in a fresh interpreter: (exit status, stdout, the modules it imported)."""
    record = tmp_path / f"modules-{len(list(tmp_path.glob('modules-*')))}.json"
    env = {**os.environ, "SYMVEH_CACHE_DIR": "" if cache is None else str(cache)}
    proc = run_cpu_bounded([sys.executable, "-c", SCRIPT, str(record), *args], cwd=cwd or tmp_path, env=env,
                           capture_output=True, text=True, cpu_seconds=600)  # CPU, not the clock
    assert proc.returncode == 0, proc.stderr
    data = json.loads(record.read_text())
    return data["status"], proc.stdout, set(data["modules"])


@pytest.mark.parametrize(("args", "absent"), [
    (("--version",), (*HEAVY, "sympy", "scipy")),
    (("list",), (*HEAVY, "sympy", "scipy")),
    (("show", "quarter_car"), HEAVY),
    (("modes", "quarter_car"), HEAVY),
])
def test_a_read_only_command_imports_only_what_it_uses(tmp_path, args, absent):
    status, out, modules = run(tmp_path, *args)
    assert status == 0 and out.strip()
    assert [m for m in absent if m in modules] == []
    if args[0] in ("show", "modes"):  # the record sees imports: these two do need sympy
        assert "sympy" in modules


def test_list_reads_names_and_titles_without_building_the_models(tmp_path):
    status, out, modules = run(tmp_path, "list", "--json")
    rows = json.loads(out)
    names = sorted(p.stem for p in (ROOT / "models").glob("*.py") if not p.name.startswith("_"))
    assert status == 0 and [r["name"] for r in rows] == names
    # The title is the model's own, as loading it gives it (checked here in this process).
    from symveh.loader import load_model

    assert rows[names.index("quarter_car")]["title"] == load_model("quarter_car", ROOT).title
    assert "symveh.model" not in modules  # no model was built (a model file imports it)


def test_list_loads_a_model_whose_header_is_not_plain_text(tmp_path):
    project = tmp_path / "project"
    (project / "models").mkdir(parents=True)
    source = (ROOT / "models" / "smd.py").read_text()
    title = '"Single spring-mass-damper driven by a force"'
    assert title in source
    source = source.replace(title, "TITLE").replace("spec = ", f"TITLE = {title}\nspec = ", 1)
    (project / "models" / "smd.py").write_text(source)
    status, out, modules = run(tmp_path, "list", "--root", str(project), "--json")
    assert status == 0 and json.loads(out)[0]["title"] == "Single spring-mass-damper driven by a force"
    assert "symveh.model" in modules  # read by building it


def _newest(cache: Path) -> dict:
    """The entry written last (the key also covers the package's files, so another entry may be the current one)."""
    return json.loads(max(cache.rglob("*.json"), key=lambda p: p.stat().st_mtime_ns).read_text())


@pytest.mark.slow
def test_show_is_stored_by_content_and_a_bad_entry_is_rewritten(tmp_path):
    cache = tmp_path / "cache"
    project = tmp_path / "project"
    (project / "models").mkdir(parents=True)
    shutil.copy(ROOT / "models" / "smd.py", project / "models" / "smd.py")
    show = ("show", "smd", "--root", str(project))
    _, first, modules = run(tmp_path, *show, cache=cache)
    assert "sympy" in modules and _newest(cache)["stdout"] == first
    for _ in range(3):  # printed from the store (a retry: a file of the package edited meanwhile is a new key)
        _, again, modules = run(tmp_path, *show, cache=cache)
        assert again == first
        if "sympy" not in modules:
            break
    assert "sympy" not in modules
    _, uncached, _ = run(tmp_path, *show)
    assert uncached == first                                 # what the store holds is what the command prints
    for entry in cache.rglob("*.json"):                      # a corrupt entry is ignored and rewritten
        entry.write_text("{not json")
    _, repaired, modules = run(tmp_path, *show, cache=cache)
    assert repaired == first and "sympy" in modules and _newest(cache)["stdout"] == first
    count = len(list(cache.rglob("*.json")))
    model = project / "models" / "smd.py"                    # a changed model is a new key
    model.write_text(model.read_text().replace("driven by a force", "pushed by a force"))
    _, changed, modules = run(tmp_path, *show, cache=cache)
    assert "pushed by a force" in changed and "sympy" in modules
    assert len(list(cache.rglob("*.json"))) == count + 1 and _newest(cache)["stdout"] == changed


@pytest.mark.slow
def test_modes_is_stored_with_its_settings_in_the_key(tmp_path):
    cache = tmp_path / "cache"
    modes = ("modes", "quarter_car", "--json")
    _, first, _ = run(tmp_path, *modes, cache=cache)
    for _ in range(3):  # a retry: a file of the package edited meanwhile is a new key
        _, again, modules = run(tmp_path, *modes, cache=cache)
        assert again == first
        if "sympy" not in modules:
            break
    assert "sympy" not in modules and "scipy" not in modules
    # Another parameter value is another entry, with its own numbers: undamped heave of the
    # heavier body, from the eigenvalues of K v = w^2 M v computed here with numpy.
    _, heavier, modules = run(tmp_path, *modes, "--set", "m_s=454", cache=cache)
    assert "sympy" in modules
    mass, stiffness = np.diag([454.0, 22.7]), np.array([[81000.0, -81000.0], [-81000.0, 81000.0 + 350000.0]])
    expected = np.sort(np.sqrt(np.linalg.eigvals(np.linalg.solve(mass, stiffness)).real))
    assert np.allclose(sorted(json.loads(heavier)["undamped_wn_rad_s"]), expected, rtol=1e-9)
    assert not np.allclose(sorted(json.loads(first)["undamped_wn_rad_s"]), expected, rtol=1e-3)


def test_only_clean_successful_runs_are_stored_and_the_oldest_go(tmp_path, monkeypatch, capsys):
    from symveh import derivation_cache

    model = tmp_path / "models" / "m.py"
    model.parent.mkdir()
    model.write_text("# a model file\n")
    monkeypatch.setenv("SYMVEH_CACHE_DIR", str(tmp_path / "cache"))
    calls = []

    def work(status: int = 0, err: str = ""):
        def run() -> int:
            calls.append(1)
            print("the text")
            print(err, end="", file=sys.stderr)
            return status
        return run

    for _ in range(2):
        assert derivation_cache.cached_run("x", model, ("ok",), work()) == 0
    assert len(calls) == 1 and capsys.readouterr().out == "the text\n" * 2
    for _ in range(2):   # a warning on stderr, a failure: computed every time
        derivation_cache.cached_run("x", model, ("warns",), work(err="a note\n"))
        assert derivation_cache.cached_run("x", model, ("fails",), work(status=1)) == 1
    assert len(calls) == 5 and capsys.readouterr().err == "a note\n" * 2
    loose = tmp_path / "m.py"   # a loose model file may import files beside it: never stored
    loose.write_text("# a model file\n")
    for _ in range(2):
        derivation_cache.cached_run("x", loose, ("ok",), work())
    assert len(calls) == 7
    key = derivation_cache.entry_key("x", model, ("ok",))
    (model.parent / "road.csv").write_text("0, 0\n")   # data beside the model is part of the key
    assert derivation_cache.entry_key("x", model, ("ok",)) not in (key, None)
    monkeypatch.setattr(derivation_cache, "MAX_ENTRIES", 2)
    for option in ("a", "b", "c"):
        derivation_cache.cached_run("x", model, (option,), work())
    assert len(list((tmp_path / "cache").rglob("*.json"))) == 2
    blocked = tmp_path / "a-file"   # an unusable cache folder changes nothing but the speed
    blocked.write_text("")
    monkeypatch.setenv("SYMVEH_CACHE_DIR", str(blocked))
    capsys.readouterr()
    assert derivation_cache.cached_run("x", model, ("ok",), work()) == 0 and capsys.readouterr().out == "the text\n"
