"""Study tuned_mass_dampers: chains, linearised curves, bad input, statuses, claims (spec 2-6)."""

from __future__ import annotations

import copy
import re
import hashlib

import numpy as np
import pandas as pd
import pytest

from vibreport.config import ConfigError
from vibreport.studies import tuned_mass_dampers as study
from vibreport.studies.tuned_mass_dampers import chain as ch
from vibreport.studies.tuned_mass_dampers import inputs as tin
from vibreport.studies.tuned_mass_dampers import simulation as mc
from vibreport.study import run_study, validate_config

ID = "tuned_mass_dampers"


@pytest.fixture(scope="module")
def cfg(default_config):
    return copy.deepcopy(default_config[ID])


@pytest.fixture(scope="module")
def default_run(default_results):
    return default_results(ID)


def _small(cfg, n=20):
    c = copy.deepcopy(cfg)
    c["simulation"]["n_samples"] = n
    c["simulation"]["dt_halving_check_samples"] = min(n, 20)
    c["simulation"]["batch_size"] = min(n, 20)
    return c


# --------------------------------------------------------------------------- chains


def test_section3_chain_spec_2_8(cfg):
    s3 = ch.section3_chain(tin.parse(cfg))
    assert s3["zeta_e"] == pytest.approx(0.025, abs=5e-6)  # rule value sqrt(mu)/4
    assert s3["R"] == pytest.approx(7.0709, abs=5e-4)
    assert s3["a_hat_mg"] == pytest.approx(6.95, abs=5e-3)
    assert s3["x_hat_m"] == pytest.approx(0.0674, abs=6e-5)  # 0.067453: printed rounded down
    assert s3["x_hat_exact_zeta1_m"] == pytest.approx(0.0697, abs=5e-5)
    assert s3["xr_hat_m"] == pytest.approx(0.477, abs=5e-4)
    assert s3["C_chain"] == pytest.approx(119400, rel=1e-3)  # spec 4.1 #20
    assert s3["C_printed_sigma_r"] == pytest.approx(113260, rel=1e-4)
    assert s3["peak_factor_davenport"] == pytest.approx(3.54, abs=5e-3)


def test_section4_chain_spec_2_9(cfg):
    s4 = ch.section4_chain(tin.parse(cfg))
    assert s4["M_total_kg"] == pytest.approx(43.2e6)
    assert s4["M_over_total"] == pytest.approx(0.289, abs=5e-4)
    assert s4["mode_exponent_implied"] == pytest.approx(1.228, abs=5e-4)
    assert s4["response_ratio"] == pytest.approx(0.470, abs=5e-4)
    assert s4["reduction"] == pytest.approx(1 - 0.470, abs=5e-4)
    assert s4["a_hat_mg"] == pytest.approx(9.39, abs=5e-3)
    assert s4["a_hat_exact_zeta1_mg"] == pytest.approx(9.64, abs=5e-3)
    # spec: 0.01622 from the rounded a_hat = 9.4 milli-g; unrounded 9.393 gives 0.016209
    assert s4["sigma_1_m"] == pytest.approx(0.01622, rel=1e-3)
    assert s4["sigma_R_m"] == pytest.approx(0.0811, rel=1e-3)  # same rounding of a_hat
    # spec 278 750 uses the rounded sigma_R = 0.0811; unrounded 279 030 (source 279 000)
    assert s4["C"] == pytest.approx(279000, rel=5e-4)
    assert s4["Fr_N"] == pytest.approx(5560, rel=1e-3)
    assert s4["C_L"] == pytest.approx(61.8, abs=0.05)
    assert s4["k_utube_N_m"] == pytest.approx(490e3, rel=1e-3)
    assert s4["f_utube_Hz"] == pytest.approx(0.223, abs=5e-4)
    assert s4["air_share"] == pytest.approx(0.873, abs=5e-4)
    assert s4["H_tuned_m"] == pytest.approx(1.21, abs=5e-3)
    assert s4["porosity"] == pytest.approx(0.181, abs=5e-4)
    assert s4["C_L_plate"] == pytest.approx(62.6, abs=0.05)


def test_utube_1000yr_spec_2_9(cfg):
    sys = tin.system_of(tin.parse(cfg), "building_utube")
    r = ch.linearised_response(sys, ch.Damper("v2", 0.98, 279000.0), 70.0)
    u = ch.utube_1000yr(tin.parse(cfg), r)
    assert r.zeta2_eq == pytest.approx(0.159, abs=5e-4)
    assert r.zeta_e == pytest.approx(0.0259, abs=5e-5)
    assert u["sigma_R_1000yr_m"] == pytest.approx(0.182, abs=5e-4)
    assert u["xr_hat_1000yr_m"] == pytest.approx(0.655, abs=5e-4)
    assert u["v_max_m_s"] == pytest.approx(0.782, abs=5e-4)
    assert u["orifice_dp_kPa"] == pytest.approx(18.9, abs=0.05)


