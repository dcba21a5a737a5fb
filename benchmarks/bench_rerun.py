"""Rerun after editing one input of each study in turn: wall time and the jobs that ran.

On a built tree (``--tree``, e.g. left by ``bench_clean_build.py --keep DIR``; else
one is built first in a temporary folder), for each enabled study in config
order: change one input in ``config/config.yaml`` by 1 % (the key is chosen per
study below, or else the first positive float input that still validates), run
``snakemake --cores 2`` and record the wall time and the rules that ran (their
``results/benchmarks/<rule>.tsv`` was rewritten). Edits accumulate (study after
study), so every run reruns one study and the report. The same-run baseline is a
no-op ``snakemake --cores 2`` in the same tree (median of ``--reps``).

Target (issue 15): < 15 s for every study but the TMD Monte Carlo.

``--forcerun STUDY`` measures instead ``snakemake --cores 2 --forcerun STUDY`` (no
edit: the study and the report rerun; issue 24's figure for nonlinear_transmissibility),
``--reps`` times, with the study job's own time from its ``.tsv`` (median of each).

    python benchmarks/bench_rerun.py [--tree DIR] [--reps 3] [--forcerun STUDY]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).parent))
import _bench as b

#: the input edited per study (others: found automatically)
PREFERRED = {
    "central_difference": "load.omega",
    "tuned_mass_dampers": "constants.peak_factor",
    "feeder_bowl": "excitation.frequency_Hz",
}


def _leaves(node, prefix=""):
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _leaves(v, f"{prefix}.{k}" if prefix else k)
    else:
        yield prefix, node


def _set(cfg: dict, key: str, value) -> None:
    node = cfg
    *head, last = key.split(".")
    for part in head:
        node = node[part]
    node[last] = value


def _valid(tree: Path) -> bool:
    proc = subprocess.run([sys.executable, "-m", "vibreport.cli", "validate"], cwd=tree,
                          capture_output=True, text=True, check=False)
    return proc.returncode == 0


def edit_one_input(tree: Path, study: str) -> str:
    """Change one input of ``study`` by 1 % in the tree's config; return its key."""
    path = tree / "config" / "config.yaml"
    original = path.read_text(encoding="utf-8")
    cfg = yaml.safe_load(original)
    candidates = [PREFERRED[study]] if study in PREFERRED else []
    candidates += [k for k, v in _leaves(cfg[study]) if isinstance(v, float) and v > 0]
    for key in candidates[:8]:
        value = dict(_leaves(cfg[study]))[key]
        trial = yaml.safe_load(original)
        _set(trial[study], key, value * 1.01)
        path.write_text(yaml.safe_dump(trial, sort_keys=False), encoding="utf-8")
        if _valid(tree):
            return key
    path.write_text(original, encoding="utf-8")
    raise RuntimeError(f"{study}: no input found that can be changed by 1 % and still validates")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tree", type=Path, default=None, help="a built tree (default: build one)")
    ap.add_argument("--reps", type=int, default=3, help="repetitions of the no-op baseline")
    ap.add_argument("--forcerun", default=None, metavar="STUDY",
                    help="time `snakemake --cores 2 --forcerun STUDY` instead of the edits")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="vibreport-bench-") as tmp:
        tree = args.tree
        if tree is None:
            tree = b.copy_tree(Path(tmp))
            b.run([*b.SNAKEMAKE, "--cores", "2", "--quiet"], tree)
        cmd = [*b.SNAKEMAKE, "--cores", "2", "--quiet"]
        noop = b.median(b.run(cmd, tree)["wall_s"] for _ in range(args.reps))
        if args.forcerun:
            return forcerun(tree, args.forcerun, args.reps, noop)
        rows = []
        for study in b.studies(tree):
            key = edit_one_input(tree, study)
            before = {p.name: p.stat().st_mtime_ns
                      for p in (tree / "results" / "benchmarks").glob("*.tsv")}
            r = b.run(cmd, tree)
            ran = sorted(p.stem for p in (tree / "results" / "benchmarks").glob("*.tsv")
                         if before.get(p.name) != p.stat().st_mtime_ns)
            rows.append({"study": study, "key": key, "wall_s": r["wall_s"], "cpu_s": r["cpu_s"],
                         "ran": ran})
            print(f"{study}: {key} +1 % -> {r['wall_s']:.1f} s (CPU {r['cpu_s']:.1f} s), ran {', '.join(ran)}", flush=True)
    print("\n| edited input | rerun wall | baseline: no-op run | ratio | jobs that ran | target |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        mc = r["study"] == "tuned_mass_dampers"
        verdict = "excluded (TMD Monte Carlo)" if mc else (
            "met" if r["wall_s"] < 15 else "missed")
        print(f"| `{r['study']}.{r['key']}` | {r['wall_s']:.1f} s | {noop:.2f} s | "
              f"{r['wall_s'] / noop:.1f} | {', '.join(r['ran'])} | < 15 s: {verdict} |")
    b.save("rerun", {"noop_s": noop, "rows": rows})
    return 0


def forcerun(tree: Path, study: str, reps: int, noop: float) -> int:
    """``snakemake --cores 2 --forcerun study``, ``reps`` times: wall, CPU, the job's time."""
    cmd = [*b.SNAKEMAKE, "--cores", "2", "--quiet", "--forcerun", study]
    walls, cpus, jobs = [], [], []
    for _ in range(reps):
        r = b.run(cmd, tree)
        job = b.rule_benchmarks(tree).get(study, {})
        walls.append(r["wall_s"])
        cpus.append(r["cpu_s"])
        jobs.append(float(job.get("s", float("nan"))))
        print(f"--forcerun {study}: {r['wall_s']:.1f} s wall (CPU {r['cpu_s']:.1f} s), "
              f"the job {jobs[-1]:.1f} s", flush=True)
    wall = b.median(walls)
    print("\n| measured | median (runs) | baseline: no-op run | ratio | target |")
    print("|---|---|---|---|---|")
    print(f"| `snakemake --cores 2 --forcerun {study}` | {wall:.1f} s "
          f"({', '.join(f'{w:.1f}' for w in walls)}) | {noop:.2f} s | {wall / noop:.1f} | "
          f"< 15 s: {'met' if wall < 15 else 'missed'} |")
    print(f"| its `{study}` job (`.tsv`) | {b.median(jobs):.1f} s | | | |")
    b.save(f"forcerun_{study}", {"noop_s": noop, "wall_s": walls, "cpu_s": cpus, "job_s": jobs})
    return 0


if __name__ == "__main__":
    sys.exit(main())
