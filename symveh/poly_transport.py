"""Polynomials sent between processes as plain integers, not as pickled sympy objects.

A budgeted worker (:func:`symveh.cpu_budget.run_bounded`) sends its result back
pickled.  A pickled ``Poly`` over a ring of parameters is rebuilt from sympy
expressions: measured on the 6-DOF cab-on-frame truck's denominator (2,500-term
coefficients), ``pickle.loads`` took 70 s of CPU where building the polynomial had
taken 1.6 s.  Its coefficients as dictionaries of exponent tuples and integers
(or fractions) load in 10 ms and rebuild the same ``Poly`` exactly.
"""

from __future__ import annotations

from typing import Any

import sympy as sp


def pack_poly(poly: Any) -> Any:
    """``poly`` as plain data when it is a ``Poly`` over ``ZZ[...]`` or ``QQ[...]``; anything else unchanged.

    Parameters
    ----------
    poly : object
        Usually a ``sympy.Poly`` whose domain is a polynomial ring over the integers or rationals.

    Returns
    -------
    object
        A tuple ``("poly", gens, ground, symbols, terms)`` that :func:`unpack_poly` turns back into the same
        ``Poly``, or ``poly`` itself when it is not of that kind.
    """
    if not isinstance(poly, sp.Poly) or not getattr(poly.domain, "is_PolynomialRing", False):
        return poly
    ground = poly.domain.domain
    if ground not in (sp.ZZ, sp.QQ):
        return poly
    terms = {monom: {m: (int(c.numerator), int(c.denominator)) if ground == sp.QQ else int(c)
                     for m, c in element.items()}
             for monom, element in poly.rep.to_dict().items()}
    return ("poly", poly.gens, "QQ" if ground == sp.QQ else "ZZ", poly.domain.symbols, terms)


def unpack_poly(data: Any) -> Any:
    """The ``Poly`` that :func:`pack_poly` packed (anything that is not packed data is returned unchanged)."""
    if not (isinstance(data, tuple) and len(data) == 5 and data[0] == "poly"):
        return data
    _, gens, ground_name, symbols, terms = data
    ground = sp.QQ if ground_name == "QQ" else sp.ZZ
    domain = ground[symbols]
    ring = domain.ring

    def coefficient(value):
        return ground(*value) if ground_name == "QQ" else ground(value)

    return sp.Poly.from_dict({monom: ring.from_dict({m: coefficient(c) for m, c in element.items()})
                              for monom, element in terms.items()}, *gens, domain=domain)
