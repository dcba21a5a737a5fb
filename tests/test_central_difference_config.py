"""central_difference: bad input is rejected naming the key; a changed system still runs.

Bad input (issue 3): non-symmetric or non-positive-definite M, singular effective matrix,
dt <= 0, t_end < dt, load vectors of the wrong length -> ConfigError with the key path.
A dt above the stability limit is not an error.
"""

from __future__ import annotations

import copy

import numpy as np
import pandas as pd
import pytest
from scipy.linalg import eigh

from vibreport.config import ConfigError
from vibreport.studies import central_difference as cdmod
from vibreport.study import run_study, validate_config

P = "central_difference"


@pytest.fixture
def cfg(default_config):
    return copy.deepcopy(default_config[P])


def _set(cfg, path, value):
    node = cfg
    *head, last = path
    for k in head:
        node = node[k]
    node[last] = value


BAD = [
    (("system", "M"), [[50.0, 1.0], [0.0, 100.0]], "system.M", "symmetric"),
    (("system", "M"), [[50.0, 0.0], [0.0, -100.0]], "system.M", "positive definite"),
    (("system", "M"), [[50.0, 0.0], [0.0]], "system.M", "square"),
    (("system", "C"), [[700.0, -2800.0], [-2000.0, 12300.0]], "system.C", "symmetric"),
    (("system", "K"), np.eye(3).tolist(), "system.K", "2x2"),
    (("system", "K"), [[-3000.0, 0.0], [0.0, 51000.0]], "system.K", "semidefinite"),
    # a negative damping (a0 M + a1 C = 0 at dt = 0.04 s would make P singular) is refused
    # first: the response grows and has no steady state; with C >= 0, P is never singular
    (("system", "C"), [[-2500.0, 0.0], [0.0, 12300.0]], "system.C", "semidefinite"),
    (("cases", 1, "dt"), 0.0, "cases[1].dt", "> 0"),
    (("cases", 1, "dt"), -0.05, "cases[1].dt", "> 0"),
    (("cases", 0, "t_end"), 0.01, "cases[0].t_end", ">= dt"),
    (("cases", 0, "dt"), 1e-7, "cases[0].dt", "steps"),
    (("cases", 1, "id"), "example_1", "cases[1].id", "unique"),
    (("load", "amplitude"), [500.0, 200.0, 1.0], "load.amplitude", "2 entries"),
    (("initial_conditions", "x0"), [0.0], "initial_conditions.x0", "2 entries"),
    (("initial_conditions", "v0"), [0.0, 0.0, 0.0], "initial_conditions.v0", "2 entries"),
    (("checks", "steady_state_window"), [20.0, 10.0], "checks.steady_state_window", "period"),
    (("checks", "convergence_dt"), [0.9, 0.02, 0.01], "checks.convergence_dt[0]", "half"),
    (("checks", "convergence_dt"), [0.09, 0.02, 0.01], "checks.convergence_dt[0]",
     "stability limit"),
    (("sdof_car", "dt"), [0.25, 0.01], "sdof_car.dt[0]", "stability limit"),
    (("checks", "stability_t_end"), 1.0, "checks.stability_t_end", "20 steps"),
    (("sdof_car", "dt"), [0.02, 1.5], "sdof_car.dt[1]", "t_end"),
]


@pytest.mark.parametrize(("path", "value", "key", "words"), BAD,
                         ids=[f"{b[2]}-{i}" for i, b in enumerate(BAD)])
def test_bad_input_names_the_key(cfg, path, value, key, words):
    _set(cfg, path, value)
    with pytest.raises(ConfigError) as err:
        cdmod.validate(cfg)
    assert err.value.path == f"{P}.{key}"
    assert words in str(err.value)


def test_resonant_undamped_load_is_rejected(cfg):
    cfg["system"]["C"] = [[0.0, 0.0], [0.0, 0.0]]
    w = np.sqrt(eigh(np.array(cfg["system"]["K"]), np.array(cfg["system"]["M"]),
                     eigvals_only=True))
    cfg["load"]["omega"] = float(w[0])  # 7.70460 rad/s
    with pytest.raises(ConfigError) as err:
        cdmod.validate(cfg)
    assert err.value.path == f"{P}.load.omega"


