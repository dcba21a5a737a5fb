"""Exact sampled simulation of a linear state-space system by modal decomposition.

``x' = A x + B u``, ``y = C x + D u`` with ``A`` diagonalisable. In modal
coordinates ``x = V eta`` every mode is a first-order recursion, solved exactly
for inputs that are linear between samples (first-order hold, as
``scipy.signal.lsim``) and run by ``scipy.signal.lfilter`` in compiled code, one
call per mode. Vectorised over time; no Python loop over samples.
"""

from __future__ import annotations

import numpy as np

__all__ = ["simulate"]


def simulate(A, B, C, D, u, dt: float) -> np.ndarray:
    """Outputs ``y`` (n_out, n) for inputs ``u`` (n_in, n) sampled every ``dt`` s, from rest.

    Raises
    ------
    ValueError
        If ``A`` is defective (eigenvector matrix numerically singular).
    """
    from scipy.signal import lfilter

    A, B, C, D = (np.atleast_2d(np.asarray(x, dtype=float)) for x in (A, B, C, D))
    u = np.atleast_2d(np.asarray(u, dtype=float))
    lam, V = np.linalg.eig(A)
    if np.linalg.cond(V) > 1e10:
        raise ValueError("state matrix is (nearly) defective; modal simulation not valid")
    Bm = np.linalg.solve(V, B.astype(complex))  # modal input matrix
    drive = Bm @ u  # (n_modes, n)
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
    return np.real(C @ V @ eta) + D @ u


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
