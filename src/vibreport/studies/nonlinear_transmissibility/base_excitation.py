"""Base (road) excitation of the power-law suspension in the ride band (issue 24).

The body (mass ``M``, absolute displacement ``x``) rides on the power-law spring and damper
over a road ``y(t)``; with the spring deflection ``z = x - y``::

    M z'' + F_d(z') + F_s(z) = -M y''            (no gravity: the source's reading)
    M x'' = -(F_s(z) + F_d(z'))                   (body acceleration)

With gravity (option ``g``) the spring carries the weight: the static deflection is
``x_s = (M g / k_m)^(1/m)`` (``k_m x_s^m = M g``) and the motion ``u = z + x_s`` about it obeys
``M u'' + F_d(u') + F_s(u - x_s) + M g = -M y''``, an asymmetric force (tangent stiffness
``m k_m x_s^(m-1)`` at rest): the harmonic balance then needs the mean and even harmonics
(:mod:`vibreport.numerics.hb_full`).

Harmonic road ``y = Y sin(w t)``: displacement transmissibility ``|x_1|/Y`` (first harmonic
of the body), body-acceleration ratios (peak and r.m.s. over ``w^2 Y``; the first harmonic of
the acceleration equals the displacement one by the equation of motion, which is checked),
suspension travel (half peak-to-peak of ``z``, and its mean), and the Floquet stability of
each orbit (:func:`vibreport.numerics.hill.floquet_discrete`).

Random road (ISO 8608 class, speed ``v``): a time-domain run on one realisation (compiled
RK4, two record lengths, the first discarded as transient), the body acceleration weighted by
ISO 2631-1 ``W_k`` in the frequency domain (the record is periodic), giving ``a_w``, the
comfort band, the travel r.m.s. and maximum. For a linear suspension the same ``a_w`` follows
exactly from the realisation's spectrum (:func:`linear_road_aw`), a check of the integrator.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from numba import njit

from vibreport.numerics import hb_full, hill, iso2631, iso8608
from vibreport.numerics import power_law as pl
from vibreport.numerics.harmonic_balance import PowerLawPair

__all__ = ["base_problem", "base_tables", "compare_designs", "design_systems",
           "harmonic_transmissibility", "linear_road_aw", "linear_transmissibility",
           "road_response", "secant_frequency", "start_solution", "static_point"]


def static_point(sys: pl.PowerLawSystem, g: float) -> dict:
    """Static operating point under the weight ``M g``: deflection, tangent stiffness, frequency."""
    xs = (sys.M * g / sys.k_m) ** (1.0 / sys.m)
    kt = sys.m * sys.k_m * xs ** (sys.m - 1)
    wt = math.sqrt(kt / sys.M)
    return {"x_s_m": xs, "k_t_N_m": kt, "w_t_rad_s": wt, "f_t_Hz": wt / (2 * math.pi)}


def secant_frequency(sys: pl.PowerLawSystem, X: float) -> float:
    """``sqrt(k_m X^(m-1)/M)`` (rad/s): the frequency of the spring's secant stiffness at ``X``."""
    return math.sqrt(sys.k_m * max(X, 1e-300) ** (sys.m - 1) / sys.M)


