"""Time integrators (vibreport.numerics.integrators) against textbook oracles.

Oracles: Chopra, *Dynamics of Structures*, Examples 5.1-5.4 (SDOF half-sine pulse);
Bathe, *Finite Element Procedures*, Example 9.1 (2-DOF, step load); Chopra's period
error closed form; the central_difference spec (sections 5.1, 6.2-6.5) for the
source's 2-DOF system.
"""

from __future__ import annotations

import numpy as np
import pytest

from vibreport.numerics import integrators as itg
from vibreport.numerics import linear

# the source's 2-DOF system (central_difference spec, section 3)
M2 = np.diag([50.0, 100.0])
C2 = np.array([[700.0, -2800.0], [-2800.0, 12300.0]])
K2 = np.array([[3000.0, -1200.0], [-1200.0, 51000.0]])
F2 = np.array([500.0, 200.0])
W2 = 12.5
ZERO2 = np.zeros(2)


def load2(t):
    return F2 * np.sin(W2 * t)


# --------------------------------------------------------------------------- Chopra 5.1-5.4

CHOPRA_M, CHOPRA_K = 0.2533, 10.0  # kip s^2/in, kips/in (units cancel; T_n = 1 s)
CHOPRA_C = 2 * 0.05 * np.sqrt(CHOPRA_K * CHOPRA_M)
CHOPRA = {  # t: (central difference, average acceleration, linear acceleration, exact), in
    0.1: (0.0, 0.0437, 0.0300, 0.0328), 0.2: (0.1914, 0.2326, 0.2193, 0.2332),
    0.3: (0.6293, 0.6121, 0.6166, 0.6487), 0.4: (1.1825, 1.0825, 1.1130, 1.1605),
    0.5: (1.5808, 1.4310, 1.4782, 1.5242), 0.6: (1.5412, 1.4231, 1.4625, 1.4814),
    0.7: (0.9140, 0.9622, 0.9514, 0.9245), 0.8: (-0.0247, 0.1908, 0.1273, 0.0593),
    0.9: (-0.8969, -0.6044, -0.6954, -0.7752), 1.0: (-1.3726, -1.1442, -1.2208, -1.2718),
}


def chopra_load():
    t = 0.1 * np.arange(11)
    return np.where(t <= 0.6 + 1e-12, 10.0 * np.sin(np.pi * t / 0.6), 0.0)


def _chopra(method: int) -> np.ndarray:
    args = ([[CHOPRA_M]], [[CHOPRA_C]], [[CHOPRA_K]], chopra_load(), [0.0], [0.0], 0.1, 10)
    if method == 0:
        return itg.central_difference(*args).x[:, 0]
    gamma, beta = (0.5, 0.25) if method == 1 else (0.5, 1.0 / 6.0)
    return itg.newmark(*args, gamma=gamma, beta=beta).x[:, 0]


@pytest.mark.parametrize("method", [0, 1, 2], ids=["central_difference", "average", "linear"])
def test_chopra_examples(method):
    x = _chopra(method)
    expected = [CHOPRA[round(0.1 * k, 1)][method] for k in range(1, 11)]
    # Chopra tabulates 4 decimals: a half-unit of the last digit, 5e-5 in, plus round-off
    np.testing.assert_allclose(x[1:], expected, atol=6e-5)


def test_chopra_exact_by_solve_ivp():
    """The exact column of Chopra's table from the solve_ivp reference (pulse load)."""

    def p(t):
        return np.array([10.0 * np.sin(np.pi * t / 0.6) if t <= 0.6 else 0.0])

    t = 0.1 * np.arange(11)
    x = linear.solve_ivp_reference([[CHOPRA_M]], [[CHOPRA_C]], [[CHOPRA_K]], p, [0.0], [0.0],
                                   t, rtol=1e-11, atol=1e-13)[:, 0]
    # 4 printed decimals; the kink of the load at 0.6 s is hit by a step boundary only
    # approximately, which the DOP853 error control absorbs at these tolerances
    np.testing.assert_allclose(x[1:], [CHOPRA[round(v, 1)][3] for v in t[1:]], atol=6e-5)


