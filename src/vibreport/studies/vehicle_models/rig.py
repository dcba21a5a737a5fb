"""M4: the vibration test rig (source Q4) under PID control, by python-control.

Plant ``m x'' + c x' + k x = F``. The source's code uses the mass-normalised
``G = 1/(s^2 + (c/m) s + k/m)`` (input F/m); ``plant_form = physical`` applies the
same gains to ``1/(m s^2 + c s + k)``. Controller ``C = kp + ki/s + kd s`` (MATLAB
``pid``), unity feedback. Step metrics are python-control's ``step_info`` with the
final value from the final-value theorem (``dcgain``); an unstable loop is reported
with its poles and undefined (NaN) metrics.
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np
import pandas as pd
from scipy.signal import residue

from vibreport.numerics.lti_modal import tf_step

from .inputs import M4, PlantForm


def plant(p: M4, form: PlantForm | None = None) -> control.TransferFunction:
    form = form or p.plant_form
    if form is PlantForm.PHYSICAL:
        return control.tf([1.0], [p.m, p.c, p.k])
    return control.tf([1.0], [1.0, p.c / p.m, p.k / p.m])


def pid(kp: float, ki: float, kd: float, N: float | None = None) -> control.TransferFunction:
    """Parallel PID; with ``N`` the derivative is filtered: kd s/(s/N + 1)."""
    if N is None:
        return control.tf([kd, kp, ki], [1.0, 0.0])
    return control.tf([kp], [1]) + control.tf([ki], [1, 0]) + control.tf([kd, 0], [1 / N, 1])


def lag(tau: float) -> control.TransferFunction:
    return control.tf([1.0], [tau, 1.0])


def is_stable(sys) -> bool:
    return bool(np.all(np.real(sys.poles()) < 0))


@dataclass(frozen=True)
class LoopResult:
    gains: str
    kp: float
    ki: float
    kd: float
    plant: str
    structure: str
    poles: np.ndarray
    stable: bool
    info: dict  # step_info (NaN entries if unstable)
    steady_state: float  # final value theorem (nan if unstable)
    t: np.ndarray
    y: np.ndarray
    T: object = None  # the closed loop Y/R (python-control)
    L: object = None  # the loop gain C G (python-control)
    role: str = ""  # stable id of the row: source, other_form, d_on_measurement, ...


METRIC_KEYS = ("RiseTime", "SettlingTime", "Overshoot", "Peak", "PeakTime", "SettlingMin",
               "SettlingMax", "Undershoot")


def step_record(sys, t: np.ndarray) -> np.ndarray:
    """Unit-step response of a SISO transfer function on the uniform grid ``t`` (exact FOH)."""
    return tf_step(np.asarray(sys.num[0][0], float), np.asarray(sys.den[0][0], float), t)


def step_metrics(T, t_grid: np.ndarray, p: M4) -> tuple[dict, float, np.ndarray]:
    """python-control step_info of a closed loop (final value: the final-value theorem).

    NaN metrics (and no record beyond the first divergence) if the loop is unstable.
    """
    if not is_stable(T):
        y = np.full(t_grid.size, np.nan)
        return {k: float("nan") for k in METRIC_KEYS}, float("nan"), y
    y = step_record(T, t_grid)
    yfinal = float(np.real(control.dcgain(T)))
    info = control.step_info(y, T=t_grid, yfinal=yfinal, SettlingTimeThreshold=p.settle_band,
                             RiseTimeLimits=p.rise_limits)
    return {k: float(info[k]) for k in METRIC_KEYS}, yfinal, y


def horizon(T, p: M4) -> np.ndarray:
    """Time grid: ``t_end_long`` at ``metrics_dt``, longer (``long_n_points``) for slow loops."""
    poles = T.poles()
    sigma = np.min(-np.real(poles)) if is_stable(T) else 0.0
    t_need = 12.0 / sigma if sigma > 0 else p.t_end_long
    if t_need <= p.t_end_long:
        return np.arange(0.0, p.t_end_long + p.metrics_dt / 2, p.metrics_dt)
    return np.linspace(0.0, t_need, p.long_n_points)


def closed_loop(name: str, kp: float, ki: float, kd: float, p: M4, *,
                form: PlantForm | None = None, lag_tau: float | None = None,
                structure: str = "PID (ideal derivative)", role: str = "") -> LoopResult:
    G = plant(p, form)
    if lag_tau is not None:
        G = G * lag(lag_tau)
    if structure.startswith("PI-D"):  # derivative on measurement: Y/R = (kp s + ki) G' / ...
        Cc = pid(kp, ki, kd)
        den = (1 + Cc * G)
        T = control.minreal(control.tf([kp, ki], [1, 0]) * G / den, verbose=False)
    else:
        T = control.feedback(pid(kp, ki, kd) * G, 1)
    L = pid(kp, ki, kd) * G
    t = horizon(T, p)
    info, ss, y = step_metrics(T, t, p)
    return LoopResult(gains=name, kp=kp, ki=ki, kd=kd,
                      plant=str(form or p.plant_form) + (f" + lag {lag_tau:g} s" if lag_tau else ""),
                      structure=structure, poles=np.sort_complex(T.poles()),
                      stable=is_stable(T), info=info, steady_state=ss, t=t, y=y, T=T, L=L,
                      role=role or name)


def source_loop(p: M4):
    G = plant(p)
    C = pid(p.kp, p.ki, p.kd)
    L = C * G
    T = control.feedback(L, 1)
    return G, C, L, T


@dataclass(frozen=True)
class Margins:
    gm: float
    pm_deg: float
    w_pc: float
    w_gc: float
    delay_margin: float
    bandwidth: float


def margins(L, T) -> Margins:
    gm, pm, wpc, wgc = control.margin(L)
    return Margins(gm=float(gm), pm_deg=float(pm), w_pc=float(wpc), w_gc=float(wgc),
                   delay_margin=float(np.radians(pm) / wgc),
                   bandwidth=float(control.bandwidth(T)))


def step_residues(T) -> tuple[np.ndarray, np.ndarray]:
    """Residues and poles of the step response Y(s) = T(s)/s (scipy.signal.residue)."""
    num = np.asarray(T.num[0][0], float)
    den = np.polymul(np.asarray(T.den[0][0], float), [1.0, 0.0])
    r, poles, _ = residue(num, den)
    order = np.argsort(-np.real(poles))
    return np.real(r[order]), np.real(poles[order])


@dataclass(frozen=True)
class ReactionCurve:
    t_inflection: float
    y_inflection: float
    slope: float
    L: float  # dead time, s
    T: float  # time constant, s
    K: float  # static gain


def reaction_curve(G, t_max: float | None = None, n: int = 50001) -> ReactionCurve:
    """Tangent at the inflection of the open-loop step: dead time L, time constant T, gain K.

    The record is ``t_max`` long (default 8 / slowest decay rate of ``G``).
    """
    if t_max is None:
        t_max = 8.0 / float(np.min(-np.real(G.poles())))
    t = np.linspace(0.0, t_max, n)
    y, dy = tf_step(np.asarray(G.num[0][0], float), np.asarray(G.den[0][0], float), t,
                    derivative=True)  # dy: the exact slope (impulse response)
    i = int(np.argmax(dy))
    K = float(control.dcgain(G))
    L = t[i] - y[i] / dy[i]
    return ReactionCurve(t_inflection=float(t[i]), y_inflection=float(y[i]), slope=float(dy[i]),
                         L=float(L), T=float(K / dy[i]), K=K)


def zn_reaction_pid(rc: ReactionCurve) -> tuple[float, float, float]:
    """ZN reaction-curve PID: Kp = 1.2 T/(K L), Ti = 2 L, Td = L/2 -> (kp, ki, kd)."""
    kp = 1.2 * rc.T / (rc.K * rc.L)
    Ti, Td = 2 * rc.L, 0.5 * rc.L
    return kp, kp / Ti, kp * Td


def cohen_coon_pid(rc: ReactionCurve) -> tuple[float, float, float, float, float]:
    """Cohen-Coon PID: (kp, ki, kd, Ti, Td)."""
    L, T, K = rc.L, rc.T, rc.K
    kp = (T / (K * L)) * (4.0 / 3.0 + L / (4 * T))
    Ti = L * (32 + 6 * L / T) / (13 + 8 * L / T)
    Td = 4 * L / (11 + 2 * L / T)
    return kp, kp / Ti, kp * Td, Ti, Td


@dataclass(frozen=True)
class Ultimate:
    tau: float
    Ku: float
    wu: float
    Pu: float
    Ku_closed_form: float
    wu_closed_form: float


def ultimate(p: M4, tau: float | None) -> Ultimate:
    """Ultimate gain and period from python-control's gain margin (inf without a lag)."""
    G = plant(p, PlantForm.SOURCE_MASS_NORMALISED)
    if tau is not None:
        G = G * lag(tau)
    gm, _, wpc, _ = control.margin(G)
    a1, a0 = p.c / p.m, p.k / p.m
    if tau is None:
        kcf, wcf = float("inf"), float("nan")
    else:
        kcf = (1 + a1 * tau) * (a1 + a0 * tau) / tau - a0
        wcf = np.sqrt((a1 + a0 * tau) / tau)
    wu = float(wpc) if np.isfinite(gm) else float("nan")
    return Ultimate(tau=float("nan") if tau is None else tau, Ku=float(gm), wu=wu,
                    Pu=2 * np.pi / wu if np.isfinite(wu) else float("nan"),
                    Ku_closed_form=float(kcf), wu_closed_form=float(wcf))


