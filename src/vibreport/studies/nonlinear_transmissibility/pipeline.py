"""Order of work of the study: compute, tables, source comparison, checks, figures, results."""

from __future__ import annotations

import numpy as np
import pandas as pd

from . import (checks, claims, figures, forced, multi_harmonic, ride, source, stability,
               time_domain, transmissibility)
from .headlines import headlines
from .decision import decide
from .inputs import Inputs


SHOW_STAB = {"mh_bifurcations": 30, "mh_attractors": 10}


def multi_harmonic_lane(inp: Inputs) -> tuple:
    """The multi-harmonic continuation paths, their stability and the fold continuation.

    One task (:meth:`vibreport.study.StudyOutput.background`): with a free CPU a worker
    process runs it while the job computes the first-harmonic analyses and the time
    domain. The stability and the cusp come back as :func:`.ride.attempt` pairs.
    """
    mh, mh_folds, solved = multi_harmonic.paths(inp)
    # Hill on the largest harmonic count (the discrete monodromy labels the others); the
    # 1/3-subharmonic search at 2.4 and 3 w_n0, the AFT convergence at 128, 256, 2048 samples
    stab = ride.attempt(lambda: stability.stability_tables(
        inp, solved, hill_for=(max(inp.multi_harmonic.n_harmonics),), refine_steps=4,
        sub_factors=(0.8, 1.0), aft_samples=(128, inp.multi_harmonic.aft_samples, 2048),
        branch_probe=(0.05,)))
    cusp = ride.attempt(lambda: {"mh_cusp": ride.cusp_table(inp, solved)})
    return mh, mh_folds, solved, stab, cusp


def road_lane(inp: Inputs) -> tuple:
    """The road-input (base excitation) tables, as a :func:`.ride.attempt` pair (a task)."""
    return ride.attempt(lambda: ride.tables(inp))


def _with_attractors(mhc: pd.DataFrame, att: pd.DataFrame) -> pd.DataFrame:
    """``td_mh_check`` with the attractor the stability section names at the same point: a
    run that is not T-periodic there may be period-4 (the same state, two tables)."""
    if not len(mhc) or not len(att) or "attractor" not in att.columns:
        return mhc
    key = ["m", "n", "damper", "P_N", "w_rad_s"]
    a = att.sort_values("n_harmonics").drop_duplicates(key, keep="last")[[*key, "attractor"]]
    return mhc.merge(a, on=key, how="left")


