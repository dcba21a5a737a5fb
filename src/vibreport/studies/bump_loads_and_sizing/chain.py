"""The design chain three ways (spec 2, 4, 7.2): as the source computed it, textbook (each step
corrected with the upstream printed values, so each error is isolated) and the fully corrected
chain end to end; verdicts with factors of safety and the verdicts that reverse.

All quantities are computed in SI; :func:`chain_rows` presents them in the source's units
(mm, MPa, kN, N/mm) with the unit in every row.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import pandas as pd

from . import damper as dmp
from . import design, loads, springs
from .inputs import Inputs, Resolution

NAN = float("nan")
COLUMNS = ("as_source", "textbook", "corrected_chain")


@dataclass
class Column:
    """One way through the chain: SI values by name, and the verdicts."""

    name: str
    v: dict[str, float] = field(default_factory=dict)
    verdict: dict[str, tuple[float, float, str, bool]] = field(default_factory=dict)  # fos, req, text


def _verdict(fos: float, required: float) -> tuple[float, float, str, bool]:
    ok = bool(fos >= required)
    word = "safe" if ok else "not safe"
    return (fos, required, f"{word} (FoS {fos:.3g}, required {required:.3g})", ok)


def source_total_load(m_part: float, m_pillion: float, g_src: float) -> tuple[float, float]:
    """The source's W1 = m_part g and W = "1060" + m_p g, W1 cut to tens (1065 -> "1060")."""
    W1 = m_part * g_src
    return W1, 10 * math.floor(W1 / 10) + m_pillion * g_src


def _static(inp: Inputs) -> dict[str, Column]:
    veh = inp.vehicle
    m_part = veh.share_vr * (veh.m_vehicle + veh.m_rider)
    m_rear = loads.rear_mass(veh.m_vehicle, veh.m_rider, veh.m_pillion, veh.share_vr, veh.share_p)
    W1_src, W_src_rule = source_total_load(m_part, veh.share_p * veh.m_pillion, veh.g_source)
    cols = {c: Column(c) for c in COLUMNS}
    cols["as_source"].v.update(W1=W1_src, W=veh.W_source, m=veh.m_source, W_rule=W_src_rule)
    for c in ("textbook", "corrected_chain"):
        cols[c].v.update(W1=m_part * veh.g, W=m_rear * veh.g, m=m_rear)
    return cols


def build(inp: Inputs) -> dict[str, Column]:
    """Run the chain in the three columns; SI values keyed by a short name."""
    cols = _static(inp)
    A, S, T = cols["as_source"], cols["textbook"], cols["corrected_chain"]
    veh, sud, gra, st, sp, rod, dp = (inp.vehicle, inp.sudden, inp.gradual, inp.strut,
                                      inp.spring, inp.rod, inp.damper)
    r = veh.r
    # -- sudden edge (not used downstream by the source)
    edge = loads.EdgeGeometry(r, sud.Y, sud.v)
    u_c = float(edge.u(sud.t_c))
    A.v["u_c"] = sud.u_source
    A.v["a_sudden"] = float(loads.sudden_accel_source(sud.v, sud.u_source, sud.t_c))
    S.v["u_c"] = T.v["u_c"] = u_c
    S.v["a_sudden"] = T.v["a_sudden"] = u_c / sud.t_c
    for c, m_up, W_up in ((A, veh.m_source, veh.W_source), (S, veh.m_source, veh.W_source),
                          (T, T.v["m"], T.v["W"])):
        c.v["ma_sudden"] = m_up * c.v["a_sudden"]
        c.v["F_sudden"] = c.v["ma_sudden"] + W_up
    # -- gradual SHM bump
    A.v["omega"] = sud.v / veh.r_gradual_source
    S.v["omega"] = T.v["omega"] = sud.v / r
    A.v["alpha"] = float(loads.shm_alpha_source(gra.h, A.v["omega"], gra.theta_source,
                                                gra.height_factor_source))
    a_tb = float(loads.shm_accel_textbook(gra.h, gra.L, sud.v))
    S.v["alpha"] = T.v["alpha"] = a_tb  # cam form with theta = L/(2r): already linear
    A.v["a_gradual"] = veh.r_gradual_source * A.v["alpha"]
    S.v["a_gradual"] = T.v["a_gradual"] = a_tb
    for c, m_up, W_up in ((A, veh.m_source, veh.W_source), (S, veh.m_source, veh.W_source),
                          (T, T.v["m"], T.v["W"])):
        c.v["ma_gradual"] = m_up * c.v["a_gradual"]
        c.v["F_v"] = c.v["ma_gradual"] + W_up
    # -- strut
    phi, beta = loads.strut_angles(st.A, st.B)
    A.v["beta"], A.v["phi"] = st.beta_source, math.pi / 2 - st.beta_source
    S.v["beta"] = T.v["beta"] = beta
    S.v["phi"] = T.v["phi"] = phi
    res = (loads.strut_force_source if st.resolution_source is Resolution.SIN
           else loads.strut_force)
    A.v["F_s"] = float(res(A.v["F_v"], st.beta_source))
    S.v["F_s"] = float(loads.strut_force(A.v["F_v"], beta))  # local fix: printed F_v
    T.v["F_s"] = float(loads.strut_force(T.v["F_v"], beta))
    # downstream of the strut the source (and the local fixes) use the printed 180.3 kN
    for c in (A, S):
        c.v["P_max"], c.v["P_min"] = sp.P_max, sp.P_min
    T.v["P_max"] = T.v["F_s"]
    T.v["P_min"] = float(loads.strut_force(T.v["W"], beta))  # static load along the strut
    for c in (A, S, T):
        _spring_law(c, sp)
        _rod(c, rod, inp.assumed.cocr_yield)
        _diameters(c, sp)
        _damper(c, dp, inp)
    _static_check(A, S, T, sp)
    _fatigue_check(A, S, T, sp)
    _cf(A, S, T, inp)
    return cols


