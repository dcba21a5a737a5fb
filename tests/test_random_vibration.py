"""H2 norms and variances: closed forms against quadrature and Lyapunov solves (spec 2.4, 6.1-6.5)."""

from __future__ import annotations

import numpy as np
import pytest

from vibreport.numerics.random_vibration import (
    band_variance,
    h2_integral,
    lyapunov_covariance,
    sdof_variance,
    tmd_h2_closed_form,
    tmd_h2_lyapunov,
    tmd_h2_quadrature,
    tmd_state_space,
    zeta2_from_primary,
    zeta2_to_primary,
)

POINTS = [(0.02, 0.9, 0.03, 0.0), (0.01, 0.99, 0.05, 0.0), (0.08, 1.3, 0.4, 0.0),
          (0.02, 0.9, 0.05, 0.01), (0.01, 0.99, 0.05, 0.01), (0.05, 0.6, 0.02, 0.03)]


@pytest.mark.parametrize(("mu", "f", "z2", "z1"), POINTS)
def test_closed_form_against_quadrature_and_lyapunov(mu, f, z2, z1):
    cf = tmd_h2_closed_form(mu, f, z2, z1)
    qd = tmd_h2_quadrature(mu, f, z2, z1)
    ly = tmd_h2_lyapunov(mu, f, z2, z1)
    # 1e-9: quadrature at epsrel 1e-13 on split intervals; Lyapunov is a direct solve
    for other in (qd, ly):
        assert pytest.approx(cf.I1, rel=1e-9) == other.I1
        assert other.Ir == pytest.approx(cf.Ir, rel=1e-9)
        assert other.zeta_e == pytest.approx(cf.zeta_e, rel=1e-9)
        assert pytest.approx(cf.R, rel=1e-9) == other.R


def test_spec_values_6_1():
    h = tmd_h2_closed_form(0.02, 0.9, 0.03)
    assert h.zeta_e == pytest.approx(0.011981204, abs=5e-10)  # spec prints 9 decimals
    assert pytest.approx(4.468632, abs=5e-7) == h.R


def test_zeta1_zero_forms():
    mu, f, z = 0.02, 0.9, 0.03
    Q = ((1 + mu) * f**2 - 1) ** 2 + mu * f**2 + 4 * (1 + mu) * z**2
    h = tmd_h2_closed_form(mu, f, z)
    assert pytest.approx(np.pi * Q / (4 * mu * z), rel=1e-13) == h.I1
    assert h.Ir == pytest.approx(np.pi / (4 * mu * z), rel=1e-13)


def test_power_balance_any_zeta1():
    for mu, f, z2, z1 in POINTS:
        h = tmd_h2_closed_form(mu, f, z2, z1)
        assert h.zeta_e == pytest.approx(mu * z2 * h.R**2, rel=1e-12)
    assert tmd_h2_closed_form(0.02, 0.9, 0.05, 0.01).zeta_e == pytest.approx(0.0183840, abs=5e-8)


def test_relative_velocity_identity():
    mu, f, z = 0.02, 0.9, 0.03
    A, B = tmd_state_space(mu, f, z)
    e = np.eye(4)
    assert h2_integral(A, B, e[3]) == pytest.approx(np.pi / (4 * mu * z), rel=1e-10)
    assert h2_integral(A, B, e[2]) == pytest.approx(np.pi / (4 * mu * z), rel=1e-10)


def test_limits_spec_6_5():
    fr = 1 / 1.02
    small, big = tmd_h2_closed_form(0.02, fr, 1e-4), tmd_h2_closed_form(0.02, fr, 10.0)
    assert small.zeta_e / 1e-4 == pytest.approx(1.0200, abs=5e-5)
    assert pytest.approx(7.141, abs=5e-4) == small.R
    assert big.zeta_e == pytest.approx(4.9017e-4, abs=5e-8)
    assert pytest.approx(0.049506, abs=5e-7) == big.R


def test_exact_zeta1_spec_6_12():
    assert tmd_h2_closed_form(0.01, 0.99, 0.05, 0.01).zeta_e == pytest.approx(0.02274, abs=5e-6)
    assert tmd_h2_closed_form(0.02, 0.98, 0.0707, 0.01).zeta_e == pytest.approx(0.03304, abs=5e-6)


def test_sdof_variance_conventions():
    # one-sided S on (0, inf): sigma^2 = pi S/(2 k c) = pi S0/(k c) with S0 = S/2 (oracle 4.2)
    m, k, c, S = 2.0, 50.0, 0.8, 3.0
    A = np.array([[0.0, 1.0], [-k / m, -c / m]])
    b = np.array([0.0, 1.0 / m])
    P = lyapunov_covariance(A, b, S)
    assert P[0, 0] == pytest.approx(sdof_variance(S, k, c), rel=1e-12)
    assert P[0, 0] == pytest.approx(np.pi * (S / 2) / (k * c), rel=1e-12)
    # band-limited quadrature approaches it for a wide band
    wn = np.sqrt(k / m)
    v = band_variance(A, b, np.array([1.0, 0.0]), S, 0.0, 200 * wn, points=[wn])
    assert v == pytest.approx(P[0, 0], rel=1e-6)  # tail beyond 200 wn ~ 1e-7


def test_oracle_variance_formula_4_2():
    # sigma^2 = 2 pi S0/(m^2 w^3) V(f, zeta, mu) for an undamped primary, own-normalised zeta
    mu, f, z_own, m, w, S0 = 0.05, 0.964212, 0.109772, 3.0, 2.0, 0.7
    V = (f**4 * (1 + mu) ** 2 + f**2 * (4 * z_own**2 * (1 + mu) - mu - 2) + 1) / (4 * f * mu * z_own)
    h = tmd_h2_closed_form(mu, f, z_own * f)
    k = m * w**2
    sigma2 = 2 * S0 * w / k**2 * h.I1  # one-sided S = 2 S0; sigma^2 = S w I1/K^2
    assert sigma2 == pytest.approx(2 * np.pi * S0 / (m**2 * w**3) * V, rel=1e-12)
    assert pytest.approx(4.44544, abs=5e-5) == V  # oracle: V_opt(0.05)


def test_normalisation_roundtrip():
    assert zeta2_to_primary(0.05, 0.98, "own") == pytest.approx(0.049)
    assert zeta2_from_primary(zeta2_to_primary(0.07, 0.98, "own"), 0.98, "own") == pytest.approx(0.07)
    assert zeta2_to_primary(0.07, 0.98, "primary") == 0.07
    with pytest.raises(ValueError):
        zeta2_to_primary(0.07, 0.98, "bogus")
