"""The central_difference study with the default config against the spec's numbers.

The study runs once per module with figure saving stubbed out (the figures are still
built; tests/test_study_runs.py runs the full study with figures). Tolerances follow the
digits the spec prints: half a unit of the last printed digit, stated per test.
"""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from vibreport.numerics import integrators as itg


@pytest.fixture(scope="module")
def cd(default_results):
    out = default_results("central_difference")
    manifest = json.loads((out / "manifest.json").read_text())

    def table(name):
        return pd.read_csv(out / "tables" / f"{name}.csv")

    comparison = pd.read_csv(out / "source_comparison.csv", keep_default_na=False)
    checks = pd.read_csv(out / "checks.csv")
    return {"out": out, "manifest": manifest, "table": table, "comparison": comparison,
            "checks": checks, "r": manifest["results"]}


# --------------------------------------------------------------------------- source comparison


def test_status_counts(cd):
    """All final matrices, loads and Example 2 values reproduced; every component that
    carries a hand slip is a source error (issue 23: one rule for the t = 0.12 and 0.16
    rows); the 16 structural zeros are kind ``structural``, counted apart."""
    comp = cd["comparison"]
    counts = comp.groupby(["kind", "status"]).size().to_dict()
    assert counts == {("printed", "reproduced"): 109, ("printed", "source_error"): 21,
                      ("structural", "reproduced"): 16}
    zeros = comp[comp.source_value == 0]
    assert set(zeros.kind) == {"structural"} and len(zeros) == 16
    x = comp[comp.id.str.contains(r"\.x\[")]
    assert len(x) == 14
    assert x.status.value_counts().to_dict() == {"reproduced": 9, "source_error": 5}
    assert set(x[x.status == "source_error"].id) == {
        "ex1.t0.08.x[0]", "ex1.t0.12.x[0]", "ex1.t0.12.x[1]", "ex1.t0.16.x[0]",
        "ex1.t0.16.x[1]"}
    errors = comp[comp.status == "source_error"]
    assert errors.note.str.startswith("source error: ").all()
    # the five slips are each named on the row that carries them first
    named = " ".join(errors.note)
    for slip in ("32150", "12500", "0.02680 for 0.02660", "1.4112 instead of 14.112", "3050.64"):
        assert slip in named, slip
    # issue 23: the rows of t = 0.16 carry their slip consistently; x2 rows carry x2 notes
    t16 = comp[comp.id.str.startswith("ex1.t0.16.") & ~comp.id.str.contains(r"\.F\[")]
    assert set(t16.status) == {"source_error"}
    for row in t16[t16.id.str.endswith("[1]")].itertuples():
        assert "x2" in row.note.split("source error: ")[1][:60], row.id


@pytest.mark.parametrize(("pid", "status", "rel"), [
    # rel = (computed - printed)/printed from the spec's recomputed values (4 digits)
    ("ex1.aM_diag[0]", "source_error", 31250 / 32150 - 1),
    ("ex1.cM_diag[1]", "source_error", 9.0),
    ("ex1.t0.08.x[0]", "source_error", 0.0266026 / 0.02680 - 1),
    ("ex1.t0.12.x[0]", "source_error", 0.0568320 / 0.05717 - 1),
    ("ex1.t0.12.x[1]", "source_error", 0.0117067 / 0.01176 - 1),
    ("ex1.t0.16.x[0]", "source_error", 0.0922242 / 0.09213 - 1),
    ("ex1.t0.16.minus_Tx[1]", "source_error", 934.492 / 938.844 - 1),
    ("ex1.t0.16.F_minus_Tx[0]", "source_error", 3850.2016 / 3857.6755 - 1),
    ("ex1.t0.16.Fhat[0]", "source_error", 3052.5437 / 3055.5255 - 1),
    ("ex1.t0.16.Rx[1]", "source_error", 412.012 / 418.7875 - 1),
    ("ex1.Pinv[1,1]", "reproduced", 5.38721 / 5.39 - 1),
    ("ex2.t0.15.x[0]", "reproduced", 0.0918900 / 0.09188 - 1),
    ("ex2.detP", "reproduced", 0.0),
])
def test_selected_rows(cd, pid, status, rel):
    row = cd["comparison"].set_index("id").loc[pid]
    assert row.status == status
    # the spec's recomputed values carry 6 significant digits: 2e-5 absolute on rel
    assert float(row.rel_deviation) == pytest.approx(rel, abs=2e-5)
    if status != "reproduced":
        assert row.note


