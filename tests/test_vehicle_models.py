"""vehicle_models: the models against the spec's numbers (section 6), with stated tolerances.

Each test asserts the function behind one or more rows of checks.csv on the default
inputs; the spec's expected values are quoted with the tolerance its digits allow.
"""

from __future__ import annotations

import copy

import control
import numpy as np
import pytest
from scipy.signal import lsim

from vibreport.config import load_yaml
from vibreport.numerics import iso2631, iso8608
from vibreport.numerics.lti_modal import simulate as lti_simulate
from vibreport.numerics.step_exact import ExactStep
from vibreport.studies.vehicle_models import body, chains, checks, ride, rig, roller
from vibreport.studies.vehicle_models.inputs import PlantForm, parse


@pytest.fixture(scope="module")
def inp(repo):
    return parse(copy.deepcopy(load_yaml(repo / "config" / "config.yaml")["vehicle_models"]))


# --------------------------------------------------------------------------- M1


def test_m1_source_case_damp_and_step(inp):  # C-M1-1, C-M1-2, C-M1-4
    x = body.analyse_case("source", inp.m1.cases["source"], inp.m1)
    assert x.poles[0].real == pytest.approx(-0.32, rel=1e-9)
    assert abs(x.poles[0].imag) == pytest.approx(0.94742, abs=5e-6)
    assert x.wn == pytest.approx(1.0, rel=1e-12)
    assert x.zeta == pytest.approx(0.32, rel=1e-12)
    assert x.c_cr == pytest.approx(50_000.0, rel=1e-12)
    assert x.dc_gain == pytest.approx(1.0, abs=1e-12)
    assert x.step["Overshoot"] == pytest.approx(43.1, abs=0.05)
    assert x.step["PeakTime"] == pytest.approx(2.63, abs=0.005)
    assert x.step["RiseTime"] == pytest.approx(1.02, abs=0.005)
    assert x.step["SettlingTime"] == pytest.approx(10.6, abs=0.05)
    ex = checks.m1_step_exact(x.p)
    tp, yp = ex.first_peak(np.linspace(0, 30, 20001))
    assert 100 * (yp - 1) == pytest.approx(x.step["Overshoot"], abs=1e-3)
    assert tp == pytest.approx(x.step["PeakTime"], abs=1e-3)
    # larger than the zero-free second-order overshoot because of the zero at -k/c
    assert x.step["Overshoot"] > 100 * np.exp(-np.pi * 0.32 / np.sqrt(1 - 0.32**2)) + 8


def test_m1_plausible_case(inp):  # C-M1-1
    x = body.analyse_case("plausible_quarter", inp.m1.cases["plausible_quarter"], inp.m1)
    assert x.wn == pytest.approx(7.642, abs=5e-4)
    assert x.wn / (2 * np.pi) == pytest.approx(1.216, abs=5e-4)
    assert x.zeta == pytest.approx(0.327, abs=5e-4)


def test_m1_closed_forms():  # C-M1-3, C-M1-5
    r, T = body.transmissibility_peak(0.32)
    assert r == pytest.approx(0.9228, abs=5e-5)
    assert pytest.approx(1.907, abs=5e-4) == T
    assert 20 * np.log10(T) == pytest.approx(5.61, abs=5e-3)
    assert body.transmissibility(np.sqrt(2), [0.0, 0.1, 0.5, 1.0]) == pytest.approx(1.0)
    r, M = body.magnification_peak(0.32)
    assert (r, M) == pytest.approx((0.8917, 1.649), abs=5e-4)
    assert np.isnan(body.magnification_peak(0.71)[0])
    G = body.base_tf(body.Sdof(25e3, 25e3, 16e3))
    assert np.degrees(np.angle(control.evalfr(G, 1j))) == pytest.approx(-57.4, abs=0.05)


def test_m1_road_sine(inp):  # C-M1-6, printed 0.2909 and 14.545
    assert body.rate_constant(6.0) == pytest.approx(0.290888, abs=5e-7)
    p = inp.m1.cases["source"]
    df = body.road_sine(p, inp.road.sine)
    row = df[df.speed_km_h == 50].iloc[0]
    assert row.omega_b_rad_s == pytest.approx(14.5444, abs=5e-5)
    assert row.r == pytest.approx(14.544, abs=5e-4)
    assert row.transmissibility == pytest.approx(0.04442, abs=5e-6)
    assert row.body_amplitude_m == pytest.approx(0.444e-3, abs=5e-7)
    assert row.body_acceleration_m_s2 == pytest.approx(0.0940, abs=5e-5)
    assert df[df.speed_km_h == 0].transmissibility.iloc[0] == 1.0
    assert 1.0 / body.rate_constant(6.0) == pytest.approx(3.44, abs=5e-3)
    ode = body.ode_sine_amplitude(p, 0.01, row.omega_b_rad_s)
    assert ode == pytest.approx(row.body_amplitude_m, rel=5e-3)


# --------------------------------------------------------------------------- M2a