# --------------------------------------------------------------------------- Bathe 9.1

BATHE_M = np.diag([2.0, 1.0])
BATHE_K = np.array([[6.0, -2.0], [-2.0, 4.0]])
BATHE_R = np.array([0.0, 10.0])
BATHE_CD = {1: ("0", "0.392"), 2: ("0.0307", "1.445"), 3: ("0.168", "2.834"),
            6: ("1.701", "5.257"), 12: ("1.022", "2.601")}
BATHE_EXACT = {1: ("0.0025", "0.382"), 2: ("0.0381", "1.412"), 3: ("0.176", "2.781"),
               6: ("1.657", "5.291"), 12: ("1.157", "2.489")}


def assert_printed(actual, printed) -> None:
    """Agreement to the printed digits: within half a unit of each value's last decimal."""
    for a, p in zip(np.atleast_1d(actual), printed, strict=True):
        decimals = len(p.split(".")[1]) if "." in p else 6  # an exact "0"
        assert abs(a - float(p)) <= 0.5 * 10.0**-decimals + 1e-12, (a, p)


def _bathe(method: str):
    args = (BATHE_M, np.zeros((2, 2)), BATHE_K, lambda t: BATHE_R, ZERO2, ZERO2, 0.28, 12)
    return itg.central_difference(*args) if method == "cd" else itg.newmark(*args)


def test_bathe_central_difference():
    x = _bathe("cd").x
    for step, expected in BATHE_CD.items():
        assert_printed(x[step], expected)


def test_bathe_newmark_step_6():
    # printed to 3 decimals
    assert_printed(_bathe("nm").x[6], ["1.581", "5.337"])


def test_bathe_exact_modal_and_solve_ivp():
    """Modal closed form q_i = phi_i^T R / w_i^2 (1 - cos w_i t) against solve_ivp and Bathe."""
    w, phi = linear.natural_frequencies(BATHE_M, BATHE_K)
    np.testing.assert_allclose(w**2, [2.0, 5.0], rtol=1e-12)
    steps = np.array(sorted(BATHE_EXACT))
    t = 0.28 * steps
    q = (phi.T @ BATHE_R / w**2)[None, :] * (1 - np.cos(np.outer(t, w)))
    x_modal = q @ phi.T
    x_ivp = linear.solve_ivp_reference(BATHE_M, np.zeros((2, 2)), BATHE_K,
                                       lambda s: BATHE_R, ZERO2, ZERO2, np.r_[0.0, t])[1:]
    # two exact methods: agreement far below any printed digit
    np.testing.assert_allclose(x_ivp, x_modal, atol=1e-10)
    for k, step in enumerate(steps):
        assert_printed(x_modal[k], BATHE_EXACT[step])


# --------------------------------------------------------------------------- the source's system


def test_source_and_textbook_conventions_against_spec_series():
    """Spec section 5.1 reference series (source convention), dt = 0.04 and 0.05 s."""
    spec = {  # t: (x1 src, x2 src)
        0.04: {0.04: (0.007434, 0.001647), 0.20: (0.123079, 0.022950),
               0.52: (-0.195661, -0.042472), 0.80: (0.219709, 0.046289),
               1.00: (-0.142265, -0.040228)},
        0.05: {0.05: (0.014090, 0.003138), 0.50: (-0.195136, -0.043475),
               0.80: (0.221053, 0.044845), 1.00: (-0.164159, -0.043916)},
    }
    for dt, rows in spec.items():
        n = itg.n_steps_for(dt, 1.0)
        src = itg.central_difference(M2, C2, K2, load2, ZERO2, ZERO2, dt, n, load_time="new")
        cd = itg.central_difference(M2, C2, K2, load2, ZERO2, ZERO2, dt, n)
        for t, expected in rows.items():
            k = round(t / dt)
            # the spec prints 6 decimals: half a unit is 5e-7 m
            np.testing.assert_allclose(src.x[k], expected, atol=5e-7 + 1e-12)
        # exact one-step lead (spec 2.3): x_src(t_n) = x_cd(t_n+1) from rest with F(0) = 0
        np.testing.assert_array_equal(src.x[:-1], cd.x[1:])
        assert np.all(cd.x[1] == 0.0)


