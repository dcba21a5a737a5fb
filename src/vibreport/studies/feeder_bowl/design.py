"""feeder_bowl design: the source's chain, the plate-set enumeration, the continuous optimum
and the damped amplitudes (pure functions returning tables and results; they draw nothing)."""

from __future__ import annotations

import math
from typing import Any

import pandas as pd

from vibreport.numerics import air_damping, plates, sdof

from .inputs import Inputs
from .model import (
    Params,
    PlateSet,
    SearchResult,
    air_damping_variants,
    damped_amplitude,
    damping_reduction,
    evaluate,
)


def chain_table(confs: dict[str, PlateSet]) -> pd.DataFrame:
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
    return pd.DataFrame(p_rows)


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
            # the stress a plate of each type carries at R Theta (would carry, if not fitted)
            "sigma_thick_MPa": s.sigma_thick / 1e6,
            "sigma_thin_MPa": s.sigma_thin / 1e6,
            "startup_peak_bound_rad": 2.0 * s.theta,
            "startup_within_limit": bool(2.0 * s.theta <= p.theta_max),
            "above_resonance": s.above_resonance,
            "near_resonance": bool(abs(1.0 / s.beta - 1.0) <= band),
            "M0_N_m": p.M0, "amplitude_kind": p.amplitude_kind,
            "role": roles(s, confs, res, design_margin),
        })
    return pd.DataFrame(rows)



def configurations_table(inp: Inputs, p: Params, res: SearchResult,
                         confs: dict[str, PlateSet]) -> tuple[pd.DataFrame, str]:
    """The enumeration as reported, and the caption's note on sets left out."""
    band = inp.search.resonance_band_fraction
    df = configurations_frame(p, res, confs, band, inp.assumed_not_from_source.design_margin)
    above = ""
    if not inp.search.report_above_resonance:
        df = df[~df["above_resonance"]].reset_index(drop=True)
        above = " Sets above resonance are left out (search.report_above_resonance: false)."
    return df, above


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




def damping_tables(inp: Inputs, p: Params, res: SearchResult,
                   chosen: PlateSet) -> tuple[pd.DataFrame, pd.DataFrame, dict[str, Any]]:
    """Damped amplitudes of every set (air and assumed structural), the air formulas, results."""
    zs = inp.assumed_not_from_source.zeta_structural
    rows = []
    for s in res.sets:
        rows.append({"n_thick": s.n_thick, "n_thin": s.n_thin, "damping": "air (source formula)"
                     if inp.air_damping.formula == "source_code" else "air",
                     "zeta": s.zeta_air, "theta_rad": s.theta_air,
                     "rel_reduction": damping_reduction(s.beta, s.zeta_air)})
        for z in zs:
            rows.append({"n_thick": s.n_thick, "n_thin": s.n_thin,
                         "damping": "structural (assumed)", "zeta": z,
                         "theta_rad": damped_amplitude(s, p.M0, z),
                         "rel_reduction": damping_reduction(s.beta, z)})
    cv = air_damping_variants(inp, p.omega)
    labels = {"source_code": "as in source code (units inconsistent)",
              "couette": "Couette gaps, bowl diameter D (dimensionally consistent)",
              "stokes_layer": "oscillating Stokes layer over bottom and side wall"}
    drows = []
    for k, c in cv.items():
        drows.append({"formula": k, "description": labels[k], "c_N_m_s_rad": c,
                      "zeta_chosen_set": sdof.damping_ratio(p.I_O, c, chosen.k_eq),
                      "decay_time_s": 2 * p.I_O / c})
    r: dict[str, Any] = {}
    r["air_damping"] = {row["formula"]: {"c": row["c_N_m_s_rad"], "zeta": row["zeta_chosen_set"],
                                         "decay_time_s": row["decay_time_s"]} for row in drows}
    r["zeta_air_range"] = [min(s.zeta_air for s in res.sets), max(s.zeta_air for s in res.sets)]
    r["two_zeta_fn_Hz"] = p.c_air / (2 * math.pi * p.I_O)
    r["stokes_delta_m"] = air_damping.stokes_layer_thickness(
        inp.air_damping.viscosity_Pa_s, inp.assumed_not_from_source.air_density_kg_m3, p.omega)
    r["structural_reduction_chosen"] = {str(z): damping_reduction(chosen.beta, z) for z in zs}
    r["theta_structural_max_zeta_chosen"] = damped_amplitude(chosen, p.M0, max(zs))
    r["zeta_structural_max"] = max(zs)
    return pd.DataFrame(rows), pd.DataFrame(drows), r