FIG4 = [(5, 2.894, 0.253, 0.0244), (10, 5.392, 0.411, 0.0396), (13, 6.952, 0.490, 0.0473),
        (20, 10.799, 0.652, 0.0629), (30, 16.728, 0.846, 0.0817), (45, 26.315, 1.092, 0.1054),
        (60, 36.491, 1.303, 0.1258)]
FIG6 = [(5, 2.712, 0.112, 5.000, 0.0), (10, 4.877, 0.182, 6.806, 0.050),
        (20, 9.393, 0.292, 9.393, 0.291), (30, 14.312, 0.381, 15.464, 0.618),
        (45, 22.329, 0.495, 27.536, 1.184), (70, 36.935, 0.655, 50.336, 2.212),
        (100, 55.879, 0.818, 79.123, 3.496)]


@pytest.mark.parametrize(("a", "ahat", "xr", "z2"), FIG4)
def test_fig4_linearised_check_values(cfg, a, ahat, xr, z2):
    sys = tin.system_of(tin.parse(cfg), "example_v2_250t")
    r = ch.linearised_response(sys, ch.Damper("v2", 0.99, 110000.0), a)
    # printed to 3 (a_hat, x_hat_r) and 4 (zeta2) decimals
    assert (r.a_hat_mg, r.xr_hat_m, r.zeta2_eq) == pytest.approx((ahat, xr, z2), abs=6e-4)
    lin = ch.linearised_response(sys, ch.Damper("linear", 0.99, 0.05), a)
    assert lin.a_hat_mg / a == pytest.approx(0.5345, abs=6e-5)  # 0.534551
    assert lin.xr_hat_m / a == pytest.approx(0.03669, abs=5e-6)


@pytest.mark.parametrize(("a", "v_a", "v_x", "f_a", "f_x"), FIG6)
def test_fig6_linearised_check_values(cfg, a, v_a, v_x, f_a, f_x):
    sys = tin.system_of(tin.parse(cfg), "building_utube")
    v = ch.linearised_response(sys, ch.Damper("v2", 0.98, 279000.0), a)
    fr = ch.linearised_response(sys, ch.Damper("friction", 0.98, 5560.0), a)
    assert (v.a_hat_mg, v.xr_hat_m) == pytest.approx((v_a, v_x), abs=6e-4)
    assert (fr.a_hat_mg, fr.xr_hat_m) == pytest.approx((f_a, f_x), abs=6e-4)
    assert fr.slipping == (f_x > 0)  # locked ("no slip") below 6.71 mg, never NaN
    assert np.isfinite(fr.a_hat_mg) and np.isfinite(fr.xr_hat_m)
    lin = ch.linearised_response(sys, ch.Damper("linear", 0.98, 0.0707), a)
    assert lin.a_hat_mg / a == pytest.approx(0.4697, abs=5e-5)
    assert lin.xr_hat_m / a == pytest.approx(0.01459, abs=5e-6)


def test_friction_lockup_threshold_spec_6_13(cfg):
    sys = tin.system_of(tin.parse(cfg), "building_utube")
    a_lock = tin.friction_lock_mg(sys, 0.98, 5560.0)
    assert a_lock == pytest.approx(6.71, abs=5e-3)
    d = ch.Damper("friction", 0.98, 5560.0)
    assert not ch.linearised_response(sys, d, 0.99 * a_lock).slipping
    assert ch.linearised_response(sys, d, 1.01 * a_lock).slipping


def test_normalisation_options(cfg):
    c = copy.deepcopy(cfg)
    c["constants"]["zeta2_normalisation"] = "own"
    s4, s4p = ch.section4_chain(tin.parse(c)), ch.section4_chain(tin.parse(cfg))
    # spec 2.11 finds -2.1 % / -1.9 % against the printed C and F_r when only the c <-> zeta2
    # conversion changes (C scales with f); reading the rule zeta2 = sqrt(mu)/2 as own-normalised
    # also changes R and sigma_R, and the whole chain moves by about -3 %: either way the
    # printed values select the primary normalisation
    assert s4["C"] / 279000 - 1 == pytest.approx(-0.0298, abs=1e-3)
    assert s4["Fr_N"] / 5560 - 1 == pytest.approx(-0.0107, abs=1e-3)
    assert s4p["C"] / 279000 - 1 == pytest.approx(0.0, abs=5e-4)
    c = copy.deepcopy(cfg)
    c["constants"]["zeta_e_with_zeta1"] = True
    assert ch.section4_chain(tin.parse(c))["a_hat_mg"] == pytest.approx(9.64, abs=5e-3)


def test_cost_estimate_matches_the_run(cfg):
    c = _small(cfg, n=4)
    est = tin.estimate_cost(tin.parse(c))
    runs = {case: mc.run_case(tin.parse(c), case) for case in tin.CASES}
    done = {case: r.sample_steps for case, r in runs.items()}
    assert done == {case: est[case] for case in tin.CASES}
    before = runs["fig4"].sample_steps
    mc.run_scan(tin.parse(c), "fig4_C", runs["fig4"])
    assert runs["fig4"].sample_steps - before == est["fig4_C"]
    before = runs["fig6"].sample_steps
    mc.dt_halving(tin.parse(c), runs["fig6"], 70.0)
    assert runs["fig6"].sample_steps - before == est["dt_halving"]


