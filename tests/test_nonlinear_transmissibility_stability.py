"""nonlinear_transmissibility.stability: Hill along the multi-harmonic paths, bifurcations,
attractors, the asymmetric branch, the 1/3 subharmonic and the AFT convergence (issue 24)."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from vibreport.numerics import fold_continuation as fc
from vibreport.numerics import harmonic_balance as hb
from vibreport.numerics import hb_full, hill
from vibreport.numerics import power_law as pl
from vibreport.studies.nonlinear_transmissibility import inputs
from vibreport.studies.nonlinear_transmissibility import stability as st
from vibreport.studies.nonlinear_transmissibility.transmissibility import system


@pytest.fixture(scope="module")
def inp(default_config):
    return inputs.parse(copy.deepcopy(default_config["nonlinear_transmissibility"]))


def _solve(inp, case, H, w0, w1):
    s = system(inp, case.m, case.n, case.damper)
    prob = hb.power_law_problem(s.M, s.k_m, s.m, s.c_n, s.n, case.P, H,
                                inp.multi_harmonic.aft_samples,
                                reg_rel=inp.time_domain.regularization_rel)
    X = float(pl.forced_roots(s, case.P, [w0], "harmonic_balance").X[0])
    S = s.k_eq(X, "harmonic_balance") * X - s.M * w0 * w0 * X
    q1 = hb.first_harmonic_start(X, math.atan2(float(s.c_eq(X, w0) * w0 * X), float(S)))
    p = hb.continue_path(prob, q1, w0, w1, q_scale=X, ds=inp.multi_harmonic.step,
                         max_steps=inp.multi_harmonic.max_steps)
    return (case.m, case.n, str(case.damper), case.P, H), (prob, p), s


@pytest.fixture(scope="module")
def solved(inp):
    """Case M1 (cubic spring) with 16 harmonics over 10-50 rad/s, case M2 (n = 0.2) with 4
    harmonics over its first 30 rad/s."""
    c1, c2 = inp.multi_harmonic.cases[:2]
    out, systems = {}, {}
    for case, H, w0, w1 in ((c1, max(inp.multi_harmonic.n_harmonics), 10.0, 50.0),
                            (c2, 4, c2.omega[0], c2.omega[0] + 30.0)):
        k, v, s = _solve(inp, case, H, w0, w1)
        out[k] = v
        systems[(case.m, case.n, str(case.damper))] = s
    return out, systems


@pytest.fixture(scope="module")
def stab(solved):
    return st.path_stability(solved[0])


def test_det_sign_misses_superharmonic_instability(stab):
    """Issue 24: the det(dR/dq) label calls the 16-harmonic solutions at 30 and 45 rad/s
    stable; Hill's method finds them unstable."""
    df, _ = stab
    m1 = df[df.m == 3.0]
    assert (m1.method == "Hill").all()
    for w in (30.0, 45.0):
        r = m1.iloc[int(np.argmin(np.abs(m1.w_rad_s - w)))]
        assert not r.stable and r.mu_max > 1.2
        assert r.stable_det
    # Hill and the discrete monodromy agree at the probe points (second order in 1/steps)
    chk = st.stability_check(df)
    chk = chk[chk.m == 3.0]
    assert len(chk) >= 3
    assert np.all(np.abs(chk.mu_max_hill / chk.mu_max_discrete - 1) < 0.05)
    assert np.array_equal(chk.mu_max_hill < 1, chk.mu_max_discrete < 1)


def test_spiky_damper_uses_discrete_monodromy(stab):
    df, _ = stab
    assert np.all(np.isfinite(df.select_dtypes("number").to_numpy()))
    m2 = df[df.n == 0.2]
    assert (m2.method == "discrete monodromy").all()
    assert m2.stable.all()
    assert np.all(m2.mu_max + 10 * m2.mu_err < 1)


