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


def results(r: dict, inp: Inputs, cols, valve, qt, designs, cf_sum, loo, des, lay) -> None:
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
    sp, dp, veh = inp.spring, inp.damper, inp.vehicle
    r["inp"] = {"k3_N_mm3": 1e-9 * sp.k3, "m_exp": sp.m_exp, "n": dp.n, "rho": dp.rho,
                "Cq": dp.Cq, "g": veh.g, "g_source": veh.g_source, "W_source": veh.W_source,
                "m_source": veh.m_source, "edge_mm": 1e3 * inp.sudden.Y,
                "speed_kmh": 3.6 * inp.sudden.v, "h_mm": 1e3 * inp.gradual.h,
                "L_m": inp.gradual.L, "stroke_mm": 1e3 * dp.stroke, "V_max": dp.V_max,
                "beta_source_deg": math.degrees(inp.strut.beta_source),
                "s_coef_mm": 1e3 * dp.s_coef, "s_power": dp.s_power,
                "theta_source": inp.gradual.theta_source, "levels": dp.levels,
                "N": sp.N, "d_mm": 1e3 * sp.d, "C_corrected": sp.C_corrected,
                "fatigue_factor": inp.search.fatigue_factor,
                "static_factor": inp.search.static_factor,
                "f_band": list(inp.requirements.ride_frequency),
                "sag_fraction": inp.requirements.sag_fraction,
                "zeta": inp.requirements.damping_ratio, "V_ref": inp.requirements.V_ref,
                "layout": inp.requirements.layout.value, "n_s": inp.rod.n_s,
                "bump_stop_length": inp.requirements.bump_stop_length,
                "cocr_yield_MPa": [1e-6 * x for x in inp.assumed.cocr_yield],
                "p_limit_MPa": 1e-6 * dp.p_limit}
    r["printed"] = {"P_max_kN": 1e-3 * sp.P_max}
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
    r["n_candidates"] = len(designs)
    r["n_feasible"] = int(designs["feasible"].sum())
    r["design"] = None if des is None else {
        "F_design_N": des.F_design, "dynamic_factor": des.dynamic_factor,
        "envelope_case": des.envelope_case, "d_rod_mm": 1e3 * des.d_rod,
        "d_piston_mm": 1e3 * des.d_piston, "C_d": des.C_d,
        "spring": {k: (float(v) if isinstance(v, int | float | np.floating | np.integer)
                       and not isinstance(v, bool) else v) for k, v in des.spring.items()}}
    r["n_struts"] = lay.n_struts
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


def wire_for_allowable(inp: Inputs, P: float, allowable: float) -> float:
    """Wire diameter (mm) at the corrected index with K_W 8 P C/(pi d^2) = allowable."""
    from .springs import wahl_factor

    C = inp.spring.C_corrected
    return 1e3 * math.sqrt(float(wahl_factor(C)) * 8 * P * C / (math.pi * allowable))