def test_callable_and_sampled_load_agree():
    n = 25
    t = 0.04 * np.arange(n + 1)
    a = itg.central_difference(M2, C2, K2, load2, ZERO2, ZERO2, 0.04, n)
    b = itg.central_difference(M2, C2, K2, np.sin(W2 * t)[:, None] * F2, ZERO2, ZERO2, 0.04, n)
    np.testing.assert_array_equal(a.x, b.x)


def test_starting_step_with_initial_conditions():
    """x_-1 = x0 - dt v0 + dt^2/2 a0 (source eq. 4.26) with a0 from the equation of motion."""
    x0, v0, dt = np.array([0.01, -0.02]), np.array([0.3, 0.1]), 0.01
    h = itg.central_difference(M2, C2, K2, load2, x0, v0, dt, 3)
    a0 = np.linalg.solve(M2, load2(0.0) - C2 @ v0 - K2 @ x0)
    np.testing.assert_allclose(h.x_start, x0 - dt * v0 + dt**2 / 2 * a0, rtol=1e-14)
    # the centred velocity at t = 0 reproduces v0 to O(dt^2)
    assert np.allclose(h.velocity()[0], v0, atol=5e-3)


SPEC_RHO = {0.01: 0.98880, 0.02: 0.97765, 0.04: 0.95524, 0.05: 0.94383, 0.06: 0.93217,
            0.08: 0.93053, 0.085: 0.97150, 0.088: 0.99589, 0.0885: 0.99995, 0.08851: 1.00003,
            0.09: 1.01212, 0.095: 1.05272, 0.10: 1.09357, 0.12: 1.26537, 0.15: 1.58629,
            0.20: 2.55539}


@pytest.mark.parametrize(("dt", "rho"), list(SPEC_RHO.items()))
def test_spectral_radius_matches_spec(dt, rho):
    A = itg.central_difference_amplification(M2, C2, K2, dt)
    # 5 printed decimals
    assert itg.spectral_radius(A) == pytest.approx(rho, abs=5e-6 + 1e-12)


def test_stability_limit_independent_of_damping():
    """rho = 1 is crossed at 2/omega_max with and without damping (spec 6.3)."""
    dtc = linear.critical_time_step(M2, K2)
    assert dtc == pytest.approx(0.0885061, rel=1e-6)  # 6 printed digits
    for C in (C2, np.zeros((2, 2)), 3 * C2):
        below = itg.spectral_radius(itg.central_difference_amplification(M2, C, K2, dtc * 0.999))
        above = itg.spectral_radius(itg.central_difference_amplification(M2, C, K2, dtc * 1.001))
        assert below <= 1 + 1e-9 < above


@pytest.mark.parametrize(("ratio", "expected"), [(0.05, 0.99586), (0.10, 0.98307),
                                                 (0.20, 0.92483)])
def test_central_difference_period_error(ratio, expected):
    """Undamped SDOF: the amplification eigenvalue angle gives T_bar/T (Chopra 5.5)."""
    dt = ratio  # T_n = 1 s
    w = 2 * np.pi
    A = itg.central_difference_amplification([[1.0]], [[0.0]], [[w * w]], dt)
    z = np.linalg.eigvals(A)
    assert np.allclose(np.abs(z), 1.0, atol=1e-12)  # no amplitude decay
    w_bar = np.max(np.abs(np.angle(z))) / dt
    assert w / w_bar == pytest.approx(expected, abs=5e-6)  # 5 printed decimals
    Om = w * dt
    assert w / w_bar == pytest.approx((Om / 2) / np.arcsin(Om / 2), rel=1e-12)


def test_newmark_linear_acceleration_stability_limit():
    """Linear acceleration is stable for dt/T_n <= sqrt(3)/pi = 0.551 (Chopra 5.5)."""
    w = 2 * np.pi
    runs = {}
    for ratio in (0.54, 0.56):
        h = itg.newmark([[1.0]], [[0.0]], [[w * w]], np.zeros(2001), [1.0], [0.0], ratio, 2000,
                        gamma=0.5, beta=1 / 6)
        runs[ratio] = np.max(np.abs(h.x))
    assert runs[0.54] < 1.5  # bounded (amplitude 1 m plus the start-up phase)
    assert runs[0.56] > 1e3  # grows without bound


