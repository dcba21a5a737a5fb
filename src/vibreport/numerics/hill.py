"""Stability of periodic solutions by Hill's method, a monodromy cross-check, and an attractor probe.

System (one degree of freedom): ``M x'' + f(x, x') = P sin(w t)`` with a periodic solution
``x(tau)``, ``tau = w t``. A perturbation obeys ``M dx'' + f_v(t) dx' + f_x(t) dx = 0`` with
the periodic coefficients ``f_x = df/dx``, ``f_v = df/dv`` on the orbit. Hill's method puts
``dx = exp(lam t) sum_k p_k exp(i k w t)`` (``k`` in a truncated set ``ks``) and gets the
quadratic eigenvalue problem::

    [lam^2 M I + lam (2 i w M D + C) + (-w^2 M D^2 + i w C D + K)] p = 0,
    D = diag(ks),  C_ab = F_v[ks_a - ks_b],  K_ab = F_x[ks_a - ks_b]

with ``F_x[j], F_v[j]`` the complex Fourier coefficients of ``f_x, f_v`` (from the AFT samples,
the same samples the harmonic-balance Jacobian uses: the Hill matrix at ``lam = 0`` is that
Jacobian written in exponentials). Its ``2 len(ks)`` eigenvalues are the two Floquet
exponents repeated at every shift ``lam + i j w`` (plus truncation artefacts). The two
physical ones are chosen by **eigenvector symmetry** (Lazarus & Thomas 2010; Krack & Gross
2019, section 5.2): the shifted copies carry the same eigenvector moved by ``j`` harmonics,
so the representative is the one whose participation ``|p_k|^2`` is centred on ``k = 0``
(smallest ``|sum k |p_k|^2 / sum |p_k|^2|``); truncation artefacts sit at the edge of ``ks``
and are never chosen. Equivalent exponents (differing by a multiple of the base frequency
times ``i``) are taken once.

Symmetric solutions (odd harmonics only, ``x(tau + pi) = -x(tau)``, odd ``f``) have
``T/2``-periodic coefficients: only even ``j`` occur, and the Hill problem of the even
harmonics alone (half the size, an eighth of the cost) gives the exponents modulo ``2 i w``,
i.e. the multipliers ``nu`` of the half-period map. With ``mu = nu^2`` the period multiplier:
``nu -> +1`` is a fold, ``nu -> -1`` a **symmetry-breaking** bifurcation (``mu -> +1`` with an
eigenvector of even harmonics), ``nu -> +-i`` period doubling (``mu -> -1``), a complex pair
elsewhere Neimark-Sacker.

Liouville: ``mu_1 mu_2 = exp(-T <f_v>/M)`` exactly, i.e. the exponents' real parts sum to
``-<f_v>/M``; :func:`floquet` reports the violation as ````partner_gap``: the second exponent
is chosen as the eigenvalue nearest the first's Liouville partner, and its distance is a
truncation indicator). For one degree of freedom with ``<f_v> > 0`` a complex pair has
``|mu| < 1``, so a Neimark-Sacker bifurcation cannot occur; the classification keeps it for
generality.

All functions are vectorized over path points (leading axis).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numba import njit
from scipy import integrate

from vibreport.numerics import periodic_response as pr

__all__ = ["Attractor", "Floquet", "classify_attractor", "classify_path", "floquet",
           "floquet_discrete", "floquet_from_coefficients", "monodromy", "orbit_samples", "shoot_orbit"]


# --------------------------------------------------------------------------- Hill


@dataclass(frozen=True)
class Floquet:
    """Floquet data per path point (leading axis)."""

    w: np.ndarray  #: rad/s
    exponents: np.ndarray  #: (points, 2) complex, 1/s, representatives of the Floquet exponents
    multipliers: np.ndarray  #: (points, 2) complex, per period T: exp(lam T)
    half_multipliers: np.ndarray | None  #: (points, 2) half-period map (symmetric basis), else None
    centroid: np.ndarray  #: (points, 2) participation centroid of the chosen eigenvectors
    partner_gap: np.ndarray  #: |lam_2 - (Liouville partner of lam_1)| / w: truncation indicator
    K: np.ndarray  #: Hill truncation used per point
    symmetric: bool

    @property
    def max_abs_multiplier(self) -> np.ndarray:
        return np.max(np.abs(self.multipliers), axis=1)

    @property
    def stable(self) -> np.ndarray:
        """Every multiplier inside the unit circle (strictly)."""
        return np.max(self.exponents.real, axis=1) < 0.0


def orbit_samples(q, orders, w, N):
    """``x`` and ``v = dx/dt`` at ``N`` samples of one period for coefficient rows ``q``.

    ``q`` (points, 2 len(orders)) holds ``a_k, b_k`` interleaved (``x = sum a_k cos k tau +
    b_k sin k tau``), as :mod:`vibreport.numerics.harmonic_balance` stores them; ``w`` (points,).
    """
    q = np.atleast_2d(np.asarray(q, float))
    k = np.asarray(orders, float)
    tau = 2 * np.pi * np.arange(N) / N
    c, s = np.cos(np.outer(tau, k)), np.sin(np.outer(tau, k))
    a, b = q[:, 0::2], q[:, 1::2]
    x = a @ c.T + b @ s.T
    dx = (-a * k) @ s.T + (b * k) @ c.T
    return x, np.asarray(w, float)[:, None] * dx


def _real_basis(ks):
    """``S`` with ``c = S r``: exponential coefficients ``c_k`` (``ks``, symmetric about 0) from
    the real ones ``r = (a_0, a_k1, b_k1, ...)`` of ``a_0 + sum a_k cos + b_k sin``."""
    n = len(ks)
    S = np.zeros((n, n), complex)
    pos = {int(k): j for j, k in enumerate(ks)}
    col = 0
    for k in sorted(int(k) for k in ks if k >= 0):
        if k == 0:
            S[pos[0], col] = 1.0
            col += 1
            continue
        S[pos[k], col], S[pos[-k], col] = 0.5, 0.5
        S[pos[k], col + 1], S[pos[-k], col + 1] = -0.5j, 0.5j
        col += 2
    return S


def _eig_select(A0, A1, M, ks, w, base, fv0):
    """Hill eigenproblem per point; the two Floquet exponents (one degree of freedom).

    The first is the eigenvalue whose eigenvector is centred on ``k = 0`` (smallest
    ``|centroid|``, the symmetry criterion). The second is the eigenvalue nearest (modulo
    ``i base w``) to the first's Liouville partner ``-<f_v>/M - conj-free(lam_1)``, i.e. the
    exponent that completes ``lam_1 + lam_2 = -<f_v>/M`` (mod ``i base w``); the distance is
    returned as the truncation indicator ``gap`` (relative to ``w``). Both are folded into
    ``|Im lam| <= base w / 2``.
    """
    P, n, _ = A0.shape
    # real form (cos/sin basis: the harmonic-balance Jacobian's own), three times cheaper
    S = _real_basis(ks)
    Si = np.linalg.inv(S)
    L = np.zeros((P, 2 * n, 2 * n))
    L[:, :n, n:] = np.eye(n)
    L[:, n:, :n] = -(Si @ A0 @ S).real / M
    L[:, n:, n:] = -(Si @ A1 @ S).real / M
    lam, vec = np.linalg.eig(L)
    p = S @ vec[:, :n, :]  # displacement part of each eigenvector, exponential basis
    wgt = np.abs(p) ** 2
    wgt /= np.maximum(wgt.sum(axis=1, keepdims=True), 1e-300)
    cen = np.einsum("k,pkj->pj", ks.astype(float), wgt)
    idx = np.arange(P)
    j1 = np.argmin(np.abs(cen), axis=1)
    l1 = lam[idx, j1]
    Wb = base * w
    target = -fv0 / M - l1  # lam_2 = -<f_v>/M - lam_1 (mod i base w)
    d = lam - target[:, None]
    im = (d.imag / Wb[:, None] + 0.5) % 1.0 - 0.5
    dist = np.hypot(d.real / w[:, None], im * base)
    dist[idx, j1] = np.inf
    j2 = np.argmin(dist, axis=1)
    l2 = lam[idx, j2]
    gap = dist[idx, j2]
    out = np.stack([l1, l2], axis=1)
    c = np.stack([cen[idx, j1], cen[idx, j2]], axis=1)
    shift = np.round(out.imag / Wb[:, None])
    return out - 1j * shift * Wb[:, None], c - shift * base, gap


def floquet(M: float, force: Callable, x, v, w, *, K: int, symmetric: bool = False) -> Floquet:
    """Floquet exponents by Hill's method for sampled orbits ``x, v`` (points, N) at ``w`` (points,).

    ``force(x, v) -> (f, df/dx, df/dv)`` (vectorized, as :class:`harmonic_balance.HBProblem`).
    ``K``: perturbation harmonics ``-K..K`` (``symmetric``: the even ones ``-2K..2K`` only, for
    orbits with ``x(tau + pi) = -x(tau)`` and an odd ``f``). ``N`` must exceed ``4 K``
    (``8 K`` symmetric) so the coefficient differences are not aliased.
    Cost: ``points x (2 (2K + 1))^3`` (one dense eigenproblem per point).
    """
    x, v = np.atleast_2d(x), np.atleast_2d(v)
    w = np.atleast_1d(np.asarray(w, float))
    _Pn, N = x.shape
    ks = np.arange(-2 * K, 2 * K + 1, 2) if symmetric else np.arange(-K, K + 1)
    if 2 * (ks.max() - ks.min()) >= N:
        raise ValueError(f"{N} samples alias the Hill matrix of harmonics {ks.min()}..{ks.max()}")
    _, fx, fv = force(x, v)
    fx = np.broadcast_to(fx, x.shape)
    fv = np.broadcast_to(fv, x.shape)
    Fx, Fv = np.fft.fft(fx, axis=1) / N, np.fft.fft(fv, axis=1) / N
    diff = (ks[:, None] - ks[None, :]) % N
    Kx, C = Fx[:, diff], Fv[:, diff]
    D = ks.astype(float)
    iw = 1j * w[:, None, None]
    A1 = 2 * M * iw * np.diag(D)[None] + C
    A0 = -M * (w[:, None, None] ** 2) * np.diag(D**2)[None] + C * (iw * D[None, None, :]) + Kx
    base = 2 if symmetric else 1
    fv0 = Fv[:, 0].real
    lam, cen, gap = _eig_select(A0, A1, M, ks, w, base, fv0)
    T = 2 * np.pi / w
    with np.errstate(over="ignore", under="ignore"):  # |mu| of a far-unstable orbit: inf is honest
        mu = np.exp(lam * T[:, None])
        nu = np.exp(lam * T[:, None] / 2) if symmetric else None
    return Floquet(w=w, exponents=lam, multipliers=mu, half_multipliers=nu, centroid=cen,
                   partner_gap=gap, K=np.full(len(w), K), symmetric=symmetric)


def auto_order(M, force, x, v, w, kmax: int, factor: float = 2.0) -> np.ndarray:
    """Highest perturbation harmonic per point: ``max(kmax + 1, factor w_loc/w + 2)``.

    ``w_loc = sqrt(max f_x / M)`` is the orbit's highest local natural frequency; the
    eigenvectors of the Floquet exponents spread over harmonics up to about ``w_loc/w``,
    so the truncation follows the system, not a fixed count.
    """
    _, fx, _ = force(x, v)
    fx = np.broadcast_to(fx, np.shape(x))
    wl = np.sqrt(np.maximum(fx.max(axis=1), 0.0) / M)
    return np.maximum(kmax + 1, np.ceil(factor * wl / np.asarray(w, float)) + 2).astype(int)


def floquet_from_coefficients(M, force, q, orders, w, *, N: int = 256, K=None,
                              symmetric: bool | None = None, factor: float = 2.0) -> Floquet:
    """:func:`floquet` for harmonic-balance coefficient rows ``q`` (layout of :func:`orbit_samples`).

    ``symmetric`` defaults to True if every order is odd. ``K`` (perturbation harmonics
    ``-K..K``, symmetric ``-2K..2K``): an int for every point, or None for
    :func:`auto_order` per point (points grouped by their ``K``, one batch each). ``K`` is
    capped by the aliasing limit of ``N``; the capped points show in ``partner_gap``.
    """
    orders = np.asarray(orders)
    if symmetric is None:
        symmetric = bool(np.all(orders % 2 == 1))
    w = np.atleast_1d(np.asarray(w, float))
    x, v = orbit_samples(q, orders, w, N)
    base = 2 if symmetric else 1
    cap = (N - 1) // (4 * base)
    if K is None:
        Ks = np.minimum(-(-auto_order(M, force, x, v, w, int(orders.max()), factor) // base), cap)
    else:
        Ks = np.full(len(w), min(int(K), cap))
    Ks = np.maximum(Ks, 1)
    P = len(w)
    lam = np.empty((P, 2), complex)
    cen = np.empty((P, 2))
    gap = np.empty(P)
    for k in np.unique(Ks):
        sel = np.nonzero(Ks == k)[0]
        f = floquet(M, force, x[sel], v[sel], w[sel], K=int(k), symmetric=symmetric)
        lam[sel], cen[sel], gap[sel] = f.exponents, f.centroid, f.partner_gap
    T = 2 * np.pi / w
    with np.errstate(over="ignore", under="ignore"):
        mu = np.exp(lam * T[:, None])
        nu = np.exp(lam * T[:, None] / 2) if symmetric else None
    return Floquet(w=w, exponents=lam, multipliers=mu, half_multipliers=nu, centroid=cen,
                   partner_gap=gap, K=Ks, symmetric=symmetric)


@njit(cache=True)
def _exp_chain(fx, fv, M, h):
    """Per row ``p``: ``prod_j expm(A_pj h_p)`` (later steps on the left) of the variational
    matrices ``A = [[0, 1], [-f_x/M, -f_v/M]]``, each exponential in closed form.

    With ``A = t I + B``, ``B^2 = s^2 I``: ``expm(A h) = c0 I + c1 B``, ``c0 = (e^((t+s)h) +
    e^((t-s)h))/2``, ``c1 = (e^((t+s)h) - e^((t-s)h))/(2 s)`` (for ``s^2 < 0``: ``e^(th)
    cos(|s| h)`` and ``e^(th) sin(|s| h)/|s|``); the exponents are the eigenvalues of ``A h``
    (real parts <= 0 for positive f_x, f_v), so nothing overflows however stiff the damper.
    """
    P, S = fx.shape
    out = np.empty((P, 2, 2))
    for p in range(P):
        hp = h[p]
        m00, m01, m10, m11 = 1.0, 0.0, 0.0, 1.0
        for j in range(S):
            a10, a11 = -fx[p, j] / M, -fv[p, j] / M
            t = 0.5 * a11  # (a00 + a11)/2 with a00 = 0
            b00, b01, b10, b11 = -t, 1.0, a10, a11 - t
            s2 = b00 * b00 + b01 * b10
            th = t * hp
            if abs(s2) * hp * hp < 1e-12:  # |s h| < 1e-6
                c0 = math.exp(th) * (1.0 + 0.5 * s2 * hp * hp)
                c1 = math.exp(th) * hp * (1.0 + s2 * hp * hp / 6.0)
            elif s2 > 0:
                sr = math.sqrt(s2)
                ep, em = math.exp(th + sr * hp), math.exp(th - sr * hp)
                c0, c1 = 0.5 * (ep + em), (ep - em) / (2.0 * sr)
            else:
                si = math.sqrt(-s2)
                e = math.exp(th)
                c0, c1 = e * math.cos(si * hp), e * math.sin(si * hp) / si
            e00, e01 = c0 + c1 * b00, c1 * b01
            e10, e11 = c1 * b10, c0 + c1 * b11
            m00, m01, m10, m11 = (e00 * m00 + e01 * m10, e00 * m01 + e01 * m11,
                                  e10 * m00 + e11 * m10, e10 * m01 + e11 * m11)
        out[p, 0, 0], out[p, 0, 1], out[p, 1, 0], out[p, 1, 1] = m00, m01, m10, m11
    return out


def floquet_discrete(M, force, q, orders, w, *, steps: int = 1024) -> np.ndarray:
    """Floquet multipliers (points, 2) of the harmonic-balance orbits by a product of exact
    2x2 exponentials of the variational equation, coefficients frozen at each of ``steps``
    midpoints (exponential midpoint rule, second order in ``1/steps``, unconditionally stable
    for stiff dampers). A second method to Hill's, and the fallback where Hill's truncation
    is unresolved (``partner_gap`` large). Cost: ``points x steps`` 2x2 products.
    """
    w = np.atleast_1d(np.asarray(w, float))
    q = np.atleast_2d(np.asarray(q, float))
    k = np.asarray(orders, float)
    tau = 2 * np.pi * (np.arange(steps) + 0.5) / steps
    c, s_ = np.cos(np.outer(tau, k)), np.sin(np.outer(tau, k))
    a, b = q[:, 0::2], q[:, 1::2]
    x = a @ c.T + b @ s_.T
    v = w[:, None] * ((-a * k) @ s_.T + (b * k) @ c.T)
    _, fx, fv = force(x, v)
    fx = np.ascontiguousarray(np.broadcast_to(fx, x.shape), dtype=float)
    fv = np.ascontiguousarray(np.broadcast_to(fv, x.shape), dtype=float)
    h = np.ascontiguousarray(2 * np.pi / w / steps)
    return np.linalg.eigvals(_exp_chain(fx, fv, float(M), h))


# --------------------------------------------------------------------------- bifurcations


def _kind_at(lam_c, w, symmetric, turning):
    """Name of the bifurcation whose critical exponent (unstable side) is ``lam_c``.

    Symmetric basis (even harmonics, exponents mod ``2 i w``): ``Im lam = 0`` means an
    eigenvector of even harmonics, a perturbation that breaks ``x(t + T/2) = -x(t)``:
    **symmetry breaking** (``mu -> +1``); ``Im lam = w`` an eigenvector of odd harmonics,
    inside the symmetric family: a **fold** if the path turns, else a branch point;
    ``Im lam = w/2``: **period doubling** (``mu -> -1``). Full basis: ``Im lam = 0`` fold or
    branch point, ``Im lam = w/2`` period doubling. Anything else: Neimark-Sacker.
    """
    base = 2 if symmetric else 1
    ph = (lam_c.imag / w) % base
    rel = min(ph, base - ph)  # |Im lam| / w folded into [0, base/2]
    tol = 0.02
    fold = "fold" if turning in (True, None) else "branch point"
    if symmetric and rel < tol:
        return "symmetry breaking"
    if symmetric and abs(rel - 1.0) < tol:
        return fold
    if not symmetric and rel < tol:
        return fold
    if abs(rel - 0.5) < tol:
        return "period doubling"
    return "Neimark-Sacker"


def classify_path(fl: Floquet, w_path=None) -> list[dict]:
    """Bifurcations along a path: every change of stability between neighbouring points.

    The crossing is placed by linear interpolation of the largest real part of the exponents;
    its kind is read from the critical exponent on the unstable side (see :func:`_kind_at`);
    ``turning``: the path's frequency turns within two points of the crossing (``w_path``).
    Returns dicts ``kind, index (before the crossing), w, multiplier, to_unstable``.
    """
    re = fl.exponents.real
    j = np.argmax(re, axis=1)
    rmax = re[np.arange(len(j)), j]
    w = fl.w if w_path is None else np.asarray(w_path, float)
    dw = np.diff(w)
    out = []
    for i in np.nonzero(np.sign(rmax[:-1]) != np.sign(rmax[1:]))[0]:
        a, b = rmax[i], rmax[i + 1]
        s = a / (a - b) if a != b else 0.5
        wc = w[i] + s * (w[i + 1] - w[i])
        # the critical exponent: the one of largest real part on the unstable side
        ic = i if a > b else i + 1
        lam_c = fl.exponents[ic, j[ic]]
        turning = None
        if w_path is not None:
            lo, hi = max(i - 2, 0), min(i + 2, len(dw) - 1)
            turning = bool(np.any(np.sign(dw[lo:hi + 1]) != np.sign(dw[lo])))
        kind = _kind_at(lam_c, fl.w[ic], fl.symmetric, turning)
        mu = complex(fl.multipliers[ic, j[ic]])
        out.append({"kind": kind, "index": int(i), "w": float(wc), "multiplier": mu,
                    "to_unstable": bool(b > a)})
    return out


# --------------------------------------------------------------------------- monodromy


def shoot_orbit(M, P, w, force: Callable, y0, *, rtol=1e-11, atol=1e-16, tol=1e-10, maxit=20):
    """The exact periodic orbit of ``M x'' + f(x, x') = P sin(w t)`` through ``y0 = (x0, v0)``.

    Newton on the period map ``phi_T(y) - y = 0`` with the monodromy matrix from the
    variational equations (DOP853). Returns ``(y0, Phi, converged)``; ``Phi``'s eigenvalues
    are the Floquet multipliers, stable or not (shooting does not need a stable orbit).
    """
    T = 2 * math.pi / w

    def rhs(t, z):
        x, v = z[0], z[1]
        f, fx, fv = force(np.array([x]), np.array([v]))
        f, fx, fv = float(np.ravel(f)[0]), float(np.ravel(fx)[0]), float(np.ravel(fv)[0])
        a = (P * math.sin(w * t) - f) / M
        Ph = z[2:].reshape(2, 2)
        A = np.array([[0.0, 1.0], [-fx / M, -fv / M]])
        return np.r_[v, a, (A @ Ph).ravel()]

    y = np.asarray(y0, float).copy()
    scale = np.array([max(abs(y[0]), 1e-300), max(abs(y[1]), 1e-300)])
    Phi = np.eye(2)
    for _ in range(maxit):
        sol = integrate.solve_ivp(rhs, (0.0, T), np.r_[y, np.eye(2).ravel()], method="DOP853",
                                  rtol=rtol, atol=np.r_[atol, atol * w, np.full(4, 1e-13)])
        yT, Phi = sol.y[:2, -1], sol.y[2:, -1].reshape(2, 2)
        r = yT - y
        try:
            dy = np.linalg.solve(Phi - np.eye(2), -r)
        except np.linalg.LinAlgError:  # a multiplier exactly 1 (a fold): no Newton step
            return y, Phi, False
        y = y + dy
        if np.all(np.abs(dy) <= tol * scale):
            return y, Phi, True
    return y, Phi, False


def monodromy(M, P, w, force, y0, **kw) -> np.ndarray:
    """Floquet multipliers (2,) of the exact orbit through ``y0`` (see :func:`shoot_orbit`)."""
    _, Phi, ok = shoot_orbit(M, P, w, force, y0, **kw)
    if not ok:
        return np.full(2, np.nan + 0j)
    return np.linalg.eigvals(Phi)


# --------------------------------------------------------------------------- attractor probe


@njit(cache=True)
def _periods_capped(x, v, n_periods, sub, Mi, k, m, c, n, eps, P, w, rtol, atol, xscale, cap):
    """``sub`` samples per period for ``n_periods`` periods (row j: the state at t = j T/sub),
    and the accepted steps taken; at most ``cap`` steps: the rows after the budget ran out are
    NaN (a stiff regularized damper needs tiny steps)."""
    T = 2.0 * math.pi / w
    kx = np.zeros(7)
    kv = np.zeros(7)
    out = np.full((n_periods * sub + 1, 2), np.nan)
    out[0, 0], out[0, 1] = x, v
    h = T / 200.0
    sx = max(xscale, 1e-300)
    sv = w * sx
    dt = T / sub
    r = 1
    steps = 0
    for _ in range(n_periods):
        for j in range(sub):
            x, v, h, ns, _xmax = pr._advance(x, v, j * dt, (j + 1) * dt, h, sx, sv, rtol, atol,
                                            atol * w, Mi, k, m, c, n, eps, P, w, kx, kv,
                                            max(cap - steps, 1))
            steps += ns
            if steps >= cap:
                return out, steps
            out[r, 0], out[r, 1] = x, v
            r += 1
    return out, steps


@njit(cache=True)
def _periods(x, v, n_periods, sub, Mi, k, m, c, n, eps, P, w, rtol, atol, xscale):
    """``sub`` samples per period for ``n_periods`` periods (row j: the state at t = j T/sub)."""
    return _periods_capped(x, v, n_periods, sub, Mi, k, m, c, n, eps, P, w, rtol, atol, xscale,
                           1 << 62)[0]


@dataclass(frozen=True)
class Attractor:
    kind: str  #: "period-1 symmetric", "period-1 asymmetric", "period-k", "none within budget"
    #: (or "none within the step budget")
    period: int  #: k (0 if none)
    mean_offset: float  #: m, mean of x over k periods
    X_pp: float  #: m, half the peak-to-peak of x over the last k periods
    poincare_spread: float  #: m, max distance of Poincare points k periods apart (last cycles)
    periods: int  #: periods integrated
    growth: float  #: median per-period factor of the Poincare steps (linear regime)
    x0: float  #: final state
    v0: float
    X_1: float = math.nan  #: m, first harmonic (at w) of x over the attractor's k periods (or 4)
    TR_1: float = math.nan  #: first harmonic of the transmitted force over those periods, / P
    TR_pk: float = math.nan  #: peak transmitted force |f_s + f_d| over those periods, / P


def classify_attractor(M, k, m, c, n, P, w, x0, v0, *, eps=0.0, X_scale, perturb=1e-6,
                       max_periods=3000, chunk=100, k_max=8, tol=1e-6, sub=64, rtol=1e-10,
                       atol=1e-15, sym_tol=1e-4, fine_sub=2048,
                       max_steps: int | None = None) -> Attractor:
    """Integrate ``M x'' + c|x'|^n sgn + k|x|^m sgn = P sin(w t)`` from a perturbed start and name
    the steady state.

    Start: ``(x0 (1 + perturb), v0)``. Every ``chunk`` periods the Poincare points (one per
    period) of the last ``2 k_max`` cycles are tested for the smallest ``k <= k_max`` with
    ``|y_j - y_(j-k)| < tol X_scale`` (``v`` scaled by ``w``) over the last ``k`` points; the
    mean of ``x`` over those ``k`` periods decides period-1 symmetric (``|mean| < sym_tol X_pp``)
    or asymmetric. ``growth``: the median ratio of successive Poincare steps ``|y_(j+1) - y_j|``
    while they lie between ``1e3 rtol`` and ``1e-2`` (scaled; the linear regime): about
    ``|mu|_max`` of the start orbit, stable or not. A periodic attractor's ``k`` periods are
    integrated once more at ``fine_sub`` samples per period for ``X_pp`` (64 samples miss the
    peak: 1.674 instead of 1.683 mm at 30 rad/s), ``X_1``, ``TR_1`` and ``TR_pk``.
    Cost: at most ``max_steps`` adaptive steps (default ``1000 max_periods``, the time
    domain's per-run budget): a stiff regularized damper that needs more ends the run as
    "none within the step budget" (the values then come from the samples reached).
    """
    Mi = 1.0 / M
    x, v = x0 * (1 + perturb), v0
    hist = []
    done = used = 0
    budget = int(1000 * max_periods if max_steps is None else max_steps)
    kind, per, spread = "none within budget", 0, math.inf
    S = np.empty((0, 2))
    while done < max_periods:
        nper = min(chunk, max_periods - done)
        S, ns = _periods_capped(x, v, nper, sub, Mi, k, m, c, n, eps, P, w, rtol, atol, X_scale,
                                max(budget - used, 1))
        used += ns
        if used >= budget:  # the step budget ran out: keep the samples reached
            S = S[np.isfinite(S[:, 0])]
            reached = (len(S) - 1) // sub
            hist.append(S[: reached * sub + 1: sub][1 if done else 0:])
            x, v = S[-1]
            done += reached
            kind = "none within the step budget"
            break
        hist.append(S[::sub][1:] if done else S[::sub])
        x, v = S[-1]
        done += nper
        pts = np.concatenate(hist)
        if len(pts) < 2 * k_max + 2:
            continue
        ys = pts[:, 0] / X_scale, pts[:, 1] / (w * X_scale)
        y = np.stack(ys, axis=1)
        for kk in range(1, k_max + 1):
            d = np.max(np.hypot(*(y[-kk:] - y[-2 * kk:-kk]).T))
            if d < tol:
                kind, per, spread = "", kk, d * X_scale
                break
        if per:
            break
    pts = np.concatenate(hist)
    dp = np.diff(pts, axis=0)  # successive Poincare steps: they scale with the map's multiplier
    d0 = np.hypot(dp[:, 0] / X_scale, dp[:, 1] / (w * X_scale))
    # linear regime only: departures between 1e3 rtol (above integration noise) and 1e-2
    lin = (d0 > 1e3 * rtol) & (d0 < 1e-2)
    ok = lin[1:-1] & lin[2:]
    ratios = (d0[2:] / np.maximum(d0[1:-1], 1e-300))[ok[: len(d0) - 2]][:20]
    growth = float(np.median(ratios)) if len(ratios) else 0.0  # 0: no measurable departure
    # the k periods (no period found: the next 4) again from the final state, finely
    # sampled: X_pp, X_1 and the transmitted force (within what is left of the step budget;
    # past it, the coarse samples of the last chunk)
    F, ns = _periods_capped(x, v, per or 4, fine_sub, Mi, k, m, c, n, eps, P, w, rtol, atol,
                            X_scale, max(budget - used, 1))
    sub_f = fine_sub
    if used + ns >= budget:
        F, sub_f = S[np.isfinite(S[:, 0])], sub
    F = F[:-1] if len(F) > 1 else F
    fs, fd = pr.forces(F[:, 0], F[:, 1], k, m, c, n, eps)
    e = np.exp(-2j * np.pi * np.arange(len(F)) / sub_f)  # e^(-i w t), t = j T/sub_f
    fine = {"X_1": float(abs(2 * np.mean(F[:, 0] * e))),
            "TR_1": float(abs(2 * np.mean((fs + fd) * e)) / P),
            "TR_pk": float(np.max(np.abs(fs + fd)) / P)}
    if per:
        xs = F[:, 0]
        mean = float(np.mean(xs))
        xpp = float(0.5 * (xs.max() - xs.min()))
        if per == 1:
            kind = ("period-1 symmetric" if abs(mean) < sym_tol * max(xpp, 1e-300)
                    else "period-1 asymmetric")
        else:
            kind = f"period-{per}"
    else:
        xs = S[np.isfinite(S[:, 0]), 0]
        xs = xs[:-1] if len(xs) > 1 else xs
        mean, xpp = float(np.mean(xs)), float(0.5 * (xs.max() - xs.min()))
    return Attractor(kind=kind, period=per, mean_offset=mean, X_pp=xpp, poincare_spread=float(spread),
                     periods=done, growth=growth, x0=float(x), v0=float(v), **fine)
