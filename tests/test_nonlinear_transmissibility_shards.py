"""nonlinear_transmissibility shards: the time-domain lanes split into batches.

The merged result is bit-identical for 1, 3 and 7 shards and equal to the
unsharded run (the shard function runs in-process here; the workflow tests
dry-run the shard jobs through Snakemake, and the SLURM profile where its
plugin is installed).
"""

from __future__ import annotations

import copy
import dataclasses
import importlib.util
import re
import shutil

import numpy as np
import pandas as pd
import pytest
import yaml

from vibreport.config import ConfigError
from vibreport.studies.nonlinear_transmissibility import forced, shards
from vibreport.studies.nonlinear_transmissibility import inputs as nin
from vibreport.studies.nonlinear_transmissibility import time_domain as tdm

ID = "nonlinear_transmissibility"


def _cfg(default_config, n_shards=1, **td):
    """The default section with a coarser sweep (step 5 rad/s, as the quick build): fast."""
    c = copy.deepcopy(default_config[ID])
    c["time_domain"]["sweep"]["step"] = 5.0
    c["time_domain"].update(n_shards=n_shards, **td)
    return c


@pytest.fixture(scope="module")
def reference(default_config):
    inp = nin.parse(_cfg(default_config))
    p = tdm.plan(inp, tdm.sweep_hb_folds(inp))
    res = tdm.simulate(inp, p)
    return p, res, tdm.tables(p, res)


def _same_runs(got, ref):
    assert len(got) == len(ref)
    for g, r in zip(got, ref, strict=True):
        for f in dataclasses.fields(r):
            a, b = getattr(g, f.name), getattr(r, f.name)
            assert a.dtype == b.dtype and np.array_equal(a, b), f.name


@pytest.mark.parametrize("n_shards", [1, 3, 7])
def test_merged_shards_are_bit_identical(default_config, reference, tmp_path, n_shards):
    p_ref, res_ref, tab_ref = reference
    inp = nin.parse(_cfg(default_config, n_shards))
    for k in range(n_shards):
        shards.run_shard(inp, shards.TASK, k, tmp_path)
    assert len(list((tmp_path / shards.TASK).glob("*.npz"))) == n_shards
    assert not list(tmp_path.rglob("*.partial.npz"))
    p = tdm.plan(inp, tdm.sweep_hb_folds(inp))
    assert p.lanes == p_ref.lanes
    got = tdm.simulate_all(inp, p, shards=tmp_path)
    _same_runs(got, res_ref)
    for name, df in tdm.tables(p, got).items():
        pd.testing.assert_frame_equal(df, tab_ref[name], check_exact=True)
    # in-process, batch by batch (vibreport run with n_shards > 1): the same bits
    _same_runs(tdm.simulate_all(inp, p), res_ref)


def test_lane_batches_cover_every_lane_and_split_the_sweeps(reference):
    p = reference[0]
    n_runs = [len(lane) for lane in p.lanes]
    sweeps = [i for i, (kind, _) in enumerate(p.tags) if kind == "sweep"]
    assert len(sweeps) == 2 and min(n_runs[i] for i in sweeps) > 30
    for k_all in (1, 3, 7):
        rows = [tdm.lane_rows(p, k_all, k) for k in range(k_all)]
        assert rows[0][0] == 0 and rows[-1][1] == len(p.lanes)
        assert all(rows[k][1] == rows[k + 1][0] for k in range(k_all - 1))
        for a, b in rows:
            assert sum(n_runs[a:b]) <= sum(n_runs) / k_all + max(n_runs)
        if k_all > 1:  # the two sweep directions (the longest lanes) in different jobs
            owner = [next(k for k, (a, b) in enumerate(rows) if a <= i < b) for i in sweeps]
            assert owner[0] != owner[1]


