# JSON Schema (draft 2020-12) of config/config.yaml, validated when the workflow
# starts (workflow/rules/common.smk) and by `vibreport validate`.
# One top-level section per study, named by the study id. Every object sets
# additionalProperties: false, so a misspelt key is rejected with its path.
$schema: "https://json-schema.org/draft/2020-12/schema"
type: object
additionalProperties: false
$defs:
  positive: {type: number, exclusiveMinimum: 0}
  nonnegative: {type: number, minimum: 0}
  vector: {type: array, items: {type: number}, minItems: 1}
  matrix: {type: array, items: {$ref: "#/$defs/vector"}, minItems: 1}
  id: {type: string, pattern: "^[A-Za-z0-9_.-]+$"}
properties:
  # Study sections, in the order of config/config.yaml. Add a section above this line.
  central_difference:
    description: "Central-difference integration of a forced, damped MDOF system (source 000)"
    type: object
    additionalProperties: false
    required: [enabled, system, load, initial_conditions, cases, checks, comparison_methods, sdof_car]
    properties:
      enabled: {type: boolean, description: "run this study"}
      system:
        description: "matrices of M x'' + C x' + K x = F(t), all n x n"
        type: object
        additionalProperties: false
        required: [M, C, K]
        properties:
          M: {$ref: "#/$defs/matrix", description: "mass matrix, kg (symmetric positive definite)"}
          C: {$ref: "#/$defs/matrix", description: "viscous damping matrix, N s/m (symmetric)"}
          K: {$ref: "#/$defs/matrix", description: "stiffness matrix, N/m (symmetric positive semidefinite)"}
      load:
        description: "harmonic load F(t) = amplitude * sin(omega * t)"
        type: object
        additionalProperties: false
        required: [amplitude, omega]
        properties:
          amplitude: {$ref: "#/$defs/vector", description: "load amplitude per DOF, N"}
          omega: {$ref: "#/$defs/positive", description: "load circular frequency, rad/s"}
      initial_conditions:
        description: "state at t = 0"
        type: object
        additionalProperties: false
        required: [x0, v0]
        properties:
          x0: {$ref: "#/$defs/vector", description: "initial displacement per DOF, m"}
          v0: {$ref: "#/$defs/vector", description: "initial velocity per DOF, m/s"}
      cases:
        description: "time-step cases, one response figure each"
        type: array
        minItems: 1
        items:
          type: object
          additionalProperties: false
          required: [id, dt, t_end]
          properties:
            id: {$ref: "#/$defs/id", description: "case name used in tables and figure names"}
            dt: {$ref: "#/$defs/positive", description: "time step, s"}
            t_end: {$ref: "#/$defs/positive", description: "end time, s (>= dt)"}
      checks:
        description: "time steps and windows of the convergence, sweep and stability checks"
        type: object
        additionalProperties: false
        required: [convergence_dt, sweep_dt, stability_dt, stability_t_end, steady_state_window]
        properties:
          convergence_dt:
            description: "time steps of the convergence study, s (error on [0, 1] s); at least 3"
            type: array
            minItems: 3
            items: {$ref: "#/$defs/positive"}
          sweep_dt:
            description: "time steps of the dt sweep table, s"
            type: array
            minItems: 1
            items: {$ref: "#/$defs/positive"}
          stability_dt:
            description: "time steps of the long stability runs, s (above the limit is allowed)"
            type: array
            minItems: 1
            items: {$ref: "#/$defs/positive"}
          stability_t_end: {$ref: "#/$defs/positive", description: "length of the stability runs, s"}
          steady_state_window:
            description: "[start, end] of the steady-state amplitude window, s"
            type: array
            minItems: 2
            maxItems: 2
            items: {$ref: "#/$defs/nonnegative"}
      comparison_methods:
        description: "methods compared with central difference"
        type: object
        additionalProperties: false
        required: [newmark_average_acceleration]
        properties:
          newmark_average_acceleration:
            description: "Newmark-beta parameters (average acceleration: gamma 0.5, beta 0.25)"
            type: object
            additionalProperties: false
            required: [gamma, beta]
            properties:
              gamma: {$ref: "#/$defs/positive", description: "Newmark gamma, -"}
              beta: {$ref: "#/$defs/positive", description: "Newmark beta, -"}
      sdof_car:
        description: "single-DOF free vibration with car suspension values"
        type: object
        additionalProperties: false
        required: [m, k_spring, k_tyre, zeta, initial_conditions, dt, t_end]
        properties:
          m: {$ref: "#/$defs/positive", description: "mass, kg (an assumption: the source gives none)"}
          k_spring: {$ref: "#/$defs/positive", description: "suspension spring stiffness, N/m"}
          k_tyre: {$ref: "#/$defs/positive", description: "tyre stiffness, N/m"}
          zeta:
            description: "damping ratios to show, -"
            type: array
            minItems: 1
            items: {$ref: "#/$defs/nonnegative"}
          initial_conditions:
            description: "free-vibration starts"
            type: array
            minItems: 1
            items:
              type: object
              additionalProperties: false
              required: [x0, v0]
              properties:
                x0: {type: number, description: "initial displacement, m"}
                v0: {type: number, description: "initial velocity, m/s"}
          dt:
            description: "central-difference time steps, s (at least 2, for the convergence order)"
            type: array
            minItems: 2
            items: {$ref: "#/$defs/positive"}
          t_end: {$ref: "#/$defs/positive", description: "end time, s"}
  tuned_mass_dampers:
    type: object
    description: "Study tuned_mass_dampers (source 002): linear, V^2 and friction TMDs under random wind load."
    additionalProperties: false
    required: [enabled, constants, linear_charts, example_v2_250t, building_utube, simulation]
    properties:
      enabled: {type: boolean, description: "Run this study."}
      constants:
        type: object
        description: "Constants and modelling conventions."
        additionalProperties: false
        required: [g_n, peak_factor, zeta2_normalisation, zeta_e_with_zeta1]
        properties:
          g_n: {$ref: "#/$defs/positive", description: "Standard gravity for milli-g conversion, m/s^2."}
          peak_factor: {$ref: "#/$defs/positive", description: "Gaussian peak factor g_p of a 30 min record, -."}
          zeta2_normalisation: {enum: [primary, own], description: "primary: zeta2 = c/(2 m Omega_O) (source); own: c/(2 m omega_O)."}
          zeta_e_with_zeta1: {type: boolean, description: "false: zeta_e with zeta1 = 0 as in the source; true: exact closed form with zeta1."}
      linear_charts:
        type: object
        description: "Design charts of the linear TMD (Figs 2 and 3) and the optimum table."
        additionalProperties: false
        required: [fig2, fig3, optimum_mu_values]
        properties:
          fig2:
            type: object
            description: "Fig. 2: zeta_e and R against the tuning ratio f."
            additionalProperties: false
            required: [mu, zeta1, f_min, f_max, n_f, zeta2_values]
            properties:
              mu: {$ref: "#/$defs/positive", description: "Mass ratio m/M, -."}
              zeta1: {$ref: "#/$defs/nonnegative", description: "Primary damping ratio, -."}
              f_min: {$ref: "#/$defs/nonnegative", description: "Smallest tuning ratio, -."}
              f_max: {$ref: "#/$defs/positive", description: "Largest tuning ratio, -."}
              n_f: {type: integer, minimum: 2, description: "Number of f values."}
              zeta2_values: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "TMD damping ratios, one curve each, -."}
          fig3:
            type: object
            description: "Fig. 3: zeta_e and R against zeta2 at f = 1/(1+mu)."
            additionalProperties: false
            required: [mu_values, zeta2_min, zeta2_max, n_zeta2, zeta2_axis]
            properties:
              mu_values: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "Mass ratios, one curve each, -."}
              zeta2_min: {$ref: "#/$defs/positive", description: "Smallest zeta2, -."}
              zeta2_max: {$ref: "#/$defs/positive", description: "Largest zeta2, -."}
              n_zeta2: {type: integer, minimum: 2, description: "Number of zeta2 values."}
              zeta2_axis: {enum: [log, linear], description: "Scale of the zeta2 axis."}
          optimum_mu_values:
            type: array
            items: {$ref: "#/$defs/positive"}
            minItems: 1
            description: "Mass ratios of tables/linear_optimum.csv, -."
      example_v2_250t:
        type: object
        description: "Source Section 3: 250 t V^2 TMD on a 0.16 Hz building (Fig. 4)."
        additionalProperties: false
        required: [m_kg, mu, zeta1, fO_Hz, aref_design_mg, aref_10yr_mg, aref_1000yr_mg, f, zeta2_design, aref_levels_mg]
        properties:
          m_kg: {$ref: "#/$defs/positive", description: "TMD mass, kg."}
          mu: {$ref: "#/$defs/positive", description: "Mass ratio m/M, -."}
          zeta1: {$ref: "#/$defs/positive", description: "Primary damping ratio, -."}
          fO_Hz: {$ref: "#/$defs/positive", description: "Primary natural frequency, Hz."}
          aref_design_mg: {$ref: "#/$defs/positive", description: "Design peak acceleration without TMD, milli-g."}
          aref_10yr_mg: {$ref: "#/$defs/positive", description: "10-year peak acceleration without TMD, milli-g."}
          aref_1000yr_mg: {$ref: "#/$defs/positive", description: "1000-year peak acceleration without TMD, milli-g."}
          f: {$ref: "#/$defs/positive", description: "Tuning ratio omega_O/Omega_O, -."}
          zeta2_design: {$ref: "#/$defs/positive", description: "Design TMD damping ratio, -."}
          aref_levels_mg: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "Levels of Fig. 4, milli-g."}
      building_utube:
        type: object
        description: "Source Section 4: 0.20 Hz, 200 m building with a U-tube V^2 TMD (Fig. 6)."
        additionalProperties: false
        required: [fO_Hz, zeta1, height_m, plan_m, bulk_density_kg_m3, mode_exponent, mu, m_kg, aref_10yr_mg, a_max_mg, a_design_target_mg, aref_1000yr_mg, f, utube, aref_levels_mg, linearized_points_mg]
        properties:
          fO_Hz: {$ref: "#/$defs/positive", description: "Primary natural frequency, Hz."}
          zeta1: {$ref: "#/$defs/positive", description: "Primary damping ratio, -."}
          height_m: {$ref: "#/$defs/positive", description: "Building height, m."}
          plan_m: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 2, maxItems: 2, description: "Plan dimensions, m."}
          bulk_density_kg_m3: {$ref: "#/$defs/positive", description: "Bulk density of the building, kg/m^3."}
          mode_exponent: {$ref: "#/$defs/nonnegative", description: "beta of the mode shape (z/H)^beta, -."}
          mu: {$ref: "#/$defs/positive", description: "Mass ratio m/M, -."}
          m_kg: {$ref: "#/$defs/positive", description: "TMD (water) mass, kg."}
          aref_10yr_mg: {$ref: "#/$defs/positive", description: "10-year peak acceleration without TMD, milli-g."}
          a_max_mg: {$ref: "#/$defs/positive", description: "Allowed peak acceleration, milli-g."}
          a_design_target_mg: {$ref: "#/$defs/positive", description: "Design target peak acceleration, milli-g."}
          aref_1000yr_mg: {$ref: "#/$defs/positive", description: "1000-year peak acceleration without TMD, milli-g."}
          f: {$ref: "#/$defs/positive", description: "Tuning ratio omega_O/Omega_O, -."}
          utube:
            type: object
            description: "U-tube (tuned liquid column) damper geometry and fluid."
            additionalProperties: false
            required: [rho_w, gamma_w, D_m, W_m, L_m, B_m, H_m, sealed_reservoirs, L_over_Le, K_a_Pa, free_space_m, hole_d_m, hole_pitch_m, contraction_coeff]
            properties:
              rho_w: {$ref: "#/$defs/positive", description: "Water density, kg/m^3."}
              gamma_w: {$ref: "#/$defs/positive", description: "Specific weight of water, N/m^3."}
              D_m: {$ref: "#/$defs/positive", description: "Tube depth, m."}
              W_m: {$ref: "#/$defs/positive", description: "Reservoir length, m (A_R = B W)."}
              L_m: {$ref: "#/$defs/positive", description: "Tube length, m."}
              B_m: {$ref: "#/$defs/positive", description: "Tube breadth, m."}
              H_m: {$ref: "#/$defs/positive", description: "Air column of the sealed reservoir, m."}
              sealed_reservoirs: {enum: [1, 2], description: "Number of sealed reservoirs."}
              L_over_Le: {$ref: "#/$defs/positive", description: "L/L_e of the one-dimensional model, -."}
              K_a_Pa: {$ref: "#/$defs/positive", description: "Bulk modulus of the air, Pa."}
              free_space_m: {$ref: "#/$defs/positive", description: "Free space for the water motion, m."}
              hole_d_m: {$ref: "#/$defs/positive", description: "Orifice-plate hole diameter, m."}
              hole_pitch_m: {$ref: "#/$defs/positive", description: "Hole pitch (square), m."}
              contraction_coeff: {$ref: "#/$defs/positive", description: "Contraction coefficient of a hole, -."}
          aref_levels_mg: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "Levels of Fig. 6, milli-g."}
          linearized_points_mg: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "Levels of the linearised markers on Fig. 6, milli-g."}
      simulation:
        type: object
        description: "Time-domain non-linear Monte Carlo behind Figs 4 and 6."
        additionalProperties: false
        required: [record_s, warmup_s, dt_per_period, n_samples, batch_size, seed, force_band_over_OmegaO, calibration, run_both_calibrations, max_sample_steps, dt_halving_check_samples, cases, optimisation_scans]
        properties:
          record_s: {$ref: "#/$defs/positive", description: "Recorded length per sample, s."}
          warmup_s: {$ref: "#/$defs/nonnegative", description: "Discarded start of each sample, s."}
          dt_per_period: {type: integer, minimum: 8, description: "Time steps per primary period."}
          n_samples: {type: integer, minimum: 2, description: "Samples per point (at least 2)."}
          batch_size: {type: integer, minimum: 1, description: "Samples per batch for the batch spread."}
          seed: {type: integer, minimum: 0, description: "Seed of the random force generator."}
          force_band_over_OmegaO: {type: array, items: {$ref: "#/$defs/nonnegative"}, minItems: 2, maxItems: 2, description: "Band [lo, hi] of the flat force PSD, in units of Omega_O."}
          calibration: {enum: [sample_max, gaussian], description: "Basis of the figures: sample_max (a_ref = mean 30-min peak without TMD) or gaussian (peak = g_p sigma)."}
          run_both_calibrations: {type: boolean, description: "Also run the other basis (needed for the claims table)."}
          max_sample_steps: {$ref: "#/$defs/positive", description: "Budget in sample-steps; a run with a larger estimate is refused before it starts."}
          dt_halving_check_samples: {type: integer, minimum: 2, description: "Samples of the time-step halving check."}
          cases:
            type: object
            description: "Simulated systems and dampers."
            additionalProperties: false
            required: [fig4, fig6]
            properties:
              fig4:
                description: "Fig. 4 case."
                type: object
                additionalProperties: false
                required: [system, dampers]
                properties:
                  system: {enum: [example_v2_250t, building_utube], description: "Primary system (a section of tuned_mass_dampers)."}
                  dampers:
                    type: array
                    minItems: 1
                    description: "Dampers to simulate."
                    items:
                      type: object
                      description: "One damper: type, tuning f and its parameter (zeta2, C or Fr)."
                      additionalProperties: false
                      required: [type, f]
                      properties:
                        type: {enum: [linear, V2, friction], description: "Damper law."}
                        f: {$ref: "#/$defs/positive", description: "Tuning ratio, -."}
                        zeta2: {$ref: "#/$defs/positive", description: "Linear damping ratio, - (linear only)."}
                        C: {$ref: "#/$defs/positive", description: "V^2 coefficient, N/(m/s)^2 (V2 only)."}
                        Fr: {$ref: "#/$defs/positive", description: "Friction force, N (friction only)."}
              fig6:
                description: "Fig. 6 case."
                type: object
                additionalProperties: false
                required: [system, dampers]
                properties:
                  system: {enum: [example_v2_250t, building_utube], description: "Primary system (a section of tuned_mass_dampers)."}
                  dampers:
                    type: array
                    minItems: 1
                    description: "Dampers to simulate."
                    items:
                      type: object
                      description: "One damper: type, tuning f and its parameter (zeta2, C or Fr)."
                      additionalProperties: false
                      required: [type, f]
                      properties:
                        type: {enum: [linear, V2, friction], description: "Damper law."}
                        f: {$ref: "#/$defs/positive", description: "Tuning ratio, -."}
                        zeta2: {$ref: "#/$defs/positive", description: "Linear damping ratio, - (linear only)."}
                        C: {$ref: "#/$defs/positive", description: "V^2 coefficient, N/(m/s)^2 (V2 only)."}
                        Fr: {$ref: "#/$defs/positive", description: "Friction force, N (friction only)."}
          optimisation_scans:
            type: object
            description: "Simulated scans of C (V^2) and F_r (friction) at one level."
            additionalProperties: false
            required: [fig4_C, fig6_C, fig6_Fr]
            properties:
              fig4_C:
                description: "C scan of the Fig. 4 V^2 damper, N/(m/s)^2."
                type: object
                additionalProperties: false
                required: [aref_mg, values]
                properties:
                  aref_mg: {$ref: "#/$defs/positive", description: "Level of the scan, milli-g."}
                  values: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "Scanned parameter values."}
              fig6_C:
                description: "C scan of the Fig. 6 V^2 damper, N/(m/s)^2."
                type: object
                additionalProperties: false
                required: [aref_mg, values]
                properties:
                  aref_mg: {$ref: "#/$defs/positive", description: "Level of the scan, milli-g."}
                  values: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "Scanned parameter values."}
              fig6_Fr:
                description: "F_r scan of the Fig. 6 friction damper, N."
                type: object
                additionalProperties: false
                required: [aref_mg, values]
                properties:
                  aref_mg: {$ref: "#/$defs/positive", description: "Level of the scan, milli-g."}
                  values: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "Scanned parameter values."}
  feeder_bowl:
    description: "Vibratory feeder bowl: torsional 1-DOF model and spring-plate search (source 004)"
    type: object
    additionalProperties: false
    required: [enabled, bowl, plates, configurations, excitation, air_damping, constraint, time_response, search, frf, assumed_not_from_source]
    properties:
      enabled: {type: boolean, description: "run this study"}
      bowl:
        description: "the bowl (rigid body rotating about its vertical axis)"
        type: object
        additionalProperties: false
        required: [mass_kg, radius_m, diameter_m, inertia_model]
        properties:
          mass_kg: {$ref: "#/$defs/positive", description: "bowl mass, kg"}
          radius_m: {$ref: "#/$defs/positive", description: "bowl radius = radius of the plate attachment, m"}
          diameter_m: {$ref: "#/$defs/positive", description: "bowl diameter, m (air-damping checks only)"}
          inertia_model: {enum: [solid_disc, thin_ring], description: "I_O = 0.5 m R^2 (solid_disc, source eq. 6) or m R^2 (thin_ring)"}
      plates:
        description: "the steel leaf-spring plates (all in parallel at the radius)"
        type: object
        additionalProperties: false
        required: [material, youngs_modulus_Pa, length_m, width_m, boundary_condition, types]
        properties:
          material: {type: string, description: "material name (label only; strengths are under assumed_not_from_source)"}
          youngs_modulus_Pa: {$ref: "#/$defs/positive", description: "Young's modulus, Pa"}
          length_m: {$ref: "#/$defs/positive", description: "free length of a plate, m"}
          width_m: {$ref: "#/$defs/positive", description: "plate width, m"}
          boundary_condition: {enum: [cantilever, fixed_guided], description: "cantilever k = 3EI/l^3 (source) or fixed_guided k = 12EI/l^3"}
          types:
            description: "the two plate sizes"
            type: object
            additionalProperties: false
            required: [thick, thin]
            properties:
              thick: {type: object, additionalProperties: false, required: [thickness_m, inventory], description: "thick plate (code t1)", properties: {thickness_m: {$ref: "#/$defs/positive", description: "plate thickness, m"}, inventory: {type: integer, minimum: 0, description: "plates in stock"}}}
              thin: {type: object, additionalProperties: false, required: [thickness_m, inventory], description: "thin plate (code t2)", properties: {thickness_m: {$ref: "#/$defs/positive", description: "plate thickness, m"}, inventory: {type: integer, minimum: 0, description: "plates in stock"}}}
      configurations:
        description: "the source's plate sets"
        type: object
        additionalProperties: false
        required: [original, one_removed, redesign]
        properties:
          original: {type: object, additionalProperties: false, required: [n_thick, n_thin], description: "original set before the redesign (Fig. 3)", properties: {n_thick: {type: integer, minimum: 0, description: "thick plates fitted"}, n_thin: {type: integer, minimum: 0, description: "thin plates fitted"}}}
          one_removed: {type: object, additionalProperties: false, required: [n_thick, n_thin], description: "first trial: one thick plate removed", properties: {n_thick: {type: integer, minimum: 0, description: "thick plates fitted"}, n_thin: {type: integer, minimum: 0, description: "thin plates fitted"}}}
          redesign: {type: object, additionalProperties: false, required: [n_thick, n_thin], description: "redesigned set of the code (Fig. 4)", properties: {n_thick: {type: integer, minimum: 0, description: "thick plates fitted"}, n_thin: {type: integer, minimum: 0, description: "thin plates fitted"}}}
      excitation:
        description: "harmonic electromagnet excitation"
        type: object
        additionalProperties: false
        required: [frequency_Hz, amplitude, amplitude_kind, forcing_waveform, plotted_waveform]
        properties:
          frequency_Hz: {$ref: "#/$defs/positive", description: "drive frequency, Hz"}
          amplitude: {$ref: "#/$defs/positive", description: "the source's F0: N m (moment) or N (force)"}
          amplitude_kind: {enum: [moment, force], description: "moment: M0 = amplitude (source code); force: M0 = amplitude * radius"}
          forcing_waveform: {enum: [cos, sin], description: "shape of the forcing (text: cos), for the start-up transient"}
          plotted_waveform: {enum: [sin, cos], description: "shape of the curve of Figs. 3/4 (code: sin)"}
      air_damping:
        description: "air damping (the source's only damping)"
        type: object
        additionalProperties: false
        required: [viscosity_Pa_s, d_m, h_m, l1_m, formula]
        properties:
          viscosity_Pa_s: {$ref: "#/$defs/positive", description: "air viscosity, Pa s"}
          d_m: {$ref: "#/$defs/positive", description: "code d, air around the bowl (horizontal), m"}
          h_m: {$ref: "#/$defs/positive", description: "code h, height of the bowl, m"}
          l1_m: {$ref: "#/$defs/positive", description: "code l1, air around the bowl (vertical), m (> h_m)"}
          formula: {enum: [source_code, couette, stokes_layer], description: "damping coefficient used in the model"}
      constraint:
        description: "the gap limit"
        type: object
        additionalProperties: false
        required: [theta_max_rad, applies_to, x_max_m_code]
        properties:
          theta_max_rad: {$ref: "#/$defs/positive", description: "allowed angular amplitude, rad"}
          applies_to: {enum: [steady_state_amplitude], description: "the amplitude the limit applies to"}
          x_max_m_code: {$ref: "#/$defs/positive", description: "the code's unused x 'max displacement', m (note only)"}
      time_response:
        description: "time grid of Figs. 3/4 and the start-up transient"
        type: object
        additionalProperties: false
        required: [t_start_s, t_step_s, n_points, startup_t_end_s]
        properties:
          t_start_s: {$ref: "#/$defs/nonnegative", description: "first time, s"}
          t_step_s: {$ref: "#/$defs/positive", description: "time step, s"}
          n_points: {type: integer, minimum: 2, description: "number of samples"}
          startup_t_end_s: {$ref: "#/$defs/positive", description: "end of the start-up transient, s"}
      search:
        description: "enumeration of the plate sets"
        type: object
        additionalProperties: false
        required: [n_thick, n_thin, objective, report_above_resonance, resonance_band_fraction]
        properties:
          n_thick: {type: array, minItems: 2, maxItems: 2, items: {type: integer, minimum: 0}, description: "[min, max] thick plates"}
          n_thin: {type: array, minItems: 2, maxItems: 2, items: {type: integer, minimum: 0}, description: "[min, max] thin plates"}
          objective: {enum: [max_theta_within_limit], description: "largest steady amplitude within the limit"}
          report_above_resonance: {type: boolean, description: "keep sets above resonance (flagged)"}
          resonance_band_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "flag sets with |f_n/f - 1| <= this, -"}
      frf:
        description: "frequency-response grid"
        type: object
        additionalProperties: false
        required: [f_min_Hz, f_max_Hz, n_points]
        properties:
          f_min_Hz: {$ref: "#/$defs/nonnegative", description: "lowest frequency, Hz"}
          f_max_Hz: {$ref: "#/$defs/positive", description: "highest frequency, Hz"}
          n_points: {type: integer, minimum: 2, description: "number of frequencies"}
      assumed_not_from_source:
        description: "values the source does not give (labelled assumed in every output)"
        type: object
        additionalProperties: false
        required: [yield_strength_Pa, ultimate_strength_Pa, endurance_limit_Pa, zeta_structural, zeta_frf, zeta_startup, air_density_kg_m3, thickness_tolerance_m, drive_frequency_alt_Hz, design_margin, robustness_step]
        properties:
          yield_strength_Pa: {$ref: "#/$defs/positive", description: "plate yield strength, Pa"}
          ultimate_strength_Pa: {$ref: "#/$defs/positive", description: "plate ultimate strength, Pa"}
          endurance_limit_Pa: {$ref: "#/$defs/positive", description: "fully reversed endurance limit, Pa"}
          zeta_structural:
            description: "structural damping ratios of the damped amplitudes, -"
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          zeta_frf: {type: number, minimum: 0, exclusiveMaximum: 1, description: "damping ratio of the second frequency-response curves, -"}
          zeta_startup:
            description: "damping ratios of the start-up transient, -"
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          air_density_kg_m3: {$ref: "#/$defs/positive", description: "air density, kg/m^3"}
          thickness_tolerance_m: {$ref: "#/$defs/positive", description: "plate thickness tolerance, m"}
          drive_frequency_alt_Hz: {$ref: "#/$defs/positive", description: "alternative drive frequency, Hz"}
          design_margin: {type: number, minimum: 0, exclusiveMaximum: 1, description: "required margin of the alternative choice, -"}
          robustness_step: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "relative input change of the tornado chart, -"}
  # <<< end of study sections >>>
