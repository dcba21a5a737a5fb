"""tuned_mass_dampers figures: every figure, built from the study's tables and typed inputs."""

from __future__ import annotations

import numpy as np
import pandas as pd

from vibreport.plotting import mark_source_value, new_figure

from .inputs import Inputs
from .linear_charts import Fig3Data

COLORS = {"none": "0.3", "linear": "tab:blue", "v2": "tab:red", "friction": "tab:green"}
NAMES = {"none": "no TMD", "linear": "linear TMD", "v2": "V² TMD", "friction": "friction TMD"}


def fig2(chart: pd.DataFrame, mu: float, f_opt: float, norm: str):
    """zeta_e (upper) and R (lower) against f, one curve per zeta2."""
    fig, (ax1, ax2) = new_figure(2, 1, sharex=True, figsize=(7.0, 6.5))
    for z, g in chart.groupby("zeta2", sort=True):
        ax1.plot(g["f"], g["zeta_e"], label=f"ζ₂ = {z:g}")
        ax2.plot(g["f"], g["R"], label=f"ζ₂ = {z:g}")
    for ax in (ax1, ax2):
        ax.axvline(f_opt, color="k", ls="--", lw=0.8, label=f"H2 optimum f = {f_opt:.4f}")
        ax.axvline(1 / (1 + mu), color="k", ls=":", lw=0.8, label=f"1/(1+μ) = {1 / (1 + mu):.4f}")
        ax.grid(True, alpha=0.3)
    mark_source_value(ax1, [1 / (1 + mu)], [np.sqrt(mu) / 4], label="source rule ζₑ = √μ/4")
    mark_source_value(ax2, [1 / (1 + mu)], [1 / np.sqrt(2 * mu)], label="source rule R = 1/√(2μ)")
    ax1.set_ylabel("added damping ζₑ (-)")
    ax2.set_ylabel("rms ratio R = σᵣ/σ₁ (-)")
    ax2.set_xlabel("tuning ratio f = ω_O/Ω_O (-)")
    ax1.set_title(f"Fig. 2: linear TMD, μ = {mu:g}, ζ₁ = 0 (ζ₂ {norm}-normalised)")
    ax1.legend(fontsize=7, ncol=2)
    return fig


def fig3(chart: pd.DataFrame, maxima: pd.DataFrame, den_hartog: pd.DataFrame, log: bool,
         norm: str):
    """zeta_e and R against zeta2 at f = 1/(1+mu), one curve per mu; maxima marked."""
    fig, (ax1, ax2) = new_figure(2, 1, sharex=True, figsize=(7.0, 6.5))
    for i, (mu, g) in enumerate(chart.groupby("mu", sort=True)):
        c = f"C{i}"
        ax1.plot(g["zeta2"], g["zeta_e"], color=c, label=f"μ = {mu:g}")
        ax2.plot(g["zeta2"], g["R"], color=c, label=f"μ = {mu:g}")
        m = maxima[maxima["mu"] == mu]
        # larger than the source's diamonds, which sit at the same point, and drawn above them
        ax1.plot(m["zeta2"], m["zeta_e"], "o", color=c, mfc="none", ms=12, mew=1.4, zorder=6,
                 label="maximum ζₑ (exact)" if i == 0 else None)
        ax2.plot(m["zeta2"], m["R"], "o", color=c, mfc="none", ms=12, mew=1.4, zorder=6)
    d = den_hartog
    ax1.plot(d["zeta2"], d["zeta_e"], "x", color="k", label="Den Hartog (harmonic) optimum")
    mark_source_value(ax1, maxima["zeta2_rule"], maxima["zeta_e_rule"],
                      label="source rule ζ₂ = √μ/2, ζₑ = √μ/4")
    mark_source_value(ax2, maxima["zeta2_rule"], maxima["R_rule"], label="source rule R = 1/√(2μ)")
    for ax in (ax1, ax2):
        if log:
            ax.set_xscale("log")
        ax.grid(True, which="both", alpha=0.3)
    ax1.set_ylabel("added damping ζₑ (-)")
    ax2.set_ylabel("rms ratio R (-)")
    ax2.set_xlabel(f"TMD damping ζ₂ ({norm} normalisation) (-)")
    ax1.set_title("Fig. 3: performance at f = 1/(1+μ); ○ = maximum ζₑ = √μ/4")
    ax1.legend(fontsize=7)
    return fig


