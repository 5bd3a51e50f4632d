"""The HTML report in a real browser, offline: headless Chromium lays out its MathML and draws it.

Chromium loads the page from a file URL with its background networking off
and every request sent to a dead proxy, so anything the page tried to fetch
would fail.  ``.ci/run`` installs Chromium (Debian's package) where apt-get
exists; elsewhere these tests skip and say why.
"""

from __future__ import annotations

import shutil
import subprocess
from html.parser import HTMLParser

import pytest
from busy import run_cpu_bounded
from conftest import MODEL_NAMES, ROOT
from test_report import model_page

from symveh import load_model
from symveh.report import report

CHROMIUM = next((p for p in map(shutil.which, ("chromium", "chromium-browser", "google-chrome")) if p), None)
pytestmark = [pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed (apt-get install chromium)"),
              pytest.mark.xdist_group("report")]  # with test_report.py: one worker builds each page once

#: Marks every fraction whose numerator the browser laid out above its
#: denominator: MathML a browser cannot lay out stays on one line.
LAYOUT_PROBE = """<script>
let stacked = 0;
for (const f of document.querySelectorAll("mfrac")) {
  const [num, den] = f.children;
  if (num && den && num.getBoundingClientRect().bottom <= den.getBoundingClientRect().top + 1) stacked++;
}
document.body.setAttribute("data-fractions", document.querySelectorAll("mfrac").length);
document.body.setAttribute("data-stacked", stacked);
</script>"""


def _chromium(url: str, *args: str, tmp) -> subprocess.CompletedProcess:
    profile = tmp / "profile"
    profile.mkdir(exist_ok=True)
    command = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
               "--disable-component-update", "--disable-sync", "--no-first-run", f"--user-data-dir={profile}",
               "--proxy-server=127.0.0.1:9", "--window-size=1200,2400", *args, url]
    # CPU seconds of each Chromium process (RLIMIT_CPU), and a wall backstop that leaves out the waits for a core.
    proc = run_cpu_bounded(command, 180, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc


class _Text(HTMLParser):
    """The visible text of a page (style and script left out) and its count of elements by tag."""

    def __init__(self):
        super().__init__()
        self.hidden, self.text, self.tags = 0, [], {}

    def handle_starttag(self, tag, attrs):
        self.tags[tag] = self.tags.get(tag, 0) + 1
        self.hidden += tag in ("style", "script")

    def handle_endtag(self, tag):
        self.hidden -= tag in ("style", "script")

    def handle_data(self, data):
        if not self.hidden:
            self.text.append(data)


@pytest.fixture(scope="module", params=["quarter_car", "full_car"])
def page(request, tmp_path_factory):
    name = request.param
    tmp = tmp_path_factory.mktemp(f"browser_{name}")
    html = report(load_model(name, ROOT), "html", checks=name == "quarter_car")
    (tmp / "report.html").write_text(html)
    (tmp / "probe.html").write_text(html.replace("</body>", LAYOUT_PROBE + "</body>"))
    return name, tmp


def test_the_browser_lays_out_every_formula_offline(page):
    name, tmp = page
    dom = _chromium((tmp / "probe.html").as_uri(), "--dump-dom", tmp=tmp).stdout
    parsed = _Text()
    parsed.feed(dom)
    text = "".join(parsed.text)
    assert parsed.tags.get("math", 0) > 50 and parsed.tags.get("mtable", 0) >= 5
    for raw in (r"\(", r"\[", "$$", r"\frac", r"\begin", r"\mathrm"):
        assert raw not in text, f"raw TeX {raw!r} in the visible text of the {name} report"
    assert parsed.tags.get("img", 0) == 3  # Bode, mode shapes, time response
    fractions = int(dom.split('data-fractions="')[1].split('"')[0])
    stacked = int(dom.split('data-stacked="')[1].split('"')[0])
    assert fractions > 10 and stacked == fractions


def test_the_screenshot_shows_the_page(page):
    image = pytest.importorskip("PIL.Image")
    name, tmp = page
    shot = tmp / "report.png"
    _chromium((tmp / "report.html").as_uri(), f"--screenshot={shot}", tmp=tmp)
    assert shot.is_file()
    with image.open(shot) as png:
        assert png.size == (1200, 2400)
        colours = dict((c, n) for n, c in png.convert("RGB").getcolors(maxcolors=1 << 24))
    assert len(colours) > 16, f"the {name} screenshot is blank"
    assert 1 - colours.get((255, 255, 255), 0) / (1200 * 2400) > 0.02  # more than 2 % of it is ink


#: Per section (one model's report): its fractions, and how many the browser stacked.
SECTION_PROBE = """<script>
for (const sec of document.querySelectorAll("section[data-model]")) {
  const fr = sec.querySelectorAll("mfrac");
  let stacked = 0;
  for (const f of fr) {
    const [num, den] = f.children;
    if (num && den && num.getBoundingClientRect().bottom <= den.getBoundingClientRect().top + 1) stacked++;
  }
  sec.setAttribute("data-counts", fr.length + "/" + stacked + "/" + sec.querySelectorAll("math").length);
}
</script>"""


def test_every_other_model_is_laid_out_offline_too(tmp_path):
    # One page holding every other model's report (no figures: those are tested above), so one
    # browser start checks them all.
    others = [n for n in MODEL_NAMES if n not in ("quarter_car", "full_car")]
    pages = {n: model_page(n) for n in others}
    head = pages[others[0]].split("<body>")[0]
    bodies = "".join(f'<section data-model="{n}">' + page.split("<body>", 1)[1].rsplit("</body>", 1)[0] + "</section>"
                     for n, page in pages.items())
    (tmp_path / "all.html").write_text(head + "<body>" + bodies + SECTION_PROBE + "</body></html>")
    dom = _chromium((tmp_path / "all.html").as_uri(), "--dump-dom", tmp=tmp_path).stdout
    parsed = _Text()
    parsed.feed(dom)
    text = "".join(parsed.text)
    for raw in (r"\(", r"\[", "$$", r"\frac", r"\begin", r"\mathrm"):
        assert raw not in text, f"raw TeX {raw!r} in the visible text"
    for name in others:
        fractions, stacked, maths = map(int, dom.split(f'data-model="{name}"')[1].split('data-counts="')[1]
                                        .split('"')[0].split("/"))
        assert maths >= 20 and stacked == fractions, (name, fractions, stacked, maths)
