"""SDOF closed forms (vibreport.numerics.sdof) against the central_difference spec, section 6.6.

Car values: k = 17000 N/m (source p. 19), m = 250 kg (an assumption of the spec).
"""

from __future__ import annotations

import numpy as np
import pytest

from vibreport.numerics import sdof

M_CAR, K_CAR = 250.0, 17000.0
CC = 2.0 * np.sqrt(K_CAR * M_CAR)
T_POINTS = [0.25, 0.5, 1.0, 2.0]

#: spec section 6.6, exact free response x(t) in m at T_POINTS
SPEC_FREE = {
    (0.0, 0.05, 0.0): [-2.356466e-2, -2.778827e-2, -1.911248e-2, -3.538852e-2],
    (0.0, 0.0, 0.5): [5.347769e-2, -5.040734e-2, 5.602931e-2, -4.283437e-2],
    (0.25, 0.05, 0.0): [-5.297484e-3, -1.522562e-2, 8.017045e-4, -8.362347e-4],
    (0.25, 0.0, 0.5): [3.407052e-2, -1.679173e-2, 7.901458e-3, -2.614506e-4],
    (1.0, 0.05, 0.0): [1.948008e-2, 4.148215e-3, 1.212411e-4, 6.015225e-8],
    (1.0, 0.0, 0.5): [1.590703e-2, 4.048536e-3, 1.311251e-4, 6.877521e-8],
    (2.0, 0.05, 0.0): [3.100286e-2, 1.784538e-2, 5.911868e-3, 6.488176e-4],
    (2.0, 0.0, 0.5): [1.006655e-2, 5.798606e-3, 1.920980e-3, 2.108243e-4],
}


def test_car_frequency_and_critical_damping():
    # spec prints 7 significant digits: 5e-7 relative covers its rounding
    assert sdof.natural_frequency(M_CAR, K_CAR) == pytest.approx(8.246211, rel=5e-7)
    assert sdof.critical_damping(M_CAR, K_CAR) == pytest.approx(4123.106, rel=5e-7)
    assert sdof.damping_ratio(M_CAR, 1030.776, K_CAR) == pytest.approx(0.25, rel=1e-6)
    assert sdof.damped_natural_frequency(M_CAR, 0.25 * CC, K_CAR) == pytest.approx(
        7.984360, rel=5e-7)


@pytest.mark.parametrize(("key", "expected"), list(SPEC_FREE.items()))
def test_free_response_matches_spec(key, expected):
    zeta, x0, v0 = key
    x = sdof.free_response(M_CAR, zeta * CC, K_CAR, x0, v0, T_POINTS)
    # the spec prints 7 significant digits: relative 1e-6 (plus a tiny absolute floor
    # for the 6e-8 m values of the critically damped case)
    np.testing.assert_allclose(x, expected, rtol=1e-6, atol=1e-13)


@pytest.mark.parametrize("zeta", [0.0, 0.25, 1.0, 2.0])
def test_free_response_initial_values_and_ode(zeta):
    """x(0) = x0, x'(0) = v0 and m x'' + c x' + k x = 0 by finite differences."""
    c = zeta * CC
    x0, v0 = 0.03, -0.2
    h = 1e-5
    t = np.array([0.0, h, 2 * h])
    x = sdof.free_response(M_CAR, c, K_CAR, x0, v0, t)
    assert x[0] == pytest.approx(x0, abs=1e-15)
    # one-sided difference of O(h) error: x'' ~ 200 m/s^2 -> error ~ 1e-3 x h... well below 1e-5
    assert (x[1] - x[0]) / h == pytest.approx(v0, abs=1e-2 * abs(v0) + 1e-3)
    tc = np.array([0.3 - h, 0.3, 0.3 + h])
    xc = sdof.free_response(M_CAR, c, K_CAR, x0, v0, tc)
    acc = (xc[2] - 2 * xc[1] + xc[0]) / h**2
    vel = (xc[2] - xc[0]) / (2 * h)
    residual = M_CAR * acc + c * vel + K_CAR * xc[1]
    # central differences with h = 1e-5 s: round-off ~ eps * x / h^2 * m ~ 1e-3 N against
    # forces of order k x ~ 500 N
    assert abs(residual) < 1e-2 * K_CAR * 0.03


def test_critical_damping_is_continuous():
    """Just below, at and just above zeta = 1 the three forms agree."""
    t = np.linspace(0, 2, 50)
    at = sdof.free_response(M_CAR, CC, K_CAR, 0.05, 0.1, t)
    for eps in (1e-7, -1e-7):
        near = sdof.free_response(M_CAR, CC * (1 + eps), K_CAR, 0.05, 0.1, t)
        # the response changes by O(eps) near zeta = 1; 1e-6 of the 0.05 m scale
        np.testing.assert_allclose(near, at, atol=5e-8)


def test_overdamped_release_never_crosses_zero():
    t = np.linspace(0, 5, 2001)
    for zeta in (1.0, 2.0):
        assert sdof.free_response(M_CAR, zeta * CC, K_CAR, 0.05, 0.0, t).min() >= 0.0


def test_log_decrement_and_amplitude_ratio():
    """zeta = 0.25: log decrement 1.62232, amplitude ratio per cycle 0.19744 (spec 6.6)."""
    c = 0.25 * CC
    wd = sdof.damped_natural_frequency(M_CAR, c, K_CAR)
    Td = 2 * np.pi / wd
    x = sdof.free_response(M_CAR, c, K_CAR, 0.05, 0.0, [0.0, Td])
    assert x[1] / x[0] == pytest.approx(0.19744, rel=3e-5)  # 5 printed digits
    # 2 pi zeta / sqrt(1 - zeta^2) = 1.6223115; the spec prints 1.62232, one unit off in
    # its last digit, so the tolerance (6e-6) admits the spec's rounding slip and no more
    assert np.log(x[0] / x[1]) == pytest.approx(2 * np.pi * 0.25 / np.sqrt(1 - 0.25**2),
                                                rel=1e-12)
    assert np.log(x[0] / x[1]) == pytest.approx(1.62232, rel=6e-6)


def test_harmonic_steady_state():
    # static limit: X = F0 / k, no phase
    amp, phase = sdof.harmonic_steady_state(2.0, 0.5, 800.0, 10.0, 1e-9)
    assert amp == pytest.approx(10.0 / 800.0, rel=1e-12)
    assert phase == pytest.approx(0.0, abs=1e-9)
    # at resonance: X = F0 / (c omega_n), lag 90 degrees
    wn = sdof.natural_frequency(2.0, 800.0)
    amp, phase = sdof.harmonic_steady_state(2.0, 0.5, 800.0, 10.0, wn)
    assert amp == pytest.approx(10.0 / (0.5 * wn), rel=1e-12)
    assert phase == pytest.approx(-np.pi / 2, rel=1e-12)


def test_bad_arguments():
    with pytest.raises(ValueError, match="positive"):
        sdof.natural_frequency(0.0, 1.0)
    with pytest.raises(ValueError, match="zeta"):
        sdof.damped_natural_frequency(M_CAR, 2 * CC, K_CAR)
    with pytest.raises(ValueError, match="damping"):
        sdof.free_response(M_CAR, -1.0, K_CAR, 0.0, 1.0, [0.0])
