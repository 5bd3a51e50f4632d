"""Code generation: plain-numpy modules written into ``generated/`` (loaded by :mod:`symveh.numeric.loader`)."""

from symveh.codegen.files import CheckResult, check_generated, generate, generated_path
from symveh.codegen.numpy_module import render_module

__all__ = ["CheckResult", "check_generated", "generate", "generated_path", "render_module"]
