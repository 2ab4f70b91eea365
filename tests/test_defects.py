"""Hermite basis and defect pulses (Eqs. 8a-9d)."""

import math

import numpy as np
import pytest

import bearingmodel as bm
from bearingmodel import (
    PAPER_DT,
    SHAPES,
    Defect,
    cage_speed,
    geometric_depth,
    hermite_basis,
    hermite_pulse,
    pulse_shape,
)
from bearingmodel.model.contact import contact_ellipse
from bearingmodel.model.defects import hermite_basis_derivative, hermite_curve
from bearingmodel.model.defects.base import pit_depth, pit_load_loss
from bearingmodel.model.dynamics import describe

EPS = 1e-6  # central-difference step; the error of the difference is O(EPS^2) ~ 1e-12


def test_hermite_basis_end_values_and_slopes():
    h0, h1, h2, h3 = hermite_basis([0.0, 1.0])
    d0, d1, d2, d3 = hermite_basis_derivative([0.0, 1.0])
    assert list(h0) == [1, 0] and list(h1) == [0, 1] and list(h2) == [0, 0] and list(h3) == [0, 0]
    assert list(d0) == [0, 0] and list(d1) == [0, 0] and list(d2) == [1, 0] and list(d3) == [0, 1]
    t = np.linspace(0, 1, 11)
    h0, h1, _, _ = hermite_basis(t)
    assert h0 + h1 == pytest.approx(np.ones_like(t), abs=1e-15)  # partition of unity, exact but for rounding


def test_basis_derivatives_match_finite_differences():
    t = np.linspace(0.05, 0.95, 19)
    plus, minus = hermite_basis(t + EPS), hermite_basis(t - EPS)
    # the difference's error: truncation ~1e-12 (EPS), and rounding of p - m (values <= 1) divided by
    # 2 EPS: ~2e-16 / 1e-6 = 2e-10; 1e-8 is 50 times that
    for p, m, d in zip(plus, minus, hermite_basis_derivative(t)):
        assert (p - m) / (2 * EPS) == pytest.approx(d, abs=1e-8)


def test_pulse_is_the_hermite_curve_from_minus_one_to_one():
    t = np.linspace(0, 1, 24)
    assert hermite_pulse(0.0) == -1.0 and hermite_pulse(1.0) == 1.0
    assert hermite_pulse(t) == pytest.approx(hermite_curve(t, -1.0, 1.0), abs=1e-15)  # Eq. 9c from 9a: rounding only
    assert hermite_pulse(0.5) == pytest.approx(0.0, abs=1e-15)  # odd about the midpoint: zero but for rounding
    slope = (hermite_pulse(np.array([EPS, 1.0])) - hermite_pulse(np.array([0.0, 1.0 - EPS]))) / EPS
    assert np.all(np.abs(slope) < 1e-5)  # flat ends (zero tangents): O(EPS) one-sided difference


def test_other_shapes():
    u = np.array([0.0, 0.25, 0.5, 0.75])
    tol = 1e-15  # closed forms of values <= 1: rounding only (sin(pi/4) against sqrt(0.5) differ by 1e-16)
    assert pulse_shape("rectangular", u) == pytest.approx([1, 1, 1, 1], abs=tol)
    assert pulse_shape("triangular", u) == pytest.approx([0, 0.5, 1, 0.5], abs=tol)
    assert pulse_shape("half_sine", u) == pytest.approx([0, math.sqrt(0.5), 1, math.sqrt(0.5)], abs=tol)
    assert pulse_shape("hermite_flipped", u) == pytest.approx(-hermite_pulse(u), abs=tol)
    assert pulse_shape("hermite", np.array([-0.1, 1.0, 1.5])) == pytest.approx([0, 0, 0], abs=tol)  # outside