# --------------------------------------------------------------------------- bad input


@pytest.mark.parametrize(("edit", "path", "text"), [
    (lambda c: c["example_v2_250t"].update(mu=0.0), "tuned_mass_dampers.example_v2_250t.mu",
     "> 0"),
    (lambda c: c["building_utube"].update(mu=-0.02), "tuned_mass_dampers.building_utube.mu",
     "> 0"),
    (lambda c: c["linear_charts"]["fig2"].update(zeta1=-0.01),
     "tuned_mass_dampers.linear_charts.fig2.zeta1", ">= 0"),
    (lambda c: c["building_utube"].update(zeta1=-0.01), "tuned_mass_dampers.building_utube.zeta1",
     "> 0"),
    (lambda c: c["simulation"]["cases"]["fig6"]["dampers"][0].update(zeta2=-0.05),
     "tuned_mass_dampers.simulation.cases.fig6.dampers[0].zeta2", "> 0"),
    (lambda c: c["simulation"].update(n_samples=1), "tuned_mass_dampers.simulation.n_samples",
     ">= 2"),
])
def test_bad_values_rejected_by_schema_and_validate(default_config, schema, edit, path, text):
    full = copy.deepcopy(default_config)
    edit(full[ID])
    with pytest.raises(ConfigError) as err:
        validate_config(full, schema)
    assert err.value.path == path and text in str(err.value)
    with pytest.raises(ConfigError) as err:  # the study's own checks say the same
        study.validate(full[ID])
    assert err.value.path == path


def test_friction_that_never_slips_is_rejected(cfg):
    c = copy.deepcopy(cfg)
    c["simulation"]["cases"]["fig6"]["dampers"][2]["Fr"] = 2.0e5
    with pytest.raises(ConfigError, match="no slip") as err:
        study.validate(c)
    assert err.value.path == "tuned_mass_dampers.simulation.cases.fig6.dampers[2].Fr"
    c = copy.deepcopy(cfg)
    c["simulation"]["optimisation_scans"]["fig6_Fr"]["values"] = [5560, 9.0e4]
    with pytest.raises(ConfigError, match="no slip") as err:
        study.validate(c)
    assert err.value.path == "tuned_mass_dampers.simulation.optimisation_scans.fig6_Fr.values[1]"


def test_damper_without_its_parameter(cfg):
    c = copy.deepcopy(cfg)
    del c["simulation"]["cases"]["fig4"]["dampers"][1]["C"]
    with pytest.raises(ConfigError, match="needs the key C") as err:
        study.validate(c)
    assert err.value.path == "tuned_mass_dampers.simulation.cases.fig4.dampers[1]"


def test_monte_carlo_over_budget_refused_before_running(cfg):
    c = copy.deepcopy(cfg)
    c["simulation"]["max_sample_steps"] = 1.0e8
    with pytest.raises(ConfigError, match="estimated 2.68") as err:
        study.validate(c)
    assert err.value.path == "tuned_mass_dampers.simulation.n_samples"
    # 1e8 / 2.68e6 per sample (the Monte Carlo, the scans, the halving and the robustness runs)
    assert "use n_samples <= 37 or raise the budget" in str(err.value)


def test_monte_carlo_budget_below_two_samples(cfg):
    c = copy.deepcopy(cfg)
    c["simulation"]["max_sample_steps"] = 1.0e6
    with pytest.raises(ConfigError, match=r"raise the budget \(n_samples = 2 needs 5.37"):
        study.validate(c)


def test_band_above_nyquist(cfg):
    c = copy.deepcopy(cfg)
    c["simulation"]["force_band_over_OmegaO"] = [0.0, 40.0]
    with pytest.raises(ConfigError, match="Nyquist"):
        study.validate(c)


def test_default_config_valid(default_config, schema):
    validate_config({ID: default_config[ID]}, {**schema, "required": []})
    study.validate(copy.deepcopy(default_config[ID]))


# --------------------------------------------------------------------------- the run


def test_status_counts_and_diagnoses(default_run):
    comp = pd.read_csv(default_run / "source_comparison.csv", keep_default_na=False)
    assert len(comp) == 45
    counts = comp["status"].value_counts().to_dict()
    # four 'close' by deviation agree to the digits printed (digits: in printed.yaml)
    assert counts == {"reproduced": 34, "close": 8, "not_reproducible": 3}
    nr = set(comp.loc[comp["status"] == "not_reproducible", "id"])
    assert nr == {"s3.xr_hat", "s4.tuned_frequency", "s4.a_over_d"}
    row = comp.set_index("id")
    assert row.loc["s3.xr_hat", "computed_value"] == pytest.approx(0.477, abs=5e-4)
    assert row.loc["s4.tuned_frequency", "computed_value"] == pytest.approx(0.2228, abs=5e-4)
    assert row.loc["s3.C", "status"] == "reproduced"  # 113 258 to two digits is 110 000
    assert row.loc["s3.C", "note"].startswith("agrees to the 2 significant digit(s) printed")
    assert row.loc["s3.x_hat", "status"] == "close"
    assert row.loc["s4.C", "status"] == "reproduced"


