"""Comparison with the source: its printed numbers and its statements S1-S25 (spec section 4).

A statement is entered with value 1 ("the claim holds"). Our computed value is 1 where our
numbers support it, 0 where they refute it, and for a claim that holds only at some of the
amplitudes or frequency ranges the source leaves open, the fraction of the tested
conditions in which it holds (``fraction`` in the quantity). Status by the frame's rule:
``reproduced`` (holds; caveats in the note), ``not_reproducible`` (holds only in part: the
note gives where), ``source_error`` (the claim or formula is wrong; the note gives what
holds).
"""

from __future__ import annotations

import math

import numpy as np

from vibreport.numerics import power_law as pl

from . import transmissibility as tm
from .inputs import Inputs


def _frac(*conditions) -> float:
    """Fraction of the tested conditions in which a claim holds."""
    return float(np.mean([bool(c) for c in conditions]))


#: the amplitudes at which a statement with an unstated amplitude is tested (log grid)
X_TEST = np.geomspace(0.5e-3, 20e-3, 9)


def _over_X(pred, store: dict | None = None, sid: str = "") -> tuple[float, str]:
    """Fraction of :data:`X_TEST` where ``pred(X)`` holds, and where (text); the boolean
    array goes into ``store[sid]``."""
    ok = np.array([bool(pred(X)) for X in X_TEST])
    if store is not None:
        store[sid] = ok
    frac = float(ok.mean())
    test = f"of the {len(X_TEST)} tested amplitudes {X_TEST[0] * 1e3:g}-{X_TEST[-1] * 1e3:g} mm"
    if ok.all():
        return frac, f"holds at all {len(X_TEST)} tested amplitudes ({test[7:]})"
    if not ok.any():
        return frac, f"holds at none {test}"
    Xs = X_TEST[ok] * 1e3
    return frac, (f"holds in part, at {ok.sum()} {test} (X = {Xs.min():.3g} to {Xs.max():.3g} "
                  "mm)")


def _status(frac: float) -> str | None:
    """The one rule for statements: holds everywhere tested: the rule's own (reproduced);
    otherwise not_reproducible (holds in part or nowhere; the note says where)."""
    return None if frac == 1.0 else "not_reproducible"


def _f(x, d=4):
    return f"{x:.{d}g}"


def _sum(ctx, fig, crit, **kv):
    """The regression row of ``fig`` at ``kv``; computed alone if the figure does not draw it.

    A statement about, say, m = 3 at 10 mm is tested at m = 3 and 10 mm whatever powers
    and amplitudes the user's sweeps draw.
    """
    import pandas as pd

    t = ctx["tr_sum"]
    sel = t[(t.figure == fig) & (t.criterion == crit)]
    for k, v in kv.items():
        sel = sel[np.isclose(sel[k], v)]
    if len(sel):
        return sel.iloc[0]
    inp = ctx["inp"]
    sw = inp.sweeps
    m, n = {"fig_3_10": (kv.get("m"), sw.fig310_n), "fig_3_11": (sw.fig311_m, kv.get("n")),
            "fig_3_12": (sw.fig312.m, sw.fig312.n)}[fig]
    return pd.Series({"m": m, "n": n, "X_m": kv["X_m"], **tm.summary(inp, m, n, kv["X_m"], crit)})


