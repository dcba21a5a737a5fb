"""tuned_mass_dampers source: every printed value of the paper compared (``out.compare``).

In the order of the paper: the linear-TMD relations of Sections 2-3, the V^2
energy formulas, the Section 3 chain (250 t V^2 TMD), the Section 4 chain
(U-tube building) and the claim about the minimum reduction of Fig. 4.
"""

from __future__ import annotations

from typing import Any

from vibreport.numerics import linearization as lz
from vibreport.numerics import tmd
from vibreport.numerics.random_vibration import tmd_h2_closed_form

from .inputs import Inputs


def compare_all(out, *, inp: Inputs, s3: dict[str, Any], s4: dict[str, Any],
                claim_values: dict[str, Any]) -> None:
    """Every printed value of the source against ours."""
    linear_relations(out)
    c, w, a, s = 1.0, 1.0, 1.0, 1.0
    out.compare("s3.cycle_energy_v2", lz.cycle_energy_quadrature("v2", c, a, w))
    out.compare("s3.mean_energy_v2", lz.rayleigh_mean_energy_quadrature("v2", c, s, w))
    section3(out, inp, s3)
    section4(out, s4)
    got = {k: claim_values.get(f"min_reduction_{k}", float("nan")) for k in ("S", "G", "lin")}
    out.compare("s3.min_reduction", claim_values["min_reduction_holds"],
                note=f"simulated V^2 reduction {got['S']:.1%} (S), {got['G']:.1%} (G); "
                     f"linearised theory {got['lin']:.1%}.")


def linear_relations(out) -> None:
    """Source relations (i)-(iii), the Section 2-3 printed values of the linear TMD."""
    mu, fr = 0.02, 1 / 1.02
    small = tmd_h2_closed_form(mu, fr, 1e-4)
    big = tmd_h2_closed_form(mu, fr, 10.0)
    opt = tmd.h2_optimum(0.02)
    f_r, z_r = tmd.rule_design(0.02)
    rp = tmd.tmd_performance(0.02, f_r, z_r)
    out.compare("s2.f_opt_below_one", float(0.95 < opt.f < 1.0),
                note=f"exact H2 optimum f = {opt.f:.5f}.")
    out.compare("s2.zeta2_opt_rule", opt.zeta2)
    out.compare("s3.rule_f", opt.f)
    out.compare("s3.rule_zeta_e", rp.zeta_e)
    out.compare("s3.rule_R", rp.R)
    out.compare("s3.relation_ii", small.zeta_e / 1e-4)
    out.compare("s3.relation_iii", big.zeta_e)


def section3(out, inp: Inputs, s3: dict[str, Any]) -> None:
    """Section 3 (250 t V^2 TMD): design point, reduction, peak motions, C."""
    out.compare("s3.mu", s3["mu_from_printed_f"])
    out.compare("s3.f", 1 / (1 + inp.example_v2_250t.mu))
    out.compare("s3.R", s3["R"])
    out.compare("s3.a_hat", s3["a_hat_mg"])
    out.compare("s3.x_hat", s3["x_hat_m"])
    out.compare("s3.xr_hat", s3["xr_hat_m"], status="not_reproducible")
    out.compare("s3.sigma_r", s3["sigma_r_printed_m"])
    out.compare("s3.peak_factor", s3["peak_factor_davenport"])
    out.compare("s3.C", s3["C_printed_sigma_r"])
    out.compare("s3.aref_1000yr", inp.example_v2_250t.aref_1000yr_mg)
    out.results["s3"] = s3


def section4(out, s4: dict[str, Any]) -> None:
    """Section 4 (0.20 Hz building, U-tube): design, C, F_r, U-tube, 1000-year motions."""
    out.compare("s2.M_over_building_mass", s4["M_over_total"])
    out.compare("s4.margin", s4["margin"])
    out.compare("s4.zeta_e", s4["zeta_e"])
    out.compare("s4.response_ratio", s4["response_ratio"])
    out.compare("s4.a_hat", s4["a_hat_mg"])
    out.compare("s4.m", s4["m_water_kg"])
    out.compare("s4.f", s4["f_rule"])
    out.compare("s4.R", s4["R"])
    out.compare("s4.sigma_R", s4["sigma_R_m"])
    out.compare("s4.C", s4["C"])
    out.compare("s4.C_L", s4["C_L"])
    out.compare("s4.tmd_frequency", s4["tmd_frequency_Hz"])
    out.compare("s4.perforated_plate_C_L", s4["C_L_plate"])
    out.compare("s4.air_share", s4["air_share"])
    out.compare("s4.tuned_frequency", s4["f_utube_Hz"], status="not_reproducible")
    out.compare("s4.a_2sigma", s4["a_2sigma_m"])
    out.compare("s4.a_over_d", s4["a_over_d"], status="not_reproducible")
    out.compare("s4.sigma_R_1000yr", s4["sigma_R_1000yr_m"])
    out.compare("s4.xr_hat_1000yr", s4["xr_hat_1000yr_m"])
    out.compare("s4.rise", s4["rise_m"])
    out.compare("s4.v_max", s4["v_max_m_s"])
    out.compare("s4.p_max", s4["p_max_kPa"])
    out.compare("s4.orifice_dp", s4["orifice_dp_kPa"])
    out.compare("s4.free_space", s4["free_space_ok"],
                note=f"rise {s4['rise_m']:.3f} m, tube stroke {s4['tube_stroke_m']:.3f} m.")
    out.compare("s4.Fr_opt", s4["Fr_N"])
