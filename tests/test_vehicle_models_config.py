"""vehicle_models: bad input is refused with the key named; budgets; the default run's contract."""

from __future__ import annotations

import copy

import numpy as np
import pandas as pd
import pytest
from wf_helpers import set_path

from vibreport.config import ConfigError, load_yaml
from vibreport.studies.vehicle_models import inputs
from vibreport.study import run_study

TABLES = {
    "modes": ["model", "mode", "frequency_Hz", "damping_ratio", "shape"],
    "pid_step": ["gains", "rise_time_s", "overshoot_pct", "settling_time_s", "steady_state"],
    "ride_comfort": ["model", "road_class", "speed_km_h", "a_w_m_s2", "travel_rms_m",
                     "tyre_load_rms_N", "comfort_band"],
}


@pytest.fixture()
def cfg(repo):
    return copy.deepcopy(load_yaml(repo / "config" / "config.yaml")["vehicle_models"])


@pytest.mark.parametrize("key,value,path", [
    ("m1_sdof.cases.source.m", 0.0, "vehicle_models.m1_sdof.cases.source.m"),
    ("m1_sdof.cases.plausible_quarter.k", -1.0, "vehicle_models.m1_sdof.cases.plausible_quarter.k"),
    ("m2b_quarter_car.m1", -60.0, "vehicle_models.m2b_quarter_car.m1"),
    ("m2b_quarter_car.k1", 0.0, "vehicle_models.m2b_quarter_car.k1"),
    ("m2a_pitch_bounce.J", 0.0, "vehicle_models.m2a_pitch_bounce.J"),
    ("m2a_pitch_bounce.l_f", 3.0, "vehicle_models.m2a_pitch_bounce.l_f"),
    ("m3_seat.k2_cases", [5700.0, -1.0], "vehicle_models.m3_seat.k2_cases[1]"),
    ("m4_rig.m", 0.0, "vehicle_models.m4_rig.m"),
    ("m5_roller.d", 0.0, "vehicle_models.m5_roller.d"),
    ("road.sine.speeds_km_h", [0.0, -10.0], "vehicle_models.road.sine.speeds_km_h[1]"),
    ("road.bump.speeds_km_h", [-5.0], "vehicle_models.road.bump.speeds_km_h[0]"),
    ("road.random.speeds_km_h", [50.0, 0.0], "vehicle_models.road.random.speeds_km_h[1]"),
    ("road.random.classes", ["A", "Z"], "vehicle_models.road.random.classes[1]"),
    ("road.random.realisation.road_class", "K", "vehicle_models.road.random.realisation.road_class"),
    ("payload.road_class", "a", "vehicle_models.payload.road_class"),
    ("road.random.f_max_Hz", 600.0, "vehicle_models.road.random.realisation.fs_Hz"),
    ("m4_rig.metrics.rise", [0.9, 0.1], "vehicle_models.m4_rig.metrics.rise"),
    ("m4_rig.plant_form", "massless", "vehicle_models.m4_rig.plant_form"),
    ("m4_rig.gain_sets", [{"id": "Bad Id", "kp": 1.0, "ki": 1.0, "kd": 1.0}],
     "vehicle_models.m4_rig.gain_sets[0].id"),
    ("road.bump.dt", 5.0, "vehicle_models.road.bump.dt"),
    ("m1_sdof.step.n_points", 1, "vehicle_models.m1_sdof.step.n_points"),
    ("m4_rig.c", 0.0, "vehicle_models.m4_rig.c"),
    ("road.random.spatial_band_cyc_m", [2.0, 1.0], "vehicle_models.road.random.spatial_band_cyc_m"),
    ("road.random.f_min_Hz", "low", "vehicle_models.road.random.f_min_Hz"),
])

def test_bad_input_names_the_key(cfg, key, value, path):
    set_path(cfg, key, value)
    with pytest.raises(ConfigError) as err:
        inputs.parse(cfg)
    assert err.value.path == path
    assert str(err.value).startswith(f"config error at {path}:")


def test_undamped_ride_models_are_refused(cfg):
    """A random road drives an undamped mode to an unbounded response: refused in parse."""
    set_path(cfg, "m2b_quarter_car.c1", 0.0)
    set_path(cfg, "m2b_quarter_car.c2", 0.0)
    with pytest.raises(ConfigError) as err:
        inputs.parse(cfg)
    assert err.value.path == "vehicle_models.m2b_quarter_car.c2"