def test_tables_and_claims(default_run):
    mcdf = pd.read_csv(default_run / "tables" / "monte_carlo.csv")
    assert set(mcdf["damper"]) == {"none", "linear", "v2", "friction"}
    assert set(mcdf["method"]) == {"sample_max", "gaussian"}
    assert (mcdf["n_samples"] >= 100).all()
    s = mcdf[(mcdf["method"] == "sample_max") & (mcdf["damper"] == "none")]
    assert np.allclose(s["a_peak_mg"], s["aref_mg"])  # a_ref is the mean peak without TMD
    assert (mcdf["a_peak_ci_mg"] > 0).all()
    claims = pd.read_csv(default_run / "tables" / "paper_claims.csv").set_index("id")
    # spec 4.2: (iii) and (iv) hold on the sample-max basis; (v) only there
    assert claims.loc["fig4_iii", "verdict"].startswith("reproduced on the sample-max")
    assert claims.loc["fig4_iv", "verdict"].startswith("reproduced on the sample-max")
    assert claims.loc["fig4_v", "verdict"].startswith("reproduced on the sample-max")
    assert 0.40 <= claims.loc["fig4_v", "sim_S"] <= 0.60
    assert 0.25 <= claims.loc["fig4_v", "sim_G"] <= 0.35  # spec: V2/linear = 0.69-0.70 (G)
    assert claims.loc["fig6_margin", "sim_S"] <= 12.0
    opt = pd.read_csv(default_run / "tables" / "linear_optimum.csv")
    assert opt.loc[opt["mu"] == 0.02, "f_opt"].item() == pytest.approx(0.985282, abs=5e-7)
    lin = pd.read_csv(default_run / "tables" / "linearised.csv")
    locked = lin[(lin["damper"] == "friction") & (lin["aref_mg"] < 6.71)]
    assert (locked["state"] == "no slip").all() and len(locked) > 0
    assert np.isfinite(locked["a_hat_mg"]).all()


@pytest.fixture(scope="module")
def small_runs(cfg, tmp_path_factory):
    """Two identical runs with 8 samples (a changed input: simulation.n_samples)."""
    outs = []
    for i in range(2):
        out = tmp_path_factory.mktemp(f"small{i}") / ID
        run_study(ID, _small(cfg, n=8), out)
        outs.append(out)
    return outs


def test_changed_input_gives_not_applicable_only_where_it_matters(small_runs):
    comp = pd.read_csv(small_runs[0] / "source_comparison.csv", keep_default_na=False)
    comp = comp.set_index("id")
    na = set(comp.index[comp["status"] == "not_applicable"])
    assert na == {"s3.min_reduction"}  # the only printed value that depends on the simulation
    assert "simulation.n_samples" in comp.loc["s3.min_reduction", "note"]


def test_rerun_is_byte_identical(small_runs):
    digests = []
    for out in small_runs:
        files = sorted(p for p in out.rglob("*") if p.suffix in (".csv", ".svg", ".json"))
        digests.append({p.relative_to(out).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
                        for p in files})
    assert len(digests[0]) > 20
    assert digests[0] == digests[1]


def test_rayleigh_moments_check_11():
    from scipy import integrate

    for n, ref in ((1, np.sqrt(np.pi / 2)), (2, 2.0), (3, 3 * np.sqrt(np.pi / 2))):
        val = integrate.quad(lambda x, n=n: x**n * x * np.exp(-x * x / 2), 0, np.inf,
                             epsabs=0, epsrel=1e-13)[0]
        assert val == pytest.approx(ref, rel=1e-12)


def test_dt_halving_small(cfg):
    # check 6.8 on 4 samples: same continuous forces at dt and dt/2, < 0.5 % change
    c = _small(cfg, n=4)
    run = mc.run_case(tin.parse(c), "fig6")
    rows = pd.DataFrame(mc.dt_halving(tin.parse(c), run, 70.0))
    for _, g in rows.groupby(["damper", "calibration"]):
        g = g.sort_values("dt_s")
        for q in ("a_peak_mg", "xr_peak_m"):
            assert g[q].iloc[0] == pytest.approx(g[q].iloc[1], rel=5e-3)


def test_v2_feedback_check_6_6(cfg):
    # simulated sigma_r -> equivalent zeta2 -> exact linear rms x1 reproduces the simulated rms
    # x1: the spec finds <= 1.5 %; with 20 samples the MC half-width of sigma_1 is ~2.5 %
    from vibreport.numerics import linearization as lz
    from vibreport.numerics.monte_carlo import system_matrices
    from vibreport.numerics.random_vibration import band_variance

    c = _small(cfg, n=20)
    run = mc.run_case(tin.parse(c), "fig4")
    d = next(x for x in run.dampers if x.kind == "v2")
    p = next(p for p in run.points if p.damper == "v2" and p.aref_mg == 45.0
             and p.calibration == "gaussian")
    z2 = float(lz.zeta2_equivalent("v2", d.p, p.sigma_r_m, run.sys.m, run.sys.Omega, d.f))
    A, b = system_matrices(ch.primary(run.sys), ch.Damper("linear", d.f, z2).tmd_spec(run.sys))
    sc = run.scale_for("gaussian", 45.0)
    pred = np.sqrt(band_variance(A, b, np.eye(4)[0], sc**2, 0.0, 4 * run.sys.Omega,
                                 points=[run.sys.Omega]))
    assert pred == pytest.approx(p.sigma_1_m, abs=0.015 * p.sigma_1_m + 1.5 * p.sigma_1_ci_m)


