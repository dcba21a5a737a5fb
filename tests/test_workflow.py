"""The Snakemake workflow on a temporary copy of the repository (slow).

Covers the frame issue's "done when" list: a dry run, a real run, nothing to do
afterwards, an edit of one study's input reruns only that study and the report,
a bad value is rejected before anything runs and leaves results/ untouched,
`snakemake --lint` is clean, two clean builds are byte-identical, and a killed
run leaves nothing a rerun would accept.
"""

from __future__ import annotations

import os
import signal
import subprocess
import time

import pytest
import yaml
from wf_helpers import SNAKEMAKE, checksums, copy_repo, edit_config, planned_rules, smk

pytestmark = [pytest.mark.slow, pytest.mark.workflow]

def test_dry_run_plans_every_enabled_study(repo, tmp_path):
    wd = copy_repo(repo, tmp_path)
    cfg = yaml.safe_load((wd / "config" / "config.yaml").read_text())
    enabled = {k for k, v in cfg.items() if v.get("enabled")}
    assert planned_rules(wd) == enabled | {"report", "checks", "all"}


def test_lint_is_clean(built):
    proc = smk(built, "--lint", check=False)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_build_writes_all_reports(built):
    report = built / "results" / "report"
    cfg = yaml.safe_load((built / "config" / "config.yaml").read_text())
    for study, section in cfg.items():
        if section.get("enabled"):
            assert (report / f"{study}.html").is_file()
            for name in ("source_comparison.csv", "checks.csv", "manifest.json"):
                assert (built / "results" / study / name).is_file()
    assert (report / "index.html").is_file()
    assert (report / "report.md").is_file()
    assert not list((built / "results").glob(".*.partial"))


def test_nothing_to_do_after_build(built):
    assert planned_rules(built) == set()


def test_bad_value_rejected_before_running(built):
    before = checksums(built / "results")
    original = (built / "config" / "config.yaml").read_text()
    try:
        edit_config(built, lambda c: c["central_difference"]["cases"][0].update(dt=-0.04))
        proc = smk(built, "--cores", "2", check=False)
        assert proc.returncode != 0
        out = proc.stdout + proc.stderr
        assert "central_difference.cases[0].dt: -0.04 is not allowed; must be > 0" in out
    finally:
        (built / "config" / "config.yaml").write_text(original)
    assert checksums(built / "results") == before


def test_unknown_key_rejected(built):
    original = (built / "config" / "config.yaml").read_text()
    try:
        edit_config(built, lambda c: c["feeder_bowl"].update(typo_key=1))
        proc = smk(built, "-n", check=False)
        assert proc.returncode != 0
        assert "feeder_bowl.typo_key: 1 is not allowed; unknown key" in proc.stdout + proc.stderr
    finally:
        (built / "config" / "config.yaml").write_text(original)


def test_editing_one_study_reruns_only_it_and_the_report(built):
    original = (built / "config" / "config.yaml").read_text()
    before = checksums(built / "results")
    try:
        edit_config(built, lambda c: c["feeder_bowl"]["bowl"].update(mass_kg=42.0))
        assert planned_rules(built) == {"feeder_bowl", "report", "checks", "all"}
        smk(built, "--cores", "2")
        after = checksums(built / "results")
        changed = {k.split("/")[0] for k in after if after[k] != before.get(k)}
        assert changed == {"feeder_bowl", "report"}
        page = (built / "results" / "report" / "feeder_bowl.html").read_text()
        assert "changed by the user" in page
        comparison = (built / "results" / "feeder_bowl" / "source_comparison.csv").read_text()
        assert "not_applicable" in comparison
    finally:
        (built / "config" / "config.yaml").write_text(original)
    # back to the defaults: the study and the report rerun once more
    assert planned_rules(built) == {"feeder_bowl", "report", "checks", "all"}


def test_two_clean_builds_are_byte_identical(built, repo, tmp_path):
    wd = copy_repo(repo, tmp_path)
    smk(wd, "--cores", "2")
    smk(built, "--cores", "2")  # bring the shared copy back to the defaults
    first, second = checksums(built / "results"), checksums(wd / "results")
    assert first.keys() == second.keys()
    assert [k for k in first if first[k] != second[k]] == []


def test_killed_run_leaves_nothing_a_rerun_would_accept(repo, tmp_path):
    """SIGKILL in the middle of a study: no results/<study>, and the rerun redoes it."""

    def only_central_difference(cfg):
        for study, section in cfg.items():
            section["enabled"] = study == "central_difference"

    wd = copy_repo(repo, tmp_path)
    edit_config(wd, only_central_difference)
    partial = wd / "results" / ".central_difference.partial"
    proc = subprocess.Popen([*SNAKEMAKE, "--cores", "1"], cwd=wd, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 120
        while not (partial / "tables").exists():  # the study has started writing
            assert proc.poll() is None, "the run ended before it could be killed"
            assert time.monotonic() < deadline, "the study never started"
            time.sleep(0.02)
        os.killpg(proc.pid, signal.SIGKILL)
    finally:
        proc.wait(timeout=60)
    assert not (wd / "results" / "central_difference").exists()
    smk(wd, "--unlock")
    assert "central_difference" in planned_rules(wd)
    smk(wd, "--cores", "2")
    assert (wd / "results" / "central_difference" / "manifest.json").is_file()
    assert not partial.exists()
    assert planned_rules(wd) == set()
