# Inputs of the study tuned_mass_dampers: default, unit, origin (source | inferred | assumed), note.
# Defaults equal config/config.yaml (tests/test_config_sync.py).

- key: constants.g_n
  default: 9.81
  unit: m/s^2
  origin: assumed
  note: standard gravity for the milli-g conversion
- key: constants.peak_factor
  default: 3.6
  unit: '-'
  origin: source
  note: 'Section 3: peak factor 3.6 of a 30 min Gaussian record'
- key: constants.zeta2_normalisation
  default: primary
  unit: '-'
  origin: inferred
  note: 'zeta2 = c/(2 m Omega_O): OCR "c/2m O"; only this reading reproduces C = 279 000 and F_r = 5 560'
- key: constants.zeta_e_with_zeta1
  default: false
  unit: '-'
  origin: source
  note: 'Section 2: zeta_e computed with zeta1 = 0 ("an adequate approximation")'
- key: linear_charts.fig2.mu
  default: 0.02
  unit: '-'
  origin: source
  note: 'Fig. 2 caption: mu = 0.02'
- key: linear_charts.fig2.zeta1
  default: 0.0
  unit: '-'
  origin: source
  note: 'Section 2: zeta_e evaluated with zeta1 = 0'
- key: linear_charts.fig2.f_min
  default: 0.0
  unit: '-'
  origin: source
  note: Fig. 2 caption "0 f 1.6"
- key: linear_charts.fig2.f_max
  default: 1.6
  unit: '-'
  origin: source
  note: Fig. 2 caption "0 f 1.6"
- key: linear_charts.fig2.n_f
  default: 801
  unit: '-'
  origin: assumed
  note: plot resolution
- key: linear_charts.fig2.zeta2_values
  default: [0.01, 0.03, 0.05, 0.0707, 0.1, 0.2, 0.5]
  unit: '-'
  origin: assumed
  note: curve labels of Fig. 2 are illegible in the OCR
- key: linear_charts.fig3.mu_values
  default: [0.01, 0.02, 0.04, 0.08]
  unit: '-'
  origin: inferred
  note: 'Fig. 3 caption: 0.01, 0.02, 0.04 and a lost last value; 0.08 assumed (doubling)'
- key: linear_charts.fig3.zeta2_min
  default: 0.001
  unit: '-'
  origin: assumed
  note: axis range
- key: linear_charts.fig3.zeta2_max
  default: 1.0
  unit: '-'
  origin: assumed
  note: axis range
- key: linear_charts.fig3.n_zeta2
  default: 400
  unit: '-'
  origin: assumed
  note: plot resolution
- key: linear_charts.fig3.zeta2_axis
  default: log
  unit: '-'
  origin: assumed
  note: log axis
- key: linear_charts.optimum_mu_values
  default: [0.005, 0.01, 0.02, 0.04, 0.05, 0.08, 0.1]
  unit: '-'
  origin: assumed
  note: mass ratios of the table of optimum designs (linear_optimum)
- key: example_v2_250t.m_kg
  default: 250000.0
  unit: kg
  origin: source
  note: 'Section 3: mass 250,000 kg'
- key: example_v2_250t.mu
  default: 0.01
  unit: '-'
  origin: inferred
  note: lost in the OCR; f = 1/(1+mu) = 0.99 and zeta2 = sqrt(mu)/2 = 0.05 imply 0.01
- key: example_v2_250t.zeta1
  default: 0.01
  unit: '-'
  origin: source
  note: 'Section 3: 0.01'
- key: example_v2_250t.fO_Hz
  default: 0.16
  unit: Hz
  origin: source
  note: 'Section 3: 0.16 Hz'
- key: example_v2_250t.aref_design_mg
  default: 13.0
  unit: milli-g
  origin: source
  note: 'Section 3: optimum performance at 13 milli-g'
- key: example_v2_250t.aref_10yr_mg
  default: 13.0
  unit: milli-g
  origin: source
  note: 'Section 3: 13 milli-g ~ 10-year return period'
- key: example_v2_250t.aref_1000yr_mg
  default: 45.0
  unit: milli-g
  origin: source
  note: 'Section 3: 45 milli-g ~ 1000-year return period'
- key: example_v2_250t.f
  default: 0.99
  unit: '-'
  origin: source
  note: 'Section 3: f = 1/(1+mu) = 0.99'
