"""Independent checks (spec section 6): closed forms, known cases, limits, second methods.

Checks on textbook examples use the examples' own inputs (fixed here), so that they hold for
any config; checks of the configured chain compare with closed forms of the same inputs.
Every check is also asserted by a unit test of the underlying function.
"""

from __future__ import annotations

import math

import numpy as np

from vibreport.numerics.quarter_car import QuarterCarParams, simulate, static_compressions

from . import damper as dmp
from . import design, loads, springs
from .inputs import Inputs

#: dimensions as exponents of (M, L, T)
ACC, FORCE, STRESS, LENGTH = (0, 1, -2), (1, 1, -2), (1, -1, -2), (0, 1, 0)
RATE, DIMLESS = (0, 0, -1), (0, 0, 0)


def dim_mul(*dims) -> tuple:
    return tuple(sum(d[i] for d in dims) for i in range(3))


def dim_pow(d, p: float) -> tuple:
    return tuple(p * x for x in d)


def source_gradual_dimension() -> tuple:
    """Dimension of the source's r h (pi omega/theta)^2: L * L * T^-2."""
    return dim_mul(LENGTH, LENGTH, dim_pow(RATE, 2))


def source_static_stress_dimension() -> tuple:
    """Dimension of K 8 P D/(pi d^2): force * length / length^2 = force/length."""
    return dim_mul(FORCE, LENGTH, dim_pow(LENGTH, -2))


def damping_coefficient_dimension(n: float) -> tuple:
    """Dimension of C_d = F/V^n."""
    return dim_mul(FORCE, dim_pow(dim_mul(LENGTH, RATE), -n))


def _default_vehicle(inp: Inputs) -> bool:
    """The grid checks hold for the source's vehicle and bump (the spec's table)."""
    v, g = inp.vehicle, inp.gradual
    return (v.m_vehicle, v.m_rider, v.m_pillion, v.g, g.L) == (113.0, 100.0, 100.0, 9.81, 3.7)


