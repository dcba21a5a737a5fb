"""Study tuned_mass_dampers: linear, V^2 and friction TMDs under random wind load (source 002).

Vickery, Galsworthy & Gerges (2001) design linear TMDs from exact flat-spectrum
H2 norms (Figs 2, 3), linearise V^2 and friction dampers by matching the mean
energy per cycle over Rayleigh amplitudes, design a 250 t V^2 TMD (Section 3,
Fig. 4) and a U-tube damper (Section 4, Fig. 6), and check them by time-domain
simulation. This module recomputes all of it; the Monte Carlo runs in
:mod:`vibreport.numerics.monte_carlo` (numba kernel).
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy import integrate, optimize, stats

from vibreport.config import ConfigError
from vibreport.numerics import linearization as lz
from vibreport.numerics import tmd
from vibreport.numerics.monte_carlo import TmdSpec, system_matrices
from vibreport.numerics.random_vibration import (
    band_variance,
    h2_integral,
    tmd_h2_closed_form,
    tmd_h2_lyapunov,
    tmd_h2_quadrature,
    tmd_state_space,
    zeta2_from_primary,
    zeta2_to_primary,
)
from vibreport.studies import _tmd_chain as ch
from vibreport.studies import _tmd_figures as figs
from vibreport.studies import _tmd_mc as mc
from vibreport.study import StudyInfo, StudyOutput

STUDY = StudyInfo(
    id="tuned_mass_dampers",
    title="Simple non-linear tuned mass dampers under random wind load",
    source="002_53df8ce38f919367.txt",
    source_title=("B. J. Vickery, J. K. Galsworthy, R. Gerges, The Behaviour of Simple "
                  "Non-Linear Tuned Mass Dampers, CTBUH 6th World Congress, Melbourne, 2001, "
                  "pp. 691-700"),
    summary=("Linear, V² and friction TMDs on a wind-excited building: exact H2 design charts, "
             "Rayleigh-energy linearisation and a compiled Monte Carlo of 30-minute records."),
)
P = STUDY.id  # key-path prefix of error messages
#: statistical Monte Carlo checks sharing the 5 % family-wise error (4 linear + 3 V^2)
N_MC_CHECKS = 7


# =========================================================================== validate


def _need(cond: bool, key: str, value, allowed: str) -> None:
    if not cond:
        raise ConfigError(f"{P}.{key}", value, allowed)


def validate(cfg: dict) -> None:
    """Checks the schema cannot express (ranges repeated for direct callers).

    Raises :class:`ConfigError` naming the key path for: ``mu <= 0``, negative
    damping, empty ranges, a force band above the Nyquist frequency, a damper
    without its parameter, a friction force that locks the TMD (no slip) at every
    level, ``n_samples < 2`` and a Monte Carlo whose estimated cost exceeds
    ``simulation.max_sample_steps`` (with the estimate).
    """
    lc = cfg["linear_charts"]
    _need(lc["fig2"]["mu"] > 0, "linear_charts.fig2.mu", lc["fig2"]["mu"], "must be > 0")
    _need(lc["fig2"]["zeta1"] >= 0, "linear_charts.fig2.zeta1", lc["fig2"]["zeta1"],
          "must be >= 0")
    for i, z in enumerate(lc["fig2"]["zeta2_values"]):
        _need(z > 0, f"linear_charts.fig2.zeta2_values[{i}]", z, "must be > 0")
    _need(lc["fig2"]["f_max"] > lc["fig2"]["f_min"], "linear_charts.fig2.f_max",
          lc["fig2"]["f_max"], "must be > f_min")
    for i, mu in enumerate(lc["fig3"]["mu_values"]):
        _need(mu > 0, f"linear_charts.fig3.mu_values[{i}]", mu, "must be > 0")
    _need(lc["fig3"]["zeta2_max"] > lc["fig3"]["zeta2_min"] > 0, "linear_charts.fig3.zeta2_max",
          lc["fig3"]["zeta2_max"], "must be > zeta2_min > 0")
    for i, mu in enumerate(lc["optimum_mu_values"]):
        _need(mu > 0, f"linear_charts.optimum_mu_values[{i}]", mu, "must be > 0")
    for name in ("example_v2_250t", "building_utube"):
        sec = cfg[name]
        _need(sec["mu"] > 0, f"{name}.mu", sec["mu"], "must be > 0 (mass ratio m/M)")
        _need(sec["zeta1"] > 0, f"{name}.zeta1", sec["zeta1"],
              "must be > 0 (the reduction sqrt(zeta1/(zeta1 + zeta_e)) needs primary damping)")
        _need(sec["m_kg"] > 0, f"{name}.m_kg", sec["m_kg"], "must be > 0")
    _need(cfg["example_v2_250t"]["zeta2_design"] > 0, "example_v2_250t.zeta2_design",
          cfg["example_v2_250t"]["zeta2_design"], "must be > 0")
    _validate_simulation(cfg)


def _validate_simulation(cfg: dict) -> None:
    sim = cfg["simulation"]
    _need(sim["n_samples"] >= 2, "simulation.n_samples", sim["n_samples"],
          "must be >= 2 (a confidence interval needs two samples)")
    _need(sim["batch_size"] <= sim["n_samples"], "simulation.batch_size", sim["batch_size"],
          f"must be <= n_samples = {sim['n_samples']}")
    _need(sim["record_s"] > 0, "simulation.record_s", sim["record_s"], "must be > 0")
    lo, hi = sim["force_band_over_OmegaO"]
    _need(0 <= lo < hi, "simulation.force_band_over_OmegaO", [lo, hi], "must be 0 <= lo < hi")
    _need(hi < sim["dt_per_period"] / 2, "simulation.force_band_over_OmegaO", [lo, hi],
          f"hi must be below the Nyquist limit dt_per_period/2 = {sim['dt_per_period'] / 2:g}")
    need_param = {"linear": "zeta2", "V2": "C", "friction": "Fr"}
    for case in mc.CASES:
        c = sim["cases"][case]
        sys = ch.system_from_cfg(cfg, c["system"])
        levels = cfg[c["system"]]["aref_levels_mg"]
        for i, d in enumerate(c["dampers"]):
            key = f"simulation.cases.{case}.dampers[{i}]"
            par = need_param[d["type"]]
            _need(par in d, key, d, f"a {d['type']} damper needs the key {par}")
            _need(d[par] > 0, f"{key}.{par}", d[par], "must be > 0")
            if d["type"] == "friction":
                lock = ch.friction_lock_mg(sys, d["f"], d[par])
                _need(lock < max(levels), f"{key}.Fr", d[par],
                      f"no slip: this friction force locks the TMD at every level up to "
                      f"{max(levels):g} milli-g (slip needs a_ref > {lock:.3g} milli-g); "
                      f"use F_r < {d[par] * max(levels) / lock:.4g} N")
    scan = sim["optimisation_scans"]["fig6_Fr"]
    sys6 = ch.system_from_cfg(cfg, sim["cases"]["fig6"]["system"])
    f6 = 1 / (1 + sys6.mu)
    for i, v in enumerate(scan["values"]):
        lock = ch.friction_lock_mg(sys6, f6, v)
        _need(lock < scan["aref_mg"], f"simulation.optimisation_scans.fig6_Fr.values[{i}]", v,
              f"no slip: locks the TMD at a_ref = {scan['aref_mg']:g} milli-g "
              f"(slip needs a_ref > {lock:.3g} milli-g)")
    cost = mc.estimate_cost(cfg)
    total = sum(cost.values())
    budget = float(sim["max_sample_steps"])
    if total > budget:
        per_sample = total / sim["n_samples"]
        largest = int(budget // per_sample)
        fix = (f"use n_samples <= {largest} or raise the budget" if largest >= 2 else
               f"raise the budget (n_samples = 2 needs {2 * per_sample:.3g})")
        raise ConfigError(
            f"{P}.simulation.n_samples", sim["n_samples"],
            f"the Monte Carlo would cost an estimated {total:.3g} sample-steps, above the budget "
            f"simulation.max_sample_steps = {budget:.3g}; {fix}")


# =========================================================================== run


def run(cfg: dict, out: StudyOutput) -> None:
    """Linear charts, linearisation, Section 3 and 4 chains, Monte Carlo, claims, checks."""
    norm = cfg["constants"]["zeta2_normalisation"]
    _linear_charts(cfg, out, norm)
    _linear_checks(out)
    _linearisation(out)
    s3 = _section3(cfg, out)
    lin = _linearised_curves(cfg, out)
    s4 = _section4(cfg, out, lin)
    _monte_carlo(cfg, out, lin, s3, s4)


# --------------------------------------------------------------------------- Figs 2, 3


def _linear_charts(cfg: dict, out: StudyOutput, norm: str) -> None:
    c2, c3 = cfg["linear_charts"]["fig2"], cfg["linear_charts"]["fig3"]
    mu = c2["mu"]
    f = np.linspace(c2["f_min"], c2["f_max"], c2["n_f"])
    rows = []
    for z in c2["zeta2_values"]:
        zp = zeta2_to_primary(z, f, norm)
        # own normalisation at f = 0: no TMD spring and no damper; R is 0/0 there (NaN)
        with np.errstate(invalid="ignore", divide="ignore"):
            h = tmd_h2_closed_form(mu, f, zp, c2["zeta1"])
        rows.append(pd.DataFrame({"mu": mu, "zeta2": z, "zeta2_primary": zp, "f": f,
                                  "zeta_e": h.zeta_e, "R": h.R}))
    chart2 = pd.concat(rows, ignore_index=True)
    out.table("fig2_chart", chart2, caption=(
        f"Fig. 2 data: added damping zeta_e and rms ratio R = sigma_r/sigma_1 of a linear TMD "
        f"against f, mu = {mu:g}, zeta1 = {c2['zeta1']:g} (zeta2 {norm}-normalised)."), show=False)
    opt2 = tmd.h2_optimum(mu)
    out.figure("fig2", figs.fig2(chart2, mu, opt2.f, norm), caption=(
        "Fig. 2 regenerated: zeta_e (upper) and R (lower) against the tuning ratio. Every zeta_e "
        "curve peaks at the same H2-optimal f (dashed), a property of the primary normalisation; "
        "diamonds: the source's rule values at f = 1/(1+mu)."), data=["fig2_chart"])

    z2 = np.geomspace(c3["zeta2_min"], c3["zeta2_max"], c3["n_zeta2"]) if c3["zeta2_axis"] == "log" \
        else np.linspace(c3["zeta2_min"], c3["zeta2_max"], c3["n_zeta2"])
    rows, maxima, dh = [], [], []
    for mu3 in c3["mu_values"]:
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
    chart3, maxima, dh = pd.concat(rows, ignore_index=True), pd.DataFrame(maxima), pd.DataFrame(dh)
    out.table("fig3_chart", chart3, caption=(
        f"Fig. 3 data: zeta_e and R against zeta2 ({norm} normalisation) at f = 1/(1+mu)."),
        show=False)
    out.table("fig3_maxima", maxima, caption=(
        "Fig. 3 maxima: at f = 1/(1+mu) the best zeta2 gives zeta_e = sqrt(mu)/4 exactly; the "
        "source's rule point zeta2 = sqrt(mu)/2 and its exact zeta_e, R."))
    out.figure("fig3", figs.fig3(chart3, maxima, dh, c3["zeta2_axis"] == "log", norm), caption=(
        "Fig. 3 regenerated: performance at f = 1/(1+mu). Circles: maxima (zeta_e = sqrt(mu)/4); "
        "diamonds: the source's rule point; crosses: Den Hartog's harmonic optimum evaluated "
        "under random load (extension)."), data=["fig3_chart", "fig3_maxima"])
    _check_value_tables(out)
    _optimum_table(cfg, out, norm)


#: the spec's check grids of Figs 2 and 3 (section 5)
FIG2_CHECK = {"mu": 0.02, "zeta2": (0.01, 0.0707, 0.30), "f": (0.0, 0.5, 0.9, 0.9853, 1.0, 1.1, 1.6)}
FIG3_CHECK = {"mu": (0.01, 0.02, 0.04, 0.08), "zeta2": (0.01, 0.05, 0.1, 0.2, 0.5, 1.0)}


def _check_value_tables(out: StudyOutput) -> None:
    """zeta_e and R at the spec's check points of Figs 2 and 3 (primary normalisation)."""
    rows = [{"mu": FIG2_CHECK["mu"], "zeta2": z, "f": f,
             "zeta_e": tmd_h2_closed_form(FIG2_CHECK["mu"], f, z).zeta_e,
             "R": tmd_h2_closed_form(FIG2_CHECK["mu"], f, z).R}
            for z in FIG2_CHECK["zeta2"] for f in FIG2_CHECK["f"]]
    out.table("fig2_check_values", pd.DataFrame(rows), caption=(
        "Fig. 2 check values (mu = 0.02, zeta1 = 0, primary normalisation) at the spec's grid."),
        show=False)
    rows = [{"mu": mu, "zeta2": z, "f": 1 / (1 + mu),
             "zeta_e": tmd_h2_closed_form(mu, 1 / (1 + mu), z).zeta_e,
             "R": tmd_h2_closed_form(mu, 1 / (1 + mu), z).R}
            for mu in FIG3_CHECK["mu"] for z in FIG3_CHECK["zeta2"]]
    out.table("fig3_check_values", pd.DataFrame(rows), caption=(
        "Fig. 3 check values at f = 1/(1+mu) (primary normalisation) at the spec's grid."),
        show=False)


