"""Tables and figures of the feeder_bowl study (search, damping, start-up, stress, robustness).

Part of the ``feeder_bowl`` study (see :mod:`vibreport.studies.feeder_bowl`). Every
function writes through the study's :class:`~vibreport.study.StudyOutput` and stores
the scalars the report prose needs in ``out.results``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
import pandas as pd

from vibreport.numerics import air_damping, plates, sdof
from vibreport.studies._feeder_bowl_model import (
    SENSITIVITY_INPUTS,
    Params,
    PlateSet,
    SearchResult,
    added_mass_at_limit,
    air_damping_variants,
    amplitude_label,
    damped_amplitude,
    damping_reduction,
    drive_frequency_at_limit,
    elasticity,
    evaluate,
    find_set,
    search,
    theta_of,
)
from vibreport.study import StudyOutput

G0 = 9.80665  #: standard gravity, m/s^2 (only to express accelerations in g)


def label_excitation(fig, p: Params) -> None:
    """State on the figure how the excitation amplitude is applied (moment or force reading)."""
    fig.suptitle(amplitude_label(p), fontsize="x-small", color="0.35")


# ---------------------------------------------------------------------------- tables


def write_chain(out: StudyOutput, confs: dict[str, PlateSet]) -> None:
    """The derived chain of the source code for the named configurations (long form)."""
    p_rows = []
    for name, s in confs.items():
        for q, unit, v in (
            ("k_T", "N/m", s.k_total), ("k_eq", "N m/rad", s.k_eq),
            ("omega_n", "rad/s", s.omega_n), ("f_n", "Hz", s.f_n), ("beta", "-", s.beta),
            ("zeta_air", "-", s.zeta_air), ("DAF", "-", s.daf), ("Theta", "rad", s.theta),
            ("margin", "-", s.margin),
        ):
            p_rows.append({"configuration": name, "n_thick": s.n_thick, "n_thin": s.n_thin,
                           "quantity": q, "unit": unit, "value": v})
    out.table("derived_chain", pd.DataFrame(p_rows),
              caption="The source code's chain for the named plate sets (original inferred "
                      "8+1, one thick plate removed 7+1, redesign 5+1 as coded).", show=False)


def roles(s: PlateSet, confs: dict[str, PlateSet], res: SearchResult,
          design_margin: float) -> str:
    """Markers of a set: the named configurations and the objective's picks."""
    out = [name for name, c in confs.items() if (c.n_thick, c.n_thin) == (s.n_thick, s.n_thin)]
    for tag, pick in (("chosen", res.best), ("chosen_below_resonance", res.best_below),
                      (f"chosen_with_{round(100 * design_margin)}pct_margin", res.best_margin)):
        if pick is not None and (pick.n_thick, pick.n_thin) == (s.n_thick, s.n_thin):
            out.append(tag)
    return ";".join(out)


def configurations_frame(p: Params, res: SearchResult, confs: dict[str, PlateSet],
                         band: float, design_margin: float) -> pd.DataFrame:
    """The enumeration table (required columns first)."""
    rows = []
    for s in res.sets:
        rows.append({
            "n_thick": s.n_thick, "n_thin": s.n_thin, "k_total_N_m": s.k_total,
            "omega_n_rad_s": s.omega_n, "freq_ratio": s.beta, "theta_rad": s.theta,
            "within_limit": s.within_limit, "margin": s.margin,
            "stress_MPa": s.stress_max / 1e6,
            "k_eq_N_m_rad": s.k_eq, "f_n_Hz": s.f_n, "fn_over_f": 1.0 / s.beta,
            "resonance_margin": 1.0 / s.beta - 1.0,
            "DAF": s.daf, "zeta_air": s.zeta_air, "theta_air_rad": s.theta_air,
            "sigma_thick_MPa": s.sigma_thick / 1e6 if s.n_thick else float("nan"),
            "sigma_thin_MPa": s.sigma_thin / 1e6 if s.n_thin else float("nan"),
            "startup_peak_bound_rad": 2.0 * s.theta,
            "startup_within_limit": bool(2.0 * s.theta <= p.theta_max),
            "above_resonance": s.above_resonance,
            "near_resonance": bool(abs(1.0 / s.beta - 1.0) <= band),
            "M0_N_m": p.M0, "amplitude_kind": p.amplitude_kind,
            "role": roles(s, confs, res, design_margin),
        })
    return pd.DataFrame(rows)


def write_configurations(out, cfg, p, res, confs) -> None:
    band = cfg["search"]["resonance_band_fraction"]
    df = configurations_frame(p, res, confs, band, cfg["assumed_not_from_source"]["design_margin"])
    out.results["startup_ok_sets"] = [s.label for s in res.sets if 2.0 * s.theta <= p.theta_max]
    above = ""
    if not cfg["search"]["report_above_resonance"]:
        df = df[~df["above_resonance"]].reset_index(drop=True)
        above = " Sets above resonance are left out (search.report_above_resonance: false)."
    out.table("configurations", df,
              caption=("Every plate set of the inventory at the drive frequency (undamped "
                       f"steady amplitude, {amplitude_label(p)}). margin = (theta_max - Theta)/"
                       "theta_max; stress_MPa is the largest plate bending stress (thick plates "
                       f"when fitted); resonance_margin = f_n/f - 1; near_resonance: f_n within "
                       f"+-{100 * band:.0f} % of the drive; startup_peak_bound_rad = 2 Theta, the "
                       "undamped start-up peak from rest; role marks the source's sets and the "
                       "chosen ones." + above),
              show=40)


