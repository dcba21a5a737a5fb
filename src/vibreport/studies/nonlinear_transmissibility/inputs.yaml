# Inputs of nonlinear_transmissibility: one entry per config key (defaults = config/config.yaml).
# origin: source (printed in source 001) | inferred | assumed (not in the source).
- key: system.mass
  default: 206.0
  unit: "kg"
  origin: source
  note: "3.6 / 3.8.4: 56.5 + 50 + 100 kg on the rear wheel; 2060 N / g with g = 10"
- key: system.spring.form
  default: sign_preserving
  unit: "-"
  origin: assumed
  note: "sign-preserving |x|^m sgn x; the source writes k x^m, undefined for x < 0 and non-integer m"
- key: system.spring.ref_deflection
  default: 0.001
  unit: "m"
  origin: assumed
  note: "X_ref at which every spring gives ref_force (reads 'k = 1000 N/mm' as 1000 N/mm^m)"
- key: system.spring.ref_force
  default: 1000.0
  unit: "N"
  origin: source
  note: "3.6.3 'k = 1000 N/mm' at X_ref = 1 mm"
- key: system.spring.design_power
  default: 3.0
  unit: "-"
  origin: source
  note: "m = 3 of the designed spring (3.6.3, 3.7.2)"
- key: system.damper.form
  default: sign_preserving
  unit: "-"
  origin: assumed
  note: "sign-preserving |v|^n sgn v"
- key: system.damper.ref_velocity
  default: 1.0
  unit: "m/s"
  origin: assumed
  note: "V_ref at which every damper gives ref_force; alternative anchor: 2 m/s, 180300 N"
- key: system.damper.ref_force
  default: 103555.16
  unit: "N"
  origin: source
  note: "3.8.2: Cd = 180300/2^0.8 = 103555.16"
- key: system.damper.design_power
  default: 0.8
  unit: "-"
  origin: source
  note: "n = 0.8 of the designed damper (3.8.2, 3.8.4)"
- key: linearization.spring
  default: energy
  unit: "-"
  origin: source
  note: "the source's equal-energy criterion 2/(m+1), drawn solid"
- key: linearization.damper
  default: energy
  unit: "-"
  origin: source
  note: "equal dissipated energy (identical to harmonic balance)"
- key: linearization.overlay
  default: [harmonic_balance]
  unit: "-"
  origin: assumed
  note: "harmonic balance gamma(m), drawn dashed on every reproduced figure"
- key: sweeps.r
  default: {num: 1000, spacing: log, start: 0.05, stop: 5.0}
  unit: "-"
  origin: assumed
  note: "frequency-ratio axis of Figs. 3.10-3.12; the source prints no ranges"
- key: sweeps.fig_3_9_wn_vs_X
  default: {X: {num: 400, spacing: linear, start: 0.0001, stop: 0.02}, m: [0.5, 1.0, 1.5, 2.0, 2.5, 3.0]}
  unit: "m"
  origin: assumed
  note: "'various m' (3.7.1); X range not printed"
- key: sweeps.fig_3_10_tr_vs_r_m
  default: {X: [0.01, 0.001], m: [1.0, 1.5, 2.0, 2.5, 3.0], n: 1.0}
  unit: "m"
  origin: assumed
  note: "n = 1 from the source; m set and X not printed (m = 1, 3 named)"
- key: sweeps.fig_3_11_tr_vs_r_n
  default: {X: [0.01, 0.001], m: 1.0, n: [0.2, 0.4, 0.6, 0.8, 1.0]}
  unit: "m"
  origin: assumed
  note: "m = 1 from the source; n set and X not printed (0.2, 0.8 named)"
- key: sweeps.fig_3_12_tr_vs_r_X
  default: {X: [0.001, 0.002, 0.005, 0.01, 0.02], m: 3.0, n: 0.8}
  unit: "m"
  origin: assumed
  note: "source design m = 3, n = 0.8; amplitudes not printed"
- key: sweeps.fig_3_13_linear_vs_nonlinear
  default: {X: [0.001, 0.01], linear: {m: 1.0, n: 1.0}, nonlinear: {m: 3.0, n: 0.8}, r0: {num: 1500, spacing: log, start: 0.05, stop: 20.0}}
  unit: "m"
  origin: assumed
  note: "linear m = n = 1; non-linear = source design; X not printed"
- key: sweeps.fig_3_14_zoom
  default: {r0: {num: 600, spacing: linear, start: 0.0, stop: 1.5}}
  unit: "-"
  origin: assumed
  note: "'at beginning': r0 from 0 to 1.5"
