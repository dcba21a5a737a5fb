"""Order of work of ``bump_loads_and_sizing``: compute -> tables -> source comparison -> checks ->
figures -> results for the report."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from . import chain, checks, extensions, figures, loads, quarter_car, source
from . import damper as dmp
from .inputs import Inputs


def execute(inp: Inputs, out) -> None:
    cols = chain.build(inp)
    A, S, T = (cols[c].v for c in chain.COLUMNS)
    dp = inp.damper
    valve = dmp.valve_table(A["P_max"], A["C_d"], dp.n, dp.levels, dp.s_coef, dp.s_power,
                            dp.D0_anchor, dp.V0_anchor, dp.A_rod, dp.A_piston, dp.rho, dp.Cq)
    cases = quarter_car.run_cases(inp, {"as_source": A["C_d"], "corrected_chain": T["C_d"]})
    designs = extensions.spring_designs(inp, T["P_min"], T["P_max"])
    loo, boot, cf_sum = extensions.cf_uncertainty(inp, A["C_d"])
    sens = extensions.bump_sensitivity(inp)

    # -- tables
    out.table("design_chain", chain.chain_table(cols), show=80, caption=(
        "The design chain three ways. as_source: the formula variant, error included, that "
        "reproduces each printed number. textbook: each step done correctly with the upstream "
        "values as printed (2060 N, 206 kg, 180.3 kN; the strut step takes the as-source "
        "61 666.5 N that reproduces the printed 61 665.72 N), a local fix that isolates each "
        "error. corrected_chain: textbook "
        "throughout, end to end. Rows named 'verdict' carry the factor of safety; the verdict "
        "columns say safe / not safe against the required factor."))
    out.table("verdicts", chain.verdict_table(cols), show=True, caption=(
        "Verdicts of the three columns next to the source's claim, and whether they reverse."))
    out.table("spring_diameter_rule", chain.rule_rows(cols), show=False, caption=(
        "The recovered rule of the five spring diameters (whole 5-turn springs matching the "
        "cubic law's secant rate at five load levels), in each column, with the index and its "
        "Wahl validity."))
    vt = source.valve_rows(valve, out.printed, A["C_d"], dp.n)
    out.table("valve_table", vt, show=True, caption=(
        "Table 3.1 (and the velocities and forces of Table 3.3) regenerated row by row: the "
        "generator V_i = V_max (1 - i/10)^(1/n), s_i = 0.8 mm i^2 and D = sqrt(4 sqrt(K_v V)/pi) "
        "anchored at D_0; the mixed-unit reading of eq. (3.24); and textbook orifice sizing "
        f"(rho = {dp.rho:g} kg/m^3 assumed, C_q = {dp.Cq:g})."))
    out.table("cfd_fit", _cfd_table(inp, A["C_d"]), show=True, caption=(
        "Table 3.3's CFD points, the log-log fit A V^b (the source's C_f), the theory C_d V^n "
        "and the ratio of CFD to theory."))
    out.table("cf_leave_one_out", loo, show=True, caption=(
        "C_f with each CFD point left out: exponent free (as the source) and fixed at n."))
    out.table("cf_bootstrap", boot, show=False, caption=(
        f"Seeded bootstrap (seed {inp.cfd.seed}) of the five CFD points: C_f and b per resample "
        "(resamples with fewer than two distinct velocities are invalid)."))
    out.table("bump_sensitivity", sens, show=False, caption=(
        "Vertical bump force against speed and bump height: gradual bump textbook (raised "
        "cosine, m = 206.5 kg) and as source (206 r h (2v/r)^2 + 2060), and the sudden edge "
        "(rigid wheel, t_c fixed) textbook u(t_c)/t_c and as source (v - u)/t_c."))
    qt = quarter_car.peak_table(cases, S["beta"])
    out.table("quarter_car_bump", qt, show=True, caption=(
        "Quarter-car simulation (tyre data and unsprung mass assumed) over the three profiles: "
        "peak strut force (suspension force / cos beta), peak body acceleration and wheel "
        "lift-off, next to the chain's m a + W for the same profile and speed."))
    out.table("quarter_car_history", quarter_car.history_table(cases), show=False, caption=(
        "Time histories of the quarter-car cases (long form)."))
    out.table("spring_designs", designs, show=False, caption=(
        "Spring design search under the corrected load (every candidate, every check, "
        "feasible; the lightest feasible marked). Strengths assumed (not from the source)."))
    out.table("material_data", extensions.material_table(inp), show=True, caption=(
        "Material data: the source's values, with the x1000 slip corrected, next to realistic "
        "ranges (assumed, to be confirmed from a datasheet; not from the source)."))
    geo = figures.hub_path_table(inp)
    out.table("hub_path", geo, show=False, caption="Rigid-wheel hub path over the square edge.")
    out.table("bump_profiles", figures.profile_table(inp), show=False,
              caption="Gradual bump profiles: raised cosine and IRC circular hump.")

    # -- source comparison, checks, figures
    source.compare_all(out, inp, cols, valve)
    checks.run_checks(out, inp, cols, valve, designs)
    figures.draw_all(out, inp, cols, valve, cases, designs, boot, loo)

    # -- results for the report
    _results(out.results, inp, cols, valve, qt, designs, cf_sum, loo)


def _cfd_table(inp: Inputs, C_d: float) -> pd.DataFrame:
    cfd, n = inp.cfd, inp.damper.n
    fit = dmp.fit_loglog(cfd.V, cfd.F)
    theory = C_d * cfd.V**n
    fitted = fit.A * cfd.V**fit.b
    return pd.DataFrame({"velocity_m_s": cfd.V, "force_cfd_N": cfd.F, "fit_N": fitted,
                         "residual": cfd.F / fitted - 1, "theory_C_d_V_n_N": theory,
                         "cfd_over_theory": cfd.F / theory, "fit_A_N": fit.A, "fit_b": fit.b,
                         "fit_r2_log": fit.r2_log, "C_f": fit.A / C_d})


def _results(r: dict, inp: Inputs, cols, valve, qt, designs, cf_sum, loo) -> None:
    A, S, T = (cols[c].v for c in chain.COLUMNS)
    keys = ("W", "m", "u_c", "a_sudden", "F_sudden", "a_gradual", "F_v", "F_s", "P_max",
            "P_min", "delta", "k_sec", "k_tan", "delta_static", "P_c", "d_min", "P_cr_adopted",
            "fos_buckling", "stress_at_Pc", "d_yield", "fos_rod_yield", "C_static", "K_static",
            "tau_static", "S_s", "fos_static", "tau_m", "tau_a", "fos_fatigue", "C_d", "a_p",
            "t_travel", "t_stop", "D_valve0", "dp0", "C_f", "C_d_req", "C_rule_min",
            "slenderness", "lambda_c_low", "alpha", "K_W_formula", "beta")
    for name, col in (("src", A), ("tb", S), ("cc", T)):
        r[name] = {k: float(col[k]) for k in keys if k in col and np.isscalar(col[k])}
    r["tb"]["fos_static_printed_Ss"] = S["fos_static_printed_Ss"]
    r["tb"]["fos_fatigue_halving_only"] = S["fos_fatigue_halving_only"]
    r["tb"]["fos_fatigue_consistent_index"] = S["fos_fatigue_consistent_index"]
    r["beta_deg"] = math.degrees(S["beta"])
    r["ratio_design_load"] = A["P_max"] / T["F_s"]
    r["ratio_gradual"] = A["F_v"] / S["F_v"]
    r["ratio_strut"] = A["F_s"] / S["F_s"]
    r["D_rule_mm"] = [1e3 * x for x in A["rule"].D]
    r["C_rule"] = [float(x) for x in A["rule"].C]
    vt = chain.verdict_table(cols)
    r["reversals"] = [{"verdict": row.verdict, "claim": row.source_claim,
                       "as_source": row.as_source_verdict, "textbook": row.textbook_verdict,
                       "corrected": row.corrected_chain_verdict,
                       "reverses_corrected": bool(row.reverses_corrected),
                       "reverses_textbook": bool(row.reverses_textbook)}
                      for row in vt.itertuples()]
    r["n_reverse_corrected"] = int(vt["reverses_corrected"].sum())
    r["valve_max_dev_pct"] = float(100 * np.nanmax(np.abs(
        valve.D_generator[:10] / np.asarray([2.36, 2.29, 2.20, 2.11, 2.01, 1.90, 1.77, 1.60, 1.43,
                                             1.15])[: len(valve.D_generator)] * 1e3 - 1)))
    r["K_v"] = valve.K_v
    r["K_v_mixed"] = valve.K_v_mixed
    r["D_textbook_mm"] = [1e3 * valve.D_textbook[0], 1e3 * valve.D_textbook[-1]]
    r["dp_textbook_MPa"] = 1e-6 * valve.dp_textbook[0]
    r["jet_velocity_m_s"] = float(valve.jet_velocity[0])
    fit = dmp.fit_loglog(inp.cfd.V, inp.cfd.F)
    r["fit"] = {"A": fit.A, "b": fit.b, "r2": fit.r2_log,
                "C_f_geomean": dmp.fit_fixed_geomean(inp.cfd.V, inp.cfd.F, inp.damper.n)
                / A["C_d"]}
    r["cf_boot"] = cf_sum
    r["cf_loo"] = {"C_f_min": float(loo["C_f_free"].min()), "C_f_max": float(loo["C_f_free"].max()),
                   "b_min": float(loo["b_free"].min()), "b_max": float(loo["b_free"].max())}
    r["irc"] = extensions.circular_hump_summary(inp)
    rod = inp.rod
    r["rod_d_adopted_mm"] = 1e3 * rod.d_adopted
    r["rod_allowable_MPa"] = 1e-6 * rod.allowable
    r["cc_rod_stress_MPa"] = 1e-6 * T["P_max"] / (math.pi * rod.d_adopted**2 / 4)
    r["rod_d_min_C2046_mm"] = 1e3 * float(loads.euler_diameter(A["P_c"], 2.046, rod.E, rod.l_e))
    r["spring_C_corrected"] = inp.spring.C_corrected
    r["spring_d_mm"] = 1e3 * inp.spring.d
    r["spring_C_needed_600"] = _wire_for_allowable(inp, T["P_max"], 600e6)
    feas = designs[designs["feasible"]]
    r["n_candidates"] = len(designs)
    r["n_feasible"] = len(feas)
    best = designs[designs["lightest_feasible"]]
    r["best_spring"] = None if best.empty else {
        "d_mm": 1e3 * float(best["wire_diameter_m"].iloc[0]),
        "C": float(best["spring_index"].iloc[0]), "N": int(best["active_turns"].iloc[0]),
        "D_mm": 1e3 * float(best["mean_diameter_m"].iloc[0]),
        "rate_N_mm": 1e-3 * float(best["rate_N_m"].iloc[0]),
        "mass_kg": float(best["mass_kg"].iloc[0]),
        "static_fos": float(best["static_fos"].iloc[0]),
        "fatigue_fos": float(best["fatigue_fos"].iloc[0]),
        "free_length_mm": 1e3 * float(best["free_length_m"].iloc[0])}
    a = inp.assumed
    r["S_ut_MPa"], r["S_sy_MPa"], r["S_se_MPa"] = (1e-6 * a.S_ut, 1e-6 * a.ssy_ratio * a.S_ut,
                                                   1e-6 * a.sse_ratio * a.S_ut)
    qc = inp.quarter_car
    r["qc"] = {"m_u": qc.m_u, "k_t": qc.k_t, "c_t": qc.c_t, "dt": qc.dt,
               "rows": qt.to_dict(orient="records")}
    r["qc_max_ratio"] = float(qt["ratio_sim_to_chain"].max())
    r["qc_edge_max_strut_N"] = float(qt.loc[qt["profile"] == "square_edge",
                                            "peak_strut_force_N"].max())
    r["qc_all_lift_off"] = bool(qt["lift_off"].all())
    r["qc_peak_max_N"] = float(qt["peak_strut_force_N"].max())
    r["edge_rigid_kin_F"] = inp.vehicle.m_source * abs(float(loads.EdgeGeometry(
        inp.vehicle.r, inp.sudden.Y, inp.sudden.v).du_dt(inp.sudden.t_c))) + inp.vehicle.W_source
    e = loads.EdgeGeometry(inp.vehicle.r, inp.sudden.Y, inp.sudden.v)
    r["edge"] = {"x0": e.x0, "t_climb": e.t_climb, "u0": float(e.u(0.0)),
                 "du_dt_tc": float(e.du_dt(inp.sudden.t_c)),
                 "t_at_source_u": e.time_of_speed(inp.sudden.u_source)}


def _wire_for_allowable(inp: Inputs, P: float, allowable: float) -> float:
    """Wire diameter (mm) at the corrected index with K_W 8 P C/(pi d^2) = allowable."""
    from .springs import wahl_factor

    C = inp.spring.C_corrected
    return 1e3 * math.sqrt(float(wahl_factor(C)) * 8 * P * C / (math.pi * allowable))
