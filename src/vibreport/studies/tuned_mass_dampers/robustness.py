"""tuned_mass_dampers robustness: the Section 4 V^2 design on the headline's basis.

The headline (the simulated 10-year peak of the Fig. 6 V^2 TMD) and its
robustness are computed the same way: simulated on the figure basis with a 95 %
confidence half-width, beside the linear theory. Variants:

* the building frequency ``(1 + delta) f_O`` for each ``delta`` of
  :data:`DETUNING`, the TMD unchanged (same mass, stiffness, ``C``), the same
  reference peak without TMD (the force is calibrated on the detuned building's
  own no-TMD run);
* the U-tube as printed: its one-dimensional frequency (``s4.f_utube_Hz``)
  instead of the design tuning, on the nominal building and the nominal forces
  (common random numbers with the headline).

Every variant draws its forces from the headline's seed, so sample ``i`` of a
variant pairs with sample ``i`` of the headline and the change has a paired
interval (valid for any coupling of the pairs; narrow where they correlate).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pandas as pd

from vibreport.numerics.monte_carlo import (
    TmdSpec,
    simulate,
    synthesize_unit_forces,
    system_matrices,
)
from vibreport.numerics.random_vibration import band_variance
from vibreport.progress import progress

from .chain import Damper, linearised_response, performance, primary, zeta2_primary
from .inputs import CASES, DETUNING, Inputs, calibrations, case_grid
from .paired import paired_ratio
from .simulation import CaseRun, _point, case_forces



def _linear_design(run: CaseRun, f: float, factor: float, aref: float) -> float:
    """Linear theory of the design point: zeta2 = sqrt(mu)/2 on the nominal building (divided
    by the building-frequency ``factor`` on the actual one), exact zeta_e with zeta1."""
    sys = replace(run.sys, zeta1_in_zeta_e=True)
    ze, _ = performance(sys, f, zeta2_primary(sys, float(np.sqrt(sys.mu) / 2), f) / factor)
    return aref * sys.response_ratio(ze)


def simulate_variants(inp: Inputs, run6: CaseRun, f_utube_Hz: float) -> pd.DataFrame:
    """Headline and variants: simulated and linearised 10-year peaks of the Fig. 6 V^2 TMD.

    Empty if the Fig. 6 case has no V^2 damper. Columns: ``variant``,
    ``building_frequency_factor``, ``tmd_f`` (tuning on the actual building),
    ``a_sim_mg`` and ``a_sim_ci_mg`` (figure basis), ``a_lin_v2_mg`` (linearised
    V^2, the source's method), ``a_lin_design_mg`` (linear TMD at the design
    point), ``change`` and ``change_ci`` (against the headline; paired where the
    forces are common), ``a_max_mg``.
    """
    d = next((x for x in run6.dampers if x.kind == "v2"), None)
    if d is None:
        return pd.DataFrame()
    sim = inp.simulation
    cal = calibrations(sim)[0]
    sec = inp.building_utube
    a10 = float(sec.aref_10yr_mg)
    head = next(p for p in run6.points if p.damper == "v2" and p.calibration == cal
                and p.aref_mg == a10)
    rows = [_row("design (as tuned)", 1.0, d.f, head, run6, d, a10, 0.0, 0.0)]
    n = sim.n_samples
    for delta in progress(DETUNING, "tuned_mass_dampers robustness", total=len(DETUNING)):
        sys = replace(run6.sys, fO=run6.sys.fO * (1 + delta))
        grid = case_grid(sim, sys)
        lo, hi = (x * sys.Omega for x in sim.force_band_over_OmegaO)
        forces = synthesize_unit_forces(n, grid.n_steps, grid.dt, lo, hi,
                                        [sim.seed, CASES.index("fig6")])
        dv = Damper("v2", d.f / (1 + delta), d.p)  # same k and C on the other building
        var = CaseRun("fig6", sys, grid, [a10], [dv])
        A, b = system_matrices(primary(sys), TmdSpec("none"))
        var.I_ref = band_variance(A, b, np.eye(4)[0], 1.0, lo, hi, points=[sys.Omega])
        var.none_stats = simulate(primary(sys), TmdSpec("none"), forces, grid.dt, grid.n_warm)
        sc = np.full(n, var.scale_for(cal, a10))
        st = simulate(primary(sys), dv.tmd_spec(sys), forces, grid.dt, grid.n_warm, None, sc)
        p = _point("fig6", "v2", dv.label, dv.p, a10, cal, sys, st, slice(0, n), 1.0,
                   sim.batch_size)
        # the same seed: sample i of the variant pairs with sample i of the headline
        pr = paired_ratio(p, head)
        rows.append(_row(f"building frequency {delta:+.0%}", 1 + delta, dv.f, p, var, dv, a10,
                         pr.excess, pr.ci_paired))
    # the U-tube as printed: another TMD frequency on the nominal building and forces
    f_u = f_utube_Hz / run6.sys.fO
    du = Damper("v2", f_u, d.p)
    forces = case_forces(inp, "fig6")
    sc = np.full(n, run6.scale_for(cal, a10))
    st = simulate(primary(run6.sys), du.tmd_spec(run6.sys), forces, run6.grid.dt,
                  run6.grid.n_warm, None, sc)
    p = _point("fig6", "v2", du.label, du.p, a10, cal, run6.sys, st, slice(0, n), 1.0,
               sim.batch_size)
    pr = paired_ratio(p, head)
    rows.append(_row("U-tube as printed", 1.0, f_u, p, run6, du, a10, pr.excess, pr.ci_paired))
    df = pd.DataFrame(rows)
    df["a_max_mg"] = float(sec.a_max_mg)
    return df


def _row(variant, factor, f, p, run, d, aref, change, change_ci) -> dict:
    lin = linearised_response(run.sys, d, aref)
    return {"variant": variant, "building_frequency_factor": factor, "tmd_f": f,
            "method": p.calibration, "a_sim_mg": p.a_peak_mg, "a_sim_ci_mg": p.a_peak_ci_mg,
            "a_lin_v2_mg": lin.a_hat_mg, "a_lin_design_mg": _linear_design(run, f, factor, aref),
            "change": change, "change_ci": change_ci, "n_samples": p.n_samples}


def verdict(a: float, ci: float, limit: float) -> str:
    """``meets`` / ``misses`` the limit if the 95 % interval lies below / above it."""
    if a + ci <= limit:
        return "meets"
    if a - ci > limit:
        return "misses"
    return "cannot be decided at this sample size"
