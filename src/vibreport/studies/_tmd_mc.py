"""tuned_mass_dampers helpers: the Monte Carlo plan, its cost, and the runs behind Figs 4 and 6.

Two calibrations of the force level (spec 2.10):

* ``sample_max`` (S): the unit forces are scaled so that the mean 30-min sample
  maximum of ``Omega_O^2 |x1|`` without TMD equals ``a_ref``; peaks are means of
  sample maxima;
* ``gaussian`` (G): ``S_F = sigma_ref^2 / I_ref`` with
  ``sigma_ref = a_ref g_n/(g_p Omega_O^2)`` and
  ``I_ref = Int_band dw/((K - M w^2)^2 + (C w)^2)``; peaks are ``g_p sigma``.

Common random numbers: one set of unit forces per case, reused for every damper,
level, calibration and scan value.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from vibreport.numerics.monte_carlo import (
    LaneStats,
    TmdSpec,
    mean_ci,
    simulate,
    synthesize_unit_forces,
    system_matrices,
)
from vibreport.numerics.random_vibration import band_variance
from vibreport.studies._tmd_chain import Damper, System, damper_from_cfg, system_from_cfg

CALIBRATIONS = ("sample_max", "gaussian")
CASES = ("fig4", "fig6")
SCANS = {"fig4_C": ("fig4", "v2"), "fig6_C": ("fig6", "v2"), "fig6_Fr": ("fig6", "friction")}
METHOD = {"sample_max": "mean_of_sample_max", "gaussian": "gaussian_peak_factor"}


@dataclass(frozen=True)
class Grid:
    """Time grid of one case: ``n_steps`` steps of ``dt`` s, ``n_warm`` discarded."""

    dt: float
    n_steps: int
    n_warm: int

    def halved(self) -> Grid:
        return Grid(self.dt / 2, 2 * self.n_steps, 2 * self.n_warm)


def case_grid(sim: dict, sys: System) -> Grid:
    """``dt = T_O/dt_per_period``; period ``warmup + record`` (exactly ``n_steps dt``)."""
    dt_nom = 1.0 / (sys.fO * sim["dt_per_period"])
    P = sim["warmup_s"] + sim["record_s"]
    n_steps = round(P / dt_nom)
    dt = P / n_steps
    return Grid(dt, n_steps, round(sim["warmup_s"] / dt))


def calibrations(sim: dict) -> tuple[str, ...]:
    """Calibrations to run: the figure basis first, the other one if asked."""
    first = sim["calibration"]
    other = [c for c in CALIBRATIONS if c != first]
    return (first, *other) if sim["run_both_calibrations"] else (first,)


def case_levels(cfg: dict, case: str) -> list[float]:
    return [float(a) for a in cfg[cfg["simulation"]["cases"][case]["system"]]["aref_levels_mg"]]


def estimate_cost(cfg: dict) -> dict[str, int]:
    """Sample-steps of every part of the Monte Carlo (before running it)."""
    sim = cfg["simulation"]
    n, n_cal = sim["n_samples"], len(calibrations(sim))
    cost: dict[str, int] = {}
    for case in CASES:
        c = sim["cases"][case]
        sys = system_from_cfg(cfg, c["system"])
        g = case_grid(sim, sys)
        n_lev = len(case_levels(cfg, case))
        lanes = n  # no TMD, unit force
        for d in c["dampers"]:
            lanes += n if d["type"] == "linear" else n * n_lev * n_cal
        cost[case] = lanes * g.n_steps
    for name, (case, _) in SCANS.items():
        sys = system_from_cfg(cfg, sim["cases"][case]["system"])
        g = case_grid(sim, sys)
        cost[name] = len(sim["optimisation_scans"][name]["values"]) * n * n_cal * g.n_steps
    sys6 = system_from_cfg(cfg, sim["cases"]["fig6"]["system"])
    nh = sim["dt_halving_check_samples"]
    n_nonlin = sum(d["type"] != "linear" for d in sim["cases"]["fig6"]["dampers"])
    cost["dt_halving"] = n_nonlin * 2 * min(nh, n) * (1 + 2) * case_grid(sim, sys6).n_steps
    return cost


# --------------------------------------------------------------------------- results


@dataclass(frozen=True)
class PointResult:
    """Monte Carlo result of one damper at one level and calibration.

    Peaks in milli-g and m with 95 % confidence half-widths; ``sigma_*`` are the
    rms over samples of the per-sample standard deviations (m).
    """

    case: str
    damper: str
    label: str
    param: float
    aref_mg: float
    calibration: str
    a_peak_mg: float
    a_peak_ci_mg: float
    xr_peak_m: float
    xr_peak_ci_m: float
    sigma_1_m: float
    sigma_1_ci_m: float
    sigma_r_m: float
    n_samples: int
    batch_sd_a_mg: float
    peak_factor_x1: float
    peak_factor_xr: float


def _rms_ci(sig: np.ndarray) -> tuple[float, float]:
    """rms of per-sample sigmas and its 95 % half-width (delta method on the mean variance)."""
    m, h = mean_ci(sig**2)
    r = float(np.sqrt(m))
    return r, 0.5 * h / r


def _batch_sd(values: np.ndarray, batch: int) -> float:
    nb = values.size // batch
    if nb < 2:
        return float("nan")
    means = values[: nb * batch].reshape(nb, batch).mean(axis=1)
    return float(means.std(ddof=1))


def _point(case, damper_kind, label, param, aref, cal, sys: System, st: LaneStats, sel, scale,
           batch) -> PointResult:
    mx1 = st.max_x1[sel] * scale
    mxr = st.max_xr[sel] * scale
    s1 = st.sigma_1[sel] * scale
    sr = st.sigma_r[sel] * scale
    a_s = sys.to_mg(mx1)
    r1, h1 = _rms_ci(s1)
    rr, hr = _rms_ci(sr) if np.any(sr > 0) else (0.0, 0.0)
    if cal == "sample_max":
        a, ha = mean_ci(a_s)
        x, hx = mean_ci(mxr)
    else:
        a, ha = float(sys.to_mg(sys.g_p * r1)), float(sys.to_mg(sys.g_p * h1))
        x, hx = sys.g_p * rr, sys.g_p * hr
    return PointResult(
        case=case, damper=damper_kind, label=label, param=param, aref_mg=aref, calibration=cal,
        a_peak_mg=a, a_peak_ci_mg=ha, xr_peak_m=x, xr_peak_ci_m=hx, sigma_1_m=r1,
        sigma_1_ci_m=h1, sigma_r_m=rr, n_samples=int(np.size(mx1)),
        batch_sd_a_mg=_batch_sd(a_s, batch) if cal == "sample_max" else float("nan"),
        peak_factor_x1=float(np.mean(mx1 / s1)),
        peak_factor_xr=float(np.mean(mxr / sr)) if np.all(sr > 0) else float("nan"),
    )


@dataclass
class CaseRun:
    """Everything simulated for one case (Fig. 4 or Fig. 6)."""

    case: str
    sys: System
    grid: Grid
    levels: list[float]
    dampers: list[Damper]
    forces: np.ndarray
    scale: dict[str, np.ndarray] = field(default_factory=dict)  # calibration -> per level
    I_ref: float = 0.0
    none_stats: LaneStats | None = None
    points: list[PointResult] = field(default_factory=list)
    sample_steps: int = 0

    def scale_for(self, cal: str, aref_mg: float) -> float:
        """Force factor (on the unit force) of a level under a calibration."""
        if cal == "sample_max":
            mean_max = float(np.mean(self.none_stats.max_x1))
            return float(self.sys.sigma1_ref(aref_mg) * self.sys.g_p / mean_max)
        S_F = float(self.sys.sigma1_ref(aref_mg)) ** 2 / self.I_ref
        return float(np.sqrt(S_F))


def _band(sim: dict, sys: System) -> tuple[float, float]:
    lo, hi = sim["force_band_over_OmegaO"]
    return lo * sys.Omega, hi * sys.Omega


def run_case(cfg: dict, case: str) -> CaseRun:
    """No TMD, every damper of the case at every level and calibration."""
    sim = cfg["simulation"]
    c = sim["cases"][case]
    sys = system_from_cfg(cfg, c["system"])
    grid = case_grid(sim, sys)
    lo, hi = _band(sim, sys)
    n = sim["n_samples"]
    forces = synthesize_unit_forces(n, grid.n_steps, grid.dt, lo, hi,
                                    [sim["seed"], CASES.index(case)])
    run = CaseRun(case, sys, grid, case_levels(cfg, case),
                  [damper_from_cfg(sys, d) for d in c["dampers"]], forces)
    prim = sys.primary()
    A, b = system_matrices(prim, TmdSpec("none"))
    run.I_ref = band_variance(A, b, np.eye(4)[0], 1.0, lo, hi, points=[sys.Omega])
    run.none_stats = simulate(prim, TmdSpec("none"), forces, grid.dt, grid.n_warm)
    run.sample_steps += n * grid.n_steps
    cals = calibrations(sim)
    batch = sim["batch_size"]
    all_s = np.arange(n)
    for cal in cals:
        for a in run.levels:
            run.points.append(_point(case, "none", "no TMD", 0.0, a, cal, sys, run.none_stats,
                                     all_s, run.scale_for(cal, a), batch))
    for d in run.dampers:
        spec = d.tmd_spec(sys)
        if d.kind == "linear":  # linear: one unit run, results scale with the force
            st = simulate(prim, spec, forces, grid.dt, grid.n_warm)
            run.sample_steps += n * grid.n_steps
            for cal in cals:
                for a in run.levels:
                    run.points.append(_point(case, d.kind, d.label, d.p, a, cal, sys, st, all_s,
                                             run.scale_for(cal, a), batch))
            continue
        combos = [(cal, a) for cal in cals for a in run.levels]
        lane_sample = np.tile(all_s, len(combos))
        lane_scale = np.repeat([run.scale_for(cal, a) for cal, a in combos], n)
        st = simulate(prim, spec, forces, grid.dt, grid.n_warm, lane_sample, lane_scale)
        run.sample_steps += lane_sample.size * grid.n_steps
        for i, (cal, a) in enumerate(combos):
            sel = slice(i * n, (i + 1) * n)
            run.points.append(_point(case, d.kind, d.label, d.p, a, cal, sys, st, sel, 1.0,
                                     batch))
    return run


def run_scan(cfg: dict, name: str, run: CaseRun) -> list[PointResult]:
    """A simulated scan of ``C`` (V^2) or ``F_r`` (friction) at one level."""
    sim = cfg["simulation"]
    _, kind = SCANS[name]
    scan = sim["optimisation_scans"][name]
    base = next((d for d in run.dampers if d.kind == kind), None)
    f = base.f if base is not None else 1.0 / (1.0 + run.sys.mu)
    values = [float(v) for v in scan["values"]]
    aref = float(scan["aref_mg"])
    n = sim["n_samples"]
    cals = calibrations(sim)
    combos = [(cal, v) for cal in cals for v in values]
    lane_sample = np.tile(np.arange(n), len(combos))
    lane_scale = np.repeat([run.scale_for(cal, aref) for cal, _ in combos], n)
    lane_p = np.repeat([v for _, v in combos], n)
    spec = Damper(kind, f, values[0]).tmd_spec(run.sys)
    st = simulate(run.sys.primary(), spec, run.forces, run.grid.dt, run.grid.n_warm,
                  lane_sample, lane_scale, lane_p)
    run.sample_steps += lane_sample.size * run.grid.n_steps
    out = []
    for i, (cal, v) in enumerate(combos):
        d = Damper(kind, f, v)
        out.append(_point(name, kind, d.label, v, aref, cal, run.sys, st,
                          slice(i * n, (i + 1) * n), 1.0, sim["batch_size"]))
    return out


def dt_halving(cfg: dict, run: CaseRun, aref_mg: float) -> list[dict]:
    """Nonlinear dampers of a case at ``dt`` and ``dt/2`` on the same continuous forces."""
    sim = cfg["simulation"]
    nh = min(sim["dt_halving_check_samples"], sim["n_samples"])
    lo, hi = _band(sim, run.sys)
    rows = []
    for grid in (run.grid, run.grid.halved()):
        forces = synthesize_unit_forces(nh, grid.n_steps, grid.dt, lo, hi,
                                        [sim["seed"], CASES.index(run.case)])
        for d in run.dampers:
            if d.kind == "linear":
                continue
            for cal in ("sample_max", "gaussian"):
                sc = np.full(nh, run.scale_for(cal, aref_mg))
                st = simulate(run.sys.primary(), d.tmd_spec(run.sys), forces, grid.dt,
                              grid.n_warm, None, sc)
                run.sample_steps += nh * grid.n_steps
                p = _point(run.case, d.kind, d.label, d.p, aref_mg, cal, run.sys, st,
                           slice(0, nh), 1.0, nh)
                rows.append({"case": run.case, "damper": d.kind, "calibration": cal,
                             "aref_mg": aref_mg, "dt_s": grid.dt, "a_peak_mg": p.a_peak_mg,
                             "xr_peak_m": p.xr_peak_m, "n_samples": nh})
    return rows
