"""Steady periodic response of ``M x'' + F_d(x') + F_s(x) = P sin(w t)`` by time integration.

Power-law elements ``F_s = k |x|^m sgn x`` and ``F_d = c |v|^n sgn v``; for ``n < 1``
optionally regularized as ``F_d = c v (v^2 + eps^2)^((n-1)/2)``.

One compiled kernel (numba, ``prange`` over lanes) integrates many runs at once. A
*lane* is a sequence of runs in which every run starts from the final state of the
previous one (a frequency sweep); an independent run is a lane of length one. Each run
integrates whole periods (time restarted at 0, so the forcing phase is continuous) with
an adaptive Dormand-Prince 5(4) pair (error per step relative to the running amplitude)
until the Poincare map settles, ``|dx|/X + |dv|/(w X) < tol``, or ``max_periods``. One
more period is then sampled at ``samples`` equally spaced instants (steps clipped to
them) and reduced to ``X_pp``, the harmonic amplitudes ``X_1, X_2, X_3``,
and the transmitted force ``F_T = F_s + F_d`` as ``TR_1`` (first harmonic / P) and
``TR_pk`` (max |F_T| / P).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

__all__ = ["Runs", "forces", "simulate_lanes"]

# Dormand-Prince 5(4) tableau
_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])
_A = np.array([
    [0, 0, 0, 0, 0, 0],
    [1 / 5, 0, 0, 0, 0, 0],
    [3 / 40, 9 / 40, 0, 0, 0, 0],
    [44 / 45, -56 / 15, 32 / 9, 0, 0, 0],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0, 0],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656, 0],
    [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84],
])
_B = np.array([35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0])
_E = _B - np.array([5179 / 57600, 0, 7571 / 16695, 393 / 640, -92097 / 339200, 187 / 2100, 1 / 40])


@dataclass(frozen=True)
class Runs:
    """Results per run (arrays in the order of the input rows)."""

    X_pp: np.ndarray
    X_1: np.ndarray
    X_3: np.ndarray
    X_2: np.ndarray  #: second harmonic: non-zero only if the response breaks the symmetry
    TR_1: np.ndarray
    TR_pk: np.ndarray
    x_end: np.ndarray
    v_end: np.ndarray
    periods: np.ndarray
    converged: np.ndarray
    steps: np.ndarray
    #: the last Poincare change ``|dx|/X + |dv|/(w X)`` (what ``tol`` is compared with)
    d_last: np.ndarray


def forces(x, v, k, m, c, n, eps=0.0):
    """``(F_s, F_d)`` in N (numpy, for tests and references)."""
    x, v = np.asarray(x, float), np.asarray(v, float)
    fs = k * np.sign(x) * np.abs(x) ** m
    if eps > 0 and n != 1.0:
        fd = c * v * (v * v + eps * eps) ** ((n - 1) / 2)
    else:
        fd = c * np.sign(v) * np.abs(v) ** n
    return fs, fd


@njit(cache=True, inline="always")
def _force(x, v, k, m, c, n, eps):
    fs = k * x if m == 1.0 else k * math.copysign(abs(x) ** m, x)
    if n == 1.0:
        fd = c * v
    elif eps > 0.0:
        fd = c * v * (v * v + eps * eps) ** (0.5 * (n - 1.0))
    else:
        fd = c * math.copysign(abs(v) ** n, v)
    return fs + fd


@njit(cache=True)
def _step(x, v, t, h, Mi, k, m, c, n, eps, P, w, kx, kv):
    for s in range(7):
        xs, vs = x, v
        for j in range(s):
            xs += h * _A[s, j] * kx[j]
            vs += h * _A[s, j] * kv[j]
        kx[s] = vs
        kv[s] = (P * math.sin(w * (t + _C[s] * h)) - _force(xs, vs, k, m, c, n, eps)) * Mi
    xn, vn, ex, ev = x, v, 0.0, 0.0
    for s in range(7):
        xn += h * _B[s] * kx[s]
        vn += h * _B[s] * kv[s]
        ex += h * _E[s] * kx[s]
        ev += h * _E[s] * kv[s]
    return xn, vn, ex, ev


@njit(cache=True)
def _advance(x, v, t0, t1, h, sx, sv, rtol, atol, atolv, Mi, k, m, c, n, eps, P, w, kx, kv,
             cap=1 << 62):
    """Adaptive integration from t0 to t1 (or ``cap`` accepted steps); returns x, v, last
    step, steps, max |x|."""
    t = t0
    nsteps = 0
    xmax = abs(x)
    while t1 - t > 1e-14 * t1 and nsteps < cap:
        hh = min(h, t1 - t)
        xn, vn, ex, ev = _step(x, v, t, hh, Mi, k, m, c, n, eps, P, w, kx, kv)
        err = max(abs(ex) / (atol + rtol * sx), abs(ev) / (atolv + rtol * sv))
        if err <= 1.0:
            t += hh
            x, v = xn, vn
            nsteps += 1
            xmax = max(xmax, abs(x))
            fac = 5.0 if err == 0.0 else min(5.0, max(0.2, 0.9 * err ** -0.2))
            if hh == h:
                h = h * fac
        else:
            h = hh * max(0.2, 0.9 * err ** -0.2)
    return x, v, h, nsteps, xmax


@njit(cache=True, parallel=True)
def _kernel(lane_start, Mi, k, m, c, n, eps, P, w, x0, v0, xscale, rtol, atol, tol, max_periods,
            samples, max_steps, out):
    n_lanes = len(lane_start) - 1
    for L in prange(n_lanes):
        kx = np.zeros(7)
        kv = np.zeros(7)
        x, v = x0[lane_start[L]], v0[lane_start[L]]
        for i in range(lane_start[L], lane_start[L + 1]):
            if i > lane_start[L] and not (math.isnan(x0[i])):
                x, v = x0[i], v0[i]
            T = 2.0 * math.pi / w[i]
            sx = max(xscale[i], 1e-300)
            sv = w[i] * sx
            h = T / 200.0
            periods = 0
            steps = 0
            conv = 0.0
            d = math.inf
            for _ in range(max_periods):
                xs, vs = x, v
                left = max(max_steps - steps, 1)
                x, v, h, ns, xmax = _advance(x, v, 0.0, T, h, sx, sv, rtol, atol, atol * w[i],
                                             Mi[i], k[i], m[i], c[i], n[i], eps[i], P[i], w[i],
                                             kx, kv, left)
                steps += ns
                if ns >= left:  # the step budget ran out inside this period: not settled
                    steps = max_steps + 1
                    break
                periods += 1
                d = abs(x - xs) / sx + abs(v - vs) / sv
                sx = max(xmax, 1e-300)
                sv = w[i] * sx
                if d < tol:
                    conv = 1.0
                    break
                if steps > max_steps:  # the per-run step budget (a stiff regularized damper)
                    break
            # sampled period (a run past its step budget: one step per sample, flagged)
            cap = 1 << 62 if steps <= max_steps else 1
            dt = T / samples
            xmin, xmx, fpk = x, x, 0.0
            c1 = 0.0
            s1 = 0.0
            c2 = 0.0
            s2 = 0.0
            c3 = 0.0
            s3 = 0.0
            fc1 = 0.0
            fs1 = 0.0
            for j in range(samples):
                tj = j * dt
                if j > 0:
                    x, v, h, ns, _ = _advance(x, v, (j - 1) * dt, tj, h, sx, sv, rtol, atol,
                                               atol * w[i], Mi[i], k[i], m[i], c[i], n[i],
                                               eps[i], P[i], w[i], kx, kv, cap)
                    steps += ns
                ft = _force(x, v, k[i], m[i], c[i], n[i], eps[i])
                ph = w[i] * tj
                c1 += x * math.cos(ph)
                s1 += x * math.sin(ph)
                c2 += x * math.cos(2 * ph)
                s2 += x * math.sin(2 * ph)
                c3 += x * math.cos(3 * ph)
                s3 += x * math.sin(3 * ph)
                fc1 += ft * math.cos(ph)
                fs1 += ft * math.sin(ph)
                xmin = min(xmin, x)
                xmx = max(xmx, x)
                fpk = max(fpk, abs(ft))
            x, v, h, ns, _ = _advance(x, v, (samples - 1) * dt, T, h, sx, sv, rtol, atol,
                                       atol * w[i], Mi[i], k[i], m[i], c[i], n[i], eps[i], P[i],
                                       w[i], kx, kv, cap)
            steps += ns
            out[i, 0] = 0.5 * (xmx - xmin)
            out[i, 1] = 2.0 / samples * math.hypot(c1, s1)
            out[i, 2] = 2.0 / samples * math.hypot(c3, s3)
            out[i, 3] = 2.0 / samples * math.hypot(fc1, fs1) / P[i]
            out[i, 4] = fpk / P[i]
            out[i, 5] = x
            out[i, 6] = v
            out[i, 7] = periods
            out[i, 8] = conv
            out[i, 9] = steps
            out[i, 10] = 2.0 / samples * math.hypot(c2, s2)
            out[i, 11] = d if d < 1.0 else 1.0  # 1: not one whole period settled


def simulate_lanes(lanes: list[list[dict]], *, rtol: float = 1e-9, atol: float = 1e-15,
                   tol: float = 1e-8, max_periods: int = 3000, samples: int = 4096,
                   max_steps: int | None = None) -> list[Runs]:
    """Integrate every lane (a list of runs) to steady state; one :class:`Runs` per lane.

    Each run is a dict with ``M, k, m, c, n, P, w`` (SI), ``eps`` (damper regularization,
    m/s; 0 for none), ``X`` (amplitude scale, m) and, for the first run of a lane (optional
    for later ones), the start state ``x0, v0``. ``max_steps``: the step budget of one run's
    settling (default ``1000 max_periods``, four times the most any run of the source's
    cases takes); a run that exhausts it or ``max_periods`` is not converged.
    """
    rows = [r for lane in lanes for r in lane]
    start = np.r_[0, np.cumsum([len(lane) for lane in lanes])].astype(np.int64)

    def col(key, default=None):
        return np.array([float(r.get(key, default)) for r in rows], dtype=float)

    out = np.zeros((len(rows), 12))
    _kernel(start, 1.0 / col("M"), col("k"), col("m"), col("c"), col("n"), col("eps", 0.0),
            col("P"), col("w"), col("x0", np.nan), col("v0", np.nan), col("X"), float(rtol),
            float(atol), float(tol), int(max_periods), int(samples),
            int(1000 * max_periods if max_steps is None else max_steps), out)
    res = []
    for a, b in itertools.pairwise(start):
        o = out[a:b]
        res.append(Runs(X_pp=o[:, 0], X_1=o[:, 1], X_3=o[:, 2], X_2=o[:, 10], TR_1=o[:, 3], TR_pk=o[:, 4],
                        x_end=o[:, 5], v_end=o[:, 6], periods=o[:, 7].astype(int),
                        converged=o[:, 8] > 0.5, steps=o[:, 9].astype(np.int64),
                        d_last=o[:, 11]))
    return res