def response_figure(title: str, mc: pd.DataFrame, lin: pd.DataFrame, basis: str,
                    markers_at: list[float] | None, marks: list[tuple[float, str]],
                    source_points: list[tuple[float, float, float]] | None = None,
                    mc_other: pd.DataFrame | None = None):
    """Peak acceleration (upper) and peak TMD motion (lower) against a_ref (Figs 4 and 6).

    ``mc``: rows of monte_carlo.csv of one case and basis; ``lin``: the linearised
    curves; ``markers_at``: draw the linearised values only at these levels (Fig. 6);
    ``mc_other``: the other calibration basis, drawn thin and dash-dotted.
    """
    fig, (ax1, ax2) = new_figure(2, 1, sharex=True, figsize=(7.0, 7.0))
    amax = float(mc["aref_mg"].max())
    ax1.plot([0, amax], [0, amax], color=COLORS["none"], lw=1, label="no TMD (a = a_ref)")
    for kind in ("linear", "v2", "friction"):
        s = mc[mc["damper"] == kind].sort_values("aref_mg")
        if s.empty:
            continue
        c = COLORS[kind]
        ax1.errorbar(s["aref_mg"], s["a_peak_mg"], yerr=s["a_peak_ci_mg"], fmt="o-", color=c,
                     ms=4, capsize=2, label=f"{NAMES[kind]}, simulation")
        ax2.errorbar(s["aref_mg"], s["xr_peak_m"], yerr=s["xr_peak_ci_m"], fmt="o-", color=c,
                     ms=4, capsize=2, label=f"{NAMES[kind]}, simulation")
        if mc_other is not None and not mc_other.empty:
            o = mc_other[mc_other["damper"] == kind].sort_values("aref_mg")
            other = "Gaussian" if basis == "sample_max" else "sample-max"
            for ax, col in ((ax1, "a_peak_mg"), (ax2, "xr_peak_m")):
                ax.plot(o["aref_mg"], o[col], "-.", color=c, lw=0.9, alpha=0.8,
                        label=f"{NAMES[kind]}, simulation ({other} basis)")
        li = lin[lin["damper"] == kind].sort_values("aref_mg")
        if markers_at:
            li = li[np.isin(li["aref_mg"], markers_at)]
            for ax, col in ((ax1, "a_hat_mg"), (ax2, "xr_hat_m")):
                ax.plot(li["aref_mg"], li[col], "s", color=c, mfc="none", ms=8,
                        label=f"{NAMES[kind]}, linearised")
        else:
            ls = ":" if kind == "linear" else "--"
            lab = "linear theory (source method)" if kind == "linear" else "linearised"
            for ax, col in ((ax1, "a_hat_mg"), (ax2, "xr_hat_m")):
                ax.plot(li["aref_mg"], li[col], ls, color=c, label=f"{NAMES[kind]}, {lab}")
    for ax, i in ((ax1, 1), (ax2, 2)):
        pts = [(p[0], p[i]) for p in source_points or [] if np.isfinite(p[i])]
        if pts:
            mark_source_value(ax, [p[0] for p in pts], [p[1] for p in pts],
                              label="source value")
    for (x, lab), ls in zip(marks, (":", (0, (6, 3))), strict=False):
        for ax in (ax1, ax2):
            ax.axvline(x, color="0.45", ls=ls, lw=0.9,
                       label=f"{lab} level ({x:g} milli-g)" if ax is ax2 else None)
    for ax in (ax1, ax2):
        ax.grid(True, alpha=0.3)
        ax.set_xlim(0, amax * 1.02)
        ax.set_ylim(bottom=0)
    basis_txt = ("peaks = mean of 30-min sample maxima, a_ref = mean peak without TMD"
                 if basis == "sample_max" else "peaks = g_p σ (Gaussian basis)")
    ax1.set_title(f"{title}\n({basis_txt}; error bars: 95 % CI)", fontsize=9)
    ax1.set_ylabel("peak pseudo-acceleration Ω_O² x₁ with TMD (milli-g)")
    ax2.set_ylabel("peak TMD relative motion x̂ᵣ (m)")
    ax2.set_xlabel("reference peak pseudo-acceleration without TMD a_ref (milli-g)")
    ax1.legend(fontsize=7, loc="upper left", frameon=True, framealpha=0.9)
    ax2.legend(fontsize=7, loc="upper left")
    return fig


