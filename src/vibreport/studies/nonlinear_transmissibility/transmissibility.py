"""Prescribed-amplitude transmissibility (the source's formulation, 3.14-3.17), both criteria."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from scipy import optimize

from vibreport.numerics import power_law as pl

from .inputs import Criterion, Damper, Inputs

CRITERIA = (Criterion.ENERGY, Criterion.HARMONIC_BALANCE)


def system(inp: Inputs, m: float, n: float, damper: Damper | str = Damper.SOURCE):
    """The power-law system with the config's anchors."""
    return pl.PowerLawSystem(M=inp.mass, k_m=inp.k_m(m), m=m, c_n=inp.c_n(n, damper), n=n)


def at_r(sys, X: float, r, criterion: str) -> dict[str, np.ndarray]:
    """TR and phase at frequency ratios ``r = w/w_n(X)`` of that criterion."""
    w = np.asarray(r, float) * float(sys.w_n(X, criterion))
    return pl.prescribed_amplitude(sys, X, w, criterion)


def tr(sys, X: float, r: float, criterion: str) -> float:
    return float(at_r(sys, X, r, criterion)["TR"])


def peak(sys, X: float, criterion: str) -> tuple[float, float]:
    """``(TR_max, r at the peak)`` on ``0 < r < sqrt(2)`` (grid, then bounded refinement)."""
    r = np.geomspace(1e-3, math.sqrt(2), 4000)
    t = at_r(sys, X, r, criterion)["TR"]
    i = int(np.argmax(t))
    if i == 0:
        return float(t[0]), float(r[0])
    res = optimize.minimize_scalar(lambda s: -tr(sys, X, math.exp(s), criterion),
                                   bounds=(math.log(r[i - 1]), math.log(r[min(i + 1, len(r) - 1)])),
                                   method="bounded", options={"xatol": 1e-12})
    return float(-res.fun), float(math.exp(res.x))


def _rows(sys, X, w, r, criterion, damper, figure):
    out = pl.prescribed_amplitude(sys, X, w, criterion)
    return pd.DataFrame({
        "criterion": str(criterion), "damper": str(damper), "m": sys.m, "n": sys.n, "X_m": X,
        "w_rad_s": w, "r": r if r is not None else out["r"], "TR": out["TR"],
        "phase_rad": out["phase"], "figure": figure,
    })


def table(inp: Inputs) -> pd.DataFrame:
    """``transmissibility.csv``: every curve of Figs. 3.10-3.14 for both criteria."""
    sw = inp.sweeps
    frames = []
    for crit in CRITERIA:
        for X in sw.fig310_X:
            for m in sw.fig310_m:
                s = system(inp, m, sw.fig310_n)
                w = sw.r * float(s.w_n(X, crit))
                frames.append(_rows(s, X, w, sw.r, crit, Damper.SOURCE, "fig_3_10"))
        for X in sw.fig311_X:
            for n in sw.fig311_n:
                s = system(inp, sw.fig311_m, n)
                w = sw.r * float(s.w_n(X, crit))
                frames.append(_rows(s, X, w, sw.r, crit, Damper.SOURCE, "fig_3_11"))
        for X in sw.fig312_X:
            s = system(inp, sw.fig312.m, sw.fig312.n)
            w = sw.r * float(s.w_n(X, crit))
            frames.append(_rows(s, X, w, sw.r, crit, Damper.SOURCE, "fig_3_12"))
        for tag, r0 in (("fig_3_13", sw.fig313_r0), ("fig_3_14", sw.fig314_r0[sw.fig314_r0 > 0])):
            w = r0 * inp.w_n0
            lin = system(inp, sw.fig313_linear.m, sw.fig313_linear.n)
            frames.append(_rows(lin, sw.fig313_X[0], w, None, crit, Damper.SOURCE, tag))
            for X in sw.fig313_X:
                s = system(inp, sw.fig313_nonlinear.m, sw.fig313_nonlinear.n)
                frames.append(_rows(s, X, w, None, crit, Damper.SOURCE, tag))
    return pd.concat(frames, ignore_index=True)