def _optimum_table(cfg: dict, out: StudyOutput, norm: str) -> None:
    rows, variants = [], []
    for mu in cfg["linear_charts"]["optimum_mu_values"]:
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
    out.table("linear_optimum", pd.DataFrame(rows), caption=(
        f"Exact H2 optimum (numerical maximisation of zeta_e, zeta1 = 0) against the source's "
        f"rule f = 1/(1+mu), zeta2 = sqrt(mu)/2 (zeta2 columns {norm}-normalised; zeta_e_rule, "
        f"R_rule are the exact values at the rule point)."))
    out.table("linear_optimum_variants", pd.DataFrame(variants), caption=(
        "Designs compared: numerical H2 optimum, Warburton/Asami closed form, the source's rule "
        "point and rule formulas, Den Hartog's harmonic optimum (under random load)."), show=False)


def _linear_checks(out: StudyOutput) -> None:
    """Spec section 6, checks 1-5 and 12, and the source's relations (i)-(iii)."""
    cf, qd, ly = (fn(0.02, 0.9, 0.03) for fn in
                  (tmd_h2_closed_form, tmd_h2_quadrature, tmd_h2_lyapunov))
    out.check("closed_form_zeta_e", "zeta_e closed form, mu=0.02 f=0.9 zeta2=0.03 (spec 6.1)",
              0.011981204, cf.zeta_e, 1e-9)
    out.check("closed_form_R", "R closed form, mu=0.02 f=0.9 zeta2=0.03 (spec 6.1)", 4.468632,
              cf.R, 1e-6)
    out.check("quadrature_zeta_e", "zeta_e: numerical quadrature against closed form",
              cf.zeta_e, qd.zeta_e, 1e-10, rel=True)
    out.check("quadrature_R", "R: numerical quadrature against closed form", cf.R, qd.R, 1e-10,
              rel=True)
    out.check("lyapunov_zeta_e", "zeta_e: Lyapunov H2 norm against closed form", cf.zeta_e,
              ly.zeta_e, 1e-10, rel=True)
    for mu in (0.01, 0.02):
        num, cl = tmd.h2_optimum_numerical(mu), tmd.h2_optimum(mu)
        for q in ("f", "zeta2", "zeta_e", "R"):
            out.check(f"h2_opt_{q}_mu{mu:g}", f"H2 optimum {q}: Nelder-Mead against "
                      f"Warburton/Asami closed form, mu = {mu:g}", getattr(cl, q), getattr(num, q),
                      1e-6, rel=True)
    spec = {0.02: (0.985282, 0.069154, 0.035442, 5.0622), 0.01: (0.992571, 0.049444, 0.025031,
                                                                  7.1151)}
    for mu, vals in spec.items():
        cl = tmd.h2_optimum(mu)
        for q, v in zip(("f", "zeta2", "zeta_e", "R"), vals, strict=True):
            out.check(f"h2_opt_{q}_spec_mu{mu:g}", f"H2 optimum {q}, spec 6.2 value, mu = {mu:g}",
                      v, getattr(cl, q), 5e-6 if q != "R" else 5e-5)
    for mu in (0.01, 0.02, 0.04, 0.08):
        fr = 1 / (1 + mu)
        res = optimize.minimize_scalar(lambda z, mu=mu, fr=fr: -tmd_h2_closed_form(mu, fr, z).zeta_e,
                                       bounds=(1e-4, 1.0), method="bounded",
                                       options={"xatol": 1e-12})
        out.check(f"sqrt_mu_over_4_mu{mu:g}", f"max zeta_e at f = 1/(1+mu) = sqrt(mu)/4 "
                  f"(numerical maximisation), mu = {mu:g}", np.sqrt(mu) / 4, -res.fun, 1e-9,
                  rel=True)
        out.check(f"sqrt_mu_over_4_at_mu{mu:g}", f"argmax zeta2 = sqrt(mu)/(2(1+mu)), mu = {mu:g}",
                  np.sqrt(mu) / (2 * (1 + mu)), res.x, 1e-5, rel=True)
    for mu, ze, R in ((0.01, 0.0249988, 7.07089), (0.02, 0.0353484, 4.99951)):
        f_r, z_r = tmd.rule_design(mu)
        p = tmd.tmd_performance(mu, f_r, z_r)
        out.check(f"rule_point_zeta_e_mu{mu:g}", f"zeta_e at the rule point, mu = {mu:g} (spec 6.3)",
                  ze, p.zeta_e, 1e-7)
        out.check(f"rule_point_R_mu{mu:g}", f"R at the rule point, mu = {mu:g} (spec 6.3)", R, p.R,
                  1e-5)
    h = tmd_h2_closed_form(0.02, 0.9, 0.05, 0.01)
    out.check("power_balance", "zeta_e = mu zeta2 R^2 with zeta1 = 0.01 (spec 6.4)", 0.0183840,
              0.02 * 0.05 * h.R**2, 1e-7)
    out.check("power_balance_zeta_e", "zeta_e closed form with zeta1 = 0.01 (spec 6.4)",
              0.0183840, h.zeta_e, 1e-7)
    A, B = tmd_state_space(0.02, 0.9, 0.03)
    out.check("velocity_identity", "Int g^2 |Hr|^2 dg = pi/(4 mu zeta2) (Lyapunov, spec 6.4)",
              np.pi / (4 * 0.02 * 0.03), h2_integral(A, B, np.eye(4)[3]), 1e-9, rel=True)
    mu, fr = 0.02, 1 / 1.02
    small = tmd_h2_closed_form(mu, fr, 1e-4)
    big = tmd_h2_closed_form(mu, fr, 10.0)
    out.check("limit_small_zeta2", "zeta2 = 1e-4: zeta_e/zeta2 -> 1 + mu (spec 6.5)", 1.02,
              small.zeta_e / 1e-4, 1e-4, rel=True)
    out.check("limit_small_zeta2_R", "zeta2 = 1e-4: R -> sqrt((1+mu)/mu) (spec 6.5)",
              np.sqrt(1.02 / 0.02), small.R, 1e-3, rel=True)
    out.check("limit_large_zeta2", "zeta2 = 10: zeta_e -> mu/(4(1+mu) zeta2) (spec 6.5)",
              mu / (4 * 1.02 * 10), big.zeta_e, 1e-3, rel=True)
    out.check("limit_large_zeta2_R", "zeta2 = 10: R -> 1/(2 sqrt(1+mu) zeta2) (spec 6.5)",
              1 / (2 * np.sqrt(1.02) * 10), big.R, 1e-3, rel=True)
    for mu, ze in ((0.01, 0.02274), (0.02, 0.03304)):
        f = 0.99 if mu == 0.01 else 0.98
        z = 0.05 if mu == 0.01 else 0.0707
        cfz = tmd_h2_closed_form(mu, f, z, 0.01).zeta_e
        out.check(f"zeta1_effect_mu{mu:g}", f"exact zeta_e with zeta1 = 0.01, mu = {mu:g} (spec 6.12)",
                  ze, cfz, 5e-6)
        out.check(f"zeta1_lyapunov_mu{mu:g}", f"exact zeta_e with zeta1: Lyapunov against closed "
                  f"form, mu = {mu:g}", cfz, tmd_h2_lyapunov(mu, f, z, 0.01).zeta_e, 1e-9, rel=True)
    # source relations (i)-(iii), Section 2-3 printed values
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
    out.results.update({"h2_opt_mu002": opt.__dict__, "rule_point_mu002": rp.__dict__,
                        "den_hartog_mu001": tmd.den_hartog(0.01).__dict__})


