"""Hertz constant (Eqs. 7a-7c) against independent closed forms."""

import math

import numpy as np
import pytest
from scipy.integrate import dblquad

import bearingmodel as bm
from bearingmodel import PAPER_K, bearing_stiffness, combine_stiffness, contact_geometry, race_stiffness
from bearingmodel.model.contact import contact_ellipse, dimensionless_deflection, ellipticity
from bearingmodel.model.defects.base import pit_load_loss


def _hamrock_brewe(bearing, race, Q):
    """a, b, delta of the ball-race contact under Q from Hamrock & Brewe's simplified formulas (J.
    Lubr. Technol. 105 (1983) 171-177), independent of the elliptic-integral route: kappa = 1.0339
    (Ry/Rx)^0.636, E = 1.0003 + 0.5968 Rx/Ry, F = 1.5277 + 0.6023 ln(Ry/Rx), a = (6 kappa^2 E Q R /
    (pi E'))^(1/3), b = (6 E Q R / (pi kappa E'))^(1/3), delta = F [9/(2 E R) (Q/(pi kappa E'))^2]^(1/3),
    from the principal radii of the contact (x along the rolling, y across: the groove f D)."""
    D, dm = bearing.ball_diameter, bearing.pitch_diameter
    ring = (dm + D) / 2 if race == "outer" else (dm - D) / 2
    f = bearing.conformity_outer if race == "outer" else bearing.conformity_inner
    Rx = 1.0 / (2.0 / D + (-1.0 if race == "outer" else 1.0) / ring)
    Ry = 1.0 / (2.0 / D - 1.0 / (f * D))
    R = 1.0 / (1.0 / Rx + 1.0 / Ry)
    E1 = bearing.youngs_modulus / (1.0 - bearing.poisson_ratio**2)
    k = 1.0339 * (Ry / Rx) ** 0.6360
    e = 1.0003 + 0.5968 * Rx / Ry
    F = 1.5277 + 0.6023 * math.log(Ry / Rx)
    a = (6.0 * k * k * e * Q * R / (math.pi * E1)) ** (1.0 / 3.0)
    b = (6.0 * e * Q * R / (math.pi * k * E1)) ** (1.0 / 3.0)
    d = F * ((9.0 / (2.0 * e * R)) * (Q / (math.pi * k * E1)) ** 2) ** (1.0 / 3.0)
    return a, b, d


def hamrock_brewe_k(bearing, race):
    """K = Q / delta^1.5 of :func:`_hamrock_brewe` (Hertz: independent of Q)."""
    return 1.0 / _hamrock_brewe(bearing, race, 1.0)[2] ** 1.5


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


# --- The contact ellipse and the load a round pit takes out of it --------------------------------


@pytest.mark.parametrize("race", ["inner", "outer"])
@pytest.mark.parametrize("Q", [50.0, 250.0, 1000.0])
def test_contact_ellipse_agrees_with_hamrock_brewe_and_the_stiffness(race, Q):
    """The semi-axes and approach from the elliptic integrals agree with Hamrock & Brewe's curve
    fits to within their stated accuracy of a few per cent (3 %), and the approach is the one
    race_stiffness's Q = K delta^1.5 gives (the same theory: to rounding)."""
    b = bm.load_bearing()
    e = contact_ellipse(b, race, Q)
    a_hb, b_hb, d_hb = _hamrock_brewe(b, race, Q)
    assert e.semi_major == pytest.approx(a_hb, rel=0.03)
    assert e.semi_minor == pytest.approx(b_hb, rel=0.03)
    assert e.deflection == pytest.approx(d_hb, rel=0.03)
    assert bm.race_stiffness(b, race) * e.deflection**1.5 == pytest.approx(Q, rel=1e-12)
    assert 2.0 / 3.0 * math.pi * e.semi_major * e.semi_minor * e.max_pressure == pytest.approx(Q, rel=1e-12)
    e8 = contact_ellipse(b, race, 8.0 * Q)  # Hertz: lengths as Q^(1/3), the approach as Q^(2/3)
    assert e8.semi_major / e.semi_major == pytest.approx(2.0, rel=1e-12)
    assert e8.deflection / e.deflection == pytest.approx(4.0, rel=1e-12)
    assert e.semi_major > e.semi_minor


