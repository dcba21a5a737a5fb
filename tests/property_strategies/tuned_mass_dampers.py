"""tuned_mass_dampers: coupled inputs of the Hypothesis harness and the examples kept.

``adjust`` keeps the Section 4 generalised mass m/mu below the building mass (parse
refuses a larger one: no mode shape gives it); the ranges in ``ranges.yaml`` already
respect it, this guards a widened range.
"""

from __future__ import annotations

#: configs that once failed (issue 19, the local random-input loop), kept as examples
EXAMPLES = [
    {"building_utube.mu": 0.025},                      # mode_exponent_mass failed
    {"building_utube.aref_10yr_mg": 24.0},             # KeyError ('fig6', 'friction', 24.0)
    {"example_v2_250t.aref_design_mg": 15.0},          # KeyError ('fig4', 'v2', 15.0)
    {"constants.zeta2_normalisation": "own"},          # NaN at f = 0 in fig2_chart.csv
]


def adjust(draw, cfg: dict) -> dict:
    b = cfg["building_utube"]
    total = b["height_m"] * b["plan_m"][0] * b["plan_m"][1] * b["bulk_density_kg_m3"]
    b["mu"] = max(b["mu"], 1.05 * b["m_kg"] / total)
    return cfg
