"""bump_loads_and_sizing: the default run (one per session): contract tables, the chain's key
numbers against the spec, the statuses of the printed values, verdicts and determinism."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest
import yaml

from vibreport.studies import bump_loads_and_sizing

ID = "bump_loads_and_sizing"

CONTRACTS = {
    "design_chain": ["step", "quantity", "unit", "as_source", "textbook", "corrected_chain"],
    "bump_sensitivity": ["speed_m_s", "bump_height_m", "force_N", "method"],
    "quarter_car_bump": ["profile", "speed_m_s", "bump_height_m", "peak_strut_force_N",
                         "peak_body_acc_m_s2", "lift_off"],
    "spring_designs": ["wire_diameter_m", "spring_index", "active_turns"],
    "valve_table": ["i"],
    "cfd_fit": ["velocity_m_s"],
    "recommended_design": ["item", "unit", "source_design", "recommended_design", "note"],
    "design_checks": ["case", "profile", "speed_m_s", "check", "value", "limit", "unit", "margin",
                      "passed"],
}


@pytest.fixture(scope="module")
def out(default_results):
    return default_results(ID)


@pytest.fixture(scope="module")
def chain(out):
    df = pd.read_csv(out / "tables" / "design_chain.csv")
    return df.set_index(["step", "quantity"])


def test_table_contracts(out):
    for name, cols in CONTRACTS.items():
        df = pd.read_csv(out / "tables" / f"{name}.csv")
        assert list(df.columns[: len(cols)]) == cols, name
    designs = pd.read_csv(out / "tables" / "spring_designs.csv")
    assert "feasible" in designs.columns and designs["lightest_feasible"].sum() == 1
    hist = pd.read_csv(out / "tables" / "quarter_car_history.csv")
    assert {"profile", "speed_m_s", "damper", "t_s", "suspension_force_N"} <= set(hist.columns)
    sens = pd.read_csv(out / "tables" / "bump_sensitivity.csv")
    assert set(sens["method"]) == {"gradual_textbook", "gradual_as_source", "edge_textbook",
                                   "edge_as_source"}


def test_chain_three_ways(chain):
    def row(step, qty):
        return chain.loc[(step, qty)]

    F_s = row("strut", "force along the strut")
    assert F_s["as_source"] == pytest.approx(180300.7, abs=1)  # printed F_v 61 665.72 -> 180 298.5
    assert F_s["textbook"] == pytest.approx(65406, rel=3e-5)
    assert F_s["corrected_chain"] == pytest.approx(7083, abs=1)
    F_v = row("gradual bump", "vertical bump force m a + W")
    assert F_v["as_source"] == pytest.approx(61665.72, rel=2e-5)
    assert F_v["textbook"] == pytest.approx(6701.0, abs=0.1)
    assert F_v["corrected_chain"] == pytest.approx(6678, abs=1)
    W = row("static load", "static rear-wheel load W")
    assert (W["as_source"], W["textbook"]) == (2060, pytest.approx(2025.765))
    fs = row("spring static", "verdict: static factor of safety S_s/tau")
    assert fs["as_source"] == pytest.approx(2.341, abs=1e-3)
    assert fs["textbook"] == pytest.approx(0.0297, abs=1e-4)
    assert fs["corrected_chain"] == pytest.approx(0.944, abs=1e-3)
    ff = row("spring fatigue", "verdict: fatigue factor of safety f_s")
    assert ff["as_source"] == pytest.approx(7.231, abs=1e-3)
    assert ff["textbook"] == pytest.approx(0.00605, abs=1e-5)
    assert row("rod", "Euler minimum diameter")["as_source"] == pytest.approx(10.1986, abs=1e-4)
    assert row("rod", "Euler minimum diameter")["corrected_chain"] == pytest.approx(4.54, abs=0.01)
    assert row("rod", "direct stress at P_c in the Euler-sized rod")["textbook"] == \
        pytest.approx(3311, abs=1)
    assert row("damper", "damping coefficient C_d = F_max/V_max^n")["corrected_chain"] == \
        pytest.approx(4068, abs=1)
    assert row("damper", "coefficient C_f (CFD/theory)")["as_source"] == pytest.approx(0.764227,
                                                                                      abs=1e-6)
    assert row("spring law", "k3 of F = k3 delta^3")["as_source"] == pytest.approx(1000)


def test_verdicts_reverse(out):
    vt = pd.read_csv(out / "tables" / "verdicts.csv").set_index("verdict")
    assert vt.loc["spring_static", "as_source_verdict"].startswith("safe")
    assert vt.loc["spring_static", "corrected_chain_verdict"].startswith("not safe")
    assert vt.loc["spring_fatigue", "as_source_verdict"].startswith("safe")
    assert vt.loc["spring_fatigue", "corrected_chain_verdict"].startswith("not safe")
    assert set(vt.index[vt["reverses_corrected"]]) == {"spring_static", "spring_fatigue"}
    assert vt.loc["rod_buckling", "corrected_chain_verdict"].startswith("safe")


def test_printed_values_and_kinds(out):
    printed = yaml.safe_load((Path(bump_loads_and_sizing.__file__).parent / "printed.yaml").read_text())
    kinds = {e["id"]: e["kind"] for e in printed}
    assert set(kinds.values()) <= {"printed", "statement", "code", "reconstructed", "input"}
    assert kinds["claim.worst_case"] == "input"  # it echoes the case-1 speed
    assert sum(k == "printed" for k in kinds.values()) >= 48
    cmp = pd.read_csv(out / "source_comparison.csv", keep_default_na=False)
    base = cmp["id"].str.replace(r"\[.*\]$", "", regex=True)
    assert set(base) == set(kinds)
    status = dict(zip(cmp["id"], cmp["status"], strict=True))
    for pid in ("s4.02_W", "s4.03_m", "s4.06_a_sudden", "s4.10_alpha", "s4.11_a_gradual", "s4.16_F_strut",
                "s4.18_k", "s4.27_K_max", "s4.28_tau_static", "s4.29_FoS_static", "s4.35_fs"):
        assert status[pid] == "source_error", pid
    for pid in ("s4.04_D_wheel", "s4.09_omega", "s4.19_P_c", "s4.21_D1", "s4.25_D5",
                "s4.36_C_d", "s4.39_a_p", "s4.46_F_cfd", "s4.47_C_f", "s4.48_C_d_req"):
        assert status[pid] == "reproduced", pid
    for pid in ("s4.20_d_rod", "s4.37_load_383", "s4.38_A_rod", "s4.41_t"):
        assert status[pid] == "not_reproducible", pid
    assert status["s4.05_u"] == "close"
    # issue 21: one rule for the same slip; statements read as the source wrote them
    assert status["s4.03_m"] == "source_error"
    assert status["claim.laminar"] == "reproduced"
    assert status["claim.worst_case"] == "reproduced"
    se = cmp[cmp["status"] == "source_error"]
    assert se["note"].str.contains("extbook|Reverses|corrected").all()


def test_results_and_timing_free_manifest(out):
    m = json.loads((out / "manifest.json").read_text())
    r = m["results"]
    assert r["ratio_design_load"] == pytest.approx(25.45, abs=0.01)
    assert r["design"] is not None
    assert r["n_reverse_corrected"] == 2
    # issue 21: the design load is the envelope of the design's simulated cases
    qt = pd.read_csv(out / "tables" / "quarter_car_bump.csv")
    src = qt[qt["spring"] == "source_cubic"]
    assert src["peak_strut_force_N"].max() < 0.25 * 180300  # far below the printed load
    des = qt[qt["spring"] == "design_linear"]
    ch = pd.read_csv(out / "tables" / "design_checks.csv")
    travel = ch[ch["check"].str.startswith("strut travel")].set_index("case")["passed"]
    from vibreport.studies.bump_loads_and_sizing.design import case_label

    survived = des[[travel[case_label(p, v)]
                    for p, v in zip(des["profile"], des["speed_m_s"], strict=True)]]
    assert r["design"]["F_design_N"] == pytest.approx(survived["peak_strut_force_N"].max(),
                                                      rel=1e-9)
    ok = ch[ch["case"].isin(travel[travel].index)]
    assert ok[~ok["check"].str.startswith("top-out")]["passed"].all()  # sized to the envelope
    # the claims name the design and the bumps it does not survive
    cl = {c["id"]: c for c in m["claims"]}
    failed = ch[~ch["passed"] & ~ch["check"].str.startswith("top-out")]  # information only
    if failed.empty:
        assert cl["design"]["verdict"] == "survives every simulated bump"
    else:
        for case in set(failed["case"]):
            assert case in cl["design"]["verdict"]
    assert "Johnson" in cl["rod_column"]["claim"]
    assert cl["circular_crest"]["value"] == pytest.approx(169.1, abs=0.5)
    assert cl["spring_static_index"]["verdict"] == "safe for C <= 5"
    assert cl["lift_off"]["verdict"] == "physics"
    names = {f["name"] for f in m["figures"]}
    assert {"hub_trajectory", "hub_velocity", "bump_profile", "valve_diameter", "cfd_vs_theory",
            "bump_force_heatmaps", "quarter_car_strut_force"} <= names


@pytest.mark.slow
def test_changed_inputs_run_and_mark_not_applicable(default_config, tmp_path):
    """Other sizes and inputs: every check still passes, dependent printed rows not_applicable."""
    import copy

    from vibreport.study import run_study

    cfg = copy.deepcopy(default_config[ID])
    cfg["damper"]["levels"] = 12
    cfg["spring"]["load_steps"] = 7
    cfg["sudden_bump"]["speed_m_s"] = 10.0
    cfg["gradual_bump"]["source_theta_rad"] = 2.0
    cfg["quarter_car"]["speeds_m_s"] = [8.0]
    cfg["quarter_car"]["dampers"] = ["corrected_chain"]
    cfg["sensitivity"]["speeds_m_s"] = [5.0, 10.0]
    out = tmp_path / ID
    run_study(ID, cfg, out)
    checks = pd.read_csv(out / "checks.csv")
    assert checks["passed"].all()
    cmp = pd.read_csv(out / "source_comparison.csv", keep_default_na=False).set_index("id")
    for pid in ("s4.16_F_strut", "s4.21_D1", "s4.42_t31_V[0]", "s4.47_C_f", "s4.05_u"):
        assert cmp.loc[pid, "status"] == "not_applicable", pid
    assert cmp.loc["s4.04_D_wheel", "status"] == "reproduced"
    valve = pd.read_csv(out / "tables" / "valve_table.csv")
    assert len(valve) == 12
