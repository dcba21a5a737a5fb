"""The design conclusion for the source's vehicle under prescribed force (harmonic balance)."""

from __future__ import annotations

import pandas as pd

from .inputs import Inputs

#: frequency (rad/s) at which isolation is judged: well above sqrt(2) w_n0 of every candidate
W_ISOLATION = 600.0


def decide(inp: Inputs, design: pd.DataFrame, td: pd.DataFrame, trust: pd.DataFrame) -> dict:
    """Rank the candidates by TR_1 at ``W_ISOLATION`` for each source force; evidence numbers."""
    lin = (1.0, 1.0)
    des = (inp.spring.design_power, inp.damper.design_power)
    per_P = []
    for P, g in design.groupby("P_N", sort=True):
        at = g[g.w_rad_s == W_ISOLATION].sort_values("TR_1")
        peak = g.groupby(["m", "n"]).TR_1.max()
        best = at.iloc[0]
        row = {"P_N": float(P), "best_m": float(best.m), "best_n": float(best.n),
               "best_TR_1": float(best.TR_1),
               "ranking": [(float(r.m), float(r.n), float(r.TR_1)) for r in at.itertuples()],
               "peak_best": float(peak[(best.m, best.n)])}
        for tag, (m, n) in (("linear", lin), ("design", des)):
            sel = at[(at.m == m) & (at.n == n)]
            row[f"{tag}_TR_1"] = float(sel.TR_1.iloc[0]) if len(sel) else float("nan")
            row[f"{tag}_peak"] = float(peak.get((m, n), float("nan")))
        per_P.append(row)
    # time-domain evidence: the source damper cases at the isolation frequency
    ev = td[(td.damper == "source") & (td.w_rad_s >= W_ISOLATION / 2)]
    evidence = [{"case": r.case, "m": r.m, "n": r.n, "P_N": r.P_N, "TR_1": r.TR_1,
                 "TR_hb": r.TR_hb} for r in ev.itertuples()]
    light = td[td.damper == "illustrative"]
    light_iso = light[light.w_rad_s == light.w_rad_s.max()]
    light_res = light.loc[light.TR_1.idxmax()] if len(light) else None
    n_ok = int((trust.verdict == "energy_ok").sum())
    return {"w_isolation_rad_s": W_ISOLATION, "design_m": des[0], "design_n": des[1],
            "per_P": per_P, "td_evidence": evidence,
            "light_isolation": ({"case": light_iso.case.iloc[0], "w_rad_s": float(
                light_iso.w_rad_s.iloc[0]), "TR_1": float(light_iso.TR_1.iloc[0])}
                if len(light_iso) else None),
            "light_resonance": ({"case": light_res.case, "w_rad_s": float(light_res.w_rad_s),
                                 "TR_1": float(light_res.TR_1), "TR_pk": float(light_res.TR_pk)}
                                if light_res is not None else None),
            "design_worse_everywhere": all(r["design_TR_1"] > r["linear_TR_1"] for r in per_P),
            "trust_energy_ok": n_ok, "trust_total": len(trust),
            "trust_low_n": int((trust.verdict == "low_n").sum()),
            "trust_jump": int((trust.verdict == "jump").sum())}
