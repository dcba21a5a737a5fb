"""bump_loads_and_sizing: the physics functions against the spec's numbers (spec sections 2, 6, 7).

Each out.check of the study is asserted here through its underlying function.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from vibreport.numerics.quarter_car import QuarterCarParams, simulate, static_compressions
from vibreport.studies.bump_loads_and_sizing import checks, damper, loads, springs
from vibreport.studies.bump_loads_and_sizing.quarter_car import profile

R = 0.2159
V5 = np.array([1.85, 1.6, 1.0, 0.65, 0.2])
F5 = np.array([183903.3, 94711.62, 91396.78, 32403.4, 28648.96])
C_D = 180300 / 2**0.8


# ----------------------------------------------------------------------------- loads


def test_static_load():
    assert loads.rear_mass(113, 100, 100, 0.5, 1.0) * 9.81 == pytest.approx(2025.765, rel=1e-12)


def test_edge_arc():
    e = loads.EdgeGeometry(R, 0.127, 12.5)
    assert e.x0**2 + e.y0**2 == pytest.approx(R**2, rel=1e-14)
    assert e.x0 == pytest.approx(0.196748, abs=1e-6)
    assert e.t_climb == pytest.approx(15.740e-3, abs=1e-6)
    assert float(e.u(0.0)) == pytest.approx(27.664, abs=5e-4)
    assert float(e.u(e.t_climb)) == pytest.approx(0.0, abs=1e-9)
    assert float(e.rise(e.t_climb)) == pytest.approx(0.127, abs=1e-12)
    assert float(e.u(0.006)) == pytest.approx(8.5354, abs=5e-5)
    h = 1e-7
    fd = (e.u(0.006 + h) - e.u(0.006 - h)) / (2 * h)
    assert fd == pytest.approx(-1284.94, abs=0.01)
    assert fd == pytest.approx(float(e.du_dt(0.006)), rel=1e-6)
    assert e.time_of_speed(8.45) == pytest.approx(6.067e-3, abs=1e-6)
    # the source's printed expression is the same curve with the opposite sign
    t = np.linspace(0, e.t_climb * 0.99, 7)
    np.testing.assert_allclose(e.u_source_sign(t), -e.u(t), rtol=1e-12)


def test_edge_fig35_table():
    e = loads.EdgeGeometry(R, 0.127, 12.5)
    t = np.array([2, 4, 6, 8, 10, 12, 14]) * 1e-3
    np.testing.assert_allclose(e.u(t), [16.410, 11.583, 8.535, 6.266, 4.404, 2.772, 1.266],
                               atol=1.5e-3)


def test_edge_limits_and_source_error():
    assert float(loads.EdgeGeometry(R, 1e-9, 12.5).u(0.0)) < 2e-3
    assert float(loads.EdgeGeometry(R, R - 1e-9, 12.5).u(0.0)) > 1e4
    Y = np.linspace(0.01, 0.2, 20)
    assert np.all(np.diff(loads.edge_hub_speed(R, Y, 12.5, 0.006)) > 0)
    u = float(loads.edge_hub_speed(R, 0.127, 20 / 3.6, 0.006))
    assert float(loads.sudden_accel_source(20 / 3.6, u, 0.006)) == pytest.approx(-146, abs=1)
    # spec 7.1 edge table: u / textbook a / source a at 45 km/h, 127 mm
    u45 = float(loads.edge_hub_speed(R, 0.127, 12.5, 0.006))
    assert u45 / 0.006 == pytest.approx(1423, abs=1)
    assert (12.5 - u45) / 0.006 == pytest.approx(661, abs=1)


def test_chain_sudden_source_and_textbook():
    assert float(loads.sudden_accel_source(12.5, 8.45, 0.006)) == pytest.approx(675, rel=1e-12)
    a = float(loads.sudden_accel_textbook(loads.EdgeGeometry(R, 0.127, 12.5).u(0.006), 0.006))
    assert a == pytest.approx(1422.56, abs=0.01)
    assert 206 * a + 2060 == pytest.approx(295108, abs=2)


def test_shm():
    a = float(loads.shm_accel_textbook(0.1, 3.7, 12.5))
    assert a == pytest.approx(22.529, abs=5e-4)
    assert 206 * a + 2060 == pytest.approx(6701.0, abs=0.1)
    assert float(loads.shm_accel_textbook(0.1, 3.7, 25.0)) / a == pytest.approx(4.0)
    assert float(loads.shm_accel_textbook(0.1, 1e6, 12.5)) < 1e-9
    for rr in (0.2159, 0.30):
        assert float(loads.cam_accel(0.1, 12.5 / rr, 3.7 / (2 * rr))) == pytest.approx(a, rel=1e-12)
    alpha = float(loads.shm_alpha_source(0.1, 12.5 / 0.216, math.pi / 2, 1.0))
    assert alpha == pytest.approx(1339.57, rel=2e-5)
    a_src = float(loads.shm_accel_source(0.1, 12.5, 0.216, math.pi / 2, 1.0))
    assert a_src == pytest.approx(289.35, rel=1e-5)
    assert a_src == pytest.approx(4 * 0.1 * 12.5**2 / 0.216, rel=1e-12)
    assert 206 * a_src + 2060 == pytest.approx(61665.72, rel=2e-5)


def test_strut():
    phi, beta = loads.strut_angles(0.1, 0.3)
    assert math.degrees(phi) == pytest.approx(70.529, abs=1e-3)
    assert math.degrees(beta) == pytest.approx(19.4712, abs=5e-5)
    assert float(loads.strut_force_source(61665.72, math.radians(20))) == pytest.approx(180298.5,
                                                                                       abs=0.5)
    assert float(loads.strut_force(61665.72, beta)) == pytest.approx(65406, abs=1)
    assert float(loads.strut_force(6678.05, beta)) == pytest.approx(7083, abs=1)
    assert float(loads.strut_force(1000.0, 0.0)) == 1000.0
    assert all(loads.strut_force(1.0, b) >= 1.0 for b in np.radians(np.linspace(0, 80, 81)))


def test_euler():
    assert float(loads.euler_load(0.02, 1.0, 200e9, 1.0)) == pytest.approx(15503, abs=1)
    assert float(loads.euler_load(0.01, 2.0, 258e9, 0.1)) == pytest.approx(249990, abs=10)
    d = float(loads.euler_diameter(270450, 2.0, 258e9, 0.1))
    assert d == pytest.approx(10.1986e-3, abs=1e-7)
    assert float(loads.euler_diameter(270450, 2.046, 258e9, 0.1)) == pytest.approx(10.141e-3,
                                                                                   abs=1e-6)
    assert float(loads.euler_load(d, 2.0, 258e9, 0.1)) == pytest.approx(270450, rel=1e-12)
    assert loads.slenderness(0.1, 0.01) == pytest.approx(40)
    assert loads.transition_slenderness(258e9, 1e9) == pytest.approx(71.36, abs=0.01)
    assert loads.transition_slenderness(258e9, 5e8) == pytest.approx(100.9, abs=0.1)
    # corrected chain (spec 7.2)
    assert float(loads.euler_diameter(1.5 * 7083, 2.0, 258e9, 0.1)) == pytest.approx(4.54e-3,
                                                                                     abs=1e-5)
    assert loads.yield_diameter(1.5 * 7083, 300e6) == pytest.approx(6.72e-3, abs=1e-5)


def test_irc_hump():
    Rh = (3.7**2 / 4 + 0.1**2) / 0.2
    assert Rh == pytest.approx(17.16, abs=0.005)
    assert float(loads.circular_hump_accel(12.5, Rh, R)) == pytest.approx(8.99, abs=0.005)
    assert float(loads.circular_hump_accel(25 / 3.6, Rh, R)) == pytest.approx(2.78, abs=0.005)
    assert float(loads.shm_accel_textbook(0.1, 3.7, 25 / 3.6)) == pytest.approx(6.95, abs=0.005)
    assert loads.circular_hump_entry_slope(3.7, Rh) == pytest.approx(0.108, abs=5e-4)
    assert 12.5 * loads.circular_hump_entry_slope(3.7, Rh) == pytest.approx(1.36, abs=0.01)


# ----------------------------------------------------------------------------- springs


@pytest.mark.parametrize(("C", "K"), [(3, 1.5800), (4, 1.40375), (6, 1.2525), (8, 1.1840),
                                      (10, 1.1448), (12, 1.1194)])
def test_wahl(C, K):
    assert float(springs.wahl_factor(C)) == pytest.approx(K, abs=5e-5)


def test_wahl_validity():
    assert float(springs.shear_factor(4)) == 1.125
    assert float(springs.wahl_factor(0.937, strict=False)) == pytest.approx(-10.25, abs=0.01)
    with pytest.raises(ValueError, match="C <= 1"):
        springs.wahl_factor(0.937)
    with pytest.warns(springs.WahlValidityWarning):
        springs.wahl_factor(2.9, warn=True)
    assert springs.wahl_validity(0.937) == "invalid (C <= 1)"
    assert springs.wahl_validity(2.5) == "outside 4 <= C <= 12"
    assert springs.wahl_validity(6) == "valid"
    assert float(springs.wahl_factor(1.5565)) == pytest.approx(2.743, abs=5e-4)
    assert float(springs.shear_factor(1.5565)) == pytest.approx(1.3212, abs=1e-4)


def test_spring_rate():
    assert float(springs.spring_rate(79.3e9, 0.002, 0.02, 10)) == pytest.approx(1982.5, rel=1e-9)
    assert float(springs.mean_diameter_for_rate(79.3e9, 0.002, 10, 1982.5)) == pytest.approx(0.02)
    assert float(springs.spring_rate(82.7e9, 0.0127, 0.0762, 5)) == pytest.approx(121560, abs=10)


def test_shear_and_source_d2():
    assert float(springs.nominal_shear(1000, 0.05, 0.005)) == pytest.approx(1018.59e6, abs=0.01e6)
    assert float(springs.wahl_factor(10) * springs.nominal_shear(1000, 0.05, 0.005)) == \
        pytest.approx(1166.12e6, abs=0.05e6)
    assert springs.static_stress_source_d2(10, 180300, 0.0119, 0.0127) == pytest.approx(338746.9,
                                                                                        abs=0.1)
    tau = 10 * float(springs.nominal_shear(180300, 0.0119, 0.0127))
    assert tau == pytest.approx(26673e6, rel=1e-4)
    assert 793e6 / tau == pytest.approx(0.0297, abs=1e-4)
    # corrected chain: d = 12.7 mm, C = 6 under 7083 N
    assert float(springs.wahl_factor(6) * springs.nominal_shear(7083, 0.0762, 0.0127)) == \
        pytest.approx(840e6, rel=1e-3)


def test_fatigue():
    assert float(springs.fatigue_fos(200e6, 100e6, 500e6, 1000e6)) == pytest.approx(2.0)
    assert float(springs.fatigue_fos(200e6, 1e-6, 500e6, 1000e6)) == pytest.approx(5.0, rel=1e-6)
    tm, ta = springs.fatigue_stresses(2060, 180300, 2.9484 * 0.0127, 0.0127, 1.32, 2.743)
    assert tm == pytest.approx(5602.656e6, rel=1e-5)
    assert ta == pytest.approx(11379.45e6, rel=1e-5)
    assert float(springs.fatigue_fos(tm, ta, 79300e6, 1110200e6, halve=False)) == \
        pytest.approx(7.231, abs=1e-3)
    assert float(springs.fatigue_fos(tm, ta, 79300e6, 1110200e6, halve=True)) == \
        pytest.approx(3.549, abs=1e-3)
    c = 2.9484
    tm2, ta2 = springs.fatigue_stresses(2060, 180300, c * 0.0127, 0.0127,
                                        float(springs.shear_factor(c)),
                                        float(springs.wahl_factor(c)))
    assert tm2 == pytest.approx(4964.2e6, rel=1e-4)
    assert ta2 == pytest.approx(6610.8e6, rel=1e-4)
    assert float(springs.fatigue_fos(tm2, ta2, 79300e6, 1110200e6)) == pytest.approx(6.05, abs=0.01)


def test_diameter_rule():
    r = springs.diameter_rule(2060, 180300, 5, 1e12, 3.0, 82.7e9, 0.0127, 5)
    np.testing.assert_allclose(r.P, [2060, 46620, 91180, 135740, 180300])
    assert r.delta[-1] == pytest.approx(5.649351e-3, abs=1e-9)
    assert r.k_sec[-1] == pytest.approx(31915.17e3, abs=10)
    np.testing.assert_allclose(r.D * 1e3, [32.1469, 16.0729, 13.8469, 12.6751, 11.9002], rtol=3e-6)
    np.testing.assert_allclose(r.C, [2.531, 1.266, 1.090, 0.998, 0.937], atol=1e-3)
    assert float(springs.tangent_rate(180300, 1e12)) == pytest.approx(95746e3, rel=1e-4)


def test_design_search_is_consistent():
    spec = springs.SearchSpec(P_min=2148.6, P_max=7083.1, stroke=0.1, G=82.7e9, S_sy=650e6,
                              S_se=273e6, density=8280, free_length_max=0.3, clash=0.15,
                              rate_max_factor=2.0, static_factor=1.2, fatigue_factor=1.0)
    df = springs.design_search(spec, np.array([0.012, 0.016, 0.02, 0.025]),
                               np.arange(4, 12.5, 0.5), np.arange(3, 21, dtype=float))
    assert len(df) == 4 * 17 * 18
    ok = df[df["feasible"]]
    assert len(ok) > 0
    assert (ok["rate_ok"] & ok["static_ok"] & ok["fatigue_ok"] & ok["solid_length_ok"]).all()
    best = df[df["lightest_feasible"]].iloc[0]
    assert best["mass_kg"] == ok["mass_kg"].min()
    assert best["rate_N_m"] == pytest.approx(float(springs.spring_rate(
        82.7e9, best["wire_diameter_m"], best["mean_diameter_m"], best["active_turns"])))
    assert (df["spring_index"] >= 4).all()


# ----------------------------------------------------------------------------- damper


def test_damper_law_and_levels():
    assert pytest.approx(103555.157, abs=1e-3) == C_D
    assert damper.damping_coefficient(180300, 2.0, 1.0) == 90150
    F = damper.level_forces(180300, 10)
    V = damper.level_velocities(F, C_D, 0.8)
    np.testing.assert_allclose(C_D * V**0.8, F, rtol=1e-12)
    np.testing.assert_allclose(V, [2.0, 1.75321, 1.51319, 1.28057, 1.05613, 0.84090, 0.63622,
                                   0.44405, 0.26750, 0.11247], atol=1e-5)


def test_valve_generator_and_textbook():
    t = damper.valve_table(180300, C_D, 0.8, 10, 0.0008, 2.0, 0.00236, 2.0, math.pi * 0.01**2 / 4,
                           math.pi * 0.015**2, 870.0, 1.0)
    assert t.K_v == pytest.approx(9.5675e-12, rel=1e-4)
    np.testing.assert_allclose(t.D_generator * 1e3, [2.360, 2.284, 2.201, 2.111, 2.012, 1.900,
                                                     1.772, 1.620, 1.427, 1.149], atol=1.5e-3)
    assert t.K_v_mixed == pytest.approx(9.357e-12, rel=1e-3)
    assert t.D_mixed[0] * 1e3 == pytest.approx(2.347, abs=1e-3)
    assert t.D_textbook[0] * 1e3 == pytest.approx(1.533, abs=1e-3)
    assert t.D_textbook[-1] * 1e3 == pytest.approx(0.647, abs=1e-3)
    assert t.dp_textbook[0] == pytest.approx(255e6, rel=2e-3)
    assert t.jet_velocity[0] == pytest.approx(766, abs=1)
    Ap = math.pi * 0.015**2
    np.testing.assert_allclose(math.pi * t.D_textbook**2 / 4 * t.jet_velocity, Ap * t.V,
                               rtol=1e-12)
    assert damper.jet_velocity(1e6, 870) == pytest.approx(47.946, abs=5e-4)


def test_kinematics():
    assert damper.travel_time(437.621, 2.0, 0.1) == pytest.approx(0.0130031, abs=1e-7)
    assert damper.travel_time(431.621, 2.0, 0.1) == pytest.approx(0.013080, abs=1e-6)
    stop = damper.decelerating_stop(875.24, 2.0, 0.1)
    assert stop["discriminant"] < 0
    assert stop["stop_time_s"] == pytest.approx(2.2851e-3, abs=1e-7)
    assert stop["stop_distance_m"] == pytest.approx(2.2851e-3, abs=1e-7)


def test_cfd_force_and_fit():
    assert damper.cfd_force(4.34e7, 2.87e6, 0.015) == pytest.approx(28648.97, abs=0.01)
    assert damper.cfd_force(4.34e7, 2.87e6, 15.0) == pytest.approx(2.865e10, rel=1e-3)
    v = damper.cfd_force_rod_variants(4.34e7, 2.87e6, 0.015, 0.01)
    assert v["rod_on_low_side"] == pytest.approx(28874, abs=1)
    assert v["rod_on_high_side"] == pytest.approx(25240, abs=1)
    syn = damper.fit_loglog(V5, 1e5 * V5**0.8)
    assert syn.b == pytest.approx(0.8, abs=1e-12)
    assert pytest.approx(1e5, rel=1e-10) == syn.A
    assert pytest.approx(0.965669, abs=1e-6) == syn.A / C_D
    f = damper.fit_loglog(V5, F5)
    assert pytest.approx(79139.6, abs=0.1) == f.A
    assert f.b == pytest.approx(0.77718, abs=1e-5)
    assert f.r2_log == pytest.approx(0.776, abs=1e-3)
    assert pytest.approx(0.764227, abs=1e-6) == f.A / C_D
    assert pytest.approx(135503.13, abs=0.05) == C_D**2 / f.A
    assert pytest.approx(135543.40, abs=0.05) == C_D / 0.764
    assert damper.fit_fixed_ls(V5, F5, 0.8) / C_D == pytest.approx(0.8498, abs=1e-4)
    assert damper.fit_fixed_geomean(V5, F5, 0.8) / C_D == pytest.approx(0.7676, abs=1e-4)


def test_cf_leave_one_out_and_bootstrap():
    loo = damper.leave_one_out(V5, F5, C_D, 0.8)
    np.testing.assert_allclose(loo["C_f_free"], [0.656, 0.817, 0.735, 0.873, 0.652], atol=5e-4)
    np.testing.assert_allclose(loo["b_free"], [0.623, 0.835, 0.766, 0.724, 1.391], atol=5e-4)
    a = damper.bootstrap(V5, F5, C_D, 0.8, 500, seed=1)
    b = damper.bootstrap(V5, F5, C_D, 0.8, 500, seed=1)
    assert a.equals(b)
    ok = a[a["valid"]]
    assert 0.4 < ok["C_f_free"].median() < 1.0


# ----------------------------------------------------------------------------- units


def test_dimensions_flag_the_source_forms():
    assert checks.source_gradual_dimension() == (0, 2, -2)
    assert checks.source_gradual_dimension() != checks.ACC
    assert checks.source_static_stress_dimension() == (1, 0, -2)
    assert checks.source_static_stress_dimension() != checks.STRESS
    assert checks.damping_coefficient_dimension(0.8) == pytest.approx((1, 0.2, -1.2))


def test_units_with_pint():
    """A units library rejects the source's r h (pi omega/theta)^2 and K 8PD/(pi d^2)."""
    pint = pytest.importorskip("pint")
    u = pint.UnitRegistry()
    r, h, omega = 0.216 * u.m, 0.1 * u.m, 57.87 / u.s
    acc = r * h * (math.pi * omega / (math.pi / 2)) ** 2
    assert not acc.check("[acceleration]")
    assert (h / 2 * (2 * math.pi * 12.5 * u.m / u.s / (3.7 * u.m)) ** 2).check("[acceleration]")
    P, D, d = 180300 * u.N, 11.9 * u.mm, 12.7 * u.mm
    assert not (10 * 8 * P * D / (math.pi * d**2)).check("[pressure]")
    assert (10 * 8 * P * D / (math.pi * d**3)).to(u.MPa).magnitude == pytest.approx(26673, rel=1e-4)
    C_d = 180300 * u.N / (2 * u.m / u.s) ** 0.8
    assert C_d.to(u.N * u.s**0.8 / u.m**0.8).magnitude == pytest.approx(103555.157, abs=1e-3)
    with pytest.raises(pint.DimensionalityError):
        C_d.to(u.N * u.s / u.m)


