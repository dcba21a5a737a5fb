"""Headless-browser screenshots of the built report (slow; needs Debian's chromium).

The pages must render their tables, figures and MathML equations without any
network access. Skipped, with the reason, where no chromium is installed
(`.ci/run` installs it).
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

pytestmark = pytest.mark.slow

# Debian's chromium (.ci/run installs it), else the Chrome of GitHub's ubuntu runners
BROWSER = (shutil.which("chromium") or shutil.which("chromium-browser")
           or shutil.which("google-chrome"))
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--hide-scrollbars"]


def _browser(tmp_path: Path, *args: str) -> subprocess.CompletedProcess:
    if BROWSER is None:
        pytest.skip("no chromium on this machine (apt-get install chromium; .ci/run does)")
    cmd = [BROWSER, *FLAGS, f"--user-data-dir={tmp_path / 'profile'}", *args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120, check=True)


@pytest.mark.parametrize(("page", "min_span_px"),
                         [("index.html", 600), ("central_difference.html", 2000)])
def test_page_screenshot_shows_content(built, tmp_path, page, min_span_px):
    from matplotlib.image import imread

    url = (built / "results" / "report" / page).as_uri()
    shot = tmp_path / f"{page}.png"
    _browser(tmp_path, "--window-size=1200,2400", f"--screenshot={shot}", url)
    img = imread(shot)
    assert img.shape[0] >= 2000 and img.shape[1] >= 1100
    gray = img[..., :3].mean(axis=2)
    # a rendered page has text and figures: many non-white pixels, spread over the page
    ink = gray < 0.6
    assert ink.mean() > 0.01
    rows_with_ink = np.flatnonzero(ink.any(axis=1))
    assert rows_with_ink.max() - rows_with_ink.min() > min_span_px
    # kept beside the built tree for a person to look at; not in results/report, which
    # holds exactly the report's pages (other tests compare its listing and bytes)
    keep = Path(built / "screenshots" / f"screenshot_{page}.png")
    keep.parent.mkdir(exist_ok=True)
    shutil.copy(shot, keep)


def test_study_page_dom_has_math_tables_and_figures(built, tmp_path):
    url = (built / "results" / "report" / "central_difference.html").as_uri()
    dom = _browser(tmp_path, "--dump-dom", url).stdout
    assert dom.count("<math") >= 3
    assert dom.count("<table") >= 4
    assert dom.count("<img") >= 4
    assert "status-reproduced" in dom


# Measures the laid-out page and writes the result into the DOM (read by --dump-dom).
_PROBE = """<script>
window.addEventListener("load", () => {
  const vw = document.documentElement.clientWidth, bad = [];
  const where = (el) => el.tagName.toLowerCase() + (el.id ? "#" + el.id : "")
    + (el.className && typeof el.className === "string" ? "." + el.className : "");
  for (const el of document.querySelectorAll(".equation, .tablewrap, table, figure, pre, p")) {
    const r = el.getBoundingClientRect();
    if (r.left < -0.5) bad.push(`${where(el)} starts ${r.left.toFixed(1)} px left of the page`);
  }
  for (const box of document.querySelectorAll(".equation, .tablewrap")) {
    const b = box.getBoundingClientRect();
    if (b.right > vw + 0.5) bad.push(`${where(box)} ends ${(b.right - vw).toFixed(1)} px right of the page`);
    for (const child of box.children) {
      const left = child.getBoundingClientRect().left;
      if (left < b.left - 0.5) bad.push(`${where(child)} in ${where(box)} is cut off ${(b.left - left).toFixed(1)} px on the left`);
    }
  }
  const probe = {vw, scroll: document.documentElement.scrollWidth - vw, bad,
                 equations: document.querySelectorAll(".equation").length,
                 tables: document.querySelectorAll("table").length,
                 wrapped: document.querySelectorAll(".tablewrap > table").length};
  parent.postMessage(JSON.stringify(probe), "*");
});
</script>
"""

# Headless windows are at least 500 px wide: the page is measured in an iframe of the
# width under test, which posts its measurement to this host page.
_HOST = """<!DOCTYPE html><html><head><meta charset="utf-8"><style>
body {{ margin: 0; }} iframe {{ border: 0; width: {width}px; height: 1000px; }}</style></head>
<body><iframe src="{src}"></iframe><script>
window.addEventListener("message", (e) => document.body.setAttribute("data-probe", e.data));
</script></body></html>
"""


def probe_page(report_dir: Path, page: str, width: int, tmp_path: Path) -> dict:
    """Layout facts of ``page`` in a ``width`` px wide window (see ``_PROBE``)."""
    import html
    import json
    import re

    html_text = (report_dir / page).read_text(encoding="utf-8")
    probe = report_dir / f"_probe_{width}_{page}"  # beside the page: relative links still work
    host = report_dir / f"_probe_host_{width}_{page}"
    probe.write_text(html_text.replace("</body>", _PROBE + "</body>"), encoding="utf-8")
    host.write_text(_HOST.format(width=width, src=probe.name), encoding="utf-8")
    try:
        dom = _browser(tmp_path, f"--window-size={max(width, 800) + 40},1100",
                       "--virtual-time-budget=10000", "--dump-dom", host.as_uri()).stdout
    finally:
        probe.unlink()
        host.unlink()
    m = re.search(r'data-probe="([^"]*)"', dom)
    assert m, f"{page}: the layout probe did not run"
    return json.loads(html.unescape(m.group(1)))


@pytest.mark.parametrize("width", [390, 1400])
def test_nothing_overflows_the_page(built, tmp_path, width):
    """Phone and desktop width: equations and tables scroll in their own box, never the page."""
    report_dir = built / "results" / "report"
    pages = ["index.html", *sorted(p.name for p in report_dir.glob("*.html")
                                   if p.name != "index.html" and not p.name.startswith("_"))]
    assert len(pages) >= 4
    for page in pages:
        probe = probe_page(report_dir, page, width, tmp_path)
        assert abs(probe["vw"] - width) <= 20, f"{page}: viewport {probe['vw']} px, not {width}"
        assert probe["bad"] == [], f"{page} at {width} px: {probe['bad'][:5]}"
        assert probe["scroll"] <= 0, f"{page} at {width} px scrolls sideways by {probe['scroll']} px"
        assert probe["wrapped"] == probe["tables"], f"{page}: a table outside its scrolling box"
        if page != "index.html":
            assert probe["equations"] >= 1
