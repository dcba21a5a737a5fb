"""Equivalent damping of V^2 and friction dampers (spec 2.7, 6.6, 6.11; oracle 4.5)."""

from __future__ import annotations

import numpy as np
import pytest

from vibreport.numerics import linearization as lz


@pytest.mark.parametrize("kind", lz.KINDS)
@pytest.mark.parametrize(("p", "a", "w"), [(1.0, 1.0, 1.0), (110000.0, 0.4, 1.0), (5560.0, 0.08, 1.23)])
def test_cycle_energy_quadrature(kind, p, a, w):
    # 1e-9: adaptive quadrature of a smooth (kinked for friction, split there) integrand
    assert lz.cycle_energy_quadrature(kind, p, a, w) == pytest.approx(
        float(lz.cycle_energy(kind, p, a, w)), rel=1e-9)


@pytest.mark.parametrize("kind", lz.KINDS)
def test_rayleigh_mean_energy_quadrature(kind):
    assert lz.rayleigh_mean_energy_quadrature(kind, 2.0, 0.3, 1.1) == pytest.approx(
        float(lz.rayleigh_mean_energy(kind, 2.0, 0.3, 1.1)), rel=1e-11)


def test_printed_formula_constants():
    assert float(lz.cycle_energy("v2", 1, 1, 1)) == pytest.approx(8 / 3, rel=1e-15)
    assert float(lz.rayleigh_mean_energy("v2", 1, 1, 1)) == pytest.approx(10.026513, abs=5e-7)
    assert float(lz.rayleigh_mean_energy("friction", 1, 1, 1)) == pytest.approx(
        2 * np.sqrt(2 * np.pi), rel=1e-15)


def test_linear_limits():
    # a linear dashpot is its own equivalent in every version
    for fn in (lambda: lz.c_eq_harmonic("linear", 3.0, 0.2, 1.5),
               lambda: lz.c_eq_rayleigh("linear", 3.0, 0.2, 1.5),
               lambda: lz.c_eq_gaussian("linear", 3.0, 0.7)):
        assert float(fn()) == pytest.approx(3.0, rel=1e-14)


def test_oracle_4_5_formulas():
    c, F, X, w, sv = 2.0, 5.0, 0.3, 1.7, 0.4
    assert float(lz.c_eq_harmonic("friction", F, X, w)) == pytest.approx(4 * F / (np.pi * w * X))
    assert float(lz.c_eq_harmonic("v2", c, X, w)) == pytest.approx(8 * c * w * X / (3 * np.pi))
    assert float(lz.c_eq_gaussian("friction", F, sv)) == pytest.approx(F * np.sqrt(2 / np.pi) / sv)
    assert float(lz.c_eq_gaussian("v2", c, sv)) == pytest.approx(c * np.sqrt(8 / np.pi) * sv)


@pytest.mark.parametrize("kind", ["v2", "friction"])
def test_gaussian_sl_by_sampling(kind):
    # E[v f(v)]/sigma_v^2 (= E[f'(v)]) by 2e6 Gaussian samples: SE ~ 0.1 % -> 0.5 % tolerance
    rng = np.random.default_rng(7)
    sv = 0.35
    v = rng.normal(0.0, sv, 2_000_000)
    est = np.mean(v * lz.damper_force(kind, 2.0, v)) / sv**2
    assert est == pytest.approx(float(lz.c_eq_gaussian(kind, 2.0, sv)), rel=5e-3)


@pytest.mark.parametrize("kind", ["v2", "friction"])
def test_gaussian_equals_rayleigh_at_sigma_v(kind):
    s, w = 0.12, 1.3
    assert float(lz.c_eq_gaussian(kind, 4.0, w * s)) == pytest.approx(
        float(lz.c_eq_rayleigh(kind, 4.0, s, w)), rel=1e-14)


def test_zeta2_equivalent_and_inversion_section4():
    m, Om, f, zeta2 = 250000.0, 2 * np.pi * 0.2, 0.98, np.sqrt(0.02) / 2
    sR = 0.0811  # spec 2.9 (rounded sigma_R)
    C = lz.parameter_for_zeta2("v2", zeta2, sR, m, Om, f)
    Fr = lz.parameter_for_zeta2("friction", zeta2, sR, m, Om, f)
    assert pytest.approx(278750, rel=5e-4) == C  # spec 2.9: 278 750
    # spec 2.9 prints 5 566 with k from f = 1/1.02 but f = 0.98 in the formula; with f = 0.98
    # throughout it is 5 561.4 (source: 5 560)
    assert Fr == pytest.approx(5561.4, rel=5e-5)
    # closed forms of spec 2.7
    k = m * (f * Om) ** 2
    assert float(lz.zeta2_equivalent("v2", C, sR, m, Om, f)) == pytest.approx(
        np.sqrt(2 / np.pi) * C * sR * f / m, rel=1e-13)
    assert float(lz.zeta2_equivalent("friction", Fr, sR, m, Om, f)) == pytest.approx(
        Fr * f / (np.sqrt(2 * np.pi) * k * sR), rel=1e-13)
    assert float(lz.zeta2_equivalent("v2", C, sR, m, Om, f)) == pytest.approx(zeta2, rel=1e-13)


def test_unknown_kind():
    with pytest.raises(ValueError):
        lz.cycle_energy("viscoelastic", 1.0, 1.0, 1.0)
