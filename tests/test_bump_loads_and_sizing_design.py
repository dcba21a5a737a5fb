"""bump_loads_and_sizing, issue 21: the recommended design and the errors the review named
(Johnson column, circular-hump crest sign, EN 13906-1 clearance, ride frequency, motion ratio,
the static verdict over the index range, the regularised damper at rest for n < 1)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from vibreport.numerics.quarter_car import (QuarterCarParams, regularisation_velocity,
                                            simulate, static_compressions)
from vibreport.studies.bump_loads_and_sizing import design, inputs, quarter_car
from vibreport.studies.bump_loads_and_sizing.quarter_car import Variant, chain_force, wheel_params


@pytest.fixture(scope="module")
def inp(default_config):
    return inputs.parse(default_config["bump_loads_and_sizing"])


def test_johnson_column_issue_values():
    # 10 mm rod, l_e = 0.1 m, C = 2 (effective slenderness 40/sqrt(2) = 28.3), E = 258 GPa
    assert design.effective_slenderness(0.1, 0.01, 2.0) == pytest.approx(40 / math.sqrt(2))
    assert design.column_load(0.01, 0.1, 2.0, 258e9, 500e6) == pytest.approx(37.73e3, abs=10)
    assert design.column_load(0.01, 0.1, 2.0, 258e9, 1e9) == pytest.approx(72.4e3, abs=50)
    assert design.transition_slenderness(258e9, 1e9) == pytest.approx(71.4, abs=0.05)
    # Euler above the transition: a long rod
    P = design.column_load(0.01, 2.0, 2.0, 258e9, 500e6)
    assert P == pytest.approx(2.0 * math.pi**2 * 258e9 * math.pi * 0.01**4 / 64 / 4.0, rel=1e-12)
    for P in (1e3, 4e4, 2e6):
        d = design.column_diameter(P, 0.1, 2.0, 258e9, 500e6)
        assert design.column_load(d, 0.1, 2.0, 258e9, 500e6) == pytest.approx(P, rel=1e-9)


def test_circular_hump_crest_load_is_W_minus_centripetal():
    m, g, v, r, L, h = 206.5, 9.81, 12.5, 0.2159, 3.7, 0.1
    R = (L**2 / 4 + h**2) / (2 * h)
    F = chain_force("irc_circular", v, m=m, W=m * g, r=r, Y=0.127, L=L, h=h, t_c=0.006)
    assert F == pytest.approx(m * g - m * v**2 / (R + r), rel=1e-12)
    assert F == pytest.approx(169.1, abs=0.5)  # issue 21: not 3882 N


def test_en13906_clearance_and_surge():
    # issue 21: D = 120 mm, d = 20 mm, n = 7: S_a = 21.6 mm
    assert design.en13906_min_clearance(0.12, 0.02, 7) == pytest.approx(21.56e-3, rel=1e-12)
    f = design.surge_frequency(0.02, 0.12, 7, 82.7e9, 8280.0)
    assert f == pytest.approx(0.02 / (2 * math.pi * 7 * 0.12**2) * math.sqrt(82.7e9 / 16560),
                              rel=1e-12)


def test_zimmerli_gerber_second_method():
    # Shigley ex. 10-4 style: tau_m = tau_a -> r = 1; closed form of the Gerber intercept
    S_ut = 1.5e9
    f = design.zimmerli_gerber_fos(300e6, 300e6, S_ut)
    S_su, S_se = 0.67 * S_ut, 241e6 / (1 - (379e6 / (0.67 * S_ut)) ** 2)
    S_a = S_su**2 / (2 * S_se) * (-1 + math.sqrt(1 + (2 * S_se / S_su) ** 2))
    assert f == pytest.approx(S_a / 300e6, rel=1e-12)


def test_ride_frequency_round_trip_and_twin(inp):
    lay = design.layout(inp, 206.5)
    for f in (1.0, 1.25, 1.5):
        assert lay.ride_frequency(lay.strut_rate_for(f)) == pytest.approx(f, rel=1e-12)
    twin = design.Layout(lay.beta, 2, lay.m_s, lay.m_u, lay.k_t, lay.g, lay.stroke)
    assert twin.P_static == pytest.approx(lay.P_static / 2, rel=1e-12)
    assert twin.strut_rate_for(1.2) == pytest.approx(lay.strut_rate_for(1.2) / 2, rel=1e-12)


def test_spring_search_meets_requirements(inp):
    lay = design.layout(inp, 206.5)
    df = design.spring_search(inp, lay)
    best = df[df["lightest_feasible"]].iloc[0]
    lo, hi = inp.requirements.ride_frequency
    assert lo <= best["ride_frequency_Hz"] <= hi
    # the EN 13906-1 gap is kept at full strut travel
    s_full = best["preload_N"] / best["rate_N_m"] + inp.damper.stroke
    assert best["free_length_m"] - s_full - best["solid_length_m"] == pytest.approx(
        best["en13906_clearance_m"], rel=1e-9)
    assert best["preload_N"] + best["rate_N_m"] * best["static_compression_m"] == \
        pytest.approx(lay.P_static, rel=1e-12)
    # every row names the first check it fails, feasible rows none
    assert (df.loc[df["feasible"], "first_failed_check"] == "none").all()
    assert set(df.loc[~df["feasible"], "first_failed_check"]) <= set(design.SPRING_CHECKS)


def test_static_verdict_over_index_range(inp):
    tab = design.index_range_table(inp, 7083.0)
    fos = dict(zip(tab["spring_index"], tab["static_fos"], strict=True))
    assert fos[4.0] == pytest.approx(1.26, abs=0.01)
    assert fos[5.0] == pytest.approx(1.08, abs=0.01)
    assert fos[6.0] == pytest.approx(0.944, abs=0.002)


def test_motion_ratio_applied_to_spring_and_damper():
    beta = math.asin(1 / 3)
    p = wheel_params(Variant("x", "y", 1e4, 1.0, 800.0, 2), beta=beta, n=0.8, m_s=190.0,
                     m_u=15.0, k_t=2e5, c_t=100.0, g=9.81)
    assert p.k == pytest.approx(2 * 1e4 * math.cos(beta) ** 2, rel=1e-12)
    assert p.c == pytest.approx(2 * 800.0 * math.cos(beta) ** 1.8, rel=1e-12)


@pytest.mark.parametrize("n", [0.3, 0.5, 0.6, 0.7, 0.8, 1.0, 1.5])
def test_damper_at_rest_for_any_exponent(n):
    """Issue 19: n = 0.7 and 0.6 failed qc.equilibrium (chatter of the non-Lipschitz law)."""
    p = QuarterCarParams(m_s=191.5, m_u=15.0, k=1e12, m=3.0, c=4068.0, n=n, k_t=2e5, c_t=100.0)
    run = simulate(p, np.zeros(20001), np.zeros(20001), 1e-5, 10)
    d0, s0 = static_compressions(p)
    res = abs(p.k * d0**3 - p.m_s * p.g) / p.m_s + abs(p.k_t * s0 - 206.5 * p.g) / p.m_u
    assert run.peak_a_s <= 4 * res + 16 * np.finfo(float).eps * p.g
    w_r = regularisation_velocity(p, 1e-5)
    assert (w_r == 0.0) == (n >= 1.0)
    if n < 1:  # the linear branch's rate times dt / mu is 2 (RK4 is stable up to 2.785)
        mu = 191.5 * 15.0 / 206.5
        assert 4068.0 * w_r ** (n - 1) * 1e-5 / mu == pytest.approx(2.0, rel=1e-9)


def test_evaluate_sizes_rod_and_piston_to_the_envelope(inp):
    lay = design.layout(inp, 206.5)
    df = design.spring_search(inp, lay)
    sp = df[df["lightest_feasible"]].iloc[0].to_dict()
    C_d = design.design_damper_coefficient(inp, lay, sp["rate_N_m"])
    cases = quarter_car.run_cases(inp, [design.design_variant(inp, lay, sp, C_d)])
    runs = [(c.profile, c.speed, c.run) for c in cases]
    des = design.evaluate(inp, lay, sp, C_d, runs)
    # the envelope over the cases whose bump stop does not bottom
    x_pre = sp["preload_N"] / sp["rate_N_m"]
    peaks = [c.run.peak_F_susp / math.cos(lay.beta) for c in cases
             if c.run.peak_spring_deflection * math.cos(lay.beta) - x_pre <= inp.damper.stroke]
    assert des.F_design == pytest.approx(max(peaks), rel=1e-12)
    assert des.dynamic_factor == pytest.approx(des.F_design / lay.P_static)
    ch = des.checks
    survived = ch[ch["case"].isin(des.survived)]
    assert survived[survived["check"].str.startswith(("rod", "damper", "strut"))]["passed"].all()
    # with the defaults the square edge bottoms the bump stop: named, not hidden
    assert {c for c, _ in des.not_survived} == {"square edge at 45 km/h", "square edge at 25 km/h"}


def test_ranges_yaml_keys_exist(default_config):
    from pathlib import Path

    from vibreport.studies import bump_loads_and_sizing

    path = Path(bump_loads_and_sizing.__file__).parent / "ranges.yaml"
    entries = yaml.safe_load(path.read_text())
    cfg = default_config["bump_loads_and_sizing"]
    for e in entries:
        node = cfg
        for part in e["key"].replace("[*]", "").split("."):
            node = node[part]


def test_bump_stop_force_is_the_quadratic_law_at_the_deepest_point():
    p = QuarterCarParams(m_s=190.0, m_u=15.0, k=1e4, m=1.0, c=500.0, n=1.0, k_t=2e5, c_t=100.0,
                         bs_delta=0.2, k_bs=2e7)
    d0, s0 = static_compressions(p)
    n = 20000
    dt = 1e-5
    t = np.arange(2 * n + 1) * dt / 2
    z = np.where(t > 0.01, 0.12, 0.0)  # a 120 mm step: the stop must engage
    run = simulate(p, z, np.zeros_like(z), dt, 10)
    assert run.peak_spring_deflection > 0.2
    assert run.peak_bump_stop_force == pytest.approx(2e7 * (run.peak_spring_deflection - 0.2) ** 2,
                                                     rel=1e-12)


def test_stops_through_the_motion_ratio():
    beta = math.asin(1 / 3)
    cb = math.cos(beta)
    p = wheel_params(Variant("x", "y", 1e4, 1.0, 800.0, 2, s_bs=0.09, k_bs=5e7, s_to=0.01,
                             k_to=1e6), beta=beta, n=0.8, m_s=190.0, m_u=15.0, k_t=2e5,
                     c_t=100.0, g=9.81)
    assert p.bs_delta == pytest.approx(0.09 / cb) and p.to_delta == pytest.approx(0.01 / cb)
    assert p.k_bs == pytest.approx(2 * 5e7 * cb**3) and p.k_to == pytest.approx(2 * 1e6 * cb**2)


def test_regularisation_velocity_for_n_close_to_one():
    """Draw 16 of the local loop: n = 0.999 with the source's damper overflowed (1.4^1000)."""
    for n in (0.99, 0.999, 0.99999):
        p = QuarterCarParams(m_s=191.5, m_u=15.0, k=1e12, m=3.0, c=1.03e5, n=n, k_t=2e5,
                             c_t=100.0)
        w = regularisation_velocity(p, 1e-4)
        assert 0 <= w <= 10.0 * (1 + 1e-12)  # underflows to 0 (no regularisation) when small
        run = simulate(p, np.zeros(2001), np.zeros(2001), 1e-4, 10)
        assert np.isfinite(run.peak_a_s) and run.peak_a_s < 1e-9


def test_regularisation_force_bound():
    from vibreport.numerics.quarter_car import regularisation_force

    p = QuarterCarParams(m_s=191.5, m_u=15.0, k=1e12, m=3.0, c=4068.0, n=0.6, k_t=2e5, c_t=100.0)
    wr = 1e-3
    w = np.linspace(0, wr, 200001)
    brute = np.max(p.c * w**p.n - p.c * wr ** (p.n - 1) * w)
    assert regularisation_force(p, wr) == pytest.approx(brute, rel=1e-6)
