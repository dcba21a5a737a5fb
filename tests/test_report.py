"""The report builder on a toy study: numbering, math, escaping, links, determinism."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pandas as pd
import pytest

from vibreport.plotting import new_figure
from vibreport.report import build_report, fmt_number
from vibreport.study import StudyInfo, StudyOutput

SECTION = r"""
{% block purpose %}Purpose with $\omega_n = \sqrt{k/m}$ and **bold**.{% endblock %}
{% block model %}
{% call eq("eom") %}m\ddot{x} + c\dot{x} + kx = \frac{F_0}{2}{% endcall %}
Equation {{ eqref("eom") }}; see {{ fig("resp") }} and {{ tab("resp") }}.
{% endblock %}
{% block discussion %}The value is {{ r.value | sig(3) }} s.{% endblock %}
{% block ambiguities %}- none{% endblock %}
"""


@pytest.fixture
def toy_report(tmp_path, repo):
    results = tmp_path / "results"
    templates = tmp_path / "templates"
    shutil.copytree(repo / "templates", templates, ignore=shutil.ignore_patterns("studies"))
    (templates / "studies").mkdir()
    (templates / "studies" / "toy.md.j2").write_text(SECTION)
    info = StudyInfo("toy", "Toy <i>study</i>", "000_toy.txt", "A. Author (2020)", "Toy.")
    cfg = {"enabled": True, "label": "<script>alert(1)</script>"}
    inputs = [{"key": "label", "default": "x", "unit": "-", "origin": "assumed", "note": "n"}]
    out = StudyOutput(info, cfg, results / "toy", inputs=inputs, printed={})
    out.table("resp", pd.DataFrame({"t_s": [0.0, 0.5], "x_m": [0.0, 0.25]}), "Response.")
    fig, ax = new_figure()
    ax.plot([0, 0.5], [0, 0.25])
    out.figure("resp", fig, "Response figure.", data=["resp"])
    out.check("c1", "trivial", 1.0, 1.0, 0.0)
    out.results["value"] = 0.123456
    out.finish("code")

    def build():
        return build_report(studies=["toy"], results_dir=results, out_dir=results / "report",
                            template_dir=templates, config={"toy": cfg}, repo=repo)

    return results, build


def test_report_pages_numbering_math_and_escaping(toy_report):
    results, build = toy_report
    build()
    page = (results / "report" / "toy.html").read_text()
    assert '<math alttext="m\\ddot{x} + c\\dot{x} + kx = \\frac{F_0}{2}" ' in page  # TeX as alt text
    assert 'display="block">' in page
    assert "<mfrac>" in page  # \frac survived the template
    assert '<span class="eqno">(1.1)</span>' in page
    assert '<a href="#figure-1-1">Figure 1.1</a>' in page
    # inputs, source comparison and checks are Tables 1.1-1.3; the study's first table is 1.4
    assert '<a href="#table-1-4">Table 1.4</a>' in page
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in page
    assert "<script>" not in page
    assert "Toy &lt;i&gt;study&lt;/i&gt;" in page
    assert "The value is 0.123 s." in page
    index = (results / "report" / "index.html").read_text()
    assert 'href="toy.html"' in index


def test_report_links_resolve(toy_report):
    results, build = toy_report
    build()
    report = results / "report"
    for name in ("toy.html", "index.html"):
        html = (report / name).read_text()
        for link in re.findall(r'(?:href|src)="([^"#]+)"', html):
            assert (report / link).exists(), f"{name} links to missing {link}"
    md = (report / "report.md").read_text()
    links = re.findall(r"\]\(([^)#]+)\)", md)
    assert "../toy/figures/resp.svg" in links
    for link in links:
        assert (report / link).exists(), f"report.md links to missing {link}"
    assert "$`\\omega_n = \\sqrt{k/m}`$" in md  # GitHub's inline maths
    assert "```math\nm\\ddot{x} + c\\dot{x} + kx = \\frac{F_0}{2} \\qquad (1.1)\n```" in md


def test_report_is_byte_identical_on_rebuild(toy_report):
    _, build = toy_report
    first = {p.name: p.read_bytes() for p in build()}
    second = {p.name: p.read_bytes() for p in build()}
    assert first == second


def test_compiled_template_cache_gives_the_same_pages_and_sees_edits(toy_report, tmp_path, repo):
    """Jinja's bytecode cache (the workflow's .snakemake/vibreport/jinja) changes no byte,
    and an edited template is compiled again (the cache is keyed by its source)."""
    results, build = toy_report
    plain = {p.name: p.read_bytes() for p in build()}
    cache = tmp_path / "jinja"
    templates = tmp_path / "templates"

    def cached():
        return build_report(studies=["toy"], results_dir=results, out_dir=results / "report",
                            template_dir=templates, config={"toy": {"enabled": True,
                                                                   "label": "<script>alert(1)</script>"}},
                            repo=repo, bytecode_cache=cache)

    for _ in range(2):  # compiled into the cache, then read from it
        assert {p.name: p.read_bytes() for p in cached()} == plain
    assert len(list(cache.iterdir())) >= 4  # the page templates and the study's section
    section = templates / "studies" / "toy.md.j2"
    section.write_text(section.read_text().replace("The value is", "Edited: the value is"))
    cached()
    assert "Edited: the value is 0.123 s." in (results / "report" / "toy.html").read_text()


def test_unknown_figure_reference_fails(toy_report, tmp_path):
    _, build = toy_report
    section = tmp_path / "templates" / "studies" / "toy.md.j2"
    section.write_text(section.read_text().replace('fig("resp")', 'fig("nope")'))
    with pytest.raises(KeyError, match="figure 'nope'"):
        build()


@pytest.mark.parametrize(
    ("value", "text"),
    [(3, "3"), (2.0, "2"), (0.1234567891, "0.123457"), (1e-7, "1e-07"), (None, ""),
     (float("nan"), ""), ([1.0, 0.5], "[1, 0.5]"), (True, "True")],
)
def test_fmt_number(value, text):
    assert fmt_number(value) == text


def test_templates_exist(repo):
    for name in ("base.html.j2", "index.html.j2", "study.html.j2", "report.md.j2"):
        assert (Path(repo) / "templates" / name).is_file()


def test_collapse_notes_keeps_first_and_non_reproduced():
    from vibreport.report import _collapse_notes

    rows = [
        ["P[0,0]", "q", "u", "1", "1", "0", "reproduced", "typo in P[1,1]"],
        ["P[0,1]", "q", "u", "1", "1", "0", "reproduced", "typo in P[1,1]"],
        ["P[1,1]", "q", "u", "1", "1.02", "0.02", "close", "typo in P[1,1]"],
        ["Q", "q", "u", "1", "1", "-0.0518296", "reproduced", "typo in P[1,1]"],
        ["L", "q", "u", "", "1", "", "not_reproducible", "lost in the OCR"],
    ]
    shown = _collapse_notes(rows)
    assert [r[7] for r in shown] == [
        "typo in P[1,1]", "", "typo in P[1,1]", "typo in P[1,1]", "lost in the OCR"]
    assert [r[5] for r in shown] == ["0 %", "0 %", "+2 %", "-5.18 %", ""]


@pytest.mark.parametrize("bad", [None, float("nan"), "text"])
def test_prose_number_filters_fail_loudly(bad):
    from vibreport.report import _sig

    with pytest.raises(ValueError, match="guard missing values"):
        _sig(bad)


# ----------------------------------------------------------------------------- CSV reading
# The report reads its tables without pandas (the import was a third of the report job);
# its typing must give the cells pandas.read_csv(keep_default_na=False, na_values=[""])
# gave, as the pages show them.


def _pandas_cells(path: Path) -> tuple[list[str], list[list[str]]]:
    try:
        df = pd.read_csv(path, keep_default_na=False, na_values=[""])
    except pd.errors.EmptyDataError:
        return [], []
    return list(df.columns), [[fmt_number(v.item() if hasattr(v, "item") else v)
                               for v in row] for row in df.itertuples(index=False)]


def _own_cells(path: Path) -> tuple[list[str], list[list[str]]]:
    from vibreport.report import _csv_shape, _read_csv, _rows

    table = _read_csv(path)
    assert _csv_shape(path) == (table.columns, len(table))  # a linked table's shape
    return table.columns, _rows(table)


EDGE_CSVS = {
    "ints_with_gap": "a,b\n1,x\n,y\n3,z\n",  # an int column with an empty cell is float
    "big_ints": "n\n12345678901234567\n3\n",
    "big_int_and_float": "n\n12345678901234567\n0.5\n",
    "floats": "x,y\n1e-05,inf\n-2.5,-inf\n.5,1.\n3,\n",
    "bools": "p,q,r\nTrue,true,True\nFalse,FALSE,x\n",
    "bool_gap": "p\nTrue\n\nFalse\n",  # a single column: the empty line is skipped
    "text_and_numbers": "s\nabc\n1.50000\n\n2\n",
    "numeric_text": "v\n1.50000\n2\n",
    "duplicate_names": "a,a,b,a\n1,2,3,4\n",
    "header_only": "a,b\n",
    "empty": "",
    "quoted": 'q,n\n"a, b",1\n"line\nbreak",2\n"",3\n',
    "zero_padded": "z\n007\n-0\n",
    "crlf": "a,b\r\n1,x\r\n\r\n2,y\r\n",
    "other_digits": "d\n\u0663\n1\n",  # an Arabic-Indic three is text, as for pandas
}


@pytest.mark.parametrize("name", sorted(EDGE_CSVS))
def test_csv_cells_as_pandas_reads_them_edge_cases(tmp_path, name):
    path = tmp_path / f"{name}.csv"
    path.write_text(EDGE_CSVS[name], encoding="utf-8")
    assert _own_cells(path) == _pandas_cells(path)


@pytest.mark.parametrize("study", ["central_difference", "feeder_bowl", "tuned_mass_dampers",
                                   "vehicle_models", "nonlinear_transmissibility"])
def test_csv_cells_as_pandas_reads_them_in_every_table(default_results, study):
    paths = sorted(default_results(study).rglob("*.csv"))
    assert len(paths) >= 5
    for path in paths:
        assert _own_cells(path) == _pandas_cells(path), path.name


def test_report_job_imports_neither_numpy_nor_pandas():
    import subprocess
    import sys

    code = ("import sys; import vibreport.cli, vibreport.report; "
            "print(','.join(m for m in ('numpy', 'pandas', 'scipy', 'matplotlib', 'numba') "
            "if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == ""
