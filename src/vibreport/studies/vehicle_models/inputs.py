"""The ``vehicle_models`` config section, parsed and checked once into frozen dataclasses.

Every value is SI (kg, N/m, N s/m, m, s, rad/s); keys ending in ``_km_h`` or ``_Hz``
say so. :func:`parse` raises :class:`vibreport.config.ConfigError` with the full
dotted key path for anything the models cannot use, and refuses a config whose
cost estimates (time samples, frequency points, realisation samples) exceed the
budget keys of ``vehicle_models.budget``.
"""

from __future__ import annotations

import enum
import math
import re
from dataclasses import dataclass
from typing import Any

import numpy as np

from vibreport.config import MISSING, ConfigError, check_sizes, linear_size

__all__ = ["Inputs", "cost_estimates", "parse"]

ID = "vehicle_models"
ROAD_CLASSES = tuple("ABCDEFGH")
_ID_RE = re.compile(r"[a-z][a-z0-9_]{0,39}")


class PlantForm(enum.StrEnum):
    SOURCE_MASS_NORMALISED = "source_mass_normalised"
    PHYSICAL = "physical"


class SweepUnit(enum.StrEnum):
    HZ = "Hz"
    RAD_S = "rad/s"


# --------------------------------------------------------------------------- dataclasses


@dataclass(frozen=True)
class Sdof:
    m: float
    k: float
    c: float


@dataclass(frozen=True)
class SineRoad:
    amplitude: float
    wavelength: float
    source_rate_constant: float
    speed_limit_km_h: float
    speeds_km_h: np.ndarray
    time_history_speeds_km_h: np.ndarray
    time_history_t_end: float
    time_history_dt: float


@dataclass(frozen=True)
class Bump:
    height: float
    length: float
    speeds_km_h: np.ndarray
    t_end: float
    dt: float
    tyre_damping_sensitivity: float = 50.0  #: N s/m added to c1 for the lift-off sensitivity


@dataclass(frozen=True)
class RandomRoad:
    classes: tuple[str, ...]
    speeds_km_h: np.ndarray
    f_min_Hz: float | None  #: None: auto, lowest mode / mode_margin
    f_max_Hz: float | None  #: None: auto, highest mode x mode_margin
    waviness: float
    n_psd_points: int
    realisation_class: str
    realisation_speed_km_h: float
    realisation_duration: float
    realisation_fs_Hz: float
    seed: int
    mode_margin: float = 4.0
    spatial_band: tuple[float, float] = (0.011, 2.83)  #: ISO 8608 spatial range, cycle/m
    contact_length: float = 0.2  #: m, moving-average tyre envelopment
    convergence_rel_tol: float = 0.02
    travel_limit_m: float = 0.08  #: suspension travel to the bump stop, m


@dataclass(frozen=True)
class Road:
    sine: SineRoad
    bump: Bump
    random: RandomRoad
    g: float


@dataclass(frozen=True)
class M1:
    cases: dict[str, Sdof]
    u0: float
    v0: float
    free_zetas: np.ndarray
    free_t_end: float
    free_n_points: int
    step_t_end: float
    step_n_points: int
    w_min: float
    w_max: float
    bode_n_points: int
    r_max: float
    ratio_zetas: np.ndarray
    zeta0_clip: float
    ratio_n_points: int


@dataclass(frozen=True)
class M2a:
    m: float
    J: float
    wheelbase: float
    l_f: float
    k_f: float
    k_r: float
    c_f: float
    c_r: float
    c_f_road: float
    c_r_road: float
    seat_x_behind_cg: float = 0.8
    seat_height_above_cg: float = 0.5

    @property
    def l_r(self) -> float:
        return self.wheelbase - self.l_f


@dataclass(frozen=True)
class M2b:
    m1: float
    m2: float
    k1: float
    k2: float
    c1: float
    c2: float
    k3: float
    sweep_values: np.ndarray
    sweep_unit: SweepUnit
    carpet_k2_factors: tuple[float, ...] = (0.5, 0.7, 1.0, 1.4, 2.0)
    carpet_c2_factors: tuple[float, ...] = (0.5, 0.7, 1.0, 1.4, 2.0)


