"""Find and load models: built-in ones by name, a user's own by path.

A model file is a Python file that defines ``MODEL``, a :class:`symveh.Model`.
Built-in models live in ``models/`` of the project checkout, or in the copy the
wheel installs beside the package.
"""

from __future__ import annotations

import importlib.util
import re
import sys
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING

from symveh.errors import ModelFileError, SymvehError

if TYPE_CHECKING:  # imported when a file is loaded: finding names needs no sympy
    from symveh.model import Model

_PACKAGE_DIR = Path(__file__).resolve().parent

#: What a built-in model name may be: the stem of a Python file that is also a module name.
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]{0,99}")


def package_root() -> Path:
    """Folder holding the installed (or checked-out) ``models/`` and ``generated/``."""
    # A wheel puts them inside the package; a checkout keeps them beside it.
    if (_PACKAGE_DIR / "models").is_dir():
        return _PACKAGE_DIR
    return _PACKAGE_DIR.parent


def is_project_root(folder: Path) -> bool:
    """True when ``folder`` looks like a symveh project: it has ``models/``."""
    return (folder / "models").is_dir()


def find_root(root: str | Path | None = None) -> Path:
    """The root whose ``models/`` and ``generated/`` a command acts on.

    Parameters
    ----------
    root : str or Path, optional
        An explicit root (``--root``).  Otherwise the current folder when it is
        a project checkout, else the installed package's own copy.
    """
    if root is not None:
        shown = _short(str(root))
        try:
            folder = Path(root).expanduser().resolve()
            found = str(root).strip() and is_project_root(folder)
        except OSError as exc:  # a name too long, a loop of links
            raise SymvehError(f"--root {shown!r} is not a usable folder ({exc.strerror}); "
                              "point it at a symveh project.") from None
        if not found:
            raise SymvehError(f"--root {shown!r} has no models/ folder; point it at a symveh project.")
        return folder
    here = Path.cwd()
    return here if is_project_root(here) else package_root()


def builtin_names(root: Path | None = None) -> list[str]:
    """Names of the models in ``root/models`` (default: the package's), sorted."""
    folder = (root or package_root()) / "models"
    return sorted(p.stem for p in folder.glob("*.py") if not p.name.startswith("_"))


def is_path_like(spec: str) -> bool:
    """True when a model argument is a file path rather than a built-in name."""
    return spec.endswith(".py") or "/" in spec or "\\" in spec


def model_path(spec: str, root: Path | None = None, fallback: bool | None = None) -> Path:
    """Resolve a model argument (name or path) to its file.

    Parameters
    ----------
    spec : str
        A built-in name or a path to a model file.
    root : Path, optional
        The project folder whose ``models/`` holds built-in names (default: see :func:`find_root`).
    fallback : bool, optional
        Whether a name missing from ``root/models`` may come from the installed
        package's own ``models/``.  Default: only when no ``root`` is given, so
        an explicit root (``--root``) is never left.
    """
    if is_path_like(spec):
        path = Path(spec).expanduser()
        try:
            if not path.is_file():
                raise SymvehError(f"model file {_short(spec)} does not exist or is not a file; check the path.")
            return path.resolve()
        except OSError as exc:  # a name too long, a loop of links, no permission
            raise SymvehError(f"model file {_short(spec)} cannot be read ({exc.strerror}); check the path.") from None
    if not _NAME.fullmatch(spec):
        raise SymvehError(f"model name {_short(spec)!r} is not a model name (letters, digits and _, at most 100); "
                          "give a built-in name or a path to a model file.")
    if fallback is None:
        fallback = root is None
    base = root or find_root()
    for folder in dict.fromkeys([base, package_root()] if fallback else [base]):
        path = folder / "models" / f"{spec}.py"
        if path.is_file():
            return path
    known = ", ".join(builtin_names(base))
    where = "" if fallback else f" in {base / 'models'}"
    raise SymvehError(f"unknown model {spec!r}{where}; its models are: {known or 'none'} (or give a path to a model file).")


def _short(text: str, limit: int = 60) -> str:
    """``text`` cut to ``limit`` characters, so an error message stays one readable line."""
    text = text.replace("\n", " ")
    return text if len(text) <= limit else text[:limit] + "..."


def load_model(spec: str | Path, root: Path | None = None, fallback: bool | None = None) -> Model:
    """Load a model by built-in name or by path to a model file.

    Parameters
    ----------
    spec : str or Path
        ``"quarter_car"`` or ``"./my_car.py"``.
    root : Path, optional
        Project root to look for built-in names in (default: see :func:`find_root`).
    fallback : bool, optional
        Whether a name may come from the installed package when ``root`` lacks
        it (default: only without ``root``; see :func:`model_path`).

    Returns
    -------
    Model
        The model, with its source text and path attached.
    """
    path = model_path(str(spec), root, fallback)
    try:
        mtime = path.stat().st_mtime_ns
    except OSError as exc:
        raise SymvehError(f"model file {path} cannot be read ({exc.strerror}); check the path.") from None
    return _load_file(str(path), mtime)


