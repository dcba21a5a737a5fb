"""The design conclusion under prescribed force (harmonic balance), numbers for the claims."""

from __future__ import annotations

import math

import pandas as pd

from .forced import SOURCE_W_N0, W_ISOLATION_SOURCE, crossing, peak_tr
from .inputs import Inputs


def w_isolation(inp: Inputs) -> float:
    """Where isolation is judged under force: 600 rad/s for the source's vehicle, scaled by w_n0.

    600 rad/s = 8.6 w_n0 lies well above sqrt(2) w_n0 of every candidate.
    """
    return W_ISOLATION_SOURCE * inp.w_n0 / SOURCE_W_N0


def decision_points(inp: Inputs) -> list[tuple[float, float, float, float]]:
    """``(m, n, P, w)`` of the time-domain runs behind the force verdict: the design and the
    linear suspension with the source damper at :func:`w_isolation`, at every force of
    the design comparison."""
    from .inputs import Damper

    f = inp.forced_response
    Ps = sorted({P for c in f.cases if c.damper is Damper.SOURCE for P in c.P}
                or {P for c in f.cases for P in c.P})
    des = (inp.spring.design_power, inp.damper.design_power)
    w = w_isolation(inp)
    return [(m, n, P, w) for P in Ps for m, n in dict.fromkeys((des, (1.0, 1.0)))]


def decide(inp: Inputs, design: pd.DataFrame, td: pd.DataFrame, trust: pd.DataFrame) -> dict:
    """Rank the candidates by TR_1 at :func:`w_isolation` for each force; evidence numbers."""
    lin = (1.0, 1.0)
    des = (inp.spring.design_power, inp.damper.design_power)
    w_iso = w_isolation(inp)
    per_P = []
    for P, g in (design.groupby("P_N", sort=True) if len(design) else ()):
        at = g[g.w_rad_s == g.w_rad_s.iloc[(g.w_rad_s - w_iso).abs().argmin()]].sort_values("TR_1")
        peak = g.groupby(["m", "n"]).TR_1.max()
        best = at.iloc[0]
        row = {"P_N": float(P), "best_m": float(best.m), "best_n": float(best.n),
               "best_TR_1": float(best.TR_1),
               "ranking": [(float(r.m), float(r.n), float(r.TR_1)) for r in at.itertuples()],
               "peak_best": float(peak[(best.m, best.n)])}
        for tag, (m, n) in (("linear", lin), ("design", des)):
            sel = at[(at.m == m) & (at.n == n)]
            row[f"{tag}_TR_1"] = float(sel.TR_1.iloc[0]) if len(sel) else math.nan
            row[f"{tag}_peak"], row[f"{tag}_peak_w"] = peak_tr(inp, m, n, float(P))
        # the best candidate's true maximum over frequency (not over the table's frequencies)
        row["peak_best"], row["peak_best_w"] = peak_tr(inp, row["best_m"], row["best_n"], float(P))
        row["crossing_w"] = crossing(inp, des, lin, float(P))
        per_P.append(row)
    # time-domain evidence: the runs of the design and the linear suspension with the source
    # damper at the isolation frequency (within 5 %)
    near = (td.w_rad_s - w_iso).abs() <= 0.05 * w_iso
    des_or_lin = ((td.m == des[0]) & (td.n == des[1])) | ((td.m == 1.0) & (td.n == 1.0))
    ev = td[(td.damper == "source") & near & des_or_lin]
    evidence = [{"case": r.case, "m": r.m, "n": r.n, "P_N": r.P_N, "w_rad_s": r.w_rad_s,
                 "TR_1": r.TR_1, "TR_hb": r.TR_hb} for r in ev.itertuples()]
    light = td[td.damper == "illustrative"]
    light_iso = light[light.w_rad_s == light.w_rad_s.max()] if len(light) else light
    light_res = light.loc[light.TR_1.idxmax()] if len(light) else None
    n_ok = int((trust.verdict == "energy_ok").sum())
    return {"w_isolation_rad_s": w_iso, "design_m": des[0], "design_n": des[1],
            "per_P": per_P, "td_evidence": evidence,
            "light_isolation": ({"case": light_iso.case.iloc[0], "w_rad_s": float(
                light_iso.w_rad_s.iloc[0]), "TR_1": float(light_iso.TR_1.iloc[0])}
                if len(light_iso) else None),
            "light_resonance": ({"case": light_res.case, "w_rad_s": float(light_res.w_rad_s),
                                 "TR_1": float(light_res.TR_1), "TR_pk": float(light_res.TR_pk)}
                                if light_res is not None else None),
            "design_worse_everywhere": bool(per_P) and all(
                r["design_TR_1"] > r["linear_TR_1"] for r in per_P),
            "trust_energy_ok": n_ok, "trust_total": len(trust),
            "trust_low_n": int((trust.verdict == "low_n").sum()),
            "trust_jump": int((trust.verdict == "jump").sum())}