@dataclass(frozen=True)
class M2c:
    k: float
    m: float
    omega: float
    c: float
    f0: float


@dataclass(frozen=True)
class M3:
    m1: float
    m2: float
    m3: float
    k1: float
    k2_cases: np.ndarray
    k3: float
    c1: float
    c2: float
    c3: float


@dataclass(frozen=True)
class GainSet:
    id: str
    kp: float
    ki: float
    kd: float


@dataclass(frozen=True)
class M4:
    m: float
    k: float
    c: float
    kp: float
    ki: float
    kd: float
    plant_form: PlantForm
    t_end: float
    dt: float
    t_end_long: float
    metrics_dt: float
    long_n_points: int
    reference_step: float
    stroke: float
    force_frequencies_Hz: np.ndarray
    derivative_filter_N: float
    actuator_lag_tau: float
    actuator_lag_tau_sensitivity: np.ndarray
    rise_limits: tuple[float, float]
    settle_band: float
    gain_sets: tuple[GainSet, ...]
    tracking_band_Hz: tuple[float, float] = (0.5, 5.0)
    tracking_tolerance: float = 0.05
    M_s_max: float = 2.0
    overshoot_limit_pct: float = 10.0
    gain_scan_factors: tuple[float, ...] = (0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0)


@dataclass(frozen=True)
class M5:
    m1: float
    m2: float
    k1: float
    k2: float
    c1: float
    c2: float
    J0: float
    d: float
    d_sensitivity: np.ndarray
    step_t_end: float
    step_n_points: int
    plausible_zetas: np.ndarray


@dataclass(frozen=True)
class Payload:
    sprung_mass_factors: np.ndarray
    seat_masses: np.ndarray
    road_class: str
    speed_km_h: float


@dataclass(frozen=True)
class Budget:
    max_time_samples: float
    max_frequency_points: float
    max_realisation_samples: float


@dataclass(frozen=True)
class Inputs:
    road: Road
    m1: M1
    m2a: M2a
    m2b: M2b
    m2c: M2c
    m3: M3
    m4: M4
    m5: M5
    payload: Payload
    budget: Budget


# --------------------------------------------------------------------------- readers


class _Reader:
    """Typed access to one config section with full dotted key paths in errors."""

    def __init__(self, cfg: dict[str, Any], prefix: str):
        self.cfg, self.prefix = cfg, prefix

    def path(self, key: str) -> str:
        return f"{self.prefix}.{key}"

    def raw(self, key: str) -> Any:
        node: Any = self.cfg
        for part in key.split("."):
            if not isinstance(node, dict) or part not in node:
                raise ConfigError(self.path(key), MISSING, "this key is required")
            node = node[part]
        return node

    def num(self, key: str, *, lo: float | None = None, lo_open: bool = False,
            hi: float | None = None, hi_open: bool = False) -> float:
        v = self.raw(key)
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
            raise ConfigError(self.path(key), v, "must be a finite number")
        _bounds(self.path(key), float(v), v, lo, lo_open, hi, hi_open)
        return float(v)

    def pos(self, key: str) -> float:
        return self.num(key, lo=0.0, lo_open=True)

    def nonneg(self, key: str) -> float:
        return self.num(key, lo=0.0)

    def integer(self, key: str, lo: int) -> int:
        v = self.raw(key)
        if isinstance(v, bool) or not isinstance(v, int):
            raise ConfigError(self.path(key), v, "must be an integer")
        if v < lo:
            raise ConfigError(self.path(key), v, f"must be an integer >= {lo}")
        return int(v)

    def array(self, key: str, *, lo: float | None = None, lo_open: bool = False,
              min_len: int = 1, unique: bool = False) -> np.ndarray:
        v = self.raw(key)
        if not isinstance(v, list) or len(v) < min_len:
            raise ConfigError(self.path(key), v, f"must be a list of at least {min_len} number(s)")
        for i, x in enumerate(v):
            p = f"{self.path(key)}[{i}]"
            if isinstance(x, bool) or not isinstance(x, int | float) or not math.isfinite(x):
                raise ConfigError(p, x, "must be a finite number")
            _bounds(p, float(x), x, lo, lo_open, None, False)
        if unique and len(set(map(float, v))) != len(v):
            raise ConfigError(self.path(key), v, "must not repeat a value")
        return np.asarray(v, dtype=float)

    def choice(self, key: str, allowed: tuple[str, ...]) -> str:
        v = self.raw(key)
        if v not in allowed:
            raise ConfigError(self.path(key), v, "must be one of " + ", ".join(allowed))
        return v


