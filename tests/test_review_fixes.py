"""The engineering review of the landed reports: each error it found, pinned.

* feeder_bowl: the design chart's caption said the feasible sets lie between the red
  lines of the 1/Theta panel; they lie outside (|1/Theta| >= 1/theta_max).
* tuned_mass_dampers: ``reduction`` meant 1 - a_hat/a_ref in one chain table and
  a_hat/a_ref in the other; now reduction = 1 - response_ratio everywhere.
* central_difference: the steady-state figure drew "simulated" markers, and the
  sweep listed a steady error, at time steps where the scheme is unstable.
"""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest


def _manifest(out):
    return json.loads((out / "manifest.json").read_text())


def _caption(out, name: str) -> str:
    return next(f["caption"] for f in _manifest(out)["figures"] if f["name"] == name)


# ----------------------------------------------------------------------------- feeder bowl


def test_feeder_design_chart_caption_matches_feasibility(default_results):
    out = default_results("feeder_bowl")
    df = pd.read_csv(out / "tables" / "design_chart.csv")
    theta_max = 0.09
    inv = df["dynamic_stiffness_per_M0_1_rad"].abs()
    # feasible <=> |1/Theta| >= 1/theta_max: outside the band between the red lines
    assert (df["within_limit"] == (inv >= 1 / theta_max - 1e-9)).all()
    cap = _caption(out, "design_chart")
    assert "outside the red band" in cap and "between the red lines" not in cap
    assert "5+1 at 11.7 1/rad is feasible, 5+0 at 10.6 1/rad is not" in cap


def test_feeder_thin_ring_inertia_variant(default_results):
    out = default_results("feeder_bowl")
    v = pd.read_csv(out / "tables" / "variants.csv").set_index("variant")
    row = v.loc["inertia of a thin ring (I_O = m R^2)"]
    assert row["inertia_factor"] == 1.0
    assert row["theta_redesign_rad"] == pytest.approx(0.235, abs=5e-4)  # 5+1 with I = m R^2
    assert row["best_set"] == "1+0" and row["beta_best"] > 1.0  # above resonance
    assert _manifest(out)["results"]["variants"]["inertia"]["best_set"] == "1+0"


def test_feeder_figures_flag_resonance(default_results):
    out = default_results("feeder_bowl")
    assert "hatched: above resonance" in _caption(out, "margin_chart")
    cap = _caption(out, "plate_stress")
    assert "166,543 MPa" in cap and "not a design" in cap  # 2+0, f_n within 20 % of f


# ----------------------------------------------------------------------------- TMD


def test_tmd_reduction_has_one_meaning(default_results):
    out = default_results("tuned_mass_dampers")
    for name, aref, ratio in (("section3_chain", 13.0, 0.5345510), ("section4_chain", 20.0,
                                                                     0.4696633)):
        t = pd.read_csv(out / "tables" / f"{name}.csv").set_index("quantity")["value"]
        assert t["response_ratio"] == pytest.approx(t["a_hat_mg"] / aref, rel=1e-9)
        assert t["response_ratio"] == pytest.approx(ratio, abs=1e-6)
        assert t["reduction"] == pytest.approx(1 - t["response_ratio"], rel=1e-12)
        assert t["reduction_exact_zeta1"] == pytest.approx(1 - t["response_ratio_exact_zeta1"])
    sc = pd.read_csv(out / "source_comparison.csv").set_index("id")
    assert "s4.reduction" not in sc.index
    assert sc.loc["s4.response_ratio", "status"] == "reproduced"  # 0.4697 against 0.47


# ----------------------------------------------------------------------------- central diff.


def test_cd_unstable_steps_have_no_steady_state(default_results):
    out = default_results("central_difference")
    r = _manifest(out)["results"]
    dt_crit = r["dt_crit_s"]
    ss = pd.read_csv(out / "tables" / "steady_state.csv")
    cd = ss[ss.method == "central_difference"]
    assert (cd.dt_s < dt_crit).all()  # no closed-form "steady state" at 0.09 or 0.1 s
    sweep = pd.read_csv(out / "tables" / "dt_sweep.csv")
    unstable = sweep[~sweep.stable]
    assert set(unstable.dt_s) == {0.09, 0.1}
    # the closed form of a steady state never reached: finite, marked by stable = False
    # (no NaN in a table, issue 19), and said so in the caption
    assert np.isfinite(sweep.steady_error_x1_central_difference).all()
    tables = {t["name"]: t.get("caption", "") for t in _manifest(out)["tables"]}
    assert "never reaches" in tables["dt_sweep"]
    assert "unstable and has no steady state" in _caption(out, "steady_state")


