"""Property-based tests (hypothesis) over the model's valid input ranges.

Each property holds for every input hypothesis draws from the ranges below (60 examples each,
derandomized so a run is repeatable; the file runs in about 10 s). Ranges: ball diameter 3-15 mm, pitch/ball diameter 3-8, the number of balls that fit,
clearance 0-40 um, load 50-2000 N, speed 300-6000 rpm, K 1e9-2e10 N/m^1.5, defects at any
position, 0.1-2 mm wide (below the ball diameter and spacing), 0-50 um deep, any shape.
"""

import math

import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from bearingmodel import PAPER_K, SHAPES, Bearing, Case, Defect, IntegrationDiverged, Rig, defect_frequencies, simulate

SETTINGS = settings(max_examples=60, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])


@st.composite
def bearings(draw, z_min=5):
    D = draw(st.floats(3e-3, 15e-3))
    dm = D * draw(st.floats(3.0, 8.0))
    z_max = int(math.pi / math.asin(D / dm))
    Z = draw(st.integers(min(z_min, z_max), min(z_max, 20)))
    return Bearing(ball_diameter=D, pitch_diameter=dm, n_balls=Z, clearance=draw(st.floats(0.0, 40e-6)))


@st.composite
def rigs(draw, z_min=5, load_min=50.0):
    return Rig(
        bearing=draw(bearings(z_min)),
        mass=4.0,
        damping=200.0,
        load=draw(st.floats(load_min, 2000.0)),
        shaft_speed=draw(st.floats(300.0, 6000.0)) * 2 * math.pi / 60,
    )


@st.composite
def defect_for(draw, bearing):
    limit = min(2e-3, 0.9 * bearing.ball_diameter, 0.9 * bearing.ball_spacing * bearing.outer_raceway_radius)
    return Defect(
        position=draw(st.floats(0.0, 2 * math.pi)),
        width=draw(st.floats(1e-4, limit)),
        depth=draw(st.floats(0.0, 50e-6)),
        shape=draw(st.sampled_from(sorted(SHAPES))),
    )


@st.composite
def rig_and_cases(draw, n_min=1, n_max=4, z_min=5, load_min=50.0):
    rig = draw(rigs(z_min, load_min))
    n = draw(st.integers(n_min, n_max))
    cases = [
        Case(
            load=draw(st.floats(load_min, 2000.0)),
            stiffness=draw(st.floats(1e9, 2e10)),
            defects=tuple(draw(st.lists(defect_for(rig.bearing), max_size=2))),
        )
        for _ in range(n)
    ]
    return rig, cases


def ball_pass(rig):
    return 1.0 / defect_frequencies(rig.bearing, rig.shaft_speed).bpfo


@SETTINGS
@given(rig_and_cases())
def test_never_nan_or_infinite(rc):
    """Either finite time histories or a clear IntegrationDiverged: never NaN, never overflow."""
    rig, cases = rc
    try:
        r = simulate(rig, cases, t_end=max(0.05, 1.5 * ball_pass(rig)))
    except IntegrationDiverged as err:
        assert "dt =" in str(err) and "stable step" in str(err)
        return
    for k in r.outputs():
        assert np.all(np.isfinite(getattr(r, k)))


