"""A package's public names imported on first use (PEP 562), so that a light command pays for none of them.

``symveh --version``, ``list`` and ``show`` import the package; a name such as
``symveh.numeric.state_space`` pulls in python-control and scipy, which they do
not need.  A package lists its names and the submodule of each, and its
``__getattr__`` / ``__dir__`` come from :func:`lazy_exports`.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from typing import Any


def lazy_exports(namespace: dict[str, Any], table: Mapping[str, str]) -> tuple[Callable[[str], Any],
                                                                               Callable[[], list[str]]]:
    """The ``__getattr__`` and ``__dir__`` of a package whose names in ``table`` load on first use.

    Parameters
    ----------
    namespace : dict
        The package's ``globals()``: a name once loaded is stored there, so later lookups skip the hook.
    table : mapping
        Public name -> the module that defines it.

    Returns
    -------
    (getattr, dir)
        Assign them to the package's ``__getattr__`` and ``__dir__``.
    """
    package = namespace["__name__"]

    def __getattr__(name: str) -> Any:
        if name in table:
            value = getattr(importlib.import_module(table[name]), name)
            namespace[name] = value
            return value
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    def __dir__() -> list[str]:
        return sorted(set(namespace) | set(table))

    return __getattr__, __dir__
