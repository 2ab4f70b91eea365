"""Speed profiles: exact angles, and the kernel reading them."""

import hashlib
import math

import numpy as np
import pytest

from bearingmodel import (
    PAPER_K,
    Case,
    ConstantSpeed,
    Defect,
    LinearRamp,
    SinusoidalSpeed,
    TachometerSpeed,
    ball_spin_speed,
    cage_speed,
    simulate,
)
from bearingmodel.model.kinematics import CAGE, speed_ratios

PROFILES = [
    LinearRamp(start=100.0, end=300.0, duration=0.8),
    SinusoidalSpeed(mean=251.3, amplitude=20.0, frequency=3.0, phase=0.4),
    TachometerSpeed(times=np.array([0.0, 0.3, 0.5, 1.2]), speeds=np.array([200.0, 260.0, 240.0, 250.0])),
]


def gauss_integral(f, a, b, breaks=(), n=40):
    """int_a^b f by 40-point Gauss-Legendre on each smooth piece (exact for the piecewise-linear
    profiles, ~1e-16 relative for the sine over these spans)."""
    x, w = np.polynomial.legendre.leggauss(n)
    edges = [a] + [c for c in breaks if a < c < b] + [b]
    return sum(
        0.5 * (hi - lo) * np.sum(w * f(0.5 * (hi - lo) * x + 0.5 * (hi + lo))) for lo, hi in zip(edges, edges[1:])
    )


@pytest.mark.parametrize("profile", PROFILES, ids=lambda p: p.kind)
def test_angles_are_the_integral_of_the_speed(profile):
    """theta_s(t) = int_0^t omega_s, checked by quadrature to 1e-12 rad (the angles are ~100 rad)."""
    for t in (0.05, 0.31, 0.5, 0.79, 1.1):
        ref = gauss_integral(profile.speed, 0.0, t, breaks=(0.3, 0.5, 0.8))
        assert float(profile.shaft_angle(np.array([t]))[0]) == pytest.approx(ref, abs=1e-12)


@pytest.mark.parametrize("profile", PROFILES, ids=lambda p: p.kind)
def test_cage_and_spin_turn_in_the_ratios_of_eqs_2_and_3(bearing, profile):
    t = np.linspace(0.0, 1.1, 7)
    a = profile.angles(bearing, t)
    rc, rr = speed_ratios(bearing)
    # the ratios and the angles they scale are the same products: rounding only
    assert rc == pytest.approx(cage_speed(bearing, 1.0), rel=1e-15)
    assert rr == pytest.approx(ball_spin_speed(bearing, 1.0), rel=1e-15)
    assert np.array_equal(a[0], np.zeros_like(t))
    assert a[CAGE] == pytest.approx(rc * a[1], rel=1e-15)
    assert a[2] == pytest.approx(rr * a[1], rel=1e-15)


def test_a_constant_profile_reproduces_the_previous_kernel_to_the_bit(rig):
    """SHA-256 of the outputs of the constant-speed kernel before the speed profiles came in (commit
    9e0a4ae, computed there with the same lock): the angles table gives the same numbers bit for bit."""
    D = Defect.from_mm_deg
    cases = [
        Case(),
        Case(defects=(D(1.0, 0.0),)),
        Case(load=700.0, defects=(D(0.5, 60.0), D(1.0, 350.0, shape="half_sine"))),
    ]
    r = simulate(rig, cases, t_end=0.1, outputs=("x", "ay"), stiffness=PAPER_K)
    assert (
        hashlib.sha256(r.x.tobytes() + r.ay.tobytes()).hexdigest()
        == "c40912111888797c295250396168ad42d73018616ab09b95a21fa5f069ed94e7"
    )
    r = simulate(rig, cases[1], t_end=0.01, dt=2e-6, integrator="rk4", outputs=("x",), stiffness=PAPER_K)
    assert (
        hashlib.sha256(r.x.tobytes()).hexdigest() == "d500bc5a5e05d8ffad389ca101eeb73278c206cff5592f7d72553a2aecb15fa9"
    )
    explicit = simulate(rig, cases, t_end=0.1, outputs=("x",), speed=ConstantSpeed(rig.shaft_speed))
    assert np.array_equal(explicit.x, simulate(rig, cases, t_end=0.1, outputs=("x",)).x)


