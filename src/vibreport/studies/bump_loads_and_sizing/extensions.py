"""Extensions beyond the source: bump-force sensitivity (7.1), the spring design search (7.5),
the uncertainty of C_f (7.6) and the material data next to realistic values (7.4).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from . import damper as dmp
from . import loads, springs
from .inputs import Inputs


def bump_sensitivity(inp: Inputs) -> pd.DataFrame:
    """Vertical bump force over speed x height: gradual (textbook, source) and edge (both)."""
    veh, s, gra, sud = inp.vehicle, inp.sensitivity, inp.gradual, inp.sudden
    m = loads.rear_mass(veh.m_vehicle, veh.m_rider, veh.m_pillion, veh.share_vr, veh.share_p)
    W = m * veh.g
    V, H = np.meshgrid(s.speeds, s.heights, indexing="ij")
    a_tb = loads.shm_accel_textbook(H, gra.L, V)
    a_src = loads.shm_accel_source(H, V, veh.r_gradual_source, gra.theta_source,
                                   gra.height_factor_source)
    parts = [
        pd.DataFrame({"speed_m_s": V.ravel(), "bump_height_m": H.ravel(),
                      "force_N": (m * a_tb + W).ravel(), "method": "gradual_textbook",
                      "acceleration_m_s2": a_tb.ravel()}),
        pd.DataFrame({"speed_m_s": V.ravel(), "bump_height_m": H.ravel(),
                      "force_N": (veh.m_source * a_src + veh.W_source).ravel(),
                      "method": "gradual_as_source", "acceleration_m_s2": a_src.ravel()}),
    ]
    VE, YE = np.meshgrid(s.speeds, s.edge_heights, indexing="ij")
    u = loads.edge_hub_speed(veh.r, YE, VE, sud.t_c)
    a_e = loads.sudden_accel_textbook(u, sud.t_c)
    a_es = loads.sudden_accel_source(VE, u, sud.t_c)
    parts += [
        pd.DataFrame({"speed_m_s": VE.ravel(), "bump_height_m": YE.ravel(),
                      "force_N": (m * a_e + W).ravel(), "method": "edge_textbook",
                      "acceleration_m_s2": a_e.ravel(), "hub_velocity_m_s": u.ravel()}),
        pd.DataFrame({"speed_m_s": VE.ravel(), "bump_height_m": YE.ravel(),
                      "force_N": (veh.m_source * a_es + veh.W_source).ravel(),
                      "method": "edge_as_source", "acceleration_m_s2": a_es.ravel(),
                      "hub_velocity_m_s": u.ravel()}),
    ]
    return pd.concat(parts, ignore_index=True)


def cf_uncertainty(inp: Inputs, C_d: float) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    cfd, n = inp.cfd, inp.damper.n
    loo = dmp.leave_one_out(cfd.V, cfd.F, C_d, n)
    boot = dmp.bootstrap(cfd.V, cfd.F, C_d, n, cfd.bootstrap_samples, cfd.seed)
    ok = boot[boot["valid"]]
    summary = {}
    for col in ("C_f_free", "b_free", "C_f_fixed_exponent"):
        q = np.percentile(ok[col], [2.5, 50, 97.5])
        summary[col] = {"p2_5": float(q[0]), "median": float(q[1]), "p97_5": float(q[2])}
    summary["valid_samples"] = len(ok)
    summary["samples"] = len(boot)
    summary["C_d_req_free_p2_5"] = C_d / summary["C_f_free"]["p97_5"]
    summary["C_d_req_free_p97_5"] = C_d / summary["C_f_free"]["p2_5"]
    return loo, boot, summary


def material_table(inp: Inputs) -> pd.DataFrame:
    sp, rod, a = inp.spring, inp.rod, inp.assumed
    MPa = 1e-6
    return pd.DataFrame([
        {"property": "Inconel X-750 shear modulus G", "unit": "MPa", "source": sp.G * MPa,
         "slip_corrected": sp.G * MPa, "realistic_low": 79000.0, "realistic_high": 82700.0,
         "origin_of_realistic": "assumed (handbook range, not from the source)",
         "flag": "agrees"},
        {"property": "Inconel X-750 shear strength S_s", "unit": "MPa",
         "source": sp.S_s_source * MPa, "slip_corrected": sp.S_s_source / sp.slip * MPa,
         "realistic_low": a.ssy_ratio * a.inconel_tensile[0] * MPa,
         "realistic_high": a.ssy_ratio * a.inconel_tensile[1] * MPa,
         "origin_of_realistic": "assumed: S_sy/S_ut ratio times the wire tensile range",
         "flag": f"x{sp.slip:g} unit slip in the source"},
        {"property": "Inconel X-750 S_se", "unit": "MPa", "source": sp.S_se_source * MPa,
         "slip_corrected": sp.S_se_source / sp.slip * MPa,
         "realistic_low": a.sse_ratio * a.inconel_tensile[0] * MPa,
         "realistic_high": a.sse_ratio * a.inconel_tensile[1] * MPa,
         "origin_of_realistic": "assumed: S_se/S_ut ratio times the wire tensile range",
         "flag": f"x{sp.slip:g} unit slip in the source"},
        {"property": "Inconel X-750 S_sy", "unit": "MPa", "source": sp.S_sy_source * MPa,
         "slip_corrected": sp.S_sy_source / sp.slip * MPa,
         "realistic_low": a.ssy_ratio * a.inconel_tensile[0] * MPa,
         "realistic_high": a.ssy_ratio * a.inconel_tensile[1] * MPa,
         "origin_of_realistic": "assumed: S_sy/S_ut ratio times the wire tensile range",
         "flag": f"x{sp.slip:g} unit slip; S_sy > S_s is inconsistent naming"},
        {"property": "CoCr alloy Young's modulus E", "unit": "MPa", "source": rod.E * MPa,
         "slip_corrected": rod.E * MPa, "realistic_low": a.cocr_E[0] * MPa,
         "realistic_high": a.cocr_E[1] * MPa, "origin_of_realistic": "assumed",
         "flag": "above the typical range" if a.cocr_E[1] < rod.E else "in range"},
        {"property": "CoCr alloy yield strength", "unit": "MPa", "source": float("nan"),
         "slip_corrected": float("nan"), "realistic_low": a.cocr_yield[0] * MPa,
         "realistic_high": a.cocr_yield[1] * MPa, "origin_of_realistic": "assumed",
         "flag": "not given by the source; governs the rod"},
        {"property": "fork oil 20W density", "unit": "kg/m^3", "source": float("nan"),
         "slip_corrected": inp.damper.rho, "realistic_low": a.oil_density[0],
         "realistic_high": a.oil_density[1], "origin_of_realistic": "assumed",
         "flag": "Table 3.2 lost in the OCR; the value used is assumed"},
    ])


def circular_hump_summary(inp: Inputs) -> dict[str, float]:
    """IRC circular hump: radius, accelerations and the entry velocity step (spec 7.3)."""
    gra, r, v = inp.gradual, inp.vehicle.r, inp.sudden.v
    R = gra.circle_radius
    slope = loads.circular_hump_entry_slope(gra.L, R)
    return {"R_m": R, "a_design_m_s2": float(loads.circular_hump_accel(v, R, r)),
            "entry_slope": slope, "entry_velocity_step_m_s": v * slope,
            "a_advisory_circular_m_s2": float(loads.circular_hump_accel(gra.v_advisory, R, r)),
            "a_advisory_cosine_m_s2": float(loads.shm_accel_textbook(gra.h, gra.L,
                                                                     gra.v_advisory)),
            "advisory_speed_m_s": gra.v_advisory, "speed_m_s": v,
            "theta_cam_rad": (gra.L / 2) / r, "ratio_source_to_textbook_dynamic": float(
                loads.shm_accel_source(gra.h, v, inp.vehicle.r_gradual_source, gra.theta_source,
                                       gra.height_factor_source)
                / loads.shm_accel_textbook(gra.h, gra.L, v))}
