"""The order of work of ``vehicle_models``: compute, tables, source comparison, checks, figures."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from vibreport.study import StudyOutput

from . import body, chains, checks, claims, figures, ride, rig, roller, source, tables
from .inputs import Inputs, PlantForm


@dataclass
class Computed:
    """Everything the tables, the comparison, the checks and the figures read."""

    inp: Inputs
    m1: dict[str, body.SdofCase]
    m2c: body.ForcedExample
    m2a: chains.Chain
    m2a_modes: chains.Modes
    m2a_cf: chains.PitchBounceClosedForm
    m2b: chains.Chain
    m2b_modes: chains.Modes
    m2b_cf: chains.QuarterCarClosedForm
    m2b_peak: tuple[float, float]
    m3: dict[float, chains.Chain]
    m3_modes: dict[float, chains.Modes]
    m3_peaks: dict[float, tuple[float, float]]
    bumps: dict[str, list[chains.BumpResult]]
    bumps_sens: dict[str, list[chains.BumpResult]]  # with more tyre damping
    sine_hist: dict[float, dict]
    m4_G: Any
    m4_L: Any
    m4_T: Any
    m4_margins: rig.Margins
    m4_rows: list[rig.LoopResult]
    m4_reaction: rig.ReactionCurve
    m4_ultimate: list[rig.Ultimate]
    m4_force: rig.RamForce
    m4_scan: pd.DataFrame
    m5_coded: roller.RollerCase
    m5_cases: list[roller.RollerCase]
    m5_plausible: list[roller.RollerCase]
    comfort: pd.DataFrame
    convergence: pd.DataFrame
    realisations: list[ride.Realisation]
    payload: pd.DataFrame
    carpet: pd.DataFrame


def compute(inp: Inputs) -> Computed:
    m1 = {n: body.analyse_case(n, p, inp.m1) for n, p in inp.m1.cases.items()}
    m2a = chains.pitch_bounce(inp.m2a)
    m2b = chains.quarter_car(inp.m2b)
    m3 = {float(k2): chains.seat_car(inp.m3, float(k2)) for k2 in inp.m3.k2_cases}
    bump_models = {"m2b": m2b, "m3": m3[float(inp.m3.k2_cases[0])]}
    bumps = {n: [chains.bump_response(ch, inp.road.bump, v, inp.road.g)
                 for v in inp.road.bump.speeds_km_h] for n, ch in bump_models.items()}
    dc = inp.road.bump.tyre_damping_sensitivity
    bumps_sens = {n: [chains.bump_response(chains.with_tyre_damping(ch, dc), inp.road.bump, v,
                                           inp.road.g) for v in inp.road.bump.speeds_km_h]
                  for n, ch in bump_models.items()}
    sine_hist = {float(v): sine_history(inp, m2b, float(v))
                 for v in inp.road.sine.time_history_speeds_km_h}
    G, _, L, T = rig.source_loop(inp.m4)
    return Computed(
        inp=inp, m1=m1, m2c=body.forced_example(inp.m2c),
        m2a=m2a, m2a_modes=chains.modes(m2a), m2a_cf=chains.pitch_bounce_closed_form(inp.m2a),
        m2b=m2b, m2b_modes=chains.modes(m2b), m2b_cf=chains.quarter_car_closed_form(inp.m2b),
        m2b_peak=chains.peak_gain(m2b, 1, 0.1, 1000.0),
        m3=m3, m3_modes={k: chains.modes(ch) for k, ch in m3.items()},
        m3_peaks={k: chains.peak_gain(ch, 2, 0.1, 1000.0) for k, ch in m3.items()},
        bumps=bumps, bumps_sens=bumps_sens, sine_hist=sine_hist, m4_G=G, m4_L=L, m4_T=T,
        m4_margins=rig.margins(L, T), m4_rows=_m4_rows(inp),
        m4_reaction=rig.reaction_curve(rig.plant(inp.m4, PlantForm.SOURCE_MASS_NORMALISED)),
        m4_ultimate=[rig.ultimate(inp.m4, None), rig.ultimate(inp.m4, inp.m4.actuator_lag_tau),
                     *[rig.ultimate(inp.m4, float(t))
                       for t in inp.m4.actuator_lag_tau_sensitivity]],
        m4_force=rig.ram_force(inp.m4),
        m4_scan=rig.gain_scan(inp.m4, np.asarray(inp.m4.gain_scan_factors)),
        m5_coded=roller.source_as_coded(inp.m5), m5_cases=roller.sensitivity(inp.m5),
        m5_plausible=roller.plausible(inp.m5),
        **dict(zip(("comfort", "convergence"), ride.comfort_table(inp), strict=True)),
        realisations=ride.realisations(inp),
        payload=ride.payload_table(inp), carpet=ride.carpet_table(inp))


def sine_history(inp: Inputs, ch: chains.Chain, v_kmh: float, method: str = "modal") -> dict:
    s = inp.road.sine
    w = body.rate_constant(s.wavelength) * v_kmh
    t = np.arange(0.0, s.time_history_t_end + s.time_history_dt / 2, s.time_history_dt)
    h = chains.simulate(ch, lambda tt: s.amplitude * np.sin(w * tt),
                        lambda tt: s.amplitude * w * np.cos(w * tt), t, method=method)
    return {**h, "omega": w}


def _m4_rows(inp: Inputs) -> list[rig.LoopResult]:
    p = inp.m4
    G = rig.plant(p, PlantForm.SOURCE_MASS_NORMALISED)
    rc = rig.reaction_curve(G)
    kp_zn, ki_zn, kd_zn = rig.zn_reaction_pid(rc)
    kp_cc, ki_cc, kd_cc, _, _ = rig.cohen_coon_pid(rc)
    u = rig.ultimate(p, p.actuator_lag_tau)
    zn_u = rig.zn_ultimate_rules(u.Ku, u.Pu).iloc[2]
    other = (PlantForm.PHYSICAL if p.plant_form is PlantForm.SOURCE_MASS_NORMALISED
             else PlantForm.SOURCE_MASS_NORMALISED)
    rows = [
        rig.closed_loop("source", p.kp, p.ki, p.kd, p, role="source"),
        rig.closed_loop(f"source gains on the {other} plant", p.kp, p.ki, p.kd, p, form=other,
                        role="other_form"),
        rig.closed_loop("source, derivative on measurement", p.kp, p.ki, p.kd, p,
                        structure="PI-D (derivative on measurement)", role="d_on_measurement"),
        rig.closed_loop("ZN reaction curve", kp_zn, ki_zn, kd_zn, p,
                        form=PlantForm.SOURCE_MASS_NORMALISED, role="zn_reaction"),
        rig.closed_loop("Cohen-Coon", kp_cc, ki_cc, kd_cc, p,
                        form=PlantForm.SOURCE_MASS_NORMALISED, role="cohen_coon"),
        rig.closed_loop(f"ZN ultimate cycle, lag {p.actuator_lag_tau:g} s", float(zn_u.Kp),
                        float(zn_u.ki), float(zn_u.kd), p, form=PlantForm.SOURCE_MASS_NORMALISED,
                        lag_tau=p.actuator_lag_tau, role="zn_ultimate"),
        rig.closed_loop(f"source, lag {p.actuator_lag_tau:g} s", p.kp, p.ki, p.kd, p,
                        lag_tau=p.actuator_lag_tau, role="source_lag"),
    ]
    rows += [rig.closed_loop(g.id, g.kp, g.ki, g.kd, p, role=f"user:{g.id}")
             for g in p.gain_sets]
    return rows


def execute(inp: Inputs, out: StudyOutput) -> None:
    """Run the study into ``out``."""
    c = compute(inp)
    tables.write_all(c, out)
    source.compare_all(c, out)
    checks.run_checks(c, out)
    figures.draw_all(c, out)
    claims.make_all(c, out)
    out.results.update(tables.results(c))