# --------------------------------------------------------------------------- linearisation


def _linearisation(out: StudyOutput) -> None:
    """Energy formulas, Rayleigh moments, linear limits and Gaussian SL (spec 6.6, 6.11)."""
    c, w, a, s = 1.0, 1.0, 1.0, 1.0
    for kind in lz.KINDS:
        out.check(f"cycle_energy_{kind}", f"E(a) of a {kind} damper: closed form against "
                  "quadrature over a cycle", float(lz.cycle_energy(kind, 1.7, 0.3, 1.3)),
                  lz.cycle_energy_quadrature(kind, 1.7, 0.3, 1.3), 1e-9, rel=True)
        out.check(f"mean_energy_{kind}", f"E_bar of a {kind} damper: closed form against "
                  "Rayleigh quadrature", float(lz.rayleigh_mean_energy(kind, 1.7, 0.3, 1.3)),
                  lz.rayleigh_mean_energy_quadrature(kind, 1.7, 0.3, 1.3), 1e-10, rel=True)
    for n, ref in ((1, np.sqrt(np.pi / 2)), (2, 2.0), (3, 3 * np.sqrt(np.pi / 2))):
        val = integrate.quad(lambda x, n=n: x**n * x * np.exp(-x * x / 2), 0, np.inf,
                             epsabs=0, epsrel=1e-13)[0]
        out.check(f"rayleigh_moment_{n}", f"E[a^{n}] of a unit Rayleigh amplitude", ref, val, 1e-12,
                  rel=True)
    out.check("linear_limit_energy", "energy method on a linear dashpot returns c_eq = c",
              2.5, float(lz.c_eq_rayleigh("linear", 2.5, 0.2, 1.1)), 1e-14, rel=True)
    out.check("linear_limit_harmonic", "harmonic energy method on a linear dashpot: c_eq = c",
              2.5, float(lz.c_eq_harmonic("linear", 2.5, 0.2, 1.1)), 1e-14, rel=True)
    out.check("harmonic_v2_oracle", "harmonic V^2: c_eq = 8 c w a/(3 pi) (oracle 4.5)",
              8 * 2.5 * 1.1 * 0.2 / (3 * np.pi), float(lz.c_eq_harmonic("v2", 2.5, 0.2, 1.1)),
              1e-14, rel=True)
    out.check("harmonic_friction_oracle", "harmonic friction: c_eq = 4 F/(pi w a) (oracle 4.5)",
              4 * 2.5 / (np.pi * 1.1 * 0.2), float(lz.c_eq_harmonic("friction", 2.5, 0.2, 1.1)),
              1e-14, rel=True)
    sv = 1.1 * 0.2
    for kind in ("v2", "friction"):
        # Gaussian SL by quadrature: E[v f(v)]/sigma_v^2 (= E[f'(v)], Stein's lemma)
        gq = integrate.quad(lambda v, kind=kind: v * float(lz.damper_force(kind, 2.5, v))
                            * np.exp(-v * v / (2 * sv * sv)) / np.sqrt(2 * np.pi * sv * sv),
                            -np.inf, np.inf, points=None, epsabs=0, epsrel=1e-12)[0] / sv**2
        out.check(f"gaussian_sl_{kind}", f"Gaussian statistical linearisation of {kind}: closed "
                  "form against quadrature", float(lz.c_eq_gaussian(kind, 2.5, sv)), gq, 1e-9,
                  rel=True)
        out.check(f"gaussian_equals_rayleigh_{kind}", f"{kind}: Gaussian SL equals the Rayleigh "
                  "energy result at sigma_v = w sigma", float(lz.c_eq_rayleigh(kind, 2.5, 0.2, 1.1)),
                  float(lz.c_eq_gaussian(kind, 2.5, sv)), 1e-14, rel=True)
    out.compare("s3.cycle_energy_v2", lz.cycle_energy_quadrature("v2", c, a, w))
    out.compare("s3.mean_energy_v2", lz.rayleigh_mean_energy_quadrature("v2", c, s, w))