def _spring_law(c: Column, sp) -> None:
    c.v["k3"] = sp.k3
    c.v["delta"] = float(springs.cubic_deflection(c.v["P_max"], sp.k3, sp.m_exp))
    c.v["k_sec"] = float(springs.secant_rate(c.v["P_max"], sp.k3, sp.m_exp))
    c.v["k_tan"] = float(springs.tangent_rate(c.v["P_max"], sp.k3, sp.m_exp))
    c.v["delta_static"] = float(springs.cubic_deflection(c.v["P_min"], sp.k3, sp.m_exp))


def _rod(c: Column, rod, cocr_yield: tuple[float, float]) -> None:
    P_c = rod.n_s * c.v["P_max"]
    c.v["P_c"] = P_c
    c.v["d_min"] = float(loads.euler_diameter(P_c, rod.C_end, rod.E, rod.l_e))
    c.v["P_cr_adopted"] = float(loads.euler_load(rod.d_adopted, rod.C_end, rod.E, rod.l_e))
    # the column formula the slenderness calls for (Johnson below the transition), at the low
    # end of the assumed yield range; the source (as_source) uses Euler
    c.v["P_cr_column"] = float(design.column_load(rod.d_adopted, rod.l_e, rod.C_end, rod.E,
                                                  cocr_yield[0]))
    c.v["fos_buckling"] = (c.v["P_cr_adopted"] if c.name == "as_source"
                           else c.v["P_cr_column"]) / c.v["P_max"]
    c.v["slenderness"] = loads.slenderness(rod.l_e, rod.d_adopted)
    c.v["lambda_c_low"] = loads.transition_slenderness(rod.E, cocr_yield[1])
    c.v["stress_at_Pc"] = P_c / (math.pi * c.v["d_min"] ** 2 / 4)  # in the Euler-sized rod
    c.v["d_yield"] = loads.yield_diameter(P_c, rod.allowable)
    euler_invalid = c.v["slenderness"] < c.v["lambda_c_low"]
    c.v["euler_governs"] = float(not euler_invalid)
    c.verdict["rod_buckling"] = _verdict(c.v["fos_buckling"], rod.n_s)
    c.v["fos_rod_yield"] = rod.allowable * math.pi * rod.d_adopted**2 / 4 / c.v["P_max"]
    c.verdict["rod_yield"] = _verdict(c.v["fos_rod_yield"], rod.n_s)


