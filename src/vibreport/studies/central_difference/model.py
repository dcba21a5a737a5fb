"""central_difference model: the system's integrators, the case runs, the error measures.

Pure functions of the typed inputs (:mod:`.inputs`) that return arrays,
dataclasses and tables; they draw nothing. Everything works for any number of DOF.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from vibreport.numerics import integrators as itg
from vibreport.numerics import linear

from .inputs import Case, Checks, Inputs, Newmark, System

STABLE_TOL = 1e-9  # rho <= 1 + STABLE_TOL counts as stable
METHODS = ("source_convention", "central_difference", "newmark_average", "exact")
METHOD_LABELS = {
    "source_convention": "central difference, source convention (load at new time)",
    "central_difference": "central difference, textbook (load at current time)",
    "newmark_average": "Newmark average acceleration",
    "exact": "exact",
}


# --------------------------------------------------------------------------- the system


def exact(sys_: System) -> linear.HarmonicExact:
    """The exact solution (matrix exponential plus harmonic particular solution)."""
    return linear.harmonic_exact(sys_.M, sys_.C, sys_.K, sys_.F0, sys_.omega, sys_.x0, sys_.v0)


def run_cd(sys_: System, dt: float, n_steps: int, load_time: str) -> itg.TimeHistory:
    """Central difference, ``load_time`` ``"current"`` (textbook) or ``"new"`` (source)."""
    return itg.central_difference(sys_.M, sys_.C, sys_.K, sys_.load_samples(dt, n_steps),
                                  sys_.x0, sys_.v0, dt, n_steps, load_time=load_time)


def run_newmark(sys_: System, dt: float, n_steps: int, nm: Newmark) -> itg.TimeHistory:
    """Newmark-beta with the configured parameters."""
    return itg.newmark(sys_.M, sys_.C, sys_.K, sys_.load_samples(dt, n_steps), sys_.x0,
                       sys_.v0, dt, n_steps, gamma=nm.gamma, beta=nm.beta)


def spectral_radius(sys_: System, dt: float) -> float:
    """Spectral radius of the central-difference amplification matrix."""
    return itg.spectral_radius(itg.central_difference_amplification(sys_.M, sys_.C, sys_.K, dt))


@dataclass(frozen=True)
class Setup:
    """What every part of the run needs: the inputs, the exact solution and dt_crit."""

    sys: System
    exact: linear.HarmonicExact
    cases: tuple[Case, ...]
    chk: Checks
    nm: Newmark
    dt_crit: float  #: s

    @classmethod
    def of(cls, inp: Inputs) -> Setup:
        sys_ = inp.system
        return cls(sys_, exact(sys_), inp.cases, inp.checks, inp.newmark,
                   linear.critical_time_step(sys_.M, sys_.K))


@dataclass(frozen=True)
class Reference:
    """The exact solution on the fine grid of the case window."""

    t: np.ndarray  #: s
    x: np.ndarray  #: m

    @property
    def t_max(self) -> float:
        return float(self.t[-1])

    @property
    def peak(self) -> float:
        """Largest exact |x| over the window and all DOFs, m."""
        return float(np.max(np.abs(self.x)))


def system_table(s: Setup) -> tuple[pd.DataFrame, dict[str, Any]]:
    """Natural frequencies, dt_crit, state eigenvalues, exact steady state (table, results)."""
    sys_ = s.sys
    omega_n, _modes = linear.natural_frequencies(sys_.M, sys_.K)
    lam = linear.state_eigenvalues(sys_.M, sys_.C, sys_.K)
    X = s.exact.steady_amplitude
    results = {
        "n_dof": sys_.n, "omega_n_rad_s": omega_n, "f_n_Hz": omega_n / (2 * np.pi),
        "dt_crit_s": s.dt_crit, "state_eigenvalues_real": lam.real,
        "state_eigenvalues_imag": lam.imag, "steady_amplitude_m": np.abs(X),
        "steady_phase_deg": np.degrees(np.angle(X)),
        "load_phase_lead_deg": {c.id: math.degrees(sys_.omega * c.dt) for c in s.cases}}
    table = pd.DataFrame({
        "dof_or_mode": np.arange(1, sys_.n + 1), "omega_n_rad_s": omega_n,
        "f_n_Hz": omega_n / (2 * np.pi), "steady_amplitude_m": np.abs(X),
        "steady_phase_deg": np.degrees(np.angle(X))})
    return table, results


def damped_modes_table(lam: np.ndarray) -> pd.DataFrame:
    """The eigenvalues of the state matrix as damped modes: an oscillating pair gives the
    natural frequency |lambda|, damping ratio -Re/|lambda| and damped frequency Im; a real
    root (an overdamped mode) gives a time constant -1/Re (its |lambda| and -Re/|lambda| = 1
    are listed formally, its damped frequency is 0)."""
    rows = []
    for v in sorted(lam, key=lambda z: (abs(z.imag) == 0, -z.real)):
        if v.imag < 0:
            continue
        osc = v.imag > 0
        wn = abs(v)
        rows.append({"eigenvalue_real_1_s": v.real, "eigenvalue_imag_rad_s": v.imag,
                     "kind": "oscillating pair" if osc else "real (overdamped)",
                     "omega_n_rad_s": wn, "zeta": -v.real / wn if wn > 0 else 1.0,
                     "f_d_Hz": v.imag / (2 * np.pi),
                     "time_constant_s": -1.0 / v.real if v.real < 0 else 0.0})
    return pd.DataFrame(rows)


# --------------------------------------------------------------------------- case runs


@dataclass(frozen=True)
class CaseRun:
    """All methods for one configured case."""

    case_id: str
    dt: float
    source: itg.TimeHistory
    textbook: itg.TimeHistory
    newmark: itg.TimeHistory
    exact: np.ndarray  #: exact x at the grid points, m
    exact_v: np.ndarray  #: exact velocity at the grid points, m/s
    rho: float

    @property
    def t(self) -> np.ndarray:
        return self.textbook.t

    @property
    def stable(self) -> bool:
        return self.rho <= 1 + STABLE_TOL

    def x(self, method: str) -> np.ndarray:
        return {"source_convention": self.source.x, "central_difference": self.textbook.x,
                "newmark_average": self.newmark.x, "exact": self.exact}[method]


def run_case(sys_: System, ex: linear.HarmonicExact, case: Case, nm: Newmark) -> CaseRun:
    dt = float(case.dt)
    n = itg.n_steps_for(dt, case.t_end)
    src, tb = run_cd(sys_, dt, n, "new"), run_cd(sys_, dt, n, "current")
    state = ex.state(tb.t)
    return CaseRun(case.id, dt, src, tb, run_newmark(sys_, dt, n, nm),
                   state[:, : sys_.n], state[:, sys_.n:], spectral_radius(sys_, dt))


def max_error(x: np.ndarray, exact: np.ndarray) -> float:
    """Max over grid points and DOFs of |x - x_exact|, m (inf if the run overflowed)."""
    with np.errstate(invalid="ignore"):
        err = np.abs(x - exact)
    return float(np.max(err)) if np.all(np.isfinite(err)) else math.inf


def finite_max(values: np.ndarray) -> float:
    """Largest finite value (0 if none): for tables of runs that may overflow."""
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    return float(v.max()) if v.size else 0.0


def fitted_order(dts, errors) -> float:
    """Least-squares slope of log(error) against log(dt); nan if a run diverged."""
    errors = np.asarray(errors, float)
    if not (np.all(np.isfinite(errors)) and np.all(errors > 0)):
        return math.nan
    return float(np.polyfit(np.log(dts), np.log(errors), 1)[0])


def harmonic_fit(t: np.ndarray, x: np.ndarray, omega: float) -> np.ndarray:
    """Amplitude (m) per DOF of ``a sin(omega t) + b cos(omega t) + c`` fitted to ``x(t)``."""
    A = np.column_stack([np.sin(omega * t), np.cos(omega * t), np.ones_like(t)])
    coef, *_ = np.linalg.lstsq(A, x, rcond=None)
    return np.hypot(coef[0], coef[1])


def case_runs(s: Setup) -> tuple[list[CaseRun], Reference]:
    """All methods for every case, and the exact solution on the fine grid of their window."""
    runs = [run_case(s.sys, s.exact, c, s.nm) for c in s.cases]
    t_fine = np.linspace(0.0, max(run.t[-1] for run in runs), 1001)
    return runs, Reference(t_fine, s.exact.displacement(t_fine))


def response_table(runs: list[CaseRun]) -> pd.DataFrame:
    frames = []
    for run in runs:
        n_dof = run.exact.shape[1]
        for method in METHODS:
            x = run.x(method)
            frames.append(pd.DataFrame({
                "case": run.case_id, "method": method,
                "t_s": np.repeat(run.t, n_dof), "dof": np.tile(np.arange(1, n_dof + 1),
                                                               len(run.t)),
                "x_m": x.reshape(-1)}))
    return pd.concat(frames, ignore_index=True)


def exact_fine_table(ex: linear.HarmonicExact, t: np.ndarray) -> pd.DataFrame:
    state = ex.state(t)
    n = ex.n
    return pd.DataFrame({"t_s": np.repeat(t, n), "dof": np.tile(np.arange(1, n + 1), len(t)),
                         "x_m": state[:, :n].reshape(-1), "v_m_s": state[:, n:].reshape(-1)})


def energy_table(sys_: System, runs: list[CaseRun]) -> tuple[pd.DataFrame, dict]:
    frames, rel = [], {}
    for run in runs:
        for method, h in (("central_difference", run.textbook),
                          ("source_convention", run.source)):
            with np.errstate(over="ignore", invalid="ignore"):
                eb = itg.central_difference_energy(sys_.M, sys_.C, sys_.K, h)
                rel[(run.case_id, method)] = eb.relative_residual
            frames.append(pd.DataFrame({
                "case": run.case_id, "method": method, "t_s": eb.t,
                "stored_energy_J": eb.stored, "input_work_J": eb.work,
                "dissipated_J": eb.dissipated, "residual_J": eb.residual}))
    return pd.concat(frames, ignore_index=True), rel


# --------------------------------------------------------------------------- summaries


def case_summary(run: CaseRun) -> dict[str, Any]:
    return {"dt_s": run.dt, "rho": run.rho, "stable": run.stable,
            "max_error": {m: max_error(run.x(m), run.exact) for m in METHODS[:3]},
            "peak_x1_m": {m: float(np.max(run.x(m)[:, 0])) for m in METHODS},
            "min_x1_m": {m: float(np.min(run.x(m)[:, 0])) for m in METHODS}}


def convergence(sys_: System, ex, dts, t_end: float, nm: Newmark) -> tuple[pd.DataFrame, dict]:
    """Max displacement error against dt of the three methods and their fitted orders."""
    rows = []
    for dt in dts:
        n = itg.n_steps_for(dt, t_end)
        t = dt * np.arange(n + 1)
        x_ex = ex.displacement(t)
        for method, h in (("central_difference", run_cd(sys_, dt, n, "current")),
                          ("source_convention", run_cd(sys_, dt, n, "new")),
                          ("newmark_average", run_newmark(sys_, dt, n, nm))):
            rows.append({"method": method, "dt_s": float(dt),
                         "max_abs_error_m": max_error(h.x, x_ex)})
    conv = pd.DataFrame(rows)
    return conv, fitted_orders(conv, dts, "max_abs_error_m")


#: the time level of the load each convention samples in the step to t_{n+1}: the textbook
#: scheme ``current`` (t_n), the source's worked examples ``new`` (t_{n+1})
LOAD_TIME_LEVEL = {"current": 0, "new": 1}
SOURCE_LOAD, TEXTBOOK_LOAD = "new", "current"


def source_load_timing() -> str:
    """"early" or "late": when the source's examples sample the load against the textbook."""
    lead = LOAD_TIME_LEVEL[SOURCE_LOAD] - LOAD_TIME_LEVEL[TEXTBOOK_LOAD]
    return "early" if lead > 0 else "late" if lead < 0 else "at the same time"