def test_replay_locates_the_slips(cd):
    """Spec 4.1: replays of single steps from the printed predecessors and printed P^-1."""
    rep = cd["table"]("source_replay").set_index("id")
    # x1(0.08): the source's own product line gives 0.026595 (printed 0.02680)
    assert rep.loc["ex1.t0.08.x[0]", "replay"] == pytest.approx(0.026595, abs=5e-7)
    # x(0.12): the step's own arithmetic is right (+0.006 %, +0.012 % in the spec's sense)
    assert abs(rep.loc["ex1.t0.12.x[0]", "rel_dev_replay"]) < 1e-4
    assert abs(rep.loc["ex1.t0.12.x[1]", "rel_dev_replay"]) < 2e-4
    # -T x(0.12): replay [3415.727, 938.844] exposes the 1.4112-for-14.112 slip
    assert rep.loc["ex1.t0.16.minus_Tx[0]", "replay"] == pytest.approx(3415.727, abs=5e-4)
    assert rep.loc["ex1.t0.16.minus_Tx[1]", "replay"] == pytest.approx(938.844, abs=5e-4)
    # x(0.16): replay [0.092653, 0.018235]
    assert rep.loc["ex1.t0.16.x[0]", "replay"] == pytest.approx(0.092653, abs=5e-7)
    assert rep.loc["ex1.t0.16.x[1]", "replay"] == pytest.approx(0.018235, abs=5e-7)
    # Example 2 x1(0.15) with the rounded P^-1: 0.0918776
    assert rep.loc["ex2.t0.15.x[0]", "replay"] == pytest.approx(0.0918776, abs=5e-8)
    note = cd["comparison"].set_index("id").loc["ex1.t0.08.x[0]", "note"]
    assert "0.02680" in note and "Replay" in note


# --------------------------------------------------------------------------- contract tables


def test_response_table(cd):
    df = cd["table"]("response")
    assert list(df.columns) == ["case", "method", "t_s", "dof", "x_m"]
    assert set(df.method) == {"source_convention", "central_difference", "newmark_average",
                              "exact"}
    assert set(df.dof) == {1, 2}
    assert len(df) == (26 + 21) * 4 * 2
    src = df[(df.case == "example_1") & (df.method == "source_convention")]
    x1 = src[src.dof == 1].set_index("t_s").x_m
    x2 = src[src.dof == 2].set_index("t_s").x_m
    # spec 5.1, Figure 2 extremes, 6 decimals
    assert x1.max() == pytest.approx(0.219709, abs=5e-7) and x1.idxmax() == pytest.approx(0.80)
    assert x1.min() == pytest.approx(-0.195661, abs=5e-7) and x1.idxmin() == pytest.approx(0.52)
    assert x2.max() == pytest.approx(0.046959, abs=5e-7) and x2.idxmax() == pytest.approx(0.76)
    assert x2.min() == pytest.approx(-0.042472, abs=5e-7)
    ex3 = df[(df.case == "example_2") & (df.method == "source_convention") & (df.dof == 2)]
    assert ex3.x_m.min() == pytest.approx(-0.043916, abs=5e-7)  # Figure 3, at 1.00 s
    exact = df[(df.case == "example_1") & (df.method == "exact")].set_index(["t_s", "dof"]).x_m
    # spec 6.1 exact values, 6 significant digits
    assert exact.loc[(0.04, 1)] == pytest.approx(0.00128462, abs=5e-9)
    assert exact.loc[(0.20, 2)] == pytest.approx(0.0180798, abs=5e-8)
    assert exact.loc[(1.00, 1)] == pytest.approx(-0.0506528, abs=5e-8)


def test_exact_fine_extremes(cd):
    """Spec 5.1: continuous extremes 0.214060 / -0.192354 (x1), 0.046820 / -0.042551 (x2)."""
    df = cd["table"]("exact_fine")
    x1, x2 = df[df.dof == 1].x_m, df[df.dof == 2].x_m
    # 1 ms grid: the sampled extreme is low by at most |x''| dt^2/8 ~ 20 * 1e-6 / 8 = 2.5e-6
    assert x1.max() == pytest.approx(0.214060, abs=3e-6)
    assert x1.min() == pytest.approx(-0.192354, abs=3e-6)
    assert x2.max() == pytest.approx(0.046820, abs=3e-6)
    assert x2.min() == pytest.approx(-0.042551, abs=3e-6)


