"""Review 1 of the feeder_bowl page: the claims under edited inputs (thin-ring inertia, a
60 kg bowl) and the defaults, each defect pinned with the numbers the closed form gives."""

from __future__ import annotations

import copy

import pandas as pd
import pytest

from vibreport.study import run_study

EDITS = {"default": {}, "thin_ring": {("bowl", "inertia_model"): "thin_ring"},
         "mass_60": {("bowl", "mass_kg"): 60.0}}


@pytest.fixture(scope="module")
def claims(default_config, tmp_path_factory):
    out = {}
    for name, edits in EDITS.items():
        c = copy.deepcopy(default_config["feeder_bowl"])
        for path, value in edits.items():
            node = c
            for part in path[:-1]:
                node = node[part]
            node[path[-1]] = value
        d = tmp_path_factory.mktemp(f"fb_{name}") / "feeder_bowl"
        run_study("feeder_bowl", c, d, save_figures=False)
        out[name] = pd.read_csv(d / "claims.csv").set_index("id")
    return out


def test_answer_names_the_chosen_set_and_flags_resonance(claims):
    ring = claims["thin_ring"].loc["answer", "claim"]
    # 1+0: Theta = 0.0889 rad, beta = 2.03, margin 1.2 %, above resonance (f_n = 29.6 Hz)
    assert "**1+0** ($\\Theta$ = 0.0889 rad, $\\beta$ = 2.03, margin 1.2 %" in ring
    assert "above resonance" in ring and "29.6 Hz" in ring and "passes through resonance" in ring
    assert "best set below resonance is **7+1** ($\\Theta$ = 0.0872 rad" in ring
    assert "5+1" in ring and "over the limit" in ring
    m60 = claims["mass_60"].loc["answer", "claim"]
    assert "**6+1** ($\\Theta$ = 0.0864 rad" in m60 and "above resonance" not in m60
    assert "**5+1** ($\\Theta$ = 0.0856 rad" in claims["default"].loc["answer", "claim"]


def test_next_warns_that_the_worked_example_choice_runs_above_resonance(claims):
    nxt = claims["default"].loc["next", "claim"]
    assert "the truth's choice is **1+0** ($\\Theta$ = 0.0889 rad, $\\beta$ = 2.03, margin " \
        "1.2 %" in nxt
    assert "passes through resonance" in nxt and "**7+1** ($\\Theta$ = 0.0872 rad" in nxt
