"""central_difference pipeline: the study's order of work (it only wires the modules)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from . import checks, figures, model, sdof_car, source, stability, steady_state, verdicts
from .inputs import Inputs


def execute(inp: Inputs, out) -> None:
    """Compute, write the tables, compare with the source, check, draw, summarise."""
    s = model.Setup.of(inp)
    sys_, chk, r = s.sys, s.chk, out.results

    # -- compute
    system, system_results = model.system_table(s)
    runs, ref = model.case_runs(s)
    dts = chk.convergence_dt
    conv, orders = model.convergence(sys_, s.exact, dts, ref.t_max, s.nm)
    vconv, vorders = model.velocity_convergence(sys_, s.exact, dts, ref.t_max, s.nm)
    shift = model.source_shift_convergence(sys_, dts, ref.t_max)
    long_runs = [stability.long_run(sys_, dt, chk.stability_t_end) for dt in chk.stability_dt]
    curve = stability.rho_curve(sys_, s.dt_crit, runs, long_runs)
    energy, energy_rel = model.energy_table(sys_, runs)
    ss_sim, ss_curve, sweep = steady_state.steady_state(sys_, s.exact, chk, s.cases, s.dt_crit,
                                                        ref.t_max, s.nm)
    fr = steady_state.frequency_response(s)
    peaks = steady_state.resonance_peaks(sys_, fr)
    car = sdof_car.analyse(inp.sdof_car)

    # -- tables, with the source comparison after the system table
    r.update(system_results)
    out.table("system", system,
              caption="Undamped natural frequencies (by mode) and the exact steady-state amplitude "
                      "and phase relative to sin(omega t) (by DOF).")
    lam = np.asarray(system_results["state_eigenvalues_real"]) + 1j * np.asarray(
        system_results["state_eigenvalues_imag"])
    out.table("damped_modes", model.damped_modes_table(lam),
              caption="Damped modes: eigenvalues of the state matrix [[0, I], [-M^-1 K, "
                      "-M^-1 C]]. The undamped frequencies above set the stability limit; the "
                      "resonance seen in the frequency response is the oscillating pair, and a "
                      "pair of real roots is a mode that is overdamped and never rings.")
    replay, source_results = source.compare_all(sys_, out)
    r.update(source_results)
    if len(replay):
        out.table("source_replay", replay,
                  caption="Each printed step quantity against the full double-precision chain "
                          "and against a replay of that step from the source's own printed "
                          "predecessors and rounded P^-1 (locates the hand slips).", show=False)
    out.table("response", model.response_table(runs),
              caption="Displacements at the grid points t_n = n dt of every case: source "
                      "convention, textbook central difference, Newmark average acceleration, "
                      "exact.", show=False)
    out.table("exact_fine", model.exact_fine_table(s.exact, ref.t),
              caption="Exact solution on a 1001-point grid (matrix exponential plus harmonic "
                      "particular solution).", show=False)
    out.table("convergence", conv,
              caption=f"Max error over the grid points in [0, {ref.t_max:g}] s and all DOFs.")
    out.table("velocity_convergence", vconv, caption="Max velocity error: centred "
              "central-difference velocities (x_n+1 - x_n-1)/(2 dt) at t_0..t_N-1 and Newmark's "
              f"integrated velocities, grid points in [0, {ref.t_max:g}] s, all DOFs.")
    out.table("source_shift_convergence", shift, caption="Max |x_src - x_cd| over the grid "
              f"points in [0, {ref.t_max:g}] s: the deviation of the source's convention from "
              "the textbook scheme (first order in dt).", show=False)
    out.table("stability", stability.stability_table(runs, long_runs, s.dt_crit),
              caption="Spectral radius (per-step growth factor) of each case and stability run.")
    out.table("stability_long_run", stability.long_run_table(long_runs),
              caption="Summary of the long stability runs: growth rate ln(rho)/dt of the free "
                      "part (negative: it decays), the largest finite |x|, and whether the run "
                      "overflowed or exceeded 1 m.")
    out.table("stability_growth", stability.growth_table(long_runs),
              caption="Unstable long runs whose growth was measured: observed per-step growth "
                      "of the free part against the spectral radius, e-folding time and the "
                      "first time |x| exceeds 1 m (the run's end where exceeds_1m is false).")
    out.table("stability_curve", curve, caption="Spectral radius against dt.", show=False)
    out.table("stability_histories", stability.histories_table(long_runs),
              caption="Long-run displacements (textbook central difference).", show=False)
    out.table("energy", energy, caption="Discrete energy identity of central difference: "
              "stored energy, input work, dissipation and the residual (J).", show=False)
    out.table("steady_state", ss_sim,
              caption="Steady-state amplitude per DOF: discrete closed form and simulated "
                      "(harmonic fit over the window of each row: "
                      + ("configured" if chk.steady_state_window else
                         "auto, from the decay per step of each method's free solution")
                      + "), against the exact amplitude; error_bound_m is the transient left "
                      "in the window times the fit's gain (the check's tolerance). A step that "
                      "is unstable and has no steady state is left out, and so is a simulation "
                      "whose transient cannot decay within the record.")
    out.table("steady_state_curve", ss_curve, caption="Closed-form discrete amplitude ratios.",
              show=False)
    out.table("dt_sweep", sweep, caption="Time-step sweep: stability, max error on the "
              f"[0, {ref.t_max:g} s] grid (over the finite part of a run that overflowed), "
              "positive peak of x1, steady-state amplitude error of x1 from the closed form "
              "(a steady state an unstable step never reaches).")
    out.table("frequency_response", fr, caption="Steady-state amplitude per DOF against the "
              "load frequency: exact, and the discrete closed forms at each stable case dt.",
              show=False)
    m, k = inp.sdof_car.m, inp.sdof_car.k_spring
    out.table("sdof_properties", pd.DataFrame(car.properties,
                                              columns=["quantity", "value", "unit"]),
              caption=f"SDOF car properties, k = {k:g} N/m and the ASSUMED mass m = {m:g} kg.")
    out.table("sdof_free_response", car.free, caption="SDOF free response: closed form and "
              "textbook central difference.", show=False)
    out.table("sdof_convergence", car.convergence,
              caption=f"SDOF central-difference max error on [0, {car.t_end:g}] s.")

    # -- checks and figures
    checks.run_checks(out, s=s, runs=runs, ref=ref, conv=conv, orders=orders, vorders=vorders,
                      long_runs=long_runs, energy_rel=energy_rel, ss_sim=ss_sim, car=car,
                      vconv=vconv, shift=shift)
    figures.draw_all(out, runs=runs, ref=ref, source_applicable=r["source_applicable"],
                     conv=conv, orders=orders, stability_curve=curve, dt_crit=s.dt_crit,
                     long_runs=long_runs, energy=energy, ss_curve=ss_curve, ss_sim=ss_sim, fr=fr,
                     peaks=peaks,
                     omega_f=sys_.omega, sdof_free=car.free, wn=car.wn, m_car=m, k_car=k)

    # -- scalar results
    r["cases"] = {run.case_id: model.case_summary(run) for run in runs}
    r["x1_exact_peak_m"] = float(np.max(ref.x[:, 0]))
    r["orders"] = orders
    r["order_fit_dt_s"] = sorted(dts)[: min(4, len(dts))]
    r["velocity_orders"] = vorders
    r["unstable_runs"] = [{
        "dt_s": lr.dt, "rho": lr.rho, "e_folding_s": lr.dt / math.log(lr.rho),
        "t_first_above_1m_s": lr.t_first_above_1m, "max_abs_x_m": lr.max_abs_x}
        for lr in long_runs if not lr.stable]
    r["energy_relative_residual_max"] = max(energy_rel.values())
    r["steady"] = steady_state.steady_summary(ss_sim, s.cases)
    r["sweep"] = sweep.to_dict(orient="records")
    r["resonance_peaks"] = peaks
    w_peak = next(p["omega_peak_rad_s"] for p in peaks if p["method"] == "exact")
    r["below_resonance"] = steady_state.error_below_resonance(
        sys_, w_peak, sorted({float(c.dt) for c in s.cases}))
    r["dt_for_1pct_steady_error_s"] = steady_state.dt_for_steady_error(sys_, s.dt_crit, 0.01)
    r["early_time"] = model.early_time(runs, s.exact)
    r["sdof"] = {q: v for q, v, _ in car.properties}
    verdicts.make_claims(out, sys_, r, [c.id for c in s.cases], long_runs=long_runs, car=car)
