"""``symveh report``: the derivation as LaTeX (compiled when pdflatex exists), Markdown and HTML.

The HTML page is also opened in a real browser by ``test_report_browser.py``.
"""

from __future__ import annotations

import base64
import dataclasses
import functools
import re
import shutil
import sys
from html.parser import HTMLParser

import pytest
import sympy as sp
from busy import run_cpu_bounded
from conftest import MODEL_NAMES, ROOT

from symveh import SymvehError, load_model
from symveh.checks import run_checks
from symveh.derivation import derive
from symveh.display import show_latex
from symveh.report import build, render_html, render_latex, render_markdown, report
from symveh.report_breaks import LINE_WIDTH, aligned, poly_rows, rows, width
from symveh.report_figures import main_pair
from symveh.typeset import tex_name, tex_unit

# With tests/test_report_browser.py on one worker (-n auto --dist loadgroup): the pages are built once.
pytestmark = pytest.mark.xdist_group("report")

QC = load_model("quarter_car", ROOT)
SECTIONS = ["Parameters", "Signals", "Free-body forces", "Newton equations", "Lagrange equations", "Agreement",
            "Linear model", "State space", "Transfer functions", "Modes", "Checks"]


@pytest.fixture(scope="module")
def blocks():
    return build(derive(QC))


@functools.cache
def model_blocks(name: str) -> tuple:
    """The report blocks of a built-in model without checks and modes (shared by the tests of every format)."""
    return tuple(build(derive(load_model(name, ROOT)), checks=False, modes=False))


@functools.cache
def model_page(name: str) -> str:
    """The HTML page of :func:`model_blocks` (shared with the browser test)."""
    return render_html(list(model_blocks(name)), name)


def _strip_escapes(tex: str) -> str:
    return re.sub(r"\\[{}$%&#_]", "", tex)


def latex_structure_problems(tex: str) -> list[str]:
    """Balanced braces, matched environments, \\left/\\right pairs and $ pairs, outside verbatim."""
    problems = []
    body = re.sub(r"\\begin\{verbatim\}.*?\\end\{verbatim\}", "", tex, flags=re.S)
    clean = _strip_escapes(body)
    depth = 0
    for ch in clean:
        depth += {"{": 1, "}": -1}.get(ch, 0)
        if depth < 0:
            problems.append("a } closes nothing")
            break
    if depth > 0:
        problems.append(f"{depth} unclosed {{")
    stack = []
    for kind, env in re.findall(r"\\(begin|end)\{([^}]*)\}", clean):
        if kind == "begin":
            stack.append(env)
        elif not stack or stack.pop() != env:
            problems.append(f"\\end{{{env}}} does not close the open environment")
    problems += [f"\\begin{{{env}}} never closed" for env in stack]
    if len(re.findall(r"\\left\b", clean)) != len(re.findall(r"\\right\b", clean)):
        problems.append("\\left and \\right do not pair up")
    for n, line in enumerate(clean.splitlines(), 1):
        if line.count("$") % 2:
            problems.append(f"line {n} has an odd number of $")
    return problems


def test_sections_come_in_order_in_every_format(blocks):
    headings = [b.text for b in blocks if b.kind == "heading"][1:]
    assert headings == SECTIONS
    md = render_markdown(blocks)
    positions = [md.index(f"## {s}\n") for s in SECTIONS]
    assert positions == sorted(positions)


def test_markdown_has_units_dotted_equations_modes_and_every_check(blocks):
    md = render_markdown(blocks)
    # Units typeset as units, spelled out here: kg, N/m and N s/m with a thin space.
    for p in QC.params:
        expected = {"kg": r"\mathrm{kg}", "N/m": r"\mathrm{N/m}", "N*s/m": r"\mathrm{N\,s/m}"}[p.unit]
        assert f"| ${expected}$ | {p.constraint} | {p.description} |" in md
    assert r"m_{s} \ddot{z}_{s} = c_{s} \left(- \dot{z}_{s} + \dot{z}_{u}\right)" in md  # Newton, dotted
    assert r"\frac{\partial V}{\partial z_{u}}" in md  # a Lagrange step
    assert md.count("$$") % 2 == 0
    outcomes = run_checks(QC)
    for o in outcomes:
        assert f"| {o.name} | {'PASS' if o.passed else 'FAIL'} |" in md
    assert f"{len(outcomes)} of {len(outcomes)} checks pass." in md
    modes = next(b for b in blocks if b.kind == "table" and b.header[0].startswith("omega_n"))
    wn = [float(row[0]) for row in modes.rows]
    assert wn == pytest.approx([16.99, 138.04], rel=1e-3)  # REFERENCE R4, coupled undamped modes


