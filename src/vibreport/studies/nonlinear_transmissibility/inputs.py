"""The config section of ``nonlinear_transmissibility``, parsed and checked once.

Every size a user can set (grid points, root-scan samples, time-domain runs,
harmonics, continuation steps) has a cost estimate checked against a budget key.
Imports numpy only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from enum import StrEnum

import numpy as np

from vibreport.config import ConfigError, Size, check_sizes
from vibreport.study import get_path

P = "nonlinear_transmissibility"


class Criterion(StrEnum):
    ENERGY = "energy"
    HARMONIC_BALANCE = "harmonic_balance"


class Damper(StrEnum):
    SOURCE = "source"
    ILLUSTRATIVE = "illustrative"


# --------------------------------------------------------------------------- dataclasses


@dataclass(frozen=True)
class Spring:
    ref_deflection: float  #: X_ref, m
    ref_force: float  #: N at X_ref for every m
    design_power: float

    def coefficient(self, m: float) -> float:
        """``k_m = ref_force / ref_deflection**m``, N/m^m."""
        return self.ref_force / self.ref_deflection**m


@dataclass(frozen=True)
class DamperLaw:
    ref_velocity: float  #: V_ref, m/s
    ref_force: float  #: N at V_ref for every n
    design_power: float

    def coefficient(self, n: float, ref_force: float | None = None) -> float:
        """``c_n = ref_force / ref_velocity**n``, N s^n/m^n."""
        return (self.ref_force if ref_force is None else ref_force) / self.ref_velocity**n


@dataclass(frozen=True)
class Linearization:
    spring: Criterion  #: drawn solid (the source's: energy)
    damper: Criterion  #: identical for the damper
    overlay: tuple[Criterion, ...]  #: drawn dashed


@dataclass(frozen=True)
class MN:
    m: float
    n: float


@dataclass(frozen=True)
class ForcedCase:
    m: float
    n: float
    damper: Damper
    P: tuple[float, ...]


@dataclass(frozen=True)
class TdPoint:
    m: float
    n: float
    damper: Damper
    P: float
    w: float


@dataclass(frozen=True)
class Sweep:
    m: float
    n: float
    damper: Damper
    P: float
    omega: tuple[float, float]
    step: float
    refine_step: float
    refine_window: float
    refine_near_folds: bool

    def coarse(self) -> np.ndarray:
        lo, hi = self.omega
        k = math.floor((hi - lo) / self.step + 1e-9)
        return lo + self.step * np.arange(k + 1)

    def max_points(self) -> int:
        """Upper bound of the points of one sweep direction (for the cost estimate)."""
        extra = 2 * math.ceil(2 * self.refine_window / self.refine_step) + 2
        lo, hi = self.omega
        coarse = math.floor((hi - lo) / self.step + 1e-9) + 1  # len(self.coarse()), not built
        return coarse + (extra if self.refine_near_folds else 0)


@dataclass(frozen=True)
class Overlay:
    X: float
    m: float
    n: tuple[float, ...]
    damper: Damper
    r: tuple[float, ...]
    criteria: tuple[Criterion, ...]


@dataclass(frozen=True)
class Reference:
    method: str
    rtol: float
    atol: float
    cases: tuple[str, ...]


@dataclass(frozen=True)
class TimeDomain:
    rtol: float
    atol: float
    regularization_rel: float
    regularization_check_rel: float
    steady_state_tol: float
    max_periods: int
    samples_per_period: int
    points: tuple[TdPoint, ...]
    sweep: Sweep
    unstable_start_omega: tuple[float, ...]
    prescribed_X_overlay: Overlay
    reference: Reference
    max_periods_budget: float
    n_shards: int = 1  #: shard jobs of the lanes (:mod:`.shards`); results do not depend on it


@dataclass(frozen=True)
class MhCase:
    m: float
    n: float
    damper: Damper
    P: float
    omega: tuple[float, float]


@dataclass(frozen=True)
class MultiHarmonic:
    n_harmonics: tuple[int, ...]
    td_check_omega: tuple[float, ...]  #: rad/s, time-domain runs compared with each path
    aft_samples: int
    cases: tuple[MhCase, ...]
    step: float
    max_steps: int
    max_cost: float


@dataclass(frozen=True)
class Sweeps:
    r: np.ndarray
    fig39_m: tuple[float, ...]
    fig39_X: np.ndarray
    fig310_n: float
    fig310_m: tuple[float, ...]
    fig310_X: tuple[float, ...]
    fig311_m: float
    fig311_n: tuple[float, ...]
    fig311_X: tuple[float, ...]
    fig312: MN
    fig312_X: tuple[float, ...]
    fig313_linear: MN
    fig313_nonlinear: MN
    fig313_X: tuple[float, ...]
    fig313_r0: np.ndarray
    fig314_r0: np.ndarray


@dataclass(frozen=True)
class Forced:
    illustrative_damper_ref_force: float
    cases: tuple[ForcedCase, ...]
    omega: np.ndarray
    criteria: tuple[Criterion, ...]
    decades: float
    samples: int
    max_root_evaluations: float


@dataclass(frozen=True)
class BaseExcitation:
    Y: float
    w_factors: tuple[float, float]
    road_class: str
    speed: float
    f_band_Hz: tuple[float, float]
    duration: float
    seed: int
    gravity: float
    ride_band_Hz: tuple[float, float]
    harmonics: int
    candidates: tuple[tuple[float, float, float], ...]


@dataclass(frozen=True)
class Inputs:
    mass: float
    spring: Spring
    damper: DamperLaw
    linearization: Linearization
    sweeps: Sweeps
    forced_response: Forced
    time_domain: TimeDomain
    multi_harmonic: MultiHarmonic
    base_excitation: BaseExcitation

    def k_m(self, m: float) -> float:
        return self.spring.coefficient(m)

    def c_n(self, n: float, damper: Damper | str = Damper.SOURCE) -> float:
        if Damper(damper) is Damper.ILLUSTRATIVE:
            return self.damper.coefficient(n, self.forced_response.illustrative_damper_ref_force)
        return self.damper.coefficient(n)

    @property
    def w_n0(self) -> float:
        """Linear reference ``sqrt(k_1/M)``, rad/s."""
        return math.sqrt(self.k_m(1.0) / self.mass)


# --------------------------------------------------------------------------- helpers


def _err(key: str, value, allowed: str):
    raise ConfigError(f"{P}.{key}", value, allowed)


def _pos(cfg: dict, key: str) -> float:
    v = get_path(cfg, key)
    if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v) or v <= 0:
        _err(key, v, "must be a finite number > 0")
    return float(v)


#: the documented ranges of the powers (schema and parse): within them the study works
M_RANGE = (0.25, 5.0)
N_RANGE = (0.1, 2.0)


def _power(value, key: str, kind: str | None = None) -> float:
    """A spring (``kind = "m"``) or damper (``"n"``) power inside its documented range.

    Without ``kind`` it is read from the key's last part (``.m``, ``.n``, ``[0]``/``[1]``
    of a time-domain point, ``design_power`` under spring/damper).
    """
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value) \
            or value <= 0:
        _err(key, value, "a power must be a finite number > 0")
    if kind is None:
        tail = key.split(".")[-1]
        kind = ("m" if tail.startswith("m") or "spring" in key or tail.endswith("[0]") else
                "n" if tail.startswith("n") or "damper" in key or tail.endswith("[1]") else None)
    if kind is not None:
        lo, hi = M_RANGE if kind == "m" else N_RANGE
        if not lo <= value <= hi:
            what = "spring power m" if kind == "m" else "damper power n"
            _err(key, value, f"the {what} must lie in [{lo:g}, {hi:g}], the range the study is "
                 "documented and tested for")
    return float(value)


def _positive(v, key: str, what: str = "") -> float:
    if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v) or v <= 0:
        _err(key, v, f"{what + ' ' if what else ''}must be a finite number > 0")
    return float(v)


def _positives(values, key: str) -> tuple[float, ...]:
    if not isinstance(values, list) or not values:
        _err(key, values, "must be a non-empty list of numbers > 0")
    for i, v in enumerate(values):
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v) or v <= 0:
            _err(f"{key}[{i}]", v, "must be a finite number > 0")
    return tuple(float(v) for v in values)


def _grid(g: dict, key: str, *, allow_zero_start: bool = False, max_num: int = 100_000) -> np.ndarray:
    start, stop, num = g.get("start"), g.get("stop"), g.get("num")
    spacing = g.get("spacing", "linear")
    if spacing not in ("linear", "log"):
        _err(f"{key}.spacing", spacing, "must be linear or log")
    lo_ok = start is not None and (start >= 0 if allow_zero_start and spacing == "linear"
                                   else start > 0)
    if not lo_ok:
        _err(f"{key}.start", start, "must be > 0" + (" (>= 0 on a linear grid)"
                                                      if allow_zero_start else ""))
    if stop is None or not stop > start:
        _err(f"{key}.stop", stop, f"must be > start = {start} (an increasing grid)")
    if isinstance(num, bool) or not isinstance(num, int) or num < 2:
        _err(f"{key}.num", num, "must be an integer >= 2 (an empty grid has no points)")
    if num > max_num:
        _err(f"{key}.num", num, f"must be <= {max_num}")
    if spacing == "log":
        return np.geomspace(float(start), float(stop), num)
    return np.linspace(float(start), float(stop), num)


def _wgrid(g: dict, key: str, w_n0: float) -> np.ndarray:
    """A frequency grid: ``start``/``stop`` in rad/s, or ``auto: [lo, hi]`` times ``w_n0``."""
    if "auto" in g:
        a = g["auto"]
        if not (isinstance(a, list) and len(a) == 2 and all(
                isinstance(x, int | float) and not isinstance(x, bool) and x > 0 for x in a)
                and a[1] > a[0]):
            _err(f"{key}.auto", a, "must be [lo, hi] with hi > lo > 0 (multiples of w_n0)")
        if "start" in g or "stop" in g:
            _err(key, g, "give either start/stop (rad/s) or auto (multiples of w_n0), not both")
        g = {**{k: v for k, v in g.items() if k != "auto"},
             "start": float(a[0]) * w_n0, "stop": float(a[1]) * w_n0}
    return _grid(g, key)


def _damper(v, key: str) -> Damper:
    try:
        return Damper(v)
    except ValueError:
        _err(key, v, "must be source or illustrative")


def _criteria(v, key: str) -> tuple[Criterion, ...]:
    if not isinstance(v, list) or not v:
        _err(key, v, "must be a non-empty list of energy, harmonic_balance")
    out = []
    for i, c in enumerate(v):
        try:
            out.append(Criterion(c))
        except ValueError:
            _err(f"{key}[{i}]", c, "must be energy or harmonic_balance")
    return tuple(out)


# --------------------------------------------------------------------------- parse


def parse(cfg: dict) -> Inputs:
    """Check the section and return the typed inputs; raise :class:`ConfigError`."""
    s = cfg["system"]
    for el in ("spring", "damper"):
        if s[el].get("form", "sign_preserving") != "sign_preserving":
            _err(f"system.{el}.form", s[el]["form"], "must be sign_preserving")
    mass = _pos(cfg, "system.mass")
    spring = Spring(_pos(cfg, "system.spring.ref_deflection"), _pos(cfg, "system.spring.ref_force"),
                     _power(s["spring"]["design_power"], "system.spring.design_power"))
    damper = DamperLaw(_pos(cfg, "system.damper.ref_velocity"), _pos(cfg, "system.damper.ref_force"),
                     _power(s["damper"]["design_power"], "system.damper.design_power"))
    lin = cfg["linearization"]
    primary = _criteria([lin["spring"]], "linearization.spring")[0]
    damper_crit = _criteria([lin.get("damper", "energy")], "linearization.damper")[0]
    overlay = _criteria(lin["overlay"], "linearization.overlay") if lin.get("overlay") else ()
    sw = _parse_sweeps(cfg["sweeps"])
    w_n0 = math.sqrt(spring.ref_force / spring.ref_deflection / mass)
    forced = _parse_forced(cfg["forced_response"], w_n0)
    mh = _parse_mh(cfg["multi_harmonic"])
    n_dec = 2 * len({P for c in forced.cases for P in c.P})  # decision runs (design, linear)
    td = _parse_td(cfg["time_domain"], extra_runs=len(mh.cases) * len(mh.td_check_omega) + n_dec)
    return Inputs(mass=mass, spring=spring, damper=damper,
                  linearization=Linearization(primary, damper_crit, overlay), sweeps=sw,
                  forced_response=forced, time_domain=td, multi_harmonic=mh,
                  base_excitation=_parse_base(cfg["base_excitation"]))


def _pair(v, key: str) -> tuple[float, float]:
    if not (isinstance(v, list) and len(v) == 2 and all(
            isinstance(x, int | float) and not isinstance(x, bool) and math.isfinite(x) and x > 0
            for x in v) and v[1] > v[0]):
        _err(key, v, "must be [lo, hi] with hi > lo > 0")
    return float(v[0]), float(v[1])


def _parse_base(c: dict) -> BaseExcitation:
    k = "base_excitation"
    cands = []
    for i, t in enumerate(c["candidates"]):
        if not isinstance(t, list) or len(t) != 3:
            _err(f"{k}.candidates[{i}]", t, "must be [m, n, c_scale]")
        cands.append((_power(t[0], f"{k}.candidates[{i}][0]", "m"),
                      _power(t[1], f"{k}.candidates[{i}][1]", "n"),
                      _positive(t[2], f"{k}.candidates[{i}][2]", "c_scale")))
    band = _pair(c["f_band_Hz"], f"{k}.f_band_Hz")
    ride = _pair(c["ride_band_Hz"], f"{k}.ride_band_Hz")
    g = c["gravity"]
    if isinstance(g, bool) or not isinstance(g, int | float) or not math.isfinite(g) or g < 0:
        _err(f"{k}.gravity", g, "must be a number >= 0 (0: no preload)")
    H = c["harmonics"]
    if isinstance(H, bool) or not isinstance(H, int) or not 1 <= H <= 16:
        _err(f"{k}.harmonics", H, "must be an integer 1 ... 16")
    seed = c["seed"]
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        _err(f"{k}.seed", seed, "must be an integer >= 0")
    dur = _positive(c["duration"], f"{k}.duration")
    if dur > 120:
        _err(f"{k}.duration", dur, "must be <= 120 s (the record costs 2 x duration x fs steps)")
    if str(c["road_class"]) not in "ABCDEFGH" or len(str(c["road_class"])) != 1:
        _err(f"{k}.road_class", c["road_class"], "must be an ISO 8608 class A ... H")
    return BaseExcitation(_positive(c["Y"], f"{k}.Y"), _pair(c["w_factors"], f"{k}.w_factors"),
                          str(c["road_class"]), _positive(c["speed"], f"{k}.speed"), band, dur,
                          int(seed), float(g), ride, int(H), tuple(cands))


def _parse_sweeps(c: dict) -> Sweeps:
    k = "sweeps"
    f9, f10, f11, f12, f13 = (c["fig_3_9_wn_vs_X"], c["fig_3_10_tr_vs_r_m"], c["fig_3_11_tr_vs_r_n"],
                              c["fig_3_12_tr_vs_r_X"], c["fig_3_13_linear_vs_nonlinear"])
    def powers(v, key, kind):
        return tuple(_power(x, f"{key}[{i}]", kind) for i, x in enumerate(v))

    if not f9["m"]:
        _err(f"{k}.fig_3_9_wn_vs_X.m", f9["m"], "must be a non-empty list of powers > 0")
    return Sweeps(
        r=_grid(c["r"], f"{k}.r"),
        fig39_m=powers(f9["m"], f"{k}.fig_3_9_wn_vs_X.m", "m"),
        fig39_X=_grid(f9["X"], f"{k}.fig_3_9_wn_vs_X.X"),
        fig310_n=_power(f10["n"], f"{k}.fig_3_10_tr_vs_r_m.n"),
        fig310_m=powers(f10["m"], f"{k}.fig_3_10_tr_vs_r_m.m", "m"),
        fig310_X=_positives(f10["X"], f"{k}.fig_3_10_tr_vs_r_m.X"),
        fig311_m=_power(f11["m"], f"{k}.fig_3_11_tr_vs_r_n.m"),
        fig311_n=powers(f11["n"], f"{k}.fig_3_11_tr_vs_r_n.n", "n"),
        fig311_X=_positives(f11["X"], f"{k}.fig_3_11_tr_vs_r_n.X"),
        fig312=MN(_power(f12["m"], f"{k}.fig_3_12_tr_vs_r_X.m"),
                  _power(f12["n"], f"{k}.fig_3_12_tr_vs_r_X.n")),
        fig312_X=_positives(f12["X"], f"{k}.fig_3_12_tr_vs_r_X.X"),
        fig313_linear=MN(_power(f13["linear"]["m"], f"{k}.fig_3_13_linear_vs_nonlinear.linear.m"),
                         _power(f13["linear"]["n"], f"{k}.fig_3_13_linear_vs_nonlinear.linear.n")),
        fig313_nonlinear=MN(
            _power(f13["nonlinear"]["m"], f"{k}.fig_3_13_linear_vs_nonlinear.nonlinear.m"),
            _power(f13["nonlinear"]["n"], f"{k}.fig_3_13_linear_vs_nonlinear.nonlinear.n")),
        fig313_X=_positives(f13["X"], f"{k}.fig_3_13_linear_vs_nonlinear.X"),
        fig313_r0=_grid(f13["r0"], f"{k}.fig_3_13_linear_vs_nonlinear.r0"),
        fig314_r0=_grid(c["fig_3_14_zoom"]["r0"], f"{k}.fig_3_14_zoom.r0", allow_zero_start=True),
    )


def _parse_forced(c: dict, w_n0: float) -> Forced:
    k = "forced_response"
    _positives([c["illustrative_damper_ref_force"]], f"{k}.illustrative_damper_ref_force")
    cases = []
    if not c["cases"]:
        _err(f"{k}.cases", c["cases"], "must be a non-empty list")
    for i, cs in enumerate(c["cases"]):
        key = f"{k}.cases[{i}]"
        Ps = cs["P"] if isinstance(cs["P"], list) else [cs["P"]]
        cases.append(ForcedCase(_power(cs["m"], f"{key}.m"), _power(cs["n"], f"{key}.n"),
                                _damper(cs["damper"], f"{key}.damper"), _positives(Ps, f"{key}.P")))
    omega = _wgrid(c["omega"], f"{k}.omega", w_n0)
    crit = _criteria(c["criteria"], f"{k}.criteria")
    rs = c["root_scan"]
    decades = rs["decades_below_XD"]
    if not (isinstance(decades, int | float) and 1 <= decades <= 30):
        _err(f"{k}.root_scan.decades_below_XD", decades, "must be between 1 and 30")
    samples = rs["samples"]
    if isinstance(samples, bool) or not isinstance(samples, int) or samples < 100:
        _err(f"{k}.root_scan.samples", samples, "must be an integer >= 100")
    budget = float(c["max_root_evaluations"])
    n_runs = sum(len(cs.P) for cs in cases) * len(crit)
    cost = float(n_runs) * len(omega) * samples
    if cost > budget:
        _refuse_root_scan(c, cases, len(crit), len(omega), samples, cost, budget)
    return Forced(float(c["illustrative_damper_ref_force"]), tuple(cases), omega, crit,
                  float(decades), int(samples), budget)


def _parse_td(c: dict, extra_runs: int = 0) -> TimeDomain:
    k = "time_domain"
    for key in ("rtol", "atol", "regularization_rel", "regularization_check_rel",
                "steady_state_tol"):
        v = c[key]
        if isinstance(v, bool) or not (isinstance(v, int | float) and 0 < v < 1):
            _err(f"{k}.{key}", v, "must be between 0 and 1 (exclusive)")
    mp, sp = c["max_periods"], c["samples_per_period"]
    if isinstance(mp, bool) or not isinstance(mp, int) or mp < 1:
        _err(f"{k}.max_periods", mp, "must be an integer >= 1")
    if isinstance(sp, bool) or not isinstance(sp, int) or sp < 16:
        _err(f"{k}.samples_per_period", sp, "must be an integer >= 16")
    points = []
    for i, p in enumerate(c["points"]):
        key = f"{k}.points[{i}]"
        if not isinstance(p, list) or len(p) != 5:
            _err(key, p, "must be [m, n, damper, P, w]")
        points.append(TdPoint(_power(p[0], f"{key}[0]"), _power(p[1], f"{key}[1]"),
                              _damper(p[2], f"{key}[2]"),
                              _positive(p[3], f"{key}[3]", "P (N)"),
                              _positive(p[4], f"{key}[4]", "w (rad/s)")))
    s = c["sweep"]
    om = _positives(s["omega"], f"{k}.sweep.omega")
    if len(om) != 2 or not om[1] > om[0]:
        _err(f"{k}.sweep.omega", s["omega"], "must be [start, stop] with stop > start > 0")
    sweep = Sweep(_power(s["m"], f"{k}.sweep.m"), _power(s["n"], f"{k}.sweep.n"),
                  _damper(s["damper"], f"{k}.sweep.damper"), _positive(s["P"], f"{k}.sweep.P"),
                  (om[0], om[1]), _positive(s["step"], f"{k}.sweep.step"),
                  _positive(s["refine_step"], f"{k}.sweep.refine_step"),
                  _positive(s["refine_window"], f"{k}.sweep.refine_window"),
                  bool(s["refine_near_folds"]))
    uso = _positives(c["unstable_start_omega"], f"{k}.unstable_start_omega") \
        if c["unstable_start_omega"] else ()
    o = c["prescribed_X_overlay"]
    overlay = Overlay(_positive(o["X"], f"{k}.prescribed_X_overlay.X"),
                      _power(o["m"], f"{k}.prescribed_X_overlay.m"),
                      tuple(_power(x, f"{k}.prescribed_X_overlay.n[{i}]", "n")
                            for i, x in enumerate(o["n"])),
                      _damper(o["damper"], f"{k}.prescribed_X_overlay.damper"),
                      _positives(o["r"], f"{k}.prescribed_X_overlay.r"),
                      _criteria(o["criteria"], f"{k}.prescribed_X_overlay.criteria"))
    ref = c["reference"]
    ref_cases = tuple(ref["cases"])
    n_cases = _count_cases(points, uso_count=0)
    for i, cid in enumerate(ref_cases):
        ok = isinstance(cid, str) and cid.startswith("T") and cid[1:].isdigit() \
            and 1 <= int(cid[1:]) <= n_cases
        if not ok:
            _err(f"{k}.reference.cases[{i}]", cid,
                 f"must be a case id T1 ... T{n_cases} (upper bound; ids follow the roots)")
    reference = Reference(str(ref["method"]), float(ref["rtol"]), float(ref["atol"]), ref_cases)
    budget = float(c["max_periods_budget"])
    ns = c["n_shards"]
    if isinstance(ns, bool) or not isinstance(ns, int) or ns < 1:
        _err(f"{k}.n_shards", ns, "must be an integer >= 1")
    td = TimeDomain(float(c["rtol"]), float(c["atol"]), float(c["regularization_rel"]),
                    float(c["regularization_check_rel"]), float(c["steady_state_tol"]), int(mp),
                    int(sp), tuple(points), sweep, uso, overlay, reference, budget, ns)
    lanes = td_lanes_upper_bound(td) + extra_runs  # + multi_harmonic.td_check_omega runs
    if ns > lanes:
        _err(f"{k}.n_shards", ns, f"must be at most {lanes}, the most time-domain lanes this "
             "config can have (a sweep direction is one lane)")
    runs = td_runs_upper_bound(td) + extra_runs  # + multi_harmonic.td_check_omega runs
    cost = runs * td.max_periods
    if cost > budget:
        _refuse_time_domain(c, td, extra_runs, cost, budget)
    return td


# --------------------------------------------------------------------- budget refusals
# Each names every key of its estimate (vibreport.config.check_sizes): the edited one
# first, each with the largest (smallest for a step) value that fits, or "no value fits".


def _refuse_root_scan(c: dict, cases, n_crit: int, n_omega: int, samples: int, cost: float,
                      budget: float) -> None:
    k = "forced_response"
    per_case = [len(cs.P) for cs in cases]
    n_p = sum(per_case)
    sizes = [
        Size(f"{P}.{k}.omega.num", c["omega"]["num"], lambda x: n_p * n_crit * x * samples,
             lowest=2),
        Size(f"{P}.{k}.root_scan.samples", samples, lambda x: n_p * n_crit * n_omega * x,
             lowest=100),
        Size(f"{P}.{k}.cases", c["cases"],
             lambda n: sum(per_case[:n]) * n_crit * n_omega * samples, "length"),
        Size(f"{P}.{k}.criteria", c["criteria"], lambda n: n_p * n * n_omega * samples,
             "length"),
    ]
    check_sizes(sizes, cost, budget, f"{P}.{k}.max_root_evaluations",
                what="root-scan evaluations of G (cases x P x criteria x omega.num x samples)",
                study=P)


def _refuse_time_domain(c: dict, td: TimeDomain, extra_runs: int, cost: float,
                        budget: float) -> None:
    k = "time_domain"
    mp = td.max_periods

    def runs(**changes) -> int:
        t = replace(td, **changes)
        return td_runs_upper_bound(t) + extra_runs

    o, sw = td.prescribed_X_overlay, td.sweep
    sizes = [
        Size(f"{P}.{k}.max_periods", c["max_periods"], lambda x: runs() * x),
        Size(f"{P}.{k}.points", c["points"], lambda n: runs(points=td.points[:n]) * mp,
             "length"),
        Size(f"{P}.{k}.sweep.step", c["sweep"]["step"],
             lambda x: runs(sweep=replace(sw, step=float(x))) * mp, "step",
             highest=sw.omega[1] - sw.omega[0]),
        Size(f"{P}.{k}.sweep.omega[1]", c["sweep"]["omega"][1],
             lambda x: runs(sweep=replace(sw, omega=(sw.omega[0], float(x)))) * mp, "number",
             lowest=sw.omega[0] + sw.step),
        Size(f"{P}.{k}.prescribed_X_overlay.r", c["prescribed_X_overlay"]["r"],
             lambda n: runs(prescribed_X_overlay=replace(o, r=o.r[:n])) * mp, "length"),
    ]
    if sw.refine_near_folds:
        sizes[3:3] = [
            Size(f"{P}.{k}.sweep.refine_step", c["sweep"]["refine_step"],
                 lambda x: runs(sweep=replace(sw, refine_step=float(x))) * mp, "step",
                 highest=sw.refine_window),
            Size(f"{P}.{k}.sweep.refine_window", c["sweep"]["refine_window"],
                 lambda x: runs(sweep=replace(sw, refine_window=float(x))) * mp, "number",
                 lowest=sw.refine_step)]
    if td.unstable_start_omega:
        sizes.append(Size(f"{P}.{k}.unstable_start_omega", c["unstable_start_omega"],
                          lambda n: runs(unstable_start_omega=td.unstable_start_omega[:n]) * mp,
                          "length", lowest=0))
    check_sizes(sizes, cost, budget, f"{P}.{k}.max_periods_budget",
                what="periods to integrate (worst case: runs x max_periods)", study=P)


def _refuse_continuation(c: dict, n_cases: int, cost: float, budget: float) -> None:
    k = "multi_harmonic"
    nh, ms, aft = c["n_harmonics"], c["max_steps"], c["aft_samples"]

    def cost_of(nh=nh, ms=ms, aft=aft, n_cases=n_cases) -> float:
        return float(n_cases) * sum((2 * h) ** 2 for h in nh) * ms * aft

    sizes = [
        Size(f"{P}.{k}.n_harmonics", nh, lambda n: cost_of(nh=nh[:n]), "length"),
        Size(f"{P}.{k}.max_steps", ms, lambda x: cost_of(ms=x), lowest=10),
        Size(f"{P}.{k}.aft_samples", aft, lambda x: cost_of(aft=x),
             lowest=4 * (2 * max(nh) - 1) + 2),
        Size(f"{P}.{k}.cases", c["cases"], lambda n: cost_of(n_cases=n), "length"),
    ]
    check_sizes(sizes, cost, budget, f"{P}.{k}.max_cost",
                what="continuation operations (cases x sum of (2 n_h)^2 x max_steps x "
                     "aft_samples)", study=P)


def _count_cases(points, uso_count: int) -> int:
    """Upper bound of the case ids: three roots per point at most (two stable)."""
    return 2 * len(points) + uso_count


def td_runs_upper_bound(td: TimeDomain) -> int:
    """Worst-case number of steady-state runs of the time-domain part."""
    n_reg = sum(1 for p in td.points if p.n < 1)
    o = td.prescribed_X_overlay
    overlay = len(o.n) * len(o.r) * len(o.criteria)
    return (2 * len(td.points) + n_reg + 2 * td.sweep.max_points() + len(td.unstable_start_omega)
            + overlay)


def td_lanes_upper_bound(td: TimeDomain) -> int:
    """Worst-case number of lanes (independent runs; each sweep direction is one lane)."""
    return td_runs_upper_bound(td) - 2 * td.sweep.max_points() + 2


def _parse_mh(c: dict) -> MultiHarmonic:
    k = "multi_harmonic"
    nh = c["n_harmonics"]
    if not isinstance(nh, list) or not nh:
        _err(f"{k}.n_harmonics", nh, "must be a non-empty list of integers >= 1")
    for i, h in enumerate(nh):
        if isinstance(h, bool) or not isinstance(h, int) or h < 1:
            _err(f"{k}.n_harmonics[{i}]", h, "must be an integer >= 1 (zero harmonics solve nothing)")
        if i and h <= nh[i - 1]:
            _err(f"{k}.n_harmonics[{i}]", h, f"must be > {nh[i - 1]} (strictly increasing)")
    aft = c["aft_samples"]
    need = 4 * (2 * max(nh) - 1) + 2
    if isinstance(aft, bool) or not isinstance(aft, int) or aft < need:
        _err(f"{k}.aft_samples", aft,
             f"must be an integer >= {need} (4 samples per highest harmonic, no aliasing)")
    cases = []
    for i, cs in enumerate(c["cases"]):
        key = f"{k}.cases[{i}]"
        om = _positives(cs["omega"], f"{key}.omega")
        if len(om) != 2 or not om[1] > om[0]:
            _err(f"{key}.omega", cs["omega"], "must be [start, stop] with stop > start > 0")
        cases.append(MhCase(_power(cs["m"], f"{key}.m"), _power(cs["n"], f"{key}.n"),
                            _damper(cs["damper"], f"{key}.damper"),
                            _positive(cs["P"], f"{key}.P"), (om[0], om[1])))
    step = _positive(c["step"], f"{k}.step")
    ms = c["max_steps"]
    if isinstance(ms, bool) or not isinstance(ms, int) or ms < 10:
        _err(f"{k}.max_steps", ms, "must be an integer >= 10")
    budget = float(c["max_cost"])
    per = sum((2 * h) ** 2 for h in nh) * ms * aft
    cost = float(len(cases)) * per
    if cost > budget:
        _refuse_continuation(c, len(cases), cost, budget)
    chk = _positives(c["td_check_omega"], f"{k}.td_check_omega") if c["td_check_omega"] else ()
    return MultiHarmonic(tuple(int(h) for h in nh), chk, int(aft), tuple(cases), step, int(ms),
                         budget)
