"""Defect locations: each packs and moves as it should (outer fixed, inner with the shaft, ball with its spin)."""

import math

import numba
import numpy as np
import pytest

from bearingmodel import (
    LOCATIONS,
    Case,
    ConstantSpeed,
    Defect,
    bearing_stiffness,
    cage_speed,
    defect_frequencies,
    simulate,
)
from bearingmodel.model import dynamics as dyn
from bearingmodel.model.kinematics import FRAMES


def kernel_gaps(rig, defect, t, cage_angle=0.0):
    """The gaps the compiled kernel gives every ball at time t for one case with ``defect``."""
    bearing = rig.bearing
    prof = ConstantSpeed(rig.shaft_speed)
    table = prof.angles(bearing, np.array([t]))[None]
    base = cage_angle + 2 * math.pi * np.arange(bearing.n_balls) / bearing.n_balls
    th = (table[0, 3, 0] + base)[None]
    df = dyn._pack_defects(bearing, [Case(defects=(defect,))])
    gaps = np.empty((1, bearing.n_balls))
    phis = np.empty(df.position.shape[1])  # _gaps sets every slot's angle, the ball slots' included
    dyn._gaps(df, 0, table, 0, 0, th, bearing.clearance, phis, gaps)
    if df.races[0] < df.position.shape[1]:
        dyn._ball_defect_gaps(df, 0, 0, df.races[0], phis, np.empty(bearing.n_balls), gaps)
    return gaps[0] - bearing.clearance, th[0], table[0, :, 0]


def test_each_location_measures_its_width_on_its_own_surface(bearing):
    d = dict(position=0.0, width=1e-3)
    R_o = 0.5 * (bearing.pitch_diameter + bearing.ball_diameter)
    R_i = 0.5 * (bearing.pitch_diameter - bearing.ball_diameter)
    # each is one division: rounding only (abs=0: pytest's default of 1e-12 would be 1e-9 of these)
    assert Defect(**d).angular_width(bearing) == pytest.approx(1e-3 / R_o, rel=1e-15, abs=0)
    assert Defect(**d, location="inner").angular_width(bearing) == pytest.approx(1e-3 / R_i, rel=1e-15, abs=0)
    assert Defect(**d, location="ball").angular_width(bearing) == pytest.approx(
        2e-3 / bearing.ball_diameter, rel=1e-15, abs=0
    )
    assert [LOCATIONS[n].frame for n in ("outer", "inner", "ball")] == ["fixed", "shaft", "spin"]
    f = defect_frequencies(bearing, 2 * math.pi * 40)
    assert [LOCATIONS[n].characteristic_frequency(f) for n in ("outer", "inner", "ball")] == [f.bpfo, f.bpfi, 2 * f.bsf]


@pytest.mark.parametrize("location", ["outer", "inner"])
def test_the_kernel_puts_a_race_defect_where_the_location_says(rig, location):
    """At several instants, the ball that the kernel finds in the defect and its Delta equal the numpy
    evaluation of Defect.additional_deflection with the frame angle of the location."""
    d = Defect.from_mm_deg(1.0, 10.0, location=location)
    seen = 0
    for t in np.linspace(0.0, 0.05, 400):
        g, th, row = kernel_gaps(rig, d, t)
        expect = d.additional_deflection(rig.bearing, th, frame_angle=row[FRAMES[d.site.frame]])
        # the same pulse function; the angle is reduced by np.mod there and by floor here (1e-16 rad)
        assert g == pytest.approx(expect, rel=0, abs=1e-12 * d.amplitude(rig.bearing))
        assert np.array_equal(g != 0, expect != 0)
        seen += np.count_nonzero(g)
    assert seen > 0  # some ball was inside at some of the instants


