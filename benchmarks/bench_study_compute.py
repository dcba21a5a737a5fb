"""Each study's own time, and how much of it is figure saving (not a test).

Reads a built tree (``--tree``, e.g. from ``bench_clean_build.py --keep DIR``; else
builds one): each study rule's wall and CPU time from Snakemake's
``results/benchmarks/<study>.tsv``, and from ``logs/<study>.log`` the line the study
runner writes, ``timing <study>: T s total, F s saving N figures (SVG+PNG)``. The
same-run baseline is the job start-up floor (one Python process importing the
study stack): a study's time is shown in floors, and figure saving as a share
of the study's own time (runner total, start-up excluded).

    python benchmarks/bench_study_compute.py [--tree DIR]
"""

from __future__ import annotations

import argparse
import re
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
import _bench as b

TIMING = re.compile(r"timing (\w+): ([\d.]+) s total, ([\d.]+) s saving (\d+) figures \((\S+)\)")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tree", type=Path, default=None)
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="vibreport-bench-") as tmp:
        tree = args.tree
        if tree is None:
            tree = b.copy_tree(Path(tmp))
            b.run([*b.SNAKEMAKE, "--cores", "2", "--quiet"], tree)
        fl = b.floor(3)["wall_s"]
        tsv = b.rule_benchmarks(tree)
        rows = []
        for study in b.studies(tree):
            log = (tree / "logs" / f"{study}.log").read_text(encoding="utf-8")
            m = TIMING.search(log)
            total, figs, n_figs = (float(m[2]), float(m[3]), int(m[4])) if m else (0, 0, 0)
            t = tsv.get(study, {})
            rows.append({"study": study, "job_s": t.get("s"), "cpu_s": t.get("cpu_time"),
                         "max_rss_mb": t.get("max_rss"), "runner_s": total, "figures_s": figs,
                         "n_figures": n_figs, "formats": m[5] if m else ""})
    print("| study | job wall (tsv) | cpu | in floors | runner total | saving figures | "
          "share of figures | computing + tables |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        share = r["figures_s"] / r["runner_s"] if r["runner_s"] else float("nan")
        print(f"| {r['study']} | {r['job_s']:.2f} s | {r['cpu_s']:.2f} s | "
              f"{r['job_s'] / fl:.1f} | {r['runner_s']:.2f} s | {r['figures_s']:.2f} s "
              f"({r['n_figures']} x {r['formats']}) | {share:.0%} | "
              f"{r['runner_s'] - r['figures_s']:.2f} s |")
    print(f"\nbaseline: job start-up floor {fl:.2f} s (median of 3, same run)")
    b.save("study_compute", {"floor_s": fl, "rows": rows})
    return 0


if __name__ == "__main__":
    sys.exit(main())
