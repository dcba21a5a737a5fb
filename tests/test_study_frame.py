"""The study contract: comparison statuses, checks, atomic commit of results."""

from __future__ import annotations

import copy
import json
import types
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from wf_helpers import set_path

from vibreport import study as study_mod
from vibreport.config import load_yaml
from vibreport.study import StudyInfo, StudyOutput, classify

REPO = Path(__file__).resolve().parents[1]

INFO = StudyInfo("toy", "Toy study", "000_toy.txt", "A. Author, Toy (2020)", "A toy.")
INPUTS = [
    {"key": "m", "default": 1.0, "unit": "kg", "origin": "assumed", "note": "guess"},
    {"key": "k", "default": [1, 2], "unit": "N/m", "origin": "source", "note": "p. 3"},
]
PRINTED = {
    "a": {"id": "a", "quantity": "a vector", "unit": "m", "value": [1.0, 2.0], "depends_on": ["k"]},
    "b": {"id": "b", "quantity": "a scalar", "unit": "s", "value": 3.0, "depends_on": ["m"]},
}


def _out(tmp_path, cfg=None, printed=PRINTED):
    cfg = cfg or {"enabled": True, "m": 1, "k": [1.0, 2.0]}
    return StudyOutput(INFO, cfg, tmp_path, inputs=INPUTS, printed=printed)


@pytest.mark.parametrize(
    ("rel", "status"),
    [(0.0, "reproduced"), (0.005, "reproduced"), (-0.0051, "close"), (0.05, "close"),
     (0.051, "not_reproducible"), (float("inf"), "not_reproducible")],
)
def test_classify_thresholds(rel, status):
    assert classify(rel) == status


def test_compare_flattens_and_classifies(tmp_path):
    out = _out(tmp_path)
    rows = out.compare("a", [1.001, 2.06], note="rounding")
    assert [r["id"] for r in rows] == ["a[0]", "a[1]"]
    assert [r["status"] for r in rows] == ["reproduced", "close"]
    assert rows[1]["rel_deviation"] == pytest.approx(0.03)


def test_compare_needs_note_for_close(tmp_path):
    with pytest.raises(ValueError, match="needs a note"):
        _out(tmp_path).compare("a", [1.0, 2.06])


def test_compare_rejects_wrong_override(tmp_path):
    with pytest.raises(ValueError, match="marked reproduced"):
        _out(tmp_path).compare("a", [1.0, 2.5], status="reproduced")


def test_changed_input_makes_dependent_values_not_applicable(tmp_path):
    out = _out(tmp_path, cfg={"enabled": True, "m": 2.0, "k": [1, 2]})
    assert out.changed == {"m"}
    (b,) = out.compare("b", 99.0)
    assert b["status"] == "not_applicable"
    assert "m" in b["note"]
    a = out.compare("a", [1.0, 2.0])
    assert {r["status"] for r in a} == {"reproduced"}  # a depends on k only


def test_unknown_config_key_is_refused(tmp_path):
    with pytest.raises(ValueError, match="no entry in inputs.yaml"):
        _out(tmp_path, cfg={"enabled": True, "m": 1.0, "k": [1, 2], "extra": 1})


def test_check_absolute_and_relative(tmp_path):
    out = _out(tmp_path)
    assert out.check("abs", "abs", 1.0, 1.0 + 9e-7, 1e-6)
    assert not out.check("abs2", "abs", 1.0, 1.0 + 2e-6, 1e-6)
    assert out.check("rel", "rel", 1000.0, 1000.5, 1e-3, rel=True)
    assert not out.check("rel2", "rel", 1000.0, 1002.0, 1e-3, rel=True)


def test_finish_requires_every_printed_value(tmp_path):
    out = _out(tmp_path)
    out.compare("a", [1.0, 2.0])
    with pytest.raises(ValueError, match=r"without a comparison: \['b'\]"):
        out.finish()


