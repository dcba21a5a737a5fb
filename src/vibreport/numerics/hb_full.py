"""Harmonic balance with the mean and every harmonic (0, 1, 2, ..., H): asymmetric orbits.

The odd-harmonic balance of :mod:`vibreport.numerics.harmonic_balance` cannot hold a mean
offset or even harmonics: orbits past a symmetry-breaking bifurcation, a preloaded spring
(gravity), or any asymmetric force need them. Here::

    x(tau) = a_0 + sum_{k=1..H} a_k cos(k tau) + b_k sin(k tau),    tau = w t

with the residual ``R(q, w) = M w^2 D2 q + F(q, w) - f_ext(w)`` (AFT as in the odd module,
``N`` samples) and an arbitrary frequency-dependent excitation ``f_ext(w)`` (a base
excitation's ``M w^2 Y``, a constant preload). Pseudo-arclength continuation in ``w`` as in
:func:`vibreport.numerics.harmonic_balance.continue_path`.

Coefficients are stored as ``(a_0, a_1, b_1, ..., a_H, b_H)``; :func:`interleaved` gives the
``(a_k, b_k)`` layout with ``orders = 0..H`` (``b_0 = 0``) that :mod:`vibreport.numerics.hill`
takes.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from vibreport.numerics.harmonic_balance import aft_projections

__all__ = ["FullPath", "FullProblem", "continue_full", "interleaved", "newton_full"]


@dataclass(frozen=True)
class FullProblem:
    """``M x'' + f(x, v) = e(t)``, ``e`` given by its coefficients ``fext(w)`` (layout of ``q``)."""

    M: float
    force: Callable  #: (x, v) -> (f, df/dx, df/dv), vectorized
    H: int
    N: int
    fext: Callable  #: w -> (2H + 1,) coefficients of the excitation
    dfext: Callable  #: w -> d fext / dw
    scale: float  #: force scale for the residual (N)

    def __post_init__(self):
        if self.N < 4 * self.H + 2:
            raise ValueError("too few AFT samples for the highest harmonic")

    @property
    def size(self) -> int:
        return 2 * self.H + 1


class _Cache:
    def __init__(self, p: FullProblem):
        self.p = p
        tau = 2 * np.pi * np.arange(p.N) / p.N
        k = np.arange(1, p.H + 1)
        E = np.ones((p.N, p.size))
        dE = np.zeros_like(E)
        E[:, 1::2], E[:, 2::2] = np.cos(np.outer(tau, k)), np.sin(np.outer(tau, k))
        dE[:, 1::2], dE[:, 2::2] = -k * np.sin(np.outer(tau, k)), k * np.cos(np.outer(tau, k))
        self.E, self.dE = E, dE
        self.k2 = np.r_[0.0, np.repeat(k.astype(float) ** 2, 2)]
        w = np.full(p.size, 2.0 / p.N)
        w[0] = 1.0 / p.N
        self.proj = w[:, None] * E.T

        self.aft = aft_projections(p.force, E, dE, self.proj,
                                   basis=(np.r_[0, np.repeat(k, 2)],
                                          np.r_[False, np.tile([False, True], p.H)], w))
        self.D2 = np.diag(self.k2)

    def residual(self, q, w):
        p = self.p
        Fq, FJ, Fw = self.aft(q, w)
        R = -p.M * w * w * self.k2 * q + Fq - p.fext(w)
        Jq = -p.M * w * w * self.D2 + FJ
        Jw = -2 * p.M * w * self.k2 * q + Fw - p.dfext(w)
        return R, Jq, Jw


def interleaved(q) -> np.ndarray:
    """``(a_0, a_1, b_1, ...)`` rows to ``(a_0, 0, a_1, b_1, ...)`` (orders ``0..H``)."""
    q = np.atleast_2d(q)
    return np.concatenate([q[:, :1], np.zeros((len(q), 1)), q[:, 1:]], axis=1)


def newton_full(prob: FullProblem, q0, w: float, *, tol: float = 1e-10, maxit: int = 50):
    """``R(q, w) = 0`` at fixed ``w`` from ``q0`` (damped Newton); ``(q, converged)``."""
    c = _Cache(prob)
    q = np.zeros(prob.size)
    q0 = np.asarray(q0, float)
    q[: min(len(q0), prob.size)] = q0[: prob.size]
    R, J, _ = c.residual(q, w)
    for _ in range(maxit):
        dq = np.linalg.lstsq(J, -R, rcond=None)[0]
        lam, r0 = 1.0, np.linalg.norm(R)
        while True:
            qn = q + lam * dq
            Rn, Jn, _ = c.residual(qn, w)
            if np.linalg.norm(Rn) < r0 or lam < 1e-4:
                break
            lam *= 0.5
        q, R, J = qn, Rn, Jn
        if np.linalg.norm(dq) <= tol * max(np.linalg.norm(q), 1e-300):
            return q, True
    # the step test can stall on rounding in a coefficient that is zero (a mean term of
    # 1e-15 m beside 1e-6 m harmonics); a residual at the rounding of the problem's force
    # scale is solved all the same
    return q, bool(np.linalg.norm(R) <= 1e-13 * prob.scale)


@dataclass(frozen=True)
class FullPath:
    w: np.ndarray
    q: np.ndarray  #: (points, 2H + 1)
    complete: bool
    steps: int
    closed: bool = False  #: the path came back to its start (a closed branch)

    def amplitude(self, k: int) -> np.ndarray:
        if k == 0:
            return np.abs(self.q[:, 0])
        return np.hypot(self.q[:, 2 * k - 1], self.q[:, 2 * k])

    @property
    def mean(self) -> np.ndarray:
        return self.q[:, 0]


def continue_full(prob: FullProblem, q0, w0: float, w_end: float, *, q_scale: float,
                  ds: float = 0.02, ds_min: float = 1e-6, ds_max: float = 0.2,
                  max_steps: int = 2000, tol: float = 1e-9, newton_max: int = 12,
                  direction: float = 1.0) -> FullPath:
    """Pseudo-arclength continuation from ``w0`` toward ``w_end`` (either side of ``w0``)."""
    c = _Cache(prob)
    q, ok = newton_full(prob, q0, w0)
    if not ok:
        raise RuntimeError(f"no harmonic-balance solution at the start w = {w0}")
    ws = abs(w_end - w0)
    n = prob.size
    sc = np.r_[np.full(n, q_scale), ws]
    e_last = np.zeros(n + 1)
    e_last[-1] = 1.0

    def aug(yv, t_row):
        R, Jq, Jw = c.residual(yv[:-1] * sc[:-1], yv[-1] * sc[-1])
        A = np.empty((n + 1, n + 1))
        A[:-1, :-1] = Jq * sc[None, :-1] / prob.scale
        A[:-1, -1] = Jw * sc[-1] / prob.scale
        A[-1] = t_row
        return R / prob.scale, A

    def tangent(A, t_prev):
        M = A.copy()
        M[-1] = t_prev
        t = np.linalg.solve(M, e_last)
        return t / np.linalg.norm(t)

    y = np.r_[q, w0] / sc
    sgn = np.sign(w_end - w0)
    _, A = aug(y, e_last)
    t = tangent(A, sgn * e_last)
    if t[-1] * sgn < 0:
        t = -t
    ws_out, qs_out = [w0], [q.copy()]
    y_start = y.copy()
    travelled = 0.0
    steps, complete, closed = 0, False, False
    F = np.empty(n + 1)
    while steps < max_steps:
        steps += 1
        yp = y + ds * t
        yc, conv, its = yp.copy(), False, 0
        for its in range(1, newton_max + 1):  # noqa: B007
            R, A = aug(yc, t)
            F[:-1] = R
            F[-1] = t @ (yc - yp)
            dy = np.linalg.solve(A, -F)
            yc = yc + dy
            if np.linalg.norm(dy) < tol * max(1.0, np.linalg.norm(yc)):
                conv = True
                break
        if not conv:
            ds *= 0.5
            if ds < ds_min:
                break
            continue
        _, A = aug(yc, t)
        t_new = tangent(A, t)
        if t_new @ t < 0:
            t_new = -t_new
        travelled += float(np.linalg.norm(yc - y))
        y, t = yc, t_new
        ws_out.append(y[-1] * sc[-1])
        qs_out.append(y[:-1] * sc[:-1])
        if its <= 3:
            ds = min(ds * 1.5, ds_max)
        elif its > 6:
            ds = max(ds * 0.5, ds_min)
        if (y[-1] * sc[-1] - w_end) * sgn >= 0:
            complete = True
            break
        if (y[-1] * sc[-1] - w0) * sgn < -0.5 * ws:
            break
        if travelled > 4 * ds_max and np.linalg.norm(y - y_start) < 1.5 * ds:
            closed = True  # back at the start: a closed branch (an isola or a loop)
            break
    return FullPath(w=np.array(ws_out), q=np.array(qs_out), complete=complete, steps=steps,
                    closed=closed)
