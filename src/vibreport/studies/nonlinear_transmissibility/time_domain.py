"""Time-domain validation (spec 2.7, 6.8-6.11): all runs in one compiled call."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import integrate

from vibreport.numerics import periodic_response as pr
from vibreport.numerics import power_law as pl
from vibreport.shards import weighted_rows

from .frame import announce, progress
from .inputs import Criterion, Inputs
from .transmissibility import system

HB, EN = Criterion.HARMONIC_BALANCE, Criterion.ENERGY


def _phase(s, X, w, criterion):
    S = s.k_eq(X, criterion) * X - s.M * w * w * X
    D = s.c_eq(X, w) * w * X
    return math.atan2(float(D), float(S))


def _run(inp: Inputs, s, P, w, X, criterion=HB, *, eps_rel=None, start=True):
    eps_rel = inp.time_domain.regularization_rel if eps_rel is None else eps_rel
    r = {"M": s.M, "k": s.k_m, "m": s.m, "c": s.c_n, "n": s.n, "P": P, "w": w, "X": X,
         "eps": eps_rel * X * w if s.n < 1 else 0.0}
    if start:
        phi = _phase(s, X, w, criterion)
        r["x0"], r["v0"] = -X * math.sin(phi), X * w * math.cos(phi)
    return r


def _roots(inp, s, P, w, criterion):
    r = pl.forced_roots(s, P, [w], criterion, decades=inp.forced_response.decades,
                        samples=inp.forced_response.samples)
    return r.X, r.stable


def _tr(s, X, w, criterion):
    return float(X * np.hypot(s.k_eq(X, criterion), s.c_eq(X, w) * w))


@dataclass
class Plan:
    lanes: list
    tags: list  # (kind, info) per lane


def sweep_hb_folds(inp: Inputs, folds: pd.DataFrame | None = None) -> list[float]:
    """The sweep case's harmonic-balance fold frequencies (rad/s), where the sweep refines.

    Read from ``folds`` (the folds table of :func:`.forced.roots_table`) or, without
    it (a shard job), by the same computation for the sweep case alone: the same
    numbers, and none if the sweep case is not among ``forced_response.cases``.
    """
    sw = inp.time_domain.sweep
    if folds is not None:
        return folds[(folds.criterion == str(HB)) & (folds.m == sw.m) & (folds.n == sw.n)
                     & (folds.damper == str(sw.damper)) & (folds.P_N == sw.P)].w_rad_s.tolist()
    f = inp.forced_response
    out = []
    for case in f.cases:
        if (case.m, case.n, case.damper) != (sw.m, sw.n, sw.damper) or HB not in f.criteria:
            continue
        s = system(inp, case.m, case.n, case.damper)
        for P in case.P:
            if P != sw.P:
                continue
            r = pl.forced_roots(s, P, f.omega, HB, decades=f.decades, samples=f.samples)
            if np.any(r.count > 1):
                out += [float(fo["w"]) for fo in pl.folds(s, P, f.omega, HB, roots=r,
                                                          decades=f.decades, samples=f.samples)]
    return out


def plan(inp: Inputs, hb_folds: list[float]) -> Plan:
    """Every lane of the time-domain part; ``hb_folds`` are the sweep case's HB folds (rad/s)."""
    lanes, tags = [], []
    cid = 0
    for p in inp.time_domain.points:
        s = system(inp, p.m, p.n, p.damper)
        Xh, st = _roots(inp, s, p.P, p.w, HB)
        Xe, ste = _roots(inp, s, p.P, p.w, EN)
        stab, stab_e = Xh[st], Xe[ste]
        for b, X in enumerate(stab):
            cid += 1
            branch = "-" if len(stab) == 1 else ("lower" if b == 0 else "upper")
            if len(stab_e) == len(stab):
                xe = stab_e[b]
            else:
                xe = stab_e[np.argmin(np.abs(np.log(stab_e / X)))]
            info = {"case": f"T{cid}", "m": p.m, "n": p.n, "damper": str(p.damper), "P_N": p.P,
                    "w_rad_s": p.w, "branch": branch, "X_hb_m": float(X), "X_energy_m": float(xe),
                    "TR_hb": _tr(s, X, p.w, HB) / p.P, "TR_energy": _tr(s, xe, p.w, EN) / p.P}
            lanes.append([_run(inp, s, p.P, p.w, float(X))])
            tags.append(("case", info))
            if p.n < 1:
                lanes.append([_run(inp, s, p.P, p.w, float(X), eps_rel=inp.time_domain.regularization_check_rel)])
                tags.append(("regularization", info))
    sw = inp.time_domain.sweep
    s = system(inp, sw.m, sw.n, sw.damper)
    grid = sw.coarse()
    if sw.refine_near_folds:
        fine = [np.arange(f - sw.refine_window, f + sw.refine_window + 1e-9, sw.refine_step)
                for f in hb_folds]
        fine = [np.round(f / sw.refine_step) * sw.refine_step for f in fine]
        grid = np.unique(np.concatenate([grid, *fine]))
        grid = grid[(grid >= sw.omega[0]) & (grid <= sw.omega[1])]
    fr = pl.forced_roots(s, sw.P, grid, HB, decades=inp.forced_response.decades,
                         samples=inp.forced_response.samples)
    X_low = dict(zip(grid, fr.X[np.r_[0, np.cumsum(fr.count)[:-1]]], strict=True))
    for direction, ws in (("up", grid), ("down", grid[::-1])):
        lane = [_run(inp, s, sw.P, float(ws[0]), float(X_low[ws[0]]))]
        for w in ws[1:]:
            lane.append(_run(inp, s, sw.P, float(w), float(X_low[w]), start=False))
        lanes.append(lane)
        tags.append(("sweep", {"direction": direction, "w": ws}))
    for w in inp.time_domain.unstable_start_omega:
        Xr, st = _roots(inp, s, sw.P, w, HB)
        if len(Xr) == 3:
            lanes.append([_run(inp, s, sw.P, w, float(Xr[1]))])
            tags.append(("unstable", {"w_rad_s": w, "X_lower_m": float(Xr[0]),
                                      "X_middle_m": float(Xr[1]), "X_upper_m": float(Xr[2])}))
    for k, case in enumerate(inp.multi_harmonic.cases):
        sm = system(inp, case.m, case.n, case.damper)
        for w in inp.multi_harmonic.td_check_omega:
            if not case.omega[0] <= w <= case.omega[1]:
                continue
            Xr, _ = _roots(inp, sm, case.P, w, HB)
            lanes.append([_run(inp, sm, case.P, w, float(Xr[0]))])
            tags.append(("mh_check", {"case": f"M{k + 1}.{w:g}", "m": case.m, "n": case.n,
                                      "damper": str(case.damper), "P_N": case.P,
                                      "w_rad_s": w}))
    o = inp.time_domain.prescribed_X_overlay
    for n in o.n:
        so = system(inp, o.m, n, o.damper)
        for crit in o.criteria:
            for r in o.r:
                w = r * float(so.w_n(o.X, crit))
                pa = pl.prescribed_amplitude(so, o.X, w, crit)
                lanes.append([_run(inp, so, float(pa["P"]), w, o.X, crit)])
                tags.append(("overlay", {"n": n, "criterion": str(crit), "r": r, "w_rad_s": w,
                                         "P_N": float(pa["P"]), "TR_lin": float(pa["TR"]),
                                         "X_hb_single_m": float(_roots(inp, so, float(pa["P"]),
                                                                       w, HB)[0][-1])}))
    from .decision import decision_points

    for m, n, P, w in decision_points(inp):
        sd = system(inp, m, n, "source")
        Xr, _ = _roots(inp, sd, P, w, HB)
        lanes.append([_run(inp, sd, P, w, float(Xr[0]))])
        tags.append(("decision", {"m": m, "n": n, "damper": "source", "P_N": P, "w_rad_s": w,
                                  "X_hb_m": float(Xr[0]), "TR_hb": _tr(sd, float(Xr[0]), w, HB) / P}))
    return Plan(lanes, tags)


