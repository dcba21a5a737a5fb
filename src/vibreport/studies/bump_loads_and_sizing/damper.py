"""The non-linear damper: C_d, piston kinematics, the valve table, the CFD force and the C_f fit
(spec 2.10-2.14, 7.6). SI units; the one mixed-unit reading of eq. (3.24) is named as such.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd


def damping_coefficient(F_max: float, V_max: float, n: float) -> float:
    """C_d = F_max / V_max^n, N (s/m)^n."""
    return F_max / V_max**n


def travel_time(coef: float, u: float, s: float) -> float:
    """Positive root of coef t^2 + u t - s = 0 (accelerating piston), s."""
    return (-u + math.sqrt(u**2 + 4 * coef * s)) / (2 * coef)


def decelerating_stop(a: float, u: float, s: float) -> dict[str, float]:
    """A piston decelerated at a from u: discriminant of -a/2 t^2 + u t - s, stop time, distance."""
    return {"discriminant": u**2 - 2 * a * s, "stop_time_s": u / a,
            "stop_distance_m": u**2 / (2 * a)}


# ----------------------------------------------------------------------------- 2.12 valve table


@dataclass(frozen=True)
class ValveTable:
    i: np.ndarray
    F: np.ndarray
    V: np.ndarray
    s: np.ndarray
    D_generator: np.ndarray
    D_mixed: np.ndarray
    D_textbook: np.ndarray
    dp_textbook: np.ndarray
    jet_velocity: np.ndarray
    K_v: float
    K_v_mixed: float


def level_forces(F_max: float, levels: int) -> np.ndarray:
    """F_i = F_max (1 - i/levels), i = 0..levels-1."""
    return F_max * (1 - np.arange(levels) / levels)


def level_velocities(F, C_d: float, n: float) -> np.ndarray:
    """V_i = (F_i/C_d)^(1/n)."""
    return (np.asarray(F) / C_d) ** (1.0 / n)


def valve_constant_anchor(D0: float, V0: float) -> float:
    """K_v = A0^2/V0 with A0 = pi D0^2/4 (the anchor at Table 3.1's first row), m^3 s."""
    return (math.pi * D0**2 / 4) ** 2 / V0


def valve_constant_mixed(A_rod: float, C_d: float) -> float:
    """The closest reading of eq. (3.24): A[mm^2] = sqrt(2 A_rod[mm^2]^3 V / C_d), as m^3 s.

    Dimensionally meaningless (no density, mm mixed with m); shown as the diagnosis.
    """
    A_rod_mm2 = A_rod * 1e6
    return 2 * A_rod_mm2**3 / C_d * 1e-12  # mm^4 -> m^4


def diameter_from_area(A):
    return np.sqrt(4 * np.asarray(A) / math.pi)


def textbook_valve(V, C_d: float, n: float, A_p: float, rho: float, Cq: float):
    """Ideal orifice fed by the piston area: (D_v, dp, v_jet) for F = C_d V^n."""
    V = np.asarray(V, float)
    dp = C_d * V**n / A_p
    vj = np.sqrt(2 * dp / rho)
    A_v = A_p * V / (Cq * vj)
    return diameter_from_area(A_v), dp, vj


def jet_velocity(dp: float, rho: float) -> float:
    return math.sqrt(2 * dp / rho)


def valve_table(F_max: float, C_d: float, n: float, levels: int, s_coef: float, s_power: float,
                D0: float, V0: float, A_rod: float, A_p: float, rho: float,
                Cq: float) -> ValveTable:
    """Table 3.1 regenerated: the generator, the mixed-unit reading and the textbook sizing."""
    i = np.arange(levels)
    F = level_forces(F_max, levels)
    V = level_velocities(F, C_d, n)
    K_v = valve_constant_anchor(D0, V0)
    K_m = valve_constant_mixed(A_rod, C_d)
    D_t, dp, vj = textbook_valve(V, C_d, n, A_p, rho, Cq)
    return ValveTable(i=i, F=F, V=V, s=s_coef * i.astype(float) ** s_power,
                      D_generator=diameter_from_area(np.sqrt(K_v * V)),
                      D_mixed=diameter_from_area(np.sqrt(K_m * V)), D_textbook=D_t,
                      dp_textbook=dp, jet_velocity=vj, K_v=K_v, K_v_mixed=K_m)


# ----------------------------------------------------------------------------- 2.13/2.14 CFD


def cfd_force(p1: float, p2: float, r_piston: float) -> float:
    """(p1 - p2) pi r_p^2 over the full piston face, N."""
    return (p1 - p2) * math.pi * r_piston**2


def cfd_force_rod_variants(p1: float, p2: float, r_piston: float, d_rod: float) -> dict:
    A_rod = math.pi * d_rod**2 / 4
    F = cfd_force(p1, p2, r_piston)
    return {"rod_on_low_side": F + p2 * A_rod, "rod_on_high_side": F - p1 * A_rod}


@dataclass(frozen=True)
class PowerFit:
    A: float  #: prefactor, N (s/m)^b
    b: float  #: exponent
    r2_log: float  #: R^2 in log space


def fit_loglog(V, F) -> PowerFit:
    """Ordinary least squares of ln F = ln A + b ln V."""
    x, y = np.log(np.asarray(V, float)), np.log(np.asarray(F, float))
    X = np.column_stack([np.ones_like(x), x])
    (lnA, b), *_ = np.linalg.lstsq(X, y, rcond=None)
    res = y - (lnA + b * x)
    r2 = 1 - float(res @ res) / float(((y - y.mean()) ** 2).sum())
    return PowerFit(float(math.exp(lnA)), float(b), r2)


def fit_fixed_ls(V, F, n: float) -> float:
    """Least squares of F = A V^n through the origin (exponent fixed): A."""
    g = np.asarray(V, float) ** n
    return float(g @ np.asarray(F, float) / (g @ g))


def fit_fixed_geomean(V, F, n: float) -> float:
    """Geometric mean of F/V^n (exponent fixed): A."""
    return float(np.exp(np.mean(np.log(np.asarray(F, float) / np.asarray(V, float) ** n))))


def fit_prefactor(V, F, n: float, method: str) -> float:
    if method == "loglog_ols_free_exponent":
        return fit_loglog(V, F).A
    if method == "ls_fixed_exponent":
        return fit_fixed_ls(V, F, n)
    if method == "geometric_mean_fixed_exponent":
        return fit_fixed_geomean(V, F, n)
    raise ValueError(method)


def leave_one_out(V, F, C_d: float, n: float) -> pd.DataFrame:
    """C_f and b with each CFD point left out: exponent free, and fixed at n."""
    V, F = np.asarray(V, float), np.asarray(F, float)
    rows = []
    for j in range(len(V)):
        keep = np.arange(len(V)) != j
        f = fit_loglog(V[keep], F[keep])
        A_fix = fit_fixed_ls(V[keep], F[keep], n)
        rows.append({"left_out_V_m_s": V[j], "C_f_free": f.A / C_d, "b_free": f.b,
                     "C_f_fixed_exponent": A_fix / C_d})
    return pd.DataFrame(rows)


def bootstrap(V, F, C_d: float, n: float, samples: int, seed: int) -> pd.DataFrame:
    """Seeded case resampling of the CFD points; resamples with < 2 distinct V are dropped."""
    V, F = np.asarray(V, float), np.asarray(F, float)
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, len(V), size=(samples, len(V)))
    x, y = np.log(V[idx]), np.log(F[idx])
    xm, ym = x.mean(axis=1, keepdims=True), y.mean(axis=1, keepdims=True)
    sxx = ((x - xm) ** 2).sum(axis=1)
    ok = sxx > 1e-12
    b = np.where(ok, ((x - xm) * (y - ym)).sum(axis=1) / np.where(ok, sxx, 1.0), np.nan)
    lnA = ym[:, 0] - b * xm[:, 0]
    g = V[idx] ** n
    A_fix = (g * F[idx]).sum(axis=1) / (g * g).sum(axis=1)
    return pd.DataFrame({"sample": np.arange(samples), "valid": ok,
                         "C_f_free": np.exp(lnA) / C_d, "b_free": b,
                         "C_f_fixed_exponent": A_fix / C_d})
