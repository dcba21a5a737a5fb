"""The feeder_bowl study: the source chain, the plate-set search and the checks.

Reference numbers are from the spec (studies/feeder_bowl.md); each tolerance says why.
"""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.integrate import solve_ivp
from scipy.linalg import eig

from vibreport.config import ConfigError
from vibreport.numerics import sdof
from vibreport.studies import feeder_bowl as fb
from vibreport.studies.feeder_bowl import checks as fbc
from vibreport.studies.feeder_bowl import design as fbd
from vibreport.studies.feeder_bowl import inputs as fbi
from vibreport.studies.feeder_bowl import model as fbm
from vibreport.studies.feeder_bowl import responses as fbr
from vibreport.study import validate_config

ROOT = Path(__file__).resolve().parents[1]
SPEC7 = 1e-6  # spec values printed to ~7 significant digits


@pytest.fixture(scope="module")
def cfg():
    return yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["feeder_bowl"]


@pytest.fixture(scope="module")
def schema():
    return yaml.safe_load((ROOT / "config" / "schema.yaml").read_text())


@pytest.fixture(scope="module")
def p(cfg):
    return fbm.params_of(fbi.parse(cfg))


@pytest.fixture(scope="module")
def res(cfg, p):
    return fbm.search(p, cfg["search"]["n_thick"], cfg["search"]["n_thin"],
                     design_margin=cfg["assumed_not_from_source"]["design_margin"])


# ----------------------------------------------------------------------------- the chain


def test_source_chain_redesign(p):
    d = fbm.evaluate(p, 5, 1)
    assert p.omega == pytest.approx(376.9911, rel=SPEC7)
    inertia = p.I_O
    assert inertia == pytest.approx(1.045159, rel=SPEC7)
    assert p.c_air == pytest.approx(2.628292e-7, rel=SPEC7)
    assert d.k_total == pytest.approx(7.313550e6, rel=SPEC7)
    assert d.k_eq == pytest.approx(3.821912e5, rel=SPEC7)
    assert d.omega_n == pytest.approx(604.7128, rel=SPEC7)
    assert d.f_n == pytest.approx(96.243, rel=1e-5)  # 5 digits printed
    assert 2 * p.I_O * d.omega_n == pytest.approx(1264.04, rel=1e-5)
    assert d.beta == pytest.approx(0.623422, rel=SPEC7)
    assert d.zeta_air == pytest.approx(2.0793e-10, rel=5e-5)  # 5 digits printed
    assert d.theta == pytest.approx(0.0855978, rel=SPEC7)
    assert d.theta * p.omega == pytest.approx(32.270, rel=2e-5)


def test_source_chain_original_and_first_trial(p):
    o, one = fbm.evaluate(p, 8, 1), fbm.evaluate(p, 7, 1)
    assert o.k_total == pytest.approx(1.145221e7, rel=SPEC7)
    assert o.f_n == pytest.approx(120.434, rel=5e-6)
    assert o.beta == pytest.approx(0.498197, rel=SPEC7)
    assert o.theta == pytest.approx(0.0444515, rel=SPEC7)
    assert one.theta == pytest.approx(0.0529330, rel=SPEC7)
    assert one.f_n == pytest.approx(112.948, rel=5e-6)


def test_force_reading_scales_every_amplitude_by_the_radius(p):
    q = fbm.Params(**{**p.__dict__, "amplitude_kind": "force"})
    moment = q.M0
    assert moment == pytest.approx(4572.0, rel=1e-12)
    for n in [(8, 1), (5, 1), (1, 1)]:
        assert fbm.evaluate(q, *n).theta == pytest.approx(0.2286 * fbm.evaluate(p, *n).theta,
                                                         rel=1e-12)


# ----------------------------------------------------------------------------- search


# spec 5.2: (n_thick, n_thin) -> Theta [rad], printed to 3-4 significant digits
SPEC_THETA = {(8, 1): 0.0445, (8, 0): 0.0467, (7, 1): 0.0529, (7, 0): 0.0562, (6, 1): 0.0654,
              (6, 0): 0.0704, (5, 1): 0.0856, (5, 0): 0.0944, (4, 1): 0.1238, (4, 0): 0.1430,
              (3, 1): 0.2235, (3, 0): 0.2953, (2, 1): 1.1512, (2, 0): 4.5922, (1, 1): 0.3655,
              (1, 0): 0.2616, (0, 1): 0.1577}