@SETTINGS
@given(rig_and_cases(n_max=2, z_min=8, load_min=200.0))
def test_shifting_the_cage_by_one_ball_spacing_changes_nothing(rc):
    """The balls are identical: theta_0 -> theta_0 + 2 pi / Z relabels them and nothing else.

    The shifted angles differ from the unshifted ones by rounding (1e-16 rad). Where the rotor
    rattles in the clearance (5 balls, 50 N, 40 um, healthy: found by this test) the response is
    chaotic and that rounding grows to 1.4e-6 of the swing in 0.18 s; the property is checked where
    the healthy response settles (8-20 balls, 200-2000 N, as for the periodicity property below)."""
    rig, cases = rc
    # a ball that starts exactly on a defect's edge (position = a multiple of the ball spacing, e.g.
    # hypothesis' 6e-203 rad) lands on either side of it after the shift by rounding; excluded
    s = rig.bearing.ball_spacing
    assume(all(abs(math.remainder(d.position, s)) > 1e-9 for c in cases for d in c.defects))
    T = max(0.03, 1.5 * ball_pass(rig))
    try:
        a = simulate(rig, cases, t_end=T, outputs="x").x
    except IntegrationDiverged:
        return
    b = simulate(rig, cases, t_end=T, outputs="x", cage_angle=rig.bearing.ball_spacing).x
    # the shifted angles differ by rounding (1e-16 rad) only; a ball exactly on a defect edge can
    # switch side, so the bound is relative to the signal's range
    assert np.max(np.abs(a - b)) <= 1e-6 * np.max(np.abs(a)) + 1e-15


@SETTINGS
@given(rigs(z_min=8, load_min=200.0))
def test_healthy_response_settles_to_one_ball_pass_period(rig):
    """Without a defect the forcing repeats every ball pass, 1/BPFO; once the transient has died
    (damping 200 N s/m), x(t + 1/BPFO) = x(t).

    Not for every input: with few balls and a light load (5 balls, 50 N, 11 um clearance, found by
    this test) the rotor drops from ball to ball and rattles in the clearance, and the response is
    not periodic at all (x(t + k/BPFO) - x(t) stays at 30-80 % of the swing for k = 1..4 after
    6 s): the nonlinear dynamics of clearance. The property is checked for 8 to 20 balls and
    200 N to 2000 N, where a ball is always loaded."""
    T_bp = ball_pass(rig)
    # A step that divides the ball-pass period exactly makes the discrete forcing repeat every
    # N steps, so x[k + N] = x[k] holds to rounding once settled (no interpolation, no grid phase).
    N = math.ceil(T_bp / 1.745e-5)
    dt = T_bp / N
    # A linear rotor's transient decays as exp(-C t / 2M) = exp(-25 t); near loss of contact the
    # nonlinear rotor settles more slowly (exp(-2.3 t) for 9 balls, 200 N, 26 um clearance, found by
    # this test). So the test asks that the response *settles*: its departure from periodicity
    # d(t) = max |x[k + N] - x[k]| over one period falls at least tenfold from 2 s to 4 s, or is
    # already at rounding level (1e-10 of x).
    try:
        # K = the 6205 paper's value, the stiffness this property was established with: with the Hertz K of
        # a drawn bearing (its default now) some drawn rigs near loss of contact settle more slowly still
        r = simulate(rig, Case(stiffness=PAPER_K), t_end=math.ceil(4.5 / T_bp) * T_bp, dt=dt, outputs="x")
    except IntegrationDiverged:
        return
    x = r.x[0]

    def departure(t):
        k0 = int(round(t / dt))
        return np.max(np.abs(x[k0 + N : k0 + 2 * N] - x[k0 : k0 + N]))

    floor = 1e-10 * np.max(np.abs(x))
    d2, d4 = departure(2.0), departure(4.0)  # t_end >= 4.5 s > 4 s + 2/BPFO (BPFO >= 13 Hz here)
    assert d4 <= max(0.1 * d2, floor), (d2, d4, floor)


@SETTINGS
@given(rig_and_cases(n_min=2, n_max=6), st.integers(1, 5))
def test_results_do_not_depend_on_batching(rc, split):
    rig, cases = rc
    split = min(split, len(cases) - 1)
    T = max(0.03, 1.2 * ball_pass(rig))
    try:
        whole = simulate(rig, cases, t_end=T, outputs=("x", "ay")).x
        parts = np.vstack(
            [simulate(rig, cases[:split], t_end=T, outputs="x").x, simulate(rig, cases[split:], t_end=T, outputs="x").x]
        )
    except IntegrationDiverged:
        return
    assert np.array_equal(whole, parts)  # every case's arithmetic is independent of its batch