def continuous_optimum(r: dict[str, Any], p: Params, confs: dict[str, PlateSet]) -> None:
    """The stiffness that gives exactly theta_max, and the "1/3" and "three plates" readings."""
    o = confs["original"]
    k_star = (p.M0 / p.theta_max + p.I_O * p.omega**2) / p.R**2  # below resonance
    n_thin = confs["redesign"].n_thin
    one = confs["one_removed"]
    removed1 = o.n_thick - one.n_thick
    dk_needed = o.k_total - k_star
    r["k_total_at_limit_N_m"] = k_star
    r["n_thick_at_limit_with_thin"] = (k_star - n_thin * p.k2) / p.k1
    r["n_thick_at_limit_alone"] = k_star / p.k1
    r["plates_to_remove_continuous"] = dk_needed / p.k1
    r["share_stiffness_one_plate"] = removed1 * p.k1 / dk_needed
    r["share_displacement_one_plate"] = (one.theta - o.theta) / (p.theta_max - o.theta)
    r["share_three_plates_stiffness"] = 3 * p.k1 / dk_needed
    # a third plate type that makes the redesign hit theta_max exactly
    k3 = k_star - confs["redesign"].n_thick * p.k1
    r["k_third_plate_N_m"] = k3
    k_unit = plates.plate_stiffness(p.E, p.b, 1.0, p.l, p.boundary)  # k per t^3
    r["t_third_plate_m"] = (k3 / k_unit) ** (1 / 3) if k3 > 0 else float("nan")
    # convexity (spec 4.1, C8): first plate's share of a three-plate change in Theta
    # the rejected alternative: the first trial's set taken as the original (spec 4.1/4.2)
    two = (evaluate(p, one.n_thick - 1, one.n_thin)
           if one.n_thick >= 1 and one.n_thick - 1 + one.n_thin > 0 else None)
    r["share_displacement_alt_original"] = ((two.theta - one.theta) / (p.theta_max - one.theta)
                                            if two else float("nan"))
    # (original minus 1 and minus 3 thick plates; the closed form needs all below resonance)
    share3 = float("nan")
    if o.n_thick >= 3 and o.n_thick - 3 + o.n_thin > 0:
        r1 = evaluate(p, o.n_thick - 1, o.n_thin)
        r3 = evaluate(p, o.n_thick - 3, o.n_thin)
        if not (o.above_resonance or r3.above_resonance):
            share3 = (r1.theta - o.theta) / (r3.theta - o.theta)
    r["share_displacement_of_three"] = share3


def damping_tables(out, cfg, p, res, chosen) -> None:
    """Damped amplitudes of every set (air and assumed structural), and the air formulas."""
    zs = cfg["assumed_not_from_source"]["zeta_structural"]
    rows = []
    for s in res.sets:
        rows.append({"n_thick": s.n_thick, "n_thin": s.n_thin, "damping": "air (source formula)"
                     if cfg["air_damping"]["formula"] == "source_code" else "air",
                     "zeta": s.zeta_air, "theta_rad": s.theta_air,
                     "rel_reduction": damping_reduction(s.beta, s.zeta_air)})
        for z in zs:
            rows.append({"n_thick": s.n_thick, "n_thin": s.n_thin,
                         "damping": "structural (assumed)", "zeta": z,
                         "theta_rad": damped_amplitude(s, p.M0, z),
                         "rel_reduction": damping_reduction(s.beta, z)})
    out.table("damped_amplitudes", pd.DataFrame(rows),
              caption=("Steady amplitude with damping: air (the source's formula, units "
                       "inconsistent) and assumed structural damping ratios. rel_reduction = "
                       "1 - Theta_d/Theta, computed without cancellation."), show=False)
    cv = air_damping_variants(cfg, p.omega)
    labels = {"source_code": "as in source code (units inconsistent)",
              "couette": "Couette gaps, bowl diameter D (dimensionally consistent)",
              "stokes_layer": "oscillating Stokes layer over bottom and side wall"}
    drows = []
    for k, c in cv.items():
        drows.append({"formula": k, "description": labels[k], "c_N_m_s_rad": c,
                      "zeta_chosen_set": sdof.damping_ratio(p.I_O, c, chosen.k_eq),
                      "decay_time_s": 2 * p.I_O / c})
    df = pd.DataFrame(drows)
    out.table("air_damping", df,
              caption=(f"Air-damping variants at the chosen set {chosen.label}; decay_time_s = "
                       "1/(zeta omega_n) = 2 I_O / c."), show=True)
    r = out.results
    r["air_damping"] = {row["formula"]: {"c": row["c_N_m_s_rad"], "zeta": row["zeta_chosen_set"],
                                         "decay_time_s": row["decay_time_s"]} for row in drows}
    r["zeta_air_range"] = [min(s.zeta_air for s in res.sets), max(s.zeta_air for s in res.sets)]
    r["two_zeta_fn_Hz"] = p.c_air / (2 * math.pi * p.I_O)
    r["stokes_delta_m"] = air_damping.stokes_layer_thickness(
        cfg["air_damping"]["viscosity_Pa_s"], cfg["assumed_not_from_source"]["air_density_kg_m3"],
        p.omega)
    r["structural_reduction_chosen"] = {str(z): damping_reduction(chosen.beta, z) for z in zs}
    r["theta_structural_max_zeta_chosen"] = damped_amplitude(chosen, p.M0, max(zs))
    r["zeta_structural_max"] = max(zs)


