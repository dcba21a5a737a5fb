"""central_difference with a user's own inputs (issue 19): checks whose tolerance is the
method's own error estimate, windows that follow the system, any 1-4 DOF system.

Pins the failures the issue names: ``load.omega: 20`` failed
``steady_central_difference_dt_0.0885_x2`` (a fixed 10-20 s window and a fixed 0.1 %
tolerance at a step whose free part decays by only 0.99995 per step), and other initial
conditions failed ``velocity_order_central_difference`` against a fixed 2 +- 0.05.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pandas as pd
import pytest

from vibreport.numerics import integrators as itg
from vibreport.studies.central_difference import inputs as cdin
from vibreport.studies.central_difference.checks import ORDER_TOL_CAP, order_tolerance
from vibreport.studies.central_difference.model import fitted_order, harmonic_fit, spectral_radius
from vibreport.studies.central_difference.steady_state import (
    MEASURABLE,
    fit_gain,
    newmark_amplification,
    simulate_steady,
    steady_window,
)
from vibreport.study import run_study

P = "central_difference"


@pytest.fixture
def cfg(default_config):
    return copy.deepcopy(default_config[P])


def _small(cfg):
    cfg["checks"].update(convergence_dt=[0.01, 0.005, 0.0025, 0.00125],
                         sweep_dt=[0.04, 0.0885], stability_dt=[0.1], stability_t_end=12.0)
    cfg["sdof_car"].update(zeta=[0.25], initial_conditions=[{"x0": 0.05, "v0": 0.0}],
                           dt=[0.02, 0.01, 0.005])
    return cfg


def _run(cfg, out):
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("VIBREPORT_FIGURE_WORKERS", "0")
        mp.setattr("vibreport.plotting.save_figure", lambda *args: None)
        return run_study(P, cfg, out)


def test_newmark_amplification_matches_a_free_run(cfg):
    """The Newmark map on [x; v] reproduces itg.newmark without load, step by step."""
    sys_ = cdin.parse(cfg).system
    dt, n = 0.04, 30
    A = newmark_amplification(sys_.M, sys_.C, sys_.K, dt, 0.5, 0.25)
    x0, v0 = np.array([0.01, -0.02]), np.array([0.3, 0.1])
    h = itg.newmark(sys_.M, sys_.C, sys_.K, np.zeros((n + 1, 2)), x0, v0, dt, n,
                    gamma=0.5, beta=0.25)
    y = np.concatenate([x0, v0])
    for k in range(n):
        y = A @ y
    np.testing.assert_allclose(y[:2], h.x[-1], rtol=1e-10, atol=1e-14)
    # average acceleration is the Cayley map of the state matrix: |z| = |(1+l dt/2)/(1-l dt/2)|
    lam = np.linalg.eigvals(np.block([[np.zeros((2, 2)), np.eye(2)],
                                      [-np.linalg.solve(sys_.M, sys_.K),
                                       -np.linalg.solve(sys_.M, sys_.C)]]))
    z = np.abs((1 + lam * dt / 2) / (1 - lam * dt / 2))
    assert itg.spectral_radius(A) == pytest.approx(z.max(), rel=1e-10)


def test_fit_gain_bounds_the_amplitude_error():
    """A perturbation of max size 1 moves the fitted amplitude by at most fit_gain."""
    rng = np.random.default_rng(1)
    t = np.arange(0, 5.0, 0.01)
    g = fit_gain(t, 12.5)
    base = np.sin(12.5 * t + 0.3)[:, None] * 0.2
    a0 = harmonic_fit(t, base, 12.5)
    assert a0[0] == pytest.approx(0.2, rel=1e-12)
    for _ in range(20):
        e = rng.uniform(-1, 1, size=(len(t), 1)) * 1e-3
        assert abs(harmonic_fit(t, base + e, 12.5)[0] - a0[0]) <= g * 1e-3
    assert 1.0 < g < 3.0  # about 2 sqrt(2)/pi... for many whole periods


def test_auto_window_follows_the_decay():
    """auto: n0 from rho^n0 = 1e-6, then 10 load periods; capped near rho = 1."""
    n0, n1 = steady_window(0.955242, 0.04, 12.5, None)
    assert n0 == math.ceil(math.log(1e-6) / math.log(0.955242))
    assert (n1 - n0) * 0.04 == pytest.approx(10 * 2 * math.pi / 12.5, abs=0.04)
    assert steady_window(0.99995, 0.0885, 12.5, None) is None  # 276000 steps: not simulated
    assert steady_window(0.9, 0.04, 12.5, (10.0, 20.0)) == (250, 500)


def test_omega_20_step_near_the_limit_is_left_out_not_failed(cfg):
    """Issue 19: at dt = 0.0885 s (rho = 0.99995) no record within the budget shows the steady
    state, so the simulation is not compared; at dt = 0.04 s the fit agrees with the closed
    form within its own bound, which is far below the old fixed 0.1 %."""
    cfg["load"]["omega"] = 20.0
    inp = cdin.parse(cfg)
    sys_ = inp.system
    assert spectral_radius(sys_, 0.0885) == pytest.approx(0.99995, abs=2e-5)
    assert simulate_steady(sys_, "central_difference", 0.0885, inp.newmark, None) is None
    # a fixed 10-20 s window leaves the free part in it: the bound says so
    near = simulate_steady(sys_, "central_difference", 0.0885, inp.newmark, (10.0, 20.0))
    X = np.abs(itg.central_difference_harmonic_amplitude(sys_.M, sys_.C, sys_.K, sys_.F0,
                                                         20.0, 0.0885))
    assert near.gain * near.transient_left > MEASURABLE * X.max()
    far = simulate_steady(sys_, "central_difference", 0.04, inp.newmark, None)
    X = np.abs(itg.central_difference_harmonic_amplitude(sys_.M, sys_.C, sys_.K, sys_.F0,
                                                         20.0, 0.04))
    assert np.all(np.abs(far.amplitude - X) <= far.tolerance)
    assert np.all(far.tolerance < 1e-4 * X)  # against the old fixed 1e-3


def test_omega_20_builds_with_every_check_passing(cfg, tmp_path):
    cfg = _small(cfg)
    cfg["load"]["omega"] = 20.0
    _run(cfg, tmp_path / P)
    checks = pd.read_csv(tmp_path / P / "checks.csv")
    assert checks.passed.all(), checks[~checks.passed]
    assert "steady_central_difference_dt_0.0885_x2" not in set(checks.id)
    assert "steady_central_difference_dt_0.04_x2" in set(checks.id)


def test_order_tolerance_from_local_orders():
    dts = np.array([0.01, 0.005, 0.0025, 0.00125])
    # an exact power law: the floor only
    assert order_tolerance(dts, 3.0 * dts**2, 2.0) == pytest.approx(0.05, abs=1e-9)
    # a pre-asymptotic second-order error e = dt^2 (1 + 20 dt): fit above 2, within its
    # tolerance, while the fixed 0.05 would fail
    e = dts**2 * (1 + 20 * dts)
    p = fitted_order(dts, e)
    assert abs(p - 2) > 0.05
    assert abs(p - 2) <= order_tolerance(dts, e, 2.0)
    # a first-order scheme checked against order 2 fails whatever its noise
    e1 = dts * (1 + 0.5 * dts)
    assert abs(fitted_order(dts, e1) - 2) > order_tolerance(dts, e1, 2.0)
    assert order_tolerance(dts, dts**2 * (1 + 1e4 * dts**2), 2.0) <= ORDER_TOL_CAP


@pytest.mark.slow
def test_other_initial_conditions_build(cfg, tmp_path):
    """Issue 19: other initial conditions failed velocity_order_central_difference (2.064
    against 2 +- 0.05); with the tolerance from the local orders every check passes."""
    cfg = _small(cfg)
    cfg["initial_conditions"] = {"x0": [0.1, 0.0], "v0": [0.0, -0.5]}
    _run(cfg, tmp_path / P)
    checks = pd.read_csv(tmp_path / P / "checks.csv").set_index("id")
    assert checks.passed.all(), checks[~checks.passed]
    assert checks.loc["velocity_order_central_difference", "tolerance"] >= 0.05


def test_spectral_radius_two_ways(cfg):
    """inputs.cd_spectral_radius (numpy, for the cost estimate) equals the integrators'."""
    inp = cdin.parse(cfg)
    s = inp.system
    for dt in (0.01, 0.04, 0.0885, 0.1):
        assert cdin.cd_spectral_radius(s.M, s.C, s.K, dt) == pytest.approx(
            spectral_radius(s, dt), rel=1e-12)
