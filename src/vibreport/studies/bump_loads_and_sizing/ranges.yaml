# Hypothesis ranges of bump_loads_and_sizing (tests/test_property_inputs.py): other bump heights
# and speeds, masses, tyre, spring and damper laws, requirements and layouts.
- key: sudden_bump.speed_m_s
  range: [5.0, 16.0]
  note: "m/s; the contact time 6 ms stays below the climb time x0/v for edges >= 50 mm"
- key: sudden_bump.edge_height_m
  range: [0.05, 0.15]
- key: gradual_bump.height_m
  range: [0.05, 0.15]
- key: gradual_bump.width_m
  range: [2.5, 5.0]
- key: vehicle.mass_vehicle_kg
  scale: [0.7, 1.5]
- key: vehicle.mass_rider_kg
  scale: [0.6, 1.3]
- key: vehicle.mass_pillion_kg
  range: [0.0, 120.0]
  note: "kg; 0 = no pillion"
- key: quarter_car.unsprung_mass_kg
  scale: [0.6, 1.8]
- key: quarter_car.tyre_stiffness_N_m
  scale: [0.6, 2.0]
- key: quarter_car.speeds_m_s
  scale: [0.6, 1.3]
- key: spring.k3_N_per_m3
  scale: [0.1, 10.0]
- key: damper.exponent_n
  range: [0.5, 1.5]
  note: "documented range of a power-law damper; n < 1 uses the regularised law near rest"
- key: damper.V_max_m_s
  scale: [0.5, 2.0]
- key: rod.adopted_diameter_m
  range: [0.008, 0.016]
- key: requirements.ride_frequency_Hz
  choices: [[1.0, 1.5], [0.9, 1.3], [1.2, 1.8], [1.5, 2.2]]
- key: requirements.static_sag_fraction
  range: [0.2, 0.4]
- key: requirements.damping_ratio
  range: [0.15, 0.6]
- key: requirements.shock_layout
  choices: [mono, twin]
- key: requirements.bump_stop_length_m
  range: [0.01, 0.03]
- key: requirements.bump_stop_force_factor
  log_range: [3.0, 30.0]
- key: requirements.top_out_rate_factor
  log_range: [20.0, 300.0]