def test_the_kernel_moves_an_inner_defect_with_the_shaft(rig):
    """At t the inner defect's entry edge stands at position + omega_s t. The ring overtakes the balls,
    so a ball enters by that edge from the side of larger angles: a ball 1e-6 rad behind the edge
    (in the sense of rotation) has just entered (S = -1, pressed), one 1e-6 rad ahead of it is outside."""
    d = Defect.from_mm_deg(1.0, 0.0, location="inner")
    t = 0.7 / (2 * math.pi * 40)  # 0.7 rad of shaft rotation
    theta_s = rig.shaft_speed * t
    cage = cage_speed(rig.bearing, rig.shaft_speed) * t
    h = d.amplitude(rig.bearing)
    g, th, _ = kernel_gaps(rig, d, t, cage_angle=theta_s - 1e-6 - cage)  # ball 0 at the edge - 1e-6 rad
    # Hermite pulse at entry: -depth; 1e-6 rad in, u = 1.6e-5 of the pulse and -h (1 - 6 u^2) is -h to 1.5e-9
    assert g[0] == pytest.approx(-h, rel=1e-8, abs=0)
    assert np.count_nonzero(g) == 1
    g, _, _ = kernel_gaps(rig, d, t, cage_angle=theta_s + 1e-6 - cage)
    assert g[0] == 0.0
    # the same ball position with the defect fixed (outer, at 0) is far outside it
    g_outer, _, _ = kernel_gaps(rig, Defect.from_mm_deg(1.0, 0.0), t, cage_angle=theta_s - 1e-6 - cage)
    assert g_outer[0] == 0.0


def test_an_inner_defect_is_crossed_in_the_time_of_its_arc_at_the_relative_speed(rig):
    """Ball 0 starts just inside the entry edge and the run follows it: it stays in the defect for
    (L / R_i) / (omega_s - omega_c), the stay of Eq. 9d with the inner ring's relative speed."""
    d = Defect.from_mm_deg(1.0, 0.0, location="inner")
    ts = np.linspace(0.0, 1e-3, 2001)
    inside = np.array([kernel_gaps(rig, d, t, cage_angle=-1e-9)[0][0] != 0.0 for t in ts])
    stay = ts[inside].max() - ts[inside].min()
    expected = d.angular_width(rig.bearing) / d.site.relative_speed(rig.bearing, rig.shaft_speed)
    assert stay == pytest.approx(expected, abs=2 * (ts[1] - ts[0]))  # to the sampling of t
    assert inside[0] and not inside[-1]


def test_the_kernel_applies_a_ball_defect_at_both_races(rig):
    """A ball defect meets the outer race at spin + position in [0, width) and the inner half a turn later,
    on its own ball only."""
    b = rig.bearing
    d = Defect.from_mm_deg(1.0, 0.0, location="ball", ball=3)
    wr = rig.shaft_speed * b.pitch_diameter / (2 * b.ball_diameter) * (1 - (b.ball_diameter / b.pitch_diameter) ** 2)
    phi = d.angular_width(b)
    r, R_i, L = b.ball_diameter / 2, b.inner_raceway_radius, d.width
    h_outer = r - math.sqrt(r * r - L * L / 4)  # the outer race taken as flat
    h_inner = h_outer + R_i - math.sqrt(R_i * R_i - L * L / 4)  # both convex sags
    for spin, inside in (
        (0.25 * phi, h_outer),
        (math.pi + 0.25 * phi, h_inner),
        (2 * phi, False),
        (math.pi - 0.5 * phi, False),
    ):
        g, _, _ = kernel_gaps(rig, d, spin / wr)
        assert np.all(np.delete(g, 3) == 0.0)  # on its own ball only
        if inside:  # a quarter into the pulse: S(1/4) = -4/64 + 6/16 - 1 = -0.6875 (Eq. 9c)
            # S(1/4) and the depths are exact; the angle's round trip t = spin / wr costs ~1e-16 rad
            assert g[3] == pytest.approx(-0.6875 * inside, rel=1e-9, abs=0)
        else:
            assert g[3] == 0.0


