"""Elements a model file can use beyond springs, dampers and masses.

Each submodule holds one family of elements (interconnections, tyres, semi-active
dampers, ...). Like the rest of the model layer they build sympy expressions and
declare them on a :class:`symveh.model.ModelSpec`; nothing here evaluates numbers.
"""
