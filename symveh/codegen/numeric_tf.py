"""Transfer-function coefficients for large models, evaluated by numeric minor expansion.

Up to :data:`symveh.transfer_policy.EXPANDED_MAX_DOF` degrees of freedom
the generated module holds every coefficient as an expanded polynomial in the
parameters (:func:`symveh.transfer_policy.tf_policy` decides).  Beyond that the expanded numerators run to thousands of terms each (the 7-DOF full
car's denominator alone has 2638), so the module instead evaluates the same
determinants (``det Z`` and the bordered determinants of
:mod:`symveh.transfer`) numerically: the impedance entries come from the
generated M, C, K, B0, B1 and output maps, and :func:`symveh.transfer.minor_expansion`
runs on coefficient arrays.  No eigenvalues are involved.  Coefficients that
are structurally zero, found by exact evaluation at random parameter points
(:mod:`symveh.codegen.structural`), are set to exactly zero, so the numbers keep the degrees of
the symbolic polynomials rather than showing rounding residues.
"""

from __future__ import annotations

import sympy as sp

from symveh.codegen.equilibrium import CLOSED_FORM_DOC, EQUILIBRIUM_DOC
from symveh.codegen.structural import structural_masks
from symveh.linear import LinearModel
from symveh.transfer import impedance, s


def pattern(matrix: sp.Matrix) -> tuple[tuple[int, ...], ...]:
    """1 where an entry is structurally nonzero."""
    return tuple(tuple(int(matrix[i, j] != 0) for j in range(matrix.cols)) for i in range(matrix.rows))


TEMPLATE = '''

def _polymul(a, b):
    # Product of polynomials stored highest power first along the last axis.
    out = numpy.zeros(a.shape[:-1] + (a.shape[-1] + b.shape[-1] - 1,))
    for i in range(b.shape[-1]):
        out[..., i:i + a.shape[-1]] += a * b[..., i:i + 1]
    return out


def _polyadd(a, b):
    if a.shape[-1] < b.shape[-1]:
        a, b = b, a
    out = a.copy()
    out[..., a.shape[-1] - b.shape[-1]:] += b
    return out


def _determinant(rows, shape):
    # Laplace expansion memoized on used columns (symveh.transfer.minor_expansion).
    n = len(rows)
    layer = {0: None}
    for r in range(n):
        nxt = {}
        for mask, value in layer.items():
            for c in range(n):
                entry = rows[r][c]
                if mask >> c & 1 or entry is None:
                    continue
                term = entry if value is None else _polymul(value, entry)
                if bin(mask >> (c + 1)).count("1") % 2:
                    term = -term
                key = mask | 1 << c
                nxt[key] = _polyadd(nxt[key], term) if key in nxt else term
        layer = nxt
    return layer.get((1 << n) - 1, numpy.zeros(shape + (1,)))


def _fit(poly, mask):
    width = len(mask)
    out = numpy.zeros(poly.shape[:-1] + (width,))
    keep = min(width, poly.shape[-1])
    out[..., width - keep:] = poly[..., poly.shape[-1] - keep:]
    return out * numpy.asarray(mask, dtype=float)


def _impedance_rows(M, C, K):
    Z = numpy.stack([M, C, K], axis=-1)
    return [[Z[..., i, j, :] if _Z_PATTERN[i][j] else None for j in range(len(_Z_PATTERN))]
            for i in range(len(_Z_PATTERN))]


def _bordered_rows(Zrows, B0, B1, maps, k, j):
    Cq, Cv, Ca, Du, Dd = maps
    n = len(Zrows)
    r = numpy.stack([B1[..., :, j], B0[..., :, j]], axis=-1)
    c = -numpy.stack([Ca[..., k, :], Cv[..., k, :], Cq[..., k, :]], axis=-1)
    d = numpy.stack([Dd[..., k, j], Du[..., k, j]], axis=-1)
    rows = [list(Zrows[i]) + [r[..., i, :] if _R_PATTERN[i][j] else None] for i in range(n)]
    rows.append([c[..., i, :] if _C_PATTERN[k][i] else None for i in range(n)] + [d if _D_PATTERN[k][j] else None])
    return rows


def _tf_den(params):
    M, C, K = mass_matrix(**params), damping_matrix(**params), stiffness_matrix(**params)
    return _fit(_determinant(_impedance_rows(M, C, K), M.shape[:-2]), _DEN_MASK)


def _tf_pair(output, input, params):
    k, j = OUTPUTS.index(output), INPUTS.index(input)
    M, C, K = mass_matrix(**params), damping_matrix(**params), stiffness_matrix(**params)
    Zrows = _impedance_rows(M, C, K)
    rows = _bordered_rows(Zrows, input_matrix(**params), input_rate_matrix(**params), output_maps(**params), k, j)
    shape = M.shape[:-2]
    return _fit(_determinant(rows, shape), _NUM_MASK[k][j]), _fit(_determinant(Zrows, shape), _DEN_MASK)


def _tf_num(params):
    M, C, K = mass_matrix(**params), damping_matrix(**params), stiffness_matrix(**params)
    Zrows = _impedance_rows(M, C, K)
    B0, B1, maps = input_matrix(**params), input_rate_matrix(**params), output_maps(**params)
    shape = M.shape[:-2]
    out = numpy.zeros(shape + (len(OUTPUTS), len(INPUTS), len(_DEN_MASK)))
    for k in range(len(OUTPUTS)):
        for j in range(len(INPUTS)):
            out[..., k, j, :] = _fit(_determinant(_bordered_rows(Zrows, B0, B1, maps, k, j), shape), _NUM_MASK[k][j])
    return out
'''