def base_problem(sys: pl.PowerLawSystem, Y: float, H: int, N: int, *, g: float | None = None,
                 reg_rel: float = 1e-4, w_ref: float | None = None, eps_factor: float = 1.0):
    """The full-harmonic problem of the deflection about rest for the road ``Y sin(w t)``.

    Powers below one are regularized as in the study's time domain: ``eps_v = reg_rel Y w_ref``
    (``w_ref``: if not given, the secant natural frequency at the road amplitude,
    ``sqrt(k_m Y^(m-1)/M)``, a frequency for every power ``m``; ``sqrt(k_m/M)`` is one only
    for ``m = 1``, and for the cubic design it made ``eps_v`` 7 mm/s, above the ride-band
    velocities), ``eps_x = reg_rel Y``; ``eps_factor`` scales ``eps_v`` (the homotopy of
    :func:`start_solution`). Returns ``(problem, x_s)`` (``x_s = 0`` without gravity).
    """
    xs = static_point(sys, g)["x_s_m"] if g else 0.0
    Mg = sys.M * g if g else 0.0
    wr = secant_frequency(sys, Y) if w_ref is None else w_ref
    # the spring about the static point x_s with the preload M g, and the damper
    force = PowerLawPair(sys.k_m, sys.m, reg_rel * Y if sys.m < 1 else 0.0, sys.c_n, sys.n,
                         eps_factor * reg_rel * Y * wr if sys.n < 1 else 0.0, x_s=xs, f_0=Mg)
    size = 2 * H + 1

    def fext(w):
        f = np.zeros(size)
        f[2] = sys.M * w * w * Y  # sin(tau) column of -M y''
        return f

    def dfext(w):
        f = np.zeros(size)
        f[2] = 2 * sys.M * w * Y
        return f

    return hb_full.FullProblem(M=sys.M, force=force, H=H, N=N, fext=fext, dfext=dfext,
                               scale=max(sys.M * wr * wr * Y, 1e-300)), xs


def start_solution(sys: pl.PowerLawSystem, prob, Y: float, H: int, N: int, w: float, *,
                   g: float | None, reg_rel: float):
    """The harmonic-balance solution at ``w`` that starts the road continuation.

    Newton from rest; if that fails (a damper power below one is stiff near zero velocity,
    and at a low road frequency the relative velocity is of the order of ``eps_v``), by a
    homotopy in the regularization: solved with ``eps_v`` 10^4, 10^3, ... 10 times larger,
    each from the last, then at the problem's own. ``RuntimeError`` if no step converges.
    """
    q, ok = hb_full.newton_full(prob, np.zeros(prob.size), w)
    if ok or sys.n >= 1:
        if not ok:
            raise RuntimeError(f"no harmonic-balance solution at the start w = {w}")
        return q
    q = np.zeros(prob.size)
    for f in (1e4, 1e3, 1e2, 1e1):
        step, _ = base_problem(sys, Y, H, N, g=g, reg_rel=reg_rel, eps_factor=f)
        q, ok = hb_full.newton_full(step, q, w)
        if not ok:
            raise RuntimeError(f"no harmonic-balance solution at the start w = {w} "
                               f"(regularization homotopy, eps_v x {f:g})")
    q, ok = hb_full.newton_full(prob, q, w)
    if not ok:
        raise RuntimeError(f"no harmonic-balance solution at the start w = {w}")
    return q


def linear_transmissibility(M: float, k: float, c: float, w) -> np.ndarray:
    """``|x/y|`` of the linear suspension, ``|k + i c w| / |k - M w^2 + i c w|``."""
    w = np.asarray(w, float)
    return np.abs((k + 1j * c * w) / (k - M * w * w + 1j * c * w))


