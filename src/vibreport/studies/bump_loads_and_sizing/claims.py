"""Every verdict of the ``bump_loads_and_sizing`` page as a computed claim (``out.claim``).

The sentences are built here from the results of this run; the template only renders them.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from . import chain, design, loads
from .inputs import Inputs


def claim(out, cid: str, text: str, *, verdict: str, value=None, unit: str = "",
          evidence=(), about: str = "inputs") -> None:
    """``out.claim`` with a non-finite value dropped (the sentence says "n/a" then)."""
    if value is not None and not math.isfinite(float(value)):
        value = None
    out.claim(cid, text, verdict=verdict, value=value, unit=unit, evidence=list(evidence),
              about=about)


def _g(x: float, n: int = 3) -> str:
    """x to n significant digits, plain text."""
    if x is None or not math.isfinite(x):
        return "n/a"
    return f"{x:.{n}g}"


def _kN(x: float, n: int = 3) -> str:
    return f"{_g(1e-3 * x, n)} kN"


def _join(items: list[str]) -> str:
    if not items:
        return ""
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def make_all(out, inp: Inputs, cols, qt: pd.DataFrame, des, lay, designs: pd.DataFrame,
             index_range: pd.DataFrame, simulated: bool = True) -> None:
    A, S, T = (cols[c].v for c in chain.COLUMNS)
    rod, dp, req = inp.rod, inp.damper, inp.requirements
    S_y_lo, S_y_hi = inp.assumed.cocr_yield

    # -- the design load and the design
    if des is None and not simulated:
        claim(out, "design", "The spring search found a spring, but quarter_car.recommended_spring "
              "is false: the design is not simulated, so no design load and no design is "
              "recommended; set it to true.", verdict="not simulated",
              evidence=["table:spring_designs"])
        claim(out, "design_load", "No design load: the recommended design is not simulated.",
              verdict="none", evidence=["table:spring_designs"])
        summary = (f"Bump loads and sizing of a rear suspension: the printed "
                   f"{_kN(A['P_max'], 4)} design load rests on three slips (corrected chain "
                   f"{_kN(T['F_s'])}); the recommended design is not simulated.")
    elif des is None:
        fails = designs["first_failed_check"].value_counts()
        why = _join([f"{n} fail {c.replace('_', ' ')} first" for c, n in fails.items()])
        claim(out, "design", f"No candidate of the spring search meets every requirement "
              f"({why}); no design is recommended, and the page shows the source's spring only. "
              "Widen the search grid, the ride-frequency band or the installed-length limit.",
              verdict="no design", evidence=["table:spring_designs", "figure:spring_designs"])
        claim(out, "design_load", "No design load: without a design spring there is no "
              "simulated envelope of the recommended design.", verdict="none",
              evidence=["table:spring_designs"])
        summary = (f"Bump loads and sizing of a rear suspension: the printed "
                   f"{_kN(A['P_max'], 4)} design load rests on three slips (corrected chain "
                   f"{_kN(T['F_s'])}); no spring of the search meets the requirements.")
    else:
        sp = des.spring
        ch = des.checks
        surv = ch[ch["check"] != "top-out stop engaged (information)"]
        ok = surv[surv["passed"]]
        margins = ok.groupby("check")["margin"].min()
        mtxt = "; ".join(f"{c} {_g(m)}" for c, m in margins.items())
        failed = "; ".join(f"{case}: {', '.join(cs)}" for case, cs in des.not_survived)
        spring_txt = (f"spring d = {_g(1e3 * sp['wire_diameter_m'])} mm, D = "
                      f"{_g(1e3 * sp['mean_diameter_m'], 4)} mm (C = {_g(sp['spring_index'])}), "
                      f"{int(sp['active_turns'])} active turns, rate "
                      f"{_g(1e-3 * sp['rate_N_m'])} N/mm (ride frequency "
                      f"{_g(sp['ride_frequency_Hz'])} Hz), preload {_g(sp['preload_N'])} N, free "
                      f"length {_g(1e3 * sp['free_length_m'])} mm, static factor "
                      f"{_g(sp['static_fos'])} and fatigue factor {_g(sp['fatigue_fos'])} at "
                      "full travel")
        parts = (f"{lay.n_struts} x ({spring_txt}; piston rod {_g(1e3 * des.d_rod)} mm; damper "
                 f"C_d = {_g(des.C_d, 4)} N (s/m)^{_g(dp.n)} on a {_g(1e3 * des.d_piston)} mm "
                 "piston)")
        if des.not_survived:
            verdict = "does not survive " + _join([c for c, _ in des.not_survived])
            text = (f"Recommended design: {parts}. It passes every check in "
                    f"{_join(des.survived) or 'no case'} (smallest margins: {mtxt}), but it "
                    f"does **not** survive {failed}: the bump stop bottoms (a longer or stiffer "
                    "stop, more travel or a stiffer spring is needed; the force after that is "
                    "not modelled).")
        else:
            verdict = "survives every simulated bump"
            text = (f"Recommended design: {parts}. It passes every check the page makes in "
                    f"every simulated case (smallest margins: {mtxt}).")
        claim(out, "design", text, verdict=verdict, value=des.F_design, unit="N",
              evidence=["table:recommended_design", "table:design_checks"])
        bottom = ("" if not des.envelope_over_survived else " The envelope is taken over the "
                  "cases the design survives; in " + _join([c for c, _ in des.not_survived])
                  + " the bump stop bottoms and the model gives no force.")
        claim(out, "design_load", f"Design load {_kN(des.F_design)} per strut: the envelope "
              f"of the simulated peak strut forces (spring, damper and stops) of the recommended "
              f"design ({des.envelope_case}"
              f"), a dynamic factor of {_g(des.dynamic_factor)} on the static strut force "
              f"{_kN(lay.P_static, 4)}; it is {_g(des.F_design / T['F_s'])} times the corrected "
              f"chain's single-case m a + W along the strut ({_kN(T['F_s'])}): a single case is "
              f"no design load.{bottom} The rod and the piston are sized to this envelope.",
              verdict=f"{_g(des.F_design * 1e-3)} kN", value=des.F_design, unit="N",
              evidence=["table:design_checks", "table:quarter_car_bump"])
        summary = (f"Bump loads and sizing of a rear suspension: the printed "
                   f"{_kN(A['P_max'], 4)} design load is {_g(A['P_max'] / des.F_design)} times the "
                   f"simulated envelope {_kN(des.F_design)} of the recommended design, which "
                   + ("survives every simulated bump." if not des.not_survived else
                      "does not survive " + _join([c for c, _ in des.not_survived]) + "."))
    claim(out, "summary", summary, verdict="see page", evidence=[
        "table:recommended_design" if des is not None else "table:spring_designs"])

    # -- rod: Johnson or Euler by the slenderness
    lam = float(design.effective_slenderness(rod.l_e, rod.d_adopted, rod.C_end))
    lt_lo, lt_hi = (design.transition_slenderness(rod.E, S_y_hi),
                    design.transition_slenderness(rod.E, S_y_lo))
    P_lo = float(design.column_load(rod.d_adopted, rod.l_e, rod.C_end, rod.E, S_y_lo))
    P_hi = float(design.column_load(rod.d_adopted, rod.l_e, rod.C_end, rod.E, S_y_hi))
    meth = design.column_method(rod.d_adopted, rod.l_e, rod.C_end, rod.E, S_y_lo)
    load = des.F_design if des is not None else T["F_s"]
    load_name = "the design load" if des is not None else "the corrected chain force"
    f_lo = P_lo / load
    claim(out, "rod_column", f"The adopted {_g(1e3 * rod.d_adopted)} mm rod has the effective "
          f"slenderness l_e/(k sqrt(C)) = {_g(lam)}; the Euler-Johnson transition "
          f"sqrt(2 pi^2 E/S_y) is {_g(lt_lo)} to {_g(lt_hi)} for the assumed yield "
          f"{_g(S_y_lo * 1e-6)}-{_g(S_y_hi * 1e-6)} MPa, so the {meth} column governs "
          f"(at the low yield): critical load {_kN(P_lo)} to {_kN(P_hi)}, a factor of "
          f"{_g(f_lo)} to {_g(P_hi / load)} against {load_name} {_kN(load)} "
          f"(required {_g(rod.n_s)}; Euler's {_g(A['P_cr_adopted'] / load)} does not apply "
          "where Johnson governs).", verdict="safe" if f_lo >= rod.n_s else "not safe",
          value=f_lo, evidence=["table:design_chain"])
    stress = load / (math.pi * rod.d_adopted**2 / 4)
    f_y = rod.allowable / stress
    claim(out, "rod_stress", f"Direct stress in the adopted rod at {load_name}: "
          f"{_g(stress * 1e-6)} MPa, a factor of {_g(f_y)} against the assumed "
          f"{_g(rod.allowable * 1e-6)} MPa (required {_g(rod.n_s)}).",
          verdict="safe" if f_y >= rod.n_s else "not safe", value=f_y,
          evidence=["table:design_chain"])

    # -- spring: the source's wire over the index range, the fatigue reversal
    safe = index_range[index_range["safe"]]
    C_lo, C_hi = float(index_range["spring_index"].min()), float(index_range["spring_index"].max())
    if safe.empty:
        v, t = "not safe at any index", f"not safe at any index from {_g(C_lo)} to {_g(C_hi)}"
    elif len(safe) == len(index_range):
        v, t = "safe at every index", f"safe at every index from {_g(C_lo)} to {_g(C_hi)}"
    else:
        v = f"safe for C <= {_g(float(safe['spring_index'].max()))}"
        t = (f"safe only up to C = {_g(float(safe['spring_index'].max()))} (static factor "
             f"{_g(float(safe['static_fos'].min()))}); at the assumed C = "
             f"{_g(inp.spring.C_corrected)} it is {_g(T['fos_static'])}")
    claim(out, "spring_static_index", f"The source's {_g(1e3 * inp.spring.d)} mm wire under the "
          f"corrected chain force {_kN(T['P_max'])} (slip-corrected strength "
          f"{_g(inp.spring.S_s_source / inp.spring.slip * 1e-6)} MPa): static factor "
          f"{_g(float(index_range['static_fos'].max()))} at C = {_g(C_lo)} to "
          f"{_g(float(index_range['static_fos'].min()))} at C = {_g(C_hi)}, so the static "
          f"verdict depends on the assumed index: {t}.", verdict=v,
          evidence=["table:spring_index_range"])
    claim(out, "spring_fatigue_source", f"The source's wire ({_g(1e3 * inp.spring.d)} mm at "
          f"the assumed C = {_g(inp.spring.C_corrected)}) under the corrected chain force, with "
          f"the source's strengths in MPa (S_se = {_g(T['S_se'] * 1e-6)} MPa, halved), has the "
          f"fatigue factor {_g(T['fos_fatigue'])}: "
          + ("the source's 'safe' reverses" if T["fos_fatigue"] < 1 else "it holds")
          + f" (static {_g(T['fos_static'])}). These are the source's wire and strengths, not "
          "the recommended spring; the source's S_se lies below the realistic range of the "
          "material data, so the fatigue verdict rests on it.",
          verdict="not safe" if T["fos_fatigue"] < 1 else "safe", value=T["fos_fatigue"],
          evidence=["table:design_chain", "table:material_data"])
    if des is not None:
        sp = des.spring
        f1, f2 = float(sp["fatigue_fos"]), float(sp["fatigue_fos_zimmerli_gerber"])
        other = [c + "_ok" for c in design.SPRING_CHECKS if c != "fatigue"]
        alt = designs[designs[other].all(axis=1)
                      & (designs["fatigue_fos_zimmerli_gerber"] >= inp.search.fatigue_factor)]
        alt_txt = "" if alt.empty else (
            f" (with Zimmerli-Gerber as the criterion the lightest spring would weigh "
            f"{_g(float(alt['mass_kg'].min()))} kg instead of {_g(float(sp['mass_kg']))} kg)")
        claim(out, "spring_fatigue_design", f"The recommended spring (strengths assumed: "
              f"S_ut = {_g(inp.assumed.S_ut * 1e-6, 4)} MPa) has the fatigue factor {_g(f1)} on "
              f"the S_se/2 line with S_se = {_g(inp.assumed.sse_ratio)} S_ut (the search's "
              f"criterion, top-out to full travel every cycle) and {_g(f2)} with Zimmerli's data "
              f"on the Gerber line: the method alone moves the factor by {_g(f2 / f1)} times, so "
              "the wire's fatigue data decide how light the spring can be"
              + alt_txt + f"; static factor {_g(float(sp['static_fos']))} at full travel.",
              verdict="safe" if min(f1, f2) >= inp.search.fatigue_factor else "method-dependent",
              value=f1, evidence=["table:recommended_design", "table:spring_designs"])
        e = loads.EdgeGeometry(inp.vehicle.r, inp.sudden.Y, inp.sudden.v)
        f_edge = 1.0 / e.t_climb
        f_surge = float(sp["surge_frequency_Hz"])
        claim(out, "spring_surge", f"The recommended spring's surge frequency is "
              f"{_g(f_surge)} Hz; the square edge is climbed in {_g(1e3 * e.t_climb)} ms "
              f"(an input near {_g(f_edge)} Hz at {_g(3.6 * inp.sudden.v)} km/h over "
              f"{_g(1e3 * inp.sudden.Y)} mm), so "
              + ("the edge excites the spring's surge band: coil clash and surge stresses need "
                 "a test or a stiffer, smaller-diameter spring" if f_surge < 2 * f_edge else
                 "the edge input stays below the surge band")
              + f". If it ever went solid, its stress would give the factor "
              f"{_g(float(sp['static_fos_at_solid']))} on S_sy.",
              verdict="surge risk" if f_surge < 2 * f_edge else "clear of surge",
              value=f_surge, unit="Hz", evidence=["table:recommended_design"])

    # -- the circular hump's crest load, lift-off
    gra, veh = inp.gradual, inp.vehicle
    R = gra.circle_radius
    v = inp.sudden.v
    a_c = float(loads.circular_hump_accel(v, R, veh.r))
    crest = T["W"] - T["m"] * a_c
    claim(out, "circular_crest", f"Over the IRC circular hump (R = {_g(R, 4)} m) at "
          f"{_g(3.6 * v)} km/h the centripetal acceleration v^2/(R + r) = {_g(a_c)} m/s^2 points "
          f"down at the crest, so the rigid-wheel load there is W - m v^2/(R + r) = "
          f"{_g(crest, 4)} N, "
          + ("below the static load" if crest >= 0 else "negative: the wheel leaves the arc")
          + f"; the upward load is the slope step at the entry (vertical velocity "
          f"{_g(v * loads.circular_hump_entry_slope(gra.L, R))} m/s).",
          verdict="below W" if crest >= 0 else "lift-off", value=crest, unit="N",
          evidence=["table:quarter_car_bump"])
    a_cos = float(loads.shm_accel_textbook(gra.h, gra.L, v))
    g = veh.g
    qt_src = qt[qt["spring"] == "source_cubic"]
    qt_des = qt[qt["spring"] == "design_linear"]
    n_src, n_des = int(qt_src["lift_off"].sum()), int(qt_des["lift_off"].sum())
    min_defl = float(qt_src["min_spring_deflection_m"].min()) if len(qt_src) else math.nan
    claim(out, "lift_off", f"Lift-off: over the raised cosine at {_g(3.6 * v)} km/h the road's "
          f"downward acceleration at the crest is {_g(a_cos)} m/s^2, "
          + ("more than g: a wheel that follows the road would need the tyre to pull, so "
             "lift-off is physics, not a property of the spring" if a_cos > g else
             f"less than g = {_g(g)} m/s^2")
          + f". The wheel leaves the road in {n_src} of {len(qt_src)} cases with the source's "
          f"cubic spring (its deflection never falls below {_g(1e3 * min_defl)} mm, so it never "
          f"leaves its seat) and in {n_des} of {len(qt_des)} with the recommended spring.",
          verdict="physics" if a_cos > g else "spring-dependent", value=a_cos, unit="m/s^2",
          evidence=["table:quarter_car_bump"])
    rel = qt["damper_regularisation_force_N"] / qt["peak_strut_force_N"]
    i_reg = int(rel.idxmax())
    reg, share = float(qt["damper_regularisation_force_N"].iloc[i_reg]), float(rel.iloc[i_reg])
    claim(out, "damper_regularisation", (
        f"The damper law with n = {_g(dp.n, 4)} is used as it is; " if reg == 0 else
        f"Below the regularisation velocity the damper law with n = {_g(dp.n, 4)} is linear "
        "(an explicit step cannot hold a law with infinite slope at rest); the largest force "
        f"change it makes is {_g(reg)} N, {_g(100 * share)} % of that case's peak strut "
        "force; ") + ("negligible." if share < 0.01 else "not negligible: reduce "
                           "quarter_car.time_step_s."),
          verdict="negligible" if share < 0.01 else "not negligible", value=reg, unit="N",
          evidence=["table:quarter_car_bump"])
    ratio = float(qt_src["ratio_sim_to_chain"].max()) if len(qt_src) else math.nan
    claim(out, "qc_source_spring", f"With the source's cubic spring the simulated peak strut "
          f"force reaches {_kN(float(qt_src['peak_strut_force_N'].max()) if len(qt_src) else math.nan)}"
          f", up to {_g(ratio)} times the chain's vertical load of the same case.",
          verdict=f"x{_g(ratio)}", value=ratio, evidence=["table:quarter_car_bump"])

    # -- the source's chain
    claim(out, "source_load", f"The printed strut force {_kN(A['P_max'], 4)} is "
          f"{_g(A['P_max'] / T['F_s'])} times the corrected chain's {_kN(T['F_s'])}: g = "
          f"{_g(veh.g_source)}, a linear acceleration multiplied by the wheel radius "
          f"({_g(A['F_v'] / S['F_v'])} times on the gradual bump) and sin for cos along the "
          f"strut ({_g(A['F_s'] / S['F_s'])} times).", verdict=f"x{_g(A['P_max'] / T['F_s'])}",
          value=A["P_max"] / T["F_s"], about="source", evidence=["table:design_chain"])
    vt = chain.verdict_table(cols)
    for row in vt.itertuples():
        rev = bool(row.reverses_corrected)
        claim(out, f"verdict_{row.verdict}", f"{row.verdict.replace('_', ' ')}: source "
              f"\"{row.source_claim}\"; as source {row.as_source_verdict}; textbook "
              f"{row.textbook_verdict}; corrected chain {row.corrected_chain_verdict}"
              + (" (reverses)." if rev else "."),
              verdict="reverses" if rev else "does not reverse", evidence=["table:verdicts"],
              about="source")
    n_rev = int(vt["reverses_corrected"].sum())
    claim(out, "reversals", f"{n_rev} of {len(vt)} of the source's verdicts reverse in the "
          "corrected chain.", verdict=f"{n_rev} of {len(vt)}", value=n_rev,
          evidence=["table:verdicts"], about="source")
    claim(out, "source_spring_stiff", f"The source's cubic law k3 = {_g(inp.spring.k3 * 1e-9)} "
          f"N/mm^3 deflects {_g(1e3 * T['delta_static'])} mm under the static strut load: "
          + ("practically rigid" if T["delta_static"] < 0.05 * dp.stroke else "a usable sag")
          + f" against the {_g(1e3 * dp.stroke)} mm travel.",
          verdict="practically rigid" if T["delta_static"] < 0.05 * dp.stroke else "usable",
          value=T["delta_static"], unit="m", evidence=["table:design_chain"])
    if np.isfinite(T["dp_piston"]):
        claim(out, "damper_source_load", f"Sizing the damper from the whole strut force "
              f"({_kN(T['F_s'])}, C_d = F/V_max^n) loads the {_g(2e3 * dp.r_piston)} mm piston "
              f"with {_g(T['dp_piston'] * 1e-6, 4)} MPa against the assumed "
              f"{_g(dp.p_limit * 1e-6)} MPa; the strut force is the sum of spring and damper "
              "forces, so the recommended damper is sized from a damping ratio instead.",
              verdict="over the limit" if T["dp_piston"] > dp.p_limit else "within the limit",
              value=T["dp_piston"], unit="Pa", evidence=["table:design_chain"])
