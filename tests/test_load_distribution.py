"""Static equilibrium with clearance (Eqs. 4, 5a, 6a)."""

import math

import numpy as np
import pytest

from bearingmodel import PAPER_K, bearing_stiffness, static_equilibrium


@pytest.mark.parametrize("load", [212.0, 424.0, 848.0])
@pytest.mark.parametrize("cage_angle", [0.0, 0.1, math.radians(20)])
def test_ball_loads_balance_the_radial_load(bearing, load, cage_angle):
    eq = static_equilibrium(bearing, load, PAPER_K, cage_angle=cage_angle)
    fx = np.sum(eq.ball_loads * np.cos(eq.ball_angles))
    fy = np.sum(eq.ball_loads * np.sin(eq.ball_angles))
    assert fx == pytest.approx(load, rel=1e-9)  # solved to 1e-15; 1e-9 leaves room for the nesting
    assert abs(fy) < 1e-9 * load  # the same solve's tolerance, for the other component


def test_zero_clearance_matches_stribeck(bearing):
    b0 = bearing.with_(clearance=0.0)
    W, Z = 424.0, b0.n_balls
    eq = static_equilibrium(b0, W, PAPER_K)
    # Exact at zero clearance with ball 1 on the load line: Q_max = W / sum cos^2.5(psi_i) over the
    # loaded half, independent of K
    psi = 2 * math.pi * np.arange(Z) / Z
    exact = W / np.sum(np.clip(np.cos(psi), 0, None) ** 2.5)
    assert eq.q_max_eq4 == pytest.approx(exact, rel=1e-9)  # solved to 1e-15 (as above); room for the nesting
    assert eq.q_max_eq4 == pytest.approx(4.37 * W / Z, rel=0.10)  # Stribeck's rule of thumb, within 10 %
    assert eq.epsilon == pytest.approx(0.5, abs=1e-12)  # Eq. 4: half the bearing loaded


def test_clearance_raises_q_max_and_narrows_the_load_zone(bearing):
    qs, loaded = [], []
    for gap in (0.0, 5e-6, 10e-6, 20e-6, 40e-6):
        eq = static_equilibrium(bearing, 424.0, PAPER_K, clearance=gap)
        qs.append(eq.q_max_eq4)
        loaded.append(int(np.sum(eq.ball_loads > 0)))
    assert np.all(np.diff(qs) > 0)
    assert loaded[0] == 5 and loaded[3] == 3  # docs/model_notes.md: only 2-3 of 9 balls carry 424 N at 20 um


@pytest.mark.parametrize("K", [PAPER_K, 9.3e9])
def test_eq4_reproduces_the_equilibrium(bearing, K):
    # Eq. 4 with eps = (1 - gamma/delta_r)/2 is the same distribution in closed form: to rounding
    eq = static_equilibrium(bearing, 424.0, K)
    assert eq.eq4_loads(eq.ball_angles) == pytest.approx(eq.ball_loads, rel=1e-9, abs=1e-9)


def test_deflection_scales_as_load_to_two_thirds_without_clearance(bearing):
    b0 = bearing.with_(clearance=0.0)
    x1 = static_equilibrium(b0, 100.0, PAPER_K).x
    x8 = static_equilibrium(b0, 800.0, PAPER_K).x
    # Hertz: delta ~ Q^(2/3), exact at gamma=0; each x solved to 1e-15 (as above), 1e-9 leaves room for the nesting
    assert x8 / x1 == pytest.approx(8 ** (2 / 3), rel=1e-9)
    assert static_equilibrium(b0, 100.0, bearing_stiffness(b0)).x < x1  # stiffer K, smaller deflection


def test_q_max_of_eq4_is_not_the_largest_ball_load(bearing):
    """Eq. 4's Q_max belongs to a ball on the load line; with the ball set turned by 20 deg no ball is
    there, and the largest actual ball load is smaller (the numbers the restructuring issue quotes)."""
    eq = static_equilibrium(bearing, 424.0, PAPER_K, cage_angle=math.radians(20.0))
    assert eq.q_max_eq4 == pytest.approx(254.1, abs=0.05)  # quoted to 0.1 N
    assert eq.largest_ball_load == pytest.approx(216.7, abs=0.05)
    assert eq.largest_ball_load == pytest.approx(float(np.max(eq.ball_loads)), rel=0)
    on_line = static_equilibrium(bearing, 424.0, PAPER_K)  # ball 1 on the load line: the two agree
    assert on_line.largest_ball_load == pytest.approx(on_line.q_max_eq4, rel=1e-9)  # the solve's 1e-15, nested


@pytest.mark.parametrize("gap", [0.0, 10e-6, 20e-6, 40e-6])
def test_the_load_zone_half_angle_bounds_the_loaded_balls(bearing, gap):
    """psi_l = arccos(gamma / delta_r): 90 deg at zero clearance (Eq. 4 with eps = 1/2); every ball
    inside it carries load and none outside, for ball sets turned through a ball spacing. The zone is
    centred on the ring's displacement, atan2(y, x): off the load line by |y|/x < 1 % here."""
    for cage in np.linspace(0.0, 2 * math.pi / bearing.n_balls, 7):
        eq = static_equilibrium(bearing, 424.0, PAPER_K, cage_angle=cage, clearance=gap)
        psi_l = eq.zone_half_angle
        assert math.cos(psi_l) == pytest.approx(gap / eq.delta_r, abs=1e-12)  # arccos and back: rounding
        wrapped = np.abs(np.angle(np.exp(1j * (eq.ball_angles - math.atan2(eq.y, eq.x)))))
        # 1e-9 rad either side: a ball on the zone's edge (to rounding) is counted in neither set
        inside = wrapped < psi_l - 1e-9
        outside = wrapped > psi_l + 1e-9
        assert np.all(eq.ball_loads[inside] > 0) and np.all(eq.ball_loads[outside] == 0)
    if gap == 0.0:
        assert psi_l == pytest.approx(math.pi / 2, abs=1e-12)  # arccos(0): rounding