# ---------------------------------------------------------------------------- figures


def figure_grid(cfg: dict[str, Any]) -> np.ndarray:
    """The source's time grid ``t_i = t_start + i dt`` (the code: (i-1)/10000, i = 1..501), s."""
    tr = cfg["time_response"]
    return tr["t_start_s"] + tr["t_step_s"] * np.arange(tr["n_points"])


def plotted(theta: float, omega: float, t: np.ndarray, waveform: str) -> np.ndarray:
    """The source's figure curve (eq. 15 as plotted): ``Theta sin(omega t)`` or ``cos``."""
    return theta * (np.sin(omega * t) if waveform == "sin" else np.cos(omega * t))


def figures_3_4(out, cfg, p, confs, t) -> None:
    from vibreport.plotting import mark_source_value, new_figure

    wf = cfg["excitation"]["plotted_waveform"]
    rows = []
    for name in ("original", "redesign"):
        s = confs[name]
        rows += [{"configuration": name, "n_thick": s.n_thick, "n_thin": s.n_thin, "t_s": ti,
                  "theta_rad": th} for ti, th in zip(t, plotted(s.theta, p.omega, t, wf),
                                                     strict=True)]
    df = pd.DataFrame(rows)
    out.table("fig3_fig4_theta", df, caption=(f"theta(t) = Theta {wf}(omega t) on the source "
                                              "code's grid for Figs. 3 and 4."), show=False)
    for fig_name, name, title in (("fig3", "original", "original plate set"),
                                  ("fig4", "redesign", "redesigned plate set")):
        s = confs[name]
        sub = df[df["configuration"] == name]
        fig, ax = new_figure(figsize=(6.4, 3.6))
        ax.plot(sub["t_s"], sub["theta_rad"], "k", lw=1.2,
                label=f"Theta {wf}(omega t), {s.label}, Theta = {s.theta:.4g} rad")
        if name == "redesign":
            t_peak = t[int(np.argmax(sub["theta_rad"].to_numpy()))]
            src = out.printed["redesign.theta"]["value"]
            mark_source_value(ax, [t_peak], [src], label=f"source: 'exactly' {src:g} rad")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("theta (rad)")
        ax.set_title(f"{'Fig. 3' if name == 'original' else 'Fig. 4'}: {title} "
                     f"{s.label} (reconstructed from the source code)", fontsize="medium")
        top = max(s.theta, p.theta_max)  # the same scale for Figs. 3 and 4
        ax.set_ylim(-1.25 * top, 1.6 * top)
        ax.legend(loc="upper center", fontsize="small", ncols=2)
        extra = (f" The original set is inferred as {s.n_thick} thick + {s.n_thin} thin."
                 if name == "original" else "")
        label_excitation(fig, p)
        out.figure(fig_name, fig, caption=(
            f"Fig. {3 if name == 'original' else 4} of the source regenerated (reconstructed "
            f"from the source code): {title} {s.label}, Theta = {s.theta:.5f} rad, plotted as "
            f"Theta {wf}(omega t) at {p.f:g} Hz; {amplitude_label(p)}.{extra}"),
            data=["fig3_fig4_theta"])


def fig_time_comparison(out, cfg, p, confs, t) -> None:
    from vibreport.plotting import new_figure

    wf = cfg["excitation"]["plotted_waveform"]
    rows = []
    for name, s in confs.items():
        rows += [{"configuration": name, "set": s.label, "t_s": ti, "theta_rad": th}
                 for ti, th in zip(t, plotted(s.theta, p.omega, t, wf), strict=True)]
    df = pd.DataFrame(rows)
    out.table("theta_named_sets", df, caption="theta(t) of the named plate sets on the "
              "source's grid.", show=False)
    fig, ax = new_figure(figsize=(6.4, 3.8))
    ax.axhspan(-p.theta_max, p.theta_max, color="0.9", label=f"+-{p.theta_max:g} rad gap limit")
    for name, s in confs.items():
        sub = df[df["configuration"] == name]
        ax.plot(sub["t_s"], sub["theta_rad"], lw=1.3,
                label=f"{name} {s.label}: Theta = {s.theta:.4f} rad")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("theta (rad)")
    ax.legend(loc="lower left", fontsize="small", ncols=2)
    ax.set_ylim(-1.35 * max(p.theta_max, *(s.theta for s in confs.values())),
                1.35 * max(p.theta_max, *(s.theta for s in confs.values())))
    label_excitation(fig, p)
    out.figure("time_named_sets", fig, caption=(
        "Steady response of the named sets on one axis, with the gap limit band "
        f"({amplitude_label(p)})."), data=["theta_named_sets"])


