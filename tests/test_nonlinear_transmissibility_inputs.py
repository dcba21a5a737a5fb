"""nonlinear_transmissibility with the user's own inputs (issue 19): every error pinned.

Fast unit tests of each fix, and (slow) quick builds of the configs the issue names,
each of which must finish with every check passing.
"""

from __future__ import annotations

import copy
import json
import math

import numpy as np
import pandas as pd
import pytest

from vibreport.config import ConfigError, merge_config
from vibreport.numerics import harmonic_balance as hb
from vibreport.numerics import periodic_response as pr
from vibreport.studies.nonlinear_transmissibility import forced, inputs
from vibreport.studies.nonlinear_transmissibility import multi_harmonic as mhm
from vibreport.studies.nonlinear_transmissibility.decision import decide, w_isolation
from vibreport.studies.nonlinear_transmissibility.time_domain import (NOT_PERIODIC, PERIODIC,
                                                                       steady_states)
from vibreport.studies.nonlinear_transmissibility.transmissibility import system

S = "nonlinear_transmissibility"


@pytest.fixture
def cfg(default_config):
    return copy.deepcopy(default_config[S])


def test_heavier_vehicle_continuation_starts_where_a_solution_exists(cfg):
    """mass 412: Newton at 10 rad/s fails for 8 harmonics (a superharmonic resonance there
    has several solutions); the path then starts quasi-statically and still covers 10 rad/s."""
    cfg["system"]["mass"] = 412.0
    inp = inputs.parse(cfg)
    case = inp.multi_harmonic.cases[0]
    s = system(inp, case.m, case.n, case.damper)
    X0, q = mhm._start(s, case.P, 10.0)
    for H in (1, 2, 4):
        prob = hb.power_law_problem(s.M, s.k_m, s.m, s.c_n, s.n, case.P, H, 256)
        q, ok = hb.newton_fixed(prob, q, 10.0)
        assert ok
    prob = hb.power_law_problem(s.M, s.k_m, s.m, s.c_n, s.n, case.P, 8, 256)
    assert not hb.newton_fixed(prob, q, 10.0)[1]  # the failure of issue 19
    p = mhm.path_from(prob, s, case.P, q, 10.0, 60.0, X0, inp.multi_harmonic)
    assert p is not None and p.w[0] >= 10.0 and p.w[0] < 10.5
    # a solution of the 8-harmonic problem at the path's first point
    R = hb._Cache(prob).residual(p.q[0], p.w[0])[0]
    assert np.linalg.norm(R) / case.P < 1e-8


def test_quasi_static_start_is_below_every_kept_resonance(cfg):
    inp = inputs.parse(cfg)
    s = system(inp, 3.0, 1.0, "illustrative")
    for H in (1, 8, 16):
        w = mhm.quasi_static_omega(s, 2060.0, H)
        Xs = (2060.0 / s.k_m) ** (1 / 3)
        assert w * (2 * H - 1) < 0.25 * float(s.w_n(Xs, "harmonic_balance"))


def test_steady_state_accepts_the_integrator_noise_floor():
    """T19 with a stronger damper: the Poincare change stalls at ~1e-7, within rtol x
    steps per period; a run stopped far above that has no periodic steady state."""
    r = pr.Runs(*(np.zeros(2) for _ in range(11)), d_last=np.array([3e-7, 1e-3]))
    r = pr.Runs(X_pp=r.X_pp, X_1=r.X_1, X_3=r.X_3, X_2=r.X_2, TR_1=r.TR_1, TR_pk=r.TR_pk,
                x_end=r.x_end, v_end=r.v_end, periods=np.array([3000, 3000]),
                converged=np.array([False, False]), steps=np.array([3000 * 500, 3000 * 500]),
                d_last=r.d_last)
    assert list(steady_states(r, 1e-9)) == [PERIODIC, NOT_PERIODIC]


@pytest.mark.parametrize(("path", "value"), [
    (("forced_response", "cases", 0, "n"), 5.0), (("forced_response", "cases", 0, "m"), 0.2),
    (("system", "spring", "design_power"), 6.0), (("system", "damper", "design_power"), 0.05),
    (("sweeps", "fig_3_10_tr_vs_r_m", "m", 1), 7.0),
])
def test_powers_outside_the_documented_range_are_refused(cfg, path, value):
    d = cfg
    for k in path[:-1]:
        d = d[k]
    d[path[-1]] = value
    with pytest.raises(ConfigError, match="documented"):
        inputs.parse(cfg)


def test_frequency_grid_follows_the_system(cfg):
    base = inputs.parse(cfg).forced_response.omega
    cfg["system"]["mass"] = 4 * 206.0
    heavy = inputs.parse(cfg)
    np.testing.assert_allclose(heavy.forced_response.omega, base / 2, rtol=1e-12)
    cfg["forced_response"]["omega"] = {"start": 10.0, "stop": 1200.0, "num": 50}
    assert inputs.parse(cfg).forced_response.omega[0] == 10.0