def source_shift_convergence(sys_: System, dts, t_end: float) -> pd.DataFrame:
    """Max |x_src - x_cd| over the grid against dt: the deviation of the source's convention
    (load taken one step early, at the new time) from the textbook scheme, first order for any
    system, start and
    nonzero load (it is the scheme's response to F(t + dt) - F(t) = O(dt)), while each
    scheme's own error against the exact solution is only asymptotically of order 1 or 2."""
    rows = []
    for dt in dts:
        n = itg.n_steps_for(dt, t_end)
        diff = max_error(run_cd(sys_, dt, n, "new").x, run_cd(sys_, dt, n, "current").x)
        rows.append({"method": "source_minus_textbook", "dt_s": float(dt),
                     "max_abs_difference_m": diff})
    return pd.DataFrame(rows)


def fitted_orders(conv: pd.DataFrame, dts, column: str) -> dict[str, float]:
    """Fitted order per method over the four smallest dt."""
    small = sorted(dts)[: min(4, len(dts))]
    orders = {}
    for method, g in conv.groupby("method", sort=False):
        g = g[g.dt_s.isin(small)]
        orders[method] = fitted_order(g.dt_s, g[column])
    return orders


def velocity_convergence(sys_: System, ex, dts, t_end: float,
                         nm: Newmark) -> tuple[pd.DataFrame, dict]:
    """Max velocity error: centred central-difference velocities and Newmark's velocities."""
    rows = []
    for dt in dts:
        n = itg.n_steps_for(dt, t_end)
        cd, nmk = run_cd(sys_, dt, n, "current"), run_newmark(sys_, dt, n, nm)
        v_ex = ex.velocity(cd.t)
        rows += [{"method": "central_difference", "dt_s": float(dt),
                  "max_abs_error_m_s": max_error(cd.velocity(), v_ex[:-1])},
                 {"method": "newmark_average", "dt_s": float(dt),
                  "max_abs_error_m_s": max_error(nmk.velocity(), v_ex)}]
    vconv = pd.DataFrame(rows)
    return vconv, fitted_orders(vconv, dts, "max_abs_error_m_s")


def early_time(runs: list[CaseRun], ex) -> dict[str, Any]:
    """x1 at t = 0.20 s by each method (the rising phase the source's printed values cover)."""
    out = {"t_s": 0.2, "exact_x1_m": float(ex.displacement([0.2])[0, 0])}
    for run in runs:
        k = np.nonzero(np.isclose(run.t, 0.2))[0]
        if k.size:
            out[run.case_id] = {m: float(run.x(m)[k[0], 0]) for m in METHODS}
    return out

