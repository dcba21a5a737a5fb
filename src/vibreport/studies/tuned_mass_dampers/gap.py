"""tuned_mass_dampers claim (iii): why the linearised peaks lie below the simulated ones.

On the sample-max basis ``a_ref`` is the expected 30-minute peak of the bare
building and a simulated peak is the expected peak with the TMD. The linearised
theory predicts ``a_hat = a_ref sqrt(zeta1/(zeta1 + zeta_e))``, i.e. it scales
the rms and keeps the peak factor. The ratio ``a_lin/a_sim`` is therefore the
product of four factors, each computed here (the residual closes the identity):

* ``zeta1 = 0`` in ``zeta_e`` (the source's approximation) against the exact ``zeta_e``;
* the exact linearised rms ratio against the simulated rms ratio ``sigma_1/sigma_1,ref``;
* the peak factors: bare building against the response with the TMD;
* the residual: mean of per-sample peaks against the product of the means.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pandas as pd

from .chain import linearised_response
from .simulation import CaseRun


def decomposition(run: CaseRun, aref: float, lin: dict) -> pd.DataFrame:
    """One row per TMD of the case at ``aref`` (sample-max basis); empty if it was not run."""
    pts = {p.damper: p for p in run.points
           if p.calibration == "sample_max" and np.isclose(p.aref_mg, aref)}
    bare = pts.get("none")
    rows = []
    if bare is None:
        return pd.DataFrame(rows)
    exact_sys = replace(run.sys, zeta1_in_zeta_e=True)
    for d in run.dampers:
        p = pts.get(d.kind)
        li = lin.get((run.case, d.kind, aref))
        if p is None or li is None or p.a_peak_mg <= 0:
            continue
        a_x = linearised_response(exact_sys, d, aref).a_hat_mg
        sig_ratio = p.sigma_1_m / bare.sigma_1_m
        pf = p.peak_factor_x1 / bare.peak_factor_x1
        gap = li.a_hat_mg / p.a_peak_mg - 1
        f_z = li.a_hat_mg / a_x - 1
        f_rms = (a_x / aref) / sig_ratio - 1
        f_pf = 1 / pf - 1
        resid = (1 + gap) / ((1 + f_z) * (1 + f_rms) * (1 + f_pf)) - 1
        rows.append({"case": run.case, "damper": d.kind, "aref_mg": aref,
                     "a_lin_mg": li.a_hat_mg, "a_lin_exact_zeta1_mg": a_x,
                     "a_sim_mg": p.a_peak_mg, "a_sim_ci_mg": p.a_peak_ci_mg,
                     "gap": gap, "gap_ci": (1 + gap) * p.a_peak_ci_mg / p.a_peak_mg,
                     "from_zeta1_0": f_z, "from_rms": f_rms, "from_peak_factor": f_pf,
                     "residual": resid, "peak_factor_bare": bare.peak_factor_x1,
                     "peak_factor_tmd": p.peak_factor_x1, "sigma_ratio_sim": sig_ratio,
                     "sigma_ratio_lin_exact": a_x / aref})
    return pd.DataFrame(rows)