- key: example_v2_250t.zeta2_design
  default: 0.05
  unit: '-'
  origin: inferred
  note: 'Section 3: zeta2 = sqrt(mu)/2 (value lost) = 0.05'
- key: example_v2_250t.aref_levels_mg
  default: [2, 5, 10, 13, 20, 30, 45, 60]
  unit: milli-g
  origin: assumed
  note: Fig. 4 x range 0-60 milli-g
- key: building_utube.fO_Hz
  default: 0.2
  unit: Hz
  origin: source
  note: 'Section 4: 0.20 Hz'
- key: building_utube.zeta1
  default: 0.01
  unit: '-'
  origin: source
  note: 'Section 4: 1 % of critical'
- key: building_utube.height_m
  default: 200.0
  unit: m
  origin: source
  note: 'Section 4: 200 m'
- key: building_utube.plan_m
  default: [30.0, 30.0]
  unit: m
  origin: source
  note: 'Section 4: 30 m x 30 m'
- key: building_utube.bulk_density_kg_m3
  default: 240.0
  unit: kg/m^3
  origin: source
  note: 'Section 4: 240 kg/m^3'
- key: building_utube.mode_exponent
  default: auto
  unit: '-'
  origin: inferred
  note: "exponent lost in the OCR; auto: the beta with M_total/(2 beta + 1) = m/mu (1.228 for the defaults); a number that gives another mass is refused"
- key: building_utube.mu
  default: 0.02
  unit: '-'
  origin: source
  note: 'Section 4: mu = 2 %'
- key: building_utube.m_kg
  default: 250000.0
  unit: kg
  origin: source
  note: 'Section 4: rho_w LBD = 250,000 kg'
- key: building_utube.aref_10yr_mg
  default: 20.0
  unit: milli-g
  origin: source
  note: 'Section 4: 20 milli-g (10 years)'
- key: building_utube.a_max_mg
  default: 12.0
  unit: milli-g
  origin: source
  note: 'Section 4: maximum of 12 milli-g'
- key: building_utube.a_design_target_mg
  default: 10.0
  unit: milli-g
  origin: source
  note: 'Section 4: target 10 milli-g'
- key: building_utube.aref_1000yr_mg
  default: 70.0
  unit: milli-g
  origin: source
  note: 'Section 4: 70 milli-g (1000 years)'
- key: building_utube.f
  default: 0.98
  unit: '-'
  origin: source
  note: 'Section 4: 1/(1+mu) = 0.98 (rounded as printed)'
- key: building_utube.utube.rho_w
  default: 1000.0
  unit: kg/m^3
  origin: assumed
  note: water
- key: building_utube.utube.gamma_w
  default: 9810.0
  unit: N/m^3
  origin: assumed
  note: water, rho_w g
- key: building_utube.utube.D_m
  default: 1.0
  unit: m
  origin: source
  note: 'Section 4: D = 1.0 m'
- key: building_utube.utube.W_m
  default: 3.0
  unit: m
  origin: source
  note: 'Section 4: W = 3.0 m (reservoir length; A_R = B W, inferred from the rise 0.205 m)'
- key: building_utube.utube.L_m
  default: 25.0
  unit: m
  origin: source
  note: 'Section 4: L = 25.0 m'
- key: building_utube.utube.B_m
  default: 10.0
  unit: m
  origin: source
  note: 'Section 4: B = 10.0 m'
- key: building_utube.utube.H_m
  default: 0.9
  unit: m
  origin: source
  note: 'Section 4: H = 0.90 m'
- key: building_utube.utube.sealed_reservoirs
  default: 1
  unit: '-'
  origin: source
  note: 'Section 4: one reservoir sealed, one vented'
- key: building_utube.utube.L_over_Le
  default: 0.95
  unit: '-'
  origin: inferred
  note: lost in the OCR; 0.95 reproduces C_L = 62 and the rise 0.205 m
- key: building_utube.utube.K_a_Pa
  default: 121590.0
  unit: Pa
  origin: inferred
  note: not printed; 121.6 kPa (1.2 p_atm) reproduces the 87 % air share and p_max = 27.5 kPa (adiabatic 1.4 p_atm = 141.9 kPa is the physical value)
