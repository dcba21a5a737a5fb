"""Prescribed-force response (first harmonic, both criteria): roots, stability, folds, TR."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from vibreport.numerics import power_law as pl

from .frame import progress
from .inputs import Damper, Inputs
from .transmissibility import system


def _tr(sys, X, w, criterion):
    k = sys.k_eq(X, criterion)
    cw = sys.c_eq(X, w) * w
    return X * np.sqrt(k**2 + cw**2)


def roots_table(inp: Inputs) -> tuple[pd.DataFrame, pd.DataFrame]:
    """``forced_response.csv`` (one row per root) and ``folds.csv``."""
    f = inp.forced_response
    rows, fold_rows = [], []
    for case in progress(f.cases, "prescribed-force roots", total=len(f.cases)):
        s = system(inp, case.m, case.n, case.damper)
        for P in case.P:
            for crit in f.criteria:
                r = pl.forced_roots(s, P, f.omega, crit, decades=f.decades, samples=f.samples)
                rows.append(pd.DataFrame({
                    "criterion": str(crit), "damper": str(case.damper), "m": case.m, "n": case.n,
                    "P_N": P, "w_rad_s": r.w, "X_m": r.X, "stable": r.stable,
                    "TR": _tr(s, r.X, r.w, crit) / P, "n_roots": r.count[r.index]}))
                if np.any(r.count > 1):
                    for fo in pl.folds(s, P, f.omega, crit, roots=r, decades=f.decades,
                                       samples=f.samples):
                        fold_rows.append({"criterion": str(crit), "damper": str(case.damper),
                                          "m": case.m, "n": case.n, "P_N": P, "w_rad_s": fo["w"],
                                          "X_m": fo["X"], "X_jump_m": fo["X_jump"]})
    folds = pd.DataFrame(fold_rows, columns=["criterion", "damper", "m", "n", "P_N", "w_rad_s",
                                             "X_m", "X_jump_m"])
    return pd.concat(rows, ignore_index=True), folds


def single_root_tr(inp: Inputs, m, n, damper, P, w, criterion="harmonic_balance"):
    """(TR, X) of the single (or lowest) root at each ``w`` (for the P4 values)."""
    s = system(inp, m, n, damper)
    r = pl.forced_roots(s, P, np.atleast_1d(w), criterion, decades=inp.forced_response.decades,
                        samples=inp.forced_response.samples)
    first = np.r_[0, np.cumsum(r.count)[:-1]]
    X = r.X[first]
    return _tr(s, X, r.w[first], criterion) / P, X


#: w_n0 = sqrt(k_1/M) of the source's vehicle (1000 N at 1 mm, 206 kg), rad/s
SOURCE_W_N0 = math.sqrt(1000.0 / 1e-3 / 206.0)
#: the spec's P4 frequencies for the source's vehicle (rad/s); 600 rad/s judges isolation
P4_W = (10.0, 30.0, 70.0, 150.0, 300.0, 600.0, 1200.0)
W_ISOLATION_SOURCE = 600.0


def design_frequencies(inp: Inputs) -> tuple[float, ...]:
    """The P4 frequencies scaled with the linear natural frequency (the spec's for its vehicle)."""
    f = inp.w_n0 / SOURCE_W_N0
    return tuple(w * f for w in P4_W)


def design_comparison(inp: Inputs, w=None,
                      candidates=((1.0, 1.0), (3.0, 0.8), (3.0, 1.0), (1.0, 0.8), (2.0, 1.0),
                                  (1.0, 0.5))) -> pd.DataFrame:
    """``design_comparison.csv``: TR_1 (harmonic balance) of candidate (m, n), source damper.

    The forces: those of the source-damper cases (else of every case); the candidates
    include the config's design (m, n).
    """
    Ps = sorted({P for c in inp.forced_response.cases if c.damper is Damper.SOURCE for P in c.P}
                or {P for c in inp.forced_response.cases for P in c.P})
    des = (inp.spring.design_power, inp.damper.design_power)
    candidates = tuple(candidates) + (() if des in candidates else (des,))
    w = design_frequencies(inp) if w is None else w
    rows = []
    for m, n in candidates:
        for P in Ps:
            t, X = single_root_tr(inp, m, n, Damper.SOURCE, P, np.asarray(w))
            for wi, ti, xi in zip(w, t, X, strict=True):
                rows.append({"m": m, "n": n, "damper": "source", "P_N": P, "w_rad_s": wi,
                             "TR_1": ti, "X_m": xi})
    return pd.DataFrame(rows)


def peak_tr(inp: Inputs, m: float, n: float, P: float, damper=Damper.SOURCE,
            num: int = 240) -> tuple[float, float]:
    """``(TR_1 max, w at the max)`` of the lowest root over the forced-response window.

    A log grid of ``num`` frequencies, then a bounded refinement around the best one (the
    maximum of a smooth curve, not of a few frequencies).
    """
    from scipy import optimize

    f = inp.forced_response
    w = np.geomspace(f.omega[0], f.omega[-1], num)
    t, _ = single_root_tr(inp, m, n, damper, P, w)
    i = int(np.argmax(t))
    if i in (0, len(w) - 1):
        return float(t[i]), float(w[i])
    res = optimize.minimize_scalar(
        lambda lw: -float(single_root_tr(inp, m, n, damper, P, np.array([math.exp(lw)]))[0][0]),
        bounds=(math.log(w[i - 1]), math.log(w[i + 1])), method="bounded",
        options={"xatol": 1e-9})
    return float(-res.fun), float(math.exp(res.x))


def crossing(inp: Inputs, a: tuple[float, float], b: tuple[float, float], P: float,
             num: int = 400) -> float:
    """The lowest frequency above which candidate ``a`` transmits more than ``b`` (nan: never).

    TR_1 (harmonic balance, source damper) on a log grid of the forced-response window;
    the last sign change of ``TR_a - TR_b`` to positive is refined by ``brentq``.
    """
    from scipy import optimize

    f = inp.forced_response
    w = np.geomspace(f.omega[0], f.omega[-1], num)

    def diff(x):
        x = np.atleast_1d(x)
        return (single_root_tr(inp, *a, Damper.SOURCE, P, x)[0]
                - single_root_tr(inp, *b, Damper.SOURCE, P, x)[0])

    d = diff(w)
    if not d[-1] > 0:
        return math.nan
    neg = np.nonzero(d <= 0)[0]
    if not len(neg):
        return float(w[0])
    i = int(neg[-1])
    return float(optimize.brentq(lambda x: float(diff(x)[0]), w[i], w[i + 1], xtol=1e-10))


def trust_forces(inp: Inputs) -> tuple[float, ...]:
    """The forces of the trust map: every case's force and ten times the smallest."""
    Ps = {P for c in inp.forced_response.cases for P in c.P}
    return tuple(sorted(Ps | {10 * min(Ps)}))


def trust_map(inp: Inputs, ms=(0.5, 1.0, 1.5, 2.0, 2.5, 3.0), ns=(0.2, 0.5, 0.8, 1.0),
              Ps=None, damper=Damper.ILLUSTRATIVE) -> pd.DataFrame:
    """``trust_map.csv``: max over w of |X_E/X_HB - 1| where both have one root, and flags.

    Harmonic balance is the reference where the time domain confirms it (n >= 0.5,
    section 6.9); below n = 0.5 a single harmonic is itself off (flag ``low_n``). At m = 1
    the two criteria are the same by construction (kappa_E(1) = kappa_HB(1) = 1): flag
    ``identical``. ``multivalued`` (a jump somewhere) is reported for every cell.
    """
    Ps = trust_forces(inp) if Ps is None else Ps
    w = np.geomspace(inp.forced_response.omega[0], inp.forced_response.omega[-1], 300)
    rows = []
    cells = [(m, n) for m in ms for n in ns]
    for m, n in progress(cells, "trust map", total=len(cells)):
        s = system(inp, m, n, damper)
        for P in Ps:
            res = {}
            for crit in ("energy", "harmonic_balance"):
                r = pl.forced_roots(s, P, w, crit, decades=inp.forced_response.decades, samples=600)
                first = np.r_[0, np.cumsum(r.count)[:-1]]
                res[crit] = (r.X[first], r.count)
            # compare where both criteria have a single root (no branch ambiguity)
            single = (res["energy"][1] == 1) & (res["harmonic_balance"][1] == 1)
            # (no frequency with one root each: the lowest roots everywhere)
            pick = single if single.any() else np.ones(len(w), bool)
            ratio = res["energy"][0][pick] / res["harmonic_balance"][0][pick]
            err = float(np.max(np.abs(ratio - 1)))
            multi = bool((~single).any())
            verdict = ("identical" if m == 1.0 else "low_n" if n < 0.5 else
                       "jump" if multi else
                       "energy_ok" if err < 0.05 else "use_harmonic_balance")
            rows.append({"m": m, "n": n, "damper": str(damper), "P_N": P,
                         "max_rel_diff_energy_vs_hb": err, "multivalued": multi,
                         "verdict": verdict})
    return pd.DataFrame(rows)
