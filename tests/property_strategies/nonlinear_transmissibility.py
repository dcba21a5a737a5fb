"""nonlinear_transmissibility: failures found by random draws of ranges.yaml, kept as examples.

EXAMPLES[0] (local draw 3): a design damper n = 0.225 with a lighter vehicle; its time-domain
run at the isolation frequency took 1.8e8 steps in its first period (the regularized damper
is stiff) and the build ran for more than 15 minutes; fixed by the per-run step budget of
numerics/periodic_response.py (the run is then "no periodic steady state"). The same draw
overflowed the discrete monodromy of the stability analysis (fixed in numerics/hill.py).
EXAMPLES[1] (local draw 2): a heavy, stiff, lightly damped system with m = 3.43, n = 0.685
on every forced case; it failed on a name error of the statement tests (fixed).
"""

EXAMPLES = [
    # local draw (session 2026-12-20): n = 0.73 design, a 6x illustrative damper and the
    # check frequencies at 35 and 53 rad/s; the attractor runs of the n = 0.2 path took 246 s
    # (the regularized damper's tiny steps; now a step budget, as the time domain's), and the
    # road input's harmonic balance found no start at 0.1 w_n0 (now a homotopy in eps_v, and
    # Newton accepts a residual at the rounding of the force scale)
    {"system.damper.design_power": 0.729965,
     "forced_response.illustrative_damper_ref_force": 17673.6,
     "multi_harmonic.td_check_omega": [35.4545, 53.1817]},
    # local draw (session 2026-12-20): a 10x source damper (zeta 21 at m = n = 1); the
    # closed-form peak check's fixed 1e-6 did not hold for that flat maximum (1.2e-6), now
    # the tolerance comes from the peak's curvature (checks.peak_location_tolerance)
    {"system.damper.ref_force": 614575.0},
    # ci-profile draw: a stiffer spring and a 3x stiffer damper; the linear ride check's
    # fixed 2e-3 did not hold (0.35 %), now pinned to the defaults
    {"system.spring.ref_force": 3000.0, "system.damper.ref_force": 325650.0,
     "system.damper.design_power": 1.02563,
     "forced_response.illustrative_damper_ref_force": 2870.54},
    {"system.mass": 106.9, "system.spring.ref_force": 1050.0,
     "system.damper.ref_force": 56896.0, "forced_response.illustrative_damper_ref_force": 7158.0,
     "system.spring.design_power": 3.222, "system.damper.design_power": 0.225,
     "forced_response.cases[*].m": 0.313, "forced_response.cases[*].n": 1.691},
    {"system.mass": 558.5, "system.spring.ref_force": 2660.4,
     "system.damper.ref_force": 13431.0, "forced_response.illustrative_damper_ref_force": 1159.7,
     "system.spring.design_power": 4.219, "system.damper.design_power": 1.498,
     "forced_response.cases[*].m": 3.431, "forced_response.cases[*].n": 0.685},
]
