# Quick build: the same studies with reduced sizes (fewer Monte Carlo samples,
# shorter sweeps and time grids), for CI and for edit-and-look loops:
#
#   snakemake --cores 2 --configfile config/quick.yaml
#   vibreport run tuned_mass_dampers --quick
#
# Snakemake merges this file over config/config.yaml key by key (lists replace).
# `quick: true` marks every page of the report "quick build: reduced sizes, not the
# full study"; the inputs table marks each reduced input, and a source value that
# depends on one is not_applicable with the note "quick build: depends on the
# reduced ...". Figures are written as SVG only (the PNG costs as much again). The reductions are chosen so that as few printed values as possible
# depend on them (most printed values are closed forms, independent of these sizes)
# and every independent check still holds. The default build stays the full study.
#
# Every study has a section here (tests/test_quick.py checks it); an empty section
# ({}) says that the study has nothing worth reducing.
quick: true

central_difference:
  checks:
    convergence_dt: [0.04, 0.02, 0.01, 0.005, 0.0025]   # s, the finest step dropped
    stability_t_end: 30.0                                # s, half of the full 60 s
  sdof_car:
    dt: [0.02, 0.01]                                     # s, the finest step dropped

tuned_mass_dampers:
  linear_charts:
    fig2: {n_f: 321}                 # tuning-ratio points of Fig. 2 (full: 801)
    fig3: {n_zeta2: 160}             # damping points of Fig. 3 (full: 400)
  simulation:
    n_samples: 10                    # per point (full: 100)
    batch_size: 5                    # samples per batch (full: 20)
    dt_halving_check_samples: 4      # (full: 20)

# Nothing worth reducing: the study computes in milliseconds (closed forms, a 501-point
# time grid, a 3001-point response curve); its time is figure saving. Reducing the
# response curve would only make claim.three_plates (no depends_on) not_applicable.
feeder_bowl: {}

# vehicle_models: the step record (overshoot check) and the sine time histories (lsim and
# modal FOH against the ODE) keep their full grids; the reductions below touch no check.
vehicle_models:
  road:
    bump: {dt: 0.005}                # s (full: 0.001)
    random:
      n_psd_points: 200              # (full: 800)
      realisation: {duration: 50.0}  # s, record of the random-road cross-check (full: 200)
  m1_sdof:
    free_vibration: {n_points: 501}  # (full: 2001)
    bode: {n_points: 400}            # (full: 2000)
    ratio_plots: {n_points: 201}     # (full: 601)
  m4_rig:
    long_n_points: 2001              # (full: 20001)

bump_loads_and_sizing:
  quarter_car:
    time_step_s: 1.0e-4              # s, quarter-car integration step (full: 2e-5)

# nonlinear_transmissibility: the root table's frequency grid, the harmonic counts of the
# multi-harmonic continuation and the coarse step of the time-domain sweep. No check and no
# source value depends on them: folds are refined off the grid (folds.csv unchanged), the
# time-domain cases T1-T22, the overlay and the start-on-the-middle-root runs are untouched,
# the sweep keeps its 0.25 rad/s refinement around the folds (jump checks unchanged) and the
# multi-harmonic checks use only the lowest and the highest count (1 and 16, kept).
# The Figs. 3.9-3.14 grids stay full: their closed forms cost milliseconds, and S11-S19, S21
# read them. What remains (~8 s CPU) is mostly figure saving (~4 s, layout, not points).
nonlinear_transmissibility:
  forced_response:
    omega: {num: 300}                # w points of forced_response.csv (full: 1200)
  multi_harmonic:
    n_harmonics: [1, 16]             # harmonic counts continued (full: 1, 2, 4, 8, 16)
  time_domain:
    sweep: {step: 5.0}               # rad/s, coarse step of the up/down sweeps (full: 2.0)