def template(internal_states: bool) -> str:
    """The template's source; with internal states the impedance comes from the extended matrices of [q; w]."""
    if not internal_states:
        return TEMPLATE
    return (TEMPLATE
            .replace("mass_matrix(**params), damping_matrix(**params), stiffness_matrix(**params)",
                     "impedance_matrices(**params)")
            .replace("input_matrix(**params), input_rate_matrix(**params)", "*impedance_input_matrices(**params)"))


def constants(lin: LinearModel, params: list[sp.Symbol], n_out: int, n_in: int, width: int) -> tuple[list[str], tuple]:
    """The module constants the template needs (patterns and masks), as source lines."""
    Z = impedance(lin)
    x = lin.extended()
    R = x.B0 + x.B1 * s
    Cmap = x.Cq + x.Cv * s + x.Ca * s**2
    D = x.Du + x.Dd * s
    den_mask, num_mask = structural_masks(lin, params, n_out, n_in, width)
    # Leading structural zeros of det Z are not part of the polynomial.
    first = den_mask.index(1) if 1 in den_mask else len(den_mask) - 1
    den_mask = den_mask[first:]
    num_mask = tuple(tuple(m[first:] for m in row) for row in num_mask)
    return [
        f"_Z_PATTERN = {pattern(Z)!r}",
        f"_R_PATTERN = {pattern(R)!r}",
        f"_C_PATTERN = {pattern(Cmap)!r}",
        f"_D_PATTERN = {pattern(D)!r}",
        f"_DEN_MASK = {den_mask!r}",
        f"_NUM_MASK = {num_mask!r}",
    ], num_mask


def degrees(num_mask) -> tuple:
    """Symbolic numerator degrees from the masks (-inf for a zero numerator is reported as 0)."""
    out = []
    for row in num_mask:
        out.append(tuple(max(len(m) - 1 - m.index(1), 0) if 1 in m else 0 for m in row))
    return tuple(out)


def wrappers(model, signature: str, param_doc: list[str], at_equilibrium: bool = False) -> list[str]:
    """Public ``tf_den``, ``tf_num`` and ``tf_pair`` with the model's named, documented arguments.

    They take the operating point like every matrix function; with
    ``at_equilibrium`` they solve it once for all the matrices they read.
    """
    names = ", ".join(f"{p.name}={p.name}" for p in model.params)
    doc = ["    Parameters", "    ----------", *param_doc, *(EQUILIBRIUM_DOC if at_equilibrium else CLOSED_FORM_DOC)]
    signature += ", equilibrium=None"
    point = (["    params[\"equilibrium\"] = static_equilibrium(**params) if equilibrium is None else equilibrium"]
             if at_equilibrium else [])
    specs = [
        ("tf_den", "", "Denominator det(M s^2 + C s + K), highest power of s first (numeric minor expansion)",
         "den : numpy.ndarray, shape (..., denominator degree + 1)", "_tf_den(params)"),
        ("tf_num", "", "Numerators of every output/input pair, highest power first, zero-padded to the "
         "denominator's length", "num : numpy.ndarray, shape (..., outputs, inputs, denominator degree + 1)", "_tf_num(params)"),
        ("tf_pair", "output, input, ", "Numerator and denominator of one output/input pair (names as in OUTPUTS, INPUTS)",
         "(num, den) : tuple of numpy.ndarray", "_tf_pair(output, input, params)"),
    ]
    lines = []
    for name, lead, summary, returns, call in specs:
        lines += ["", "", f"def {name}({lead}*, {signature}):", f'    """{summary}.', "", *doc, "",
                  "    Returns", "    -------", f"    {returns}", '    """',
                  f"    params = dict({names})", *point, f"    return {call}"]
    return lines