# --------------------------------------------------------------------------- Section 3


def _kv_table(d: dict, units: dict) -> pd.DataFrame:
    return pd.DataFrame({"quantity": list(d), "value": [float(v) for v in d.values()],
                         "unit": [units.get(k, "-") for k in d]})


def _section3(cfg: dict, out: StudyOutput) -> dict:
    s3 = ch.section3_chain(cfg)
    units = {k: ("m" if k.endswith("_m") else "milli-g" if k.endswith("_mg") else
                 "kg" if k.endswith("_kg") else "rad/s" if k.endswith("_rad_s") else "-")
             for k in s3}
    units.update({"C_chain": "N/(m/s)^2", "C_printed_sigma_r": "N/(m/s)^2"})
    out.table("section3_chain", _kv_table(s3, units), caption=(
        "Section 3 chain (250 t V^2 TMD, 0.16 Hz): design point, reduction, peak motions and "
        "the V^2 coefficient C from the recomputed and from the printed sigma_r."))
    out.compare("s3.mu", s3["mu_from_printed_f"])
    out.compare("s3.f", 1 / (1 + cfg["example_v2_250t"]["mu"]))
    out.compare("s3.R", s3["R"])
    out.compare("s3.a_hat", s3["a_hat_mg"])
    out.compare("s3.x_hat", s3["x_hat_m"])
    out.compare("s3.xr_hat", s3["xr_hat_m"], status="not_reproducible")
    out.compare("s3.sigma_r", s3["sigma_r_printed_m"])
    out.compare("s3.peak_factor", s3["peak_factor_davenport"])
    out.compare("s3.C", s3["C_printed_sigma_r"])
    out.compare("s3.aref_1000yr", cfg["example_v2_250t"]["aref_1000yr_mg"])
    out.results["s3"] = s3
    return s3