def test_bifurcations_named_and_located(solved, stab):
    df, fls = stab
    bif = st.bifurcations(solved[0], fls, df)
    m1 = bif[bif.m == 3.0]
    folds = m1[m1.kind == "fold"]
    assert (folds.located_by == "extended system").all()
    assert sorted(folds.w_rad_s.round(3)) == pytest.approx([23.292, 23.431, 36.251, 38.425],
                                                           abs=1.5e-3)
    sb = m1[m1.kind == "symmetry breaking"]
    assert len(sb) >= 4
    assert sb.located_by.str.startswith("bisection").all()
    assert np.all(sb.f_Hz == sb.w_rad_s / (2 * np.pi))


def test_attractors_and_asymmetric_branch(inp, solved, stab):
    """30 rad/s: period-1 asymmetric; 45 rad/s: period-4 with a 0.24 mm mean offset. The
    asymmetric branch through the 30 rad/s attractor is a closed loop that meets the symmetric
    branch at its two symmetry-breaking points (mean offset -> 0), and it is stable there."""
    sol, systems = solved
    att = st.attractors(sol, systems, [30.0, 45.0], eps_rel=inp.time_domain.regularization_rel)
    a = att[att.m == 3.0].set_index("w_rad_s")
    assert a.loc[30.0, "attractor"] == "period-1 asymmetric"
    assert a.loc[45.0, "attractor"] == "period-4"
    assert abs(a.loc[45.0, "mean_offset_m"]) == pytest.approx(0.24e-3, rel=0.05)
    assert a.loc[30.0, "growth"] == pytest.approx(a.loc[30.0, "mu_max"], rel=0.02)
    b2 = att[att.n == 0.2]
    assert (b2.attractor == "period-1 symmetric").all()

    df, fls = stab
    bif = st.bifurcations(sol, fls, df)
    sb = bif[(bif.m == 3.0) & (bif.kind == "symmetry breaking")].w_rad_s.to_numpy()
    s = systems[(3.0, 1.0, "illustrative")]
    H = max(inp.multi_harmonic.n_harmonics)
    br = st.asymmetric_branch(s, 2060.0, 30.0, a.loc[30.0, "x_end"], a.loc[30.0, "v_end"], H=H,
                              N=inp.multi_harmonic.aft_samples, w_range=(15.0, 70.0))
    assert br.closed.iloc[0]
    near30 = br.iloc[0]
    assert abs(near30.mean_m) == pytest.approx(abs(a.loc[30.0, "mean_offset_m"]), rel=1e-3)
    lo, hi = br.w_rad_s.min(), br.w_rad_s.max()
    # the loop's low end meets the symmetric branch at a symmetry-breaking point
    assert np.min(np.abs(sb - lo)) < 2e-3 * lo
    assert abs(br.loc[br.w_rad_s.idxmin(), "mean_m"]) < 1e-2 * br.mean_m.abs().max()
    assert lo < 30.0 < hi
    assert br[br.w_rad_s.between(lo + 0.5, hi - 0.5)].stable.all()


def test_one_third_subharmonic(inp):
    """Near w = 3 w_bb: a 1/3 subharmonic exists, Hill calls it stable, and the time domain
    started on it stays period-3."""
    c = inp.multi_harmonic.cases[0]
    s = system(inp, c.m, c.n, c.damper)
    w = 200.0
    A = st.backbone_amplitude(s, w / 3)
    res = st.subharmonic_search(s, c.P, [w], H=9, N=128, amplitudes=[A])
    r = res.iloc[0]
    assert r.found and r.stable
    prob = st._full_problem(s, c.P, 9, 128, base=3)
    q0 = np.zeros(19)
    q0[2], q0[6] = A, -c.P / (s.M * w * w)
    q, _ok = hb_full.newton_full(prob, q0, w / 3)
    qi = hb_full.interleaved(q)[0]
    x0, v0 = qi[0::2].sum(), w / 3 * (np.arange(10) * qi[1::2]).sum()
    att = hill.classify_attractor(s.M, s.k_m, s.m, s.c_n, s.n, c.P, w, x0, v0,
                                  X_scale=r.X_sub_m)
    assert att.kind == "period-3"


