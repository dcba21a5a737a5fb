"""feeder_bowl pipeline: the study's order of work (it only wires the modules)."""

from __future__ import annotations

from . import calibration, checks, design, figures, responses, source, strength, verdicts
from .inputs import Inputs
from .model import (
    air_damping_variants,
    amplitude_label,
    damping_reduction,
    evaluate,
    params_of,
    search,
    set_summary,
)
from vibreport.numerics import sdof


def execute(inp: Inputs, out) -> None:
    """Compute every table, figure, comparison and check of the study."""
    asm = inp.assumed_not_from_source
    p = params_of(inp)

    # -- compute
    confs = {name: evaluate(p, c.n_thick, c.n_thin) for name, c in inp.configurations.items()}
    res = search(p, inp.search.n_thick, inp.search.n_thin, design_margin=asm.design_margin,
                 include_above_resonance=inp.search.report_above_resonance)
    chosen = res.best or confs["redesign"]
    chain = design.chain_table(confs)
    configurations, above = design.configurations_table(inp, p, res, confs)
    damped, air, damping_results = design.damping_tables(inp, p, res, chosen)
    t_fig = responses.figure_grid(inp.time_response)
    wf = inp.excitation.plotted_waveform
    fig34 = responses.fig3_fig4_table(p, confs, t_fig, wf)
    named = responses.named_sets_table(p, confs, t_fig, wf)
    cands = responses.frf_sets(res, confs)
    frf = responses.frf_table(p, inp.frf, asm.zeta_frf, cands)
    chart = responses.design_chart_table(p, res)
    su = responses.startup(inp, p, chosen)
    stress, stress_results = strength.stress_table(inp, p, res, confs, chosen)
    rb = strength.robustness(inp, p, chosen)
    var = strength.variants(inp, p, confs)

    # -- results the tables' captions, the comparison and the checks use
    r = out.results
    r["amplitude_label"] = amplitude_label(p)
    r["M0_N_m"] = p.M0
    r["omega_rad_s"] = p.omega
    r["I_O_kg_m2"] = p.I_O
    r["k1_N_m"], r["k2_N_m"] = p.k1, p.k2
    r["c_air"] = p.c_air
    for name, s in confs.items():
        r[name] = set_summary(s)
    r["n_sets"] = len(res.sets)
    r["n_feasible"] = sum(s.within_limit for s in res.sets)
    r["n_above"] = sum(s.above_resonance for s in res.sets)
    r["n_feasible_above"] = sum(s.within_limit and s.above_resonance for s in res.sets)
    for key, s in (("best", res.best), ("best_below", res.best_below),
                   ("best_margin", res.best_margin)):
        r[key] = set_summary(s) if s else None
    r["design_margin"] = asm.design_margin
    r["best_is_redesign"] = bool(res.best and (res.best.n_thick, res.best.n_thin)
                                 == (confs["redesign"].n_thick, confs["redesign"].n_thin))
    r["startup_ok_sets"] = [s.label for s in res.sets if 2.0 * s.theta <= p.theta_max]
    design.continuous_optimum(r, p, confs)
    r.update(damping_results)
    r["startup"] = su.results
    r["stress"] = stress_results
    r["robustness"] = rb.results
    r["variants"] = var.summary
    r["other_reading_table"] = f"configurations_{var.other_kind}_reading"
    strength.plausibility(r, p, chosen, inp.constraint.x_max_m_code)

    # -- tables
    band = inp.search.resonance_band_fraction
    out.table("derived_chain", chain,
              caption="The source code's chain for the named plate sets (original inferred "
                      "8+1, one thick plate removed 7+1, redesign 5+1 as coded).", show=False)
    out.table("configurations", configurations,
              caption=("Every plate set of the inventory at the drive frequency (undamped "
                       f"steady amplitude, {amplitude_label(p)}). margin = (theta_max - Theta)/"
                       "theta_max; stress_MPa is the largest plate bending stress (thick plates "
                       f"when fitted); resonance_margin = f_n/f - 1; near_resonance: f_n within "
                       f"+-{100 * band:.0f} % of the drive; startup_peak_bound_rad = 2 Theta, the "
                       "undamped start-up peak from rest; role marks the source's sets and the "
                       "chosen ones." + above),
              show=40, columns=["n_thick", "n_thin", "k_total_N_m", "f_n_Hz", "freq_ratio",
                                "theta_rad", "within_limit", "margin", "sigma_thick_MPa",
                                "sigma_thin_MPa", "startup_within_limit", "above_resonance",
                                "near_resonance", "role"])
    out.table("damped_amplitudes", damped,
              caption=("Steady amplitude with damping: air (the source's formula, units "
                       "inconsistent) and assumed structural damping ratios. rel_reduction = "
                       "1 - Theta_d/Theta, computed without cancellation."), show=False)
    out.table("air_damping", air,
              caption=(f"Air-damping variants at the chosen set {chosen.label}; decay_time_s = "
                       "1/(zeta omega_n) = 2 I_O / c."), show=True)
    out.table("fig3_fig4_theta", fig34, caption=(f"theta(t) = Theta {wf}(omega t) on the source "
                                                 "code's grid for Figs. 3 and 4."), show=False)
    out.table("theta_named_sets", named, caption="theta(t) of the named plate sets on the "
              "source's grid.", show=False)
    out.table("frf", frf, caption=(f"Steady amplitude against drive frequency; theta_air_rad with "
                                   f"the source's air damping, theta_zeta_rad with assumed "
                                   f"zeta = {asm.zeta_frf:g} ({amplitude_label(p)})."),
              show=False)
    out.table("design_chart", chart, caption=("Design chart data: Theta and the signed dynamic "
                                              "stiffness (k_eq - I_O omega^2)/M0, which is "
                                              "+-1/Theta and linear in k_T."), show=False)
    out.table("startup", su.table, caption=(f"Start-up of set {chosen.label} from rest under "
                                            f"{su.results['waveform']} forcing "
                                            f"({amplitude_label(p)})."), show=False)
    out.table("startup_peaks", su.peak_table, caption=(
        f"Largest |theta| during start-up of {chosen.label} within "
        f"{inp.time_response.startup_t_end_s:g} s; "
        "undamped bounds: 2 Theta (cos forcing), Theta (1 + beta) (sin forcing)."), show=True)
    sy, se = asm.yield_strength_Pa, asm.endurance_limit_Pa
    out.table("plate_stress", stress, caption=(
        "Bending stress amplitude of the plates (all deflect by delta = R Theta), against the "
        f"ASSUMED yield {sy / 1e6:g} MPa and endurance limit {se / 1e6:g} MPa (not from the "
        f"source). {amplitude_label(p)}."), show=False)
    out.table("sensitivity", rb.table, caption=(
        f"Robustness of the chosen set {chosen.label}: elasticity d ln Theta / d ln x, Theta at "
        f"+-{100 * rb.step:g} % of each input (low = input decreased) and at the assumed plate "
        f"thickness tolerance. Steady Theta = {chosen.theta:.5g} rad, limit {p.theta_max:g} rad."),
        show=True)
    out.table(f"configurations_{var.other_kind}_reading", var.other_table, caption=(
        f"The plate-set search under the {var.other_kind} reading of the source's F0 "
        f"(sensitivity case; {amplitude_label(var.other_params)})."), show=False)
    out.table("variants", var.table, caption=(
        "The search under the source's ambiguities, one labelled variant per row (each row "
        "states its own amplitude reading and M0; the rows are separate models, not to be "
        "combined)."), show=True)

    # -- calibration: two measurements give M0 and I_O (worked example: the other inertia
    # model as the truth, measured on the original set and the first trial's set)
    o, one = confs["original"], confs["one_removed"]
    other_inertia = 1.0 if p.inertia_factor != 1.0 else 0.5
    truth_label = "thin-ring inertia" if other_inertia == 1.0 else "solid-disc inertia"
    second = (one.n_thick, one.n_thin) if (one.n_thick, one.n_thin) != (o.n_thick, o.n_thin) \
        else (max(o.n_thick - 1, 0), o.n_thin if o.n_thick > 1 else max(o.n_thin - 1, 1))
    we = calibration.worked_example(p, (o.n_thick, o.n_thin), second, inp.search.n_thick,
                                    inp.search.n_thin, other_inertia, truth_label,
                                    asm.design_margin)
    r["calibration"] = we.rows
    out.table("calibration_example", we.table, caption=(
        f"Calibration worked example: the {truth_label} taken as the truth, its amplitude and "
        f"natural frequency of {we.measured.label}"
        + (f" and the amplitude of {we.second.label}" if we.second else "")
        + " taken as measurements; M0 and I_O from each procedure, the set the recalibrated search "
        "picks, its predicted and its true amplitude. error_gain_*: the worst relative error of "
        "the result per unit relative error of every measurement."), show=True)
    zetas = [sdof.damping_ratio(p.I_O, c, chosen.k_eq)
             for c in air_damping_variants(inp, p.omega).values()]
    dmax_air = max(damping_reduction(chosen.beta, z) for z in zetas)

    # -- source, checks, figures
    source.compare_all(out, inp=inp, p=p, confs=confs, res=res, t=t_fig)
    checks.run_checks(out, inp=inp, p=p, res=res, confs=confs, t=t_fig)
    figures.draw_all(out, p=p, confs=confs, res=res, t=t_fig, wf=wf, fig34=fig34, named=named,
                     frf=frf, frf_cands=cands, z_frf=asm.zeta_frf,
                     f_alt=asm.drive_frequency_alt_Hz, f_min=inp.frf.f_min_Hz,
                     f_max=inp.frf.f_max_Hz, design=chart, design_margin=asm.design_margin,
                     chosen=chosen, su=su, stress=stress, sy=sy, se=se, rb=rb)
    verdicts.make_claims(out, p=p, r=r, chosen=chosen, we=we, dmax_air=dmax_air)
