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
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from itertools import pairwise, product
from typing import Any

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp
from scipy.linalg import eig, eigh

from vibreport.config import ConfigError
from vibreport.numerics import air_damping, plates, sdof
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
CODE_DEPENDS = ("numerics/sdof.py", "numerics/plates.py", "numerics/air_damping.py")

STUDY_ID = STUDY.id
G0 = 9.80665  #: standard gravity, m/s^2 (only to express accelerations in g)
N_FE_ELEMENTS = 10  #: beam elements of the finite-element stiffness check (spec C1)
INERTIA_FACTORS = {"solid_disc": 0.5, "thin_ring": 1.0}  #: I_O / (m R^2)
PLATE_TYPES = ("thick", "thin")


# ============================================================================ model


@dataclass(frozen=True)
class Params:
    """The physical inputs of the lumped torsional model, SI units.

    Attributes
    ----------
    m : float
        Bowl mass, kg.
    R : float
        Bowl radius = radius of the plate attachment, m.
    inertia_factor : float
        ``I_O / (m R^2)`` (0.5 for a solid disc).
    E : float
        Young's modulus of the plates, Pa.
    l, b : float
        Free length and width of a plate, m.
    t1, t2 : float
        Thickness of a thick and of a thin plate, m.
    boundary : str
        ``cantilever`` or ``fixed_guided``.
    amplitude : float
        The source's ``F0`` (20 000), N m or N according to ``amplitude_kind``.
    amplitude_kind : str
        ``moment``: ``M_0 = amplitude``; ``force``: ``M_0 = amplitude * R``.
    f : float
        Drive frequency, Hz.
    c_air : float
        Air-damping coefficient used as torsional, N m s/rad (as in the source code).
    theta_max : float
        Allowed angular amplitude, rad.
    """

    m: float
    R: float
    inertia_factor: float
    E: float
    l: float
    b: float
    t1: float
    t2: float
    boundary: str
    amplitude: float
    amplitude_kind: str
    f: float
    c_air: float
    theta_max: float

    @property
    def I_O(self) -> float:
        """Mass moment of inertia about the bowl axis (the code's ``meq``), kg m^2."""
        return self.inertia_factor * self.m * self.R**2

    @property
    def omega(self) -> float:
        """Drive circular frequency, rad/s."""
        return 2.0 * math.pi * self.f

    @property
    def M0(self) -> float:
        """Excitation moment amplitude, N m."""
        return self.amplitude if self.amplitude_kind == "moment" else self.amplitude * self.R

    @property
    def k1(self) -> float:
        """Tip stiffness of one thick plate, N/m."""
        return plates.plate_stiffness(self.E, self.b, self.t1, self.l, self.boundary)

    @property
    def k2(self) -> float:
        """Tip stiffness of one thin plate, N/m."""
        return plates.plate_stiffness(self.E, self.b, self.t2, self.l, self.boundary)


def source_code_air_damping(mu: float, d: float, h: float, l1: float) -> float:
    """The source code's air-damping formula (eq. 2 as coded), N s as written.

    ``pi mu d^2 (l1 - h) / (2 d) + pi mu d^3 / (32 h)``: its units are Pa s m^2 = N s,
    neither torsional nor translational; the source uses it as torsional.
    """
    return math.pi * mu * d**2 * (l1 - h) / (2.0 * d) + math.pi * mu * d**3 / (32.0 * h)


def air_damping_variants(cfg: dict[str, Any], omega: float) -> dict[str, float]:
    """Torsional air-damping coefficients of the three formulas, N m s/rad.

    ``source_code`` (as coded, units inconsistent), ``couette`` (dimensionally
    consistent, with the bowl diameter D as the code's comments say) and
    ``stokes_layer`` (oscillating boundary layer at ``omega``, in rad/s, over the
    bottom disc and a side wall of height ``l1 - h``).
    """
    a, bowl = cfg["air_damping"], cfg["bowl"]
    mu, d, h, l1 = a["viscosity_Pa_s"], a["d_m"], a["h_m"], a["l1_m"]
    D = bowl["diameter_m"]
    rho = cfg["assumed_not_from_source"]["air_density_kg_m3"]
    return {
        "source_code": source_code_air_damping(mu, d, h, l1),
        "couette": air_damping.couette_cylinder(mu, D, l1 - h, d) + air_damping.couette_disc(mu, D, h),
        "stokes_layer": air_damping.stokes_layer(mu, rho, omega, D, l1 - h),
    }


def params_from_cfg(cfg: dict[str, Any]) -> Params:
    """The model parameters of a (validated) config section."""
    bowl, pl, ex = cfg["bowl"], cfg["plates"], cfg["excitation"]
    omega = 2.0 * math.pi * ex["frequency_Hz"]
    return Params(
        m=bowl["mass_kg"], R=bowl["radius_m"],
        inertia_factor=INERTIA_FACTORS[bowl["inertia_model"]],
        E=pl["youngs_modulus_Pa"], l=pl["length_m"], b=pl["width_m"],
        t1=pl["types"]["thick"]["thickness_m"], t2=pl["types"]["thin"]["thickness_m"],
        boundary=pl["boundary_condition"],
        amplitude=ex["amplitude"], amplitude_kind=ex["amplitude_kind"], f=ex["frequency_Hz"],
        c_air=air_damping_variants(cfg, omega)[cfg["air_damping"]["formula"]],
        theta_max=cfg["constraint"]["theta_max_rad"],
    )


@dataclass(frozen=True)
class PlateSet:
    """Response of one plate set at the drive frequency (undamped unless stated).

    Attributes
    ----------
    n_thick, n_thin : int
        Plates fitted.
    k_total : float
        Total translational stiffness ``k_T``, N/m.
    k_eq : float
        Torsional stiffness ``k_T R^2``, N m/rad.
    omega_n : float
        Natural circular frequency, rad/s.
    beta : float
        Frequency ratio ``omega / omega_n``.
    zeta_air : float
        Air-damping ratio (the source's formula unless configured otherwise).
    theta : float
        Undamped steady amplitude (source eq. 14), rad (``inf`` at resonance).
    theta_air : float
        Steady amplitude with air damping, rad.
    phase_air : float
        Phase lag with air damping, rad.
    sigma_thick, sigma_thin : float
        Bending stress amplitude of a thick / thin plate at ``R theta``, Pa.
    """

    n_thick: int
    n_thin: int
    k_total: float
    k_eq: float
    omega_n: float
    beta: float
    zeta_air: float
    theta: float
    theta_air: float
    phase_air: float
    sigma_thick: float
    sigma_thin: float
    theta_max: float

    @property
    def f_n(self) -> float:
        """Natural frequency, Hz."""
        return self.omega_n / (2.0 * math.pi)

    @property
    def daf(self) -> float:
        """Dynamic amplification ``1 / |1 - beta^2|``."""
        return _safe_div(1.0, abs(1.0 - self.beta**2))

    @property
    def within_limit(self) -> bool:
        """Steady amplitude within the gap limit."""
        return bool(self.theta <= self.theta_max)

    @property
    def margin(self) -> float:
        """Margin to the limit ``(theta_max - Theta) / theta_max`` (negative: exceeded)."""
        return (self.theta_max - self.theta) / self.theta_max

    @property
    def above_resonance(self) -> bool:
        return bool(self.beta > 1.0)

    @property
    def stress_max(self) -> float:
        """Largest plate stress of the set (thick plates when fitted), Pa."""
        return self.sigma_thick if self.n_thick > 0 else self.sigma_thin

    @property
    def label(self) -> str:
        return f"{self.n_thick}+{self.n_thin}"