def frf_sets(res: SearchResult, confs: dict[str, PlateSet]) -> list[PlateSet]:
    """Candidate sets shown in the frequency response: named sets, picks, and the 6+0/5+0 pair."""
    want = [(c.n_thick, c.n_thin) for c in confs.values()]
    for pick in (res.best, res.best_margin):
        if pick:
            want.append((pick.n_thick, pick.n_thin))
            if pick.n_thin:
                want.append((pick.n_thick, 0))
    seen, out = set(), []
    for key in want:
        s = find_set(res.sets, *key)
        if s is not None and key not in seen:
            seen.add(key)
            out.append(s)
    return sorted(out, key=lambda s: -s.k_total)


def fig_frf(out, cfg, p, res, confs) -> None:
    from vibreport.plotting import new_figure

    fr = cfg["frf"]
    f = np.linspace(fr["f_min_Hz"], fr["f_max_Hz"], fr["n_points"])
    w = 2 * math.pi * f
    z_frf = cfg["assumed_not_from_source"]["zeta_frf"]
    f_alt = cfg["assumed_not_from_source"]["drive_frequency_alt_Hz"]
    cands = frf_sets(res, confs)
    clip = 10.0  # rad: the air-damped peak is ~1e9 rad; clip it for plotting
    rows = []
    for s in cands:
        M0 = p.M0  # the moment does not depend on the frequency in either reading
        h_air = np.abs(sdof.receptance(p.I_O, p.c_air, s.k_eq, w)) * M0
        c_s = 2 * z_frf * p.I_O * s.omega_n
        h_s = np.abs(sdof.receptance(p.I_O, c_s + p.c_air, s.k_eq, w)) * M0
        for fi, a, b in zip(f, h_air, h_s, strict=True):
            rows.append({"set": s.label, "f_Hz": fi, "theta_air_rad": a, "theta_zeta_rad": b})
    df = pd.DataFrame(rows)
    out.table("frf", df, caption=(f"Steady amplitude against drive frequency; theta_air_rad with "
                                  f"the source's air damping, theta_zeta_rad with assumed "
                                  f"zeta = {z_frf:g} ({amplitude_label(p)})."), show=False)
    fig, ax = new_figure(figsize=(7.0, 4.4))
    colors = [f"C{i}" for i in range(len(cands))]
    for s, col in zip(cands, colors, strict=True):
        sub = df[df["set"] == s.label]
        ax.plot(sub["f_Hz"], np.minimum(sub["theta_air_rad"], clip), color=col, lw=1.2,
                label=f"{s.label} (f_n = {s.f_n:.1f} Hz), air damping")
        ax.plot(sub["f_Hz"], sub["theta_zeta_rad"], color=col, lw=0.9, ls="--")
        ax.plot([p.f], [s.theta], "o", color=col, ms=4)
    ax.plot([], [], color="0.3", ls="--", lw=0.9, label=f"zeta = {z_frf:g} (assumed)")
    ax.axhline(p.theta_max, color="red", lw=1.2, label=f"gap limit {p.theta_max:g} rad")
    ax.axvline(p.f, color="k", lw=0.8, label=f"drive {p.f:g} Hz")
    ax.axvline(f_alt, color="k", lw=0.8, ls=":", label=f"{f_alt:g} Hz (unrectified magnet)")
    ax.set_yscale("log")
    ax.set_ylim(1e-2, clip)
    ax.set_xlim(fr["f_min_Hz"], fr["f_max_Hz"])
    ax.set_xlabel("drive frequency f (Hz)")
    ax.set_ylabel("steady amplitude Theta (rad)")
    ax.legend(loc="upper left", fontsize="x-small", ncols=2)
    label_excitation(fig, p)
    out.figure("frf", fig, caption=(
        "Frequency response of the candidate sets: Theta(f) with the source's air damping "
        f"(resonance peaks clipped at {clip:g} rad; analytically Theta_st/(2 zeta) ~ 1e8 rad) "
        f"and with an assumed zeta = {z_frf:g} (dashed); dots: the operating point. "
        f"{amplitude_label(p)}."), data=["frf"])