def execute(inp: Inputs, out) -> None:
    # ---- compute: the multi-harmonic lane and the road input start in a worker (if any)
    mh_task = out.background(multi_harmonic_lane, inp)
    road_task = out.background(road_lane, inp)
    tr = transmissibility.table(inp)
    tr_sum = transmissibility.summaries(inp)
    wn = transmissibility.fig39_table(inp)
    bb = transmissibility.backbone_accuracy()
    fr, folds = forced.roots_table(inp)
    plan = time_domain.plan(inp, time_domain.sweep_hb_folds(inp, folds))
    td = time_domain.tables(plan, time_domain.simulate_all(inp, plan,
                                                           shards=getattr(out, "shards", None)),
                            rtol=inp.time_domain.rtol)
    design = forced.design_comparison(inp)
    trust = forced.trust_map(inp)
    dec = decide(inp, design, td["time_domain"], trust)
    ctx = {"inp": inp, "tr_sum": tr_sum, "td": td, "folds": folds, "design": design,
           "trust": trust, "fr": fr, "plan": plan, "decision": dec,
           "tables": {"transmissibility": tr, "natural_frequency": wn, "backbone_accuracy": bb}}
    # the figures that need no multi-harmonic result are saved while that lane runs
    figures.draw_early(out, inp, ctx)
    road = road_task.result()
    mh, mh_folds, solved, stab_try, cusp_try = mh_task.result()
    mh_td = multi_harmonic.at_points(solved, pd.concat([td["time_domain"], td["td_mh_check"]],
                                                       ignore_index=True))
    stab = ride.guarded("stability of the multi-harmonic paths", None, ride.EMPTY_STAB, out,
                        attempted=stab_try)
    base = ride.guarded("road input", None, ride.EMPTY_BASE, out, attempted=road)
    cusp = ride.guarded("fold continuation to the cusp", None, {"mh_cusp": pd.DataFrame()}, out,
                        attempted=cusp_try)["mh_cusp"]
    td["td_mh_check"] = _with_attractors(td["td_mh_check"], stab["mh_attractors"])
    ms = stab["mh_stability"]
    if len(ms) and len(ms) == len(mh) and np.allclose(ms.w_rad_s.to_numpy(), mh.w_rad_s.to_numpy()):
        # the Floquet label replaces the det(dR/dq) sign (which sees folds only)
        mh = mh.assign(stable_det=mh.stable, stable=ms.stable.to_numpy(),
                       mu_max=ms.mu_max.to_numpy())

    # ---- tables (contract names first)
    out.table("transmissibility", tr, caption=(
        "Prescribed-amplitude transmissibility (source 3.14-3.16) of every curve of Figs. "
        "3.10-3.14, both spring criteria; r = w/w_n(X) of that criterion, phase_rad = lag phi."),
        show=False)
    out.table("forced_response", fr, caption=(
        "Prescribed-force first-harmonic response: one row per root of G(X; w) = 0 "
        "(stable: G'(X) > 0), both criteria."), show=False)
    out.table("time_domain", td["time_domain"], caption=(
        "Time domain vs linearized amplitudes under prescribed P (spec 6.9): X_pp half the "
        "peak-to-peak, X_1 and TR_1 first harmonics, TR_pk peak transmitted force / P; "
        "err = X_linearized/X_1 - 1."), show=False)
    out.table("multi_harmonic", mh, caption=(
        "Multi-harmonic balance continuation paths (odd harmonics 1 ... 2 n_harmonics - 1, "
        "AFT); stable: Floquet (Hill's method or the discrete monodromy, mu_max the largest "
        "multiplier), stable_det the sign of det(dR/dq) it replaces."), show=False)
    out.table("tr_summary", tr_sum, caption="Regression values of Figs. 3.10-3.12 (spec F2-F4).",
              show=False)
    out.table("natural_frequency", wn, caption="w_n(X) per m: energy, harmonic balance, exact.",
              show=False)
    out.table("backbone_accuracy", bb, caption="Backbone factors and w/w_exact over m (spec P3).",
              show=False)
    out.table("folds", folds, caption="Fold (jump) frequencies of the first-harmonic response.",
              show=20)
    out.table("td_sweep", td["td_sweep"], caption="Time-domain up and down sweeps (spec 6.8).",
              show=False)
    out.table("td_unstable", td["td_unstable"], caption=(
        "Time-domain runs started on the middle (unstable) root."), show=10)
    out.table("td_overlay", td["td_overlay"], caption=(
        "Time domain at the force the linearization implies for X = 10 mm (spec 6.10)."), show=20)
    out.table("td_mh_check", td["td_mh_check"], caption=(
        "Time domain on the continuation paths below the primary resonance: X_2 (second "
        "harmonic) measures symmetry breaking, converged = False a response that is not "
        "T-periodic; attractor: what the stability section's run from the perturbed symmetric "
        "solution settles on at the same point (a period-k orbit is not T-periodic). A run "
        "that is not T-periodic reports its last forcing period after max_periods, so its "
        "X_pp, X_1, TR_1 and TR_pk differ from the attractor's over its k periods "
        "(mh_attractors)."), show=10)
    out.table("td_decision", td["td_decision"], caption=(
        "Time domain behind the force verdict: the design and the linear suspension with the "
        "source damper at the isolation frequency, every force of the design comparison."),
        show=10)
    out.table("mh_folds", mh_folds, caption="Folds of the multi-harmonic paths per harmonic count.",
              show=40)
    out.table("mh_vs_td", mh_td, caption=(
        "Multi-harmonic balance at the time-domain cases on its paths, per harmonic count."),
        show=False)
    out.table("design_comparison", design, caption=(
        "TR_1 (harmonic balance) of candidate (m, n) with the source damper under the source's "
        "forces."), show=False)
    out.table("trust_map", trust, caption=(
        "Where the energy linearization can be trusted: max over w of |X_E/X_HB - 1| where both "
        "criteria have a single root, illustrative damper; multivalued: a jump somewhere."), show=False)

    # a table without columns (an analysis that found nothing, or was not computed) is left out
    for name, df in stab.items():
        if name == "mh_bifurcations" and len(df) and "n_harmonics" in df.columns:
            # the converged (largest) harmonic count first: the rows shown are those
            df = df.sort_values("n_harmonics", ascending=False, kind="stable")
        if len(df.columns):
            out.table(name, df, caption=ride.STAB_CAPTIONS.get(name, name),
                      show=SHOW_STAB.get(name, False))
    if len(cusp.columns):
        out.table("mh_cusp", cusp, caption=(
            "Fold continuation in the force amplitude down to the cusp (where the two folds meet "
            "and the jumps vanish), and the damper coefficient above which the case's force gives "
            "no jump (exact power-law scaling P_cusp ~ c^(-b), b = 2m/(n(1+m) - 2m))."), show=10)
    for name, df in base.items():
        if len(df.columns):
            out.table(name, df, caption=ride.CAPTIONS.get(name, name),
                      show=name == "ride_ranking" and 20)

    # ---- source comparison, checks, figures
    ctx.update({"stab": stab, "base": base, "cusp": cusp, "mh": mh, "mh_td": mh_td,
                "mh_folds": mh_folds})
    ctx["headlines"] = headlines(ctx, inp.time_domain.prescribed_X_overlay.X)
    source.compare_all(out, inp, ctx)
    checks.run_checks(out, inp, ctx)
    claims.make_all(out, inp, ctx)
    figures.draw_late(out, inp, ctx)
    out.results.update(source.results(inp, ctx))
    out.results["decision"] = dec
    out.results["tr_summary"] = tr_sum[tr_sum.criterion == str(inp.linearization.spring)][
        ["figure", "criterion", "m", "n", "X_m", "TR_max", "r_peak", "TR_3"]].to_dict("records")
