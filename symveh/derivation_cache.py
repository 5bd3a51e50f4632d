"""What a read-only command printed from a model's derivation, kept by content so a repeat costs no sympy.

``symveh show MODEL`` derives the model (seconds of sympy for the full car)
and prints a pure function of what it was given; so does ``symveh modes``
from the generated module.  The printed text is stored under a key that
hashes every input it depends on: the bytes of the model's ``models/``
folder (its file and any data beside it), its generated module's bytes
(when there is one), the bytes of every file of the installed symveh
package, the version files of the libraries the command uses (sympy; numpy
and scipy for numbers), the Python version, the command's options and the
terminal width the text was laid out for.  A repeat with the same inputs
prints the stored text without importing sympy; a change to any of them is
a new key.  (A model that reads files outside its folder is the one case
the key cannot see: ``SYMVEH_CACHE_DIR=`` turns the cache off.)

Only models in a ``models/`` folder (a project's or the package's) are
cached: a loose model file may import files beside it that the key does not
see.  Only a run that succeeds and writes nothing to standard error is
stored, and at most :data:`MAX_ENTRIES` are kept.  A missing, unreadable or
corrupt entry is ignored (and rewritten by the run); a cache folder that
cannot be written leaves the command's result unchanged.

The folder is ``$SYMVEH_CACHE_DIR`` when set (an empty value turns caching
off), else ``$XDG_CACHE_HOME/symveh``, else ``~/.cache/symveh``.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import sys
from collections.abc import Callable, Sequence
from functools import lru_cache
from pathlib import Path

#: Environment variable naming the cache folder; set it empty to turn the cache off.
CACHE_ENV = "SYMVEH_CACHE_DIR"

#: What ``--help`` of a command that stores its output says about it.
HELP = ("The text printed for a model in a models/ folder is stored by content and printed again while nothing it "
        f"depends on changes: in ${CACHE_ENV} (else $XDG_CACHE_HOME/symveh, else ~/.cache/symveh); "
        f"{CACHE_ENV}= (empty) turns this off.")

#: Most entries kept; storing one more deletes the oldest.
MAX_ENTRIES = 200

#: A models/ folder holding more than this (bytes) is not cached: hashing it would cost what the cache saves.
MAX_FOLDER_BYTES = 32 * 2**20

#: Version of the entry layout; part of every key.
_FORMAT = 1

_PACKAGE_DIR = Path(__file__).resolve().parent


def cache_dir() -> Path | None:
    """The folder holding cached output, or ``None`` when caching is off (``SYMVEH_CACHE_DIR=``)."""
    if CACHE_ENV in os.environ:
        value = os.environ[CACHE_ENV]
        return Path(value).expanduser() / "output" if value.strip() else None
    base = os.environ.get("XDG_CACHE_HOME") or str(Path("~/.cache").expanduser())
    return Path(base) / "symveh" / "output"


#: The file of each library that holds its version (read, not imported).
VERSION_FILES = {"sympy": "release.py", "numpy": "version.py", "scipy": "version.py"}


@lru_cache(maxsize=8)
def _code_digest(libraries: tuple[str, ...]) -> str | None:
    """SHA-256 of every file of the symveh package (its code; its models and data in a wheel) and of ``libraries``.

    Byte code and hidden files (an editor's or a writer's temporary files) are left out.
    """
    digest = hashlib.sha256()
    try:
        files = sorted(p for p in _PACKAGE_DIR.rglob("*") if p.is_file() and "__pycache__" not in p.parts
                       and not any(part.startswith(".") for part in p.relative_to(_PACKAGE_DIR).parts))
        for path in files:
            digest.update(str(path.relative_to(_PACKAGE_DIR)).encode() + b"\0" + path.read_bytes() + b"\0")
        for library in libraries:
            digest.update(library.encode() + b"\0" + _version_file(library) + b"\0")
    except (OSError, ValueError, KeyError):
        return None
    return digest.hexdigest()


def _version_file(library: str) -> bytes:
    """The bytes of ``library``'s version file (:data:`VERSION_FILES`), found without importing it."""
    import importlib.util

    spec = importlib.util.find_spec(library)
    if spec is None or spec.origin is None:
        raise ValueError(f"{library} is not installed")
    return (Path(spec.origin).parent / VERSION_FILES[library]).read_bytes()


def _terminal() -> str:
    """What :func:`symveh.text_layout.line_width` reads: the terminal's width when stdout is one, ``$COLUMNS``."""
    columns = os.environ.get("COLUMNS", "")
    try:
        if sys.stdout.isatty():
            return f"tty {os.get_terminal_size(sys.stdout.fileno()).columns} {columns}"
    except (OSError, ValueError, AttributeError):
        pass
    return f"file {columns}"


