"""Folds of harmonic-balance paths to continuation tolerance, and their continuation in the force.

A fold (saddle-node, the jump frequency of a frequency sweep) of ``R(q, w) = 0`` (the
residual of :mod:`vibreport.numerics.harmonic_balance`) is located by Newton's method on the
*minimally extended system* (Govaerts 2000, ch. 4)::

    R(q, w) = 0,   g(q, w) = 0,   [[J, b], [c^T, 0]] [v; g] = [0; 1],   J = dR/dq

with bordering vectors ``b, c`` (the singular vectors of ``J`` at the start). ``g`` vanishes
exactly where ``J`` is singular, its gradient is ``-psi^T (d J/dz) v`` (``psi`` from the
transposed bordered system), and the second derivative of ``R`` is needed only along ``v``
(one central difference of the analytic AFT Jacobian). Newton converges quadratically from
any path point near the turning point; the result does not depend on how the path was
sampled (unlike a quadratic fit through three path points).

Two-parameter continuation: the fold curve ``{R = 0, g = 0}`` in ``(q, w, P)`` is followed by
pseudo-arclength continuation (``J`` does not depend on ``P``: ``dR/dP = -e_(b_1)``). Where
the lower and the upper fold meet, ``P`` has a minimum along the curve: the **cusp** below
which a frequency sweep has no jump. It is placed by bisection on the sign of the tangent's
``P`` component.

Power-law elements ``k|x|^m sgn x``, ``c|v|^n sgn v`` admit one dimensionless force group
``P c^b k^d M^e``, ``b = 2m/(n(1+m) - 2m)`` (:func:`cusp_exponent`), so the jump-free region in
``(P, c)`` is ``P < P_cusp(c_0) (c/c_0)^(-b)``: one computed cusp gives the whole boundary,
and a second computed cusp checks it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from vibreport.numerics import harmonic_balance as hb

__all__ = ["FoldPoint", "cusp_exponent", "cusp_scaling", "fold_curve", "locate_fold",
           "path_folds"]


@dataclass(frozen=True)
class FoldPoint:
    q: np.ndarray
    w: float  #: rad/s
    converged: bool
    iterations: int
    residual: float  #: |R| / P at the result

    @property
    def X_1(self) -> float:
        return float(np.hypot(self.q[0], self.q[1]))


def _bordered(J, b, c):
    n = J.shape[0]
    B = np.zeros((n + 1, n + 1))
    B[:n, :n] = J
    B[:n, n] = b
    B[n, :n] = c
    rhs = np.zeros(n + 1)
    rhs[n] = 1.0
    s = np.linalg.solve(B, rhs)
    t = np.linalg.solve(B.T, rhs)
    return s[:n], s[n], t[:n]


def _g_and_grad(cache, q, w, b, c, qs):
    """``R, J, J_w, g`` and ``dg/dq, dg/dw`` (second derivatives by one central difference)."""
    R, J, Jw = cache.residual(q, w)
    v, g, psi = _bordered(J, b, c)
    h = 1e-6 * qs / max(np.linalg.norm(v), 1e-300)
    _, Jp, _ = cache.residual(q + h * v, w)
    _, Jm, _ = cache.residual(q - h * v, w)
    gq = -psi @ ((Jp - Jm) / (2 * h))  # R_qq[v, e_i] = d/de J(q + e v) e_i (symmetric)
    hw = 1e-6 * w
    _, Jwp, _ = cache.residual(q, w + hw)
    _, Jwm, _ = cache.residual(q, w - hw)
    gw = -psi @ ((Jwp - Jwm) / (2 * hw)) @ v
    return R, J, Jw, g, gq, gw


def _border_vectors(J):
    U, _, Vt = np.linalg.svd(J)
    return U[:, -1], Vt[-1]


def locate_fold(prob: hb.HBProblem, q0, w0: float, *, tol: float = 1e-9,
                maxit: int = 30) -> FoldPoint:
    """The fold nearest ``(q0, w0)`` (a path point near a turning point), by Newton.

    ``tol``: relative step size at convergence (the continuation's own corrector tolerance
    by default). Cost: 5 AFT Jacobians per iteration, 3-6 iterations.
    """
    cache = hb._Cache(prob)
    q = np.array(q0, float)
    w = float(w0)
    qs = max(np.linalg.norm(q), 1e-300)
    _, J, _ = cache.residual(q, w)
    b, c = _border_vectors(J)
    n = len(q)
    it = 0
    for it in range(1, maxit + 1):
        try:
            R, J, Jw, g, gq, gw = _g_and_grad(cache, q, w, b, c, qs)
            A = np.zeros((n + 1, n + 1))
            A[:n, :n], A[:n, n] = J / prob.P, Jw / prob.P
            A[n, :n], A[n, n] = gq, gw
            F = np.r_[R / prob.P, g]
            # scale the unknowns (q by qs, w by w) for a well-conditioned solve
            S = np.r_[np.full(n, qs), w]
            dz = np.linalg.solve(A * S[None, :], -F) * S
        except np.linalg.LinAlgError:
            break
        if not np.all(np.isfinite(dz)):
            break
        q, w = q + dz[:n], w + dz[n]
        if np.linalg.norm(dz[:n]) <= tol * qs and abs(dz[n]) <= tol * w:
            R, _, _ = cache.residual(q, w)
            return FoldPoint(q, float(w), True, it, float(np.linalg.norm(R) / prob.P))
    R, _, _ = cache.residual(q, w)
    return FoldPoint(q, float(w), False, it, float(np.linalg.norm(R) / prob.P))


def path_folds(prob: hb.HBProblem, path: hb.HBPath, *, tol: float = 1e-9) -> pd.DataFrame:
    """Every turning point of ``path`` (sign change of ``dw`` along it), located by
    :func:`locate_fold` from the path point nearest the turn.

    Columns ``w_rad_s, f_Hz, X_1_m, kind`` (``upper`` where ``w`` has a local maximum along
    the path, the jump down of an upward sweep; ``lower`` at a minimum), ``iterations``,
    ``residual``, ``converged``, ``index``. A fold whose Newton fails keeps the path point
    (``converged`` False): the caller decides.
    """
    dw = np.diff(path.w)
    rows = []
    for i in np.nonzero(np.sign(dw[:-1]) * np.sign(dw[1:]) < 0)[0] + 1:
        fp = locate_fold(prob, path.q[i], float(path.w[i]), tol=tol)
        ok = fp.converged and abs(fp.w / path.w[i] - 1) < 0.5
        q, w = (fp.q, fp.w) if ok else (path.q[i], float(path.w[i]))
        rows.append({"index": int(i), "w_rad_s": w, "f_Hz": w / (2 * math.pi),
                     "X_1_m": float(np.hypot(q[0], q[1])),
                     "kind": "upper" if dw[i - 1] > 0 else "lower",
                     "iterations": fp.iterations, "residual": fp.residual, "converged": ok})
    return pd.DataFrame(rows, columns=["index", "w_rad_s", "f_Hz", "X_1_m", "kind", "iterations",
                                       "residual", "converged"])


# --------------------------------------------------------------------------- two parameters


def fold_curve(prob: hb.HBProblem, fold: FoldPoint, *, P_min: float, ds: float = 0.05,
               ds_min: float = 1e-6, ds_max: float = 0.3, max_steps: int = 400,
               tol: float = 1e-9) -> tuple[pd.DataFrame, dict | None]:
    """Continue a fold in the force amplitude from ``prob.P`` downwards (toward the cusp).

    Unknowns ``(q/q_s, w/w_f, P/P_0)``; pseudo-arclength in that scaled space, the first step
    toward lower ``P``. Stops at ``P_min``, after the cusp has been passed and the curve has
    come back to the starting ``P`` (the other fold), or after ``max_steps``.
    Returns the curve (``P_N, w_rad_s, f_Hz, X_1_m``) and the cusp (``P_N, w_rad_s, f_Hz,
    X_1_m``; None if not reached), the cusp refined by bisection on the sign of the tangent's
    ``P`` component to ``tol``. Cost: about 6 AFT Jacobians per Newton iteration.
    """
    cache = hb._Cache(prob)
    P0 = prob.P
    n = len(fold.q)
    qs, ws = max(np.linalg.norm(fold.q), 1e-300), fold.w
    e1 = np.zeros(n)
    e1[1] = 1.0  # the forcing's column (sin of the first harmonic)
    _, J, _ = cache.residual(fold.q, fold.w)
    b, c = _border_vectors(J)

    def system(y, t_row, y_pred):
        q, w, P = y[:n] * qs, y[n] * ws, y[n + 1] * P0
        R, J, Jw, g, gq, gw = _g_and_grad(cache, q, w, b, c, qs)
        R = R - (P - P0) * e1
        F = np.r_[R / P0, g, 0.0 if t_row is None else t_row @ (y - y_pred)]
        A = np.zeros((n + 2, n + 2))
        A[:n, :n], A[:n, n], A[:n, n + 1] = J * qs / P0, Jw * ws / P0, -e1
        A[n, :n], A[n, n] = gq * qs, gw * ws
        if t_row is not None:
            A[n + 1] = t_row
        return F, A

    def tangent(A, t_prev):
        M = A.copy()
        M[-1] = t_prev
        rhs = np.zeros(n + 2)
        rhs[-1] = 1.0
        t = np.linalg.solve(M, rhs)
        return t / np.linalg.norm(t)

    def correct(yp, t):
        y = yp.copy()
        for it in range(1, 16):
            F, A = system(y, t, yp)
            dy = np.linalg.solve(A, -F)
            y = y + dy
            if np.linalg.norm(dy) < tol * max(1.0, np.linalg.norm(y)):
                F, A = system(y, t, yp)
                return y, A, True, it
        return y, None, False, 15

    y = np.r_[fold.q / qs, 1.0, 1.0]
    _, A = system(y, None, None)
    t0 = np.zeros(n + 2)
    t0[-1] = -1.0
    t = tangent(A, t0)
    if t[-1] > 0:
        t = -t
    rows = [(P0, fold.w, fold.X_1)]
    cusp = None
    steps = 0
    while steps < max_steps:
        steps += 1
        try:
            y_new, A, ok, its = correct(y + ds * t, t)
        except np.linalg.LinAlgError:
            ok = False
        if not ok:
            ds *= 0.5
            if ds < ds_min:
                break
            continue
        try:
            t_new = tangent(A, t)
        except np.linalg.LinAlgError:
            break
        if t_new @ t < 0:
            t_new = -t_new
        if cusp is None and t[-1] < 0 <= t_new[-1]:
            cusp = _bisect_cusp(correct, tangent, y, t, ds, tol)
            if cusp is not None:
                qc, wc, Pc = cusp[:n] * qs, cusp[n] * ws, cusp[n + 1] * P0
                cusp = {"P_N": float(Pc), "w_rad_s": float(wc), "f_Hz": float(wc / (2 * math.pi)),
                        "X_1_m": float(np.hypot(qc[0], qc[1]))}
        y, t = y_new, t_new
        rows.append((y[n + 1] * P0, y[n] * ws, float(np.hypot(*(y[:2] * qs)))))
        if its <= 3:
            ds = min(ds * 1.5, ds_max)
        elif its > 6:
            ds = max(ds * 0.5, ds_min)
        if y[n + 1] * P0 < P_min or (cusp is not None and y[n + 1] >= 1.0):
            break
    df = pd.DataFrame(rows, columns=["P_N", "w_rad_s", "X_1_m"])
    df.insert(2, "f_Hz", df.w_rad_s / (2 * math.pi))
    return df, cusp


def _bisect_cusp(correct, tangent, y0, t0, ds, tol):
    """Arclength ``s`` in ``(0, ds)`` from ``y0`` where the tangent's P component changes sign."""
    lo, hi = 0.0, ds
    best = None
    for _ in range(60):
        s = 0.5 * (lo + hi)
        try:
            y, A, ok, _ = correct(y0 + s * t0, t0)
            if not ok:
                return best
            t = tangent(A, t0)
        except np.linalg.LinAlgError:
            return best
        if t @ t0 < 0:
            t = -t
        best = y
        if t[-1] < 0:
            lo = s
        else:
            hi = s
        if hi - lo < tol:
            break
    return best


def cusp_exponent(m: float, n: float) -> float:
    """``b`` of the force group ``P c^b k^d M^e`` of the power-law oscillator:
    ``b = 2m/(n(1+m) - 2m)``; the cusp force scales as ``P_cusp ~ c^(-b)`` at fixed ``k, M``.
    Infinite (no jump for any ``P``) when ``n(1+m) = 2m`` (the linear system, among others)."""
    den = n * (1 + m) - 2 * m
    return math.inf if den == 0 else 2 * m / den


def cusp_scaling(P_cusp_ref: float, c_ref: float, c, m: float, n: float) -> np.ndarray:
    """The cusp force for damper coefficients ``c`` from one computed cusp ``(c_ref, P_cusp_ref)``
    (exact for power-law elements at fixed ``k, M``): below it no frequency has a jump."""
    b = cusp_exponent(m, n)
    return P_cusp_ref * (np.asarray(c, float) / c_ref) ** (-b)
