# Where each default of the feeder_bowl config section comes from.
# "code" = the MATLAB appendix of the source (pp. 72-73); "text" = the paper's body.
- {key: bowl.mass_kg, default: 40.0, unit: kg, origin: source, note: "code m = 40 (mass of bowl)"}
- {key: bowl.radius_m, default: 0.2286, unit: m, origin: source, note: "code radius = .2286 (9 in); the model puts every plate at this radius"}
- {key: bowl.diameter_m, default: 0.4572, unit: m, origin: source, note: "code D = .4572 (18 in); unused by the source, used here by the Couette and Stokes damping checks"}
- {key: bowl.inertia_model, default: solid_disc, unit: "-", origin: source, note: "eq. (6) as coded: meq = .5*m*radius^2 (solid disc)"}
- {key: plates.material, default: hot_rolled_mild_steel, unit: "-", origin: source, note: "text: 'hot rolled steel plates'; code comment 'mild steel hot rolled'"}
- {key: plates.youngs_modulus_Pa, default: 2.07e+11, unit: Pa, origin: source, note: "code E = 2.07*10^11"}
- {key: plates.length_m, default: 0.13743, unit: m, origin: source, note: "code l = .13743 (length of springs)"}
- {key: plates.width_m, default: 0.077, unit: m, origin: source, note: "code width = .077"}
- {key: plates.boundary_condition, default: cantilever, unit: "-", origin: source, note: "code k = 3*E*I/l^3 (tip-loaded cantilever); fixed_guided (12EI/l^3) is a sensitivity case"}
- {key: plates.types.thick.thickness_m, default: 0.00965, unit: m, origin: source, note: "code t1 = .00965"}
- {key: plates.types.thick.inventory, default: 8, unit: plates, origin: inferred, note: "= the inferred original set (the text only removes plates)"}
- {key: plates.types.thin.thickness_m, default: 0.00647, unit: m, origin: source, note: "code t2 = .00647"}
- {key: plates.types.thin.inventory, default: 1, unit: plates, origin: inferred, note: "= the original set; the code has one thin plate (kt = 5*k1 + k2)"}
- {key: configurations.original, default: {n_thick: 8, n_thin: 1}, unit: plates, origin: inferred, note: "redesign plus the 'three large plates' removed; the number printed for it is lost in the OCR"}
- {key: configurations.one_removed, default: {n_thick: 7, n_thin: 1}, unit: plates, origin: inferred, note: "text: first trial removes one thick plate from the (inferred) original"}
- {key: configurations.redesign, default: {n_thick: 5, n_thin: 1}, unit: plates, origin: source, note: "code kt = 5*k1 + k2 (Fig. 4)"}
- {key: excitation.frequency_Hz, default: 60.0, unit: Hz, origin: source, note: "code w = 60*2*pi; 120 Hz (unrectified magnet) is a sensitivity case"}
- {key: excitation.amplitude, default: 20000.0, unit: "N m (moment) or N (force)", origin: source, note: "code F0 = 20000; units not stated"}
- {key: excitation.amplitude_kind, default: moment, unit: "-", origin: inferred, note: "the code divides F0 by keq [N m/rad], i.e. uses F0 as a moment; the text calls it a force (force reading M0 = F0 R is a labelled variant)"}
- {key: excitation.forcing_waveform, default: cos, unit: "-", origin: source, note: "text: F(t) = Fo cos(w t)"}
- {key: excitation.plotted_waveform, default: sin, unit: "-", origin: source, note: "code plots theta(i) = Theta*sin(w*t(i)) (Figs. 3/4)"}
- {key: air_damping.viscosity_Pa_s, default: 1.82e-5, unit: Pa s, origin: source, note: "code u = 1.82*10^-5"}
- {key: air_damping.d_m, default: 0.1524, unit: m, origin: source, note: "code d = .1524, 'air around bowl (horizontal)'; the text calls d the bowl diameter"}
- {key: air_damping.h_m, default: 0.1524, unit: m, origin: source, note: "code h = .1524, 'height of bowl'"}
- {key: air_damping.l1_m, default: 0.2032, unit: m, origin: source, note: "code l1 = .2032, 'air around bowl (vertical)'"}
- {key: air_damping.formula, default: source_code, unit: "-", origin: source, note: "eq. (2) as coded (units N s, used as torsional); couette and stokes_layer are dimensionally consistent checks"}
- {key: constraint.theta_max_rad, default: 0.09, unit: rad, origin: source, note: "text: 'will only allow .09 rad of motion' (electromagnet-bowl gap, x = r*theta)"}
- {key: constraint.applies_to, default: steady_state_amplitude, unit: "-", origin: source, note: "the source compares the steady amplitude of eq. (15) with the limit"}
- {key: constraint.x_max_m_code, default: 0.001, unit: m, origin: source, note: "code x = .001 'max displacement'; never used; would give 0.00437 rad at R"}
- {key: time_response.t_start_s, default: 0.0, unit: s, origin: source, note: "code t(i) = (i-1)/10000"}
- {key: time_response.t_step_s, default: 1.0e-4, unit: s, origin: source, note: "code t(i) = (i-1)/10000"}
- {key: time_response.n_points, default: 501, unit: samples, origin: source, note: "code for i = 1:501"}
- {key: time_response.startup_t_end_s, default: 0.5, unit: s, origin: assumed, note: "length of the start-up plot (several decay times at zeta = 0.02)"}
- {key: search.n_thick, default: [0, 8], unit: plates, origin: inferred, note: "every count within the inferred inventory"}
- {key: search.n_thin, default: [0, 1], unit: plates, origin: inferred, note: "every count within the inferred inventory"}
- {key: search.objective, default: max_theta_within_limit, unit: "-", origin: source, note: "text: 'maximize the vibration' within the .09 rad limit"}
- {key: search.report_above_resonance, default: true, unit: "-", origin: assumed, note: "report sets above resonance, flagged"}
- {key: search.resonance_band_fraction, default: 0.2, unit: "-", origin: assumed, note: "flag sets with f_n within +-20 % of the drive"}
- {key: frf.f_min_Hz, default: 0.0, unit: Hz, origin: assumed, note: "frequency-response plot range"}
- {key: frf.f_max_Hz, default: auto, unit: Hz, origin: assumed, note: "auto: 1.25 x the largest of the drive frequency, the alternative drive and the natural frequency of the stiffest set searched, so the plot covers both drives and every resonance of the inventory (150.5 Hz for the source's bowl)"}
- {key: frf.n_points, default: 3001, unit: frequencies, origin: assumed, note: "0.05 Hz spacing"}
- {key: assumed_not_from_source.yield_strength_Pa, default: 2.5e+8, unit: Pa, origin: assumed, note: "typical hot-rolled mild steel (ASTM A36 minimum yield); not from the source"}
- {key: assumed_not_from_source.ultimate_strength_Pa, default: 4.0e+8, unit: Pa, origin: assumed, note: "lower end for hot-rolled mild steel; not from the source"}
- {key: assumed_not_from_source.endurance_limit_Pa, default: 1.56e+8, unit: Pa, origin: assumed, note: "0.5 Su k_a, k_a = 57.7 Su[MPa]^-0.718 (hot-rolled surface), no size/notch/reliability factors"}
- {key: assumed_not_from_source.zeta_structural, default: [0.005, 0.01, 0.02, 0.05], unit: "-", origin: assumed, note: "structural (material) damping ratios; the source neglects them (its 'Limitations')"}
- {key: assumed_not_from_source.zeta_frf, default: 0.01, unit: "-", origin: assumed, note: "damping of the second frequency-response curves"}
- {key: assumed_not_from_source.zeta_startup, default: [0.01, 0.02], unit: "-", origin: assumed, note: "damping of the start-up transient"}
- {key: assumed_not_from_source.air_density_kg_m3, default: 1.2, unit: kg/m^3, origin: assumed, note: "air at about 20 C; only for the Stokes-layer check"}
- {key: assumed_not_from_source.thickness_tolerance_m, default: 2.5e-4, unit: m, origin: assumed, note: "plate thickness tolerance of the robustness check"}
- {key: assumed_not_from_source.drive_frequency_alt_Hz, default: 120.0, unit: Hz, origin: assumed, note: "an electromagnet on unrectified 60 Hz mains pulls twice per cycle"}
- {key: assumed_not_from_source.design_margin, default: 0.1, unit: "-", origin: assumed, note: "margin requirement of the alternative (robust) choice"}
- {key: assumed_not_from_source.robustness_step, default: 0.01, unit: "-", origin: assumed, note: "relative input change of the tornado chart"}
- key: budget.max_points
  default: 2000000.0
  unit: points
  origin: assumed
  budget: true
  note: "cost budget, not a model input: estimated grid points: plate sets searched, frequency-response and time-grid points, start-up steps; a larger estimate is refused at validation"