def _safe_div(a: float, b: float) -> float:
    return math.inf if b == 0.0 else a / b


def evaluate(p: Params, n_thick: int, n_thin: int) -> PlateSet:
    """Stiffness, natural frequency, amplitude and plate stress of one plate set.

    Parameters
    ----------
    p : Params
        Model parameters.
    n_thick, n_thin : int
        Plates fitted (not both zero).
    """
    k_total = n_thick * p.k1 + n_thin * p.k2
    k_eq = k_total * p.R**2
    omega_n = sdof.natural_frequency(p.I_O, k_eq)
    beta = p.omega / omega_n
    zeta = sdof.damping_ratio(p.I_O, p.c_air, k_eq)
    theta = _safe_div(p.M0 / k_eq, abs(1.0 - beta**2))  # source eq. (14), undamped
    theta_air, lag = sdof.harmonic_steady_state(p.I_O, p.c_air, k_eq, p.M0, p.omega)
    delta = p.R * theta
    return PlateSet(
        n_thick=n_thick, n_thin=n_thin, k_total=k_total, k_eq=k_eq, omega_n=omega_n,
        beta=beta, zeta_air=zeta, theta=theta, theta_air=theta_air, phase_air=-lag,
        sigma_thick=float(plates.tip_stress(p.E, p.t1, p.l, delta, p.boundary)),
        sigma_thin=float(plates.tip_stress(p.E, p.t2, p.l, delta, p.boundary)),
        theta_max=p.theta_max,
    )


def damped_amplitude(s: PlateSet, M0: float, zeta: float) -> float:
    """Steady amplitude with damping ratio ``zeta``, rad (the damped form of eq. 14)."""
    return (M0 / s.k_eq) / math.hypot(1.0 - s.beta**2, 2.0 * zeta * s.beta)


def damping_reduction(beta: float, zeta: float) -> float:
    """Relative amplitude change ``1 - Theta_d / Theta`` from damping ``zeta``, accurately.

    ``Theta_d / Theta = 1 / sqrt(1 + x)``, ``x = (2 zeta beta)^2 / (1 - beta^2)^2``;
    computed as ``-expm1(-log1p(x)/2)`` so that values far below machine epsilon
    survive (about ``x/2`` for small ``x``).
    """
    x = (2.0 * zeta * beta) ** 2 / (1.0 - beta**2) ** 2
    return -math.expm1(-0.5 * math.log1p(x))


# ============================================================================ search


@dataclass(frozen=True)
class SearchResult:
    """Every plate set of the search, and the sets the objective picks.

    ``best``: largest feasible ``Theta``; ``best_below``: the same among sets below
    resonance; ``best_margin``: largest ``Theta`` with at least the design margin.
    Each is ``None`` when no set qualifies.
    """

    sets: tuple[PlateSet, ...]
    best: PlateSet | None
    best_below: PlateSet | None
    best_margin: PlateSet | None


def search(p: Params, n_thick_range, n_thin_range, *, design_margin: float = 0.0,
           include_above_resonance: bool = True) -> SearchResult:
    """Evaluate every plate set in the (inclusive) count ranges, excluding (0, 0).

    Parameters
    ----------
    p : Params
        Model parameters.
    n_thick_range, n_thin_range : (int, int)
        Inclusive ranges of plate counts.
    design_margin : float
        Required margin ``(theta_max - Theta)/theta_max`` for ``best_margin``.
    include_above_resonance : bool
        Keep sets with ``beta > 1`` (flagged) in the result and the choice.
    """
    sets = []
    for n1, n2 in product(range(n_thick_range[1], n_thick_range[0] - 1, -1),
                          range(n_thin_range[1], n_thin_range[0] - 1, -1)):
        if n1 == 0 and n2 == 0:
            continue
        s = evaluate(p, n1, n2)
        if s.above_resonance and not include_above_resonance:
            continue
        sets.append(s)

    def pick(cands):
        cands = [s for s in cands if math.isfinite(s.theta)]
        return max(cands, key=lambda s: s.theta) if cands else None

    feasible = [s for s in sets if s.within_limit]
    return SearchResult(
        sets=tuple(sets), best=pick(feasible),
        best_below=pick([s for s in feasible if not s.above_resonance]),
        best_margin=pick([s for s in feasible if s.margin >= design_margin]),
    )


def find_set(sets, n_thick: int, n_thin: int) -> PlateSet | None:
    """The set with these counts, or ``None``."""
    return next((s for s in sets if (s.n_thick, s.n_thin) == (n_thick, n_thin)), None)


# ============================================================================ robustness

#: inputs of the elasticity (tornado) analysis: Params field, label
SENSITIVITY_INPUTS = (
    ("t1", "thick-plate thickness t1"), ("t2", "thin-plate thickness t2"),
    ("l", "plate length l"), ("E", "Young's modulus E"), ("b", "plate width b"),
    ("R", "radius R"), ("f", "drive frequency f"), ("m", "bowl mass m"),
    ("amplitude", "excitation amplitude F0"),
)


def theta_of(p: Params, n_thick: int, n_thin: int) -> float:
    """Undamped steady amplitude of one set, rad."""
    return evaluate(p, n_thick, n_thin).theta


def elasticity(p: Params, field: str, n_thick: int, n_thin: int, h: float = 1e-6) -> float:
    """``d ln Theta / d ln x`` for the Params field ``x``, by central differences in ``ln x``."""
    x = getattr(p, field)
    up = theta_of(replace(p, **{field: x * math.exp(h)}), n_thick, n_thin)
    dn = theta_of(replace(p, **{field: x * math.exp(-h)}), n_thick, n_thin)
    return (math.log(up) - math.log(dn)) / (2.0 * h)


def drive_frequency_at_limit(p: Params, s: PlateSet) -> float:
    """Drive frequency at which the set's undamped amplitude reaches ``theta_max``, Hz.

    Below resonance ``Theta`` rises with ``omega`` and reaches the limit at
    ``omega^2 = (k_eq - M_0/theta_max) / I_O`` (0 if already exceeded statically);
    above resonance it falls as ``omega`` rises, and the limit is met again
    going down at ``omega^2 = (k_eq + M_0/theta_max) / I_O``. ``M_0`` does not depend
    on the frequency in either reading.
    """
    sign = 1.0 if s.above_resonance else -1.0
    w2 = (s.k_eq + sign * p.M0 / p.theta_max) / p.I_O
    return math.sqrt(max(w2, 0.0)) / (2.0 * math.pi)


