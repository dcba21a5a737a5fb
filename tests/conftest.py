"""Shared fixtures: the repository paths and the default config."""

from __future__ import annotations

from pathlib import Path

import os

import matplotlib
import pytest
from hypothesis import HealthCheck, settings

matplotlib.use("Agg")

# Hypothesis profiles (tests/test_property_inputs.py): `ci` is the default and what
# .ci/run runs (derandomized, so CI is reproducible); `thorough` runs locally with
# `--hypothesis-profile thorough` (or HYPOTHESIS_PROFILE=thorough).
_SLOW_OK = [HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.filter_too_much]
settings.register_profile("ci", max_examples=10, derandomize=True, deadline=None,
                          database=None, suppress_health_check=_SLOW_OK, print_blob=True)
settings.register_profile("thorough", max_examples=100, deadline=None,
                          suppress_health_check=_SLOW_OK, print_blob=True)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO


@pytest.fixture(scope="session")
def default_config() -> dict:
    from vibreport.config import load_yaml

    return load_yaml(REPO / "config" / "config.yaml")


@pytest.fixture(scope="session")
def schema() -> dict:
    from vibreport.config import load_yaml

    return load_yaml(REPO / "config" / "schema.yaml")


@pytest.fixture(scope="session")
def default_results(default_config, tmp_path_factory):
    """``get(study) -> Path``: the study run once per test session with the default config.

    Shared by every test that reads a default run (read only: do not write into it).
    """
    import copy

    from vibreport.study import run_study

    cache: dict[str, Path] = {}

    def get(study: str) -> Path:
        if study not in cache:
            out = tmp_path_factory.mktemp(f"default_{study}") / study
            run_study(study, copy.deepcopy(default_config[study]), out)
            cache[study] = out
        return cache[study]

    return get


@pytest.fixture(scope="session")
def built(tmp_path_factory) -> Path:
    """A temporary copy of the repository after `snakemake --cores 2` (default config)."""
    from wf_helpers import copy_repo, planned_rules, smk

    wd = copy_repo(REPO, tmp_path_factory.mktemp("wf"))
    assert planned_rules(wd) >= {"report", "all"}
    smk(wd, "--cores", "2")
    return wd
