"""vibreport.numerics.mck_ode: LSODA reference integration of M x'' + C x' + K x = F(t)."""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from vibreport.numerics import mck_ode


def test_sdof_free_and_forced_closed_form():
    """SDOF, F = F0 sin(w t) from rest: the closed form (transient + steady state) to 1e-9."""
    m, c, k, F0, w = 2.0, 3.0, 800.0, 5.0, 13.0
    t = np.linspace(0.0, 4.0, 2001)
    x, v = mck_ode.integrate([[m]], [[c]], [[k]], lambda tt: np.array([F0 * np.sin(w * tt)]),
                             t)
    # steady state X sin(w t - phi) plus the homogeneous part matching x(0) = v(0) = 0
    H = 1.0 / (k - m * w**2 + 1j * c * w)
    xs = np.imag(F0 * H * np.exp(1j * w * t))
    vs = np.imag(1j * w * F0 * H * np.exp(1j * w * t))
    wn, z = np.sqrt(k / m), c / (2 * np.sqrt(k * m))
    wd, s = wn * np.sqrt(1 - z**2), z * wn
    a, b = -xs[0], (-vs[0] + s * -xs[0]) / wd
    xh = np.exp(-s * t) * (a * np.cos(wd * t) + b * np.sin(wd * t))
    exact = xs + xh
    assert np.max(np.abs(x[0] - exact)) < 1e-9 * np.max(np.abs(exact))
    assert x.shape == v.shape == (1, t.size)


def test_two_dof_breaks_match_dop853():
    """2-DOF with a load that switches off at a break: LSODA = DOP853 (both rtol 1e-10)."""
    M = np.diag([40.0, 300.0])
    C = np.array([[1500.0, -1000.0], [-1000.0, 1000.0]])
    K = np.array([[2.2e5, -2e4], [-2e4, 2e4]])
    T = 0.3

    def F(t):
        on = 0.0 <= t <= T
        return np.array([2e5 * 0.05 * np.sin(np.pi * t / T) ** 2 * on, 0.0])

    t = np.linspace(0.0, 2.0, 1001)
    x, v = mck_ode.integrate(M, C, K, F, t, t_breaks=(T,))
    Minv = np.linalg.inv(M)

    def rhs(tt, y):
        return np.concatenate([y[2:], Minv @ (F(tt) - C @ y[2:] - K @ y[:2])])

    ref = np.hstack([solve_ivp(rhs, (a, b), y0, method="DOP853", rtol=1e-10, atol=1e-13,
                               t_eval=t[(t >= a) & ((t < b) | (b == 2.0))]).y
                     for a, b, y0 in [(0.0, T, np.zeros(4))]] + [np.zeros((4, 0))])
    n0 = ref.shape[1]
    y_T = solve_ivp(rhs, (0.0, T), np.zeros(4), method="DOP853", rtol=1e-10,
                    atol=1e-13).y[:, -1]
    ref2 = solve_ivp(rhs, (T, 2.0), y_T, method="DOP853", rtol=1e-10, atol=1e-13,
                     t_eval=t[n0:]).y
    ref = np.hstack([ref, ref2])
    scale = np.max(np.abs(ref[:2]))
    assert np.max(np.abs(x - ref[:2])) < 1e-8 * scale
    assert np.max(np.abs(v - ref[2:])) < 1e-8 * np.max(np.abs(ref[2:]))