def _bounds(path, x, shown, lo, lo_open, hi, hi_open) -> None:
    if lo is not None and (x <= lo if lo_open else x < lo):
        raise ConfigError(path, shown, f"must be {'>' if lo_open else '>='} {lo:g}")
    if hi is not None and (x >= hi if hi_open else x > hi):
        raise ConfigError(path, shown, f"must be {'<' if hi_open else '<='} {hi:g}")


def _road_class(r: _Reader, key: str) -> str:
    return r.choice(key, ROAD_CLASSES)


# --------------------------------------------------------------------------- parse


def parse(cfg: dict[str, Any]) -> Inputs:
    """The config section as typed inputs; :class:`ConfigError` naming the key otherwise."""
    r = _Reader(cfg, ID)
    road = _parse_road(r)
    m1 = _parse_m1(r)
    m2a = M2a(m=r.pos("m2a_pitch_bounce.m"), J=r.pos("m2a_pitch_bounce.J"),
              wheelbase=r.pos("m2a_pitch_bounce.wheelbase"),
              l_f=r.pos("m2a_pitch_bounce.l_f"), k_f=r.pos("m2a_pitch_bounce.k_f"),
              k_r=r.pos("m2a_pitch_bounce.k_r"), c_f=r.nonneg("m2a_pitch_bounce.c_f"),
              c_r=r.nonneg("m2a_pitch_bounce.c_r"),
              c_f_road=r.pos("m2a_pitch_bounce.c_f_road"),
              c_r_road=r.pos("m2a_pitch_bounce.c_r_road"),
              seat_x_behind_cg=r.num("m2a_pitch_bounce.seat_x_behind_cg"),
              seat_height_above_cg=r.num("m2a_pitch_bounce.seat_height_above_cg"))
    if not m2a.l_f < m2a.wheelbase:
        raise ConfigError(r.path("m2a_pitch_bounce.l_f"), m2a.l_f,
                          f"must be < m2a_pitch_bounce.wheelbase ({m2a.wheelbase:g} m)")
    q = "m2b_quarter_car"
    m2b = M2b(m1=r.pos(f"{q}.m1"), m2=r.pos(f"{q}.m2"), k1=r.pos(f"{q}.k1"),
              k2=r.pos(f"{q}.k2"), c1=r.nonneg(f"{q}.c1"), c2=r.nonneg(f"{q}.c2"),
              k3=r.nonneg(f"{q}.k3"),
              sweep_values=r.array(f"{q}.source_sweep.values", lo=0.0, lo_open=True),
              sweep_unit=SweepUnit(r.choice(f"{q}.source_sweep.unit", tuple(SweepUnit))),
              carpet_k2_factors=tuple(float(x) for x in r.array(
                  f"{q}.carpet.k2_factors", lo=0.0, lo_open=True, unique=True)),
              carpet_c2_factors=tuple(float(x) for x in r.array(
                  f"{q}.carpet.c2_factors", lo=0.0, lo_open=True, unique=True)))
    r.choice(f"{q}.source_sweep.quantity", ("input_frequency",))
    if m2b.c1 == 0 and m2b.c2 == 0:
        raise ConfigError(r.path(f"{q}.c2"), m2b.c2,
                          "an undamped quarter car (c1 = c2 = 0) has an unbounded response at "
                          "its modes on a random road; give c2 > 0")
    f = "m2c_forced_example"
    m2c = M2c(k=r.pos(f"{f}.k"), m=r.pos(f"{f}.m"), omega=r.pos(f"{f}.omega"),
              c=r.nonneg(f"{f}.c"), f0=r.pos(f"{f}.f0"))
    s = "m3_seat"
    m3 = M3(m1=r.pos(f"{s}.m1"), m2=r.pos(f"{s}.m2"), m3=r.pos(f"{s}.m3"), k1=r.pos(f"{s}.k1"),
            k2_cases=r.array(f"{s}.k2_cases", lo=0.0, lo_open=True, unique=True),
            k3=r.pos(f"{s}.k3"), c1=r.nonneg(f"{s}.c1"), c2=r.nonneg(f"{s}.c2"),
            c3=r.nonneg(f"{s}.c3"))
    if m3.c1 == 0 and m3.c2 == 0 and m3.c3 == 0:
        raise ConfigError(r.path(f"{s}.c2"), m3.c2,
                          "an undamped seat model (c1 = c2 = c3 = 0) has an unbounded response "
                          "at its modes on a random road; give c2 > 0")
    m4 = _parse_m4(r)
    m5 = _parse_m5(r)
    p = "payload"
    payload = Payload(sprung_mass_factors=r.array(f"{p}.sprung_mass_factors", lo=0.0,
                                                  lo_open=True, unique=True),
                      seat_masses=r.array(f"{p}.seat_masses", lo=0.0, lo_open=True, unique=True),
                      road_class=_road_class(r, f"{p}.road_class"),
                      speed_km_h=r.pos(f"{p}.speed_km_h"))
    budget = Budget(max_time_samples=r.pos("budget.max_time_samples"),
                    max_frequency_points=r.pos("budget.max_frequency_points"),
                    max_realisation_samples=r.pos("budget.max_realisation_samples"))
    inp = Inputs(road=road, m1=m1, m2a=m2a, m2b=m2b, m2c=m2c, m3=m3, m4=m4, m5=m5,
                 payload=payload, budget=budget)
    _check_budget(inp)
    return inp


