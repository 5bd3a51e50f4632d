"""The one exception type that carries a user-facing message, and its form for a line of a model file."""

from __future__ import annotations

import os


class SymvehError(Exception):
    """A problem the user can fix: bad model, bad input, stale file.

    The message is one sentence that names the problem and the fix; the
    command line prints it without a traceback and exits with status 2.
    """


class ModelFileError(SymvehError):
    """A problem at one line of a model file: the message reads ``my_car.py, line 7: ...``.

    Parameters
    ----------
    message : str
        The sentence naming the problem and the fix, without the place.
    file : str, optional
        The model file (shown relative to the current folder when it lies below it).
    line : int, optional
        The line in ``file`` of the declaration or statement at fault.
    """

    def __init__(self, message: str, file: str | None = None, line: int | None = None) -> None:
        self.message, self.file, self.line = message, file, line
        super().__init__(message)

    def __str__(self) -> str:
        if self.file is None:
            return self.message
        place = shown_path(self.file) + (f", line {self.line}" if self.line else "")
        return f"{place}: {self.message}"


def shown_path(path: str | os.PathLike) -> str:
    """``path`` as a message shows it: relative to the current folder when it lies below it."""
    text = os.fspath(path)
    try:
        relative = os.path.relpath(text)
    except ValueError:  # another drive on Windows
        return text
    return text if relative.startswith("..") else relative


_PACKAGE = os.path.dirname(os.path.abspath(__file__)) + os.sep
_SHIPPED_MODELS = _PACKAGE + "models" + os.sep  # a wheel's models/ lies inside the package: those are model files


def model_file_location(skip: int = 1) -> tuple[str | None, int | None]:
    """File and line of the innermost caller outside symveh's own code: the model file's declaration.

    A declaration made through an element (``modified_bouc_wen(spec, ...)``)
    points at the user's call of the element, not into symveh.  Walks frames
    with ``sys._getframe`` (microseconds), not :func:`inspect.stack`, which reads
    source files.
    """
    import sys

    frame = sys._getframe(skip)
    while frame is not None:
        name = frame.f_code.co_filename
        if not name.startswith(_PACKAGE) or name.startswith(_SHIPPED_MODELS):
            return name, frame.f_lineno
        frame = frame.f_back
    return None, None
