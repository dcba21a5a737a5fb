# vibreport workflow configuration: one section per study, named by the study id.
#
# Values are plain numbers in SI units; the unit is in the key name or in the
# comment. Set `enabled: false` to skip a study. Where each default comes from
# (source value, inferred, assumption) is listed in the report's inputs table;
# an input you change is marked "changed by the user" there, and the source
# values that depend on it are reported as not_applicable.
#
# After an edit, `snakemake --cores 2` reruns only the edited study and the report.

central_difference:
  enabled: true
  budget:                                           # a larger cost estimate is refused at validation
    max_points: 2.0e+6                              # time steps x DOF over all runs
  # M x'' + C x' + K x = F(t): any number of DOF n; matrices n x n, vectors length n.
  system:
    M: [[50.0, 0.0], [0.0, 100.0]]                  # kg, symmetric positive definite
    C: [[700.0, -2800.0], [-2800.0, 12300.0]]       # N s/m, symmetric
    K: [[3000.0, -1200.0], [-1200.0, 51000.0]]      # N/m, symmetric positive semidefinite
  load:                                             # F(t) = amplitude * sin(omega * t)
    amplitude: [500.0, 200.0]                       # N, one per DOF
    omega: 12.5                                     # rad/s
  initial_conditions:
    x0: [0.0, 0.0]                                  # m
    v0: [0.0, 0.0]                                  # m/s
  cases:                                            # one response figure per case
    - {id: example_1, dt: 0.04, t_end: 1.0}         # dt, t_end in s
    - {id: example_2, dt: 0.05, t_end: 1.0}
  checks:
    convergence_dt: [0.04, 0.02, 0.01, 0.005, 0.0025, 0.00125]   # s, error on [0, 1] s
    sweep_dt: [0.01, 0.02, 0.04, 0.05, 0.08, 0.0885, 0.09, 0.1]  # s
    stability_dt: [0.08, 0.088, 0.0885, 0.09, 0.095, 0.1, 0.12]  # s, long runs
    stability_t_end: 60.0                           # s; growth just above the limit is slow
    steady_state_window: auto                       # or [start, end] in s; auto: from each run's decay
  comparison_methods:
    newmark_average_acceleration: {gamma: 0.5, beta: 0.25}
  sdof_car:                                         # single-DOF free vibration, car values
    m: 250.0                                        # kg (assumed: the source gives no mass)
    k_spring: 17000.0                               # N/m
    k_tyre: 180000.0                                # N/m
    zeta: [0.0, 0.25, 1.0, 2.0]                     # damping ratios
    initial_conditions:
      - {x0: 0.05, v0: 0.0}                         # m, m/s: displaced and released
      - {x0: 0.0, v0: 0.5}                          # m, m/s: impulse
    dt: [0.02, 0.01, 0.005]                         # s, central-difference steps
    t_end: 2.0                                      # s

