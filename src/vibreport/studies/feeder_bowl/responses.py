"""feeder_bowl responses: theta(t) on the source's grid, the frequency response, the design
chart data and the start-up transient (pure functions returning tables; they draw nothing)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from vibreport.numerics import sdof

from .inputs import Frf, Inputs, TimeResponse
from .model import Params, PlateSet, SearchResult, find_set


def figure_grid(tr: TimeResponse) -> np.ndarray:
    """The source's time grid ``t_i = t_start + i dt`` (the code: (i-1)/10000, i = 1..501), s."""
    return tr.t_start_s + tr.t_step_s * np.arange(tr.n_points)


def plotted(theta: float, omega: float, t: np.ndarray, waveform: str) -> np.ndarray:
    """The source's figure curve (eq. 15 as plotted): ``Theta sin(omega t)`` or ``cos``."""
    return theta * (np.sin(omega * t) if waveform == "sin" else np.cos(omega * t))


def fig3_fig4_table(p: Params, confs: dict[str, PlateSet], t: np.ndarray,
                    wf: str) -> pd.DataFrame:
    """theta(t) of the original and the redesign on the source code's grid (Figs. 3 and 4)."""
    rows = []
    for name in ("original", "redesign"):
        s = confs[name]
        rows += [{"configuration": name, "n_thick": s.n_thick, "n_thin": s.n_thin, "t_s": ti,
                  "theta_rad": th} for ti, th in zip(t, plotted(s.theta, p.omega, t, wf),
                                                     strict=True)]
    return pd.DataFrame(rows)


def named_sets_table(p: Params, confs: dict[str, PlateSet], t: np.ndarray,
                     wf: str) -> pd.DataFrame:
    """theta(t) of every named plate set on the source's grid."""
    rows = []
    for name, s in confs.items():
        rows += [{"configuration": name, "set": s.label, "t_s": ti, "theta_rad": th}
                 for ti, th in zip(t, plotted(s.theta, p.omega, t, wf), strict=True)]
    return pd.DataFrame(rows)


def frf_sets(res: SearchResult, confs: dict[str, PlateSet]) -> list[PlateSet]:
    """Candidate sets shown in the frequency response: named sets, picks, and the 6+0/5+0 pair."""
    want = [(c.n_thick, c.n_thin) for c in confs.values()]
    for pick in (res.best, res.best_margin):
        if pick:
            want.append((pick.n_thick, pick.n_thin))
            if pick.n_thin:
                want.append((pick.n_thick, 0))
    seen, out = set(), []
    for key in want:
        s = find_set(res.sets, *key)
        if s is not None and key not in seen:
            seen.add(key)
            out.append(s)
    return sorted(out, key=lambda s: -s.k_total)



def frf_table(p: Params, fr: Frf, z_frf: float, cands: list[PlateSet]) -> pd.DataFrame:
    """Steady amplitude against drive frequency, with the air damping and with ``z_frf``."""
    f = np.linspace(fr.f_min_Hz, fr.f_max_Hz, fr.n_points)
    w = 2 * math.pi * f
    rows = []
    for s in cands:
        M0 = p.M0  # the moment does not depend on the frequency in either reading
        h_air = np.abs(sdof.receptance(p.I_O, p.c_air, s.k_eq, w)) * M0
        c_s = 2 * z_frf * p.I_O * s.omega_n
        h_s = np.abs(sdof.receptance(p.I_O, c_s + p.c_air, s.k_eq, w)) * M0
        for fi, a, b in zip(f, h_air, h_s, strict=True):
            rows.append({"set": s.label, "f_Hz": fi, "theta_air_rad": a, "theta_zeta_rad": b})
    return pd.DataFrame(rows)


def design_chart_table(p: Params, res: SearchResult) -> pd.DataFrame:
    """Theta and the signed dynamic stiffness (k_eq - I_O omega^2)/M0 of every set."""
    return pd.DataFrame([{"set": s.label, "k_total_N_m": s.k_total, "theta_rad": s.theta,
                          "dynamic_stiffness_per_M0_1_rad": (s.k_eq - p.I_O * p.omega**2) / p.M0,
                          "margin": s.margin, "within_limit": s.within_limit,
                          "above_resonance": s.above_resonance} for s in res.sets])


# ---------------------------------------------------------------------------- start-up


@dataclass(frozen=True)
class StartupPeak:
    """Largest |theta| of the response from rest, rad, and when it occurs, s."""

    label: str
    zeta: float
    peak: float
    t_peak: float


def startup_response(p: Params, s: PlateSet, zeta: float, t: np.ndarray,
                     waveform: str) -> np.ndarray:
    """Response from rest with air damping plus structural ratio ``zeta``, rad."""
    c = p.c_air + 2.0 * zeta * p.I_O * s.omega_n
    return sdof.harmonic_response_from_rest(p.I_O, c, s.k_eq, p.M0, p.omega, t, waveform)



@dataclass(frozen=True)
class Startup:
    """The start-up transient of one set: the response table, its peaks and their table."""

    cases: list[tuple[str, float]]  #: (label, structural zeta)
    table: pd.DataFrame
    peaks: list[StartupPeak]
    peak_table: pd.DataFrame
    results: dict[str, Any]


def startup(inp: Inputs, p: Params, s: PlateSet) -> Startup:
    """Start-up transient of the chosen set from rest (undamped and assumed damping)."""
    tr = inp.time_response
    wf = inp.excitation.forcing_waveform
    zs = inp.assumed_not_from_source.zeta_startup
    t = np.arange(0.0, tr.startup_t_end_s + tr.t_step_s / 2, tr.t_step_s)
    t_fine = np.linspace(0.0, tr.startup_t_end_s, 50 * len(t) + 1)
    cases = [("undamped (air only)", 0.0)] + [(f"zeta = {z:g} (assumed)", z) for z in zs]
    rows, peaks = [], []
    for label, z in cases:
        th = startup_response(p, s, z, t, wf)
        rows += [{"case": label, "zeta": z, "t_s": ti, "theta_rad": v}
                 for ti, v in zip(t, th, strict=True)]
        fine = np.abs(startup_response(p, s, z, t_fine, wf))
        i = int(np.argmax(fine))
        peaks.append(StartupPeak(label, z, float(fine[i]), float(t_fine[i])))
    pk = pd.DataFrame([{"case": q.label, "zeta": q.zeta, "peak_rad": q.peak,
                        "peak_over_Theta": q.peak / s.theta, "t_peak_s": q.t_peak,
                        "decay_time_s": (1 / (q.zeta * s.omega_n) if q.zeta else
                                         1 / (s.zeta_air * s.omega_n)),
                        "exceeds_limit": q.peak > p.theta_max} for q in peaks])
    results = {"set": s.label, "waveform": wf,
               "bound_cos_rad": 2 * s.theta, "bound_sin_rad": s.theta * (1 + s.beta),
               "peaks": [{"case": q.label, "zeta": q.zeta, "peak_rad": q.peak,
                          "t_peak_s": q.t_peak, "ratio": q.peak / s.theta} for q in peaks]}
    return Startup(cases, pd.DataFrame(rows), peaks, pk, results)