def _diameters(c: Column, sp) -> None:
    rule = springs.diameter_rule(c.v["P_min"], c.v["P_max"], sp.load_steps, sp.k3, sp.m_exp,
                                 sp.G, sp.d, sp.N)
    c.v["rule"] = rule  # type: ignore[assignment]
    c.v["law"] = (sp.k3, sp.m_exp)  # type: ignore[assignment]
    c.v["series_D"] = springs.progressive_series_diameters(  # type: ignore[assignment]
        rule.P, sp.k3, sp.m_exp, sp.G, sp.d)
    c.v["C_rule_min"] = float(rule.C.min())


def _static_check(A: Column, S: Column, T: Column, sp) -> None:
    # as source: D = 11.9 mm, "maximum Wahl factor" 10, d^2 in N-mm, S_s with the x1000 slip
    C_src = sp.D_static_source / sp.d
    A.v["C_static"] = S.v["C_static"] = C_src
    A.v["D_static"] = S.v["D_static"] = sp.D_static_source
    A.v["K_static"] = sp.wahl_source
    S.v["K_static"] = sp.wahl_source  # local fix keeps the printed factor (K_W(0.937) invalid)
    S.v["K_W_formula"] = float(springs.wahl_factor(C_src, strict=False))
    A.v["tau_static"] = 1e6 * springs.static_stress_source_d2(sp.wahl_source, sp.P_max,
                                                              sp.D_static_source, sp.d)
    S.v["tau_static"] = float(sp.wahl_source * springs.nominal_shear(sp.P_max,
                                                                     sp.D_static_source, sp.d))
    A.v["S_s"] = sp.S_s_source
    S.v["S_s"] = T.v["S_s"] = sp.S_s_source / sp.slip
    A.v["fos_static"] = A.v["S_s"] / A.v["tau_static"]
    S.v["fos_static"] = S.v["S_s"] / S.v["tau_static"]
    S.v["fos_static_printed_Ss"] = sp.S_s_source / S.v["tau_static"]
    # corrected: the source's wire at a manufacturable index
    C = sp.C_corrected
    T.v["C_static"], T.v["D_static"] = C, C * sp.d
    T.v["K_static"] = T.v["K_W_formula"] = float(springs.wahl_factor(C))
    T.v["tau_static"] = float(T.v["K_static"] * springs.nominal_shear(T.v["P_max"],
                                                                      T.v["D_static"], sp.d))
    T.v["fos_static"] = T.v["S_s"] / T.v["tau_static"]
    A.verdict["spring_static"] = _verdict(A.v["fos_static"], 1.0)
    S.verdict["spring_static"] = _verdict(S.v["fos_static"], 1.0)
    T.verdict["spring_static"] = _verdict(T.v["fos_static"], 1.0)
    for c in (A, S, T):
        state = springs.wahl_validity(c.v["C_static"])
        c.verdict["spring_geometry"] = (
            c.v["C_static"], 4.0, f"C = {c.v['C_static']:.3g}: "
            + ("manufacturable (4 <= C <= 12)" if state == "valid" else state), state == "valid")
    text = (f"used as valid (C = {C_src:.3g}, Wahl factor taken as {sp.wahl_source:g}); "
            f"{springs.wahl_validity(C_src)}")
    A.verdict["spring_geometry"] = (C_src, 4.0, text, springs.wahl_validity(C_src) == "valid")