def test_m2a_closed_form_and_eigh(inp):  # C-M2a-1..3
    cf = chains.pitch_bounce_closed_form(inp.m2a)
    assert (cf.alpha, cf.beta, cf.gamma) == pytest.approx((62.00, 9.395, 63.134), abs=5e-4)
    md = chains.modes(chains.pitch_bounce(inp.m2a))
    assert md.omega == pytest.approx([7.4873, 8.3111], abs=5e-5)
    assert cf.omega == pytest.approx(md.omega, rel=1e-10)
    assert md.omega / (2 * np.pi) == pytest.approx([1.1916, 1.3228], abs=5e-5)
    assert cf.z_over_theta == pytest.approx([-1.581, 1.328], abs=5e-4)
    assert md.shapes[0] / md.shapes[1] == pytest.approx(cf.z_over_theta, rel=1e-8)
    assert cf.front_rear_ratio[0] > 1 > cf.front_rear_ratio[1]  # front-end, rear-end
    assert cf.single_end_Hz == pytest.approx((1.189, 1.319), abs=5e-4)
    assert cf.dynamic_index == pytest.approx(0.99, abs=5e-3)
    assert cf.source_formula_w2 == pytest.approx([-0.335, 125.5], abs=0.05)


def test_m2a_wheelbase_cancellation(inp):
    v = 50 / 3.6
    bounce, pitch = ride.wheelbase_cancellation(inp.m2a.wheelbase, v, 20.0)
    assert bounce[0] == pytest.approx(v / (2 * 2.915))
    X = chains.frf(chains.pitch_bounce(inp.m2a, road_damping=True, speed=v),
                   2 * np.pi * np.array([bounce[0], pitch[0]]))
    # symmetric wheel inputs cancel except through the geometry asymmetry: gains much smaller
    X0 = chains.frf(chains.pitch_bounce(inp.m2a, road_damping=True),
                    2 * np.pi * np.array([bounce[0], pitch[0]]))
    assert abs(X[0, 0]) < 0.2 * abs(X0[0, 0])


# --------------------------------------------------------------------------- M2b


def test_m2b_modes(inp):  # C-M2b-1, C-M2b-2, C-G-1
    ch = chains.quarter_car(inp.m2b)
    md, cf = chains.modes(ch), chains.quarter_car_closed_form(inp.m2b)
    assert md.omega == pytest.approx([7.6285, 59.4010], abs=6e-5)
    assert md.omega / (2 * np.pi) == pytest.approx([1.2141, 9.4540], abs=5e-5)
    assert cf.omega == pytest.approx(md.omega, rel=1e-10)
    assert np.sqrt(chains.char_poly_roots(ch)) == pytest.approx(md.omega, rel=1e-9)
    for w in md.omega:
        assert abs(chains.det_relative(ch, w)) < 1e-9
    assert cf.uncoupled == pytest.approx((8.367, 59.30), abs=5e-3)
    assert cf.ratio == pytest.approx([0.1687, -49.41], abs=5e-3)
    assert md.shapes[0] / md.shapes[1] == pytest.approx(cf.ratio, rel=1e-8)
    assert abs(md.phi_mass[:, 0] @ ch.M @ md.phi_mass[:, 1]) < 1e-12
    tf = np.sort(np.abs(np.roots(checks.quarter_car_delta(inp.m2b, damped=False))))[::2]
    assert tf == pytest.approx(md.omega, rel=1e-8)
    assert cf.ride_rate == pytest.approx(29_190, abs=5)


def test_m2b_damping_dc_and_source_method(inp):  # C-M2b-3..5
    ch = chains.quarter_car(inp.m2b)
    md, cf = chains.modes(ch), chains.quarter_car_closed_form(inp.m2b)
    assert md.zeta == pytest.approx([0.229, 0.371], abs=5e-4)
    assert md.damped_omega == pytest.approx([7.80, 58.07], abs=5e-3)
    assert cf.zeta_single == pytest.approx(0.299, abs=5e-4)
    assert np.abs(chains.frf(ch, 0.0)[0]) == pytest.approx([1.0, 1.0], abs=1e-12)
    assert cf.source_X1F1_0 == pytest.approx(5.682e-6, abs=5e-10)
    assert cf.source_X1F1_5j == pytest.approx(6.4493e-6, abs=5e-11)
    assert cf.matrix_X1F1_5j == pytest.approx(cf.source_X1F1_5j, rel=1e-9)
    assert cf.source_det == pytest.approx(-3.0976e10, rel=1e-12)


def test_m2b_road_sine(inp):  # C-M2b-6
    ch = chains.quarter_car(inp.m2b)
    pk, w = chains.peak_gain(ch, 1, 0.1, 1000.0)
    assert pk == pytest.approx(2.572, abs=5e-4)
    assert w == pytest.approx(7.49, abs=5e-3)
    assert w / body.rate_constant(6.0) == pytest.approx(25.8, abs=0.05)
    w50 = body.rate_constant(6.0) * 50
    o = chains.outputs(ch, w50)
    assert abs(chains.frf(ch, w50)[0, 1]) == pytest.approx(0.577, abs=5e-4)
    assert abs(o["body_acc"][0]) * 0.01 == pytest.approx(1.22, abs=5e-3)
    assert abs(o["travel"][0]) * 0.01 == pytest.approx(12.1e-3, abs=5e-5)
    assert abs(o["tyre_deflection"][0]) * 0.01 == pytest.approx(3.34e-3, abs=5e-6)