def _parse_road(r: _Reader) -> Road:
    s = "road.sine"
    sine = SineRoad(amplitude=r.pos(f"{s}.amplitude"), wavelength=r.pos(f"{s}.wavelength"),
                    source_rate_constant=r.pos(f"{s}.source_rate_constant"),
                    speed_limit_km_h=r.pos(f"{s}.speed_limit_km_h"),
                    speeds_km_h=r.array(f"{s}.speeds_km_h", lo=0.0, min_len=2, unique=True),
                    time_history_speeds_km_h=r.array(f"{s}.time_history_speeds_km_h", lo=0.0,
                                                     lo_open=True, unique=True),
                    time_history_t_end=r.pos(f"{s}.time_history_t_end"),
                    time_history_dt=r.pos(f"{s}.time_history_dt"))
    _dt_below(r, f"{s}.time_history_dt", sine.time_history_dt, sine.time_history_t_end)
    b = "road.bump"
    r.choice(f"{b}.shape", ("one_minus_cosine",))
    bump = Bump(height=r.pos(f"{b}.height"), length=r.pos(f"{b}.length"),
                speeds_km_h=r.array(f"{b}.speeds_km_h", lo=0.0, lo_open=True, unique=True),
                t_end=r.pos(f"{b}.t_end"), dt=r.pos(f"{b}.dt"),
                tyre_damping_sensitivity=r.pos(f"{b}.tyre_damping_sensitivity"))
    _dt_below(r, f"{b}.dt", bump.dt, bump.t_end)
    q = "road.random"
    classes = r.raw(f"{q}.classes")
    if not isinstance(classes, list) or not classes:
        raise ConfigError(r.path(f"{q}.classes"), classes, "must be a list of ISO 8608 classes")
    for i, c in enumerate(classes):
        if c not in ROAD_CLASSES:
            raise ConfigError(f"{r.path(f'{q}.classes')}[{i}]", c,
                              "unknown road class; must be one of " + ", ".join(ROAD_CLASSES))
    if len(set(classes)) != len(classes):
        raise ConfigError(r.path(f"{q}.classes"), classes, "must not repeat a class")
    f_min = _auto_or_pos(r, f"{q}.f_min_Hz")
    f_max = _auto_or_pos(r, f"{q}.f_max_Hz")
    if f_min is not None and f_max is not None and not f_max > f_min:
        raise ConfigError(r.path(f"{q}.f_max_Hz"), f_max, f"must be > {q}.f_min_Hz ({f_min:g})")
    fs = r.pos(f"{q}.realisation.fs_Hz")
    if f_max is not None and not fs > 2 * f_max:
        raise ConfigError(r.path(f"{q}.realisation.fs_Hz"), fs,
                          f"must be > 2 * {q}.f_max_Hz = {2 * f_max:g} Hz (Nyquist)")
    duration = r.pos(f"{q}.realisation.duration")
    if f_min is not None and not duration * f_min >= 10:
        raise ConfigError(r.path(f"{q}.realisation.duration"), duration,
                          f"must be >= 10 / {q}.f_min_Hz = {10 / f_min:g} s (10 cycles of the "
                          "lowest frequency)")
    band = r.array(f"{q}.spatial_band_cyc_m", lo=0.0, lo_open=True, min_len=2)
    if len(band) != 2 or not band[0] < band[1]:
        raise ConfigError(r.path(f"{q}.spatial_band_cyc_m"), band.tolist(),
                          "must be [n_min, n_max] with 0 < n_min < n_max (cycle/m)")
    margin = r.num(f"{q}.mode_margin", lo=1.0, lo_open=True)
    contact = r.nonneg(f"{q}.tyre_contact_length")
    conv = r.num(f"{q}.convergence_rel_tol", lo=0.0, lo_open=True, hi=1.0, hi_open=True)
    seed = r.integer(f"{q}.realisation.seed", 0)
    rnd = RandomRoad(classes=tuple(classes),
                     speeds_km_h=r.array(f"{q}.speeds_km_h", lo=0.0, lo_open=True, unique=True),
                     f_min_Hz=f_min, f_max_Hz=f_max, waviness=r.pos(f"{q}.waviness"),
                     n_psd_points=r.integer(f"{q}.n_psd_points", 10),
                     realisation_class=_road_class(r, f"{q}.realisation.road_class"),
                     realisation_speed_km_h=r.pos(f"{q}.realisation.speed_km_h"),
                     realisation_duration=duration, realisation_fs_Hz=fs, seed=seed,
                     mode_margin=margin, spatial_band=(float(band[0]), float(band[1])),
                     contact_length=contact, convergence_rel_tol=conv,
                     travel_limit_m=r.pos(f"{q}.travel_limit_m"))
    return Road(sine=sine, bump=bump, random=rnd, g=r.pos("road.g"))