# --------------------------------------------------------------------------- issues 19 and 23


def _claims(out) -> dict:
    """``{id: {text, verdict, value, ...}}`` of a run (the manifest's claims)."""
    import json

    claims = json.loads((out / "manifest.json").read_text())["claims"]
    return {c["id"]: {**c, "text": c["claim"]} for c in claims}


def test_mode_exponent_is_derived_or_refused(cfg):
    """Issue 19: mu = 0.025 failed mode_exponent_mass (1.0e7 against 1.25e7): beta is now
    derived from m/mu (auto), and a set beta that gives another mass is refused in parse."""
    c = copy.deepcopy(cfg)
    c["building_utube"]["mu"] = 0.025
    inp = tin.parse(c)
    s4 = ch.section4_chain(inp)
    assert inp.building_utube.mode_exponent == pytest.approx((43.2e6 / 1.0e7 - 1) / 2, rel=1e-12)
    assert s4["M_from_mode_exponent_kg"] == pytest.approx(1.0e7, rel=1e-12)
    assert tin.parse(cfg).building_utube.mode_exponent == pytest.approx(1.228, abs=5e-4)
    c["building_utube"]["mode_exponent"] = 1.228
    with pytest.raises(ConfigError, match="use mode_exponent: auto") as err:
        study.validate(c)
    assert err.value.path == "tuned_mass_dampers.building_utube.mode_exponent"
    c["building_utube"]["mode_exponent"] = "auto"
    c["building_utube"]["mu"] = 0.005  # M = 50e6 kg > the building's 43.2e6 kg
    with pytest.raises(ConfigError, match="exceeds the building mass") as err:
        study.validate(c)
    assert err.value.path == "tuned_mass_dampers.building_utube.mu"


def test_named_levels_are_always_simulated(cfg):
    """Issue 19: aref_10yr_mg = 24 and aref_design_mg = 15 (not listed levels) gave KeyError
    in claims.py: the named levels join the simulated ones."""
    c = copy.deepcopy(cfg)
    c["building_utube"]["aref_10yr_mg"] = 24.0
    c["example_v2_250t"]["aref_design_mg"] = 15.0
    inp = tin.parse(c)
    assert 24.0 in tin.case_levels(inp, "fig6") and 70.0 in tin.case_levels(inp, "fig6")
    assert 15.0 in tin.case_levels(inp, "fig4")
    assert tin.case_levels(tin.parse(cfg), "fig4") == [2, 5, 10, 13, 20, 30, 45, 60]


def test_second_damper_of_a_type_refused(cfg):
    c = copy.deepcopy(cfg)
    c["simulation"]["cases"]["fig6"]["dampers"].append({"type": "V2", "f": 0.98, "C": 2e5})
    with pytest.raises(ConfigError, match="at most once") as err:
        study.validate(c)
    assert err.value.path == "tuned_mass_dampers.simulation.cases.fig6.dampers[3].type"


def test_issue19_edits_build_with_every_check(cfg, tmp_path):
    """The three edits of issue 19 together, 4 samples: the run completes, every check passes,
    the page's claims are read at the user's levels, no table holds NaN or infinity."""
    c = _small(cfg, n=4)
    c["building_utube"]["mu"] = 0.025
    c["building_utube"]["aref_10yr_mg"] = 24.0
    c["example_v2_250t"]["aref_design_mg"] = 15.0
    out = tmp_path / ID
    run_study(ID, c, out)
    checks = pd.read_csv(out / "checks.csv")
    assert checks["passed"].all() and "mode_exponent_mass" not in set(checks["id"])
    for f in (out / "tables").glob("*.csv"):
        num = pd.read_csv(f).select_dtypes("number").to_numpy(dtype=float)
        assert np.isfinite(num).all(), f.name
    cl = _claims(out)
    assert "at $a_{ref}$ = 24 milli-g" in cl["answer"]["text"]
    # claim (iii) is about the source: with example_v2_250t.aref_design_mg edited it is not
    # judged from the user's numbers (reviewer, defect 1)
    assert cl["claim_iii"]["verdict"] == "not applicable: inputs changed"
    assert "`example_v2_250t.aref_design_mg`" in cl["claim_iii"]["text"]
    assert "0.025" in cl["answer"]["text"]


