"""Writing, checking and loading generated modules.

A generated file starts with a header recording the model file's SHA-256, the
sympy and symveh versions, and the SHA-256 of the body below the header; the
body hash is what tells a hand edit from a stale file.  Files are written to a
temporary file in the same folder and renamed over the target, so a failure
never leaves a half-written module.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
import tempfile
import types
from dataclasses import dataclass
from pathlib import Path

import sympy

from symveh.derivation import derive
from symveh.model import Model

HEADER_PREFIX = "# symveh-generated"


def _sha(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


def render_file(model: Model) -> str:
    """The full text of the generated file for ``model``: header and body."""
    from symveh import __version__
    from symveh.codegen.numpy_module import render_module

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
    for line in lines[1:5]:
        if line.startswith("# ") and ": " in line:
            key, value = line[2:].split(": ", 1)
            fields[key] = value
    return fields


def _body(text: str) -> str:
    return "".join(text.splitlines(keepends=True)[5:])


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


def atomic_write(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file and a rename."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        # mkstemp makes the file private (0600); give it the usual umask-based mode.
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        with os.fdopen(fd, "w") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def generate(model: Model, root: Path | None = None, out_dir: Path | None = None) -> Path:
    """Render ``model``'s module and write it atomically; return the path.

    The text is rendered completely before anything is written, so a model
    that fails to derive leaves the old file untouched.
    """
    text = render_file(model)
    path = (out_dir / f"{model.name}.py") if out_dir is not None else generated_path(model, root)
    if not path.exists() or path.read_text() != text:
        atomic_write(path, text)
    return path


@dataclass(frozen=True)
class CheckResult:
    """Whether one generated file is in sync, and if not, why."""

    model: str
    path: Path
    status: str  # "ok", "missing", "hand-edited", "stale", "orphan"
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
    actual = path.read_text()
    header = read_header(actual)
    if not header or header.get("body-sha256") != _sha(_body(actual)):
        return CheckResult(model.name, path, "hand-edited", f"{path} was edited by hand; run symveh generate {model.name}.")
    expected = render_file(model)
    if actual == expected:
        return CheckResult(model.name, path, "ok", f"{path} is up to date.")
    if header.get("model-sha256") != model.source_hash:
        why = f"{model.name}.py changed since it was generated"
    elif header.get("sympy-version") != sympy.__version__:
        why = f"it was generated with sympy {header.get('sympy-version')}, this is {sympy.__version__}"
    else:
        why = "the code generator changed since it was generated"
    return CheckResult(model.name, path, "stale", f"{path} is stale ({why}); run symveh generate {model.name}.")


def orphans(root: Path, names: list[str]) -> list[CheckResult]:
    """Generated files in ``root/generated`` with no model of that name."""
    folder = root / "generated"
    found = []
    for path in sorted(folder.glob("*.py")) if folder.is_dir() else []:
        if path.stem not in names and path.name != "__init__.py":
            found.append(CheckResult(path.stem, path, "orphan", f"{path} has no model in models/; delete it."))
    return found


def _exec_module(name: str, text: str, filename: str) -> types.ModuleType:
    module = types.ModuleType(name)
    module.__file__ = filename
    exec(compile(text, filename, "exec"), module.__dict__)  # our own generated code, never user text
    return module


_CACHE: dict[tuple[str, str], types.ModuleType] = {}


def load_generated(model: Model, root: Path | None = None) -> types.ModuleType:
    """The generated module of ``model``: from its file when in sync, else built in memory.

    A file whose header does not match the model's source and this sympy
    version is not used (a note goes to stderr), so numbers always come from
    code generated from the model as it is now.
    """
    key = (model.name, model.source_hash)
    if key in _CACHE:
        return _CACHE[key]
    path = generated_path(model, root)
    module = None
    if path.exists():
        text = path.read_text()
        header = read_header(text)
        fresh = header.get("model-sha256") == model.source_hash and header.get("sympy-version") == sympy.__version__
        if fresh and header.get("body-sha256") == _sha(_body(text)):
            spec = importlib.util.spec_from_file_location(f"symveh_generated_{model.name}", path)
            module = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(module)
        elif model.path is not None and (path.parent.parent / "models" / f"{model.name}.py") == model.path:
            print(f"symveh: note: {path} is out of date; using freshly generated code (run symveh generate).",
                  file=sys.stderr)
    if module is None:
        module = _exec_module(f"symveh_generated_{model.name}", render_file(model), f"<generated {model.name}>")
    _CACHE[key] = module
    return module
