"""Every study, run with the default config: contract files, all checks pass, determinism.

Each row of a study's checks.csv is asserted here (every check must pass); the
study's own tests assert the underlying functions against the spec's numbers.
"""

from __future__ import annotations

import hashlib
import json

import pandas as pd
import pytest

from vibreport.studies import available_studies
from vibreport.study import CHECK_COLUMNS, COMPARISON_COLUMNS, STATUSES, run_study

#: column contracts of tables named in the issues
TABLE_CONTRACTS = {
    ("central_difference", "response"): ["case", "method", "t_s", "dof", "x_m"],
    ("central_difference", "stability"): ["case", "dt_s", "dt_over_dt_crit", "growth_factor",
                                          "stable"],
    ("central_difference", "convergence"): ["method", "dt_s", "max_abs_error_m"],
    ("tuned_mass_dampers", "linear_optimum"): ["mu", "f_opt", "zeta2_opt", "zeta_e_opt", "R_opt",
                                               "f_rule", "zeta2_rule", "zeta_e_rule", "R_rule"],
    ("tuned_mass_dampers", "monte_carlo"): ["case", "damper", "aref_mg", "a_peak_mg",
                                            "a_peak_ci_mg", "xr_peak_m", "xr_peak_ci_m",
                                            "n_samples", "method"],
    ("nonlinear_transmissibility", "transmissibility"): ["criterion", "damper", "m", "n", "X_m",
                                                         "w_rad_s", "r", "TR", "phase_rad"],
    ("nonlinear_transmissibility", "forced_response"): ["criterion", "damper", "m", "n", "P_N",
                                                        "w_rad_s", "X_m", "stable"],
    ("nonlinear_transmissibility", "time_domain"): ["case", "m", "n", "damper", "P_N", "w_rad_s",
                                                    "branch", "X_pp_m", "X_1_m", "TR_1", "TR_pk",
                                                    "X_hb_m", "X_energy_m"],
    ("nonlinear_transmissibility", "multi_harmonic"): ["n_harmonics", "m", "n", "damper", "P_N",
                                                       "w_rad_s", "X_pp_m", "X_1_m", "stable"],
    ("feeder_bowl", "configurations"): ["n_thick", "n_thin", "k_total_N_m", "omega_n_rad_s",
                                        "freq_ratio", "theta_rad", "within_limit", "margin",
                                        "stress_MPa"],
}


@pytest.fixture(scope="module", params=available_studies())
def result(request, default_results):
    study = request.param
    out = default_results(study)
    return study, out, json.loads((out / "manifest.json").read_text())


def test_contract_files(result):
    study, out, manifest = result
    comparison = pd.read_csv(out / "source_comparison.csv", keep_default_na=False)
    assert list(comparison.columns) == COMPARISON_COLUMNS
    assert len(comparison) > 0
    assert set(comparison["status"]) <= set(STATUSES)
    assert "not_applicable" not in set(comparison["status"])  # default inputs
    assert list(pd.read_csv(out / "checks.csv").columns) == CHECK_COLUMNS
    for fig in manifest["figures"]:
        assert (out / fig["svg"]).stat().st_size > 1000
        assert (out / fig["png"]).stat().st_size > 1000
        assert fig["data"], f"figure {fig['name']} names no data table"
    for (s, name), columns in TABLE_CONTRACTS.items():
        if s == study:
            df = pd.read_csv(out / "tables" / f"{name}.csv")
            assert list(df.columns[: len(columns)]) == columns


def test_every_check_passes(result):
    study, out, _ = result
    checks = pd.read_csv(out / "checks.csv")
    assert len(checks) >= 3
    failed = checks.loc[~checks["passed"].astype(bool), ["id", "expected", "computed"]]
    assert failed.empty, f"{study}: failed checks\n{failed.to_string()}"


def test_non_reproduced_rows_have_notes(result):
    _, out, _ = result
    comparison = pd.read_csv(out / "source_comparison.csv", keep_default_na=False)
    other = comparison[comparison["status"] != "reproduced"]
    assert (other["note"].str.len() > 0).all()


def test_inputs_carry_origin_and_unit(result):
    _, _, manifest = result
    for i in manifest["inputs"]:
        assert i["origin"] in ("source", "inferred", "assumed")
        assert i["unit"]
        assert not i["changed"]


@pytest.mark.slow
def test_rerun_is_byte_identical(result, default_config, tmp_path):
    study, out, _ = result
    again = tmp_path / study
    run_study(study, default_config[study], again)

    def digest(root):
        return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
                for p in sorted(root.rglob("*"))
                if p.is_file() and p.suffix in {".csv", ".svg", ".json"}}

    assert digest(out) == digest(again)
    assert json.loads((again / "manifest.json").read_text())["study"] == study
