"""Every verdict on the page, computed for the inputs used (``out.claim``).

The template renders these sentences; it holds no verdict word or input value. Each
claim cites the tables and figures that show its numbers. Claims ``about="source"``
are statements about the source document itself.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .frame import claim


def _hz(w: float) -> str:
    return f"{w / (2 * math.pi):.3g} Hz"


def _w(w: float) -> str:
    return f"{w:.4g} rad/s ({_hz(w)})"


def _pct(x: float, d: int = 1) -> str:
    return "n/a" if not np.isfinite(x) else f"{100 * x:+.{d}f} %"


def _apct(x: float, d: int = 1) -> str:
    return "n/a" if not np.isfinite(x) else f"{100 * abs(x):.{d}f} %"


def _g(x: float, d: int = 4) -> str:
    return "n/a" if x is None or not np.isfinite(x) else f"{x:.{d}g}"


def _mn(m: float, n: float) -> str:
    return f"$m = {m:g}$, $n = {n:g}$"


def force_verdict(out, inp, ctx) -> None:
    """The verdict under a force applied to the mass at the isolation frequency."""
    d = ctx["decision"]
    per = d["per_P"]
    if not per:
        claim(out, "answer_force", "No force case with the source's damper is configured, so "
              "there is no verdict under a prescribed force.", verdict="not computed")
        return
    worse = [p for p in per if p["design_TR_1"] > p["linear_TR_1"]]
    verdict = ("worse" if len(worse) == len(per) else "better" if not worse else "mixed")
    parts = "; ".join(
        f"$P$ = {p['P_N']:g} N: $TR_1$ = {p['design_TR_1']:.3f} for the design against "
        f"{p['linear_TR_1']:.3f} for $m = n = 1$" for p in per)
    where = _w(d["w_isolation_rad_s"])
    claim(out, "answer_force", (
        f"With a harmonic force applied to the mass at {where} (the isolation range, "
        f"{d['w_isolation_rad_s'] / inp.w_n0:.3g} $\\omega_{{n0}}$), the source's design "
        f"{_mn(d['design_m'], d['design_n'])} with the source's damper isolates **{verdict}** "
        f"than the linear suspension ({parts})."), verdict=verdict,
        value=per[0]["design_TR_1"] - per[0]["linear_TR_1"],
        evidence=["table:design_comparison", "figure:source_damper_forced"])
    tdd = ctx["td"]["td_decision"]
    ok = tdd[tdd.steady_state == "periodic"]
    # candidates closer to the best than harmonic balance is to the time domain are a tie
    tol = float(ok.err_TR_hb.abs().max()) if len(ok) else 1e-3
    texts = []
    for p in per:
        tied = [(m, n, t) for m, n, t in p["ranking"] if t <= p["best_TR_1"] * (1 + tol)]
        if len(tied) > 1:
            names = " and ".join(f"{_mn(m, n)} ($TR_1$ = {t:.4f})" for m, n, t in tied)
            texts.append(f"at {p['P_N']:g} N a tie between {names}, closer than harmonic "
                         f"balance is to the time domain ({_apct(tol, 2)})")
        else:
            texts.append(f"at {p['P_N']:g} N {_mn(p['best_m'], p['best_n'])} ($TR_1$ = "
                         f"{p['best_TR_1']:.3f}, largest $TR_1$ over the frequencies "
                         f"{p['peak_best']:.3f})")
    claim(out, "best_force", f"The best candidate at {where}: {'; '.join(texts)}.",
          verdict=("tie" if len(per[0]["ranking"]) > 1 and per[0]["ranking"][1][2]
                   <= per[0]["best_TR_1"] * (1 + tol)
                   else f"m = {per[0]['best_m']:g}, n = {per[0]['best_n']:g}"),
          value=per[0]["best_TR_1"], evidence=["table:design_comparison"])
    if len(ok):
        worst = float(ok.err_TR_hb.abs().max())
        runs = "; ".join(f"{_mn(r.m, r.n)}, {r.P_N:g} N: $TR_1$ = {r.TR_1:.4f} (harmonic "
                         f"balance {r.TR_hb:.4f})" for r in ok.itertuples())
        claim(out, "td_confirms", (
            f"The time domain at {where}, run for exactly these cases, "
            f"{'confirms' if worst < 0.01 else 'does not confirm'} the harmonic-balance values "
            f"behind the verdict to {_apct(worst, 2)} ({runs})."),
            verdict="confirms" if worst < 0.01 else "does not confirm", value=worst,
            evidence=["table:td_decision"])
    else:
        claim(out, "td_confirms", "The time-domain runs behind the force verdict found no "
              "periodic steady state.", verdict="not confirmed", evidence=["table:td_decision"])


def accuracy(out, inp, ctx) -> None:
    """Headlines: maxima over every case shown."""
    h = ctx["headlines"]
    hbx, hbt, enx, ent = h["hb_X"], h["hb_TR"], h["en_X"], h["en_TR"]
    ev = ["table:time_domain", "table:td_overlay", "table:td_decision",
          "figure:time_domain_parity"]
    claim(out, "hb_error", (
        f"Over the {hbx['count']} time-domain runs the page shows with $n \\ge 0.5$, harmonic "
        f"balance is within {_apct(hbx['abs'])} of the first harmonic $X_1$ (largest at "
        f"{hbx['label']}) and within {_apct(hbt['abs'])} in $TR_1$ (at {hbt['label']})."),
        verdict=f"within {_apct(hbx['abs'])}", value=hbx["abs"], evidence=ev)
    claim(out, "energy_error", (
        f"The source's energy criterion errs by up to {_pct(enx['value'])} in $X_1$ (at "
        f"{enx['label']}) and {_pct(ent['value'])} in $TR_1$ (at {ent['label']}), over the "
        f"same runs."), verdict=f"up to {_pct(enx['value'])}", value=enx["value"], evidence=ev)
    lo = h["low_n_hb_X"]
    if lo["count"]:
        claim(out, "low_n_error", (
            f"For $n < 0.5$ a single harmonic errs by up to {_pct(lo['value'])} in $X_1$ (at "
            f"{lo['label']}); the multi-harmonic balance is needed there."),
            verdict=f"up to {_pct(lo['value'])}", value=lo["value"],
            evidence=["table:time_domain", "table:mh_vs_td"])
    t, x, pk = h["trpk_tr1"], h["xpp_x1"], h["trpk"]
    claim(out, "peak_force", (
        f"The peak transmitted force exceeds its first harmonic by up to "
        f"{_apct(t['value'] - 1, 0)} ($TR_{{pk}}/TR_1$ = {_g(t['value'], 3)} at {t['label']}), "
        f"and the half peak-to-peak travel exceeds $X_1$ by up to {_apct(x['value'] - 1, 0)} "
        f"($X_{{pp}}/X_1$ = {_g(x['value'], 3)} at {x['label']}), over all "
        f"{h['n_runs']} periodic runs and attractors shown. The largest peak force of them is "
        f"{_g(pk['value'], 3)} $P$ ({pk['label']}): a design load taken from the first harmonic "
        f"would miss it."), verdict=f"up to {_g(t['value'], 3)} x",
        value=t["value"], evidence=[f"table:{name}" for name in h["tables"]])


def folds(out, inp, ctx) -> None:
    fd = ctx["folds"]
    rows = []
    for key, g in fd.groupby(["damper", "m", "n", "P_N"], sort=True):
        hb = sorted(g[g.criterion == "harmonic_balance"].w_rad_s)
        en = sorted(g[g.criterion == "energy"].w_rad_s)
        if len(hb) == len(en) and hb:
            rows.append((key, hb, [e / h - 1 for e, h in zip(en, hb, strict=True)]))
    if not rows:
        claim(out, "jumps", "No configured case has a jump (every response is single-valued on "
              "the frequency grid).", verdict="no jumps", evidence=["table:folds"])
        return
    txt = "; ".join(f"{_mn(k[1], k[2])}, {k[0]} damper, {k[3]:g} N: harmonic balance folds at "
                    + " and ".join(_w(w) for w in hb) + ", the energy criterion "
                    + " and ".join(_pct(e) for e in err) for k, hb, err in rows)
    allerr = [e for _, _, err in rows for e in err]
    early = all(e < 0 for e in allerr)
    # the converged jump band: the two highest folds of each multi-harmonic path at its
    # largest harmonic count (the primary resonance; superharmonic folds lie below)
    mf, bands, ev_mh = ctx.get("mh_folds", pd.DataFrame()), [], []
    if len(mf):
        for (m, n, d, P), g in mf.groupby(["m", "n", "damper", "P_N"], sort=True):
            g = g[g.n_harmonics == g.n_harmonics.max()].sort_values("w_rad_s")
            if len(g) >= 2:
                lo, hi = float(g.w_rad_s.iloc[-2]), float(g.w_rad_s.iloc[-1])
                bands.append(f"{_mn(m, n)}, {d} damper, {P:g} N: {lo:.4g}-{hi:.4g} rad/s "
                             f"({lo / (2 * math.pi):.3g}-{hi / (2 * math.pi):.3g} Hz) with "
                             f"{int(g.n_harmonics.iloc[0])} harmonics")
        ev_mh = ["table:mh_folds"] if bands else []
    if bands:
        txt += ". Converged jump band (multi-harmonic balance): " + "; ".join(bands)
    claim(out, "jumps", f"Jumps: {txt}.",
          verdict=(f"energy folds {_apct(min(allerr, key=abs), 0)} to "
                   f"{_apct(max(allerr, key=abs), 0)} {'early' if early else 'off'}"),
          value=max(allerr, key=abs),
          evidence=["table:folds", "figure:forced_response", *ev_mh])
    jm = ctx.get("jumps", [])
    if jm:
        claim(out, "td_jumps", "In the time-domain sweeps " + ", ".join(
            f"the {j['direction']}-sweep jumps between {j['w_from']:.5g} and {j['w_to']:.5g} "
            f"rad/s ($X_1$ {j['X_from_m'] * 1e3:.4g} to {j['X_to_m'] * 1e3:.4g} mm)"
            for j in jm) + ".", verdict=f"{len(jm)} jumps", value=len(jm),
            evidence=["table:td_sweep", "figure:forced_response"])
    else:
        claim(out, "td_jumps", "The time-domain sweeps show no jump.", verdict="no jumps",
              evidence=["table:td_sweep"])


def trust(out, inp, ctx) -> None:
    tm = ctx["trust"]
    c = tm.verdict.value_counts()
    nm = int(tm.multivalued.sum())
    k = {v: int(c.get(v, 0)) for v in ("identical", "low_n", "jump", "energy_ok",
                                       "use_harmonic_balance")}
    claim(out, "trust", (
        f"Trust map ({len(tm)} cells of $m$, $n$, $P$, each in one class): in {k['identical']} "
        f"cells ($m = 1$) the two spring criteria are identical by construction; in "
        f"{k['low_n']} ($n < 0.5$) one harmonic is not enough; {k['jump']} more have a jump "
        f"(multivalued, the time domain or continuation is needed); of the remaining "
        f"{k['energy_ok'] + k['use_harmonic_balance']} the energy criterion is within 5 % of "
        f"harmonic balance in {k['energy_ok']} and off by more in {k['use_harmonic_balance']}. "
        f"Counted over every class, {nm} cells are multivalued."),
        verdict=f"{int(c.get('energy_ok', 0))} cells ok", value=int(
            c.get("energy_ok", 0)), evidence=["table:trust_map", "figure:trust_map"])


def linearization(out, inp, ctx) -> None:
    r = ctx["numbers"]
    claim(out, "softer_below", (
        f"On the common axis $r_0 = \\omega/\\omega_{{n0}}$ the design spring is softer than the "
        f"linear one only below $X$ = {r['x_wn_cross_energy'] * 1e3:.4g} mm, and its resonance "
        f"peak is lower only below {r['x_peak_cross_energy'] * 1e3:.3g} mm (energy criterion; "
        f"harmonic balance {r['x_wn_cross_harmonic_balance'] * 1e3:.4g} and "
        f"{r['x_peak_cross_harmonic_balance'] * 1e3:.3g} mm). This holds for a spring without "
        f"preload, measured from its unloaded length."), verdict=(
            f"below {r['x_wn_cross_energy'] * 1e3:.4g} mm"), value=r["x_wn_cross_energy"],
        unit="m", evidence=["figure:fig_3_13", "figure:fig_3_14"])


def mh(out, inp, ctx) -> None:
    mf = ctx["mh_folds"]
    hs = sorted(inp.multi_harmonic.n_harmonics)
    if not len(mf):
        claim(out, "mh_folds", "The multi-harmonic paths have no fold.", verdict="no folds",
              evidence=["table:mh_folds"])
    else:
        parts = []
        for (m, n), g in mf.groupby(["m", "n"]):
            top = g[g.n_harmonics == hs[-1]].sort_values("w_rad_s")
            h1 = g[g.n_harmonics == hs[0]].sort_values("w_rad_s")
            main = top.iloc[-2:]  # the highest fold pair: the primary resonance
            parts.append(f"{_mn(m, n)}: with {hs[-1]} harmonics the primary folds lie at "
                         + ", ".join(f"{w:.6g}" for w in main.w_rad_s) + " rad/s (one harmonic "
                         + ", ".join(f"{w:.6g}" for w in h1.iloc[-2:].w_rad_s)
                         + f"), {len(top) - len(main)} more folds below belong to "
                         "superharmonic resonances")
        claim(out, "mh_folds", "; ".join(parts) + ". Every fold is located on the extended "
              "system (or by bisection of the tangent's frequency component).",
              verdict="located", evidence=["table:mh_folds", "figure:multi_harmonic_1"])
    if len(ctx.get("stab", {}).get("mh_attractors", ())):
        return  # the attractors (a stability computation) are the verdicts on these points
    for c in ctx["td"]["td_mh_check"].itertuples():
        if c.steady_state != "periodic":
            v, t = "no periodic steady state", "the response is not $T$-periodic within the " \
                "period budget"
        elif c.X_2_m > 1e-3 * c.X_1_m:
            v, t = "asymmetric", (f"the attractor breaks the symmetry ($X_2/X_1$ = "
                                  f"{c.X_2_m / c.X_1_m:.3f}), which odd harmonics cannot represent")
        else:
            v, t = "symmetric", "the attractor is symmetric and $T$-periodic"
        claim(out, f"mh_check_{c.case}", f"{_mn(c.m, c.n)} at {c.w_rad_s:g} rad/s ({c.case}): "
              f"{t}.", verdict=v, evidence=["table:td_mh_check"])


def amplitude(out, inp, ctx) -> None:
    """The source's claims rest on an unstated amplitude: which hold together where."""
    from .source import X_TEST

    sx = ctx.get("statement_X", {})
    need = [k for k in ("S12", "S14", "S16", "S18") if k in sx]
    if not need:
        return
    both = np.logical_and.reduce([sx[k] for k in need])
    each = "; ".join(f"{k} at " + (", ".join(f"{x * 1e3:.3g}" for x in X_TEST[sx[k]]) or "none")
                     for k in need)
    claim(out, "amplitude", (
        "The source's conclusions rest on an amplitude it does not state: over "
        f"{len(X_TEST)} amplitudes {X_TEST[0] * 1e3:g}-{X_TEST[-1] * 1e3:g} mm, "
        + (f"{', '.join(need)} hold together at {int(both.sum())} of them" if both.any() else
           f"no single amplitude makes {', '.join(need)} hold together")
        + f" (mm: {each})."), verdict=("no common amplitude" if not both.any()
                                         else f"{int(both.sum())} common amplitudes"),
        value=int(both.sum()), about="source", evidence=["table:tr_summary"])