def test_search_enumerates_17_sets_matching_spec_table(res):
    assert len(res.sets) == 17
    for s in res.sets:
        ref = SPEC_THETA[(s.n_thick, s.n_thin)]
        # the table rounds to 3-4 significant digits: half a unit in the last printed digit
        assert s.theta == pytest.approx(ref, abs=5e-5 if ref < 1 else 5e-4), s.label


def test_search_picks_the_source_redesign_and_the_robust_alternative(res):
    assert res.best.label == "5+1"
    assert res.best_below.label == "5+1"
    assert res.best_margin.label == "6+0"  # 10 % margin (assumed), spec 5.2
    assert res.best.margin == pytest.approx(0.049, abs=5e-4)
    assert fbm.find_set(res.sets, 5, 0).margin == pytest.approx(-0.049, abs=5e-4)
    # no set above resonance is feasible: Theta > M0/(I_O omega^2) = 0.1346 there
    assert not any(s.within_limit for s in res.sets if s.above_resonance)


def test_stress_of_the_sets_matches_spec(res):
    assert fbm.find_set(res.sets, 5, 1).sigma_thick / 1e6 == pytest.approx(3104, abs=0.5)
    assert fbm.find_set(res.sets, 5, 1).sigma_thin / 1e6 == pytest.approx(2081, abs=0.5)
    assert fbm.find_set(res.sets, 8, 1).sigma_thick / 1e6 == pytest.approx(1612, abs=0.5)
    assert fbm.find_set(res.sets, 0, 1).sigma_thin / 1e6 == pytest.approx(3835, abs=0.5)


def test_one_third_and_three_plates_readings(cfg, p):
    r = {}
    confs = {n: fbm.evaluate(p, c["n_thick"], c["n_thin"]) for n, c in cfg["configurations"].items()}
    fbd.continuous_optimum(r, p, confs)
    assert r["share_stiffness_one_plate"] == pytest.approx(0.317, abs=5e-4)
    assert r["share_displacement_one_plate"] == pytest.approx(0.186, abs=5e-4)
    assert r["plates_to_remove_continuous"] == pytest.approx(3.159, abs=5e-4)
    assert r["share_three_plates_stiffness"] == pytest.approx(0.950, abs=5e-4)
    assert r["k_total_at_limit_N_m"] == pytest.approx(7.0949e6, rel=1e-4)
    assert r["n_thick_at_limit_with_thin"] == pytest.approx(4.84, abs=5e-3)
    assert r["n_thick_at_limit_alone"] == pytest.approx(5.14, abs=5e-3)
    assert r["t_third_plate_m"] * 1e3 == pytest.approx(5.04, abs=5e-3)
    assert r["share_displacement_of_three"] == pytest.approx(0.206, abs=5e-4)  # C8


# ----------------------------------------------------------------------------- checks


def test_omega_n_against_direct_eigen_solve(p):
    for n, ref in (((5, 1), 604.7128), ((8, 1), 756.7103)):
        s = fbm.evaluate(p, *n)
        lam = eig(np.array([[0, 1], [-s.k_eq / p.I_O, -p.c_air / p.I_O]]), right=False)
        # formula and eigen-solve differ by round-off only (spec C2: 1e-12)
        assert np.abs(lam) == pytest.approx([s.omega_n] * 2, rel=1e-12)
        assert s.omega_n == pytest.approx(ref, rel=SPEC7)
        # Re lambda = -c/(2 I_O) = -1.257e-7 1/s; eig resolves it to ~eps*|lambda| = 1e-13
        assert lam.real.max() == pytest.approx(-1.257e-7, rel=1e-3)


def test_damped_vs_undamped_amplitude_tiny_zeta(p):
    d = fbm.evaluate(p, 5, 1)
    rel = fbm.damping_reduction(d.beta, d.zeta_air)
    # spec C5: (2 zeta beta)^2 / (2 (1-beta^2)^2) = 9.0e-20, printed to 2 digits
    assert rel == pytest.approx(9.0e-20, rel=6e-3)
    # a subtraction cannot see it: the damped amplitude rounds to the undamped one
    assert rel < np.finfo(float).eps
    assert d.theta_air == pytest.approx(d.theta, rel=1e-15)
    assert d.phase_air == pytest.approx(4.24e-10, rel=2e-3)
    # with an assumed zeta = 0.05 the amplitude falls by 0.52 % (spec 5.4): 0.08516 rad
    assert fbm.damped_amplitude(d, p.M0, 0.05) == pytest.approx(0.08516, abs=5e-6)


