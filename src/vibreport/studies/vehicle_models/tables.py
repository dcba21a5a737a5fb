"""The study's tables (``out.table``) and the scalar results for the template."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from vibreport.numerics import iso2631

from . import body, chains, ride, rig, roller

if TYPE_CHECKING:
    from .pipeline import Computed


def _peak_r(zeta: float) -> float:
    """Frequency ratio of the |Z/Y| peak (1 without damping)."""
    return 1.0 if zeta == 0 else body.transmissibility_peak(zeta)[0]


def _num(x: float) -> str:
    """A coefficient for the LaTeX of an equation (6 significant digits, no exponent)."""
    return f"{x:.6g}"


def _poly(coef) -> str:
    """LaTeX of a polynomial in s with the leading coefficient first."""
    n = len(coef) - 1
    terms = []
    for i, a in enumerate(coef):
        if a == 0:
            continue
        pw = n - i
        mono = "" if pw == 0 else "s" if pw == 1 else f"s^{pw}"
        a_txt = "" if (abs(a - 1) < 1e-12 and pw > 0) else _num(abs(a))
        sign = "-" if a < 0 else "+"
        terms.append((sign, f"{a_txt} {mono}".strip()))
    if not terms:
        return "0"
    out = ("-" if terms[0][0] == "-" else "") + terms[0][1]
    for sign, t in terms[1:]:
        out += f" {sign} {t}"
    return out


def thin(n: int, n_max: int) -> np.ndarray:
    """Indices of at most ``n_max`` evenly spread samples of ``n`` (first and last kept)."""
    if n <= n_max:
        return np.arange(n)
    return np.unique(np.linspace(0, n - 1, n_max).round().astype(int))


def thin_groups(df: pd.DataFrame, by: str, n_max: int) -> pd.DataFrame:
    """Each group of ``df`` thinned to at most ``n_max`` rows (for the figure tables)."""
    parts = [g.iloc[thin(len(g), n_max)] for _, g in df.groupby(by, sort=False)]
    return pd.concat(parts, ignore_index=True)


def _shape(v: np.ndarray) -> str:
    return "[" + ", ".join(f"{x:.4g}" for x in v) + "]"


def modes_table(c: Computed) -> pd.DataFrame:
    rows = []
    for name, case in c.m1.items():
        rows.append({"model": "m1", "mode": 1, "frequency_Hz": case.wn / (2 * np.pi),
                     "damping_ratio": case.zeta, "shape": "[1]", "case": name,
                     "omega_rad_s": case.wn, "dofs": "z body"})

    def add(model, md: chains.Modes, dofs, case):
        for i in range(len(md.omega)):
            rows.append({"model": model, "mode": i + 1, "frequency_Hz": md.omega[i] / (2 * np.pi),
                         "damping_ratio": md.zeta[i], "shape": _shape(md.shapes[:, i]),
                         "case": case, "omega_rad_s": md.omega[i], "dofs": ", ".join(dofs)})

    add("m2a", c.m2a_modes, c.m2a.dofs, "source (undamped)")
    add("m2b", c.m2b_modes, c.m2b.dofs, "default")
    for k2, md in c.m3_modes.items():
        add("m3", md, c.m3[k2].dofs, f"k2 = {k2:g} N/m")
    for case in [c.m5_coded, *c.m5_cases]:
        rows.append({"model": "m5", "mode": 1, "frequency_Hz": case.wn / (2 * np.pi),
                     "damping_ratio": case.zeta, "shape": "[1]", "case": case.name,
                     "omega_rad_s": case.wn, "dofs": "eta load"})
    return pd.DataFrame(rows)


def road_speed_table(c: Computed) -> pd.DataFrame:
    s = c.inp.road.sine
    rows = []
    for name, case in c.m1.items():
        df = body.road_sine(case.p, s)
        rows.append(pd.DataFrame({"model": f"m1 {name}", "speed_km_h": df.speed_km_h,
                                  "omega_b_rad_s": df.omega_b_rad_s,
                                  "body_amplitude_m": df.body_amplitude_m,
                                  "body_acceleration_m_s2": df.body_acceleration_m_s2,
                                  "travel_amplitude_m": np.nan, "tyre_deflection_m": np.nan,
                                  "tyre_force_amplitude_N": np.nan, "lift_off": False}))
    w = body.rate_constant(s.wavelength) * s.speeds_km_h
    seat = c.m3[float(c.inp.m3.k2_cases[0])]
    for name, ch in (("m2b", c.m2b), ("m3 seat", seat)):
        o = chains.outputs(ch, np.maximum(w, 1e-9))
        X = chains.frf(ch, np.maximum(w, 1e-9))
        static = chains.static_load(ch, c.inp.road.g)
        f_amp = np.abs(o["tyre_force"]) * s.amplitude
        rows.append(pd.DataFrame({"model": name, "speed_km_h": s.speeds_km_h,
                                  "omega_b_rad_s": w,
                                  "body_amplitude_m": np.abs(X[:, ch.body_dof]) * s.amplitude,
                                  "body_acceleration_m_s2": np.abs(o["body_acc"]) * s.amplitude,
                                  "travel_amplitude_m": np.abs(o["travel"]) * s.amplitude,
                                  "tyre_deflection_m": np.abs(o["tyre_deflection"]) * s.amplitude,
                                  "tyre_force_amplitude_N": f_amp,
                                  "lift_off": f_amp > static}))
    df = pd.concat(rows, ignore_index=True)
    df["lift_off"] = df["lift_off"].fillna(False).astype(bool)
    return df


def bump_table(c: Computed) -> pd.DataFrame:
    rows = []
    for model, res in c.bumps.items():
        for b in res:
            dt = c.inp.road.bump.dt
            aw = ride.weight_wk(b.history["a"][c.m2b.body_dof if model == "m2b" else 2], dt)
            T = float(b.history["t"][-1] - b.history["t"][0]) + dt
            a_rms = float(np.sqrt(np.mean(aw**2)))
            mtvv = ride.running_rms_max(aw, dt)
            vdv = iso2631.vibration_dose_value(aw, dt)
            rows.append({"model": model, "speed_km_h": b.speed_km_h,
                         "peak_body_acc_m_s2": b.peak_body_acc, "max_travel_m": b.max_travel,
                         "min_tyre_force_dyn_N": b.min_tyre_force_dyn,
                         "static_load_N": b.static_load, "lift_off": b.lift_off,
                         "t_lift_off_s": b.t_lift_off,
                         "peak_weighted_acc_m_s2": float(np.max(np.abs(aw))),
                         "vdv_m_s175": vdv, "a_w_record_m_s2": a_rms, "mtvv_m_s2": mtvv,
                         "mtvv_ratio": mtvv / a_rms, "vdv_ratio": vdv / (a_rms * T**0.25),
                         "rms_adequate": bool(mtvv / a_rms <= 1.5
                                              and vdv / (a_rms * T**0.25) <= 1.75)})
    return pd.DataFrame(rows)


def bump_margin_table(c: Computed) -> pd.DataFrame:
    """Lift-off as a margin: min contact force, duration, sensitivity to tyre damping."""
    dc = c.inp.road.bump.tyre_damping_sensitivity
    rows = []
    for model, res in c.bumps.items():
        for b, bs in zip(res, c.bumps_sens[model], strict=True):
            rows.append({"model": model, "speed_km_h": b.speed_km_h,
                         "static_load_N": b.static_load,
                         "min_contact_force_N": b.min_contact_force,
                         "margin_of_static": b.min_contact_force / b.static_load,
                         "lift_off": b.lift_off, "t_lift_off_s": b.t_lift_off,
                         "lift_off_duration_s": b.lift_off_duration,
                         "peak_body_acc_m_s2": b.peak_body_acc, "t_peak_acc_s": b.t_peak_acc,
                         "peak_acc_before_lift_off_m_s2": b.peak_acc_before_lift_off,
                         "extra_tyre_damping_N_s_m": dc,
                         "min_contact_force_with_extra_damping_N": bs.min_contact_force,
                         "lift_off_with_extra_damping": bs.lift_off,
                         "dFmin_dc1_N_per_N_s_m": (bs.min_contact_force - b.min_contact_force)
                         / dc})
    return pd.DataFrame(rows)


#: the bump histories at every step while the wheel crosses the bump and for this long
#: after it (s), every ``BUMP_TAIL_STRIDE``-th step later (the free decay: a 4 ms step
#: still gives about 20 samples per wheel-hop period)
BUMP_FULL_AFTER = 0.3
BUMP_TAIL_STRIDE = 4


def bump_rows(t: np.ndarray, t_bump: float) -> np.ndarray:
    """Indices of the bump history kept in the table: all up to ``t_bump + 0.3 s``, then
    every 4th (the last sample kept)."""
    full = np.flatnonzero(t <= t_bump + BUMP_FULL_AFTER)
    tail = np.arange(full[-1] + 1 if full.size else 0, t.size, BUMP_TAIL_STRIDE)
    return np.unique(np.concatenate([full, tail, [t.size - 1]]))


def bump_time_table(c: Computed) -> pd.DataFrame:
    rows = []
    for model, res in c.bumps.items():
        dof = 1 if model == "m2b" else 2
        for b in res:
            h = b.history
            i = bump_rows(h["t"], c.inp.road.bump.length / (b.speed_km_h / 3.6))
            rows.append(pd.DataFrame({"model": model, "speed_km_h": b.speed_km_h,
                                      "t_s": h["t"][i], "road_m": h["y"][i],
                                      "body_m": h["x"][dof][i], "body_acc_m_s2": h["a"][dof][i],
                                      "travel_m": h["travel"][i],
                                      "tyre_force_N": h["tyre_force_dyn"][i] + b.static_load}))
    return pd.concat(rows, ignore_index=True)


def sine_time_table(c: Computed) -> pd.DataFrame:
    rows = []
    for v, h in c.sine_hist.items():
        rows.append(pd.DataFrame({"speed_km_h": v, "t_s": h["t"], "x1_m": h["x"][0],
                                  "x2_m": h["x"][1], "travel_m": h["x"][1] - h["x"][0],
                                  "body_acc_m_s2": h["a"][1]}))
    return pd.concat(rows, ignore_index=True)


def frf_table(c: Computed) -> pd.DataFrame:
    f = np.geomspace(0.1, 30.0, 1200)
    w = 2 * np.pi * f
    rows = []
    X = chains.frf(c.m2b, w)
    rows.append(pd.DataFrame({"model": "m2b", "case": "default", "f_Hz": f,
                              "x1_gain": np.abs(X[:, 0]), "x2_gain": np.abs(X[:, 1]),
                              "x3_gain": np.nan, "top_acc_gain_s-2": w**2 * np.abs(X[:, 1])}))
    for k2, ch in c.m3.items():
        X = chains.frf(ch, w)
        rows.append(pd.DataFrame({"model": "m3", "case": f"k2 = {k2:g} N/m", "f_Hz": f,
                                  "x1_gain": np.abs(X[:, 0]), "x2_gain": np.abs(X[:, 1]),
                                  "x3_gain": np.abs(X[:, 2]),
                                  "top_acc_gain_s-2": w**2 * np.abs(X[:, 2])}))
    return pd.concat(rows, ignore_index=True)


def sweep_table(c: Computed) -> pd.DataFrame:
    p = c.inp.m2b
    w = p.sweep_values * (2 * np.pi if p.sweep_unit.value == "Hz" else 1.0)
    X = chains.frf(c.m2b, w)
    return pd.DataFrame({"value": p.sweep_values, "unit": p.sweep_unit.value, "omega_rad_s": w,
                         "x1_gain": np.abs(X[:, 0]), "x2_gain": np.abs(X[:, 1]),
                         "body_amplitude_m": np.abs(X[:, 1]) * c.inp.road.sine.amplitude})


def m4_tables(c: Computed) -> dict[str, pd.DataFrame]:
    p = c.inp.m4
    steps = []
    for r in c.m4_rows:
        keep = r.t <= max(p.t_end_long, 5.0) + 1e-12
        idx = thin(int(keep.sum()), 2501)
        steps.append(pd.DataFrame({"gains": r.gains, "t_s": r.t[keep][idx], "y": r.y[keep][idx]}))
    u = c.m4_ultimate
    def fin(v):  # no finite ultimate gain: NaN, with ultimate_gain_exists False
        return v if np.isfinite(v) else np.nan

    zn = pd.DataFrame([{"actuator_lag_s": x.tau, "ultimate_gain_exists": bool(np.isfinite(x.Ku)),
                        "Ku_N_kg_per_m": fin(x.Ku),
                        "Ku_closed_form_N_kg_per_m": fin(x.Ku_closed_form),
                        "Ku_force_N_per_m": fin(x.Ku * p.m), "omega_u_rad_s": x.wu, "Pu_s": x.Pu}
                       for x in u])
    rules = rig.zn_ultimate_rules(u[1].Ku, u[1].Pu)
    rules.insert(0, "plant", f"G with lag {p.actuator_lag_tau:g} s")
    w = np.geomspace(0.1, 1000.0, 1500)
    fr = c.m4_L.frequency_response(w).complex.ravel()
    bode = pd.DataFrame({"omega_rad_s": w, "L_magnitude_dB": 20 * np.log10(np.abs(fr)),
                         "L_phase_deg": np.degrees(np.unwrap(np.angle(fr)))})
    f = c.m4_force
    idx = np.union1d(thin(f.t.size, 2501), np.arange(min(50, f.t.size)))  # keep the kick
    force = pd.DataFrame({"t_s": f.t[idx], "ram_force_N": f.F[idx]})
    mag, ph = rig.tracking(c.m4_T, p.force_frequencies_Hz)
    track = pd.DataFrame({"frequency_Hz": p.force_frequencies_Hz, "T_magnitude": mag,
                          "amplitude_error": mag - 1.0, "T_phase_deg": ph,
                          "in_test_band": (p.force_frequencies_Hz >= p.tracking_band_Hz[0])
                          & (p.force_frequencies_Hz <= p.tracking_band_Hz[1])})
    return {"pid_step": rig.loop_table(c.m4_rows, p), "m4_tracking": track,
            "m4_gain_scan": c.m4_scan, "m4_step_time": pd.concat(steps),
            "m4_ultimate": zn, "m4_zn_rules": rules, "m4_loop_bode": bode,
            "m4_force_time": force, "m4_force_sine": f.sine}


def write_all(c: Computed, out) -> None:
    inp = c.inp
    cases = list(c.m1.values())
    out.table("m1_cases", pd.DataFrame([{
        "case": x.name, "m_kg": x.p.m, "k_N_m": x.p.k, "c_N_s_m": x.p.c, "omega_n_rad_s": x.wn,
        "f_n_Hz": x.wn / (2 * np.pi), "zeta": x.zeta, "c_cr_N_s_m": x.c_cr,
        "omega_d_rad_s": x.wd, "rise_time_s": x.step["RiseTime"],
        "overshoot_pct": x.step["Overshoot"], "peak_time_s": x.step["PeakTime"],
        "settling_time_s": x.step["SettlingTime"], "bandwidth_rad_s": x.bandwidth,
        "peak_gain": float(x.mag.max()), "omega_n_speed_km_h":
            x.wn / body.rate_constant(inp.road.sine.wavelength),
        "transmissibility_peak_speed_km_h": _peak_r(x.zeta) * x.wn
            / body.rate_constant(inp.road.sine.wavelength)} for x in cases]),
        "M1 cases: poles, damping and step metrics (python-control damp and step_info)")
    out.table("m1_step", thin_groups(body.step_table(cases), "case", 3001),
              "M1 unit road-step responses Z/Y (every n-th sample of the step_info record)",
              show=False)
    out.table("m1_bode", body.bode_table(cases), "M1 Bode data of Z/Y", show=False)
    out.table("m1_free", body.free_vibration(inp.m1),
              "M1 free vibration for several damping ratios (source m, k)", show=False)
    out.table("m1_ratio_curves", body.ratio_curves(inp.m1),
              "Magnification and transmissibility against the frequency ratio r", show=False)
    out.table("road_speed_sweep", road_speed_table(c),
              "Steady response to the 6 m road sine against speed (M1 cases, M2b body, M3 "
              "seat); lift_off: tyre force amplitude above the static load", show=False)
    out.table("m2a_sine_speed", ride.m2a_sine_speed(inp),
              "M2a heave and pitch amplitudes for the road sine (wheelbase delay, road damping)",
              show=False)
    out.table("modes", modes_table(c),
              "Undamped natural frequencies, damping ratios and normalised mode shapes")
    out.table("m2b_frf", frf_table(c), "Quarter-car and seat-model frequency responses per m of "
              "road", show=False)
    out.table("m2b_sine_time", thin_groups(sine_time_table(c), "speed_km_h", 2501),
              "Quarter-car time histories for the road sine (ODE integration)", show=False)
    out.table("m2b_source_sweep", sweep_table(c),
              "The source's sweep '0.5 to 0.75 in steps of 0.05' read as input frequency")
    out.table("bump", bump_table(c), "1 - cos bump: peaks, tyre force, lift-off, W_k peak and VDV")
    out.table("bump_margin", bump_margin_table(c), "Lift-off as a margin: minimum contact "
              "force (static + dynamic) against the static load, time off the road, the peak "
              "acceleration before lift-off, and the change with a little tyre damping")
    out.table("bump_time", bump_time_table(c), "Bump time histories (every step until 0.3 s after "
              "the bump, every 4th later)", show=False)
    m2c = c.m2c
    out.table("m2c", pd.DataFrame([{"k_minus_m_w2_N_m": m2c.dyn_stiffness, "r": m2c.r,
                                    "receptance_m_N": m2c.receptance, "x_m": m2c.x,
                                    "f_T_N": m2c.f_T, "T_undamped": m2c.T_undamped}]),
              "M2c forced example (undamped, f0 inferred)")
    for name, df in m4_tables(c).items():
        show = name in ("pid_step", "m4_ultimate", "m4_zn_rules", "m4_force_sine",
                        "m4_tracking", "m4_gain_scan")
        out.table(name, df, _M4_CAPTIONS[name], show=show)
    out.table("m5_cases", roller.case_table([c.m5_coded, *c.m5_cases, *c.m5_plausible]),
              "M5 roller mechanism: as coded, corrected (pulley-diameter sensitivity), "
              "plausible damping")
    steps = [pd.DataFrame({"variant": x.name, "t_s": x.t, "y": x.y,
                           "mass_normalised": x.normalised})
             for x in [c.m5_coded, *c.m5_cases]]
    out.table("m5_step_time", thin_groups(pd.concat(steps), "variant", 1501), "M5 step responses",
              show=False)
    out.table("ride_comfort", c.comfort, "ISO 8608 random road, with assumed inputs: ISO 2631-1 "
              "W_k r.m.s. a_w, r.m.s. suspension travel and dynamic tyre load (M2b, M3), "
              "front-axle deflection and axle force (M2a, which has no unsprung mass), the M2a "
              "seat point a_v (W_k vertical, W_d fore-aft); integrated over a band from the "
              "models' modes clipped to ISO 8608's spatial range, tyre envelopment applied; "
              "not_converged names the values that depend on the band limits",
              columns=["model", "road_class", "speed_km_h", "a_w_m_s2", "seat_a_v_m_s2",
                       "travel_rms_m", "dyn_load_ratio", "axle_deflection_rms_m",
                       "comfort_band", "band_lo_Hz", "band_hi_Hz", "not_converged"])
    out.table("ride_convergence", c.convergence, "Band convergence of every ride r.m.s. value: "
              "relative change when the lower limit is halved or the upper doubled (mode band "
              "and ISO 8608 spatial limit together)", show=False)
    out.table("ride_realisation", ride.realisation_table(c.realisations),
              "Time-domain realisation against the PSD integral (same band)")
    out.table("ride_ratios", ride.ratio_table(c.realisations, inp.road.random.realisation_duration),
              "ISO 2631-1 6.3.1 on the realisations: crest factor, MTVV/a_w (r.m.s. adequate "
              "below 1.5) and VDV/(a_w T^1/4) (below 1.75)")
    out.table("m2b_carpet", c.carpet, "M2b ride/handling carpet (k2 x c2; class and speed of "
              "the payload sweep): W_k a_w, r.m.s. suspension travel and relative dynamic tyre "
              "load sigma_F/F_static", show=False)
    out.table("payload", c.payload, "Payload sensitivity of natural frequencies, comfort, "
              "suspension travel and static sag (band derived per payload)")
    rr = inp.road.random
    out.table("m2a_wheelbase", ride.wheelbase_filter(inp, float(rr.realisation_speed_km_h)),
              "M2a wheelbase filtering: gains with and without the rear-wheel delay", show=False)


_M4_CAPTIONS = {
    "pid_step": "Closed-loop step metrics (python-control step_info; final value by the "
                "final-value theorem; NaN = unstable loop); first_local_max: the first local "
                "maximum of the step; tracking over the test band and the sensitivity peak "
                "M_s",
    "m4_tracking": "Source loop: closed-loop |T(j w)| and phase at the listed frequencies (a "
                   "rig must reproduce the commanded motion)",
    "m4_gain_scan": "All three source gains scaled by one factor: worst tracking error and "
                    "phase lag over the test band, and M_s, without and with the actuator lag",
    "m4_step_time": "Closed-loop step responses",
    "m4_ultimate": "Ultimate gain (in the mass-normalised loop's (N/kg)/m, and times m in "
                   "N/m) and period (none without an actuator lag)",
    "m4_zn_rules": "Ziegler-Nichols ultimate-cycle gains on the plant with the actuator lag",
    "m4_loop_bode": "Open-loop L = C G of the source loop",
    "m4_force_time": "Ram force for the stroke step (derivative filter N)",
    "m4_force_sine": "Ram force amplitude for a sinusoidal stroke",
}


def results(c: Computed) -> dict[str, Any]:
    """Scalars for the template."""
    inp = c.inp
    src, pq = c.m1["source"], c.m1["plausible_quarter"]
    r0 = c.m4_rows[0]
    rr = inp.road.random
    cf = c.comfort
    at50 = cf[(cf.speed_km_h == rr.realisation_speed_km_h)]

    def aw(model, cls):
        row = at50[(at50.model == model) & (at50.road_class == cls)]
        return float(row.a_w_m_s2.iloc[0]) if len(row) else None

    b2 = c.bumps["m2b"]
    corr = next(x for x in c.m5_cases if abs(x.d - inp.m5.d) < 1e-12) if any(
        abs(x.d - inp.m5.d) < 1e-12 for x in c.m5_cases) else c.m5_cases[0]
    p4 = inp.m4
    if p4.plant_form.value == "physical":
        g_latex = (f"G_p = \\frac{{1}}{{{_num(p4.m)} s^2 + {_num(p4.c)} s + {_num(p4.k)}}}")
        plant_words = "the physical plant"
    else:
        g_latex = (f"G = \\frac{{1}}{{s^2 + (c/m)s + k/m}} = \\frac{{1}}{{s^2 + "
                   f"{_num(p4.c / p4.m)} s + {_num(p4.k / p4.m)}}}")
        plant_words = "the mass-normalised plant (the source's code)"
    model = {
        "Y0_mm": 1e3 * inp.road.sine.amplitude, "wavelength": inp.road.sine.wavelength,
        "source_rate": inp.road.sine.source_rate_constant,
        "bump_h_cm": 100 * inp.road.bump.height, "bump_L": inp.road.bump.length,
        "m4_G": g_latex, "m4_plant_words": plant_words,
        "m4_T": (f"T(s) = \\frac{{{_num(p4.kd)} s^2 + {_num(p4.kp)} s + {_num(p4.ki)}}}"
                 f"{{{_poly(np.asarray(c.m4_T.den[0][0], float))}}}"),
        "classes": ", ".join(sorted(rr.classes, key="ABCDEFGH".index)),
        "spatial": list(rr.spatial_band), "contact": rr.contact_length,
        "margin": rr.mode_margin, "tol": rr.convergence_rel_tol,
        "band_lo": float(c.convergence.band_lo_Hz.min()),
        "band_hi": float(c.convergence.band_hi_Hz.max()),
        "f_min": rr.f_min_Hz, "f_max": rr.f_max_Hz,
    }
    return {
        "model": model,
        "m1": {n: {"wn": x.wn, "f_n": x.wn / (2 * np.pi), "zeta": x.zeta, "wd": x.wd,
                   "overshoot": x.step["Overshoot"], "rise": x.step["RiseTime"],
                   "settling": x.step["SettlingTime"], "peak_time": x.step["PeakTime"],
                   "peak_gain": float(x.mag.max()),
                   "v_res": x.wn / body.rate_constant(inp.road.sine.wavelength)}
               for n, x in c.m1.items()},
        "m1_source_mass": src.p.m, "m1_plausible_mass": pq.p.m,
        "m2a_f": (c.m2a_modes.omega / (2 * np.pi)).tolist(),
        "m2a_nodes": c.m2a_cf.z_over_theta.tolist(),
        "m2a_source_w2": c.m2a_cf.source_formula_w2.tolist(),
        "m2b_f": (c.m2b_modes.omega / (2 * np.pi)).tolist(),
        "m2b_zeta": c.m2b_modes.zeta.tolist(), "m2b_peak": c.m2b_peak[0],
        "m2b_peak_speed": c.m2b_peak[1] / body.rate_constant(inp.road.sine.wavelength),
        "m2b_source_det": c.m2b_cf.source_det, "k_tire": inp.m2b.k1,
        "bump": [{"v": b.speed_km_h, "acc": b.peak_body_acc, "travel": b.max_travel,
                  "Fmin": b.min_tyre_force_dyn, "lift": b.lift_off} for b in b2],
        "static_load": b2[0].static_load,
        "m2c_x": c.m2c.x, "m2c_fT": c.m2c.f_T,
        "m3_f": {f"{k:g}": (md.omega / (2 * np.pi)).tolist() for k, md in c.m3_modes.items()},
        "m3_nominal_f": (c.m3_modes[float(inp.m3.k2_cases[0])].omega / (2 * np.pi)).tolist(),
        "m4": {"rise": r0.info["RiseTime"], "settling": r0.info["SettlingTime"],
               "overshoot": r0.info["Overshoot"], "stable": r0.stable,
               "poles": [float(z.real) for z in r0.poles],
               "pm": c.m4_margins.pm_deg, "wgc": c.m4_margins.w_gc,
               "gm_inf": not np.isfinite(c.m4_margins.gm),
               "y2": float(np.interp(2.0, r0.t, r0.y)),
               "Ku_lag": c.m4_ultimate[1].Ku, "tau": inp.m4.actuator_lag_tau,
               "F0_kN_per_m": c.m4_force.F0_plus_per_m / 1e3,
               "rows": {r.gains: {"rise": r.info["RiseTime"], "os": r.info["Overshoot"],
                                  "settle": r.info["SettlingTime"], "stable": r.stable}
                        for r in c.m4_rows},
               "unstable": [r.gains for r in c.m4_rows if not r.stable]},
        "m5": {"coded_wn": c.m5_coded.wn, "coded_cdamp": c.m5_coded.zeta,
               "wn": corr.wn, "zeta": corr.zeta, "tau_slow": -1 / corr.poles.max(),
               "tau_coded": -1 / c.m5_coded.poles.max(), "d": inp.m5.d},
        "ride": {"speed": rr.realisation_speed_km_h,
                 "m2b_B": aw("m2b", "B"), "m2b_C": aw("m2b", "C"),
                 "m3_B": aw("m3", "B"), "m3_C": aw("m3", "C"),
                 "m2a_C": aw("m2a", "C"),
                 "worst_rel": float(ride.realisation_table(c.realisations)
                                    .rel_difference.abs().max())},
    }
