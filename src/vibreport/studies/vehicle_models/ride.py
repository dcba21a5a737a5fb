"""Ride metrics beyond the source: ISO 8608 random road, ISO 2631-1 W_k comfort, payload,
wheelbase filtering (M2a). Variances from the response PSD by adaptive quadrature;
a seeded random-phase realisation simulated in the time domain as the cross-check.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import pandas as pd
from scipy.signal import tf2ss

from vibreport.numerics import iso2631, iso8608
from vibreport.numerics.lti_modal import simulate as lti_simulate

from . import chains
from .inputs import Inputs, RandomRoad

OUTPUTS = ("a_w", "a", "travel", "tyre_force")
#: what the two last outputs are, per model (M2a has no unsprung mass: its "travel" is the
#: front-axle ride-rate deflection against the road, its "tyre force" the front axle's
#: spring plus damper force on the road)
OUTPUT_NAMES = {
    "m2a": ("W_k body CG acceleration", "body CG acceleration", "front-axle deflection",
            "front-axle spring + damper force"),
    "m2b": ("W_k body acceleration", "body acceleration", "suspension travel",
            "dynamic tyre load"),
    "m3": ("W_k seat acceleration", "seat acceleration", "suspension travel",
           "dynamic tyre load"),
}


def ride_models(inp: Inputs, v: float) -> dict[str, chains.Chain]:
    """The three ride models at speed ``v`` (m/s): M2a (with road damping), M2b, M3 nominal."""
    return {"m2a": chains.pitch_bounce(inp.m2a, road_damping=True, speed=v),
            "m2b": chains.quarter_car(inp.m2b),
            "m3": chains.seat_car(inp.m3, float(inp.m3.k2_cases[0]))}


def location(name: str) -> str:
    return {"m2a": "body CG (heave)", "m2b": "body (sprung mass)", "m3": "seat (driver)"}[name]


def road_shape(f, v: float, rr: RandomRoad) -> np.ndarray:
    """Amplitude factor of the effective road at the tyre, relative to ISO 8608's w = 2 PSD.

    ``(n/n0)^((2 - w)/2)`` for another waviness ``w`` and the tyre envelopment of a contact
    patch of length ``L_c``: the road averaged over the patch, ``|sinc(n L_c)|``.
    """
    n = np.asarray(f, dtype=float) / v
    s = (n / iso8608.N0) ** ((2.0 - rr.waviness) / 2.0)
    if rr.contact_length > 0:
        s = s * np.abs(np.sinc(n * rr.contact_length))
    return s


def output_frf(ch: chains.Chain, f, v: float | None = None, rr: RandomRoad | None = None
               ) -> np.ndarray:
    """(n_f, 4): weighted and unweighted acceleration, travel, tyre (axle) force per m of road.

    With ``v`` and ``rr`` the road is the effective (enveloped) road of :func:`road_shape`.
    """
    f = np.atleast_1d(np.asarray(f, dtype=float))
    o = chains.outputs(ch, 2 * np.pi * f)
    wk = iso2631.W_K.response(f)
    H = np.column_stack([wk * o["body_acc"], o["body_acc"], o["travel"], o["tyre_force"]])
    if rr is not None:
        H = H * road_shape(f, v, rr)[:, None]
    return H


def seat_point_frf(ch: chains.Chain, f, v: float, rr: RandomRoad, x_behind: float,
                   height: float) -> np.ndarray:
    """(n_f, 2) M2a seat point: W_k vertical and W_d fore-aft acceleration per m of road.

    A point ``x_behind`` behind and ``height`` above the CG moves ``z + x theta``
    vertically (theta positive front down) and ``height theta`` fore and aft.
    """
    f = np.atleast_1d(np.asarray(f, dtype=float))
    w = 2 * np.pi * f
    X = chains.frf(ch, w)
    az = -(w**2) * (X[:, 0] + x_behind * X[:, 1])
    ax = -(w**2) * height * X[:, 1]
    H = np.column_stack([iso2631.W_K.response(f) * az, iso2631.W_D.response(f) * ax])
    return H * road_shape(f, v, rr)[:, None]


@dataclass(frozen=True)
class Band:
    """The integration band of one model at one speed (Hz)."""

    f_lo: float  # the band integrated: the mode band clipped to ISO 8608's spatial range
    f_hi: float
    f_lo_modes: float  # lowest mode / mode_margin (or the configured f_min_Hz)
    f_hi_modes: float
    f_first: float  # lowest and highest natural frequency, Hz
    f_last: float


def band(ch: chains.Chain, v: float, rr: RandomRoad, widen_lo: float = 1.0,
         widen_hi: float = 1.0, hi_modes: float | None = None) -> Band:
    """Band containing every mode with ``mode_margin`` each side, clipped to the spatial range.

    ``widen_lo``/``widen_hi`` > 1 widen the lower/upper limit (both the mode band and the
    spatial limit) by that factor: the convergence test. ``hi_modes``: the upper limit
    before the clip (default: the highest mode x ``mode_margin``, or ``f_max_Hz``).
    """
    f = chains.modes(ch).omega / (2 * np.pi)
    lo_m = rr.f_min_Hz if rr.f_min_Hz is not None else float(f[0]) / rr.mode_margin
    hi_m = rr.f_max_Hz if rr.f_max_Hz is not None else float(f[-1]) * rr.mode_margin
    if hi_modes is not None:
        hi_m = hi_modes
    n_lo, n_hi = rr.spatial_band
    lo = max(lo_m / widen_lo, v * n_lo / widen_lo)
    hi = min(hi_m * widen_hi, v * n_hi * widen_hi)
    if not hi > lo:
        raise study_stop("road.random.spatial_band_cyc_m", list(rr.spatial_band),
                         f"at {3.6 * v:g} km/h the band {lo_m:.3g}-{hi_m:.3g} Hz lies outside "
                         f"the road's {v * n_lo:.3g}-{v * n_hi:.3g} Hz; widen "
                         "road.random.f_min_Hz/f_max_Hz or set them to auto")
    return Band(f_lo=lo, f_hi=hi, f_lo_modes=lo_m, f_hi_modes=hi_m, f_first=float(f[0]),
                f_last=float(f[-1]))


def study_stop(key: str, value, message: str) -> Exception:
    """The frame's one-line stop (``vibreport.config.StudyStop``; ConfigError before it exists)."""
    try:
        from vibreport.config import StudyStop
    except ImportError:  # pragma: no cover - older frame
        from vibreport.config import ConfigError

        return ConfigError(f"vehicle_models.{key}", value, message)
    return StudyStop(f"vehicle_models.{key}", value, message)


