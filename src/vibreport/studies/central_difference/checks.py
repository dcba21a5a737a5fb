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
               energy_rel: dict, ss_sim: pd.DataFrame, car: SdofResult,
               vconv: pd.DataFrame | None = None, shift: pd.DataFrame | None = None) -> None:
    """Every check of the study, in order."""
    convergence_checks(out, s, conv, orders, vorders, ref, vconv, shift)
    exact_checks(out, s, runs, ref)
    stability_checks(out, s, long_runs)
    for (case_id, method), value in energy_rel.items():
        out.check(f"energy_{case_id}_{method}", f"discrete energy identity, {case_id}, "
                  f"{METHOD_LABELS[method]}: max |residual| / energy scale", 0.0, value, 1e-10)
    steady_state_checks(out, ss_sim)
    sdof_checks(out, car)


#: an order tolerance never reaches half an order: a scheme of the wrong order still fails
ORDER_TOL_CAP = 0.45


def order_tolerance(dts, errors, expected: float, floor: float = 0.05) -> float:
    """Tolerance of a fitted convergence order from the data's own pre-asymptotic spread.

    With ``e = C dt^p (1 + D dt^q + ...)`` the local orders of successive halvings approach
    ``p``, each deviation smaller than the previous by ``r^q`` (``r`` the dt ratio; ``q = 1``
    taken, the slowest approach). The distance of the fit from the asymptote is estimated
    as ``|p_fit - p_last| + |p_prev - p_last| / (r - 1)``; the tolerance is ``floor`` (the
    spec's criterion in the asymptotic range) plus twice that estimate, at most
    ``ORDER_TOL_CAP``. A wrong order stays wrong: its local orders settle on their own
    value, so the estimate stays small.
    """
    dts, errors = np.asarray(dts, float), np.asarray(errors, float)
    order = np.argsort(dts)[::-1]
    dts, errors = dts[order], errors[order]
    if len(dts) < 3 or not (np.all(np.isfinite(errors)) and np.all(errors > 0)):
        return floor
    local = np.log(errors[:-1] / errors[1:]) / np.log(dts[:-1] / dts[1:])
    r = float(dts[-2] / dts[-1])
    p_fit = fitted_order(dts, errors)
    est = abs(p_fit - local[-1]) + abs(local[-2] - local[-1]) / max(r - 1.0, 1e-12)
    return min(floor + 2.0 * est, ORDER_TOL_CAP)


