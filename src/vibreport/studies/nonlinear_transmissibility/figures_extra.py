"""Practitioner figures (spec 5.2), time-domain, multi-harmonic and trust-map figures."""

from __future__ import annotations

import math
from functools import partial

import numpy as np
import pandas as pd
from matplotlib.ticker import FormatStrFormatter, LogLocator, MaxNLocator, NullFormatter

from vibreport.numerics import power_law as pl
from vibreport.plotting import mark_source_value, new_figure

from .inputs import Damper, Inputs
from .transmissibility import system

COLORS = {"energy": "#ff7f0e", "harmonic_balance": "#1f77b4", "exact": "#2ca02c"}
LABEL = {"energy": "energy (source)", "harmonic_balance": "harmonic balance"}


class SpanLogLocator(LogLocator):
    """Major ticks of a log TR axis chosen for the view: 1, 2 and 5 of every decade over more
    than about a decade, every integer multiple over less, and five even steps where even
    those leave fewer than three labels (a TR axis from 0.9 to 1.2 would show only "1")."""

    def __init__(self) -> None:
        super().__init__(base=10, subs=(1.0, 2.0, 5.0))

    def tick_values(self, vmin, vmax):
        lo, hi = sorted((vmin, vmax))
        if not (lo > 0 and math.isfinite(hi)):
            return super().tick_values(vmin, vmax)
        span = math.log10(hi / lo)
        self.set_params(subs=(1.0, 2.0, 5.0) if span > 1.2 else tuple(float(k) for k in range(1, 10)))
        ticks = super().tick_values(vmin, vmax)
        if np.count_nonzero((ticks >= lo) & (ticks <= hi)) >= 3:
            return ticks
        lin = MaxNLocator(5).tick_values(lo, hi)
        return lin[lin > 0]


def log_tr_axis(ax, axis: str = "y") -> None:
    """Log axis labelled for its span (:class:`SpanLogLocator`: 1, 2, 5 of every decade, or
    denser where the axis spans less than a decade); plain ``%g`` labels."""
    a = ax.yaxis if axis == "y" else ax.xaxis
    (ax.set_yscale if axis == "y" else ax.set_xscale)("log")
    a.set_major_locator(SpanLogLocator())
    a.set_major_formatter(FormatStrFormatter("%g"))
    a.set_minor_locator(LogLocator(base=10, subs=(3.0, 4.0, 6.0, 7.0, 8.0, 9.0)))
    a.set_minor_formatter(NullFormatter())


def branches(fr: pd.DataFrame, folds: pd.DataFrame) -> list[pd.DataFrame]:
    """Split one response (rows of one criterion/case/P) into continuous branches.

    Three roots: lower/middle/upper by order. One root: below the lowest fold it continues
    the resonant (upper) branch, above it the lower branch (hardening springs).
    """
    f = sorted(folds.w_rad_s) if len(folds) else []
    fr = fr.sort_values(["w_rad_s", "X_m"])
    if not f:
        return [fr]
    rank = fr.groupby("w_rad_s").cumcount()
    cnt = fr.groupby("w_rad_s").X_m.transform("size")
    upper = ((cnt == 1) & (fr.w_rad_s < f[0])) | ((cnt == 3) & (rank == 2))
    middle = (cnt == 3) & (rank == 1)
    lower = ((cnt == 1) & (fr.w_rad_s >= f[0])) | ((cnt == 3) & (rank == 0))
    return [fr[upper], fr[middle], fr[lower]]


def _select(df, crit, damper, m, n, P):
    return df[(df.criterion == crit) & (df.damper == damper) & (df.m == m) & (df.n == n)
              & np.isclose(df.P_N, P)]


