"""numerics.hill: Floquet stability by Hill's method, its second methods, and the attractor probe.

Oracles: the linear system (exponents in closed form), Liouville's identity
``mu_1 mu_2 = exp(-c T / M)``, the monodromy matrix of the exact orbit by shooting
(variational equations, DOP853), and issue 24's time-domain findings at 30 and 45 rad/s.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from vibreport.numerics import harmonic_balance as hb
from vibreport.numerics import hill
from vibreport.studies.nonlinear_transmissibility import inputs


@pytest.fixture(scope="module")
def inp(default_config):
    return inputs.parse(copy.deepcopy(default_config["nonlinear_transmissibility"]))


@pytest.fixture(scope="module")
def duffing(inp):
    """The study's first multi-harmonic case (cubic spring, linear damper), 16 harmonics,
    continued over the superharmonic band 10-50 rad/s."""
    case = inp.multi_harmonic.cases[0]
    M, k, c = inp.mass, inp.k_m(case.m), inp.c_n(case.n, case.damper)
    H = max(inp.multi_harmonic.n_harmonics)
    prob = hb.power_law_problem(M, k, case.m, c, case.n, case.P, H, inp.multi_harmonic.aft_samples)
    p1 = hb.power_law_problem(M, k, case.m, c, case.n, case.P, 1, inp.multi_harmonic.aft_samples)
    # single-harmonic start at 10 rad/s, then 16 harmonics
    X = (case.P / k) ** (1 / case.m)
    q1, ok = hb.newton_fixed(p1, [0.0, X], 10.0)
    assert ok
    path = hb.continue_path(prob, q1, 10.0, 50.0, q_scale=float(np.hypot(*q1)),
                            ds=inp.multi_harmonic.step, max_steps=inp.multi_harmonic.max_steps)
    return {"M": M, "k": k, "c": c, "case": case, "prob": prob, "path": path}


def _start_state(q, orders, w):
    return float(q[0::2].sum()), float(w * (orders * q[1::2]).sum())


# --------------------------------------------------------------------------- linear limit


@pytest.mark.parametrize("symmetric", [True, False])
def test_linear_exponents_closed_form(symmetric):
    """m = n = 1: the exponents are the roots of M s^2 + c s + k = 0, for any forcing frequency."""
    M, k, c, P, w = 10.0, 4.0e4, 60.0, 100.0, 37.0
    prob = hb.power_law_problem(M, k, 1.0, c, 1.0, P, 3, 64)
    q, ok = hb.newton_fixed(prob, [0.0, P / k], w)
    assert ok
    f = hill.floquet_from_coefficients(M, prob.force, q[None], prob.orders, [w], N=64, K=4,
                                       symmetric=symmetric)
    s = np.roots([M, c, k])
    got = np.sort_complex(f.exponents[0])
    # fold the closed-form roots into the same strip |Im| <= base w / 2
    Wb = (2 if symmetric else 1) * w
    ref = np.sort_complex(s - 1j * np.round(s.imag / Wb) * Wb)
    assert got == pytest.approx(ref, rel=1e-10, abs=1e-9 * w)
    assert f.multipliers[0] == pytest.approx(np.exp(np.sort_complex(f.exponents[0]) * 2 * np.pi / w))
    assert f.partner_gap[0] < 1e-10


# --------------------------------------------------------------------------- Duffing, 16 harmonics


def test_liouville_and_second_methods(duffing):
    """Along the 16-harmonic path: mu_1 mu_2 = exp(-c T/M) (closed form, n = 1), and Hill's
    largest |mu| agrees with the exponential-midpoint monodromy (second order in 1/steps:
    the 512- and 2048-step products bracket the error) everywhere."""
    d = duffing
    p, prob = d["path"], d["prob"]
    f = hill.floquet_from_coefficients(d["M"], prob.force, p.q, prob.orders, p.w, N=prob.N)
    T = 2 * np.pi / p.w
    prod = np.prod(f.multipliers, axis=1)
    assert np.abs(prod) == pytest.approx(np.exp(-d["c"] * T / d["M"]), rel=1e-8)
    assert np.max(f.partner_gap) < 1e-8
    a = np.max(np.abs(hill.floquet_discrete(d["M"], prob.force, p.q, prob.orders, p.w, steps=512)), 1)
    b = np.max(np.abs(hill.floquet_discrete(d["M"], prob.force, p.q, prob.orders, p.w, steps=2048)), 1)
    h = np.max(np.abs(f.multipliers), 1)
    err = np.abs(a - b) * 4 / 3 + 1e-3 * np.abs(b)  # Richardson estimate of the 2048-step error
    assert np.all(np.abs(h - b) <= 20 * err)
    assert np.array_equal(h < 1, b < 1)


def test_hill_matches_shooting_monodromy(duffing):
    """At a few path points the exact orbit (shooting from the HB state) has the same multipliers.

    Points from 20 rad/s up: below, 16 harmonics no longer resolve the orbit itself (at
    10 rad/s the exact orbit's |mu| differs by 0.6 % from the 16-harmonic one's, and by
    0.01 % from a 24-harmonic one's), which is the HB's error, not Hill's."""
    d = duffing
    p, prob = d["path"], d["prob"]
    case = d["case"]
    idx = np.nonzero(p.w >= 20.0)[0]
    for i in idx[np.linspace(0, len(idx) - 1, 4).astype(int)]:
        f = hill.floquet_from_coefficients(d["M"], prob.force, p.q[i:i + 1], prob.orders, p.w[i:i + 1],
                                           N=prob.N)
        mu = hill.monodromy(d["M"], case.P, float(p.w[i]), prob.force,
                            _start_state(p.q[i], prob.orders, p.w[i]))
        assert np.sort(np.abs(mu)) == pytest.approx(np.sort(np.abs(f.multipliers[0])), rel=1e-3)


@pytest.mark.parametrize(("w", "X1", "kind", "period", "mean"),
                         [(30.0, 1.43098e-3, "period-1 asymmetric", 1, None),
                          (45.0, None, "period-4", 4, 0.24e-3)])
def test_issue24_superharmonic_band_unstable(duffing, w, X1, kind, period, mean):
    """Issue 24: the 16-harmonic symmetric solutions at 30 and 45 rad/s are unstable (a real
    multiplier beyond +1 with an even-harmonic eigenvector: symmetry breaking), the shooting
    monodromy agrees, and the time domain from a perturbed start leaves them (growth per
    period = the multiplier) for an asymmetric period-1 orbit (30) and a period-4 orbit
    with a 0.24 mm mean offset (45)."""
    d = duffing
    p, prob, case = d["path"], d["prob"], d["case"]
    i = int(np.argmin(np.abs(p.w - w)))
    q, ok = hb.newton_fixed(prob, p.q[i], w)
    assert ok
    if X1 is not None:
        assert math.hypot(q[0], q[1]) == pytest.approx(X1, rel=1e-5)
    f = hill.floquet_from_coefficients(d["M"], prob.force, q[None], prob.orders, [w], N=prob.N)
    assert not f.stable[0]
    j = int(np.argmax(np.abs(f.multipliers[0])))
    mu = f.multipliers[0, j]
    assert abs(mu.imag) < 1e-9 and mu.real > 1.2
    assert abs(f.exponents[0, j].imag) < 1e-6 * w  # even-harmonic eigenvector: breaks the symmetry
    y0 = _start_state(q, prob.orders, w)
    mono = hill.monodromy(d["M"], case.P, w, prob.force, y0)
    assert np.max(np.abs(mono)) == pytest.approx(abs(mu), rel=1e-5)
    a = hill.classify_attractor(d["M"], d["k"], case.m, d["c"], case.n, case.P, w, *y0,
                                X_scale=math.hypot(q[0], q[1]))
    assert a.kind == kind and a.period == period
    assert a.growth == pytest.approx(abs(mu), rel=0.05)
    if mean is not None:
        assert abs(a.mean_offset) == pytest.approx(mean, rel=0.05)
    else:
        assert abs(a.mean_offset) > 1e-3 * a.X_pp


def test_classify_path_names_symmetry_breaking_and_folds(duffing):
    """The 16-harmonic path's stability changes are real multipliers through +1: symmetry
    breaking where the eigenvector holds even harmonics, folds where the path turns."""
    d = duffing
    p, prob = d["path"], d["prob"]
    f = hill.floquet_from_coefficients(d["M"], prob.force, p.q, prob.orders, p.w, N=prob.N)
    bif = hill.classify_path(f, p.w)
    kinds = {b["kind"] for b in bif}
    assert "symmetry breaking" in kinds
    assert kinds <= {"symmetry breaking", "fold"}
    dw = np.diff(p.w)
    for b in bif:
        i = b["index"]
        turns = np.any(np.sign(dw[max(i - 2, 0):i + 3]) != np.sign(dw[max(i - 2, 0)]))
        assert (b["kind"] == "fold") == bool(turns)
    # 30 and 45 rad/s lie inside unstable intervals
    for w in (30.0, 45.0):
        i = int(np.argmin(np.abs(p.w - w)))
        assert not f.stable[i]


def test_attractor_of_stable_orbit_is_period1_symmetric(duffing):
    """Well below the superharmonic band the symmetric orbit is stable and the probe says so."""
    d = duffing
    p, prob, case = d["path"], d["prob"], d["case"]
    f = hill.floquet_from_coefficients(d["M"], prob.force, p.q[:1], prob.orders, p.w[:1], N=prob.N)
    assert f.stable[0]
    a = hill.classify_attractor(d["M"], d["k"], case.m, d["c"], case.n, case.P, float(p.w[0]),
                                *_start_state(p.q[0], prob.orders, p.w[0]),
                                X_scale=float(np.hypot(*p.q[0, :2])))
    assert a.kind == "period-1 symmetric"
    assert a.growth < 1


def test_attractor_probe_keeps_to_its_step_budget(duffing):
    """A draw with a stiff regularized damper ran the probe for 246 s; with a step budget the
    run ends as 'none within the step budget', its values finite, from the samples reached;
    a budget that suffices gives the same attractor as no budget."""
    d = duffing
    p, prob, case = d["path"], d["prob"], d["case"]
    args = (d["M"], d["k"], case.m, d["c"], case.n, case.P, float(p.w[0]),
            *_start_state(p.q[0], prob.orders, p.w[0]))
    X = float(np.hypot(*p.q[0, :2]))
    a = hill.classify_attractor(*args, X_scale=X, max_steps=500)
    assert a.kind == "none within the step budget" and a.period == 0
    assert np.isfinite([a.X_pp, a.X_1, a.TR_1, a.TR_pk, a.mean_offset]).all()
    free = hill.classify_attractor(*args, X_scale=X)
    capped = hill.classify_attractor(*args, X_scale=X, max_steps=10**7)
    assert (capped.kind, capped.X_pp, capped.TR_pk) == (free.kind, free.X_pp, free.TR_pk)


def test_expm2_matches_scipy_and_stays_finite_for_stiff_dampers():
    """The closed-form 2x2 exponential of the discrete monodromy equals scipy's expm, also for a
    damper rate far beyond 1/h (it gave inf * 0 = NaN before: a random-input probe with
    n = 0.2 found it)."""
    from scipy.linalg import expm

    ab = ((4e4, 10.0), (1e4, 1e7), (0.0, 3e5), (2.5e5, 1e3), (1.0, 2.0), (1e6, 0.0), (1e-9, 1e-9))
    fx = np.array([[a] for a, _ in ab])  # one step per row, M = 1: the chain is one expm
    fv = np.array([[b] for _, b in ab])
    for h in (1e-4, 1e-2):
        got = hill._exp_chain(fx, fv, 1.0, np.full(len(ab), h))
        for (a, b), g in zip(ab, got, strict=True):
            assert np.all(np.isfinite(g))
            assert g == pytest.approx(expm(np.array([[0.0, 1.0], [-a, -b]]) * h), rel=1e-9,
                                      abs=1e-12)
    # a chain is the product, later steps on the left
    two = hill._exp_chain(np.array([[4e4, 1.0]]), np.array([[10.0, 3.0]]), 1.0, np.array([1e-2]))
    ref = expm(np.array([[0.0, 1.0], [-1.0, -3.0]]) * 1e-2) @ expm(
        np.array([[0.0, 1.0], [-4e4, -10.0]]) * 1e-2)
    assert two[0] == pytest.approx(ref, rel=1e-9, abs=1e-12)


def test_nlvib_duffing_stability_changes_only_at_folds():
    """NLvib's Duffing example (x'' + 0.05 x' + x + 0.1 x^3 = 0.18 cos, harmonics to 7, N = 64):
    the classical result is a stable response except the middle branch between the two folds.
    Hill's method agrees (two real multipliers through +1, both at turning points), the
    single-harmonic upper fold equals the maximum of the closed-form branch
    Omega_+^2 = 1 - c^2/2 + 3/4 g a^2 + sqrt(P^2/a^2 + c^4/4 - c^2 - 3/4 c^2 g a^2)."""
    from scipy import optimize

    from vibreport.numerics import fold_continuation as fc

    c, k, g, P = 0.05, 1.0, 0.1, 0.18

    def force(x, v):
        return c * v + k * x + g * x**3, k + 3 * g * x * x, np.full_like(v, c)

    prob = hb.HBProblem(M=1.0, P=P, force=force, H=4, N=64)
    q0, ok = hb.newton_fixed(prob, [0.0, P / (k - 0.25)], 0.5)
    assert ok
    p = hb.continue_path(prob, q0, 0.5, 1.6, q_scale=1.0)
    assert p.complete
    f = hill.floquet_from_coefficients(1.0, force, p.q, prob.orders, p.w, N=64)
    assert np.max(f.partner_gap) < 1e-10
    bif = hill.classify_path(f, p.w)
    assert [b["kind"] for b in bif] == ["fold", "fold"]
    folds = fc.path_folds(prob, p)
    for b in bif:  # the crossing brackets a located fold
        i = b["index"]
        assert np.any(np.abs(folds["index"] - i) <= 2)
    # single harmonic: the upper fold is the closed form's turning point
    p1 = hb.HBProblem(M=1.0, P=P, force=force, H=1, N=64)
    path1 = hb.continue_path(p1, q0[:2], 0.5, 1.6, q_scale=1.0)
    up = fc.path_folds(p1, path1).sort_values("w_rad_s").iloc[-1]

    def disc(a):
        return P**2 / a**2 + c**4 / 4 - c**2 - 0.75 * c**2 * g * a * a

    def om_plus(a):
        return math.sqrt(1 - c**2 / 2 + 0.75 * g * a * a + math.sqrt(max(disc(a), 0.0)))

    a_top = optimize.brentq(disc, 1.0, 10.0, xtol=1e-14)  # the two branches meet
    r = optimize.minimize_scalar(lambda a: -om_plus(a), bounds=(1.0, a_top), method="bounded",
                                 options={"xatol": 1e-12})
    assert up.w_rad_s == pytest.approx(om_plus(r.x), rel=1e-9)
    assert up.X_1_m == pytest.approx(r.x, rel=1e-5)