def test_m2b_time_domain_methods_agree(inp):  # C-G-2
    from vibreport.studies.vehicle_models.pipeline import sine_history

    ch = chains.quarter_car(inp.m2b)
    modal = sine_history(inp, ch, 50.0)
    ode = sine_history(inp, ch, 50.0, method="ode")
    num, den = checks.quarter_car_x2_tf(inp.m2b)
    _, y_ls, _ = lsim((num, den), ode["y"], ode["t"])
    scale = np.max(np.abs(ode["x"][1]))
    assert np.max(np.abs(y_ls - ode["x"][1])) / scale < 1e-4
    assert np.max(np.abs(modal["x"][1] - ode["x"][1])) / scale < 1e-4


def test_m2b_bump_and_lift_off(inp):  # C-M2b-7
    ch = chains.quarter_car(inp.m2b)
    res = {v: chains.bump_response(ch, inp.road.bump, v, inp.road.g) for v in (10, 30, 50)}
    assert res[10].peak_body_acc == pytest.approx(4.31, abs=5e-3)
    assert res[10].max_travel == pytest.approx(42.7e-3, abs=5e-5)
    assert res[10].min_tyre_force_dyn == pytest.approx(-2.10e3, abs=5)
    assert res[10].static_load == pytest.approx(5.49e3, abs=5)
    assert not res[10].lift_off
    # spec -5.56 kN: our sampled (1 ms) minimum is -5.554 kN, 0.1 % from it
    assert res[30].min_tyre_force_dyn == pytest.approx(-5.56e3, rel=2e-3)
    assert res[50].min_tyre_force_dyn == pytest.approx(-7.09e3, rel=1e-3)
    assert res[30].lift_off and res[50].lift_off
    ode = chains.bump_response(ch, inp.road.bump, 10, inp.road.g, method="ode")
    assert ode.peak_body_acc == pytest.approx(res[10].peak_body_acc, rel=2e-3)


# --------------------------------------------------------------------------- M2c, M3


def test_lift_off_is_a_margin_with_sensitivity(inp):
    """Issue 22: at 30 km/h the minimum contact force is -62 N (1.1 % of 5494 N) for 5.6 ms;
    50 N s/m of tyre damping gives +16 N; the last peak before lift-off is 7.19 m/s^2, the
    8.12 quoted comes after it (0.119 s against lift-off at 0.099 s)."""
    ch = chains.quarter_car(inp.m2b)
    b = chains.bump_response(ch, inp.road.bump, 30.0, inp.road.g)
    assert b.min_contact_force == pytest.approx(-62, abs=3)
    assert b.min_contact_force / b.static_load == pytest.approx(-0.011, abs=0.001)
    assert b.lift_off_duration == pytest.approx(5.6e-3, abs=0.3e-3)
    assert b.t_lift_off == pytest.approx(0.099, abs=1.5e-3)
    assert b.peak_acc_before_lift_off == pytest.approx(7.19, abs=0.02)
    assert b.peak_body_acc == pytest.approx(8.12, abs=0.02)
    assert b.t_peak_acc == pytest.approx(0.119, abs=1.5e-3)
    bs = chains.bump_response(chains.with_tyre_damping(ch, 50.0), inp.road.bump, 30.0,
                              inp.road.g)
    assert bs.min_contact_force == pytest.approx(16, abs=3) and not bs.lift_off
    t = np.linspace(0, 1, 1001)
    assert chains.negative_time(t, np.sin(2 * np.pi * t)) == pytest.approx(0.5, abs=1e-6)


def test_m2c(inp):  # C-M2c-1
    x = body.forced_example(inp.m2c)
    assert x.dyn_stiffness == pytest.approx(1.572536e7, rel=1e-7)
    assert x.r == pytest.approx(17.76, abs=5e-3)
    assert x.T_undamped == pytest.approx(3.1796e-3, abs=5e-8)
    assert x.T_undamped == pytest.approx(inp.m2c.k / x.dyn_stiffness, rel=1e-12)
    assert x.x == pytest.approx(1.5898e-4, abs=5e-9)
    assert x.f_T == pytest.approx(7.949, abs=5e-4)
    assert x.f_T == pytest.approx(inp.m2c.k * x.x, rel=1e-12)
    assert inp.m2c.k * 1.58e-9 != pytest.approx(7.946, rel=0.5)  # the printed pair fails


M3_F = {5700.0: [0.4964, 2.2553, 8.4604], 11500.0: [0.6874, 2.2668, 8.6351],
        2850.0: [0.3555, 2.2497, 8.3737]}
M3_PEAK = {5700.0: (6.99, 3.10), 11500.0: (10.63, 4.31), 2850.0: (4.76, 2.21)}