tuned_mass_dampers:
  enabled: true
  budget:                            # a larger cost estimate is refused at validation
    max_points: 1.0e+6               # chart points of Figs 2, 3, plus 2000 per optimum
  constants:
    g_n: 9.81                        # m/s^2, milli-g conversion
    peak_factor: 3.6                 # -, Gaussian peak factor for a 30 min record (source)
    zeta2_normalisation: primary     # primary: zeta2 = c/(2 m Omega_O) (source); own: c/(2 m omega_O)
    zeta_e_with_zeta1: false         # false: zeta_e with zeta1 = 0 (source); true: exact closed form
  linear_charts:
    fig2:
      mu: 0.02                       # -, mass ratio
      zeta1: 0.0                     # -, primary damping
      f_min: 0.0                     # -, tuning ratio range
      f_max: 1.6
      n_f: 801
      zeta2_values: [0.01, 0.03, 0.05, 0.0707, 0.10, 0.20, 0.50]   # -, one curve each
    fig3:
      mu_values: [0.01, 0.02, 0.04, 0.08]   # -, one curve each (f = 1/(1+mu))
      zeta2_min: 0.001
      zeta2_max: 1.0
      n_zeta2: 400
      zeta2_axis: log                # log | linear
    optimum_mu_values: [0.005, 0.01, 0.02, 0.04, 0.05, 0.08, 0.10]   # -, rows of linear_optimum.csv
  example_v2_250t:                   # source Section 3, Fig. 4
    m_kg: 250000.0
    mu: 0.01                         # -, TMD mass / generalised primary mass
    zeta1: 0.01                      # -, primary damping
    fO_Hz: 0.16                      # Hz, primary frequency
    aref_design_mg: 13.0             # milli-g, design level (peak acceleration without TMD)
    aref_10yr_mg: 13.0               # milli-g
    aref_1000yr_mg: 45.0             # milli-g
    f: 0.99                          # -, tuning ratio omega_O/Omega_O
    zeta2_design: 0.05               # -, design damping of the TMD
    aref_levels_mg: [2, 5, 10, 13, 20, 30, 45, 60]   # milli-g, Fig. 4 levels
  building_utube:                    # source Section 4, Fig. 6
    fO_Hz: 0.20                      # Hz
    zeta1: 0.01                      # -
    height_m: 200.0
    plan_m: [30.0, 30.0]
    bulk_density_kg_m3: 240.0
    mode_exponent: auto              # -, phi = (z/H)^beta; auto: M_total/(2 beta + 1) = m/mu (1.228)
    mu: 0.02                         # -
    m_kg: 250000.0
    aref_10yr_mg: 20.0               # milli-g
    a_max_mg: 12.0                   # milli-g, allowed peak acceleration
    a_design_target_mg: 10.0         # milli-g
    aref_1000yr_mg: 70.0             # milli-g
    f: 0.98                          # -, 1/(1+mu) rounded as in the source
    utube:
      rho_w: 1000.0                  # kg/m^3
      gamma_w: 9810.0                # N/m^3
      D_m: 1.0
      W_m: 3.0
      L_m: 25.0
      B_m: 10.0
      H_m: 0.90                      # m, air column of the sealed reservoir
      sealed_reservoirs: 1           # 1 or 2
      L_over_Le: 0.95                # -
      K_a_Pa: 121590.0               # Pa, bulk modulus of the air
      free_space_m: 1.0
      hole_d_m: 0.048
      hole_pitch_m: 0.100            # m, square pitch
      contraction_coeff: 0.62        # -
    aref_levels_mg: [2, 5, 10, 20, 30, 45, 70, 100]   # milli-g, Fig. 6 levels
    linearized_points_mg: [20, 70]   # milli-g, linearised markers on Fig. 6
  simulation:
    record_s: 1800.0                 # s, recorded length per sample
    warmup_s: 600.0                  # s, discarded start
    dt_per_period: 64                # time steps per primary period
    n_samples: 100                   # per point (20 = quick check)
    batch_size: 20                   # samples per batch (batch spread shown in the tables)
    seed: 2001
    force_band_over_OmegaO: [0.0, 4.0]   # -, flat one-sided force PSD on this band
    calibration: sample_max          # sample_max | gaussian: basis of Figs 4 and 6
    run_both_calibrations: true      # also run the other basis (claims table)
    max_sample_steps: 2.0e+9         # budget: refuse a run whose estimate exceeds it
    dt_halving_check_samples: 20     # samples of the time-step halving check
    n_shards: 1                      # shard jobs per Monte Carlo task (1: all in the study's job); results identical for any value
    cases:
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
    optimisation_scans:
      fig4_C: {aref_mg: 13.0, values: [60000, 80000, 110000, 130000, 150000, 200000]}
      fig6_C: {aref_mg: 20.0, values: [150000, 200000, 279000, 350000, 450000]}
      fig6_Fr: {aref_mg: 20.0, values: [4000, 5000, 5560, 6500, 7500, 9000]}

