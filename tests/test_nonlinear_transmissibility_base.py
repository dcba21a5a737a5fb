"""nonlinear_transmissibility.base_excitation: road input, gravity preload, ISO 2631 on ISO 8608.

Oracles: the linear suspension's closed-form transmissibility, the equation-of-motion
identity (first harmonic of the body acceleration = w^2 x_1), the linearization about the
static point for a small road amplitude, issue 24's static point of the cubic spring under
2060 N (1.27 mm, 4.86e6 N/m, 24.4 Hz), and the exact spectral a_w of a linear suspension on the
same periodic realisation as the time-domain run.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from vibreport.studies.nonlinear_transmissibility import base_excitation as be
from vibreport.studies.nonlinear_transmissibility import inputs
from vibreport.studies.nonlinear_transmissibility.transmissibility import system


@pytest.fixture(scope="module")
def inp(default_config):
    return inputs.parse(copy.deepcopy(default_config["nonlinear_transmissibility"]))


ROAD = {"road_class": "C", "v": 20.0, "f_lo": 0.5, "f_hi": 40.0, "duration": 8.0, "fs": 512.0,
        "seed": 3}


def test_linear_suspension_closed_form(inp):
    s = system(inp, 1.0, 1.0, "source")
    h = be.harmonic_transmissibility(s, 1e-3, 0.1 * inp.w_n0, 10 * inp.w_n0, H=3)
    assert h.complete.all()
    ref = be.linear_transmissibility(s.M, s.k_m, s.c_n, h.w_rad_s)
    assert h.T_disp_1.to_numpy() == pytest.approx(ref, rel=1e-10)
    assert h.stable.all()
    assert h.f_Hz.to_numpy() == pytest.approx(h.w_rad_s.to_numpy() / (2 * math.pi))


@pytest.mark.parametrize("g", [None, 10.0])
def test_acceleration_first_harmonic_identity(inp, g):
    """M x'' = -(F_s + F_d): the first harmonic of the body acceleration is w^2 x_1 exactly
    (to the Newton tolerance) for the source's design, with and without the weight."""
    s = system(inp, 3.0, 0.8, "source")
    h = be.harmonic_transmissibility(s, 1e-3, 0.1 * inp.w_n0, 10 * inp.w_n0, H=6, g=g)
    assert h.complete.all()
    assert h.T_acc_1.to_numpy() == pytest.approx(h.T_disp_1.to_numpy(), rel=1e-7)
    # Parseval: the r.m.s. holds at least the first harmonic
    assert np.all(h.T_acc_rms >= h.T_acc_1 * (1 - 1e-9))


def test_static_point_issue24(inp):
    """Cubic spring under the 2060 N weight (206 kg at g = 10): x_s = 1.27 mm, k_t = 4.86e6 N/m,
    24.4 Hz (against 11.1 Hz for the linear spring)."""
    s = system(inp, 3.0, 1.0, "source")
    sp = be.static_point(s, 2060.0 / s.M)
    assert sp["x_s_m"] == pytest.approx(1.27e-3, abs=5e-6)
    assert sp["k_t_N_m"] == pytest.approx(4.86e6, rel=1e-3)
    assert sp["f_t_Hz"] == pytest.approx(24.4, abs=0.05)
    assert s.k_m * sp["x_s_m"] ** 3 == pytest.approx(2060.0)


def test_preload_small_road_is_linear_about_static_point(inp):
    """With the weight and a road amplitude 1e-4 x_s, the cubic spring with a linear damper
    behaves as the linear suspension of tangent stiffness k_t (error O((Y/x_s)^2)... here the
    first correction is O(T Y/x_s) = 1e-4)."""
    s = system(inp, 3.0, 1.0, "illustrative")
    g = 2060.0 / s.M
    sp = be.static_point(s, g)
    Y = 1e-4 * sp["x_s_m"]
    h = be.harmonic_transmissibility(s, Y, 0.2 * sp["w_t_rad_s"], 5 * sp["w_t_rad_s"], H=4, g=g)
    ref = be.linear_transmissibility(s.M, sp["k_t_N_m"], s.c_n, h.w_rad_s)
    assert h.T_disp_1.to_numpy() == pytest.approx(ref, rel=2e-3)
    # the mean deflection is second order in Y
    assert np.max(np.abs(h.travel_mean_m)) < 1e-2 * Y


def test_road_time_domain_matches_spectral_for_linear(inp):
    """Linear suspension on one periodic ISO 8608 realisation: the RK4 run's a_w equals the
    realisation's exact spectral sum within the integrator's error (halving the step
    shrinks the difference)."""
    s = system(inp, 1.0, 1.0, "source")
    ref = be.linear_road_aw(s.M, s.k_m, s.c_n, **ROAD)
    r1 = be.road_response(s, **ROAD)
    r2 = be.road_response(s, h_max=0.25 / ROAD["fs"], **ROAD)
    e1, e2 = abs(r1["a_w_m_s2"] / ref - 1), abs(r2["a_w_m_s2"] / ref - 1)
    assert e2 < 2e-3
    assert e2 <= e1 + 1e-12
    assert r2["transient"] < 1e-2  # first pass (with the start) against the measured one
    assert r1["comfort_band"] == be.iso2631.comfort_band(r1["a_w_m_s2"])