def rms_per_class(ch: chains.Chain, v: float, rr: RandomRoad, *, adaptive: bool = False,
                  bd: Band | None = None, frf=None) -> np.ndarray:
    """r.m.s. of the outputs for a unit G_d(n0) = 1 m^3 (scale by sqrt(G_d(n0))).

    ``frf(f)``: the outputs' FRFs on the effective road (default :func:`output_frf`).
    """
    bd = bd or auto_band(ch, v, rr, frf=frf)
    h = frf or (lambda f: output_frf(ch, f, v, rr))
    if adaptive:
        fm = chains.modes(ch).omega / (2 * np.pi)
        points = fm[(fm > bd.f_lo) & (fm < bd.f_hi)]
        var = iso8608.response_variance_adaptive(h, v, 1.0, bd.f_lo, bd.f_hi, points=points)
    else:
        var = iso8608.response_variance(h, v, 1.0, bd.f_lo, bd.f_hi)
    return np.sqrt(var)


@dataclass(frozen=True)
class Convergence:
    rms: np.ndarray  # per unit G_d(n0)
    rel_low: np.ndarray  # relative change of the r.m.s. when the lower limit is halved
    rel_high: np.ndarray  # ... when the upper limit is doubled
    converged: np.ndarray  # bool per output
    bd: Band


def auto_band(ch: chains.Chain, v: float, rr: RandomRoad, frf=None) -> Band:
    """:func:`band`; with ``f_max_Hz: auto`` the upper limit doubles from the highest mode x
    ``mode_margin`` while doubling it changes an output by more than the tolerance, up to the
    road's spatial limit ``v n_max`` (an output driven through a damper on the road, e.g.
    M2a's, has content far above its modes)."""
    bd = band(ch, v, rr)
    if rr.f_max_Hz is not None:
        return bd
    v_nmax = v * rr.spatial_band[1]
    for _ in range(12):
        if bd.f_hi >= v_nmax * (1 - 1e-12):
            break
        nxt = band(ch, v, rr, hi_modes=2 * bd.f_hi_modes)
        a = rms_per_class(ch, v, rr, bd=bd, frf=frf)
        b = rms_per_class(ch, v, rr, bd=nxt, frf=frf)
        with np.errstate(divide="ignore", invalid="ignore"):
            ch_rel = np.where(a > 0, np.abs(b / a - 1.0), 0.0)
        bd = nxt
        if np.all(ch_rel <= rr.convergence_rel_tol / 4):
            break
    return bd