def test_aft_convergence(inp, solved):
    """AFT is exact for the cubic spring once N exceeds the aliasing limit; for the n = 0.2
    damper it converges, 256 samples within 0.5 %."""
    sol, _ = solved
    for key, (prob, p) in sol.items():
        df = st.aft_convergence(prob, p, (128, 256, 512, 2048), points=3)
        worst = df.groupby("N")[["err_X_1", "err_X_pp"]].agg(lambda x: np.max(np.abs(x)))
        if key[0] == 3.0:
            assert worst.to_numpy().max() < 1e-12
        else:
            assert worst.loc[256].max() < 5e-3
            assert worst.loc[512].max() <= worst.loc[128].max()


def test_discrete_naming_matches_hill(solved, stab):
    """Without Hill (``hill_for=()``) the crossings named from the discrete monodromy's critical
    multiplier are the same kinds at nearly the same frequencies."""
    sol = {k: v for k, v in solved[0].items() if k[0] == 3.0}
    df, fls = stab
    ref = st.bifurcations(sol, {k: v for k, v in fls.items() if k in sol}, df, refine_steps=0)
    d2, f2 = st.path_stability(sol, hill_for=())
    assert not f2
    got = st.bifurcations(sol, f2, d2)
    assert list(got.kind) == list(ref.kind)
    assert got.w_rad_s.to_numpy() == pytest.approx(ref.w_rad_s.to_numpy(), rel=2e-2)


@pytest.mark.slow
def test_period_doubling_on_asymmetric_branch(inp, solved):
    """Branch switching at the 38.2-66.0 rad/s symmetry breaking: the asymmetric branch through
    the 50 rad/s period-1 asymmetric attractor loses stability by period doubling (a multiplier
    through -1) between about 39.3 and 48.2 rad/s, the band where the time domain shows the
    period-4 orbit at 45 rad/s."""
    sol, systems = solved
    key = next(k for k in sol if k[0] == 3.0)
    prob, p = sol[key]
    s = systems[key[:3]]
    one = st._branch_from_probe(inp, prob, p, s, key[3], key[4], 50.0, (15.0, 70.0), [])
    assert one is not None and one.closed.iloc[0]
    pd_ = [b for b in one.attrs["bifurcations"] if b["kind"] == "period doubling"]
    assert len(pd_) >= 2
    for b in pd_:
        assert b["multiplier_re"] < -0.9 and abs(b["multiplier_im"]) < 1e-3
    ws = sorted(b["w_rad_s"] for b in pd_)
    assert ws[0] == pytest.approx(39.3, abs=0.2) and ws[-1] == pytest.approx(48.2, abs=0.2)
    assert ws[0] < 45.0 < ws[-1]


def test_cusp_tables_superharmonic_jumps(solved):
    """Each superharmonic jump of the 16-harmonic path has its own cusp below the case's force;
    the fold curve's lowest force is that cusp, and the jump-free damper coefficient brings the
    case's force down to the cusp by the power-law scaling."""
    sol, _ = solved
    sub = {k: v for k, v in sol.items() if k[0] == 3.0}
    C = st.cusp_tables(sub)
    cu = C["cusp"]
    assert sorted(cu.fold_w_rad_s.round(2)) == pytest.approx([23.43, 38.43], abs=0.01)
    for _, r in cu.iterrows():
        assert r.cusp_P_N < r.P_N
        curve = C["fold_curve"][C["fold_curve"].fold_w_rad_s == r.fold_w_rad_s]
        assert curve.P_N.min() >= r.cusp_P_N * (1 - 1e-6)
        P_at = fc.cusp_scaling(r.cusp_P_N, r.c_n, r.c_jump_free, r.m, r.n)
        assert float(P_at) == pytest.approx(r.P_N, rel=1e-9)
