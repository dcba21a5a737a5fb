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
