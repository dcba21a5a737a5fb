"""Slow convergence studies of the tuned_mass_dampers Monte Carlo (spec 6.8, 6.9); -m slow."""

from __future__ import annotations

import copy
import itertools

import numpy as np
import pytest

from vibreport.numerics.monte_carlo import simulate, synthesize_unit_forces
from vibreport.studies.tuned_mass_dampers import chain as ch
from vibreport.studies.tuned_mass_dampers import inputs as tin
from vibreport.studies.tuned_mass_dampers import simulation as mc

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def cfg(default_config):
    return copy.deepcopy(default_config["tuned_mass_dampers"])


def _peaks(cfg, per_period, band_hi, n, kind, p, aref, cal="gaussian"):
    c = copy.deepcopy(cfg)
    c["simulation"].update(dt_per_period=per_period, n_samples=n, batch_size=min(n, 20),
                           force_band_over_OmegaO=[0.0, band_hi])
    inp = tin.parse(c)
    run = mc.run_case(inp, "fig6")
    d = ch.Damper(kind, 0.98, p)
    sc = np.full(n, run.scale_for(cal, aref))
    forces = mc.case_forces(inp, "fig6")
    st = simulate(ch.primary(run.sys), d.tmd_spec(run.sys), forces, run.grid.dt,
                  run.grid.n_warm, None, sc)
    if cal == "gaussian":
        return np.sqrt(np.mean(st.sigma_1**2)), np.sqrt(np.mean(st.sigma_r**2))
    return np.mean(st.max_x1), np.mean(st.max_xr)


@pytest.mark.parametrize(("kind", "p"), [("v2", 279000.0), ("friction", 5560.0)])
@pytest.mark.parametrize("aref", [20.0, 70.0])
def test_time_step_32_64_128(cfg, kind, p, aref):
    # same continuous forces at every dt (same seed, same bins): differences are discretisation
    vals = [_peaks(cfg, k, 4.0, 20, kind, p, aref, "sample_max") for k in (32, 64, 128)]
    for a, b in itertools.pairwise(vals):
        assert b[0] == pytest.approx(a[0], rel=5e-3) and b[1] == pytest.approx(a[1], rel=5e-3)


def test_force_band_2_4_8(cfg):
    # omega_c = 2, 4, 8 Omega_O: different random numbers per band; 100 samples -> the rms
    # estimates scatter by ~1 % (SE); the spec finds agreement within MC noise (< 2 %)
    vals = [_peaks(cfg, 64, hi, 100, "v2", 279000.0, 70.0) for hi in (2.0, 4.0, 8.0)]
    ref = vals[1]
    for v in vals:
        assert v[0] == pytest.approx(ref[0], rel=0.03)
        assert v[1] == pytest.approx(ref[1], rel=0.03)


def test_seed_spread_of_100_sample_means(cfg):
    # spec 6.9: 100-sample results from different seeds differ by 1-6 % on the S basis
    out = []
    for seed in (5, 6):
        c = copy.deepcopy(cfg)
        c["simulation"]["seed"] = seed
        run = mc.run_case(tin.parse(c), "fig6")
        p = next(p for p in run.points if p.damper == "v2" and p.aref_mg == 20.0
                 and p.calibration == "sample_max")
        out.append(p.a_peak_mg)
    assert abs(out[0] / out[1] - 1) < 0.06


def test_unit_force_variance_over_many_samples():
    F = synthesize_unit_forces(400, 8192, 0.05, 0.0, 4.0, seed=9)
    d_omega = 2 * np.pi / (8192 * 0.05)
    target = np.floor(4.0 / d_omega) * d_omega
    assert F[:, :-1].var() == pytest.approx(target, rel=0.01)  # SE ~ 0.3 %


@pytest.mark.parametrize("variant", ["own", "zeta1", "gaussian_only", "no_friction"])
def test_option_variants_run_cleanly(cfg, tmp_path, variant):
    """The study's options run end to end with all checks passing (8 samples)."""
    import pandas as pd

    from vibreport.study import run_study

    c = copy.deepcopy(cfg)
    c["simulation"].update(n_samples=8, batch_size=8, dt_halving_check_samples=8)
    if variant == "own":
        c["constants"]["zeta2_normalisation"] = "own"
    elif variant == "zeta1":
        c["constants"]["zeta_e_with_zeta1"] = True
    elif variant == "gaussian_only":
        c["simulation"].update(calibration="gaussian", run_both_calibrations=False)
    else:
        c["simulation"]["cases"]["fig6"]["dampers"] = c["simulation"]["cases"]["fig6"]["dampers"][:2]
    run_study("tuned_mass_dampers", c, tmp_path / "tuned_mass_dampers")
    checks = pd.read_csv(tmp_path / "tuned_mass_dampers" / "checks.csv")
    assert checks["passed"].all(), checks.loc[~checks["passed"], "id"].tolist()
