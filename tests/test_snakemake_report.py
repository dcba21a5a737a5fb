"""`snakemake --report` on the built workflow: every study figure and comparison table, captioned."""

from __future__ import annotations

import re
import zipfile

import pytest

pytestmark = [pytest.mark.slow, pytest.mark.workflow]


def test_snakemake_report_shows_figures_and_source_comparisons(built, tmp_path):
    from wf_helpers import smk

    out = tmp_path / "snakemake_report.zip"
    smk(built, "--report", str(out))
    with zipfile.ZipFile(out) as z:
        html = next(z.read(n).decode() for n in z.namelist() if n.endswith("report.html"))
    n_figures = len(list((built / "results").glob("*/figures/*.svg")))
    assert n_figures >= 20
    assert len(re.findall(r'"filename": "[^"]+\.svg"', html)) == n_figures
    studies = [p.parent.name for p in (built / "results").glob("*/manifest.json")]
    tables = re.findall(r'"filename": "(source_comparison|checks)\.csv"', html)
    assert len(tables) == 2 * len(studies)
    assert html.count("Source comparison of") == len(studies)
    assert "results/report/" in html and "product" in html  # points to the product report
