- key: road.sine.amplitude
  default: 0.01
  unit: m
  origin: source
  note: 'Q1 iii: y(t) = (0.01 m) sin(w_b t)'
- key: road.sine.wavelength
  default: 6.0
  unit: m
  origin: inferred
  note: 'back-solved from the printed 0.2909 = 2 pi 1000/(3600 lambda): lambda = 5.9998 m'
- key: road.sine.source_rate_constant
  default: 0.2909
  unit: rad/s per km/h
  origin: source
  note: Q1 iii '0.2909 v rad/s'; audited, not used as input
- key: road.sine.speed_limit_km_h
  default: 50.0
  unit: km/h
  origin: source
  note: 'Q1 iii: town speed limit 50 kph'
- key: road.sine.speeds_km_h
  default:
  - 0
  - 5
  - 10
  - 15
  - 20
  - 25
  - 30
  - 35
  - 40
  - 45
  - 50
  unit: km/h
  origin: assumed
  note: grid of the speed sweep; 0 and 50 km/h are the source's
- key: road.sine.time_history_speeds_km_h
  default:
  - 10
  - 30
  - 50
  unit: km/h
  origin: assumed
  note: speeds of the quarter-car time histories
- key: road.sine.time_history_t_end
  default: 10.0
  unit: s
  origin: assumed
  note: length of the time histories
- key: road.sine.time_history_dt
  default: 0.001
  unit: s
  origin: assumed
  note: output step of the time histories
- key: road.bump.shape
  default: one_minus_cosine
  unit: '-'
  origin: assumed
  note: the source only says the road 'may not be very smooth'
- key: road.bump.height
  default: 0.05
  unit: m
  origin: assumed
  note: 1 - cos bump height
- key: road.bump.length
  default: 1.0
  unit: m
  origin: assumed
  note: 1 - cos bump length
- key: road.bump.speeds_km_h
  default:
  - 10
  - 30
  - 50
  unit: km/h
  origin: assumed
  note: bump crossing speeds
- key: road.bump.t_end
  default: 3.0
  unit: s
  origin: assumed
  note: record length after the bump starts
- key: road.bump.dt
  default: 0.001
  unit: s
  origin: assumed
  note: output step of the bump responses
- key: road.bump.tyre_damping_sensitivity
  default: 50.0
  unit: N s/m
  origin: assumed
  note: tyre damping added to c1 for the sensitivity of the lift-off margin
- key: road.g
  default: 9.81
  unit: m/s^2
  origin: assumed
  note: standard gravity, for the static tyre load
- key: road.random.classes
  default:
  - A
  - B
  - C
  - D
  unit: ISO 8608 class
  origin: assumed
  note: A/B = 'good road', C/D = 'not so good' (source Q2 v, Q3 v name no class)
- key: road.random.speeds_km_h
  default:
  - 30
  - 50
  - 80
  unit: km/h
  origin: assumed
  note: speeds of the random-road runs
- key: road.random.f_min_Hz
  default: auto
  unit: Hz
  origin: assumed
  note: lower end of the integration band, or auto = lowest natural frequency / mode_margin
- key: road.random.f_max_Hz
  default: auto
  unit: Hz
  origin: assumed
  note: upper end of the integration band, or auto = highest natural frequency x mode_margin
- key: road.random.mode_margin
  default: 4.0
  unit: "-"
  origin: assumed
  note: factor by which the auto band reaches beyond the lowest and highest mode
- key: road.random.spatial_band_cyc_m
  default: [0.011, 2.83]
  unit: cycle/m
  origin: assumed
  note: ISO 8608 spatial range [n_min, n_max]; the band is clipped to v n_min .. v n_max
- key: road.random.tyre_contact_length
  default: 0.2
  unit: m
  origin: assumed
  note: tyre envelopment, the road averaged over a contact patch of this length (0 = point contact)
- key: road.random.travel_limit_m
  default: 0.08
  unit: m
  origin: assumed
  note: suspension travel to the bump stop, for the probability of reaching it