@pytest.mark.parametrize("k2", list(M3_F))
def test_m3_frequencies_and_peaks(inp, k2):  # C-M3-1, C-M3-3
    ch = chains.seat_car(inp.m3, k2)
    md = chains.modes(ch)
    assert md.omega / (2 * np.pi) == pytest.approx(M3_F[k2], abs=5e-5)
    assert np.sqrt(chains.char_poly_roots(ch)) == pytest.approx(md.omega, rel=1e-8)
    assert np.linalg.det(ch.K) == pytest.approx(inp.m3.k1 * k2 * inp.m3.k3, rel=1e-9)
    assert np.abs(chains.frf(ch, 0.0)[0]) == pytest.approx([1, 1, 1], abs=1e-12)
    pk, w = chains.peak_gain(ch, 2, 0.1, 1000.0)
    assert (pk, w) == pytest.approx(M3_PEAK[k2], abs=6e-3)


def test_m3_mode_shapes_and_damping(inp):  # C-M3-2, C-M3-3, C-M3-4
    ch = chains.seat_car(inp.m3, 5700.0)
    md = chains.modes(ch)
    assert md.shapes[:, 0] == pytest.approx([0.038, 0.942, 1.0], abs=5e-4)
    assert md.shapes[:, 1] == pytest.approx([-0.009, -0.205, 1.0], abs=5e-4)
    assert md.shapes[:, 2] == pytest.approx([1.0, -0.004, 0.0003], abs=5e-4)
    assert md.phi_mass.T @ ch.M @ md.phi_mass == pytest.approx(np.eye(3), abs=1e-12)
    assert md.zeta == pytest.approx([0.077, 0.237, 0.320], abs=5e-4)
    assert -(inp.m3.k1**2) == pytest.approx(-1.8225e10)
    assert -(inp.m3.k3**2) == pytest.approx(-2.25e8)
    assert np.sqrt(6.789e6) == pytest.approx(2605.6, abs=0.05)


# --------------------------------------------------------------------------- M4


def test_m4_source_loop(inp):  # C-M4-1, C-M4-2, C-M4-4
    _G, _C, L, T = rig.source_loop(inp.m4)
    assert np.asarray(T.den[0][0]) == pytest.approx([1, 60, 400, 300])
    assert checks.routh_stable_cubic(np.array([1.0, 60, 400, 300]))
    assert not checks.routh_stable_cubic(np.array([1.0, 60, 400, 30_000]))
    assert np.sort(T.poles().real) == pytest.approx([-52.488, -6.6527, -0.85913], abs=5e-4)
    assert np.sort(T.zeros().real) == pytest.approx([-6.0, -1.0], abs=1e-9)
    r, _p = rig.step_residues(T)
    assert r == pytest.approx([1.0, -0.1409, 0.1044, -0.9635], abs=5e-5)
    assert float(control.dcgain(T)) == pytest.approx(1.0, abs=1e-12)
    assert inp.m4.ki / (inp.m4.k / inp.m4.m) == pytest.approx(6.0)
    m = rig.margins(L, T)
    assert m.w_gc == pytest.approx(50.35, abs=5e-3)
    assert m.pm_deg == pytest.approx(93.5, abs=0.05)
    assert m.delay_margin == pytest.approx(0.0324, abs=5e-5)
    assert np.isinf(m.gm)
    # the spec's 47.2 rad/s is |T| = 1/sqrt(2); control.bandwidth uses -3 dB exactly
    wb = __import__("scipy.optimize", fromlist=["brentq"]).brentq(
        lambda w: abs(control.evalfr(T, 1j * w)) - 1 / np.sqrt(2), 1, 500)
    assert m.bandwidth == pytest.approx(wb, rel=5e-3)


def test_m4_step_metrics(inp):  # C-M4-3
    r = rig.closed_loop("source", 350, 300, 50, inp.m4)
    assert r.stable
    assert r.info["RiseTime"] == pytest.approx(0.061, abs=1e-3)
    assert r.info["SettlingTime"] == pytest.approx(2.272, abs=2e-3)
    assert r.info["Overshoot"] == pytest.approx(0.0, abs=1e-9)
    assert np.interp([1.0, 2.0, 5.0], r.t, r.y) == pytest.approx([0.9405, 0.9747, 0.9981],
                                                                  abs=5e-5)
    ex = ExactStep([50, 350, 300], [1, 60, 400, 300])
    grid = np.linspace(0, 20, 200001)
    assert ex.crossing(0.1, grid) == pytest.approx(0.0022, abs=1e-4)  # spec: 1 ms grid
    assert ex.crossing(0.9, grid) == pytest.approx(0.0631, abs=5e-5)
    tp, yp = ex.first_peak(grid)
    assert (tp, yp) == pytest.approx((0.102, 0.9193), abs=5e-4)
    assert ex.crossing(0.63, grid) == pytest.approx(0.021, abs=5e-4)
    d = ex.dy(grid)
    i = np.flatnonzero((d[:-1] < 0) & (d[1:] >= 0))[0]  # the dip after the first maximum
    assert (grid[i], ex.y(grid[i])) == pytest.approx((0.302, 0.9053), abs=1e-3)
    assert ex.crossing(0, grid, last=True, of_band=0.05) == pytest.approx(1.205, abs=5e-4)
    assert ex.crossing(0, grid, last=True, of_band=0.02) == pytest.approx(
        r.info["SettlingTime"], abs=2e-3)


