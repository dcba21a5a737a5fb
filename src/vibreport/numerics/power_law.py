"""Equivalent linearization and first-harmonic response of power-law springs and dampers.

Elements (sign preserving, powers ``m, n > 0``)::

    F_s(x) = k_m |x|^m sgn(x)        F_d(v) = c_n |v|^n sgn(v)

**Equivalent coefficients** for ``x = X sin(theta)``:

* damper, equal energy per cycle (= first-harmonic balance of the quadrature part):
  ``c_eq = gamma(n) c_n (X w)^(n-1)``,
  ``gamma(p) = (4/pi) int_0^(pi/2) cos^(p+1) = (2/sqrt(pi)) Gamma(p/2+1)/Gamma(p/2+3/2)``;
  ``gamma(2) = 8/(3 pi)`` is the V^2 damper and ``gamma(0) = 4/pi`` Coulomb friction
  (:mod:`vibreport.numerics.linearization`, ``c_eq_harmonic``);
* spring, equal potential energy at the turning point (``energy``):
  ``k_eq = 2/(m+1) k_m X^(m-1)``;
* spring, first-harmonic balance / describing function (``harmonic_balance``):
  ``k_eq = gamma(m) k_m X^(m-1)`` (``3/4`` for the cubic spring);
* the exact free-oscillation (backbone) frequency
  ``w^2 = kappa_ex(m) k_m X^(m-1)/M``, ``kappa_ex = (pi/(2 J))^2 2/(m+1)``,
  ``J = Gamma(1/p) Gamma(1/2)/(p Gamma(1/p+1/2))``, ``p = m+1``.

**Prescribed force** ``P``: every positive root of the first-harmonic amplitude equation
``G(X) = S^2 + D^2 - P^2``, ``S = kappa k_m X^m - M w^2 X``, ``D = gamma(n) c_n w^n X^n``.
All roots lie in ``(0, X_D]``, ``X_D = (P/(gamma(n) c_n w^n))^(1/n)``; they are bracketed
on a log grid (with a tangency guard) and refined by a compiled Illinois (bracketed
secant) iteration. A root is stable iff ``G'(X) > 0`` (slow flow of the averaged
equations); folds are ``G = G' = 0``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit
from scipy import integrate, optimize, special

__all__ = [
    "CRITERIA",
    "ForcedRoots",
    "PowerLawSystem",
    "backbone",
    "cubic_discriminant_folds",
    "cubic_oracle_roots",
    "folds",
    "forced_roots",
    "gamma_factor",
    "gamma_factor_quadrature",
    "kappa",
    "kappa_exact",
    "prescribed_amplitude",
    "spring_J",
]

#: spring linearization criteria
CRITERIA = ("energy", "harmonic_balance")


# --------------------------------------------------------------------------- factors


def gamma_factor(p):
    """``gamma(p) = (4/pi) int_0^(pi/2) cos^(p+1)(t) dt`` (closed form), dimensionless."""
    p = np.asarray(p, dtype=float)
    return 2.0 / np.sqrt(np.pi) * np.exp(special.gammaln(p / 2 + 1) - special.gammaln(p / 2 + 1.5))


def gamma_factor_quadrature(p: float) -> float:
    """:func:`gamma_factor` by adaptive quadrature (test oracle)."""
    val = integrate.quad(lambda t: math.cos(t) ** (p + 1), 0.0, math.pi / 2,
                         epsabs=0.0, epsrel=1e-13, limit=200)[0]
    return 4.0 / math.pi * val


def spring_J(m):
    """``J(m) = int_0^1 (1 - u^(m+1))^(-1/2) du`` (closed form)."""
    p = np.asarray(m, dtype=float) + 1.0
    return np.exp(special.gammaln(1 / p) + special.gammaln(0.5) - np.log(p)
                  - special.gammaln(1 / p + 0.5))


def kappa(m, criterion: str):
    """Spring linearization factor: ``2/(m+1)`` (energy) or ``gamma(m)`` (harmonic balance)."""
    m = np.asarray(m, dtype=float)
    if criterion == "energy":
        return 2.0 / (m + 1.0)
    if criterion == "harmonic_balance":
        return gamma_factor(m)
    raise ValueError(f"unknown criterion {criterion!r}; one of {CRITERIA}")


def kappa_exact(m):
    """Factor of the exact backbone ``w^2 = kappa_ex k_m X^(m-1)/M``."""
    m = np.asarray(m, dtype=float)
    return (np.pi / (2 * spring_J(m))) ** 2 * 2.0 / (m + 1.0)


# --------------------------------------------------------------------------- system


@dataclass(frozen=True)
class PowerLawSystem:
    """``M x'' + c_n |x'|^n sgn x' + k_m |x|^m sgn x = P sin(w t)`` (SI)."""

    M: float  #: kg
    k_m: float  #: N/m^m
    m: float
    c_n: float  #: N s^n/m^n
    n: float

    def k_eq(self, X, criterion: str):
        """Equivalent stiffness, N/m (independent of the frequency)."""
        return kappa(self.m, criterion) * self.k_m * np.asarray(X, dtype=float) ** (self.m - 1)

    def c_eq(self, X, w):
        """Equivalent dashpot, N s/m."""
        return gamma_factor(self.n) * self.c_n * (np.asarray(X, float) * np.asarray(w, float)) ** (
            self.n - 1)

    def w_n(self, X, criterion: str):
        """Amplitude-dependent natural frequency ``sqrt(k_eq/M)``, rad/s."""
        return np.sqrt(self.k_eq(X, criterion) / self.M)

    def zeta_eq(self, X, w, criterion: str):
        """Equivalent damping ratio ``c_eq/(2 sqrt(k_eq M))``."""
        return self.c_eq(X, w) / (2 * np.sqrt(self.k_eq(X, criterion) * self.M))


def backbone(sys: PowerLawSystem, X, kind: str):
    """Backbone ``w(X)``, rad/s: ``energy``, ``harmonic_balance`` or ``exact``."""
    X = np.asarray(X, dtype=float)
    kap = kappa_exact(sys.m) if kind == "exact" else kappa(sys.m, kind)
    return np.sqrt(kap * sys.k_m * X ** (sys.m - 1) / sys.M)


def prescribed_amplitude(sys: PowerLawSystem, X, w, criterion: str) -> dict[str, np.ndarray]:
    """The source's (3.14)-(3.17) at amplitude ``X`` and frequency ``w`` (broadcast).

    Returns ``TR`` (first-harmonic force transmissibility), ``phase`` (the lag ``phi`` of
    ``x = X sin(wt - phi)``, in ``[0, pi]``), ``P`` (force needed, N), ``w_n`` and ``r``.
    """
    X, w = np.broadcast_arrays(np.asarray(X, float), np.asarray(w, float))
    k = sys.k_eq(X, criterion)
    cw = sys.c_eq(X, w) * w
    s = k - sys.M * w**2
    TR = np.sqrt(k**2 + cw**2) / np.sqrt(s**2 + cw**2)
    wn = np.sqrt(k / sys.M)
    return {"TR": TR, "phase": np.arctan2(cw, s), "P": X * np.sqrt(s**2 + cw**2),
            "w_n": wn, "r": w / wn}


# --------------------------------------------------------------------------- forced response


@dataclass(frozen=True)
class ForcedRoots:
    """All first-harmonic roots on a frequency grid (flat, one row per root)."""

    w: np.ndarray  #: rad/s
    X: np.ndarray  #: m
    stable: np.ndarray  #: bool
    index: np.ndarray  #: index into the frequency grid
    count: np.ndarray  #: number of roots per grid frequency


def _G(sys, kap, gam, P, X, w):
    S = kap * sys.k_m * X**sys.m - sys.M * w**2 * X
    D = gam * sys.c_n * w**sys.n * X**sys.n
    return S * S + D * D - P * P


def _dG(sys, kap, gam, P, X, w):
    S = kap * sys.k_m * X**sys.m - sys.M * w**2 * X
    D = gam * sys.c_n * w**sys.n * X**sys.n
    return 2 * S * (sys.m * kap * sys.k_m * X ** (sys.m - 1) - sys.M * w**2) + 2 * D * sys.n * D / X


def forced_roots(sys: PowerLawSystem, P: float, w, criterion: str, *,
                 decades: float = 12.0, samples: int = 3000) -> ForcedRoots:
    """Every positive root of ``G(X; w) = 0`` at each frequency of ``w`` (rad/s).

    Log grid from ``X_D 10^-decades`` (or lower: one decade below the smallest amplitude a
    root can have, so that a root is never below the grid) to ``X_D e^0.01`` (``samples``
    points), sign changes
    refined in ``ln X``; tangency guard at sampled local minima of ``G/P^2`` in (0, 1e-2).
    """
    w = np.atleast_1d(np.asarray(w, dtype=float))
    kap = float(kappa(sys.m, criterion))
    gam = float(gamma_factor(sys.n))
    lnXD = np.log(P / (gam * sys.c_n * w**sys.n)) / sys.n
    # every root lies above X_low, where kappa k X^m + M w^2 X + gamma c w^n X^n = P (that sum
    # bounds sqrt(S^2 + D^2) from above and grows with X): the grid reaches one decade below it
    lo = _lower_bound(lnXD, kap * sys.k_m, sys.m, sys.M * w**2, gam * sys.c_n * w**sys.n, sys.n,
                      float(P))
    need = float(np.max(lnXD - lo)) / np.log(10.0) + 1.0
    base = np.linspace(-max(decades, need) * np.log(10.0), 0.01, samples)
    # ln X on the grid is lnXD[i] + base[j] (never formed: rows x samples doubles per call)
    # G/P^2 - 1 on the grid (compiled scan): X^p = X_D^p e^(p base), no powers on the 2-D grid
    a = kap * sys.k_m * np.exp(sys.m * lnXD) / P
    b = sys.M * w**2 * np.exp(lnXD) / P
    d = gam * sys.c_n * w**sys.n * np.exp(sys.n * lnXD) / P
    iw, js, tw, tj, zw, zj = _scan(a, b, d, np.exp(sys.m * base), np.exp(base),
                                   np.exp(sys.n * base))
    brackets = [(iw, lnXD[iw] + base[js], lnXD[iw] + base[js + 1])]
    iz, jz = zw, zj
    # tangency guard: a dip below zero between samples
    for i, j in zip(tw, tj, strict=True):
        lo, hi = lnXD[i] + base[j], lnXD[i] + base[j + 2]
        fun = lambda t, i=i: _G(sys, kap, gam, P, math.exp(t), w[i]) / P**2
        res = optimize.minimize_scalar(fun, bounds=(lo, hi), method="bounded",
                                       options={"xatol": 1e-14})
        if res.fun < 0:
            brackets.append((np.array([i, i]), np.array([lo, res.x]), np.array([res.x, hi])))
    ii = np.concatenate([b[0] for b in brackets])
    a = np.concatenate([b[1] for b in brackets])
    b = np.concatenate([b[2] for b in brackets])

    roots = _illinois_G(a, b, kap * sys.k_m, sys.m, sys.M * w[ii] ** 2, gam * sys.c_n * w[ii] ** sys.n,
                        sys.n, float(P))
    ii = np.concatenate([ii, iz])
    roots = np.concatenate([roots, lnXD[iz] + base[jz]])
    order = np.lexsort((roots, ii))
    ii, X = ii[order], np.exp(roots[order])
    stable = _dG(sys, kap, gam, P, X, w[ii]) > 0
    count = np.bincount(ii, minlength=len(w))
    return ForcedRoots(w=w[ii], X=X, stable=stable, index=ii, count=count)


@njit(cache=True)
def _lower_bound(lnXD, ak, m, Mw2, dc, n, P):
    """Per row, ``ln X`` (48 bisections in ``[ln X_D - 200, ln X_D]``: to 1e-12) just below
    where ``ak X^m + Mw2 X + dc X^n`` reaches ``P``: every root of ``G`` lies above it (the
    bound only sets how many decades the root scan's grid spans, plus one)."""
    out = np.empty(len(lnXD))
    for i in range(len(lnXD)):
        lo, hi = lnXD[i] - 200.0, lnXD[i]
        for _ in range(48):
            mid = 0.5 * (lo + hi)
            Xm = math.exp(mid)
            if ak * Xm**m + Mw2[i] * Xm + dc[i] * Xm**n > P:
                hi = mid
            else:
                lo = mid
        out[i] = lo
    return out


@njit(cache=True, inline="always")
def _g_ln(t, ak, m, Mw2, dc, n, P):
    """``G(e^t)/P^2`` (as :func:`_G`)."""
    X = math.exp(t)
    S = ak * X**m - Mw2 * X
    D = dc * X**n
    return (S * S + D * D - P * P) / P**2


@njit(cache=True)
def _illinois_G(a, b, ak, m, Mw2, dc, n, P, iters=200, rtol=1e-15):
    """The root in ``ln X`` of ``G/P^2`` in each bracket ``[a_i, b_i]`` by Illinois (bracketed
    secant with the stale end's value halved when the same side is kept twice), one bracket
    at a time, each stopping when its own bracket is below ``rtol``."""
    out = np.empty(len(a))
    for i in range(len(a)):
        lo, hi = a[i], b[i]
        fa = _g_ln(lo, ak, m, Mw2[i], dc[i], n, P)
        fb = _g_ln(hi, ak, m, Mw2[i], dc[i], n, P)
        side = 0
        for _ in range(iters):
            denom = fb - fa
            c = hi - fb * (hi - lo) / denom if denom != 0 else 0.5 * (lo + hi)
            c = min(max(c, min(lo, hi)), max(lo, hi))
            fc = _g_ln(c, ak, m, Mw2[i], dc[i], n, P)
            left = np.sign(fc) == np.sign(fa)  # root in [c, hi]
            if left:
                lo, fa = c, fc
                if side == 1:
                    fb *= 0.5
                side = 1
            else:
                hi, fb = c, fc
                if side == -1:
                    fa *= 0.5
                side = -1
            if abs(hi - lo) <= rtol * max(abs(lo), 1.0) or fc == 0:
                break
        out[i] = lo if abs(fa) < abs(fb) else hi
    return out


@njit(cache=True)
def _scan(a, b, d, em, e1, en):
    """Sign changes, exact zeros and shallow local minima (0 < g < 1e-2) of
    ``g_ij = (a_i em_j - b_i e1_j)^2 + (d_i en_j)^2 - 1`` along each row."""
    nr, ns = len(a), len(em)
    cap = 16 * nr + 16
    iw = np.empty(cap, np.int64)
    js = np.empty(cap, np.int64)
    tw = np.empty(cap, np.int64)
    tj = np.empty(cap, np.int64)
    zw = np.empty(cap, np.int64)
    zj = np.empty(cap, np.int64)
    nb = nt = nz = 0
    for i in range(nr):
        g0 = 0.0
        g1 = 0.0
        for j in range(ns):
            S = a[i] * em[j] - b[i] * e1[j]
            D = d[i] * en[j]
            g = S * S + D * D - 1.0
            if j >= 1:
                if g0 * g < 0 and nb < cap:
                    iw[nb] = i
                    js[nb] = j - 1
                    nb += 1
                if j >= 2 and 0 < g0 < 1e-2 and g0 < g1 and g0 < g and nt < cap:
                    tw[nt] = i
                    tj[nt] = j - 2
                    nt += 1
            if g == 0.0 and 0 < j < ns - 1 and nz < cap:
                zw[nz] = i
                zj[nz] = j
                nz += 1
            g1 = g0
            g0 = g
    return iw[:nb], js[:nb], tw[:nt], tj[:nt], zw[:nz], zj[:nz]


def folds(sys: PowerLawSystem, P: float, w_grid, criterion: str, *,
          roots: ForcedRoots | None = None, **scan) -> list[dict]:
    """Fold (jump) points ``G = G' = 0`` between grid frequencies where the root count changes.

    Each fold: ``w`` (rad/s), ``X`` (the coalescing amplitude, m) and ``X_jump`` (the
    remaining root the response jumps to, m).
    """
    w_grid = np.asarray(w_grid, dtype=float)
    fr = roots if roots is not None else forced_roots(sys, P, w_grid, criterion, **scan)
    kap = float(kappa(sys.m, criterion))
    gam = float(gamma_factor(sys.n))
    out = []
    for i in np.nonzero(np.diff(fr.count) != 0)[0]:
        inside = i if fr.count[i] > fr.count[i + 1] else i + 1
        Xs = fr.X[fr.index == inside]
        if len(Xs) < 3:
            continue
        gaps = np.diff(np.log(Xs))
        j = int(np.argmin(gaps))
        s0 = 0.5 * (np.log(Xs[j]) + np.log(Xs[j + 1]))
        w0 = w_grid[inside]
        scale_w = w0

        def eqs(y, scale_w=scale_w):
            X, w = math.exp(y[0]), y[1] * scale_w
            return [_G(sys, kap, gam, P, X, w) / P**2,
                    X * _dG(sys, kap, gam, P, X, w) / P**2]

        sol, _, ier, _ = optimize.fsolve(eqs, [s0, 1.0], full_output=True, xtol=1e-13)
        Xf, wf = math.exp(sol[0]), sol[1] * scale_w
        others = forced_roots(sys, P, [wf], criterion, **scan).X
        far = others[np.abs(np.log(others / Xf)) > 0.05]
        out.append({"w": wf, "X": Xf, "X_jump": float(far[0]) if len(far) else math.nan,
                    "converged": ier == 1})
    return out


def cubic_oracle_roots(sys: PowerLawSystem, P: float, w: float, criterion: str) -> np.ndarray:
    """Roots for ``m = 3, n = 1`` from the cubic in ``z = X^2`` (companion matrix)."""
    if sys.m != 3.0 or sys.n != 1.0:
        raise ValueError("the cubic oracle needs m = 3 and n = 1")
    A, B, C = float(kappa(3.0, criterion)) * sys.k_m, sys.M * w**2, sys.c_n * w
    z = np.roots([A * A, -2 * A * B, B * B + C * C, -P * P])
    z = z[(np.abs(z.imag) < 1e-9 * np.abs(z)) & (z.real > 0)].real
    return np.sort(np.sqrt(z))


def cubic_discriminant_folds(sys: PowerLawSystem, P: float, w_lo: float, w_hi: float,
                             criterion: str, num: int = 4000) -> np.ndarray:
    """Fold frequencies (m = 3, n = 1): zeros of the cubic's discriminant in ``w``."""
    A = float(kappa(3.0, criterion)) * sys.k_m

    def disc(w):
        a, b = A * A, -2 * A * sys.M * w**2
        c, d = (sys.M * w**2) ** 2 + (sys.c_n * w) ** 2, -P * P
        return (18 * a * b * c * d - 4 * b**3 * d + b * b * c * c - 4 * a * c**3
                - 27 * a * a * d * d)

    ws = np.linspace(w_lo, w_hi, num)
    dv = disc(ws)
    idx = np.nonzero(np.sign(dv[:-1]) * np.sign(dv[1:]) < 0)[0]
    return np.array([optimize.brentq(disc, ws[i], ws[i + 1], xtol=1e-13, rtol=1e-15)
                     for i in idx])
