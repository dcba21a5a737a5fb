# Physically valid input ranges of vehicle_models for the Hypothesis harness
# (tests/test_property_inputs.py). scale: log-uniform factor on the default; range/log_range:
# absolute values; choices: one of the listed values.
- key: m1_sdof.cases.plausible_quarter.m
  scale: [0.3, 3.0]
  note: quarter-car body mass
- key: m1_sdof.cases.plausible_quarter.k
  scale: [0.3, 3.0]
- key: m1_sdof.cases.plausible_quarter.c
  scale: [0.1, 10.0]
- key: m2a_pitch_bounce.m
  scale: [0.5, 2.0]
  note: whole sprung body
- key: m2a_pitch_bounce.J
  scale: [0.5, 2.0]
- key: m2a_pitch_bounce.k_f
  scale: [0.3, 3.0]
- key: m2a_pitch_bounce.k_r
  scale: [0.3, 3.0]
- key: m2a_pitch_bounce.c_f_road
  scale: [0.1, 10.0]
- key: m2a_pitch_bounce.c_r_road
  scale: [0.1, 10.0]
- key: m2b_quarter_car.m1
  scale: [0.5, 2.0]
  note: unsprung mass
- key: m2b_quarter_car.m2
  scale: [0.3, 3.0]
  note: sprung mass (a heavier or lighter vehicle)
- key: m2b_quarter_car.k1
  scale: [0.5, 2.0]
- key: m2b_quarter_car.k2
  scale: [0.3, 3.0]
- key: m2b_quarter_car.c1
  range: [0.0, 300.0]
  note: tyre damping, N s/m (default 0)
- key: m2b_quarter_car.c2
  scale: [0.1, 10.0]
- key: m3_seat.m2
  scale: [0.3, 3.0]
- key: m3_seat.m3
  scale: [0.5, 2.0]
- key: m3_seat.k3
  scale: [0.3, 3.0]
- key: m3_seat.c2
  scale: [0.1, 10.0]
- key: m3_seat.c3
  scale: [0.1, 10.0]
- key: m3_seat.k2_cases
  scale: [0.3, 3.0]
- key: m4_rig.m
  scale: [0.3, 3.0]
- key: m4_rig.k
  scale: [0.3, 3.0]
- key: m4_rig.c
  scale: [0.1, 10.0]
- key: m4_rig.kp
  scale: [0.3, 3.0]
  note: PID gains
- key: m4_rig.ki
  scale: [0.3, 3.0]
- key: m4_rig.kd
  scale: [0.3, 3.0]
- key: m4_rig.plant_form
  choices: [source_mass_normalised, physical]
- key: m4_rig.t_end_long
  range: [3.0, 10.0]
  note: record length of the step metrics, s
- key: road.random.classes
  choices: [[A], [B, C], [C, D], [A, B, C, D], [D, E]]
- key: road.random.speeds_km_h
  scale: [0.3, 2.0]
- key: road.random.realisation.speed_km_h
  range: [20.0, 100.0]
- key: road.random.realisation.road_class
  choices: [A, B, C, D]
- key: road.random.realisation.duration
  range: [60.0, 200.0]
  note: record length of the random-road cross-check, s
- key: road.bump.speeds_km_h
  scale: [0.5, 2.0]
- key: road.bump.height
  scale: [0.3, 2.0]
- key: road.bump.t_end
  range: [2.0, 5.0]
  note: record length after the bump, s
- key: road.sine.time_history_t_end
  range: [5.0, 20.0]
- key: payload.road_class
  choices: [A, B, C, D]
- key: payload.speed_km_h
  range: [20.0, 100.0]
- key: m5_roller.d
  scale: [0.5, 2.0]
