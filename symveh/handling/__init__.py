"""Handling analysis of the bicycle model: stability derivatives, steady state, stability factor.

The model file (``models/bicycle.py``) has the coordinates ``y`` and ``psi``;
this package reduces its equations to the handling states ``beta`` and ``r``
symbolically and derives everything a vehicle-dynamics course derives from them:

- :mod:`~symveh.handling.derivatives`: the six stability and control derivatives
  and the two-state model;
- :mod:`~symveh.handling.steady`: steady-state responses, the stability factor K
  in two textbook forms, understeer gradient, neutral steer point,
  characteristic or critical speed;
- :mod:`~symveh.handling.transient`: step-steer corner entry and eigenvalues
  against speed;
- :mod:`~symveh.handling.conventions`: the two sign conventions for cornering
  stiffness, chosen explicitly per parameter set.
"""