def source_claims(out, inp, ctx) -> None:
    r = ctx["numbers"]
    claim(out, "slip_omega", "The printed $\\omega$ in (3.9) and (3.17) is a slip (it makes "
          "$k_1$ and $\\omega_n$ dimensionally wrong); the study uses the consistent reading "
          "$\\omega\\gamma_m = 2/(m+1)$, which passes the source's own $m = 1$ check.",
          verdict="slip", about="source", evidence=["table:backbone_accuracy"])
    s20 = r["s20"]
    holds = [d < lin for d, lin in s20.values()]
    claim(out, "s20", "The source's \"non-linear suspension gives better results than the "
          "linear\" (S20) " + ("holds" if all(holds) else "does not hold" if not any(holds)
                              else "holds in part") + " for the source's design "
          f"($m = {inp.spring.design_power:g}$, $n = {inp.damper.design_power:g}$, the source's "
          "damper) under a prescribed force at the isolation frequency (" + "; ".join(f"{P:g} N: {d:.3f} vs {lin:.3f}"
                                              for P, (d, lin) in s20.items()) + ").",
          verdict=("holds" if all(holds) else "does not hold" if not any(holds)
                   else "holds in part"), about="source", evidence=["table:design_comparison"])


G = 9.81  #: m/s^2, the operating point under the vehicle's own weight