def test_latex_is_structurally_sound(blocks):
    tex = render_latex(blocks)
    assert tex.startswith(r"\documentclass") and tex.rstrip().endswith(r"\end{document}")
    assert latex_structure_problems(tex) == []


def test_the_structure_checker_catches_broken_latex():
    assert latex_structure_problems(r"\begin{equation*} \left( x \end{equation*}")
    assert latex_structure_problems(r"\begin{a}{x}\end{b}")
    assert latex_structure_problems("{ $x")


_UPRIGHT = re.compile(r"\\(?:mathrm|text|operatorname|begin|end)\{(?:[^{}\\]|\\.|\{[^{}]*\})*\}")


def math_segments(tex: str) -> list[str]:
    """Every formula of a LaTeX document: display environments and ``$...$`` (verbatim left out)."""
    body = re.sub(r"\\begin\{verbatim\}.*?\\end\{verbatim\}", "", tex, flags=re.S)
    display = re.compile(r"\\begin\{(equation\*|align\*)\}(.*?)\\end\{\1\}", re.S)
    segments = [m.group(2) for m in display.finditer(body)]
    for line in display.sub("", body).replace(r"\$", "").splitlines():
        segments += line.split("$")[1::2]
    return segments


def italic_words(formula: str) -> list[str]:
    """Runs of two or more letters that LaTeX would set as a product of italic letters."""
    bare = _UPRIGHT.sub(" ", re.sub(r"\\begin\{array\}\{[lcr]*\}", " ", formula))
    return re.findall(r"[A-Za-z]{2,}", re.sub(r"\\[A-Za-z]+", " ", bare))


def typesetting_problems(tex: str) -> list[str]:
    """Multi-letter names set as products, and units or products written with * or **."""
    problems = []
    for formula in math_segments(tex):
        problems += [f"{w!r} is set as a product of letters in {formula[:60]!r}" for w in italic_words(formula)]
        if "*" in formula:
            problems.append(f"a * in {formula[:60]!r}")
    return problems


def test_the_typesetting_checker_catches_products_and_stars():
    assert italic_words(r"track \frac{k_{sf}}{2}") == ["track", "sf"]
    assert len(typesetting_problems(r"$track \frac{k_{sf}}{2}$")) == 2
    problems = typesetting_problems(r"\begin{equation*} x = 1 \mathrm{N*s/m} \end{equation*}")
    assert len(problems) == 1 and problems[0].startswith("a * in")
    assert typesetting_problems(r"$\mathrm{track} k_{\mathrm{sf}} \dot{\theta} \mathrm{kg\,m^{2}}$") == []
    assert math_segments("a $x$ b $y$\n\\begin{verbatim}$z$\\end{verbatim}") == ["x", "y"]


def test_names_and_units_are_typeset_as_names_and_units():
    assert [tex_name(n) for n in ("track", "k_sf", "I_pitch", "m_s", "theta", "M1", "body_acceleration")] == [
        r"\mathrm{track}", r"k_{\mathrm{sf}}", r"I_{\mathrm{pitch}}", "m_{s}", r"\theta", "M_{1}",
        r"\mathrm{body\_acceleration}"]
    assert [tex_unit(u) for u in ("N*s/m", "m/s**2", "kg*m**2", "N/rad", "1", "")] == [
        r"\mathrm{N\,s/m}", r"\mathrm{m/s^{2}}", r"\mathrm{kg\,m^{2}}", r"\mathrm{N/rad}", "1", "1"]


