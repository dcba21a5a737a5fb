"""Headline numbers: maxima over every case the page shows (not over a chosen subset).

The time-domain cases the page shows are the rows of ``time_domain`` (T1 ...), of
``td_overlay`` (at the force each criterion implies for the prescribed amplitude), of
``td_mh_check``, ``td_decision``, ``td_sweep`` and the periodic attractors of
``mh_attractors`` (a period-k orbit over its k periods). :func:`shown_runs` puts them in one frame with the
linearized predictions where a table has them; :func:`headlines` takes the maxima and
names the case where each occurs.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .time_domain import PERIODIC


def shown_runs(ctx: dict, X_overlay: float) -> pd.DataFrame:
    """Every periodic time-domain run the page shows, one row each, with its label."""
    td = ctx["td"]
    rows = []
    for r in td["time_domain"].itertuples():
        rows.append({"label": r.case, "table": "time_domain", "n": r.n, "X_1": r.X_1_m,
                     "X_pp": r.X_pp_m, "TR_1": r.TR_1, "TR_pk": r.TR_pk, "X_hb": r.X_hb_m,
                     "X_en": r.X_energy_m, "TR_hb": r.TR_hb, "TR_en": r.TR_energy,
                     "state": r.steady_state})
    for r in td["td_overlay"].itertuples():
        hb = r.criterion == "harmonic_balance"
        rows.append({"label": f"overlay n = {r.n:g}, r = {r.r:g} ({r.criterion} force)",
                     "table": "td_overlay", "n": r.n, "X_1": r.X_1_over_X * X_overlay,
                     "X_pp": r.X_pp_over_X * X_overlay, "TR_1": r.TR_1, "TR_pk": r.TR_pk,
                     "X_hb": X_overlay if hb else r.X_hb_single_m,
                     "X_en": math.nan if hb else X_overlay,
                     "TR_hb": r.TR_lin if hb else math.nan, "TR_en": math.nan if hb else r.TR_lin,
                     "state": r.steady_state})
    for r in td["td_mh_check"].itertuples():
        rows.append({"label": f"{r.case} (m = {r.m:g}, n = {r.n:g}, {r.w_rad_s:g} rad/s)",
                     "table": "td_mh_check", "n": r.n, "X_1": r.X_1_m,
                     "X_pp": r.X_pp_m, "TR_1": r.TR_1, "TR_pk": r.TR_pk, "X_hb": math.nan,
                     "X_en": math.nan, "TR_hb": math.nan, "TR_en": math.nan,
                     "state": r.steady_state})
    # the attractors the stability section names (a period-k orbit is periodic with kT)
    att = ctx.get("stab", {}).get("mh_attractors", pd.DataFrame())
    if len(att) and "TR_pk" in att.columns:
        for r in att.itertuples():
            rows.append({"label": f"the {r.attractor} attractor at {r.w_rad_s:g} rad/s "
                                  f"(m = {r.m:g}, n = {r.n:g})",
                         "table": "mh_attractors", "n": r.n, "X_1": r.X_1_m, "X_pp": r.X_pp_m,
                         "TR_1": r.TR_1, "TR_pk": r.TR_pk, "X_hb": math.nan, "X_en": math.nan,
                         "TR_hb": math.nan, "TR_en": math.nan,
                         "state": PERIODIC if str(r.attractor).startswith("period-") else "none"})
    for r in td["td_decision"].itertuples():
        rows.append({"label": f"m = {r.m:g}, n = {r.n:g}, {r.P_N:g} N at {r.w_rad_s:.4g} rad/s",
                     "table": "td_decision", "n": r.n, "X_1": r.X_1_m, "X_pp": r.X_pp_m,
                     "TR_1": r.TR_1, "TR_pk": r.TR_pk, "X_hb": r.X_hb_m, "X_en": math.nan,
                     "TR_hb": r.TR_hb, "TR_en": math.nan, "state": r.steady_state})
    for r in td["td_sweep"].itertuples():
        rows.append({"label": f"{r.direction}-sweep at {r.w_rad_s:g} rad/s", "table": "td_sweep",
                     "n": math.nan, "X_1": r.X_1_m, "X_pp": r.X_pp_m, "TR_1": r.TR_1,
                     "TR_pk": r.TR_pk, "X_hb": math.nan, "X_en": math.nan, "TR_hb": math.nan,
                     "TR_en": math.nan, "state": r.steady_state})
    df = pd.DataFrame(rows, columns=["label", "table", "n", "X_1", "X_pp", "TR_1", "TR_pk",
                                     "X_hb", "X_en", "TR_hb", "TR_en", "state"])
    return df[df.state == PERIODIC].reset_index(drop=True)


def _extreme(values: pd.Series, labels: pd.Series, tables: pd.Series, signed: bool = True) -> dict:
    """The entry of largest magnitude: value (signed), its label and table; nan if none."""
    v = values.to_numpy(float)
    ok = np.isfinite(v)
    if not ok.any():
        return {"value": math.nan, "abs": math.nan, "label": "", "table": "", "count": 0}
    i = int(np.nanargmax(np.where(ok, np.abs(v), -np.inf)))
    return {"value": float(v[i]) if signed else float(abs(v[i])), "abs": float(abs(v[i])),
            "label": str(labels.iloc[i]), "table": str(tables.iloc[i]), "count": int(ok.sum())}


def headlines(ctx: dict, X_overlay: float, n_min: float = 0.5) -> dict:
    """Maxima over every shown periodic run: errors of both criteria, TR_pk/TR_1, X_pp/X_1.

    The criterion errors are over the runs with ``n >= n_min`` (one harmonic is not enough
    below, reported apart as ``low_n``); the ratios over every run.
    """
    d = shown_runs(ctx, X_overlay)
    hi, lo = d[d.n >= n_min], d[d.n < n_min]
    out = {}
    for tag, part in (("", hi), ("low_n_", lo)):
        out[f"{tag}hb_X"] = _extreme(part.X_hb / part.X_1 - 1, part.label, part.table)
        out[f"{tag}hb_TR"] = _extreme(part.TR_hb / part.TR_1 - 1, part.label, part.table)
        out[f"{tag}en_X"] = _extreme(part.X_en / part.X_1 - 1, part.label, part.table)
        out[f"{tag}en_TR"] = _extreme(part.TR_en / part.TR_1 - 1, part.label, part.table)
    out["trpk_tr1"] = _extreme(d.TR_pk / d.TR_1, d.label, d.table)
    out["xpp_x1"] = _extreme(d.X_pp / d.X_1, d.label, d.table)
    out["trpk"] = _extreme(d.TR_pk, d.label, d.table)
    out["n_runs"] = len(d)
    out["tables"] = sorted(set(d.table))
    return out