# ----------------------------------------------------------------------------- quarter car


def _params(c=4068.0):
    return QuarterCarParams(m_s=191.5, m_u=15.0, k=1e12, m=3.0, c=c, n=0.8, k_t=2e5, c_t=100.0)


def test_quarter_car_equilibrium():
    p = _params()
    d0, _s0 = static_compressions(p)
    assert 1e12 * d0**3 == pytest.approx(191.5 * 9.81, rel=1e-12)
    assert d0 == pytest.approx(1.2335e-3, rel=1e-3)
    run = simulate(p, np.zeros(2001), np.zeros(2001), 1e-5, 20)
    assert run.peak_a_s < 1e-6
    assert not run.lift_off


def test_quarter_car_dt_halving_and_rigid_limit():
    def run(dt, c):
        n = math.ceil((0.02 + 3.7 / 6.0 + 0.2) / dt)
        t = np.arange(2 * n + 1) * dt / 2
        z, s = profile("raised_cosine", 6.0 * (t - 0.02), r=R, Y=0.127, L=3.7, h=0.1)
        return simulate(_params(c), z, 6.0 * s, dt, 50)

    a, b = run(1e-5, 4068.0), run(5e-6, 4068.0)
    assert a.peak_F_susp == pytest.approx(b.peak_F_susp, rel=1e-4)
    # slow crossing (bump acceleration 5.2 m/s^2 < g): no lift-off, peak near the chain m a + W
    chain = 206.5 * float(loads.shm_accel_textbook(0.1, 3.7, 6.0)) + 206.5 * 9.81
    assert not a.lift_off
    assert a.peak_F_tyre == pytest.approx(chain, rel=0.3)