def _fatigue_check(A: Column, S: Column, T: Column, sp) -> None:
    d = sp.d
    # as source: factors at c_min, diameter at c_max, S_se not halved, strengths x1000
    A.v["c_factors"], A.v["D_fatigue"] = sp.c_min_source, sp.c_max_source * d
    A.v["Ks"], A.v["K"] = sp.Ks_source, sp.K_source
    A.v["S_se"], A.v["S_sy"] = sp.S_se_source, sp.S_sy_source
    # textbook: one coil (c_max) for factors and diameter, S_se/2, strengths in MPa
    c = sp.c_max_source
    S.v["c_factors"], S.v["D_fatigue"] = c, c * d
    S.v["Ks"], S.v["K"] = float(springs.shear_factor(c)), float(springs.wahl_factor(c))
    T.v["c_factors"], T.v["D_fatigue"] = sp.C_corrected, sp.C_corrected * d
    T.v["Ks"] = float(springs.shear_factor(sp.C_corrected))
    T.v["K"] = float(springs.wahl_factor(sp.C_corrected))
    for col in (S, T):
        col.v["S_se"], col.v["S_sy"] = sp.S_se_source / sp.slip, sp.S_sy_source / sp.slip
    for col, halve in ((A, sp.halve_Sse_source), (S, True), (T, True)):
        col.v["P_m"] = (col.v["P_max"] + col.v["P_min"]) / 2
        col.v["P_a"] = (col.v["P_max"] - col.v["P_min"]) / 2
        tm, ta = springs.fatigue_stresses(col.v["P_min"], col.v["P_max"], col.v["D_fatigue"], d,
                                          col.v["Ks"], col.v["K"])
        col.v["tau_m"], col.v["tau_a"] = float(tm), float(ta)
        col.v["S_line"] = col.v["S_se"] / 2 if halve else col.v["S_se"]
        col.v["fos_fatigue"] = float(springs.fatigue_fos(tm, ta, col.v["S_se"], col.v["S_sy"],
                                                         halve))
        col.verdict["spring_fatigue"] = _verdict(col.v["fos_fatigue"], 1.0)
    # the intermediate local fixes, for the notes
    S.v["fos_fatigue_halving_only"] = float(springs.fatigue_fos(
        A.v["tau_m"], A.v["tau_a"], sp.S_se_source, sp.S_sy_source, True))
    S.v["fos_fatigue_consistent_index"] = float(springs.fatigue_fos(
        S.v["tau_m"], S.v["tau_a"], sp.S_se_source, sp.S_sy_source, True))


def _damper(c: Column, dp, inp: Inputs) -> None:
    c.v["F_max_damper"] = c.v["P_max"]
    c.v["dp_piston"] = c.v["P_max"] / dp.A_piston  # full piston face at F_max
    c.v["d_piston_limit"] = math.sqrt(4 * c.v["P_max"] / (math.pi * dp.p_limit))
    c.v["C_d"] = dmp.damping_coefficient(c.v["P_max"], dp.V_max, dp.n)
    m = c.v["m"] if c.name == "corrected_chain" else inp.vehicle.m_source  # local fix: printed m
    c.v["a_p"] = c.v["P_max"] / m
    if c.name == "as_source":
        c.v["t_travel"] = dmp.travel_time(dp.quad_coef_source, dp.u0, dp.stroke)
        c.v["t_stop"] = NAN
    else:
        stop = dmp.decelerating_stop(c.v["a_p"], dp.u0, dp.stroke)
        c.v["t_travel"] = NAN if stop["discriminant"] < 0 else dmp.travel_time(
            -c.v["a_p"] / 2, dp.u0, dp.stroke)
        c.v["t_stop"] = stop["stop_time_s"]
    if c.name == "as_source":
        c.v["D_valve0"] = dp.D0_anchor
        c.v["dp0"] = NAN
    else:
        D, p, _ = dmp.textbook_valve(dp.V_max, c.v["C_d"], dp.n, dp.A_piston, dp.rho, dp.Cq)
        c.v["D_valve0"], c.v["dp0"] = float(D), float(p)


def _cf(A: Column, S: Column, T: Column, inp: Inputs) -> None:
    cfd, n = inp.cfd, inp.damper.n
    fit = dmp.fit_loglog(cfd.V, cfd.F)
    A.v["C_f"] = fit.A / A.v["C_d"]
    A_fixed = dmp.fit_fixed_ls(cfd.V, cfd.F, n)
    S.v["C_f"] = T.v["C_f"] = A_fixed / S.v["C_d"]  # CFD run for the source's design
    for c in (A, S, T):
        c.v["C_d_req"] = c.v["C_d"] / c.v["C_f"]


# ----------------------------------------------------------------------------- table

