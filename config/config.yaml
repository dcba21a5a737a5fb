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