def test_inner_defect_turned_by_a_third_of_the_shaft_gives_the_same_response_a_third_of_a_turn_later(rig):
    """Defect B at 2 pi/3 on the inner ring is where defect A (at 0) will be a third of a shaft turn
    later. Started with the ball set turned by what the cage turns in that time, B's configuration at t
    is A's at t + T_s/3, so once the start-up transient is gone x_B(t) = x_A(t + T_s/3)."""
    Ts = 2 * math.pi / rig.shaft_speed
    N = 480  # steps per third of a shaft turn (dt = 1.736e-5 s, near the paper's)
    dt = Ts / 3 / N
    wc = cage_speed(rig.bearing, rig.shaft_speed)
    A = Case(defects=(Defect.from_mm_deg(1.0, 0.0, location="inner"),))
    B = Case(defects=(Defect.from_mm_deg(1.0, 120.0, location="inner"),))
    t_end = 1.5
    ra = simulate(rig, A, t_end=t_end, dt=dt, outputs="x")
    rb = simulate(rig, B, t_end=t_end, dt=dt, outputs="x", cage_angle=wc * Ts / 3)
    k0 = int(1.0 / dt)
    xa = ra.x[0, k0 + N :]
    xb = rb.x[0, k0 : k0 + xa.size]
    swing = np.ptp(xa)
    assert swing > 1e-7  # the defect is felt
    # the two runs start from rest in different configurations; the difference decays with the
    # damping (exp(-C t / 2M) = exp(-25 t): 1e-11 after 1 s); 1e-6 of the swing leaves room for a
    # slower nonlinear decay near loss of contact, and is far below any error of the shift (a step
    # off gives 1e-2)
    assert np.max(np.abs(xb - xa)) < 1e-6 * swing
    assert np.max(np.abs(rb.x[0, k0 : k0 + xa.size] - ra.x[0, k0 : k0 + xa.size])) > 1e-2 * swing  # not trivially equal


def test_widths_the_model_cannot_take_are_refused_per_location(rig):
    b = rig.bearing
    with pytest.raises(ValueError, match=r"width = .*inner race defect.*inner raceway"):
        simulate(rig, Case(defects=(Defect(position=0.0, width=8.0e-3, location="inner"),)), t_end=0.01)
    with pytest.raises(ValueError, match=r"defect ball = 9 is out of range.*0 <= ball <= 8"):
        simulate(rig, Case(defects=(Defect(position=0.0, width=1e-3, location="ball", ball=9),)), t_end=0.01)
    with pytest.raises(ValueError, match=r"location = 'cage' is not one of the allowed values"):
        Defect(position=0.0, width=1e-3, location="cage")
    assert b.n_balls == 9


def test_mixed_locations_batched_equal_single_runs(rig):
    cases = [
        Case(defects=(Defect.from_mm_deg(1.0, 0.0, location="inner"),)),
        Case(defects=(Defect.from_mm_deg(0.5, 30.0, location="ball", ball=2), Defect.from_mm_deg(1.0, 0.0))),
        Case(load=600.0, defects=(Defect.from_mm_deg(1.0, 5.0),)),
        Case(),
    ]
    batch = simulate(rig, cases, t_end=0.05, outputs=("x", "ay"))
    for i, c in enumerate(cases):
        one = simulate(rig, c, t_end=0.05, outputs=("x", "ay"))
        assert np.array_equal(batch.x[i], one.x[0]) and np.array_equal(batch.ay[i], one.ay[0])