def zn_ultimate_rules(Ku: float, Pu: float) -> pd.DataFrame:
    """The classic ultimate-cycle table (source Q4 iii) as gains."""
    rows = [("P", 0.5 * Ku, np.nan, 0.0), ("PI", 0.45 * Ku, Pu / 1.2, 0.0),
            ("PID", 0.6 * Ku, Pu / 2, Pu / 8)]
    out = []
    for name, kp, Ti, Td in rows:
        out.append({"controller": name, "Kp": kp, "Ti_s": Ti, "Td_s": Td,
                    "ki": kp / Ti if np.isfinite(Ti) else 0.0, "kd": kp * Td})
    return pd.DataFrame(out)


@dataclass(frozen=True)
class RamForce:
    t: np.ndarray
    F: np.ndarray  # N for the configured stroke
    F0_plus_per_m: float  # N per metre of step, u(0+) m
    F_2s_per_m: float
    F_inf_per_m: float
    sine: pd.DataFrame  # |F|/X against frequency


def ram_force(p: M4) -> RamForce:
    """Ram force of the configured loop with the derivative filter, for the stroke step.

    F = m u for the mass-normalised plant (u in N/kg), F = u for the physical plant.
    """
    G = plant(p)
    Cf = pid(p.kp, p.ki, p.kd, p.derivative_filter_N)
    U = control.feedback(Cf, G)  # U/R = C/(1 + C G)
    t = np.arange(0.0, p.t_end_long + p.metrics_dt / 2, p.metrics_dt)
    u = step_record(U, t)
    scale = p.m if p.plant_form is PlantForm.SOURCE_MASS_NORMALISED else 1.0
    F_per_m = scale * u
    i2 = int(np.argmin(np.abs(t - 2.0)))
    w = 2 * np.pi * p.force_frequencies_Hz
    FX = np.abs(p.k - p.m * w**2 + 1j * p.c * w)
    sine = pd.DataFrame({"frequency_Hz": p.force_frequencies_Hz, "force_per_stroke_N_m": FX,
                         "force_for_stroke_N": FX * p.stroke})
    u0 = float(np.real(control.evalfr(U, 1e9)))  # high-frequency gain = u(0+) per unit step
    stable = is_stable(U)  # an unstable loop has no steady force
    return RamForce(t=t, F=F_per_m * p.stroke, F0_plus_per_m=scale * u0,
                    F_2s_per_m=float(F_per_m[i2]) if stable else float("nan"),
                    F_inf_per_m=scale * float(np.real(control.dcgain(U))) if stable
                    else float("nan"), sine=sine)


