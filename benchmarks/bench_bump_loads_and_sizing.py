"""Benchmark of bump_loads_and_sizing (not a test: prints numbers, asserts nothing).

Reports

1. the quarter-car kernel's throughput (RK4 steps per second) on the default cases, after
   a warm-up call that loads or compiles the numba kernel;
2. the wall time of the whole study at the default config (``run_study``) and of its parts
   (chain, quarter car, spring search, figures are the rest).

Target: the default study well under 30 s on a 2-core machine.

Usage: ``python benchmarks/bench_bump_loads_and_sizing.py``
"""

from __future__ import annotations

import copy
import tempfile
import time
from pathlib import Path

from vibreport.config import load_yaml
from vibreport.studies.bump_loads_and_sizing import chain, extensions, inputs, quarter_car
from vibreport.study import run_study

REPO = Path(__file__).resolve().parents[1]


def main() -> None:
    cfg = load_yaml(REPO / "config" / "config.yaml")["bump_loads_and_sizing"]
    inp = inputs.parse(copy.deepcopy(cfg))
    t0 = time.perf_counter()
    cols = chain.build(inp)
    t_chain = time.perf_counter() - t0
    C_d = {"as_source": cols["as_source"].v["C_d"],
           "corrected_chain": cols["corrected_chain"].v["C_d"]}
    quarter_car.run_cases(inp, C_d)  # warm-up (numba cache load or compile)
    t0 = time.perf_counter()
    quarter_car.run_cases(inp, C_d)
    t_qc = time.perf_counter() - t0
    steps, cases = inputs.quarter_car_steps(inp)
    t0 = time.perf_counter()
    designs = extensions.spring_designs(inp, cols["corrected_chain"].v["P_min"],
                                        cols["corrected_chain"].v["P_max"])
    t_search = time.perf_counter() - t0
    print(f"chain three ways: {t_chain * 1e3:.1f} ms")
    print(f"quarter car: {cases} cases, {steps} RK4 steps in {t_qc:.3f} s "
          f"({steps / t_qc:.3g} steps/s, road sampling included)")
    print(f"spring search: {len(designs)} candidates in {t_search * 1e3:.1f} ms")
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        run_study("bump_loads_and_sizing", copy.deepcopy(cfg), Path(tmp) / "out")
        print(f"whole study (run_study): {time.perf_counter() - t0:.2f} s")


if __name__ == "__main__":
    main()
