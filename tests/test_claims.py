"""Claims (computed conclusions), the changed-inputs banner, progress and StudyStop."""

from __future__ import annotations

import json
import logging
from pathlib import Path

import pandas as pd
import pytest

from vibreport.config import ConfigError, StudyStop
from vibreport.progress import announce, progress, progress_line
from vibreport.report import build_report
from vibreport.study import StudyInfo, StudyOutput

REPO = Path(__file__).resolve().parents[1]
INFO = StudyInfo("toy", "Toy study", "000_toy.txt", "A. Author, Toy (2020)", "Static summary.")
INPUTS = [{"key": "m", "default": 1.0, "unit": "kg", "origin": "source", "note": "p. 1"}]


def _out(root: Path, m: float = 1.0) -> StudyOutput:
    return StudyOutput(INFO, {"enabled": True, "m": m}, root, inputs=INPUTS, printed={})


def test_claim_validates_its_arguments(tmp_path):
    out = _out(tmp_path)
    with pytest.raises(ValueError, match="about must be"):
        out.claim("a", "x", verdict="holds", about="other")
    with pytest.raises(ValueError, match="needs a text and a verdict"):
        out.claim("a", "x", verdict=" ")
    with pytest.raises(ValueError, match="evidence"):
        out.claim("a", "x", verdict="holds", evidence=["tab:t"])
    with pytest.raises(ValueError, match="not finite"):
        out.claim("a", "x", verdict="holds", value=float("nan"))
    out.claim("a", "x", verdict="holds")
    with pytest.raises(ValueError, match="recorded twice"):
        out.claim("a", "y", verdict="holds")


def test_claim_citing_a_missing_table_fails_the_run(tmp_path):
    out = _out(tmp_path)
    out.claim("a", "The peak is 3 m.", verdict="holds", evidence=["table:peaks"])
    with pytest.raises(ValueError, match="cites missing table:peaks"):
        out.finish()


def _toy_results(results: Path, m: float) -> dict:
    out = _out(results / "toy", m)
    (results / "toy").mkdir(parents=True)
    out.table("peaks", pd.DataFrame({"m_kg": [m], "x_m": [2 * m]}), caption="Peaks.")
    x = 2 * m
    out.claim("summary", f"A toy of {m:g} kg moves {x:g} m.", verdict="computed")
    out.claim("peak", f"The peak displacement is {x:g} m, {'above' if x > 3 else 'below'} "
              "the 3 m limit.", verdict="not safe" if x > 3 else "safe", value=x, unit="m",
              evidence=["table:peaks"])
    out.claim("slip", "The source prints 2.1 m.", verdict="slip", about="source")
    return out.finish()


def test_claims_are_written_and_rendered(tmp_path):
    results = tmp_path / "results"
    manifest = _toy_results(results, m=2.0)
    assert [c["id"] for c in manifest["claims"]] == ["summary", "peak", "slip"]
    csv = pd.read_csv(results / "toy" / "claims.csv")
    assert list(csv["verdict"]) == ["computed", "not safe", "slip"]
    assert csv.loc[1, "value"] == pytest.approx(4.0)
    assert csv.loc[1, "evidence"] == "table:peaks"

    tpl = tmp_path / "templates"
    for f in (REPO / "templates").glob("*.j2"):
        (tpl / f.name).parent.mkdir(parents=True, exist_ok=True)
        (tpl / f.name).write_text(f.read_text(encoding="utf-8"), encoding="utf-8")
    (tpl / "studies").mkdir()
    (tpl / "studies" / "toy.md.j2").write_text(
        '{% block decision %}**Answer.** {{ claim("peak") }}{% endblock %}\n', encoding="utf-8")
    build_report(studies=["toy"], results_dir=results, out_dir=results / "report",
                 template_dir=tpl, config={"toy": {"enabled": True, "m": 2.0}})
    page = (results / "report" / "toy.html").read_text(encoding="utf-8")
    md = (results / "report" / "report.md").read_text(encoding="utf-8")
    index = (results / "report" / "index.html").read_text(encoding="utf-8")
    # the claim with its evidence reference, in the decision block and the conclusions table
    assert "The peak displacement is 4 m, above the 3 m limit (<a" in page
    assert "<b>not safe</b>" in page and 'href="../toy/claims.csv"' in page
    assert "The peak displacement is 4 m, above the 3 m limit (Table 1.5)." in md
    assert "| **not safe** | 4 m | Table 1.5 | inputs |" in md
    # the summary claim replaces the static card text; the changed input is named on top
    assert "A toy of 2 kg moves 4 m." in index and "Static summary." not in index
    assert "Built with your inputs: <code>m</code> = 2 (source: 1)" in page
    assert "**Built with your inputs:** `m` = 2 (source: 1)" in md


def test_a_missing_claim_fails_the_render(tmp_path):
    results = tmp_path / "results"
    _toy_results(results, m=1.0)
    tpl = tmp_path / "templates"
    tpl.mkdir()
    for f in (REPO / "templates").glob("*.j2"):
        (tpl / f.name).write_text(f.read_text(encoding="utf-8"), encoding="utf-8")
    (tpl / "studies").mkdir()
    (tpl / "studies" / "toy.md.j2").write_text(
        '{% block decision %}{{ claim("nope") }}{% endblock %}\n', encoding="utf-8")
    with pytest.raises(KeyError, match="claim 'nope'"):
        build_report(studies=["toy"], results_dir=results, out_dir=results / "report",
                     template_dir=tpl, config={"toy": {"enabled": True, "m": 1.0}})
    manifest = json.loads((results / "toy" / "manifest.json").read_text(encoding="utf-8"))
    assert "Built with your inputs" not in json.dumps(manifest)


def test_progress_logs_first_every_and_last(caplog):
    ticks = iter([0.0, 0.5, 2.5, 3.0, 5.0, 5.0])
    with caplog.at_level(logging.INFO, logger="vibreport"):
        out = list(progress(range(4), "sweep", clock=lambda: next(ticks)))
    assert out == [0, 1, 2, 3]
    lines = [r.getMessage() for r in caplog.records]
    assert lines == ["sweep: 2/4 (50 %), 2.5 s elapsed, about 2 s left",
                     "sweep: 4/4 (100 %), 5.0 s elapsed"]


def test_progress_line_without_total():
    assert progress_line("scan", 7, None, 1.25) == "scan: 7 done, 1.2 s elapsed"


def test_announce_warns_only_above_a_minute(caplog):
    with caplog.at_level(logging.INFO, logger="vibreport"):
        assert not announce("short", 12.0)
        assert announce("long", 95.0, key="s.budget")
    warn = [r for r in caplog.records if r.levelno == logging.WARNING]
    assert len(warn) == 1 and "long: estimated 95 s" in warn[0].getMessage()
    assert "s.budget" in warn[0].getMessage()


def test_study_stop_is_one_config_error_line():
    err = StudyStop("nt.forced_response.omega", [10, 600],
                    "the grid lies above the natural frequency 3.2 rad/s; widen it")
    assert isinstance(err, ConfigError)
    assert str(err) == ("study stopped at nt.forced_response.omega: [10, 600]: the grid lies "
                        "above the natural frequency 3.2 rad/s; widen it")
    assert "\n" not in str(err)
