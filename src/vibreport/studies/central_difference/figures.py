"""central_difference figures: every figure of the study, from tables and typed results.

:func:`draw_all` writes them through ``out.figure`` in the report's order; the
``fig_*`` functions build one figure each and can be called on their own.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .model import METHOD_LABELS, CaseRun, Reference
from .source import SOURCE_FIGURES
from .stability import LongRun

SOURCE_YLIM = (-0.25, 0.25)  # m, the axes of the source's Figures 2 and 3 (p. 52)


def _style():
    # run_study already applies the style; this keeps the figure functions styled
    # when they are called on their own (tests, notebooks)
    from vibreport.plotting import style_context

    return style_context()


def _plottable(y, limit: float = 1e100) -> np.ndarray:
    """``y`` with non-finite or astronomically large values (blown-up runs) masked as nan."""
    y = np.array(y, dtype=float)
    with np.errstate(invalid="ignore"):
        y[~(np.abs(y) <= limit)] = np.nan
    return y


def _dof_colors(n: int) -> list[str]:
    base = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"]
    return [base[i % len(base)] for i in range(n)]


def fig_response(run: CaseRun, t_fine, x_fine, printed_pts, source_fig):
    from matplotlib.lines import Line2D

    from vibreport.plotting import mark_source_value, new_figure

    fig, ax = new_figure(figsize=(7.0, 5.0))
    n = run.exact.shape[1]
    colors = _dof_colors(n)
    with _style():
        for d, col in enumerate(colors):
            ax.plot(t_fine, x_fine[:, d], color=col, lw=1.0, alpha=0.6)
            ax.plot(run.t, _plottable(run.source.x[:, d]), color=col, ls="-", marker="o", ms=3.5)
            ax.plot(run.t, _plottable(run.textbook.x[:, d]), color=col, ls="none", marker="s",
                    ms=4.5, mfc="none")
        for pts_t, pts_x in printed_pts:
            mark_source_value(ax, pts_t, pts_x, label=None)
        if source_fig:
            number, title, _, _ = source_fig
            ax.set_title(f"{number} (regenerated): {title}")
            ax.set_xlabel("time t (s)")  # the source's axis says "Time Step"; it is time
        else:
            ax.set_title(f"Displacement, case {run.case_id}, dt = {run.dt:g} s"
                         + ("" if run.stable else " (UNSTABLE: dt > dt_crit)"))
            ax.set_xlabel("time t (s)")
        ax.set_ylabel("Displacement x (m)")
        allx = np.concatenate([run.source.x.ravel(), run.textbook.x.ravel()])
        if np.all(np.isfinite(allx)) and np.max(np.abs(allx)) < SOURCE_YLIM[1]:
            ax.set_ylim(*SOURCE_YLIM)
            ax.set_yticks(np.arange(-0.25, 0.2501, 0.05))
        ax.set_xlim(0, run.t[-1])
        ax.axhline(0, color="0.5", lw=0.6)
        grey = "0.25"
        styles = [Line2D([], [], color=grey, lw=1.0, alpha=0.6, label="exact"),
                  Line2D([], [], color=grey, marker="o", ms=3.5,
                         label="central difference, source convention (as the source plots)"),
                  Line2D([], [], color=grey, ls="none", marker="s", ms=4.5, mfc="none",
                         label="central difference, textbook")]
        if printed_pts:
            styles.append(Line2D([], [], ls="none", marker="D", mfc="none", mec="black", ms=7,
                                 label="printed by the source (pp. 40-50)"))
        dofs = [Line2D([], [], color=col, lw=2, label=f"x{d + 1}")
                for d, col in enumerate(colors)]
        fig.legend(handles=styles + dofs, loc="outside lower center", ncol=2, fontsize=7)
    return fig


def fig_error(run: CaseRun):
    from vibreport.plotting import new_figure

    n = run.exact.shape[1]
    fig, axes = new_figure(n, 1, figsize=(7.0, 2.2 + 1.6 * n), sharex=True, squeeze=False)
    with _style(), np.errstate(invalid="ignore", over="ignore"):
        for d in range(n):
            ax = axes[d, 0]
            for method, style in (("source_convention", {"color": "#D55E00", "marker": "o"}),
                                  ("central_difference", {"color": "#0072B2", "marker": "s"}),
                                  ("newmark_average", {"color": "#009E73", "marker": "^"})):
                ax.plot(run.t, _plottable(run.x(method)[:, d] - run.exact[:, d]), ms=3,
                        label=METHOD_LABELS[method], **style)
            ax.plot(run.t, run.dt * run.exact_v[:, d], color="k", ls="--", lw=1.0,
                    label="dt * exact velocity (the one-step lead)")
            ax.axhline(0, color="0.5", lw=0.6)
            ax.set_ylabel(f"x{d + 1} - x{d + 1},exact (m)")
        axes[-1, 0].set_xlabel("time t (s)")
        axes[0, 0].set_title(f"Error against the exact solution, {run.case_id}, dt = {run.dt:g} s")
        axes[0, 0].legend(fontsize=7)
    return fig


def fig_convergence(conv: pd.DataFrame, orders: dict):
    from vibreport.plotting import new_figure

    fig, ax = new_figure()
    with _style():
        styles = {"central_difference": ("#0072B2", "s"), "source_convention": ("#D55E00", "o"),
                  "newmark_average": ("#009E73", "^")}
        for method, g in conv.groupby("method", sort=False):
            col, mk = styles[method]
            ax.loglog(g.dt_s, g.max_abs_error_m, color=col, marker=mk,
                      label=f"{METHOD_LABELS[method]} (order {orders[method]:.2f})")
        dts = np.sort(conv.dt_s.unique())
        ref = conv[conv.dt_s == dts[-1]].max_abs_error_m.min()
        for slope, ls in ((1, ":"), (2, "--")):
            ax.loglog(dts, ref * (dts / dts[-1]) ** slope * 0.5, color="0.4", ls=ls,
                      label=f"slope {slope} guide")
        ax.set_xticks(dts, [f"{d:g}" for d in dts], minor=False)
        ax.set_xticks([], minor=True)
        ax.tick_params(axis="x", labelrotation=30)
        ax.set_xlabel("time step dt (s)")
        ax.set_ylabel("max |x - x_exact| over grid and DOFs (m)")
        ax.set_title("Convergence against the exact solution")
        ax.legend(fontsize=7)
    return fig


def fig_stability(curve: pd.DataFrame, dt_crit: float, runs: list[CaseRun],
                  long_runs: list[LongRun]):
    from vibreport.plotting import new_figure

    fig, (a1, a2) = new_figure(1, 2, figsize=(10.0, 4.2))
    with _style():
        a1.plot(curve.dt_s, _plottable(curve.spectral_radius), color="#0072B2",
                label="central difference (with damping)")
        a1.axvline(dt_crit, color="#D55E00", ls="--",
                   label=f"dt_crit = 2/omega_max = {dt_crit:.6g} s")
        a1.axhline(1.0, color="0.4", lw=0.8)
        for run in runs:
            a1.plot(run.dt, run.rho, "o", ms=6, mfc="none", mec="k")
            a1.annotate(run.case_id, (run.dt, run.rho), textcoords="offset points",
                        xytext=(0, 8), fontsize=7, rotation=90, ha="center", va="bottom")
        a1.set_xlabel("time step dt (s)")
        a1.set_ylabel("spectral radius rho (per-step growth factor)")
        a1.set_title("Stability of central difference")
        a1.set_ylim(min(0.8, float(curve.spectral_radius.min()) * 0.98),
                    min(2.0, float(curve.spectral_radius.max()) * 1.02))
        a1.legend(fontsize=7, loc="upper left")
        a2.set_yscale("log")
        a2.set_ylim(1e-2, 1e8)
        with np.errstate(invalid="ignore"):
            for lr in long_runs:
                y = _plottable(np.max(np.abs(lr.history.x), axis=1), limit=1e9)
                y[~(y > 0)] = np.nan
                tag = "stable" if lr.stable else "unstable"
                a2.plot(lr.history.t, y, lw=0.8,
                        label=f"dt = {lr.dt:g} s ({lr.dt / dt_crit:.3f} dt_crit, {tag})")
        a2.axhline(1.0, color="0.4", lw=0.8, ls=":")
        a2.set_ylim(1e-2, 1e8)
        a2.set_xlabel("time t (s)")
        a2.set_ylabel("max over DOFs of |x| (m)")
        a2.set_title("Long runs, textbook central difference")
        a2.legend(fontsize=6)
    return fig


def fig_steady_state(curve: pd.DataFrame, sim: pd.DataFrame, dt_crit: float):
    from vibreport.plotting import new_figure

    fig, ax = new_figure()
    sim = sim[sim.basis == "simulation"]  # the markers are simulations, nothing else
    with _style():
        dt_hi = max([dt_crit * 1.15, *sim.dt_s])
        ax.axvspan(dt_crit, dt_hi, color="0.88", lw=0,
                   label=f"central difference unstable (dt > dt_cr = {dt_crit:.4g} s): "
                         "no steady state")
        n = curve.dof.max()
        for d, col in zip(range(1, n + 1), _dof_colors(n), strict=True):
            g = curve[curve.dof == d]
            ax.plot(g.dt_s, g.ratio_central_difference, color=col,
                    label=f"x{d} central difference (closed form)")
            ax.plot(g.dt_s, g.ratio_newmark_average, color=col, ls="--",
                    label=f"x{d} Newmark average acceleration (closed form)")
            for method, mk in (("central_difference", "o"), ("newmark_average", "^")):
                s = sim[(sim.dof == d) & (sim.method == method)]
                ax.plot(s.dt_s, s.amplitude_ratio, mk, color=col, mfc="none", ms=6)
        ax.plot([], [], "o", color="0.3", mfc="none",
                label="simulated, central difference (steady-state window)")
        ax.plot([], [], "^", color="0.3", mfc="none", label="simulated, Newmark")
        ax.axhline(1.0, color="0.4", lw=0.8)
        ax.set_xlim(0.0, dt_hi)
        ax.set_xlabel("time step dt (s)")
        ax.set_ylabel("steady-state amplitude |X_num| / |X_exact| (-)")
        ax.set_title("Steady-state amplitude against the time step")
        ax.legend(fontsize=7)
    return fig


def _peak_shift_text(peaks: list[dict]) -> str:
    """The resonance-peak shift of x1 per method and dt, in numbers (too small to see)."""
    ex = next(p for p in peaks if p["method"] == "exact")
    w0 = ex["omega_peak_rad_s"]
    if not ex.get("is_peak", True):
        return "No resonance peak of x1 in the swept band."
    parts = [f"{METHOD_LABELS[p['method']].split(',')[0]} at dt = {p['dt_s']:g} s "
             f"{p['omega_peak_rad_s']:.3f} rad/s ({100 * p['shift']:+.2f} %)"
             for p in peaks if p["method"] != "exact"]
    return (f"Resonance peak of x1: exact {w0:.3f} rad/s; " + "; ".join(parts)
            + ". Shifts this small do not show on the axis drawn.")


def fig_energy(energy: pd.DataFrame, case_id: str):
    from vibreport.plotting import new_figure

    fig, (a1, a2) = new_figure(2, 1, figsize=(7.0, 5.5), sharex=True)
    g = energy[(energy.case == case_id) & (energy.method == "central_difference")]
    with _style():
        a1.plot(g.t_s, g.input_work_J, label="input work")
        a1.plot(g.t_s, g.dissipated_J, label="dissipated")
        a1.plot(g.t_s, g.stored_energy_J, label="stored H (kinetic + potential, discrete)")
        a1.set_ylabel("energy (J)")
        a1.set_title(f"Discrete energy balance, textbook central difference, {case_id}")
        a1.legend(fontsize=7)
        a2.plot(g.t_s, g.residual_J, color="k", lw=0.8)
        a2.set_ylabel("residual (J)")
        a2.set_xlabel("time t (s)")
    return fig


def fig_sdof(free: pd.DataFrame, wn: float):
    from vibreport.plotting import new_figure

    ics = free[["x0_m", "v0_m_s"]].drop_duplicates().to_numpy()
    fig, axes = new_figure(1, len(ics), figsize=(5.0 * len(ics), 4.0), squeeze=False)
    with _style():
        for ax, (x0, v0) in zip(axes[0], ics, strict=True):
            scale, ylab = (x0, "x / x0 (-)") if x0 != 0 else (v0 / wn, "x omega_n / v0 (-)")
            sel = free[(free.x0_m == x0) & (free.v0_m_s == v0) & (free.method == "exact")]
            for zeta, g in sel.groupby("zeta"):
                ax.plot(g.t_s, g.x_m / scale, label=f"zeta = {zeta:g}")
            ax.axhline(0, color="0.5", lw=0.6)
            ax.set_xlabel("time t (s)")
            ax.set_ylabel(ylab)
            ax.set_title(f"SDOF free vibration, x0 = {x0:g} m, v0 = {v0:g} m/s")
            ax.legend(fontsize=7)
    return fig


def fig_frequency_response(fr: pd.DataFrame, omega_f: float):
    from vibreport.plotting import new_figure

    n = int(fr.dof.max())
    fig, axes = new_figure(n, 1, figsize=(7.0, 2.0 + 1.8 * n), sharex=True, squeeze=False)
    dashes = ["--", ":", "-."]
    with _style():
        for d in range(1, n + 1):
            ax = axes[d - 1, 0]
            g = fr[fr.dof == d]
            ex = g[g.method == "exact"]
            ax.semilogy(ex.omega_rad_s, ex.amplitude_m, color="k", lw=1.6, label="exact")
            for k, dt in enumerate(sorted(g[g.method != "exact"].dt_s.unique())):
                for method, col in (("central_difference", "#0072B2"),
                                    ("newmark_average", "#009E73")):
                    h = g[(g.method == method) & (g.dt_s == dt)]
                    ax.semilogy(h.omega_rad_s, h.amplitude_m, color=col,
                                ls=dashes[k % len(dashes)],
                                label=f"{METHOD_LABELS[method]}, dt = {dt:g} s")
            ax.axvline(omega_f, color="#D55E00", lw=0.8, label=f"load frequency {omega_f:g} rad/s")
            ax.set_ylabel(f"steady amplitude |X{d}| (m)")
        axes[-1, 0].set_xlabel("load circular frequency omega_f (rad/s)")
        axes[0, 0].set_title("Frequency response: exact and discrete steady states")
        axes[0, 0].legend(fontsize=6)
    return fig



# --------------------------------------------------------------------------- all figures


def draw_all(out, *, runs: list[CaseRun], ref: Reference, source_applicable: bool,
             conv: pd.DataFrame, orders: dict, stability_curve: pd.DataFrame, dt_crit: float,
             long_runs: list[LongRun], energy: pd.DataFrame, ss_curve: pd.DataFrame,
             ss_sim: pd.DataFrame, fr: pd.DataFrame, omega_f: float, sdof_free: pd.DataFrame,
             wn: float, m_car: float, k_car: float, peaks: list[dict]) -> None:
    """Every figure of the study through ``out.figure``, in the report's order."""
    from .source import printed_points

    for run in runs:
        src_fig = SOURCE_FIGURES.get(run.case_id)
        if src_fig and not (math.isclose(run.dt, src_fig[3]) and source_applicable):
            src_fig = None
        pts = printed_points(out.printed, run) if src_fig else []
        out.figure(f"response_{run.case_id}", fig_response(run, ref.t, ref.x, pts, src_fig),
                   caption=(f"{src_fig[0]} of the source regenerated ({src_fig[1]}): "
                            if src_fig else f"Case {run.case_id}: ")
                   + f"dt = {run.dt:g} s, source convention (lines with dots), textbook "
                     "central difference (open squares) and the exact solution (thin lines)"
                   + ("; diamonds are the values the source prints." if pts else ".")
                   + ("" if run.stable else " dt is above the stability limit: the run grows."),
                   data=["response", "exact_fine"])
        out.figure(f"error_{run.case_id}", fig_error(run),
                   caption=f"Error against the exact solution, {run.case_id} (dt = {run.dt:g} s). "
                           "The source convention's error follows dt times the velocity.",
                   data=["response", "exact_fine"])
    out.figure("convergence", fig_convergence(conv, orders),
               caption="Log-log convergence with slope-1 and slope-2 guides.", data=["convergence"])
    out.figure("stability", fig_stability(stability_curve, dt_crit, runs, long_runs),
               caption="Left: spectral radius of the central-difference amplification matrix; "
                       "it passes 1 at dt_crit = 2/omega_max, whatever the damping. Right: "
                       "long runs around the limit; above it the solution grows without "
                       "bound, slowly just above the limit.",
               data=["stability_curve", "stability_histories"])
    out.figure("energy", fig_energy(energy, runs[0].case_id),
               caption="Energy balance of the textbook run; the residual is round-off.",
               data=["energy"])
    out.figure("steady_state", fig_steady_state(ss_curve, ss_sim, dt_crit),
               caption="Steady-state amplitude ratio against dt at the configured load "
                       "frequency: central difference overestimates and Newmark average "
                       "acceleration underestimates here, both by O(dt^2), because the load is "
                       "above the resonance (below it the signs reverse). Markers: simulations; "
                       f"grey: dt > dt_cr = {dt_crit:.4g} s, where central difference is "
                       "unstable and has no steady state.",
               data=["steady_state_curve", "steady_state"])
    out.figure("frequency_response", fig_frequency_response(fr, omega_f),
               caption="Frequency response. Central difference sees the load at the lower "
                       "frequency (2/dt) sin(omega_f dt/2), so its resonance peak appears at a "
                       "higher load frequency; Newmark sees (2/dt) tan(omega_f dt/2) and the "
                       f"opposite shift. {_peak_shift_text(peaks)}", data=["frequency_response"])
    out.figure("sdof_regimes", fig_sdof(sdof_free, wn),
               caption=f"SDOF free vibration with the car spring k = {k_car:g} N/m and the assumed "
                       f"mass m = {m_car:g} kg for each damping ratio (closed form).",
               data=["sdof_free_response"])