def test_a_long_polynomial_keeps_every_term_one_power_per_line():
    a = sp.symbols("a0:30")
    coefficients = [(3, sp.Add(*a)), (2, -sp.Symbol("b") * sp.Symbol("c")), (0, sp.Integer(7))]
    lines = poly_rows(r"\Delta(s)", coefficients)
    assert lines[0].startswith(r"\Delta(s) &= s^{3} \bigl(a_{0} + a_{1}")
    assert all(width(line) <= LINE_WIDTH for line in lines)
    body = " ".join(lines)
    assert [int(k) for k in re.findall(r"s\^\{(\d+)\}", body)] == [3, 2]  # descending
    assert all(body.count(f"a_{{{i}}}") == 1 for i in range(30))  # every term, once
    assert lines[-2:] == [r"&\quad - b c s^{2}", r"&\quad + 7"]
    # A short one stays on one line; a single row is a plain equation.
    assert aligned(poly_rows("D", [(2, sp.Symbol("m")), (0, sp.Symbol("k"))])) == "D = m s^{2} + k"


def test_a_long_sum_breaks_between_terms_and_opens_a_long_product():
    x = sp.symbols("x0:40")
    long_sum = sp.Add(*x)
    broken = rows("F", sp.Symbol("k") * long_sum + sp.Symbol("y"))
    assert broken[0].startswith(r"F &= k \bigl(x_{0}") and len(broken) > 2
    assert all(width(line) <= LINE_WIDTH for line in broken)
    assert sum(" ".join(broken).count(f"x_{{{i}}}") for i in range(40)) == 40
    assert rows("F", sp.Symbol("y") + 1) == ["F &= y + 1"]


def _rows_of(formula: str) -> list[str]:
    return [r for r in re.split(r"\\\\", formula) if r.strip()]


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_every_model_renders_sound_latex_with_names_and_units_typeset(name):
    model = load_model(name, ROOT)
    tex = render_latex(list(model_blocks(name)))
    assert latex_structure_problems(tex) == []
    assert typesetting_problems(tex) == []
    # Every parameter's unit appears in its upright form, never in pint's syntax.
    assert "**" not in re.sub(r"\\begin\{verbatim\}.*?\\end\{verbatim\}", "", tex, flags=re.S)
    for p in model.params:
        assert f"& ${tex_unit(p.unit)}$ &" in tex and "*" not in tex_unit(p.unit)
    shown = show_latex(derive(model))
    assert latex_structure_problems(shown) == [] and typesetting_problems(shown) == []
    # Every row of every formula fits the page by the width estimate: long sums and polynomials
    # broken, wide matrices in column blocks or entry by entry, nested transfer functions named.
    wide = [r for f in math_segments(tex) for r in _rows_of(f) if width(r) > LINE_WIDTH + 3]
    assert wide == []


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_every_model_renders_html_with_mathml_and_no_tex_left(name):
    page = model_page(name)
    checker = _Nesting()
    checker.feed(page)
    checker.close()
    assert checker.errors == [] and checker.stack == []
    text = "".join(checker.data)
    assert page.count("<math") >= 20
    assert not re.search(r"\\[A-Za-z]+|\\[\[(]|\$\$", text), "LaTeX left unconverted in the page text"
    assert not re.search(r"""(?:src|href)=["']?(?:https?:)?//""", page), "the page loads something from outside"


def test_large_models_report_nested_transfer_functions():
    tex = report(load_model("full_car", ROOT), "markdown", checks=False, modes=False, transfer=True)
    assert "nested form" in tex and r"\det Z = \prod_j Z_{j j}" in tex
    assert r"\frac{z}{r_{\mathrm{fl}}}(s)" in tex and "--nested" in tex


#: The widest overfull box a printed report may have, in points (a few: invisible in print).
OVERFULL_PT = 3.0


def _pdflatex_overfull(tex: str, folder) -> list[float]:
    """Compile ``tex`` twice (longtable settles its column widths on the second run); the overfull boxes in pt."""
    (folder / "r.tex").write_text(tex)
    for _ in range(2):
        proc = run_cpu_bounded(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "r.tex"], cwd=folder,
                               capture_output=True, text=True, cpu_seconds=120)  # CPU, not the clock
        assert proc.returncode == 0, proc.stdout[-3000:]
    assert (folder / "r.pdf").stat().st_size > 10_000
    log = (folder / "r.log").read_text(errors="replace")
    return [float(x) for x in re.findall(r"Overfull \\hbox \(([\d.]+)pt too wide\)", log)]


@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex is not installed (texlive-latex-base)")
@pytest.mark.parametrize("name", MODEL_NAMES)
def test_every_report_prints_with_no_term_off_the_page(name, tmp_path):
    boxes = _pdflatex_overfull(render_latex(list(model_blocks(name))), tmp_path)
    assert [b for b in boxes if b > OVERFULL_PT] == []