def test_time_integration_matches_steady_state_formula(p):
    # spec C3: DOP853 from the particular solution stays on it to ~6e-11 rad over 0.05 s
    d = fbm.evaluate(p, 5, 1)
    sol = fbc.integrate_eom(p, d.k_eq, p.c_air, [d.theta, 0.0], 0.05)
    t = np.linspace(0, 0.05, 1001)
    dev = np.abs(sol.sol(t)[0] - d.theta * np.cos(p.omega * t)).max()
    assert dev < 1e-10  # rtol 1e-12 on an amplitude of 0.086 rad, plus the 2e-11 offset


def test_time_integration_from_rest_with_structural_damping(p):
    # spec C4: zeta = 0.02, amplitude over 1.8 - 2.0 s = 0.0855267 rad (analytic)
    d = fbm.evaluate(p, 5, 1)
    c = 2 * 0.02 * p.I_O * d.omega_n
    amp, _ = sdof.harmonic_steady_state(p.I_O, c, d.k_eq, p.M0, p.omega)
    assert amp == pytest.approx(0.0855267, rel=SPEC7)
    sol = solve_ivp(lambda t, y: [y[1], (p.M0 * np.cos(p.omega * t) - c * y[1] - d.k_eq * y[0])
                                  / p.I_O], (0, 2.0), [0.0, 0.0], method="DOP853",
                    rtol=1e-11, atol=1e-14, dense_output=True)
    t = np.linspace(1.8, 2.0, 4001)
    # the transient has decayed by exp(-zeta omega_n 1.8) = 4e-10: relative 1e-6 is generous
    assert fbc.fitted_amplitude(t, sol.sol(t)[0], p.omega) == pytest.approx(amp, rel=1e-6)


def test_startup_closed_form_against_integration(p):
    d = fbm.evaluate(p, 5, 1)
    t = np.linspace(0, 0.05, 501)
    for wf in ("cos", "sin"):
        exact = sdof.harmonic_response_from_rest(p.I_O, 0.0, d.k_eq, p.M0, p.omega, t, wf)
        sol = fbc.integrate_eom(p, d.k_eq, 0.0, [0.0, 0.0], 0.05, waveform=wf)
        assert np.abs(sol.sol(t)[0] - exact).max() < 1e-10  # rtol 1e-12 on 0.17 rad
    # undamped cos start: Theta (cos w t - cos wn t)
    exact = sdof.harmonic_response_from_rest(p.I_O, 0.0, d.k_eq, p.M0, p.omega, t)
    np.testing.assert_allclose(exact, d.theta * (np.cos(p.omega * t) - np.cos(d.omega_n * t)),
                               atol=1e-15)


def test_startup_peaks_match_spec(p):
    d = fbm.evaluate(p, 5, 1)
    t = np.linspace(0.0, 0.5, 250001)
    th = np.abs(fbr.startup_response(p, d, 0.02, t, "cos"))
    i = int(np.argmax(th))
    assert th[i] == pytest.approx(0.1509, abs=5e-5)  # spec 5.4, 4 digits
    assert t[i] == pytest.approx(0.016, abs=5e-4)
    assert 1 / (0.02 * d.omega_n) == pytest.approx(0.083, abs=5e-4)
    assert 2 * d.theta == pytest.approx(0.1712, abs=5e-5)
    assert d.theta * (1 + d.beta) == pytest.approx(0.1390, abs=5e-5)


def test_air_damping_variants_match_spec(cfg, p):
    d = fbm.evaluate(p, 5, 1)
    cv = fbm.air_damping_variants(fbi.parse(cfg), p.omega)
    z = {k: sdof.damping_ratio(p.I_O, c, d.k_eq) for k, c in cv.items()}
    assert z["source_code"] == pytest.approx(2.08e-10, rel=3e-3)  # 3 digits printed
    assert z["couette"] == pytest.approx(7.66e-10, rel=1e-3)
    assert z["stokes_layer"] == pytest.approx(4.11e-7, rel=2e-3)
    assert max(z.values()) < 1e-6


