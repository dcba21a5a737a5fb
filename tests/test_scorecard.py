"""The scorecard: one status rule applied by the frame, row kinds, counts over printed rows only.

Every row of every study's default run is checked against the rule
(:func:`vibreport.study.status_contradiction`), with the printed digits its
``printed.yaml`` entry records.
"""

from __future__ import annotations

import math
import re

import pandas as pd
import pytest

from vibreport.studies import available_studies
from vibreport.study import (
    KIND_MEANING,
    KINDS,
    STATUS_MEANING,
    STATUSES,
    StudyInfo,
    StudyOutput,
    default_status,
    load_printed,
    status_contradiction,
)


def _comparison(default_results, study: str) -> pd.DataFrame:
    return pd.read_csv(default_results(study) / "source_comparison.csv", keep_default_na=False,
                       na_values=[""])


@pytest.mark.parametrize("study", available_studies())
def test_no_status_contradicts_deviation_and_digits(study, default_results):
    printed = load_printed(study)
    df = _comparison(default_results, study)
    assert set(df["kind"]) <= set(KINDS)
    bad = []
    for row in df.itertuples(index=False):
        base = row.id.split("[", 1)[0]
        digits = printed[base].get("digits")
        pv = float(row.source_value) if not pd.isna(row.source_value) else math.nan
        cv = float(row.computed_value) if not pd.isna(row.computed_value) else math.nan
        rel = float(row.rel_deviation) if not pd.isna(row.rel_deviation) else math.nan
        if pv == 0.0:  # a printed zero: the entry's abs_tol decides, rel is 0 or inf
            rel = 0.0 if rel == 0.0 else math.inf
        why = status_contradiction(row.status, pv, cv, rel, digits)
        if why:
            bad.append(f"{row.id}: {why}")
        if row.status != "reproduced" and not row.note:
            bad.append(f"{row.id}: {row.status} without a note")
        if row.status == "source_error" and "source error" not in row.note.lower() \
                and not printed[base].get("note"):
            bad.append(f"{row.id}: source_error does not name the error")
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("study", available_studies())
def test_every_row_has_a_kind_from_printed_yaml(study, default_results):
    printed = load_printed(study)
    df = _comparison(default_results, study)
    for row in df.itertuples(index=False):
        assert row.kind == printed[row.id.split("[", 1)[0]].get("kind", "printed")


# ----------------------------------------------------------------- the rule, on the frame


@pytest.mark.parametrize(("printed", "computed", "digits", "status"), [
    (0.18, 0.182, 2, "reproduced"),        # rounds to the two printed digits (+1.1 %)
    (0.648, 0.6553, None, "close"),        # three printed digits, +1.1 %
    (0.648, 0.6553, 2, "close"),           # 0.655 does not round to 0.65 either
    (110000, 113258, 2, "reproduced"),     # "about 110 000": two digits, +2.96 %
    (110000, 113258, None, "close"),
    (0.3, 0.2894, 1, "reproduced"),        # "typically about 30 %"
    (0.09, 0.0856, None, "close"),         # the feeder bowl's "exactly 0.09"
    (1.0, 1.004, None, "reproduced"),      # within 0.5 %
    (1.0, 1.06, None, "not_reproducible"),
])
def test_default_status_is_the_stated_rule(printed, computed, digits, status):
    rel = (computed - printed) / printed
    assert default_status(printed, computed, rel, digits) == status
    assert status_contradiction(status, printed, computed, rel, digits) is None


def test_contradictions_are_refused():
    assert status_contradiction("reproduced", 1.0, 1.02, 0.02) is not None
    assert status_contradiction("close", 1.0, 1.001, 0.001) is not None  # that is reproduced
    assert status_contradiction("close", 1.0, 1.2, 0.2) is not None
    assert status_contradiction("not_reproducible", 1.0, 1.001, 0.001) is not None
    assert status_contradiction("not_reproducible", 1.0, 1.03, 0.03) is None  # a diagnosis
    assert status_contradiction("source_error", 1.0, 1.001, 0.001) is None  # slip named
    assert status_contradiction("bogus", 1.0, 1.0, 0.0) is not None


def _out(tmp_path, printed):
    info = StudyInfo("toy", "Toy", "000.txt", "A. Author")
    inputs = [{"key": "k", "default": 1.0, "unit": "-", "origin": "assumed", "note": ""}]
    return StudyOutput(info, {"enabled": True, "k": 1.0}, tmp_path, inputs=inputs,
                       printed=printed)


