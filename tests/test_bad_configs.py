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
    # -- Unicode format characters (issue 20): bidirectional controls, invisible characters
    (f"{FB}.plates.material", "steel\u202eetalp",
     "must not contain Unicode format characters (U+202E RIGHT-TO-LEFT OVERRIDE at position 5)"),
    (f"{FB}.plates.material", "\u2066steel\u2069", "(U+2066 LEFT-TO-RIGHT ISOLATE at position 0)"),
    (f"{FB}.plates.material", "ste\u200bel", "(U+200B ZERO WIDTH SPACE at position 3)"),
    (f"{FB}.plates.material", "steel\u200d", "(U+200D ZERO WIDTH JOINER at position 5)"),
    (f"{CD}.cases[0].id", "ex\u202d1", "must not contain Unicode format characters"),
    (f"{VM}.road.random.realisation.road_class", "\ufeffA",
     "(U+FEFF ZERO WIDTH NO-BREAK SPACE at position 0)"),
    (f"{FB}.plates.material", "steel\x85plate", "must not contain control characters"),
    (f"{FB}.plates.material", "steel\u2028plate", "must not contain line or paragraph separators"),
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
      "with the other keys unchanged: linear_charts.fig2.n_f = 100000000 (edited, default 801): "
      "largest allowed value 139485")),
    (f"{TMD}.linear_charts.fig3.n_zeta2", 10**8, "largest allowed value 245093"),
    (f"{TMD}.linear_charts.optimum_mu_values", [0.01 + 1e-6 * i for i in range(20_000)],
     "largest allowed length 492 (now 20000)"),
    (f"{FB}.frf.n_points", 1_000_000_000,
     "exceeds the budget feeder_bowl.budget.max_points = 2e+06; with the other keys unchanged: "
     "frf.n_points = 1000000000 (edited, default 3001): largest allowed value 87819"),
    (f"{FB}.time_response.n_points", 1_000_000_000, "largest allowed value 170137"),
    (f"{FB}.time_response.t_step_s", 1e-9, "smallest allowed value 3.92e-05"),
    (f"{CD}.cases", [{"id": f"c{i}", "dt": 0.04, "t_end": 1.0} for i in range(20_000)],
     ("budget central_difference.budget.max_points = 2e+06; with the other keys unchanged: cases = "
      "a list of 20000 (edited, default a list of 2): largest allowed length 12613 (now 20000)")),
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
    (f"{TMD}.building_utube.mode_exponent", 2.0, "use mode_exponent: auto"),
    (f"{TMD}.building_utube.mu", 0.005, "exceeds the building mass"),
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
    # a stable id (no object address), so that pytest-xdist workers collect the same tests
    return f"{key} deleted" if value is DELETE else f"{key}={value!r}"[:60]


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
    with pytest.raises(ConfigError, match=f"largest allowed value {largest}"):
        validate_config(_edit(default_config, key, largest + 1), schema)


def test_plate_search_has_a_budget(default_config, schema):
    cfg = _edit(default_config, f"{FB}.plates.types.thick.inventory", 10**6)
    cfg = _edit(cfg, f"{FB}.search.n_thick", [0, 10**6])
    with pytest.raises(ConfigError, match=r"feeder_bowl.search.n_thick\[1\]: 1000000 is not "
                       r"allowed; estimated points 2.09e\+08 .* largest allowed value 5717"):
        validate_config(cfg, schema)


# ----------------------------------------------------------------------------- budgets (issue 20)

