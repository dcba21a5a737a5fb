"""The config section of ``bump_loads_and_sizing`` parsed and checked once (SI throughout).

``parse(cfg)`` returns :class:`Inputs` (frozen dataclasses, SI floats, numpy
arrays, enums) or raises :class:`vibreport.config.ConfigError` naming the full key
path. It also estimates the cost of every size a user can set (table levels, grid
cells, time steps, search candidates, bootstrap samples) against the ``budget``
keys. No scipy, numba, matplotlib or pandas here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from enum import StrEnum
from typing import Any

import numpy as np

from vibreport.config import ConfigError, Size, check_sizes

STUDY_ID = "bump_loads_and_sizing"


class Resolution(StrEnum):
    SIN = "sin"  #: the source: F_s = F_v / sin(beta)
    COS = "cos"  #: textbook: F_s = F_v / cos(beta)


class FitMethod(StrEnum):
    LOGLOG_FREE = "loglog_ols_free_exponent"  #: the source's fit (C_f = 0.764227)
    LS_FIXED = "ls_fixed_exponent"  #: least squares through the origin, b = n
    GEOMEAN_FIXED = "geometric_mean_fixed_exponent"  #: geometric mean of F_CFD/(C_d V^n)


class DamperChoice(StrEnum):
    AS_SOURCE = "as_source"  #: C_d from the printed 180.3 kN
    CORRECTED = "corrected_chain"  #: C_d from the corrected strut force


@dataclass(frozen=True)
class Vehicle:
    g: float
    g_source: float
    m_vehicle: float
    m_rider: float
    m_pillion: float
    share_vr: float
    share_p: float
    W_source: float
    m_source: float
    wheel_diameter: float
    r_gradual_source: float

    @property
    def r(self) -> float:
        return 0.5 * self.wheel_diameter


@dataclass(frozen=True)
class SuddenBump:
    v: float
    Y: float
    t_c: float
    u_source: float


@dataclass(frozen=True)
class GradualBump:
    L: float
    h: float
    theta_source: float
    height_factor_source: float
    v_advisory: float

    @property
    def circle_radius(self) -> float:
        """Radius of the circular hump of chord L and rise h (IRC:99 shape)."""
        return (self.L**2 / 4 + self.h**2) / (2 * self.h)


@dataclass(frozen=True)
class Strut:
    A: float
    B: float
    beta_source: float
    resolution_source: Resolution

    @property
    def beta(self) -> float:
        """Angle of the strut from the vertical, arcsin(A/B)."""
        return math.asin(self.A / self.B)


@dataclass(frozen=True)
class Spring:
    m_exp: float
    k3: float  #: N/m^m
    d: float
    G: float
    N: int
    load_steps: int
    P_min: float
    P_max: float
    D_static_source: float
    wahl_source: float
    S_s_source: float
    c_min_source: float
    c_max_source: float
    Ks_source: float
    K_source: float
    S_se_source: float
    S_sy_source: float
    halve_Sse_source: bool
    slip: float
    C_corrected: float


@dataclass(frozen=True)
class Rod:
    C_end: float
    E: float
    l_e: float
    n_s: float
    d_adopted: float
    allowable: float


@dataclass(frozen=True)
class Damper:
    V_max: float
    n: float
    stroke: float
    u0: float
    quad_coef_source: float
    levels: int
    s_coef: float
    s_power: float
    D0_anchor: float
    V0_anchor: float
    r_piston: float
    d_rod: float
    rho: float
    Cq: float
    p_limit: float

    @property
    def A_piston(self) -> float:
        return math.pi * self.r_piston**2

    @property
    def A_rod(self) -> float:
        return math.pi * self.d_rod**2 / 4


@dataclass(frozen=True)
class Cfd:
    p1: float
    p2: float
    V: np.ndarray
    F: np.ndarray
    fit: FitMethod
    bootstrap_samples: int
    seed: int


@dataclass(frozen=True)
class Sensitivity:
    speeds: np.ndarray
    heights: np.ndarray
    edge_heights: np.ndarray


@dataclass(frozen=True)
class QuarterCar:
    m_u: float
    k_t: float
    c_t: float
    speeds: tuple[float, ...]
    dampers: tuple[DamperChoice, ...]
    recommended_spring: bool
    dt: float
    lead: float
    settle: float
    history_points: int


@dataclass(frozen=True)
class SpringSearch:
    d: np.ndarray
    C_min: float
    C_max: float
    C_step: float
    N_min: int
    N_max: int
    density: float
    free_length_max: float
    clash: float
    rate_max_factor: float
    static_factor: float
    fatigue_factor: float

    @property
    def indices(self) -> np.ndarray:
        n = math.floor((self.C_max - self.C_min) / self.C_step + 1e-9) + 1
        return self.C_min + self.C_step * np.arange(n)

    @property
    def turns(self) -> np.ndarray:
        return np.arange(self.N_min, self.N_max + 1)


@dataclass(frozen=True)
class Assumed:
    inconel_tensile: tuple[float, float]
    S_ut: float
    ssy_ratio: float
    sse_ratio: float
    cocr_E: tuple[float, float]
    cocr_yield: tuple[float, float]
    oil_density: tuple[float, float]
    oil_viscosity: tuple[float, float]


@dataclass(frozen=True)
class Inputs:
    vehicle: Vehicle
    sudden: SuddenBump
    gradual: GradualBump
    strut: Strut
    spring: Spring
    rod: Rod
    damper: Damper
    cfd: Cfd
    sensitivity: Sensitivity
    quarter_car: QuarterCar
    search: SpringSearch
    assumed: Assumed


# ----------------------------------------------------------------------------- helpers


def _err(key: str, value: Any, allowed: str) -> ConfigError:
    return ConfigError(f"{STUDY_ID}.{key}", value, allowed)


def _get(cfg: dict, key: str) -> Any:
    node: Any = cfg
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            raise _err(key, None, "this key is required")
        node = node[part]
    return node


def _num(cfg: dict, key: str, *, lo: float | None = 0.0, lo_open: bool = True,
         hi: float | None = None, hi_open: bool = False) -> float:
    v = _get(cfg, key)
    if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
        raise _err(key, v, "must be a finite number")
    v = float(v)
    if lo is not None and (v <= lo if lo_open else v < lo):
        raise _err(key, v, f"must be {'>' if lo_open else '>='} {lo:g}")
    if hi is not None and (v >= hi if hi_open else v > hi):
        raise _err(key, v, f"must be {'<' if hi_open else '<='} {hi:g}")
    return v


def _int(cfg: dict, key: str, lo: int) -> int:
    v = _get(cfg, key)
    if isinstance(v, bool) or not isinstance(v, int) or v < lo:
        raise _err(key, v, f"must be an integer >= {lo}")
    return int(v)


def _vec(cfg: dict, key: str, *, min_len: int = 1, increasing: bool = False) -> np.ndarray:
    v = _get(cfg, key)
    ok = isinstance(v, list) and len(v) >= min_len and all(
        isinstance(x, int | float) and not isinstance(x, bool) and math.isfinite(x) and x > 0
        for x in v)
    if not ok:
        raise _err(key, v, f"must be a list of at least {min_len} finite numbers > 0")
    arr = np.asarray(v, dtype=float)
    if increasing and np.any(np.diff(arr) <= 0):
        raise _err(key, v, "must be strictly increasing")
    if not increasing and len(np.unique(arr)) != len(arr):
        raise _err(key, v, "must not repeat a value")
    return arr


def _pair(cfg: dict, key: str) -> tuple[float, float]:
    a = _vec(cfg, key, min_len=2, increasing=True)
    if len(a) != 2:
        raise _err(key, _get(cfg, key), "must be [low, high]")
    return float(a[0]), float(a[1])


def _enum(cfg: dict, key: str, kind: type[StrEnum]) -> Any:
    v = _get(cfg, key)
    try:
        return kind(v)
    except ValueError:
        raise _err(key, v, "must be one of " + ", ".join(e.value for e in kind)) from None


# ----------------------------------------------------------------------------- parse


def parse(cfg: dict[str, Any]) -> Inputs:
    """Check the section and return typed inputs (SI); raise ConfigError with the key path."""
    veh = Vehicle(
        g=_num(cfg, "constants.g_m_s2"), g_source=_num(cfg, "constants.source_g_effective_m_s2"),
        m_vehicle=_num(cfg, "vehicle.mass_vehicle_kg"), m_rider=_num(cfg, "vehicle.mass_rider_kg",
                                                                      lo_open=False),
        m_pillion=_num(cfg, "vehicle.mass_pillion_kg", lo_open=False),
        share_vr=_num(cfg, "vehicle.rear_share_vehicle_and_rider", hi=1.0),
        share_p=_num(cfg, "vehicle.rear_share_pillion", lo_open=False, hi=1.0),
        W_source=_num(cfg, "vehicle.source_static_rear_load_N"),
        m_source=_num(cfg, "vehicle.source_mass_kg"),
        wheel_diameter=_num(cfg, "vehicle.wheel_diameter_m"),
        r_gradual_source=_num(cfg, "vehicle.source_wheel_radius_gradual_m"))
    r = veh.r
    sud = SuddenBump(v=_num(cfg, "sudden_bump.speed_m_s"),
                     Y=_num(cfg, "sudden_bump.edge_height_m"),
                     t_c=_num(cfg, "sudden_bump.contact_time_s"),
                     u_source=_num(cfg, "sudden_bump.source_hub_velocity_m_s"))
    if r <= sud.Y:
        raise _err("sudden_bump.edge_height_m", sud.Y,
                   f"must be < the wheel radius vehicle.wheel_diameter_m/2 = {r:g} m "
                   "(a higher edge is a wall the wheel cannot climb)")
    x0 = math.sqrt(r**2 - (r - sud.Y) ** 2)
    if sud.t_c > x0 / sud.v:
        raise _err("sudden_bump.contact_time_s", sud.t_c,
                   f"must be <= the climb time x0/v = {x0 / sud.v:.6g} s (the hub is on top "
                   "of the edge after it)")
    gra = GradualBump(L=_num(cfg, "gradual_bump.width_m"), h=_num(cfg, "gradual_bump.height_m"),
                      theta_source=_num(cfg, "gradual_bump.source_theta_rad"),
                      height_factor_source=_num(cfg, "gradual_bump.source_height_factor"),
                      v_advisory=_num(cfg, "gradual_bump.irc_advisory_speed_m_s"))
    if gra.h >= gra.L / 2:
        raise _err("gradual_bump.height_m", gra.h,
                   f"must be < half the width gradual_bump.width_m/2 = {gra.L / 2:g} m "
                   "(a circular hump of that chord cannot be higher)")
    strut = Strut(A=_num(cfg, "strut.horizontal_offset_A_m", lo_open=False),
                  B=_num(cfg, "strut.length_B_m"),
                  beta_source=_num(cfg, "strut.source_angle_from_vertical_rad",
                                   hi=math.pi / 2, hi_open=True),
                  resolution_source=_enum(cfg, "strut.source_resolution", Resolution))
    if strut.A >= strut.B:
        raise _err("strut.horizontal_offset_A_m", strut.A,
                   f"must be < strut.length_B_m = {strut.B:g} m (the strut's horizontal "
                   "projection cannot reach its length: the rake triangle does not close)")
    sp = _spring(cfg)
    rod = Rod(C_end=_num(cfg, "rod.end_constant_C"), E=_num(cfg, "rod.youngs_modulus_Pa"),
              l_e=_num(cfg, "rod.effective_length_m"),
              n_s=_num(cfg, "rod.safety_factor", lo=1.0, lo_open=False),
              d_adopted=_num(cfg, "rod.adopted_diameter_m"),
              allowable=_num(cfg, "rod.allowable_stress_Pa"))
    dmp = _damper(cfg)
    cfd = _cfd(cfg)
    sens = Sensitivity(speeds=_vec(cfg, "sensitivity.speeds_m_s", increasing=True),
                       heights=_vec(cfg, "sensitivity.bump_heights_m", increasing=True),
                       edge_heights=_vec(cfg, "sensitivity.edge_heights_m", increasing=True))
    if sens.heights[-1] >= gra.L / 2:
        raise _err("sensitivity.bump_heights_m", sens.heights.tolist(),
                   f"every height must be < gradual_bump.width_m/2 = {gra.L / 2:g} m")
    if sens.edge_heights[-1] >= r:
        raise _err("sensitivity.edge_heights_m", sens.edge_heights.tolist(),
                   f"every edge height must be < the wheel radius {r:g} m")
    qc = _quarter_car(cfg, veh, sud, gra)
    search = _search(cfg)
    ass = Assumed(inconel_tensile=_pair(cfg, "assumed_not_from_source.inconel_x750_tensile_Pa"),
                  S_ut=_num(cfg, "assumed_not_from_source.spring_tensile_Pa"),
                  ssy_ratio=_num(cfg, "assumed_not_from_source.ssy_over_sut", hi=1.0),
                  sse_ratio=_num(cfg, "assumed_not_from_source.sse_over_sut", hi=1.0),
                  cocr_E=_pair(cfg, "assumed_not_from_source.cocr_E_Pa"),
                  cocr_yield=_pair(cfg, "assumed_not_from_source.cocr_yield_Pa"),
                  oil_density=_pair(cfg, "assumed_not_from_source.oil_density_kg_m3"),
                  oil_viscosity=_pair(cfg, "assumed_not_from_source.oil_viscosity_m2_s"))
    if not ass.sse_ratio < ass.ssy_ratio:
        raise _err("assumed_not_from_source.sse_over_sut", ass.sse_ratio,
                   f"must be < assumed_not_from_source.ssy_over_sut = {ass.ssy_ratio:g}")
    inp = Inputs(veh, sud, gra, strut, sp, rod, dmp, cfd, sens, qc, search, ass)
    check_budgets(cfg, inp)
    return inp


def _spring(cfg: dict) -> Spring:
    sp = Spring(
        m_exp=_num(cfg, "spring.law_exponent_m"), k3=_num(cfg, "spring.k3_N_per_m3"),
        d=_num(cfg, "spring.wire_diameter_m"), G=_num(cfg, "spring.shear_modulus_Pa"),
        N=_int(cfg, "spring.active_turns", 1), load_steps=_int(cfg, "spring.load_steps", 2),
        P_min=_num(cfg, "spring.P_min_N"), P_max=_num(cfg, "spring.P_max_N"),
        D_static_source=_num(cfg, "spring.static_check.source_D_m"),
        wahl_source=_num(cfg, "spring.static_check.source_wahl_factor"),
        S_s_source=_num(cfg, "spring.static_check.source_shear_strength_Pa"),
        c_min_source=_num(cfg, "spring.fatigue_check.source_c_min"),
        c_max_source=_num(cfg, "spring.fatigue_check.source_c_max"),
        Ks_source=_num(cfg, "spring.fatigue_check.source_Ks"),
        K_source=_num(cfg, "spring.fatigue_check.source_K"),
        S_se_source=_num(cfg, "spring.fatigue_check.source_Sse_Pa"),
        S_sy_source=_num(cfg, "spring.fatigue_check.source_Ssy_Pa"),
        halve_Sse_source=_bool(cfg, "spring.fatigue_check.source_halve_Sse"),
        slip=_num(cfg, "spring.strength_slip_factor"),
        C_corrected=_num(cfg, "spring.corrected_spring_index"))
    if not sp.P_min < sp.P_max:
        raise _err("spring.P_min_N", sp.P_min, f"must be < spring.P_max_N = {sp.P_max:g}")
    if sp.C_corrected <= 1.0:
        raise _err("spring.corrected_spring_index", sp.C_corrected,
                   "must be > 1: the Wahl factor (4C-1)/(4C-4) + 0.615/C is invalid for C <= 1 "
                   "(use 4 <= C <= 12)")
    if sp.c_max_source <= 1.0:
        raise _err("spring.fatigue_check.source_c_max", sp.c_max_source,
                   "must be > 1: the textbook column evaluates the Wahl factor at this index, "
                   "and the Wahl factor is invalid for C <= 1")
    half = sp.S_se_source / 2 if sp.halve_Sse_source else sp.S_se_source
    if not half < sp.S_sy_source:
        raise _err("spring.fatigue_check.source_Sse_Pa", sp.S_se_source,
                   "must leave S_sy > S_se (or S_se/2) for the fatigue line")
    return sp


def _bool(cfg: dict, key: str) -> bool:
    v = _get(cfg, key)
    if not isinstance(v, bool):
        raise _err(key, v, "must be true or false")
    return v


def _damper(cfg: dict) -> Damper:
    d = Damper(
        V_max=_num(cfg, "damper.V_max_m_s"), n=_num(cfg, "damper.exponent_n", hi=2.0),
        stroke=_num(cfg, "damper.stroke_m"), u0=_num(cfg, "damper.initial_velocity_m_s"),
        quad_coef_source=_num(cfg, "damper.source_quadratic_coefficient"),
        levels=_int(cfg, "damper.levels", 2),
        s_coef=_num(cfg, "damper.source_stroke_law.coefficient_m"),
        s_power=_num(cfg, "damper.source_stroke_law.power"),
        D0_anchor=_num(cfg, "damper.source_valve_anchor.D0_m"),
        V0_anchor=_num(cfg, "damper.source_valve_anchor.V0_m_s"),
        r_piston=_num(cfg, "damper.piston_radius_m"), d_rod=_num(cfg, "damper.rod_diameter_m"),
        rho=_num(cfg, "damper.oil_density_kg_m3"),
        Cq=_num(cfg, "damper.discharge_coefficient_Cq", hi=1.0),
        p_limit=_num(cfg, "damper.pressure_limit_Pa"))
    if d.d_rod >= 2 * d.r_piston:
        raise _err("damper.rod_diameter_m", d.d_rod,
                   f"must be < the piston diameter 2*damper.piston_radius_m = {2 * d.r_piston:g}")
    return d


def _cfd(cfg: dict) -> Cfd:
    V = _vec(cfg, "cfd.velocity_m_s", min_len=3)
    F = _vec(cfg, "cfd.force_N", min_len=3)
    if len(F) != len(V):
        raise _err("cfd.force_N", F.tolist(),
                   f"must have as many entries as cfd.velocity_m_s ({len(V)})")
    p1, p2 = _num(cfg, "cfd.p_before_Pa"), _num(cfg, "cfd.p_after_Pa")
    if not p2 < p1:
        raise _err("cfd.p_after_Pa", p2, f"must be < cfd.p_before_Pa = {p1:g}")
    return Cfd(p1=p1, p2=p2, V=V, F=F, fit=_enum(cfg, "cfd.fit", FitMethod),
               bootstrap_samples=_int(cfg, "cfd.bootstrap_samples", 10),
               seed=_int(cfg, "cfd.seed", 0))


def _quarter_car(cfg: dict, veh: Vehicle, sud: SuddenBump, gra: GradualBump) -> QuarterCar:
    m_rear = veh.share_vr * (veh.m_vehicle + veh.m_rider) + veh.share_p * veh.m_pillion
    m_u = _num(cfg, "quarter_car.unsprung_mass_kg")
    if m_u >= m_rear:
        raise _err("quarter_car.unsprung_mass_kg", m_u,
                   f"must be < the rear mass {m_rear:g} kg (the sprung mass must stay > 0)")
    speeds = _vec(cfg, "quarter_car.speeds_m_s")
    raw = _get(cfg, "quarter_car.dampers")
    if not isinstance(raw, list) or not raw:
        raise _err("quarter_car.dampers", raw, "must be a non-empty list")
    dampers = []
    for i, v in enumerate(raw):
        try:
            dampers.append(DamperChoice(v))
        except ValueError:
            raise _err(f"quarter_car.dampers[{i}]", v, "must be one of " + ", ".join(
                e.value for e in DamperChoice)) from None
    if len(set(dampers)) != len(dampers):
        raise _err("quarter_car.dampers", raw, "must not repeat a value")
    return QuarterCar(m_u=m_u, k_t=_num(cfg, "quarter_car.tyre_stiffness_N_m"),
                      c_t=_num(cfg, "quarter_car.tyre_damping_N_s_m", lo_open=False),
                      speeds=tuple(float(s) for s in speeds), dampers=tuple(dampers),
                      recommended_spring=_bool(cfg, "quarter_car.recommended_spring"),
                      dt=_num(cfg, "quarter_car.time_step_s", hi=1e-3),
                      lead=_num(cfg, "quarter_car.lead_time_s", lo_open=False),
                      settle=_num(cfg, "quarter_car.settle_time_s"),
                      history_points=_int(cfg, "quarter_car.history_points", 2))


def _search(cfg: dict) -> SpringSearch:
    s = SpringSearch(
        d=_vec(cfg, "spring_search.wire_diameters_m", increasing=True),
        C_min=_num(cfg, "spring_search.index_min"), C_max=_num(cfg, "spring_search.index_max"),
        C_step=_num(cfg, "spring_search.index_step"),
        N_min=_int(cfg, "spring_search.active_turns_min", 1),
        N_max=_int(cfg, "spring_search.active_turns_max", 1),
        density=_num(cfg, "spring_search.density_kg_m3"),
        free_length_max=_num(cfg, "spring_search.free_length_max_m"),
        clash=_num(cfg, "spring_search.clash_allowance", lo_open=False),
        rate_max_factor=_num(cfg, "spring_search.rate_max_factor", lo=1.0, lo_open=False),
        static_factor=_num(cfg, "spring_search.static_design_factor"),
        fatigue_factor=_num(cfg, "spring_search.fatigue_design_factor"))
    if s.C_min <= 1.0:
        raise _err("spring_search.index_min", s.C_min,
                   "must be > 1: the Wahl factor is invalid for C <= 1 (practice: 4 <= C <= 12)")
    if s.C_max < s.C_min:
        raise _err("spring_search.index_max", s.C_max,
                   f"must be >= spring_search.index_min = {s.C_min:g}")
    if s.N_max < s.N_min:
        raise _err("spring_search.active_turns_max", s.N_max,
                   f"must be >= spring_search.active_turns_min = {s.N_min}")
    return s


def quarter_car_steps(inp: Inputs) -> tuple[int, int]:
    """(time steps summed over the cases, number of cases) of the quarter-car extension."""
    qc, r = inp.quarter_car, inp.vehicle.r
    y0 = r - inp.sudden.Y
    lengths = (math.sqrt(r**2 - y0**2), inp.gradual.L, inp.gradual.L)  # edge, cosine, circle
    steps = 0
    for v in qc.speeds:
        for length in lengths:
            steps += math.ceil((qc.lead + length / v + qc.settle) / qc.dt)
    variants = len(qc.dampers) + int(qc.recommended_spring)
    return steps * variants, len(lengths) * len(qc.speeds) * variants


def check_budgets(cfg: dict, inp: Inputs) -> None:
    """Every size a user can set against its budget key (one clear line when over).

    A refusal (:func:`vibreport.config.check_sizes`) names every key of the
    estimate with the value written, the edited one first, each with the
    largest (smallest for a step) value that fits with the others unchanged.
    """
    b = {k: _num(cfg, f"budget.{k}") for k in (
        "max_levels", "max_sensitivity_cells", "max_quarter_car_steps", "max_history_rows",
        "max_spring_candidates", "max_bootstrap_samples", "max_cfd_points")}

    def key(k: str) -> str:
        return f"{STUDY_ID}.{k}"

    def check(name: str, estimate: float, sizes: list[Size]) -> None:
        check_sizes(sizes, estimate, b[name], key(f"budget.{name}"), study=STUDY_ID)

    for k in ("damper.levels", "spring.load_steps"):
        n = _int(cfg, k, 2)
        check("max_levels", n, [Size(key(k), _get(cfg, k), float, lowest=2)])
    s = inp.sensitivity
    ns, nh, ne = len(s.speeds), len(s.heights), len(s.edge_heights)
    check("max_sensitivity_cells", ns * (nh + ne), [
        Size(key("sensitivity.speeds_m_s"), _get(cfg, "sensitivity.speeds_m_s"),
             lambda n: n * (nh + ne), "length"),
        Size(key("sensitivity.bump_heights_m"), _get(cfg, "sensitivity.bump_heights_m"),
             lambda n: ns * (n + ne), "length"),
        Size(key("sensitivity.edge_heights_m"), _get(cfg, "sensitivity.edge_heights_m"),
             lambda n: ns * (nh + n), "length")])
    qc = inp.quarter_car

    def steps(**changes) -> int:
        return quarter_car_steps(replace(inp, quarter_car=replace(qc, **changes)))[0]

    def qkey(k: str) -> tuple[str, Any]:
        return key(f"quarter_car.{k}"), _get(cfg, f"quarter_car.{k}")

    steps_now, cases = quarter_car_steps(inp)
    check("max_quarter_car_steps", steps_now, [
        Size(*qkey("time_step_s"), lambda x: steps(dt=float(x)), "step", highest=1e-3),
        Size(*qkey("speeds_m_s"), lambda n: steps(speeds=qc.speeds[:n]), "length"),
        Size(*qkey("dampers"), lambda n: steps(dampers=qc.dampers[:n]), "length"),
        Size(*qkey("settle_time_s"), lambda x: steps(settle=float(x)), "number"),
        *([Size(*qkey("lead_time_s"), lambda x: steps(lead=float(x)), "number")]
          if qc.lead > 0 else [])])
    variants = len(qc.dampers) + int(qc.recommended_spring)
    per_case = cases // max(1, len(qc.speeds) * variants)  # profiles per speed and variant
    hp = qc.history_points
    check("max_history_rows", cases * hp, [
        Size(*qkey("history_points"), lambda x: cases * x, lowest=2),
        Size(*qkey("speeds_m_s"), lambda n: per_case * n * variants * hp, "length"),
        Size(*qkey("dampers"), lambda n: per_case * len(qc.speeds)
             * (n + int(qc.recommended_spring)) * hp, "length")])
    sr = inp.search

    def n_indices(c_max: float = sr.C_max, c_step: float = sr.C_step) -> int:
        return math.floor((c_max - sr.C_min) / c_step + 1e-9) + 1  # len(sr.indices), not built

    nd, ni, nt = len(sr.d), n_indices(), sr.N_max - sr.N_min + 1

    def skey(k: str) -> tuple[str, Any]:
        return key(f"spring_search.{k}"), _get(cfg, f"spring_search.{k}")

    check("max_spring_candidates", nd * ni * nt, [
        Size(*skey("wire_diameters_m"), lambda n: n * ni * nt, "length"),
        Size(*skey("active_turns_max"), lambda x: nd * ni * (x - sr.N_min + 1),
             lowest=sr.N_min),
        Size(*skey("index_max"), lambda x: nd * n_indices(c_max=float(x)) * nt, "number",
             lowest=sr.C_min),
        Size(*skey("index_step"), lambda x: nd * n_indices(c_step=float(x)) * nt, "step",
             highest=max(sr.C_max - sr.C_min, sr.C_step))])
    check("max_bootstrap_samples", inp.cfd.bootstrap_samples, [
        Size(key("cfd.bootstrap_samples"), _get(cfg, "cfd.bootstrap_samples"), float,
             lowest=10)])
    check("max_cfd_points", len(inp.cfd.V), [  # leave-one-out refits every point
        Size(key("cfd.velocity_m_s"), _get(cfg, "cfd.velocity_m_s"), float, "length",
             lowest=3)])
