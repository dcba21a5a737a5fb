"""vibreport.numerics.lti_modal: exact FOH simulation by modal decomposition."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.signal import lsim

from vibreport.numerics.lti_modal import simulate


def test_mixed_real_and_complex_modes_match_lsim():
    """Two complex pairs, two real modes, two inputs, three outputs: = lsim (FOH) to 1e-12.

    Only one mode of each conjugate pair is run (counted twice); the real modes once.
    """
    rng = np.random.default_rng(3)
    lam = np.array([-2.0 + 9.0j, -2.0 - 9.0j, -0.7 + 30.0j, -0.7 - 30.0j, -4.0, -60.0])
    Re = np.zeros((6, 6))
    Re[0:2, 0:2] = [[lam[0].real, lam[0].imag], [-lam[0].imag, lam[0].real]]
    Re[2:4, 2:4] = [[lam[2].real, lam[2].imag], [-lam[2].imag, lam[2].real]]
    Re[4, 4], Re[5, 5] = -4.0, -60.0
    T = rng.standard_normal((6, 6)) + 3 * np.eye(6)
    A = T @ Re @ np.linalg.inv(T)
    B = rng.standard_normal((6, 2))
    C = rng.standard_normal((3, 6))
    D = rng.standard_normal((3, 2))
    t = np.arange(0.0, 4.0, 1e-3)
    u = np.vstack([np.sin(5 * t) + 0.2, np.cos(17 * t) * t])
    y = simulate(A, B, C, D, u, 1e-3)
    _, y2, _ = lsim((A, B, C, D), u.T, t)
    assert np.allclose(np.sort(np.linalg.eigvals(A).imag), np.sort(lam.imag), atol=1e-9)
    assert np.max(np.abs(y - y2.T)) < 1e-12 * np.max(np.abs(y2))


def test_periodic_steady_state_equals_second_period_from_rest():
    """periodic=True on one period = the second period of a two-period run from rest."""
    A = np.array([[0.0, 1.0], [-400.0, -10.0]])  # decays within the period: sigma T = 50
    B = np.array([[0.0], [1.0]])
    C = np.array([[1.0, 0.0], [0.0, 1.0]])
    D = np.zeros((2, 1))
    n, dt = 10000, 1e-3
    t = np.arange(n) * dt
    u = (np.sin(2 * np.pi * t / (n * dt) * 3) + 0.5 * np.cos(2 * np.pi * t / (n * dt) * 41)
         + 0.3)[None]
    two = simulate(A, B, C, D, np.hstack([u, u]), dt)[:, n:]
    per = simulate(A, B, C, D, u, dt, periodic=True)
    assert np.max(np.abs(per - two)) < 1e-12 * np.max(np.abs(two))


def test_periodic_refuses_a_mode_that_does_not_decay():
    A = np.array([[0.0, 1.0], [-400.0, -1e-6]])
    with pytest.raises(ValueError, match="decay"):
        simulate(A, np.array([[0.0], [1.0]]), np.eye(2), np.zeros((2, 1)),
                 np.ones((1, 1000)), 1e-3, periodic=True)