def harmonic_transmissibility(sys: pl.PowerLawSystem, Y: float, w_lo: float, w_hi: float, *,
                              H: int = 8, N: int = 256, g: float | None = None,
                              reg_rel: float = 1e-4, ds: float = 0.02, ds_max: float = 0.05,
                              max_steps: int = 2000, stability_steps: int = 512,
                              label: str = "") -> pd.DataFrame:
    """Road ``Y sin(w t)`` from ``w_lo`` to ``w_hi`` (rad/s) by continued harmonic balance.

    One row per path point (a fold shows as ``w`` turning back): ``w_rad_s, f_Hz,
    T_disp_1`` (body ``|x_1|/Y``), ``T_acc_1`` (``|a_1|/(w^2 Y)``: equal to ``T_disp_1`` by the
    equation of motion), ``T_acc_pk`` (``max|a|/(w^2 Y)``), ``T_acc_rms`` (``rms a /
    (w^2 Y/sqrt 2)``), ``travel_m`` (half peak-to-peak of ``z``), ``travel_mean_m`` (mean of
    ``z`` about rest), ``past_free_length`` (``g`` given: the spring's deflection changes sign
    somewhere on the orbit), ``max_abs_multiplier``, ``stable``. Cost: the continuation (about
    ``10^2`` points, each a few ``(2H+1)^2 N`` Newton steps) plus ``points x stability_steps``
    2x2 products.
    """
    prob, xs = base_problem(sys, Y, H, N, g=g, reg_rel=reg_rel)
    q0 = start_solution(sys, prob, Y, H, N, w_lo, g=g, reg_rel=reg_rel)
    p = hb_full.continue_full(prob, q0, w_lo, w_hi, q_scale=max(Y, 1e-300),
                              ds=ds, ds_max=ds_max, max_steps=max_steps)
    qi = hb_full.interleaved(p.q)
    orders = np.arange(H + 1)
    u, v = hill.orbit_samples(qi, orders, p.w, N)
    f, _, _ = prob.force(u, v)
    a = -np.asarray(f) / sys.M  # body acceleration
    tau = 2 * np.pi * np.arange(N) / N
    a1 = 2 / N * np.abs(a @ np.exp(-1j * tau))
    wY = p.w**2 * Y
    x1 = np.hypot(p.q[:, 1], p.q[:, 2] + Y)  # x = z + y, y = Y sin
    mu = hill.floquet_discrete(sys.M, prob.force, qi, orders, p.w, steps=stability_steps)
    amu = np.max(np.abs(mu), axis=1)
    z = u - xs
    return pd.DataFrame({
        "design": label, "m": sys.m, "n": sys.n, "c_n": sys.c_n, "gravity": bool(g),
        "Y_m": Y, "w_rad_s": p.w, "f_Hz": p.w / (2 * math.pi), "T_disp_1": x1 / Y,
        "T_acc_1": a1 / wY, "T_acc_pk": np.max(np.abs(a), axis=1) / wY,
        "T_acc_rms": np.sqrt(np.mean(a * a, axis=1)) / (wY / math.sqrt(2)),
        "travel_m": 0.5 * (u.max(axis=1) - u.min(axis=1)), "travel_mean_m": p.q[:, 0],
        "past_free_length": (np.max(z, axis=1) > 0) if g else False,
        "max_abs_multiplier": amu, "stable": amu < 1.0, "complete": p.complete})


# --------------------------------------------------------------------------- random road


@njit(cache=True)
def _rk4_road(y, yd, fs, nsub, Mi, k, m, c, n, eps, x_s, Mg, x0, v0):
    """Deflection ``u`` (about rest) on the sampled road; returns u, u', body acceleration."""
    nt = len(y)
    h = 1.0 / fs / nsub
    out = np.empty((nt, 3))
    u, w = x0, v0

    def acc(u, w, ydd_free):
        z = u - x_s
        fs_ = k * z if m == 1.0 else k * math.copysign(abs(z) ** m, z)
        if n == 1.0:
            fd = c * w
        elif eps > 0.0:
            fd = c * w * (w * w + eps * eps) ** (0.5 * (n - 1.0))
        else:
            fd = c * math.copysign(abs(w) ** n, w)
        return fs_ + Mg + fd

    for i in range(nt):
        # absolute body: x = u + y; M x'' = -f(u, u')  =>  u'' = -f/M - y''; use x, x' as state
        f = acc(u, w, 0.0)
        out[i, 0], out[i, 1], out[i, 2] = u, w, -f * Mi
        if i == nt - 1:
            break
        y0, y1 = y[i], y[i + 1]
        d0, d1 = yd[i], yd[i + 1]
        X, V = u + y0, w + d0  # absolute state
        for s in range(nsub):
            a0 = s / nsub
            am = (s + 0.5) / nsub
            a1 = (s + 1.0) / nsub
            ya, ym, yb = y0 + a0 * (y1 - y0), y0 + am * (y1 - y0), y0 + a1 * (y1 - y0)
            da, dm, db = d0 + a0 * (d1 - d0), d0 + am * (d1 - d0), d0 + a1 * (d1 - d0)
            k1x, k1v = V, -acc(X - ya, V - da, 0.0) * Mi
            k2x, k2v = V + 0.5 * h * k1v, -acc(X + 0.5 * h * k1x - ym, V + 0.5 * h * k1v - dm, 0.0) * Mi
            k3x, k3v = V + 0.5 * h * k2v, -acc(X + 0.5 * h * k2x - ym, V + 0.5 * h * k2v - dm, 0.0) * Mi
            k4x, k4v = V + h * k3v, -acc(X + h * k3x - yb, V + h * k3v - db, 0.0) * Mi
            X += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x)
            V += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        u, w = X - y1, V - d1
    return out


