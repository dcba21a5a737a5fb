"""tuned_mass_dampers helpers: the table of the source's claims about Figs 4 and 6.

Each claim gets a metric computed on the sample-max (S) and Gaussian (G) bases,
a 95 % half-width, the linearised value where one exists, an explicit criterion
and a verdict. Ratio half-widths use the delta method with the two terms treated
as independent (conservative: common random numbers correlate them positively).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from vibreport.studies._tmd_mc import calibrations


def _pt(table: pd.DataFrame, case: str, damper: str, aref: float, method: str):
    s = table[(table["case"] == case) & (table["damper"] == damper)
              & (np.isclose(table["aref_mg"], aref)) & (table["method"] == method)]
    return None if s.empty else s.iloc[0]


def _ratio(a, ca, b, cb) -> tuple[float, float]:
    r = a / b
    return r, abs(r) * float(np.hypot(ca / a if a else 0.0, cb / b if b else 0.0))


class _Claims:
    def __init__(self, table, cals):
        self.table, self.cals, self.rows = table, cals, []

    def metric(self, fn) -> dict[str, tuple[float, float]]:
        return {c: fn(c) for c in ("sample_max", "gaussian") if c in self.cals}

    def add(self, cid, claim, metric, source, values, lin, criterion, ok_fn, finding):
        S = values.get("sample_max", (np.nan, np.nan))
        G = values.get("gaussian", (np.nan, np.nan))
        okS = bool(ok_fn(S[0])) if np.isfinite(S[0]) else None
        okG = bool(ok_fn(G[0])) if np.isfinite(G[0]) else None
        if okS and okG:
            verdict = "reproduced (both bases)"
        elif okS:
            verdict = "reproduced on the sample-max basis only"
        elif okG:
            verdict = "reproduced on the Gaussian basis only"
        else:
            verdict = "not reproduced"
        self.rows.append({"id": cid, "claim": claim, "metric": metric, "source": source,
                          "sim_S": S[0], "ci_S": S[1], "sim_G": G[0], "ci_G": G[1],
                          "linearised": lin, "criterion": criterion, "verdict": verdict,
                          "finding": finding})


def build_claims(cfg: dict, table: pd.DataFrame, lin: dict, scans: pd.DataFrame):
    """The claims table and the values the template and source comparison need."""
    cals = calibrations(cfg["simulation"])
    e3, e4 = cfg["example_v2_250t"], cfg["building_utube"]
    lv4 = [a for a in e3["aref_levels_mg"] if a >= 5]
    cl = _Claims(table, cals)

    def P(case, damper, aref, method):
        return _pt(table, case, damper, aref, method)

    def ci_col(q):
        return q.replace("_mg", "_ci_mg") if q.endswith("_mg") else q[:-2] + "_ci_m"

    def ratios(case, num, den, q, levels, c):
        out = []
        for a in levels:
            n, d = P(case, num, a, c), P(case, den, a, c)
            out.append(_ratio(n[q], n[ci_col(q)], d[q], d[ci_col(q)]))
        return out

    def lin_ratios(case, kind, q_sim, q_lin, levels, c):
        out = []
        for a in levels:
            s = P(case, kind, a, c)
            li = getattr(lin[(case, kind, a)], q_lin)
            r = li / s[q_sim]
            out.append((r, r * s[ci_col(q_sim)] / s[q_sim]))
        return out

    def worst(rs):
        i = int(np.argmax([r for r, _ in rs]))
        return rs[i]

    def mean(rs):
        return float(np.mean([r for r, _ in rs])), float(np.sqrt(np.sum([h**2 for _, h in rs]))
                                                         / len(rs))

    def rng(rs):
        return f"{min(r for r, _ in rs):.3f}-{max(r for r, _ in rs):.3f}"

    v = cl.metric(lambda c: worst(ratios("fig4", "v2", "linear", "a_peak_mg", lv4, c)))
    cl.add("fig4_i", "(i) the V^2 system compares favourably with the optimised linear TMD from "
           "perception level to 60 milli-g", "max over 5-60 mg of a_peak(V2)/a_peak(linear)",
           "'favourably'", v, np.nan, "<= 1.15", lambda x: x <= 1.15,
           "ratio range (S): " + rng(ratios("fig4", "v2", "linear", "a_peak_mg", lv4, cals[0])))

    s13 = scans[scans["scan"] == "fig4_C"]
    def scan_excess(sc, value, c):
        s = sc[sc["method"] == c]
        at = s[np.isclose(s["param"], value)].iloc[0]
        best = s.loc[s["a_peak_mg"].idxmin()]
        return _ratio(at["a_peak_mg"], at["a_peak_ci_mg"], best["a_peak_mg"], 0.0)[0] - 1, \
            at["a_peak_ci_mg"] / best["a_peak_mg"]
    def scan_best(sc, c):
        s = sc[sc["method"] == c]
        return float(s.loc[s["a_peak_mg"].idxmin(), "param"])
    cfg_C4 = next((d["C"] for d in cfg["simulation"]["cases"]["fig4"]["dampers"]
                   if d["type"] == "V2"), 110000.0)
    v = cl.metric(lambda c: scan_excess(s13, cfg_C4, c))
    cl.add("fig4_C", "C = 110 000 N/(m/s)^2 was confirmed by the non-linear simulation",
           "a_peak(C = 110 000)/min over the scan - 1 at 13 mg", "110 000", v, np.nan,
           "<= 0.01 (within 1 % of the scan minimum)", lambda x: x <= 0.01,
           f"scan minimum at C = {scan_best(s13, cals[0]):,.0f} (S)"
           + (f", {scan_best(s13, 'gaussian'):,.0f} (G)" if "gaussian" in cals else ""))
    v = cl.metric(lambda c: (lambda m: (1 - m[0], m[1]))(
        mean(lin_ratios("fig4", "v2", "a_peak_mg", "a_hat_mg", lv4, c))))
    cl.add("fig4_iii", "(iii) the linearised predictions of the peak accelerations are about 10 % "
           "lower than those from the simulation", "1 - mean over 5-60 mg of a_lin/a_sim (V2)",
           "0.10", v, np.nan, "0.05 to 0.15", lambda x: 0.05 <= x <= 0.15,
           "a_lin/a_sim range (S): " + rng(lin_ratios("fig4", "v2", "a_peak_mg", "a_hat_mg", lv4,
                                                      cals[0])))
    v = cl.metric(lambda c: (lambda m: (m[0] - 1, m[1]))(
        mean(lin_ratios("fig4", "v2", "xr_peak_m", "xr_hat_m", lv4, c))))
    cl.add("fig4_iv", "(iv) the predicted TMD motions of the linearised model are about 20 % "
           "higher than the simulated ones", "mean over 5-60 mg of xr_lin/xr_sim - 1 (V2)", "0.20",
           v, np.nan, "0.10 to 0.30", lambda x: 0.10 <= x <= 0.30,
           "xr_lin/xr_sim range (S): " + rng(lin_ratios("fig4", "v2", "xr_peak_m", "xr_hat_m",
                                                        lv4, cals[0])))
    a1000 = e3["aref_1000yr_mg"]
    v = cl.metric(lambda c: (lambda r: (1 - r[0], r[1]))(
        ratios("fig4", "v2", "linear", "xr_peak_m", [a1000], c)[0]))
    lin_v = 1 - lin[("fig4", "v2", a1000)].xr_hat_m / lin[("fig4", "linear", a1000)].xr_hat_m
    cl.add("fig4_v", "(v) at the 1000-year return period the V^2 TMD motions are some 50 % lower "
           "than those of the optimised linear TMD", f"1 - xr(V2)/xr(linear) at {a1000:g} mg",
           "0.50", v, lin_v, "0.40 to 0.60", lambda x: 0.40 <= x <= 0.60, "")
    ad = e3["aref_design_mg"]
    v = cl.metric(lambda c: (lambda p: (1 - p["a_peak_mg"] / ad, p["a_peak_ci_mg"] / ad))(
        P("fig4", "v2", ad, c)))
    lin_red = 1 - lin[("fig4", "v2", ad)].a_hat_mg / ad
    cl.add("s3_35pct", "the damper reduces the acceleration by at least 35 % at the design level",
           f"1 - a_peak(V2)/a_ref at {ad:g} mg", ">= 0.35", v, lin_red, ">= 0.35",
           lambda x: x >= 0.35, "")
    values = {"min_reduction_S": v.get("sample_max", (np.nan,))[0],
              "min_reduction_G": v.get("gaussian", (np.nan,))[0], "min_reduction_lin": lin_red}
    values["min_reduction_holds"] = float(values["min_reduction_S"] >= 0.35) \
        if np.isfinite(values["min_reduction_S"]) else float(values["min_reduction_G"] >= 0.35)

    # ---- Fig. 6
    a10, a70 = e4["aref_10yr_mg"], e4["aref_1000yr_mg"]
    d6 = {d["type"]: d for d in cfg["simulation"]["cases"]["fig6"]["dampers"]}
    for name, key, val in (("fig6_C", "V2", "C"), ("fig6_Fr", "friction", "Fr")):
        sc = scans[scans["scan"] == name]
        x0 = d6[key][val] if key in d6 else None
        if x0 is None or not np.any(np.isclose(sc["param"], x0)):
            continue
        v = cl.metric(lambda c, sc=sc, x0=x0: scan_excess(sc, x0, c))
        cl.add(f"{name}_opt", f"the linearised theory closely predicts the optimum "
               f"{'C' if val == 'C' else 'F_r'}", f"a_peak({val} = {x0:,.0f})/min over the scan - 1 "
               f"at {sc['aref_mg'].iloc[0]:g} mg", f"{x0:,.0f}", v, np.nan,
               "<= 0.03 (within 3 % of the scan minimum)", lambda x: x <= 0.03,
               f"scan minimum at {scan_best(sc, cals[0]):,.0f} (S)"
               + (f", {scan_best(sc, 'gaussian'):,.0f} (G)" if "gaussian" in cals else ""))
    for kind in ("v2", "friction"):
        if ("fig6", kind, a10) not in lin:
            continue
        levels = [a10, a70]
        v = cl.metric(lambda c, kind=kind: (lambda rs: (min(r for r, _ in rs),
                                                        max(h for _, h in rs)))(
            lin_ratios("fig6", kind, "a_peak_mg", "a_hat_mg", levels, c)))
        cl.add(f"fig6_estimates_{kind}", f"the linearised theory gives reasonable estimates of the "
               f"reduction ({kind} TMD)", f"min of a_lin/a_sim at {a10:g} and {a70:g} mg",
               "'reasonable'", v, np.nan, ">= 0.75 (within 25 %)", lambda x: x >= 0.75,
               "a_lin/a_sim (S): " + rng(lin_ratios("fig6", kind, "a_peak_mg", "a_hat_mg",
                                                    levels, cals[0]))
               + "; xr_lin/xr_sim (S): " + rng(lin_ratios("fig6", kind, "xr_peak_m", "xr_hat_m",
                                                          levels, cals[0])))
    if "friction" in d6 and "V2" in d6:
        v = cl.metric(lambda c: ratios("fig6", "friction", "v2", "xr_peak_m", [a70], c)[0])
        cl.add("fig6_friction_motion", "friction damper: large TMD motions at excitation levels "
               "well above the design point", f"xr(friction)/xr(V2) at {a70:g} mg", "'large'", v,
               lin[("fig6", "friction", a70)].xr_hat_m / lin[("fig6", "v2", a70)].xr_hat_m,
               ">= 2", lambda x: x >= 2, "")
        def falloff(c):
            p10, p70 = P("fig6", "friction", a10, c), P("fig6", "friction", a70, c)
            return p70["a_peak_mg"] / a70 - p10["a_peak_mg"] / a10, \
                float(np.hypot(p70["a_peak_ci_mg"] / a70, p10["a_peak_ci_mg"] / a10))
        cl.add("fig6_friction_falloff", "friction damper: the reduction falls off quickly away "
               "from the design point", f"a/a_ref at {a70:g} mg minus a/a_ref at {a10:g} mg",
               "'quickly'", cl.metric(falloff), lin[("fig6", "friction", a70)].a_hat_mg / a70
               - lin[("fig6", "friction", a10)].a_hat_mg / a10, ">= 0.15", lambda x: x >= 0.15, "")
    if "V2" in d6:
        v = cl.metric(lambda c: (lambda p: (p["a_peak_mg"], p["a_peak_ci_mg"]))(
            P("fig6", "v2", a10, c)))
        cl.add("fig6_margin", "the 20 % margin (10 milli-g design) keeps the peak at or below "
               "12 milli-g at the 10-year level", f"a_peak(V2) at {a10:g} mg (milli-g)",
               f"<= {e4['a_max_mg']:g}", v, lin[("fig6", "v2", a10)].a_hat_mg,
               f"<= {e4['a_max_mg']:g}", lambda x: x <= e4["a_max_mg"], "")
    return pd.DataFrame(cl.rows), values