def test_a_flat_tachometer_record_gives_the_constant_speed_response(rig):
    """Samples of a constant speed: the same physics; the angle comes from sums, so rounding only."""
    w = rig.shaft_speed
    tach = TachometerSpeed(times=np.linspace(0.0, 0.2, 11), speeds=np.full(11, w))
    case = Case(defects=(Defect.from_mm_deg(1.0, 0.0),))
    a = simulate(rig, case, t_end=0.2, outputs="x").x
    b = simulate(rig, case, t_end=0.2, outputs="x", speed=tach).x
    assert np.max(np.abs(a - b)) < 1e-9 * np.max(np.abs(a))  # angles agree to ~1e-15 rad


def test_a_ramp_and_the_tachometer_record_of_the_same_ramp_give_the_same_response(rig):
    """The same piecewise-linear speed written two ways (closed-form ramp; two tachometer samples and a
    hold): the kernel sees the same angles (to rounding, ~1e-15 rad) and the rotor the same forcing."""
    ramp = LinearRamp(start=2 * math.pi * 20, end=2 * math.pi * 40, duration=0.3)
    tach = TachometerSpeed(times=np.array([0.0, 0.3, 0.5]), speeds=np.array([ramp.start, ramp.end, ramp.end]))
    case = Case(defects=(Defect.from_mm_deg(1.0, 0.0),))
    a = simulate(rig, case, t_end=0.5, outputs="x", speed=ramp).x
    b = simulate(rig, case, t_end=0.5, outputs="x", speed=tach).x
    c = simulate(rig, case, t_end=0.5, outputs="x", speed=ramp.end).x
    assert np.max(np.abs(a - b)) < 1e-9 * np.max(np.abs(a))
    assert np.max(np.abs(a - c)) > 1e-2 * np.max(np.abs(a))  # and the ramp does change the response


def test_speeds_per_case_are_grouped_and_batched_to_the_bit(rig):
    cases = [
        Case(speed=200.0),
        Case(speed=PROFILES[0], defects=(Defect.from_mm_deg(1.0, 0.0, location="inner"),)),
        Case(defects=(Defect.from_mm_deg(1.0, 0.0),)),
        Case(speed=200.0, load=300.0),
    ]
    batch = simulate(rig, cases, t_end=0.1, outputs="x")
    for i, c in enumerate(cases):
        assert np.array_equal(batch.x[i], simulate(rig, c, t_end=0.1, outputs="x").x[0])


def test_bad_profiles_are_refused_by_name():
    with pytest.raises(ValueError, match=r"amplitude = 300.0 rad/s is out of range"):
        SinusoidalSpeed(mean=250.0, amplitude=300.0, frequency=1.0)
    with pytest.raises(ValueError, match=r"speeds\[1\] = -1.0 rad/s is out of range"):
        TachometerSpeed(times=np.array([0.0, 1.0]), speeds=np.array([10.0, -1.0]))
    with pytest.raises(ValueError, match=r"times must start at 0 s and increase"):
        TachometerSpeed(times=np.array([0.0, 0.0, 1.0]), speeds=np.ones(3))
    with pytest.raises(ValueError, match=r"duration = 0.0 s is out of range"):
        LinearRamp(start=1.0, end=2.0, duration=0.0)


def test_a_run_longer_than_the_tachometer_record_is_refused(rig):
    tach = TachometerSpeed(times=np.array([0.0, 0.1]), speeds=np.array([250.0, 250.0]))
    with pytest.raises(ValueError, match=r"t_end = 0.2 s is out of range for this tachometer profile"):
        simulate(rig, t_end=0.2, speed=tach)