#: (step, key, quantity, unit, scale from SI)
ROWS = [
    ("static load", "W1", "rear load, rider + half vehicle", "N", 1.0),
    ("static load", "W", "static rear-wheel load W", "N", 1.0),
    ("static load", "m", "rear mass m", "kg", 1.0),
    ("sudden edge", "u_c", "hub velocity u(t_c)", "m/s", 1.0),
    ("sudden edge", "a_sudden", "acceleration", "m/s^2", 1.0),
    ("sudden edge", "ma_sudden", "m a", "N", 1.0),
    ("sudden edge", "F_sudden", "bump force m a + W (not used downstream)", "N", 1.0),
    ("gradual bump", "omega", "omega = v/r", "rad/s", 1.0),
    ("gradual bump", "alpha", "h (pi omega/theta)^2 (source) | (h/2)(2 pi v/L)^2", "m/s^2", 1.0),
    ("gradual bump", "a_gradual", "acceleration (source: r alpha)", "m/s^2", 1.0),
    ("gradual bump", "ma_gradual", "m a", "N", 1.0),
    ("gradual bump", "F_v", "vertical bump force m a + W", "N", 1.0),
    ("strut", "phi", "rake angle from horizontal", "deg", 180 / math.pi),
    ("strut", "beta", "strut angle from vertical", "deg", 180 / math.pi),
    ("strut", "F_s", "force along the strut", "N", 1.0),
    ("design load", "P_max", "design load used downstream", "N", 1.0),
    ("design load", "P_min", "minimum (static) load", "N", 1.0),
    ("spring law", "k3", "k3 of F = k3 delta^3", "N/mm^3", 1e-9),
    ("spring law", "delta", "deflection at the design load", "mm", 1e3),
    ("spring law", "k_sec", "secant rate at the design load", "N/mm", 1e-3),
    ("spring law", "k_tan", "tangent rate at the design load", "N/mm", 1e-3),
    ("spring law", "delta_static", "deflection at the minimum load", "mm", 1e3),
    ("rod", "P_c", "design buckling load n_s P", "kN", 1e-3),
    ("rod", "d_min", "Euler minimum diameter", "mm", 1e3),
    ("rod", "P_cr_adopted", "Euler load of the adopted rod", "kN", 1e-3),
    ("rod", "P_cr_column", "column load of the adopted rod (Johnson below the transition, low "
     "assumed yield)", "kN", 1e-3),
    ("rod", "slenderness", "slenderness l_e/(d/4) of the adopted rod", "-", 1.0),
    ("rod", "lambda_c_low", "Euler-Johnson transition (CoCr yield high end, assumed)", "-", 1.0),
    ("rod", "stress_at_Pc", "direct stress at P_c in the Euler-sized rod", "MPa", 1e-6),
    ("rod", "d_yield", "diameter for the assumed allowable stress at P_c", "mm", 1e3),
    ("spring diameters", "C_rule_min", "smallest index D_j/d of the diameter rule", "-", 1.0),
    ("spring static", "D_static", "mean diameter D of the check", "mm", 1e3),
    ("spring static", "C_static", "spring index C = D/d", "-", 1.0),
    ("spring static", "K_static", "Wahl factor used", "-", 1.0),
    ("spring static", "tau_static", "shear stress (source: K 8PD/(pi d^2), in N/mm)", "MPa", 1e-6),
    ("spring static", "S_s", "shear strength S_s", "MPa", 1e-6),
    ("spring static", "fos_static", "verdict: static factor of safety S_s/tau", "-", 1.0),
    ("spring fatigue", "P_m", "mean load P_m", "N", 1.0),
    ("spring fatigue", "P_a", "load amplitude P_a", "N", 1.0),
    ("spring fatigue", "c_factors", "index of the stress factors", "-", 1.0),
    ("spring fatigue", "D_fatigue", "mean diameter of the stresses", "mm", 1e3),
    ("spring fatigue", "Ks", "K_s", "-", 1.0),
    ("spring fatigue", "K", "K (Wahl)", "-", 1.0),
    ("spring fatigue", "tau_m", "tau_m", "MPa", 1e-6),
    ("spring fatigue", "tau_a", "tau_a", "MPa", 1e-6),
    ("spring fatigue", "S_se", "S_se", "MPa", 1e-6),
    ("spring fatigue", "S_sy", "S_sy", "MPa", 1e-6),
    ("spring fatigue", "S_line", "endurance ordinate of the fatigue line", "MPa", 1e-6),
    ("spring fatigue", "fos_fatigue", "verdict: fatigue factor of safety f_s", "-", 1.0),
    ("rod", "fos_buckling", "verdict: rod buckling FoS P_cr/P (as source: Euler; else the column formula; required n_s)", "-", 1.0),
    ("rod", "fos_rod_yield", "verdict: rod direct stress FoS (assumed allowable, required n_s)",
     "-", 1.0),
    ("damper", "C_d", "damping coefficient C_d = F_max/V_max^n", "N (s/m)^0.8", 1.0),
    ("damper", "a_p", "piston acceleration F_max/m", "m/s^2", 1.0),
    ("damper", "t_travel", "piston travel time over the stroke", "s", 1.0),
    ("damper", "t_stop", "stop time of the decelerated piston", "ms", 1e3),
    ("damper", "dp_piston", "pressure on the piston face at F_max", "MPa", 1e-6),
    ("damper", "d_piston_limit", "piston diameter for the assumed pressure limit", "mm", 1e3),
    ("damper", "D_valve0", "valve diameter at V_max", "mm", 1e3),
    ("damper", "C_f", "coefficient C_f (CFD/theory)", "-", 1.0),
    ("damper", "C_d_req", "required C_d = C_d/C_f", "N (s/m)^0.8", 1.0),
]

