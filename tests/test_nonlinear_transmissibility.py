"""nonlinear_transmissibility: the numerics behind every check, with the spec's numbers (section 6)."""

from __future__ import annotations

import copy
import inspect
import math

import numpy as np
import pytest

from vibreport.numerics import harmonic_balance as hb
from vibreport.numerics import linearization as lz
from vibreport.numerics import periodic_response as pr
from vibreport.numerics import power_law as pl
from vibreport.studies.nonlinear_transmissibility import checks as ck
from vibreport.studies.nonlinear_transmissibility import forced, inputs
from vibreport.studies.nonlinear_transmissibility import multi_harmonic as mhm
from vibreport.studies.nonlinear_transmissibility import time_domain as tdm
from vibreport.studies.nonlinear_transmissibility import transmissibility as tm
from vibreport.studies.nonlinear_transmissibility.inputs import Damper

M = 206.0
C_ILL = 2870.54
C_SRC = 103555.16


@pytest.fixture(scope="module")
def inp(default_config):
    return inputs.parse(copy.deepcopy(default_config["nonlinear_transmissibility"]))


def sysm(m, n, c):
    return pl.PowerLawSystem(M=M, k_m=1000.0 / 1e-3**m, m=m, c_n=c, n=n)


# --------------------------------------------------------------------------- 6.1, 6.2


@pytest.mark.parametrize(("p", "g"), sorted(ck.GAMMA.items()))
def test_gamma_closed_form_and_quadrature(p, g):
    assert float(pl.gamma_factor(p)) == pytest.approx(g, abs=5e-7)
    assert float(pl.gamma_factor(p)) == pytest.approx(pl.gamma_factor_quadrature(p), abs=1e-10)


def test_gamma_two_is_8_over_3pi_and_matches_v2_linearization():
    assert float(pl.gamma_factor(2.0)) == pytest.approx(8 / (3 * math.pi), rel=1e-14)
    # the V^2 damper of numerics.linearization is the n = 2 power law
    c, a, w = 3.7, 0.02, 5.0
    s = pl.PowerLawSystem(M=1.0, k_m=1.0, m=1.0, c_n=c, n=2.0)
    assert float(s.c_eq(a, w)) == pytest.approx(float(lz.c_eq_harmonic("v2", c, a, w)), rel=1e-13)
    # friction is the limit n -> 0
    s0 = pl.PowerLawSystem(M=1.0, k_m=1.0, m=1.0, c_n=c, n=1e-9)
    assert float(s0.c_eq(a, w)) == pytest.approx(float(lz.c_eq_harmonic("friction", c, a, w)),
                                                  rel=1e-6)


def test_spring_factors_and_backbone():
    assert float(pl.kappa(3.0, "energy")) == 0.5
    assert float(pl.kappa(3.0, "harmonic_balance")) == pytest.approx(0.75, abs=1e-12)
    assert float(pl.kappa_exact(3.0)) == pytest.approx(0.717770, abs=5e-7)
    assert float(pl.spring_J(3.0)) == pytest.approx(1.311029, abs=5e-7)
    assert math.sqrt(float(pl.kappa_exact(3.0))) == pytest.approx(0.847213, abs=5e-7)
    ratios = tm.backbone_accuracy([0.5, 3.0, 5.0])
    assert ratios.wE_over_wexact.round(4).tolist() == [1.0980, 0.8346, 0.7731]
    assert ratios.wHB_over_wexact.round(4).tolist() == [1.0031, 1.0222, 1.0586]


def test_exact_backbone_against_time_integration():
    # free oscillation of the cubic spring from rest at X: period from quadrature vs formula
    from scipy import integrate

    s = sysm(3.0, 1.0, 0.0)
    X = 2e-3
    w_exact = float(pl.backbone(s, X, "exact"))
    ev = lambda t, y: y[1] if t > 0 else 1.0
    ev.direction = 1.0
    sol = integrate.solve_ivp(lambda t, y: [y[1], -s.k_m * y[0] ** 3 / M], (0, 1.0), [X, 0.0],
                              rtol=1e-12, atol=1e-15, events=ev, method="DOP853")
    T = sol.t_events[0][0]  # half period: velocity back to 0 going up
    assert 2 * math.pi / (2 * T) == pytest.approx(w_exact, rel=1e-7)


