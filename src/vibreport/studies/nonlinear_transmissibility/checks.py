"""Independent checks (spec section 6): closed forms, second methods, limits, time domain."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from vibreport.numerics import power_law as pl

from . import time_domain as tdm
from . import transmissibility as tm
from .forced import single_root_tr
from .inputs import Damper, Inputs

GAMMA = {0.2: 1.201417, 0.5: 1.112836, 0.8: 1.040971, 1.0: 1.0, 1.5: 0.915312, 2.0: 0.848826,
         3.0: 0.75}
#: spec 6.9: case -> (X_pp mm, X_1 mm, TR_1, TR_pk)
TD69 = {
    "T1": (0.2842, 0.2842, 1.0095, 1.0095), "T2": (4.1267, 3.9912, 1.0908, 1.3321),
    "T3": (1.7660, 1.7596, 0.8891, 0.8771), "T4": (0.6390, 0.6389, 0.6438, 0.6435),
    "T5": (3.8300, 3.8164, 1.0702, 1.2364), "T6": (1.4721, 1.4780, 0.9124, 0.8829),
    "T7": (5.7717, 5.7061, 1.0655, 1.0498), "T8": (1.7420, 1.7398, 0.8775, 0.8724),
    "T9": (10.2407, 10.2407, 5.0706, 5.0706), "T10": (2.0981, 1.9432, 2.9158, 4.4889),
    "T11": (0.4585, 0.4580, 0.1019, 0.0954), "T12": (2.7272, 2.5831, 6.6676, 9.8548),
    "T13": (0.3112, 0.3111, 0.0788, 0.0779), "T14": (3.1534, 3.0003, 10.3892, 15.2318),
    "T15": (0.1600, 0.1600, 0.0558, 0.0557), "T16": (0.4536, 0.4531, 0.1722, 0.1617),
    "T17": (2.7031, 2.5632, 6.5206, 9.6243), "T18": (3.1966, 3.0872, 4.0112, 4.9731),
    "T19": (16.0532, 16.2500, 2.3613, 2.2645), "T20": (4.6575, 4.6653, 2.3967, 2.5694),
    "T21": (1.4437, 1.5137, 1.1410, 1.3953), "T22": (0.2604, 0.2689, 0.8478, 0.7895),
}
#: spec 6.10: (n, criterion, r) -> (X_pp/X, X_1/X, TR_1, TR_pk)
TD610 = {
    (1.0, "energy", 0.5): (0.9445, 0.8139, 1.1790, 1.9542),
    (1.0, "energy", 1.0): (0.9743, 0.9199, 1.5418, 1.9490),
    (1.0, "energy", 2.0): (1.7767, 1.6877, 2.3112, 3.1697),
    (1.0, "harmonic_balance", 0.5): (1.0885, 0.9168, 1.2181, 2.0876),
    (1.0, "harmonic_balance", 1.0): (1.0258, 0.9833, 1.5559, 1.8687),
    (1.0, "harmonic_balance", 2.0): (1.0147, 1.0048, 0.5724, 0.5170),
    (0.8, "energy", 2.0): (1.9400, 1.8180, 3.0154, 4.5058),
    (0.8, "harmonic_balance", 1.0): (1.0106, 0.9688, 1.8553, 2.4447),
    (0.8, "harmonic_balance", 2.0): (1.0157, 1.0058, 0.4646, 0.5092),
}
#: spec F2 (X = 10 mm, energy): m -> (TR_max, r_peak, TR(2), TR(3), zeta_eq)
F2 = {1.0: (1.0162, 0.4216, 0.9814, 0.9390, 3.6075), 1.5: (1.0376, 0.5167, 0.9552, 0.8644, 2.2681),
      2.0: (1.0880, 0.6277, 0.8951, 0.7286, 1.3972), 2.5: (1.2026, 0.7453, 0.7812, 0.5472, 0.8486),
      3.0: (1.4537, 0.8519, 0.6263, 0.3760, 0.5102)}
ZETA_HB_10 = {1.0: 3.6075, 1.5: 2.1204, 2.0: 1.2382, 2.5: 0.7195, 3.0: 0.4166}
#: spec F4: X (m) -> TR_max energy, TR_max harmonic balance
F4 = {1e-3: (1.0018, 1.0029), 2e-3: (1.0121, 1.0194), 5e-3: (1.1348, 1.2060),
      1e-2: (1.6705, 1.9636), 2e-2: (3.5822, 4.4897)}
#: spec P4: TR_1 at w = 10, 30, 70, 150, 300, 600, 1200 rad/s (harmonic balance, source damper)
P4_W = (10.0, 30.0, 70.0, 150.0, 300.0, 600.0, 1200.0)
P4 = {(1.0, 1.0, 2060.0): (1.010, 1.016, 1.009, 0.976, 0.871, 0.647, 0.388),
      (3.0, 0.8, 2060.0): (1.001, 1.000, 0.999, 0.994, 0.978, 0.923, 0.780),
      (3.0, 0.8, 61665.72): (1.001, 1.012, 1.052, 1.070, 0.915, 0.736, 0.510)}


def classical_tr(zeta, r):
    """Linear force transmissibility, the textbook closed form."""
    return math.sqrt(1 + (2 * zeta * r) ** 2) / math.sqrt((1 - r * r) ** 2 + (2 * zeta * r) ** 2)


def classical_peak(zeta):
    """``(r_p, TR_max)`` of the linear force transmissibility (closed form)."""
    rp = math.sqrt(math.sqrt(1 + 8 * zeta**2) - 1) / (2 * zeta)
    return rp, classical_tr(zeta, rp)


def peak_location_tolerance(zeta: float) -> float:
    """Relative accuracy of a maximum of TR(r) located from function values (tm.peak).

    Near the peak TR(s) = TR_p + TR''(s - s_p)^2 / 2 (s = ln r), so values within the
    rounding of TR (taken as 8 machine epsilons of it) leave the location uncertain by
    sqrt(2 * 8 eps TR_p / |TR''|); a heavy damper's flat peak (zeta = 21: 7e-6) needs that
    much, the lightly damped one 3e-9. Floor 1e-8 (the bounded optimizer's sqrt(eps) term).
    """
    rp, tp = classical_peak(zeta)
    h = 1e-3
    f = lambda s: classical_tr(zeta, math.exp(s))  # noqa: E731
    s0 = math.log(rp)
    d2 = abs(f(s0 + h) - 2 * f(s0) + f(s0 - h)) / (h * h)
    return max(1e-8, 2 * math.sqrt(2 * 8 * np.finfo(float).eps * tp / max(d2, 1e-300)))


#: the inputs the spec's numbers in the tables above (and the literal expected values
#: below) were computed for; a check against one of them applies only while these are
#: the defaults (StudyOutput.check(pinned_to)); sizes, tolerances and shards are not here
PINNED = ["system", "linearization", "sweeps", "forced_response.illustrative_damper_ref_force",
          "forced_response.cases", "forced_response.criteria", "time_domain.points",
          "time_domain.sweep", "time_domain.unstable_start_omega",
          "time_domain.prescribed_X_overlay", "time_domain.reference", "multi_harmonic.cases"]


def _first(sel, col) -> float:
    """``sel[col]`` of the first row, nan without rows (a pinned check then does not apply)."""
    return float(sel[col].iloc[0]) if len(sel) else math.nan


def _oracle_dev(found, oracle) -> float:
    """Largest relative distance of a found root from the nearest oracle root."""
    if not len(found):
        return 0.0
    if not len(oracle):
        return 1.0
    return float(max(np.min(np.abs(np.asarray(oracle) / x - 1)) for x in found))


def run_checks(out, inp: Inputs, ctx: dict) -> None:
    E, H = "energy", "harmonic_balance"

    def spec(*args, **kwargs):  # a check against a number the spec computed
        return out.check(*args, pinned_to=PINNED, **kwargs)

    # 6.1
    for p, g in GAMMA.items():
        out.check(f"6.1.gamma_{p:g}", f"gamma({p:g}) closed form (spec 6.1)", g,
                  float(pl.gamma_factor(p)), 5e-7)
    dev = max(abs(float(pl.gamma_factor(p)) - pl.gamma_factor_quadrature(p)) for p in GAMMA)
    out.check("6.1.quadrature", "gamma closed form vs quadrature, max |difference|", 0.0, dev, 1e-10)
    # 6.2
    out.check("6.2.kappa_E3", "kappa_E(3) = 2/(m+1)", 0.5, float(pl.kappa(3.0, E)), 1e-15)
    out.check("6.2.kappa_HB3", "kappa_HB(3) = gamma(3)", 0.75, float(pl.kappa(3.0, H)), 1e-12)
    out.check("6.2.kappa_ex3", "kappa_ex(3) (exact backbone)", 0.717770, float(pl.kappa_exact(3.0)),
              5e-7)
    out.check("6.2.J3", "J(3) = int (1 - u^4)^(-1/2)", 1.311029, float(pl.spring_J(3.0)), 5e-7)
    out.check("6.2.backbone3", "w_exact = 0.847213 sqrt(k_3/M) X", 0.847213,
              math.sqrt(float(pl.kappa_exact(3.0))), 5e-7)
    # 6.3 linear limit
    lin_i = tm.system(inp, 1.0, 1.0, Damper.ILLUSTRATIVE)
    lin_s = tm.system(inp, 1.0, 1.0)
    for tag, s, vals in (("zeta01", lin_i, (5.099020, 0.990334, 5.122774, 0.145366)),
                         ("source", lin_s, (1.009559, 0.421591, 1.016180, 0.938985))):
        X = 1e-3
        zeta = float(s.zeta_eq(X, 1.0, E))
        tm_, rp = tm.peak(s, X, E)
        got = (tm.tr(s, X, 1.0, E), rp, tm_, tm.tr(s, X, 3.0, E))
        for name, exp, g in zip(("TR1", "r_p", "TR_max", "TR3"), vals, got, strict=True):
            spec(f"6.3.{tag}.{name}", f"linear limit {name}, zeta = {zeta:.6g}", exp, g, 5e-6)
        rp_c, _ = classical_peak(zeta)
        out.check(f"6.3.{tag}.closed_form", "peak vs classical closed form r_p (tolerance: "
                  "the flatness of the maximum, from its curvature)", rp_c, rp,
                  peak_location_tolerance(zeta), rel=True)
    spec("6.3.w_n0", "w_n0 = sqrt(k_1/M)", 69.67330, inp.w_n0, 5e-6)
    td = ctx["td"]["time_domain"]
    tdi = inp.time_domain
    for row in td[(td.m == 1.0) & (td.n == 1.0) & (td.steady_state == "periodic")].itertuples():
        s = tm.system(inp, 1.0, 1.0, row.damper)
        w, P = float(row.w_rad_s), float(row.P_N)
        exact = P / math.hypot(s.k_m - s.M * w * w, s.c_n * w)
        # transient left after the settling test: the Poincare change d < tol shrinks by
        # rho = exp(-2 pi zeta) per period, so at most d rho/(1 - rho); plus the integrator
        zeta = s.c_n / (2 * math.sqrt(s.k_m * s.M))
        rho = math.exp(-2 * math.pi * min(zeta, 50.0))
        tol = max(row.d_last, tdi.steady_state_tol) / max(1 - rho, 1e-12) + 100 * tdi.rtol
        out.check(f"6.3.td_linear_{row.case}", f"time domain at m = n = 1 ({row.case}) vs the "
                  "linear amplitude (tolerance: transient left + integrator)", exact,
                  float(row.X_1_m), tol, rel=True)
    # 6.4 invariants
    for m, n, X in ((3.0, 0.8, 1e-2), (2.0, 0.2, 5e-3), (0.5, 2.0, 2e-2)):
        s = tm.system(inp, m, n)
        for crit in (E, H):
            out.check(f"6.4.sqrt2.m{m:g}.n{n:g}.{crit}", "TR(sqrt 2) = 1", 1.0,
                      tm.tr(s, X, math.sqrt(2), crit), 1e-12)
    s = tm.system(inp, 3.0, 0.8)
    out.check("6.4.r_to_0", "TR -> 1 as r -> 0 (r = 1e-6, m = 3, n = 0.8, 10 mm)", 1.0,
              tm.tr(s, 1e-2, 1e-6, E), 1e-4)
    s2 = tm.system(inp, 1.0, 2.0)
    spec("6.4.n2_limit", "n = 2, m = 1, X = 10 mm: TR(w -> inf)", 0.973620,
              float(pl.prescribed_amplitude(s2, 1e-2, 1e7, E)["TR"]), 5e-7)
    # 6.5 structure and zeta_eq
    for m, (exp_e, exp_h) in ((m, (F2[m][4], ZETA_HB_10[m])) for m in F2):
        s = tm.system(inp, m, 1.0)
        spec(f"6.5.zeta_E.m{m:g}", "zeta_eq at 10 mm, energy", exp_e,
                  float(s.zeta_eq(1e-2, 1.0, E)), 5e-5)
        spec(f"6.5.zeta_HB.m{m:g}", "zeta_eq at 10 mm, harmonic balance", exp_h,
                  float(s.zeta_eq(1e-2, 1.0, H)), 5e-5)
    s3 = tm.system(inp, 3.0, 1.0)
    spec("6.5.zeta_E.1mm", "zeta_eq m = 3 at 1 mm, energy", 5.1018,
              float(s3.zeta_eq(1e-3, 1.0, E)), 5e-5)
    spec("6.5.zeta_HB.1mm", "zeta_eq m = 3 at 1 mm, harmonic balance", 4.1656,
              float(s3.zeta_eq(1e-3, 1.0, H)), 5e-5)
    z = float(s3.zeta_eq(1e-2, 1.0, E))
    rr = np.geomspace(0.05, 5, 200)
    dmax = max(abs(tm.tr(s3, 1e-2, r, E) - classical_tr(z, r)) for r in rr)
    out.check("6.5.classical", "n = 1: TR equals the classical TR with zeta_eq (max |diff|)", 0.0,
              dmax, 1e-12)
    # 6.6 units: no w in k_eq or w_n
    a = pl.prescribed_amplitude(s3, 1e-2, 10.0, E)["w_n"]
    b = pl.prescribed_amplitude(s3, 1e-2, 1000.0, E)["w_n"]
    out.check("6.6.wn_no_w", "w_n(X) independent of the forcing frequency (10 vs 1000 rad/s)",
              0.0, float(abs(a - b)), 1e-12)
    # 6.7 roots
    ci = tm.system(inp, 3.0, 1.0, Damper.ILLUSTRATIVE)
    for crit, w, exp in ((H, 150.0, (0.457944, 2.260309, 2.653543)),
                         (H, 200.0, (0.250825, 3.261196, 3.357830)),
                         (E, 150.0, (0.452444, 2.847311, 3.198142)), (E, 200.0, (0.250343,))):
        r = pl.forced_roots(ci, 2060.0, [w], crit)
        spec(f"6.7.count.{crit}.{w:g}", f"number of roots at {w:g} rad/s, {crit}",
                  len(exp), len(r.X), 0)
        for i, (e, g) in enumerate(zip(exp, r.X * 1e3, strict=False)):
            spec(f"6.7.root{i}.{crit}.{w:g}", f"root {i} (mm) at {w:g} rad/s, {crit}", e, g,
                      5e-7)
        if len(r.X) == 3:
            spec(f"6.7.stability.{crit}.{w:g}", "stable, unstable, stable (1 = pattern holds)",
                      1.0, float(list(r.stable) == [True, False, True]), 0)
    se = tm.system(inp, 1.0, 0.2)
    r = pl.forced_roots(se, 2060.0, [70.0], E)
    XD = (2060.0 / (float(pl.gamma_factor(0.2)) * se.c_n * 70.0**0.2)) ** 5
    spec("6.7.endpoint.count", "endpoint case: one root", 1, len(r.X), 0)
    spec("6.7.endpoint.X", "endpoint case: the root is X_D = 1.778e-11 m", XD,
              float(r.X[0]) if len(r.X) else 0.0, 1e-6, rel=True)
    spec("6.7.endpoint.spec", "endpoint case X (spec, 4 digits)", 1.778e-11,
              float(r.X[0]) if len(r.X) else 0.0, 5e-4, rel=True)
    # 6.7 / 6.8 second methods for every m = 3, n = 1 case: the cubic in X^2 (roots) and
    # its discriminant (folds); the root scan refines in ln X to 1e-15, fsolve to 1e-13
    fd = ctx["folds"]
    f = inp.forced_response
    for case in f.cases:
        if (case.m, case.n) != (3.0, 1.0):
            continue
        s = tm.system(inp, 3.0, 1.0, case.damper)
        for P in case.P:
            for crit in f.criteria:
                tag = f"{case.damper}.P{P:g}.{crit}"
                ws = f.omega[:: max(1, len(f.omega) // 24)]
                r = pl.forced_roots(s, P, ws, crit, decades=f.decades, samples=f.samples)
                dev = max(_oracle_dev(r.X[r.index == i], pl.cubic_oracle_roots(s, P, w, crit))
                          for i, w in enumerate(ws))
                out.check(f"6.7.oracle.{tag}", f"root scan vs cubic oracle at {len(ws)} "
                          "frequencies, max relative difference", 0.0, dev, 1e-9)
                got = sorted(fd[(fd.criterion == str(crit)) & (fd.damper == str(case.damper))
                                & (fd.m == 3.0) & (fd.n == 1.0) & (fd.P_N == P)].w_rad_s)
                disc = pl.cubic_discriminant_folds(s, P, f.omega[0], f.omega[-1], crit)
                for i, g in enumerate(got):
                    near = float(disc[np.argmin(np.abs(disc - g))]) if len(disc) else math.nan
                    out.check(f"6.8.fold{i}.{tag}.disc", "root-count fold vs cubic "
                              "discriminant (rad/s)", near, g, 1e-7, rel=True)
                # a fold pair the discriminant finds with a grid point inside is not missed
                # the discriminant's folds inside the grid, less the pairs of a band so
                # narrow that no grid point lies inside it (the root count cannot see them)
                inside = [d for d in disc if f.omega[0] < d < f.omega[-1]]
                seen, i = 0, 0
                while i < len(inside):
                    if i + 1 < len(inside) and not np.any((f.omega > inside[i])
                                                          & (f.omega < inside[i + 1])):
                        i += 2
                        continue
                    seen, i = seen + 1, i + 1
                out.check(f"6.8.fold_count.{tag}", "folds found by the root count, against the "
                          "discriminant's folds inside the grid (less bands narrower than the "
                          "grid spacing)", seen, len(got), 0)
    sel = fd[(fd.m == 3.0) & (fd.n == 1.0) & (fd.damper == "illustrative") & (fd.P_N == 2060.0)]
    for crit, exp in ((H, (115.5385, 208.1480)), (E, (107.9034, 188.0949))):
        got = sorted(sel[sel.criterion == crit].w_rad_s)
        for i, e in enumerate(exp):
            g = got[i] if i < len(got) else math.nan
            spec(f"6.8.fold{i}.{crit}", f"fold frequency (rad/s), {crit}", e, g, 5e-5)
    hb = sel[sel.criterion == H].sort_values("w_rad_s")
    for i, (ex, ej) in enumerate(((1.12e-3, 2.199e-3), (3.445e-3, 0.231e-3))):
        spec(f"6.8.fold_X{i}", "fold amplitude (HB)", ex,
             float(hb.X_m.iloc[i]) if len(hb) > i else math.nan, 0.005e-3)
        spec(f"6.8.jump_X{i}", "amplitude jumped to (HB)", ej,
             float(hb.X_jump_m.iloc[i]) if len(hb) > i else math.nan, 0.0005e-3)
    jumps = {j["direction"]: j for j in tdm.jumps(ctx["td"]["td_sweep"])}
    ctx["jumps"] = list(jumps.values())
    for d, (wf, wt, xf, xt) in (("up", (208.75, 209.0, 3.375e-3, 0.229e-3)),
                                ("down", (116.0, 115.75, 1.044e-3, 2.134e-3))):
        j = jumps.get(d, {"w_from": math.nan, "w_to": math.nan, "X_from_m": math.nan,
                          "X_to_m": math.nan})
        spec(f"6.8.jump_{d}.w_from", f"time-domain {d}-sweep jump: last w before", wf,
                  j["w_from"], 1e-9)
        spec(f"6.8.jump_{d}.w_to", f"time-domain {d}-sweep jump: first w after", wt,
                  j["w_to"], 1e-9)
        spec(f"6.8.jump_{d}.X_from", f"{d}-sweep X_1 before the jump", xf, j["X_from_m"],
                  0.005, rel=True)
        spec(f"6.8.jump_{d}.X_to", f"{d}-sweep X_1 after the jump", xt, j["X_to_m"], 0.005,
                  rel=True)
    un = ctx["td"]["td_unstable"]
    for w, land, x in ((150.0, "upper", 2.583e-3), (180.0, "lower", 0.3111e-3)):
        row = un[un.w_rad_s == w]
        ok = len(row) and row.lands_on.iloc[0] == land
        spec(f"6.8.unstable.{w:g}", f"start on the middle root at {w:g} rad/s lands on the "
                  f"{land} branch (1 = yes)", 1.0, float(bool(ok)), 0)
        spec(f"6.8.unstable.{w:g}.X", "its X_1", x, _first(row, "X_1_m"), 0.005, rel=True)
    sw = ctx["td"]["td_sweep"]
    up = sw[(sw.direction == "up") & (sw.w_rad_s == 208.75)] if len(sw) else sw
    spec("P2.TR_1_208.75", "upper branch at 208.75 rad/s: TR_1", 14.72, _first(up, "TR_1"),
         0.005, rel=True)
    spec("P2.TR_pk_208.75", "upper branch at 208.75 rad/s: TR_pk", 21.44, _first(up, "TR_pk"),
         0.005, rel=True)
    # 6.9
    for _, row in td.iterrows():
        if row.case not in TD69:
            continue
        for name, exp, got in zip(("X_pp", "X_1", "TR_1", "TR_pk"), TD69[row.case],
                                  (row.X_pp_m * 1e3, row.X_1_m * 1e3, row.TR_1, row.TR_pk),
                                  strict=True):
            spec(f"6.9.{row.case}.{name}", f"{row.case} {name} (time domain, spec 6.9)",
                      exp, got, 0.005, rel=True)
        spec(f"6.9.{row.case}.converged", f"{row.case} reached a periodic steady state "
             "(1 = yes)", 1.0, float(row.steady_state == "periodic"), 0)
    ok = td[td.n >= 0.5]
    spec("6.9.hb_within_4pct", "harmonic balance within 4 % of X_1 for n >= 0.5 (max |err|)",
              0.0, float(ok.err_hb.abs().max()) if len(ok) else math.nan, 0.04)
    spec("6.9.energy_max_err", "energy criterion: max error vs X_1 (spec: up to +24 %)",
              0.238, float(ok.err_energy.max()) if len(ok) else math.nan, 0.005)
    # 6.10
    ov = ctx["td"]["td_overlay"]
    for (n, crit, r), vals in TD610.items():
        row = ov[(ov.n == n) & (ov.criterion == crit) & (ov.r == r)]
        for name, exp in zip(("X_pp_over_X", "X_1_over_X", "TR_1", "TR_pk"), vals, strict=True):
            spec(f"6.10.n{n:g}.{crit}.r{r:g}.{name}", f"overlay n = {n:g}, {crit}, r = {r:g}: "
                      f"{name}", exp, _first(row, name), 0.005, rel=True)
    # 6.11 regularization: the regularized damper differs from the power law only for
    # |v| < eps, a fraction ~ eps/V of the cycle with a force ~ c eps^n: the dissipated
    # energy, and so X_1, change by a relative ~ (eps/V)^(n+1) (the larger eps dominates).
    # Below n = 0.5 the damper is close to dry friction: the motion can dwell near v = 0
    # (stick phases), where the estimate does not hold; there the check is the spec's
    # number for the defaults (pinned) and the table shows the difference for any input.
    e_chk = tdi.regularization_check_rel
    for _, row in td[(td.n < 1) & (td.steady_state == "periodic")].iterrows():
        diff = abs(row.X_1_eps_check_m / row.X_1_m - 1)
        what = (f"{row.case}: eps {e_chk:g} vs {tdi.regularization_rel:g} X w, "
                "|X_1 ratio - 1|")
        if row.n >= 0.5:
            tol = 2 * e_chk ** (row.n + 1) + 10 * tdi.steady_state_tol
            out.check(f"6.11.{row.case}", what + " (tolerance 2 (eps/V)^(n+1))", 0.0, diff, tol)
        else:
            spec(f"6.11.{row.case}", what + " (n < 0.5: the spec's bound for the defaults)",
                 0.0, diff, 2e-4)
    # accuracy of the compiled integrator vs solve_ivp
    ref = inp.time_domain.reference
    for cid in ref.cases:
        run = tdm.case_run(inp, ctx["plan"], cid)
        row = td[td.case == cid]
        if run is None or not len(row):
            continue
        # the reference starts from the compiled final state: both then converge to the same
        # attractor, and a compiled-integrator error shows as a different steady state
        run = {**run, "x0": float(row.x_end.iloc[0]), "v0": float(row.v_end.iloc[0])}
        rs = tdm.reference_solve(run, rtol=ref.rtol, atol=ref.atol, method=ref.method,
                                 tol=inp.time_domain.steady_state_tol, max_periods=inp.time_domain.max_periods,
                                 samples=inp.time_domain.samples_per_period)
        if row.steady_state.iloc[0] != "periodic":
            continue
        # both settle to tol per period; each integrates with its rtol over ~steps/period
        tol = 100 * (inp.time_domain.rtol + inp.time_domain.steady_state_tol)
        out.check(f"acc.{cid}.X_1", f"{cid}: compiled integrator vs solve_ivp {ref.method} "
                  f"(rtol {ref.rtol:g}), X_1", rs["X_1"], float(row.X_1_m.iloc[0]), tol, rel=True)
        out.check(f"acc.{cid}.TR_pk", f"{cid}: compiled vs solve_ivp, TR_pk", rs["TR_pk"],
                  float(row.TR_pk.iloc[0]), tol, rel=True)
    # F1, F2, F4, P4
    s3 = tm.system(inp, 3.0, 1.0)
    for X, e in ((1e-3, 49.27), (5e-3, 246.33), (1e-2, 492.66)):
        spec(f"F1.wn_m3_{X * 1e3:g}mm", f"w_n(m = 3) at {X * 1e3:g} mm, energy", e,
                  float(s3.w_n(X, E)), 0.005)
    for m, e in ((3.0, 1.414), (2.0, 1.5), (0.5, 1.778)):
        got = inp.spring.ref_deflection * float(pl.kappa(m, E)) ** (-1 / (m - 1))
        spec(f"F1.cross_m{m:g}", "w_n crosses the m = 1 line at X_ref kappa^(-1/(m-1)) (mm)",
                  e, got * 1e3, 5e-4)
    ts = ctx["tr_sum"]
    for m, vals in F2.items():
        row = ts[(ts.figure == "fig_3_10") & (ts.criterion == E) & (ts.m == m) & (ts.X_m == 1e-2)]
        for name, exp in zip(("TR_max", "r_peak", "TR_2", "TR_3"), vals[:4], strict=True):
            spec(f"F2.m{m:g}.{name}", f"Fig. 3.10, X = 10 mm, m = {m:g}: {name}", exp,
                      _first(row, name), 5e-5)
    for X, (e_e, e_h) in F4.items():
        for crit, e in ((E, e_e), (H, e_h)):
            row = ts[(ts.figure == "fig_3_12") & (ts.criterion == crit) & np.isclose(ts.X_m, X)]
            spec(f"F4.{crit}.{X * 1e3:g}mm", f"Fig. 3.12 TR_max at {X * 1e3:g} mm, {crit}", e,
                      _first(row, "TR_max"), 5e-5)
    for (m, n, P), vals in P4.items():
        t, _ = single_root_tr(inp, m, n, Damper.SOURCE, P, np.asarray(P4_W))
        for w, e, g in zip(P4_W, vals, t, strict=True):
            spec(f"P4.m{m:g}n{n:g}.P{P:g}.w{w:g}", f"TR_1 (HB) m = {m:g}, n = {n:g}, P = "
                      f"{P:g} N at {w:g} rad/s", e, float(g), 5e-4)
    # multi-harmonic balance
    mf = ctx["mh_folds"]
    h1 = sorted(mf[(mf.m == 3.0) & (mf.n_harmonics == 1)].w_rad_s)
    for i, e in enumerate((115.5385, 208.1480)):
        g = [x for x in h1 if abs(x - e) < 20]
        spec(f"MH.H1.fold{i}", "one-harmonic continuation fold = analytic HB fold (rad/s)",
                  e, g[0] if g else math.nan, 0.002, rel=True)
    hmax = max(inp.multi_harmonic.n_harmonics)
    hm = sorted(mf[(mf.m == 3.0) & (mf.n_harmonics == hmax)].w_rad_s)
    for i, (lo, hi) in enumerate(((115.75, 116.0), (208.75, 209.0))):
        g = [x for x in hm if lo - 5 < x < hi + 5]
        mid = 0.5 * (lo + hi)
        spec(f"MH.H{hmax}.fold{i}", f"{hmax}-harmonic fold inside the time-domain jump "
                  f"interval [{lo:g}, {hi:g}] (+/- 0.15 rad/s)", mid, g[-1] if g else math.nan,
                  0.5 * (hi - lo) + 0.15)
    # every time-domain case on a continued path that is T-periodic and symmetric (odd
    # harmonics can represent it): the highest harmonic count against the time domain, the
    # tolerance the truncation estimate |X(H_max) - X(H_prev)| (twice) plus the settling
    mt = ctx["mh_td"]
    tdall = pd.concat([td, ctx["td"]["td_mh_check"]], ignore_index=True)
    hs = sorted(inp.multi_harmonic.n_harmonics)
    if len(mt):
        for r in mt[mt.n_harmonics == hs[-1]].itertuples():
            t = tdall[tdall.case == r.case]
            if not len(t) or t.steady_state.iloc[0] != "periodic" \
                    or t.X_2_m.iloc[0] > 1e-3 * t.X_1_m.iloc[0] \
                    or not getattr(r, "converged", True) or not getattr(r, "on_path", True):
                continue
            prev = mt[(mt.case == r.case) & (mt.n_harmonics == (hs[-2] if len(hs) > 1 else hs[-1]))]
            for name in ("X_1", "X_pp"):
                h = float(getattr(r, f"{name}_m"))
                trunc = abs(h - _first(prev, f"{name}_m")) / h if len(prev) and len(hs) > 1 \
                    else 0.01
                # plus the AFT sampling error (the AFT convergence table, else its bound 2e-3)
                aft = ctx.get("stab", {}).get("aft_convergence")
                sel = aft[(aft.m == r.m) & (aft.n == r.n) & (aft.N == inp.multi_harmonic.aft_samples)] \
                    if aft is not None and len(aft) and "N" in aft else None
                e_aft = float(np.nanmax(np.abs(np.r_[sel.err_X_1, sel.err_X_pp]))) \
                    if sel is not None and len(sel) else 2e-3
                if r.n < 0.5:  # near dry friction: the AFT study's bound (0.17 % at n = 0.2)
                    e_aft = max(e_aft, 2e-3)
                # X_pp is the maximum of a sampled orbit (AFT samples, time-domain samples per
                # period): a sampled peak is low by up to 1 - cos(pi/N) ~ (pi/N)^2/2
                n_s = min(inp.multi_harmonic.aft_samples, inp.time_domain.samples_per_period)
                e_peak = (math.pi / n_s) ** 2 / 2 if name == "X_pp" else 0.0
                tol = 2 * trunc + 2 * e_aft + e_peak + 10 * inp.time_domain.steady_state_tol \
                    + 1e-6
                out.check(f"MH.{r.case}.{name}", f"{r.case} (T-periodic, symmetric time domain): "
                          f"{hs[-1]}-harmonic balance vs time domain, {name} (tolerance: twice "
                          "the last harmonic increment)", float(getattr(r, f"{name}_td_m")), h,
                          tol, rel=True)
