"""Helpers for the tests that run Snakemake on a temporary copy of the repository,
and :func:`set_path`, which edits one dotted key of a config."""

from __future__ import annotations

import hashlib
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import yaml

SNAKEMAKE = [sys.executable, "-m", "snakemake"]


def copy_repo(repo: Path, dest: Path) -> Path:
    files = subprocess.run(
        ["git", "ls-files", "--cached", "--others", "--exclude-standard"],
        cwd=repo, capture_output=True, text=True, check=True).stdout.split()
    for f in files:
        if (repo / f).is_file():
            (dest / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(repo / f, dest / f)
    subprocess.run(["git", "init", "-q"], cwd=dest, check=True)
    subprocess.run(["git", "add", "-A"], cwd=dest, check=True)
    # fixed identity and dates: two copies of the same tree get the same commit id,
    # so their reports (which name the commit) can be compared byte for byte
    env = {**os.environ, "GIT_AUTHOR_DATE": "2026-01-01T00:00:00Z",
           "GIT_COMMITTER_DATE": "2026-01-01T00:00:00Z"}
    subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "copy"],
                   cwd=dest, check=True, env=env)
    return dest


def smk(wd: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    proc = subprocess.run([*SNAKEMAKE, *args], cwd=wd, capture_output=True, text=True, check=False)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc


def planned_rules(wd: Path) -> set[str]:
    """Rules a dry run would execute (from the job-stats table)."""
    proc = smk(wd, "-n")
    text = proc.stdout + proc.stderr
    if "Nothing to be done" in text:
        return set()
    stats = text.split("Job stats:", 1)[1]
    return {m.group(1) for m in re.finditer(r"^(\w+)\s+\d+\s*$", stats, re.MULTILINE)} - {"total"}


def checksums(results: Path) -> dict[str, str]:
    return {str(p.relative_to(results)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(results.rglob("*"))
            if p.is_file() and p.suffix in {".csv", ".md", ".svg", ".html", ".json"}
            and "benchmarks" not in p.parts}


def set_path(cfg: dict, key: str, value) -> dict:
    """Set the dotted ``key`` (``system.mass``; a part of digits indexes a list) of ``cfg``."""
    node = cfg
    *parts, last = key.split(".")
    for p in parts:
        node = node[int(p)] if isinstance(node, list) else node[p]
    node[int(last) if isinstance(node, list) else last] = value
    return cfg


def edit_config(wd: Path, func) -> None:
    path = wd / "config" / "config.yaml"
    cfg = yaml.safe_load(path.read_text())
    func(cfg)
    path.write_text(yaml.safe_dump(cfg, sort_keys=False))