def run_checks(out, inp: Inputs, chain_cols, valve, designs, sens, lay, des) -> None:
    c = out.check
    # 1 units
    c("units.source_gradual", "the source's r h (pi omega/theta)^2 is not an acceleration "
      "(dimension L^2 T^-2); 1 = mismatch detected", 1.0,
      float(source_gradual_dimension() != ACC), 0)
    c("units.textbook_gradual", "the textbook (h/2)(2 pi v/L)^2 is an acceleration; 1 = "
      "dimensions agree", 1.0,
      float(dim_mul(LENGTH, dim_pow(dim_mul(LENGTH, RATE), 2), dim_pow(LENGTH, -2)) == ACC), 0)
    c("units.source_static_stress", "the source's K 8PD/(pi d^2) is not a stress (force/length); "
      "1 = mismatch detected", 1.0, float(source_static_stress_dimension() != STRESS), 0)
    c("units.C_d_length_exponent", "C_d = F/V^n has the unit N s^n m^-n: exponent of m in "
      "kg m^(1-n) s^(n-2) equals 1 - n", 1 - inp.damper.n,
      damping_coefficient_dimension(inp.damper.n)[1], 1e-12)
    # 2 static load
    veh = inp.vehicle
    W = (veh.share_vr * (veh.m_vehicle + veh.m_rider) + veh.share_p * veh.m_pillion) * veh.g
    c("static.W", "W_rear = (f_v (m_v + m_r) + f_p m_p) g (default 2025.765 N)", W,
      chain_cols["textbook"].v["W"], 1e-9, rel=True)
    c("static.W_example", "(0.5 (113 + 100) + 100) 9.81 = 2025.765 N", 2025.765,
      loads.rear_mass(113, 100, 100, 0.5, 1.0) * 9.81, 1e-9, rel=True)
    # 3 arc path (spec geometry)
    e = loads.EdgeGeometry(0.2159, 0.127, 12.5)
    c("arc.pythagoras", "x0^2 + y0^2 = r^2", e.r**2, e.x0**2 + e.y0**2, 1e-15)
    c("arc.u0", "u(0+) = v x0/y0 = 27.664 m/s", 27.664, float(e.u(0.0)), 5e-4)
    c("arc.u_end", "u(T_climb) = 0", 0.0, float(e.u(e.t_climb)), 1e-9)
    c("arc.z_end", "z(T_climb) = Y", 0.127, float(e.rise(e.t_climb)), 1e-12)
    h = 1e-7
    fd = float((e.u(0.006 + h) - e.u(0.006 - h)) / (2 * h))
    c("arc.fd_accel", "central difference of u at t_c = -v^2 r^2/y^3 = -1284.94 m/s^2", -1284.94,
      fd, 1e-6 * 1284.94 + 0.005)
    c("arc.fd_vs_closed", "central difference of u at t_c equals the closed form (rel. 1e-6)",
      float(e.du_dt(0.006)), fd, 1e-6, rel=True)
    c("arc.flat_limit", "Y -> 0 gives u(0+) -> 0 (Y = 1e-9 m)", 0.0,
      float(loads.EdgeGeometry(0.2159, 1e-9, 12.5).u(0.0)), 2e-3)
    c("arc.wall_limit", "Y -> r gives u(0+) -> infinity (u(0+) > 1e4 m/s at Y = r - 1e-9 m)",
      1.0, float(loads.EdgeGeometry(0.2159, 0.2159 - 1e-9, 12.5).u(0.0) > 1e4), 0)
    u20 = float(loads.edge_hub_speed(0.2159, 0.127, 20 / 3.6, 0.006))
    c("arc.source_negative", "the source's (v - u)/t_c at 20 km/h over 127 mm is negative "
      "(-146 m/s^2): a non-physical load", -146.0,
      float(loads.sudden_accel_source(20 / 3.6, u20, 0.006)), 1.0)
    c("arc.u_rises_with_Y", "u(t_c) rises with Y at fixed v and t_c (1 = monotonic)", 1.0,
      float(np.all(np.diff(loads.edge_hub_speed(0.2159, np.linspace(0.01, 0.2, 20), 12.5,
                                                0.006)) > 0)), 0)
    # 4 SHM bump
    c("shm.value", "(h/2)(2 pi v/L)^2 = 22.529 m/s^2 at 12.5 m/s", 22.529,
      float(loads.shm_accel_textbook(0.1, 3.7, 12.5)), 5e-4)
    c("shm.double_v", "doubling v multiplies the acceleration by 4", 4.0,
      float(loads.shm_accel_textbook(0.1, 3.7, 25.0) / loads.shm_accel_textbook(0.1, 3.7, 12.5)),
      1e-12)
    c("shm.long_bump", "the acceleration tends to 0 as L -> infinity (L = 1e6 m)", 0.0,
      float(loads.shm_accel_textbook(0.1, 1e6, 12.5)), 1e-9)
    for rr in (0.2159, 0.30):
        c(f"shm.cam_r{rr:g}", f"cam form with theta = L/(2r), r = {rr:g} m, equals the textbook "
          "22.529 m/s^2", float(loads.shm_accel_textbook(0.1, 3.7, 12.5)),
          float(loads.cam_accel(0.1, 12.5 / rr, 3.7 / (2 * rr))), 1e-12, rel=True)
    c("shm.source_form", "the source's form equals 4 h v^2/r (independent of L)",
      4 * 0.1 * 12.5**2 / 0.216, float(loads.shm_accel_source(0.1, 12.5, 0.216, math.pi / 2, 1.0)),
      1e-9, rel=True)
    # 5 strut
    c("strut.beta", "beta = arcsin(1/3) = 19.4712 deg", 19.4712,
      math.degrees(loads.strut_angles(0.1, 0.3)[1]), 5e-5)
    c("strut.vertical", "F_s = F_v for a vertical strut (beta = 0)", 1000.0,
      float(loads.strut_force(1000.0, 0.0)), 1e-12)
    c("strut.ge", "F_s >= F_v for every beta in [0, 80 deg] (1 = holds)", 1.0, float(all(
        loads.strut_force(1.0, b) >= 1.0 for b in np.radians(np.linspace(0, 80, 81)))), 0)
    # 6 Euler
    c("euler.steel_rod", "pinned-pinned steel rod d = 20 mm, L = 1 m, E = 200 GPa: 15.503 kN",
      15503.0, float(loads.euler_load(0.02, 1.0, 200e9, 1.0)), 1.0)
    c("euler.source_rod", "source rod (C = 2, E = 258 GPa, l_e = 100 mm, d = 10 mm): 249.99 kN",
      249990.0, float(loads.euler_load(0.01, 2.0, 258e9, 0.1)), 10.0)
    d_inv = float(loads.euler_diameter(270450.0, 2.0, 258e9, 0.1))
    c("euler.inverse", "d(270.45 kN) = 10.1986 mm", 10.1986e-3, d_inv, 1e-7)
    c("euler.round_trip", "P(d(P)) = P", 270450.0, float(loads.euler_load(d_inv, 2.0, 258e9, 0.1)),
      1e-9, rel=True)
    ch = chain_cols["textbook"].v
    c("euler.slenderness", "slenderness l_e/(d/4) of the adopted rod (default 40)",
      inp.rod.l_e / (inp.rod.d_adopted / 4), ch["slenderness"], 1e-12, rel=True)
    c("euler.below_transition", "slenderness below the Euler-Johnson transition for the assumed "
      "CoCr yield (1 = warning raised: Euler does not govern)", 1.0,
      float(ch["slenderness"] < ch["lambda_c_low"]), 0)
    # 7 Wahl
    for C, K in ((3, 1.5800), (4, 1.40375), (6, 1.2525), (8, 1.1840), (10, 1.1448),
                 (12, 1.1194)):
        c(f"wahl.K_W{C}", f"K_W({C}) = {K}", K, float(springs.wahl_factor(C)), 5e-5)
    c("wahl.Ks4", "K_s(4) = 1.125", 1.125, float(springs.shear_factor(4)), 1e-12)
    c("wahl.invalid", "K_W(0.937) = -10.25 (formula outside its validity C > 1)", -10.25,
      float(springs.wahl_factor(0.937, strict=False)), 0.01)
    try:
        springs.wahl_factor(0.937)
        raised = 0.0
    except ValueError:
        raised = 1.0
    c("wahl.raises", "C <= 1 raises in strict mode (1 = raised)", 1.0, raised, 0)
    # 8 spring rate
    c("rate.example1", "G = 79.3 GPa, d = 2 mm, D = 20 mm, N = 10: k = 1.9825 N/mm", 1982.5,
      float(springs.spring_rate(79.3e9, 0.002, 0.02, 10)), 1e-9, rel=True)
    c("rate.inverse", "D(k = 1.9825 N/mm) = 20 mm", 0.02,
      float(springs.mean_diameter_for_rate(79.3e9, 0.002, 10, 1982.5)), 1e-12)
    c("rate.example2", "d = 12.7 mm, C = 6, N = 5, G = 82.7 GPa: k = 121.56 N/mm", 121560.0,
      float(springs.spring_rate(82.7e9, 0.0127, 0.0762, 5)), 10.0)
    # 9 shear stress
    c("shear.nominal", "8FD/(pi d^3) = 1018.59 MPa (F = 1000 N, D = 50 mm, d = 5 mm)", 1018.59e6,
      float(springs.nominal_shear(1000, 0.05, 0.005)), 0.01e6)
    c("shear.wahl", "with K_W(10): 1166.12 MPa", 1166.12e6,
      float(springs.wahl_factor(10) * springs.nominal_shear(1000, 0.05, 0.005)), 0.05e6)
    # 10 fatigue line
    c("fatigue.example", "S_se 500, S_sy 1000, tau_m 200, tau_a 100 MPa: f_s = 2.000", 2.0,
      float(springs.fatigue_fos(200e6, 100e6, 500e6, 1000e6)), 1e-12)
    c("fatigue.static_limit", "tau_a -> 0: f_s -> S_sy/tau_m", 5.0,
      float(springs.fatigue_fos(200e6, 1e-6, 500e6, 1000e6)), 1e-6)
    # 11 diameter rule
    r = springs.diameter_rule(2060, 180300, 5, 1e12, 3.0, 82.7e9, 0.0127, 5)
    c("rule.delta", "delta(180 300 N) = 5.649351 mm", 5.649351e-3, r.delta[-1], 1e-9)
    c("rule.k_sec", "k_sec(180 300 N) = 31 915.17 N/mm", 31915.17e3, r.k_sec[-1], 10.0)
    c("rule.D5", "D(180 300 N) = 11.900204 mm", 11.900204e-3, r.D[-1], 1e-9)
    c("rule.D1", "D(2060 N) = 32.146858 mm", 32.146858e-3, r.D[0], 1e-9)
    # 12 damper law
    dp = inp.damper
    C_d = chain_cols["as_source"].v["C_d"]
    c("damper.law", "C_d V_max^n = F_max exactly", chain_cols["as_source"].v["P_max"],
      C_d * dp.V_max**dp.n, 1e-9, rel=True)
    c("damper.levels", "V_i of the valve table return F_i = F_max (1 - i/levels) (max rel.)",
      0.0, float(np.max(np.abs(C_d * valve.V**dp.n / valve.F - 1))), 1e-12)
    c("damper.n1", "with n = 1, C_d = 90 150 N s/m", 90150.0,
      dmp.damping_coefficient(180300, 2.0, 1.0), 1e-9)
    # 13 orifice
    c("orifice.jet", "dp = 1 MPa, rho = 870: v_j = 47.946 m/s", 47.946,
      dmp.jet_velocity(1e6, 870.0), 5e-4)
    D_t, _, vj = dmp.textbook_valve(valve.V, C_d, dp.n, dp.A_piston, dp.rho, dp.Cq)
    Q = dp.A_piston * valve.V
    c("orifice.continuity", "A_v v_j C_q = A_p V (max rel. deviation)", 0.0,
      float(np.max(np.abs(dp.Cq * math.pi * D_t**2 / 4 * vj / Q - 1))), 1e-12)
    # 14 kinematics
    c("kin.root", "437.621 t^2 + 2 t - 0.1 = 0: t = 0.0130031 s", 0.0130031,
      dmp.travel_time(437.621, 2.0, 0.1), 1e-7)
    stop = dmp.decelerating_stop(875.24, 2.0, 0.1)
    c("kin.no_root", "decelerating form: negative discriminant (1 = negative)", 1.0,
      float(stop["discriminant"] < 0), 0)
    c("kin.stop_time", "stop time u/a_p = 2.2851 ms", 2.2851e-3, stop["stop_time_s"], 1e-7)
    c("kin.stop_distance", "stop distance u^2/(2 a_p) = 2.2851 mm", 2.2851e-3,
      stop["stop_distance_m"], 1e-7)
    # 15 fit
    V5 = np.array([1.85, 1.6, 1.0, 0.65, 0.2])
    syn = dmp.fit_loglog(V5, 1e5 * V5**0.8)
    c("fit.synthetic_b", "synthetic F = 1e5 V^0.8: b = 0.8", 0.8, syn.b, 1e-12)
    c("fit.synthetic_A", "synthetic: A = 1e5", 1e5, syn.A, 1e-6)
    c("fit.synthetic_Cf", "synthetic: C_f = 1e5/C_d = 0.965669", 0.965669,
      syn.A / dmp.damping_coefficient(180300, 2.0, 0.8), 1e-6)
    F5 = np.array([183903.3, 94711.62, 91396.78, 32403.4, 28648.96])
    real = dmp.fit_loglog(V5, F5)
    c("fit.real_A", "CFD data: A = 79 139.6 N", 79139.6, real.A, 0.1)
    c("fit.real_b", "CFD data: b = 0.77718", 0.77718, real.b, 1e-5)
    c("fit.real_Cf", "CFD data: C_f = 0.764227", 0.764227,
      real.A / dmp.damping_coefficient(180300, 2.0, 0.8), 1e-6)
    c("fit.C_d_req", "C_d,req = C_d/C_f = 135 503.13", 135503.13,
      dmp.damping_coefficient(180300, 2.0, 0.8) ** 2 / real.A, 0.05)
    loo = dmp.leave_one_out(V5, F5, dmp.damping_coefficient(180300, 2.0, 0.8), 0.8)
    c("fit.loo_0p2", "leave out V = 0.2 m/s: C_f = 0.652 (spec 7.6)", 0.652,
      float(loo["C_f_free"].iloc[4]), 5e-4)
    c("fit.loo_b_0p2", "leave out V = 0.2 m/s: b = 1.391", 1.391, float(loo["b_free"].iloc[4]),
      5e-4)
    # 16 CFD force
    F_c = dmp.cfd_force(4.34e7, 2.87e6, 0.015)
    c("cfd.force", "4.053e7 Pa x pi x (0.015 m)^2 = 28 648.97 N", 28648.97, F_c, 0.01)
    c("cfd.mm_slip", "the printed '15^2' (mm) gives 1e6 times the force: flagged", 1e6,
      dmp.cfd_force(4.34e7, 2.87e6, 15.0) / F_c, 1e-6, rel=True)
    # 7.1 / 7.3 spot values
    for method, v, hh, F in (("gradual_textbook", 12.5, 0.10, 6678.05),
                             ("gradual_as_source", 12.5, 0.10, 61666.48),
                             ("gradual_textbook", 60 / 3.6, 0.15, 14432.0)):
        cell = sens[(sens["method"] == method) & np.isclose(sens["speed_m_s"], v)
                    & np.isclose(sens["bump_height_m"], hh)]
        if len(cell) == 1 and _default_vehicle(inp):
            c(f"sens.{method}_{3.6 * v:.0f}kmh_{1e3 * hh:.0f}mm", f"sensitivity grid, {method} at "
              f"{3.6 * v:.0f} km/h and h = {hh:g} m equals spec 7.1 ({F:g} N)", F,
              float(cell["force_N"].iloc[0]), 1.0)
    c("sens.source_60_015", "source formula at 60 km/h, h = 0.15 m: 161 011 N", 161011.0,
      206 * float(loads.shm_accel_source(0.15, 60 / 3.6, 0.216, math.pi / 2, 1.0)) + 2060, 1.0)
    R = (3.7**2 / 4 + 0.1**2) / 0.2
    c("irc.radius", "circular hump of chord 3.7 m and rise 0.10 m: R = 17.16 m", 17.16, R, 0.005)
    c("irc.a45", "v^2/(R + r) at 45 km/h = 8.99 m/s^2", 8.99,
      float(loads.circular_hump_accel(12.5, R, 0.2159)), 0.005)
    c("irc.a25", "at 25 km/h: 2.78 m/s^2 (circular)", 2.78,
      float(loads.circular_hump_accel(25 / 3.6, R, 0.2159)), 0.005)
    c("irc.cos25", "at 25 km/h: 6.95 m/s^2 (raised cosine)", 6.95,
      float(loads.shm_accel_textbook(0.1, 3.7, 25 / 3.6)), 0.005)
    c("irc.entry_step", "entry slope 0.108: vertical-velocity step 1.36 m/s at 45 km/h", 1.36,
      12.5 * loads.circular_hump_entry_slope(3.7, R), 0.01)
    c("irc.crest_sign", "crest load of the circular hump W - m v^2/(R + r) < W (the "
      "centripetal acceleration of a convex arc points down; 1 = holds)", 1.0,
      float(quarter_car_chain_irc(inp) < chain_cols["corrected_chain"].v["W"]), 0)
    # quarter car: equilibrium and time-step halving
    qc, sp = inp.quarter_car, inp.spring
    m_rear = chain_cols["corrected_chain"].v["m"]
    p = QuarterCarParams(m_s=m_rear - qc.m_u, m_u=qc.m_u, k=sp.k3, m=sp.m_exp,
                         c=chain_cols["corrected_chain"].v["C_d"], n=dp.n, k_t=qc.k_t,
                         c_t=qc.c_t, g=veh.g)
    flat = simulate(p, np.zeros(2001), np.zeros(2001), 1e-5, 10)
    d0, s0 = static_compressions(p)
    # round-off of the static state: the residual accelerations at t = 0, which a damped
    # linearised system at rest can at most double, plus a few ulps of g
    res = (abs(p.k * d0**p.m - p.m_s * p.g) / p.m_s
           + abs(p.k_t * s0 - (p.m_s + p.m_u) * p.g) / p.m_u)
    tol = 4 * res + 16 * np.finfo(float).eps * p.g
    c("qc.equilibrium", "flat road: the quarter car stays at rest (max |a_body|, m/s^2; "
      "tolerance 4 x the static round-off residual)", 0.0, flat.peak_a_s, tol)
    from .quarter_car import profile

    def peak(dt):
        n = math.ceil((0.02 + 3.7 / 12.5 + 0.2) / dt)
        t = np.arange(2 * n + 1) * dt / 2
        z, s = profile("raised_cosine", 12.5 * (t - 0.02), r=veh.r, Y=0.127, L=3.7, h=0.1)
        return simulate(p, z, 12.5 * s, dt, 10).peak_F_susp

    c("qc.dt_halving", "peak suspension force over the raised cosine: dt and dt/2 agree "
      "(rel. 1e-4, spec value for the default quarter car)", peak(qc.dt / 2), peak(qc.dt),
      1e-4, rel=True, pinned_to=["quarter_car", "spring", "damper", "vehicle", "constants",
                                 "rod", "strut"])
    # rod: Johnson meets Euler at the transition; the column diameter inverts the column load
    E, Sy = inp.rod.E, inp.assumed.cocr_yield[0]
    lt = design.transition_slenderness(E, Sy)
    d_t = 4 * inp.rod.l_e / (lt * math.sqrt(inp.rod.C_end))  # rod diameter at the transition
    A_t = math.pi * d_t**2 / 4
    c("rod.johnson_euler_transition", "at the transition slenderness Johnson's S_y/2 equals "
      "Euler's pi^2 E/lambda^2", Sy / 2, math.pi**2 * E / lt**2, 1e-12, rel=True)
    c("rod.johnson_continuity", "column load is continuous at the transition (Johnson side "
      "vs Euler side, rel.)", A_t * math.pi**2 * E / lt**2, float(design.column_load(
          d_t * (1 + 1e-9), inp.rod.l_e, inp.rod.C_end, E, Sy)), 1e-8, rel=True)
    for P in (1e3, 5e4, 1e6):
        dP = design.column_diameter(P, inp.rod.l_e, inp.rod.C_end, E, Sy)
        c(f"rod.column_round_trip_{P:.0e}", f"column_load(column_diameter(P)) = P at P = {P:g} N",
          P, float(design.column_load(dP, inp.rod.l_e, inp.rod.C_end, E, Sy)), 1e-9, rel=True)
    c("rod.johnson_example", "Johnson, d = 10 mm, l_e = 0.1 m, C = 2, E = 258 GPa, S_y = "
      "500 MPa: 37.73 kN (issue 21)", 37.73e3,
      float(design.column_load(0.01, 0.1, 2.0, 258e9, 500e6)), 10.0)
    # EN 13906-1 clearance and spring relations
    c("spring.en13906_example", "S_a for D = 120 mm, d = 20 mm, n = 7: (0.0015 x 720 + 2) x 7 "
      "= 21.56 mm", 21.56e-3, float(design.en13906_min_clearance(0.12, 0.02, 7)), 1e-9)
    k_lo = lay.strut_rate_for(inp.requirements.ride_frequency[0])
    if math.isfinite(k_lo):
        c("spring.ride_frequency_round_trip", "ride_frequency(strut_rate_for(f_low)) = f_low",
          inp.requirements.ride_frequency[0], float(lay.ride_frequency(k_lo)), 1e-9, rel=True)
    if des is not None:
        b = des.spring
        c("spring.design_rate", "the design spring's rate equals G d^4/(8 D^3 N)",
          float(springs.spring_rate(inp.spring.G, b["wire_diameter_m"], b["mean_diameter_m"],
                                    b["active_turns"])), float(b["rate_N_m"]), 1e-12, rel=True)
        c("spring.design_sag", "preload + rate x static compression = static strut force",
          lay.P_static, b["preload_N"] + b["rate_N_m"] * b["static_compression_m"], 1e-9,
          rel=True)
        c("spring.design_clearance", "free length - deflection at full travel - solid length "
          "= EN 13906-1 S_a", b["en13906_clearance_m"], b["free_length_m"] - b["preload_N"]
          / b["rate_N_m"] - inp.damper.stroke - b["solid_length_m"], 1e-9 * b["free_length_m"])
        lighter = designs[designs["mass_kg"] < b["mass_kg"]]
        c("search.none_lighter", "no lighter candidate is feasible (count)", 0.0,
          float(lighter["feasible"].sum()), 0)
        k_w = lay.wheel_coefficient(b["rate_N_m"], 1.0)
        c_sec = lay.wheel_coefficient(des.C_d, dp.n) * inp.requirements.V_ref ** (dp.n - 1)
        c("damper.damping_ratio", "the design damper's secant rate at V_ref gives the target "
          "damping ratio c/(2 sqrt(k_w m_s))", inp.requirements.damping_ratio,
          c_sec / (2 * math.sqrt(k_w * lay.m_s)), 1e-12, rel=True)


def quarter_car_chain_irc(inp: Inputs) -> float:
    from .quarter_car import chain_force

    veh = inp.vehicle
    m = loads.rear_mass(veh.m_vehicle, veh.m_rider, veh.m_pillion, veh.share_vr, veh.share_p)
    return chain_force("irc_circular", inp.sudden.v, m=m, W=m * veh.g, r=veh.r, Y=inp.sudden.Y,
                       L=inp.gradual.L, h=inp.gradual.h, t_c=inp.sudden.t_c)
