"""tuned_mass_dampers verdicts: every conclusion of the page as an ``out.claim``.

Each sentence is computed from the results of this run (the decision block, the
discussion, the index summary and one claim per row of ``paper_claims.csv``);
the template only places them. Statements about the source's printed values
are ``about="source"``; the printed values come from ``printed.yaml``.
"""

from __future__ import annotations

from importlib import resources

import numpy as np
import pandas as pd

from vibreport.config import load_yaml
from vibreport.numerics import tmd

from .inputs import Inputs, calibrations, case_levels
from .robustness import verdict as limit_verdict

BASIS = {"sample_max": "sample-max", "gaussian": "Gaussian"}


def printed_values() -> dict[str, float]:
    """``{id: value}`` of ``printed.yaml`` (the source's printed numbers)."""
    text = resources.files(__package__).joinpath("printed.yaml")
    with resources.as_file(text) as p:
        return {e["id"]: e["value"] for e in load_yaml(p)}


def g(x: float, n: int = 3) -> str:
    """``x`` to ``n`` significant digits, thousands with a thin separator."""
    if not np.isfinite(x):
        return "n/a"
    s = f"{x:.{n}g}"
    if "e" not in s or abs(x) < 1:
        return s
    return f"{float(s):,.0f}".replace(",", " " if abs(x) >= 1e4 else "")


def against(v: str, limit: str) -> str:
    """``it meets the limit`` / ``it misses`` / ``whether it meets ... cannot be decided``."""
    if v in ("meets", "misses"):
        return f"it **{v}** {limit}"
    return f"whether it meets {limit} **cannot be decided** at this sample size"


def pct(x: float, n: int = 1, sign: bool = True) -> str:
    return "n/a" if not np.isfinite(x) else f"{100 * x:{'+' if sign else ''}.{n}f} %"


# Inputs that are the method, not the source's system: changing them leaves a statement
# about the source evaluable (a finer step, more samples, another seed, the other basis).
METHOD_KEYS = ("simulation.dt_per_period", "simulation.n_samples", "simulation.batch_size",
               "simulation.seed", "simulation.calibration", "simulation.run_both_calibrations",
               "simulation.max_sample_steps", "simulation.dt_halving_check_samples",
               "simulation.n_shards", "simulation.optimisation_scans", "linear_charts",
               "budget")
SIM_SOURCE = ["simulation.record_s", "simulation.warmup_s", "simulation.force_band_over_OmegaO",
              "simulation.cases"]
# The source's inputs each statement about the source rests on.
DEPS_S3 = ["constants", "example_v2_250t"]
DEPS_S4 = ["constants", "building_utube"]
DEPS_FIG4 = DEPS_S3 + SIM_SOURCE
DEPS_FIG6 = DEPS_S4 + SIM_SOURCE
NOT_APPLICABLE = "not applicable: inputs changed"


def source_changed(out, deps: list[str]) -> list[str]:
    """Changed source inputs among ``deps`` (method inputs and quick reductions excluded)."""
    return [k for k in out.depends_changed(deps) if k not in out.reduced
            and not any(k == m or k.startswith(m + ".") for m in METHOD_KEYS)]


class _Emitter:
    """``out.claim`` with the evidence restricted to what this run wrote.

    A claim about the source (``about="source"``) with ``deps`` whose source inputs the user
    changed is stated as not applicable: a verdict on the paper is never drawn from the
    user's numbers.
    """

    def __init__(self, out, tables: set[str], figures: set[str]):
        self.out, self.tables, self.figures = out, tables, figures
        self.ids: list[str] = []

    def __call__(self, cid: str, text: str, *, verdict: str, value=None, unit: str = "",
                 evidence=(), about: str = "inputs", deps: list[str] | None = None) -> None:
        changed = source_changed(self.out, deps) if about == "source" and deps else []
        if changed:
            text = ("Not applicable for these inputs: this statement about the source is "
                    "evaluated at the source's inputs only, and "
                    + ", ".join(f"`{k}`" for k in changed) + " changed.")
            verdict, value, unit = NOT_APPLICABLE, None, ""
        ev = [e for e in evidence
              if (e.startswith("table:") and e[6:] in self.tables)
              or (e.startswith("figure:") and e[7:] in self.figures)]
        value = None if value is None or not np.isfinite(value) else float(value)
        self.ids.append(cid)
        self.out.claim(cid, text, verdict=verdict, value=value, unit=unit, evidence=ev,
                       about=about)


