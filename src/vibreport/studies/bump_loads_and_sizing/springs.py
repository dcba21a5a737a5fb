"""Helical springs: the cubic law, Wahl factor, the source's diameter rule, static and fatigue
checks, and a design search under the corrected load (spec 2.5, 2.7-2.9, 7.5).

SI inside (N, m, Pa). The one exception is :func:`static_stress_source_d2`, the
source's ``K 8 P D/(pi d^2)``, which is evaluated in N and mm on purpose: its
printed value (338 746.9 "MPa") only exists in those units; its dimension is N/mm.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np
import pandas as pd


class WahlValidityWarning(UserWarning):
    """A spring index outside the range 4 <= C <= 12 the Wahl factor is meant for."""


# ----------------------------------------------------------------------------- laws


def cubic_deflection(F, k3: float, m: float = 3.0):
    """delta(F) of F = k3 delta^m, m."""
    return (np.asarray(F, float) / k3) ** (1.0 / m)


def secant_rate(F, k3: float, m: float = 3.0):
    return np.asarray(F, float) / cubic_deflection(F, k3, m)


def tangent_rate(F, k3: float, m: float = 3.0):
    delta = cubic_deflection(F, k3, m)
    return m * k3 * delta ** (m - 1)


def wahl_factor(C, *, strict: bool = True, warn: bool = False):
    """K_W = (4C - 1)/(4C - 4) + 0.615/C.

    The formula is defined for C > 1 and meant for 4 <= C <= 12. With
    ``strict`` a C <= 1 raises ValueError; otherwise the formula's (meaningless)
    value is returned so that a source's use of it can be shown and flagged.
    """
    C = np.asarray(C, dtype=float)
    if strict and np.any(C <= 1.0):
        raise ValueError(f"Wahl factor undefined for spring index C <= 1 (got {C})")
    if warn and np.any((C < 4.0) | (C > 12.0)):
        warnings.warn(f"spring index {C} outside 4 <= C <= 12", WahlValidityWarning,
                      stacklevel=2)
    with np.errstate(divide="ignore", invalid="ignore"):
        return (4 * C - 1) / (4 * C - 4) + 0.615 / C


def shear_factor(C):
    """Direct-shear factor K_s = 1 + 0.5/C."""
    return 1.0 + 0.5 / np.asarray(C, dtype=float)


def wahl_validity(C: float) -> str:
    """'valid', 'outside 4..12' or 'invalid (C <= 1)'."""
    if C <= 1.0:
        return "invalid (C <= 1)"
    if C < 4.0 or C > 12.0:
        return "outside 4 <= C <= 12"
    return "valid"


def spring_rate(G: float, d, D, N):
    """k = G d^4 / (8 D^3 N), N/m."""
    return G * np.asarray(d) ** 4 / (8 * np.asarray(D) ** 3 * np.asarray(N))


def mean_diameter_for_rate(G: float, d: float, N: float, k):
    """Inverse of :func:`spring_rate`: D = (G d^4/(8 N k))^(1/3), m."""
    return (G * d**4 / (8 * N * np.asarray(k))) ** (1.0 / 3.0)


def nominal_shear(P, D, d):
    """8 P D/(pi d^3), Pa."""
    return 8 * np.asarray(P) * np.asarray(D) / (math.pi * np.asarray(d) ** 3)


def static_stress_source_d2(K: float, P: float, D_m: float, d_m: float) -> float:
    """The source's K 8 P D/(pi d^2) evaluated in N and mm: value in N/mm (not a stress)."""
    D_mm, d_mm = 1000 * D_m, 1000 * d_m
    return K * 8 * P * D_mm / (math.pi * d_mm**2)


# ----------------------------------------------------------------------------- 2.7 rule


@dataclass(frozen=True)
class DiameterRule:
    P: np.ndarray  #: load levels, N
    delta: np.ndarray  #: cubic-law deflection, m
    k_sec: np.ndarray  #: secant rate, N/m
    D: np.ndarray  #: mean diameter of a whole N-turn spring of that rate, m
    C: np.ndarray  #: index D/d


def diameter_rule(P_min: float, P_max: float, steps: int, k3: float, m: float, G: float,
                  d: float, N: int) -> DiameterRule:
    """The recovered generator of the source's five diameters (spec 2.7)."""
    P = np.linspace(P_min, P_max, steps)
    delta = cubic_deflection(P, k3, m)
    k_sec = P / delta
    D = mean_diameter_for_rate(G, d, N, k_sec)
    return DiameterRule(P, delta, k_sec, D, D / d)


