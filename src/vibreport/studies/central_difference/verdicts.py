"""central_difference verdicts: every conclusion of the page as a computed ``out.claim``.

Each sentence is written from the results of this run (the inputs used); statements about
the source document (its slips, its convention) carry ``about="source"``. The template only
renders them (``{{ claim("<id>") }}``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .inputs import System
from .model import source_load_timing
from .steady_state import error_band_below_resonance, floor_sig, steady_errors

#: the steady-state amplitude error the step advice keeps (every DOF, at the load frequency)
ADVICE_ERROR = 0.01


def _pct(x: float, n: int = 2) -> str:
    return f"{100 * x:+.{n}f} %"


def _g(x: float, n: int = 4) -> str:
    return f"{x:.{n}g}"


def _list(items: list[str]) -> str:
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]


def _structural_names(ids: list[str]) -> str:
    """"aM_offdiag, cM_offdiag, x_start and acc0 of examples 1 and 2, 2 components each"."""
    import re

    base: dict[str, set[str]] = {}
    comps: dict[str, int] = {}
    for pid in ids:
        m = re.match(r"(ex\d)\.(.+?)(\[\d+\])?$", pid)
        ex, q = (m.group(1), m.group(2)) if m else ("", pid)
        base.setdefault(q, set()).add(ex)
        comps[q] = comps.get(q, 0) + 1
    groups: dict[tuple[str, ...], list[str]] = {}
    for q, exs in base.items():
        groups.setdefault(tuple(sorted(e[2:] for e in exs if e)), []).append(f"`{q}`")
    names = []
    for exs, qs in groups.items():
        which = ("examples " if len(exs) > 1 else "example ") + _list(list(exs)) if exs else ""
        names.append(_list(qs) + (f" of {which}" if which else ""))
    return "; ".join(names) + f": {len(ids)} components"


def make_claims(out, sys_: System, r: dict[str, Any], case_ids: list[str],
                long_runs=(), car=None) -> None:
    """Record every claim of the page from the results ``r`` (``out.results``)."""
    dtc = r["dt_crit_s"]
    wmax = float(np.max(r["omega_n_rad_s"]))
    cases = r["cases"]
    steady = {cid: v for cid, v in r["steady"].items()
              if v["central_difference"] and v["newmark_average"]}  # stable cases only
    w_f = sys_.omega
    ex_peak = next(p for p in r["resonance_peaks"] if p["method"] == "exact")
    w_peak = ex_peak["omega_peak_rad_s"]
    has_peak = ex_peak.get("is_peak", True)  # a maximum at an end of the sweep is no peak
    above = w_f > w_peak
    band = (f"{ex_peak.get('band_from_rad_s', 0.0):.4g}-{ex_peak.get('band_to_rad_s', 0.0):.4g} "
            "rad/s")

    # -- stability of the configured cases
    parts = [f"{cid.replace('_', ' ')} runs at Δt = {_g(c['dt_s'])} s, "
             f"{100 * c['dt_s'] / dtc:.0f} % of the limit "
             f"({'stable' if c['stable'] else 'unstable'}, ρ = {c['rho']:.5g})"
             for cid, c in cases.items()]
    n_unstable = sum(not c["stable"] for c in cases.values())
    out.claim("stability", f"Explicit central difference is stable for $\\Delta t <$ "
              f"$\\Delta t_{{cr}} = 2/\\omega_{{max}}$ = {dtc:.4g} s ($\\omega_{{max}}$ = "
              f"{wmax:.4g} rad/s); {_list(parts)}.",
              verdict="every case stable" if not n_unstable else
              f"{n_unstable} of {len(cases)} cases unstable", value=dtc, unit="s",
              evidence=["table:stability", "figure:stability"])

    # -- the step advice: the largest dt with every DOF within ADVICE_ERROR, printed rounded
    # down so that the printed number keeps the statement true
    dt_acc = r["dt_for_1pct_steady_error_s"]
    dt_print = floor_sig(dt_acc, 3)
    r["dt_advice_printed_s"] = dt_print
    # the DOF whose error sets the step (the largest error at the largest such step)
    gov = int(np.argmax(np.abs(steady_errors(sys_, dt_acc))))
    r["dt_advice_governing_dof"] = gov + 1
    errs = [f"{_pct(s['central_difference'][gov])} in $x_{gov + 1}$ for {cid.replace('_', ' ')}"
            for cid, s in steady.items()]
    binds = dt_print >= dtc
    out.claim("step_advice", f"For at most {100 * ADVICE_ERROR:g} % steady-state amplitude "
              f"error in every DOF at the load frequency {w_f:.4g} rad/s, use "
              f"**Δt ≤ {dt_print:.3g} s** (the largest such step is {dt_acc:.5g} s, set by "
              f"$x_{gov + 1}$"
              + (f"; the stable configured cases give {_list(errs)}" if errs else "")
              + "; the error grows as $\\Delta t^2$), with the "
              "load sampled at the current time as in the textbook scheme and the source's own "
              f"derivation. At that step the stability limit {dtc:.4g} s "
              + ("binds as well." if binds else "does not bind; accuracy, not stability, sets "
                 "the step."),
              verdict=f"Δt ≤ {dt_print:.3g} s", value=dt_print, unit="s",
              evidence=["table:dt_sweep", "figure:steady_state"])

    # -- the source's convention (about the source), with this run's fitted orders
    o = r["orders"]
    out.claim("convention", "The worked examples sample the load at the *new* time, which is "
              "not the scheme the source derives: the printed curves lead the textbook ones by "
              f"one step, and the fitted order drops from {o['central_difference']:.2f} "
              f"(textbook) to {o['source_convention']:.2f} (the source's convention).",
              verdict=f"order {round(o['source_convention'])} instead of "
              f"{round(o['central_difference'])}", value=o["source_convention"],
              evidence=["table:convergence", "figure:convergence"], about="source")
    if r.get("source_applicable"):
        n_err = r["source_counts"].get("source_error", 0)
        out.claim("slips", "Example 1 has five hand slips (32150 for 31250, 12500 for 125000, "
                  "0.02680 for 0.02660, 1.4112 for 14.112, 3050.64 for 3055.5255); "
                  f"{n_err} printed components are wrong because of them (`source_error`), "
                  "and the last two slips cancel at x(0.16).", verdict=f"{n_err} source errors",
                  value=n_err, evidence=["table:source_replay"], about="source")

    # -- "a larger time step gives a larger response": the sign at this load frequency
    signs = [s["central_difference"][0] for s in steady.values()]
    nm = [s["newmark_average"][0] for s in steady.values()]
    if not signs:  # no stable case: the stable steps of the sweep
        rows = sorted((w for w in r["sweep"] if w["stable"]), key=lambda w: w["dt_s"])
        signs = [w["steady_error_x1_central_difference"] for w in rows]
        nm = [w["steady_error_x1_newmark_average"] for w in rows]
    if not signs:
        signs, nm = [0.0], [0.0]
    grows = all(e > 0 for e in signs) and all(np.diff([abs(e) for e in signs]) >= 0) \
        if len(signs) > 1 else all(e > 0 for e in signs)
    side = ((f"lies above the $x_1$ resonance ({w_peak:.4g} rad/s)" if above else
             f"lies below the $x_1$ resonance ({w_peak:.4g} rad/s)") if has_peak else
            f"meets no $x_1$ resonance: the swept band {band} has no $x_1$ resonance peak "
            "(the $x_1$ amplitude is largest at the "
            + ("low" if abs(w_peak - ex_peak.get("band_from_rad_s", w_peak))
               <= abs(w_peak - ex_peak.get("band_to_rad_s", w_peak)) else "high")
            + f" end of the band, {w_peak:.4g} rad/s)")
    verdict = ("holds here, as numerical error" if grows else "does not hold here")
    out.claim("timestep_claim", "\"A larger time step gives a larger response\" is numerical "
              "error, not physics (the exact response does not depend on Δt), and its sign "
              f"depends on the forcing: the load frequency {w_f:.4g} rad/s {side}, and central "
              "difference "
              + ("overestimates" if all(e > 0 for e in signs) else
                 "underestimates" if all(e < 0 for e in signs) else "changes sign in")
              + f" the steady amplitude of $x_1$ ({_list([_pct(e) for e in signs])} for the "
              f"configured steps), while Newmark average acceleration "
              + ("underestimates" if all(e < 0 for e in nm) else
                 "overestimates" if all(e > 0 for e in nm) else "changes sign in")
              + f" it ({_list([_pct(e) for e in nm])}).",
              verdict=verdict, value=signs[-1] if signs else None,
              evidence=["table:steady_state", "figure:steady_state"])

    # -- below the resonance: the band where central difference underestimates
    dts = sorted({float(c["dt_s"]) for c in cases.values() if c["stable"]})
    bands = [error_band_below_resonance(sys_, w_peak, dt) for dt in dts] if has_peak else []
    r["below_resonance_bands"] = bands
    txt = []
    for b in bands:
        u = [f"{s['from_rad_s']:.3g}-{s['to_rad_s']:.3g} rad/s (down to "
             f"{_pct(s['extreme_error'])} at {s['at_rad_s']:.3g} rad/s)" for s in b["under"]]
        w_lo = b["omega_peak_rad_s"] * 1e-3
        ov = [(f"below {s['to_rad_s']:.3g} rad/s" if s["from_rad_s"] <= w_lo * (1 + 1e-9) else
               f"{s['from_rad_s']:.3g}-{s['to_rad_s']:.3g} rad/s")
              + f" (at most {_pct(s['extreme_error'], 3)})" for s in b["over"]]
        head = f"at Δt = {_g(b['dt_s'])} s it "
        if u:
            txt.append(head + f"underestimates the $x_1$ amplitude for load frequencies "
                       f"{_list(u)}" + (f" and overestimates it at {_list(ov)}" if ov else ""))
        elif ov:
            txt.append(head + "never underestimates the $x_1$ amplitude below the resonance: "
                       f"it overestimates it at {_list(ov)}")
        else:
            txt.append(head + "reproduces the $x_1$ amplitude below the resonance")
    if not has_peak:
        out.claim("below_resonance", f"The swept band {band} has no $x_1$ resonance peak, so "
                  "there is no band below a resonance to state; the sign of the error at the "
                  "load frequency is stated above.", verdict="no resonance in the band",
                  evidence=["figure:frequency_response", "table:frequency_response"])
    elif bands:
        uniform = all(not b["under"] or not b["over"] for b in bands)
        out.claim("below_resonance", "Below the $x_1$ resonance the sign is "
                  + ("uniform" if uniform else "not uniform") + ": "
                  + "; ".join(txt) + ".", verdict="band stated",
                  value=bands[0]["under"][0]["from_rad_s"] if bands[0]["under"] else None,
                  unit="rad/s", evidence=["figure:frequency_response",
                                          "table:frequency_response"])

    # -- next step
    out.claim("next", f"Integrate with Δt ≤ {dt_print:.3g} s and the textbook load sampling, "
              "and check the amplitude error at the forcing frequencies of interest"
              + (" on both sides of the resonance" if has_peak else "")
              + f". The stability limit, {dtc:.4g} s, is "
              f"{dtc / dt_print:.3g} times that step"
              + ((": " + _list([f"{cid.replace('_', ' ')} (Δt = {_g(c['dt_s'])} s, ρ = "
                                f"{c['rho']:.5g})" for cid, c in cases.items()
                                if not c["stable"]])
                  + (" exceeds it and is" if n_unstable == 1 else " exceed it and are")
                  + " unstable.") if n_unstable else
                 (": it binds only for a stiffer model." if not binds else ".")),
              verdict="accuracy sets the step" if not binds else "stability sets the step",
              value=dt_print, unit="s", evidence=["table:dt_sweep"])

    # -- discussion verdicts
    res = r["energy_relative_residual_max"]
    out.claim("energy", "The discrete energy identity holds for every run to a relative "
              f"residual of {res:.2g}: a strong test that the implementation is the scheme it "
              "claims to be.", verdict="holds" if res <= 1e-10 else "does not hold",
              value=res, evidence=["figure:energy", "table:energy"])
    et = r.get("early_time") or {}
    per = [(cid, v) for cid, v in et.items() if cid not in ("t_s", "exact_x1_m")]
    if len(per) >= 2:
        per.sort(key=lambda kv: cases[kv[0]]["dt_s"])
        cd_v = [v["central_difference"] for _, v in per]
        src_v = [v["source_convention"] for _, v in per]
        cd_smaller = cd_v[-1] < cd_v[0]
        src_larger = src_v[-1] > src_v[0]
        out.claim("early_time", f"At a fixed early time, t = {et['t_s']:g} s (exact $x_1$ = "
                  f"{et['exact_x1_m']:.5g} m), textbook central difference gives "
                  f"{_list([f'{v:.5g} m' for v in cd_v])} for the steps "
                  f"{_list([_g(cases[c]['dt_s']) + ' s' for c, _ in per])}: "
                  + ("a smaller" if cd_smaller else "a larger") + " response for the larger "
                  f"step, while the source convention gives {_list([f'{v:.5g} m' for v in src_v])}"
                  + (": larger with the larger step, but only because of its one-step lead."
                     if src_larger else "."),
                  verdict="reverses" if cd_smaller else "same trend",
                  value=cd_v[-1], unit="m", evidence=["table:response"])
    # -- source numbers (about the source), only where its inputs are the ones used
    if r.get("source_applicable"):
        sc = r.get("scorecard_counts", r["source_counts"])
        dc = r.get("scorecard_displacement_counts", r["displacement_counts"])
        st = r.get("structural_ids", [])
        others = [f"{sc[k]} {k.replace('_', ' ')}" for k in ("close", "not_reproducible",
                                                             "not_applicable") if sc.get(k)]
        out.claim("source_numbers", f"Of the {sc['total']} printed components the scorecard "
                  f"counts, {sc.get('reproduced', 0)} are reproduced and "
                  f"{sc.get('source_error', 0)} are wrong because of a hand slip"
                  + (f" ({_list(others)})" if others else "")
                  + (f"; {len(st)} structural zeros are counted apart as trivially "
                     f"reproduced ({_structural_names(st)})" if st else "")
                  + f". Of the {dc['total']} printed displacement components, "
                  f"{dc.get('reproduced', 0)} are reproduced and "
                  f"{dc.get('source_error', 0)} are source errors. The step replay locates five "
                  "slips in Example 1: x1(0.08 s) printed 0.02680 for 0.02660 (carried into "
                  "t = 0.12 s, where that step's own arithmetic is right); at t = 0.16 s "
                  "1200 × 0.01176 entered as 1.4112 instead of 14.112 and 3050.64 used for "
                  "3055.5255, which cancel, so x(0.16) agrees with the full chain by accident; "
                  "and the intermediates 32150 (for 31250) and 12500 (for 125000), not used "
                  "downstream. The first step of Example 1 uses F(0.04) = 239.713, the load at "
                  "the new time: only that convention reproduces the printed numbers.",
                  verdict=f"{sc.get('source_error', 0)} source errors",
                  value=sc.get("source_error", 0),
                  evidence=["table:source_replay"], about="source")
        ratios = [cases[c]["dt_s"] / dtc for c in cases]
        out.claim("source_stability", "The source's closing remark that its plots are "
                  "\"conditionally stable\" is right about the method, but it never computes "
                  "the limit; its examples run at "
                  f"{_list([f'{100 * q:.0f} %' for q in ratios])} of it, and a 1 s plot cannot "
                  "show an instability that grows this slowly.",
                  verdict="inside the limit" if max(ratios) < 1 else "beyond the limit",
                  value=max(ratios), evidence=["table:stability"], about="source")
    unstable = [lr for lr in long_runs if not lr.stable]
    if unstable:
        dev = max(abs(lr.observed_growth / lr.rho - 1) for lr in unstable
                  if np.isfinite(lr.observed_growth)) if any(
            np.isfinite(lr.observed_growth) for lr in unstable) else float("nan")
        ok = bool(np.isfinite(dev) and dev <= 1e-3)
        out.claim("growth", "Above the limit the long runs grow at the rate the spectral "
                  "radius predicts" + (f" (largest relative deviation {dev:.1e}, checks "
                                       "`growth_dt_*`)" if np.isfinite(dev) else "")
                  + "; a test of stability has to use ρ or run long.",
                  verdict="as predicted" if ok else "not measured", value=dev if ok else None,
                  evidence=["table:stability_long_run", "figure:stability"])
    if car is not None:
        f_n = car.wn / (2 * np.pi)
        in_band = 1.0 <= f_n <= 1.5
        out.claim("sdof_band", f"The car body on its spring bounces at {f_n:.4g} Hz, "
                  + ("inside" if in_band else "outside")
                  + " the 1-1.5 Hz body-bounce band usually quoted for passenger cars (with the "
                  "ASSUMED mass; the source gives none).",
                  verdict="inside" if in_band else "outside", value=f_n, unit="Hz",
                  evidence=["table:sdof_properties"])
    out.claim("summary", f"Central difference is stable below Δt = {dtc:.3g} s, but accuracy "
              f"sets the step: Δt ≤ {dt_print:.3g} s keeps the steady amplitude within "
              f"{100 * ADVICE_ERROR:g} %; the source's worked examples sample the load one step "
              f"{source_load_timing()}, which makes them first order.",
              verdict=f"Δt ≤ {dt_print:.3g} s", value=dt_print, unit="s",
              evidence=["table:dt_sweep"])
