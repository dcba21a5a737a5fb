"""Hypothesis strategy for feeder_bowl: other plate inventories and the plate sets that fit them.

``adjust(draw, cfg)`` draws the stock of thick and thin plates (1-12 thick, 0-3 thin) and sets
the coupled inputs: the search ranges cover the stock, the "original" set is the full stock,
"one_removed" one thick plate fewer and "redesign" three fewer (at least one plate each).
"""

from __future__ import annotations

from hypothesis import strategies as st

EXAMPLES: list[dict] = []


def adjust(draw, cfg: dict) -> dict:
    n1 = draw(st.integers(1, 12), label="thick_inventory")
    n2 = draw(st.integers(0, 3), label="thin_inventory")
    types = cfg["plates"]["types"]
    types["thick"]["inventory"], types["thin"]["inventory"] = n1, n2
    cfg["search"]["n_thick"], cfg["search"]["n_thin"] = [0, n1], [0, n2]

    def fit(k1):
        k1 = max(k1, 0)
        return {"n_thick": k1, "n_thin": n2} if k1 + n2 > 0 else {"n_thick": 1, "n_thin": n2}

    cfg["configurations"] = {"original": fit(n1), "one_removed": fit(n1 - 1),
                             "redesign": fit(n1 - 3)}
    # the thin plate stays thinner than the thick one
    t1 = types["thick"]["thickness_m"]
    if types["thin"]["thickness_m"] >= t1:
        types["thin"]["thickness_m"] = 0.67 * t1
    return cfg
