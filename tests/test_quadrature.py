"""vibreport.numerics.quadrature: vectorised adaptive Gauss-Kronrod (21 points)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import quad_vec

from vibreport.numerics.quadrature import adaptive_gk21


def test_sharp_resonances_of_different_scale_to_closed_form():
    """Two resonance peaks (Lorentzians) of very different size: each component to 1e-10.

    ``integral_0^L  g / ((x - x0)^2 + g^2) dx = atan((L - x0)/g) + atan(x0/g)``.
    """
    x0, g = np.array([3.0, 7.5]), np.array([1e-3, 2e-2])
    scale = np.array([1.0, 1e6])
    calls = []

    def f(x):
        calls.append(x.size)
        return scale * g / ((x[:, None] - x0) ** 2 + g**2)

    val, err = adaptive_gk21(f, 0.0, 10.0, epsrel=1e-10)
    exact = scale * (np.arctan((10.0 - x0) / g) + np.arctan(x0 / g))
    assert val == pytest.approx(exact, rel=1e-10)
    assert np.all(err <= 1e-10 * np.abs(val))
    assert len(calls) < 40  # one call per refinement round, not one per node


def test_matches_quad_vec_with_break_points():
    def f(x):
        return np.column_stack([np.sqrt(np.abs(x - 1.0)), np.exp(-x) * np.cos(20 * x)])

    val, _ = adaptive_gk21(f, 0.0, 3.0, points=(1.0,), epsrel=1e-11)
    ref = sum(quad_vec(lambda x: f(np.array([x]))[0], a, b, epsrel=1e-13, norm="max")[0]
              for a, b in ((0.0, 1.0), (1.0, 3.0)))
    assert val == pytest.approx(ref, rel=1e-11)


def test_polynomial_exact_on_one_interval():
    """Degree 19: exact for the 10-point Gauss rule and the Kronrod rule, so the error
    estimate is round-off and one round (one call) suffices."""
    calls = []

    def f(x):
        calls.append(1)
        return (x**19)[:, None]

    val, _ = adaptive_gk21(f, 0.0, 1.0, epsrel=1e-12)
    assert val[0] == pytest.approx(1 / 20, rel=1e-14)
    assert len(calls) == 1


def test_refuses_when_the_tolerance_cannot_be_met():
    with pytest.raises(RuntimeError, match="not met"):
        adaptive_gk21(lambda x: (1.0 / np.sqrt(np.abs(x - 0.3)))[:, None], 0.0, 1.0,
                      epsrel=1e-14, max_intervals=200)


def test_not_strict_warns_and_returns_the_estimate():
    with pytest.warns(RuntimeWarning, match="not met"):
        val, err = adaptive_gk21(lambda x: (1.0 / np.abs(x - 0.3))[:, None], 0.0, 1.0,
                                 epsrel=1e-8, max_intervals=100, strict=False)
    assert val.shape == err.shape == (1,)
    assert np.isfinite(val[0])