def numbers(inp: Inputs, ctx: dict) -> dict:
    """Every number the statements and the template cite."""
    sw = inp.sweeps
    E, H = "energy", "harmonic_balance"
    r = {}
    # S12: TR_max at X = 10 mm and 1 mm for every m (n = 1)
    r["s12_m"] = sorted({*sw.fig310_m, 1.0, 3.0})
    r["s12_10mm"] = [float(_sum(ctx, "fig_3_10", E, m=m, X_m=1e-2).TR_max) for m in r["s12_m"]]
    r["s12_1mm"] = [float(_sum(ctx, "fig_3_10", E, m=m, X_m=1e-3).TR_max) for m in r["s12_m"]]
    # S14: n = 0.2 vs n = 1 at 10 mm and 1 mm
    for X, tag in ((1e-2, "10"), (1e-3, "1")):
        a, b = _sum(ctx, "fig_3_11", E, n=0.2, X_m=X), _sum(ctx, "fig_3_11", E, n=1.0, X_m=X)
        r[f"s14_{tag}"] = {"TRmax_02": a.TR_max, "TRmax_1": b.TR_max, "TR3_02": a.TR_3,
                           "TR3_1": b.TR_3, "TR5_02": a.TR_5, "TR5_1": b.TR_5}
    # S21: TR(3) of the design (fig 3.12) against the linear curve (fig 3.10, m = 1)
    r["s21_TR3"] = {X: (float(_sum(ctx, "fig_3_12", E, X_m=X).TR_3),
                        float(_sum(ctx, "fig_3_10", E, m=1.0, X_m=X).TR_3)) for X in (1e-2, 1e-3)}
    # S15: fig 3.12
    f12 = ctx["tr_sum"][(ctx["tr_sum"].figure == "fig_3_12") & (ctx["tr_sum"].criterion == E)]
    f12 = f12.sort_values("X_m")
    r["s15_TR3"] = f12.TR_3.tolist()
    r["s15_TRmax"] = f12.TR_max.tolist()
    r["s15_X"] = f12.X_m.tolist()
    # S16-S18: common axis
    lin, nl = sw.fig313_linear, sw.fig313_nonlinear
    for X, tag in ((1e-3, "1"), (1e-2, "10")):
        r[f"ca_nl_{tag}"] = tm.common_axis(inp, nl.m, nl.n, X, E)
    r["ca_lin"] = tm.common_axis(inp, lin.m, lin.n, 1e-3, E)
    s_nl, s_lin = tm.system(inp, nl.m, nl.n), tm.system(inp, lin.m, lin.n)
    for crit in (E, H):
        pk_lin = tm.peak(s_lin, 1e-3, crit)[0]
        r[f"x_peak_cross_{crit}"] = tm.crossover(
            lambda X, c=crit, p=pk_lin: tm.peak(s_nl, X, c)[0] - p, 1e-4, 5e-2)
        r[f"x_wn_cross_{crit}"] = tm.crossover(
            lambda X, c=crit: float(s_nl.w_n(X, c)) - inp.w_n0, 1e-4, 5e-2)
        r0lin = tm.peak(s_lin, 1e-3, crit)[1]  # linear peak at r0 = r
        r[f"x_peakloc_cross_{crit}"] = tm.crossover(
            lambda X, c=crit, q=r0lin: tm.common_axis(inp, nl.m, nl.n, X, c)["r0_peak"] - q,
            1e-4, 5e-2)
    # S19: largest relative difference of the two curves at 1 mm for r0 < 1.5
    r0 = sw.fig314_r0[sw.fig314_r0 > 0]
    w = r0 * inp.w_n0
    a = pl.prescribed_amplitude(s_nl, 1e-3, w, E)["TR"]
    b = pl.prescribed_amplitude(s_lin, 1e-3, w, E)["TR"]
    r["s19_maxdiff"] = float(np.max(np.abs(a / b - 1)))
    # time domain
    td = ctx["td"]["time_domain"]
    # headlines: maxima over every run the page shows (headlines.py)
    h = ctx["headlines"]
    r["td_xpp_over_x1_max"] = h["xpp_x1"]["value"]
    r["td_trpk_over_tr1_max"] = h["trpk_tr1"]["value"]
    r["td_err_energy_max"] = h["en_X"]["abs"]
    r["td_err_hb_max"] = h["hb_X"]["abs"]
    r["td_trerr_energy_max"] = h["en_TR"]["abs"]
    r["td_trerr_hb_max"] = h["hb_TR"]["abs"]
    low = td[td.n < 0.5]
    r["td_low_n_err"] = low.err_hb.tolist()
    r["kappa"] = {"E3": float(pl.kappa(3.0, E)), "H3": float(pl.kappa(3.0, H)),
                  "X3": float(pl.kappa_exact(3.0))}
    r["wE_over_wexact_3"] = math.sqrt(r["kappa"]["E3"] / r["kappa"]["X3"])
    r["wHB_over_wexact_3"] = math.sqrt(r["kappa"]["H3"] / r["kappa"]["X3"])
    wn = tm.fig39_table(inp)
    lin_wn = wn[(wn.m == 1.0) & (wn.backbone == E)].w_n_rad_s
    r["s11_spread"] = float(lin_wn.max() / lin_wn.min() - 1) if len(lin_wn) else math.nan
    dec = ctx["decision"]
    r["s20"] = {row["P_N"]: (row["design_TR_1"], row["linear_TR_1"]) for row in dec["per_P"]}
    return r