- key: road.random.convergence_rel_tol
  default: 0.02
  unit: "-"
  origin: assumed
  note: a ride value is converged if halving the lower or doubling the upper band limit changes it by less
- key: road.random.waviness
  default: 2.0
  unit: '-'
  origin: assumed
  note: ISO 8608 waviness w = 2
- key: road.random.n_psd_points
  default: 800
  unit: frequencies
  origin: assumed
  note: grid of the PSD figures (the r.m.s. values use adaptive quadrature)
- key: road.random.realisation
  default:
    road_class: C
    speed_km_h: 50.0
    duration: 200.0
    fs_Hz: 1000.0
    seed: 8608
  unit: '-'
  origin: assumed
  note: 'time-domain cross-check: class, speed (km/h), duration (s), sampling rate (Hz), seed'
- key: m1_sdof.cases.source
  default:
    m: 25000.0
    k: 25000.0
    c: 16000.0
  unit: kg, N/m, N s/m
  origin: source
  note: Q1 MATLAB m = 25e3 ('25 tonnes'), k = 25e3, c = 16000; implausible for a Jeep
- key: m1_sdof.cases.plausible_quarter
  default:
    m: 500.0
    k: 29200.0
    c: 2500.0
  unit: kg, N/m, N s/m
  origin: assumed
  note: 'quarter-car body: m = 500 kg, k = ride rate of m2b (29.2 kN/m), c = 2.5 kN s/m'
- key: m1_sdof.free_vibration
  default:
    u0: 0.01
    v0: 0.0
    zetas:
    - 0.0
    - 0.32
    - 1.0
    - 2.0
    t_end: 20.0
    n_points: 2001
  unit: m, m/s, -, s, samples
  origin: assumed
  note: initial conditions, damping ratios (0.32 = source case), record