def framing(out, inp, ctx) -> None:
    """The operating point, the force reading, the damper anchor and the decision lever."""
    from vibreport.numerics import power_law as pl

    des_m, des_n = inp.spring.design_power, inp.damper.design_power
    Ps = sorted({P for c in inp.forced_response.cases for P in c.P})
    claim(out, "force_reading", (
        "The forces " + ", ".join(f"{P:g} N" for P in Ps) + " (the source's static wheel load "
        "and bump force) are used, as the source uses them, as amplitudes of a harmonic force on "
        "the mass: the static weight acts here as a vibration amplitude, not as a preload."),
        verdict="harmonic amplitude", about="inputs", evidence=["table:forced_response"])
    # static operating point of the design spring under the weight M g
    k = inp.k_m(des_m)
    W = inp.mass * G
    x_s = (W / k) ** (1 / des_m)
    k_t = des_m * k * x_s ** (des_m - 1)
    f_t = math.sqrt(k_t / inp.mass) / (2 * math.pi)
    f_0 = inp.w_n0 / (2 * math.pi)
    stiffer = k_t > inp.k_m(1.0)
    claim(out, "preload", (
        f"Under the vehicle's weight ({inp.mass:g} kg x {G:g} m/s$^2$ = {W:.4g} N) the design "
        f"spring ($m = {des_m:g}$) sits at $x_s$ = {x_s * 1e3:.3g} mm with tangent stiffness "
        f"{k_t:.3g} N/m ({f_t:.3g} Hz, against {f_0:.3g} Hz for the linear spring): about its "
        f"operating point it is {'stiffer' if stiffer else 'softer'} than the linear spring. "
        "The 'softer at small amplitude' statements (S16-S18) and the superharmonic behaviour "
        "belong to the spring without preload, as the source models it; the road-input answer "
        "below is computed both ways."), verdict="stiffer" if stiffer else "softer",
        value=f_t, unit="Hz",
        evidence=["table:ride_static"] if len(ctx["base"]["ride_static"]) else [])
    # the damper anchor: every c_n gives ref_force at V_ref
    tdd = ctx["td"]["td_decision"]
    row = tdd[(tdd.m == des_m) & (tdd.n == des_n)]
    if len(row) and des_n != 1.0:
        V = float(row.X_1_m.iloc[0] * row.w_rad_s.iloc[0])
        ratio = float(pl.gamma_factor(des_n)) * (V / inp.damper.ref_velocity) ** (des_n - 1)
        claim(out, "anchor", (
            f"Every damper power is anchored at the same force at $V_{{ref}}$ = "
            f"{inp.damper.ref_velocity:g} m/s. At the design's velocity amplitude at the "
            f"isolation frequency ({V:.3g} m/s, {row.P_N.iloc[0]:g} N) its equivalent "
            f"coefficient $c_{{eq}} = \\gamma(n) c_n V^{{n-1}}$ is {ratio:.3g} times the linear "
            f"damper's: 'n < 1 stiffens the suspension' is this anchor's effect "
            f"({'stiffer' if ratio > 1 else 'softer'} below $V_{{ref}}$), not a property of the power alone."),
            verdict=f"{ratio:.3g} x the linear c", value=ratio,
            evidence=["table:td_decision", "figure:source_damper_forced"])
    # the lever: the damper coefficient
    zeta_src = inp.c_n(1.0) / (2 * math.sqrt(inp.k_m(1.0) * inp.mass))
    zeta_ill = inp.c_n(1.0, "illustrative") / (2 * math.sqrt(inp.k_m(1.0) * inp.mass))
    f_lo, f_hi = zeta_src / 0.4, zeta_src / 0.2
    d = ctx["decision"]
    li, lr = d.get("light_isolation"), d.get("light_resonance")
    txt = (f"The source's damper gives $\\zeta$ = {zeta_src:.2g} for $m = n = 1$ (no isolation "
           f"anywhere); a ride damping of $\\zeta$ = 0.2-0.4 needs a coefficient "
           f"{f_lo:.3g}-{f_hi:.3g} times lower.")
    verdict = "damper coefficient"
    rd = _reduced_coefficient_ride(ctx)
    if rd:
        lin, others = rd["linear"], rd["others"]
        worst = max(o.a_w_m_s2 for o in others) if others else math.nan
        best = min(o.a_w_m_s2 for o in others) if others else math.nan
        powers_matter = bool(others) and best > 1.1 * lin.a_w_m_s2
        verdict = ("damper coefficient, with a linear spring" if powers_matter
                   else "damper coefficient")
        txt += (f" On the road, lowering the coefficient {rd['scale_text']} takes the linear "
                f"suspension from $a_w$ = {rd['linear_src'].a_w_m_s2:.3g} to "
                f"{lin.a_w_m_s2:.3g} m/s$^2$, at a price: suspension travel up to "
                f"{lin.travel_max_m * 1e3:.3g} mm (against {rd['linear_src'].travel_max_m * 1e3:.3g}"
                f" mm) and a ride-band displacement transmissibility of "
                f"{lin.T_disp_1_ride_band_max:.3g} (resonance at {lin.f_peak_Hz:.3g} Hz).")
        if others:
            txt += (f" The powers matter too: with the same lower coefficient the power-law "
                    f"designs give $a_w$ = {best:.3g}-{worst:.3g} m/s$^2$, "
                    f"{best / lin.a_w_m_s2:.2g}-{worst / lin.a_w_m_s2:.2g} times the linear "
                    f"suspension's" if powers_matter else
                    f" With the same lower coefficient the power-law designs give $a_w$ = "
                    f"{best:.3g}-{worst:.3g} m/s$^2$, within 10 % of the linear suspension")
            txt += "."
    if li and lr:
        txt += (f" The illustrative damper ($\\zeta$ = {zeta_ill:.2g}) isolates to $TR_1$ = "
                f"{li['TR_1']:.3f} at {_w(li['w_rad_s'])} ({li['case']}) but on its resonant "
                f"branch transmits $TR_1$ = {lr['TR_1']:.3g} with a peak force of "
                f"{lr['TR_pk']:.3g} $P$ ({lr['case']}).")
    claim(out, "lever", txt, verdict=verdict, value=f_lo,
          evidence=["table:time_domain", "table:design_comparison"]
          + (["table:ride_ranking"] if rd else []))


