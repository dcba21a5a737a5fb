"""Quarter-car time simulation with a power-law spring, a power-law damper and a tyre that can
leave the road (compiled, classical RK4 at a fixed step).

Model (heights upward from static equilibrium, road height ``z_r(t)``)::

    m_s z_s'' = F_susp - m_s g
    m_u z_u'' = F_tyre - F_susp - m_u g
    F_susp = k max(delta, 0)^m + c sgn(w)|w|^n,   delta = delta0 + z_u - z_s,  w = z_u' - z_s'
             (for n < 1 the damper is linear, c w_r^(n-1) w, below |w| = w_r, see below)
    F_tyre = max(k_t (s0 + z_r - z_u) + c_t (z_r' - z_u'), 0)   if s0 + z_r - z_u > 0, else 0

``delta0`` and ``s0`` are the static compressions (``k delta0^m = m_s g``, ``k_t s0 =
(m_s + m_u) g``), so the state starts at rest in equilibrium. The spring cannot pull (it
leaves its seat at ``delta < 0``) and the tyre cannot pull (lift-off). The road height and
its rate are sampled at the half steps: arrays of length ``2 N + 1`` at ``t = k dt/2``.

A damper law with n < 1 has an infinite slope at w = 0: an explicit integrator cannot hold the
car at rest (round-off velocities of 1e-15 m/s meet a damping rate c |w|^(n-1) far beyond the
step's stability limit, and the state chatters; the chatter grows as n falls). Below the
regularisation velocity ``w_r = (c dt / (2 mu))^(1/(1-n))`` (mu the reduced mass of the two
masses) the damper is therefore linear, with the slope c w_r^(n-1) = 2 mu/dt: the linear
rate times dt/mu is 2, inside RK4's stability interval (2.785 on the negative real axis;
the amplification factor there is 1/3). The force changes by at most
``c w_r^n (1 - n) n^(n/(1-n))`` (returned as ``damper_regularisation_force``), for the
defaults below 1e-6 N.

SI units throughout. No matplotlib here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

#: largest regularisation velocity, m/s
W_R_MAX = 10.0

__all__ = ["QuarterCarParams", "QuarterCarRun", "simulate", "static_compressions"]


@dataclass(frozen=True)
class QuarterCarParams:
    m_s: float  #: sprung mass, kg
    m_u: float  #: unsprung mass, kg
    k: float  #: spring coefficient, N/m^m
    m: float  #: spring exponent
    c: float  #: damper coefficient, N (s/m)^n
    n: float  #: damper exponent
    k_t: float  #: tyre radial stiffness, N/m
    c_t: float  #: tyre damping, N s/m
    g: float = 9.81
    #: bump stop: engages at the spring deflection bs_delta (m, vertical), force k_bs (delta -
    #: bs_delta)^2 (N/m^2); inf = none
    bs_delta: float = float("inf")
    k_bs: float = 0.0
    #: top-out stop: engages below the spring deflection to_delta, force -k_to (to_delta -
    #: delta) (N/m); -inf = none
    to_delta: float = float("-inf")
    k_to: float = 0.0


@dataclass(frozen=True)
class QuarterCarRun:
    t: np.ndarray  #: recorded times, s
    z_s: np.ndarray
    z_u: np.ndarray
    a_s: np.ndarray  #: sprung acceleration (gravity excluded: 0 at rest), m/s^2
    F_susp: np.ndarray  #: suspension force (spring + damper), N
    F_tyre: np.ndarray  #: tyre force, N
    peak_F_susp: float
    peak_F_tyre: float
    peak_a_s: float  #: max |a_s|
    peak_a_u: float  #: max |a_u|
    min_F_tyre: float
    lift_off: bool  #: the tyre force reached zero at some step
    lift_off_time: float  #: total time with the tyre off the road, s
    damper_regularisation_velocity: float = 0.0  #: w_r, m/s (0: none, n >= 1)
    damper_regularisation_force: float = 0.0  #: the largest force change, N
    peak_spring_deflection: float = 0.0  #: max delta (static included), m
    min_spring_deflection: float = 0.0  #: min delta, m
    peak_damper_velocity: float = 0.0  #: max |w|, m/s
    peak_damper_force: float = 0.0  #: max |F_damper|, N
    peak_spring_force: float = 0.0  #: max spring force (stops included), N
    peak_bump_stop_force: float = 0.0  #: max bump-stop force, N


def regularisation_velocity(p: QuarterCarParams, dt: float) -> float:
    """w_r = (c dt/(2 mu))^(1/(1-n)) for n < 1 (mu the reduced mass), else 0."""
    if p.n >= 1.0 or p.c <= 0.0:
        return 0.0
    mu = p.m_s * p.m_u / (p.m_s + p.m_u)
    # in logs (n close to 1 gives a huge exponent), capped at W_R_MAX: beyond it the linear
    # branch would cover every velocity of a vehicle anyway
    log_wr = math.log(p.c * dt / (2.0 * mu)) / (1.0 - p.n)
    return math.exp(min(log_wr, math.log(W_R_MAX)))


def regularisation_force(p: QuarterCarParams, wr: float) -> float:
    """Largest |c |w|^n - c w_r^(n-1) |w|| over |w| < w_r: c w_r^n (1 - n) n^(n/(1-n)), N."""
    if wr <= 0.0 or p.n >= 1.0:
        return 0.0
    return p.c * wr**p.n * (1.0 - p.n) * p.n ** (p.n / (1.0 - p.n))


def static_compressions(p: QuarterCarParams) -> tuple[float, float]:
    """(delta0, s0): static compressions of the spring and the tyre."""
    return (p.m_s * p.g / p.k) ** (1.0 / p.m), (p.m_s + p.m_u) * p.g / p.k_t


@njit(cache=True, inline="always")
def _forces(y, zr, vr, ms, mu, k, m, c, n, kt, ct, d0, s0, wr, st):  # pragma: no cover - compiled
    delta = d0 + y[2] - y[0]
    w = y[3] - y[1]
    fs = k * delta**m if delta > 0.0 else 0.0
    if delta > st[0]:
        fs += st[1] * (delta - st[0]) ** 2
    elif delta < st[2]:
        fs -= st[3] * (st[2] - delta)
    aw = abs(w)
    if aw < wr:
        fd = c * wr ** (n - 1.0) * w
    else:
        fd = c * aw**n if w > 0.0 else (-c * aw**n if w < 0.0 else 0.0)
    comp = s0 + zr - y[2]
    ft = 0.0
    if comp > 0.0:
        ft = kt * comp + ct * (vr - y[3])
        ft = max(ft, 0.0)
    return fs + fd, ft


@njit(cache=True, inline="always")
def _deriv(y, zr, vr, ms, mu, k, m, c, n, kt, ct, d0, s0, wr, st, g, out):  # pragma: no cover
    fsu, ft = _forces(y, zr, vr, ms, mu, k, m, c, n, kt, ct, d0, s0, wr, st)
    out[0] = y[1]
    out[1] = fsu / ms - g
    out[2] = y[3]
    out[3] = (ft - fsu) / mu - g
    return fsu, ft


@njit(cache=True)
def _kernel(zr, vr, dt, stride, ms, mu, k, m, c, n, kt, ct, d0, s0, wr, st, g):  # pragma: no cover
    n_steps = (zr.shape[0] - 1) // 2
    n_rec = n_steps // stride + 1
    rec = np.zeros((n_rec, 6))
    y = np.zeros(4)
    k1 = np.zeros(4)
    k2 = np.zeros(4)
    k3 = np.zeros(4)
    k4 = np.zeros(4)
    tmp = np.zeros(4)
    # F_susp max, F_tyre max, |a_s| max, |a_u| max, F_tyre min, off time,
    # delta max, delta min, |w| max, |F_damper| max, F_spring max, bump-stop force max
    peaks = np.zeros(12)
    peaks[4] = 1e300
    peaks[7] = 1e300
    j = 0
    for i in range(n_steps + 1):
        fsu, ft = _deriv(y, zr[2 * i], vr[2 * i], ms, mu, k, m, c, n, kt, ct, d0, s0, wr, st, g, k1)
        peaks[0] = max(peaks[0], fsu)
        peaks[1] = max(peaks[1], ft)
        peaks[2] = max(peaks[2], abs(k1[1]))
        peaks[3] = max(peaks[3], abs(k1[3]))
        peaks[4] = min(peaks[4], ft)
        if ft <= 0.0:
            peaks[5] += dt
        delta = d0 + y[2] - y[0]
        fsp = k * delta**m if delta > 0.0 else 0.0
        if delta < st[2]:
            fsp -= st[3] * (st[2] - delta)
        if delta > st[0]:
            fsp += st[1] * (delta - st[0]) ** 2
        peaks[6] = max(peaks[6], delta)
        peaks[7] = min(peaks[7], delta)
        peaks[8] = max(peaks[8], abs(y[3] - y[1]))
        peaks[9] = max(peaks[9], abs(fsu - fsp))
        peaks[10] = max(peaks[10], fsp)
        if delta > st[0]:
            peaks[11] = max(peaks[11], st[1] * (delta - st[0]) ** 2)
        if i % stride == 0 and j < n_rec:
            rec[j, 0] = i * dt
            rec[j, 1] = y[0]
            rec[j, 2] = y[2]
            rec[j, 3] = k1[1]
            rec[j, 4] = fsu
            rec[j, 5] = ft
            j += 1
        if i == n_steps:
            break
        for q in range(4):
            tmp[q] = y[q] + 0.5 * dt * k1[q]
        _deriv(tmp, zr[2 * i + 1], vr[2 * i + 1], ms, mu, k, m, c, n, kt, ct, d0, s0, wr, st, g, k2)
        for q in range(4):
            tmp[q] = y[q] + 0.5 * dt * k2[q]
        _deriv(tmp, zr[2 * i + 1], vr[2 * i + 1], ms, mu, k, m, c, n, kt, ct, d0, s0, wr, st, g, k3)
        for q in range(4):
            tmp[q] = y[q] + dt * k3[q]
        _deriv(tmp, zr[2 * i + 2], vr[2 * i + 2], ms, mu, k, m, c, n, kt, ct, d0, s0, wr, st, g, k4)
        for q in range(4):
            y[q] += dt / 6.0 * (k1[q] + 2.0 * k2[q] + 2.0 * k3[q] + k4[q])
    return rec[:j], peaks


def simulate(p: QuarterCarParams, z_road: np.ndarray, v_road: np.ndarray, dt: float,
             record_points: int = 500) -> QuarterCarRun:
    """Integrate from static equilibrium over the road samples (length 2 N + 1, step dt/2)."""
    z_road = np.ascontiguousarray(z_road, dtype=float)
    v_road = np.ascontiguousarray(v_road, dtype=float)
    if z_road.shape != v_road.shape or z_road.ndim != 1 or z_road.size % 2 != 1:
        raise ValueError("road samples must be two 1-D arrays of equal odd length 2 N + 1")
    n_steps = (z_road.size - 1) // 2
    stride = max(1, n_steps // max(record_points - 1, 1))
    d0, s0 = static_compressions(p)
    wr = regularisation_velocity(p, dt)
    st = np.array([p.bs_delta, p.k_bs, p.to_delta, p.k_to])
    rec, pk = _kernel(z_road, v_road, float(dt), int(stride), p.m_s, p.m_u, p.k, p.m, p.c, p.n,
                      p.k_t, p.c_t, d0, s0, wr, st, p.g)
    return QuarterCarRun(t=rec[:, 0], z_s=rec[:, 1], z_u=rec[:, 2], a_s=rec[:, 3],
                         F_susp=rec[:, 4], F_tyre=rec[:, 5], peak_F_susp=float(pk[0]),
                         peak_F_tyre=float(pk[1]), peak_a_s=float(pk[2]), peak_a_u=float(pk[3]),
                         min_F_tyre=float(pk[4]), lift_off=bool(pk[4] <= 0.0),
                         lift_off_time=float(pk[5]), damper_regularisation_velocity=wr,
                         damper_regularisation_force=regularisation_force(p, wr),
                         peak_spring_deflection=float(pk[6]), min_spring_deflection=float(pk[7]),
                         peak_damper_velocity=float(pk[8]), peak_damper_force=float(pk[9]),
                         peak_spring_force=float(pk[10]), peak_bump_stop_force=float(pk[11]))
