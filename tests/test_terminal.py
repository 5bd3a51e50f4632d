"""The terminal output: descending powers, lines broken between terms, honest modes, the 0-100 % rise time."""

from __future__ import annotations

import json
import random

import numpy as np
import pytest
import sympy as sp
from busy import run_cpu_bounded

from symveh import derive, load_model, numeric
from symveh import text_layout as tl
from symveh.analysis.roads import Step
from symveh.analysis.simulate import simulate_linear
from symveh.analysis.transient import transient_measures
from symveh.cli.modes import pole_text
from tests.conftest import ROOT


def _parse(lines: list[str]) -> sp.Expr:
    """Laid-out lines read back as one expression (names as plain symbols)."""
    return sp.sympify(" ".join(line.strip() for line in lines))


def _same(a: sp.Expr, b: sp.Expr) -> bool:
    """Equal at random points (by symbol name, as the text has no assumptions)."""
    names = sorted({x.name for x in a.free_symbols | b.free_symbols})
    fa = sp.lambdify([sp.Symbol(n) for n in names], a.subs({x: sp.Symbol(x.name) for x in a.free_symbols}))
    fb = sp.lambdify([sp.Symbol(n) for n in names], b.subs({x: sp.Symbol(x.name) for x in b.free_symbols}))
    for _ in range(3):
        point = [random.uniform(0.5, 2.0) for _ in names]
        va, vb = complex(fa(*point)), complex(fb(*point))
        if not np.isclose(va, vb, rtol=1e-10):
            return False
    return True


@pytest.fixture(autouse=True)
def _hundred_columns(monkeypatch):
    """Text written to a pipe is laid out for 100 columns unless $COLUMNS says otherwise: pin it."""
    monkeypatch.setenv("COLUMNS", "100")


@pytest.fixture(scope="module")
def full_car():
    return derive(load_model("full_car", ROOT))


@pytest.fixture(scope="module")
def quarter_car():
    return derive(load_model("quarter_car", ROOT))


def test_polynomial_in_descending_powers_one_power_per_line(quarter_car):
    num, den = quarter_car.transfer.get("z_r", "z_s")
    lines = tl.poly_lines(den, 60)
    powers = [int(line.rsplit("s**", 1)[1]) if "s**" in line else 1 if line.endswith("*s") else 0 for line in lines]
    assert powers == [4, 3, 2, 1, 0]                   # one power per line, highest first
    assert lines[0] == "m_s*m_u*s**4" and lines[-1] == "+ k_s*k_t"
    assert _same(_parse(lines), den.as_expr())
    short = tl.poly_lines(num, 200)
    assert len(short) == 1 and short[0].index("s**2") < short[0].index("*s +") < short[0].index("k_s*k_t")


def test_coefficients_are_factored_where_that_is_shorter():
    s, a, b, c = sp.symbols("s a b c")
    poly = sp.Poly((a**2 + 2 * a * b + b**2) * s**2 + (a + b + c) * s + a * c, s)
    coeffs = dict(tl.coefficients(poly))
    assert coeffs[2] == (a + b) ** 2                    # shorter factored
    assert coeffs[1] == a + b + c                       # irreducible: as it is
    assert tl.poly_lines(poly, 100) == ["(a + b)**2*s**2 + (a + b + c)*s + a*c"]


def test_long_equations_break_between_terms_and_read_back_equal(full_car):
    width = 90
    for eq in full_car.model.newton:
        lines = tl.equation(eq.lhs, eq.rhs, width=width, label=f"[{eq.body}]")
        assert all(len(line) <= width for line in lines), max(lines, key=len)
        assert not any(line.rstrip().endswith(">") for line in lines)
    # The nested transfer function (a deep rational expression) laid out and parsed back is the same function.
    from symveh.nested import nested_form

    G = nested_form(full_car.linear, full_car.model).transfer("r_fl", "z")
    lines = tl.layout(G, 80)
    assert len(lines) > 10 and max(len(line) for line in lines) <= 80
    assert _same(_parse(lines), G)


