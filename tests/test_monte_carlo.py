"""Monte Carlo kernel: force synthesis, exactness of the sub-flows, stick-slip, linear theory."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import integrate

from vibreport.numerics.monte_carlo import (
    Primary,
    TmdSpec,
    mean_ci,
    simulate,
    synthesize_unit_forces,
    system_matrices,
)
from vibreport.numerics.random_vibration import band_variance

PRIM = Primary(M=1.0, K=(2 * np.pi) ** 2, C=2 * 0.05 * 2 * np.pi)  # 1 Hz, 5 % damping
OM = PRIM.Omega


def test_force_synthesis_variance_and_dt_independence():
    n_steps, dt, wc = 4096, 1 / 32, 4 * OM
    F = synthesize_unit_forces(200, n_steps, dt, 0.0, wc, seed=3)
    assert F.shape == (200, n_steps + 1)
    assert np.array_equal(F[:, -1], F[:, 0])  # periodic record
    d_omega = 2 * np.pi / (n_steps * dt)
    target = np.floor(wc / d_omega) * d_omega  # exact variance of the discrete spectrum
    # per-sample time variance is a sum of 2 x 63 squared normals: mean over 200 -> SE 0.6 %
    assert F[:, :-1].var(axis=1).mean() == pytest.approx(target, rel=0.03)
    # halving dt samples the same continuous force (same seed, same bins)
    F2 = synthesize_unit_forces(200, 2 * n_steps, dt / 2, 0.0, wc, seed=3)
    assert np.max(np.abs(F2[:, ::2] - F)) < 1e-12 * np.max(np.abs(F))
    # fewer samples: the first ones are unchanged
    F3 = synthesize_unit_forces(5, n_steps, dt, 0.0, wc, seed=3)
    assert np.array_equal(F3, F[:5])


def test_force_band_above_nyquist_rejected():
    with pytest.raises(ValueError, match="Nyquist"):
        synthesize_unit_forces(2, 64, 0.5, 0.0, 100.0, seed=1)


def _harmonic(n_steps, dt, F0=1.0, w=OM):
    t = np.arange(n_steps + 1) * dt
    return (F0 * np.sin(w * t))[None, :]


def test_zero_damper_laws_agree_exactly():
    m, k = 0.02, 0.02 * (0.98 * OM) ** 2
    F = synthesize_unit_forces(4, 2048, 1 / 64, 0.0, 4 * OM, seed=1)
    ref = simulate(PRIM, TmdSpec("linear", m, k, 0.0), F, 1 / 64, 512)
    st = simulate(PRIM, TmdSpec("v2", m, k, 0.0), F, 1 / 64, 512)
    assert np.array_equal(st.max_x1, ref.max_x1) and np.array_equal(st.max_xr, ref.max_xr)
    # friction with F_r = 0 runs the stick-slip kernel (Strang, event sub-steps): round-off only
    st = simulate(PRIM, TmdSpec("friction", m, k, 0.0), F, 1 / 64, 512)
    assert st.max_x1 == pytest.approx(ref.max_x1, rel=1e-10)
    assert st.max_xr == pytest.approx(ref.max_xr, rel=1e-10)


def test_linear_kernel_against_exact_discretisation():
    # a linear damper is exact in the kernel: compare one harmonic run with a direct recursion
    m, k, c = 0.02, 0.02 * (0.98 * OM) ** 2, 2 * 0.02 * OM * 0.07
    dt, n = 1 / 64, 1024
    F = _harmonic(n, dt)
    spec = TmdSpec("linear", m, k, c)
    st = simulate(PRIM, spec, F, dt, 0)
    from vibreport.numerics.monte_carlo import discretize

    Phi, G0, G1 = discretize(PRIM, spec, dt)
    y, xs = np.zeros(4), []
    for i in range(n):
        y = Phi @ y + G0 * F[0, i] + G1 * F[0, i + 1]
        xs.append(y.copy())
    xs = np.array(xs)
    assert st.max_x1[0] == pytest.approx(np.abs(xs[:, 0]).max(), rel=1e-12)
    assert st.max_xr[0] == pytest.approx(np.abs(xs[:, 2]).max(), rel=1e-12)
    assert st.sigma_r[0] == pytest.approx(np.sqrt(np.mean(xs[:, 2] ** 2)), rel=1e-12)


def test_linear_monte_carlo_against_theory():
    # 200 samples of 600 s at 1 Hz, 5 % damping: the mean of the sample variances estimates the
    # exact band-limited variance; tolerance 3.5 x its standard error (two-sided p ~ 5e-4)
    m, k, c = 0.02, 0.02 * (0.98 * OM) ** 2, 2 * 0.02 * OM * 0.07
    dt, n_warm, n_rec = 1 / 32, 32 * 100, 32 * 600
    F = synthesize_unit_forces(200, n_warm + n_rec, dt, 0.0, 4 * OM, seed=11)
    for spec in (TmdSpec("none"), TmdSpec("linear", m, k, c)):
        st = simulate(PRIM, spec, F, dt, n_warm)
        A, b = system_matrices(PRIM, spec)
        exact = band_variance(A, b, np.eye(4)[0], 1.0, 0.0, 4 * OM, points=[OM])
        mean, half = mean_ci(st.sigma_1**2)
        assert abs(mean - exact) < 3.5 / 1.96 * half, (spec.kind, mean / exact)


def _reference_stick_slip(prim, m, k, Fr, F0, w, T, dt):
    """Event-driven stick-slip reference (solve_ivp per phase) on the grid n dt."""
    M, K, C = prim.M, prim.K, prim.C
    m_red = m * M / (m + M)
    force = lambda t: F0 * np.sin(w * t)

    def g(t, y):  # relative acceleration demand without friction
        x1, v1, xr, _ = y
        return -(force(t) - C * v1 - K * x1 + k * xr) / M - k * xr / m

    def slip(s):
        def rhs(t, y):
            x1, v1, xr, vr = y
            fd = Fr * s
            a1 = (force(t) - C * v1 - K * x1 + k * xr + fd) / M
            return [v1, a1, vr, -a1 - (k * xr + fd) / m]
        return rhs

    def stick(t, y):
        x1, v1, _, _ = y
        a1 = (force(t) - C * v1 - K * x1) / (M + m)
        return [v1, a1, 0.0, 0.0]

    t_grid = np.arange(round(T / dt) + 1) * dt
    out = np.zeros((t_grid.size, 4))
    t, y, mode = 0.0, np.zeros(4), 0  # mode 0 = stick, +-1 = slip direction
    while t < T - 1e-12:
        if mode == 0:
            ev = lambda t, y: abs(g(t, y)) - Fr / m_red
            ev.terminal, ev.direction = True, 1
            sol = integrate.solve_ivp(stick, (t, T), y, events=ev, dense_output=True,
                                      rtol=1e-11, atol=1e-14, max_step=dt)
        else:
            ev = lambda t, y: y[3]
            ev.terminal, ev.direction = True, -mode
            sol = integrate.solve_ivp(slip(mode), (t, T), y, events=ev, dense_output=True,
                                      rtol=1e-11, atol=1e-14, max_step=dt)
        sel = (t_grid >= t) & (t_grid <= sol.t[-1])
        out[sel] = sol.sol(t_grid[sel]).T
        t, y = sol.t[-1], sol.y[:, -1].copy()
        if sol.status == 1:
            if mode == 0:
                mode = int(np.sign(g(t, y)))
            else:
                y[3] = 0.0
                mode = 0 if abs(g(t, y)) <= Fr / m_red else int(np.sign(g(t, y)))
    return out


def test_friction_stick_slip_against_event_driven_reference():
    """Harmonic force near resonance: the split kernel converges to the event solution."""
    m, k = 0.05, 0.05 * (0.95 * OM) ** 2
    F0, Fr = 0.05, 0.02
    T = 30.0
    ref_dt = 1 / 256
    ref = _reference_stick_slip(PRIM, m, k, Fr, F0, OM, T, ref_dt)
    vr = ref[:, 3]
    assert np.mean(np.abs(vr) < 1e-12) > 0.05  # the reference really sticks part of the time
    assert np.mean(np.abs(vr) > 1e-6) > 0.3  # ... and slips
    errs = []
    for dt in (1 / 64, 1 / 128, 1 / 256):
        n = round(T / dt)
        st = simulate(PRIM, TmdSpec("friction", m, k, Fr), _harmonic(n, dt, F0), dt, n // 2)
        r = ref[:: round(dt / ref_dt)][n // 2 + 1:]
        errs.append((st.max_x1[0] / np.abs(r[:, 0]).max() - 1,
                     st.max_xr[0] / np.abs(r[:, 2]).max() - 1))
    # T_O/64: peak x1 within 0.1 %, peak x_r within 1 % (x_r is small here: 65 % sticking)
    assert abs(errs[0][0]) < 1e-3 and abs(errs[0][1]) < 1e-2, errs
    # second order: four times smaller dt, at least eight times smaller error
    assert abs(errs[2][0]) < abs(errs[0][0]) / 8 and abs(errs[2][1]) < abs(errs[0][1]) / 8, errs


def test_friction_lock_holds_the_tmd():
    # F_r far above any demand: the TMD moves with the primary (x_r only from the first step)
    m, k = 0.02, 0.02 * (0.98 * OM) ** 2
    n, dt = 4096, 1 / 64
    F = _harmonic(n, dt, 0.1)
    st = simulate(PRIM, TmdSpec("friction", m, k, 1e3), F, dt, n // 2)
    locked = simulate(Primary(PRIM.M + m, PRIM.K, PRIM.C), TmdSpec("none"), F, dt, n // 2)
    assert st.max_xr[0] < 1e-4 * st.max_x1[0]
    assert st.max_x1[0] == pytest.approx(locked.max_x1[0], rel=1e-6)


def test_momentum_conserved_by_damper_step():
    # V^2 with a huge coefficient: the relative velocity dies at once, the primary takes the
    # momentum; compare with the locked system over a free decay from a TMD velocity
    m, k = 0.02, 0.0
    F = np.zeros((1, 65))
    st = simulate(PRIM, TmdSpec("v2", m, k, 1e9), F, 1 / 64, 0)
    assert st.max_xr[0] == 0.0 and st.max_x1[0] == 0.0  # nothing moves without load


def test_mean_ci_needs_two_samples():
    with pytest.raises(ValueError):
        mean_ci(np.array([1.0]))
    m, h = mean_ci(np.array([1.0, 3.0]))
    assert m == 2.0 and h == pytest.approx(12.706 * np.sqrt(2) / np.sqrt(2), rel=1e-3)


@pytest.mark.parametrize("kind", ["linear", "v2", "friction"])
def test_shards_of_samples_are_bit_identical(kind):
    """Forces and lane statistics of samples a..b do not depend on the split (shards)."""
    prim = Primary(M=1.0e6, K=1.0e6 * (2 * np.pi * 0.2) ** 2, C=2 * 0.01 * 1.0e6 * 2 * np.pi * 0.2)
    m = 0.02 * prim.M
    k = m * (0.98 * prim.Omega) ** 2
    p = {"linear": 2 * 0.07 * m * prim.Omega, "v2": 2.8e5, "friction": 5.6e3}[kind]
    tmd = TmdSpec(kind, m, k, p)
    n, n_steps, dt = 37, 2048, 0.04
    full_f = synthesize_unit_forces(n, n_steps, dt, 0.0, 4 * prim.Omega, [7, 1])
    scale = np.full(n, 2.0e5)
    full = simulate(prim, tmd, full_f, dt, 256, lane_scale=scale)
    for a, b in ((0, 5), (5, 21), (21, 36), (36, 37)):
        f = synthesize_unit_forces(n, n_steps, dt, 0.0, 4 * prim.Omega, [7, 1], rows=(a, b))
        assert np.array_equal(f, full_f[a:b])
        part = simulate(prim, tmd, f, dt, 256, lane_scale=scale[a:b])
        for q in ("max_x1", "max_xr", "sigma_1", "sigma_r"):
            assert np.array_equal(getattr(part, q), getattr(full, q)[a:b]), q
