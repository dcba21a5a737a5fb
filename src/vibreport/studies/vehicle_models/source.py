"""The comparison with the numbers the source prints (``out.compare``), per printed.yaml."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from . import body, rig

if TYPE_CHECKING:
    from .pipeline import Computed

NAN = float("nan")


def compare_all(c: Computed, out) -> None:
    inp = c.inp
    s = inp.road.sine
    src = inp.m1.cases["source"]
    rate = body.rate_constant(s.wavelength)
    # Q1
    out.compare("q1.road_amplitude", s.amplitude)
    out.compare("q1.rate_constant", rate)
    out.compare("q1.omega_b_0", rate * 0.0)
    out.compare("q1.omega_b_50", rate * s.speed_limit_km_h)
    out.compare("q1.speed_limit", s.speed_limit_km_h)
    out.compare("q1.mass", src.m, status="source_error")
    out.compare("q1.k_c", [src.k, src.c])
    out.compare("q1.damp", [c.m1["source"].wn, c.m1["source"].zeta])
    out.compare("q1.damped_free_formula", NAN, status="source_error")
    out.compare("q1.fourth_power_law", NAN, status="not_reproducible",
                note="not checked: a statement of the source that this study does not compute")
    # Q2
    out.compare("q2.eigen_value", c.m2b_cf.source_det,
                note=f"Our det(K - w^2 M) at the natural frequencies, relative to k1 k2: "
                     f"{_det_note(c)}.")
    out.compare("q2.eigenvector", NAN, status="source_error")
    out.compare("q2.mode_count", NAN, status="source_error")
    out.compare("q2.forced_inputs", [inp.m2c.k, inp.m2c.m, inp.m2c.omega])
    out.compare("q2.x", c.m2c.x, status="source_error")
    out.compare("q2.f_T", c.m2c.f_T)
    out.compare("q2.sweep", [inp.m2b.sweep_values[0], inp.m2b.sweep_values[-1]])
    # Q3
    m3 = inp.m3
    k2 = list(m3.k2_cases) + [np.nan] * max(0, 3 - len(m3.k2_cases))
    table = [m3.k1 / 1e3, m3.m1, *(x / 1e3 for x in k2[:3]), m3.c1 / 1e3, m3.m3, m3.k3 / 1e3]
    out.compare("q3.table", table)
    out.compare("q3.eigen_value", NAN, status="not_reproducible",
                note=f"With the inputs used: -k1^2 = {-(m3.k1**2):.5g}, -k3^2 = "
                     f"{-(m3.k3**2):.5g}.")
    out.compare("q3.typo_m1", NAN, status="source_error")
    # Q4
    p = inp.m4
    out.compare("q4.plant_coefficients", [p.c / p.m, p.k / p.m])
    out.compare("q4.gains", [p.kp, p.ki, p.kd])
    out.compare("q4.time_grid", [p.dt, p.t_end])
    out.compare("q4.max_force", float(np.real(rig.plant(p, rig.PlantForm.SOURCE_MASS_NORMALISED)
                                              .dcgain())), status="source_error")
    rules = rig.zn_ultimate_rules(1.0, 1.0)
    out.compare("q4.zn_rules", [rules.Kp[0], rules.Kp[1], 1.0 / rules.Ti_s[1], rules.Kp[2],
                                rules.Ti_s[2], 1.0 / rules.Td_s[2]])
    rc = c.m4_reaction
    zn = next(r for r in c.m4_rows if r.role == "zn_reaction")
    out.compare("q4.zn_used", NAN, status="source_error",
                note=f"With the inputs used: s^2 + {p.c / p.m:.4g} s + ({p.k / p.m:.4g} + K) is "
                     f"Hurwitz for every K > {-p.k / p.m:.4g}. The reaction-curve method "
                     f"(L = {rc.L:.4g} s, T = {rc.T:.4g} s) gives kp = {zn.kp:.4g}, ki = "
                     f"{zn.ki:.4g}, kd = {zn.kd:.3g} ({zn.info['Overshoot']:.3g} % overshoot), "
                     "not the source's gains.")
    # Q5
    m5 = inp.m5
    out.compare("q5.inputs", [m5.m1, m5.m2, m5.k1, m5.k2, m5.c1, m5.c2, m5.J0])
    corr = _corrected_default(c)
    out.compare("q5.c_damp", corr.zeta, status="source_error",
                note=f"Computed value = the correct zeta for d = {corr.d:g} m; the code's "
                     f"formula gives {c.m5_coded.zeta:.6g} (m5_cases.csv).")
    out.compare("q5.Wn", corr.wn, status="source_error",
                note=f"Computed value = the corrected w_n for d = {corr.d:g} m; the code's "
                     f"formula gives {c.m5_coded.wn:.6g} rad/s (m5_cases.csv).")
    out.compare("q5.pendulum", NAN, status="not_reproducible",
                note="not checked: a statement of the source that this study does not compute")


def _det_note(c: Computed) -> str:
    from . import chains

    return ", ".join(f"{chains.det_relative(c.m2b, w):.1e}" for w in c.m2b_modes.omega)


def _corrected_default(c: Computed):
    for x in c.m5_cases:
        if abs(x.d - c.inp.m5.d) < 1e-12:
            return x
    from . import roller

    return roller.corrected(c.inp.m5, c.inp.m5.d)
