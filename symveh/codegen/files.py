"""Writing and checking generated modules (loading them is :mod:`symveh.numeric.loader`).

A generated file starts with a header recording the model file's SHA-256, the
sympy and symveh versions that wrote it, and the SHA-256 of the body below the
header; the body hash is what tells a hand edit from a stale file.  A file is
in sync by its content: its model hash matches the model file and its body is
what the installed sympy and symveh write now, whichever versions its header
names (sympy 1.12 to 1.14 write the same bodies).  Files are written to a
temporary file in the same folder and renamed over the target, so a failure
never leaves a half-written module.  Nothing is ever written into an installed
package (its generated/ is what the wheel shipped).
"""

from __future__ import annotations

import difflib
import errno
import hashlib
import os
import re
import tempfile
from dataclasses import dataclass
from pathlib import Path

import sympy

from symveh.errors import SymvehError
from symveh.model import Model
from symveh.version import __version__

#: The folder of the symveh package itself; in a wheel, generated/ and models/ live inside it.
PACKAGE_DIR = Path(__file__).resolve().parent.parent

HEADER_PREFIX = "# symveh-generated"
#: Lines of the header; the body follows.
_HEADER_LINES = 5


def _sha(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


def render_file(model: Model) -> str:
    """The full text of the generated file for ``model``: header and body."""
    from symveh.codegen.numpy_module import render_module  # the generator: not needed to read a header
    from symveh.derivation import derive

    body = render_module(derive(model))
    header = [
        f"{HEADER_PREFIX}: written by `symveh generate` from {model.name}.py; do not edit by hand.",
        f"# model-sha256: {model.source_hash}",
        f"# sympy-version: {sympy.__version__}",
        f"# symveh-version: {__version__}",
        f"# body-sha256: {_sha(body)}",
    ]
    return "\n".join(header) + "\n" + body


def read_header(text: str) -> dict[str, str]:
    """Parse a generated file's header into a dict (empty if there is none)."""
    fields = {}
    lines = text.splitlines()
    if not lines or not lines[0].startswith(HEADER_PREFIX):
        return fields
    for line in lines[1:_HEADER_LINES]:
        if line.startswith("# ") and ": " in line:
            key, value = line[2:].split(": ", 1)
            fields[key] = value
    return fields


def _body(text: str) -> str:
    return "".join(text.splitlines(keepends=True)[_HEADER_LINES:])


def _hand_edited(text: str) -> bool:
    header = read_header(text)
    return not header or header.get("body-sha256") != _sha(_body(text))


def header_problem(model: Model, text: str) -> str | None:
    """Why a generated file's header says it is not ``model``'s current code, or None when it is.

    Only the header is read (no rendering): a hand edit or a changed model
    file.  Other sympy or symveh versions are no problem by themselves (see
    :func:`version_difference`); whether they write other code shows only by
    rendering (:func:`check_generated`).
    """
    if _hand_edited(text):
        return "it was edited by hand"
    if read_header(text).get("model-sha256") != model.source_hash:
        return f"{model.name}.py changed since it was generated"
    return None


def installed_versions() -> str:
    """``"sympy X, symveh Y"``: the versions that would write generated code here."""
    return f"sympy {sympy.__version__}, symveh {__version__}"


def version_difference(text: str) -> str | None:
    """``"sympy X, symveh Y"`` of a generated file's header when they are not the installed ones, else None."""
    header = read_header(text)
    written = f"sympy {header.get('sympy-version')}, symveh {header.get('symveh-version')}"
    return None if written == installed_versions() else written


def _first_difference(old: str, new: str) -> str:
    """Where two bodies differ: the first differing line (counted in the file) and how many lines change."""
    old_lines, new_lines = old.splitlines(), new.splitlines()
    changed = [op for op in difflib.SequenceMatcher(None, old_lines, new_lines, autojunk=False).get_opcodes()
               if op[0] != "equal"]
    first = changed[0][1] + 1 + _HEADER_LINES
    count = sum(max(i2 - i1, j2 - j1) for _, i1, i2, j1, j2 in changed)
    return f"{count} line{'s' * (count != 1)} differ, the first at line {first}"


def installed(path: Path) -> bool:
    """True when ``path`` lies in an installed package (inside symveh's own folder, or site-packages).

    A checkout keeps generated/ beside the package, so only an installed copy
    has it inside.
    """
    path = Path(path).resolve()
    return path.is_relative_to(PACKAGE_DIR) or any(part in ("site-packages", "dist-packages") for part in path.parts)


def output_dir(model: Model, root: Path | None = None) -> Path:
    """Where ``model``'s generated module belongs.

    A model in ``<root>/models/`` goes to ``<root>/generated/``; a loose model
    file goes to ``generated/`` beside it.
    """
    if root is not None and model.path is not None and model.path.parent == (root / "models").resolve():
        return root / "generated"
    folder = model.path.parent if model.path is not None else Path.cwd()
    return folder.parent / "generated" if folder.name == "models" else folder / "generated"


def generated_path(model: Model, root: Path | None = None) -> Path:
    """Path of ``model``'s generated module."""
    return output_dir(model, root) / f"{model.name}.py"


#: A temporary file of :func:`atomic_write`: ``.<name>.<pid>.<random>.tmp``.
_TEMP = re.compile(r"^\.(?P<name>.+)\.(?P<pid>\d+)\.[^.]+\.tmp$")
#: The same without the writer's pid (written by earlier versions): nobody can still be writing it.
_OLD_TEMP = re.compile(r"^\.(?P<name>.+\.py)\.[^.]+\.tmp$")


def atomic_write(path: Path, text: str | bytes, make_parents: bool = True) -> None:
    """Write ``text`` (or bytes) to ``path`` through a temporary file and a rename.

    The temporary file ``.<name>.<pid>.<random>.tmp`` lies beside ``path`` and
    names the writing process, so a leftover of a killed run can be told from
    a concurrent run's file in progress (:func:`leftover_temp_files`).
    ``make_parents=False`` leaves a missing folder an error (a user's output
    path, where a new folder from a typo is not wanted).

    Raises
    ------
    OSError
        When the folder cannot be written; nothing is left behind.
    """
    path = Path(path)
    if make_parents:
        path.parent.mkdir(parents=True, exist_ok=True)
    tmp = write_temp(path, text)
    try:
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_temp(path: Path, data: str | bytes) -> Path:
    """Write ``data`` to a new temporary file beside ``path`` (flushed to disk); return the temporary file.

    The caller renames it over ``path`` (``os.replace``) or deletes it; on a
    failure here nothing is left behind.  :func:`atomic_write` is both steps.
    """
    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.{os.getpid()}.", suffix=".tmp")
    try:
        # mkstemp makes the file private (0600); give it the usual umask-based mode.
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        with os.fdopen(fd, "wb") as fh:
            fh.write(data.encode() if isinstance(data, str) else data)
            fh.flush()
            os.fsync(fh.fileno())
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return Path(tmp)


def generate(model: Model, root: Path | None = None, out_dir: Path | None = None) -> Path:
    """Render ``model``'s module and write it atomically; return the path.

    The text is rendered completely before anything is written, so a model
    that fails to derive leaves the old file untouched.

    Raises
    ------
    SymvehError
        When the target lies in an installed package, which is never written
        to, or ``root`` is given and the model file is not in ``root/models``
        (its file would land outside the root).
    """
    if root is not None and out_dir is None and model.path is not None \
            and model.path.resolve().parent != (Path(root) / "models").resolve():
        # Its generated file would land outside the root (beside the model file instead).
        raise SymvehError(f"model file {model.path} is not in {Path(root) / 'models'}, so symveh generate with that "
                          "root does not write it; put the file there, or generate it by its path without --root.")
    path = (out_dir / f"{model.name}.py") if out_dir is not None else generated_path(model, root)
    if installed(path):
        raise SymvehError(f"{path.parent} belongs to an installed package, which symveh never writes into; "
                          "run symveh generate in a project checkout (a folder with models/), or give --root.")
    text = render_file(model)
    remove_leftovers(path.parent, path.name)
    if path.is_dir():
        raise SymvehError(f"cannot write {path}: it is a folder; remove it and run symveh generate again.")
    current = _current_text(path)  # an unreadable (non-UTF-8) file is simply replaced
    # A file in sync keeps its header (the versions that wrote it): another sympy that writes
    # the same code is no reason to rewrite it.
    if current is None or not _same_code(model, current, text):
        try:
            atomic_write(path, text)
        except OSError as exc:
            raise SymvehError(f"cannot write {path} ({exc.strerror}); make {path.parent} writable "
                              "or give --root a project you can write to.") from None
    return path


def _same_code(model: Model, text: str, rendered: str) -> bool:
    """True when generated ``text`` is ``rendered`` up to the versions in its header (see the module docstring)."""
    return header_problem(model, text) is None and _body(text) == _body(rendered)


def _current_text(path: Path) -> str | None:
    try:
        return path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return None


def read_generated(path: Path) -> str:
    """The text of a generated file.

    Raises
    ------
    SymvehError
        When it is a folder, unreadable or not UTF-8 text: one line naming
        the file and the fix.
    """
    try:
        return Path(path).read_text(encoding="utf-8")
    except UnicodeDecodeError:
        why = "it is not UTF-8 text"
    except IsADirectoryError:
        why = "it is a folder, not a file"
    except OSError as exc:
        why = exc.strerror or str(exc)
    raise SymvehError(f"generated file {path} cannot be read ({why}); delete it and run symveh generate.")


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's live process
        return True
    except OSError as exc:
        return exc.errno != errno.ESRCH
    return True


def leftover_temp_files(folder: Path, name: str | None = None) -> list[Path]:
    """Temporary files in ``folder`` that a killed :func:`atomic_write` left behind.

    A file whose writer is still running is not a leftover.  ``name`` limits
    the search to the temporary files of that one target file.
    """
    folder = Path(folder)
    if not folder.is_dir():
        return []
    found = []
    for path in sorted(folder.glob(".*.tmp")):
        match = _TEMP.match(path.name)
        if match and _alive(int(match["pid"])):
            continue
        match = match or _OLD_TEMP.match(path.name)
        if match and (name is None or match["name"] == name):
            found.append(path)
    return found


def remove_leftovers(folder: Path, name: str | None = None) -> list[Path]:
    """Delete :func:`leftover_temp_files` of ``folder`` (all, or those of ``name``); return them."""
    found = leftover_temp_files(folder, name)
    for path in found:
        try:
            path.unlink(missing_ok=True)
        except OSError as exc:
            raise SymvehError(f"cannot remove the leftover {path} ({exc.strerror}); delete it by hand.") from None
    return found


@dataclass(frozen=True)
class CheckResult:
    """Whether one generated file is in sync, and if not, why."""

    model: str
    path: Path
    status: str  # "ok", "missing", "hand-edited", "stale", "orphan", "leftover"
    reason: str

    @property
    def ok(self) -> bool:
        """True when the file is exactly what generate would write."""
        return self.status == "ok"


def check_generated(model: Model, root: Path | None = None) -> CheckResult:
    """Compare ``model``'s generated file with what ``generate`` would write now."""
    path = generated_path(model, root)
    if not path.exists():
        return CheckResult(model.name, path, "missing", f"{path} is missing; run symveh generate {model.name}.")
    actual = read_generated(path)
    if _hand_edited(actual):
        return CheckResult(model.name, path, "hand-edited", f"{path} was edited by hand; run symveh generate {model.name}.")
    why = header_problem(model, actual)
    if why is not None:  # the model file changed: stale without rendering
        return CheckResult(model.name, path, "stale", f"{path} is stale ({why}); run symveh generate {model.name}.")
    rendered = render_file(model)
    written = version_difference(actual)
    if _same_code(model, actual, rendered):
        same = f" (written with {written}; {installed_versions()} writes the same code)" if written else ""
        return CheckResult(model.name, path, "ok", f"{path} is up to date{same}.")
    by = f"{installed_versions()} write" if written else "the code generator now writes"
    origin = f" than {written} wrote" if written else ""
    why = f"{by} other code{origin}: {_first_difference(_body(actual), _body(rendered))}"
    return CheckResult(model.name, path, "stale", f"{path} is stale ({why}); run symveh generate {model.name}.")


def orphans(root: Path, names: list[str]) -> list[CheckResult]:
    """Generated files in ``root/generated`` with no model of that name."""
    folder = root / "generated"
    found = []
    for path in sorted(folder.glob("*.py")) if folder.is_dir() else []:
        if path.stem not in names and path.name != "__init__.py":
            found.append(CheckResult(path.stem, path, "orphan", f"{path} has no model in models/; delete it."))
    return found


def leftovers(folder: Path, name: str | None = None) -> list[CheckResult]:
    """One failed :class:`CheckResult` per leftover temporary file in ``folder`` (see :func:`leftover_temp_files`)."""
    return [CheckResult(path.name, path, "leftover",
                        f"{path} was left by an interrupted write; run symveh generate to remove it.")
            for path in leftover_temp_files(folder, name)]
