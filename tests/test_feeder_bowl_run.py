"""End-to-end run of the feeder_bowl study into a temporary directory."""

from __future__ import annotations

import copy
import hashlib
from pathlib import Path

import pandas as pd
import pytest
import yaml

from vibreport.study import run_study

ROOT = Path(__file__).resolve().parents[1]
REQUIRED = ["n_thick", "n_thin", "k_total_N_m", "omega_n_rad_s", "freq_ratio", "theta_rad",
            "within_limit", "margin", "stress_MPa"]


@pytest.fixture(scope="module")
def cfg():
    return yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["feeder_bowl"]


@pytest.fixture(scope="module")
def outdir(default_results):
    return default_results("feeder_bowl")


def test_outputs_follow_the_results_layout(outdir):
    assert (outdir / "source_comparison.csv").exists() and (outdir / "checks.csv").exists()
    for fig in ("fig3", "fig4", "frf", "margin_chart", "design_chart", "startup", "plate_stress",
                "sensitivity", "time_named_sets"):
        assert (outdir / "figures" / f"{fig}.svg").exists()
        assert (outdir / "figures" / f"{fig}.png").exists()
    df = pd.read_csv(outdir / "tables" / "configurations.csv")
    assert list(df.columns[:len(REQUIRED)]) == REQUIRED
    assert len(df) == 17
    chosen = df[df["role"].fillna("").str.split(";").apply(lambda tags: "chosen" in tags)]
    assert chosen[["n_thick", "n_thin"]].values.tolist() == [[5, 1]]


def test_all_checks_pass(outdir):
    checks = pd.read_csv(outdir / "checks.csv")
    assert len(checks) >= 25
    assert checks["passed"].all(), checks[~checks["passed"]]


def test_source_comparison_statuses(outdir):
    sc = pd.read_csv(outdir / "source_comparison.csv").set_index("id")
    assert sc.loc["redesign.theta", "status"] == "close"  # 0.0856 vs "exactly" 0.09: -4.9 %
    assert sc.loc["redesign.theta", "rel_deviation"] == pytest.approx(-0.0489, abs=5e-5)
    for pid in ("original.theta", "claim.one_third.displacement", "claim.transient_ignored",
                "claim.no_spring_damage", "claim.one_third.stiffness"):
        assert sc.loc[pid, "status"] == "not_reproducible", pid
    for pid in ("k1", "k2", "redesign.wn", "redesign.beta", "claim.three_plates",
                "claim.damping_no_change", "fig.periods"):
        assert sc.loc[pid, "status"] == "reproduced", pid
    counts = sc["status"].value_counts().to_dict()
    assert counts == {"reproduced": 27, "not_reproducible": 5, "close": 1}


def test_changed_amplitude_kind_makes_dependent_rows_not_applicable(cfg, tmp_path):
    c = copy.deepcopy(cfg)
    c["excitation"]["amplitude_kind"] = "force"
    run_study("feeder_bowl", c, tmp_path / "fb")
    sc = pd.read_csv(tmp_path / "fb" / "source_comparison.csv").set_index("id")
    assert sc.loc["redesign.theta", "status"] == "not_applicable"
    assert sc.loc["k1", "status"] == "reproduced"  # does not depend on the excitation
    cf = pd.read_csv(tmp_path / "fb" / "tables" / "configurations.csv")
    assert set(cf["amplitude_kind"]) == {"force"}


def test_report_section_renders(outdir, tmp_path):
    from vibreport.report import build_report

    build_report(studies=["feeder_bowl"], results_dir=outdir.parent, out_dir=tmp_path / "report",
                 template_dir=ROOT / "templates", config={})
    md = (tmp_path / "report" / "report.md").read_text(encoding="utf-8")
    assert "the largest feasible amplitude is **5+1**" in md
    assert "the source's redesign: under the configured model its choice is the best" in md
    assert "None" not in md
    # issue 23: the advice needs two measurements, with the formula and the worked example
    assert "One amplitude cannot calibrate the model" in md
    assert "picks 7+0 (predicted 0.0838 rad, true 0.0964 rad, over the limit)" in md
    assert "Plates sized for that amplitude break" not in md and "is optimal" not in md
    html = (tmp_path / "report" / "feeder_bowl.html").read_text(encoding="utf-8")
    assert html.count('class="equation"') == 4


def _digests(root: Path) -> dict[str, str]:
    return {str(f.relative_to(root)): hashlib.sha256(f.read_bytes()).hexdigest()
            for f in sorted(root.rglob("*")) if f.suffix in (".csv", ".svg", ".json")}


@pytest.mark.slow
def test_rerun_is_byte_identical(cfg, outdir, tmp_path):
    run_study("feeder_bowl", copy.deepcopy(cfg), tmp_path / "again")
    assert _digests(outdir) == _digests(tmp_path / "again")


EDGE_CASES = {
    "none_feasible": {("constraint", "theta_max_rad"): 0.001},
    "force_reading": {("excitation", "amplitude_kind"): "force"},
    "fixed_guided_stokes": {("plates", "boundary_condition"): "fixed_guided",
                            ("air_damping", "formula"): "stokes_layer"},
    "small_inventory": {("plates", "types", "thick", "inventory"): 3, ("search", "n_thick"): [0, 3],
                        ("configurations", "original"): {"n_thick": 3, "n_thin": 1},
                        ("configurations", "one_removed"): {"n_thick": 2, "n_thin": 1},
                        ("configurations", "redesign"): {"n_thick": 1, "n_thin": 1}},
    "ring_120Hz_no_above": {("bowl", "inertia_model"): "thin_ring",
                            ("excitation", "frequency_Hz"): 120.0,
                            ("search", "report_above_resonance"): False},
}


@pytest.mark.slow
@pytest.mark.parametrize("case", sorted(EDGE_CASES))
def test_changed_inputs_run_and_every_check_still_passes(cfg, tmp_path, case):
    # the checks compare independent methods, so they must hold for any valid input
    c = copy.deepcopy(cfg)
    for path, value in EDGE_CASES[case].items():
        node = c
        for part in path[:-1]:
            node = node[part]
        node[path[-1]] = value
    run_study("feeder_bowl", c, tmp_path / "fb")
    checks = pd.read_csv(tmp_path / "fb" / "checks.csv")
    assert checks["passed"].all(), checks.loc[~checks["passed"], "id"].tolist()


def test_calibration_worked_example(outdir):
    """Issue 23: under the thin-ring truth, M0 from Theta(8+1) = 0.0664 rad with the disc
    model predicts 0.128 rad for 5+1 (truth 0.235) and picks 7+0 (0.096 rad, over the limit);
    both two-measurement procedures recover M0 and I_O and the truth's choice."""
    cal = pd.read_csv(outdir / "tables" / "calibration_example.csv").set_index("key")
    one = cal.loc["one_amplitude"]
    assert one.chosen_set == "7+0" and not one.true_within_limit
    assert one.theta_true_rad == pytest.approx(0.0964, abs=5e-4)
    for key in ("amplitude_and_frequency", "two_amplitudes"):
        row = cal.loc[key]
        assert row.M0_N_m == pytest.approx(20000.0, rel=1e-9)
        assert row.I_O_kg_m2 == pytest.approx(40.0 * 0.2286**2, rel=1e-9)  # m R^2
        assert bool(row.same_choice_as_truth) and bool(row.true_within_limit)