def added_mass_at_limit(p: Params, s: PlateSet) -> float:
    """Part mass (distributed like the bowl) that brings ``Theta`` to ``theta_max``, kg.

    Below resonance extra inertia raises ``Theta``; the limit is reached at
    ``I_O' = (k_eq - M_0/theta_max) / omega^2``. Above resonance extra mass lowers
    ``Theta`` (``inf``: no mass reaches the limit).
    """
    if s.above_resonance:
        return math.inf
    I_lim = (s.k_eq - p.M0 / p.theta_max) / p.omega**2
    return I_lim / (p.inertia_factor * p.R**2) - p.m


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
        raise _err("frf.f_max_Hz", frf["f_max_Hz"], f"must be > frf.f_min_Hz ({frf['f_min_Hz']}) >= 0")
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


def amplitude_label(p: Params) -> str:
    """How the excitation amplitude is applied, for every table and plot."""
    if p.amplitude_kind == "moment":
        return (f"M0 = {p.M0:.6g} N m (the source's F0, applied as a moment as in the source "
                "code)")
    return (f"M0 = F0 R = {p.amplitude:.6g} N x {p.R:.6g} m = {p.M0:.6g} N m (force reading of "
            "the source's F0: sensitivity case)")


def set_summary(s: PlateSet) -> dict[str, Any]:
    """The scalars of one set for the template."""
    return {"label": s.label, "n_thick": s.n_thick, "n_thin": s.n_thin,
            "k_total_N_m": s.k_total, "k_eq_N_m_rad": s.k_eq, "omega_n_rad_s": s.omega_n,
            "f_n_Hz": s.f_n, "beta": s.beta, "zeta_air": s.zeta_air, "theta_rad": s.theta,
            "margin": s.margin, "within_limit": s.within_limit,
            "sigma_thick_MPa": s.sigma_thick / 1e6, "sigma_thin_MPa": s.sigma_thin / 1e6,
            "above_resonance": s.above_resonance}


# ---------------------------------------------------------------------------- tables


def write_chain(out: StudyOutput, confs: dict[str, PlateSet]) -> None:
    """The derived chain of the source code for the named configurations (long form)."""
    p_rows = []
    for name, s in confs.items():
        for q, unit, v in (
            ("k_T", "N/m", s.k_total), ("k_eq", "N m/rad", s.k_eq),
            ("omega_n", "rad/s", s.omega_n), ("f_n", "Hz", s.f_n), ("beta", "-", s.beta),
            ("zeta_air", "-", s.zeta_air), ("DAF", "-", s.daf), ("Theta", "rad", s.theta),
            ("margin", "-", s.margin),
        ):
            p_rows.append({"configuration": name, "n_thick": s.n_thick, "n_thin": s.n_thin,
                           "quantity": q, "unit": unit, "value": v})
    out.table("derived_chain", pd.DataFrame(p_rows),
              caption="The source code's chain for the named plate sets (original inferred "
                      "8+1, one thick plate removed 7+1, redesign 5+1 as coded).", show=False)


def roles(s: PlateSet, confs: dict[str, PlateSet], res: SearchResult,
          design_margin: float) -> str:
    """Markers of a set: the named configurations and the objective's picks."""
    out = [name for name, c in confs.items() if (c.n_thick, c.n_thin) == (s.n_thick, s.n_thin)]
    for tag, pick in (("chosen", res.best), ("chosen_below_resonance", res.best_below),
                      (f"chosen_with_{round(100 * design_margin)}pct_margin", res.best_margin)):
        if pick is not None and (pick.n_thick, pick.n_thin) == (s.n_thick, s.n_thin):
            out.append(tag)
    return ";".join(out)


def configurations_frame(p: Params, res: SearchResult, confs: dict[str, PlateSet],
                         band: float, design_margin: float) -> pd.DataFrame:
    """The enumeration table (required columns first)."""
    rows = []
    for s in res.sets:
        rows.append({
            "n_thick": s.n_thick, "n_thin": s.n_thin, "k_total_N_m": s.k_total,
            "omega_n_rad_s": s.omega_n, "freq_ratio": s.beta, "theta_rad": s.theta,
            "within_limit": s.within_limit, "margin": s.margin,
            "stress_MPa": s.stress_max / 1e6,
            "k_eq_N_m_rad": s.k_eq, "f_n_Hz": s.f_n, "fn_over_f": 1.0 / s.beta,
            "DAF": s.daf, "zeta_air": s.zeta_air, "theta_air_rad": s.theta_air,
            "sigma_thick_MPa": s.sigma_thick / 1e6 if s.n_thick else float("nan"),
            "sigma_thin_MPa": s.sigma_thin / 1e6 if s.n_thin else float("nan"),
            "startup_peak_bound_rad": 2.0 * s.theta,
            "above_resonance": s.above_resonance,
            "near_resonance": bool(abs(1.0 / s.beta - 1.0) <= band),
            "M0_N_m": p.M0, "amplitude_kind": p.amplitude_kind,
            "role": roles(s, confs, res, design_margin),
        })
    return pd.DataFrame(rows)


def write_configurations(out, cfg, p, res, confs) -> None:
    band = cfg["search"]["resonance_band_fraction"]
    df = configurations_frame(p, res, confs, band, cfg["assumed_not_from_source"]["design_margin"])
    out.table("configurations", df,
              caption=("Every plate set of the inventory at the drive frequency (undamped "
                       f"steady amplitude, {amplitude_label(p)}). margin = (theta_max - Theta)/"
                       "theta_max; stress_MPa is the largest plate bending stress (thick plates "
                       f"when fitted); near_resonance: f_n within +-{100 * band:.0f} % of the "
                       "drive; role marks the source's sets and the chosen ones."), show=40)