def test_wide_matrix_is_given_entry_by_entry(full_car):
    K = full_car.linear.K
    names = [q.name for q in full_car.model.coordinates]
    lines = tl.matrix_lines("K", K, names, names, width=100)
    assert "too wide" in lines[0]
    entries = [line for line in lines if line.startswith("  K[")]
    assert len(entries) == sum(1 for v in K if v != 0)
    assert "  K[theta, z_rl] = b*k_sr" in entries
    small = tl.matrix_lines("M", sp.Matrix([[1, 0], [0, 2]]), width=100)
    assert small == sp.pretty(sp.Matrix([[1, 0], [0, 2]]), use_unicode=False).splitlines()


def test_numeric_polynomial_text():
    assert tl.number_poly_lines([1.0, 4.0, 400.0], 80) == ["1*s**2 + 4*s + 400"]
    assert tl.number_poly_lines([-2.5, -0.0, 3.0], 80) == ["-2.5*s**2 + 3"]
    lines = tl.number_poly_lines([1.23456789e10] * 9, 60)
    assert len(lines) > 1 and all(len(line) <= 60 for line in lines) and lines[1].startswith("+ ")


def test_show_says_as_written_or_rearranged_and_has_no_continuation_marks(cli):
    status, out, _ = cli("show", "full_car")
    assert status == 0
    assert "as written in the model" in out and "rearranged by the derivation" in out
    assert not any(line.rstrip().endswith(">") or line.lstrip().startswith("> ") for line in out.splitlines())
    assert "K[z, theta] = 2*a*k_sf - 2*b*k_sr" in out        # the 7x7 stiffness matrix, entry by entry
    status, out, _ = cli("show", "quarter_car")
    assert "det Z(s) = m_s*m_u*s**4\n" in out                 # characteristic polynomial, descending
    # The rearranged Lagrange equations read like a textbook: m z'' first, the road terms last.
    assert "[z_s] m_s*z_s'' + c_s*z_s' - c_s*z_u' + k_s*z_s - k_s*z_u = 0" in out
    z_u = out[out.index("[z_u] m_u*z_u''"):]
    assert z_u.index("c_t*z_u'") < z_u.index("k_t*z_u") < z_u.index("c_t*z_r'") < z_u.index("k_t*z_r = 0")


def test_tf_text_descending_and_formats(cli):
    status, out, _ = cli("tf", "quarter_car", "--input", "z_r", "--output", "z_s")
    assert status == 0
    assert "D(s) = m_s*m_u*s**4" in out and "+ k_s*k_t" in out and ">" not in out
    assert "N(s) = c_s*c_t*s**2 + (c_s*k_t + c_t*k_s)*s + k_s*k_t" in out
    status, tex, _ = cli("tf", "quarter_car", "--input", "z_r", "--output", "z_s", "--format", "latex")
    assert status == 0 and r"\begin{align*}" in tex and r"\Delta(s) &= m_{s} m_{u} s^{4}" in tex
    status, md, _ = cli("tf", "quarter_car", "--input", "z_r", "--output", "z_s", "--format", "markdown")
    assert status == 0 and md.count("$$") >= 8 and r"\frac{z_{s}}{z_{r}}" in md
    status, js, _ = cli("tf", "quarter_car", "--input", "z_r", "--output", "z_s", "--format", "latex", "--json")
    assert set(json.loads(js)) >= {"num", "den", "num_symbolic", "den_symbolic", "parameters"}


def test_mode_shapes_have_no_rounding_noise_and_no_negative_zero(cli):
    result = numeric.modes(load_model("full_car", ROOT))
    shapes = result.mode_shapes
    nonzero = np.abs(shapes[shapes != 0])
    assert nonzero.min() > 1e-6                              # rounding (1e-18 .. 1e-15) is now exactly 0
    assert not np.any(np.signbit(shapes[shapes == 0]))       # and never -0
    # The roll mode of a symmetric car moves no heave and no pitch: exactly 0, printed as 0.
    roll = int(np.argmax(np.abs(shapes[:, 2])))
    assert shapes[roll, 0] == 0 and shapes[roll, 1] == 0
    status, out, _ = cli("modes", "full_car")
    assert status == 0 and "e-1" not in out and "-0," not in out and "-0]" not in out