# --------------------------------------------------------------------------- linearised


def _linearised_curves(cfg: dict, out: StudyOutput) -> dict:
    """Linearised (source method) responses of every simulated damper over the levels."""
    rows, lock = [], []
    lin: dict = {}
    for case in mc.CASES:
        c = cfg["simulation"]["cases"][case]
        sys = ch.system_from_cfg(cfg, c["system"])
        levels = sorted(set(mc.case_levels(cfg, case)) | set(
            cfg["building_utube"]["linearized_points_mg"] if case == "fig6" else []))
        for d in (ch.damper_from_cfg(sys, dd) for dd in c["dampers"]):
            for a in levels:
                r = ch.linearised_response(sys, d, a)
                lin[(case, d.kind, a)] = r
                rows.append({"case": case, "damper": d.kind, "param": d.p, "aref_mg": a,
                             "zeta2_eq": r.zeta2_eq if r.slipping else np.nan,
                             "zeta_e": r.zeta_e, "R": r.R, "sigma_r_m": r.sigma_r,
                             "a_hat_mg": r.a_hat_mg, "xr_hat_m": r.xr_hat_m,
                             "state": "slipping" if r.slipping else "no slip"})
            if d.kind == "friction":
                lock.append((case, d, ch.friction_lock_mg(sys, d.f, d.p)))
    df = pd.DataFrame(rows)
    out.table("linearised", df, caption=(
        "Linearised predictions (Rayleigh-energy equivalent zeta2, exact linear theory with "
        "zeta1 = 0 in zeta_e as in the source): peak acceleration a_hat and peak TMD motion "
        "x_hat_r = g_p sigma_r. state = 'no slip': the friction TMD is locked (a_hat = a_ref)."),
        show=False)
    for case, d, a_lock in lock:
        sys = ch.system_from_cfg(cfg, cfg["simulation"]["cases"][case]["system"])
        below = ch.linearised_response(sys, d, 0.99 * a_lock)
        above = ch.linearised_response(sys, d, 1.01 * a_lock)
        if case == "fig6" and abs(d.p - 5560) < 1e-9:
            out.check("friction_lockup_mg", "friction lock-up level 2 sqrt(1+mu) F_r f/(sqrt(2 pi) "
                      "k) in milli-g, Fig. 6 damper (spec 6.13)", 6.71, a_lock, 0.005)
        out.check(f"friction_lockup_solver_{case}", "linearised solver: no slipping root at 0.99 "
                  "x the lock-up level, a root at 1.01 x (1 = both)", 1.0,
                  float((not below.slipping) and above.slipping), 0.0)
        out.results[f"friction_lock_mg_{case}"] = a_lock
    return lin


