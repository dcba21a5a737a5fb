# JSON Schema (draft 2020-12) of config/config.yaml, validated when the workflow
# starts (workflow/rules/common.smk) and by `vibreport validate`.
# One top-level section per study, named by the study id. Every object sets
# additionalProperties: false, so a misspelt key is rejected with its path.
# vibreport's validator (vibreport.config) differs from plain JSON Schema in three
# ways: `type: integer` accepts an exact integral float and converts it (100.0 ->
# 100), `pattern` must match the whole text, and the extension keyword
# `strictlyDecreasing: true` asks for a strictly decreasing list. NaN and
# infinity are refused everywhere before the schema is applied.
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
  quick:
    type: boolean
    description: "quick build (config/quick.yaml): reduced sizes, marked on every page of the report"
  # Study sections, in the order of config/config.yaml. Add a section above this line.
  central_difference:
    description: "Central-difference integration of a forced, damped MDOF system (source 000)"
    type: object
    additionalProperties: false
    required: [enabled, system, load, initial_conditions, cases, checks, comparison_methods, sdof_car, budget]
    properties:
      enabled: {type: boolean, description: "run this study"}
      budget:
        description: "cost budget: a config whose estimate exceeds it is refused before anything runs (the message gives the estimate and the largest allowed value)"
        type: object
        additionalProperties: false
        required: [max_points]
        properties:
          max_points: {$ref: "#/$defs/positive", description: "largest estimated cost, points: time steps x DOF over all runs (cases, convergence, sweep, stability, single-DOF car)"}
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
            description: "time steps of the convergence study, s (error on [0, 1] s); at least 3, strictly decreasing"
            type: array
            minItems: 3
            strictlyDecreasing: true
            items: {$ref: "#/$defs/positive"}
          sweep_dt:
            description: "time steps of the dt sweep table, s (distinct)"
            type: array
            minItems: 1
            uniqueItems: true
            items: {$ref: "#/$defs/positive"}
          stability_dt:
            description: "time steps of the long stability runs, s (above the limit is allowed; distinct)"
            type: array
            minItems: 1
            uniqueItems: true
            items: {$ref: "#/$defs/positive"}
          stability_t_end: {$ref: "#/$defs/positive", description: "length of the stability runs, s"}
          steady_state_window:
            description: "[start, end] of the steady-state amplitude window, s; or auto: each run's window starts when its free part has decayed by 1e-6 (from the method's spectral radius) and spans 10 load periods"
            oneOf:
              - const: auto
              - type: array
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
            description: "damping ratios to show, - (distinct; at most 10: one curve each)"
            type: array
            minItems: 1
            maxItems: 10
            uniqueItems: true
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
            description: "central-difference time steps, s (at least 2, for the convergence order; strictly decreasing)"
            type: array
            minItems: 2
            strictlyDecreasing: true
            items: {$ref: "#/$defs/positive"}
          t_end: {$ref: "#/$defs/positive", description: "end time, s"}
  tuned_mass_dampers:
    type: object
    description: "Study tuned_mass_dampers (source 002): linear, V^2 and friction TMDs under random wind load."
    additionalProperties: false
    required: [enabled, constants, linear_charts, example_v2_250t, building_utube, simulation, budget]
    properties:
      enabled: {type: boolean, description: "Run this study."}
      budget:
        description: "cost budget: a config whose estimate exceeds it is refused before anything runs (the message gives the estimate and the largest allowed value)"
        type: object
        additionalProperties: false
        required: [max_points]
        properties:
          max_points: {$ref: "#/$defs/positive", description: "largest estimated cost, points: chart points of Figs 2 and 3 plus 2000 per optimum (the Monte Carlo has simulation.max_sample_steps)"}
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
              zeta2_values: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, maxItems: 10, description: "TMD damping ratios, one curve each (at most 10), -."}
          fig3:
            type: object
            description: "Fig. 3: zeta_e and R against zeta2 at f = 1/(1+mu)."
            additionalProperties: false
            required: [mu_values, zeta2_min, zeta2_max, n_zeta2, zeta2_axis]
            properties:
              mu_values: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, maxItems: 10, description: "Mass ratios, one curve each (at most 10), -."}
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
          mode_exponent: {oneOf: [{$ref: "#/$defs/nonnegative"}, {const: auto}], description: "beta of the mode shape (z/H)^beta, -; auto: the beta for which M_total/(2 beta + 1) = m/mu (a number must give that mass)."}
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
        required: [record_s, warmup_s, dt_per_period, n_samples, batch_size, seed, force_band_over_OmegaO, calibration, run_both_calibrations, max_sample_steps, dt_halving_check_samples, n_shards, cases, optimisation_scans]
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
          n_shards: {type: integer, minimum: 1, description: "Shard jobs per Monte Carlo task (case x damper or scan), each a batch of samples; results are identical for any value."}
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
                  system: {enum: [example_v2_250t], description: "Primary system: the Section 3 building (edit its section example_v2_250t)."}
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
                  system: {enum: [building_utube], description: "Primary system: the Section 4 building (edit its section building_utube)."}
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
    required: [enabled, bowl, plates, configurations, excitation, air_damping, constraint, time_response, search, frf, assumed_not_from_source, budget]
    properties:
      enabled: {type: boolean, description: "run this study"}
      budget:
        description: "cost budget: a config whose estimate exceeds it is refused before anything runs (the message gives the estimate and the largest allowed value)"
        type: object
        additionalProperties: false
        required: [max_points]
        properties:
          max_points: {$ref: "#/$defs/positive", description: "largest estimated cost, points: grid points: plate sets searched, frequency-response and time-grid points, start-up steps"}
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
          f_max_Hz:
            description: "highest frequency, Hz; auto: 1.25 x the largest of the drive, the alternative drive and the natural frequency of the stiffest set in the search"
            oneOf:
              - {$ref: "#/$defs/positive"}
              - const: auto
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
            description: "structural damping ratios of the damped amplitudes, - (at most 10: one curve each)"
            type: array
            minItems: 1
            maxItems: 10
            items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          zeta_frf: {type: number, minimum: 0, exclusiveMaximum: 1, description: "damping ratio of the second frequency-response curves, -"}
          zeta_startup:
            description: "damping ratios of the start-up transient, - (at most 4: one curve each)"
            type: array
            minItems: 1
            maxItems: 4
            items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          air_density_kg_m3: {$ref: "#/$defs/positive", description: "air density, kg/m^3"}
          thickness_tolerance_m: {$ref: "#/$defs/positive", description: "plate thickness tolerance, m"}
          drive_frequency_alt_Hz: {$ref: "#/$defs/positive", description: "alternative drive frequency, Hz"}
          design_margin: {type: number, minimum: 0, exclusiveMaximum: 1, description: "required margin of the alternative choice, -"}
          robustness_step: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "relative input change of the tornado chart, -"}
  vehicle_models:
    type: object
    additionalProperties: false
    required:
    - enabled
    - road
    - m1_sdof
    - m2a_pitch_bounce
    - m2b_quarter_car
    - m2c_forced_example
    - m3_seat
    - m4_rig
    - m5_roller
    - payload
    - budget
    properties:
      enabled:
        type: boolean
        description: run this study
      road:
        type: object
        additionalProperties: false
        required:
        - sine
        - bump
        - g
        - random
        properties:
          sine:
            type: object
            additionalProperties: false
            required:
            - amplitude
            - wavelength
            - source_rate_constant
            - speed_limit_km_h
            - speeds_km_h
            - time_history_speeds_km_h
            - time_history_t_end
            - time_history_dt
            properties:
              amplitude:
                type: number
                description: 'Q1 iii: y(t) = (0.01 m) sin(w_b t) [m; source]'
              wavelength:
                type: number
                description: 'back-solved from the printed 0.2909 = 2 pi 1000/(3600 lambda): lambda = 5.9998 m [m; inferred]'
              source_rate_constant:
                type: number
                description: Q1 iii '0.2909 v rad/s'; audited, not used as input [rad/s per km/h; source]
              speed_limit_km_h:
                type: number
                description: 'Q1 iii: town speed limit 50 kph [km/h; source]'
              speeds_km_h:
                type: array
                minItems: 1
                items:
                  type: number
                description: grid of the speed sweep; 0 and 50 km/h are the source's [km/h; assumed]
              time_history_speeds_km_h:
                type: array
                minItems: 1
                items:
                  type: number
                description: speeds of the quarter-car time histories [km/h; assumed]
              time_history_t_end:
                type: number
                description: length of the time histories [s; assumed]
              time_history_dt:
                type: number
                description: output step of the time histories [s; assumed]
          bump:
            type: object
            additionalProperties: false
            required:
            - tyre_damping_sensitivity
            - shape
            - height
            - length
            - speeds_km_h
            - t_end
            - dt
            properties:
              shape:
                type: string
                enum:
                - one_minus_cosine
                description: the source only says the road 'may not be very smooth' [-; assumed]
              height:
                type: number
                description: 1 - cos bump height [m; assumed]
              length:
                type: number
                description: 1 - cos bump length [m; assumed]
              speeds_km_h:
                type: array
                minItems: 1
                items:
                  type: number
                description: bump crossing speeds [km/h; assumed]
              t_end:
                type: number
                description: record length after the bump starts [s; assumed]
              dt:
                type: number
                description: output step of the bump responses [s; assumed]
              tyre_damping_sensitivity:
                type: number
                description: tyre damping added to c1 for the sensitivity of the lift-off margin [N s/m; assumed]
          g:
            type: number
            description: standard gravity, for the static tyre load [m/s^2; assumed]
          random:
            type: object
            additionalProperties: false
            required:
            - classes
            - speeds_km_h
            - f_min_Hz
            - f_max_Hz
            - mode_margin
            - spatial_band_cyc_m
            - tyre_contact_length
            - convergence_rel_tol
            - travel_limit_m
            - waviness
            - n_psd_points
            - realisation
            properties:
              classes:
                type: array
                minItems: 1
                uniqueItems: true
                items:
                  type: string
                  enum:
                  - A
                  - B
                  - C
                  - D
                  - E
                  - F
                  - G
                  - H
                description: A/B = 'good road', C/D = 'not so good' (source Q2 v, Q3 v name no class) [ISO 8608 class; assumed]
              speeds_km_h:
                type: array
                minItems: 1
                items:
                  type: number
                description: speeds of the random-road runs [km/h; assumed]
              f_min_Hz:
                oneOf:
                - type: number
                - const: auto
                description: lower end of the integration band, or auto = lowest natural frequency / mode_margin [Hz; assumed]
              f_max_Hz:
                oneOf:
                - type: number
                - const: auto
                description: upper end of the integration band, or auto = highest natural frequency x mode_margin [Hz; assumed]
              mode_margin:
                type: number
                description: factor by which the auto band reaches beyond the lowest and highest mode [-; assumed]
              spatial_band_cyc_m:
                type: array
                minItems: 2
                maxItems: 2
                items:
                  type: number
                description: ISO 8608 spatial range [n_min, n_max]; the band is clipped to v n_min .. v n_max [cycle/m; assumed]
              tyre_contact_length:
                type: number
                description: tyre envelopment, the road averaged over a contact patch of this length (0 = point contact) [m; assumed]
              travel_limit_m:
                type: number
                description: suspension travel to the bump stop, for the probability of reaching it [m; assumed]
              convergence_rel_tol:
                type: number
                description: a ride value is converged if halving the lower or doubling the upper band limit changes it by less [-; assumed]
              waviness:
                type: number
                description: ISO 8608 waviness w = 2 [-; assumed]
              n_psd_points:
                type: integer
                minimum: 0
                description: grid of the PSD figures (the r.m.s. values use adaptive quadrature) [frequencies; assumed]
              realisation:
                type: object
                additionalProperties: false
                required:
                - road_class
                - speed_km_h
                - duration
                - fs_Hz
                - seed
                properties:
                  road_class:
                    type: string
                    enum:
                    - A
                    - B
                    - C
                    - D
                    - E
                    - F
                    - G
                    - H
                    description: 'time-domain cross-check: class, speed (km/h), duration (s), sampling rate (Hz), seed [-; assumed]'
                  speed_km_h:
                    type: number
                    description: 'time-domain cross-check: class, speed (km/h), duration (s), sampling rate (Hz), seed [-; assumed]'
                  duration:
                    type: number
                    description: 'time-domain cross-check: class, speed (km/h), duration (s), sampling rate (Hz), seed [-; assumed]'
                  fs_Hz:
                    type: number
                    description: 'time-domain cross-check: class, speed (km/h), duration (s), sampling rate (Hz), seed [-; assumed]'
                  seed:
                    type: integer
                    minimum: 0
                    description: 'time-domain cross-check: class, speed (km/h), duration (s), sampling rate (Hz), seed [-; assumed]'
      m1_sdof:
        type: object
        additionalProperties: false
        required:
        - cases
        - free_vibration
        - step
        - bode
        - ratio_plots
        properties:
          cases:
            type: object
            additionalProperties: false
            required:
            - source
            - plausible_quarter
            properties:
              source:
                type: object
                additionalProperties: false
                required:
                - m
                - k
                - c
                properties:
                  m:
                    type: number
                    description: Q1 MATLAB m = 25e3 ('25 tonnes'), k = 25e3, c = 16000; implausible for a Jeep [kg, N/m, N s/m; source]
                  k:
                    type: number
                    description: Q1 MATLAB m = 25e3 ('25 tonnes'), k = 25e3, c = 16000; implausible for a Jeep [kg, N/m, N s/m; source]
                  c:
                    type: number
                    description: Q1 MATLAB m = 25e3 ('25 tonnes'), k = 25e3, c = 16000; implausible for a Jeep [kg, N/m, N s/m; source]
              plausible_quarter:
                type: object
                additionalProperties: false
                required:
                - m
                - k
                - c
                properties:
                  m:
                    type: number
                    description: 'quarter-car body: m = 500 kg, k = ride rate of m2b (29.2 kN/m), c = 2.5 kN s/m [kg, N/m, N s/m; assumed]'
                  k:
                    type: number
                    description: 'quarter-car body: m = 500 kg, k = ride rate of m2b (29.2 kN/m), c = 2.5 kN s/m [kg, N/m, N s/m; assumed]'
                  c:
                    type: number
                    description: 'quarter-car body: m = 500 kg, k = ride rate of m2b (29.2 kN/m), c = 2.5 kN s/m [kg, N/m, N s/m; assumed]'
          free_vibration:
            type: object
            additionalProperties: false
            required:
            - u0
            - v0
            - zetas
            - t_end
            - n_points
            properties:
              u0:
                type: number
                description: initial conditions, damping ratios (0.32 = source case), record [m, m/s, -, s, samples; assumed]
              v0:
                type: number
                description: initial conditions, damping ratios (0.32 = source case), record [m, m/s, -, s, samples; assumed]
              zetas:
                type: array
                minItems: 1
                items:
                  type: number
                description: initial conditions, damping ratios (0.32 = source case), record [m, m/s, -, s, samples; assumed]
              t_end:
                type: number
                description: initial conditions, damping ratios (0.32 = source case), record [m, m/s, -, s, samples; assumed]
              n_points:
                type: integer
                minimum: 0
                description: initial conditions, damping ratios (0.32 = source case), record [m, m/s, -, s, samples; assumed]
          step:
            type: object
            additionalProperties: false
            required:
            - t_end
            - n_points
            properties:
              t_end:
                type: number
                description: step record (the source's step() picks its own) [s, samples; assumed]
              n_points:
                type: integer
                minimum: 0
                description: step record (the source's step() picks its own) [s, samples; assumed]
          bode:
            type: object
            additionalProperties: false
            required:
            - w_min
            - w_max
            - n_points
            properties:
              w_min:
                type: number
                description: Bode frequency grid [rad/s, rad/s, samples; assumed]
              w_max:
                type: number
                description: Bode frequency grid [rad/s, rad/s, samples; assumed]
              n_points:
                type: integer
                minimum: 0
                description: Bode frequency grid [rad/s, rad/s, samples; assumed]
          ratio_plots:
            type: object
            additionalProperties: false
            required:
            - r_max
            - zetas
            - zeta0_clip
            - n_points
            properties:
              r_max:
                type: number
                description: 'magnification and transmissibility plots: r range, damping ratios, clip, samples [-; assumed]'
              zetas:
                type: array
                minItems: 1
                items:
                  type: number
                description: 'magnification and transmissibility plots: r range, damping ratios, clip, samples [-; assumed]'
              zeta0_clip:
                type: number
                description: 'magnification and transmissibility plots: r range, damping ratios, clip, samples [-; assumed]'
              n_points:
                type: integer
                minimum: 0
                description: 'magnification and transmissibility plots: r range, damping ratios, clip, samples [-; assumed]'
      m2a_pitch_bounce:
        type: object
        additionalProperties: false
        required:
        - m
        - J
        - wheelbase
        - l_f
        - k_f
        - k_r
        - c_f
        - c_r
        - c_f_road
        - c_r_road
        - seat_x_behind_cg
        - seat_height_above_cg
        properties:
          m:
            type: number
            description: sprung mass, WK2-generation Grand Cherokee-like (source gives symbols only) [kg; assumed]
          J:
            type: number
            description: 'pitch inertia: r_y = 1.449 m, dynamic index 0.99 [kg m^2; assumed]'
          wheelbase:
            type: number
            description: WK2 wheelbase [m; assumed]
          l_f:
            type: number
            description: CG to front axle (source symbol b); l_r = wheelbase - l_f (source symbol c) [m; assumed]
          k_f:
            type: number
            description: front axle ride rate (2 x the m2b corner ride rate) [N/m; assumed]
          k_r:
            type: number
            description: rear axle ride rate, rear about 10 % higher in frequency ('flat ride') [N/m; assumed]
          c_f:
            type: number
            description: the source's pitch-bounce model is undamped [N s/m; source]
          c_r:
            type: number
            description: the source's pitch-bounce model is undamped [N s/m; source]
          c_f_road:
            type: number
            description: front axle damping used only for the road runs (2 x m2b c2) [N s/m; assumed]
          c_r_road:
            type: number
            description: rear axle damping used only for the road runs (2 x m2b c2) [N s/m; assumed]
          seat_x_behind_cg:
            type: number
            description: driver's seat behind the CG, for the seat-point ISO 2631-1 a_v [m; assumed]
          seat_height_above_cg:
            type: number
            description: seat surface above the CG (pitch gives fore-aft motion there) [m; assumed]
      m2b_quarter_car:
        type: object
        additionalProperties: false
        required:
        - carpet
        - m1
        - m2
        - k1
        - k2
        - c1
        - c2
        - k3
        - source_sweep
        properties:
          m1:
            type: number
            description: unsprung mass [kg; assumed]
          m2:
            type: number
            description: sprung mass, quarter of 2000 kg [kg; assumed]
          k1:
            type: number
            description: tyre stiffness from the printed -3.0976e10 = -(1.76e5)^2 (source-method audit) [N/m; inferred]
          k2:
            type: number
            description: suspension stiffness [N/m; assumed]
          c1:
            type: number
            description: tyre damping [N s/m; assumed]
          c2:
            type: number
            description: suspension damping [N s/m; assumed]
          k3:
            type: number
            description: k3 of the source's undamped X1/F1; 0 for a quarter car [N/m; source]
          carpet:
            type: object
            additionalProperties: false
            required: [k2_factors, c2_factors]
            properties:
              k2_factors:
                type: array
                minItems: 1
                items:
                  type: number
                description: factors on k2 of the ride/handling carpet [-; assumed]
              c2_factors:
                type: array
                minItems: 1
                items:
                  type: number
                description: factors on c2 of the ride/handling carpet [-; assumed]
          source_sweep:
            type: object
            additionalProperties: false
            required:
            - values
            - quantity
            - unit
            properties:
              values:
                type: array
                minItems: 1
                items:
                  type: number
                description: 'Q2 v: ''0.5 to 0.75 in steps of 0.05'' [Hz or rad/s; source]'
              quantity:
                type: string
                enum:
                - input_frequency
                description: the swept quantity is not stated; read as the input frequency [-; assumed]
              unit:
                type: string
                enum:
                - Hz
                - rad/s
                description: the unit is not stated [-; assumed]
      m2c_forced_example:
        type: object
        additionalProperties: false
        required:
        - k
        - m
        - omega
        - c
        - f0
        properties:
          k:
            type: number
            description: Q2 v '50k' [N/m; source]
          m:
            type: number
            description: Q2 v '1000' [kg; source]
          omega:
            type: number
            description: Q2 v '125.6' (about 2 pi 20 Hz) [rad/s; source]
          c:
            type: number
            description: Q2 v 'where there is no damping' [N s/m; source]
          f0:
            type: number
            description: 'from f_T = 7.946 N: f0 = 7.946 x 1.5725e7 / 5e4 = 2499 N; not printed [N; inferred]'
      m3_seat:
        type: object
        additionalProperties: false
        required:
        - m1
        - m2
        - m3
        - k1
        - k2_cases
        - k3
        - c1
        - c2
        - c3
        properties:
          m1:
            type: number
            description: Q3 table, unsprung mass 49.8 kg [kg; source]
          m2:
            type: number
            description: the source omits the sprung mass; 466.5 kg as in quarter-car benchmark papers [kg; assumed]
          m3:
            type: number
            description: Q3 table, driver seat mass 90 kg [kg; source]
          k1:
            type: number
            description: Q3 table, tyre stiffness 135 kN/m [N/m; source]
          k2_cases:
            type: array
            minItems: 1
            items:
              type: number
            description: Q3 table, 5.7 / 11.5 / 2.85 kN/m [N/m; source]
          k3:
            type: number
            description: printed '15' without unit; kN/m like rows 1 and 3 [N/m; inferred]
          c1:
            type: number
            description: printed '1.4' without unit; read as kN s/m [N s/m; inferred]
          c2:
            type: number
            description: suspension damping missing in the source (benchmark value) [N s/m; assumed]
          c3:
            type: number
            description: seat damping missing in the source (seat zeta about 0.22) [N s/m; assumed]
      m4_rig:
        type: object
        additionalProperties: false
        required:
        - tracking_band_Hz
        - tracking_tolerance
        - M_s_max
        - overshoot_limit_pct
        - gain_scan_factors
        - m
        - k
        - c
        - kp
        - ki
        - kd
        - plant_form
        - t_end
        - dt
        - t_end_long
        - metrics_dt
        - long_n_points
        - reference_step
        - stroke_for_force_report
        - force_report_frequencies_Hz
        - derivative_filter_N
        - actuator_lag_tau
        - actuator_lag_tau_sensitivity
        - metrics
        - gain_sets
        properties:
          m:
            type: number
            description: Q4 m_combined = 110 [kg; source]
          k:
            type: number
            description: Q4 k = 5.5e3 [N/m; source]
          c:
            type: number
            description: Q4 c = 1.1e3 [N s/m; source]
          kp:
            type: number
            description: Q4 kp = 350 (acts on the mass-normalised plant in the source's code) [(N/kg)/m; source]
          ki:
            type: number
            description: Q4 ki = 300 [(N/kg)/(m s); source]
          kd:
            type: number
            description: Q4 kd = 50 [(N/kg) s/m; source]
          plant_form:
            type: string
            enum:
            - source_mass_normalised
            - physical
            description: source_mass_normalised = the source's sys = 1/(s^2 + (c/m) s + k/m); physical = gains on 1/(m s^2 + c s + k) [-; assumed]
          t_end:
            type: number
            description: Q4 t = 0:0.01:2 [s; source]
          dt:
            type: number
            description: Q4 t = 0:0.01:2 [s; source]
          t_end_long:
            type: number
            description: record that shows the settling beyond 2 s [s; assumed]
          metrics_dt:
            type: number
            description: time step of the step-metric records [s; assumed]
          long_n_points:
            type: integer
            minimum: 0
            description: samples of the records of slow loops (horizon from the slowest pole) [samples; assumed]
          reference_step:
            type: number
            description: 'MATLAB step(): unit step [m; source]'
          stroke_for_force_report:
            type: number
            description: the source states no required stroke [m; assumed]
          force_report_frequencies_Hz:
            type: array
            minItems: 1
            items:
              type: number
            description: the source states no test frequency [Hz; assumed]
          derivative_filter_N:
            type: number
            description: derivative filter kd s/(s/N + 1) for the force report [rad/s; assumed]
          actuator_lag_tau:
            type: number
            description: actuator lag 1/(tau s + 1), only for the ultimate-cycle ZN variant [s; assumed]
          actuator_lag_tau_sensitivity:
            type: array
            minItems: 1
            items:
              type: number
            description: further lags for the ultimate-gain sensitivity [s; assumed]
          metrics:
            type: object
            additionalProperties: false
            required:
            - rise
            - settle_band
            properties:
              rise:
                type: array
                minItems: 1
                items:
                  type: number
                description: rise-time limits and settling band (python-control step_info defaults) [-; assumed]
              settle_band:
                type: number
                description: rise-time limits and settling band (python-control step_info defaults) [-; assumed]
          tracking_band_Hz:
            type: array
            minItems: 2
            maxItems: 2
            items:
              type: number
            description: test band of the rig, where |T| and the phase are judged [Hz; assumed]
          tracking_tolerance:
            type: number
            description: largest amplitude error | |T| - 1 | accepted over the test band [-; assumed]
          M_s_max:
            type: number
            description: largest sensitivity peak M_s accepted (loop with the actuator lag) [-; assumed]
          overshoot_limit_pct:
            type: number
            description: largest step overshoot a rig accepts [%; assumed]
          gain_scan_factors:
            type: array
            minItems: 1
            items:
              type: number
            description: factors applied to all three source gains in the tracking/M_s scan [-; assumed]
          gain_sets:
            type: array
            items:
              type: object
              additionalProperties: false
              required:
              - id
              - kp
              - ki
              - kd
              properties:
                id:
                  type: string
                  pattern: ^[a-z][a-z0-9_]{0,39}$
                kp:
                  type: number
                ki:
                  type: number
                kd:
                  type: number
            description: extra gain rows; the default is an unstable example (ki too large) [-; assumed]
      m5_roller:
        type: object
        additionalProperties: false
        required:
        - m1
        - m2
        - k1
        - k2
        - c1
        - c2
        - J0
        - d
        - d_sensitivity
        - variants
        - step_t_end
        - step_n_points
        - plausible_zetas
        properties:
          m1:
            type: number
            description: Q5 m1 = 35 [kg; source]
          m2:
            type: number
            description: Q5 m2 = 15 [kg; source]
          k1:
            type: number
            description: Q5 k1 = 5500 [N/m; source]
          k2:
            type: number
            description: Q5 k2 = 768 [N/m; source]
          c1:
            type: number
            description: Q5 c1 = 13500; about 24 x critical, possible unit error (not corrected) [N s/m; source]
          c2:
            type: number
            description: Q5 c2 = 15670 [N s/m; source]
          J0:
            type: number
            description: Q5 J = 0.1 [kg m^2; source]
          d:
            type: number
            description: pulley diameter missing; the code puts c1 + c2 where d^2 belongs [m; assumed]
          d_sensitivity:
            type: array
            minItems: 1
            items:
              type: number
            description: pulley diameters of the sensitivity table [m; assumed]
          variants:
            type: array
            items:
              type: string
              enum:
              - source_as_coded
              - corrected
            description: source_as_coded (the MATLAB) and corrected; both always run [-; source]
          step_t_end:
            type: number
            description: step record [s; assumed]
          step_n_points:
            type: integer
            minimum: 0
            description: step record [samples; assumed]
          plausible_zetas:
            type: array
            minItems: 1
            items:
              type: number
            description: damping ratios of the variant with c1 + c2 rescaled to plausible values [-; assumed]
      payload:
        type: object
        additionalProperties: false
        required:
        - sprung_mass_factors
        - seat_masses
        - road_class
        - speed_km_h
        properties:
          sprung_mass_factors:
            type: array
            minItems: 1
            items:
              type: number
            description: factors on the sprung mass of m2b and m3 (the source's payload table is empty) [-; assumed]
          seat_masses:
            type: array
            minItems: 1
            items:
              type: number
            description: driver + seat masses of m3 [kg; assumed]
          road_class:
            type: string
            enum:
            - A
            - B
            - C
            - D
            - E
            - F
            - G
            - H
            description: road of the payload comfort runs [ISO 8608 class; assumed]
          speed_km_h:
            type: number
            description: speed of the payload comfort runs [km/h; assumed]
      budget:
        type: object
        additionalProperties: false
        required:
        - max_time_samples
        - max_frequency_points
        - max_realisation_samples
        properties:
          max_time_samples:
            type: number
            description: refuse a config whose estimated time samples exceed this [samples; assumed]
          max_frequency_points:
            type: number
            description: refuse a config whose estimated frequency points exceed this [frequencies; assumed]
          max_realisation_samples:
            type: number
            description: refuse a config whose realisation samples exceed this [samples; assumed]
    description: Vehicle ride models M1-M5 and a PID test rig (source 003)
  bump_loads_and_sizing:
    description: "Bump loads, strut force, spring, piston rod and non-linear damper of a two-wheeler rear suspension (source 001, 3.6 and 3.8)"
    type: object
    additionalProperties: false
    required: [enabled, constants, vehicle, sudden_bump, gradual_bump, strut, spring, rod, damper, cfd, sensitivity, quarter_car, requirements, spring_search, assumed_not_from_source, budget]
    properties:
      enabled: {type: boolean, description: "run this study"}
      constants:
        description: "constants"
        type: object
        additionalProperties: false
        required: [g_m_s2, source_g_effective_m_s2]
        properties:
          g_m_s2: {$ref: "#/$defs/positive", description: "printed 9.81 (3.6) (m/s^2; source)"}
          source_g_effective_m_s2: {$ref: "#/$defs/positive", description: "g = 10 reproduces the printed 2060 N and 206 kg (used by the as_source column) (m/s^2; inferred)"}
      vehicle:
        description: "vehicle"
        type: object
        additionalProperties: false
        required: [mass_vehicle_kg, mass_rider_kg, mass_pillion_kg, rear_share_vehicle_and_rider, rear_share_pillion, source_static_rear_load_N, source_mass_kg, wheel_diameter_m, source_wheel_radius_gradual_m]
        properties:
          mass_vehicle_kg: {$ref: "#/$defs/positive", description: "3.6 (kg; source)"}
          mass_rider_kg: {$ref: "#/$defs/nonnegative", description: "3.6 (kg; source)"}
          mass_pillion_kg: {$ref: "#/$defs/nonnegative", description: "3.6 (kg; source)"}
          rear_share_vehicle_and_rider: {$ref: "#/$defs/positive", description: "3.6: half of vehicle + rider on the rear wheel (-; source)"}
          rear_share_pillion: {$ref: "#/$defs/nonnegative", description: "3.6: pillion fully on the rear wheel (-; source)"}
          source_static_rear_load_N: {$ref: "#/$defs/positive", description: "printed 2060 N (as_source and textbook columns downstream) (N; source)"}
          source_mass_kg: {$ref: "#/$defs/positive", description: "printed 206 kg in 3.8.4 (kg; source)"}
          wheel_diameter_m: {$ref: "#/$defs/positive", description: "17 in = 431.8 mm (3.6) (m; source)"}
          source_wheel_radius_gradual_m: {$ref: "#/$defs/positive", description: "r rounded to 0.216 m in the gradual case (3.6.1) (m; source)"}
      sudden_bump:
        description: "sudden_bump"
        type: object
        additionalProperties: false
        required: [speed_m_s, edge_height_m, contact_time_s, source_hub_velocity_m_s]
        properties:
          speed_m_s: {$ref: "#/$defs/positive", description: "45 km/h (3.6.1) (m/s; source)"}
          edge_height_m: {$ref: "#/$defs/positive", description: "127 mm square edge (3.6.1) (m; source)"}
          contact_time_s: {$ref: "#/$defs/positive", description: "6 ms (3.6.1) (s; source)"}
          source_hub_velocity_m_s: {$ref: "#/$defs/positive", description: "printed 8.45 m/s (computed 8.5354) (m/s; source)"}
      gradual_bump:
        description: "gradual_bump"
        type: object
        additionalProperties: false
        required: [width_m, height_m, source_theta_rad, source_height_factor, irc_advisory_speed_m_s]
        properties:
          width_m: {$ref: "#/$defs/positive", description: "IRC:99 hump 3.7 m (3.6.1) (m; source)"}
          height_m: {$ref: "#/$defs/positive", description: "0.10 m (3.6.1) (m; source)"}
          source_theta_rad: {$ref: "#/$defs/positive", description: "pi/2 in the source's cam formula (rad; source)"}
          source_height_factor: {$ref: "#/$defs/positive", description: "the source uses h where its printed formula has h/2 (1.0 reproduces 1339.57) (-; inferred)"}
          irc_advisory_speed_m_s: {$ref: "#/$defs/positive", description: "IRC:99 advisory crossing speed 25 km/h (extension only, not from the source) (m/s; assumed)"}
      strut:
        description: "strut"
        type: object
        additionalProperties: false
        required: [horizontal_offset_A_m, length_B_m, source_angle_from_vertical_rad, source_resolution]
        properties:
          horizontal_offset_A_m: {$ref: "#/$defs/nonnegative", description: "10 cm 'horizontal length from hinge' (3.6.2) (m; source)"}
          length_B_m: {$ref: "#/$defs/positive", description: "30 cm (3.6.2) (m; source)"}
          source_angle_from_vertical_rad: {$ref: "#/$defs/positive", description: "'90 - 70 = 20 deg' (3.6.2) (rad; source)"}
          source_resolution: {enum: ["sin", "cos"], description: "F_v/sin(20 deg) reproduces 180.3 kN; textbook cos (-; inferred)"}
      spring:
        description: "spring"
        type: object
        additionalProperties: false
        required: [law_exponent_m, k3_N_per_m3, wire_diameter_m, shear_modulus_Pa, active_turns, load_steps, P_min_N, P_max_N, static_check, fatigue_check, strength_slip_factor, corrected_spring_index]
        properties:
          law_exponent_m: {$ref: "#/$defs/positive", description: "m = 3 chosen in section 3.7 (-; source)"}
          k3_N_per_m3: {$ref: "#/$defs/positive", description: "printed 'k = 1000 N/mm', read as 1000 N/mm^3 (confirmed by the five diameters) (N/m^3; inferred)"}
          wire_diameter_m: {$ref: "#/$defs/positive", description: "SWG 7/0, 12.7 mm (3.6.5) (m; source)"}
          shear_modulus_Pa: {$ref: "#/$defs/positive", description: "Inconel X-750, 82 700 MPa (Pa; source)"}
          active_turns: {type: integer, minimum: 1, description: "N = 5 reproduces the five diameters (-; inferred)"}
          load_steps: {type: integer, minimum: 1, description: "linspace(P_min, P_max, 5) reproduces the five diameters (-; inferred)"}
          P_min_N: {$ref: "#/$defs/positive", description: "the static load 2060 N as the lowest load level (N; inferred)"}
          P_max_N: {$ref: "#/$defs/positive", description: "the printed 180.3 kN (as_source and textbook columns) (N; source)"}
          static_check:
            description: "static_check"
            type: object
            additionalProperties: false
            required: [source_D_m, source_wahl_factor, source_shear_strength_Pa]
            properties:
              source_D_m: {$ref: "#/$defs/positive", description: "D = 11.9 mm in the static check (m; source)"}
              source_wahl_factor: {$ref: "#/$defs/positive", description: "'maximum Wahl factor' 10 (-; source)"}
              source_shear_strength_Pa: {$ref: "#/$defs/positive", description: "printed 793 000 MPa (x1000 slip) (Pa; source)"}
          fatigue_check:
            description: "fatigue_check"
            type: object
            additionalProperties: false
            required: [source_c_min, source_c_max, source_Ks, source_K, source_Sse_Pa, source_Ssy_Pa, source_halve_Sse]
            properties:
              source_c_min: {$ref: "#/$defs/positive", description: "printed 1.5565 (origin unknown) (-; source)"}
              source_c_max: {$ref: "#/$defs/positive", description: "printed 2.9484 (origin unknown) (-; source)"}
              source_Ks: {$ref: "#/$defs/positive", description: "printed 1.32 (-; source)"}
              source_K: {$ref: "#/$defs/positive", description: "printed 2.743 (-; source)"}
              source_Sse_Pa: {$ref: "#/$defs/positive", description: "printed 79 300 MPa (x1000 slip) (Pa; source)"}
              source_Ssy_Pa: {$ref: "#/$defs/positive", description: "printed 1 110 200 MPa (x1000 slip) (Pa; source)"}
              source_halve_Sse: {type: boolean, description: "S_se not halved reproduces f_s = 7.2 (textbook: halved) (-; inferred)"}
          strength_slip_factor: {$ref: "#/$defs/positive", description: "the printed strengths are 1000 times plausible values in MPa (-; inferred)"}
          corrected_spring_index: {$ref: "#/$defs/positive", description: "index of the corrected chain's spring (mid-range of 4..12; not from the source) (-; assumed)"}
      rod:
        description: "rod"
        type: object
        additionalProperties: false
        required: [end_constant_C, youngs_modulus_Pa, effective_length_m, safety_factor, adopted_diameter_m, allowable_stress_Pa]
        properties:
          end_constant_C: {$ref: "#/$defs/positive", description: "'fixed and sliding end' C = 2 (exact 2.046) (-; source)"}
          youngs_modulus_Pa: {$ref: "#/$defs/positive", description: "CoCr alloy 258 GPa (Pa; source)"}
          effective_length_m: {$ref: "#/$defs/positive", description: "100 mm (m; source)"}
          safety_factor: {$ref: "#/$defs/positive", description: "1.5 (-; source)"}
          adopted_diameter_m: {$ref: "#/$defs/positive", description: "10 mm adopted (m; source)"}
          allowable_stress_Pa: {$ref: "#/$defs/positive", description: "direct-stress allowable of the rod (not from the source) (Pa; assumed)"}
      damper:
        description: "damper"
        type: object
        additionalProperties: false
        required: [V_max_m_s, exponent_n, stroke_m, initial_velocity_m_s, source_quadratic_coefficient, levels, source_stroke_law, source_valve_anchor, piston_radius_m, rod_diameter_m, oil_density_kg_m3, discharge_coefficient_Cq, pressure_limit_Pa]
        properties:
          V_max_m_s: {$ref: "#/$defs/positive", description: "2 m/s (3.8.2) (m/s; source)"}
          exponent_n: {$ref: "#/$defs/positive", description: "n = 0.8 (-; source)"}
          stroke_m: {$ref: "#/$defs/positive", description: "0.1 m (3.8.4) (m; source)"}
          initial_velocity_m_s: {$ref: "#/$defs/positive", description: "u = 2 m/s (3.8.4) (m/s; source)"}
          source_quadratic_coefficient: {$ref: "#/$defs/positive", description: "printed 431.621 (eq. 3.27) (s^-2; source)"}
          levels: {type: integer, minimum: 1, description: "ten force levels F_max (1 - i/10) reproduce Tables 3.1 and 3.3 (-; inferred)"}
          source_stroke_law: {type: object, additionalProperties: false, required: [coefficient_m, power], description: "s_i = 0.8 mm i^2 matches Table 3.1 to 0.09 % (m, -; inferred)", properties: {coefficient_m: {$ref: "#/$defs/positive", description: "coefficient_m"}, power: {$ref: "#/$defs/positive", description: "power"}}}
          source_valve_anchor: {type: object, additionalProperties: false, required: [D0_m, V0_m_s], description: "K_v anchored at the first row of Table 3.1 (2.36 mm at 2 m/s) (m, m/s; inferred)", properties: {D0_m: {$ref: "#/$defs/positive", description: "D0_m"}, V0_m_s: {$ref: "#/$defs/positive", description: "V0_m_s"}}}
          piston_radius_m: {$ref: "#/$defs/positive", description: "15 mm (3.8.7) (m; source)"}
          rod_diameter_m: {$ref: "#/$defs/positive", description: "10 mm (m; source)"}
          oil_density_kg_m3: {$ref: "#/$defs/positive", description: "Table 3.2 lost in the OCR; typical fork oil (kg/m^3; assumed)"}
          pressure_limit_Pa: {$ref: "#/$defs/positive", description: "practical damper pressure limit (Pa; assumed)"}
          discharge_coefficient_Cq: {$ref: "#/$defs/positive", description: "ideal orifice 1.0 (0.6-0.8 realistic) (-; assumed)"}
      cfd:
        description: "cfd"
        type: object
        additionalProperties: false
        required: [p_before_Pa, p_after_Pa, velocity_m_s, force_N, fit, bootstrap_samples, seed]
        properties:
          p_before_Pa: {$ref: "#/$defs/positive", description: "probe pressure 4.34e7 Pa (3.8.7) (Pa; source)"}
          p_after_Pa: {$ref: "#/$defs/positive", description: "probe pressure 2.87e6 Pa (Pa; source)"}
          velocity_m_s: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "Table 3.3 CFD velocities (m/s; source)"}
          force_N: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "Table 3.3 CFD forces (N; source)"}
          fit: {enum: ["loglog_ols_free_exponent", "ls_fixed_exponent", "geometric_mean_fixed_exponent"], description: "log-log OLS with a free exponent reproduces C_f = 0.764227 (-; inferred)"}
          bootstrap_samples: {type: integer, minimum: 1, description: "resamples of the C_f uncertainty (extension) (-; assumed)"}
          seed: {type: integer, minimum: 0, description: "RNG seed of the bootstrap (-; assumed)"}
      sensitivity:
        description: "sensitivity"
        type: object
        additionalProperties: false
        required: [speeds_m_s, bump_heights_m, edge_heights_m]
        properties:
          speeds_m_s: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "20, 30, 40, 45, 50, 60 km/h (extension grid) (m/s; assumed)"}
          bump_heights_m: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "gradual bump heights of the grid (m; assumed)"}
          edge_heights_m: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "edge heights of the grid (m; assumed)"}
      quarter_car:
        description: "quarter_car"
        type: object
        additionalProperties: false
        required: [unsprung_mass_kg, tyre_stiffness_N_m, tyre_damping_N_s_m, speeds_m_s, dampers, recommended_spring, time_step_s, lead_time_s, settle_time_s, history_points]
        properties:
          unsprung_mass_kg: {$ref: "#/$defs/positive", description: "rear wheel, hub, brake and swing-arm share (not in the source) (kg; assumed)"}
          tyre_stiffness_N_m: {$ref: "#/$defs/positive", description: "radial stiffness of a 17 in rear tyre (not in the source) (N/m; assumed)"}
          tyre_damping_N_s_m: {$ref: "#/$defs/nonnegative", description: "tyre damping (not in the source) (N s/m; assumed)"}
          speeds_m_s: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "45 km/h (source) and the IRC advisory 25 km/h (m/s; assumed)"}
          dampers: {type: array, items: {enum: ["as_source", "corrected_chain"]}, minItems: 1, uniqueItems: true, description: "C_d of the as_source and corrected_chain columns (-; assumed)"}
          recommended_spring: {type: boolean, description: "also simulate the search's lightest spring with the corrected C_d (-; assumed)"}
          time_step_s: {$ref: "#/$defs/positive", description: "RK4 step (halving changes the peaks by < 1e-4) (s; assumed)"}
          lead_time_s: {$ref: "#/$defs/nonnegative", description: "time before the wheel reaches the profile (s; assumed)"}
          settle_time_s: {$ref: "#/$defs/positive", description: "time after the profile (s; assumed)"}
          history_points: {type: integer, minimum: 1, description: "samples per case of the history table (-; assumed)"}
      requirements:
        description: "requirements of the recommended design (assumed, not from the source)"
        type: object
        additionalProperties: false
        required: [ride_frequency_Hz, static_sag_fraction, damping_ratio, damping_reference_velocity_m_s, shock_layout, bump_stop_length_m, bump_stop_force_factor, top_out_rate_factor]
        properties:
          ride_frequency_Hz: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 2, maxItems: 2, description: "rear ride-frequency band [low, high] (Hz; assumed)"}
          static_sag_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "static strut compression / strut travel (-; assumed)"}
          damping_ratio: {$ref: "#/$defs/positive", description: "target damping ratio of the design damper (-; assumed)"}
          damping_reference_velocity_m_s: {$ref: "#/$defs/positive", description: "wheel velocity at which the damper's secant rate gives the damping ratio (m/s; assumed)"}
          shock_layout: {enum: [mono, twin], description: "one strut or two sharing the wheel load"}
          bump_stop_length_m: {$ref: "#/$defs/positive", description: "elastomer bump stop over the last part of the strut travel (m; assumed)"}
          bump_stop_force_factor: {type: number, exclusiveMinimum: 1, description: "bump-stop force at full travel / static strut force, quadratic (-; assumed)"}
          top_out_rate_factor: {$ref: "#/$defs/positive", description: "top-out stop rate / spring rate (-; assumed)"}
      spring_search:
        description: "spring_search"
        type: object
        additionalProperties: false
        required: [wire_diameters_m, index_min, index_max, index_step, active_turns_min, active_turns_max, density_kg_m3, installed_length_max_m, static_design_factor, fatigue_design_factor]
        properties:
          wire_diameters_m: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "candidate wire diameters (m; assumed)"}
          index_min: {$ref: "#/$defs/positive", description: "C >= 4 (manufacturable) (-; assumed)"}
          index_max: {$ref: "#/$defs/positive", description: "C <= 12 (-; assumed)"}
          index_step: {$ref: "#/$defs/positive", description: "index step (-; assumed)"}
          active_turns_min: {type: integer, minimum: 1, description: "fewest active turns (-; assumed)"}
          active_turns_max: {type: integer, minimum: 1, description: "most active turns (-; assumed)"}
          density_kg_m3: {$ref: "#/$defs/positive", description: "Inconel X-750 density (kg/m^3; assumed)"}
          installed_length_max_m: {$ref: "#/$defs/positive", description: "envelope: installed (preloaded, top-out) spring length <= the strut length B (m; assumed)"}
          static_design_factor: {$ref: "#/$defs/positive", description: "required S_sy/tau_max (-; assumed)"}
          fatigue_design_factor: {$ref: "#/$defs/positive", description: "required fatigue f_s (-; assumed)"}
      assumed_not_from_source:
        description: "assumed_not_from_source"
        type: object
        additionalProperties: false
        required: [inconel_x750_tensile_Pa, spring_tensile_Pa, ssy_over_sut, sse_over_sut, cocr_E_Pa, cocr_yield_Pa, oil_density_kg_m3, oil_viscosity_m2_s]
        properties:
          inconel_x750_tensile_Pa: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "annealed .. spring temper; datasheet needed (Pa; assumed)"}
          spring_tensile_Pa: {$ref: "#/$defs/positive", description: "wire tensile strength used by the search (Pa; assumed)"}
          ssy_over_sut: {$ref: "#/$defs/positive", description: "S_sy = 0.5 S_ut (cold-drawn wire practice) (-; assumed)"}
          sse_over_sut: {$ref: "#/$defs/positive", description: "S_se = 0.21 S_ut (zero-to-max shear endurance) (-; assumed)"}
          cocr_E_Pa: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "typical CoCr alloy range (Pa; assumed)"}
          cocr_yield_Pa: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "typical CoCr alloy yield range; governs the rod (Pa; assumed)"}
          oil_density_kg_m3: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "typical fork-oil range (kg/m^3; assumed)"}
          oil_viscosity_m2_s: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: "fork-oil kinematic viscosity range (m^2/s; assumed)"}
      budget:
        description: "budget"
        type: object
        additionalProperties: false
        required: [max_levels, max_sensitivity_cells, max_quarter_car_steps, max_history_rows, max_spring_candidates, max_bootstrap_samples, max_cfd_points]
        properties:
          max_levels: {type: integer, minimum: 1, description: "cost limit of the sizes a user can set (-; assumed)"}
          max_sensitivity_cells: {type: integer, minimum: 1, description: "cost limit of the sizes a user can set (-; assumed)"}
          max_quarter_car_steps: {$ref: "#/$defs/positive", description: "cost limit of the sizes a user can set (-; assumed)"}
          max_history_rows: {type: integer, minimum: 1, description: "cost limit of the sizes a user can set (-; assumed)"}
          max_spring_candidates: {type: integer, minimum: 1, description: "cost limit of the sizes a user can set (-; assumed)"}
          max_bootstrap_samples: {type: integer, minimum: 1, description: "cost limit of the sizes a user can set (-; assumed)"}
          max_cfd_points: {type: integer, minimum: 1, description: "cost limit of the sizes a user can set (-; assumed)"}
  nonlinear_transmissibility:
    description: "Power-law (non-linear) suspension transmissibility (source 001)"
    type: object
    additionalProperties: false
    required: [enabled, system, linearization, sweeps, forced_response, time_domain, multi_harmonic, base_excitation]
    $defs:
      power: {type: number, description: "a power of the spring (m) or damper (n), > 0"}
      m: {type: number, minimum: 0.25, maximum: 5, description: "spring power m, 0.25 ... 5 (the documented range)"}
      n: {type: number, minimum: 0.1, maximum: 2, description: "damper power n, 0.1 ... 2 (the documented range)"}
      mlist: {type: array, items: {$ref: "#/properties/nonlinear_transmissibility/$defs/m"}}
      nlist: {type: array, items: {$ref: "#/properties/nonlinear_transmissibility/$defs/n"}}
      wgrid:
        type: object
        additionalProperties: false
        required: [num]
        oneOf: [{required: [start, stop]}, {required: [auto]}]
        description: "frequency grid: start/stop in rad/s, or auto: [lo, hi] times the linear natural frequency w_n0 = sqrt(k_1/M)"
        properties:
          start: {type: number, description: "first frequency, rad/s"}
          stop: {type: number, description: "last frequency, rad/s (> start)"}
          auto: {type: array, items: {type: number}, minItems: 2, maxItems: 2, description: "[lo, hi] times w_n0"}
          num: {type: integer, description: "number of points (>= 2)"}
          spacing: {enum: [linear, log], description: "grid spacing"}
      grid:
        type: object
        additionalProperties: false
        required: [start, stop, num]
        properties:
          start: {type: number, description: "first grid value"}
          stop: {type: number, description: "last grid value (> start)"}
          num: {type: integer, description: "number of points (>= 2)"}
          spacing: {enum: [linear, log], description: "grid spacing"}
      criterion: {enum: [energy, harmonic_balance]}
      damper: {enum: [source, illustrative]}
      mn:
        type: object
        additionalProperties: false
        required: [m, n]
        properties:
          m: {$ref: "#/properties/nonlinear_transmissibility/$defs/m"}
          n: {$ref: "#/properties/nonlinear_transmissibility/$defs/n"}
      numlist: {type: array, items: {type: number}}
    properties:
      enabled: {type: boolean, description: "run this study"}
      system:
        type: object
        additionalProperties: false
        required: [mass, spring, damper]
        properties:
          mass: {type: number, description: "sprung mass M, kg"}
          spring:
            type: object
            additionalProperties: false
            required: [form, ref_deflection, ref_force, design_power]
            properties:
              form: {const: sign_preserving, description: "F_s = k_m |x|^m sgn x"}
              ref_deflection: {type: number, description: "X_ref, m"}
              ref_force: {type: number, description: "spring force at X_ref for every m, N"}
              design_power: {$ref: "#/properties/nonlinear_transmissibility/$defs/m", description: "m of the designed spring (0.25 ... 5)"}
          damper:
            type: object
            additionalProperties: false
            required: [form, ref_velocity, ref_force, design_power]
            properties:
              form: {const: sign_preserving, description: "F_d = c_n |v|^n sgn v"}
              ref_velocity: {type: number, description: "V_ref, m/s"}
              ref_force: {type: number, description: "damper force at V_ref for every n, N"}
              design_power: {$ref: "#/properties/nonlinear_transmissibility/$defs/n", description: "n of the designed damper (0.1 ... 2)"}
      linearization:
        type: object
        additionalProperties: false
        required: [spring, damper, overlay]
        properties:
          spring: {$ref: "#/properties/nonlinear_transmissibility/$defs/criterion", description: "criterion drawn solid"}
          damper: {$ref: "#/properties/nonlinear_transmissibility/$defs/criterion", description: "identical for the damper"}
          overlay: {type: array, items: {$ref: "#/properties/nonlinear_transmissibility/$defs/criterion"}, description: "criteria drawn dashed"}
      sweeps:
        type: object
        additionalProperties: false
        required: [r, fig_3_9_wn_vs_X, fig_3_10_tr_vs_r_m, fig_3_11_tr_vs_r_n, fig_3_12_tr_vs_r_X, fig_3_13_linear_vs_nonlinear, fig_3_14_zoom]
        properties:
          r: {$ref: "#/properties/nonlinear_transmissibility/$defs/grid", description: "frequency-ratio grid"}
          fig_3_9_wn_vs_X:
            type: object
            additionalProperties: false
            required: [m, X]
            properties:
              m: {$ref: "#/properties/nonlinear_transmissibility/$defs/mlist"}
              X: {$ref: "#/properties/nonlinear_transmissibility/$defs/grid", description: "amplitude grid, m"}
          fig_3_10_tr_vs_r_m:
            type: object
            additionalProperties: false
            required: [n, m, X]
            properties:
              n: {$ref: "#/properties/nonlinear_transmissibility/$defs/n"}
              m: {$ref: "#/properties/nonlinear_transmissibility/$defs/mlist"}
              X: {$ref: "#/properties/nonlinear_transmissibility/$defs/numlist", description: "amplitudes, m"}
          fig_3_11_tr_vs_r_n:
            type: object
            additionalProperties: false
            required: [m, n, X]
            properties:
              m: {$ref: "#/properties/nonlinear_transmissibility/$defs/m"}
              n: {$ref: "#/properties/nonlinear_transmissibility/$defs/nlist"}
              X: {$ref: "#/properties/nonlinear_transmissibility/$defs/numlist", description: "amplitudes, m"}
          fig_3_12_tr_vs_r_X:
            type: object
            additionalProperties: false
            required: [m, n, X]
            properties:
              m: {$ref: "#/properties/nonlinear_transmissibility/$defs/m"}
              n: {$ref: "#/properties/nonlinear_transmissibility/$defs/n"}
              X: {$ref: "#/properties/nonlinear_transmissibility/$defs/numlist", description: "amplitudes, m"}
          fig_3_13_linear_vs_nonlinear:
            type: object
            additionalProperties: false
            required: [linear, nonlinear, X, r0]
            properties:
              linear: {$ref: "#/properties/nonlinear_transmissibility/$defs/mn"}
              nonlinear: {$ref: "#/properties/nonlinear_transmissibility/$defs/mn"}
              X: {$ref: "#/properties/nonlinear_transmissibility/$defs/numlist", description: "amplitudes, m"}
              r0: {$ref: "#/properties/nonlinear_transmissibility/$defs/grid", description: "common axis w/w_n0"}
          fig_3_14_zoom:
            type: object
            additionalProperties: false
            required: [r0]
            properties:
              r0: {$ref: "#/properties/nonlinear_transmissibility/$defs/grid"}
      forced_response:
        type: object
        additionalProperties: false
        required: [illustrative_damper_ref_force, cases, omega, criteria, root_scan, max_root_evaluations]
        properties:
          illustrative_damper_ref_force: {type: number, description: "illustrative damper force at V_ref, N"}
          cases:
            type: array
            items:
              type: object
              additionalProperties: false
              required: [m, n, damper, P]
              properties:
                m: {$ref: "#/properties/nonlinear_transmissibility/$defs/m"}
                n: {$ref: "#/properties/nonlinear_transmissibility/$defs/n"}
                damper: {$ref: "#/properties/nonlinear_transmissibility/$defs/damper"}
                P: {oneOf: [{type: number}, {type: array, items: {type: number}}], description: "force amplitude(s), N"}
          omega: {$ref: "#/properties/nonlinear_transmissibility/$defs/wgrid"}
          criteria: {type: array, items: {$ref: "#/properties/nonlinear_transmissibility/$defs/criterion"}}
          root_scan:
            type: object
            additionalProperties: false
            required: [decades_below_XD, samples]
            properties:
              decades_below_XD: {type: number}
              samples: {type: integer}
          max_root_evaluations: {type: number, description: "budget of the root scan"}
      time_domain:
        type: object
        additionalProperties: false
        required: [rtol, atol, regularization_rel, regularization_check_rel, steady_state_tol, max_periods, samples_per_period, points, sweep, unstable_start_omega, prescribed_X_overlay, reference, max_periods_budget, n_shards]
        properties:
          rtol: {type: number}
          atol: {type: number}
          regularization_rel: {type: number}
          regularization_check_rel: {type: number}
          steady_state_tol: {type: number}
          max_periods: {type: integer}
          samples_per_period: {type: integer}
          points:
            type: array
            description: "[m, n, damper, P (N), w (rad/s)]"
            items: {type: array, minItems: 5, maxItems: 5}
          sweep:
            type: object
            additionalProperties: false
            required: [m, n, damper, P, omega, step, refine_step, refine_window, refine_near_folds]
            properties:
              m: {$ref: "#/properties/nonlinear_transmissibility/$defs/m"}
              n: {$ref: "#/properties/nonlinear_transmissibility/$defs/n"}
              damper: {$ref: "#/properties/nonlinear_transmissibility/$defs/damper"}
              P: {type: number}
              omega: {$ref: "#/properties/nonlinear_transmissibility/$defs/numlist"}
              step: {type: number}
              refine_step: {type: number}
              refine_window: {type: number}
              refine_near_folds: {type: boolean}
          unstable_start_omega: {$ref: "#/properties/nonlinear_transmissibility/$defs/numlist"}
          prescribed_X_overlay:
            type: object
            additionalProperties: false
            required: [X, m, n, damper, r, criteria]
            properties:
              X: {type: number}
              m: {$ref: "#/properties/nonlinear_transmissibility/$defs/m"}
              n: {$ref: "#/properties/nonlinear_transmissibility/$defs/nlist"}
              damper: {$ref: "#/properties/nonlinear_transmissibility/$defs/damper"}
              r: {$ref: "#/properties/nonlinear_transmissibility/$defs/numlist"}
              criteria: {type: array, items: {$ref: "#/properties/nonlinear_transmissibility/$defs/criterion"}}
          reference:
            type: object
            additionalProperties: false
            required: [method, rtol, atol, cases]
            properties:
              method: {enum: [DOP853, RK45, Radau, LSODA]}
              rtol: {$ref: "#/$defs/positive"}
              atol: {$ref: "#/$defs/positive"}
              cases: {type: array, items: {type: string, pattern: "^T[0-9]+$"}}
          max_periods_budget: {type: number, description: "budget: runs x max_periods"}
          n_shards: {type: integer, minimum: 1, description: "Shard jobs of the time-domain lanes (contiguous batches of about equal run count); results are identical for any value."}
      base_excitation:
        type: object
        additionalProperties: false
        description: "road (base) input in the ride band: harmonic transmissibility and the ISO 2631 weighted r.m.s. on an ISO 8608 road"
        required: [Y, w_factors, road_class, speed, f_band_Hz, duration, seed, gravity, ride_band_Hz, harmonics, candidates]
        properties:
          Y: {type: number, exclusiveMinimum: 0, description: "harmonic road amplitude, m"}
          w_factors: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2, maxItems: 2, description: "[lo, hi] harmonic road frequencies, times w_n0"}
          road_class: {enum: [A, B, C, D, E, F, G, H], description: "ISO 8608 road class"}
          speed: {type: number, exclusiveMinimum: 0, description: "vehicle speed, m/s"}
          f_band_Hz: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2, maxItems: 2, description: "[lo, hi] band of the road and of a_w, Hz"}
          duration: {type: number, exclusiveMinimum: 0, maximum: 120, description: "record length, s"}
          seed: {type: integer, minimum: 0, description: "seed of the road realisation"}
          gravity: {type: number, minimum: 0, description: "m/s^2: operating point under M g; 0: no preload (the source's reading)"}
          ride_band_Hz: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2, maxItems: 2, description: "[lo, hi] ride band of the answer, Hz"}
          harmonics: {type: integer, minimum: 1, maximum: 16, description: "harmonics of the full harmonic balance"}
          candidates:
            type: array
            description: "[m, n, c_scale]: candidate designs; c_scale multiplies the source damper coefficient"
            items: {type: array, minItems: 3, maxItems: 3, items: {type: number}}
      multi_harmonic:
        type: object
        additionalProperties: false
        required: [n_harmonics, td_check_omega, aft_samples, cases, step, max_steps, max_cost]
        properties:
          n_harmonics: {type: array, items: {type: integer}, description: "numbers of odd harmonics, strictly increasing, >= 1"}
          td_check_omega: {$ref: "#/properties/nonlinear_transmissibility/$defs/numlist", description: "time-domain check frequencies, rad/s"}
          aft_samples: {type: integer}
          cases:
            type: array
            items:
              type: object
              additionalProperties: false
              required: [m, n, damper, P, omega]
              properties:
                m: {$ref: "#/properties/nonlinear_transmissibility/$defs/m"}
                n: {$ref: "#/properties/nonlinear_transmissibility/$defs/n"}
                damper: {$ref: "#/properties/nonlinear_transmissibility/$defs/damper"}
                P: {type: number}
                omega: {$ref: "#/properties/nonlinear_transmissibility/$defs/numlist"}
          step: {type: number}
          max_steps: {type: integer}
          max_cost: {type: number}
  # <<< end of study sections >>>