def test_profiles():
    x = np.linspace(-0.1, 4.0, 4101)
    z, _s = profile("raised_cosine", x, r=R, Y=0.127, L=3.7, h=0.1)
    assert z.max() == pytest.approx(0.1, abs=1e-6)
    assert z[0] == 0 and z[-1] == 0
    zc, sc = profile("irc_circular", x, r=R, Y=0.127, L=3.7, h=0.1)
    assert zc.max() == pytest.approx(0.1, abs=1e-6)
    assert sc[x > 0][0] == pytest.approx(0.108, abs=1e-3)
    ze, _se = profile("square_edge", x, r=R, Y=0.127, L=3.7, h=0.1)
    assert ze[-1] == pytest.approx(0.127)
    _, s0 = profile("square_edge", np.array([1e-12]), r=R, Y=0.127, L=3.7, h=0.1)
    assert s0[0] == pytest.approx(0.196748 / 0.0889, rel=1e-5)  # u(0+)/v of the rigid wheel
    assert np.all(np.diff(ze) >= 0)


# ----------------------------------------------------------------------------- extensions

SPEC_71_GRADUAL = [  # spec 7.1: textbook force, N; rows 20, 30, 40, 45, 50, 60 km/h
    [2485, 2715, 2945, 3174, 3404], [3060, 3577, 4093, 4610, 5127], [3864, 4783, 5702, 6621, 7540],
    [4352, 5515, 6678, 7841, 9004], [4898, 6333, 7769, 9205, 10641],
    [6161, 8229, 10296, 12364, 14432]]