def test_contact_ellipse_refuses_a_load_that_is_not_positive():
    with pytest.raises(ValueError, match="load"):
        contact_ellipse(bm.load_bearing(), "outer", 0.0)


@pytest.mark.parametrize("d_over_a", [0.05, 0.3, 0.8, 1.0])
def test_pit_load_loss_strip_is_the_pressure_integral(d_over_a):
    """(3u - u^3)/2 against a two-dimensional quadrature of the Hertz pressure over the strip
    |x| < d/2 (an independent integration; 1e-8, far above quadrature error)."""
    a, b = 1e-3, 0.1e-3
    c = 0.5 * d_over_a * a

    def p(y, x):
        return math.sqrt(max(1.0 - (x / a) ** 2 - (y / b) ** 2, 0.0))

    part, _ = dblquad(p, -c, c, lambda x: -b * math.sqrt(1 - (x / a) ** 2), lambda x: b * math.sqrt(1 - (x / a) ** 2))
    assert pit_load_loss(d_over_a * a, a) == pytest.approx(part / (2.0 * math.pi * a * b / 3.0), abs=1e-8)


@pytest.mark.parametrize("d,b", [(0.18e-3, 0.075e-3), (0.36e-3, 0.08e-3), (0.53e-3, 0.1e-3), (0.3e-3, 0.2e-3)])
def test_pit_load_loss_disc_is_the_pressure_integral(d, b):
    """The disc's share against a two-dimensional quadrature of the Hertz pressure over the disc
    within the ellipse, where the disc reaches past the contact along the track and not across it
    (b < d/2 < a: CWRU's pits) and where it does not (d/2 < b); 1e-7, far above quadrature error."""
    a, c = 1e-3, 0.5 * d

    def p(y, x):
        return math.sqrt(max(1.0 - (x / a) ** 2 - (y / b) ** 2, 0.0))

    def y_end(x):
        return min(math.sqrt(max(c * c - x * x, 0.0)), b * math.sqrt(max(1.0 - (x / a) ** 2, 0.0)))

    part, _ = dblquad(p, -c, c, lambda x: -y_end(x), y_end, epsabs=1e-14, epsrel=1e-10)
    assert pit_load_loss(d, a, b) == pytest.approx(part / (2.0 * math.pi * a * b / 3.0), abs=1e-7)


