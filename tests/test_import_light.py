"""Validation and the code digest are cheap: no numba, scipy, matplotlib or pandas.

The workflow's start-up (``workflow/rules/common.smk``) validates the config and
digests every study's code on each ``snakemake`` call, including ``snakemake -n``;
a study's ``__init__`` and ``inputs`` therefore import only numpy and the frame's
light modules. Each check runs in a fresh interpreter.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
HEAVY = ("numba", "scipy", "matplotlib", "pandas")

_PROBE = """
import sys
{code}
heavy = [m for m in {heavy!r} if m in sys.modules]
print(",".join(heavy))
"""


def _heavy_after(code: str) -> list[str]:
    out = subprocess.run([sys.executable, "-c", _PROBE.format(code=code, heavy=HEAVY)],
                         cwd=REPO, capture_output=True, text=True, check=True)
    return [m for m in out.stdout.strip().split(",") if m]


def test_workflow_start_up_is_light():
    code = """
from vibreport import code_digest
from vibreport.config import ConfigError, config_digest, load_yaml
from vibreport.studies import available_studies, study_code_parts
from vibreport.study import validate_config
cfg = load_yaml("config/config.yaml")
validate_config(cfg, "config/schema.yaml")
digests = [code_digest(*study_code_parts(s)) for s in available_studies()]
config_digest(cfg)
"""
    assert _heavy_after(code) == []


@pytest.mark.parametrize("module", ["vibreport.study", "vibreport.config"])
def test_frame_entry_points_are_light(module):
    assert _heavy_after(f"import {module}") == []


def test_every_study_validates_lightly():
    code = """
from vibreport.config import load_yaml
from vibreport.studies import available_studies, load_study
cfg = load_yaml("config/config.yaml")
for s in available_studies():
    load_study(s).validate(cfg[s])
"""
    assert _heavy_after(code) == []


def test_cached_validation_runs_once_and_still_rejects(tmp_path, default_config):
    import copy

    from vibreport.config import ConfigError
    from vibreport.study import validate_config_cached

    schema = REPO / "config" / "schema.yaml"
    assert validate_config_cached(default_config, schema, tmp_path) is True
    assert validate_config_cached(default_config, schema, tmp_path) is False  # cached
    assert len(list(tmp_path.glob("validated-*"))) == 1
    bad = copy.deepcopy(default_config)
    bad["central_difference"]["cases"][0]["dt"] = -0.04
    with pytest.raises(ConfigError, match=r"central_difference\.cases\[0\]\.dt"):
        validate_config_cached(bad, schema, tmp_path)
    with pytest.raises(ConfigError):  # a failure is never cached
        validate_config_cached(bad, schema, tmp_path)
    assert validate_config_cached(default_config, schema, tmp_path) is False


def test_cached_validation_stays_light(tmp_path):
    code = f"""
from vibreport.config import load_yaml
from vibreport.study import validate_config_cached
cfg = load_yaml("config/config.yaml")
validate_config_cached(cfg, "config/schema.yaml", {str(tmp_path)!r})
"""
    assert _heavy_after(code) == []
