"""feeder_bowl verdicts: every conclusion of the page as a computed ``out.claim``.

Written from the results of this run; statements about the source document carry
``about="source"`` and are made only while the inputs they rest on are the source's.
"""

from __future__ import annotations

import math
from typing import Any

from vibreport.study import CLOSE_REL, default_status

from .calibration import WorkedExample
from .model import Params, PlateSet, set_summary


def _pct(x: float, n: int = 1) -> str:
    return f"{100 * x:.{n}f} %"


def _set_text(s: dict[str, Any], p: Params) -> str:
    """"**5+1** ($\\Theta$ = 0.0856 rad, $\\beta$ = 0.779, margin 4.9 % to the 0.09 rad limit)"."""
    return (f"**{s['label']}** ($\\Theta$ = {s['theta_rad']:.3g} rad, $\\beta$ = "
            f"{s['beta']:.3g}, margin {_pct(s['margin'])} to the {p.theta_max:g} rad limit)")


def _above_text(s: dict[str, Any], below: dict[str, Any] | None, p: Params) -> str:
    """"." for a set below resonance; for one above, the run-up warning and the best set
    below resonance."""
    if not s["above_resonance"]:
        return "."
    return (f". It runs above resonance ($\\beta$ = {s['beta']:.3g} > 1: $f_n$ = "
            f"{s['f_n_Hz']:.3g} Hz against the {p.f:g} Hz drive, air damping $\\zeta$ = "
            f"{s['zeta_air']:.2g}), so every run-up passes through resonance and needs a fast "
            "or damped start; "
            + (f"the best set below resonance is {_set_text(below, p)}." if below else
               "no set below resonance is within the limit."))