def entry_key(command: str, model_file: Path, options: Sequence[str],
              libraries: Sequence[str] = ("sympy",)) -> str | None:
    """The key of ``command``'s output for ``model_file`` and ``options``, or ``None`` when it is not cached.

    Parameters
    ----------
    command : str
        The command's name (``"show"``).
    model_file : Path
        The model file the command reads (in a ``models/`` folder, else nothing is cached).
    options : sequence of str
        Everything else the output depends on (its format, its options).
    libraries : sequence of str
        The libraries whose versions the output depends on (keys of :data:`VERSION_FILES`).
    """
    model_file = Path(model_file)
    if model_file.parent.name != "models":
        return None
    code = _code_digest(tuple(libraries))
    if code is None:
        return None
    generated = model_file.parent.parent / "generated" / f"{model_file.stem}.py"
    try:
        models = _folder_digest(model_file.parent)
        module = generated.read_bytes() if generated.is_file() else b"(none)"
    except OSError:
        return None
    if models is None:
        return None
    digest = hashlib.sha256()
    for part in (str(_FORMAT), command, code, sys.version, _terminal(), model_file.name, models, *options):
        digest.update(part.encode() + b"\0")
    digest.update(hashlib.sha256(module).digest())
    return digest.hexdigest()


def _folder_digest(folder: Path) -> str | None:
    """SHA-256 of every file in a ``models/`` folder (a model may read data beside it), or ``None`` when too large."""
    digest, size = hashlib.sha256(), 0
    for path in sorted(folder.rglob("*")):
        relative = path.relative_to(folder).parts
        if not path.is_file() or "__pycache__" in relative or any(part.startswith(".") for part in relative):
            continue
        data = path.read_bytes()
        size += len(data)
        if size > MAX_FOLDER_BYTES:
            return None
        digest.update("/".join(relative).encode() + b"\0" + hashlib.sha256(data).digest())
    return digest.hexdigest()


class _Capture(io.StringIO):
    """A text buffer that answers ``isatty``/``fileno`` as the stream it stands in for (the layout's width)."""

    def __init__(self, real) -> None:
        super().__init__()
        self._real = real

    def isatty(self) -> bool:
        return self._real.isatty()

    def fileno(self) -> int:
        return self._real.fileno()


def _read(path: Path, key: str) -> str | None:
    try:
        entry = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, ValueError):
        return None
    if not isinstance(entry, dict) or entry.get("key") != key or not isinstance(entry.get("stdout"), str):
        return None
    return entry["stdout"]


def _store(path: Path, key: str, stdout: str) -> None:
    from symveh.codegen.files import atomic_write  # only after a run, which imported sympy anyway

    try:
        atomic_write(path, json.dumps({"key": key, "stdout": stdout}))
        _prune(path.parent.parent)
    except OSError:
        pass  # the cache is an optimization: an unwritable folder changes nothing else


def _prune(folder: Path) -> None:
    """Delete the entries least recently written beyond :data:`MAX_ENTRIES` (each edit of a checkout adds keys)."""
    entries = []
    for entry in folder.glob("*/*.json"):
        try:
            entries.append((entry.stat().st_mtime_ns, entry))
        except OSError:  # removed by a concurrent run meanwhile
            pass
    for _, entry in sorted(entries, reverse=True)[MAX_ENTRIES:]:
        entry.unlink(missing_ok=True)


def cached_run(command: str, model_file: Path, options: Sequence[str], run: Callable[[], int],
               libraries: Sequence[str] = ("sympy",)) -> int:
    """Print ``run``'s stored output when its inputs are unchanged, else call it and store what it printed.

    Parameters
    ----------
    command, model_file, options, libraries
        What the output depends on (see :func:`entry_key`).
    run : callable
        The command's work: prints to ``sys.stdout``, returns the exit status.

    Returns
    -------
    int
        The exit status (0 for a stored entry).
    """
    folder = cache_dir()
    key = entry_key(command, model_file, options, libraries) if folder is not None else None
    if key is None:
        return run()
    path = folder / f"{key[:2]}" / f"{key}.json"
    stored = _read(path, key)
    if stored is not None:
        sys.stdout.write(stored)
        return 0
    out, err = sys.stdout, sys.stderr
    capture, errors = _Capture(out), _Capture(err)
    sys.stdout, sys.stderr = capture, errors
    try:
        status = run()
    finally:
        sys.stdout, sys.stderr = out, err
        out.write(capture.getvalue())
        err.write(errors.getvalue())
    if status == 0 and not errors.getvalue():
        _store(path, key, capture.getvalue())
    return status