def test_modes_marks_free_unstable_and_real_poles(cli):
    """The bicycle at speed: two free poles (lateral position and heading), one real unstable, one real stable."""
    result = numeric.modes(load_model("bicycle", ROOT))
    kinds, unstable = result.pole_kinds()
    lam = np.linalg.eigvals(numeric.state_space_matrices(load_model("bicycle", ROOT))[0])
    tol = 1e-9 * np.max(np.abs(lam))
    assert kinds.count("free") == int(np.sum(np.abs(lam) <= tol)) == 2
    assert sum(unstable) == int(np.sum(lam.real > tol)) == 1
    status, out, _ = cli("modes", "bicycle")
    assert status == 0
    assert "UNSTABLE: grows as e^(" in out and out.count("free: 0 rad/s") == 2
    assert "zeta       -1" not in out and "rad/s   zeta" not in out       # no zeta for a pole that does not oscillate
    assert "free: no restoring stiffness" in out                          # the 0 rad/s undamped mode says why
    status, js, _ = cli("modes", "bicycle", "--json")
    data = json.loads(js)
    assert data["pole_kind"].count("free") == 2 and sum(data["pole_unstable"]) == 1
    status, out, _ = cli("modes", "smd", "--set", "c=100")       # overdamped: two real poles, no oscillation
    assert out.count("real: non-oscillatory") == 2
    status, out, _ = cli("modes", "smd", "--set", "c=0")         # undamped: +-20j, zeta 0, no decay
    assert out.count("undamped: oscillates without decay") == 2 and "-0 " not in out


def test_an_unstable_oscillatory_pole_says_it_grows():
    line = pole_text(complex(0.5, 10.0), abs(complex(0.5, 10.0)), -0.5 / abs(complex(0.5, 10.0)), "oscillatory",
                     True, 10.0)
    assert "UNSTABLE" in line and "e^(0.5 t)" in line


def test_modes_formats(cli):
    status, md, _ = cli("modes", "quarter_car", "--format", "markdown")
    assert status == 0 and "| omega_n [rad/s] |" in md and "$z_{s}$" in md and "real, non-oscillatory" in md
    status, tex, _ = cli("modes", "quarter_car", "--format", "latex")
    assert status == 0 and r"\begin{tabular}" in tex and "16.9921" in tex


@pytest.mark.parametrize("c", [4.0, 12.0, 20.0])   # zeta 0.1, 0.3, 0.5 with k = 400, m = 1
def test_rise_time_0_100_against_the_closed_form(c):
    model = load_model("smd", ROOT)
    dt = 1e-4
    r = simulate_linear(model, Step(height=1.0), t_end=3.0, dt=dt, params={"c": c}, outputs=["x"])
    m = transient_measures(r.t, r.output("x"), final_value=1 / 400)
    wn = np.sqrt(400.0 / 1.0)
    zeta = c / (2 * np.sqrt(400.0 * 1.0))
    expected = (np.pi - np.arctan(np.sqrt(1 - zeta**2) / zeta)) / (wn * np.sqrt(1 - zeta**2))
    assert m.rise_time_0_100 == pytest.approx(expected, abs=1e-6)   # interpolated between samples
    assert m.rise_time_0_100 > m.rise_time                             # 0-100 % is longer than 10-90 %
    assert m.to_json()["rise_time_0_100"] == pytest.approx(expected, abs=1e-6)


def test_rise_time_0_100_is_undefined_without_overshoot():
    t = np.linspace(0, 10, 10001)
    m = transient_measures(t, 1 - np.exp(-t), final_value=1.0)
    assert np.isnan(m.rise_time_0_100) and "0-100 %" in m.note
    assert m.to_json()["rise_time_0_100"] is None


