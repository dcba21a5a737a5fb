"""feeder_bowl strength and robustness: plate stress against assumed limits, elasticities and
tolerances of the chosen set, the search under the source's ambiguities, plausibility.

Pure functions returning tables and results; they draw nothing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import pandas as pd

from vibreport.numerics import plates

from .design import configurations_frame
from .inputs import Inputs
from .model import (
    SENSITIVITY_INPUTS,
    error_to_limit,
    Params,
    PlateSet,
    SearchResult,
    added_mass_at_limit,
    air_damping_variants,
    drive_frequency_at_limit,
    elasticity,
    evaluate,
    search,
    theta_of,
)

G0 = 9.80665  #: standard gravity, m/s^2 (only to express accelerations in g)


def stress_table(inp: Inputs, p: Params, res: SearchResult, confs: dict[str, PlateSet],
                 chosen: PlateSet) -> tuple[pd.DataFrame, dict[str, Any]]:
    """Plate stress of every set against the assumed yield and endurance limits."""
    asm = inp.assumed_not_from_source
    sy, se = asm.yield_strength_Pa, asm.endurance_limit_Pa
    rows = []
    for s in res.sets:
        for typ, n, sig in (("thick", s.n_thick, s.sigma_thick),
                            ("thin", s.n_thin, s.sigma_thin)):
            if n:
                rows.append({"set": s.label, "plate": typ, "sigma_MPa": sig / 1e6,
                             "yield_factor_of_safety": sy / sig,
                             "endurance_factor_of_safety": se / sig,
                             "delta_m": p.R * s.theta, "delta_over_l": p.R * s.theta / p.l})
    # first yield and endurance angles
    thick_y = plates.deflection_at_stress(sy, p.E, p.t1, p.l, p.boundary)
    thin_y = plates.deflection_at_stress(sy, p.E, p.t2, p.l, p.boundary)
    thick_e = plates.deflection_at_stress(se, p.E, p.t1, p.l, p.boundary)
    results = {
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
        "ultimate_MPa": asm.ultimate_strength_Pa / 1e6,
        "endurance_marin_MPa": marin_endurance_hot_rolled(asm.ultimate_strength_Pa) / 1e6,
    }
    return pd.DataFrame(rows), results


def marin_endurance_hot_rolled(su: float) -> float:
    """Endurance limit ``0.5 Su k_a`` with the hot-rolled surface factor, Pa.

    ``k_a = 57.7 Su[MPa]^-0.718`` (Shigley); no size, load, reliability or
    stress-concentration factors. Used only to show where the assumed value comes from.
    """
    su_mpa = su / 1e6
    return 0.5 * su * 57.7 * su_mpa**-0.718


# ---------------------------------------------------------------------------- robustness


@dataclass(frozen=True)
class Robustness:
    table: pd.DataFrame  #: sensitivity.csv
    step: float  #: relative input change
    tol: float  #: m, plate thickness tolerance
    results: dict[str, Any]


def robustness(inp: Inputs, p: Params, s: PlateSet) -> Robustness:
    """Elasticities of Theta, tolerance cases and the loads that use up the margin."""
    asm = inp.assumed_not_from_source
    step = asm.robustness_step
    tol = asm.thickness_tolerance_m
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
                 # both thicknesses scaled together: the sum of their elasticities
                 "elasticity": sum(r["elasticity"] for r in rows
                                   if r["input"].endswith(("thickness t1", "thickness t2"))),
                 "theta_low_rad": th_thinner,
                 "theta_high_rad": th_thicker,
                 "within_limit_both": bool(max(th_thinner, th_thicker) <= p.theta_max)})
    df = pd.DataFrame(rows)
    f_lim = drive_frequency_at_limit(p, s)
    m_lim = added_mass_at_limit(p, s)
    results = {
        "set": s.label,
        "elasticities": {lab: e for lab, e in zip(df["input"], df["elasticity"], strict=True)
                         if math.isfinite(e) and lab != "both plate thicknesses"},
        "tol_mm": tol * 1e3, "theta_tol_low_rad": th_thicker, "theta_tol_high_rad": th_thinner,
        "f_at_limit_Hz": f_lim, "f_at_limit_rel": f_lim / p.f - 1,
        "added_mass_at_limit_kg": m_lim,
        # the relative error in each input that alone brings Theta to the limit
        "error_to_limit": {label: error_to_limit(p, field, s.n_thick, s.n_thin)
                           for field, label in SENSITIVITY_INPUTS},
        "theta_rise_to_limit": p.theta_max / s.theta - 1 if s.theta > 0 else math.nan,
    }
    return Robustness(df, step, tol, results)


@dataclass(frozen=True)
class Variants:
    table: pd.DataFrame  #: variants.csv, one labelled variant per row
    other_kind: str  #: the other reading of the source's F0
    other_params: Params  #: the model under that reading
    other_table: pd.DataFrame  #: the plate-set search under that reading
    summary: dict[str, Any]


def variants(inp: Inputs, p: Params, confs: dict[str, PlateSet]) -> Variants:
    """The search under the source's ambiguities (labelled variants, spec 5.3)."""
    asm = inp.assumed_not_from_source
    other_kind = "force" if p.amplitude_kind == "moment" else "moment"
    other_bc = "fixed_guided" if p.boundary == "cantilever" else "cantilever"
    base_cv = inp.air_damping.formula
    alt_omega = 2 * math.pi * asm.drive_frequency_alt_Hz
    alt_c = air_damping_variants(inp, alt_omega)[base_cv]
    other_inertia = 1.0 if p.inertia_factor != 1.0 else 0.5
    inertia_label = "thin ring (I_O = m R^2)" if other_inertia == 1.0 else \
        "solid disc (I_O = m R^2/2)"
    cases = [
        ("as configured", p),
        (f"amplitude read as {other_kind}", replace(p, amplitude_kind=other_kind)),
        (f"plates {other_bc}", replace(p, boundary=other_bc)),
        (f"drive {asm.drive_frequency_alt_Hz:g} Hz", replace(p, f=asm.drive_frequency_alt_Hz,
                                                             c_air=alt_c)),
        (f"inertia of a {inertia_label}", replace(p, inertia_factor=other_inertia)),
    ]
    rows = []
    summary = {}
    other = None
    keys = ("configured", "amplitude", "boundary", "frequency", "inertia")
    for key, (label, q) in zip(keys, cases, strict=True):
        rs = search(q, inp.search.n_thick, inp.search.n_thin,
                    design_margin=asm.design_margin,
                    include_above_resonance=inp.search.report_above_resonance)
        o = evaluate(q, confs["original"].n_thick, confs["original"].n_thin)
        d = evaluate(q, confs["redesign"].n_thick, confs["redesign"].n_thin)
        row = {"variant": label, "amplitude_kind": q.amplitude_kind, "M0_N_m": q.M0,
               "boundary_condition": q.boundary, "frequency_Hz": q.f,
               "inertia_factor": q.inertia_factor,
               "theta_original_rad": o.theta, "beta_original": o.beta,
               "theta_redesign_rad": d.theta, "beta_redesign": d.beta,
               "best_set": rs.best.label if rs.best else "none",
               "theta_best_rad": rs.best.theta if rs.best else 0.0,
               "beta_best": rs.best.beta if rs.best else 0.0,
               "best_below_resonance": rs.best_below.label if rs.best_below else "none",
               "theta_best_below_rad": rs.best_below.theta if rs.best_below else 0.0,
               "redesign_is_best": bool(rs.best and rs.best.label == d.label)}
        rows.append(row)
        summary[key] = row
        if label.startswith("amplitude read as"):
            df_other = configurations_frame(q, rs, {n: evaluate(q, c.n_thick, c.n_thin)
                                                    for n, c in confs.items()},
                                            inp.search.resonance_band_fraction,
                                            asm.design_margin)
            other = (q, df_other)
    return Variants(pd.DataFrame(rows), other_kind, other[0], other[1], summary)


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