def test_m4_no_ultimate_gain_and_alternatives(inp):  # C-M4-5, C-M4-6
    u0 = rig.ultimate(inp.m4, None)
    assert np.isinf(u0.Ku) and np.isnan(u0.Pu)
    for tau, Ku in ((0.02, 610), (0.01, 1105), (0.05, 325)):
        u = rig.ultimate(inp.m4, tau)
        assert u.Ku == pytest.approx(Ku, abs=0.5)
        assert u.Ku == pytest.approx(u.Ku_closed_form, rel=1e-8)
    u = rig.ultimate(inp.m4, 0.02)
    assert u.wu == pytest.approx(23.45, abs=5e-3)
    assert u.Pu == pytest.approx(0.2679, abs=5e-5)
    zn = rig.zn_ultimate_rules(u.Ku, u.Pu).iloc[2]
    assert (zn.Kp, zn.ki, zn.kd) == pytest.approx((366, 2732, 12.26), abs=0.5)
    row = rig.closed_loop("znu", zn.Kp, zn.ki, zn.kd, inp.m4, lag_tau=0.02)
    assert row.info["Overshoot"] == pytest.approx(49.9, abs=0.05)
    G = rig.plant(inp.m4, PlantForm.SOURCE_MASS_NORMALISED)
    rc = rig.reaction_curve(G)
    assert rc.t_inflection == pytest.approx(np.pi / 20, abs=2e-5)
    assert (rc.y_inflection, rc.slope) == pytest.approx((0.0071041, 0.064479), abs=1e-6)
    assert pytest.approx((0.046903, 0.31018, 0.02), abs=5e-6) == (rc.L, rc.T, rc.K)
    kp, ki, kd = rig.zn_reaction_pid(rc)
    assert (kp, ki, kd) == pytest.approx((396.8, 4230, 9.31), abs=0.5)
    r = rig.closed_loop("zn", kp, ki, kd, inp.m4)
    assert np.sort_complex(r.poles) == pytest.approx([-11.807, -3.749 - 18.553j,
                                                      -3.749 + 18.553j], abs=5e-3)
    assert r.info["Overshoot"] == pytest.approx(45.7, abs=0.05)
    assert r.info["PeakTime"] == pytest.approx(0.146, abs=1e-3)
    assert r.info["SettlingTime"] == pytest.approx(1.00, abs=5e-3)
    kp, ki, kd, Ti, Td = rig.cohen_coon_pid(rc)
    assert kp == pytest.approx(453.4, abs=0.05)
    assert (Ti, Td) == pytest.approx((0.1086, 0.0166), abs=5e-5)
    r = rig.closed_loop("cc", kp, ki, kd, inp.m4)
    assert r.info["Overshoot"] == pytest.approx(49.4, abs=0.05)
    assert r.info["SettlingTime"] == pytest.approx(0.95, abs=5e-3)


def test_m4_variants_and_force(inp):  # C-M4-7, C-M4-8, PID practice
    r = rig.closed_loop("phys", 350, 300, 50, inp.m4, form=PlantForm.PHYSICAL)
    assert np.sort_complex(r.poles) == pytest.approx([-5.201 - 5.059j, -5.201 + 5.059j,
                                                      -0.0518], abs=1e-3)
    assert np.interp(2.0, r.t, r.y) == pytest.approx(0.144, abs=5e-4)
    assert r.info["RiseTime"] == pytest.approx(42.4, abs=0.05)
    assert r.info["SettlingTime"] == pytest.approx(74.5, abs=0.05)
    d = rig.closed_loop("dom", 350, 300, 50, inp.m4,
                        structure="PI-D (derivative on measurement)")
    assert d.info["RiseTime"] == pytest.approx(0.33, abs=5e-3)
    assert d.info["SettlingTime"] == pytest.approx(0.60, abs=5e-3)
    assert d.info["Overshoot"] == pytest.approx(0.07, abs=5e-3)
    f = rig.ram_force(inp.m4)
    assert f.F0_plus_per_m == pytest.approx(588.5e3, rel=1e-6)
    assert f.F_2s_per_m == pytest.approx(5.38e3, abs=5)
    assert f.F_inf_per_m == pytest.approx(5.5e3, rel=1e-9)
    assert f.sine.force_per_stroke_N_m.to_numpy() == pytest.approx(
        [5.61e3, 7.01e3, 18.2e3, 108.7e3, 434.3e3], rel=2e-3)


