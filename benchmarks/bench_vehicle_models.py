"""Timing of the vehicle_models stages on the default config (a script, not a test).

    python benchmarks/bench_vehicle_models.py
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from vibreport.config import load_yaml
from vibreport.plotting import style_context
from vibreport.studies.vehicle_models import (
    STUDY,
    checks,
    figures,
    inputs,
    pipeline,
    source,
    tables,
)
from vibreport.study import StudyOutput

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    cfg = load_yaml(ROOT / "config" / "config.yaml")["vehicle_models"]
    laps = {}
    t = time.process_time()
    inp = inputs.parse(cfg)
    c = pipeline.compute(inp)
    laps["compute"] = time.process_time() - t
    out = StudyOutput(STUDY, cfg, Path(tempfile.mkdtemp()))
    with style_context():
        for name, step in (("tables", tables.write_all), ("source", source.compare_all),
                           ("checks", checks.run_checks), ("figures", figures.draw_all)):
            t = time.process_time()
            step(c, out)
            laps[name] = time.process_time() - t
    for k, v in laps.items():
        print(f"{k:10s} {v:7.2f} s CPU")
    print(f"{'total':10s} {sum(laps.values()):7.2f} s CPU")


if __name__ == "__main__":
    main()
