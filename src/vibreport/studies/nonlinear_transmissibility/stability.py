"""Floquet stability of the multi-harmonic paths, their bifurcations, the attractors the time
domain finds, the asymmetric branch, a 1/3-subharmonic search and the AFT convergence.

Consumes ``solved`` from :func:`.multi_harmonic.paths` (``{(m, n, damper, P, H): (problem,
path)}``); every function is vectorized over a path's points and takes its sizes from its
arguments.

Stability method per path: Hill's method (:func:`vibreport.numerics.hill.floquet_from_coefficients`,
even-harmonic block of the symmetric orbit) where its truncation is resolved
(``partner_gap < gap_tol``), otherwise the exponential-midpoint monodromy along the same
orbit (:func:`vibreport.numerics.hill.floquet_discrete`); both are computed, so their
agreement is a column.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from vibreport.numerics import fold_continuation as fc
from vibreport.numerics import harmonic_balance as hb
from vibreport.numerics import hb_full, hill

__all__ = ["aft_convergence", "asymmetric_branch", "attractors", "backbone_amplitude", "bifurcations", "cusp_tables",
           "path_stability", "stability_check", "stability_tables", "subharmonic_search"]


def _discrete(prob, q, w, steps):
    """Discrete-monodromy |mu|max, its error estimate (steps against steps/2, 2nd order) and
    the critical multiplier itself (complex)."""
    mu = hill.floquet_discrete(prob.M, prob.force, q, prob.orders, w, steps=steps)
    j = np.argmax(np.abs(mu), axis=1)
    crit = mu[np.arange(len(mu)), j]
    a = np.abs(crit)
    b = np.max(np.abs(hill.floquet_discrete(prob.M, prob.force, q, prob.orders, w,
                                            steps=max(steps // 2, 2))), 1)
    return a, np.abs(a - b) / 3.0, crit


def path_stability(solved: dict, *, gap_tol: float = 1e-6, factor: float = 2.0,
                   discrete_steps: int = 256, hill_for=None) -> tuple[pd.DataFrame, dict]:
    """Floquet stability at every point of every path.

    Hill's method where it is run and resolved; elsewhere the discrete monodromy along the same
    orbit (with its error estimate ``mu_err`` from ``discrete_steps`` against half as many).
    ``hill_for``: the harmonic counts on which Hill's method runs (default: all). A path on
    which Hill's truncation is unresolved at every one of four probe points (a spiky ``f_v``: a
    damper power well below one) uses the discrete monodromy. The discrete monodromy is also
    evaluated at the probe points of Hill paths (column ``mu_max_discrete``, else NaN): the
    cross-check.
    Returns the table (``n_harmonics, m, n, damper, P_N, w_rad_s, f_Hz, X_1_m, mu_max`` (clipped
    to [1e-300, 1e300]), ``mu_err`` (discrete: the step-halving estimate; Hill: ``partner_gap x
    mu``), ``growth_rate_per_s`` (``ln(mu_max)/T``: the largest Floquet exponent's real part),
    ``method, stable,
    stable_det`` (the continuation's det-sign label), ``mu_crit_re/im_discrete`` (0 on Hill
    points)), every value finite, with the probe cross-check in :func:`stability_check` (Hill
    against discrete), and the Floquet objects by key (for :func:`bifurcations`).
    Cost: Hill ``points x (2(2K+1))^3`` with ``K`` from the orbit; discrete ``1.5 points x steps``.
    """
    rows, fls, checks = [], {}, []
    for key, (prob, p) in solved.items():
        m, n, damper, P, H = key
        npt = len(p.w)
        probe = np.unique(np.linspace(0, npt - 1, min(npt, 4)).astype(int))
        mu_h = np.full(npt, np.nan)
        gap = np.full(npt, np.inf)
        if hill_for is None or H in hill_for:
            fp = hill.floquet_from_coefficients(prob.M, prob.force, p.q[probe], prob.orders,
                                                p.w[probe], N=prob.N, factor=factor)
            if np.any(fp.partner_gap < gap_tol):
                fl = hill.floquet_from_coefficients(prob.M, prob.force, p.q, prob.orders, p.w,
                                                    N=prob.N, factor=factor)
                mu_h, gap = fl.max_abs_multiplier, fl.partner_gap
                fls[key] = fl
        use_h = gap < gap_tol
        mu_d = np.full(npt, np.nan)
        crit = np.full(npt, np.nan + 0j)
        err = np.zeros(npt)
        need = np.nonzero(~use_h)[0]
        check = np.union1d(need, probe)
        if len(check):
            d, e, cr = _discrete(prob, p.q[check], p.w[check], discrete_steps)
            mu_d[check], err[check], crit[check] = d, e, cr
        mu = np.clip(np.where(use_h, mu_h, mu_d), 1e-300, 1e300)  # finite for the CSV
        # error column: Richardson estimate (discrete) or the Hill truncation indicator
        err = np.where(use_h, np.where(np.isfinite(gap), gap, 0.0) * mu, err)
        for i in probe:
            if use_h[i] and np.isfinite(mu_d[i]):
                checks.append({"n_harmonics": H, "m": m, "n": n, "damper": damper, "P_N": P,
                               "w_rad_s": float(p.w[i]), "mu_max_hill": float(mu_h[i]),
                               "mu_max_discrete": float(mu_d[i]),
                               "rel_diff": float(mu_h[i] / mu_d[i] - 1)})
        crit = np.where(use_h, 0.0, np.nan_to_num(crit, nan=0.0))
        rows.append(pd.DataFrame({
            "n_harmonics": H, "m": m, "n": n, "damper": damper, "P_N": P, "w_rad_s": p.w,
            "f_Hz": p.w / (2 * math.pi), "X_1_m": p.amplitude(1), "mu_max": mu, "mu_err": err,
            "growth_rate_per_s": np.log(mu) * p.w / (2 * math.pi),
            "method": np.where(use_h, "Hill", "discrete monodromy"), "stable": mu < 1.0,
            "stable_det": p.stable, "mu_crit_re_discrete": crit.real,
            "mu_crit_im_discrete": crit.imag}))
    df = pd.concat(rows, ignore_index=True)
    df.attrs["check"] = checks  # plain rows (pandas copies attrs with every selection)
    return df, fls


def stability_check(stab: pd.DataFrame) -> pd.DataFrame:
    """The probe cross-check of :func:`path_stability` (Hill against the discrete monodromy)."""
    return pd.DataFrame(stab.attrs.get("check", []),
                        columns=["n_harmonics", "m", "n", "damper", "P_N", "w_rad_s",
                                 "mu_max_hill", "mu_max_discrete", "rel_diff"])


def _refine_crossing(prob, p, i, steps, factor):
    """Bisection in ``w`` between path points ``i, i+1`` on the sign of Hill's largest real
    part (Newton at fixed ``w`` from the nearer point); None if the bracket is not monotone
    or a solve fails."""
    lo, hi = float(p.w[i]), float(p.w[i + 1])
    q_lo, q_hi = p.q[i], p.q[i + 1]

    def sgn(q, w):
        f = hill.floquet_from_coefficients(prob.M, prob.force, q[None], prob.orders, [w],
                                           N=prob.N, factor=factor)
        return np.sign(np.max(f.exponents.real))

    s_lo = sgn(q_lo, lo)
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        q, ok = hb.newton_fixed(prob, 0.5 * (q_lo + q_hi), mid)
        if not ok:
            return None
        if sgn(q, mid) == s_lo:
            lo, q_lo = mid, q
        else:
            hi, q_hi = mid, q
    qm = 0.5 * (q_lo + q_hi)
    return 0.5 * (lo + hi), float(np.hypot(qm[0], qm[1]))


def bifurcations(solved: dict, fls: dict, stab: pd.DataFrame | None = None, *,
                 refine_steps: int = 10, factor: float = 2.0) -> pd.DataFrame:
    """Every change of stability on every path, named (fold, symmetry breaking, period
    doubling, Neimark-Sacker). Folds are placed by :func:`fold_continuation.path_folds` (exact);
    the other kinds by ``refine_steps`` bisections in ``w`` on the sign of Hill's largest real
    part (bracket / 2^steps; 0: interpolation between the two path points, ``w_lo, w_hi``).
    For paths without Hill data the crossings of ``mu_max`` through 1 in ``stab`` are named from
    the discrete monodromy's critical multiplier on the unstable side (real > 0: fold if the
    path turns, else symmetry breaking; real < 0: period doubling; complex: Neimark-Sacker)."""
    rows = []
    for key, (prob, p) in solved.items():
        m, n, damper, P, H = key
        base = {"n_harmonics": H, "m": m, "n": n, "damper": damper, "P_N": P}
        folds = None
        if key in fls:
            bif = hill.classify_path(fls[key], p.w)
        else:
            bif = []
            if stab is not None:
                s = stab[(stab.n_harmonics == H) & (stab.m == m) & (stab.n == n)
                         & (stab.damper == damper) & (stab.P_N == P)]
                st = s.stable.to_numpy()
                cr = s.mu_crit_re_discrete.to_numpy() + 1j * s.mu_crit_im_discrete.to_numpy()
                dw = np.diff(p.w)
                for i in np.nonzero(st[:-1] != st[1:])[0]:
                    u = i if not st[i] else i + 1  # the unstable side's critical multiplier
                    mu = cr[u]
                    lo, hi = max(i - 2, 0), min(i + 2, len(dw) - 1)
                    turning = bool(np.any(np.sign(dw[lo:hi + 1]) != np.sign(dw[lo])))
                    if abs(mu.imag) > 1e-6 * abs(mu):
                        kind = "Neimark-Sacker"
                    elif mu.real < 0:
                        kind = "period doubling"
                    elif turning:
                        kind = "fold"
                    else:  # mu -> +1 without a turn, on a symmetric branch
                        kind = "symmetry breaking"
                    bif.append({"kind": kind, "index": int(i),
                                "w": float(0.5 * (p.w[i] + p.w[i + 1])), "multiplier": mu,
                                "to_unstable": bool(st[i] and not st[i + 1])})
        for b in bif:
            i = b["index"]
            w = b["w"]
            X1 = float(np.interp(0.5, [0, 1], p.amplitude(1)[i:i + 2]))
            method = "interpolated"
            if b["kind"] == "fold":
                if folds is None:
                    folds = fc.path_folds(prob, p)
                if len(folds):
                    j = int(np.argmin(np.abs(folds["index"].to_numpy() - i)))
                    w, X1 = float(folds.w_rad_s.iloc[j]), float(folds.X_1_m.iloc[j])
                    method = "extended system" if folds.converged.iloc[j] else "path point"
            elif refine_steps > 0 and key in fls:
                r = _refine_crossing(prob, p, i, refine_steps, factor)
                if r is not None:
                    w, X1 = r
                    method = f"bisection ({refine_steps} steps)"
            mu = b["multiplier"]
            rows.append({**base, "kind": b["kind"], "w_rad_s": w, "f_Hz": w / (2 * math.pi),
                         "X_1_m": X1, "w_lo": float(min(p.w[i], p.w[i + 1])),
                         "w_hi": float(max(p.w[i], p.w[i + 1])),
                         "multiplier_re": float(np.real(mu)), "multiplier_im": float(np.imag(mu)),
                         "to_unstable": b["to_unstable"], "located_by": method})
    return pd.DataFrame(rows, columns=["n_harmonics", "m", "n", "damper", "P_N", "kind", "w_rad_s",
                                       "f_Hz", "X_1_m", "w_lo", "w_hi", "multiplier_re",
                                       "multiplier_im", "to_unstable", "located_by"])


def _state0(q, orders, w):
    return float(q[0::2].sum()), float(w * (orders * q[1::2]).sum())


def attractors(solved: dict, systems: dict, omegas, *, eps_rel: float, H=None,
               max_periods: int = 3000, perturb: float = 1e-6, factor: float = 2.0,
               gap_tol: float = 1e-6) -> pd.DataFrame:
    """The time-domain attractor reached from the symmetric HB solution (perturbed) at each
    ``w`` in ``omegas`` on each path of ``H`` harmonics (default: the largest per case).

    ``systems``: ``{(m, n, damper): PowerLawSystem}`` (the elements for the compiled run);
    ``eps_rel``: the time domain's damper regularization (``eps = eps_rel X_1 w`` for ``n < 1``).
    Columns: the case, ``w_rad_s, f_Hz, X_1_hb_m``, Hill's ``mu_max`` and ``stable`` at that
    point, and the attractor's ``kind, period, mean_offset_m, X_pp_m, X_1_m, TR_1, TR_pk,
    growth, periods`` (X_1 and TR_1: first harmonics at ``w`` over the attractor's periods).
    Cost: at most ``max_periods`` compiled periods per point.
    """
    Hmax = {}
    for (m, n, d, P, h) in solved:
        Hmax[(m, n, d, P)] = max(Hmax.get((m, n, d, P), 0), h)
    rows = []
    for key, (prob, p) in solved.items():
        m, n, d, P, h = key
        if (H is None and h != Hmax[(m, n, d, P)]) or (H is not None and h != H):
            continue
        s = systems[(m, n, d)]
        for w in omegas:
            if not p.w.min() <= w <= p.w.max():
                continue
            i = int(np.argmin(np.abs(p.w - w)))
            q, ok = hb.newton_fixed(prob, p.q[i], float(w))
            if not ok:
                continue
            X1 = float(np.hypot(q[0], q[1]))
            fl = hill.floquet_from_coefficients(prob.M, prob.force, q[None], prob.orders, [w],
                                                N=prob.N, factor=factor)
            mu_d = float(np.max(np.abs(hill.floquet_discrete(prob.M, prob.force, q[None],
                                                             prob.orders, [w]))))
            use_h = fl.partner_gap[0] < gap_tol
            mu = float(fl.max_abs_multiplier[0]) if use_h else mu_d
            x0, v0 = _state0(q, prob.orders, w)
            a = hill.classify_attractor(s.M, s.k_m, s.m, s.c_n, s.n, P, float(w), x0, v0,
                                        eps=eps_rel * X1 * w if s.n < 1 else 0.0, X_scale=X1,
                                        perturb=perturb, max_periods=max_periods)
            rows.append({"n_harmonics": h, "m": m, "n": n, "damper": d, "P_N": P,
                         "w_rad_s": float(w), "f_Hz": w / (2 * math.pi), "X_1_hb_m": X1,
                         "mu_max": mu, "stable": mu < 1.0,
                         "method": "Hill" if use_h else "discrete monodromy", "attractor": a.kind, "period": a.period,
                         "mean_offset_m": a.mean_offset, "X_pp_m": a.X_pp, "X_1_m": a.X_1,
                         "TR_1": a.TR_1, "TR_pk": a.TR_pk, "growth": a.growth,
                         "periods": a.periods, "x_end": a.x0, "v_end": a.v0})
    return pd.DataFrame(rows)


def _full_problem(sys_, P, H, N, eps_v=0.0, base: int = 1):
    """Full-harmonic problem of the power-law oscillator forced at harmonic ``base`` of the
    fundamental (``base = 3``: a 1/3 subharmonic's fundamental)."""
    force = hb.PowerLawPair(sys_.k_m, sys_.m, 0.0, sys_.c_n, sys_.n, eps_v)
    size = 2 * H + 1

    def fext(w):
        f = np.zeros(size)
        f[2 * base] = P
        return f

    return hb_full.FullProblem(M=sys_.M, force=force, H=H, N=N, fext=fext,
                               dfext=lambda w: np.zeros(size), scale=P)


def _coefficients(x, H):
    """``(a_0, a_1, b_1, ...)`` of one sampled period ``x`` (N samples)."""
    N = len(x)
    X = np.fft.rfft(x) / N
    out = np.empty(2 * H + 1)
    out[0] = X[0].real
    out[1::2] = 2 * X[1:H + 1].real
    out[2::2] = -2 * X[1:H + 1].imag
    return out


def asymmetric_branch(sys_, P: float, w_start: float, x0: float, v0: float, *, H: int, N: int,
                      w_range: tuple[float, float], eps_v: float = 0.0, ds_max: float = 0.05,
                      max_steps: int = 1500, factor: float = 2.0) -> pd.DataFrame:
    """The asymmetric period-1 branch through the time-domain orbit at ``w_start``.

    Branch switching through the attractor: the asymmetric orbit the time domain settled on
    (state ``x0, v0`` at a period start, from :func:`attractors`) is sampled over one period,
    its mean and ``H`` harmonics start a full-harmonic Newton, and the branch is continued
    down to ``w_range[0]`` and up to ``w_range[1]`` (where it ends on the symmetric branch at
    the symmetry-breaking points, its mean offset going to zero, or turns; a branch that closes
    on itself stops there, ``closed``). Hill's method in the full basis gives its stability and
    its bifurcations (``out.attrs["bifurcations"]``: period doubling where a multiplier leaves
    through -1, folds). Columns ``w_rad_s, f_Hz, X_1_m, mean_m, X_2_m, mu_max, stable,
    direction, closed``.
    """
    sub = 4 * N
    S = hill._periods(x0, v0, 1, sub, 1.0 / sys_.M, sys_.k_m, sys_.m, sys_.c_n, sys_.n, eps_v, P,
                      w_start, 1e-10, 1e-15, max(abs(x0), 1e-300))
    q0 = _coefficients(S[:-1, 0], H)
    prob = _full_problem(sys_, P, H, N, eps_v)
    q, ok = hb_full.newton_full(prob, q0, w_start)
    if not ok:
        return pd.DataFrame(columns=["w_rad_s", "f_Hz", "X_1_m", "mean_m", "X_2_m", "mu_max",
                                     "stable", "direction", "closed"])
    parts, bifs = [], []
    for direction, w_end in (("down", w_range[0]), ("up", w_range[1])):
        if parts and bool(parts[-1].closed.iloc[0]):
            break  # a closed branch: one direction went round it
        try:
            p = hb_full.continue_full(prob, q, w_start, w_end, q_scale=float(np.hypot(q[1], q[2])),
                                      ds_max=ds_max, max_steps=max_steps)
        except RuntimeError:
            continue
        qi = hb_full.interleaved(p.q)
        fl = hill.floquet_from_coefficients(sys_.M, prob.force, qi, np.arange(H + 1), p.w, N=N,
                                            symmetric=False, factor=factor)
        for b in hill.classify_path(fl, p.w):
            i = b["index"]
            bifs.append({"kind": b["kind"], "w_rad_s": b["w"], "f_Hz": b["w"] / (2 * math.pi),
                         "X_1_m": float(p.amplitude(1)[i]), "mean_m": float(p.mean[i]),
                         "multiplier_re": float(np.real(b["multiplier"])),
                         "multiplier_im": float(np.imag(b["multiplier"])),
                         "to_unstable": b["to_unstable"], "direction": direction})
        parts.append(pd.DataFrame({"w_rad_s": p.w, "f_Hz": p.w / (2 * math.pi),
                                   "X_1_m": p.amplitude(1), "mean_m": p.mean,
                                   "X_2_m": p.amplitude(2), "mu_max": fl.max_abs_multiplier,
                                   "stable": fl.stable, "direction": direction,
                                   "closed": p.closed}))
    out = pd.concat(parts, ignore_index=True) if parts else pd.DataFrame(
        columns=["w_rad_s", "f_Hz", "X_1_m", "mean_m", "X_2_m", "mu_max", "stable", "direction",
                 "closed"])
    out.attrs["bifurcations"] = bifs  # plain rows: period doubling etc. on the branch
    return out


def backbone_amplitude(sys_, w_free: float) -> float:
    """Amplitude at which the single-harmonic backbone frequency is ``w_free`` (rad/s), for a
    starting guess of a free (subharmonic) oscillation; NaN for a linear spring."""
    from vibreport.numerics import power_law as pl

    if sys_.m == 1.0:
        return math.nan
    kap = float(pl.kappa(sys_.m, "harmonic_balance"))
    return float((sys_.M * w_free**2 / (kap * sys_.k_m)) ** (1.0 / (sys_.m - 1.0)))


def subharmonic_search(sys_, P: float, omegas, *, H: int, N: int, amplitudes,
                       eps_v: float = 0.0, factor: float = 2.0) -> pd.DataFrame:
    """Search for a 1/3 subharmonic: at each forcing frequency ``w`` in ``omegas``, Newton on the
    full-harmonic balance with fundamental ``w/3`` (forcing at harmonic 3), started from a
    subharmonic of each amplitude in ``amplitudes`` (m) on top of the forced response. A solution
    is subharmonic (``found``) if its ``w/3`` component exceeds 1e-6 of the forced one; the
    stability of every converged solution by Hill (full basis, fundamental ``w/3``, multiplier
    per ``3T``). Starts without a converged solution give no row. Columns ``w_rad_s, f_Hz,
    start_amplitude_m, found, X_sub_m, X_forced_m, mu_max, stable``. Cost: ``len(omegas) x len(amplitudes)`` Newton solves.
    """
    prob = _full_problem(sys_, P, H, N, eps_v, base=3)
    rows = []
    for w in omegas:
        Om = w / 3.0
        for A in amplitudes:
            q0 = np.zeros(2 * H + 1)
            q0[2] = A
            q0[6] = -P / max(sys_.M * w * w, 1e-300)
            try:
                q, ok = hb_full.newton_full(prob, q0, Om)
            except np.linalg.LinAlgError:
                ok = False
            if not ok or not np.all(np.isfinite(q)):
                continue  # no solution from this start
            Xs = float(np.hypot(q[1], q[2]))
            Xf = float(np.hypot(q[5], q[6]))
            found = bool(Xs > 1e-6 * max(Xf, 1e-300))
            fl = hill.floquet_from_coefficients(sys_.M, prob.force, hb_full.interleaved(q),
                                                np.arange(H + 1), [Om], N=N, symmetric=False,
                                                factor=factor)
            rows.append({"w_rad_s": float(w), "f_Hz": w / (2 * math.pi), "start_amplitude_m": A,
                         "found": found, "X_sub_m": Xs, "X_forced_m": Xf,
                         "mu_max": float(fl.max_abs_multiplier[0]), "stable": bool(fl.stable[0])})
    return pd.DataFrame(rows, columns=["w_rad_s", "f_Hz", "start_amplitude_m", "found", "X_sub_m",
                                       "X_forced_m", "mu_max", "stable"])


def aft_convergence(prob: hb.HBProblem, path: hb.HBPath, samples, *, points: int = 5) -> pd.DataFrame:
    """X_1 and X_pp at ``points`` path points (evenly spread in the point index) for each AFT
    sample count in ``samples``, relative to the largest count. Columns ``N, w_rad_s, X_1_m,
    X_pp_m, err_X_1, err_X_pp, converged``. Cost: ``len(samples) x points`` Newton solves."""
    idx = np.unique(np.linspace(0, len(path.w) - 1, points).astype(int))
    ref_N = max(samples)
    rows = []
    for N in sorted(samples):
        if N < 4 * (2 * prob.H - 1) + 2:
            continue  # too few samples for the highest harmonic
        pr_ = hb.HBProblem(M=prob.M, P=prob.P, force=prob.force, H=prob.H, N=int(N))
        for i in idx:
            q, ok = hb.newton_fixed(pr_, path.q[i], float(path.w[i]))
            one = hb.HBPath(np.array([path.w[i]]), q[None, :], np.array([True]), np.array([1.0]),
                            0, True)
            rows.append({"N": int(N), "w_rad_s": float(path.w[i]),
                         "X_1_m": float(one.amplitude(1)[0]),
                         "X_pp_m": float(one.peak_to_peak()[0]), "converged": ok})
    df = pd.DataFrame(rows)
    ref = df[ref_N == df.N].set_index("w_rad_s")
    df["err_X_1"] = df.X_1_m / df.w_rad_s.map(ref.X_1_m) - 1
    df["err_X_pp"] = df.X_pp_m / df.w_rad_s.map(ref.X_pp_m) - 1
    return df


def _on_branches(branches, w, X1, mean, rel=1e-4):
    """Whether ``(w, X_1, mean)`` lies on one of the computed branches (same state there)."""
    for b in branches:
        if not len(b) or not b.w_rad_s.min() <= w <= b.w_rad_s.max():
            continue
        d = np.abs(b.w_rad_s.to_numpy() - w) / w + np.abs(b.X_1_m.to_numpy() / X1 - 1) \
            + np.abs(b.mean_m.to_numpy() - mean) / X1
        if np.min(d) < 50 * rel:
            return True
    return False


def _branch_from_probe(inp, prob, p, s, P, h, w_probe, w_range, known):
    """The asymmetric branch through the period-1 asymmetric attractor at ``w_probe`` (time
    domain from the perturbed symmetric solution), None if the attractor is of another kind,
    the branch is already among ``known``, or nothing converges."""
    i = int(np.argmin(np.abs(p.w - w_probe)))
    q, ok = hb.newton_fixed(prob, p.q[i], w_probe)
    if not ok:
        return None
    X1 = float(np.hypot(q[0], q[1]))
    x0, v0 = _state0(q, prob.orders, w_probe)
    eps_v = inp.time_domain.regularization_rel * X1 * w_probe if s.n < 1 else 0.0
    a = hill.classify_attractor(s.M, s.k_m, s.m, s.c_n, s.n, P, w_probe, x0, v0, eps=eps_v,
                                X_scale=X1)
    if a.kind != "period-1 asymmetric":
        return None
    xs = hill._periods(a.x0, a.v0, 1, 4 * prob.N, 1.0 / s.M, s.k_m, s.m, s.c_n, s.n, eps_v, P,
                       w_probe, 1e-10, 1e-15, X1)[:-1, 0]
    c1 = 2 * np.mean(xs * np.exp(-2j * np.pi * np.arange(len(xs)) / len(xs)))
    if _on_branches(known, w_probe, abs(c1), float(np.mean(xs))):
        return None
    try:
        one = asymmetric_branch(s, P, w_probe, a.x0, a.v0, H=h, N=inp.multi_harmonic.aft_samples,
                                w_range=w_range, eps_v=eps_v)
    except (np.linalg.LinAlgError, RuntimeError):
        return None
    return one if len(one) else None


def stability_tables(inp, solved: dict, *, hill_for=None, refine_steps: int = 10,
                     sub_factors=(0.6, 0.8, 1.0, 1.2, 1.4), sub_H: int = 9, sub_N: int = 128,
                     aft_samples=(128, 256, 512, 2048), branch: bool = True,
                     branch_probe=(0.05, 0.95)) -> dict:
    """Every stability table for the page from the config and :func:`.multi_harmonic.paths`.

    ``mh_stability`` (every path point), ``mh_stability_check`` (Hill against the discrete
    monodromy at probe points), ``mh_bifurcations``, ``mh_attractors`` (at
    ``multi_harmonic.td_check_omega``), ``mh_asymmetric_branch`` (branch switching at every
    symmetry breaking toward instability on the largest harmonic count: the time domain from the
    symmetric solution at the fractions ``branch_probe`` of the unstable interval; where it settles on
    a period-1 asymmetric orbit, that branch is continued), ``mh_asymmetric_bifurcations``
    (period doubling, folds on those branches), ``mh_subharmonic`` (forcing ``sub_factors`` times
    ``3 w_n0``, starts from the backbone amplitude at ``w/3`` times 0.5, 1, 2; cubic-type springs
    only) and ``aft_convergence`` (the largest harmonic count of each case).
    """
    from .transmissibility import system

    stab, fls = path_stability(solved, hill_for=hill_for)
    bif = bifurcations(solved, fls, stab, refine_steps=refine_steps)
    systems = {(c.m, c.n, str(c.damper)): system(inp, c.m, c.n, c.damper)
               for c in inp.multi_harmonic.cases}
    att = attractors(solved, systems, inp.multi_harmonic.td_check_omega,
                     eps_rel=inp.time_domain.regularization_rel)
    out = {"mh_stability": stab, "mh_stability_check": stability_check(stab),
           "mh_bifurcations": bif, "mh_attractors": att}
    br, brb = [], []
    if branch:
        for key, (prob, p) in solved.items():
            m, n, d, P, h = key
            if key not in fls or h != max(k[4] for k in solved if k[:4] == key[:4]):
                continue
            s = systems[(m, n, d)]
            case = next(c for c in inp.multi_harmonic.cases
                        if (c.m, c.n, str(c.damper), c.P) == (m, n, d, P))
            b = bif[(bif.m == m) & (bif.n == n) & (bif.damper == d) & (bif.P_N == P)
                    & (bif.n_harmonics == h)].reset_index(drop=True)
            for j in np.nonzero((b.kind == "symmetry breaking") & b.to_unstable)[0]:
                w_sb = float(b.w_rad_s[j])
                nxt = float(b.w_rad_s[j + 1]) if j + 1 < len(b) else float(case.omega[1])
                for frac in np.atleast_1d(branch_probe):
                    w_probe = w_sb + float(frac) * (nxt - w_sb)
                    one = _branch_from_probe(inp, prob, p, s, P, h, w_probe, case.omega, br)
                    if one is None:
                        continue
                    tag = {"m": m, "n": n, "P_N": P, "n_harmonics": h, "w_start_rad_s": w_probe}
                    brb += [{**tag, **r} for r in one.attrs.get("bifurcations", [])]
                    for k_, v_ in reversed(tag.items()):
                        one.insert(0, k_, v_)
                    br.append(one)
    br = pd.concat(br, ignore_index=True) if br else pd.DataFrame()
    out["mh_asymmetric_bifurcations"] = pd.DataFrame(brb)
    out["mh_asymmetric_branch"] = br
    subs = []
    for c in inp.multi_harmonic.cases:
        s = systems[(c.m, c.n, str(c.damper))]
        if s.m == 1.0:
            continue
        for f in sub_factors:
            w = 3 * f * inp.w_n0
            A = backbone_amplitude(s, w / 3)
            d = subharmonic_search(s, c.P, [w], H=sub_H, N=sub_N,
                                   amplitudes=[0.5 * A, A, 2 * A])
            d.insert(0, "m", c.m)
            d.insert(1, "n", c.n)
            d.insert(2, "P_N", c.P)
            subs.append(d)
    out["mh_subharmonic"] = pd.concat(subs, ignore_index=True) if subs else pd.DataFrame()
    conv = []
    Hmax = {}
    for (m, n, d, P, h) in solved:
        Hmax[(m, n, d, P)] = max(Hmax.get((m, n, d, P), 0), h)
    for key, (prob, p) in solved.items():
        if key[4] != Hmax[key[:4]]:
            continue
        df = aft_convergence(prob, p, aft_samples)
        df.insert(0, "m", key[0])
        df.insert(1, "n", key[1])
        df.insert(2, "n_harmonics", key[4])
        conv.append(df)
    out["aft_convergence"] = pd.concat(conv, ignore_index=True) if conv else pd.DataFrame()
    return out


def cusp_tables(solved: dict, *, H=None, c_factors=(0.25, 0.5, 1.0, 2.0, 4.0, 8.0),
                P_min_rel: float = 1e-3) -> dict:
    """The fold curve in (w, P) down to the cusp and the jump-free boundary in (P, c).

    For each case with folds on its ``H``-harmonic path (default: the largest), every upper fold
    (one per jump: the primary resonance and each superharmonic one) is continued in ``P``
    (:func:`fold_continuation.fold_curve`) through its cusp and back along the other fold
    (``fold_w_rad_s`` names the jump). ``cusp_boundary``: ``P_cusp`` at ``c_factors`` times the
    case's damper coefficient by the exact power-law scaling (one computed cusp per jump);
    ``cusp.c_jump_free``: the damper coefficient above which the case's own force has that jump
    no more (the largest over the jumps frees the whole path). Returns ``fold_curve``
    (``m, n, P_N, w_rad_s, f_Hz, X_1_m``), ``cusp`` (one row per case) and ``cusp_boundary``.
    Cost: ~25 curve points x ~4 Newton iterations x 6 AFT Jacobians per jump.
    """
    curves, cusps, bounds = [], [], []
    Hmax = {}
    for k in solved:
        Hmax[k[:4]] = max(Hmax.get(k[:4], 0), k[4])
    for key, (prob, p) in solved.items():
        m, n, d, P, h = key
        if h != (Hmax[key[:4]] if H is None else H):
            continue
        f = fc.path_folds(prob, p)
        f = f[f.converged]
        if not len(f):
            continue  # no fold: no jump at this force, nothing to continue
        # the damper coefficient of the case, from its force law: f at unit velocity
        f1, _, _ = prob.force(np.zeros(1), np.ones(1))
        c_n = float(np.ravel(f1)[0])
        b = fc.cusp_exponent(m, n)
        for _, row in f[f.kind == "upper"].iterrows():  # one jump (resonance) per upper fold
            i = int(row["index"])
            fp = fc.locate_fold(prob, p.q[i], float(p.w[i]))
            if not fp.converged:
                continue
            curve, cusp = fc.fold_curve(prob, fp, P_min=P_min_rel * P)
            tag = {"m": m, "n": n, "damper": d, "n_harmonics": h, "fold_w_rad_s": fp.w}
            curves.append(curve.assign(**tag))
            if cusp is None or not (math.isfinite(cusp["P_N"]) and cusp["P_N"] > 0):
                continue  # no cusp at a positive force on this fold curve
            c_free = (c_n * (P / cusp["P_N"]) ** (1.0 / -b) if math.isfinite(b) and b != 0
                      else math.nan)
            if not (isinstance(c_free, float) and math.isfinite(c_free)):
                continue
            cusps.append({**tag, "P_N": P, **{f"cusp_{k_}": v for k_, v in cusp.items()},
                          "c_n": c_n, "exponent_b": b, "c_jump_free": c_free})
            for cf in c_factors:
                bounds.append({**tag, "c_n": c_n * cf, "c_factor": cf,
                               "P_cusp_N": float(fc.cusp_scaling(cusp["P_N"], c_n, c_n * cf,
                                                                 m, n))})
    return {"fold_curve": pd.concat(curves, ignore_index=True) if curves else pd.DataFrame(),
            "cusp": pd.DataFrame(cusps), "cusp_boundary": pd.DataFrame(bounds)}
