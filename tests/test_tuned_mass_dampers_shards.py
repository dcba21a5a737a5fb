"""tuned_mass_dampers shards: the Monte Carlo split by case, damper and sample batch.

The merged result is bit-identical for 1, 3 and 7 shards and equal to the
unsharded run (the shard kernel runs in-process here; the workflow tests dry-run
the shard jobs through Snakemake, and the SLURM profile where its plugin is
installed).
"""

from __future__ import annotations

import copy
import importlib.util
import re
import shutil

import pandas as pd
import pytest
import yaml

from vibreport.studies.tuned_mass_dampers import chain, shards, simulation
from vibreport.studies.tuned_mass_dampers import inputs as tin

ID = "tuned_mass_dampers"


def _small(default_config, n_shards=1):
    """7 samples of a 300 s record (fast), every task of the default config."""
    c = copy.deepcopy(default_config[ID])
    sim = c["simulation"]
    sim.update(n_samples=7, batch_size=2, dt_halving_check_samples=2, record_s=240.0,
               warmup_s=60.0, n_shards=n_shards)
    return c


def _run_shards(inp, folder):
    for phase in (1, 2):  # the order the workflow's DAG gives
        for task in shards.tasks(inp):
            if task.phase == phase:
                for k in range(inp.simulation.n_shards):
                    shards.run_shard(inp, task.name, k, folder)


@pytest.fixture(scope="module")
def reference(default_config):
    inp = tin.parse(_small(default_config))
    lin, _, _ = chain.linearised_curves(inp)
    return lin, simulation.monte_carlo(inp, lin)


@pytest.mark.parametrize("n_shards", [1, 3, 7])
def test_merged_shards_are_bit_identical(default_config, reference, tmp_path, n_shards):
    lin, ref = reference
    inp = tin.parse(_small(default_config, n_shards))
    _run_shards(inp, tmp_path)
    files = sorted(tmp_path.rglob("*.npz"))
    assert len(files) == len(shards.tasks(inp)) * n_shards
    got = simulation.monte_carlo(inp, lin, shards=tmp_path)
    for name in ("table", "details", "scan_df", "side_by_side"):
        pd.testing.assert_frame_equal(getattr(got, name), getattr(ref, name), check_exact=True)
    assert got.halving == ref.halving
    assert ({c: r.sample_steps for c, r in got.runs.items()}
            == {c: r.sample_steps for c, r in ref.runs.items()})
    if n_shards == 3:  # in-process, batch by batch (bounded memory): the same bits
        mem = simulation.monte_carlo(inp, lin)
        pd.testing.assert_frame_equal(mem.table, ref.table, check_exact=True)
        pd.testing.assert_frame_equal(mem.scan_df, ref.scan_df, check_exact=True)


def test_plan_phase2_tasks_need_their_case_none(default_config):
    plan = shards.plan(tin.parse(default_config[ID]))
    assert plan["fig4-none"] == [] and plan["fig6-d0-linear"] == []
    assert plan["fig6-d2-friction"] == ["fig6-none"]
    assert plan["scan-fig4_C"] == ["fig4-none"]
    assert len(plan) == 10  # 2 no-TMD runs, 5 dampers, 3 scans


def test_more_shards_than_samples_refused(default_config):
    from vibreport.config import ConfigError

    c = _small(default_config, 8)
    with pytest.raises(ConfigError, match="simulation.n_shards: 8 is not allowed"):
        tin.parse(c)


# --------------------------------------------------------------------------- Snakemake


def _overlay(tmp_path, text):
    path = tmp_path / "overlay.yaml"
    path.write_text(text)
    return path


@pytest.mark.slow
@pytest.mark.workflow
def test_dry_run_plans_the_shard_jobs(repo, tmp_path):
    from wf_helpers import copy_repo, smk

    wd = copy_repo(repo, tmp_path / "wd")
    overlay = _overlay(tmp_path, "tuned_mass_dampers:\n  simulation:\n    n_shards: 3\n")
    proc = smk(wd, "-n", "--configfile", str(overlay))
    text = proc.stdout + proc.stderr
    assert re.search(r"^tuned_mass_dampers_shard\s+30\s*$", text, re.MULTILINE)  # 10 tasks x 3 batches
    assert "results/.shards/tuned_mass_dampers/fig6-d2-friction/2.npz" in text


@pytest.mark.slow
@pytest.mark.workflow
@pytest.mark.skipif(importlib.util.find_spec("snakemake_executor_plugin_slurm") is None,
                    reason="snakemake-executor-plugin-slurm is not installed")
def test_slurm_profile_dry_run(repo, tmp_path):
    from wf_helpers import copy_repo, smk

    wd = copy_repo(repo, tmp_path / "wd")
    cfg = yaml.safe_load((wd / "profiles" / "slurm" / "config.v9+.yaml").read_text())
    assert cfg["executor"] == "slurm"
    overlay = _overlay(tmp_path, "tuned_mass_dampers:\n  simulation:\n    n_samples: 10000\n"
                                 "    max_sample_steps: 3.0e+10\n    n_shards: 50\n")
    proc = smk(wd, "-n", "--profile", "profiles/slurm", "--configfile", str(overlay))
    text = proc.stdout + proc.stderr
    assert re.search(r"^tuned_mass_dampers_shard\s+500\s*$", text, re.MULTILINE)
    shutil.rmtree(wd / ".snakemake", ignore_errors=True)