VERDICTS = {
    "spring_static": ("spring static", "fos_static", "safe (FoS 2.34)"),
    "spring_fatigue": ("spring fatigue", "fos_fatigue", "safe (f_s = 7.2)"),
    "rod_buckling": ("rod", "fos_buckling", "10 mm adopted (computed minimum 9.89 mm)"),
    "rod_yield": ("rod", "fos_rod_yield", "not checked (Euler only)"),
    "spring_geometry": ("spring static", "C_static", "geometry used without comment"),
}


def chain_table(cols: dict[str, Column]) -> pd.DataFrame:
    rows = []
    for step, key, qty, unit, scale in ROWS:
        row = {"step": step, "quantity": qty, "unit": unit}
        for c in COLUMNS:
            row[c] = cols[c].v.get(key, NAN) * scale
        verdict = next((k for k, v in VERDICTS.items() if v[1] == key), None)
        for c in COLUMNS:
            row[f"{c}_verdict"] = cols[c].verdict[verdict][2] if verdict else ""
        rows.append(row)
    return pd.DataFrame(rows)


def verdict_table(cols: dict[str, Column]) -> pd.DataFrame:
    """Each verdict in the three columns, the source's claim, and whether it reverses.

    The source treats every item as adequate; a verdict reverses where a column finds it
    not safe (or the geometry invalid).
    """
    rows = []
    for name, (step, _, claim) in VERDICTS.items():
        row = {"verdict": name, "step": step, "source_claim": claim}
        for c in COLUMNS:
            fos, _, text, ok = cols[c].verdict[name]
            row[f"{c}_value"] = fos
            row[f"{c}_verdict"] = text
            row[f"{c}_ok"] = ok
        row["required"] = cols["corrected_chain"].verdict[name][1]
        row["reverses_textbook"] = not row["textbook_ok"]
        row["reverses_corrected"] = not row["corrected_chain_ok"]
        rows.append(row)
    return pd.DataFrame(rows)


def rule_rows(cols: dict[str, Column]) -> pd.DataFrame:
    """The diameter rule of each column (one row per load level)."""
    rows = []
    for c in COLUMNS:
        rule = cols[c].v["rule"]
        series = cols[c].v["series_D"]
        for j in range(len(rule.P)):
            C = float(rule.C[j])
            rows.append({"column": c, "j": j + 1, "P_N": rule.P[j], "delta_mm": 1e3 * rule.delta[j],
                         "k_sec_N_mm": 1e-3 * rule.k_sec[j], "D_mm": 1e3 * rule.D[j],
                         "C": C, "wahl_validity": springs.wahl_validity(C),
                         "inner_diameter_mm": 1e3 * (rule.D[j] - rule.D[j] / C if C > 0 else 0),
                         "k_tan_N_mm": 1e-3 * float(springs.tangent_rate(rule.P[j], *cols[c].v[
                             "law"])), "D_series_turn_mm": 1e3 * series[j],
                         "C_series_turn": series[j] / (rule.D[j] / C)})
    return pd.DataFrame(rows)