def test_ball_path_is_a_finite_ball_over_a_gap():
    """``ball_path`` against the geometry of a ball of radius r rolled over a flat gap [0, w]: at each
    place x of its centre, the lowest centre height at which the ball touches none of the surface's
    points outside the gap (sampled, both edges included), found by brute force."""
    r, w = 7.94e-3 / 2, 0.021 * 0.0254  # CWRU's ball, its largest outer-race slot
    u = np.linspace(0.0, 1.0, 73)  # u = 1 is outside (S = 0), where the ball is back on the surface
    x = u * w
    surface = np.concatenate((np.linspace(-r, 0.0, 2001), np.linspace(w, w + r, 2001)))
    gap = np.abs(x[:, None] - surface[None, :])
    height = np.sqrt(np.clip(r * r - gap**2, 0.0, None)).max(axis=1)
    exact = r - height
    model = geometric_depth(2 * r, w) * pulse_shape("ball_path", u)
    # the parabola s^2 / (2 r) for r - sqrt(r^2 - s^2), scaled to the exact drop at the middle: its
    # relative error is at most w^2 / (16 r^2) (1.1e-3 here) to leading order; the edges are
    # sampled points, so the brute force is exact but for rounding (~1e-18 m, eps r, on ~9e-6 m)
    bound = w * w / (16 * r * r)
    assert bound < 1.2e-3
    assert model == pytest.approx(exact, rel=1.05 * bound, abs=1e-18)
    assert model[36] == pytest.approx(exact[36], rel=1e-12)  # the middle, where both edges hold the ball
    assert np.all(pulse_shape("ball_path", u) >= 0.0)  # never pressed


def test_the_flat_outer_race_puts_the_drop_of_a_cwru_slot_some_20_percent_high():
    """pulses.py and docs/model_notes.md: with the outer race taken as flat, the drop of a 0.021 in
    (0.53 mm) gap is some 20 % above the concave race's, whose own sag across the gap it leaves in."""
    from bearingmodel import load_bearing
    from bearingmodel.model.defects.base import chord_sag

    b = load_bearing("SKF6205")
    w = 0.021 * 0.0254
    flat = Defect(0.0, w).amplitude(b)
    assert flat == pytest.approx(
        geometric_depth(b.ball_diameter, w), rel=1e-12
    )  # the outer race's drop is the flat one
    concave = flat - chord_sag((b.pitch_diameter + b.ball_diameter) / 2, w)  # R_o = (d_m + D) / 2, contact angle 0
    assert 1.15 < flat / concave < 1.25  # "some 20 %": 1.20


def test_ball_path_opens_smoothly_and_turns_at_the_exit_edge():
    s = lambda v: pulse_shape("ball_path", np.array(v, float))  # noqa: E731
    slope_entry = (s([EPS]) - s([0.0])) / EPS
    slope_exit = (s([1.0 - EPS]) - s([1.0 - 2 * EPS])) / EPS
    # S = 4 u^2 near the entry, 4 (1 - u)^2 near the exit: the one-sided differences are 4 EPS and
    # -12 EPS (4e-6 and -1.2e-5), where a slope of order one would give about 1
    assert abs(slope_entry[0]) < 2e-5 and abs(slope_exit[0]) < 2e-5
    left = (s([0.5]) - s([0.5 - EPS])) / EPS
    right = (s([0.5 + EPS]) - s([0.5])) / EPS
    # S' = 8 u before the middle and -8 (1 - u) after: +-4 at it, to O(EPS) of the one-sided differences
    assert left[0] == pytest.approx(4.0, abs=1e-5) and right[0] == pytest.approx(-4.0, abs=1e-5)


@pytest.mark.parametrize("width_mm,drop_um", [(0.5, 7.9), (1.0, 31.6), (1.5, 71.5)])
def test_geometric_depth(width_mm, drop_um):
    # docs/model_notes.md: r - sqrt(r^2 - L^2/4) for r = 3.97 mm, given to 0.1 um
    assert geometric_depth(7.94e-3, width_mm * 1e-3) * 1e6 == pytest.approx(drop_um, abs=0.05)


