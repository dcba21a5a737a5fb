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

BROWSER = shutil.which("chromium") or shutil.which("chromium-browser")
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
    keep = Path(built / "results" / "report" / f"screenshot_{page}.png")
    shutil.copy(shot, keep)  # left next to the report for a person to look at


def test_study_page_dom_has_math_tables_and_figures(built, tmp_path):
    url = (built / "results" / "report" / "central_difference.html").as_uri()
    dom = _browser(tmp_path, "--dump-dom", url).stdout
    assert dom.count("<math") >= 3
    assert dom.count("<table") >= 4
    assert dom.count("<img") >= 4
    assert "status-reproduced" in dom
