"""vehicle_models: its kernels against the naive methods they replaced, and its stages.

Kernels (each: the naive method, the one the study uses, wall time as the best of
``--repeat`` runs, their ratio, and their agreement, so the speed is at equal accuracy):

1. ``ode``: the checks' reference integration of the quarter car on the 50 km/h road
   sine from rest (10 s, 10001 outputs): ``solve_ivp`` DOP853 against LSODA
   (:func:`vibreport.numerics.mck_ode.integrate`), both rtol 1e-10; agreement as the
   largest difference relative to max |x2|, and each against DOP853 at rtol 1e-13.
2. ``adaptive``: the checks' adaptive ISO 8608 variance of M3 (four outputs,
   epsrel 1e-8): ``quad_vec`` with one scalar integrand call per node (1449 calls
   before) against the vectorised adaptive Gauss-Kronrod
   (:func:`vibreport.numerics.quadrature.adaptive_gk21`); relative difference.
3. ``realisation``: the time-domain M3 ride realisation (200 s at 1 kHz): two
   periods from rest (keeping the second) against the periodic steady state of one
   period (``lti_modal.simulate(periodic=True)``), with the W_k weighting; r.m.s. a_w.
4. ``wk``: one ISO 2631 W_k evaluation at one frequency: the polynomials rebuilt per
   call (before) against built once per weighting.
5. ``csv``: the study's tables written by pandas' ``float_format`` against the frame's
   pre-formatted writer; bytes identical.

Then the stages of the job with figure saving stubbed out (``--stages``): imports,
compute, tables, checks, figure drawing.

A script, not a test; run it on a quiet machine:

    python benchmarks/bench_vehicle_models.py [--repeat 3] [--stages]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def best(f, repeat: int) -> tuple[float, object]:
    ts, r = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        r = f()
        ts.append(time.perf_counter() - t)
    return min(ts), r


def _inputs():
    from vibreport.config import load_yaml
    from vibreport.studies.vehicle_models import inputs

    return inputs.parse(load_yaml(ROOT / "config" / "config.yaml")["vehicle_models"])


def bench_ode(inp, repeat: int) -> dict:
    from scipy.integrate import solve_ivp

    from vibreport.numerics import mck_ode
    from vibreport.studies.vehicle_models import body, chains

    ch = chains.quarter_car(inp.m2b)
    s = inp.road.sine
    w = body.rate_constant(s.wavelength) * 50.0
    t = np.arange(0.0, s.time_history_t_end + s.time_history_dt / 2, s.time_history_dt)
    Minv = np.linalg.inv(ch.M)

    def force(tt):
        return ch.Kr[:, 0] * s.amplitude * np.sin(w * tt) + ch.Cr[:, 0] * s.amplitude * w * np.cos(
            w * tt)

    def rhs(tt, x):
        return np.concatenate([x[2:], Minv @ (force(tt) - ch.C @ x[2:] - ch.K @ x[:2])])

    def dop(rtol, atol):
        return solve_ivp(rhs, (0, t[-1]), np.zeros(4), method="DOP853", rtol=rtol, atol=atol,
                         dense_output=True, max_step=t[-1] / 50).sol(t)[:2]

    t_naive, x_naive = best(lambda: dop(1e-10, 1e-13), repeat)
    t_new, (x_new, _) = best(lambda: mck_ode.integrate(ch.M, ch.C, ch.K, force, t), repeat)
    ref = dop(1e-13, 1e-16)
    sc = np.max(np.abs(ref[1]))
    return {"naive_s": t_naive, "new_s": t_new, "ratio": t_naive / t_new,
            "agreement": float(np.max(np.abs(x_new - x_naive)) / sc),
            "naive_err": float(np.max(np.abs(x_naive - ref)) / sc),
            "new_err": float(np.max(np.abs(x_new - ref)) / sc)}


def bench_adaptive(inp, repeat: int) -> dict:
    import itertools

    from scipy.integrate import quad_vec

    from vibreport.numerics import iso8608
    from vibreport.studies.vehicle_models import chains, ride

    rr = inp.road.random
    v = rr.realisation_speed_km_h / 3.6
    ch = ride.ride_models(inp, v)["m3"]
    points = chains.modes(ch).omega / (2 * np.pi)

    def naive():
        def integrand(f):
            return np.abs(ride.output_frf(ch, np.array([f]))[0]) ** 2 * iso8608.temporal_psd(
                f, v, 1.0)

        edges = [rr.f_min_Hz, *sorted(p for p in points if rr.f_min_Hz < p < rr.f_max_Hz),
                 rr.f_max_Hz]
        return sum(quad_vec(integrand, a, b, epsrel=1e-8, epsabs=0.0, limit=200)[0]
                   for a, b in itertools.pairwise(edges))

    def new():
        return iso8608.response_variance_adaptive(lambda f: ride.output_frf(ch, f), v, 1.0,
                                                  rr.f_min_Hz, rr.f_max_Hz, points=points)

    t_naive, a = best(naive, repeat)
    t_new, b = best(new, repeat)
    return {"naive_s": t_naive, "new_s": t_new, "ratio": t_naive / t_new,
            "agreement": float(np.max(np.abs(b / a - 1)))}


def bench_realisation(inp, repeat: int) -> dict:
    from vibreport.numerics import iso8608
    from vibreport.numerics.lti_modal import simulate
    from vibreport.studies.vehicle_models import ride

    rr = inp.road.random
    v = rr.realisation_speed_km_h / 3.6
    ch = ride.ride_models(inp, v)["m3"]
    gd0 = iso8608.class_gd0(rr.realisation_class)
    _, _, _, y, yd = iso8608.realisation(v, gd0, rr.f_min_Hz, rr.f_max_Hz,
                                         rr.realisation_duration, rr.realisation_fs_Hz,
                                         np.random.default_rng([rr.seed, 2]), delays=ch.delays)
    dt = 1.0 / rr.realisation_fs_Hz
    u = np.vstack([y, yd])
    A, B, C, D = ride.state_space(ch)
    n = u.shape[1]

    def two_periods():
        z = simulate(A, B, C, D, np.hstack([u, u]), dt)
        return np.sqrt(np.mean(ride.weight_wk(z[0], dt)[n:] ** 2))

    def periodic():
        z = simulate(A, B, C, D, u, dt, periodic=True)
        return np.sqrt(np.mean(ride.weight_wk(z[0], dt, periodic=True) ** 2))

    t_naive, a = best(two_periods, repeat)
    t_new, b = best(periodic, repeat)
    return {"naive_s": t_naive, "new_s": t_new, "ratio": t_naive / t_new,
            "agreement": float(abs(b / a - 1))}


def bench_wk(repeat: int) -> dict:
    from vibreport.numerics import iso2631

    W = iso2631.W_K
    f = np.array([3.0])

    def naive():
        s = 2j * np.pi * f
        return np.polyval(W.numerator(), s) / np.polyval(W.denominator(), s)

    n = 2000
    t_naive, a = best(lambda: [naive() for _ in range(n)][-1], repeat)
    t_new, b = best(lambda: [W.response(f) for _ in range(n)][-1], repeat)
    return {"naive_s": t_naive / n, "new_s": t_new / n, "ratio": t_naive / t_new,
            "agreement": float(np.max(np.abs(b / a - 1)))}


def bench_csv(inp, repeat: int) -> dict:
    import pandas as pd

    from vibreport.studies.vehicle_models import STUDY, pipeline, tables
    from vibreport.study import StudyOutput
    from vibreport.tables import FLOAT_FORMAT, write_csv

    cfg_dir = Path(tempfile.mkdtemp())
    from vibreport.config import load_yaml

    cfg = load_yaml(ROOT / "config" / "config.yaml")["vehicle_models"]
    out = StudyOutput(STUDY, cfg, cfg_dir)
    tables.write_all(pipeline.compute(inp), out)
    frames = {p.stem: pd.read_csv(p) for p in sorted((cfg_dir / "tables").glob("*.csv"))}
    dest = Path(tempfile.mkdtemp())

    def naive():
        for k, df in frames.items():
            df.to_csv(dest / f"{k}.ref", index=False, float_format=FLOAT_FORMAT,
                      lineterminator="\n")

    def new():
        for k, df in frames.items():
            write_csv(df, dest / f"{k}.csv")

    t_naive, _ = best(naive, repeat)
    t_new, _ = best(new, repeat)
    same = all((dest / f"{k}.ref").read_bytes() == (dest / f"{k}.csv").read_bytes()
               for k in frames)
    return {"naive_s": t_naive, "new_s": t_new, "ratio": t_naive / t_new,
            "agreement": 0.0 if same else float("nan"), "tables": len(frames)}


def stages() -> None:
    """The job's parts, figure saving stubbed out (wall and CPU time)."""
    w0, p0 = time.perf_counter(), time.process_time()
    import vibreport.plotting as vp

    vp.save_figure = lambda *a, **k: None
    from vibreport.config import load_yaml
    from vibreport.plotting import style_context
    from vibreport.studies.vehicle_models import STUDY, inputs
    from vibreport.study import StudyOutput

    laps = {"frame imports": (time.perf_counter() - w0, time.process_time() - p0)}

    def lap(name, f):
        w, p = time.perf_counter(), time.process_time()
        r = f()
        laps[name] = (time.perf_counter() - w, time.process_time() - p)
        return r

    lap("study imports", lambda: __import__("vibreport.studies.vehicle_models.pipeline"))
    from vibreport.studies.vehicle_models import checks, figures, pipeline, source, tables

    cfg = load_yaml(ROOT / "config" / "config.yaml")["vehicle_models"]
    inp = inputs.parse(cfg)
    c = lap("compute", lambda: pipeline.compute(inp))
    out = StudyOutput(STUDY, cfg, Path(tempfile.mkdtemp()))
    lap("tables", lambda: tables.write_all(c, out))
    lap("source", lambda: source.compare_all(c, out))
    lap("checks", lambda: checks.run_checks(c, out))
    with style_context():
        lap("figures (drawing only)", lambda: figures.draw_all(c, out))
    part = [0.0, 0.0]
    for k, (w, p) in laps.items():
        print(f"  {k:24s} {w:6.2f} s wall {p:6.2f} s CPU")
        if k not in ("frame imports", "figures (drawing only)"):
            part = [part[0] + w, part[1] + p]
    print(f"  {'non-figure part':24s} {part[0]:6.2f} s wall {part[1]:6.2f} s CPU "
          "(study imports + compute + tables + source + checks)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--stages", action="store_true", help="also time the job's stages")
    a = ap.parse_args()
    if a.stages:  # first, so that its imports are measured cold
        print("stages (figure saving stubbed out):")
        stages()
    inp = _inputs()
    rows = {"ode": bench_ode(inp, a.repeat), "adaptive": bench_adaptive(inp, a.repeat),
            "realisation": bench_realisation(inp, a.repeat), "wk": bench_wk(a.repeat),
            "csv": bench_csv(inp, a.repeat)}
    print(f"{'kernel':12s} {'naive':>10s} {'new':>10s} {'ratio':>7s}  agreement")
    for k, r in rows.items():
        extra = "".join(f", {x} {r[x]:.1e}" for x in ("naive_err", "new_err") if x in r)
        print(f"{k:12s} {r['naive_s']:9.4f}s {r['new_s']:9.4f}s {r['ratio']:6.1f}x  "
              f"{r['agreement']:.1e}{extra}")


if __name__ == "__main__":
    main()
