"""Hypothesis strategy for central_difference: matrix systems of 1 to 4 DOF and the time steps,
loads and record lengths that follow them (coupled inputs, see the brief's harness API).

``adjust(draw, cfg)`` replaces the system, load, initial conditions, cases and the check
time steps of the drawn section with a physically valid, dissipative system of 1 to 4 DOF:
M diagonal positive, K = a stiffness chain to ground (positive definite), C = a M + b K plus a
non-proportional dashpot (positive semidefinite), a load frequency between 0.2 and 3 times the
lowest natural frequency, and every time step as a fraction of the stability limit
dt_crit = 2 / omega_max (cases and convergence below it, sweep and stability runs on both
sides). Record lengths follow the slowest decay and the budget.
"""

from __future__ import annotations

import math

import numpy as np
from hypothesis import strategies as st

#: failures found by the local loop, kept as explicit examples (section overrides).
#: 1: a 2-DOF system started off rest with a tiny load: the source convention's error is
#: dominated by the textbook O(dt^2) part, its fitted order 1.5 failed order 1 +- 0.45;
#: fixed by pinning that check and checking the order of x_src - x_cd instead.
EXAMPLES: list[dict] = [{"system": {"M": [[2.2, 0.0], [0.0, 116.11422783322229]], "C": [[235.47539573453466, -130.12748492737285], [-130.12748492737285, 918.1553276675178]], "K": [[158436.05752752785, -93481.64658199169], [-93481.64658199169, 93481.64658199169]]}, "load": {"amplitude": [0.006495441094553617, -5.208223496624303e-249], "omega": 32.90017258179436}, "initial_conditions": {"x0": [0.005565738748217485, 0.00460403727510607], "v0": [2.225073858507e-311, -3.7368650411596476e-28]}, "cases": [{"id": "case_1", "dt": 0.002775077768331627, "t_end": 0.6939822769238115}, {"id": "case_2", "dt": 0.0037087439621680185, "t_end": 0.6939822769238115}], "checks": {"convergence_dt": [0.0014856284442492798, 0.0007428142221246399, 0.00037140711106231996, 0.00018570355553115998], "sweep_dt": [0.0024760474070821326, 0.0018291215543061001], "stability_dt": [0.005792622302123756, 0.003867520563135295], "stability_t_end": 14.856284442492797, "steady_state_window": "auto"}}]


def _floats(lo, hi):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


def adjust(draw, cfg: dict) -> dict:
    n = draw(st.integers(1, 4), label="n_dof")
    m = [draw(_floats(1.0, 200.0), label=f"m{i}") for i in range(n)]
    k = [draw(_floats(500.0, 1e5), label=f"k{i}") for i in range(n)]
    K = np.zeros((n, n))
    for i in range(n):  # spring i joins DOF i-1 (ground for i = 0) and DOF i
        K[i, i] += k[i]
        if i > 0:
            K[i - 1, i - 1] += k[i]
            K[i - 1, i] -= k[i]
            K[i, i - 1] -= k[i]
    M = np.diag(m)
    w2 = np.sort(np.linalg.eigvals(np.linalg.solve(M, K)).real)
    w_min, w_max = math.sqrt(w2[0]), math.sqrt(w2[-1])
    zeta = draw(_floats(0.01, 0.3), label="zeta")
    # Rayleigh damping with ratio zeta at the lowest and highest mode, plus a dashpot on DOF 1
    a = 2 * zeta * w_min * w_max / (w_min + w_max)
    b = 2 * zeta / (w_min + w_max)
    C = a * M + b * K
    C[0, 0] += draw(_floats(0.0, 1.0), label="extra_dashpot") * 2 * zeta * math.sqrt(m[0] * k[0])
    dt_crit = 2.0 / w_max
    omega = w_min * draw(_floats(0.2, 3.0), label="omega_over_w_min")
    # keep away from an undamped natural frequency (refused at validation)
    if np.min(np.abs(np.sqrt(w2) - omega)) < 1e-6 * omega:
        omega *= 1.01
    period = 2 * math.pi / omega
    t_case = draw(_floats(2.0, 6.0), label="case_periods") * max(period, 2 * math.pi / w_min)
    f_case = sorted(draw(st.lists(_floats(0.05, 0.9), min_size=1, max_size=2, unique=True),
                         label="case_dt_fractions"))
    cfg["system"] = {"M": M.tolist(), "C": C.tolist(), "K": K.tolist()}
    cfg["load"] = {"amplitude": [draw(_floats(-1.0, 1.0), label=f"F{i}") * k[i] * 0.01
                                 for i in range(n)], "omega": omega}
    if all(abs(f) < 1e-9 for f in cfg["load"]["amplitude"]):
        cfg["load"]["amplitude"][0] = 0.01 * k[0]
    x0 = [draw(_floats(-0.01, 0.01), label=f"x0_{i}") for i in range(n)]
    v0 = [draw(_floats(-0.1, 0.1), label=f"v0_{i}") for i in range(n)]
    cfg["initial_conditions"] = {"x0": x0, "v0": v0}
    cfg["cases"] = [{"id": f"case_{j + 1}", "dt": f * dt_crit,
                     "t_end": max(t_case, 2 * f * dt_crit)} for j, f in enumerate(f_case)]
    # convergence: four halvings from a fraction of dt_crit, all below half the longest case
    d0 = min(draw(_floats(0.02, 0.2), label="conv_dt0") * dt_crit, t_case / 2)
    cfg["checks"]["convergence_dt"] = [d0 / 2**j for j in range(4)]
    while t_case / cfg["checks"]["convergence_dt"][-1] > 20_000:  # keep the runs short
        cfg["checks"]["convergence_dt"] = [d * 2 for d in cfg["checks"]["convergence_dt"]]
        if cfg["checks"]["convergence_dt"][0] >= dt_crit:
            cfg["checks"]["convergence_dt"] = [d0 / 2**j for j in range(4)]
            cfg["cases"] = [{**c, "t_end": 20_000 * cfg["checks"]["convergence_dt"][-1]}
                            for c in cfg["cases"]]
            break
    sweep = draw(st.lists(_floats(0.05, 1.2), min_size=1, max_size=3, unique=True),
                 label="sweep_fractions")
    cfg["checks"]["sweep_dt"] = [f * dt_crit for f in sweep]
    stab = draw(st.lists(_floats(0.5, 1.3), min_size=1, max_size=2, unique=True),
                label="stability_fractions")
    cfg["checks"]["stability_dt"] = [f * dt_crit for f in stab]
    cfg["checks"]["stability_t_end"] = 2000 * dt_crit
    cfg["checks"]["steady_state_window"] = "auto"
    return cfg