def convergence(ch: chains.Chain, v: float, rr: RandomRoad, frf=None) -> Convergence:
    """The r.m.s. values and their change when either band limit is widened by 2."""
    bd = auto_band(ch, v, rr, frf=frf)
    base = rms_per_class(ch, v, rr, bd=bd, frf=frf)
    lo = rms_per_class(ch, v, rr, bd=band(ch, v, rr, widen_lo=2.0, hi_modes=bd.f_hi_modes),
                       frf=frf)
    hi = rms_per_class(ch, v, rr, bd=band(ch, v, rr, widen_hi=2.0, hi_modes=bd.f_hi_modes),
                       frf=frf)
    with np.errstate(divide="ignore", invalid="ignore"):
        rl = np.where(base > 0, lo / base - 1.0, 0.0)
        rh = np.where(base > 0, hi / base - 1.0, 0.0)
    tol = rr.convergence_rel_tol
    return Convergence(rms=base, rel_low=rl, rel_high=rh,
                       converged=(np.abs(rl) <= tol) & (np.abs(rh) <= tol), bd=bd)


NOT_CONVERGED_REASON = {
    "low": "grows as the lower band limit falls (road content longer than ISO 8608's "
           "longest wavelength)",
    "high": "grows as the upper band limit rises: a damper or tyre acts on the road velocity, "
            "which a waviness-2 road makes white, so the value is set by the road's short "
            "waves beyond ISO 8608's spatial range and by the tyre envelopment model",
}


def reason(cv: Convergence, j: int, tol: float) -> str:
    if cv.converged[j]:
        return ""
    parts = []
    if abs(cv.rel_low[j]) > tol:
        parts.append(NOT_CONVERGED_REASON["low"])
    if abs(cv.rel_high[j]) > tol:
        parts.append(NOT_CONVERGED_REASON["high"])
    return "; ".join(parts)


