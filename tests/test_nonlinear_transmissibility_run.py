"""nonlinear_transmissibility: the default run (statuses of S1-S25, tables, decision)."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

S = "nonlinear_transmissibility"


@pytest.fixture(scope="module")
def run(default_results):
    out = default_results(S)
    return out, json.loads((out / "manifest.json").read_text())


def test_statements_and_printed_values(run):
    out, _ = run
    sc = pd.read_csv(out / "source_comparison.csv", keep_default_na=False).set_index("id")
    assert {f"S{i}" for i in range(1, 26)} <= set(sc.index)
    # one rule for statements (source.py): reproduced only where a statement holds under every
    # tested condition; a slip of the source's own derivation or arithmetic is source_error
    expected = {"S4": "reproduced", "S10": "reproduced", "S20": "not_reproducible",
                "S24": "not_reproducible", "S13": "not_reproducible", "S1": "reproduced",
                "S11": "reproduced", "S25": "reproduced", "p.P_static": "source_error"}
    for sid, st in expected.items():
        assert sc.loc[sid, "status"] == st, sid
    for sid in ("S12", "S14", "S16", "S17", "S18", "S21"):
        assert sc.loc[sid, "status"] == "not_reproducible"
        frac = float(sc.loc[sid, "computed_value"])
        assert 0 <= frac < 1 and abs(frac * 9 - round(frac * 9)) < 1e-9  # 9 tested amplitudes
        assert sc.loc[sid, "note"].startswith(("holds in part", "holds at none")), sid
    for sid in ("S2", "S5"):
        assert sc.loc[sid, "kind"] == "structural"
    # second review: S19, S22, S23 are claims of the source, not identities of the model
    for sid, st in (("S19", "reproduced"), ("S22", "not_reproducible"), ("S23", "reproduced")):
        assert (sc.loc[sid, "kind"], sc.loc[sid, "status"]) == ("statement", st), sid
    assert sc.loc["S24", "note"].startswith("does not hold")
    assert sc.loc["p.integral_m1", "kind"] == "reconstructed"
    assert set(sc.kind) == {"printed", "statement", "structural", "reconstructed"}
    assert sc.loc["p.Cd", "status"] == "reproduced"
    assert float(sc.loc["p.Cd", "computed_value"]) == pytest.approx(103555.16, abs=0.01)
    assert sc.loc["p.k", "status"] == "close"
    assert float(sc.loc["p.deflection", "computed_value"]) == pytest.approx(5.649, abs=5e-4)
    assert "2.22 mm" in sc.loc["S18", "note"]


def test_contract_tables_and_roots(run):
    out, _ = run
    fr = pd.read_csv(out / "tables" / "forced_response.csv")
    sel = fr[(fr.criterion == "harmonic_balance") & (fr.damper == "illustrative") & (fr.m == 3)
             & (fr.n == 1)]
    assert set(sel.groupby("w_rad_s").size()) == {1, 3}
    td = pd.read_csv(out / "tables" / "time_domain.csv")
    assert len(td) == 22
    assert (td.steady_state == "periodic").all()
    mh = pd.read_csv(out / "tables" / "multi_harmonic.csv")
    assert sorted(mh.n_harmonics.unique()) == [1, 2, 4, 8, 16]
    assert mh.complete.all()
    tr = pd.read_csv(out / "tables" / "transmissibility.csv")
    assert set(tr.criterion) == {"energy", "harmonic_balance"}


def test_decision(run):
    _, man = run
    d = man["results"]["decision"]
    assert d["design_worse_everywhere"]
    for p in d["per_P"]:
        assert p["design_TR_1"] > p["linear_TR_1"]
    p2060 = next(p for p in d["per_P"] if p["P_N"] == 2060.0)
    assert p2060["design_TR_1"] == pytest.approx(0.923, abs=5e-4)
    assert p2060["linear_TR_1"] == pytest.approx(0.647, abs=5e-4)
    # issue 24: the (3, 1) peak is the true maximum, not the maximum over 7 frequencies
    p61 = next(p for p in d["per_P"] if p["P_N"] == 61665.72)
    assert (p2060["best_m"], p2060["best_n"]) == (3.0, 1.0)
    assert p2060["peak_best"] == pytest.approx(1.0134, abs=2e-4)
    assert p61["peak_best"] == pytest.approx(1.1318, abs=2e-4)
    # Fig. P4: the design transmits more than the linear suspension above 105 / 34.6 rad/s
    assert p2060["crossing_w"] == pytest.approx(105.0, rel=0.01)
    assert p61["crossing_w"] == pytest.approx(34.6, rel=0.01)


def test_headlines_are_maxima_over_every_shown_case(run):
    """Issue 24: HB 11.4 % / 4.3 % (overlay n = 0.8, r = 0.5); TR_pk/TR_1 and X_pp/X_1 over
    every run and attractor shown."""
    out, _ = run
    c = pd.read_csv(out / "claims.csv").set_index("id")
    assert c.loc["hb_error", "value"] == pytest.approx(0.114, abs=1e-3)
    assert "n = 0.8, r = 0.5" in c.loc["hb_error", "claim"]
    assert "4.3 %" in c.loc["hb_error", "claim"]
    # second review: the maximum includes M1.30 (2.83 / 1.123 = 2.52) and the period-4
    # attractor at 45 rad/s (TR_pk 3.89 P, TR_1 1.246 over its 4 periods: 3.12; an
    # independent DOP853 run gave 3.12), not only the runs with a linearized prediction (1.97)
    assert c.loc["peak_force", "value"] == pytest.approx(3.12, abs=0.01)
    assert "period-4 attractor at 45 rad/s" in c.loc["peak_force", "claim"]
    assert "1.52" in c.loc["peak_force", "claim"]
    att = pd.read_csv(out / "tables" / "mh_attractors.csv").set_index(["m", "w_rad_s"])
    assert att.loc[(3.0, 30.0), "TR_pk"] == pytest.approx(2.829, abs=2e-3)
    assert att.loc[(3.0, 30.0), "X_pp_m"] == pytest.approx(1.6829e-3, rel=2e-4)  # was 1.674
    assert att.loc[(3.0, 45.0), "TR_pk"] == pytest.approx(3.888, abs=2e-3)
    assert att.loc[(3.0, 45.0), "X_pp_m"] == pytest.approx(1.8783e-3, rel=2e-4)  # was 1.873
    mhc = pd.read_csv(out / "tables" / "td_mh_check.csv").set_index("case")
    assert mhc.loc["M1.30", "TR_pk"] == pytest.approx(2.829, abs=2e-3)
    assert mhc.loc["M1.45", "attractor"] == "period-4"  # not T-periodic: the same state
    assert c.loc["energy_error", "value"] < -0.40
    assert "45 cells are multivalued" in c.loc["trust", "claim"]
    assert "in 12 cells" in c.loc["trust", "claim"]
    # stability: the 30 and 45 rad/s symmetric solutions are unstable, attractors named
    att = pd.read_csv(out / "tables" / "mh_attractors.csv")
    m1 = att[att.m == 3.0].set_index("w_rad_s")
    assert not m1.loc[30.0, "stable"] and m1.loc[30.0, "attractor"] == "period-1 asymmetric"
    assert not m1.loc[45.0, "stable"] and m1.loc[45.0, "attractor"] == "period-4"
    mf = pd.read_csv(out / "tables" / "mh_folds.csv")
    low = mf[(mf.m == 3.0) & (mf.w_rad_s > 100)].groupby("n_harmonics").w_rad_s.min()
    for H in (2, 4, 8, 16):
        assert low[H] == pytest.approx(115.802, abs=2e-3)
    assert c.loc["answer_base", "verdict"] in ("better", "worse", "slightly better",
                                               "slightly worse", "depends on the preload")


def test_decision_claims_agree_with_the_ride_ranking(run):
    """Second review: the lever is not 'the coefficient, not the powers' when the ride
    ranking has the power-law designs at the lower coefficient at 2.7-2.9 x the linear a_w;
    the linear candidate's travel and ride-band resonance are given; a 0.014 % gap at
    600 rad/s (below harmonic balance's 0.21 % from the time domain) is a tie; window-edge
    peaks are flagged; the jump band is given with 16 harmonics in Hz."""
    out, _ = run
    c = pd.read_csv(out / "claims.csv").set_index("id")
    rk = pd.read_csv(out / "tables" / "ride_ranking.csv")
    low = rk[rk.gravity & (rk.c_n == rk.c_n.min())]
    lin = low[(low.m == 1) & (low.n == 1)].iloc[0]
    others = low[~((low.m == 1) & (low.n == 1))]
    assert others.a_w_m_s2.min() > 2.5 * lin.a_w_m_s2
    assert c.loc["lever", "verdict"] == "damper coefficient, with a linear spring"
    assert "The powers matter too" in c.loc["lever", "claim"]
    assert f"{lin.travel_max_m * 1e3:.3g} mm" in c.loc["lever", "claim"]  # 9.22 mm
    assert f"{lin.f_peak_Hz:.3g} Hz" in c.loc["lever", "claim"]  # 10.3 Hz
    assert c.loc["best_force", "verdict"] == "tie"
    h = pd.read_csv(out / "tables" / "ride_harmonic.csv")
    ends = h.groupby(["design", "gravity"]).w_rad_s.agg(["min", "max"])
    e = ends.loc[list(zip(rk.design, rk.gravity, strict=True))].to_numpy()
    at_edge = np.isclose(rk.w_peak_rad_s, e[:, 0]) | (rk.w_peak_rad_s > 0.99 * e[:, 1])
    assert (rk.peak_at_window_edge == at_edge).all() and at_edge.sum() >= 4
    assert "115.8-208.8 rad/s (18.4-33.2 Hz) with 16 harmonics" in c.loc["jumps", "claim"]
    bif = pd.read_csv(out / "tables" / "mh_bifurcations.csv")
    assert bif.n_harmonics.iloc[0] == bif.n_harmonics.max()  # the rows the page shows
