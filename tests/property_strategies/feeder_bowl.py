"""Hypothesis strategy for feeder_bowl: other plate inventories and the plate sets that fit them.

``adjust(draw, cfg)`` draws the stock of thick and thin plates (1-12 thick, 0-3 thin) and sets
the coupled inputs: the search ranges cover the stock, the "original" set is the full stock,
"one_removed" one thick plate fewer and "redesign" three fewer (at least one plate each).
"""

from __future__ import annotations

from hypothesis import strategies as st

#: failures found by the local loop, kept as explicit examples (section overrides).
#: 1: a one-thick-plate stock where the original set and the first trial lie on opposite
#: sides of resonance: the two-amplitude calibration gave a negative inertia and a traceback;
#: fixed by taking the second set on the same side (or none) and dropping invalid calibrations.
EXAMPLES: list[dict] = [{'bowl': {'mass_kg': 44.053642176452016, 'radius_m': 0.3741564718538054, 'diameter_m': 0.4572, 'inertia_model': 'thin_ring'}, 'plates': {'material': 'hot_rolled_mild_steel', 'youngs_modulus_Pa': 192357689970.82413, 'length_m': 0.13743, 'width_m': 0.14274835048329929, 'boundary_condition': 'fixed_guided', 'types': {'thick': {'thickness_m': 0.01021503669082999, 'inventory': 1}, 'thin': {'thickness_m': 0.004137895954992311, 'inventory': 0}}}, 'excitation': {'frequency_Hz': 60.0, 'amplitude': 20000.0, 'amplitude_kind': 'force', 'forcing_waveform': 'cos', 'plotted_waveform': 'sin'}, 'constraint': {'theta_max_rad': 0.12005086919657795, 'applies_to': 'steady_state_amplitude', 'x_max_m_code': 0.001}, 'configurations': {'original': {'n_thick': 1, 'n_thin': 0}, 'one_removed': {'n_thick': 1, 'n_thin': 0}, 'redesign': {'n_thick': 1, 'n_thin': 0}}, 'search': {'n_thick': [0, 1], 'n_thin': [0, 0], 'objective': 'max_theta_within_limit', 'report_above_resonance': True, 'resonance_band_fraction': 0.2}, 'air_damping': {'viscosity_Pa_s': 6.686062894260639e-06, 'd_m': 0.1524, 'h_m': 0.1524, 'l1_m': 0.2032, 'formula': 'source_code'}}]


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
