"""central_difference stability: the limit dt_crit two ways and long runs around it."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from vibreport.numerics import integrators as itg

from .inputs import System
from .model import STABLE_TOL, run_cd, spectral_radius


def dt_at_unit_rho(sys_: System, dt_crit: float) -> float:
    """The dt at which the central-difference spectral radius first exceeds 1 (bisection).

    Independent of the eigenvalues of ``M^-1 K``: it only uses the amplification
    matrix. ``nan`` if ``rho > 1`` already at ``dt_crit / 2`` or still ``<= 1`` at ``1.5 dt_crit``.
    """
    lo, hi = 0.5 * dt_crit, 1.5 * dt_crit

    def unstable(dt: float) -> bool:
        return spectral_radius(sys_, dt) > 1 + 1e-12

    if unstable(lo) or not unstable(hi):
        return math.nan
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if unstable(mid) else (mid, hi)
    return 0.5 * (lo + hi)


@dataclass(frozen=True)
class LongRun:
    """A long textbook central-difference run for the stability demonstration."""

    dt: float
    rho: float
    history: itg.TimeHistory
    #: per-step growth of the free part, last 10 % of the run against the 10 % before
    #: (nan once it has decayed to round-off)
    observed_growth: float
    max_abs_x: float  #: m
    t_first_above_1m: float  #: s, nan if never

    @property
    def stable(self) -> bool:
        return self.rho <= 1 + STABLE_TOL


def long_run(sys_: System, dt: float, t_end: float) -> LongRun:
    """Run to ``t_end`` and measure the growth of ``x - x_p`` (``x_p``: discrete steady state).

    ``x_p,k = Im(X_cd exp(i omega t_k))`` solves the recurrence exactly, stable or
    not, so ``x - x_p`` is a free solution whose growth per step tends to ``rho``.
    """
    n = itg.n_steps_for(dt, t_end)
    h = run_cd(sys_, dt, n, "current")
    X = itg.central_difference_harmonic_amplitude(sys_.M, sys_.C, sys_.K, sys_.F0,
                                                  sys_.omega, dt)
    xp = np.imag(np.exp(1j * sys_.omega * h.t)[:, None] * X[None, :])
    with np.errstate(over="ignore", invalid="ignore"):
        e = np.linalg.norm(h.x - xp, axis=1)
        absx = np.max(np.abs(h.x), axis=1)
    blown = np.nonzero(~(e <= 1e200))[0]
    e = e[: blown[0]] if blown.size else e  # the finite part of a blown-up run
    growth = math.nan
    if len(e) >= 4:
        m = len(e) // 10 if len(e) >= 20 else len(e) // 2
        late, before = np.max(e[-m:]), np.max(e[-2 * m:-m])
        # a free part that has decayed to round-off has no measurable growth rate
        if before > 0 and late > 1e-9 * max(float(np.max(np.abs(xp))), 1e-300):
            growth = float((late / before) ** (1.0 / m))
    above = np.nonzero(absx > 1.0)[0]
    finite = absx[np.isfinite(absx)]
    max_abs = float(np.max(absx)) if len(finite) == len(absx) else math.inf
    return LongRun(dt, spectral_radius(sys_, dt), h, growth, max_abs,
                   float(h.t[above[0]]) if above.size else math.nan)


# =========================================================================== tables


def stability_table(runs, long_runs, dt_crit) -> pd.DataFrame:
    rows = [{"case": run.case_id, "dt_s": run.dt, "dt_over_dt_crit": run.dt / dt_crit,
             "growth_factor": run.rho, "stable": run.stable} for run in runs]
    rows += [{"case": f"stability_dt_{lr.dt:g}", "dt_s": lr.dt, "dt_over_dt_crit": lr.dt / dt_crit,
              "growth_factor": lr.rho, "stable": lr.stable} for lr in long_runs]
    return pd.DataFrame(rows)


def long_run_table(long_runs: list[LongRun]) -> pd.DataFrame:
    return pd.DataFrame([{
        "dt_s": lr.dt, "t_end_s": float(lr.history.t[-1]), "spectral_radius": lr.rho,
        "stable": lr.stable,
        "e_folding_time_s": lr.dt / math.log(lr.rho) if lr.rho > 1 + STABLE_TOL else math.nan,
        "observed_growth_factor": lr.observed_growth, "max_abs_x_m": lr.max_abs_x,
        "t_first_above_1m_s": lr.t_first_above_1m} for lr in long_runs])


def histories_table(long_runs: list[LongRun]) -> pd.DataFrame:
    frames = []
    for lr in long_runs:
        h = lr.history
        n = h.x.shape[1]
        frames.append(pd.DataFrame({"dt_s": lr.dt, "t_s": np.repeat(h.t, n),
                                    "dof": np.tile(np.arange(1, n + 1), len(h.t)),
                                    "x_m": h.x.reshape(-1)}))
    return pd.concat(frames, ignore_index=True)


def rho_curve(sys_: System, dt_crit: float, runs, long_runs) -> pd.DataFrame:
    grid = np.linspace(0.02, 2.25, 224) * dt_crit
    extra = [run.dt for run in runs] + [lr.dt for lr in long_runs] + [dt_crit]
    dts = np.unique(np.concatenate([grid, extra]))
    return pd.DataFrame({"dt_s": dts, "dt_over_dt_crit": dts / dt_crit,
                         "spectral_radius": [spectral_radius(sys_, dt) for dt in dts]})

