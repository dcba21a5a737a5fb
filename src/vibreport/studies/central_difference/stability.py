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
    """One row per long run, every cell finite: the growth rate ``ln(rho)/dt`` (1/s, negative
    for a decaying free part), the largest finite |x| and whether the run overflowed."""
    rows = []
    for lr in long_runs:
        absx = np.abs(lr.history.x)
        finite = absx[np.isfinite(absx)]
        rows.append({
            "dt_s": lr.dt, "t_end_s": float(lr.history.t[-1]), "spectral_radius": lr.rho,
            "stable": lr.stable, "log_growth_per_s": math.log(lr.rho) / lr.dt,
            "max_abs_x_finite_m": float(finite.max()) if finite.size else 0.0,
            "overflowed": bool(finite.size < absx.size),
            "exceeds_1m": bool(math.isfinite(lr.t_first_above_1m))})
    return pd.DataFrame(rows)


def growth_table(long_runs: list[LongRun]) -> pd.DataFrame:
    """The unstable long runs whose growth was measured: observed per-step growth against
    the spectral radius, e-folding time, and the first time |x| > 1 m (end of run if never:
    see ``exceeds_1m``)."""
    rows = [{"dt_s": lr.dt, "spectral_radius": lr.rho,
             "observed_growth_factor": lr.observed_growth,
             "e_folding_time_s": lr.dt / math.log(lr.rho),
             "exceeds_1m": bool(math.isfinite(lr.t_first_above_1m)),
             "t_first_above_1m_s": (lr.t_first_above_1m if math.isfinite(lr.t_first_above_1m)
                                    else float(lr.history.t[-1]))}
            for lr in long_runs if not lr.stable and math.isfinite(lr.observed_growth)]
    return pd.DataFrame(rows, columns=["dt_s", "spectral_radius", "observed_growth_factor",
                                       "e_folding_time_s", "exceeds_1m",
                                       "t_first_above_1m_s"])


def histories_table(long_runs: list[LongRun]) -> pd.DataFrame:
    """Long-run displacements up to the last finite step of each run."""
    frames = []
    for lr in long_runs:
        h = lr.history
        ok = np.all(np.isfinite(h.x), axis=1)
        k = int(np.argmin(ok)) if not ok.all() else len(ok)
        n = h.x.shape[1]
        frames.append(pd.DataFrame({"dt_s": lr.dt, "t_s": np.repeat(h.t[:k], n),
                                    "dof": np.tile(np.arange(1, n + 1), k),
                                    "x_m": h.x[:k].reshape(-1)}))
    return pd.concat(frames, ignore_index=True)


def rho_curve(sys_: System, dt_crit: float, runs, long_runs) -> pd.DataFrame:
    grid = np.linspace(0.02, 2.25, 224) * dt_crit
    extra = [run.dt for run in runs] + [lr.dt for lr in long_runs] + [dt_crit]
    dts = np.unique(np.concatenate([grid, extra]))
    return pd.DataFrame({"dt_s": dts, "dt_over_dt_crit": dts / dt_crit,
                         "spectral_radius": [spectral_radius(sys_, dt) for dt in dts]})