def lane_rows(p: Plan, n_shards: int, k: int) -> tuple[int, int]:
    """Lanes ``a..b-1`` of shard ``k``: contiguous, about equal numbers of runs per shard."""
    return weighted_rows([len(lane) for lane in p.lanes], n_shards, k)


def simulate(inp: Inputs, p: Plan, rows: tuple[int, int] | None = None) -> list[pr.Runs]:
    """The steady states of lanes ``rows = (a, b)`` (default: every lane)."""
    td = inp.time_domain
    a, b = (0, len(p.lanes)) if rows is None else rows
    if a == b:
        return []
    return pr.simulate_lanes(p.lanes[a:b], rtol=td.rtol, atol=td.atol, tol=td.steady_state_tol,
                             max_periods=td.max_periods, samples=td.samples_per_period)


def simulate_all(inp: Inputs, p: Plan, shards: Path | None = None) -> list[pr.Runs]:
    """Every lane's steady state, bit-identical for any ``time_domain.n_shards``.

    ``shards``: the folder of the shard jobs' results (:mod:`.shards`), merged; without
    it, with ``n_shards > 1`` the batches run one after the other here. Every lane is
    integrated on its own, so how the lanes are batched changes no bit.
    """
    if shards is not None:
        from .shards import from_files

        return from_files(inp, p, Path(shards))
    k_all = inp.time_domain.n_shards
    n_runs = sum(len(lane) for lane in p.lanes)
    # about 20 ms per run on one core for the source's cases (a few hundred periods each)
    announce(f"time domain: {n_runs} steady-state runs in {len(p.lanes)} lanes", 0.02 * n_runs,
             key="nonlinear_transmissibility.time_domain.max_periods_budget")
    return [r for k in progress(range(k_all), "time domain (shard batches)", total=k_all)
            for r in simulate(inp, p, lane_rows(p, k_all, k))]