def compare_all(out, inp: Inputs, ctx: dict) -> None:
    # ---- printed numbers
    out.compare("p.mass", 56.5 + 50.0 + 100.0)
    out.compare("p.Cd", 180300.0 / 2.0**0.8)
    m = inp.spring.design_power
    out.compare("p.k", 180300.0 / 5.673**m, note=(
        f"with m = {m:g} the source's own equation 180.3 kN = k x 5.673^m gives "
        f"k = {180300.0 / 5.673**m:.5g} N/mm^{m:g}; the printed 5.673 mm implies m = "
        f"{math.log(180.3e3 / 1000) / math.log(5.673):.4f}."))
    out.compare("p.deflection", 1e3 * (180300.0 / inp.k_m(m)) ** (1 / m))
    out.compare("p.integral_m1", float(pl.kappa(1.0, "energy")))
    out.compare("p.integral_n1", float(pl.gamma_factor(1.0)))
    out.compare("p.P_static", (56.5 + 50.0) * 9.81 + 100 * 9.81)
    out.compare("p.P_bump", 206.0 * 289.35 + 2060.0)

    r = numbers(inp, ctx)
    ctx["numbers"] = r
    holds = 1.0
    ok_store = ctx.setdefault("statement_X", {})
    sw = inp.sweeps
    E = "energy"

    def st(sid, value, status=None, note=""):
        out.compare(sid, value, status=status, note=note)

    st("S1", holds, note="with sign-preserving powers |x|^m sgn x; c1, k1 of (3.1) mean c_n, k_m.")
    st("S2", holds, note=("by construction of the model (kind structural, not a reproduction): "
        f"single-harmonic assumption; in the time domain X_pp/X_1 reaches "
        f"{_f(r['td_xpp_over_x1_max'])} and TR_pk/TR_1 reaches {_f(r['td_trpk_over_tr1_max'])}."))
    st("S3", holds, note=("gamma(n) = (2/sqrt(pi)) Gamma(n/2+1)/Gamma(n/2+3/2); identical to "
                          "harmonic balance of the damper."))
    st("S4", holds, note=(
        "holds under the consistent reading the study adopts (ambiguities): w gamma_m = "
        f"2/(m+1), so k_eq = 2/(m+1) k_m X^(m-1) (kappa_E(3) = {r['kappa']['E3']:g}); the "
        "printed stray w is a slip (claim slip_omega)."))
    st("S5", holds, note=("by construction of the model (kind structural, not a reproduction): "
        "true for the quarter cycle aligned with the motion; with the printed fixed limits "
        "the integrals depend on phi; the result is unaffected."))
    st("S6", holds, note=(
        "gamma(1) = kappa_E(1) = 1; necessary, not sufficient: harmonic balance passes it too "
        f"and differs by {r['kappa']['H3'] / r['kappa']['E3'] - 1:.0%} at m = 3."))
    st("S7", holds, note="tan(phi) = c_eq w/(k_eq - M w^2) (atan2).")
    st("S8", holds, note="P^2 = (k_eq X - M X w^2)^2 + (c_eq X w)^2.")
    st("S9", holds, note=(
        f"a first-harmonic TR; against the time domain (n >= 0.5) the energy criterion errs by "
        f"up to {r['td_trerr_energy_max']:.1%} on TR_1, harmonic balance by {r['td_trerr_hb_max']:.1%}."))
    st("S10", holds, note=(
        "holds under the consistent reading (ambiguities): w_n = sqrt(2 k_m X^(m-1)/((m+1) M)), "
        f"which for m = 3 is {1 - r['wE_over_wexact_3']:.1%} below the exact backbone; the "
        "printed stray w of (3.9) is a slip (claim slip_omega)."))
    st("S11", 1.0 if r["s11_spread"] < 1e-12 else 0.0, note=(
        f"{inp.w_n0:.5g} rad/s for every X; for m > 1 w_n rises like X^((m-1)/2)."))
    ms = ", ".join(_f(x) for x in r["s12_10mm"])
    part = "not_reproducible"
    fr, where = _over_X(lambda X: max(r["s12_m"], key=lambda m: tm.peak(
        tm.system(inp, m, sw.fig310_n), X, E)[0]) == 3.0, ok_store, "S12")
    st("S12", fr, _status(fr), note=(f"{where} (the m = 3 peak the highest); at X = 10 mm: TR_max = {ms} for m = "
        f"{', '.join(f'{m:g}' for m in r['s12_m'])}; at X = 1 mm the order reverses "
        f"({_f(r['s12_1mm'][0])} falling to {_f(r['s12_1mm'][-1])}). 'Stable' does not hold: "
        "the linearized system is asymptotically stable for every m, n > 0."))
    st("S13", math.nan, "not_reproducible",
       note="not checked: spring manufacturability belongs to the sizing study.")
    a, b = r["s14_10"], r["s14_1"]
    s02, s1 = tm.system(inp, sw.fig311_m, 0.2), tm.system(inp, sw.fig311_m, 1.0)
    fr, where = _over_X(lambda X: tm.tr(s02, X, 5.0, E) < tm.tr(s1, X, 5.0, E), ok_store, "S14")
    st("S14", fr, _status(fr), note=(
        f"{where} (TR(5) of n = 0.2 below n = 1): at X = 10 mm (TR_max {_f(a['TRmax_02'])} vs {_f(a['TRmax_1'])}, TR(3) "
        f"{_f(a['TR3_02'])} vs {_f(a['TR3_1'])}, TR(5) {_f(a['TR5_02'])} vs {_f(a['TR5_1'])}); "
        f"not at X = 1 mm, where n = 0.2 isolates worst (TR(5) {_f(b['TR5_02'])} vs "
        f"{_f(b['TR5_1'])})."))
    st("S15", _frac(r["s15_TR3"] == sorted(r["s15_TR3"], reverse=True),
                    r["s15_TRmax"] == sorted(r["s15_TRmax"], reverse=True)), part, note=(
        f"holds in part (fraction over TR(3) and TR_max), for r > sqrt(2) only: TR(3) = {', '.join(_f(x, 3) for x in r['s15_TR3'])} at X = "
        f"{', '.join(f'{x * 1e3:g}' for x in r['s15_X'])} mm, but TR_max = "
        f"{', '.join(_f(x) for x in r['s15_TRmax'])} (the opposite trend); not a proportionality."))
    n1, n10, ln = r["ca_nl_1"], r["ca_nl_10"], r["ca_lin"]
    nl_ = sw.fig313_nonlinear
    ca = {X: tm.common_axis(inp, nl_.m, nl_.n, X, E) for X in X_TEST}
    fr, where = _over_X(lambda X: ca[X]["r0_peak"] < ln["r0_peak"], ok_store, "S16")
    st("S16", fr, _status(fr), note=(
        f"{where}: on the common axis r0 = w/w_n0, holds up to about 1 mm: at 1 mm the non-linear peak is "
        f"at r0 = {_f(n1['r0_peak'])} (linear {_f(ln['r0_peak'])}), TR > 1 ends at "
        f"{_f(n1['r0_TR1'])} (linear {_f(ln['r0_TR1'])}); at 10 mm the peak is at r0 = "
        f"{_f(n10['r0_peak'])}. Peak location switches at X = "
        f"{r['x_peakloc_cross_energy'] * 1e3:.3g} mm, w_n order at "
        f"{r['x_wn_cross_energy'] * 1e3:.4g} mm (harmonic balance "
        f"{r['x_peakloc_cross_harmonic_balance'] * 1e3:.3g} and "
        f"{r['x_wn_cross_harmonic_balance'] * 1e3:.4g} mm)."))
    fr, where = _over_X(lambda X: ca[X]["wn_ratio"] < 1, ok_store, "S17")
    st("S17", fr, _status(fr), note=(
        f"{where}, as S16 and S18: the non-linear spring is softer than the linear one below X = "
        f"{r['x_wn_cross_energy'] * 1e3:.4g} mm (w_n/w_n0 = {_f(n1['wn_ratio'])} at 1 mm, "
        f"{_f(n10['wn_ratio'])} at 10 mm)."))
    fr, where = _over_X(lambda X: ca[X]["TR_max"] < ln["TR_max"], ok_store, "S18")
    st("S18", fr, _status(fr), note=(
        f"{where}, for X < {r['x_peak_cross_energy'] * 1e3:.3g} mm (harmonic balance "
        f"{r['x_peak_cross_harmonic_balance'] * 1e3:.3g} mm): TR_max {_f(n1['TR_max'])} vs "
        f"{_f(ln['TR_max'])} at 1 mm, {_f(n10['TR_max'])} at 10 mm."))
    st("S19", holds, note=("holds: the source's Fig. 3.14 zooms on the beginning because the "
        f"heavily damped curves coincide there: at X = 1 mm the two differ by at most "
        f"{r['s19_maxdiff']:.2%} for r0 < 1.5."))
    s20 = "; ".join(f"P = {P:g} N: {d:.3f} vs linear {lin:.3f}" for P, (d, lin) in r["s20"].items())
    s12d, s11l = tm.system(inp, sw.fig312.m, sw.fig312.n), tm.system(inp, 1.0, 1.0)
    cond = [tm.tr(s12d, X, 3.0, E) < tm.tr(s11l, X, 3.0, E) for X in X_TEST]
    cond += [d < lin for d, lin in r["s20"].values()]
    fr = float(np.mean(cond))
    w_iso = ctx["decision"]["w_isolation_rad_s"]
    st("S20", fr, _status(fr), note=(
        f"holds in {sum(cond)} of {len(cond)} tested conditions: prescribed X, TR(3) of the "
        f"design below the linear one at {sum(cond[:len(X_TEST)])} of {len(X_TEST)} amplitudes "
        f"{X_TEST[0] * 1e3:g}-{X_TEST[-1] * 1e3:g} mm (better isolation above sqrt(2), but a "
        f"higher peak); prescribed force at {w_iso:.4g} rad/s (source damper, harmonic "
        f"balance, TR_1): {s20}."))
    fr, where = _over_X(lambda X: tm.tr(s12d, X, 3.0, E) < tm.tr(s11l, X, 3.0, E), ok_store, "S21")
    st("S21", fr, _status(fr), note=(
        f"{where} (TR(3) below the linear one): TR(3) of m = 3, n = 0.8 against m = n = 1 is "
        f"{r['s21_TR3'][1e-2][0]:.3f} vs {r['s21_TR3'][1e-2][1]:.3f} at 10 mm but "
        f"{r['s21_TR3'][1e-3][0]:.3f} vs {r['s21_TR3'][1e-3][1]:.3f} at 1 mm; "
        "it holds at large amplitude (X of about 5 mm or more) in the isolation range only: both "
        "changes lower zeta_eq, which improves TR above sqrt(2) and raises the peak; at small "
        "amplitude or force n < 1 stiffens the suspension."))
    st("S22", 0.0, "not_reproducible", note=("a design judgement, not a number: the page "
        "shows the trade-off it names (isolation above sqrt(2) w_n against the resonance peak, "
        "Table design_comparison); manufacturability is outside the model."))
    st("S23", holds, note=("holds as a statement: harmonic (Fourier) balance solves these "
        f"equations (the multi-harmonic section); but the source's own derivation does not use "
        f"it for the spring: first-harmonic balance gives kappa = {r['kappa']['H3']:g} instead of "
        f"the derivation's {r['kappa']['E3']:g} at m = 3."))
    st("S24", 0.0, "not_reproducible", note=("does not hold: "
        "the linear limit cannot tell the two spring coefficients apart; the time domain can: "
        f"energy criterion off by up to {r['td_err_energy_max']:.1%} in X_1, harmonic balance by "
        f"{r['td_err_hb_max']:.1%} (n >= 0.5)."))
    st("S25", holds, note=(
        "56.5 + 50 + 100 = 206.5 kg; 180300/2^0.8 = 103555.16 (unit N s^0.8/m^0.8); "
        "1000 N/mm^3 with m = 3."))


