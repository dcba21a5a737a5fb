"""central_difference checks: orders, a second method, closed forms, limits (``out.check``).

:func:`run_checks` records every independent check of the study in the order of
the report's checks table.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from vibreport.numerics import linear

from .model import METHOD_LABELS, CaseRun, Reference, Setup, fitted_order
from .sdof_car import SdofResult
from .stability import LongRun, dt_at_unit_rho


def run_checks(out, *, s: Setup, runs: list[CaseRun], ref: Reference, conv: pd.DataFrame,
               orders: dict[str, float], vorders: dict[str, float], long_runs: list[LongRun],
               energy_rel: dict, ss_sim: pd.DataFrame, car: SdofResult) -> None:
    """Every check of the study, in order."""
    convergence_checks(out, s, conv, orders, vorders, ref)
    exact_checks(out, s, runs, ref)
    stability_checks(out, s, long_runs)
    for (case_id, method), value in energy_rel.items():
        out.check(f"energy_{case_id}_{method}", f"discrete energy identity, {case_id}, "
                  f"{METHOD_LABELS[method]}: max |residual| / energy scale", 0.0, value, 1e-10)
    steady_state_checks(out, ss_sim)
    sdof_checks(out, car)


def convergence_checks(out, s: Setup, conv: pd.DataFrame, orders: dict[str, float],
                       vorders: dict[str, float], ref: Reference) -> None:
    """Fitted orders of displacement and velocity, and the small-dt error."""
    dts = s.chk.convergence_dt
    small = sorted(dts)[: min(4, len(dts))]
    for method, expected in (("central_difference", 2.0), ("source_convention", 1.0),
                             ("newmark_average", 2.0)):
        out.check(f"order_{method}", f"fitted convergence order of {METHOD_LABELS[method]} "
                  f"over dt = {', '.join(f'{d:g}' for d in small)} s", expected,
                  orders[method], 0.05)
    for method, order in vorders.items():
        out.check(f"velocity_order_{method}", f"fitted convergence order of the velocity, "
                  f"{METHOD_LABELS[method]}", 2.0, order, 0.05)
    cd_small = conv[(conv.method == "central_difference") & (conv.dt_s == small[0])]
    out.check("cd_error_small", f"textbook central-difference max error at dt = {small[0]:g} s "
              "relative to the peak exact |x|", 0.0,
              float(cd_small.max_abs_error_m.iloc[0]) / ref.peak, 1e-3)


def exact_checks(out, s: Setup, runs: list[CaseRun], ref: Reference) -> None:
    """The exact solution against solve_ivp; the exact one-step lead of the source convention."""
    sys_ = s.sys
    x_ivp = linear.solve_ivp_reference(sys_.M, sys_.C, sys_.K, sys_.load, sys_.x0, sys_.v0,
                                       ref.t)
    out.check("exact_vs_solve_ivp", "matrix-exponential exact solution against solve_ivp "
              "DOP853 (rtol 1e-13), max |difference| relative to peak |x|", 0.0,
              float(np.max(np.abs(x_ivp - ref.x))) / ref.peak, 1e-9)
    if np.any(sys_.x0) or np.any(sys_.v0):
        return  # the identity needs x(dt) = 0 of the textbook scheme, i.e. a start from rest
    for run in runs:
        with np.errstate(invalid="ignore"):
            shift = np.max(np.abs(run.source.x[:-1] - run.textbook.x[1:]))
        out.check(f"one_step_lead_{run.case_id}", "source convention equals textbook central "
                  "difference one step later, x_src(t_n) = x_cd(t_n+1), max |difference| "
                  "relative to peak |x|", 0.0, float(shift) / ref.peak, 1e-12)


def stability_checks(out, s: Setup, long_runs: list[LongRun]) -> None:
    """dt_crit two ways; the growth of each unstable long run against the spectral radius."""
    dt_crit = s.dt_crit
    out.check("dt_crit", "dt at which the amplification-matrix spectral radius exceeds 1 "
              "(bisection) against 2/omega_max from the eigenvalues of M^-1 K (s)",
              dt_crit, dt_at_unit_rho(s.sys, dt_crit), 1e-8, rel=True)
    for lr in long_runs:
        if lr.stable:
            continue
        out.check(f"growth_dt_{lr.dt:g}", f"dt = {lr.dt:g} s above the limit: observed "
                  "per-step growth of the free part of the long run against the spectral "
                  "radius", lr.rho, lr.observed_growth, 1e-3, rel=True)


def steady_state_checks(out, ss_sim: pd.DataFrame) -> None:
    """Each simulated steady-state amplitude against the discrete closed form."""
    closed = ss_sim[ss_sim.basis == "closed_form"].set_index(["method", "dt_s", "dof"])
    for row in ss_sim[ss_sim.basis == "simulation"].itertuples():
        cf = closed.loc[(row.method, row.dt_s, row.dof), "amplitude_m"]
        out.check(f"steady_{row.method}_dt_{row.dt_s:g}_x{row.dof}",
                  f"simulated steady-state amplitude of x{row.dof}, {METHOD_LABELS[row.method]}, "
                  f"dt = {row.dt_s:g} s, against the discrete closed form (m)", cf,
                  row.amplitude_m, 1e-3, rel=True)


def sdof_checks(out, car: SdofResult) -> None:
    """SDOF: convergence order, the closed form against solve_ivp, no crossing when overdamped."""
    for fc in car.cases:
        M, C, K = np.array([[car.m]]), np.array([[fc.c]]), np.array([[car.k]])
        x0, v0, zeta, label, cid = fc.x0, fc.v0, fc.zeta, fc.label, fc.cid
        xe = fc.x_exact
        if max(abs(x0), abs(v0)) > 0:
            out.check(f"sdof_order_{cid}", f"SDOF textbook central difference, {label}: "
                      "fitted convergence order", 2.0, fitted_order(car.dt, fc.errors), 0.05)
            x_ivp = linear.solve_ivp_reference(M, C, K, lambda t: np.zeros(1), [x0], [v0],
                                               fc.t_fine)[:, 0]
            out.check(f"sdof_closed_form_{cid}", f"SDOF closed form against solve_ivp "
                      f"DOP853, {label}: max |difference| relative to max |x|", 0.0,
                      float(np.max(np.abs(x_ivp - xe)) / np.max(np.abs(xe))), 1e-9)
        if zeta >= 1 and v0 == 0 and x0 != 0:
            out.check(f"sdof_no_crossing_{cid}", f"{label}: critically/over-damped release "
                      "never crosses zero (min of x/x0, clipped at 0)", 0.0,
                      min(0.0, float(np.min(xe / x0))), 0.0)

