"""tuned_mass_dampers pipeline: the study's order of work (it only wires the modules)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from vibreport.numerics import tmd
from vibreport.progress import announce


from . import (
    chain,
    checks,
    claims,
    figures,
    gap,
    linear_charts,
    paired,
    robustness,
    simulation,
    source,
    verdicts,
)
from .inputs import Inputs, case_levels, estimate_cost

#: measured speed of the compiled kernel on one core (2.7e8 sample-steps in about 30 s)
SAMPLE_STEPS_PER_S = 1.0e7

#: units of the Section 4 chain's quantities (the rest: -)
S4_UNITS = {"M_total_kg": "kg", "M_kg": "kg", "M_from_mode_exponent_kg": "kg",
            "a_hat_mg": "milli-g", "a_hat_exact_zeta1_mg": "milli-g", "sigma_1_m": "m",
            "sigma_R_m": "m", "C": "N/(m/s)^2", "Fr_N": "N", "k_required_N_m": "N/m",
            "tmd_frequency_Hz": "Hz", "m_water_kg": "kg", "A_o_m2": "m^2", "A_R_m2": "m^2",
            "k_utube_N_m": "N/m", "f_utube_Hz": "Hz", "H_tuned_m": "m", "a_2sigma_m": "m",
            "sigma_R_1000yr_m": "m", "xr_hat_1000yr_m": "m", "rise_m": "m",
            "tube_stroke_m": "m", "v_max_m_s": "m/s", "p_max_kPa": "kPa",
            "orifice_dp_kPa": "kPa"}


def finite_or_na(df: pd.DataFrame) -> pd.DataFrame:
    """The table as written: a number that is undefined (NaN, infinite) reads ``-``
    (not a NaN marker of CSV readers)."""
    df = df.copy()
    for c in df.columns:
        if pd.api.types.is_float_dtype(df[c]):
            bad = ~np.isfinite(df[c].to_numpy())
            if bad.any():
                df[c] = df[c].astype(object)
                df.loc[bad, c] = "-"
    return df


def _kv_table(d: dict, units: dict) -> pd.DataFrame:
    return pd.DataFrame({"quantity": list(d), "value": [float(v) for v in d.values()],
                         "unit": [units.get(k, "-") for k in d]})


def execute(inp: Inputs, out) -> None:
    """Linear charts, linearisation, Section 3 and 4 chains, Monte Carlo, claims, checks."""
    norm = inp.constants.zeta2_normalisation
    lc = inp.linear_charts
    basis = str(inp.simulation.calibration)

    # -- compute
    chart2 = linear_charts.fig2_chart(lc.fig2, norm)
    f3 = linear_charts.fig3_data(lc.fig3, norm)
    check2, check3 = linear_charts.check_value_tables()
    optimum, variants = linear_charts.optimum_tables(lc.optimum_mu_values, norm)
    s3 = chain.section3_chain(inp)
    lin, lin_table, locks = chain.linearised_curves(inp)
    s4 = chain.section4_with_utube(inp)
    cost = sum(estimate_cost(inp).values())
    announce("tuned_mass_dampers Monte Carlo", cost / SAMPLE_STEPS_PER_S,
             key="tuned_mass_dampers.simulation.n_samples")
    mc = simulation.monte_carlo(inp, lin, shards=getattr(out, "shards", None))
    penalty = paired.penalty_table(mc.points)
    decomp = gap.decomposition(mc.runs["fig4"], float(inp.example_v2_250t.aref_design_mg), lin)
    robust = robustness.simulate_variants(inp, mc.runs["fig6"], s4["f_utube_Hz"])
    claims_df, claim_values = claims.build_claims(inp, mc.table, lin, mc.scan_df, mc.points,
                                                  case_levels(inp, "fig4"), decomp)

    # -- tables
    c2 = lc.fig2
    out.table("fig2_chart", chart2, caption=(
        f"Fig. 2 data: added damping zeta_e and rms ratio R = sigma_r/sigma_1 of a linear TMD "
        f"against f, mu = {c2.mu:g}, zeta1 = {c2.zeta1:g} (zeta2 {norm}-normalised)."),
        show=False)
    out.table("fig3_chart", f3.chart, caption=(
        f"Fig. 3 data: zeta_e and R against zeta2 ({norm} normalisation) at f = 1/(1+mu)."),
        show=False)
    out.table("fig3_maxima", f3.maxima, caption=(
        "Fig. 3 maxima: at f = 1/(1+mu) the best zeta2 gives zeta_e = sqrt(mu)/4 exactly; the "
        "source's rule point zeta2 = sqrt(mu)/2 and its exact zeta_e, R."))
    out.table("fig2_check_values", check2, caption=(
        "Fig. 2 check values (mu = 0.02, zeta1 = 0, primary normalisation) on a fixed check grid."),
        show=False)
    out.table("fig3_check_values", check3, caption=(
        "Fig. 3 check values at f = 1/(1+mu) (primary normalisation) on a fixed check grid."),
        show=False)
    out.table("linear_optimum", optimum, caption=(
        f"Exact H2 optimum (numerical maximisation of zeta_e, zeta1 = 0) against the source's "
        f"rule f = 1/(1+mu), zeta2 = sqrt(mu)/2 (zeta2 columns {norm}-normalised; zeta_e_rule, "
        f"R_rule are the exact values at the rule point)."))
    out.table("linear_optimum_variants", variants, caption=(
        "Designs compared: numerical H2 optimum, Warburton/Asami closed form, the source's rule "
        "point and rule formulas, Den Hartog's harmonic optimum (under random load)."), show=False)
    s3_units = {k: ("m" if k.endswith("_m") else "milli-g" if k.endswith("_mg") else
                    "kg" if k.endswith("_kg") else "rad/s" if k.endswith("_rad_s") else "-")
                for k in s3}
    s3_units.update({"C_chain": "N/(m/s)^2", "C_printed_sigma_r": "N/(m/s)^2"})
    out.table("section3_chain", _kv_table(s3, s3_units), caption=(
        "Section 3 chain (250 t V^2 TMD, 0.16 Hz): design point, reduction, peak motions and "
        "the V^2 coefficient C from the recomputed and from the printed sigma_r. "
        "response_ratio = a_hat/a_ref, reduction = 1 - a_hat/a_ref (as in every table)."))
    out.table("linearised", finite_or_na(lin_table), caption=(
        "Linearised predictions (Rayleigh-energy equivalent zeta2, exact linear theory with "
        "zeta1 = 0 in zeta_e as in the source): peak acceleration a_hat and peak TMD motion "
        "x_hat_r = g_p sigma_r. state = 'no slip': the friction TMD is locked (a_hat = a_ref)."),
        show=False)
    sens = chain.design_sensitivity(inp)
    out.table("design_sensitivity", sens, caption=(
        "Section 4 design at the 10-year level (linear theory, zeta_e exact with zeta1): the "
        "peak pseudo-acceleration a_hat when the building frequency is 5 % off the design "
        "value (TMD unchanged) and when the building damping zeta1 is half or twice the "
        "assumed 1 % (same wind; a_hat_no_tmd_mg: the peak without TMD)."))
    out.table("section4_chain", _kv_table(s4, S4_UNITS), caption=(
        "Section 4 chain and U-tube summary (0.20 Hz building): design point, C, F_r, the "
        "U-tube's m, C_L, k, air share, tuned air column H_t, 1000-year motions and pressures. "
        "response_ratio = a_hat/a_ref, reduction = 1 - a_hat/a_ref (as in every table)."))
    out.table("monte_carlo", mc.table, caption=(
        "Monte Carlo of Figs 4 and 6: peak primary acceleration (pseudo-acceleration "
        "Omega_O^2 x1) and peak TMD relative motion; method sample_max = means of 30-min sample "
        "maxima with a_ref the mean peak without TMD; gaussian = g_p sigma with the force PSD "
        "calibrated on the exact no-TMD variance. *_ci_* = 95 % confidence half-widths."),
        show=False)
    out.table("monte_carlo_details", finite_or_na(mc.details), caption=(
        "Monte Carlo details: rms over samples of the per-sample sigma of x1 and x_r, the "
        f"spread of {inp.simulation.batch_size}-sample batch means, and the mean 30-min peak "
        "factors max|x|/sigma."),
        show=False)
    out.table("optimisation_scans", mc.scan_df, caption=(
        "Simulated optimisation scans of C (V^2) and F_r (friction) at one level, with the "
        "linearised prediction at the same parameter."), show=False)
    out.table("dt_halving", pd.DataFrame(mc.halving), caption=(
        "Time-step halving (same continuous forces): nonlinear Fig. 6 dampers at the 1000-year "
        "level, dt = T_O/dt_per_period and half of it."), show=False)
    out.table("linearised_vs_simulated", mc.side_by_side, caption=(
        "Linearised predictions against the simulation at every level: peak "
        "acceleration and TMD motion, sample-max (S) and Gaussian (G) basis with 95 % "
        "half-widths."), show=60)
    out.table("paper_claims", finite_or_na(claims_df), caption=(
        "The source's claims about Figs 4 and 6 against the simulation (S = sample-max basis, "
        "G = Gaussian basis; ci = 95 % half-width: paired on common random numbers for two "
        "dampers on the same forces, else by the delta method with independent terms)."),
        show=False)
    out.table("v2_penalty", finite_or_na(penalty), caption=(
        "V^2 against the optimised linear TMD at every simulated level: excess = "
        "a_peak(V2)/a_peak(linear) - 1 with its 95 % half-width paired on the common random "
        "numbers (ci_paired) and, for comparison, treating the two means as independent "
        "(ci_independent); verdict 'higher'/'lower' where the paired interval excludes 0."),
        show=False)
    if len(decomp):
        out.table("claim_iii_decomposition", finite_or_na(decomp), caption=(
            "Claim (iii) on the sample-max basis at the Section 3 design level: the gap "
            "a_lin/a_sim - 1 as the product of (1 + from_zeta1_0) (zeta1 = 0 in zeta_e), "
            "(1 + from_rms) (exact linearised against simulated rms ratio), "
            "(1 + from_peak_factor) (bare-building peak factor over the TMD response's) and "
            "(1 + residual)."))
    if len(robust):
        out.table("robustness", finite_or_na(robust), caption=(
            "The Section 4 V^2 design at the 10-year level on the headline's basis "
            "(simulated, 95 % half-width) beside linear theory: building frequency off the "
            "design value with the TMD unchanged, and the U-tube with its printed geometry's "
            "frequency. change: against the design as tuned, with a paired 95 % half-width "
            "(every variant draws its forces from the headline's seed)."))

    # -- source, checks, figures
    source.compare_all(out, inp=inp, s3=s3, s4=s4, claim_values=claim_values)
    checks.run_checks(out, inp=inp, locks=locks, s4=s4, runs=mc.runs, halving=mc.halving)
    figures.draw_all(out, inp=inp, chart2=chart2, f_opt2=tmd.h2_optimum(c2.mu).f, fig3_data=f3,
                     table=mc.table, lin_df=mc.lin_df, scan_df=mc.scan_df)

    # -- scalar results
    r = out.results
    f_r, z_r = tmd.rule_design(0.02)
    r.update({"h2_opt_mu002": tmd.h2_optimum(0.02).__dict__,
              "rule_point_mu002": tmd.tmd_performance(0.02, f_r, z_r).__dict__,
              "den_hartog_mu001": tmd.den_hartog(0.01).__dict__})
    r["s3"] = s3
    for lk in locks:
        r[f"friction_lock_mg_{lk.case}"] = lk.a_lock_mg
    r["s4"] = s4
    r["design_sensitivity"] = sens.to_dict(orient="records")
    points = mc.points
    r["mc_sample_steps"] = int(sum(run.sample_steps for run in mc.runs.values()))
    r["mc_basis"] = basis
    r["mc_n_samples"] = int(inp.simulation.n_samples)
    r["force_band_hi"] = float(inp.simulation.force_band_over_OmegaO[1])
    r["mc"] = {
        f"{p.case}_{p.damper}_{p.aref_mg:g}_{p.calibration}": {
            "a": p.a_peak_mg, "a_ci": p.a_peak_ci_mg, "xr": p.xr_peak_m, "xr_ci": p.xr_peak_ci_m,
            "pf1": p.peak_factor_x1, "pfr": p.peak_factor_xr} for p in points}
    r["lin"] = {f"{k[0]}_{k[1]}_{k[2]:g}": {"a": v.a_hat_mg, "xr": v.xr_hat_m,
                                            "slip": v.slipping}
                for k, v in lin.items()}
    r["dt_halving_max_rel"] = float(max(
        abs(g.sort_values("dt_s")[q].iloc[0] / g.sort_values("dt_s")[q].iloc[1] - 1)
        for _, g in pd.DataFrame(mc.halving).groupby(["damper", "calibration"])
        for q in ("a_peak_mg", "xr_peak_m")))
    r["claims_values"] = claim_values
    e3, e4 = inp.example_v2_250t, inp.building_utube
    r["sys"] = {"e3_m_kg": e3.m_kg, "e3_fO_Hz": e3.fO_Hz, "e3_aref_design_mg": e3.aref_design_mg,
                "e4_fO_Hz": e4.fO_Hz, "e4_height_m": e4.height_m,
                "e4_L_over_Le": e4.utube.L_over_Le, "e4_K_a_Pa": e4.utube.K_a_Pa,
                "e4_mode_exponent": e4.mode_exponent,
                "scan4_aref_mg": inp.simulation.optimisation_scans["fig4_C"].aref_mg,
                "record_s": inp.simulation.record_s}
    r["printed"] = verdicts.printed_values()
    r["mc_basis_words"] = verdicts.BASIS[basis]
    r["has_robustness"] = bool(len(robust))
    r["paper_claim_ids"] = [f"paper_{c}" for c in claims_df["id"]]
    verdicts.emit(out, inp=inp, chart2=chart2, s3=s3, s4=s4, mc=mc, lin=lin, sens=sens, penalty=penalty,
                  decomp=decomp, robust=robust, paper=claims_df)