def scan_figure(scans: pd.DataFrame, basis: str, source_values: dict[str, float]):
    """Simulated peak acceleration against C or F_r (optimisation scans)."""
    names = list(dict.fromkeys(scans["scan"]))
    fig, axes = new_figure(1, len(names), figsize=(3.2 * len(names), 3.6))
    axes = np.atleast_1d(axes)
    for ax, name in zip(axes, names, strict=True):
        s = scans[(scans["scan"] == name) & (scans["method"] == basis)].sort_values("param")
        kind = s["damper"].iloc[0]
        unit = "N" if kind == "friction" else "N/(m/s)²"
        sym = "F_r" if kind == "friction" else "C"
        ax.errorbar(s["param"], s["a_peak_mg"], yerr=s["a_peak_ci_mg"], fmt="o-",
                    color=COLORS[kind], ms=4, capsize=2, label="simulation")
        ax.plot(s["param"], s["a_hat_lin_mg"], "--", color=COLORS[kind], label="linearised")
        ax.axvline(source_values[name], color="k", ls=":", lw=0.8, label="source value")
        ax.set_xlabel(f"{sym} ({unit})")
        ax.set_ylabel("peak pseudo-acceleration Ω_O² x₁ (milli-g)")
        ax.set_title(f"{name}: a_ref = {s['aref_mg'].iloc[0]:g} milli-g", fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    return fig


# --------------------------------------------------------------------------- all figures


def draw_all(out, *, inp: Inputs, chart2: pd.DataFrame, f_opt2: float, fig3_data: Fig3Data,
             table: pd.DataFrame, lin_df: pd.DataFrame, scan_df: pd.DataFrame) -> None:
    """Every figure of the study through ``out.figure``, in the report's order."""
    norm = inp.constants.zeta2_normalisation
    basis = str(inp.simulation.calibration)
    out.figure("fig2", fig2(chart2, inp.linear_charts.fig2.mu, f_opt2, norm), caption=(
        "Fig. 2 regenerated: zeta_e (upper) and R (lower) against the tuning ratio. Every zeta_e "
        "curve peaks at the same H2-optimal f (dashed), a property of the primary normalisation; "
        "diamonds: the source's rule values at f = 1/(1+mu)."), data=["fig2_chart"])
    out.figure("fig3", fig3(fig3_data.chart, fig3_data.maxima, fig3_data.den_hartog,
                            inp.linear_charts.fig3.zeta2_axis == "log", norm), caption=(
        "Fig. 3 regenerated: performance at f = 1/(1+mu). Large circles: the exact maxima "
        "(zeta_e = sqrt(mu)/4 at zeta2 = sqrt(mu)/2); diamonds inside them: the source's rule "
        "point, on or next to the maximum; crosses: Den Hartog's harmonic optimum "
        "evaluated under random load (extension)."), data=["fig3_chart", "fig3_maxima"])
    e3, e4 = inp.example_v2_250t, inp.building_utube
    t4 = table[(table["case"] == "fig4") & (table["method"] == basis)]
    o4 = table[(table["case"] == "fig4") & (table["method"] != basis)]
    o6 = table[(table["case"] == "fig6") & (table["method"] != basis)]
    l4 = lin_df[lin_df["case"] == "fig4"]
    out.figure("fig4", response_figure(
        f"Fig. 4: {e3.m_kg / 1000:.3g} t V² TMD, μ = {e3.mu:g}, f_O = {e3.fO_Hz:g} Hz", t4, l4, basis, None,
        [(e3.aref_10yr_mg, "10 yr"), (e3.aref_1000yr_mg, "1000 yr")],
        [(e3.aref_design_mg, 6.95, 0.503)], o4), caption=(
        "Fig. 4 regenerated: peak building pseudo-acceleration Omega_O^2 x1 (upper) and peak TMD "
        "motion (lower) of "
        "the V^2 and the linear TMD; dashed/dotted: linearised / linear theory (zeta1 = 0 in zeta_e as "
        "in the source), markers: "
        "simulation with 95 % CI (dash-dotted: the other calibration basis); diamonds: the "
        "source's design point (6.95 milli-g, 0.503 m)."),
        data=["monte_carlo", "linearised"])
    t6 = table[(table["case"] == "fig6") & (table["method"] == basis)]
    l6 = lin_df[lin_df["case"] == "fig6"]
    out.figure("fig6", response_figure(
        f"Fig. 6: linear, friction and V² TMDs, μ = {e4.mu:g}, f_O = {e4.fO_Hz:g} Hz", t6,
        l6, basis, [float(a) for a in e4.linearized_points_mg],
        [(e4.aref_10yr_mg, "10 yr"), (e4.aref_1000yr_mg, "1000 yr")],
        [(e4.aref_1000yr_mg, np.nan, 0.648)], o6), caption=(
        "Fig. 6 regenerated: simulated peak pseudo-acceleration Omega_O^2 x1 and TMD motion "
        "(lines with 95 % CI) "
        "and the linearised predictions at "
        + " and ".join(f"{a:g}" for a in e4.linearized_points_mg)
        + " milli-g (squares), as in the source; diamond: the source's 1000-year x_hat_r "
        "= 0.648 m."), data=["monte_carlo", "linearised"])
    out.figure("optimisation_scans", scan_figure(scan_df, basis, {
        "fig4_C": 110000.0, "fig6_C": 279000.0, "fig6_Fr": 5560.0}), caption=(
        "Simulated optimisation of C and F_r with the linearised prediction; dotted: the "
        "source's values. Error bars: 95 % CI of each mean; the differences between scan "
        "values are much more precise, since every value uses the same forces (common random "
        "numbers)."), data=["optimisation_scans"])