def test_finish_writes_contract_files(tmp_path):
    from vibreport.plotting import new_figure

    out = _out(tmp_path)
    out.compare("a", [1.0, 2.0])
    out.compare("b", 3.0)
    out.check("c", "closed form", 1.0, 1.0, 1e-12)
    out.table("resp", pd.DataFrame({"t_s": [0.0, 0.1], "x_m": [0.0, 1 / 3]}), "Response.")
    fig, ax = new_figure()
    ax.plot([0, 1], [0, 1])
    out.figure("resp", fig, "A figure.", data=["resp"])
    out.results["value"] = np.float64(2.5)
    manifest = out.finish("code-1")
    comparison = pd.read_csv(tmp_path / "source_comparison.csv")
    assert list(comparison.columns) == study_mod.COMPARISON_COLUMNS
    assert list(pd.read_csv(tmp_path / "checks.csv").columns) == study_mod.CHECK_COLUMNS
    assert (tmp_path / "figures" / "resp.svg").exists()
    assert (tmp_path / "figures" / "resp.png").exists()
    assert (tmp_path / "tables" / "resp.csv").read_text() == "t_s,x_m\n0,0\n0.1,0.3333333333\n"
    assert json.loads((tmp_path / "manifest.json").read_text()) == manifest
    assert manifest["results"] == {"value": 2.5}


def _fake_module(run):
    return types.SimpleNamespace(STUDY=INFO, validate=lambda cfg: None, run=run)


def test_run_study_is_atomic_on_failure(tmp_path, monkeypatch):
    from vibreport import studies

    def failing(cfg, out):
        out.table("half", pd.DataFrame({"a": [1]}), "written before the failure")
        raise RuntimeError("boom")

    monkeypatch.setattr(studies, "load_study", lambda sid: _fake_module(failing))
    monkeypatch.setattr(studies, "study_code_parts", lambda sid: ())
    target = tmp_path / "toy"
    target.mkdir()
    (target / "old.csv").write_text("previous result\n")
    monkeypatch.setattr(study_mod, "load_inputs", lambda sid: INPUTS)
    monkeypatch.setattr(study_mod, "load_printed", lambda sid: {})
    with pytest.raises(RuntimeError, match="boom"):
        study_mod.run_study("toy", {"enabled": True, "m": 1.0, "k": [1, 2]}, target)
    assert not (tmp_path / ".toy.partial").exists()
    assert (target / "old.csv").read_text() == "previous result\n"  # untouched


def test_run_study_replaces_previous_result(tmp_path, monkeypatch):
    from vibreport import studies

    def ok(cfg, out):
        out.check("c", "trivial", 1.0, 1.0, 0.0)

    monkeypatch.setattr(studies, "load_study", lambda sid: _fake_module(ok))
    monkeypatch.setattr(studies, "study_code_parts", lambda sid: ())
    monkeypatch.setattr(study_mod, "load_inputs", lambda sid: INPUTS)
    monkeypatch.setattr(study_mod, "load_printed", lambda sid: {})
    target = tmp_path / "toy"
    target.mkdir()
    (target / "stale.csv").write_text("stale\n")
    study_mod.run_study("toy", {"enabled": True, "m": 1.0, "k": [1, 2]}, target)
    assert not (target / "stale.csv").exists()
    assert (target / "checks.csv").exists()


def test_printed_zero_uses_abs_tol_and_nan_is_not_reproducible(tmp_path):
    printed = {
        "zero": {"id": "zero", "quantity": "damping effect", "unit": "rad", "value": 0.0,
                 "abs_tol": 1e-9},
        "lost": {"id": "lost", "quantity": "lost in OCR", "unit": "rad", "value": float("nan"),
                 "note": "the OCR lost the number"},
    }
    out = _out(tmp_path, printed=printed)
    assert out.compare("zero", 4e-10)[0]["status"] == "reproduced"
    (lost,) = out.compare("lost", 0.0856)
    assert lost["status"] == "not_reproducible"
    assert np.isnan(lost["rel_deviation"])


def test_printed_zero_beyond_abs_tol_is_not_reproduced(tmp_path):
    printed = {"zero": {"id": "zero", "quantity": "q", "unit": "-", "value": 0.0,
                        "note": "not zero after all"}}
    (row,) = _out(tmp_path, printed=printed).compare("zero", 1e-6)
    assert row["status"] == "not_reproducible"


