"""LaTeX for symbols and units, typeset as names and units rather than products.

sympy prints a symbol ``track`` as ``track``, which LaTeX sets as the product
t r a c k; :class:`NamePrinter` (the dotted-derivative printer of
:mod:`sympy.physics.vector` with one change) sets every multi-letter part of a
name upright: ``track`` -> ``\\mathrm{track}``, ``k_sf`` -> ``k_{\\mathrm{sf}}``,
``I_pitch`` -> ``I_{\\mathrm{pitch}}``, while ``m_s`` stays ``m_{s}`` and Greek
names stay Greek (``theta`` -> ``\\theta``).  :func:`tex_unit` typesets a pint
unit string: ``N*s/m`` -> ``\\mathrm{N\\,s/m}``, ``m/s**2`` -> ``\\mathrm{m/s^{2}}``.
"""

from __future__ import annotations

import functools
import re

import sympy as sp
from sympy.physics.vector.printing import VectorLatexPrinter
from sympy.printing.latex import accepted_latex_functions, translate


def _part(text: str) -> str:
    """One part of a name: Greek or a decorated letter as sympy has it, a longer word upright."""
    tex = translate(text)
    # sin, cos, ... stay bare: sympy's printer makes them \sin, \cos afterwards.
    if tex == text and len(text) > 1 and not text.isdigit() and text not in accepted_latex_functions:
        return rf"\mathrm{{{text}}}"
    return tex


class NamePrinter(VectorLatexPrinter):
    """Dotted time derivatives (``\\ddot{z}_{s}``) and multi-letter names upright."""

    def _split_super_sub(self, name: str) -> tuple[str, list[str], list[str]]:
        if name is None or "{" in name:
            return name, [], []
        base, supers, subs = sp.printing.conventions.split_super_sub(name)
        return _part(base), [_part(p) for p in supers], [_part(p) for p in subs]


_PRINTER = NamePrinter()


def tex(expr: sp.Basic) -> str:
    """``expr`` as LaTeX, dotted derivatives, names upright (:class:`NamePrinter`).

    Examples
    --------
    >>> tex(sp.Symbol("track") * sp.Symbol("k_sf") / sp.Symbol("m_s"))
    '\\\\frac{k_{\\\\mathrm{sf}} \\\\mathrm{track}}{m_{s}}'
    """
    try:
        return _tex(expr)
    except TypeError:  # unhashable: a mutable matrix
        return _PRINTER.doprint(expr)


@functools.lru_cache(maxsize=1 << 14)
def _tex(expr: sp.Basic) -> str:
    # A report breaks and measures the same terms many times; printing dominates its time.
    return _PRINTER.doprint(expr)


def tex_name(name: str) -> str:
    """A name as LaTeX: a symbol's form (``z_s`` -> ``z_{s}``), or a word upright as a whole.

    A signal named by a word (``travel``, ``body_acceleration``) is set as one
    upright word with its underscores, not as a symbol with a subscript.
    """
    base = sp.printing.conventions.split_super_sub(name)[0]
    if len(base) > 1 and translate(base) == base:
        return r"\mathrm{" + name.replace("_", r"\_") + "}"
    return tex(sp.Symbol(name))


def tex_unit(unit: str) -> str:
    """A unit string as an upright LaTeX unit.

    Parameters
    ----------
    unit : str
        pint's syntax: ``*`` between factors, ``/`` for division, ``**`` for
        powers (``kg*m**2``, ``N*s/m``, ``m/s**2``); empty or ``1`` for none.

    Returns
    -------
    str
        ``\\mathrm{...}`` with thin spaces between factors and braced exponents
        (``\\mathrm{kg\\,m^{2}}``), or ``1`` for a dimensionless quantity.
    """
    text = unit.strip()
    if text in ("", "1", "dimensionless"):
        return "1"
    text = re.sub(r"\s*\*\*\s*\(?(-?[0-9.]+)\)?", r"^{\1}", text)
    text = re.sub(r"\s*\*\s*|\s+", r"\\,", text)
    text = text.replace("%", r"\%")
    return rf"\mathrm{{{text}}}"


_TEX_SPECIAL = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_",
                "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}"}


def escape_tex(text: str) -> str:
    """Plain text made safe for LaTeX's text mode (``_`` -> ``\\_``, ``%`` -> ``\\%``, ...)."""
    return "".join(_TEX_SPECIAL.get(ch, ch) for ch in text)