def test_source_error_components_and_kind(tmp_path):
    out = _out(tmp_path, {
        "m": {"id": "m", "quantity": "q", "unit": "-", "value": [[32150, 0], [0, 2]],
              "source_error": {"[0,0]": "31250 printed as 32150."}},
        "s": {"id": "s", "quantity": "claim", "unit": "-", "value": 1, "kind": "statement"},
    })
    rows = out.compare("m", [[31250, 0], [0, 2]])
    assert [r["status"] for r in rows] == ["source_error", "reproduced", "reproduced",
                                           "reproduced"]
    assert rows[0]["note"].startswith("source error: 31250 printed as 32150.")
    assert {r["kind"] for r in rows} == {"printed"}
    assert out.compare("s", 1.0)[0]["kind"] == "statement"


def test_source_error_of_an_unknown_component_fails(tmp_path):
    out = _out(tmp_path, {"m": {"id": "m", "quantity": "q", "value": [1.0, 2.0],
                                "source_error": {"[5]": "no such component"}}})
    with pytest.raises(ValueError, match="unknown components"):
        out.compare("m", [1.0, 2.0])


def test_unknown_kind_fails(tmp_path, monkeypatch):
    import vibreport.study as study_mod

    path = tmp_path / "printed.yaml"
    path.write_text("- id: a\n  quantity: q\n  value: 1\n  kind: guessed\n")
    monkeypatch.setattr(study_mod, "_data_file", lambda sid, name: path)
    with pytest.raises(ValueError, match="kind must be one of"):
        load_printed("toy")


# ----------------------------------------------------------------- stated identically


def _plain(text: str) -> str:
    return re.sub(r"\s+", " ", text.replace("`", "").replace("*", ""))


def test_readme_states_the_frames_rule_and_kinds(repo):
    readme = _plain((repo / "README.md").read_text(encoding="utf-8"))
    for status in STATUSES:
        assert f"{status}: {STATUS_MEANING[status]}" in readme, status
    for kind in KINDS:
        assert f"{kind}: {KIND_MEANING[kind]}" in readme, kind


def test_pages_state_the_rule_and_count_printed_rows_only(tmp_path, repo):
    from vibreport.report import build_report

    results = tmp_path / "results"
    info = StudyInfo("toy", "Toy", "000_toy.txt", "A. Author (2020)", "Toy.")
    cfg = {"enabled": True, "k": 1.0}
    out = StudyOutput(info, cfg, results / "toy", inputs=[
        {"key": "k", "default": 1.0, "unit": "-", "origin": "assumed", "note": ""}], printed={
        "p": {"id": "p", "quantity": "printed number", "value": 2.0},
        "c": {"id": "c", "quantity": "code value", "value": 3.0, "kind": "code"},
        "s": {"id": "s", "quantity": "claim", "value": 1.0, "kind": "statement",
              "note": "does not hold"},
    })
    out.compare("p", 2.0)
    out.compare("c", 3.0)
    out.compare("s", 0.0, status="not_reproducible")
    out.check("c1", "trivial", 1.0, 1.0, 0.0)
    out.finish("code")
    build_report(studies=["toy"], results_dir=results, out_dir=results / "report",
                 template_dir=repo / "templates", config={"toy": cfg}, repo=repo)
    index = (results / "report" / "index.html").read_text()
    md = (results / "report" / "report.md").read_text()
    page = (results / "report" / "toy.html").read_text()
    assert "1 printed values:" in index and "1 reproduced" in index
    assert "Not counted (not a printed number of the source): 1 statement, 1 code rows." in index
    for status in STATUSES:
        assert STATUS_MEANING[status] in index
        assert STATUS_MEANING[status] in md
    assert "| 1 | [Toy](#1-toy) | 000_toy.txt | 1 | 1 | 0 | 0 | 0 | 0 | 1 statement, 1 code |" in md
    # the page shows the non-reproduced row (labelled) and summarises the rest
    assert "does not hold" in page and ">statement<" in page
    assert "Not shown: 2 rows reproduced within 0.5 % (1 printed, 1 code)" in page
    assert "No check failed." in page


