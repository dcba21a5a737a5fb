"""The quick build (config/quick.yaml): every study has a section, the merged config is
valid, reduced inputs are labelled, and every page carries the banner."""

from __future__ import annotations

import shutil

import pandas as pd
import pytest

from vibreport.config import load_yaml, merge_config, quick_keys
from vibreport.plotting import new_figure
from vibreport.report import QUICK_BANNER, build_report
from vibreport.studies import available_studies
from vibreport.study import StudyInfo, StudyOutput, validate_config


@pytest.fixture(scope="module")
def quick(repo) -> dict:
    return load_yaml(repo / "config" / "quick.yaml")


def test_every_study_has_a_quick_section(default_config, quick):
    assert quick["quick"] is True
    studies = [s for s in default_config if s in available_studies()]
    missing = [s for s in studies if s not in quick]
    assert not missing, f"config/quick.yaml needs a section for {missing} (docs/adding-a-study.md)"
    assert set(quick) - {"quick"} <= set(studies)


def test_merged_quick_config_is_valid(default_config, quick, schema):
    merged = merge_config(default_config, quick)
    validate_config(merged, schema)  # schema and every study's own checks
    assert merged["tuned_mass_dampers"]["simulation"]["n_samples"] == 10
    assert default_config["tuned_mass_dampers"]["simulation"]["n_samples"] == 100  # untouched


def test_merge_config_is_snakemakes_merge():
    base = {"a": {"b": 1, "c": [1, 2]}, "d": 1}
    assert merge_config(base, {"a": {"c": [3]}, "e": 2}) == {"a": {"b": 1, "c": [3]}, "d": 1,
                                                             "e": 2}
    assert merge_config(base, {"a": {}}) == base
    assert base == {"a": {"b": 1, "c": [1, 2]}, "d": 1}


def test_quick_keys_are_the_overlay_keys_the_user_left_alone():
    overlay = {"quick": True, "s": {"sim": {"n": 10, "batch": 5}}}
    cfg = merge_config({"s": {"sim": {"n": 100, "batch": 20, "seed": 1}}}, overlay)
    assert quick_keys(cfg, overlay) == {"s": ["sim.batch", "sim.n"]}
    cfg["s"]["sim"]["n"] = 50  # the user's own value on top of the quick build
    assert quick_keys(cfg, overlay) == {"s": ["sim.batch"]}
    assert quick_keys({**cfg, "quick": False}, overlay) == {}


INFO = StudyInfo("toy", "Toy", "000_toy.txt", "A. Author (2020)", "Toy.")
INPUTS = [{"key": "n", "default": 100, "unit": "-", "origin": "assumed", "note": ""},
          {"key": "m", "default": 1.0, "unit": "kg", "origin": "source", "note": ""}]
PRINTED = {"mc": {"id": "mc", "quantity": "MC", "unit": "-", "value": 1.0, "depends_on": ["n"]},
           "cf": {"id": "cf", "quantity": "closed form", "unit": "-", "value": 2.0,
                  "depends_on": ["m"]},
           "both": {"id": "both", "quantity": "both", "unit": "-", "value": 3.0}}


def _toy(tmp_path, quick, cfg=None):
    cfg = cfg or {"enabled": True, "n": 10, "m": 1.0}
    out = StudyOutput(INFO, cfg, tmp_path / "results" / "toy", inputs=INPUTS, printed=PRINTED,
                      quick=quick)
    fig, ax = new_figure()
    ax.plot([0, 1], [0, 1])
    out.table("t", pd.DataFrame({"x": [1.0]}), "T.")
    out.figure("f", fig, "F.", data=["t"])
    return out


def test_quick_reductions_are_named_not_blamed_on_the_user(tmp_path):
    out = _toy(tmp_path, quick=["n"])
    assert out.reduced == {"n"}
    (mc,) = out.compare("mc", 1.0)
    assert mc["status"] == "not_applicable"
    assert mc["note"].startswith("quick build: depends on the reduced n")
    (cf,) = out.compare("cf", 2.0)
    assert cf["status"] == "reproduced"  # independent of the reduced size
    out.compare("both", 3.0)
    manifest = out.finish("code")
    assert manifest["quick"] == {"reduced": ["n"]}
    assert [i["reduced"] for i in manifest["inputs"]] == [True, False]
    assert (out.root / "figures" / "f.svg").exists()
    assert not (out.root / "figures" / "f.png").exists()  # quick: SVG only
    assert manifest["figures"][0]["png"] is None


def test_user_edit_in_a_quick_build_is_the_users(tmp_path):
    out = _toy(tmp_path, quick=["n"], cfg={"enabled": True, "n": 10, "m": 2.0})
    (both,) = out.compare("both", 3.0)
    assert both["note"] == ("quick build: depends on the reduced n (the full build compares it); "
                            "inputs changed by the user: m")


def test_full_build_manifest_has_no_quick_entry(tmp_path):
    out = _toy(tmp_path, quick=None, cfg={"enabled": True, "n": 100, "m": 1.0})
    for pid in PRINTED:
        out.compare(pid, PRINTED[pid]["value"])
    manifest = out.finish("code")
    assert "quick" not in manifest
    assert (out.root / "figures" / "f.png").exists()


def test_every_page_carries_the_quick_banner(tmp_path, repo):
    out = _toy(tmp_path, quick=["n"])
    for pid in PRINTED:
        out.compare(pid, PRINTED[pid]["value"])
    out.finish("code")
    templates = tmp_path / "templates"
    shutil.copytree(repo / "templates", templates, ignore=shutil.ignore_patterns("studies"))
    (templates / "studies").mkdir()
    results = tmp_path / "results"
    written = build_report(studies=["toy"], results_dir=results, out_dir=results / "report",
                           template_dir=templates, config={"quick": True, "toy": {}}, repo=repo)
    assert len(written) == 3
    for page in written:
        assert QUICK_BANNER in page.read_text(), page.name
    study_page = (results / "report" / "toy.html").read_text()
    assert "<code>n</code> = 10 (full: 100)" in study_page
    assert "2 source value(s) depend on the reduced sizes" in study_page
    assert "PNG</a>" not in study_page
    md = (results / "report" / "report.md").read_text()
    assert "Reduced: `n` = 10 (full: 100)." in md
    assert "**reduced for the quick build**" in md