# --------------------------------------------------------------------------- Section 4


def _section4(cfg: dict, out: StudyOutput, lin: dict) -> dict:
    s4 = ch.section4_chain(cfg)
    v2 = [d for d in cfg["simulation"]["cases"]["fig6"]["dampers"] if d["type"] == "V2"]
    sys = ch.system_from_cfg(cfg, "building_utube")
    d = ch.damper_from_cfg(sys, v2[0]) if v2 else ch.Damper("v2", s4["f"], s4["C"])
    r1000 = ch.linearised_response(sys, d, cfg["building_utube"]["aref_1000yr_mg"])
    u = ch.utube_1000yr(cfg, r1000)
    s4.update(u)
    units = {"M_total_kg": "kg", "M_kg": "kg", "M_from_mode_exponent_kg": "kg",
             "a_hat_mg": "milli-g", "a_hat_exact_zeta1_mg": "milli-g", "sigma_1_m": "m",
             "sigma_R_m": "m", "C": "N/(m/s)^2", "Fr_N": "N", "k_required_N_m": "N/m",
             "tmd_frequency_Hz": "Hz", "m_water_kg": "kg", "A_o_m2": "m^2", "A_R_m2": "m^2",
             "k_utube_N_m": "N/m", "f_utube_Hz": "Hz", "H_tuned_m": "m", "a_2sigma_m": "m",
             "sigma_R_1000yr_m": "m", "xr_hat_1000yr_m": "m", "rise_m": "m",
             "tube_stroke_m": "m", "v_max_m_s": "m/s", "p_max_kPa": "kPa",
             "orifice_dp_kPa": "kPa"}
    out.table("section4_chain", _kv_table(s4, units), caption=(
        "Section 4 chain and U-tube summary (0.20 Hz building): design point, C, F_r, the "
        "U-tube's m, C_L, k, air share, tuned air column H_t, 1000-year motions and pressures."))
    out.compare("s2.M_over_building_mass", s4["M_over_total"])
    out.compare("s4.margin", s4["margin"])
    out.compare("s4.zeta_e", s4["zeta_e"])
    out.compare("s4.reduction", s4["reduction"])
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
    out.check("mode_exponent_mass", "M_total/(2 beta + 1) with the assumed beta against m/mu",
              s4["M_kg"], s4["M_from_mode_exponent_kg"], 1e-3, rel=True)
    out.results["s4"] = s4
    return s4


# --------------------------------------------------------------------------- Monte Carlo


def _monte_carlo(cfg: dict, out: StudyOutput, lin: dict, s3: dict, s4: dict) -> None:
    sim = cfg["simulation"]
    basis = sim["calibration"]
    runs = {case: mc.run_case(cfg, case) for case in mc.CASES}
    scans = {name: mc.run_scan(cfg, name, runs[case]) for name, (case, _) in mc.SCANS.items()}
    halving = mc.dt_halving(cfg, runs["fig6"], float(cfg["building_utube"]["aref_1000yr_mg"]))
    points = [p for r in runs.values() for p in r.points]
    table = pd.DataFrame([{
        "case": p.case, "damper": p.damper, "aref_mg": p.aref_mg, "a_peak_mg": p.a_peak_mg,
        "a_peak_ci_mg": p.a_peak_ci_mg, "xr_peak_m": p.xr_peak_m, "xr_peak_ci_m": p.xr_peak_ci_m,
        "n_samples": p.n_samples, "method": p.calibration} for p in points])
    out.table("monte_carlo", table, caption=(
        "Monte Carlo of Figs 4 and 6: peak primary acceleration (pseudo-acceleration "
        "Omega_O^2 x1) and peak TMD relative motion; method sample_max = means of 30-min sample "
        "maxima with a_ref the mean peak without TMD; gaussian = g_p sigma with the force PSD "
        "calibrated on the exact no-TMD variance. *_ci_* = 95 % confidence half-widths."),
        show=False)
    details = pd.DataFrame([{
        "case": p.case, "damper": p.damper, "param": p.param, "aref_mg": p.aref_mg,
        "method": p.calibration, "sigma_1_m": p.sigma_1_m, "sigma_1_ci_m": p.sigma_1_ci_m,
        "sigma_r_m": p.sigma_r_m, "batch_sd_a_mg": p.batch_sd_a_mg,
        "peak_factor_x1": p.peak_factor_x1, "peak_factor_xr": p.peak_factor_xr} for p in points])
    out.table("monte_carlo_details", details, caption=(
        "Monte Carlo details: rms over samples of the per-sample sigma of x1 and x_r, the "
        "spread of 20-sample batch means, and the mean 30-min peak factors max|x|/sigma."),
        show=False)
    lin_df = pd.DataFrame([{"case": k[0], "damper": k[1], "aref_mg": k[2],
                            "a_hat_mg": v.a_hat_mg, "xr_hat_m": v.xr_hat_m}
                           for k, v in lin.items()])
    sc_rows = []
    for name, pts in scans.items():
        case = mc.SCANS[name][0]
        sys = runs[case].sys
        for p in pts:
            lr = ch.linearised_response(sys, ch.Damper(p.damper, _scan_f(runs[case], p.damper),
                                                       p.param), p.aref_mg)
            sc_rows.append({"scan": name, "damper": p.damper, "param": p.param,
                            "aref_mg": p.aref_mg, "method": p.calibration,
                            "a_peak_mg": p.a_peak_mg, "a_peak_ci_mg": p.a_peak_ci_mg,
                            "xr_peak_m": p.xr_peak_m, "xr_peak_ci_m": p.xr_peak_ci_m,
                            "a_hat_lin_mg": lr.a_hat_mg, "xr_hat_lin_m": lr.xr_hat_m,
                            "n_samples": p.n_samples})
    scan_df = pd.DataFrame(sc_rows)
    out.table("optimisation_scans", scan_df, caption=(
        "Simulated optimisation scans of C (V^2) and F_r (friction) at one level, with the "
        "linearised prediction at the same parameter."), show=False)
    out.table("dt_halving", pd.DataFrame(halving), caption=(
        "Time-step halving (same continuous forces): nonlinear Fig. 6 dampers at the 1000-year "
        "level, dt = T_O/dt_per_period and half of it."), show=False)
    out.table("linearised_vs_simulated", _side_by_side(table, lin), caption=(
        "Linearised predictions against the simulation at every level (spec 4.2 tables): peak "
        "acceleration and TMD motion, sample-max (S) and Gaussian (G) basis with 95 % "
        "half-widths."), show=60)
    _mc_figures(cfg, out, table, lin_df, scan_df, basis)
    _mc_checks(cfg, out, runs, halving)
    _claims(cfg, out, table, lin, scan_df, basis)
    out.results["mc_sample_steps"] = int(sum(r.sample_steps for r in runs.values()))
    out.results["mc_basis"] = basis
    out.results["mc_n_samples"] = int(sim["n_samples"])
    out.results["force_band_hi"] = float(sim["force_band_over_OmegaO"][1])
    out.results["mc"] = {
        f"{p.case}_{p.damper}_{p.aref_mg:g}_{p.calibration}": {
            "a": p.a_peak_mg, "a_ci": p.a_peak_ci_mg, "xr": p.xr_peak_m, "xr_ci": p.xr_peak_ci_m,
            "pf1": p.peak_factor_x1, "pfr": p.peak_factor_xr} for p in points}
    out.results["lin"] = {f"{k[0]}_{k[1]}_{k[2]:g}": {"a": v.a_hat_mg, "xr": v.xr_hat_m,
                                                       "slip": v.slipping}
                          for k, v in lin.items()}
    out.results["dt_halving_max_rel"] = float(max(
        abs(g.sort_values("dt_s")[q].iloc[0] / g.sort_values("dt_s")[q].iloc[1] - 1)
        for _, g in pd.DataFrame(halving).groupby(["damper", "calibration"])
        for q in ("a_peak_mg", "xr_peak_m")))


