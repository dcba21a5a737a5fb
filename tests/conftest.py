"""Shared fixtures: the repository paths and the default config."""

from __future__ import annotations

from pathlib import Path

import matplotlib
import pytest

matplotlib.use("Agg")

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