def _mh_check(ctx: dict, hmax: int) -> list[dict]:
    """Time-domain runs on the paths: symmetry breaking, periodicity, MHB error."""
    mt = ctx["mh_td"]
    out = []
    for r in ctx["td"]["td_mh_check"].itertuples():
        row = mt[(mt.case == r.case) & (mt.n_harmonics == hmax)]
        out.append({"case": r.case, "m": r.m, "n": r.n, "w_rad_s": r.w_rad_s,
                    "X2_over_X1": r.X_2_m / r.X_1_m, "converged": bool(r.converged),
                    "err_X_pp": float(row.err_X_pp.iloc[0]) if len(row) else float("nan"),
                    "err_X_1": float(row.err_X_1.iloc[0]) if len(row) else float("nan")})
    return out


def results(inp: Inputs, ctx: dict) -> dict:
    """Scalars for the template."""
    r = ctx["numbers"]
    folds = ctx["folds"]
    sw = inp.time_domain.sweep
    sel = folds[(folds.m == sw.m) & (folds.n == sw.n) & (folds.damper == str(sw.damper))]
    return {
        "w_n0": inp.w_n0, "zeta_ref": inp.c_n(1.0) / (2 * math.sqrt(inp.k_m(1.0) * inp.mass)),
        "kappa_E3": r["kappa"]["E3"], "kappa_HB3": r["kappa"]["H3"], "kappa_ex3": r["kappa"]["X3"],
        "wE_over_wexact_3": r["wE_over_wexact_3"], "wHB_over_wexact_3": r["wHB_over_wexact_3"],
        "td_err_energy_max": r["td_err_energy_max"], "td_err_hb_max": r["td_err_hb_max"],
        "td_trerr_energy_max": r["td_trerr_energy_max"], "td_trerr_hb_max": r["td_trerr_hb_max"],
        "td_low_n_err": r["td_low_n_err"], "td_trpk_over_tr1_max": r["td_trpk_over_tr1_max"],
        "x_peak_cross_mm": r["x_peak_cross_energy"] * 1e3,
        "x_wn_cross_mm": r["x_wn_cross_energy"] * 1e3,
        "folds_hb": sel[sel.criterion == "harmonic_balance"].w_rad_s.tolist(),
        "folds_energy": sel[sel.criterion == "energy"].w_rad_s.tolist(),
        "jumps": ctx.get("jumps", []),
        "mh_folds": ctx["mh_folds"][(ctx["mh_folds"].m == sw.m)].to_dict("records"),
        "mh_td": ctx["mh_td"][ctx["mh_td"].n < 0.5].to_dict("records"),
        "n_td_runs": int(sum(len(lane) for lane in ctx["plan"].lanes)),
        "mh_check": _mh_check(ctx, max(inp.multi_harmonic.n_harmonics)),
    }