def convergence_checks(out, s: Setup, conv: pd.DataFrame, orders: dict[str, float],
                       vorders: dict[str, float], ref: Reference,
                       vconv: pd.DataFrame | None = None,
                       shift: pd.DataFrame | None = None) -> None:
    """Fitted orders of displacement and velocity (tolerance from the local orders), and the
    small-dt error of the source's system (pinned: a number for the default inputs)."""
    dts = s.chk.convergence_dt
    small = sorted(dts)[: min(4, len(dts))]

    def tol(table, column, method, expected):
        g = table[(table.method == method) & table.dt_s.isin(small)]
        return order_tolerance(g.dt_s, g[column], expected)

    for method, expected in (("central_difference", 2.0), ("source_convention", 1.0),
                             ("newmark_average", 2.0)):
        # the source convention's error is the textbook error (order 2) plus the early-load
        # error (order 1): its order against the exact solution is 1 only where the second
        # dominates, as for the source's system from rest; elsewhere see order_source_shift
        pin = (["system", "load", "initial_conditions", "cases", "checks.convergence_dt"]
               if method == "source_convention" else None)
        out.check(f"order_{method}", f"fitted convergence order of {METHOD_LABELS[method]} "
                  f"over dt = {', '.join(f'{d:g}' for d in small)} s (tolerance: 0.05 plus "
                  "the local orders' distance from the asymptote)", expected,
                  orders[method], tol(conv, "max_abs_error_m", method, expected),
                  pinned_to=pin)
    if shift is not None and len(shift) and float(shift.max_abs_difference_m.max()) > 0:
        g = shift[shift.dt_s.isin(small)]
        out.check("order_source_shift", "fitted order of the source convention's deviation "
                  "from the textbook scheme, max |x_src - x_cd| (the load one step early: "
                  "order 1 for any system and start)", 1.0,
                  fitted_order(g.dt_s, g.max_abs_difference_m),
                  order_tolerance(g.dt_s, g.max_abs_difference_m, 1.0))
    for method, order in vorders.items():
        t = tol(vconv, "max_abs_error_m_s", method, 2.0) if vconv is not None else 0.05
        out.check(f"velocity_order_{method}", f"fitted convergence order of the velocity, "
                  f"{METHOD_LABELS[method]} (tolerance: 0.05 plus the local orders' distance "
                  "from the asymptote)", 2.0, order, t)
    cd_small = conv[(conv.method == "central_difference") & (conv.dt_s == small[0])]
    out.check("cd_error_small", f"textbook central-difference max error at dt = {small[0]:g} s "
              "relative to the peak exact |x| (the spec's bound for the source's system)", 0.0,
              float(cd_small.max_abs_error_m.iloc[0]) / ref.peak, 1e-3,
              pinned_to=["system", "load", "initial_conditions", "cases",
                         "checks.convergence_dt"])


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
    """Each simulated steady-state amplitude against the discrete closed form.

    The tolerance is the fit's own error bound: the free part left in the window (its
    start size decayed by the spectral radius of the method per step, see
    :func:`.steady_state.simulate_steady`) times the fit's gain, plus round-off.
    """
    closed = ss_sim[ss_sim.basis == "closed_form"].set_index(["method", "dt_s", "dof"])
    for row in ss_sim[ss_sim.basis == "simulation"].itertuples():
        cf = closed.loc[(row.method, row.dt_s, row.dof), "amplitude_m"]
        out.check(f"steady_{row.method}_dt_{row.dt_s:g}_x{row.dof}",
                  f"simulated steady-state amplitude of x{row.dof}, {METHOD_LABELS[row.method]}, "
                  f"dt = {row.dt_s:g} s, harmonic fit over {row.window_start_s:.4g}-"
                  f"{row.window_end_s:.4g} s, against the discrete closed form (m); tolerance: "
                  f"transient left <= {row.transient_left_bound_m:.2e} m (decay "
                  f"{row.free_decay_per_step:.6g} per step) times the fit gain", cf,
                  row.amplitude_m, row.error_bound_m)


def sdof_checks(out, car: SdofResult) -> None:
    """SDOF: convergence order, the closed form against solve_ivp, no crossing when overdamped."""
    for fc in car.cases:
        M, C, K = np.array([[car.m]]), np.array([[fc.c]]), np.array([[car.k]])
        x0, v0, zeta, label, cid = fc.x0, fc.v0, fc.zeta, fc.label, fc.cid
        xe = fc.x_exact
        if max(abs(x0), abs(v0)) > 0:
            out.check(f"sdof_order_{cid}", f"SDOF textbook central difference, {label}: "
                      "fitted convergence order", 2.0, fitted_order(car.dt, fc.errors),
                      order_tolerance(car.dt, fc.errors, 2.0))
            x_ivp = linear.solve_ivp_reference(M, C, K, lambda t: np.zeros(1), [x0], [v0],
                                               fc.t_fine)[:, 0]
            out.check(f"sdof_closed_form_{cid}", f"SDOF closed form against solve_ivp "
                      f"DOP853, {label}: max |difference| relative to max |x|", 0.0,
                      float(np.max(np.abs(x_ivp - xe)) / np.max(np.abs(xe))), 1e-9)
        if zeta >= 1 and v0 == 0 and x0 != 0:
            out.check(f"sdof_no_crossing_{cid}", f"{label}: critically/over-damped release "
                      "never crosses zero (min of x/x0, clipped at 0)", 0.0,
                      min(0.0, float(np.min(xe / x0))), 0.0)