@pytest.mark.parametrize(
    ("printed", "computed", "digits", "agrees"),
    [(0.16, 0.162, 2, True), (0.16, 0.1651, 2, False), (0.3, 0.289, 1, True),
     (110000.0, 113258.0, 2, True), (110000.0, 116000.0, 2, False), (0.0, 0.0, 2, False)],
)
def test_agrees_to_digits(printed, computed, digits, agrees):
    from vibreport.study import agrees_to_digits

    assert agrees_to_digits(printed, computed, digits) is agrees


def test_compare_with_printed_digits(tmp_path):
    printed = {"a": {"id": "a", "quantity": "q", "unit": "m", "value": 0.16, "digits": 2}}
    (row,) = _out(tmp_path, printed=printed).compare("a", 0.162)
    assert row["status"] == "reproduced"
    assert row["note"].startswith("agrees to the 2 significant digit(s) printed")


def test_a_check_pinned_to_the_specs_number_does_not_apply_to_changed_inputs(tmp_path):
    """A check whose expected value the spec computed for the default inputs is listed as
    not applicable, not failed, once the user changes one of those inputs; a quick build's
    reductions do not count; the default manifest carries no such list."""
    from vibreport.studies import load_study
    from vibreport.studies.tuned_mass_dampers.checks import LOCKUP_INPUTS

    cfg = copy.deepcopy(load_yaml(REPO / "config" / "config.yaml")["tuned_mass_dampers"])
    info = load_study("tuned_mass_dampers").STUDY

    def out_for(changes, quick=None):
        c = copy.deepcopy(cfg)
        for key, value in changes.items():
            set_path(c, key, value)
        return StudyOutput(info, c, tmp_path / str(len(changes)), quick=quick)

    default = out_for({})
    assert default.check("pin", "a spec number", 6.71, 6.99, 0.005, pinned_to=LOCKUP_INPUTS) is False
    assert [c["id"] for c in default._checks] == ["pin"] and not default._checks_not_applicable
    edited = out_for({"constants.peak_factor": 4.0})
    assert edited.check("pin", "a spec number", 6.71, 6.99, 0.005, pinned_to=LOCKUP_INPUTS) is True
    assert edited._checks == []
    assert edited._checks_not_applicable == [
        {"id": "pin", "description": "a spec number", "changed": ["constants.peak_factor"]}]
    quick = out_for({"simulation.n_samples": 10}, quick=["simulation.n_samples"])
    quick.check("pin", "a spec number", 6.71, 6.70, 0.005, pinned_to=["simulation"])
    assert [c["id"] for c in quick._checks] == ["pin"]


def test_the_figure_workers_start_after_the_study_pipeline_is_imported(tmp_path, repo):
    """A forked figure worker inherits the modules loaded when the saver starts it: the study's
    pipeline (and what it imports) must be loaded by then, or the worker imports it itself when
    its first task arrives. Checked in a fresh interpreter, where nothing is loaded yet."""
    import subprocess
    import sys

    code = f"""
import copy, sys
from pathlib import Path
import vibreport.plotting as plotting
import vibreport.study as st
from vibreport.config import load_yaml

def started(self, *args, **kwargs):
    print("pipeline loaded:", "vibreport.studies.central_difference.pipeline" in sys.modules)
    raise SystemExit(0)

plotting.FigureSaver.__init__ = started
assert "vibreport.studies.central_difference.pipeline" not in sys.modules
cfg = load_yaml(Path("config/config.yaml"))["central_difference"]
st.run_study("central_difference", copy.deepcopy(cfg), Path({str(tmp_path / "out")!r}))
"""
    out = subprocess.run([sys.executable, "-c", code], cwd=repo, capture_output=True,
                         text=True, check=True)
    assert out.stdout.strip() == "pipeline loaded: True"
    assert not (tmp_path / "out").exists() and not (tmp_path / ".out.partial").exists()
