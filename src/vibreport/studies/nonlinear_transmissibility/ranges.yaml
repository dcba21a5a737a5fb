# Ranges of the property-based tests (tests/test_property_inputs.py): each key is drawn
# within its range and the study is run in quick mode (no exception, no failed check, no
# NaN or infinity in a table, every claim rendered).
- key: system.mass
  scale: [0.3, 3.0]
  note: "sprung mass, 62 ... 618 kg"
- key: system.spring.ref_force
  scale: [0.3, 3.0]
  note: "spring stiffness coefficient k_m (the force at X_ref for every m)"
- key: system.damper.ref_force
  scale: [0.1, 10.0]
  note: "source damper coefficient c_n"
- key: forced_response.illustrative_damper_ref_force
  scale: [0.3, 10.0]
  note: "illustrative damper coefficient (zeta 0.03 ... 1 for m = n = 1)"
- key: system.spring.design_power
  range: [0.25, 5.0]
  note: "design spring power m over its documented range"
- key: system.damper.design_power
  range: [0.1, 2.0]
  note: "design damper power n over its documented range"
- key: forced_response.cases[*].m
  range: [0.25, 5.0]
  note: "spring power of every forced-response case"
- key: forced_response.cases[*].n
  range: [0.1, 2.0]
  note: "damper power of every forced-response case"
- key: forced_response.cases[*].P
  scale: [0.3, 3.0]
  note: "force amplitudes (every list scaled by one factor)"
- key: forced_response.omega.auto
  scale: [0.7, 1.4]
  note: "frequency window, multiples of w_n0"
- key: multi_harmonic.cases[*].P
  scale: [0.5, 2.0]
  note: "force of the continued paths"
- key: multi_harmonic.td_check_omega
  scale: [0.7, 1.5]
  note: "time-domain check frequencies on the continued paths"
- key: time_domain.sweep.P
  scale: [0.5, 2.0]
  note: "force of the time-domain sweep"
