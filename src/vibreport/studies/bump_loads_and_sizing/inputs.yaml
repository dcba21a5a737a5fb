# One entry per config key of bump_loads_and_sizing: default, unit, origin, note.
- key: constants.g_m_s2
  default: 9.81
  unit: m/s^2
  origin: source
  note: printed 9.81 (3.6)
- key: constants.source_g_effective_m_s2
  default: 10.0
  unit: m/s^2
  origin: inferred
  note: g = 10 reproduces the printed 2060 N and 206 kg (used by the as_source column)
- key: vehicle.mass_vehicle_kg
  default: 113.0
  unit: kg
  origin: source
  note: '3.6'
- key: vehicle.mass_rider_kg
  default: 100.0
  unit: kg
  origin: source
  note: '3.6'
- key: vehicle.mass_pillion_kg
  default: 100.0
  unit: kg
  origin: source
  note: '3.6'
- key: vehicle.rear_share_vehicle_and_rider
  default: 0.5
  unit: '-'
  origin: source
  note: '3.6: half of vehicle + rider on the rear wheel'
- key: vehicle.rear_share_pillion
  default: 1.0
  unit: '-'
  origin: source
  note: '3.6: pillion fully on the rear wheel'
- key: vehicle.source_static_rear_load_N
  default: 2060.0
  unit: N
  origin: source
  note: printed 2060 N (as_source and textbook columns downstream)
- key: vehicle.source_mass_kg
  default: 206.0
  unit: kg
  origin: source
  note: printed 206 kg in 3.8.4
- key: vehicle.wheel_diameter_m
  default: 0.4318
  unit: m
  origin: source
  note: 17 in = 431.8 mm (3.6)
- key: vehicle.source_wheel_radius_gradual_m
  default: 0.216
  unit: m
  origin: source
  note: r rounded to 0.216 m in the gradual case (3.6.1)
- key: sudden_bump.speed_m_s
  default: 12.5
  unit: m/s
  origin: source
  note: 45 km/h (3.6.1)
- key: sudden_bump.edge_height_m
  default: 0.127
  unit: m
  origin: source
  note: 127 mm square edge (3.6.1)
- key: sudden_bump.contact_time_s
  default: 0.006
  unit: s
  origin: source
  note: 6 ms (3.6.1)
- key: sudden_bump.source_hub_velocity_m_s
  default: 8.45
  unit: m/s
  origin: source
  note: printed 8.45 m/s (computed 8.5354)
- key: gradual_bump.width_m
  default: 3.7
  unit: m
  origin: source
  note: IRC:99 hump 3.7 m (3.6.1)
- key: gradual_bump.height_m
  default: 0.1
  unit: m
  origin: source
  note: 0.10 m (3.6.1)
- key: gradual_bump.source_theta_rad
  default: 1.5707963267948966
  unit: rad
  origin: source
  note: pi/2 in the source's cam formula
- key: gradual_bump.source_height_factor
  default: 1.0
  unit: '-'
  origin: inferred
  note: the source uses h where its printed formula has h/2 (1.0 reproduces 1339.57)
- key: gradual_bump.irc_advisory_speed_m_s
  default: 6.944444444444445
  unit: m/s
  origin: assumed
  note: IRC:99 advisory crossing speed 25 km/h (extension only, not from the source)
- key: strut.horizontal_offset_A_m
  default: 0.1
  unit: m
  origin: source
  note: 10 cm 'horizontal length from hinge' (3.6.2)
- key: strut.length_B_m
  default: 0.3
  unit: m
  origin: source
  note: 30 cm (3.6.2)
- key: strut.source_angle_from_vertical_rad
  default: 0.3490658503988659
  unit: rad
  origin: source
  note: '''90 - 70 = 20 deg'' (3.6.2)'
- key: strut.source_resolution
  default: sin
  unit: '-'
  origin: inferred
  note: F_v/sin(20 deg) reproduces 180.3 kN; textbook cos
- key: spring.law_exponent_m
  default: 3.0
  unit: '-'
  origin: source
  note: m = 3 chosen in section 3.7
- key: spring.k3_N_per_m3
  default: 1000000000000.0
  unit: N/m^3
  origin: inferred
  note: printed 'k = 1000 N/mm', read as 1000 N/mm^3 (confirmed by the five diameters)
- key: spring.wire_diameter_m
  default: 0.0127
  unit: m
  origin: source
  note: SWG 7/0, 12.7 mm (3.6.5)
- key: spring.shear_modulus_Pa
  default: 82700000000.0
  unit: Pa
  origin: source
  note: Inconel X-750, 82 700 MPa
- key: spring.active_turns
  default: 5
  unit: '-'
  origin: inferred
  note: N = 5 reproduces the five diameters
- key: spring.load_steps
  default: 5
  unit: '-'
  origin: inferred
  note: linspace(P_min, P_max, 5) reproduces the five diameters
- key: spring.P_min_N
  default: 2060.0
  unit: N
  origin: inferred
  note: the static load 2060 N as the lowest load level
- key: spring.P_max_N
  default: 180300.0
  unit: N
  origin: source
  note: the printed 180.3 kN (as_source and textbook columns)
- key: spring.static_check.source_D_m
  default: 0.0119
  unit: m
  origin: source
  note: D = 11.9 mm in the static check
- key: spring.static_check.source_wahl_factor
  default: 10.0
  unit: '-'
  origin: source
  note: '''maximum Wahl factor'' 10'
