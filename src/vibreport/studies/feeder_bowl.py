"""Study feeder_bowl: vibratory feeder bowl, spring-plate reconfiguration (source 004).

Green and Kreul (2009) model a feeder bowl on steel leaf-spring plates as a
torsional 1-DOF oscillator (rotation ``theta`` about the bowl axis)::

    I_O theta'' + c_eq theta' + k_T R^2 theta = M_0 cos(omega t),   I_O = m R^2 / 2

with ``k_T = n_thick k_1 + n_thin k_2`` and ``k_i = 3 E I_i / l^3``. They compute
the undamped steady amplitude ``Theta = (M_0 / k_eq) / |1 - beta^2|`` and remove
plates by trial until ``Theta`` reaches the 0.09 rad gap limit.

This module reproduces the chain of the printed MATLAB code with its defects
fixed in intent (``Theta``/``theta``, ``sin`` for ``cos`` in the velocity),
reads ``F0`` as a moment (as the code does; the force reading ``M_0 = F_0 R`` is
a labelled variant), searches every plate set of the inventory, and adds the
practitioner checks: frequency response, damping, start-up transient, plate
stress and fatigue, and the robustness of the margin.

All computations in SI units (rad, s, N, m, Pa); MPa, mm and Hz only in table
columns and figure axes that say so.

Layout: the model and the search live in ``_feeder_bowl_model`` (re-exported here),
the tables and figures in ``_feeder_bowl_outputs``; this module holds the study
contract (``STUDY``, ``validate``, ``run``), the source comparison and the checks.
"""

from __future__ import annotations

import math
from itertools import pairwise
from typing import Any

import numpy as np
from scipy.integrate import solve_ivp
from scipy.linalg import eig, eigh

from vibreport.config import ConfigError
from vibreport.numerics import plates, sdof
from vibreport.studies._feeder_bowl_model import (  # noqa: F401  (re-exported for tests)
    INERTIA_FACTORS,
    SENSITIVITY_INPUTS,
    Params,
    PlateSet,
    SearchResult,
    added_mass_at_limit,
    air_damping_variants,
    amplitude_label,
    damped_amplitude,
    damping_reduction,
    drive_frequency_at_limit,
    elasticity,
    evaluate,
    find_set,
    params_from_cfg,
    search,
    set_summary,
    source_code_air_damping,
    theta_of,
)
from vibreport.studies._feeder_bowl_outputs import (  # noqa: F401
    continuous_optimum,
    damping_tables,
    fig_design_and_margin,
    fig_frf,
    fig_time_comparison,
    figure_grid,
    figures_3_4,
    plausibility,
    plotted,
    robustness,
    startup,
    startup_response,
    stress_and_fatigue,
    variants,
    write_chain,
    write_configurations,
)
from vibreport.study import StudyInfo, StudyOutput

STUDY = StudyInfo(
    id="feeder_bowl",
    title="Vibratory feeder bowl: spring-plate reconfiguration",
    source="004_815682b75e48df99.txt",
    source_title=("Green, C. and Kreul, J. (2009). Vibratory Feeder Bowl Analysis. The Journal "
                  "of Undergraduate Research (South Dakota State University), Vol. 7, Art. 7, "
                  "pp. 65-73"),
    summary=("Torsional 1-DOF feeder bowl on leaf-spring plates: the source's redesign "
             "(5 thick + 1 thin plates) reproduced and confirmed as the best set of the "
             "inventory under its own model; damping negligible, but start-up overshoot and "
             "plate stress break the limits."),
)
STUDY_ID = STUDY.id
N_FE_ELEMENTS = 10  #: beam elements of the finite-element stiffness check (spec C1)
PLATE_TYPES = ("thick", "thin")


# ============================================================================ validation


def _err(key: str, value: Any, allowed: str) -> ConfigError:
    return ConfigError(f"{STUDY_ID}.{key}", value, allowed)