def test_stay_instants_are_derived(bearing, rig):
    wc = cage_speed(bearing, rig.shaft_speed)
    n1 = Defect.from_mm_deg(1.0).stay_instants(bearing, wc, PAPER_DT)
    # 1 mm on the outer raceway (R_o = 23.49 mm) spans 2.439 deg; at 0.1 deg per step: 24.4 steps.
    # The paper's Eq. 9d uses 23; this is the derived value, to half a unit of its last digit.
    assert n1 == pytest.approx(24.4, abs=0.05)
    n05 = Defect.from_mm_deg(0.5).stay_instants(bearing, wc, PAPER_DT)
    assert n05 == pytest.approx(n1 / 2, rel=1e-12)  # linear in size, as Section 2.3 says: rounding only


def test_additional_deflection_follows_the_ball(bearing):
    d = Defect.from_mm_deg(1.0, position_deg=60.0)
    phi = d.angular_width(bearing)
    angles = d.position + np.array([-1e-3, 0.0, 0.5 * phi, phi * (1 - 1e-9), phi + 1e-3]) + 2 * math.pi
    delta = d.additional_deflection(bearing, angles)
    h = d.amplitude(bearing)
    # the angles' 2 pi wrap moves u by ~1e-14 (4e-16 rad over a 0.04 rad width), the pulse by at most
    # three times that of h (S = -1 + 6u^2 - 4u^3 has slopes up to 3); at phi (1 - 1e-9) it is
    # 1 - O(1e-18): 1e-9 h is a wide margin
    assert delta == pytest.approx([0.0, -h, 0.0, h, 0.0], abs=1e-9 * h)


@pytest.mark.parametrize("shape", sorted(SHAPES))
def test_the_numpy_pulse_is_the_kernels_function(shape):
    """pulse_shape (numpy) is the kernel's compiled shape_value, vectorised: the same numbers to the bit."""
    from bearingmodel.model.defects import shape_value

    u = np.linspace(0.0, 0.999, 37)
    assert np.array_equal(pulse_shape(shape, u), np.array([shape_value(SHAPES[shape], v) for v in u]))


def test_pit_shape_is_the_chord_of_the_disc_under_the_contact():
    """S(u) of ``pit`` against the geometry: the chord of a disc of diameter d at the place u d
    along it, 2 sqrt(c^2 - y^2) with c = d/2 and y = (u - 1/2) d, divided by d (to rounding)."""
    u = np.linspace(0.0, 1.0, 1001, endpoint=False)
    d = 0.5e-3
    y = (u - 0.5) * d
    chord = 2.0 * np.sqrt(np.maximum((d / 2) ** 2 - y**2, 0.0))
    assert np.allclose(pulse_shape("pit", u), chord / d, rtol=0.0, atol=1e-12)
    assert pulse_shape("pit", np.array([0.5]))[0] == 1.0


def test_pit_depth_takes_the_pits_share_off_the_ball():
    """Eq. (6a) at the pit's depth: K (delta - Delta)^1.5 = (1 - L) K delta^1.5 with L the disc's
    share on the Hertz ellipse of that load (to rounding); a smaller share for a longer contact."""
    b = bm.load_bearing()
    for race, d, Q, delta in (("outer", 0.1778e-3, 86.6, 14.5e-6), ("inner", 0.5334e-3, 250.0, 4e-6)):
        ell = contact_ellipse(b, race, Q)
        share = pit_load_loss(d, ell.semi_major, ell.semi_minor)
        h = pit_depth(b, race, d, Q, delta)
        assert (delta - h) ** 1.5 == pytest.approx((1.0 - share) * delta**1.5, rel=1e-12)
        assert 0.0 < h < delta
    assert pit_depth(b, "outer", 0.3e-3, 400.0, 1e-5) < pit_depth(b, "outer", 0.3e-3, 50.0, 1e-5)