def test_stability_table(cd):
    df = cd["table"]("stability")
    assert list(df.columns) == ["case", "dt_s", "dt_over_dt_crit", "growth_factor", "stable"]
    s = df.set_index("case")
    # spec 6.3: 0.452 and 0.565 dt_crit, rho to 5 decimals
    assert s.loc["example_1", "dt_over_dt_crit"] == pytest.approx(0.452, abs=5e-4)
    assert s.loc["example_2", "dt_over_dt_crit"] == pytest.approx(0.565, abs=5e-4)
    assert s.loc["example_1", "growth_factor"] == pytest.approx(0.95524, abs=5e-6)
    assert s.loc["stability_dt_0.09", "growth_factor"] == pytest.approx(1.01212, abs=5e-6)
    assert s.loc["stability_dt_0.12", "growth_factor"] == pytest.approx(1.26537, abs=5e-6)
    assert list(df.stable) == [True, True, True, True, True, False, False, False, False]


def test_long_runs(cd):
    """Spec 6.3: e-folding times 7.47/1.85/1.12/0.51 s, |x| > 1 m at 58.1/13.9/8.1/3.2 s."""
    lr = cd["table"]("stability_growth").set_index("dt_s")
    expected = {0.09: (7.47, 58.1), 0.095: (1.85, 13.9), 0.1: (1.12, 8.1), 0.12: (0.51, 3.2)}
    for dt, (efold, t1) in expected.items():
        # printed with 2-3 significant digits: half a unit of the last one
        assert lr.loc[dt, "e_folding_time_s"] == pytest.approx(efold, abs=0.005 + 1e-9)
        assert lr.loc[dt, "t_first_above_1m_s"] == pytest.approx(t1, abs=0.05 + 1e-9)
        assert lr.loc[dt, "observed_growth_factor"] == pytest.approx(
            lr.loc[dt, "spectral_radius"], rel=1e-6)
    hist = cd["table"]("stability_histories")
    h = hist[(hist.dt_s == 0.088) & (hist.t_s <= 20.0) & (hist.dof == 1)]
    assert h.x_m.abs().max() == pytest.approx(0.2165, abs=5e-5)  # spec: stays at 0.2165 m


def test_convergence_table(cd):
    """Spec 6.2 (4 significant digits) and section 7 (Newmark)."""
    df = cd["table"]("convergence")
    assert list(df.columns) == ["method", "dt_s", "max_abs_error_m"]
    e = df.set_index(["method", "dt_s"]).max_abs_error_m
    spec = {("central_difference", 0.04): 7.244e-3, ("central_difference", 0.02): 1.769e-3,
            ("central_difference", 0.00125): 6.858e-6, ("source_convention", 0.04): 1.027e-1,
            ("source_convention", 0.02): 4.949e-2, ("source_convention", 0.00125): 3.022e-3,
            ("newmark_average", 0.04): 1.552e-2, ("newmark_average", 0.02): 3.960e-3}
    for key, value in spec.items():
        assert e.loc[key] == pytest.approx(value, rel=1e-3), key
    orders = cd["r"]["orders"]
    assert orders["central_difference"] == pytest.approx(2.0, abs=0.05)
    assert orders["source_convention"] == pytest.approx(1.0, abs=0.05)
    assert orders["newmark_average"] == pytest.approx(2.0, abs=0.05)
    # Newmark's error is about twice central difference's (spec section 7)
    ratio = e.loc[("newmark_average", 0.00125)] / e.loc[("central_difference", 0.00125)]
    assert 2.0 < ratio < 2.5


def test_velocity_convergence(cd):
    """Centred CD velocities and Newmark velocities converge at second order (spec section 7)."""
    v = cd["table"]("velocity_convergence").set_index(["method", "dt_s"]).max_abs_error_m_s
    for method in ("central_difference", "newmark_average"):
        ratios = [v.loc[(method, dt)] / v.loc[(method, dt / 2)] for dt in (0.01, 0.005, 0.0025)]
        # halving dt divides the error by 4 (asymptotic regime: within 1 %)
        np.testing.assert_allclose(ratios, 4.0, rtol=0.01)
    assert cd["r"]["velocity_orders"]["central_difference"] == pytest.approx(2.0, abs=0.05)