@lru_cache(maxsize=64)
def _load_file(path_str: str, mtime_ns: int) -> Model:
    path = Path(path_str)
    try:
        source = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        why = exc.strerror if isinstance(exc, OSError) else "it is not UTF-8 text"
        raise SymvehError(f"model file {path} cannot be read ({why}); fix the file.") from None
    module_name = f"symveh_model_{path.stem}_{abs(hash(path_str))}"
    spec = importlib.util.spec_from_file_location(module_name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[module_name] = module
    try:
        spec.loader.exec_module(module)
    except ModelFileError as exc:
        if exc.file is None:
            raise ModelFileError(exc.message, str(path), _failing_line(exc, path)) from None
        raise
    except SymvehError as exc:
        raise ModelFileError(str(exc), str(path), _failing_line(exc, path)) from None
    except SyntaxError as exc:  # the file is not Python: the parser says where
        where = exc.lineno if exc.filename in (None, str(path)) else _failing_line(exc, path)
        raise ModelFileError(f"the file failed to load ({type(exc).__name__}: {exc.msg}); fix the Python syntax there.",
                             str(path), where) from None
    except Exception as exc:  # a user's file can fail in any way; say where
        raise ModelFileError(f"the file failed to load ({type(exc).__name__}: {_short(str(exc), 200)}); {_fix_for(exc)}",
                             str(path), _failing_line(exc, path)) from None
    except BaseException as exc:  # sys.exit() or a raised KeyboardInterrupt must not end the command
        raise ModelFileError(f"the file tried to end the process ({type(exc).__name__}) while loading; "
                             "a model file only builds MODEL, remove the call.", str(path),
                             _failing_line(exc, path)) from None
    finally:
        sys.modules.pop(module_name, None)
    from symveh.model import Model

    model = getattr(module, "MODEL", None)
    if not isinstance(model, Model):
        raise _no_model(path, source, model)
    _refuse_name_clash(path, model.name)
    object.__setattr__(model, "source", source)
    object.__setattr__(model, "path", path)
    return model


def _failing_line(exc: BaseException, path: Path) -> int | None:
    """The line of ``path`` that was running when ``exc`` was raised: the innermost frame in the model file."""
    line, tb = None, exc.__traceback__
    while tb is not None:
        if tb.tb_frame.f_code.co_filename == str(path):
            line = tb.tb_lineno
        tb = tb.tb_next
    return line


def _fix_for(exc: Exception) -> str:
    """The fix for a Python error raised by a model file's own code."""
    if isinstance(exc, NameError):
        return ("declare the name before this line (a parameter with spec.param(...), a signal with "
                "spec.coordinate, spec.input or spec.state) or import it.")
    if isinstance(exc, ImportError):
        return "a model file imports symveh (ModelSpec, t), symveh.laws, symveh.elements and sympy; fix the import."
    return "fix the file there."


def _no_model(path: Path, source: str, found: object) -> ModelFileError:
    """The error for a file that ran but left no built model in ``MODEL``."""
    lines = source.splitlines()
    if found is None:
        return ModelFileError("the file defines no MODEL; end it with MODEL = spec.build().", str(path), len(lines) or 1)
    assigned = next((i for i in range(len(lines), 0, -1) if re.match(r"MODEL\s*[:=]", lines[i - 1])), None)
    what = type(found).__name__
    fix = "write MODEL = spec.build()" if what == "ModelSpec" else "end the file with MODEL = spec.build()"
    return ModelFileError(f"the file defines no MODEL built by spec.build() (MODEL is a {what}); {fix}.", str(path),
                          assigned or len(lines) or 1)


def _refuse_name_clash(path: Path, name: str) -> None:
    """Refuse a model whose generated file (``generated/NAME.py``, named after the model) belongs to another model.

    In a project's ``models/`` folder the file name is the model's name (the
    folder's listing, ``generate --check`` and the generated files all go by
    it), so the two must agree.  A loose model file may declare any name but
    that of a project model beside it (``./models/NAME.py``), whose generated
    file it would overwrite.
    """
    if path.parent.name == "models":
        if name != path.stem:
            raise SymvehError(f"model file {path} declares the model {name!r}, not {path.stem!r}; in a models/ "
                              f"folder the two must agree: name the file {name}.py or the model {path.stem!r}.")
        return
    owner = path.parent / "models" / f"{name}.py"
    if owner.is_file():
        raise SymvehError(f"model file {path} declares the model {name!r}, the name of {owner}, whose generated "
                          f"file it would overwrite; give the model a name of its own.")
