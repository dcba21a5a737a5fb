"""feeder_bowl figures: every figure of the study, drawn from its tables and typed results.

:func:`draw_all` writes them through ``out.figure`` in the report's order; each
``fig_*`` function builds one figure and returns it.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .model import Params, PlateSet, SearchResult, amplitude_label
from .responses import Startup
from .strength import Robustness


def label_excitation(fig, p: Params) -> None:
    """State on the figure how the excitation amplitude is applied (moment or force reading)."""
    fig.suptitle(amplitude_label(p), fontsize="x-small", color="0.35")


def fig_named_set(df: pd.DataFrame, p: Params, confs: dict[str, PlateSet], name: str,
                  title: str, wf: str, t: np.ndarray, source_theta: float):
    """Fig. 3 (original) or Fig. 4 (redesign): theta(t) of one named set."""
    from vibreport.plotting import mark_source_value, new_figure

    s = confs[name]
    sub = df[df["configuration"] == name]
    fig, ax = new_figure(figsize=(6.4, 3.6))
    ax.plot(sub["t_s"], sub["theta_rad"], "k", lw=1.2,
            label=f"Theta {wf}(omega t), {s.label}, Theta = {s.theta:.4g} rad")
    if name == "redesign":
        t_peak = t[int(np.argmax(sub["theta_rad"].to_numpy()))]
        src = source_theta
        mark_source_value(ax, [t_peak], [src], label=f"source: 'exactly' {src:g} rad")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("theta (rad)")
    ax.set_title(f"{'Fig. 3' if name == 'original' else 'Fig. 4'}: {title} "
                 f"{s.label} (reconstructed from the source code)", fontsize="medium")
    top = max(s.theta, p.theta_max)  # the same scale for Figs. 3 and 4
    ax.set_ylim(-1.25 * top, 1.6 * top)
    ax.legend(loc="upper center", fontsize="small", ncols=2)
    label_excitation(fig, p)
    return fig


def fig_time_comparison(df: pd.DataFrame, p: Params, confs: dict[str, PlateSet]):
    """Steady response of the named sets on one axis, with the gap limit band."""
    from vibreport.plotting import new_figure

    fig, ax = new_figure(figsize=(6.4, 3.8))
    ax.axhspan(-p.theta_max, p.theta_max, color="0.9", label=f"+-{p.theta_max:g} rad gap limit")
    for name, s in confs.items():
        sub = df[df["configuration"] == name]
        ax.plot(sub["t_s"], sub["theta_rad"], lw=1.3,
                label=f"{name} {s.label}: Theta = {s.theta:.4f} rad")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("theta (rad)")
    fig.legend(*ax.get_legend_handles_labels(), loc="outside lower center", fontsize="small",
               ncols=2)
    ax.set_ylim(-1.15 * max(p.theta_max, *(s.theta for s in confs.values())),
                1.15 * max(p.theta_max, *(s.theta for s in confs.values())))
    label_excitation(fig, p)
    return fig


FRF_CLIP = 10.0  # rad: the air-damped peak is ~1e9 rad; clip it for plotting


def fig_frf(df: pd.DataFrame, p: Params, cands: list[PlateSet], z_frf: float, f_alt: float,
            f_min: float, f_max: float):
    """Frequency response of the candidate sets, air damping and assumed zeta."""
    from vibreport.plotting import new_figure

    clip = FRF_CLIP
    fig, ax = new_figure(figsize=(7.0, 4.4))
    colors = [f"C{i}" for i in range(len(cands))]
    for s, col in zip(cands, colors, strict=True):
        sub = df[df["set"] == s.label]
        ax.plot(sub["f_Hz"], np.minimum(sub["theta_air_rad"], clip), color=col, lw=1.2,
                label=f"{s.label} (f_n = {s.f_n:.1f} Hz), air damping")
        ax.plot(sub["f_Hz"], sub["theta_zeta_rad"], color=col, lw=0.9, ls="--")
        ax.plot([p.f], [s.theta], "o", color=col, ms=4)
    ax.plot([], [], color="0.3", ls="--", lw=0.9, label=f"zeta = {z_frf:g} (assumed)")
    ax.axhline(p.theta_max, color="red", lw=1.2, label=f"gap limit {p.theta_max:g} rad")
    ax.axvline(p.f, color="k", lw=0.8, label=f"drive {p.f:g} Hz")
    ax.axvline(f_alt, color="k", lw=0.8, ls=":", label=f"{f_alt:g} Hz (unrectified magnet)")
    ax.set_yscale("log")
    ax.set_ylim(1e-2, clip)
    ax.set_xlim(f_min, f_max)
    ax.set_xlabel("drive frequency f (Hz)")
    ax.set_ylabel("steady amplitude Theta (rad)")
    ax.legend(loc="upper left", fontsize="x-small", ncols=2)
    label_excitation(fig, p)
    return fig


def fig_design_chart(df: pd.DataFrame, p: Params, res: SearchResult, confs: dict[str, PlateSet],
                     source_theta: float):
    """Theta of every set against k_T (left) and the signed inverse amplitude (right)."""
    from vibreport.plotting import new_figure

    k_res = p.I_O * p.omega**2 / p.R**2
    fig, (a1, a2) = new_figure(1, 2, figsize=(9.0, 4.0))
    for ax in (a1, a2):
        ax.axvspan(0.8**2 * k_res, 1.2**2 * k_res, color="0.9", label="f_n within +-20 % of f")
    ok = df["within_limit"]
    a1.semilogy(df.loc[ok, "k_total_N_m"], df.loc[ok, "theta_rad"], "o", color="C2",
                label="within limit")
    a1.semilogy(df.loc[~ok, "k_total_N_m"], df.loc[~ok, "theta_rad"], "x", color="C3",
                label="exceeds limit")
    a1.axhline(p.theta_max, color="red", lw=1, label=f"{p.theta_max:g} rad limit")
    _mark_named(a1, confs, res, source_theta)
    a1.set_xlabel("total plate stiffness k_T (N/m)")
    a1.set_ylabel("steady amplitude Theta (rad)")
    a1.legend(fontsize="x-small", loc="upper right")
    a2.plot(df["k_total_N_m"], df["dynamic_stiffness_per_M0_1_rad"], "o", color="C0",
            label="(k_eq - I_O omega^2)/M0")
    kk = np.linspace(0.0, df["k_total_N_m"].max() * 1.05, 50)
    a2.plot(kk, (kk * p.R**2 - p.I_O * p.omega**2) / p.M0, "-", color="C0", lw=0.8,
            label="slope R^2/M0, intercept -I_O omega^2/M0")
    a2.axhspan(-1 / p.theta_max, 1 / p.theta_max, color="red", alpha=0.12,
               label=f"infeasible: |1/Theta| < 1/theta_max = {1 / p.theta_max:.3g} 1/rad")
    a2.axhline(1 / p.theta_max, color="red", lw=1)
    a2.axhline(-1 / p.theta_max, color="red", lw=1)
    a2.set_xlabel("total plate stiffness k_T (N/m)")
    a2.set_ylabel("signed 1/Theta (1/rad)")
    a2.legend(fontsize="x-small", loc="upper left")
    label_excitation(fig, p)
    return fig


def fig_margin_chart(df: pd.DataFrame, p: Params, res: SearchResult,
                     confs: dict[str, PlateSet], design_margin: float):
    """Margin (theta_max - Theta)/theta_max of every set, named sets annotated."""
    from vibreport.plotting import new_figure

    fig, ax = new_figure(figsize=(8.0, 4.0))
    x = np.arange(len(df))
    colors = np.where(df["within_limit"], "C2", "C3")
    above = df["above_resonance"].to_numpy(bool)
    ax.bar(x[~above], 100 * df["margin"].clip(lower=-100)[~above], color=colors[~above],
           label="below resonance")
    if above.any():
        ax.bar(x[above], 100 * df["margin"].clip(lower=-100)[above], color=colors[above],
               hatch="///", edgecolor="k", lw=0.5, label="above resonance (f_n < f)")
    ax.axhline(0, color="k", lw=0.8)
    dm = design_margin
    ax.axhline(100 * dm, color="k", lw=0.8, ls="--",
               label=f"design margin {100 * dm:g} % (assumed)")
    names = {s.label: name for name, s in confs.items()}
    ax.set_xticks(x, [f"{lab} {names.get(lab, '')}".strip() for lab in df["set"]], rotation=90)
    ax.set_xlabel("plate set n_thick+n_thin (source's named sets)")
    ax.set_ylabel("margin to the gap limit (%)")
    if res.best is not None:
        i = df.index[df["set"] == res.best.label][0]
        ax.plot([x[i]], [100 * res.best.margin], "*", color="k", ms=10, label="chosen")
    ax.set_ylim(-105, 100)
    ax.legend(fontsize="small", loc="lower left")
    label_excitation(fig, p)
    return fig


def _mark_named(ax, confs, res, source_theta: float) -> None:
    """Mark the source's redesign value, the inferred original and the chosen set."""
    from vibreport.plotting import mark_source_value

    r = confs["redesign"]
    o = confs["original"]
    mark_source_value(ax, [r.k_total], [source_theta],
                      label=f"source: redesign {r.label} 'exactly' {source_theta:g} rad")
    ax.plot([o.k_total], [o.theta], "s", mfc="none", mec="k", ms=8,
            label=f"original {o.label} (inferred)")
    if res.best is not None:
        ax.plot([res.best.k_total], [res.best.theta], "*", color="k", ms=9, label="chosen")


