"""Export a model's state space and transfer functions as a Julia module.

One file defining ``module <Model>`` with two functions of the parameters in
declared order (see :mod:`symveh.codegen.export_c` for the shared plan and its
single CSE pass)::

    A, B, C, D = state_space(m, c, k)
    den, num = tf_coefficients(m, c, k)

``den`` is a vector, highest power of ``s`` first; ``num[i, j, :]`` is the
numerator of output ``i`` over input ``j``, zero-padded to ``den``'s length.
"""

from __future__ import annotations

from sympy.printing.julia import JuliaCodePrinter

from symveh.codegen.export_c import one_based_index, plan
from symveh.derivation import derive
from symveh.model import Model


def module_name(model: Model) -> str:
    """The Julia module's name: the model name in CamelCase (``quarter_car`` -> ``QuarterCar``)."""
    return "".join(part[:1].upper() + part[1:] for part in model.name.split("_"))


def render_julia(model: Model) -> str:
    """The Julia source for ``model``.

    Examples
    --------
    >>> from symveh import load_model
    >>> "function state_space(m, c, k)" in render_julia(load_model("smd"))
    True
    """
    p = plan(derive(model))
    printer = JuliaCodePrinter({"inline": True})
    lines = [f"# {line}".rstrip() for line in p.header_lines()]
    lines += ["", f"module {module_name(model)}", "", "export state_space, tf_coefficients", ""]
    for fn in p.functions:
        lines += [f'"""{fn.summary}."""', f"function {fn.name}({', '.join(p.params)})"]
        lines += [f"    {lhs} = {printer.doprint(rhs)}" for lhs, rhs in fn.temporaries]
        for o in fn.outputs:
            lines.append(f"    {o.name} = zeros({', '.join(str(n) for n in o.shape)})")
            for k, e in enumerate(o.entries):
                if e != 0:
                    lines.append(f"    {o.name}[{one_based_index(k, o.shape)}] = {printer.doprint(e)}")
        lines += [f"    return {', '.join(o.name for o in fn.outputs)}", "end", ""]
    lines += ["end # module", ""]
    return "\n".join(lines)
