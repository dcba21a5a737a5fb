"""bump_loads_and_sizing: bad input is refused in parse with the full key path, budgets hold."""

from __future__ import annotations

import copy

import pytest
from wf_helpers import set_path

from vibreport.config import ConfigError
from vibreport.studies.bump_loads_and_sizing import inputs
from vibreport.study import validate_config

ID = "bump_loads_and_sizing"


@pytest.fixture
def cfg(default_config):
    return copy.deepcopy(default_config[ID])


def test_default_parses(cfg):
    inp = inputs.parse(cfg)
    assert inp.vehicle.r == pytest.approx(0.2159)
    assert inp.strut.resolution_source is inputs.Resolution.SIN
    assert inp.cfd.fit is inputs.FitMethod.LOGLOG_FREE
    assert inp.quarter_car.dampers == (inputs.DamperChoice.AS_SOURCE,
                                       inputs.DamperChoice.CORRECTED)
    assert len(inp.search.indices) == 17 and inp.search.indices[0] == 4.0


@pytest.mark.parametrize(("key", "value", "path", "words"), [
    ("sudden_bump.edge_height_m", 0.25, "sudden_bump.edge_height_m", "wheel radius"),
    ("sudden_bump.edge_height_m", 0.2159, "sudden_bump.edge_height_m", "wheel radius"),
    ("sudden_bump.contact_time_s", 0.0, "sudden_bump.contact_time_s", "> 0"),
    ("sudden_bump.contact_time_s", -0.006, "sudden_bump.contact_time_s", "> 0"),
    ("sudden_bump.contact_time_s", 0.02, "sudden_bump.contact_time_s", "climb time"),
    ("strut.horizontal_offset_A_m", 0.30, "strut.horizontal_offset_A_m", "does not close"),
    ("strut.horizontal_offset_A_m", 0.45, "strut.horizontal_offset_A_m", "does not close"),
    ("strut.length_B_m", 0.05, "strut.horizontal_offset_A_m", "does not close"),
    ("spring.corrected_spring_index", 0.94, "spring.corrected_spring_index", "Wahl"),
    ("spring.corrected_spring_index", 1.0, "spring.corrected_spring_index", "Wahl"),
    ("spring_search.index_min", 1.0, "spring_search.index_min", "Wahl"),
    ("spring.fatigue_check.source_c_max", 0.9, "spring.fatigue_check.source_c_max", "Wahl"),
    ("spring_search.index_max", 3.0, "spring_search.index_max", ">="),
    ("gradual_bump.height_m", 2.0, "gradual_bump.height_m", "half the width"),
    ("vehicle.mass_vehicle_kg", 0.0, "vehicle.mass_vehicle_kg", "> 0"),
    ("vehicle.rear_share_vehicle_and_rider", 1.5, "vehicle.rear_share_vehicle_and_rider", "<= 1"),
    ("quarter_car.unsprung_mass_kg", 300.0, "quarter_car.unsprung_mass_kg", "sprung mass"),
    ("quarter_car.dampers", ["as_source", "as_source"], "quarter_car.dampers", "repeat"),
    ("quarter_car.dampers", ["soft"], "quarter_car.dampers[0]", "one of"),
    ("cfd.force_N", [1.0, 2.0, 3.0], "cfd.force_N", "as many entries"),
    ("cfd.fit", "spline", "cfd.fit", "one of"),
    ("cfd.p_after_Pa", 5e7, "cfd.p_after_Pa", "<"),
    ("spring.P_min_N", 2e5, "spring.P_min_N", "<"),
    ("damper.rod_diameter_m", 0.04, "damper.rod_diameter_m", "piston diameter"),
    ("damper.levels", 1, "damper.levels", ">= 2"),
    ("sensitivity.speeds_m_s", [10.0, 5.0], "sensitivity.speeds_m_s", "increasing"),
    ("sensitivity.edge_heights_m", [0.05, 0.3], "sensitivity.edge_heights_m", "wheel radius"),
    ("strut.source_resolution", "tan", "strut.source_resolution", "one of"),
])
def test_bad_input_names_the_key(cfg, key, value, path, words):
    with pytest.raises(ConfigError) as err:
        inputs.parse(set_path(cfg, key, value))
    assert err.value.path == f"{ID}.{path}"
    assert words in str(err.value)


