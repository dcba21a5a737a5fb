"""vehicle_models for the Hypothesis harness: coupled inputs and the failures found.

No drawn key couples with another (l_f < wheelbase and the time steps are not drawn), so
``adjust`` returns the section unchanged. ``EXAMPLES`` are the random draws that failed a
check before the fixes (kept as regression examples; each now builds with every check
passing).
"""

from __future__ import annotations


def adjust(draw, cfg: dict) -> dict:
    return cfg


EXAMPLES = [
    # draw 1: failed checks: C-M1-1.plausible_quarter.re; C-M1-1.plausible_quarter.w
    {'m1_sdof': {'cases': {'plausible_quarter': {'c': 19735.080532}}},
     'm2a_pitch_bounce': {'c_r_road': 18872.412096,
                          'k_f': 61679.797036,
                          'k_r': 112247.919184,
                          'm': 1798.323908},
     'm2b_quarter_car': {'c1': 145.557292,
                         'k1': 126593.392851,
                         'm1': 56.254101,
                         'm2': 379.493416},
     'm3_seat': {'c2': 60.771788},
     'm4_rig': {'kd': 17.315731, 'ki': 303.970734, 'm': 138.676763},
     'payload': {'road_class': 'B'},
     'road': {'bump': {'speeds_km_h': [15.57523, 46.725689, 77.876148]},
              'random': {'speeds_km_h': [44.282103, 73.803505, 118.085608]},
              'sine': {'time_history_t_end': 17.035462}}},
    # draw 5: failed checks: C-M2b-7.acc | inf in m4_zn_rules.csv | inf in m4_ultima
    {'m2a_pitch_bounce': {'J': 3699.51395,
                          'c_r_road': 3705.656068,
                          'k_f': 19467.355467,
                          'm': 1077.629616},
     'm2b_quarter_car': {'c2': 3229.477347, 'k2': 32674.75334},
     'm3_seat': {'c2': 1791.8204,
                 'k2_cases': [8719.501922, 17591.977561, 4359.750961],
                 'm2': 1060.776955,
                 'm3': 115.377345},
     'm4_rig': {'c': 4506.333685,
                'k': 2634.734027,
                'kd': 94.412772,
                'kp': 147.988471,
                'm': 105.166617,
                'plant_form': 'source_mass_normalised'},
     'm5_roller': {'d': 0.136016},
     'road': {'bump': {'height': 0.088641, 'speeds_km_h': [18.687142, 56.061427, 93.435711]},
              'random': {'realisation': {'duration': 178.289752, 'speed_km_h': 21.162902}},
              'sine': {'time_history_t_end': 16.121325}}},
    # draw 7: failed checks: C-M4-6.inflection
    {'m2a_pitch_bounce': {'c_f_road': 2018.528371,
                          'c_r_road': 1616.996871,
                          'k_f': 115286.290845,
                          'm': 1516.06601},
     'm2b_quarter_car': {'m1': 60.379509},
     'm3_seat': {'c3': 3414.330446, 'k3': 4885.317483, 'm2': 202.388083},
     'm4_rig': {'c': 266.806849,
                'k': 2917.419398,
                'kd': 101.423592,
                'ki': 210.755453,
                'plant_form': 'physical'},
     'm5_roller': {'d': 0.388387},
     'payload': {'road_class': 'B', 'speed_km_h': 85.307048},
     'road': {'bump': {'t_end': 3.794552},
              'random': {'realisation': {'duration': 135.760135}},
              'sine': {'time_history_t_end': 10.814477}}},
    # draw 9: failed checks: C-M2b-3.zeta1; C-M4-3.local_max
    {'m1_sdof': {'cases': {'plausible_quarter': {'k': 35127.905536}}},
     'm2a_pitch_bounce': {'c_f_road': 3745.122301, 'c_r_road': 674.960564},
     'm2b_quarter_car': {'c1': 222.224545,
                         'c2': 9185.902666,
                         'k2': 53274.944219,
                         'm1': 94.886667},
     'm4_rig': {'k': 3869.149309,
                'kd': 137.68063,
                'ki': 103.871405,
                'kp': 651.699188,
                'plant_form': 'physical',
                't_end_long': 7.363951},
     'm5_roller': {'d': 0.101022},
     'payload': {'speed_km_h': 77.856682},
     'road': {'bump': {'height': 0.020685},
              'random': {'realisation': {'duration': 143.433404, 'road_class': 'A'},
                         'speeds_km_h': [52.66198, 87.769967, 140.431948]}}},
    # draw 10: failed checks: C-M2b-3.zeta1
    {'m1_sdof': {'cases': {'plausible_quarter': {'c': 2651.85175, 'k': 59013.176421}}},
     'm2a_pitch_bounce': {'c_f_road': 7087.467823, 'k_f': 157570.622859, 'm': 2599.209568},
     'm2b_quarter_car': {'c1': 255.971925,
                         'c2': 21757.086836,
                         'k1': 247381.197536,
                         'k2': 84667.757096},
     'm3_seat': {'c2': 660.230442, 'c3': 157.950514, 'm3': 66.566303},
     'm4_rig': {'c': 346.126268,
                'k': 2327.549065,
                'kp': 468.02425,
                'plant_form': 'source_mass_normalised',
                't_end_long': 6.065051},
     'payload': {'speed_km_h': 41.681953},
     'road': {'random': {'realisation': {'speed_km_h': 38.647238},
                         'speeds_km_h': [29.954116, 49.923527, 79.877644]},
              'sine': {'time_history_t_end': 16.08006}}},
]
