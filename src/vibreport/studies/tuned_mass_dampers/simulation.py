"""tuned_mass_dampers simulation: the Monte Carlo runs behind Figs 4 and 6 (cost: :mod:`.inputs`).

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

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from vibreport.numerics.monte_carlo import (
    LaneStats,
    TmdSpec,
    mean_ci,
    simulate,
    synthesize_unit_forces,
    system_matrices,
)
from vibreport.numerics.random_vibration import band_variance
from vibreport.progress import progress
from vibreport.shards import shard_rows

from .chain import Damper, damper_of, primary
from .inputs import (
    CASES,
    SCANS,
    Grid,
    Inputs,
    Simulation,
    System,
    calibrations,
    case_grid,
    case_levels,
    system_of,
)
from .shards import Task, n_combos, tasks

METHOD = {"sample_max": "mean_of_sample_max", "gaussian": "gaussian_peak_factor"}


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
    #: per-sample peak of Omega_O^2 |x1| (milli-g) and sigma of x1 (m), for paired comparisons
    a_samples_mg: np.ndarray = field(default=None, repr=False, compare=False)
    s1_samples_m: np.ndarray = field(default=None, repr=False, compare=False)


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
        a_samples_mg=np.asarray(a_s, dtype=float), s1_samples_m=np.asarray(s1, dtype=float),
    )


@dataclass
class CaseRun:
    """Everything simulated for one case (Fig. 4 or Fig. 6)."""

    case: str
    sys: System
    grid: Grid
    levels: list[float]
    dampers: list[Damper]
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


def _band(sim: Simulation, sys: System) -> tuple[float, float]:
    lo, hi = sim.force_band_over_OmegaO
    return lo * sys.Omega, hi * sys.Omega


# --------------------------------------------------------------------------- tasks and shards


def _combos(inp: Inputs, task: Task, run: CaseRun) -> tuple[TmdSpec, list[float], list[float]]:
    """The task's TMD and, per lane combination, the force scale and the damper parameter."""
    if task.kind == "none":
        return TmdSpec("none"), [1.0], [0.0]
    if task.scan is not None:
        scan = inp.simulation.optimisation_scans[task.scan]
        values = [float(v) for v in scan.values]
        combos = [(cal, v) for cal in calibrations(inp.simulation) for v in values]
        spec = Damper(task.kind, _scan_f(run, task.kind), values[0]).tmd_spec(run.sys)
        return (spec, [run.scale_for(cal, float(scan.aref_mg)) for cal, _ in combos],
                [v for _, v in combos])
    d = run.dampers[task.damper]
    spec = d.tmd_spec(run.sys)
    if d.kind == "linear":  # linear: one unit run, results scale with the force
        return spec, [1.0], [spec.p]
    combos = [(cal, a) for cal in calibrations(inp.simulation) for a in run.levels]
    return spec, [run.scale_for(cal, a) for cal, a in combos], [spec.p] * len(combos)


def case_forces(inp: Inputs, case: str, rows: tuple[int, int] | None = None) -> np.ndarray:
    """Unit forces of a case's samples (``rows``: samples a..b-1, bit-identical)."""
    sim = inp.simulation
    sys = system_of(inp, sim.cases[case].system)
    grid = case_grid(sim, sys)
    lo, hi = _band(sim, sys)
    return synthesize_unit_forces(sim.n_samples, grid.n_steps, grid.dt, lo, hi,
                                  [sim.seed, CASES.index(case)], rows=rows)


def run_task(inp: Inputs, task: Task, run: CaseRun, rows: tuple[int, int],
             forces: np.ndarray | None = None) -> LaneStats:
    """Lane statistics of a task for samples ``rows`` (combination-major lanes).

    A phase-2 task needs ``run.none_stats`` (all samples). ``forces``: the case's
    unit forces of exactly these samples (default: synthesised here).
    """
    spec, scales, params = _combos(inp, task, run)
    a, b = rows
    if forces is None:
        forces = case_forces(inp, task.case, rows)
    m = b - a
    return simulate(primary(run.sys), spec, forces, run.grid.dt, run.grid.n_warm,
                    np.tile(np.arange(m), len(scales)), np.repeat(scales, m),
                    np.repeat(params, m))


def merge_stats(parts: list[LaneStats], n_combos: int) -> LaneStats:
    """The shards' lane statistics (in shard order) in the layout of one unsharded run."""
    def cat(q):
        return np.concatenate([getattr(p, q).reshape(n_combos, -1) for p in parts],
                              axis=1).ravel()
    return LaneStats(cat("max_x1"), cat("max_xr"), cat("sigma_1"), cat("sigma_r"),
                     parts[0].n_steps)