def progressive_series_diameters(P, k3: float, m: float, G: float, d: float) -> np.ndarray:
    """Textbook progressive spring: one turn per load level, turns in series closing in order.

    Between levels j and j+1 the turns j..N are open, so the compliance is
    ``sum_{i>=j} 8 D_i^3/(G d^4)``; matching it to the cubic law's tangent rate
    ``3 k3 delta_j^2`` at each level gives each turn's compliance as the difference of
    consecutive compliances, hence ``D_i``. NaN where the law cannot be matched
    (a negative turn compliance).
    """
    k_t = tangent_rate(P, k3, m)
    c = 1.0 / k_t
    a = np.append(c[:-1] - c[1:], c[-1])  # compliance of each turn, m/N
    with np.errstate(invalid="ignore"):
        return np.where(a > 0, np.cbrt(a * G * d**4 / 8), np.nan)


# ----------------------------------------------------------------------------- 2.9 fatigue


def fatigue_fos(tau_m, tau_a, S_se: float, S_sy: float, halve: bool = True):
    """f_s of the line tau_a/(S_sy/f_s - tau_m) = S/(S_sy - S), S = S_se/2 (or S_se if not halve)."""
    S = S_se / 2 if halve else S_se
    return S_sy / (np.asarray(tau_m) + np.asarray(tau_a) * (S_sy - S) / S)


def fatigue_stresses(P_min: float, P_max: float, D: float, d: float, Ks: float, K: float):
    """(tau_m, tau_a) with tau_m = K_s 8 P_m D/(pi d^3), tau_a = K 8 P_a D/(pi d^3), Pa."""
    P_m, P_a = (P_max + P_min) / 2, (P_max - P_min) / 2
    return Ks * nominal_shear(P_m, D, d), K * nominal_shear(P_a, D, d)


# ----------------------------------------------------------------------------- 7.5 search


@dataclass(frozen=True)
class SearchSpec:
    P_min: float
    P_max: float
    stroke: float
    G: float
    S_sy: float
    S_se: float
    density: float
    free_length_max: float
    clash: float
    rate_max_factor: float
    static_factor: float
    fatigue_factor: float


def design_search(spec: SearchSpec, d: np.ndarray, C: np.ndarray, N: np.ndarray) -> pd.DataFrame:
    """Every (d, C, N) candidate with its checks (vectorised), one row each.

    Rate window: P_max/stroke <= k <= rate_max_factor P_max/stroke (the working load
    fits the stroke without an over-stiff spring). Static: K_W 8 P_max D/(pi d^3) <=
    S_sy/static_factor. Fatigue: the S_se/2 line, f_s >= fatigue_factor. Solid length:
    free length = solid height (N + 2) d + (1 + clash) delta(P_max) <= free_length_max.
    """
    dd, CC, NN = np.meshgrid(d, C, N, indexing="ij")
    dd, CC, NN = dd.ravel(), CC.ravel(), NN.ravel().astype(float)
    D = CC * dd
    k = spring_rate(spec.G, dd, D, NN)
    Kw = wahl_factor(CC)
    Ks = shear_factor(CC)
    tau_max = Kw * nominal_shear(spec.P_max, D, dd)
    tau_m, tau_a = fatigue_stresses(spec.P_min, spec.P_max, D, dd, Ks, Kw)
    fs = fatigue_fos(tau_m, tau_a, spec.S_se, spec.S_sy, halve=True)
    delta_max = spec.P_max / k
    solid = (NN + 2) * dd
    free = solid + (1 + spec.clash) * delta_max
    k_lo = spec.P_max / spec.stroke
    mass = spec.density * (math.pi * dd**2 / 4) * math.pi * D * (NN + 2)
    df = pd.DataFrame({
        "wire_diameter_m": dd, "spring_index": CC, "active_turns": NN.astype(int),
        "mean_diameter_m": D, "rate_N_m": k, "deflection_at_P_max_m": delta_max,
        "tau_max_Pa": tau_max, "static_fos": spec.S_sy / tau_max,
        "tau_m_Pa": tau_m, "tau_a_Pa": tau_a, "fatigue_fos": fs,
        "solid_length_m": solid, "free_length_m": free, "mass_kg": mass,
    })
    df["rate_ok"] = (k >= k_lo) & (k <= spec.rate_max_factor * k_lo)
    df["static_ok"] = df["static_fos"] >= spec.static_factor
    df["fatigue_ok"] = df["fatigue_fos"] >= spec.fatigue_factor
    df["solid_length_ok"] = free <= spec.free_length_max
    df["feasible"] = df["rate_ok"] & df["static_ok"] & df["fatigue_ok"] & df["solid_length_ok"]
    lightest = np.zeros(len(df), dtype=bool)
    if df["feasible"].any():
        lightest[int(df["mass_kg"].where(df["feasible"]).idxmin())] = True
    df["lightest_feasible"] = lightest
    return df