def _auto_or_pos(r: _Reader, key: str) -> float | None:
    """A positive number, or ``auto`` (None: derived from the system at run time)."""
    if r.raw(key) == "auto":
        return None
    return r.pos(key)


def _dt_below(r: _Reader, key: str, dt: float, t_end: float) -> None:
    if not dt < t_end:
        raise ConfigError(r.path(key), dt, f"must be < the record length {t_end:g} s")


def _parse_m1(r: _Reader) -> M1:
    p = "m1_sdof"
    cases = {}
    for name in ("source", "plausible_quarter"):
        cases[name] = Sdof(m=r.pos(f"{p}.cases.{name}.m"), k=r.pos(f"{p}.cases.{name}.k"),
                           c=r.nonneg(f"{p}.cases.{name}.c"))
    w_min, w_max = r.pos(f"{p}.bode.w_min"), r.pos(f"{p}.bode.w_max")
    if not w_max > w_min:
        raise ConfigError(r.path(f"{p}.bode.w_max"), w_max, f"must be > {p}.bode.w_min")
    return M1(cases=cases, u0=r.num(f"{p}.free_vibration.u0"),
              v0=r.num(f"{p}.free_vibration.v0"),
              free_zetas=r.array(f"{p}.free_vibration.zetas", lo=0.0, unique=True),
              free_t_end=r.pos(f"{p}.free_vibration.t_end"),
              free_n_points=r.integer(f"{p}.free_vibration.n_points", 2),
              step_t_end=r.pos(f"{p}.step.t_end"), step_n_points=r.integer(f"{p}.step.n_points", 2),
              w_min=w_min, w_max=w_max, bode_n_points=r.integer(f"{p}.bode.n_points", 2),
              r_max=r.pos(f"{p}.ratio_plots.r_max"),
              ratio_zetas=r.array(f"{p}.ratio_plots.zetas", lo=0.0, unique=True),
              zeta0_clip=r.pos(f"{p}.ratio_plots.zeta0_clip"),
              ratio_n_points=r.integer(f"{p}.ratio_plots.n_points", 2))