feeder_bowl:
  enabled: true
  budget:                          # a larger cost estimate is refused at validation
    max_points: 2.0e+6             # grid points: plate sets, FRF and time grids, start-up steps
  bowl:
    mass_kg: 40.0                  # kg, code m
    radius_m: 0.2286               # m, code radius (9 in); also the radius of the plates
    diameter_m: 0.4572             # m, code D (18 in); used only by the air-damping checks
    inertia_model: solid_disc      # solid_disc: I_O = 0.5 m R^2 (source eq. 6) | thin_ring: m R^2
  plates:
    material: hot_rolled_mild_steel  # text: "hot rolled steel plates" (label only)
    youngs_modulus_Pa: 2.07e+11    # Pa, code E
    length_m: 0.13743              # m, code l (free length)
    width_m: 0.077                 # m, code width
    boundary_condition: cantilever # cantilever: k = 3EI/l^3 (source) | fixed_guided: 12EI/l^3
    types:
      thick: {thickness_m: 0.00965, inventory: 8}   # m, code t1; plates in stock
      thin: {thickness_m: 0.00647, inventory: 1}    # m, code t2; plates in stock
  configurations:                  # plate counts of the source's sets
    original: {n_thick: 8, n_thin: 1}      # inferred: redesign + the three removed thick plates (Fig. 3)
    one_removed: {n_thick: 7, n_thin: 1}   # text: first trial, one thick plate removed
    redesign: {n_thick: 5, n_thin: 1}      # code: kt = 5*k1 + k2 (Fig. 4)
  excitation:
    frequency_Hz: 60.0             # Hz, code w = 60*2*pi
    amplitude: 20000.0             # code F0: N m (moment) or N (force), see amplitude_kind
    amplitude_kind: moment         # moment: M0 = amplitude (as the code) | force: M0 = amplitude * radius
    forcing_waveform: cos          # text: F(t) = F0 cos(w t); used for the start-up transient
    plotted_waveform: sin          # code plots Theta*sin(w t) (Figs. 3/4)
  air_damping:
    viscosity_Pa_s: 1.82e-5        # Pa s, code u
    d_m: 0.1524                    # m, code d, "air around bowl (horizontal)"
    h_m: 0.1524                    # m, code h, "height of bowl"
    l1_m: 0.2032                   # m, code l1, "air around bowl (vertical)"
    formula: source_code           # source_code (as coded) | couette | stokes_layer
  constraint:
    theta_max_rad: 0.09            # rad, text: electromagnet-bowl gap, x = R*theta
    applies_to: steady_state_amplitude  # the limit applies to the steady amplitude (source; start-up is reported)
    x_max_m_code: 0.001            # m, code x "max displacement"; unused by the source, shown as a note
  time_response:                   # Figs. 3/4 grid, as in the code
    t_start_s: 0.0                 # s
    t_step_s: 1.0e-4               # s
    n_points: 501                  # samples
    startup_t_end_s: 0.5           # s, length of the start-up transient plot
  search:
    n_thick: [0, 8]                # [min, max] thick plates (max <= inventory)
    n_thin: [0, 1]                 # [min, max] thin plates (max <= inventory)
    objective: max_theta_within_limit
    report_above_resonance: true   # report sets above resonance, flagged
    resonance_band_fraction: 0.2   # flag sets with f_n within +-20 % of the drive frequency
  frf:
    f_min_Hz: 0.0                  # Hz
    f_max_Hz: auto                 # Hz, or auto: 1.25 x max(drive, alt. drive, stiffest set's f_n)
    n_points: 3001                 # frequencies
  assumed_not_from_source:         # every value here is labelled "assumed" in the outputs
    yield_strength_Pa: 2.5e+8      # Pa, typical hot-rolled mild steel (ASTM A36 minimum yield)
    ultimate_strength_Pa: 4.0e+8   # Pa, lower end for hot-rolled mild steel
    endurance_limit_Pa: 1.56e+8    # Pa, 0.5*Su*k_a, k_a = 57.7*Su[MPa]^-0.718 (hot-rolled); no size/notch factors
    zeta_structural: [0.005, 0.01, 0.02, 0.05]  # structural damping ratios for the damped amplitudes
    zeta_frf: 0.01                 # damping ratio of the second set of frequency-response curves
    zeta_startup: [0.01, 0.02]     # damping ratios of the start-up transient
    air_density_kg_m3: 1.2         # kg/m^3, only for the Stokes-layer damping check
    thickness_tolerance_m: 2.5e-4  # m, plate thickness tolerance of the robustness check
    drive_frequency_alt_Hz: 120.0  # Hz, unrectified-magnet case
    design_margin: 0.1             # required margin (theta_max - Theta)/theta_max of the alternative choice
    robustness_step: 0.01          # relative input change of the tornado chart

