# Ranges of the Hypothesis harness (tests/test_property_inputs.py); the plate inventory and the
# plate sets that must fit it are drawn by tests/property_strategies/feeder_bowl.py (adjust).
- key: bowl.mass_kg
  scale: [0.3, 3.0]
- key: bowl.radius_m
  scale: [0.5, 2.0]
- key: bowl.inertia_model
  choices: [solid_disc, thin_ring]
- key: plates.youngs_modulus_Pa
  scale: [0.5, 1.5]
  note: "steels to aluminium-like and composite springs"
- key: plates.length_m
  scale: [0.5, 2.0]
- key: plates.width_m
  scale: [0.5, 2.0]
- key: plates.types.thick.thickness_m
  scale: [0.5, 1.5]
- key: plates.types.thin.thickness_m
  scale: [0.5, 1.5]
- key: plates.boundary_condition
  choices: [cantilever, fixed_guided]
- key: excitation.frequency_Hz
  scale: [0.3, 3.0]
- key: excitation.amplitude
  scale: [0.1, 10.0]
- key: excitation.amplitude_kind
  choices: [moment, force]
- key: constraint.theta_max_rad
  scale: [0.1, 3.0]
- key: air_damping.viscosity_Pa_s
  scale: [0.3, 3.0]
- key: assumed_not_from_source.yield_strength_Pa
  scale: [0.5, 4.0]
- key: assumed_not_from_source.design_margin
  range: [0.0, 0.3]