# (quad asked for 1e-13 warns of its own roundoff near the worst corner; the assertion is the check)
@pytest.mark.filterwarnings("ignore::scipy.integrate.IntegrationWarning")
def test_pit_load_loss_disc_agrees_with_an_adaptive_quadrature():
    """The disc's fixed 48-node rule against scipy's adaptive quad of the same closed-form inner
    integral, split at the kink, to 1e-12 relative (a second method of the same integral), over d/a
    0.01-3 and b/a 0.001-2 on a log grid: the pits of every fault size on every contact the model
    meets; and at the corner where the disc's edge nearly meets the ellipse's. 1e-13 absolute: both
    rules' rounding, far below any share the model uses. quad is asked for 1e-13 relative with up to
    500 subintervals: at that corner, asked for 1e-12 with 200, it is itself 3e-11 off."""
    from scipy.integrate import quad

    from bearingmodel.model.defects.base import _disc_meets_ellipse

    def adaptive(d, a, b):
        c = 0.5 * d

        def over_y(x):
            B = b * math.sqrt(max(1.0 - (x / a) ** 2, 0.0))
            if B == 0.0:
                return 0.0
            Y = min(math.sqrt(max(c * c - x * x, 0.0)), B)
            return (Y * math.sqrt(max(B * B - Y * Y, 0.0)) + B * B * math.asin(min(Y / B, 1.0))) / b

        x_end = min(c, a)
        kinks = [k for k in (_disc_meets_ellipse(c, a, b),) if 0.0 < k < x_end]
        part, _ = quad(over_y, 0.0, x_end, points=kinks or None, epsabs=0.0, epsrel=1e-13, limit=500)
        return min(2.0 * part / (2.0 * math.pi * a * b / 3.0), 1.0)

    a = 1e-3
    for d in np.geomspace(0.01 * a, 3 * a, 13):
        for b in np.geomspace(0.001 * a, 2 * a, 13):
            assert pit_load_loss(d, a, b) == pytest.approx(adaptive(d, a, b), rel=1e-12, abs=1e-13)
    # the rule's worst corner inside that range (where its code comment places it): the disc's edge
    # within 1e-6 of the ellipse's across the track, b close to a
    for d, b in ((2 * 0.999999 * a, 1.001 * a), (2 * 0.999999 * a, 0.999 * a), (2 * 1.000001 * 0.5 * a, 0.5 * a)):
        assert pit_load_loss(d, a, b) == pytest.approx(adaptive(d, a, b), rel=1e-12, abs=1e-13)


def test_pit_load_loss_disc_closed_forms_and_limits():
    """The disc: on a circular contact the centred disc of radius c carries 1 - (1 - c^2/a^2)^(3/2)
    (closed form); on a contact much shorter along the track than the pit it is the strip; it never
    exceeds the strip that holds it; a pit larger than the contact takes all of it."""
    a = 1e-3
    for c in (0.05e-3, 0.3e-3, 0.9e-3):
        assert pit_load_loss(2 * c, a, a) == pytest.approx(1.0 - (1.0 - (c / a) ** 2) ** 1.5, rel=1e-9)
    assert pit_load_loss(0.5e-3, a, 1e-8) == pytest.approx(pit_load_loss(0.5e-3, a), rel=1e-6)
    for d, b in ((0.18e-3, 0.1e-3), (0.36e-3, 0.1e-3), (0.53e-3, 0.08e-3)):
        assert pit_load_loss(d, a, b) <= pit_load_loss(d, a) + 1e-12
    assert pit_load_loss(2.5e-3, a, 0.1e-3) == 1.0
    assert pit_load_loss(2.5e-3, a) == 1.0
    with pytest.raises(ValueError, match="semi_minor"):
        pit_load_loss(0.5e-3, a, -1.0)
    with pytest.raises(ValueError, match="diameter"):
        pit_load_loss(0.0, a)


def test_the_numbers_the_pit_docstrings_state():
    """contact_ellipse's docstring: at 100-250 N the 6205's outer-race contact is 1.2-1.6 mm long
    across the track (2a, to the 0.05 mm its one decimal gives) and about a seventh of that along it
    (kappa between 6.5 and 7.5). The pulses module's docstring: the strip's cubic term, u^3/2 against
    its share (3u - u^3)/2, is 3 %, 9 % and 16 % of it at w = 0.3, 0.5 and 0.65 (to half a point)."""
    b = bm.load_bearing()
    lo, hi = contact_ellipse(b, "outer", 100.0), contact_ellipse(b, "outer", 250.0)
    assert 2e3 * lo.semi_major == pytest.approx(1.2, abs=0.05) and 2e3 * hi.semi_major == pytest.approx(1.6, abs=0.05)
    for e in (lo, hi):
        assert 6.5 < e.semi_major / e.semi_minor < 7.5
    for w, share in ((0.3, 0.03), (0.5, 0.09), (0.65, 0.16)):
        assert (0.5 * w**3) / pit_load_loss(2 * w * 1e-3, 1e-3) == pytest.approx(share, abs=0.005)