SPEC_71_EDGE = {  # (km/h, mm): (u, textbook a, source a)
    (20, 50): (3.09, 514, 412), (20, 127): (6.43, 1072, -146), (30, 80): (5.42, 904, 485),
    (45, 127): (8.54, 1423, 661), (60, 50): (2.99, 499, 2279), (60, 127): (8.35, 1392, 1385)}


@pytest.fixture(scope="module")
def inp(default_config):
    import copy

    from vibreport.studies.bump_loads_and_sizing import inputs

    return inputs.parse(copy.deepcopy(default_config["bump_loads_and_sizing"]))


def test_sensitivity_grid_matches_spec_71(inp):
    from vibreport.studies.bump_loads_and_sizing.extensions import bump_sensitivity

    df = bump_sensitivity(inp)
    g = df[df["method"] == "gradual_textbook"].pivot(index="speed_m_s", columns="bump_height_m",
                                                      values="force_N")
    np.testing.assert_allclose(g.to_numpy(), SPEC_71_GRADUAL, atol=1.0)
    src = df[df["method"] == "gradual_as_source"].set_index(["speed_m_s", "bump_height_m"])
    assert src.loc[(12.5, 0.10), "force_N"] == pytest.approx(61666, abs=1)
    assert src.loc[(60 / 3.6, 0.15), "force_N"] == pytest.approx(161011, abs=1)
    e = df[df["method"].str.startswith("edge")]
    for (kmh, mm), (u, a_tb, a_src) in SPEC_71_EDGE.items():
        sel = e[np.isclose(e["speed_m_s"], kmh / 3.6) & np.isclose(e["bump_height_m"], mm / 1e3)]
        tb = sel[sel["method"] == "edge_textbook"].iloc[0]
        so = sel[sel["method"] == "edge_as_source"].iloc[0]
        assert tb["hub_velocity_m_s"] == pytest.approx(u, abs=0.006)
        assert tb["acceleration_m_s2"] == pytest.approx(a_tb, abs=1)
        assert so["acceleration_m_s2"] == pytest.approx(a_src, abs=1)