def continuous_optimum(r: dict[str, Any], p: Params, confs: dict[str, PlateSet]) -> None:
    """The stiffness that gives exactly theta_max, and the "1/3" and "three plates" readings."""
    o = confs["original"]
    k_star = (p.M0 / p.theta_max + p.I_O * p.omega**2) / p.R**2  # below resonance
    n_thin = confs["redesign"].n_thin
    one = confs["one_removed"]
    removed1 = o.n_thick - one.n_thick
    dk_needed = o.k_total - k_star
    r["k_total_at_limit_N_m"] = k_star
    r["n_thick_at_limit_with_thin"] = (k_star - n_thin * p.k2) / p.k1
    r["n_thick_at_limit_alone"] = k_star / p.k1
    r["plates_to_remove_continuous"] = dk_needed / p.k1
    r["share_stiffness_one_plate"] = removed1 * p.k1 / dk_needed
    r["share_displacement_one_plate"] = (one.theta - o.theta) / (p.theta_max - o.theta)
    r["share_three_plates_stiffness"] = 3 * p.k1 / dk_needed
    # a third plate type that makes the redesign hit theta_max exactly
    k3 = k_star - confs["redesign"].n_thick * p.k1
    r["k_third_plate_N_m"] = k3
    r["t_third_plate_m"] = (k3 / plates.plate_stiffness(p.E, p.b, 1.0, p.l, p.boundary)) ** (1 / 3) \
        if k3 > 0 else float("nan")
    # convexity (spec 4.1, C8): first plate's share of a three-plate change in Theta
    # the rejected alternative: the first trial's set taken as the original (spec 4.1/4.2)
    two = (evaluate(p, one.n_thick - 1, one.n_thin)
           if one.n_thick >= 1 and one.n_thick - 1 + one.n_thin > 0 else None)
    r["share_displacement_alt_original"] = ((two.theta - one.theta) / (p.theta_max - one.theta)
                                            if two else float("nan"))
    r3 = (evaluate(p, o.n_thick - 3, o.n_thin)
          if o.n_thick >= 3 and o.n_thick - 3 + o.n_thin > 0 else None)
    r["share_displacement_of_three"] = ((one.theta - o.theta) / (r3.theta - o.theta)
                                        if r3 else float("nan"))


def damping_tables(out, cfg, p, res, chosen) -> None:
    """Damped amplitudes of every set (air and assumed structural), and the air formulas."""
    zs = cfg["assumed_not_from_source"]["zeta_structural"]
    rows = []
    for s in res.sets:
        rows.append({"n_thick": s.n_thick, "n_thin": s.n_thin, "damping": "air (source formula)"
                     if cfg["air_damping"]["formula"] == "source_code" else "air",
                     "zeta": s.zeta_air, "theta_rad": s.theta_air,
                     "rel_reduction": damping_reduction(s.beta, s.zeta_air)})
        for z in zs:
            rows.append({"n_thick": s.n_thick, "n_thin": s.n_thin,
                         "damping": "structural (assumed)", "zeta": z,
                         "theta_rad": damped_amplitude(s, p.M0, z),
                         "rel_reduction": damping_reduction(s.beta, z)})
    out.table("damped_amplitudes", pd.DataFrame(rows),
              caption=("Steady amplitude with damping: air (the source's formula, units "
                       "inconsistent) and assumed structural damping ratios. rel_reduction = "
                       "1 - Theta_d/Theta, computed without cancellation."), show=False)
    cv = air_damping_variants(cfg, p.omega)
    labels = {"source_code": "as in source code (units inconsistent)",
              "couette": "Couette gaps, bowl diameter D (dimensionally consistent)",
              "stokes_layer": "oscillating Stokes layer over bottom and side wall"}
    drows = []
    for k, c in cv.items():
        drows.append({"formula": k, "description": labels[k], "c_N_m_s_rad": c,
                      "zeta_chosen_set": sdof.damping_ratio(p.I_O, c, chosen.k_eq),
                      "decay_time_s": 2 * p.I_O / c})
    df = pd.DataFrame(drows)
    out.table("air_damping", df,
              caption=(f"Air-damping variants at the chosen set {chosen.label}; decay_time_s = "
                       "1/(zeta omega_n) = 2 I_O / c."), show=True)
    r = out.results
    r["air_damping"] = {row["formula"]: {"c": row["c_N_m_s_rad"], "zeta": row["zeta_chosen_set"],
                                         "decay_time_s": row["decay_time_s"]} for row in drows}
    r["zeta_air_range"] = [min(s.zeta_air for s in res.sets), max(s.zeta_air for s in res.sets)]
    r["two_zeta_fn_Hz"] = p.c_air / (2 * math.pi * p.I_O)
    r["stokes_delta_m"] = air_damping.stokes_layer_thickness(
        cfg["air_damping"]["viscosity_Pa_s"], cfg["assumed_not_from_source"]["air_density_kg_m3"],
        p.omega)
    r["structural_reduction_chosen"] = {str(z): damping_reduction(chosen.beta, z) for z in zs}
    r["theta_structural_max_zeta_chosen"] = damped_amplitude(chosen, p.M0, max(zs))
    r["zeta_structural_max"] = max(zs)


# ---------------------------------------------------------------------------- figures


def figure_grid(cfg: dict[str, Any]) -> np.ndarray:
    """The source's time grid ``t_i = t_start + i dt`` (the code: (i-1)/10000, i = 1..501), s."""
    tr = cfg["time_response"]
    return tr["t_start_s"] + tr["t_step_s"] * np.arange(tr["n_points"])


def plotted(theta: float, omega: float, t: np.ndarray, waveform: str) -> np.ndarray:
    """The source's figure curve (eq. 15 as plotted): ``Theta sin(omega t)`` or ``cos``."""
    return theta * (np.sin(omega * t) if waveform == "sin" else np.cos(omega * t))


def figures_3_4(out, cfg, p, confs, t) -> None:
    from vibreport.plotting import mark_source_value, new_figure

    wf = cfg["excitation"]["plotted_waveform"]
    rows = []
    for name in ("original", "redesign"):
        s = confs[name]
        rows += [{"configuration": name, "n_thick": s.n_thick, "n_thin": s.n_thin, "t_s": ti,
                  "theta_rad": th} for ti, th in zip(t, plotted(s.theta, p.omega, t, wf),
                                                     strict=True)]
    df = pd.DataFrame(rows)
    out.table("fig3_fig4_theta", df, caption=(f"theta(t) = Theta {wf}(omega t) on the source "
                                              "code's grid for Figs. 3 and 4."), show=False)
    for fig_name, name, title in (("fig3", "original", "original plate set"),
                                  ("fig4", "redesign", "redesigned plate set")):
        s = confs[name]
        sub = df[df["configuration"] == name]
        fig, ax = new_figure(figsize=(6.4, 3.6))
        ax.plot(sub["t_s"], sub["theta_rad"], "k", lw=1.2,
                label=f"Theta {wf}(omega t), {s.label}, Theta = {s.theta:.4g} rad")
        if name == "redesign":
            t_peak = t[int(np.argmax(sub["theta_rad"].to_numpy()))]
            mark_source_value(ax, [t_peak], [0.09], label="source: 'exactly' 0.09 rad")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("theta (rad)")
        ax.set_title(f"{'Fig. 3' if name == 'original' else 'Fig. 4'}: {title} "
                     f"{s.label} (reconstructed from the source code)", fontsize="medium")
        ax.set_ylim(-1.25 * max(s.theta, 0.09), 1.6 * max(s.theta, 0.09))
        ax.legend(loc="upper center", fontsize="small", ncols=2)
        extra = " The original set is inferred as 8 thick + 1 thin." if name == "original" else ""
        out.figure(fig_name, fig, caption=(
            f"Fig. {3 if name == 'original' else 4} of the source regenerated (reconstructed "
            f"from the source code): {title} {s.label}, Theta = {s.theta:.5f} rad, plotted as "
            f"Theta {wf}(omega t) at {p.f:g} Hz; {amplitude_label(p)}.{extra}"),
            data=["fig3_fig4_theta"])


