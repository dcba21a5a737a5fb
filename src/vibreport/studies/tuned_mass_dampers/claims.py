"""tuned_mass_dampers claims: the table of the source's claims about Figs 4 and 6.

Each claim gets a metric on the sample-max (S) and the Gaussian (G) basis with a
95 % half-width, the linearised value where one exists, an explicit criterion
and a verdict. Ratios of two dampers simulated on the same forces use the paired
interval (:mod:`.paired`, common random numbers); other ratios use the delta
method with the two terms treated as independent (conservative). A claim whose
dampers or levels are not configured is left out.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .inputs import Inputs, calibrations
from .paired import paired_ratio

#: the source's "perception level" and the top of its claim (i) range, milli-g
PERCEPTION_MG, CLAIM_I_TOP_MG = 5.0, 60.0

Value = tuple[float, float]  #: (value, 95 % half-width)
NAN2: Value = (float("nan"), float("nan"))


def _ci_col(q: str) -> str:
    return q.replace("_mg", "_ci_mg") if q.endswith("_mg") else q[:-2] + "_ci_m"


def _ratio(a: Value, b: Value) -> Value:
    if not b[0]:
        return NAN2
    r = a[0] / b[0]
    return r, abs(r) * float(np.hypot(a[1] / a[0] if a[0] else 0.0, b[1] / b[0] if b[0] else 0.0))


@dataclass
class _Data:
    """Look-ups in monte_carlo.csv, the linearised results and the scans."""

    table: pd.DataFrame
    lin: dict
    scans: pd.DataFrame
    points: dict

    def paired(self, case, num, den, aref, method) -> Value:
        """``num/den`` peak ratio on common random numbers with its paired half-width."""
        p = self.points.get((case, num, aref, method))
        q = self.points.get((case, den, aref, method))
        if p is None or q is None:
            return NAN2
        r = paired_ratio(p, q)
        return r.value, r.ci_paired

    def has(self, case: str, damper: str) -> bool:
        return bool(((self.table["case"] == case) & (self.table["damper"] == damper)).any())

    def sim(self, case: str, damper: str, aref: float, method: str, q: str) -> Value:
        t = self.table
        s = t[(t["case"] == case) & (t["damper"] == damper) & np.isclose(t["aref_mg"], aref)
              & (t["method"] == method)]
        return (float(s[q].iloc[0]), float(s[_ci_col(q)].iloc[0])) if len(s) else NAN2

    def lin_over_sim(self, case, damper, aref, method, q_sim, q_lin) -> Value:
        s = self.sim(case, damper, aref, method, q_sim)
        if not s[0] or (case, damper, aref) not in self.lin:
            return NAN2
        li = getattr(self.lin[(case, damper, aref)], q_lin)
        return li / s[0], li / s[0] * s[1] / s[0]

    def scan_excess(self, name: str, value: float, method: str) -> Value:
        """Peak at ``value`` over the scan minimum, minus one."""
        s = self.scans[(self.scans["scan"] == name) & (self.scans["method"] == method)]
        at = s[np.isclose(s["param"], value)]
        if at.empty:
            return NAN2
        best = float(s["a_peak_mg"].min())
        return float(at["a_peak_mg"].iloc[0]) / best - 1, float(at["a_peak_ci_mg"].iloc[0]) / best

    def scan_best(self, name: str, method: str) -> float:
        s = self.scans[(self.scans["scan"] == name) & (self.scans["method"] == method)]
        return float(s.loc[s["a_peak_mg"].idxmin(), "param"]) if len(s) else float("nan")


def _mean(values: list[Value]) -> Value:
    return (float(np.mean([v for v, _ in values])),
            float(np.sqrt(np.sum([h**2 for _, h in values]))) / len(values))


def _penalty(ratios: list[Value]) -> str:
    v = [r for r, _ in ratios]
    return f"{100 * (min(v) - 1):.1f} to {100 * (max(v) - 1):.1f} %"


def _span(values: list[Value]) -> str:
    return f"{min(v for v, _ in values):.3f}-{max(v for v, _ in values):.3f}"


UNDECIDED = "cannot be decided"


def decide(v: Value, holds: Callable[[float], bool]) -> bool | None:
    """One rule for every criterion: ``True``/``False`` if the criterion holds/fails over the
    whole 95 % interval ``v[0] +- v[1]`` (ends and centre), ``None`` if the interval straddles
    a threshold; ``False`` without a value. A missing interval counts as zero width."""
    x, h = v
    if not np.isfinite(x):
        return False
    h = abs(h) if np.isfinite(h) else 0.0
    res = {bool(holds(x - h)), bool(holds(x)), bool(holds(x + h))}
    return res.pop() if len(res) == 1 else None


class _Claims:
    def __init__(self, cals: tuple[str, ...]):
        self.cals, self.rows = cals, []

    def metric(self, fn: Callable[[str], Value]) -> dict[str, Value]:
        return {c: fn(c) for c in self.cals}

    def add(self, cid: str, claim: str, metric: str, source: str, values: dict[str, Value],
            lin: float, criterion: str, holds: Callable[[float], bool], finding: str = "",
            qualifier: str = "") -> None:
        S = values.get("sample_max", NAN2)
        G = values.get("gaussian", NAN2)
        ok_s, ok_g = decide(S, holds), decide(G, holds)
        word = {True: "reproduced", False: "not reproduced", None: UNDECIDED}
        if len(self.cals) == 1:
            ok = ok_s if self.cals[0] == "sample_max" else ok_g
            verdict = (f"{word[ok]} (only the "
                       f"{self.cals[0].replace('_', '-')} basis was run)")
        elif ok_s is None or ok_g is None:
            verdict = ("cannot be decided on either basis (95 % intervals)"
                       if ok_s is None and ok_g is None else
                       f"cannot be decided on the sample-max basis (95 % interval), "
                       f"{word[ok_g]} on the Gaussian basis" if ok_s is None else
                       f"{word[ok_s]} on the sample-max basis, cannot be decided on the "
                       "Gaussian basis (95 % interval)")
        else:
            verdict = ("reproduced (both bases)" if ok_s and ok_g else
                       "reproduced on the sample-max basis only" if ok_s else
                       "reproduced on the Gaussian basis only" if ok_g else "not reproduced")
        if qualifier:
            verdict = f"{verdict}, but {qualifier}"
        self.rows.append({"id": cid, "claim": claim, "metric": metric, "source": source,
                          "sim_S": S[0], "ci_S": S[1], "sim_G": G[0], "ci_G": G[1],
                          "linearised": lin, "criterion": criterion, "verdict": verdict,
                          "finding": finding})


def claim_i_levels(levels: list[float]) -> list[float]:
    """Levels of claim (i): perception level to 60 milli-g, else every simulated level."""
    inside = [a for a in levels if PERCEPTION_MG <= a <= CLAIM_I_TOP_MG]
    return inside or list(levels)


def _fig4_claims(cl: _Claims, d: _Data, inp: Inputs, levels4: list[float],
                 decomp: pd.DataFrame) -> dict[str, float]:
    e3 = inp.example_v2_250t
    levels = claim_i_levels(levels4)
    first = cl.cals[0]
    values: dict[str, float] = {}
    if not d.has("fig4", "v2"):
        return values
    if d.has("fig4", "linear"):
        def acc_ratio(c):
            return [d.paired("fig4", "v2", "linear", a, c) for a in levels]

        def worst(c):
            return max(acc_ratio(c), key=lambda v: v[0])
        sig = [r - h > 1 for r, h in acc_ratio(first)]
        cl.add("fig4_i", "(i) the V^2 system compares favourably with the optimised linear TMD "
               "from perception level to 60 milli-g",
               f"max over {min(levels):g}-{max(levels):g} mg of a_peak(V2)/a_peak(linear)",
               "'favourably'", cl.metric(worst), np.nan,
               "<= 1.15 (a threshold chosen by this study)", lambda x: x <= 1.15,
               "V^2 peaks " + _penalty(acc_ratio(first)) + " against the optimised linear "
               f"TMD's (S); significantly higher (paired 95 % interval) at {sum(sig)} of "
               f"{len(sig)} levels")
    C4 = next((x.C for x in inp.simulation.cases["fig4"].dampers
               if x.type == "V2"), None)
    if C4 is not None:
        best = ", ".join(f"{d.scan_best('fig4_C', c):,.0f} ({c[0].upper()})" for c in cl.cals)
        cl.add("fig4_C", f"C = {C4:,.0f} N/(m/s)^2 was confirmed by the non-linear simulation",
               f"a_peak(C = {C4:,.0f})/min over the scan - 1 at "
               f"{inp.simulation.optimisation_scans['fig4_C'].aref_mg:g} mg",
               f"{C4:,.0f}", cl.metric(lambda c: d.scan_excess("fig4_C", C4, c)), np.nan,
               "<= 0.01 (within 1 % of the scan minimum)", lambda x: x <= 0.01,
               f"scan minimum at C = {best}")

    def lin_sim(c, q_sim, q_lin):
        return [d.lin_over_sim("fig4", "v2", a, c, q_sim, q_lin) for a in levels]

    def under(c):
        m = _mean(lin_sim(c, "a_peak_mg", "a_hat_mg"))
        return 1 - m[0], m[1]

    def over(c):
        m = _mean(lin_sim(c, "xr_peak_m", "xr_hat_m"))
        return m[0] - 1, m[1]

    finding = "a_lin/a_sim range (S): " + _span(lin_sim(first, "a_peak_mg", "a_hat_mg"))
    qualifier = ""
    row = decomp[decomp["damper"] == "v2"] if len(decomp) else decomp
    if len(row):
        x = row.iloc[0]
        finding += (f"; at {x.aref_mg:g} mg: gap {x.gap:+.1%} = zeta1 = 0 in zeta_e "
                    f"{x.from_zeta1_0:+.1%}, rms {x.from_rms:+.1%}, peak factor "
                    f"{x.peak_factor_bare:.3g} bare against {x.peak_factor_tmd:.3g} with the "
                    f"TMD {x.from_peak_factor:+.1%}, residual {x.residual:+.1%}")
    cl.add("fig4_iii", "(iii) the linearised predictions of the peak accelerations are about "
           "10 % lower than those from the simulation",
           f"1 - mean over {min(levels):g}-{max(levels):g} mg of a_lin/a_sim (V2)", "0.10",
           cl.metric(under), np.nan,
           "0.05 to 0.15", lambda x: 0.05 <= x <= 0.15, finding, qualifier)
    cl.add("fig4_iv", "(iv) the predicted TMD motions of the linearised model are about 20 % "
           "higher than the simulated ones",
           f"mean over {min(levels):g}-{max(levels):g} mg of xr_lin/xr_sim - 1 (V2)",
           "0.20", cl.metric(over), np.nan, "0.10 to 0.30", lambda x: 0.10 <= x <= 0.30,
           "xr_lin/xr_sim range (S): " + _span(lin_sim(first, "xr_peak_m", "xr_hat_m")))
    a1000 = float(e3.aref_1000yr_mg)
    if d.has("fig4", "linear") and ("fig4", "linear", a1000) in d.lin:
        def motion_cut(c):
            r = _ratio(d.sim("fig4", "v2", a1000, c, "xr_peak_m"),
                       d.sim("fig4", "linear", a1000, c, "xr_peak_m"))
            return 1 - r[0], r[1]  # independent terms: the stroke samples are not kept
        lin_cut = 1 - d.lin[("fig4", "v2", a1000)].xr_hat_m / d.lin[("fig4", "linear",
                                                                      a1000)].xr_hat_m
        cl.add("fig4_v", "(v) at the 1000-year return period the V^2 TMD motions are some 50 % "
               "lower than those of the optimised linear TMD",
               f"1 - xr(V2)/xr(linear) at {a1000:g} mg", "0.50", cl.metric(motion_cut), lin_cut,
               "0.40 to 0.60", lambda x: 0.40 <= x <= 0.60)
    ad = float(e3.aref_design_mg)

    def reduction(c):
        a = d.sim("fig4", "v2", ad, c, "a_peak_mg")
        return 1 - a[0] / ad, a[1] / ad

    red = cl.metric(reduction)
    lin_red = 1 - d.lin[("fig4", "v2", ad)].a_hat_mg / ad
    cl.add("s3_35pct", "the damper reduces the acceleration by at least 35 % at the design level",
           f"1 - a_peak(V2)/a_ref at {ad:g} mg", ">= 0.35", red, lin_red, ">= 0.35",
           lambda x: x >= 0.35)
    values["min_reduction_S"] = red.get("sample_max", NAN2)[0]
    values["min_reduction_G"] = red.get("gaussian", NAN2)[0]
    values["min_reduction_lin"] = lin_red
    return values


def _fig6_claims(cl: _Claims, d: _Data, inp: Inputs) -> None:
    e4 = inp.building_utube
    a10, a70 = float(e4.aref_10yr_mg), float(e4.aref_1000yr_mg)
    d6 = {x.type: x for x in inp.simulation.cases["fig6"].dampers}
    first = cl.cals[0]
    for name, key, par, sym in (("fig6_C", "V2", "C", "C"), ("fig6_Fr", "friction", "Fr", "F_r")):
        if key not in d6:
            continue
        x0 = float(getattr(d6[key], par))
        best = ", ".join(f"{d.scan_best(name, c):,.0f} ({c[0].upper()})" for c in cl.cals)
        cl.add(f"{name}_opt", f"the linearised theory closely predicts the optimum {sym}",
               f"a_peak({sym} = {x0:,.0f})/min over the scan - 1", f"{x0:,.0f}",
               cl.metric(lambda c, name=name, x0=x0: d.scan_excess(name, x0, c)), np.nan,
               "<= 0.03 (within 3 % of the scan minimum)", lambda x: x <= 0.03,
               f"scan minimum at {best}")
    for kind in ("v2", "friction"):
        if not d.has("fig6", kind) or ("fig6", kind, a10) not in d.lin:
            continue

        def lin_sim(c, q_sim, q_lin, kind=kind):
            return [d.lin_over_sim("fig6", kind, a, c, q_sim, q_lin) for a in (a10, a70)]

        def worst(c, lin_sim=lin_sim):
            rs = lin_sim(c, "a_peak_mg", "a_hat_mg")
            return min(r for r, _ in rs), max(h for _, h in rs)

        cl.add(f"fig6_estimates_{kind}", "the linearised theory gives reasonable estimates of "
               f"the reduction ({kind} TMD)", f"min of a_lin/a_sim at {a10:g} and {a70:g} mg",
               "'reasonable'", cl.metric(worst), np.nan, ">= 0.75 (within 25 %)",
               lambda x: x >= 0.75,
               "a_lin/a_sim (S): " + _span(lin_sim(first, "a_peak_mg", "a_hat_mg"))
               + "; xr_lin/xr_sim (S): " + _span(lin_sim(first, "xr_peak_m", "xr_hat_m")))
    if d.has("fig6", "friction") and d.has("fig6", "v2"):
        xv = d.lin[("fig6", "v2", a70)].xr_hat_m
        cl.add("fig6_friction_motion", "friction damper: large TMD motions at excitation levels "
               "well above the design point", f"xr(friction)/xr(V2) at {a70:g} mg", "'large'",
               cl.metric(lambda c: _ratio(d.sim("fig6", "friction", a70, c, "xr_peak_m"),
                                          d.sim("fig6", "v2", a70, c, "xr_peak_m"))),
               d.lin[("fig6", "friction", a70)].xr_hat_m / xv if xv > 0 else np.nan,
               ">= 2", lambda x: x >= 2)

        def falloff(c):
            p10 = d.sim("fig6", "friction", a10, c, "a_peak_mg")
            p70 = d.sim("fig6", "friction", a70, c, "a_peak_mg")
            return p70[0] / a70 - p10[0] / a10, float(np.hypot(p70[1] / a70, p10[1] / a10))

        lin_fall = (d.lin[("fig6", "friction", a70)].a_hat_mg / a70
                    - d.lin[("fig6", "friction", a10)].a_hat_mg / a10)
        cl.add("fig6_friction_falloff", "friction damper: the reduction falls off quickly away "
               "from the design point", f"a/a_ref at {a70:g} mg minus a/a_ref at {a10:g} mg",
               "'quickly'", cl.metric(falloff), lin_fall, ">= 0.15", lambda x: x >= 0.15)
    if d.has("fig6", "v2"):
        a_max = float(e4.a_max_mg)
        cl.add("fig6_margin", "the 20 % margin (10 milli-g design) keeps the peak at or below "
               "12 milli-g at the 10-year level", f"a_peak(V2) at {a10:g} mg (milli-g)",
               f"<= {a_max:g}", cl.metric(lambda c: d.sim("fig6", "v2", a10, c, "a_peak_mg")),
               d.lin[("fig6", "v2", a10)].a_hat_mg, f"<= {a_max:g}", lambda x: x <= a_max)


def build_claims(inp: Inputs, table: pd.DataFrame, lin: dict, scans: pd.DataFrame,
                 points: list, levels4: list[float], decomp: pd.DataFrame):
    """The claims table and the values the template and the source comparison need.

    Returns
    -------
    claims : DataFrame
        One row per claim (id, claim, metric, source, sim_S, ci_S, sim_G, ci_G,
        linearised, criterion, verdict, finding).
    values : dict
        ``min_reduction_S/G/lin`` and ``min_reduction_holds`` (1 = the simulated V^2 TMD
        reduces the design-level peak by at least 35 %, sample-max basis if run).
    """
    cl = _Claims(calibrations(inp.simulation))
    data = _Data(table, lin, scans,
                 {(p.case, p.damper, p.aref_mg, p.calibration): p for p in points})
    values = _fig4_claims(cl, data, inp, levels4, decomp)
    _fig6_claims(cl, data, inp)
    s, g = values.get("min_reduction_S", np.nan), values.get("min_reduction_G", np.nan)
    values["min_reduction_holds"] = float((s if np.isfinite(s) else g) >= 0.35)
    return pd.DataFrame(cl.rows), values