- key: forced_response.illustrative_damper_ref_force
  default: 2870.54
  unit: "N"
  origin: assumed
  note: "zeta = 0.1 for m = n = 1; the source damper (zeta = 3.6) shows no jump"
- key: forced_response.cases
  default: [{P: [2060.0], damper: illustrative, m: 3.0, n: 1.0}, {P: [2060.0], damper: illustrative, m: 3.0, n: 0.8}, {P: [2060.0], damper: illustrative, m: 1.0, n: 1.0}, {P: [2060.0, 61665.72], damper: source, m: 3.0, n: 0.8}, {P: [2060.0, 61665.72], damper: source, m: 1.0, n: 1.0}]
  unit: "N"
  origin: assumed
  note: "P = 2060 N (static load, 3.6) and 61665.72 N (bump force, 3.6.1) as force scales"
- key: forced_response.omega
  default: {auto: [0.1435, 17.22], num: 1200, spacing: log}
  unit: "rad/s (start/stop) or multiples of w_n0 (auto)"
  origin: assumed
  note: "frequency grid of the root scan; auto: [lo, hi] times the linear natural frequency w_n0 = sqrt(k_1/M) (10.0 ... 1199.8 rad/s for the source's 206 kg vehicle), so it follows a heavier or stiffer system; start/stop give rad/s"
- key: forced_response.criteria
  default: [harmonic_balance, energy]
  unit: "-"
  origin: assumed
  note: "both spring criteria"
- key: forced_response.root_scan
  default: {decades_below_XD: 12.0, samples: 3000}
  unit: "-"
  origin: assumed
  note: "log grid from X_D 10^-12 to X_D e^0.01"
- key: forced_response.max_root_evaluations
  default: 300000000.0
  unit: "-"
  origin: assumed
  note: "budget of the root scan"
- key: time_domain.rtol
  default: 1.0e-09
  unit: "-"
  origin: assumed
  note: "error per step relative to the running amplitude (compiled Dormand-Prince 5(4))"
- key: time_domain.atol
  default: 1.0e-15
  unit: "m"
  origin: assumed
  note: "absolute error floor per step"
- key: time_domain.regularization_rel
  default: 0.0001
  unit: "-"
  origin: assumed
  note: "eps = 1e-4 X w in the damper law for n < 1"
- key: time_domain.regularization_check_rel
  default: 0.001
  unit: "-"
  origin: assumed
  note: "second eps of the regularization check (spec 6.11)"
- key: time_domain.steady_state_tol
  default: 1.0e-08
  unit: "-"
  origin: assumed
  note: "Poincare-map tolerance |dx|/X + |dv|/(w X)"
- key: time_domain.max_periods
  default: 3000
  unit: "-"
  origin: assumed
  note: "periods per run at most"
- key: time_domain.samples_per_period
  default: 4096
  unit: "-"
  origin: assumed
  note: "samples of the measured period"
- key: time_domain.points
  default: [[1.0, 1.0, source, 2060.0, 70.0], [3.0, 1.0, source, 61665.72, 100.0], [3.0, 1.0, source, 61665.72, 300.0], [3.0, 1.0, source, 61665.72, 600.0], [3.0, 0.8, source, 61665.72, 100.0], [3.0, 0.8, source, 61665.72, 300.0], [2.0, 1.0, source, 61665.72, 100.0], [2.0, 1.0, source, 61665.72, 300.0], [1.0, 1.0, illustrative, 2060.0, 70.0], [3.0, 1.0, illustrative, 2060.0, 100.0], [3.0, 1.0, illustrative, 2060.0, 150.0], [3.0, 1.0, illustrative, 2060.0, 180.0], [3.0, 1.0, illustrative, 2060.0, 250.0], [3.0, 0.8, illustrative, 2060.0, 150.0], [2.0, 1.0, illustrative, 2060.0, 100.0], [0.5, 1.0, illustrative, 2060.0, 40.0], [1.0, 0.5, illustrative, 2060.0, 60.0], [1.0, 0.2, illustrative, 2060.0, 60.0], [1.0, 0.2, illustrative, 2060.0, 140.0]]
  unit: "-"
  origin: assumed
  note: "the 19 points of spec table 6.9 (22 cases: every stable root)"
- key: time_domain.sweep
  default: {P: 2060.0, damper: illustrative, m: 3.0, n: 1.0, omega: [80.0, 230.0], refine_near_folds: true, refine_step: 0.25, refine_window: 2.0, step: 2.0}
  unit: "rad/s"
  origin: assumed
  note: "up/down sweep through the jumps of the cubic spring (spec 6.8)"