# --------------------------------------------------------------------------- 6.3-6.6


@pytest.mark.parametrize(("c", "vals"), [(C_ILL, (5.099020, 0.990334, 5.122774, 0.145366)),
                                         (C_SRC, (1.009559, 0.421591, 1.016180, 0.938985))])
def test_linear_limit(c, vals):
    s = sysm(1.0, 1.0, c)
    X = 1e-3
    peak, rp = tm.peak(s, X, "energy")
    got = (tm.tr(s, X, 1.0, "energy"), rp, peak, tm.tr(s, X, 3.0, "energy"))
    assert got == pytest.approx(vals, abs=5e-6)
    zeta = float(s.zeta_eq(X, 1.0, "energy"))
    assert ck.classical_peak(zeta)[0] == pytest.approx(rp, rel=1e-8)
    assert math.sqrt(1e6 / M) == pytest.approx(69.67330, abs=5e-6)


@pytest.mark.parametrize(("m", "n", "X"), [(3.0, 0.8, 1e-2), (2.0, 0.2, 5e-3), (0.5, 2.0, 2e-2)])
@pytest.mark.parametrize("crit", pl.CRITERIA)
def test_tr_sqrt2_is_one(m, n, X, crit):
    assert tm.tr(sysm(m, n, C_SRC), X, math.sqrt(2), crit) == pytest.approx(1.0, abs=1e-12)


def test_tr_limits():
    assert tm.tr(sysm(3.0, 0.8, C_SRC), 1e-2, 1e-6, "energy") == pytest.approx(1.0, abs=1e-4)
    s = sysm(1.0, 2.0, C_SRC)
    assert float(pl.prescribed_amplitude(s, 1e-2, 1e7, "energy")["TR"]) == pytest.approx(
        0.973620, abs=5e-7)


def test_zeta_eq_and_classical_structure():
    for m, z in ((1.0, 3.6075), (1.5, 2.2681), (2.0, 1.3972), (2.5, 0.8486), (3.0, 0.5102)):
        assert float(sysm(m, 1.0, C_SRC).zeta_eq(1e-2, 1.0, "energy")) == pytest.approx(z, abs=5e-5)
    for m, z in ck.ZETA_HB_10.items():
        assert float(sysm(m, 1.0, C_SRC).zeta_eq(1e-2, 1.0, "harmonic_balance")) == pytest.approx(
            z, abs=5e-5)
    s = sysm(3.0, 1.0, C_SRC)
    assert float(s.zeta_eq(1e-3, 1.0, "energy")) == pytest.approx(5.1018, abs=5e-5)
    assert float(s.zeta_eq(1e-3, 1.0, "harmonic_balance")) == pytest.approx(4.1656, abs=5e-5)
    z = float(s.zeta_eq(1e-2, 1.0, "energy"))
    for r in np.geomspace(0.05, 5, 50):
        assert tm.tr(s, 1e-2, r, "energy") == pytest.approx(ck.classical_tr(z, r), abs=1e-12)


def test_no_frequency_in_stiffness_or_natural_frequency():
    assert list(inspect.signature(pl.PowerLawSystem.k_eq).parameters) == ["self", "X", "criterion"]
    assert list(inspect.signature(pl.PowerLawSystem.w_n).parameters) == ["self", "X", "criterion"]
    s = sysm(3.0, 0.8, C_SRC)
    a = pl.prescribed_amplitude(s, 1e-2, 10.0, "energy")["w_n"]
    b = pl.prescribed_amplitude(s, 1e-2, 1000.0, "energy")["w_n"]
    assert float(a) == float(b)
    # units: k_eq in N/m (k_m X^(m-1)), c_eq in N s/m (c_n (X w)^(n-1))
    assert float(s.k_eq(2e-3, "energy")) == pytest.approx(0.5 * 1e12 * 4e-6, rel=1e-12)


# --------------------------------------------------------------------------- 6.7, 6.8