def fig_design_and_margin(out, p, res, confs) -> None:
    from vibreport.plotting import new_figure

    df = pd.DataFrame([{"set": s.label, "k_total_N_m": s.k_total, "theta_rad": s.theta,
                        "dynamic_stiffness_per_M0_1_rad": (s.k_eq - p.I_O * p.omega**2) / p.M0,
                        "margin": s.margin, "within_limit": s.within_limit,
                        "above_resonance": s.above_resonance} for s in res.sets])
    out.table("design_chart", df, caption=("Design chart data: Theta and the signed dynamic "
                                            "stiffness (k_eq - I_O omega^2)/M0, which is +-1/Theta "
                                            "and linear in k_T."), show=False)
    k_res = p.I_O * p.omega**2 / p.R**2
    fig, (a1, a2) = new_figure(1, 2, figsize=(9.0, 4.0))
    for ax in (a1, a2):
        ax.axvspan(0.8**2 * k_res, 1.2**2 * k_res, color="0.9", label="f_n within +-20 % of f")
    ok = df["within_limit"]
    a1.semilogy(df.loc[ok, "k_total_N_m"], df.loc[ok, "theta_rad"], "o", color="C2",
                label="within limit")
    a1.semilogy(df.loc[~ok, "k_total_N_m"], df.loc[~ok, "theta_rad"], "x", color="C3",
                label="exceeds limit")
    a1.axhline(p.theta_max, color="red", lw=1, label=f"{p.theta_max:g} rad limit")
    _mark_named(a1, confs, res, out.printed["redesign.theta"]["value"])
    a1.set_xlabel("total plate stiffness k_T (N/m)")
    a1.set_ylabel("steady amplitude Theta (rad)")
    a1.legend(fontsize="x-small", loc="upper right")
    a2.plot(df["k_total_N_m"], df["dynamic_stiffness_per_M0_1_rad"], "o", color="C0",
            label="(k_eq - I_O omega^2)/M0")
    kk = np.linspace(0.0, df["k_total_N_m"].max() * 1.05, 50)
    a2.plot(kk, (kk * p.R**2 - p.I_O * p.omega**2) / p.M0, "-", color="C0", lw=0.8,
            label="slope R^2/M0, intercept -I_O omega^2/M0")
    a2.axhline(1 / p.theta_max, color="red", lw=1, label="+-1/theta_max")
    a2.axhline(-1 / p.theta_max, color="red", lw=1)
    a2.set_xlabel("total plate stiffness k_T (N/m)")
    a2.set_ylabel("signed 1/Theta (1/rad)")
    a2.legend(fontsize="x-small", loc="upper left")
    label_excitation(fig, p)
    out.figure("design_chart", fig, caption=(
        "Design chart: Theta at the drive frequency for every set (left) and the signed inverse "
        "amplitude, linear in k_T (right); feasible between the red lines in the right panel. "
        f"Grey: the +-20 % resonance band. {amplitude_label(p)}."), data=["design_chart"])

    fig, ax = new_figure(figsize=(8.0, 4.0))
    x = np.arange(len(df))
    colors = np.where(df["within_limit"], "C2", "C3")
    ax.bar(x, 100 * df["margin"].clip(lower=-100), color=colors)
    ax.axhline(0, color="k", lw=0.8)
    dm = out.results["design_margin"]
    ax.axhline(100 * dm, color="k", lw=0.8, ls="--",
               label=f"design margin {100 * dm:g} % (assumed)")
    names = {s.label: name for name, s in confs.items()}
    ax.set_xticks(x, [f"{lab} {names.get(lab, '')}".strip() for lab in df["set"]], rotation=90)
    ax.set_xlabel("plate set n_thick+n_thin (source's named sets)")
    ax.set_ylabel("margin to the gap limit (%)")
    if res.best is not None:
        i = df.index[df["set"] == res.best.label][0]
        ax.plot([x[i]], [100 * res.best.margin], "*", color="k", ms=10, label="chosen")
    ax.set_ylim(-105, 100)
    ax.legend(fontsize="small", loc="lower left")
    label_excitation(fig, p)
    out.figure("margin_chart", fig, caption=(
        "Margin (theta_max - Theta)/theta_max of every set (green: within the limit; bars "
        "clipped at -100 %), named sets annotated. " + amplitude_label(p) + "."),
        data=["design_chart"])


def _mark_named(ax, confs, res, source_theta: float) -> None:
    """Mark the source's redesign value, the inferred original and the chosen set."""
    from vibreport.plotting import mark_source_value

    r = confs["redesign"]
    o = confs["original"]
    mark_source_value(ax, [r.k_total], [source_theta],
                      label=f"source: redesign {r.label} 'exactly' {source_theta:g} rad")
    ax.plot([o.k_total], [o.theta], "s", mfc="none", mec="k", ms=8,
            label=f"original {o.label} (inferred)")
    if res.best is not None:
        ax.plot([res.best.k_total], [res.best.theta], "*", color="k", ms=9, label="chosen")


# ---------------------------------------------------------------------------- start-up


@dataclass(frozen=True)
class StartupPeak:
    """Largest |theta| of the response from rest, rad, and when it occurs, s."""

    label: str
    zeta: float
    peak: float
    t_peak: float


def startup_response(p: Params, s: PlateSet, zeta: float, t: np.ndarray,
                     waveform: str) -> np.ndarray:
    """Response from rest with air damping plus structural ratio ``zeta``, rad."""
    c = p.c_air + 2.0 * zeta * p.I_O * s.omega_n
    return sdof.harmonic_response_from_rest(p.I_O, c, s.k_eq, p.M0, p.omega, t, waveform)


