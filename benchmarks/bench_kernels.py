"""The compiled / closed-form kernels against their naive baselines, at equal accuracy.

1. TMD Monte Carlo: the numba kernel (:func:`vibreport.numerics.monte_carlo.simulate`,
   V^2 damper on the Fig. 6 system, 0.20 Hz, dt = T_O/64, 600 s warm-up + 1800 s
   record, 160 lanes) against ``scipy.integrate.solve_ivp`` per sample (RK45,
   rtol 1e-6, the same forces interpolated linearly) on ``--naive-samples``
   samples; throughput in sample-steps/s, ratio, and the agreement of the peaks.
2. The linear TMD charts (Figs 2 and 3: zeta_e and R of a linear TMD over a grid of
   tuning and damping ratios): the exact closed-form H2 norms, vectorised, against
   numerical quadrature of the frequency responses point by point
   (``tmd_h2_quadrature``, the test oracle) on every ``--quad-stride``-th point;
   time per point, ratio and the largest relative difference.

Uses only :mod:`vibreport.numerics` (no study module), so it runs unchanged as
studies are added or moved. A script, not a test: run it on a quiet machine.

    python benchmarks/bench_kernels.py [--naive-samples 2] [--quad-stride 20]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
from scipy import integrate

from vibreport.numerics.monte_carlo import Primary, TmdSpec, simulate, synthesize_unit_forces
from vibreport.numerics.random_vibration import tmd_h2_closed_form, tmd_h2_quadrature

sys.path.insert(0, str(Path(__file__).parent))
import _bench as b

# Fig. 6 system of tuned_mass_dampers (source Section 4): 0.20 Hz, zeta1 = 1 %, mu = 2 %
F0, ZETA1, MU, M_GEN = 0.20, 0.01, 0.02, 250000.0 / 0.02


def _system():
    Om = 2 * np.pi * F0
    prim = Primary(M=M_GEN, K=M_GEN * Om**2, C=2 * ZETA1 * M_GEN * Om)
    m = MU * M_GEN
    return prim, TmdSpec("v2", m, m * (0.98 * Om) ** 2, 279000.0)


def bench_mc(naive_samples: int, lanes: int = 160) -> dict:
    prim, tmd = _system()
    dt = 1.0 / (F0 * 64)
    n_steps = round(2400.0 / dt)
    n_warm = round(600.0 / dt)
    forces = synthesize_unit_forces(lanes, n_steps, dt, 0.0, 4 * prim.Omega, [2001, 1])
    scale = np.full(lanes, 3.0e5)
    simulate(prim, tmd, forces[:2], dt, n_warm, lane_scale=scale[:2])  # load / compile
    times = []
    for _ in range(3):
        t0 = time.perf_counter()
        st = simulate(prim, tmd, forces, dt, n_warm, lane_scale=scale)
        times.append(time.perf_counter() - t0)
    kernel_rate = lanes * n_steps / b.median(times)
    t = np.arange(n_steps + 1) * dt
    M, K, C, m, k, c = prim.M, prim.K, prim.C, tmd.m, tmd.k, tmd.p

    def rhs(tt, y, f):
        x1, v1, xr, vr = y
        fd = c * vr * abs(vr)
        a1 = (np.interp(tt, t, f) - C * v1 - K * x1 + k * xr + fd) / M
        return [v1, a1, vr, -a1 - (k * xr + fd) / m]

    t0 = time.perf_counter()
    dev = 0.0
    for i in range(naive_samples):
        sol = integrate.solve_ivp(rhs, (0.0, t[-1]), np.zeros(4), args=(scale[i] * forces[i],),
                                  t_eval=t, rtol=1e-6, atol=1e-9, max_step=dt)
        rec = sol.y[:, n_warm + 1:]
        dev = max(dev, abs(st.max_x1[i] / np.abs(rec[0]).max() - 1),
                  abs(st.max_xr[i] / np.abs(rec[2]).max() - 1))
    naive_rate = naive_samples * n_steps / (time.perf_counter() - t0)
    return {"kernel_rate": kernel_rate, "naive_rate": naive_rate, "peak_dev": dev,
            "lanes": lanes, "n_steps": n_steps, "naive_samples": naive_samples}


def bench_h2(stride: int) -> dict:
    f = np.linspace(0.0, 1.6, 801)[1:]
    z2 = np.array([0.01, 0.03, 0.05, 0.0707, 0.10, 0.20, 0.50])
    F, Z = np.meshgrid(f, z2)
    times = []
    for _ in range(5):
        t0 = time.perf_counter()
        h = tmd_h2_closed_form(MU, F, Z)
        times.append(time.perf_counter() - t0)
    cf_per_point = b.median(times) / F.size
    pts = list(zip(F.ravel()[::stride], Z.ravel()[::stride], strict=True))
    t0 = time.perf_counter()
    dev = 0.0
    ze, R = np.ravel(h.zeta_e)[::stride], np.ravel(h.R)[::stride]
    for i, (fi, zi) in enumerate(pts):
        q = tmd_h2_quadrature(MU, float(fi), float(zi))
        dev = max(dev, abs(q.zeta_e / ze[i] - 1), abs(q.R / R[i] - 1))
    quad_per_point = (time.perf_counter() - t0) / len(pts)
    return {"cf_per_point_s": cf_per_point, "quad_per_point_s": quad_per_point, "dev": dev,
            "grid": F.size, "quad_points": len(pts)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--naive-samples", type=int, default=2)
    ap.add_argument("--quad-stride", type=int, default=20)
    args = ap.parse_args(argv)
    mc = bench_mc(args.naive_samples)
    h2 = bench_h2(args.quad_stride)
    print("| kernel | ours | naive baseline (same run) | ratio | accuracy |")
    print("|---|---|---|---|---|")
    print(f"| TMD Monte Carlo, V^2, {mc['lanes']} lanes x {mc['n_steps']} steps | "
          f"{mc['kernel_rate'] / 1e6:.1f} M sample-steps/s | solve_ivp per sample "
          f"({mc['naive_samples']} samples): {mc['naive_rate'] / 1e6:.4f} M/s | "
          f"{mc['kernel_rate'] / mc['naive_rate']:,.0f} x | peaks agree to "
          f"{mc['peak_dev']:.2%} |")
    print(f"| linear TMD charts, closed-form H2 ({h2['grid']} points) | "
          f"{h2['cf_per_point_s'] * 1e6:.2f} us/point | quadrature per point "
          f"({h2['quad_points']} points): {h2['quad_per_point_s'] * 1e3:.2f} ms/point | "
          f"{h2['quad_per_point_s'] / h2['cf_per_point_s']:,.0f} x | max rel. difference "
          f"{h2['dev']:.1e} |")
    b.save("kernels", {"mc": mc, "h2": h2})
    return 0


if __name__ == "__main__":
    sys.exit(main())
