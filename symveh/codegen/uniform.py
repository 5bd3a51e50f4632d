"""The functions every generated module has, for models where they have no derived body.

A generated module offers the same functions whatever the model's size and
operating point (see :class:`symveh.numeric.protocol.GeneratedModule`), so no
caller has to probe it.  Here are the ones that would otherwise be missing:
``tf_pair`` over the expanded coefficients of a small model, and stubs that
raise a ``ValueError`` naming the reason where a function does not apply (the
equations at rest of a model whose operating point is in closed form, the
nonlinear outputs of a model without outputs).  Generated code imports only
numpy, so the stubs raise a builtin exception.
"""

from __future__ import annotations

from symveh.codegen.equilibrium import CLOSED_FORM_DOC, EQUILIBRIUM_DOC


def _stub(name: str, args: str, summary: str, message: str) -> list[str]:
    return ["", "", f"def {name}({args}):", f'    """{summary}.', "", "    Raises", "    ------",
            "    ValueError", "        Always, saying why.", '    """', f"    raise ValueError({message!r})"]


def closed_form_stubs(model) -> list[str]:
    """``static_residual`` and ``static_jacobian`` of a model whose operating point is in closed form."""
    lines = []
    for name in ("static_residual", "static_jacobian"):
        lines += _stub(name, "coordinates, **params",
                       "Not generated: the static equilibrium of this model is in closed form",
                       f"model {model.name!r} has its static equilibrium in closed form, so it has no {name}; "
                       "call static_equilibrium() for the operating point.")
    return lines


def no_outputs_stub(model) -> list[str]:
    """``outputs`` of a model that declares none."""
    return _stub("outputs", "state, inputs, input_rates, **params", "Not generated: the model declares no outputs",
                 f"model {model.name!r} declares no outputs; add one with spec.output(...) and run symveh generate.")


def expanded_tf_pair(model, signature: str, param_doc: list[str], at_equilibrium: bool) -> list[str]:
    """``tf_pair`` of a model with expanded coefficients: one pair from ``tf_num`` and ``tf_den``."""
    names = ", ".join(f"{p.name}={p.name}" for p in model.params)
    solve = (["    if equilibrium is None:", f"        equilibrium = static_equilibrium({names})"]
             if at_equilibrium else [])
    return [
        "", "", f"def tf_pair(output, input, *, {signature}, equilibrium=None):",
        '    """Numerator and denominator of one output/input pair (names as in OUTPUTS, INPUTS).',
        "", "    Parameters", "    ----------",
        "    output, input : str", "        Names as in OUTPUTS and INPUTS.",
        *param_doc, *(EQUILIBRIUM_DOC if at_equilibrium else CLOSED_FORM_DOC),
        "", "    Returns", "    -------",
        "    (num, den) : tuple of numpy.ndarray",
        "        Highest power of s first; num zero-padded to the denominator's length.",
        '    """',
        "    _k, _j = OUTPUTS.index(output), INPUTS.index(input)  # names no parameter can take",
        *solve,
        f"    num = tf_num({names}, equilibrium=equilibrium)[..., _k, _j, :]",
        f"    return num, tf_den({names}, equilibrium=equilibrium)",
    ]