def summary(inp: Inputs, m: float, n: float, X: float, criterion: str) -> dict[str, float]:
    """TR_max (and its r), TR at r = 1, 2, 3, 5, and zeta_eq at r = 1."""
    s = system(inp, m, n)
    tm, rp = peak(s, X, criterion)
    out = {"TR_max": tm, "r_peak": rp, "zeta_eq": float(s.zeta_eq(X, s.w_n(X, criterion), criterion))}
    for q in (1.0, 2.0, 3.0, 5.0, math.sqrt(2)):
        out[f"TR_{q:g}"] = tr(s, X, q, criterion)
    return out


def summaries(inp: Inputs) -> pd.DataFrame:
    """Regression values of F2-F4 (spec 5.1) for both criteria (``tr_summary.csv``)."""
    sw = inp.sweeps
    rows = []
    for crit in CRITERIA:
        for fig, pairs in (
            ("fig_3_10", [(m, sw.fig310_n, X) for X in sw.fig310_X for m in sw.fig310_m]),
            ("fig_3_11", [(sw.fig311_m, n, X) for X in sw.fig311_X for n in sw.fig311_n]),
            ("fig_3_12", [(sw.fig312.m, sw.fig312.n, X) for X in sw.fig312_X]),
        ):
            for m, n, X in pairs:
                rows.append({"figure": fig, "criterion": str(crit), "m": m, "n": n, "X_m": X,
                             **summary(inp, m, n, X, crit)})
    return pd.DataFrame(rows)


def common_axis(inp: Inputs, m: float, n: float, X: float, criterion: str) -> dict[str, float]:
    """F5 on the common axis r0 = w/w_n0: peak (TR, r0), r0 where TR = 1, w_n/w_n0."""
    s = system(inp, m, n)
    wn = float(s.w_n(X, criterion))
    tm, rp = peak(s, X, criterion)
    return {"TR_max": tm, "r0_peak": rp * wn / inp.w_n0, "r0_TR1": math.sqrt(2) * wn / inp.w_n0,
            "wn_ratio": wn / inp.w_n0}


def crossover(f, lo: float, hi: float, points: int = 50) -> float:
    """Root of ``f`` on a log-bracket ``[lo, hi]`` (nan if none): the first sign change on
    ``points`` log-spaced samples (18 per decade over the source's 1e-4 ... 5e-2 m), refined
    by Brent's method."""
    xs = np.geomspace(lo, hi, points)
    v = np.array([f(x) for x in xs])
    idx = np.nonzero(np.sign(v[:-1]) * np.sign(v[1:]) < 0)[0]
    if not len(idx):
        return math.nan
    i = idx[0]
    return float(optimize.brentq(f, xs[i], xs[i + 1], xtol=1e-14, rtol=1e-12))


def fig39_table(inp: Inputs) -> pd.DataFrame:
    """``natural_frequency.csv``: w_n(X) for every m, energy, harmonic balance and exact."""
    rows = []
    for m in inp.sweeps.fig39_m:
        s = system(inp, m, 1.0)
        for kind in ("energy", "harmonic_balance", "exact"):
            rows.append(pd.DataFrame({"m": m, "backbone": kind, "X_m": inp.sweeps.fig39_X,
                                      "w_n_rad_s": pl.backbone(s, inp.sweeps.fig39_X, kind)}))
    return pd.concat(rows, ignore_index=True)


def backbone_accuracy(ms=None) -> pd.DataFrame:
    """``backbone_accuracy.csv`` (P3): kappa factors and w/w_exact over m."""
    m = np.linspace(0.25, 5.0, 96) if ms is None else np.asarray(ms, float)
    kE, kH, kX = pl.kappa(m, "energy"), pl.kappa(m, "harmonic_balance"), pl.kappa_exact(m)
    return pd.DataFrame({"m": m, "kappa_energy": kE, "kappa_hb": kH, "kappa_exact": kX,
                         "wE_over_wexact": np.sqrt(kE / kX), "wHB_over_wexact": np.sqrt(kH / kX)})
