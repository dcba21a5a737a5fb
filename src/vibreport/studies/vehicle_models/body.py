"""M1 (1-DOF body on a base-excited spring and damper, source Q1) and M2c (forced example, Q2 v).

``m z'' + c (z' - y') + k (z - y) = 0``, ``Z/Y = (c s + k)/(m s^2 + c s + k)``;
force-excited form ``U/F = 1/(m s^2 + c s + k)``. SI units, rad/s.
Transfer functions, step information and frequency responses by python-control.
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np
import pandas as pd

from vibreport.numerics import mck_ode, sdof
from vibreport.numerics.lti_modal import tf_step

from .inputs import M1, M2c, Sdof, SineRoad


def rate_constant(wavelength: float) -> float:
    """``w_b / v`` in rad/s per km/h for a road sine of ``wavelength`` m: 2 pi/(3.6 lambda)."""
    return 2.0 * np.pi / (3.6 * wavelength)


def base_tf(p: Sdof) -> control.TransferFunction:
    """``Z/Y = (c s + k)/(m s^2 + c s + k)`` (the source's ZbZr = B/A)."""
    return control.tf([p.c, p.k], [p.m, p.c, p.k])


def magnification(r, zeta) -> np.ndarray:
    """``M = 1/sqrt((1 - r^2)^2 + (2 zeta r)^2)`` (inf at r = 1 for zeta = 0)."""
    r, zeta = np.asarray(r, float), np.asarray(zeta, float)
    with np.errstate(divide="ignore"):
        return 1.0 / np.sqrt((1 - r**2) ** 2 + (2 * zeta * r) ** 2)


def transmissibility(r, zeta) -> np.ndarray:
    """``T = sqrt(1 + (2 zeta r)^2) / sqrt((1 - r^2)^2 + (2 zeta r)^2)``."""
    r, zeta = np.asarray(r, float), np.asarray(zeta, float)
    return np.sqrt(1 + (2 * zeta * r) ** 2) * magnification(r, zeta)


def transmissibility_peak(zeta: float) -> tuple[float, float]:
    """Closed form: ``r_peak = sqrt(sqrt(1 + 8 zeta^2) - 1)/(2 zeta)`` and ``T(r_peak)``."""
    r = np.sqrt(np.sqrt(1 + 8 * zeta**2) - 1) / (2 * zeta)
    return float(r), float(transmissibility(r, zeta))


def magnification_peak(zeta: float) -> tuple[float, float]:
    """``r = sqrt(1 - 2 zeta^2)``, ``M_max = 1/(2 zeta sqrt(1 - zeta^2))`` (nan above 0.707)."""
    if zeta >= 1 / np.sqrt(2):
        return float("nan"), float("nan")
    return float(np.sqrt(1 - 2 * zeta**2)), float(1 / (2 * zeta * np.sqrt(1 - zeta**2)))


@dataclass(frozen=True)
class SdofCase:
    name: str
    p: Sdof
    wn: float
    zeta: float
    c_cr: float
    wd: float
    poles: np.ndarray
    dc_gain: float
    step: dict  # python-control step_info
    t: np.ndarray
    y: np.ndarray
    w: np.ndarray
    mag: np.ndarray
    phase_deg: np.ndarray
    bandwidth: float  # -3 dB below the DC gain, rad/s


def analyse_case(name: str, p: Sdof, m1: M1) -> SdofCase:
    """Poles, ``damp``, step (python-control ``step_info``) and Bode of one M1 case."""
    G = base_tf(p)
    wn_all, zeta_all, poles = control.damp(G, doprint=False)
    t = np.linspace(0.0, m1.step_t_end, m1.step_n_points)
    y = tf_step([p.c, p.k], [p.m, p.c, p.k], t)
    info = control.step_info(y, T=t, yfinal=float(control.dcgain(G)),
                             SettlingTimeThreshold=0.02, RiseTimeLimits=(0.1, 0.9))
    w = np.geomspace(m1.w_min, m1.w_max, m1.bode_n_points)
    fr = control.frequency_response(G, w)
    mag = np.abs(fr.complex).ravel()
    phase = np.degrees(np.unwrap(np.angle(fr.complex).ravel()))
    # damp() gives w_n and zeta per pole; for an overdamped case (two real poles) those are
    # the poles' magnitudes and 1, so w_n and zeta are taken from their definitions there
    if np.any(np.abs(np.imag(poles)) > 0):
        wn, zeta = float(wn_all[0]), float(zeta_all[0])
    else:
        wn, zeta = float(np.sqrt(p.k / p.m)), float(p.c / (2 * np.sqrt(p.k * p.m)))
    return SdofCase(name=name, p=p, wn=wn, zeta=zeta,
                    c_cr=sdof.critical_damping(p.m, p.k), wd=float(abs(poles[0].imag)),
                    poles=np.asarray(poles), dc_gain=float(control.dcgain(G)), step=info,
                    t=t, y=y, w=w, mag=mag,
                    phase_deg=phase, bandwidth=float(control.bandwidth(G)))


def step_table(cases: list[SdofCase]) -> pd.DataFrame:
    rows = [pd.DataFrame({"case": c.name, "t_s": c.t, "z_over_y": c.y}) for c in cases]
    return pd.concat(rows, ignore_index=True)


def bode_table(cases: list[SdofCase]) -> pd.DataFrame:
    rows = [pd.DataFrame({"case": c.name, "omega_rad_s": c.w, "magnitude": c.mag,
                          "magnitude_dB": 20 * np.log10(c.mag), "phase_deg": c.phase_deg})
            for c in cases]
    return pd.concat(rows, ignore_index=True)


def free_vibration(m1: M1) -> pd.DataFrame:
    """u(t) from u0, v0 for each damping ratio, on the source case's m and k."""
    p = m1.cases["source"]
    t = np.linspace(0.0, m1.free_t_end, m1.free_n_points)
    rows = []
    for z in m1.free_zetas:
        c = 2 * z * np.sqrt(p.k * p.m)
        rows.append(pd.DataFrame({"zeta": z, "t_s": t,
                                  "u_m": sdof.free_response(p.m, c, p.k, m1.u0, m1.v0, t)}))
    return pd.concat(rows, ignore_index=True)


def ratio_curves(m1: M1) -> pd.DataFrame:
    """Magnification and transmissibility against r for each damping ratio."""
    r = np.linspace(0.0, m1.r_max, m1.ratio_n_points)
    rows = []
    for z in m1.ratio_zetas:
        M, T = magnification(r, z), transmissibility(r, z)
        if z == 0:  # mask the undamped curve near r = 1
            M = np.where(m1.zeta0_clip < M, np.nan, M)
            T = np.where(m1.zeta0_clip < T, np.nan, T)
        rows.append(pd.DataFrame({"zeta": z, "r": r, "magnification": M,
                                  "transmissibility": T,
                                  "phase_deg": np.degrees(np.arctan2(2 * z * r, 1 - r**2))}))
    return pd.concat(rows, ignore_index=True)


def road_sine(p: Sdof, sine: SineRoad) -> pd.DataFrame:
    """Steady-state body amplitude and acceleration against speed (road sine, wavelength)."""
    v = sine.speeds_km_h
    wb = rate_constant(sine.wavelength) * v
    H = control.frequency_response(base_tf(p), np.maximum(wb, 1e-12)).complex.ravel()
    H = np.where(wb == 0, 1.0, H)
    amp = np.abs(H) * sine.amplitude
    return pd.DataFrame({"speed_km_h": v, "omega_b_rad_s": wb,
                         "r": wb / np.sqrt(p.k / p.m), "transmissibility": np.abs(H),
                         "body_amplitude_m": amp, "body_acceleration_m_s2": amp * wb**2})


def ode_sine_amplitude(p: Sdof, Y0: float, w: float, n_periods_settle: float = 0.0) -> float:
    """Steady-state amplitude of ``m z'' + c(z'-y') + k(z-y) = 0`` by ODE integration (LSODA)."""
    tau = 1.0 / max(p.c / (2 * p.m), 1e-9)  # decay time of the transient
    t_settle = 25.0 * tau + n_periods_settle
    period = 2 * np.pi / w

    def force(t):
        return np.array([p.c * Y0 * w * np.cos(w * t) + p.k * Y0 * np.sin(w * t)])

    t_eval = np.linspace(t_settle, t_settle + 2 * period, 4001)
    z = mck_ode.integrate([[p.m]], [[p.c]], [[p.k]], force, np.concatenate([[0.0], t_eval]),
                          hmax=period / 20)[0][0, 1:]
    return float((z.max() - z.min()) / 2)


# --------------------------------------------------------------------------- M2c


@dataclass(frozen=True)
class ForcedExample:
    dyn_stiffness: float  # |k - m w^2| (N/m), c = 0 term
    r: float
    wn: float
    receptance: float  # 1/sqrt((k - m w^2)^2 + (c w)^2), m/N
    x: float  # f0 * receptance, m
    f_T: float  # transmitted force amplitude, N
    T_undamped: float  # 1/(r^2 - 1)


def forced_example(p: M2c) -> ForcedExample:
    """The source's undamped magnification/transmissivity example with the inferred f0."""
    dyn = abs(p.k - p.m * p.omega**2)
    den = np.hypot(p.k - p.m * p.omega**2, p.c * p.omega)
    wn = np.sqrt(p.k / p.m)
    r = p.omega / wn
    x = p.f0 / den
    f_T = p.f0 * np.hypot(p.k, p.c * p.omega) / den
    return ForcedExample(dyn_stiffness=float(dyn), r=float(r), wn=float(wn),
                         receptance=float(1 / den), x=float(x), f_T=float(f_T),
                         T_undamped=float(1 / abs(r**2 - 1)))