- key: building_utube.utube.free_space_m
  default: 1.0
  unit: m
  origin: source
  note: 'Section 4: free space of about 1.0 m'
- key: building_utube.utube.hole_d_m
  default: 0.048
  unit: m
  origin: source
  note: 'Section 4: 48 mm holes'
- key: building_utube.utube.hole_pitch_m
  default: 0.1
  unit: m
  origin: source
  note: 'Section 4: at 100 mm centres (square pitch assumed)'
- key: building_utube.utube.contraction_coeff
  default: 0.62
  unit: '-'
  origin: assumed
  note: sharp-edged hole, textbook 0.62
- key: building_utube.aref_levels_mg
  default: [2, 5, 10, 20, 30, 45, 70, 100]
  unit: milli-g
  origin: assumed
  note: Fig. 6 range assumed 0-100 milli-g
- key: building_utube.linearized_points_mg
  default: [20, 70]
  unit: milli-g
  origin: source
  note: 'Section 4: linearised points at 20 and 70 milli-g'
- key: simulation.record_s
  default: 1800.0
  unit: s
  origin: source
  note: 'Section 3: 30-minute records'
- key: simulation.warmup_s
  default: 600.0
  unit: s
  origin: assumed
  note: discarded start-up transient
- key: simulation.dt_per_period
  default: 64
  unit: '-'
  origin: assumed
  note: dt = T_O/64; halving changes the results < 0.5 % (checks.csv)
- key: simulation.n_samples
  default: 100
  unit: '-'
  origin: assumed
  note: samples per point; the source does not state its sample count
- key: simulation.batch_size
  default: 20
  unit: '-'
  origin: assumed
  note: batch spread of 20-sample means
- key: simulation.seed
  default: 2001
  unit: '-'
  origin: assumed
  note: seed of the force generator
- key: simulation.force_band_over_OmegaO
  default: [0.0, 4.0]
  unit: '-'
  origin: assumed
  note: flat one-sided force PSD on (0, 4 Omega_O]; the source only says the spectrum is flat near Omega_O
- key: simulation.calibration
  default: sample_max
  unit: '-'
  origin: assumed
  note: how the source's simulation calibrates a_ref is not stated (ambiguity 6)
- key: simulation.run_both_calibrations
  default: true
  unit: '-'
  origin: assumed
  note: both bases for the claims table
- key: simulation.max_sample_steps
  default: 2000000000.0
  unit: '-'
  origin: assumed
  note: cost budget of the Monte Carlo
- key: simulation.dt_halving_check_samples
  default: 20
  unit: '-'
  origin: assumed
  note: samples of the time-step halving check
- key: simulation.n_shards
  default: 1
  unit: '-'
  origin: assumed
  note: "shard jobs per Monte Carlo task (case x damper or scan), each a batch of samples; computational only: every table and figure is bit-identical for any value"
- key: simulation.cases
  default:
    fig4:
      system: example_v2_250t
      dampers:
      - {type: linear, f: 0.99, zeta2: 0.05}
      - {type: V2, f: 0.99, C: 110000.0}
    fig6:
      system: building_utube
      dampers:
      - {type: linear, f: 0.98, zeta2: 0.0707}
      - {type: V2, f: 0.98, C: 279000.0}
      - {type: friction, f: 0.98, Fr: 5560.0}
  unit: '-'
  origin: source
  note: 'Figs 4 and 6: the dampers of Sections 3 and 4 (C = 110 000, 279 000 N/(m/s)^2; F_r = 5 560 N; linear zeta2 = sqrt(mu)/2)'
- key: simulation.optimisation_scans
  default:
    fig4_C:
      aref_mg: 13.0
      values: [60000, 80000, 110000, 130000, 150000, 200000]
    fig6_C:
      aref_mg: 20.0
      values: [150000, 200000, 279000, 350000, 450000]
    fig6_Fr:
      aref_mg: 20.0
      values: [4000, 5000, 5560, 6500, 7500, 9000]
  unit: '-'
  origin: assumed
  note: scan ranges around the source optima
- key: budget.max_points
  default: 1000000.0
  unit: points
  origin: assumed
  budget: true
  note: "cost budget, not a model input: estimated chart points of Figs 2 and 3 plus 2000 per optimum (the Monte Carlo has simulation.max_sample_steps); a larger estimate is refused at validation"