def test_shard_job_folds_equal_the_root_table(default_config):
    """A shard job computes the sweep case's folds alone; the study's job reads its table."""
    inp = nin.parse(_cfg(default_config))
    alone = tdm.sweep_hb_folds(inp)
    assert alone == tdm.sweep_hb_folds(inp, forced.roots_table(inp)[1])
    assert alone == pytest.approx([115.54, 208.15], abs=0.01)  # the HB folds of the sweep case
    c = _cfg(default_config)
    c["time_domain"]["sweep"]["P"] = 2000.0  # not among forced_response.cases: no refinement
    assert tdm.sweep_hb_folds(nin.parse(c)) == []


def test_shard_of_another_config_refused(default_config, tmp_path):
    inp = nin.parse(_cfg(default_config, 3))
    for k in range(3):
        shards.run_shard(inp, shards.TASK, k, tmp_path)
    c = _cfg(default_config, 3)
    c["time_domain"]["points"][0][4] = 71.0
    other = nin.parse(c)
    with pytest.raises(ValueError, match="other time-domain lanes"):
        tdm.simulate_all(other, tdm.plan(other, tdm.sweep_hb_folds(other)), shards=tmp_path)
    with pytest.raises(ValueError, match="unknown time-domain task"):
        shards.run_shard(inp, "sweep", 0, tmp_path)


@pytest.mark.parametrize(("value", "allowed"), [
    (0, "must be an integer >= 1"), (2.5, "must be an integer >= 1"),
    (True, "must be an integer >= 1"), (69, "must be at most 68, the most time-domain lanes"),
])
def test_n_shards_refused(default_config, value, allowed):
    with pytest.raises(ConfigError, match="time_domain.n_shards") as e:
        nin.parse(_cfg(default_config, value))
    assert allowed in str(e.value)
    # 64 = 2 x 19 points + 6 regularization checks + 2 sweeps + 2 middle-root starts
    #      + 12 overlay runs + 4 multi-harmonic checks
    assert nin.parse(_cfg(default_config, 64)).time_domain.n_shards == 64


def test_workflow_view(default_config):
    assert shards.workflow_plan(_cfg(default_config)) == {}
    c = _cfg(default_config, 3)
    assert shards.workflow_plan(c) == {"time_domain": []}
    assert shards.workflow_files(c, ["time_domain"]) == [
        f"results/.shards/nonlinear_transmissibility/time_domain/{k}.npz" for k in range(3)]
    c["enabled"] = False
    assert shards.workflow_plan(c) == {}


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
    overlay = _overlay(tmp_path, f"{ID}:\n  time_domain:\n    n_shards: 3\n")
    proc = smk(wd, "-n", "--configfile", str(overlay))
    text = proc.stdout + proc.stderr
    assert re.search(rf"^{ID}_shard\s+3\s*$", text, re.MULTILINE)
    assert re.search(rf"^{ID}\s+1\s*$", text, re.MULTILINE)
    assert f"results/.shards/{ID}/time_domain/2.npz" in text
    # the default: no shard jobs
    proc = smk(wd, "-n")
    text = proc.stdout + proc.stderr
    assert f"{ID}_shard" not in text


@pytest.mark.slow
@pytest.mark.workflow
@pytest.mark.skipif(importlib.util.find_spec("snakemake_executor_plugin_slurm") is None,
                    reason="snakemake-executor-plugin-slurm is not installed")
def test_slurm_profile_dry_run(repo, tmp_path):
    from wf_helpers import copy_repo, smk

    wd = copy_repo(repo, tmp_path / "wd")
    cfg = yaml.safe_load((wd / "profiles" / "slurm" / "config.v9+.yaml").read_text())
    assert cfg["executor"] == "slurm" and f"{ID}_shard" in cfg["set-resources"]
    overlay = _overlay(tmp_path, f"{ID}:\n  time_domain:\n    n_shards: 7\n")
    proc = smk(wd, "-n", "--profile", "profiles/slurm", "--configfile", str(overlay))
    text = proc.stdout + proc.stderr
    assert re.search(rf"^{ID}_shard\s+7\s*$", text, re.MULTILINE)
    shutil.rmtree(wd / ".snakemake", ignore_errors=True)
