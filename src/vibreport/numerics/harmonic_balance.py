"""Multi-harmonic balance (odd harmonics, AFT) with pseudo-arclength continuation in frequency.

For ``M x'' + f(x, x') = P sin(w t)`` with a symmetric (odd) nonlinearity the periodic
response holds odd harmonics only::

    x(tau) = sum_{k = 1, 3, ..., 2H-1} a_k cos(k tau) + b_k sin(k tau),   tau = w t

The residual of the ``2H`` coefficients ``q`` is
``R(q, w) = -M w^2 k^2 q + F(q, w) - f_ext`` where ``F`` is the Fourier projection of the
nonlinear force evaluated in the time domain at ``N`` samples (alternating
frequency-time, AFT: inverse DFT, pointwise force, forward DFT), with the analytic
Jacobian projected the same way. Continuation follows NLvib's scheme (Krack & Gross,
*Harmonic Balance for Nonlinear Vibration Problems*, 2019): scaled unknowns
``y = (q/q_s, w/w_s)``, a tangent predictor, a corrector on the pseudo-arclength
constraint ``t . (y - y_pred) = 0``, and step-length adaptation by the number of
Newton iterations. It passes folds without jumping.

Stability is read from ``det(dR/dq)``: its sign changes exactly at saddle-node folds,
and the low-frequency start of the path is stable. (This is not a full Floquet/Hill
analysis: period-doubling or symmetry-breaking bifurcations, which need even
harmonics or sub-harmonics, are not detected.)
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numba import njit

__all__ = ["HBPath", "HBProblem", "continue_path", "first_harmonic_start", "locate_fold",
           "newton_fixed", "power_law_problem"]


@dataclass(frozen=True)
class HBProblem:
    """``M x'' + f(x, v) = P sin(w t)``; ``force(x, v) -> (f, df/dx, df/dv)`` vectorized."""

    M: float
    P: float
    force: Callable
    H: int  #: number of odd harmonics (1, 3, ..., 2H-1)
    N: int  #: AFT samples per period

    def __post_init__(self):
        if self.H < 1:
            raise ValueError("at least one harmonic")
        if self.N < 4 * (2 * self.H - 1) + 2:
            raise ValueError("too few AFT samples for the highest harmonic")

    @property
    def orders(self) -> np.ndarray:
        return np.arange(1, 2 * self.H, 2)

    def basis(self):
        tau = 2 * np.pi * np.arange(self.N) / self.N
        k = self.orders
        E = np.empty((self.N, 2 * self.H))
        dE = np.empty_like(E)
        E[:, 0::2], E[:, 1::2] = np.cos(np.outer(tau, k)), np.sin(np.outer(tau, k))
        dE[:, 0::2], dE[:, 1::2] = -k * np.sin(np.outer(tau, k)), k * np.cos(np.outer(tau, k))
        return E, dE

    def k2(self) -> np.ndarray:
        return np.repeat(self.orders.astype(float) ** 2, 2)

    def fext(self) -> np.ndarray:
        f = np.zeros(2 * self.H)
        f[1] = self.P
        return f


class _Cache:
    """The AFT matrices of a problem, built once (a continuation calls ``residual`` ~10^4 times)."""

    def __init__(self, prob: HBProblem):
        self.p = prob
        self.E, self.dE = prob.basis()
        self.k2 = prob.k2()
        self.f = prob.fext()
        #: forward DFT onto the kept harmonics
        self.proj = np.ascontiguousarray(2.0 / prob.N * self.E.T)
        self.K2 = np.diag(self.k2)
        k = np.repeat(prob.orders, 2)
        sin = np.tile([False, True], prob.H)
        self.aft = aft_projections(prob.force, self.E, self.dE, self.proj,
                                   basis=(k, sin, np.full(2 * prob.H, 2.0 / prob.N)))

    def residual(self, q, w):
        p = self.p
        Fq, FJ, Fw = self.aft(q, w)
        R = -p.M * w * w * self.k2 * q + Fq - self.f
        Jq = -p.M * w * w * self.K2 + FJ
        Jw = -2 * p.M * w * self.k2 * q + Fw
        return R, Jq, Jw

    def bordered(self, y, t_row, scq, sw):
        """At the scaled point ``y = (q/q_s, w/w_s)``: ``R/P``, the bordered Jacobian
        ``[dR/dy / P; t_row]`` and ``dR/dq``."""
        R, Jq, Jw = self.residual(y[:-1] * scq, y[-1] * sw)
        nq = len(scq)
        A = np.empty((nq + 1, nq + 1))
        A[:-1, :-1] = Jq * scq[None, :]
        A[:-1, -1] = Jw * sw
        A[:-1] /= self.p.P
        A[-1] = t_row
        return R / self.p.P, A, Jq

    def correct(self, yp, t, scq, sw, tol, newton_max):
        """Newton on ``R(y) = 0, t . (y - y_p) = 0`` from the predictor ``y_p``:
        ``(y, converged, iterations)``. A compiled AFT takes the whole loop compiled."""
        kernel = getattr(self.aft, "kernel_args", None)
        if kernel is not None:
            y, conv, its = _correct_power_law(*kernel, float(self.p.M), float(self.p.P),
                                              self.k2, self.f, scq, float(sw), yp, t,
                                              float(tol), int(newton_max))
            return y, bool(conv), int(its)
        yc, F = yp.copy(), np.empty(len(yp))
        for its in range(1, newton_max + 1):
            R, A, _ = self.bordered(yc, t, scq, sw)
            F[:-1] = R
            F[-1] = t @ (yc - yp)
            dy = np.linalg.solve(A, -F)
            yc = yc + dy
            if np.linalg.norm(dy) < tol * max(1.0, np.linalg.norm(yc)):
                return yc, True, its
        return yc, False, newton_max


def aft_projections(force, E, dE, proj, basis=None):
    """``(q, w) -> (proj f, proj (f_x E + w f_v dE), proj (f_v dq))``: the force's part of a
    harmonic-balance residual and its Jacobian (AFT: ``x = E q``, ``v = w dE q``).

    A :class:`PowerLawPair` force, with ``basis = (orders, is_sin, weights)`` (per
    coefficient: its harmonic order, whether it multiplies ``sin``, its row weight in
    ``proj``: ``2/N``, or ``1/N`` for the mean), goes through one compiled kernel that
    forms the Jacobian from the Fourier coefficients of ``f_x`` and ``f_v`` up to twice the
    highest order (``cos a cos b = (cos(a-b) + cos(a+b))/2``...) instead of two
    ``(2H x N) (N x 2H)`` products: a continuation makes about 10^4 of these calls, and
    with numpy each cost 60-120 us. Any other force goes through numpy.
    """
    if isinstance(force, PowerLawPair) and basis is not None:
        orders, is_sin, weights = (np.asarray(a) for a in basis)
        N = E.shape[0]
        L = 2 * int(orders.max()) if len(orders) else 0
        tau = 2 * np.pi * np.arange(N) / N
        lt = np.outer(np.arange(L + 1), tau)
        trig = np.ascontiguousarray(np.stack([np.cos(lt), np.sin(lt)]))
        EdE = np.ascontiguousarray(np.stack([E, dE]), dtype=float)
        proj = np.ascontiguousarray(proj, dtype=float)
        layout = np.ascontiguousarray(np.stack([orders, is_sin, weights]), dtype=float)
        params = np.array([force.k, force.m, force.eps_x, force.x_s, force.f_0, force.c,
                           force.n, force.eps_v], dtype=float)

        def compiled(q, w):  # few arguments: numba's dispatch costs about 1 us per argument
            return _aft_power_law(EdE, proj, trig, layout, params,
                                  np.ascontiguousarray(q, dtype=float), float(w))

        compiled.kernel_args = (EdE, proj, trig, layout, params)
        return compiled

    def generic(q, w):
        dq = dE @ q
        x, v = E @ q, w * dq
        f, fx, fv = force(x, v)
        fx = np.broadcast_to(fx, x.shape)
        fv = np.broadcast_to(fv, x.shape)
        return proj @ f, proj @ (fx[:, None] * E + w * fv[:, None] * dE), proj @ (fv * dq)

    return generic


@njit(cache=True, inline="always")
def _power_law_scalar(u, coef, p, eps):
    """:func:`power_law_force` of one value (one power, not two: the derivative's is the
    force's over its base)."""
    if p == 1.0:
        return coef * u, coef
    if eps > 0:
        s = u * u + eps * eps
        t = s ** ((p - 1) / 2)
        return coef * u * t, coef * (t / s) * (p * u * u + eps * eps)
    a = abs(u)
    if a == 0.0:
        return 0.0, coef * p * a ** (p - 1)
    ap = a**p
    return (coef * ap if u > 0 else -coef * ap), coef * p * (ap / a)


@njit(cache=True, inline="always")
def _trig_product(C, S, a, sa, b, sb):
    """``sum_n g_n t_a(tau_n) t_b(tau_n)`` from ``C_l = sum g cos(l tau)``, ``S_l = sum g
    sin(l tau)`` (``t = sin`` where ``sa``/``sb``, else ``cos``)."""
    d = a - b
    dm = -d if d < 0 else d
    Sd = S[dm] if d >= 0 else -S[dm]  # S_(a-b), odd in its index
    if not sa and not sb:
        return 0.5 * (C[dm] + C[a + b])
    if not sa and sb:
        return 0.5 * (S[a + b] - Sd)
    if sa and not sb:
        return 0.5 * (S[a + b] + Sd)
    return 0.5 * (C[dm] - C[a + b])


@njit(cache=True)
def _aft_power_law(EdE, proj, trig, layout, params, q, w):
    E, dE = EdE[0], EdE[1]
    CS, SN = trig[0], trig[1]
    k, m, eps_x, x_s, f_0, c, n, eps_v = (params[0], params[1], params[2], params[3],
                                           params[4], params[5], params[6], params[7])
    x = E @ q
    dq = dE @ q
    N, nq = E.shape
    f = np.empty(N)
    g = np.empty(N)  # df/dx
    h = np.empty(N)  # w df/dv
    fvdq = np.empty(N)
    for i in range(N):
        fs, dfs = _power_law_scalar(x[i] - x_s, k, m, eps_x)
        fd, dfd = _power_law_scalar(w * dq[i], c, n, eps_v)
        f[i] = fs + f_0 + fd
        g[i] = dfs
        h[i] = w * dfd
        fvdq[i] = dfd * dq[i]
    Cg, Sg, Ch, Sh = CS @ g, SN @ g, CS @ h, SN @ h
    J = np.empty((nq, nq))
    for i in range(nq):
        a, sa, wi = int(layout[0, i]), layout[1, i] != 0.0, layout[2, i]
        for j in range(nq):
            b, sb = int(layout[0, j]), layout[1, j] != 0.0
            v = _trig_product(Cg, Sg, a, sa, b, sb)
            if b > 0:  # d/dtau of cos(b tau) is -b sin(b tau), of sin(b tau) b cos(b tau)
                v += (b if sb else -b) * _trig_product(Ch, Sh, a, sa, b, not sb)
            J[i, j] = wi * v
    return proj @ f, J, proj @ fvdq


@njit(cache=True)
def _correct_power_law(EdE, proj, trig, layout, params, M, P, k2, fext, scq, sw, yp, t, tol,
                       newton_max):
    """:meth:`_Cache.correct` compiled: the same Newton iteration on the same bordered
    system, for a :class:`PowerLawPair` force."""
    nq = len(scq)
    yc = yp.copy()
    A = np.empty((nq + 1, nq + 1))
    F = np.empty(nq + 1)
    for its in range(1, newton_max + 1):
        q = yc[:-1] * scq
        w = yc[-1] * sw
        Fq, FJ, Fw = _aft_power_law(EdE, proj, trig, layout, params, q, w)
        for i in range(nq):
            for j in range(nq):
                A[i, j] = FJ[i, j] * scq[j]
            A[i, i] = (-M * w * w * k2[i] + FJ[i, i]) * scq[i]
            A[i, nq] = (-2 * M * w * k2[i] * q[i] + Fw[i]) * sw
            for j in range(nq + 1):
                A[i, j] /= P
            F[i] = (-M * w * w * k2[i] * q[i] + Fq[i] - fext[i]) / P
        d = 0.0
        for j in range(nq + 1):
            A[nq, j] = t[j]
            d += t[j] * (yc[j] - yp[j])
        F[nq] = d
        dy = np.linalg.solve(A, -F)
        yc = yc + dy
        if np.sqrt(np.sum(dy * dy)) < tol * max(1.0, np.sqrt(np.sum(yc * yc))):
            return yc, True, its
    return yc, False, newton_max


def power_law_force(u, coef, p, eps):
    """``coef sign(u)|u|^p`` and its derivative; ``eps > 0`` regularizes it near ``u = 0``
    as ``coef u (u^2 + eps^2)^((p-1)/2)`` (a power below one has an infinite slope there)."""
    if p == 1.0:
        return coef * u, np.full_like(u, coef)
    if eps > 0:
        s = u * u + eps * eps
        return coef * u * s ** ((p - 1) / 2), coef * s ** ((p - 3) / 2) * (p * u * u + eps * eps)
    a = np.abs(u)
    return coef * np.sign(u) * a**p, coef * p * a ** (p - 1)


def power_law_problem(M, k, m, c, n, P, H, N, reg_rel=1e-4) -> HBProblem:
    """The power-law system; powers below one are regularized as in the time domain.

    ``eps_x = reg_rel (P/k)^(1/m)`` (spring, only if ``m < 1``) and
    ``eps_v = reg_rel (P/c)^(1/n)`` (damper, only if ``n < 1``): a fixed fraction of the
    displacement (velocity) at which the element alone carries the force amplitude.
    """
    ex = reg_rel * (P / k) ** (1 / m) if m < 1 else 0.0
    ev = reg_rel * (P / c) ** (1 / n) if n < 1 else 0.0
    return HBProblem(M=M, P=P, force=PowerLawPair(k, m, ex, c, n, ev), H=H, N=N)


@dataclass(frozen=True)
class PowerLawPair:
    """``f(x, v) = k_m s(x - x_s) + f_0 + c_n s(v)`` of a power-law spring (about ``x_s``, with
    a constant ``f_0``: a preload) and damper (:func:`power_law_force` each) with its
    derivatives: the ``force`` of :func:`power_law_problem`, a class so that a problem can be
    pickled (sent to a worker process) and its AFT compiled (:func:`aft_projections`)."""

    k: float
    m: float
    eps_x: float
    c: float
    n: float
    eps_v: float
    x_s: float = 0.0
    f_0: float = 0.0

    def __call__(self, x, v):
        fs, dfs = power_law_force(x - self.x_s, self.k, self.m, self.eps_x)
        fd, dfd = power_law_force(v, self.c, self.n, self.eps_v)
        return fs + self.f_0 + fd, dfs, dfd  # as the compiled kernel (_aft_power_law)


def newton_fixed(prob: HBProblem, q0, w, tol=1e-10, maxit=50):
    """Solve ``R(q, w) = 0`` at fixed ``w`` from ``q0``; returns ``(q, converged)``."""
    cache = _Cache(prob)
    q = np.array(q0, dtype=float)
    if len(q) < 2 * prob.H:
        q = np.r_[q, np.zeros(2 * prob.H - len(q))]
    R, Jq, _ = cache.residual(q, w)
    for _ in range(maxit):
        dq = np.linalg.solve(Jq, -R)
        # backtracking on |R|: halve the step until the residual decreases
        lam, r0 = 1.0, np.linalg.norm(R)
        while True:
            qn = q + lam * dq
            Rn, Jn, _ = cache.residual(qn, w)
            if np.linalg.norm(Rn) < r0 or lam < 1e-4:
                break
            lam *= 0.5
        q, R, Jq = qn, Rn, Jn
        if np.linalg.norm(dq) <= tol * max(np.linalg.norm(q), 1e-300):
            return q, True
    return q, False


@dataclass(frozen=True)
class HBPath:
    w: np.ndarray  #: rad/s
    q: np.ndarray  #: (points, 2H) coefficients, m
    stable: np.ndarray  #: bool
    det_sign: np.ndarray
    steps: int
    complete: bool

    def amplitude(self, k: int = 1) -> np.ndarray:
        i = (k - 1)  # a_k, b_k at columns i, i + 1 for k = 1, 3, ...
        return np.hypot(self.q[:, i], self.q[:, i + 1])

    def folds(self) -> list[dict]:
        """Folds: where ``w`` along the path has a local extremum (quadratic fit), with X_1."""
        out = []
        dw = np.diff(self.w)
        for i in np.nonzero(np.sign(dw[:-1]) * np.sign(dw[1:]) < 0)[0] + 1:
            j = np.array([i - 1, i, i + 1])
            cw = np.polyfit(j - i, self.w[j], 2)
            s0 = -cw[1] / (2 * cw[0]) if cw[0] != 0 else 0.0
            X1 = self.amplitude(1)[j]
            cx = np.polyfit(j - i, X1, 2)
            out.append({"w": float(np.polyval(cw, s0)), "X_1": float(np.polyval(cx, s0)),
                        "index": int(i)})
        return out

    def peak_to_peak(self, samples: int = 1024) -> np.ndarray:
        H = self.q.shape[1] // 2
        tau = 2 * np.pi * np.arange(samples) / samples
        k = np.arange(1, 2 * H, 2)
        E = np.empty((samples, 2 * H))
        E[:, 0::2], E[:, 1::2] = np.cos(np.outer(tau, k)), np.sin(np.outer(tau, k))
        x = self.q @ E.T
        return 0.5 * (x.max(axis=1) - x.min(axis=1))


def continue_path(prob: HBProblem, q0, w0: float, w_end: float, *, q_scale: float,
                  ds: float = 0.02, ds_min: float = 1e-6, ds_max: float = 0.2,
                  max_steps: int = 3000, tol: float = 1e-9, newton_max: int = 12) -> HBPath:
    """Pseudo-arclength continuation from ``w0`` to ``w_end`` (> w0) starting near ``q0``."""
    cache = _Cache(prob)
    q, ok = newton_fixed(prob, q0, w0)
    if not ok:
        raise RuntimeError(f"no harmonic-balance solution at the start w = {w0}")
    ws = w_end - w0
    sc = np.r_[np.full(len(q), q_scale), ws]
    y = np.r_[q, w0] / sc

    nq, scq, sw = len(q), sc[:-1], sc[-1]
    e_last = np.zeros(nq + 1)
    e_last[-1] = 1.0

    def tangent(A):
        t = np.linalg.solve(A, e_last)
        return t / np.linalg.norm(t)

    R, A, Jq = cache.bordered(y, e_last, scq, sw)
    t = tangent(A)
    ws_out, qs_out, dets = [w0], [q.copy()], [np.linalg.slogdet(Jq)[0]]
    steps, complete = 0, False
    while steps < max_steps:
        steps += 1
        yp = y + ds * t
        yc, conv, its = cache.correct(yp, t, scq, sw, tol, newton_max)
        if not conv:
            ds *= 0.5
            if ds < ds_min:
                break
            continue
        R, A, Jq = cache.bordered(yc, t, scq, sw)
        t_new = tangent(A)
        y, t = yc, t_new
        ws_out.append(y[-1] * sc[-1])
        qs_out.append(y[:-1] * sc[:-1])
        dets.append(np.linalg.slogdet(Jq)[0])  # the sign without overflow
        if its <= 3:
            ds = min(ds * 1.5, ds_max)
        elif its > 6:
            ds = max(ds * 0.5, ds_min)
        if y[-1] * sc[-1] >= w_end:
            complete = True
            break
        if y[-1] * sc[-1] < w0 - 0.5 * ws:  # turned back for good
            break
    dets = np.array(dets)
    stable = dets == dets[0]
    return HBPath(w=np.array(ws_out), q=np.array(qs_out), stable=stable, det_sign=dets,
                  steps=steps, complete=complete)


def locate_fold(prob: HBProblem, q0, w0: float, tol: float = 1e-11, maxit: int = 30):
    """A fold ``R = 0, (dR/dq) phi = 0, |phi| = 1`` by Newton from a nearby path point.

    The Jacobian of the extended system is taken by central differences (its size is
    ``4H + 1``). Returns ``(q, w, converged)``.
    """
    cache = _Cache(prob)
    q0 = np.asarray(q0, float)
    qs = max(np.linalg.norm(q0), 1e-300)
    _, Jq, _ = cache.residual(q0, w0)
    phi = np.linalg.svd(Jq)[2][-1]
    ref = phi.copy()
    nq = len(q0)

    def F(z):
        q, w, ph = z[:nq] * qs, z[nq] * w0, z[nq + 1:]
        R, Jq, _ = cache.residual(q, w)
        return np.r_[R / prob.P, Jq @ ph / prob.P * qs, ref @ ph - 1.0]

    z = np.r_[q0 / qs, 1.0, phi]
    for _ in range(maxit):
        f = F(z)
        J = np.empty((len(f), len(z)))
        for i in range(len(z)):
            h = 1e-7 * max(1.0, abs(z[i]))
            e = np.zeros(len(z))
            e[i] = h
            J[:, i] = (F(z + e) - F(z - e)) / (2 * h)
        dz = np.linalg.lstsq(J, -f, rcond=None)[0]
        z = z + dz
        if np.linalg.norm(dz) < tol * max(1.0, np.linalg.norm(z)):
            return z[:nq] * qs, z[nq] * w0, True
    return z[:nq] * qs, z[nq] * w0, False


def first_harmonic_start(X: float, phi: float) -> np.ndarray:
    """``(a_1, b_1)`` of ``x = X sin(tau - phi)``."""
    return np.array([-X * math.sin(phi), X * math.cos(phi)])