def comfort_table(inp: Inputs) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(ride_comfort, ride_convergence): r.m.s. per model, class and speed; band convergence."""
    rr = inp.road.random
    p2 = inp.m2a
    rows, conv = [], []
    for v_kmh in rr.speeds_km_h:
        v = v_kmh / 3.6
        for name, ch in ride_models(inp, v).items():
            cv = convergence(ch, v, rr)
            seat = None
            if name == "m2a":
                seat = convergence(ch, v, rr, frf=lambda f, ch=ch, v=v: seat_point_frf(
                    ch, f, v, rr, p2.seat_x_behind_cg, p2.seat_height_above_cg))
            static = (chains.static_load(ch, inp.road.g) if ch.tyre is not None
                      else np.nan)
            names = OUTPUT_NAMES[name]
            for j, q in enumerate(OUTPUTS):
                conv.append({"model": name, "speed_km_h": v_kmh, "quantity": q,
                             "meaning": names[j], "band_lo_Hz": cv.bd.f_lo,
                             "band_hi_Hz": cv.bd.f_hi, "rel_change_low_limit_halved":
                             cv.rel_low[j], "rel_change_high_limit_doubled": cv.rel_high[j],
                             "converged": bool(cv.converged[j]),
                             "reason": reason(cv, j, rr.convergence_rel_tol)})
            if seat is not None:
                for j, q in enumerate(("seat_a_wz", "seat_a_wx")):
                    conv.append({"model": name, "speed_km_h": v_kmh, "quantity": q,
                                 "meaning": ("seat W_k vertical acceleration",
                                             "seat W_d fore-aft acceleration")[j],
                                 "band_lo_Hz": seat.bd.f_lo, "band_hi_Hz": seat.bd.f_hi,
                                 "rel_change_low_limit_halved": seat.rel_low[j],
                                 "rel_change_high_limit_doubled": seat.rel_high[j],
                                 "converged": bool(seat.converged[j]),
                                 "reason": reason(seat, j, rr.convergence_rel_tol)})
            bad = [names[j] for j in range(4) if not cv.converged[j]]
            if seat is not None:
                bad += [("seat W_k vertical", "seat W_d fore-aft")[j] for j in range(2)
                        if not seat.converged[j]]
            for cls in rr.classes:
                g = np.sqrt(iso8608.class_gd0(cls))
                s = cv.rms * g
                quarter = ch.tyre is not None
                row = {"model": name, "road_class": cls, "speed_km_h": v_kmh,
                       "a_w_m_s2": s[0], "a_rms_m_s2": s[1],
                       "travel_rms_m": s[2] if quarter else np.nan,
                       "tyre_load_rms_N": s[3] if quarter else np.nan,
                       "dyn_load_ratio": s[3] / static if quarter else np.nan,
                       "axle_deflection_rms_m": np.nan if quarter else s[2],
                       "axle_force_rms_N": np.nan if quarter else s[3],
                       "seat_a_wz_m_s2": np.nan, "seat_a_wx_m_s2": np.nan,
                       "seat_a_v_m_s2": np.nan}
                if quarter:
                    from scipy.special import erfc

                    row["p_travel_exceeds_limit"] = float(
                        erfc(rr.travel_limit_m / (np.sqrt(2.0) * s[2])))
                else:
                    row["p_travel_exceeds_limit"] = np.nan
                if seat is not None:
                    sz, sx = seat.rms * g
                    row.update(seat_a_wz_m_s2=sz, seat_a_wx_m_s2=sx,
                               seat_a_v_m_s2=float(np.hypot(sz, sx)))
                judged = row["seat_a_v_m_s2"] if seat is not None else s[0]
                row.update(comfort_band=iso2631.comfort_band(judged),
                           comfort_basis=("seat a_v (W_k z, W_d x)" if seat is not None
                                          else location(name) + " a_w"),
                           location=location(name), band_lo_Hz=cv.bd.f_lo,
                           band_hi_Hz=cv.bd.f_hi,
                           not_converged="; ".join(bad) if bad else "none")
                rows.append(row)
    df = pd.DataFrame(rows)
    first = ["model", "road_class", "speed_km_h", "a_w_m_s2", "travel_rms_m", "tyre_load_rms_N",
             "comfort_band"]
    df = df[first + [col for col in df.columns if col not in first]]
    return df, pd.DataFrame(conv)


# --------------------------------------------------------------------------- state space


def state_space(ch: chains.Chain):
    """(A, B, C, D) with inputs [u_1..u_m, u_1'..u_m'] and outputs [acc, travel, tyre force]."""
    n = len(ch.dofs)
    m = ch.Kr.shape[1]
    Minv = np.linalg.inv(ch.M)
    A = ch.state_matrix()
    B = np.vstack([np.zeros((n, 2 * m)), Minv @ np.hstack([ch.Kr, ch.Cr])])
    acc_x = np.hstack([-Minv @ ch.K, -Minv @ ch.C])[ch.body_dof]
    acc_u = (Minv @ np.hstack([ch.Kr, ch.Cr]))[ch.body_dof]
    rows_C, rows_D = [acc_x], [acc_u]
    if ch.travel is not None:
        up, lo = ch.travel
        cx = np.zeros(2 * n)
        cx[up], cx[lo] = 1.0, -1.0
        rows_C.append(cx)
        rows_D.append(np.zeros(2 * m))
        dof, k, c = ch.tyre
        cx = np.zeros(2 * n)
        cx[dof], cx[n + dof] = -k, -c
        du = np.zeros(2 * m)
        du[0], du[m] = k, c
        rows_C.append(cx)
        rows_D.append(du)
    else:  # M2a: front axle point against the front input
        a, k, c = ch.axle
        cx = np.concatenate([np.asarray(a), np.zeros(n)])
        du = np.zeros(2 * m)
        du[0] = -1.0
        rows_C.append(cx)
        rows_D.append(du)
        cf = np.concatenate([-k * np.asarray(a), -c * np.asarray(a)])
        duf = np.zeros(2 * m)
        duf[0], duf[m] = k, c
        rows_C.append(cf)
        rows_D.append(duf)
    return A, B, np.array(rows_C), np.array(rows_D)


def weight_wk(a: np.ndarray, dt: float, *, periodic: bool = False) -> np.ndarray:
    """W_k-weighted acceleration history (state-space filter, exact FOH sampling).

    ``periodic``: ``a`` is one period of a periodic record; the periodic steady state.
    """
    out = iso2631.W_K.K * np.asarray(a, dtype=float)
    for num, den in iso2631.W_K.factors():  # one well-conditioned 2nd-order section at a time
        A, B, C, D = tf2ss(num, den)
        out = lti_simulate(A, B, C, D, out[None, :], dt, periodic=periodic)[0]
    return out


@dataclass(frozen=True)
class Realisation:
    model: str
    road_class: str
    speed_km_h: float
    band_lo_Hz: float
    band_hi_Hz: float
    psd: np.ndarray  # [a_w, a, travel, tyre] from the PSD integral over the realisation band
    grid: np.ndarray  # the same on the realisation's frequency grid (Riemann sum)
    grid_coarse: np.ndarray  # on every other grid frequency (the Riemann sum's error estimate)
    time: np.ndarray  # from the time-domain simulation (periodic steady state)
    periodic: bool  # False: undamped, simulated from rest over two periods
    resolves_modes: bool  # >= 4 grid lines across every half-power band in the record's band
    crest_factor: float
    mtvv: float  # maximum 1 s running r.m.s. of a_w, m/s^2
    vdv: float  # vibration dose value of the record, m/s^1.75
    t: np.ndarray
    a_w_history: np.ndarray


def realisation_band(ch: chains.Chain, v: float, rr: RandomRoad) -> Band:
    """The integration band, limited to 10 cycles per record and fs/2.5."""
    bd = auto_band(ch, v, rr)
    T = rr.realisation_duration  # band edges on the record's frequency grid k/T
    lo = np.ceil(max(bd.f_lo, 10.0 / T) * T - 1e-9) / T
    hi = np.floor(min(bd.f_hi, rr.realisation_fs_Hz / 2.5) * T + 1e-9) / T
    if not hi > lo:
        raise study_stop("road.random.realisation.duration", rr.realisation_duration,
                         f"the record holds 10 cycles only above {lo:.3g} Hz, above the band's "
                         f"upper limit {hi:.3g} Hz; lengthen the record or raise fs_Hz")
    return replace(bd, f_lo=lo, f_hi=hi)


def running_rms_max(a: np.ndarray, dt: float, window: float = 1.0) -> float:
    """MTVV: the maximum running r.m.s. over ``window`` s (ISO 2631-1 eq. 4, linear window)."""
    n = max(1, int(round(window / dt)))
    if a.size < n:
        return float(np.sqrt(np.mean(a**2)))
    c = np.concatenate([[0.0], np.cumsum(a**2)])
    return float(np.sqrt(np.max(c[n:] - c[:-n]) / n))


def realisations(inp: Inputs) -> list[Realisation]:
    rr = inp.road.random
    v = rr.realisation_speed_km_h / 3.6
    gd0 = iso8608.class_gd0(rr.realisation_class)
    out = []
    for i, (name, ch) in enumerate(ride_models(inp, v).items()):
        bd = realisation_band(ch, v, rr)
        rng = np.random.default_rng([rr.seed, i])
        t, fk, wk_, y, yd = iso8608.realisation(v, gd0, bd.f_lo, bd.f_hi,
                                                rr.realisation_duration, rr.realisation_fs_Hz,
                                                rng, delays=ch.delays,
                                                shape=lambda f: road_shape(f, v, rr))
        n = t.size
        dt = 1.0 / rr.realisation_fs_Hz
        u = np.vstack([y, yd])
        A, B, C, D = state_space(ch)
        # the record is one period of a periodic road: its periodic steady state (equal to
        # the second period of a run from rest over two periods, without the start transient)
        periodic = True
        try:
            z = lti_simulate(A, B, C, D, u, dt, periodic=True)
            aw = weight_wk(z[0], dt, periodic=True)
        except ValueError:  # an undamped mode has no periodic steady state: as before, the
            periodic = False
            z = lti_simulate(A, B, C, D, np.hstack([u, u]), dt)  # second of two periods
            aw = weight_wk(z[0], dt)[n:]  # from rest (the time-domain check then fails)
            z = z[:, n:]
        time = np.sqrt(np.mean(np.vstack([aw, z[0], z[1], z[2]]) ** 2, axis=1))
        psd = rms_per_class(ch, v, rr, bd=bd) * np.sqrt(gd0)
        H2 = np.abs(output_frf(ch, fk, v, rr)) ** 2
        G = (wk_ * iso8608.temporal_psd(fk, v, gd0))[:, None]
        grid = np.sqrt(np.sum(H2 * G, axis=0) / rr.realisation_duration)
        # Simpson's rule on the same samples: the trapezoid sum's error estimate
        from scipy.integrate import simpson

        dens = H2 * (iso8608.temporal_psd(fk, v, gd0))[:, None]
        coarse = np.sqrt(np.abs(simpson(dens, x=fk, axis=0)))
        keep = min(n, 10 * int(rr.realisation_fs_Hz))
        md = chains.modes(ch)
        inband = (md.omega / (2 * np.pi) >= bd.f_lo) & (md.omega / (2 * np.pi) <= bd.f_hi)
        bw = 2 * md.zeta[inband] * md.omega[inband] / (2 * np.pi)  # half-power widths, Hz
        resolves = bool(np.all(np.isfinite(bw)) and np.all(bw * rr.realisation_duration >= 4))
        out.append(Realisation(model=name, road_class=rr.realisation_class,
                               speed_km_h=rr.realisation_speed_km_h, band_lo_Hz=bd.f_lo,
                               band_hi_Hz=bd.f_hi, psd=psd, grid=grid, grid_coarse=coarse,
                               time=time, periodic=periodic, resolves_modes=resolves,
                               crest_factor=iso2631.crest_factor(aw),
                               mtvv=running_rms_max(aw, dt),
                               vdv=iso2631.vibration_dose_value(aw, dt),
                               t=t[:keep], a_w_history=aw[:keep]))
    return out


def realisation_table(reals: list[Realisation]) -> pd.DataFrame:
    rows = []
    for r in reals:
        for j, q in enumerate(OUTPUTS):
            rows.append({"model": r.model, "road_class": r.road_class,
                         "speed_km_h": r.speed_km_h, "quantity": q,
                         "meaning": OUTPUT_NAMES[r.model][j], "band_lo_Hz": r.band_lo_Hz,
                         "band_hi_Hz": r.band_hi_Hz, "psd_integral": r.psd[j],
                         "psd_on_grid": r.grid[j], "time_domain": r.time[j],
                         "rel_difference": r.time[j] / r.psd[j] - 1.0,
                         "record_resolves_modes": r.resolves_modes})
    return pd.DataFrame(rows)


def ratio_table(reals: list[Realisation], duration: float) -> pd.DataFrame:
    """ISO 2631-1 6.3.1: crest factor, MTVV/a_w (limit 1.5) and VDV/(a_w T^1/4) (limit 1.75)."""
    rows = []
    for r in reals:
        aw = r.time[0]
        rows.append({"model": r.model, "road_class": r.road_class, "speed_km_h": r.speed_km_h,
                     "a_w_m_s2": aw, "crest_factor": r.crest_factor, "mtvv_m_s2": r.mtvv,
                     "mtvv_ratio": r.mtvv / aw, "vdv_m_s175": r.vdv,
                     "vdv_ratio": r.vdv / (aw * duration**0.25),
                     "rms_adequate": bool(r.mtvv / aw <= 1.5 and
                                          r.vdv / (aw * duration**0.25) <= 1.75)})
    return pd.DataFrame(rows)


# --------------------------------------------------------------------------- payload


def payload_table(inp: Inputs) -> pd.DataFrame:
    """Payload sweep: modes, a_w, suspension travel and the extra static suspension sag."""
    pl = inp.payload
    v = pl.speed_km_h / 3.6
    rr = inp.road.random
    gd = np.sqrt(iso8608.class_gd0(pl.road_class))
    g = inp.road.g
    rows = []

    def add(model, parameter, value, ch, k2, extra_load):
        md = chains.modes(ch)
        cv = convergence(ch, v, rr)
        s = cv.rms * gd
        f = md.omega / (2 * np.pi)
        rows.append({"model": model, "parameter": parameter, "value": value,
                     "f1_Hz": f[0], "f2_Hz": f[1], "f3_Hz": f[2] if f.size > 2 else np.nan,
                     "a_w_m_s2": s[0], "travel_rms_m": s[2],
                     "suspension_sag_m": extra_load * g / k2,
                     "comfort_band": iso2631.comfort_band(s[0]),
                     "band_lo_Hz": cv.bd.f_lo, "band_hi_Hz": cv.bd.f_hi,
                     "a_w_converged": bool(cv.converged[0]),
                     "travel_converged": bool(cv.converged[2]),
                     "road_class": pl.road_class, "speed_km_h": pl.speed_km_h})

    k2m3 = float(inp.m3.k2_cases[0])
    for fac in pl.sprung_mass_factors:
        add("m2b", "sprung_mass_kg", inp.m2b.m2 * fac,
            chains.quarter_car(replace(inp.m2b, m2=inp.m2b.m2 * fac)), inp.m2b.k2,
            inp.m2b.m2 * (fac - 1.0))
        add("m3", "sprung_mass_kg", inp.m3.m2 * fac,
            chains.seat_car(replace(inp.m3, m2=inp.m3.m2 * fac), k2m3), k2m3,
            inp.m3.m2 * (fac - 1.0))
    for ms in pl.seat_masses:
        add("m3", "seat_mass_kg", ms, chains.seat_car(replace(inp.m3, m3=ms), k2m3), k2m3,
            ms - inp.m3.m3)
    return pd.DataFrame(rows)


def carpet_table(inp: Inputs) -> pd.DataFrame:
    """M2b k2 x c2 carpet on the payload's class and speed: a_w, travel, sigma_F/F_static."""
    pl, rr, p = inp.payload, inp.road.random, inp.m2b
    v = pl.speed_km_h / 3.6
    gd = np.sqrt(iso8608.class_gd0(pl.road_class))
    rows = []
    for fk in p.carpet_k2_factors:
        for fc in p.carpet_c2_factors:
            q = replace(p, k2=p.k2 * fk, c2=p.c2 * fc)
            ch = chains.quarter_car(q)
            s = rms_per_class(ch, v, rr) * gd
            static = chains.static_load(ch, inp.road.g)
            rows.append({"k2_factor": fk, "c2_factor": fc, "k2_N_m": q.k2, "c2_N_s_m": q.c2,
                         "a_w_m_s2": s[0], "travel_rms_m": s[2],
                         "dyn_load_ratio": s[3] / static, "road_class": pl.road_class,
                         "speed_km_h": pl.speed_km_h})
    return pd.DataFrame(rows)