def test_hertz_stiffness_of_a_bearing_that_states_none(rig):
    """The CWRU fan-end 6203 states no K: simulate uses its Hertz K, not the 6205 paper's value."""
    from bearingmodel import PAPER_K, Rig, load_bearing

    b = load_bearing("SKF6203")
    assert b.stiffness is None and b.n_balls == 8
    K = bearing_stiffness(b)
    assert b.load_deflection_constant == K
    assert 5e9 < K < 2e10 and K != PAPER_K  # a Hertz value of the same order as the 6205's 9.3e9
    fan = Rig(bearing=b, mass=4.0, damping=200.0, load=424.0, shaft_speed=rig.shaft_speed)
    case = Case(defects=(Defect.from_mm_deg(0.5, 0.0),))
    default = simulate(fan, case, t_end=0.05, outputs="x")
    assert default.info["stiffness"] == K
    assert np.array_equal(default.x, simulate(fan, case, t_end=0.05, outputs="x", stiffness=K).x)
    # the Hertz K is several times the paper's: any clear difference shows the default is not PAPER_K
    assert not np.allclose(default.x, simulate(fan, case, t_end=0.05, outputs="x", stiffness=PAPER_K).x)
    # and the paper's bearing keeps the paper's stated value
    assert rig.bearing.load_deflection_constant == PAPER_K


@pytest.mark.parametrize(
    "location,words", [("outer", "outer race"), ("inner", "inner race"), ("ball", "rolling-element")]
)
def test_a_too_wide_defect_is_refused_naming_its_location(rig, location, words):
    with pytest.raises(ValueError, match=rf"\({words} defect\): allowed 0 < width < "):
        Defect(position=0.0, width=9e-3, location=location).check_fits(rig.bearing)


@pytest.mark.parametrize("integrator", ["semi-implicit", "rk4"])
@pytest.mark.parametrize("shared", [True, False])
def test_the_case_innermost_kernel_equals_the_case_by_case_one_to_the_bit(rig, integrator, shared):
    """Chunks of BATCH_MIN cases or more run case innermost (vectorised), smaller ones case by case:
    the same arithmetic. A batch of 2 x BATCH_MIN cases (so that each of two threads gets a full
    chunk) against every case run alone: one defect set shared by all (the Deltas computed once per
    step) or a different mix per case (outer, inner, ball, two at once), loads and clearances varied."""
    n = 2 * dyn.BATCH_MIN
    mixes = [
        (Defect.from_mm_deg(1.0, 10.0),),
        (Defect.from_mm_deg(1.0, 0.0, location="inner"),),
        (Defect.from_mm_deg(0.8, 30.0, location="ball", ball=2),),
        (Defect.from_mm_deg(1.0, 0.0), Defect.from_mm_deg(0.5, 0.0, location="ball", shape="half_sine")),
    ]
    shared_set = (Defect.from_mm_deg(1.0, 0.0), Defect.from_mm_deg(0.7, 40.0, location="ball", ball=1))
    cases = [
        Case(
            load=300.0 + 40.0 * k,
            clearance=(10 + k) * 1e-6,
            defects=shared_set if shared else mixes[k % len(mixes)],
        )
        for k in range(n)
    ]
    t_end = 0.02 if integrator == "rk4" else 0.05
    threads = numba.get_num_threads()
    numba.set_num_threads(1)  # one chunk of all the cases: the case-innermost kernel, whatever the machine
    try:
        batch = simulate(rig, cases, t_end=t_end, integrator=integrator, outputs=("x", "y", "ax"))
    finally:
        numba.set_num_threads(threads)
    for k in (0, 1, 2, 3, n - 1):
        alone = simulate(rig, cases[k], t_end=t_end, integrator=integrator, outputs=("x", "y", "ax"))
        for name in ("x", "y", "ax"):
            assert np.array_equal(getattr(batch, name)[k], getattr(alone, name)[0]), (k, name)


def test_a_location_read_at_its_modulation_line_must_have_a_modulation():
    # diagnosis.grade_location reads a modulation_line location's line at getattr(freqs, modulation):
    # a location that sets the flag without the rate is refused where it is defined
    from bearingmodel.model.defects.outer import OuterRace

    with pytest.raises(TypeError, match="modulation_line = True needs a modulation"):
        type("Broken", (OuterRace,), {"modulation_line": True})
    assert all(loc.modulation is not None for loc in LOCATIONS.values() if loc.modulation_line)