@pytest.mark.parametrize(("path", "value", "key"), [
    (("cases", 1, "dt"), -0.05, "cases[1].dt"),
    (("cases", 0, "t_end"), "1 s", "cases[0].t_end"),
    (("system", "M"), "heavy", "system.M"),
    (("load", "omega"), 0.0, "load.omega"),
    (("sdof_car", "m"), -250.0, "sdof_car.m"),
    (("sdof_car", "zeta"), [-0.1], "sdof_car.zeta[0]"),
])
def test_schema_rejects_with_path(cfg, schema, path, value, key):
    _set(cfg, path, value)
    with pytest.raises(ConfigError) as err:
        validate_config({P: cfg}, schema)
    assert err.value.path == f"{P}.{key}"


def test_schema_rejects_unknown_key(cfg, schema):
    cfg["system"]["mass"] = [[1.0]]
    with pytest.raises(ConfigError) as err:
        validate_config({P: cfg}, schema)
    assert err.value.path == f"{P}.system.mass"


def test_default_config_is_valid(cfg, schema):
    validate_config({P: cfg}, schema)


def _small(cfg):
    """A quicker variant: fewer steps in the long runs and sweeps."""
    cfg["checks"].update(convergence_dt=[0.01, 0.005, 0.0025, 0.00125], sweep_dt=[0.02, 0.1],
                         stability_dt=[0.1], stability_t_end=12.0)
    cfg["sdof_car"].update(zeta=[0.25], initial_conditions=[{"x0": 0.05, "v0": 0.0}])
    return cfg


def _run(cfg, out):
    with pytest.MonkeyPatch.context() as mp:  # no figure files (the saver works in-process)
        mp.setenv("VIBREPORT_FIGURE_WORKERS", "0")
        mp.setattr("vibreport.plotting.save_figure", lambda *args: None)
        return run_study(P, cfg, out)


def test_dt_above_the_limit_is_a_case_not_an_error(cfg, tmp_path):
    cfg = _small(cfg)
    cfg["cases"].append({"id": "too_large", "dt": 0.1, "t_end": 1.0})
    cdmod.validate(cfg)
    manifest = _run(cfg, tmp_path / P)
    st = pd.read_csv(tmp_path / P / "tables" / "stability.csv").set_index("case")
    assert not st.loc["too_large", "stable"]
    assert st.loc["too_large", "dt_over_dt_crit"] == pytest.approx(0.1 / 0.0885061, rel=1e-6)
    assert "response_too_large" in {f["name"] for f in manifest["figures"]}
    caption = next(f["caption"] for f in manifest["figures"] if f["name"] == "response_too_large")
    assert "stability limit" in caption
    assert manifest["results"]["cases"]["too_large"]["stable"] is False
    assert pd.read_csv(tmp_path / P / "checks.csv").passed.all()


def test_changed_system_makes_source_values_not_applicable(cfg, tmp_path):
    cfg = _small(cfg)
    cfg["system"]["K"] = [[3300.0, -1200.0], [-1200.0, 51000.0]]
    _run(cfg, tmp_path / P)
    comp = pd.read_csv(tmp_path / P / "source_comparison.csv", keep_default_na=False)
    st = comp.set_index("id").status
    assert st["ex1.t0.08.x[0]"] == "not_applicable"
    assert st["ex1.T[0,0]"] == "not_applicable"
    # values that do not depend on K keep their status
    assert st["ex1.P[0,0]"] == "reproduced"
    assert st["ex1.constants[0]"] == "reproduced"
    assert st["ex2.t0.10.F[0]"] == "reproduced"
    assert "system.K" in comp.set_index("id").note["ex1.T[0,0]"]