def validate(cfg: dict[str, Any]) -> None:
    """Checks the schema cannot express (also repeats the sign checks for direct callers).

    Raises
    ------
    ConfigError
        Naming the full key path, e.g. ``feeder_bowl.plates.types.thick.thickness_m``.
    """
    positive = ["bowl.mass_kg", "bowl.radius_m", "bowl.diameter_m", "plates.youngs_modulus_Pa",
                "plates.length_m", "plates.width_m", "excitation.frequency_Hz",
                "excitation.amplitude", "air_damping.viscosity_Pa_s", "air_damping.d_m",
                "air_damping.h_m", "constraint.theta_max_rad", "time_response.t_step_s",
                "assumed_not_from_source.yield_strength_Pa",
                "assumed_not_from_source.ultimate_strength_Pa",
                "assumed_not_from_source.endurance_limit_Pa",
                "assumed_not_from_source.air_density_kg_m3",
                "assumed_not_from_source.drive_frequency_alt_Hz",
                "assumed_not_from_source.robustness_step"]
    positive += [f"plates.types.{t}.thickness_m" for t in PLATE_TYPES]
    for key in positive:
        v = _get(cfg, key)
        if isinstance(v, bool) or not isinstance(v, int | float) or not v > 0:
            raise _err(key, v, "must be a number > 0")
    inv = {}
    for t in PLATE_TYPES:
        key = f"plates.types.{t}.inventory"
        v = _get(cfg, key)
        if isinstance(v, bool) or not isinstance(v, int) or v < 0:
            raise _err(key, v, "must be an integer >= 0 (plates in stock)")
        inv[t] = v
    if inv["thick"] + inv["thin"] == 0:
        raise _err("plates.types", cfg["plates"]["types"],
                   "the inventory must hold at least one plate (thick + thin inventory >= 1)")
    a = cfg["air_damping"]
    if not a["l1_m"] > a["h_m"]:
        raise _err("air_damping.l1_m", a["l1_m"], f"must be > air_damping.h_m ({a['h_m']})")
    for name, c in cfg["configurations"].items():
        for t in PLATE_TYPES:
            key = f"configurations.{name}.n_{t}"
            n = c[f"n_{t}"]
            if isinstance(n, bool) or not isinstance(n, int) or n < 0:
                raise _err(key, n, "must be an integer >= 0")
            if n > inv[t]:
                raise _err(key, n, f"must not exceed plates.types.{t}.inventory ({inv[t]})")
        if c["n_thick"] + c["n_thin"] == 0:
            raise _err(f"configurations.{name}", c, "needs at least one plate (no spring)")
    for t in PLATE_TYPES:
        key = f"search.n_{t}"
        lo, hi = cfg["search"][f"n_{t}"]
        if not (isinstance(lo, int) and isinstance(hi, int) and 0 <= lo <= hi):
            raise _err(key, [lo, hi], "must be [min, max] integers with 0 <= min <= max")
        if hi > inv[t]:
            raise _err(key, [lo, hi], f"max must not exceed plates.types.{t}.inventory ({inv[t]})")
    if cfg["search"]["n_thick"][1] + cfg["search"]["n_thin"][1] == 0:
        raise _err("search", cfg["search"], "the search range holds no plate set")
    tr = cfg["time_response"]
    if tr["n_points"] < 2:
        raise _err("time_response.n_points", tr["n_points"], "must be >= 2")
    if not tr["startup_t_end_s"] > tr["t_start_s"] + tr["t_step_s"]:
        raise _err("time_response.startup_t_end_s", tr["startup_t_end_s"],
                   "must exceed time_response.t_start_s by more than one t_step_s")
    frf = cfg["frf"]
    if not frf["f_max_Hz"] > frf["f_min_Hz"] >= 0:
        raise _err("frf.f_max_Hz", frf["f_max_Hz"],
                   f"must be > frf.f_min_Hz ({frf['f_min_Hz']}) >= 0")
    asm = cfg["assumed_not_from_source"]
    for key in ("zeta_structural", "zeta_startup"):
        for i, z in enumerate(asm[key]):
            if not 0 < z < 1:
                raise _err(f"assumed_not_from_source.{key}[{i}]", z, "must be in (0, 1)")
    if not 0 <= asm["zeta_frf"] < 1:
        raise _err("assumed_not_from_source.zeta_frf", asm["zeta_frf"], "must be in [0, 1)")
    if not 0 <= asm["design_margin"] < 1:
        raise _err("assumed_not_from_source.design_margin", asm["design_margin"],
                   "must be in [0, 1)")
    if not asm["thickness_tolerance_m"] < min(cfg["plates"]["types"][t]["thickness_m"]
                                              for t in PLATE_TYPES):
        raise _err("assumed_not_from_source.thickness_tolerance_m", asm["thickness_tolerance_m"],
                   "must be smaller than the thinnest plate")


