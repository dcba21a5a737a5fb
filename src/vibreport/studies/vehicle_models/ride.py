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


def ride_models(inp: Inputs, v: float) -> dict[str, chains.Chain]:
    """The three ride models at speed ``v`` (m/s): M2a (with road damping), M2b, M3 nominal."""
    return {"m2a": chains.pitch_bounce(inp.m2a, road_damping=True, speed=v),
            "m2b": chains.quarter_car(inp.m2b),
            "m3": chains.seat_car(inp.m3, float(inp.m3.k2_cases[0]))}


def location(name: str) -> str:
    return {"m2a": "body CG (heave)", "m2b": "body (sprung mass)", "m3": "seat (driver)"}[name]


def output_frf(ch: chains.Chain, f) -> np.ndarray:
    """(n_f, 4): weighted and unweighted acceleration, travel, tyre (axle) force per m of road."""
    f = np.atleast_1d(np.asarray(f, dtype=float))
    o = chains.outputs(ch, 2 * np.pi * f)
    wk = iso2631.W_K.response(f)
    return np.column_stack([wk * o["body_acc"], o["body_acc"], o["travel"], o["tyre_force"]])


def rms_per_class(ch: chains.Chain, v: float, rr: RandomRoad, *, adaptive: bool = False
                  ) -> np.ndarray:
    """r.m.s. of the four outputs for a unit G_d(n0) = 1 m^3 (scale by sqrt(G_d(n0)))."""
    if adaptive:
        points = chains.modes(ch).omega / (2 * np.pi)
        var = iso8608.response_variance_adaptive(lambda f: output_frf(ch, f), v, 1.0,
                                                 rr.f_min_Hz, rr.f_max_Hz, points=points)
    else:
        var = iso8608.response_variance(lambda f: output_frf(ch, f), v, 1.0, rr.f_min_Hz,
                                        rr.f_max_Hz)
    return np.sqrt(var)


def comfort_table(inp: Inputs) -> pd.DataFrame:
    rr = inp.road.random
    rows = []
    for v_kmh in rr.speeds_km_h:
        v = v_kmh / 3.6
        for name, ch in ride_models(inp, v).items():
            unit = rms_per_class(ch, v, rr)
            for cls in rr.classes:
                s = unit * np.sqrt(iso8608.class_gd0(cls))
                rows.append({"model": name, "road_class": cls, "speed_km_h": v_kmh,
                             "a_w_m_s2": s[0], "travel_rms_m": s[2], "tyre_load_rms_N": s[3],
                             "comfort_band": iso2631.comfort_band(s[0]), "a_rms_m_s2": s[1],
                             "location": location(name)})
    return pd.DataFrame(rows)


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
    psd: np.ndarray  # [a_w, a, travel, tyre] from the PSD integral
    grid: np.ndarray  # the same on the realisation's frequency grid (Riemann sum)
    time: np.ndarray  # from the time-domain simulation (periodic steady state)
    crest_factor: float
    t: np.ndarray
    a_w_history: np.ndarray


def realisations(inp: Inputs) -> list[Realisation]:
    rr = inp.road.random
    v = rr.realisation_speed_km_h / 3.6
    gd0 = iso8608.class_gd0(rr.realisation_class)
    out = []
    for i, (name, ch) in enumerate(ride_models(inp, v).items()):
        rng = np.random.default_rng([rr.seed, i])
        t, fk, wk_, y, yd = iso8608.realisation(v, gd0, rr.f_min_Hz, rr.f_max_Hz,
                                           rr.realisation_duration, rr.realisation_fs_Hz, rng,
                                           delays=ch.delays)
        n = t.size
        dt = 1.0 / rr.realisation_fs_Hz
        u = np.vstack([y, yd])
        A, B, C, D = state_space(ch)
        # the record is one period of a periodic road: its periodic steady state (equal to
        # the second period of a run from rest over two periods, without the start transient)
        try:
            z = lti_simulate(A, B, C, D, u, dt, periodic=True)
            aw = weight_wk(z[0], dt, periodic=True)
        except ValueError:  # an undamped mode has no periodic steady state: as before, the
            z = lti_simulate(A, B, C, D, np.hstack([u, u]), dt)  # second of two periods
            aw = weight_wk(z[0], dt)[n:]  # from rest (the time-domain check then fails)
            z = z[:, n:]
        time = np.sqrt(np.mean(np.vstack([aw, z[0], z[1], z[2]]) ** 2, axis=1))
        psd = rms_per_class(ch, v, rr) * np.sqrt(gd0)
        H = output_frf(ch, fk)
        grid = np.sqrt(np.sum(np.abs(H) ** 2 * (wk_ * iso8608.temporal_psd(fk, v, gd0))[:, None],
                              axis=0)
                       / rr.realisation_duration)
        out.append(Realisation(model=name, road_class=rr.realisation_class,
                               speed_km_h=rr.realisation_speed_km_h, psd=psd, grid=grid,
                               time=time, crest_factor=iso2631.crest_factor(aw),
                               t=t[: min(n, 10 * int(rr.realisation_fs_Hz))],
                               a_w_history=aw[: min(n, 10 * int(rr.realisation_fs_Hz))]))
    return out


def realisation_table(reals: list[Realisation]) -> pd.DataFrame:
    rows = []
    for r in reals:
        for j, q in enumerate(OUTPUTS):
            rows.append({"model": r.model, "road_class": r.road_class,
                         "speed_km_h": r.speed_km_h, "quantity": q, "psd_integral": r.psd[j],
                         "psd_on_grid": r.grid[j], "time_domain": r.time[j],
                         "rel_difference": r.time[j] / r.psd[j] - 1.0})
    return pd.DataFrame(rows)


# --------------------------------------------------------------------------- payload


def payload_table(inp: Inputs) -> pd.DataFrame:
    pl = inp.payload
    v = pl.speed_km_h / 3.6
    rr = inp.road.random
    gd = np.sqrt(iso8608.class_gd0(pl.road_class))
    rows = []

    def add(model, parameter, value, ch):
        md = chains.modes(ch)
        s = rms_per_class(ch, v, rr) * gd
        f = md.omega / (2 * np.pi)
        rows.append({"model": model, "parameter": parameter, "value": value,
                     "f1_Hz": f[0], "f2_Hz": f[1], "f3_Hz": f[2] if f.size > 2 else np.nan,
                     "a_w_m_s2": s[0], "comfort_band": iso2631.comfort_band(s[0]),
                     "road_class": pl.road_class, "speed_km_h": pl.speed_km_h})

    for fac in pl.sprung_mass_factors:
        add("m2b", "sprung_mass_kg", inp.m2b.m2 * fac,
            chains.quarter_car(replace(inp.m2b, m2=inp.m2b.m2 * fac)))
        add("m3", "sprung_mass_kg", inp.m3.m2 * fac,
            chains.seat_car(replace(inp.m3, m2=inp.m3.m2 * fac), float(inp.m3.k2_cases[0])))
    for ms in pl.seat_masses:
        add("m3", "seat_mass_kg", ms,
            chains.seat_car(replace(inp.m3, m3=ms), float(inp.m3.k2_cases[0])))
    return pd.DataFrame(rows)


# --------------------------------------------------------------------------- wheelbase


def wheelbase_filter(inp: Inputs, v_kmh: float) -> pd.DataFrame:
    """Heave and pitch gains of M2a per metre of road with and without the wheelbase delay."""
    v = v_kmh / 3.6
    f = np.geomspace(inp.road.random.f_min_Hz, 20.0, inp.road.random.n_psd_points)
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