def _side_by_side(table: pd.DataFrame, lin: dict) -> pd.DataFrame:
    rows = []
    for (case, damper, aref), r in sorted(lin.items()):
        row = {"case": case, "damper": damper, "aref_mg": aref, "a_lin_mg": r.a_hat_mg,
               "xr_lin_m": r.xr_hat_m}
        for method, tag in (("sample_max", "S"), ("gaussian", "G")):
            t = table[(table["case"] == case) & (table["damper"] == damper)
                      & np.isclose(table["aref_mg"], aref) & (table["method"] == method)]
            ok = not t.empty
            row[f"a_{tag}_mg"] = float(t["a_peak_mg"].iloc[0]) if ok else np.nan
            row[f"a_{tag}_ci_mg"] = float(t["a_peak_ci_mg"].iloc[0]) if ok else np.nan
            row[f"xr_{tag}_m"] = float(t["xr_peak_m"].iloc[0]) if ok else np.nan
            row[f"xr_{tag}_ci_m"] = float(t["xr_peak_ci_m"].iloc[0]) if ok else np.nan
        rows.append(row)
    return pd.DataFrame(rows)


def _scan_f(run: mc.CaseRun, kind: str) -> float:
    base = next((d for d in run.dampers if d.kind == kind), None)
    return base.f if base is not None else 1 / (1 + run.sys.mu)


def _mc_figures(cfg, out, table, lin_df, scan_df, basis) -> None:
    e3, e4 = cfg["example_v2_250t"], cfg["building_utube"]
    t4 = table[(table["case"] == "fig4") & (table["method"] == basis)]
    o4 = table[(table["case"] == "fig4") & (table["method"] != basis)]
    o6 = table[(table["case"] == "fig6") & (table["method"] != basis)]
    l4 = lin_df[lin_df["case"] == "fig4"]
    out.figure("fig4", figs.response_figure(
        f"Fig. 4: 250 t V² TMD, μ = {e3['mu']:g}, f_O = {e3['fO_Hz']:g} Hz", t4, l4, basis, None,
        [(e3["aref_10yr_mg"], "10 yr"), (e3["aref_1000yr_mg"], "1000 yr")],
        [(e3["aref_design_mg"], 6.95, 0.503)], o4), caption=(
        "Fig. 4 regenerated: peak building acceleration (upper) and peak TMD motion (lower) of "
        "the V^2 and the linear TMD; dashed/dotted: linearised / linear theory (zeta1 = 0 in zeta_e as "
        "in the source), markers: "
        "simulation with 95 % CI (dash-dotted: the other calibration basis); diamonds: the "
        "source's design point (6.95 milli-g, 0.503 m)."),
        data=["monte_carlo", "linearised"])
    t6 = table[(table["case"] == "fig6") & (table["method"] == basis)]
    l6 = lin_df[lin_df["case"] == "fig6"]
    out.figure("fig6", figs.response_figure(
        f"Fig. 6: linear, friction and V² TMDs, μ = {e4['mu']:g}, f_O = {e4['fO_Hz']:g} Hz", t6,
        l6, basis, [float(a) for a in e4["linearized_points_mg"]],
        [(e4["aref_10yr_mg"], "10 yr"), (e4["aref_1000yr_mg"], "1000 yr")],
        [(e4["aref_1000yr_mg"], np.nan, 0.648)], o6), caption=(
        "Fig. 6 regenerated: simulated peak acceleration and TMD motion (lines with 95 % CI) "
        "and the linearised predictions at 20 and 70 milli-g (squares), as in the source; "
        "diamond: the source's 1000-year x_hat_r = 0.648 m."), data=["monte_carlo", "linearised"])
    out.figure("optimisation_scans", figs.scan_figure(scan_df, basis, {
        "fig4_C": 110000.0, "fig6_C": 279000.0, "fig6_Fr": 5560.0}), caption=(
        "Simulated optimisation of C and F_r with the linearised prediction; dotted: the "
        "source's values. Error bars: 95 % CI of each mean; the differences between scan "
        "values are much more precise, since every value uses the same forces (common random "
        "numbers)."), data=["optimisation_scans"])