PERIODIC, NOT_PERIODIC = "periodic", "no periodic steady state"


def steady_states(r: pr.Runs, rtol: float) -> np.ndarray:
    """``periodic`` where the Poincare map settled below its own error, else the budget ran out.

    Settled: the settling test passed (``converged``), or the last change per period is
    within what the integrator can resolve, ``rtol`` times the steps per period (the
    local errors of one period add up to at most that: the map cannot settle further,
    as T19 with a stronger damper shows, whose ``X_1`` then agrees with a 20000-period run
    to 8 digits). Otherwise the run stopped at ``max_periods``: no periodic steady state.
    """
    per = r.steps / np.maximum(r.periods, 1)
    ok = r.converged | (r.d_last <= rtol * per)
    return np.where(ok, PERIODIC, NOT_PERIODIC)


def tables(p: Plan, res, rtol: float = 1e-9) -> dict[str, pd.DataFrame]:
    """``time_domain.csv``, ``td_sweep.csv``, ``td_overlay.csv`` and the side results."""
    cases, reg, sweep, unstable, overlay, mhc, dec = [], {}, [], [], [], [], []
    for (kind, info), r in zip(p.tags, res, strict=True):
        state = steady_states(r, rtol)
        if kind == "case":
            X1 = float(r.X_1[0])
            cases.append({**{k: info[k] for k in ("case", "m", "n", "damper", "P_N", "w_rad_s",
                                                   "branch")},
                          "X_pp_m": float(r.X_pp[0]), "X_1_m": X1, "TR_1": float(r.TR_1[0]),
                          "TR_pk": float(r.TR_pk[0]), "X_hb_m": info["X_hb_m"],
                          "X_energy_m": info["X_energy_m"], "TR_hb": info["TR_hb"],
                          "TR_energy": info["TR_energy"], "err_hb": info["X_hb_m"] / X1 - 1,
                          "err_energy": info["X_energy_m"] / X1 - 1, "X_2_m": float(r.X_2[0]),
                          "X_3_m": float(r.X_3[0]),
                          "periods": int(r.periods[0]), "converged": bool(r.converged[0]),
                          "steady_state": str(state[0]), "d_last": float(r.d_last[0]),
                          "x_end": float(r.x_end[0]), "v_end": float(r.v_end[0])})
        elif kind == "regularization":
            reg[info["case"]] = float(r.X_1[0])
        elif kind == "sweep":
            for w, x1, xpp, t1, tp, cv, st in zip(info["w"], r.X_1, r.X_pp, r.TR_1, r.TR_pk,
                                                   r.converged, state, strict=True):
                sweep.append({"direction": info["direction"], "w_rad_s": float(w), "X_1_m": x1,
                              "X_pp_m": xpp, "TR_1": t1, "TR_pk": tp, "converged": bool(cv),
                              "steady_state": str(st)})
        elif kind == "unstable":
            x1 = float(r.X_1[0])
            lands = "upper" if abs(math.log(x1 / info["X_upper_m"])) < abs(
                math.log(x1 / info["X_lower_m"])) else "lower"
            unstable.append({**info, "X_1_m": x1, "lands_on": lands,
                             "converged": bool(r.converged[0]), "steady_state": str(state[0])})
        elif kind == "mh_check":
            mhc.append({**info, "X_pp_m": float(r.X_pp[0]), "X_1_m": float(r.X_1[0]),
                        "X_2_m": float(r.X_2[0]), "X_3_m": float(r.X_3[0]),
                        "TR_1": float(r.TR_1[0]), "TR_pk": float(r.TR_pk[0]),
                        "periods": int(r.periods[0]), "converged": bool(r.converged[0]),
                        "steady_state": str(state[0])})
        elif kind == "decision":
            dec.append({**info, "X_1_m": float(r.X_1[0]), "X_pp_m": float(r.X_pp[0]),
                        "TR_1": float(r.TR_1[0]), "TR_pk": float(r.TR_pk[0]),
                        "err_TR_hb": info["TR_hb"] / float(r.TR_1[0]) - 1,
                        "steady_state": str(state[0])})
        elif kind == "overlay":
            overlay.append({**info, "X_pp_over_X": float(r.X_pp[0]) / _ov_X(p),
                            "X_1_over_X": float(r.X_1[0]) / _ov_X(p), "TR_1": float(r.TR_1[0]),
                            "TR_pk": float(r.TR_pk[0]), "converged": bool(r.converged[0]),
                            "steady_state": str(state[0])})
    cdf = pd.DataFrame(cases, columns=TD_COLUMNS)
    # n >= 1 needs no regularization: the check value is the run itself
    cdf["X_1_eps_check_m"] = cdf["case"].map(reg).fillna(cdf["X_1_m"])
    return {"time_domain": cdf,
            "td_sweep": pd.DataFrame(sweep, columns=["direction", "w_rad_s", "X_1_m", "X_pp_m",
                                                     "TR_1", "TR_pk", "converged",
                                                     "steady_state"]),
            "td_unstable": pd.DataFrame(unstable, columns=[
                "w_rad_s", "X_lower_m", "X_middle_m", "X_upper_m", "X_1_m", "lands_on",
                "converged", "steady_state"]),
            "td_overlay": pd.DataFrame(overlay, columns=[
                "n", "criterion", "r", "w_rad_s", "P_N", "TR_lin", "X_hb_single_m", "X_pp_over_X",
                "X_1_over_X", "TR_1", "TR_pk", "converged", "steady_state"]),
            "td_decision": pd.DataFrame(dec, columns=[
                "m", "n", "damper", "P_N", "w_rad_s", "X_hb_m", "TR_hb", "X_1_m", "X_pp_m",
                "TR_1", "TR_pk", "err_TR_hb", "steady_state"]),
            "td_mh_check": pd.DataFrame(mhc, columns=[
                "case", "m", "n", "damper", "P_N", "w_rad_s", "X_pp_m", "X_1_m", "X_2_m", "X_3_m",
                "TR_1", "TR_pk", "periods", "converged", "steady_state"])}


