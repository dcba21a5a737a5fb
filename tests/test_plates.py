"""Leaf-spring plate mechanics (vibreport.numerics.plates) with the feeder-bowl plates.

Reference values are the spec's recomputation of the source's MATLAB inputs
(studies/feeder_bowl.md, sections 4 and 7), printed there to 7 significant digits.
"""

import math

import pytest

from vibreport.numerics import plates

E, L, B = 2.07e11, 0.13743, 0.077
T1, T2 = 0.00965, 0.00647
SPEC7 = 1e-6  # the spec prints 7 significant digits: half a unit in the 7th digit is < 1e-6


def test_second_moment_and_cantilever_stiffness_match_spec():
    assert plates.second_moment_rect(B, T1) == pytest.approx(5.766223e-9, rel=SPEC7)
    assert plates.second_moment_rect(B, T2) == pytest.approx(1.737890e-9, rel=SPEC7)
    assert plates.plate_stiffness(E, B, T1, L) == pytest.approx(1.379553e6, rel=SPEC7)
    assert plates.plate_stiffness(E, B, T2, L) == pytest.approx(4.157854e5, rel=SPEC7)
    # k1/k2 = (t1/t2)^3 exactly (same E, b, l); only round-off separates the two forms
    assert plates.plate_stiffness(E, B, T1, L) / plates.plate_stiffness(E, B, T2, L) == \
        pytest.approx((T1 / T2) ** 3, rel=1e-14)


@pytest.mark.parametrize("t", [T1, T2])
@pytest.mark.parametrize("boundary", ["cantilever", "fixed_guided"])
def test_finite_elements_reproduce_closed_form(t, boundary):
    # Hermite cubics are exact for nodal loads: the difference is round-off of the
    # 20x20 solve (~1e-13); 1e-9 is the spec's C1 tolerance
    I = plates.second_moment_rect(B, t)
    k_fe = plates.fe_tip_stiffness(E, I, L, 10, boundary)
    assert k_fe == pytest.approx(plates.plate_stiffness(E, B, t, L, boundary), rel=1e-9)


def test_fixed_guided_is_four_times_cantilever():
    ratio = (plates.plate_stiffness(E, B, T1, L, "fixed_guided")
             / plates.plate_stiffness(E, B, T1, L))
    assert ratio == pytest.approx(4.0, rel=1e-15)  # exact factors 12/3


def test_single_element_is_already_exact():
    I = plates.second_moment_rect(B, T1)
    assert plates.fe_tip_stiffness(E, I, L, 1) == pytest.approx(3 * E * I / L**3, rel=1e-12)


def test_cantilever_tip_stress_two_ways_and_spec_value():
    # redesign 5+1: delta = R * Theta = 0.2286 * 0.0855978 m; spec C9: 3104.31 MPa
    delta = 0.2286 * 0.08559783
    sigma = plates.tip_stress(E, T1, L, delta)
    assert sigma == pytest.approx(3 * E * T1 * delta / (2 * L**2), rel=1e-15)
    F = plates.plate_stiffness(E, B, T1, L) * delta
    assert plates.root_stress_from_force(F, L, B, T1) == pytest.approx(sigma, rel=1e-12)
    assert sigma / 1e6 == pytest.approx(3104.31, abs=0.005)  # spec prints 2 decimals


def test_fixed_guided_stress_is_twice_cantilever_at_equal_deflection():
    d = 1e-3
    assert plates.tip_stress(E, T1, L, d, "fixed_guided") == \
        pytest.approx(2 * plates.tip_stress(E, T1, L, d), rel=1e-15)
    F = plates.plate_stiffness(E, B, T1, L, "fixed_guided") * d
    assert plates.root_stress_from_force(F, L, B, T1, "fixed_guided") == \
        pytest.approx(plates.tip_stress(E, T1, L, d, "fixed_guided"), rel=1e-12)


def test_first_yield_deflection_matches_spec():
    # spec 5.5: thick plate yields at 1.576 mm (theta 0.00689 rad), thin at 2.350 mm
    dy1 = plates.deflection_at_stress(2.5e8, E, T1, L)
    dy2 = plates.deflection_at_stress(2.5e8, E, T2, L)
    assert dy1 == pytest.approx(2 * 2.5e8 * L**2 / (3 * E * T1), rel=1e-14)
    assert dy1 * 1e3 == pytest.approx(1.576, abs=5e-4)  # 4 digits printed
    assert dy1 / 0.2286 == pytest.approx(0.00689, abs=5e-6)
    assert dy2 * 1e3 == pytest.approx(2.350, abs=5e-4)
    assert math.isclose(plates.tip_stress(E, T1, L, dy1), 2.5e8, rel_tol=1e-14)


def test_bad_arguments():
    with pytest.raises(ValueError, match="boundary"):
        plates.plate_stiffness(E, B, T1, L, "pinned")
    with pytest.raises(ValueError, match="n_elements"):
        plates.fe_tip_stiffness(E, 1e-9, L, 0)