def first_local_max(t: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """(time, value) of the first interior local maximum of a record (nan if none), refined
    by the parabola through the three samples around it."""
    if y.size < 3 or not np.all(np.isfinite(y)):
        return float("nan"), float("nan")
    d = np.diff(y)
    idx = np.flatnonzero((d[:-1] > 0) & (d[1:] <= 0))
    if not idx.size:
        return float("nan"), float("nan")
    i = int(idx[0]) + 1
    y0, y1, y2 = y[i - 1], y[i], y[i + 1]
    den = y0 - 2 * y1 + y2
    x = 0.5 * (y0 - y2) / den if den != 0 else 0.0
    h = t[i + 1] - t[i]
    return float(t[i] + x * h), float(y1 - 0.25 * (y0 - y2) * x)


def first_local_max_exact(T, t_end: float) -> tuple[float, float]:
    """(time, value) of the first local maximum of the step of ``T`` from its partial
    fractions, on a grid that resolves the fastest pole (nan if none before ``t_end``)."""
    from vibreport.numerics.step_exact import ExactStep

    num = np.asarray(T.num[0][0], float)
    den = np.asarray(T.den[0][0], float)
    fast = float(np.max(np.abs(T.poles()))) if len(T.poles()) else 1.0
    n = int(min(max(20001, 40 * t_end * fast / (2 * np.pi)), 2_000_001))
    return ExactStep(num / den[0], den / den[0]).first_peak(np.linspace(0.0, t_end, n))


def resolves(r: LoopResult) -> bool:
    """The record's step is below a tenth of the fastest pole's period."""
    fast = float(np.max(np.abs(r.poles))) if len(r.poles) else 0.0
    return fast == 0 or (r.t[1] - r.t[0]) < 0.1 * 2 * np.pi / fast


def sensitivity_peak(L, w_lo: float = 1e-3, w_hi: float = 1e5, n: int = 4001
                     ) -> tuple[float, float]:
    """M_s = max |1/(1 + L(jw))| and its frequency (dense grid, refined by bounded search)."""
    from scipy.optimize import minimize_scalar

    w = np.geomspace(w_lo, w_hi, n)
    S = 1.0 / np.abs(1.0 + L.frequency_response(w).complex.ravel())
    i = int(np.argmax(S))
    lo, hi = w[max(i - 1, 0)], w[min(i + 1, n - 1)]
    res = minimize_scalar(lambda x: -1.0 / abs(1.0 + complex(control.evalfr(L, 1j * x))),
                          bounds=(lo, hi), method="bounded", options={"xatol": 1e-10 * hi})
    return float(max(-res.fun, S[i])), float(res.x)


def tracking(T, f_Hz) -> tuple[np.ndarray, np.ndarray]:
    """|T(j 2 pi f)| and its phase (deg) at the frequencies ``f_Hz``."""
    fr = T.frequency_response(2 * np.pi * np.asarray(f_Hz, dtype=float)).complex.ravel()
    return np.abs(fr), np.degrees(np.angle(fr))


def band_tracking(T, f_lo: float, f_hi: float, n: int = 400) -> tuple[float, float]:
    """Worst amplitude error max | |T| - 1 | and worst phase lag (deg) over a test band."""
    f = np.geomspace(f_lo, f_hi, n)
    mag, ph = tracking(T, f)
    return float(np.max(np.abs(mag - 1.0))), float(np.max(-ph))


def loop_table(rows: list[LoopResult], p: M4 | None = None) -> pd.DataFrame:
    out = []
    for r in rows:
        i = r.info
        tl, yl = (first_local_max_exact(r.T, float(r.t[-1])) if r.stable
                  else (float("nan"), float("nan")))
        row = {"gains": r.gains, "rise_time_s": i["RiseTime"],
               "overshoot_pct": i["Overshoot"], "settling_time_s": i["SettlingTime"],
               "steady_state": r.steady_state, "kp": r.kp, "ki": r.ki, "kd": r.kd,
               "plant": r.plant, "structure": r.structure, "stable": r.stable,
               "first_local_max": yl, "first_local_max_time_s": tl,
               "max_over_record": i["Peak"], "time_of_max_over_record_s": i["PeakTime"],
               "poles": " ".join(_cfmt(z) for z in r.poles),
               "record_s": float(r.t[-1])}
        if p is not None:
            stable = r.stable
            row["bandwidth_rad_s"] = float(control.bandwidth(r.T)) if stable else float("nan")
            lo, hi = p.tracking_band_Hz
            err, lagd = band_tracking(r.T, lo, hi) if stable else (float("nan"),) * 2
            row["tracking_error_max"] = err
            row["phase_lag_max_deg"] = lagd
            row["M_s"] = sensitivity_peak(r.L)[0] if stable else float("nan")
        out.append(row)
    return pd.DataFrame(out)


def gain_scan(p: M4, factors: np.ndarray) -> pd.DataFrame:
    """All three source gains scaled by one factor: tracking over the test band, M_s with and
    without the actuator lag (the loop a rig engineer would check before raising gains)."""
    G = plant(p)
    Gl = G * lag(p.actuator_lag_tau)
    lo, hi = p.tracking_band_Hz
    rows = []
    for k in factors:
        C = pid(k * p.kp, k * p.ki, k * p.kd)
        T = control.feedback(C * G, 1)
        Tl = control.feedback(C * Gl, 1)
        st, stl = is_stable(T), is_stable(Tl)
        err, lagd = band_tracking(T, lo, hi) if st else (float("nan"),) * 2
        errl, lagl = band_tracking(Tl, lo, hi) if stl else (float("nan"),) * 2
        rows.append({"gain_factor": float(k), "stable": st, "tracking_error_max": err,
                     "phase_lag_max_deg": lagd, "M_s": sensitivity_peak(C * G)[0] if st
                     else float("nan"), "stable_with_lag": stl,
                     "tracking_error_max_with_lag": errl, "phase_lag_max_deg_with_lag": lagl,
                     "M_s_with_lag": sensitivity_peak(C * Gl)[0] if stl else float("nan")})
    return pd.DataFrame(rows)


def _cfmt(z: complex) -> str:
    if abs(z.imag) < 1e-9 * max(1.0, abs(z)):
        return f"{z.real:.6g}"
    return f"{z.real:.6g}{z.imag:+.6g}j"