def make_claims(out, *, p: Params, r: dict[str, Any], chosen: PlateSet,
                we: WorkedExample, dmax_air: float) -> None:
    """Record every claim of the page."""
    red, orig = r["redesign"], r["original"]
    st = r["stress"]
    src_red = not out.depends_changed(out.printed["redesign.theta"].get("depends_on"))
    n_sets, n_feas = r["n_sets"], r["n_feasible"]
    best = r["best"]

    # -- the answer: the chosen set with Theta, beta and margin; a set above resonance is
    # flagged (the run-up passes through resonance) and the best set below it given
    if best:
        text = (f"Under the configured model the best set of the {n_sets} in the inventory is "
                f"{_set_text(best, p)}" + _above_text(best, r.get("best_below"), p))
        if r["best_is_redesign"]:
            verdict = "best feasible set"
            text += " This is the source's redesign."
        else:
            verdict = ("feasible, not the best" if red["within_limit"]
                       else "redesign over the limit")
            text += (f" The source's redesign {red['label']} ({red['n_thick']} thick plates "
                     f"and {red['n_thin']} thin) is "
                     + ("within the limit but not the best" if red["within_limit"]
                        else "over the limit")
                     + f": $\\Theta$ = {red['theta_rad']:.3g} rad, margin "
                     f"{_pct(red['margin'])}.")
    else:
        verdict = "no feasible set"
        text = (f"Under the configured model none of the {n_sets} sets in the inventory stays "
                f"within the {p.theta_max:g} rad limit; the source's redesign {red['label']} "
                f"gives $\\Theta$ = {red['theta_rad']:.3g} rad, a margin of "
                f"{_pct(red['margin'])}.")
    out.claim("answer", text + f" These margins rest on the drive moment $M_0$ = "
              f"{p.M0:.5g} N·m and the inertia $I_O$ = {p.I_O:.4g} kg·m², neither of them "
              "measured.", verdict=verdict,
              value=best["theta_rad"] if best else red["theta_rad"], unit="rad",
              evidence=["table:configurations", "figure:design_chart"])

    # -- what does not depend on M0: the yield amplitude against the limit
    ty = st["thick_yield_theta_rad"] if chosen.n_thick else st["thin_yield_theta_rad"]
    ratio = p.theta_max / ty
    beyond = ratio > 1
    sig = chosen.stress_max / 1e6
    out.claim("yield", "What does not depend on $M_0$: a "
              + ("thick" if chosen.n_thick else "thin") + f" plate yields at $\\theta$ = "
              f"{ty:.2g} rad, so the {p.theta_max:g} rad limit is {ratio:.3g} times "
              + ("beyond" if beyond else "within") + f" yield ({chosen.label}: {sig:.4g} MPa "
              f"against an assumed {st['yield_MPa']:.3g} MPa). "
              + ("Plates that reach the limit amplitude yield; the target, not only the plate "
                 "count, has to change." if beyond else
                 "Plates that reach the limit amplitude stay below yield."),
              verdict="limit beyond yield" if beyond else "limit within yield", value=ratio,
              evidence=["table:plate_stress", "figure:plate_stress"])

    # -- statements about the source (only with its inputs)
    if src_red:
        out.claim("source_exactly", f"\"Exactly 0.09 rad\" is {red['theta_rad']:.3g} rad in the "
                  f"source's own code, {100 * abs(red['theta_rad'] / 0.09 - 1):.1f} % "
                  + ("below" if red["theta_rad"] < 0.09 else "above")
                  + " it, and the script as printed "
                  "does not run (it assigns `Theta` and uses `theta`).",
                  verdict=f"{100 * (red['theta_rad'] / 0.09 - 1):+.1f} %",
                  value=red["theta_rad"], unit="rad", evidence=["figure:fig4"], about="source")
        fos = st["chosen_thick_MPa"] / st["yield_MPa"]
        out.claim("source_no_damage", "\"Without causing damage to the spring\" is "
                  + ("not supported" if fos > 1 else "supported") + f": the thick plates of "
                  f"{red['label']} would carry {fos:.3g} times the assumed yield stress.",
                  verdict="not supported" if fos > 1 else "supported", value=fos,
                  evidence=["table:plate_stress"], about="source")
    decay = r["air_damping"]["source_code"]["decay_time_s"]
    days = decay / 86400
    out.claim("source_transient", "\"The particular solution dominates\" "
              + ("does not follow" if decay > 60 else "follows") + " from the source's own air "
              f"damping: the start-up transient decays with a time constant of {decay:.3g} s "
              f"({days:.3g} days), and the start-up peak reaches about $2\\Theta$.",
              verdict="does not follow" if decay > 60 else "follows", value=decay, unit="s",
              evidence=["table:air_damping"],
              about="inputs" if out.depends_changed(
                  out.printed["claim.transient_ignored"].get("depends_on")) else "source")

    # -- next: two measurements, the formula, and the worked example
    rows = we.rows
    one, af, two, tr = (rows.get("one_amplitude"), rows.get("amplitude_and_frequency"),
                        rows.get("two_amplitudes"), rows["truth"])
    a, b = we.measured, we.second
    ok = [r for r in (af, two) if r is not None]
    ok_two = bool(ok) and all(r["same_choice_as_truth"] for r in ok)
    parts = ["One amplitude cannot calibrate the model: $1/\\Theta = (k_T R^2 - "
             "I_O\\omega^2)/M_0$ has two unknowns, $M_0$ and $I_O$. Measure two things on the "
             f"existing bowl: either (1) the amplitude $\\Theta_a$ of the {a.label} set at the "
             "drive and its natural frequency $f_a$ (a tap or ring-down test with the magnet "
             "off), which give $I_O = k_a/(2\\pi f_a)^2$ and $M_0 = \\Theta_a\\,|k_a - I_O"
             "\\omega^2|$; or (2) the amplitudes of two plate sets on the same side of "
             "resonance" + (f", here {a.label} and {b.label}," if b else ",")
             + " which give $M_0 = s\\,(k_a - k_b)/(1/\\Theta_a - 1/\\Theta_b)$ and "
             "$I_O = (k_a - s M_0/\\Theta_a)/\\omega^2$ ($k = k_T R^2$; $s = +1$ below "
             "resonance, $-1$ above). Then rerun the search with these $M_0$ and $I_O$ and "
             "take the largest amplitude within the limit. Worked example, with the "
             f"{we.truth_label} as the truth:"]
    if one is not None:
        parts.append(f"the measured $\\Theta_a$ = {a.theta:.3g} rad calibrates $M_0$ to "
                     f"{one['M0_N_m']:.5g} N·m under the configured inertia, which picks "
                     f"{one['chosen_set']} (predicted {one['theta_predicted_rad']:.3g} rad, true "
                     f"{one['theta_true_rad']:.3g} rad, "
                     + ("within" if one["true_within_limit"] else "over") + " the limit);")
    if af is not None:
        parts.append(f"procedure (1) recovers $M_0$ = {af['M0_N_m']:.5g} N·m and $I_O$ = "
                     f"{af['I_O_kg_m2']:.4g} kg·m² and picks {af['chosen_set']};")
    if two is not None:
        parts.append(f"procedure (2) picks {two['chosen_set']};")
    tb = we.truth_best
    if tb is None:
        parts.append(f"the truth's choice is {tr['chosen_set']}.")
    else:
        tbs = set_summary(tb)
        parts.append(f"the truth's choice is {_set_text(tbs, p)}" + _above_text(
            tbs, set_summary(we.truth_best_below) if we.truth_best_below else None, p))
    gains = [f"{r['error_gain_M0']:.2g} % with ({i})" for i, r in ((1, af), (2, two))
             if r is not None]
    if gains:
        parts.append("A 1 % error in each measurement moves $M_0$ by up to "
                     + " and ".join(gains) + ": take the second set far from the first in "
                     "stiffness.")
    parts.append("Set the target from the plate stress, not only from the magnet gap.")
    out.claim("next", " ".join(parts),
              verdict="two measurements needed" if ok_two else "calibration ambiguous",
              value=(two or af or tr)["M0_N_m"], unit="N m",
              evidence=["table:calibration_example"])

    # -- discussion verdicts
    if best:
        out.claim("search", f"Of the {n_sets} plate sets, {n_feas} keep the steady amplitude "
                  f"within the limit; the largest feasible amplitude is **{best['label']}** "
                  f"($\\Theta$ = {best['theta_rad']:.4g} rad, margin {_pct(best['margin'])})"
                  + (", the source's redesign: under the configured model its choice is the "
                     "best in the inventory." if r["best_is_redesign"] else
                     f", not the source's redesign {red['label']}."),
                  verdict="redesign is best" if r["best_is_redesign"] else "redesign not best",
                  value=best["theta_rad"], unit="rad",
                  evidence=["table:configurations", "figure:design_chart"])
    else:
        out.claim("search", f"None of the {n_sets} plate sets keeps the steady amplitude within "
                  "the limit.", verdict="no feasible set", value=0.0,
                  evidence=["table:configurations"])
    mc = r["plausibility"]["mass_controlled_theta_rad"]
    n_ab, n_fa = r["n_above"], r["n_feasible_above"]
    if mc > p.theta_max:
        tail = (f"above the {p.theta_max:g} rad limit, so no set above resonance can be "
                "feasible.")
        verdict = "none feasible above resonance"
    else:
        tail = (f"below the {p.theta_max:g} rad limit, so a set soft enough to lie far "
                f"above resonance can be feasible; of the {n_ab} sets above resonance searched, "
                + (f"{n_fa} " + ("is" if n_fa == 1 else "are") + " (a start-up then passes "
                   "through resonance)." if n_fa else "none is."))
        verdict = f"{n_fa} of {n_ab} feasible above resonance"
    out.claim("above_resonance", "Above resonance $\\Theta > M_0/(I_O\\omega^2)$ = "
              f"{mc:.4g} rad (the mass-controlled limit), " + tail,
              verdict=verdict, value=mc, unit="rad", evidence=["figure:design_chart"])
    out.claim("damping", f"The largest amplitude change from air damping over the three "
              f"formulas is {dmax_air:.2g} at {chosen.label}: \"damping negligible\" "
              + ("holds" if dmax_air < 1e-6 else "does not hold") + " for every formula.",
              verdict="negligible" if dmax_air < 1e-6 else "not negligible", value=dmax_air,
              evidence=["table:air_damping", "table:damped_amplitudes"])
    su = r["startup"]
    pk = su["peaks"][-1]
    exceeds = pk["peak_rad"] > p.theta_max
    out.claim("startup", f"Started from rest, {su['set']} peaks at {pk['peak_rad']:.4g} rad with "
              f"an assumed $\\zeta$ = {pk['zeta']:.2g} (undamped bound $2\\Theta$ = "
              f"{su['bound_cos_rad']:.4g} rad): the gap limit is "
              + ("exceeded during start-up unless the drive ramps up (soft start)."
                 if exceeds else "kept during start-up."),
              verdict="exceeded at start-up" if exceeds else "kept at start-up",
              value=pk["peak_rad"], unit="rad", evidence=["figure:startup", "table:startup_peaks"])
    v = r["variants"]
    survives = [k for k in ("amplitude", "boundary", "inertia")
                if k in v and v[k]["redesign_is_best"]]
    out.claim("variants", "The source's ambiguities change the answer: the best set is "
              f"{v['amplitude']['best_set']} with the {v['amplitude']['variant']}, "
              f"{v['boundary']['best_set']} with {v['boundary']['variant']}"
              + (f" and {v['inertia']['best_set']} with the {v['inertia']['variant']}"
                 if "inertia" in v else "")
              + f"; the redesign {red['label']} stays the best in "
              + (f"{len(survives)} of these variants." if survives else "none of them."),
              verdict=f"redesign best in {len(survives)} of {3 if 'inertia' in v else 2}",
              value=len(survives), evidence=["table:variants"])
    # -- "1/3" (about the source, with its inputs)
    if not out.depends_changed(out.printed["claim.one_third.stiffness"].get("depends_on")):
        sk, sd = r["share_stiffness_one_plate"], r["share_displacement_one_plate"]
        s3 = r["share_displacement_of_three"]
        # the scorecard's status of the stiffness reading, by the frame's rule
        dev = 3 * sk - 1
        status = default_status(1 / 3, sk, dev)
        band = {"reproduced": "within the 0.5 % of a reproduction",
                "close": f"within the {100 * CLOSE_REL:g} % band of a close match"}.get(
            status, f"outside the {100 * CLOSE_REL:g} % band of a close match")
        out.claim("one_third", f"Read as stiffness, removing one thick plate supplies {sk:.3g} "
                  "of the change needed to reach the limit from the inferred original, "
                  f"{100 * abs(dev):.2f} % {'below' if sk < 1 / 3 else 'above'} 1/3 and so "
                  f"{band} (`{status}` on the scorecard); this reading comes closest to the "
                  "text's reasoning \"1/3 per plate, therefore three plates\". Read as "
                  f"displacement it is {sd:.3g}. Because $1/\\Theta$ is linear in the "
                  "plate count, the first plate's share of a three-plate change in $\\Theta$ is "
                  + (f"{s3:.3g}, below 1/3, " if math.isfinite(s3) else "below 1/3 ")
                  + "so the displacement reading cannot hold together with \"three plates "
                  "give exactly 0.09\".",
                  verdict=("stiffness reading " + status.replace("_", " ")
                           + (f", closest ({100 * dev:+.2f} %)" if status != "reproduced"
                              else "")),
                  value=sk, evidence=["table:derived_chain"], about="source")
    rb = r["robustness"]
    el = rb["elasticities"]
    worst = max(el, key=lambda k: abs(el[k]))
    # like with like: the error in each input that alone brings Theta to the limit
    etl = {k: v for k, v in rb["error_to_limit"].items() if math.isfinite(v)}
    tol_txt = (f"; the assumed ±{rb['tol_mm']:.2g} mm thickness tolerance moves $\\Theta$ "
               f"between {rb['theta_tol_low_rad']:.3g} and {rb['theta_tol_high_rad']:.3g} rad, "
               + ("beyond" if max(rb["theta_tol_high_rad"], rb["theta_tol_low_rad"])
                  > p.theta_max else "within") + " the limit.")
    if chosen.margin <= 0:
        text = (f"{rb['set']} is already over the limit ($\\Theta$ = {chosen.theta:.4g} rad); "
                f"its amplitude is most sensitive to the {worst} (elasticity {el[worst]:.3g})")
        verdict, value = "over the limit", 0.0
    elif etl:
        crit = min(etl, key=etl.get)
        e = etl[crit]
        text = (f"The amplitude of {rb['set']} is most sensitive to the {worst} (elasticity "
                f"{el[worst]:.3g}). $\\Theta$ must rise by {_pct(rb['theta_rise_to_limit'], 2)} "
                f"to reach the {p.theta_max:g} rad limit (margin {_pct(chosen.margin)} of the "
                f"limit): a {_pct(e, 2)} error in the {crit} alone uses up the margin"
                + (", the smallest such error of the inputs" if len(etl) > 1 else ""))
        verdict, value = f"{_pct(e, 2)} error in {crit.split()[-1]} uses up the margin", e
    else:
        text = (f"The amplitude of {rb['set']} is most sensitive to the {worst} (elasticity "
                f"{el[worst]:.3g}); no error up to 50 % in any single input brings it to the "
                "limit")
        verdict, value = "margin holds 50 %", None
    out.claim("robustness", text + tol_txt, verdict=verdict, value=value,
              evidence=["table:sensitivity", "figure:sensitivity"])
    out.claim("summary", f"Of {n_sets} plate sets, {n_feas} stay within the {p.theta_max:g} rad "
              "limit" + (f" and {best['label']} gives the largest amplitude" if best else "")
              + f"; but $M_0$ and $I_O$ are unmeasured, and a plate yields at {ty:.2g} rad: "
              "calibrate with two measurements and set the target from the plate stress.",
              verdict=best["label"] if best else "no feasible set",
              value=best["theta_rad"] if best else None, unit="rad",
              evidence=["table:configurations"])