def test_fitted_order_is_nan_for_a_diverged_run():
    from vibreport.studies.central_difference.model import fitted_order

    assert fitted_order([0.1, 0.05], [1e-3, 2.5e-4]) == pytest.approx(2.0, rel=1e-12)
    assert np.isnan(fitted_order([0.1, 0.05], [np.inf, 1e-3]))


def test_dt_sweep_table(cd):
    """Spec section 7 sweep table (printed to 4-5 significant digits)."""
    s = cd["table"]("dt_sweep").set_index("dt_s")
    spec = {  # dt: CD error, CD peak x1, source error, NM error, NM peak, ss CD, ss NM
        0.04: (7.244e-3, 0.21971, 1.028e-1, 1.552e-2, 0.20102, 0.0464, -0.0855),
        0.05: (1.152e-2, 0.22105, 1.305e-1, 2.394e-2, 0.19436, 0.0738, -0.1301),
        0.08: (2.841e-2, 0.21928, 2.166e-1, 5.764e-2, 0.16045, 0.2045, -0.2981),
        0.1: (5.329e-2, 0.23710, 2.711e-1, 8.467e-2, 0.13175, 0.3442, -0.4235),
    }
    for dt, (cde, cdp, se, nme, nmp, sscd, ssnm) in spec.items():
        row = s.loc[dt]
        assert row.max_error_central_difference_m == pytest.approx(cde, rel=1e-3)
        assert row.peak_x1_central_difference_m == pytest.approx(cdp, abs=5e-6)
        assert row.max_error_source_convention_m == pytest.approx(se, rel=1e-3)
        assert row.max_error_newmark_average_m == pytest.approx(nme, rel=1e-3)
        assert row.peak_x1_newmark_average_m == pytest.approx(nmp, abs=5e-6)
        # unstable: the closed form of a steady state never reached (spec: +26.81 %, +34.42 %
        # "not reached"); the stable column says so, the cell stays finite
        assert row.steady_error_x1_central_difference == pytest.approx(sscd, abs=5e-5)
        assert row.steady_error_x1_newmark_average == pytest.approx(ssnm, abs=5e-5)
    assert not s.loc[0.09, "stable"] and s.loc[0.0885, "stable"]


def test_steady_state_table(cd):
    ss = cd["table"]("steady_state")
    sim = ss[(ss.basis == "simulation") & (ss.method == "central_difference") & (ss.dt_s == 0.04)]
    # spec 6.4: simulation over 10-20 s gives 0.15173 m (x1) and 0.033980 m (x2)
    np.testing.assert_allclose(sim.sort_values("dof").amplitude_m, [0.15173, 0.033980],
                               atol=5e-6)
    # no simulated steady state for an unstable step
    assert ss[(ss.basis == "simulation") & (ss.method == "central_difference")
              & (ss.dt_s == 0.1)].empty
    assert (ss[ss.method == "newmark_average"].amplitude_ratio < 1).all()
    assert (ss[ss.method == "central_difference"].amplitude_ratio > 1).all()


def test_early_time_verdict_numbers(cd):
    """Spec 6.4: at t = 0.20 s textbook CD 0.092224 / 0.091890, source 0.123079 / 0.129396."""
    et = cd["r"]["early_time"]
    assert et["exact_x1_m"] == pytest.approx(0.0927919, abs=5e-8)
    assert et["example_1"]["central_difference"] == pytest.approx(0.092224, abs=5e-7)
    assert et["example_2"]["central_difference"] == pytest.approx(0.091890, abs=5e-7)
    assert et["example_1"]["source_convention"] == pytest.approx(0.123079, abs=5e-7)
    assert et["example_2"]["source_convention"] == pytest.approx(0.129396, abs=5e-7)
    cases = cd["r"]["cases"]
    # transient peaks (spec 6.4): exact 0.21406; CD 0.21971 and 0.22105 (5 digits)
    assert cd["r"]["x1_exact_peak_m"] == pytest.approx(0.21406, abs=5e-6)
    assert cases["example_1"]["peak_x1_m"]["central_difference"] == pytest.approx(0.21971,
                                                                                   abs=5e-6)
    assert cases["example_2"]["min_x1_m"]["central_difference"] == pytest.approx(-0.19514,
                                                                                  abs=5e-6)