@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex is not installed (texlive-latex-base)")
def test_a_whole_report_with_checks_and_modes_prints_within_the_page(tmp_path):
    # The checks table has the longest cells of any table.
    boxes = _pdflatex_overfull(report(load_model("quarter_bus", ROOT), "latex"), tmp_path)
    assert [b for b in boxes if b > OVERFULL_PT] == []


class _Nesting(HTMLParser):
    VOID = {"meta", "br", "img", "hr", "link", "input"}

    def __init__(self):
        super().__init__()
        self.stack, self.errors, self.data = [], [], []

    def handle_starttag(self, tag, attrs):
        if tag not in self.VOID:
            self.stack.append(tag)

    def handle_endtag(self, tag):
        if not self.stack or self.stack.pop() != tag:
            self.errors.append(f"</{tag}> closes the wrong element")

    def handle_data(self, data):
        self.data.append(data)


@pytest.fixture(scope="module")
def qc_page():
    return render_html(build(derive(QC), checks=False, figures=True), "quarter car")


def test_html_is_one_self_contained_page_with_mathml_and_figures(qc_page):
    checker = _Nesting()
    checker.feed(qc_page)
    checker.close()
    assert checker.errors == [] and checker.stack == []
    assert "<script" not in qc_page and "MathJax" not in qc_page
    # Newton's equation of the body as presentation MathML: m_s, then z_s with two dots over it.
    assert '<msub><mi>m</mi><mrow><mi>s</mi></mrow></msub>' in qc_page
    assert '<mover><mrow><mi>z</mi></mrow><mo>&#x000A8;</mo></mover>' in qc_page
    # A matrix is a MathML table: M = diag(m_s, m_u) has 2 rows.
    assert qc_page.count("<mtable") >= 5 and "<mtd><mn>0</mn></mtd>" in qc_page
    # Units upright: N s/m as three upright letters.
    assert '<mi mathvariant="normal">N</mi><mspace width="0.167em" /><mi mathvariant="normal">s</mi>' in qc_page
    images = re.findall(r'src="data:image/png;base64,([A-Za-z0-9+/=]+)"', qc_page)
    assert len(images) == 3 and all(base64.b64decode(i)[:8] == b"\x89PNG\r\n\x1a\n" for i in images)
    assert "Bode plot of body_acceleration, travel, tyre_deflection over z_r" in qc_page


def test_the_main_pairs_come_from_the_roles():
    assert main_pair(QC) == ("z_r", ["body_acceleration", "travel", "tyre_deflection"])
    assert main_pair(load_model("smd", ROOT)) == ("F", ["x", "velocity", "acceleration"])
    u, outputs = main_pair(load_model("full_car", ROOT))
    assert u == "r_fl" and len(outputs) == 3


def test_without_matplotlib_the_report_says_figures_were_left_out(monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    blocks = build(derive(load_model("smd", ROOT)), checks=False, modes=False, transfer=False, figures=True)
    assert not [b for b in blocks if b.kind == "figure"]
    assert any("Figures were left out: matplotlib is not installed" in b.text for b in blocks)


def test_cli_writes_a_file_and_refuses_a_bad_format(cli, tmp_path):
    out_file = tmp_path / "smd.tex"
    status, out, _ = cli("report", "smd", "--format", "latex", "--output", str(out_file), "--no-checks")
    assert status == 0 and out_file.read_text().startswith(r"\documentclass")
    status, out, _ = cli("report", "smd", "--format", "html", "--no-modes", "--no-checks")
    assert status == 0 and out.startswith("<!DOCTYPE html>") and "Modes" not in out
    status, _, err = cli("report", "smd", "--format", "pdf")
    assert status == 2 and "invalid choice" in err
    with pytest.raises(SymvehError, match="format"):
        report(QC, "rtf")


def test_a_model_without_outputs_gets_no_figures_and_a_clear_reason():
    from symveh.report_figures import report_figures

    bare = dataclasses.replace(load_model("smd", ROOT), outputs=())  # a copy: load_model's model is shared
    with pytest.raises(SymvehError, match="no input or no output to plot"):
        report_figures(bare)
