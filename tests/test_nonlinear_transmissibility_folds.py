"""numerics.fold_continuation: folds by the extended system, and the cusp in (P, c).

Pins issue 24: Table 6.16's lower folds for 2, 4 and 8 harmonics came from a quadratic fit
through three path points; located by Newton on the minimally extended system the lower fold
is 115.802 rad/s (X_1 = 1.107 mm) for every harmonic count from 2 up, independent of the path's
sampling. Oracles: the single-harmonic folds 115.5385 / 208.1480 rad/s, and the closed-form
single-harmonic cusp of the pure cubic oscillator, ``P_c = c^3 sqrt(32/(3 k M^3))`` at
``w_c = sqrt(3) c/M`` (zero discriminant of the fold quadratic in ``X^2``).
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from vibreport.numerics import fold_continuation as fc
from vibreport.numerics import harmonic_balance as hb
from vibreport.numerics import power_law as pl
from vibreport.studies.nonlinear_transmissibility import inputs


@pytest.fixture(scope="module")
def case(default_config):
    inp = inputs.parse(copy.deepcopy(default_config["nonlinear_transmissibility"]))
    c = inp.multi_harmonic.cases[0]
    return {"M": inp.mass, "k": inp.k_m(c.m), "m": c.m, "c": inp.c_n(c.n, c.damper), "n": c.n,
            "P": c.P, "N": inp.multi_harmonic.aft_samples, "step": inp.multi_harmonic.step,
            "H": inp.multi_harmonic.n_harmonics}


def _path(cs, H, w0=100.0, w1=230.0, c=None, ds_max=0.2):
    """Continuation over the jump band from below it (one root at ``w0``)."""
    c = cs["c"] if c is None else c
    prob = hb.power_law_problem(cs["M"], cs["k"], cs["m"], c, cs["n"], cs["P"], H, cs["N"])
    s = pl.PowerLawSystem(M=cs["M"], k_m=cs["k"], m=cs["m"], c_n=c, n=cs["n"])
    X = float(pl.forced_roots(s, cs["P"], [w0], "harmonic_balance").X[0])
    S = s.k_eq(X, "harmonic_balance") * X - s.M * w0 * w0 * X
    q1 = hb.first_harmonic_start(X, math.atan2(float(s.c_eq(X, w0) * w0 * X), float(S)))
    path = hb.continue_path(prob, q1, w0, w1, q_scale=float(np.hypot(*q1)), ds=cs["step"],
                            ds_max=ds_max)
    assert path.complete
    return prob, path


def test_single_harmonic_folds(case):
    prob, path = _path(case, 1)
    f = fc.path_folds(prob, path)
    assert f.converged.all()
    assert sorted(f.w_rad_s) == pytest.approx([115.5385, 208.1480], abs=6e-5)
    assert f.residual.max() < 1e-12
    assert set(f.kind) == {"upper", "lower"}


@pytest.mark.slow
def test_lower_fold_same_for_every_harmonic_count(case):
    """Issue 24 / Table 6.16: 115.802 rad/s, X_1 = 1.107 mm from 2 harmonics up; upper fold
    208.763 rad/s from 4 harmonics up (208.770 with 2)."""
    for H in [h for h in case["H"] if h >= 2]:
        prob, path = _path(case, H)
        f = fc.path_folds(prob, path)
        assert f.converged.all(), H
        lo = f[f.kind == "lower"].iloc[0]
        up = f[f.kind == "upper"].iloc[0]
        assert lo.w_rad_s == pytest.approx(115.802, abs=5e-4), H
        assert lo.X_1_m == pytest.approx(1.107e-3, abs=5e-7), H
        assert up.w_rad_s == pytest.approx(208.763 if H >= 4 else 208.770, abs=5e-4), H
        assert lo.f_Hz == pytest.approx(lo.w_rad_s / (2 * math.pi))


def test_fold_independent_of_path_sampling(case):
    """A coarse and a fine path give the same fold to the Newton tolerance (a three-point fit
    through the path's samples does not: it moves with the step)."""
    H = 4
    out = []
    for ds_max in (0.05, 0.4):
        prob, path = _path(case, H, ds_max=ds_max)
        f = fc.path_folds(prob, path)
        out.append(np.sort(f.w_rad_s.to_numpy()))
    assert out[0] == pytest.approx(out[1], rel=1e-8)


def test_cusp_closed_form_single_harmonic(case):
    """Pure cubic spring, linear damper, one harmonic: the fold curve in P has its minimum (the
    cusp) at the closed form; below it no frequency has a jump."""
    prob, path = _path(case, 1)
    f = fc.path_folds(prob, path)
    i = int(f[f.kind == "upper"].iloc[0]["index"])
    fp = fc.locate_fold(prob, path.q[i], float(path.w[i]))
    curve, cusp = fc.fold_curve(prob, fp, P_min=1e-3 * case["P"])
    M, k, c = case["M"], case["k"], case["c"]
    assert cusp is not None
    assert cusp["P_N"] == pytest.approx(c**3 * math.sqrt(32 / (3 * k * M**3)), rel=1e-7)
    assert cusp["w_rad_s"] == pytest.approx(math.sqrt(3) * c / M, rel=1e-5)
    assert curve.P_N.min() >= cusp["P_N"] * (1 - 1e-6)


def test_cusp_scaling_in_damper_coefficient(case):
    """The jump-free boundary in (P, c) is P_cusp ~ c^(-b), b = 2m/(n(1+m) - 2m) (= -3 here):
    a cusp computed directly at twice the damper coefficient (4 harmonics) matches the scaled one."""
    assert fc.cusp_exponent(3.0, 1.0) == -3.0
    assert math.isinf(fc.cusp_exponent(1.0, 1.0))
    cusps = {}
    for c in (case["c"], 2 * case["c"]):
        prob, path = _path(case, 4, c=c)
        f = fc.path_folds(prob, path)
        big = f[f.w_rad_s > 0.5 * f.w_rad_s.max()]
        i = int(big[big.kind == "upper"].iloc[0]["index"])
        fp = fc.locate_fold(prob, path.q[i], float(path.w[i]))
        _, cusp = fc.fold_curve(prob, fp, P_min=1e-3 * case["P"])
        assert cusp is not None
        cusps[c] = cusp["P_N"]
    pred = fc.cusp_scaling(cusps[case["c"]], case["c"], 2 * case["c"], 3.0, 1.0)
    assert cusps[2 * case["c"]] == pytest.approx(float(pred), rel=1e-6)


@pytest.mark.parametrize("m, n, eps_x, eps_v, x_s, f_0", [
    (3.0, 0.8, 0.0, 1e-5, 0.0, 0.0),      # the source's design, regularized damper
    (0.5, 1.0, 2e-6, 0.0, 0.0, 0.0),      # a softening spring, regularized
    (1.0, 2.0, 0.0, 0.0, 0.0, 0.0),       # linear spring, quadratic damper (no regularization)
    (3.0, 0.2, 0.0, 3e-6, -1.27e-3, 2020.9),  # preloaded about the static point (road input)
])
@pytest.mark.parametrize("H", [1, 4, 16])
def test_compiled_aft_equals_numpy(m, n, eps_x, eps_v, x_s, f_0, H):
    """The compiled AFT of a PowerLawPair (its Jacobian formed from the Fourier coefficients
    of f_x and f_v) and the generic numpy AFT of the same force agree to rounding (relative
    1e-12) in the residual and both Jacobian blocks, for the odd and the full balance."""
    from vibreport.numerics import hb_full

    force = hb.PowerLawPair(1.2e9, m, eps_x, 2.0e3, n, eps_v, x_s=x_s, f_0=f_0)
    odd = hb._Cache(hb.HBProblem(M=206.0, P=2060.0, force=force, H=H, N=256))
    zero = lambda w: np.zeros(2 * H + 1)  # noqa: E731
    full = hb_full._Cache(hb_full.FullProblem(M=206.0, force=force, H=H, N=256, fext=zero,
                                              dfext=zero, scale=2060.0))
    rng = np.random.default_rng(H)
    for cache in (odd, full):  # odd harmonics; the mean and every harmonic
        generic = hb.aft_projections(lambda x, v: force(x, v), cache.E, cache.dE, cache.proj)
        nq = cache.E.shape[1]
        for _ in range(3):
            q = rng.normal(size=nq) * 1e-3 / np.arange(1, nq + 1)
            w = float(rng.uniform(20.0, 300.0))
            for a, b in zip(cache.aft(q, w), generic(q, w), strict=True):
                assert a.shape == b.shape
                assert np.max(np.abs(a - b)) <= 1e-12 * np.max(np.abs(b))


@pytest.mark.parametrize("H", [1, 4])
def test_compiled_corrector_follows_the_numpy_path(H):
    """Continuation with the compiled corrector (PowerLawPair) and with the numpy one (the
    same force as a plain function) give the same path: the same steps, points within
    1e-8 of the path's scale, and the same folds to 1e-6 rad/s."""
    force = hb.PowerLawPair(2.0e9, 3.0, 0.0, 2.0e3, 1.0, 0.0)
    plain = lambda x, v: force(x, v)  # noqa: E731
    paths = []
    for f in (force, plain):
        prob = hb.HBProblem(M=206.0, P=2060.0, force=f, H=H, N=64)
        q0 = hb.first_harmonic_start(1e-3, 0.0)
        paths.append(hb.continue_path(prob, q0, 10.0, 250.0, q_scale=1e-3, ds=0.02))
    a, b = paths
    assert a.steps == b.steps and len(a.w) == len(b.w) and a.complete and b.complete
    assert np.max(np.abs(a.w - b.w)) <= 1e-8 * 250.0
    assert np.max(np.abs(a.q - b.q)) <= 1e-8 * np.max(np.abs(b.q))
    fa, fb = a.folds(), b.folds()
    assert len(fa) == len(fb) >= 2
    for x, y in zip(fa, fb, strict=True):
        assert abs(x["w"] - y["w"]) < 1e-6