def test_energy_table(cd):
    en = cd["table"]("energy")
    assert en.groupby(["case", "method"]).size().shape[0] == 4
    last = en[(en.case == "example_1") & (en.method == "central_difference")].iloc[-1]
    # the discrete input work over 1 s is close to the exact 341.905 J (spec 6.1); the
    # discrete and exact bookkeeping differ by O(dt^2), about 0.6 % here
    assert last.input_work_J == pytest.approx(341.905, rel=0.01)
    assert en.residual_J.abs().max() < 1e-10


def test_sdof_tables(cd):
    """Spec 6.6 derived quantities and the central-difference errors on [0, 2] s."""
    props = cd["table"]("sdof_properties").set_index("quantity").value
    expected = {"omega_n": 8.246211, "f_n": 1.312425, "T_n": 0.761948, "c_critical": 4123.106,
                "static_deflection_g9.81": 0.144265, "dt_crit_central_difference": 0.242536,
                "k_spring_tyre_in_series": 15533, "omega_spring_tyre_in_series": 7.8824,
                "omega_d_zeta_0.25": 7.984360, "amplitude_ratio_per_cycle_zeta_0.25": 0.19744}
    for q, v in expected.items():
        # the spec prints 5-7 significant digits: relative 5e-5 covers the coarsest
        assert props[q] == pytest.approx(v, rel=5e-5), q
    # the tyre acts on the unsprung mass: a tyre-alone limit for the body has no meaning
    assert not any("tyre_alone" in q for q in props.index)
    conv = cd["table"]("sdof_convergence").set_index(["zeta", "x0_m", "dt_s"]).max_abs_error_m
    spec = {0.0: (8.050e-4, 2.009e-4, 5.019e-5), 0.25: (1.661e-4, 4.155e-5, 1.038e-5),
            1.0: (2.578e-4, 6.443e-5, 1.610e-5), 2.0: (2.991e-4, 7.464e-5, 1.864e-5)}
    for zeta, errs in spec.items():
        for dt, err in zip((0.02, 0.01, 0.005), errs, strict=True):
            assert conv.loc[(zeta, 0.05, dt)] == pytest.approx(err, rel=1e-3)


def test_sdof_stability_just_above_the_limit():
    """Spec 6.6: at dt = 0.25 s (1.03 dt_crit) |x| reaches 3.9e15 m undamped and 4.5e5 m at
    zeta = 0.25 within 20 s; at 0.24 s it stays at 0.05 m."""
    m, k = 250.0, 17000.0
    cc = 2 * np.sqrt(k * m)
    out = {}
    for dt in (0.24, 0.25):
        for zeta in (0.0, 0.25):
            n = itg.n_steps_for(dt, 20.0)
            h = itg.central_difference([[m]], [[zeta * cc]], [[k]], np.zeros(n + 1), [0.05],
                                       [0.0], dt, n)
            out[(dt, zeta)] = np.max(np.abs(h.x))
    assert out[(0.24, 0.0)] <= 0.05 + 1e-12
    assert out[(0.25, 0.0)] == pytest.approx(3.9e15, rel=0.02)  # 2 printed digits
    assert out[(0.25, 0.25)] == pytest.approx(4.5e5, rel=0.02)


# --------------------------------------------------------------------------- checks and results


def test_all_checks_pass(cd):
    checks = cd["checks"]
    assert checks.passed.all(), checks[~checks.passed]
    ids = set(checks.id)
    for cid in ("dt_crit", "exact_vs_solve_ivp", "order_central_difference",
                "order_source_convention", "order_newmark_average", "cd_error_small",
                "one_step_lead_example_1", "growth_dt_0.09", "growth_dt_0.12",
                "energy_example_1_central_difference", "energy_example_2_source_convention",
                "steady_newmark_average_dt_0.04_x1", "sdof_order_zeta_2_x0_0.05_v0_0",
                "sdof_closed_form_zeta_1_x0_0_v0_0.5", "sdof_no_crossing_zeta_1_x0_0.05_v0_0"):
        assert cid in ids, cid
    c = checks.set_index("id")
    assert c.loc["dt_crit", "expected"] == pytest.approx(0.0885061, abs=5e-8)
    assert c.loc["exact_vs_solve_ivp", "computed"] < 1e-11  # spec: 2.3e-13 m agreement


