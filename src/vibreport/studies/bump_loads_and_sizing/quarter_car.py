"""Quarter-car simulation over the square edge, the raised-cosine bump and the IRC circular hump
(spec 7.3), with the source's spring k3 delta^3 and damper C_d V^0.8, next to the chain's m a + W.

Tyre data and the unsprung mass are not in the source (assumed, labelled in the report). The
square edge enters through its geometric envelope: the rigid-wheel hub path of spec 2.2
(a circle of the wheel radius rolling over the edge), under the tyre spring.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from vibreport.numerics.quarter_car import QuarterCarParams, QuarterCarRun, simulate

from . import loads
from .inputs import Inputs

PROFILES = ("square_edge", "raised_cosine", "irc_circular")


def profile(name: str, x: np.ndarray, *, r: float, Y: float, L: float, h: float):
    """Road height z(x) and slope dz/dx; x = distance travelled past the profile's start.

    square_edge: the envelope of a wheel of radius r over an edge of height Y (x = 0: the
    tyre touches the edge; the climb ends at x = x0). raised_cosine: z = h/2 (1 - cos(2 pi
    x/L)) on [0, L]. irc_circular: a circular arc of chord L and rise h.
    """
    x = np.asarray(x, dtype=float)
    z, s = np.zeros_like(x), np.zeros_like(x)
    if name == "square_edge":
        y0 = r - Y
        x0 = math.sqrt(r**2 - y0**2)
        on = (x > 0) & (x < x0)
        xh = x0 - x[on]  # horizontal hub-to-edge distance
        yh = np.sqrt(r**2 - xh**2)
        z[on] = yh - y0
        s[on] = xh / yh
        z[x >= x0] = Y
    elif name == "raised_cosine":
        on = (x > 0) & (x < L)
        z[on] = 0.5 * h * (1 - np.cos(2 * math.pi * x[on] / L))
        s[on] = 0.5 * h * (2 * math.pi / L) * np.sin(2 * math.pi * x[on] / L)
    elif name == "irc_circular":
        R = (L**2 / 4 + h**2) / (2 * h)
        on = (x > 0) & (x < L)
        xc = x[on] - L / 2
        root = np.sqrt(R**2 - xc**2)
        z[on] = root - (R - h)
        s[on] = -xc / root
    else:
        raise ValueError(name)
    return z, s


def profile_length(name: str, *, r: float, Y: float, L: float) -> float:
    if name == "square_edge":
        return math.sqrt(r**2 - (r - Y) ** 2)
    return L


def chain_force(name: str, v: float, *, m: float, W: float, r: float, Y: float, L: float,
                h: float, t_c: float) -> float:
    """The chain's textbook vertical load for the profile (rigid wheel, no tyre).

    square_edge: m u(t_c)/t_c + W. raised_cosine: m a_max + W with the upward peak
    acceleration at the troughs. irc_circular: at the crest of a convex arc the centripetal
    acceleration v^2/(R + r) points down, so the load there is W - m v^2/(R + r) (negative: the
    rigid wheel leaves the arc); the upward load of the arc is the slope step at the entry,
    impulsive for a rigid wheel, which this formula does not give.
    """
    if name == "square_edge":
        u = float(loads.edge_hub_speed(r, Y, v, t_c))
        return m * u / t_c + W
    if name == "raised_cosine":
        return m * float(loads.shm_accel_textbook(h, L, v)) + W
    R = (L**2 / 4 + h**2) / (2 * h)
    return W - m * float(loads.circular_hump_accel(v, R, r))


@dataclass(frozen=True)
class Variant:
    """One suspension: a strut spring k x^m and damper c V^n, n_struts struts at beta."""
    spring: str  #: "source_cubic" or "design_linear"
    damper: str  #: the damper's name (a DamperChoice value or "design")
    k: float  #: per strut, N/m^m
    m: float
    c: float  #: per strut, N (s/m)^n
    n_struts: int = 1
    #: stops in strut coordinates (spring deflection from free length s, m): the bump stop
    #: engages at s_bs with F = k_bs (s - s_bs)^2 (N/m^2), the top-out stop below s_to with
    #: F = -k_to (s_to - s) (N/m); none by default
    s_bs: float = float("inf")
    k_bs: float = 0.0
    s_to: float = float("-inf")
    k_to: float = 0.0


@dataclass(frozen=True)
class Case:
    profile: str
    speed: float
    damper: str
    spring: str
    height: float
    run: QuarterCarRun
    chain_F_v: float
    n_struts: int = 1


def wheel_params(var: Variant, *, beta: float, n: float, m_s: float, m_u: float, k_t: float,
                 c_t: float, g: float) -> QuarterCarParams:
    """The strut laws at the wheel (motion ratio cos beta): strut compression x = cos(beta) z,
    force along the strut F, vertical force n_struts F cos(beta), so k x^m acts as
    n_struts k cos^(m+1)(beta) z^m and c V^n as n_struts c cos^(n+1)(beta) w^n."""
    cb = math.cos(beta)
    ns = var.n_struts
    return QuarterCarParams(m_s=m_s, m_u=m_u, k=ns * var.k * cb ** (var.m + 1),
                            m=var.m, c=ns * var.c * cb ** (n + 1), n=n, k_t=k_t,
                            c_t=c_t, g=g, bs_delta=var.s_bs / cb, k_bs=ns * var.k_bs * cb**3,
                            to_delta=var.s_to / cb, k_to=ns * var.k_to * cb**2)


def run_cases(inp: Inputs, variants: list[Variant]) -> list[Case]:
    """Every profile x speed x suspension variant."""
    qc, veh = inp.quarter_car, inp.vehicle
    m_rear = loads.rear_mass(veh.m_vehicle, veh.m_rider, veh.m_pillion, veh.share_vr,
                             veh.share_p)
    W = m_rear * veh.g
    r, Y, L, h = veh.r, inp.sudden.Y, inp.gradual.L, inp.gradual.h
    cases = []
    for name in PROFILES:
        length = profile_length(name, r=r, Y=Y, L=L)
        height = Y if name == "square_edge" else h
        for v in qc.speeds:
            t_end = qc.lead + length / v + qc.settle
            n = math.ceil(t_end / qc.dt)
            t = np.arange(2 * n + 1) * (qc.dt / 2)
            z, s = profile(name, v * (t - qc.lead), r=r, Y=Y, L=L, h=h)
            F_chain = chain_force(name, v, m=m_rear, W=W, r=r, Y=Y, L=L, h=h,
                                  t_c=inp.sudden.t_c)
            for var in variants:
                p = wheel_params(var, beta=inp.strut.beta, n=inp.damper.n, m_s=m_rear - qc.m_u,
                                 m_u=qc.m_u, k_t=qc.k_t, c_t=qc.c_t, g=veh.g)
                run = simulate(p, z, v * s, qc.dt, qc.history_points)
                cases.append(Case(name, v, var.damper, var.spring, height, run, F_chain,
                                  var.n_struts))
    return cases


def peak_table(cases: list[Case], beta: float, W: float) -> pd.DataFrame:
    """Peaks per case; strut force = vertical suspension force/(n_struts cos beta).

    ``ratio_sim_to_chain`` divides by the chain's load where it is an upward load (the square
    edge and the raised cosine) and by the static load W over the circular hump, whose crest
    load W - m v^2/(R + r) is below W (the chain gives no upward load there).
    """
    rows = []
    for c in cases:
        ref = c.chain_F_v if c.profile != "irc_circular" else W
        rows.append({
            "profile": c.profile, "speed_m_s": c.speed, "bump_height_m": c.height,
            "peak_strut_force_N": c.run.peak_F_susp / (c.n_struts * math.cos(beta)),
            "peak_body_acc_m_s2": c.run.peak_a_s, "lift_off": c.run.lift_off,
            "damper": c.damper, "spring": c.spring,
            "peak_suspension_force_vertical_N": c.run.peak_F_susp,
            "peak_tyre_force_N": c.run.peak_F_tyre, "peak_wheel_acc_m_s2": c.run.peak_a_u,
            "lift_off_time_s": c.run.lift_off_time,
            "min_spring_deflection_m": c.run.min_spring_deflection * math.cos(beta),
            "peak_damper_velocity_m_s": c.run.peak_damper_velocity * math.cos(beta),
            "damper_regularisation_force_N": c.run.damper_regularisation_force
            / (c.n_struts * math.cos(beta)),
            "chain_vertical_load_N": c.chain_F_v,
            "chain_strut_force_N": c.chain_F_v / math.cos(beta),
            "ratio_sim_to_chain": c.run.peak_F_susp / ref,
        })
    return pd.DataFrame(rows)


def history_table(cases: list[Case]) -> pd.DataFrame:
    parts = []
    for c in cases:
        r = c.run
        parts.append(pd.DataFrame({
            "profile": c.profile, "speed_m_s": c.speed, "damper": c.damper,
            "spring": c.spring, "t_s": r.t,
            "body_z_m": r.z_s, "wheel_z_m": r.z_u, "body_acc_m_s2": r.a_s,
            "suspension_force_N": r.F_susp, "tyre_force_N": r.F_tyre}))
    return pd.concat(parts, ignore_index=True)


def profile_table(r: float, Y: float, L: float, h: float, n: int = 741) -> pd.DataFrame:
    """The two gradual profiles (Fig. 3.6 replacement) on [0, L]."""
    x = np.linspace(0.0, L, n)
    rows = []
    for name in ("raised_cosine", "irc_circular"):
        z, s = profile(name, x, r=r, Y=Y, L=L, h=h)
        z[-1] = z[0] = 0.0 if name == "raised_cosine" else z[0]
        rows.append(pd.DataFrame({"profile": name, "x_m": x, "z_m": z, "slope": s}))
    return pd.concat(rows, ignore_index=True)
