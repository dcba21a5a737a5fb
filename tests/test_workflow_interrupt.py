"""Interrupted and deleted studies are rebuilt by a plain rerun, byte for byte (slow).

Each test works on its own copy of a built tree (results and Snakemake's
metadata included), damages it as a user or a crash would, reruns plain
`snakemake --cores 2` (after `--unlock` where a kill left the lock) and compares
every CSV, SVG, MD, HTML and JSON file with the uninterrupted build.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import time

import pytest
import yaml
from wf_helpers import SNAKEMAKE, checksums, edit_config, planned_rules, smk

pytestmark = [pytest.mark.slow, pytest.mark.workflow]


@pytest.fixture(scope="module")
def reference(built):
    smk(built, "--cores", "2")  # the shared tree back at the defaults (a no-op if it is)
    assert planned_rules(built) == set()
    return built, checksums(built / "results")


def _enabled(wd):
    cfg = yaml.safe_load((wd / "config" / "config.yaml").read_text())
    return [s for s, section in cfg.items() if section.get("enabled")]


def _copy_built(built, tmp_path):
    wd = tmp_path / "wd"
    shutil.copytree(built, wd, symlinks=True)
    return wd


def _rerun_and_compare(wd, expected):
    stale = wd / "results" / ".removed_study.partial"
    stale.mkdir(parents=True, exist_ok=True)  # a leftover of some earlier kill
    smk(wd, "--cores", "2")
    got = checksums(wd / "results")
    assert got.keys() == expected.keys()
    assert [k for k in got if got[k] != expected[k]] == []
    assert not list((wd / "results").glob(".*.partial"))
    assert planned_rules(wd) == set()


def _default_sigint() -> None:
    """In the child before exec: SIGINT as a terminal gives it. A shell that starts the test
    run in the background (``cmd &`` without job control) ignores SIGINT, and an ignored
    signal is inherited: Snakemake and its job would then never see the user's Ctrl-C."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})


def _interrupt(built, wd, study, sig):
    """Copy the built tree to ``wd``, force ``study`` and send ``sig`` once it writes; True if
    the signal came in time (the job had not committed its output yet)."""
    if wd.exists():
        shutil.rmtree(wd)  # a tree an earlier try left (its lock goes with it)
    wd = _copy_built(built, wd.parent)
    partial = wd / "results" / f".{study}.partial"
    proc = subprocess.Popen([*SNAKEMAKE, "--cores", "2", "--forcerun", study], cwd=wd,
                            start_new_session=True, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, preexec_fn=_default_sigint)
    try:
        deadline = time.monotonic() + 300
        while not (partial / "tables").exists():  # the study has started writing
            assert proc.poll() is None, "the run ended before it could be interrupted"
            assert time.monotonic() < deadline, "the study never started"
            time.sleep(0.02)
        os.killpg(proc.pid, sig)
    finally:
        proc.wait(timeout=120)
    # Snakemake removed the old output before the job; the output exists again only if the
    # job committed it before the signal arrived (a fast study on a loaded machine)
    return not (wd / "results" / study).exists()


@pytest.mark.parametrize(("study", "sig"), [
    ("tuned_mass_dampers", signal.SIGKILL),
    ("feeder_bowl", signal.SIGINT),
])
def test_interrupted_forced_rebuild_is_rebuilt_byte_identical(reference, tmp_path, study, sig):
    built, expected = reference
    wd = tmp_path / "wd"
    in_time = False
    for _ in range(3):  # a signal that came after the job's commit interrupted nothing: again
        in_time = _interrupt(built, wd, study, sig)
        if in_time:
            break
    assert in_time, "three runs committed their output before the signal arrived"
    if sig == signal.SIGKILL:
        smk(wd, "--unlock")
    assert {study, "report", "checks", "all"} <= planned_rules(wd)
    _rerun_and_compare(wd, expected)


def test_deleted_study_is_rebuilt_byte_identical(reference, tmp_path):
    built, expected = reference
    wd = _copy_built(built, tmp_path)
    shutil.rmtree(wd / "results" / "central_difference")
    assert planned_rules(wd) == {"central_difference", "report", "checks", "all"}
    _rerun_and_compare(wd, expected)

    # disabling a study removes its page: the report folder holds the current pages only
    edit_config(wd, lambda c: c["feeder_bowl"].update(enabled=False))
    smk(wd, "--cores", "2")
    pages = sorted(p.name for p in (wd / "results" / "report").iterdir())
    enabled = [s for s in _enabled(wd) if s != "feeder_bowl"]
    assert pages == sorted(["index.html", "report.md", *(f"{s}.html" for s in enabled)])
    assert "feeder_bowl" not in (wd / "results" / "checks_passed.txt").read_text()


def test_yaml_errors_stop_the_workflow_with_line_and_key(reference, tmp_path):
    built, expected = reference
    wd = _copy_built(built, tmp_path)
    path = wd / "config" / "config.yaml"
    original = path.read_text()
    for old, new, message in [
        ("  enabled: true\n", "  enabled: true\n  enabled: false\n",
         ("vibreport: config error at central_difference.enabled: duplicate key 'enabled' in "
          "config/config.yaml (lines 12 and 13)")),
        ("omega: 12.5", "omega: [12.5", "vibreport: config error at config/config.yaml, line"),
        ("record_s: 1800.0", "record_s: .inf",
         "vibreport: config error at tuned_mass_dampers.simulation.record_s: Infinity is not"),
    ]:
        path.write_text(original.replace(old, new, 1))
        proc = smk(wd, "--cores", "2", check=False)
        assert proc.returncode != 0
        assert message in proc.stdout + proc.stderr
    # YAML 1.2 float without a dot: accepted, same value, nothing to rerun
    path.write_text(original.replace("max_sample_steps: 2.0e+9", "max_sample_steps: 2e9"))
    assert planned_rules(wd) == set()
    assert checksums(wd / "results") == expected


def test_failed_job_leaves_no_report_pointing_at_missing_files(reference, tmp_path):
    """A study job that fails (here: its scratch path is blocked by a file) withdraws the
    report files that link into its missing results; fixing the cause and rerunning
    restores the build byte for byte."""
    built, expected = reference
    wd = _copy_built(built, tmp_path)
    blocker = wd / "results" / ".feeder_bowl.partial"
    blocker.write_text("not a directory")
    proc = smk(wd, "--cores", "2", "--forcerun", "feeder_bowl", check=False)
    assert proc.returncode != 0
    report = wd / "results" / "report"
    assert not (wd / "results" / "feeder_bowl").exists()
    others = [s for s in _enabled(wd) if s != "feeder_bowl"]
    assert sorted(p.name for p in report.iterdir()) == sorted(f"{s}.html" for s in others)
    assert "vibreport: removed results/report/index.html" in proc.stdout + proc.stderr
    blocker.unlink()
    _rerun_and_compare(wd, expected)