def test_m4_tracking_is_the_real_defect(inp):
    """Issue 22: |T| = 0.886 / 0.901 / 0.908 at 0.5 / 1 / 2 Hz (the pole at -0.859 beside the
    zero at -1); derivative on the measurement cuts the bandwidth 47.2 -> 6.6 rad/s and |T| at
    2 and 5 Hz to 0.46 and 0.18; M_s = 1.42 with the 0.02 s lag."""
    _G, _C, L, T = rig.source_loop(inp.m4)
    mag, _ph = rig.tracking(T, [0.5, 1.0, 2.0, 5.0])
    assert mag == pytest.approx([0.886, 0.901, 0.908, 0.814], abs=1e-3)
    num, den = [50, 350, 300], [1, 60, 400, 300]  # second method: the polynomials
    s = 2j * np.pi * np.array([0.5, 1.0, 2.0])
    assert mag[:3] == pytest.approx(np.abs(np.polyval(num, s) / np.polyval(den, s)), rel=1e-12)
    d = rig.closed_loop("dom", 350, 300, 50, inp.m4,
                        structure="PI-D (derivative on measurement)")
    assert float(control.bandwidth(d.T)) == pytest.approx(6.6, abs=0.05)
    assert float(control.bandwidth(T)) == pytest.approx(47.1, abs=0.1)
    assert rig.tracking(d.T, [2.0, 5.0])[0] == pytest.approx([0.46, 0.18], abs=0.01)
    lagged = rig.closed_loop("lag", 350, 300, 50, inp.m4, lag_tau=0.02)
    assert rig.sensitivity_peak(lagged.L)[0] == pytest.approx(1.42, abs=0.005)
    pm = rig.margins(lagged.L, lagged.T).pm_deg
    assert pm == pytest.approx(56, abs=0.5)
    assert rig.sensitivity_peak(lagged.L)[0] >= 1 / (2 * np.sin(np.radians(pm) / 2)) - 1e-9
    # the zeros of T are -1 and -6 (Fig. 4.14's title), not -ki/kp
    assert np.sort(T.zeros().real) == pytest.approx([-6.0, -1.0], abs=1e-9)


def test_m4_pid_step_reports_the_local_maximum_and_Ku_units(inp):
    """Issue 22: pid_step gave the record lengths as peak times; Ku needs units."""
    r = rig.closed_loop("source", 350, 300, 50, inp.m4)
    t, y = rig.first_local_max(r.t, r.y)
    assert (t, y) == pytest.approx((0.102, 0.9193), abs=5e-4)
    row = rig.loop_table([r], inp.m4).iloc[0]
    assert row.first_local_max_time_s == pytest.approx(0.102, abs=5e-4)
    u = rig.ultimate(inp.m4, 0.02)
    assert u.Ku * inp.m4.m == pytest.approx(67.1e3, abs=50)  # 610 (N/kg)/m x 110 kg
    scan = rig.gain_scan(inp.m4, np.array([1.0, 4.0]))
    assert scan.tracking_error_max.iloc[1] < scan.tracking_error_max.iloc[0]
    assert scan.M_s_with_lag.iloc[1] > scan.M_s_with_lag.iloc[0]


def test_m4_unstable_gains_reported_not_crashing(inp):
    r = rig.closed_loop("bad", 350, 30_000, 50, inp.m4)
    assert not r.stable
    assert np.max(r.poles.real) > 0
    assert all(np.isnan(v) for v in r.info.values())
    assert np.isnan(r.steady_state)
    row = rig.loop_table([r]).iloc[0]
    assert np.isnan(row.rise_time_s) and "+" in row.poles


# --------------------------------------------------------------------------- M5


def test_m5_source_as_coded(inp):  # C-M5-1
    x = roller.source_as_coded(inp.m5)
    assert x.m_eq == pytest.approx(50.0000137, abs=1e-7)
    assert x.wn == pytest.approx(11.1964, abs=5e-5)
    assert x.zeta == pytest.approx(52.1059, abs=5e-5)
    assert x.poles == pytest.approx([-1166.69, -0.10745], abs=5e-3)
    assert x.dc_gain == pytest.approx(7.977e-3, abs=5e-7)
    assert x.info["RiseTime"] == pytest.approx(20.45, abs=0.01)
    assert x.info["SettlingTime"] == pytest.approx(36.4, abs=0.05)


def test_m5_corrected_and_sensitivity(inp):  # C-M5-2, C-M5-3
    x = roller.corrected(inp.m5, 0.2)
    assert x.m_eq == pytest.approx(60.0)
    assert (x.wn, x.c_cr, x.zeta) == pytest.approx((10.221, 1226.5, 23.78), abs=0.05)
    assert x.poles == pytest.approx([-485.95, -0.21497], abs=5e-3)
    assert x.poles.max() == pytest.approx(-x.k_e / x.b, rel=1e-3)
    assert x.dc_gain == pytest.approx(1.5954e-4, abs=5e-9)
    assert x.info["RiseTime"] == pytest.approx(10.22, abs=0.01)
    assert x.info["SettlingTime"] == pytest.approx(18.2, abs=0.05)
    assert 1 / (2 * x.zeta) == pytest.approx(0.0210, abs=5e-5)
    wn = {d: roller.corrected(inp.m5, d).wn for d in (0.1, 0.3)}
    assert (wn[0.1], wn[0.3]) == pytest.approx((8.345, 10.730), abs=5e-4)
    taus = [-1 / roller.corrected(inp.m5, d).poles.max() for d in (0.1, 0.2, 0.3)]
    assert taus == pytest.approx([4.65] * 3, abs=0.01)
    coded = roller.source_as_coded(inp.m5)
    assert -1 / coded.poles.max() == pytest.approx(9.31, abs=5e-3)