def test_paired_ratio_closed_forms():
    from vibreport.studies.tuned_mass_dampers.paired import _ratio_of_means

    rng = np.random.default_rng(1)
    y = rng.gamma(20.0, 1.0, 50)
    r, hp, hi = _ratio_of_means(1.1 * y, y)  # perfectly paired: the ratio is exact
    assert r == pytest.approx(1.1, rel=1e-14) and hp == pytest.approx(0.0, abs=1e-12)
    assert hi > 0.01  # treated as independent, the same data give a wide interval
    x = y + rng.normal(0, 0.5, 50)
    r, hp, _ = _ratio_of_means(x, y)
    # delta method: t s(x - r y)/(sqrt(n) mean y)
    from scipy import stats

    want = stats.t.ppf(0.975, 49) * np.std(x - r * y, ddof=1) / (np.sqrt(50) * y.mean())
    assert hp == pytest.approx(want, rel=1e-12)


def _sm(df):
    return df[df["method"] == "sample_max"].set_index(["case", "aref_mg"])


def test_answer_quotes_the_section4_designs_own_penalty(default_run):
    """Issue 23: the answer discussed Section 4 but quoted Fig. 4's 0.3-13.1 %; Fig. 6 (the
    design's own building, sample-max basis) gives 1.6 % at 20, 12.3 % at 70, 17.8 % at 100."""
    pen = _sm(pd.read_csv(default_run / "tables" / "v2_penalty.csv"))
    for a, want in ((20, 0.0161), (70, 0.1227), (100, 0.1776)):
        assert pen.loc[("fig6", a), "excess"] == pytest.approx(want, abs=5e-4)
    cl = _claims(default_run)
    text = cl["penalty"]["text"]
    for s in ("+1.6 % ± 0.6 % at 20", "+12.3 % ± 2.1 % at 70", "+17.8 % ± 2.4 % at 100",
              "Fig. 6"):
        assert s in text
    assert "13.1" not in text and "0.3" not in text
    mcdf = _sm(pd.read_csv(default_run / "tables" / "monte_carlo.csv").query("damper == 'v2'"))
    assert mcdf.loc[("fig6", 70), "xr_peak_m"] == pytest.approx(0.52, abs=5e-3)
    assert "0.52 m, smaller than the linear TMD's 1.1 m" in cl["stroke"]["text"]


def test_stroke_compares_the_reservoir_level_with_the_free_space(default_run):
    """Reviewer, defect 2: the 0.52 m relative stroke was set against the U-tube's 1 m free
    space, which is about the water level: the reservoir rises (L/L_e)(A_o/A_R) x_r =
    0.95 (10/30) 0.52 = 0.165 m (0.2075 m linearised, spec 2.9)."""
    cl = _claims(default_run)
    mcdf = _sm(pd.read_csv(default_run / "tables" / "monte_carlo.csv").query("damper == 'v2'"))
    rise = 0.95 * (10 * 1 / (10 * 3)) * mcdf.loc[("fig6", 70), "xr_peak_m"]
    assert rise == pytest.approx(0.165, abs=2e-3)
    assert cl["stroke"]["value"] == pytest.approx(rise, rel=1e-9)
    assert cl["stroke"]["verdict"] == "fits"
    text = cl["stroke"]["text"]
    assert f"**{rise:.3g} m** (0.208 m linearised)" in text
    assert "exceeds that space" not in text and "stops or a larger room" not in text
    assert "size the room" not in cl["next"]["text"] and "free space" not in cl["next"]["text"]


def test_small_free_space_is_a_next_step(cfg, tmp_path):
    """A 0.15 m free space is below the 0.2075 m linearised rise: the stroke does not fit and
    the next step says so, with the level rise (not the relative stroke)."""
    c = _small(cfg, n=4)
    c["building_utube"]["utube"]["free_space_m"] = 0.15
    out = tmp_path / ID
    run_study(ID, c, out)
    cl = _claims(out)
    assert cl["stroke"]["verdict"] == "does not fit"
    assert "from 0.15 m to more than the 1000-year level rise of 0.208 m" in cl["next"]["text"]


def test_robustness_on_the_headlines_basis(default_run):
    """Issue 23: robustness was linear theory on a 9.64 milli-g base while the headline was the
    simulated 11.18 milli-g; now both are simulated on one basis with their intervals."""
    rob = pd.read_csv(default_run / "tables" / "robustness.csv").set_index("variant")
    head = rob.loc["design (as tuned)"]
    assert head["a_sim_mg"] == pytest.approx(11.18, abs=5e-3)
    assert head["a_lin_design_mg"] == pytest.approx(9.640, abs=5e-4)
    ut = rob.loc["U-tube as printed"]
    assert ut["tmd_f"] == pytest.approx(1.114, abs=5e-4)
    assert ut["a_lin_design_mg"] == pytest.approx(13.2, abs=0.05)  # by linear theory
    assert ut["a_sim_mg"] - ut["a_sim_ci_mg"] > 12.0  # the printed U-tube misses the limit
    for v in ("building frequency -5%", "building frequency +5%"):
        assert rob.loc[v, "a_sim_mg"] + rob.loc[v, "a_sim_ci_mg"] < 12.0
        assert rob.loc[v, "method"] == head["method"] == "sample_max"
    cl = _claims(default_run)
    assert cl["robustness"]["verdict"] == "detuned: meets; U-tube as printed: misses"
    assert "sample-max basis, as the headline" in cl["robustness"]["text"]
    assert "11.2 ± 0.21 milli-g" in cl["answer"]["text"] and cl["answer"]["verdict"] == "meets"

    # reviewer, defect 3: "by linear theory" quoted the exact-zeta1 linear-TMD column
    # (10.3 / 10.4 / 13.2) for the V^2 design; the V^2 linearisation gives 10.10 / 10.35 / 13.51
    for v, want in (("building frequency -5%", 10.10), ("building frequency +5%", 10.35),
                    ("U-tube as printed", 13.51)):
        assert rob.loc[v, "a_lin_v2_mg"] == pytest.approx(want, abs=0.006)
        assert f"{rob.loc[v, 'a_lin_v2_mg']:.4g} milli-g by the V² linearisation" \
            in cl["robustness"]["text"]
    assert "by linear theory" not in cl["robustness"]["text"]