def fig_time_comparison(out, cfg, p, confs, t) -> None:
    from vibreport.plotting import new_figure

    wf = cfg["excitation"]["plotted_waveform"]
    rows = []
    for name, s in confs.items():
        rows += [{"configuration": name, "set": s.label, "t_s": ti, "theta_rad": th}
                 for ti, th in zip(t, plotted(s.theta, p.omega, t, wf), strict=True)]
    df = pd.DataFrame(rows)
    out.table("theta_named_sets", df, caption="theta(t) of the named plate sets on the "
              "source's grid.", show=False)
    fig, ax = new_figure(figsize=(6.4, 3.8))
    ax.axhspan(-p.theta_max, p.theta_max, color="0.9", label=f"+-{p.theta_max:g} rad gap limit")
    for name, s in confs.items():
        sub = df[df["configuration"] == name]
        ax.plot(sub["t_s"], sub["theta_rad"], lw=1.3,
                label=f"{name} {s.label}: Theta = {s.theta:.4f} rad")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("theta (rad)")
    ax.legend(loc="lower left", fontsize="small", ncols=2)
    ax.set_ylim(-1.35 * max(p.theta_max, *(s.theta for s in confs.values())),
                1.35 * max(p.theta_max, *(s.theta for s in confs.values())))
    out.figure("time_named_sets", fig, caption=(
        "Steady response of the named sets on one axis, with the gap limit band "
        f"({amplitude_label(p)})."), data=["theta_named_sets"])


def frf_sets(res: SearchResult, confs: dict[str, PlateSet]) -> list[PlateSet]:
    """Candidate sets shown in the frequency response: named sets, picks, and the 6+0/5+0 pair."""
    want = [(c.n_thick, c.n_thin) for c in confs.values()]
    for pick in (res.best, res.best_margin):
        if pick:
            want.append((pick.n_thick, pick.n_thin))
            if pick.n_thin:
                want.append((pick.n_thick, 0))
    seen, out = set(), []
    for key in want:
        s = find_set(res.sets, *key)
        if s is not None and key not in seen:
            seen.add(key)
            out.append(s)
    return sorted(out, key=lambda s: -s.k_total)


def fig_frf(out, cfg, p, res, confs) -> None:
    from vibreport.plotting import new_figure

    fr = cfg["frf"]
    f = np.linspace(fr["f_min_Hz"], fr["f_max_Hz"], fr["n_points"])
    w = 2 * math.pi * f
    z_frf = cfg["assumed_not_from_source"]["zeta_frf"]
    f_alt = cfg["assumed_not_from_source"]["drive_frequency_alt_Hz"]
    cands = frf_sets(res, confs)
    clip = 10.0  # rad: the air-damped peak is ~1e9 rad; clip it for plotting
    rows = []
    for s in cands:
        M0 = p.M0  # the moment does not depend on the frequency in either reading
        h_air = np.abs(sdof.receptance(p.I_O, p.c_air, s.k_eq, w)) * M0
        c_s = 2 * z_frf * p.I_O * s.omega_n
        h_s = np.abs(sdof.receptance(p.I_O, c_s + p.c_air, s.k_eq, w)) * M0
        for fi, a, b in zip(f, h_air, h_s, strict=True):
            rows.append({"set": s.label, "f_Hz": fi, "theta_air_rad": a, "theta_zeta_rad": b})
    df = pd.DataFrame(rows)
    out.table("frf", df, caption=(f"Steady amplitude against drive frequency; theta_air_rad with "
                                  f"the source's air damping, theta_zeta_rad with assumed "
                                  f"zeta = {z_frf:g} ({amplitude_label(p)})."), show=False)
    fig, ax = new_figure(figsize=(7.0, 4.4))
    colors = [f"C{i}" for i in range(len(cands))]
    for s, col in zip(cands, colors, strict=True):
        sub = df[df["set"] == s.label]
        ax.plot(sub["f_Hz"], np.minimum(sub["theta_air_rad"], clip), color=col, lw=1.2,
                label=f"{s.label} (f_n = {s.f_n:.1f} Hz), air damping")
        ax.plot(sub["f_Hz"], sub["theta_zeta_rad"], color=col, lw=0.9, ls="--")
        ax.plot([p.f], [s.theta], "o", color=col, ms=4)
    ax.plot([], [], color="0.3", ls="--", lw=0.9, label=f"zeta = {z_frf:g} (assumed)")
    ax.axhline(p.theta_max, color="red", lw=1.2, label=f"gap limit {p.theta_max:g} rad")
    ax.axvline(p.f, color="k", lw=0.8, label=f"drive {p.f:g} Hz")
    ax.axvline(f_alt, color="k", lw=0.8, ls=":", label=f"{f_alt:g} Hz (unrectified magnet)")
    ax.set_yscale("log")
    ax.set_ylim(1e-2, clip)
    ax.set_xlim(fr["f_min_Hz"], fr["f_max_Hz"])
    ax.set_xlabel("drive frequency f (Hz)")
    ax.set_ylabel("steady amplitude Theta (rad)")
    ax.legend(loc="upper left", fontsize="x-small", ncols=2)
    out.figure("frf", fig, caption=(
        "Frequency response of the candidate sets: Theta(f) with the source's air damping "
        f"(resonance peaks clipped at {clip:g} rad; analytically Theta_st/(2 zeta) ~ 1e8 rad) "
        f"and with an assumed zeta = {z_frf:g} (dashed); dots: the operating point. "
        f"{amplitude_label(p)}."), data=["frf"])


