"""Exact solution and system properties (vibreport.numerics.linear), spec section 6.1/6.3.

The source's 2-DOF system: M = diag(50, 100) kg, C = [[700, -2800], [-2800, 12300]] N s/m,
K = [[3000, -1200], [-1200, 51000]] N/m, F = [500, 200] sin(12.5 t) N, from rest.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from vibreport.numerics import linear

M = np.diag([50.0, 100.0])
C = np.array([[700.0, -2800.0], [-2800.0, 12300.0]])
K = np.array([[3000.0, -1200.0], [-1200.0, 51000.0]])
F0 = np.array([500.0, 200.0])
W = 12.5
Z = np.zeros(2)

#: spec 6.1: t -> (x1, x2, v1, v2), 6 significant digits
SPEC_EXACT = {
    0.04: (0.00128462, 0.00027567, 0.0946752, 0.0203919),
    0.08: (0.00957320, 0.00204271, 0.337288, 0.0711393),
    0.12: (0.0288913, 0.00603216, 0.625761, 0.126688),
    0.16: (0.0585279, 0.0118566, 0.831769, 0.158371),
    0.20: (0.0927919, 0.0180798, 0.841489, 0.143879),
    0.50: (-0.141448, -0.0376749, -1.40403, -0.210772),
    1.00: (-0.0506528, -0.0228206, -2.31082, -0.463848),
}


@pytest.fixture(scope="module")
def exact():
    return linear.harmonic_exact(M, C, K, F0, W, Z, Z)


def test_exact_state_matches_spec(exact):
    t = np.array(sorted(SPEC_EXACT))
    y = exact.state(t)
    for k, tk in enumerate(t):
        # 6 significant digits printed: relative 1e-5 covers the rounding of the smallest
        np.testing.assert_allclose(y[k], SPEC_EXACT[tk], rtol=1e-5)


def test_exact_against_solve_ivp(exact):
    """Spec 6.1: a DOP853 run at rtol 1e-13 agrees to 2.3e-13 m."""
    t = np.linspace(0.0, 1.0, 201)
    x_ivp = linear.solve_ivp_reference(M, C, K, lambda s: F0 * np.sin(W * s), Z, Z, t)
    # the spec's 2.3e-13 with a margin for platform differences of the error control
    assert np.max(np.abs(x_ivp - exact.displacement(t))) < 1e-11


def test_initial_state_and_equation_of_motion(exact):
    y0 = exact.state([0.0])[0]
    np.testing.assert_allclose(y0, 0.0, atol=1e-15)
    # residual of M x'' + C x' + K x - F from a centred difference of the exact velocity
    h, t = 1e-6, 0.37
    v = exact.velocity([t - h, t + h])
    acc = (v[1] - v[0]) / (2 * h)
    x, xd = exact.displacement([t])[0], exact.velocity([t])[0]
    res = M @ acc + C @ xd + K @ x - F0 * np.sin(W * t)
    # O(h^2) truncation and eps/h round-off of the difference: ~1e-6 N against ~1e3 N forces
    assert np.max(np.abs(res)) < 1e-3


def test_steady_state_amplitude_and_phase(exact):
    """Spec 6.1: |X| = 0.145006, 0.032551 m; phases -162.48 deg, -149.34 deg."""
    X = exact.steady_amplitude
    np.testing.assert_allclose(np.abs(X), [0.145006, 0.032551], atol=5e-7)
    np.testing.assert_allclose(np.degrees(np.angle(X)), [-162.48, -149.34], atol=5e-3)
    np.testing.assert_allclose(X, linear.harmonic_steady_state_amplitude(M, C, K, F0, W),
                               rtol=1e-12)


def test_frequencies_modes_and_limit():
    """Spec 6.1/6.3: omega = 7.70460, 22.59732 rad/s; modes [1, 0.026629], [1, -18.7766];
    eigenvalues of M^-1 K 59.36091 and 510.63909; dt_crit = 0.0885061 s."""
    w, phi = linear.natural_frequencies(M, K)
    np.testing.assert_allclose(w, [7.70460, 22.59732], atol=5e-6)
    np.testing.assert_allclose(w**2, [59.36091, 510.63909], atol=5e-6)
    np.testing.assert_allclose(phi[1] / phi[0], [0.026629, -18.7766], rtol=5e-5)
    np.testing.assert_allclose(phi.T @ M @ phi, np.eye(2), atol=1e-12)
    assert linear.critical_time_step(M, K) == pytest.approx(0.0885061, abs=5e-8)
    assert linear.critical_time_step(M, np.zeros((2, 2))) == np.inf
    # non-classical damping: off-diagonal of Phi^T C Phi is 35.39 (magnitude; sign follows
    # the sign convention of the eigenvectors)
    assert abs((phi.T @ C @ phi)[0, 1]) == pytest.approx(35.39, abs=5e-3)


def test_state_eigenvalues():
    """Spec 6.1: -1.12536 +- 9.54094 i, -2.48303 and -132.266 1/s."""
    lam = linear.state_eigenvalues(M, C, K)
    np.testing.assert_allclose(lam.real, [-132.266, -2.48303, -1.12536, -1.12536], rtol=5e-6)
    np.testing.assert_allclose(np.sort(lam.imag), [-9.54094, 0.0, 0.0, 9.54094], atol=5e-6)
    np.testing.assert_allclose(np.linalg.eigvalsh(C), [59.50, 12940.5], atol=5e-3)


def test_exact_energy_balance_at_one_second(exact):
    """Spec 6.1: at 1 s E_kin = 144.255 J, E_pot = 15.741 J, work 341.905 J, dissipated
    181.908 J (balance 3e-10). Work and dissipation integrated alongside the state."""
    A = linear.state_matrix(M, C, K)
    Minv = np.linalg.inv(M)

    def rhs(t, y):
        v = y[2:4]
        f = F0 * np.sin(W * t)
        dy = np.empty(6)
        dy[:4] = A @ y[:4]
        dy[2:4] += Minv @ f
        dy[4] = f @ v
        dy[5] = v @ C @ v
        return dy

    sol = solve_ivp(rhs, (0.0, 1.0), np.zeros(6), method="DOP853", rtol=1e-12, atol=1e-14)
    y = sol.y[:, -1]
    np.testing.assert_allclose(y[:4], exact.state([1.0])[0], atol=1e-10)
    x, v = y[:2], y[2:4]
    e_kin, e_pot = 0.5 * v @ M @ v, 0.5 * x @ K @ x
    # printed to 3 decimals
    assert e_kin == pytest.approx(144.255, abs=5e-4)
    assert e_pot == pytest.approx(15.741, abs=5e-4)
    assert y[4] == pytest.approx(341.905, abs=5e-4)
    assert y[5] == pytest.approx(181.908, abs=5e-4)
    assert abs(e_kin + e_pot - y[4] + y[5]) < 1e-8


@pytest.mark.parametrize("zeta", [0.25, 1.0, 2.0])
def test_expm_action_both_paths_against_sdof_closed_form(zeta):
    """Critical damping makes A defective (eigenvector fallback to scipy expm); the other
    regimes use the eigendecomposition. Both reproduce the SDOF closed form."""
    from vibreport.numerics import sdof

    m, k = 250.0, 17000.0
    c = zeta * 2 * np.sqrt(k * m)
    t = np.linspace(0.0, 2.0, 41)
    A = linear.state_matrix([[m]], [[c]], [[k]])
    x = linear.expm_action(A, t, np.array([0.05, 0.5]))[:, 0]
    # round-off of either evaluation: far below 1e-12 m on a 0.05 m response
    np.testing.assert_allclose(x, sdof.free_response(m, c, k, 0.05, 0.5, t), atol=1e-12)