- key: m1_sdof.step
  default:
    t_end: 30.0
    n_points: 30001
  unit: s, samples
  origin: assumed
  note: step record (the source's step() picks its own)
- key: m1_sdof.bode
  default:
    w_min: 0.01
    w_max: 100.0
    n_points: 2000
  unit: rad/s, rad/s, samples
  origin: assumed
  note: Bode frequency grid
- key: m1_sdof.ratio_plots
  default:
    r_max: 3.0
    zetas:
    - 0.0
    - 0.1
    - 0.2
    - 0.32
    - 0.5
    - 0.707
    - 1.0
    zeta0_clip: 20.0
    n_points: 601
  unit: '-'
  origin: assumed
  note: 'magnification and transmissibility plots: r range, damping ratios, clip, samples'
- key: m2a_pitch_bounce.m
  default: 2000.0
  unit: kg
  origin: assumed
  note: sprung mass, WK2-generation Grand Cherokee-like (source gives symbols only)
- key: m2a_pitch_bounce.J
  default: 4200.0
  unit: kg m^2
  origin: assumed
  note: 'pitch inertia: r_y = 1.449 m, dynamic index 0.99'
- key: m2a_pitch_bounce.wheelbase
  default: 2.915
  unit: m
  origin: assumed
  note: WK2 wheelbase
- key: m2a_pitch_bounce.l_f
  default: 1.4
  unit: m
  origin: assumed
  note: CG to front axle (source symbol b); l_r = wheelbase - l_f (source symbol c)
- key: m2a_pitch_bounce.k_f
  default: 58000.0
  unit: N/m
  origin: assumed
  note: front axle ride rate (2 x the m2b corner ride rate)
- key: m2a_pitch_bounce.k_r
  default: 66000.0
  unit: N/m
  origin: assumed
  note: rear axle ride rate, rear about 10 % higher in frequency ('flat ride')
- key: m2a_pitch_bounce.c_f
  default: 0.0
  unit: N s/m
  origin: source
  note: the source's pitch-bounce model is undamped
- key: m2a_pitch_bounce.c_r
  default: 0.0
  unit: N s/m
  origin: source
  note: the source's pitch-bounce model is undamped
- key: m2a_pitch_bounce.c_f_road
  default: 5000.0
  unit: N s/m
  origin: assumed
  note: front axle damping used only for the road runs (2 x m2b c2)
- key: m2a_pitch_bounce.c_r_road
  default: 5000.0
  unit: N s/m
  origin: assumed
  note: rear axle damping used only for the road runs (2 x m2b c2)
- key: m2a_pitch_bounce.seat_x_behind_cg
  default: 0.8
  unit: m
  origin: assumed
  note: driver's seat behind the CG, for the seat-point ISO 2631-1 a_v
- key: m2a_pitch_bounce.seat_height_above_cg
  default: 0.5
  unit: m
  origin: assumed
  note: seat surface above the CG (pitch gives fore-aft motion there)
- key: m2b_quarter_car.m1
  default: 60.0
  unit: kg
  origin: assumed
  note: unsprung mass
- key: m2b_quarter_car.m2
  default: 500.0
  unit: kg
  origin: assumed
  note: sprung mass, quarter of 2000 kg
- key: m2b_quarter_car.k1
  default: 176000.0
  unit: N/m
  origin: inferred
  note: tyre stiffness from the printed -3.0976e10 = -(1.76e5)^2 (source-method audit)
- key: m2b_quarter_car.k2
  default: 35000.0
  unit: N/m
  origin: assumed
  note: suspension stiffness
- key: m2b_quarter_car.c1
  default: 0.0
  unit: N s/m
  origin: assumed
  note: tyre damping
- key: m2b_quarter_car.c2
  default: 2500.0
  unit: N s/m
  origin: assumed
  note: suspension damping
- key: m2b_quarter_car.k3
  default: 0.0
  unit: N/m
  origin: source
  note: k3 of the source's undamped X1/F1; 0 for a quarter car
- key: m2b_quarter_car.carpet.k2_factors
  default: [0.5, 0.7, 1.0, 1.4, 2.0]
  unit: "-"
  origin: assumed
  note: factors on k2 of the ride/handling carpet (class and speed of payload)
- key: m2b_quarter_car.carpet.c2_factors
  default: [0.5, 0.7, 1.0, 1.4, 2.0]
  unit: "-"
  origin: assumed
  note: factors on c2 of the ride/handling carpet
- key: m2b_quarter_car.source_sweep.values
  default:
  - 0.5
  - 0.55
  - 0.6
  - 0.65
  - 0.7
  - 0.75
  unit: Hz or rad/s
  origin: source
  note: 'Q2 v: ''0.5 to 0.75 in steps of 0.05'''
- key: m2b_quarter_car.source_sweep.quantity
  default: input_frequency
  unit: '-'
  origin: assumed
  note: the swept quantity is not stated; read as the input frequency
- key: m2b_quarter_car.source_sweep.unit
  default: Hz
  unit: '-'
  origin: assumed
  note: the unit is not stated
- key: m2c_forced_example.k
  default: 50000.0
  unit: N/m
  origin: source
  note: Q2 v '50k'
- key: m2c_forced_example.m
  default: 1000.0
  unit: kg
  origin: source
  note: Q2 v '1000'
- key: m2c_forced_example.omega
  default: 125.6
  unit: rad/s
  origin: source
  note: Q2 v '125.6' (about 2 pi 20 Hz)
- key: m2c_forced_example.c
  default: 0.0
  unit: N s/m
  origin: source
  note: Q2 v 'where there is no damping'
- key: m2c_forced_example.f0
  default: 2500.0
  unit: N
  origin: inferred
  note: 'from f_T = 7.946 N: f0 = 7.946 x 1.5725e7 / 5e4 = 2499 N; not printed'
- key: m3_seat.m1
  default: 49.8
  unit: kg
  origin: source
  note: Q3 table, unsprung mass 49.8 kg
- key: m3_seat.m2
  default: 466.5
  unit: kg
  origin: assumed
  note: the source omits the sprung mass; 466.5 kg as in quarter-car benchmark papers
- key: m3_seat.m3
  default: 90.0
  unit: kg
  origin: source
  note: Q3 table, driver seat mass 90 kg
- key: m3_seat.k1
  default: 135000.0
  unit: N/m
  origin: source
  note: Q3 table, tyre stiffness 135 kN/m
- key: m3_seat.k2_cases
  default:
  - 5700.0
  - 11500.0
  - 2850.0
  unit: N/m
  origin: source
  note: Q3 table, 5.7 / 11.5 / 2.85 kN/m
- key: m3_seat.k3
  default: 15000.0
  unit: N/m
  origin: inferred
  note: printed '15' without unit; kN/m like rows 1 and 3
- key: m3_seat.c1
  default: 1400.0
  unit: N s/m
  origin: inferred
  note: printed '1.4' without unit; read as kN s/m
- key: m3_seat.c2
  default: 290.0
  unit: N s/m
  origin: assumed
  note: suspension damping missing in the source (benchmark value)
- key: m3_seat.c3
  default: 500.0
  unit: N s/m
  origin: assumed
  note: seat damping missing in the source (seat zeta about 0.22)
- key: m4_rig.m
  default: 110.0
  unit: kg
  origin: source
  note: Q4 m_combined = 110
- key: m4_rig.k
  default: 5500.0
  unit: N/m
  origin: source
  note: Q4 k = 5.5e3
- key: m4_rig.c
  default: 1100.0
  unit: N s/m
  origin: source
  note: Q4 c = 1.1e3
- key: m4_rig.kp
  default: 350.0
  unit: (N/kg)/m
  origin: source
  note: Q4 kp = 350 (acts on the mass-normalised plant in the source's code)
- key: m4_rig.ki
  default: 300.0
  unit: (N/kg)/(m s)
  origin: source
  note: Q4 ki = 300
- key: m4_rig.kd
  default: 50.0
  unit: (N/kg) s/m
  origin: source
  note: Q4 kd = 50
- key: m4_rig.plant_form
  default: source_mass_normalised
  unit: '-'
  origin: assumed
  note: source_mass_normalised = the source's sys = 1/(s^2 + (c/m) s + k/m); physical = gains on 1/(m
    s^2 + c s + k)
- key: m4_rig.t_end
  default: 2.0
  unit: s
  origin: source
  note: Q4 t = 0:0.01:2
- key: m4_rig.dt
  default: 0.01
  unit: s
  origin: source
  note: Q4 t = 0:0.01:2
- key: m4_rig.t_end_long
  default: 5.0
  unit: s
  origin: assumed
  note: record that shows the settling beyond 2 s
- key: m4_rig.metrics_dt
  default: 0.001
  unit: s
  origin: assumed
  note: time step of the step-metric records
- key: m4_rig.long_n_points
  default: 20001
  unit: samples
  origin: assumed
  note: samples of the records of slow loops (horizon from the slowest pole)
- key: m4_rig.reference_step
  default: 1.0
  unit: m
  origin: source
  note: 'MATLAB step(): unit step'
- key: m4_rig.stroke_for_force_report
  default: 0.01
  unit: m
  origin: assumed
  note: the source states no required stroke
- key: m4_rig.force_report_frequencies_Hz
  default:
  - 0.5
  - 1
  - 2
  - 5
  - 10
  unit: Hz
  origin: assumed
  note: the source states no test frequency
- key: m4_rig.derivative_filter_N
  default: 100.0
  unit: rad/s
  origin: assumed
  note: derivative filter kd s/(s/N + 1) for the force report
- key: m4_rig.actuator_lag_tau
  default: 0.02
  unit: s
  origin: assumed
  note: actuator lag 1/(tau s + 1), only for the ultimate-cycle ZN variant
- key: m4_rig.actuator_lag_tau_sensitivity
  default:
  - 0.01
  - 0.05
  unit: s
  origin: assumed
  note: further lags for the ultimate-gain sensitivity
- key: m4_rig.metrics
  default:
    rise:
    - 0.1
    - 0.9
    settle_band: 0.02
  unit: '-'
  origin: assumed
  note: rise-time limits and settling band (python-control step_info defaults)
- key: m4_rig.tracking_band_Hz
  default: [0.5, 5.0]
  unit: Hz
  origin: assumed
  note: test band of the rig, where |T| and the phase are judged
- key: m4_rig.tracking_tolerance
  default: 0.05
  unit: "-"
  origin: assumed
  note: largest amplitude error | |T| - 1 | accepted over the test band
- key: m4_rig.M_s_max
  default: 2.0
  unit: "-"
  origin: assumed
  note: largest sensitivity peak M_s accepted (loop with the actuator lag)
- key: m4_rig.overshoot_limit_pct
  default: 10.0
  unit: "%"
  origin: assumed
  note: largest step overshoot a rig accepts
- key: m4_rig.gain_scan_factors
  default: [0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0]
  unit: "-"
  origin: assumed
  note: factors applied to all three source gains in the tracking/M_s scan
- key: m4_rig.gain_sets
  default:
  - id: unstable_example
    kp: 350.0
    ki: 30000.0
    kd: 50.0
  unit: '-'
  origin: assumed
  note: extra gain rows; the default is an unstable example (ki too large)
- key: m5_roller.m1
  default: 35.0
  unit: kg
  origin: source
  note: Q5 m1 = 35
- key: m5_roller.m2
  default: 15.0
  unit: kg
  origin: source
  note: Q5 m2 = 15
- key: m5_roller.k1
  default: 5500.0
  unit: N/m
  origin: source
  note: Q5 k1 = 5500
- key: m5_roller.k2
  default: 768.0
  unit: N/m
  origin: source
  note: Q5 k2 = 768
- key: m5_roller.c1
  default: 13500.0
  unit: N s/m
  origin: source
  note: Q5 c1 = 13500; about 24 x critical, possible unit error (not corrected)
- key: m5_roller.c2
  default: 15670.0
  unit: N s/m
  origin: source
  note: Q5 c2 = 15670
- key: m5_roller.J0
  default: 0.1
  unit: kg m^2
  origin: source
  note: Q5 J = 0.1
- key: m5_roller.d
  default: 0.2
  unit: m
  origin: assumed
  note: pulley diameter missing; the code puts c1 + c2 where d^2 belongs
- key: m5_roller.d_sensitivity
  default:
  - 0.1
  - 0.2
  - 0.3
  unit: m
  origin: assumed
  note: pulley diameters of the sensitivity table
- key: m5_roller.variants
  default:
  - source_as_coded
  - corrected
  unit: '-'
  origin: assumed
  note: source_as_coded (the MATLAB) and corrected; both always run
- key: m5_roller.step_t_end
  default: 60.0
  unit: s
  origin: assumed
  note: step record
- key: m5_roller.step_n_points
  default: 6001
  unit: samples
  origin: assumed
  note: step record
- key: m5_roller.plausible_zetas
  default:
  - 0.2
  - 0.7
  unit: '-'
  origin: assumed
  note: damping ratios of the variant with c1 + c2 rescaled to plausible values
- key: payload.sprung_mass_factors
  default:
  - 0.8
  - 1.0
  - 1.2
  - 1.4
  unit: '-'
  origin: assumed
  note: factors on the sprung mass of m2b and m3 (the source's payload table is empty)
- key: payload.seat_masses
  default:
  - 60.0
  - 90.0
  - 120.0
  unit: kg
  origin: assumed
  note: driver + seat masses of m3
- key: payload.road_class
  default: C
  unit: ISO 8608 class
  origin: assumed
  note: road of the payload comfort runs
- key: payload.speed_km_h
  default: 50.0
  unit: km/h
  origin: assumed
  note: speed of the payload comfort runs
- key: budget.max_time_samples
  default: 5000000.0
  unit: samples
  origin: assumed
  note: refuse a config whose estimated time samples exceed this
- key: budget.max_frequency_points
  default: 200000.0
  unit: frequencies
  origin: assumed
  note: refuse a config whose estimated frequency points exceed this
- key: budget.max_realisation_samples
  default: 2000000.0
  unit: samples
  origin: assumed
  note: refuse a config whose realisation samples exceed this