TD_COLUMNS = ["case", "m", "n", "damper", "P_N", "w_rad_s", "branch", "X_pp_m", "X_1_m", "TR_1",
              "TR_pk", "X_hb_m", "X_energy_m", "TR_hb", "TR_energy", "err_hb", "err_energy",
              "X_2_m", "X_3_m", "periods", "converged", "steady_state", "d_last", "x_end",
              "v_end"]


def _ov_X(p: Plan) -> float:
    for (kind, _), lane in zip(p.tags, p.lanes, strict=True):
        if kind == "overlay":
            return float(lane[0]["X"])
    return math.nan


def jumps(sweep: pd.DataFrame, threshold: float = 0.3) -> list[dict]:
    """Consecutive sweep points whose X_1 changes by more than ``threshold`` (relative)."""
    out = []
    for d, g in sweep.groupby("direction", sort=True):
        x = g["X_1_m"].to_numpy()
        w = g["w_rad_s"].to_numpy()
        ch = np.abs(np.diff(np.log(x))) > math.log(1 + threshold)
        for i in np.nonzero(ch)[0]:
            out.append({"direction": d, "w_from": float(w[i]), "w_to": float(w[i + 1]),
                        "X_from_m": float(x[i]), "X_to_m": float(x[i + 1])})
    return out


