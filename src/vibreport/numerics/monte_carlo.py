"""Time-domain Monte Carlo of a primary mass with a (non-)linear TMD under Gaussian force.

Model (state ``y = [x1, x1', x_r, x_r']``, ``x_r = x2 - x1``)::

    M x1'' + C x1' + K x1 = F(t) + k x_r + f_D(x_r')
    m (x1'' + x_r'') + k x_r + f_D(x_r') = 0
    f_D(v) = c v (linear) | c v|v| (V^2) | F_r sgn(v), sticking while |force| <= F_r

**Force synthesis** (spectral representation, Shinozuka & Deodatis 1991, via FFT):
a flat one-sided PSD ``S_F = 1`` (N^2 s/rad) on ``(omega_lo, omega_hi]``, period
``P = n_steps dt``, ``d_omega = 2 pi/P``, ``X_k = (N/2) sqrt(d_omega) (a_k + i b_k)``
with ``a_k, b_k ~ N(0, 1)``: exactly Gaussian with variance ``omega_hi - omega_lo``.
Forces of other levels are scaled copies (common random numbers). The random
numbers depend only on the seed and the frequency bins, so halving ``dt`` samples
the *same* continuous force (clean time-step studies).

**Integrator**: second-order Strang splitting with exact sub-flows. The linear
part (spring, primary damping, linear dashpot, force with first-order hold) is
the exact discretisation ``y <- Phi y + G0 F_n + G1 F_{n+1}``. The damper
changes only the velocities, with the momentum ``M x1' + m x2'`` conserved:

* V^2: ``v_r <- v_r/(1 + (c/m_red) |v_r| h)`` (exact);
* friction: ``v_r <- sgn(v_r) max(|v_r| - F_r h/m_red, 0)`` (exact: the friction
  force decelerates ``v_r`` at ``F_r/m_red`` until it is zero and then holds it:
  sticking whenever the other forces over the step need less than ``F_r``),

with ``m_red = m M/(m + M)`` and ``x1' <- x1' - m/(M+m) dv_r``. Since the damper
never changes positions, consecutive half steps merge and the recorded positions
equal those of ``D(h/2) L(h) D(h/2)`` exactly.

The kernel is compiled with numba, runs samples in parallel (``prange`` over
chunks of lanes) and interleaves ``LANES`` samples per thread so that the
step-to-step dependency chain does not bound the speed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit, prange
from scipy import linalg, stats

__all__ = [
    "DAMPER_CODES",
    "LANES",
    "LaneStats",
    "Primary",
    "TmdSpec",
    "discretize",
    "mean_ci",
    "sample_steps",
    "simulate",
    "synthesize_unit_forces",
]

#: numeric codes of the damper laws in the kernel
DAMPER_CODES = {"none": 0, "linear": 0, "v2": 1, "friction": 2}
#: samples interleaved per thread
LANES = 16
#: sub-steps of a friction step with a stick/slip event
FRICTION_SUBSTEPS = 16


@dataclass(frozen=True)
class Primary:
    """Primary (generalised) SDOF: mass ``M`` kg, stiffness ``K`` N/m, damping ``C`` N s/m."""

    M: float
    K: float
    C: float

    @property
    def Omega(self) -> float:
        """Natural circular frequency ``sqrt(K/M)``, rad/s."""
        return float(np.sqrt(self.K / self.M))


@dataclass(frozen=True)
class TmdSpec:
    """A TMD: ``kind`` in none/linear/v2/friction, mass ``m`` kg, stiffness ``k`` N/m.

    ``p`` is the damper parameter: ``c`` in N s/m (linear), ``c`` in N/(m/s)^2 (V^2)
    or ``F_r`` in N (friction); ignored for ``none``.
    """

    kind: str
    m: float = 0.0
    k: float = 0.0
    p: float = 0.0


def system_matrices(primary: Primary, tmd: TmdSpec) -> tuple[np.ndarray, np.ndarray]:
    """Continuous ``A`` (4x4) and ``b`` (4) of the linear part; linear dashpot included."""
    M, K, C = primary.M, primary.K, primary.C
    A = np.zeros((4, 4))
    b = np.zeros(4)
    A[0, 1] = 1.0
    A[1, 0], A[1, 1] = -K / M, -C / M
    b[1] = 1.0 / M
    if tmd.kind != "none":
        m, k = tmd.m, tmd.k
        c = tmd.p if tmd.kind == "linear" else 0.0
        A[1, 2], A[1, 3] = k / M, c / M
        A[2, 3] = 1.0
        A[3, 0], A[3, 1] = K / M, C / M
        A[3, 2], A[3, 3] = -k / M - k / m, -c / M - c / m
        b[3] = -1.0 / M
    return A, b


def discretize(primary: Primary, tmd: TmdSpec, dt: float):
    """Exact first-order-hold discretisation ``y <- Phi y + G0 F_n + G1 F_{n+1}``."""
    A, b = system_matrices(primary, tmd)
    Z = np.zeros((6, 6))
    Z[:4, :4] = A * dt
    Z[:4, 4] = b * dt
    Z[4, 5] = 1.0
    E = linalg.expm(Z)
    Phi = E[:4, :4].copy()
    G1 = E[:4, 5].copy()
    G0 = E[:4, 4] - G1
    return Phi, G0, G1


#: samples whose random numbers are drawn (and skipped) at a time by ``rows=``
_SKIP_CHUNK = 256


def synthesize_unit_forces(n_samples: int, n_steps: int, dt: float, omega_lo: float,
                           omega_hi: float, seed, rows: tuple[int, int] | None = None
                           ) -> np.ndarray:
    """Gaussian forces with one-sided PSD 1 N^2 s/rad on ``(omega_lo, omega_hi]``.

    Returns an array ``(n_samples, n_steps + 1)`` of ``F(n dt)``, ``n = 0..n_steps``
    (period ``n_steps dt``; the last value repeats the first). ``seed`` goes to
    :func:`numpy.random.default_rng`; the draws depend only on it and on the
    number of bins in the band, not on ``dt``.

    ``rows=(a, b)`` returns only samples ``a..b-1`` of the same set, bit for bit
    (a shard of the Monte Carlo): sample ``i`` takes the ``i``-th block of ``2 nb``
    normals of the one stream, so the blocks before ``a`` are drawn and dropped
    (in chunks, without holding them). The forces of a sample therefore do not
    depend on how the samples are split into shards.
    """
    P = n_steps * dt
    d_omega = 2 * np.pi / P
    k_lo = int(np.floor(omega_lo / d_omega)) + 1
    k_hi = int(np.floor(omega_hi / d_omega + 1e-9))
    if k_hi >= n_steps // 2:
        raise ValueError("force band above the Nyquist frequency; reduce dt")
    rng = np.random.default_rng(seed)
    nb = k_hi - k_lo + 1
    a, b = (0, n_samples) if rows is None else (int(rows[0]), int(rows[1]))
    if not 0 <= a <= b <= n_samples:
        raise ValueError(f"rows {rows} outside 0..{n_samples}")
    for start in range(0, a, _SKIP_CHUNK):  # the samples of earlier shards: same stream
        rng.standard_normal((min(_SKIP_CHUNK, a - start), 2, nb))
    n_samples = b - a
    ab = rng.standard_normal((n_samples, 2, nb))
    X = np.zeros((n_samples, n_steps // 2 + 1), dtype=complex)
    X[:, k_lo:k_hi + 1] = (n_steps / 2) * np.sqrt(d_omega) * (ab[:, 0] + 1j * ab[:, 1])
    F = np.empty((n_samples, n_steps + 1))
    F[:, :n_steps] = np.fft.irfft(X, n=n_steps, axis=1)
    F[:, n_steps] = F[:, 0]
    return F


def _stick_maps(primary: Primary, tmd: TmdSpec, dt: float):
    """Locked-TMD map and the friction-free relative acceleration (friction sticking).

    While the friction TMD sticks, ``x_r`` is frozen and ``(x1, x1')`` follows the
    primary with mass ``M + m`` (exact first-order-hold map ``lock``, columns
    ``Phi | G0 | G1``). The force needed to keep it stuck is ``m_red |g|`` with
    ``g = -(F - C x1' - K x1 + k x_r)/M - k x_r/m`` (``gcoef = [dg/dF, dg/dx1,
    dg/dx1', dg/dx_r]``); sticking ends when it exceeds ``F_r``.
    """
    Ml = primary.M + tmd.m
    Z = np.zeros((4, 4))
    Z[0, 1] = dt
    Z[1, 0], Z[1, 1], Z[1, 2] = -primary.K / Ml * dt, -primary.C / Ml * dt, dt / Ml
    Z[2, 3] = 1.0
    E = linalg.expm(Z)
    lock = np.zeros((2, 4))
    lock[:, :2] = E[:2, :2]
    lock[:, 3] = E[:2, 3]
    lock[:, 2] = E[:2, 2] - E[:2, 3]
    M, m = primary.M, tmd.m
    gcoef = np.array([-1 / M, primary.K / M, primary.C / M, -tmd.k / M - tmd.k / m])
    return lock, gcoef


@njit(cache=True, parallel=True)
def _kernel(phi, g0, g1, forces, lane_sample, lane_scale, lane_beta, code, mfrac, n_warm,
            out):  # pragma: no cover - compiled
    """Linear and V^2 dampers; damper half steps merged (positions as Strang)."""
    n_lanes = lane_sample.shape[0]
    n_steps = forces.shape[1] - 1
    n_chunks = (n_lanes + LANES - 1) // LANES
    p00, p01, p02, p03 = phi[0, 0], phi[0, 1], phi[0, 2], phi[0, 3]
    p10, p11, p12, p13 = phi[1, 0], phi[1, 1], phi[1, 2], phi[1, 3]
    p20, p21, p22, p23 = phi[2, 0], phi[2, 1], phi[2, 2], phi[2, 3]
    p30, p31, p32, p33 = phi[3, 0], phi[3, 1], phi[3, 2], phi[3, 3]
    a0, a1, a2, a3 = g0[0], g0[1], g0[2], g0[3]
    b0, b1, b2, b3 = g1[0], g1[1], g1[2], g1[3]
    for ci in prange(n_chunks):
        lo = ci * LANES
        x1 = np.zeros(LANES)
        v1 = np.zeros(LANES)
        xr = np.zeros(LANES)
        vr = np.zeros(LANES)
        sc = np.zeros(LANES)
        bt = np.zeros(LANES)
        smp = np.zeros(LANES, dtype=np.int64)
        acc = np.zeros((5, LANES))
        for j in range(LANES):
            lane = min(lo + j, n_lanes - 1)
            sc[j] = lane_scale[lane]
            bt[j] = lane_beta[lane]
            smp[j] = lane_sample[lane]
        for n in range(n_steps):
            rec = n >= n_warm
            for j in range(LANES):
                fa = sc[j] * forces[smp[j], n]
                fb = sc[j] * forces[smp[j], n + 1]
                y0, y1, y2, y3 = x1[j], v1[j], xr[j], vr[j]
                z0 = p00 * y0 + p01 * y1 + p02 * y2 + p03 * y3 + a0 * fa + b0 * fb
                z1 = p10 * y0 + p11 * y1 + p12 * y2 + p13 * y3 + a1 * fa + b1 * fb
                z2 = p20 * y0 + p21 * y1 + p22 * y2 + p23 * y3 + a2 * fa + b2 * fb
                z3 = p30 * y0 + p31 * y1 + p32 * y2 + p33 * y3 + a3 * fa + b3 * fb
                if code == 1:  # V^2 sub-flow over dt (two merged half steps), exact
                    w = z3 / (1.0 + bt[j] * abs(z3))
                    z1 -= mfrac * (w - z3)
                    z3 = w
                x1[j], v1[j], xr[j], vr[j] = z0, z1, z2, z3
                if rec:
                    _record(acc, j, z0, z2)
        _store(out, acc, lo, n_lanes)


@njit(cache=True, inline="always")
def _record(acc, j, x1, xr):  # pragma: no cover - compiled
    acc[0, j] = max(acc[0, j], abs(x1))
    acc[1, j] = max(acc[1, j], abs(xr))
    acc[2, j] += x1
    acc[3, j] += x1 * x1
    acc[4, j] += xr * xr


@njit(cache=True)
def _store(out, acc, lo, n_lanes):  # pragma: no cover - compiled
    for j in range(acc.shape[1]):
        if lo + j < n_lanes:
            for q in range(5):
                out[lo + j, q] = acc[q, j]


@njit(cache=True, inline="always")
def _kick(v1, vr, dv, mfrac):  # pragma: no cover - compiled
    """Exact friction sub-flow: |v_r| drops by dv (not below 0); momentum conserved."""
    av = abs(vr) - dv
    w = 0.0
    if av > 0.0:
        w = av if vr > 0.0 else -av
    return v1 - mfrac * (w - vr), w, av <= 0.0


@njit(cache=True, inline="always")
def _friction_step(P, G0, G1, Lk, e, y0, y1, y2, y3, stuck, fa, fb, thr, h, mfrac):
    """One step of length h: locked flow while stuck, else Strang D(h/2) L(h) D(h/2).

    Returns the new state, the new stick flag and whether a stick/slip event
    (a clipped kick or the end of sticking) happened in the step.
    """  # pragma: no cover - compiled
    c1 = False
    if not stuck:
        dv = 0.5 * thr * h
        c1 = abs(y3) <= dv
        if c1:
            # the relative velocity reaches zero in the first half kick: stick if friction
            # can hold the TMD, else slip on in the direction of the demand g with the
            # rest of the impulse (friction acts at full force from the start of a slip)
            g = e[0] * fa + e[1] * y0 + e[2] * y1 + e[3] * y2
            if abs(g) <= thr:
                y1 += mfrac * y3
                y3 = 0.0
                stuck = True
            else:
                w = -(dv - abs(y3)) * (1.0 if g > 0.0 else -1.0)
                y1 -= mfrac * (w - y3)
                y3 = w
        else:
            y1, y3, _ = _kick(y1, y3, dv, mfrac)
    if stuck:
        z0 = Lk[0, 0] * y0 + Lk[0, 1] * y1 + Lk[0, 2] * fa + Lk[0, 3] * fb
        z1 = Lk[1, 0] * y0 + Lk[1, 1] * y1 + Lk[1, 2] * fa + Lk[1, 3] * fb
        g = e[0] * fb + e[1] * z0 + e[2] * z1 + e[3] * y2
        if abs(g) > thr:
            return z0, z1, y2, 0.0, False, True
        return z0, z1, y2, 0.0, True, c1
    z0 = P[0, 0] * y0 + P[0, 1] * y1 + P[0, 2] * y2 + P[0, 3] * y3 + G0[0] * fa + G1[0] * fb
    z1 = P[1, 0] * y0 + P[1, 1] * y1 + P[1, 2] * y2 + P[1, 3] * y3 + G0[1] * fa + G1[1] * fb
    z2 = P[2, 0] * y0 + P[2, 1] * y1 + P[2, 2] * y2 + P[2, 3] * y3 + G0[2] * fa + G1[2] * fb
    z3 = P[3, 0] * y0 + P[3, 1] * y1 + P[3, 2] * y2 + P[3, 3] * y3 + G0[3] * fa + G1[3] * fb
    z1, z3, c2 = _kick(z1, z3, 0.5 * thr * h, mfrac)
    now_stuck = False
    if c2:
        g = e[0] * fb + e[1] * z0 + e[2] * z1 + e[3] * z2
        now_stuck = abs(g) <= thr
    return z0, z1, z2, z3, now_stuck, c1 or c2


@njit(cache=True, parallel=True)
def _kernel_friction(P, G0, G1, Lk, Ps, G0s, G1s, Lks, e, n_sub, forces, lane_sample,
                     lane_scale, lane_thr, mfrac, dt, n_warm, out):  # pragma: no cover
    """Friction damper with stick-slip.

    Slip steps use Strang splitting with exact sub-flows; sticking steps use the
    exact locked map. A step with a stick/slip event is redone with ``n_sub``
    sub-steps (force interpolated linearly), which locates the transition to
    ``dt/n_sub``.
    """
    n_lanes = lane_sample.shape[0]
    n_steps = forces.shape[1] - 1
    n_chunks = (n_lanes + LANES - 1) // LANES
    hs = dt / n_sub
    for ci in prange(n_chunks):
        lo = ci * LANES
        y = np.zeros((4, LANES))
        stuck = np.zeros(LANES, dtype=np.bool_)
        acc = np.zeros((5, LANES))
        sc = np.zeros(LANES)
        th = np.zeros(LANES)
        smp = np.zeros(LANES, dtype=np.int64)
        for j in range(LANES):
            lane = min(lo + j, n_lanes - 1)
            sc[j], smp[j], th[j] = lane_scale[lane], lane_sample[lane], lane_thr[lane]
        for n in range(n_steps):
            rec = n >= n_warm
            for j in range(LANES):
                thr = th[j]
                fa = sc[j] * forces[smp[j], n]
                fb = sc[j] * forces[smp[j], n + 1]
                z0, z1, z2, z3, st, ev = _friction_step(P, G0, G1, Lk, e, y[0, j], y[1, j],
                                                        y[2, j], y[3, j], stuck[j], fa, fb,
                                                        thr, dt, mfrac)
                if ev:
                    z0, z1, z2, z3, st = y[0, j], y[1, j], y[2, j], y[3, j], stuck[j]
                    for i in range(n_sub):
                        f0 = fa + (fb - fa) * i / n_sub
                        f1 = fa + (fb - fa) * (i + 1) / n_sub
                        z0, z1, z2, z3, st, _ = _friction_step(Ps, G0s, G1s, Lks, e, z0, z1,
                                                               z2, z3, st, f0, f1, thr, hs,
                                                               mfrac)
                y[0, j], y[1, j], y[2, j], y[3, j] = z0, z1, z2, z3
                stuck[j] = st
                if rec:
                    _record(acc, j, z0, z2)
        _store(out, acc, lo, n_lanes)


@dataclass(frozen=True)
class LaneStats:
    """Per-lane statistics of the recorded part of each sample (arrays of length n_lanes).

    Attributes
    ----------
    max_x1, max_xr : ndarray
        Sample maxima of ``|x1|`` and ``|x_r|``, m.
    sigma_1 : ndarray
        Standard deviation of ``x1`` over the record, m.
    sigma_r : ndarray
        rms of ``x_r`` over the record, m.
    n_steps : int
        Integration steps per sample (warm-up included).
    """

    max_x1: np.ndarray
    max_xr: np.ndarray
    sigma_1: np.ndarray
    sigma_r: np.ndarray
    n_steps: int


def sample_steps(n_lanes: int, n_steps: int) -> int:
    """Cost of a run in sample-steps."""
    return int(n_lanes) * int(n_steps)


def simulate(primary: Primary, tmd: TmdSpec, forces: np.ndarray, dt: float, n_warm: int,
             lane_sample: np.ndarray | None = None,
             lane_scale: np.ndarray | None = None,
             lane_p: np.ndarray | None = None) -> LaneStats:
    """Integrate every lane (a sample index and a force scale) and return its statistics.

    Parameters
    ----------
    primary, tmd : Primary, TmdSpec
        The system; ``tmd.kind == "none"`` simulates the primary alone.
    forces : (n_samples, n_steps + 1) array
        Unit forces from :func:`synthesize_unit_forces`, N per unit scale.
    dt : float
        Time step, s.
    n_warm : int
        Steps discarded before recording.
    lane_sample, lane_scale : arrays, optional
        Sample index and force factor of each lane (default: every sample once,
        scale 1).
    lane_p : array, optional
        Damper parameter (``C`` or ``F_r``) per lane for V^2 and friction
        (default: ``tmd.p`` everywhere); used for parameter scans.
    """
    n_samples, n1 = forces.shape
    n_steps = n1 - 1
    if lane_sample is None:
        lane_sample = np.arange(n_samples)
    lane_sample = np.ascontiguousarray(lane_sample, dtype=np.int64)
    lane_scale = (np.ones(lane_sample.shape[0]) if lane_scale is None
                  else np.ascontiguousarray(lane_scale, dtype=float))
    Phi, G0, G1 = discretize(primary, tmd, dt)
    code = DAMPER_CODES[tmd.kind]
    n_lanes = lane_sample.shape[0]
    lane_p = np.full(n_lanes, tmd.p) if lane_p is None else np.asarray(lane_p, dtype=float)
    out = np.zeros((n_lanes, 5))
    forces = np.ascontiguousarray(forces)
    if code == 2:
        m_red = tmd.m * primary.M / (tmd.m + primary.M)
        thr = np.ascontiguousarray(lane_p / m_red)  # friction deceleration of v_r, m/s^2
        lock, gcoef = _stick_maps(primary, tmd, dt)
        Ps, G0s, G1s = discretize(primary, tmd, dt / FRICTION_SUBSTEPS)
        locks, _ = _stick_maps(primary, tmd, dt / FRICTION_SUBSTEPS)
        _kernel_friction(Phi, G0, G1, lock, Ps, G0s, G1s, locks, gcoef, FRICTION_SUBSTEPS,
                         forces, lane_sample, lane_scale, thr, tmd.m / (tmd.m + primary.M), dt,
                         int(n_warm), out)
    else:
        beta, mfrac = np.zeros(n_lanes), 0.0
        if code == 1:
            m_red = tmd.m * primary.M / (tmd.m + primary.M)
            beta = np.ascontiguousarray(lane_p * dt / m_red)
            mfrac = tmd.m / (tmd.m + primary.M)
        _kernel(Phi, G0, G1, forces, lane_sample, lane_scale, beta, code, mfrac, int(n_warm), out)
    n_rec = n_steps - n_warm
    mean1 = out[:, 2] / n_rec
    var1 = np.maximum(out[:, 3] / n_rec - mean1**2, 0.0)
    return LaneStats(out[:, 0], out[:, 1], np.sqrt(var1), np.sqrt(out[:, 4] / n_rec), n_steps)


def mean_ci(values: np.ndarray, confidence: float = 0.95) -> tuple[float, float]:
    """Sample mean and the half-width of its Student-t confidence interval."""
    values = np.asarray(values, dtype=float)
    n = values.size
    if n < 2:
        raise ValueError("a confidence interval needs at least 2 samples")
    t = stats.t.ppf(0.5 + confidence / 2, n - 1)
    return float(values.mean()), float(t * values.std(ddof=1) / np.sqrt(n))