def test_claim_iii_decomposition(default_run):
    """Issue 23: (iii) is the peak factor (3.23 bare against 3.57 for the linear TMD) and
    zeta1 = 0 in zeta_e (6.95 against 7.18 milli-g), a real unconservatism on this basis."""
    d = pd.read_csv(default_run / "tables" / "claim_iii_decomposition.csv").set_index("damper")
    assert d.loc["linear", "peak_factor_bare"] == pytest.approx(3.23, abs=5e-3)
    assert d.loc["linear", "peak_factor_tmd"] == pytest.approx(3.57, abs=5e-3)
    assert d.loc["v2", "a_lin_mg"] == pytest.approx(6.95, abs=5e-3)
    assert d.loc["v2", "a_lin_exact_zeta1_mg"] == pytest.approx(7.19, abs=5e-3)
    assert d.loc["v2", "from_zeta1_0"] == pytest.approx(6.9516 / 7.1875 - 1, abs=5e-4)
    for _, x in d.iterrows():  # the four factors close the identity
        prod = (1 + x.from_zeta1_0) * (1 + x.from_rms) * (1 + x.from_peak_factor) * (1 + x.residual)
        assert prod == pytest.approx(1 + x.gap, rel=1e-9)  # the CSV holds 10 digits
    assert d.loc["v2", "gap"] + d.loc["v2", "gap_ci"] < 0  # significant
    cl = _claims(default_run)["claim_iii"]
    assert cl["verdict"] == "theory unconservative by 13 %"
    assert "the peak factor -8.7 %" in cl["text"] and "not a calibration artefact" in cl["text"]


def test_higher_at_every_level_is_a_paired_comparison(default_run):
    """Issue 23: +0.27 % (13 milli-g) and +0.6 % (10 milli-g) lie inside the +-2.3 % interval
    of each mean; with common random numbers the paired interval says they are not
    significant, and the claim says so."""
    pen = _sm(pd.read_csv(default_run / "tables" / "v2_penalty.csv"))
    for a, want in ((13, 0.0027), (10, 0.0060)):
        row = pen.loc[("fig4", a)]
        assert row["excess"] == pytest.approx(want, abs=5e-4)
        assert row["verdict"] == "not distinguishable"
        assert row["ci_paired"] < row["ci_independent"] / 4
    assert (pen.loc["fig6", "verdict"] == "higher").all()
    cl = _claims(default_run)
    assert cl["fig4_penalty"]["verdict"] == "higher at 6 of 8 levels"
    assert cl["penalty"]["verdict"] == "higher at every level"


def test_printed_digits_match_the_text_as_printed():
    """Issue 23: 'reproduced to the printed digits' only with digits = the significant digits
    of the text as printed (printed_as); an echoed input is kind input, a value derived from
    the number it is compared with is kind circular."""
    from vibreport.study import load_printed, significant_digits as _significant_digits

    printed = load_printed(ID)
    for pid, e in printed.items():
        if "digits" in e:
            assert "printed_as" in e, pid
            assert e["digits"] == _significant_digits(e["printed_as"]), pid
    assert printed["s3.C"]["printed_as"] == "110,000" and printed["s3.C"]["digits"] == 2
    assert printed["s2.M_over_building_mass"]["digits"] == 1
    assert printed["s3.aref_1000yr"]["kind"] == "input"
    assert printed["s3.f"]["kind"] == "circular"
    assert _significant_digits("0.648m") == 3 and _significant_digits("5,560") == 3


def test_fig2_own_normalisation_limit_at_f0():
    """Found by the random-input loop: with zeta2_normalisation = own the closed form is 0/0 at
    f = 0 (NaN in fig2_chart.csv); the limit is a detached mass: zeta_e = 0, R = 1."""
    from vibreport.studies.tuned_mass_dampers.inputs import Fig2
    from vibreport.studies.tuned_mass_dampers.linear_charts import fig2_chart

    df = fig2_chart(Fig2(0.02, 0.0, 0.0, 1e-4, 3, (0.05,)), "own")
    assert np.isfinite(df[["zeta_e", "R"]].to_numpy()).all()
    assert df["zeta_e"].iloc[0] == 0.0 and df["R"].iloc[0] == 1.0
    assert df["R"].iloc[1] == pytest.approx(1.0, abs=1e-6)  # continuous: f = 5e-5
    assert df["zeta_e"].iloc[1] == pytest.approx(0.0, abs=1e-6)