def _draw_response(ax, ctx, damper, m, n, P, ycol, crits, scale=1.0):
    for crit in crits:
        fr = _select(ctx["fr"], crit, damper, m, n, P)
        fo = _select(ctx["folds"], crit, damper, m, n, P)
        first = True
        for b in branches(fr, fo):
            for stable, g in ((True, b[b.stable]), (False, b[~b.stable])):
                if not len(g):
                    continue
                yy = g[ycol].to_numpy() * scale
                ww = g.w_rad_s.to_numpy()
                # break lines where the branch has gaps (stability changes)
                rel = np.diff(np.log(ww)) if len(ww) > 1 else np.zeros(0)
                gap = np.r_[False, rel > 3 * np.median(rel)] if len(ww) > 2 else np.zeros(
                    len(ww), bool)
                yy = np.where(gap, np.nan, yy)
                ax.plot(ww, yy, "-" if stable else "--", color=COLORS[crit], lw=1.3,
                        label=(f"{LABEL[crit]}" if first and stable else
                               (f"{LABEL[crit]}, unstable" if not stable else None)))
                if stable:
                    first = False
        if len(fo) and ycol == "X_m":
            ax.plot(fo.w_rad_s, fo.X_m * scale, "o", color=COLORS[crit], ms=5,
                    label=f"folds, {LABEL[crit]}")


def _illustrative_cases(inp: Inputs) -> list:
    """The nonlinear forced-response cases with the illustrative damper (figures P1, P2)."""
    return [c for c in inp.forced_response.cases
            if c.damper is Damper.ILLUSTRATIVE and c.m != 1.0]


def _over(x, k):
    return x / k


def _times(x, k):
    return x * k


def window(inp: Inputs, ctx, c, P) -> tuple[float, float]:
    """The frequency window of P1/P2: around the case's folds, else around w_n0."""
    fo = _select(ctx["folds"], "harmonic_balance", str(c.damper), c.m, c.n, P)
    if len(fo):
        return 0.43 * float(fo.w_rad_s.min()), 1.44 * float(fo.w_rad_s.max())
    return 0.72 * inp.w_n0, 4.3 * inp.w_n0


def fig_p1(out, inp: Inputs, ctx):
    cases = _illustrative_cases(inp)
    if not cases:
        return
    fig, axes = new_figure(1, len(cases), figsize=(5.6 * len(cases), 4.6), squeeze=False)
    sw = ctx["td"]["td_sweep"]
    for ax, c in zip(axes[0], cases, strict=True):
        P = c.P[0]
        _draw_response(ax, ctx, "illustrative", c.m, c.n, P, "X_m", inp.forced_response.criteria, 1e3)
        s = system(inp, c.m, c.n, c.damper)
        lo, hi = window(inp, ctx, c, P)
        fr = _select(ctx["fr"], "harmonic_balance", "illustrative", c.m, c.n, P)
        inside = fr[(fr.w_rad_s >= lo) & (fr.w_rad_s <= hi)]
        xmax = 1.3e3 * float(inside.X_m.max()) if len(inside) else 4.5
        X = np.linspace(0.01 * xmax, xmax, 300) * 1e-3
        for kind, style in (("energy", ":"), ("harmonic_balance", ":"), ("exact", "-.")):
            ax.plot(pl.backbone(s, X, kind), X * 1e3, style, color=COLORS[kind], lw=0.9,
                    label=f"backbone, {kind}")
        fo = _select(ctx["folds"], "harmonic_balance", "illustrative", c.m, c.n, P)
        for k, f in enumerate(fo.itertuples()):
            ax.annotate("", xy=(f.w_rad_s, f.X_jump_m * 1e3), xytext=(f.w_rad_s, f.X_m * 1e3),
                        arrowprops={"arrowstyle": "->", "color": COLORS["harmonic_balance"],
                                    "lw": 1.0})
            if k == 0:
                ax.plot([], [], color=COLORS["harmonic_balance"], lw=1.0,
                        label="jump at a harmonic-balance fold")
        t = inp.time_domain.sweep
        if (t.m, t.n, t.damper, t.P) == (c.m, c.n, c.damper, P) and len(sw):
            for d, mk in (("up", "^"), ("down", "v")):
                g = sw[sw.direction == d]
                ax.plot(g.w_rad_s, g.X_1_m * 1e3, mk, ms=3.5, mfc="none", color="black",
                        label=f"time domain, {d}-sweep")
        ax.set_xlim(lo, hi)
        ax.set_ylim(0, xmax)
        ax.set_xlabel("forcing frequency $\\omega$ (rad/s)")
        ax.set_ylabel("first-harmonic amplitude $X_1$ (mm)")
        ax.set_title(f"m = {c.m:g}, n = {c.n:g}, illustrative damper, P = {P:g} N")
        ax.legend(fontsize=6)
    jm = out.results.get("claims", {}).get("jumps", {})
    out.figure("forced_response", fig, caption=(
        "Prescribed force (spec P1): every root of the first-harmonic amplitude equation, stable "
        "solid, unstable dashed, folds marked; backbones of both criteria and the exact one; "
        "time-domain sweeps (triangles up/down) where the sweep case is drawn. Folds: "
        + (jm.get("verdict", "none") if jm else "none") + " (energy against harmonic balance)."),
        data=["forced_response", "folds", "td_sweep"])


