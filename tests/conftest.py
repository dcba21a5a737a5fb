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
def built(tmp_path_factory) -> Path:
    """A temporary copy of the repository after `snakemake --cores 2` (default config)."""
    from wf_helpers import copy_repo, planned_rules, smk

    wd = copy_repo(REPO, tmp_path_factory.mktemp("wf"))
    assert planned_rules(wd) >= {"report", "all"}
    smk(wd, "--cores", "2")
    return wd
