"""The page's conclusions (``out.claim``), each computed from this run's results.

Every verdict the page states (better or worse, lifts off or not, converged or not,
acceptable for a rig or not) is decided here from the results for the inputs used;
the template only renders the claims. Statements about the source document itself
(its slips, its printed values) are claims with ``about="source"``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from vibreport.numerics import iso2631, iso8608

from . import body, ride

if TYPE_CHECKING:
    from .pipeline import Computed

#: the figures the source prints that the claims about the source quote
SOURCE = {"mass": 25000.0, "k": 25000.0, "det_q2": -3.0976e10, "det_q3": -6.789e6,
          "x": 1.58e-9, "f_T": 7.946, "max_force": 0.02, "rate": 0.2909,
          "sweep": "0.5 to 0.75 in steps of 0.05"}


def sig(x: float, n: int = 3) -> str:
    """``x`` to ``n`` significant digits, without an exponent for everyday magnitudes."""
    if x is None or not np.isfinite(x):
        return "undefined"
    if x == 0:
        return "0"
    mag = int(np.floor(np.log10(abs(x))))
    if -4 <= mag < 6:
        dec = max(n - 1 - mag, 0)
        return f"{x:.{dec}f}"
    return f"{x:.{n - 1}e}"


def pct(x: float, n: int = 2) -> str:
    return f"{sig(100 * x, n)} %"


def signed_pct(x: float, n: int = 2) -> str:
    s = sig(100 * x, n)
    return f"{'+' if x >= 0 else ''}{s} %"


def _row(df, **kw):
    m = np.ones(len(df), dtype=bool)
    for k, v in kw.items():
        m &= (df[k] == v).to_numpy()
    return df[m]


def make_all(c: Computed, out) -> None:
    for fn in (_summary, _decision, _m1, _m2a, _m2b, _bump, _m2c, _m3, _m4, _m5, _ride,
               _ambiguities):
        fn(c, out)


# --------------------------------------------------------------------------- helpers


def _ride_speed(c: Computed) -> float:
    """The speed the page quotes: the realisation speed if it is one of the random-road
    speeds, else the highest of them."""
    sp = np.asarray(c.inp.road.random.speeds_km_h, dtype=float)
    v = c.inp.road.random.realisation_speed_km_h
    return float(v) if np.any(np.isclose(sp, v)) else float(sp.max())


def _class_order(classes) -> list[str]:
    return sorted(classes, key=iso8608.CLASSES.index)


def _quote_class(c: Computed) -> str:
    """The class the page quotes: C if it is run, else the roughest one run."""
    cl = _class_order(c.inp.road.random.classes)
    return "C" if "C" in cl else cl[-1]


def _comfort(c: Computed, model: str, cls: str, v: float):
    r = _row(c.comfort, model=model, road_class=cls)
    r = r[np.isclose(r.speed_km_h.to_numpy(dtype=float), v)]
    return r.iloc[0]


def _converged(c: Computed, model: str, v: float, quantity: str) -> bool:
    r = _row(c.convergence, model=model, quantity=quantity)
    r = r[np.isclose(r.speed_km_h.to_numpy(dtype=float), v)]
    return bool(r.converged.iloc[0])


def _zeta(z: float) -> str:
    if not np.isfinite(z):
        return "undefined"
    return sig(z, 2) + (" (overdamped)" if z >= 1 else "")


def _first_upper(text: str) -> str:
    return text[:1].upper() + text[1:]


# --------------------------------------------------------------------------- summary


def _summary(c: Computed, out) -> None:
    md = c.m2b_modes.omega / (2 * np.pi)
    v, cls = _ride_speed(c), _quote_class(c)
    b = _comfort(c, "m2b", cls, v)
    r0 = c.m4_rows[0]
    lo, hi = c.inp.m4.tracking_band_Hz
    err = _track_err(c)
    out.claim("summary",
              f"Vibration models of a vehicle and a PID test rig rebuilt from a student "
              f"portfolio, with assumed inputs: quarter-car modes at {sig(md[0])} and "
              f"{sig(md[1])} Hz, a_w = {sig(b.a_w_m_s2, 2)} m/s² on an ISO 8608 class {cls} "
              f"road at {sig(v, 2)} km/h ({b.comfort_band}); the rig loop "
              + (f"tracks within {pct(err, 2)} over {sig(lo, 2)}–{sig(hi, 2)} Hz"
                 if r0.stable else "is unstable")
              + ". The portfolio's printed numbers are mostly wrong (a 25-tonne body, a "
              "determinant called an eigenvalue, a Ziegler–Nichols table for a plant without "
              "an ultimate gain).",
              verdict=b.comfort_band, value=float(b.a_w_m_s2), unit="m/s^2",
              evidence=["table:ride_comfort", "table:pid_step"])


def _track_err(c: Computed) -> float:
    r0 = c.m4_rows[0]
    if not r0.stable:
        return float("nan")
    from . import rig

    return rig.band_tracking(r0.T, *c.inp.m4.tracking_band_Hz)[0]


# --------------------------------------------------------------------------- decision


def _decision(c: Computed, out) -> None:
    inp = c.inp
    md2b = c.m2b_modes.omega / (2 * np.pi)
    md2a = c.m2a_modes.omega / (2 * np.pi)
    rate = body.rate_constant(inp.road.sine.wavelength)
    v, cls = _ride_speed(c), _quote_class(c)
    classes = _class_order(inp.road.random.classes)
    m2b = [(_comfort(c, "m2b", k, v)) for k in classes]
    m3 = _comfort(c, "m3", cls, v)
    out.claim("ride_numbers",
              f"**With assumed inputs** (sprung mass {sig(inp.m2b.m2)} kg and the other M2b inputs): "
              f"the quarter-car body mode is at {sig(md2b[0])} Hz and wheel hop at "
              f"{sig(md2b[1])} Hz; the two pitch-bounce modes of the whole body are at "
              f"{sig(md2a[0])} and {sig(md2a[1])} Hz. On the {sig(inp.road.sine.wavelength, 2)} m "
              f"road sine the body amplitude peaks at {sig(c.m2b_peak[0])} times the road "
              f"amplitude, at {sig(c.m2b_peak[1] / rate)} km/h. On ISO 8608 roads at "
              f"{sig(v, 2)} km/h the W_k-weighted body acceleration is "
              + ", ".join(f"{sig(r.a_w_m_s2, 2)} m/s² (class {r.road_class})" for r in m2b)
              + f"; at the seat of the 3-DOF model it is {sig(m3.a_w_m_s2, 2)} m/s² on class "
              f"{cls}, with a suspension travel of {sig(1e3 * m3.travel_rms_m)} mm r.m.s.",
              verdict=f"class {cls}: " + _comfort(c, "m2b", cls, v).comfort_band,
              value=float(_comfort(c, "m2b", cls, v).a_w_m_s2), unit="m/s^2",
              evidence=["table:modes", "table:ride_comfort", "figure:ride_comfort"])
    _bump_verdict(c, out)
    out.claim("source_wrong",
              f"The portfolio's printed numbers cannot be used: the Q1 body mass of "
              f"{sig(SOURCE['mass'])} kg (\"25 tonnes\") is about ten times a Jeep and gives a "
              f"{sig(np.sqrt(SOURCE['k'] / SOURCE['mass']) / (2 * np.pi), 2)} Hz body; the "
              f"\"eigen-value\" {SOURCE['det_q2']:.5g} is the determinant −k_tire² of an "
              "upside-down quarter car evaluated away from the natural frequencies; the forced "
              f"example's {SOURCE['x']:.3g} m has the wrong exponent; the \"maximum ram force\" "
              f"{SOURCE['max_force']:g} kN is a compliance; a Ziegler–Nichols ultimate-cycle "
              "table is offered for a plant with no finite ultimate gain; the roller code "
              "uses c1 + c2 where d² belongs and doubles the damping.",
              verdict="not usable", about="source", evidence=["table:m2c", "table:m5_cases"])
    _rig_verdict(c, out)


def _bump_verdict(c: Computed, out) -> None:
    bm = c.bumps["m2b"]
    sens = c.bumps_sens["m2b"]
    dc = c.inp.road.bump.tyre_damping_sensitivity
    parts = []
    lifts = [b for b in bm if b.lift_off]
    for b, bs in zip(bm, sens, strict=True):
        m = b.min_contact_force / b.static_load
        s = (f"at {sig(b.speed_km_h, 2)} km/h the minimum contact force is "
             f"{sig(b.min_contact_force)} N ({signed_pct(m, 2)} of the static "
             f"{sig(b.static_load / 1e3)} kN)")
        if b.lift_off:
            s += f", off the road for {sig(1e3 * b.lift_off_duration, 2)} ms"
        if (bs.lift_off != b.lift_off) or abs(m) < 0.05:
            s += (f"; {sig(dc, 2)} N s/m of tyre damping makes it {sig(bs.min_contact_force)} N"
                  + (" (no lift-off)" if not bs.lift_off else " (still lifts off)"))
        parts.append(s)
    edge = [b for b in bm if abs(b.min_contact_force / b.static_load) < 0.05]
    verdict = ("lift-off at " + ", ".join(f"{sig(b.speed_km_h, 2)}" for b in lifts) + " km/h"
               if lifts else "no lift-off")
    if edge:
        verdict += "; within 5 % of the static load at " + ", ".join(
            f"{sig(b.speed_km_h, 2)}" for b in edge) + " km/h"
    text = (f"Bump ({sig(100 * c.inp.road.bump.height, 2)} cm × "
            f"{sig(c.inp.road.bump.length, 2)} m, M2b): " + "; ".join(parts) + ". ")
    if lifts:
        text += ("The linear results are not valid after lift-off; a margin within a few "
                 "per cent of the static load is a knife edge that small changes of the "
                 "assumed inputs reverse.")
    else:
        text += "The wheel stays on the road at every speed run."
    worst = min(bm, key=lambda b: b.min_contact_force)
    out.claim("bump_verdict", text, verdict=verdict, value=worst.min_contact_force, unit="N",
              evidence=["table:bump_margin", "figure:bump_response"])


def _rig_verdict(c: Computed, out) -> None:
    p = c.inp.m4
    r0 = c.m4_rows[0]
    lo, hi = p.tracking_band_Hz
    tol = p.tracking_tolerance
    if not r0.stable:
        out.claim("rig_verdict", "The source gains make the rig loop unstable with the inputs "
                  "used; no tracking can be judged.", verdict="unstable",
                  evidence=["table:pid_step"])
        return
    from . import rig

    err, lag_ = rig.band_tracking(r0.T, lo, hi)
    ff = np.asarray(p.force_frequencies_Hz, dtype=float)
    ff = ff[(ff >= lo) & (ff <= hi)]
    if ff.size < 2:
        ff = np.array([lo, np.sqrt(lo * hi), hi])
    mag, _ = rig.tracking(r0.T, ff)
    slow = max(r0.poles, key=lambda z: z.real)
    zeros = np.sort_complex(r0.T.zeros())
    near = zeros[np.argmin(np.abs(zeros - slow))] if zeros.size else np.nan
    ok = err <= tol
    text = (f"Judged as a rig, by its tracking: the source loop's |T| is "
            f"{', '.join(sig(x) for x in mag)} at {', '.join(sig(f, 2) for f in ff)} Hz, an "
            f"amplitude error of up to {pct(err, 2)} over the test band with "
            f"a phase lag of up to {sig(lag_, 2)}°; ")
    if np.isfinite(np.real(near)) and abs(near - slow) < 0.25 * abs(slow):
        text += (f"the cause is the slow closed-loop pole at {sig(np.real(slow))} beside the "
                 f"zero at {sig(np.real(near))}. ")
    else:
        text += f"its slowest closed-loop pole is at {sig(np.real(slow))}. "
    scan = c.m4_scan
    good = scan[(scan.tracking_error_max_with_lag <= tol) & (scan.M_s_with_lag <= p.M_s_max)
                & scan.stable_with_lag]
    if len(good):
        k = float(good.gain_factor.min())
        text += (f"Scaling all three gains by {sig(k, 2)} keeps the error within "
                 f"{pct(tol, 2)} with M_s ≤ {sig(p.M_s_max, 2)} even with the "
                 f"{sig(p.actuator_lag_tau, 2)} s actuator lag.")
    else:
        text += (f"No common scaling of the gains in the scan keeps the error within "
                 f"{pct(tol, 2)} and M_s ≤ {sig(p.M_s_max, 2)} with the "
                 f"{sig(p.actuator_lag_tau, 2)} s actuator lag: the loop structure (the pole "
                 "beside the zero) must change, e.g. a set-point feedforward or a lower ki/kp.")
    out.claim("rig_verdict", text,
              verdict=("tracks within tolerance" if ok else
                       f"tracking error {pct(err, 2)} > {pct(tol, 2)}"),
              value=err, evidence=["table:m4_tracking", "table:m4_gain_scan",
                                   "figure:m4_step"])
    dom = next(r for r in c.m4_rows if r.role == "d_on_measurement")
    if dom.stable:
        b0, b1 = float(control_bw(r0.T)), float(control_bw(dom.T))
        m_src = rig.tracking(r0.T, [hi])[0][0]
        m_dom = rig.tracking(dom.T, [hi])[0][0]
        worse = b1 < b0
        out.claim("rig_d_on_measurement",
                  f"Putting the derivative on the measurement removes the derivative kick but, "
                  f"with the same gains, changes the closed-loop bandwidth from {sig(b0)} to "
                  f"{sig(b1)} rad/s and |T| at {sig(hi, 2)} Hz from {sig(m_src)} to "
                  f"{sig(m_dom)}: on a vibration rig it is "
                  + ("harmful" if worse else "no loss") + ".",
                  verdict="harmful" if worse else "no loss", value=b1, unit="rad/s",
                  evidence=["table:pid_step"])
    else:
        out.claim("rig_d_on_measurement", "Derivative on the measurement makes the loop "
                  "unstable with the inputs used.", verdict="unstable",
                  evidence=["table:pid_step"])
    u = c.m4_ultimate[1]
    out.claim("next_steps",
              "What to do next: measure or look up the real corner masses, spring rates and "
              "damper rates and replace the assumed inputs (marked in the inputs table); tune "
              "the rig from a model that includes the actuator or servo-valve lag (with τ = "
              f"{sig(p.actuator_lag_tau, 2)} s the ultimate gain is {sig(u.Ku)} (N/kg)/m, i.e. "
              f"{sig(u.Ku * p.m / 1e3)} kN/m), and judge it by |T| and M_s over the test band; "
              "treat the roller damping data as suspect.",
              verdict="replace the assumed inputs", evidence=["table:m4_ultimate"])


def control_bw(T) -> float:
    import control

    return float(control.bandwidth(T))


# --------------------------------------------------------------------------- M1


def _m1(c: Computed, out) -> None:
    rate = body.rate_constant(c.inp.road.sine.wavelength)
    src, pq = c.m1["source"], c.m1["plausible_quarter"]
    zf = 100 * np.exp(-np.pi * src.zeta / np.sqrt(1 - src.zeta**2)) if src.zeta < 1 else 0.0
    os_ = src.step["Overshoot"]
    cmp = "more" if os_ > zf else "less"
    out.claim("m1_step",
              f"For the source case damp() gives ω_n = {sig(src.wn, 4)} rad/s and ζ = "
              f"{sig(src.zeta)}. The unit road step overshoots by {sig(os_)} % (rise "
              f"{sig(src.step['RiseTime'])} s, 2 % settling {sig(src.step['SettlingTime'])} s), "
              f"{cmp} than the {sig(zf)} % of a zero-free second-order system with the same ζ"
              + (", because of the damper zero at −k/c." if os_ > zf else "."),
              verdict=cmp, value=os_, unit="%", evidence=["figure:m1_step", "table:m1_cases"])
    parts = []
    for case in (src, pq):
        z = case.zeta
        r_pk = 1.0 if z == 0 else body.transmissibility_peak(z)[0]
        parts.append(f"{case.name.replace('_', ' ')}: |Z/Y| peaks at "
                     f"{sig(r_pk * case.wn / rate)} km/h (ω_n at {sig(case.wn / rate)} km/h)")
    out.claim("m1_resonance",
              "Resonance speeds on the road sine, from the peaks of |Z/Y|: " + "; ".join(parts)
              + ".", verdict="peak below the ω_n speed" if src.zeta > 0 else "at the ω_n speed",
              value=float(body.transmissibility_peak(src.zeta)[0] * src.wn / rate)
              if src.zeta > 0 else float(src.wn / rate), unit="km/h",
              evidence=["table:m1_cases", "figure:road_speed_sweep"])


# --------------------------------------------------------------------------- M2a


def _m2a(c: Computed, out) -> None:
    cf = c.m2a_cf
    f = c.m2a_modes.omega / (2 * np.pi)
    lf, lr = c.inp.m2a.l_f, c.inp.m2a.l_r
    descr = []
    for i in range(2):
        x = cf.z_over_theta[i]
        where = f"{sig(abs(x))} m {'ahead of' if x > 0 else 'behind'} the CG"
        ratio = cf.front_rear_ratio[i]
        kind = ("mostly front-end" if ratio > 2 else "mostly rear-end" if ratio < 0.5
                else "bounce-pitch")
        descr.append(f"mode {i + 1} at {sig(f[i], 4)} Hz has its node {where} "
                     f"(front/rear amplitude {sig(ratio, 2)}: {kind} motion)")
    out.claim("m2a_modes", "Pitch-bounce: " + "; ".join(descr) + f" (dynamic index "
              f"{sig(cf.dynamic_index, 2)}, axles at {sig(lf)} m ahead and {sig(lr)} m "
              "behind).", verdict=descr[0].split(": ")[-1].rstrip(" motion)"),
              evidence=["figure:m2a_modes", "table:modes"])
    w2 = cf.source_formula_w2[0]
    out.claim("m2a_source_formula",
              "The source's printed frequency formula, with (α+γ)²/4 + β²/r_y² under the root, "
              f"gives ω² = {sig(w2)} s⁻² for the lower mode"
              + (", which is impossible" if w2 < 0 else " (positive here, but still not the "
                 "eigenvalue)")
              + "; the term under the root must be ((α−γ)/2)² + β²/r_y².",
              verdict="impossible" if w2 < 0 else "wrong", value=w2, unit="s^-2",
              about="source", evidence=["table:modes"])
    v, cls = _ride_speed(c), _quote_class(c)
    r = _comfort(c, "m2a", cls, v)
    d = r.seat_a_v_m_s2 / r.a_w_m_s2 - 1
    p = c.inp.m2a
    ok = _converged(c, "m2a", v, "seat_a_wz") and _converged(c, "m2a", v, "seat_a_wx")
    out.claim("m2a_seat",
              f"At a seat {sig(p.seat_x_behind_cg, 2)} m behind and "
              f"{sig(p.seat_height_above_cg, 2)} m above the CG of M2a (class {cls}, "
              f"{sig(v, 2)} km/h) the multi-axis ISO 2631-1 value is a_v = "
              f"{sig(r.seat_a_v_m_s2, 2)} m/s² (W_k vertical {sig(r.seat_a_wz_m_s2, 2)}, W_d "
              f"fore-aft {sig(r.seat_a_wx_m_s2, 2)}), {signed_pct(d, 2)} against the "
              f"{sig(r.a_w_m_s2, 2)} m/s² of CG heave: \"{r.comfort_band}\" by Annex C"
              + ("" if ok else " (not converged in the band limits: see the convergence table)")
              + ".", verdict=r.comfort_band, value=float(r.seat_a_v_m_s2), unit="m/s^2",
              evidence=["table:ride_comfort", "table:ride_convergence"])


# --------------------------------------------------------------------------- M2b


def _m2b(c: Computed, out) -> None:
    f = c.m2b_modes.omega / (2 * np.pi)
    z = c.m2b_modes.zeta
    out.claim("m2b_modes",
              f"The quarter car has modes at {sig(f[0], 4)} and {sig(f[1], 4)} Hz with damping "
              f"ratios {_zeta(z[0])} and {_zeta(z[1])}; mode-shape ratios x1/x2 = "
              f"{sig(c.m2b_cf.ratio[0])} (bounce) and {sig(c.m2b_cf.ratio[1])} (wheel hop).",
              verdict="two modes", value=float(f[0]), unit="Hz",
              evidence=["table:modes", "figure:m2b_modes", "figure:m2b_frf"])
    k1 = c.inp.m2b.k1
    det = c.m2b_cf.source_det
    rel = det / SOURCE["det_q2"] - 1
    out.claim("m2b_source_det",
              f"The source's \"eigen-value\" {SOURCE['det_q2']:.5g} is det([[r1, −k_tire], "
              "[−k_tire, r2]]) at the two uncoupled frequencies, where r1 = k_tire and r2 = 0, so "
              f"det = −k_tire² = {det:.5g} with k_tire = {sig(k1)} N/m ({signed_pct(rel, 2)}; "
              "k_tire is back-solved from this number, so the agreement confirms the diagnosis "
              "only). At the true natural frequencies the determinant is 0.",
              verdict="explained" if abs(rel) < 0.005 else "not matched with this k1",
              value=det, about="source", evidence=["table:modes"])


def _bump(c: Computed, out) -> None:
    parts = []
    for b in c.bumps["m2b"]:
        s = (f"at {sig(b.speed_km_h, 2)} km/h the peak body acceleration is "
             f"{sig(b.peak_body_acc)} m/s² at {sig(b.t_peak_acc)} s")
        if b.lift_off:
            s += (f", after lift-off at {sig(b.t_lift_off)} s (the last peak before lift-off: "
                  f"{sig(b.peak_acc_before_lift_off)} m/s²)" if b.t_peak_acc > b.t_lift_off
                  else f", before lift-off at {sig(b.t_lift_off)} s")
        s += f", maximum travel {sig(1e3 * b.max_travel)} mm"
        parts.append(s)
    worst = max(c.bumps["m2b"], key=lambda b: b.peak_body_acc)
    out.claim("bump_details", "M2b bump responses: " + "; ".join(parts) + ".",
              verdict="peak " + sig(worst.peak_body_acc) + " m/s²",
              value=worst.peak_body_acc, unit="m/s^2",
              evidence=["table:bump", "table:bump_margin", "figure:bump_response"])
    from .tables import bump_table

    bt = bump_table(c)
    rows = bt[bt.model == "m2b"]
    bad = rows[~rows.rms_adequate.astype(bool)]
    out.claim("bump_vdv",
              "For the bump, r.m.s. underestimates the severity (ISO 2631-1 6.3.1): "
              + "; ".join(f"{sig(r.speed_km_h, 2)} km/h: MTVV/a_w = {sig(r.mtvv_ratio, 2)}, "
                          f"VDV/(a_w T^1/4) = {sig(r.vdv_ratio, 2)}"
                          for r in rows.itertuples())
              + ": use the VDV "
              + (f"at {', '.join(sig(s, 2) for s in bad.speed_km_h)} km/h (ratios above 1.5 "
                 "and 1.75)." if len(bad) else "only as a supplement (ratios below 1.5 and "
                 "1.75)."),
              verdict="VDV needed" if len(bad) else "r.m.s. adequate",
              value=float(rows.vdv_ratio.max()), evidence=["table:bump"])


def _m2c(c: Computed, out) -> None:
    x = c.m2c
    rel_f = x.f_T / SOURCE["f_T"] - 1
    out.claim("m2c",
              f"With the printed k, m and ω and the inferred f0 = {sig(c.inp.m2c.f0)} N, x = "
              f"{x.x:.4g} m and f_T = {sig(x.f_T, 4)} N: the source's f_T = {SOURCE['f_T']} N "
              f"agrees ({signed_pct(rel_f, 2)}, but f0 is back-solved from it); its x = "
              f"{SOURCE['x']:.3g} m is off by a factor {x.x / SOURCE['x']:.3g}, and the "
              "undamped identity f_T = k x fails for the printed pair.",
              verdict="x has the wrong exponent", value=x.x, unit="m", about="source",
              evidence=["table:m2c", "figure:m2c_transmissibility"])


# --------------------------------------------------------------------------- M3


def _m3(c: Computed, out) -> None:
    k2 = float(c.inp.m3.k2_cases[0])
    f = c.m3_modes[k2].omega / (2 * np.pi)
    z = c.m3_modes[k2].zeta
    out.claim("m3_modes",
              f"M3 (k2 = {sig(k2)} N/m): natural frequencies {sig(f[0])}, {sig(f[1])} and "
              f"{sig(f[2])} Hz (body, seat, wheel hop), damping ratios "
              f"{', '.join(_zeta(x) for x in z)}.",
              verdict="three modes", value=float(f[0]), unit="Hz",
              evidence=["figure:m3_modes", "table:modes"])
    v = _ride_speed(c)
    classes = _class_order(c.inp.road.random.classes)
    worst = _comfort(c, "m3", classes[-1], v)
    lim = c.inp.road.random.travel_limit_m
    sigma = worst.travel_rms_m
    risky = 3 * sigma > lim
    soft = "soft, lightly damped" if np.isfinite(z[0]) and z[0] < 0.2 else "body"
    text = (f"The seat of M3 is \"{worst.comfort_band}\" on class {classes[-1]} at "
            f"{sig(v, 2)} km/h (a_w = {sig(worst.a_w_m_s2, 2)} m/s²; {soft} mode at "
            f"{sig(f[0])} Hz, ζ = {_zeta(z[0])}); its suspension travel is "
            f"{sig(1e3 * sigma)} mm r.m.s. (3σ = {sig(3e3 * sigma)} mm against the assumed "
            f"{sig(1e3 * lim)} mm to the bump stop, which it reaches with probability "
            f"{sig(worst.p_travel_exceeds_limit, 2)})")
    if risky and worst.comfort_band == iso2631.comfort_band(0.0):
        text += ": the comfort is bought with travel, in bump-stop territory."
    elif risky:
        text += ": bump-stop territory."
    else:
        text += "."
    out.claim("m3_comfort_travel", text,
              verdict="travel exceeds the bump-stop clearance at 3σ" if risky
              else "travel within the clearance at 3σ",
              value=float(3 * sigma), unit="m", evidence=["table:ride_comfort"])
    out.claim("m3_source_det",
              f"The Q3 \"eigen-value\" {SOURCE['det_q3']:.4g} cannot be reproduced by any "
              "pairing of the listed values (it would need a coupling stiffness of "
              f"{sig(np.sqrt(-SOURCE['det_q3']), 5)} N/m).",
              verdict="not reproducible", about="source", evidence=["table:modes"])


# --------------------------------------------------------------------------- M4


def _m4(c: Computed, out) -> None:
    p = c.inp.m4
    r0 = c.m4_rows[0]
    m = c.m4_margins
    from . import rig

    if r0.stable:
        y2 = float(np.interp(p.t_end, r0.t, r0.y))
        tl, yl = rig.first_local_max_exact(r0.T, float(r0.t[-1]))
        out.claim("m4_step",
                  "The closed-loop poles are " + ", ".join(rig._cfmt(z) for z in r0.poles)
                  + f". The step rises in {sig(r0.info['RiseTime'], 2)} s"
                  + (f", reaches a first local maximum of {sig(yl)} at {sig(tl)} s" if
                     np.isfinite(tl) else "")
                  + f" and is at {sig(y2)} at the end of the source's {sig(p.t_end, 2)} s "
                  f"window; {pct(p.settle_band, 2)} settling takes "
                  f"{sig(r0.info['SettlingTime'])} s, overshoot {sig(r0.info['Overshoot'], 2)} %.",
                  verdict="settled" if r0.info["SettlingTime"] <= p.t_end else
                  "not settled in the source's window", value=r0.info["SettlingTime"], unit="s",
                  evidence=["figure:m4_step", "table:pid_step"])
        gm = "infinite" if not np.isfinite(m.gm) else sig(m.gm)
        lagged = next(r for r in c.m4_rows if r.role == "source_lag")
        ms_lag = rig.sensitivity_peak(lagged.L)[0] if lagged.stable else float("nan")
        pm_lag = rig.margins(lagged.L, lagged.T).pm_deg if lagged.stable else float("nan")
        out.claim("m4_margins",
                  f"Phase margin {sig(m.pm_deg)}° at {sig(m.w_gc, 4)} rad/s, gain margin {gm}; "
                  f"with the {sig(p.actuator_lag_tau, 2)} s actuator lag the phase margin is "
                  f"{sig(pm_lag, 2)}° and M_s = {sig(ms_lag)}: the source gains are "
                  + ("robust" if np.isfinite(ms_lag) and ms_lag <= p.M_s_max else "not robust")
                  + f" (M_s ≤ {sig(p.M_s_max, 2)}).",
                  verdict="robust" if np.isfinite(ms_lag) and ms_lag <= p.M_s_max
                  else "not robust", value=ms_lag, evidence=["figure:m4_loop_bode",
                                                             "table:pid_step"])
    else:
        out.claim("m4_step", "The source gains give an unstable loop with the inputs used; "
                  "poles " + ", ".join(rig._cfmt(z) for z in r0.poles) + ".",
                  verdict="unstable", evidence=["table:pid_step"])
        out.claim("m4_margins", "No margins: the loop is unstable.", verdict="unstable",
                  evidence=["table:pid_step"])
    a1, a0 = p.c / p.m, p.k / p.m
    out.claim("m4_no_ultimate",
              f"With P control the characteristic polynomial s² + {sig(a1)} s + ({sig(a0)} + K) "
              + (f"is stable for every K > −{sig(a0)}" if a1 > 0 else
                 f"oscillates undamped for every K > −{sig(a0)}")
              + ", so no finite ultimate gain exists and the source's ultimate-cycle table "
              "cannot be applied to the bare plant.",
              verdict="no ultimate gain", evidence=["table:m4_ultimate"])
    lim = p.overshoot_limit_pct
    alt = [r for r in c.m4_rows if r.role in ("zn_reaction", "cohen_coon", "zn_ultimate")]
    over = [r for r in alt if r.stable and r.info["Overshoot"] > lim]
    out.claim("m4_alternatives",
              "The tuning rules that exist for this plant give: "
              + "; ".join(f"{r.gains}: {sig(r.info['Overshoot'])} % overshoot, settling "
                          f"{sig(r.info['SettlingTime'], 2)} s" for r in alt if r.stable)
              + (f". Above the {sig(lim, 2)} % a rig accepts, they are starting values, not a "
                 "design: the ultimate-cycle rules aim at quarter-amplitude decay." if over
                 else f". All stay within {sig(lim, 2)} % overshoot."),
              verdict=("unacceptable overshoot" if over else "acceptable"),
              value=max((r.info["Overshoot"] for r in alt if r.stable), default=float("nan")),
              unit="%", evidence=["table:pid_step", "figure:m4_zn_compare"])
    other = next(r for r in c.m4_rows if r.role == "other_form")
    if other.stable and r0.stable:
        slower = other.info["RiseTime"] > r0.info["RiseTime"]
        out.claim("m4_plant_form",
                  f"The same gain numbers applied to the {other.plant} plant give a rise time of "
                  f"{sig(other.info['RiseTime'])} s against {sig(r0.info['RiseTime'])} s: "
                  "the numbers mean nothing until the plant's units are fixed.",
                  verdict="slower" if slower else "faster", value=other.info["RiseTime"],
                  unit="s", evidence=["table:pid_step"])
    else:
        out.claim("m4_plant_form", f"The same gain numbers on the {other.plant} plant give "
                  + ("an unstable loop." if not other.stable else "a stable loop, while the "
                     "configured plant's loop is unstable."),
                  verdict="unstable" if not other.stable else "stable",
                  evidence=["table:pid_step"])
    fo = c.m4_force
    out.claim("m4_force",
              f"Ram force: holding a stroke takes k = {sig(p.k / 1e3, 2)} kN per metre; following "
              f"a step with the filtered derivative takes a kick of {sig(fo.F0_plus_per_m / 1e3, 4)} "
              f"kN per metre. The kick is (kp + kd N) m: it scales with the assumed derivative "
              f"filter N = {sig(p.derivative_filter_N)} rad/s and is an impulse without it.",
              verdict="kick set by N", value=fo.F0_plus_per_m, unit="N/m",
              evidence=["figure:m4_force", "table:m4_force_sine"])
    bad = [r.gains for r in c.m4_rows if not r.stable]
    out.claim("m4_unstable",
              ("The gain set(s) " + ", ".join(bad) + " make the loop unstable: they are "
               "reported with their poles, and their step metrics are undefined.") if bad else
              "Every gain set run gives a stable loop.",
              verdict="unstable rows" if bad else "all stable", value=float(len(bad)),
              evidence=["table:pid_step"])


# --------------------------------------------------------------------------- M5


def _m5(c: Computed, out) -> None:
    cd = c.m5_coded
    corr = next((x for x in c.m5_cases if abs(x.d - c.inp.m5.d) < 1e-12), c.m5_cases[0])
    t_c, t_k = -1 / corr.poles.max(), -1 / cd.poles.max()
    out.claim("m5",
              f"As coded, Wn = {sig(cd.wn, 5)} rad/s and c_damp = {sig(cd.zeta, 5)}; corrected "
              f"with d = {sig(corr.d, 2)} m, ω_n = {sig(corr.wn, 5)} rad/s and ζ = "
              f"{sig(corr.zeta, 4)}. The slow time constant is {sig(t_c)} s corrected against "
              f"{sig(t_k)} s as coded (ratio {sig(t_k / t_c, 3)}).",
              verdict=f"time constant x {sig(t_k / t_c, 2)} as coded", value=t_k / t_c,
              evidence=["table:m5_cases", "figure:m5_response"])


# --------------------------------------------------------------------------- ride


def _ride(c: Computed, out) -> None:
    v, cls = _ride_speed(c), _quote_class(c)
    classes = _class_order(c.inp.road.random.classes)
    if len(classes) > 1:
        a = _comfort(c, "m2b", classes[0], v).a_w_m_s2
        b = _comfort(c, "m2b", classes[1], v).a_w_m_s2
        ratio = b / a
        out.claim("ride_classes",
                  f"The weighted r.m.s. scales with the square root of the class level: "
                  f"×{sig(ratio, 3)} from class {classes[0]} to {classes[1]} (the levels differ "
                  f"by ×{sig(iso8608.class_gd0(classes[1]) / iso8608.class_gd0(classes[0]), 2)}).",
                  verdict=f"x {sig(ratio, 3)}", value=ratio, evidence=["table:ride_comfort"])
    else:
        out.claim("ride_classes", f"One road class is run ({classes[0]}).",
                  verdict="one class", evidence=["table:ride_comfort"])
    r = _comfort(c, "m2b", cls, v)
    out.claim("ride_quarter",
              f"Class {cls} at {sig(v, 2)} km/h gives a_w = {sig(r.a_w_m_s2, 2)} m/s² at the body "
              f"of the quarter car: \"{r.comfort_band}\" by ISO 2631-1 Annex C, whose ranges "
              "overlap and are meant for public transport; a single-axis body value is not the "
              "seat value. Suspension travel "
              f"{sig(1e3 * r.travel_rms_m)} mm r.m.s., relative dynamic tyre load σ_F/F_static "
              f"= {sig(r.dyn_load_ratio)}.",
              verdict=r.comfort_band, value=float(r.a_w_m_s2), unit="m/s^2",
              evidence=["table:ride_comfort", "figure:ride_comfort"])
    cv = c.convergence
    bad = cv[~cv.converged.astype(bool)]
    lo = float(cv.band_lo_Hz.min())
    hi = float(cv.band_hi_Hz.max())
    text = (f"Every ride value is integrated over a band holding each model's modes with a "
            f"margin (here {sig(lo, 2)}–{sig(hi, 3)} Hz), clipped to ISO 8608's spatial range "
            f"{sig(c.inp.road.random.spatial_band[0], 2)}–"
            f"{sig(c.inp.road.random.spatial_band[1], 3)} cycles/m, on a road enveloped over a "
            f"{sig(c.inp.road.random.contact_length, 2)} m contact patch; halving the lower or "
            "doubling the upper limit ")
    if len(bad):
        names = sorted({f"{m} {q}" for m, q in zip(bad.model, bad.meaning, strict=True)})
        text += (f"changes these by more than {pct(c.inp.road.random.convergence_rel_tol, 2)}, "
                 "so they are flagged as not converged: " + ", ".join(names) + ". "
                 + _first_upper(str(bad.reason.iloc[0])) + ".")
    else:
        text += (f"changes none of them by more than "
                 f"{pct(c.inp.road.random.convergence_rel_tol, 2)}.")
    out.claim("ride_convergence", text,
              verdict=f"{len(bad)} not converged" if len(bad) else "all converged",
              value=float(len(bad)), evidence=["table:ride_convergence"])
    pl = c.payload
    rows = []
    for model in ("m2b", "m3"):
        g = pl[(pl.model == model) & (pl.parameter == "sprung_mass_kg")].sort_values("value")
        if len(g) < 2:
            continue
        a0, a1 = g.iloc[0], g.iloc[-1]
        rows.append(f"{model} sprung mass {sig(a0.value)} → {sig(a1.value)} kg: a_w "
                    f"{signed_pct(a1.a_w_m_s2 / a0.a_w_m_s2 - 1, 2)}, travel "
                    f"{sig(1e3 * a0.travel_rms_m)} → {sig(1e3 * a1.travel_rms_m)} mm r.m.s., "
                    f"static sag {sig(1e3 * (a1.suspension_sag_m - a0.suspension_sag_m))} mm")
    if rows:
        model = "m2b" if (pl.model == "m2b").sum() > 1 else "m3"
        g = pl[(pl.model == model) & (pl.parameter == "sprung_mass_kg")]
        g = g.sort_values("value")
        lower = g.a_w_m_s2.iloc[-1] < g.a_w_m_s2.iloc[0]
        more_travel = g.travel_rms_m.iloc[-1] > g.travel_rms_m.iloc[0]
        out.claim("payload",
                  f"Payload (class {c.inp.payload.road_class}, {sig(c.inp.payload.speed_km_h, 2)} "
                  "km/h): " + "; ".join(rows) + ". A heavier payload "
                  + ("lowers" if lower else "raises") + " a_w but "
                  + ("uses more" if more_travel else "uses less") + " travel and sags the "
                  "suspension: judge it by travel and sag as well as comfort.",
                  verdict=("lower a_w, more travel" if lower and more_travel else
                           f"{'lower' if lower else 'higher'} a_w, "
                           f"{'more' if more_travel else 'less'} travel"),
                  evidence=["table:payload", "figure:payload"])
    else:
        out.claim("payload", "The payload sweep has a single sprung-mass value.",
                  verdict="no sweep", evidence=["table:payload"])
    rt = ride.ratio_table(c.realisations, c.inp.road.random.realisation_duration)
    bad = rt[~rt.rms_adequate.astype(bool)]
    out.claim("ride_ratios",
              "On the random-road records: "
              + "; ".join(f"{r.model}: crest factor {sig(r.crest_factor, 2)}, MTVV/a_w "
                          f"{sig(r.mtvv_ratio, 3)}, VDV/(a_w T^1/4) {sig(r.vdv_ratio, 3)}"
                          for r in rt.itertuples())
              + ". ISO 2631-1 6.3.1 asks for the running r.m.s. or the VDV where MTVV/a_w > 1.5 "
              "or VDV/(a_w T^1/4) > 1.75: "
              + (("needed for " + ", ".join(bad.model)) if len(bad) else "not needed here")
              + ".", verdict="VDV needed" if len(bad) else "r.m.s. adequate",
              value=float(rt.mtvv_ratio.max()), evidence=["table:ride_ratios"])
    rtab = ride.realisation_table(c.realisations)
    worst = float(rtab.rel_difference.abs().max())
    coarse = sorted(set(rtab.model[~rtab.record_resolves_modes.astype(bool)]))
    out.claim("ride_realisation",
              "A seeded random-phase realisation of the road, simulated exactly in the time "
              f"domain, gives the PSD integrals to within {pct(worst, 2)}"
              + (f"; for {', '.join(coarse)} the record is too short to resolve a lightly damped "
                 "mode (fewer than 4 frequency lines across its half-power band), so only its "
                 "own grid sum is compared" if coarse else "") + ".",
              verdict=f"within {pct(worst, 2)}", value=worst,
              evidence=["table:ride_realisation"])
    _carpet(c, out)


def _carpet(c: Computed, out) -> None:
    cp = c.carpet
    if cp is None or not len(cp):
        return
    lim = c.inp.road.random.travel_limit_m
    ok = cp[3 * cp.travel_rms_m <= lim]
    src = cp.iloc[int(np.argmin(np.abs(cp.k2_factor - 1) + np.abs(cp.c2_factor - 1)))]
    if len(ok):
        best = ok.iloc[int(np.argmin(ok.a_w_m_s2.to_numpy()))]
        better = best.a_w_m_s2 < src.a_w_m_s2
        text = (f"Ride/handling carpet of M2b (class {cp.road_class.iloc[0]}, "
                f"{sig(cp.speed_km_h.iloc[0], 2)} km/h): with the travel budget 3σ ≤ "
                f"{sig(1e3 * lim)} mm, the lowest a_w is {sig(best.a_w_m_s2, 2)} m/s² at k2 = "
                f"{sig(best.k2_N_m)} N/m, c2 = {sig(best.c2_N_s_m)} N s/m (σ_F/F_static "
                f"{sig(best.dyn_load_ratio, 2)}), against {sig(src.a_w_m_s2, 2)} m/s² "
                f"(σ_F/F_static {sig(src.dyn_load_ratio, 2)}) for the inputs used.")
        out.claim("carpet", text, verdict="softer set-up better" if better
                  else "inputs used are the optimum", value=float(best.a_w_m_s2),
                  unit="m/s^2", evidence=["table:m2b_carpet", "figure:m2b_carpet"])
    else:
        out.claim("carpet", f"No k2, c2 pair of the carpet keeps 3σ travel within "
                  f"{sig(1e3 * lim)} mm.", verdict="no set-up within the travel budget",
                  evidence=["table:m2b_carpet", "figure:m2b_carpet"])


# --------------------------------------------------------------------------- ambiguities


def _ambiguities(c: Computed, out) -> None:
    items = [
        ("amb_q1", f"Q1 mass: the {sig(SOURCE['mass'])} kg is kept as printed and flagged; the "
         "plausible quarter-car case is assumed.", "flagged"),
        ("amb_q2_sweep", f"Q2 sweep \"{SOURCE['sweep']}\": the quantity and its unit are not "
         f"stated; read as the input frequency in {c.inp.m2b.sweep_unit.value}.", "assumed"),
        ("amb_q2_forced", "Q2 forced example: f0 is not printed and is inferred from f_T; "
         "\"5000²\" is read as 50 000²; the printed x and f_T are inconsistent with each other.",
         "inferred"),
        ("amb_q2_det", f"Q2 {SOURCE['det_q2']:.5g}: the explanation (det = −k_tire²) is exact "
         "but rests on MATLAB variables that are not printed.", "inferred"),
        ("amb_q3", f"Q3 {SOURCE['det_q3']:.4g} cannot be explained; the units of \"1.4\" and "
         "\"15\" are missing, and the sprung mass and two damping coefficients are absent "
         "(assumed).", "assumed"),
        ("amb_q4", "Q4 gains: the source does not say whether they were meant for the "
         "mass-normalised or the physical plant (the code implies mass-normalised); the "
         "\"maximum force\" has no stroke or frequency, so a stroke is assumed.", "assumed"),
        ("amb_q5", "Q5 data: d is missing, c1 and c2 look implausibly large (many times "
         "critical), and the pendulum equation of Q5(ii) is undefined and unused.", "assumed"),
        ("amb_not_reproduced", "Not reproduced: the \"preliminary part\" of the Q1 MATLAB, the "
         "Simulink models, the rubric, and every figure (none survived the OCR).",
         "not reproduced"),
        ("amb_status", "Status convention: the spec's 1 % \"close\" band is replaced by the "
         "project's (reproduced within 0.5 % or to the printed digits, close within 5 %); "
         "inputs echoed back and values back-solved from the number they are compared with "
         "are not counted as reproductions.", "convention"),
    ]
    for cid, text, verdict in items:
        out.claim(cid, text, verdict=verdict, about="source")