def _parse_m4(r: _Reader) -> M4:
    p = "m4_rig"
    rise = r.array(f"{p}.metrics.rise", lo=0.0, lo_open=True, min_len=2)
    if len(rise) != 2 or not rise[0] < rise[1] < 1:
        raise ConfigError(r.path(f"{p}.metrics.rise"), rise.tolist(),
                          "must be [low, high] with 0 < low < high < 1")
    sets = r.raw(f"{p}.gain_sets")
    if not isinstance(sets, list):
        raise ConfigError(r.path(f"{p}.gain_sets"), sets, "must be a list of {id, kp, ki, kd}")
    gain_sets, seen = [], set()
    for i, g in enumerate(sets):
        gp = f"{p}.gain_sets[{i}]"
        if not isinstance(g, dict):
            raise ConfigError(r.path(gp), g, "must be a mapping {id, kp, ki, kd}")
        gid = g.get("id")
        if not isinstance(gid, str) or not _ID_RE.fullmatch(gid) or gid in seen:
            raise ConfigError(r.path(gp + ".id"), gid,
                              "must be a new id matching [a-z][a-z0-9_]{0,39}")
        seen.add(gid)
        sub = _Reader(g, r.path(gp))
        gain_sets.append(GainSet(id=gid, kp=sub.num("kp"), ki=sub.num("ki"), kd=sub.num("kd")))
    t_end_long = r.pos(f"{p}.t_end_long")
    metrics_dt = r.pos(f"{p}.metrics_dt")
    _dt_below(r, f"{p}.metrics_dt", metrics_dt, t_end_long)
    t_end, dt = r.pos(f"{p}.t_end"), r.pos(f"{p}.dt")
    _dt_below(r, f"{p}.dt", dt, t_end)
    tb = r.array(f"{p}.tracking_band_Hz", lo=0.0, lo_open=True, min_len=2)
    if len(tb) != 2 or not tb[0] < tb[1]:
        raise ConfigError(r.path(f"{p}.tracking_band_Hz"), tb.tolist(),
                          "must be [f_lo, f_hi] with 0 < f_lo < f_hi (Hz)")
    ref = r.num(f"{p}.reference_step")
    if ref == 0:
        raise ConfigError(r.path(f"{p}.reference_step"), ref, "must be non-zero")
    if r.num(f"{p}.c") <= 0:
        raise ConfigError(r.path(f"{p}.c"), r.raw(f"{p}.c"),
                          "must be > 0: the reaction-curve and ultimate-gain tuning need a "
                          "decaying open-loop step")
    return M4(m=r.pos(f"{p}.m"), k=r.pos(f"{p}.k"), c=r.pos(f"{p}.c"), kp=r.num(f"{p}.kp"),
              ki=r.num(f"{p}.ki"), kd=r.num(f"{p}.kd"),
              plant_form=PlantForm(r.choice(f"{p}.plant_form", tuple(PlantForm))),
              t_end=t_end, dt=dt, t_end_long=t_end_long, metrics_dt=metrics_dt,
              long_n_points=r.integer(f"{p}.long_n_points", 100), reference_step=ref,
              stroke=r.pos(f"{p}.stroke_for_force_report"),
              force_frequencies_Hz=r.array(f"{p}.force_report_frequencies_Hz", lo=0.0),
              derivative_filter_N=r.pos(f"{p}.derivative_filter_N"),
              actuator_lag_tau=r.pos(f"{p}.actuator_lag_tau"),
              actuator_lag_tau_sensitivity=r.array(f"{p}.actuator_lag_tau_sensitivity", lo=0.0,
                                                   lo_open=True, unique=True),
              rise_limits=(float(rise[0]), float(rise[1])),
              settle_band=r.num(f"{p}.metrics.settle_band", lo=0.0, lo_open=True, hi=1.0,
                                hi_open=True),
              gain_sets=tuple(gain_sets), tracking_band_Hz=(float(tb[0]), float(tb[1])),
              tracking_tolerance=r.num(f"{p}.tracking_tolerance", lo=0.0, lo_open=True,
                                       hi=1.0, hi_open=True),
              M_s_max=r.num(f"{p}.M_s_max", lo=1.0, lo_open=True),
              overshoot_limit_pct=r.nonneg(f"{p}.overshoot_limit_pct"),
              gain_scan_factors=tuple(float(x) for x in r.array(
                  f"{p}.gain_scan_factors", lo=0.0, lo_open=True, unique=True)))


