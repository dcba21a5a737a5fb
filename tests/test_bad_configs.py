"""Bad configs, as a careless user would write them: one table, each case a clear refusal.

Each case edits one key of the repository's config (a dotted path with list
indices, ``central_difference.cases[0].dt``), validates in-process (no
Snakemake) and expects a one-line ``ConfigError`` that names the key and
contains the fragment. The classes (issue 12): numbers that are not numbers,
integers, ids and text, convergence lists, sizes without a budget, plus the
refusals that already worked (ranges, shapes, unknown and missing keys).
"""

from __future__ import annotations

import copy
import math
import re

import pytest

from vibreport.config import ConfigError
from vibreport.study import validate_config

NAN, INF = math.nan, math.inf
CD, TMD, FB = "central_difference", "tuned_mass_dampers", "feeder_bowl"
VM = "vehicle_models"
DELETE = object()  #: remove the key instead of setting it

# (dotted key, bad value, expected fragment); the message must also name the key
CASES = [
    # -- numbers that are not numbers: refused before anything else, key named
    (f"{CD}.load.omega", INF, "must be a finite number"),
    (f"{CD}.load.omega", NAN, "must be a finite number"),
    (f"{CD}.cases[0].t_end", NAN, "must be a finite number"),
    (f"{CD}.initial_conditions.x0", [NAN, 0.0], "must be a finite number"),
    (f"{CD}.system.M", [[NAN, 0.0], [0.0, 100.0]], "must be a finite number"),
    (f"{CD}.sdof_car.zeta", [0.0, -INF], "must be a finite number"),
    (f"{FB}.excitation.frequency_Hz", INF, "must be a finite number"),
    (f"{FB}.frf.f_max_Hz", INF, "must be a finite number"),
    (f"{VM}.road.sine.amplitude", NAN, "must be a finite number"),
    (f"{VM}.budget.max_time_samples", -INF, "must be a finite number"),
    (f"{VM}.road.bump.speeds_km_h", [10, 30, "fast\n"], "must not contain control characters"),
    (f"{TMD}.example_v2_250t.fO_Hz", NAN, "must be a finite number"),
    (f"{TMD}.simulation.warmup_s", INF, "must be a finite number"),
    (f"{TMD}.simulation.max_sample_steps", NAN, "must be a finite number"),
    (f"{TMD}.simulation.n_samples", 10**30, "must be at most"),
    # -- integers: an exact integral float is converted (test below), others refused
    (f"{TMD}.simulation.n_samples", 100.5, "must be of type integer (a whole number)"),
    (f"{FB}.frf.n_points", 3001.25, "must be of type integer"),
    (f"{FB}.plates.types.thick.inventory", "8", "must be of type integer"),
    (f"{TMD}.linear_charts.fig2.n_f", True, "must be of type integer"),
    # -- ids and text: full match, no control characters
    (f"{CD}.cases[0].id", "ex1\n", "must not contain control characters"),
    (f"{CD}.cases[0].id", "ex 1", "must match the pattern"),
    (f"{CD}.cases[0].id", "../ex1", "must match the pattern"),
    (f"{CD}.cases[1].id", "example_1", "case ids must be unique"),
    (f"{FB}.plates.material", "steel\nplate", "must not contain control characters"),
    # -- convergence lists: strictly decreasing / distinct
    (f"{CD}.checks.convergence_dt", [0.01, 0.01, 0.01], "must be strictly decreasing"),
    (f"{CD}.checks.convergence_dt", [0.01, 0.02, 0.04], "must be strictly decreasing"),
    (f"{CD}.sdof_car.dt", [0.01, 0.01], "must be strictly decreasing"),
    (f"{CD}.checks.sweep_dt", [0.01, 0.02, 0.01], "entries must be distinct"),
    (f"{CD}.checks.stability_dt", [0.08, 0.08], "entries must be distinct"),
    # -- sizes with a cost budget: estimate, budget key and the largest allowed value
    (f"{TMD}.simulation.n_samples", 1_000_000_000, "max_sample_steps"),
    (f"{TMD}.linear_charts.fig2.n_f", 100_000_000,
     ("estimated points 7e+08 exceeds the budget tuned_mass_dampers.budget.max_points = 1e+06; "
      "largest allowed value: 139485")),
    (f"{TMD}.linear_charts.fig3.n_zeta2", 10**8, "largest allowed value: 245093"),
    (f"{TMD}.linear_charts.optimum_mu_values", [0.01 + 1e-6 * i for i in range(20_000)],
     "largest allowed length: 492 (now 20000)"),
    (f"{FB}.frf.n_points", 1_000_000_000,
     "exceeds the budget feeder_bowl.budget.max_points = 2e+06; largest allowed value: 87819"),
    (f"{FB}.time_response.n_points", 1_000_000_000, "largest allowed value: 170137"),
    (f"{FB}.time_response.t_step_s", 1e-9, "smallest allowed value: 3.918e-05"),
    (f"{CD}.cases", [{"id": f"c{i}", "dt": 0.04, "t_end": 1.0} for i in range(20_000)],
     ("budget central_difference.budget.max_points = 2e+06; largest allowed length: 12613 (now "
      "20000)")),
    (f"{CD}.budget.max_points", NAN, "must be a finite number"),
    (f"{FB}.assumed_not_from_source.zeta_startup", [0.01, 0.02, 0.03, 0.04, 0.05],
     "must have at most 4 item(s)"),
    (f"{TMD}.linear_charts.fig2.zeta2_values", [0.01 * (i + 1) for i in range(11)],
     "must have at most 10 item(s)"),
    (f"{FB}.budget.max_points", 0, "must be > 0"),
    # -- refusals that already worked: ranges, types, enums, keys, shapes
    (f"{CD}.cases[0].dt", -0.04, "-0.04 is not allowed; must be > 0"),
    (f"{CD}.cases[0].dt", 0, "must be > 0"),
    (f"{CD}.cases[0].t_end", 0.01, "must be >= dt"),
    (f"{CD}.load.omega", "fast", "must be of type number"),
    (f"{CD}.load.omega", "1e10x", "must be of type number (write numbers without quotes"),
    (f"{CD}.system.M", [[50.0, 1.0], [0.0, 100.0]], "must be symmetric"),
    (f"{CD}.system.M", [[-50.0, 0.0], [0.0, 100.0]], "must be positive definite"),
    (f"{CD}.system.K", [[3000.0, -1200.0, 0.0], [-1200.0, 51000.0, 0.0]], "must be a square matrix"),
    (f"{CD}.load.amplitude", [500.0], "must have 2 entries, one per DOF"),
    (f"{CD}.checks.steady_state_window", [10.0, 10.1], "one load period"),
    (f"{CD}.checks.convergence_dt", [0.04, 0.02], "at least 3 item(s)"),
    (f"{CD}.cases[0].dtt", 0.04, "unknown key"),
    (f"{CD}.cases[0].dt", DELETE, "this key is required"),
    (f"{CD}.enabled", "yes please", "must be of type boolean"),
    (f"{TMD}.constants.zeta2_normalisation", "secondary", "must be one of"),
    (f"{TMD}.linear_charts.fig2.mu", 0.0, "must be > 0"),
    (f"{TMD}.linear_charts.fig2.f_max", 0.0, "must be > 0"),
    (f"{TMD}.example_v2_250t.zeta1", -0.01, "must be > 0"),
    (f"{TMD}.simulation.batch_size", 1000, "must be <= n_samples"),
    (f"{TMD}.simulation.n_samples", 1, "must be >= 2"),
    (f"{TMD}.simulation.force_band_over_OmegaO", [0.0, 40.0], "Nyquist"),
    (f"{TMD}.simulation.calibration", "median", "must be one of"),
    (f"{FB}.bowl.mass_kg", -40.0, "must be > 0"),
    (f"{FB}.bowl.inertia_model", "cube", "must be one of"),
    (f"{FB}.plates.types.thick.inventory", -1, "must be >= 0"),
    (f"{FB}.configurations.redesign.n_thick", 9, "must not exceed plates.types.thick.inventory"),
    (f"{FB}.search.n_thick", [0, 9], "max must not exceed plates.types.thick.inventory"),
    (f"{FB}.search.n_thick", [5, 2], "0 <= min <= max"),
    (f"{FB}.frf.f_min_Hz", 200.0, "must be > frf.f_min_Hz"),
    (f"{FB}.air_damping.l1_m", 0.1, "must be > air_damping.h_m"),
    (f"{FB}.assumed_not_from_source.zeta_structural", [0.5, 1.5], "must be < 1"),
    (f"{FB}.time_response.startup_t_end_s", 1e-5, "must exceed time_response.t_start_s"),
    (f"{FB}.typo_key", 1, "unknown key"),
    ("nosuch_study", {"enabled": True}, "unknown key"),
]