def _get(cfg: dict[str, Any], key: str) -> Any:
    node = cfg
    for part in key.split("."):
        node = node[part]
    return node


# ============================================================================ run


def run(cfg: dict[str, Any], out: StudyOutput) -> None:
    """Compute every table, figure, comparison and check of the study."""
    p = params_from_cfg(cfg)
    asm = cfg["assumed_not_from_source"]
    confs = {name: evaluate(p, c["n_thick"], c["n_thin"])
             for name, c in cfg["configurations"].items()}
    res = search(p, cfg["search"]["n_thick"], cfg["search"]["n_thin"],
                 design_margin=asm["design_margin"],
                 include_above_resonance=cfg["search"]["report_above_resonance"])
    chosen = res.best or confs["redesign"]

    r = out.results
    r["amplitude_label"] = amplitude_label(p)
    r["M0_N_m"] = p.M0
    r["omega_rad_s"] = p.omega
    r["I_O_kg_m2"] = p.I_O
    r["k1_N_m"], r["k2_N_m"] = p.k1, p.k2
    r["c_air"] = p.c_air
    for name, s in confs.items():
        r[name] = set_summary(s)
    r["n_sets"] = len(res.sets)
    r["n_feasible"] = sum(s.within_limit for s in res.sets)
    for key, s in (("best", res.best), ("best_below", res.best_below),
                   ("best_margin", res.best_margin)):
        r[key] = set_summary(s) if s else None
    r["design_margin"] = asm["design_margin"]
    r["best_is_redesign"] = bool(res.best and (res.best.n_thick, res.best.n_thin)
                                 == (confs["redesign"].n_thick, confs["redesign"].n_thin))

    write_chain(out, confs)
    write_configurations(out, cfg, p, res, confs)
    continuous_optimum(r, p, confs)
    damping_tables(out, cfg, p, res, chosen)
    t_fig = figure_grid(cfg)
    figures_3_4(out, cfg, p, confs, t_fig)
    fig_time_comparison(out, cfg, p, confs, t_fig)
    fig_frf(out, cfg, p, res, confs)
    fig_design_and_margin(out, p, res, confs)
    startup(out, cfg, p, chosen)
    stress_and_fatigue(out, cfg, p, res, confs, chosen)
    robustness(out, cfg, p, chosen)
    variants(out, cfg, p, confs)
    plausibility(r, p, chosen, cfg["constraint"]["x_max_m_code"])
    compare_source(out, cfg, p, confs, res, t_fig)
    run_checks(out, cfg, p, res, confs, t_fig)


# ---------------------------------------------------------------------------- source


