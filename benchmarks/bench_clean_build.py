"""Clean build of the default config: wall time and peak memory (not a test).

Each repetition copies the repository to a fresh temporary folder and runs
``snakemake --cores 2`` there (``--quick``: with ``--configfile config/quick.yaml``).
Measured: the wall time, the peak of the summed resident memory of Snakemake and
every job running at the same moment (the process tree, sampled every 50 ms), and
each rule's own time and memory (``results/benchmarks/<rule>.tsv``). The same-run
baseline is the start-up floor of one job (a Python process importing the study
stack, measured between the builds): the build's wall time in floors is
comparable between a busy and a quiet machine. Medians over the repetitions.

Targets (issue 15, six studies, 2 cores): full build < 60 s and < 1.5 GB;
quick build < 20 s.

    python benchmarks/bench_clean_build.py [--reps 3] [--quick] [--keep DIR]

``--keep DIR`` leaves the last built tree in DIR for the other benchmarks
(bench_noop.py --tree DIR, bench_rerun.py --tree DIR, bench_study_compute.py --tree DIR).
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
import _bench as b


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--quick", action="store_true", help="the quick build (config/quick.yaml)")
    ap.add_argument("--keep", type=Path, default=None, help="leave the last built tree here")
    args = ap.parse_args(argv)
    cmd = [*b.SNAKEMAKE, "--cores", "2", "--quiet"]
    if args.quick:
        cmd += ["--configfile", "config/quick.yaml"]
    builds, floors, rules = [], [], []
    for rep in range(args.reps):
        floors.append(b.floor(1))
        with tempfile.TemporaryDirectory(prefix="vibreport-bench-") as tmp:
            tree = b.copy_tree(Path(tmp))
            builds.append(b.run(cmd, tree))
            rules.append(b.rule_benchmarks(tree))
            if args.keep and rep == args.reps - 1:
                shutil.rmtree(args.keep, ignore_errors=True)
                shutil.copytree(tree, args.keep, symlinks=True)
        print(f"rep {rep + 1}: {builds[-1]['wall_s']:.1f} s, CPU {builds[-1]['cpu_s']:.1f} s, peak {builds[-1]['peak_rss_mb']:.0f} MB"
              f" (floor {floors[-1]['wall_s']:.2f} s)", flush=True)
    floors.append(b.floor(1))
    wall = b.median(r["wall_s"] for r in builds)
    cpu = b.median(r["cpu_s"] for r in builds)
    mem = b.median(r["peak_rss_mb"] for r in builds)
    fl = b.median(f["wall_s"] for f in floors)
    fl_mem = b.median(f["peak_rss_mb"] for f in floors)
    names = sorted(rules[-1])
    per_rule = {n: {"s": b.median(r[n]["s"] for r in rules if n in r),
                    "cpu_time": b.median(r[n]["cpu_time"] for r in rules if n in r),
                    "max_rss": b.median(r[n]["max_rss"] for r in rules if n in r)}
                for n in names}
    kind = "quick" if args.quick else "full"
    target = 20.0 if args.quick else 60.0
    print(f"\n{kind} clean build, {len(b.studies())} studies, median of {args.reps}:")
    print("| measured | median | baseline (same run) | ratio | target |")
    print("|---|---|---|---|---|")
    print(f"| {kind} clean build wall | {wall:.1f} s | job start-up floor {fl:.2f} s | "
          f"{wall / fl:.1f} floors | < {target:g} s: {'met' if wall < target else 'missed'} |")
    print(f"| {kind} clean build, CPU time of every process (little load dependence) | "
          f"{cpu:.1f} s | 2 cores x wall = {2 * wall:.1f} s | {cpu / (2 * wall):.2f} of the "
          "cores busy | - |")
    if not args.quick:
        print(f"| peak memory, summed over parallel jobs | {mem:.0f} MB | one job's floor "
              f"{fl_mem:.0f} MB | {mem / fl_mem:.1f} | < 1500 MB: "
              f"{'met' if mem < 1500 else 'missed'} |")
    print("\n| rule | wall s | cpu s | max_rss MB |\n|---|---|---|---|")
    for n, r in per_rule.items():
        print(f"| {n} | {r['s']:.2f} | {r['cpu_time']:.2f} | {r['max_rss']:.0f} |")
    b.save(f"clean_build_{kind}", {"reps": args.reps, "wall_s": wall, "cpu_s": cpu,
                                   "peak_rss_mb": mem,
                                   "floor_s": fl, "floor_rss_mb": fl_mem, "rules": per_rule,
                                   "walls": [r["wall_s"] for r in builds]})
    return 0


if __name__ == "__main__":
    sys.exit(main())
