"""Stationary response of linear systems to white noise: H2 norms and variances.

White-noise conventions live here and nowhere else.

* A force with **one-sided** PSD ``S_F`` (units N^2/(rad/s), defined for
  ``omega >= 0``) has variance ``Int_0^inf S_F d omega`` on a band and the
  correlation ``R(tau) = pi S_F delta(tau)`` when the band is unlimited.
* The equivalent **two-sided** PSD is ``S_0 = S_F / 2`` on ``(-inf, inf)``.

For ``dx/dt = A x + B w`` with such a white noise ``w``, the stationary state
covariance ``P`` solves the Lyapunov equation ``A P + P A^T + pi S_F B B^T = 0``.
For a transfer function ``H(s) = c^T (sI - A)^-1 B`` this gives
``Int_0^inf |H(i omega)|^2 d omega = pi c^T P_1 c`` with ``P_1`` the solution
for unit intensity (``A P_1 + P_1 A^T + B B^T = 0``).

The TMD functions use the dimensionless frequency ``g = Omega / Omega_O`` and
the damping ratio ``zeta2 = c / (2 m Omega_O)`` (primary normalisation, as in
Vickery et al. 2001). Convert with :func:`zeta2_to_primary` at the input boundary.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from scipy import integrate, linalg

__all__ = [
    "TmdH2",
    "band_variance",
    "h2_integral",
    "lyapunov_covariance",
    "sdof_variance",
    "tmd_h2_closed_form",
    "tmd_h2_lyapunov",
    "tmd_h2_quadrature",
    "tmd_state_space",
    "zeta2_from_primary",
    "zeta2_to_primary",
]


# --------------------------------------------------------------------------- generic


def lyapunov_covariance(A: np.ndarray, B: np.ndarray, S_one_sided: float = 1.0) -> np.ndarray:
    """Stationary covariance of ``dx/dt = A x + B w`` under white noise ``w``.

    Parameters
    ----------
    A : (n, n) array
        Stable system matrix.
    B : (n,) or (n, k) array
        Input matrix.
    S_one_sided : float
        One-sided PSD of ``w`` (per rad/s); the white-noise intensity is ``pi S``.

    Returns
    -------
    (n, n) array
        Covariance matrix ``P``.
    """
    B = np.atleast_2d(np.asarray(B, dtype=float).T).T if np.ndim(B) == 1 else np.asarray(B)
    B = B.reshape(A.shape[0], -1)
    Q = np.pi * S_one_sided * (B @ B.T)
    P = linalg.solve_continuous_lyapunov(np.asarray(A, dtype=float), -Q)
    return 0.5 * (P + P.T)


def h2_integral(A: np.ndarray, B: np.ndarray, c: np.ndarray) -> float:
    """``Int_0^inf |c^T (i w I - A)^-1 B|^2 dw`` by a Lyapunov solve (exact)."""
    P = lyapunov_covariance(A, B, 1.0)  # includes the factor pi
    c = np.asarray(c, dtype=float)
    return float(c @ P @ c)


def band_variance(A: np.ndarray, B: np.ndarray, c: np.ndarray, S_one_sided: float,
                  omega_lo: float, omega_hi: float, points=None) -> float:
    """Variance of ``c^T x`` for a flat one-sided PSD ``S`` on ``[omega_lo, omega_hi]``.

    Numerical quadrature of ``S |H(i w)|^2``; ``points`` are break points
    (e.g. the resonances) for :func:`scipy.integrate.quad`.
    """
    A = np.asarray(A, dtype=float)
    B = np.asarray(B, dtype=float).reshape(-1)
    c = np.asarray(c, dtype=float)
    eye = np.eye(A.shape[0])

    def integrand(w: float) -> float:
        h = c @ np.linalg.solve(1j * w * eye - A, B)
        return float(abs(h) ** 2)

    pts = None if points is None else [p for p in points if omega_lo < p < omega_hi]
    val, _ = integrate.quad(integrand, omega_lo, omega_hi, points=pts, limit=500,
                            epsabs=0.0, epsrel=1e-11)
    return S_one_sided * val


def sdof_variance(S_one_sided: float, k: float, c: float) -> float:
    """Displacement variance of an SDOF oscillator under white force noise.

    ``sigma^2 = pi S_0 / (k c)`` with the two-sided ``S_0 = S/2``
    (Crandall & Mark; Newland), i.e. ``pi S / (2 k c)`` for the one-sided ``S``.
    """
    return np.pi * S_one_sided / (2.0 * k * c)


# --------------------------------------------------------------------------- TMD


def zeta2_to_primary(zeta2: float, f: float, normalisation: str) -> float:
    """TMD damping ratio in the primary normalisation ``c/(2 m Omega_O)``.

    ``normalisation`` is ``"primary"`` (unchanged) or ``"own"``
    (``c/(2 m omega_O)``, multiplied by ``f = omega_O/Omega_O``).
    """
    if normalisation == "primary":
        return zeta2
    if normalisation == "own":
        return zeta2 * f
    raise ValueError(f"unknown zeta2 normalisation {normalisation!r}")


def zeta2_from_primary(zeta2_p: float, f: float, normalisation: str) -> float:
    """Inverse of :func:`zeta2_to_primary`."""
    if normalisation == "primary":
        return zeta2_p
    if normalisation == "own":
        return zeta2_p / f
    raise ValueError(f"unknown zeta2 normalisation {normalisation!r}")


def tmd_state_space(mu: float, f: float, zeta2: float, zeta1: float = 0.0):
    """Dimensionless state space of primary + TMD, force on the primary.

    State ``[x1, x1', x_r, x_r']`` in the time ``Omega_O t``, input ``F/K``.
    ``zeta2`` in the primary normalisation.

    Returns
    -------
    A : (4, 4) array
    B : (4,) array
    """
    A = np.array([
        [0.0, 1.0, 0.0, 0.0],
        [-1.0, -2 * zeta1, mu * f**2, 2 * mu * zeta2],
        [0.0, 0.0, 0.0, 1.0],
        [1.0, 2 * zeta1, -(1 + mu) * f**2, -2 * (1 + mu) * zeta2],
    ])
    B = np.array([0.0, 1.0, 0.0, -1.0])
    return A, B


@dataclass(frozen=True)
class TmdH2:
    """Flat-spectrum response of primary + linear TMD (dimensionless).

    Attributes
    ----------
    I1 : float
        ``Int_0^inf |H1(g)|^2 dg``.
    Ir : float
        ``Int_0^inf |Hr(g)|^2 dg``.
    zeta_e : float
        Added damping ``pi/(4 I1) - zeta1`` (SDOF identity ``Int |H|^2 = pi/(4 zeta)``).
    R : float
        ``sigma_r / sigma_1 = sqrt(Ir / I1)``.
    """

    I1: float
    Ir: float
    zeta_e: float
    R: float


def _q(mu, f, zeta2):
    return ((1 + mu) * f**2 - 1) ** 2 + mu * f**2 + 4 * (1 + mu) * zeta2**2


def tmd_h2_closed_form(mu, f, zeta2, zeta1=0.0) -> TmdH2:
    """Exact closed forms of :class:`TmdH2` (spec 2.4; array inputs broadcast).

    With ``zeta1 = 0``: ``I1 = pi Q/(4 mu zeta2)``, ``Ir = pi/(4 mu zeta2)``,
    ``zeta_e = mu zeta2/Q``, ``R = 1/sqrt(Q)``, where
    ``Q = ((1+mu) f^2 - 1)^2 + mu f^2 + 4 (1+mu) zeta2^2``. For ``zeta1 > 0``:
    ``B = mu f^4 + 4 zeta2^2 (1 + (1+mu) f^2) + 4 f^2 zeta1 zeta2``,
    ``zeta_e = mu zeta2 (zeta2 + f^2 zeta1)/(zeta2 Q + zeta1 B)``,
    ``R^2 = (zeta2 + f^2 zeta1)/(zeta2 Q + zeta1 B)``.
    """
    mu, f, zeta2, zeta1 = (np.asarray(x, dtype=float) for x in (mu, f, zeta2, zeta1))
    Q = _q(mu, f, zeta2)
    Bz = mu * f**4 + 4 * zeta2**2 * (1 + (1 + mu) * f**2) + 4 * f**2 * zeta1 * zeta2
    den = zeta2 * Q + zeta1 * Bz
    zeta_e = mu * zeta2 * (zeta2 + f**2 * zeta1) / den
    R2 = (zeta2 + f**2 * zeta1) / den
    I1 = np.pi / (4 * (zeta_e + zeta1))
    Ir = R2 * I1
    out = [x.item() if x.ndim == 0 else x for x in (I1, Ir, zeta_e, np.sqrt(R2))]
    return TmdH2(*out)


def tmd_h2_lyapunov(mu: float, f: float, zeta2: float, zeta1: float = 0.0) -> TmdH2:
    """:class:`TmdH2` from a Lyapunov solve of :func:`tmd_state_space` (second method)."""
    A, B = tmd_state_space(mu, f, zeta2, zeta1)
    P = lyapunov_covariance(A, B, 1.0)
    I1, Ir = float(P[0, 0]), float(P[2, 2])
    return TmdH2(I1, Ir, np.pi / (4 * I1) - zeta1, float(np.sqrt(Ir / I1)))


def _h_sq(mu, f, zeta2, zeta1, g):
    s = 1j * g
    D = (s**2 + 2 * zeta1 * s + 1) * (s**2 + 2 * zeta2 * s + f**2) + mu * s**2 * (
        2 * zeta2 * s + f**2)
    return abs((s**2 + 2 * zeta2 * s + f**2) / D) ** 2, abs(-(s**2) / D) ** 2


def tmd_h2_quadrature(mu: float, f: float, zeta2: float, zeta1: float = 0.0) -> TmdH2:
    """:class:`TmdH2` by numerical quadrature of ``|H1|^2``, ``|Hr|^2`` (test oracle).

    The integrals are split at ``g = 0.5, 0.8, ..., 2`` and at ``f``, and the tail
    beyond ``g = 2`` is mapped onto a finite interval.
    """
    pts = sorted({0.5, 0.8, 0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.5, 2.0, *([f] if 0 < f < 2 else [])})
    edges = [0.0, *pts]

    def integral(k: int) -> float:
        total = 0.0
        for a, b in itertools.pairwise(edges):
            total += integrate.quad(lambda g: _h_sq(mu, f, zeta2, zeta1, g)[k], a, b,
                                    limit=400, epsabs=0.0, epsrel=1e-13)[0]
        # tail g in (2, inf): g = 2/u, dg = 2/u^2 du, u in (0, 1)
        total += integrate.quad(lambda u: _h_sq(mu, f, zeta2, zeta1, 2.0 / u)[k] * 2.0 / u**2
                                if u > 0 else 0.0, 0.0, 1.0, limit=400, epsabs=0.0,
                                epsrel=1e-13)[0]
        return total

    I1, Ir = integral(0), integral(1)
    return TmdH2(I1, Ir, np.pi / (4 * I1) - zeta1, float(np.sqrt(Ir / I1)))
