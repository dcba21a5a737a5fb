"""Comparison with the printed values (spec section 4): one out.compare per printed.yaml entry.

For a ``source_error`` row the computed value is the as-source variant (which reproduces the
printed number, error included) and the note names the error and gives the textbook value.
Otherwise the computed value is ours (textbook).
"""

from __future__ import annotations

import math

import numpy as np

from . import damper as dmp
from . import loads, springs
from .chain import Column
from .damper import ValveTable
from .inputs import Inputs

SE = "source_error"
NR = "not_reproducible"


def compare_all(out, inp: Inputs, cols: dict[str, Column], valve: ValveTable) -> None:
    A, S = cols["as_source"].v, cols["textbook"].v
    veh, sud = inp.vehicle, inp.sudden
    deg = 180 / math.pi
    out.compare("s4.01_W1", A["W1"], status=SE)
    out.compare("s4.02_W", A["W_rule"], status=SE)
    out.compare("s4.03_m", S["m"])  # source_error named in printed.yaml (g = 10)
    out.compare("s4.04_D_wheel", 1e3 * veh.wheel_diameter)
    out.compare("s4.05_u", S["u_c"],
                note=f"t at |u| = 8.45 m/s: "
                     f"{1e3 * loads.EdgeGeometry(veh.r, sud.Y, sud.v).time_of_speed(8.45):.4g} ms.")
    out.compare("s4.06_a_sudden", A["a_sudden"], status=SE)
    out.compare("s4.07_ma_sudden", A["ma_sudden"], status=SE)
    out.compare("s4.08_F_sudden", A["F_sudden"], status=SE)
    out.compare("s4.09_omega", A["omega"])
    out.compare("s4.10_alpha", A["alpha"], status=SE)
    out.compare("s4.11_a_gradual", A["a_gradual"], status=SE)
    out.compare("s4.12_ma_gradual", A["ma_gradual"], status=SE)
    out.compare("s4.13_F_gradual", A["F_v"], status=SE)
    out.compare("s4.14_phi", S["phi"] * deg)
    out.compare("s4.15_beta", S["beta"] * deg)
    out.compare("s4.16_F_strut", 1e-3 * A["F_s"], status=SE)
    out.compare("s4.17_delta", 1e3 * A["delta"])
    out.compare("s4.18_k", 1e-9 * A["k3"], status=SE)
    out.compare("s4.19_P_c", 1e-3 * A["P_c"])
    out.compare("s4.20_d_rod", 1e3 * A["d_min"], status=NR)
    rule = A["rule"]
    for j in range(5):
        pid = f"s4.{21 + j}_D{j + 1}"
        out.compare(pid, 1e3 * rule.D[j] if j < len(rule.D) else float("nan"),
                    status=None if j < len(rule.D) else NR)
    C_min = float(rule.C.min())
    out.compare("s4.26_C_min", C_min, note=f"Wahl validity: {springs.wahl_validity(C_min)}.")
    out.compare("s4.27_K_max", abs(S["K_W_formula"]), status=SE,
                note=f"K_W({S['C_static']:.4g}) = {S['K_W_formula']:.4g}.")
    out.compare("s4.28_tau_static", 1e-6 * A["tau_static"], status=SE)
    out.compare("s4.29_FoS_static", A["fos_static"], status=SE)
    out.compare("s4.30_c_range", [float("nan"), float("nan")], status=NR)
    sp = inp.spring
    out.compare("s4.31_Ks", float(springs.shear_factor(sp.c_min_source)))
    out.compare("s4.32_K", float(springs.wahl_factor(sp.c_min_source, strict=False)))
    out.compare("s4.33_tau_m", 1e-6 * A["tau_m"], status=SE)
    out.compare("s4.34_tau_a", 1e-6 * A["tau_a"], status=SE)
    out.compare("s4.35_fs", A["fos_fatigue"], status=SE)
    out.compare("s4.36_C_d", A["C_d"])
    out.compare("s4.37_load_383", 1e-3 * A["P_max"], status=NR)
    out.compare("s4.38_A_rod", 1e2 * math.pi * A["d_min"] ** 2 / 4, status=NR)  # m^2 -> dm^2
    out.compare("s4.39_a_p", A["a_p"])
    out.compare("s4.40_quad", A["a_p"] / 2)
    out.compare("s4.41_t", A["t_travel"], status=NR)
    n_printed = len(out.printed["s4.42_t31_V"]["value"])
    out.compare("s4.42_t31_V", _fit(valve.V, n_printed))
    out.compare("s4.43_t31_s", _fit(1e3 * valve.s, n_printed))
    out.compare("s4.44_t31_D", _fit(1e3 * valve.D_generator, n_printed))
    out.compare("s4.45_t33_F", _fit(valve.F, n_printed))
    out.compare("s4.45b_t33_V", _fit(valve.V, n_printed))
    out.compare("s4.46_F_cfd", dmp.cfd_force(inp.cfd.p1, inp.cfd.p2, inp.damper.r_piston))
    out.compare("s4.47_C_f", A["C_f"])
    out.compare("s4.48_C_d_req", A["C_d_req"])
    out.compare("s4.49_t_cfd", 100 * 1.5e-7, status=NR)
    nan = float("nan")
    for pid in ("claim.spring_static_safe", "claim.fatigue_safe", "claim.rod_10mm"):
        out.compare(pid, nan, status=SE)
    out.compare("claim.worst_case", 3.6 * sud.v)
    vd = valve.jet_velocity * valve.D_textbook
    nu = inp.assumed.oil_viscosity
    re_lo, re_hi = float(np.min(vd) / nu[1]), float(np.max(vd) / nu[0])
    out.compare("claim.laminar", float(re_hi > 2300.0),
                note=f"Orifice Reynolds numbers of the table: {re_lo:.2g} to {re_hi:.2g}.")