def test_missing_key_is_named(cfg):
    del cfg["m2b_quarter_car"]["c2"]
    with pytest.raises(ConfigError, match="m2b_quarter_car.c2"):
        inputs.parse(cfg)


@pytest.mark.parametrize("key,value,budget", [
    ("m1_sdof.step.n_points", 5_000_000, "max_time_samples"),
    ("road.bump.dt", 1e-7, "max_time_samples"),
    ("m4_rig.long_n_points", 10_000_000, "max_time_samples"),
    ("m1_sdof.bode.n_points", 1_000_000, "max_frequency_points"),
    ("road.random.realisation.duration", 1e5, "max_realisation_samples"),
])
def test_every_size_has_a_budget(cfg, key, value, budget):
    set_path(cfg, key, value)
    with pytest.raises(ConfigError) as err:
        inputs.parse(cfg)
    msg = str(err.value)
    assert err.value.path == f"vehicle_models.{key}"
    assert f"vehicle_models.budget.{budget}" in msg
    assert "estimate" in msg and ("largest allowed" in msg or "smallest allowed" in msg)


def test_budget_limit_value_is_accepted(cfg):
    est = inputs.cost_estimates(inputs.parse(cfg))["budget.max_time_samples"]
    total = sum(t.amount for t in est)
    step = next(t for t in est if t.key == "m1_sdof.step.n_points")
    room = cfg["budget"]["max_time_samples"] - (total - step.amount)
    cfg["m1_sdof"]["step"]["n_points"] = int(room // step.scale)
    inputs.parse(cfg)
    cfg["m1_sdof"]["step"]["n_points"] += 1
    with pytest.raises(ConfigError):
        inputs.parse(cfg)


def test_rejected_run_leaves_results_unchanged(cfg, tmp_path):
    out = tmp_path / "vehicle_models"
    out.mkdir()
    (out / "marker.txt").write_text("previous result")
    cfg["m2b_quarter_car"]["m2"] = -500.0
    with pytest.raises(ConfigError):
        run_study("vehicle_models", cfg, out)
    assert (out / "marker.txt").read_text() == "previous result"
    assert not (tmp_path / ".vehicle_models.partial").exists()


def test_inputs_import_light():
    import subprocess
    import sys

    code = ("import sys, vibreport.studies.vehicle_models as m; "
            "bad = [x for x in ('scipy', 'control', 'matplotlib', 'pandas', 'numba') "
            "if x in sys.modules]; print(bad)")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert "control" not in res.stdout and "scipy" not in res.stdout


def test_default_run_contract(default_results):
    out = default_results("vehicle_models")
    for name, cols in TABLES.items():
        df = pd.read_csv(out / "tables" / f"{name}.csv")
        assert list(df.columns[: len(cols)]) == cols
    modes = pd.read_csv(out / "tables" / "modes.csv")
    assert set(modes.model) == {"m1", "m2a", "m2b", "m3", "m5"}
    pid = pd.read_csv(out / "tables" / "pid_step.csv")
    bad = pid[pid.gains == "unstable_example"].iloc[0]
    assert not bad.stable and np.isnan(bad.rise_time_s) and np.isnan(bad.steady_state)
    ride = pd.read_csv(out / "tables" / "ride_comfort.csv")
    assert set(ride.road_class) == {"A", "B", "C", "D"}
    checks = pd.read_csv(out / "checks.csv")
    assert checks.passed.all()
    assert len(checks) > 100
    comp = pd.read_csv(out / "source_comparison.csv", keep_default_na=False)
    status = dict(zip(comp.id, comp.status, strict=True))
    assert status["q2.eigen_value"] == "reproduced"
    assert status["q2.x"] == "source_error"
    assert status["q3.eigen_value"] == "not_reproducible"
    assert status["q4.max_force"] == "source_error"
    claims = pd.read_csv(out / "claims.csv")
    assert not claims.claim.str.contains(r"[{}]").any()  # every sentence fully formatted
    assert set(claims.about) == {"inputs", "source"} and "summary" in set(claims.id)


@pytest.mark.slow
@pytest.mark.parametrize("change", [{"ki": 30000.0}, {"plant_form": "physical"}])
def test_unstable_or_physical_rig_runs_through(cfg, tmp_path, change):
    cfg["m4_rig"].update(change)
    run_study("vehicle_models", cfg, tmp_path / "vehicle_models")
    pid = pd.read_csv(tmp_path / "vehicle_models" / "tables" / "pid_step.csv")
    src = pid[pid.gains == "source"].iloc[0]
    if "ki" in change:
        assert not src.stable and np.isnan(src.rise_time_s) and "+" in src.poles
    else:
        assert src.rise_time_s == pytest.approx(42.4, abs=0.05)
    checks = pd.read_csv(tmp_path / "vehicle_models" / "checks.csv")
    assert checks.passed.all()
    comp = pd.read_csv(tmp_path / "vehicle_models" / "source_comparison.csv",
                       keep_default_na=False)
    if "ki" in change:  # the printed gains depend on ki
        assert "not_applicable" in set(comp.status)
    else:  # no printed value depends on the plant form (the coefficients are c/m, k/m)
        assert "not_applicable" not in set(comp[comp.kind != "statement"].status)


def test_audit_counts_only_printed_numbers(repo):
    """Issue 22: inputs echoed back are kind input, back-solved ones circular; the unchecked
    statements are not labelled not_reproducible; q3.eigen_value shows no arbitrary value."""
    from vibreport.study import load_printed

    printed = load_printed("vehicle_models")
    for pid in ("q1.road_amplitude", "q1.speed_limit", "q1.k_c", "q2.forced_inputs",
                "q2.sweep", "q3.table", "q4.gains", "q4.time_grid", "q5.inputs"):
        assert printed[pid]["kind"] == "input", pid
    for pid in ("q1.rate_constant", "q2.eigen_value", "q2.f_T"):
        assert printed[pid]["kind"] == "circular", pid
    assert "0.0248 N" in printed["q2.x"]["note"]
    assert "10 s" not in printed["q4.zn_used"]["note"]  # computed from the inputs instead


def _build_and_render(repo, tmp_path, edits):
    """Run the quick build with ``edits`` (dotted keys), render the page; return (out, prose)."""
    from vibreport.config import load_config
    from vibreport.report import study_context

    cfg = load_config(repo / "config" / "config.yaml",
                      repo / "config" / "quick.yaml")["vehicle_models"]
    for k, v in edits.items():
        set_path(cfg, k, v)
    out = tmp_path / "vehicle_models"
    run_study("vehicle_models", cfg, out, quick=[], save_figures=False)
    ctx = study_context("vehicle_models", 4, tmp_path, repo / "templates")
    return out, " ".join(ctx["prose"]["md"].values())


@pytest.mark.slow
def test_physical_plant_form_builds_and_renders(repo, tmp_path):
    """Issue 19: plant_form: physical failed the report with an UndefinedError."""
    out, md = _build_and_render(repo, tmp_path, {"m4_rig.plant_form": "physical"})
    assert pd.read_csv(out / "checks.csv").passed.astype(str).eq("True").all()
    assert "110 s^2 + 1100 s + 5500" in md  # the physical plant, rendered from the inputs
    assert "source_mass_normalised plant" in md  # the other form's row is named by its form


@pytest.mark.slow
def test_edited_rig_is_what_the_page_says(repo, tmp_path):
    """Issue 19: m = 130, k = 6500 built but the page kept 1/(s^2 + 10 s + 50), 5.5 kN/m and
    the q4.zn_used note kept c/m = 10 (it is 8.46)."""
    out, md = _build_and_render(repo, tmp_path, {"m4_rig.m": 130.0, "m4_rig.k": 6500.0})
    assert "s^2 + 8.46154 s + 50" in md
    assert "s^2 + 10 s + 50" not in md
    assert "k = 6.5 kN per metre" in md and "k = 5.5 kN" not in md
    comp = pd.read_csv(out / "source_comparison.csv", keep_default_na=False)
    note = comp.loc[comp.id == "q4.zn_used", "note"].iloc[0]
    assert "8.462 s" in note and "10 s" not in note
    assert pd.read_csv(out / "checks.csv").passed.astype(str).eq("True").all()


def test_template_holds_no_verdict_or_input_value(repo):
    """Every verdict and input value of the page comes from a claim or from the results."""
    import re

    text = (repo / "templates" / "studies" / "vehicle_models.md.j2").read_text()
    bare = re.sub(r"\{\{.*?\}\}|\{%.*?%\}", "", text, flags=re.S)
    for literal in ("5.5 kN", "10s + 50", "10 s + 50", "25 t", "1.58e-9", "0.5–80", "7.946",
                    "−3.0976e10", "6 m", "5 cm", "10 mm", "worse", "better", "km/h the wheel lifts",
                    "not uncomfortable", "fairly uncomfortable", "harmful", "robust",
                    "reproduced exactly", "45–50 %", "2.5 kN", "0.02 kN"):
        assert literal not in bare, literal
