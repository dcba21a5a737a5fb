"""Benchmark of the tuned_mass_dampers Monte Carlo (not a test: prints numbers, asserts nothing).

Reports

1. the kernel's throughput in sample-steps per second for each damper law on the
   Fig. 6 system at the default settings (dt = T_O/64, 600 s + 1800 s records, 1600
   lanes = 8 levels x 2 calibrations x 100 samples), after a warm-up call that
   loads or compiles the numba kernels;
2. a naive ``scipy.integrate.solve_ivp`` per sample on the same problem (same forces,
   linear interpolation between samples, RK45 at rtol 1e-6) on a few samples, with
   its equivalent sample-steps per second, the speed-up and the agreement of the
   peaks;
3. the wall time of the whole study at the default config (``run_study``), and
   the part spent in the Monte Carlo.

Targets (issue 4): >= 1e8 sample-steps/s on 2 cores, whole default study < 20 s.

Usage: ``python benchmarks/bench_tuned_mass_dampers.py [--naive-samples N]``
"""

from __future__ import annotations

import argparse
import copy
import tempfile
import time
from pathlib import Path

import numba
import numpy as np
from scipy import integrate

from vibreport.config import load_yaml
from vibreport.numerics.monte_carlo import simulate, synthesize_unit_forces
from vibreport.studies.tuned_mass_dampers import chain as ch
from vibreport.studies.tuned_mass_dampers import inputs as tin
from vibreport.studies.tuned_mass_dampers import simulation as mc
from vibreport.study import run_study

REPO = Path(__file__).resolve().parents[1]


def _setup(cfg):
    sim = cfg["simulation"]
    sys = tin.system_of(tin.parse(cfg), "building_utube")
    grid = tin.case_grid(tin.parse(cfg).simulation, sys)
    n = sim["n_samples"]
    F = synthesize_unit_forces(n, grid.n_steps, grid.dt, 0.0, 4 * sys.Omega, [sim["seed"], 1])
    dampers = {"linear": ch.Damper("linear", 0.98, 0.0707), "v2": ch.Damper("v2", 0.98, 279000.0),
               "friction": ch.Damper("friction", 0.98, 5560.0)}
    return sys, grid, F, dampers


def bench_kernel(cfg, repeats: int = 3) -> dict[str, float]:
    sys, grid, F, dampers = _setup(cfg)
    n = F.shape[0]
    levels = cfg["building_utube"]["aref_levels_mg"]
    lanes = np.tile(np.arange(n), 2 * len(levels))
    scale = np.repeat(np.linspace(2e4, 4e5, 2 * len(levels)), n)
    out = {}
    for name, d in dampers.items():
        spec = d.tmd_spec(sys)
        simulate(sys.primary(), spec, F[:2], grid.dt, grid.n_warm)  # warm-up (cache load)
        best = np.inf
        for _ in range(repeats):
            t0 = time.perf_counter()
            simulate(sys.primary(), spec, F, grid.dt, grid.n_warm, lanes, scale)
            best = min(best, time.perf_counter() - t0)
        out[name] = lanes.size * grid.n_steps / best
        print(f"kernel {name:8s}: {lanes.size} lanes x {grid.n_steps} steps in {best:.3f} s "
              f"-> {out[name] / 1e6:7.1f} M sample-steps/s")
    return out


def bench_naive(cfg, n_samples: int) -> None:
    sys, grid, F, dampers = _setup(cfg)
    d = dampers["v2"]
    spec = d.tmd_spec(sys)
    M, K, C, m, k, c = sys.M, sys.K, sys.C, spec.m, spec.k, spec.p
    sc = 3e5
    t = np.arange(grid.n_steps + 1) * grid.dt

    def rhs(tt, y, f):
        x1, v1, xr, vr = y
        fd = c * vr * abs(vr)
        F_t = np.interp(tt, t, f)
        a1 = (F_t - C * v1 - K * x1 + k * xr + fd) / M
        return [v1, a1, vr, -a1 - (k * xr + fd) / m]

    t0 = time.perf_counter()
    peaks = []
    for i in range(n_samples):
        f = sc * F[i]
        sol = integrate.solve_ivp(rhs, (0.0, t[-1]), np.zeros(4), args=(f,), t_eval=t,
                                  rtol=1e-6, atol=1e-9, max_step=grid.dt)
        rec = sol.y[:, grid.n_warm + 1:]
        peaks.append((np.abs(rec[0]).max(), np.abs(rec[2]).max()))
    el = time.perf_counter() - t0
    rate = n_samples * grid.n_steps / el
    st = simulate(sys.primary(), spec, F[:n_samples], grid.dt, grid.n_warm, None,
                  np.full(n_samples, sc))
    dev1 = max(abs(st.max_x1[i] / peaks[i][0] - 1) for i in range(n_samples))
    devr = max(abs(st.max_xr[i] / peaks[i][1] - 1) for i in range(n_samples))
    print(f"naive solve_ivp (V2, {n_samples} samples): {el:.2f} s -> {rate / 1e6:.4f} M "
          f"sample-steps/s; peaks agree with the kernel to {dev1:.2%} (x1), {devr:.2%} (x_r)")
    return rate


def bench_study(cfg) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        run_study("tuned_mass_dampers", copy.deepcopy(cfg), Path(tmp) / "tmd")
        el = time.perf_counter() - t0
    t0 = time.perf_counter()
    runs = {case: mc.run_case(tin.parse(cfg), case) for case in tin.CASES}
    for name, (case, _) in tin.SCANS.items():
        mc.run_scan(tin.parse(cfg), name, runs[case])
    mc.dt_halving(tin.parse(cfg), runs["fig6"], 70.0)
    mc_el = time.perf_counter() - t0
    steps = sum(r.sample_steps for r in runs.values())
    print(f"whole study at the default config: {el:.2f} s wall "
          f"(Monte Carlo {mc_el:.2f} s for {steps / 1e6:.0f} M sample-steps = "
          f"{steps / mc_el / 1e6:.0f} M/s incl. force synthesis and statistics; "
          f"{cfg['simulation']['n_samples']} samples per point)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--naive-samples", type=int, default=2)
    args = ap.parse_args()
    cfg = load_yaml(REPO / "config" / "config.yaml")["tuned_mass_dampers"]
    print(f"numba {numba.__version__}, threads {numba.get_num_threads()}")
    rates = bench_kernel(cfg)
    naive = bench_naive(cfg, args.naive_samples)
    print(f"speed-up of the kernel (V2) over solve_ivp: {rates['v2'] / naive:,.0f} x")
    bench_study(cfg)


if __name__ == "__main__":
    main()