def _rand_system(n: int, seed: int):
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(n, n))
    M = A @ A.T + n * np.eye(n)
    B = rng.normal(size=(n, n))
    K = 100 * (B @ B.T + np.eye(n))
    D = rng.normal(size=(n, n))
    C = 0.5 * (D @ D.T)
    return M, C, K, rng


@pytest.mark.parametrize("load_time", ["current", "new"])
def test_energy_identity_is_exact(load_time):
    """Spec 6.5: the discrete energy identity holds to round-off, any n, both conventions."""
    M, C, K, rng = _rand_system(4, 7)
    dt = 0.5 * linear.critical_time_step(M, K)
    F = rng.normal(size=(301, 4))
    h = itg.central_difference(M, C, K, F, rng.normal(size=4), rng.normal(size=4), dt, 300,
                               load_time=load_time)
    eb = itg.central_difference_energy(M, C, K, h)
    # round-off of sums of ~300 terms of O(1): 1e-12 of the energy scale is generous
    assert eb.relative_residual < 1e-12
    assert np.all(np.diff(eb.dissipated) >= 0)


def test_energy_identity_on_source_system():
    n = 25
    h = itg.central_difference(M2, C2, K2, load2, ZERO2, ZERO2, 0.04, n)
    eb = itg.central_difference_energy(M2, C2, K2, h)
    # spec 6.5: residual below 6e-13 J against about 340 J of input work
    assert np.max(np.abs(eb.residual)) < 1e-11
    assert eb.work[-1] == pytest.approx(340.0, rel=0.01)


def test_convergence_orders_on_source_system():
    """Spec 6.2: textbook CD second order, source convention first, Newmark second."""
    ex = linear.harmonic_exact(M2, C2, K2, F2, W2, ZERO2, ZERO2)
    dts = [0.01, 0.005, 0.0025, 0.00125]
    errs = {"current": [], "new": [], "newmark": []}
    for dt in dts:
        n = itg.n_steps_for(dt, 1.0)
        t = dt * np.arange(n + 1)
        xe = ex.displacement(t)
        for key in ("current", "new"):
            h = itg.central_difference(M2, C2, K2, load2, ZERO2, ZERO2, dt, n, load_time=key)
            errs[key].append(np.max(np.abs(h.x - xe)))
        errs["newmark"].append(np.max(np.abs(itg.newmark(M2, C2, K2, load2, ZERO2, ZERO2, dt,
                                                         n).x - xe)))
    # spec table, 4 significant digits
    np.testing.assert_allclose(errs["current"], [4.397e-4, 1.098e-4, 2.743e-5, 6.858e-6],
                               rtol=2e-3)
    np.testing.assert_allclose(errs["new"], [2.447e-2, 1.215e-2, 6.055e-3, 3.022e-3], rtol=2e-3)
    assert errs["newmark"][0] == pytest.approx(9.996e-4, rel=2e-3)  # spec section 7
    order = {k: np.polyfit(np.log(dts), np.log(v), 1)[0] for k, v in errs.items()}
    assert order["current"] == pytest.approx(2.0, abs=0.05)
    assert order["new"] == pytest.approx(1.0, abs=0.05)
    assert order["newmark"] == pytest.approx(2.0, abs=0.05)