def test_robustness_of_the_chosen_set(p):
    from dataclasses import replace

    # spec 5.2: elasticities at 5+1, printed to 2 decimals (t1 is -4.628, printed -4.62)
    ref = {"t1": -4.62, "l": 4.91, "E": -1.64, "b": -1.64, "R": -2.00, "f": 1.27, "m": 0.64,
           "amplitude": 1.00, "t2": -0.28}
    for field, e in ref.items():
        assert fbm.elasticity(p, field, 5, 1) == pytest.approx(e, abs=0.01), field
    d = fbm.evaluate(p, 5, 1)
    assert fbm.drive_frequency_at_limit(p, d) == pytest.approx(62.27, abs=5e-3)
    assert fbm.added_mass_at_limit(p, d) == pytest.approx(3.08, abs=5e-3)
    tol = 2.5e-4
    lo = fbm.theta_of(replace(p, t1=p.t1 + tol, t2=p.t2 + tol), 5, 1)
    hi = fbm.theta_of(replace(p, t1=p.t1 - tol, t2=p.t2 - tol), 5, 1)
    assert (lo, hi) == (pytest.approx(0.0755, abs=5e-5), pytest.approx(0.0981, abs=5e-5))
    # at the limit frequency and mass Theta is exactly theta_max (closed-form inverse)
    assert fbm.theta_of(replace(p, f=fbm.drive_frequency_at_limit(p, d)), 5, 1) == \
        pytest.approx(0.09, rel=1e-12)
    assert fbm.theta_of(replace(p, m=p.m + fbm.added_mass_at_limit(p, d)), 5, 1) == \
        pytest.approx(0.09, rel=1e-12)


@pytest.mark.parametrize(("change", "best", "theta"), [
    ({"amplitude_kind": "force"}, "1+1", 0.0836),
    ({"boundary": "fixed_guided"}, "1+1", 0.0882),
])
def test_variants_change_the_choice(p, change, best, theta):
    from dataclasses import replace

    rs = fbm.search(replace(p, **change), (0, 8), (0, 1))
    assert rs.best.label == best
    assert rs.best.theta == pytest.approx(theta, abs=5e-5)


def test_force_reading_best_below_resonance_and_120_hz(p):
    from dataclasses import replace

    rs = fbm.search(replace(p, amplitude_kind="force"), (0, 8), (0, 1))
    assert rs.best_below.label == "3+0"
    assert rs.best_below.theta == pytest.approx(0.0675, abs=5e-5)
    q = replace(p, f=120.0)
    assert fbm.evaluate(q, 8, 1).beta == pytest.approx(0.996, abs=5e-4)
    assert fbm.evaluate(q, 8, 1).theta == pytest.approx(4.64, abs=5e-3)
    assert fbm.evaluate(q, 5, 1).theta == pytest.approx(0.0944, abs=5e-5)


# ----------------------------------------------------------------------------- run_checks


class _Out:
    """Collects what run_checks records (no files)."""

    def __init__(self, results):
        self.results = dict(results)
        self.rows = []

    def check(self, cid, description, expected, computed, tolerance, *, rel=False,
              pinned_to=None):
        bound = tolerance * abs(expected) if rel else tolerance
        self.rows.append((cid, abs(computed - expected) <= bound, expected, computed))
        return self.rows[-1][1]


def test_every_check_of_the_study_passes(cfg, p, res):
    confs = {n: fbm.evaluate(p, c["n_thick"], c["n_thin"]) for n, c in cfg["configurations"].items()}
    r = {}
    fbd.continuous_optimum(r, p, confs)
    out = _Out(r)
    fbc.run_checks(out, inp=fbi.parse(cfg), p=p, res=res, confs=confs,
                  t=fbr.figure_grid(fbi.parse(cfg).time_response))
    failed = [row for row in out.rows if not row[1]]
    assert not failed
    ids = {row[0] for row in out.rows}
    assert {"C1.k_thick", "C2.state_redesign", "C3.on_particular", "C4.from_rest",
            "C5.damping_reduction", "C6.receptance", "C7.inverse_slope", "C8.below_one_third",
            "C9.stress", "C10.air_negligible", "C11.grid_peak", "C12.startup_closed_form",
            "C13.elasticity_R"} <= ids


def test_figure_grid_is_the_source_grid(cfg, p):
    t = fbr.figure_grid(fbi.parse(cfg).time_response)
    assert len(t) == 501 and t[-1] == pytest.approx(0.05, rel=1e-15)
    assert (t[-1] - t[0]) * p.f == pytest.approx(3.0, rel=1e-12)
    # the grid holds the sine peaks: the plotted peak is Theta exactly (spec C11)
    assert np.abs(np.sin(p.omega * t)).max() == pytest.approx(1.0, abs=1e-12)


# ----------------------------------------------------------------------------- bad input


def _full(section):
    return {"feeder_bowl": section}