def test_windier_site_misses_and_says_so(cfg, tmp_path):
    """The README's edit: a_ref(10 yr) = 24 milli-g with the source's damper. The page's answer
    follows the simulation (13.5 milli-g against 12 with 100 samples): it misses, and the next
    step is a redesign with the mass ratio the source's rule needs."""
    c = _small(cfg, n=20)
    c["building_utube"]["aref_10yr_mg"] = 24.0
    out = tmp_path / ID
    run_study(ID, c, out)
    cl = _claims(out)
    assert cl["answer"]["verdict"] == "misses"
    assert cl["answer"]["value"] == pytest.approx(13.5, abs=0.6)  # 20 samples
    assert ("not the chain's design for these inputs in $C$ (design value 233 000 N/(m/s)², "
            "simulated 279 000)") in cl["answer"]["text"]
    assert "$f$ (rule" not in cl["answer"]["text"]  # mu unchanged: f = 0.98 is the rule
    # reviewer, defect 5: the Fig. 6 excess at 24 milli-g is not claim (iii), which is the
    # Fig. 4 gap at 13 milli-g
    assert re.search(r"lies \d+ % above the linearised one at 24 milli-g \(Fig\. 6\); claim "
                     r"\(iii\) is Fig\. 4's linearised-against-simulated gap, -1\d\.\d % at "
                     r"13 milli-g", cl["next"]["text"]), cl["next"]["text"]
    mu_req = 16 * 0.01**2 * ((24 / 10) ** 2 - 1) ** 2
    assert f"{mu_req:.3g}" == "0.0363" and "$\\mu \\ge$ 0.0363 (now 0.02)" in cl["next"]["text"]
    assert cl["summary"]["verdict"] == "misses"
    # reviewer, defect 1: no verdict on the paper from the user's a_ref (it said C = 232 500
    # "disagrees" with 279 000, fig6_margin "reproduced", "13 of 13 reproduced")
    for cid in ("normalisation", "paper_fig6_margin", "paper_bases", "utube_tuning",
                "s4_a_over_d"):
        assert cl[cid]["verdict"] == "not applicable: inputs changed", cid
        assert "`building_utube.aref_10yr_mg`" in cl[cid]["text"], cid
        assert cl[cid]["value"] is None
    # statements resting on Section 3 only are still evaluated at the source's inputs
    assert cl["s3_xr_hat"]["verdict"] == "not reproduced"
    assert cl["paper_fig4_iii"]["verdict"] != "not applicable: inputs changed"


def test_answer_flags_both_off_design_parameters(cfg, tmp_path):
    """Reviewer, defect 5: with mu = 0.03 the answer flagged C (design 454 000 against 279 000
    simulated) but not f (rule 1/(1+mu) = 0.971 against 0.98 simulated): both now."""
    c = _small(cfg, n=4)
    c["building_utube"]["mu"] = 0.03
    out = tmp_path / ID
    run_study(ID, c, out)
    text = _claims(out)["answer"]["text"]
    assert f"{1 / 1.03:.3g}" == "0.971"
    assert "$f$ (rule $1/(1+\\mu)$ = 0.971, simulated 0.98)" in text
    assert "$C$ (design value 454 000 N/(m/s)², simulated 279 000)" in text


def test_one_interval_rule_for_the_papers_claims(default_run):
    """Reviewer, defect 4: fig4_i, ratio 1.13 +- 0.022 against '<= 1.15', reaches 1.152 and was
    called reproduced; an interval that straddles the threshold cannot be decided."""
    from vibreport.studies.tuned_mass_dampers.claims import decide

    def le(x):
        return x <= 1.15
    assert decide((1.13, 0.022), le) is None
    assert decide((1.13, 0.019), le) is True
    assert decide((1.18, 0.02), le) is False
    assert decide((0.10, 0.06), lambda x: 0.05 <= x <= 0.15) is None
    assert decide((float("nan"), 0.1), le) is False
    claims = pd.read_csv(default_run / "tables" / "paper_claims.csv").set_index("id")
    r = claims.loc["fig4_i"]
    assert r["sim_S"] == pytest.approx(1.13, abs=0.005) and r["sim_S"] + r["ci_S"] > 1.15
    assert r["verdict"].startswith("cannot be decided on the sample-max basis (95 % interval)")
    cl = _claims(default_run)
    assert re.search(r"; (\w+, )*fig4_i(, \w+)* cannot be decided \(a 95 % interval straddles",
                     cl["paper_bases"]["text"])
    n = len(claims)
    rep = int(claims["verdict"].str.startswith("reproduced").sum())
    assert cl["paper_bases"]["verdict"] == f"{rep} of {n} reproduced" and rep < n
