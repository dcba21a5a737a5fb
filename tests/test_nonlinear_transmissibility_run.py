"""nonlinear_transmissibility: the default run (statuses of S1-S25, tables, decision)."""

from __future__ import annotations

import json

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
    expected = {"S4": "source_error", "S10": "source_error", "S20": "source_error",
                "S24": "source_error", "S13": "not_reproducible", "S1": "reproduced",
                "S11": "reproduced", "S25": "reproduced"}
    for sid, st in expected.items():
        assert sc.loc[sid, "status"] == st, sid
    for sid in ("S12", "S14", "S15", "S16", "S17", "S18", "S21"):
        assert sc.loc[sid, "status"] == "not_reproducible"
        assert float(sc.loc[sid, "computed_value"]) == 0.5  # holds in one of two conditions
        assert sc.loc[sid, "note"].startswith("holds in part")
    for sid in ("S2", "S5", "S19", "S22", "S23"):
        assert sc.loc[sid, "status"] == "reproduced"
        assert sc.loc[sid, "note"].startswith("holds qualitatively")
    for sid in ("S4", "S10", "S20", "S24"):
        assert sc.loc[sid, "note"].startswith("Source error: ")
    assert set(sc.kind) == {"printed", "statement"}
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