# --------------------------------------------------------------------------- ride


def test_wk_against_iso_table():
    f = np.array(list(checks.WK_TABLE))
    assert np.abs(iso2631.W_K.response(f)) == pytest.approx(list(checks.WK_TABLE.values()),
                                                            abs=5e-4)
    assert iso2631.comfort_band(0.2) == "not uncomfortable"
    assert iso2631.comfort_band(0.55) == "a little uncomfortable to fairly uncomfortable"
    assert iso2631.comfort_band(3.0) == "extremely uncomfortable"


def test_ride_indicative_values_and_quadrature(inp):  # spec section 7, issue 22 band
    rr = inp.road.random
    v = 50 / 3.6
    models = ride.ride_models(inp, v)
    gB, gC = (np.sqrt(iso8608.class_gd0(c)) for c in "BC")
    m2b = ride.rms_per_class(models["m2b"], v, rr)
    m3 = ride.rms_per_class(models["m3"], v, rr)
    # M2b body: the spec's 0.40 / 0.80 (its 0.5-80 Hz band holds both M2b modes)
    assert m2b[0] * gB == pytest.approx(0.39, abs=5e-3)
    assert m2b[0] * gC == pytest.approx(0.78, abs=5e-3)
    # M3 seat: 0.5 Hz cut the 0.496 Hz body mode (0.1117); over a band holding it 0.1333
    assert m3[0] * gC == pytest.approx(0.1333, abs=5e-4)
    assert m3[2] * gC == pytest.approx(0.0260, abs=2e-4)  # travel 26.0 mm, not 19.4
    ad = ride.rms_per_class(models["m2b"], v, rr, adaptive=True)
    assert ad == pytest.approx(m2b, rel=1e-7)


def test_ride_band_contains_every_mode_and_converges(inp):
    """Issue 22: the band holds every mode with margin; both limits are tested."""
    rr = inp.road.random
    v = 50 / 3.6
    for name, ch in ride.ride_models(inp, v).items():
        f = chains.modes(ch).omega / (2 * np.pi)
        cv = ride.convergence(ch, v, rr)
        assert cv.bd.f_lo <= f[0] / 2 and cv.bd.f_hi >= 2 * f[-1], name
        assert cv.bd.f_lo >= v * rr.spatial_band[0] - 1e-12  # ISO 8608 spatial range
        assert cv.bd.f_hi <= v * rr.spatial_band[1] + 1e-12
        assert cv.converged[0], name  # a_w converges for every model
    # M2b (c1 = 0) converges in every output; M3's tyre load (c1 on the road) need not
    assert ride.convergence(ride.ride_models(inp, v)["m2b"], v, rr).converged.all()


def test_ride_flags_quantities_that_do_not_converge(inp):
    """M2a's axle force and unweighted acceleration grow with the upper limit (dampers on the
    road, white road velocity): flagged with the reason, not reported as converged."""
    comfort, conv = ride.comfort_table(inp)
    row = conv[(conv.model == "m2a") & (conv.quantity == "tyre_force") & (conv.speed_km_h == 50)]
    assert not bool(row.converged.iloc[0])
    assert "damper or tyre acts on the road velocity" in row.reason.iloc[0]
    c = comfort[(comfort.model == "m2a") & (comfort.speed_km_h == 50)]
    assert "front-axle spring + damper force" in c.not_converged.iloc[0]


def test_tyre_envelopment_is_a_moving_average(inp):
    rr = inp.road.random
    v = 10.0
    L = rr.contact_length
    assert ride.road_shape(np.array([1e-6]), v, rr)[0] == pytest.approx(1.0, abs=1e-9)
    assert ride.road_shape(np.array([v / L]), v, rr)[0] == pytest.approx(0.0, abs=1e-12)
    n = 1.3
    assert ride.road_shape(np.array([v * n]), v, rr)[0] == pytest.approx(
        abs(np.sin(np.pi * n * L) / (np.pi * n * L)), rel=1e-12)


def test_m2a_columns_name_what_they_are(inp):
    """Issue 22: M2a has no unsprung mass; its numbers are not in the travel/tyre columns."""
    comfort, _ = ride.comfort_table(inp)
    m2a = comfort[comfort.model == "m2a"]
    assert m2a.travel_rms_m.isna().all() and m2a.tyre_load_rms_N.isna().all()
    assert m2a.axle_force_rms_N.notna().all() and m2a.axle_deflection_rms_m.notna().all()
    m2b = comfort[comfort.model == "m2b"]
    assert m2b.axle_force_rms_N.isna().all() and m2b.travel_rms_m.notna().all()
    assert ride.OUTPUT_NAMES["m2a"][3] == "front-axle spring + damper force"


