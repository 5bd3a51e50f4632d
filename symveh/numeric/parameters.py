"""One validated parameter set: the model's defaults overridden by name, in SI, checked once.

Every numeric function takes either a mapping of overrides or a
:class:`ParameterSet`; a mapping is validated into a set on the way in, a set
is used as it is.  So a sweep that evaluates many functions at one batch of
designs converts units, checks constraints and broadcasts shapes once.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np

from symveh.errors import SymvehError
from symveh.model import Model, Param
from symveh.units import split_assignment, value_to_si

#: What a parameter value may be: SI numbers (arrays make a batch), text with a unit, a pint Quantity.
Overrides = Mapping[str, object]


def _to_si(param: Param, raw: object) -> float | np.ndarray:
    """One override as SI: a float, or a read-only float array for a batch (:func:`symveh.units.value_to_si`)."""
    value = value_to_si(raw, param.unit, param.name)
    if isinstance(value, np.ndarray):
        value.setflags(write=False)
    return value


def _check(param: Param, value: float | np.ndarray, raw: object) -> None:
    name = param.name
    one = isinstance(value, float)
    if one and math.isfinite(value) and param.admits(value):  # the common case, without numpy's reductions
        return
    if not np.all(np.isfinite(value)):
        raise SymvehError(f"value {raw!r} for {name} is not finite; give a finite number." if one
                          else f"values for {name} are not all finite; give finite numbers.")
    if not np.all(param.admits(value)):
        raise SymvehError(f"{name} = {value:g} {param.unit} breaks its constraint ({param.constraint}); "
                          f"give a {param.constraint} value." if one
                          else f"some values of {name} break its constraint ({param.constraint}); "
                          f"give {param.constraint} values.")


@dataclass(frozen=True, eq=False)  # identity: values may be arrays
class ParameterSet(Mapping):
    """A model's parameter values in SI, validated once; array values make a batch of designs.

    Build one with :meth:`of`.  It is a read-only mapping of names to SI values
    (``pset["m_s"]``, ``pset.keys()``, ``pset.values()``, ``**pset``), so it
    goes wherever keyword parameters go (``mod.state_space(**pset)``).

    Attributes
    ----------
    model : Model
        The model the values belong to.
    si : mapping
        Name -> SI value (float, or a read-only array for a batch), every
        parameter in the model's declared order (the set itself reads the same).
    shape : tuple of int
        Broadcast shape of the batch (``()`` for one design).

    Examples
    --------
    >>> from symveh import load_model
    >>> p = ParameterSet.of(load_model("quarter_car"), {"m_s": "500 lb", "c_s": [1000.0, 2000.0]})
    >>> round(p.scalar("m_s"), 3), p.shape
    (226.796, (2,))
    """

    model: Model
    si: Mapping[str, float | np.ndarray] = field(repr=False)
    shape: tuple[int, ...]

    @classmethod
    def of(cls, model: Model, overrides: Overrides | ParameterSet | None = None) -> ParameterSet:
        """The model's defaults overridden by name, converted to SI and checked.

        Parameters
        ----------
        model : Model
        overrides : mapping or ParameterSet, optional
            Name -> number (SI), array of SI numbers (a batch), text with a
            unit (``"500 lb"``) or pint Quantity.  A ParameterSet of this
            model comes back unchanged, without a second check.

        Returns
        -------
        ParameterSet

        Raises
        ------
        SymvehError
            Unknown name, malformed value, wrong dimension, a value that is
            not finite or breaks its parameter's constraint (a negative mass),
            or array values whose shapes do not broadcast together.
        """
        if isinstance(overrides, ParameterSet):
            if overrides.model is model:
                return overrides
            overrides = overrides.si
        values: dict[str, float | np.ndarray] = dict(model.defaults)
        for name, raw in (overrides or {}).items():
            param = model.param(name)
            value = _to_si(param, raw)
            _check(param, value, raw)
            values[name] = value
        try:
            shape = np.broadcast_shapes(*(v.shape for v in values.values() if isinstance(v, np.ndarray)))
        except ValueError:
            arrays = ", ".join(f"{k} {np.shape(v)}" for k, v in values.items() if np.ndim(v))
            raise SymvehError(f"the array parameters of model {model.name!r} have shapes that do not broadcast "
                              f"together ({arrays}); give arrays of one shape, or shapes numpy can broadcast.") from None
        return cls(model, MappingProxyType(values), tuple(shape))

    def scalar(self, name: str) -> float:
        """The value of parameter ``name`` as one float (refused for a batch of several)."""
        value = self[name]
        if np.size(value) != 1:
            raise SymvehError(f"{name} has {np.size(value)} values here, where one is needed; give a single value.")
        return float(np.reshape(value, ()))

    def single(self, purpose: str) -> dict[str, float]:
        """Every value as a float, for a computation on one design (``purpose`` names it in the error)."""
        batch = [k for k, v in self.si.items() if np.size(v) != 1]
        if batch:
            raise SymvehError(f"{purpose} needs one parameter set, but {', '.join(batch)} "
                              f"{'is an array' if len(batch) == 1 else 'are arrays'}; give single values.")
        return {k: float(np.reshape(v, ())) for k, v in self.si.items()}

    @property
    def is_batch(self) -> bool:
        """True when some value is an array (the batch has a shape)."""
        return self.shape != ()

    def __getitem__(self, name: str) -> float | np.ndarray:
        try:
            return self.si[name]
        except KeyError:
            self.model.param(name)  # raises the "unknown parameter" error
            raise

    def __iter__(self) -> Iterator[str]:
        return iter(self.si)

    def __len__(self) -> int:
        return len(self.si)

    def __contains__(self, name: object) -> bool:
        return name in self.si

    __eq__ = object.__eq__  # identity, as the dataclass says: values may be arrays
    __hash__ = object.__hash__


def parameter_values(model: Model, overrides: Overrides | ParameterSet | None = None) -> dict[str, float]:
    """The model's defaults overridden by name, converted to SI and validated.

    A thin wrapper of :meth:`ParameterSet.of` returning a plain dict.

    Parameters
    ----------
    model : Model
    overrides : mapping or ParameterSet, optional
        Parameter name -> value; a string may carry a unit (``"500 lb"``),
        a number is taken in the parameter's SI unit.

    Returns
    -------
    dict
        Name -> SI value, in the model's declared order.

    Raises
    ------
    SymvehError
        Unknown name, malformed value, wrong dimension, or a value that breaks
        the parameter's constraint (a negative mass).
    """
    return dict(ParameterSet.of(model, overrides).si)


def parse_settings(model: Model, settings: Iterable[str]) -> dict[str, float]:
    """Parameter values from ``NAME=VALUE`` strings (the command line's ``--set``)."""
    overrides: dict[str, object] = {}
    for item in settings:
        name, value = split_assignment(item)
        overrides[name] = value
    return parameter_values(model, overrides)