def new_case_run(inp: Inputs, case: str) -> CaseRun:
    """A case's system, grid, levels and dampers (nothing simulated yet)."""
    sim = inp.simulation
    c = sim.cases[case]
    sys = system_of(inp, c.system)
    grid = case_grid(sim, sys)
    lo, hi = _band(sim, sys)
    run = CaseRun(case, sys, grid, case_levels(inp, case), [damper_of(sys, d) for d in c.dampers])
    A, b = system_matrices(primary(sys), TmdSpec("none"))
    run.I_ref = band_variance(A, b, np.eye(4)[0], 1.0, lo, hi, points=[sys.Omega])
    return run


#: ``stats(task, run) -> LaneStats`` of all samples: run here, or merged from shard files
StatsProvider = Callable[[Task, "CaseRun"], LaneStats]


def in_process(inp: Inputs) -> StatsProvider:
    """Every task computed here: one set of forces per case, or shard by shard.

    With ``n_shards = K > 1`` each task runs in ``K`` batches of samples, as the
    shard jobs would (same bits; the forces of one batch at a time in memory).
    """
    forces: dict[str, np.ndarray] = {}
    n, n_shards = inp.simulation.n_samples, inp.simulation.n_shards

    def stats(task: Task, run: CaseRun) -> LaneStats:
        if n_shards > 1:
            return merge_stats([run_task(inp, task, run, shard_rows(n, n_shards, k))
                                for k in range(n_shards)], n_combos(inp, task))
        if task.case not in forces:
            forces[task.case] = case_forces(inp, task.case)
        return run_task(inp, task, run, (0, n), forces[task.case])

    return stats


def run_case(inp: Inputs, case: str, stats: StatsProvider | None = None) -> CaseRun:
    """No TMD, every damper of the case at every level and calibration."""
    stats = stats or in_process(inp)
    sim = inp.simulation
    run = new_case_run(inp, case)
    sys = run.sys
    n = sim.n_samples
    case_tasks = [t for t in tasks(inp) if t.case == case and t.scan is None]  # none first
    run.none_stats = stats(case_tasks[0], run)
    run.sample_steps += n * run.grid.n_steps
    cals = calibrations(sim)
    batch = sim.batch_size
    all_s = np.arange(n)
    for cal in cals:
        for a in run.levels:
            run.points.append(_point(case, "none", "no TMD", 0.0, a, cal, sys, run.none_stats,
                                     all_s, run.scale_for(cal, a), batch))
    for task, d in progress(zip(case_tasks[1:], run.dampers, strict=True),
                            f"tuned_mass_dampers Monte Carlo {case}", total=len(run.dampers)):
        st = stats(task, run)
        run.sample_steps += st.max_x1.size * run.grid.n_steps
        if d.kind == "linear":
            for cal in cals:
                for a in run.levels:
                    run.points.append(_point(case, d.kind, d.label, d.p, a, cal, sys, st, all_s,
                                             run.scale_for(cal, a), batch))
            continue
        combos = [(cal, a) for cal in cals for a in run.levels]
        for i, (cal, a) in enumerate(combos):
            sel = slice(i * n, (i + 1) * n)
            run.points.append(_point(case, d.kind, d.label, d.p, a, cal, sys, st, sel, 1.0,
                                     batch))
    return run


def run_scan(inp: Inputs, name: str, run: CaseRun,
             stats: StatsProvider | None = None) -> list[PointResult]:
    """A simulated scan of ``C`` (V^2) or ``F_r`` (friction) at one level."""
    stats = stats or in_process(inp)
    sim = inp.simulation
    _, kind = SCANS[name]
    scan = sim.optimisation_scans[name]
    f = _scan_f(run, kind)
    values = [float(v) for v in scan.values]
    aref = float(scan.aref_mg)
    n = sim.n_samples
    combos = [(cal, v) for cal in calibrations(sim) for v in values]
    st = stats(Task(f"scan-{name}", run.case, kind, scan=name), run)
    run.sample_steps += st.max_x1.size * run.grid.n_steps
    out = []
    for i, (cal, v) in enumerate(combos):
        d = Damper(kind, f, v)
        out.append(_point(name, kind, d.label, v, aref, cal, run.sys, st,
                          slice(i * n, (i + 1) * n), 1.0, sim.batch_size))
    return out