def _reduced_coefficient_ride(ctx) -> dict | None:
    """The ride ranking's rows at the lowest candidate damper coefficient (the setting with
    gravity if there is one): the linear suspension there and at the source's coefficient,
    and the power-law designs at that coefficient."""
    rk = ctx["base"]["ride_ranking"]
    if not len(rk):
        return None
    rk = rk[rk.gravity == rk.gravity.max()]
    src = rk[rk.design == "linear"]
    c_lo = float(rk.c_n.min())
    low = rk[np.isclose(rk.c_n, c_lo)]
    lin = low[(low.m == 1.0) & (low.n == 1.0)]
    if not len(src) or not len(lin) or c_lo >= float(src.c_n.iloc[0]):
        return None
    others = [r for r in low.itertuples() if not (r.m == 1.0 and r.n == 1.0)]
    return {"linear": next(lin.itertuples()), "linear_src": next(src.itertuples()),
            "others": others,
            "scale_text": f"to {c_lo / float(src.c_n.iloc[0]):.2g} times the source's"}


def summary(out, inp, ctx) -> None:
    c = out.results.get("claims", {})
    base = c.get("answer_base")
    force = c.get("answer_force")
    e = c.get("energy_error", {}).get("verdict", "n/a")
    h = c.get("hb_error", {}).get("verdict", "n/a")
    txt = (f"Power-law suspension: the source's energy linearization errs by {e} against the "
           f"time domain (harmonic balance {h}); ")
    if base:
        txt += f"under road input in the ride band the design ranks {base['verdict']}; "
    if force:
        txt += f"under a force on the mass at {ctx['decision']['w_isolation_rad_s']:.3g} rad/s it isolates {force['verdict']} than a linear suspension."
    claim(out, "summary", txt, verdict=(base or force or {"verdict": "computed"})["verdict"])


def make_all(out, inp, ctx) -> None:
    force_verdict(out, inp, ctx)
    accuracy(out, inp, ctx)
    folds(out, inp, ctx)
    trust(out, inp, ctx)
    linearization(out, inp, ctx)
    mh(out, inp, ctx)
    source_claims(out, inp, ctx)
    framing(out, inp, ctx)
    amplitude(out, inp, ctx)
    from .ride import cusp_claims, ride_claims, stability_claims

    cusp_claims(out, ctx)
    ride_claims(out, inp, ctx)
    stability_claims(out, inp, ctx)
    summary(out, inp, ctx)