def test_three_dof_user_system(cfg, tmp_path):
    """A user's 3-DOF system gives the same tables, figures and checks."""
    cfg = _small(cfg)
    cfg["system"] = {
        "M": [[10.0, 0.0, 0.0], [0.0, 20.0, 0.0], [0.0, 0.0, 10.0]],
        "C": [[30.0, -10.0, 0.0], [-10.0, 40.0, -10.0], [0.0, -10.0, 30.0]],
        "K": [[2000.0, -1000.0, 0.0], [-1000.0, 3000.0, -1000.0], [0.0, -1000.0, 2000.0]],
    }
    cfg["load"] = {"amplitude": [100.0, 0.0, 50.0], "omega": 8.0}
    cfg["initial_conditions"] = {"x0": [0.01, 0.0, 0.0], "v0": [0.0, 0.0, 0.0]}
    cfg["cases"] = [{"id": "user", "dt": 0.02, "t_end": 2.0}]
    cfg["checks"].update(sweep_dt=[0.01, 0.02], stability_dt=[0.07, 0.08], stability_t_end=20.0,
                         steady_state_window=[30.0, 40.0])
    cdmod.validate(cfg)
    manifest = _run(cfg, tmp_path / P)
    root = tmp_path / P
    comp = pd.read_csv(root / "source_comparison.csv", keep_default_na=False)
    # only the integration constants (they depend on the source's dt alone) stay comparable
    assert set(comp[comp.id.str.contains("constants")].status) == {"reproduced"}
    assert set(comp[~comp.id.str.contains("constants")].status) == {"not_applicable"}
    resp = pd.read_csv(root / "tables" / "response.csv")
    assert set(resp.dof) == {1, 2, 3}
    assert len(resp) == 101 * 4 * 3
    checks = pd.read_csv(root / "checks.csv")
    assert checks.passed.all(), checks[~checks.passed]
    dtc = manifest["results"]["dt_crit_s"]
    w = np.sqrt(np.linalg.eigvals(np.linalg.solve(np.array(cfg["system"]["M"]),
                                                  np.array(cfg["system"]["K"]))).real.max())
    assert dtc == pytest.approx(2 / w, rel=1e-12)
    # the source's figure titles are not used for a user's case
    assert not any("Figure 2" in f["caption"] for f in manifest["figures"])
    assert "one_step_lead_user" not in set(checks.id)  # x0 != 0: no exact one-step lead


def test_stiff_system_blows_up_without_crashing(cfg, tmp_path):
    """K x 100: dt_crit = 0.00885 s, so every configured step is unstable and the long runs
    overflow to inf. The run still finishes (no warnings: pytest turns them into errors),
    marks the cases unstable; the convergence steps, below the limit, still fit order 2."""
    cfg = _small(cfg)
    cfg["system"]["K"] = [[300000.0, -120000.0], [-120000.0, 5100000.0]]
    cfg["checks"]["stability_t_end"] = 60.0
    # convergence steps must be below the limit (refused otherwise); halve them past 0.00885
    cfg["checks"]["convergence_dt"] = [0.004, 0.002, 0.001, 0.0005]
    _run(cfg, tmp_path / P)
    root = tmp_path / P
    st = pd.read_csv(root / "tables" / "stability.csv")
    assert not st.stable.any()
    lr = pd.read_csv(root / "tables" / "stability_long_run.csv")
    assert lr.overflowed.all() and np.isfinite(lr.max_abs_x_finite_m).all()
    # growth measured on the finite part of the run still equals rho
    gr = pd.read_csv(root / "tables" / "stability_growth.csv")
    np.testing.assert_allclose(gr.observed_growth_factor, gr.spectral_radius, rtol=1e-6)
    for f in (root / "tables").glob("*.csv"):  # no NaN or infinity in any table
        num = pd.read_csv(f).select_dtypes("number")
        assert np.isfinite(num.to_numpy(float)).all(), f.name
    checks = pd.read_csv(root / "checks.csv").set_index("id")
    assert checks.passed.all(), checks[~checks.passed]
    assert checks.loc["order_central_difference", "computed"] == pytest.approx(2.0, abs=0.05)
    assert checks.loc["growth_dt_0.1", "passed"]
