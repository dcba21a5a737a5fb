# Inputs of the central_difference study: one entry per config key (see docs/adding-a-study.md).
# Defaults equal config/config.yaml. Units: the worked examples print none; SI is assumed.
- key: system.M
  default: [[50.0, 0.0], [0.0, 100.0]]
  unit: kg
  origin: source
  note: "Examples 1 and 2, p. 37 (L1326) and p. 46 (L2271); unit assumed (SI)"
- key: system.C
  default: [[700.0, -2800.0], [-2800.0, 12300.0]]
  unit: N s/m
  origin: source
  note: "p. 37 and p. 46; the OCR drops the minus signs, the worked arithmetic (R, step 2) confirms them; not proportional to M or K"
- key: system.K
  default: [[3000.0, -1200.0], [-1200.0, 51000.0]]
  unit: N/m
  origin: source
  note: "p. 37 and p. 46; signs confirmed by T = K - cM on p. 38"
- key: load.amplitude
  default: [500.0, 200.0]
  unit: N
  origin: source
  note: "F = [500 sin 12.5t, 200 sin 12.5t], p. 37; the source's nomenclature says N/m, which is wrong"
- key: load.omega
  default: 12.5
  unit: rad/s
  origin: source
  note: "p. 40: 'w = 12.5 rad/sec'; sine argument in radians (confirmed by F(0.04) = 239.713)"
- key: initial_conditions.x0
  default: [0.0, 0.0]
  unit: m
  origin: source
  note: "'t = 0, x = 0, x' = 0', p. 37"
- key: initial_conditions.v0
  default: [0.0, 0.0]
  unit: m/s
  origin: source
  note: "p. 37"
- key: cases
  default:
    - {id: example_1, dt: 0.04, t_end: 1.0}
    - {id: example_2, dt: 0.05, t_end: 1.0}
  unit: s
  origin: source
  note: "Example 1 (dt 0.04 s, Figure 2) and Example 2 (dt 0.05 s, Figure 3), plotted to 1 s (p. 52)"
- key: checks.convergence_dt
  default: [0.04, 0.02, 0.01, 0.005, 0.0025, 0.00125]
  unit: s
  origin: assumed
  note: "study setting: halvings of dt for the convergence order (the source has none)"
- key: checks.sweep_dt
  default: [0.01, 0.02, 0.04, 0.05, 0.08, 0.0885, 0.09, 0.1]
  unit: s
  origin: assumed
  note: "study setting: dt sweep up to and past the stability limit 0.0885 s"
- key: checks.stability_dt
  default: [0.08, 0.088, 0.0885, 0.09, 0.095, 0.1, 0.12]
  unit: s
  origin: assumed
  note: "study setting: long runs around the stability limit"
- key: checks.stability_t_end
  default: 60.0
  unit: s
  origin: assumed
  note: "study setting: long enough for the slow growth at dt = 0.09 s (e-folding 7.5 s) to show"
- key: checks.steady_state_window
  default: auto
  unit: s
  origin: assumed
  note: "study setting: auto = each simulation's window starts when its free part has decayed by 1e-6 at the method's per-step spectral radius (at most 50000 steps) and spans 10 load periods; [start, end] fixes it (the spec used 10-20 s)"
- key: comparison_methods.newmark_average_acceleration
  default: {gamma: 0.5, beta: 0.25}
  unit: "-"
  origin: assumed
  note: "standard average-acceleration parameters (unconditionally stable, second order); not in the source"
- key: sdof_car.m
  default: 250.0
  unit: kg
  origin: assumed
  note: "ASSUMPTION: the source gives no car mass; a quarter of a 1000 kg car (body bounce 1.31 Hz)"
- key: sdof_car.k_spring
  default: 17000.0
  unit: N/m
  origin: source
  note: "typical car spring stiffness, p. 19 (L558)"
- key: sdof_car.k_tyre
  default: 180000.0
  unit: N/m
  origin: source
  note: "typical tyre stiffness, p. 19"
- key: sdof_car.zeta
  default: [0.0, 0.25, 1.0, 2.0]
  unit: "-"
  origin: assumed
  note: "one ratio per regime the source discusses (undamped, under-, critically, over-damped, pp. 23-30)"
- key: sdof_car.initial_conditions
  default:
    - {x0: 0.05, v0: 0.0}
    - {x0: 0.0, v0: 0.5}
  unit: m, m/s
  origin: assumed
  note: "the source's case 1 (displaced and released) and case 2 (initial velocity) without values"
- key: sdof_car.dt
  default: [0.02, 0.01, 0.005]
  unit: s
  origin: assumed
  note: "study setting: central-difference steps for the SDOF convergence check"
- key: sdof_car.t_end
  default: 2.0
  unit: s
  origin: assumed
  note: "study setting"
- key: budget.max_points
  default: 2000000.0
  unit: points
  origin: assumed
  budget: true
  note: "cost budget, not a model input: estimated time steps x DOF over all runs (cases, convergence, sweep, stability, single-DOF car); a larger estimate is refused at validation"
