"""central_difference steady state: amplitude against the time step and the load frequency.

Closed forms of the discrete steady states of central difference and Newmark
average acceleration, the simulated amplitudes (harmonic fit over the
steady-state window) and the dt sweep behind the source's time-step claim.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from vibreport.numerics import integrators as itg
from vibreport.numerics import linear

from .inputs import Case, Checks, Newmark, System
from .model import (
    STABLE_TOL,
    Setup,
    finite_max,
    harmonic_fit,
    run_cd,
    run_newmark,
    spectral_radius,
)

try:  # the frame's progress log (frame update); a plain loop until it is merged
    from vibreport.progress import progress
except ImportError:  # pragma: no cover
    def progress(iterable, stage, total=None):
        return iterable


#: free part of the response left at the start of an ``auto`` window, relative to its size
STEADY_EPS = 1e-6
#: at most this many steps before an ``auto`` window (a free part that decays more slowly,
#: just below the stability limit, cannot be waited out: that step is not simulated)
MAX_LEAD_STEPS = 50_000
#: load periods in an ``auto`` window (and at least MIN_WINDOW_STEPS steps)
WINDOW_PERIODS = 10
MIN_WINDOW_STEPS = 20
#: a simulated amplitude is checked against the closed form only where the transient left in
#: the window is bounded below this share of the largest steady amplitude; elsewhere the
#: record cannot show the steady state within the budget and the row is left out
MEASURABLE = 1e-2
#: round-off floor of the fit, relative to the amplitude
ROUNDOFF = 1e-8


def newmark_amplification(M, C, K, dt: float, gamma: float, beta: float) -> np.ndarray:
    """One-step map of Newmark-beta on the free state ``[x_n; v_n]``, shape ``(2n, 2n)``.

    ``a_n = -M^-1 (C v_n + K x_n)``; ``(M + gamma dt C + beta dt^2 K) a_{n+1} =
    -C (v_n + (1 - gamma) dt a_n) - K (x_n + dt v_n + (1/2 - beta) dt^2 a_n)``; then
    ``x_{n+1}``, ``v_{n+1}`` from the Newmark updates. Its spectral radius is the per-step
    decay of a free (transient) solution.
    """
    M, C, K = (np.asarray(A, float) for A in (M, C, K))
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    Keff = M + gamma * dt * C + beta * dt**2 * K
    I, Z = np.eye(n), np.zeros((n, n))
    X, V = np.hstack([I, Z]), np.hstack([Z, I])         # x_n, v_n of the state
    A = -Minv @ (C @ V + K @ X)                          # a_n
    A1 = -np.linalg.solve(Keff, C @ (V + (1 - gamma) * dt * A)
                          + K @ (X + dt * V + (0.5 - beta) * dt**2 * A))
    X1 = X + dt * V + dt**2 * ((0.5 - beta) * A + beta * A1)
    V1 = V + dt * ((1 - gamma) * A + gamma * A1)
    return np.vstack([X1, V1])


def fit_gain(t: np.ndarray, omega: float) -> float:
    """Bound on the amplitude error of :func:`harmonic_fit` per unit of max |perturbation|.

    The fit is linear, ``coef = A^+ x``; a perturbation ``e`` with ``max |e_k| = 1``
    changes the sine and cosine coefficients by at most the 1-norms of their rows of
    ``A^+``, and the amplitude ``hypot(a, b)`` by at most the hypot of the two.
    """
    A = np.column_stack([np.sin(omega * t), np.cos(omega * t), np.ones_like(t)])
    pinv = np.linalg.pinv(A)
    return float(np.hypot(np.abs(pinv[0]).sum(), np.abs(pinv[1]).sum()))


def auto_lead_steps(rho: float) -> int | None:
    """Steps until a free part decaying by ``rho`` per step is down by ``STEADY_EPS``;
    ``None`` if that takes more than ``MAX_LEAD_STEPS`` (or never, ``rho >= 1``)."""
    if not rho < 1.0:
        return None
    n0 = int(math.ceil(math.log(STEADY_EPS) / math.log(rho)))
    return max(n0, 0) if n0 <= MAX_LEAD_STEPS else None


def steady_window(rho: float, dt: float, omega: float,
                  window: tuple[float, float] | None) -> tuple[int, int] | None:
    """Steps ``(n0, n1)`` of the fit window: configured, or ``auto`` from the decay ``rho``.

    ``auto``: ``n0`` steps until the free part has decayed by ``STEADY_EPS`` at the rate
    ``rho`` per step, then ``WINDOW_PERIODS`` load periods; ``None`` when that needs more
    than ``MAX_LEAD_STEPS`` lead steps (just below the stability limit, or undamped): no
    record within the budget shows the steady state, so none is simulated.
    """
    if window is not None:
        t0, t1 = window
        return int(round(t0 / dt)), itg.n_steps_for(dt, t1)
    n0 = auto_lead_steps(rho)
    if n0 is None:
        return None
    n_win = max(int(math.ceil(WINDOW_PERIODS * 2 * math.pi / omega / dt)), MIN_WINDOW_STEPS)
    return n0, n0 + n_win


@dataclass(frozen=True)
class SteadyFit:
    """A simulated steady-state amplitude and its error bound (one method, one dt)."""

    method: str
    dt: float
    rho: float  #: per-step decay of the free part
    n0: int  #: first step of the window
    n1: int  #: last step of the window
    amplitude: np.ndarray  #: fitted amplitude per DOF, m
    transient_left: float  #: bound on max |free part| in the window, m
    gain: float  #: fit_gain of the window

    @property
    def tolerance(self) -> np.ndarray:
        """Bound on |fitted - discrete steady amplitude| per DOF, m."""
        return self.gain * self.transient_left + ROUNDOFF * np.abs(self.amplitude)


def simulate_steady(sys_: System, method: str, dt: float, nm: Newmark,
                    window: tuple[float, float] | None) -> SteadyFit | None:
    """Run ``method`` at ``dt`` through the window and fit the amplitude; bound its error.

    The recurrence's solution is its discrete steady state plus a free part that decays
    by ``rho`` (the spectral radius of the method's amplification matrix) per step. The
    free part at the start is at most ``max|x| + |X|``, bounded here by ``2 max|x|`` over
    the record (independent of the closed form it is checked against), so in the window it
    is at most ``2 max|x| rho^n0``; :func:`fit_gain` turns that into an amplitude bound.
    """
    if method == "central_difference":
        rho = spectral_radius(sys_, dt)
    else:
        rho = itg.spectral_radius(newmark_amplification(sys_.M, sys_.C, sys_.K, dt,
                                                        nm.gamma, nm.beta))
    win = steady_window(rho, dt, sys_.omega, window)
    if win is None:
        return None
    n0, n1 = win
    h = run_cd(sys_, dt, n1, "current") if method == "central_difference" else \
        run_newmark(sys_, dt, n1, nm)
    t, x = h.t[n0:], h.x[n0:]
    e0 = 2.0 * float(np.max(np.abs(h.x)))
    left = e0 * min(rho, 1.0) ** n0
    return SteadyFit(method, dt, rho, n0, n1, harmonic_fit(t, x, sys_.omega), left,
                     fit_gain(t, sys_.omega))


def steady_state(sys_: System, ex: linear.HarmonicExact, chk: Checks, cases: tuple[Case, ...],
                 dt_crit: float, t_err: float, nm: Newmark):
    """Closed-form and simulated steady-state amplitudes, the closed-form curve, the dt sweep.

    Simulated rows are kept only where the transient left in the window is bounded below
    ``MEASURABLE`` of the largest amplitude (see :func:`simulate_steady`); each carries
    its window, the decay rate and the error bound that the checks use as tolerance.
    """
    X = np.abs(ex.steady_amplitude)

    def closed(method, dt):
        f = (itg.central_difference_harmonic_amplitude if method == "central_difference"
             else itg.newmark_harmonic_amplitude)
        return np.abs(f(sys_.M, sys_.C, sys_.K, sys_.F0, sys_.omega, dt))

    rows = []
    sim_dts = sorted({float(c.dt) for c in cases} | {float(d) for d in chk.sweep_dt})
    for dt in progress(sim_dts, "central_difference steady state", total=len(sim_dts)):
        for method in ("central_difference", "newmark_average"):
            if method == "central_difference" and spectral_radius(sys_, dt) > 1 + STABLE_TOL:
                continue  # no steady state: the closed form describes one never reached
            cf = closed(method, dt)
            sim = simulate_steady(sys_, method, dt, nm, chk.steady_state_window)
            bases = [("closed_form", cf, None)]
            if sim is not None and sim.gain * sim.transient_left <= MEASURABLE * float(
                    np.max(cf)):
                bases.append(("simulation", sim.amplitude, sim))
            for basis, amp, fit in bases:
                for d in range(sys_.n):
                    rows.append({
                        "method": method, "dt_s": dt, "dof": d + 1, "basis": basis,
                        "amplitude_m": amp[d], "exact_amplitude_m": X[d],
                        "amplitude_ratio": amp[d] / X[d],
                        "window_start_s": dt * fit.n0 if fit else 0.0,
                        "window_end_s": dt * fit.n1 if fit else 0.0,
                        "free_decay_per_step": fit.rho if fit else 0.0,
                        "transient_left_bound_m": fit.transient_left if fit else 0.0,
                        "error_bound_m": float(fit.tolerance[d]) if fit else 0.0})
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
        cd_err = closed("central_difference", dt)[0] / X[0] - 1  # never reached if unstable
        with np.errstate(invalid="ignore", over="ignore"):
            errs = {m: finite_max(np.abs(h.x - x_ex)) for m, h in
                    (("central_difference", cd), ("source_convention", src),
                     ("newmark_average", nmk))}
        srows.append({
            "dt_s": float(dt), "dt_over_dt_crit": dt / dt_crit, "spectral_radius": rho,
            "stable": stable,
            "overflowed": bool(not np.all(np.isfinite(cd.x))),
            "max_error_central_difference_m": errs["central_difference"],
            "max_error_source_convention_m": errs["source_convention"],
            "max_error_newmark_average_m": errs["newmark_average"],
            "peak_x1_central_difference_m": finite_max(cd.x[:, 0]),
            "peak_x1_newmark_average_m": finite_max(nmk.x[:, 0]),
            "steady_error_x1_central_difference": cd_err,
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
        # a maximum at an end of the swept band is no resonance peak
        peaks.append({"method": method, "dt_s": float(dt), "omega_peak_rad_s": float(res.x),
                      "is_peak": bool(0 < i < len(w) - 1),
                      "band_from_rad_s": float(w[0]), "band_to_rad_s": float(w[-1])})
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


def steady_errors(sys_: System, dt: float) -> np.ndarray:
    """Central-difference steady amplitude error ``|X_cd|/|X| - 1`` of every DOF at the
    configured load frequency (discrete closed form)."""
    X = np.abs(linear.harmonic_steady_state_amplitude(sys_.M, sys_.C, sys_.K, sys_.F0,
                                                      sys_.omega))
    a = np.abs(itg.central_difference_harmonic_amplitude(sys_.M, sys_.C, sys_.K, sys_.F0,
                                                         sys_.omega, dt))
    return a / X - 1


def floor_sig(x: float, digits: int) -> float:
    """``x`` rounded DOWN to ``digits`` significant digits (a bound that stays a bound)."""
    if x <= 0 or not math.isfinite(x):
        return x
    e = math.floor(math.log10(x)) - digits + 1
    v = math.floor(x / 10.0**e) * 10.0**e
    return float(f"{v:.{digits}g}")


def error_band_below_resonance(sys_: System, omega_peak: float, dt: float, dof: int = 0,
                               n_grid: int = 400) -> dict[str, Any]:
    """Where below the x_dof resonance central difference under- and overestimates.

    The steady amplitude error ``e(w) = |X_cd(w)| / |X(w)| - 1`` on ``(0, omega_peak)``
    (a grid of ``n_grid`` load frequencies, each sign change refined by ``brentq``):
    ``under`` the intervals with ``e < 0``, ``over`` those with ``e > 0``, with the extreme
    error in each and where it occurs.
    """
    from scipy.optimize import brentq

    def err(w: float) -> float:
        return _amplitude(sys_, "central_difference", w, dt, dof) / _amplitude(
            sys_, "exact", w, 0.0, dof) - 1.0

    w = np.linspace(omega_peak * 1e-3, omega_peak, n_grid)
    e = np.array([err(v) for v in w])
    edges = [float(w[0])]
    for i in range(len(w) - 1):
        if np.sign(e[i]) != np.sign(e[i + 1]) and e[i] != 0:
            edges.append(float(brentq(err, w[i], w[i + 1], xtol=1e-12)))
    edges.append(float(w[-1]))
    under, over = [], []
    for lo, hi in zip(edges[:-1], edges[1:], strict=True):
        m = (w >= lo) & (w <= hi)
        if not m.any():
            continue
        mid = err(0.5 * (lo + hi))
        k = int(np.argmax(np.abs(e[m])))
        seg = {"from_rad_s": lo, "to_rad_s": hi, "extreme_error": float(e[m][k]),
               "at_rad_s": float(w[m][k])}
        (under if mid < 0 else over).append(seg)
    return {"dt_s": dt, "dof": dof + 1, "omega_peak_rad_s": omega_peak, "under": under,
            "over": over}


def _amplitude(sys_: System, method: str, w: float, dt: float, dof: int) -> float:
    M, C, K, F0 = sys_.M, sys_.C, sys_.K, sys_.F0
    if method == "exact":
        return float(np.abs(linear.harmonic_steady_state_amplitude(M, C, K, F0, w))[dof])
    return float(np.abs(itg.central_difference_harmonic_amplitude(M, C, K, F0, w, dt))[dof])