# --------------------------------------------------------------------------- wheelbase


def wheelbase_filter(inp: Inputs, v_kmh: float) -> pd.DataFrame:
    """Heave and pitch gains of M2a per metre of road with and without the wheelbase delay."""
    v = v_kmh / 3.6
    ch0 = chains.pitch_bounce(inp.m2a, road_damping=True, speed=v)
    bd = band(ch0, v, inp.road.random)
    f = np.geomspace(bd.f_lo, max(20.0, bd.f_hi), inp.road.random.n_psd_points)
    w = 2 * np.pi * f
    Xd = chains.frf(chains.pitch_bounce(inp.m2a, road_damping=True, speed=v), w)
    X0 = chains.frf(chains.pitch_bounce(inp.m2a, road_damping=True, speed=None), w)
    return pd.DataFrame({"speed_km_h": v_kmh, "f_Hz": f, "heave_gain": np.abs(Xd[:, 0]),
                         "pitch_gain_rad_m": np.abs(Xd[:, 1]),
                         "heave_gain_no_delay": np.abs(X0[:, 0]),
                         "pitch_gain_no_delay_rad_m": np.abs(X0[:, 1])})


def wheelbase_cancellation(L: float, v: float, f_max: float) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies (Hz) where bounce ((2n+1) v/(2L)) and pitch (n v/L) inputs cancel."""
    n = np.arange(0, int(f_max * 2 * L / v) + 2)
    bounce = (2 * n + 1) * v / (2 * L)
    pitch = n[1:] * v / L
    return bounce[bounce <= f_max], pitch[pitch <= f_max]


def m2a_sine_speed(inp: Inputs) -> pd.DataFrame:
    """M2a steady heave/pitch amplitudes for the road sine against speed (with wheelbase delay)."""
    from .body import rate_constant

    s = inp.road.sine
    rows = []
    for v_kmh in s.speeds_km_h:
        if v_kmh == 0:
            rows.append({"speed_km_h": 0.0, "omega_b_rad_s": 0.0, "heave_amplitude_m": s.amplitude,
                         "pitch_amplitude_rad": 0.0})
            continue
        w = rate_constant(s.wavelength) * v_kmh
        X = chains.frf(chains.pitch_bounce(inp.m2a, road_damping=True, speed=v_kmh / 3.6), w)[0]
        rows.append({"speed_km_h": v_kmh, "omega_b_rad_s": w,
                     "heave_amplitude_m": abs(X[0]) * s.amplitude,
                     "pitch_amplitude_rad": abs(X[1]) * s.amplitude})
    return pd.DataFrame(rows)