def startup(out, cfg, p, s) -> None:
    """Start-up transient of the chosen set from rest (undamped and assumed damping)."""
    from vibreport.plotting import new_figure

    tr = cfg["time_response"]
    wf = cfg["excitation"]["forcing_waveform"]
    zs = cfg["assumed_not_from_source"]["zeta_startup"]
    t = np.arange(0.0, tr["startup_t_end_s"] + tr["t_step_s"] / 2, tr["t_step_s"])
    t_fine = np.linspace(0.0, tr["startup_t_end_s"], 50 * len(t) + 1)
    cases = [("undamped (air only)", 0.0)] + [(f"zeta = {z:g} (assumed)", z) for z in zs]
    rows, peaks = [], []
    for label, z in cases:
        th = startup_response(p, s, z, t, wf)
        rows += [{"case": label, "zeta": z, "t_s": ti, "theta_rad": v}
                 for ti, v in zip(t, th, strict=True)]
        fine = np.abs(startup_response(p, s, z, t_fine, wf))
        i = int(np.argmax(fine))
        peaks.append(StartupPeak(label, z, float(fine[i]), float(t_fine[i])))
    df = pd.DataFrame(rows)
    out.table("startup", df, caption=(f"Start-up of set {s.label} from rest under "
                                      f"{wf} forcing ({amplitude_label(p)})."), show=False)
    fig, ax = new_figure(figsize=(7.0, 4.0))
    ax.axhspan(-p.theta_max, p.theta_max, color="0.9", label=f"+-{p.theta_max:g} rad gap limit")
    for (label, _), col in zip(cases, ("0.6", "C0", "C1", "C2", "C3", "C4"), strict=False):
        sub = df[df["case"] == label]
        ax.plot(sub["t_s"], sub["theta_rad"], color=col, lw=0.6, label=label)
    ax.axhline(s.theta, color="k", lw=0.8, ls="--", label=f"steady Theta = {s.theta:.4f} rad")
    ax.axhline(-s.theta, color="k", lw=0.8, ls="--")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("theta (rad)")
    fig.legend(*ax.get_legend_handles_labels(), loc="outside lower center", fontsize="x-small",
               ncols=3)
    label_excitation(fig, p)
    out.figure("startup", fig, caption=(
        f"Start-up transient of the chosen set {s.label} from rest ({wf} forcing), undamped and "
        "with assumed structural damping, against the gap limit band."), data=["startup"])
    pk = pd.DataFrame([{"case": q.label, "zeta": q.zeta, "peak_rad": q.peak,
                        "peak_over_Theta": q.peak / s.theta, "t_peak_s": q.t_peak,
                        "decay_time_s": (1 / (q.zeta * s.omega_n) if q.zeta else
                                         1 / (s.zeta_air * s.omega_n)),
                        "exceeds_limit": q.peak > p.theta_max} for q in peaks])
    out.table("startup_peaks", pk, caption=(
        f"Largest |theta| during start-up of {s.label} within {tr['startup_t_end_s']:g} s; "
        "undamped bounds: 2 Theta (cos forcing), Theta (1 + beta) (sin forcing)."), show=True)
    r = out.results
    r["startup"] = {"set": s.label, "waveform": wf,
                    "bound_cos_rad": 2 * s.theta, "bound_sin_rad": s.theta * (1 + s.beta),
                    "peaks": [{"case": q.label, "zeta": q.zeta, "peak_rad": q.peak,
                               "t_peak_s": q.t_peak, "ratio": q.peak / s.theta} for q in peaks]}


# ---------------------------------------------------------------------------- stress


def stress_and_fatigue(out, cfg, p, res, confs, chosen) -> None:
    """Plate stress of every set against the assumed yield and endurance limits."""
    from vibreport.plotting import new_figure

    asm = cfg["assumed_not_from_source"]
    sy, se = asm["yield_strength_Pa"], asm["endurance_limit_Pa"]
    rows = []
    for s in res.sets:
        for typ, n, sig in (("thick", s.n_thick, s.sigma_thick),
                            ("thin", s.n_thin, s.sigma_thin)):
            if n:
                rows.append({"set": s.label, "plate": typ, "sigma_MPa": sig / 1e6,
                             "yield_factor_of_safety": sy / sig,
                             "endurance_factor_of_safety": se / sig,
                             "delta_m": p.R * s.theta, "delta_over_l": p.R * s.theta / p.l})
    df = pd.DataFrame(rows)
    out.table("plate_stress", df, caption=(
        "Bending stress amplitude of the plates (all deflect by delta = R Theta), against the "
        f"ASSUMED yield {sy / 1e6:g} MPa and endurance limit {se / 1e6:g} MPa (not from the "
        f"source). {amplitude_label(p)}."), show=False)
    fig, ax = new_figure(figsize=(8.0, 4.0))
    labels = [s.label for s in res.sets]
    x = {lab: i for i, lab in enumerate(labels)}
    for typ, mk, col in (("thick", "o", "C0"), ("thin", "s", "C1")):
        sub = df[df["plate"] == typ]
        ax.semilogy([x[v] for v in sub["set"]], sub["sigma_MPa"], mk, color=col,
                    label=f"{typ} plate")
    ax.axhline(sy / 1e6, color="red", lw=1, label=f"yield {sy / 1e6:g} MPa (assumed)")
    ax.axhline(se / 1e6, color="red", lw=1, ls="--",
               label=f"endurance limit {se / 1e6:g} MPa (assumed)")
    ax.set_xticks(range(len(labels)), labels, rotation=90)
    ax.set_xlabel("plate set n_thick+n_thin")
    ax.set_ylabel("bending stress amplitude (MPa)")
    ax.legend(fontsize="small", loc="upper left")
    label_excitation(fig, p)
    out.figure("plate_stress", fig, caption=(
        "Plate bending stress at the steady amplitude of every set (log scale) against assumed "
        "mild-steel yield and endurance limits."), data=["plate_stress"])
    # first yield and endurance angles
    r = out.results
    thick_y = plates.deflection_at_stress(sy, p.E, p.t1, p.l, p.boundary)
    thin_y = plates.deflection_at_stress(sy, p.E, p.t2, p.l, p.boundary)
    thick_e = plates.deflection_at_stress(se, p.E, p.t1, p.l, p.boundary)
    r["stress"] = {
        "chosen_thick_MPa": chosen.sigma_thick / 1e6, "chosen_thin_MPa": chosen.sigma_thin / 1e6,
        "original_thick_MPa": confs["original"].sigma_thick / 1e6,
        "yield_MPa": sy / 1e6, "endurance_MPa": se / 1e6,
        "fos_yield_chosen": sy / chosen.stress_max,
        "delta_chosen_m": p.R * chosen.theta, "delta_over_l_chosen": p.R * chosen.theta / p.l,
        "thick_yield_delta_m": thick_y, "thick_yield_theta_rad": thick_y / p.R,
        "thin_yield_delta_m": thin_y, "thin_yield_theta_rad": thin_y / p.R,
        "thick_endurance_theta_rad": thick_e / p.R,
        "cycles_per_hour": 3600 * p.f, "hours_to_1e6_cycles": 1e6 / (3600 * p.f),
        "n_sets_below_yield": int(sum(s.stress_max <= sy for s in res.sets)),
        "ultimate_MPa": asm["ultimate_strength_Pa"] / 1e6,
        "endurance_marin_MPa": marin_endurance_hot_rolled(asm["ultimate_strength_Pa"]) / 1e6,
    }


