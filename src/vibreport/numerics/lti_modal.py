"""Exact sampled simulation of a linear state-space system by modal decomposition.

``x' = A x + B u``, ``y = C x + D u`` with ``A`` diagonalisable. In modal
coordinates ``x = V eta`` every mode is a first-order recursion, solved exactly
for inputs that are linear between samples (first-order hold, as
``scipy.signal.lsim``) and run by ``scipy.signal.lfilter`` in compiled code, one
call per real mode or conjugate pair (the pair's second mode is the conjugate of
the first). Vectorised over time; no Python loop over samples.
"""

from __future__ import annotations

import numpy as np

__all__ = ["simulate"]


def simulate(A, B, C, D, u, dt: float, *, periodic: bool = False) -> np.ndarray:
    """Outputs ``y`` (n_out, n) for inputs ``u`` (n_in, n) sampled every ``dt`` s, from rest.

    With ``periodic=True`` the input is one period of a periodic signal (``u[n]``
    followed by ``u[0]``) and the result is the periodic steady state: each mode's
    response from rest plus the free response ``a^n e_0`` whose start ``e_0`` closes the
    period, ``e_0 (1 - a^N) = a eta[N-1] + b_1 u[0] + b_0 u[N-1]``. This equals the
    second period of a two-period run from rest up to ``|a|^N`` (the start transient
    left after one period), at half its cost.

    Raises
    ------
    ValueError
        If ``A`` is defective (eigenvector matrix numerically singular), or with
        ``periodic=True`` if a mode does not decay (no unique periodic state).
    """
    from scipy.signal import lfilter

    A, B, C, D = (np.atleast_2d(np.asarray(x, dtype=float)) for x in (A, B, C, D))
    u = np.atleast_2d(np.asarray(u, dtype=float))
    lam, V = np.linalg.eig(A)
    if np.linalg.cond(V) > 1e10:
        raise ValueError("state matrix is (nearly) defective; modal simulation not valid")
    # A is real: complex modes come in conjugate pairs whose contributions to the (real)
    # outputs are conjugate, so only the mode with Im > 0 of each pair is run, counted twice
    keep = lam.imag >= -1e-12 * np.maximum(np.abs(lam), 1.0)
    pair = np.abs(lam.imag) > 1e-12 * np.maximum(np.abs(lam), 1.0)
    if 2 * np.count_nonzero(pair & keep) != np.count_nonzero(pair):  # not paired: run all
        keep[:] = True
        pair[:] = False
    Bm = np.linalg.solve(V, B.astype(complex))[keep]  # modal input matrix
    W = (C @ V)[:, keep] * np.where(pair[keep], 2.0, 1.0)
    lam = lam[keep]
    k = lam.size
    dr = _small_matmul(np.vstack([Bm.real, Bm.imag]), u)  # real input times the complex Bm
    drive = np.empty((k, u.shape[1]), dtype=complex)  # (n_kept_modes, n)
    drive.real, drive.imag = dr[:k], dr[k:]
    a = np.exp(lam * dt)
    eta = np.empty_like(drive)
    for i, li in enumerate(lam):
        if abs(li * dt) < 1e-8:  # integrator-like mode: trapezoidal limit
            b1 = b0 = dt / 2.0
        else:
            b1 = -1.0 / li + (a[i] - 1.0) / (li * li * dt)  # weight of u[n+1]
            b0 = a[i] / li - (a[i] - 1.0) / (li * li * dt)  # weight of u[n]
        # lfilter: eta[n] = a eta[n-1] + b1 u[n] + b0 u[n-1]; the initial state zi makes
        # eta[0] = 0 (the system starts from rest)
        eta[i], _ = lfilter([b1, b0], [1.0, -a[i]], drive[i], zi=[-b1 * drive[i, 0]])
        if periodic:
            n = drive.shape[1]
            if not abs(a[i]) < 1.0 - 1e-14 or abs(a[i]) ** n > 0.5:
                raise ValueError("periodic steady state needs every mode to decay within "
                                 "the period")
            e0 = (a[i] * eta[i, -1] + b1 * drive[i, 0] + b0 * drive[i, -1]) / (1.0 - a[i] ** n)
            # the free response, only as far as it is above the round-off of eta
            m = min(n, int(np.ceil(np.log(1e-18) / min(np.log(abs(a[i])), -1e-300))) + 1)
            eta[i, :m] += e0 * np.exp(li * dt * np.arange(m))
    y = np.real(W @ eta)
    if np.any(D):
        y += _small_matmul(D, u)
    return y


def _small_matmul(M: np.ndarray, u: np.ndarray) -> np.ndarray:
    """``M @ u`` for a few rows and columns of ``M`` and long rows of ``u``: one multiply-add
    per column of ``M`` (BLAS is slow on such shapes)."""
    out = M[:, :1] * u[0]
    for j in range(1, u.shape[0]):
        out += M[:, j:j + 1] * u[j]
    return out


def tf_step(num, den, t: np.ndarray, *, derivative: bool = False) -> np.ndarray:
    """Unit-step response of ``num(s)/den(s)`` on the uniform grid ``t`` (from rest, exact).

    With ``derivative=True`` also returns ``y'(t)`` (the impulse response) as a second row,
    for a strictly proper transfer function.
    """
    from scipy.signal import tf2ss

    A, B, C, D = tf2ss(np.atleast_1d(np.asarray(num, float)), np.asarray(den, float))
    if A.size == 0:  # static gain
        y = np.full((1, t.size), float(D[0, 0]))
        return np.vstack([y, np.zeros_like(y)]) if derivative else y[0]
    Cout, Dout = C, D
    if derivative:
        if abs(float(D[0, 0])) > 0:
            raise ValueError("derivative needs a strictly proper transfer function")
        Cout = np.vstack([C, C @ A])
        Dout = np.vstack([D, C @ B])
    u = np.ones((1, t.size))
    y = simulate(A, B, Cout, Dout, u, float(t[1] - t[0]))
    return y if derivative else y[0]
