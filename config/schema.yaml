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
  # <<< end of study sections >>>
