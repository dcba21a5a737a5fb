"""The source's figures regenerated (spec 5.1): both criteria on every one.

Line style: the source's criterion (``linearization.spring``) solid, the overlay dashed,
the exact backbone dotted. Colours: one per curve parameter.
"""

from __future__ import annotations

import math

import numpy as np

from vibreport.plotting import new_figure

from . import figures_extra
from .figures_extra import log_tr_axis
from .inputs import Inputs

COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2"]
#: plot every THIN-th point of the 1000-point ratio grids (the tables keep all of them)
THIN = 3
LABEL = {"energy": "energy (source)", "harmonic_balance": "harmonic balance"}


def styles(inp: Inputs) -> dict[str, str]:
    crits = [str(inp.linearization.spring), *[str(c) for c in inp.linearization.overlay if c != inp.linearization.spring]]
    return {c: ("-" if i == 0 else "--") for i, c in enumerate(crits)}


def style_phrase(ls: dict[str, str]) -> str:
    """``solid: energy (source), dashed: harmonic balance`` from the styles in use."""
    name = {"-": "solid", "--": "dashed"}
    return ", ".join(f"{name.get(st, st)}: {LABEL.get(c, c)}" for c, st in ls.items())


def draw_early(out, inp: Inputs, ctx: dict) -> None:
    """The figures of the first-harmonic analyses and the time domain (not the
    multi-harmonic paths): drawn, and saved by a worker, while those paths are computed."""
    tr = out_table(out, "transmissibility", ctx)
    ls = styles(inp)
    fig_3_9(out, inp, ls, ctx)
    fig_tr_panels(out, inp, tr, ls, ctx, "fig_3_10", "m", inp.sweeps.fig310_X,
                  "Fig. 3.10: TR vs r for several m (n = 1)")
    fig_tr_panels(out, inp, tr, ls, ctx, "fig_3_11", "n", inp.sweeps.fig311_X,
                  "Fig. 3.11: TR vs r for several n (m = 1)")
    fig_3_12(out, inp, tr, ls, ctx)
    fig_3_13(out, inp, tr, ls, "fig_3_13", log=True)
    fig_3_13(out, inp, tr, ls, "fig_3_14", log=False)
    figures_extra.draw_early(out, inp, ctx, ls)


def draw_late(out, inp: Inputs, ctx: dict) -> None:
    """The figures of the multi-harmonic paths, then the trust map (the page's last)."""
    figures_extra.draw_late(out, inp, ctx, styles(inp))


def out_table(out, name, ctx):
    """A table of the first-harmonic analyses, from ``ctx["tables"]`` (written after the
    figures that use it are drawn)."""
    return ctx["tables"][name]


def fig_3_9(out, inp: Inputs, ls, ctx):
    df = out_table(out, "natural_frequency", ctx)
    fig, ax = new_figure(figsize=(7, 4.6))
    for i, m in enumerate(inp.sweeps.fig39_m):
        g = df[df.m == m]
        for kind, style in (("energy", ls.get("energy", "-")),
                            ("harmonic_balance", ls.get("harmonic_balance", "--")),
                            ("exact", ":")):
            h = g[g.backbone == kind]
            ax.plot(h.X_m * 1e3, h.w_n_rad_s, style, color=COLORS[i % len(COLORS)],
                    label=f"m = {m:g}" if kind == "energy" else None)
    ax.plot([], [], "k-", label=LABEL["energy"])
    ax.plot([], [], "k--", label=LABEL["harmonic_balance"])
    ax.plot([], [], "k:", label="exact backbone")
    log_tr_axis(ax)
    ax.set_xlabel("amplitude X (mm)")
    ax.set_ylabel("natural frequency $\\omega_n$ (rad/s)")
    ax.set_title("Fig. 3.9: natural frequency vs amplitude")
    ax.legend(ncol=3, fontsize=7)
    out.figure("fig_3_9", fig, caption=(
        f"Source Fig. 3.9 regenerated: w_n(X) for several m; {style_phrase(ls)}, exact backbone "
        "dotted. m = 1 is flat at "
        f"{inp.w_n0:.5g} rad/s. X range assumed."), data=["natural_frequency"])


