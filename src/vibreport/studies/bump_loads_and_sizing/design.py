"""The recommended design (beyond the source): requirements first, then the spring, the damper
and the rod sized to them, and every part checked at the envelope of the simulated bumps.

Requirements (``requirements`` in the config): a ride-frequency band, the static sag as a
fraction of the strut travel, a damping ratio at a reference wheel velocity and the shock
layout (one strut or two). The strut sits at ``beta`` from the vertical; its motion ratio is
``cos beta`` (strut travel = cos beta x wheel travel), so a strut law ``F = k x^m`` acts at the
wheel with ``n_struts k cos^(m+1) beta`` and a damper ``c V^n`` with ``n_struts c cos^(n+1) beta``.

Spring (linear helical, per strut): candidates (d, C, N) of the search grid; the rate must put
the ride frequency (sprung mass on the wheel rate in series with the tyre) inside the band; the
preload gives the target sag; the spring is checked at full strut travel (the largest
compression before the bump stop bottoms): static stress with the Wahl factor, fatigue between top-out and
full travel, the EN 13906-1 minimum coil clearance S_a = (0.0015 D^2/d + 0.1 d) n at full
travel inside the free-length limit. The lightest feasible candidate is the design spring.

Rod: direct stress and column buckling at the design load with the rod's factor of safety;
the column formula is Johnson's parabola below the transition slenderness
``lambda_t = sqrt(2 pi^2 E / S_y)`` of the effective slenderness ``l_e/(k sqrt(C))`` and Euler
above it. Damper piston: the pressure at the simulated peak damper force on the full piston face
against the pressure limit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from . import springs
from .inputs import Inputs

#: EN 13906-1 minimum sum of coil gaps at the largest working deflection (compression springs)
EN_GAP_D2 = 0.0015
EN_GAP_D = 0.1


def en13906_min_clearance(D, d, n):
    """S_a = (0.0015 D^2/d + 0.1 d) n (EN 13906-1 7.2, static and dynamic springs), m."""
    return (EN_GAP_D2 * np.asarray(D) ** 2 / np.asarray(d) + EN_GAP_D * np.asarray(d)) * n


def surge_frequency(d, D, n, G: float, density: float):
    """First natural frequency of a spring fixed at both ends: d/(2 pi n D^2) sqrt(G/(2 rho))."""
    return np.asarray(d) / (2 * math.pi * np.asarray(n) * np.asarray(D) ** 2) * math.sqrt(
        G / (2 * density))


def zimmerli_gerber_fos(tau_m, tau_a, S_ut: float, S_sa: float = 241e6, S_sm: float = 379e6):
    """Fatigue factor on the Gerber line through Zimmerli's unpeened data (S_sa 241 MPa at
    S_sm 379 MPa; Shigley 10-28), S_su = 0.67 S_ut, load line through the origin of
    (tau_m, tau_a) with its slope r = tau_a/tau_m (Shigley eq. 10-42)."""
    S_su = 0.67 * S_ut
    S_se = S_sa / (1 - (S_sm / S_su) ** 2)
    tau_m, tau_a = np.asarray(tau_m, dtype=float), np.asarray(tau_a, dtype=float)
    r = tau_a / tau_m
    S_a = r**2 * S_su**2 / (2 * S_se) * (-1 + np.sqrt(1 + (2 * S_se / (r * S_su)) ** 2))
    return S_a / tau_a


# ----------------------------------------------------------------------------- rod


def effective_slenderness(l_e: float, d, C_end: float):
    """l_e / (k sqrt(C)), k = d/4: the slenderness of the equivalent pinned column."""
    return l_e / (np.asarray(d) / 4) / math.sqrt(C_end)


def transition_slenderness(E: float, S_y: float) -> float:
    """Euler-Johnson transition sqrt(2 pi^2 E/S_y): Johnson below, Euler above."""
    return math.sqrt(2 * math.pi**2 * E / S_y)


def column_load(d, l_e: float, C_end: float, E: float, S_y: float):
    """Critical load of a solid round rod: Johnson below the transition, Euler above, N."""
    d = np.asarray(d, dtype=float)
    A = math.pi * d**2 / 4
    lam = effective_slenderness(l_e, d, C_end)
    johnson = A * (S_y - (S_y * lam / (2 * math.pi)) ** 2 / E)
    euler = A * math.pi**2 * E / lam**2
    return np.where(lam < transition_slenderness(E, S_y), johnson, euler)


def column_diameter(P: float, l_e: float, C_end: float, E: float, S_y: float) -> float:
    """Smallest rod with column_load = P (closed forms of Johnson and Euler), m."""
    # Johnson: pi/4 (S_y d^2 - S_y^2 4 l_e^2/(pi^2 E C)) = P
    d_j = math.sqrt((4 * P / math.pi + S_y**2 * 4 * l_e**2 / (math.pi**2 * E * C_end)) / S_y)
    if effective_slenderness(l_e, d_j, C_end) < transition_slenderness(E, S_y):
        return d_j
    return (64 * P * l_e**2 / (C_end * math.pi**3 * E)) ** 0.25


def column_method(d: float, l_e: float, C_end: float, E: float, S_y: float) -> str:
    lam = float(effective_slenderness(l_e, d, C_end))
    return "Johnson" if lam < transition_slenderness(E, S_y) else "Euler"


def round_up(x: float, step: float) -> float:
    """x rounded up to a whole multiple of step (with a 1e-9 relative guard)."""
    return step * math.ceil(x / step * (1 - 1e-9))


# ----------------------------------------------------------------------------- requirements


@dataclass(frozen=True)
class Layout:
    beta: float  #: strut angle from the vertical, rad
    n_struts: int
    m_s: float  #: sprung mass on the rear wheel (all struts), kg
    m_u: float
    k_t: float
    g: float
    stroke: float  #: strut travel from top-out to bump, m

    @property
    def cos(self) -> float:
        return math.cos(self.beta)

    @property
    def P_static(self) -> float:
        """Static force per strut, N."""
        return self.m_s * self.g / (self.n_struts * self.cos)

    def wheel_coefficient(self, coef: float, exponent: float) -> float:
        """A strut law coef x^exponent seen at the wheel: n_struts coef cos^(exponent+1) beta."""
        return self.n_struts * coef * self.cos ** (exponent + 1)

    def ride_frequency(self, k_strut):
        """Ride frequency (Hz) of a linear strut rate: wheel rate in series with the tyre."""
        k_w = self.wheel_coefficient(1.0, 1.0) * np.asarray(k_strut)
        k_r = k_w * self.k_t / (k_w + self.k_t)
        return np.sqrt(k_r / self.m_s) / (2 * math.pi)

    def strut_rate_for(self, f: float) -> float:
        """Inverse of :meth:`ride_frequency`, N/m (inf if the tyre alone is too soft)."""
        k_r = self.m_s * (2 * math.pi * f) ** 2
        if k_r >= self.k_t:
            return math.inf
        return k_r * self.k_t / (self.k_t - k_r) / self.wheel_coefficient(1.0, 1.0)


def layout(inp: Inputs, m_rear: float) -> Layout:
    q = inp.quarter_car
    return Layout(beta=inp.strut.beta, n_struts=inp.requirements.n_struts, m_s=m_rear - q.m_u,
                  m_u=q.m_u, k_t=q.k_t, g=inp.vehicle.g, stroke=inp.damper.stroke)


def design_damper_coefficient(inp: Inputs, lay: Layout, k_strut: float) -> float:
    """C_d per strut (N (s/m)^n) whose secant rate at the reference wheel velocity gives the
    target damping ratio: n_struts C_d cos^(n+1) beta V_ref^(n-1) = 2 zeta sqrt(k_w m_s)."""
    req, n = inp.requirements, inp.damper.n
    k_w = lay.wheel_coefficient(k_strut, 1.0)
    c_wheel = 2 * req.damping_ratio * math.sqrt(k_w * lay.m_s)
    return c_wheel * req.V_ref ** (1 - n) / lay.wheel_coefficient(1.0, n)


# ----------------------------------------------------------------------------- spring search


def spring_search(inp: Inputs, lay: Layout) -> pd.DataFrame:
    """Every (d, C, N) candidate with the requirement checks (vectorised), one row each."""
    sr, a, req = inp.search, inp.assumed, inp.requirements
    G = inp.spring.G
    dd, CC, NN = np.meshgrid(sr.d, sr.indices, sr.turns.astype(float), indexing="ij")
    dd, CC, NN = dd.ravel(), CC.ravel(), NN.ravel()
    D = CC * dd
    k = springs.spring_rate(G, dd, D, NN)
    f = lay.ride_frequency(k)
    x_sag = req.sag_fraction * lay.stroke
    P0 = np.maximum(lay.P_static - k * x_sag, 0.0)  # preload at top-out
    x_static = (lay.P_static - P0) / k  # strut compression from top-out at rest
    x_pre = P0 / k
    P_full = P0 + k * lay.stroke  # at full strut travel
    s_max = x_pre + lay.stroke  # spring deflection from free length at full travel
    Kw, Ks = springs.wahl_factor(CC), springs.shear_factor(CC)
    S_sy, S_se = a.ssy_ratio * a.S_ut, a.sse_ratio * a.S_ut
    tau_full = Kw * springs.nominal_shear(P_full, D, dd)
    tau_m, tau_a = springs.fatigue_stresses(P0, P_full, D, dd, Ks, Kw)
    fs = springs.fatigue_fos(tau_m, tau_a, S_se, S_sy, halve=True)
    with np.errstate(divide="ignore", invalid="ignore"):
        fs_z = np.where(tau_a > 0, zimmerli_gerber_fos(np.maximum(tau_m, 1e-30), tau_a, a.S_ut),
                        np.inf)
    S_a = en13906_min_clearance(D, dd, NN)
    L_solid = (NN + 2) * dd  # closed and ground ends: n + 2 total turns
    L0 = L_solid + S_a + s_max
    tau_solid = Kw * springs.nominal_shear(k * (L0 - L_solid), D, dd)  # if it ever goes solid
    mass = sr.density * (math.pi * dd**2 / 4) * math.pi * D * (NN + 2)
    df = pd.DataFrame({
        "wire_diameter_m": dd, "spring_index": CC, "active_turns": NN.astype(int),
        "mean_diameter_m": D, "outer_diameter_m": D + dd, "rate_N_m": k,
        "ride_frequency_Hz": f, "preload_N": P0, "static_compression_m": x_static,
        "force_full_travel_N": P_full, "tau_full_travel_Pa": tau_full,
        "static_fos": S_sy / tau_full, "tau_m_Pa": tau_m, "tau_a_Pa": tau_a,
        "fatigue_fos": fs, "fatigue_fos_zimmerli_gerber": fs_z,
        "tau_solid_Pa": tau_solid, "static_fos_at_solid": S_sy / tau_solid,
        "en13906_clearance_m": S_a, "solid_length_m": L_solid, "free_length_m": L0,
        "installed_length_m": L0 - x_pre, "slenderness_L0_over_D": L0 / D,
        "surge_frequency_Hz": surge_frequency(dd, D, NN, G, sr.density), "mass_kg": mass,
    })
    lo, hi = req.ride_frequency
    df["ride_frequency_ok"] = (f >= lo) & (f <= hi)
    df["sag_ok"] = x_static <= lay.stroke - req.bump_stop_length
    df["static_ok"] = df["static_fos"] >= sr.static_factor
    df["fatigue_ok"] = df["fatigue_fos"] >= sr.fatigue_factor
    df["installed_length_ok"] = L0 - x_pre <= sr.installed_length_max
    checks = ["ride_frequency_ok", "sag_ok", "static_ok", "fatigue_ok", "installed_length_ok"]
    df["feasible"] = df[checks].all(axis=1)
    df["first_failed_check"] = [next((c[:-3] for c in checks if not row[c]), "none")
                                for row in df[checks].to_dict(orient="records")]
    lightest = np.zeros(len(df), dtype=bool)
    if df["feasible"].any():
        lightest[int(df["mass_kg"].where(df["feasible"]).idxmin())] = True
    df["lightest_feasible"] = lightest
    return df


SPRING_CHECKS = ("ride_frequency", "sag", "static", "fatigue", "installed_length")


# ----------------------------------------------------------------------------- envelope checks


@dataclass(frozen=True)
class Design:
    spring: dict  #: the row of the search
    C_d: float  #: per strut, N (s/m)^n
    d_rod: float  #: m
    d_piston: float  #: m
    F_design: float  #: envelope of the simulated peak strut forces, N
    dynamic_factor: float  #: F_design / static strut force
    envelope_case: str
    envelope_over_survived: bool  #: the envelope excludes the bottomed cases
    F_damper_peak: float
    V_damper_peak: float
    checks: pd.DataFrame  #: per case and check: value, limit, margin, passed
    survived: list  #: case labels without a failed check
    not_survived: list  #: (case, failed checks)


def design_variant(inp: Inputs, lay: Layout, spring: dict, C_d: float):
    """The recommended suspension for the quarter car: linear spring with its preload, the
    design damper, a quadratic bump stop over the last bump_stop_length of the travel (its
    force at full travel bump_stop_force_factor x the static strut force) and a linear
    top-out stop (rate top_out_rate_factor x the spring rate)."""
    from .quarter_car import Variant

    req = inp.requirements
    k = float(spring["rate_N_m"])
    x_pre = float(spring["preload_N"]) / k
    L = req.bump_stop_length
    return Variant("design_linear", "design", k, 1.0, C_d, lay.n_struts,
                   s_bs=x_pre + lay.stroke - L, k_bs=req.bump_stop_force_factor * lay.P_static
                   / L**2, s_to=x_pre, k_to=req.top_out_rate_factor * k)


CASE_WORDS = {"square_edge": "square edge", "raised_cosine": "raised cosine",
              "irc_circular": "IRC circular hump"}


def case_label(profile: str, speed: float) -> str:
    return f"{CASE_WORDS.get(profile, profile.replace('_', ' '))} at {3.6 * speed:.3g} km/h"


def evaluate(inp: Inputs, lay: Layout, spring: dict, C_d: float, runs: list) -> Design:
    """Size the rod and the piston to the envelope and check every case.

    ``runs``: (profile, speed, QuarterCarRun) of the design's cases. Strut quantities: force =
    vertical suspension force/(n_struts cos beta), compression = vertical deflection x cos beta.
    """
    rod, dp, a = inp.rod, inp.damper, inp.assumed
    S_y = a.cocr_yield[0]  # the low end of the assumed range: conservative
    c = lay.cos * lay.n_struts
    k = spring["rate_N_m"]
    x_pre = spring["preload_N"] / k
    peaks = []
    for prof, v, run in runs:
        peaks.append({
            "case": case_label(prof, v), "profile": prof, "speed_m_s": v,
            "F_strut": run.peak_F_susp / c, "F_damper": run.peak_damper_force / c,
            "V_damper": run.peak_damper_velocity * lay.cos,
            "x_max": run.peak_spring_deflection * lay.cos - x_pre,
            "x_min": run.min_spring_deflection * lay.cos - x_pre})
    pk = pd.DataFrame(peaks)
    # the envelope of the cases the strut travel survives (beyond a bottomed bump stop the
    # model has no force); all cases if none survives
    keep = pk["x_max"] <= lay.stroke * (1 + 1e-12)
    env = pk[keep] if keep.any() else pk
    i_env = int(env["F_strut"].idxmax())
    F_env = float(pk["F_strut"].iloc[i_env])
    F_d_env = float(env["F_damper"].max())
    d_rod = max(rod.d_adopted, round_up(max(
        math.sqrt(4 * rod.n_s * F_env / (math.pi * rod.allowable)),
        column_diameter(rod.n_s * F_env, rod.l_e, rod.C_end, rod.E, S_y)), 0.5e-3))
    d_piston = max(2 * dp.r_piston, round_up(math.sqrt(4 * F_d_env / (math.pi * dp.p_limit)),
                                             1e-3))
    A_rod, A_p = math.pi * d_rod**2 / 4, math.pi * d_piston**2 / 4
    P_cr = float(column_load(d_rod, rod.l_e, rod.C_end, rod.E, S_y))
    rows = []
    for p in peaks:
        for check, value, limit, unit, sense in (
                ("strut travel (bump stop not bottomed)", p["x_max"], lay.stroke, "m", "max"),
                ("rod direct stress x safety factor", rod.n_s * p["F_strut"] / A_rod,
                 rod.allowable, "Pa", "max"),
                ("rod column load / safety factor", rod.n_s * p["F_strut"], P_cr, "N", "max"),
                ("damper piston pressure", p["F_damper"] / A_p, dp.p_limit, "Pa", "max")):
            rows.append({"case": p["case"], "profile": p["profile"], "speed_m_s": p["speed_m_s"],
                         "check": check, "value": value, "limit": limit, "unit": unit,
                         "margin": limit / value if value > 0 else np.finfo(float).max,
                         "passed": bool(value <= limit * (1 + 1e-12))})
        rows.append({"case": p["case"], "profile": p["profile"], "speed_m_s": p["speed_m_s"],
                     "check": "top-out stop engaged (information)", "value": -p["x_min"],
                     "limit": 0.0, "unit": "m", "margin": p["x_min"] / lay.stroke,
                     "passed": bool(p["x_min"] >= 0)})
    ch = pd.DataFrame(rows)
    big = np.finfo(float).max
    ch["margin"] = ch["margin"].clip(upper=big)
    survival = ch[ch["check"] != "top-out stop engaged (information)"]
    failed = survival[~survival["passed"]]
    not_survived = [(case, list(g["check"])) for case, g in failed.groupby("case", sort=False)]
    survived = [p["case"] for p in peaks if p["case"] not in set(failed["case"])]
    return Design(spring=spring, C_d=C_d, d_rod=d_rod, d_piston=d_piston, F_design=F_env,
                  dynamic_factor=F_env / lay.P_static, envelope_case=peaks[i_env]["case"],
                  envelope_over_survived=bool(keep.any() and not keep.all()),
                  F_damper_peak=F_d_env, V_damper_peak=float(pk["V_damper"].max()), checks=ch,
                  survived=survived, not_survived=not_survived)


def index_range_table(inp: Inputs, P_max: float) -> pd.DataFrame:
    """The source's wire under the corrected load over the index range: static factor with the
    slip-corrected strength (the reversed static verdict depends on the assumed index)."""
    sp = inp.spring
    C = np.arange(4.0, 12.0 + 1e-9, 1.0)
    K = springs.wahl_factor(C)
    tau = K * springs.nominal_shear(P_max, C * sp.d, sp.d)
    S_s = sp.S_s_source / sp.slip
    return pd.DataFrame({"spring_index": C, "wahl_factor": K, "tau_Pa": tau,
                         "static_fos": S_s / tau, "safe": S_s / tau >= 1.0})