def _mc_checks(cfg: dict, out: StudyOutput, runs: dict, halving: list[dict]) -> None:
    """Spec 6.6 (simulated sigma_r fed back), 6.7 (linear theory) and 6.8 (time step).

    Monte Carlo tolerances are confidence half-widths with a Bonferroni correction
    over the :data:`N_MC_CHECKS` statistical checks (family-wise error 5 %), so a
    correct simulator fails none of them with probability >= 95 %.
    """
    sim = cfg["simulation"]
    n = sim["n_samples"]
    widen = float(stats.t.ppf(1 - 0.05 / (2 * N_MC_CHECKS), n - 1) / stats.t.ppf(0.975, n - 1))
    for case, aref in (("fig4", cfg["example_v2_250t"]["aref_design_mg"]),
                       ("fig6", cfg["building_utube"]["aref_10yr_mg"])):
        run = runs[case]
        lo, hi = (x * run.sys.Omega for x in sim["force_band_over_OmegaO"])
        for kind in ("none", "linear"):
            d = next((d for d in run.dampers if d.kind == "linear"), None)
            if kind == "linear" and d is None:
                continue
            spec = TmdSpec("none") if kind == "none" else d.tmd_spec(run.sys)
            A, b = system_matrices(run.sys.primary(), spec)
            sc = run.scale_for("gaussian", aref)
            exact = np.sqrt(band_variance(A, b, np.eye(4)[0], sc**2, lo, hi,
                                          points=[run.sys.Omega * x for x in (0.9, 1.0, 1.1)]))
            p = next(p for p in run.points if p.case == case and p.damper == kind
                     and p.calibration == "gaussian" and p.aref_mg == aref)
            out.check(f"mc_linear_theory_{case}_{kind}", f"{case}, {kind}: simulated rms x1 "
                      f"against exact band-limited linear theory at {aref:g} milli-g (tolerance: "
                      f"confidence half-width of the {p.n_samples}-sample mean, Bonferroni over "
                      f"{N_MC_CHECKS} checks)", exact, p.sigma_1_m, widen * p.sigma_1_ci_m)
    # simulated sigma_r -> V^2 formula -> exact linear theory (with zeta1, band-limited)
    for case, aref in (("fig4", cfg["example_v2_250t"]["aref_design_mg"]),
                       ("fig4", cfg["example_v2_250t"]["aref_1000yr_mg"]),
                       ("fig6", cfg["building_utube"]["aref_1000yr_mg"])):
        run = runs[case]
        d = next((d for d in run.dampers if d.kind == "v2"), None)
        if d is None or aref not in run.levels:
            continue
        p = next(p for p in run.points if p.case == case and p.damper == "v2"
                 and p.calibration == "gaussian" and p.aref_mg == aref)
        z2 = float(lz.zeta2_equivalent("v2", d.p, p.sigma_r_m, run.sys.m, run.sys.Omega, d.f))
        eq = ch.Damper("linear", d.f, z2).tmd_spec(run.sys)
        A, b = system_matrices(run.sys.primary(), eq)
        lo, hi = (x * run.sys.Omega for x in sim["force_band_over_OmegaO"])
        sc = run.scale_for("gaussian", aref)
        pred = np.sqrt(band_variance(A, b, np.eye(4)[0], sc**2, lo, hi,
                                     points=[run.sys.Omega * x for x in (0.9, 1.0, 1.1)]))
        # tolerance: the spec's 1.5 % model error (6.6) plus the MC half-width of the
        # simulated rms x1 (the prediction depends only weakly on the simulated sigma_r)
        out.check(f"v2_feedback_{case}_{aref:g}mg", f"{case} V^2 at {aref:g} milli-g: simulated "
                  "sigma_r -> equivalent zeta2 -> exact linear rms x1 against simulated rms x1 "
                  "(tolerance 1.5 % + MC half-width)", p.sigma_1_m, pred,
                  0.015 * p.sigma_1_m + widen * p.sigma_1_ci_m)
    h = pd.DataFrame(halving)
    for (dmp, cal), g in h.groupby(["damper", "calibration"], sort=True):
        g = g.sort_values("dt_s", ascending=False)
        for q in ("a_peak_mg", "xr_peak_m"):
            out.check(f"dt_halving_{dmp}_{cal}_{q}", f"{dmp}, {cal}, {q}: dt/2 against dt "
                      "(same forces; the spec requires < 0.5 %)", g[q].iloc[0], g[q].iloc[1],
                      0.005, rel=True)


def _claims(cfg: dict, out: StudyOutput, table: pd.DataFrame, lin: dict, scans: pd.DataFrame,
            basis: str) -> None:
    from vibreport.studies._tmd_claims import build_claims

    claims, values = build_claims(cfg, table, lin, scans)
    out.table("claims", claims, caption=(
        "The source's claims about Figs 4 and 6 against the simulation (S = sample-max basis, "
        "G = Gaussian basis; ci = 95 % half-width by the delta method, treating the ratio's "
        "terms as independent, which is conservative under common random numbers)."))
    got = {k: values.get(f"min_reduction_{k}", float("nan")) for k in ("S", "G", "lin")}
    out.compare("s3.min_reduction", values["min_reduction_holds"],
                note=f"simulated V^2 reduction {got['S']:.1%} (S), {got['G']:.1%} (G); "
                     f"linearised theory {got['lin']:.1%}.")
    out.results["claims"] = values
    out.results["claims_rows"] = claims[["id", "verdict", "sim_S", "ci_S", "sim_G", "ci_G",
                                         "finding"]].to_dict("records")
