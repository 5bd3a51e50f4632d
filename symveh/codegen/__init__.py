"""Code generation: plain-numpy modules written into ``generated/`` (loaded by :mod:`symveh.numeric.loader`).

The names load on first use (PEP 562): reading a generated file's header
(:mod:`symveh.codegen.files`) does not import the code generator itself.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from symveh.lazy_exports import lazy_exports

#: Public name -> the submodule that defines it.
_LAZY = {
    "CheckResult": "symveh.codegen.files", "check_generated": "symveh.codegen.files",
    "generate": "symveh.codegen.files", "generated_path": "symveh.codegen.files",
    "render_module": "symveh.codegen.numpy_module",
}

if TYPE_CHECKING:  # pragma: no cover - for type checkers and editors
    from symveh.codegen.files import CheckResult, check_generated, generate, generated_path
    from symveh.codegen.numpy_module import render_module


__getattr__, __dir__ = lazy_exports(globals(), _LAZY)


__all__ = ["CheckResult", "check_generated", "generate", "generated_path", "render_module"]