def compare_source(out, cfg, p, confs, res, t) -> None:
    """Every stated or implied number of the source (``printed.yaml``)."""
    o, one, d = confs["original"], confs["one_removed"], confs["redesign"]
    r = out.results
    out.compare("omega", p.omega)
    out.compare("I1", plates.second_moment_rect(p.b, p.t1))
    out.compare("I2", plates.second_moment_rect(p.b, p.t2))
    out.compare("k1", p.k1)
    out.compare("k2", p.k2)
    out.compare("k1_over_k2", p.k1 / p.k2)
    out.compare("meq", p.I_O)
    out.compare("ceq", source_code_air_damping(
        cfg["air_damping"]["viscosity_Pa_s"], cfg["air_damping"]["d_m"],
        cfg["air_damping"]["h_m"], cfg["air_damping"]["l1_m"]))
    out.compare("redesign.kT", d.k_total)
    out.compare("redesign.keq", d.k_eq)
    out.compare("redesign.wn", d.omega_n)
    out.compare("redesign.fn", d.f_n)
    out.compare("redesign.cc", 2 * p.I_O * d.omega_n)
    out.compare("redesign.beta", d.beta)
    out.compare("redesign.zeta", d.zeta_air)
    out.compare("redesign.theta", d.theta)
    out.compare("redesign.velocity_amplitude", d.theta * p.omega)
    out.compare("original.kT", o.k_total)
    out.compare("original.fn", o.f_n)
    out.compare("original.beta", o.beta)
    out.compare("original.theta", o.theta)
    out.compare("one_removed.theta", one.theta)
    out.compare("one_removed.fn", one.f_n)
    out.compare("claim.one_third.stiffness", r["share_stiffness_one_plate"])
    out.compare("claim.one_third.displacement", r["share_displacement_one_plate"])
    best = res.best
    removed = (o.n_thick - best.n_thick) if best and best.n_thin == o.n_thin else float("nan")
    out.compare("claim.three_plates", removed,
                note=(f"continuous model: {r['plates_to_remove_continuous']:.4f} plates to reach "
                      f"theta_max exactly; three plates give "
                      f"{100 * r['share_three_plates_stiffness']:.1f} % of the required "
                      "stiffness change."))
    out.compare("claim.damping_no_change", damping_reduction(d.beta, d.zeta_air))
    out.compare("claim.transient_ignored", 1.0 / (d.zeta_air * d.omega_n))
    sy = cfg["assumed_not_from_source"]["yield_strength_Pa"]
    out.compare("claim.no_spring_damage", d.stress_max / sy)
    out.compare("theta_max", p.theta_max)
    out.compare("fig.t_end", float(t[-1]))
    out.compare("fig.n_points", len(t))
    out.compare("fig.periods", (t[-1] - t[0]) * p.f)


# ---------------------------------------------------------------------------- checks


def state_matrix_eigs(I_O: float, c: float, k: float) -> np.ndarray:
    """Eigenvalues of ``[[0, 1], [-k/I_O, -c/I_O]]`` (1/s)."""
    A = np.array([[0.0, 1.0], [-k / I_O, -c / I_O]])
    return eig(A, right=False)


def integrate_eom(p: Params, k_eq: float, c: float, y0, t_end: float, waveform: str = "cos",
                  rtol: float = 1e-12, atol: float = 1e-15):
    """DOP853 solution of ``I_O theta'' + c theta' + k_eq theta = M0 cos|sin(omega t)``."""
    f = np.cos if waveform == "cos" else np.sin

    def rhs(t, y):
        return [y[1], (p.M0 * f(p.omega * t) - c * y[1] - k_eq * y[0]) / p.I_O]

    return solve_ivp(rhs, (0.0, t_end), y0, method="DOP853", rtol=rtol, atol=atol,
                     dense_output=True)


def fitted_amplitude(t: np.ndarray, y: np.ndarray, omega: float) -> float:
    """Amplitude of the best-fit ``a cos(omega t) + b sin(omega t)`` (least squares)."""
    A = np.column_stack([np.cos(omega * t), np.sin(omega * t)])
    (a, b), *_ = np.linalg.lstsq(A, y, rcond=None)
    return float(math.hypot(a, b))


