"""What keeps ``results/`` consistent across failed, rejected and interrupted runs.

* :func:`failed_checks`: a study whose independent checks fail is never a silent
  success. Its results are written and its page shows the failures; then the
  workflow's ``checks`` rule (and ``vibreport run``) exits non-zero, listing
  each failed check on one line.
* :func:`clean_partials`: a killed study leaves ``results/.<study>.partial``;
  the workflow removes such leftovers when it starts executing (after Snakemake
  has taken its lock, never in a dry run).
* :func:`withdraw_stale_report`: when a study's results are missing (a failed
  job: Snakemake removes a ``directory()`` output before the job runs), the
  report files that link into them are removed, so no report points at missing
  files; the next successful run renders them again.
* :func:`prune_pages`: the report folder holds exactly the pages of the
  current config (a disabled or removed study's old page is deleted).

Cheap to import: only the standard library.
"""

from __future__ import annotations

import csv
import shutil
from pathlib import Path

__all__ = ["clean_partials", "failed_checks", "prune_pages", "withdraw_stale_report"]

REPORT_FILES = ("index.html", "report.md")


def failed_checks(study_dir: str | Path, study_id: str | None = None) -> list[str]:
    """One line per failed check of a finished study (``checks.csv``); empty if all pass."""
    study_dir = Path(study_dir)
    study_id = study_id or study_dir.name
    path = study_dir / "checks.csv"
    if not path.is_file():
        return [f"{study_id}: {path} is missing (the study did not finish)"]
    with path.open(encoding="utf-8", newline="") as fh:
        rows = list(csv.DictReader(fh))
    return [f"{study_id}: check {r['id']} failed: expected {r['expected']}, computed "
            f"{r['computed']}, tolerance {r['tolerance']} ({r['description']})"
            for r in rows if r.get("passed") != "True"]


def clean_partials(results: str | Path) -> list[Path]:
    """Remove leftover ``results/.<study>.partial`` directories; return what was removed."""
    removed = []
    for p in sorted(Path(results).glob(".*.partial")):
        if p.is_dir():
            shutil.rmtree(p, ignore_errors=True)
            removed.append(p)
    return removed


def withdraw_stale_report(results: str | Path, studies: list[str]) -> list[Path]:
    """Remove the report files that would link into a missing ``results/<study>``.

    ``index.html`` and ``report.md`` link every study, so both go if any study of
    ``studies`` is missing; a missing study's own page goes too. Returns what was
    removed.
    """
    results = Path(results)
    report = results / "report"
    missing = [s for s in studies if not (results / s / "manifest.json").is_file()]
    if not missing or not report.is_dir():
        return []
    doomed = [report / f for f in REPORT_FILES] + [report / f"{s}.html" for s in missing]
    removed = []
    for p in doomed:
        if p.is_file():
            p.unlink()
            removed.append(p)
    return removed


def prune_pages(report: str | Path, keep: list[str | Path]) -> list[Path]:
    """Delete ``*.html`` and ``*.md`` files in ``report`` that are not in ``keep``."""
    report = Path(report)
    keep_names = {Path(k).name for k in keep}
    removed = []
    for p in sorted(report.iterdir()) if report.is_dir() else []:
        if p.is_file() and p.suffix in (".html", ".md") and p.name not in keep_names:
            p.unlink()
            removed.append(p)
    return removed