def fig_startup(su: Startup, p: Params, s: PlateSet):
    """Start-up transient from rest, undamped and with assumed damping, against the gap band."""
    from vibreport.plotting import new_figure

    df = su.table
    fig, ax = new_figure(figsize=(7.0, 4.0))
    ax.axhspan(-p.theta_max, p.theta_max, color="0.9", label=f"+-{p.theta_max:g} rad gap limit")
    for (label, _), col in zip(su.cases, ("0.6", "C0", "C1", "C2", "C3", "C4"), strict=False):
        sub = df[df["case"] == label]
        ax.plot(sub["t_s"], sub["theta_rad"], color=col, lw=0.6, label=label)
    ax.axhline(s.theta, color="k", lw=0.8, ls="--", label=f"steady Theta = {s.theta:.4f} rad")
    ax.axhline(-s.theta, color="k", lw=0.8, ls="--")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("theta (rad)")
    fig.legend(*ax.get_legend_handles_labels(), loc="outside lower center", fontsize="x-small",
               ncols=3)
    label_excitation(fig, p)
    return fig


def fig_plate_stress(df: pd.DataFrame, p: Params, res: SearchResult, sy: float, se: float):
    """Plate bending stress of every set (log scale) against the assumed limits."""
    from vibreport.plotting import new_figure

    fig, ax = new_figure(figsize=(8.0, 4.0))
    labels = [s.label for s in res.sets]
    x = {lab: i for i, lab in enumerate(labels)}
    near = _near_labels(res)
    for i, lab in enumerate(sorted(near, key=x.get)):
        ax.axvspan(x[lab] - 0.5, x[lab] + 0.5, color="0.85", lw=0, label=(
            "near resonance (f_n within +-20 % of f): undamped stress not meaningful"
            if i == 0 else None))
    for typ, mk, col in (("thick", "o", "C0"), ("thin", "s", "C1")):
        sub = df[df["plate"] == typ]
        ax.semilogy([x[v] for v in sub["set"]], sub["sigma_MPa"], mk, color=col,
                    label=f"{typ} plate")
    ax.axhline(sy / 1e6, color="red", lw=1, label=f"yield {sy / 1e6:g} MPa (assumed)")
    ax.axhline(se / 1e6, color="red", lw=1, ls="--",
               label=f"endurance limit {se / 1e6:g} MPa (assumed)")
    ax.set_xticks(range(len(labels)), labels, rotation=90)
    ax.set_xlabel("plate set n_thick+n_thin")
    ax.set_ylabel("bending stress amplitude (MPa)")
    ax.legend(fontsize="small", loc="upper left")
    label_excitation(fig, p)
    return fig