def dt_halving(inp: Inputs, run: CaseRun, aref_mg: float) -> list[dict]:
    """Nonlinear dampers of a case at ``dt`` and ``dt/2`` on the same continuous forces."""
    sim = inp.simulation
    nh = min(sim.dt_halving_check_samples, sim.n_samples)
    lo, hi = _band(sim, run.sys)
    rows = []
    for grid in (run.grid, run.grid.halved()):
        forces = synthesize_unit_forces(nh, grid.n_steps, grid.dt, lo, hi,
                                        [sim.seed, CASES.index(run.case)])
        for d in run.dampers:
            if d.kind == "linear":
                continue
            for cal in ("sample_max", "gaussian"):
                sc = np.full(nh, run.scale_for(cal, aref_mg))
                st = simulate(primary(run.sys), d.tmd_spec(run.sys), forces, grid.dt,
                              grid.n_warm, None, sc)
                run.sample_steps += nh * grid.n_steps
                p = _point(run.case, d.kind, d.label, d.p, aref_mg, cal, run.sys, st,
                           slice(0, nh), 1.0, nh)
                rows.append({"case": run.case, "damper": d.kind, "calibration": cal,
                             "aref_mg": aref_mg, "dt_s": grid.dt, "a_peak_mg": p.a_peak_mg,
                             "xr_peak_m": p.xr_peak_m, "n_samples": nh})
    return rows


# --------------------------------------------------------------------------- tables


@dataclass(frozen=True)
class MonteCarlo:
    """Every simulated run of the study and its tables."""

    runs: dict[str, CaseRun]
    scans: dict[str, list[PointResult]]
    halving: list[dict]
    table: pd.DataFrame  #: monte_carlo.csv
    details: pd.DataFrame  #: monte_carlo_details.csv
    lin_df: pd.DataFrame  #: the linearised predictions drawn with the simulation
    scan_df: pd.DataFrame  #: optimisation_scans.csv
    side_by_side: pd.DataFrame  #: linearised_vs_simulated.csv

    @property
    def points(self) -> list[PointResult]:
        return [p for r in self.runs.values() for p in r.points]


def monte_carlo(inp: Inputs, lin: dict, shards: Path | None = None) -> MonteCarlo:
    """Figs 4 and 6 cases, the optimisation scans and the time-step halving.

    ``shards``: the folder of the shard jobs' results (:mod:`.shards`); their
    merged lane statistics are bit-identical to computing everything here.
    """
    from .chain import linearised_response

    if shards is None:
        stats = in_process(inp)
    else:
        from .shards import from_files

        stats = from_files(inp, Path(shards))
    runs = {case: run_case(inp, case, stats) for case in CASES}
    scans = {name: run_scan(inp, name, runs[case], stats)
             for name, (case, _) in progress(SCANS.items(), "tuned_mass_dampers scans",
                                             total=len(SCANS))}
    halving = dt_halving(inp, runs["fig6"], float(inp.building_utube.aref_1000yr_mg))
    points = [p for r in runs.values() for p in r.points]
    table = pd.DataFrame([{
        "case": p.case, "damper": p.damper, "aref_mg": p.aref_mg, "a_peak_mg": p.a_peak_mg,
        "a_peak_ci_mg": p.a_peak_ci_mg, "xr_peak_m": p.xr_peak_m, "xr_peak_ci_m": p.xr_peak_ci_m,
        "n_samples": p.n_samples, "method": p.calibration} for p in points])
    details = pd.DataFrame([{
        "case": p.case, "damper": p.damper, "param": p.param, "aref_mg": p.aref_mg,
        "method": p.calibration, "sigma_1_m": p.sigma_1_m, "sigma_1_ci_m": p.sigma_1_ci_m,
        "sigma_r_m": p.sigma_r_m, "batch_sd_a_mg": p.batch_sd_a_mg,
        "peak_factor_x1": p.peak_factor_x1, "peak_factor_xr": p.peak_factor_xr} for p in points])
    lin_df = pd.DataFrame([{"case": k[0], "damper": k[1], "aref_mg": k[2],
                            "a_hat_mg": v.a_hat_mg, "xr_hat_m": v.xr_hat_m}
                           for k, v in lin.items()])
    sc_rows = []
    for name, pts in scans.items():
        case = SCANS[name][0]
        sys = runs[case].sys
        for p in pts:
            lr = linearised_response(sys, Damper(p.damper, _scan_f(runs[case], p.damper),
                                                 p.param), p.aref_mg)
            sc_rows.append({"scan": name, "damper": p.damper, "param": p.param,
                            "aref_mg": p.aref_mg, "method": p.calibration,
                            "a_peak_mg": p.a_peak_mg, "a_peak_ci_mg": p.a_peak_ci_mg,
                            "xr_peak_m": p.xr_peak_m, "xr_peak_ci_m": p.xr_peak_ci_m,
                            "a_hat_lin_mg": lr.a_hat_mg, "xr_hat_lin_m": lr.xr_hat_m,
                            "n_samples": p.n_samples})
    return MonteCarlo(runs, scans, halving, table, details, lin_df, pd.DataFrame(sc_rows),
                      _side_by_side(table, lin))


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


def _scan_f(run: CaseRun, kind: str) -> float:
    base = next((d for d in run.dampers if d.kind == kind), None)
    return base.f if base is not None else 1 / (1 + run.sys.mu)