def marin_endurance_hot_rolled(su: float) -> float:
    """Endurance limit ``0.5 Su k_a`` with the hot-rolled surface factor, Pa.

    ``k_a = 57.7 Su[MPa]^-0.718`` (Shigley); no size, load, reliability or
    stress-concentration factors. Used only to show where the assumed value comes from.
    """
    su_mpa = su / 1e6
    return 0.5 * su * 57.7 * su_mpa**-0.718


# ---------------------------------------------------------------------------- robustness


def robustness(out, cfg, p, s) -> None:
    """Elasticities of Theta, tolerance cases and the loads that use up the margin."""
    from vibreport.plotting import new_figure

    asm = cfg["assumed_not_from_source"]
    step = asm["robustness_step"]
    tol = asm["thickness_tolerance_m"]
    rows = []
    for field, label in SENSITIVITY_INPUTS:
        x = getattr(p, field)
        lo = theta_of(replace(p, **{field: x * (1 - step)}), s.n_thick, s.n_thin)
        hi = theta_of(replace(p, **{field: x * (1 + step)}), s.n_thick, s.n_thin)
        rows.append({"input": label, "case": f"+-{100 * step:g} %",
                     "elasticity": elasticity(p, field, s.n_thick, s.n_thin),
                     "theta_low_rad": lo, "theta_high_rad": hi,
                     "within_limit_both": bool(max(lo, hi) <= p.theta_max)})
    th_thinner = theta_of(replace(p, t1=p.t1 - tol, t2=p.t2 - tol), s.n_thick, s.n_thin)
    th_thicker = theta_of(replace(p, t1=p.t1 + tol, t2=p.t2 + tol), s.n_thick, s.n_thin)
    rows.append({"input": "both plate thicknesses", "case": f"+-{tol * 1e3:g} mm (assumed)",
                 "elasticity": float("nan"), "theta_low_rad": th_thinner,
                 "theta_high_rad": th_thicker,
                 "within_limit_both": bool(max(th_thinner, th_thicker) <= p.theta_max)})
    df = pd.DataFrame(rows)
    out.table("sensitivity", df, caption=(
        f"Robustness of the chosen set {s.label}: elasticity d ln Theta / d ln x, Theta at "
        f"+-{100 * step:g} % of each input (low = input decreased) and at the assumed plate "
        f"thickness tolerance. Steady Theta = {s.theta:.5g} rad, limit {p.theta_max:g} rad."),
        show=True)
    fig, ax = new_figure(figsize=(7.0, 4.2))
    order = df.iloc[::-1].reset_index(drop=True)
    y = np.arange(len(order))
    for i, row in order.iterrows():
        a, b = row["theta_low_rad"], row["theta_high_rad"]
        ax.barh(y[i], b - s.theta, left=s.theta, color="C0", height=0.6)
        ax.barh(y[i], a - s.theta, left=s.theta, color="C1", height=0.6)
    ax.axvline(s.theta, color="k", lw=0.8, label=f"Theta {s.label} = {s.theta:.4f} rad")
    ax.axvline(p.theta_max, color="red", lw=1, label=f"limit {p.theta_max:g} rad")
    ax.set_yticks(y, [f"{a} ({c})" for a, c in zip(order["input"], order["case"], strict=True)],
                  fontsize="small")
    ax.set_xlabel("steady amplitude Theta (rad)")
    from matplotlib.patches import Patch

    handles, _ = ax.get_legend_handles_labels()
    handles += [Patch(color="C1", label="input decreased"),
                Patch(color="C0", label="input increased")]
    fig.legend(handles=handles, fontsize="x-small", loc="outside lower center", ncols=2)
    label_excitation(fig, p)
    out.figure("sensitivity", fig, caption=(
        f"Tornado chart: Theta of the chosen set {s.label} for +-{100 * step:g} % in each input "
        f"and for the assumed +-{tol * 1e3:g} mm thickness tolerance."), data=["sensitivity"])
    f_lim = drive_frequency_at_limit(p, s)
    m_lim = added_mass_at_limit(p, s)
    out.results["robustness"] = {
        "set": s.label,
        "elasticities": {lab: e for lab, e in zip(df["input"], df["elasticity"], strict=True)
                         if math.isfinite(e)},
        "tol_mm": tol * 1e3, "theta_tol_low_rad": th_thicker, "theta_tol_high_rad": th_thinner,
        "f_at_limit_Hz": f_lim, "f_at_limit_rel": f_lim / p.f - 1,
        "added_mass_at_limit_kg": m_lim,
    }