def test_cd_steady_state_figure_marks_only_simulations():
    from vibreport.plotting import style_context
    from vibreport.studies.central_difference.figures import fig_steady_state

    dt_crit = 0.0885
    curve = pd.DataFrame({"dt_s": [0.01, 0.08], "dof": [1, 1],
                          "ratio_central_difference": [1.0, 1.2],
                          "ratio_newmark_average": [1.0, 0.8]})
    sim = pd.DataFrame({"method": ["central_difference"] * 2, "dt_s": [0.04, 0.1],
                        "dof": [1, 1], "basis": ["simulation", "closed_form"],
                        "amplitude_m": [1.0, 1.0], "exact_amplitude_m": [1.0, 1.0],
                        "amplitude_ratio": [1.05, 1.34]})
    with style_context():
        fig = fig_steady_state(curve, sim, dt_crit)
    ax = fig.axes[0]
    xs = [x for line in ax.lines if line.get_linestyle() == "None"
          for x in np.atleast_1d(line.get_xdata())]
    assert xs == [0.04]  # the closed-form row at the unstable 0.1 s is not drawn as simulated
    assert any("unstable" in t.get_text() for t in ax.get_legend().get_texts())


def test_cd_accuracy_advice_and_resonance(default_results):
    out = default_results("central_difference")
    r = _manifest(out)["results"]
    assert r["dt_for_1pct_steady_error_s"] == pytest.approx(0.01881, abs=2e-5)
    peaks = {(p["method"], p["dt_s"]): p for p in r["resonance_peaks"]}
    assert peaks[("exact", 0.0)]["omega_peak_rad_s"] == pytest.approx(9.4629, abs=1e-3)
    assert peaks[("central_difference", 0.04)]["shift"] == pytest.approx(0.00569, abs=5e-5)
    assert peaks[("newmark_average", 0.04)]["shift"] == pytest.approx(-0.01169, abs=5e-5)
    # below the resonance central difference underestimates: about -0.9 % at dt = 0.04 s
    assert r["below_resonance"]["omega_rad_s"] == pytest.approx(8.04, abs=0.01)
    assert r["below_resonance"]["errors"]["0.04"] == pytest.approx(-0.00944, abs=5e-5)


def test_tmd_claims_read_as_penalty_and_decomposition(default_results):
    out = default_results("tuned_mass_dampers")
    c = pd.read_csv(out / "tables" / "paper_claims.csv").set_index("id")
    # issue 23: (iii) is the peak factor and zeta1 = 0, not a calibration artefact
    assert "calibration artefact" not in c.loc["fig4_iii", "verdict"]
    assert "peak factor 3.23 bare against 3.54 with the TMD -8.7%" in c.loc["fig4_iii", "finding"]
    assert "0.3 to 13.1 % against" in c.loc["fig4_i", "finding"]
    assert "significantly higher (paired 95 % interval) at 5 of 7 levels" in c.loc["fig4_i",
                                                                                    "finding"]
    assert "chosen by this study" in c.loc["fig4_i", "criterion"]
    for name in ("fig4", "fig6"):
        assert "pseudo-acceleration" in _caption(out, name)


def test_tmd_detuning_and_damping_sensitivity(default_results):
    out = default_results("tuned_mass_dampers")
    s = pd.read_csv(out / "tables" / "design_sensitivity.csv")
    det = s[s.case == "building frequency error"].set_index("building_frequency_factor")
    assert det.loc[1.0, "a_hat_mg"] == pytest.approx(9.640, abs=5e-4)  # exact zeta_e, 20 mg
    assert det.loc[0.95, "a_hat_mg"] == pytest.approx(10.266, abs=5e-4)
    assert det.loc[1.05, "a_hat_mg"] == pytest.approx(10.377, abs=5e-4)
    assert (det.a_hat_mg < 12.0).all()  # +-5 % detuning keeps the 12 milli-g target
    dmp = s[s.case == "building damping"].set_index("zeta1")
    assert dmp.loc[0.005, "a_hat_mg"] == pytest.approx(10.108, abs=5e-4)
    assert dmp.loc[0.02, "a_hat_mg"] == pytest.approx(8.855, abs=5e-4)
    assert dmp.loc[0.005, "a_hat_no_tmd_mg"] == pytest.approx(20 * 2**0.5, rel=1e-9)


def test_cd_damped_modes(default_results):
    """One mode oscillates (1.52 Hz, zeta 0.117), the other is overdamped: the undamped
    1.23 and 3.60 Hz match no visible resonance."""
    out = default_results("central_difference")
    t = pd.read_csv(out / "tables" / "damped_modes.csv")
    osc = t[t.kind == "oscillating pair"]
    assert len(osc) == 1
    assert osc.f_d_Hz.iloc[0] == pytest.approx(1.5185, abs=1e-4)
    assert osc.zeta.iloc[0] == pytest.approx(0.11714, abs=1e-5)
    real = t[t.kind == "real (overdamped)"].sort_values("time_constant_s")
    np.testing.assert_allclose(real.time_constant_s, [1 / 132.26625, 1 / 2.4830348], rtol=1e-6)
