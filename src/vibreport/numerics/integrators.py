"""Direct time integration of linear MDOF systems ``M x'' + C x' + K x = F(t)``.

Units are SI throughout: ``M`` in kg, ``C`` in N s/m, ``K`` in N/m, ``F`` in N,
``x`` in m, ``t`` and ``dt`` in s. Any number of degrees of freedom ``n``; a load
is either a callable ``F(t) -> (n,)`` or an array of samples ``(N + 1, n)`` at
``t_k = k dt``.

Contents
--------
:func:`central_difference`
    explicit central difference with two load-time conventions:
    ``"current"`` (textbook, ``F(t_n)`` gives ``x_{n+1}``, second order) and
    ``"new"`` (the convention of the worked examples of source 000,
    ``F(t_{n+1})`` gives ``x_{n+1}``, first order).
:func:`newmark`
    Newmark-beta, average acceleration (``gamma = 1/2, beta = 1/4``) by default.
:func:`central_difference_amplification` / :func:`spectral_radius`
    the one-step amplification matrix of central difference and its spectral
    radius (stability: ``rho <= 1``).
:func:`central_difference_energy`
    the exact discrete energy identity of central difference.
:func:`central_difference_harmonic_amplitude` / :func:`newmark_harmonic_amplitude`
    closed-form discrete steady state under harmonic load.

No matplotlib here.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np
import scipy.linalg as sla

__all__ = [
    "CentralDifferenceConstants",
    "EnergyBalance",
    "TimeHistory",
    "central_difference",
    "central_difference_amplification",
    "central_difference_constants",
    "central_difference_energy",
    "central_difference_harmonic_amplitude",
    "initial_acceleration",
    "n_steps_for",
    "newmark",
    "newmark_harmonic_amplitude",
    "sample_load",
    "spectral_radius",
]

Load = Callable[[float], np.ndarray] | np.ndarray
LoadTime = Literal["current", "new"]


# --------------------------------------------------------------------------- helpers


def _matrices(M, C, K) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    M, C, K = (np.atleast_2d(np.asarray(a, dtype=float)) for a in (M, C, K))
    n = M.shape[0]
    for name, a in (("M", M), ("C", C), ("K", K)):
        if a.shape != (n, n):
            raise ValueError(f"{name} must be {n}x{n}, got shape {a.shape}")
    return M, C, K


def _vector(v, n: int, name: str) -> np.ndarray:
    v = np.atleast_1d(np.asarray(v, dtype=float))
    if v.shape != (n,):
        raise ValueError(f"{name} must have length {n}, got shape {v.shape}")
    return v


def n_steps_for(dt: float, t_end: float) -> int:
    """Number of whole steps of size ``dt`` (s) in ``[0, t_end]`` (round-off tolerant)."""
    if dt <= 0:
        raise ValueError(f"dt must be > 0, got {dt}")
    return int(np.floor(t_end / dt + 1e-9))


def sample_load(load: Load, dt: float, n_steps: int, n: int) -> np.ndarray:
    """Load samples ``F(t_k)``, ``k = 0..n_steps``, as an ``(n_steps + 1, n)`` array in N.

    Parameters
    ----------
    load : callable or array_like
        ``F(t) -> (n,)`` with ``t`` in s, or samples of shape ``(n_steps + 1, n)``
        (a 1-D array is accepted for ``n = 1``).
    dt : float
        Time step, s.
    n_steps : int
        Number of steps.
    n : int
        Number of degrees of freedom.
    """
    if callable(load):
        t = dt * np.arange(n_steps + 1)
        F = np.array([np.atleast_1d(np.asarray(load(tk), dtype=float)) for tk in t])
    else:
        F = np.asarray(load, dtype=float)
        if F.ndim == 1 and n == 1:
            F = F[:, None]
    if F.shape != (n_steps + 1, n):
        raise ValueError(f"load samples must have shape {(n_steps + 1, n)}, got {F.shape}")
    return F


@dataclass(frozen=True)
class TimeHistory:
    """Displacements on the grid ``t_k = k dt``.

    Attributes
    ----------
    t : ndarray, shape (N + 1,)
        Times, s.
    x : ndarray, shape (N + 1, n)
        Displacements, m; ``x[0]`` is the initial value.
    x_start : ndarray, shape (n,)
        Central difference: the fictitious ``x_{-1}`` (m) used to start;
        Newmark: the initial acceleration (m/s^2).
    load : ndarray, shape (N + 1, n)
        Load samples ``F(t_k)`` used, N.
    method : str
        ``"central_difference"`` or ``"newmark"``.
    load_time : str
        ``"current"``, ``"new"`` (central difference) or ``"new"`` (Newmark, which
        always enforces equilibrium at the new time).
    v : ndarray or None
        Newmark velocities, m/s (central difference: ``None``, see :meth:`velocity`).
    """

    t: np.ndarray
    x: np.ndarray
    x_start: np.ndarray
    load: np.ndarray
    method: str
    load_time: str
    v: np.ndarray | None = None

    @property
    def dt(self) -> float:
        """Time step, s."""
        return float(self.t[1] - self.t[0]) if len(self.t) > 1 else float("nan")

    def velocity(self) -> np.ndarray:
        """Velocities ``(x_{k+1} - x_{k-1}) / (2 dt)`` in m/s at ``t_0 .. t_{N-1}``.

        For Newmark the integrated velocities at ``t_0 .. t_N`` are returned.
        """
        if self.v is not None:
            return self.v
        ext = np.vstack([self.x_start, self.x])
        return (ext[2:] - ext[:-2]) / (2.0 * self.dt)


# --------------------------------------------------------------------------- central difference


@dataclass(frozen=True)
class CentralDifferenceConstants:
    """Integration constants and effective matrices of central difference.

    The source names the constants a, b, c, d; here ``a0 = 1/dt^2``,
    ``a1 = 1/(2 dt)``, ``a2 = 2 a0``, ``a3 = 1/a2``. The effective matrices are
    ``P = a0 M + a1 C`` (N/m), ``T = K - a2 M`` (N/m), ``R = a0 M - a1 C`` (N/m).
    """

    dt: float
    a0: float
    a1: float
    a2: float
    a3: float
    P: np.ndarray
    T: np.ndarray
    R: np.ndarray


def central_difference_constants(M, C, K, dt: float) -> CentralDifferenceConstants:
    """Constants ``a0..a3`` (1/s^2, 1/s, 1/s^2, s^2) and matrices ``P, T, R`` for step ``dt`` (s)."""
    M, C, K = _matrices(M, C, K)
    if not dt > 0:
        raise ValueError(f"dt must be > 0, got {dt}")
    a0 = 1.0 / dt**2
    a1 = 1.0 / (2.0 * dt)
    a2 = 2.0 * a0
    a3 = 1.0 / a2
    return CentralDifferenceConstants(dt, a0, a1, a2, a3,
                                      P=a0 * M + a1 * C, T=K - a2 * M, R=a0 * M - a1 * C)


def initial_acceleration(M, C, K, F0, x0, v0) -> np.ndarray:
    """``a_0 = M^{-1} (F(0) - C v0 - K x0)`` in m/s^2."""
    M, C, K = _matrices(M, C, K)
    return np.linalg.solve(M, np.asarray(F0, float) - C @ v0 - K @ x0)


def central_difference(M, C, K, load: Load, x0, v0, dt: float, n_steps: int,
                       load_time: LoadTime = "current") -> TimeHistory:
    """Explicit central difference for ``M x'' + C x' + K x = F(t)``.

    Parameters
    ----------
    M, C, K : array_like, shape (n, n)
        Mass (kg), damping (N s/m) and stiffness (N/m) matrices.
    load : callable or array_like
        ``F(t)`` in N, see :func:`sample_load`.
    x0, v0 : array_like, shape (n,)
        Initial displacement (m) and velocity (m/s).
    dt : float
        Time step, s.
    n_steps : int
        Number of steps; the result holds ``t_0 .. t_N``, ``N = n_steps``.
    load_time : {"current", "new"}
        ``"current"``: ``x_{k+1} = P^{-1} (F(t_k) - T x_k - R x_{k-1})``, the
        textbook algorithm (Bathe; Chopra), second order.
        ``"new"``: ``F(t_{k+1})`` in place of ``F(t_k)``, as executed in the
        worked examples of source 000; first order (a one-step lead).

    Returns
    -------
    TimeHistory

    Notes
    -----
    The start is the source's eq. 4.26, ``x_{-1} = x0 - dt v0 + dt^2/2 a0`` with
    ``a0 = M^{-1} (F(0) - C v0 - K x0)``. ``P`` is factorised once; the load
    part ``P^{-1} F`` of every step is solved in one call, so the loop only does
    two small matrix-vector products per step. The scheme is stable for
    ``dt < 2 / omega_max`` (:mod:`vibreport.numerics.linear`); above that the
    result grows without bound (and may overflow to ``inf``), which is returned,
    not raised.
    """
    if load_time not in ("current", "new"):
        raise ValueError(f"load_time must be 'current' or 'new', got {load_time!r}")
    M, C, K = _matrices(M, C, K)
    n = M.shape[0]
    x0, v0 = _vector(x0, n, "x0"), _vector(v0, n, "v0")
    consts = central_difference_constants(M, C, K, dt)
    F = sample_load(load, dt, n_steps, n)
    x_minus = x0 - dt * v0 + consts.a3 * initial_acceleration(M, C, K, F[0], x0, v0)

    lu = sla.lu_factor(consts.P)
    A_x = -sla.lu_solve(lu, consts.T)          # multiplies x_k
    A_prev = -sla.lu_solve(lu, consts.R)       # multiplies x_{k-1}
    F_used = F[:-1] if load_time == "current" else F[1:]
    G = sla.lu_solve(lu, F_used.T).T           # P^{-1} F for every step at once

    x = np.empty((n_steps + 1, n))
    x[0] = x0
    prev, cur = x_minus, x0
    with np.errstate(over="ignore", invalid="ignore"):
        for k in range(n_steps):
            nxt = A_x @ cur + A_prev @ prev + G[k]
            x[k + 1] = nxt
            prev, cur = cur, nxt
    return TimeHistory(t=dt * np.arange(n_steps + 1), x=x, x_start=x_minus, load=F,
                       method="central_difference", load_time=load_time)


def central_difference_amplification(M, C, K, dt: float) -> np.ndarray:
    """One-step amplification matrix of central difference, shape ``(2n, 2n)``.

    ``[x_{k+1}; x_k] = A [x_k; x_{k-1}] + (load)``, with
    ``A = [[-P^{-1} T, -P^{-1} R], [I, 0]]``. It does not depend on the
    load-time convention.
    """
    c = central_difference_constants(M, C, K, dt)
    n = c.P.shape[0]
    lu = sla.lu_factor(c.P)
    return np.block([[-sla.lu_solve(lu, c.T), -sla.lu_solve(lu, c.R)],
                     [np.eye(n), np.zeros((n, n))]])


def spectral_radius(A) -> float:
    """Largest eigenvalue modulus of a square matrix (the per-step growth factor)."""
    return float(np.max(np.abs(np.linalg.eigvals(np.asarray(A, dtype=float)))))


# --------------------------------------------------------------------------- energy


@dataclass(frozen=True)
class EnergyBalance:
    """Discrete energy bookkeeping of a central-difference run (all in J).

    For ``k = 0 .. N-1`` the identity

    ``H_{k+1/2} - H_{k-1/2} = F_k^T (x_{k+1} - x_{k-1}) / 2 - dt vt_k^T C vt_k``

    holds to round-off, with ``v_{k+1/2} = (x_{k+1} - x_k)/dt``,
    ``vt_k = (x_{k+1} - x_{k-1})/(2 dt)`` and
    ``H_{k+1/2} = 1/2 v_{k+1/2}^T M v_{k+1/2} + 1/2 x_k^T K x_{k+1}``;
    ``F_k`` is the load the step used (``F(t_k)`` or ``F(t_{k+1})``).

    Attributes
    ----------
    t : ndarray, shape (N,)
        ``t_k + dt/2``, the time of ``H_{k+1/2}``, s.
    stored : ndarray, shape (N,)
        ``H_{k+1/2}``.
    work : ndarray, shape (N,)
        Cumulative input work from ``H_{-1/2}``.
    dissipated : ndarray, shape (N,)
        Cumulative dissipated energy.
    residual : ndarray, shape (N,)
        ``H_{k+1/2} - H_{-1/2} - work + dissipated``; zero up to round-off.
    initial : float
        ``H_{-1/2}``.
    """

    t: np.ndarray
    stored: np.ndarray
    work: np.ndarray
    dissipated: np.ndarray
    residual: np.ndarray
    initial: float

    @property
    def relative_residual(self) -> float:
        """``max |residual|`` over the energy scale ``max(|work|, |dissipated|, |H|)``."""
        scale = max(np.max(np.abs(self.work)), np.max(np.abs(self.dissipated)),
                    np.max(np.abs(self.stored)), abs(self.initial))
        return float(np.max(np.abs(self.residual)) / scale) if scale > 0 else 0.0


def central_difference_energy(M, C, K, history: TimeHistory) -> EnergyBalance:
    """Discrete energy identity of a :func:`central_difference` run.

    See :class:`EnergyBalance`. Requires symmetric ``M`` and ``K``.
    """
    M, C, K = _matrices(M, C, K)
    dt = history.dt
    ext = np.vstack([history.x_start, history.x])          # x_{-1} .. x_N
    v_half = np.diff(ext, axis=0) / dt                      # v_{-1/2} .. v_{N-1/2}
    H = (0.5 * np.einsum("ki,ij,kj->k", v_half, M, v_half)
         + 0.5 * np.einsum("ki,ij,kj->k", ext[:-1], K, ext[1:]))
    F_used = history.load[:-1] if history.load_time == "current" else history.load[1:]
    span = ext[2:] - ext[:-2]                               # x_{k+1} - x_{k-1}
    vt = span / (2.0 * dt)
    work = np.cumsum(0.5 * np.einsum("ki,ki->k", F_used, span))
    dissipated = np.cumsum(dt * np.einsum("ki,ij,kj->k", vt, C, vt))
    stored = H[1:]
    residual = stored - H[0] - work + dissipated
    return EnergyBalance(t=history.t[:-1] + 0.5 * dt, stored=stored, work=work,
                         dissipated=dissipated, residual=residual, initial=float(H[0]))


# --------------------------------------------------------------------------- Newmark


def newmark(M, C, K, load: Load, x0, v0, dt: float, n_steps: int,
            gamma: float = 0.5, beta: float = 0.25) -> TimeHistory:
    """Newmark-beta integration of ``M x'' + C x' + K x = F(t)``.

    Parameters
    ----------
    M, C, K : array_like, shape (n, n)
        Mass (kg), damping (N s/m), stiffness (N/m).
    load : callable or array_like
        ``F(t)`` in N, see :func:`sample_load`.
    x0, v0 : array_like, shape (n,)
        Initial displacement (m) and velocity (m/s).
    dt : float
        Time step, s.
    n_steps : int
        Number of steps.
    gamma, beta : float
        Newmark parameters; the default ``(1/2, 1/4)`` is average acceleration
        (trapezoidal rule: unconditionally stable, second order, no numerical
        damping). ``(1/2, 1/6)`` is linear acceleration.

    Returns
    -------
    TimeHistory
        With ``v`` set and ``x_start`` = initial acceleration (m/s^2).

    Notes
    -----
    Total form (Chopra, *Dynamics of Structures*, Table 5.4.2 in MDOF form):
    ``K_hat = K + gamma/(beta dt) C + 1/(beta dt^2) M`` is factorised once and
    equilibrium is enforced at ``t_{k+1}``.
    """
    M, C, K = _matrices(M, C, K)
    n = M.shape[0]
    x0, v0 = _vector(x0, n, "x0"), _vector(v0, n, "v0")
    if not dt > 0:
        raise ValueError(f"dt must be > 0, got {dt}")
    if not (beta > 0 and gamma > 0):
        raise ValueError(f"gamma and beta must be > 0, got {gamma}, {beta}")
    F = sample_load(load, dt, n_steps, n)
    acc0 = initial_acceleration(M, C, K, F[0], x0, v0)
    c1 = 1.0 / (beta * dt**2)
    c2 = 1.0 / (beta * dt)
    c3 = 1.0 / (2.0 * beta) - 1.0
    d1 = gamma / (beta * dt)
    d2 = gamma / beta - 1.0
    d3 = dt * (gamma / (2.0 * beta) - 1.0)
    lu = sla.lu_factor(K + d1 * C + c1 * M)

    x = np.empty((n_steps + 1, n))
    v = np.empty_like(x)
    x[0], v[0] = x0, v0
    a = acc0
    with np.errstate(over="ignore", invalid="ignore"):
        for k in range(n_steps):
            xk, vk = x[k], v[k]
            rhs = (F[k + 1] + M @ (c1 * xk + c2 * vk + c3 * a)
                   + C @ (d1 * xk + d2 * vk + d3 * a))
            xn = sla.lu_solve(lu, rhs)
            an = c1 * (xn - xk) - c2 * vk - c3 * a
            vn = vk + dt * ((1.0 - gamma) * a + gamma * an)
            x[k + 1], v[k + 1], a = xn, vn, an
    return TimeHistory(t=dt * np.arange(n_steps + 1), x=x, x_start=acc0, load=F,
                       method="newmark", load_time="new", v=v)


# --------------------------------------------------------------------------- discrete steady state


def _dynamic_solve(M, C, K, F0, w_mass: float, w_damp: float) -> np.ndarray:
    M, C, K = _matrices(M, C, K)
    Z = K - w_mass**2 * M + 1j * w_damp * C
    return np.linalg.solve(Z, np.asarray(F0, dtype=complex))


def central_difference_harmonic_amplitude(M, C, K, F0, omega: float, dt: float) -> np.ndarray:
    """Complex steady-state amplitude of central difference under ``F0 sin(omega t)``.

    ``X = [K - w_hat^2 M + i w_tilde C]^{-1} F0`` with
    ``w_hat = (2/dt) sin(omega dt / 2)`` and ``w_tilde = sin(omega dt) / dt``
    (rad/s), so ``x_k = Im(X exp(i omega t_k))`` for the ``"current"`` load
    convention; the ``"new"`` convention has the same modulus and a phase
    lead of ``omega dt``. Valid (as a limit) only for stable ``dt``.

    Returns
    -------
    ndarray of complex, shape (n,)
        Amplitude in m; ``abs`` gives the amplitude per DOF.
    """
    w_hat = 2.0 / dt * np.sin(0.5 * omega * dt)
    w_tilde = np.sin(omega * dt) / dt
    return _dynamic_solve(M, C, K, F0, w_hat, w_tilde)


def newmark_harmonic_amplitude(M, C, K, F0, omega: float, dt: float) -> np.ndarray:
    """Complex steady-state amplitude of Newmark average acceleration under ``F0 sin(omega t)``.

    The trapezoidal rule maps ``i omega`` to ``i W`` with
    ``W = (2/dt) tan(omega dt / 2)`` (rad/s), so
    ``X = [K - W^2 M + i W C]^{-1} F0`` (m, complex, shape (n,)).
    """
    W = 2.0 / dt * np.tan(0.5 * omega * dt)
    return _dynamic_solve(M, C, K, F0, W, W)
