"""Inner-race and rolling-element defects: their geometry, their kinematics and their physics (issue 11).

The lines a defect makes are checked against the closed forms of Eqs. 1-3 (BPFI, 2 x BSF, FTF), the
depths against a second computation of the geometry, the load-zone physics against the healthy
bearing run beside it.
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

import bearingmodel as bm
from bearingmodel import Case, Defect, geometric_depth, simulate

BAND = (2000.0, 5500.0)  # the envelope band of notebooks 09, 11 and 12 (as for the CWRU records)


def ball_centre_drop(r, R, L, convex):
    """Second method: place the ball's centre on the defect's axis where it is at distance r from both
    edges of the gap, found numerically, and compare with where it sits on the intact race."""
    edge = (0.5 * L, math.sqrt(R * R - 0.25 * L * L))  # an edge of the gap, from the ring's centre
    if convex:  # the ball outside the ring: centre at height h above the ring's centre
        h = brentq(lambda h: math.hypot(edge[0], h - edge[1]) - r, edge[1], edge[1] + r)
        return (R + r) - h
    h = brentq(lambda h: math.hypot(edge[0], edge[1] - h) - r, edge[1] - r, edge[1])  # inside the ring
    return h - (R - r)


@pytest.mark.parametrize("width_mm", [0.2, 0.5, 1.0, 1.5, 3.0])
def test_drop_into_a_gap_on_a_curved_race_matches_the_geometry_solved_numerically(bearing, width_mm):
    r, L = 0.5 * bearing.ball_diameter, width_mm * 1e-3
    R_i, R_o = bearing.inner_raceway_radius, bearing.outer_raceway_radius
    # brentq to 1e-12 m; the closed form is exact, so the two agree to rounding of the square roots
    assert geometric_depth(bearing.ball_diameter, L, race_radius=R_i) == pytest.approx(
        ball_centre_drop(r, R_i, L, convex=True), abs=1e-11
    )
    assert geometric_depth(bearing.ball_diameter, L, race_radius=-R_o) == pytest.approx(
        ball_centre_drop(r, R_o, L, convex=False), abs=1e-11
    )
    # each location's default: the inner race with its curvature, the outer taken as flat (notebook 03)
    inner = Defect(0.0, L, location="inner").amplitude(bearing)
    assert inner == pytest.approx(ball_centre_drop(r, R_i, L, convex=True), abs=1e-11)
    # the same formula: rounding only
    assert Defect(0.0, L).amplitude(bearing) == pytest.approx(r - math.sqrt(r * r - L * L / 4), rel=1e-14, abs=0)


def test_a_ball_defect_drops_by_each_race_s_geometry_at_its_two_contacts(bearing):
    d = Defect.from_mm_deg(1.0, location="ball")
    (off_o, h_o), (off_i, h_i) = d.contacts(bearing)
    assert (off_o, off_i) == (0.0, math.pi)
    assert h_o == Defect.from_mm_deg(1.0).amplitude(bearing)
    assert h_i == Defect.from_mm_deg(1.0, location="inner").amplitude(bearing)
    # 31.61 (ball) + 8.04 (inner raceway) um, 6205: the total (39.6527) to 0.01 um
    assert h_i * 1e6 == pytest.approx(39.65, abs=0.005)
    given = Defect.from_mm_deg(1.0, depth_um=5.0, location="ball").contacts(bearing)
    assert [h for _, h in given] == [5.0 * 1e-6] * 2  # the given depth at both contacts (um -> m)


def test_a_defect_of_zero_depth_is_the_healthy_bearing_to_the_bit_for_every_location(rig):
    """Every location in one batch, each alone and all three together: depth 0 adds +0.0 to a gap."""
    zero = [Defect.from_mm_deg(1.0, 30.0, depth_um=0.0, location=loc) for loc in ("outer", "inner", "ball")]
    cases = [Case()] + [Case(defects=(d,)) for d in zero] + [Case(defects=tuple(zero))]
    res = simulate(rig, cases, t_end=0.05)
    for name in ("x", "y", "vx", "vy", "ax", "ay"):
        out = getattr(res, name)
        for k in range(1, len(cases)):
            assert np.array_equal(out[k], out[0]), (name, k)
    # and a defect of nonzero depth does change it (the comparison can fail)
    live = simulate(rig, [Case(defects=(Defect.from_mm_deg(1.0, 30.0, location="inner"),))], t_end=0.05)
    assert not np.array_equal(live.x[0], res.x[0])


def envelope_lines(rig, location, t_end=2.0, t_discard=1.0, **case):
    res = simulate(rig, Case(defects=(Defect.from_mm_deg(1.0, 0.0, location=location),), **case), t_end=t_end)
    res = res.after(t_discard)
    return bm.envelope_spectrum(res.ax[0], res.sample_rate, band=BAND)


@pytest.mark.parametrize("bearing_name", ["SKF6205", "SKF6203"])
@pytest.mark.parametrize("location", ["inner", "ball"])
def test_the_envelope_peaks_at_the_location_s_line_with_its_sidebands(bearing_name, location):
    """Inner race: BPFI with sidebands at +- f_s (the defect turns through the load zone once per shaft
    turn); ball: 2 x BSF with sidebands at +- FTF (its ball goes round with the cage). The line is
    where Eqs. 1-3 put it within one bin (0.5 Hz here), for the 6205 (5.4152 and 4.7135 f_s, CWRU's
    multiples) and the 6203 (4.9469 and 3.9874 f_s)."""
    rig = bm.load_rig("kulkarni2014").with_(bearing=bm.load_bearing(bearing_name))
    f = bm.defect_frequencies(rig.bearing, rig.shaft_speed)
    line, side = (f.bpfi, f.shaft) if location == "inner" else (f.two_bsf, f.ftf)
    cwru = {("SKF6205", "inner"): 5.4152, ("SKF6205", "ball"): 4.7135}
    cwru.update({("SKF6203", "inner"): 4.9469, ("SKF6203", "ball"): 3.9874})
    assert line / f.shaft == pytest.approx(cwru[bearing_name, location], abs=5e-4)  # CWRU rounds to 4 decimals
    env = envelope_lines(rig, location)
    a = env.amplitude
    floor = np.median(a[(env.freq > 5) & (env.freq < 4 * line)])
    near = np.abs(env.freq - line) < 0.5 * side
    peak = int(np.argmax(np.where(near, a, 0.0)))
    assert abs(env.freq[peak] - line) <= env.resolution
    assert a[peak] > 10 * floor  # a line, not the floor (>= 15x seen; the floor is the median level)
    for sign in (-1, 1):
        amp, freq = env.amplitude_at(line + sign * side, tolerance=env.resolution)
        assert abs(freq - (line + sign * side)) <= env.resolution
        assert amp > 0.2 * a[peak]  # seen: 0.46-0.90 of the line


def test_an_inner_defect_outside_the_load_zone_leaves_the_rotor_as_the_healthy_one(rig):
    """Zero clearance: the load zone is exactly the half |theta| < 90 deg. A defect that stays between
    110 and 218 deg for the whole run (7.5 ms, 1.1 ball passes, balls cross it) cannot touch a ball
    if it only opens a gap: the response is the healthy one to the bit. The paper's Hermite pulse
    also presses the ball (Delta = -depth at entry, Eq. 9c): it reaches balls outside the zone."""
    t_end = 7.5e-3
    healthy = simulate(rig, Case(clearance=0.0), t_end=t_end)
    b = rig.bearing
    t = healthy.t
    d = Defect.from_mm_deg(1.0, 110.0, location="inner", shape="half_sine")
    theta = bm.cage_speed(b, rig.shaft_speed) * t[:, None] + 2 * math.pi * np.arange(b.n_balls) / b.n_balls
    inside = np.array([d.additional_deflection(b, theta[k], rig.shaft_speed * t[k]) for k in range(t.size)])
    # balls do cross it during the run (two crossings of ~24 steps each, Eq. 9d's stay at the
    # inner ring's relative speed), all of them on the unloaded side
    assert np.count_nonzero(inside) > 40
    assert np.all(np.cos(theta[inside != 0]) < math.cos(math.radians(100.0)))
    for shape in ("half_sine", "rectangular", "triangular"):
        d = Defect.from_mm_deg(1.0, 110.0, location="inner", shape=shape)
        assert np.array_equal(simulate(rig, Case(clearance=0.0, defects=(d,)), t_end=t_end).x, healthy.x), shape
    pressed = simulate(
        rig, Case(clearance=0.0, defects=(Defect.from_mm_deg(1.0, 110.0, location="inner"),)), t_end=t_end
    )
    assert np.max(np.abs(pressed.x - healthy.x)) > 1e-7  # the pressing half makes contact (1.2 um seen)


def test_the_shaft_rate_modulation_deepens_as_the_clearance_narrows_the_load_zone(rig):
    """Modulation index m = (A(BPFI - f_s) + A(BPFI + f_s)) / A(BPFI) of the envelope: the larger the
    clearance, the narrower the load zone (the static zone shrinks from +-90 deg at zero clearance),
    the larger the part of each shaft turn the defect spends unloaded. With the paper's Hermite pulse
    (seen: 0.99, 1.63, 1.72 at 0, 10 and 40 um) strictly rising, by more than 10 % from 0 to 10 um:
    its pressing half acts round most of the bearing at zero clearance. With a gap-only pulse the
    defect is already an on/off gate (m near its limit 2: 1.74 and 1.88 seen at 0 and 80 um): rising
    by more than 5 % from 0 to 80 um, and below 2.05 (the gate's limit plus the reading's spread)."""
    f = bm.defect_frequencies(rig.bearing, rig.shaft_speed)
    clearances = (0.0, 10e-6, 40e-6, 0.0, 80e-6)
    shapes = ("hermite",) * 3 + ("half_sine",) * 2
    cases = [
        Case(clearance=c, defects=(Defect.from_mm_deg(1.0, 0.0, location="inner", shape=sh),))
        for c, sh in zip(clearances, shapes)
    ]
    res = simulate(rig, cases, t_end=5.0, outputs=("ax",)).after(1.0)
    env = bm.envelope_spectrum(res.ax, res.sample_rate, band=BAND)
    tol = env.resolution
    carrier = env.amplitude_at(f.bpfi, tolerance=tol)[0]
    lower = env.amplitude_at(f.bpfi - f.shaft, tolerance=tol)[0]
    m = (lower + env.amplitude_at(f.bpfi + f.shaft, tolerance=tol)[0]) / carrier
    assert np.all(np.diff(m[:3]) > 0), m
    assert m[1] > 1.1 * m[0], m
    assert m[4] > 1.05 * m[3] and np.all(m[3:] < 2.05), m


@pytest.mark.parametrize("location", ["inner", "ball"])
def test_a_gap_only_defect_acts_inside_the_load_zone_the_hermite_pulse_beyond_it(rig, location):
    """Over 40 shaft turns (inner) or 3 cage turns (ball), every encounter of a ball with the defect:
    the count is the kinematic one (BPFI or 2 x BSF times the time, +- 1); with a gap-only pulse a
    ball's load changes only within the dynamic zone (the static +-66 deg plus what the rotor's motion
    adds: 68 deg seen for the inner race, 81 deg for the ball, whose ball rides the whole swing);
    with the Hermite pulse, which presses by the depth, out to its static reach
    arccos((gamma - depth)/delta_r) = 113.6 deg, plus the same few degrees (117 deg seen)."""
    from bearingmodel.model.impacts import defect_impacts

    b = rig.bearing
    f = bm.defect_frequencies(b, rig.shaft_speed)
    eq = bm.static_equilibrium(b, rig.load)
    zone = math.degrees(eq.zone_half_angle)
    T = 40 / f.shaft if location == "inner" else 3 / f.ftf
    cases = [
        Case(defects=(Defect.from_mm_deg(1.0, 0.0, location=location, shape=sh),)) for sh in ("half_sine", "hermite")
    ]
    res = simulate(rig, cases, t_end=1.0 + T, outputs=("x", "y")).after(1.0)
    gap, hermite = defect_impacts(res, 0), defect_impacts(res, 1)
    rate = f.bpfi if location == "inner" else f.two_bsf
    assert abs(len(gap) - rate * T) <= 1.5 and len(hermite) == len(gap)
    reach = math.degrees(math.acos((b.clearance - Defect.from_mm_deg(1.0, location="inner").amplitude(b)) / eq.delta_r))
    gap_hit = gap[gap.impact_n > 0].ball_angle_deg.abs()
    hermite_hit = hermite[hermite.impact_n > 0].ball_angle_deg.abs()
    assert gap_hit.max() < zone + 20.0 and len(gap_hit) > 0
    assert reach < hermite_hit.max() < reach + 10.0
    assert not gap.pressed.any() and hermite.pressed.all()