- key: spring.static_check.source_shear_strength_Pa
  default: 793000000000.0
  unit: Pa
  origin: source
  note: printed 793 000 MPa (x1000 slip)
- key: spring.fatigue_check.source_c_min
  default: 1.5565
  unit: '-'
  origin: source
  note: printed 1.5565 (origin unknown)
- key: spring.fatigue_check.source_c_max
  default: 2.9484
  unit: '-'
  origin: source
  note: printed 2.9484 (origin unknown)
- key: spring.fatigue_check.source_Ks
  default: 1.32
  unit: '-'
  origin: source
  note: printed 1.32
- key: spring.fatigue_check.source_K
  default: 2.743
  unit: '-'
  origin: source
  note: printed 2.743
- key: spring.fatigue_check.source_Sse_Pa
  default: 79300000000.0
  unit: Pa
  origin: source
  note: printed 79 300 MPa (x1000 slip)
- key: spring.fatigue_check.source_Ssy_Pa
  default: 1110200000000.0
  unit: Pa
  origin: source
  note: printed 1 110 200 MPa (x1000 slip)
- key: spring.fatigue_check.source_halve_Sse
  default: false
  unit: '-'
  origin: inferred
  note: 'S_se not halved reproduces f_s = 7.2 (textbook: halved)'
- key: spring.strength_slip_factor
  default: 1000.0
  unit: '-'
  origin: inferred
  note: the printed strengths are 1000 times plausible values in MPa
- key: spring.corrected_spring_index
  default: 6.0
  unit: '-'
  origin: assumed
  note: index of the corrected chain's spring (mid-range of 4..12; not from the source)
