"""Review 1 of the central_difference page: claims under edited inputs (K22 = 200000, a
load frequency of 8 rad/s) and the defaults, each defect pinned with its numbers."""

from __future__ import annotations

import copy

import pandas as pd
import pytest

from vibreport.study import run_study

P = "central_difference"
EDITS = {"default": {}, "stiff_x2": {"K": [[3000.0, -1200.0], [-1200.0, 200000.0]]},
         "omega_8": {"omega": 8.0}}


def _small(cfg):
    cfg["checks"].update(convergence_dt=[0.01, 0.005, 0.0025, 0.00125],
                         sweep_dt=[0.04, 0.0885], stability_dt=[0.1], stability_t_end=12.0)
    cfg["sdof_car"].update(zeta=[0.25], initial_conditions=[{"x0": 0.05, "v0": 0.0}],
                           dt=[0.02, 0.01, 0.005])
    return cfg


@pytest.fixture(scope="module")
def runs(default_config, tmp_path_factory):
    out = {}
    for name, edit in EDITS.items():
        c = _small(copy.deepcopy(default_config[P]))
        if "K" in edit:
            c["system"]["K"] = edit["K"]
        if "omega" in edit:
            c["load"]["omega"] = edit["omega"]
        d = tmp_path_factory.mktemp(f"cd_{name}") / P
        with pytest.MonkeyPatch.context() as mp:
            mp.setenv("VIBREPORT_FIGURE_WORKERS", "0")
            mp.setattr("vibreport.plotting.save_figure", lambda *args: None)
            run_study(P, c, d)
        out[name] = d
    return out


def _claims(runs, name):
    return pd.read_csv(runs[name] / "claims.csv").set_index("id")


def test_no_resonance_peak_is_said_so_and_unstable_case_named(runs):
    c = _claims(runs, "stiff_x2")
    ts = c.loc["timestep_claim", "claim"]
    # the x1 amplitude is largest at the first sweep point, 0.8945 rad/s: no resonance
    assert "no $x_1$ resonance peak" in ts and "lies above the $x_1$ resonance" not in ts
    br = c.loc["below_resonance"]
    assert "nowhere" not in br.claim and br.verdict == "no resonance in the band"
    nxt = c.loc["next", "claim"]
    # example 2 (dt = 0.05 s) beyond the 0.04472 s limit: rho = 1.1745
    assert "binds only for a stiffer model" not in nxt
    assert "example 2 (Δt = 0.05 s, ρ = 1.1745) exceeds it and is unstable" in nxt
    # the defaults keep their peak at 9.463 rad/s
    d = _claims(runs, "default")
    assert "lies above the $x_1$ resonance (9.463 rad/s)" in d.loc["timestep_claim", "claim"]
    assert "binds only for a stiffer model" in d.loc["next", "claim"]


def test_step_advice_quotes_the_governing_dof(runs):
    sa = _claims(runs, "omega_8").loc["step_advice", "claim"]
    # dt <= 0.0367 s comes from x2: example 1 (0.04 s) gives -1.18 % in x2 (-0.91 % in x1)
    assert "**Δt ≤ 0.0367 s**" in sa and "set by $x_2$" in sa
    assert "-1.18 % in $x_2$ for example 1" in sa and "-0.91 % in $x_1$" not in sa
    assert "set by $x_1$" in _claims(runs, "default").loc["step_advice", "claim"]


def test_summary_says_the_source_load_is_one_step_early(runs):
    s = _claims(runs, "default").loc["summary", "claim"]
    assert "one step early" in s and "late" not in s


def test_source_numbers_quote_the_scorecard(runs):
    sc = pd.read_csv(runs["default"] / "source_comparison.csv")
    counted = sc[~sc.kind.isin(["input", "circular", "structural"])]
    assert len(counted) == 130 and (counted.status == "reproduced").sum() == 109
    assert (counted.status == "source_error").sum() == 21 and (sc.kind == "structural").sum() == 16
    t = _claims(runs, "default").loc["source_numbers", "claim"]
    assert "Of the 130 printed components the scorecard counts, 109 are reproduced and 21" in t
    assert "Of the 146" not in t and "125 are reproduced" not in t
    assert "16 structural zeros" in t and "`aM_offdiag`, `cM_offdiag`, `x_start` and `acc0` " \
        "of examples 1 and 2: 16 components" in t


def test_page_without_a_resonance_peak_renders(runs, tmp_path):
    from pathlib import Path

    from vibreport.report import build_report

    root = Path(__file__).resolve().parents[1]
    build_report(studies=[P], results_dir=runs["stiff_x2"].parent, out_dir=tmp_path / "rep",
                 template_dir=root / "templates", config={})
    md = (tmp_path / "rep" / "report.md").read_text(encoding="utf-8")
    # (the page writes maths as $`x_1`$)
    assert "has no $`x_1`$ resonance peak, so there is no band below a resonance" in md
    assert "moves by" not in md
    assert "frequencies nowhere" not in md