def _point(mc, case, damper, aref, cal):
    return next((p for p in mc.points if p.case == case and p.damper == damper
                 and np.isclose(p.aref_mg, aref) and p.calibration == cal), None)


def emit(out, *, inp: Inputs, chart2: pd.DataFrame, s3: dict, s4: dict, mc, lin: dict,
         sens: pd.DataFrame,
         penalty: pd.DataFrame, decomp: pd.DataFrame, robust: pd.DataFrame,
         paper: pd.DataFrame) -> list[str]:
    """Every claim of the page; returns their ids."""
    tables = {"monte_carlo", "v2_penalty", "paper_claims", "design_sensitivity",
              "section3_chain", "section4_chain", "linear_optimum", "optimisation_scans",
              "dt_halving", "linearised_vs_simulated", "monte_carlo_details"}
    if len(decomp):
        tables.add("claim_iii_decomposition")
    if len(robust):
        tables.add("robustness")
    figs = {"fig2", "fig3", "fig4", "fig6", "optimisation_scans"}
    claim = _Emitter(out, tables, figs)
    pv = printed_values()
    sim = inp.simulation
    cal = calibrations(sim)[0]
    basis = BASIS[cal]
    e4 = inp.building_utube
    a10, a1000 = float(e4.aref_10yr_mg), float(e4.aref_1000yr_mg)
    levels6 = case_levels(inp, "fig6")
    d6 = {d.kind: d for d in mc.runs["fig6"].dampers}
    n = sim.n_samples

    # -- the answer: the Section 4 V^2 design at the 10-year level
    head = _point(mc, "fig6", "v2", a10, cal)
    tab_ref = "Section 4 chain"
    if head is not None:
        v = limit_verdict(head.a_peak_mg, head.a_peak_ci_mg, e4.a_max_mg)
        # the simulated damper against the chain's design for these inputs: C to 1 %, f to
        # the 0.5 % the printed 0.98 carries (the rule f = 1/(1+mu))
        offs = []
        if abs(d6["v2"].p / s4["C"] - 1) > 0.01:
            offs.append(f"$C$ (design value {g(s4['C'])} N/(m/s)², simulated "
                        f"{g(d6['v2'].p)})")
        if abs(d6["v2"].f / s4["f_rule"] - 1) > 0.005:
            offs.append(f"$f$ (rule $1/(1+\\mu)$ = {g(s4['f_rule'], 3)}, simulated "
                        f"{g(d6['v2'].f, 3)})")
        off_design = (" The simulated damper is not the chain's design for these inputs in "
                      + " and ".join(offs) + f" ({tab_ref}).") if offs else ""
        claim("answer", (
            f"For the Section 4 building ({g(e4.fO_Hz)} Hz, $\\zeta_1$ = {pct(e4.zeta1, 1, False)}, "
            f"$\\mu$ = {g(e4.mu)}) the V² TMD tuned to $f$ = {g(d6['v2'].f, 4)} with "
            f"$C$ = {g(d6['v2'].p)} N/(m/s)² gives a simulated 10-year peak of "
            f"**{g(head.a_peak_mg)} ± {g(head.a_peak_ci_mg, 2)} milli-g** ({basis} basis, "
            f"{n} samples, 95 % interval) at $a_{{ref}}$ = {g(a10)} milli-g: "
            + against(v, f"the {g(e4.a_max_mg)} milli-g limit")
            + (f" (the design target was {g(e4.a_design_target_mg)} milli-g)" if v == "meets"
               else "") + "."
            + off_design),
            verdict=v, value=head.a_peak_mg, unit="milli-g",
            evidence=["figure:fig6", "table:monte_carlo"])
    else:
        claim("answer", "The Fig. 6 case simulates no V² damper, so this run gives no answer for "
              "the Section 4 V² design; add one to `simulation.cases.fig6.dampers`.",
              verdict="not simulated")

    # -- the V^2 penalty on the design's own building (Fig. 6), paired
    pen6 = penalty[(penalty["case"] == "fig6") & (penalty["method"] == cal)] \
        if len(penalty) else penalty
    if len(pen6):
        picks = sorted({a10, a1000, max(levels6)})
        parts = []
        for a in picks:
            r = pen6[np.isclose(pen6["aref_mg"], a)]
            if len(r):
                x = r.iloc[0]
                parts.append(f"{pct(x.excess)} ± {pct(x.ci_paired, 1, False)} at {g(a)} milli-g")
        words = pen6["verdict"].tolist()
        nh = words.count("higher")
        v = ("higher at every level" if nh == len(words) else
             f"higher at {nh} of {len(words)} levels")
        others = [f"{g(a)}" for a, w in zip(pen6["aref_mg"], words, strict=True) if w != "higher"]
        claim("penalty", (
            f"Its price against the optimised linear TMD on the same building (Fig. 6, "
            f"{basis} basis, paired on common random numbers): peak accelerations "
            + ", ".join(parts) + f"; {v}"
            + (f" (not significantly different at {', '.join(others)} milli-g)" if others
               else " (every paired interval excludes zero)") + "."),
            verdict=v, value=float(pen6.loc[np.isclose(pen6["aref_mg"], a10), "excess"].iloc[0])
            if np.isclose(pen6["aref_mg"], a10).any() else None, unit="",
            evidence=["table:v2_penalty", "figure:fig6"])
    else:
        claim("penalty", "The Fig. 6 case does not simulate both a V² and a linear TMD, so no "
              "penalty against the linear TMD is computed.", verdict="not simulated")

    # -- strokes at the 1000-year level; the U-tube's free space is about the water level in
    # the reservoirs, which rises (L/L_e)(A_o/A_R) x_r (spec 2.9), not about x_r itself
    free = float(e4.utube.free_space_m)
    u = e4.utube
    level = float(u.L_over_Le * (u.B_m * u.D_m) / (u.B_m * u.W_m))
    pts = {k: _point(mc, "fig6", k, a1000, cal) for k in ("v2", "linear", "friction")}
    rise_sim = rise_need = np.nan
    if pts["v2"] is not None:
        xv = pts["v2"].xr_peak_m
        rise_sim = level * xv
        rise_need = max(rise_sim, float(s4["rise_m"]))
        bits = [f"the V² TMD's peak relative stroke is {g(xv, 2)} m"]
        if pts["linear"] is not None:
            xl = pts["linear"].xr_peak_m
            bits.append(f"{'smaller' if xv < xl else 'larger'} than the linear TMD's "
                        f"{g(xl, 2)} m")
        fits = "fits" if rise_need < free else "does not fit"
        text = (f"At the 1000-year level ($a_{{ref}}$ = {g(a1000)} milli-g, {basis} basis) "
                + ", ".join(bits) + f"; in the U-tube it raises the reservoir water level by "
                f"$(L/L_e)(A_o/A_R)\\,\\hat x_r$ = {g(level, 3)} × {g(xv, 2)} = "
                f"**{g(rise_sim, 3)} m** ({g(float(s4['rise_m']), 3)} m linearised), which "
                f"{fits} the {g(free)} m free space above the water.")
        if pts["friction"] is not None and xv > 0:
            xf = pts["friction"].xr_peak_m
            text += (f" A friction TMD (a sliding mass, not the U-tube) sized at the design "
                     f"point would move **{g(xf, 2)} m**, {g(xf / xv, 2)} times the V² stroke.")
        claim("stroke", text, verdict=fits, value=rise_sim, unit="m",
              evidence=["table:monte_carlo", "figure:fig6", "table:section4_chain"])
    else:
        claim("stroke", "No V² damper in the Fig. 6 case: no stroke is simulated.",
              verdict="not simulated")

    # -- robustness on the headline's basis
    if len(robust):
        parts, vs = [], []
        for _, x in robust.iterrows():
            if x.variant.startswith("design"):
                continue
            vv = limit_verdict(x.a_sim_mg, x.a_sim_ci_mg, e4.a_max_mg)
            vs.append(vv)
            what = (f"a building frequency {pct(x.building_frequency_factor - 1, 0)} off "
                    f"the design value (TMD unchanged)" if x.variant.startswith("building")
                    else f"the U-tube as printed ($f$ = {g(x.tmd_f, 4)})")
            parts.append(f"{what}: {g(x.a_sim_mg)} ± {g(x.a_sim_ci_mg, 2)} milli-g simulated "
                         f"({pct(x.change)} ± {pct(x.change_ci, 1, False)} against the design), "
                         f"{g(x.a_lin_v2_mg, 4)} milli-g by the V² linearisation (the source's method; "
                         f"a linear TMD at the design point with exact $\\zeta_1$: "
                         f"{g(x.a_lin_design_mg, 4)}); " + against(vv, "the limit"))
        det_v = [w for w, (_, x) in zip(vs, robust.iloc[1:].iterrows(), strict=True)
                 if x.variant.startswith("building")]
        ut_v = [w for w, (_, x) in zip(vs, robust.iloc[1:].iterrows(), strict=True)
                if not x.variant.startswith("building")]

        def summ(ws):
            return ("meets" if all(w == "meets" for w in ws) else
                    "misses" if "misses" in ws else "undecided")
        v = f"detuned: {summ(det_v)}; U-tube as printed: {summ(ut_v)}"
        parts[0] = parts[0][:1].upper() + parts[0][1:]
        claim("robustness", (
            f"**Robustness ({basis} basis, as the headline, {n} samples).** "
            + "; ".join(parts) + f". With the building frequency off by up to "
            f"{pct(max(abs(f - 1) for f in robust['building_frequency_factor']), 0, False)} the "
            f"design {'meets' if summ(det_v) == 'meets' else 'is not shown to meet'} the "
            f"{g(e4.a_max_mg)} milli-g limit; with the U-tube as printed it "
            f"{'meets' if summ(ut_v) == 'meets' else 'misses' if summ(ut_v) == 'misses' else 'is not shown to meet'} "
            "it (95 % intervals against the limit)."),
            verdict=v, value=float(robust["a_sim_mg"].max()), unit="milli-g",
            evidence=["table:robustness"])
    else:
        claim("robustness", "No V² damper in the Fig. 6 case: its robustness is not simulated.",
              verdict="not simulated")

    # -- building damping (linear theory)
    dmp = sens[sens["case"] == "building damping"]
    with_tmd = float(dmp["a_hat_mg"].max() / dmp["a_hat_mg"].min() - 1)
    without = float(dmp["a_hat_no_tmd_mg"].max() / dmp["a_hat_no_tmd_mg"].min() - 1)
    v = "less sensitive with the TMD" if with_tmd < without else "not less sensitive with the TMD"
    claim("damping_sensitivity", (
        f"With the TMD the 10-year peak (linear theory) ranges over {pct(with_tmd, 0, False)} "
        f"for $\\zeta_1$ from {pct(dmp['zeta1'].min(), 1, False)} to "
        f"{pct(dmp['zeta1'].max(), 1, False)} ("
        + ", ".join(f"{g(a)}" for a in dmp["a_hat_mg"]) + " milli-g), against "
        f"{pct(without, 0, False)} without it (" + ", ".join(f"{g(a)}" for a in dmp["a_hat_no_tmd_mg"])
        + f" milli-g): the peak is {v}."),
        verdict=v, value=with_tmd, evidence=["table:design_sensitivity"])

    # -- the U-tube as printed
    f_req = s4["tmd_frequency_Hz"]
    dev = s4["f_utube_Hz"] / f_req - 1
    tunes = abs(dev) <= 0.01
    v = "tunes" if tunes else "does not tune"
    claim("utube_tuning", (
        f"The U-tube geometry (one-dimensional model) {v}: it gives {g(s4['f_utube_Hz'])} Hz "
        f"($k$ = {g(s4['k_utube_N_m'] / 1e3)} kN/m) where the design needs {g(f_req)} Hz "
        f"({pct(dev)}); an air column $H$ = {g(s4['H_tuned_m'])} m instead of "
        f"{g(e4.utube.H_m)} m would tune it."),
        verdict=v, value=dev, evidence=["table:section4_chain"],
        about="source", deps=DEPS_S4)

    # -- claim (iii): decomposition
    row = decomp[decomp["damper"] == "v2"] if len(decomp) else decomp
    if len(row):
        x = row.iloc[0]
        if x.gap + x.gap_ci < 0:
            v = f"theory unconservative by {pct(-x.gap, 0, False)}"
        elif x.gap - x.gap_ci > 0:
            v = f"theory conservative by {pct(x.gap, 0, False)}"
        else:
            v = "no significant gap"
        factors = {"$\\zeta_1 = 0$ in $\\zeta_e$": x.from_zeta1_0, "the rms ratio": x.from_rms,
                   "the peak factor": x.from_peak_factor}
        big = max(factors, key=lambda k: abs(factors[k]))
        lin_row = decomp[decomp["damper"] == "linear"]
        lin_txt = ""
        if len(lin_row):
            y = lin_row.iloc[0]
            lin_txt = (f" The linear TMD, for which the theory is exact, shows "
                       f"{pct(y.gap)} for the same reason (peak factor "
                       f"{g(y.peak_factor_bare)} bare against {g(y.peak_factor_tmd)}).")
        claim("claim_iii", (
            f"Claim (iii), linearised peaks \"about 10 % lower\" than simulated: at "
            f"{g(x.aref_mg)} milli-g the linearised V² peak {g(x.a_lin_mg)} milli-g is "
            f"{pct(x.gap)} ± {pct(x.gap_ci, 1, False)} against the simulated "
            f"{g(x.a_sim_mg)} milli-g, with $a_{{ref}}$ the expected 30-minute peak of the "
            f"bare building. The factors: $\\zeta_1 = 0$ in $\\zeta_e$ {pct(x.from_zeta1_0)} "
            f"({g(x.a_lin_mg)} against {g(x.a_lin_exact_zeta1_mg)} milli-g), the rms ratio "
            f"{pct(x.from_rms)}, the peak factor {pct(x.from_peak_factor)} (the bare "
            f"building's {g(x.peak_factor_bare)} against the TMD response's "
            f"{g(x.peak_factor_tmd)}; the theory keeps the bare one), residual "
            f"{pct(x.residual)}. The largest part is {big}: on this basis the gap is a property "
            f"of the response the theory leaves out, not a calibration artefact ({v})."
            + lin_txt),
            verdict=v, value=x.gap, evidence=["table:claim_iii_decomposition"],
            about="source", deps=DEPS_FIG4)
    else:
        claim("claim_iii", "Claim (iii) is not decomposed in this run (it needs the sample-max "
              "basis and a V² damper in the Fig. 4 case).", verdict="not computed",
              about="source")

    # -- "higher at every level" in Fig. 4, paired
    pen4 = penalty[(penalty["case"] == "fig4") & (penalty["method"] == cal)] \
        if len(penalty) else penalty
    if len(pen4):
        words = pen4["verdict"].tolist()
        nh = words.count("higher")
        v = "higher at every level" if nh == len(words) else f"higher at {nh} of {len(words)} levels"
        parts = [f"{pct(x.excess)} ± {pct(x.ci_paired, 2, False)} at {g(x.aref_mg)}"
                 for _, x in pen4.iterrows()]
        ratio = float(np.nanmedian(pen4["ci_independent"] / pen4["ci_paired"]))
        claim("fig4_penalty", (
            f"Fig. 4 (Section 3 building, {basis} basis): V² peak against the optimised "
            f"linear TMD " + ", ".join(parts) + f" milli-g (paired 95 % intervals, common "
            f"random numbers; {g(ratio, 2)} times narrower than treating the means as "
            f"independent): {v}."),
            verdict=v, value=float(pen4["excess"].max()), evidence=["table:v2_penalty",
                                                                    "figure:fig4"])
    else:
        claim("fig4_penalty", "The Fig. 4 case does not simulate both a V² and a linear TMD.",
              verdict="not simulated")

    # -- Section 3 and Section 4 printed values (about the source)
    xr = s3["xr_hat_m"] / pv["s3.xr_hat"] - 1
    claim("s3_xr_hat", (
        f"Section 3's peak TMD motion $R\\hat x$ = {g(pv['s3.xr_hat'])} m is not reproduced by "
        f"any variant: the chain gives {g(s3['xr_hat_m'])} m ({pct(xr)}); with the printed value "
        f"the formula gives $C$ = {g(s3['C_printed_sigma_r'], 4)} N/(m/s)² (printed "
        f"{g(pv['s3.C'])}), the recomputed chain {g(s3['C_chain'], 4)}."
        if abs(xr) > 0.005 else
        f"Section 3's $R\\hat x$ = {g(pv['s3.xr_hat'])} m is reproduced ({g(s3['xr_hat_m'])} m)."),
        verdict="not reproduced" if abs(xr) > 0.005 else "reproduced", value=xr,
        evidence=["table:section3_chain"], about="source", deps=DEPS_S3)
    ratio = pv["s4.a_over_d"] / s4["a_over_d"]
    claim("s4_a_over_d", (
        f"The printed $a/d$ = {g(pv['s4.a_over_d'])} is {g(ratio, 3)} times $a/d$ for "
        f"$a$ = {g(s4['a_2sigma_m'])} m and $d$ = {g(e4.utube.hole_d_m * 1e3)} mm "
        f"({g(s4['a_over_d'])})."),
        verdict=f"{g(ratio, 2)} times", value=ratio, evidence=["table:section4_chain"],
        about="source", deps=DEPS_S4)
    c_dev = s4["C"] / pv["s4.C"] - 1
    fr_dev = s4["Fr_N"] / pv["s4.Fr_opt"] - 1
    ok = abs(c_dev) < 0.01 and abs(fr_dev) < 0.01
    claim("normalisation", (
        f"Section 4: $C$ = {g(s4['C'], 4)} N/(m/s)² (printed {g(pv['s4.C'])}, {pct(c_dev)}) and "
        f"$F_r$ = {g(s4['Fr_N'], 4)} N (printed {g(pv['s4.Fr_opt'])}, {pct(fr_dev)}) with "
        f"$\\zeta_2$ normalised as `{inp.constants.zeta2_normalisation}`: "
        + ("they agree to 1 %, which confirms this normalisation." if ok else
           "they do not agree to 1 %.")),
        verdict="agrees" if ok else "disagrees", value=c_dev,
        evidence=["table:section4_chain"], about="source",
        deps=[d for d in DEPS_S4 if d != "constants"]
        + ["constants.g_n", "constants.peak_factor", "constants.zeta_e_with_zeta1"])

    # -- linear charts
    peaks = chart2.loc[chart2.groupby("zeta2")["zeta_e"].idxmax(), "f"].to_numpy()
    spread = float(peaks.max() - peaks.min())
    same = spread <= 2 * float(np.diff(np.unique(chart2["f"])).max())  # within the grid step
    claim("fig2_peaks", (
        f"With $\\zeta_2$ normalised as `{inp.constants.zeta2_normalisation}` the $\\zeta_e$ "
        f"curves of Fig. 2 peak at $f$ = {g(peaks.min(), 4)}"
        + (f" to {g(peaks.max(), 4)}" if spread > 0 else "")
        + (" (the same tuning within the chart's grid)." if same else
           " (the optimum tuning moves with the damping).")),
        verdict="same f" if same else "different f", value=spread,
        evidence=["figure:fig2"])
    mu2 = inp.linear_charts.fig2.mu
    opt = tmd.h2_optimum(mu2)
    f_r, z_r = tmd.rule_design(mu2)
    rp = tmd.tmd_performance(mu2, f_r, z_r)
    loss = 1 - rp.zeta_e / opt.zeta_e
    claim("rule_point", (
        f"For $\\mu$ = {g(mu2)} the H2 optimum is $f$ = {g(opt.f, 6)}, $\\zeta_2$ = "
        f"{g(opt.zeta2, 5)}, $\\zeta_e$ = {g(opt.zeta_e, 5)}; the paper's rule point "
        f"($f = 1/(1+\\mu)$, $\\zeta_2 = \\sqrt{{\\mu}}/2$) gives $\\zeta_e$ = {g(rp.zeta_e, 6)} "
        f"and $R$ = {g(rp.R, 5)}, {pct(loss, 2, False)} below the optimum's $\\zeta_e$."),
        verdict=f"{pct(loss, 2, False)} below the optimum", value=loss,
        evidence=["table:linear_optimum", "figure:fig2"])
    mu_dh = 0.01 if 0.01 in inp.linear_charts.optimum_mu_values else mu2
    dh = tmd.den_hartog(mu_dh)
    share = dh.zeta_e / tmd.h2_optimum(mu_dh).zeta_e
    claim("den_hartog", (
        f"Den Hartog's harmonic optimum reaches {pct(share, 1, False)} of the H2 $\\zeta_e$ "
        f"under random load ($\\mu$ = {g(mu_dh)}: $\\zeta_e$ = {g(dh.zeta_e, 4)})."),
        verdict=pct(share, 1, False), value=share, evidence=["table:linear_optimum"])

    # -- simulation quality
    h = pd.DataFrame(mc.halving)
    if len(h):
        rel = max(abs(grp.sort_values("dt_s")[q].iloc[0] / grp.sort_values("dt_s")[q].iloc[1] - 1)
                  for _, grp in h.groupby(["damper", "calibration"])
                  for q in ("a_peak_mg", "xr_peak_m"))
        claim("dt_halving", (
            f"Halving the time step changes the non-linear peaks by at most {pct(rel, 2, False)} "
            f"({'below' if rel < 0.005 else 'above'} the 0.5 % required)."),
            verdict="converged" if rel < 0.005 else "not converged", value=rel,
            evidence=["table:dt_halving"])

    # -- the paper's claims, one by one
    for _, c in paper.iterrows():
        S = c.sim_S if cal == "sample_max" else c.sim_G
        vals = "; ".join(f"{tag} {g(v)} ± {g(h, 2)}" for tag, v, h in
                         (("S", c.sim_S, c.ci_S), ("G", c.sim_G, c.ci_G)) if np.isfinite(v))
        claim(f"paper_{c.id}", (
            f"{c.claim}: **{c.verdict}** (criterion {c.criterion}"
            + (f"; {vals}" if vals else "") + ")"
            + (f"; {c.finding}" if isinstance(c.finding, str) and c.finding else "") + "."),
            verdict=c.verdict, value=S, evidence=["table:paper_claims"], about="source",
            deps=DEPS_FIG6 if c.id.startswith("fig6") else DEPS_FIG4)
    bases = {b: [c.id for _, c in paper.iterrows() if b in c.verdict]
             for b in ("both bases", "sample-max basis only", "Gaussian basis only")}
    rep = [c.id for _, c in paper.iterrows() if c.verdict.startswith("reproduced")]
    und = [c.id for _, c in paper.iterrows() if "cannot be decided" in c.verdict
           and not c.verdict.startswith("reproduced")]
    nrep = [c.id for _, c in paper.iterrows() if c.id not in rep and c.id not in und]
    other = [i for i in rep if not any(i in v for v in bases.values())]
    claim("paper_bases", (
        "Of the paper's claims tested against the simulation, "
        + "; ".join(f"{', '.join(v)} hold on {k}" for k, v in bases.items() if v)
        + (f"; {', '.join(other)} hold as qualified in the claims table" if other else "")
        + (f"; {', '.join(und)} cannot be decided (a 95 % interval straddles the criterion)"
           if und else "")
        + (f"; {', '.join(nrep)} are not reproduced" if nrep else "") + "."
        if len(paper) else "No claim of the paper is testable with the configured dampers."),
        verdict=f"{len(rep)} of {len(paper)} reproduced", value=len(rep),
        evidence=["table:paper_claims"], about="source", deps=DEPS_FIG4 + DEPS_FIG6)

    # -- what to do next
    steps = []
    if head is not None and limit_verdict(head.a_peak_mg, head.a_peak_ci_mg, e4.a_max_mg) != "meets":
        # the source's rule zeta_e = sqrt(mu)/4 with zeta1 = 0 for the design target
        mu_req = 16 * e4.zeta1**2 * ((a10 / e4.a_design_target_mg) ** 2 - 1) ** 2
        excess = head.a_peak_mg / lin[("fig6", "v2", a10)].a_hat_mg - 1
        d3 = decomp[decomp["damper"] == "v2"] if len(decomp) else decomp
        iii_ref = (f"; claim (iii) is Fig. 4's linearised-against-simulated gap, {pct(float(d3['gap'].iloc[0]))} at "
                   f"{g(float(d3['aref_mg'].iloc[0]))} milli-g" if len(d3) else "")
        steps.append(f"redesign: the simulated 10-year peak {g(head.a_peak_mg)} milli-g is not "
                     f"shown to meet the {g(e4.a_max_mg)} milli-g limit; by the source's rule "
                     f"the {g(e4.a_design_target_mg)} milli-g design target needs "
                     f"$\\mu \\ge$ {g(mu_req)} (now {g(e4.mu)}), and the simulated peak lies "
                     f"{pct(abs(excess), 0, False)} {'above' if excess > 0 else 'below'} the "
                     f"linearised one at {g(a10)} milli-g (Fig. 6)" + iii_ref)
    if not tunes:
        steps.append(f"retune the U-tube (air column {g(s4['H_tuned_m'])} m, or the reservoir "
                     f"area) to {g(f_req)} Hz")
    if len(robust):
        det = robust[robust["variant"].str.startswith("building")]
        bad = [x for _, x in det.iterrows()
               if limit_verdict(x.a_sim_mg, x.a_sim_ci_mg, e4.a_max_mg) != "meets"]
        if bad:
            steps.append("measure the building frequency before fixing the TMD: at "
                         + " and ".join(pct(x.building_frequency_factor - 1, 0) for x in bad)
                         + " the simulated peak is not shown to meet the limit")
        else:
            steps.append("the building frequency may be off by "
                         + pct(float(np.max(np.abs(det['building_frequency_factor'] - 1))), 0,
                               False) + " without losing the limit; check it anyway")
    if np.isfinite(rise_need) and rise_need >= free:
        steps.append(f"enlarge the free space above the reservoir water from {g(free)} m to "
                     f"more than the 1000-year level rise of {g(rise_need, 3)} m")
    text = "; ".join(steps) + "." if steps else "nothing further."
    claim("next", "**Next.** " + text[:1].upper() + text[1:],
          verdict=f"{len(steps)} steps", value=len(steps))

    # -- the index card
    parts = []
    if head is not None:
        parts.append(f"the Section 4 V² TMD gives a simulated 10-year peak of "
                     f"{g(head.a_peak_mg)} ± {g(head.a_peak_ci_mg, 2)} milli-g against the "
                     f"{g(e4.a_max_mg)} milli-g limit ({limit_verdict(head.a_peak_mg, head.a_peak_ci_mg, e4.a_max_mg)})")
    if len(pen6):
        parts.append(f"peaks {pct(float(pen6['excess'].min()))} to "
                     f"{pct(float(pen6['excess'].max()))} against a linear TMD on the same "
                     f"building ({g(float(pen6['aref_mg'].min()))} to "
                     f"{g(float(pen6['aref_mg'].max()))} milli-g, {basis} basis)")
    parts.append(f"the U-tube geometry does not tune ({g(s4['f_utube_Hz'])} Hz, not "
                 f"{g(f_req)} Hz)" if not tunes else "the U-tube geometry tunes")
    claim("summary", "Linear, V² and friction TMDs on a wind-excited building: "
          + "; ".join(parts) + ".", verdict=limit_verdict(head.a_peak_mg, head.a_peak_ci_mg,
                                                         e4.a_max_mg) if head else "no answer")
    return claim.ids