def recommended_design(inp: Inputs, cols, des, lay) -> pd.DataFrame:
    """What the source designed next to the recommended design (NaN where none exists)."""
    A, T = cols["as_source"].v, cols["corrected_chain"].v
    sp, rod, dp = inp.spring, inp.rod, inp.damper
    nan = float("nan")
    b = des.spring if des is not None else None

    def g(key, scale=1.0):
        return nan if b is None else scale * float(b[key])

    rows = [
        ("design strut force", "kN", 1e-3 * A["P_max"],
         nan if des is None else 1e-3 * des.F_design,
         "recommended: envelope of the simulated peak strut forces of the design"
         + ("" if des is None else f" ({des.envelope_case})")),
        ("dynamic factor (design load / static strut force)", "-", A["P_max"] / A["P_min"],
         nan if des is None else des.dynamic_factor, "static strut force "
         f"{1e-3 * lay.P_static:.4g} kN per strut for the recommended design"),
        ("corrected chain strut force (reference)", "kN", nan, 1e-3 * T["F_s"],
         "textbook chain: raised-cosine m a + W along the strut; not a design load"),
        ("struts", "-", 1, lay.n_struts, f"shock layout {inp.requirements.layout.value}"),
        ("piston-rod diameter", "mm", 1e3 * rod.d_adopted, nan if des is None else
         1e3 * des.d_rod, "recommended: direct stress and column load at the design load with "
         f"the factor {rod.n_s:g}, rounded up to 0.5 mm"),
        ("spring wire diameter", "mm", 1e3 * sp.d, g("wire_diameter_m", 1e3), ""),
        ("spring mean diameter", "mm", 1e3 * sp.D_static_source, g("mean_diameter_m", 1e3),
         "source: D of its static check (C = D/d below 1)"),
        ("spring outer diameter", "mm", nan, g("outer_diameter_m", 1e3), ""),
        ("spring index C", "-", sp.D_static_source / sp.d, g("spring_index"),
         "manufacturable range 4 <= C <= 12"),
        ("spring active turns", "-", sp.N, g("active_turns"), "total turns = active + 2 "
         "(closed and ground ends)"),
        ("spring rate", "N/mm", 1e-3 * A["k_sec"], g("rate_N_m", 1e-3),
         "source: secant rate of its cubic law; recommended: linear, along the strut"),
        ("ride frequency", "Hz", nan, g("ride_frequency_Hz"),
         f"requirement {inp.requirements.ride_frequency[0]:g}-"
         f"{inp.requirements.ride_frequency[1]:g} Hz (wheel rate in series with the tyre)"),
        ("spring preload at top-out", "N", nan, g("preload_N"), "sets the static sag"),
        ("static strut compression (sag)", "mm", 1e3 * A["delta_static"],
         g("static_compression_m", 1e3), f"strut travel {1e3 * dp.stroke:g} mm"),
        ("spring free length", "mm", nan, g("free_length_m", 1e3), ""),
        ("spring installed length (top-out)", "mm", nan, g("installed_length_m", 1e3),
         f"at most {1e3 * inp.search.installed_length_max:g} mm"),
        ("spring solid length", "mm", nan, g("solid_length_m", 1e3), "(active + 2) d"),
        ("EN 13906-1 minimum coil clearance at full travel", "mm", nan,
         g("en13906_clearance_m", 1e3), "S_a = (0.0015 D^2/d + 0.1 d) n, kept at full travel"),
        ("spring force at full travel", "N", nan, g("force_full_travel_N"), ""),
        ("spring static factor at full travel", "-", A["fos_static"], g("static_fos"),
         "S_sy/tau with the Wahl factor; source: d^2 for d^3 and a x1000 slip"),
        ("spring fatigue factor, S_se/2 line (governs the search)", "-", A["fos_fatigue"],
         g("fatigue_fos"), "top-out to full travel every cycle (infinite life)"),
        ("spring fatigue factor, Zimmerli data on Gerber", "-", nan,
         g("fatigue_fos_zimmerli_gerber"), "second method (Shigley 10-28, unpeened)"),
        ("spring L0/D", "-", nan, g("slenderness_L0_over_D"), "guided on the damper body"),
        ("spring surge frequency", "Hz", nan, g("surge_frequency_Hz"), "d/(2 pi n D^2) "
         "sqrt(G/(2 rho)), both ends fixed"),
        ("spring static factor if it went solid", "-", nan, g("static_fos_at_solid"),
         "S_sy/tau at solid length (no bump stop)"),
        ("spring mass", "kg", nan, g("mass_kg"), ""),
        (f"damping coefficient C_d (n = {dp.n:g})", "N (s/m)^n", A["C_d"],
         nan if des is None else des.C_d, "source: F_max/V_max^n; recommended: damping ratio "
         f"{inp.requirements.damping_ratio:g} at {inp.requirements.V_ref:g} m/s wheel velocity"),
        ("damper piston diameter", "mm", 2e3 * dp.r_piston, nan if des is None else
         1e3 * des.d_piston, "recommended: the pressure limit at the simulated peak damper force"),
        ("peak damper force (simulated)", "kN", 1e-3 * A["P_max"], nan if des is None else
         1e-3 * des.F_damper_peak, "source: the full strut force on the damper"),
        ("peak damper velocity (simulated)", "m/s", dp.V_max, nan if des is None else
         des.V_damper_peak, "source: V_max assumed"),
        ("piston pressure at the peak damper force", "MPa", 1e-6 * A["dp_piston"],
         nan if des is None else 1e-6 * des.F_damper_peak / (math.pi * des.d_piston**2 / 4),
         f"assumed limit {1e-6 * dp.p_limit:g} MPa"),
    ]
    return pd.DataFrame(rows, columns=["item", "unit", "source_design", "recommended_design",
                                       "note"])
