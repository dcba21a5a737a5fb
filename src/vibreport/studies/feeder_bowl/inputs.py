"""feeder_bowl inputs: the config section parsed and checked once.

:func:`parse` turns the raw ``feeder_bowl`` section into the frozen
:class:`Inputs` (field names = config keys, option strings as enums) or raises
:class:`~vibreport.config.ConfigError` naming the full key path, e.g.
``feeder_bowl.plates.types.thick.thickness_m``. Imports no numpy, scipy, numba,
matplotlib or pandas. Every size a user can set (the plate sets searched,
``frf.n_points``, ``time_response.n_points`` and ``t_step_s``) has a share of the
cost estimate :func:`costs`, checked against ``budget.max_points``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum
from typing import Any

from vibreport.config import ConfigError, Cost, check_costs
from vibreport.study import get_path

STUDY_ID = "feeder_bowl"
PLATE_TYPES = ("thick", "thin")


class InertiaModel(StrEnum):
    SOLID_DISC = "solid_disc"  #: I_O = 0.5 m R^2 (source eq. 6)
    THIN_RING = "thin_ring"  #: I_O = m R^2


class Boundary(StrEnum):
    CANTILEVER = "cantilever"  #: k = 3 E I / l^3 (source)
    FIXED_GUIDED = "fixed_guided"  #: k = 12 E I / l^3


class AmplitudeKind(StrEnum):
    MOMENT = "moment"  #: M0 = amplitude (as the code)
    FORCE = "force"  #: M0 = amplitude * radius


class Waveform(StrEnum):
    SIN = "sin"
    COS = "cos"


class AirFormula(StrEnum):
    SOURCE_CODE = "source_code"
    COUETTE = "couette"
    STOKES_LAYER = "stokes_layer"


@dataclass(frozen=True)
class Bowl:
    mass_kg: float
    radius_m: float
    diameter_m: float
    inertia_model: InertiaModel


@dataclass(frozen=True)
class PlateType:
    thickness_m: float
    inventory: int


@dataclass(frozen=True)
class Plates:
    material: str
    youngs_modulus_Pa: float
    length_m: float
    width_m: float
    boundary_condition: Boundary
    types: dict[str, PlateType]  #: ``thick`` and ``thin``


@dataclass(frozen=True)
class Configuration:
    n_thick: int
    n_thin: int


@dataclass(frozen=True)
class Excitation:
    frequency_Hz: float
    amplitude: float
    amplitude_kind: AmplitudeKind
    forcing_waveform: Waveform
    plotted_waveform: Waveform


@dataclass(frozen=True)
class AirDamping:
    viscosity_Pa_s: float
    d_m: float
    h_m: float
    l1_m: float
    formula: AirFormula


@dataclass(frozen=True)
class Constraint:
    theta_max_rad: float
    applies_to: str
    x_max_m_code: float


@dataclass(frozen=True)
class TimeResponse:
    t_start_s: float
    t_step_s: float
    n_points: int
    startup_t_end_s: float


@dataclass(frozen=True)
class Search:
    n_thick: tuple[int, int]  #: [min, max]
    n_thin: tuple[int, int]
    objective: str
    report_above_resonance: bool
    resonance_band_fraction: float


@dataclass(frozen=True)
class Frf:
    f_min_Hz: float
    f_max_Hz: float
    n_points: int


@dataclass(frozen=True)
class Assumed:
    """``assumed_not_from_source``: every value here is labelled assumed in the outputs."""

    yield_strength_Pa: float
    ultimate_strength_Pa: float
    endurance_limit_Pa: float
    zeta_structural: tuple[float, ...]
    zeta_frf: float
    zeta_startup: tuple[float, ...]
    air_density_kg_m3: float
    thickness_tolerance_m: float
    drive_frequency_alt_Hz: float
    design_margin: float
    robustness_step: float


@dataclass(frozen=True)
class Inputs:
    bowl: Bowl
    plates: Plates
    configurations: dict[str, Configuration]  #: original, one_removed, redesign
    excitation: Excitation
    air_damping: AirDamping
    constraint: Constraint
    time_response: TimeResponse
    search: Search
    frf: Frf
    assumed_not_from_source: Assumed


def _err(key: str, value: Any, allowed: str) -> ConfigError:
    return ConfigError(f"{STUDY_ID}.{key}", value, allowed)


def _check(cfg: dict[str, Any]) -> None:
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
        v = get_path(cfg, key)
        if isinstance(v, bool) or not isinstance(v, int | float) or not v > 0:
            raise _err(key, v, "must be a number > 0")
    inv = {}
    for t in PLATE_TYPES:
        key = f"plates.types.{t}.inventory"
        v = get_path(cfg, key)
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
    frf = dict(cfg["frf"])
    if frf["f_max_Hz"] == "auto":
        frf["f_max_Hz"] = auto_f_max(cfg)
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



def auto_f_max(cfg: dict[str, Any]) -> float:
    """``frf.f_max_Hz: auto``: 1.25 x the largest of the drive, the alternative drive and the
    natural frequency of the stiffest plate set the search covers, Hz."""
    pl, b = cfg["plates"], cfg["bowl"]
    c = 3.0 if pl["boundary_condition"] == "cantilever" else 12.0

    def k(t: float) -> float:
        return c * pl["youngs_modulus_Pa"] * pl["width_m"] * t**3 / 12.0 / pl["length_m"] ** 3

    n1, n2 = cfg["search"]["n_thick"][1], cfg["search"]["n_thin"][1]
    k_max = n1 * k(pl["types"]["thick"]["thickness_m"]) + n2 * k(pl["types"]["thin"]["thickness_m"])
    factor = 0.5 if b["inertia_model"] == "solid_disc" else 1.0
    f_n = math.sqrt(k_max / (factor * b["mass_kg"])) / (2 * math.pi)  # k_max R^2 / (f m R^2)
    return 1.25 * max(cfg["excitation"]["frequency_Hz"],
                      cfg["assumed_not_from_source"]["drive_frequency_alt_Hz"], f_n)


def costs(cfg: dict[str, Any]) -> list[Cost]:
    """Cost estimate of every size a user can set: grid points computed (and tabulated).

    Plate sets searched x (per-set work + structural dampings; the damping and
    start-up lists are short by the schema, maxItems), frequency-response
    points x curves, time-grid points x figure sets, start-up steps x 51 (the
    fine peak grid) x damping cases.
    """
    k = STUDY_ID
    sr, tr, fr = cfg["search"], cfg["time_response"], cfg["frf"]
    asm = cfg["assumed_not_from_source"]
    n_sets = ((sr["n_thick"][1] - sr["n_thick"][0] + 1)
              * (sr["n_thin"][1] - sr["n_thin"][0] + 1))
    n_named = len(cfg["configurations"])
    n_start = tr["startup_t_end_s"] / tr["t_step_s"] + 1  # the start-up grid starts at 0
    return [
        Cost(f"{k}.search.n_thick[1]", sr["n_thick"][1],
             n_sets * (100 + len(asm["zeta_structural"]))),
        Cost(f"{k}.frf.n_points", fr["n_points"], 2 * fr["n_points"] * (n_named + 4)),
        Cost(f"{k}.time_response.n_points", tr["n_points"], tr["n_points"] * (n_named + 4)),
        Cost(f"{k}.time_response.t_step_s", tr["t_step_s"],
             51 * n_start * (1 + len(asm["zeta_startup"])), "inverse"),
    ]


def parse(cfg: dict[str, Any]) -> Inputs:
    """The typed inputs of a ``feeder_bowl`` section; :class:`ConfigError` if unusable."""
    _check(cfg)
    check_costs(costs(cfg), cfg["budget"]["max_points"], f"{STUDY_ID}.budget.max_points",
                what="points")
    b, pl, ex, a = cfg["bowl"], cfg["plates"], cfg["excitation"], cfg["air_damping"]
    co, tr, se, fr = cfg["constraint"], cfg["time_response"], cfg["search"], cfg["frf"]
    asm = cfg["assumed_not_from_source"]
    return Inputs(
        bowl=Bowl(float(b["mass_kg"]), float(b["radius_m"]), float(b["diameter_m"]),
                  InertiaModel(b["inertia_model"])),
        plates=Plates(str(pl["material"]), float(pl["youngs_modulus_Pa"]),
                      float(pl["length_m"]), float(pl["width_m"]),
                      Boundary(pl["boundary_condition"]),
                      {t: PlateType(float(v["thickness_m"]), int(v["inventory"]))
                       for t, v in pl["types"].items()}),
        configurations={name: Configuration(int(c["n_thick"]), int(c["n_thin"]))
                        for name, c in cfg["configurations"].items()},
        excitation=Excitation(float(ex["frequency_Hz"]), float(ex["amplitude"]),
                              AmplitudeKind(ex["amplitude_kind"]),
                              Waveform(ex["forcing_waveform"]), Waveform(ex["plotted_waveform"])),
        air_damping=AirDamping(float(a["viscosity_Pa_s"]), float(a["d_m"]), float(a["h_m"]),
                               float(a["l1_m"]), AirFormula(a["formula"])),
        constraint=Constraint(float(co["theta_max_rad"]), str(co["applies_to"]),
                              float(co["x_max_m_code"])),
        time_response=TimeResponse(float(tr["t_start_s"]), float(tr["t_step_s"]),
                                   int(tr["n_points"]), float(tr["startup_t_end_s"])),
        search=Search((int(se["n_thick"][0]), int(se["n_thick"][1])),
                      (int(se["n_thin"][0]), int(se["n_thin"][1])), str(se["objective"]),
                      bool(se["report_above_resonance"]), float(se["resonance_band_fraction"])),
        frf=Frf(float(fr["f_min_Hz"]), float(fr["f_max_Hz"]) if fr["f_max_Hz"] != "auto"
                else auto_f_max(cfg), int(fr["n_points"])),
        assumed_not_from_source=Assumed(
            **{k: float(asm[k]) for k in (
                "yield_strength_Pa", "ultimate_strength_Pa", "endurance_limit_Pa", "zeta_frf",
                "air_density_kg_m3", "thickness_tolerance_m", "drive_frequency_alt_Hz",
                "design_margin", "robustness_step")},
            zeta_structural=tuple(float(z) for z in asm["zeta_structural"]),
            zeta_startup=tuple(float(z) for z in asm["zeta_startup"])),
    )
