"""Multi-harmonic balance paths (AFT + pseudo-arclength continuation) for the config's cases."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from vibreport.numerics import harmonic_balance as hb
from vibreport.numerics import power_law as pl

from .inputs import Inputs
from .transmissibility import system


def _start(s, P, w):
    r = pl.forced_roots(s, P, [w], "harmonic_balance")
    X = float(r.X[0])
    S = s.k_eq(X, "harmonic_balance") * X - s.M * w * w * X
    D = s.c_eq(X, w) * w * X
    return X, hb.first_harmonic_start(X, math.atan2(float(D), float(S)))


def paths(inp: Inputs) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """``multi_harmonic.csv`` (the paths), ``mh_folds.csv`` and the problems/paths by key."""
    mh = inp.multi_harmonic
    rows, fold_rows, solved = [], [], {}
    for case in mh.cases:
        s = system(inp, case.m, case.n, case.damper)
        w0, w1 = case.omega
        X0, q_prev = _start(s, case.P, w0)
        for H in mh.n_harmonics:
            prob = hb.power_law_problem(s.M, s.k_m, s.m, s.c_n, s.n, case.P, H, mh.aft_samples,
                                        reg_rel=inp.time_domain.regularization_rel)
            p = hb.continue_path(prob, q_prev, w0, w1, q_scale=X0, ds=mh.step,
                                 max_steps=mh.max_steps)
            q_prev = p.q[0]
            solved[(case.m, case.n, str(case.damper), case.P, H)] = (prob, p)
            X3 = p.amplitude(3) if H > 1 else np.zeros(len(p.w))
            rows.append(pd.DataFrame({
                "n_harmonics": H, "m": case.m, "n": case.n, "damper": str(case.damper),
                "P_N": case.P, "w_rad_s": p.w, "X_pp_m": p.peak_to_peak(), "X_1_m": p.amplitude(1),
                "stable": p.stable, "X_3_m": X3, "complete": p.complete}))
            refine = H in (min(mh.n_harmonics), max(mh.n_harmonics))
            for f in p.folds():
                q, wf, ok = (hb.locate_fold(prob, p.q[f["index"]], p.w[f["index"]]) if refine
                             else (None, None, False))
                fold_rows.append({"n_harmonics": H, "m": case.m, "n": case.n,
                                  "damper": str(case.damper), "P_N": case.P,
                                  "w_rad_s": wf if ok else f["w"],
                                  "X_1_m": float(np.hypot(q[0], q[1])) if ok else f["X_1"],
                                  "method": "extended system" if ok else "quadratic fit"})
    folds = pd.DataFrame(fold_rows, columns=["n_harmonics", "m", "n", "damper", "P_N", "w_rad_s",
                                             "X_1_m", "method"])
    return pd.concat(rows, ignore_index=True), folds, solved


def at_points(solved: dict, td: pd.DataFrame) -> pd.DataFrame:
    """``mh_vs_td.csv``: every time-domain case on a continued path, solved at its w."""
    rows = []
    for (m, n, damper, P, H), (prob, p) in solved.items():
        sel = td[(td.m == m) & (td.n == n) & (td.damper == damper) & (td.P_N == P)
                 & (td.w_rad_s >= p.w.min()) & (td.w_rad_s <= p.w.max())]
        for _, c in sel.iterrows():
            X1p = p.amplitude(1)
            near = np.abs(p.w - c.w_rad_s) / c.w_rad_s + np.abs(np.log(X1p / c.X_1_m))
            j = int(np.argmin(near))
            q, ok = hb.newton_fixed(prob, p.q[j], float(c.w_rad_s))
            one = hb.HBPath(np.array([c.w_rad_s]), q[None, :], np.array([True]),
                            np.array([1.0]), 0, True)
            X1, Xpp = float(one.amplitude(1)[0]), float(one.peak_to_peak()[0])
            rows.append({"case": c.case, "n_harmonics": H, "m": m, "n": n, "damper": damper,
                         "P_N": P, "w_rad_s": c.w_rad_s, "X_1_m": X1, "X_pp_m": Xpp,
                         "X_1_td_m": c.X_1_m, "X_pp_td_m": c.X_pp_m,
                         "err_X_1": X1 / c.X_1_m - 1, "err_X_pp": Xpp / c.X_pp_m - 1,
                         "converged": ok})
    return pd.DataFrame(rows)