vehicle_models:
  enabled: true
  road:
    sine:                          # source Q1 iii: y(t) = 0.01 sin(w_b t)
      amplitude: 0.01              # m, source
      wavelength: 6.0              # m, inferred from 0.2909 = 2 pi 1000/(3600 lambda)
      source_rate_constant: 0.2909  # rad/s per km/h, source (audited, not used as input)
      speed_limit_km_h: 50.0       # km/h, source
      speeds_km_h: [0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50]  # km/h, assumed grid (0 and 50 source)
      time_history_speeds_km_h: [10, 30, 50]  # km/h, assumed
      time_history_t_end: 10.0     # s, assumed
      time_history_dt: 0.001       # s, assumed output step of the time histories
    bump:                          # assumed: the source only says the road "may not be very smooth"
      shape: one_minus_cosine
      height: 0.05                 # m
      length: 1.0                  # m
      speeds_km_h: [10, 30, 50]    # km/h
      t_end: 3.0                   # s, record length after the bump starts
      dt: 0.001                    # s, output step
      tyre_damping_sensitivity: 50.0  # N s/m added to c1: the lift-off margin's sensitivity
    g: 9.81                        # m/s^2
    random:                        # ISO 8608 random road (extension, assumed)
      classes: [A, B, C, D]        # A/B "good road", C/D "not so good" (source Q2 v, Q3 v)
      speeds_km_h: [30, 50, 80]    # km/h
      f_min_Hz: auto               # Hz or auto: lowest natural frequency / mode_margin
      f_max_Hz: auto               # Hz or auto: highest natural frequency x mode_margin
      mode_margin: 4.0             # the auto band reaches this factor beyond the outer modes
      spatial_band_cyc_m: [0.011, 2.83]  # cycle/m, ISO 8608's spatial range (band clipped to v n)
      tyre_contact_length: 0.2     # m, tyre envelopment: road averaged over the contact patch
      convergence_rel_tol: 0.02    # a value is converged if widening either limit by 2 changes it less
      travel_limit_m: 0.08         # m, suspension travel to the bump stop (assumed)
      waviness: 2.0                # ISO 8608 w
      n_psd_points: 800            # frequencies of the PSD figures
      realisation:                 # time-domain cross-check (random-phase sinusoids)
        road_class: C
        speed_km_h: 50.0           # km/h
        duration: 200.0            # s, record length (one period of the realisation)
        fs_Hz: 1000.0              # Hz, sampling rate
        seed: 8608
  m1_sdof:
    cases:
      source: {m: 25000.0, k: 25000.0, c: 16000.0}       # kg, N/m, N s/m; source ("25 tonnes")
      plausible_quarter: {m: 500.0, k: 29200.0, c: 2500.0}  # assumed; k = ride rate of m2b
    free_vibration:
      u0: 0.01                     # m, assumed
      v0: 0.0                      # m/s, assumed
      zetas: [0.0, 0.32, 1.0, 2.0]  # damping ratios, assumed (0.32 = source case)
      t_end: 20.0                  # s
      n_points: 2001
    step: {t_end: 30.0, n_points: 30001}   # s, samples
    bode: {w_min: 0.01, w_max: 100.0, n_points: 2000}  # rad/s, rad/s, samples
    ratio_plots:
      r_max: 3.0
      zetas: [0.0, 0.1, 0.2, 0.32, 0.5, 0.707, 1.0]
      zeta0_clip: 20.0             # mask the undamped curve above this value near r = 1
      n_points: 601
  m2a_pitch_bounce:                # all assumed (the source gives symbols only), WK2-like
    m: 2000.0                      # kg, sprung mass
    J: 4200.0                      # kg m^2, pitch inertia
    wheelbase: 2.915               # m
    l_f: 1.40                      # m, CG to front axle (source symbol b); l_r = wheelbase - l_f
    k_f: 58000.0                   # N/m, front axle ride rate
    k_r: 66000.0                   # N/m, rear axle ride rate
    c_f: 0.0                       # N s/m, the source's model is undamped
    c_r: 0.0                       # N s/m
    c_f_road: 5000.0               # N s/m, assumed axle damping for the road runs (2 x m2b c2)
    c_r_road: 5000.0               # N s/m
    seat_x_behind_cg: 0.8          # m, driver's seat behind the CG (assumed)
    seat_height_above_cg: 0.5      # m, seat surface above the CG (assumed)
  m2b_quarter_car:
    m1: 60.0                       # kg, unsprung, assumed
    m2: 500.0                      # kg, sprung (quarter of 2000 kg), assumed
    k1: 176000.0                   # N/m, tyre, inferred from -3.0976e10 = -(1.76e5)^2
    k2: 35000.0                    # N/m, suspension, assumed
    c1: 0.0                        # N s/m, tyre damping, assumed
    c2: 2500.0                     # N s/m, suspension damping, assumed
    k3: 0.0                        # N/m, k3 of the source's undamped TF; 0 for a quarter car
    source_sweep:                  # source Q2 v: "0.5 to 0.75 in steps of 0.05" (quantity unstated)
      values: [0.5, 0.55, 0.6, 0.65, 0.7, 0.75]
      quantity: input_frequency
      unit: Hz                     # Hz | rad/s (assumed)
    carpet:                        # ride/handling carpet (class and speed of payload), assumed
      k2_factors: [0.5, 0.7, 1.0, 1.4, 2.0]  # x k2
      c2_factors: [0.5, 0.7, 1.0, 1.4, 2.0]  # x c2
  m2c_forced_example:              # source Q2 v
    k: 50000.0                     # N/m ("50k")
    m: 1000.0                      # kg
    omega: 125.6                   # rad/s
    c: 0.0                         # N s/m ("where there is no damping")
    f0: 2500.0                     # N, inferred from f_T = 7.946 N (not printed)
  m3_seat:                         # source Q3 table; missing values assumed
    m1: 49.8                       # kg
    m2: 466.5                      # kg, assumed (the source omits the sprung mass)
    m3: 90.0                       # kg, driver + seat
    k1: 135000.0                   # N/m
    k2_cases: [5700.0, 11500.0, 2850.0]  # N/m: nominal, stiff, soft
    k3: 15000.0                    # N/m, printed "15" without unit; kN/m inferred
    c1: 1400.0                     # N s/m, printed "1.4" without unit; kN s/m inferred
    c2: 290.0                      # N s/m, assumed
    c3: 500.0                      # N s/m, assumed
  m4_rig:                          # source Q4
    m: 110.0                       # kg
    k: 5500.0                      # N/m
    c: 1100.0                      # N s/m
    kp: 350.0                      # (N/kg)/m in the source's mass-normalised loop
    ki: 300.0
    kd: 50.0
    plant_form: source_mass_normalised  # source_mass_normalised | physical
    t_end: 2.0                     # s, source t = 0:0.01:2
    dt: 0.01                       # s, source
    t_end_long: 5.0                # s, assumed: shows the settling beyond 2 s
    metrics_dt: 0.001              # s, assumed grid of the step metrics
    long_n_points: 20001           # samples of the slow loops' records (horizon from the slowest pole)
    reference_step: 1.0            # m, MATLAB step(): unit step
    stroke_for_force_report: 0.01  # m, assumed
    force_report_frequencies_Hz: [0.5, 1, 2, 5, 10]  # Hz, assumed
    derivative_filter_N: 100.0     # rad/s, assumed
    actuator_lag_tau: 0.02         # s, assumed (only for the ultimate-cycle ZN variant)
    actuator_lag_tau_sensitivity: [0.01, 0.05]  # s, assumed
    metrics: {rise: [0.1, 0.9], settle_band: 0.02}
    tracking_band_Hz: [0.5, 5.0]   # Hz, assumed test band of the rig (tracking |T|, phase)
    tracking_tolerance: 0.05       # assumed: largest | |T| - 1 | accepted over the test band
    M_s_max: 2.0                   # assumed: largest sensitivity peak accepted (with the lag)
    overshoot_limit_pct: 10.0      # assumed: largest step overshoot a rig accepts, %
    gain_scan_factors: [0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0]  # x all three gains
    gain_sets:                     # extra gain rows of pid_step.csv (assumed); this one is unstable
      - {id: unstable_example, kp: 350.0, ki: 30000.0, kd: 50.0}
  m5_roller:                       # source Q5
    m1: 35.0                       # kg
    m2: 15.0                       # kg
    k1: 5500.0                     # N/m
    k2: 768.0                      # N/m
    c1: 13500.0                    # N s/m, about 24 x critical: possible unit error
    c2: 15670.0                    # N s/m
    J0: 0.1                        # kg m^2
    d: 0.2                         # m, pulley diameter, assumed (the code uses c1 + c2)
    d_sensitivity: [0.1, 0.2, 0.3]  # m, assumed
    variants: [source_as_coded, corrected]
    step_t_end: 60.0               # s, assumed
    step_n_points: 6001
    plausible_zetas: [0.2, 0.7]    # damping ratios of the rescaled-damper variant, assumed
  payload:                         # payload sensitivity (extension; the source's table is empty)
    sprung_mass_factors: [0.8, 1.0, 1.2, 1.4]  # x m2b.m2 and m3.m2
    seat_masses: [60.0, 90.0, 120.0]  # kg, driver + seat of m3
    road_class: C
    speed_km_h: 50.0               # km/h
  budget:                          # refuse a config whose cost estimate exceeds these
    max_time_samples: 5.0e+6
    max_frequency_points: 2.0e+5
    max_realisation_samples: 2.0e+6

