"""report.md as GitHub shows it: rendered by a real GFM renderer (cmarkgfm, GitHub's cmark fork).

The report is built from the default runs of every study (shared with the other
tests of the session). GitHub sanitises raw HTML rather than dropping it, so the
render keeps it (``UNSAFE``), as GitHub keeps the ``<a id>`` anchors.
"""

from __future__ import annotations

import re
import shutil
from urllib.parse import unquote

import cmarkgfm
import pytest
from cmarkgfm.cmark import Options

from vibreport import resources
from vibreport.report import build_report
from vibreport.studies import available_studies

_FENCE = re.compile(r"^```.*?^```$", re.MULTILINE | re.DOTALL)


@pytest.fixture(scope="module")
def report_md(default_results, default_config, tmp_path_factory):
    results = tmp_path_factory.mktemp("gfm") / "results"
    studies = [s for s in default_config if s in available_studies()
               and default_config[s]["enabled"]]
    for s in studies:
        shutil.copytree(default_results(s), results / s)
    build_report(studies=studies, results_dir=results, out_dir=results / "report",
                 template_dir=resources.templates(), config=default_config)
    path = results / "report" / "report.md"
    md = path.read_text(encoding="utf-8")
    html = cmarkgfm.github_flavored_markdown_to_html(md, options=Options.CMARK_OPT_UNSAFE)
    return path, md, html


def test_every_table_is_a_table(report_md):
    _, md, html = report_md
    outside_code = _FENCE.sub("", md)
    delimiter_rows = re.findall(r"^\|(?: *:?-+:? *\|)+ *$", outside_code, re.MULTILINE)
    assert len(delimiter_rows) >= 20
    assert html.count("<table>") == len(delimiter_rows)
    # no table left as a paragraph of pipes
    assert not re.search(r"<p>\|[^<]*\|", html)


def test_every_figure_is_an_image_of_its_own(report_md):
    _, md, html = report_md
    n_figures = len(re.findall(r"^!\[Figure [\d.]+\]\(", md, re.MULTILINE))
    assert n_figures >= 20
    alone = re.findall(r"<p><img [^>]*/?></p>", html)
    assert len(alone) == html.count("<img") == n_figures


def test_every_relative_link_resolves(report_md):
    path, _, html = report_md
    ids = set(re.findall(r'\bid="([^"]+)"', html))
    links = re.findall(r'(?:href|src)="([^"]+)"', html)
    assert len(links) > 100
    for link in links:
        if re.match(r"[a-z]+:", link):
            continue
        target, _, frag = link.partition("#")
        if target:
            assert (path.parent / unquote(target)).exists(), f"report.md links to missing {link}"
        elif frag:
            assert frag in ids, f"report.md links to missing anchor #{frag}"


def test_maths_survives_githubs_renderer(report_md):
    _, md, html = report_md
    inline = re.findall(r"\$<code>(.*?)</code>\$", html, re.DOTALL)
    display = re.findall(r'<pre lang="math"><code>(.*?)</code></pre>', html, re.DOTALL)
    assert len(inline) == md.count("$`") >= 50
    assert len(display) == md.count("```math") >= 10
    for tex in inline + display:
        assert "<em>" not in tex and "<strong>" not in tex
    # display equations keep TeX's spacing and line breaks, e.g. `\,` and `\\`
    assert any("\\\\" in tex for tex in inline + display)
    # no maths left in a form GitHub would render as Markdown (`$x_1$` -> <em>)
    rest = re.sub(r"\$<code>.*?</code>\$|<pre.*?</pre>|<code>.*?</code>", "", html,
                  flags=re.DOTALL)
    assert "$" not in rest


def test_html_pages_accessibility_basics(report_md):
    path, _, _ = report_md
    for page in sorted(path.parent.glob("*.html")):
        html = page.read_text(encoding="utf-8")
        assert html.count("<main>") == 1 and html.count("</main>") == 1, page.name
        # every table scrolls in its own box (prose tables too), never the page
        assert html.count("<table") == html.count('<div class="tablewrap"><table'), page.name
        maths = re.findall(r"<math\b[^>]*>", html)
        assert all('alttext="' in m for m in maths), page.name
        imgs = re.findall(r"<img\b[^>]*>", html)
        assert all(re.search(r'width="\d+" height="\d+"', i) for i in imgs), page.name
        if page.name != "index.html":
            assert maths and imgs
            # every numbered data table has its caption as <caption>
            assert html.count("<caption><b>Table ") >= 3
