"""tuned_mass_dampers inputs: the config section parsed and checked once.

:func:`parse` turns the raw ``tuned_mass_dampers`` section into the frozen
:class:`Inputs` (field names = config keys) or raises
:class:`~vibreport.config.ConfigError` with the full key path. Besides the
ranges it checks that no friction damper is locked at every level and that the
Monte Carlo's estimated cost (:func:`estimate_cost`, in sample-steps) is within
``simulation.max_sample_steps``. The light :class:`System` (primary structure +
TMD mass, numpy only) and the time grids live here because the cost estimate and
the lock-up check need them. No scipy, numba, matplotlib or pandas.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from enum import StrEnum
from typing import Any

import numpy as np

from vibreport.config import ConfigError, Cost, check_costs

P = "tuned_mass_dampers"  #: key-path prefix of error messages
MG = 1e-3  #: milli-g in units of g
CALIBRATIONS = ("sample_max", "gaussian")
CASES = ("fig4", "fig6")
#: building-frequency errors of the robustness runs (TMD unchanged)
DETUNING = (-0.05, 0.05)
SCANS = {"fig4_C": ("fig4", "v2"), "fig6_C": ("fig6", "v2"), "fig6_Fr": ("fig6", "friction")}


class Normalisation(StrEnum):
    """How a config ``zeta2`` is read: ``c/(2 m Omega_O)`` (primary, source) or ``c/(2 m omega_O)``."""

    PRIMARY = "primary"
    OWN = "own"


class Calibration(StrEnum):
    SAMPLE_MAX = "sample_max"
    GAUSSIAN = "gaussian"


class DamperType(StrEnum):
    LINEAR = "linear"
    V2 = "V2"
    FRICTION = "friction"


class Axis(StrEnum):
    LOG = "log"
    LINEAR = "linear"


# --------------------------------------------------------------------------- sections


@dataclass(frozen=True)
class Constants:
    g_n: float  #: m/s^2
    peak_factor: float  #: Gaussian peak factor of a 30-min record
    zeta2_normalisation: Normalisation
    zeta_e_with_zeta1: bool


@dataclass(frozen=True)
class Fig2:
    mu: float
    zeta1: float
    f_min: float
    f_max: float
    n_f: int
    zeta2_values: tuple[float, ...]


@dataclass(frozen=True)
class Fig3:
    mu_values: tuple[float, ...]
    zeta2_min: float
    zeta2_max: float
    n_zeta2: int
    zeta2_axis: Axis


@dataclass(frozen=True)
class LinearCharts:
    fig2: Fig2
    fig3: Fig3
    optimum_mu_values: tuple[float, ...]


@dataclass(frozen=True)
class ExampleV2:
    """Source Section 3 (250 t V^2 TMD, Fig. 4)."""

    m_kg: float
    mu: float
    zeta1: float
    fO_Hz: float
    aref_design_mg: float
    aref_10yr_mg: float
    aref_1000yr_mg: float
    f: float
    zeta2_design: float
    aref_levels_mg: tuple[float, ...]


@dataclass(frozen=True)
class UTube:
    rho_w: float
    gamma_w: float
    D_m: float
    W_m: float
    L_m: float
    B_m: float
    H_m: float
    sealed_reservoirs: int
    L_over_Le: float
    K_a_Pa: float
    free_space_m: float
    hole_d_m: float
    hole_pitch_m: float
    contraction_coeff: float


@dataclass(frozen=True)
class BuildingUTube:
    """Source Section 4 (0.20 Hz building with a U-tube damper, Fig. 6)."""

    fO_Hz: float
    zeta1: float
    height_m: float
    plan_m: tuple[float, float]
    bulk_density_kg_m3: float
    mode_exponent: float  #: derived from ``M = m/mu`` when the config says ``auto``
    mu: float
    m_kg: float
    aref_10yr_mg: float
    a_max_mg: float
    a_design_target_mg: float
    aref_1000yr_mg: float
    f: float
    utube: UTube
    aref_levels_mg: tuple[float, ...]
    linearized_points_mg: tuple[float, ...]


@dataclass(frozen=True)
class DamperInput:
    """One configured damper; exactly the parameter of its ``type`` is set."""

    type: DamperType
    f: float
    zeta2: float | None = None  #: linear, in the configured normalisation
    C: float | None = None  #: V^2, N/(m/s)^2
    Fr: float | None = None  #: friction, N


@dataclass(frozen=True)
class Case:
    system: str  #: ``example_v2_250t`` or ``building_utube``
    dampers: tuple[DamperInput, ...]


@dataclass(frozen=True)
class Scan:
    aref_mg: float
    values: tuple[float, ...]


@dataclass(frozen=True)
class Simulation:
    record_s: float
    warmup_s: float
    dt_per_period: int
    n_samples: int
    batch_size: int
    seed: int
    force_band_over_OmegaO: tuple[float, float]
    calibration: Calibration
    run_both_calibrations: bool
    max_sample_steps: float
    dt_halving_check_samples: int
    n_shards: int  #: shard jobs per Monte Carlo task (:mod:`.shards`); results do not depend on it
    cases: dict[str, Case]
    optimisation_scans: dict[str, Scan]  #: values include the configured damper's parameter


@dataclass(frozen=True)
class Inputs:
    constants: Constants
    linear_charts: LinearCharts
    example_v2_250t: ExampleV2
    building_utube: BuildingUTube
    simulation: Simulation

    def section(self, name: str) -> ExampleV2 | BuildingUTube:
        """The system section a case names (``example_v2_250t`` / ``building_utube``)."""
        return {"example_v2_250t": self.example_v2_250t,
                "building_utube": self.building_utube}[name]


# --------------------------------------------------------------------------- system, grids


@dataclass(frozen=True)
class System:
    """Primary + TMD mass of one source example (SI).

    ``m, mu, M``: TMD mass (kg), mass ratio, generalised primary mass ``m/mu`` (kg);
    ``zeta1, fO``: primary damping ratio and frequency (Hz); ``g_n, g_p``: gravity
    (m/s^2) and Gaussian peak factor; ``zeta1_in_zeta_e``: exact ``zeta_e`` with
    ``zeta1`` (else ``zeta1 = 0`` as the source); ``normalisation``: how config
    ``zeta2`` values are read.
    """

    name: str
    m: float
    mu: float
    M: float
    zeta1: float
    fO: float
    g_n: float
    g_p: float
    zeta1_in_zeta_e: bool
    normalisation: Normalisation

    @property
    def Omega(self) -> float:
        """Primary circular frequency, rad/s."""
        return 2 * np.pi * self.fO

    @property
    def K(self) -> float:
        return self.M * self.Omega**2

    @property
    def C(self) -> float:
        return 2 * self.zeta1 * self.M * self.Omega

    def k_tmd(self, f: float) -> float:
        """TMD stiffness for the tuning ratio ``f``, N/m."""
        return self.m * (f * self.Omega) ** 2

    def response_ratio(self, zeta_e: float) -> float:
        """Response ratio ``a_hat/a_ref = sqrt(zeta1/(zeta1 + zeta_e))``; the reduction is 1 - it."""
        return float(np.sqrt(self.zeta1 / (self.zeta1 + zeta_e)))

    def sigma1_ref(self, aref_mg) -> np.ndarray:
        """rms primary displacement without TMD for a reference peak ``a_ref`` (m)."""
        return np.asarray(aref_mg) * MG * self.g_n / (self.g_p * self.Omega**2)

    def to_mg(self, x_peak) -> np.ndarray:
        """Pseudo-acceleration ``Omega_O^2 x`` of a displacement, milli-g."""
        return np.asarray(x_peak) * self.Omega**2 / (self.g_n * MG)


def system_of(inp: Inputs, name: str) -> System:
    """The :class:`System` of section ``name`` (example_v2_250t / building_utube)."""
    sec, const = inp.section(name), inp.constants
    return System(name=name, m=sec.m_kg, mu=sec.mu, M=sec.m_kg / sec.mu, zeta1=sec.zeta1,
                  fO=sec.fO_Hz, g_n=const.g_n, g_p=const.peak_factor,
                  zeta1_in_zeta_e=const.zeta_e_with_zeta1,
                  normalisation=const.zeta2_normalisation)


def friction_lock_mg(sys: System, f: float, Fr: float) -> float:
    """Level below which the linearised friction TMD has no slipping solution, milli-g.

    As ``sigma_r -> 0``, ``R -> sigma_r/(2 sqrt(1+mu) B_f)`` with
    ``B_f = F_r f/(sqrt(2 pi) k)``: slipping needs ``sigma1_ref > 2 sqrt(1+mu) B_f``.
    """
    B_f = Fr * f / (np.sqrt(2 * np.pi) * sys.k_tmd(f))
    s1 = 2 * np.sqrt(1 + sys.mu) * B_f
    return float(s1 * sys.g_p * sys.Omega**2 / (sys.g_n * MG))


@dataclass(frozen=True)
class Grid:
    """Time grid of one case: ``n_steps`` steps of ``dt`` s, ``n_warm`` discarded."""

    dt: float
    n_steps: int
    n_warm: int

    def halved(self) -> Grid:
        return Grid(self.dt / 2, 2 * self.n_steps, 2 * self.n_warm)


def case_grid(sim: Simulation, sys: System) -> Grid:
    """``dt = T_O/dt_per_period``; period ``warmup + record`` (exactly ``n_steps dt``)."""
    dt_nom = 1.0 / (sys.fO * sim.dt_per_period)
    period = sim.warmup_s + sim.record_s
    n_steps = round(period / dt_nom)
    dt = period / n_steps
    return Grid(dt, n_steps, round(sim.warmup_s / dt))


def calibrations(sim: Simulation) -> tuple[str, ...]:
    """Calibrations to run: the figure basis first, the other one if asked."""
    first = str(sim.calibration)
    other = [c for c in CALIBRATIONS if c != first]
    return (first, *other) if sim.run_both_calibrations else (first,)


def named_levels(sec: ExampleV2 | BuildingUTube) -> tuple[float, ...]:
    """The reference levels a section names (design, 10-year, 1000-year), milli-g."""
    names = ("aref_design_mg", "aref_10yr_mg", "aref_1000yr_mg")
    return tuple(float(getattr(sec, n)) for n in names if hasattr(sec, n))


def case_levels(inp: Inputs, case: str) -> list[float]:
    """Simulated levels of a case: the listed ``aref_levels_mg`` plus the named levels.

    The design, 10-year and 1000-year levels are always simulated, whether or not the
    user lists them (the claims and the decision are read at them).
    """
    sec = inp.section(inp.simulation.cases[case].system)
    return sorted({float(a) for a in sec.aref_levels_mg} | set(named_levels(sec)))


def total_mass(sec: BuildingUTube) -> float:
    """Building mass ``height x plan x bulk density``, kg."""
    return sec.height_m * sec.plan_m[0] * sec.plan_m[1] * sec.bulk_density_kg_m3


def estimate_cost(inp: Inputs) -> dict[str, int]:
    """Sample-steps of every part of the Monte Carlo (before running it)."""
    sim = inp.simulation
    n, n_cal = sim.n_samples, len(calibrations(sim))
    cost: dict[str, int] = {}
    for case in CASES:
        c = sim.cases[case]
        g = case_grid(sim, system_of(inp, c.system))
        n_lev = len(case_levels(inp, case))
        lanes = n  # no TMD, unit force
        for d in c.dampers:
            lanes += n if d.type == "linear" else n * n_lev * n_cal
        cost[case] = lanes * g.n_steps
    for name, (case, _) in SCANS.items():
        g = case_grid(sim, system_of(inp, sim.cases[case].system))
        cost[name] = len(sim.optimisation_scans[name].values) * n * n_cal * g.n_steps
    sys6 = system_of(inp, sim.cases["fig6"].system)
    if any(d.type == "V2" for d in sim.cases["fig6"].dampers):
        # robustness (:func:`.robustness.simulate_variants`): per detuned building a no-TMD
        # and a V^2 run on its own grid, and the printed U-tube on the nominal grid
        cost["robustness"] = n * case_grid(sim, sys6).n_steps + sum(
            2 * n * case_grid(sim, replace(sys6, fO=sys6.fO * (1 + d))).n_steps
            for d in DETUNING)
    nh = sim.dt_halving_check_samples
    n_nonlin = sum(d.type != "linear" for d in sim.cases["fig6"].dampers)
    cost["dt_halving"] = n_nonlin * 2 * min(nh, n) * (1 + 2) * case_grid(sim, sys6).n_steps
    return cost


# --------------------------------------------------------------------------- parse


def _need(cond: bool, key: str, value, allowed: str) -> None:
    if not cond:
        raise ConfigError(f"{P}.{key}", value, allowed)


def _floats(values) -> tuple[float, ...]:
    return tuple(float(v) for v in values)


def _build(cfg: dict[str, Any]) -> Inputs:
    const, lc, e3, e4, sim = (cfg[k] for k in ("constants", "linear_charts", "example_v2_250t",
                                               "building_utube", "simulation"))
    c2, c3, u = lc["fig2"], lc["fig3"], e4["utube"]

    def damper(d: dict[str, Any]) -> DamperInput:
        opt = {k: float(d[k]) for k in ("zeta2", "C", "Fr") if k in d}
        return DamperInput(DamperType(d["type"]), float(d["f"]), **opt)

    return Inputs(
        constants=Constants(float(const["g_n"]), float(const["peak_factor"]),
                            Normalisation(const["zeta2_normalisation"]),
                            bool(const["zeta_e_with_zeta1"])),
        linear_charts=LinearCharts(
            Fig2(float(c2["mu"]), float(c2["zeta1"]), float(c2["f_min"]), float(c2["f_max"]),
                 int(c2["n_f"]), _floats(c2["zeta2_values"])),
            Fig3(_floats(c3["mu_values"]), float(c3["zeta2_min"]), float(c3["zeta2_max"]),
                 int(c3["n_zeta2"]), Axis(c3["zeta2_axis"])),
            _floats(lc["optimum_mu_values"])),
        example_v2_250t=ExampleV2(**{k: float(e3[k]) for k in (
            "m_kg", "mu", "zeta1", "fO_Hz", "aref_design_mg", "aref_10yr_mg", "aref_1000yr_mg",
            "f", "zeta2_design")}, aref_levels_mg=_floats(e3["aref_levels_mg"])),
        building_utube=BuildingUTube(
            **{k: float(e4[k]) for k in (
                "fO_Hz", "zeta1", "height_m", "bulk_density_kg_m3", "mu",
                "m_kg", "aref_10yr_mg", "a_max_mg", "a_design_target_mg", "aref_1000yr_mg",
                "f")},
            mode_exponent=_mode_exponent(e4),
            plan_m=(float(e4["plan_m"][0]), float(e4["plan_m"][1])),
            utube=UTube(**{k: (int(v) if k == "sealed_reservoirs" else float(v))
                           for k, v in u.items()}),
            aref_levels_mg=_floats(e4["aref_levels_mg"]),
            linearized_points_mg=_floats(e4["linearized_points_mg"])),
        simulation=Simulation(
            record_s=float(sim["record_s"]), warmup_s=float(sim["warmup_s"]),
            dt_per_period=int(sim["dt_per_period"]), n_samples=int(sim["n_samples"]),
            batch_size=int(sim["batch_size"]), seed=int(sim["seed"]),
            force_band_over_OmegaO=(float(sim["force_band_over_OmegaO"][0]),
                                    float(sim["force_band_over_OmegaO"][1])),
            calibration=Calibration(sim["calibration"]),
            run_both_calibrations=bool(sim["run_both_calibrations"]),
            max_sample_steps=float(sim["max_sample_steps"]),
            dt_halving_check_samples=int(sim["dt_halving_check_samples"]),
            n_shards=int(sim["n_shards"]),
            cases={name: Case(c["system"], tuple(damper(d) for d in c["dampers"]))
                   for name, c in sim["cases"].items()},
            optimisation_scans={name: Scan(float(s["aref_mg"]), _scan_values(sim, name, s))
                                for name, s in sim["optimisation_scans"].items()}),
    )


def _scan_values(sim: dict[str, Any], name: str, scan: dict[str, Any]) -> tuple[float, ...]:
    """A scan's values plus the configured damper's own parameter (the claims read it there)."""
    case, kind = SCANS[name]
    law, par = {"v2": ("V2", "C"), "friction": ("friction", "Fr")}[kind]
    own = [float(d[par]) for d in sim["cases"][case]["dampers"] if d["type"] == law]
    return tuple(sorted({float(v) for v in scan["values"]} | set(own)))


def _mode_exponent(e4: dict[str, Any]) -> float:
    """beta of ``phi = (z/H)^beta``: ``auto`` gives the beta for which ``M_total/(2 beta + 1)``
    is the generalised mass ``m/mu``."""
    if e4["mode_exponent"] == "auto":
        M_total = e4["height_m"] * e4["plan_m"][0] * e4["plan_m"][1] * e4["bulk_density_kg_m3"]
        return float((M_total * e4["mu"] / e4["m_kg"] - 1) / 2)
    return float(e4["mode_exponent"])


def _check_generalised_mass(e4: dict[str, Any]) -> None:
    """``m/mu`` must be a generalised mass the building can have; a set beta must give it."""
    key = "building_utube"
    M = e4["m_kg"] / e4["mu"]
    M_total = e4["height_m"] * e4["plan_m"][0] * e4["plan_m"][1] * e4["bulk_density_kg_m3"]
    _need(M <= M_total, f"{key}.mu", e4["mu"],
          f"the generalised mass m/mu = {M:.4g} kg exceeds the building mass "
          f"{M_total:.4g} kg (height x plan x bulk density); use mu >= "
          f"{e4['m_kg'] / M_total:.4g}")
    beta = e4["mode_exponent"]
    if beta != "auto":
        M_beta = M_total / (2 * beta + 1)
        _need(abs(M_beta / M - 1) <= 1e-3, f"{key}.mode_exponent", beta,
              f"gives the generalised mass M_total/(2 beta + 1) = {M_beta:.4g} kg, not "
              f"m/mu = {M:.4g} kg; use mode_exponent: auto (beta = "
              f"{(M_total / M - 1) / 2:.4g}) or mu = {e4['m_kg'] * (2 * beta + 1) / M_total:.4g}")


#: an optimum (Fig. 3 rows, optimum_mu_values) costs about as much as this many chart points
OPTIMUM_POINTS = 2000


def chart_costs(cfg: dict[str, Any]) -> list[Cost]:
    """Cost estimate of the chart sizes (the Monte Carlo has :func:`estimate_cost`).

    Chart points: Fig. 2 ``n_f`` x curves, Fig. 3 ``n_zeta2`` x curves, and one
    optimisation per ``optimum_mu_values`` entry, counted as
    :data:`OPTIMUM_POINTS` points each (20 000 entries took 115 s); the curve
    lists are short by the schema (maxItems).
    """
    lc = cfg["linear_charts"]
    f2, f3 = lc["fig2"], lc["fig3"]
    return [
        Cost(f"{P}.linear_charts.fig2.n_f", f2["n_f"], f2["n_f"] * len(f2["zeta2_values"])),
        Cost(f"{P}.linear_charts.fig3.n_zeta2", f3["n_zeta2"],
             f3["n_zeta2"] * len(f3["mu_values"]) + OPTIMUM_POINTS * len(f3["mu_values"])),
        Cost(f"{P}.linear_charts.optimum_mu_values", lc["optimum_mu_values"],
             OPTIMUM_POINTS * len(lc["optimum_mu_values"])),
    ]


def parse(cfg: dict[str, Any]) -> Inputs:
    """The typed inputs of a ``tuned_mass_dampers`` section; :class:`ConfigError` if unusable.

    Refused (naming the key path): ``mu <= 0``, negative damping, empty ranges, a
    force band above the Nyquist frequency, a damper without its parameter, a
    friction force that locks the TMD (no slip) at every level, ``n_samples < 2``
    and a Monte Carlo whose estimated cost exceeds ``simulation.max_sample_steps``
    (with the estimate and the largest ``n_samples`` allowed).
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
              "must be > 0 (the response ratio sqrt(zeta1/(zeta1 + zeta_e)) needs primary damping)")
        _need(sec["m_kg"] > 0, f"{name}.m_kg", sec["m_kg"], "must be > 0")
    _check_generalised_mass(cfg["building_utube"])
    _need(cfg["example_v2_250t"]["zeta2_design"] > 0, "example_v2_250t.zeta2_design",
          cfg["example_v2_250t"]["zeta2_design"], "must be > 0")
    sim = cfg["simulation"]
    _need(sim["n_samples"] >= 2, "simulation.n_samples", sim["n_samples"],
          "must be >= 2 (a confidence interval needs two samples)")
    _need(sim["batch_size"] <= sim["n_samples"], "simulation.batch_size", sim["batch_size"],
          f"must be <= n_samples = {sim['n_samples']}")
    _need(1 <= sim["n_shards"] <= sim["n_samples"], "simulation.n_shards", sim["n_shards"],
          f"must be between 1 and n_samples = {sim['n_samples']}")
    _need(sim["record_s"] > 0, "simulation.record_s", sim["record_s"], "must be > 0")
    lo, hi = sim["force_band_over_OmegaO"]
    _need(0 <= lo < hi, "simulation.force_band_over_OmegaO", [lo, hi], "must be 0 <= lo < hi")
    _need(hi < sim["dt_per_period"] / 2, "simulation.force_band_over_OmegaO", [lo, hi],
          f"hi must be below the Nyquist limit dt_per_period/2 = {sim['dt_per_period'] / 2:g}")
    need_param = {"linear": "zeta2", "V2": "C", "friction": "Fr"}
    for case in CASES:
        types = [d["type"] for d in sim["cases"][case]["dampers"]]
        for i, t in enumerate(types):
            _need(t not in types[:i], f"simulation.cases.{case}.dampers[{i}].type", t,
                  f"a second {t} damper in {case}; each damper type at most once per case")
        for i, d in enumerate(sim["cases"][case]["dampers"]):
            key = f"simulation.cases.{case}.dampers[{i}]"
            par = need_param[d["type"]]
            _need(par in d, key, d, f"a {d['type']} damper needs the key {par}")
            _need(d[par] > 0, f"{key}.{par}", d[par], "must be > 0")
    inp = _build(cfg)
    for case in CASES:
        c = sim["cases"][case]
        sys = system_of(inp, c["system"])
        levels = case_levels(inp, case)
        for i, d in enumerate(c["dampers"]):
            if d["type"] == "friction":
                key = f"simulation.cases.{case}.dampers[{i}]"
                lock = friction_lock_mg(sys, d["f"], d["Fr"])
                _need(lock < max(levels), f"{key}.Fr", d["Fr"],
                      f"no slip: this friction force locks the TMD at every level up to "
                      f"{max(levels):g} milli-g (slip needs a_ref > {lock:.3g} milli-g); "
                      f"use F_r < {d['Fr'] * max(levels) / lock:.4g} N")
    scan = sim["optimisation_scans"]["fig6_Fr"]
    sys6 = system_of(inp, sim["cases"]["fig6"]["system"])
    fr6 = [d for d in sim["cases"]["fig6"]["dampers"] if d["type"] == "friction"]
    f6 = fr6[0]["f"] if fr6 else 1 / (1 + sys6.mu)  # as simulation._scan_f
    for i, v in enumerate(scan["values"]):
        lock = friction_lock_mg(sys6, f6, v)
        _need(lock < scan["aref_mg"], f"simulation.optimisation_scans.fig6_Fr.values[{i}]", v,
              f"no slip: locks the TMD at a_ref = {scan['aref_mg']:g} milli-g "
              f"(slip needs a_ref > {lock:.3g} milli-g)")
    check_costs(chart_costs(cfg), cfg["budget"]["max_points"], f"{P}.budget.max_points",
                what="points")
    cost = estimate_cost(inp)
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
    return inp