def test_design_comparison_includes_the_design_and_survives_no_source_case(cfg):
    cfg["system"]["spring"]["design_power"] = 2.5
    cfg["system"]["damper"]["design_power"] = 0.9
    cfg["forced_response"]["cases"] = [{"m": 3.0, "n": 1.0, "damper": "illustrative",
                                        "P": [2060.0]}]
    inp = inputs.parse(cfg)
    d = forced.design_comparison(inp)
    assert ((d.m == 2.5) & (d.n == 0.9)).any()
    td = pd.DataFrame(columns=["case", "m", "n", "damper", "P_N", "w_rad_s", "TR_1", "TR_pk",
                               "TR_hb"])
    trust = pd.DataFrame({"verdict": ["jump"]})
    dec = decide(inp, d, td, trust)
    p = dec["per_P"][0]
    assert math.isfinite(p["design_TR_1"]) and math.isfinite(p["linear_TR_1"])
    assert w_isolation(inp) == pytest.approx(600.0)


def test_trust_map_flags_m1_as_identical_and_counts_every_multivalued_cell(cfg):
    cfg["forced_response"]["omega"]["num"] = 200
    inp = inputs.parse(cfg)
    tm = forced.trust_map(inp, ms=(1.0, 2.0), ns=(0.2, 1.0), Ps=(20600.0,))
    assert set(tm[tm.m == 1.0].verdict) == {"identical"}
    assert (tm[tm.m == 1.0].max_rel_diff_energy_vs_hb.fillna(0) < 1e-12).all()
    # m = 2, n = 0.2 has a jump although its verdict is low_n
    low = tm[(tm.m == 2.0) & (tm.n == 0.2)].iloc[0]
    assert low.verdict == "low_n" and low.multivalued


@pytest.mark.slow
def test_every_fold_count_is_located_exactly(cfg):
    """Table 6.16: the lower fold of 2, 4, 8, 16 harmonics is 115.802 rad/s (not the
    quadratic fit's values), to the continuation's tolerance."""
    cfg["multi_harmonic"]["cases"] = cfg["multi_harmonic"]["cases"][:1]
    inp = inputs.parse(cfg)
    _, folds, _ = mhm.paths(inp)
    for H in (2, 4, 8, 16):
        f = folds[(folds.n_harmonics == H) & (folds.w_rad_s > 100)].sort_values("w_rad_s")
        assert f.w_rad_s.iloc[0] == pytest.approx(115.802, abs=2e-3), H
        assert f.X_1_m.iloc[0] == pytest.approx(1.107e-3, abs=1e-6), H
        # the upper fold converges from 2 harmonics (208.770) to 208.763 from 4 up
        assert f.w_rad_s.iloc[1] == pytest.approx(208.770 if H == 2 else 208.763, abs=2e-3), H


OVERLAYS = {
    "mass_412": {"system": {"mass": 412.0}},
    "P_2500": {"forced_response": {"cases": [
        {"m": 3.0, "n": 1.0, "damper": "illustrative", "P": [2500.0]},
        {"m": 3.0, "n": 0.8, "damper": "source", "P": [2500.0]},
        {"m": 1.0, "n": 1.0, "damper": "source", "P": [2500.0]}]}},
    "other_powers": {"sweeps": {"fig_3_10_tr_vs_r_m": {"m": [1.0, 1.7, 3.5]},
                                "fig_3_11_tr_vs_r_n": {"n": [0.3, 1.3]}}},
    "design_2.5_0.9": {"system": {"spring": {"design_power": 2.5},
                                  "damper": {"design_power": 0.9}}},
    "damper_3500": {"forced_response": {"illustrative_damper_ref_force": 3500.0}},
    "unit_mass": {"system": {"mass": 1.0, "spring": {"ref_force": 4.854},
                             "damper": {"ref_force": 502.7}},
                  "forced_response": {"illustrative_damper_ref_force": 13.93}},
}


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(OVERLAYS))
def test_issue19_configs_build_with_every_check_passing(default_config, repo, tmp_path, name):
    from vibreport.config import load_yaml, quick_keys
    from vibreport.study import run_study

    quick = load_yaml(repo / "config" / "quick.yaml")
    cfg = merge_config(merge_config(copy.deepcopy(default_config), quick),
                       {S: OVERLAYS[name]})
    reduced = quick_keys(cfg, quick).get(S, [])
    run_study(S, cfg[S], tmp_path / S, quick=reduced)
    checks = pd.read_csv(tmp_path / S / "checks.csv")
    assert checks.passed.all(), checks[~checks.passed].to_string()
    man = json.loads((tmp_path / S / "manifest.json").read_text())
    assert man["results"]["claims"]


def test_a_run_stops_at_its_step_budget():
    """A stiff regularized damper can need 1e5 steps per period: the run stops at its step
    budget and reports no periodic steady state instead of running for minutes."""
    run = {"M": 206.0, "k": 1e6, "m": 1.0, "c": 2870.54, "n": 1.0, "P": 2060.0, "w": 70.0,
           "X": 1e-3, "x0": 0.0, "v0": 0.0, "eps": 0.0}
    free = pr.simulate_lanes([[run]], max_periods=3000, samples=64)[0]
    capped = pr.simulate_lanes([[run]], max_periods=3000, samples=64, max_steps=50)[0]
    assert free.converged[0] and not capped.converged[0]
    assert capped.periods[0] < free.periods[0]
    assert list(steady_states(capped, 1e-9)) == [NOT_PERIODIC]
