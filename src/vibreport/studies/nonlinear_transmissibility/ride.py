"""Road (base) input in the ride band, and the claims of the stability analysis.

Wires :mod:`.base_excitation` (harmonic road transmissibility, ISO 2631 ``a_w`` on an ISO
8608 road) for the source's reading (no preload) and, with ``base_excitation.gravity >
0``, about the static operating point under ``M g``; and turns the tables of
:mod:`.stability` and :mod:`.base_excitation` into the page's verdicts.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from . import base_excitation as bx
from .frame import claim, progress
from .inputs import Inputs

STAB_CAPTIONS = {
    "mh_stability": ("Floquet stability of every multi-harmonic path point: Hill's method on the "
                     "harmonic-balance Jacobian where its truncation is resolved, else the discrete "
                     "monodromy along the orbit; mu_max the largest multiplier, stable_det the "
                     "det(dR/dq) label it replaces."),
    "mh_bifurcations": ("Bifurcations on the multi-harmonic paths: folds, symmetry breaking (a real "
                        "multiplier through +1 on the symmetric branch), period doubling (-1), "
                        "Neimark-Sacker (a complex pair), located between path points; the "
                        "largest harmonic count (the converged orbit) first: a row of fewer "
                        "harmonics describes that truncation's own orbit (a 1-harmonic "
                        "'symmetry breaking' need not exist in the true system)."),
    "mh_attractors": ("Time-domain attractors started (perturbed) on the symmetric multi-harmonic "
                      "solution at the check frequencies: type, period, mean offset; X_pp, "
                      "X_1, TR_1 and TR_pk over the attractor's periods (2048 samples each)."),
    "mh_asymmetric_branch": ("The asymmetric branch (mean term and even harmonics) continued "
                             "through the first period-1 asymmetric attractor (branch switching)."),
    "mh_subharmonic": "Search for the 1/3 subharmonic near w = 3 w_n0.",
    "mh_stability_check": ("Second method: Hill's method against the discrete monodromy at probe "
                           "points of each path."),
    "mh_asymmetric_bifurcations": "Bifurcations on the asymmetric branches (period doubling).",
    "aft_convergence": "Convergence of the multi-harmonic amplitudes in the AFT sample count.",
}

CAPTIONS = {
    "ride_harmonic": ("Harmonic road input of amplitude Y: displacement and acceleration "
                      "transmissibility of the body, suspension travel and Floquet stability by "
                      "full harmonic balance (mean and all harmonics), each design, without and "
                      "with the gravity preload."),
    "ride_ranking": ("ISO 2631 weighted r.m.s. body acceleration a_w on one seeded ISO 8608 road "
                     "realisation (compiled RK4), ranked per preload setting; travel r.m.s. and "
                     "maximum, and the ride-band peak of the harmonic transmissibility; "
                     "T_disp_1_peak is the largest over the harmonic window; where "
                     "peak_at_window_edge is True it lies at an edge of the window and is no "
                     "located peak: at the bottom the quasi-static limit, at the top a branch "
                     "still rising (a resonance above the window, or none: with the lower "
                     "coefficient the power-law damper does not bound the resonant branch, "
                     "whose amplitude grows with the frequency; see ride_harmonic)."),
    "ride_static": "Static operating point of each design under the weight M g.",
    "ride_check": ("Second method: time-domain a_w of the linear suspension against the exact "
                   "spectral a_w on the same road realisation."),
}


EMPTY_STAB = {k: pd.DataFrame() for k in STAB_CAPTIONS}
EMPTY_BASE = {k: pd.DataFrame() for k in CAPTIONS}


#: the errors of a numerical method that fails for an input (not a defect of the code path)
METHOD_ERRORS = (ArithmeticError, ValueError, np.linalg.LinAlgError, RuntimeError, KeyError,
                 IndexError)


def attempt(fn) -> tuple:
    """``(fn(), None)``, or ``(None, error)`` if the method fails (:data:`METHOD_ERRORS`)."""
    try:
        with np.errstate(all="ignore"):
            return fn(), None
    except METHOD_ERRORS as err:
        return None, err


def guarded(stage: str, fn, empty: dict, out, *, attempted: tuple | None = None) -> dict:
    """``fn()``, or ``empty`` tables and a claim naming the failure if the method fails.

    A numerical method that fails for an input (an overflow of a monodromy, a singular
    Jacobian) must not stop the study: the page then says that this analysis is not
    available for these inputs, and why, and the rest stands. ``attempted``: the
    :func:`attempt` of ``fn`` already made (in a worker process); ``fn`` is then not run.
    """
    value, err = attempt(fn) if attempted is None else attempted
    if err is None:
        return value
    key = "failed_" + "_".join(stage.split()[:2])
    claim(out, key, f"The {stage} could not be computed for these inputs "
          f"({type(err).__name__}: {str(err).splitlines()[0][:160]}); the page omits it.",
          verdict="not computed")
    return {k: v.copy() for k, v in empty.items()}


def tables(inp: Inputs) -> dict[str, pd.DataFrame]:
    """``ride_harmonic``, ``ride_ranking``, ``ride_static``, ``ride_check``."""
    b = inp.base_excitation
    settings = [None] + ([b.gravity] if b.gravity > 0 else [])
    harm, rank, static, check = [], [], [], []
    for g in progress(settings, "road input (base excitation)", total=len(settings)):
        t = bx.base_tables(inp, Y=b.Y, road_class=b.road_class, v=b.speed, f_band=b.f_band_Hz,
                           duration=b.duration, seed=b.seed, g=g, candidates=b.candidates,
                           w_factors=b.w_factors, H=b.harmonics)
        harm.append(t["base_transmissibility"])
        r = t["base_ride"].copy()
        # the ride-band peak of each design's harmonic transmissibility
        h = t["base_transmissibility"]
        band = h[(h.f_Hz >= b.ride_band_Hz[0]) & (h.f_Hz <= b.ride_band_Hz[1])]
        pk = band.groupby("design").T_disp_1.max()
        r["T_disp_1_ride_band_max"] = r.design.map(pk)
        rank.append(r)
        if len(t["base_static"]):
            static.append(t["base_static"])
        if "base_ride_check" in t:
            check.append(t["base_ride_check"])
    cat = lambda x, cols=None: (pd.concat(x, ignore_index=True) if x else  # noqa: E731
                                pd.DataFrame(columns=cols or []))
    return {"ride_harmonic": cat(harm), "ride_ranking": cat(rank),
            "ride_static": cat(static, ["design", "x_s_m", "k_t_N_m", "w_t_rad_s", "f_t_Hz"]),
            "ride_check": cat(check, ["design", "a_w_time_domain", "a_w_spectral", "rel_diff"])}


def ride_claims(out, inp: Inputs, ctx) -> None:
    """The bold answer: road input in the ride band, both preload settings."""
    b = inp.base_excitation
    rk = ctx["base"]["ride_ranking"]
    if not len(rk):
        return
    parts, verdicts = [], []
    for grav, g in rk.groupby("gravity", sort=True):
        g = g.set_index("design")
        if "source design" not in g.index or "linear" not in g.index:
            continue
        d, lin = g.loc["source design"], g.loc["linear"]
        best = g.sort_values("rank").index[0]
        v = "better" if d.a_w_m_s2 < lin.a_w_m_s2 else "worse"
        # one seeded road, paired: a gap below 5 % ranks the designs but is small
        v = f"slightly {v}" if abs(d.a_w_m_s2 / lin.a_w_m_s2 - 1) < 0.05 else v
        verdicts.append(v)
        setting = (f"about the static point under $M g$ ($g$ = {b.gravity:g} m/s$^2$)" if grav
                   else "without preload (the source's reading)")
        parts.append(
            f"{setting}: $a_w$ = {d.a_w_m_s2:.3g} m/s$^2$ for the source's design against "
            f"{lin.a_w_m_s2:.3g} for the linear suspension ({v}); the best candidate is "
            f"{best} ($a_w$ = {g.loc[best].a_w_m_s2:.3g} m/s$^2$, {g.loc[best].comfort_band}); "
            f"largest displacement transmissibility in the ride band {d.T_disp_1_ride_band_max:.3g} "
            f"(design) and {lin.T_disp_1_ride_band_max:.3g} (linear), suspension travel up to "
            f"{d.travel_max_m * 1e3:.3g} mm (design) and {lin.travel_max_m * 1e3:.3g} mm (linear)")
    if not parts:
        return
    base = {v.replace("slightly ", "") for v in verdicts}
    verdict = ("depends on the preload" if len(base) > 1 else
               verdicts[-1] if len(set(verdicts)) == 1 else f"slightly {base.pop()}")
    claim(out, "answer_base", (
        f"Answer for the {inp.mass:g} kg vehicle under road input (ISO 8608 class "
        f"{b.road_class} at {b.speed:g} m/s, ISO 2631 weighted r.m.s. acceleration, "
        f"{b.f_band_Hz[0]:g}-{b.f_band_Hz[1]:g} Hz; ride band {b.ride_band_Hz[0]:g}-"
        f"{b.ride_band_Hz[1]:g} Hz): the source's design rides **{verdict}** than the linear "
        "suspension with the source's damper; " + "; ".join(parts) + ". The model is the "
        "source's single mass on the suspension, without a tyre or a seat, and with the "
        "source's very stiff damper the body follows the road: these a_w values rank the "
        "designs against each other and are not comfort levels of a real vehicle. The verdict at "
        f"{ctx['decision']['w_isolation_rad_s']:.3g} rad/s below applies to a harmonic force on "
        "the mass above the ride band, not to road input."), verdict=verdict,
        value=float(rk[rk.design == "source design"].a_w_m_s2.iloc[-1]), unit="m/s^2",
        evidence=["table:ride_ranking", "table:ride_harmonic"])
    chk = ctx["base"]["ride_check"]
    if len(chk):
        e = float(chk.rel_diff.abs().max())
        left = float(chk.transient.iloc[0]) if "transient" in chk else 0.0
        out.check("ride.aw_linear_spectral", "linear suspension: time-domain a_w (RK4) vs exact "
                  "spectral a_w on the same road (RK4 4th order at h = 1/(4 fs): 2e-3, plus "
                  "twice the transient left, the change of a_w between the run's two passes)",
                  float(chk.a_w_spectral.iloc[0]), float(chk.a_w_time_domain.iloc[0]),
                  2e-3 + 2 * left, rel=True,
                  # the 2e-3 holds for the source's system; for a stiffer spring and damper
                  # the weighting filter's discretisation error near f_band[1] is larger
                  # (0.35 % seen) and has no estimate yet: pinned to the defaults
                  pinned_to=["system", "base_excitation"])
        _ = e


def stability_claims(out, inp: Inputs, ctx) -> None:
    st = ctx["stab"]
    stab, bif, att = st["mh_stability"], st["mh_bifurcations"], st["mh_attractors"]
    if len(stab):
        hmax = int(stab.n_harmonics.max())
        s = stab[stab.n_harmonics == hmax]
        wrong = s[s.stable != s.stable_det]
        kinds = bif[bif.n_harmonics == hmax].kind.value_counts().to_dict() if len(bif) else {}
        ktxt = ", ".join(f"{v} {k}" for k, v in sorted(kinds.items())) or "none"
        claim(out, "stability", (
            f"Floquet stability (Hill's method, cross-checked by the discrete monodromy) of the "
            f"{hmax}-harmonic paths: bifurcations {ktxt}; at {len(wrong)} of {len(s)} path points "
            "the sign of det(dR/dq) gives the wrong stability (it sees folds only)."),
            verdict=f"{len(wrong)} points relabelled", value=len(wrong),
            evidence=["table:mh_stability", "table:mh_bifurcations"])
    for i, a in enumerate(att.itertuples() if len(att) else ()):
        sym = "unstable" if not a.stable else "stable"
        off = (f"mean offset {a.mean_offset_m * 1e3:.3g} mm" if abs(a.mean_offset_m) > 1e-6 * a.X_pp_m
               else "no mean offset")
        claim(out, f"attractor_{i + 1}", (
            f"At {a.w_rad_s:g} rad/s ({a.w_rad_s / (2 * math.pi):.3g} Hz; $m = {a.m:g}$, "
            f"$n = {a.n:g}$) the symmetric {int(a.n_harmonics)}-harmonic solution ($X_1$ = "
            f"{a.X_1_hb_m * 1e3:.4g} mm) is {sym} (largest multiplier {a.mu_max:.4g}); started "
            + (f"on it, the time domain settles on a {a.attractor} orbit ("
               if not str(a.attractor).startswith("none") else
               f"on it, the time domain finds no periodic orbit ({a.attractor}; over the "
               f"periods reached: ")
            + f"{off}, $X_{{pp}}$ = "
            f"{a.X_pp_m * 1e3:.4g} mm" + (
                f", peak transmitted force {a.TR_pk:.3g} $P$ against a first harmonic of "
                f"{a.TR_1:.3g} $P$" if "TR_pk" in att.columns and np.isfinite(a.TR_pk) else "")
            + ")" + (". The route to this period (a period-doubling cascade or another "
                     "bifurcation of the asymmetric branch) is not located"
                     if a.period > 2 else "") + "."),
            verdict=str(a.attractor), value=float(a.mu_max),
            evidence=["table:mh_attractors", "table:mh_stability"])
    br = st.get("mh_asymmetric_branch")
    if br is not None and len(br):
        claim(out, "asymmetric_branch", (
            f"Branch switching: the asymmetric branch through the attractor spans "
            f"{br.w_rad_s.min():.4g}-{br.w_rad_s.max():.4g} rad/s with a mean offset up to "
            f"{np.abs(br.mean_m).max() * 1e3:.3g} mm; stable at {int(br.stable.sum())} of "
            f"{len(br)} points."), verdict="continued", evidence=["table:mh_asymmetric_branch"])
    sub = st.get("mh_subharmonic")
    if sub is not None and len(sub):
        found = sub[sub.found & sub.stable] if "found" in sub else sub.iloc[0:0]
        found = found.assign(_k=found.X_sub_m.round(7)).drop_duplicates(["w_rad_s", "_k"])
        claim(out, "subharmonic", (
            "1/3 subharmonic near $3\\omega_{n0}$: " + (
                "stable ones at " + ", ".join(f"{w:.4g} rad/s ($X_{{sub}}$ = {x * 1e3:.3g} mm)"
                                             for w, x in zip(found.w_rad_s, found.X_sub_m,
                                                             strict=True))
                if len(found) else "none found") + "."),
            verdict=f"{len(found)} stable", value=len(found), evidence=["table:mh_subharmonic"])
    aft = st.get("aft_convergence")
    if aft is not None and len(aft):
        e = aft[aft.N == inp.multi_harmonic.aft_samples]
        if len(e):
            worst = float(np.nanmax(np.abs(np.r_[e.err_X_1, e.err_X_pp])))
            claim(out, "aft", (f"With {inp.multi_harmonic.aft_samples} AFT samples the "
                               f"multi-harmonic amplitudes are within {worst:.2%} of the largest "
                               "sample count."), verdict=f"within {worst:.2%}", value=worst,
                  evidence=["table:aft_convergence"])


def cusp_table(inp: Inputs, solved: dict) -> pd.DataFrame:
    """The fold curve in the force amplitude down to the cusp, for every continued case with
    folds (4 harmonics at most: the cusp lies at small amplitude), and the jump-free damper
    coefficient at the case's force from the exact power-law scaling."""
    from vibreport.numerics import fold_continuation as fc

    from .transmissibility import system

    rows = []
    for (m, n, damper, P, H), (prob, p) in solved.items():
        hs = sorted(h for (m2, n2, d2, P2, h) in solved if (m2, n2, d2, P2) == (m, n, damper, P))
        use = max([h for h in hs if h <= 4] or hs[:1])
        if H != use or m == 1.0:
            continue
        folds = fc.path_folds(prob, p)
        folds = folds[folds.converged] if len(folds) else folds
        if not len(folds):
            continue
        f = folds.sort_values("w_rad_s").iloc[-1]  # the upper (primary) fold
        fp = fc.locate_fold(prob, p.q[int(f["index"])], float(p.w[int(f["index"])]))
        curve, cusp = fc.fold_curve(prob, fp, P_min=1e-4 * P)
        if cusp is None or not (math.isfinite(cusp["P_N"]) and cusp["P_N"] > 0):
            continue  # no cusp at a positive force on this fold curve
        s = system(inp, m, n, damper)
        b = fc.cusp_exponent(m, n)
        if not (math.isfinite(b) and b != 0):
            continue
        c_free = s.c_n * (P / cusp["P_N"]) ** (-1.0 / b)
        if isinstance(c_free, complex) or not math.isfinite(c_free) or not c_free > 0:
            continue
        rows.append({"m": m, "n": n, "damper": damper, "P_N": P, "n_harmonics": H,
                     "P_cusp_N": cusp["P_N"], "w_cusp_rad_s": cusp["w_rad_s"],
                     "f_cusp_Hz": cusp["f_Hz"], "c_n": s.c_n, "c_jump_free": c_free,
                     "curve_points": len(curve)})
    return pd.DataFrame(rows, columns=["m", "n", "damper", "P_N", "n_harmonics", "P_cusp_N",
                                       "w_cusp_rad_s", "f_cusp_Hz", "c_n", "c_jump_free",
                                       "curve_points"])


def cusp_claims(out, ctx) -> None:
    cu = ctx.get("cusp")
    if cu is None or not len(cu):
        return
    parts = [f"$m = {r.m:g}$, $n = {r.n:g}$ ({r.damper} damper): the jumps vanish below "
             f"$P$ = {r.P_cusp_N:.4g} N (cusp at {r.w_cusp_rad_s:.4g} rad/s, {r.f_cusp_Hz:.3g} Hz, "
             f"{int(r.n_harmonics)} harmonics); at {r.P_N:g} N a damper coefficient above "
             f"{r.c_jump_free:.4g} (now {r.c_n:.4g}) gives a jump-free suspension"
             for r in cu.itertuples()]
    claim(out, "cusp", "Fold continuation in the force amplitude: " + "; ".join(parts) + ".",
          verdict="jump-free above c = " + f"{cu.c_jump_free.iloc[0]:.3g}",
          value=float(cu.c_jump_free.iloc[0]), evidence=["table:mh_cusp"])