- key: rod.end_constant_C
  default: 2.0
  unit: '-'
  origin: source
  note: '''fixed and sliding end'' C = 2 (exact 2.046)'
- key: rod.youngs_modulus_Pa
  default: 258000000000.0
  unit: Pa
  origin: source
  note: CoCr alloy 258 GPa
- key: rod.effective_length_m
  default: 0.1
  unit: m
  origin: source
  note: 100 mm
- key: rod.safety_factor
  default: 1.5
  unit: '-'
  origin: source
  note: '1.5'
- key: rod.adopted_diameter_m
  default: 0.01
  unit: m
  origin: source
  note: 10 mm adopted
- key: rod.allowable_stress_Pa
  default: 300000000.0
  unit: Pa
  origin: assumed
  note: direct-stress allowable of the rod (not from the source)
- key: damper.V_max_m_s
  default: 2.0
  unit: m/s
  origin: source
  note: 2 m/s (3.8.2)
- key: damper.exponent_n
  default: 0.8
  unit: '-'
  origin: source
  note: n = 0.8
- key: damper.stroke_m
  default: 0.1
  unit: m
  origin: source
  note: 0.1 m (3.8.4)
- key: damper.initial_velocity_m_s
  default: 2.0
  unit: m/s
  origin: source
  note: u = 2 m/s (3.8.4)
- key: damper.source_quadratic_coefficient
  default: 431.621
  unit: s^-2
  origin: source
  note: printed 431.621 (eq. 3.27)
- key: damper.levels
  default: 10
  unit: '-'
  origin: inferred
  note: ten force levels F_max (1 - i/10) reproduce Tables 3.1 and 3.3
- key: damper.source_stroke_law
  default:
    coefficient_m: 0.0008
    power: 2.0
  unit: m, -
  origin: inferred
  note: s_i = 0.8 mm i^2 matches Table 3.1 to 0.09 %
- key: damper.source_valve_anchor
  default:
    D0_m: 0.00236
    V0_m_s: 2.0
  unit: m, m/s
  origin: inferred
  note: K_v anchored at the first row of Table 3.1 (2.36 mm at 2 m/s)
- key: damper.piston_radius_m
  default: 0.015
  unit: m
  origin: source
  note: 15 mm (3.8.7)
- key: damper.rod_diameter_m
  default: 0.01
  unit: m
  origin: source
  note: 10 mm
- key: damper.oil_density_kg_m3
  default: 870.0
  unit: kg/m^3
  origin: assumed
  note: Table 3.2 lost in the OCR; typical fork oil
- key: damper.discharge_coefficient_Cq
  default: 1.0
  unit: '-'
  origin: assumed
  note: ideal orifice 1.0 (0.6-0.8 realistic)
- key: damper.pressure_limit_Pa
  default: 10000000.0
  unit: Pa
  origin: assumed
  note: practical damper pressure limit (spec 7.5; not from the source); fixes the piston diameter
- key: cfd.p_before_Pa
  default: 43400000.0
  unit: Pa
  origin: source
  note: probe pressure 4.34e7 Pa (3.8.7)
- key: cfd.p_after_Pa
  default: 2870000.0
  unit: Pa
  origin: source
  note: probe pressure 2.87e6 Pa
- key: cfd.velocity_m_s
  default:
  - 1.85
  - 1.6
  - 1.0
  - 0.65
  - 0.2
  unit: m/s
  origin: source
  note: Table 3.3 CFD velocities
- key: cfd.force_N
  default:
  - 183903.3
  - 94711.62
  - 91396.78
  - 32403.4
  - 28648.96
  unit: N
  origin: source
  note: Table 3.3 CFD forces
- key: cfd.fit
  default: loglog_ols_free_exponent
  unit: '-'
  origin: inferred
  note: log-log OLS with a free exponent reproduces C_f = 0.764227
- key: cfd.bootstrap_samples
  default: 2000
  unit: '-'
  origin: assumed
  note: resamples of the C_f uncertainty (extension)
- key: cfd.seed
  default: 20180
  unit: '-'
  origin: assumed
  note: RNG seed of the bootstrap
- key: sensitivity.speeds_m_s
  default:
  - 5.555555555555555
  - 8.333333333333334
  - 11.11111111111111
  - 12.5
  - 13.88888888888889
  - 16.666666666666668
  unit: m/s
  origin: assumed
  note: 20, 30, 40, 45, 50, 60 km/h (extension grid)
- key: sensitivity.bump_heights_m
  default:
  - 0.05
  - 0.075
  - 0.1
  - 0.125
  - 0.15
  unit: m
  origin: assumed
  note: gradual bump heights of the grid
- key: sensitivity.edge_heights_m
  default:
  - 0.05
  - 0.08
  - 0.1
  - 0.127
  unit: m
  origin: assumed
  note: edge heights of the grid
- key: quarter_car.unsprung_mass_kg
  default: 15.0
  unit: kg
  origin: assumed
  note: rear wheel, hub, brake and swing-arm share (not in the source)
- key: quarter_car.tyre_stiffness_N_m
  default: 200000.0
  unit: N/m
  origin: assumed
  note: radial stiffness of a 17 in rear tyre (not in the source)
- key: quarter_car.tyre_damping_N_s_m
  default: 100.0
  unit: N s/m
  origin: assumed
  note: tyre damping (not in the source)
- key: quarter_car.speeds_m_s
  default:
  - 12.5
  - 6.944444444444445
  unit: m/s
  origin: assumed
  note: 45 km/h (source) and the IRC advisory 25 km/h
- key: quarter_car.dampers
  default:
  - as_source
  - corrected_chain
  unit: '-'
  origin: assumed
  note: C_d of the as_source and corrected_chain columns
- key: quarter_car.recommended_spring
  default: true
  unit: '-'
  origin: assumed
  note: also simulate the spring search's lightest design (linear rate, no preload) with the corrected C_d
- key: quarter_car.time_step_s
  default: 2.0e-05
  unit: s
  origin: assumed
  note: RK4 step (halving changes the peaks by < 1e-4)
- key: quarter_car.lead_time_s
  default: 0.02
  unit: s
  origin: assumed
  note: time before the wheel reaches the profile
- key: quarter_car.settle_time_s
  default: 1.0
  unit: s
  origin: assumed
  note: time after the profile (long enough for the landing after a lift-off)
- key: quarter_car.history_points
  default: 300
  unit: '-'
  origin: assumed
  note: samples per case of the history table
- key: spring_search.wire_diameters_m
  default:
  - 0.008
  - 0.009
  - 0.01
  - 0.011
  - 0.012
  - 0.0127
  - 0.014
  - 0.015
  - 0.016
  - 0.018
  - 0.02
  - 0.022
  - 0.025
  unit: m
  origin: assumed
  note: candidate wire diameters
- key: spring_search.index_min
  default: 4.0
  unit: '-'
  origin: assumed
  note: C >= 4 (manufacturable)
- key: spring_search.index_max
  default: 12.0
  unit: '-'
  origin: assumed
  note: C <= 12
- key: spring_search.index_step
  default: 0.5
  unit: '-'
  origin: assumed
  note: index step
- key: spring_search.active_turns_min
  default: 3
  unit: '-'
  origin: assumed
  note: fewest active turns
- key: spring_search.active_turns_max
  default: 20
  unit: '-'
  origin: assumed
  note: most active turns
- key: spring_search.density_kg_m3
  default: 8280.0
  unit: kg/m^3
  origin: assumed
  note: Inconel X-750 density
- key: spring_search.installed_length_max_m
  default: 0.3
  unit: m
  origin: assumed
  note: 'envelope: the installed (preloaded, top-out) spring length fits the strut length B'
- key: requirements.ride_frequency_Hz
  default: [1.0, 1.5]
  unit: Hz
  origin: assumed
  note: rear ride-frequency target band (sprung mass on the wheel rate in series with the tyre); drives the spring search
- key: requirements.static_sag_fraction
  default: 0.3
  unit: '-'
  origin: assumed
  note: static strut compression as a fraction of the strut travel damper.stroke_m; sets the spring preload
- key: requirements.damping_ratio
  default: 0.3
  unit: '-'
  origin: assumed
  note: damping ratio of the design damper at the reference wheel velocity
- key: requirements.damping_reference_velocity_m_s
  default: 0.5
  unit: m/s
  origin: assumed
  note: wheel velocity at which the power-law damper's secant rate gives the damping ratio
- key: requirements.shock_layout
  default: mono
  unit: '-'
  origin: assumed
  note: mono (one strut) or twin (two struts share the wheel load and the rates)
- key: requirements.bump_stop_length_m
  default: 0.02
  unit: m
  origin: assumed
  note: elastomer bump stop over the last part of the strut travel (quadratic force)
- key: requirements.bump_stop_force_factor
  default: 10.0
  unit: '-'
  origin: assumed
  note: bump-stop force at full travel / static strut force
- key: requirements.top_out_rate_factor
  default: 100.0
  unit: '-'
  origin: assumed
  note: top-out stop rate / spring rate
- key: spring_search.static_design_factor
  default: 1.2
  unit: '-'
  origin: assumed
  note: required S_sy/tau_max
- key: spring_search.fatigue_design_factor
  default: 1.0
  unit: '-'
  origin: assumed
  note: required fatigue f_s
- key: assumed_not_from_source.inconel_x750_tensile_Pa
  default:
  - 900000000.0
  - 1700000000.0
  unit: Pa
  origin: assumed
  note: annealed .. spring temper; datasheet needed
- key: assumed_not_from_source.spring_tensile_Pa
  default: 1300000000.0
  unit: Pa
  origin: assumed
  note: wire tensile strength used by the search
- key: assumed_not_from_source.ssy_over_sut
  default: 0.5
  unit: '-'
  origin: assumed
  note: S_sy = 0.5 S_ut (cold-drawn wire practice)
- key: assumed_not_from_source.sse_over_sut
  default: 0.21
  unit: '-'
  origin: assumed
  note: S_se = 0.21 S_ut (zero-to-max shear endurance)
- key: assumed_not_from_source.cocr_E_Pa
  default:
  - 210000000000.0
  - 250000000000.0
  unit: Pa
  origin: assumed
  note: typical CoCr alloy range
- key: assumed_not_from_source.cocr_yield_Pa
  default:
  - 500000000.0
  - 1000000000.0
  unit: Pa
  origin: assumed
  note: typical CoCr alloy yield range; governs the rod
- key: assumed_not_from_source.oil_density_kg_m3
  default:
  - 860.0
  - 880.0
  unit: kg/m^3
  origin: assumed
  note: typical fork-oil range
- key: assumed_not_from_source.oil_viscosity_m2_s
  default:
  - 1.0e-05
  - 0.0001
  unit: m^2/s
  origin: assumed
  note: fork-oil kinematic viscosity range for the orifice Reynolds number (Table 3.2 lost)
- key: budget.max_levels
  default: 1000
  unit: '-'
  origin: assumed
  note: cost limit of the sizes a user can set
- key: budget.max_sensitivity_cells
  default: 20000
  unit: '-'
  origin: assumed
  note: cost limit of the sizes a user can set
- key: budget.max_quarter_car_steps
  default: 20000000.0
  unit: '-'
  origin: assumed
  note: cost limit of the sizes a user can set
- key: budget.max_history_rows
  default: 200000
  unit: '-'
  origin: assumed
  note: cost limit of the sizes a user can set
- key: budget.max_spring_candidates
  default: 500000
  unit: '-'
  origin: assumed
  note: cost limit of the sizes a user can set
- key: budget.max_bootstrap_samples
  default: 200000
  unit: '-'
  origin: assumed
  note: cost limit of the sizes a user can set
- key: budget.max_cfd_points
  default: 1000
  unit: '-'
  origin: assumed
  note: cost limit of the sizes a user can set
