"""Hertz constant (Eqs. 7a-7c) against independent closed forms."""

import math

import numpy as np
import pytest

from bearingmodel import PAPER_K, bearing_stiffness, combine_stiffness, contact_geometry, race_stiffness
from bearingmodel.model.contact import dimensionless_deflection, ellipticity


def hamrock_brewe_k(bearing, race):
    """K = Q / delta^1.5 from Hamrock & Brewe's simplified formulas (ASME J. Lubr. Tech. 1983):
    kappa = 1.0339 (Ry/Rx)^0.636, E = 1.0003 + 0.5968 Rx/Ry, F = 1.5277 + 0.6023 ln(Ry/Rx),
    delta = F [9/(2 E R) (Q/(pi kappa E'))^2]^(1/3), independent of the elliptic-integral route."""
    D, dm, f = bearing.ball_diameter, bearing.pitch_diameter, getattr(bearing, f"conformity_{race}")
    sign = 1.0 if race == "inner" else -1.0
    rx = 1.0 / (2.0 / D + sign * 2.0 / (dm - sign * D))  # rolling direction: ball and race radii
    ry = 1.0 / (2.0 / D - 1.0 / (f * D))  # transverse: ball and groove radius f D
    R = 1.0 / (1.0 / rx + 1.0 / ry)
    kappa = 1.0339 * (ry / rx) ** 0.636
    Ebar = 1.0003 + 0.5968 * rx / ry
    Fbar = 1.5277 + 0.6023 * math.log(ry / rx)
    Eprime = bearing.youngs_modulus / (1.0 - bearing.poisson_ratio**2)
    return math.pi * kappa * Eprime / (Fbar**1.5 * math.sqrt(9.0 / (2.0 * Ebar * R)))


def test_curvature_values_of_model_notes(bearing):
    gi = contact_geometry(bearing.with_(conformity_inner=0.52), "inner")
    assert gi.curvature_sum == pytest.approx(325.9, abs=0.05)  # docs/model_notes.md: 325.9 1/m (4 figures)
    # the notes' F(rho) = 0.9405 and delta* = 0.602: half a unit of their last printed digit
    assert gi.curvature_difference == pytest.approx(0.9405, abs=5e-5)
    assert dimensionless_deflection(gi.curvature_difference) == pytest.approx(0.602, abs=5e-4)


@pytest.mark.parametrize("race", ["inner", "outer"])
def test_race_stiffness_matches_hamrock_brewe(bearing, race):
    b = bearing.with_(conformity_inner=0.52, conformity_outer=0.52)
    # Hamrock-Brewe's curve fits are accurate to about 1.5 % in this range of Ry/Rx: 2 % allowed
    assert race_stiffness(b, race) == pytest.approx(hamrock_brewe_k(b, race), rel=0.02)


def test_combined_stiffness_matches_hamrock_brewe_and_model_notes(bearing):
    b = bearing.with_(conformity_inner=0.52, conformity_outer=0.52)
    k_hb = combine_stiffness(hamrock_brewe_k(b, "inner"), hamrock_brewe_k(b, "outer"))
    # each race within the fits' 1.5 % (above), so their series combination too: 2 % allowed
    assert bearing_stiffness(b) == pytest.approx(k_hb, rel=0.02)
    # and the value docs/model_notes.md's table quotes, 9.28e9, to half a unit of its third figure: a
    # guard on the notes (it is this computation's own number; the independent checks are the
    # Hamrock-Brewe fits above and Harris's constant below)
    assert bearing_stiffness(b) == pytest.approx(9.28e9, rel=0, abs=0.005e9)


def test_harris_si_constant(bearing):
    # Harris: K = 2.15e5 sum_rho^-1/2 delta*^-3/2 N/mm^1.5 (sum_rho in 1/mm) for steel; 3 figures -> 0.5 %
    for race in ("inner", "outer"):
        g = contact_geometry(bearing, race)
        dstar = dimensionless_deflection(g.curvature_difference)
        harris = 2.15e5 * (g.curvature_sum * 1e-3) ** -0.5 * dstar**-1.5 * 1000**1.5
        assert race_stiffness(bearing, race) == pytest.approx(harris, rel=0.005)


def test_stiffness_falls_as_conformity_rises(bearing):
    fs = np.linspace(0.505, 0.57, 14)
    ks = [bearing_stiffness(bearing.with_(conformity_inner=f, conformity_outer=f)) for f in fs]
    assert np.all(np.diff(ks) < 0)
    assert ks[0] / ks[-1] > 1.3  # a real dependence, not rounding


def test_ellipticity_limits():
    # equal curvatures: a circle; kappa - 1 is of the order of F (1e-9), far below 1e-6
    assert ellipticity(1e-9) == pytest.approx(1.0, abs=1e-6)
    # kappa grows without bound as F -> 1 (a line contact)
    assert ellipticity(0.999) > ellipticity(0.99) > ellipticity(0.9) > 1.0


def test_series_combination_closed_form():
    # Eq. 7a for two equal contacts: deflections add, so K = K1 / 2^1.5
    assert combine_stiffness(5e9, 5e9) == pytest.approx(5e9 / 2**1.5, rel=1e-14)  # exact but for rounding
    # a contact 2e20 times stiffer shifts K by 1.5 (K1/K2)^(2/3) = 4.4e-14: below 1e-12
    assert combine_stiffness(5e9, 1e30) == pytest.approx(5e9, rel=1e-12)


def test_paper_k_units():
    # 49582 N/mm^1.5 in N/m^1.5 is 1.5679e9; the notes print 1.568e9, to half a unit of its 4th figure
    assert PAPER_K == pytest.approx(1.568e9, rel=0, abs=0.0005e9)