@pytest.mark.parametrize(("crit", "w", "exp"), [
    ("harmonic_balance", 150.0, (0.457944, 2.260309, 2.653543)),
    ("harmonic_balance", 200.0, (0.250825, 3.261196, 3.357830)),
    ("energy", 150.0, (0.452444, 2.847311, 3.198142)),
    ("energy", 200.0, (0.250343,)),
])
def test_all_roots_and_cubic_oracle(crit, w, exp):
    s = sysm(3.0, 1.0, C_ILL)
    r = pl.forced_roots(s, 2060.0, [w], crit)
    assert pytest.approx(exp, abs=5e-7) == r.X * 1e3
    oracle = pl.cubic_oracle_roots(s, 2060.0, w, crit)
    np.testing.assert_allclose(r.X, oracle, rtol=1e-9)
    if len(exp) == 3:
        assert list(r.stable) == [True, False, True]


def test_endpoint_root_is_not_missed():
    s = sysm(1.0, 0.2, C_SRC)
    r = pl.forced_roots(s, 2060.0, [70.0], "energy")
    XD = (2060.0 / (float(pl.gamma_factor(0.2)) * C_SRC * 70.0**0.2)) ** 5
    assert len(r.X) == 1
    assert r.X[0] == pytest.approx(XD, rel=1e-6)
    assert r.X[0] == pytest.approx(1.778e-11, rel=5e-4)


def test_vectorized_scan_agrees_with_brentq():
    from scipy import optimize

    s = sysm(2.0, 0.8, C_ILL)
    w = np.linspace(40, 200, 9)
    r = pl.forced_roots(s, 2060.0, w, "harmonic_balance")
    for wi, X in zip(r.w, r.X, strict=True):
        G = lambda t, wi=wi: pl._G(s, float(pl.kappa(2.0, "harmonic_balance")),
                                   float(pl.gamma_factor(0.8)), 2060.0, math.exp(t), wi)
        ref = optimize.brentq(G, math.log(X) - 1e-3, math.log(X) + 1e-3, xtol=1e-15)
        assert pytest.approx(math.exp(ref), rel=1e-10) == X


@pytest.mark.parametrize(("crit", "exp"), [("harmonic_balance", (115.5385, 208.1480)),
                                           ("energy", (107.9034, 188.0949))])
def test_folds_root_count_and_discriminant(crit, exp):
    s = sysm(3.0, 1.0, C_ILL)
    f = pl.folds(s, 2060.0, np.geomspace(10, 1200, 1200), crit)
    disc = pl.cubic_discriminant_folds(s, 2060.0, 50.0, 300.0, crit)
    assert [x["w"] for x in f] == pytest.approx(exp, abs=5e-5)
    np.testing.assert_allclose([x["w"] for x in f], disc, rtol=1e-7)
    if crit == "harmonic_balance":
        assert [x["X"] * 1e3 for x in f] == pytest.approx([1.12, 3.445], abs=0.005)
        assert [x["X_jump"] * 1e3 for x in f] == pytest.approx([2.199, 0.231], abs=0.0005)


def test_folds_n08_by_root_counting():
    s = sysm(3.0, 0.8, C_ILL)
    w = np.geomspace(10, 1200, 1200)
    hb_f = [x["w"] for x in pl.folds(s, 2060.0, w, "harmonic_balance")]
    en_f = [x["w"] for x in pl.folds(s, 2060.0, w, "energy")]
    assert hb_f == pytest.approx([114.61, 194.75], abs=0.05)
    assert en_f == pytest.approx([106.96, 175.99], abs=0.05)


# --------------------------------------------------------------------------- time domain


@pytest.fixture(scope="module")
def td_tables(inp):
    p = tdm.plan(inp, [115.5385, 208.1480])
    return p, tdm.tables(p, tdm.simulate(inp, p))


def test_time_domain_table_6_9(td_tables):
    td = td_tables[1]["time_domain"]
    assert list(td.case) == [f"T{i}" for i in range(1, 23)]
    for row in td.itertuples():
        exp = ck.TD69[row.case]
        got = (row.X_pp_m * 1e3, row.X_1_m * 1e3, row.TR_1, row.TR_pk)
        assert got == pytest.approx(exp, rel=0.005), row.case
        assert row.converged
    ok = td[td.n >= 0.5]
    assert ok.err_hb.abs().max() < 0.04
    assert ok.err_energy.max() == pytest.approx(0.238, abs=0.005)