def _parse_m5(r: _Reader) -> M5:
    p = "m5_roller"
    variants = r.raw(f"{p}.variants")
    if variants != ["source_as_coded", "corrected"]:
        raise ConfigError(r.path(f"{p}.variants"), variants,
                          'must be ["source_as_coded", "corrected"] (both are always run)')
    return M5(m1=r.pos(f"{p}.m1"), m2=r.pos(f"{p}.m2"), k1=r.pos(f"{p}.k1"),
              k2=r.pos(f"{p}.k2"), c1=r.nonneg(f"{p}.c1"), c2=r.nonneg(f"{p}.c2"),
              J0=r.nonneg(f"{p}.J0"), d=r.pos(f"{p}.d"),
              d_sensitivity=r.array(f"{p}.d_sensitivity", lo=0.0, lo_open=True, unique=True),
              step_t_end=r.pos(f"{p}.step_t_end"),
              step_n_points=r.integer(f"{p}.step_n_points", 100),
              plausible_zetas=r.array(f"{p}.plausible_zetas", lo=0.0, lo_open=True, unique=True))


# --------------------------------------------------------------------------- costs


@dataclass(frozen=True)
class Cost:
    """One term of a cost estimate: ``amount = scale * value`` (or ``scale / value``)."""

    key: str
    value: float
    scale: float
    inverse: bool = False  # True for a step size (cost grows as it shrinks)
    #: further keys the amount is proportional to: (key, value, kind), kind None (the value),
    #: "length" (a list: its length) or "step" (the inverse)
    others: tuple = ()

    @property
    def amount(self) -> float:
        return self.scale / self.value if self.inverse else self.scale * self.value


#: time responses computed per M4 gain row (source, physical, ZN, Cohen-Coon, lagged ZN,
#: derivative on measurement, derivative filter) besides the user's gain sets
M4_FIXED_ROWS = 8
N_RIDE_MODELS = 3  # m2a, m2b, m3


