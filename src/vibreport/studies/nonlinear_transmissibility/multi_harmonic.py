"""Multi-harmonic balance paths (AFT + pseudo-arclength continuation) for the config's cases."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from vibreport.numerics import harmonic_balance as hb
from vibreport.numerics import power_law as pl

from .frame import progress
from .inputs import Inputs
from .transmissibility import system


def _start(s, P, w):
    r = pl.forced_roots(s, P, [w], "harmonic_balance")
    X = float(r.X[0])
    S = s.k_eq(X, "harmonic_balance") * X - s.M * w * w * X
    D = s.c_eq(X, w) * w * X
    return X, hb.first_harmonic_start(X, math.atan2(float(D), float(S)))


def _trim(p: hb.HBPath, w0: float) -> hb.HBPath:
    """The path from its first point at or above ``w0`` (a quasi-static start's lead-in cut)."""
    above = np.nonzero(p.w >= w0)[0]
    i = int(above[0]) if len(above) else len(p.w) - 1
    return hb.HBPath(p.w[i:], p.q[i:], p.stable[i:], p.det_sign[i:], p.steps, p.complete)


def quasi_static_omega(s, P: float, H: int) -> float:
    """A frequency well below every resonance the ``H`` odd harmonics can reach.

    The static amplitude ``X_s = (P/k_m)^(1/m)`` sets the exact backbone frequency
    ``w_b(X_s)``; a fifth of ``w_b/(2H - 1)`` lies below the highest superharmonic
    resonance, where Newton from the static solution converges.
    """
    Xs = (P / s.k_m) ** (1.0 / s.m)
    wb = float(pl.backbone(s, np.array([Xs]), "exact")[0])
    return 0.2 * wb / (2 * H - 1)


def path_from(prob, s, P: float, q_prev, w0: float, w1: float, X0: float, mh) -> hb.HBPath | None:
    """The continuation from ``w0`` to ``w1``, started where a solution exists.

    Newton at ``w0`` from the previous harmonic count's start (``q_prev``); if that fails
    (a superharmonic resonance near ``w0`` has several solutions), the path is started
    at the quasi-static frequency (:func:`quasi_static_omega`) and continued up through
    ``w0``, and the lead-in below ``w0`` is cut. ``None`` if neither finds a solution.
    """
    _, ok = hb.newton_fixed(prob, q_prev, w0)
    if ok:
        return hb.continue_path(prob, q_prev, w0, w1, q_scale=X0, ds=mh.step,
                                max_steps=mh.max_steps)
    ws = min(quasi_static_omega(s, P, prob.H), 0.5 * w0)
    X, q = _start(s, P, ws)
    try:
        p = hb.continue_path(prob, q, ws, w1, q_scale=max(X, X0), ds=mh.step,
                             max_steps=mh.max_steps)
    except RuntimeError:
        return None
    if p.w.max() < w0:
        return None
    return _trim(p, w0)


def locate(prob, p: hb.HBPath, f: dict) -> tuple[float, float, str]:
    """A fold of path ``p`` near its point ``f["index"]``: ``(w, X_1, method)``.

    The extended system ``R = 0, (dR/dq) phi = 0`` by Newton from the path point (to
    1e-11); accepted if it lands between the path's neighbours of the turning point (the
    fold the path passed, not another one). Otherwise the fold is located by bisection
    on the sign of the tangent's frequency component between the neighbours
    (:func:`bisect_fold`).
    """
    from vibreport.numerics import fold_continuation as fc

    i = f["index"]
    span = abs(p.w[i + 1] - p.w[i - 1]) + abs(p.w[i] - p.w[i - 1])
    fp = fc.locate_fold(prob, p.q[i], float(p.w[i]))  # analytic bordered Jacobian (fast)
    if fp.converged and abs(fp.w - p.w[i]) <= span:
        return float(fp.w), fp.X_1, "extended system"
    q, wf, ok = hb.locate_fold(prob, p.q[i], p.w[i])
    if ok and abs(wf - p.w[i]) <= span:
        return float(wf), float(np.hypot(q[0], q[1])), "extended system"
    w, X1 = bisect_fold(prob, p, i)
    return w, X1, "tangent bisection"


def bisect_fold(prob, p: hb.HBPath, i: int, iters: int = 60) -> tuple[float, float]:
    """The turning point of ``w`` along the path between points ``i-1`` and ``i+1``.

    The path is re-solved on the secant chord between the two points (a corrector
    orthogonal to it), and the arclength position where ``dw/ds`` changes sign is
    bisected. Falls back to the path point if a corrector fails.
    """
    qa, qb = p.q[i - 1], p.q[i + 1]
    wa, wb = p.w[i - 1], p.w[i + 1]
    qs = max(np.linalg.norm(qa), 1e-300)
    # parameterize the chord: y(s) = ya + s (yb - ya); the path crosses at each s
    ya, yb = np.r_[qa / qs, wa / p.w[i]], np.r_[qb / qs, wb / p.w[i]]
    d = yb - ya
    d /= np.linalg.norm(d)
    cache = hb._Cache(prob)

    def point(sv):
        y = ya + sv * (yb - ya)
        for _ in range(30):
            R, Jq, Jw = cache.residual(y[:-1] * qs, y[-1] * p.w[i])
            A = np.vstack([np.c_[Jq * qs, Jw * p.w[i]] / prob.P, d])
            F = np.r_[R / prob.P, d @ (y - (ya + sv * (yb - ya)))]
            dy = np.linalg.solve(A, -F)
            y = y + dy
            if np.linalg.norm(dy) < 1e-13:
                break
        return y

    def slope(sv, h=1e-6):
        return point(min(sv + h, 1.0))[-1] - point(max(sv - h, 0.0))[-1]

    a, b = 0.0, 1.0
    try:
        sa = slope(a)
        for _ in range(iters):
            c = 0.5 * (a + b)
            sc = slope(c)
            if np.sign(sc) == np.sign(sa):
                a, sa = c, sc
            else:
                b = c
            if b - a < 1e-12:
                break
        y = point(0.5 * (a + b))
        return float(y[-1] * p.w[i]), float(np.hypot(y[0] * qs, y[1] * qs))
    except np.linalg.LinAlgError:
        return float(p.w[i]), float(p.amplitude(1)[i])


def paths(inp: Inputs) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """``multi_harmonic.csv`` (the paths), ``mh_folds.csv`` and the problems/paths by key."""
    mh = inp.multi_harmonic
    rows, fold_rows, solved = [], [], {}
    for case in mh.cases:
        s = system(inp, case.m, case.n, case.damper)
        w0, w1 = case.omega
        X0, q_prev = _start(s, case.P, w0)
        for H in progress(mh.n_harmonics, f"multi-harmonic paths, m = {case.m:g}, "
                          f"n = {case.n:g}", total=len(mh.n_harmonics)):
            prob = hb.power_law_problem(s.M, s.k_m, s.m, s.c_n, s.n, case.P, H, mh.aft_samples,
                                        reg_rel=inp.time_domain.regularization_rel)
            p = path_from(prob, s, case.P, q_prev, w0, w1, X0, mh)
            if p is None:
                continue
            q_prev = p.q[0]
            solved[(case.m, case.n, str(case.damper), case.P, H)] = (prob, p)
            X3 = p.amplitude(3) if H > 1 else np.zeros(len(p.w))
            rows.append(pd.DataFrame({
                "n_harmonics": H, "m": case.m, "n": case.n, "damper": str(case.damper),
                "P_N": case.P, "w_rad_s": p.w, "X_pp_m": p.peak_to_peak(), "X_1_m": p.amplitude(1),
                "stable": p.stable, "X_3_m": X3, "complete": p.complete}))
            for f in p.folds():
                fw, fx, how = locate(prob, p, f)
                fold_rows.append({"n_harmonics": H, "m": case.m, "n": case.n,
                                  "damper": str(case.damper), "P_N": case.P, "w_rad_s": fw,
                                  "X_1_m": fx, "method": how})
    folds = pd.DataFrame(fold_rows, columns=["n_harmonics", "m", "n", "damper", "P_N", "w_rad_s",
                                             "X_1_m", "method"])
    cols = ["n_harmonics", "m", "n", "damper", "P_N", "w_rad_s", "X_pp_m", "X_1_m", "stable",
            "X_3_m", "complete"]
    table = pd.concat(rows, ignore_index=True) if rows else pd.DataFrame(columns=cols)
    return table, folds, solved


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
                         "converged": ok,
                         # the time domain's orbit lies on the continued path (a coexisting
                         # orbit of another branch is not comparable with it)
                         "on_path": bool(near[j] < 0.1)})
    return pd.DataFrame(rows)