def test_compare_designs_ranks_by_aw(inp):
    systems = {"linear": system(inp, 1.0, 1.0, "source"),
               "source design": system(inp, 3.0, 0.8, "source")}
    harm, ride = be.compare_designs(systems, Y=1e-3, w_lo=0.1 * inp.w_n0, w_hi=10 * inp.w_n0,
                                    road=ROAD, H=4)
    assert set(harm.design) == set(systems)
    assert sorted(ride["rank"]) == [1, 2]
    best = ride.sort_values("a_w_m_s2").iloc[0]
    assert best["rank"] == 1
    assert np.all(np.isfinite(ride.select_dtypes("number").to_numpy()))


def test_base_tables(inp):
    """The page's tables: the linear design's time-domain a_w matches its spectral a_w, the
    source's design and the linear suspension are always present, gravity adds the static table."""
    kw = {"Y": 1e-3, "road_class": "C", "v": 15.0, "f_band": (0.5, 40.0), "duration": 4.0,
          "seed": 2, "candidates": ((1.0, 1.0, 0.1),), "H": 4}
    t = be.base_tables(inp, **kw)
    assert {"linear", "source design", "linear, c x 0.1"} == set(t["base_ride"].design)
    assert abs(t["base_ride_check"].rel_diff.iloc[0]) < 2e-3
    assert t["base_static"].empty
    tg = be.base_tables(inp, g=10.0, **kw)
    st_ = tg["base_static"].set_index("design")
    assert st_.loc["linear", "x_s_m"] == pytest.approx(inp.mass * 10.0 / inp.k_m(1.0))
    # a linear spring with gravity moves about its static point exactly as without it
    a0 = t["base_ride"].set_index("design").loc["linear", "a_w_m_s2"]
    a1 = tg["base_ride"].set_index("design").loc["linear", "a_w_m_s2"]
    assert a1 == pytest.approx(a0, rel=1e-9)


def _road_time_domain(s, w, Y, g):
    """T_disp and travel of the unregularized power law under the road Y sin(w t) (DOP853,
    80 periods to settle, then one period sampled 4096 times)."""
    from scipy.integrate import solve_ivp

    xs = (s.M * g / s.k_m) ** (1 / s.m) if g else 0.0
    Mg = s.M * g if g else 0.0

    def f(t, u):
        z, v = u
        spring = s.k_m * np.sign(xs + z) * np.abs(xs + z) ** s.m - Mg
        return [v, (s.M * Y * w * w * np.sin(w * t) - s.c_n * np.sign(v) * np.abs(v) ** s.n
                    - spring) / s.M]

    T = 2 * np.pi / w
    u = solve_ivp(f, (0, 80 * T), [0.0, 0.0], method="DOP853", rtol=1e-10, atol=1e-15).y[:, -1]
    tt = 80 * T + np.linspace(0, T, 4097)[:-1]
    z = solve_ivp(f, (tt[0], tt[0] + T), u, method="DOP853", rtol=1e-10, atol=1e-15,
                  t_eval=tt).y[0]
    x = z + Y * np.sin(w * tt)
    return 2 * abs(np.mean(x * np.exp(-1j * w * tt))) / Y, 0.5 * (z.max() - z.min())


@pytest.mark.parametrize("g", [9.81, None])
def test_design_road_response_matches_the_time_domain_of_the_true_power_law(inp, g):
    """Issue 24 review: the damper's regularization velocity was reg_rel Y sqrt(k_m/M), 7 mm/s
    for the cubic spring (sqrt(k_3/M) is not a frequency), above the ride-band velocities, so
    the n = 0.8 damper acted almost linearly (T_disp 1.00967 at 31.4 rad/s with gravity against
    1.00331 from the time domain). Now the secant frequency at Y sets it: harmonic balance
    (6 harmonics) against DOP853 on the unregularized law, T_disp to 5e-4, travel to 5e-3."""
    s = system(inp, 3.0, 0.8)
    h = be.harmonic_transmissibility(s, 1e-3, 0.1 * inp.w_n0, 10 * inp.w_n0, H=6, g=g)
    for w in (33.3, 64.0):
        i = int(np.argmin(np.abs(h.w_rad_s.to_numpy() - w)))
        T, travel = _road_time_domain(s, float(h.w_rad_s[i]), 1e-3, g)
        assert h.T_disp_1[i] == pytest.approx(T, rel=5e-4)
        assert h.travel_m[i] == pytest.approx(travel, rel=5e-3)
        # the regularization velocity is far below the orbit's velocity amplitude
        assert be.secant_frequency(s, 1e-3) * 1e-4 * 1e-3 < 0.05 * w * travel