def cost_estimates(inp: Inputs) -> dict[str, list[Cost]]:
    """Cost terms by budget key: time samples, frequency points, realisation samples."""
    rd, m1, m4, m5 = inp.road, inp.m1, inp.m4, inp.m5
    n_hist = len(rd.sine.time_history_speeds_km_h)
    n_bump = len(rd.bump.speeds_km_h)
    n_m4_rows = M4_FIXED_ROWS + len(m4.gain_sets)
    time = [
        Cost("m1_sdof.step.n_points", m1.step_n_points, len(m1.cases)),
        Cost("m1_sdof.free_vibration.n_points", m1.free_n_points, len(m1.free_zetas)),
        Cost("road.sine.time_history_dt", rd.sine.time_history_dt,
             2 * n_hist * rd.sine.time_history_t_end, inverse=True,  # m2b ODE + lsim
             others=(("road.sine.time_history_t_end", rd.sine.time_history_t_end, None),
                     ("road.sine.time_history_speeds_km_h",
                      rd.sine.time_history_speeds_km_h.tolist(), "length"))),
        Cost("road.bump.dt", rd.bump.dt, 5 * n_bump * rd.bump.t_end, inverse=True,
             others=(("road.bump.t_end", rd.bump.t_end, None),
                     ("road.bump.speeds_km_h", rd.bump.speeds_km_h.tolist(), "length"))),
        Cost("m4_rig.metrics_dt", m4.metrics_dt, n_m4_rows * m4.t_end_long, inverse=True,
             others=(("m4_rig.t_end_long", m4.t_end_long, None),)),
        Cost("m4_rig.long_n_points", m4.long_n_points, n_m4_rows),
        Cost("m5_roller.step_n_points", m5.step_n_points, 2 + 2 * len(m5.d_sensitivity)),
    ]
    n_speed = len(rd.random.speeds_km_h)
    freq = [
        Cost("m1_sdof.bode.n_points", m1.bode_n_points, len(m1.cases) + 2),
        Cost("m1_sdof.ratio_plots.n_points", m1.ratio_n_points, 2 * len(m1.ratio_zetas)),
        Cost("road.random.n_psd_points", rd.random.n_psd_points,
             N_RIDE_MODELS * n_speed + len(inp.m3.k2_cases) + 4),
    ]
    real = [Cost("road.random.realisation.duration", rd.random.realisation_duration,
                 N_RIDE_MODELS * rd.random.realisation_fs_Hz,
                 others=(("road.random.realisation.fs_Hz", rd.random.realisation_fs_Hz, None),))]
    return {"budget.max_time_samples": time, "budget.max_frequency_points": freq,
            "budget.max_realisation_samples": real}


def _check_budget(inp: Inputs) -> None:
    """Each budget against its terms: the refusal names every key of the estimate
    (:func:`vibreport.config.check_sizes`), the edited one first."""
    budgets = {"budget.max_time_samples": inp.budget.max_time_samples,
               "budget.max_frequency_points": inp.budget.max_frequency_points,
               "budget.max_realisation_samples": inp.budget.max_realisation_samples}
    rd = inp.road
    # the range parse accepts for each key (a value that fits the budget but not this is no fit)
    lowest = {"road.random.n_psd_points": 10, "m1_sdof.free_vibration.n_points": 2,
              "m1_sdof.step.n_points": 2, "m1_sdof.bode.n_points": 2,
              "m1_sdof.ratio_plots.n_points": 2, "m4_rig.long_n_points": 100,
              "m5_roller.step_n_points": 100,
              # with an auto band the record must still hold 10 cycles below the band's
              # highest possible edge, ISO 8608's largest spatial frequency at the speed
              "road.random.realisation.duration": (
                  10 / rd.random.f_min_Hz if rd.random.f_min_Hz is not None
                  else 10 / (rd.random.spatial_band[1] * rd.random.realisation_speed_km_h / 3.6)),
              # with an auto band, fs/2.5 must not cut the band below ISO 8608's range
              "road.random.realisation.fs_Hz": (
                  2 * rd.random.f_max_Hz if rd.random.f_max_Hz is not None
                  else 2.5 * rd.random.spatial_band[1] * rd.random.realisation_speed_km_h / 3.6)}
    highest = {"road.sine.time_history_dt": rd.sine.time_history_t_end,
               "road.bump.dt": rd.bump.t_end}
    for bkey, terms in cost_estimates(inp).items():
        total = sum(t.amount for t in terms)
        sizes = []
        for t in sorted(terms, key=lambda t: -t.amount):
            factors = [(t.key, t.value, "step" if t.inverse else None), *t.others]
            for key, value, kind in factors:
                kind = kind or ("count" if isinstance(value, int) else "number")
                sizes.append(linear_size(f"{ID}.{key}", value, t.amount, total, kind,
                                         lowest=lowest.get(key), highest=highest.get(key)))
        check_sizes(sizes, total, budgets[bkey], f"{ID}.{bkey}", what="samples"
                    if "samples" in bkey else "points", study=ID)