def fig_design_and_margin(out, p, res, confs) -> None:
    from vibreport.plotting import new_figure

    df = pd.DataFrame([{"set": s.label, "k_total_N_m": s.k_total, "theta_rad": s.theta,
                        "dynamic_stiffness_per_M0_1_rad": (s.k_eq - p.I_O * p.omega**2) / p.M0,
                        "margin": s.margin, "within_limit": s.within_limit,
                        "above_resonance": s.above_resonance} for s in res.sets])
    out.table("design_chart", df, caption=("Design chart data: Theta and the signed dynamic "
                                            "stiffness (k_eq - I_O omega^2)/M0, which is +-1/Theta "
                                            "and linear in k_T."), show=False)
    k_res = p.I_O * p.omega**2 / p.R**2
    fig, (a1, a2) = new_figure(1, 2, figsize=(9.0, 4.0))
    for ax in (a1, a2):
        ax.axvspan(0.8**2 * k_res, 1.2**2 * k_res, color="0.9", label="f_n within +-20 % of f")
    ok = df["within_limit"]
    a1.semilogy(df.loc[ok, "k_total_N_m"], df.loc[ok, "theta_rad"], "o", color="C2",
                label="within limit")
    a1.semilogy(df.loc[~ok, "k_total_N_m"], df.loc[~ok, "theta_rad"], "x", color="C3",
                label="exceeds limit")
    a1.axhline(p.theta_max, color="red", lw=1, label=f"{p.theta_max:g} rad limit")
    _mark_named(a1, confs, res, y="theta")
    a1.set_xlabel("total plate stiffness k_T (N/m)")
    a1.set_ylabel("steady amplitude Theta (rad)")
    a1.legend(fontsize="x-small", loc="upper right")
    a2.plot(df["k_total_N_m"], df["dynamic_stiffness_per_M0_1_rad"], "o", color="C0",
            label="(k_eq - I_O omega^2)/M0")
    kk = np.linspace(0.0, df["k_total_N_m"].max() * 1.05, 50)
    a2.plot(kk, (kk * p.R**2 - p.I_O * p.omega**2) / p.M0, "-", color="C0", lw=0.8,
            label="slope R^2/M0, intercept -I_O omega^2/M0")
    a2.axhline(1 / p.theta_max, color="red", lw=1, label="+-1/theta_max")
    a2.axhline(-1 / p.theta_max, color="red", lw=1)
    a2.set_xlabel("total plate stiffness k_T (N/m)")
    a2.set_ylabel("signed 1/Theta (1/rad)")
    a2.legend(fontsize="x-small", loc="upper left")
    out.figure("design_chart", fig, caption=(
        "Design chart: Theta at the drive frequency for every set (left) and the signed inverse "
        "amplitude, linear in k_T (right); feasible between the red lines in the right panel. "
        f"Grey: the +-20 % resonance band. {amplitude_label(p)}."), data=["design_chart"])

    fig, ax = new_figure(figsize=(8.0, 4.0))
    x = np.arange(len(df))
    colors = np.where(df["within_limit"], "C2", "C3")
    ax.bar(x, 100 * df["margin"].clip(lower=-100), color=colors)
    ax.axhline(0, color="k", lw=0.8)
    dm = out.results["design_margin"]
    ax.axhline(100 * dm, color="k", lw=0.8, ls="--", label=f"design margin {100 * dm:g} % (assumed)")
    names = {s.label: name for name, s in confs.items()}
    ax.set_xticks(x, [f"{lab} {names.get(lab, '')}".strip() for lab in df["set"]], rotation=90)
    ax.set_xlabel("plate set n_thick+n_thin (source's named sets)")
    ax.set_ylabel("margin to the gap limit (%)")
    if res.best is not None:
        i = df.index[df["set"] == res.best.label][0]
        ax.plot([x[i]], [100 * res.best.margin], "*", color="k", ms=10, label="chosen")
    ax.set_ylim(-105, 100)
    ax.legend(fontsize="small", loc="lower left")
    out.figure("margin_chart", fig, caption=(
        "Margin (theta_max - Theta)/theta_max of every set (green: within the limit; bars "
        "clipped at -100 %), named sets annotated. " + amplitude_label(p) + "."),
        data=["design_chart"])


def _mark_named(ax, confs, res, y="theta") -> None:
    from vibreport.plotting import mark_source_value

    r = confs["redesign"]
    o = confs["original"]
    mark_source_value(ax, [r.k_total], [0.09], label=f"source: redesign {r.label} 'exactly' 0.09")
    ax.plot([o.k_total], [o.theta], "s", mfc="none", mec="k", ms=8,
            label=f"original {o.label} (inferred)")
    if res.best is not None:
        ax.plot([res.best.k_total], [res.best.theta], "*", color="k", ms=9, label="chosen")


# ---------------------------------------------------------------------------- start-up


@dataclass(frozen=True)
class StartupPeak:
    """Largest |theta| of the response from rest, rad, and when it occurs, s."""

    label: str
    zeta: float
    peak: float
    t_peak: float


def startup_response(p: Params, s: PlateSet, zeta: float, t: np.ndarray,
                     waveform: str) -> np.ndarray:
    """Response from rest with air damping plus structural ratio ``zeta``, rad."""
    c = p.c_air + 2.0 * zeta * p.I_O * s.omega_n
    return sdof.harmonic_response_from_rest(p.I_O, c, s.k_eq, p.M0, p.omega, t, waveform)


def startup(out, cfg, p, s) -> None:
    """Start-up transient of the chosen set from rest (undamped and assumed damping)."""
    from vibreport.plotting import new_figure

    tr = cfg["time_response"]
    wf = cfg["excitation"]["forcing_waveform"]
    zs = cfg["assumed_not_from_source"]["zeta_startup"]
    t = np.arange(0.0, tr["startup_t_end_s"] + tr["t_step_s"] / 2, tr["t_step_s"])
    t_fine = np.linspace(0.0, tr["startup_t_end_s"], 50 * len(t) + 1)
    cases = [("undamped (air only)", 0.0)] + [(f"zeta = {z:g} (assumed)", z) for z in zs]
    rows, peaks = [], []
    for label, z in cases:
        th = startup_response(p, s, z, t, wf)
        rows += [{"case": label, "zeta": z, "t_s": ti, "theta_rad": v}
                 for ti, v in zip(t, th, strict=True)]
        fine = np.abs(startup_response(p, s, z, t_fine, wf))
        i = int(np.argmax(fine))
        peaks.append(StartupPeak(label, z, float(fine[i]), float(t_fine[i])))
    df = pd.DataFrame(rows)
    out.table("startup", df, caption=(f"Start-up of set {s.label} from rest under "
                                      f"{wf} forcing ({amplitude_label(p)})."), show=False)
    fig, ax = new_figure(figsize=(7.0, 4.0))
    ax.axhspan(-p.theta_max, p.theta_max, color="0.9", label=f"+-{p.theta_max:g} rad gap limit")
    for (label, _), col in zip(cases, ("0.6", "C0", "C1", "C2", "C3", "C4"), strict=False):
        sub = df[df["case"] == label]
        ax.plot(sub["t_s"], sub["theta_rad"], color=col, lw=0.6, label=label)
    ax.axhline(s.theta, color="k", lw=0.8, ls="--", label=f"steady Theta = {s.theta:.4f} rad")
    ax.axhline(-s.theta, color="k", lw=0.8, ls="--")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("theta (rad)")
    fig.legend(*ax.get_legend_handles_labels(), loc="outside lower center", fontsize="x-small",
               ncols=3)
    out.figure("startup", fig, caption=(
        f"Start-up transient of the chosen set {s.label} from rest ({wf} forcing), undamped and "
        "with assumed structural damping, against the gap limit band."), data=["startup"])
    pk = pd.DataFrame([{"case": q.label, "zeta": q.zeta, "peak_rad": q.peak,
                        "peak_over_Theta": q.peak / s.theta, "t_peak_s": q.t_peak,
                        "decay_time_s": (1 / (q.zeta * s.omega_n) if q.zeta else
                                         1 / (s.zeta_air * s.omega_n)),
                        "exceeds_limit": q.peak > p.theta_max} for q in peaks])
    out.table("startup_peaks", pk, caption=(
        f"Largest |theta| during start-up of {s.label} within {tr['startup_t_end_s']:g} s; "
        "undamped bounds: 2 Theta (cos forcing), Theta (1 + beta) (sin forcing)."), show=True)
    r = out.results
    r["startup"] = {"set": s.label, "waveform": wf,
                    "bound_cos_rad": 2 * s.theta, "bound_sin_rad": s.theta * (1 + s.beta),
                    "peaks": [{"case": q.label, "zeta": q.zeta, "peak_rad": q.peak,
                               "t_peak_s": q.t_peak, "ratio": q.peak / s.theta} for q in peaks]}