def _overlay_points(ax, ctx, n, ls):
    ov = ctx["td"]["td_overlay"]
    sel = ov[ov.n == n]
    for k, (crit, g) in enumerate(sel.groupby("criterion")):
        mk = "o" if ls.get(crit, "-") == "-" else "s"
        ax.plot(g.r, g.TR_1, mk, mfc="none", mec="black", ms=6, ls="none",
                label=f"time domain TR_1 at the {LABEL.get(crit, crit)} force")
        # one criterion's labels above-left, the other's below-right: they never overlap
        off, ha, va = ((-5, 6), "right", "bottom") if k == 0 else ((5, -7), "left", "top")
        for r in g.itertuples():
            ax.annotate(f"{r.X_1_over_X:.2f}", (r.r, r.TR_1), textcoords="offset points",
                        xytext=off, fontsize=6, ha=ha, va=va)


def fig_tr_panels(out, inp, tr, ls, ctx, name, param, Xs, title):
    fig, axes = new_figure(1, len(Xs), figsize=(5.2 * len(Xs), 4.4), squeeze=False)
    values = inp.sweeps.fig310_m if param == "m" else inp.sweeps.fig311_n
    for ax, X in zip(axes[0], Xs, strict=True):
        g = tr[(tr.figure == name) & np.isclose(tr.X_m, X)]
        for i, v in enumerate(values):
            for crit, style in ls.items():
                h = g[(g[param] == v) & (g.criterion == crit)].iloc[::THIN]
                ax.plot(h.r, h.TR, style, color=COLORS[i % len(COLORS)],
                        label=f"{param} = {v:g}" if style == "-" else None)
        ax.plot([math.sqrt(2)], [1.0], "k+", ms=9, label="TR = 1 at r = sqrt 2")
        if name == "fig_3_10" and math.isclose(X, inp.time_domain.prescribed_X_overlay.X):
            _overlay_points(ax, ctx, 1.0, ls)
        log_tr_axis(ax, "x")
        log_tr_axis(ax)
        ax.set_xlabel("frequency ratio r = $\\omega/\\omega_n(X)$ (-)")
        ax.set_ylabel("force transmissibility TR (-)")
        ax.set_title(f"X = {X * 1e3:g} mm")
        ax.legend(fontsize=6, ncol=2)
    fig.suptitle(f"{title}; {style_phrase(ls)}")
    ov = inp.time_domain.prescribed_X_overlay
    marked = name == "fig_3_10" and any(math.isclose(X, ov.X) for X in Xs) and 1.0 in ov.n
    out.figure(name, fig, caption=(
        f"{title}, regenerated at X = " + ", ".join(f"{x * 1e3:g}" for x in Xs) +
        f" mm (assumed; the source prints no amplitude). {style_phrase(ls).capitalize()}." + (
            f" Markers on the {ov.X * 1e3:g} mm panel: time-domain TR_1 at the force each "
            "criterion implies (spec 6.10), annotated with X_1/X." if marked else "")),
        data=["transmissibility"] + (["td_overlay"] if marked else []))


def fig_3_12(out, inp, tr, ls, ctx):
    fig, ax = new_figure(figsize=(7, 4.8))
    g = tr[tr.figure == "fig_3_12"]
    for i, X in enumerate(inp.sweeps.fig312_X):
        for crit, style in ls.items():
            h = g[np.isclose(g.X_m, X) & (g.criterion == crit)].iloc[::THIN]
            ax.plot(h.r, h.TR, style, color=COLORS[i % len(COLORS)],
                    label=f"X = {X * 1e3:g} mm" if style == "-" else None)
    if inp.sweeps.fig312.m == inp.time_domain.prescribed_X_overlay.m:
        _overlay_points(ax, ctx, inp.sweeps.fig312.n, ls)
    log_tr_axis(ax, "x")
    log_tr_axis(ax)
    ax.set_xlabel("frequency ratio r = $\\omega/\\omega_n(X)$ (-)")
    ax.set_ylabel("force transmissibility TR (-)")
    ax.set_title(f"Fig. 3.12: m = {inp.sweeps.fig312.m:g}, n = {inp.sweeps.fig312.n:g}; "
                 f"{style_phrase(ls)}")
    ax.legend(fontsize=6, ncol=2)
    f12 = ctx["tr_sum"]
    f12 = f12[(f12.figure == "fig_3_12") & (f12.criterion == "energy")].sort_values("X_m")
    rises = bool((np.diff(f12.TR_max) > 0).all()) if len(f12) > 1 else False
    falls = bool((np.diff(f12.TR_3) < 0).all()) if len(f12) > 1 else False
    marked = inp.sweeps.fig312.m == inp.time_domain.prescribed_X_overlay.m
    out.figure("fig_3_12", fig, caption=(
        f"Source Fig. 3.12 regenerated: TR vs r for several amplitudes (m = "
        f"{inp.sweeps.fig312.m:g}, n = {inp.sweeps.fig312.n:g}). With growing X the peak "
        f"{'rises' if rises else 'does not rise monotonically'} while TR(3) "
        f"{'falls' if falls else 'does not fall monotonically'} (energy criterion)."
        + (f" Markers: time-domain TR_1 at X = {inp.time_domain.prescribed_X_overlay.X * 1e3:g} "
           "mm." if marked else "")),
        data=["transmissibility", "td_overlay"] if marked else ["transmissibility"])