def test_time_domain_linear_amplitude(td_tables):
    td = td_tables[1]["time_domain"]
    for cid, c in (("T1", C_SRC), ("T9", C_ILL)):
        row = td[td.case == cid].iloc[0]
        exact = 2060.0 / math.hypot(1e6 - M * 70.0**2, c * 70.0)
        assert row.X_1_m == pytest.approx(exact, rel=1e-6)
    assert td[td.case == "T1"].X_1_m.iloc[0] * 1e3 == pytest.approx(0.284182, abs=5e-7)
    assert td[td.case == "T9"].X_1_m.iloc[0] * 1e3 == pytest.approx(10.240727, rel=1e-6)


def test_time_domain_overlay_6_10(td_tables):
    ov = td_tables[1]["td_overlay"]
    for (n, crit, r), vals in ck.TD610.items():
        row = ov[(ov.n == n) & (ov.criterion == crit) & (ov.r == r)].iloc[0]
        got = (row.X_pp_over_X, row.X_1_over_X, row.TR_1, row.TR_pk)
        assert got == pytest.approx(vals, rel=0.005)


def test_sweep_jumps_and_unstable_starts(td_tables):
    tabs = td_tables[1]
    jumps = {j["direction"]: j for j in tdm.jumps(tabs["td_sweep"])}
    assert (jumps["up"]["w_from"], jumps["up"]["w_to"]) == (208.75, 209.0)
    assert (jumps["down"]["w_from"], jumps["down"]["w_to"]) == (116.0, 115.75)
    assert jumps["up"]["X_from_m"] == pytest.approx(3.375e-3, rel=0.005)
    assert jumps["up"]["X_to_m"] == pytest.approx(0.229e-3, rel=0.005)
    assert jumps["down"]["X_from_m"] == pytest.approx(1.044e-3, rel=0.005)
    assert jumps["down"]["X_to_m"] == pytest.approx(2.134e-3, rel=0.005)
    un = tabs["td_unstable"].set_index("w_rad_s")
    assert un.loc[150.0, "lands_on"] == "upper"
    assert un.loc[150.0, "X_1_m"] == pytest.approx(2.583e-3, rel=0.005)
    assert un.loc[180.0, "lands_on"] == "lower"
    assert un.loc[180.0, "X_1_m"] == pytest.approx(0.3111e-3, rel=0.005)
    up = tabs["td_sweep"]
    up = up[(up.direction == "up") & (up.w_rad_s == 208.75)].iloc[0]
    assert (up.TR_1, up.TR_pk) == pytest.approx((14.72, 21.44), rel=0.005)


def test_regularization_6_11(td_tables):
    td = td_tables[1]["time_domain"]
    for row in td[td.n < 1].itertuples():
        assert abs(row.X_1_eps_check_m / row.X_1_m - 1) < 2e-4


@pytest.mark.parametrize("case", ["T2", "T20"])
def test_compiled_integrator_vs_solve_ivp(td_tables, case):
    p, tabs = td_tables
    row = tabs["time_domain"].set_index("case").loc[case]
    run = {**tdm.case_run(None, p, case), "x0": row.x_end, "v0": row.v_end}
    ref = tdm.reference_solve(run)
    assert row.X_1_m == pytest.approx(ref["X_1"], rel=1e-6)
    assert row.TR_pk == pytest.approx(ref["TR_pk"], rel=1e-6)


def test_integrator_lanes_chain_state():
    # a lane of two identical runs: the second starts on the steady state (1 period)
    run = {"M": M, "k": 1e6, "m": 1.0, "c": C_SRC, "n": 1.0, "P": 2060.0, "w": 70.0,
           "X": 2.8e-4, "eps": 0.0, "x0": 0.0, "v0": 0.0}
    r = pr.simulate_lanes([[run, {k: v for k, v in run.items() if k not in ("x0", "v0")}]])[0]
    assert r.periods[1] == 1
    assert r.X_1[1] == pytest.approx(r.X_1[0], rel=1e-9)


# --------------------------------------------------------------------------- figures' values


def test_fig_values_f2_f4(inp):
    ts = tm.summaries(inp)
    for m, vals in ck.F2.items():
        row = ts[(ts.figure == "fig_3_10") & (ts.criterion == "energy") & (ts.m == m)
                 & (ts.X_m == 1e-2)].iloc[0]
        assert (row.TR_max, row.r_peak, row.TR_2, row.TR_3) == pytest.approx(vals[:4], abs=5e-5)
    for X, (e, h) in ck.F4.items():
        for crit, v in (("energy", e), ("harmonic_balance", h)):
            row = ts[(ts.figure == "fig_3_12") & (ts.criterion == crit) & np.isclose(ts.X_m, X)]
            assert row.TR_max.iloc[0] == pytest.approx(v, abs=5e-5)
    s3 = sysm(3.0, 1.0, C_SRC)
    assert [float(s3.w_n(X, "energy")) for X in (1e-3, 5e-3, 1e-2)] == pytest.approx(
        [49.27, 246.33, 492.66], abs=0.005)


