"""Order of work of ``bump_loads_and_sizing``: compute -> tables -> source comparison -> checks ->
figures -> results for the report."""

from __future__ import annotations

import numpy as np
import pandas as pd

from . import chain, checks, claims, design, extensions, figures, loads, quarter_car, source
from . import damper as dmp
from . import summary
from .inputs import Inputs


def execute(inp: Inputs, out) -> None:
    cols = chain.build(inp)
    A, S, T = (cols[c].v for c in chain.COLUMNS)
    dp = inp.damper
    valve = dmp.valve_table(A["P_max"], A["C_d"], dp.n, dp.levels, dp.s_coef, dp.s_power,
                            dp.D0_anchor, dp.V0_anchor, dp.A_rod, dp.A_piston, dp.rho, dp.Cq)
    lay = design.layout(inp, T["m"])
    designs = design.spring_search(inp, lay)
    best = designs[designs["lightest_feasible"]]
    spring = best.iloc[0].to_dict() if len(best) else None
    C_d_src = {"as_source": A["C_d"], "corrected_chain": T["C_d"]}
    variants = [quarter_car.Variant("source_cubic", d.value, inp.spring.k3, inp.spring.m_exp,
                                    C_d_src[d.value]) for d in inp.quarter_car.dampers]
    C_d_design = None
    found = spring is not None
    if not inp.quarter_car.recommended_spring:
        spring = None  # the design is checked by simulation or not at all
    if spring is not None:
        C_d_design = design.design_damper_coefficient(inp, lay, spring["rate_N_m"])
        variants.append(design.design_variant(inp, lay, spring, C_d_design))
    cases = quarter_car.run_cases(inp, variants)
    des = None if spring is None else design.evaluate(
        inp, lay, spring, C_d_design,
        [(c.profile, c.speed, c.run) for c in cases if c.spring == "design_linear"])
    index_range = design.index_range_table(inp, T["P_max"])
    loo, boot, cf_sum = extensions.cf_uncertainty(inp, A["C_d"])
    sens = extensions.bump_sensitivity(inp)

    # -- tables
    chain_rows = chain.chain_table(cols)
    out.table("design_chain", chain_rows, show=len(chain_rows), caption=(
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
        "Wahl validity; next to it the textbook progressive spring (one turn per level, turns in "
        "series, each turn's diameter from the cubic law's tangent rate; spec 7.5)."))
    vt = source.valve_rows(valve, out.printed, A["C_d"], dp.n, inp.assumed.oil_viscosity)
    out.table("valve_table", vt, show=True, caption=(
        "Table 3.1 (and the velocities and forces of Table 3.3) regenerated row by row: the "
        "generator V_i = V_max (1 - i/10)^(1/n), s_i = 0.8 mm i^2 and D = sqrt(4 sqrt(K_v V)/pi) "
        "anchored at D_0; the mixed-unit reading of eq. (3.24); and textbook orifice sizing "
        f"(rho = {dp.rho:g} kg/m^3 assumed, C_q = {dp.Cq:g}) with the orifice Reynolds number "
        "v_j D/nu over the assumed viscosity range."))
    out.table("cfd_fit", summary.cfd_table(inp, A["C_d"]), show=True, caption=(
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
    qt = quarter_car.peak_table(cases, S["beta"], T["W"])
    out.table("quarter_car_bump", qt, show=len(qt), caption=(
        "Quarter-car simulation (tyre data and unsprung mass assumed) over the three profiles: "
        "peak strut force (vertical suspension force / (struts x cos beta)), peak body "
        "acceleration and wheel lift-off, next to the chain's vertical load for the same profile "
        "and speed: m a + W for the square edge and the raised cosine, the crest load "
        "W - m v^2/(R + r) for the circular hump (the ratio there is to W). Every row is shown."))
    out.table("quarter_car_history", quarter_car.history_table(cases), show=False, caption=(
        "Time histories of the quarter-car cases (long form)."))
    out.table("spring_designs", designs, show=False, caption=(
        "Spring search against the requirements (every candidate, every check, the first "
        "check it fails, the lightest feasible marked): ride frequency in the band, sag, static "
        "stress and fatigue at full strut travel, EN 13906-1 coil clearance inside the installed "
        "length. Strengths assumed (not from the source)."))
    if des is not None:
        out.table("recommended_design", summary.recommended_design(inp, cols, des, lay),
                  show=True, caption=(
                      "The design the source made next to the recommended design "
                      "(requirements first, every part checked at the envelope of the "
                      "simulated bumps; strengths assumed)."))
        out.table("design_checks", des.checks, show=len(des.checks), caption=(
            "The recommended design checked in every simulated case (all rows): strut travel, "
            "rod direct stress and column load with the rod's safety factor, damper piston "
            "pressure at the simulated peak damper force, and whether the top-out stop engages "
            "(information). margin = limit / value; for the top-out stop, the lowest strut "
            "compression as a fraction of the travel (negative: the stop is engaged)."))
    out.table("spring_index_range", index_range, show=True, caption=(
        "The source's wire under the corrected strut force over the index range 4-12: the "
        "static factor with the slip-corrected strength."))
    out.table("material_data", extensions.material_table(inp), show=True, caption=(
        "Material data: the source's values, with the x1000 slip corrected, next to realistic "
        "ranges (assumed, to be confirmed from a datasheet; not from the source)."))
    hub = loads.hub_path_table(inp.vehicle.r, inp.sudden.Y, inp.sudden.v)
    out.table("hub_path", hub, show=False, caption="Rigid-wheel hub path over the square edge.")
    profiles = quarter_car.profile_table(inp.vehicle.r, inp.sudden.Y, inp.gradual.L,
                                         inp.gradual.h)
    out.table("bump_profiles", profiles, show=False,
              caption="Gradual bump profiles: raised cosine and IRC circular hump.")

    # -- source comparison, checks, figures
    source.compare_all(out, inp, cols, valve)
    checks.run_checks(out, inp, cols, valve, designs, sens, lay, des)
    curve = None
    if des is not None:
        V = np.geomspace(1e-2, max(dp.V_max, 2 * des.V_damper_peak), 121)
        curve = pd.DataFrame({"velocity_m_s": V, "force_design_N": des.C_d * V**dp.n,
                              "force_corrected_chain_N": T["C_d"] * V**dp.n,
                              "force_as_source_N": A["C_d"] * V**dp.n})
        out.table("damper_curve", curve, show=False, caption=(
            "Force-velocity curves of the dampers, per strut (same law in compression and "
            "rebound)."))
    figures.draw_all(out, inp, cols, valve, cases, designs, boot, loo, sens, hub, profiles,
                     des, curve)

    # -- results and claims for the report
    summary.results(out.results, inp, cols, valve, qt, designs, cf_sum, loo, des, lay)
    claims.make_all(out, inp, cols, qt, des, lay, designs, index_range,
                    simulated=inp.quarter_car.recommended_spring or not found)