@pytest.mark.parametrize(("study", "kinds", "printed_status"), [
    ("central_difference", {"printed": 146}, {"reproduced": 135, "source_error": 11}),
    ("tuned_mass_dampers", {"printed": 27, "statement": 9, "reconstructed": 9},
     {"reproduced": 18, "close": 6, "not_reproducible": 3}),
    ("feeder_bowl", {"printed": 6, "code": 19, "reconstructed": 5, "statement": 3},
     {"reproduced": 2, "close": 1, "not_reproducible": 3}),
])
def test_scorecard_of_the_landed_studies(study, kinds, printed_status, default_results):
    """What the cards count: printed rows only (issue: code values and OCR reconstructions
    were counted as reproduced printed values)."""
    df = _comparison(default_results, study)
    assert df["kind"].value_counts().to_dict() == kinds
    assert df.loc[df["kind"] == "printed", "status"].value_counts().to_dict() == printed_status
    if study == "tuned_mass_dampers":
        rec = set(df.loc[df["kind"] == "reconstructed", "id"])
        assert {"s3.R", "s3.a_hat", "s4.zeta_e", "s4.sigma_R", "s4.orifice_dp",
                "s3.relation_ii", "s3.relation_iii"} <= rec
        units = df.set_index("id").loc[["s3.cycle_energy_v2", "s3.mean_energy_v2"], "unit"]
        assert set(units) == {"-"}  # normalised cycle energies carry no unit J
    if study == "feeder_bowl":
        assert {"fig.t_end", "fig.n_points"} <= set(df.loc[df["kind"] == "code", "id"])


def test_a_table_shows_chosen_columns_and_says_so(tmp_path, repo):
    from vibreport.report import build_report

    results = tmp_path / "results"
    info = StudyInfo("toy", "Toy", "000_toy.txt", "A. Author (2020)", "Toy.")
    cfg = {"enabled": True, "k": 1.0}
    out = StudyOutput(info, cfg, results / "toy", inputs=[
        {"key": "k", "default": 1.0, "unit": "-", "origin": "assumed", "note": ""}], printed={})
    df = pd.DataFrame({"a": [1.0], "b_duplicate_of_a": [1.0], "c": [2.0]})
    out.table("wide", df, "Wide.", columns=["a", "c"])
    with pytest.raises(ValueError, match="not in the table"):
        out.table("bad", df, "Bad.", columns=["zzz"])
    out.check("c1", "trivial", 1.0, 1.0, 0.0)
    out.finish("code")
    assert list(pd.read_csv(results / "toy" / "tables" / "wide.csv").columns) == list(df.columns)
    build_report(studies=["toy"], results_dir=results, out_dir=results / "report",
                 template_dir=repo / "templates", config={"toy": cfg}, repo=repo)
    page = (results / "report" / "toy.html").read_text()
    assert "2 of 3 columns shown" in page and "<th>b_duplicate_of_a</th>" not in page


@pytest.mark.parametrize(("text", "digits"), [
    ("0.0330", 3), ("110 000", 2), ("about 110 000", 2), ("5.673", 4), ("0.3", 1),
    ("1.2e5", 2), ("100", 1), ("2.29 mm", 3), ("1/3", None), ("7.08 kN and 3 kN", None),
])
def test_significant_digits_of_printed_text(text, digits):
    from vibreport.study import significant_digits

    assert significant_digits(text) == digits


@pytest.mark.parametrize("study", available_studies())
def test_every_digits_entry_matches_the_text_as_printed(study):
    """The digits rule, for every row of every study: ``digits`` is the count of
    significant digits of ``printed_as``, the number as the source prints it; a
    fraction such as "1/3" has no digits and takes the 0.5 %/5 % bands."""
    from vibreport.study import load_printed, significant_digits

    for pid, e in load_printed(study).items():
        if e.get("digits") is None:
            continue
        assert "printed_as" in e, pid
        assert significant_digits(str(e["printed_as"])) == e["digits"], pid


def test_load_printed_refuses_digits_that_disagree_with_the_text(tmp_path, monkeypatch):
    from vibreport import study as study_mod

    bad = tmp_path / "printed.yaml"
    bad.write_text("- {id: a, quantity: q, value: 0.333, digits: 1, printed_as: '1/3'}\n",
                   encoding="utf-8")
    monkeypatch.setattr(study_mod, "_data_file", lambda sid, name: bad)
    with pytest.raises(ValueError, match="has None significant digit"):
        study_mod.load_printed("toy")
    bad.write_text("- {id: a, quantity: q, value: 0.03, digits: 1}\n", encoding="utf-8")
    with pytest.raises(ValueError, match="digits needs printed_as"):
        study_mod.load_printed("toy")
