"""Benchmark of the nonlinear_transmissibility time domain (not a test: prints numbers only).

Reports

1. the compiled integrator (numba, all runs of the default config in one call: the 22
   cases of spec 6.9, the regularization re-runs, the up/down sweeps, the unstable starts
   and the 6.10 overlay) after a warm-up call that loads or compiles the kernel;
2. the same 22 cases by ``scipy.integrate.solve_ivp`` one point at a time (period by
   period to the same steady-state tolerance, the way spec 2.7 describes it), at a
   tolerance chosen for equal accuracy: both are compared with a tight DOP853 reference
   (rtol 1e-12) started from the compiled steady state, and the error of X_1 is printed;
3. optionally (``--study``) the wall and CPU time of the whole study at the default config;
4. optionally (``--stages``) the CPU time of each compute stage of the pipeline (median of
   three; no tables, no figures).

Usage: ``python benchmarks/bench_nonlinear_transmissibility.py [--naive-rtol 1e-9] [--study]
[--stages]``
"""

from __future__ import annotations

import argparse
import copy
import statistics
import tempfile
import time
from pathlib import Path

from vibreport.config import load_yaml
from vibreport.studies.nonlinear_transmissibility import forced, inputs
from vibreport.studies.nonlinear_transmissibility import multi_harmonic as mhm
from vibreport.studies.nonlinear_transmissibility import time_domain as tdm
from vibreport.studies.nonlinear_transmissibility import transmissibility as tm
from vibreport.study import run_study

REPO = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--naive-rtol", type=float, default=1e-9)
    ap.add_argument("--naive-method", default="DOP853")
    ap.add_argument("--study", action="store_true")
    ap.add_argument("--stages", action="store_true")
    args = ap.parse_args()
    cfg = load_yaml(REPO / "config" / "config.yaml")["nonlinear_transmissibility"]
    inp = inputs.parse(copy.deepcopy(cfg))
    plan = tdm.plan(inp, [115.5385, 208.1480])
    tdm.simulate(inp, tdm.Plan(plan.lanes[:1], plan.tags[:1]))  # warm-up (compile / load)
    t0 = time.perf_counter()
    res = tdm.simulate(inp, plan)
    t_compiled = time.perf_counter() - t0
    runs = sum(len(lane) for lane in plan.lanes)
    periods = sum(int(r.periods.sum()) + len(r.periods) for r in res)
    steps = sum(int(r.steps.sum()) for r in res)
    print(f"compiled: {runs} runs, {periods} periods, {steps} steps in {t_compiled:.3f} s "
          f"({steps / t_compiled:.3g} steps/s)")
    tables = tdm.tables(plan, res)
    td = tables["time_domain"]

    err_c, err_n, t_naive = [], [], 0.0
    for row in td.itertuples():
        run = tdm.case_run(inp, plan, row.case)
        ref = tdm.reference_solve({**run, "x0": row.x_end, "v0": row.v_end}, rtol=1e-12,
                                  atol=1e-16, tol=1e-10)
        t0 = time.perf_counter()
        naive = tdm.reference_solve(run, rtol=args.naive_rtol, atol=1e-15,
                                    method=args.naive_method, tol=inp.time_domain.steady_state_tol,
                                    samples=inp.time_domain.samples_per_period)
        t_naive += time.perf_counter() - t0
        err_c.append(abs(row.X_1_m / ref["X_1"] - 1))
        err_n.append(abs(naive["X_1"] / ref["X_1"] - 1))
    cases_time = t_compiled * len(td) / runs  # share of the 22 cases (by run count)
    print(f"22 cases, compiled: max |X_1 error| = {max(err_c):.2e} (share of the call "
          f"~{cases_time:.3f} s)")
    print(f"22 cases, solve_ivp {args.naive_method} rtol {args.naive_rtol:g} per point: "
          f"max |X_1 error| = {max(err_n):.2e}, {t_naive:.2f} s")
    print(f"speed-up on the 22 cases: ~{t_naive / max(cases_time, 1e-9):.0f}x; whole time "
          f"domain ({runs} runs) compiled in {t_compiled:.2f} s, naive estimate "
          f"{t_naive * runs / len(td):.0f} s")
    if args.study:
        with tempfile.TemporaryDirectory() as tmp:
            t0, c0 = time.perf_counter(), time.process_time()
            run_study("nonlinear_transmissibility", copy.deepcopy(cfg),
                      Path(tmp) / "nonlinear_transmissibility")
            print(f"whole study: {time.perf_counter() - t0:.1f} s wall, "
                  f"{time.process_time() - c0:.1f} s CPU")
    if args.stages:
        stages(inp)


def stages(inp) -> None:
    """CPU seconds of each compute stage (median of three; the kernels are warm)."""
    plan = tdm.plan(inp, [115.5385, 208.1480])
    work = {
        "transmissibility.table": lambda: tm.table(inp),
        "transmissibility.summaries": lambda: tm.summaries(inp),
        "forced.roots_table": lambda: forced.roots_table(inp),
        "forced.trust_map": lambda: forced.trust_map(inp),
        "time_domain.plan": lambda: tdm.plan(inp, [115.5385, 208.1480]),
        "time_domain.simulate": lambda: tdm.simulate(inp, plan),
        "multi_harmonic.paths": lambda: mhm.paths(inp),
    }
    total = 0.0
    for name, f in work.items():
        ts = []
        for _ in range(3):
            c0 = time.process_time()
            f()
            ts.append(time.process_time() - c0)
        total += statistics.median(ts)
        print(f"stage {name:28s} {statistics.median(ts):6.3f} s CPU")
    print(f"stages total {total:.2f} s CPU")


if __name__ == "__main__":
    main()
