"""Tables and report scalars assembled from the computed pieces of ``bump_loads_and_sizing``
(the CFD fit table and the ``out.results`` dict the template reads)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from . import chain, extensions, loads
from . import damper as dmp
from .inputs import Inputs


def cfd_table(inp: Inputs, C_d: float) -> pd.DataFrame:
    cfd, n = inp.cfd, inp.damper.n
    fit = dmp.fit_loglog(cfd.V, cfd.F)
    theory = C_d * cfd.V**n
    fitted = fit.A * cfd.V**fit.b
    return pd.DataFrame({"velocity_m_s": cfd.V, "force_cfd_N": cfd.F, "fit_N": fitted,
                         "residual": cfd.F / fitted - 1, "theory_C_d_V_n_N": theory,
                         "cfd_over_theory": cfd.F / theory, "fit_A_N": fit.A, "fit_b": fit.b,
                         "fit_r2_log": fit.r2_log, "C_f": fit.A / C_d})


def results(r: dict, inp: Inputs, cols, valve, qt, designs, cf_sum, loo) -> None:
    A, S, T = (cols[c].v for c in chain.COLUMNS)
    keys = ("W", "m", "u_c", "a_sudden", "F_sudden", "a_gradual", "F_v", "F_s", "P_max",
            "P_min", "delta", "k_sec", "k_tan", "delta_static", "P_c", "d_min", "P_cr_adopted",
            "fos_buckling", "stress_at_Pc", "d_yield", "fos_rod_yield", "C_static", "K_static",
            "tau_static", "S_s", "fos_static", "tau_m", "tau_a", "fos_fatigue", "C_d", "a_p",
            "t_travel", "t_stop", "D_valve0", "dp0", "dp_piston", "d_piston_limit", "C_f", "C_d_req", "C_rule_min",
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
    d = inp.spring.d
    r["series_C_range"] = [float(np.nanmin(A["series_D"]) / d), float(np.nanmax(A["series_D"]) / d)]
    r["series_C_range_cc"] = [float(np.nanmin(T["series_D"]) / d),
                              float(np.nanmax(T["series_D"]) / d)]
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
    nu = inp.assumed.oil_viscosity
    r["reynolds_range"] = [float(np.min(valve.jet_velocity * valve.D_textbook) / nu[1]),
                           float(np.max(valve.jet_velocity * valve.D_textbook) / nu[0])]
    r["p_limit_MPa"] = 1e-6 * inp.damper.p_limit
    r["d_piston_mm"] = 2e3 * inp.damper.r_piston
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
    r["spring_C_needed_600"] = wire_for_allowable(inp, T["P_max"], 600e6)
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
    smooth = qt[qt["profile"] != "square_edge"]
    rec = smooth[smooth["spring"] == "recommended_linear"]
    src = smooth[smooth["spring"] == "source_cubic"]
    r["qc_recommended"] = None if rec.empty else {
        "max_strut_N": float(rec["peak_strut_force_N"].max()),
        "max_body_acc": float(rec["peak_body_acc_m_s2"].max()),
        "src_max_strut_N": float(src["peak_strut_force_N"].max()),
        "src_max_body_acc": float(src["peak_body_acc_m_s2"].max()),
        "lift_off_all": bool(rec["lift_off"].all()),
        "static_sag_mm": 1e3 * (T["m"] - qc.m_u) * inp.vehicle.g / float(
            designs.loc[designs["lightest_feasible"], "rate_N_m"].iloc[0])}
    r["qc_peak_max_N"] = float(qt["peak_strut_force_N"].max())
    r["edge_rigid_kin_F"] = inp.vehicle.m_source * abs(float(loads.EdgeGeometry(
        inp.vehicle.r, inp.sudden.Y, inp.sudden.v).du_dt(inp.sudden.t_c))) + inp.vehicle.W_source
    e = loads.EdgeGeometry(inp.vehicle.r, inp.sudden.Y, inp.sudden.v)
    r["edge"] = {"x0": e.x0, "t_climb": e.t_climb, "u0": float(e.u(0.0)),
                 "du_dt_tc": float(e.du_dt(inp.sudden.t_c)),
                 "t_at_source_u": e.time_of_speed(inp.sudden.u_source)}


def wire_for_allowable(inp: Inputs, P: float, allowable: float) -> float:
    """Wire diameter (mm) at the corrected index with K_W 8 P C/(pi d^2) = allowable."""
    from .springs import wahl_factor

    C = inp.spring.C_corrected
    return 1e3 * math.sqrt(float(wahl_factor(C)) * 8 * P * C / (math.pi * allowable))


def recommended_design(inp: Inputs, cols, designs: pd.DataFrame) -> pd.DataFrame:
    """What the source designed next to what the corrected chain and the search give."""
    A, T = cols["as_source"].v, cols["corrected_chain"].v
    sp, rod = inp.spring, inp.rod
    best = designs[designs["lightest_feasible"]]
    b = best.iloc[0] if len(best) else None
    rows = [
        ("design strut force", "kN", 1e-3 * A["P_max"], 1e-3 * T["F_s"],
         "corrected chain (g = 9.81, raised-cosine SHM, F_v/cos beta)"),
        ("piston-rod diameter required", "mm", 1e3 * A["d_min"],
         1e3 * max(T["d_min"], T["d_yield"]),
         ("source: Euler only (printed 9.89 mm, its formula gives this value); corrected: the "
         "larger of Euler and the assumed allowable stress")),
        ("piston-rod diameter adopted", "mm", 1e3 * rod.d_adopted, 1e3 * rod.d_adopted,
         "10 mm is adequate only under the corrected load"),
        ("spring wire diameter", "mm", 1e3 * sp.d, np.nan if b is None else
         1e3 * b["wire_diameter_m"], "corrected: lightest feasible of the search"),
        ("spring mean diameter", "mm", 1e3 * sp.D_static_source, np.nan if b is None else
         1e3 * b["mean_diameter_m"], "source: D of its static check (C = 0.94)"),
        ("spring index C", "-", sp.D_static_source / sp.d, np.nan if b is None else
         b["spring_index"], "manufacturable range 4 <= C <= 12"),
        ("spring active turns", "-", sp.N, np.nan if b is None else b["active_turns"], ""),
        ("spring rate at the design load", "N/mm", 1e-3 * A["k_sec"], np.nan if b is None else
         1e-3 * b["rate_N_m"], "source: secant rate of its cubic law; corrected: linear spring"),
        ("spring static factor of safety", "-", A["fos_static"], np.nan if b is None else
         b["static_fos"], "source: d^2 for d^3 and a x1000 slip; corrected: S_sy/tau_max"),
        ("spring fatigue factor of safety", "-", A["fos_fatigue"], np.nan if b is None else
         b["fatigue_fos"], "corrected: S_se/2 line with assumed strengths"),
        ("spring mass", "kg", np.nan, np.nan if b is None else b["mass_kg"], ""),
        ("damping coefficient C_d", "N (s/m)^0.8", A["C_d"], T["C_d"], "F_max/V_max^n"),
        ("pressure on the 30 mm piston at F_max", "MPa", 1e-6 * A["dp_piston"],
         1e-6 * T["dp_piston"], f"assumed practical limit {1e-6 * inp.damper.p_limit:g} MPa"),
        ("valve diameter at V_max", "mm", 1e3 * A["D_valve0"], 1e3 * T["D_valve0"],
         "source: Table 3.1; corrected: ideal orifice, oil density assumed"),
    ]
    return pd.DataFrame(rows, columns=["item", "unit", "source_design", "corrected_design",
                                       "note"])