def fig_p2(out, inp: Inputs, ctx):
    cases = _illustrative_cases(inp)
    if not cases:
        return
    fig, axes = new_figure(1, len(cases), figsize=(5.6 * len(cases), 4.6), squeeze=False)
    sw = ctx["td"]["td_sweep"]
    for ax, c in zip(axes[0], cases, strict=True):
        P = c.P[0]
        _draw_response(ax, ctx, "illustrative", c.m, c.n, P, "TR", inp.forced_response.criteria)
        lin = _select(ctx["fr"], "harmonic_balance", "illustrative", 1.0, 1.0, P)
        if len(lin):
            ax.plot(lin.w_rad_s, lin.TR, color="gray", lw=1, label="linear m = n = 1")
        t = inp.time_domain.sweep
        if (t.m, t.n, t.damper, t.P) == (c.m, c.n, c.damper, P) and len(sw):
            g = sw[sw.direction == "up"]
            ax.plot(g.w_rad_s, g.TR_1, "^", ms=3, mfc="none", color="black",
                    label="time domain TR_1 (up)")
            ax.plot(g.w_rad_s, g.TR_pk, "x", ms=3, color="black", label="time domain TR_pk (up)")
        log_tr_axis(ax)
        ax.set_xlim(*window(inp, ctx, c, P))
        ax.set_xlabel("forcing frequency $\\omega$ (rad/s)")
        ax.set_ylabel("force transmissibility (-)")
        # module functions, not lambdas: the figure pickles, so a worker can save it
        sec = ax.secondary_xaxis("top", functions=(partial(_over, k=inp.w_n0),
                                                   partial(_times, k=inp.w_n0)))
        sec.set_xlabel("$r_0 = \\omega/\\omega_{n0}$ (-)")
        ax.set_title(f"m = {c.m:g}, n = {c.n:g}, P = {P:g} N", fontsize=9)
        ax.legend(fontsize=6)
    up = sw[sw.direction == "up"] if len(sw) else sw
    ratio = float((up.TR_pk / up.TR_1).max()) if len(up) else float("nan")
    out.figure("forced_transmissibility", fig, caption=(
        "Transmissibility under a fixed force (spec P2), every branch, both criteria, the linear "
        "reference and the time-domain TR_1 and TR_pk of the up-sweep"
        + (f": there the peak force exceeds its first harmonic by up to {ratio - 1:.0%}."
           if np.isfinite(ratio) else ".")), data=["forced_response", "td_sweep"])


def fig_p3(out, ctx):
    df = ctx["tables"]["backbone_accuracy"]
    fig, ax = new_figure(figsize=(6.4, 4))
    ax.plot(df.m, df.wE_over_wexact, "-", color=COLORS["energy"], label=LABEL["energy"])
    ax.plot(df.m, df.wHB_over_wexact, "--", color=COLORS["harmonic_balance"],
            label=LABEL["harmonic_balance"])
    ax.axhline(1.0, color="gray", lw=0.8)
    ax.set_xlabel("spring power m (-)")
    ax.set_ylabel("$\\omega_n / \\omega_{exact}$ (-)")
    ax.set_title("Backbone accuracy of the two spring criteria")
    ax.legend()
    at3 = df.iloc[(df.m - 3.0).abs().argmin()]
    out.figure("backbone_accuracy", fig, caption=(
        "Spec P3: natural frequency of each criterion over the exact backbone. At m = 3 the "
        f"energy criterion is {1 - at3.wE_over_wexact:.1%} low, harmonic balance "
        f"{at3.wHB_over_wexact - 1:.1%} high."), data=["backbone_accuracy"])