def _fit(a, n: int) -> np.ndarray:
    """The first n values (NaN-padded): with other damper.levels the rows are not_applicable."""
    out = np.full(n, np.nan)
    k = min(n, len(a))
    out[:k] = np.asarray(a)[:k]
    return out


def valve_rows(valve: ValveTable, printed: dict, C_d: float, n: float,
               nu: tuple[float, float]):
    """Table 3.1 / 3.3 row by row: printed next to the generator, mixed and textbook values."""
    import pandas as pd

    def pv(pid):
        return np.asarray(printed[pid]["value"], float) if pid in printed else None

    D_p, s_p, V_p = pv("s4.44_t31_D"), pv("s4.43_t31_s"), pv("s4.42_t31_V")
    F3, V3 = pv("s4.45_t33_F"), pv("s4.45b_t33_V")
    m = len(valve.i)
    k = min(m, len(D_p))

    def col(a):
        out = np.full(m, np.nan)
        out[:k] = a[:k]
        return out

    return pd.DataFrame({
        "i": valve.i, "force_N": valve.F, "V_rule_m_s": valve.V, "V_printed_m_s": col(V_p),
        "s_rule_mm": 1e3 * valve.s, "s_printed_mm": col(s_p),
        "D_generator_mm": 1e3 * valve.D_generator, "D_printed_mm": col(D_p),
        "D_mixed_units_mm": 1e3 * valve.D_mixed, "D_textbook_mm": 1e3 * valve.D_textbook,
        "dp_textbook_MPa": 1e-6 * valve.dp_textbook, "jet_velocity_m_s": valve.jet_velocity,
        "reynolds_min": valve.jet_velocity * valve.D_textbook / nu[1],
        "reynolds_max": valve.jet_velocity * valve.D_textbook / nu[0],
        "t33_V_printed_m_s": col(V3), "t33_F_printed_N": col(F3),
        "t33_C_d_V_n_of_printed_V_N": C_d * col(V3) ** n,
    })