def test_corrected_damper_and_material(inp):
    from vibreport.studies.bump_loads_and_sizing import chain, extensions

    cols = chain.build(inp)
    T, A = cols["corrected_chain"].v, cols["as_source"].v
    assert T["C_d"] == pytest.approx(4068.2, abs=0.1)
    assert T["dp_piston"] == pytest.approx(10.02e6, rel=1e-3)
    assert T["d_piston_limit"] == pytest.approx(30.03e-3, abs=1e-5)
    assert A["d_piston_limit"] == pytest.approx(151.5e-3, abs=1e-4)
    m = extensions.material_table(inp).set_index("property")
    assert m.loc["Inconel X-750 shear strength S_s", "slip_corrected"] == pytest.approx(793.0)
    assert m.loc["Inconel X-750 S_sy", "source"] == pytest.approx(1110200.0)
    hump = extensions.circular_hump_summary(inp)
    assert hump["ratio_source_to_textbook_dynamic"] == pytest.approx(12.84, abs=0.01)
    _, _, summary = extensions.cf_uncertainty(inp, A["C_d"])
    assert summary["valid_samples"] <= summary["samples"] == inp.cfd.bootstrap_samples
    assert summary["C_f_free"]["p2_5"] < 0.764227 < summary["C_f_free"]["p97_5"]


def test_progressive_series_turns_match_the_tangent_rate():
    P = np.linspace(2060, 180300, 5)
    D = springs.progressive_series_diameters(P, 1e12, 3.0, 82.7e9, 0.0127)
    a = 8 * D**3 / (82.7e9 * 0.0127**4)  # compliance per turn
    open_compliance = np.cumsum(a[::-1])[::-1]  # turns j..N open at level j
    np.testing.assert_allclose(open_compliance, 1 / springs.tangent_rate(P, 1e12), rtol=1e-12)
    np.testing.assert_allclose(D * 1e3, [36.455, 13.564, 10.102, 8.364, 14.109], atol=1e-3)
