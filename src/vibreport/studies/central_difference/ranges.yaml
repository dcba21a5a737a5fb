# Ranges of the Hypothesis harness (tests/test_property_inputs.py). The matrix system
# (1 to 4 DOF), its load, initial conditions, cases and every time step are coupled to the
# drawn system's stability limit and are drawn by tests/property_strategies/central_difference.py
# (adjust); the keys below are the independent ones.
- key: sdof_car.m
  scale: [0.3, 3.0]
  note: "car mass; the SDOF steps stay below 2/omega_n for the whole range"
- key: sdof_car.k_spring
  scale: [0.3, 3.0]
- key: sdof_car.k_tyre
  scale: [0.3, 3.0]
- key: sdof_car.zeta
  choices: [[0.0, 0.25, 1.0, 2.0], [0.1, 1.0], [0.05, 0.5, 3.0]]
- key: sdof_car.initial_conditions
  choices: [[{x0: 0.05, v0: 0.0}, {x0: 0.0, v0: 0.5}], [{x0: -0.02, v0: 0.3}]]
- key: comparison_methods.newmark_average_acceleration.gamma
  choices: [0.5]
  note: "average acceleration only: the checks assume a second-order, unconditionally stable Newmark"
