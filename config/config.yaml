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
    steady_state_window: [10.0, 20.0]               # s, amplitude measured in this window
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

feeder_bowl:
  enabled: true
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
    f_max_Hz: 150.0                # Hz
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