def test_common_axis_f5(inp):
    a = tm.common_axis(inp, 3.0, 0.8, 1e-3, "energy")
    b = tm.common_axis(inp, 3.0, 0.8, 1e-2, "energy")
    assert (a["wn_ratio"], a["TR_max"], a["r0_peak"], a["r0_TR1"]) == pytest.approx(
        (0.7071, 1.0018, 0.4125, 1.000), abs=5e-4)
    assert (b["wn_ratio"], b["TR_max"], b["r0_peak"], b["r0_TR1"]) == pytest.approx(
        (7.071, 1.6705, 6.487, 10.0), abs=5e-4)


@pytest.mark.parametrize(("key", "vals"), sorted(ck.P4.items()))
def test_p4_source_damper_under_force(inp, key, vals):
    m, n, P = key
    t, _ = forced.single_root_tr(inp, m, n, Damper.SOURCE, P, np.asarray(ck.P4_W))
    assert t == pytest.approx(vals, abs=5e-4)


# --------------------------------------------------------------------------- multi-harmonic


def _path(H, m=3.0, n=1.0, w0=10.0, w1=300.0):
    s = sysm(m, n, C_ILL)
    X0, q0 = mhm._start(s, 2060.0, w0)
    prob = hb.power_law_problem(M, s.k_m, m, C_ILL, n, 2060.0, H, 256)
    return prob, hb.continue_path(prob, q0, w0, w1, q_scale=X0)


def test_one_harmonic_continuation_reproduces_analytic_folds():
    prob, p = _path(1)
    assert p.complete
    folds = [hb.locate_fold(prob, p.q[f["index"]], p.w[f["index"]]) for f in p.folds()]
    assert sorted(w for _, w, ok in folds if ok) == pytest.approx([115.5385, 208.1480], rel=1e-6)
    # one-harmonic amplitudes on the path equal the first-harmonic roots
    s = sysm(3.0, 1.0, C_ILL)
    for w, X in zip(p.w[::10], p.amplitude(1)[::10], strict=True):
        roots = pl.forced_roots(s, 2060.0, [w], "harmonic_balance").X
        assert np.min(np.abs(roots / X - 1)) < 1e-7


def test_multi_harmonic_folds_match_time_domain_jumps():
    prob, p = _path(8)
    ws = sorted(hb.locate_fold(prob, p.q[f["index"]], p.w[f["index"]])[1] for f in p.folds())
    primary = [w for w in ws if w > 100]
    assert 115.75 - 0.15 < primary[0] < 116.0 + 0.15
    assert 208.75 - 0.15 < primary[1] < 209.0 + 0.15
    # stability: the middle branch between the primary folds is unstable
    mid = (p.w > 150) & (p.w < 200) & (p.amplitude(1) > 1.5e-3) & (p.amplitude(1) < 2.4e-3)
    assert mid.any() and not p.stable[mid].any()


@pytest.mark.parametrize(("w", "x1", "xpp"), [(60.0, 1.5137e-3, 1.4437e-3),
                                              (140.0, 0.2689e-3, 0.2604e-3)])
def test_multi_harmonic_fixes_low_n(w, x1, xpp):
    s = sysm(1.0, 0.2, C_ILL)
    X, q0 = mhm._start(s, 2060.0, w)
    assert abs(X / x1 - 1) > 0.1  # one harmonic is far off
    prob = hb.power_law_problem(M, s.k_m, 1.0, C_ILL, 0.2, 2060.0, 8, 256)
    q, ok = hb.newton_fixed(prob, q0, w)
    assert ok
    one = hb.HBPath(np.array([w]), q[None, :], np.array([True]), np.array([1.0]), 0, True)
    assert float(one.amplitude(1)[0]) == pytest.approx(x1, rel=0.01)
    assert float(one.peak_to_peak()[0]) == pytest.approx(xpp, rel=0.01)