def fig_sensitivity(rb: Robustness, p: Params, s: PlateSet):
    """Tornado chart: Theta of the chosen set for each input change and the tolerance."""
    from matplotlib.patches import Patch

    from vibreport.plotting import new_figure

    df = rb.table
    fig, ax = new_figure(figsize=(7.0, 4.2))
    order = df.iloc[::-1].reset_index(drop=True)
    y = np.arange(len(order))
    for i, row in order.iterrows():
        a, b = row["theta_low_rad"], row["theta_high_rad"]
        ax.barh(y[i], b - s.theta, left=s.theta, color="C0", height=0.6)
        ax.barh(y[i], a - s.theta, left=s.theta, color="C1", height=0.6)
    ax.axvline(s.theta, color="k", lw=0.8, label=f"Theta {s.label} = {s.theta:.4f} rad")
    ax.axvline(p.theta_max, color="red", lw=1, label=f"limit {p.theta_max:g} rad")
    ax.set_yticks(y, [f"{a} ({c})" for a, c in zip(order["input"], order["case"], strict=True)],
                  fontsize="small")
    ax.set_xlabel("steady amplitude Theta (rad)")
    handles, _ = ax.get_legend_handles_labels()
    handles += [Patch(color="C1", label="input decreased"),
                Patch(color="C0", label="input increased")]
    fig.legend(handles=handles, fontsize="x-small", loc="outside lower center", ncols=2)
    label_excitation(fig, p)
    return fig


# ---------------------------------------------------------------------------- all figures


def _feasibility_example(design: pd.DataFrame, p: Params) -> str:
    """The feasible set closest to the limit and the infeasible one next to it, in 1/Theta."""
    d = design.assign(inv=design["dynamic_stiffness_per_M0_1_rad"].abs())
    ok, bad = d[d["within_limit"]], d[~d["within_limit"]]
    if ok.empty or bad.empty:
        return "every set on one side"
    a = ok.loc[ok["inv"].idxmin()]
    b = bad.loc[bad["inv"].idxmax()]
    return (f"{a['set']} at {a['inv']:.3g} 1/rad is feasible, {b['set']} at {b['inv']:.3g} "
            "1/rad is not")