@pytest.mark.parametrize(("path", "value", "key"), [
    (("configurations", "original", "n_thick"), -1, "feeder_bowl.configurations.original.n_thick"),
    (("plates", "types", "thick", "thickness_m"), 0.0,
     "feeder_bowl.plates.types.thick.thickness_m"),
    (("plates", "types", "thin", "thickness_m"), -0.001,
     "feeder_bowl.plates.types.thin.thickness_m"),
    (("excitation", "frequency_Hz"), 0.0, "feeder_bowl.excitation.frequency_Hz"),
    (("plates", "types", "thick", "inventory"), -2, "feeder_bowl.plates.types.thick.inventory"),
    (("search", "n_thick"), [0, 9], "feeder_bowl.search.n_thick"),
    (("configurations", "redesign", "n_thin"), 2, "feeder_bowl.configurations.redesign.n_thin"),
])
def test_bad_input_names_the_key(cfg, schema, path, value, key):
    bad = copy.deepcopy(cfg)
    node = bad
    for part in path[:-1]:
        node = node[part]
    node[path[-1]] = value
    with pytest.raises(ConfigError) as err:
        validate_config(_full(bad), schema)
    assert err.value.path == key


def test_inventory_of_zero_plates_is_rejected(cfg, schema):
    bad = copy.deepcopy(cfg)
    bad["plates"]["types"]["thick"]["inventory"] = 0
    bad["plates"]["types"]["thin"]["inventory"] = 0
    with pytest.raises(ConfigError) as err:
        validate_config(_full(bad), schema)
    assert err.value.path == "feeder_bowl.plates.types"
    assert "at least one plate" in str(err.value)


def test_validate_alone_catches_what_the_schema_also_would(cfg):
    # direct callers (no schema) still get the key path
    bad = copy.deepcopy(cfg)
    bad["plates"]["types"]["thick"]["thickness_m"] = -1e-3
    with pytest.raises(ConfigError, match=r"feeder_bowl\.plates\.types\.thick\.thickness_m"):
        fb.validate(bad)
    bad = copy.deepcopy(cfg)
    bad["excitation"]["frequency_Hz"] = 0
    with pytest.raises(ConfigError, match=r"feeder_bowl\.excitation\.frequency_Hz"):
        fb.validate(bad)


def test_default_config_is_valid(cfg, schema):
    validate_config(_full(cfg), schema)


def test_assumed_endurance_limit_follows_from_the_assumed_ultimate_strength():
    from vibreport.studies.feeder_bowl.strength import marin_endurance_hot_rolled

    # spec 3: 0.5 Su k_a with k_a = 57.7 Su^-0.718 at Su = 400 MPa gives about 156 MPa
    assert marin_endurance_hot_rolled(4.0e8) / 1e6 == pytest.approx(156.29, abs=5e-3)


def test_calibration_formulas_recover_the_truth(p):
    """M0 and I_O from (amplitude, natural frequency) and from two amplitudes, exactly; the
    disc-calibrated single amplitude of the issue: 0.0664 rad -> 5+1 predicted 0.128 rad,
    truth 0.235 rad."""
    import dataclasses

    from vibreport.studies.feeder_bowl import calibration as cal

    truth = dataclasses.replace(p, inertia_factor=1.0)  # thin ring
    a, b = fbm.evaluate(truth, 8, 1), fbm.evaluate(truth, 7, 1)
    assert a.theta == pytest.approx(0.0664, abs=5e-5)
    c1 = cal.from_amplitude_and_frequency(a.k_eq, a.theta, a.f_n, p.omega)
    c2 = cal.from_two_amplitudes(a.k_eq, a.theta, b.k_eq, b.theta, p.omega)
    for c in (c1, c2):
        assert c.M0 == pytest.approx(truth.M0, rel=1e-12)
        assert c.I_O == pytest.approx(truth.I_O, rel=1e-12)
    c0 = cal.from_one_amplitude(a.k_eq, a.theta, p.I_O, p.omega)
    q = cal.params_with(p, c0.M0, c0.I_O)
    assert fbm.evaluate(q, 5, 1).theta == pytest.approx(0.128, abs=5e-4)
    assert fbm.evaluate(truth, 5, 1).theta == pytest.approx(0.235, abs=5e-4)
    # above resonance the sign flips: two sets above resonance still recover the truth
    hi = dataclasses.replace(truth, f=300.0)
    a, b = fbm.evaluate(hi, 3, 0), fbm.evaluate(hi, 2, 0)
    assert a.above_resonance and b.above_resonance
    c = cal.from_two_amplitudes(a.k_eq, a.theta, b.k_eq, b.theta, hi.omega, above_resonance=True)
    assert c.M0 == pytest.approx(hi.M0, rel=1e-10) and c.I_O == pytest.approx(hi.I_O, rel=1e-10)
