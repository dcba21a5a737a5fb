"""Every study works for physically valid inputs, not only for the source's numbers.

Hypothesis draws config sections from each study's declared ranges
(``src/vibreport/studies/<id>/ranges.yaml``, ``tests/property_strategies/<id>.py``;
see ``tests/property_inputs.py``), and each example runs the study in quick mode
with figure saving off and asserts:

* the drawn section passes validation (a range that ``inputs.parse`` refuses is a
  defect of the ranges file, not a pass), and the study runs without an exception;
* every independent check passes (or is pinned to the defaults and not applicable);
* no table holds an infinity, and NaN (an empty cell) only in a column that has one
  at the defaults too (a cell that is not applicable by construction);
* every claim is rendered on the study's page with its verdict.

Profiles (``tests/conftest.py``): ``ci`` (the default: derandomized, 10 examples per
study, what ``.ci/run`` runs) and ``thorough`` (100 per study, random):
``pytest -m slow tests/test_property_inputs.py --hypothesis-profile thorough``.
"""

from __future__ import annotations

import copy
import json
import tempfile
from functools import cache
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from hypothesis import example, given, note
from markupsafe import escape
from property_inputs import examples, load_ranges, section_strategy

from vibreport.config import ConfigError, load_config, load_yaml, quick_keys
from vibreport.integrity import failed_checks
from vibreport.report import build_report
from vibreport.study import run_study, validate_config

REPO = Path(__file__).resolve().parents[1]
STUDIES = ["central_difference", "tuned_mass_dampers", "feeder_bowl", "vehicle_models",
           "bump_loads_and_sizing", "nonlinear_transmissibility"]

pytestmark = pytest.mark.slow


@cache
def _quick_config() -> tuple[dict, dict]:
    cfg = load_config(REPO / "config" / "config.yaml", REPO / "config" / "quick.yaml")
    return cfg, quick_keys(cfg, load_yaml(REPO / "config" / "quick.yaml"))


def _run(study: str, section: dict, root: Path) -> Path:
    cfg, reduced = _quick_config()
    out = root / study
    run_study(study, section, out, quick=reduced.get(study, []), save_figures=False)
    return out


def _nonfinite(out: Path) -> dict[str, set[str]]:
    """``{table: {column: 'nan' | 'inf'}}`` of the non-finite numeric cells."""
    found: dict[str, dict[str, str]] = {}
    for f in sorted((out / "tables").glob("*.csv")):
        df = pd.read_csv(f)
        for col in df.select_dtypes("number").columns:
            v = df[col].to_numpy(dtype=float)
            if np.isinf(v).any():
                found.setdefault(f.name, {})[col] = "inf"
            elif np.isnan(v).any():
                found.setdefault(f.name, {})[col] = "nan"
    return found


@cache
def _default_nan_columns(study: str) -> frozenset[tuple[str, str]]:
    cfg, _ = _quick_config()
    with tempfile.TemporaryDirectory() as tmp:
        found = _nonfinite(_run(study, copy.deepcopy(cfg[study]), Path(tmp)))
    return frozenset((t, c) for t, cols in found.items() for c, k in cols.items() if k == "nan")


def _check_example(study: str, section: dict, *, in_hypothesis: bool = True) -> None:
    cfg, _ = _quick_config()
    config = {**copy.deepcopy(cfg), study: section}
    if in_hypothesis:
        note(json.dumps(section, sort_keys=True, default=str))
    try:
        validate_config(config, REPO / "config" / "schema.yaml", studies=[study])
    except ConfigError as err:  # the ranges must describe inputs the study accepts
        pytest.fail(f"drawn input refused by validation: {err}")
    allowed_nan = _default_nan_columns(study)
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        out = _run(study, config[study], root)
        failures = failed_checks(out, study)
        assert not failures, failures
        bad = {(t, c): k for t, cols in _nonfinite(out).items() for c, k in cols.items()
               if k == "inf" or (t, c) not in allowed_nan}
        assert not bad, f"non-finite table cells: {bad}"
        build_report(studies=[study], results_dir=root, out_dir=root / "report",
                     template_dir=REPO / "templates", config=config)
        page = (root / "report" / f"{study}.html").read_text(encoding="utf-8")
        manifest = json.loads((out / "manifest.json").read_text(encoding="utf-8"))
        for c in manifest.get("claims") or []:
            assert f'id="claim-{c["id"]}"' in page, f"claim {c['id']} not rendered"
            assert f"<b>{escape(c['verdict'])}</b>" in page, f"verdict of {c['id']} not shown"


def _property_test(study: str):
    cfg, _ = _quick_config()
    base = copy.deepcopy(cfg[study])

    @given(section_strategy(study, base))
    def check(section):
        _check_example(study, section)

    for ex in examples(study, base):
        check = example(ex)(check)
    return check


@pytest.mark.parametrize("study", STUDIES)
def test_study_works_for_valid_inputs(study):
    if not load_ranges(study):
        pytest.skip(f"{study} declares no ranges.yaml yet")
    _property_test(study)()


@pytest.mark.parametrize("study", STUDIES)
def test_default_inputs_pass_the_same_assertions(study):
    """The harness's own baseline: the default (quick) section passes every assertion."""
    cfg, _ = _quick_config()
    _check_example(study, copy.deepcopy(cfg[study]), in_hypothesis=False)
