"""TMD optima and the source's rules (spec 2.5, 5 Figs 2-3, 6.2-6.3; oracles 4.1, 4.2)."""

from __future__ import annotations

import numpy as np
import pytest

from vibreport.numerics import tmd
from vibreport.numerics.random_vibration import tmd_h2_closed_form

MUS = [0.005, 0.01, 0.02, 0.04, 0.05, 0.08, 0.10]


@pytest.mark.parametrize("mu", MUS)
def test_numerical_optimum_matches_asami(mu):
    num, cl = tmd.h2_optimum_numerical(mu), tmd.h2_optimum(mu)
    # the issue asks 1e-6; Nelder-Mead with xatol 1e-11 lands at ~1e-8
    for q in ("f", "zeta2", "zeta_e", "R"):
        assert getattr(num, q) == pytest.approx(getattr(cl, q), rel=1e-6)
    # the closed-form zeta_e and R are those of the closed-form design point
    h = tmd_h2_closed_form(mu, cl.f, cl.zeta2)
    assert h.zeta_e == pytest.approx(cl.zeta_e, rel=1e-12)
    assert pytest.approx(cl.R, rel=1e-12) == h.R


@pytest.mark.parametrize(("mu", "f", "z_own"), [(0.01, 0.992571, 0.049814),
                                                (0.02, 0.985282, 0.070187),
                                                (0.05, 0.964212, 0.109772),
                                                (0.10, 0.931541, 0.152540)])
def test_oracle_table_4_2(mu, f, z_own):
    o = tmd.h2_optimum(mu)
    assert o.f == pytest.approx(f, abs=5e-7)  # oracle prints 6 decimals
    assert o.zeta2_own == pytest.approx(z_own, abs=5e-7)


def test_spec_6_2_values():
    o = tmd.h2_optimum(0.02)
    assert (o.f, o.zeta2, o.zeta2_own, o.zeta_e) == pytest.approx(
        (0.985282, 0.069154, 0.070187, 0.035442), abs=5e-7)
    assert pytest.approx(5.0622, abs=5e-5) == o.R
    o = tmd.h2_optimum(0.01)
    assert (o.f, o.zeta2, o.zeta_e) == pytest.approx((0.992571, 0.049444, 0.025031), abs=5e-7)
    assert pytest.approx(7.1151, abs=5e-5) == o.R


@pytest.mark.parametrize("mu", [0.01, 0.02, 0.04, 0.08])
def test_sqrt_mu_over_4_identity(mu):
    b = tmd.max_zeta_e_at_f(mu, 1 / (1 + mu))
    assert b.zeta_e == pytest.approx(np.sqrt(mu) / 4, rel=1e-13)
    assert b.zeta2 == pytest.approx(np.sqrt(mu) / (2 * (1 + mu)), rel=1e-13)
    assert b.zeta2_own == pytest.approx(np.sqrt(mu) / 2, rel=1e-13)
    assert pytest.approx(np.sqrt((1 + mu) / (2 * mu)), rel=1e-12) == b.R


def test_rule_point_spec_6_3():
    for mu, ze, R in ((0.01, 0.0249988, 7.07089), (0.02, 0.0353484, 4.99951)):
        p = tmd.tmd_performance(mu, *tmd.rule_design(mu))
        assert p.zeta_e == pytest.approx(ze, abs=5e-8)
        assert pytest.approx(R, abs=5e-6) == p.R
        # spec 2.5 closed forms at the rule point
        assert p.zeta_e == pytest.approx(np.sqrt(mu) / (4 + 2 * mu**2 / (1 + mu)), rel=1e-12)
        assert pytest.approx(np.sqrt((1 + mu) / (mu * (2 + 2 * mu + mu**2))), rel=1e-12) == p.R
    for mu in (0.005, 0.01, 0.02):  # rules within 2e-4 for mu <= 0.02 (spec 2.5)
        p = tmd.tmd_performance(mu, *tmd.rule_design(mu))
        r = tmd.rule_formulas(mu)
        assert p.zeta_e == pytest.approx(r["zeta_e_opt"], rel=2e-4)
        assert pytest.approx(r["R_opt"], rel=2e-4) == p.R


