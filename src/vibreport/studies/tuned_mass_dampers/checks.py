"""tuned_mass_dampers checks: closed forms against quadrature and Lyapunov, the spec's values,
limits, the linearisation identities and the Monte Carlo against exact linear theory.

:func:`run_checks` records every ``out.check`` of the study in the order of the
report's checks table.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy import integrate, optimize, stats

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
)

from .chain import Damper, FrictionLock, primary
from .inputs import Inputs

#: statistical Monte Carlo checks sharing the family-wise error (4 linear + 3 V^2)
N_MC_CHECKS = 7
#: family-wise error of the statistical checks: a correct simulator fails one of them in
#: one run out of 10 000 (any input, any seed), so random inputs do not trip them by chance
FAMILY_ERROR = 1e-4


def run_checks(out, *, inp: Inputs, locks: list[FrictionLock], s4: dict, runs: dict,
               halving: list[dict]) -> None:
    """Every check of the study, in order."""
    linear_checks(out)
    linearisation_checks(out)
    friction_lock_checks(out, locks)
    mc_checks(out, inp, runs, halving)


def linear_checks(out) -> None:
    """Spec section 6, checks 1-5 and 12."""
    cf, qd, ly = (fn(0.02, 0.9, 0.03) for fn in
                  (tmd_h2_closed_form, tmd_h2_quadrature, tmd_h2_lyapunov))
    out.check("closed_form_zeta_e", "zeta_e closed form, mu=0.02 f=0.9 zeta2=0.03 (tabulated reference value)",
              0.011981204, cf.zeta_e, 1e-9)
    out.check("closed_form_R", "R closed form, mu=0.02 f=0.9 zeta2=0.03 (tabulated reference value)", 4.468632,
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
            out.check(f"h2_opt_{q}_spec_mu{mu:g}", f"H2 optimum {q}, tabulated reference value, mu = {mu:g}",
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
        out.check(f"rule_point_zeta_e_mu{mu:g}", f"zeta_e at the rule point, mu = {mu:g}",
                  ze, p.zeta_e, 1e-7)
        out.check(f"rule_point_R_mu{mu:g}", f"R at the rule point, mu = {mu:g}", R, p.R,
                  1e-5)
    h = tmd_h2_closed_form(0.02, 0.9, 0.05, 0.01)
    out.check("power_balance", "zeta_e = mu zeta2 R^2 with zeta1 = 0.01 ", 0.0183840,
              0.02 * 0.05 * h.R**2, 1e-7)
    out.check("power_balance_zeta_e", "zeta_e closed form with zeta1 = 0.01 ",
              0.0183840, h.zeta_e, 1e-7)
    A, B = tmd_state_space(0.02, 0.9, 0.03)
    out.check("velocity_identity", "Int g^2 |Hr|^2 dg = pi/(4 mu zeta2) (Lyapunov)",
              np.pi / (4 * 0.02 * 0.03), h2_integral(A, B, np.eye(4)[3]), 1e-9, rel=True)
    mu, fr = 0.02, 1 / 1.02
    small = tmd_h2_closed_form(mu, fr, 1e-4)
    big = tmd_h2_closed_form(mu, fr, 10.0)
    out.check("limit_small_zeta2", "zeta2 = 1e-4: zeta_e/zeta2 -> 1 + mu", 1.02,
              small.zeta_e / 1e-4, 1e-4, rel=True)
    out.check("limit_small_zeta2_R", "zeta2 = 1e-4: R -> sqrt((1+mu)/mu)",
              np.sqrt(1.02 / 0.02), small.R, 1e-3, rel=True)
    out.check("limit_large_zeta2", "zeta2 = 10: zeta_e -> mu/(4(1+mu) zeta2)",
              mu / (4 * 1.02 * 10), big.zeta_e, 1e-3, rel=True)
    out.check("limit_large_zeta2_R", "zeta2 = 10: R -> 1/(2 sqrt(1+mu) zeta2)",
              1 / (2 * np.sqrt(1.02) * 10), big.R, 1e-3, rel=True)
    for mu, ze in ((0.01, 0.02274), (0.02, 0.03304)):
        f = 0.99 if mu == 0.01 else 0.98
        z = 0.05 if mu == 0.01 else 0.0707
        cfz = tmd_h2_closed_form(mu, f, z, 0.01).zeta_e
        out.check(f"zeta1_effect_mu{mu:g}", f"exact zeta_e with zeta1 = 0.01, mu = {mu:g}",
                  ze, cfz, 5e-6)
        out.check(f"zeta1_lyapunov_mu{mu:g}", f"exact zeta_e with zeta1: Lyapunov against closed "
                  f"form, mu = {mu:g}", cfz, tmd_h2_lyapunov(mu, f, z, 0.01).zeta_e, 1e-9, rel=True)


def linearisation_checks(out) -> None:
    """Energy formulas, Rayleigh moments, linear limits and Gaussian SL (spec 6.6, 6.11)."""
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
    out.check("harmonic_v2_oracle", "harmonic V^2: c_eq = 8 c w a/(3 pi) (textbook harmonic equivalent damping)",
              8 * 2.5 * 1.1 * 0.2 / (3 * np.pi), float(lz.c_eq_harmonic("v2", 2.5, 0.2, 1.1)),
              1e-14, rel=True)
    out.check("harmonic_friction_oracle", "harmonic friction: c_eq = 4 F/(pi w a) (textbook harmonic equivalent damping)",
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


#: inputs the spec's 6.71 milli-g lock-up level (Fig. 6 friction damper) is computed from
LOCKUP_INPUTS = ["constants", "building_utube", "simulation.cases"]


def friction_lock_checks(out, locks: list[FrictionLock]) -> None:
    """The friction lock-up level (spec 6.13) and the linearised solver around it.

    The level is pinned to the spec's 6.71 milli-g only while the inputs it is
    computed from are the defaults (``pinned_to``); with the user's own building or
    damper there is no number to pin it to (the solver check below still runs).
    """
    for lk in locks:
        case, d, a_lock = lk.case, lk.damper, lk.a_lock_mg
        if case == "fig6" and abs(d.p - 5560) < 1e-9:
            out.check("friction_lockup_mg", "friction lock-up level 2 sqrt(1+mu) F_r f/(sqrt(2 pi) "
                      "k) in milli-g, Fig. 6 damper", 6.71, a_lock, 0.005, pinned_to=LOCKUP_INPUTS)
        out.check(f"friction_lockup_solver_{case}", "linearised solver: no slipping root at 0.99 "
                  "x the lock-up level, a root at 1.01 x (1 = both)", 1.0,
                  float((not lk.below.slipping) and lk.above.slipping), 0.0)


def mc_checks(out, inp: Inputs, runs: dict, halving: list[dict]) -> None:
    """Spec 6.6 (simulated sigma_r fed back), 6.7 (linear theory) and 6.8 (time step).

    Monte Carlo tolerances are confidence half-widths with a Bonferroni correction
    over the :data:`N_MC_CHECKS` statistical checks (family-wise error
    :data:`FAMILY_ERROR`), so a correct simulator fails none of them with
    probability >= 1 - FAMILY_ERROR for any input and seed.
    """
    sim = inp.simulation
    n = sim.n_samples
    widen = float(stats.t.ppf(1 - FAMILY_ERROR / (2 * N_MC_CHECKS), n - 1)
                  / stats.t.ppf(0.975, n - 1))
    for case, aref in (("fig4", inp.example_v2_250t.aref_design_mg),
                       ("fig6", inp.building_utube.aref_10yr_mg)):
        run = runs[case]
        lo, hi = (x * run.sys.Omega for x in sim.force_band_over_OmegaO)
        for kind in ("none", "linear"):
            d = next((d for d in run.dampers if d.kind == "linear"), None)
            if kind == "linear" and d is None:
                continue
            spec = TmdSpec("none") if kind == "none" else d.tmd_spec(run.sys)
            A, b = system_matrices(primary(run.sys), spec)
            sc = run.scale_for("gaussian", aref)
            exact = np.sqrt(band_variance(A, b, np.eye(4)[0], sc**2, lo, hi,
                                          points=[run.sys.Omega * x for x in (0.9, 1.0, 1.1)]))
            p = next(p for p in run.points if p.case == case and p.damper == kind
                     and p.calibration == "gaussian" and p.aref_mg == aref)
            out.check(f"mc_linear_theory_{case}_{kind}", f"{case}, {kind}: simulated rms x1 "
                      f"against exact band-limited linear theory at {aref:g} milli-g (tolerance: "
                      f"confidence half-width of the {p.n_samples}-sample mean, Bonferroni over "
                      f"{N_MC_CHECKS} checks, family-wise error {FAMILY_ERROR:g})", exact, p.sigma_1_m, widen * p.sigma_1_ci_m)
    # simulated sigma_r -> V^2 formula -> exact linear theory (with zeta1, band-limited)
    for case, aref in (("fig4", inp.example_v2_250t.aref_design_mg),
                       ("fig4", inp.example_v2_250t.aref_1000yr_mg),
                       ("fig6", inp.building_utube.aref_1000yr_mg)):
        run = runs[case]
        d = next((d for d in run.dampers if d.kind == "v2"), None)
        if d is None or aref not in run.levels:
            continue
        p = next(p for p in run.points if p.case == case and p.damper == "v2"
                 and p.calibration == "gaussian" and p.aref_mg == aref)
        z2 = float(lz.zeta2_equivalent("v2", d.p, p.sigma_r_m, run.sys.m, run.sys.Omega, d.f))
        eq = Damper("linear", d.f, z2).tmd_spec(run.sys)
        A, b = system_matrices(primary(run.sys), eq)
        lo, hi = (x * run.sys.Omega for x in sim.force_band_over_OmegaO)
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
                      "(same forces; required: < 0.5 %)", g[q].iloc[0], g[q].iloc[1],
                      0.005, rel=True)