@pytest.mark.parametrize(("m", "X_mm"), [(3.0, 1.414), (2.0, 1.5), (0.5, 1.778)])
def test_fig_3_9_crossings_of_the_linear_line(m, X_mm):
    # w_n(m) = w_n0 where kappa_E(m) (X/X_ref)^(m-1) = 1
    X = 1e-3 * float(pl.kappa(m, "energy")) ** (-1 / (m - 1))
    assert pytest.approx(X_mm, abs=5e-4) == X * 1e3
    s = sysm(m, 1.0, C_SRC)
    assert float(s.w_n(X, "energy")) == pytest.approx(math.sqrt(1e6 / M), rel=1e-12)


def test_superharmonic_resonance_near_one_third():
    _, p = _path(4, w1=60.0)
    X3 = p.amplitude(3) / p.amplitude(1)
    i = int(np.argmax(X3))
    s = sysm(3.0, 1.0, C_ILL)
    r = p.w[i] / float(pl.backbone(s, p.peak_to_peak()[i], "exact"))
    assert 0.25 < r < 0.40
    assert X3[i] > 0.5


def test_superharmonic_range_breaks_symmetry_in_the_time_domain(td_tables):
    # the cubic spring at 30 rad/s settles on a T-periodic response with a second harmonic
    # (symmetry breaking the odd-harmonic balance cannot represent); at 45 rad/s on none
    mc = td_tables[1]["td_mh_check"].set_index("case")
    assert mc.loc["M1.30", "converged"]
    assert mc.loc["M1.30", "X_2_m"] / mc.loc["M1.30", "X_1_m"] == pytest.approx(0.102, abs=0.002)
    assert not mc.loc["M1.45", "converged"]
    # the symmetric n = 0.2 responses agree with the multi-harmonic balance
    s = sysm(1.0, 0.2, C_ILL)
    prob = hb.power_law_problem(M, s.k_m, 1.0, C_ILL, 0.2, 2060.0, 8, 256)
    for w in (30.0, 45.0):
        row = mc.loc[f"M2.{w:g}"]
        assert row.X_2_m < 1e-9 * row.X_1_m
        q, ok = hb.newton_fixed(prob, mhm._start(s, 2060.0, w)[1], w)
        one = hb.HBPath(np.array([w]), q[None, :], np.array([True]), np.array([1.0]), 0, True)
        assert ok
        assert float(one.peak_to_peak()[0]) == pytest.approx(row.X_pp_m, rel=0.01)


@pytest.mark.parametrize("zeta", [0.02, 0.1, 0.5, 2.14, 21.4, 80.0])
def test_peak_location_tolerance_bounds_the_peak_finder(zeta):
    """The closed-form check's tolerance comes from the flatness of the maximum: it bounds
    the peak finder's actual error for light and heavy dampers (a draw with zeta = 21 was
    1.2e-6 off, over the fixed 1e-6 the check had), and is not loose by orders of magnitude
    where the peak is flat."""
    M, k = 206.0, 1.0e6
    s = pl.PowerLawSystem(M=M, k_m=k, m=1.0, c_n=2 * zeta * math.sqrt(k * M), n=1.0)
    _, rp = tm.peak(s, 1e-3, "energy")
    err = abs(rp / ck.classical_peak(zeta)[0] - 1)
    tol = ck.peak_location_tolerance(zeta)
    assert err <= tol
    if zeta > 1:
        assert tol < 1e3 * max(err, 1e-9)


@pytest.mark.parametrize(("lo", "hi", "expect"), [
    (0.05, 5.0, [0.05, 0.1, 0.2, 0.5, 1, 2, 5]),
    (0.17, 2.6, [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 2]),
    (0.83, 1.02, [0.84, 0.88, 0.92, 0.96, 1.0]),
])
def test_log_tr_axis_labels_its_span(lo, hi, expect):
    """Second review: Figs 6.2/6.3 (X = 1 mm, TR 0.83 ... 1.02) were labelled only at 1."""
    from vibreport.studies.nonlinear_transmissibility.figures_extra import SpanLogLocator

    t = SpanLogLocator().tick_values(lo, hi)
    inside = [float(f"{v:.6g}") for v in t if lo <= v <= hi]
    assert inside == pytest.approx(expect)
