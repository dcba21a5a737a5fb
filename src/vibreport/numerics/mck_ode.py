"""Reference time integration of ``M x'' + C x' + K x = F(t)`` by a general ODE solver.

:func:`integrate` solves the first-order form ``[x, v]' = [v, M^-1 (F(t) - C v - K x)]``
with LSODA (ODEPACK, ``scipy.integrate.odeint``): adaptive order and step, stepping in
compiled code, so the only Python per step is the right-hand side (one small
matrix-vector product and the load). It makes no use of the linearity beyond the
constant Jacobian it is given, so it is the independent second method against
exact (modal, FOH) or frequency-domain solutions: the same answers at ``rtol = 1e-10``
as ``solve_ivp(method="DOP853")`` (agreement about 1e-9 of the peak, see
``tests/test_mck_ode.py``) at a small fraction of the cost (``benchmarks/bench_vehicle_models.py``).

SI units (m, s, N). No source inputs.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable

import numpy as np

__all__ = ["integrate"]


def integrate(M, C, K, force: Callable[[float], np.ndarray], t_eval, *, t_breaks=(),
              x0=None, v0=None, rtol: float = 1e-10, atol: float = 1e-13,
              hmax: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Displacements and velocities ``(n, len(t_eval))`` on the ascending grid ``t_eval``.

    Parameters
    ----------
    M, C, K : (n, n) array_like
        Mass, damping and stiffness matrices.
    force : callable
        ``force(t) -> (n,)`` load in N at the scalar time ``t`` s.
    t_eval : (N,) array_like
        Output times (s); the integration starts at ``t_eval[0]`` from ``x0``, ``v0``
        (rest by default).
    t_breaks : sequence of float
        Times where the load or its derivative jumps: the integration restarts there
        (no step straddles a break).
    rtol, atol, hmax : float
        LSODA tolerances and largest step (0: no limit).
    """
    from scipy.integrate import odeint

    M, C, K = (np.atleast_2d(np.asarray(a, dtype=float)) for a in (M, C, K))
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
    t_eval = np.asarray(t_eval, dtype=float)
    y0 = np.concatenate([np.zeros(n) if x0 is None else np.asarray(x0, float),
                         np.zeros(n) if v0 is None else np.asarray(v0, float)])

    def rhs(y, t):
        dy = A @ y
        dy[n:] += Minv @ force(t)
        return dy

    def jac(y, t):
        return A

    edges = [t_eval[0], *sorted(b for b in t_breaks if t_eval[0] < b < t_eval[-1]),
             t_eval[-1]]
    parts = []
    for k, (a, b) in enumerate(itertools.pairwise(edges)):
        last = k == len(edges) - 2
        sel = (t_eval >= a) & ((t_eval < b) | last)
        ts = np.concatenate([[a], t_eval[sel], [b]])  # odeint reports at ts[0] = a too
        sol = odeint(rhs, y0, ts, Dfun=jac, rtol=rtol, atol=atol, hmax=hmax, tcrit=[b],
                     mxstep=1_000_000)
        parts.append(sol[1:-1])
        y0 = sol[-1]
    Y = np.concatenate(parts, axis=0).T
    return Y[:n], Y[n:]