def fig_p4(out, inp: Inputs, ctx):
    fr = ctx["fr"]
    fig, ax = new_figure(figsize=(7, 4.6))
    colors = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"]
    i = 0
    for c in inp.forced_response.cases:
        if c.damper is not Damper.SOURCE:
            continue
        for P in c.P:
            if c.m == 1.0 and c.n == 1.0 and c.P[0] != P:
                continue  # the linear curve does not depend on P
            for crit, style in (("harmonic_balance", "-"), ("energy", "--")):
                g = _select(fr, crit, "source", c.m, c.n, P).sort_values("w_rad_s")
                lab = (f"m = {c.m:g}, n = {c.n:g}" + ("" if c.m == c.n == 1 else f", P = {P:g} N")
                       + f" ({crit})")
                ax.plot(g.w_rad_s, g.TR, style, color=colors[i % 4], label=lab, lw=1.2)
            i += 1
    log_tr_axis(ax, "x")
    ax.set_xlabel("forcing frequency $\\omega$ (rad/s)")
    ax.set_ylabel("force transmissibility $TR_1$ (-)")
    ax.set_title("Source damper under a fixed force: linear vs design")
    ax.legend(fontsize=6)
    dec = ctx["decision"]
    cross = "; ".join(
        (f"above {p['crossing_w']:.4g} rad/s ({p['crossing_w'] / (2 * np.pi):.3g} Hz) at "
         f"{p['P_N']:g} N" if np.isfinite(p["crossing_w"]) else
         f"nowhere in the window at {p['P_N']:g} N") for p in dec["per_P"])
    zeta = inp.c_n(1.0) / (2 * np.sqrt(inp.k_m(1.0) * inp.mass))
    out.figure("source_damper_forced", fig, caption=(
        f"Spec P4: with the source's damper (zeta = {zeta:.2g} for m = n = 1) the suspension is "
        f"nearly rigid at service loads; the design m = {dec['design_m']:g}, "
        f"n = {dec['design_n']:g} transmits more than the linear one {cross} (harmonic "
        "balance, force applied to the mass)."), data=["forced_response"])


def fig_td_parity(out, ctx):
    td = ctx["td"]["time_domain"]
    fig, ax = new_figure(figsize=(5.6, 5))
    lo, hi = td.X_1_m.min() * 0.7e3, td.X_1_m.max() * 1.4e3
    ax.plot([lo, hi], [lo, hi], color="gray", lw=0.8, label="equal")
    ax.plot(td.X_1_m * 1e3, td.X_hb_m * 1e3, "o", mfc="none", color=COLORS["harmonic_balance"],
            label=LABEL["harmonic_balance"])
    ax.plot(td.X_1_m * 1e3, td.X_energy_m * 1e3, "s", mfc="none", color=COLORS["energy"],
            label=LABEL["energy"])
    for r in td.itertuples():
        ax.annotate(r.case, (r.X_1_m * 1e3, r.X_energy_m * 1e3), fontsize=5,
                    textcoords="offset points", xytext=(3, -6))
    log_tr_axis(ax, "x")
    log_tr_axis(ax)
    ax.set_xlabel("time-domain first harmonic $X_1$ (mm)")
    ax.set_ylabel("linearized amplitude (mm)")
    ax.set_title(f"{len(td)} time-domain cases (spec table 6.9)")
    ax.legend(fontsize=7)
    ok = td[td.steady_state == "periodic"]
    e_hb = (ok.X_hb_m / ok.X_1_m - 1)
    e_en = (ok.X_energy_m / ok.X_1_m - 1)
    worst_hb = ok.case.iloc[int(e_hb.abs().argmax())] if len(ok) else "-"
    out.figure("time_domain_parity", fig, caption=(
        f"Linearized amplitude against the time-domain first harmonic for the {len(td)} cases: "
        f"harmonic balance within {e_hb.abs().max():.1%} (largest at {worst_hb}), the energy "
        f"criterion from {e_en.min():+.1%} to {e_en.max():+.1%}."), data=["time_domain"])


