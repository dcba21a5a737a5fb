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


def test_robustness_compares_like_with_like(default_config, claims):
    from dataclasses import replace

    from vibreport.studies.feeder_bowl import inputs as fbi
    from vibreport.studies.feeder_bowl import model as fbm

    p = fbm.params_of(fbi.parse(copy.deepcopy(default_config["feeder_bowl"])))
    # Theta(5+1) = 0.0856 must rise 5.14 % to 0.09; Theta(l + 1 %) = 0.08992 is still below
    assert fbm.theta_of(replace(p, l=p.l * 1.01), 5, 1) == pytest.approx(0.08992, abs=5e-6)
    e = fbm.error_to_limit(p, "l", 5, 1)
    assert e == pytest.approx(0.01017, abs=5e-5)
    assert fbm.theta_of(replace(p, l=p.l * (1 + e)), 5, 1) == pytest.approx(0.09, rel=1e-9)
    # the drive frequency: the closed-form inverse gives 62.27 Hz, +3.78 %
    d = fbm.evaluate(p, 5, 1)
    assert fbm.error_to_limit(p, "f", 5, 1) == pytest.approx(
        fbm.drive_frequency_at_limit(p, d) / p.f - 1, rel=1e-8)
    rb = claims["default"].loc["robustness"]
    assert "must rise by 5.14 %" in rb.claim and "a 1.02 % error in the plate length l" in rb.claim
    assert "1 % error" not in rb.claim and rb.verdict == "1.02 % error in l uses up the margin"


def test_above_resonance_counts_the_feasible_sets(claims):
    # 60 kg: M0/(I_O w^2) = 0.08976 < 0.09, yet none of the 6 sets above resonance is
    # feasible (the softest, 0+1, gives 0.0995 rad)
    ab = claims["mass_60"].loc["above_resonance"]
    assert "0.08976 rad" in ab.claim and "of the 6 sets above resonance searched, none is" \
        in ab.claim and "sets above resonance can be feasible" not in ab.claim
    assert ab.verdict == "0 of 6 feasible above resonance"
    ring = claims["thin_ring"].loc["above_resonance"]
    assert ring.verdict == "2 of 8 feasible above resonance", ring.claim  # 0+1 and 1+0


def test_one_third_claim_agrees_with_the_scorecard(claims):
    ot = claims["default"].loc["one_third"]
    # k1/dk_needed = 0.317, 5.02 % below 1/3: not_reproducible (outside the 5 % band)
    assert "0.317" in ot.claim and "5.02 % below 1/3" in ot.claim
    assert "outside the 5 % band" in ot.claim and "`not_reproducible`" in ot.claim
    assert "fits" not in ot.claim and "fits" not in ot.verdict
    assert ot.verdict == "stiffness reading not reproducible, closest (-5.02 %)"