@pytest.mark.parametrize(("key", "value", "path", "budget"), [
    ("damper.levels", 5000, "damper.levels", "budget.max_levels"),
    ("spring.load_steps", 5000, "spring.load_steps", "budget.max_levels"),
    ("quarter_car.time_step_s", 1e-8, "quarter_car.time_step_s", "budget.max_quarter_car_steps"),
    ("quarter_car.history_points", 50000, "quarter_car.history_points",
     "budget.max_history_rows"),
    ("cfd.bootstrap_samples", 10**7, "cfd.bootstrap_samples", "budget.max_bootstrap_samples"),
    ("spring_search.active_turns_max", 100000, "spring_search.active_turns_max",
     "budget.max_spring_candidates"),
    ("sensitivity.speeds_m_s", [1.0 + i for i in range(3000)], "sensitivity.speeds_m_s",
     "budget.max_sensitivity_cells"),
])
def test_budgets(cfg, key, value, path, budget):
    with pytest.raises(ConfigError) as err:
        inputs.parse(set_path(cfg, key, value))
    assert err.value.path == f"{ID}.{path}"
    msg = str(err.value)
    assert f"{ID}.{budget}" in msg
    assert "estimated cost" in msg
    assert "largest" in msg or "smallest" in msg


def test_cfd_points_budget(cfg):
    cfg["cfd"]["velocity_m_s"] = [0.1 + 1e-3 * i for i in range(1500)]
    cfg["cfd"]["force_N"] = [1e3 + i for i in range(1500)]
    with pytest.raises(ConfigError) as err:
        inputs.parse(cfg)
    assert err.value.path == f"{ID}.cfd.velocity_m_s"
    assert f"{ID}.budget.max_cfd_points" in str(err.value)


def test_cost_estimate_of_the_default(cfg):
    steps, cases = inputs.quarter_car_steps(inputs.parse(cfg))
    assert cases == 18  # 3 profiles x 2 speeds x (2 dampers + the recommended spring)
    assert 1e6 < steps < 2e6


def test_schema_refuses_before_parse(default_config, schema):
    bad = copy.deepcopy(default_config)
    bad[ID]["sudden_bump"]["contact_time_s"] = -1.0
    with pytest.raises(ConfigError) as err:
        validate_config(bad, schema, studies=[ID])
    assert err.value.path == f"{ID}.sudden_bump.contact_time_s"
    bad = copy.deepcopy(default_config)
    bad[ID]["strut"]["typo_key"] = 1.0
    with pytest.raises(ConfigError) as err:
        validate_config(bad, schema, studies=[ID])
    assert err.value.path == f"{ID}.strut.typo_key"
    bad = copy.deepcopy(default_config)
    bad[ID]["strut"]["horizontal_offset_A_m"] = 0.5
    with pytest.raises(ConfigError) as err:  # schema passes, parse refuses
        validate_config(bad, schema, studies=[ID])
    assert err.value.path == f"{ID}.strut.horizontal_offset_A_m"


def test_source_index_below_one_is_shown_and_flagged(cfg):
    """The source's own C = 0.937: no error, the row is shown and flagged invalid."""
    from vibreport.studies.bump_loads_and_sizing import chain

    cols = chain.build(inputs.parse(cfg))
    vt = chain.verdict_table(cols).set_index("verdict")
    assert "invalid (C <= 1)" in vt.loc["spring_geometry", "as_source_verdict"]
    assert "invalid (C <= 1)" in vt.loc["spring_geometry", "textbook_verdict"]
    rules = chain.rule_rows(cols)
    src = rules[rules["column"] == "as_source"]
    assert list(src["wahl_validity"])[-2:] == ["invalid (C <= 1)", "invalid (C <= 1)"]
    assert (src["inner_diameter_mm"].iloc[-2:] < 0).all()
