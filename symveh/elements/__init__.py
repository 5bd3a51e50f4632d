"""Elements a model file can use beyond springs, dampers and masses.

Each submodule holds one family of elements (interconnections, the roll-stiffness
definition, tyres, load transfer, semi-active dampers, ...). Like the rest of the model
layer they build sympy expressions and declare them on a
:class:`symveh.model.ModelSpec`; where a solver needs the same formula in numbers (the
roll stiffness, a Fiala force at numeric arguments) the function takes floats and arrays
too, so there is one definition.
"""