def test_den_hartog_convention():
    # oracle 4.1: own-normalised sqrt(3 mu/(8 (1+mu))); primary: sqrt(3 mu/(8 (1+mu)^3))
    d = tmd.den_hartog(0.01)
    assert d.f == pytest.approx(0.990099, abs=5e-7)
    assert d.zeta2_own == pytest.approx(0.060933, abs=5e-7)
    d2 = tmd.den_hartog(0.02)
    assert d2.zeta2_own == pytest.approx(0.085749, abs=5e-7)
    # under random load it reaches ~98 % of the H2 optimum
    assert 0.97 < d.zeta_e / tmd.h2_optimum(0.01).zeta_e < 0.99


FIG2 = {  # spec section 5, Fig. 2 check values zeta_e / R at mu = 0.02, zeta1 = 0
    0.01: [(0.0, 0.00020, 1.000), (0.5, 0.00036, 1.336), (0.9, 0.00427, 4.622),
           (0.9853, 0.01004, 7.085), (1.0, 0.00961, 6.932), (1.1, 0.00252, 3.548),
           (1.6, 0.00008, 0.615)],
    0.0707: [(0.0, 0.00139, 0.990), (0.5, 0.00244, 1.313), (0.9, 0.02117, 3.869),
             (0.9853, 0.03543, 5.006), (1.0, 0.03466, 4.951), (1.1, 0.01422, 3.171),
             (1.6, 0.00053, 0.612)],
    0.30: [(0.0, 0.00439, 0.855), (0.5, 0.00647, 1.039), (0.9, 0.01451, 1.555),
           (0.9853, 0.01552, 1.608), (1.0, 0.01548, 1.606), (1.1, 0.01345, 1.497),
           (1.6, 0.00199, 0.576)],
}


@pytest.mark.parametrize("z2", sorted(FIG2))
def test_fig2_check_values(z2):
    for f, ze, R in FIG2[z2]:
        h = tmd_h2_closed_form(0.02, f, z2)
        assert h.zeta_e == pytest.approx(ze, abs=5e-6)  # 5 decimals printed
        assert pytest.approx(R, abs=5e-4) == h.R  # 3 decimals printed


FIG3 = {  # spec section 5, Fig. 3 check values at f = 1/(1+mu); zeta2 -> (zeta_e, R)
    0.01: [(0.01, 0.00970, 9.851), (0.05, 0.02500, 7.071), (0.1, 0.01988, 4.459),
           (0.2, 0.01166, 2.415), (0.5, 0.00490, 0.990), (1.0, 0.00247, 0.497)],
    0.02: [(0.01, 0.00999, 7.068), (0.05, 0.03355, 5.792), (0.1, 0.03311, 4.069),
           (0.2, 0.02188, 2.339), (0.5, 0.00962, 0.981), (1.0, 0.00488, 0.494)],
    0.04: [(0.01, 0.01029, 5.072), (0.05, 0.04093, 4.524), (0.1, 0.04996, 3.534),
           (0.2, 0.03905, 2.209), (0.5, 0.01854, 0.963), (1.0, 0.00953, 0.488)],
    0.08: [(0.01, 0.01074, 3.664), (0.05, 0.04713, 3.433), (0.1, 0.06822, 2.920),
           (0.2, 0.06481, 2.013), (0.5, 0.03466, 0.931), (1.0, 0.01821, 0.477)],
}
FIG3_MAX = {0.01: (0.02500, 7.106, 0.04950), 0.02: (0.03536, 5.050, 0.06932),
            0.04: (0.05000, 3.606, 0.09615), 0.08: (0.07071, 2.598, 0.13095)}


@pytest.mark.parametrize("mu", sorted(FIG3))
def test_fig3_check_values(mu):
    for z2, ze, R in FIG3[mu]:
        h = tmd_h2_closed_form(mu, 1 / (1 + mu), z2)
        assert h.zeta_e == pytest.approx(ze, abs=5e-6)
        assert pytest.approx(R, abs=5e-4) == h.R
    b = tmd.max_zeta_e_at_f(mu, 1 / (1 + mu))
    ze, R, z = FIG3_MAX[mu]
    assert (b.zeta_e, b.zeta2) == pytest.approx((ze, z), abs=5e-6)
    assert pytest.approx(R, abs=5e-4) == b.R