def _road(road_class, v, f_lo, f_hi, duration, fs, seed):
    rng = np.random.default_rng(seed)
    t, fk, wk, y, yd = iso8608.realisation(v, iso8608.class_gd0(road_class), f_lo, f_hi,
                                           duration, fs, rng)
    return t, fk, wk, y[0], yd[0]


def _weighted(a, fs):
    A = np.fft.rfft(a)
    f = np.fft.rfftfreq(len(a), 1.0 / fs)
    return np.fft.irfft(A * iso2631.W_K.response(f), len(a))


def road_response(sys: pl.PowerLawSystem, *, road_class: str, v: float, f_lo: float,
                  f_hi: float, duration: float, fs: float, seed: int, g: float | None = None,
                  reg_rel: float = 1e-4, h_max: float | None = None) -> dict:
    """ISO 2631-1 ``a_w`` of the body on one ISO 8608 realisation, by time integration.

    The realisation (periodic, ``duration`` s at ``fs`` Hz, band ``[f_lo, f_hi]`` Hz, seeded)
    is driven twice; the second pass is measured. RK4 substeps per sample keep
    ``h |lambda| <= 1`` for the stiffest rate the damper and spring reach (``h_max`` caps the
    step). Returns ``a_w_m_s2``, ``comfort_band``, ``a_rms_m_s2``, ``crest_factor``,
    ``travel_rms_m``, ``travel_max_m`` (deflection change about rest), ``transient`` (relative
    change of ``a_w`` between the two passes: the transient and period-to-period drift left),
    ``substeps``. Cost: ``2 duration fs substeps`` compiled RK4 steps.
    """
    _t, _fk, _wk, y, yd = _road(road_class, v, f_lo, f_hi, duration, fs, seed)
    xs = static_point(sys, g)["x_s_m"] if g else 0.0
    Mg = sys.M * g if g else 0.0
    # rates: damper c n eps^(n-1)/M (regularized) or c/M; spring from a deflection bound
    y_rms = float(np.std(y))
    vd_rms = float(np.std(yd))
    eps = reg_rel * max(vd_rms, 1e-300) if sys.n < 1 else 0.0
    zb = xs + 10 * y_rms
    kt = sys.m * sys.k_m * zb ** (sys.m - 1) if sys.m >= 1 else sys.m * sys.k_m * max(reg_rel * y_rms, 1e-300) ** (sys.m - 1)
    vb = eps if sys.n < 1 else 10 * vd_rms
    ct = sys.n * sys.c_n * max(vb, 1e-300) ** (sys.n - 1)
    lam = ct / sys.M + math.sqrt(kt / sys.M)
    h = 1.0 / lam if h_max is None else min(1.0 / lam, h_max)
    nsub = max(1, math.ceil(1.0 / (fs * h)))
    yy, dd = np.r_[y, y], np.r_[yd, yd]
    out = _rk4_road(yy, dd, fs, nsub, 1.0 / sys.M, sys.k_m, sys.m, sys.c_n, sys.n, eps, xs, Mg,
                    0.0, 0.0)
    nrec = len(y)
    if not np.all(np.isfinite(out)):
        raise FloatingPointError("road response diverged")
    aw = [iso2631.weighted_rms(_weighted(out[i * nrec:(i + 1) * nrec, 2], fs)) for i in (0, 1)]
    a2 = out[nrec:, 2]
    awt = _weighted(a2, fs)
    z = out[nrec:, 0]
    return {"a_w_m_s2": aw[1], "comfort_band": iso2631.comfort_band(aw[1]),
            "a_rms_m_s2": float(np.sqrt(np.mean(a2 * a2))),
            "crest_factor": iso2631.crest_factor(awt), "travel_rms_m": float(np.std(z)),
            "travel_max_m": float(np.max(np.abs(z - z.mean()))), "travel_mean_m": float(z.mean()),
            "transient": abs(aw[1] / aw[0] - 1) if aw[0] > 0 else math.nan, "substeps": nsub,
            "road_rms_m": y_rms}