def fig_mh(out, inp: Inputs, ctx):
    mh = ctx["mh"]
    for k, case in enumerate(inp.multi_harmonic.cases):
        g = mh[(mh.m == case.m) & (mh.n == case.n) & (mh.damper == str(case.damper))]
        fig, axes = new_figure(1, 2, figsize=(11, 4.4))
        cmap = ["#c6dbef", "#9ecae1", "#6baed6", "#3182bd", "#08519c", "#08306b"]
        hs = inp.multi_harmonic.n_harmonics
        for j, H in enumerate(hs):
            h = g[g.n_harmonics == H]
            col = cmap[min(len(cmap) - 1, j * (len(cmap) - 1) // max(1, len(hs) - 1))]
            for ax, ycol in ((axes[0], "X_1_m"), (axes[1], "X_pp_m")):
                y = h[ycol].to_numpy() * 1e3
                st = h.stable.to_numpy()
                ax.plot(h.w_rad_s, np.where(st, y, np.nan), "-", color=col, lw=1.1,
                        label=f"{H} harmonic(s), highest {2 * H - 1}")
                ax.plot(h.w_rad_s, np.where(~st, y, np.nan), "--", color=col, lw=1.1)
        td = ctx["td"]["time_domain"]
        sel = td[(td.m == case.m) & (td.n == case.n) & (td.damper == str(case.damper))
                 & np.isclose(td.P_N, case.P)]
        for ax, col in ((axes[0], "X_1_m"), (axes[1], "X_pp_m")):
            if len(sel):
                mark_source_value(ax, sel.w_rad_s, sel[col] * 1e3, label="time domain (spec 6.9)",
                                  mec="red")
            if case.m == inp.time_domain.sweep.m and case.n == inp.time_domain.sweep.n:
                sw = ctx["td"]["td_sweep"]
                ax.plot(sw.w_rad_s, sw[col.replace("_m", "_m")] * 1e3, ".", ms=2, color="gray",
                        label="time-domain sweeps")
            ax.set_xlabel("forcing frequency $\\omega$ (rad/s)")
            ax.legend(fontsize=6)
        axes[0].set_ylabel("first harmonic $X_1$ (mm)")
        axes[1].set_ylabel("half peak-to-peak $X_{pp}$ (mm)")
        fig.suptitle(f"Multi-harmonic balance, m = {case.m:g}, n = {case.n:g}, "
                     f"{case.damper} damper, P = {case.P:g} N (dashed: unstable, Floquet)")
        name = f"multi_harmonic_{k + 1}"
        mf = ctx["mh_folds"]
        nf = len(mf[(mf.m == case.m) & (mf.n == case.n) & (mf.damper == str(case.damper))
                    & (mf.n_harmonics == max(hs))])
        folds_txt = (f"the {max(hs)}-harmonic path passes its {nf} folds without a jump"
                     if nf else "the path has no fold (single-valued response)")
        out.figure(name, fig, caption=(
            f"Multi-harmonic balance with pseudo-arclength continuation, m = {case.m:g}, "
            f"n = {case.n:g}: convergence in the number of odd harmonics; {folds_txt}; "
            "dashed: unstable by Floquet (Hill's method); time-domain cases marked."),
            data=["multi_harmonic", "time_domain", "td_sweep"])


def fig_superharmonic(out, inp: Inputs, ctx):
    mh = ctx["mh"]
    case = next((c for c in inp.multi_harmonic.cases if c.m > 1), None)
    if case is None:
        return
    g = mh[(mh.m == case.m) & (mh.n == case.n) & (mh.n_harmonics == max(inp.multi_harmonic.n_harmonics))]
    first = np.argmax(g.w_rad_s.to_numpy() > 100.0)  # the path up to 100 rad/s, first pass
    g = g.iloc[:first] if first > 0 else g
    fig, ax = new_figure(figsize=(7, 4.4))
    ax.plot(g.w_rad_s, g.X_3_m / g.X_1_m, color="#08519c", label="$X_3/X_1$")
    s = system(inp, case.m, case.n, case.damper)
    wn = pl.backbone(s, g.X_pp_m.to_numpy(), "exact")  # stiffness set by the total amplitude
    ax2 = ax.twinx()
    ax2.plot(g.w_rad_s, g.w_rad_s / wn, ":", color="gray", label="$r = \\omega/\\omega_{exact}(X_{pp})$")
    ax2.axhline(1 / 3, color="gray", lw=0.6)
    ax2.set_ylabel("frequency ratio r (-)")
    ax.set_xlabel("forcing frequency $\\omega$ (rad/s)")
    ax.set_ylabel("third-harmonic ratio $X_3/X_1$ (-)")
    ax.set_title("Superharmonic resonance near r = 1/3")
    ax.legend(loc="upper right", fontsize=7)
    ax2.legend(loc="center right", fontsize=7)
    out.figure("superharmonic", fig, caption=(
        f"Third harmonic along the {max(inp.multi_harmonic.n_harmonics)}-harmonic path (m = {case.m:g}): "
        "the superharmonic resonance peaks where the frequency ratio on the exact backbone at "
        "the total amplitude X_pp is near 1/3 (grey line); higher-order ones (1/5, 1/7) below."),
        data=["multi_harmonic"])


TRUST_TAGS = {"energy_ok": "ok", "use_harmonic_balance": "HB", "jump": "jump",
              "low_n": "n<0.5", "identical": "same"}


def fig_trust(out, ctx):
    tm = ctx["trust"]
    Ps = sorted(tm.P_N.unique())
    fig, axes = new_figure(1, len(Ps), figsize=(4.0 * len(Ps) + 0.8, 3.8), squeeze=False)
    im = None
    e_all = tm.max_rel_diff_energy_vs_hb.to_numpy(float) * 100
    top = float(np.nanmax(e_all)) if np.isfinite(e_all).any() else 40.0
    vmax = max(10.0, 10.0 * math.ceil(top / 10.0))  # the colour bar covers every cell
    for ax, P in zip(axes[0], Ps, strict=True):
        g = tm[tm.P_N == P]
        ms, ns = sorted(g.m.unique()), sorted(g.n.unique())
        Z = np.full((len(ns), len(ms)), np.nan)
        for r in g.itertuples():
            Z[ns.index(r.n), ms.index(r.m)] = r.max_rel_diff_energy_vs_hb
        im = ax.imshow(Z * 100, origin="lower", aspect="auto", cmap="viridis",
                       vmin=0, vmax=vmax, extent=(-0.5, len(ms) - 0.5, -0.5, len(ns) - 0.5))
        for r in g.itertuples():
            e = r.max_rel_diff_energy_vs_hb
            pct = "-" if not np.isfinite(e) else f"{100 * e:.0f}%"
            ax.text(ms.index(r.m), ns.index(r.n),
                    f"{pct} {TRUST_TAGS.get(r.verdict, r.verdict)}" + ("\n(jump)" if
                                                                   r.multivalued and r.verdict != "jump" else ""),
                    ha="center", va="center", fontsize=5.5,
                    color="white" if (not np.isfinite(e) or 100 * e < 0.6 * vmax) else "black")
        ax.set_xticks(range(len(ms)), [f"{m:g}" for m in ms])
        ax.set_yticks(range(len(ns)), [f"{n:g}" for n in ns])
        ax.grid(False)
        ax.set_xlabel("spring power m (-)")
        ax.set_ylabel("damper power n (-)")
        ax.set_title(f"P = {P:g} N", fontsize=9)
    if im is not None:
        cb = fig.colorbar(im, ax=list(axes[0]), shrink=0.9, pad=0.02)
        cb.set_label("max |X_E/X_HB - 1| (%)")
    n_multi = int(tm.multivalued.sum())
    out.figure("trust_map", fig, caption=(
        "Where the source's linearization can be trusted (illustrative damper): the largest "
        "difference |X_E/X_HB - 1| of the energy criterion from harmonic balance over the "
        f"frequencies where both have a single root, in % (colour bar, 0 to {vmax:g} %). 'same': m = 1, "
        "where the two criteria are identical by construction (no test of the energy "
        "criterion); 'ok': below 5 %; 'HB': use harmonic balance; 'jump': multivalued response "
        "(time domain or continuation needed); 'n<0.5': one harmonic is not enough, use the "
        f"multi-harmonic balance; '(jump)' marks the other multivalued cells ({n_multi} of "
        f"{len(tm)} cells are multivalued)."), data=["trust_map"])


def draw_early(out, inp: Inputs, ctx, ls):
    fig_p1(out, inp, ctx)
    fig_p2(out, inp, ctx)
    fig_p3(out, ctx)
    fig_p4(out, inp, ctx)
    fig_td_parity(out, ctx)


def draw_late(out, inp: Inputs, ctx, ls):
    fig_mh(out, inp, ctx)
    fig_superharmonic(out, inp, ctx)
    fig_trust(out, ctx)