def _near_labels(res: SearchResult, band: float = 0.2) -> set[str]:
    """Sets with f_n within +-band of the drive frequency (as the grey band of the charts)."""
    return {s.label for s in res.sets if abs(1.0 / s.beta - 1.0) <= band}


def _near_resonance_max_MPa(stress: pd.DataFrame, res: SearchResult) -> float:
    near = _near_labels(res)
    sub = stress[stress["set"].isin(near)]
    return float(sub["sigma_MPa"].max()) if len(sub) else 0.0


def draw_all(out, *, p: Params, confs: dict[str, PlateSet], res: SearchResult, t: np.ndarray,
             wf: str, fig34: pd.DataFrame, named: pd.DataFrame, frf: pd.DataFrame,
             frf_cands: list[PlateSet], z_frf: float, f_alt: float, f_min: float, f_max: float,
             design: pd.DataFrame, design_margin: float, chosen: PlateSet, su: Startup,
             stress: pd.DataFrame, sy: float, se: float, rb: Robustness) -> None:
    """Every figure of the study through ``out.figure``, in the report's order."""
    source_theta = out.printed["redesign.theta"]["value"]
    for fig_name, name, title in (("fig3", "original", "original plate set"),
                                  ("fig4", "redesign", "redesigned plate set")):
        s = confs[name]
        fig = fig_named_set(fig34, p, confs, name, title, wf, t, source_theta)
        extra = (f" The original set is inferred as {s.n_thick} thick + {s.n_thin} thin."
                 if name == "original" else "")
        out.figure(fig_name, fig, caption=(
            f"Fig. {3 if name == 'original' else 4} of the source regenerated (reconstructed "
            f"from the source code): {title} {s.label}, Theta = {s.theta:.5f} rad, plotted as "
            f"Theta {wf}(omega t) at {p.f:g} Hz; {amplitude_label(p)}.{extra}"),
            data=["fig3_fig4_theta"])
    out.figure("time_named_sets", fig_time_comparison(named, p, confs), caption=(
        "Steady response of the named sets on one axis, with the gap limit band "
        f"({amplitude_label(p)})."), data=["theta_named_sets"])
    out.figure("frf", fig_frf(frf, p, frf_cands, z_frf, f_alt, f_min, f_max), caption=(
        "Frequency response of the candidate sets: Theta(f) with the source's air damping "
        f"(resonance peaks clipped at {FRF_CLIP:g} rad; analytically Theta_st/(2 zeta) ~ 1e8 "
        f"rad) and with an assumed zeta = {z_frf:g} (dashed); dots: the operating point. "
        f"{amplitude_label(p)}."), data=["frf"])
    out.figure("design_chart", fig_design_chart(design, p, res, confs, source_theta), caption=(
        "Design chart: Theta at the drive frequency for every set (left) and the signed inverse "
        "amplitude, linear in k_T (right). A set is feasible when Theta <= theta_max, i.e. "
        f"|1/Theta| >= 1/theta_max = {1 / p.theta_max:.3g} 1/rad: outside the red band of the "
        f"right panel ({_feasibility_example(design, p)}). Grey: the +-20 % resonance band. "
        f"{amplitude_label(p)}."), data=["design_chart"])
    out.figure("margin_chart", fig_margin_chart(design, p, res, confs, design_margin), caption=(
        "Margin (theta_max - Theta)/theta_max of every set (green: within the limit; bars "
        "clipped at -100 %; hatched: above resonance, where the plates are softer than the "
        "bowl's inertia at the drive frequency and Theta is mass-controlled), named sets "
        "annotated. " + amplitude_label(p) + "."),
        data=["design_chart"])
    out.figure("startup", fig_startup(su, p, chosen), caption=(
        f"Start-up transient of the chosen set {chosen.label} from rest "
        f"({su.results['waveform']} forcing), undamped and with assumed structural damping, "
        "against the gap limit band."), data=["startup"])
    out.figure("plate_stress", fig_plate_stress(stress, p, res, sy, se), caption=(
        "Plate bending stress at the steady amplitude of every set (log scale) against assumed "
        "mild-steel yield and endurance limits. Grey columns: sets with f_n within +-20 % of the "
        "drive, where the undamped amplitude, and so the stress (up to "
        f"{_near_resonance_max_MPa(stress, res):,.0f} MPa), reflects the resonance, not a "
        "design."), data=["plate_stress"])
    out.figure("sensitivity", fig_sensitivity(rb, p, chosen), caption=(
        f"Tornado chart: Theta of the chosen set {chosen.label} for +-{100 * rb.step:g} % in each "
        f"input and for the assumed +-{rb.tol * 1e3:g} mm thickness tolerance."),
        data=["sensitivity"])