# ---------------------------------------------------------------------------- stress


def stress_and_fatigue(out, cfg, p, res, confs, chosen) -> None:
    """Plate stress of every set against the assumed yield and endurance limits."""
    from vibreport.plotting import new_figure

    asm = cfg["assumed_not_from_source"]
    sy, se = asm["yield_strength_Pa"], asm["endurance_limit_Pa"]
    rows = []
    for s in res.sets:
        for typ, n, sig in (("thick", s.n_thick, s.sigma_thick),
                            ("thin", s.n_thin, s.sigma_thin)):
            if n:
                rows.append({"set": s.label, "plate": typ, "sigma_MPa": sig / 1e6,
                             "yield_factor_of_safety": sy / sig,
                             "endurance_factor_of_safety": se / sig,
                             "delta_m": p.R * s.theta, "delta_over_l": p.R * s.theta / p.l})
    df = pd.DataFrame(rows)
    out.table("plate_stress", df, caption=(
        "Bending stress amplitude of the plates (all deflect by delta = R Theta), against the "
        f"ASSUMED yield {sy / 1e6:g} MPa and endurance limit {se / 1e6:g} MPa (not from the "
        f"source). {amplitude_label(p)}."), show=False)
    fig, ax = new_figure(figsize=(8.0, 4.0))
    labels = [s.label for s in res.sets]
    x = {lab: i for i, lab in enumerate(labels)}
    for typ, mk, col in (("thick", "o", "C0"), ("thin", "s", "C1")):
        sub = df[df["plate"] == typ]
        ax.semilogy([x[v] for v in sub["set"]], sub["sigma_MPa"], mk, color=col,
                    label=f"{typ} plate")
    ax.axhline(sy / 1e6, color="red", lw=1, label=f"yield {sy / 1e6:g} MPa (assumed)")
    ax.axhline(se / 1e6, color="red", lw=1, ls="--",
               label=f"endurance limit {se / 1e6:g} MPa (assumed)")
    ax.set_xticks(range(len(labels)), labels, rotation=90)
    ax.set_xlabel("plate set n_thick+n_thin")
    ax.set_ylabel("bending stress amplitude (MPa)")
    ax.legend(fontsize="small", loc="upper left")
    out.figure("plate_stress", fig, caption=(
        "Plate bending stress at the steady amplitude of every set (log scale) against assumed "
        "mild-steel yield and endurance limits."), data=["plate_stress"])
    # first yield and endurance angles
    r = out.results
    thick_y = plates.deflection_at_stress(sy, p.E, p.t1, p.l, p.boundary)
    thin_y = plates.deflection_at_stress(sy, p.E, p.t2, p.l, p.boundary)
    thick_e = plates.deflection_at_stress(se, p.E, p.t1, p.l, p.boundary)
    r["stress"] = {
        "chosen_thick_MPa": chosen.sigma_thick / 1e6, "chosen_thin_MPa": chosen.sigma_thin / 1e6,
        "original_thick_MPa": confs["original"].sigma_thick / 1e6,
        "yield_MPa": sy / 1e6, "endurance_MPa": se / 1e6,
        "fos_yield_chosen": sy / chosen.stress_max,
        "delta_chosen_m": p.R * chosen.theta, "delta_over_l_chosen": p.R * chosen.theta / p.l,
        "thick_yield_delta_m": thick_y, "thick_yield_theta_rad": thick_y / p.R,
        "thin_yield_delta_m": thin_y, "thin_yield_theta_rad": thin_y / p.R,
        "thick_endurance_theta_rad": thick_e / p.R,
        "cycles_per_hour": 3600 * p.f, "hours_to_1e6_cycles": 1e6 / (3600 * p.f),
        "n_sets_below_yield": int(sum(s.stress_max <= sy for s in res.sets)),
    }


# ---------------------------------------------------------------------------- robustness


def robustness(out, cfg, p, s) -> None:
    """Elasticities of Theta, tolerance cases and the loads that use up the margin."""
    from vibreport.plotting import new_figure

    asm = cfg["assumed_not_from_source"]
    step = asm["robustness_step"]
    tol = asm["thickness_tolerance_m"]
    rows = []
    for field, label in SENSITIVITY_INPUTS:
        x = getattr(p, field)
        lo = theta_of(replace(p, **{field: x * (1 - step)}), s.n_thick, s.n_thin)
        hi = theta_of(replace(p, **{field: x * (1 + step)}), s.n_thick, s.n_thin)
        rows.append({"input": label, "case": f"+-{100 * step:g} %",
                     "elasticity": elasticity(p, field, s.n_thick, s.n_thin),
                     "theta_low_rad": lo, "theta_high_rad": hi,
                     "within_limit_both": bool(max(lo, hi) <= p.theta_max)})
    th_thinner = theta_of(replace(p, t1=p.t1 - tol, t2=p.t2 - tol), s.n_thick, s.n_thin)
    th_thicker = theta_of(replace(p, t1=p.t1 + tol, t2=p.t2 + tol), s.n_thick, s.n_thin)
    rows.append({"input": "both plate thicknesses", "case": f"+-{tol * 1e3:g} mm (assumed)",
                 "elasticity": float("nan"), "theta_low_rad": th_thinner,
                 "theta_high_rad": th_thicker,
                 "within_limit_both": bool(max(th_thinner, th_thicker) <= p.theta_max)})
    df = pd.DataFrame(rows)
    out.table("sensitivity", df, caption=(
        f"Robustness of the chosen set {s.label}: elasticity d ln Theta / d ln x, Theta at "
        f"+-{100 * step:g} % of each input (low = input decreased) and at the assumed plate "
        f"thickness tolerance. Steady Theta = {s.theta:.5g} rad, limit {p.theta_max:g} rad."),
        show=True)
    fig, ax = new_figure(figsize=(7.0, 4.2))
    order = df.iloc[::-1].reset_index(drop=True)
    y = np.arange(len(order))
    for i, row in order.iterrows():
        a, b = row["theta_low_rad"], row["theta_high_rad"]
        ax.barh(y[i], b - s.theta, left=s.theta, color="C0", height=0.6)
        ax.barh(y[i], a - s.theta, left=s.theta, color="C1", height=0.6)
    ax.axvline(s.theta, color="k", lw=0.8, label=f"Theta {s.label} = {s.theta:.4f} rad")
    ax.axvline(p.theta_max, color="red", lw=1, label=f"limit {p.theta_max:g} rad")
    ax.set_yticks(y, [f"{a} ({c})" for a, c in zip(order["input"], order["case"], strict=True)],
                  fontsize="small")
    ax.set_xlabel("steady amplitude Theta (rad)")
    from matplotlib.patches import Patch

    handles, _ = ax.get_legend_handles_labels()
    handles += [Patch(color="C1", label="input decreased"), Patch(color="C0", label="input increased")]
    fig.legend(handles=handles, fontsize="x-small", loc="outside lower center", ncols=2)
    out.figure("sensitivity", fig, caption=(
        f"Tornado chart: Theta of the chosen set {s.label} for +-{100 * step:g} % in each input "
        f"and for the assumed +-{tol * 1e3:g} mm thickness tolerance."), data=["sensitivity"])
    f_lim = drive_frequency_at_limit(p, s)
    m_lim = added_mass_at_limit(p, s)
    out.results["robustness"] = {
        "set": s.label, "elasticities": {lab: e for lab, e in zip(df["input"], df["elasticity"],
                                                                   strict=True) if math.isfinite(e)},
        "tol_mm": tol * 1e3, "theta_tol_low_rad": th_thicker, "theta_tol_high_rad": th_thinner,
        "f_at_limit_Hz": f_lim, "f_at_limit_rel": f_lim / p.f - 1,
        "added_mass_at_limit_kg": m_lim,
    }


