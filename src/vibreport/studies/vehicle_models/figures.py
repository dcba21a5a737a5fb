"""Every figure of ``vehicle_models``, drawn from the tables and typed inputs only."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from vibreport.numerics import iso2631
from vibreport.plotting import mark_source_value, new_figure

if TYPE_CHECKING:
    from .pipeline import Computed


def _read(out, name: str) -> pd.DataFrame:
    return pd.read_csv(out.root / "tables" / f"{name}.csv")


def draw_all(c: Computed, out) -> None:
    for fn in (_m1_step, _m1_bode, _m1_free, _m1_ratio, _road_sweep, _m2b_sine, _bump,
               _m2b_frf, _m2b_modes, _m2a_modes, _m3_modes, _m4_step, _m4_zn, _m4_force,
               _m4_bode, _m5, _ride, _carpet, _payload, _wheelbase):
        fn(c, out)


def _m1_step(c, out):
    df = _read(out, "m1_step")
    fig, ax = new_figure(figsize=(7, 4))
    for case, g in df.groupby("case", sort=False):
        x = c.m1[case]
        ax.plot(g.t_s, g.z_over_y, label=f"{case}: overshoot {x.step['Overshoot']:.1f} %, "
                f"rise {x.step['RiseTime']:.3g} s, 2 % settling {x.step['SettlingTime']:.3g} s")
        ax.plot(x.step["PeakTime"], x.step["Peak"], "o", color=ax.lines[-1].get_color())
    ax.axhspan(0.98, 1.02, color="0.9", zorder=0, label="2 % band")
    ax.set(xlabel="time t [s]", ylabel="body displacement / road step z/y [-]",
           title="M1 unit road step (source case: m = 25 t)")
    ax.legend(fontsize=8)
    out.figure("m1_step", fig, "M1 step response Z/Y for the source case (m = k = 25e3, "
               "c = 16e3, as printed) and the assumed plausible quarter-car case; metrics by "
               "python-control step_info.", data=["m1_step", "m1_cases"])


def _m1_bode(c, out):
    df = _read(out, "m1_bode")
    fig, (a1, a2) = new_figure(2, 1, figsize=(7, 5.5), sharex=True)
    for case, g in df.groupby("case", sort=False):
        x = c.m1[case]
        a1.semilogx(g.omega_rad_s, g.magnitude_dB, label=f"{case} (w_n = {x.wn:.3g} rad/s)")
        a2.semilogx(g.omega_rad_s, g.phase_deg, label=case)
        a1.axvline(x.wn, ls=":", color=a1.lines[-1].get_color())
        a1.axvline(np.sqrt(2) * x.wn, ls="--", lw=0.8, color=a1.lines[-1].get_color())
    a1.axhline(0, color="0.5", lw=0.8)
    a1.axhline(-3, color="0.5", lw=0.8, ls="--")
    a1.set(ylabel="|Z/Y| [dB]", title="M1 Bode: dotted w_n, dashed sqrt(2) w_n (|Z/Y| = 1)")
    a2.set(xlabel="frequency w [rad/s]", ylabel="phase [deg]")
    a1.legend(fontsize=8)
    out.figure("m1_bode", fig, "M1 Bode plot of Z/Y (python-control frequency_response).",
               data=["m1_bode"])


def _m1_free(c, out):
    df = _read(out, "m1_free")
    fig, ax = new_figure(figsize=(7, 4))
    for z, g in df.groupby("zeta"):
        kind = ("undamped" if z == 0 else "underdamped" if z < 1 else "critical" if z == 1
                else "overdamped")
        ax.plot(g.t_s, 1e3 * g.u_m, label=f"zeta = {z:g} ({kind})")
    ax.set(xlabel="time t [s]", ylabel="displacement u [mm]",
           title="M1 free vibration from u0 (source m, k)")
    ax.legend(fontsize=8)
    out.figure("m1_free", fig, "Free vibration for the four damping regimes (assumed u0, v0).",
               data=["m1_free"])


def _m1_ratio(c, out):
    df = _read(out, "m1_ratio_curves")
    for col, name, ylab in (("magnification", "m1_magnification", "magnification M = |U| k/F0"),
                            ("transmissibility", "m1_transmissibility", "transmissibility T")):
        fig, ax = new_figure(figsize=(7, 4.5))
        for z, g in df.groupby("zeta"):
            ax.plot(g.r, g[col], label=f"zeta = {z:g}")
        if col == "magnification":
            zz = np.linspace(0.01, 0.7, 50)
            ax.plot(np.sqrt(1 - 2 * zz**2), 1 / (2 * zz * np.sqrt(1 - zz**2)), "k:",
                    label="peak locus r = sqrt(1 - 2 zeta^2)")
            ax.set_ylim(0, 6)
        else:
            ax.set_yscale("log")
            ax.axvline(np.sqrt(2), color="0.4", ls="--", label="r = sqrt(2): T = 1")
            ax.set_ylim(1e-2, 30)
        ax.set(xlabel="frequency ratio r = w/w_n", ylabel=ylab)
        ax.legend(fontsize=7, ncol=2)
        out.figure(name, fig, f"{col.capitalize()} against r for several damping ratios "
                   "(undamped curve masked near r = 1).", data=["m1_ratio_curves"])
    # M2c point on a log transmissibility axis
    fig, ax = new_figure(figsize=(7, 4))
    r = np.geomspace(1.5, 30, 300)
    ax.loglog(r, 1 / np.abs(r**2 - 1), label="undamped T = 1/(r^2 - 1)")
    ax.plot(c.m2c.r, c.m2c.T_undamped, "o", label=f"M2c ours: r = {c.m2c.r:.4g}, "
            f"T = {c.m2c.T_undamped:.4g}")
    mark_source_value(ax, c.m2c.r, 7.946 / c.inp.m2c.f0, label="source f_T/f0 (7.946 N/f0)")
    ax.set(xlabel="frequency ratio r", ylabel="transmissibility T")
    ax.legend(fontsize=8)
    out.figure("m2c_transmissibility", fig, "M2c forced example on the undamped "
               "transmissibility curve (f0 inferred).", data=["m2c"])


def _road_sweep(c, out):
    df = _read(out, "road_speed_sweep")
    fig, (a1, a2) = new_figure(1, 2, figsize=(10, 4))
    for model, g in df.groupby("model", sort=False):
        a1.plot(g.speed_km_h, 1e3 * g.body_amplitude_m, "o-", ms=3, label=model)
        a2.plot(g.speed_km_h, g.body_acceleration_m_s2, "o-", ms=3, label=model)
    g = df[df.model == "m2b"]
    a1.plot(g.speed_km_h, 1e3 * g.travel_amplitude_m, "s--", ms=3, label="m2b travel")
    a1.plot(g.speed_km_h, 1e3 * g.tyre_deflection_m, "^--", ms=3, label="m2b tyre deflection")
    rate = 2 * np.pi / (3.6 * c.inp.road.sine.wavelength)
    for x in (c.m1["source"],):
        from .body import transmissibility_peak

        r_pk = 1.0 if x.zeta == 0 else transmissibility_peak(x.zeta)[0]
        a1.axvline(x.wn / rate, color="0.5", ls=":", label="M1 source: w_n speed")
        a1.axvline(r_pk * x.wn / rate, color="0.3", ls="--", label="M1 source: |Z/Y| peak speed")
    a1.set(xlabel="speed [km/h]", ylabel="amplitude [mm]",
           title=f"road sine {1e3 * c.inp.road.sine.amplitude:g} mm, "
           f"{c.inp.road.sine.wavelength:g} m")
    a2.set(xlabel="speed [km/h]", ylabel="body acceleration amplitude [m/s^2]")
    a1.legend(fontsize=7)
    a2.legend(fontsize=7)
    out.figure("road_speed_sweep", fig, "Steady response to the road sine against speed "
               "(wavelength 6 m inferred).", data=["road_speed_sweep"])


def _m2b_sine(c, out):
    df = _read(out, "m2b_sine_time")
    fig, axes = new_figure(4, 1, figsize=(8, 8), sharex=True)
    for v, g in df.groupby("speed_km_h"):
        for ax, col, lab in zip(axes, ("x1_m", "x2_m", "travel_m", "body_acc_m_s2"),
                                ("x1 [mm]", "x2 [mm]", "x2 - x1 [mm]", "x2'' [m/s^2]"),
                                strict=True):
            scale = 1.0 if col == "body_acc_m_s2" else 1e3
            ax.plot(g.t_s, scale * g[col], lw=0.9, label=f"{v:g} km/h")
            ax.set_ylabel(lab)
    axes[0].legend(fontsize=8, ncol=3)
    axes[-1].set_xlabel("time t [s]")
    out.figure("m2b_sine_time", fig, "Quarter car on the road sine from rest (ODE of the M, "
               "C, K form).", data=["m2b_sine_time"])


def _bump(c, out):
    df = _read(out, "bump_time")
    fig, axes = new_figure(3, 1, figsize=(8, 8), sharex=True)
    for (model, v), g in df.groupby(["model", "speed_km_h"], sort=False):
        lab = f"{model} {v:g} km/h"
        axes[0].plot(g.t_s, 1e3 * g.body_m, lw=0.9, label=lab)
        axes[1].plot(g.t_s, g.body_acc_m_s2, lw=0.9, label=lab)
        axes[2].plot(g.t_s, g.tyre_force_N / 1e3, lw=0.9, label=lab)
        lift = (g.tyre_force_N < 0).to_numpy()
        if lift.any():  # every lift-off interval as a band over the whole force axis
            col = axes[2].lines[-1].get_color()
            t = g.t_s.to_numpy()
            edges = np.flatnonzero(np.diff(np.concatenate([[0], lift.astype(int), [0]])))
            for a, b in zip(edges[::2], edges[1::2], strict=True):
                t0, t1 = t[a], t[min(b, t.size - 1)]
                width = max(t1 - t0, 0.01)  # at least 10 ms wide, visible at this scale
                axes[2].axvspan(t0, t0 + width, color=col, alpha=0.35, lw=0)
                axes[0].axvspan(t0, t0 + width, color=col, alpha=0.2, lw=0)
    axes[2].axhline(0, color="k", lw=1, label="lift-off threshold")
    axes[0].set_ylabel("body (seat for m3) [mm]")
    axes[1].set_ylabel("acceleration [m/s^2]")
    axes[2].set_ylabel("tyre contact force [kN]")
    axes[2].set_xlabel("time t [s]")
    axes[0].legend(fontsize=7, ncol=2)
    axes[2].legend(fontsize=7, ncol=2)
    out.figure("bump_response", fig, "1 - cos bump (5 cm x 1 m, assumed); shaded: wheel off "
               "the road, where the linear model is no longer valid.", data=["bump_time", "bump"])


def _m2b_frf(c, out):
    df = _read(out, "m2b_frf")
    fig, ax = new_figure(figsize=(7, 4))
    g = df[df.model == "m2b"]
    ax.loglog(g.f_Hz, g.x2_gain, label="|X2/Y| body")
    ax.loglog(g.f_Hz, g.x1_gain, label="|X1/Y| wheel")
    for f in c.m2b_modes.omega / (2 * np.pi):
        ax.axvline(f, color="0.5", ls=":")
    ax.set(xlabel="frequency [Hz]", ylabel="gain per m of road [-]",
           title="quarter car; dotted: undamped natural frequencies")
    ax.legend(fontsize=8)
    out.figure("m2b_frf", fig, "Quarter-car frequency responses.", data=["m2b_frf"])


def _stick(ax, shapes, labels, title):
    for i in range(shapes.shape[1]):
        ax.plot(shapes[:, i], np.arange(shapes.shape[0]), "o-",
                label=f"mode {i + 1}")
    ax.set_yticks(range(len(labels)), labels)
    ax.axvline(0, color="0.5", lw=0.8)
    ax.set(xlabel="normalised amplitude [-]", title=title)
    ax.legend(fontsize=7)


def _m2b_modes(c, out):
    fig, ax = new_figure(figsize=(5, 3.5))
    f = c.m2b_modes.omega / (2 * np.pi)
    _stick(ax, c.m2b_modes.shapes, ["x1 wheel", "x2 body"],
           f"quarter car: {f[0]:.4g} Hz, {f[1]:.4g} Hz")
    out.figure("m2b_modes", fig, "Quarter-car mode shapes (normalised to a maximum of 1).",
               data=["modes"])


def _m2a_modes(c, out):
    p = c.inp.m2a
    fig, ax = new_figure(figsize=(7, 3.5))
    x = np.linspace(-p.l_r - 0.3, p.l_f + 0.3, 50)  # forward of the CG positive
    for i in range(2):
        Z, Th = c.m2a_modes.shapes[:, i]
        ax.plot(x, Z - x * Th, label=f"mode {i + 1} ({c.m2a_modes.omega[i] / (2 * np.pi):.4g}"
                f" Hz), node {Z / Th:+.3g} m")
    for xa, lab in ((p.l_f, "front axle"), (-p.l_r, "rear axle"), (0, "CG")):
        ax.axvline(xa, color="0.5", ls=":")
        ax.text(xa, ax.get_ylim()[1], lab, fontsize=7, ha="center", va="bottom")
    ax.axhline(0, color="k", lw=0.8)
    ax.set(xlabel="position forward of the CG [m]", ylabel="vertical displacement [-]")
    ax.legend(fontsize=8)
    out.figure("m2a_modes", fig, "Pitch-bounce mode shapes along the body (all inputs assumed).",
               data=["modes"])


def _m3_modes(c, out):
    n = len(c.m3)
    fig, axes = new_figure(1, n + 1, figsize=(4 * (n + 1), 3.8))
    for ax, (k2, md) in zip(axes, c.m3_modes.items(), strict=False):
        f = md.omega / (2 * np.pi)
        _stick(ax, md.shapes, ["x1 wheel", "x2 body", "x3 seat"],
               f"k2 = {k2:g} N/m: " + ", ".join(f"{x:.3g}" for x in f) + " Hz")
    df = _read(out, "m2b_frf")
    for case, g in df[df.model == "m3"].groupby("case", sort=False):
        axes[-1].loglog(g.f_Hz, g.x3_gain, label=f"|X3/Y| {case}")
    axes[-1].set(xlabel="frequency [Hz]", ylabel="seat gain per m of road",
                 title="seat frequency response")
    axes[-1].legend(fontsize=7)
    out.figure("m3_modes", fig, "Quarter car with seat: mode shapes and seat FRF for the three "
               "suspension stiffnesses (m2, c2, c3 assumed).", data=["modes", "m2b_frf"])


def _m4_step(c, out):
    df = _read(out, "m4_step_time")
    g = df[df.gains == "source"]
    r = c.m4_rows[0]
    fig, ax = new_figure(figsize=(7, 4))
    ax.plot(g.t_s, g.y, label="source gains (0-5 s)")
    m = g.t_s <= c.inp.m4.t_end + 1e-9
    ax.plot(g.t_s[m], g.y[m], lw=2.5, alpha=0.4, label=f"source window 0-{c.inp.m4.t_end:g} s")
    ax.axhspan(1 - c.inp.m4.settle_band, 1 + c.inp.m4.settle_band, color="0.9", zorder=0,
               label="settling band")
    if r.stable:
        ax.axvline(r.info["SettlingTime"], color="0.4", ls=":",
                   label=f"settling {r.info['SettlingTime']:.3g} s, rise "
                   f"{r.info['RiseTime']:.3g} s")
    zeros = np.sort(np.real(np.roots([c.inp.m4.kd, c.inp.m4.kp, c.inp.m4.ki]))) if \
        c.inp.m4.kd != 0 else np.array([-c.inp.m4.ki / c.inp.m4.kp])
    slow = max(r.poles, key=lambda z: z.real) if len(r.poles) else np.nan
    if r.stable:
        tl, yl = rig_first_local_max(r)
        if np.isfinite(tl):
            ax.plot(tl, yl, "o", color="C3", label=f"first local maximum {yl:.3g} at {tl:.3g} s")
    ax.set(xlabel="time t [s]", ylabel="table displacement / reference [-]",
           title=f"PID rig, closed-loop step: slowest pole {np.real(slow):.3g}, zeros of T "
           + ", ".join(f"{z:.3g}" for z in zeros))
    ax.legend(fontsize=8)
    out.figure("m4_step", fig, "Closed-loop step of the source loop (python-control).",
               data=["m4_step_time", "pid_step"])


def rig_first_local_max(r):
    from .rig import first_local_max_exact

    return first_local_max_exact(r.T, float(r.t[-1]))


def _m4_zn(c, out):
    df = _read(out, "m4_step_time")
    fig, ax = new_figure(figsize=(7, 4))
    for gname, g in df.groupby("gains", sort=False):
        row = next(r for r in c.m4_rows if r.gains == gname)
        if not row.stable:
            continue
        m = g.t_s <= 2.0
        ax.plot(g.t_s[m], g.y[m], label=gname, lw=1)
    ax.set(xlabel="time t [s]", ylabel="y / r [-]", ylim=(0, 1.7),
           title="source gains vs reaction-curve tuning (unstable rows omitted)")
    ax.legend(fontsize=7)
    out.figure("m4_zn_compare", fig, "Step responses of the source gains and the tuning "
               "alternatives (metrics in pid_step).", data=["m4_step_time", "pid_step"])


def _m4_force(c, out):
    df = _read(out, "m4_force_time")
    fig, ax = new_figure(figsize=(7, 4))
    ax.plot(df.t_s, df.ram_force_N / 1e3, label=f"F = m u, filter N = "
            f"{c.inp.m4.derivative_filter_N:g} rad/s")
    ax.axhline(c.inp.m4.k * c.inp.m4.stroke / 1e3, color="0.4", ls="--", label="k X (static)")
    ax.set_yscale("symlog", linthresh=0.05)
    ax.set(xlabel="time t [s]", ylabel="ram force [kN]",
           title=f"ram force for a {1e3 * c.inp.m4.stroke:g} mm step")
    ax.legend(fontsize=8)
    out.figure("m4_force", fig, "Ram force of the source loop for the assumed stroke step.",
               data=["m4_force_time", "m4_force_sine"])


def _m4_bode(c, out):
    df = _read(out, "m4_loop_bode")
    m = c.m4_margins
    fig, (a1, a2) = new_figure(2, 1, figsize=(7, 5.5), sharex=True)
    a1.semilogx(df.omega_rad_s, df.L_magnitude_dB, label="|L|")
    a1.axhline(0, color="0.5")
    a2.semilogx(df.omega_rad_s, df.L_phase_deg, label="arg L")
    a2.axhline(-180, color="0.5", ls="--", label="-180 deg (never reached)")
    if np.isfinite(m.w_gc):
        a1.axvline(m.w_gc, color="0.4", ls=":")
        a2.axvline(m.w_gc, color="0.4", ls=":", label=f"phase margin {m.pm_deg:.1f} deg at "
                   f"{m.w_gc:.4g} rad/s")
    a1.set(ylabel="|L| [dB]", title="open loop L = C G; gain margin: " +
           ("infinite" if not np.isfinite(m.gm) else f"{m.gm:.3g}"))
    a2.set(xlabel="frequency [rad/s]", ylabel="phase [deg]")
    a2.legend(fontsize=8)
    out.figure("m4_loop_bode", fig, "Open-loop Bode of the source loop with its margins.",
               data=["m4_loop_bode"])


def _m5(c, out):
    df = _read(out, "m5_step_time")
    fig, (a1, a2) = new_figure(1, 2, figsize=(10, 4))
    for v, g in df.groupby("variant", sort=False):
        ax = a1 if bool(g.mass_normalised.iloc[0]) else a2
        ax.plot(g.t_s, g.y if ax is a1 else 1e3 * g.y, label=v)
    a1.set(xlabel="time t [s]", ylabel="sys_1 step [s^2]", title="source as coded (normalised)")
    a2.set(xlabel="time t [s]", ylabel="eta per N of step force [mm/N]",
           title="corrected, pulley-diameter sensitivity")
    a1.legend(fontsize=8)
    a2.legend(fontsize=8)
    out.figure("m5_response", fig, "Roller mechanism step responses: the source's normalised "
               "sys_1 and the physical eta/F (d assumed).", data=["m5_step_time", "m5_cases"])


def _ride(c, out):
    df = _read(out, "ride_comfort")
    fig, axes = new_figure(1, 3, figsize=(12, 4), sharey=True)
    for ax, (model, g) in zip(axes, df.groupby("model", sort=False), strict=False):
        for cls, gg in g.groupby("road_class"):
            ax.plot(gg.speed_km_h, gg.a_w_m_s2, "o-", label=f"class {cls}")
        for i, (name, lo, hi) in enumerate(iso2631.COMFORT_BANDS):
            top = hi if np.isfinite(hi) else 4 * lo
            # Annex C's ranges overlap and are indicative: shaded, no hard limits
            floor = 0.5 * float(g.a_w_m_s2.min())  # keep the axis on the data
            if top <= floor:
                continue
            ax.axhspan(max(lo, floor), top, xmin=0.9 - 0.08 * (i % 2),
                       xmax=1.0 - 0.08 * (i % 2), color=f"C{i}", alpha=0.25, lw=0)
            ax.text(g.speed_km_h.max(), np.sqrt(max(lo, floor) * top), name, fontsize=6,
                    ha="right", va="center", color="0.3")
        if model == "m2a":
            for cls, gg in g.groupby("road_class"):
                ax.plot(gg.speed_km_h, gg.seat_a_v_m_s2, "s--", ms=3, color="0.4", lw=0.7,
                        label="seat a_v" if cls == g.road_class.iloc[0] else None)
        ax.set(xlabel="speed [km/h]", title=f"{model}: {g.location.iloc[0]}", yscale="log")
    axes[0].set_ylabel("W_k weighted r.m.s. a_w [m/s^2]")
    axes[0].legend(fontsize=7)
    out.figure("ride_comfort", fig, "ISO 2631-1 weighted r.m.s. acceleration on ISO 8608 "
               "roads (assumed inputs), with Annex C's overlapping, indicative reaction ranges "
               "shaded at the right (meant for public transport); M2a also at the seat point "
               "(a_v of W_k vertical and W_d fore-aft).", data=["ride_comfort"])


def _carpet(c, out):
    df = _read(out, "m2b_carpet")
    if df.empty:
        return
    df = df.drop_duplicates(subset=["k2_N_m", "c2_N_s_m"])  # c2 = 0: every factor the same
    k = np.sort(df.k2_N_m.unique())
    cc = np.sort(df.c2_N_s_m.unique())
    fig, axes = new_figure(1, 3, figsize=(13, 4))
    lim = c.inp.road.random.travel_limit_m
    for ax, col, lab in zip(axes, ("a_w_m_s2", "travel_rms_m", "dyn_load_ratio"),
                            ("a_w [m/s^2]", "travel r.m.s. [mm]", "sigma_F / F_static [-]"),
                            strict=True):
        Z = df.pivot(index="c2_N_s_m", columns="k2_N_m", values=col).loc[cc, k].to_numpy()
        if col == "travel_rms_m":
            Z = 1e3 * Z
        if k.size > 1 and cc.size > 1:
            cs = ax.contourf(k / 1e3, cc, Z, levels=12, cmap="viridis")
            fig.colorbar(cs, ax=ax, label=lab)
            T = df.pivot(index="c2_N_s_m", columns="k2_N_m", values="travel_rms_m").loc[
                cc, k].to_numpy()
            if np.nanmin(3 * T) < lim < np.nanmax(3 * T):
                ax.contour(k / 1e3, cc, 3 * T, levels=[lim], colors="w", linestyles="--")
        else:
            ax.plot(k / 1e3 if k.size > 1 else cc, Z.ravel(), "o-")
        ax.plot(c.inp.m2b.k2 / 1e3, c.inp.m2b.c2, "r*", ms=10, label="inputs used")
        ax.set(xlabel="suspension stiffness k2 [kN/m]", ylabel="damping c2 [N s/m]", title=lab)
    axes[0].legend(fontsize=7)
    out.figure("m2b_carpet", fig, "M2b ride/handling carpet with assumed inputs: a_w, "
               "suspension travel and relative dynamic tyre load over k2 and c2; dashed: 3 sigma "
               "travel = the assumed travel to the bump stop.", data=["m2b_carpet"])


def _payload(c, out):
    df = _read(out, "payload")
    fig, (a1, a2) = new_figure(1, 2, figsize=(10, 4))
    for (model, par), g in df.groupby(["model", "parameter"], sort=False):
        a1.plot(g.value, g.f1_Hz, "o-", label=f"{model} f1 vs {par}")
        a2.plot(g.value, g.a_w_m_s2, "o-", label=f"{model} vs {par}")
    a1.set(xlabel="mass [kg]", ylabel="first natural frequency [Hz]")
    a2.set(xlabel="mass [kg]", ylabel="a_w [m/s^2]")
    a1.legend(fontsize=7)
    a2.legend(fontsize=7)
    out.figure("payload", fig, "Payload sensitivity (assumed mass range; class and speed as "
               "configured).", data=["payload"])


def _wheelbase(c, out):
    df = _read(out, "m2a_wheelbase")
    fig, (a1, a2) = new_figure(2, 1, figsize=(7, 6), sharex=True)
    a1.loglog(df.f_Hz, df.heave_gain, label="heave, rear delayed by L/v")
    a1.loglog(df.f_Hz, df.heave_gain_no_delay, "--", label="heave, no delay")
    a2.loglog(df.f_Hz, df.pitch_gain_rad_m, label="pitch, rear delayed")
    a2.loglog(df.f_Hz, df.pitch_gain_no_delay_rad_m, "--", label="pitch, no delay")
    a1.set(ylabel="heave gain [-]", title=f"M2a wheelbase filtering at "
           f"{df.speed_km_h.iloc[0]:g} km/h")
    a2.set(xlabel="frequency [Hz]", ylabel="pitch gain [rad/m]")
    a1.legend(fontsize=8)
    a2.legend(fontsize=8)
    out.figure("m2a_wheelbase", fig, "Wheelbase filtering: the rear wheel repeats the front "
               "input L/v later, cancelling heave at (2n+1) v/(2L) and pitch at n v/L.",
               data=["m2a_wheelbase"])