def test_simulate_reports_rise_time_0_100(cli):
    status, out, _ = cli("simulate", "smd", "--road", "step:1", "--t-end", "2", "--output", "x", "--json")
    tr = json.loads(out)["outputs"]["x"]["transient"]
    zeta, wn = 0.1, 20.0
    expected = (np.pi - np.arctan(np.sqrt(1 - zeta**2) / zeta)) / (wn * np.sqrt(1 - zeta**2))
    assert tr["rise_time_0_100"] == pytest.approx(expected, abs=1e-5)


def test_tf_and_modes_latex_compile_without_overfull_boxes(cli, tmp_path):
    import re
    import shutil

    if shutil.which("pdflatex") is None:
        pytest.skip("pdflatex is not installed: the LaTeX of tf and modes is checked structurally only")
    parts = []
    for args in (("tf", "quarter_car", "--input", "z_r", "--output", "z_s"),
                 ("tf", "half_car", "--input", "y_f", "--output", "z"),
                 ("modes", "full_car"), ("modes", "bicycle")):
        status, out, _ = cli(*args, "--format", "latex")
        assert status == 0
        parts.append(out)
    from symveh.cli.tf import _tex_numbers

    rows = _tex_numbers(r"\Delta(s)", [1.80597148344e16 * 10.0**k for k in range(15)])   # degree 14, 12 digits
    assert len(rows) > 3
    parts.append("\\begin{align*}" + " \\\\\n".join(rows) + "\\end{align*}")
    (tmp_path / "t.tex").write_text("\\documentclass{article}\\usepackage{amsmath}\\begin{document}\n"
                                    + "\n".join(parts) + "\n\\end{document}\n")
    proc = run_cpu_bounded(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "t.tex"], cwd=tmp_path,
                           capture_output=True, text=True, cpu_seconds=120)  # CPU seconds: load cannot run them out
    log = (tmp_path / "t.log").read_text(errors="replace")
    assert proc.returncode == 0, log[-2000:]
    widths = [float(w) for w in re.findall(r"Overfull \\hbox \(([0-9.]+)pt too wide\)", log)]
    assert all(w < 5 for w in widths), widths


def _plain(expr: sp.Expr) -> sp.Expr:
    """Time derivatives and functions of time as plain symbols (``z_s''`` -> ``z_s__dd``), so text can be parsed."""
    derivs = sorted(expr.atoms(sp.Derivative), key=lambda d: -sum(n for _, n in d.variable_count))
    expr = expr.subs({d: sp.Symbol(f"{d.expr.func.__name__}__{sum(n for _, n in d.variable_count)}") for d in derivs})
    expr = expr.subs({f: sp.Symbol(f.func.__name__) for f in expr.atoms(sp.core.function.AppliedUndef)})
    return expr.subs({x: sp.Symbol(x.name) for x in expr.free_symbols})   # parsed text has no assumptions


@pytest.mark.parametrize("name", ["quarter_car", "full_car", "full_car_nl"])
def test_every_equation_laid_out_narrow_reads_back_the_same(name):
    """Broken at 60 columns, each right side and Lagrange equation, joined again, is the same expression.

    full_car_nl brings functions (one-sided powers), Piecewise dampers and relations; only its Newton
    side is read back (its expanded Lagrange equations are large and add no new kind of term).
    """
    from symveh.laws import __dict__ as laws

    model = load_model(name, ROOT)
    names = {k: v for k, v in laws.items() if isinstance(v, type) and issubclass(v, sp.Function)}
    newton = [eq.rhs for eq in model.newton]
    residuals = [] if name == "full_car_nl" else list(derive(model).lagrange.residuals)
    for expr in (newton[:1] if name == "full_car_nl" else newton) + residuals + [model.potential]:
        plain = _plain(expr)
        back = sp.sympify(" ".join(line.strip() for line in tl.layout(plain, 60)), locals=names)
        assert back == plain
    for r in residuals:   # reordered terms (highest derivative first) are still the same sum
        lines = tl.zero_equation("", _plain(r), width=60)
        joined = " ".join(line.strip() for line in lines).removesuffix(" = 0")
        assert sp.sympify(joined) == _plain(r)