def _parts(dotted: str) -> list:
    parts: list = []
    for name, index in re.findall(r"([^.\[\]]+)|\[(\d+)\]", dotted):
        parts.append(int(index) if index else name)
    return parts


def _edit(cfg: dict, dotted: str, value) -> dict:
    cfg = copy.deepcopy(cfg)
    *head, last = _parts(dotted)
    node = cfg
    for p in head:
        node = node[p]
    if value is DELETE:
        del node[last]
    else:
        node[last] = copy.deepcopy(value)
    return cfg


def _case_id(case) -> str:
    key, value, _ = case
    return f"{key}={value!r}"[:60]


@pytest.mark.parametrize(("key", "value", "fragment"), CASES, ids=[_case_id(c) for c in CASES])
def test_bad_config_is_refused_with_one_line(default_config, schema, key, value, fragment):
    cfg = _edit(default_config, key, value)
    with pytest.raises(ConfigError) as err:
        validate_config(cfg, schema)
    message = str(err.value)
    assert fragment in message
    assert "\n" not in message
    # the message names the edited key (or a key inside it)
    shown = message.split(":", 1)[0].removeprefix("config error at ")
    assert shown.startswith(key.split("[")[0].rsplit(".", 1)[0]), message


def test_table_covers_every_class():
    fragments = " ".join(f for _, _, f in CASES)
    for needed in ("finite number", "type integer", "control characters", "pattern",
                   "strictly decreasing", "distinct", "max_sample_steps", "unknown key",
                   "required"):
        assert needed in fragments