def test_results_for_the_template(cd):
    r = cd["r"]
    assert r["dt_crit_s"] == pytest.approx(0.0885061, abs=5e-8)
    np.testing.assert_allclose(r["omega_n_rad_s"], [7.70460, 22.59732], atol=5e-6)
    np.testing.assert_allclose(r["steady_amplitude_m"], [0.145006, 0.032551], atol=5e-7)
    np.testing.assert_allclose(r["steady_phase_deg"], [-162.48, -149.34], atol=5e-3)
    np.testing.assert_allclose(sorted(r["state_eigenvalues_real"]),
                               [-132.266, -2.48303, -1.12536, -1.12536], rtol=5e-6)
    assert r["load_phase_lead_deg"]["example_1"] == pytest.approx(28.6, abs=0.05)
    assert r["displacement_counts"]["reproduced"] == 9
    assert r["displacement_counts"]["source_error"] == 5
    assert r["source_applicable"] is True


def test_figures_are_declared(cd):
    names = {f["name"] for f in cd["manifest"]["figures"]}
    assert names == {"response_example_1", "response_example_2", "error_example_1",
                     "error_example_2", "convergence", "stability", "energy", "steady_state",
                     "frequency_response", "sdof_regimes"}


def test_frequency_response_table(cd):
    """At the load frequency the curves equal the steady-state amplitudes (spec 6.1, 6.4)."""
    fr = cd["table"]("frequency_response")
    at = fr[np.isclose(fr.omega_rad_s, 12.5)].set_index(["method", "dt_s", "dof"]).amplitude_m
    # |X| = 0.145006, 0.032551 m exact (6 digits); CD at dt = 0.04 s is 0.15173 m (5 digits)
    assert at.loc[("exact", 0.0, 1)] == pytest.approx(0.145006, abs=5e-7)
    assert at.loc[("exact", 0.0, 2)] == pytest.approx(0.032551, abs=5e-7)
    assert at.loc[("central_difference", 0.04, 1)] == pytest.approx(0.15173, abs=5e-6)
    assert at.loc[("newmark_average", 0.05, 1)] / 0.145006 - 1 == pytest.approx(-0.1301,
                                                                                  abs=5e-5)


@pytest.mark.parametrize("fmt", ["md", "html"])
def test_prose_renders_with_the_findings(cd, repo, fmt):
    from vibreport.report import study_context

    prose = study_context("central_difference", 1, cd["out"].parent, repo / "templates")["prose"]
    text = " ".join(prose[fmt].values())
    for phrase in ("0.0885061", "load at the new time", "numerical error, not physics",
                   "+4.64 %", "-8.55 %", "ASSUMED mass", "0.02680 for 0.02660", "1.4112",
                   "Missing pages",
                   # issue 23: the advice's digits keep it true; the band below resonance
                   "Δt ≤ 0.0188 s", "5.46-9.43 rad/s", "below 5.46 rad/s"):
        assert phrase in text, phrase
    if fmt == "html":
        assert "<math" in text and "$" not in prose["html"]["model"]


def test_claims_issue_23(cd, default_config):
    """Issue 23: the printed step keeps the 1 % statement true (0.019 s gives +1.02 %), and
    central difference underestimates x1 below resonance only in a band (positive again
    below 5.46 rad/s, +0.02 % at 2 rad/s)."""
    from vibreport.numerics import integrators as itg
    from vibreport.numerics import linear
    from vibreport.studies.central_difference import inputs as cdin

    claims = {c["id"]: c for c in cd["manifest"]["claims"]}
    assert claims["step_advice"]["value"] == pytest.approx(0.0188, abs=1e-12)
    assert claims["step_advice"]["verdict"] == "Δt ≤ 0.0188 s"
    sys_ = cdin.parse(default_config["central_difference"]).system
    if True:
        X = np.abs(linear.harmonic_steady_state_amplitude(sys_.M, sys_.C, sys_.K, sys_.F0,
                                                          sys_.omega))

        def err(dt):
            a = np.abs(itg.central_difference_harmonic_amplitude(sys_.M, sys_.C, sys_.K,
                                                                 sys_.F0, sys_.omega, dt))
            return np.max(np.abs(a / X - 1))

        assert err(0.0188) <= 0.01 < err(0.019)
    bands = cd["r"]["below_resonance_bands"]
    b04 = next(b for b in bands if b["dt_s"] == 0.04)
    assert b04["under"][0]["from_rad_s"] == pytest.approx(5.459, abs=2e-3)
    assert b04["over"][0]["extreme_error"] > 0
    assert all(c["about"] in ("inputs", "source") for c in claims.values())
    assert {"summary", "stability", "step_advice", "below_resonance", "next"} <= set(claims)