NL, BUMP = "nonlinear_transmissibility", "bump_loads_and_sizing"
# every budget check of every study, each reached by one edit of one key
BUDGET_EDITS = [
    (f"{VM}.road.random.realisation.fs_Hz", 1.0e9),
    (f"{VM}.road.random.realisation.duration", 1.0e5),
    (f"{VM}.m1_sdof.step.n_points", 5_000_000),
    (f"{VM}.road.bump.dt", 1e-7),
    (f"{VM}.m1_sdof.bode.n_points", 1_000_000),
    (f"{NL}.forced_response.root_scan.samples", 1_000_000_000),
    (f"{NL}.forced_response.omega.num", 100_000),
    (f"{NL}.time_domain.max_periods", 10**7),
    (f"{NL}.multi_harmonic.max_steps", 10**9),
    (f"{NL}.time_domain.sweep.step", 1e-9),  # was a MemoryError building the grid to count it
    (f"{NL}.time_domain.sweep.refine_step", 1e-12),
    (f"{NL}.time_domain.sweep.refine_window", 1e12),
    (f"{NL}.time_domain.sweep.omega[1]", 1e12),
    (f"{BUMP}.spring_search.index_step", 1e-12),  # was a MemoryError (np.arange of 8e12)
    (f"{BUMP}.spring_search.index_max", 1e12),
    (f"{BUMP}.quarter_car.settle_time_s", 1e12),
    (f"{VM}.road.bump.t_end", 1e12),
    (f"{VM}.m4_rig.metrics_dt", 1e-12),
    (f"{BUMP}.quarter_car.time_step_s", 1.0e-12),
    (f"{BUMP}.damper.levels", 5000),
    (f"{BUMP}.spring.load_steps", 5000),
    (f"{BUMP}.quarter_car.history_points", 50_000),
    (f"{BUMP}.cfd.bootstrap_samples", 10**7),
    (f"{BUMP}.spring_search.active_turns_max", 100_000),
    (f"{BUMP}.sensitivity.speeds_m_s", [1.0 + i for i in range(3000)]),
    (f"{TMD}.linear_charts.fig2.n_f", 100_000_000),
    (f"{TMD}.linear_charts.optimum_mu_values", [0.01 + 1e-6 * i for i in range(20_000)]),
    (f"{FB}.frf.n_points", 1_000_000_000),
    (f"{FB}.time_response.t_step_s", 1e-9),
    (f"{CD}.cases", [{"id": f"c{i}", "dt": 0.04, "t_end": 1.0} for i in range(20_000)]),
]

_OFFER = re.compile(r"(smallest|largest) allowed (value|length) ([-+.\de]+)")


def _refusal(default_config, schema, key, value) -> str:
    with pytest.raises(ConfigError) as err:
        validate_config(_edit(default_config, key, value), schema)
    message = str(err.value)
    assert err.value.path == key, message  # the edited key, not another key of the product
    assert "\n" not in message and "exceeds the budget" in message
    return message


@pytest.mark.parametrize(("key", "value"), BUDGET_EDITS, ids=[k for k, _ in BUDGET_EDITS])
def test_budget_refusal_names_the_edit_and_offers_a_value_that_fits(default_config, schema,
                                                                     key, value):
    """The edited key is blamed and marked, every offer is possible and is accepted."""
    message = _refusal(default_config, schema, key, value)
    study, short = key.split(".", 1)
    entry = message.split("with the other keys unchanged: ", 1)[1]
    assert entry.startswith(f"{short} = ") and "(edited, default " in entry.split(";")[0]
    assert message.endswith(f"; or raise {study}.budget.max_points") or "; or raise " in message
    offers = _OFFER.findall(entry)
    assert offers, message
    for _, _, number in offers:  # never "largest allowed value 0" or a negative
        assert float(number) > 0, message
    kind, what, number = _OFFER.search(entry.split(";")[0]).groups()
    if what == "length":
        fixed = value[:int(number)]
    elif isinstance(value, int):
        fixed = int(number)
    else:
        fixed = float(number)
    validate_config(_edit(default_config, key, fixed), schema)  # the offer is accepted


def test_realisation_budget_names_both_keys_of_the_product(default_config, schema):
    """fs_Hz x duration: the edited fs_Hz is blamed with its own value; duration, at its
    default, is named too, and no duration fits (it must cover 10 cycles of f_min)."""
    message = _refusal(default_config, schema, f"{VM}.road.random.realisation.fs_Hz", 1.0e9)
    assert message.startswith(f"config error at {VM}.road.random.realisation.fs_Hz: "
                              "1000000000.0 is not allowed; estimated samples 6e+11 exceeds "
                              f"the budget {VM}.budget.max_realisation_samples")
    assert "road.random.realisation.fs_Hz = 1e+09 (edited, default 1000): largest allowed " \
           "value 3.33e+03" in message
    assert "no value of road.random.realisation.duration = 200 (default) fits" in message


def test_root_scan_budget_names_every_key_of_the_product(default_config, schema):
    message = _refusal(default_config, schema, f"{NL}.forced_response.root_scan.samples",
                       1_000_000_000)
    for name in ("forced_response.root_scan.samples = 1000000000 (edited, default 3000): "
                 "largest allowed value 17857", "forced_response.omega.num = 1200 (default)",
                 "forced_response.cases = a list of 5 (default)",
                 "forced_response.criteria = a list of 2 (default)"):
        assert name in message
    assert "omega.num <= 0" not in message


