"""Figures of ``bump_loads_and_sizing`` (spec section 5 and the extensions), from tables and
typed inputs only. Each names the tables that hold its data."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from vibreport.plotting import mark_source_value, new_figure

from . import damper as dmp
from . import loads
from .inputs import Inputs


def draw_all(out, inp: Inputs, cols, valve, cases, designs, boot, loo, sens, hub, profiles,
             des=None, curve=None) -> None:
    fig_hub_trajectory(out, inp, hub)
    fig_hub_velocity(out, inp, hub)
    fig_bump_profile(out, inp, profiles)
    fig_valve_diameter(out, inp, cols, valve)
    fig_cfd_vs_theory(out, inp, cols)
    fig_bump_force_heatmaps(out, sens)
    fig_quarter_car(out, inp, cases)
    fig_spring_designs(out, designs)
    fig_cf_uncertainty(out, inp, boot, loo, cols)
    if des is not None and curve is not None:
        fig_damper_curve(out, inp, des, curve)


def fig_damper_curve(out, inp: Inputs, des, curve: pd.DataFrame) -> None:
    fig, ax = new_figure(figsize=(7, 4.5))
    for col, label in (("force_design_N", "recommended damper"),
                       ("force_corrected_chain_N", "damper sized from the corrected chain"),
                       ("force_as_source_N", "source's damper")):
        ax.plot(curve["velocity_m_s"], curve[col] / 1e3, label=label)
    A_p = math.pi * des.d_piston**2 / 4
    ax.axhline(inp.damper.p_limit * A_p / 1e3, color="k", ls=":", lw=1,
               label=f"pressure limit on the {1e3 * des.d_piston:.3g} mm piston")
    ax.axvline(des.V_damper_peak, color="C3", ls="--", lw=1,
               label=f"simulated peak strut velocity {des.V_damper_peak:.3g} m/s")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("strut velocity V (m/s), compression and rebound alike")
    ax.set_ylabel("damper force per strut (kN)")
    ax.legend(fontsize="x-small")
    out.figure("damper_curve", fig, data=["damper_curve"], caption=(
        "Force-velocity curves F = C_d V^n of the three dampers (the law is the same in "
        "compression and rebound), the recommended damper's simulated peak velocity and the "
        "force at the piston pressure limit."))


def fig_hub_trajectory(out, inp: Inputs, path: pd.DataFrame) -> None:
    e = loads.EdgeGeometry(inp.vehicle.r, inp.sudden.Y, inp.sudden.v)
    r, Y, mm = e.r, e.Y, 1e3
    fig, axes = new_figure(1, 2, figsize=(9, 4.2), sharey=True)
    phi = np.linspace(0, 2 * math.pi, 361)
    for ax, (cx, cz, title) in zip(axes, ((-e.x0, r, "A: t = 0, touching road and edge"),
                                          (0.0, Y + r, f"B: t = T_climb = {1e3 * e.t_climb:.3g} ms")),
                                   strict=True):
        ax.plot([-0.45 * mm, 0, 0, 0.25 * mm], [0, 0, Y * mm, Y * mm], color="0.3", lw=2,
                label="road and edge")
        ax.plot((cx + r * np.cos(phi)) * mm, (cz + r * np.sin(phi)) * mm, color="C0",
                label="wheel (rigid)")
        ax.plot(path["x_hub_m"] * mm, path["z_hub_m"] * mm, color="C1", label="hub path")
        xt = -float(e.x(inp.sudden.t_c))
        zt = Y + float(e.y(inp.sudden.t_c))
        ax.plot([xt * mm], [zt * mm], "o", color="C3", label=f"hub at t_c = {1e3 * inp.sudden.t_c:g} ms")
        ax.set_aspect("equal")
        ax.set_title(title)
        ax.set_xlabel("horizontal position from the edge X (mm)")
    axes[0].set_ylabel("height z (mm)")
    axes[0].legend(loc="upper right", fontsize="x-small")
    out.figure("hub_trajectory", fig, data=["hub_path"], caption=(
        "Source Fig. 3.4 regenerated: the rigid wheel pivoting about the square edge, hub path "
        f"an arc of radius r = {r * mm:.1f} mm about the edge from {r * mm:.1f} to "
        f"{(Y + r) * mm:.1f} mm."))


def fig_hub_velocity(out, inp: Inputs, path: pd.DataFrame) -> None:
    e = loads.EdgeGeometry(inp.vehicle.r, inp.sudden.Y, inp.sudden.v)
    t_c = inp.sudden.t_c
    fig, ax = new_figure(figsize=(7, 4.2))
    ax.plot(path["t_s"] * 1e3, path["u_m_s"], color="C0", label="u(t) = v x/y (rigid wheel)")
    ax.plot([t_c * 1e3], [float(e.u(t_c))], "o", color="C3",
            label=f"computed u(t_c) = {float(e.u(t_c)):.4g} m/s")
    mark_source_value(ax, [t_c * 1e3], [inp.sudden.u_source],
                      label=f"source: {inp.sudden.u_source:g} m/s at {1e3 * t_c:g} ms")
    ax.axvline(t_c * 1e3, color="0.6", lw=0.8, ls=":")
    # zoom on the contact time: the printed 8.45 m/s is 1 % below u(t_c)
    ins = ax.inset_axes([0.62, 0.62, 0.3, 0.3])
    near = (path["t_s"] > t_c - 4e-4) & (path["t_s"] < t_c + 4e-4)
    ins.plot(path["t_s"][near] * 1e3, path["u_m_s"][near], color="C0")
    ins.plot([t_c * 1e3], [float(e.u(t_c))], "o", color="C3")
    mark_source_value(ins, [t_c * 1e3], [inp.sudden.u_source], label="_source")
    ins.plot([1e3 * e.time_of_speed(inp.sudden.u_source)], [inp.sudden.u_source], "x",
             color="k", label="_t(8.45)")
    ins.set_title(f"zoom: |u| = {inp.sudden.u_source:g} m/s at "
                  f"{1e6 * e.time_of_speed(inp.sudden.u_source):.0f} us", fontsize="x-small")
    ins.tick_params(labelsize="x-small")
    ax.set_xlabel("time t (ms)")
    ax.set_ylabel("vertical hub velocity u (m/s)")
    ax.set_ylim(0, None)
    ax.legend(loc="center right", fontsize="small")
    out.figure("hub_velocity", fig, data=["hub_path"], caption=(
        "Source Fig. 3.5 regenerated: vertical hub velocity over the edge. At impact u jumps "
        f"from 0 to {float(e.u(0.0)):.4g} m/s (rigid wheel: an impulsive, unbounded force)."))


def fig_bump_profile(out, inp: Inputs, df: pd.DataFrame) -> None:
    fig, ax = new_figure(figsize=(7, 3.6))
    for name, label, ls in (("raised_cosine", "raised cosine (textbook SHM profile)", "-"),
                            ("irc_circular", f"IRC circular hump, R = {inp.gradual.circle_radius:.4g} m",
                             "--")):
        d = df[df["profile"] == name]
        ax.plot(d["x_m"], d["z_m"] * 1e3, ls=ls, label=label)
    ax.set_xlabel("distance along the bump x (m)")
    ax.set_ylabel("bump height z (mm)")
    ax.legend(loc="lower center", fontsize="small")
    out.figure("bump_profile", fig, data=["bump_profiles"], caption=(
        "Source Fig. 3.6 (lost in the OCR) replaced: the gradual bump of width "
        f"{inp.gradual.L:g} m and height {1e3 * inp.gradual.h:g} mm as a raised cosine, with the "
        "IRC:99 circular hump of the same chord and rise."))


def fig_valve_diameter(out, inp: Inputs, cols, valve) -> None:
    A = cols["as_source"].v
    dp = inp.damper
    ic = np.linspace(0, dp.levels - 1, 300)
    F = A["P_max"] * (1 - ic / dp.levels)
    V = dmp.level_velocities(F, A["C_d"], dp.n)
    D_gen = dmp.diameter_from_area(np.sqrt(valve.K_v * V))
    D_tb, _, _ = dmp.textbook_valve(V, A["C_d"], dp.n, dp.A_piston, dp.rho, dp.Cq)
    s = dp.s_coef * ic**dp.s_power
    fig, ax = new_figure(figsize=(7, 4.2))
    ax.plot(s * 1e3, D_gen * 1e3, label="generator sqrt(K_v V), K_v anchored at D_0")
    ax.plot(s * 1e3, D_tb * 1e3, ls="--",
            label=f"textbook orifice (rho = {dp.rho:g} kg/m^3 assumed, C_q = {dp.Cq:g})")
    D_printed = np.asarray(out.printed["s4.44_t31_D"]["value"], float)  # mm
    s_printed = np.asarray(out.printed["s4.43_t31_s"]["value"], float)  # mm
    mark_source_value(ax, s_printed, D_printed, label="Table 3.1 (printed)")
    ax.set_xlabel("distance along the piston s (mm)")
    ax.set_ylabel("valve diameter D (mm)")
    ax.legend(fontsize="small")
    out.figure("valve_diameter", fig, data=["valve_table"], caption=(
        "Source Fig. 3.17 regenerated: valve diameter along the stroke, the printed Table 3.1, "
        "the recovered generator and the textbook orifice sizing."))


def fig_cfd_vs_theory(out, inp: Inputs, cols) -> None:
    A = cols["as_source"].v
    cfd, n = inp.cfd, inp.damper.n
    fit = dmp.fit_loglog(cfd.V, cfd.F)
    Cf = fit.A / A["C_d"]
    V = np.linspace(0, inp.damper.V_max, 201)
    fig, ax = new_figure(figsize=(7, 4.5))
    ax.plot(V, A["C_d"] * V**n / 1e3, color="C0", label=f"theory C_d V^{n:g}")
    ax.plot(V, fit.A * V**fit.b / 1e3, color="C1", ls="--",
            label=f"fit {fit.A:.6g} V^{fit.b:.4f} (R^2 log = {fit.r2_log:.3f})")
    ax.plot(V, Cf * A["C_d"] * V**n / 1e3, color="C2", ls=":",
            label=f"C_f C_d V^{n:g}, C_f = {Cf:.6f}")
    ax.plot(cfd.V, cfd.F / 1e3, "s", color="C3", label="CFD points (Table 3.3)")
    Fp = np.asarray(out.printed["s4.45_t33_F"]["value"], float)
    Vp = np.asarray(out.printed["s4.45b_t33_V"]["value"], float)
    mark_source_value(ax, Vp, Fp / 1e3, label="theory points (Table 3.3, printed)")
    ax.set_xlabel("piston velocity V (m/s)")
    ax.set_ylabel("damper force F (kN)")
    ax.legend(fontsize="x-small", loc="upper left")
    out.figure("cfd_vs_theory", fig, data=["cfd_fit", "valve_table"], caption=(
        f"Source Fig. 3.22 regenerated: CFD against theory, the free-exponent fit (b = "
        f"{fit.b:.4f}, not {n:g}) and C_f = {Cf:.6f} (printed 0.764). The data are noisy: "
        f"CFD/theory from {np.min(cfd.F / (A['C_d'] * cfd.V**n)):.2f} to "
        f"{np.max(cfd.F / (A['C_d'] * cfd.V**n)):.2f}."))


def fig_bump_force_heatmaps(out, df: pd.DataFrame) -> None:
    fig, axes = new_figure(2, 2, figsize=(10, 7.5))
    for ax, method, title in zip(axes.ravel(), ("gradual_textbook", "gradual_as_source",
                                                "edge_textbook", "edge_as_source"),
                                 ("gradual bump, textbook", "gradual bump, as source",
                                  "sudden edge, textbook u(t_c)/t_c",
                                  "sudden edge, as source (v - u)/t_c"), strict=True):
        d = df[df["method"] == method]
        sp = np.unique(d["speed_m_s"])
        hs = np.unique(d["bump_height_m"])
        Z = d.pivot(index="speed_m_s", columns="bump_height_m", values="force_N").to_numpy()
        im = ax.imshow(Z / 1e3, origin="lower", aspect="auto", cmap="viridis")
        ax.set_xticks(range(len(hs)), [f"{1e3 * h:g}" for h in hs])
        ax.set_yticks(range(len(sp)), [f"{3.6 * v:.0f}" for v in sp])
        for i in range(len(sp)):
            for j in range(len(hs)):
                ax.text(j, i, f"{Z[i, j] / 1e3:.3g}", ha="center", va="center", fontsize=6,
                        color="w" if Z[i, j] < 0.6 * np.nanmax(Z) else "k")
        ax.set_title(f"{title} (own colour scale, max {np.nanmax(Z) / 1e3:.3g} kN)",
                     fontsize="small")
        ax.set_xlabel("bump height (mm)")
        ax.set_ylabel("speed (km/h)")
        fig.colorbar(im, ax=ax, label="vertical force (kN)")
    out.figure("bump_force_heatmaps", fig, data=["bump_sensitivity"], caption=(
        "Vertical bump force m a + W against speed and bump height, textbook and as source. "
        "Each panel has its own colour scale (its maximum in the title): compare the printed "
        "numbers, not the colours, across panels. The source's edge formula falls with the "
        "edge height (and goes negative), which is non-physical."))


SPRING_WORDS = {"source_cubic": "source's cubic spring", "design_linear": "recommended spring"}
DAMPER_WORDS = {"as_source": "source's damper (180.3 kN sizing)",
                "corrected_chain": "damper sized from the corrected chain",
                "design": "recommended damper"}
PROFILE_WORDS = {"square_edge": "square edge", "raised_cosine": "raised-cosine bump",
                 "irc_circular": "IRC circular hump"}


def fig_quarter_car(out, inp: Inputs, cases) -> None:
    v0 = inp.quarter_car.speeds[0]
    sel = [c for c in cases if c.speed == v0]
    fig, axes = new_figure(len({c.profile for c in sel}), 1, figsize=(8, 8), sharex=False)
    beta = inp.strut.beta
    for ax, prof in zip(np.atleast_1d(axes), dict.fromkeys(c.profile for c in sel),
                        strict=True):
        top = 0.0
        for c in [c for c in sel if c.profile == prof]:
            F = c.run.F_susp / (c.n_struts * math.cos(beta)) / 1e3
            top = max(top, float(np.max(F)))
            ax.plot(c.run.t * 1e3, F, label=f"{SPRING_WORDS.get(c.spring, c.spring)}, "
                    f"{DAMPER_WORDS.get(c.damper, c.damper)}")
        first = next(c for c in sel if c.profile == prof)
        chain = first.chain_F_v / math.cos(beta) / 1e3
        word = ("chain crest load W - m v^2/(R + r) along the strut" if prof == "irc_circular"
                else "chain m a + W along the strut")
        if 0 <= chain <= 1.5 * top or (prof == "irc_circular" and abs(chain) <= 1.5 * top):
            ax.axhline(chain, color="k", ls="--", lw=1, label=f"{word}: {chain:.3g} kN")
        else:
            ax.text(0.99, 0.95, f"{word}: {chain:.3g} kN (off scale)", transform=ax.transAxes,
                    ha="right", va="top", fontsize="x-small")
        ax.set_ylim(min(0.0, chain if abs(chain) <= 1.5 * top else 0.0) - 0.05 * top,
                    1.1 * top if top > 0 else 1.0)
        ax.set_title(f"{PROFILE_WORDS.get(prof, prof)} at {3.6 * v0:.3g} km/h",
                     fontsize="small")
        ax.set_ylabel("strut force (kN)")
        ax.legend(fontsize="x-small", loc="upper right")
    np.atleast_1d(axes)[-1].set_xlabel("time t (ms)")
    out.figure("quarter_car_strut_force", fig, data=["quarter_car_history", "quarter_car_bump"],
               caption=(
                   "Quarter-car strut force over the three profiles at the first configured "
                   "speed (tyre data and unsprung mass assumed) for the source's cubic spring "
                   "with its dampers and for the recommended spring and damper, with the "
                   "chain's load of the same profile (dashed, or stated when off scale)."))


def fig_spring_designs(out, designs) -> None:
    from .design import SPRING_CHECKS

    fig, ax = new_figure(figsize=(7.5, 4.8))
    for i, chk in enumerate(SPRING_CHECKS):
        d = designs[designs["first_failed_check"] == chk]
        if len(d):
            ax.plot(d["rate_N_m"] / 1e3, d["mass_kg"], ".", ms=2, color=f"C{i + 1}",
                    label=f"ruled out by {chk.replace('_', ' ')} ({len(d)})", rasterized=True)
    ok = designs[designs["feasible"]]
    ax.plot(ok["rate_N_m"] / 1e3, ok["mass_kg"], "o", color="C0", ms=4,
            label=f"feasible ({len(ok)})")
    best = designs[designs["lightest_feasible"]]
    if len(best):
        b = best.iloc[0]
        ax.plot([b["rate_N_m"] / 1e3], [b["mass_kg"]], "*", color="k", ms=12,
                label=f"lightest feasible: d = {1e3 * b['wire_diameter_m']:.3g} mm, "
                      f"C = {b['spring_index']:g}, N = {int(b['active_turns'])}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("spring rate k (N/mm)")
    ax.set_ylabel("spring mass (kg)")
    ax.legend(fontsize="x-small")
    out.figure("spring_designs", fig, data=["spring_designs"], caption=(
        "Spring search against the requirements: every candidate (wire diameter, index, active "
        "turns) coloured by the first check that rules it out (ride frequency, sag, static, "
        "fatigue, installed length), the feasible ones and the lightest."))


def fig_cf_uncertainty(out, inp: Inputs, boot, loo, cols) -> None:
    ok = boot[boot["valid"]]
    Cf = float(dmp.fit_loglog(inp.cfd.V, inp.cfd.F).A / cols["as_source"].v["C_d"])
    fig, ax = new_figure(figsize=(7, 4))
    top = 1.4
    bins = np.linspace(0, top, 71)
    for col, label in (("C_f_free", "bootstrap, b free"),
                       ("C_f_fixed_exponent", f"bootstrap, b fixed at {inp.damper.n:g}")):
        counts, _ = np.histogram(np.clip(ok[col], 0, top), bins=bins)
        ax.stairs(counts, bins, fill=True, alpha=0.5, label=label)
    ax.plot(loo["C_f_free"], np.zeros(len(loo)), "|", color="k", ms=14,
            label="leave one out, b free")
    ax.axvline(Cf, color="C3", ls="--", label=f"all five points, b free: {Cf:.4f}")
    mark_source_value(ax, [0.764], [0.0], label="source C_f = 0.764")
    ax.set_xlabel(f"C_f (values above {top:g} shown at {top:g})")
    ax.set_ylabel("resamples")
    ax.legend(fontsize="x-small")
    out.figure("cf_uncertainty", fig, data=["cf_bootstrap", "cf_leave_one_out"], caption=(
        "Uncertainty of C_f from five noisy CFD points: seeded bootstrap and leave-one-out."))