- key: time_domain.unstable_start_omega
  default: [150.0, 180.0]
  unit: "rad/s"
  origin: assumed
  note: "starts on the middle root (spec 6.8)"
- key: time_domain.prescribed_X_overlay
  default: {X: 0.01, criteria: [energy, harmonic_balance], damper: source, m: 3.0, n: [1.0, 0.8], r: [0.5, 1.0, 2.0]}
  unit: "-"
  origin: assumed
  note: "spec 6.10: the force the linearization implies for X = 10 mm"
- key: time_domain.reference
  default: {atol: 1.0e-15, cases: [T2, T12, T20], method: DOP853, rtol: 1.0e-10}
  unit: "-"
  origin: assumed
  note: "solve_ivp reference of the accuracy check"
- key: time_domain.max_periods_budget
  default: 1500000.0
  unit: "-"
  origin: assumed
  note: "budget: runs x max_periods (worst case)"
- key: time_domain.n_shards
  default: 1
  unit: '-'
  origin: assumed
  note: "shard jobs of the time-domain lanes (contiguous batches of about equal run count; a sweep is one lane); computational only: every table and figure is bit-identical for any value"
- key: multi_harmonic.n_harmonics
  default: [1, 2, 4, 8, 16]
  unit: "-"
  origin: assumed
  note: "odd harmonics 1 ... 2 n_h - 1; the convergence study"
- key: multi_harmonic.td_check_omega
  default: [30.0, 45.0]
  unit: "rad/s"
  origin: assumed
  note: "time-domain runs compared with every continuation path (superharmonic range)"
- key: multi_harmonic.aft_samples
  default: 256
  unit: "-"
  origin: assumed
  note: "AFT time samples per period"
- key: multi_harmonic.cases
  default: [{P: 2060.0, damper: illustrative, m: 3.0, n: 1.0, omega: [10.0, 300.0]}, {P: 2060.0, damper: illustrative, m: 1.0, n: 0.2, omega: [30.0, 160.0]}]
  unit: "-"
  origin: assumed
  note: "the cubic spring round both folds; n = 0.2 where one harmonic fails"
- key: multi_harmonic.step
  default: 0.02
  unit: "-"
  origin: assumed
  note: "initial arclength step in scaled unknowns"
- key: multi_harmonic.max_steps
  default: 3000
  unit: "-"
  origin: assumed
  note: "continuation steps at most"
- key: multi_harmonic.max_cost
  default: 5000000000.0
  unit: "-"
  origin: assumed
  note: "budget of the continuation"
- key: base_excitation.Y
  default: 1.0e-3
  unit: "m"
  origin: assumed
  note: "amplitude of the harmonic road input (not in the source)"
- key: base_excitation.w_factors
  default: [0.1, 10.0]
  unit: "times w_n0"
  origin: assumed
  note: "frequency window of the harmonic road input, multiples of the linear natural frequency"
- key: base_excitation.road_class
  default: C
  unit: "-"
  origin: assumed
  note: "ISO 8608 road class of the random road (C: average)"
- key: base_excitation.speed
  default: 15.0
  unit: "m/s"
  origin: assumed
  note: "vehicle speed on the random road"
- key: base_excitation.f_band_Hz
  default: [0.5, 40.0]
  unit: "Hz"
  origin: assumed
  note: "band of the road realisation and of the ISO 2631 weighted acceleration"
- key: base_excitation.duration
  default: 8.0
  unit: "s"
  origin: assumed
  note: "record length of the road realisation"
- key: base_excitation.seed
  default: 1
  unit: "-"
  origin: assumed
  note: "seed of the road realisation (reruns byte-identical)"
- key: base_excitation.gravity
  default: 9.81
  unit: "m/s^2"
  origin: assumed
  note: "operating point under the weight M g; 0 is the source's reading (no preload, the spring from its unloaded length); both are computed"
- key: base_excitation.ride_band_Hz
  default: [0.5, 20.0]
  unit: "Hz"
  origin: assumed
  note: "the ride band in which the answer is given (body and wheel-hop modes)"
- key: base_excitation.harmonics
  default: 6
  unit: "-"
  origin: assumed
  note: "harmonics (with the mean) of the full harmonic balance of the road response"
- key: base_excitation.candidates
  default: [[1.0, 1.0, 0.083], [3.0, 0.8, 0.083], [3.0, 1.0, 0.083]]
  unit: "[-, -, -]"
  origin: assumed
  note: "candidate designs [m, n, c_scale]; c_scale multiplies the source damper coefficient (0.083: zeta 0.3 for m = n = 1); the source design and the linear suspension are always included"
