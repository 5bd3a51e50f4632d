"""The one way numbers reach callers: a model's generated module, from its file or built in memory.

A file whose header matches the model file and its own body, and that has
every member of :class:`~symveh.numeric.protocol.GeneratedModule`, is imported,
whichever sympy and symveh versions wrote it (rendering to compare would cost
what the file saves; ``symveh generate --check`` compares); stderr says once
per process when those versions are not the installed ones.  Otherwise the
module is built in memory from the model as it is now, and stderr says once
per process which file is out of date and the command that regenerates it.
Nothing here writes a file: that is ``symveh generate``.
"""

from __future__ import annotations

import importlib.util
import sys
import types
from pathlib import Path

from symveh.codegen.files import (
    generated_path,
    header_problem,
    installed,
    installed_versions,
    read_generated,
    render_file,
    version_difference,
)
from symveh.model import Model
from symveh.numeric.forms import warn_if_unchecked
from symveh.numeric.protocol import GeneratedModule, members

_CACHE: dict[tuple[str, str, Path | None], GeneratedModule] = {}
_NOTED: set[Path] = set()
_VERSIONS_NOTED: list[str] = []


def _import_file(model: Model, path: Path) -> types.ModuleType:
    spec = importlib.util.spec_from_file_location(f"symveh_generated_{model.name}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def module_from_source(name: str, source: str, filename: str) -> types.ModuleType:
    """A module named ``name`` executed from generated ``source`` (never user text)."""
    module = types.ModuleType(name)
    module.__file__ = filename
    exec(compile(source, filename, "exec"), module.__dict__)
    return module


def _build(model: Model) -> types.ModuleType:
    return module_from_source(f"symveh_generated_{model.name}", render_file(model), f"<generated {model.name}>")


def fix_command(model: Model, path: Path) -> str | None:
    """The command that regenerates ``path``, or None for an installed package (never written to)."""
    if installed(path):
        return None
    project = path.parent.parent
    if model.path is not None and model.path == (project / "models" / f"{model.name}.py").resolve():
        here = Path.cwd().resolve() == project.resolve()
        return f"symveh generate {model.name}" + ("" if here else f" --root {project}")
    return f"symveh generate {model.path}" if model.path is not None else None


def _note(model: Model, path: Path, why: str) -> None:
    if path in _NOTED:
        return
    _NOTED.add(path)
    command = fix_command(model, path)
    fix = f"run `{command}` to update it" if command else "it belongs to an installed package and is not rewritten"
    print(f"symveh: note: {path} is out of date ({why}); using code built in memory ({fix}).", file=sys.stderr)


def _note_versions(path: Path, written: str) -> None:
    if _VERSIONS_NOTED:
        return
    _VERSIONS_NOTED.append(written)
    # Once per process, not per file: every shipped module of a wheel names the same versions.
    print(f"symveh: note: using {path}, written with {written} (this is {installed_versions()}), as its model "
          "hash matches; `symveh generate --check` says whether this version writes other code.", file=sys.stderr)


def load_generated(model: Model, root: Path | None = None) -> GeneratedModule:
    """The generated module of ``model``: from its file when in sync, else built in memory.

    Parameters
    ----------
    model : Model
    root : Path, optional
        The project folder whose ``generated/`` holds the file (see
        :func:`symveh.codegen.files.generated_path`).

    Returns
    -------
    GeneratedModule
        The same object for the same model file within a process.

    Notes
    -----
    A stale file (the model file changed, a hand edit, or a file lacking
    members an older generator did not write) is not used: a note on stderr,
    once per file and process, names the command that fixes it.  A file
    written by other sympy or symveh versions is used when its model hash
    matches (one note per process names the versions).  A missing file is built in memory silently (a model file
    loaded from anywhere works without ``symveh generate``).  A model whose
    Newton and Lagrange forms were not shown to agree gives an
    :class:`~symveh.numeric.forms.UncheckedFormsWarning` (which Python's
    default filter shows once per process).
    """
    key = (model.name, model.source_hash, root)  # the file's path follows from the model and root
    if key in _CACHE:
        # Each use warns; Python's default filter shows the warning once per process.
        warn_if_unchecked(_CACHE[key])
        return _CACHE[key]
    path = generated_path(model, root)
    module = None
    if path.exists():
        text = read_generated(path)
        why = header_problem(model, text)
        if why is None:
            module = _import_file(model, path)
            if not isinstance(module, GeneratedModule):
                lacking = sorted(members() - set(vars(module)))
                why, module = f"it lacks {', '.join(lacking)}, written by an older code generator", None
        if why is not None:
            _note(model, path, why)
        elif (written := version_difference(text)) is not None:
            _note_versions(path, written)
    if module is None:
        module = _build(model)
    warn_if_unchecked(module)
    _CACHE[key] = module
    return module
