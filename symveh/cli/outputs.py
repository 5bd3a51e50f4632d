"""The files one command writes (CSV, plots, reports, exports): checked first, written together, all or none.

A command names its output files when it starts (:meth:`Outputs.file`), so a
bad path (empty, a folder, a missing folder, an unknown plot format, the same
file twice) is refused before any work is done.  It then hands each file's
content over as it is rendered (:meth:`Outputs.put`), and :meth:`Outputs.commit`
writes every file to a temporary file beside it and only then renames them
all into place: a failure leaves none of them behind, and an existing file is
replaced only as a whole.
"""

from __future__ import annotations

import io
import os
from pathlib import Path
from typing import Any

from symveh.errors import SymvehError

#: Plot formats matplotlib writes without extra packages.
PLOT_FORMATS = ("png", "pdf", "svg", "eps", "ps", "jpg", "jpeg", "tif", "tiff", "webp")


class Outputs:
    """The output files of one command run, written all together or not at all.

    Examples
    --------
    >>> outs = Outputs()                                       # doctest: +SKIP
    >>> csv = outs.file("--csv", args.csv)                     # doctest: +SKIP
    >>> outs.put(csv, text)                                    # doctest: +SKIP
    >>> outs.commit()                                          # doctest: +SKIP
    """

    def __init__(self) -> None:
        self._paths: dict[Path, str] = {}  # resolved path -> the option that names it
        self._data: dict[Path, bytes] = {}

    def file(self, option: str, value: str | os.PathLike | None, kind: str = "data",
             folder_ok: bool = False) -> Path | None:
        """Check the path an option names and reserve it; None when the option was not given.

        Parameters
        ----------
        option : str
            The option as the user typed it (``--csv``), for the message.
        value : str or PathLike or None
            Its value.
        kind : {"data", "plot"}
            A plot must end in a format matplotlib writes (``.png``, ``.pdf``, ``.svg``, ...).
        folder_ok : bool
            Whether the parent folder may be created (an export folder); otherwise
            a missing folder is an error, never a new folder from a typo.

        Raises
        ------
        SymvehError
            For an empty name, a folder, a missing parent folder, an unknown
            plot format, or a file another option of this command already writes.
        """
        if value is None:
            return None
        text = os.fspath(value)
        if not text.strip():
            raise SymvehError(f"{option} is empty; give a file name.")
        try:
            return self._reserve(option, text, kind, folder_ok)
        except OSError as exc:  # a name too long, a loop of links
            shown = text if len(text) <= 60 else text[:60] + "..."
            raise SymvehError(f"{option} {shown} is not a usable path ({exc.strerror}); give a shorter, "
                              "valid file name.") from None

    def _reserve(self, option: str, text: str, kind: str, folder_ok: bool) -> Path:
        path = Path(text).expanduser()
        resolved = path.resolve()
        if resolved in self._paths:
            raise SymvehError(f"{option} and {self._paths[resolved]} both name {text}; "
                              "give each output a file of its own.")
        if path.is_dir() or text.endswith(("/", os.sep)):
            raise SymvehError(f"{option} {text} is a folder; give a file name inside it.")
        if kind == "plot":
            suffix = path.suffix.lower().lstrip(".")
            if suffix not in PLOT_FORMATS:
                named = f"format .{suffix}" if suffix else "no format suffix"
                raise SymvehError(f"{option} {text} has {named}; end the name in one of "
                                  f"{', '.join('.' + f for f in PLOT_FORMATS[:3])} (or .{', .'.join(PLOT_FORMATS[3:])}).")
        source = _symveh_source(resolved)
        if source:
            raise SymvehError(f"{option} {text} is a {source}, which this would overwrite; give the output another name.")
        parent = path.parent
        if not parent.is_dir():
            if parent.exists():
                raise SymvehError(f"{option} {text}: {parent} is not a folder; give a path inside a folder.")
            if not folder_ok:
                raise SymvehError(f"{option} {text}: the folder {parent} does not exist; create it first.")
        self._paths[resolved] = option
        return path

    def put(self, path: Path | None, data: str | bytes) -> None:
        """Hold ``data`` for ``path`` (one reserved with :meth:`file`) until :meth:`commit`."""
        if path is None:
            return
        resolved = path.resolve()
        if resolved not in self._paths:
            raise ValueError(f"{path} was not reserved with Outputs.file")
        self._data[resolved] = data.encode() if isinstance(data, str) else data

    def put_figure(self, path: Path | None, fig: Any, **savefig: Any) -> None:
        """Render a matplotlib figure in the format its name asks for and hold it (see :meth:`put`)."""
        if path is None:
            return
        buffer = io.BytesIO()
        fig.savefig(buffer, format=path.suffix.lower().lstrip("."), **savefig)
        self.put(path, buffer.getvalue())

    def commit(self) -> list[Path]:
        """Write every held file: all to temporary files first, then all renamed into place.

        Returns
        -------
        list of Path
            The files written, in the order they were reserved.

        Raises
        ------
        SymvehError
            When a file cannot be written; then none is (those that did not
            exist before are removed again).
        """
        from symveh.codegen.files import write_temp

        missing = [self._paths[p] for p in self._paths if p not in self._data]
        if missing:
            raise ValueError(f"no content was given for {', '.join(missing)}")
        temps: dict[Path, Path] = {}
        made: list[Path] = []  # folders created here, removed again on a failure
        try:
            for path, data in self._data.items():
                made += _make_folder(path.parent)
                temps[path] = write_temp(path, data)
        except OSError as exc:
            for tmp in temps.values():
                tmp.unlink(missing_ok=True)
            for folder in reversed(made):
                _remove_empty(folder)
            raise SymvehError(f"cannot write {self._paths[path]} {path} ({exc.strerror}); "
                              "nothing was written; give a writable path.") from None
        existed = {path: path.exists() for path in temps}
        done: list[Path] = []
        try:
            for path, tmp in temps.items():
                os.replace(tmp, path)
                done.append(path)
        except OSError as exc:
            for tmp in temps.values():
                tmp.unlink(missing_ok=True)
            for path in done:
                if not existed[path]:
                    path.unlink(missing_ok=True)
            raise SymvehError(f"cannot write {path} ({exc.strerror}); give a writable path.") from None
        return [p for p in self._paths if p in done]


def _make_folder(folder: Path) -> list[Path]:
    """Create ``folder`` and its missing parents; return those created, outermost first."""
    missing = []
    while not folder.exists():
        missing.append(folder)
        folder = folder.parent
    for path in reversed(missing):
        path.mkdir()
    return list(reversed(missing))


def _remove_empty(folder: Path) -> None:
    try:
        folder.rmdir()
    except OSError:  # not empty, or already gone: leave it
        pass


def _symveh_source(path: Path) -> str | None:
    """What kind of symveh input ``path`` is (a model file, a generated module), or None.

    Outputs never replace the files commands read: ``report -o models/smd.py`` is refused.
    """
    if path.suffix != ".py" or not path.is_file():
        return None
    try:
        with path.open("rb") as fh:
            head = fh.read(1 << 16)
    except OSError:
        return None
    if head.startswith(b"# symveh-generated"):
        return "generated module"
    if b"ModelSpec(" in head:
        return "model file"
    return None

