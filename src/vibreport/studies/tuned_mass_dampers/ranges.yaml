# Hypothesis ranges of tuned_mass_dampers (tests/test_property_inputs.py): physically valid
# inputs, run in quick mode (n_samples within the quick budget). Coupled limits:
# - building_utube: m/mu must stay below the building mass 43.2e6 kg (m <= 2 x 250 t with
#   mu >= 0.012 keeps it; parse refuses a larger generalised mass);
# - the friction scans must slip at their level: the lock-up level scales as F_r/(m f), so the
#   building TMD mass stays >= 0.7 x (the 9 000 N scan value then locks at 15 mg < 20 mg).
- key: constants.peak_factor
  range: [3.2, 4.0]
- key: constants.zeta2_normalisation
  choices: [primary, own]
- key: constants.zeta_e_with_zeta1
  choices: [false, true]
- key: linear_charts.fig2.mu
  log_range: [0.005, 0.1]
- key: example_v2_250t.m_kg
  scale: [0.5, 2.0]
- key: example_v2_250t.mu
  log_range: [0.005, 0.05]
- key: example_v2_250t.zeta1
  scale: [0.2, 5.0]
  note: "primary damping 0.2 % to 5 %"
- key: example_v2_250t.fO_Hz
  scale: [0.5, 2.0]
- key: example_v2_250t.f
  range: [0.95, 1.02]
- key: example_v2_250t.zeta2_design
  range: [0.03, 0.10]
- key: example_v2_250t.aref_design_mg
  range: [5.0, 30.0]
- key: example_v2_250t.aref_10yr_mg
  range: [5.0, 30.0]
- key: example_v2_250t.aref_1000yr_mg
  range: [30.0, 80.0]
- key: building_utube.fO_Hz
  scale: [0.5, 2.0]
- key: building_utube.zeta1
  scale: [0.2, 5.0]
- key: building_utube.mu
  log_range: [0.012, 0.05]
- key: building_utube.m_kg
  scale: [0.7, 2.0]
- key: building_utube.aref_10yr_mg
  range: [10.0, 40.0]
  note: "a level between the listed ones is simulated too"
- key: building_utube.aref_1000yr_mg
  range: [40.0, 120.0]
- key: building_utube.a_max_mg
  range: [8.0, 20.0]
- key: building_utube.f
  range: [0.95, 1.0]
- key: building_utube.utube.H_m
  range: [0.5, 1.5]
- key: simulation.cases.fig4.dampers[1].C
  scale: [0.3, 3.0]
- key: simulation.cases.fig6.dampers[1].C
  scale: [0.3, 3.0]
- key: simulation.cases.fig6.dampers[2].Fr
  scale: [0.5, 2.0]
- key: simulation.cases.fig4.dampers[0].zeta2
  range: [0.03, 0.10]
- key: simulation.n_samples
  integers: [6, 12]
  note: "the quick budget (quick: 10)"
- key: simulation.seed
  integers: [0, 100000]
- key: simulation.record_s
  range: [900.0, 1800.0]