bump_loads_and_sizing:
  enabled: true
  constants:
    g_m_s2: 9.81                   # m/s^2, printed
    source_g_effective_m_s2: 10.0  # m/s^2, reproduces the printed 2060 N and 206 kg
  vehicle:
    mass_vehicle_kg: 113.0         # kg
    mass_rider_kg: 100.0           # kg
    mass_pillion_kg: 100.0         # kg
    rear_share_vehicle_and_rider: 0.5
    rear_share_pillion: 1.0
    source_static_rear_load_N: 2060.0   # N, as printed (used in as_source)
    source_mass_kg: 206.0          # kg, as printed in 3.8.4 (used in as_source)
    wheel_diameter_m: 0.4318       # m, 17 in; r = 0.2159 m
    source_wheel_radius_gradual_m: 0.216  # m, r rounded in the gradual-bump case
  sudden_bump:
    speed_m_s: 12.5                # m/s, 45 km/h
    edge_height_m: 0.127           # m, square edge Y
    contact_time_s: 0.006          # s, t_c
    source_hub_velocity_m_s: 8.45  # m/s, printed u (computed |u(t_c)| = 8.5354)
  gradual_bump:
    width_m: 3.7                   # m, IRC:99 hump chord L
    height_m: 0.10                 # m, hump height h
    source_theta_rad: 1.5707963267948966  # rad, pi/2 in the source's cam formula
    source_height_factor: 1.0      # the source uses h where its printed formula has h/2 (textbook 0.5)
    irc_advisory_speed_m_s: 6.944444444444445  # m/s, 25 km/h (extension only)
  strut:
    horizontal_offset_A_m: 0.10    # m, A, "horizontal length from hinge"
    length_B_m: 0.30               # m, B, strut height/length
    source_angle_from_vertical_rad: 0.3490658503988659  # rad, the source's "90 - 70 = 20 deg"
    source_resolution: sin         # sin (as source) | cos (textbook); used by the as_source column
  spring:
    law_exponent_m: 3.0            # F = k3 delta^m (m chosen in section 3.7)
    k3_N_per_m3: 1.0e+12           # N/m^3, printed "k = 1000 N/mm" read as 1000 N/mm^3
    wire_diameter_m: 0.0127        # m, SWG 7/0
    shear_modulus_Pa: 8.27e+10     # Pa, Inconel X-750
    active_turns: 5                # active turns N
    load_steps: 5                  # linspace(P_min, P_max, load_steps) of the diameter rule
    P_min_N: 2060.0                # N
    P_max_N: 180300.0              # N, the strut force as printed
    static_check:
      source_D_m: 0.0119           # m, the source's D for the static check
      source_wahl_factor: 10.0     # the source's "maximum Wahl factor"
      source_shear_strength_Pa: 7.93e+11  # Pa, printed 793 000 MPa (apparent x1000 slip)
    fatigue_check:
      source_c_min: 1.5565
      source_c_max: 2.9484
      source_Ks: 1.32
      source_K: 2.743
      source_Sse_Pa: 7.93e+10      # Pa, printed 79 300 MPa (apparent 79.3 MPa)
      source_Ssy_Pa: 1.1102e+12    # Pa, printed 1 110 200 MPa (apparent 1110.2 MPa)
      source_halve_Sse: false      # the source does not halve S_se (textbook: true)
    strength_slip_factor: 1000.0   # printed strengths / this = the values in MPa (textbook, corrected chain)
    corrected_spring_index: 6.0    # assumed: index C = D/d of the corrected chain's spring (4 <= C <= 12)
  rod:
    end_constant_C: 2.0            # fixed-pinned ("fixed and sliding end"); exact 2.046
    youngs_modulus_Pa: 2.58e+11    # Pa, CoCr alloy as printed
    effective_length_m: 0.1        # m
    safety_factor: 1.5
    adopted_diameter_m: 0.010      # m, the rod adopted
    allowable_stress_Pa: 3.0e+8    # Pa, assumed direct-stress allowable (yield governs, spec 7.2)
  damper:
    V_max_m_s: 2.0                 # m/s
    exponent_n: 0.8                # F = C_d V^n
    stroke_m: 0.1                  # m
    initial_velocity_m_s: 2.0      # m/s
    source_quadratic_coefficient: 431.621  # printed coefficient of t^2 (a_p/2 = 437.621)
    levels: 10                     # force levels F_i = F_max (1 - i/levels)
    source_stroke_law: {coefficient_m: 0.0008, power: 2.0}  # s_i = 0.8 mm i^2 (empirical)
    source_valve_anchor: {D0_m: 0.00236, V0_m_s: 2.0}      # K_v = A0^2/V0
    piston_radius_m: 0.015         # m
    rod_diameter_m: 0.010          # m
    oil_density_kg_m3: 870.0       # kg/m^3, ASSUMED: Table 3.2 lost in the OCR
    discharge_coefficient_Cq: 1.0  # ideal orifice (0.6-0.8 realistic)
    pressure_limit_Pa: 1.0e+7      # Pa, ASSUMED practical damper pressure limit (fixes the piston diameter)
  cfd:
    p_before_Pa: 4.34e+7           # Pa
    p_after_Pa: 2.87e+6            # Pa
    velocity_m_s: [1.85, 1.6, 1.0, 0.65, 0.2]
    force_N: [183903.3, 94711.62, 91396.78, 32403.4, 28648.96]
    fit: loglog_ols_free_exponent  # loglog_ols_free_exponent (source) | ls_fixed_exponent | geometric_mean_fixed_exponent
    bootstrap_samples: 2000        # seeded resamples of the five CFD points (7.6)
    seed: 20180
  sensitivity:                     # grids of 7.1
    speeds_m_s: [5.555555555555555, 8.333333333333334, 11.11111111111111, 12.5, 13.88888888888889, 16.666666666666668]
    bump_heights_m: [0.05, 0.075, 0.10, 0.125, 0.15]
    edge_heights_m: [0.05, 0.08, 0.10, 0.127]
  quarter_car:                     # extension 7.3; every value here is assumed (not in the source)
    unsprung_mass_kg: 15.0         # kg, assumed rear wheel + hub + swing-arm share
    tyre_stiffness_N_m: 2.0e+5     # N/m, assumed radial stiffness of a 17 in rear tyre
    tyre_damping_N_s_m: 100.0      # N s/m, assumed
    speeds_m_s: [12.5, 6.944444444444445]  # m/s, 45 and 25 km/h
    dampers: [as_source, corrected_chain]  # C_d of the chain's column (with the source's cubic spring)
    recommended_spring: true       # also simulate the search's lightest spring (linear) with the corrected C_d
    time_step_s: 2.0e-5            # s
    lead_time_s: 0.02              # s before the wheel reaches the profile
    settle_time_s: 1.0             # s after the profile (long enough for the landing after a lift-off)
    history_points: 300            # samples per case in the long-form history table
  requirements:                    # the recommended design (beyond the source; every value assumed)
    ride_frequency_Hz: [1.0, 1.5]  # Hz, rear ride-frequency target band (two-wheeler practice)
    static_sag_fraction: 0.3       # static strut compression / strut travel damper.stroke_m
    damping_ratio: 0.3             # target damping ratio of the design damper
    damping_reference_velocity_m_s: 0.5  # m/s, wheel velocity at which the power-law damper has it
    shock_layout: mono             # mono (one strut) | twin (two struts share the wheel load)
    bump_stop_length_m: 0.02       # m, elastomer bump stop over the last part of the strut travel
    bump_stop_force_factor: 10.0   # bump-stop force at full travel / static strut force (quadratic)
    top_out_rate_factor: 100.0     # top-out stop rate / spring rate
  spring_search:                   # extension 7.5 (linear helical spring meeting the requirements)
    wire_diameters_m: [0.008, 0.009, 0.010, 0.011, 0.012, 0.0127, 0.014, 0.015, 0.016, 0.018, 0.020, 0.022, 0.025]
    index_min: 4.0
    index_max: 12.0
    index_step: 0.5
    active_turns_min: 3
    active_turns_max: 20
    density_kg_m3: 8280.0          # assumed, Inconel X-750
    installed_length_max_m: 0.30   # assumed envelope: the spring's installed (preloaded) length fits the strut length B
    static_design_factor: 1.2      # assumed
    fatigue_design_factor: 1.0     # assumed
  assumed_not_from_source:         # label "assumed" wherever used
    inconel_x750_tensile_Pa: [9.0e+8, 1.7e+9]   # Pa, annealed .. spring temper
    spring_tensile_Pa: 1.3e+9      # Pa, assumed wire tensile strength used by the search
    ssy_over_sut: 0.5              # assumed S_sy = 0.5 S_ut (cold-drawn wire practice)
    sse_over_sut: 0.21             # assumed S_se = 0.21 S_ut (zero-to-max shear endurance)
    cocr_E_Pa: [2.1e+11, 2.5e+11]
    cocr_yield_Pa: [5.0e+8, 1.0e+9]
    oil_density_kg_m3: [860.0, 880.0]
    oil_viscosity_m2_s: [1.0e-5, 1.0e-4]  # m^2/s, fork-oil range (Table 3.2 lost)
  budget:                          # cost limits of every size a user can set
    max_levels: 1000               # damper.levels and spring.load_steps
    max_sensitivity_cells: 20000   # speeds x (bump heights + edge heights)
    max_quarter_car_steps: 2.0e+7  # sum over cases of time steps
    max_history_rows: 200000       # cases x history_points
    max_spring_candidates: 500000  # wire diameters x indices x turns
    max_bootstrap_samples: 200000
    max_cfd_points: 1000           # cfd.velocity_m_s / force_N entries (leave-one-out and bootstrap)

