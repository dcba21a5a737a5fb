"""tuned_mass_dampers linear charts: the data of Figs 2 and 3 and the H2 optimum tables.

Exact flat-spectrum H2 results of a linear TMD (closed forms of
:mod:`vibreport.numerics.random_vibration` and :mod:`vibreport.numerics.tmd`);
pure functions returning tables.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from vibreport.numerics import tmd
from vibreport.numerics.random_vibration import (
    tmd_h2_closed_form,
    zeta2_from_primary,
    zeta2_to_primary,
)

from .inputs import Fig2, Fig3

#: the spec's check grids of Figs 2 and 3 (section 5)
FIG2_CHECK = {"mu": 0.02, "zeta2": (0.01, 0.0707, 0.30), "f": (0.0, 0.5, 0.9, 0.9853, 1.0, 1.1, 1.6)}
FIG3_CHECK = {"mu": (0.01, 0.02, 0.04, 0.08), "zeta2": (0.01, 0.05, 0.1, 0.2, 0.5, 1.0)}


def fig2_chart(c2: Fig2, norm: str) -> pd.DataFrame:
    """zeta_e and R against the tuning ratio f, one curve per configured zeta2."""
    mu = c2.mu
    f = np.linspace(c2.f_min, c2.f_max, c2.n_f)
    rows = []
    for z in c2.zeta2_values:
        zp = zeta2_to_primary(z, f, norm)
        # own normalisation at f = 0: no TMD spring and no damper, the closed form is 0/0;
        # the limit is a detached mass at rest: zeta_e = 0, x_r = -x_1 (R = 1)
        with np.errstate(invalid="ignore", divide="ignore"):
            h = tmd_h2_closed_form(mu, f, zp, c2.zeta1)
        free = (f == 0) & (np.asarray(zp) == 0)
        rows.append(pd.DataFrame({"mu": mu, "zeta2": z, "zeta2_primary": zp, "f": f,
                                  "zeta_e": np.where(free, 0.0, h.zeta_e),
                                  "R": np.where(free, 1.0, h.R)}))
    return pd.concat(rows, ignore_index=True)


@dataclass(frozen=True)
class Fig3Data:
    chart: pd.DataFrame  #: zeta_e, R against zeta2 at f = 1/(1+mu)
    maxima: pd.DataFrame  #: best zeta2 per mu and the source's rule point
    den_hartog: pd.DataFrame  #: Den Hartog's harmonic optimum under random load


def fig3_data(c3: Fig3, norm: str) -> Fig3Data:
    """Performance at f = 1/(1+mu) against zeta2, its maxima and the rule points."""
    z2 = np.geomspace(c3.zeta2_min, c3.zeta2_max, c3.n_zeta2) if c3.zeta2_axis == "log" \
        else np.linspace(c3.zeta2_min, c3.zeta2_max, c3.n_zeta2)
    rows, maxima, dh = [], [], []
    for mu3 in c3.mu_values:
        fr = 1 / (1 + mu3)
        h = tmd_h2_closed_form(mu3, fr, zeta2_to_primary(z2, fr, norm))
        rows.append(pd.DataFrame({"mu": mu3, "f": fr, "zeta2": z2, "zeta_e": h.zeta_e, "R": h.R}))
        best = tmd.max_zeta_e_at_f(mu3, fr)
        f_r, z_r = tmd.rule_design(mu3)
        rule = tmd.tmd_performance(mu3, f_r, z_r)
        maxima.append({"mu": mu3, "f": fr, "zeta2": zeta2_from_primary(best.zeta2, fr, norm),
                       "zeta_e": best.zeta_e, "R": best.R, "sqrt_mu_over_4": np.sqrt(mu3) / 4,
                       "zeta2_rule": zeta2_from_primary(z_r, fr, norm), "zeta_e_rule": rule.zeta_e,
                       "R_rule": rule.R})
        d = tmd.den_hartog(mu3)
        dh.append({"mu": mu3, "zeta2": zeta2_from_primary(d.zeta2, d.f, norm), "zeta_e": d.zeta_e,
                   "R": d.R})
    return Fig3Data(pd.concat(rows, ignore_index=True), pd.DataFrame(maxima), pd.DataFrame(dh))


def check_value_tables() -> tuple[pd.DataFrame, pd.DataFrame]:
    """zeta_e and R at fixed check points of Figs 2 and 3 (primary normalisation)."""
    rows = [{"mu": FIG2_CHECK["mu"], "zeta2": z, "f": f,
             "zeta_e": tmd_h2_closed_form(FIG2_CHECK["mu"], f, z).zeta_e,
             "R": tmd_h2_closed_form(FIG2_CHECK["mu"], f, z).R}
            for z in FIG2_CHECK["zeta2"] for f in FIG2_CHECK["f"]]
    fig2 = pd.DataFrame(rows)
    rows = [{"mu": mu, "zeta2": z, "f": 1 / (1 + mu),
             "zeta_e": tmd_h2_closed_form(mu, 1 / (1 + mu), z).zeta_e,
             "R": tmd_h2_closed_form(mu, 1 / (1 + mu), z).R}
            for mu in FIG3_CHECK["mu"] for z in FIG3_CHECK["zeta2"]]
    return fig2, pd.DataFrame(rows)


def optimum_tables(mu_values, norm: str) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The exact H2 optimum against the source's rule per mu, and the designs compared."""
    rows, variants = [], []
    for mu in mu_values:
        opt = tmd.h2_optimum_numerical(mu)
        f_r, z_r = tmd.rule_design(mu)
        rule = tmd.tmd_performance(mu, f_r, z_r)
        rows.append({"mu": mu, "f_opt": opt.f, "zeta2_opt": zeta2_from_primary(opt.zeta2, opt.f, norm),
                     "zeta_e_opt": opt.zeta_e, "R_opt": opt.R, "f_rule": f_r,
                     "zeta2_rule": zeta2_from_primary(z_r, f_r, norm), "zeta_e_rule": rule.zeta_e,
                     "R_rule": rule.R})
        closed = tmd.h2_optimum(mu)
        formulas = tmd.rule_formulas(mu)
        for name, d in (("h2_numerical", opt), ("h2_closed_form_asami", closed),
                        ("rule_point", rule), ("den_hartog", tmd.den_hartog(mu))):
            variants.append({"mu": mu, "design": name, "f": d.f, "zeta2_primary": d.zeta2,
                             "zeta2_own": d.zeta2_own, "zeta_e": d.zeta_e, "R": d.R,
                             "zeta_e_over_h2_opt": d.zeta_e / closed.zeta_e})
        variants.append({"mu": mu, "design": "rule_formulas", "f": f_r, "zeta2_primary": z_r,
                         "zeta2_own": z_r / f_r, "zeta_e": formulas["zeta_e_opt"],
                         "R": formulas["R_opt"],
                         "zeta_e_over_h2_opt": formulas["zeta_e_opt"] / closed.zeta_e})
    return pd.DataFrame(rows), pd.DataFrame(variants)
