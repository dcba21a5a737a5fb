"""central_difference steady state: amplitude against the time step and the load frequency.

Closed forms of the discrete steady states of central difference and Newmark
average acceleration, the simulated amplitudes (harmonic fit over the
steady-state window) and the dt sweep behind the source's time-step claim.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from vibreport.numerics import integrators as itg
from vibreport.numerics import linear

from .inputs import Case, Checks, Newmark, System
from .model import (
    STABLE_TOL,
    Setup,
    harmonic_fit,
    max_error,
    run_cd,
    run_newmark,
    spectral_radius,
)


def steady_state(sys_: System, ex: linear.HarmonicExact, chk: Checks, cases: tuple[Case, ...],
                 dt_crit: float, t_err: float, nm: Newmark):
    """Closed-form and simulated steady-state amplitudes, the closed-form curve, the dt sweep."""
    X = np.abs(ex.steady_amplitude)
    t0, t1 = chk.steady_state_window

    def closed(method, dt):
        f = (itg.central_difference_harmonic_amplitude if method == "central_difference"
             else itg.newmark_harmonic_amplitude)
        return np.abs(f(sys_.M, sys_.C, sys_.K, sys_.F0, sys_.omega, dt))

    rows = []
    sim_dts = sorted({float(c.dt) for c in cases} | {float(d) for d in chk.sweep_dt})
    for dt in sim_dts:
        n = itg.n_steps_for(dt, t1)
        runs = {"central_difference": run_cd(sys_, dt, n, "current"),
                "newmark_average": run_newmark(sys_, dt, n, nm)}
        for method, h in runs.items():
            stable = method != "central_difference" or spectral_radius(sys_, dt) <= 1 + STABLE_TOL
            if not stable:  # no steady state: the closed form describes one never reached
                continue
            w = h.t >= t0 - 1e-12
            bases = [("closed_form", closed(method, dt)),
                     ("simulation", harmonic_fit(h.t[w], h.x[w], sys_.omega))]
            for basis, amp in bases:
                for d in range(sys_.n):
                    rows.append({"method": method, "dt_s": dt, "dof": d + 1, "basis": basis,
                                 "amplitude_m": amp[d], "exact_amplitude_m": X[d],
                                 "amplitude_ratio": amp[d] / X[d]})
    sim = pd.DataFrame(rows)

    dts = np.linspace(0.01, 0.999, 100) * dt_crit
    crows = []
    for dt in dts:
        cd, nmk = closed("central_difference", dt), closed("newmark_average", dt)
        for d in range(sys_.n):
            crows.append({"dt_s": dt, "dof": d + 1, "ratio_central_difference": cd[d] / X[d],
                          "ratio_newmark_average": nmk[d] / X[d]})
    curve = pd.DataFrame(crows)

    srows = []
    for dt in chk.sweep_dt:
        n = itg.n_steps_for(dt, t_err)
        t = dt * np.arange(n + 1)
        x_ex = ex.displacement(t)
        cd, src = run_cd(sys_, dt, n, "current"), run_cd(sys_, dt, n, "new")
        nmk = run_newmark(sys_, dt, n, nm)
        rho = spectral_radius(sys_, dt)
        stable = rho <= 1 + STABLE_TOL
        cd_err = closed("central_difference", dt)[0] / X[0] - 1 if stable else float("nan")
        srows.append({
            "dt_s": float(dt), "dt_over_dt_crit": dt / dt_crit, "spectral_radius": rho,
            "stable": stable,
            "max_error_central_difference_m": max_error(cd.x, x_ex),
            "max_error_source_convention_m": max_error(src.x, x_ex),
            "max_error_newmark_average_m": max_error(nmk.x, x_ex),
            "peak_x1_central_difference_m": float(np.max(cd.x[:, 0])),
            "peak_x1_newmark_average_m": float(np.max(nmk.x[:, 0])),
            "steady_error_x1_central_difference": cd_err,  # blank when unstable
            "steady_error_x1_newmark_average": closed("newmark_average", dt)[0] / X[0] - 1})
    return sim, curve, pd.DataFrame(srows)


def steady_summary(sim: pd.DataFrame, cases: tuple[Case, ...]) -> dict[str, Any]:
    """Closed-form amplitude errors per case and method (``ratio - 1`` per DOF)."""
    out = {}
    cf = sim[sim.basis == "closed_form"]
    for c in cases:
        g = cf[np.isclose(cf.dt_s, c.dt)]
        out[c.id] = {m: g[g.method == m].sort_values("dof").amplitude_ratio.sub(1).tolist()
                     for m in ("central_difference", "newmark_average")}
    return out


def frequency_response(s: Setup) -> pd.DataFrame:
    """Steady-state amplitude against the load frequency: exact and, per stable case dt, the
    discrete closed forms of central difference and Newmark average acceleration."""
    w_max = float(linear.natural_frequencies(s.sys.M, s.sys.K)[0][-1])
    omegas = np.unique(np.concatenate([np.linspace(0.02, 2.0, 400) * w_max, [s.sys.omega]]))
    rows = []
    M, C, K, F0 = s.sys.M, s.sys.C, s.sys.K, s.sys.F0
    stable_dts = sorted({float(c.dt) for c in s.cases
                         if spectral_radius(s.sys, c.dt) <= 1 + STABLE_TOL})
    for w in omegas:
        amps = {("exact", 0.0): linear.harmonic_steady_state_amplitude(M, C, K, F0, w)}
        for dt in stable_dts:
            if w * dt < np.pi:  # beyond, the sampled load aliases
                amps[("central_difference", dt)] = itg.central_difference_harmonic_amplitude(
                    M, C, K, F0, w, dt)
                amps[("newmark_average", dt)] = itg.newmark_harmonic_amplitude(M, C, K, F0, w,
                                                                               dt)
        for (method, dt), X in amps.items():
            for d in range(s.sys.n):
                rows.append({"method": method, "dt_s": dt, "omega_rad_s": float(w), "dof": d + 1,
                             "amplitude_m": float(np.abs(X[d]))})
    return pd.DataFrame(rows)



def _x1_amplitude(sys_: System, method: str, w: float, dt: float) -> float:
    M, C, K, F0 = sys_.M, sys_.C, sys_.K, sys_.F0
    if method == "exact":
        return float(np.abs(linear.harmonic_steady_state_amplitude(M, C, K, F0, w))[0])
    f = (itg.central_difference_harmonic_amplitude if method == "central_difference"
         else itg.newmark_harmonic_amplitude)
    return float(np.abs(f(M, C, K, F0, w, dt))[0])


def resonance_peaks(sys_: System, fr: pd.DataFrame) -> list[dict[str, Any]]:
    """Load frequency of the x1 resonance peak per method and dt, refined from the grid of
    ``fr`` with a bounded scalar search on the closed forms; ``shift`` against exact."""
    from scipy.optimize import minimize_scalar

    x1 = fr[fr.dof == 1]
    peaks = []
    for (method, dt), g in x1.groupby(["method", "dt_s"], sort=False):
        w = g.omega_rad_s.to_numpy()
        i = int(g.amplitude_m.to_numpy().argmax())
        lo, hi = w[max(i - 1, 0)], w[min(i + 1, len(w) - 1)]
        res = minimize_scalar(lambda v, m=method, d=dt: -_x1_amplitude(sys_, m, v, d),
                              bounds=(lo, hi), method="bounded", options={"xatol": 1e-9})
        peaks.append({"method": method, "dt_s": float(dt), "omega_peak_rad_s": float(res.x)})
    w0 = next(p["omega_peak_rad_s"] for p in peaks if p["method"] == "exact")
    for p in peaks:
        p["shift"] = p["omega_peak_rad_s"] / w0 - 1
    return peaks


def error_below_resonance(sys_: System, omega_peak: float, dts: list[float],
                          fraction: float = 0.85) -> dict[str, Any]:
    """Steady x1 amplitude error of central difference with the load below the resonance."""
    w = fraction * omega_peak
    ex = _x1_amplitude(sys_, "exact", w, 0.0)
    return {"omega_rad_s": w, "errors": {f"{dt:g}": _x1_amplitude(
        sys_, "central_difference", w, dt) / ex - 1 for dt in dts}}


def dt_for_steady_error(sys_: System, dt_crit: float, target: float = 0.01) -> float:
    """Largest dt at which the central-difference steady amplitude error of every DOF stays
    within ``target`` at the configured load frequency (bisection on the closed form)."""
    X = np.abs(linear.harmonic_steady_state_amplitude(sys_.M, sys_.C, sys_.K, sys_.F0,
                                                      sys_.omega))

    def err(dt: float) -> float:
        a = np.abs(itg.central_difference_harmonic_amplitude(sys_.M, sys_.C, sys_.K, sys_.F0,
                                                             sys_.omega, dt))
        return float(np.max(np.abs(a / X - 1)))

    lo, hi = 1e-6 * dt_crit, 0.999 * dt_crit
    if err(hi) <= target:
        return hi
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if err(mid) <= target else (lo, mid)
    return lo