def variants(out, cfg, p, confs) -> None:
    """The search under the source's ambiguities (labelled variants, spec 5.3)."""
    asm = cfg["assumed_not_from_source"]
    other_kind = "force" if p.amplitude_kind == "moment" else "moment"
    other_bc = "fixed_guided" if p.boundary == "cantilever" else "cantilever"
    base_cv = cfg["air_damping"]["formula"]
    alt_omega = 2 * math.pi * asm["drive_frequency_alt_Hz"]
    alt_c = air_damping_variants(cfg, alt_omega)[base_cv]
    cases = [
        ("as configured", p),
        (f"amplitude read as {other_kind}", replace(p, amplitude_kind=other_kind)),
        (f"plates {other_bc}", replace(p, boundary=other_bc)),
        (f"drive {asm['drive_frequency_alt_Hz']:g} Hz", replace(p, f=asm["drive_frequency_alt_Hz"],
                                                                c_air=alt_c)),
    ]
    rows = []
    summary = {}
    keys = ("configured", "amplitude", "boundary", "frequency")
    for key, (label, q) in zip(keys, cases, strict=True):
        rs = search(q, cfg["search"]["n_thick"], cfg["search"]["n_thin"],
                    design_margin=asm["design_margin"],
                    include_above_resonance=cfg["search"]["report_above_resonance"])
        o = evaluate(q, confs["original"].n_thick, confs["original"].n_thin)
        d = evaluate(q, confs["redesign"].n_thick, confs["redesign"].n_thin)
        row = {"variant": label, "amplitude_kind": q.amplitude_kind, "M0_N_m": q.M0,
               "boundary_condition": q.boundary, "frequency_Hz": q.f,
               "theta_original_rad": o.theta, "beta_original": o.beta,
               "theta_redesign_rad": d.theta, "beta_redesign": d.beta,
               "best_set": rs.best.label if rs.best else "none",
               "theta_best_rad": rs.best.theta if rs.best else float("nan"),
               "beta_best": rs.best.beta if rs.best else float("nan"),
               "best_below_resonance": rs.best_below.label if rs.best_below else "none",
               "theta_best_below_rad": rs.best_below.theta if rs.best_below else float("nan"),
               "redesign_is_best": bool(rs.best and rs.best.label == d.label)}
        rows.append(row)
        summary[key] = row
        if label.startswith("amplitude read as"):
            df_other = configurations_frame(q, rs, {n: evaluate(q, c.n_thick, c.n_thin)
                                                    for n, c in confs.items()},
                                            cfg["search"]["resonance_band_fraction"],
                                            asm["design_margin"])
            out.table(f"configurations_{other_kind}_reading", df_other, caption=(
                f"The plate-set search under the {other_kind} reading of the source's F0 "
                f"(sensitivity case; {amplitude_label(q)})."), show=False)
    out.table("variants", pd.DataFrame(rows), caption=(
        "The search under the source's ambiguities, one labelled variant per row (each row "
        "states its own amplitude reading and M0; the rows are separate models, not to be "
        "combined)."), show=True)
    out.results["variants"] = summary
    out.results["other_reading_table"] = f"configurations_{other_kind}_reading"


def plausibility(r, p, s, x_code: float) -> None:
    """Rim velocity and acceleration of the chosen set, and what the gap limit implies."""
    r["plausibility"] = {
        "rim_travel_at_limit_m": p.R * p.theta_max,
        "rim_velocity_m_s": p.R * s.theta * p.omega,
        "rim_acceleration_g": p.R * s.theta * p.omega**2 / G0,
        "limit_acceleration_g": p.R * p.theta_max * p.omega**2 / G0,
        "mass_controlled_theta_rad": p.M0 / (p.I_O * p.omega**2),
        "theta_from_code_x_rad": x_code / p.R,
        "x_code_m": x_code,
    }
