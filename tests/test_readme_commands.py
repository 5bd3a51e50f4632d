"""The README's command lines are contracts: every one it shows runs, and every command's help works.

Three kinds of line are read from README.md, none typed in here:

- each subcommand the parser declares (discovered from it, not listed by hand)
  answers ``--help`` with exit 0 and a usage text;
- each synopsis line of "## Command line" names only options its command has;
- each example line (an indented or fenced ``symveh ...`` line anywhere else)
  runs in a scratch folder with the exit status its text implies (0 unless
  :data:`EXPECTED_STATUS` says otherwise and why), and every file it names with
  ``--plot``, ``--csv``, ``--curvature-plot``, ``--step-steer`` and the like
  is written.

Optional parts in brackets (``[--json]``) are left out of an example; a trailing
``# comment`` is not part of it.  The scratch folder holds what the text around
an example tells the reader to have: the sample tyre file as ``front.tir`` and
``rear.tir``; a repository file an example names (``examples/chain.py``) is
copied in; a sweep addressed to ``tcp://HOST:8786`` runs on a local cluster
started by the test, as the README's ``dask scheduler`` line would.
"""

from __future__ import annotations

import re
import shlex
import shutil
from dataclasses import dataclass

import pytest
from conftest import ROOT

from symveh.cli import build_parser

README = (ROOT / "README.md").read_text()

#: Examples whose text says they end otherwise than with exit 0 (a substring of the command: status).
EXPECTED_STATUS: dict[str, int] = {}

#: Examples that take more than a few seconds of CPU (a substring of the command).
SLOW = ("--tune", "--scheduler", "sweep quarter_car --param k_s=1e4:3e4:100", "cornering four_wheel",
        "suspension-types", "--step-steer", "--nonlinear")

#: Options whose value is a file the command writes.
OUTPUT_OPTIONS = ("--plot", "--csv", "--curvature-plot", "--loads-plot", "--step-steer", "--steer-ramp")
#: Commands whose ``--output`` / ``-o`` is a file or folder (elsewhere ``--output`` names a signal).
WRITING_COMMANDS = ("report", "export")


@dataclass(frozen=True)
class ReadmeCommand:
    """One ``symveh`` command line of README.md: its line number, its section and its text."""

    line: int
    section: str
    text: str

    @property
    def argv(self) -> list[str]:
        """The arguments after ``symveh``: optional ``[...]`` parts and a trailing comment left out."""
        text = re.sub(r"\s\[[^\]]*\]", "", self.text)
        words = shlex.split(text, comments=True)
        return words[1:]


def _readme_commands() -> list[ReadmeCommand]:
    """Every indented or fenced line of README.md that starts with ``symveh``, continuations joined."""
    lines = README.splitlines()
    commands, section, fenced, i = [], "", False, 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("## "):
            section = line[3:].strip()
        if line.strip().startswith("```"):
            fenced = not fenced
        elif (fenced or line.startswith("    ")) and re.match(r"\s*(\.venv/bin/)?symveh\s", line):
            start, text = i + 1, line.strip()
            while text.endswith("\\"):
                i += 1
                text = text[:-1].rstrip() + " " + lines[i].strip()
            commands.append(ReadmeCommand(start, section, re.sub(r"^\.venv/bin/", "", text)))
        i += 1
    return commands


COMMANDS = _readme_commands()
SYNOPSES = [c for c in COMMANDS if c.section == "Command line"]
EXAMPLES = [c for c in COMMANDS if c.section != "Command line"]


def _subparsers() -> dict:
    action = next(a for a in build_parser()._actions if a.dest == "command")
    return action.choices


def test_the_readme_shows_a_synopsis_of_every_command_and_examples():
    assert {c.argv[0] for c in SYNOPSES} == set(_subparsers())
    assert len(EXAMPLES) >= 20


@pytest.mark.parametrize("command", sorted(_subparsers()))
def test_every_subcommand_answers_help(cli, command):
    status, out, err = cli(command, "--help")
    assert status == 0, err
    assert out.startswith("usage: symveh " + command), out[:200]
    assert len(out.splitlines()) > 3


def test_the_top_level_help_lists_every_subcommand(cli):
    status, out, _ = cli("--help")
    assert status == 0
    for command in _subparsers():
        assert command in out


@pytest.mark.parametrize("synopsis", SYNOPSES, ids=lambda c: c.argv[0])
def test_every_option_of_a_synopsis_exists(synopsis):
    parser = _subparsers()[synopsis.argv[0]]
    known = {option for action in parser._actions for option in action.option_strings}
    named = set(re.findall(r"(?<![\w-])--[a-z][a-z0-9-]*", synopsis.text))
    assert named <= known, f"README line {synopsis.line} names {sorted(named - known)}"


def _example_id(command: ReadmeCommand) -> str:
    return f"L{command.line}-{command.argv[0]}"


def _marks(command: ReadmeCommand) -> list:
    return [pytest.mark.slow] if any(s in command.text for s in SLOW) else []


@pytest.fixture(scope="module")
def dask_address():
    """A local scheduler with one worker (threads), standing in for the README's ``tcp://HOST:8786``."""
    distributed = pytest.importorskip("distributed", reason="the sweep-on-a-cluster example needs symveh[dask]")
    with distributed.LocalCluster(n_workers=1, processes=False, threads_per_worker=1,
                                  dashboard_address=None) as cluster:
        yield cluster.scheduler_address


def _scratch(tmp_path, request, argv: list[str]) -> list[str]:
    """Lay out what the README tells the reader to have for ``argv``; return ``argv`` for that folder."""
    from symveh.tir import SAMPLE_TIR

    for word in argv:  # a file of the repository the example names (examples/chain.py) is copied along
        source = ROOT / word
        if "/" in word and not word.startswith("/") and source.is_file():
            (tmp_path / word).parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(source, tmp_path / word)
    for name in ("front.tir", "rear.tir"):
        if name in argv:
            shutil.copyfile(SAMPLE_TIR, tmp_path / name)
    if "tcp://HOST:8786" in argv:
        address = request.getfixturevalue("dask_address")
        argv = [address if word == "tcp://HOST:8786" else word for word in argv]
    return argv


def _written_files(argv: list[str]) -> list[str]:
    options = OUTPUT_OPTIONS + (("--output", "-o") if argv[0] in WRITING_COMMANDS else ())
    return [argv[i + 1] for i, word in enumerate(argv[:-1]) if word in options]


@pytest.mark.parametrize("example", [pytest.param(c, marks=_marks(c), id=_example_id(c)) for c in EXAMPLES])
def test_every_readme_example_runs(cli, tmp_path, request, example):
    argv = _scratch(tmp_path, request, example.argv)
    expected = next((s for key, s in EXPECTED_STATUS.items() if key in example.text), 0)
    status, out, err = cli(*argv, cwd=tmp_path)
    assert status == expected, f"README line {example.line}: exit {status}\n{err[-2000:]}"
    assert "Traceback" not in err
    assert out.strip(), f"README line {example.line} printed nothing"
    for name in _written_files(argv):
        written = tmp_path / name
        assert written.exists() and (written.is_dir() or written.stat().st_size > 0), name