def test_m2a_seat_point_multi_axis(inp):
    """Issue 22: a seat 0.8 m behind, 0.5 m above the CG, class C, 50 km/h, 0.1-80 Hz, point
    contact: W_k z = 0.765, W_d x = 0.16, a_v = 0.78."""
    from dataclasses import replace

    rr = replace(inp.road.random, f_min_Hz=0.1, f_max_Hz=80.0, contact_length=0.0,
                 spatial_band=(1e-4, 100.0))
    v = 50 / 3.6
    ch = ride.ride_models(inp, v)["m2a"]
    s = ride.rms_per_class(ch, v, rr, frf=lambda f: ride.seat_point_frf(ch, f, v, rr, 0.8, 0.5))
    s = s * np.sqrt(iso8608.class_gd0("C"))
    assert s[0] == pytest.approx(0.765, abs=2e-3)
    assert s[1] == pytest.approx(0.160, abs=2e-3)
    assert np.hypot(*s) == pytest.approx(0.78, abs=5e-3)
    assert abs(iso2631.W_D.response(1.0)) == pytest.approx(1.011, abs=1e-3)  # ISO Table 3
    assert abs(iso2631.W_D.response(2.0)) == pytest.approx(0.890, abs=1e-3)


def test_payload_sweep_with_a_band_holding_the_body_mode(inp):
    """Issue 22: M3 a_w drops 33 % (not 56 %), its travel rises 23.7 -> 30.0 mm; M2b travel
    8.0 -> 10.3 mm."""
    df = ride.payload_table(inp)
    m3 = df[(df.model == "m3") & (df.parameter == "sprung_mass_kg")].sort_values("value")
    assert m3.a_w_m_s2.iloc[-1] / m3.a_w_m_s2.iloc[0] - 1 == pytest.approx(-0.33, abs=0.01)
    assert 1e3 * m3.travel_rms_m.iloc[0] == pytest.approx(23.7, abs=0.1)
    assert 1e3 * m3.travel_rms_m.iloc[-1] == pytest.approx(30.0, abs=0.1)
    m2b = df[(df.model == "m2b")].sort_values("value")
    assert 1e3 * m2b.travel_rms_m.iloc[0] == pytest.approx(8.0, abs=0.1)
    assert 1e3 * m2b.travel_rms_m.iloc[-1] == pytest.approx(10.3, abs=0.1)
    assert (m3.band_lo_Hz < m3.f1_Hz / 2).all()
    assert m2b.suspension_sag_m.iloc[-1] == pytest.approx(200 * 9.81 / 35000, rel=1e-12)


def test_realisation_matches_psd(inp):
    for r in ride.realisations(inp):
        assert r.time == pytest.approx(r.grid, rel=0.01)
        assert r.grid == pytest.approx(r.psd, rel=1e-3)


def test_iso2631_ratio_tests(inp):
    """MTVV/a_w and VDV/(a_w T^1/4) of the realisations (ISO 2631-1 6.3.1)."""
    T = inp.road.random.realisation_duration
    df = ride.ratio_table(ride.realisations(inp), T)
    for r in df.itertuples():
        assert r.mtvv_ratio >= 1.0 - 1e-9  # a running r.m.s. max >= the overall r.m.s.
        assert r.rms_adequate == (r.mtvv_ratio <= 1.5 and r.vdv_ratio <= 1.75)
    a = np.sin(np.linspace(0, 200 * np.pi, 100001))
    assert ride.running_rms_max(a, 1e-3) == pytest.approx(np.sqrt(0.5), rel=1e-3)


def test_lti_modal_matches_lsim():
    A = np.array([[0.0, 1.0], [-50.0, -10.0]])
    B = np.array([[0.0], [1.0]])
    C = np.array([[1.0, 0.0]])
    D = np.zeros((1, 1))
    t = np.arange(0, 3, 1e-3)
    u = np.sin(7 * t) + 0.3
    y = lti_simulate(A, B, C, D, u[None], 1e-3)[0]
    _, y2, _ = lsim((A, B, C, D), u, t)
    assert np.max(np.abs(y - y2)) < 1e-12


def test_realisation_of_an_undamped_quarter_car_still_runs(inp):
    """c1 = c2 = 0: no periodic steady state; the two-period fallback gives finite values
    (the time-domain check then fails, as before the periodic method)."""
    from dataclasses import replace

    und = replace(inp, m2b=replace(inp.m2b, c1=0.0, c2=0.0))
    reals = {r.model: r for r in ride.realisations(und)}
    assert np.all(np.isfinite(reals["m2b"].time))
    assert not reals["m2b"].periodic  # the time-domain check is then not applied
    assert reals["m3"].time == pytest.approx(reals["m3"].psd, rel=0.01)  # others unchanged


def test_overdamped_m1_case_keeps_the_definitions(inp):
    """A random draw (c x 8) made damp() report the real poles' magnitudes as w_n."""
    from vibreport.studies.vehicle_models.inputs import Sdof

    p = Sdof(m=500.0, k=29200.0, c=19735.0)
    x = body.analyse_case("heavy", p, inp.m1)
    assert x.wn == pytest.approx(np.sqrt(p.k / p.m), rel=1e-12)
    assert x.zeta == pytest.approx(p.c / (2 * np.sqrt(p.k * p.m)), rel=1e-12)
    assert np.prod(x.poles).real == pytest.approx(p.k / p.m, rel=1e-9)