def reference_solve(run: dict, *, rtol=1e-10, atol=1e-15, method="DOP853", tol=1e-8,
                    max_periods=3000, samples=4096) -> dict[str, float]:
    """The same steady state by ``solve_ivp`` (period by period; the accuracy reference)."""
    M, k, m, c, n, P, w, eps = (run[q] for q in ("M", "k", "m", "c", "n", "P", "w", "eps"))
    T = 2 * math.pi / w

    def rhs(t, y):
        fs, fd = pr.forces(y[0], y[1], k, m, c, n, eps)
        return [y[1], (P * math.sin(w * t) - fs - fd) / M]

    y = np.array([run["x0"], run["v0"]])
    X = run["X"]
    for _ in range(max_periods):
        sol = integrate.solve_ivp(rhs, (0.0, T), y, method=method, rtol=rtol, atol=atol)
        yn = sol.y[:, -1]
        d = abs(yn[0] - y[0]) / X + abs(yn[1] - y[1]) / (w * X)
        y = yn
        if d < tol:
            break
    t = np.arange(samples) * T / samples
    sol = integrate.solve_ivp(rhs, (0.0, T), y, method=method, rtol=rtol, atol=atol, t_eval=t)
    x, v = sol.y
    fs, fd = pr.forces(x, v, k, m, c, n, eps)
    ft = fs + fd
    e = np.exp(-1j * w * t)
    return {"X_pp": float((x.max() - x.min()) / 2), "X_1": float(abs(2 * np.mean(x * e))),
            "TR_1": float(abs(2 * np.mean(ft * e)) / P), "TR_pk": float(np.max(np.abs(ft)) / P)}


def case_run(inp: Inputs, p: Plan, case: str) -> dict | None:
    for (kind, info), lane in zip(p.tags, p.lanes, strict=True):
        if kind == "case" and info["case"] == case:
            return lane[0]
    return None


__all__ = ["Plan", "case_run", "jumps", "lane_rows", "plan", "reference_solve", "simulate",
           "simulate_all", "sweep_hb_folds", "tables"]