def variants(out, cfg, p, confs) -> None:
    """The search under the source's ambiguities (labelled variants, spec 5.3)."""
    asm = cfg["assumed_not_from_source"]
    other_kind = "force" if p.amplitude_kind == "moment" else "moment"
    other_bc = "fixed_guided" if p.boundary == "cantilever" else "cantilever"
    base_cv = cfg["air_damping"]["formula"]
    alt_omega = 2 * math.pi * asm["drive_frequency_alt_Hz"]
    alt_c = air_damping_variants(cfg, alt_omega)[base_cv]
    cases = [
        ("as configured", p),
        (f"amplitude read as {other_kind}", replace(p, amplitude_kind=other_kind)),
        (f"plates {other_bc}", replace(p, boundary=other_bc)),
        (f"drive {asm['drive_frequency_alt_Hz']:g} Hz", replace(p, f=asm["drive_frequency_alt_Hz"],
                                                                c_air=alt_c)),
    ]
    rows = []
    summary = {}
    keys = ("configured", "amplitude", "boundary", "frequency")
    for key, (label, q) in zip(keys, cases, strict=True):
        rs = search(q, cfg["search"]["n_thick"], cfg["search"]["n_thin"],
                    design_margin=asm["design_margin"],
                    include_above_resonance=cfg["search"]["report_above_resonance"])
        o = evaluate(q, confs["original"].n_thick, confs["original"].n_thin)
        d = evaluate(q, confs["redesign"].n_thick, confs["redesign"].n_thin)
        row = {"variant": label, "amplitude_kind": q.amplitude_kind, "M0_N_m": q.M0,
               "boundary_condition": q.boundary, "frequency_Hz": q.f,
               "theta_original_rad": o.theta, "beta_original": o.beta,
               "theta_redesign_rad": d.theta, "beta_redesign": d.beta,
               "best_set": rs.best.label if rs.best else "none",
               "theta_best_rad": rs.best.theta if rs.best else float("nan"),
               "beta_best": rs.best.beta if rs.best else float("nan"),
               "best_below_resonance": rs.best_below.label if rs.best_below else "none",
               "theta_best_below_rad": rs.best_below.theta if rs.best_below else float("nan"),
               "redesign_is_best": bool(rs.best and rs.best.label == d.label)}
        rows.append(row)
        summary[key] = row
        if label.startswith("amplitude read as"):
            df_other = configurations_frame(q, rs, {n: evaluate(q, c.n_thick, c.n_thin)
                                                    for n, c in confs.items()},
                                            cfg["search"]["resonance_band_fraction"],
                                            asm["design_margin"])
            out.table(f"configurations_{other_kind}_reading", df_other, caption=(
                f"The plate-set search under the {other_kind} reading of the source's F0 "
                f"(sensitivity case; {amplitude_label(q)})."), show=False)
    out.table("variants", pd.DataFrame(rows), caption=(
        "The search under the source's ambiguities, one labelled variant per row (each row "
        "states its own amplitude reading and M0; the rows are separate models, not to be "
        "combined)."), show=True)
    out.results["variants"] = summary
    out.results["other_reading_table"] = f"configurations_{other_kind}_reading"


def plausibility(r, p, s, x_code: float) -> None:
    """Rim velocity and acceleration of the chosen set, and what the gap limit implies."""
    r["plausibility"] = {
        "rim_travel_at_limit_m": p.R * p.theta_max,
        "rim_velocity_m_s": p.R * s.theta * p.omega,
        "rim_acceleration_g": p.R * s.theta * p.omega**2 / G0,
        "limit_acceleration_g": p.R * p.theta_max * p.omega**2 / G0,
        "mass_controlled_theta_rad": p.M0 / (p.I_O * p.omega**2),
        "theta_from_code_x_rad": x_code / p.R,
        "x_code_m": x_code,
    }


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
    # C3: integration started on the particular solution stays on it
    t3 = t[-1]
    sol = integrate_eom(p, d.k_eq, p.c_air, [d.theta, 0.0], t3)
    tt = np.linspace(0.0, t3, 2001)
    dev = np.abs(sol.sol(tt)[0] - d.theta_air * np.cos(p.omega * tt - d.phase_air)).max()
    out.check("C3.on_particular", f"DOP853 (rtol 1e-12) from theta = Theta, theta' = 0 ({d.label}) "
              "stays on Theta_d cos(omega t - phi): max deviation, rad", 0.0, dev, 1e-9)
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
    # C8: convexity of the displacement share (spec 4.1)
    if o.n_thick >= 3 and not o.above_resonance:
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
    # C10: every air-damping variant negligible at the redesign (spec C10); over all sets the
    # Stokes estimate of the softest set reaches about 1.7e-6, still without effect
    zmax = max(sdof.damping_ratio(p.I_O, c, d.k_eq)
               for c in air_damping_variants(cfg, p.omega).values())
    out.check("C10.air_negligible", f"largest air-damping ratio of the three formulas at "
              f"{d.label} is below 1e-6", 0.0, zmax, 1e-6)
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
