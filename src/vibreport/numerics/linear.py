"""Exact and modal properties of linear MDOF systems ``M x'' + C x' + K x = F(t)``.

SI units: ``M`` kg, ``C`` N s/m, ``K`` N/m, ``F`` N, ``x`` m, ``t`` s,
frequencies in rad/s.

* :func:`natural_frequencies`, :func:`critical_time_step` -- undamped modes and the
  central-difference stability limit ``dt_crit = 2 / omega_max``;
* :func:`state_matrix`, :func:`state_eigenvalues` -- first-order form;
* :class:`HarmonicExact` / :func:`harmonic_exact` -- exact response to
  ``F(t) = F0 sin(omega t)`` by the matrix exponential plus the harmonic
  particular solution (valid for non-classical damping);
* :func:`solve_ivp_reference` -- the same problem by ``scipy.integrate.solve_ivp``
  (DOP853) as an independent second method.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from scipy.integrate import solve_ivp

__all__ = [
    "HarmonicExact",
    "critical_time_step",
    "expm_action",
    "harmonic_exact",
    "harmonic_steady_state_amplitude",
    "natural_frequencies",
    "solve_ivp_reference",
    "state_eigenvalues",
    "state_matrix",
]


def natural_frequencies(M, K) -> tuple[np.ndarray, np.ndarray]:
    """Undamped natural circular frequencies (rad/s, ascending) and mass-normalised modes.

    Solves ``K phi = omega^2 M phi`` for symmetric ``K`` and symmetric positive
    definite ``M``. Negative round-off eigenvalues are clipped to zero.

    Returns
    -------
    omega : ndarray, shape (n,)
        rad/s.
    modes : ndarray, shape (n, n)
        Columns ``phi_i`` with ``phi_i^T M phi_i = 1``.
    """
    lam, modes = sla.eigh(np.asarray(K, float), np.asarray(M, float))
    return np.sqrt(np.clip(lam, 0.0, None)), modes


def critical_time_step(M, K) -> float:
    """Central-difference stability limit ``dt_crit = 2 / omega_max`` in s.

    Damping does not move this limit for the centred-velocity scheme. Returns
    ``inf`` if ``K = 0``.
    """
    w_max = float(natural_frequencies(M, K)[0][-1])
    return 2.0 / w_max if w_max > 0 else float("inf")


def state_matrix(M, C, K) -> np.ndarray:
    """``A = [[0, I], [-M^{-1} K, -M^{-1} C]]`` (1/s and 1/s^2 blocks), shape ``(2n, 2n)``."""
    M, C, K = (np.atleast_2d(np.asarray(a, float)) for a in (M, C, K))
    n = M.shape[0]
    return np.block([[np.zeros((n, n)), np.eye(n)],
                     [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])


def state_eigenvalues(M, C, K) -> np.ndarray:
    """Eigenvalues of :func:`state_matrix` in 1/s, sorted by (real part, imaginary part)."""
    lam = np.linalg.eigvals(state_matrix(M, C, K))
    return lam[np.lexsort((lam.imag, lam.real))]


def harmonic_steady_state_amplitude(M, C, K, F0, omega: float) -> np.ndarray:
    """Complex steady-state amplitude ``X = (K - omega^2 M + i omega C)^{-1} F0`` in m.

    The steady state under ``F0 sin(omega t)`` is ``Im(X exp(i omega t))``.
    """
    M, C, K = (np.atleast_2d(np.asarray(a, float)) for a in (M, C, K))
    return np.linalg.solve(K - omega**2 * M + 1j * omega * C, np.asarray(F0, complex))


#: largest eigenvector condition number for which expm(A t) z is evaluated by the
#: eigendecomposition (error ~ cond * eps); above it, scipy.linalg.expm is used
EIG_COND_MAX = 1e6


def expm_action(A, t, z) -> np.ndarray:
    """``expm(A t_k) z`` for every time ``t_k``, shape ``(len(t), len(z))``.

    For a diagonalisable ``A`` with well-conditioned eigenvectors
    (``cond(V) <= EIG_COND_MAX``) this is ``V diag(exp(lambda t_k)) V^{-1} z``,
    one eigendecomposition for all times. Defective or nearly defective ``A``
    (e.g. critical damping) falls back to ``scipy.linalg.expm`` per time, which
    is exact but about a millisecond per 4x4 matrix.
    """
    A = np.asarray(A, float)
    t = np.atleast_1d(np.asarray(t, float))
    z = np.asarray(z, float)
    lam, V = np.linalg.eig(A)
    if np.linalg.cond(V) <= EIG_COND_MAX:
        c = np.linalg.solve(V, z.astype(complex))
        out = (np.exp(np.outer(t, lam)) * c[None, :]) @ V.T
        return out.real
    E = sla.expm(t[:, None, None] * A[None, :, :])
    return np.einsum("kij,j->ki", E, z)


@dataclass(frozen=True)
class HarmonicExact:
    """Exact response of ``M x'' + C x' + K x = F0 sin(omega t)``.

    ``y(t) = expm(A t) (y0 - y_p(0)) + y_p(t)`` with ``y = [x; x']`` and the
    particular solution ``y_p(t) = Im(Y exp(i omega t))``,
    ``Y = (i omega I - A)^{-1} [0; M^{-1} F0]``.

    Attributes
    ----------
    A : ndarray, shape (2n, 2n)
        State matrix.
    Y : ndarray of complex, shape (2n,)
        Complex particular amplitude (m, m/s).
    y0 : ndarray, shape (2n,)
        Initial state (m, m/s).
    omega : float
        Load circular frequency, rad/s.
    """

    A: np.ndarray
    Y: np.ndarray
    y0: np.ndarray
    omega: float

    @property
    def n(self) -> int:
        """Number of degrees of freedom."""
        return self.A.shape[0] // 2

    def particular(self, t) -> np.ndarray:
        """``y_p(t)``, shape ``(len(t), 2n)``."""
        t = np.atleast_1d(np.asarray(t, float))
        return np.imag(np.exp(1j * self.omega * t)[:, None] * self.Y[None, :])

    def state(self, t) -> np.ndarray:
        """Exact state ``[x, x']`` (m, m/s) at times ``t`` (s), shape ``(len(t), 2n)``."""
        t = np.atleast_1d(np.asarray(t, float))
        z0 = self.y0 - self.particular(0.0)[0]
        return expm_action(self.A, t, z0) + self.particular(t)

    def displacement(self, t) -> np.ndarray:
        """Exact ``x(t)`` in m, shape ``(len(t), n)``."""
        return self.state(t)[:, : self.n]

    def velocity(self, t) -> np.ndarray:
        """Exact ``x'(t)`` in m/s, shape ``(len(t), n)``."""
        return self.state(t)[:, self.n:]

    @property
    def steady_amplitude(self) -> np.ndarray:
        """Complex steady-state displacement amplitude, m, shape (n,)."""
        return self.Y[: self.n]


def harmonic_exact(M, C, K, F0, omega: float, x0, v0) -> HarmonicExact:
    """Build the :class:`HarmonicExact` solution for ``F(t) = F0 sin(omega t)``.

    Parameters
    ----------
    M, C, K : array_like, shape (n, n)
        kg, N s/m, N/m.
    F0 : array_like, shape (n,)
        Load amplitude, N.
    omega : float
        Load circular frequency, rad/s (must not be an eigenvalue of ``A``
        divided by ``i``, i.e. no undamped resonance).
    x0, v0 : array_like, shape (n,)
        Initial displacement (m) and velocity (m/s).
    """
    A = state_matrix(M, C, K)
    n = A.shape[0] // 2
    M = np.atleast_2d(np.asarray(M, float))
    B = np.concatenate([np.zeros(n), np.linalg.solve(M, np.asarray(F0, float))])
    Y = np.linalg.solve(1j * omega * np.eye(2 * n) - A, B.astype(complex))
    y0 = np.concatenate([np.asarray(x0, float), np.asarray(v0, float)])
    return HarmonicExact(A=A, Y=Y, y0=y0, omega=float(omega))


def solve_ivp_reference(M, C, K, load, x0, v0, t_eval, *, rtol: float = 1e-13,
                        atol: float = 1e-15) -> np.ndarray:
    """``x(t)`` (m) by ``solve_ivp`` (DOP853) at ``t_eval`` (s), shape ``(len(t_eval), n)``.

    ``load`` is a callable ``F(t) -> (n,)`` in N. The default tolerances make it
    an oracle for :class:`HarmonicExact` (agreement ~1e-13 m on the source's system).
    """
    A = state_matrix(M, C, K)
    n = A.shape[0] // 2
    Minv = np.linalg.inv(np.atleast_2d(np.asarray(M, float)))

    def rhs(t, y):
        dy = A @ y
        dy[n:] += Minv @ np.asarray(load(t), float)
        return dy

    t_eval = np.asarray(t_eval, float)
    y0 = np.concatenate([np.asarray(x0, float), np.asarray(v0, float)])
    sol = solve_ivp(rhs, (0.0, float(t_eval[-1])), y0, method="DOP853", t_eval=t_eval,
                    rtol=rtol, atol=atol)
    if not sol.success:
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    return sol.y[:n].T
