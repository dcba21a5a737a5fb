"""A user's own numbers must not fail the build: every check either holds for any inputs
or is pinned to the inputs the spec computed its number for (StudyOutput.check(pinned_to)).

Each study is run (quick build) with one physical input changed by 1 %, the edits
benchmarks/bench_rerun.py makes; before pinned checks the tuned_mass_dampers lock-up level
and 35 nonlinear_transmissibility checks failed on such an edit.
"""

from __future__ import annotations

import pandas as pd
import pytest
from wf_helpers import set_path

from vibreport.config import load_yaml, merge_config, quick_keys
from vibreport.study import get_path, run_study

EDITS = {
    "central_difference": "load.omega",
    "tuned_mass_dampers": "constants.peak_factor",
    "feeder_bowl": "excitation.frequency_Hz",
    "vehicle_models": "road.sine.amplitude",
    "bump_loads_and_sizing": "constants.g_m_s2",
    "nonlinear_transmissibility": "system.mass",
}


@pytest.mark.parametrize("study, key", EDITS.items())
def test_one_percent_edit_passes_every_check(repo, study, key, tmp_path, monkeypatch):
    monkeypatch.setenv("VIBREPORT_FIGURE_WORKERS", "0")
    monkeypatch.setattr("vibreport.plotting.save_figure", lambda *args: None)
    config = load_yaml(repo / "config" / "config.yaml")
    quick = load_yaml(repo / "config" / "quick.yaml")
    cfg = merge_config(config, quick)
    set_path(cfg[study], key, get_path(cfg[study], key) * 1.01)
    manifest = run_study(study, cfg[study], tmp_path / study,
                         quick=quick_keys(cfg, quick).get(study, []))
    checks = pd.read_csv(tmp_path / study / "checks.csv")
    failed = checks[~checks.passed.astype(bool)]
    assert failed.empty, failed[["id", "expected", "computed"]].to_string()
    na = manifest.get("checks_not_applicable", [])
    assert all(key in c["changed"] for c in na)
    if study in ("tuned_mass_dampers", "nonlinear_transmissibility"):
        assert na, "the spec-pinned checks should not apply to the edited input"
        from vibreport.report import build_report

        build_report(studies=[study], results_dir=tmp_path, out_dir=tmp_path / "report",
                     template_dir=repo / "templates", config=cfg, repo=repo)
        sentence = (f"{len(na)} more check(s) compare with the spec's numbers for the default "
                    "inputs and do not apply to yours (changed: ")
        html = (tmp_path / "report" / f"{study}.html").read_text(encoding="utf-8")
        md = (tmp_path / "report" / "report.md").read_text(encoding="utf-8")
        assert sentence + f"<code>{key}</code>" in html.replace("\n", " ")
        assert sentence + f"`{key}`" in md.replace("\n", " ")