def linear_road_aw(M: float, k: float, c: float, *, road_class: str, v: float, f_lo: float,
                   f_hi: float, duration: float, fs: float, seed: int) -> float:
    """``a_w`` of a linear suspension on the same realisation, from its spectrum (exact for the
    periodic record): ``sum_k |W_k(f_k) (2 pi f_k)^2 T(f_k)|^2 A_k^2 / 2``."""
    _t, _fk, _wk, y, _yd = _road(road_class, v, f_lo, f_hi, duration, fs, seed)
    Y = np.fft.rfft(y) / len(y) * 2
    f = np.fft.rfftfreq(len(y), 1.0 / fs)
    w = 2 * np.pi * f
    H = (k + 1j * c * w) / (k - M * w * w + 1j * c * w)
    A = np.abs(iso2631.W_K.response(f) * w * w * H * Y)
    return float(np.sqrt(np.sum(A[1:] ** 2) / 2))


def compare_designs(systems: dict, *, Y: float, w_lo: float, w_hi: float, road: dict,
                    g: float | None = None, H: int = 8, N: int = 256, reg_rel: float = 1e-4,
                    stop_key: str = "nonlinear_transmissibility.base_excitation"
                    ) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Harmonic transmissibility and ride (``a_w``) of each named design ``{label: system}``.

    ``road``: keyword arguments of :func:`road_response` (``road_class, v, f_lo, f_hi,
    duration, fs, seed``). Returns ``(harmonic rows, ride rows)``; the ride table has one row per
    design with ``rank`` (1 = lowest ``a_w``), the peak ``T_disp_1`` over the harmonic path and
    the frequency where it occurs (rad/s and Hz); ``peak_at_window_edge``: that maximum is the
    path's first or last point (the quasi-static limit, or a branch still rising at ``w_hi``),
    not a located peak. A design whose harmonic balance has no
    start or whose road run diverges stops the study with :class:`StudyStop` at
    ``stop_key.Y`` / ``stop_key.duration``.
    """
    from vibreport.config import StudyStop

    harm, ride = [], []
    for label, s in systems.items():
        try:
            h = harmonic_transmissibility(s, Y, w_lo, w_hi, H=H, N=N, g=g, reg_rel=reg_rel,
                                          label=label)
        except (RuntimeError, np.linalg.LinAlgError) as e:
            raise StudyStop(f"{stop_key}.Y", Y, f"no harmonic-balance solution for the design "
                            f"{label!r} at {w_lo:.4g} rad/s ({e}); change the road amplitude or "
                            "the frequency range") from None
        harm.append(h)
        try:
            r = road_response(s, g=g, reg_rel=reg_rel, **road)
        except FloatingPointError:
            raise StudyStop(f"{stop_key}.duration", road["duration"],
                            f"the road run of {label!r} diverged; shorten the record or lower "
                            "the band's upper frequency") from None
        i = int(h.T_disp_1.idxmax())
        # a maximum at the first or last path point is not a located peak
        edge = bool(i in (0, len(h) - 1))
        ride.append({"design": label, "m": s.m, "n": s.n, "c_n": s.c_n, "gravity": bool(g),
                     **r, "T_disp_1_peak": float(h.T_disp_1[i]),
                     "w_peak_rad_s": float(h.w_rad_s[i]), "f_peak_Hz": float(h.f_Hz[i]),
                     "peak_at_window_edge": edge,
                     "travel_harmonic_max_m": float(h.travel_m.max()),
                     "all_stable": bool(h.stable.all())})
    rd = pd.DataFrame(ride)
    rd["rank"] = rd.a_w_m_s2.rank(method="min").astype(int)
    return pd.concat(harm, ignore_index=True), rd


def design_systems(inp, candidates=((1.0, 1.0, 1.0), (3.0, 0.8, 1.0)), *, damper="source") -> dict:
    """``{label: PowerLawSystem}`` for ``(m, n, c_scale)`` triples with the config's anchors;
    ``c_scale`` multiplies the damper coefficient (the designer's lever). The source's design
    ``(spring.design_power, damper.design_power, 1)`` and the linear suspension ``(1, 1, 1)``
    are always included."""
    from .transmissibility import system

    want = [(1.0, 1.0, 1.0), (inp.spring.design_power, inp.damper.design_power, 1.0),
            *candidates]
    out = {}
    for m, n, cs in want:
        s = system(inp, m, n, damper)
        if cs != 1.0:
            s = pl.PowerLawSystem(M=s.M, k_m=s.k_m, m=s.m, c_n=s.c_n * cs, n=s.n)
        tag = ("linear" if (m, n) == (1.0, 1.0) else
               "source design" if (m, n) == (inp.spring.design_power, inp.damper.design_power)
               else f"m = {m:g}, n = {n:g}")
        label = tag if cs == 1.0 else f"{tag}, c x {cs:g}"
        out.setdefault(label, s)
    return out


def base_tables(inp, *, Y: float, road_class: str, v: float, f_band=(0.5, 80.0),
                duration: float, seed: int, g: float | None = None,
                candidates=((1.0, 1.0, 1.0), (3.0, 0.8, 1.0)), w_factors=(0.1, 10.0),
                H: int = 6, fs_factor: float = 16.0,
                stop_key: str = "nonlinear_transmissibility.base_excitation"
                ) -> dict[str, pd.DataFrame]:
    """The base-excitation tables for the page: ``base_transmissibility`` (harmonic road of
    amplitude ``Y`` over ``w_factors`` times the linear natural frequency), ``base_ride`` (ISO
    2631 ``a_w`` on the ISO 8608 realisation, ranked; ``fs = fs_factor f_band[1]``),
    ``base_static`` (the static point of every design under ``g``; empty without gravity) and,
    where a linear design is present, ``base_ride_check`` (its time-domain ``a_w`` against the
    spectral one). Cost: ~0.1 s harmonic + ``2 duration fs substeps`` RK4 steps per design."""
    systems = design_systems(inp, candidates)
    road = {"road_class": road_class, "v": v, "f_lo": f_band[0], "f_hi": f_band[1],
            "duration": duration, "fs": fs_factor * f_band[1], "seed": seed}
    harm, ride = compare_designs(systems, Y=Y, w_lo=w_factors[0] * inp.w_n0,
                                 w_hi=w_factors[1] * inp.w_n0, road=road, g=g, H=H,
                                 stop_key=stop_key)
    static = pd.DataFrame([{"design": k, **static_point(s, g)} for k, s in systems.items()]) \
        if g else pd.DataFrame(columns=["design", "x_s_m", "k_t_N_m", "w_t_rad_s", "f_t_Hz"])
    out = {"base_transmissibility": harm, "base_ride": ride, "base_static": static}
    lin = [k for k, s in systems.items() if s.m == 1.0 and s.n == 1.0]
    if lin and not g:
        s = systems[lin[0]]
        ref = linear_road_aw(s.M, s.k_m, s.c_n, **road)
        td = float(ride.set_index("design").loc[lin[0], "a_w_m_s2"])
        left = ride.set_index("design").loc[lin[0]].get("transient", 0.0)
        out["base_ride_check"] = pd.DataFrame([{
            "design": lin[0], "a_w_time_domain": td, "a_w_spectral": ref,
            "rel_diff": td / ref - 1,
            # the run's own estimate of the transient left (change between its two passes)
            "transient": float(left) if left == left else 0.0}])
    return out