def test_pit_depth_comes_from_each_cases_static_equilibrium():
    """simulate gives a depthless pit the depth of the ball it meets at rest: on the load line the
    ball of Eq. (6a) at the ring's static displacement (its load, its own stiffness, its clearance);
    none at 12:00 without a preload, -gamma's ball with a preload and no load; for an inner-race pit
    Eq. (4)'s most loaded ball. A given depth and other shapes stay as they are; without a case the
    pit has no depth to report."""
    rig = bm.load_rig()
    b = rig.bearing
    w = 0.2e-3
    on_line = -0.5 * w / (b.pitch_diameter / 2 + b.ball_diameter / 2)  # the pit's centre on the load line

    def pit(position=on_line, **kw):
        return Defect(position=position, width=w, shape="pit", **kw)

    K2 = 2.0 * b.load_deflection_constant
    cases = [
        bm.Case(load=200.0, clearance=-5e-6, defects=(pit(),)),
        bm.Case(load=600.0, stiffness=K2, defects=(pit(), pit(location="inner", position=1.0))),
        bm.Case(load=300.0, defects=(pit(position=math.pi),)),
        bm.Case(load=0.0, clearance=-3e-6, defects=(pit(position=math.pi),)),
        bm.Case(defects=(Defect.from_mm_deg(0.2, 0.0, shape="pit", depth_um=1.0),)),
        bm.Case(defects=(Defect.from_mm_deg(0.2, 0.0, shape="ball_path"),)),
    ]
    got = describe(rig, cases, t_end=0.05).cases
    for c_in, c_out in zip(cases[:2], got[:2]):
        K = b.load_deflection_constant if c_in.stiffness is None else c_in.stiffness
        gamma = b.clearance if c_in.clearance is None else c_in.clearance
        eq = bm.static_equilibrium(b, c_in.load, stiffness=K, clearance=gamma)
        delta = eq.x - gamma  # the ball on the load line (the ring moves along the load: y ~ 0)
        assert c_out.defects[0].depth == pytest.approx(pit_depth(b, "outer", w, K * delta**1.5, delta), rel=1e-9)
        assert delta == pytest.approx(eq.delta_max, rel=1e-6)
    eq = bm.static_equilibrium(b, 600.0, stiffness=K2)
    assert got[1].defects[1].depth == pit_depth(b, "inner", w, eq.q_max_eq4, eq.delta_max)
    assert got[2].defects[0].depth == 0.0  # no ball is pressed at 12:00 with 20 um of clearance
    d3 = 3e-6
    assert got[3].defects[0].depth == pytest.approx(pit_depth(b, "outer", w, b.load_deflection_constant * d3**1.5, d3))
    assert got[4].defects[0].depth == pytest.approx(1e-6) and got[5].defects[0] == cases[5].defects[0]
    with pytest.raises(ValueError, match="pit"):
        pit().contacts(b)
    with pytest.raises(ValueError, match="ball_load"):
        pit_depth(b, "outer", w, 0.0, 1e-6)


@pytest.mark.parametrize("location", ["outer", "inner"])
def test_a_defects_centre_is_the_middle_of_the_arc_its_deflection_covers(bearing, location):
    # Second method: the arc where additional_deflection (the kernel's arithmetic) is non-zero, on a
    # grid of 1e-6 rad; each end is found to within one step, so its middle is Defect.centre to
    # within half a step. The inner race's balls run through it backwards, so its centre lies below
    # its position, the outer race's above.
    d = bm.Defect(1.0, 1e-3, location=location, shape="pit", depth=1e-5)
    angle = np.arange(0.8, 1.2, 1e-6)
    inside = angle[d.additional_deflection(bearing, angle) != 0.0]
    middle = 0.5 * (inside.min() + inside.max())
    assert abs(middle - d.centre(bearing)) < 0.5e-6
    assert (d.centre(bearing) - d.position) * d.site.direction > 0.0
