"""Code generation: plain-numpy modules written into ``generated/``."""

from symveh.codegen.files import CheckResult, check_generated, generate, generated_path, load_generated
from symveh.codegen.numpy_module import render_module

__all__ = ["CheckResult", "check_generated", "generate", "generated_path", "load_generated", "render_module"]