def test_discrete_steady_state_closed_forms():
    """Spec 6.4: CD inflates the amplitude (+4.64 % x1 at dt 0.04), Newmark deflates it."""
    X = np.abs(linear.harmonic_steady_state_amplitude(M2, C2, K2, F2, W2))
    expected = {0.04: (0.0464, 0.0439, -0.0855), 0.05: (0.0738, 0.0697, -0.1301)}
    for dt, (cd1, cd2, nm1) in expected.items():
        cd = np.abs(itg.central_difference_harmonic_amplitude(M2, C2, K2, F2, W2, dt)) / X - 1
        nm = np.abs(itg.newmark_harmonic_amplitude(M2, C2, K2, F2, W2, dt)) / X - 1
        # the spec prints percent to 2 decimals: half a unit = 5e-5
        np.testing.assert_allclose(cd, [cd1, cd2], atol=5e-5 + 1e-9)
        assert nm[0] == pytest.approx(nm1, abs=5e-5 + 1e-9)
        assert np.all(cd > 0) and np.all(nm < 0)
    # the frequencies quoted in the spec (3 decimals)
    dt = 0.04
    assert 2 / dt * np.sin(W2 * dt / 2) == pytest.approx(12.370, abs=5e-4)
    assert np.sin(W2 * dt) / dt == pytest.approx(11.986, abs=5e-4)
    assert 2 / dt * np.tan(W2 * dt / 2) == pytest.approx(12.767, abs=5e-4)


@pytest.mark.parametrize("method", ["cd", "newmark"])
def test_simulated_steady_state_matches_closed_form(method):
    dt, n = 0.04, 500  # 20 s; the transient decays as exp(-1.125 t)
    if method == "cd":
        h = itg.central_difference(M2, C2, K2, load2, ZERO2, ZERO2, dt, n)
        X = itg.central_difference_harmonic_amplitude(M2, C2, K2, F2, W2, dt)
    else:
        h = itg.newmark(M2, C2, K2, load2, ZERO2, ZERO2, dt, n)
        X = itg.newmark_harmonic_amplitude(M2, C2, K2, F2, W2, dt)
    late = h.t >= 10.0
    xp = np.imag(np.exp(1j * W2 * h.t[late])[:, None] * X[None, :])
    # remaining transient exp(-1.125 * 10) ~ 1.3e-5 of ~0.1 m
    np.testing.assert_allclose(h.x[late], xp, atol=5e-6)
    if method == "cd":  # spec 6.4: 0.15173 m and 0.033980 m
        np.testing.assert_allclose(np.abs(X), [0.15173, 0.033980], rtol=5e-5)


def test_unstable_run_grows_at_rho():
    dt = 0.1
    n = 600
    h = itg.central_difference(M2, C2, K2, load2, ZERO2, ZERO2, dt, n)
    rho = itg.spectral_radius(itg.central_difference_amplification(M2, C2, K2, dt))
    X = itg.central_difference_harmonic_amplitude(M2, C2, K2, F2, W2, dt)
    e = np.linalg.norm(h.x - np.imag(np.exp(1j * W2 * h.t)[:, None] * X[None, :]), axis=1)
    # once the parasitic root dominates, the free part grows by rho per step
    assert (e[-1] / e[-101]) ** (1 / 100) == pytest.approx(rho, rel=1e-6)
    assert np.max(np.abs(h.x)) > 1e10


def test_overflow_is_returned_not_raised():
    with np.errstate(all="raise"):
        h = itg.central_difference(M2, C2, K2, load2, ZERO2, ZERO2, 0.2, 3000)
    assert not np.all(np.isfinite(h.x))


def test_bad_arguments():
    with pytest.raises(ValueError, match="load_time"):
        itg.central_difference(M2, C2, K2, load2, ZERO2, ZERO2, 0.04, 2, load_time="late")
    with pytest.raises(ValueError, match="x0"):
        itg.central_difference(M2, C2, K2, load2, [0.0], ZERO2, 0.04, 2)
    with pytest.raises(ValueError, match="K must be"):
        itg.central_difference(M2, C2, np.eye(3), load2, ZERO2, ZERO2, 0.04, 2)
    with pytest.raises(ValueError, match="load samples"):
        itg.central_difference(M2, C2, K2, np.zeros((3, 2)), ZERO2, ZERO2, 0.04, 5)
    with pytest.raises(ValueError, match="dt"):
        itg.newmark(M2, C2, K2, load2, ZERO2, ZERO2, 0.0, 2)
    with pytest.raises(ValueError, match="dt"):
        itg.n_steps_for(-1.0, 1.0)
    assert itg.n_steps_for(0.04, 1.0) == 25  # 1/0.04 = 25.000000000000004
    assert itg.n_steps_for(0.1, 0.3) == 3  # 0.3/0.1 = 2.9999999999999996