def test_bump_time_step_refusal_prints_the_value_written(default_config, schema):
    message = _refusal(default_config, schema, f"{BUMP}.quarter_car.time_step_s", 1.0e-12)
    assert message.startswith(f"config error at {BUMP}.quarter_car.time_step_s: 1e-12 is not "
                              "allowed; estimated cost 2.35e+13 exceeds the budget "
                              f"{BUMP}.budget.max_quarter_car_steps = 2e+07")
    assert "quarter_car.time_step_s = 1e-12 (edited, default 2e-05): smallest allowed value " \
           "1.18e-06" in message


def test_budget_without_any_fit_says_so(default_config, schema):
    """Two edits: each key's offer holds with the other as edited; none fits alone."""
    cfg = _edit(default_config, f"{VM}.road.random.realisation.fs_Hz", 1.0e9)
    cfg = _edit(cfg, f"{VM}.road.random.realisation.duration", 1.0e6)
    with pytest.raises(ConfigError) as err:
        validate_config(cfg, schema)
    message = str(err.value)
    nothing = message.split("no value of ", 1)[1]
    assert "road.random.realisation.fs_Hz = 1e+09 (edited, default 1000)" in nothing
    assert "road.random.realisation.duration = 1e+06 (edited, default 200)" in nothing
    assert "largest allowed" not in message


def test_check_sizes_product_and_limits():
    from vibreport.config import Size, check_sizes

    check_sizes([Size("s.n", 10, lambda x: 10.0 * x)], 100.0, 100.0, "s.budget")  # fits
    sizes = [Size("s.n", 50, lambda x: 4.0 * x * 5), Size("s.m", 5, lambda x: 4.0 * 50 * x),
             Size("s.dt", 0.25, lambda x: 50 * 5 / x, "step", highest=10.0),
             Size("s.xs", [1, 2, 3, 4], lambda n: 250.0 * n, "length")]
    with pytest.raises(ConfigError) as err:
        check_sizes(sizes, 1000.0, 100.0, "s.budget", study="s")
    text = str(err.value)
    assert text.startswith("config error at s.n: 50 is not allowed; estimated cost 1e+03 "
                           "exceeds the budget s.budget = 100; with the other keys unchanged: ")
    assert "n = 50: largest allowed value 5" in text
    assert "dt = 0.25: smallest allowed value 2.5" in text
    assert "no value of m = 5 or xs = [1, 2, 3, 4] fits" in text  # m >= 1, 1 entry: 200, 250
    assert "(edited" not in text and "(default)" not in text  # s.* is no key of the default
    assert text.endswith("; or raise s.budget")


# ----------------------------------------------------------------------------- power ranges

def _schema_range(schema: dict, dotted: str) -> dict:
    """The bounds the schema gives the key ``dotted`` (``a.cases[*].n``: every list item)."""
    def resolve(node: dict) -> dict:
        while "$ref" in node:
            ref = schema
            for p in node["$ref"].removeprefix("#/").split("/"):
                ref = ref[p]
            node = {**ref, **{k: v for k, v in node.items() if k != "$ref"}}
        return node

    node = resolve(schema)
    for part in dotted.split("."):
        node = resolve(node["properties"][part.removesuffix("[*]")])
        if part.endswith("[*]"):
            node = resolve(node["items"])
    keys = ("minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum")
    return {k: node[k] for k in keys if k in node}


def test_power_outside_the_documented_range_is_refused_before_any_job(default_config, schema):
    """Issue 20: forced_response.cases[0].n = 5.0 passed validation and the study failed
    afterwards. The documented range of the power is in the schema (engineer nl adds it);
    a value beyond it is refused by validation, naming the key and the range."""
    key = f"{NL}.forced_response.cases[0].n"
    bounds = _schema_range(schema, f"{NL}.forced_response.cases[*].n")
    if not any(k in bounds for k in ("maximum", "exclusiveMaximum")):
        pytest.xfail("config/schema.yaml has no range for nonlinear_transmissibility "
                     "forced_response.cases[*].n yet (engineer nl adds the documented range)")
    top = bounds.get("maximum", bounds.get("exclusiveMaximum"))
    bad = 5.0 if 5.0 > top or (5.0 == top and "exclusiveMaximum" in bounds) else top * 2 + 1
    with pytest.raises(ConfigError) as err:
        validate_config(_edit(default_config, key, bad), schema)
    message = str(err.value)
    assert message.startswith(f"config error at {key}: {bad} is not allowed; must be ")
    assert str(top) in message and "\n" not in message
