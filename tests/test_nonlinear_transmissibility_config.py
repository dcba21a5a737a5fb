"""nonlinear_transmissibility: bad input gives one ConfigError naming the key; results untouched."""

from __future__ import annotations

import copy

import pytest
from wf_helpers import set_path

from vibreport.config import ConfigError
from vibreport.studies.nonlinear_transmissibility import inputs
from vibreport.study import run_study, validate_config

S = "nonlinear_transmissibility"


@pytest.fixture()
def cfg(default_config):
    return copy.deepcopy(default_config[S])


CASES = [
    ("forced_response.cases.0.m", 0.0, "forced_response.cases[0].m"),
    ("forced_response.cases.1.n", -0.5, "forced_response.cases[1].n"),
    ("sweeps.fig_3_10_tr_vs_r_m.m.1", 0.0, "sweeps.fig_3_10_tr_vs_r_m.m[1]"),
    ("sweeps.fig_3_11_tr_vs_r_n.n.0", -1.0, "sweeps.fig_3_11_tr_vs_r_n.n[0]"),
    ("system.spring.design_power", 0.0, "system.spring.design_power"),
    ("sweeps.fig_3_10_tr_vs_r_m.X.0", 0.0, "sweeps.fig_3_10_tr_vs_r_m.X[0]"),
    ("sweeps.fig_3_12_tr_vs_r_X.X.2", -5e-3, "sweeps.fig_3_12_tr_vs_r_X.X[2]"),
    ("time_domain.prescribed_X_overlay.X", 0.0, "time_domain.prescribed_X_overlay.X"),
    ("forced_response.omega.num", 0, "forced_response.omega.num"),
    ("forced_response.omega.num", 1, "forced_response.omega.num"),
    ("forced_response.omega.auto", [5.0, 1.0], "forced_response.omega.auto"),
    ("forced_response.cases.0.n", 5.0, "forced_response.cases[0].n"),
    ("forced_response.cases.0.m", 7.0, "forced_response.cases[0].m"),
    ("system.spring.design_power", 0.1, "system.spring.design_power"),
    ("sweeps.r.stop", 0.05, "sweeps.r.stop"),
    ("time_domain.points.3.1", 0.0, "time_domain.points[3][1]"),
    ("time_domain.points.0.4", -70.0, "time_domain.points[0][4]"),
    ("multi_harmonic.n_harmonics", [0, 2], "multi_harmonic.n_harmonics[0]"),
    ("multi_harmonic.n_harmonics", [4, 2], "multi_harmonic.n_harmonics[1]"),
    ("multi_harmonic.n_harmonics", [], "multi_harmonic.n_harmonics"),
]


@pytest.mark.parametrize(("path", "value", "key"), CASES)
def test_bad_value_names_the_key(cfg, path, value, key):
    set_path(cfg, path, value)
    with pytest.raises(ConfigError) as e:
        inputs.parse(cfg)
    msg = str(e.value)
    assert f"config error at {S}.{key}:" in msg
    assert "\n" not in msg


def test_costly_time_domain_is_refused_with_estimate_and_budget(cfg):
    cfg["time_domain"]["points"] = cfg["time_domain"]["points"] * 40  # 760 points
    with pytest.raises(ConfigError) as e:
        inputs.parse(cfg)
    msg = str(e.value)
    assert f"{S}.time_domain.points:" in msg
    assert f"{S}.time_domain.max_periods_budget = 1.5e+06" in msg
    assert "time_domain.max_periods = 3000 (default): largest allowed value " in msg
    largest = int(msg.split("time_domain.max_periods = 3000 (default): largest allowed value ")[1]
                  .split(";")[0])
    cfg["time_domain"]["max_periods"] = largest
    inputs.parse(cfg)  # the value the message offers is accepted


def test_costly_root_scan_and_continuation_are_refused(cfg):
    bad = copy.deepcopy(cfg)
    bad["forced_response"]["omega"]["num"] = 100_000
    with pytest.raises(ConfigError, match=r"forced_response\.omega\.num.*max_root_evaluations"):
        inputs.parse(bad)
    bad = copy.deepcopy(cfg)
    bad["multi_harmonic"]["n_harmonics"] = [1, 2, 4, 8, 16, 64]
    bad["multi_harmonic"]["aft_samples"] = 1024
    with pytest.raises(ConfigError, match=r"multi_harmonic\.n_harmonics.*max_cost"):
        inputs.parse(bad)


def test_aft_samples_must_resolve_the_highest_harmonic(cfg):
    cfg["multi_harmonic"]["aft_samples"] = 64
    with pytest.raises(ConfigError, match=r"multi_harmonic\.aft_samples"):
        inputs.parse(cfg)


def test_reference_case_ids(cfg):
    cfg["time_domain"]["reference"]["cases"] = ["T99"]
    with pytest.raises(ConfigError, match=r"time_domain\.reference\.cases\[0\]"):
        inputs.parse(cfg)


def test_schema_and_study_checks_through_validate_config(default_config, schema):
    full = copy.deepcopy(default_config)
    validate_config(full, schema, studies=[S])
    full[S]["forced_response"]["cases"][0]["damper"] = "magic"
    with pytest.raises(ConfigError, match=r"nonlinear_transmissibility\.forced_response\.cases\[0\]"
                                          r"\.damper"):
        validate_config(full, schema, studies=[S])
    full = copy.deepcopy(default_config)
    full[S]["system"]["spring"]["typo"] = 1.0
    with pytest.raises(ConfigError, match=r"system\.spring\.typo"):
        validate_config(full, schema, studies=[S])


def test_bad_config_leaves_results_untouched(cfg, tmp_path):
    out = tmp_path / S
    out.mkdir()
    (out / "keep.txt").write_text("old")
    cfg["multi_harmonic"]["n_harmonics"] = [0]
    with pytest.raises(ConfigError):
        run_study(S, cfg, out)
    assert (out / "keep.txt").read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == [S]


def test_parse_types(cfg):
    inp = inputs.parse(cfg)
    assert inp.linearization.spring is inputs.Criterion.ENERGY
    assert inp.forced_response.cases[0].damper is inputs.Damper.ILLUSTRATIVE
    assert inp.k_m(1.0) == pytest.approx(1e6)
    assert inp.c_n(0.8) == pytest.approx(103555.16)
    assert inp.c_n(1.0, "illustrative") == pytest.approx(2870.54)
    assert inp.forced_response.omega[0] == pytest.approx(0.1435 * inp.w_n0) and inp.forced_response.omega[-1] == pytest.approx(17.22 * inp.w_n0)
    assert inp.time_domain.sweep.max_points() >= len(inp.time_domain.sweep.coarse())