@pytest.mark.parametrize(("key", "value"), [
    (f"{TMD}.simulation.n_samples", 100.0),
    (f"{FB}.frf.n_points", 3001.0),
    (f"{TMD}.linear_charts.fig2.n_f", 801.0),
    (f"{FB}.search.n_thick", [0.0, 8.0]),
])
def test_integral_float_at_an_integer_key_is_converted(default_config, schema, key, value):
    cfg = _edit(default_config, key, value)
    validate_config(cfg, schema)
    *head, last = _parts(key)
    node = cfg
    for p in head:
        node = node[p]
    got = node[last]
    for x in got if isinstance(got, list) else [got]:
        assert type(x) is int


def test_disabled_section_is_checked_when_named(default_config, schema):
    """`vibreport run <study>` validates that study even if it is disabled."""
    cfg = _edit(default_config, f"{FB}.bowl.radius_m", -1.0)
    cfg = _edit(cfg, f"{FB}.enabled", False)
    with pytest.raises(ConfigError, match="feeder_bowl.bowl.radius_m"):
        validate_config(cfg, schema)  # the schema sees every section
    cfg = _edit(default_config, f"{FB}.air_damping.l1_m", 0.1)  # a study-level check
    cfg = _edit(cfg, f"{FB}.enabled", False)
    validate_config(cfg, schema)  # disabled: the workflow does not run it
    with pytest.raises(ConfigError, match="feeder_bowl.air_damping.l1_m"):
        validate_config(cfg, schema, studies=[FB])


@pytest.mark.parametrize(("key", "largest"), [
    (f"{TMD}.linear_charts.fig2.n_f", 139485),
    (f"{FB}.frf.n_points", 87819),
])
def test_largest_allowed_value_is_allowed(default_config, schema, key, largest):
    """The value a budget refusal offers fits the budget; one more does not."""
    validate_config(_edit(default_config, key, largest), schema)
    with pytest.raises(ConfigError, match=f"largest allowed value: {largest}"):
        validate_config(_edit(default_config, key, largest + 1), schema)


def test_plate_search_has_a_budget(default_config, schema):
    cfg = _edit(default_config, f"{FB}.plates.types.thick.inventory", 10**6)
    cfg = _edit(cfg, f"{FB}.search.n_thick", [0, 10**6])
    with pytest.raises(ConfigError, match=r"feeder_bowl.search.n_thick\[1\]: 1000000 is not "
                       r"allowed; estimated points 2.09e\+08 .* largest allowed value: 5717"):
        validate_config(cfg, schema)