nonlinear_transmissibility:
  enabled: true
  # M x'' + c_n |x'|^n sgn x' + k_m |x|^m sgn x = P sin(w t), SI units (figures show mm).
  # k_m = spring.ref_force / spring.ref_deflection**m, c_n = damper.ref_force / damper.ref_velocity**n
  system:
    mass: 206.0                       # kg (source 3.6 / 3.8.4)
    spring:
      form: sign_preserving           # F_s = k_m |x|^m sgn(x) (source writes k x^m)
      ref_deflection: 1.0e-3          # m, X_ref
      ref_force: 1000.0               # N at X_ref for every m (source "k = 1000 N/mm", 3.6.3)
      design_power: 3.0               # m of the designed spring (source 3.6.3, 3.7.2)
    damper:
      form: sign_preserving           # F_d = c_n |v|^n sgn(v)
      ref_velocity: 1.0               # m/s, V_ref
      ref_force: 103555.16            # N at V_ref for every n (source Cd, 3.8.2)
      design_power: 0.8               # n of the designed damper (source 3.8.4)
  linearization:
    spring: energy                    # solid curves: energy (source, 2/(m+1)) | harmonic_balance (gamma(m))
    damper: energy                    # identical to harmonic balance for the damper
    overlay: [harmonic_balance]       # dashed curves on the reproduced figures
  sweeps:
    r: {start: 0.05, stop: 5.0, num: 1000, spacing: log}
    fig_3_9_wn_vs_X:
      m: [0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
      X: {start: 1.0e-4, stop: 2.0e-2, num: 400, spacing: linear}   # m
    fig_3_10_tr_vs_r_m:
      n: 1.0
      m: [1.0, 1.5, 2.0, 2.5, 3.0]
      X: [1.0e-2, 1.0e-3]                                            # m; main panel first
    fig_3_11_tr_vs_r_n:
      m: 1.0
      n: [0.2, 0.4, 0.6, 0.8, 1.0]
      X: [1.0e-2, 1.0e-3]
    fig_3_12_tr_vs_r_X:
      m: 3.0
      n: 0.8
      X: [1.0e-3, 2.0e-3, 5.0e-3, 1.0e-2, 2.0e-2]
    fig_3_13_linear_vs_nonlinear:
      linear: {m: 1.0, n: 1.0}
      nonlinear: {m: 3.0, n: 0.8}
      X: [1.0e-3, 1.0e-2]
      r0: {start: 0.05, stop: 20.0, num: 1500, spacing: log}        # w / w_n0
    fig_3_14_zoom:
      r0: {start: 0.0, stop: 1.5, num: 600, spacing: linear}
  forced_response:
    illustrative_damper_ref_force: 2870.54   # N at ref_velocity: zeta = 0.1 for m = n = 1 (assumed)
    cases:                                   # damper: source | illustrative; P in N (source 3.6 / 3.6.1)
      - {m: 3.0, n: 1.0, damper: illustrative, P: [2060.0]}
      - {m: 3.0, n: 0.8, damper: illustrative, P: [2060.0]}
      - {m: 1.0, n: 1.0, damper: illustrative, P: [2060.0]}
      - {m: 3.0, n: 0.8, damper: source, P: [2060.0, 61665.72]}
      - {m: 1.0, n: 1.0, damper: source, P: [2060.0, 61665.72]}
    omega: {auto: [0.1435, 17.22], num: 1200, spacing: log}   # times w_n0 = sqrt(k_1/M): 10.0 ... 1199.8 rad/s for the source's vehicle
    criteria: [harmonic_balance, energy]
    root_scan: {decades_below_XD: 12.0, samples: 3000}
    max_root_evaluations: 3.0e+8                     # budget: cases x P x criteria x omega x samples
  time_domain:
    rtol: 1.0e-9                     # error per step relative to the running amplitude (compiled Dormand-Prince 5(4))
    atol: 1.0e-15                    # m (and m/s scaled by w)
    regularization_rel: 1.0e-4       # eps = 1e-4 X w in the damper law when n < 1
    regularization_check_rel: 1.0e-3 # second eps for the regularization check (6.11)
    steady_state_tol: 1.0e-8         # |dx|/X + |dv|/(w X) over one period
    max_periods: 3000
    samples_per_period: 4096
    points:                          # [m, n, damper, P (N), w (rad/s)]; started from every stable root
      - [1.0, 1.0, source, 2060.0, 70.0]
      - [3.0, 1.0, source, 61665.72, 100.0]
      - [3.0, 1.0, source, 61665.72, 300.0]
      - [3.0, 1.0, source, 61665.72, 600.0]
      - [3.0, 0.8, source, 61665.72, 100.0]
      - [3.0, 0.8, source, 61665.72, 300.0]
      - [2.0, 1.0, source, 61665.72, 100.0]
      - [2.0, 1.0, source, 61665.72, 300.0]
      - [1.0, 1.0, illustrative, 2060.0, 70.0]
      - [3.0, 1.0, illustrative, 2060.0, 100.0]
      - [3.0, 1.0, illustrative, 2060.0, 150.0]
      - [3.0, 1.0, illustrative, 2060.0, 180.0]
      - [3.0, 1.0, illustrative, 2060.0, 250.0]
      - [3.0, 0.8, illustrative, 2060.0, 150.0]
      - [2.0, 1.0, illustrative, 2060.0, 100.0]
      - [0.5, 1.0, illustrative, 2060.0, 40.0]
      - [1.0, 0.5, illustrative, 2060.0, 60.0]
      - [1.0, 0.2, illustrative, 2060.0, 60.0]
      - [1.0, 0.2, illustrative, 2060.0, 140.0]
    sweep: {m: 3.0, n: 1.0, damper: illustrative, P: 2060.0, omega: [80.0, 230.0], step: 2.0,
            refine_step: 0.25, refine_window: 2.0, refine_near_folds: true}
    unstable_start_omega: [150.0, 180.0]   # rad/s, sweep case started on the middle root
    prescribed_X_overlay: {X: 1.0e-2, m: 3.0, n: [1.0, 0.8], damper: source,
                           r: [0.5, 1.0, 2.0], criteria: [energy, harmonic_balance]}
    reference: {method: DOP853, rtol: 1.0e-10, atol: 1.0e-15, cases: [T2, T12, T20]}
    max_periods_budget: 1.5e+6        # worst case: runs x max_periods
    n_shards: 1                       # shard jobs of the time-domain lanes (1: all in the study's job); results identical for any value
  base_excitation:                            # road (base) input in the ride band (not in the source)
    Y: 1.0e-3                                 # m, amplitude of the harmonic road input
    w_factors: [0.1, 10.0]                    # harmonic road frequencies, times w_n0
    road_class: C                             # ISO 8608 class of the random road
    speed: 15.0                               # m/s
    f_band_Hz: [0.5, 40.0]                    # band of the road realisation and of the ISO 2631 a_w
    duration: 8.0                             # s, record length of the road realisation
    seed: 1                                   # seed of the road realisation
    gravity: 9.81                             # m/s^2, the operating point under M g (0: the source's reading, no preload)
    ride_band_Hz: [0.5, 20.0]                 # the ride band in which the answer is given
    harmonics: 6                              # harmonics of the full harmonic balance
    candidates:                               # [m, n, c_scale]: c_scale multiplies the source damper coefficient
      - [1.0, 1.0, 0.083]
      - [3.0, 0.8, 0.083]
      - [3.0, 1.0, 0.083]
  multi_harmonic:
    n_harmonics: [1, 2, 4, 8, 16]    # odd harmonics kept: 1, 3, ..., 2 n_h - 1 (strictly increasing)
    td_check_omega: [30.0, 45.0]     # rad/s: time-domain runs on every path below the primary resonance
    aft_samples: 256                 # time samples per period of the AFT evaluation
    cases:                           # continuation in w from omega[0] to omega[1], rad/s
      - {m: 3.0, n: 1.0, damper: illustrative, P: 2060.0, omega: [10.0, 300.0]}
      - {m: 1.0, n: 0.2, damper: illustrative, P: 2060.0, omega: [30.0, 160.0]}
    step: 0.02                       # initial arclength step (scaled unknowns)
    max_steps: 3000                  # per case and harmonic count
    max_cost: 5.0e+9                  # budget: cases x n_harmonics x max_steps x (2 n_h)^2 x aft_samples