def run_checks(out, cfg, p, res, confs, t) -> None:
    """The independent checks C1-C12 (spec section 7), each also asserted by a test."""
    d, o = confs["redesign"], confs["original"]
    # C1: finite-element plate stiffness (exact for nodal loads: round-off only)
    for typ, th in (("thick", p.t1), ("thin", p.t2)):
        I = plates.second_moment_rect(p.b, th)
        k_cf = plates.plate_stiffness(p.E, p.b, th, p.l, p.boundary)
        out.check(f"C1.k_{typ}", f"{typ} plate tip stiffness: {N_FE_ELEMENTS} Hermite beam "
                  "elements vs c E I / l^3", k_cf,
                  plates.fe_tip_stiffness(p.E, I, p.l, N_FE_ELEMENTS, p.boundary), 1e-9, rel=True)
    I1 = plates.second_moment_rect(p.b, p.t1)
    out.check("C1.fixed_guided_ratio", "fixed-guided / cantilever FE stiffness = 4", 4.0,
              plates.fe_tip_stiffness(p.E, I1, p.l, N_FE_ELEMENTS, "fixed_guided")
              / plates.fe_tip_stiffness(p.E, I1, p.l, N_FE_ELEMENTS, "cantilever"), 1e-9, rel=True)
    # C2: eigenvalues
    for name, s in (("redesign", d), ("original", o)):
        lam = state_matrix_eigs(p.I_O, p.c_air, s.k_eq)
        out.check(f"C2.state_{name}", f"|lambda| of the state matrix = omega_n ({s.label})",
                  s.omega_n, float(np.abs(lam).max()), 1e-12, rel=True)
        gen = eigh(np.array([[s.k_eq]]), np.array([[p.I_O]]), eigvals_only=True)
        out.check(f"C2.generalised_{name}", f"sqrt(lambda) of K phi = lambda M phi = omega_n "
                  f"({s.label})", s.omega_n, math.sqrt(gen[0]), 1e-12, rel=True)
    lam = state_matrix_eigs(p.I_O, p.c_air, d.k_eq)
    out.check("C2.real_part", f"Re lambda = -c/(2 I_O) ({d.label}), 1/s",
              -p.c_air / (2 * p.I_O), float(lam.real.max()), 1e-3 * p.c_air / p.I_O)
    # C3: integration started on the particular solution stays on it. Starting exactly on
    # Theta_d cos(omega t - phi) leaves only the integration error (rtol 1e-12, so ~1e-12
    # Theta per step); 1e-8 Theta allows for its growth over the window.
    t3 = t[-1]
    y0 = [d.theta_air * math.cos(d.phase_air), d.theta_air * p.omega * math.sin(d.phase_air)]
    sol = integrate_eom(p, d.k_eq, p.c_air, y0, t3)
    tt = np.linspace(0.0, t3, 2001)
    dev = np.abs(sol.sol(tt)[0] - d.theta_air * np.cos(p.omega * tt - d.phase_air)).max()
    out.check("C3.on_particular", f"DOP853 (rtol 1e-12) started on the particular solution "
              f"({d.label}) stays on Theta_d cos(omega t - phi): max deviation, rad", 0.0, dev,
              1e-8 * d.theta_air)
    # C4: from rest with zeta = 0.02, steady amplitude after the transient
    z4 = 0.02
    c4 = p.c_air + 2 * z4 * p.I_O * d.omega_n
    t_end = max(2.0, 25.0 / (z4 * d.omega_n))
    sol = integrate_eom(p, d.k_eq, c4, [0.0, 0.0], t_end, rtol=1e-11, atol=1e-14)
    tw = np.linspace(t_end - 0.2, t_end, 4001)
    amp_num = fitted_amplitude(tw, sol.sol(tw)[0], p.omega)
    amp_an, _ = sdof.harmonic_steady_state(p.I_O, c4, d.k_eq, p.M0, p.omega)
    out.results["C4"] = {"zeta": z4, "t_end_s": t_end, "amplitude_rad": amp_num}
    out.check("C4.from_rest", f"DOP853 from rest, zeta = {z4:g}: steady amplitude over the last "
              f"0.2 s vs closed form ({d.label}), rad", amp_an, amp_num, 1e-6, rel=True)
    # C5: damped vs undamped with the air damping (analytic, no subtraction)
    x = (2 * d.zeta_air * d.beta) ** 2 / (2 * (1 - d.beta**2) ** 2)
    out.check("C5.damping_reduction", "1 - Theta_d/Theta (accurate form) vs series "
              "(2 zeta beta)^2 / (2 (1 - beta^2)^2)", x, damping_reduction(d.beta, d.zeta_air),
              1e-6, rel=True)
    out.check("C5.phase", "phase lag atan2(2 zeta beta, 1 - beta^2) vs sdof phase, rad",
              math.atan2(2 * d.zeta_air * d.beta, 1 - d.beta**2), d.phase_air, 1e-9, rel=True)
    # C6: complex receptance against eq. (14)
    h = abs(sdof.receptance(p.I_O, 0.0, d.k_eq, p.omega)) * p.M0
    out.check("C6.receptance", "M0 |H(omega)| (undamped) vs eq. (14), rad", d.theta, h, 1e-12,
              rel=True)
    h_air = abs(sdof.receptance(p.I_O, p.c_air, d.k_eq, p.omega)) * p.M0
    out.check("C6.receptance_damped", "M0 |H(omega)| with air damping vs damped eq. (14), rad",
              damped_amplitude(d, p.M0, d.zeta_air), h_air, 1e-12, rel=True)
    # C7: limiting cases and linearity of 1/Theta
    out.check("C7.static", f"omega -> 0: M0 |H(0)| = M0/k_eq ({d.label}), rad", p.M0 / d.k_eq,
              abs(sdof.receptance(p.I_O, 0.0, d.k_eq, 0.0)) * p.M0, 1e-12, rel=True)
    out.check("C7.mass_controlled", "k_eq -> 0: Theta -> M0/(I_O omega^2), rad",
              p.M0 / (p.I_O * p.omega**2),
              abs(sdof.receptance(p.I_O, 0.0, 1e-12 * d.k_eq, p.omega)) * p.M0, 1e-9, rel=True)
    near = abs(sdof.receptance(p.I_O, 0.0, d.k_eq, d.omega_n * (1 - 1e-9))) * p.M0
    out.check("C7.resonance", "beta -> 1 diverges: Theta(beta = 1 - 1e-9) > 1e6 Theta_static "
              "(1 = true)", 1.0, float(near > 1e6 * p.M0 / d.k_eq), 0.0)
    below = [s for s in res.sets if not s.above_resonance]
    for nthin in sorted({s.n_thin for s in below}):
        row = sorted((s for s in below if s.n_thin == nthin), key=lambda s: s.n_thick)
        mono = all(a.theta > b.theta for a, b in pairwise(row))
        out.check(f"C7.monotonic_thin{nthin}", f"below resonance Theta falls with every added "
                  f"thick plate (n_thin = {nthin}; 1 = true)", 1.0, float(mono), 0.0)
    if len(below) >= 2:
        kk = np.array([s.k_total for s in below])
        inv = np.array([1 / s.theta for s in below])
        slope, icpt = np.polyfit(kk, inv, 1)
        out.check("C7.inverse_slope", "1/Theta linear in k_T: slope = R^2/M0, m/(N rad)",
                  p.R**2 / p.M0, slope, 1e-9, rel=True)
        out.check("C7.inverse_intercept", "1/Theta linear in k_T: intercept = -I_O omega^2/M0, "
                  "1/rad", -p.I_O * p.omega**2 / p.M0, icpt, 1e-8, rel=True)
    # C8: convexity of the displacement share (spec 4.1), where all four sets are below resonance
    if math.isfinite(out.results["share_displacement_of_three"]):
        a0 = 1 / o.theta
        sstep = p.k1 * p.R**2 / p.M0
        closed = (a0 - 3 * sstep) / (3 * (a0 - sstep))
        share = out.results["share_displacement_of_three"]
        out.check("C8.share_closed_form", "first plate's share of a three-plate change in Theta: "
                  "(a0 - 3 s)/(3 (a0 - s)) vs direct", closed, share, 1e-9, rel=True)
        out.check("C8.below_one_third", "that share is below 1/3 (1 = true)", 1.0,
                  float(share < 1 / 3), 0.0)
    # C9: stress two ways
    delta = p.R * d.theta
    F = p.k1 * delta
    out.check("C9.stress", f"thick-plate stress 3 E t delta/(2 l^2) vs F = k delta, "
              f"sigma = M (t/2)/I ({d.label}), Pa",
              float(plates.root_stress_from_force(F, p.l, p.b, p.t1, p.boundary)),
              d.sigma_thick, 1e-12, rel=True)
    # C10: every air-damping variant negligible at the redesign: spec C10 states zeta < 1e-6
    # (2.1e-10, 7.7e-10, 4.1e-7; asserted in the tests); the check asserts what matters for
    # any input, the amplitude change 1 - Theta_d/Theta of every formula, against 1e-6
    zetas = [sdof.damping_ratio(p.I_O, c, d.k_eq)
             for c in air_damping_variants(cfg, p.omega).values()]
    dmax = max(damping_reduction(d.beta, z) for z in zetas)
    out.results["zeta_air_formulas_redesign_max"] = max(zetas)
    out.check("C10.air_negligible", f"largest amplitude change 1 - Theta_d/Theta of the three "
              f"air-damping formulas at {d.label} (zeta up to {max(zetas):.2g}) is below 1e-6",
              0.0, dmax, 1e-6)
    out.results["zeta_air_all_formulas_max"] = max(
        sdof.damping_ratio(p.I_O, c, s.k_eq)
        for c in air_damping_variants(cfg, p.omega).values() for s in res.sets)
    # C11: figure grid reaches the peak within the sampling bound
    wf = cfg["excitation"]["plotted_waveform"]
    peak = float(np.abs(plotted(d.theta, p.omega, t, wf)).max())
    dt = cfg["time_response"]["t_step_s"]
    out.check("C11.grid_peak", "plotted peak on the source's grid equals Theta within the "
              "sampling bound Theta (1 - cos(omega dt/2)), rad", d.theta, peak,
              d.theta * (1 - math.cos(p.omega * dt / 2)) + 1e-15 * d.theta)
    # C12: start-up closed form against integration from rest, undamped
    wf_f = cfg["excitation"]["forcing_waveform"]
    sol = integrate_eom(p, d.k_eq, 0.0, [0.0, 0.0], 0.1, waveform=wf_f)
    tt = np.linspace(0.0, 0.1, 2001)
    dev = np.abs(sol.sol(tt)[0] - sdof.harmonic_response_from_rest(
        p.I_O, 0.0, d.k_eq, p.M0, p.omega, tt, wf_f)).max()
    out.check("C12.startup_closed_form", "undamped response from rest: closed form vs DOP853 "
              "over 0.1 s, rad", 0.0, dev, 1e-9)
    # C13: elasticities that follow from the structure of eq. (14)
    out.check("C13.elasticity_M0", "d ln Theta / d ln F0 = 1", 1.0,
              elasticity(p, "amplitude", d.n_thick, d.n_thin), 1e-6, rel=True)
    out.check("C13.elasticity_R", "d ln Theta / d ln R = -2 (moment) or -1 (force reading)",
              -2.0 if p.amplitude_kind == "moment" else -1.0,
              elasticity(p, "R", d.n_thick, d.n_thin), 1e-6, rel=True)
