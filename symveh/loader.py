"""Find and load models: built-in ones by name, a user's own by path.

A model file is a Python file that defines ``MODEL``, a :class:`symveh.Model`.
Built-in models live in ``models/`` of the project checkout, or in the copy the
wheel installs beside the package.
"""

from __future__ import annotations

import importlib.util
import sys
from functools import lru_cache
from pathlib import Path

from symveh.errors import SymvehError
from symveh.model import Model

_PACKAGE_DIR = Path(__file__).resolve().parent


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
        folder = Path(root).resolve()
        if not is_project_root(folder):
            raise SymvehError(f"--root {root} has no models/ folder; point it at a symveh project.")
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


def model_path(spec: str, root: Path | None = None) -> Path:
    """Resolve a model argument (name or path) to its file."""
    if is_path_like(spec):
        path = Path(spec).expanduser().resolve()
        if not path.is_file():
            raise SymvehError(f"model file {spec} does not exist; check the path.")
        return path
    for base in dict.fromkeys([root or find_root(), package_root()]):
        path = base / "models" / f"{spec}.py"
        if path.is_file():
            return path
    known = ", ".join(builtin_names(root or find_root()))
    raise SymvehError(f"unknown model {spec!r}; built-in models are: {known} (or give a path to a model file).")


def load_model(spec: str | Path, root: Path | None = None) -> Model:
    """Load a model by built-in name or by path to a model file.

    Parameters
    ----------
    spec : str or Path
        ``"quarter_car"`` or ``"./my_car.py"``.
    root : Path, optional
        Project root to look for built-in names in (default: see :func:`find_root`).

    Returns
    -------
    Model
        The model, with its source text and path attached.
    """
    path = model_path(str(spec), root)
    return _load_file(str(path), path.stat().st_mtime_ns)


@lru_cache(maxsize=64)
def _load_file(path_str: str, mtime_ns: int) -> Model:
    path = Path(path_str)
    source = path.read_text()
    module_name = f"symveh_model_{path.stem}_{abs(hash(path_str))}"
    spec = importlib.util.spec_from_file_location(module_name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[module_name] = module
    try:
        spec.loader.exec_module(module)
    except SymvehError:
        raise
    except Exception as exc:  # a user's file can fail in any way; say where
        raise SymvehError(f"model file {path} failed to load ({type(exc).__name__}: {exc}); fix the file.") from exc
    finally:
        sys.modules.pop(module_name, None)
    model = getattr(module, "MODEL", None)
    if not isinstance(model, Model):
        raise SymvehError(f"model file {path} defines no MODEL; end it with MODEL = spec.build().")
    object.__setattr__(model, "source", source)
    object.__setattr__(model, "path", path)
    return model