def fig_3_13(out, inp, tr, ls, name, log):
    fig, ax = new_figure(figsize=(7, 4.8))
    g = tr[tr.figure == name]
    lin, nl = inp.sweeps.fig313_linear, inp.sweeps.fig313_nonlinear
    curves = [("linear", lin, inp.sweeps.fig313_X[0])] + [
        (f"non-linear, X = {X * 1e3:g} mm", nl, X) for X in inp.sweeps.fig313_X]
    for i, (lab, mn, X) in enumerate(curves):
        for crit, style in ls.items():
            h = g[(g.m == mn.m) & (g.n == mn.n) & np.isclose(g.X_m, X) & (g.criterion == crit)]
            r0 = h.w_rad_s / inp.w_n0
            ax.plot(r0, h.TR, style, color=COLORS[i], label=lab if style == "-" else None)
            if style == "-" and len(h):
                j = int(np.argmax(h.TR.to_numpy()))
                if 0 < j < len(h) - 1:  # a maximum inside the drawn range, not its edge
                    ax.plot(r0.iloc[j], h.TR.iloc[j], "v", color=COLORS[i], ms=6)
                r1 = math.sqrt(2) * float(h.w_rad_s.iloc[0] / h.r.iloc[0]) / inp.w_n0
                ax.plot(r1, 1.0, "o", mfc="none", color=COLORS[i], ms=6)
    ax.plot([], [], "kv", label="peak (source criterion)")
    ax.plot([], [], "ko", mfc="none", label="TR = 1 (r = sqrt 2)")
    if log:
        log_tr_axis(ax, "x")
        log_tr_axis(ax)
    else:
        ax.set_xlim(0, inp.sweeps.fig314_r0[-1])
    ax.set_xlabel("common frequency ratio $r_0 = \\omega/\\omega_{n0}$ (-)")
    ax.set_ylabel("force transmissibility TR (-)")
    title = "Fig. 3.13: linear vs non-linear" if log else "Fig. 3.14: the same 'at beginning'"
    ax.set_title(f"{title} (m = {nl.m:g}, n = {nl.n:g})")
    ax.legend(fontsize=7)
    from .transmissibility import common_axis

    peaks = {X: common_axis(inp, nl.m, nl.n, X, "energy")["r0_peak"] for X in inp.sweeps.fig313_X}
    left = [X for X, p in peaks.items()
            if p < common_axis(inp, lin.m, lin.n, inp.sweeps.fig313_X[0], "energy")["r0_peak"]]
    where = ("at " + ", ".join(f"{X * 1e3:g}" for X in left) + " mm only" if left
             else "at none of the drawn amplitudes")
    head = (f"Source Fig. 3.13 regenerated on the common axis r0 = w/w_n0 (w_n0 = "
            f"{inp.w_n0:.5g} rad/s), log axes" if log else
            f"Source Fig. 3.14 ('at beginning') regenerated: the same curves on a linear axis "
            f"0 < r0 < {inp.sweeps.fig314_r0[-1]:g}")
    outside = [f"{X * 1e3:g} mm at r0 = {p:.3g}" for X, p in peaks.items()
               if p > inp.sweeps.fig314_r0[-1]]
    out.figure(name, fig, caption=(
        f"{head}: linear (m = n = 1) against the design (m = {nl.m:g}, n = {nl.n:g}) at "
        + ", ".join(f"{x * 1e3:g}" for x in inp.sweeps.fig313_X) + f" mm; {style_phrase(ls)}; "
        f"peaks marked where they lie inside the drawn range. The source's "
        f"'resonance left of linear' holds {where}."
        + ("" if log or not outside else " Peaks outside this window: " + ", ".join(outside)
           + ".")), data=["transmissibility"])
