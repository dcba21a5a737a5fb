"""Helpers shared by the benchmark scripts (not a benchmark itself).

* :func:`copy_tree`: a temporary copy of the repository's files (tracked and
  untracked, not ignored), so a benchmark never touches ``results/`` here;
* :func:`run`: one command, its wall time and the peak of the summed resident
  memory of its whole process tree (Snakemake and every job it runs in parallel),
  sampled with psutil;
* :func:`floor`: the start-up floor of one job (a Python process importing the
  study stack), the same-run baseline that the build figures are divided by, so
  that a figure measured on a busy machine can be read against one from a quiet one;
* :func:`studies`: the enabled studies of the config (discovered, not listed here).
"""

from __future__ import annotations

import contextlib
import json
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

import psutil
import yaml

REPO = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
#: one job's start-up: the interpreter and the imports every study job makes
FLOOR = [sys.executable, "-c", ("import numpy, scipy.linalg, scipy.integrate, scipy.stats, "
                                "pandas, matplotlib.figure, numba, vibreport.study")]


def copy_tree(dest: Path, repo: Path = REPO) -> Path:
    """Copy the repository's files (``git ls-files``, cached and untracked) to ``dest``."""
    files = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                           cwd=repo, capture_output=True, text=True, check=True).stdout
    for f in filter(None, files.split("\0")):
        src = repo / f
        if src.is_file():
            (dest / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / f)
    return dest


def run(cmd: list[str], cwd: Path, poll: float = 0.05) -> dict:
    """Run ``cmd``; wall time (s), CPU time of its whole process tree (s), peak summed
    RSS of the tree (MB), output.

    The CPU time (user + system of the command and every process it waited for:
    Snakemake, its jobs, their figure workers) barely depends on the machine's load,
    unlike the wall time: it is the figure to compare between runs on a busy machine.
    """
    import resource

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True)
    root = psutil.Process(proc.pid)
    peak = 0
    while proc.poll() is None:
        total = 0
        try:
            for p in [root, *root.children(recursive=True)]:
                with contextlib.suppress(psutil.Error):
                    total += p.memory_info().rss
        except psutil.Error:
            pass
        peak = max(peak, total)
        time.sleep(poll)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    out = proc.stdout.read()
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({proc.returncode}):\n{out[-3000:]}")
    return {"wall_s": wall, "cpu_s": cpu, "peak_rss_mb": peak / 2**20, "output": out}


def floor(reps: int = 3) -> dict:
    """Median wall time and RSS of :data:`FLOOR` (one job's start-up)."""
    rs = [run(FLOOR, REPO) for _ in range(reps)]
    return {"wall_s": statistics.median(r["wall_s"] for r in rs),
            "peak_rss_mb": statistics.median(r["peak_rss_mb"] for r in rs)}


def config(tree: Path = REPO) -> dict:
    return yaml.safe_load((tree / "config" / "config.yaml").read_text(encoding="utf-8"))


def studies(tree: Path = REPO) -> list[str]:
    """Enabled study sections of the config, in config order."""
    return [k for k, v in config(tree).items() if isinstance(v, dict) and v.get("enabled")]


def rule_benchmarks(tree: Path) -> dict[str, dict]:
    """``results/benchmarks/<rule>.tsv`` of a built tree: rule -> {s, max_rss, cpu_time, ...}."""
    out = {}
    for tsv in sorted((tree / "results" / "benchmarks").glob("*.tsv")):
        head, *rows = tsv.read_text(encoding="utf-8").strip().splitlines()
        keys = head.split("\t")
        vals = rows[-1].split("\t")
        out[tsv.stem] = {k: _num(v) for k, v in zip(keys, vals, strict=False)}
    return out


def _num(v: str):
    try:
        return float(v)
    except ValueError:
        return v


def median(xs) -> float:
    return float(statistics.median(xs))


def save(name: str, data: dict) -> Path:
    """Write ``benchmarks/latest/<name>.json`` (the README table is made from these)."""
    path = REPO / "benchmarks" / "latest" / f"{name}.json"
    path.parent.mkdir(exist_ok=True)
    data = {"machine": f"{psutil.cpu_count()} cores, load {psutil.getloadavg()[0]:.1f}",
            "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), **data}
    path.write_text(json.dumps(data, indent=1, default=float) + "\n", encoding="utf-8")
    return path
