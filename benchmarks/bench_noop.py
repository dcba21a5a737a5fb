"""Cost of a no-op ``snakemake -n`` on a built tree against Snakemake itself.

Every ``snakemake`` call parses the workflow: the config is validated (schema
and each study's ``validate``) and every study's code digested. This script
times ``snakemake -n`` in a tree whose results are up to date against
``snakemake -n`` on an empty Snakefile, with the same Snakemake, alternating the
two, several repetitions each, and prints the medians and their ratio (target
<= 1.5). For context it also times a one-rule workflow whose rule has ``params``:
Snakemake's own params check imports pandas when pandas is installed, a cost
every workflow with params pays. It is a script, not a test: run it on a quiet
machine.

    python benchmarks/bench_noop.py                 # the repository itself, built
    python benchmarks/bench_noop.py --tree /tmp/x   # another built copy
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def _time(args: list[str], cwd: Path) -> tuple[float, str]:
    t0 = time.perf_counter()
    out = subprocess.run(args, cwd=cwd, capture_output=True, text=True, check=True)
    return time.perf_counter() - t0, out.stdout + out.stderr


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tree", type=Path, default=REPO, help="a built tree (default: the repo)")
    ap.add_argument("--repeat", type=int, default=7, help="repetitions of each (default 7)")
    args = ap.parse_args(argv)
    snakemake = [sys.executable, "-m", "snakemake", "-n", "--quiet"]
    with tempfile.TemporaryDirectory() as tmp:
        empty = Path(tmp) / "empty"
        empty.mkdir()
        (empty / "Snakefile").write_text("", encoding="utf-8")
        one = Path(tmp) / "one_rule_with_params"
        one.mkdir()
        (one / "Snakefile").write_text(
            'rule a:\n    output:\n        "a.txt",\n    params:\n        x=1,\n'
            '    shell:\n        "touch {output}"\n', encoding="utf-8")
        subprocess.run([sys.executable, "-m", "snakemake", "--cores", "1", "--quiet"], cwd=one,
                       capture_output=True, check=True)
        _, log = _time(snakemake, args.tree)  # warm the file cache; must be a built tree
        if "Nothing to be done" not in log and "nothing to be done" not in log.lower():
            print(f"{args.tree} is not up to date (snakemake -n would run jobs):\n{log}")
            return 1
        _time(snakemake, empty)
        workflow, baseline, params = [], [], []
        for _ in range(args.repeat):
            workflow.append(_time(snakemake, args.tree)[0])
            baseline.append(_time(snakemake, empty)[0])
            params.append(_time(snakemake, one)[0])
    w, b, q = (statistics.median(x) for x in (workflow, baseline, params))
    print(f"snakemake -n, built tree   : median {w:.2f} s over {args.repeat} "
          f"(min {min(workflow):.2f}, max {max(workflow):.2f})")
    print(f"snakemake -n, empty Snakefile: median {b:.2f} s over {args.repeat} "
          f"(min {min(baseline):.2f}, max {max(baseline):.2f})")
    print(f"snakemake -n, one rule with params: median {q:.2f} s (ratio {q / b:.2f})")
    print(f"ratio {w / b:.2f} (target <= 1.5)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
